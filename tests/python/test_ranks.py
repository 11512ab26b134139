"""The analysis of hybrid MPI runs: ranks apart from each other as configurations, the
decomposition's numbers from the per-rank counters, worked out by hand."""
import json
import shutil

import pytest

from analysis import report, stats
from analysis.results import load

from conftest import ROOT  # noqa: F401  (the fixtures' root, where the small results live)

FIXTURE = ROOT / "tests" / "python" / "fixtures" / "results_small"
STEPS = 101


def record(variant, threads, ranks, seconds_per_step, counters=None, repeat=0):
    wall = seconds_per_step * (STEPS - 1)
    rec = {"schema": 1, "scene": "dambreak_41352", "particles": 41352, "variant": variant,
           "tuning": "affinity", "precision": "fp64", "threads": threads, "ranks": ranks, "steps": STEPS,
           "repeat": repeat, "status": "ok", "warmup_seconds": seconds_per_step, "measured_steps": STEPS - 1,
           "wall_seconds": wall, "kernel_seconds": {}, "in_range_pairs_per_step": {},
           "particle_steps_per_second": 1.0, "pairs_per_second": 1.0, "ghosts": 0,
           "checksum": "0123456789abcdef", "counters": counters or {}}
    return rec


def per_rank(**values):
    out = {"ranks": len(next(iter(values.values())))}
    for name, per in values.items():
        for r, v in enumerate(per):
            out[f"rank{r}_{name}"] = v
    return out


@pytest.fixture
def hybrid_results(tmp_path):
    d = tmp_path / "hybrid"
    d.mkdir()
    context = json.loads((FIXTURE / "context.json").read_text())
    context["catalogue"]["variants"].append(
        {"name": "nlist_hwy_mpi", "layout": "SoA+list", "parallelism": "MPI+OpenMP", "isa": "Highway",
         "precision": "fp64", "default_tuning": "affinity"})
    if not any(v["name"] == "nlist_hwy" for v in context["catalogue"]["variants"]):
        context["catalogue"]["variants"].append(
            {"name": "nlist_hwy", "layout": "SoA+list", "parallelism": "OpenMP", "isa": "Highway",
             "precision": "fp64", "default_tuning": "affinity"})
    (d / "context.json").write_text(json.dumps(context))
    one = per_rank(particles=[41352], halo_particles=[0], bytes_sent_per_step=[0], wait_seconds=[0],
                   transfer_seconds=[0], setup_seconds=[0], compute_seconds=[1.0])
    two = per_rank(particles=[20000, 21352], halo_particles=[5000, 8000],
                   bytes_sent_per_step=[320000, 512000], wait_seconds=[0.101, 0.303],
                   transfer_seconds=[0.0202, 0.0101], setup_seconds=[0.0505, 0.101],
                   compute_seconds=[0.6, 0.9])
    records = [record("nlist_hwy", 1, 1, 0.010), record("nlist_hwy_mpi", 1, 1, 0.011, one),
               record("nlist_hwy_mpi", 1, 2, 0.008, two), record("nlist_hwy_mpi", 1, 2, 0.009, two, repeat=1),
               record("nlist_hwy_mpi", 1, 2, 0.007, two, repeat=2)]
    (d / "runs.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    return d


def test_ranks_are_configurations_of_their_own(hybrid_results):
    results = load(hybrid_results)
    assert sorted(results.runs["variant"].unique()) == ["nlist_hwy", "nlist_hwy_mpi", "nlist_hwy_mpi:2"]
    summary = stats.summarize(results)
    two = summary[summary["variant"] == "nlist_hwy_mpi:2"]
    assert int(two["n"].iloc[0]) == 3  # the three repeats at 2 ranks, none of the 1-rank run


def test_ranks_table_from_the_per_rank_counters(hybrid_results):
    rows = stats.ranks_table(load(hybrid_results))
    assert list(rows["ranks"]) == [1, 2]
    two = rows[rows["ranks"] == 2].iloc[0]
    assert two["seconds_per_step"] == pytest.approx(0.008)  # median of 0.007, 0.008, 0.009
    assert two["vs_one_rank"] == pytest.approx(0.011 / 0.008)
    assert two["single_node"] == pytest.approx(0.010)  # nlist_hwy, the inner variant
    assert two["halo_share"] == pytest.approx(8000 / 29352)  # the larger of 5000/25000, 8000/29352
    assert two["bytes_per_step"] == pytest.approx(832000)
    assert two["wait_per_step"] == pytest.approx(0.303 / STEPS)  # the slowest rank's
    assert two["setup_per_step"] == pytest.approx(0.101 / STEPS)
    assert two["compute_imbalance"] == pytest.approx(0.9 / 0.75)
    one = rows[rows["ranks"] == 1].iloc[0]
    assert one["halo_share"] == 0 and one["vs_one_rank"] == pytest.approx(1.0)


def test_report_has_the_ranks_table_and_figure(hybrid_results, tmp_path):
    results = load(hybrid_results)
    path = report.report(results)
    text = path.read_text()
    assert "## MPI ranks x threads (hybrid variants)" in text
    assert "fig10_ranks.png" in text
    assert (hybrid_results / "figures" / "fig10_ranks.png").stat().st_size > 10000


def test_output_pressure_at_two_ranks_equals_one_rank(mps_bin, tmp_path):
    """The output steps' pressure pass after update2 (an exchange of its own at more than one
    rank): frames of 2 ranks equal 1 rank's within the fp64 round-off of P = rho A2 (n - n0)."""
    import os
    import subprocess

    import meshio
    import numpy as np

    listing = json.loads(subprocess.run([str(mps_bin), "list", "--json"], capture_output=True,
                                        text=True, check=True).stdout)
    hybrid = next((v for v in listing["variants"] if v["name"] == "nlist_hwy_mpi"), None)
    if not hybrid or not hybrid["available"] or not shutil.which("mpirun"):
        pytest.skip("no hybrid MPI variant or no mpirun here")
    env = dict(os.environ, MPS_NO_PROGRESS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", MPS_MPI_BALANCE="count")
    frames = {}
    for ranks in (1, 2):
        out = tmp_path / f"ranks{ranks}"
        r = subprocess.run(["mpirun", "--oversubscribe", "-np", str(ranks), str(mps_bin), "run", "--scene",
                            "hydrostatic", "--steps", "4", "--every", "2", "--output", str(out), "--variant",
                            "nlist_hwy_mpi", "--threads", "1"], capture_output=True, text=True, env=env,
                           timeout=300)
        assert r.returncode == 0, r.stdout + r.stderr
        frames[ranks] = [meshio.read(out / f"hydrostatic_00000{k}.vtu").point_data["pressure"] for k in (2, 4)]
    for one, two in zip(frames[1], frames[2]):
        assert one.max() > 1.0  # gravity has compressed the water
        np.testing.assert_allclose(two, one, rtol=0, atol=1e-12 * 1000.0 * 22.0 ** 2)
