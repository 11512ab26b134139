"""A model of the suite past this machine, from measured inputs: the hybrid MPI variant's step at
up to 256 ranks, and the list variants' step on one node at up to 64 threads.

MPI (nlist_hwy_mpi, slabs along x, one thread a rank). The slowest rank's step at R > 1 ranks:
  compute   = multi x (owned + halo, weighted: fluid 1, wall kWallCost as the variant weighs them)
  setup     = setup x (owned + halo particles)                     (each step reloads the rank)
  latency   = latency x (ceil(log2 R) + ceil(log2 R) + 2 neighbours)
  transfer  = 64 B x halo / bandwidth
The latency is the largest move's all-reduce and the sizes' all-to-all (a tree each) and one
message to and from each rank whose slab the halo reaches. One rank is the inner variant: one x
(owned, weighted), no exchange. The rates (Rates) are measured: multi and setup from the 2-rank
records' per-rank counters (compute_seconds, setup_seconds) over the counts this model gives
those runs, one from the 1-rank records. A second design, THIN, is modelled only: a one-layer
halo exchanged three times a step into a rank whose state is kept (compute on owned particles
at the one-rank rate, set-up on the halo at each exchange). Particle distributions along x and
y come from a run's frames (mps run --output): each particle spread over one spacing and
binned, so finer scenes are scaled from it (fluid and wall counts by the scene's ratio, the
halo's width by its spacing). The cuts are the count policy's (equal weighted owned particles);
each step is averaged over the frames.

Threads (nlist_hwy, affinity schedule). Each kernel row k of the 1- and 2-thread records:
  t_k(T) = serial_k + parallel_k x split(T) / T
with split(T) the largest over the mean of the threads' list slots were the shares cut for T
threads (the records' affinity_split_T_threads counters, from every list build of the run).
serial_k is the kernel's time outside its OpenMP parallel regions at 1 thread (the records'
kernel_parallel_seconds) and parallel_k the rest; records without it have both solved from
t_k(1) and t_k(2). No memory-bandwidth term: a prediction, an upper bound on speed, to be held
against a measurement on the machine it names.

    build/mps run --scene dambreak_41352 --variant nlist_hwy --steps 2000 --output F --every 100
    python -m analysis model --mpi results/A results/B --threads results/C --snapshots F/*.vtu \\
        --out results/D
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import pathlib
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from analysis import safe_write  # noqa: E402
from analysis.results import ROOT, ResultsError, load  # noqa: E402

FLUID, WALL, GHOST = 0, 1, -1
WALL_COST = 0.1  # variants/nlist_hwy_mpi/slab_solver.hpp: kWallCost
HALO_RADII = 3  # slab_solver.hpp: kHaloRadii (gradient, number density, viscosity chained)
HALO_PARTICLE_BYTES = 64  # slab_solver.hpp: HaloParticle
BIN = 0.001  # m: the distribution's bins along x and y
NETWORK = {"latency_seconds": 2e-6, "bandwidth_bytes_per_second": 12.5e9}
STRONG_RANKS = list(range(1, 65))
WEAK_RANKS = [1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256]
THREADS = [1, 2, 4, 8, 16, 32, 64]
# ../shared/reference/paper.md: its two methods' speed-ups at 32 threads (other variants than
# the one modelled here; drawn for context, not compared)
PAPER_32_THREADS = {"AoS + OpenMP": 24.1, "AoSoA + AVX-512 + OpenMP": 24.7}


class ModelError(ResultsError):
    """Inputs the model cannot use (one line: which, why)."""


# --- the particle distribution ------------------------------------------------------------

def scene_info(scene: str) -> dict:
    """`mps info --scene SCENE --json`: spacing, constants, domain, counts (the binary in
    $MPS_BUILD_DIR, else build/)."""
    exe = pathlib.Path(os.environ.get("MPS_BUILD_DIR", ROOT / "build")) / "mps"
    if not exe.exists():
        raise ModelError(f"{exe} not found: build the suite first (make build)")
    done = subprocess.run([str(exe), "info", "--scene", scene, "--json"], capture_output=True,
                          text=True, check=False)
    if done.returncode != 0:
        raise ModelError(f"mps info --scene {scene}: {done.stderr.strip()}")
    return json.loads(done.stdout)


def widened_scene(base: dict, doubled: dict, copies: int) -> dict:
    """dambreak_41352_y<R>'s counts by the scene rule (kernels/scene.cpp: the fluid and the walls
    along y repeat, the two side walls do not), read off the base and its y2 (`doubled`); the
    rest as the base. mps info refuses scenes beyond this machine's memory, and the model goes
    past it."""
    fluid, wall = base["particles"]["fluid"], base["particles"]["wall"]
    per_copy = doubled["particles"]["wall"] - wall  # the walls along y; the rest are the sides
    side = wall - per_copy
    scene = json.loads(json.dumps(base))
    scene["scene"] = f"{base['scene']}_y{copies}" if copies > 1 else base["scene"]
    scene["particles"] = {"fluid": fluid * copies, "wall": per_copy * copies + side,
                          "total": fluid * copies + per_copy * copies + side}
    return scene


def _smeared_histogram(values: np.ndarray, lo: float, bins: int, width: float) -> np.ndarray:
    """Each value spread evenly over [v - width/2, v + width/2], deposited into bins of BIN
    from lo (exact overlap of each particle's interval with each bin)."""
    edges = lo + BIN * np.arange(bins + 1)
    a, b = values - width / 2, values + width / 2
    # The cumulative deposit at each edge: sum over particles of the covered part left of it.
    a_sorted, b_sorted = np.sort(a), np.sort(b)
    ca, cb = np.concatenate([[0], np.cumsum(a_sorted)]), np.concatenate([[0], np.cumsum(b_sorted)])
    na, nb = np.searchsorted(a_sorted, edges), np.searchsorted(b_sorted, edges)
    # covered(e) = sum over a_i < e of (e - a_i) - sum over b_i < e of (e - b_i), over width
    covered = (edges * na - ca[na]) - (edges * nb - cb[nb])
    return np.diff(covered / width)


def frame_distribution(path: str | pathlib.Path, info: dict) -> dict:
    """One .vtu frame: its time, the fluid's largest speed, and the fluid's and walls' counts in
    bins of BIN along x and along y, each particle spread over one spacing."""
    mesh = meshio.read(path)
    types = np.asarray(mesh.point_data["type"]).ravel().astype(int)
    points = np.asarray(mesh.points, dtype=float)
    speed = np.linalg.norm(np.asarray(mesh.point_data["velocity"], dtype=float), axis=1)
    time = float(np.asarray(mesh.field_data["TimeValue"]).ravel()[0]) if "TimeValue" in \
        mesh.field_data else math.nan
    lo, hi = info["domain"]["min"], info["domain"]["max"]
    l0 = info["spacing"]
    out = {"file": pathlib.Path(path).name,
           "sha256": hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest(),
           "time": time, "fluid_speed_max": float(speed[types == FLUID].max(initial=0.0)),
           "live": int((types != GHOST).sum()), "particles": int(len(types))}
    for axis, name in ((0, "x"), (1, "y")):
        # One spacing beyond the domain on each side: the outer wall layers lie on its edge.
        start = lo[axis] - l0
        bins = int(math.ceil((hi[axis] - start + l0) / BIN)) + 1
        out[f"{name}0"] = start
        for kind, label in ((FLUID, "fluid"), (WALL, "wall")):
            values = points[types == kind, axis]
            out[f"{label}_{name}"] = np.round(_smeared_histogram(values, start, bins, l0), 6).tolist()
    return out


def distribution(snapshots: list[str], info: dict) -> list[dict]:
    if not snapshots:
        raise ModelError("no snapshots given (.vtu frames of mps run --output)")
    frames = [frame_distribution(p, info) for p in snapshots]
    for f in frames:
        if not math.isfinite(f["time"]):
            raise ModelError(f"{f['file']}: no TimeValue: not a frame of mps run --output?")
        if f["particles"] != info["particles"]["total"]:
            raise ModelError(f"{f['file']}: {f['particles']} particles, the scene {info['scene']} "
                             f"has {info['particles']['total']}: a frame of another scene?")
        binned = sum(f["fluid_x"]) + sum(f["wall_x"])
        if abs(binned - f["live"]) > 1e-6 * f["live"]:
            raise ModelError(f"{f['file']}: {binned:.1f} of its {f['live']} live particles binned: "
                             "some lie outside the scene's domain")
    return sorted(frames, key=lambda f: f["time"])


# --- slabs along x --------------------------------------------------------------------------

class Profile:
    """Fluid and wall counts along one axis (bins of BIN from x0), scaled to a scene."""

    def __init__(self, fluid, wall, x0: float, fluid_scale=1.0, wall_scale=1.0):
        self.fluid = np.asarray(fluid, dtype=float) * fluid_scale
        self.wall = np.asarray(wall, dtype=float) * wall_scale
        self.edges = x0 + BIN * np.arange(len(self.fluid) + 1)
        self.cum_fluid = np.concatenate([[0], np.cumsum(self.fluid)])
        self.cum_wall = np.concatenate([[0], np.cumsum(self.wall)])
        self.cum_cost = self.cum_fluid + WALL_COST * self.cum_wall

    def _at(self, cum, x):
        return np.interp(x, self.edges, cum)

    def count(self, a, b):
        """(fluid, wall) counts in [a, b) (arrays broadcast)."""
        return self._at(self.cum_fluid, b) - self._at(self.cum_fluid, a), \
            self._at(self.cum_wall, b) - self._at(self.cum_wall, a)

    def cuts(self, ranks: int) -> np.ndarray:
        """The ranks + 1 cut positions giving each rank an equal weighted count (count policy)."""
        targets = self.cum_cost[-1] * np.arange(ranks + 1) / ranks
        # cum_cost is non-decreasing; interpolate its inverse on the strictly increasing part
        keep = np.concatenate([[True], np.diff(self.cum_cost) > 0])
        cuts = np.interp(targets, self.cum_cost[keep], self.edges[keep])
        cuts[0], cuts[-1] = self.edges[0], self.edges[-1]
        return cuts


def slab_ranks(profile: Profile, ranks: int, halo: float) -> pd.DataFrame:
    """Per rank: owned and halo fluid and walls, and how many other ranks' slabs its halo reaches."""
    cuts = profile.cuts(ranks)
    lo, hi = cuts[:-1], cuts[1:]
    own_f, own_w = profile.count(lo, hi)
    left_f, left_w = profile.count(np.maximum(lo - halo, cuts[0]), lo)
    right_f, right_w = profile.count(hi, np.minimum(hi + halo, cuts[-1]))
    # Ranks whose slab overlaps [lo - halo, lo) or [hi, hi + halo): those sending to this one.
    first = np.searchsorted(cuts, lo - halo, side="right") - 1
    last = np.searchsorted(cuts, hi + halo, side="left") - 1
    r = np.arange(ranks)
    neighbours = (r - np.maximum(first, 0)) + (np.minimum(last, ranks - 1) - r)
    return pd.DataFrame({"rank": r, "owned_fluid": own_f, "owned_wall": own_w,
                         "halo_fluid": left_f + right_f, "halo_wall": left_w + right_w,
                         "neighbours": neighbours})


def widened_in_y(frame: dict, base: dict, copies: int) -> Profile:
    """The y profile of the base scene widened `copies` times (the y<R> family): the tank's inside
    laid side by side, the side walls and margins of the base at the two ends. The domain starts
    at the outer wall layer and ends one spacing past the other, so the inside's particles lie
    in [0, max + min) and, each spread over a spacing, fill [-l0/2, max + min - l0/2)."""
    l0 = base["spacing"]
    inside = int(round((-l0 / 2 - frame["y0"]) / BIN))
    end = inside + int(round((base["domain"]["max"][1] + base["domain"]["min"][1]) / BIN))

    def widened(h):
        h = np.asarray(h, dtype=float)
        return np.concatenate([h[:inside], np.tile(h[inside:end], copies), h[end:]])

    return Profile(widened(frame["fluid_y"]), widened(frame["wall_y"]), frame["y0"])


def halo_width(info: dict, fluid_speed_max: float) -> float:
    """The variant's halo: kHaloRadii re plus twice update1's largest move (speed x dt; the
    variant's small viscous and gravity terms on top are left out)."""
    return HALO_RADII * info["constants"]["re"] + 2 * fluid_speed_max * info["time"]["dt"]


# --- the MPI model --------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class Design:
    """How a hybrid variant decomposes a step: its halo's depth in re, how many exchanges a step,
    whether the halo's particles are computed too (the variant: each rank runs whole steps on
    owned + halo) and whether each exchange reloads the rank (else it packs the halo only)."""
    name: str
    halo_radii: int
    exchanges: int
    computes_halo: bool
    reloads: bool


VARIANT = Design("nlist_hwy_mpi as built", HALO_RADII, 1, True, True)
# The textbook's: one layer read by gradient, number density and viscosity, exchanged before
# each; the rank keeps its state between steps (modelled only: nlist_hwy takes no values mid-step).
THIN = Design("one-layer halo exchanged 3 times a step, state kept (modelled only)", 1, 3, False, False)


@dataclasses.dataclass(frozen=True)
class Rates:
    """Measured seconds: a rank's compute per weighted local particle-step at 2 or more ranks
    (multi) and at one rank, the inner variant alone (one); the exchange's set-up per particle
    it handles."""
    multi: float
    one: float
    setup: float


def halo_width(info: dict, fluid_speed_max: float, radii: int = HALO_RADII) -> float:
    """The halo: radii re plus twice update1's largest move (speed x dt; the variant's small
    viscous and gravity terms on top are left out)."""
    return radii * info["constants"]["re"] + 2 * fluid_speed_max * info["time"]["dt"]


def _tree(ranks: int) -> int:
    return math.ceil(math.log2(ranks)) if ranks > 1 else 0


def step_parts(per_rank: pd.DataFrame, ranks: int, rates: Rates, network: dict,
               design: Design = VARIANT) -> dict:
    """The slowest rank's step and its parts, and the imbalance of the ranks' compute."""
    col = {c: per_rank[c].to_numpy(dtype=float) for c in
           ("owned_fluid", "owned_wall", "halo_fluid", "halo_wall", "neighbours")}
    halo_cost = col["halo_fluid"] + WALL_COST * col["halo_wall"]
    owned_cost = col["owned_fluid"] + WALL_COST * col["owned_wall"]
    halo = col["halo_fluid"] + col["halo_wall"]
    local = col["owned_fluid"] + col["owned_wall"] + halo
    zero = np.zeros_like(local)
    if ranks == 1:  # one rank runs the inner variant: no exchange
        compute, setup, latency, transfer = rates.one * owned_cost, zero, zero, zero
    else:
        rate = rates.multi if design.reloads else rates.one
        compute = rate * (owned_cost + (halo_cost if design.computes_halo else 0))
        setup = rates.setup * (local if design.reloads else design.exchanges * halo)
        # each step: the largest move's all-reduce; each exchange: the sizes' all-to-all (a tree
        # each) and a message to and from every rank the halo reaches
        latency = network["latency_seconds"] * (
            _tree(ranks) + design.exchanges * (_tree(ranks) + 2 * col["neighbours"]))
        transfer = design.exchanges * HALO_PARTICLE_BYTES * halo / network["bandwidth_bytes_per_second"]
    total = compute + setup + latency + transfer
    slow = int(np.argmax(total))
    busy = float(compute[slow] + setup[slow] - latency[slow])
    sent = design.exchanges * HALO_PARTICLE_BYTES * float(halo[slow])
    return {"step": float(total[slow]), "compute": float(compute[slow]),
            "setup": float(setup[slow]), "latency": float(latency[slow]),
            "transfer": float(transfer[slow]),
            "halo_share": float((halo / local).max()) if ranks > 1 else 0.0,
            "owned": float(local[slow] - halo[slow]), "halo": float(halo[slow]),
            "bytes_per_step": design.exchanges * HALO_PARTICLE_BYTES * float(halo.sum()),
            "compute_imbalance": float(compute.max() / compute.mean()),
            "neighbours": int(col["neighbours"].max()),
            # the bandwidth below which communication would take half this step (at this latency)
            "half_bandwidth": sent / busy if ranks > 1 and busy > 0 else math.nan}


def _scale(scene: dict, base: dict) -> tuple[float, float]:
    return (scene["particles"]["fluid"] / base["particles"]["fluid"],
            scene["particles"]["wall"] / base["particles"]["wall"])


def predict(frames: list[dict], base: dict, scene: dict, ranks: list[int], rates: Rates,
            network: dict, design: Design = VARIANT, axis: str = "x", repeat_y: int = 1) -> pd.DataFrame:
    """Per rank count: the model's step parts averaged over the frames. Frames are of the base
    scene; `scene` is the scene predicted (its counts scale the base's, its spacing the halo).
    axis y: slabs along y of a scene that repeats the base's cross-section repeat_y times."""
    fs, ws = _scale(scene, base)
    rows = []
    for r in ranks:
        parts = []
        for f in frames:
            h = halo_width(scene, f["fluid_speed_max"], design.halo_radii)
            if axis == "x":
                profile = Profile(f["fluid_x"], f["wall_x"], f["x0"], fs, ws)
            else:
                profile = widened_in_y(f, base, repeat_y)
            parts.append(step_parts(slab_ranks(profile, r, h), r, rates, network, design))
        mean = pd.DataFrame(parts).mean(numeric_only=True).to_dict()
        rows.append({"ranks": r, **mean})
    out = pd.DataFrame(rows)
    out["communication"] = out["latency"] + out["transfer"]
    out["speedup"] = out["step"].iloc[0] / out["step"]
    return out


def half_point(table: pd.DataFrame) -> float:
    """The first rank count where communication takes half the step or more (NaN: none)."""
    hit = table[table["communication"] >= 0.5 * table["step"]]
    return float(hit["ranks"].iloc[0]) if not hit.empty else math.nan


def _records(directory: str) -> tuple[object, list[dict]]:
    """A results directory, checked by the analysis's loader, and its records as written."""
    path = ROOT / directory
    results = load(path)
    with open(path / "runs.jsonl", encoding="utf-8") as f:
        return results, [json.loads(line) for line in f if line.strip()]


def rates(directory: str, frames: list[dict], base: dict, network: dict) -> dict:
    """A directory's rates (Rates) and their checks, medians over its repeats:
    multi and setup from the 2-rank 1-thread runs, each rank's compute_seconds and setup_seconds
    over the weighted and plain local counts the model gives that scene at 2 ranks (frames within
    the runs' simulated time); one from the 1-rank 1-thread runs' seconds a step over the scene's
    weighted count. Checks: the halo at 2 ranks and the 2-rank step, measured and modelled."""
    _, records = _records(directory)
    ok = [r for r in records if r.get("status") == "ok" and r.get("threads") == 1
          and r.get("variant", "").endswith("_mpi")]
    two = [r for r in ok if r.get("ranks", 1) == 2]
    one = [r for r in ok if r.get("ranks", 1) == 1]
    if not two or not one:
        raise ModelError(f"{directory}: needs completed hybrid runs at 1 and at 2 ranks, 1 thread")
    scene = scene_info(two[0]["scene"])
    fs, ws = _scale(scene, base)
    end = (two[0]["measured_steps"] + 1) * scene["time"]["dt"]
    window = [f for f in frames if f["time"] <= end + 1e-9]
    if not window:
        raise ModelError(f"{directory}: no frame within its runs' first {end:g} s")
    per = [slab_ranks(Profile(f["fluid_x"], f["wall_x"], f["x0"], fs, ws), 2,
                      halo_width(scene, f["fluid_speed_max"])).set_index("rank") for f in window]
    mean = sum(per) / len(per)
    weighted = mean.owned_fluid + mean.halo_fluid + WALL_COST * (mean.owned_wall + mean.halo_wall)
    local = mean.owned_fluid + mean.owned_wall + mean.halo_fluid + mean.halo_wall
    cs, ss, halos = [], [], []
    for rec in two:
        k, n = rec["counters"], rec["measured_steps"]
        cs.append(np.mean([k[f"rank{r}_compute_seconds"] / n / weighted[r] for r in range(2)]))
        ss.append(np.mean([k[f"rank{r}_setup_seconds"] / n / local[r] for r in range(2)]))
        halos.append(np.mean([k[f"rank{r}_halo_particles"] for r in range(2)]))
    whole = scene["particles"]["fluid"] + WALL_COST * scene["particles"]["wall"]
    r = Rates(multi=float(np.median(cs)),
              one=float(np.median([x["wall_seconds"] / x["measured_steps"] for x in one])) / whole,
              setup=float(np.median(ss)))
    two_step = float(np.median([x["wall_seconds"] / x["measured_steps"] for x in two]))
    modelled = predict(window, base, scene, [2], r, network)["step"].iloc[0]
    return {"directory": directory, "scene": scene["scene"], "rates": r,
            "records": {"one_rank": len(one), "two_ranks": len(two)},
            "measured_steps": two[0]["measured_steps"], "frames_in_window": len(window),
            "halo_at_2_ranks": {"measured": float(np.median(halos)),
                                "modelled": float((mean.halo_fluid + mean.halo_wall).mean())},
            "step_at_2_ranks": {"measured": two_step, "modelled": float(modelled)}}


# --- the threads model ----------------------------------------------------------------------

def thread_inputs(directory: str) -> dict:
    """Per kernel: medians of seconds a step at 1 and 2 threads of the directory's nlist_hwy runs
    (affinity tuning), and the split counters (median over its records)."""
    results, recs = _records(directory)
    recs = [r for r in recs if r.get("variant") == "nlist_hwy"
            and r.get("tuning") == "affinity" and r.get("status") == "ok"
            and r.get("threads") in (1, 2)]
    if not {1, 2} <= {r["threads"] for r in recs}:
        raise ModelError(f"{directory}: needs nlist_hwy/affinity runs at 1 and 2 threads")
    splits = {}
    for t in THREADS[1:]:
        v = [r["counters"].get(f"affinity_split_{t}_threads") for r in recs]
        v = [x for x in v if x is not None]
        if not v:
            raise ModelError(f"{directory}: its records have no affinity_split_{t}_threads counter "
                             "(recorded by nlist_hwy's list builds; rerun mps bench)")
        splits[t] = float(np.median(v))
    timed = all("kernel_parallel_seconds" in r for r in recs if r["threads"] == 1)

    def per_step(chosen):
        """Per kernel: seconds a step at 1 and 2 threads and, where the runs timed their
        parallel regions, the serial seconds a step at 1 thread (medians over `chosen`)."""
        out = {}
        for name in recs[0]["kernel_seconds"]:
            per = {t: float(np.median([r["kernel_seconds"][name] / r["measured_steps"]
                                       for r in chosen if r["threads"] == t])) for t in (1, 2)}
            if timed:
                per["serial"] = float(np.median([
                    (r["kernel_seconds"][name] - r["kernel_parallel_seconds"][name]) / r["measured_steps"]
                    for r in chosen if r["threads"] == 1]))
            if per[1] > 0 or per[2] > 0:
                out[name] = per
        return out

    kernels = per_step(recs)
    # Each repeat's 1- and 2-thread runs ran side by side (interleaved): one model each.
    repeats = sorted({r.get("repeat", 0) for r in recs})
    pairs = [per_step([r for r in recs if r.get("repeat", 0) == i]) for i in repeats
             if {1, 2} <= {r["threads"] for r in recs if r.get("repeat", 0) == i}]
    step = {t: float(np.median([r["wall_seconds"] / r["measured_steps"] for r in recs
                                if r["threads"] == t])) for t in (1, 2)}
    return {"directory": directory, "scene": recs[0]["scene"], "records": len(recs),
            "split": splits, "kernel_seconds_per_step": kernels, "step_seconds": step,
            "repeat_pairs": pairs, "serial": "timed" if timed else "fitted",
            "cpu": results.context.get("cpu", {}).get("model", "?")}


def thread_model(inputs: dict) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per kernel its serial and parallel seconds; per thread count the predicted step."""
    split = {1: 1.0, **{int(t): v for t, v in inputs["split"].items()}}
    rows = []
    for name, t in inputs["kernel_seconds_per_step"].items():
        if "serial" in t:  # timed: the kernel's time outside its parallel regions at 1 thread
            parallel = t[1] - min(max(t["serial"], 0.0), t[1])
        else:  # fitted: t1 = serial + parallel, t2 = serial + parallel split(2) / 2, a noisy
            # pair clipped to 0 <= parallel <= t1 (all serial or all parallel)
            parallel = min(max((t[1] - t[2]) / (1 - split[2] / 2), 0.0), t[1])
        rows.append({"kernel": name, "t1": t[1], "t2": t[2], "serial": t[1] - parallel,
                     "parallel": parallel})
    kernels = pd.DataFrame(rows)
    predicted = []
    for threads in THREADS:
        step = float((kernels.serial + kernels.parallel * split[threads] / threads).sum())
        predicted.append({"threads": threads, "split": split[threads], "step": step})
    out = pd.DataFrame(predicted)
    out["speedup"] = out["step"].iloc[0] / out["step"]
    out["efficiency"] = out["speedup"] / out["threads"]
    # The spread of the same model on each repeat's runs alone (the machine's noise).
    spread = [thread_model({"split": inputs["split"], "kernel_seconds_per_step": k})[1]["speedup"]
              for k in inputs.get("repeat_pairs", [])]
    if spread:
        out["speedup_low"] = np.min(spread, axis=0)
        out["speedup_high"] = np.max(spread, axis=0)
    return kernels, out


# --- the whole model: inputs, tables, figures, MODEL.md --------------------------------------

def build(mpi_dirs: list[str], threads_dir: str, snapshots: list[str] | None, out: str,
          network: dict = NETWORK, distribution_file: str | None = None) -> pathlib.Path:
    out_dir = pathlib.Path(out)
    out_dir = out_dir if out_dir.is_absolute() else ROOT / out_dir
    base = scene_info("dambreak_41352")
    if snapshots:
        frames = distribution(snapshots, base)
    else:
        source = pathlib.Path(distribution_file or out_dir / "distribution.json")
        if not source.exists():
            raise ModelError(f"{source}: no distribution; give --snapshots (.vtu frames)")
        frames = json.loads(source.read_text(encoding="utf-8"))["frames"]
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "figures").mkdir(exist_ok=True)
    safe_write.replace_json(out_dir / "distribution.json",
                            {"scene": "dambreak_41352", "bin_m": BIN, "smear_m": base["spacing"],
                             "frames": frames})
    measured = {}
    for d in mpi_dirs:
        r = rates(d, frames, base, network)
        kind = "fine" if r["scene"].startswith("dambreak_41352_fine") else \
            "base" if r["scene"] == "dambreak_41352" else None
        if kind:
            measured[kind] = r
    if set(measured) != {"base", "fine"}:
        raise ModelError("--mpi needs one directory of dambreak_41352 and one of a _fine scene")
    fine, coarse = measured["fine"]["rates"], measured["base"]["rates"]
    tables = {}
    for k in (2, 4):
        scene = scene_info(f"dambreak_41352_fine{k}")
        tables[f"strong_fine{k}"] = predict(frames, base, scene, STRONG_RANKS, fine, network)
        if k == 4:
            tables["strong_fine4_thin"] = predict(frames, base, scene, STRONG_RANKS, fine, network, THIN)
    doubled = scene_info("dambreak_41352_y2")
    for axis in ("x", "y"):
        rows = [predict(frames, base, widened_scene(base, doubled, r), [r], coarse, network,
                        axis=axis, repeat_y=r).iloc[0] for r in WEAK_RANKS]
        weak = pd.DataFrame(rows).reset_index(drop=True)
        weak["efficiency"] = weak["step"].iloc[0] / weak["step"]
        weak["speedup"] = weak["efficiency"] * weak["ranks"]
        tables[f"weak_{axis}"] = weak
    half = {name: half_point(t) for name, t in tables.items()}
    for name, t in tables.items():
        safe_write.replace_text(out_dir / f"model_{name}.csv", t.to_csv(index=False))
    tinputs = thread_inputs(threads_dir)
    kernels, threads = thread_model(tinputs)
    safe_write.replace_text(out_dir / "model_threads.csv", threads.to_csv(index=False))
    safe_write.replace_text(out_dir / "model_thread_kernels.csv", kernels.to_csv(index=False))
    summary = {"network": network, "wall_cost": WALL_COST, "halo_particle_bytes": HALO_PARTICLE_BYTES,
               "designs": {"variant": dataclasses.asdict(VARIANT), "thin": dataclasses.asdict(THIN)},
               "measured": {m["scene"]: {**m, "rates": dataclasses.asdict(m["rates"])}
                            for m in measured.values()},
               "threads": tinputs, "half_communication_ranks": half,
               "two_thread_step": {"measured": tinputs["step_seconds"][2],
                                   "modelled": float(threads.set_index("threads")["step"][2]),
                                   "serial_parts": tinputs["serial"]},
               "frames": len(frames), "snapshots": [f["file"] for f in frames],
               "cases": {name: {str(int(r["ranks"])): r for r in t.to_dict(orient="records")}
                         for name, t in tables.items()},
               "threads_predicted": {str(int(r["threads"])): r
                                     for r in threads.to_dict(orient="records")}}
    safe_write.replace_json(out_dir / "model.json", _finite_or_null(summary))
    figure_ranks_model(tables, half, network, out_dir / "figures" / "fig_model_ranks.png")
    figure_threads_model(kernels, threads, tinputs, out_dir / "figures" / "fig_model_threads.png")
    safe_write.replace_text(out_dir / "MODEL.md", markdown(summary, tables, kernels, threads))
    return out_dir


def _finite_or_null(value):
    """NaN and infinities as JSON null (a modelled case that never reaches a point)."""
    if isinstance(value, dict):
        return {k: _finite_or_null(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_null(v) for v in value]
    if isinstance(value, (float, np.floating)) and not math.isfinite(value):
        return None
    return value


def figure_ranks_model(tables: dict, half: dict, network: dict, path: pathlib.Path) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(17, 5))
    labels = {"strong_fine2": "l0 = 0.01 (211,848 particles)",
              "strong_fine4": "l0 = 0.005 (1,261,152 particles)",
              "strong_fine4_thin": "l0 = 0.005, one-layer halo x 3, state kept (modelled only)",
              "weak_x": "dambreak_41352_y<R>, slabs along x (the variant)",
              "weak_y": "dambreak_41352_y<R>, slabs along y (modelled only)"}
    ax = axes[0]
    for name in ("strong_fine2", "strong_fine4", "strong_fine4_thin"):
        t = tables[name]
        ax.plot(t.ranks, t.speedup, "--" if name.endswith("thin") else "-", label=labels[name])
        if np.isfinite(half[name]):
            ax.axvline(half[name], ls=":", color=ax.lines[-1].get_color())
    ax.plot([1, 64], [1, 64], "k--", lw=0.8, label="ideal")
    ax.set_xscale("log", base=2), ax.set_yscale("log", base=2)
    ax.axhline(1, color="grey", lw=0.6)
    ax.set_xlabel("ranks (one core each)"), ax.set_ylabel("speed-up over 1 rank (the inner variant)")
    ax.set_title("strong scaling (dotted: communication = half the step)")
    ax.legend(fontsize=8)
    ax = axes[1]
    for name in ("weak_x", "weak_y"):
        t = tables[name]
        ax.plot(t.ranks, t.efficiency, "o-", ms=3, label=labels[name])
        if np.isfinite(half[name]):
            ax.axvline(half[name], ls=":", color=ax.lines[-1].get_color())
    ax.set_xscale("log", base=2), ax.set_ylim(0, 1.05)
    ax.set_xlabel("ranks (the scene widened in y as many times)")
    ax.set_ylabel("weak-scaling efficiency (1-rank step / R-rank step)")
    ax.set_title("weak scaling")
    ax.legend(fontsize=8)
    ax = axes[2]
    t = tables["strong_fine4"]
    ms = 1e3
    for part in ("compute", "setup", "latency", "transfer"):
        ax.plot(t.ranks, t[part] * ms, label=part)
    ax.set_xscale("log", base=2), ax.set_yscale("log")
    ax.set_xlabel("ranks"), ax.set_ylabel("ms per step (slowest rank)")
    ax.set_title("l0 = 0.005 as built: where the slowest rank's step goes")
    ax.legend(fontsize=8)
    fig.suptitle(f"nlist_hwy_mpi modelled: network {network['latency_seconds'] * 1e6:g} us, "
                 f"{network['bandwidth_bytes_per_second'] / 1e9:g} GB/s; rates from this "
                 "machine's 2-rank runs", fontsize=11)
    fig.tight_layout()
    _save(fig, path)


def figure_threads_model(kernels: pd.DataFrame, threads: pd.DataFrame, inputs: dict,
                         path: pathlib.Path) -> None:
    fig, (ax_s, ax_k) = plt.subplots(1, 2, figsize=(13, 5))
    ax_s.plot(threads.threads, threads.speedup, "o-", label="modelled (split + serial parts)")
    if "speedup_low" in threads:
        ax_s.fill_between(threads.threads, threads.speedup_low, threads.speedup_high, alpha=0.2,
                          label="the same on each repeat alone")
    for label, speedup in PAPER_32_THREADS.items():
        ax_s.plot([32], [speedup], "^", ms=8, label=f"paper, {label}, measured on its 32-core Xeon")
    measured = inputs["step_seconds"]
    ax_s.plot([1, 2], [1, measured[1] / measured[2]], "s",
              ms=9, mfc="white", label="measured here")
    ax_s.plot(THREADS, THREADS, "k--", lw=0.8, label="ideal")
    ax_s.set_xscale("log", base=2), ax_s.set_yscale("log", base=2)
    ax_s.set_xlabel("threads"), ax_s.set_ylabel("speed-up over 1 thread")
    ax_s.set_title(f"nlist_hwy/affinity on {inputs['scene']}")
    ax_s.legend(fontsize=8)
    ax2 = ax_s.twinx()
    ax2.plot(threads.threads, threads.split, "x:", color="grey")
    ax2.set_ylabel("largest thread's list slots over the mean (x)", color="grey")
    kernels = kernels[kernels.t1 >= 0.005 * kernels.t1.sum()].reset_index(drop=True)
    x = np.arange(len(kernels))
    ax_k.bar(x - 0.2, kernels.serial * 1e3, 0.4, label="serial")
    ax_k.bar(x + 0.2, kernels.parallel * 1e3, 0.4, label="parallel (1 thread)")
    ax_k.set_xticks(x, kernels.kernel, rotation=45, ha="right", fontsize=8)
    ax_k.set_ylabel("ms per step")
    for i, r in enumerate(kernels.itertuples()):
        ax_k.annotate(f"{r.serial * 1e3:.3f}", (i - 0.2, r.serial * 1e3), textcoords="offset points",
                      xytext=(0, 3), ha="center", fontsize=7)
    ax_k.set_title("each kernel's parts (serial ms written): " + (
        "serial timed outside its parallel regions, 1 thread" if inputs["serial"] == "timed"
        else "solved from its 1- and 2-thread rows"))
    ax_k.legend(fontsize=8)
    fig.tight_layout()
    _save(fig, path)


def _save(fig, path: pathlib.Path) -> None:
    tmp = path.with_suffix(".part.png")
    fig.savefig(tmp, dpi=110)
    plt.close(fig)
    tmp.replace(path)


def _ms(v: float) -> str:
    return f"{v * 1e3:.2f}"


def markdown(summary: dict, tables: dict, kernels: pd.DataFrame, threads: pd.DataFrame) -> str:
    net = summary["network"]
    lines = ["# The model: nlist_hwy_mpi past this machine, nlist_hwy past 2 threads", "",
             "Written by `python -m analysis model` (analysis/model.py says how it works). "
             "Inputs: the records named below and the particle distribution of "
             f"{summary['frames']} frames (distribution.json). Network: "
             f"{net['latency_seconds'] * 1e6:g} us, {net['bandwidth_bytes_per_second'] / 1e9:g} GB/s.",
             "", "## Measured inputs", "",
             "| scene | from | runs (1 rank, 2 ranks) | compute s per weighted particle-step: 1 rank "
             "| 2 ranks | set-up s per particle-step | halo at 2 ranks: measured | modelled "
             "| 2-rank ms a step: measured | modelled |", "|---|---|---|---|---|---|---|---|---|---|"]
    for scene, m in summary["measured"].items():
        r, h, st = m["rates"], m["halo_at_2_ranks"], m["step_at_2_ranks"]
        lines.append(f"| {scene} | {m['directory']} | {m['records']['one_rank']}, "
                     f"{m['records']['two_ranks']} | {r['one']:.3e} | {r['multi']:.3e} | "
                     f"{r['setup']:.3e} | {h['measured']:,.0f} | {h['modelled']:,.0f} | "
                     f"{_ms(st['measured'])} | {_ms(st['modelled'])} |")
    lines += ["", "Weights: a fluid particle 1, a wall " f"{summary['wall_cost']:g}" " (the variant's)."
              " The 2-rank step is modelled over the frames of the runs' own simulated time.", "",
              "## MPI: predicted", "",
              "| case | ranks where communication is half the step |", "|---|---|"]
    for name, r in summary["half_communication_ranks"].items():
        lines.append(f"| {name} | {int(r) if math.isfinite(r) else 'none up to the largest modelled'} |")
    for name, t in tables.items():
        pick = t[t.ranks.isin([1, 2, 4, 8, 16, 32, 64, 128, 256])]
        lines += ["", f"### {name}", "",
                  "| ranks | ms a step | speed-up | compute | set-up | latency | transfer | halo share | "
                  "halo ranks reached (mean over frames) | half-step bandwidth GB/s |", "|---|---|---|---|---|---|---|---|---|---|"]
        for r in pick.itertuples():
            bw = f"{r.half_bandwidth / 1e9:.2f}" if math.isfinite(r.half_bandwidth) else "-"
            lines.append(f"| {int(r.ranks)} | {_ms(r.step)} | {r.speedup:.2f}x | {_ms(r.compute)} | "
                         f"{_ms(r.setup)} | {_ms(r.latency)} | {_ms(r.transfer)} | "
                         f"{100 * r.halo_share:.0f} % | {r.neighbours:.1f} | {bw} |")
    ti = summary["threads"]
    lines += ["", "## Threads: predicted", "",
              f"From {ti['directory']} ({ti['records']} records, {ti['cpu']}). " + (
                  "Each kernel's serial part is its time outside its parallel regions at 1 thread "
                  "(kernel_parallel_seconds), so 2 threads are a prediction too: measured "
                  f"{_ms(ti['step_seconds'][2])} ms a step, modelled "
                  f"{_ms(float(threads.set_index('threads')['step'][2]))} ms."
                  if ti["serial"] == "timed" else
                  "Each kernel's serial and parallel parts are solved from its 1- and 2-thread "
                  "rows, so the model meets the 2-thread step by construction; 4 threads and more "
                  "are predictions."), "",
              "| threads | list split (max / mean) | ms a step | speed-up | efficiency | speed-up, "
              "one repeat at a time: min - max |", "|---|---|---|---|---|---|"]
    for r in threads.itertuples():
        lines.append(f"| {r.threads} | {r.split:.3f} | {_ms(r.step)} | {r.speedup:.1f}x | "
                     f"{100 * r.efficiency:.0f} % | {r.speedup_low:.1f}x - {r.speedup_high:.1f}x |")
    lines += ["", "| kernel | 1 thread ms | 2 threads ms | serial ms | parallel ms |",
              "|---|---|---|---|---|"]
    for r in kernels.itertuples():
        lines.append(f"| {r.kernel} | {_ms(r.t1)} | {_ms(r.t2)} | {_ms(r.serial)} | {_ms(r.parallel)} |")
    return "\n".join(lines) + "\n"
