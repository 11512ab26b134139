"""Checks a results directory: runs.jsonl records and context.json complete, typed, sane.

python -m analysis.schema RESULTS_DIR  -> exit 0 when valid, 1 with the problems listed, 2 when
a file cannot be read as JSON at all (no such directory, unreadable, not UTF-8, not JSON, a
record or document not a JSON object): one line on stderr naming the file and line. It lists
too what the analysis would refuse by the JSON Schemas in analysis/schemas/, which also document
the keys of the records, context.json and kernels.json that the analysis reads.
"""
import json
import math
import sys

from analysis.results import ResultsError, read_json_lines, read_object, results_directory, schema_problem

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
    """rec: a JSON object; kernels: the kernel table's names (context.json's catalogue) or None
    when unknown."""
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
    seconds = rec.get("kernel_seconds")
    if isinstance(seconds, dict):
        missing = [k for k in kernels or [] if k not in seconds]
        if missing:
            problems.append(f"kernel_seconds lacks {missing}")
        untyped = [k for k, v in seconds.items() if not _typed(v, float)]
        if untyped:
            problems.append(f"kernel_seconds {untyped} not numbers")
        elif (rec.get("status") == "ok" and _typed(rec.get("wall_seconds"), float)
              and sum(seconds.values()) > rec["wall_seconds"] * 1.001):
            problems.append("kernel seconds add up to more than the wall time")
    if rec.get("status") == "ok":
        measured, wall = rec.get("measured_steps"), rec.get("wall_seconds")
        if _typed(rec.get("steps"), int) and _typed(measured, int) and measured != rec["steps"] - 1:
            problems.append("measured_steps must be steps - 1 (the first step is the warm-up)")
        # A run of 1 step times its warm-up alone: an "ok" record must have measured something.
        if _typed(measured, int) and measured < 1:
            problems.append(f"measured_steps {measured} in an ok record: no step was measured")
        if _typed(wall, float) and wall <= 0:
            problems.append(f"wall_seconds {wall} in an ok record: no time was measured")
    return problems + _unreadable(rec, "run_record", problems)


def _unreadable(doc, name, problems, prefix=""):
    """What the analysis would refuse in doc (analysis/schemas/NAME.schema.json), unless a problem
    names its key."""
    found = schema_problem(doc, name)
    if not found or (found[0] and any(str(found[0][0]) in p for p in problems)):
        return []
    return [prefix + found[1]]


def check_context(ctx):
    """ctx: context.json's object."""
    problems = [f"context lacks {k}" for k in CONTEXT if k not in ctx]
    problems += [f"context {k} is not {t.__name__}" for k, t in CONTEXT.items()
                 if k in ctx and not _typed(ctx[k], t)]
    section = {k: ctx[k] for k, t in CONTEXT.items() if t is dict and isinstance(ctx.get(k), dict)}
    if "cpu" in section:
        for k in ("model", "physical_cores", "logical_cpus", "isa", "caches"):
            if k not in section["cpu"]:
                problems.append(f"context cpu lacks {k}")
    if "build" in section and "cxx_flags" not in section["build"]:
        problems.append("context build lacks cxx_flags")
    if "openmp" in section and "observed_affinity" not in section["openmp"]:
        problems.append("context openmp lacks observed_affinity")
    if "catalogue" in section and not section["catalogue"].get("kernels"):
        problems.append("context catalogue lists no kernel")
    if "likwid" in section and not section["likwid"].get("counters_usable") and not section["likwid"].get("reason"):
        problems.append("context likwid: counters unusable but no reason given")
    return problems + _unreadable(ctx, "context", problems, "context ")


def check_kernels(doc, kernels):
    """Google Benchmark JSON: names kernel/variant/tuning/threads:N with the rate counters."""
    problems = []
    benches = doc.get("benchmarks", [])
    if not isinstance(benches, list):
        return ["kernels.json benchmarks is not a list"]
    if not benches:
        return ["kernels.json holds no benchmark"]
    for n, b in enumerate(benches):
        if not isinstance(b, dict):
            problems.append(f"kernels.json benchmarks[{n}] is not an object")
            continue
        if b.get("run_type") == "aggregate":  # mean/median/stddev/cv of repetitions: derived
            continue
        parts = b.get("name", "").split("/") if isinstance(b.get("name", ""), str) else []
        if len(parts) < 4 or (kernels and parts[0] not in kernels) or not parts[3].startswith("threads:"):
            problems.append(f"kernels.json: unexpected name {b.get('name')!r}")
        for c in ("particles_per_second", "pairs_per_second", "candidates_per_second", "real_time"):
            if not _typed(b.get(c), float):
                problems.append(f"kernels.json {b.get('name')}: {c} missing")
    return problems


def _kernel_names(ctx):
    catalogue = ctx.get("catalogue")
    entries = catalogue.get("kernels") if isinstance(catalogue, dict) else None
    if not isinstance(entries, list):
        return None
    return [k["name"] for k in entries if isinstance(k, dict) and isinstance(k.get("name"), str)] or None


def check_directory(directory):
    """The problems found (empty when valid); ResultsError when a file cannot be read as JSON."""
    directory = results_directory(directory)
    problems = []
    runs = directory / "runs.jsonl"
    if not runs.exists():
        return [f"{runs} missing"]
    ctx_file = directory / "context.json"
    ctx = read_object(ctx_file) if ctx_file.exists() else {}
    kernels = _kernel_names(ctx)
    records = []
    for n, rec in read_json_lines(runs):
        records.append(rec)
        problems += [f"runs.jsonl line {n}: {p}" for p in check_record(rec, kernels)]
    if not records:
        problems.append("runs.jsonl holds no record")
    # A sweep's points may share every setting but the one it varies: its label tells them apart.
    keys = [json.dumps([r.get("scene"), r.get("variant"), r.get("tuning"), r.get("threads"), r.get("steps"),
                        r.get("repeat"), r["sweep"].get("label") if isinstance(r.get("sweep"), dict) else None],
                       default=str) for r in records]
    if len(set(keys)) != len(keys):
        problems.append("duplicate records")
    kernels_file = directory / "kernels.json"
    if kernels_file.exists():
        problems += check_kernels(read_object(kernels_file), kernels)
    if not ctx_file.exists():
        problems.append("context.json missing")
    else:
        problems += check_context(ctx)
    return problems


def main(argv):
    if len(argv) != 2:
        print("usage: python -m analysis.schema RESULTS_DIR", file=sys.stderr)
        return 2
    try:
        problems = check_directory(argv[1])
    except ResultsError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except OSError as e:  # a file that vanished or turned unreadable between two looks
        print(f"error: {e.filename or argv[1]}: {e.strerror or e}", file=sys.stderr)
        return 2
    for p in problems:
        print(f"INVALID: {p}")
    if not problems:
        print(f"{argv[1]}: records and context complete and valid")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
