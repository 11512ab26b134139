#!/usr/bin/env bash
# The machine's own parallel scaling, into a results directory's context.json: likwid-bench's
# peak-flops, cache-copy and memory-copy tests at 1 thread and on all cores, alternating, each
# pair's speed-up kept: the efficiency a code bound by its arithmetic, its caches or memory can
# reach on this host in this spell (a shared VM's second core is not always a whole core).
# usage: scaling_ceiling.sh RESULTS_DIR [PAIRS]   (PAIRS default 5; 0 skips)
set -euo pipefail
out=$1 pairs=${2:-5}
python=${VENV_PYTHON:-.venv/bin/python}
[ -f "$out/context.json" ] || { echo "scaling_ceiling.sh: $out/context.json missing (run mps bench first)"; exit 2; }
[ "$pairs" -gt 0 ] || { echo "scaling ceiling: skipped (0 pairs)"; exit 0; }
if ! command -v likwid-bench > /dev/null; then
  echo "scaling ceiling: likwid-bench is not installed; context.json gets none"
  exit 0
fi
cores=$("$python" -c "import json,sys; print(json.load(open(sys.argv[1]))['cpu']['physical_cores'])" "$out/context.json")
if [ "$cores" -lt 2 ]; then
  echo "scaling ceiling: one core, nothing to scale"
  exit 0
fi
if grep -qw avx512f /proc/cpuinfo; then peak=peakflops_avx512_fma copy=copy_avx512
else peak=peakflops_avx_fma copy=copy_avx; fi
# Working sets per thread: registers and L1 for the flops, 256 kB (inside L2) for the cache
# copy, 256 MB for memory; likwid-bench -W splits a set among its threads. Each test runs
# about 5 s: a pair of all three about 35 s.
measure() {  # test, kB per thread, threads, unit -> rate
  likwid-bench -t "$1" -W N:$(($2 * $3))kB:"$3" 2>&1 | awk -v u="$4:" '$1 == u {print $2}'
}
rows=()
for ((q = 0; q < pairs; q++)); do
  for threads in 1 "$cores"; do
    f=$(measure $peak 16 "$threads" MFlops/s)
    c=$(measure $copy 256 "$threads" MByte/s)
    m=$(measure $copy 262144 "$threads" MByte/s)
    rows+=("$q $threads ${f:-nan} ${c:-nan} ${m:-nan}")
  done
  echo "scaling ceiling: pair $((q + 1))/$pairs done"
done
measured=$(mktemp)
trap 'rm -f "$measured"' EXIT
printf '%s\n' "${rows[@]}" > "$measured"
"$python" - "$out/context.json" "$cores" "$peak" "$copy" "$measured" <<'PY'
import json, statistics, sys
path, cores, peak, copy, measured = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
rates = {}
for line in open(measured):
    q, threads, *values = line.split()
    rates[(int(q), int(threads))] = [float(v) for v in values]
names = ["peak_flops", "cache_copy", "memory_copy"]
result = {"source": "likwid-bench, 1 thread and all cores alternating", "threads": cores,
          "tests": {"peak_flops": f"{peak}, 16 kB a thread", "cache_copy": f"{copy}, 256 kB a thread",
                    "memory_copy": f"{copy}, 256 MB a thread"}}
rounds = sorted({q for q, _ in rates})
finite = lambda v: v == v and v > 0  # noqa: E731 (a test that printed nothing reads as nan)
for i, name in enumerate(names):
    pairs = [rates[(q, cores)][i] / rates[(q, 1)][i] for q in rounds
             if finite(rates[(q, 1)][i]) and finite(rates[(q, cores)][i])]
    one = [rates[(q, 1)][i] for q in rounds if finite(rates[(q, 1)][i])]
    result[name] = {"speedups": pairs, "median_speedup": statistics.median(pairs) if pairs else None,
                    "median_efficiency": statistics.median(pairs) / cores if pairs else None,
                    "one_thread_median": statistics.median(one) if one else None}
    if pairs:
        print(f"scaling ceiling: {name} {statistics.median(pairs):.2f}x on {cores} cores "
              f"(pairs {min(pairs):.2f}-{max(pairs):.2f})")
ctx = json.load(open(path))
ctx.setdefault("ceilings", {})["scaling"] = result
json.dump(ctx, open(path, "w"), indent=2)
PY
