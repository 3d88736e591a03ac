"""sweep_<key>.png for a `regolith sweep` directory: slope angle (the paper's
rule and the line fit) against each varied key, one line per combination of the
other varied keys (e.g. friction for K = 1 and K = 10, the paper's Fig. 24),
and beside it the initial void ratio (the paper's Fig. 23 for K).

Usage: plot_sweep.py SWEEP_DIR"""
import json
import os
import sys

from plot_common import plt, save


def main(sweep_dir):
    with open(os.path.join(sweep_dir, "sweep.json")) as f:
        table = json.load(f)
    varied, rows = table["varied"], table["rows"]
    for key in varied:
        others = [k for k in varied if k != key]
        groups = {}
        for r in rows:
            groups.setdefault(tuple(r[k] for k in others), []).append(r)
        fig, (ax, ax_void) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [3, 2]})
        for label, group in sorted(groups.items(), key=lambda g: str(g[0])):
            group.sort(key=lambda r: r[key])
            name = ", ".join("%s=%s" % (k, v) for k, v in zip(others, label))
            xs = [r[key] for r in group]
            line, = ax.plot(xs, [r["slope_angle_fit_deg"] for r in group], "o-", label=(name + " " if name else "") + "line fit")
            ax.plot(xs, [r["slope_angle_deg"] for r in group], "s--", color=line.get_color(), alpha=0.6,
                    label=(name + " " if name else "") + "paper's rule")
            ax_void.plot(xs, [r["initial_void_ratio"] for r in group], "o-", color=line.get_color(), label=name or None)
        ax.axhline(28.6, color="#888888", linestyle=":", linewidth=1)
        ax.axhline(40.1, color="#444444", linestyle=":", linewidth=1)
        ax.text(ax.get_xlim()[0], 28.6, " glass beads 28.6 (measured)", fontsize=7, va="bottom")
        ax.text(ax.get_xlim()[0], 40.1, " FJS-1 40.1 (measured)", fontsize=7, va="bottom")
        ax.set_xlabel(key)
        ax.set_ylabel("slope angle (deg)")
        ax.set_ylim(0, 50)
        ax.legend(fontsize=7)
        ax_void.set_xlabel(key)
        ax_void.set_ylabel("initial void ratio (grain volumes)")
        if any(name for name in ax_void.get_legend_handles_labels()[1]):
            ax_void.legend(fontsize=7)
        fig.tight_layout()
        save(fig, os.path.join(sweep_dir, "sweep_%s.png" % key.replace(".", "_")))


if __name__ == "__main__":
    main(sys.argv[1])
