#!/usr/bin/python3
"""gouge against soft DEM (LAMMPS, GRANULAR package) on the same sheared packing.

Both shear the same compacted packing of polydisperse disks (made by gouge) in
a wall-free Lees-Edwards cell at constant sigma_yy = p and inertial number I,
on one core, to the same strain, and both are measured by the same code over
the second half of the strain: q/p and nu (with block-averaging standard
errors, Flyvbjerg & Petersen 1989, gouge.block_average), the overlaps of
touching pairs recomputed from snapshots of the positions, and the wall and CPU
time of the shear alone (preparation, analysis and output excluded). gouge's
compaction is the same for every setting (tolerance 1.666e-4, no NNCG), so every
run starts from the same packing.

LAMMPS's model (written from its documentation, pair_style granular):
  normal    hooke k_n (default 2000 p d / d), damping tsuji with e = 0.1 (Tsuji's
            alpha(e) is fitted for Hertz: on a linear spring it gives a
            restitution of 0.19);
  tangent   linear_history k_t = k_n / 2, x_gamma_t = 0.5, mu_s;
  rolling   sds k_r = k_t, gamma_r, mu_roll (with mu_r > 0): LAMMPS bounds the
            rolling torque by mu_roll R_eff F_n, gouge by mu_r |l| f_n (l the
            branch vector), so each pair of size classes gets
            mu_roll = mu_r (R_a + R_b)^2 / (R_a R_b);
  cell      triclinic, periodic, fix deform xy erate (Lees-Edwards, remap v);
            sigma_yy held by a servo on the box height (fix press/berendsen
            refuses triclinic boxes): every step H <- H (1 + g (P_yy - p) / p),
            g = dt / (tau_servo K / p) with K = k_n / 2, tau_servo = 1 d sqrt(rho/p);
  time step dt = t_c / n_c, t_c = pi sqrt(m_eff / k_n) of the two smallest disks;
  masses    density 1 per unit area (set density/disc), disc inertia (fix
            nve/sphere disc), as gouge's.
The stress is the virial of the contact forces (compute pressure NULL virial),
Love-Weber's sum as gouge measures it. LAMMPS's strain is the tilt's own sum
of dxy / ly (fix deform's erate scales the tilt with the height at the fix's
definition, which the dilation then outgrows).
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import time

import numpy as np


def overlaps(pos, radius, width, height, shift):
    """Overlaps (R_i + R_j - |r_ij|) > 0 of all touching pairs, minimum image in a
    Lees-Edwards cell whose image above is displaced by (shift, height)."""
    out = []
    n = len(pos)
    for a in range(0, n, 256):
        d = pos[a:a + 256, None, :] - pos[None, :, :]
        k = np.round(d[..., 1] / height)
        dx = d[..., 0] - k * shift
        dy = d[..., 1] - k * height
        dx -= width * np.round(dx / width)
        r = np.sqrt(dx * dx + dy * dy)
        ov = radius[a:a + 256, None] + radius[None, :] - r
        i = np.arange(a, min(a + 256, n))[:, None]
        mask = (ov > 0.0) & (np.arange(n)[None, :] > i)
        out.append(ov[mask])
    return np.concatenate(out) if out else np.zeros(0)


def snapshot_overlaps(path):
    """The overlaps of each snapshot of a LAMMPS dump (id x y radius) of a triclinic 2D box,
    whose image above is displaced by the tilt vector (xy, ly)."""
    with open(path) as f:
        lines = f.read().splitlines()
    out, k = [], 0
    while k < len(lines):
        if not lines[k].startswith("ITEM: TIMESTEP"):
            k += 1
            continue
        n = int(lines[k + 3])
        xlo_b, xhi_b, xy = map(float, lines[k + 5].split())
        ylo, yhi = map(float, lines[k + 6].split()[:2])
        xlo, xhi = xlo_b - min(0.0, xy), xhi_b - max(0.0, xy)
        data = np.array([list(map(float, l.split())) for l in lines[k + 9:k + 9 + n]])
        out.append(overlaps(data[:, 1:3], data[:, 3], xhi - xlo, yhi - ylo, xy))
        k += 9 + n
    return out


def q_over_p_of(sxx, syy, sxy):
    p = 0.5 * (sxx + syy)
    q = np.sqrt((0.5 * (sxx - syy)) ** 2 + sxy ** 2)
    return q / p


def mean_sem(gouge, series):
    r = gouge.block_average(np.asarray(series, dtype=float))
    return float(r["mean"]), float(r["sem"])


def make_cell(gouge, args, mu_r, strain_per_step, tol, conjugate_gradient=False):
    s = gouge.ShearCellSettings()
    s.particles = args.particles
    s.seed = args.seed
    s.lees_edwards = True
    s.strain = args.strain
    s.strain_per_step = strain_per_step
    s.tolerance = tol
    s.inertial_number = args.inertial_number
    s.threads = 1
    s.compaction_tolerance = 1.666e-4  # the same packing whatever the shear's tolerance
    cell = gouge.ShearCell(s, "disk", 0, args.mu_s, mu_r)
    cell.compact()
    cell.start_shear()
    if conjugate_gradient:
        cell.set_conjugate_gradient(True)
    return cell


def run_gouge(gouge, args, mu_r, strain_per_step, tol, conjugate_gradient):
    cell = make_cell(gouge, args, mu_r, strain_per_step, tol, conjugate_gradient)
    half = 0.5 * args.strain
    qp, nu, syy, ov_all, ov_max = [], [], [], [], 0.0
    radius = 0.5 * np.asarray(cell.diameters)
    observer_seconds = observer_cpu = 0.0
    every = max(1, int(round(args.snapshot_strain / strain_per_step)))
    steps = 0

    def observe(c):
        nonlocal observer_seconds, observer_cpu, ov_max, steps
        t0, c0 = time.perf_counter(), time.process_time()
        steps += 1
        if c.strain >= half:
            m = c.measure()
            qp.append(m["q_over_p"])
            nu.append(m["solid_fraction"])
            syy.append(m["stress"][1][1])
            if steps % every == 0:
                ov = overlaps(np.asarray(c.positions), radius, c.width, c.thickness, c.lees_edwards_shift)
                ov_all.append(ov)
                ov_max = max(ov_max, float(ov.max()) if len(ov) else 0.0)
        observer_seconds += time.perf_counter() - t0
        observer_cpu += time.process_time() - c0
        return True

    t0, c0 = time.perf_counter(), time.process_time()
    cell.shear_to(args.strain, observe, 1)
    seconds = time.perf_counter() - t0 - observer_seconds
    cpu_seconds = time.process_time() - c0 - observer_cpu
    ov = np.concatenate(ov_all)
    q, q_se = mean_sem(gouge, qp)
    n, n_se = mean_sem(gouge, nu)
    return dict(code="gouge", mu_r=mu_r, knob=f"dgamma={strain_per_step:g} tol={tol:g}" + (" nncg" if conjugate_gradient else ""), seconds=seconds,
                sigma_yy=abs(float(np.mean(syy))),
                seconds_per_strain=seconds / cell.strain, cpu_seconds=cpu_seconds,
                cpu_seconds_per_strain=cpu_seconds / cell.strain, strain=cell.strain, q_over_p=q, q_over_p_sem=q_se,
                solid_fraction=n, solid_fraction_sem=n_se, mean_overlap=float(ov.mean()), max_overlap=ov_max,
                steps=round(args.strain / strain_per_step))


def write_lammps_data(path, cell, types, radius):
    pos = np.asarray(cell.positions)
    with open(path, "w") as f:
        f.write("gouge packing (Lees-Edwards cell, after compaction)\n\n")
        f.write(f"{len(pos)} atoms\n{types.max() + 1} atom types\n\n")
        f.write(f"0 {cell.width!r} xlo xhi\n0 {cell.thickness!r} ylo yhi\n-0.5 0.5 zlo zhi\n0 0 0 xy xz yz\n\n")
        f.write("Atoms # sphere\n\n")
        for k, (x, y) in enumerate(pos):
            f.write(f"{k + 1} {types[k] + 1} {2.0 * radius[k]!r} 1.0 {x % cell.width!r} {y % cell.thickness!r} 0.0\n")


def time_step(radius, kn, n_c):
    """t_c / n_c, t_c = pi sqrt(m_eff / k_n) of the two smallest disks (density 1 per unit area)."""
    m_min = math.pi * np.sort(radius)[:2] ** 2
    m_eff = m_min[0] * m_min[1] / (m_min[0] + m_min[1])
    return math.pi * math.sqrt(m_eff / kn) / n_c


def lammps_input(args, mu_r, kn, dt, class_radius, shear_rate, data, dump_every):
    kt = 0.5 * kn
    gain = dt / (args.servo_time * 0.5 * kn / args.pressure)
    time_total = args.strain / shear_rate
    steps_total = int(round(time_total / dt))
    steps_half = steps_total // 2
    lines = [
        "units lj", "dimension 2", "atom_style sphere", "boundary p p p", "comm_modify vel yes",
        f"read_data {data}", "set group all density/disc 1.0",
        "neighbor 0.2 bin", "neigh_modify delay 0 every 1 check yes", "pair_style granular",
    ]
    ncls = len(class_radius)
    gamma_r = 0.3 * math.sqrt(math.pi * 0.25 * kt)  # about 0.3 of critical for a disk of diameter 1
    for a in range(ncls):
        for b in range(a, ncls):
            coeff = f"pair_coeff {a + 1} {b + 1} hooke {kn!r} {args.restitution} tangential linear_history {kt!r} 0.5 {args.mu_s}"
            if mu_r > 0.0:
                ra, rb = class_radius[a], class_radius[b]
                mu_roll = mu_r * (ra + rb) ** 2 / (ra * rb)
                coeff += f" rolling sds {kt!r} {gamma_r!r} {mu_roll!r}"
            coeff += " damping tsuji"
            lines.append(coeff)
    lines += [
        f"timestep {dt!r}",
        "fix integrate all nve/sphere disc", "fix planar all enforce2d",
        "compute virial all pressure NULL virial",
        "fix pyy all ave/time 1 1 1 c_virial[2]",
        # fix deform's variable style takes the change of the length since the fix was defined (h0)
        f"variable hnew equal ly*(1.0+{gain!r}*(f_pyy-{args.pressure!r})/{args.pressure!r})",
        "variable dh equal v_hnew-v_h0",
        "variable hdot equal (v_hnew-ly)/dt",
        # loading to sigma_yy = p without shear (not timed)
        "variable h0 equal $(ly)",
        "fix servo all deform 1 y variable v_dh v_hdot remap x",
        "thermo_style custom step time c_virial[1] c_virial[2] c_virial[4] lx ly xy",
        "thermo_modify norm no flush yes", f"thermo {args.load_steps}",
        f"run {args.load_steps}",
        "unfix servo",
        # simple shear's mean velocity, 0 at y = 0 and gamma_dot H at the top (the images' velocity)
        f"variable vtop equal {shear_rate!r}*ly",
        "variable htop equal ly",
        "velocity all ramp vx 0.0 ${vtop} y 0.0 ${htop} sum no units box",
        f"thermo {args.thermo_every}",
        "print 'gouge-compare: shear'",
        "variable h0 equal $(ly)",
        f"fix shear all deform 1 xy erate {shear_rate!r} y variable v_dh v_hdot remap v flip yes",
        f"run {steps_half}",
        "unfix shear",
        "variable h0 equal $(ly)",
        f"fix shear all deform 1 xy erate {shear_rate!r} y variable v_dh v_hdot remap v flip yes",
        f"dump snap all custom {dump_every} snapshots.txt id x y radius",
        "dump_modify snap sort id format float %.10g",
        f"run {steps_total - steps_half}",
    ]
    return "\n".join(lines) + "\n", steps_total


def run_lammps(gouge, args, mu_r, kn_over_p, n_c, workdir, packings):
    os.makedirs(workdir, exist_ok=True)
    if mu_r not in packings:  # one compaction per material: every LAMMPS setting starts from it
        packings[mu_r] = make_cell(gouge, args, mu_r, 2e-4, 1.666e-4)
    cell = packings[mu_r]
    radius = 0.5 * np.asarray(cell.diameters)
    edges = np.quantile(radius, np.linspace(0, 1, args.size_classes + 1))
    types = np.clip(np.searchsorted(edges, radius, side="right") - 1, 0, args.size_classes - 1)
    class_radius = [float(radius[types == c].mean()) if np.any(types == c) else float(edges[c]) for c in range(args.size_classes)]
    shear_rate = cell.shear_rate
    kn = kn_over_p * args.pressure
    dt = time_step(radius, kn, n_c)
    dump_every = max(1, int(round(args.snapshot_strain / shear_rate / dt)))
    write_lammps_data(os.path.join(workdir, "packing.data"), cell, types, radius)
    text, steps_total = lammps_input(args, mu_r, kn, dt, class_radius, shear_rate, "packing.data", dump_every)
    with open(os.path.join(workdir, "in.shear"), "w") as f:
        f.write(text)
    for old in ("snapshots.txt", "log.lammps"):
        if os.path.exists(os.path.join(workdir, old)):
            os.remove(os.path.join(workdir, old))
    proc = subprocess.run([args.lmp, "-in", "in.shear", "-screen", "none", "-log", "log.lammps"], cwd=workdir,
                          env=dict(os.environ, OMP_NUM_THREADS="1"))
    if proc.returncode != 0:
        sys.exit(f"lammps_compare: LAMMPS failed (exit {proc.returncode}); see {workdir}/log.lammps")
    log = open(os.path.join(workdir, "log.lammps")).read()
    shear_log = log.split("gouge-compare: shear", 1)[1]
    loops = [float(x) for x in re.findall(r"Loop time of ([0-9.eE+-]+) on", shear_log)]
    cpu_share = [float(x) / 100.0 for x in re.findall(r"([0-9.]+)% CPU use", shear_log)]
    rows = []
    for block in re.findall(r"^\s*Step\s+Time.*?\n(.*?)^Loop time", shear_log, flags=re.S | re.M):
        for line in block.strip().splitlines():
            parts = line.split()
            if len(parts) == 8 and re.match(r"^-?\d", parts[0]):
                rows.append([float(x) for x in parts])
    rows = np.array(rows)
    # the strain: the sum of the tilt's increments over the height (a flip changes xy by lx)
    lx, ly, xy = rows[:, 5], rows[:, 6], rows[:, 7]
    dxy = np.diff(xy)
    dxy -= lx[1:] * np.round(dxy / lx[1:])
    strain = np.concatenate([[0.0], np.cumsum(dxy / (0.5 * (ly[1:] + ly[:-1])))])
    keep = strain >= 0.5 * strain[-1]
    # the virial is compressive-positive (LAMMPS's pressure); q/p is sign-free
    qp = q_over_p_of(rows[keep, 2], rows[keep, 3], rows[keep, 4])
    area = math.pi * np.sum(radius ** 2)
    nu = area / (rows[keep, 5] * rows[keep, 6])
    ov_all = snapshot_overlaps(os.path.join(workdir, "snapshots.txt"))
    ov_max = max(float(o.max()) for o in ov_all if len(o))
    ov = np.concatenate(ov_all)
    q, q_se = mean_sem(gouge, qp)
    n, n_se = mean_sem(gouge, nu)
    seconds = sum(loops)
    cpu_seconds = sum(l * c for l, c in zip(loops, cpu_share))
    return dict(code="lammps", mu_r=mu_r, knob=f"kn={kn_over_p:g}p dt=t_c/{n_c:g}", seconds=seconds,
                sigma_yy=float(np.mean(rows[keep, 3])),
                seconds_per_strain=seconds / strain[-1], cpu_seconds=cpu_seconds,
                cpu_seconds_per_strain=cpu_seconds / strain[-1], strain=float(strain[-1]), q_over_p=q,
                q_over_p_sem=q_se, solid_fraction=n, solid_fraction_sem=n_se, mean_overlap=float(ov.mean()),
                max_overlap=ov_max, steps=steps_total)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="working directory of the runs")
    ap.add_argument("--csv", help="results (appended rows: one per run) with --commit and --machine")
    ap.add_argument("--commit", default="")
    ap.add_argument("--machine", default="")
    ap.add_argument("--lmp", default="lmp", help="the LAMMPS executable (Debian's lammps package: lmp)")
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--mu-s", type=float, default=0.4)
    ap.add_argument("--mu-r", type=float, nargs="+", default=[0.0, 0.1])
    ap.add_argument("--strain", type=float, default=1.0)
    ap.add_argument("--inertial-number", type=float, default=1e-3)
    ap.add_argument("--pressure", type=float, default=1.0)
    ap.add_argument("--snapshot-strain", type=float, default=0.005, help="strain between overlap snapshots")
    ap.add_argument("--lammps", nargs="*", default=["2000:12"],
                    help="LAMMPS settings K:N: stiffness k_n = K p, time step t_c / N")
    ap.add_argument("--gouge", nargs="*", default=["2e-4:1.666e-4"],
                    help="gouge settings S:T[:cg]: strain per step S, tolerance T, cg: NNCG-accelerated NLGS")
    ap.add_argument("--restitution", type=float, default=0.1)
    ap.add_argument("--servo-time", type=float, default=1.0)
    ap.add_argument("--size-classes", type=int, default=8)
    ap.add_argument("--load-steps", type=int, default=20000)
    ap.add_argument("--thermo-every", type=int, default=100)
    args = ap.parse_args()
    if args.particles < 50:
        sys.exit("lammps_compare: --particles must be at least 50")
    if not (0.0 < args.strain <= 100.0):
        sys.exit("lammps_compare: --strain must be in (0, 100]")
    try:
        import gouge
    except ImportError:
        sys.exit("lammps_compare: cannot import gouge (set PYTHONPATH to BUILD/python, docs/python.md)")
    if subprocess.run(["sh", "-c", f"command -v {args.lmp}"], capture_output=True).returncode != 0:
        sys.exit(f"lammps_compare: {args.lmp} not found (Debian: apt-get install lammps)")
    os.makedirs(args.out, exist_ok=True)
    results = []
    fields = ["commit", "machine", "code", "mu_r", "knob", "particles", "strain", "steps", "seconds",
              "seconds_per_strain", "cpu_seconds", "cpu_seconds_per_strain", "sigma_yy", "q_over_p", "q_over_p_sem", "solid_fraction", "solid_fraction_sem",
              "mean_overlap", "max_overlap"]
    new_file = args.csv and not os.path.exists(args.csv)
    out_csv = open(args.csv, "a", newline="") if args.csv else None
    writer = csv.DictWriter(out_csv, fieldnames=fields) if out_csv else None
    if writer and new_file:
        writer.writeheader()
    jobs = []  # every setting checked before the first run
    for code, knobs in (("lammps", args.lammps), ("gouge", args.gouge)):
        for knob in knobs:
            parts = knob.split(":")
            if len(parts) not in (2, 3) or (len(parts) == 3 and (code != "gouge" or parts[2] != "cg")):
                sys.exit(f"lammps_compare: {code} setting '{knob}' is not A:B" + (" or A:B:cg" if code == "gouge" else ""))
            try:
                a, b = float(parts[0]), float(parts[1])
            except ValueError:
                sys.exit(f"lammps_compare: {code} setting '{knob}': A and B must be numbers")
            if not (a > 0.0 and b > 0.0):
                sys.exit(f"lammps_compare: {code} setting '{knob}': A and B must be positive")
            jobs.append((code, knob, a, b, len(parts) == 3))
    packings = {}  # mu_r -> the compacted cell LAMMPS's runs start from
    for mu_r in args.mu_r:
        for code, knob, a, b, cg in jobs:
            print(f"lammps_compare: mu_r {mu_r:g}, {code} {knob} ...", flush=True)
            if code == "lammps":
                r = run_lammps(gouge, args, mu_r, a, b, os.path.join(args.out, f"lammps_mur{mu_r:g}_{knob.replace(':', '_')}"), packings)
            else:
                r = run_gouge(gouge, args, mu_r, a, b, cg)
            r.update(commit=args.commit, machine=args.machine, particles=args.particles)
            results.append(r)
            print(f"  {r['seconds']:.1f} s ({r['seconds_per_strain']:.1f} s per unit strain; CPU "
                  f"{r['cpu_seconds_per_strain']:.1f} s), strain {r['strain']:.4f}, "
                  f"q/p {r['q_over_p']:.4f} +- {r['q_over_p_sem']:.4f}, nu {r['solid_fraction']:.4f} +- "
                  f"{r['solid_fraction_sem']:.4f}, sigma_yy {r['sigma_yy']:.3f}, overlap mean {r['mean_overlap']:.2e} max {r['max_overlap']:.2e} d",
                  flush=True)
            if writer:
                writer.writerow({k: r[k] for k in fields})
                out_csv.flush()
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
