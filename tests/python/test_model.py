"""The scaling model's parts against cases worked out by hand: the spread histogram against
brute-force overlaps, slabs of a uniform tank against their analytic halos, the step's latency and
transfer terms, and the threads model recovering known serial and parallel parts."""
import json
import math
import re

import numpy as np
import pandas as pd
import pytest

from analysis import model


def test_the_spread_histogram_is_each_particles_overlap_with_each_bin():
    rng = np.random.default_rng(7)
    values = rng.uniform(0.01, 0.09, 300)
    width, lo, bins = 0.02, 0.0, 100
    hist = model._smeared_histogram(values, lo, bins, width)
    edges = lo + model.BIN * np.arange(bins + 1)
    brute = np.zeros(bins)
    for v in values:
        a, b = v - width / 2, v + width / 2
        brute += np.clip(np.minimum(edges[1:], b) - np.maximum(edges[:-1], a), 0, None) / width
    assert hist == pytest.approx(brute, abs=1e-9)
    assert hist.sum() == pytest.approx(len(values))


def uniform_profile(length=1.0, per_metre=1000.0, wall_per_metre=0.0):
    bins = int(round(length / model.BIN))
    return model.Profile(np.full(bins, per_metre * model.BIN), np.full(bins, wall_per_metre * model.BIN),
                         0.0)


@pytest.mark.parametrize("ranks,halo", [(2, 0.1), (4, 0.1), (8, 0.3), (5, 0.05)])
def test_slabs_of_a_uniform_tank_have_the_analytic_owned_halo_and_neighbours(ranks, halo):
    per_rank = model.slab_ranks(uniform_profile(), ranks, halo)
    slab = 1.0 / ranks
    assert per_rank.owned_fluid.to_numpy() == pytest.approx(np.full(ranks, 1000 * slab))
    for r in range(ranks):
        left, right = min(halo, r * slab), min(halo, 1.0 - (r + 1) * slab)
        assert per_rank.halo_fluid[r] == pytest.approx(1000 * (left + right), rel=1e-9)
        reach = math.ceil(halo / slab - 1e-9)
        assert per_rank.neighbours[r] == min(reach, r) + min(reach, ranks - 1 - r)


def test_cuts_split_the_weighted_count_evenly_with_walls_a_tenth():
    # Walls only in the first half: ten walls cost one fluid particle.
    bins = 1000
    fluid = np.full(bins, 1.0)
    wall = np.concatenate([np.full(bins // 2, 10.0), np.zeros(bins // 2)])
    p = model.Profile(fluid, wall, 0.0)
    per_rank = model.slab_ranks(p, 4, 0.0)
    cost = per_rank.owned_fluid + model.WALL_COST * per_rank.owned_wall
    assert cost.to_numpy() == pytest.approx(np.full(4, (1000 + 500) / 4))


def test_the_step_adds_compute_setup_latency_and_transfer_of_the_slowest_rank():
    per_rank = pd.DataFrame({"rank": [0, 1], "owned_fluid": [100.0, 100.0], "owned_wall": [50.0, 0.0],
                             "halo_fluid": [20.0, 20.0], "halo_wall": [10.0, 0.0], "neighbours": [1, 1]})
    net = {"latency_seconds": 1e-6, "bandwidth_bytes_per_second": 1e9}
    rates = model.Rates(multi=1e-6, one=5e-7, setup=1e-7)
    parts = model.step_parts(per_rank, 2, rates, net)
    # rank 0: weighted 120 + 0.1 x 60 = 126, local 180, halo 30
    assert parts["compute"] == pytest.approx(126e-6)
    assert parts["setup"] == pytest.approx(180e-7)
    # the all-reduce and the sizes' all-to-all (a tree of 1 each), a message each way
    assert parts["latency"] == pytest.approx(1e-6 * (1 + 1 + 2 * 1))
    assert parts["transfer"] == pytest.approx(64 * 30 / 1e9)
    assert parts["step"] == pytest.approx(126e-6 + 180e-7 + 4e-6 + 64 * 30 / 1e9)
    assert parts["halo_share"] == pytest.approx(30 / 180)
    assert parts["compute_imbalance"] == pytest.approx(126 / ((126 + 120) / 2))
    one = model.step_parts(per_rank.iloc[:1].assign(halo_fluid=0.0, halo_wall=0.0, neighbours=0), 1,
                           rates, net)
    assert one["setup"] == 0 and one["latency"] == 0 and one["transfer"] == 0
    assert one["compute"] == pytest.approx(5e-7 * 105)  # the inner variant's rate, owned only
    # The thin design: owned only at the one-rank rate, the halo handled at each of 3 exchanges.
    thin = model.step_parts(per_rank, 2, rates, net, model.THIN)
    assert thin["compute"] == pytest.approx(5e-7 * 105)
    assert thin["setup"] == pytest.approx(1e-7 * 3 * 30)
    assert thin["latency"] == pytest.approx(1e-6 * (1 + 3 * (1 + 2)))
    assert thin["transfer"] == pytest.approx(3 * 64 * 30 / 1e9)


def test_half_point_is_the_first_rank_count_where_communication_is_half_the_step():
    t = pd.DataFrame({"ranks": [1, 2, 4, 8], "step": [1.0, 0.6, 0.4, 0.5],
                      "communication": [0.0, 0.1, 0.2, 0.3]})
    assert model.half_point(t) == 4
    assert math.isnan(model.half_point(t.assign(communication=0.0)))


def test_the_threads_model_recovers_known_serial_and_parallel_parts():
    split = {2: 1.02, 4: 1.05, 8: 1.1, 16: 1.15, 32: 1.2, 64: 1.3}
    truth = {"viscosity": (0.001, 0.010), "update2": (0.0005, 0.002)}

    def at(serial, parallel, threads):
        return serial + parallel * (split[threads] if threads > 1 else 1.0) / threads

    inputs = {"split": split, "kernel_seconds_per_step": {
        k: {1: at(s, p, 1), 2: at(s, p, 2)} for k, (s, p) in truth.items()}}
    kernels, threads = model.thread_model(inputs)
    for k, (s, p) in truth.items():
        row = kernels.set_index("kernel").loc[k]
        assert row.serial == pytest.approx(s) and row.parallel == pytest.approx(p)
    for r in threads.itertuples():
        assert r.step == pytest.approx(sum(at(s, p, r.threads) for s, p in truth.values()))


def test_widening_in_y_repeats_the_inside_and_keeps_the_side_walls_once():
    # y from -0.08 (the domain's -0.06 less a spacing): 70 bins of margin and side wall, 440
    # inside (from -0.01, the first fluid layer spread over a spacing), 70 of side wall beyond.
    fluid = np.concatenate([np.zeros(70), np.full(440, 2.0), np.zeros(70)])
    wall = np.concatenate([np.full(70, 5.0), np.full(440, 1.0), np.full(70, 5.0)])
    frame = {"y0": -0.08, "fluid_y": fluid, "wall_y": wall}
    base = {"spacing": 0.02, "domain": {"min": [-0.06, -0.06, -0.06], "max": [0.94, 0.5, 1.6]}}
    p = model.widened_in_y(frame, base, 3)
    assert p.cum_fluid[-1] == pytest.approx(3 * 880)
    assert p.cum_wall[-1] == pytest.approx(3 * 440 + 700)
    assert len(p.fluid) == 70 + 3 * 440 + 70


@pytest.mark.parametrize("copies", [1, 3, 4])
def test_the_widened_scenes_counts_are_what_mps_info_generates(copies):
    base, doubled = model.scene_info("dambreak_41352"), model.scene_info("dambreak_41352_y2")
    name = "dambreak_41352" + (f"_y{copies}" if copies > 1 else "")
    assert model.widened_scene(base, doubled, copies)["particles"] == model.scene_info(name)["particles"]


def test_the_kept_model_is_what_its_kept_inputs_give(tmp_path):
    """results/20261221-vm-model again from its records and distribution.json: the same numbers."""
    kept = model.ROOT / "results" / "20261221-vm-model"
    expected = json.loads((kept / "model.json").read_text())
    model.build(["results/20261221-vm-mpi-dambreak", "results/20261221-vm-mpi-fine2"],
                "results/20261221-vm-thread-model", None, str(tmp_path),
                distribution_file=str(kept / "distribution.json"))
    again = json.loads((tmp_path / "model.json").read_text())
    for case, rows in expected["cases"].items():
        for ranks, row in rows.items():
            for field in ("step", "speedup", "halo_share", "compute", "setup", "transfer"):
                assert again["cases"][case][ranks][field] == pytest.approx(row[field], rel=1e-9), \
                    (case, ranks, field)
    for threads, row in expected["threads_predicted"].items():
        assert again["threads_predicted"][threads]["speedup"] == pytest.approx(row["speedup"], rel=1e-9)
    assert (tmp_path / "figures" / "fig_model_ranks.png").stat().st_size > 10_000
    assert (tmp_path / "MODEL.md").read_text() == (kept / "MODEL.md").read_text()


def test_timed_serial_parts_are_taken_as_measured_and_predict_two_threads():
    split = {2: 1.1, 4: 1.2, 8: 1.2, 16: 1.3, 32: 1.3, 64: 1.4}
    inputs = {"split": split, "kernel_seconds_per_step": {
        "viscosity": {1: 0.010, 2: 0.0099, "serial": 0.002},  # the 2-thread row is not used
        "sort": {1: 0.001, 2: 0.001, "serial": 0.0015}}}  # noise past the kernel: all serial
    kernels, threads = model.thread_model(inputs)
    k = kernels.set_index("kernel")
    assert k.loc["viscosity"].serial == pytest.approx(0.002)
    assert k.loc["viscosity"].parallel == pytest.approx(0.008)
    assert k.loc["sort"].serial == pytest.approx(0.001) and k.loc["sort"].parallel == 0
    two = threads.set_index("threads").loc[2].step
    assert two == pytest.approx(0.002 + 0.008 * 1.1 / 2 + 0.001)


def test_the_models_constants_are_the_variants():
    header = (model.ROOT / "variants" / "nlist_hwy_mpi" / "slab_solver.hpp").read_text()
    assert float(re.search(r"kWallCost = ([0-9.]+)", header).group(1)) == model.WALL_COST
    assert float(re.search(r"kHaloRadii = ([0-9.]+)", header).group(1)) == model.HALO_RADII
    fields = re.search(r"struct HaloParticle \{(.*?)\};", header, re.S).group(1)
    size = {"std::int64_t": 8, "std::int32_t": 4, "double": 8}
    total = 0
    for kind, names in re.findall(r"(std::int64_t|std::int32_t|double) ([^;]+);", fields):
        for name in names.split(","):
            count = re.search(r"\[(\d+)\]", name)
            total += size[kind] * (int(count.group(1)) if count else 1)
    assert total == model.HALO_PARTICLE_BYTES
