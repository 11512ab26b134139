"""Loads a results directory (runs.jsonl, kernels.json, context.json) into tidy DataFrames."""
from __future__ import annotations

import functools
import json
import math
import os
import pathlib
import re
import subprocess
from dataclasses import dataclass, field

import jsonschema
import numpy as np
import pandas as pd
from jsonschema.exceptions import best_match

ROOT = pathlib.Path(__file__).resolve().parents[1]
# A configuration: what must match for two measurements to be repeats of each other.
CONFIG = ["scene", "variant", "tuning", "precision", "threads", "steps"]
KERNEL_CONFIG = ["kernel", "variant", "tuning", "threads"]
BASELINE = "aos_serial"  # every speed-up is over the textbook's serial AoS code
_TIME_UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
# The status the loader gives an "ok" record that timed no step (measured_steps < 1 or
# wall_seconds 0: `mps bench --steps 1` runs the warm-up step only). Every median, table and
# figure takes status "ok" alone, so such a record counts nowhere but in the report's tally.
NOT_MEASURED = "not measured"


class ResultsError(Exception):
    """A results directory that cannot be analysed: the file, the line where one applies, and why."""

    def __init__(self, message: str, path=None, line: int | None = None):
        self.message, self.path, self.line = message, path, line
        where = "" if path is None else f"{path} line {line}: " if line is not None else f"{path}: "
        super().__init__(where + message)


# Schemas (analysis/schemas/*.schema.json, JSON Schema 2020-12): what the analysis reads of a
# record or document, checked once when loading so that no wrong type reaches pandas. Two rules
# are stricter than the standard: "integer" refuses 2.0 (the standard takes it), and
# "format": "finite" is asserted: it refuses NaN and Infinity, which Python's json module reads.
SCHEMAS = pathlib.Path(__file__).resolve().parent / "schemas"
_TYPE_NAMES = {"string": "a string", "integer": "an integer", "number": "a number", "boolean": "true or false",
               "object": "a JSON object", "array": "a list", "null": "null"}
_FORMATS = jsonschema.FormatChecker(formats=())


@_FORMATS.checks("finite")
def _finite(value) -> bool:
    """A number must be finite and fit a double; any other value is the type's business."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return True
    try:
        return math.isfinite(value)
    except OverflowError:  # an integer beyond a double's range
        return False


_Validator = jsonschema.validators.extend(
    jsonschema.Draft202012Validator,
    type_checker=jsonschema.Draft202012Validator.TYPE_CHECKER.redefine(
        "integer", lambda _, value: isinstance(value, int) and not isinstance(value, bool)))


@functools.cache
def validator(name: str):
    """The validator of analysis/schemas/NAME.schema.json (run_record, context, kernels)."""
    schema = json.loads((SCHEMAS / f"{name}.schema.json").read_text(encoding="utf-8"))
    return _Validator(schema, format_checker=_FORMATS)


def _describe(value) -> str:
    if value is None:
        return "null"
    kinds = {bool: "a boolean", str: "a string", int: "an integer", float: "a number", list: "a list",
             dict: "a JSON object"}
    text = json.dumps(value)
    return kinds.get(type(value), type(value).__name__) + (f" ({text})" if len(text) <= 40 else "")


def _key(path) -> str:
    return "".join(f"[{p}]" if isinstance(p, int) else (f".{p}" if i else p) for i, p in enumerate(path))


def _expected(schema: dict) -> str:
    """What a schema's "type" (and "format": "finite") asks for, in words."""
    types = schema.get("type", [])
    return " or ".join("a finite number" if t == "number" and schema.get("format") == "finite" else _TYPE_NAMES[t]
                       for t in ([types] if isinstance(types, str) else types))


def explain(error: jsonschema.ValidationError, what: str = "record", skip: int = 0) -> str:
    """A validation error in words: the key path (its first skip keys left out; what names the
    value itself) and what is wrong with it."""
    path = tuple(error.absolute_path)[skip:]
    where = _key(path) if path else what
    if error.validator == "required":
        return f"{where} lacks {[k for k in error.validator_value if k not in error.instance]}"
    if error.validator in ("type", "format"):
        return f"{where} is {_describe(error.instance)}, not {_expected(error.schema)}"
    return f"{where}: {error.message}"


def schema_error(value, name: str) -> jsonschema.ValidationError | None:
    """The most telling way value departs from the schema NAME (jsonschema's best match), or None."""
    return best_match(validator(name).iter_errors(value))


def schema_problem(value, name: str, what: str = "record") -> tuple[tuple, str] | None:
    """Where value departs from the schema NAME and how: (key path, message), else None."""
    error = schema_error(value, name)
    return None if error is None else (tuple(error.absolute_path), explain(error, what))


def results_directory(directory) -> pathlib.Path:
    """The path as a results directory, or ResultsError when it is none."""
    directory = pathlib.Path(directory)
    if not directory.exists():
        raise ResultsError("no such directory", directory)
    if not directory.is_dir():
        raise ResultsError("not a directory (a results directory was expected)", directory)
    return directory


def _read_bytes(path: pathlib.Path) -> bytes:
    try:
        return path.read_bytes()
    except IsADirectoryError:
        raise ResultsError("a directory, not a file", path) from None
    except PermissionError:
        raise ResultsError("cannot be read: permission denied", path) from None
    except OSError as e:
        raise ResultsError(f"cannot be read: {e.strerror or e}", path) from None


def _decode(path: pathlib.Path, data: bytes, line: int | None = None) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        start = data.rfind(b"\n", 0, e.start) + 1
        line = line if line is not None else data.count(b"\n", 0, e.start) + 1
        raise ResultsError(f"not UTF-8 text (byte 0x{data[e.start]:02x} at column {e.start - start + 1})",
                           path, line) from None


def _excerpt(text: str, width: int = 60) -> str:
    text = text.strip()
    return text if len(text) <= width else text[:width] + "..."


def _not_json(path, e: json.JSONDecodeError, text: str, line: int, cut_short: bool = False) -> ResultsError:
    """The decoder's complaint, with "(cut short?)" when the text ends where the parse failed."""
    cut_short = cut_short or e.pos >= len(text.rstrip()) or e.msg.startswith("Unterminated string")
    source = text.splitlines()[e.lineno - 1] if text.splitlines() else ""
    at = "" if e.msg.endswith(" at") else " at"
    return ResultsError(f"not JSON{' (cut short?)' if cut_short else ''}: {e.msg}{at} column {e.colno}: "
                        f"{_excerpt(source)}", path, line)


def read_json(path) -> object:
    """A JSON document (context.json, kernels.json); ResultsError names the file and line."""
    path = pathlib.Path(path)
    text = _decode(path, _read_bytes(path))
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        if not text.strip():
            raise ResultsError("empty file (not JSON)", path) from None
        raise _not_json(path, e, text, e.lineno, cut_short=not text.rstrip().endswith(("}", "]"))) from None


def read_object(path) -> dict:
    """A JSON document that must be an object."""
    doc = read_json(path)
    if not isinstance(doc, dict):
        raise ResultsError(f"not a JSON object but {_describe(doc)}", path)
    return doc


def read_json_lines(path) -> list[tuple[int, dict]]:
    """runs.jsonl: (line number, record) for every non-blank line; each line must be a JSON object."""
    path = pathlib.Path(path)
    data = _read_bytes(path)
    lines = data.split(b"\n")
    last = max((n for n, raw in enumerate(lines, 1) if raw.strip()), default=0)
    records = []
    for n, raw in enumerate(lines, 1):
        if not raw.strip():
            continue
        text = _decode(path, raw, n)
        try:
            rec = json.loads(text)
        except json.JSONDecodeError as e:
            raise _not_json(path, e, text, n, cut_short=n == last and not data.endswith(b"\n")) from None
        if not isinstance(rec, dict):
            raise ResultsError(f"a record must be a JSON object, not {_describe(rec)}", path, n)
        records.append((n, rec))
    return records


def _line_of(text: str, path: tuple) -> int | None:
    """The line of a key path in a JSON text (found by its keys in order; up to the first list index)."""
    pos, found = 0, None
    for key in path:
        if isinstance(key, int):
            break
        m = re.compile(re.escape(json.dumps(key)) + r"\s*:").search(text, pos)
        if not m:
            break
        pos, found = m.end(), m.start()
    return None if found is None else text.count("\n", 0, found) + 1


def check_document(path, doc, name: str, text: str | None = None):
    """ResultsError, with the key path and, when it can be found, its line, if doc departs from
    the schema NAME."""
    problem = schema_problem(doc, name, what="the document")
    if problem:
        keys, message = problem
        text = text if text is not None else _read_bytes(pathlib.Path(path)).decode("utf-8", "replace")
        raise ResultsError(message, path, _line_of(text, keys) if keys else None)


@dataclass
class Results:
    directory: pathlib.Path
    context: dict
    catalogue: dict  # kernels (with cost models), variants, tunings, in table order
    runs: pd.DataFrame  # one row per full run (repeats apart), every status (NOT_MEASURED among them)
    kernel_benchmarks: pd.DataFrame = field(default_factory=pd.DataFrame)

    @property
    def kernels(self) -> list[str]:
        return [k["name"] for k in self.catalogue["kernels"]]

    def variant_info(self, name: str) -> dict:
        """A variant's catalogue entry; name@TARGET (a Highway variant at a forced target) is its variant's."""
        base = name.split(":", 1)[0].split("@", 1)[0]
        return next((v for v in self.catalogue.get("variants", []) if v["name"] == base), {})

    def default_tuning(self, variant: str) -> str | None:
        return self.variant_info(variant).get("default_tuning")

    def variants(self) -> list[str]:
        """Variants present in the data: the baseline first, then slowest to fastest at 1 thread
        (median seconds per step), so every figure reads left to right the same way."""
        seen = set(self.runs["variant"]) | set(self.kernel_benchmarks.get("variant", []))
        ok = self.runs[(self.runs["status"] == "ok") & (self.runs["threads"] == 1)]
        speed = ok.groupby("variant")["seconds_per_step"].median().to_dict()
        return sorted(seen, key=lambda v: (v != BASELINE, -speed.get(v, 0.0), v))

    def footnote(self) -> str:
        """Machine, build and commit, for every figure."""
        c = self.context
        cpu, build, git = c.get("cpu", {}), c.get("build", {}), c.get("git", {})
        commit = (git.get("commit") or "unknown")[:10] + (" (uncommitted changes)" if git.get("dirty") else "")
        host = c.get("os", {}).get("host", "?")
        return (f"{host}: {cpu.get('model', '?')}, {cpu.get('physical_cores', '?')} cores  |  "
                f"{build.get('compiler', '?')} {build.get('cxx_flags', '')}  |  commit {commit}  |  "
                f"{c.get('date', '?')[:10]}  |  {self.directory.name}")


def _catalogue(context: dict, kernel_names: list[str]) -> dict:
    """The kernel/variant/tuning tables: from context.json, else from this build's `mps list`."""
    if "catalogue" in context:
        return context["catalogue"]
    binary = pathlib.Path(os.environ.get("MPS_BUILD_DIR", ROOT / "build")) / "mps"
    if binary.exists():
        try:
            out = subprocess.run([str(binary), "list", "--json"], capture_output=True, text=True,
                                 timeout=60, check=True).stdout
            return json.loads(out)
        except (subprocess.SubprocessError, json.JSONDecodeError):
            pass
    # Older results without a catalogue and no build: names as found, no cost models.
    return {"kernels": [{"name": k} for k in kernel_names], "variants": [], "tunings": []}


def _sweep_details(rec: dict) -> dict:
    """The label, group and options of a sweep point (older dt sweeps lack most: defaults)."""
    sweep = rec.get("sweep", {})
    factor = sweep.get("factor")
    label = sweep.get("label") or (f"dt x{factor:g}" if factor is not None else "")
    terms = sweep.get("terms", {})
    l2 = rec.get("pressure_l2_reference", [])
    return {
        "sweep_label": label,
        "sweep_group": sweep.get("group", 0),
        "sweep_reference": sweep.get("reference"),
        "origin_offset": max((abs(v) for v in sweep.get("origin", [0.0])), default=0.0),
        "viscosity_term": terms.get("viscosity", True),
        "collision_term": terms.get("collision", True),
        "skip_dry_walls": sweep.get("skip_dry_walls", False),
        # Pressure field against the group's reference at fixed times: (time, relative L2)
        # particle by particle, and of the field averaged over cubes of 4 l0 ("cells").
        "pressure_l2": [(p["time"], _number(p["relative_l2"])) for p in l2],
        "pressure_l2_cells": [(p["time"], _number(p.get("relative_l2_cells"))) for p in l2],
        "pressure_l2_final": _number(l2[-1]["relative_l2"]) if l2 else np.nan,
        "pressure_l2_cells_final": _number(l2[-1].get("relative_l2_cells")) if l2 else np.nan,
    }


def _number(value) -> float:
    return np.nan if value is None else float(value)


REQUIRED_MEASURED = ("wall_seconds", "measured_steps")  # an "ok" record's times


def check_record(path, line: int, rec: dict) -> dict:
    """The record when the analysis can read it: the keys it uses of the right types, an "ok"
    record with its times; else ResultsError naming the file, the line and the key."""
    problem = schema_problem(rec, "run_record")
    if problem:
        raise ResultsError(problem[1], path, line)
    if rec["status"] == "ok":
        missing = [k for k in REQUIRED_MEASURED if k not in rec]
        if missing:
            raise ResultsError(f"an ok record lacks {missing}", path, line)
    if rec["threads"] < 1:
        raise ResultsError(f"threads is {rec['threads']}, not a positive count", path, line)
    for k in ("wall_seconds", "warmup_seconds"):
        if rec.get(k, 0) < 0:
            raise ResultsError(f"{k} is {rec[k]}, a negative time", path, line)
    return rec


def not_measured(rec: dict) -> bool:
    """An "ok" record that timed no step: no median may take it."""
    return rec["status"] == "ok" and (rec["measured_steps"] < 1 or rec["wall_seconds"] == 0)


def _mpi_counters(rec: dict) -> dict:
    """A hybrid MPI run's decomposition, from its per-rank counters (NaN for other runs): the
    halo's share of the particles a rank holds (the largest over ranks), bytes sent a step (all
    ranks), the largest rank's seconds waiting, in transfer and in set-up, and the largest over
    the mean of the ranks' compute seconds."""
    c = rec.get("counters") or {}
    ranks = int(c.get("ranks", 0))
    if ranks < 1 or "rank0_particles" not in c:
        return {k: np.nan for k in ("halo_share", "bytes_per_step", "wait_seconds", "transfer_seconds",
                                    "setup_seconds", "compute_imbalance")}
    # One rank exchanges nothing: its halo, bytes and waits are zero.
    per = {name: [float(c.get(f"rank{r}_{name}", np.nan)) for r in range(ranks)]
           for name in ("particles", "halo_particles", "bytes_sent_per_step", "wait_seconds",
                        "transfer_seconds", "setup_seconds", "compute_seconds")}
    halo = [h / (p + h) if p + h > 0 else np.nan for p, h in zip(per["particles"], per["halo_particles"])]
    compute = per["compute_seconds"]
    mean = sum(compute) / ranks
    return {"halo_share": max(halo), "bytes_per_step": sum(per["bytes_sent_per_step"]),
            "wait_seconds": max(per["wait_seconds"]), "transfer_seconds": max(per["transfer_seconds"]),
            "setup_seconds": max(per["setup_seconds"]),
            "compute_imbalance": max(compute) / mean if mean > 0 else np.nan}


def _runs_frame(records: list[dict], kernels: list[str]) -> pd.DataFrame:
    """One row per record (already checked by check_record)."""
    rows = []
    for rec in records:
        unmeasured = not_measured(rec)
        measured = rec.get("measured_steps", 0)
        wall = rec.get("wall_seconds", np.nan)
        sweep, front = rec.get("sweep", {}), rec.get("front", {})
        ranks = rec.get("ranks", 1)
        row = {
            **{k: rec.get(k) for k in CONFIG},
            # A hybrid MPI variant's runs at R > 1 ranks are configurations of their own: variant:R.
            "variant": rec["variant"] + (f":{ranks}" if ranks > 1 else ""),
            "ranks": ranks,
            **_mpi_counters(rec),
            "precision": rec.get("precision", "fp64"),
            "target": rec.get("target", ""),  # the instruction set it ran (a Highway variant's target)
            "repeat": rec.get("repeat", 0),
            "status": NOT_MEASURED if unmeasured else rec["status"],
            "message": (f"no measured step (measured_steps {measured}, wall_seconds {wall:g}): "
                        "only the warm-up step ran" if unmeasured else rec.get("message") or ""),
            "particles": _number(rec.get("particles")),
            "warmup_seconds": rec.get("warmup_seconds", np.nan),
            "measured_steps": measured if measured >= 1 else np.nan,
            "wall_seconds": wall,
            # The whole run as the paper times it: the warm-up step plus the measured ones.
            "seconds": wall + rec.get("warmup_seconds", 0.0),
            "seconds_per_step": wall / measured if measured >= 1 and not unmeasured else np.nan,
            **{k: _number(rec.get(k)) for k in ("particle_steps_per_second", "pairs_per_second",
                                                "candidates_per_second", "ghosts")},
            "checksum": rec.get("checksum", ""),
            # mps sweep: what varied and the surge-front errors (absent from bench records)
            "sweep_kind": sweep.get("kind", ""),
            "sweep_factor": _number(sweep.get("factor")),
            "dt": sweep.get("dt", np.nan),
            "spacing": sweep.get("spacing", np.nan),
            "front_error_experiment": _number(front.get("mean_error_experiment")),
            "front_difference_reference": _number(front.get("mean_difference_reference")),
            "front_max_difference_l0": _number(front.get("max_difference_reference_l0")),
            "unstable_step": _number(rec.get("unstable_step")),
            **_sweep_details(rec),
        }
        seconds = rec.get("kernel_seconds", {})
        pairs = rec.get("in_range_pairs_per_step", {})
        for k in kernels:
            row[f"seconds_{k}"] = seconds.get(k, np.nan)
            row[f"pairs_per_step_{k}"] = pairs.get(k, np.nan)
        rows.append(row)
    frame = pd.DataFrame(rows)
    frame["pairs_per_step"] = frame[[f"pairs_per_step_{k}" for k in kernels]].sum(axis=1, min_count=1)
    for col in ("threads", "steps", "repeat", "ranks"):
        frame[col] = frame[col].astype(int)
    return frame


def _entry_error(path, text: str, i: int, entry: dict, message: str) -> ResultsError:
    """ResultsError about kernels.json's benchmarks[i], at the line of its name when found."""
    name = entry.get("name")
    m = re.search(r'"name"\s*:\s*' + re.escape(json.dumps(name)), text) if isinstance(name, str) else None
    return ResultsError(f"benchmarks[{i}]: {message}", path, text.count("\n", 0, m.start()) + 1 if m else None)


def _kernel_frame(path: pathlib.Path, doc: dict, text: str) -> pd.DataFrame:
    """Google Benchmark JSON, names kernel/variant/tuning/threads:N[/real_time]: one row per
    benchmark, the median over its repetitions and their CV (NaN for a single measurement)."""
    error = schema_error(doc, "kernels")
    if error is not None:
        keys = tuple(error.absolute_path)
        if len(keys) >= 2 and keys[0] == "benchmarks" and isinstance(doc["benchmarks"][keys[1]], dict):
            raise _entry_error(path, text, keys[1], doc["benchmarks"][keys[1]], explain(error, "the entry", skip=2))
        raise ResultsError(explain(error, "the document"), path, _line_of(text, keys) if keys else None)
    rows, cvs = [], {}
    for i, b in enumerate(doc["benchmarks"]):
        def fail(message, b=b, i=i):
            return _entry_error(path, text, i, b, message)
        if b.get("error_occurred"):
            continue
        parts = b["name"].split("/")
        if len(parts) < 4 or not re.fullmatch(r"threads:\d+", parts[3]):
            raise fail(f"unexpected benchmark name {b['name']!r} (kernel/variant/tuning/threads:N)")
        if "real_time" not in b:
            raise fail("no real_time")
        if b.get("time_unit", "ns") not in _TIME_UNITS:
            raise fail(f"time_unit {b['time_unit']!r}, not one of {sorted(_TIME_UNITS)}")
        key = (parts[0], parts[1], parts[2], int(parts[3].split(":")[1]))
        if b.get("run_type") == "aggregate":  # the iterations carry the same information
            if b.get("aggregate_name") == "cv":
                cvs[key] = b["real_time"]
            continue
        unit = _TIME_UNITS[b.get("time_unit", "ns")]
        rows.append({**dict(zip(KERNEL_CONFIG, key)), "seconds": b["real_time"] * unit,
                     "iterations": _number(b.get("iterations")),
                     **{c: _number(b.get(c)) for c in ("particles_per_second", "pairs_per_second",
                                                       "candidates_per_second", "flops_per_second",
                                                       "bytes_per_second")}})
    frame = pd.DataFrame(rows)
    if frame.empty:
        return frame
    groups = frame.groupby(KERNEL_CONFIG, as_index=False, sort=False)
    out = groups.median()
    out["repetitions"] = groups.size()["size"].to_numpy()
    spread = groups["seconds"].agg(lambda x: x.std() / x.mean() if len(x) > 1 else np.nan)["seconds"]
    out["cv"] = [cvs.get(tuple(k), s) for k, s in zip(out[KERNEL_CONFIG].itertuples(index=False), spread)]
    return out


def read_context(path: pathlib.Path) -> dict:
    """context.json, checked against analysis/schemas/context.schema.json."""
    context = read_object(path)
    check_document(path, context, "context")
    return context


def load(directory) -> Results:
    """A results directory; ResultsError (file, line, why) when a file in it cannot be analysed."""
    directory = results_directory(directory)
    runs_file = directory / "runs.jsonl"
    if not runs_file.exists():
        raise ResultsError("no runs.jsonl (not a results directory of `mps bench`)", directory)
    lines = read_json_lines(runs_file)
    if not lines:
        raise ResultsError("no record (empty file)" if not _read_bytes(runs_file).strip() else "no record",
                           runs_file)
    records = [check_record(runs_file, n, rec) for n, rec in lines]
    context_file = directory / "context.json"
    context = read_context(context_file) if context_file.exists() else {}
    names = sorted({k for r in records for k in r.get("kernel_seconds", {})})
    catalogue = _catalogue(context, names)
    known = {k["name"] for k in catalogue["kernels"]}
    catalogue = {**catalogue, "kernels": catalogue["kernels"] + [{"name": k} for k in names if k not in known]}
    kernels = [k["name"] for k in catalogue["kernels"]]
    bench_file = directory / "kernels.json"
    kernel_benchmarks = pd.DataFrame()
    if bench_file.exists():
        doc = read_object(bench_file)
        kernel_benchmarks = _kernel_frame(bench_file, doc, _read_bytes(bench_file).decode("utf-8"))
    return Results(directory, context, catalogue, _runs_frame(records, kernels), kernel_benchmarks)


def latest(parent) -> pathlib.Path:
    """The newest results directory under parent (names start with a UTC time stamp)."""
    parent = results_directory(parent)
    candidates = sorted(p.parent for p in parent.glob("*/runs.jsonl"))
    if not candidates:
        raise ResultsError("no results directory with a runs.jsonl here", parent)
    return candidates[-1]
