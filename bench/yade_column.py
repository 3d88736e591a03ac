# Yade's run of issue 7's B1 bed for bench/compare-peers.sh: the specimen read
# from the LIGGGHTS data file that regolith_peers writes, Table 3's law as
# Yade's ViscElMat (absolute kn, ks, cn, cs and the friction angle), gravity,
# the floor, the back wall and, settled, the gate. Prints one JSON line like
# `regolith_peers run`.
#
#   yade -n -j THREADS -x bench/yade_column.py DATA WIDTH SKIN STEPS PHASE
#   yade -n -x bench/yade_column.py restitution
#
# Yade has no periodic axis alone: its periodic cell repeats along x, y and z,
# and its collider refuses a body longer than half the cell along any axis (an
# infinite wall, or a box the whole depth long). So the bed sits in a cell
# periodic along all three axes, long enough along x and z that nothing meets
# its own image there, and each wall is two boxes side by side along y, each a
# little shorter than half the depth (the collider grows their bounds by the
# skin). Along the two seams, 15 um of the 400 um depth each, a sphere on the
# floor can touch both boxes' edges instead of one face. That is a few of the
# bed's spheres (those on the floor at a seam) and none of its pairs.
import itertools
import json
import math
import sys
import time

import numpy

from yade import utils

# Yade's two-material law takes each quantity in series, k1 k2 / (k1 + k2):
# materials of twice Table 3's values give Table 3's values between two
# grains, and between a grain and a wall of the same material.
TABLE3 = dict(kn=10.0, ks=2.5, cn=1.0e-5, cs=0.5e-5)
DENSITY = 2700.0
FRICTION_ANGLE = math.radians(27.0)
DT = 1.0e-6


def material():
    return O.materials.append(
        ViscElMat(density=DENSITY, frictionAngle=FRICTION_ANGLE, **{k: 2.0 * v for k, v in TABLE3.items()}))


def engines(skin, gravity):
    O.engines = [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], verletDist=skin),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                        [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
        NewtonIntegrator(damping=0.0, gravity=gravity),
    ]
    O.dt = DT


def read_spheres(path):
    """(diameter, x, y, z) of each atom of a LIGGGHTS granular data file, and its y period."""
    spheres, ylo, yhi, in_atoms = [], None, None, False
    for line in open(path):
        words = line.split()
        if len(words) == 4 and words[2:] == ["ylo", "yhi"]:
            ylo, yhi = float(words[0]), float(words[1])
        elif words == ["Atoms"]:
            in_atoms = True
        elif in_atoms and len(words) >= 7:
            spheres.append(tuple(float(w) for w in (words[2], words[4], words[5], words[6])))
    if ylo is None or not spheres:
        sys.exit(f"{path}: no ylo yhi line or no Atoms")
    return spheres, yhi - ylo


def overlapping_pairs(spheres, cell):
    """Pairs of `spheres` (Yade bodies) that overlap, counted from their wrapped
    centres: the definition regolith_peers and LIGGGHTS count by, whatever Yade
    keeps in its list of interactions (on 3,000 spheres its real interactions
    gave the same count within 1%)."""
    box = numpy.array(cell)
    pos = numpy.array([tuple(O.cell.wrap(b.state.pos)) for b in spheres])
    rad = numpy.array([b.shape.radius for b in spheres])
    dims = numpy.maximum(1, (box // (2 * rad.max())).astype(int))
    index = (numpy.floor(pos / (box / dims)).astype(int)) % dims
    members = {}
    for i, c in enumerate(map(tuple, index)):
        members.setdefault(c, []).append(i)
    members = {c: numpy.array(m) for c, m in members.items()}
    count = 0
    for c, a in members.items():
        near = {tuple((numpy.array(c) + o) % dims) for o in itertools.product((-1, 0, 1), repeat=3)}
        for n in near:
            b = members.get(n)
            if b is None:
                continue
            d = pos[b][None, :, :] - pos[a][:, None, :]
            d -= box * numpy.round(d / box)
            touch = rad[a][:, None] + rad[b][None, :]
            count += int(((d**2).sum(-1) < touch**2)[a[:, None] < b[None, :]].sum())
    return count


def restitution():
    """The two spheres of `regolith_peers restitution` meeting head-on."""
    mat = material()
    a = O.bodies.append(utils.sphere((-4.02e-5, 0, 0), 4.0e-5, material=mat))
    b = O.bodies.append(utils.sphere((4.02e-5, 0, 0), 4.0e-5, material=mat))
    O.bodies[a].state.vel = Vector3(0.01, 0, 0)
    O.bodies[b].state.vel = Vector3(-0.01, 0, 0)
    engines(1.0e-5, (0, 0, 0))
    O.run(200, True)
    e = (O.bodies[b].state.vel[0] - O.bodies[a].state.vel[0]) / 0.02
    print(json.dumps({"engine": "yade", "restitution": e}))


def column(data, width, skin, steps, phase):
    spheres, depth = read_spheres(data)
    rmax = max(d for d, *_ in spheres) / 2
    top = max(z for *_, z in spheres) + rmax
    # Stored coordinates shifted by (x0, 0, z0): the cell starts at 0 on every axis.
    x0, z0 = width, 4 * rmax
    O.periodic = True
    O.cell.setBox((5 * width, depth, 3 * top + z0))
    mat = material()
    thick, length = 2 * rmax, depth / 2 - 2.5 * skin

    def wall_box(centre, half):
        for y in (depth / 4, 3 * depth / 4):
            O.bodies.append(utils.box((centre[0], y, centre[2]), half, fixed=True, material=mat))

    # The floor under 2.2 widths (the flowing bed runs out past the gate), the back wall and the gate.
    wall_box((x0 + 1.1 * width - rmax, 0, z0 - thick / 2), (1.1 * width + rmax, length / 2, thick / 2))
    wall_box((x0 - thick / 2, 0, z0 + top / 2), (thick / 2, length / 2, top / 2 + rmax))
    if phase == "settled":
        wall_box((x0 + width + thick / 2, 0, z0 + top / 2), (thick / 2, length / 2, top / 2 + rmax))
    walls = len(O.bodies)
    for d, x, y, z in spheres:
        O.bodies.append(utils.sphere((x + x0, y, z + z0), d / 2, material=mat))
    engines(skin, (0, 0, -9.81))
    # The collider's first sort and the first contacts, outside the timing.
    O.run(10, True)
    start = time.perf_counter()
    O.run(steps, True)
    wall = time.perf_counter() - start
    pairs = overlapping_pairs([O.bodies[i] for i in range(walls, len(O.bodies))], O.cell.size)
    n = len(spheres)
    print(json.dumps({"engine": "yade", "kind": "spheres", "phase": phase, "elements": n,
                      "threads": int(O.numThreads), "steps": steps, "wall_s": wall,
                      "element_steps_per_s": n * steps / wall, "contacts_per_element": 2.0 * pairs / n,
                      "kinetic_energy": utils.kineticEnergy()}))


if __name__ == "__main__":
    args = sys.argv[1:]
    if args == ["restitution"]:
        restitution()
    elif len(args) == 5:
        column(args[0], float(args[1]), float(args[2]), int(args[3]), args[4])
    else:
        sys.exit("usage: yade -n [-j THREADS] -x bench/yade_column.py DATA WIDTH SKIN STEPS PHASE | restitution")
