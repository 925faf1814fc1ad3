#!/usr/bin/python3
"""A run's study measures against the convergence grid's rows (docs/performance.md).

Usage: scripts/against_reference.py --csv A.csv[,B.csv] SUMMARY.json [SUMMARY.json ...]

For each gouge-shear summary.json, its material (disk0: disks with mu_r = 0,
disk01: mu_r = 0.1, octagon, square) is looked up in the convergence CSVs of
scripts/convergence.py, and the run is set beside two of its rows: the
default settings (strain per step 2e-4, theta 0.5, beta 0.05, tolerance
1.666e-4) and the reference (the smallest step, the same theta, beta and
tolerance). Prints one CSV row per summary: the bulk q/p and nu (those of the
grid's rows; in a Lees-Edwards cell, the whole cell's) with their standard
errors, their distances in combined standard errors from both rows, and the
solver's cost (iterations per step, contact updates per unit strain) and
accuracy (mean natural-map error, largest overlap) beside the default's.
The CSVs carry no seed: give those of the summaries' seed. Where a CSV has no
smaller step than the default, the reference is the default row itself (a
note on standard error says so).
"""
import argparse
import csv
import json
import math
import sys


def material_of(j):
    if j["shape"] == "disk":
        return "disk0" if j["mu_r"] == 0.0 else ("disk01" if abs(j["mu_r"] - 0.1) < 1e-12 else None)
    return {8: "octagon", 4: "square"}.get(j.get("sides"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", required=True, help="convergence CSVs, comma-separated")
    ap.add_argument("summaries", nargs="+")
    a = ap.parse_args()
    rows = []
    for path in a.csv.split(","):
        try:
            with open(path, newline="") as f:
                rows += list(csv.DictReader(f))
        except OSError as e:
            sys.exit(f"against_reference.py: error: {path}: {e.strerror}")
    out = csv.writer(sys.stdout)
    out.writerow(["summary", "material", "q_over_p", "q_over_p_sem", "solid_fraction", "solid_fraction_sem",
                  "q_se_from_default", "nu_se_from_default", "q_se_from_reference", "nu_se_from_reference",
                  "iterations_per_step", "default_iterations_per_step", "updates_per_strain",
                  "default_updates_per_strain", "natural_map_error", "default_natural_map_error", "max_overlap",
                  "default_max_overlap"])
    for path in a.summaries:
        try:
            with open(path) as f:
                j = json.load(f)
            m = material_of(j)
        except (OSError, ValueError, KeyError) as e:
            sys.exit(f"against_reference.py: error: {path}: not a gouge-shear summary ({e})")
        mine = [r for r in rows if r["material"] == m and float(r["theta"]) == 0.5 and float(r["beta"]) == 0.05
                and float(r["tol"]) == 1.666e-4]
        default = [r for r in mine if float(r["step"]) == 2e-4]
        if not default:
            sys.exit(f"against_reference.py: error: {path}: no default row of {m} in {a.csv}")
        reference = min(mine, key=lambda r: float(r["step"]))
        if reference is default[0]:
            print(f"against_reference.py: note: {path}: no smaller step than the default: the reference is the default",
                  file=sys.stderr)
        b = j["bulk"]  # the grid's measures (scripts/convergence.py reads the same; the whole cell in Lees-Edwards)
        q, qs = b["q_over_p"]["mean"], b["q_over_p"]["sem"]
        nu, nus = b["solid_fraction"]["mean"], b["solid_fraction"]["sem"]

        def se(x, s, r, key):
            return (x - float(r[key])) / math.hypot(s, float(r[key + "_sem"]))

        d = default[0]
        updates = j["contact_updates_per_second"] * j["step_seconds"] / max(j["strain"], 1e-12)
        out.writerow([path, m, f"{q:.4f}", f"{qs:.4f}", f"{nu:.4f}", f"{nus:.4f}",
                      f"{se(q, qs, d, 'q_over_p'):.2f}", f"{se(nu, nus, d, 'solid_fraction'):.2f}",
                      f"{se(q, qs, reference, 'q_over_p'):.2f}", f"{se(nu, nus, reference, 'solid_fraction'):.2f}",
                      f"{j['iterations_per_step']:.1f}", f"{float(d['iterations_per_step']):.1f}", f"{updates:.4g}",
                      f"{float(d['cost_updates_per_strain']):.4g}", f"{j['natural_map_error']['mean']:.4g}",
                      f"{float(d['natural_map_error']):.4g}", f"{j['max_overlap']:.4f}", f"{float(d['max_overlap']):.4f}"])


if __name__ == "__main__":
    main()
