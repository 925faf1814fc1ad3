"""Plots a gouge-shear run: q/p and solid fraction against strain (whole cell
and bulk), with the steady-state means over the last half of the strain and
their standard errors (from summary.json), and the profiles across the height.
Usage: /usr/bin/python3 scripts/plot_shear.py OUTDIR
       (writes OUTDIR/shear.png and, when OUTDIR/profiles.csv exists, OUTDIR/profiles.png)"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return math.nan


def shear_figure(out, rows, summary):
    strain = [float(r["strain"]) for r in rows]
    fig, ax = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for a, key, label in ((ax[0], "q_over_p", "q/p"), (ax[1], "solid_fraction", "solid fraction ν")):
        a.plot(strain, [float(r[key]) for r in rows], lw=0.6, color="tab:blue", label="whole cell")
        m = summary[key]
        a.axhline(m["mean"], color="tab:blue", lw=1, ls="--",
                  label=f"mean {m['mean']:.4f} ± {number(m.get('sem')):.4f} (s.e.)")
        if "bulk_" + key in rows[0]:
            a.plot(strain, [number(r["bulk_" + key]) for r in rows], lw=0.6, color="tab:orange", alpha=0.8,
                   label=f"bulk (margin {summary['bulk']['margin']:g} d)")
            b = summary["bulk"][key]
            a.axhline(b["mean"], color="tab:red", lw=1,
                      label=f"bulk mean {b['mean']:.4f} ± {number(b.get('sem')):.4f}")
        a.axvspan(summary["averaged_from_strain"], max(strain), color="0.9", zorder=-1)
        a.set_ylabel(label)
        a.legend(loc="lower right", fontsize=7)
    ax[2].semilogy(strain, [max(float(r["natural_map_error"]), 1e-16) for r in rows], lw=0.5, label="natural-map error")
    ax[2].semilogy(strain, [float(r["max_overlap"]) for r in rows], lw=0.5, label="max overlap / d")
    ax[2].set_xlabel("shear strain γ")
    ax[2].legend(loc="upper right")
    what = "disks" if summary["shape"] == "disk" else f"{summary.get('sides')}-gons"
    fig.suptitle(
        f"gouge-shear ({summary.get('cell', 'walls')}): {summary['particles']} {what}, μs = {summary['mu_s']}, "
        f"μr = {summary['mu_r']}, I = {summary['inertial_number']['mean']:.1e}", fontsize=10)
    fig.tight_layout()
    fig.savefig(f"{out}/shear.png", dpi=120)


def profiles_figure(out, summary):
    rows = list(csv.DictReader(open(f"{out}/profiles.csv")))
    xi = [float(r["xi"]) for r in rows]
    fig, ax = plt.subplots(1, 4, figsize=(12, 4), sharey=True)
    panels = [("solid_fraction", "ν"), ("vx_over_V", "⟨v_x⟩ / V"), ("omega_over_shear_rate", "⟨ω⟩ / γ̇"),
              ("local_shear_rate_over_imposed", "(∂⟨v_x⟩/∂y) / γ̇")]
    for a, (key, label) in zip(ax, panels):
        a.plot([number(r[key]) for r in rows], xi, "-o", ms=3)
        a.set_xlabel(label)
        a.grid(alpha=0.3)
    if summary.get("cell", "walls") == "walls":
        m = summary["bulk"]["margin"] / summary["thickness"]
        for a in ax:
            a.axhspan(0, m, color="0.9", zorder=-1)
            a.axhspan(1 - m, 1, color="0.9", zorder=-1)
    ax[1].plot([x - (0.5 if summary.get("cell") == "lees-edwards" else 0.0) for x in xi], xi, ":", color="0.4",
               label="affine")
    ax[1].legend(fontsize=7)
    ax[0].set_ylabel("ξ = (y − y₀) / H")
    fig.suptitle(f"profiles over the last half of the strain ({summary.get('cell', 'walls')} cell; "
                 "grey: outside the bulk window)", fontsize=10)
    fig.tight_layout()
    fig.savefig(f"{out}/profiles.png", dpi=120)


def main(out):
    rows = list(csv.DictReader(open(f"{out}/timeseries.csv")))
    summary = json.load(open(f"{out}/summary.json"))
    shear_figure(out, rows, summary)
    if os.path.exists(f"{out}/profiles.csv"):
        profiles_figure(out, summary)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_shear.py OUTDIR")
    main(sys.argv[1])
