#!/usr/bin/env python3
"""Checks the LAMMPS files of a clump column written by `regolith_peers specimen
--lammps DATA --rigid RIGID` (bench/columns.cpp): the header's atom count, one
molecule per body, atoms inside the periodic y range, each atom's unwrapped
position (y + image * depth) within half a period of its body's centre of mass, and
each body's inertia tensor positive definite. Exits nonzero with a message
naming the file and line on the first failure.

    check_lammps_data.py DATA RIGID SPHERES_PER_BODY
"""
import math
import sys


def fail(msg):
    sys.exit("check_lammps_data: " + msg)


def sections(path):
    lines = open(path).read().splitlines()
    header, body, name = {}, {}, None
    for number, line in enumerate(lines, 1):
        text = line.split("#")[0].strip()
        if not text:
            continue
        if text in ("Atoms", "Molecules"):
            name = text
            body[name] = []
        elif name:
            body[name].append((number, text.split()))
        elif number > 1:  # the first line is a title
            words = text.split()
            numbers = [w for w in words if w[0].isdigit() or w[0] in "+-."]
            header[" ".join(words[len(numbers):])] = (number, numbers)
    return header, body


data, rigid, per_body = sys.argv[1], sys.argv[2], int(sys.argv[3])
header, body = sections(data)
atoms = int(header["atoms"][1][0])
ylo, yhi = (float(v) for v in header["ylo yhi"][1][:2])
depth = yhi - ylo
if len(body.get("Atoms", [])) != atoms:
    fail(f"{data}: header says {atoms} atoms, Atoms section has {len(body.get('Atoms', []))}")
if len(body.get("Molecules", [])) != atoms:
    fail(f"{data}: Molecules section has {len(body.get('Molecules', []))} lines for {atoms} atoms")

radius, unwrapped = {}, {}
for number, f in body["Atoms"]:
    atom, diameter = int(f[0]), float(f[2])
    x, y, z, iy = float(f[4]), float(f[5]), float(f[6]), int(f[8])
    if not ylo <= y < yhi:
        fail(f"{data}:{number}: atom {atom} at y = {y} outside [{ylo}, {yhi})")
    radius[atom] = 0.5 * diameter
    unwrapped[atom] = (x, y + iy * depth, z)
members = {}
for number, f in body["Molecules"]:
    members.setdefault(int(f[1]), []).append(int(f[0]))
if any(len(m) != per_body for m in members.values()):
    fail(f"{data}: a molecule without {per_body} atoms")

lines = [line.split() for line in open(rigid) if line.strip() and not line.startswith("#")]
if int(lines[0][0]) != len(members) or len(lines) - 1 != len(members):
    fail(f"{rigid}: {lines[0][0]} bodies announced, {len(lines) - 1} listed, {len(members)} molecules in {data}")
for number, f in enumerate(lines[1:], 2):
    if len(f) != 20:
        fail(f"{rigid}:{number}: {len(f)} fields, fix rigid/small infile wants 20")
    mol, mass = int(f[0]), float(f[1])
    centre = tuple(float(v) for v in f[2:5])
    ixx, iyy, izz, ixy, ixz, iyz = (float(v) for v in f[5:11])
    # Sylvester: a symmetric tensor is positive definite iff its leading minors are.
    minors = (ixx, ixx * iyy - ixy * ixy,
              ixx * (iyy * izz - iyz * iyz) - ixy * (ixy * izz - iyz * ixz) + ixz * (ixy * iyz - iyy * ixz))
    if mass <= 0.0 or min(minors) <= 0.0:
        fail(f"{rigid}:{number}: body {mol} has mass {mass} or an inertia tensor that is not positive definite")
    if not ylo <= centre[1] < yhi:
        fail(f"{rigid}:{number}: body {mol} centre y = {centre[1]} outside [{ylo}, {yhi})")
    # An atom wrapped without its image flag lands about a period away.
    reach = 0.5 * depth
    for a in members[mol]:
        distance = math.dist(unwrapped[a], centre)
        if distance > reach:
            fail(f"{rigid}:{number}: atom {a} lies {distance:.3g} m from body {mol}'s centre, farther than "
                 f"{reach:.3g} m: wrapped without its image flag?")
print(f"check_lammps_data: {atoms} atoms in {len(members)} bodies of {per_body}, all consistent")
