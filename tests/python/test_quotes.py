"""Quoted numbers in README.md and docs/: they hold against their directories, and a drifted,
unverifiable or misnamed quote is caught and named."""
import json
import re
import statistics
import subprocess
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT))
from analysis import quotes  # noqa: E402

PAGES = [ROOT / "README.md", ROOT / "docs"]
FIXTURE = "tests/python/fixtures/results_small"
SERIAL, OMP_ONE, OMP_TWO = "aos_serial/none/1", "aos_omp/dynamic,64/1", "aos_omp/dynamic,64/2"


def fixture_seconds(config):
    """The fixture's completed runs of one configuration, timed as the paper does (warm-up
    step included), read straight from runs.jsonl rather than through the analysis."""
    variant, tuning, threads = config.split("/")
    lines = (ROOT / FIXTURE / "runs.jsonl").read_text().splitlines()
    return [r["wall_seconds"] + r["warmup_seconds"] for r in map(json.loads, filter(None, lines))
            if (r["variant"], r["tuning"], r["threads"]) == (variant, tuning, int(threads))
            and r["status"] == "ok" and "sweep" not in r]


def readme_copy(tmp_path, edit):
    """A copy of README.md with edit(text) applied, and the original text."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    copy = tmp_path / "README.md"
    copy.write_text(edit(text), encoding="utf-8")
    return copy, text


def test_readme_and_docs_hold_against_their_directories(capsys):
    assert quotes.run(PAGES) == 0, capsys.readouterr().out


def test_readme_and_docs_quote_results():
    """The README, the accuracy page and every variant family's page quote results, so the
    check above is not vacuous."""
    pages = [ROOT / "README.md", ROOT / "docs" / "accuracy.md",
             *sorted((ROOT / "docs" / "variants").glob("*.md"))]
    assert len(pages) > 2
    assert [p.name for p in pages if quotes.process(p)[1] == 0] == []


def test_a_changed_number_fails_and_is_named(tmp_path):
    first = quotes.QUOTE.search((ROOT / "README.md").read_text(encoding="utf-8"))
    number = re.search(r"\d+(\.\d+)?", first.group("text")).group()
    changed = f"{float(number) * 1.5 + 1:.1f}"

    def edit(text):
        body = first.group("text").replace(number, changed, 1)
        return text[:first.start("text")] + body + text[first.end("text"):]

    copy, text = readme_copy(tmp_path, edit)
    problems, _ = quotes.process(copy)
    assert len(problems) == 1
    assert problems[0].line == text.count("\n", 0, first.start()) + 1
    assert str(problems[0]).startswith(f"{copy}:{problems[0].line}:")
    assert changed in problems[0].message and number in problems[0].message


def test_a_changed_table_cell_fails_and_is_named(tmp_path):
    table = quotes.TABLE.search((ROOT / "README.md").read_text(encoding="utf-8"))
    row = table.group("body").splitlines()[2]  # the first row under the header and its rule
    cell = re.search(r"\d+\.(\d+)", row)
    changed = f"{float(cell.group()) + 7:.{len(cell.group(1))}f}"
    changed_row = row[:cell.start()] + changed + row[cell.end():]
    copy, text = readme_copy(tmp_path, lambda text: text.replace(row, changed_row, 1))
    problems, _ = quotes.process(copy)
    assert len(problems) == 1
    assert problems[0].line == text.count("\n", 0, table.start()) + 1 + 3
    assert changed_row in problems[0].message and row in problems[0].message


def test_write_restores_what_check_flags(tmp_path):
    first = quotes.QUOTE.search((ROOT / "README.md").read_text(encoding="utf-8"))
    copy, text = readme_copy(
        tmp_path, lambda text: text[:first.start("text")] + "999.9x" + text[first.end("text"):])
    assert quotes.process(copy)[0]
    assert quotes.process(copy, write=True)[0] == []
    assert copy.read_text(encoding="utf-8") == text


def test_a_missing_configuration_fails(tmp_path):
    page = tmp_path / "page.md"
    page.write_text(f"<!-- q {FIXTURE} median no_such_variant/none/1 -->1.0 s<!-- /q -->\n")
    problems, _ = quotes.process(page)
    assert len(problems) == 1
    assert "no configuration no_such_variant/none/1" in problems[0].message


def test_a_missing_directory_and_a_malformed_query_fail(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("<!-- q results/19990101-nowhere median aos_serial/none/1 -->1.0<!-- /q -->\n"
                    f"<!-- q {FIXTURE} median aos_serial/none -->1.0<!-- /q -->\n"
                    f"<!-- q {FIXTURE} fastest {SERIAL} -->1.0<!-- /q -->\n"
                    f"<!-- q {FIXTURE} ratio {SERIAL} -->1.0<!-- /q -->\n"
                    "see results/19990101-nowhere/REPORT.md\n")
    problems, _ = quotes.process(page)
    assert [p.line for p in problems] == [1, 2, 3, 4, 5]
    assert "no results directory" in problems[0].message
    assert "not variant/tuning/threads" in problems[1].message
    assert "unknown query" in problems[2].message
    assert "takes 2 argument(s)" in problems[3].message
    assert "does not exist" in problems[4].message


def test_quotes_are_the_statistics_of_the_raw_records(tmp_path):
    serial, one, two = map(fixture_seconds, (SERIAL, OMP_ONE, OMP_TWO))
    assert len(serial) >= 3 and len(two) >= 3
    assert quotes.evaluate(FIXTURE, ["median", SERIAL]) == pytest.approx(statistics.median(serial))
    assert quotes.evaluate(FIXTURE, ["min", OMP_TWO]) == pytest.approx(min(two))
    assert quotes.evaluate(FIXTURE, ["cv", SERIAL]) == pytest.approx(
        statistics.stdev(serial) / statistics.mean(serial))
    ratio = statistics.median(serial) / statistics.median(two)
    assert quotes.evaluate(FIXTURE, ["ratio", SERIAL, OMP_TWO]) == pytest.approx(ratio)
    efficiency = statistics.median(one) / statistics.median(two) / 2
    assert quotes.evaluate(FIXTURE, ["efficiency", OMP_TWO]) == pytest.approx(efficiency)
    page = tmp_path / "page.md"
    marker = f"<!-- q {FIXTURE} ratio {SERIAL} {OMP_TWO} -->"
    page.write_text(f"{marker}{ratio:.2f}x<!-- /q -->\n{marker}{ratio + 0.01:.2f}x<!-- /q -->\n")
    problems, count = quotes.process(page)
    assert count == 2 and [p.line for p in problems] == [2]


@pytest.mark.parametrize("written, value, holds", [
    ("11.1x", 11.149, True), ("11.1x", 11.151, False), ("11.1x", 11.05, True),
    ("11.1x", 11.04, False), ("5.6 %", 0.0564, True), ("5.6 %", 0.0566, False),
    ("1.75e9 doubles/s", 1.7466e9, True), ("1.75e9", 1.7399e9, False), ("41,352", 41352, True),
    ("211", 211.4, True), ("211", 212, False),
])
def test_a_number_holds_within_its_rounding(written, value, holds):
    assert (quotes.check_number(written, value) is None) == holds


def quotes_command(*args):
    return subprocess.run([sys.executable, "-m", "analysis", "quotes", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


def test_the_command_line_exits_1_naming_the_drift(tmp_path):
    page = tmp_path / "page.md"
    median = statistics.median(fixture_seconds(SERIAL))
    page.write_text(f"<!-- q {FIXTURE} median {SERIAL} -->{median + 1:.1f} s<!-- /q -->\n")
    done = quotes_command("--check", page)
    assert done.returncode == 1
    assert f"{page}:1:" in done.stdout and f"{median:.1f}" in done.stdout
    assert quotes_command("--write", page).returncode == 0
    assert f">{median:.1f} s<" in page.read_text()
    assert quotes_command("--check", page).returncode == 0


def test_the_results_index_lists_every_kept_directory():
    text = (ROOT / "docs" / "results.md").read_text(encoding="utf-8")
    index = quotes.TABLE.search(text[text.index("## Index"):]).group("body")
    kept = sorted(p.name for p in (ROOT / "results").iterdir() if p.is_dir())
    assert re.findall(r"^\| \[([^\]]+)\]", index, re.M) == kept


def test_a_model_quote_is_the_number_in_model_json(tmp_path):
    kept = "results/20261221-vm-model"
    data = json.loads((ROOT / kept / "model.json").read_text())
    assert quotes.evaluate(kept, ["model", "cases.strong_fine4.64.speedup"]) == \
        data["cases"]["strong_fine4"]["64"]["speedup"]
    page = tmp_path / "page.md"
    page.write_text(f"<!-- q {kept} model cases.nowhere.1.step -->1.0<!-- /q -->\n"
                    f"<!-- q {kept} model half_communication_ranks.weak_x -->1.0<!-- /q -->\n"
                    f"<!-- q results/20261221-vm-thread-model model cases -->1.0<!-- /q -->\n")
    problems, _ = quotes.process(page)
    assert [p.line for p in problems] == [1, 2, 3]
    assert "has no cases.nowhere" in problems[0].message
    assert "not a finite number" in problems[1].message  # none reached: null
    assert "has no model.json" in problems[2].message
