"""Plots a gouge-shear run: q/p and solid fraction against strain, with the
steady-state mean over the last half of the strain (from summary.json).
Usage: /usr/bin/python3 scripts/plot_shear.py OUTDIR   (writes OUTDIR/shear.png)"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    rows = list(csv.DictReader(open(f"{out}/timeseries.csv")))
    summary = json.load(open(f"{out}/summary.json"))
    strain = [float(r["strain"]) for r in rows]
    fig, ax = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    for a, key, label in ((ax[0], "q_over_p", "q/p"), (ax[1], "solid_fraction", "solid fraction ν")):
        a.plot(strain, [float(r[key]) for r in rows], lw=0.6, color="tab:blue")
        m = summary[key]
        a.axhline(m["mean"], color="tab:red", lw=1, label=f"steady state {m['mean']:.4f} ± {m['std']:.4f}")
        a.axvspan(summary["averaged_from_strain"], max(strain), color="0.9", zorder=-1)
        a.set_ylabel(label)
        a.legend(loc="lower right")
    ax[2].semilogy(strain, [max(float(r["natural_map_error"]), 1e-16) for r in rows], lw=0.5, label="natural-map error")
    ax[2].semilogy(strain, [float(r["max_overlap"]) for r in rows], lw=0.5, label="max overlap / d")
    ax[2].set_xlabel("shear strain γ")
    ax[2].legend(loc="upper right")
    fig.suptitle(
        f"gouge-shear: {summary['particles']} disks, μs = {summary['mu_s']}, μr = {summary['mu_r']}, "
        f"I = {summary['inertial_number']['mean']:.1e}")
    fig.tight_layout()
    fig.savefig(f"{out}/shear.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_shear.py OUTDIR")
    main(sys.argv[1])
