#!/usr/bin/env bash
# Element-steps/s against elements (3k, 30k, 300k) for B1 settled, regolith and
# its peers (LIGGGHTS, LAMMPS) at 1 and 2 threads/ranks, through bench/compare-peers.sh (same
# specimens, alternating engines), then the plot docs/benchmark-scaling.png.
# Steps per size: about 6e7 element-steps per run (STEPS_BUDGET).
# Usage: bench/scaling.sh [REPEATS (default 1)]   (BUILD_DIR as for compare-peers.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats="${1:-1}"
budget="${STEPS_BUDGET:-60000000}"
files=()
for n in 3000 30000 300000; do
  PHASES=settled B2=0 bench/compare-peers.sh "$n" "$((budget / n))" "$repeats"
  files+=("$(ls -t bench/results/peers-*.jsonl | head -1)")
done
/usr/bin/python3 bench/plot_scaling.py docs/benchmark-scaling.png "${files[@]}"
