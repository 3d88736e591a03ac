#!/usr/bin/env bash
# Side-by-side timing of regolith and its peers on issue 7's cases
# (bench/columns.hpp, docs/benchmarks.md), on the same specimens, in one run,
# alternating engines: LIGGGHTS 3.8 (Debian's `liggghts`: nve/sphere on B1,
# fix multisphere on a B2 column of its own, see below) and LAMMPS (Debian's
# `lammps`: pair granular on B1, fix rigid/small on B2's clumps) and, if asked
# for, Yade 2023.02a (Debian's `yade`: B1 only, bench/yade_column.py, OpenMP
# threads). Peers missing here are installed from Debian.
#
#   bench/compare-peers.sh [ELEMENTS (default 30000)] [STEPS (default 10000)] [REPEATS (default 3)]
#
# Environment: BUILD_DIR (default build/release, built with the release preset;
# any other directory is built as it is configured), THREADS (default "1 2"),
# PHASES (default "settled flowing"), B2 (default 1: also time the clump column),
# PEERS (default "liggghts lammps"; add yade for Yade, about 20 minutes more
# per repeat at 30,000 spheres), YADE_STEPS (default STEPS: Yade's steps per
# run), SKIN (metres; default: regolith's own skin for the bed, 0.2 x the
# smallest radius; every engine runs with the same skin).
#
# First it checks that the engines agree on the physics: the restitution of a
# head-on collision of two equal spheres, and the mean contact count of each
# bed after its timed run. Then one table: element-steps/s (median of the
# repeats), contacts per element, and the ratio regolith / each peer. Every run
# is kept, one JSON line each, in bench/results/peers-STAMP.jsonl.
set -euo pipefail
cd "$(dirname "$0")/.."
elements="${1:-30000}"
steps="${2:-10000}"
repeats="${3:-3}"
build="${BUILD_DIR:-build/release}"
threads_list="${THREADS:-1 2}"
phases="${PHASES:-settled flowing}"
with_b2="${B2:-1}"
peer_list="${PEERS:-liggghts lammps}"
skin_args=()
[ -n "${SKIN:-}" ] && skin_args=(--skin "$SKIN")
has_peer() { [[ " $peer_list " == *" $1 "* ]]; }

sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
if has_peer liggghts && ! command -v liggghts >/dev/null; then
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq liggghts
fi
if has_peer lammps && ! command -v lmp >/dev/null; then
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq lammps
fi
if has_peer yade && ! command -v yade >/dev/null; then
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq yade
fi
yade_steps="${YADE_STEPS:-$steps}"
if [ "$build" = build/release ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release --target regolith_peers >/dev/null
else
  cmake --build "$build" --target regolith_peers >/dev/null
fi
peers="$build/bench/regolith_peers"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# One thread per rank for LAMMPS (its OpenMP styles are not used here).
export OMP_NUM_THREADS=1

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

# Gravity, the floor, the back wall and, settled, the gate at x = width.
liggghts_walls() {  # width phase
  cat <<EOF
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix floor all wall/gran model hooke/stiffness tangential history primitive type 1 zplane 0.0 absolute_damping on
fix back all wall/gran model hooke/stiffness tangential history primitive type 1 xplane 0.0 absolute_damping on
EOF
  [ "$2" = settled ] &&
    echo "fix gate all wall/gran model hooke/stiffness tangential history primitive type 1 xplane $1 absolute_damping on"
  return 0
}

# The mean contact count in the thermo line that peer_run reads, then the timed run.
liggghts_timed_run() {  # steps
  cat <<EOF
compute cpa all contact/atom
compute cmean all reduce ave c_cpa
thermo_style custom step atoms ke c_cmean
thermo $1
thermo_modify lost error
run $1
EOF
}

# Shrink-wrapped x and z: the flowing column runs out past the gate.
liggghts_column_header() {
  cat <<'EOF'
atom_style granular
atom_modify map array
boundary m p m
newton off
communicate single vel yes
units si
EOF
}

liggghts_column_input() {  # data width skin steps phase
  cat <<EOF
$(liggghts_column_header)
read_data $1
neighbor $3 bin
neigh_modify delay 0
$(material)
$(liggghts_walls "$2" "$5")
fix integr all nve/sphere
$(liggghts_timed_run "$4")
EOF
}

# B2 for LIGGGHTS: its multisphere fixes build clumps only by their own insertion
# (bench/liggghts_multisphere.hpp), so LIGGGHTS settles a column of the same ten
# clump shapes, in the same numbers and box, itself: inserted at random
# orientations, dropped at 0.3 m/s like regolith's and settled until 0.04 s after
# the top has landed, once, kept in bench-cache/ as a restart file.
liggghts_b2_header() {
  liggghts_column_header
  echo "processors * 1 1"
}

liggghts_b2_settle_input() {  # templates spec-json restart
  local width depth margin top steps xhi zhi
  read -r width depth margin top steps xhi zhi < <(python3 -c "
import json, math, sys
s = json.loads(sys.argv[1])
rb, w, d = s['bounding_radius'], s['width'], s['depth']
# Random insertion without overlaps fills about a quarter of the space with bounding spheres.
top = s['clumps'] * 4.0 / 3.0 * math.pi * rb**3 / (0.27 * w * d)
landing = (-0.3 + math.sqrt(0.09 + 2 * 9.81 * top)) / 9.81
print(w, d, 2 * rb, top, int(round((landing + 0.04) / 1e-6)), w + 2 * rb, top + 4 * rb)" "$2")
  liggghts_b2_header
  cat <<EOF
region box block -${margin} ${xhi} 0 ${depth} -${margin} ${zhi} units box
create_box 1 box
neighbor 3.0e-5 bin
neigh_modify delay 0
$(material)
$(liggghts_walls "$width" settled)
include $1
region ins block 0 ${width} 0 ${depth} 0 ${top} units box
fix ins all insert/pack seed \${insert_seed} distributiontemplate pdd insert_every once overlapcheck yes all_in yes vel constant 0 0 -0.3 particles_in_region $(field "$2" clumps) region ins
fix ms all multisphere
compute cpa all contact/atom
compute cmean all reduce ave c_cpa
thermo_style custom step atoms ke c_cmean
thermo 10000
run ${steps}
write_restart $3
EOF
}

liggghts_b2_input() {  # restart width skin steps phase
  liggghts_b2_header
  cat <<EOF
read_restart $1
neighbor $3 bin
neigh_modify delay 0
$(material)
$(liggghts_walls "$2" "$5")
fix ms all multisphere
reset_timestep 0
$(liggghts_timed_run "$4")
EOF
}

# The two spheres of `regolith_peers restitution` meeting head-on, for either peer.
two_spheres_meet() {
  cat <<'EOF'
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
EOF
}

liggghts_restitution_input() {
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
$(two_spheres_meet)
print "LIGGGHTS_RESTITUTION \${e}"
EOF
}

# --- LAMMPS inputs ------------------------------------------------------------
# The same law: a Hooke spring, a damping force proportional to the velocity
# with absolute coefficients (`damping velocity`: cn, and ct = 0.5 cn), the
# tangential spring and the Coulomb slider of Table 3.
lammps_law='hooke 10.0 1.0e-5 tangential linear_history 2.5 0.5 0.50952544949907 damping velocity'

lammps_column_input() {  # data width skin steps phase kind rigid-file ghost-cutoff
  local gate="$2"
  [ "$5" = flowing ] && gate=NULL
  cat <<EOF
atom_style sphere
atom_modify map array
boundary m p m
newton off
comm_modify vel yes cutoff $8
units si
EOF
  if [ "$6" = clumps10 ]; then
    cat <<EOF
fix mol all property/atom mol ghost yes
read_data $1 fix mol NULL Molecules
neigh_modify delay 0 exclude molecule/intra all
EOF
  else
    printf 'read_data %s\nneigh_modify delay 0\n' "$1"
  fi
  cat <<EOF
neighbor $3 bin
pair_style granular
pair_coeff * * ${lammps_law}
timestep 1.0e-6
fix floor all wall/gran granular ${lammps_law} zplane 0.0 NULL
fix sides all wall/gran granular ${lammps_law} xplane 0.0 ${gate}
EOF
  if [ "$6" = clumps10 ]; then
    # Gravity on each body's centre of mass (no torque); mass, centre and
    # inertia from regolith, not recomputed from the overlapping spheres.
    cat <<EOF
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0 disable
fix integr all rigid/small molecule infile $7 gravity gravi
compute energy all ke/rigid integr
EOF
  else
    cat <<EOF
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
compute energy all ke
EOF
  fi
  cat <<EOF
compute cpa all contact/atom
compute cmean all reduce ave c_cpa
thermo_style custom step atoms c_energy c_cmean
thermo_modify norm no lost error
thermo $4
run $4
EOF
}

lammps_restitution_input() {
  cat <<EOF
atom_style sphere
atom_modify map array
boundary m m m
newton off
comm_modify vel yes
units si
region box block -2e-4 2e-4 -2e-4 2e-4 -2e-4 2e-4 units box
create_box 1 box
neighbor 1.0e-5 bin
pair_style granular
pair_coeff * * ${lammps_law}
timestep 1.0e-6
$(two_spheres_meet)
print "LAMMPS_RESTITUTION \${e}"
EOF
}

# Runs a peer (liggghts or lammps), prints a JSON line like regolith_peers run does.
peer_run() {  # engine input ranks kind phase
  local out binary=liggghts
  [ "$1" = lammps ] && binary=lmp
  if [ "$3" -eq 1 ]; then
    out="$("$binary" -in "$2" -log none -nocite 2>&1)" || true
  else
    out="$(mpirun -np "$3" "$binary" -in "$2" -log none -nocite 2>&1)" || true
  fi
  # A failed run has no "Loop time": the check below then stops the script with its output's tail.
  python3 - "$1" "$3" "$4" "$5" <<EOF
import re, sys, json
out = """$out"""
m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out)
if not m:
    sys.exit(sys.argv[1] + " failed:\n" + out[-3000:])
loop, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
rows = re.findall(r"^\s*%d\s+%d\s+(\S+)\s+(\S+)\s*$" % (steps, atoms), out, re.M)
print(json.dumps({"engine": sys.argv[1], "kind": sys.argv[3], "phase": sys.argv[4], "elements": atoms,
                  "threads": procs, "steps": steps, "wall_s": loop, "element_steps_per_s": atoms * steps / loop,
                  "contacts_per_element": float(rows[-1][1]) if rows else None}))
EOF
}

# Yade's run (bench/yade_column.py) prints its JSON line last, after Yade's banner.
yade_run() {  # threads script-arguments...
  local out threads="$1"
  shift
  out="$(yade -n -j "$threads" -x bench/yade_column.py "$@" 2>&1)" || true
  grep '^{"engine": "yade"' <<<"$out" | tail -1 | grep . || { echo "yade failed:" >&2; tail -20 <<<"$out" >&2; exit 1; }
}

field() { python3 -c "import json,sys; print(json.loads(sys.argv[1])[sys.argv[2]])" "$1" "$2"; }

# --- physics agreement first --------------------------------------------------
echo "== physics check 1: restitution of two equal spheres (d 0.08 mm) meeting head-on at 0.02 m/s"
"$peers" restitution | tee -a "$results"
if has_peer liggghts; then
  liggghts_restitution_input >"$work/in.restitution"
  e="$(liggghts -in "$work/in.restitution" -log none -nocite 2>&1 | sed -n 's/^LIGGGHTS_RESTITUTION //p')"
  echo "{\"engine\": \"liggghts\", \"restitution\": ${e:-null}}" | tee -a "$results"
fi
if has_peer lammps; then
  lammps_restitution_input >"$work/in.restitution-lammps"
  e="$(lmp -in "$work/in.restitution-lammps" -log none -nocite 2>&1 | sed -n 's/^LAMMPS_RESTITUTION //p')"
  echo "{\"engine\": \"lammps\", \"restitution\": ${e:-null}}" | tee -a "$results"
fi
if has_peer yade; then yade_run 1 restitution | tee -a "$results"; fi

echo "== specimens: B1 ${elements} spheres (settled once, cached in bench-cache/)"
spec="$("$peers" specimen --kind spheres --elements "$elements" "${skin_args[@]}" --liggghts "$work/B1.data")"
echo "$spec"
width="$(field "$spec" width)"
skin="$(field "$spec" skin)"
# LAMMPS reads B1's LIGGGHTS data file as it is: atom_style sphere has the same columns.
for phase in $phases; do
  liggghts_column_input "$work/B1.data" "$width" "$skin" "$steps" "$phase" >"$work/in.B1-$phase"
  lammps_column_input "$work/B1.data" "$width" "$skin" "$steps" "$phase" spheres - \
    "$(python3 -c "print(4 * $skin)")" >"$work/in.lammps-B1-$phase"
done
if [ "$with_b2" = 1 ]; then
  echo "== specimens: B2 ${elements} elements in ten-sphere clumps"
  spec2="$("$peers" specimen --kind clumps10 --elements "$elements" "${skin_args[@]}" --lammps "$work/B2.data" --rigid "$work/B2.rigid" \
    --multisphere "$work/B2-multisphere")"
  echo "$spec2"
  if has_peer liggghts; then
    liggghts_b2_settle_input "$work/B2-multisphere/templates.in" "$spec2" "$work/B2.restart" >"$work/in.B2-settle"
    # The cache key: the settling input and the shapes, without the temporary directory's name.
    key="$(sed "s|$work|WORK|g" "$work/in.B2-settle" "$work/B2-multisphere/templates.in" \
      "$work"/B2-multisphere/template*.txt | sha1sum | cut -c1-12)"
    restart2="bench-cache/liggghts-B2-${elements}-${key}.restart"
    if [ ! -f "$restart2" ]; then
      echo "== LIGGGHTS settles its own B2 column once, at 2 ranks (cached in $restart2)"
      mpirun -np 2 liggghts -in "$work/in.B2-settle" -log "$work/log.B2-settle" -nocite >/dev/null 2>&1 ||
        { tail -20 "$work/log.B2-settle"; exit 1; }
      mkdir -p bench-cache
      cp "$work/log.B2-settle" "$restart2.log"
      mv "$work/B2.restart" "$restart2.tmp" && mv "$restart2.tmp" "$restart2"
    fi
    echo "LIGGGHTS's B2 column at the end of its settling (step, atoms, kinetic energy J, contacts per element):" \
      "$(grep -B1 '^Loop time' "$restart2.log" | head -1)"
    for phase in $phases; do
      liggghts_b2_input "$restart2" "$(field "$spec2" width)" "$(field "$spec2" skin)" "$steps" "$phase" \
        >"$work/in.B2-$phase"
    done
  fi
  # Ghost atoms must reach across a whole body and the pair cutoff beyond it.
  cutoff2="$(python3 -c "import json,sys; s=json.loads(sys.argv[1]); print(4 * s['bounding_radius'] + 2 * s['skin'])" \
    "$spec2")"
  for phase in $phases; do
    lammps_column_input "$work/B2.data" "$(field "$spec2" width)" "$(field "$spec2" skin)" "$steps" "$phase" \
      clumps10 "$work/B2.rigid" "$cutoff2" >"$work/in.lammps-B2-$phase"
  done
fi

# --- timing, alternating engines ------------------------------------------------
echo "== timing: ${steps} steps, ${repeats} repeats, threads/ranks: ${threads_list}; load average $(cut -d' ' -f1-3 /proc/loadavg)"
for rep in $(seq "$repeats"); do
  for threads in $threads_list; do
    for phase in $phases; do
      "$peers" run --kind spheres --elements "$elements" --phase "$phase" --steps "$steps" --threads "$threads" \
        "${skin_args[@]}" |
        tee -a "$results"
      if has_peer liggghts; then peer_run liggghts "$work/in.B1-$phase" "$threads" spheres "$phase" | tee -a "$results"; fi
      if has_peer lammps; then peer_run lammps "$work/in.lammps-B1-$phase" "$threads" spheres "$phase" | tee -a "$results"; fi
      if has_peer yade; then
        yade_run "$threads" "$work/B1.data" "$width" "$skin" "$yade_steps" "$phase" | tee -a "$results"
      fi
    done
    if [ "$with_b2" = 1 ]; then
      for phase in $phases; do
        "$peers" run --kind clumps10 --elements "$elements" --phase "$phase" --steps "$steps" --threads "$threads" \
          "${skin_args[@]}" |
          tee -a "$results"
        if has_peer liggghts; then peer_run liggghts "$work/in.B2-$phase" "$threads" clumps10 "$phase" | tee -a "$results"; fi
        if has_peer lammps; then
          peer_run lammps "$work/in.lammps-B2-$phase" "$threads" clumps10 "$phase" | tee -a "$results"
        fi
      done
    fi
  done
done

echo "== results (medians of ${repeats}; every run in ${results}; load average now $(cut -d' ' -f1-3 /proc/loadavg))"
python3 bench/peers_table.py "$results"
