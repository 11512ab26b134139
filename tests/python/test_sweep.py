"""mps sweep --kind dt: ordinary records with the front errors, stopping at the first unstable
run, refusing bad input."""
import json
import subprocess
import sys

from conftest import ROOT

sys.path.insert(0, str(ROOT))
from analysis.schema import check_directory  # noqa: E402


def test_dt_sweep_records_front_errors_and_stops_when_unstable(run_mps, tmp_path):
    out = tmp_path / "sweep"
    r = run_mps("sweep", "--scene", "textbook_19136", "--factors", "1,8,16", "--threads", "2", "--until-front",
                "--out", out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert check_directory(out) == []
    recs = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    assert [rec["sweep"]["factor"] for rec in recs] == [1.0, 8.0]  # 16 is never run
    first, second = recs
    assert first["status"] == "ok" and first["sweep"]["dt"] == 0.0005
    # the textbook dam break against Martin & Moyce, as mps validate measures it (10.6 %)
    assert 0.05 < first["front"]["mean_error_experiment"] < 0.15 and first["front"]["points"] >= 3
    assert first["front"]["mean_difference_reference"] == 0.0
    assert second["status"] == "unstable" and 1 <= second["unstable_step"] <= 20
    assert "exceeds the sound speed" in second["message"] or "left the domain" in second["message"]
    assert second["steps"] < first["steps"]  # the same simulated time in fewer, longer steps
    assert "stopped:" in r.stdout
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
