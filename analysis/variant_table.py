"""Side-by-side table of `mps run --json` records in a directory: ms per step per kernel."""
import json
import pathlib
import sys

KERNELS = ["bucket", "relocate", "viscosity", "update1", "collision", "pressure",
           "pressure_gradient", "update2"]


def load(directory):
    rows = []
    for path in sorted(pathlib.Path(directory).glob("*.json")):
        rec = json.loads(path.read_text())
        if "kernel_seconds" in rec:
            rows.append(rec)
    return rows


def table(rows):
    ref = next((r for r in rows if r["variant"] == "aos_serial"), None)
    head = ["variant/tuning/threads", "ms/step", "vs aos_serial"] + KERNELS
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in sorted(rows, key=lambda r: (r["threads"], r["wall_seconds"] / r["steps"])):
        per_step = 1e3 * r["wall_seconds"] / r["steps"]
        speedup = ref["wall_seconds"] / ref["steps"] / (r["wall_seconds"] / r["steps"]) if ref else float("nan")
        cells = [f'{r["variant"]}/{r["tuning"]}/{r["threads"]}', f"{per_step:.1f}", f"{speedup:.2f}x"]
        cells += [f'{1e3 * r["kernel_seconds"].get(k, 0.0) / r["steps"]:.2f}' for k in KERNELS]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(table(load(sys.argv[1])))
