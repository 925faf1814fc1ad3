#!/usr/bin/python3
"""Convergence of the study's bulk measures in the numerical parameters
(docs/accuracy.md).

Usage: scripts/convergence.py --exe GOUGE_SHEAR --out DIR [--jobs 1]
                              [--particles 1000] [--strain 1.5]
                              [--materials disk0,disk01,octagon,square]
                              [--cell lees-edwards] [--only I,J,...] [--plot-only]
                              [--seed 1] [--reference-csv A.csv,B.csv]

For each material, one parameter is varied at a time about the defaults
(strain per step 2e-4, theta 0.5, overlap correction beta 0.05, tolerance
1.666e-4):
  strain per step  4e-4, 2e-4, 1e-4, 5e-5      (the time step h at fixed I)
  theta            0.5, 0.75, 1                 at 2e-4 and at 5e-5
  beta             0, 0.05, 0.2
  tolerance        1e-3, 1.666e-4, 2e-5
  step and tolerance together  (1e-4, 1e-3), (5e-5, 1e-3), (1e-4, 5e-4)
The solver's cap is 4000 iterations and a run is not stopped when it sits at
the cap (a tolerance out of reach is a point of the study, not a failure).
Every run reads its bulk measures and their standard errors (block
averaging over the last half of the strain) from summary.json. Runs already
done (DIR/runs/NAME/summary.json) are skipped: the same command continues.
Writes DIR/convergence.csv (one row per run), DIR/convergence.png (each
measure against each parameter, error bars of two standard errors) and
DIR/convergence.md (the table). The reference of a material is its run at the
smallest step it has, theta 0.5, default beta and tolerance; `within_1se` says
whether a run's q/p and nu lie within one combined standard error of it.
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep import MATERIALS as SWEEP_MATERIALS  # noqa: E402  (the same materials as the stability map)

MATERIALS = {k: SWEEP_MATERIALS[k] for k in ("disk0", "disk01", "octagon", "square")}
DEFAULT = {"step": 2e-4, "theta": 0.5, "beta": 0.05, "tol": 1.666e-4}
MEASURES = [("q_over_p", "q/p"), ("solid_fraction", "ν"), ("coordination", "z"), ("a_c", "a_c"), ("a_n", "a_n"),
            ("a_t", "a_t"), ("alpha", "α"), ("beta_pdf", "β (PDF)")]


def grid():
    """(name, settings) of every run of one material."""
    runs = []
    for step in [4e-4, 2e-4, 1e-4, 5e-5]:
        runs.append(dict(DEFAULT, step=step))
    for step in [2e-4, 5e-5]:
        for theta in [0.75, 1.0]:
            runs.append(dict(DEFAULT, step=step, theta=theta))
    for beta in [0.0, 0.2]:
        runs.append(dict(DEFAULT, beta=beta))
    for tol in [1e-3, 2e-5]:
        runs.append(dict(DEFAULT, tol=tol))
    # the two levers together (issue 13): a smaller step with a looser solve
    for step, tol in [(1e-4, 1e-3), (5e-5, 1e-3), (1e-4, 5e-4)]:
        runs.append(dict(DEFAULT, step=step, tol=tol))
    return runs


def pm(value, sem):
    """'value ± sem' with two decimals, or the value alone when it has no standard error."""
    return f"{value:.2f}" if math.isnan(sem) else f"{value:.2f} ± {sem:.2f}"


def reference(rows, material):
    """[the reference run of a material]: its smallest step at the other defaults
    (empty if it has none)."""
    mine = [r for r in rows if r["material"] == material and r["theta"] == DEFAULT["theta"] and
            r["beta"] == DEFAULT["beta"] and r["tol"] == DEFAULT["tol"] and r["status"] == "completed"]
    return [min(mine, key=lambda r: r["step"])] if mine else []


def run_name(material, r):
    return f"{material}_h{r['step']:g}_th{r['theta']:g}_b{r['beta']:g}_tol{r['tol']:g}"


def run_one(args, material, r):
    name = run_name(material, r)
    out = os.path.join(args.out, "runs", name)
    if os.path.exists(os.path.join(out, "summary.json")):
        return name, "skipped"
    cmd = [args.exe, "--particles", str(args.particles), "--strain", str(args.strain), "--cell", args.cell,
           "--strain-per-step", f"{r['step']:g}", "--theta", f"{r['theta']:g}", "--overlap-correction",
           f"{r['beta']:g}", "--tol", f"{r['tol']:g}", "--max-iter", "4000", "--max-unconverged-steps", "0", "--seed", str(args.seed), "--quiet",
           "--checkpoint-every", "5000", "--out", out] + MATERIALS[material][1]
    if os.path.exists(os.path.join(out, "checkpoint.bin")):
        cmd.append("--resume")
    with open(out + ".log", "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    return name, f"exit {rc}"


def read(args, material, r):
    path = os.path.join(args.out, "runs", run_name(material, r), "summary.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        j = json.load(f)
    if j["status"] == "interrupted":  # stopped by a signal: it can be resumed, and is not a point yet
        return None
    b = j["bulk"]
    row = {"seed": args.seed, "material": material, "step": r["step"], "theta": r["theta"], "beta": r["beta"], "tol": r["tol"],
           "status": j["status"], "particles": j["particles"], "cell": j.get("cell", "walls"),
           # the settings in force that the grid does not vary (summaries of older builds lack them: empty)
           **{k: j.get(k, "") for k in ("alert", "alert_sweep", "redetect", "overlap_per_step")},
           "wall_seconds": j["wall_seconds"], "iterations_per_step": j["iterations_per_step"],
           "max_overlap": j["max_overlap"], "natural_map_error": j["natural_map_error"]["mean"],
           "cost_updates_per_strain": j["contact_updates_per_second"] * j["step_seconds"] / max(j["strain"], 1e-12)}
    pairs = {"q_over_p": b["q_over_p"], "solid_fraction": b["solid_fraction"], "coordination": b["coordination"],
             "a_c": b["anisotropy"]["a_c"], "a_n": b["anisotropy"]["a_n"], "a_t": b["anisotropy"]["a_t"]}
    for k, v in pairs.items():  # a failed run's statistics may be null
        row[k] = v["mean"] if v["mean"] is not None else float("nan")
        row[k + "_sem"] = v["sem"] if v["sem"] is not None else float("nan")
    row["alpha"] = b["pdf"]["alpha"]
    row["beta_pdf"] = b["pdf"]["beta"]
    # standard errors by batch means (summaries of older gouge-shear builds have none)
    row["alpha_sem"] = b["pdf"].get("alpha_sem") if b["pdf"].get("alpha_sem") is not None else float("nan")
    row["beta_pdf_sem"] = b["pdf"].get("beta_sem") if b["pdf"].get("beta_sem") is not None else float("nan")
    return row


def read_csv_rows(path):
    """The rows of a convergence.csv, with its numbers as numbers."""
    if not os.path.exists(path):
        sys.exit(f"convergence.py: error: --reference-csv: no file '{path}'")
    out = []
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = {"material", "step", "theta", "beta", "tol", "status", "q_over_p", "solid_fraction"} - set(
            reader.fieldnames or [])
        if missing:
            sys.exit(f"convergence.py: error: --reference-csv '{path}' has no column {', '.join(sorted(missing))}")
        for r in reader:
            row = dict(r)
            for k, v in r.items():
                if k not in ("material", "status", "cell", "within_1se"):
                    try:
                        row[k] = float(v)
                    except ValueError:
                        row[k] = float("nan")
            out.append(row)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", default="build-release/examples/gouge-shear")
    ap.add_argument("--out", required=True)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--strain", type=float, default=1.5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cell", default="lees-edwards", choices=["walls", "lees-edwards"])
    ap.add_argument("--materials", default="disk0")
    ap.add_argument("--only", default="", help="run only these grid indices, in this order")
    ap.add_argument("--plot-only", action="store_true")
    ap.add_argument("--reference-csv", default="",
                    help="comma-separated convergence.csv files whose runs may serve as references "
                         "(e.g. the committed docs/accuracy/*.csv) when DIR has no finer run of a material")
    args = ap.parse_args()
    materials = args.materials.split(",")
    for m in materials:
        if m not in MATERIALS:
            sys.exit(f"convergence.py: error: unknown material '{m}' (known: {', '.join(MATERIALS)})")
    if args.jobs < 1:
        sys.exit("convergence.py: error: --jobs must be at least 1")
    g = grid()
    try:
        picked = [g[int(k)] for k in args.only.split(",")] if args.only else g
    except (ValueError, IndexError):
        sys.exit(f"convergence.py: error: --only takes grid indices 0..{len(g) - 1}, comma-separated: '{args.only}'")
    references = [r for path in filter(None, args.reference_csv.split(",")) for r in read_csv_rows(path)
                  if r.get("cell", args.cell) == args.cell and int(r.get("particles", args.particles)) == args.particles]
    os.makedirs(os.path.join(args.out, "runs"), exist_ok=True)
    if not args.plot_only:
        todo = [(m, r) for m in materials for r in picked]
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for k, (name, what) in enumerate(pool.map(lambda mr: run_one(args, *mr), todo)):
                print(f"[{k + 1}/{len(todo)}] {name}: {what}", flush=True)
    rows = [row for m in materials for r in grid() if (row := read(args, m, r)) is not None]
    if not rows:
        sys.exit("convergence.py: error: no finished run to collect")
    # the reference: the smallest step at the other defaults, here or in --reference-csv
    candidates = rows + references  # --reference-csv rows of the same cell and size
    for m in materials:
        ref = reference(candidates, m)
        for r in rows:
            if r["material"] != m:
                continue
            if not ref:
                r["within_1se"] = ""
                continue
            ok = r["status"] == "completed"  # a run its guard stopped is not a point
            r["reference_step"] = ref[0]["step"]
            for k in ["q_over_p", "solid_fraction"]:
                se = math.hypot(r[k + "_sem"], ref[0][k + "_sem"])
                r[k + "_minus_ref"] = r[k] - ref[0][k]
                ok = ok and abs(r[k] - ref[0][k]) <= se
            r["within_1se"] = ok
    keys = list(rows[0].keys())
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(os.path.join(args.out, "convergence.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "convergence.md"), "w") as f:
        f.write("| material | Δγ | θ | β | tol | q/p | ν | z | a_c | a_n | a_t | α | β_pdf | it/step | max overlap | s | ≤1 SE |\n")
        f.write("|" + "---|" * 17 + "\n")
        for r in rows:
            if r["status"] != "completed":
                f.write(f"| {r['material']} | {r['step']:g} | {r['theta']:g} | {r['beta']:g} | {r['tol']:g} | "
                        f"{r['status']}: stopped by its guard (largest overlap {r['max_overlap']:.3f} d) |" +
                        " |" * 7 + f" {r['iterations_per_step']:.0f} | {r['max_overlap']:.4f} | "
                        f"{r['wall_seconds']:.0f} | False |\n")
                continue
            f.write(f"| {r['material']} | {r['step']:g} | {r['theta']:g} | {r['beta']:g} | {r['tol']:g} | "
                    f"{r['q_over_p']:.3f} ± {r['q_over_p_sem']:.3f} | {r['solid_fraction']:.4f} ± "
                    f"{r['solid_fraction_sem']:.4f} | {r['coordination']:.3f} ± {r['coordination_sem']:.3f} | "
                    f"{r['a_c']:.3f} ± {r['a_c_sem']:.3f} | {r['a_n']:.3f} ± {r['a_n_sem']:.3f} | "
                    f"{r['a_t']:.3f} ± {r['a_t_sem']:.3f} | {pm(r['alpha'], r['alpha_sem'])} | {pm(r['beta_pdf'], r['beta_pdf_sem'])} | "
                    f"{r['iterations_per_step']:.0f} | {r['max_overlap']:.4f} | {r['wall_seconds']:.0f} | "
                    f"{r.get('within_1se', '')} |\n")
    # figure: each measure (rows) against each parameter (columns)
    params = [("step", "Δγ per step", True), ("theta", "θ", False), ("beta", "β (overlap correction)", False),
              ("tol", "NLGS tolerance", True)]
    fig, ax = plt.subplots(len(MEASURES), len(params), figsize=(13, 2.1 * len(MEASURES)), squeeze=False)
    colours = dict(zip(MATERIALS, ["tab:blue", "tab:orange", "tab:green", "tab:red"]))
    for c, (p, label, logx) in enumerate(params):
        for m in materials:
            for series_theta in ([0.5, 0.75, 1.0] if p == "step" else [None]):
                sel = []
                for r in rows:
                    if r["material"] != m or r["status"] != "completed":
                        continue
                    others = {q: DEFAULT[q] for q, _, _ in params if q != p}
                    if p == "step":
                        others.pop("theta")
                        if r["theta"] != series_theta:
                            continue
                    if p == "theta":
                        others.pop("step")
                        if r["step"] != 2e-4:
                            continue
                    if all(r[q] == v for q, v in others.items()):
                        sel.append(r)
                sel.sort(key=lambda r: r[p])
                if not sel:
                    continue
                for k, (key, name) in enumerate(MEASURES):
                    y = [r[key] for r in sel]
                    e = [2 * r.get(key + "_sem", float("nan")) for r in sel]
                    e = [0 if not math.isfinite(v) else v for v in e]
                    style = "-o" if series_theta in (None, 0.5) else ("--s" if series_theta == 0.75 else ":^")
                    lab = MATERIALS[m][0] + (f", θ = {series_theta:g}" if series_theta not in (None, 0.5) else "")
                    ax[k][c].errorbar([r[p] for r in sel], y, yerr=e, fmt=style, color=colours[m], ms=4,
                                      capsize=2, label=lab)
                    if logx:
                        ax[k][c].set_xscale("log")
                    if c == 0:
                        ax[k][c].set_ylabel(name)
        ax[-1][c].set_xlabel(label)
    ax[0][0].legend(fontsize=7)
    fig.suptitle(f"bulk measures against the numerical parameters ({args.cell}, {args.particles} particles, "
                 f"strain {args.strain}; error bars 2 standard errors)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "convergence.png"), dpi=110)
    cost_accuracy_figure(args, rows, materials, candidates)
    print(f"wrote {args.out}/convergence.csv, convergence.md, convergence.png, cost_accuracy.png ({len(rows)} runs)")


def varied_settings(r):
    """The settings of a grid row other than the step that differ from DEFAULT, and its lever:
    'default', 'step', 'theta', 'beta', 'tol' or 'step+tol' (a smaller step with a looser solve)."""
    varied = [k for k in ("theta", "beta", "tol") if not math.isclose(float(r[k]), DEFAULT[k])]
    step_varied = not math.isclose(float(r["step"]), DEFAULT["step"])
    if varied == ["tol"] and step_varied:
        return varied, "step+tol"
    return varied, varied[0] if varied else ("step" if step_varied else "default")


def accuracy_axes(ax):
    """The two panels of a cost-against-accuracy chart: q/p and nu, log cost, lines at 1 and 2 errors."""
    for a, name in zip(ax, ["q/p", "ν"]):
        a.set_xscale("log")
        a.axhline(1.0, color="0.5", ls=":", lw=1)
        a.axhline(2.0, color="0.5", ls="--", lw=1)
        a.set_xlabel("cost: contact updates per unit strain")
        a.set_ylabel(f"|{name} − reference| / combined standard error")


def cost_accuracy_figure(args, rows, materials, candidates):
    """Cost per unit strain against the accuracy measure of docs/accuracy.md: the
    distance of q/p and nu from the reference run, in combined standard errors."""
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    markers = {"step": "o", "theta": "s", "beta": "^", "tol": "D", "step+tol": "P", "default": "*"}
    for m in materials:
        mine = [r for r in rows if r["material"] == m and "q_over_p_minus_ref" in r and r["status"] == "completed"]
        if not mine:
            continue
        ref = reference(candidates, m)[0]  # exists: the rows above were measured against it
        for r in mine:
            kind = varied_settings(r)[1]
            x = r["cost_updates_per_strain"]
            for a, key in zip(ax, ["q_over_p", "solid_fraction"]):
                se = math.hypot(r[key + "_sem"], ref[key + "_sem"])
                y = abs(r[key] - ref[key]) / se if se > 0 else 0.0
                a.scatter([x], [y], marker=markers[kind], s=60 if kind == "default" else 30,
                          color="tab:red" if kind == "default" else "tab:blue")
                label = ((f"{m}: " if len(materials) > 1 else "") + f"Δγ {r['step']:g}" + (f", θ {r['theta']:g}" if r["theta"] != 0.5 else "") +
                         (f", β {r['beta']:g}" if r["beta"] != 0.05 else "") +
                         (f", tol {r['tol']:g}" if r["tol"] != DEFAULT["tol"] else ""))
                a.annotate(label, (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
    accuracy_axes(ax)
    ax[0].set_title("reference: each material's smallest Δγ at θ 0.5, β 0.05, tol 1.666e-4; dotted 1, dashed 2 s.e.",
                    fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "cost_accuracy.png"), dpi=110)


if __name__ == "__main__":
    main()
