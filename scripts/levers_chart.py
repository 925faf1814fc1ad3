#!/usr/bin/python3
"""Cost against accuracy per lever of the solver (docs/performance.md, "The levers on one chart").

Usage: scripts/levers_chart.py [--out docs/figures] [--csv benchmarks/results/levers_cost_accuracy.csv]

Every whole run of 1000 particles in the Lees-Edwards cell to gamma = 1.5,
seed 1, that a lever of the solver made and that the repository keeps (the
convergence grid's CSVs in docs/accuracy, the alert-distance and
skipping pairs in benchmarks/results, the NNCG and relaxation summaries in
docs/accuracy), as one point: cost, contact updates per unit strain, against
the accuracy measure of docs/accuracy.md, the distance of q/p and of nu from
the material's reference run (the grid's smallest step, 5e-5, at the default
theta, beta and tolerance) in combined standard errors. One marker per
lever, one colour per material. Runs of other seeds, of the wall cell or of
shorter strains have no reference of their own and are left out (the docs
say where they are). Writes levers_cost_accuracy.png into --out and the
points into --csv.
"""
import argparse
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from against_reference import material_of  # noqa: E402  (a summary's material, as the grid names it)
from convergence import DEFAULT, accuracy_axes, varied_settings  # noqa: E402  (the grid's defaults, levers and panels)

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
GRID = ["docs/accuracy/convergence.csv", "docs/accuracy/convergence_rolling_polygons.csv"]
MATERIALS = {"disk0": ("disks, μ_r = 0", "tab:blue"), "disk01": ("disks, μ_r = 0.1", "tab:green"),
             "octagon": ("octagons", "tab:orange"), "square": ("squares", "tab:red")}
LEVERS = {  # name: (marker, label)
    "default": ("*", "the defaults (Δγ 2e-4, tol 1.666e-4, alert 0.02 d)"),
    "default_other": ("*", "the defaults, run at ab452ca (hollow)"),
    "step": ("o", "step Δγ"),
    "theta": ("s", "θ"),
    "beta": ("^", "overlap correction β"),
    "tol": ("D", "tolerance"),
    "step+tol": ("P", "smaller step, looser tolerance"),
    "alert": ("X", "larger alert distance (0.04, 0.08 d)"),
    "skip_open": ("v", "--skip-open 64"),
    "nncg": ("h", "--conjugate-gradient (NNCG)"),
    "relaxation": ("<", "--relaxation 0.8, tol 2e-4"),
}


def read_csv(path):
    try:
        with open(os.path.join(ROOT, path), newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"levers_chart.py: error: {path}: {e.strerror}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "figures"))
    ap.add_argument("--csv", default=os.path.join(ROOT, "benchmarks", "results", "levers_cost_accuracy.csv"))
    a = ap.parse_args()

    grid = [dict(r, source=path) for path in GRID for r in read_csv(path) if r["status"] == "completed"]
    grid += [dict(r, source="docs/accuracy/convergence_step_tol.csv")
             for r in read_csv("docs/accuracy/convergence_step_tol.csv") if r["status"] == "completed" and r["seed"] == "1"]
    f = lambda r, k: float(r[k])
    reference = {}
    for r in grid:
        if all(math.isclose(f(r, k), DEFAULT[k]) for k in ("theta", "beta", "tol")) and math.isclose(f(r, "step"), 5e-5):
            reference[r["material"]] = r
    points = []  # (material, lever, label, cost, q, q_sem, nu, nu_sem, source, commit)
    for r in grid:
        varied, lever = varied_settings(r)
        if r is reference.get(r["material"]):
            continue  # the reference itself: distance 0 by definition
        label = f"Δγ {f(r, 'step'):g}" + "".join(
            f" {k} {f(r, k):g}" for k in ("theta", "beta", "tol") if k in varied)
        points.append((r["material"], lever, label, f(r, "cost_updates_per_strain"), f(r, "q_over_p"),
                       f(r, "q_over_p_sem"), f(r, "solid_fraction"), f(r, "solid_fraction_sem"), r["source"],
                       "see docs/accuracy.md"))
    alert = read_csv("benchmarks/results/alert_distance.csv")
    skipping = read_csv("benchmarks/results/skip_open_pairs.csv")
    # the machine of the sources that record one
    MACHINE = {src: "; ".join(sorted({r["machine"] for r in rows}))
               for src, rows in (("benchmarks/results/alert_distance.csv", alert),
                                 ("benchmarks/results/skip_open_pairs.csv", skipping))}
    for r in alert:
        if r["seed"] == "1" and r["status"] == "completed" and float(r["alert"]) > 0.02:
            points.append((r["material"], "alert", f"Δγ {float(r['strain_per_step']):g} alert {float(r['alert']):g}",
                           f(r, "contact_updates_per_strain"), f(r, "q_over_p"), f(r, "q_over_p_sem"),
                           f(r, "solid_fraction"), f(r, "solid_fraction_sem"),
                           "benchmarks/results/alert_distance.csv", r["commit"]))
    for r in skipping:
        if r["seed"] == "1" and r["cell"] == "lees-edwards":
            # S = 0: the defaults' run of that commit (for disks with mu_r = 0 the same trajectory as the
            # alert runs' default), another realisation than the grid's
            points.append((r["material"], "skip_open" if r["skip_open"] != "0" else "default_other",
                           f"skip {r['skip_open']} ({r['commit']})", f(r, "contact_updates_per_strain"),
                           f(r, "q_over_p"), f(r, "q_over_p_sem"), f(r, "solid_fraction"),
                           f(r, "solid_fraction_sem"), "benchmarks/results/skip_open_pairs.csv", r["commit"]))
    for name, lever in [("nncg_le1000_disk0", "nncg"), ("nncg_le1000_disk01", "nncg"),
                        ("relaxation_0.8_le1000_disk0", "relaxation"), ("relaxation_0.8_le1000_disk01", "relaxation"),
                        ("relaxation_0.8_le1000_octagon", "relaxation")]:
        path = os.path.join(ROOT, "docs", "accuracy", name + ".summary.json")
        try:
            with open(path) as fh:
                j = json.load(fh)
        except (OSError, ValueError) as e:
            sys.exit(f"levers_chart.py: error: {path}: {e}")
        if j["cell"] != "lees-edwards" or j["seed"] != 1 or j["particles"] != 1000:
            sys.exit(f"levers_chart.py: error: {path}: not a 1000-particle Lees-Edwards run of seed 1")
        cost = j["contact_updates_per_second"] * j["step_seconds"] / max(j["strain"], 1e-12)
        points.append((material_of(j), lever, name, cost, j["q_over_p"]["mean"], j["q_over_p"]["sem"],
                       j["solid_fraction"]["mean"], j["solid_fraction"]["sem"],
                       f"docs/accuracy/{name}.summary.json", "see docs/performance.md"))

    rows = []
    for m, lever, label, cost, q, qs, nu, nus, source, commit in points:
        ref = reference.get(m)
        if ref is None:
            continue
        dq = (q - f(ref, "q_over_p")) / math.hypot(qs, f(ref, "q_over_p_sem"))
        dnu = (nu - f(ref, "solid_fraction")) / math.hypot(nus, f(ref, "solid_fraction_sem"))
        rows.append(dict(material=m, lever=lever, run=label, updates_per_strain=f"{cost:.4g}",
                         q_over_p=f"{q:.4f}", q_over_p_sem=f"{qs:.4f}", q_se_from_reference=f"{dq:+.2f}",
                         solid_fraction=f"{nu:.4f}", solid_fraction_sem=f"{nus:.4f}", nu_se_from_reference=f"{dnu:+.2f}",
                         source=source, commit=commit, machine=MACHINE.get(source, "not recorded")))
    with open(a.csv, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    import matplotlib.pyplot as plt  # the Agg backend: convergence.py chose it
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.8), sharex=True)
    for r in rows:
        marker = LEVERS[r["lever"]][0]
        colour = MATERIALS[r["material"]][1]
        hollow = r["lever"] == "default_other"
        for axis, key in zip(ax, ["q_se_from_reference", "nu_se_from_reference"]):
            axis.scatter([float(r["updates_per_strain"])], [abs(float(r[key]))], marker=marker,
                         facecolors="none" if hollow else colour, edgecolors=colour if hollow else "k",
                         s=90 if r["lever"].startswith("default") else 40, linewidths=1.2 if hollow else 0.4)
    accuracy_axes(ax)
    used = {r["lever"] for r in rows}
    handles = [plt.Line2D([], [], ls="", marker=m, color="0.6", markeredgecolor="k",
                          markerfacecolor="none" if k == "default_other" else "0.6",
                          markersize=9 if k.startswith("default") else 6)
               for k, (m, _) in LEVERS.items() if k in used]
    labels = [lab for k, (_, lab) in LEVERS.items() if k in used]
    for lab, colour in MATERIALS.values():
        handles.append(plt.Line2D([], [], ls="", marker="o", color=colour))
        labels.append(lab)
    fig.legend(handles, labels, loc="center right", fontsize=7, frameon=False)
    fig.suptitle("Solver levers: 1000 particles, Lees–Edwards, γ = 1.5, seed 1; reference Δγ = 5e-5; "
                 "dotted 1, dashed 2 standard errors", fontsize=9)
    fig.tight_layout(rect=(0, 0, 0.75, 0.96))
    os.makedirs(a.out, exist_ok=True)
    fig.savefig(os.path.join(a.out, "levers_cost_accuracy.png"), dpi=110)
    print(f"levers_chart.py: {len(rows)} runs -> {os.path.join(a.out, 'levers_cost_accuracy.png')}, {a.csv}")


if __name__ == "__main__":
    main()
