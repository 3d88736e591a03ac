"""heap.png for a `regolith collapse` run directory: the final heap seen from the
side (every sphere as a circle in the x-z plane; grey = fixed grains, which have
exactly zero velocity), the free-surface profile, the crest and toe that the
paper's rule uses, and the least-squares slope line.

Usage: plot_collapse.py RUN_DIR"""
import csv
import json
import math
import os
import sys

from plot_common import plt, save
from matplotlib.collections import PatchCollection
from matplotlib.patches import Circle


def main(run_dir):
    with open(os.path.join(run_dir, "RESULT.json")) as f:
        result = json.load(f)
    free, fixed = [], []
    with open(os.path.join(run_dir, "final_state.csv")) as f:
        for row in csv.DictReader(f):
            x, z, r = float(row["x"]), float(row["z"]), float(row["radius"])
            still = float(row["vx"]) == 0.0 and float(row["vy"]) == 0.0 and float(row["vz"]) == 0.0
            (fixed if still else free).append(Circle((x * 1e3, z * 1e3), r * 1e3))
    xs, surface = [], []
    with open(os.path.join(run_dir, "profile.csv")) as f:
        for row in csv.DictReader(f):
            xs.append(float(row["x"]) * 1e3)
            surface.append(float(row["surface"]) * 1e3)

    fig, ax = plt.subplots(figsize=(10, 4.5))
    ax.add_collection(PatchCollection(free, facecolor="#d9a441", edgecolor="#7a5a1e", linewidth=0.2, alpha=0.8))
    ax.add_collection(PatchCollection(fixed, facecolor="#9a9a9a", edgecolor="#555555", linewidth=0.2))
    ax.plot(xs, surface, color="#1f4e79", linewidth=1.2, label="surface profile")
    crest, toe, fit = result["crest"], result["toe"], result["fit"]
    ax.plot([crest["x_m"] * 1e3, toe["x_m"] * 1e3], [crest["z_m"] * 1e3, toe["z_m"] * 1e3], "o--", color="#c00000",
            label="paper's rule: %.1f deg" % result["slope_angle_deg"])
    x0, x1 = crest["x_m"], toe["x_m"]
    ax.plot([x0 * 1e3, x1 * 1e3], [(fit["intercept_m"] + fit["slope"] * x0) * 1e3,
                                   (fit["intercept_m"] + fit["slope"] * x1) * 1e3],
            color="#2e7d32", linewidth=2, label="line fit: %.1f deg" % result["slope_angle_fit_deg"])
    spec = result["specimen"]
    ax.axvline(spec["width_m"] * 1e3, color="k", linestyle=":", linewidth=0.8, label="gate (removed)")
    p = result["parameters"]
    ax.set_title("collapse: %d grains x %d sphere(s), friction %.0f deg, floor %s%s" % (
        result["grains"], p["elements"], p["contact.friction_deg"], p["floor.kind"],
        "" if result["at_rest"] else "  (NOT at rest)"))
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_aspect("equal")
    xmax = max(xs + [spec["width_m"] * 1e3]) * 1.05
    ax.set_xlim(-0.02 * xmax, xmax)
    ax.set_ylim(0, max(surface + [0.1]) * 1.15)
    ax.legend(loc="upper right", fontsize=8)
    save(fig, os.path.join(run_dir, "heap.png"))


if __name__ == "__main__":
    main(sys.argv[1])
