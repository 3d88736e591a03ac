#!/usr/bin/env bash
# Cross-check of one collapse case (issue 5, Validation): regolith against
# LIGGGHTS 3.8 (Debian's `liggghts`), on the same spheres from the same initial
# placement, measured by the same slope rules.
#
#   validation/liggghts-collapse/run.sh [GRAINS (default 300)] [SEEDS (default "1")]
#
# For each seed:
#   1. regolith collapse --preset paper --set grains=GRAINS --set elements=1
#      --set seed=SEED --threads 1 (OUT/seed-SEED/regolith);
#   2. the python port of engine/heap_profile.cpp re-measures regolith's final
#      heap (final_state.csv + the fixed flags of the last snapshot) and must give
#      regolith's RESULT.json angles exactly, or the script stops;
#   3. snap_000000.h5 (the initial placement) becomes a LIGGGHTS data file and
#      an input script with the same walls, periodic y, Table 3 law (absolute
#      damping, tangential spring), time step and procedure: settle for regolith's
#      settle_time_s, fix the grains touching the floor, remove the gate, flow;
#      the heap is dumped at regolith's time_to_rest_s and again when LIGGGHTS
#      itself is at rest by regolith's criterion (or at max_time);
#   4. LIGGGHTS runs serially; its heap is measured by the same port.
# Then one table over all seeds (OUT/summary.md).
#
# Environment: REGOLITH (default build/release/apps/regolith; not rebuilt here,
# copied to OUT/regolith-bin first so that all seeds run one binary),
# OUT (default validation-runs/liggghts-collapse, git-ignored), EXTRA_SET (more
# "--set k=v" for regolith, e.g. "--set contact.friction_deg=20").
# Needs /usr/bin/python3 with python3-h5py and python3-numpy (Debian), installed
# here with apt-get if missing, as is liggghts.
set -euo pipefail
cd "$(dirname "$0")/../.."
grains="${1:-300}"
seeds="${2:-1}"
regolith="${REGOLITH:-build/release/apps/regolith}"
out="${OUT:-validation-runs/liggghts-collapse}"
extra_set="${EXTRA_SET:-}"
py=/usr/bin/python3
tools=validation/liggghts-collapse/collapse_tools.py

sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
need=()
command -v liggghts >/dev/null || need+=(liggghts)
"$py" -c "import h5py, numpy" 2>/dev/null || need+=(python3-h5py python3-numpy)
if [ "${#need[@]}" -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${need[@]}"
fi
[ -x "$regolith" ] || { echo "run.sh: no regolith binary at $regolith (build it with the release preset)" >&2; exit 1; }
export OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

now() { date +%s.%N; }
elapsed() { "$py" -c "import sys; print('%.2f' % (float(sys.argv[2]) - float(sys.argv[1])))" "$1" "$2"; }

mkdir -p "$out"
# The build tree is shared and may be rebuilt while this runs: every seed uses one
# copy of the binary, recorded in provenance.txt.
cp "$regolith" "$out/regolith-bin"
{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "git: $(git rev-parse --short HEAD 2>/dev/null || echo none)$(git diff --quiet 2>/dev/null || echo ' (working tree modified)')"
  echo "regolith binary: $regolith, sha256 $(sha256sum "$regolith" | cut -c1-16), modified $(date -u -r "$regolith" +%Y-%m-%dT%H:%M:%SZ)"
  echo "liggghts: $(dpkg-query -W -f='${Version}' liggghts 2>/dev/null)"
  echo "command: validation/liggghts-collapse/run.sh $grains \"$seeds\"${extra_set:+ (EXTRA_SET=$extra_set)}"
  echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
} >"$out/provenance.txt"
cat "$out/provenance.txt"

for seed in $seeds; do
  case_dir="$out/seed-$seed"
  rm -rf "$case_dir"
  mkdir -p "$case_dir"
  echo "== seed $seed: regolith collapse, $grains spheres, 1 thread"
  t0="$(now)"
  # shellcheck disable=SC2086
  "$out/regolith-bin" collapse --preset paper --set grains="$grains" --set elements=1 --set seed="$seed" $extra_set \
    --out "$case_dir/regolith" --threads 1 --quiet --no-plot >"$case_dir/regolith.log" 2>&1 ||
    { cat "$case_dir/regolith.log" >&2; exit 1; }
  t1="$(now)"
  "$py" "$tools" check "$case_dir/regolith"
  "$py" "$tools" liggghts-input "$case_dir/regolith" "$case_dir/liggghts"
  echo "== seed $seed: LIGGGHTS, serial"
  t2="$(now)"
  (cd "$case_dir/liggghts" && liggghts -in in.collapse -log log.liggghts -screen none -nocite) ||
    { tail -20 "$case_dir/liggghts/log.liggghts" >&2; exit 1; }
  t3="$(now)"
  grep -h '^REGOLITH_CHECK' "$case_dir/liggghts/log.liggghts" | sed 's/^/  /'
  echo "{\"regolith_process_s\": $(elapsed "$t0" "$t1"), \"liggghts_process_s\": $(elapsed "$t2" "$t3")}" \
    >"$case_dir/walls.json"
  "$py" "$tools" measure-liggghts "$case_dir/regolith" "$case_dir/liggghts" >/dev/null
done

echo "== results (load average now $(cut -d' ' -f1-3 /proc/loadavg))"
"$py" "$tools" summary "$out" | tee "$out/summary.md"
