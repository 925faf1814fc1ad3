#!/usr/bin/python3
"""Cost against accuracy on the Siconos fc2d problems: gouge-fc2d with each
solver at tolerances 1e-4 ... 1e-12; writes CSV and a chart with each
problem's Pareto front.

Usage: scripts/fc2d_chart.py --exe GOUGE_FC2D --data DIR --csv OUT.csv --png OUT.png
                             [--commit C] [--machine M] [--repeat 3]
Each (problem, solver, tolerance) is timed --repeat times; the fastest is kept.
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SOLVERS = ["nlgs", "nlgs-newton"]
TOLS = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12]


def pareto(points):
    front = [i for i, (c, e) in enumerate(points)
             if not any(c2 <= c and e2 <= e and (c2 < c or e2 < e) for j, (c2, e2) in enumerate(points) if j != i)]
    return sorted(front, key=lambda i: points[i][0])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--commit", default="unknown")
    ap.add_argument("--machine", default="unknown")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--max-iter", type=int, default=20000)
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.data, "*.dat")))
    if not files:
        sys.exit(f"fc2d_chart: error: no .dat problem in {a.data}")
    rows = []
    for f in files:
        for solver in SOLVERS:
            for tol in TOLS:
                best = None
                for _ in range(a.repeat):
                    p = subprocess.run([a.exe, f, "--solver", solver, "--tol", f"{tol:g}", "--max-iter",
                                        str(a.max_iter)], capture_output=True, text=True)
                    if p.returncode not in (0, 1):
                        sys.exit(f"fc2d_chart: error: {os.path.basename(f)}: exit {p.returncode}: {p.stderr.strip()}")
                    j = json.loads(p.stdout.strip().splitlines()[-1])
                    if best is None or j["seconds"] < best["seconds"]:
                        best = j
                rows.append(dict(commit=a.commit, machine=a.machine, problem=os.path.basename(f)[:-4],
                                 contacts=best["contacts"], solver=solver, tolerance=tol,
                                 iterations=best["iterations"], seconds=best["seconds"],
                                 error=best.get("relative_error", best["error"]), converged=best["converged"]))
                print(f"{rows[-1]['problem']} {solver} tol {tol:g}: {best['seconds']:.3g} s, "
                      f"error {rows[-1]['error']:.3g}", flush=True)
    with open(a.csv, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    problems = sorted({r["problem"] for r in rows})
    cols = 4
    fig, axes = plt.subplots((len(problems) + cols - 1) // cols, cols, figsize=(4 * cols, 3.2 * ((len(problems) + cols - 1) // cols)),
                             squeeze=False)
    for k, prob in enumerate(problems):
        ax = axes[k // cols][k % cols]
        sel = [r for r in rows if r["problem"] == prob]
        for solver, style in zip(SOLVERS, ["o", "s"]):
            pts = [r for r in sel if r["solver"] == solver]
            ax.plot([max(r["seconds"], 1e-7) for r in pts], [max(r["error"], 1e-17) for r in pts], style + "-",
                    label=solver, alpha=0.7)
        pts = [(max(r["seconds"], 1e-7), max(r["error"], 1e-17)) for r in sel]
        front = pareto(pts)
        ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "k--", lw=1, label="Pareto front")
        ax.axhline(1e-8, color="grey", lw=0.5)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(f"{prob} ({sel[0]['contacts']} contacts)", fontsize=7)
        ax.set_xlabel("seconds")
        ax.set_ylabel("relative error")
        if k == 0:
            ax.legend(fontsize=6)
    for k in range(len(problems), axes.shape[0] * cols):
        axes[k // cols][k % cols].axis("off")
    fig.tight_layout()
    fig.savefig(a.png, dpi=100)
    print(f"wrote {a.csv} and {a.png}")


if __name__ == "__main__":
    main()
