#!/usr/bin/python3
"""Helpers of validation/liggghts-collapse/run.sh: the same collapse case in
regolith and in LIGGGHTS 3.8, measured by one slope rule.

  collapse_tools.py check REG_DIR
      Re-measures regolith's final heap (final_state.csv + the fixed flags of the
      last snapshot) with the Python port of engine/heap_profile.cpp below and
      compares with REG_DIR/RESULT.json; exits 1 on any difference.
  collapse_tools.py liggghts-input REG_DIR LIG_DIR
      Writes LIG_DIR/collapse.data (regolith's initial placement, snap_000000.h5)
      and LIG_DIR/in.collapse (walls, law, settle/fix/gate/flow of that run).
  collapse_tools.py measure-liggghts REG_DIR LIG_DIR
      Measures LIGGGHTS' dumps the same way; writes LIG_DIR/RESULT-liggghts.json.
  collapse_tools.py summary OUT_DIR
      Prints one table over the cases OUT_DIR/seed-*/{regolith,liggghts} (and
      their walls.json) that run.sh ran.

Run with Debian's /usr/bin/python3 (python3-h5py, python3-numpy)."""
import csv
import glob
import json
import math
import os
import re
import sys

import h5py
import numpy as np

# --- a faithful port of engine/heap_profile.cpp ------------------------------


def surface_profile(position, radius, fixed, bin_width):
    """surface_profile(): highest top of a free element per bin along x (base
    when none), highest top of a fixed element (else 0), trailing bins with
    nothing free dropped. position: sequence of (x, y, z)."""
    surface, base = [], []
    for (x, _, z), r, f in zip(position, radius, fixed):
        if x < 0.0:
            continue
        k = int(x / bin_width)  # static_cast<size_t> truncates, x >= 0
        if k >= len(surface):
            surface.extend([0.0] * (k + 1 - len(surface)))
            base.extend([0.0] * (k + 1 - len(base)))
        top = z + r
        if f:
            base[k] = max(base[k], top)
        else:
            surface[k] = max(surface[k], top)
    surface = [max(s, b) for s, b in zip(surface, base)]
    while surface and surface[-1] <= base[-1]:
        surface.pop()
        base.pop()
    return {"bin": bin_width, "surface": surface, "base": base}


def x_centre(p, k):
    return (float(k) + 0.5) * p["bin"]


def measure_slope(p, d):
    """measure_slope(): crest = last bin within d of the highest surface, toe =
    first bin past it whose surface is within d of its base; the paper's rule
    through crest and toe, and a least-squares line through bins crest..toe."""
    m = {"angle_rule_deg": 0.0, "angle_fit_deg": 0.0, "x_top": 0.0, "z_top": 0.0, "x_toe": 0.0, "z_toe": 0.0,
         "fit_slope": 0.0, "fit_intercept": 0.0, "fit_points": 0}
    s, b = p["surface"], p["base"]
    if not s:
        return m
    z_max = max(s)
    top = 0
    for k in range(len(s)):
        if s[k] >= z_max - d:
            top = k
    toe = len(s) - 1
    for k in range(top + 1, len(s)):
        if s[k] - b[k] <= d:
            toe = k
            break
    m["x_top"], m["z_top"] = x_centre(p, top), s[top]
    m["x_toe"], m["z_toe"] = x_centre(p, toe), s[toe]
    deg = 180.0 / math.pi
    m["angle_rule_deg"] = math.atan2(m["z_top"] - m["z_toe"], m["x_toe"] - m["x_top"]) * deg if toe > top else 0.0
    sx = sz = sxx = sxz = 0.0
    for k in range(top, toe + 1):
        x, z = x_centre(p, k), s[k]
        sx += x
        sz += z
        sxx += x * x
        sxz += x * z
        m["fit_points"] += 1
    n = float(m["fit_points"])
    denom = n * sxx - sx * sx
    if m["fit_points"] >= 3 and denom > 0.0:
        m["fit_slope"] = (n * sxz - sx * sz) / denom
        m["fit_intercept"] = (sz - m["fit_slope"] * sx) / n
        m["angle_fit_deg"] = -math.atan(m["fit_slope"]) * deg
    else:
        m["angle_fit_deg"] = m["angle_rule_deg"]
    return m


def mean_surface_height(p, width):
    total, n = 0.0, 0
    for k in range(len(p["surface"])):
        if x_centre(p, k) >= width:
            break
        total += p["surface"][k]
        n += 1
    return total / n if n else 0.0


# --- regolith's run directory --------------------------------------------------


def load_result(reg_dir):
    with open(os.path.join(reg_dir, "RESULT.json")) as f:
        return json.load(f)


def measure_params(result):
    """Bin and grain diameter as CollapseRun::run uses them."""
    d = result["specimen"]["mean_grain_diameter_m"]
    b = result["parameters"]["output.profile_bin"]
    return (b if b > 0.0 else d), d


def read_snapshot(path):
    with h5py.File(path, "r") as h:
        return {k: h[k][()] for k in ("position", "radius", "fixed", "velocity", "clump")} | {
            "time": float(h.attrs["time"])}


def snapshot_files(reg_dir):
    return sorted(glob.glob(os.path.join(reg_dir, "snapshots", "snap_*.h5")))


def read_state_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    rows.sort(key=lambda r: int(r["id"]))
    pos = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows]
    rad = [float(r["radius"]) for r in rows]
    return pos, rad


def cmd_check(reg_dir):
    result = load_result(reg_dir)
    bin_width, d = measure_params(result)
    pos, rad = read_state_csv(os.path.join(reg_dir, "final_state.csv"))
    last = read_snapshot(snapshot_files(reg_dir)[-1])  # written after the run ended: carries the fixed flags
    if len(last["radius"]) != len(rad) or np.max(np.abs(last["position"] - np.array(pos))) > 1e-12:
        sys.exit("check: the last snapshot is not the final state of final_state.csv")
    fixed = [int(f) for f in last["fixed"]]
    m = measure_slope(surface_profile(pos, rad, fixed, bin_width), d)
    pairs = [("slope_angle_deg", m["angle_rule_deg"], result["slope_angle_deg"]),
             ("slope_angle_fit_deg", m["angle_fit_deg"], result["slope_angle_fit_deg"]),
             ("crest x_m", m["x_top"], result["crest"]["x_m"]), ("crest z_m", m["z_top"], result["crest"]["z_m"]),
             ("toe x_m", m["x_toe"], result["toe"]["x_m"]), ("toe z_m", m["z_toe"], result["toe"]["z_m"]),
             ("fit points", m["fit_points"], result["fit"]["points"])]
    worst = 0.0
    print("python port of heap_profile.cpp on %s/final_state.csv + fixed flags of %s (%d fixed):" % (
        reg_dir, os.path.basename(snapshot_files(reg_dir)[-1]), sum(fixed)))
    for name, mine, theirs in pairs:
        diff = abs(mine - theirs)
        worst = max(worst, diff / max(abs(theirs), 1e-300))
        print("  %-20s python %.15g   RESULT.json %.15g   |diff| %.3g" % (name, mine, theirs, diff))
    if worst > 1e-12:
        sys.exit("check FAILED: the python port disagrees with regolith's RESULT.json")
    print("  check passed: identical to regolith's own measurement (relative difference <= 1e-12)")


# --- LIGGGHTS input --------------------------------------------------------------


def cmd_liggghts_input(reg_dir, lig_dir):
    result = load_result(reg_dir)
    p, sp = result["parameters"], result["specimen"]
    first = read_snapshot(snapshot_files(reg_dir)[0])
    if first["time"] != 0.0 or any(first["fixed"]):
        sys.exit("snap_000000.h5 is not the initial placement")
    if len(first["radius"]) != result["grains"] or result["spheres_total"] != result["grains"]:
        sys.exit("this cross-check is for spheres (elements = 1, no floor layer)")
    if p["floor.kind"] != "column":
        sys.exit("this cross-check is for floor.kind = column")
    x, r = first["position"], first["radius"]
    width, depth, density = sp["width_m"], sp["depth_m"], p["density"]
    rmax = float(np.max(r))
    os.makedirs(lig_dir, exist_ok=True)
    with open(os.path.join(lig_dir, "collapse.data"), "w") as f:
        f.write("LIGGGHTS data file: regolith collapse initial placement (%s), %d spheres\n\n" % (
            os.path.join(reg_dir, "snapshots/snap_000000.h5"), len(r)))
        f.write("%d atoms\n1 atom types\n\n" % len(r))
        f.write("%.17g %.17g xlo xhi\n" % (-2.0 * rmax, width + 2.0 * rmax))
        f.write("%.17g %.17g ylo yhi\n" % (0.0, depth))
        f.write("%.17g %.17g zlo zhi\n\nAtoms\n\n" % (-2.0 * rmax, float(np.max(x[:, 2])) + 2.0 * rmax))
        for i in range(len(r)):
            y = x[i, 1] - depth * math.floor(x[i, 1] / depth)
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (i + 1, 2.0 * r[i], density, x[i, 0], y, x[i, 2]))

    dt = p["time_step"]
    chunk = max(1, int(round(0.5e-3 / dt)))  # CollapseRun's check interval, in steps
    settle_steps = int(round(result["settle_time_s"] / dt))
    flow_steps = int(round(result["time_to_rest_s"] / dt))
    min_steps = int(round(p["rest.min_time"] / dt))
    max_steps = int(round(p["max_time"] / dt))
    if settle_steps % chunk or flow_steps % chunk:
        sys.exit("settle/flow times are not whole check intervals")
    mu = math.tan(math.radians(p["contact.friction_deg"]))
    cn = sp["effective_cn_kg_per_s"]
    g = p["gravity"]
    floor_length = 4.0 * width if p["floor.length"] <= 0.0 else p["floor.length"] * p["size_scale"]
    # The rest criterion's reference, sum over grains of m g d (CollapseSpecimen::energy_scale).
    mass = density * 4.0 / 3.0 * math.pi * r ** 3
    energy_scale = float(np.sum(mass * max(g, 1e-3) * 2.0 * r))
    skin = 0.25 * sp["mean_grain_diameter_m"]
    wall = "wall/gran model hooke/stiffness tangential history primitive type 1"
    fmt = "%d " + " ".join(["%.17g"] * 10)
    dump_cols = "id x y z radius vx vy vz omegax omegay omegaz"

    def dump(name, group="all"):
        return 'write_dump %s custom %s %s modify format "%s"' % (group, name, dump_cols if group == "all" else "id",
                                                                   fmt if group == "all" else "%d")

    text = f"""# regolith collapse case {reg_dir} in LIGGGHTS 3.8 (generated by collapse_tools.py; do not edit)
# Same spheres and placement (snap_000000.h5), walls (floor z=0, back wall x=0,
# gate x={width:.9g} m), periodic y (depth {depth:.9g} m), Table 3 law with absolute
# damping and a tangential spring, time step, and procedure: settle for regolith's
# settle_time_s, fix the grains touching the floor (z < 1.05 r, as CollapseRun),
# remove the gate, flow in {chunk}-step chunks freezing grains past floor.length
# (x > {floor_length:.9g} m, as CollapseRun::freeze_escaped); dump at regolith's
# time_to_rest_s and when LIGGGHTS is at rest by regolith's criterion (KE ratio,
# at least rest.min_time after the gate); stop when both are done or at max_time.
atom_style granular
atom_modify map array
boundary m p m
newton off
communicate single vel yes
units si
read_data collapse.data
neighbor {skin:.9g} bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 {p["contact.kn"]!r}
fix m2 all property/global kt peratomtypepair 1 {p["contact.kt"]!r}
fix m3 all property/global gamman_abs peratomtypepair 1 {cn!r}
fix m4 all property/global gammat_abs peratomtypepair 1 {p["contact.ct"]!r}
fix m5 all property/global coefficientFriction peratomtypepair 1 {mu!r}
pair_style gran model hooke/stiffness tangential history absolute_damping on
pair_coeff * *
timestep {dt!r}
fix gravi all gravity {g!r} vector 0.0 0.0 -1.0
fix floor all {wall} zplane 0.0 absolute_damping on
fix back all {wall} xplane 0.0 absolute_damping on
fix gate all {wall} xplane {width!r} absolute_damping on
fix integr all nve/sphere
compute cke all ke
compute crke all erotate/sphere
thermo_style custom step atoms c_cke c_crke
thermo {chunk}
thermo_modify lost error
variable ratio equal (c_cke+c_crke)/{energy_scale!r}

# --- settle for regolith's settle time
run {settle_steps}
variable stepnow equal step
print "REGOLITH_CHECK settled step ${{stepnow}} ratio ${{ratio}}"
{dump("settled.dump")}

# --- fix the grains touching the floor, remove the gate
variable onfloor atom "z < 1.05*(mass*3.0/(4.0*PI*{density!r}))^(1.0/3.0)"
group base variable onfloor
group mobile subtract all base
unfix integr
velocity base set 0.0 0.0 0.0
set group base omegax 0.0 omegay 0.0 omegaz 0.0
# the base is in no integrator from here on: it stays where it settled, v = omega = 0
fix integr mobile nve/sphere
unfix gate
{dump("base.ids", "base")}
region far block {floor_length!r} INF INF INF INF INF units box
group esc region far
fix frz esc freeze
variable nesc equal count(esc)
variable gate_step equal {settle_steps}
variable since equal step-v_gate_step
variable rested equal 0
# a full setup once, so the new integrator and fixes are in place (the chunks skip it)
run 0

label flow
run {chunk} pre no post no
# freeze the grains that rolled past floor.length, then (if any did) re-evaluate
# the kinetic energy without them, as CollapseRun does
variable nprev string ${{nesc}}
group esc region far
velocity esc set 0.0 0.0 0.0
set group esc omegax 0.0 omegay 0.0 omegaz 0.0
if "${{nesc}} > ${{nprev}}" then "run 0 post no"
if "${{since}} == {flow_steps}" then &
  "print 'REGOLITH_CHECK same_time step ${{stepnow}} ratio ${{ratio}}'" &
  '{dump("same_time.dump")}' &
  '{dump("same_time_esc.ids", "esc")}'
if "${{rested}} == 0 && ${{since}} >= {min_steps} && ${{ratio}} < {p["rest.kinetic_energy"]!r}" then &
  "print 'REGOLITH_CHECK at_rest step ${{stepnow}} ratio ${{ratio}}'" &
  '{dump("rest.dump")}' &
  '{dump("rest_esc.ids", "esc")}' &
  "variable rested equal 1"
if "${{rested}} == 1 && ${{since}} >= {flow_steps}" then "jump SELF finish"
if "${{since}} >= {max_steps}" then &
  "print 'REGOLITH_CHECK max_time step ${{stepnow}} ratio ${{ratio}}'" "jump SELF finish"
jump SELF flow

label finish
{dump("final.dump")}
{dump("final_esc.ids", "esc")}
print "REGOLITH_CHECK done"
"""
    with open(os.path.join(lig_dir, "in.collapse"), "w") as f:
        f.write(text)
    with open(os.path.join(lig_dir, "case.json"), "w") as f:
        json.dump({"regolith_dir": reg_dir, "settle_steps": settle_steps, "flow_steps": flow_steps,
                   "chunk": chunk, "energy_scale_J": energy_scale, "floor_length_m": floor_length, "skin_m": skin,
                   "friction": mu, "cn": cn}, f, indent=2)
    print("wrote %s/collapse.data (%d spheres) and %s/in.collapse: settle %d steps, flow %d steps (then to rest)" % (
        lig_dir, len(r), lig_dir, settle_steps, flow_steps))


# --- LIGGGHTS output ---------------------------------------------------------------


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    i = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS")))
    cols = lines[i].split()[2:]
    rows = [l.split() for l in lines[i + 1:] if l.strip()]
    data = {c: [float(r[k]) for r in rows] for k, c in enumerate(cols)}
    data["id"] = [int(v) for v in data["id"]]
    return data


def read_ids(path):
    return set(read_dump(path)["id"]) if os.path.exists(path) else set()


def measure_dump(path, fixed_ids, bin_width, d):
    s = read_dump(path)
    pos = list(zip(s["x"], s["y"], s["z"]))
    fixed = [1 if i in fixed_ids else 0 for i in s["id"]]
    m = measure_slope(surface_profile(pos, s["radius"], fixed, bin_width), d)
    return m, s


def cmd_measure_liggghts(reg_dir, lig_dir):
    result = load_result(reg_dir)
    bin_width, d = measure_params(result)
    sp = result["specimen"]
    with open(os.path.join(lig_dir, "log.liggghts")) as f:
        log = f.read()
    checks = {m.group(1): (int(m.group(2)), float(m.group(3)))
              for m in re.finditer(r"^REGOLITH_CHECK (\w+) step (\d+) ratio (\S+)", log, re.M)}
    loop_s = sum(float(v) for v in re.findall(r"^Loop time of (\S+) on 1 procs", log, re.M))
    case = json.load(open(os.path.join(lig_dir, "case.json")))
    dt = result["parameters"]["time_step"]
    base = read_ids(os.path.join(lig_dir, "base.ids"))

    # Settled column: void ratio as CollapseRun::open_gate (profile before fixing, over [0, width)).
    settled = read_dump(os.path.join(lig_dir, "settled.dump"))
    prof0 = surface_profile(list(zip(settled["x"], settled["y"], settled["z"])), settled["radius"],
                            [0] * len(settled["id"]), bin_width)
    h0 = mean_surface_height(prof0, sp["width_m"])
    solid = sum(4.0 / 3.0 * math.pi * r ** 3 for r in settled["radius"])
    void_ratio = sp["width_m"] * sp["depth_m"] * h0 / solid - 1.0

    out = {"engine": "LIGGGHTS 3.8.0 (Debian), serial", "fixed_grains": len(base),
           "settle_time_s": case["settle_steps"] * dt, "settled_height_m": h0, "initial_void_ratio": void_ratio,
           "settled_kinetic_ratio": checks["settled"][1], "liggghts_loop_time_s": loop_s}
    rested = os.path.exists(os.path.join(lig_dir, "rest.dump"))
    for tag, dump, esc, key in (("same_time", "same_time.dump", "same_time_esc.ids", "same_time"),
                                ("final", "rest.dump" if rested else "final.dump",
                                 "rest_esc.ids" if rested else "final_esc.ids", "at_rest" if rested else "max_time")):
        esc_ids = read_ids(os.path.join(lig_dir, esc))
        m, s = measure_dump(os.path.join(lig_dir, dump), base | esc_ids, bin_width, d)
        if key not in checks:
            sys.exit("%s: LIGGGHTS wrote no %s state" % (lig_dir, key))
        step, ratio = checks[key]
        out[tag] = {"slope_angle_deg": m["angle_rule_deg"], "slope_angle_fit_deg": m["angle_fit_deg"],
                    "crest": {"x_m": m["x_top"], "z_m": m["z_top"]}, "toe": {"x_m": m["x_toe"], "z_m": m["z_toe"]},
                    "fit_points": m["fit_points"], "time_since_gate_s": (step - case["settle_steps"]) * dt,
                    "kinetic_ratio": ratio, "escaped_grains": len(esc_ids), "max_x_m": max(s["x"])}
    out["final"]["at_rest"] = rested
    with open(os.path.join(lig_dir, "RESULT-liggghts.json"), "w") as f:
        json.dump(out, f, indent=2)
    print(json.dumps(out, indent=2))


def profile_difference(reg_dir, lig_dir):
    """Mean and largest |surface difference| (m) over the bins both final heaps have."""
    rested = os.path.exists(os.path.join(lig_dir, "rest.dump"))
    dump, esc = ("rest.dump", "rest_esc.ids") if rested else ("final.dump", "final_esc.ids")
    result = load_result(reg_dir)
    bin_width, _ = measure_params(result)
    pos, rad = read_state_csv(os.path.join(reg_dir, "final_state.csv"))
    p1 = surface_profile(pos, rad, read_snapshot(snapshot_files(reg_dir)[-1])["fixed"], bin_width)
    fixed_ids = read_ids(os.path.join(lig_dir, "base.ids")) | read_ids(os.path.join(lig_dir, esc))
    s = read_dump(os.path.join(lig_dir, dump))
    p2 = surface_profile(list(zip(s["x"], s["y"], s["z"])), s["radius"], [i in fixed_ids for i in s["id"]], bin_width)
    n = min(len(p1["surface"]), len(p2["surface"]))
    diffs = [abs(p1["surface"][k] - p2["surface"][k]) for k in range(n)]
    return sum(diffs) / n, max(diffs), len(p1["surface"]) * bin_width, len(p2["surface"]) * bin_width


def cmd_summary(out_dir):
    """One table over every OUT_DIR/seed-*/ case run.sh ran."""
    cases = sorted(glob.glob(os.path.join(out_dir, "seed-*")), key=lambda c: int(c.rsplit("-", 1)[1]))
    rows, stats = [], {"regolith": [], "liggghts_same": [], "liggghts_rest": []}
    for c in cases:
        reg, lig = os.path.join(c, "regolith"), os.path.join(c, "liggghts")
        if not os.path.exists(os.path.join(lig, "RESULT-liggghts.json")):
            continue
        r = load_result(reg)
        lg = json.load(open(os.path.join(lig, "RESULT-liggghts.json")))
        walls = json.load(open(os.path.join(c, "walls.json")))
        seed = int(r["parameters"]["seed"])
        s, f = lg["same_time"], lg["final"]
        mean_d, max_d, reach_r, reach_l = profile_difference(reg, lig)
        dt = r["parameters"]["time_step"]
        rows.append("| %d | regolith | %.2f | %.2f | %.3f%s | %.1f (process %.1f) for %.3f s | %d / %d | %.3f | %.2f |  |" % (
            seed, r["slope_angle_deg"], r["slope_angle_fit_deg"], r["time_to_rest_s"],
            "" if r["at_rest"] else " (NOT at rest)", r["wall_s"], walls["regolith_process_s"], r["steps"] * dt,
            r["fixed_grains"], r["escaped_grains"], r["initial_void_ratio"], reach_r * 1e3))
        rows.append("| %d | LIGGGHTS, after regolith's time to rest | %.2f | %.2f | (%.3f, KE ratio %.1e) | | %d / %d | %.3f (KE ratio at gate %.1e) | | |" % (
            seed, s["slope_angle_deg"], s["slope_angle_fit_deg"], s["time_since_gate_s"], s["kinetic_ratio"],
            lg["fixed_grains"], s["escaped_grains"], lg["initial_void_ratio"], lg["settled_kinetic_ratio"]))
        lig_span = lg["settle_time_s"] + max(f["time_since_gate_s"], s["time_since_gate_s"])
        rows.append("| %d | LIGGGHTS, at its own rest | %.2f | %.2f | %.3f%s | %.1f (process %.1f) for %.3f s | %d / %d | %.3f | %.2f | %.0f / %.0f |" % (
            seed, f["slope_angle_deg"], f["slope_angle_fit_deg"], f["time_since_gate_s"],
            "" if f["at_rest"] else " (NOT at rest)", lg["liggghts_loop_time_s"], walls["liggghts_process_s"],
            lig_span, lg["fixed_grains"], f["escaped_grains"], lg["initial_void_ratio"], reach_l * 1e3, mean_d * 1e6, max_d * 1e6))
        stats["regolith"].append((r["slope_angle_deg"], r["slope_angle_fit_deg"], r["time_to_rest_s"], r["wall_s"]))
        stats["liggghts_same"].append((s["slope_angle_deg"], s["slope_angle_fit_deg"], s["time_since_gate_s"], 0.0))
        stats["liggghts_rest"].append((f["slope_angle_deg"], f["slope_angle_fit_deg"], f["time_since_gate_s"],
                                       lg["liggghts_loop_time_s"]))
    if not rows:
        sys.exit("no finished case under " + out_dir)
    r = load_result(os.path.join(cases[0], "regolith"))
    sp = r["specimen"]
    print("%d spheres (elements = 1), specimen %.3f x %.3f x %.3f mm (w x h x d), mean diameter %.1f um, "
          "paper preset, 1 core each; mean grain diameter = bin = rule tolerance" % (
              r["grains"], sp["width_m"] * 1e3, sp["height_m"] * 1e3, sp["depth_m"] * 1e3,
              sp["mean_grain_diameter_m"] * 1e6))
    print()
    print("| seed | engine | slope_angle_deg (rule) | slope_angle_fit_deg | time to rest (s after gate) | wall s (stepping loop) "
          "| fixed / escaped grains | initial void ratio | heap reach (mm) | profile diff mean / max (um) |")
    print("|" + "---|" * 10)
    for row in rows:
        print(row)
    if len(stats["regolith"]) > 1:
        print()
        print("| over %d seeds | rule: mean (sd) | fit: mean (sd) | time to rest: mean | wall s: mean |" % len(
            stats["regolith"]))
        print("|---|---|---|---|---|")
        for name, key in (("regolith", "regolith"), ("LIGGGHTS after regolith's time", "liggghts_same"),
                          ("LIGGGHTS at its own rest", "liggghts_rest")):
            a = np.array(stats[key])
            sd = a.std(axis=0, ddof=1)
            print("| %s | %.2f (%.2f) | %.2f (%.2f) | %.3f | %s |" % (
                name, a[:, 0].mean(), sd[0], a[:, 1].mean(), sd[1], a[:, 2].mean(),
                "%.1f" % a[:, 3].mean() if a[:, 3].any() else "-"))
        reg, lig = np.array(stats["regolith"]), np.array(stats["liggghts_rest"])
        n = len(reg)
        print()
        print("paired by seed (same placement), LIGGGHTS at its own rest minus regolith:")
        for k, name in ((0, "rule"), (1, "fit")):
            dlt = lig[:, k] - reg[:, k]
            sd = dlt.std(ddof=1)
            print("  %-4s mean %+.2f deg, sd %.2f, standard error %.2f (t = %.1f, %d seeds), LIGGGHTS higher in %d of %d" % (
                name, dlt.mean(), sd, sd / math.sqrt(n), dlt.mean() / (sd / math.sqrt(n)) if sd > 0 else float("nan"), n,
                int((dlt > 0).sum()), n))


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    cmd = argv[1]
    if cmd == "check":
        cmd_check(argv[2])
    elif cmd == "liggghts-input":
        cmd_liggghts_input(argv[2], argv[3])
    elif cmd == "measure-liggghts":
        cmd_measure_liggghts(argv[2], argv[3])
    elif cmd == "summary":
        cmd_summary(argv[2])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv)
