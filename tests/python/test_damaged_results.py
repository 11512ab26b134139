"""Damaged results directories: every analysis command exits 2 with one message naming the file
and line, never a traceback; records with no measured step are refused and kept out of medians."""
import json
import math
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT
from test_analysis import FIXTURE, PYTHON, pathlib_copy, raw_records, results_dir  # noqa: F401

sys.path.insert(0, str(ROOT))
from analysis import __main__ as cli, report, schema, stats  # noqa: E402
from analysis.results import NOT_MEASURED, ResultsError, load  # noqa: E402


# --- damage: each edits a copy of the fixture and returns (file, line or None, text the message holds)

def _lines(directory):
    return (directory / "runs.jsonl").read_text().splitlines()


def _write_lines(directory, lines, end="\n"):
    (directory / "runs.jsonl").write_text("\n".join(lines) + end)


def _edit_record(directory, line, edit):
    lines = _lines(directory)
    rec = json.loads(lines[line - 1])
    edit(rec)
    lines[line - 1] = json.dumps(rec)
    _write_lines(directory, lines)


def runs_cut_short(d):
    text = (d / "runs.jsonl").read_text()
    (d / "runs.jsonl").write_text(text.rstrip("\n")[:-300])  # the last write interrupted
    return "runs.jsonl", len(_lines(d)), "not JSON (cut short?)"


def runs_junk_line(d):
    lines = _lines(d)
    _write_lines(d, lines[:4] + ["<<<<<<< merge conflict"] + lines[4:])
    return "runs.jsonl", 5, "not JSON"


def runs_empty(d):
    (d / "runs.jsonl").write_text("")
    return "runs.jsonl", None, "no record (empty file)"


def runs_array(d):
    lines = _lines(d)
    lines[2] = "[1, 2]"
    _write_lines(d, lines)
    return "runs.jsonl", 3, "a record must be a JSON object, not a list"


def runs_string(d):
    lines = _lines(d)
    lines[7] = '"x"'
    _write_lines(d, lines)
    return "runs.jsonl", 8, "a record must be a JSON object, not a string"


def runs_missing_keys(d):
    _edit_record(d, 2, lambda r: (r.pop("scene"), r.pop("threads")))
    return "runs.jsonl", 2, "record lacks ['scene', 'threads']"


def runs_ok_without_time(d):
    _edit_record(d, 6, lambda r: r.pop("wall_seconds"))
    return "runs.jsonl", 6, "an ok record lacks ['wall_seconds']"


def runs_wall_string(d):
    _edit_record(d, 4, lambda r: r.update(wall_seconds="9.5"))
    return "runs.jsonl", 4, "wall_seconds is a string"


def runs_threads_float(d):
    _edit_record(d, 7, lambda r: r.update(threads=2.0))
    return "runs.jsonl", 7, "threads is a number (2.0), not an integer"


def runs_wall_nan(d):
    _edit_record(d, 3, lambda r: r.update(wall_seconds=float("nan")))  # json.dumps writes NaN
    return "runs.jsonl", 3, "wall_seconds is a number (NaN), not a finite number"


def runs_kernel_seconds_infinite(d):
    _edit_record(d, 5, lambda r: r["kernel_seconds"].update(pressure=float("inf")))
    return "runs.jsonl", 5, "kernel_seconds.pressure is a number (Infinity), not a finite number"


def runs_threads_string(d):
    _edit_record(d, 9, lambda r: r.update(threads="2"))
    return "runs.jsonl", 9, "threads is a string"


def runs_kernel_seconds_string(d):
    _edit_record(d, 10, lambda r: r["kernel_seconds"].update(pressure="fast"))
    return "runs.jsonl", 10, "kernel_seconds.pressure is a string"


def runs_not_utf8(d):
    lines = (d / "runs.jsonl").read_bytes().split(b"\n")
    lines[5] = lines[5].replace(b"dambreak", b"dam\xffbreak", 1)
    (d / "runs.jsonl").write_bytes(b"\n".join(lines))
    return "runs.jsonl", 6, "not UTF-8 text (byte 0xff"


def _cut_short(d, name, text, parts):
    """The file cut to its first 1/parts, as a full disk leaves it."""
    cut = text[:len(text) // parts]
    (d / name).write_text(cut)
    return name, len(cut.splitlines()), "not JSON (cut short?)"


def _context_text(d):
    """context.json pretty-printed one key a line, so that line numbers mean something."""
    text = json.dumps(json.loads((d / "context.json").read_text()), indent=1)
    (d / "context.json").write_text(text + "\n")
    return text


def context_not_json(d):
    lines = _context_text(d).splitlines()
    lines[9] = "  this is not json,"
    (d / "context.json").write_text("\n".join(lines) + "\n")
    return "context.json", 10, "not JSON"


def context_truncated(d):
    return _cut_short(d, "context.json", _context_text(d), 2)


def context_not_object(d):
    (d / "context.json").write_text("[1, 2, 3]\n")
    return "context.json", None, "not a JSON object but a list"


def _context_edit(d, edit, key):
    ctx = json.loads((d / "context.json").read_text())
    edit(ctx)
    text = json.dumps(ctx, indent=1)
    (d / "context.json").write_text(text + "\n")
    line = next(n for n, t in enumerate(text.splitlines(), 1) if t.strip().startswith(f'"{key}":'))
    return line


def context_isa_string(d):
    line = _context_edit(d, lambda c: c["cpu"].update(isa="avx2 fma"), "isa")
    return "context.json", line, 'cpu.isa is a string ("avx2 fma"), not a list'


def context_cpu_list(d):
    line = _context_edit(d, lambda c: c.update(cpu=["Xeon"]), "cpu")
    return "context.json", line, "cpu is a list"


def context_peak_string(d):
    line = _context_edit(d, lambda c: c["ceilings"].update(peak_gflops_per_second="fast"), "peak_gflops_per_second")
    return "context.json", line, "ceilings.peak_gflops_per_second is a string"


def context_host_number(d):
    line = _context_edit(d, lambda c: c["os"].update(host=7), "host")
    return "context.json", line, "os.host is an integer (7), not a string"


def context_memory_infinite(d):
    line = _context_edit(d, lambda c: c.update(memory_bytes=float("inf")), "memory_bytes")
    return "context.json", line, "memory_bytes is a number (Infinity), not a finite number"


def context_catalogue_without_kernels(d):
    line = _context_edit(d, lambda c: c["catalogue"].pop("kernels"), "catalogue")
    return "context.json", line, "catalogue lacks ['kernels']"


def kernels_not_json(d):
    return _cut_short(d, "kernels.json", (d / "kernels.json").read_text(), 3)


def kernels_not_object(d):
    (d / "kernels.json").write_text('"benchmarks"\n')
    return "kernels.json", None, "not a JSON object but a string"


def kernels_benchmarks_not_list(d):
    (d / "kernels.json").write_text('{"benchmarks": {"name": "x"}}\n')
    return "kernels.json", 1, "benchmarks is a JSON object ({\"name\": \"x\"}), not a list"


def _benchmark_edit(d, n, edit):
    doc = json.loads((d / "kernels.json").read_text())
    edit(doc["benchmarks"][n])
    text = json.dumps(doc, indent=1)
    (d / "kernels.json").write_text(text + "\n")
    name = json.dumps(doc["benchmarks"][n]["name"])
    return next(i for i, t in enumerate(text.splitlines(), 1) if t.strip() == f'"name": {name},')


def kernels_real_time_string(d):
    line = _benchmark_edit(d, 3, lambda b: b.update(real_time="fast"))
    return "kernels.json", line, "benchmarks[3]: real_time is a string"


def kernels_real_time_nan(d):
    line = _benchmark_edit(d, 2, lambda b: b.update(real_time=float("nan")))
    return "kernels.json", line, "benchmarks[2]: real_time is a number (NaN), not a finite number"


def kernels_bad_name(d):
    line = _benchmark_edit(d, 5, lambda b: b.update(name="pressure/aos_omp/static"))
    return "kernels.json", line, "benchmarks[5]: unexpected benchmark name 'pressure/aos_omp/static'"


def runs_file_is_a_directory(d):
    (d / "runs.jsonl").unlink()
    (d / "runs.jsonl").mkdir()
    return "runs.jsonl", None, "a directory, not a file"


READ_DAMAGE = [runs_cut_short, runs_junk_line, runs_array, runs_string, runs_not_utf8, context_not_json,
               context_truncated, context_not_object, kernels_not_json, kernels_not_object, runs_file_is_a_directory]
# Readable JSON whose records or documents are incomplete or mistyped: the schema check lists them.
CONTENT_DAMAGE = [runs_empty, runs_missing_keys, runs_ok_without_time, runs_wall_string, runs_threads_float,
                  runs_threads_string, runs_kernel_seconds_string, runs_wall_nan, runs_kernel_seconds_infinite,
                  context_isa_string, context_cpu_list, context_peak_string, context_host_number,
                  context_memory_infinite, context_catalogue_without_kernels, kernels_benchmarks_not_list,
                  kernels_real_time_string, kernels_real_time_nan, kernels_bad_name]


def damaged(results_dir, damage):
    file, line, text = damage(results_dir)
    return results_dir / file, line, text


def expected_message(path, line, text):
    where = f"{path} line {line}: " if line is not None else f"{path}: "
    return "error: " + where, text


def run_cli(capsys, *argv):
    code = cli.main(list(map(str, argv)))
    return code, capsys.readouterr()


def assert_one_clear_error(code, err, path, line, text):
    assert code == 2, err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    where, what = expected_message(path, line, text)
    assert lines[0].startswith(where), (lines[0], where)
    assert what in lines[0], (lines[0], what)


@pytest.mark.parametrize("damage", READ_DAMAGE + CONTENT_DAMAGE, ids=lambda f: f.__name__)
def test_report_names_the_file_and_line(results_dir, damage, capsys):
    path, line, text = damaged(results_dir, damage)
    code, out = run_cli(capsys, "report", results_dir)
    assert_one_clear_error(code, out.err, path, line, text)
    assert not (results_dir / "REPORT.md").exists()


@pytest.mark.parametrize("damage", READ_DAMAGE + CONTENT_DAMAGE, ids=lambda f: f.__name__)
def test_compare_names_the_damaged_side(results_dir, damage, tmp_path, capsys):
    good = pathlib_copy(FIXTURE, tmp_path / "good")
    path, line, text = damaged(results_dir, damage)
    for argv in ((good, results_dir), (results_dir, good)):
        code, out = run_cli(capsys, "compare", *argv)
        assert_one_clear_error(code, out.err, path, line, text)


@pytest.mark.parametrize("damage", READ_DAMAGE, ids=lambda f: f.__name__)
def test_schema_refuses_what_it_cannot_read(results_dir, damage, capsys):
    path, line, text = damaged(results_dir, damage)
    code = schema.main(["schema", str(results_dir)])
    assert_one_clear_error(code, capsys.readouterr().err, path, line, text)


@pytest.mark.parametrize("damage", [runs_empty, runs_missing_keys, runs_wall_string, runs_threads_float,
                                    runs_threads_string, runs_kernel_seconds_string, runs_wall_nan,
                                    runs_kernel_seconds_infinite, context_isa_string, context_cpu_list,
                                    context_host_number, context_memory_infinite, kernels_benchmarks_not_list,
                                    kernels_real_time_string, kernels_real_time_nan, kernels_bad_name],
                         ids=lambda f: f.__name__)
def test_schema_lists_what_it_can_read_but_is_wrong(results_dir, damage, capsys):
    _, line, _ = damaged(results_dir, damage)
    code = schema.main(["schema", str(results_dir)])
    out = capsys.readouterr()
    assert code == 1 and "Traceback" not in out.err
    invalid = [x for x in out.out.splitlines() if x.startswith("INVALID: ")]
    assert invalid, out.out
    if damage.__name__.startswith("runs_") and line is not None:
        assert any(x.startswith(f"INVALID: runs.jsonl line {line}: ") for x in invalid), invalid


def test_null_and_nan_pass_where_the_format_allows_them(results_dir):
    """nlohmann::json writes a NaN as null: the rates and counts may be null (or NaN), read as NaN."""
    lines = _lines(results_dir)
    rec = json.loads(lines[0])
    rec.update(pairs_per_second=None, particles=float("nan"), message=None, unstable_step=None)
    lines[0] = json.dumps(rec)
    _write_lines(results_dir, lines)
    runs = load(results_dir).runs
    assert math.isnan(runs["pairs_per_second"].iloc[0]) and math.isnan(runs["particles"].iloc[0])
    assert runs["status"].iloc[0] == "ok"


def test_a_directory_that_is_none(tmp_path, capsys):
    missing = tmp_path / "nothing"
    a_file = tmp_path / "runs.jsonl"
    a_file.write_text((FIXTURE / "runs.jsonl").read_text())
    for path, why in ((missing, "no such directory"), (a_file, "not a directory")):
        code, out = run_cli(capsys, "report", path)
        assert_one_clear_error(code, out.err, path, None, why)
        code, out = run_cli(capsys, "compare", FIXTURE, path)
        assert_one_clear_error(code, out.err, path, None, why)
        code, out = run_cli(capsys, "report", "--latest", path)
        assert_one_clear_error(code, out.err, path, None, why)
        assert_one_clear_error(schema.main(["schema", str(path)]), capsys.readouterr().err, path, None, why)


def test_an_unreadable_file(results_dir, capsys):
    if os.geteuid() == 0:
        pytest.skip("running as root: root reads a file of mode 000 anyway, so nothing is unreadable")
    runs = results_dir / "runs.jsonl"
    runs.chmod(0)
    try:
        code, out = run_cli(capsys, "report", results_dir)
        assert_one_clear_error(code, out.err, runs, None, "cannot be read: permission denied")
        assert_one_clear_error(schema.main(["schema", str(results_dir)]), capsys.readouterr().err, runs, None,
                               "cannot be read: permission denied")
    finally:
        runs.chmod(0o644)


@pytest.mark.parametrize("command, damage", [
    (["-m", "analysis", "report"], runs_cut_short),
    (["-m", "analysis", "compare", FIXTURE], context_isa_string),
    (["-m", "analysis.schema"], runs_not_utf8),
    (["-m", "analysis", "report"], kernels_not_object),
], ids=["report", "compare", "schema", "kernels"])
def test_the_command_line_prints_no_traceback(results_dir, command, damage):
    path, line, text = damaged(results_dir, damage)
    r = subprocess.run([PYTHON, *map(str, command), str(results_dir)], cwd=ROOT, capture_output=True, text=True)
    assert_one_clear_error(r.returncode, r.stderr, path, line, text)


def test_a_programming_error_still_raises(results_dir, monkeypatch):
    """Only a damaged directory means exit 2: a bug in the analysis is not hidden behind it."""
    monkeypatch.setattr(report, "report", lambda results: {}["no such key"])
    with pytest.raises(KeyError):
        cli.main(["report", str(results_dir)])


# --- records with no measured step (`mps bench --steps 1` wrote status ok with measured_steps 0)

def unmeasured_records(directory):
    """The fixture plus a 1-step aos_serial run and an aos_omp run whose measured time is 0."""
    base = raw_records(directory)
    one_step = dict(base[0], steps=1, measured_steps=0, wall_seconds=0.0, repeat=0,
                    kernel_seconds={k: 0.0 for k in base[0]["kernel_seconds"]})
    zero_time = dict(base[3], repeat=3, wall_seconds=0.0, kernel_seconds={k: 0.0 for k in base[3]["kernel_seconds"]})
    lines = [json.dumps(r) for r in base + [one_step, zero_time]]
    (directory / "runs.jsonl").write_text("\n".join(lines) + "\n")
    return len(base) + 1, len(base) + 2


def test_schema_refuses_ok_records_with_no_measured_step(results_dir):
    rec = raw_records(results_dir)[0]
    assert schema.check_record(rec, None) == []
    one_step = dict(rec, steps=1, measured_steps=0, wall_seconds=0.0, kernel_seconds={})
    problems = schema.check_record(one_step, None)
    assert any("measured_steps 0 in an ok record" in p for p in problems), problems
    assert any("wall_seconds 0.0 in an ok record" in p for p in problems), problems
    zero_time = dict(rec, wall_seconds=0.0, kernel_seconds={})
    assert any("wall_seconds 0.0" in p for p in schema.check_record(zero_time, None))
    first, second = unmeasured_records(results_dir)
    problems = schema.check_directory(results_dir)
    assert any(p.startswith(f"runs.jsonl line {first}: measured_steps 0") for p in problems), problems
    assert any(p.startswith(f"runs.jsonl line {second}: wall_seconds 0.0") for p in problems), problems


def test_records_with_no_measured_step_stay_out_of_every_median(results_dir):
    before = stats.summarize(load(results_dir))
    unmeasured_records(results_dir)
    r = load(results_dir)
    assert (r.runs["status"] == NOT_MEASURED).sum() == 2
    assert r.runs.loc[r.runs["status"] == NOT_MEASURED, "seconds_per_step"].isna().all()
    after = stats.summarize(r)
    # the same configurations, repeats and medians as without them; no 1-step configuration
    cols = ["scene", "variant", "tuning", "precision", "threads", "steps", "n", "median", "seconds_per_step"]
    assert after[cols].equals(before[cols])
    assert 1 not in set(after["steps"])
    assert set(stats.repeat_pairs(r)["repeat"]) <= {0, 1, 2}
    text = report.write(r, after, {}, results_dir / "REPORT.md").read_text()
    assert "2 records with no measured step" in text and "left out of every median" in text
    failed = text.split("## Runs that did not complete")[1].split("\n## ")[0]
    assert failed.count(f"| {NOT_MEASURED} |") == 2 and "only the warm-up step ran" in failed


def test_resultserror_carries_file_and_line(results_dir):
    runs_junk_line(results_dir)
    with pytest.raises(ResultsError) as e:
        load(results_dir)
    assert e.value.path == results_dir / "runs.jsonl" and e.value.line == 5
    assert re.match(re.escape(f"{results_dir / 'runs.jsonl'} line 5: not JSON: "), str(e.value))
