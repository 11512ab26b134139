"""Loads a results directory (runs.jsonl, kernels.json, context.json) into tidy DataFrames."""
from __future__ import annotations

import json
import os
import pathlib
import subprocess
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

ROOT = pathlib.Path(__file__).resolve().parents[1]
# A configuration: what must match for two measurements to be repeats of each other.
CONFIG = ["scene", "variant", "tuning", "precision", "threads", "steps"]
KERNEL_CONFIG = ["kernel", "variant", "tuning", "threads"]
BASELINE = "aos_serial"  # every speed-up is over the textbook's serial AoS code
_TIME_UNITS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


class ResultsError(Exception):
    """A results directory that cannot be analysed; the message says why."""


@dataclass
class Results:
    directory: pathlib.Path
    context: dict
    catalogue: dict  # kernels (with cost models), variants, tunings, in table order
    runs: pd.DataFrame  # one row per full run (repeats apart), every status
    kernel_benchmarks: pd.DataFrame = field(default_factory=pd.DataFrame)

    @property
    def kernels(self) -> list[str]:
        return [k["name"] for k in self.catalogue["kernels"]]

    def variant_info(self, name: str) -> dict:
        """A variant's catalogue entry; name@TARGET (a Highway variant at a forced target) is its variant's."""
        base = name.split("@", 1)[0]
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


def _read_records(path: pathlib.Path) -> list[dict]:
    records = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError as e:
            raise ResultsError(f"{path} line {n}: not JSON ({e})") from None
    return records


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


def _runs_frame(records: list[dict], kernels: list[str]) -> pd.DataFrame:
    rows = []
    for rec in records:
        missing = [k for k in ("scene", "variant", "tuning", "threads", "steps", "status") if k not in rec]
        if missing:
            raise ResultsError(f"runs.jsonl: a record lacks {missing}: {json.dumps(rec)[:200]}")
        measured = rec.get("measured_steps") or np.nan
        wall = rec.get("wall_seconds", np.nan)
        row = {
            **{k: rec.get(k) for k in CONFIG},
            "precision": rec.get("precision", "fp64"),
            "target": rec.get("target", ""),  # the instruction set it ran (a Highway variant's target)
            "repeat": rec.get("repeat", 0),
            "status": rec["status"],
            "message": rec.get("message", ""),
            "particles": rec.get("particles", np.nan),
            "warmup_seconds": rec.get("warmup_seconds", np.nan),
            "measured_steps": measured,
            "wall_seconds": wall,
            # The whole run as the paper times it: the warm-up step plus the measured ones.
            "seconds": wall + rec.get("warmup_seconds", 0.0),
            "seconds_per_step": wall / measured,
            "particle_steps_per_second": rec.get("particle_steps_per_second", np.nan),
            "pairs_per_second": rec.get("pairs_per_second", np.nan),
            "candidates_per_second": rec.get("candidates_per_second", np.nan),
            "ghosts": rec.get("ghosts", np.nan),
            "checksum": rec.get("checksum", ""),
            # mps sweep: what varied and the surge-front errors (absent from bench records)
            "sweep_kind": rec.get("sweep", {}).get("kind", ""),
            "sweep_factor": _number(rec.get("sweep", {}).get("factor")),
            "dt": rec.get("sweep", {}).get("dt", np.nan),
            "spacing": rec.get("sweep", {}).get("spacing", np.nan),
            "front_error_experiment": _number(rec.get("front", {}).get("mean_error_experiment")),
            "front_difference_reference": _number(rec.get("front", {}).get("mean_difference_reference")),
            "front_max_difference_l0": _number(rec.get("front", {}).get("max_difference_reference_l0")),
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
    for col in ("threads", "steps", "repeat"):
        frame[col] = frame[col].astype(int)
    return frame


def _kernel_frame(doc: dict) -> pd.DataFrame:
    """Google Benchmark JSON, names kernel/variant/tuning/threads:N[/real_time]: one row per
    benchmark, the median over its repetitions and their CV (NaN for a single measurement)."""
    rows, cvs = [], {}
    for b in doc.get("benchmarks", []):
        if b.get("error_occurred"):
            continue
        parts = b["name"].split("/")
        if len(parts) < 4 or not parts[3].startswith("threads:"):
            raise ResultsError(f"kernels.json: unexpected benchmark name {b['name']!r}")
        key = (parts[0], parts[1], parts[2], int(parts[3].split(":")[1]))
        if b.get("run_type") == "aggregate":  # the iterations carry the same information
            if b.get("aggregate_name") == "cv":
                cvs[key] = b["real_time"]
            continue
        unit = _TIME_UNITS[b.get("time_unit", "ns")]
        rows.append({**dict(zip(KERNEL_CONFIG, key)), "seconds": b["real_time"] * unit,
                     "iterations": b.get("iterations", np.nan),
                     **{c: b.get(c, np.nan) for c in ("particles_per_second", "pairs_per_second",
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


def load(directory) -> Results:
    directory = pathlib.Path(directory)
    runs_file = directory / "runs.jsonl"
    if not directory.is_dir():
        raise ResultsError(f"{directory}: no such directory")
    if not runs_file.exists():
        raise ResultsError(f"{directory}: no runs.jsonl (not a results directory of `mps bench`)")
    records = _read_records(runs_file)
    if not records:
        raise ResultsError(f"{runs_file}: no record")
    context_file = directory / "context.json"
    context = json.loads(context_file.read_text()) if context_file.exists() else {}
    names = sorted({k for r in records for k in r.get("kernel_seconds", {})})
    catalogue = _catalogue(context, names)
    known = {k["name"] for k in catalogue["kernels"]}
    catalogue = {**catalogue, "kernels": catalogue["kernels"] + [{"name": k} for k in names if k not in known]}
    kernels = [k["name"] for k in catalogue["kernels"]]
    bench_file = directory / "kernels.json"
    kernel_benchmarks = _kernel_frame(json.loads(bench_file.read_text())) if bench_file.exists() else pd.DataFrame()
    return Results(directory, context, catalogue, _runs_frame(records, kernels), kernel_benchmarks)


def latest(parent) -> pathlib.Path:
    """The newest results directory under parent (names start with a UTC time stamp)."""
    candidates = sorted(p.parent for p in pathlib.Path(parent).glob("*/runs.jsonl"))
    if not candidates:
        raise ResultsError(f"no results directory with a runs.jsonl under {parent}")
    return candidates[-1]
