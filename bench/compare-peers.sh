#!/usr/bin/env bash
# Side-by-side timing of regolith and LIGGGHTS 3.8 (Debian's `liggghts`,
# installed here if missing) on issue 7's peer cases (bench/columns.hpp,
# docs/benchmarks.md), on the same specimens, in one run, alternating engines.
#
#   bench/compare-peers.sh [ELEMENTS (default 30000)] [STEPS (default 10000)] [REPEATS (default 3)]
#
# Environment: BUILD_DIR (default build/release, built with the release preset;
# any other directory is built as it is configured), THREADS (default "1 2"),
# PHASES (default "settled flowing"), B2 (default 1: also time the clump column,
# regolith only; LIGGGHTS gets no B2 specimen, see docs/benchmarks.md).
#
# First it checks that the engines agree on the physics: the restitution of a
# head-on collision of two equal spheres, and the mean contact count of the B1
# bed after the timed settled run. Then one table: element-steps/s (median of
# the repeats), contacts per element, and the ratio regolith / LIGGGHTS. Every
# run is kept, one JSON line each, in bench/results/peers-STAMP.jsonl.
set -euo pipefail
cd "$(dirname "$0")/.."
elements="${1:-30000}"
steps="${2:-10000}"
repeats="${3:-3}"
build="${BUILD_DIR:-build/release}"
threads_list="${THREADS:-1 2}"
phases="${PHASES:-settled flowing}"
with_b2="${B2:-1}"

if ! command -v liggghts >/dev/null; then
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq liggghts
fi
if [ "$build" = build/release ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release --target regolith_peers >/dev/null
else
  cmake --build "$build" --target regolith_peers >/dev/null
fi
peers="$build/bench/regolith_peers"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

mkdir -p bench/results
stamp="$(date -u +%Y%m%dT%H%M%SZ)-$(git rev-parse --short HEAD 2>/dev/null || echo nogit)"
results="bench/results/peers-${stamp}.jsonl"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# --- LIGGGHTS inputs --------------------------------------------------------
material() {
  cat <<'EOF'
fix m1 all property/global kn peratomtypepair 1 10.0
fix m2 all property/global kt peratomtypepair 1 2.5
fix m3 all property/global gamman_abs peratomtypepair 1 1.0e-5
fix m4 all property/global gammat_abs peratomtypepair 1 0.5e-5
fix m5 all property/global coefficientFriction peratomtypepair 1 0.50952544949907
pair_style gran model hooke/stiffness tangential history absolute_damping on
pair_coeff * *
timestep 1.0e-6
EOF
}

liggghts_column_input() {  # data width skin steps phase
  cat <<EOF
atom_style granular
atom_modify map array
boundary m p m
newton off
communicate single vel yes
units si
read_data $1
neighbor $3 bin
neigh_modify delay 0
$(material)
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix floor all wall/gran model hooke/stiffness tangential history primitive type 1 zplane 0.0 absolute_damping on
fix back all wall/gran model hooke/stiffness tangential history primitive type 1 xplane 0.0 absolute_damping on
EOF
  [ "$5" = settled ] &&
    echo "fix gate all wall/gran model hooke/stiffness tangential history primitive type 1 xplane $2 absolute_damping on"
  cat <<EOF
fix integr all nve/sphere
compute cpa all contact/atom
compute cmean all reduce ave c_cpa
thermo_style custom step atoms ke c_cmean
thermo $4
thermo_modify lost error
run $4
EOF
}

liggghts_restitution_input() {  # the same two spheres as `regolith_peers restitution`
  cat <<EOF
atom_style granular
atom_modify map array
boundary m m m
newton off
communicate single vel yes
units si
region box block -2e-4 2e-4 -2e-4 2e-4 -2e-4 2e-4 units box
create_box 1 box
neighbor 1.0e-5 bin
$(material)
create_atoms 1 single -4.02e-5 0 0 units box
create_atoms 1 single 4.02e-5 0 0 units box
set atom * diameter 8.0e-5 density 2700
group a id 1
group b id 2
velocity a set 0.01 0 0 units box
velocity b set -0.01 0 0 units box
fix integr all nve/sphere
variable e equal (vx[2]-vx[1])/0.02
run 200
print "LIGGGHTS_RESTITUTION \${e}"
EOF
}

# Runs LIGGGHTS, prints a JSON line like regolith_peers run does.
liggghts_run() {  # input ranks kind phase
  local out
  if [ "$2" -eq 1 ]; then
    out="$(liggghts -in "$1" -log none -nocite 2>&1)"
  else
    out="$(mpirun -np "$2" liggghts -in "$1" -log none -nocite 2>&1)"
  fi
  python3 - "$2" "$3" "$4" <<EOF
import re, sys, json
out = """$out"""
m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out)
if not m:
    sys.exit("LIGGGHTS failed:\n" + out[-3000:])
loop, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
rows = re.findall(r"^\s*%d\s+%d\s+(\S+)\s+(\S+)\s*$" % (steps, atoms), out, re.M)
print(json.dumps({"engine": "liggghts", "kind": sys.argv[2], "phase": sys.argv[3], "elements": atoms,
                  "threads": procs, "steps": steps, "wall_s": loop, "element_steps_per_s": atoms * steps / loop,
                  "contacts_per_element": float(rows[-1][1]) if rows else None}))
EOF
}

# --- physics agreement first --------------------------------------------------
echo "== physics check 1: restitution of two equal spheres (d 0.08 mm) meeting head-on at 0.02 m/s"
"$peers" restitution | tee -a "$results"
liggghts_restitution_input >"$work/in.restitution"
lig_e="$(liggghts -in "$work/in.restitution" -log none -nocite 2>&1 | sed -n 's/^LIGGGHTS_RESTITUTION //p')"
echo "{\"engine\": \"liggghts\", \"restitution\": ${lig_e}}" | tee -a "$results"

echo "== specimens: B1 ${elements} spheres (settled once, cached in bench-cache/)"
spec="$("$peers" specimen --kind spheres --elements "$elements" --liggghts "$work/B1.data")"
echo "$spec"
width="$(python3 -c "import json,sys; print(json.loads(sys.argv[1])['width'])" "$spec")"
skin="$(python3 -c "import json,sys; print(json.loads(sys.argv[1])['skin'])" "$spec")"
if [ "$with_b2" = 1 ]; then "$peers" specimen --kind clumps10 --elements "$elements"; fi
for phase in $phases; do
  liggghts_column_input "$work/B1.data" "$width" "$skin" "$steps" "$phase" >"$work/in.B1-$phase"
done

# --- timing, alternating engines ------------------------------------------------
echo "== timing: ${steps} steps, ${repeats} repeats, threads/ranks: ${threads_list}; load average $(cut -d' ' -f1-3 /proc/loadavg)"
for rep in $(seq "$repeats"); do
  for threads in $threads_list; do
    for phase in $phases; do
      "$peers" run --kind spheres --elements "$elements" --phase "$phase" --steps "$steps" --threads "$threads" |
        tee -a "$results"
      liggghts_run "$work/in.B1-$phase" "$threads" spheres "$phase" | tee -a "$results"
    done
    if [ "$with_b2" = 1 ]; then
      "$peers" run --kind clumps10 --elements "$elements" --phase settled --steps "$steps" --threads "$threads" |
        tee -a "$results"
    fi
  done
done

echo "== results (medians of ${repeats}; every run in ${results}; load average now $(cut -d' ' -f1-3 /proc/loadavg))"
python3 bench/peers_table.py "$results"
