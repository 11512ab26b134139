"""Compares two results directories: ratio of medians per matching configuration, changes
beyond the measured noise marked, and a warning when the two contexts differ."""
from __future__ import annotations

import math

import pandas as pd

from analysis import stats
from analysis.results import CONFIG, KERNEL_CONFIG, Results

# A change counts when new/old departs from 1 by more than SIGMAS times the two medians'
# combined CV, and by at least MIN_CHANGE. Without repeats the noise is unmeasured and
# UNMEASURED_NOISE stands in: the same 2,000-step run on this shared VM spread by 16 %.
SIGMAS = 3.0
MIN_CHANGE = 0.02
UNMEASURED_NOISE = 0.10
SHOW_KERNELS = 20  # kernel benchmark changes listed, largest first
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


def compare_kernels(old: Results, new: Results) -> pd.DataFrame:
    if old.kernel_benchmarks.empty or new.kernel_benchmarks.empty:
        return pd.DataFrame()
    merged = old.kernel_benchmarks.merge(new.kernel_benchmarks, on=KERNEL_CONFIG, suffixes=("_old", "_new"))
    merged["ratio"] = merged["seconds_new"] / merged["seconds_old"]
    limits = [threshold(a, b) for a, b in zip(merged["cv_old"], merged["cv_new"])]
    merged["threshold"] = [t for t, _ in limits]
    merged["noise_measured"] = [m for _, m in limits]
    merged["significant"] = (merged["ratio"] - 1).abs() > merged["threshold"]
    return merged


def describe(ratio: float) -> str:
    return f"{1 / ratio:.2f}x faster" if ratio < 1 else f"{ratio:.2f}x slower"


def run(old: Results, new: Results, out=print) -> int:
    """Prints the comparison; returns how many changes exceed the noise."""
    for d in context_differences(old, new):
        out(f"WARNING: contexts differ: {d}")
    runs = compare_runs(old, new)
    out(f"full runs: {old.directory.name} -> {new.directory.name}: {len(runs)} matching configurations")
    if runs.empty:
        out("  no configuration in common")
    flagged = 0
    for r in runs.itertuples():
        mark = "  CHANGED" if r.significant else ""
        noise = f"noise {r.threshold:.1%}" + ("" if r.noise_measured else " assumed: single runs")
        out(f"  {r.scene} {r.variant}/{r.tuning}/{r.threads} {r.precision} {r.steps} steps: "
            f"{r.old:.3f} s -> {r.new:.3f} s, ratio {r.ratio:.3f} ({describe(r.ratio)}; {noise}){mark}")
        flagged += bool(r.significant)
    kernels = compare_kernels(old, new)
    if not kernels.empty:
        changed = kernels[kernels["significant"]]
        gm = math.exp(kernels["ratio"].apply(math.log).mean())
        measured = int(kernels["noise_measured"].sum())
        out(f"kernel benchmarks: {len(kernels)} matching, geometric mean ratio {gm:.3f}; {len(changed)} "
            f"beyond the noise ({measured} with measured CVs, the others {UNMEASURED_NOISE:.0%} assumed)")
        # The largest changes first; a long tail of them says more as a count than as lines.
        changed = changed.assign(size=changed["ratio"].apply(lambda x: abs(math.log(x))))
        for r in changed.sort_values("size", ascending=False).head(SHOW_KERNELS).itertuples():
            out(f"  {r.kernel}/{r.variant}/{r.tuning}/threads:{r.threads}: {1e3 * r.seconds_old:.3f} ms -> "
                f"{1e3 * r.seconds_new:.3f} ms ({describe(r.ratio)}; noise {r.threshold:.1%})  CHANGED")
        if len(changed) > SHOW_KERNELS:
            out(f"  ... and {len(changed) - SHOW_KERNELS} more (the {SHOW_KERNELS} largest shown)")
        flagged += len(changed)
    return flagged
