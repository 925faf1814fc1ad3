#!/usr/bin/python3
"""Figure of an inclined-plane run: velocity profiles v_x(y) of the flowing
angles, and the mean velocity against tan(theta) with the stop angle.
Usage: plot.py RUN_DIR [--mu-qs MU --mu-qs-sem SEM]  (writes RUN_DIR/inclined_plane.png)"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("--mu-qs", type=float, help="quasi-static friction of the same grains (a shear cell's |sigma_xy|/sigma_yy)")
ap.add_argument("--mu-qs-sem", type=float, default=0.0)
a = ap.parse_args()
summary = list(csv.DictReader(open(f"{a.run}/summary.csv")))
profiles = list(csv.DictReader(open(f"{a.run}/profiles.csv")))
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
for s in summary:
    if s["state"] != "flowing":
        continue
    rows = [p for p in profiles if p["angle_deg"] == s["angle_deg"] and float(p["solid_fraction"]) > 0.3]
    left.plot([float(p["vx"]) for p in rows], [float(p["y"]) for p in rows], "o-", ms=3, label=f"θ = {s['angle_deg']}°")
left.set_xlabel("v_x / √(g d)")
left.set_ylabel("y / d")
left.set_title("velocity profiles (second half of each run)")
left.legend(fontsize=8)
for state, mark in (("flowing", "o"), ("stopped", "x")):
    rows = [s for s in summary if s["state"] == state]
    right.plot([float(s["tan_angle"]) for s in rows], [float(s["mean_vx"]) for s in rows], mark, ms=8, label=state)
if a.mu_qs:
    right.axvspan(a.mu_qs - a.mu_qs_sem, a.mu_qs + a.mu_qs_sem, color="0.85", label="shear cell |σ_xy|/σ_yy ± SE")
right.set_xlabel("tan θ")
right.set_ylabel("mean v_x / √(g d) at the end")
right.set_title("flow and arrest")
right.legend(fontsize=8)
fig.tight_layout()
fig.savefig(f"{a.run}/inclined_plane.png", dpi=120)
print(f"wrote {a.run}/inclined_plane.png")
