#!/usr/bin/python3
"""Figure of a wet-column run: the deposit of each Bond number side by side.
Usage: plot.py RUN_DIR  (writes RUN_DIR/wet_column.png)"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

run = sys.argv[1]
summary = list(csv.DictReader(open(f"{run}/summary.csv")))
fig, axes = plt.subplots(1, len(summary), figsize=(3.2 * len(summary), 4.2), sharey=True)
for ax, s in zip(axes if len(summary) > 1 else [axes], summary):
    grains = list(csv.DictReader(open(f"{run}/grains_bo{float(s['bond']):g}.csv")))
    xs = [float(g["x"]) for g in grains]
    mid = 0.5 * (min(xs) + max(xs))
    ax.add_collection(PatchCollection([Circle((float(g["x"]) - mid, float(g["y"])), float(g["radius"])) for g in grains],
                                      facecolor="tab:blue", edgecolor="k", linewidth=0.3))
    ax.set_xlim(-20, 20)
    ax.set_ylim(0, 27)
    ax.set_aspect("equal")
    ax.set_title(f"Bo = {float(s['bond']):g}: height {float(s['height_over_initial']):.2f}")
fig.tight_layout()
fig.savefig(f"{run}/wet_column.png", dpi=120)
print(f"wrote {run}/wet_column.png")
