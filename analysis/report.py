"""REPORT.md: the context, the tables behind every figure, and links to the figures."""
from __future__ import annotations

import math
import pathlib

import pandas as pd

from analysis import figures, stats
from analysis.safe_write import replace_text
from analysis.results import BASELINE, NOT_MEASURED, Results


def _fmt(value, spec=".3f", suffix=""):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return f"{value:{spec}}{suffix}"


def table(headers: list[str], rows: list[list]) -> str:
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def section(title: str, prose: str, headers: list[str], rows: list[list]) -> str:
    """A report section: heading, a paragraph that says how to read it, then its table."""
    return f"## {title}\n\n{prose}\n\n" + table(headers, rows)


def context_section(results: Results) -> str:
    c = results.context
    cpu, build, git, omp = c.get("cpu", {}), c.get("build", {}), c.get("git", {}), c.get("openmp", {})
    lik, ceil = c.get("likwid", {}), c.get("ceilings", {})
    rows = [
        ["host", c.get("os", {}).get("host", "?") + (" (virtual machine)" if cpu.get("hypervisor") else "")],
        ["CPU", f"{cpu.get('model', '?')}: {cpu.get('physical_cores', '?')} cores, "
                f"{cpu.get('logical_cpus', '?')} logical CPUs"],
        ["ISA", " ".join(cpu.get("isa", []))],
        ["caches", ", ".join(f"L{x['level']} {x.get('type', '')} {x['size']}" for x in cpu.get("caches", []))],
        ["memory", _fmt(c.get("memory_bytes", float("nan")) / 2**30, ".1f", " GiB")],
        ["OS", f"{c.get('os', {}).get('name', '?')}, kernel {c.get('os', {}).get('kernel', '?')}"],
        ["compiler and flags", f"{build.get('compiler', '?')} {build.get('cxx_flags', '')} "
                               f"({build.get('build_type', '?')})"],
        ["commit", (git.get("commit") or "?") + (" with uncommitted changes" if git.get("dirty") else "")],
        ["OpenMP", f"OMP_PROC_BIND={omp.get('OMP_PROC_BIND', '')} OMP_PLACES={omp.get('OMP_PLACES', '')}"
                   + (" (set by the harness)" if omp.get("set_by_harness") else "")],
        ["hardware counters", "usable" if lik.get("counters_usable") else f"not usable: {lik.get('reason', '?')}"],
        ["measured ceilings", f"{ceil['peak_gflops_per_second']:.1f} GFLOP/s ({ceil.get('peak_flops_test')}), "
                              f"{ceil.get('bandwidth_gbytes_per_second', float('nan')):.1f} GB/s "
                              f"({ceil.get('bandwidth_test')}), {ceil.get('threads')} threads, likwid-bench"
         if ceil.get("peak_gflops_per_second") else "not measured"],
        ["cache bandwidth", _fmt(ceil.get("cache_bandwidth_gbytes_per_second"), ".1f", " GB/s")
         + f" ({ceil.get('cache_bandwidth_test', 'not measured')})"],
        ["gather ceiling", _fmt(ceil.get("gathered_doubles_per_second_per_core"), ".3g", " doubles/s, ")
         + _fmt(ceil.get("gathered_floats_per_second_per_core"), ".3g", " floats/s per core")
         + f" ({ceil.get('gather_test', 'not measured')}; mps_gather_ceiling"
         + (f", at {ceil['gather_target']}" if ceil.get("gather_target") else "") + ")"],
        ["peak by target", "; ".join(
            f"{t}: {g['gflops_per_second']:.1f} GFLOP/s ({g['test']})"
            for t, g in (ceil.get("peak_gflops_by_target") or {}).items())
         + (f" on {ceil.get('threads')} cores, no FMA, likwid-bench" if ceil.get("peak_gflops_by_target") else "not measured")],
        ["gather ceiling by target", "; ".join(
            f"{t}: " + _fmt(g.get("gathered_doubles_per_second"), ".3g", " doubles/s, ")
            + _fmt(g.get("gathered_floats_per_second"), ".3g", " floats/s")
            for t, g in (ceil.get("gather_by_target") or {}).items()) or "not measured"],
        ["Highway targets", "; ".join(
            f"{v['name']}: {v.get('target', '?')} by default (this CPU runs {' '.join(v['targets'])})"
            for v in c.get("catalogue", {}).get("variants", []) if v.get("targets"))
         or "no dispatched variant"],
        ["instruction sets run", ", ".join(
            f"{variant} {target}" for variant, target in
            sorted(set(zip(results.runs["variant"], results.runs["target"])))
            if target) if "target" in results.runs else "not recorded"],
        ["date", c.get("date", "?")],
    ]
    return "## Machine and build\n\n" + table(["", ""], rows)


def runs_section(results: Results, summary: pd.DataFrame) -> str:
    rows = []
    speed = stats.with_speedups(summary, stats.fp64_siblings(results))
    for r in speed.sort_values(["scene", "threads", "median"]).itertuples():
        rows.append([r.scene, r.variant, r.tuning, r.precision, r.threads, r.steps, r.n,
                     _fmt(r.min), _fmt(r.median), _fmt(100 * r.cv, ".1f", " %"),
                     _fmt(1e3 * r.seconds_per_step, ".2f"), _fmt(r.vs_baseline, ".2f", "x"),
                     _fmt(r.vs_one_thread, ".2f", "x"), _fmt(r.efficiency, ".2f"), _fmt(r.vs_fp64, ".2f", "x")])
    text = table(["scene", "variant", "tuning", "precision", "threads", "steps", "runs", "min s",
                  "median s", "CV", "ms/step", f"vs {BASELINE}", "vs 1 thread", "efficiency",
                  "vs same layout in fp64"], rows)
    return ("## Full runs\n\nSeconds for the whole run (warm-up step included); min and median over "
            "the repeats, CV = standard deviation / mean (\"-\" for a single run: noise unmeasured); "
            "ms/step over the measured steps; speed-ups are ratios of medians (vs aos_serial whatever the "
            "precision; fp32 and mixed also vs the same layout in fp64 at the same tuning and threads).\n\n"
            + text)


def paper_section(results: Results, summary: pd.DataFrame) -> str:
    paper = figures.paper_points()
    ours = stats.default_tunings(results, summary)
    ours = ours[ours["scene"] == figures.FIG4_SCENE]
    rows = []
    for method, variant in figures.PAPER_METHODS.items():
        mine = ours[ours["variant"] == variant].set_index("threads")["median"]
        theirs = paper[paper["method"] == method].set_index("threads")["seconds"]
        top = mine.index.max() if not mine.empty else None
        one, most = mine.get(1, float("nan")), mine.get(top, float("nan"))
        rows.append([figures.PAPER_LABELS[variant], _fmt(one, ".1f", " s"),
                     f"{_fmt(most, '.1f', ' s')} ({top} threads)" if top else "-",
                     _fmt(one / most, ".2f", "x"), _fmt(theirs.get(1), ".2f", " s"),
                     _fmt(theirs.get(32), ".3f", " s"), _fmt(theirs.get(1) / theirs.get(32), ".1f", "x")])
    return (f"## Against the paper ({figures.FIG4_SCENE})\n\nOurs: this machine, median; the paper's: "
            f"{figures.PAPER_MACHINE} (its only published points). The paper's speed-ups here follow from "
            "its published times; its text states 24.1x (loop only) and 24.7x (AoSoA), which equal "
            "317.89/13.173 and 317.89/12.855: both over the SIMD method's 1-thread time, each beside the "
            "other method's 32-thread time.\n\n"
            + table(["method", "ours, 1 thread", "ours, most threads", "our speed-up",
                     "paper, 1 thread", "paper, 32 threads", "paper speed-up"], rows))


def failed_section(results: Results) -> str:
    bad = results.runs[results.runs["status"] != "ok"]
    if bad.empty:
        return "## Runs that did not complete\n\nNone: every run completed."
    rows = [[r.scene, r.variant, r.tuning, r.precision, r.threads, r.steps, r.repeat, r.status,
             (r.message or "").replace("|", "/")] for r in bad.itertuples()]
    note = (f" Status \"{NOT_MEASURED}\": recorded as ok, but no step was timed after the warm-up."
            if (bad["status"] == NOT_MEASURED).any() else "")
    return (f"## Runs that did not complete\n\nLeft out of every time, median and figure.{note}\n\n"
            + table(["scene", "variant", "tuning", "precision", "threads", "steps", "repeat", "status",
                     "message"], rows))


def breakdown_section(results: Results, summary: pd.DataFrame) -> str:
    rows_df = stats.default_tunings(results, summary)
    kernels = [k for k in results.kernels if (rows_df[f"step_{k}"] > 0).any()]
    rows = [[r["scene"], r["variant"], r["tuning"], r["threads"], _fmt(1e3 * r["seconds_per_step"], ".2f")]
            + [_fmt(1e3 * r[f"step_{k}"], ".2f") for k in kernels] + [_fmt(1e3 * r["step_other"], ".2f")]
            for _, r in rows_df.sort_values(["scene", "threads", "median"]).iterrows()]
    return ("## Kernel breakdown (ms per time step, medians; default tunings)\n\n"
            + table(["scene", "variant", "tuning", "threads", "step"] + kernels + ["other"], rows))


def speedup_section(results: Results, summary: pd.DataFrame) -> str:
    speed = stats.kernel_speedups(results, stats.default_tunings(results, summary))
    if speed.empty:
        return f"## Speed-up over {BASELINE}\n\nNo {BASELINE} run at 1 thread in these results."
    kernels = [k for k in results.kernels if speed[k].notna().any()]
    rows = [[r["scene"], r["variant"], r["tuning"], r["threads"], _fmt(r["step"], ".2f", "x")]
            + [_fmt(r[k], ".2f", "x") for k in kernels]
            for _, r in speed.sort_values(["scene", "threads", "step"]).iterrows()]
    return (f"## Speed-up over {BASELINE} at 1 thread, per kernel (ratios of median seconds per step)\n\n"
            + table(["scene", "variant", "tuning", "threads", "whole step"] + kernels, rows))


def scaling_section(results: Results, summary: pd.DataFrame) -> str:
    rows_df = stats.scaling(results, summary)
    if rows_df.empty:
        return "## Parallel scaling\n\nNo configuration ran at more than 1 thread."
    kernels = [k for k in results.kernels if rows_df[f"speedup_{k}"].notna().any()]
    rows = [[r["scene"], r["variant"], r["tuning"], r["threads"], _fmt(r["efficiency"], ".2f"),
             f"{_fmt(r['pair_median'], '.2f')} ({_fmt(r['pair_min'], '.2f')}-{_fmt(r['pair_max'], '.2f')}, "
             f"{r['pairs']} pairs)"] + [_fmt(r[f"speedup_{k}"], ".2f", "x") for k in kernels]
            for _, r in rows_df.sort_values(["scene", "threads", "efficiency"]).iterrows()]
    text = ("## Parallel scaling against the machine's own\n\nEfficiency = speed-up over the same variant "
            "and tuning at 1 thread / threads: over the medians, and per repeat pair (the runs at 1 thread "
            "and at this count in the same round of the round-robin, minutes apart); each kernel's speed-up "
            "over its own median at 1 thread (kernels above 1 % of the step).\n\n"
            + table(["scene", "variant", "tuning", "threads", "efficiency (medians)", "per pair: median (range)"]
                    + kernels, rows))
    machine = stats.machine_scaling(results)
    if not machine:
        return text + ("\n\nThe machine's own scaling was not measured (harness/scaling_ceiling.sh writes it "
                       "into context.json).")
    mrows = [[name.replace("_", " "), m["test"], m["threads"], _fmt(m["median_speedup"], ".2f", "x"),
              _fmt(m["median_efficiency"], ".2f"),
              f"{min(m['speedups']):.2f}-{max(m['speedups']):.2f}x ({len(m['speedups'])} "
              f"pair{'s' if len(m['speedups']) != 1 else ''})"]
             for name, m in machine.items()]
    return (text + "\n\nThe machine's own scaling (likwid-bench at 1 thread and on all cores, alternating; "
            "harness/scaling_ceiling.sh, run after the full runs): what a code bound by arithmetic, by "
            "its caches or by memory gains from the extra cores on this host, none of them sharing data.\n\n"
            + table(["bound by", "test", "threads", "median speed-up", "efficiency", "range"], mrows))


def tuning_section(results: Results) -> str:
    kb = results.kernel_benchmarks
    if kb.empty:
        return "## Schedule and chunk size\n\nNo kernel benchmarks (kernels.json) in these results."
    rows = []
    for (k, v, t), g in kb[kb["tuning"] != "none"].groupby(["kernel", "variant", "threads"], sort=False):
        if g["tuning"].nunique() < 2:
            continue
        best, worst = g.loc[g["seconds"].idxmin()], g.loc[g["seconds"].idxmax()]
        default = g.loc[g["tuning"] == results.default_tuning(v), "seconds"]
        d = default.iloc[0] if not default.empty else float("nan")
        rows.append([k, v, t, f"{best['tuning']} ({1e3 * best['seconds']:.3f})", _fmt(1e3 * d),
                     f"{worst['tuning']} ({1e3 * worst['seconds']:.3f})", _fmt(d / best["seconds"], ".2f", "x")])
    order = {k: i for i, k in enumerate(results.kernels)}
    rows.sort(key=lambda r: (order.get(r[0], 99), r[1], r[2]))
    reps = int(kb["repetitions"].median())
    cv = kb["cv"].median()
    noise = (f"the median of {reps} repetitions per tuning, median CV {100 * cv:.1f} %" if reps > 1 else
             "one measurement per tuning: differences of a few per cent are within this machine's noise")
    return (f"## Schedule and chunk size (kernel benchmarks, ms per call)\n\nGoogle Benchmark, real time, "
            f"frozen dam-break state; {noise}.\n\n"
            + table(["kernel", "variant", "threads", "best tuning (ms)", "default (ms)", "worst tuning (ms)",
                     "default / best"], rows))


def throughput_section(results: Results, summary: pd.DataFrame) -> str:
    rate = stats.pair_throughput(results, stats.default_tunings(results, summary))
    if rate.empty:
        return "## Pair throughput\n\nNo in-range pair counts in these records."
    per_pair, peak = stats.flops_per_pair(results), stats.compute_ceiling_per_core(results)
    order = {k: i for i, k in enumerate(results.kernels)}
    rows = []
    for r in rate.assign(o=rate["kernel"].map(order)).sort_values(["o", "threads", "rate"]).itertuples():
        gflops = r.rate * per_pair[r.kernel] / 1e9 if r.kernel in per_pair else float("nan")
        rows.append([r.kernel, r.variant, r.tuning, r.threads, f"{r.rate:.3e}", _fmt(per_pair.get(r.kernel), ".1f"),
                     _fmt(gflops, ".2f"), _fmt(100 * gflops * 1e9 / peak if peak else None, ".1f", " %")])
    return section("Pair throughput per core (full runs, medians)",
                   "In-range pair interactions per second per core; modelled flops per in-range pair "
                   "(candidate tests included) from the kernel benchmarks' cost model; the fraction is of "
                   "the measured peak per core. The pairs are the physics' (the textbook's passes): a "
                   "variant that sums fixed pairs once is credited with them (nlist_avx512's counter "
                   "wall_wall_pairs_summed_once says how many).",
                   ["kernel", "variant", "tuning", "threads", "pairs/s/core", "flops/pair", "GFLOP/s/core",
                    "of peak"], rows)


def roofline_section(results: Results) -> str:
    roof = stats.roofline(results)
    if roof.empty:
        return "## Roofline\n\nNo kernel benchmarks with the cost model's bytes in these results."
    rows = [[r.kernel, r.variant, r.tuning, r.threads, f"{r.intensity:.3f}", f"{r.gflops_per_core:.2f}",
             _fmt(r.attainable_gflops, ".2f"), _fmt(100 * r.fraction if r.fraction == r.fraction else None, ".1f", " %")]
            for r in roof.itertuples()]
    return section("Roofline (kernel benchmarks, best tuning)",
                   "The cost model's flops and bytes per call (the textbook's work: 27-bucket candidates, "
                   "in-range pairs, no cache reuse assumed) over the measured time, per core; attainable = "
                   "min(peak, bandwidth x intensity) with the measured ceilings per core. Above 100 % a "
                   "variant does less than the textbook's work (nlist_avx512: no candidate tests in its "
                   "neighbour kernels, one walk for the pressure gradient, walls' wall-wall pairs summed "
                   "once, cached data reused): the model counts the physics' work, not the instructions run.",
                   ["kernel", "variant", "tuning", "threads", "flops/byte", "GFLOP/s/core", "attainable",
                    "of attainable"], rows)


def sweep_section(results: Results) -> str:
    runs = stats.sweep_points(results)
    rows = [[r.scene, r.sweep_label, r.variant, r.precision, r.threads, r.sweep_kind, f"{r.dt:g}", f"{r.spacing:g}",
             f"{r.particles:.0f}", r.steps, r.status, _fmt(r.seconds, ".2f"), _fmt(r.speedup_vs_reference, ".2f", "x"),
             _fmt(r.speedup_vs_fp64, ".2f", "x"),
             _fmt(r.ghosts, ".0f"), _fmt(100 * r.front_error_experiment, ".1f", " %"),
             _fmt(100 * r.front_difference_reference, ".2f", " %"), _fmt(r.front_max_difference_l0, ".2f"),
             _fmt(r.pressure_l2_final, ".2e"), _fmt(r.pressure_l2_cells_final, ".2e"),
             "-" if r.status == "ok" else (r.message or "").replace("|", "/")] for r in runs.itertuples()]
    notes = []
    for kind in runs["sweep_kind"].unique():
        if kind == "spacing":
            points = runs[runs["sweep_kind"] == kind]
            b, w = stats.cost_growth(points), stats.cost_growth(points, "pairs_per_step")
            ns = 1e9 * points["seconds_per_step"] / points["pairs_per_step"]
            notes.append(f"Cost growth with resolution: seconds per step ~ N^{b:.2f} in particles, "
                         f"~ W^{w:.2f} in the work W (in-range pairs per step, all kernels): "
                         f"{ns.min():.1f}-{ns.max():.1f} ns per pair (least squares in log-log over the "
                         "completed runs; 1 is linear). The fluid share grows as l0 shrinks (fluid ~ l0^-3, "
                         "walls ~ l0^-2), and fluid particles carry more kernels than walls.")
    return ("## Sweep: speed against accuracy\n\nEach group's first run is its reference (the smallest dt, "
            "the finest l0, the full model, fp64 at the same origin). Speed-up: the reference's wall time "
            "over the run's. Surge front: mean error against Martin & Moyce (1952) at the experiment's "
            "points before the far wall; mean difference from the reference at the times both reached; "
            "largest difference from the reference at any step (in l0, when both step alike). Pressure: "
            "relative L2 difference from the reference at the run's end, particle by particle and "
            "averaged over cubes of 4 l0 (earlier fixed times in runs.jsonl and the precision figure). A run the guard stopped is reported with its step and "
            "reason and has no error.\n\n" + "".join(n + "\n\n" for n in notes)
            + table(["scene", "run", "variant", "precision", "threads", "kind", "dt s", "l0 m", "particles", "steps",
                     "status", "seconds", "speed-up vs reference", "vs same layout in fp64", "lost particles", "front error vs experiment",
                     "front vs reference", "max front vs reference [l0]", "pressure L2 vs reference",
                     "pressure L2, 4 l0 cells",
                     "stopped because"], rows))


def ranks_section(results: Results) -> str:
    rows = stats.ranks_table(results)
    body = [[r.scene, r.base, r.tuning, r.ranks, r.threads, r.n, _fmt(r.seconds_per_step * 1e3, ".2f"),
             _fmt(r.single_node * 1e3, ".2f"), _fmt(r.vs_one_rank, ".2f", "x"), _fmt(100 * r.halo_share, ".1f", " %"),
             _fmt(r.bytes_per_step / 1e6, ".3f"), _fmt(r.setup_per_step * 1e3, ".2f"),
             _fmt(r.wait_per_step * 1e3, ".2f"), _fmt(r.transfer_per_step * 1e3, ".2f"),
             _fmt(r.compute_imbalance, ".3f")] for r in rows.itertuples()]
    return section("MPI ranks x threads (hybrid variants)",
                   "Medians over repeats. single node: the inner variant in one process at the same threads. "
                   "halo: the largest share of a rank's particles that are copies of a neighbour's; MB/step: "
                   "all ranks' sends; set-up, wait, transfer: the slowest rank's ms per step in the exchange "
                   "(packing and reload; the sizes' all-to-all, where a rank waits for the slowest; the payload); "
                   "imbalance: the ranks' largest compute time over their mean.",
                   ["scene", "variant", "tuning", "ranks", "threads", "runs", "ms/step", "single node ms/step",
                    "vs 1 rank", "halo", "MB/step", "set-up ms", "wait ms", "transfer ms", "imbalance"], body)


def write(results: Results, summary: pd.DataFrame, written: dict[str, pathlib.Path], path: pathlib.Path):
    every = {**{name: title for name, (title, _) in figures.FIGURES.items()},
             figures.RANKS_FIGURE[0]: figures.RANKS_FIGURE[1],
             figures.SWEEP_FIGURE[0]: figures.SWEEP_FIGURE[1],
             **{name: title for name, title in figures.SWEEP_KIND_FIGURES.values()}}
    figs = "\n".join(f"- [{title}](figures/{name})" for name, title in every.items() if name in written)
    inline = "\n\n".join(f"### {title}\n\n![{title}](figures/{name})" for name, title in every.items()
                         if name in written)
    n_ok = int((results.runs["status"] == "ok").sum())
    n_unmeasured = int((results.runs["status"] == NOT_MEASURED).sum())
    unmeasured = (f" {n_unmeasured} record{'s' if n_unmeasured != 1 else ''} with no measured step "
                  "(status ok but measured_steps < 1 or wall_seconds 0: only the warm-up step ran) "
                  "left out of every median." if n_unmeasured else "")
    parts = [
        f"# Benchmark report: {results.directory.name}",
        f"{n_ok} completed runs of {len(results.runs)} records, {len(summary)} configurations; "
        f"{len(results.kernel_benchmarks)} kernel benchmarks.{unmeasured} Written by `python -m analysis report`; "
        "regenerate rather than edit.",
        "Figures:\n\n" + figs,
        context_section(results),
    ]
    if not summary.empty or stats.sweep_points(results).empty:
        parts += [paper_section(results, summary), runs_section(results, summary), failed_section(results),
                  breakdown_section(results, summary), speedup_section(results, summary),
                  scaling_section(results, summary), tuning_section(results), throughput_section(results, summary), roofline_section(results)]
    if not stats.ranks_table(results).empty:
        parts.append(ranks_section(results))
    if not stats.sweep_points(results).empty:
        parts.append(sweep_section(results))
    parts.append("## Figures\n\n" + inline)
    replace_text(path, "\n\n".join(parts) + "\n")  # whole or the old one, never half
    return path


def report(results: Results) -> pathlib.Path:
    summary = stats.summarize(results)
    written = figures.write_all(results, summary, results.directory / "figures")
    return write(results, summary, written, results.directory / "REPORT.md")
