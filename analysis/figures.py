"""The report's figures: the paper's Figure 4 and what a performance engineer reads next."""
from __future__ import annotations

import os
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, NullLocator, ScalarFormatter  # noqa: E402

from analysis import stats  # noqa: E402
from analysis.results import BASELINE, ROOT, Results  # noqa: E402

PAPER_FIG4 = ROOT / "scenes" / "data" / "paper_fig4.csv"
PAPER_METHODS = {"loop_only_omp": "aos_omp", "aosoa_avx512_omp": "aosoa_avx512"}
PAPER_LABELS = {"aos_omp": "loop parallel only (aos_omp)",
                "aosoa_avx512": "AoSoA relocation + AVX-512 (aosoa_avx512)"}
PAPER_MACHINE = "Xeon Platinum 8358, 32 cores"
FIG4_SCENE = "dambreak_41352"


def _colours(names):
    cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {n: cycle[i % len(cycle)] for i, n in enumerate(names)}


def _finish(fig, results: Results, path: pathlib.Path, title: str, bottom=0.03):
    fig.suptitle(title, fontsize=13, fontweight="bold")
    fig.text(0.01, 0.005, results.footnote(), fontsize=7, color="0.35", ha="left", va="bottom")
    fig.tight_layout(rect=(0, bottom, 1, 0.95))
    tmp = path.with_name(f".{path.name}.tmp")  # renamed over the old figure: never half a PNG
    fig.savefig(tmp, dpi=110, format=path.suffix.lstrip("."))
    plt.close(fig)
    os.replace(tmp, path)
    return path


def _thread_axis(ax, threads):
    ax.set_xscale("log", base=2)
    ax.xaxis.set_major_locator(FixedLocator(sorted(threads)))
    ax.xaxis.set_major_formatter(ScalarFormatter())
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xlabel("OpenMP threads")
    ax.grid(True, which="both", alpha=0.3)


def _plain_log_y(ax):
    """Log scale labelled 2, 5, 10, 20 rather than 2x10^0."""
    ax.set_yscale("log")
    ax.yaxis.set_major_formatter(FuncFormatter(lambda y, _: f"{y:g}"))
    ax.yaxis.set_minor_formatter(FuncFormatter(lambda y, _: f"{y:g}" if f"{y:g}"[0] in "25" else ""))


def _hide_unused(axes, thread_counts):
    for ax in axes[len(set(thread_counts)):]:
        ax.set_axis_off()


def _no_data(ax, what):
    ax.text(0.5, 0.5, f"no {what} in these results", ha="center", va="center", transform=ax.transAxes)
    ax.set_axis_off()


def paper_points() -> pd.DataFrame:
    return pd.read_csv(PAPER_FIG4, comment="#")


def figure_paper(results: Results, summary: pd.DataFrame, out: pathlib.Path):
    """1. The paper's Figure 4: time and speed-up against threads, its points beside ours. Our
    runs of another length (BENCH_PROFILE=quick: 200 steps) are scaled linearly to the paper's
    2,000 steps, and the legend and axis say so, so that both stand on one axis."""
    paper_steps = 2000  # the paper's run: 1 s of simulated time at dt = 0.0005 s
    fig, (ax_t, ax_s) = plt.subplots(1, 2, figsize=(12, 5.8))
    ours = stats.default_tunings(results, summary)
    ours = ours[(ours["scene"] == FIG4_SCENE) & ours["variant"].isin(PAPER_LABELS)]
    ours = ours.assign(median=ours["median"] * paper_steps / ours["steps"])
    scaled = sorted({int(n) for n in ours["steps"] if n != paper_steps})
    scaling = (f", {'/'.join(f'{n:,}' for n in scaled)}-step runs scaled to {paper_steps:,} steps"
               if scaled else "")
    paper = paper_points()
    colours = _colours(list(PAPER_LABELS))
    threads = set(paper["threads"]) | set(ours["threads"])
    for variant, label in PAPER_LABELS.items():
        mine = ours[ours["variant"] == variant].sort_values("threads")
        c = colours[variant]
        if not mine.empty:
            ax_t.plot(mine["threads"], mine["median"], "o-", color=c, lw=2,
                      label=f"{label}: this machine{scaling}")
            one = mine.loc[mine["threads"] == 1, "median"]
            if not one.empty:
                ax_s.plot(mine["threads"], one.iloc[0] / mine["median"], "o-", color=c, lw=2)
            for _, p in mine.iterrows():
                ax_t.annotate(f"{p['median']:.1f} s", (p["threads"], p["median"]), textcoords="offset points",
                              xytext=(8, -11), fontsize=8, color=c)
        theirs = paper[paper["method"].map(PAPER_METHODS) == variant].sort_values("threads")
        # Only the end points are published: markers joined by a faint line, nothing between.
        ax_t.plot(theirs["threads"], theirs["seconds"], "s:", color=c, mfc="white", mew=2, ms=8, lw=1,
                  label=f"{label}: paper, {PAPER_MACHINE}")
        t1 = theirs.loc[theirs["threads"] == 1, "seconds"].iloc[0]
        ax_s.plot(theirs["threads"], t1 / theirs["seconds"], "s:", color=c, mfc="white", mew=2, ms=8, lw=1)
        for _, p in theirs.iterrows():
            first = p["threads"] == 1  # labels right of the 1-thread points, left of the others
            ax_t.annotate(f"{p['seconds']:.1f} s" if first else f"{p['seconds']:.2f} s",
                          (p["threads"], p["seconds"]), textcoords="offset points",
                          xytext=(8, 5) if first else (-9, 6 if variant == "aosoa_avx512" else -13),
                          ha="left" if first else "right", fontsize=8, color=c)
            if not first:
                ax_s.annotate(f"{t1 / p['seconds']:.1f}x", (p["threads"], t1 / p["seconds"]),
                              textcoords="offset points", xytext=(-9, 6 if variant == "aosoa_avx512" else -12),
                              ha="right", fontsize=8, color=c)
    ideal = np.array(sorted(threads))
    ax_s.plot(ideal, ideal, "--", color="0.6", lw=1, label="ideal (speed-up = threads)")
    ax_t.set_yscale("log")
    ax_t.set_ylim(8, 600)
    ax_t.yaxis.set_major_locator(FixedLocator([5, 10, 20, 50, 100, 200, 500]))
    ax_t.yaxis.set_major_formatter(ScalarFormatter())
    ax_t.yaxis.set_minor_locator(NullLocator())
    ax_t.set_ylabel(f"execution time of a {paper_steps:,}-step run [s]" +
                    (f"\n(ours: {'/'.join(f'{n:,}' for n in scaled)}-step runs, scaled linearly)"
                     if scaled else ""))
    ax_t.set_title(f"{FIG4_SCENE}: execution time (median)")
    ax_s.set_ylabel("speed-up over the same method at 1 thread")
    ax_s.set_yscale("log", base=2)
    ax_s.yaxis.set_major_formatter(ScalarFormatter())
    ax_s.set_title("speed-up (the paper's from its published times: its text states 24.1x and 24.7x)",
                   fontsize=9)
    for ax in (ax_t, ax_s):
        _thread_axis(ax, threads | {4, 8, 16})
        ax.set_xlim(0.8, 45)
    handles, labels = ax_t.get_legend_handles_labels()
    h2, l2 = ax_s.get_legend_handles_labels()
    fig.legend(handles + h2, labels + l2, loc="lower center", ncol=3, fontsize=8, bbox_to_anchor=(0.5, 0.03))
    return _finish(fig, results, out, "Paper Fig. 4 reproduced: loop parallelism vs AoSoA + AVX-512 "
                   "(hollow: the paper's published points)", bottom=0.13)


FOLDED = re.compile(r"^in (\w+):")


def folded_kernels(results: Results, variant: str) -> list[str]:
    """What a variant does inside another kernel's row, from its catalogue notes: a note "in K:
    ..." on kernel J reads "J in K" (e.g. nlist's move made in the sort's first pass)."""
    notes = results.variant_info(variant).get("kernels", {})
    return [f"{kernel} in {m.group(1)}" for kernel, note in notes.items()
            if (m := FOLDED.match(str(note))) and m.group(1) in results.kernels]


def figure_kernel_breakdown(results: Results, summary: pd.DataFrame, out: pathlib.Path):
    """2. Seconds per step per kernel, stacked, every variant at 1 thread and at the most threads."""
    rows = stats.default_tunings(results, summary)
    top = rows["threads"].max() if not rows.empty else 1
    rows = rows[rows["threads"].isin({1, top})]
    kernels = [k for k in results.kernels if (rows.get(f"step_{k}", pd.Series(dtype=float)) > 0).any()]
    fig, axes = plt.subplots(1, max(rows["scene"].nunique(), 1), figsize=(12, 5.5), squeeze=False)
    colours = _colours(kernels + ["other (guard, bookkeeping)"])
    for ax, (scene, group) in zip(axes[0], rows.groupby("scene", sort=False)):
        order = [v for v in results.variants() if v in set(group["variant"])]
        group = group.assign(o=group["variant"].map(order.index)).sort_values(["threads", "o"])
        labels = [f"{r.variant}\n{r.threads} thr" + "".join(f"\n{f}" for f in folded_kernels(results, r.variant))
                  for r in group.itertuples()]
        x = np.arange(len(group))
        bottom = np.zeros(len(group))
        for k in kernels + ["other"]:
            ms = 1e3 * group[f"step_{k}"].to_numpy()
            name = k if k != "other" else "other (guard, bookkeeping)"
            ax.bar(x, ms, bottom=bottom, color=colours[name], label=name, width=0.7)
            bottom += ms
        for xi, total in zip(x, bottom):
            ax.text(xi, total, f"{total:.1f}", ha="center", va="bottom", fontsize=8)
        ax.set_xticks(x, labels, fontsize=8)
        ax.set_ylabel("milliseconds per time step (median over repeats)")
        ax.set_title(f"{scene}: where a time step goes")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8, title="kernel", loc="upper right")
    return _finish(fig, results, out, "Kernel breakdown: each variant's default tuning, at 1 thread "
                   f"and {top} threads")


def figure_tunings(results: Results, out: pathlib.Path):
    """3. Kernel time against OpenMP schedule and chunk, per kernel and variant."""
    kb = results.kernel_benchmarks
    if kb.empty:
        fig, ax = plt.subplots(figsize=(8, 4))
        _no_data(ax, "kernel benchmarks (kernels.json)")
        return _finish(fig, results, out, "Schedule and chunk size")
    multi = kb[kb["tuning"] != "none"].groupby("kernel")["tuning"].nunique()
    kernels = [k for k in results.kernels if multi.get(k, 0) > 1]
    cols = min(3, len(kernels) + 1)
    rows_n = -(-(len(kernels) + 1) // cols)  # one cell more, for the legend
    fig, axes = plt.subplots(rows_n, cols, figsize=(5.2 * cols, 4.2 * rows_n), squeeze=False)
    variants = results.variants()
    colours = _colours(variants)
    top = kb["threads"].max()
    for ax, k in zip(axes.flat, kernels):
        mine = kb[kb["kernel"] == k]
        tunings = stats.tuning_order(results, mine.loc[mine["tuning"] != "none", "tuning"])
        x = {t: i for i, t in enumerate(tunings)}
        for v in variants:
            for threads, style in ((1, "o--"), (top, "o-")):
                line = mine[(mine["variant"] == v) & (mine["threads"] == threads)]
                if line.empty:
                    continue
                if set(line["tuning"]) == {"none"}:  # a serial variant: one level for reference
                    ax.axhline(1e3 * line["seconds"].iloc[0], color=colours[v], ls=":",
                               label=f"{v} (serial)")
                    continue
                line = line[line["tuning"].isin(x)].assign(at=lambda d: d["tuning"].map(x)).sort_values("at")
                ax.plot(line["at"], 1e3 * line["seconds"], style, color=colours[v], ms=4,
                        label=f"{v}, {threads} thr")
        ax.set_xticks(range(len(tunings)), tunings, rotation=45, ha="right", fontsize=8)
        _plain_log_y(ax)
        ax.set_ylabel("milliseconds per kernel call")
        ax.set_xlabel("OpenMP schedule (dynamic: chunk size)")
        ax.set_title(k)
        ax.grid(True, which="both", alpha=0.3)
    for ax in list(axes.flat)[len(kernels):]:
        ax.set_axis_off()
    handles, labels = axes.flat[0].get_legend_handles_labels()
    axes.flat[len(kernels)].legend(handles, labels, loc="center", fontsize=9, title="variant, threads")
    return _finish(fig, results, out, "Schedule and chunk size: kernel time per OpenMP tuning "
                   "(Google Benchmark, frozen dam-break state; dashed 1 thread, solid all cores)")


def figure_scaling(results: Results, summary: pd.DataFrame, out: pathlib.Path):
    """4. Strong scaling: speed-up and parallel efficiency against threads, ideal line."""
    rows = stats.with_speedups(stats.default_tunings(results, summary))
    rows = rows[rows["variant"] != BASELINE]
    fig, (ax_s, ax_e) = plt.subplots(1, 2, figsize=(12, 5))
    if rows.empty or rows["threads"].nunique() < 2:
        _no_data(ax_s, "thread sweep")
        _no_data(ax_e, "thread sweep")
        return _finish(fig, results, out, "Strong scaling")
    threads = sorted(rows["threads"].unique())
    colours = _colours(results.variants())
    for (scene, variant, tuning), line in rows.groupby(["scene", "variant", "tuning"], sort=False):
        line = line.sort_values("threads")
        label = f"{variant}/{tuning}" + (f" ({scene})" if rows["scene"].nunique() > 1 else "")
        ax_s.plot(line["threads"], line["vs_one_thread"], "o-", color=colours[variant], label=label)
        ax_e.plot(line["threads"], line["efficiency"], "o-", color=colours[variant], label=label)
    # Each repeat pair's efficiency (1 thread and this count in the same round), a dot beside
    # the line: the spread is the host's.
    pairs = stats.repeat_pairs(results)
    pairs = pairs.merge(rows[["scene", "variant", "tuning", "threads"]].drop_duplicates(),
                        on=["scene", "variant", "tuning", "threads"])
    variants = list(dict.fromkeys(rows["variant"]))
    for (variant, t), dots in pairs.groupby(["variant", "threads"], sort=False):
        offset = 0.04 * t * (variants.index(variant) - (len(variants) - 1) / 2)
        ax_e.plot(np.full(len(dots), t + offset), dots["efficiency"], ".", color=colours[variant], alpha=0.5,
                  ms=5)
    # The machine's own efficiency on all cores (likwid-bench), where measured.
    # The machine's own efficiency on all cores (likwid-bench), where measured: to the right.
    points = [1.0] + list(rows["efficiency"].dropna()) + list(pairs["efficiency"].dropna())
    lowest, highest = min(points), max(points)
    for i, ((name, m), marker) in enumerate(zip(stats.machine_scaling(results).items(), ("s", "D", "^"))):
        ax_e.plot([m["threads"] * (1.08 + 0.04 * i)], [m["median_efficiency"]], marker, color="k", ms=6,
                  mfc="none", label=f"machine: {name.replace('_', ' ')} ({m['median_efficiency']:.2f})")
        lowest, highest = min(lowest, m["median_efficiency"]), max(highest, m["median_efficiency"])
    ax_s.plot(threads, threads, ":", color="0.4", label="ideal")
    ax_e.axhline(1.0, ls=":", color="0.4", label="ideal")
    ax_s.set_ylabel("speed-up over the same variant at 1 thread")
    ax_e.set_ylabel("parallel efficiency (speed-up / threads)")
    ax_e.set_ylim(max(0.0, lowest - 0.1), max(1.1, highest + 0.03))
    ax_s.set_title("speed-up")
    ax_e.set_title("parallel efficiency")
    for ax in (ax_s, ax_e):
        _thread_axis(ax, threads)
        ax.legend(fontsize=8)
    return _finish(fig, results, out, "Strong scaling of the full run (dots: repeat pairs; black: the "
                   "machine's own)")


def _grouped_bars(ax, frame, groups, series, colours, value):
    width = 0.8 / max(len(series), 1)
    for i, s in enumerate(series):
        values = [value(frame, g, s) for g in groups]
        xs = np.arange(len(groups)) + (i - (len(series) - 1) / 2) * width
        ax.bar(xs, values, width=width, color=colours[s], label=s)
    ax.set_xticks(range(len(groups)), groups, fontsize=9)


def figure_variant_speedups(results: Results, summary: pd.DataFrame, out: pathlib.Path):
    """5. Speed-up over aos_serial per kernel and for the whole step, at 1 and most threads."""
    speed = stats.kernel_speedups(results, stats.default_tunings(results, summary))
    fig, axes = plt.subplots(1, 2, figsize=(13, 5), squeeze=False)
    if speed.empty:
        for ax in axes[0]:
            _no_data(ax, f"{BASELINE} baseline")
        return _finish(fig, results, out, f"Speed-up over {BASELINE}")
    kernels = [k for k in results.kernels if speed[k].notna().any()] + ["step"]
    top = speed["threads"].max()
    colours = _colours(results.variants())
    _hide_unused(axes[0], (1, top))
    for ax, threads in zip(axes[0], sorted({1, top})):
        rows = speed[(speed["threads"] == threads) & (speed["variant"] != BASELINE)]
        variants = [v for v in results.variants() if v in set(rows["variant"])]
        if not variants:
            _no_data(ax, f"variant other than {BASELINE} at {threads} thread(s)")
            continue
        _grouped_bars(ax, rows, kernels, variants, colours,
                      lambda f, g, s: f.loc[f["variant"] == s, g].median())
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_ylabel(f"speed-up over {BASELINE} at 1 thread")
        ax.set_title(f"{threads} thread{'s' if threads > 1 else ''} ('step': the whole time step)")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
        ax.tick_params(axis="x", labelrotation=20)
    return _finish(fig, results, out, f"Variant speed-up over {BASELINE}, per kernel and for the step")


def figure_throughput(results: Results, summary: pd.DataFrame, out: pathlib.Path):
    """6. In-range pair interactions per second per core, with the compute ceiling."""
    rate = stats.pair_throughput(results, stats.default_tunings(results, summary))
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.6), squeeze=False)
    if rate.empty:
        for ax in axes[0]:
            _no_data(ax, "in-range pair counts")
        return _finish(fig, results, out, "Pair throughput")
    kernels = [k for k in results.kernels if k in set(rate["kernel"])]
    top = rate["threads"].max()
    colours = _colours(results.variants())
    peak = stats.compute_ceiling_per_core(results)
    per_pair = stats.flops_per_pair(results)
    _hide_unused(axes[0], (1, top))
    for ax, threads in zip(axes[0], sorted({1, top})):
        rows = rate[rate["threads"] == threads]
        variants = [v for v in results.variants() if v in set(rows["variant"])]
        _grouped_bars(ax, rows, kernels, variants, colours,
                      lambda f, g, s: f.loc[(f["variant"] == s) & (f["kernel"] == g), "rate"].median())
        if peak:
            for i, k in enumerate(kernels):
                if per_pair.get(k):
                    label = "peak FMA rate / modelled flops per pair" if i == 0 else None
                    ax.hlines(peak / per_pair[k], i - 0.45, i + 0.45, colors="k", lw=2, label=label)
        ax.set_yscale("log")
        ax.set_ylabel("in-range pair interactions per second per core")
        ax.set_title(f"{threads} thread{'s' if threads > 1 else ''}")
        ax.grid(True, axis="y", which="both", alpha=0.3)
    handles, labels = {}, {}
    for ax in axes[0]:  # one legend for both panels, every variant once
        for h, l in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(l, h)
    fig.legend(list(handles.values()), list(handles), loc="lower center", ncol=5, fontsize=8,
               bbox_to_anchor=(0.5, 0.03))
    c = results.context.get("ceilings", {})
    note = (f"measured peak {c['peak_gflops_per_second']:.1f} GFLOP/s on {c.get('threads', '?')} cores "
            f"(likwid-bench), {c.get('bandwidth_gbytes_per_second', float('nan')):.1f} GB/s copy" if peak else
            "no measured ceilings in context.json")
    return _finish(fig, results, out, f"Pair throughput per core; {note}", bottom=0.1)


def figure_roofline(results: Results, summary: pd.DataFrame, out: pathlib.Path):
    """9. Roofline: modelled GFLOP/s per core against arithmetic intensity, per kernel and
    variant (kernel benchmarks, best tuning), under the measured peak and bandwidth."""
    roof = stats.roofline(results)
    threads = sorted(set(roof["threads"])) if not roof.empty else [1]
    panels = sorted({threads[0], threads[-1]})
    fig, axes = plt.subplots(1, len(panels), figsize=(6.8 * len(panels), 5.6), squeeze=False)
    if roof.empty:
        for ax in axes[0]:
            _no_data(ax, "kernel benchmarks with the cost model's bytes")
        return _finish(fig, results, out, "Roofline")
    colours = _colours(results.variants())
    markers = dict(zip(results.kernels, "ov^sDP*Xh<>"))
    peak, bandwidth = stats.compute_ceiling_per_core(results), stats.bandwidth_ceiling_per_core(results)
    cache = stats.bandwidth_ceiling_per_core(results, "cache_bandwidth_gbytes_per_second")
    lo, hi = roof["intensity"].min() / 3, roof["intensity"].max() * 3
    for ax, t in zip(axes[0], panels):
        rows = roof[roof["threads"] == t]
        if peak and bandwidth:
            x = np.geomspace(min(lo, peak / bandwidth / 3), max(hi, peak / bandwidth * 3), 200)
            ax.plot(x, np.minimum(peak, bandwidth * x) / 1e9, color="k", lw=2,
                    label=f"roofline: {peak / 1e9:.0f} GFLOP/s, {bandwidth / 1e9:.1f} GB/s per core")
            if cache:
                ax.plot(x, np.minimum(peak, cache * x) / 1e9, color="k", lw=1.2, ls="--",
                        label=f"from cache: {cache / 1e9:.0f} GB/s per core")
            # Each SIMD width's own peak (no FMA), for the Highway targets.
            for test, gflops in stats.peaks_by_width_per_core(results).items():
                ax.axhline(gflops / 1e9, color="0.45", lw=0.9, ls=":")
                ax.annotate(f"{test}", (x[0], gflops / 1e9), fontsize=6, color="0.3", va="bottom")
        for r in rows.itertuples():
            ax.scatter(r.intensity, r.gflops_per_core, color=colours.get(r.variant, "0.5"),
                       marker=markers.get(r.kernel, "o"), s=55, edgecolors="k", linewidths=0.4, zorder=3)
        for v in [v for v in results.variants() if v in set(rows["variant"])]:
            ax.scatter([], [], color=colours[v], marker="o", label=v)
        for k in [k for k in results.kernels if k in set(rows["kernel"])]:
            ax.scatter([], [], color="white", edgecolors="k", marker=markers[k], label=k)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("arithmetic intensity (modelled flops per modelled byte)")
        ax.set_ylabel("GFLOP/s per core (textbook work per second)")
        ax.set_title(f"{t} thread{'s' if t > 1 else ''}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, ncol=2, loc="lower right")
    note = "" if peak and bandwidth else " (no measured ceilings in context.json)"
    return _finish(fig, results, out, f"Roofline per kernel and variant{note}")


def figure_sweep(results: Results, out: pathlib.Path):
    """7. Speed against accuracy: front error against wall time (a Pareto view, every point
    labelled), and the stability map (time step against spacing, stable or how it failed)."""
    runs = stats.sweep_points(results)
    fig, (ax_p, ax_m) = plt.subplots(1, 2, figsize=(14, 5.6))
    ok = runs[runs["status"] == "ok"]
    # Several groups (a stability sweep: one per spacing) get a colour each, labelled by what
    # varies within the group; one group is labelled in full.
    groups = list(dict.fromkeys(runs["sweep_group"]))
    many = len(groups) > 1
    colour = {g: f"C{k % 10}" for k, g in enumerate(groups)}
    def label(r):
        return f"x{r.sweep_factor:g}" if many and np.isfinite(r.sweep_factor) else r.sweep_label
    def group_name(mine):  # what tells the groups apart
        first = mine.iloc[0]
        if runs["spacing"].nunique() > 1:
            return f"l0 {first['spacing']:g} m"
        if runs["origin_offset"].nunique() > 1:
            return f"{first['origin_offset']:g} m from the origin"
        return f"group {first['sweep_group']}"
    for column, marker, what in (("front_error_experiment", "o", "against Martin & Moyce (1952)"),
                                 ("front_difference_reference", "s", "against the group's reference run")):
        pts = ok.dropna(subset=[column])
        for g in groups:
            mine = pts[pts["sweep_group"] == g]
            name = f"{what}, {group_name(mine)}" if many and not mine.empty else what
            ax_p.plot(mine["seconds"], 100 * mine[column], marker, ls="none", ms=6, color=colour[g] if many else None,
                      mfc="none" if marker == "s" else None, label=name)
        for r in pts.itertuples():
            ax_p.annotate(label(r), (r.seconds, 100 * getattr(r, column)), textcoords="offset points",
                          xytext=(4, 3), fontsize=6 if many else 7)
    ax_p.set_xscale("log")
    ax_p.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
    ax_p.xaxis.set_minor_formatter(FuncFormatter(lambda x, _: f"{x:g}" if f"{x:g}"[0] in "25" else ""))
    ax_p.set_xlabel("wall time of the run [s]")
    ax_p.set_ylabel("mean surge-front error [%]")
    ax_p.set_title("error against cost (lower left is better)")
    ax_p.grid(True, which="both", alpha=0.3)
    ax_p.legend(fontsize=7)
    # The map: every (spacing, dt) once; the failures say when and why.
    points = runs.drop_duplicates(subset=["spacing", "dt", "status"])
    for stable, marker, colour_, name in ((True, "o", "tab:green", "completed"), (False, "X", "tab:red", "stopped by the guard")):
        sel = points[(points["status"] == "ok") == stable]
        ax_m.plot(sel["spacing"], sel["dt"] * 1e3, marker, color=colour_, ms=9, ls="none", label=name)
    for r in points[points["status"] != "ok"].itertuples():
        ax_m.annotate(f"step {r.unstable_step:g}: {_short(r.message)}", (r.spacing, r.dt * 1e3),
                      textcoords="offset points", xytext=(8, -3), fontsize=7)
    if not many:
        for r in points[points["status"] == "ok"].itertuples():
            ax_m.annotate(f"{r.dt * 1e3:g} ms", (r.spacing, r.dt * 1e3), textcoords="offset points", xytext=(8, -3),
                          fontsize=7)
    # Largest stable dt per spacing, joined: the stability limit.
    limit = points[points["status"] == "ok"].groupby("spacing")["dt"].max()
    if len(limit) > 1:
        ax_m.plot(limit.index, limit.values * 1e3, "--", color="tab:green", lw=1, label="largest stable dt")
    ax_m.set_yscale("log")
    ax_m.yaxis.set_major_formatter(FuncFormatter(lambda y, _: f"{y:g}"))
    ax_m.yaxis.set_minor_formatter(FuncFormatter(lambda y, _: f"{y:g}" if f"{y:g}".lstrip("0.")[:1] in ("2", "5") else ""))
    ax_m.set_xlabel("particle spacing l0 [m]")
    ax_m.set_ylabel("time step dt [ms]")
    ax_m.set_title("stability map")
    ax_m.grid(True, which="both", alpha=0.3)
    ax_m.legend(fontsize=7, loc="upper left")
    ax_m.margins(x=0.35 if many else 0.6)
    return _finish(fig, results, out, f"Speed against accuracy: {_sweep_subject(runs)}")


def _sweep_subject(runs: pd.DataFrame) -> str:
    """Scene and variants of a sweep for a title, short enough to fit."""
    scene = ", ".join(sorted(set(runs["scene"])))
    variants = sorted(set(runs["variant"]))
    threads = "/".join(str(t) for t in sorted(set(runs["threads"])))
    named = ", ".join(variants) if len(variants) <= 3 else f"{len(variants)} variants"
    return f"{scene} ({named}, {threads} threads)"


def _short(message: str) -> str:
    """The guard's reason in a few words."""
    m = message or ""
    for key, short in (("exceeds the sound speed", "a particle outran sound"), ("left the domain", "fluid ejected"),
                       ("not finite", "NaN or Inf")):
        if key in m:
            return short
    reason = m.split(": ", 2)[-1]
    return reason if len(reason) < 30 else reason[:27] + "..."


def _bars(ax, labels, values, fmt, color):
    y = np.arange(len(labels))
    ax.barh(y, values, color=color)
    ax.set_yticks(y, labels, fontsize=8)
    ax.invert_yaxis()
    for k, v in enumerate(values):
        if np.isfinite(v):
            ax.annotate(fmt.format(v), (v, k), textcoords="offset points", xytext=(3, -3), fontsize=8)
    ax.grid(True, axis="x", alpha=0.3)


def figure_sweep_kind(results: Results, kind: str, out: pathlib.Path):
    """8. What one kind of sweep shows beyond the Pareto view: precision (pressure field error
    over time, speed-up), spacing (cost growth with N, error against l0), terms (speed gain and
    accuracy cost of each option)."""
    runs = stats.sweep_points(results)
    runs = runs[runs["sweep_kind"] == kind]
    ok = runs[runs["status"] == "ok"]
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(14, 7.5 if kind == "precision" else 5.2))
    if kind == "spacing":
        b, w = stats.cost_growth(ok), stats.cost_growth(ok, "pairs_per_step")
        ax_a.loglog(ok["particles"], 1e3 * ok["seconds_per_step"], "o-", label="measured")
        for r in ok.itertuples():
            ax_a.annotate(f"l0 {r.spacing:g} m", (r.particles, 1e3 * r.seconds_per_step), textcoords="offset points",
                          xytext=(5, -10), fontsize=8)
        if np.isfinite(b):
            n = ok["particles"].astype(float)
            ref = ok.iloc[int(np.argmin(n))]
            line = 1e3 * ref["seconds_per_step"] * (np.sort(n) / ref["particles"])
            ax_a.loglog(np.sort(n), line, "--", color="grey", label="linear in N from the coarsest")
        ax_a.set_xlabel("particles N")
        ax_a.set_ylabel("wall time per step [ms]")
        ax_a.set_title(f"cost growth: time ~ N^{b:.2f}, ~ (in-range pairs)^{w:.2f}" if np.isfinite(b)
                       else "cost growth with N")
        ax_a.legend(fontsize=8)
        ax_a.grid(True, which="both", alpha=0.3)
        for column, marker, label in (("front_error_experiment", "o-", "against Martin & Moyce (1952)"),
                                      ("front_difference_reference", "s--", "against the finest run")):
            ax_b.plot(ok["spacing"], 100 * ok[column], marker, label=label)
        ax_b.set_xlabel("particle spacing l0 [m]")
        ax_b.set_ylabel("mean surge-front error [%]")
        ax_b.set_title("accuracy against resolution")
        ax_b.legend(fontsize=8)
        ax_b.grid(True, alpha=0.3)
    elif kind == "precision":
        palette = plt.get_cmap("tab20")
        for k, r in enumerate(runs.itertuples()):
            if r.pressure_l2:
                color = palette(k % 20)
                t, e = zip(*r.pressure_l2)
                ax_a.semilogy(t, e, "o-", color=color, label=f"{r.sweep_label}: per particle")
                t, e = zip(*r.pressure_l2_cells)
                ax_a.semilogy(t, e, "s--", color=color, mfc="none", label=f"{r.sweep_label}: cells of 4 l0")
        ax_a.set_xlabel("simulated time [s]")
        ax_a.set_ylabel("pressure, relative L2 difference from the fp64 run")
        ax_a.set_title("pressure against fp64 at the same origin")
        ax_a.legend(fontsize=6, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.14))
        ax_a.grid(True, which="both", alpha=0.3)
        labels = [f"{r.sweep_label} ({r.precision})\nfront {100 * r.front_difference_reference:.2f} % from the reference, "
                  f"{r.ghosts:.0f} lost" for r in ok.itertuples()]
        _bars(ax_b, labels, ok["speedup_vs_fp64"].fillna(ok["speedup_vs_reference"]).to_numpy(), "{:.2f}x", "tab:blue")
        ax_b.axvline(1.0, color="k", lw=0.8)
        ax_b.set_xlabel("speed-up over fp64 of the same layout (fp64: over the reference)")
        ax_b.set_title("speed and surge-front difference")
    elif kind == "terms":
        labels = list(ok["sweep_label"])
        _bars(ax_a, labels, ok["speedup_vs_reference"].to_numpy(), "{:.2f}x", "tab:blue")
        ax_a.axvline(1.0, color="k", lw=0.8)
        ax_a.set_xlabel("speed-up over the full model (wall time ratio)")
        ax_a.set_title("what each option saves")
        _bars(ax_b, labels, 100 * ok["front_difference_reference"].to_numpy(), "{:.2f} %", "tab:orange")
        ax_b.set_xlabel("mean surge-front difference from the full model [%]")
        ax_b.set_title("what each option costs in accuracy")
    else:
        raise ValueError(f"no detail figure for sweep kind {kind}")
    return _finish(fig, results, out, f"Sweep of {kind}: {_sweep_subject(runs)}")


SWEEP_FIGURE = ("fig7_sweep.png", "Speed against accuracy: Pareto view and stability map")
def figure_ranks(results: Results, out: pathlib.Path):
    """10. MPI ranks x threads (hybrid variants): seconds per step against the cores used, one line
    per thread count a rank, the single-node inner variant beside; and each configuration's step
    split into compute, the exchange's set-up, waiting and transfer (the slowest rank's)."""
    rows = stats.ranks_table(results)
    fig, (ax_t, ax_s) = plt.subplots(1, 2, figsize=(13, 5))
    if rows.empty:
        _no_data(ax_t, "hybrid MPI run")
        _no_data(ax_s, "hybrid MPI run")
        return _finish(fig, results, out, "MPI ranks x threads")
    scenes = rows["scene"].nunique() > 1
    for (scene, base, tuning, threads), line in rows.groupby(["scene", "base", "tuning", "threads"]):
        label = f"{base}/{tuning}, {threads} thread{'s' if threads > 1 else ''} a rank" + (
            f" ({scene})" if scenes else "")
        drawn = ax_t.plot(line["cores_used"], line["seconds_per_step"] * 1e3, "o-", label=label)
        for r in line.itertuples():
            ax_t.annotate(f"{r.ranks} rank{'s' if r.ranks > 1 else ''}", (r.cores_used, r.seconds_per_step * 1e3),
                          textcoords="offset points", xytext=(6, 4), fontsize=8)
        single = line["single_node"].dropna()
        if not single.empty:
            ax_t.plot([threads], [single.iloc[0] * 1e3], "s", mfc="white", color=drawn[0].get_color(), ms=9,
                      label=f"single node, {threads} thread{'s' if threads > 1 else ''}")
    ax_t.set_xlabel("cores asked for (ranks x threads a rank; more than the machine's is oversubscribed)")
    ax_t.set_ylabel("ms per time step (median)")
    ax_t.set_xticks(sorted(rows["cores_used"].unique()))
    ax_t.legend(fontsize=8)
    ax_t.set_title("time per step")
    labels = [f"{r.ranks}x{r.threads}" + (f" {r.scene}" if scenes else "") for r in rows.itertuples()]
    ms = 1e3
    exchange = (rows["setup_per_step"] + rows["wait_per_step"] + rows["transfer_per_step"]).fillna(0)
    compute = (rows["seconds_per_step"] - exchange).clip(lower=0)
    bottom = np.zeros(len(rows))
    for name, values in (("compute (kernels on owned + halo)", compute), ("exchange set-up (pack, reload)",
                                                                         rows["setup_per_step"]),
                         ("waiting (sizes' all-to-all)", rows["wait_per_step"]),
                         ("transfer (payload)", rows["transfer_per_step"])):
        v = values.fillna(0).to_numpy() * ms
        ax_s.bar(range(len(rows)), v, bottom=bottom, label=name)
        bottom += v
    for i, r in enumerate(rows.itertuples()):
        if r.ranks > 1 and np.isfinite(r.halo_share):
            ax_s.annotate(f"halo {100 * r.halo_share:.0f} %", (i, bottom[i]), textcoords="offset points",
                          xytext=(0, 3), ha="center", fontsize=8)
    ax_s.set_xticks(range(len(rows)), labels, fontsize=9)
    ax_s.set_xlabel("ranks x threads a rank")
    ax_s.set_ylabel("ms per time step (medians; the slowest rank's exchange)")
    ax_s.legend(fontsize=8)
    ax_s.set_title("where a step goes")
    return _finish(fig, results, out, "MPI ranks x threads: time per step and where it goes")


RANKS_FIGURE = ("fig10_ranks.png", "MPI ranks x threads: time per step and where it goes")

SWEEP_KIND_FIGURES = {"spacing": ("fig8_spacing.png", "Resolution: cost growth with N and error against l0"),
                      "precision": ("fig8_precision.png", "Precision: pressure-field error over time and speed-up"),
                      "terms": ("fig8_terms.png", "Model options: speed gain and accuracy cost")}

FIGURES = {
    "fig1_paper_fig4.png": ("The paper's Figure 4 reproduced", figure_paper),
    "fig2_kernel_breakdown.png": ("Kernel breakdown per time step", figure_kernel_breakdown),
    "fig3_schedule_chunk.png": ("Schedule and chunk size per kernel", figure_tunings),
    "fig4_strong_scaling.png": ("Strong scaling and parallel efficiency", figure_scaling),
    "fig5_speedup_over_serial.png": ("Variant speed-up over aos_serial", figure_variant_speedups),
    "fig6_pair_throughput.png": ("Pair throughput per core with ceilings", figure_throughput),
    "fig9_roofline.png": ("Roofline: GFLOP/s per core against arithmetic intensity", figure_roofline),
}


def write_all(results: Results, summary: pd.DataFrame, directory: pathlib.Path) -> dict[str, pathlib.Path]:
    """The benchmark figures when there are benchmark runs, the sweep figure when there are
    sweep runs."""
    directory.mkdir(parents=True, exist_ok=True)
    written = {}
    if not summary.empty or stats.sweep_points(results).empty:
        for name, (_, draw) in FIGURES.items():
            path = directory / name
            written[name] = draw(results, path) if draw is figure_tunings else draw(results, summary, path)
    if not stats.ranks_table(results).empty:
        written[RANKS_FIGURE[0]] = figure_ranks(results, directory / RANKS_FIGURE[0])
    points = stats.sweep_points(results)
    if not points.empty:
        written[SWEEP_FIGURE[0]] = figure_sweep(results, directory / SWEEP_FIGURE[0])
        for kind, (name, _) in SWEEP_KIND_FIGURES.items():
            if (points["sweep_kind"] == kind).any():
                written[name] = figure_sweep_kind(results, kind, directory / name)
    return written
