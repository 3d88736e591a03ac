#!/usr/bin/env python3
"""Markdown table of a Google Benchmark JSON written by bench/run.sh (the
newest in bench/results/ unless a file is given), for docs/benchmarks.md."""
import glob
import json
import sys

path = sys.argv[1] if len(sys.argv) > 1 else sorted(glob.glob("bench/results/*.json"))[-1]
d = json.load(open(path))
c = d["context"]
print(f"Results file `{path}`: {c.get('num_cpus')} CPUs at {c.get('mhz_per_cpu')} MHz, "
      f"load average at start {', '.join(f'{x:.2f}' for x in c.get('load_avg', []))}, {c.get('date')}.\n")
print("| benchmark | case | elements | threads | time per call | throughput | candidate pairs | contacts per element |")
print("|---|---|---|---|---|---|---|---|")
units = {"ContactKernel": "pairs/s", "NeighborBuild": "elements/s", "Step": "element-steps/s",
         "ColumnStep": "element-steps/s", "Reduction": "elements/s", "Integration": "elements/s"}
for b in d["benchmarks"]:
    parts = b["name"].split("/")
    kind = parts[0].replace("BM_", "")
    args = dict(p.split(":", 1) for p in parts[1:] if ":" in p)
    if "kind" in args:  # the peer columns: kind 0 = B1, 1 = B2; phase 0 settled, 1 flowing
        case = ("B1" if args["kind"] == "0" else "B2") + (" settled" if args.get("phase") == "0" else " flowing")
    else:
        case = parts[1]
    per_call = "10 steps" if kind in ("Step", "ColumnStep") else "1 pass"
    print(f"| {kind} | {case} | {int(b['elements']):,} | {args.get('threads', '?')} | "
          f"{b['real_time']:.3g} {b['time_unit']} ({per_call}) | {b['items_per_second']:.3g} {units.get(kind, '/s')} | "
          f"{int(b['pairs']):,} | {b['touching_per_element']:.2f} |")
