"""What the plot scripts share: a non-interactive matplotlib and an atomic
PNG save (written to a temporary name, then renamed, so a failed run leaves no
half-written figure)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported for the scripts)


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)
