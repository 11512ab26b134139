#!/usr/bin/env bash
# make test-arm64's runs: the aarch64 build's checks and tests under qemu-user, once per emulated CPU.
# Usage: tests/arm64_qemu.sh BUILD_DIR [JOBS]. Each CPU setting names the Highway target that
# every Highway variant must choose there (Highway 1.0.3 on qemu 7.2's `max`, which has SVE2), so a run on
# another target than the one meant fails instead of passing on NEON.
set -euo pipefail
build=$(cd "${1:?usage: tests/arm64_qemu.sh BUILD_DIR [JOBS]}" && pwd)
jobs=${2:-$(nproc)}
export MPS_NO_PROGRESS=1
# The binding mps would otherwise set by restarting itself (execv of /proc/self/exe), which
# fails under qemu-user without binfmt_misc.
export OMP_PROC_BIND=${OMP_PROC_BIND:-close} OMP_PLACES=${OMP_PLACES:-cores}
mps() { qemu-aarch64 "$build/mps" "$@"; }

# The Highway variants' tests on an SVE CPU: the brute-force comparison at the targets named
# (each target and each vector length once over the runs: the other variants are the same
# scalar C++ as under NEON); with hwy_tests, also the extremes, kernel benchmarks and list
# tests at the target the CPU chooses (run at the widest SVE, and at NEON with every test: at
# each of the three SVE widths they took 150 s more each, past CI's time budget).
# hwy_brute_force TARGET..., hwy_tests TARGET...
hwy_brute_force() {
  local IFS='|'
  echo "^AllVariants/KernelsAgainstBruteForce\\..*@($*)\""
}
hwy_tests() {
  echo "$(hwy_brute_force "$@")|^Extremes\\.|^KernelBenchmarks\\.|^NeighbourList\\."
}
# Too slow under emulation (half a minute or more each; `make test` runs them on x86-64) and not
# about the instruction set: the physics validation, the whole-scene comparison of every variant
# (mps check makes it on a small scene), the same comparison with terms switched off and with dry
# walls skipped (two and a half minutes each under qemu: model options, tested on every x86-64
# target), the checker's own fault injections, the textbook scene's bucket, determinism and
# stability tests and the output series' (the harness's loop on aos_serial: the same scalar C++
# as the brute-force tests run here), the 40-step dam breaks of the precision tests.
slow_tests='^validate_quick$|^Check\.EveryAvailableVariantAgreesAtOneAndTwoThreads$|^Check\.Flags|^Buckets\.EveryNeighbourIsACandidateInTheTextbookScene$|^Simulation\.DeterministicAndWallsStayFixed$|^Precision\.|^ModelOnlyWhatIsNeeded\.EveryVariantAgreesWithTermsOff$|^ModelOnlyWhatIsNeeded\.SkippingDryWallsChangesNothing$|^StabilityGuard\.TextbookStepIsStable$|^Simulation\.OutputStepsRunPressureOutputAndWriteTheSeries$'
# The OpenMP schedules are the same C++ on every processor: under NEON the Highway variants'
# default and the paper's; under SVE each variant's default.
tunings="--tunings affinity dynamic,64"
start=$SECONDS
ran=""
# run CPU TARGET CHECK_ARGS CTEST_ARGS: under qemu-aarch64 -cpu CPU.
run() {
  local cpu=$1 want=$2 check_args=$3 ctest_args=$4 t0=$SECONDS
  export QEMU_CPU=$cpu
  echo "=== qemu-aarch64 -cpu $cpu"
  mps list | awk '/^[a-z]/ { name = $1 } /Highway target:/ { print name ":" $0 }'
  # Every dispatched variant (those `mps list --json` gives targets) this build runs must have
  # chosen it (the hybrid MPI variant is built without MPI here: unavailable).
  local chosen name target
  chosen=$(mps list --json | python3 -c 'import json, sys
for v in json.load(sys.stdin)["variants"]:
    if "targets" in v and v["available"]: print(v["name"], v["target"])')
  [ -n "$chosen" ] || { echo "FAIL: mps list names no Highway variant"; exit 1; }
  while read -r name target; do
    if [ "$target" != "$want" ]; then
      echo "FAIL: under -cpu $cpu $name chose the Highway target $target, not $want"
      exit 1
    fi
  done <<< "$chosen"
  # shellcheck disable=SC2086  # word lists on purpose
  mps check --scene hydrostatic --steps 10 --threads 1,2 $check_args
  # shellcheck disable=SC2086
  (cd "$build" && ctest -j "$jobs" --output-on-failure $ctest_args)
  ran="$ran $cpu: $want, $((SECONDS - t0)) s;"
}

# NEON only: every variant built here, and every test but the slow ones.
run max,sve=off NEON "$tunings" "-E $slow_tests"
# SVE at 128, 256 and 512 bits: mps check of the Highway variants at each SVE target the CPU
# runs, each variant's default tuning (SVE2_128, SVE2 and SVE at 128 bits; SVE_256 alone at 256;
# SVE2 and SVE at 512: NEON's code is the same at every vector length and ran above), and their
# tests: the brute force of SVE2_128 at 128 bits, SVE_256 at 256, SVE2 and SVE at 512 (NEON's
# ran above), the other Highway tests at 512.
hwy=$(QEMU_CPU=max mps list --names simd | tr '\n' ' ')
sve="--variants $hwy --tunings default"
run max,sve128=on SVE2_128 "$sve --isa SVE2_128,SVE2,SVE" "-R $(hwy_brute_force SVE2_128)"
run max,sve256=on SVE_256 "$sve --isa SVE_256" "-R $(hwy_brute_force SVE_256)"
run max,sve512=on SVE2 "$sve --isa SVE2,SVE" "-R $(hwy_tests SVE2 SVE)"
echo "test-arm64 passed in $((SECONDS - start)) s under qemu-aarch64:$ran"
