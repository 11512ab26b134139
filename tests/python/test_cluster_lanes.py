"""analysis cluster-lanes against cluster_hwy itself: the list the analysis counts on a snapshot
is the list the variant builds from it (entries and pairs within re, exactly)."""
import json

from analysis import cluster_lanes


def test_the_counted_list_is_the_list_cluster_hwy_builds(run_mps, tmp_path):
    info = run_mps("info", "--scene", "textbook_19136", "--json")
    assert info.returncode == 0, info.stderr
    (tmp_path / "info.json").write_text(info.stdout)
    record = tmp_path / "run.json"
    run = run_mps("run", "--scene", "textbook_19136", "--variant", "cluster_hwy", "--steps", "1",
                  "--output", tmp_path / "frames", "--every", "1", "--json", record)
    assert run.returncode == 0, run.stderr
    counters = json.loads(record.read_text())["counters"]
    assert counters["cluster_list_builds"] == 1  # the list of the initial state, only
    points, types = cluster_lanes.load_snapshot(tmp_path / "frames" / "textbook_19136_000000.vtu")
    scene = json.loads(info.stdout)
    buffer = scene["buckets"]["edge"] / scene["constants"]["re"] - 1.0  # the whole bucket margin
    size = cluster_lanes.list_size(points, types, scene, 4, buffer, "stable")
    assert size.entries == counters["cluster_pairs_per_build"]
    fluid = scene["particles"]["fluid"]
    assert size.in_range == round(counters["in_range_pairs_per_fluid_particle"] * fluid)
    # A smaller buffer lists fewer entries, never more; clusters of 2 cost fewer lanes a pair.
    assert cluster_lanes.list_size(points, types, scene, 4, 0.0, "stable").entries <= size.entries
    assert (cluster_lanes.list_size(points, types, scene, 2, buffer, "stable").lanes_per_pair
            < size.lanes_per_pair)


def test_the_table_names_every_configuration(run_mps, tmp_path):
    info = run_mps("info", "--scene", "hydrostatic", "--json")
    (tmp_path / "info.json").write_text(info.stdout)
    run = run_mps("run", "--scene", "hydrostatic", "--variant", "nlist_hwy", "--steps", "1",
                  "--output", tmp_path / "frames", "--every", "1")
    assert run.returncode == 0, run.stderr
    frame = tmp_path / "frames" / "hydrostatic_000001.vtu"
    rows = cluster_lanes.table([str(frame)], str(tmp_path / "info.json")).splitlines()[2:]
    assert len(rows) == 2 * 2 * 3  # cluster sizes x orders x buffers
    assert all(float(r.split("|")[-2]) > 1.0 for r in rows)  # at least a lane a pair
