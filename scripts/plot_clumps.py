#!/usr/bin/env python3
"""Plots of `regolith clump --plots DIR`: the distribution of the surface error
index Es over the grains (the paper's Fig. 16) and the mean Es against the
number of spheres K = 1, 2, 3, 5, 10, 20 for each fitting method (Fig. 17),
from DIR/clump-plot-data.json. Each PNG is written to a temporary name and
renamed, so a failed run leaves no half-written figure."""
import json
import os
import sys

from plot_common import plt, save

PAPER_MEAN_ES_K10 = 0.059  # Matsushima et al. (2009), 300 FJS-1 grains, ten spheres



def main(out):
    with open(os.path.join(out, "clump-plot-data.json")) as f:
        d = json.load(f)

    es = d["Es"]
    mean = sum(es) / len(es) if es else float("nan")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.hist(es, bins=30, color="tab:blue", edgecolor="k", lw=0.5)
    ax.axvline(mean, color="tab:red", label=f"mean {mean:.3f}")
    if d["K"] == 10:
        ax.axvline(PAPER_MEAN_ES_K10, color="gray", ls="--", label=f"paper's mean {PAPER_MEAN_ES_K10}")
    ax.set_xlabel("surface error index $E_S$")
    ax.set_ylabel("grains")
    ax.set_title(f"$E_S$ of {len(es)} grains, {d['K']} spheres each ({d['method']})")
    ax.legend()
    save(fig, os.path.join(out, "surface_error_histogram.png"))

    s = d["sweep"]
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, values in s.items():
        if name == "K":
            continue
        ax.plot(s["K"], values, marker="o", label=name)
    ax.plot([10], [PAPER_MEAN_ES_K10], marker="*", ms=12, ls="none", color="gray", label="paper, K = 10")
    ax.set_xscale("log")
    ax.set_xticks(s["K"])
    ax.set_xticklabels([str(k) for k in s["K"]])
    ax.set_xlabel("spheres per grain K")
    ax.set_ylabel("mean $E_S$")
    ax.set_title("Accuracy of the clump models")
    ax.legend()
    save(fig, os.path.join(out, "surface_error_against_k.png"))


if __name__ == "__main__":
    main(sys.argv[1])
