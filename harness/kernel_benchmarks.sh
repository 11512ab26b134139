#!/usr/bin/env bash
# Kernel benchmarks (build/mps_kernels) into a results directory: the machine's ceilings from
# likwid-bench into its context.json, then Google Benchmark, under likwid-perfctr with the
# FLOPS_DP and MEM groups when LIKWID=1 and counters are usable (said why not, otherwise).
# usage: kernel_benchmarks.sh RESULTS_DIR MIN_TIME LIKWID(0|1) [BENCHMARK_FILTER [REPETITIONS]]
# With REPETITIONS > 1 each benchmark repeats; its median and CV aggregates stand for it.
set -euo pipefail
out=$1 min_time=$2 likwid=${3:-0} filter=${4:-.} repetitions=${5:-1}
build=${BUILD:-build}
# The context updates below import analysis.safe_write (atomic replacement) from the source tree.
export PYTHONPATH="$(cd "$(dirname "$0")/.." && pwd)${PYTHONPATH:+:$PYTHONPATH}"
python=${VENV_PYTHON:-.venv/bin/python}
[ -f "$out/context.json" ] || { echo "kernel_benchmarks.sh: $out/context.json missing (run mps bench first)"; exit 2; }
cores=$("$python" -c "import json,sys; print(json.load(open(sys.argv[1]))['cpu']['physical_cores'])" "$out/context.json")

# Ceilings for the roofline: peak double-precision FLOP/s and copy bandwidth on all cores.
if command -v likwid-bench > /dev/null; then
  if grep -qw avx512f /proc/cpuinfo; then peak=peakflops_avx512_fma copy=copy_avx512
  else peak=peakflops_avx_fma copy=copy_avx; fi
  echo "ceilings: likwid-bench -t $peak and -t $copy on $cores cores"
  mflops=$(likwid-bench -t $peak -W N:512kB:"$cores" 2>&1 | awk '/^MFlops\/s/ {print $2}')
  mbytes=$(likwid-bench -t $copy -W N:2GB:"$cores" 2>&1 | awk '/^MByte\/s/ {print $2}')
  # The same copy on 512 kB per core: the bandwidth of the caches the sorted layouts reuse.
  cache_mbytes=$(likwid-bench -t $copy -W N:$((512 * cores))kB:"$cores" 2>&1 | awk '/^MByte\/s/ {print $2}')
  "$python" - "$out/context.json" "$peak" "${mflops:-}" "$copy" "${mbytes:-}" "$cores" "${cache_mbytes:-}" <<'PY'
import json, sys
from analysis.safe_write import replace_json
path, peak, mflops, copy, mbytes, cores, cache_mbytes = sys.argv[1:]
ctx = json.load(open(path))
ctx["ceilings"] = {"source": "likwid-bench", "threads": int(cores),
                   "peak_flops_test": peak, "peak_gflops_per_second": float(mflops) / 1e3 if mflops else None,
                   "bandwidth_test": copy, "bandwidth_gbytes_per_second": float(mbytes) / 1e3 if mbytes else None,
                   "cache_bandwidth_test": f"{copy}, 512 kB per core",
                   "cache_bandwidth_gbytes_per_second": float(cache_mbytes) / 1e3 if cache_mbytes else None}
replace_json(path, ctx)
PY
else
  echo "ceilings: likwid-bench is not installed; context.json gets no ceilings"
fi

# The peak of each SIMD width without FMA (the Highway kernels multiply and add apart), on all
# cores, so each Highway target is held against its own width's peak.
if command -v likwid-bench > /dev/null; then
  widths=""
  for test in peakflops peakflops_sse peakflops_avx $(grep -qw avx512f /proc/cpuinfo && echo peakflops_avx512); do
    mflops=$(likwid-bench -t $test -W N:512kB:"$cores" 2>&1 | awk '/^MFlops\/s/ {print $2}')
    widths="$widths $test=${mflops:-}"
  done
  echo "peaks by width (MFLOP/s, $cores cores):$widths"
  "$python" - "$out/context.json" $widths <<'PY'
import json, sys
from analysis.safe_write import replace_json
path, pairs = sys.argv[1], sys.argv[2:]
ctx = json.load(open(path))
# Highway's targets and the likwid-bench test of their width.
width_of = {"SCALAR": "peakflops", "SSSE3": "peakflops_sse", "SSE4": "peakflops_sse", "AVX2": "peakflops_avx",
            "AVX3": "peakflops_avx512", "AVX3_DL": "peakflops_avx512"}
measured = {k: float(v) / 1e3 for k, v in (p.split("=", 1) for p in pairs) if v}
ctx.setdefault("ceilings", {})["peak_gflops_by_target"] = {
    t: {"test": test, "gflops_per_second": measured[test]} for t, test in width_of.items() if test in measured}
replace_json(path, ctx)
PY
fi

# The gather ceiling of the list kernels (one core), merged into the same ceilings.
if [ -x "$build/mps_gather_ceiling" ]; then
  gather=$("$build/mps_gather_ceiling")
  echo "gather ceiling: $gather"
  "$python" - "$out/context.json" "$gather" <<'PY'
import json, sys
from analysis.safe_write import replace_json
path, gather = sys.argv[1:]
ctx = json.load(open(path))
g = json.loads(gather)
ctx.setdefault("ceilings", {})
ctx["ceilings"]["gathered_doubles_per_second_per_core"] = g.get("gathered_doubles_per_second")
ctx["ceilings"]["gathered_floats_per_second_per_core"] = g.get("gathered_floats_per_second")
ctx["ceilings"]["gather_test"] = g.get("test") or g.get("reason")
ctx["ceilings"]["gather_target"] = g.get("target")
ctx["ceilings"]["gather_by_target"] = g.get("targets", {})
replace_json(path, ctx)
PY
fi

args=(--benchmark_min_time="$min_time" --benchmark_filter="$filter" --benchmark_out_format=json
      --benchmark_repetitions="$repetitions")
if [ "$likwid" = 1 ]; then
  probe=$(likwid-perfctr -g FLOPS_DP -C 0 true 2>&1 || true)
  if echo "$probe" | grep -qiE "cannot|error|not supported"; then
    echo "LIKWID=1: likwid-perfctr cannot count on this machine: $(echo "$probe" | grep -iE "cannot|error|not supported" | head -1)"
    echo "LIKWID=1: (hardware counters are not exposed, as in a VM); running the kernel benchmarks without counters"
  else
    for group in FLOPS_DP MEM; do
      echo "likwid-perfctr -m -g $group on cores 0-$((cores - 1))"
      likwid-perfctr -C 0-$((cores - 1)) -g $group -m -o "$out/likwid_$group.txt" \
        "$build/mps_kernels" "${args[@]}" --benchmark_out="$out/.kernels_likwid_$group.json.tmp"
      mv "$out/.kernels_likwid_$group.json.tmp" "$out/kernels_likwid_$group.json"
    done
  fi
fi
# Written beside and renamed: kernels.json is whole or absent, even if the run is killed.
"$build/mps_kernels" "${args[@]}" --benchmark_out="$out/.kernels.json.tmp"
mv "$out/.kernels.json.tmp" "$out/kernels.json"
echo "kernel benchmarks in $out/kernels.json"
