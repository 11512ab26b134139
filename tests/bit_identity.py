#!/usr/bin/env python3
"""Every variant's final-state checksum against the committed table (tests/checksums.tsv).

A restructuring of a variant must move no bit: each configuration this CPU runs (variant,
Highway target, threads 1 and 2, the default tuning) is run for the table's step count and
its checksum compared with the committed one. A configuration the CPU cannot run is listed,
not run. One it runs but the table lacks (a CPU kind the table has not met yet) is listed as
unrecorded and held to the one check that needs no table: its checksum is the same at every
thread count, as every variant's is; --strict makes it an error, --record adds it.

  tests/bit_identity.py --mps build/mps --steps 100            # check the 100-step rows
  tests/bit_identity.py --mps build/mps --steps 2000 --record  # add rows this CPU can fill

`make test-bits` runs the 100-step rows and the 2,000-step rows of the neighbour-list
variants (nlist_*) at their best target (a few minutes); `make test-bits STEPS=2000` every 2,000-step row (about half an
hour on 2 cores: aos_serial and aos_omp take five minutes a run).

Exit status: 0 all equal, 1 a checksum differs (or, with --strict, is missing), 2 bad use or a
run failed.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

TABLE = Path(__file__).with_name("checksums.tsv")
HEADER = "scene\tsteps\tvariant\ttarget\tthreads\tchecksum\tsource"


def load_table(path: Path) -> dict[tuple, tuple[str, str]]:
    rows: dict[tuple, tuple[str, str]] = {}
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.startswith("#") or line == HEADER:
            continue
        f = line.split("\t")
        if len(f) != 7:
            sys.exit(f"error: {path} line {n}: expected 7 tab-separated fields, found {len(f)}")
        rows[(f[0], int(f[1]), f[2], f[3], int(f[4]))] = (f[5], f[6])
    return rows


def save_table(path: Path, rows: dict[tuple, tuple[str, str]]) -> None:
    lines = [
        "# Final-state checksums (mps run --json) with each variant's default tuning; source: where",
        "# the value was first recorded (a CPU and the suite's commit). tests/bit_identity.py checks.",
        HEADER,
    ]
    for key in sorted(rows, key=lambda k: (k[0], k[1], k[2], k[3], k[4])):
        checksum, source = rows[key]
        lines.append("\t".join(str(x) for x in (*key, checksum, source)))
    tmp = path.with_suffix(".tmp")
    tmp.write_text("\n".join(lines) + "\n")
    os.replace(tmp, path)


def configurations(mps: str, variants: set[str] | None,
                   best_target_only: bool = False) -> tuple[list[tuple], list[str]]:
    """(variant, target, threads) this CPU runs, and a line for each variant it cannot."""
    listing = json.loads(subprocess.run([mps, "list", "--json"], check=True, capture_output=True,
                                        text=True).stdout)
    runnable, skipped = [], []
    for v in listing["variants"]:
        if variants is not None and v["name"] not in variants:
            continue
        if not v["available"]:
            skipped.append(f"{v['name']} ({v['reason']})")
            continue
        if "MPI" in v["parallelism"]:  # one rank is its inner variant's code: tests/mpi_ranks.sh
            continue
        targets = v.get("targets") or [v["isa"]]
        if best_target_only:
            targets = targets[:1]  # best first
        threads = [1] if v["parallelism"] == "serial" else [1, 2]
        runnable += [(v["name"], t, n) for t in targets for n in threads]
    return runnable, skipped


def run_checksums(mps: str, scene: str, steps: int, runnable: list[tuple],
                  highway: set[str]) -> dict[tuple, str]:
    """Each configuration's checksum. Runs of t threads go side by side, as many as the cores
    hold (cores // t), unbound (a final state does not depend on where its threads ran), so a
    table of short runs takes less wall time."""
    cores = os.cpu_count() or 1
    out: dict[tuple, str] = {}
    for threads in sorted({n for _, _, n in runnable}):
        mine = [c for c in runnable if c[2] == threads]
        side_by_side = max(1, cores // threads)
        with ThreadPoolExecutor(max_workers=side_by_side) as pool:
            done = pool.map(lambda c: run_checksum(mps, scene, steps, c[0], c[1], c[2],
                                                   c[0] in highway, side_by_side > 1), mine)
            out.update(zip(mine, done))
    return out


def run_checksum(mps: str, scene: str, steps: int, variant: str, target: str, threads: int,
                 highway: bool, unbound: bool = False) -> str:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "run.json"
        cmd = [mps, "run", "--scene", scene, "--steps", str(steps), "--variant", variant,
               "--threads", str(threads), "--json", str(out)]
        if highway:
            cmd += ["--isa", target]
        env = dict(os.environ, MPS_NO_PROGRESS="1")
        if unbound:  # several runs at once: each bound to the first core would share it
            env.update(OMP_PROC_BIND="false", OMP_PLACES="cores")
        done = subprocess.run(cmd, capture_output=True, text=True, env=env)
        if done.returncode != 0:
            sys.stderr.write(done.stdout + done.stderr)
            raise SystemExit(f"error: {' '.join(cmd)} exited {done.returncode}")
        value = json.loads(out.read_text())["checksum"]
        return value if isinstance(value, str) else f"{value:016x}"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mps", default="build/mps")
    ap.add_argument("--scene", default="dambreak_41352")
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--variants", help="comma-separated subset (default: every variant)")
    ap.add_argument("--table", type=Path, default=TABLE)
    ap.add_argument("--best-target-only", action="store_true",
                    help="Highway variants: only the best target this CPU runs")
    ap.add_argument("--record", action="store_true",
                    help="add the rows the table lacks (never replaces a committed row)")
    ap.add_argument("--source", default="", help="--record: where the rows come from")
    ap.add_argument("--strict", action="store_true",
                    help="a configuration the table lacks is an error, not only listed")
    args = ap.parse_args()
    if args.steps < 1:
        ap.error("--steps must be at least 1")
    rows = load_table(args.table) if args.table.exists() else {}
    wanted = set(args.variants.split(",")) if args.variants else None
    runnable, skipped = configurations(args.mps, wanted, args.best_target_only)
    listing = json.loads(subprocess.run([args.mps, "list", "--json"], check=True,
                                        capture_output=True, text=True).stdout)
    highway = {v["name"] for v in listing["variants"] if v.get("targets")}
    differs, recorded = 0, 0
    unrecorded: list[tuple[str, str, int]] = []
    checksums = run_checksums(args.mps, args.scene, args.steps, runnable, highway)
    for variant, target, threads in runnable:
        key = (args.scene, args.steps, variant, target, threads)
        label = f"{variant}@{target} threads {threads}, {args.steps} steps"
        got = checksums[(variant, target, threads)]
        if key in rows:
            want = rows[key][0]
            status = "ok" if got == want else "DIFFERS"
            differs += got != want
            print(f"{status:8} {label}: {got}" + ("" if got == want else f" (table: {want})"),
                  flush=True)
        elif args.record:
            rows[key] = (got, args.source or "recorded")
            recorded += 1
            print(f"recorded {label}: {got}", flush=True)
        else:
            unrecorded.append((variant, target, threads))
            print(f"{'MISSING' if args.strict else 'unrecorded'} {label}: {got} has no committed "
                  "checksum (run with --record)", flush=True)
    # Without a row, the thread counts of one configuration must still agree with each other.
    by_config: dict[tuple[str, str], set[str]] = {}
    for variant, target, threads in unrecorded:
        by_config.setdefault((variant, target), set()).add(checksums[(variant, target, threads)])
    disagree = 0
    for (variant, target), values in sorted(by_config.items()):
        if len(values) > 1:
            disagree += 1
            print(f"DIFFERS  {variant}@{target}: thread counts disagree ({', '.join(sorted(values))})",
                  flush=True)
    if recorded:
        save_table(args.table, rows)
    # Rows of this step count for configurations this CPU did not run.
    ran = {(v, t, n) for v, t, n in runnable}
    unrun = sorted({f"{k[2]}@{k[3]}" for k in rows
                    if k[0] == args.scene and k[1] == args.steps and (k[2], k[3], k[4]) not in ran
                    and (wanted is None or k[2] in wanted)})
    if skipped:
        print("not run on this CPU: " + "; ".join(skipped))
    if unrun:
        print("table rows not run here: " + ", ".join(unrun))
    compared = len(runnable) - len(unrecorded)
    print(f"{compared - differs} of {compared} configurations equal the table"
          + (f", {recorded} recorded" if recorded else "")
          + (f"; {len(unrecorded)} not in it (thread counts compared with each other: record them"
             " on this CPU with --record)" if unrecorded else ""))
    return 1 if differs or disagree or (args.strict and unrecorded) else 0


if __name__ == "__main__":
    sys.exit(main())
