# Thin wrapper over CMake: set-up (apt packages, Python venv), build, test, bench.
SHELL := /bin/bash
BUILD ?= build
PYTHON ?= python3
VENV := .venv
JOBS ?= $(shell nproc)
# Debian 12 packages the suite builds and runs with.
APT_PACKAGES := cmake ninja-build g++ make pkg-config libgtest-dev libbenchmark-dev \
  libeigen3-dev likwid nlohmann-json3-dev libcli11-dev libhwy-dev python3-venv clang-format libbenchmark-tools \
  openmpi-bin libopenmpi-dev
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
STAMP := $(shell date -u +%Y%m%d-%H%M%S)-$(shell hostname -s)

.PHONY: all setup deps deps-arm64 venv configure build test test-bits test-arm64 sanitize bench bench-smoke \
  sweeps figures validate format format-check clean

all: build

setup: deps venv

# Installs only what is missing; a no-op (well under a second) once everything is there.
# $(call install_missing,PACKAGES): a recipe line that apt-get installs those not installed.
install_missing = @missing=""; for p in $(1); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make: installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -q && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -q --no-install-recommends $$missing; \
	fi
deps:
	$(call install_missing,$(APT_PACKAGES))

# For test-arm64 only: Debian's aarch64 cross compiler, qemu-user and the :arm64 multiarch
# libraries the build links and the emulated programs load (the header-only ones are the
# host's). Installs only what is missing, adding the arm64 architecture to dpkg first.
ARM64_APT_PACKAGES := g++-aarch64-linux-gnu qemu-user libhwy-dev:arm64 libgtest-dev:arm64 \
  libbenchmark-dev:arm64 libgomp1:arm64
deps-arm64: deps
	@if ! dpkg --print-foreign-architectures | grep -qx arm64; then \
	  echo "make: adding the arm64 architecture to dpkg"; $(SUDO) dpkg --add-architecture arm64; fi
	$(call install_missing,$(ARM64_APT_PACKAGES))

venv: $(VENV)/.installed

$(VENV)/.installed: requirements.txt | deps
	@$(PYTHON) -c 'import sys; v = sys.version_info[:2]; sys.exit(0 if v == (3, 11) else "Python 3.11 is required (found %d.%d); set PYTHON=" % v)'
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -q --disable-pip-version-check -r requirements.txt
	touch $@

$(BUILD)/build.ninja: CMakeLists.txt | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: $(BUILD)/build.ninja

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

# Ends with one line naming what this CPU could not test and why (mps list --untested).
test: build venv
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	MPS_BUILD_DIR=$(abspath $(BUILD)) $(VENV)/bin/python -m pytest -q tests/python
	@$(BUILD)/mps list --untested

# Every variant's final-state checksum against the committed table (tests/checksums.tsv), so a
# restructuring moves no bit: the 100-step rows of every configuration this CPU runs, then the
# 2,000-step dam break of the list variants at their best target (about 2 minutes on 2 cores;
# runs of t threads go cores / t at a time). BITS_STEPS=2000 checks every 2,000-step row instead
# (about 25 minutes: aos_serial and aos_omp take 5 minutes a run); the AVX-512 rows are
# checked only on a CPU with AVX-512. BITS_LONG=0 leaves out the 2,000-step rows of the default
# (CI does, for its time budget).
BITS_STEPS ?= 100
BITS_LONG ?= 1
test-bits: build
	tests/bit_identity.py --mps $(BUILD)/mps --steps $(BITS_STEPS)
	$(if $(and $(filter 100,$(BITS_STEPS)),$(filter 1,$(BITS_LONG))),tests/bit_identity.py --mps $(BUILD)/mps --steps 2000 --best-target-only \
	  --variants $$($(BUILD)/mps list --json | $(PYTHON) -c 'import json, sys; print(",".join(v["name"] for v in json.load(sys.stdin)["variants"] if v["family"].startswith("nlist")))'))

# The suite cross-compiled for aarch64 (cmake/aarch64-linux-gnu.cmake) into ARM64_BUILD and run
# under qemu-user, once per emulated CPU: NEON only, then SVE at 128, 256 and 512 bits. Each
# time `mps check` on a small scene (hydrostatic, 10 steps, 1 and 2 threads) and the tests that
# fit (tests/arm64_qemu.sh says which), and a check that every Highway variant chose the target
# meant. Without MPI (no :arm64 Open MPI is installed): the hybrid variant is tested on the host.
ARM64_BUILD ?= build-arm64
$(ARM64_BUILD)/build.ninja: CMakeLists.txt cmake/aarch64-linux-gnu.cmake | deps-arm64
	cmake -S . -B $(ARM64_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_TOOLCHAIN_FILE=cmake/aarch64-linux-gnu.cmake -DMPS_MPI=OFF

test-arm64: deps-arm64 $(ARM64_BUILD)/build.ninja
	cmake --build $(ARM64_BUILD) -j $(JOBS)
	tests/arm64_qemu.sh $(ARM64_BUILD) $(JOBS)

# The variant checks under AddressSanitizer and UBSan (valgrind cannot run AVX-512 code),
# so an out-of-bounds AoSoA write cannot hide; bucket capacity 8 forces the AoSoA variants'
# overflow path (where one runs);
# then a short run of every SIMD variant this CPU can run (the whole-scene comparison of every
# variant is the two mps check lines: the tests' own one is left out). On a CPU without
# AVX-512 the AVX-512 folders are left out of this build (see MPS_AVX512_VARIANTS in
# CMakeLists.txt).
# The build is -O1 with assertions on (the list variants' phase checks included), and holds the
# Highway targets this CPU runs at 256 and 512 bits and the scalar one: not AVX3 or AVX3_DL
# where the CPU cannot run them, nor SSSE3 and SSE4 (128-bit lanes: `make test` runs them, and
# test-arm64 NEON's): less than half the compile time of every target. Without MPI: Open MPI's
# own allocations would read as leaks, and its variant is nlist_hwy's code, checked here.
ASAN_BUILD ?= build-asan
SANITIZE_FLAGS := -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
HAS_AVX512F := $(shell grep -qw avx512f /proc/cpuinfo && echo yes)
HAS_AVX3_DL := $(shell grep -qw avx512vbmi2 /proc/cpuinfo && echo yes)
SANITIZE_HWY_OFF := HWY_SSSE3|HWY_SSE4$(if $(HAS_AVX512F),,|HWY_AVX3)$(if $(HAS_AVX3_DL),,|HWY_AVX3_DL)
sanitize: deps
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS=$(SANITIZE_FLAGS)" \
	  "-DMPS_HWY_DISABLED_TARGETS=$(SANITIZE_HWY_OFF)" \
	  -DMPS_AVX512_VARIANTS=$(if $(HAS_AVX512F),ON,OFF) -DMPS_MPI=OFF
	cmake --build $(ASAN_BUILD) -j $(JOBS) --target mps mps_tests
	$(ASAN_BUILD)/tests/mps_tests --gtest_filter='AllVariants*:Check.*:Relocation.*:Buckets.*:StabilityGuard.*:Extremes.*-Check.EveryAvailableVariantAgreesAtOneAndTwoThreads'
	MPS_NO_PROGRESS=1 $(ASAN_BUILD)/mps check --scene hydrostatic --steps 10 --threads 1,2 --tunings dynamic,64 static
	@aosoa=$$($(ASAN_BUILD)/mps list --json | $(PYTHON) -c 'import json, sys; print(",".join(v["name"] for v in json.load(sys.stdin)["variants"] if v["layout"] == "AoSoA" and v["available"]))'); \
	if [ -n "$$aosoa" ]; then set -x; MPS_NO_PROGRESS=1 $(ASAN_BUILD)/mps check --scene hydrostatic --steps 10 --threads 2 --tunings dynamic,8 --bucket-capacity 8 --variants $$aosoa; \
	else echo "sanitize: no AoSoA variant runs here: no bucket-overflow check"; fi
	for v in $$($(ASAN_BUILD)/mps list --names simd); do \
	  MPS_NO_PROGRESS=1 $(ASAN_BUILD)/mps run --scene hydrostatic --steps 4 --every 2 --threads 2 \
	    --variant $$v --output $(ASAN_BUILD)/sanitize-output/$$v > /dev/null || exit 1; done
	@$(ASAN_BUILD)/mps list --untested

validate: build
	$(BUILD)/mps validate

# The paper reproduction on dambreak_41352: aos_serial at 1 thread, every other variant at
# 1, 2, 4, ... and all cores with its default tuning, 2,000 steps, 3 repeats (medians and CVs);
# then the kernel benchmarks over all tunings, 3 repetitions (and the machine's ceilings);
# then the machine's own scaling from 1 thread to all cores (SCALING_PAIRS alternating pairs
# of likwid-bench runs, 0 to skip); then figures and REPORT.md. BENCH_PROFILE=quick: 200 steps, one run, default tunings only;
# BENCH_PROFILE=full: every tuning in the full runs too. VARIANTS=a,b
# THREADS=1,2 STEPS=N REPEAT=R narrow or widen it; OUT=DIR names the results directory;
# LIKWID=1 adds likwid-perfctr counters where the machine has them.
BENCH_PROFILE ?= default
ifeq ($(BENCH_PROFILE),quick)
STEPS ?= 200
REPEAT ?= 1
KERNEL_MIN_TIME ?= 0.02
KERNEL_REPETITIONS ?= 1
KERNEL_FILTER ?= /(none|dynamic,64)/
endif
STEPS ?= 2000
REPEAT ?= 3
KERNEL_REPETITIONS ?= 3
KERNEL_MIN_TIME ?= 0.2
KERNEL_FILTER ?= .
LIKWID ?= 0
SCALING_PAIRS ?= 5
OUT ?= results/$(STAMP)
BENCH_ARGS = --steps $(STEPS) --repeat $(REPEAT) $(if $(VARIANTS),--variants $(VARIANTS)) \
  $(if $(THREADS),--threads $(THREADS)) $(if $(filter full,$(BENCH_PROFILE)),--tunings all)
bench: build venv
	@case "$(BENCH_PROFILE)" in default|quick|full) ;; *) echo "BENCH_PROFILE must be default, quick or full"; exit 2;; esac
	$(BUILD)/mps bench $(BENCH_ARGS) --out $(OUT)
	BUILD=$(BUILD) VENV_PYTHON=$(VENV)/bin/python harness/kernel_benchmarks.sh $(OUT) $(KERNEL_MIN_TIME) $(LIKWID) '$(KERNEL_FILTER)' $(KERNEL_REPETITIONS)
	VENV_PYTHON=$(VENV)/bin/python harness/scaling_ceiling.sh $(OUT) $(SCALING_PAIRS)
	$(VENV)/bin/python -m analysis.schema $(OUT)
	$(VENV)/bin/python -m analysis report $(OUT)

# Speed against accuracy, every sweep in one go (about 35 minutes on 2 cores), each into its
# own directory under results/<date>-<time>-<host>-sweeps/ with its figures and REPORT.md:
# time step (both dam breaks), precision, model options (dambreak_41352), resolution and
# the stability map (textbook_19136). SWEEP_OUT=DIR names the directory.
SWEEP_OUT ?= results/$(STAMP)-sweeps
SWEEP_DT_FACTORS ?= 0.5,1,1.5,2,2.25,2.5,2.75,3,3.5,4
sweeps: build venv
	@test ! -e $(SWEEP_OUT) || { echo "$(SWEEP_OUT) exists; results are never overwritten"; exit 2; }
	$(BUILD)/mps sweep --kind dt --scene textbook_19136 --factors $(SWEEP_DT_FACTORS) --out $(SWEEP_OUT)/dt-textbook_19136
	$(BUILD)/mps sweep --kind dt --scene dambreak_41352 --factors $(SWEEP_DT_FACTORS) --out $(SWEEP_OUT)/dt-dambreak_41352
	$(BUILD)/mps sweep --kind precision --scene dambreak_41352 --out $(SWEEP_OUT)/precision-dambreak_41352
	$(BUILD)/mps sweep --kind terms --scene dambreak_41352 --out $(SWEEP_OUT)/terms-dambreak_41352
	$(BUILD)/mps sweep --kind spacing --scene textbook_19136 --out $(SWEEP_OUT)/spacing-textbook_19136
	$(BUILD)/mps sweep --kind stability --scene textbook_19136 --spacings 0.625,1,1.25,2.5 \
	  --factors $(SWEEP_DT_FACTORS) --out $(SWEEP_OUT)/stability-textbook_19136
	for d in $(SWEEP_OUT)/*/; do $(VENV)/bin/python -m analysis report $$d || exit 1; done

# Figures and REPORT.md of the newest results directory (RESULTS=DIR for another one);
# `python -m analysis compare OLD NEW` compares two.
figures: venv
	$(VENV)/bin/python -m analysis report $(if $(RESULTS),$(RESULTS),--latest results)

# CI's smoke run: every variant at 2 threads (aos_serial at 1), 50 steps, kernel benchmarks
# of the paper's tuning at 2 threads (aos_serial's at 1) with a short minimum time, into a
# temporary directory; then a check
# that every record and the context are complete and valid, and the report drawn from them.
bench-smoke: build venv
	@dir=$$(mktemp -d)/smoke; \
	MPS_NO_PROGRESS=1 $(BUILD)/mps bench --steps 50 --threads 2 --out $$dir && \
	BUILD=$(BUILD) VENV_PYTHON=$(VENV)/bin/python harness/kernel_benchmarks.sh $$dir 0.005 0 '/(none/threads:1|dynamic,64/threads:2)/' && \
	VENV_PYTHON=$(VENV)/bin/python harness/scaling_ceiling.sh $$dir 1 && \
	$(VENV)/bin/python -m analysis.schema $$dir && \
	$(VENV)/bin/python -m analysis report $$dir

# The C++ sources under .clang-format: every .cpp, .hpp and .h (Highway's -inl.h too) that git
# tracks or would track (new files, less the ignored build trees), skipping ones deleted here.
FORMAT_SOURCES = $(shell git ls-files --cached --others --exclude-standard \
  -- '*.cpp' '*.hpp' '*.h' | while read -r f; do [ -e "$$f" ] && echo "$$f"; done)
format: deps
	clang-format -i $(FORMAT_SOURCES)

# Non-zero, naming each file and line, when any source differs from its formatted self.
format-check: deps
	@clang-format --dry-run --Werror $(FORMAT_SOURCES) && echo "format-check: the C++ is formatted"

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(ARM64_BUILD)
