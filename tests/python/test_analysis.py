"""The analysis package on the committed fixture results directory: loading, arithmetic,
figures, REPORT.md against the raw data, and compare's noise rule."""
import json
import math
import re
import shutil
import statistics
import subprocess
import sys

import matplotlib.image
import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT))
from analysis import compare, figures, report, stats  # noqa: E402
from analysis.results import ResultsError, latest, load  # noqa: E402

FIXTURE = ROOT / "tests" / "python" / "fixtures" / "results_small"
PYTHON = sys.executable


@pytest.fixture
def results_dir(tmp_path):
    """A writable copy of the fixture (report writes into the directory)."""
    return pathlib_copy(FIXTURE, tmp_path / "20261212-000000-fixture")


def pathlib_copy(src, dst):
    shutil.copytree(src, dst)
    return dst


def raw_records(directory):
    return [json.loads(line) for line in (directory / "runs.jsonl").read_text().splitlines()]


def config_row(summary, variant, tuning, threads):
    rows = summary[(summary["variant"] == variant) & (summary["tuning"] == tuning) & (summary["threads"] == threads)]
    assert len(rows) == 1, f"{variant}/{tuning}/{threads}: {len(rows)} rows"
    return rows.iloc[0]


def test_loading_keeps_every_record_and_tolerates_missing_optional_fields():
    r = load(FIXTURE)
    assert len(r.runs) == len(raw_records(FIXTURE)) == 14
    assert r.kernels[0] == "bucket" and r.kernels.index("pressure") < r.kernels.index("pressure_gradient")
    unstable = r.runs[r.runs["status"] == "unstable"]
    assert list(unstable["variant"]) == ["soa_avx512"] and "moved 3.1 l0" in unstable["message"].iloc[0]
    # the aosoa 1-thread record was written without candidates_per_second and counters
    lacking = r.runs[(r.runs["variant"] == "aosoa_avx512") & (r.runs["threads"] == 1)].iloc[0]
    assert math.isnan(lacking["candidates_per_second"]) and lacking["seconds"] == pytest.approx(4.0)
    assert lacking["pairs_per_step_pressure"] == 1200000.0
    assert len(r.kernel_benchmarks) == len(json.loads((FIXTURE / "kernels.json").read_text())["benchmarks"])
    assert set(r.kernel_benchmarks["tuning"]) >= {"static", "dynamic,64", "guided", "none"}


def test_unstable_runs_are_left_out_of_the_timings():
    summary = stats.summarize(load(FIXTURE))
    assert summary[(summary["variant"] == "soa_avx512") & (summary["threads"] == 2)].empty
    assert not summary[(summary["variant"] == "soa_avx512") & (summary["threads"] == 1)].empty


def test_medians_speedups_and_efficiency_against_hand_computed_values():
    s = stats.with_speedups(stats.summarize(load(FIXTURE)))
    serial = config_row(s, "aos_serial", "none", 1)  # runs of 10.0, 10.4, 9.8 s
    assert (serial["median"], serial["min"], serial["n"]) == (pytest.approx(10.0), pytest.approx(9.8), 3)
    assert serial["cv"] == pytest.approx(statistics.stdev([10.0, 10.4, 9.8]) / statistics.mean([10.0, 10.4, 9.8]))
    omp2 = config_row(s, "aos_omp", "dynamic,64", 2)  # 5.0, 5.1, 4.9 s; 1 thread 9.0, 9.2, 8.9 s
    assert omp2["vs_one_thread"] == pytest.approx(9.0 / 5.0)
    assert omp2["efficiency"] == pytest.approx(0.9)
    assert omp2["vs_baseline"] == pytest.approx(2.0)
    assert omp2["cv"] == pytest.approx(0.02)
    aosoa2 = config_row(s, "aosoa_avx512", "dynamic,64", 2)  # 2.5 s; 1 thread 4.0 s
    assert (aosoa2["vs_one_thread"], aosoa2["efficiency"], aosoa2["vs_baseline"]) == (
        pytest.approx(1.6), pytest.approx(0.8), pytest.approx(4.0))
    assert math.isnan(aosoa2["cv"])  # a single run: noise unmeasured, not zero
    static2 = config_row(s, "aos_omp", "static", 2)  # no static run at 1 thread
    assert math.isnan(static2["vs_one_thread"]) and static2["vs_baseline"] == pytest.approx(10.0 / 6.0)


def test_per_kernel_speedups_and_pair_rates_against_hand_computed_values():
    r = load(FIXTURE)
    summary = stats.summarize(r)
    speed = stats.kernel_speedups(r, stats.default_tunings(r, summary))
    omp2 = speed[(speed["variant"] == "aos_omp") & (speed["threads"] == 2)].iloc[0]
    # pressure is 30 % of the measured wall in both: 9.5 s against 4.5 s over 100 steps
    assert omp2["pressure"] == pytest.approx(9.5 / 4.5) and omp2["step"] == pytest.approx(9.5 / 4.5)
    aosoa1 = speed[(speed["variant"] == "aosoa_avx512") & (speed["threads"] == 1)].iloc[0]
    assert aosoa1["pressure"] == pytest.approx((0.30 * 9.5) / (0.35 * 3.5))
    assert math.isnan(aosoa1["relocate"])  # aos_serial spends nothing there: no ratio
    assert set(speed["tuning"]) == {"none", "dynamic,64"}  # default tunings only
    rate = stats.pair_throughput(r, summary)
    row = rate[(rate["kernel"] == "pressure") & (rate["variant"] == "aos_omp") & (rate["threads"] == 2)
               & (rate["tuning"] == "dynamic,64")].iloc[0]
    assert row["rate"] == pytest.approx(1200000.0 * 100 / (0.3 * 4.5) / 2)  # per core
    assert stats.flops_per_pair(r)["pressure"] == pytest.approx(40.0)


def test_roofline_against_hand_computed_values():
    roof = stats.roofline(load(FIXTURE))
    row = roof[(roof["kernel"] == "pressure") & (roof["variant"] == "aos_omp") & (roof["threads"] == 2)].iloc[0]
    assert row["tuning"] == "dynamic,64"  # the fastest tuning (18.0 ms)
    assert row["intensity"] == pytest.approx(0.25)  # the fixture's flops / bytes for pressure
    assert row["gflops_per_core"] == pytest.approx(2.6666666667 / 2)
    # ceilings per core: 192.46769 / 2 GFLOP/s and 23.07235 / 2 GB/s; bandwidth-bound at 0.25
    assert row["attainable_gflops"] == pytest.approx(23.07235 / 2 * 0.25)
    assert row["fraction"] == pytest.approx((2.6666666667 / 2) / (23.07235 / 2 * 0.25))
    assert set(roof["kernel"]) == {"bucket", "viscosity", "pressure"}
    assert len(roof) == len(roof.drop_duplicates(["kernel", "variant", "threads"]))


def test_every_figure_is_written_and_shows_something(results_dir):
    path = report.report(load(results_dir))
    text = path.read_text()
    for name in figures.FIGURES:
        png = results_dir / "figures" / name
        assert png.exists() and png.stat().st_size > 20_000, name
        pixels = matplotlib.image.imread(png)
        assert pixels.shape[0] > 300 and pixels.shape[1] > 600, name
        assert pixels[..., :3].std() > 0.05, f"{name} is blank"
        assert f"(figures/{name})" in text


def markdown_table(text, heading):
    section = text.split(f"## {heading}", 1)[1].split("\n## ", 1)[0]
    lines = [line for line in section.splitlines() if line.startswith("|")]
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    return [dict(zip(header, (c.strip() for c in line.strip("|").split("|")))) for line in lines[2:]]


def test_report_tables_match_the_raw_records(results_dir):
    text = report.report(load(results_dir)).read_text()
    rows = markdown_table(text, "Full runs")
    records = [r for r in raw_records(results_dir) if r["status"] == "ok"]
    configs = {(r["variant"], r["tuning"], r["threads"]) for r in records}
    assert {(row["variant"], row["tuning"], int(row["threads"])) for row in rows} == configs
    base = statistics.median(r["wall_seconds"] + r["warmup_seconds"] for r in records
                             if r["variant"] == "aos_serial")
    for row in rows:
        seconds = [r["wall_seconds"] + r["warmup_seconds"] for r in records
                   if (r["variant"], r["tuning"], r["threads"]) == (row["variant"], row["tuning"], int(row["threads"]))]
        assert float(row["median s"]) == pytest.approx(statistics.median(seconds), abs=5e-4)
        assert float(row["min s"]) == pytest.approx(min(seconds), abs=5e-4)
        assert int(row["runs"]) == len(seconds)
        assert float(row["vs aos_serial"].rstrip("x")) == pytest.approx(base / statistics.median(seconds), abs=5e-3)
    failed = markdown_table(text, "Runs that did not complete")
    assert [(f["variant"], f["status"]) for f in failed] == [("soa_avx512", "unstable")]
    breakdown = markdown_table(text, "Kernel breakdown")
    serial = next(b for b in breakdown if b["variant"] == "aos_serial")
    assert float(serial["pressure"]) == pytest.approx(1e3 * 0.3 * 9.5 / 100, abs=5e-3)
    assert "f1x7f1x7f1x7" in text and "likwid-perfctr cannot count here" in text


def planted(results_dir, tmp_path, factors, commit=None, kernel_factors=None):
    """A copy of the fixture with each matching configuration's times scaled."""
    new = pathlib_copy(results_dir, tmp_path / "new")
    doc = json.loads((new / "kernels.json").read_text())
    for b in doc["benchmarks"]:
        b["real_time"] *= (kernel_factors or {}).get(b["name"], 1.0)
    (new / "kernels.json").write_text(json.dumps(doc))
    lines = []
    for rec in raw_records(new):
        f = factors.get((rec["variant"], rec["tuning"], rec["threads"]), 1.0)
        rec["wall_seconds"] *= f
        rec["warmup_seconds"] *= f
        rec["kernel_seconds"] = {k: v * f for k, v in rec["kernel_seconds"].items()}
        lines.append(json.dumps(rec))
    (new / "runs.jsonl").write_text("\n".join(lines) + "\n")
    if commit:
        ctx = json.loads((new / "context.json").read_text())
        ctx["git"]["commit"] = commit
        (new / "context.json").write_text(json.dumps(ctx))
    return new


def test_compare_flags_a_planted_2x_change_and_not_a_1_percent_one(results_dir, tmp_path):
    slower = "pressure/aos_omp/dynamic,64/threads:2/real_time"
    new = planted(results_dir, tmp_path, {("aos_omp", "dynamic,64", 2): 2.0, ("aos_serial", "none", 1): 1.01},
                  kernel_factors={slower: 2.0, "pressure/aos_omp/static/threads:2/real_time": 1.01})
    table = compare.compare_runs(load(results_dir), load(new)).set_index(["variant", "tuning", "threads"])
    assert table.loc[("aos_omp", "dynamic,64", 2), "ratio"] == pytest.approx(2.0)
    assert table.loc[("aos_omp", "dynamic,64", 2), "significant"]
    assert table.loc[("aos_serial", "none", 1), "ratio"] == pytest.approx(1.01)
    assert not table.loc[("aos_serial", "none", 1), "significant"]
    assert table["significant"].sum() == 1
    lines = []
    assert compare.run(load(results_dir), load(new), out=lines.append) == 2
    changed = [line for line in lines if "CHANGED" in line]
    assert len(changed) == 2 and "aos_omp/dynamic,64/2" in changed[0] and "2.00x slower" in changed[0]
    assert "pressure/aos_omp/dynamic,64/threads:2" in changed[1] and "2.00x slower" in changed[1]
    assert not any("WARNING" in line for line in lines)


def test_compare_uses_the_measured_noise_not_only_a_fixed_floor():
    assert compare.threshold(0.02, 0.02)[0] == pytest.approx(3 * math.hypot(0.02, 0.02))
    assert compare.threshold(0.001, 0.001) == (compare.MIN_CHANGE, True)
    assert compare.threshold(float("nan"), 0.02) == (compare.UNMEASURED_NOISE, False)


def test_compare_warns_when_contexts_differ_and_gates_on_request(results_dir, tmp_path):
    new = planted(results_dir, tmp_path, {("aos_omp", "dynamic,64", 2): 0.5}, commit="0" * 40)
    r = subprocess.run([PYTHON, "-m", "analysis", "compare", str(results_dir), str(new)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "WARNING: contexts differ: git.commit" in r.stdout and "2.00x faster" in r.stdout
    r = subprocess.run([PYTHON, "-m", "analysis", "compare", "--fail-on-change", str(results_dir), str(new)],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 1


def test_cli_report_latest_and_clear_errors(results_dir, tmp_path):
    older = pathlib_copy(results_dir, tmp_path / "20200101-000000-old")
    assert latest(tmp_path) == results_dir and latest(tmp_path) != older
    r = subprocess.run([PYTHON, "-m", "analysis", "report", "--latest", str(tmp_path)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert (results_dir / "REPORT.md").exists() and not (older / "REPORT.md").exists()
    r = subprocess.run([PYTHON, "-m", "analysis", "report", str(tmp_path / "nothing")], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 2 and "no such directory" in r.stderr
    broken = pathlib_copy(results_dir, tmp_path / "broken")
    (broken / "runs.jsonl").write_text('{"variant": "aos_omp"}\n')
    with pytest.raises(ResultsError, match=re.escape("lacks ['scene'")):
        load(broken)


def test_report_copes_with_sparse_results(results_dir):
    """A smoke run: every variant at 2 threads only, aos_serial at 1, one kernel benchmark."""
    keep = [json.dumps(r) for r in raw_records(results_dir) if r["threads"] == 2 or r["variant"] == "aos_serial"]
    (results_dir / "runs.jsonl").write_text("\n".join(keep) + "\n")
    doc = json.loads((results_dir / "kernels.json").read_text())
    doc["benchmarks"] = doc["benchmarks"][:1]
    (results_dir / "kernels.json").write_text(json.dumps(doc))
    text = report.report(load(results_dir)).read_text()
    assert all((results_dir / "figures" / name).stat().st_size > 10_000 for name in figures.FIGURES)
    paper = markdown_table(text, "Against the paper")
    assert paper[0]["ours, 1 thread"] == "-" and paper[0]["ours, most threads"].startswith("5.0 s")


def test_repeat_pairs_and_scaling_against_hand_computed_values():
    r = load(FIXTURE)
    pairs = stats.repeat_pairs(r)
    omp = pairs[(pairs["variant"] == "aos_omp") & (pairs["tuning"] == "dynamic,64")].sort_values("repeat")
    # 1 thread 9.0, 9.2, 8.9 s against 2 threads 5.0, 5.1, 4.9 s, repeat by repeat
    assert list(omp["efficiency"]) == pytest.approx([9.0 / 10.0, 9.2 / 10.2, 8.9 / 9.8])
    # the unstable soa_avx512 run and static (no 1-thread run) make no pair
    assert set(zip(pairs["variant"], pairs["tuning"])) == {("aos_omp", "dynamic,64"), ("aosoa_avx512", "dynamic,64")}
    table = stats.scaling(r, stats.summarize(r))
    row = table[(table["variant"] == "aos_omp") & (table["tuning"] == "dynamic,64")].iloc[0]
    assert row["efficiency"] == pytest.approx(0.9) and row["pairs"] == 3
    assert (row["pair_median"], row["pair_min"], row["pair_max"]) == (
        pytest.approx(9.2 / 10.2), pytest.approx(0.9), pytest.approx(8.9 / 9.8))
    assert row["speedup_pressure"] == pytest.approx(2.55 / 1.35)  # medians of the kernel's seconds
    assert math.isnan(row["speedup_relocate"])  # no time at 1 thread: no ratio
    static = table[(table["variant"] == "aos_omp") & (table["tuning"] == "static")].iloc[0]
    assert static["pairs"] == 0 and math.isnan(static["efficiency"])  # no static run at 1 thread
    assert stats.machine_scaling(r) == {}  # the fixture's context has no scaling measured


def test_report_shows_the_machines_own_scaling(results_dir):
    ctx = json.loads((results_dir / "context.json").read_text())
    ctx["ceilings"]["scaling"] = {
        "threads": 2, "tests": {"peak_flops": "peakflops_avx512_fma, 16 kB a thread"},
        "peak_flops": {"speedups": [1.9, 2.0, 1.7], "median_speedup": 1.9, "median_efficiency": 0.95}}
    (results_dir / "context.json").write_text(json.dumps(ctx))
    r = load(results_dir)
    assert stats.machine_scaling(r)["peak_flops"]["median_efficiency"] == pytest.approx(0.95)
    text = report.report(r).read_text()
    section = text.split("## Parallel scaling against the machine's own")[1].split("\n## ")[0]
    assert "| peak flops | peakflops_avx512_fma, 16 kB a thread | 2 | 1.90x | 0.95 | 1.70-2.00x (3 pairs) |" in section
    assert "| dambreak_41352 | aos_omp | dynamic,64 | 2 | 0.90 | 0.90 (0.90-0.91, 3 pairs) |" in section


def test_the_results_schemas_are_valid_and_describe_every_key():
    """analysis/schemas/*.schema.json: JSON Schema 2020-12, and every key they list described."""
    from jsonschema import Draft202012Validator

    def undescribed(schema, where):
        for key, sub in schema.get("properties", {}).items():
            if not sub.get("description"):
                yield f"{where}.{key}"
            yield from undescribed(sub, f"{where}.{key}")
        for child in ("items", "additionalProperties"):
            if isinstance(schema.get(child), dict):
                yield from undescribed(schema[child], f"{where}[]")
        for name, sub in schema.get("$defs", {}).items():
            yield from undescribed(sub, f"{where}#{name}")

    names = sorted(p.name for p in (ROOT / "analysis" / "schemas").glob("*.schema.json"))
    assert names == ["context.schema.json", "kernels.schema.json", "run_record.schema.json"]
    for name in names:
        schema = json.loads((ROOT / "analysis" / "schemas" / name).read_text())
        assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
        Draft202012Validator.check_schema(schema)
        assert schema.get("description") and not list(undescribed(schema, name)), name


def test_the_schemas_refuse_what_the_analysis_cannot_use():
    """Integers written 2.0, NaN and Infinity where a finite number is needed; extra keys pass."""
    from analysis.results import schema_problem
    rec = raw_records(FIXTURE)[0]
    assert schema_problem(rec, "run_record") is None
    assert schema_problem(dict(rec, some_new_key=[1, "x"]), "run_record") is None
    assert schema_problem(dict(rec, steps=2.0), "run_record") == (("steps",), "steps is a number (2.0), not an integer")
    assert schema_problem(dict(rec, threads=True), "run_record")[1] == "threads is a boolean (true), not an integer"
    assert schema_problem(dict(rec, warmup_seconds=float("-inf")), "run_record")[1] == \
        "warmup_seconds is a number (-Infinity), not a finite number"
    assert schema_problem(dict(rec, warmup_seconds=10 ** 400), "run_record")[1] == \
        "warmup_seconds is an integer, not a finite number"
    assert schema_problem(dict(rec, front={"mean_error_experiment": "x"}), "run_record")[1] == \
        'front.mean_error_experiment is a string ("x"), not a finite number or null'
    assert schema_problem(dict(rec, pressure_l2_reference=[{"time": 0.1}]), "run_record") == \
        (("pressure_l2_reference", 0), "pressure_l2_reference[0] lacks ['relative_l2']")
    assert schema_problem(dict(rec, particles=float("nan"), ghosts=None), "run_record") is None



def test_figure_4_scales_shorter_runs_to_the_papers_step_count(results_dir, tmp_path, monkeypatch):
    """A 200-step run stands on the paper's 2,000-step axis only scaled (x10), and says so."""
    lines = []
    for rec in raw_records(results_dir):
        rec["steps"], rec["measured_steps"] = 200, 199
        lines.append(json.dumps(rec))
    (results_dir / "runs.jsonl").write_text("\n".join(lines) + "\n")
    drawn = {}
    monkeypatch.setattr(figures, "_finish",
                        lambda fig, results, out, title, bottom=0.03: drawn.setdefault("fig", fig))
    r = load(results_dir)
    figures.figure_paper(r, stats.summarize(r), tmp_path / "fig4.png")
    time_axis = drawn["fig"].axes[0]
    ours = next(line for line in time_axis.get_lines() if "aos_omp" in line.get_label()
                and "this machine" in line.get_label())
    records = [x for x in raw_records(results_dir) if x["status"] == "ok"
               and (x["variant"], x["tuning"], x["threads"]) == ("aos_omp", "dynamic,64", 1)]
    median = statistics.median(x["wall_seconds"] + x["warmup_seconds"] for x in records)
    assert list(ours.get_xdata()).index(1) == 0
    assert ours.get_ydata()[0] == pytest.approx(median * 2000 / 200)
    assert "200-step runs scaled to 2,000 steps" in ours.get_label()
    assert "2,000-step run" in time_axis.get_ylabel() and "scaled" in time_axis.get_ylabel()


def repeated_kernels(directory, name, times):
    """kernels.json holding one benchmark measured len(times) times (Google Benchmark's format)."""
    directory.mkdir()
    shutil.copy(FIXTURE / "runs.jsonl", directory / "runs.jsonl")
    shutil.copy(FIXTURE / "context.json", directory / "context.json")
    runs = [{"name": name, "run_name": name, "run_type": "iteration", "repetitions": len(times),
             "repetition_index": i, "threads": 1, "iterations": 10, "real_time": t, "cpu_time": t,
             "time_unit": "ms"} for i, t in enumerate(times)]
    (directory / "kernels.json").write_text(json.dumps({"context": {}, "benchmarks": runs}))
    return directory


def test_kernel_comparison_is_google_benchmarks_u_test(tmp_path):
    """With nine repetitions a steady 5 % slow-down (below the 10 % assumed for unmeasured
    noise) is flagged by compare.py's U test; the output names the tool."""
    name = "pressure/aos_omp/dynamic,64/threads:2/real_time"
    old = repeated_kernels(tmp_path / "old", name, [10.0 + 0.01 * i for i in range(9)])
    new = repeated_kernels(tmp_path / "new", name, [10.5 + 0.01 * i for i in range(9)])
    lines = []
    assert compare.run(load(old), load(new), out=lines.append) == 1
    text = "\n".join(lines)
    assert "Google Benchmark's tools/compare.py" in text and "suite's ratio of medians" in text
    changed = [line for line in lines if "CHANGED" in line and "pressure/aos_omp" in line]
    assert len(changed) == 1 and "U test p = " in changed[0] and "1.05x slower" in changed[0]
    steady = repeated_kernels(tmp_path / "steady", name, [10.0 + 0.01 * i for i in range(9)][::-1])
    assert compare.run(load(old), load(steady), out=[].append) == 0
