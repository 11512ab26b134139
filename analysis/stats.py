"""Statistics behind the figures, the tables and the end-of-bench summary: medians over repeats,
speed-ups, efficiency; computed here only (the harness writes raw records)."""
from __future__ import annotations

import numpy as np
import pandas as pd

from analysis.results import BASELINE, CONFIG, Results


def summarize(results: Results) -> pd.DataFrame:
    """One row per configuration over its completed repeats: n, min/median/max seconds, CV,
    median seconds per step, and median seconds per step of every kernel."""
    ok = results.runs[(results.runs["status"] == "ok") & (results.runs["sweep_kind"] == "")]  # sweeps apart
    if ok.empty:
        return pd.DataFrame(columns=CONFIG + ["n", "min", "median", "max", "cv", "seconds_per_step"])
    per_kernel = {f"step_{k}": (f"seconds_{k}", "median") for k in results.kernels}
    groups = ok.assign(**{f"seconds_{k}": ok[f"seconds_{k}"] / ok["measured_steps"] for k in results.kernels})
    summary = groups.groupby(CONFIG, as_index=False, sort=False).agg(
        n=("seconds", "size"), min=("seconds", "min"), median=("seconds", "median"),
        max=("seconds", "max"), mean=("seconds", "mean"), std=("seconds", "std"),
        seconds_per_step=("seconds_per_step", "median"), particles=("particles", "first"),
        ghosts=("ghosts", "median"), **per_kernel)
    summary["cv"] = summary["std"] / summary["mean"]  # NaN for a single run: noise unmeasured
    steps = summary[[f"step_{k}" for k in results.kernels]].sum(axis=1)
    summary["step_other"] = (summary["seconds_per_step"] - steps).clip(lower=0)
    return summary.drop(columns=["mean", "std"])


def fp64_siblings(results: Results) -> dict[str, str]:
    """For each fp32 or mixed variant, the fp64 variant of the same layout, parallelism and ISA."""
    variants = results.catalogue.get("variants", [])
    shape = lambda v: (v.get("layout"), v.get("parallelism"), v.get("isa"))  # noqa: E731
    fp64 = {shape(v): v["name"] for v in variants if v.get("precision") == "fp64"}
    return {v["name"]: fp64[shape(v)] for v in variants if v.get("precision") != "fp64" and shape(v) in fp64}


def with_speedups(summary: pd.DataFrame, siblings: dict[str, str] | None = None) -> pd.DataFrame:
    """Adds vs_baseline (aos_serial at 1 thread over this, whatever the precision), vs_one_thread
    (the same variant and tuning at 1 thread over this), efficiency (vs_one_thread / threads)
    and vs_fp64 (siblings[variant], the same layout in fp64, at the same tuning and threads,
    over this), from medians."""
    out = summary.copy()
    same = ["scene", "steps"]
    base = (out[(out["variant"] == BASELINE) & (out["threads"] == 1)]
            .groupby(same)["median"].min().rename("baseline_median"))
    out = out.join(base, on=same)
    one = (out[out["threads"] == 1].set_index(same + ["variant", "tuning"])["median"]
           .rename("one_thread_median"))
    out = out.join(one, on=same + ["variant", "tuning"])
    out["vs_baseline"] = out["baseline_median"] / out["median"]
    out["vs_one_thread"] = out["one_thread_median"] / out["median"]
    out["efficiency"] = out["vs_one_thread"] / out["threads"]
    key = same + ["variant", "tuning", "threads"]
    medians = out.set_index(key)["median"]
    sibling = out["variant"].map(siblings or {})
    fp64 = [medians.get((r.scene, r.steps, s, r.tuning, r.threads), np.nan) if isinstance(s, str) else np.nan
            for r, s in zip(out.itertuples(), sibling)]
    out["vs_fp64"] = np.asarray(fp64, dtype=float) / out["median"]
    return out.drop(columns=["baseline_median", "one_thread_median"])


def default_tunings(results: Results, frame: pd.DataFrame) -> pd.DataFrame:
    """Rows of each variant's default tuning (the paper's dynamic,64 for OpenMP variants);
    a variant measured only in other tunings keeps them all."""
    if frame.empty:
        return frame
    def keep(row):
        default = results.default_tuning(row["variant"])
        tunings = set(frame.loc[frame["variant"] == row["variant"], "tuning"])
        return default is None or default not in tunings or row["tuning"] == default
    return frame[frame.apply(keep, axis=1)]


def kernel_speedups(results: Results, summary: pd.DataFrame) -> pd.DataFrame:
    """Per kernel and for the whole step: aos_serial's median seconds per step at 1 thread over
    each configuration's. Kernels the baseline does not run (under 0.1 % of its step) are left
    out, since a ratio over nothing means nothing."""
    rows = []
    for key, group in summary.groupby(["scene", "steps"], sort=False):
        base = group[(group["variant"] == BASELINE) & (group["threads"] == 1)]
        if base.empty:
            continue
        base = base.iloc[0]
        for _, r in group.iterrows():
            row = dict(zip(["scene", "steps"], key), precision=r["precision"], variant=r["variant"], tuning=r["tuning"],
                       threads=r["threads"], step=base["seconds_per_step"] / r["seconds_per_step"])
            for k in results.kernels:
                b, v = base[f"step_{k}"], r[f"step_{k}"]
                row[k] = b / v if b > 1e-3 * base["seconds_per_step"] and v > 0 else np.nan
            rows.append(row)
    return pd.DataFrame(rows)


def repeat_pairs(results: Results) -> pd.DataFrame:
    """Each completed run at more than 1 thread beside the same configuration's run at 1 thread
    in the same repeat (mps bench runs the repeats round-robin, so the two ran minutes apart at
    most): its speed-up (seconds at 1 thread over seconds here) and efficiency (over threads)."""
    ok = results.runs[(results.runs["status"] == "ok") & (results.runs["sweep_kind"] == "")]
    same = ["scene", "variant", "tuning", "precision", "steps", "repeat"]
    columns = same + ["threads", "speedup", "efficiency"]
    one = ok[ok["threads"] == 1].set_index(same)["seconds"].rename("one_thread_seconds")
    many = ok[ok["threads"] > 1].join(one, on=same, how="inner")
    if many.empty:
        return pd.DataFrame(columns=columns)
    many = many.assign(speedup=many["one_thread_seconds"] / many["seconds"])
    return many.assign(efficiency=many["speedup"] / many["threads"])[columns].reset_index(drop=True)


def scaling(results: Results, summary: pd.DataFrame) -> pd.DataFrame:
    """Per configuration at more than 1 thread (every tuning: schedules are what scaling
    compares): the efficiency over the medians, the median, lowest and highest of its repeat
    pairs' (repeat_pairs), and each kernel's speed-up over its own median at 1 thread (kernels
    above 1 % of the step)."""
    rows = with_speedups(summary)
    rows = rows[rows["threads"] > 1]
    pairs = repeat_pairs(results)
    key = ["scene", "variant", "tuning", "precision", "steps", "threads"]
    out = []
    for r in rows.itertuples():
        mine = pairs[(pairs[key] == pd.Series({k: getattr(r, k) for k in key})).all(axis=1)]["efficiency"]
        one = summary[(summary["scene"] == r.scene) & (summary["variant"] == r.variant)
                      & (summary["tuning"] == r.tuning) & (summary["steps"] == r.steps) & (summary["threads"] == 1)]
        row = {k: getattr(r, k) for k in key}
        row.update(efficiency=r.efficiency, pairs=len(mine), pair_median=mine.median() if len(mine) else np.nan,
                   pair_min=mine.min() if len(mine) else np.nan, pair_max=mine.max() if len(mine) else np.nan)
        for k in results.kernels:
            at_one = one[f"step_{k}"].iloc[0] if not one.empty else np.nan
            share = at_one / one["seconds_per_step"].iloc[0] if not one.empty else np.nan
            row[f"speedup_{k}"] = at_one / getattr(r, f"step_{k}") if share > 0.01 else np.nan
        out.append(row)
    return pd.DataFrame(out)


def machine_scaling(results: Results) -> dict[str, dict]:
    """The machine's own speed-ups from 1 thread to all cores (harness/scaling_ceiling.sh):
    {test: {"median_speedup", "median_efficiency", "speedups", "threads", "test"}}, or {}."""
    c = results.context.get("ceilings", {}).get("scaling", {})
    return {name: {**c[name], "threads": c.get("threads"), "test": c.get("tests", {}).get(name, name)}
            for name in ("peak_flops", "cache_copy", "memory_copy") if c.get(name, {}).get("median_speedup")}


def sweep_points(results: Results) -> pd.DataFrame:
    """The runs of mps sweep, every status, in the order they ran, with the wall-time ratio
    to their group's reference (the group's first run): > 1 means faster than the reference."""
    runs = results.runs[results.runs["sweep_kind"] != ""].copy()
    if runs.empty:
        return runs.assign(speedup_vs_reference=pd.Series(dtype=float), speedup_vs_fp64=pd.Series(dtype=float))
    first = runs.groupby(["sweep_kind", "sweep_group"], sort=False)["seconds"].transform("first")
    runs = runs.assign(speedup_vs_reference=first / runs["seconds"])
    # fp32 and mixed runs also against the fp64 variant of the same layout in the same group.
    siblings = fp64_siblings(results)
    seconds = runs.set_index(["sweep_kind", "sweep_group", "variant"])["seconds"]
    seconds = seconds[~seconds.index.duplicated()]
    fp64 = [seconds.get((r.sweep_kind, r.sweep_group, siblings[r.variant]), np.nan) if r.variant in siblings else np.nan
            for r in runs.itertuples()]
    return runs.assign(speedup_vs_fp64=np.asarray(fp64, dtype=float) / runs["seconds"])


def cost_growth(points: pd.DataFrame, by: str = "particles") -> float:
    """Exponent b of seconds per step ~ x^b, x = particles or in-range pairs per step
    ("pairs_per_step", the work), least squares in log-log over the completed runs with
    distinct x (NaN when fewer than two)."""
    ok = points[(points["status"] == "ok") & (points["seconds_per_step"] > 0) & (points[by] > 0)]
    if ok[by].nunique() < 2:
        return float("nan")
    return float(np.polyfit(np.log(ok[by].astype(float)), np.log(ok["seconds_per_step"]), 1)[0])


def pair_throughput(results: Results, summary: pd.DataFrame) -> pd.DataFrame:
    """In-range pair interactions per second per core, per neighbour kernel, from full runs."""
    ok = results.runs[(results.runs["status"] == "ok") & (results.runs["sweep_kind"] == "")]
    rows = []
    for k in results.kernels:
        pairs = ok[f"pairs_per_step_{k}"]
        if not (pairs > 0).any():
            continue
        rate = pairs * ok["measured_steps"] / ok[f"seconds_{k}"] / ok["threads"]
        frame = ok.assign(rate=rate).groupby(["scene", "precision", "steps", "variant", "tuning", "threads"],
                                             as_index=False, sort=False)["rate"].median()
        rows.append(frame.assign(kernel=k))
    if not rows:
        return pd.DataFrame(columns=["kernel", "variant", "tuning", "threads", "rate"])
    out = pd.concat(rows, ignore_index=True)
    return out.merge(summary[CONFIG], on=CONFIG)


def flops_per_pair(results: Results) -> dict[str, float]:
    """Modelled flops per in-range pair of each neighbour kernel (candidate tests included),
    from the kernel benchmarks' cost-model counters on the frozen dam-break state."""
    kb = results.kernel_benchmarks
    if kb.empty:
        return {}
    ratio = (kb["flops_per_second"] / kb["pairs_per_second"]).where(kb["pairs_per_second"] > 0)
    return kb.assign(ratio=ratio).dropna(subset=["ratio"]).groupby("kernel")["ratio"].median().to_dict()


def bandwidth_ceiling_per_core(results: Results, key: str = "bandwidth_gbytes_per_second") -> float | None:
    """The measured copy bandwidth (likwid-bench) in bytes/s per core, or None: memory by
    default, key="cache_bandwidth_gbytes_per_second" for a working set that fits the caches."""
    c = results.context.get("ceilings", {})
    if not c.get(key):
        return None
    return c[key] * 1e9 / c.get("threads", 1)


def roofline(results: Results) -> pd.DataFrame:
    """Each (kernel, variant, threads) of the kernel benchmarks at its best tuning: the cost
    model's arithmetic intensity (flops per byte), the modelled GFLOP/s per core, the roofline's
    attainable rate there (min(peak, bandwidth x intensity), per core) and the fraction of it.
    The model counts the textbook's work (27-bucket candidates), so a variant that skips work
    shows as doing more of it per second. A benchmark under 1 us a call timed no work (a list
    kept while it holds, nothing rebuilt): it has no point on the roofline."""
    kb = results.kernel_benchmarks
    columns = ["kernel", "variant", "tuning", "threads", "intensity", "gflops_per_core", "attainable_gflops",
               "fraction"]
    if kb.empty or "bytes_per_second" not in kb or not (kb["bytes_per_second"] > 0).any():
        return pd.DataFrame(columns=columns)
    rows = kb[(kb["flops_per_second"] > 0) & (kb["bytes_per_second"] > 0) & (kb["seconds"] >= 1e-6)]
    best = rows.loc[rows.groupby(["kernel", "variant", "threads"])["seconds"].idxmin()]
    peak, bandwidth = compute_ceiling_per_core(results), bandwidth_ceiling_per_core(results)
    out = best.assign(intensity=best["flops_per_second"] / best["bytes_per_second"],
                      gflops_per_core=best["flops_per_second"] / best["threads"] / 1e9)
    if peak and bandwidth:
        out["attainable_gflops"] = [min(peak, bandwidth * i) / 1e9 for i in out["intensity"]]
        out["fraction"] = out["gflops_per_core"] / out["attainable_gflops"]
    else:
        out["attainable_gflops"] = np.nan
        out["fraction"] = np.nan
    order = {k: i for i, k in enumerate(results.kernels)}
    out = out.assign(o=out["kernel"].map(order)).sort_values(["o", "threads", "gflops_per_core"])
    return out[columns].reset_index(drop=True)


def peaks_by_width_per_core(results: Results) -> dict[str, float]:
    """Each SIMD width's measured peak without FMA (likwid-bench test name: flop/s per core),
    from the Highway targets' ceilings in context.json; empty when not measured."""
    c = results.context.get("ceilings", {})
    by_target = c.get("peak_gflops_by_target") or {}
    return {g["test"]: g["gflops_per_second"] * 1e9 / c.get("threads", 1) for g in by_target.values()}


def compute_ceiling_per_core(results: Results) -> float | None:
    """The measured peak (likwid-bench) in flop/s per core, or None when not measured."""
    c = results.context.get("ceilings", {})
    if not c.get("peak_gflops_per_second"):
        return None
    return c["peak_gflops_per_second"] * 1e9 / c.get("threads", 1)


def tuning_order(results: Results, tunings) -> list[str]:
    """Tunings in the catalogue's order (static, dynamic by chunk, guided), then any others."""
    known = results.catalogue.get("tunings") or []
    def key(t):
        if t in known:
            return (0, known.index(t), t)
        head, _, chunk = t.partition(",")
        return (1, {"none": -1, "static": 0, "dynamic": 1, "guided": 2}.get(head, 3),
                int(chunk) if chunk.isdigit() else 0, t)
    return sorted(set(tunings), key=key)


NOISY_CV = 0.05  # repeats spread wider than this: a median to quote with care


def run_summary(results: Results) -> pd.DataFrame:
    """The end-of-bench table: per configuration of the full runs, completed runs, median and
    min seconds, CV, vs_baseline and vs_one_thread (with_speedups), and how many runs went
    unstable or failed; a configuration with no completed run keeps a row of its counts."""
    runs = results.runs[results.runs["sweep_kind"] == ""]
    counts = (runs.assign(unstable=runs["status"] == "unstable",
                          errors=~runs["status"].isin(["ok", "unstable"]))
              .groupby(CONFIG, as_index=False, sort=False)[["unstable", "errors"]].sum())
    speed = with_speedups(summarize(results))[CONFIG + ["n", "median", "min", "cv", "vs_baseline",
                                                         "vs_one_thread"]]
    out = counts.merge(speed, on=CONFIG, how="left")
    out["n"] = out["n"].fillna(0).astype(int)
    return out


def noisy_configurations(summary: pd.DataFrame) -> pd.DataFrame:
    """Rows of run_summary whose repeats spread by more than NOISY_CV."""
    return summary[summary["cv"] > NOISY_CV]


def _label(r) -> str:
    return f"{r.variant}/{r.tuning}/threads:{r.threads}"


def _ratio(value: float) -> str:
    return f"{value:10.2f}x" if np.isfinite(value) else f"{'-':>11}"


def run_summary_lines(summary: pd.DataFrame) -> list[str]:
    """run_summary as the text table mps bench ends with, then one WARNING line per noisy
    configuration."""
    lines = [f"{'variant/tuning/threads':<34} {'runs':>5} {'median s':>10} {'min s':>10} {'CV':>6} "
             f"{'vs serial':>11} {'vs 1 thread':>11}"]
    for r in summary.itertuples():
        if r.n == 0:
            lines.append(f"{_label(r):<34} {0:5d}   ({r.unstable} unstable, {r.errors} errors)")
            continue
        cv = f"{100 * r.cv:5.1f}%" if np.isfinite(r.cv) else f"{'-':>6}"
        lines.append(f"{_label(r):<34} {r.n:5d} {r.median:10.3f} {r.min:10.3f} {cv} "
                     f"{_ratio(r.vs_baseline)} {_ratio(r.vs_one_thread)}")
    for r in noisy_configurations(summary).itertuples():
        lines.append(f"WARNING: {_label(r)}: CV {100 * r.cv:.1f} % over {r.n} repeats is above "
                     f"{100 * NOISY_CV:.0f} %: noisy, quote with care")
    return lines


def hybrid_variants(results: Results) -> set[str]:
    """Variant names (as the runs show them: name[@TARGET][:R]) of the hybrid MPI variants."""
    return {v for v in results.runs["variant"].unique()
            if "MPI" in results.variant_info(v).get("parallelism", "")}


def ranks_table(results: Results) -> pd.DataFrame:
    """One row per (scene, hybrid variant, tuning, threads a rank, ranks) over its completed repeats:
    median seconds per step and, per step, where a rank's time goes (the slowest rank's set-up,
    wait and transfer; the compute is the rest of the step), the halo's share of a rank's particles,
    bytes sent a step and the ranks' compute imbalance (largest over mean). single_node: the
    median seconds per step of the directory's single-node variant of the same name less _mpi
    (the inner variant) at the same thread count, NaN without one."""
    runs = results.runs[(results.runs["status"] == "ok") & (results.runs["sweep_kind"] == "")]
    hybrid = runs[runs["variant"].isin(hybrid_variants(results))]
    if hybrid.empty:
        return pd.DataFrame()
    hybrid = hybrid.assign(base=hybrid["variant"].str.split(":").str[0],
                           wait_per_step=hybrid["wait_seconds"] / hybrid["steps"],
                           transfer_per_step=hybrid["transfer_seconds"] / hybrid["steps"],
                           setup_per_step=hybrid["setup_seconds"] / hybrid["steps"])
    rows = hybrid.groupby(["scene", "base", "tuning", "threads", "ranks"], as_index=False).agg(
        n=("seconds", "size"), seconds_per_step=("seconds_per_step", "median"),
        particles=("particles", "first"), halo_share=("halo_share", "median"),
        bytes_per_step=("bytes_per_step", "median"), wait_per_step=("wait_per_step", "median"),
        transfer_per_step=("transfer_per_step", "median"), setup_per_step=("setup_per_step", "median"),
        compute_imbalance=("compute_imbalance", "median"))
    single = runs[~runs["variant"].isin(hybrid_variants(results))]
    single = single.groupby(["scene", "variant", "threads"])["seconds_per_step"].median()

    def inner(r):
        name = r.base.split("@")[0].removesuffix("_mpi")
        return single.get((r.scene, name, r.threads), np.nan)

    rows["single_node"] = [inner(r) for r in rows.itertuples()]
    one = rows[rows["ranks"] == 1].set_index(["scene", "base", "tuning", "threads"])["seconds_per_step"]
    rows["vs_one_rank"] = [one.get((r.scene, r.base, r.tuning, r.threads), np.nan) / r.seconds_per_step
                           for r in rows.itertuples()]
    rows["cores_used"] = rows["ranks"] * rows["threads"]
    return rows.sort_values(["scene", "base", "threads", "ranks"]).reset_index(drop=True)
