"""The cluster-pair scheme's overhead on a snapshot: the vector lanes a half list pruned per i
particle evaluates for each pair within re, for several cluster sizes, orders and buffers.

Clusters are made as cluster_hwy makes them: particles sorted by kind (walls, then fluid) and
bucket, cut into runs of M consecutive particles along each row of buckets along x. Each fluid
particle i lists the j-clusters it has a pair with within re + buffer: clusters at or after its
own in sorted order (each pair once; in its own cluster the particles after it) and every wall
cluster. A listed entry costs M lanes (one j vector of M lanes, or M-lane halves of one). The
order within a bucket is the snapshot's id order ("stable", as a first sort leaves it) or by x.

    build/mps info --scene dambreak_41352 --json > info.json
    build/mps run --scene dambreak_41352 --variant nlist_hwy --output snaps --every 1000
    python -m analysis cluster-lanes --info info.json snaps/dambreak_41352_002000.vtu
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import meshio
import numpy as np
from scipy.spatial import cKDTree

FLUID, WALL, GHOST = 0, 1, -1


@dataclass(frozen=True)
class ListSize:
    entries: int  # (i particle, j-cluster) entries of the half list
    in_range: int  # pairs within re with a fluid particle in them
    fluid: int
    lanes_per_entry: int

    @property
    def entries_per_fluid(self) -> float:
        return self.entries / self.fluid

    @property
    def lanes_per_pair(self) -> float:
        return self.lanes_per_entry * self.entries / self.in_range


def load_snapshot(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Positions and types of a .vtu frame, in id order, ghosts left out."""
    mesh = meshio.read(path)
    types = np.asarray(mesh.point_data["type"]).ravel().astype(int)
    ids = np.asarray(mesh.point_data["id"]).ravel().astype(int)
    order = np.argsort(ids, kind="stable")
    points, types = np.asarray(mesh.points, dtype=float)[order], types[order]
    live = types != GHOST
    return points[live], types[live]


def list_size(points: np.ndarray, types: np.ndarray, info: dict, cluster: int, buffer: float,
              order: str) -> ListSize:
    """The half list's size for clusters of `cluster` particles and a buffer in units of re."""
    re = info["constants"]["re"]
    edge = info["buckets"]["edge"]
    nbx, nby, _ = info["buckets"]["grid"]
    cell = np.floor((points - np.asarray(info["domain"]["min"])) / edge).astype(int) + 1
    row = cell[:, 1] + nby * cell[:, 2]
    bucket = cell[:, 0] + nbx * row
    fluid = (types == FLUID).astype(int)
    within = {"stable": np.arange(len(points)), "x": points[:, 0]}[order]
    sort = np.lexsort((within, bucket, fluid))  # walls first, then fluid, each by bucket
    points, types, row, fluid = points[sort], types[sort], row[sort], fluid[sort]
    # Runs of `cluster` consecutive particles within each (kind, row of buckets).
    group = fluid * (row.max() + 1) + row
    starts = np.r_[0, np.flatnonzero(np.diff(group)) + 1]
    position = np.arange(len(points)) - np.repeat(starts, np.diff(np.r_[starts, len(points)]))
    first_cluster = np.cumsum(np.r_[0, (np.diff(np.r_[starts, len(points)]) + cluster - 1)
                                    // cluster])[:-1]
    clusters = np.repeat(first_cluster, np.diff(np.r_[starts, len(points)])) + position // cluster
    pairs = cKDTree(points).query_pairs(re * (1.0 + buffer), output_type="ndarray")
    a, b = pairs[:, 0], pairs[:, 1]  # a < b in sorted order
    keep = (types[a] == FLUID) | (types[b] == FLUID)
    a, b = a[keep], b[keep]
    near = np.linalg.norm(points[a] - points[b], axis=1) < re
    # The pair's entry: the fluid one of the lower sorted index lists the other's cluster.
    i = np.where(types[a] == FLUID, a, b)
    j = np.where(i == a, b, a)
    entries = np.unique(i.astype(np.int64) * (int(clusters.max()) + 1) + clusters[j])
    return ListSize(len(entries), int(near.sum()), int((types == FLUID).sum()), cluster)


def table(snapshots: list[str], info_path: str, clusters=(4, 2), buffers=(0.0, 0.05, 0.1),
          orders=("stable", "x")) -> str:
    """A Markdown table of the list's size for each snapshot, cluster size, order and buffer."""
    info = json.loads(Path(info_path).read_text())
    lines = ["| snapshot | cluster | order | buffer (re) | entries a fluid particle | lanes a pair |",
             "|---|---|---|---|---|---|"]
    for snapshot in snapshots:
        points, types = load_snapshot(snapshot)
        for cluster in clusters:
            for order in orders:
                for buffer in buffers:
                    size = list_size(points, types, info, cluster, buffer, order)
                    lines.append(f"| {Path(snapshot).name} | {cluster} | {order} | {buffer:g} | "
                                 f"{size.entries_per_fluid:.1f} | {size.lanes_per_pair:.2f} |")
    return "\n".join(lines)
