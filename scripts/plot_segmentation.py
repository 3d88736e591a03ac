#!/usr/bin/env python3
"""Plots of `regolith segment --plots DIR`: the gray-level histogram with both
thresholds (the paper's Fig. 5), the grain-size distribution by mass and by
number (Figs. 10-11) and the Zingg diagram (Fig. 12), from
DIR/segmentation-plot-data.json. Each PNG is written to a temporary name and
renamed, so a failed run leaves no half-written figure."""
import json
import os
import sys

from plot_common import plt, save



def main(out):
    with open(os.path.join(out, "segmentation-plot-data.json")) as f:
        d = json.load(f)

    h = d["histogram"]
    levels = [h["min_level"] + k for k in range(len(h["counts"]))]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(levels, h["counts"], color="k", lw=1)
    t = d["threshold"]
    ax.axvline(t["valley"], color="tab:red", label=f"valley threshold {t['valley']}")
    ax.axvline(t["otsu"], color="tab:blue", ls="--", label=f"Otsu threshold {t['otsu']}")
    ax.set_xlabel("gray level")
    ax.set_ylabel("voxels")
    ax.set_yscale("log")
    ax.set_title("Gray-level histogram inside the vessel")
    ax.legend()
    save(fig, os.path.join(out, "histogram.png"))

    c = d["curve"]
    fig, ax = plt.subplots(figsize=(6, 4))
    mm = [x * 1e3 for x in c["diameter_m"]]
    ax.step(mm, [100 * p for p in c["passing_mass"]], where="post", label="by mass")
    ax.step(mm, [100 * p for p in c["passing_number"]], where="post", label="by number")
    ax.axvline(d["d50_m"] * 1e3, color="gray", ls=":", label=f"D50 = {d['d50_m'] * 1e3:.3f} mm")
    ax.set_xscale("log")
    ax.set_xlabel("equivalent diameter (mm)")
    ax.set_ylabel("percent finer")
    ax.set_title(f"Grain-size distribution ({len(mm)} grains)")
    ax.legend()
    save(fig, os.path.join(out, "grain_size.png"))

    fig, ax = plt.subplots(figsize=(5, 5))
    ax.scatter(d["b_over_a"], d["c_over_b"], s=8, alpha=0.6)
    for v in (2 / 3,):
        ax.axvline(v, color="k", lw=0.8)
        ax.axhline(v, color="k", lw=0.8)
    for x, y, name in ((0.99, 0.99, "equidimensional"), (0.99, 0.01, "disc"), (0.01, 0.99, "rod"), (0.01, 0.01, "blade")):
        ax.text(x, y, name, ha="right" if x > 0.5 else "left", va="top" if y > 0.5 else "bottom", color="gray")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_xlabel("b/a (elongation)")
    ax.set_ylabel("c/b (flatness)")
    ax.set_title("Zingg diagram")
    save(fig, os.path.join(out, "zingg.png"))


if __name__ == "__main__":
    main(sys.argv[1])
