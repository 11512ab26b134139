"""python -m analysis: report RESULTS_DIR | report --latest results/ | summary RESULTS_DIR |
compare OLD NEW | quotes --check|--write FILE_OR_DIR... | cluster-lanes --info INFO SNAPSHOT... |
model --mpi DIR DIR --threads DIR [--snapshots FRAME...] --out DIR"""
from __future__ import annotations

import argparse
import sys

from analysis import cluster_lanes, compare, model, quotes, report, stats
from analysis.results import ResultsError, latest, load


def main(argv=None) -> int:
    """0 done (compare: no change beyond the noise; quotes: every quote holds), 1 compare
    --fail-on-change found a change or quotes --check a quote that does not hold,
    2 a results directory that cannot be analysed (one line on stderr: the file, the line, why)."""
    parser = argparse.ArgumentParser(prog="python -m analysis", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    rep = sub.add_parser("report", help="figures/*.png and REPORT.md into a results directory")
    rep.add_argument("directory", help="a results directory, or with --latest the folder holding them")
    rep.add_argument("--latest", action="store_true", help="use the newest results directory under DIRECTORY")
    summ = sub.add_parser("summary",
                          help="the full runs' medians, min, CV and speed-ups, noisy ones flagged")
    summ.add_argument("directory", help="a results directory")
    cmp = sub.add_parser("compare", help="ratio of medians per matching configuration")
    cmp.add_argument("old")
    cmp.add_argument("new")
    cmp.add_argument("--fail-on-change", action="store_true",
                     help="exit 1 when a change exceeds the noise (for regression gates)")
    quo = sub.add_parser("quotes", help="check or rewrite the numbers Markdown quotes from results")
    mode = quo.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true",
                      help="exit 1 naming each drifted or unverifiable quote")
    mode.add_argument("--write", action="store_true",
                      help="recompute every quote and table in place")
    quo.add_argument("paths", nargs="+", help="Markdown files, or folders searched for *.md")
    lanes = sub.add_parser("cluster-lanes",
                           help="a cluster-pair list's lanes for each pair within re, on snapshots")
    lanes.add_argument("--info", required=True, help="the scene's `mps info --json` output")
    lanes.add_argument("snapshots", nargs="+", help=".vtu frames (mps run --output)")
    mod = sub.add_parser("model", help="the MPI and threads scaling model from measured records")
    mod.add_argument("--mpi", nargs=2, required=True, metavar="DIR",
                     help="results directories of mps bench --ranks: dambreak_41352 and a _fine scene")
    mod.add_argument("--threads", required=True, metavar="DIR",
                     help="a results directory with nlist_hwy/affinity at 1 and 2 threads")
    mod.add_argument("--snapshots", nargs="+", metavar="FRAME",
                     help=".vtu frames of a dambreak_41352 run (mps run --output); without them, "
                          "OUT's distribution.json is used again")
    mod.add_argument("--latency", type=float, default=model.NETWORK["latency_seconds"],
                     help="network latency in seconds (default %(default)g)")
    mod.add_argument("--bandwidth", type=float, default=model.NETWORK["bandwidth_bytes_per_second"],
                     help="network bandwidth in bytes a second (default %(default)g)")
    mod.add_argument("--out", required=True, help="the model's directory (under results/)")
    args = parser.parse_args(argv)
    try:
        if args.command == "report":
            directory = latest(args.directory) if args.latest else args.directory
            path = report.report(load(directory))
            print(f"wrote {path} and {path.parent / 'figures'}/*.png")
            return 0
        if args.command == "quotes":
            return quotes.run(args.paths, write=args.write)
        if args.command == "cluster-lanes":
            print(cluster_lanes.table(args.snapshots, args.info))
            return 0
        if args.command == "model":
            out = model.build(args.mpi, args.threads, args.snapshots, args.out,
                              {"latency_seconds": args.latency, "bandwidth_bytes_per_second": args.bandwidth})
            print(f"wrote {out / 'MODEL.md'}, {out / 'model.json'} and {out / 'figures'}/*.png")
            return 0
        if args.command == "summary":
            print("\n".join(stats.run_summary_lines(stats.run_summary(load(args.directory)))))
            return 0
        flagged = compare.run(load(args.old), load(args.new))
        return 1 if flagged and args.fail_on_change else 0
    except ResultsError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into head and the like
        return 0
    except OSError as e:  # writing the figures or REPORT.md (a read-only directory, a full disk)
        print(f"error: {e.filename or ''}: {e.strerror or e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
