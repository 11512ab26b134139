"""mps bench: record schema, warm-up split, resume after a kill, refused overwrite, SIGINT,
the summary and its CV warning (computed by the analysis), and the run record it shares with
mps run --json."""
import json
import os
import signal
import subprocess
import sys
import time

from conftest import ROOT

sys.path.insert(0, str(ROOT))
from analysis.results import schema_problem  # noqa: E402
from analysis.schema import check_directory  # noqa: E402

QUICK = ["--scene", "hydrostatic", "--steps", "6"]


def keys(directory):
    recs = [json.loads(line) for line in (directory / "runs.jsonl").read_text().splitlines()]
    return [(r["variant"], r["tuning"], r["threads"], r["repeat"]) for r in recs], recs


def test_records_and_context_are_complete(run_mps, tmp_path):
    out = tmp_path / "r"
    r = run_mps("bench", *QUICK, "--threads", "1,2", "--repeat", "2", "--out", out)
    assert r.returncode == 0, r.stdout + r.stderr
    assert check_directory(out) == []
    assert "estimate:" in r.stdout and "runs planned" in r.stdout and "vs serial" in r.stdout
    got, recs = keys(out)
    assert ("aos_serial", "none", 1, 0) in got and ("aos_serial", "none", 2, 0) not in got
    # Round-robin: every configuration's first repeat before any second one (noise is shared).
    repeats = [k[3] for k in got]
    assert repeats == sorted(repeats) and repeats.count(0) == repeats.count(1) > 1
    for rec in recs:  # the first step is the warm-up, reported apart
        assert rec["measured_steps"] == 5 and rec["warmup_seconds"] > 0
        assert rec["in_range_pairs_per_step"]["pressure"] > 0 and rec["pairs_per_second"] > 0
    ctx = json.loads((out / "context.json").read_text())
    assert set(ctx["openmp"]["observed_affinity"]) == {"1", "2"}
    assert ctx["openmp"]["OMP_PROC_BIND"] and ctx["git"]["commit"]


def test_existing_directory_is_never_overwritten(run_mps, tmp_path):
    out = tmp_path / "r"
    out.mkdir()
    (out / "keep").write_text("mine")
    r = run_mps("bench", *QUICK, "--variants", "aos_serial", "--out", out)
    assert r.returncode == 2 and "never overwritten" in r.stderr
    assert (out / "keep").read_text() == "mine"
    r = run_mps("bench", *QUICK, "--resume", tmp_path / "nothing")
    assert r.returncode == 2


def test_resume_after_a_kill_loses_and_duplicates_nothing(mps_bin, run_mps, tmp_path):
    out = tmp_path / "r"
    args = [str(mps_bin), "bench", "--scene", "hydrostatic", "--steps", "40", "--threads", "1,2",
            "--variants", "aos_serial,aos_omp", "--tunings", "static", "dynamic,64", "--out", str(out)]
    env = dict(os.environ, MPS_NO_PROGRESS="1")
    proc = subprocess.Popen(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 120
    while time.time() < deadline:
        runs = out / "runs.jsonl"
        if runs.exists() and len(runs.read_text().splitlines()) >= 2:
            break
        time.sleep(0.02)
    proc.kill()  # SIGKILL: no chance to clean up
    proc.wait()
    before, _ = keys(out)
    assert 2 <= len(before) < 5
    r = run_mps("bench", "--scene", "hydrostatic", "--steps", "40", "--threads", "1,2",
                "--variants", "aos_serial,aos_omp", "--tunings", "static", "dynamic,64",
                "--resume", out)
    assert r.returncode == 0, r.stdout + r.stderr
    after, _ = keys(out)
    assert len(after) == len(set(after)) == 5  # serial + 2 tunings x 2 thread counts
    assert after[:len(before)] == before
    assert check_directory(out) == []


def test_sigint_discards_the_record_in_flight(mps_bin, tmp_path):
    out = tmp_path / "r"
    proc = subprocess.Popen([str(mps_bin), "bench", "--scene", "textbook_19136", "--steps", "2000",
                             "--variants", "aos_serial", "--out", str(out)],
                            env=dict(os.environ, MPS_NO_PROGRESS="1"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(4)
    proc.send_signal(signal.SIGINT)
    stdout, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130, stdout
    assert "record discarded" in stdout
    assert (out / "runs.jsonl").read_text() == ""
    assert (out / "context.json").exists()


def noisy_directory(tmp_path):
    """Two configurations' raw records: one repeating within 2 %, one spread by 22 %."""
    out = tmp_path / "fake"
    out.mkdir()
    base = {"schema": 1, "scene": "s", "particles": 10, "variant": "aos_omp", "tuning": "static",
            "precision": "fp64", "threads": 2, "steps": 10, "status": "ok", "measured_steps": 9,
            "warmup_seconds": 0.0}
    lines = [dict(base, repeat=i, wall_seconds=w) for i, w in enumerate([1.0, 1.02, 1.01])]
    lines += [dict(base, threads=1, repeat=i, wall_seconds=w) for i, w in enumerate([2.0, 2.6, 1.7])]
    (out / "runs.jsonl").write_text("\n".join(json.dumps(x) for x in lines) + "\n")
    return out


def test_noisy_repeats_warn(run_mps, tmp_path):
    out = noisy_directory(tmp_path)
    for r in (run_mps("bench", "--summarize", out),
              subprocess.run([sys.executable, "-m", "analysis", "summary", str(out)], cwd=ROOT,
                             capture_output=True, text=True)):
        assert r.returncode == 0, r.stderr
        warnings = [line for line in r.stdout.splitlines() if line.startswith("WARNING")]
        assert len(warnings) == 1
        assert "aos_omp/static/threads:1" in warnings[0] and "above 5 %" in warnings[0]
        row = next(x for x in r.stdout.splitlines() if x.startswith("aos_omp/static/threads:2"))
        assert "1.010" in row and "1.000" in row  # median and min
        assert "1.98x" in row  # vs its own 1-thread median 2.0


def test_the_summary_follows_the_records(tmp_path):
    """The table is computed from runs.jsonl each time: a changed record changes it."""
    out = noisy_directory(tmp_path)
    recs = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    for rec in recs:
        if rec["threads"] == 2:
            rec["wall_seconds"] *= 2
    (out / "runs.jsonl").write_text("\n".join(json.dumps(x) for x in recs) + "\n")
    r = subprocess.run([sys.executable, "-m", "analysis", "summary", str(out)], cwd=ROOT,
                       capture_output=True, text=True)
    row = next(line for line in r.stdout.splitlines() if line.startswith("aos_omp/static/threads:2"))
    assert "2.020" in row and "0.99x" in row


def test_run_json_is_the_bench_record(run_mps, tmp_path):
    """mps run --json and mps bench write one record: the same fields, the schema's, the same
    end state for the same steps."""
    r = run_mps("run", "--scene", "hydrostatic", "--steps", "6", "--json", tmp_path / "run.json")
    assert r.returncode == 0, r.stderr
    single = json.loads((tmp_path / "run.json").read_text())
    r = run_mps("bench", *QUICK, "--variants", "aos_serial", "--out", tmp_path / "b")
    assert r.returncode == 0, r.stdout + r.stderr
    _, (bench,) = keys(tmp_path / "b")
    assert schema_problem(single, "run_record") is None
    assert schema_problem(bench, "run_record") is None
    shared = {"scene", "particles", "variant", "target", "precision", "tuning", "threads",
              "steps", "status", "wall_seconds", "kernel_seconds", "kernel_calls",
              "particle_steps_per_second", "ghosts", "checksum", "counters"}
    assert shared <= set(single) and shared <= set(bench)
    assert single["checksum"] == bench["checksum"] and single["steps"] == bench["steps"] == 6


def test_without_the_analysis_the_summary_command_is_named(mps_bin, tmp_path):
    out = noisy_directory(tmp_path)
    r = subprocess.run([str(mps_bin), "bench", "--summarize", str(out)], capture_output=True,
                       text=True, env=dict(os.environ, MPS_PYTHON=str(tmp_path / "no-python")))
    assert r.returncode == 2
    assert "-m analysis summary " + str(out) in r.stdout and "WARNING" not in r.stdout
