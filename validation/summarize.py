"""Markdown tables of the collapse validation sweeps in validation-runs/ (what
docs/validation.md quotes): one table per sweep, one row per point, with the
slope angle by the paper's rule and by the line fit, the initial void ratio
(grain and clump volumes), time to rest, whether it came to rest, and wall time.

Usage: python3 validation/summarize.py [validation-runs]"""
import json
import os
import sys


def table(sweep_dir):
    with open(os.path.join(sweep_dir, "sweep.json")) as f:
        sweep = json.load(f)
    keys = sweep["varied"]
    lines = ["| " + " | ".join(keys) + " | rule (deg) | fit (deg) | e0 (grains) | e0 (clumps) | rest after (s) | at rest | elements | wall (s) |",
             "|" + "---|" * (len(keys) + 8)]
    for row in sweep["rows"]:
        with open(os.path.join(row["dir"], "RESULT.json")) as f:
            r = json.load(f)
        lines.append("| " + " | ".join(str(row[k]) for k in keys) +
                     " | %.1f | %.1f | %.3f | %.3f | %.3f | %s | %d | %.0f |" % (
                         r["slope_angle_deg"], r["slope_angle_fit_deg"], r["initial_void_ratio"],
                         r["initial_void_ratio_clumps"], r["time_to_rest_s"], "yes" if r["at_rest"] else "NO",
                         r["spheres_total"], r["wall_s"]))
    return "\n".join(lines)


def main(root):
    for name in sorted(os.listdir(root)):
        d = os.path.join(root, name)
        if os.path.isdir(d) and os.path.exists(os.path.join(d, "sweep.json")):
            print("### %s\n\n%s\n" % (name, table(d)))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "validation-runs")
