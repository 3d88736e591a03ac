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
print("| benchmark | bed | elements | threads | time per call | throughput | candidate pairs | contacts per element |")
print("|---|---|---|---|---|---|---|---|")
for b in d["benchmarks"]:
    name, bed, tiles, threads = b["name"].split("/")[:4]
    kind = name.replace("BM_", "")
    unit = {"ContactKernel": "pairs/s", "NeighborBuild": "elements/s", "Step": "element-steps/s"}[kind]
    per_call = "10 steps" if kind == "Step" else "1 pass"
    print(f"| {kind} | {bed} | {int(b['elements']):,} | {threads.split(':')[1]} | "
          f"{b['real_time']:.3g} {b['time_unit']} ({per_call}) | {b['items_per_second']:.3g} {unit} | "
          f"{int(b['pairs']):,} | {b['touching_per_element']:.2f} |")
