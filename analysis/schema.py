"""Checks a results directory: runs.jsonl records and context.json complete, typed, sane.

python -m analysis.schema RESULTS_DIR  -> exit 0 when valid, 1 with the problems listed.
"""
import json
import math
import pathlib
import sys

RECORD = {"schema": int, "scene": str, "particles": int, "variant": str, "tuning": str,
          "precision": str, "threads": int, "steps": int, "repeat": int, "status": str}
MEASURED = {"warmup_seconds": float, "measured_steps": int, "wall_seconds": float,
            "kernel_seconds": dict, "in_range_pairs_per_step": dict,
            "particle_steps_per_second": float, "pairs_per_second": float,
            "candidates_per_second": float, "ghosts": int, "checksum": str, "counters": dict,
            "target": str}
# Derived or machine-dependent: a record may lack them (counters need hardware counters;
# records made before the instruction set was stamped lack the target).
OPTIONAL = {"counters", "candidates_per_second", "target"}
CONTEXT = {"cpu": dict, "memory_bytes": float, "os": dict, "build": dict, "git": dict,
           "openmp": dict, "likwid": dict, "date": str, "catalogue": dict}


def _typed(value, kind):
    if kind is float:
        return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if kind is int:
        return isinstance(value, int) and not isinstance(value, bool)
    return isinstance(value, kind)


def check_record(rec, kernels):
    """kernels: the kernel table's names (context.json's catalogue) or None when unknown."""
    problems = []
    fields = dict(RECORD)
    if rec.get("status") in ("ok", "unstable"):
        fields.update(MEASURED)
    for key, kind in fields.items():
        if key not in rec:
            if key not in OPTIONAL:
                problems.append(f"missing {key}")
        elif not _typed(rec[key], kind):
            problems.append(f"{key} is {type(rec[key]).__name__}, not {kind.__name__}")
    if rec.get("status") not in ("ok", "unstable", "error"):
        problems.append(f"status {rec.get('status')!r}")
    if rec.get("status") in ("unstable", "error") and not rec.get("message"):
        problems.append("an unstable or error record needs a message")
    if isinstance(rec.get("kernel_seconds"), dict):
        missing = [k for k in kernels or [] if k not in rec["kernel_seconds"]]
        if missing:
            problems.append(f"kernel_seconds lacks {missing}")
        if rec.get("status") == "ok" and sum(rec["kernel_seconds"].values()) > rec["wall_seconds"] * 1.001:
            problems.append("kernel seconds add up to more than the wall time")
    if rec.get("status") == "ok" and rec.get("measured_steps") != rec.get("steps", 0) - 1:
        problems.append("measured_steps must be steps - 1 (the first step is the warm-up)")
    return problems


def check_context(ctx):
    problems = [f"context lacks {k}" for k in CONTEXT if k not in ctx]
    problems += [f"context {k} is not {t.__name__}" for k, t in CONTEXT.items()
                 if k in ctx and not _typed(ctx[k], t)]
    if "cpu" in ctx:
        for k in ("model", "physical_cores", "logical_cpus", "isa", "caches"):
            if k not in ctx["cpu"]:
                problems.append(f"context cpu lacks {k}")
    if "build" in ctx and "cxx_flags" not in ctx["build"]:
        problems.append("context build lacks cxx_flags")
    if "openmp" in ctx and "observed_affinity" not in ctx["openmp"]:
        problems.append("context openmp lacks observed_affinity")
    if "catalogue" in ctx and not ctx["catalogue"].get("kernels"):
        problems.append("context catalogue lists no kernel")
    if "likwid" in ctx and not ctx["likwid"].get("counters_usable") and not ctx["likwid"].get("reason"):
        problems.append("context likwid: counters unusable but no reason given")
    return problems


def check_kernels(doc, kernels):
    """Google Benchmark JSON: names kernel/variant/tuning/threads:N with the rate counters."""
    problems = []
    benches = doc.get("benchmarks", [])
    if not benches:
        return ["kernels.json holds no benchmark"]
    for b in benches:
        if b.get("run_type") == "aggregate":  # mean/median/stddev/cv of repetitions: derived
            continue
        parts = b.get("name", "").split("/")
        if len(parts) < 4 or (kernels and parts[0] not in kernels) or not parts[3].startswith("threads:"):
            problems.append(f"kernels.json: unexpected name {b.get('name')!r}")
        for c in ("particles_per_second", "pairs_per_second", "candidates_per_second", "real_time"):
            if not _typed(b.get(c), float):
                problems.append(f"kernels.json {b.get('name')}: {c} missing")
    return problems


def check_directory(directory):
    directory = pathlib.Path(directory)
    problems = []
    runs = directory / "runs.jsonl"
    if not runs.exists():
        return [f"{runs} missing"]
    ctx_file = directory / "context.json"
    ctx = json.loads(ctx_file.read_text()) if ctx_file.exists() else {}
    kernels = [k["name"] for k in ctx.get("catalogue", {}).get("kernels", [])] or None
    records = []
    for n, line in enumerate(runs.read_text().splitlines(), 1):
        try:
            rec = json.loads(line)
        except json.JSONDecodeError as e:
            problems.append(f"runs.jsonl line {n}: not JSON ({e})")
            continue
        records.append(rec)
        problems += [f"runs.jsonl line {n}: {p}" for p in check_record(rec, kernels)]
    if not records:
        problems.append("runs.jsonl holds no record")
    # A sweep's points may share every setting but the one it varies: its label tells them apart.
    keys = [(r.get("scene"), r.get("variant"), r.get("tuning"), r.get("threads"), r.get("steps"),
             r.get("repeat"), (r.get("sweep") or {}).get("label")) for r in records]
    if len(set(keys)) != len(keys):
        problems.append("duplicate records")
    kernels_file = directory / "kernels.json"
    if kernels_file.exists():
        problems += check_kernels(json.loads(kernels_file.read_text()), kernels)
    if not ctx_file.exists():
        problems.append("context.json missing")
    else:
        problems += check_context(ctx)
    return problems


def main(argv):
    problems = check_directory(argv[1])
    for p in problems:
        print(f"INVALID: {p}")
    if not problems:
        print(f"{argv[1]}: records and context complete and valid")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
