#!/usr/bin/env bash
# Runs the engine benchmarks and keeps their JSON under bench/results/ with the
# date, the commit and the machine, so figures can be tracked over time.
# Usage: bench/run.sh [extra Google Benchmark flags, e.g. --benchmark_filter=Step]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release --target regolith_bench
mkdir -p bench/results
stamp="$(date -u +%Y%m%dT%H%M%SZ)-$(git rev-parse --short HEAD 2>/dev/null || echo nogit)"
out="bench/results/${stamp}.json"
./build/release/bench/regolith_bench --benchmark_out="$out" --benchmark_out_format=json \
  --benchmark_min_time=1 "$@"
echo "bench: results in $out"
