#!/usr/bin/env python3
"""Checks the LIGGGHTS multisphere templates of a clump column written by
`regolith_peers specimen --lammps DATA --rigid RIGID --multisphere DIR`
(bench/liggghts_multisphere.cpp) against the LAMMPS files of the same column,
which another writer produced from the same bodies: every body's mass and
principal moments (the invariants of its inertia tensor) are those of one
template, its spheres have that template's radii at that template's distances
from the centre of mass, each template's share in the distribution is its share
of the bodies, the multisphere types run 1..n and the seeds are distinct primes.
Exits nonzero with a message naming the file and line on the first failure.

    check_liggghts_templates.py DATA RIGID DIR
"""
import math
import re
import sys


def fail(msg):
    sys.exit("check_liggghts_templates: " + msg)


def close(a, b, rel=1e-9):
    return abs(a - b) <= rel * max(abs(a), abs(b))


def is_prime(n):
    return n > 1 and all(n % d for d in range(2, math.isqrt(n) + 1))


if len(sys.argv) != 4:
    sys.exit(__doc__)
data, rigid, folder = sys.argv[1:4]
templates_in = f"{folder}/templates.in"
templates, shares, seeds = [], {}, []
for number, line in enumerate(open(templates_in), 1):
    f = line.split()
    if line.startswith("fix pt"):
        k = f.index
        t = {"line": number, "id": f[1], "type": int(f[k("type") + 1]), "mass": float(f[k("mass") + 1]),
             "file": f[k("file") + 1], "nspheres": int(f[k("nspheres") + 1])}
        i = k("inertia_tensor")
        ixx, ixy, ixz, iyy, iyz, izz = (float(v) for v in f[i + 1:i + 7])
        if ixy or ixz or iyz:
            fail(f"{templates_in}:{number}: the inertia tensor is not in the principal frame")
        t["moments"] = (ixx, iyy, izz)
        seeds.append(int(f[4]))
        templates.append(t)
    elif line.startswith("fix pdd"):
        seeds.append(int(f[4]))
        shares = {f[k]: float(f[k + 1]) for k in range(6, len(f), 2)}
    elif line.startswith("variable insert_seed"):
        seeds.append(int(f[-1]))
if not templates or not shares:
    fail(f"{templates_in}: no particletemplate/multisphere or no particledistribution line")
if sorted(t["type"] for t in templates) != list(range(1, len(templates) + 1)):
    fail(f"{templates_in}: multisphere types are not 1..{len(templates)}")
if len(set(seeds)) != len(seeds) or not all(s > 10000 and is_prime(s) for s in seeds):
    fail(f"{templates_in}: seeds {seeds} are not distinct primes above 10,000")
if not close(sum(shares.values()), 1.0, 1e-12):
    fail(f"{templates_in}: the distribution's shares sum to {sum(shares.values())}")
for t in templates:
    spheres = [[float(v) for v in line.split()] for line in open(t["file"]) if line.strip()]
    if len(spheres) != t["nspheres"] or any(len(s) != 4 or s[3] <= 0 for s in spheres):
        fail(f"{t['file']}: expected {t['nspheres']} lines 'x y z r' with r > 0")
    t["spheres"] = sorted((round(s[3], 15), math.hypot(*s[:3])) for s in spheres)
    a, b, c = t["moments"]
    t["invariants"] = (a + b + c, a * b + b * c + c * a, a * b * c)

radius, members, xyz, image = {}, {}, {}, {}
section = None
for line in open(data):
    text = line.split("#")[0].strip()
    if text in ("Atoms", "Molecules"):
        section = text
    elif text and section == "Atoms":
        f = text.split()
        radius[int(f[0])] = 0.5 * float(f[2])
        xyz[int(f[0])] = [float(v) for v in f[4:7]]
        image[int(f[0])] = int(f[8])
    elif text and section == "Molecules":
        f = text.split()
        members.setdefault(int(f[1]), []).append(int(f[0]))
depth = float(re.search(r"(\S+)\s+(\S+)\s+ylo yhi", open(data).read()).group(2))

count = {t["id"]: 0 for t in templates}
bodies = [line.split() for line in open(rigid) if line.strip() and not line.startswith("#")][1:]
for number, f in enumerate(bodies, 3):
    mol, mass = int(f[0]), float(f[1])
    centre = [float(v) for v in f[2:5]]
    ixx, iyy, izz, ixy, ixz, iyz = (float(v) for v in f[5:11])
    invariants = (ixx + iyy + izz, ixx * iyy + iyy * izz + izz * ixx - ixy**2 - ixz**2 - iyz**2,
                  ixx * (iyy * izz - iyz**2) - ixy * (ixy * izz - iyz * ixz) + ixz * (ixy * iyz - iyy * ixz))
    match = [t for t in templates if close(t["mass"], mass, 1e-12)]
    if not match:
        fail(f"{rigid}:{number}: body {mol}'s mass {mass} is no template's")
    t = match[0]
    if not all(close(u, v, 1e-6) for u, v in zip(invariants, t["invariants"])):
        fail(f"{rigid}:{number}: body {mol}'s inertia invariants {invariants} differ from {t['id']}'s {t['invariants']}")
    spheres = []
    for a in members[mol]:
        x = list(xyz[a])
        x[1] += image[a] * depth
        spheres.append((round(radius[a], 15), math.dist(x, centre)))
    if any(not close(r, rt, 1e-12) or abs(d - dt) > 1e-9 * t["spheres"][-1][1]
           for (r, d), (rt, dt) in zip(sorted(spheres), t["spheres"])):
        fail(f"{rigid}:{number}: body {mol}'s spheres are not those of template {t['id']} ({t['file']})")
    count[t["id"]] += 1
for t in templates:
    if not close(count[t["id"]] / len(bodies), shares.get(t["id"], -1), 1e-12):
        fail(f"{templates_in}:{t['line']}: {t['id']} has share {shares.get(t['id'])}, "
             f"but {count[t['id']]} of the {len(bodies)} bodies")
print(f"check_liggghts_templates: {len(bodies)} bodies match {len(templates)} templates in mass, moments, "
      f"spheres and shares")
