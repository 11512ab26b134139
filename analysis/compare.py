"""Compares two results directories: the full runs (runs.jsonl) by the suite's ratio of medians
per matching configuration, changes beyond the measured noise marked; the kernel benchmarks
(kernels.json) by Google Benchmark's own tools/compare.py (Debian's libbenchmark-tools) and
its U test; a warning when the two contexts differ."""
from __future__ import annotations

import json
import math
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile

import pandas as pd

from analysis import stats
from analysis.results import CONFIG, Results

# A change counts when new/old departs from 1 by more than SIGMAS times the two medians'
# combined CV, and by at least MIN_CHANGE. Without repeats the noise is unmeasured and
# UNMEASURED_NOISE stands in: the same 2,000-step run on this shared VM spread by 16 %.
SIGMAS = 3.0
MIN_CHANGE = 0.02
UNMEASURED_NOISE = 0.10
SHOW_KERNELS = 20  # kernel benchmark changes listed, largest first
# Google Benchmark's comparison tool; MPS_GBENCH_COMPARE names another copy of it.
GBENCH_COMPARE = pathlib.Path(os.environ.get("MPS_GBENCH_COMPARE",
                                             "/usr/share/benchmark/compare.py"))
UTEST_ALPHA = 0.05  # the tool's default significance level
UTEST_OPTIMAL_REPETITIONS = 9  # below this its authors call the U test unreliable
CONTEXT_KEYS = [("cpu", "model"), ("cpu", "physical_cores"), ("build", "compiler"), ("build", "cxx_flags"),
                ("build", "build_type"), ("git", "commit"), ("git", "dirty"), ("os", "host")]


def context_differences(old: Results, new: Results) -> list[str]:
    out = []
    for section, key in CONTEXT_KEYS:
        a = old.context.get(section, {}).get(key)
        b = new.context.get(section, {}).get(key)
        if a != b:
            out.append(f"{section}.{key}: {a} -> {b}")
    return out


def threshold(cv_old: float, cv_new: float) -> tuple[float, bool]:
    """The relative change that counts, and whether it rests on measured noise."""
    if math.isnan(cv_old) or math.isnan(cv_new):
        return UNMEASURED_NOISE, False
    return max(SIGMAS * math.hypot(cv_old, cv_new), MIN_CHANGE), True


def compare_runs(old: Results, new: Results) -> pd.DataFrame:
    a, b = stats.summarize(old), stats.summarize(new)
    merged = a.merge(b, on=CONFIG, suffixes=("_old", "_new"))
    rows = []
    for r in merged.itertuples():
        limit, measured = threshold(r.cv_old, r.cv_new)
        ratio = r.median_new / r.median_old
        rows.append({**{k: getattr(r, k) for k in CONFIG}, "old": r.median_old, "new": r.median_new,
                     "ratio": ratio, "threshold": limit, "noise_measured": measured,
                     "significant": abs(ratio - 1) > limit})
    return pd.DataFrame(rows)


def gbench_compare(old: pathlib.Path, new: pathlib.Path) -> tuple[str, list[dict]]:
    """Google Benchmark's tools/compare.py on two kernels.json files: its table as printed and
    its per-benchmark difference report (measurements per repetition, U test where it ran)."""
    if not GBENCH_COMPARE.exists():
        raise FileNotFoundError(f"{GBENCH_COMPARE} (Debian package libbenchmark-tools; "
                                "`make setup`)")
    with tempfile.TemporaryDirectory() as tmp:
        dump = pathlib.Path(tmp) / "difference.json"
        command = [sys.executable, str(GBENCH_COMPARE), "--no-color", "--alpha", str(UTEST_ALPHA),
                   "-d", str(dump), "benchmarks", str(old.resolve()), str(new.resolve())]
        done = subprocess.run(command, capture_output=True, text=True, cwd=GBENCH_COMPARE.parent)
        if done.returncode != 0:
            why = done.stderr.strip() or done.stdout.strip()
            raise RuntimeError(f"{GBENCH_COMPARE} failed: {why}")
        return done.stdout, json.loads(dump.read_text())


def kernel_changes(report: list[dict]) -> pd.DataFrame:
    """One row per benchmark of the tool's difference report (aggregates left out): the ratio
    of the median times, new over old; the U test's p-value where it ran; significant when the
    U test rejects equality with the repetitions it needs, else (too few repetitions) when the
    ratio departs from 1 by more than the noise assumed for unmeasured CVs; at least MIN_CHANGE
    either way."""
    rows = []
    for b in report:
        if b.get("run_type") == "aggregate" or not b.get("measurements"):
            continue
        old = statistics.median(m["real_time"] for m in b["measurements"])
        new = statistics.median(m["real_time_other"] for m in b["measurements"])
        if old <= 0 or new <= 0:
            continue
        utest = b.get("utest") or {}
        ratio = new / old
        decided = bool(utest.get("have_optimal_repetitions"))
        if decided:
            beyond = utest["time_pvalue"] < UTEST_ALPHA
        else:
            beyond = abs(ratio - 1) > UNMEASURED_NOISE
        rows.append({"benchmark": b["name"].removesuffix("/real_time"), "old": old, "new": new,
                     "time_unit": b.get("time_unit", "ns"), "ratio": ratio,
                     "pvalue": utest.get("time_pvalue", math.nan), "utest_decided": decided,
                     "significant": beyond and abs(ratio - 1) >= MIN_CHANGE})
    return pd.DataFrame(rows)


def describe(ratio: float) -> str:
    return f"{1 / ratio:.2f}x faster" if ratio < 1 else f"{ratio:.2f}x slower"


def run(old: Results, new: Results, out=print) -> int:
    """Prints the comparison; returns how many changes exceed the noise."""
    for d in context_differences(old, new):
        out(f"WARNING: contexts differ: {d}")
    runs = compare_runs(old, new)
    out(f"full runs (runs.jsonl): {old.directory.name} -> {new.directory.name}, compared by the "
        f"suite's ratio of medians: {len(runs)} matching configurations")
    if runs.empty:
        out("  no configuration in common")
    flagged = 0
    for r in runs.itertuples():
        mark = "  CHANGED" if r.significant else ""
        noise = f"noise {r.threshold:.1%}" + ("" if r.noise_measured else " assumed: single runs")
        out(f"  {r.scene} {r.variant}/{r.tuning}/{r.threads} {r.precision} {r.steps} steps: "
            f"{r.old:.3f} s -> {r.new:.3f} s, ratio {r.ratio:.3f} ({describe(r.ratio)}; {noise}){mark}")
        flagged += bool(r.significant)
    old_file, new_file = old.directory / "kernels.json", new.directory / "kernels.json"
    if not (old_file.exists() and new_file.exists()):
        return flagged
    try:
        table, report = gbench_compare(old_file, new_file)
    except (FileNotFoundError, RuntimeError) as e:
        out(f"kernel benchmarks: not compared: {e}")
        return flagged
    out(f"kernel benchmarks: {old_file} -> {new_file}, compared by Google Benchmark's "
        f"tools/compare.py ({GBENCH_COMPARE}): Time and CPU columns are (new - old) / old")
    out(table.rstrip("\n"))
    kernels = kernel_changes(report)
    if kernels.empty:
        out("  no kernel benchmark in common")
        return flagged
    changed = kernels[kernels["significant"]]
    gm = math.exp(kernels["ratio"].apply(math.log).mean())
    decided = int(kernels["utest_decided"].sum())
    out(f"kernel benchmarks: {len(kernels)} matching, geometric mean ratio {gm:.3f}; "
        f"{len(changed)} beyond the noise ({decided} by the U test at p < {UTEST_ALPHA} with "
        f"{UTEST_OPTIMAL_REPETITIONS}+ repetitions, the others by {UNMEASURED_NOISE:.0%} "
        "assumed noise)")
    # The largest changes first; a long tail of them says more as a count than as lines.
    changed = changed.assign(size=changed["ratio"].apply(lambda x: abs(math.log(x))))
    for r in changed.sort_values("size", ascending=False).head(SHOW_KERNELS).itertuples():
        test = (f"U test p = {r.pvalue:.4f}" if r.utest_decided
                else f"noise {UNMEASURED_NOISE:.0%} assumed")
        out(f"  {r.benchmark}: {r.old:.4g} {r.time_unit} -> {r.new:.4g} {r.time_unit} "
            f"({describe(r.ratio)}; {test})  CHANGED")
    if len(changed) > SHOW_KERNELS:
        out(f"  ... and {len(changed) - SHOW_KERNELS} more (the {SHOW_KERNELS} largest shown)")
    flagged += len(changed)
    return flagged
