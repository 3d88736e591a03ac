"""diagnosis.png for a `regolith diagnose` directory: measured against simulated
slope angle per case, for the baseline model and the chosen extension, with the
1:1 line and each case's 1-sigma error bar.

Usage: plot_diagnosis.py DIAGNOSE_DIR"""
import json
import os
import sys

from plot_common import plt, save


def main(out_dir):
    with open(os.path.join(out_dir, "REPORT.json")) as f:
        report = json.load(f)
    cases = report["cases"]
    measured = [c["measured_deg"] for c in cases]
    sigma = [c["sigma_deg"] for c in cases]
    fig, ax = plt.subplots(figsize=(5.5, 5))
    ax.errorbar([c["baseline_deg"] for c in cases], measured, yerr=sigma, fmt="o", color="#888888",
                label="baseline, RMSE %.2f deg" % report["baseline_rmse_deg"])
    if report["cause"] != "none":
        key = report["cause"]
        ax.errorbar([c["extended_deg"] for c in cases], measured, yerr=sigma, fmt="s", color="#c00000",
                    label="%s = %.3g, RMSE %.2f deg (held out %.2f)" % (
                        key, report["fitted"][key], report["extended_rmse_deg"], report["held_out_rmse_deg"]))
    for c in cases:
        ax.annotate(c["case"], (c["baseline_deg"], c["measured_deg"]), fontsize=7, xytext=(3, 3),
                    textcoords="offset points")
    values = measured + [c["baseline_deg"] for c in cases] + [c.get("extended_deg", c["baseline_deg"]) for c in cases]
    lo, hi = min(values) - 5, max(values) + 5
    ax.plot([lo, hi], [lo, hi], "k:", linewidth=1, label="simulated = measured")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_xlabel("simulated slope angle (deg)")
    ax.set_ylabel("measured slope angle (deg)")
    ax.set_title("cause: %s" % report["cause"])
    ax.legend(fontsize=7, loc="lower right")
    save(fig, os.path.join(out_dir, "diagnosis.png"))


if __name__ == "__main__":
    main(sys.argv[1])
