"""Numbers quoted in Markdown from results directories: checked against them, or rewritten.

Two markers, both HTML comments (they vanish when the Markdown is rendered):
  <!-- q DIR QUERY -->11.1x<!-- /q -->          one number, computed by QUERY from DIR
  <!-- results-table DIR KIND [key=value ...] -->
  ...generated table...
  <!-- /results-table -->
DIR is a path from the repository's root. Every value comes from that one directory, loaded
by analysis.results and summarised by analysis.stats as the report does, so a quote equals
the report's number. A written number holds when it equals the computed one rounded to the
decimals written ("11.1x" holds 11.05 to 11.15); a "%" after it means the value x 100.
"""
from __future__ import annotations

import dataclasses
import functools
import json
import math
import pathlib
import re
import shlex

import numpy as np
import pandas as pd

from analysis import stats
from analysis.results import BASELINE, ROOT, ResultsError, load

QUOTE = re.compile(r"(?P<head><!-- q (?P<args>[^>]*?) -->)(?P<text>.*?)(?P<tail><!-- /q -->)",
                   re.S)
TABLE = re.compile(r"(?P<head><!-- results-table (?P<args>[^>]*?) -->\n)(?P<body>.*?)"
                   r"(?P<tail><!-- /results-table -->)", re.S)
NUMBER = re.compile(r"[-+]?\d[\d,]*(?:\.\d+)?(?:e[-+]?\d+)?")
COMMENT = re.compile(r"<!--.*?-->", re.S)
# A results directory named in prose or a link: it must exist.
CITED = re.compile(r"results/\d{8}[\w.,-]*(?:/[\w.,-]+)*")


class QuoteError(Exception):
    """A quote that cannot be computed: its query is malformed or names what the directory lacks."""


@dataclasses.dataclass
class Problem:
    path: pathlib.Path
    line: int
    message: str

    def __str__(self) -> str:
        return f"{self.path}:{self.line}: {self.message}"


# --- values -------------------------------------------------------------------------------

@functools.cache
def _load(directory: str):
    path = ROOT / directory
    if not path.is_dir():
        raise QuoteError(f"no results directory {directory}")
    try:
        return load(path)
    except ResultsError as e:
        raise QuoteError(f"{directory} cannot be analysed: {e}") from None


@functools.cache
def _summary(directory: str) -> pd.DataFrame:
    """The report's summary of a directory: one row a configuration, with its speed-ups."""
    results = _load(directory)
    return stats.with_speedups(stats.summarize(results), stats.fp64_siblings(results))


def _config(directory: str, config: str) -> pd.Series:
    """The summary row of variant[@target]/tuning/threads (the directory's only scene and steps)."""
    parts = config.split("/")
    if len(parts) != 3 or not parts[2].isdigit():
        raise QuoteError(f"configuration {config!r} is not variant/tuning/threads")
    summary = _summary(directory)
    rows = summary[(summary["variant"] == parts[0]) & (summary["tuning"] == parts[1])
                   & (summary["threads"] == int(parts[2]))]
    if rows.empty:
        have = ", ".join(f"{r.variant}/{r.tuning}/{r.threads}" for r in summary.itertuples())
        raise QuoteError(f"no configuration {config} in {directory} (it has: {have or 'none'})")
    if len(rows) > 1:
        raise QuoteError(f"{config} is ambiguous in {directory} (several scenes or step counts)")
    return rows.iloc[0]


def _sweep_row(directory: str, label: str) -> pd.Series:
    points = stats.sweep_points(_load(directory))
    rows = points[points["sweep_label"] == label]
    if rows.empty:
        raise QuoteError(f"no sweep point {label!r} in {directory} "
                         f"(it has: {', '.join(map(repr, points['sweep_label']))})")
    return rows.iloc[0]


def _at_time(series: list, time: float) -> float:
    """The value of (time, value) pairs at the time nearest to time."""
    if not series:
        raise QuoteError("no pressure comparison in this sweep point")
    return min(series, key=lambda p: abs(p[0] - time))[1]


def _kernel(directory: str, kernel: str) -> str:
    kernels = _load(directory).kernels
    if kernel not in kernels:
        raise QuoteError(f"no kernel {kernel!r} in {directory} (it has: {', '.join(kernels)})")
    return kernel


SWEEP_FIELDS = ("seconds", "particles", "front_error_experiment", "front_difference_reference",
                "front_max_difference_l0", "unstable_step", "speedup_vs_reference",
                "speedup_vs_fp64", "pressure_l2_final", "pressure_l2_cells_final", "dt", "spacing")
CONFIG_FIELDS = ("median", "min", "max", "cv", "n", "vs_baseline", "vs_one_thread", "efficiency",
                 "vs_fp64")
QUERIES = {
    **{k: f"{k} VARIANT[@TARGET]/TUNING/THREADS" for k in CONFIG_FIELDS},
    "ratio": "ratio SLOWER FASTER: median of the first over the second",
    "kernel_ms": "kernel_ms KERNEL CONFIG: median ms a step in that kernel",
    "step_ms": "step_ms CONFIG: median ms a step",
    "kernel_scaling": "kernel_scaling KERNEL CONFIG: speed-up over the same at 1 thread",
    "pairs": "pairs median|min|max CONFIG: efficiency of repeat pairs",
    "sweep": "sweep LABEL FIELD (or pressure_l2@TIME, pressure_l2_cells@TIME)",
    "growth": "growth particles|pairs_per_step: cost exponent over a sweep",
    "machine": "machine peak_flops|cache_copy|memory_copy: the machine's own speed-up",
    "context": "context KEY.PATH: a number in context.json",
    "model": "model KEY.PATH: a number in a model directory's model.json (python -m analysis model)",
    "ranks": "ranks FIELD VARIANT[@TARGET][:RANKS]/TUNING/THREADS: a hybrid MPI run's decomposition "
             "(stats.ranks_table: halo_share, bytes_per_step, setup_per_step, wait_per_step, "
             "transfer_per_step, compute_imbalance, vs_one_rank, single_node)",
}
RANKS_FIELDS = ("halo_share", "bytes_per_step", "setup_per_step", "wait_per_step", "transfer_per_step",
                "compute_imbalance", "vs_one_rank", "single_node", "seconds_per_step")


def _ranks_value(directory: str, field: str, config: str) -> float:
    if field not in RANKS_FIELDS:
        raise QuoteError(f"ranks field {field!r} is not one of {', '.join(RANKS_FIELDS)}")
    row = _config(directory, config)  # the configuration must exist
    base, _, ranks = row["variant"].partition(":")
    table = stats.ranks_table(_load(directory))
    mine = table[(table["base"] == base) & (table["tuning"] == row["tuning"])
                 & (table["threads"] == row["threads"]) & (table["ranks"] == int(ranks or 1))]
    if mine.empty:
        raise QuoteError(f"{config} is no hybrid MPI configuration in {directory}")
    return float(mine.iloc[0][field])


def _sweep_value(directory: str, label: str, field: str) -> float:
    row = _sweep_row(directory, label)
    if "@" in field:
        name, time = field.split("@", 1)
        if name not in ("pressure_l2", "pressure_l2_cells"):
            raise QuoteError(f"{name!r} has no values over time")
        return float(_at_time(row[name], float(time)))
    if field not in SWEEP_FIELDS:
        raise QuoteError(f"sweep field {field!r} is not one of {', '.join(SWEEP_FIELDS)}")
    return float(row[field])


def _pairs(directory: str, statistic: str, config: str) -> float:
    """The median, min or max efficiency of a configuration's repeat pairs (stats.repeat_pairs)."""
    if statistic not in ("median", "min", "max"):
        raise QuoteError(f"pairs takes median, min or max, not {statistic!r}")
    row = _config(directory, config)
    pairs = stats.repeat_pairs(_load(directory))
    mine = pairs[(pairs["variant"] == row["variant"]) & (pairs["tuning"] == row["tuning"])
                 & (pairs["threads"] == row["threads"])]["efficiency"]
    if mine.empty:
        raise QuoteError(f"{config} has no repeat pairs at 1 thread and more in {directory}")
    return float(getattr(mine, statistic)())


def _context(directory: str, keys: str) -> float:
    value = _load(directory).context
    for key in keys.split("."):
        if not isinstance(value, dict) or key not in value:
            raise QuoteError(f"context.json of {directory} has no {keys}")
        value = value[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise QuoteError(f"{keys} in context.json of {directory} is not a number")
    return float(value)


def _model_value(directory: str, keys: str) -> float:
    path = ROOT / directory / "model.json"
    if not path.exists():
        raise QuoteError(f"{directory} has no model.json (python -m analysis model writes it)")
    value = json.loads(path.read_text(encoding="utf-8"))
    for key in keys.split("."):
        if not isinstance(value, dict) or key not in value:
            raise QuoteError(f"model.json of {directory} has no {keys}")
        value = value[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise QuoteError(f"{keys} in model.json of {directory} is not a finite number")
    return float(value)


def evaluate(directory: str, query: list[str]) -> float:
    """The number QUERY names in DIRECTORY (see QUERIES)."""
    if not query:
        raise QuoteError("empty query")
    op, args = query[0], query[1:]
    if op not in QUERIES:
        raise QuoteError(f"unknown query {op!r} (one of {', '.join(QUERIES)})")
    wanted = {"ratio": 2, "kernel_ms": 2, "kernel_scaling": 2, "pairs": 2, "sweep": 2, "ranks": 2}.get(op, 1)
    if len(args) != wanted:
        raise QuoteError(f"{op} takes {wanted} argument(s), not {len(args)}: {QUERIES[op]}")
    if op in CONFIG_FIELDS:
        return float(_config(directory, args[0])[op])
    if op == "ratio":  # how many times faster the second configuration is than the first
        return float(_config(directory, args[0])["median"] / _config(directory, args[1])["median"])
    if op == "kernel_ms":
        return float(_config(directory, args[1])[f"step_{_kernel(directory, args[0])}"] * 1e3)
    if op == "step_ms":
        return float(_config(directory, args[0])["seconds_per_step"] * 1e3)
    if op == "kernel_scaling":  # a kernel's speed-up over the same configuration at 1 thread
        column = f"step_{_kernel(directory, args[0])}"
        one = _config(directory, "/".join(args[1].split("/")[:2] + ["1"]))
        return float(one[column] / _config(directory, args[1])[column])
    if op == "pairs":
        return _pairs(directory, args[0], args[1])
    if op == "ranks":
        return _ranks_value(directory, args[0], args[1])
    if op == "model":
        return _model_value(directory, args[0])
    if op == "sweep":
        return _sweep_value(directory, args[0], args[1])
    if op == "growth":  # exponent b of seconds per step ~ x^b over a sweep's completed runs
        if args[0] not in ("particles", "pairs_per_step"):
            raise QuoteError(f"growth takes particles or pairs_per_step, not {args[0]!r}")
        return stats.cost_growth(stats.sweep_points(_load(directory)), by=args[0])
    if op == "machine":  # the machine's own speed-up from 1 thread to all cores
        scaling = stats.machine_scaling(_load(directory))
        if args[0] not in scaling:
            raise QuoteError(f"no machine scaling {args[0]!r} in {directory}")
        return float(scaling[args[0]]["median_speedup"])
    return _context(directory, args[0])


# --- numbers as written -------------------------------------------------------------------

@dataclasses.dataclass
class Written:
    """The first number of a quote's text: where it is, its value, and half its last digit."""
    match: re.Match
    value: float
    half: float
    scale: float  # 0.01 for a percentage

    @classmethod
    def parse(cls, text: str) -> "Written":
        m = NUMBER.search(text)
        if not m:
            raise QuoteError(f"no number in {text!r}")
        mantissa, _, exponent = m.group().replace(",", "").partition("e")
        decimals = len(mantissa.partition(".")[2])
        scale = 0.01 if text[m.end():].lstrip().startswith("%") else 1.0
        half = 0.5 * 10.0 ** (int(exponent or 0) - decimals) * scale
        return cls(m, float(m.group().replace(",", "")) * scale, half, scale)

    def holds(self, value: float) -> bool:
        return math.isfinite(value) and abs(value - self.value) <= self.half * (1 + 1e-9) + 1e-15

    def like(self, value: float) -> str:
        """value written as this number is: the same decimals, separators and exponent."""
        written = self.match.group()
        mantissa, _, exponent = written.replace(",", "").partition("e")
        decimals = len(mantissa.partition(".")[2])
        value /= self.scale
        if exponent:
            return f"{value / 10 ** int(exponent):.{decimals}f}e{int(exponent)}"
        return f"{value:,.{decimals}f}" if "," in written else f"{value:.{decimals}f}"


def check_number(text: str, value: float) -> str | None:
    """None when text's number is value rounded as written, else the number as it should read."""
    written = Written.parse(text)
    return None if written.holds(value) else written.like(value)


# --- tables -------------------------------------------------------------------------------

def _options(args: list[str]) -> dict[str, str]:
    options = {}
    for a in args:
        key, eq, value = a.partition("=")
        if not eq:
            raise QuoteError(f"table option {a!r} is not key=value")
        options[key] = value
    return options


def _rows(directory: str, options: dict) -> pd.DataFrame:
    """The summary rows a table shows, at default tunings (every tuning with tunings=all): the
    variants asked for in that order, else every variant in the report's order (the baseline,
    then slowest to fastest)."""
    results = _load(directory)
    frame = _summary(directory)
    if options.get("tunings") != "all":
        frame = stats.default_tunings(results, frame)
    wanted = options["variants"].split(",") if "variants" in options else results.variants()
    missing = [v for v in wanted if v not in set(frame["variant"])]
    if missing and "variants" in options:
        raise QuoteError(f"no variant {', '.join(missing)} in {directory}")
    order = {v: i for i, v in enumerate(wanted)}
    frame = frame[frame["variant"].isin(order)]
    frame = frame.assign(o=frame["variant"].map(order))
    return frame.sort_values(["o", "tuning", "threads"], kind="stable").drop(columns="o")


def _cv(cv: float) -> str:
    return "-" if not np.isfinite(cv) else f"{cv * 100:.1f} %"


def _x(value: float) -> str:
    return "-" if not np.isfinite(value) else f"{value:.2f}x"


def _percent(value: float, digits: int = 1) -> str:
    return "-" if not np.isfinite(value) else f"{value * 100:.{digits}f} %"


def _seconds(value: float) -> str:
    return f"{value:.1f}" if value >= 100 else f"{value:.2f}"


def _row(*cells) -> str:
    return "| " + " | ".join(map(str, cells)) + " |"


def _header(*names) -> list[str]:
    return [_row(*names), "|" + "---|" * len(names)]


def table_configs(directory: str, options: dict) -> list[str]:
    """One row a configuration: runs, median, min, CV, speed-ups over aos_serial and 1 thread."""
    lines = _header("variant/tuning/threads", "runs", "median s", "min s", "CV",
                    f"vs {BASELINE}", "vs its 1 thread")
    for r in _rows(directory, options).itertuples():
        lines.append(_row(f"{r.variant}/{r.tuning}/{r.threads}", r.n, _seconds(r.median),
                          _seconds(r.min), _cv(r.cv), _x(r.vs_baseline), _x(r.vs_one_thread)))
    return lines


def _times(rows: pd.DataFrame) -> str:
    """A configuration's median seconds, with its fastest repeat and CV; "-" when not run."""
    if rows.empty:
        return "-"
    r = rows.iloc[0]
    return f"{_seconds(r['median'])} ({_seconds(r['min'])}, {_cv(r['cv'])})"


def table_threads(directory: str, options: dict) -> list[str]:
    """One row a variant: 1 thread and all threads (median, min, CV), speed-up, efficiency."""
    frame = _rows(directory, options)
    most = int(frame["threads"].max())
    lines = _header("variant", "1 thread: median s (min, CV)",
                    f"{most} threads: median s (min, CV)", f"vs {BASELINE}, 1 thread",
                    f"{most}-thread efficiency")
    for variant, rows in frame.groupby("variant", sort=False):
        one, many = rows[rows["threads"] == 1], rows[rows["threads"] == most]
        cells = [_times(one), _times(many) if most > 1 else "-"]
        speedup = _x(one["vs_baseline"].iloc[0]) if not one.empty else "-"
        efficiency = f"{many['efficiency'].iloc[0]:.2f}" if most > 1 and not many.empty else "-"
        lines.append(_row(variant, *cells, speedup, efficiency))
    return lines


def table_kernels(directory: str, options: dict) -> list[str]:
    """Median ms a step per kernel (those the configurations spend time in), a configuration a
    row."""
    results, frame = _load(directory), _rows(directory, options)
    kernels = [k for k in results.kernels if (frame[f"step_{k}"].fillna(0) > 5e-6).any()]
    lines = _header("variant/threads", "step", *kernels)
    for r in frame.itertuples():
        cells = [f"{getattr(r, f'step_{k}') * 1e3:.2f}" for k in kernels]
        lines.append(_row(f"{r.variant}/{r.threads}", f"{r.seconds_per_step * 1e3:.2f}", *cells))
    return lines


def table_sweep(directory: str, options: dict) -> list[str]:
    """One row a sweep point, in the order run: status, seconds, front errors, speed-up."""
    points = stats.sweep_points(_load(directory))
    lines = _header("point", "status", "s", "front vs Martin & Moyce", "front vs reference",
                    "faster than reference")
    for r in points.itertuples():
        status = r.status
        if r.status != "ok" and np.isfinite(r.unstable_step):
            status = f"{r.status} at step {int(r.unstable_step)}"
        lines.append(_row(r.sweep_label, status, _seconds(r.seconds),
                          _percent(r.front_error_experiment),
                          _percent(r.front_difference_reference, 2), _x(r.speedup_vs_reference)))
    return lines


def _threads_label(counts) -> str:
    counts = sorted(set(counts))
    return f"{'/'.join(map(str, counts))} {'thread' if counts == [1] else 'threads'}"


def table_ladder(directory: str, options: dict) -> list[str]:
    """A technique ladder: subdirectories roundR-K-BUILD, one variant built at each rung K and
    run in rounds; one row a rung, one column a round (median seconds at each thread count)."""
    subs = sorted(p for p in (ROOT / directory).iterdir() if (p / "runs.jsonl").exists())
    if not subs:
        raise QuoteError(f"{directory} holds no roundR-K-BUILD directories")
    rungs: dict[int, dict[int, str]] = {}
    for sub in subs:
        m = re.fullmatch(r"round(\d+)-(\d+)-\w+", sub.name)
        if not m:
            raise QuoteError(f"{sub.name} is not roundR-K-BUILD")
        summary = _summary(str(sub.relative_to(ROOT)))
        times = " / ".join(_seconds(t) for t in summary.sort_values("threads")["median"])
        rungs.setdefault(int(m.group(2)), {})[int(m.group(1))] = times
    rounds = sorted({r for cells in rungs.values() for r in cells})
    threads = _threads_label(_summary(str(subs[0].relative_to(ROOT)))["threads"])
    lines = _header("rung", *(f"round {r}, s ({threads})" for r in rounds))
    for rung in sorted(rungs):
        lines.append(_row(rung, *(rungs[rung].get(r, "-") for r in rounds)))
    return lines


def _plural(count: int, word: str) -> str:
    return f"{count} {word}" if count == 1 else f"{count} {word}s"


def _holds(results) -> str:
    """What a directory holds, in a line: a sweep's kind and runs, or a bench's configurations."""
    runs = results.runs
    kinds = sorted(k for k in set(runs["sweep_kind"]) if k)
    variants = ", ".join(dict.fromkeys(runs["variant"]))
    if kinds:
        return f"{' '.join(kinds)} sweep, {_plural(len(runs), 'run')}: {variants}"
    repeats = runs[runs["status"] == "ok"].groupby(["variant", "tuning", "threads"]).size()
    low, high = int(repeats.min()), int(repeats.max())
    spread = _plural(high, "repeat") if low == high else f"{low}-{high} repeats"
    return (f"{runs['scene'].iloc[0]}, {runs['steps'].max()} steps, "
            f"{_threads_label(runs['threads'])}, {spread}: {variants}")


def _holds_many(subs: list[pathlib.Path], loaded: list) -> str:
    """A folder of results directories: a set of sweeps, or the rounds of a ladder."""
    if all((r.runs["sweep_kind"] != "").all() for r in loaded):
        return "sweeps: " + ", ".join(f"{s.name} ({_plural(len(r.runs), 'run')})"
                                      for s, r in zip(subs, loaded))
    return (f"{len(subs)} directories ({subs[0].name} ... {subs[-1].name}), "
            f"each {_holds(loaded[0])}")


def _link(page: pathlib.Path, target: pathlib.Path) -> str:
    """target relative to the folder of page (both inside the repository)."""
    up = [".."] * (len(page.resolve().relative_to(ROOT).parts) - 1)
    return pathlib.Path(*up, target.relative_to(ROOT)).as_posix()


def _citations(name: str, pages: list[pathlib.Path], index: pathlib.Path) -> str:
    cited = [p for p in pages
             if p.resolve() != index.resolve() and name in p.read_text(encoding="utf-8")]
    return ", ".join(f"[{p.relative_to(ROOT)}]({_link(index, p)})" for p in cited) or "-"


def _model_row(top: pathlib.Path, page: pathlib.Path, pages: list[pathlib.Path]) -> str:
    """A model directory's index row: no runs of its own, its inputs' directories named."""
    model = json.loads((top / "model.json").read_text(encoding="utf-8"))
    inputs = sorted({m["directory"] for m in model.get("measured", {}).values()}
                    | ({model["threads"]["directory"]} if "threads" in model else set()))
    date = re.match(r"(\d{4})(\d{2})(\d{2})", top.name)
    return _row(f"[{top.name}]({_link(page, top)})", "-".join(date.groups()) if date else "?",
                "- (a model)", "the scaling model, from " + ", ".join(
                    pathlib.Path(i).name for i in inputs), _citations(top.name, pages, page))


def table_index(directory: str, options: dict, page: pathlib.Path) -> list[str]:
    """Each results directory under DIRECTORY: date, host CPU, what it holds, pages citing it."""
    pages = sorted([ROOT / "README.md", *(ROOT / "docs").rglob("*.md")])
    lines = _header("directory", "date", "host CPU", "holds", "cited by")
    for top in sorted(p for p in (ROOT / directory).iterdir() if p.is_dir()):
        subs = [top] if (top / "runs.jsonl").exists() else sorted(
            p for p in top.iterdir() if (p / "runs.jsonl").exists())
        if not subs and (top / "model.json").exists():
            lines.append(_model_row(top, page, pages))
            continue
        if not subs:
            continue
        loaded = [_load(str(s.relative_to(ROOT))) for s in subs]
        context = loaded[0].context
        cpu = context.get("cpu", {})
        isa = "AVX-512" if "avx512f" in cpu.get("isa", []) else "no AVX-512"
        host = f"{cpu.get('model', '?')}, {cpu.get('physical_cores', '?')} cores, {isa}"
        holds = _holds(loaded[0]) if subs == [top] else _holds_many(subs, loaded)
        lines.append(_row(f"[{top.name}]({_link(page, top)})", context.get("date", "?")[:10],
                          host, holds, _citations(top.name, pages, page)))
    return lines


TABLES = {"configs": table_configs, "threads": table_threads, "kernels": table_kernels,
          "sweep": table_sweep, "ladder": table_ladder}


def render_table(args: list[str], page: pathlib.Path) -> list[str]:
    if len(args) < 2:
        raise QuoteError("results-table takes DIR KIND [key=value ...]")
    directory, kind, options = args[0], args[1], _options(args[2:])
    if not (ROOT / directory).is_dir():
        raise QuoteError(f"no results directory {directory}")
    if kind == "index":
        return table_index(directory, options, page)
    if kind not in TABLES:
        raise QuoteError(f"unknown table kind {kind!r} (one of {', '.join([*TABLES, 'index'])})")
    return TABLES[kind](directory, options)


# --- files --------------------------------------------------------------------------------

def _line(text: str, pos: int) -> int:
    return text.count("\n", 0, pos) + 1


def _first_difference(written: str, expected: str) -> tuple[int, str, str]:
    got, want = written.splitlines(), expected.splitlines()
    at = next((i for i, (a, b) in enumerate(zip(got, want)) if a != b), min(len(got), len(want)))
    line = lambda lines: lines[at] if at < len(lines) else "(nothing)"  # noqa: E731
    return at, line(got), line(want)


def process(path, write: bool = False) -> tuple[list[Problem], int]:
    """The problems of a Markdown file's quotes and tables (with write=True those that can be
    computed are rewritten in place instead) and how many quotes and tables it holds."""
    path = pathlib.Path(path)
    original = path.read_text(encoding="utf-8")
    problems: list[Problem] = []
    count = 0

    def table(m: re.Match) -> str:
        nonlocal count
        count += 1
        line = _line(original, m.start())
        try:
            expected = "\n".join(render_table(shlex.split(m.group("args")), path)) + "\n"
        except (QuoteError, ValueError) as e:
            problems.append(Problem(path, line, f"cannot verify table {m.group('args')}: {e}"))
            return m.group()
        if expected == m.group("body") or write:
            return m.group("head") + expected + m.group("tail")
        at, got, want = _first_difference(m.group("body"), expected)
        problems.append(Problem(path, line + 1 + at, f"table {m.group('args')} differs from its "
                                                     f"directory: written {got!r}, the directory "
                                                     f"gives {want!r}"))
        return m.group()

    text = TABLE.sub(table, original)

    def quote(m: re.Match) -> str:
        nonlocal count
        count += 1
        line = _line(text, m.start())
        try:
            args = shlex.split(m.group("args"))
            if not args:
                raise QuoteError("a quote names no directory")
            value = evaluate(args[0], args[1:])
            if not math.isfinite(value):
                raise QuoteError("the directory gives no finite value")
            written = Written.parse(m.group("text"))
        except (QuoteError, ValueError) as e:
            problems.append(Problem(path, line, f"cannot verify quote {m.group('args')}: {e}"))
            return m.group()
        if written.holds(value):
            return m.group()
        if write:
            body = m.group("text")
            start, end = written.match.span()
            body = body[:start] + written.like(value) + body[end:]
            return m.group("head") + body + m.group("tail")
        problems.append(Problem(path, line, f"{m.group('args')}: written {m.group('text')!r}, "
                                            f"the directory gives {written.like(value)}"))
        return m.group()

    text = QUOTE.sub(quote, text)
    # Directories named outside the markers (a quote's own is checked when it is computed);
    # comments are blanked rather than cut, so that positions keep their lines.
    prose = COMMENT.sub(lambda c: re.sub(r"[^\n]", " ", c.group()), text)
    for m in CITED.finditer(prose):
        if not (ROOT / m.group().rstrip(".,")).exists():
            problems.append(Problem(path, _line(text, m.start()), f"{m.group()} does not exist"))
    if write and text != original:
        path.write_text(text, encoding="utf-8")
    return problems, count


def markdown_files(paths) -> list[pathlib.Path]:
    files = []
    for p in map(pathlib.Path, paths):
        files.extend(sorted(p.rglob("*.md")) if p.is_dir() else [p])
    return files


def run(paths, write: bool = False) -> int:
    """Checks (write=True: rewrites) every quote and table; 0 when all hold, else 1, naming
    each that does not (file:line, written against computed) or cannot be computed."""
    problems, total, files = [], 0, markdown_files(paths)
    for f in files:
        found, count = process(f, write)
        problems += found
        total += count
    for p in problems:
        print(p)
    print(f"{'rewrote' if write else 'checked'} {total} quotes and tables in {len(files)} files: "
          f"{len(problems)} {'left unverifiable' if write else 'problems'}")
    return 1 if problems else 0
