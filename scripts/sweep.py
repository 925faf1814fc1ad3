#!/usr/bin/python3
"""Runs gouge-shear over a grid of solver settings and draws the stability map
(docs/stability.md) and the speed-accuracy chart of the shear cell
(docs/performance.md).

Usage: scripts/sweep.py --exe GOUGE_SHEAR --out DIR [--jobs 2] [--particles 200]
                        [--map-particles 120] [--strain 0.4] [--materials disk0,disk01,...]
                        [--plot-only]

Grid, for each material (disks with mu_r = 0, 0.1, 0.5; octagons, squares,
triangles): strain per step (the time step at the fixed inertial number) in
{1e-4, 2e-4 (the default), 8e-4, 3.2e-3}, NLGS tolerance in {1e-2, 1e-3, 1.666e-4, 2e-5},
iteration cap in {100, 2000}, theta = 0.5; plus theta = 1 at the default
tolerance and cap. The chart's materials (disks with mu_r = 0 and 0.1,
octagons; --particles) get the whole grid; the others (--map-particles)
skip the smallest step, the costliest runs. Each run's outcome, worst first:
  diverged     the run stopped on a failure check (NaN, overlap > 0.5 d,
               a particle out of the cell): status "failed";
  energy       the kinetic energy grows: mean over the last quarter of the
               strain > 4 x the mean over the middle half (1/4 to 3/4);
  penetration  the largest overlap exceeds 1 % of d;
  cap          fewer than 90 % of the steps converged (the cap was hit);
  converged    otherwise.
Runs already done (DIR/runs/NAME/summary.json) are skipped: the same command
continues an interrupted sweep. Writes DIR/runs.csv, DIR/stability.png,
DIR/stability.md, DIR/speed_accuracy.png and DIR/pareto.md. In the chart the
defaults are a red star; the dotted line of the q/p panels is half the
reference run's standard deviation of q/p, about the noise of a run's mean.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MATERIALS = {
    "disk0": ("disks, mu_r = 0", ["--shape", "disk", "--mu-r", "0"]),
    "disk01": ("disks, mu_r = 0.1", ["--shape", "disk", "--mu-r", "0.1"]),
    "disk05": ("disks, mu_r = 0.5", ["--shape", "disk", "--mu-r", "0.5"]),
    "octagon": ("octagons", ["--shape", "polygon", "--sides", "8"]),
    "square": ("squares", ["--shape", "polygon", "--sides", "4"]),
    "triangle": ("triangles", ["--shape", "polygon", "--sides", "3"]),
}
STEPS = [1e-4, 2e-4, 8e-4, 3.2e-3]
TOLS = [1e-2, 1e-3, 1.666e-4, 2e-5]
CAPS = [100, 2000]
DEFAULT_TOL, DEFAULT_CAP = 1.666e-4, 2000
ORDER = ["converged", "cap", "penetration", "energy", "diverged"]
STYLE = {
    "converged": dict(marker="o", color="tab:green"),
    "cap": dict(marker="s", color="tab:orange"),
    "penetration": dict(marker="v", color="tab:purple"),
    "energy": dict(marker="^", color="tab:red"),
    "diverged": dict(marker="X", color="black"),
}


CHART = ("disk0", "disk01", "octagon")  # the materials of the speed-accuracy chart: the full grid


def grid(materials):
    for m in materials:
        # the map's other materials skip the smallest step (the costliest runs; it is the chart's reference)
        for sps in (STEPS if m in CHART else STEPS[1:]):
            for tol in TOLS:
                for cap in CAPS:
                    yield dict(material=m, sps=sps, tol=tol, cap=cap, theta=0.5)
            yield dict(material=m, sps=sps, tol=DEFAULT_TOL, cap=DEFAULT_CAP, theta=1.0)


def name(c):
    return f"{c['material']}_sps{c['sps']:g}_tol{c['tol']:g}_cap{c['cap']}_theta{c['theta']:g}"


def run(exe, out, c, particles, strain):
    d = os.path.join(out, "runs", name(c))
    summary = os.path.join(d, "summary.json")
    resume = []
    if os.path.exists(summary):
        with open(summary) as f:
            status = json.load(f).get("status")
        if status != "interrupted":
            return name(c), "skipped"
        resume = ["--resume"]  # stopped by a signal: continue from its checkpoint
    elif os.path.isdir(d):
        shutil.rmtree(d)  # killed without a trace: start again
    cmd = [exe] + resume + ["--particles", str(particles), "--strain", str(strain), "--strain-per-step", f"{c['sps']:g}",
           "--tol", f"{c['tol']:g}", "--max-iter", str(c["cap"]), "--theta", f"{c['theta']:g}",
           "--max-overlap", "0.5", "--max-unconverged-steps", "0", "--checkpoint-every", "0", "--quiet",
           "--out", d] + MATERIALS[c["material"]][1]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if not os.path.exists(summary):
        raise RuntimeError(f"{name(c)}: exit {p.returncode} without summary.json: {p.stderr.strip()}")
    return name(c), f"exit {p.returncode}"


def outcome(s):
    if s.get("status") == "failed":
        return "diverged"
    growth = s.get("kinetic_energy_growth")
    if growth is not None and growth > 4.0:
        return "energy"
    if s["max_overlap"] > 0.01:
        return "penetration"
    if s["converged_fraction"] < 0.9:
        return "cap"
    return "converged"


def collect(out, materials):
    rows = []
    for c in grid(materials):
        path = os.path.join(out, "runs", name(c), "summary.json")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            s = json.load(f)
        strain = max(s.get("strain", 0.0), 1e-12)

        def num(x):  # JSON null (a NaN written by gouge-shear) -> nan
            return float("nan") if x is None else x

        updates = s["iterations_per_step"] * s["contacts_per_step"] * s["steps"]
        rows.append(dict(
            c, outcome=outcome(s), status=s.get("status"), message=s.get("message", ""),
            q_over_p=num(s["q_over_p"]["mean"]), q_over_p_std=num(s["q_over_p"]["std"]),
            solid_fraction=num(s["solid_fraction"]["mean"]), max_overlap=num(s["max_overlap"]),
            natural_map_error=num(s["natural_map_error"]["mean"] if isinstance(s["natural_map_error"], dict)
                                  else s["natural_map_error"]),
            converged_fraction=s["converged_fraction"], iterations_per_step=s["iterations_per_step"],
            kinetic_energy_growth=s.get("kinetic_energy_growth"), strain=strain,
            updates_per_strain=updates / strain, seconds_per_strain=s["step_seconds"] / strain))
    # deviation of q/p from the material's reference (smallest step, tightest tolerance, largest cap)
    for m in materials:
        ref = [r for r in rows if r["material"] == m and r["sps"] == STEPS[0] and r["tol"] == TOLS[-1]
               and r["cap"] == CAPS[-1] and r["theta"] == 0.5]
        for r in rows:
            if r["material"] == m:
                r["q_over_p_deviation"] = abs(r["q_over_p"] - ref[0]["q_over_p"]) if ref else float("nan")
    return rows


def write_csv(out, rows):
    if not rows:
        return
    keys = list(rows[0].keys())
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)


def stability_figure(out, rows, materials):
    fig, axes = plt.subplots(2, len(materials), figsize=(3.0 * len(materials), 6.0), sharex=True, sharey=True,
                             squeeze=False)
    for col, m in enumerate(materials):
        for row_i, cap in enumerate(CAPS):
            ax = axes[row_i][col]
            for r in rows:
                if r["material"] != m or r["cap"] != cap or r["theta"] != 0.5:
                    continue
                ax.scatter(r["sps"], r["tol"], s=70, **STYLE[r["outcome"]])
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title(f"{MATERIALS[m][0]}\ncap {cap}", fontsize=9)
            if row_i == 1:
                ax.set_xlabel("strain per step")
            if col == 0:
                ax.set_ylabel("tolerance")
    handles = [plt.Line2D([], [], linestyle="", markersize=8, **STYLE[o]) for o in ORDER]
    fig.legend(handles, ORDER, loc="lower center", ncol=len(ORDER), frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(os.path.join(out, "stability.png"), dpi=110)
    plt.close(fig)


def stability_table(out, rows, materials):
    lines = ["| material | strain/step | tol | cap | theta | outcome | q/p | nu | max overlap/d | converged | KE growth |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["material"] not in materials:
            continue
        ke = r["kinetic_energy_growth"]
        lines.append(f"| {MATERIALS[r['material']][0]} | {r['sps']:g} | {r['tol']:g} | {r['cap']} | {r['theta']:g} | "
                     f"{r['outcome']} | {r['q_over_p']:.3f} | {r['solid_fraction']:.4f} | {r['max_overlap']:.4f} | "
                     f"{r['converged_fraction']:.2f} | {ke if ke is None else format(ke, '.2f')} |")
    with open(os.path.join(out, "stability.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


def pareto(points):
    """Indices of the points no other point beats in both cost and error (lower is better)."""
    front = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c and e2 <= e) and (c2 < c or e2 < e) for j, (c2, e2) in enumerate(points) if j != i):
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def speed_accuracy(out, rows, materials):
    chart = [m for m in ("disk0", "disk01", "octagon") if m in materials]
    measures = [("q_over_p_deviation", "|q/p - q/p_ref|"), ("max_overlap", "largest overlap / d"),
                ("natural_map_error", "natural-map error (mean)")]
    fig, axes = plt.subplots(len(chart), len(measures), figsize=(4.2 * len(measures), 3.4 * len(chart)),
                             squeeze=False)
    md = ["| material | accuracy measure | Pareto front (strain/step, tol, cap, theta: updates per unit strain -> value) |",
          "|---|---|---|"]
    for i, m in enumerate(chart):
        sel = [r for r in rows if r["material"] == m and r["outcome"] != "diverged"]
        for k, (key, label) in enumerate(measures):
            ax = axes[i][k]
            pts = [(r["updates_per_strain"], r[key]) for r in sel]
            ok = [j for j, (c, e) in enumerate(pts) if c > 0 and e is not None and math.isfinite(e) and e > 0]
            pts_ok = [pts[j] for j in ok]
            for j in ok:
                r = sel[j]
                ax.scatter(r["updates_per_strain"], r[key], s=30, **STYLE[r["outcome"]], alpha=0.7)
            front = [ok[j] for j in pareto(pts_ok)]
            ax.plot([pts[j][0] for j in front], [pts[j][1] for j in front], "k--", lw=1)
            for j in front:
                r = sel[j]
                ax.annotate(f"{r['sps']:g}/{r['tol']:g}/{r['cap']}" + ("/th1" if r["theta"] == 1.0 else ""),
                            (r["updates_per_strain"], r[key]), fontsize=6)
            for j in ok:  # the defaults: a red star
                r = sel[j]
                if r["sps"] == 2e-4 and r["tol"] == DEFAULT_TOL and r["cap"] == DEFAULT_CAP and r["theta"] == 0.5:
                    ax.scatter(r["updates_per_strain"], r[key], s=160, marker="*", color="red", zorder=5)
            if key == "q_over_p_deviation":  # the mean's own noise: about half the reference run's std
                ref = [r for r in sel if r["sps"] == STEPS[0] and r["tol"] == TOLS[-1] and r["cap"] == CAPS[-1]
                       and r["theta"] == 0.5]
                if ref and math.isfinite(ref[0]["q_over_p_std"]):
                    ax.axhline(0.5 * ref[0]["q_over_p_std"], color="grey", lw=0.8, ls=":")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("contact updates per unit strain")
            ax.set_ylabel(label)
            ax.set_title(MATERIALS[m][0], fontsize=9)
            md.append(f"| {MATERIALS[m][0]} | {label} | " + "; ".join(
                f"{sel[j]['sps']:g}, {sel[j]['tol']:g}, {sel[j]['cap']}, {sel[j]['theta']:g}: "
                f"{sel[j]['updates_per_strain']:.3g} -> {sel[j][key]:.3g}" for j in front) + " |")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "speed_accuracy.png"), dpi=110)
    plt.close(fig)
    with open(os.path.join(out, "pareto.md"), "w") as f:
        f.write("\n".join(md) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", help="gouge-shear executable")
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--particles", type=int, default=200, help="particles of the chart's materials")
    ap.add_argument("--map-particles", type=int, default=120, help="particles of the map's other materials")
    ap.add_argument("--strain", type=float, default=0.4)
    ap.add_argument("--materials", default=",".join(MATERIALS))
    ap.add_argument("--plot-only", action="store_true")
    a = ap.parse_args()
    materials = a.materials.split(",")
    for m in materials:
        if m not in MATERIALS:
            sys.exit(f"sweep: error: --materials: unknown material '{m}' (known: {', '.join(MATERIALS)})")
    if a.jobs < 1:
        sys.exit("sweep: error: --jobs must be at least 1")
    os.makedirs(os.path.join(a.out, "runs"), exist_ok=True)
    if not a.plot_only:
        if not a.exe or not os.access(a.exe, os.X_OK):
            sys.exit(f"sweep: error: --exe: '{a.exe}' is not an executable gouge-shear")
        cases = list(grid(materials))
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            futures = [pool.submit(run, a.exe, a.out, c, a.particles if c["material"] in CHART else a.map_particles,
                                   a.strain) for c in cases]
            for k, fut in enumerate(concurrent.futures.as_completed(futures), 1):
                n, what = fut.result()
                print(f"[{k}/{len(cases)}] {n}: {what}", flush=True)
    rows = collect(a.out, materials)
    write_csv(a.out, rows)
    stability_figure(a.out, rows, materials)
    stability_table(a.out, rows, materials)
    speed_accuracy(a.out, rows, materials)
    counts = {o: sum(r["outcome"] == o for r in rows) for o in ORDER}
    print(f"{len(rows)} runs: " + ", ".join(f"{v} {k}" for k, v in counts.items()))
    print(f"wrote {a.out}/runs.csv, stability.png, stability.md, speed_accuracy.png, pareto.md")


if __name__ == "__main__":
    main()
