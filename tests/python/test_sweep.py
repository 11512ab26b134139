"""mps sweep: ordinary records with the front and pressure errors against each group's reference;
dt stops at the first unstable run; terms, precision and spacing; bad input refused."""
import json
import subprocess
import sys

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT))
from analysis.schema import check_directory  # noqa: E402


def test_dt_sweep_records_front_errors_and_stops_when_unstable(run_mps, tmp_path):
    out = tmp_path / "sweep"
    recs, stdout = _sweep(run_mps, out, "--factors", "1,8,16")
    assert [rec["sweep"]["factor"] for rec in recs] == [1.0, 8.0]  # 16 is never run
    first, second = recs
    assert first["status"] == "ok" and first["sweep"]["dt"] == 0.0005
    # the textbook dam break against Martin & Moyce, as mps validate measures it (10.6 %)
    assert 0.05 < first["front"]["mean_error_experiment"] < 0.15 and first["front"]["points"] >= 3
    assert first["front"]["mean_difference_reference"] == 0.0
    assert second["status"] == "unstable" and 1 <= second["unstable_step"] <= 20
    assert "exceeds the sound speed" in second["message"] or "left the domain" in second["message"]
    assert second["steps"] < first["steps"]  # the same simulated time in fewer, longer steps
    assert "stopped:" in stdout
    # the analysis draws the Pareto view and the stability map and tabulates every run
    a = subprocess.run([sys.executable, "-m", "analysis", "report", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert a.returncode == 0, a.stderr
    assert (out / "figures" / "fig7_sweep.png").stat().st_size > 20_000
    assert not (out / "figures" / "fig1_paper_fig4.png").exists()  # no benchmark runs here
    report = (out / "REPORT.md").read_text()
    section = report.split("## Sweep", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("| textbook_19136")]
    assert len(rows) == 2 and "| ok |" in rows[0] and "| unstable |" in rows[1]
    assert f"{100 * first['front']['mean_error_experiment']:.1f} %" in rows[0]


def test_sweep_refuses_bad_input(run_mps, tmp_path):
    r = run_mps("sweep", "--factors", "2,1", "--out", tmp_path / "a")
    assert r.returncode == 2 and "increase" in r.stderr
    r = run_mps("sweep", "--kind", "spacing", "--factors", "1,1.1", "--out", tmp_path / "b")
    assert r.returncode == 2 and "does not divide the tank" in r.stderr
    r = run_mps("sweep", "--kind", "precision", "--variants", "aosoa_avx512_fp32,aosoa_avx512", "--out", tmp_path / "d")
    assert r.returncode == 2 and "must be an fp64 variant" in r.stderr
    r = run_mps("sweep", "--kind", "resolution", "--out", tmp_path / "e")
    assert r.returncode == 2
    (tmp_path / "c").mkdir()
    r = run_mps("sweep", "--factors", "1", "--out", tmp_path / "c")
    assert r.returncode == 2 and "never overwritten" in r.stderr


def _skip_without_avx512(r):
    """The sweeps' default variant needs AVX-512; a machine without it refuses it (exit 2)."""
    if r.returncode == 2 and "cannot run" in r.stderr:
        pytest.skip("the default sweep variant cannot run here: " + r.stderr.strip().splitlines()[-1])


def _records(out):
    return [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]


def _sweep(run_mps, out, *args):
    """A sweep of textbook_19136 at 2 threads until the front is measured: its valid records and
    what it printed."""
    r = run_mps("sweep", "--scene", "textbook_19136", "--threads", "2", "--until-front", "--out", out, *args)
    assert r.returncode == 0, r.stdout + r.stderr
    assert check_directory(out) == []
    return _records(out), r.stdout


def _report(out):
    a = subprocess.run([sys.executable, "-m", "analysis", "report", str(out)], cwd=ROOT, capture_output=True, text=True)
    assert a.returncode == 0, a.stderr
    return (out / "REPORT.md").read_text()


def test_terms_sweep_measures_each_option_against_the_full_model(run_mps, tmp_path):
    out = tmp_path / "terms"
    recs = {rec["sweep"]["label"]: rec for rec in _sweep(run_mps, out, "--kind", "terms")[0]}
    full, no_visc, dry = recs["full model"], recs["viscosity off"], recs["dry walls skipped"]
    assert full["sweep"]["reference"] and not dry["sweep"]["reference"]
    assert no_visc["kernel_seconds"]["viscosity"] == 0 and full["kernel_seconds"]["viscosity"] > 0
    assert recs["collision off"]["kernel_seconds"]["collision"] == 0
    # Skipping dry walls changes nothing at all: the same final state, no front or pressure difference.
    assert dry["checksum"] == full["checksum"]
    assert dry["front"]["mean_difference_reference"] == 0 and dry["front"]["max_difference_reference_l0"] == 0
    assert [p["relative_l2"] for p in dry["pressure_l2_reference"]] == [0.0] * 6
    assert [p["relative_l2_cells"] for p in dry["pressure_l2_reference"]] == [0.0] * 6
    # ... and computes fewer pressure pairs (the cost model counts what is computed).
    assert dry["in_range_pairs_per_step"]["pressure"] < 0.9 * full["in_range_pairs_per_step"]["pressure"]
    # Dropping viscosity does change the flow, if only a little over 0.3 s.
    assert 0 < no_visc["front"]["max_difference_reference_l0"] < 5
    assert 0 < no_visc["pressure_l2_reference"][0]["relative_l2"]
    report = _report(out)
    assert (out / "figures" / "fig8_terms.png").stat().st_size > 20_000
    assert "| dry walls skipped |" in report


def test_precision_and_spacing_sweeps(run_mps, tmp_path):
    out = tmp_path / "precision"
    r = run_mps("sweep", "--kind", "precision", "--scene", "textbook_19136", "--variants",
                "aosoa_avx512,aosoa_avx512_mixed", "--threads", "2", "--until-front", "--out", out)
    _skip_without_avx512(r)
    assert r.returncode == 0, r.stdout + r.stderr
    recs = _records(out)
    assert [(rec["sweep"]["label"], rec["precision"], rec["sweep"]["group"]) for rec in recs] == [
        ("aosoa_avx512", "fp64", 0), ("aosoa_avx512_mixed", "mixed", 0),
        ("aosoa_avx512 at 1000 m", "fp64", 1), ("aosoa_avx512_mixed at 1000 m", "mixed", 1)]
    assert recs[2]["sweep"]["origin"] == [1000.0, 1000.0, 1000.0]
    for mixed in (recs[1], recs[3]):
        l2 = [p["relative_l2"] for p in mixed["pressure_l2_reference"]]
        assert len(l2) == 6 and 0 < l2[0] < 1e-2  # round-off first, then the flow's chaos grows it
        cells = [p["relative_l2_cells"] for p in mixed["pressure_l2_reference"]]
        assert cells[0] < 1e-2 and cells[-1] < l2[-1]  # averaging removes the particles' noise
        assert mixed["front"]["mean_difference_reference"] < 0.01
    _report(out)
    assert (out / "figures" / "fig8_precision.png").stat().st_size > 20_000

    out = tmp_path / "spacing"
    r = run_mps("sweep", "--kind", "spacing", "--scene", "textbook_19136", "--factors", "1,2.5", "--threads", "2",
                "--until-front", "--out", out)
    assert r.returncode == 0, r.stdout + r.stderr
    fine, coarse = _records(out)
    assert coarse["sweep"]["spacing"] == pytest.approx(0.05) and coarse["sweep"]["dt"] == pytest.approx(0.00125)  # dt ~ l0
    assert fine["particles"] == 19136 and coarse["particles"] < fine["particles"] / 5
    report = _report(out)
    assert "Cost growth with resolution: seconds per step ~ N^" in report
    assert (out / "figures" / "fig8_spacing.png").stat().st_size > 20_000
