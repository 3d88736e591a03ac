#!/usr/bin/env python3
"""docs/benchmark-scaling.png: element-steps/s against elements (B1 settled),
regolith and LIGGGHTS at 1 and 2 threads/ranks, medians of the runs in the
given JSON-lines files of bench/compare-peers.sh.
Usage: plot_scaling.py OUT.png RESULTS.jsonl..."""
import json
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out, files = sys.argv[1], sys.argv[2:]
runs = [json.loads(line) for f in files for line in open(f) if line.strip()]
runs = [r for r in runs if r.get("kind") == "spheres" and r.get("phase") == "settled" and "element_steps_per_s" in r]
series = {}
for r in runs:
    series.setdefault((r["engine"], r["threads"]), {}).setdefault(r["elements"], []).append(r["element_steps_per_s"])
fig, ax = plt.subplots(figsize=(8, 4))
for (engine, threads), pts in sorted(series.items()):
    n = sorted(pts)
    ax.plot(n, [statistics.median(pts[k]) for k in n], marker="o" if engine == "regolith" else "s",
            linestyle="-" if threads == 1 else "--", label=f"{engine}, {threads} {'thread' if engine == 'regolith' else 'rank'}{'s' if threads > 1 else ''}")
ax.set_xscale("log")
ax.set_xlabel("elements (B1 settled column)")
ax.set_ylabel("element-steps / s")
ax.set_title("B1 settled: throughput against size (2-core VM)")
ax.grid(True, which="both", alpha=0.3)
# Beside the axes, so that no point hides behind it.
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0))
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}")
