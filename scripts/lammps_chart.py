#!/usr/bin/python3
"""Cost against accuracy of gouge and LAMMPS (benchmarks/results/lammps.csv,
written by scripts/lammps_compare.py): wall seconds per unit strain against the
mean and the largest overlap, and against the distance of q/p and nu from the converged
reference of docs/accuracy.md (gouge's Lees-Edwards cell at a strain step of
5e-5), in combined standard errors. The dashed lines join each code's Pareto
front (no run both cheaper and more accurate)."""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# docs/accuracy/convergence.csv and convergence_rolling_polygons.csv, the 5e-5 rows
REFERENCE = {0.0: dict(q_over_p=(0.28413, 0.00849), solid_fraction=(0.82419, 0.00115)),
             0.1: dict(q_over_p=(0.46775, 0.00701), solid_fraction=(0.79808, 0.00121))}


def cost(r):
    """CPU seconds per unit strain where recorded (robust to a shared machine), else wall seconds."""
    return float(r["cpu_seconds_per_strain"]) if r.get("cpu_seconds_per_strain") else float(r["seconds_per_strain"])


def front(points):
    """The Pareto front of (cost, error) points: sorted by cost, each less in error than all cheaper."""
    out, best = [], math.inf
    for c, e in sorted(points):
        if e < best:
            out.append((c, e))
            best = e
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--md", help="also write the table of the runs (Markdown) here")
    args = ap.parse_args()
    rows = list(csv.DictReader(open(args.csv)))
    if args.md:
        with open(args.md, "w") as f:
            f.write("| μ_r | code | setting | s per unit strain (wall, CPU) | q/p | ν | σ_yy | mean overlap / d | largest / d | q/p, ν from the reference (SE) |\n")
            f.write("|---|---|---|---:|---|---|---:|---:|---:|---|\n")
            for r in sorted(rows, key=lambda r: (float(r["mu_r"]), r["code"], cost(r))):
                ref = REFERENCE[float(r["mu_r"])]
                d = [abs(float(r[k]) - ref[k][0]) / math.hypot(float(r[k + "_sem"]), ref[k][1])
                     for k in ("q_over_p", "solid_fraction")]
                f.write(f"| {float(r['mu_r']):g} | {r['code']} | {r['knob']} | {float(r['seconds_per_strain']):.1f}, "
                        f"{(format(float(r['cpu_seconds_per_strain']), '.1f') if r.get('cpu_seconds_per_strain') else '–')} | "
                        f"{float(r['q_over_p']):.3f} ± {float(r['q_over_p_sem']):.3f} | "
                        f"{float(r['solid_fraction']):.4f} ± {float(r['solid_fraction_sem']):.4f} | "
                        f"{float(r['sigma_yy']):.3f} | {float(r['mean_overlap']):.1e} | {float(r['max_overlap']):.1e} | "
                        f"{d[0]:.1f}, {d[1]:.1f} |\n")
        print(f"wrote {args.md}")
    fig, grid = plt.subplots(2, 2, figsize=(13, 9.5))
    axes = grid.ravel()
    panels = [("mean_overlap", "mean overlap of touching pairs / d"),
              ("max_overlap", "largest overlap / d (snapshots of the second half)"),
              ("q_over_p", "|q/p - reference| / combined SE"),
              ("solid_fraction", "|nu - reference| / combined SE")]
    colours = {0.0: "tab:blue", 0.1: "tab:red"}
    markers = {"gouge": "o", "lammps": "s"}
    for ax, (key, label) in zip(axes, panels):
        series = {}
        for r in rows:
            mu_r = float(r["mu_r"])
            c = cost(r)
            if key.endswith("overlap"):
                err = float(r[key])
            else:
                ref, ref_se = REFERENCE[mu_r][key]
                err = abs(float(r[key]) - ref) / math.hypot(float(r[key + "_sem"]), ref_se)
            series.setdefault((r["code"], mu_r), []).append((c, err, r["knob"]))
        for (code, mu_r), pts in sorted(series.items()):
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], marker=markers[code], color=colours[mu_r],
                       facecolors="none" if code == "lammps" else colours[mu_r],
                       label=f"{code}, mu_r = {mu_r:g}")
            f = front([(p[0], p[1]) for p in pts])
            ax.plot([p[0] for p in f], [p[1] for p in f], "--", color=colours[mu_r], lw=0.8)
            for c, e, knob in pts:
                ax.annotate(knob, (c, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        if key.endswith("overlap"):
            ax.set_yscale("log")
            if key == "max_overlap":
                ax.axhline(0.01, color="grey", lw=0.6, ls=":")
        else:
            ax.axhline(1.0, color="grey", lw=0.6, ls=":")
        ax.set_xlabel("CPU seconds per unit strain (one core; wall seconds where CPU was not recorded)")
        ax.set_ylabel(label)
    axes[0].legend(fontsize=7)
    fig.suptitle("1000 disks, Lees-Edwards cell, I = 1e-3: gouge (NSCD) against LAMMPS (soft DEM)")
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
