#!/usr/bin/python3
"""Can the NLGS reach a tolerance on a sheared state, and at what cost? (docs/accuracy.md, docs/performance.md)

Usage: PYTHONPATH=build-release/python scripts/probe_tolerance.py MATERIAL
           [--particles 1000] [--strain 0.75] [--steps 50] [--tol 2e-5] [--cap 4000]
           [--strain-per-step 2e-4] [--prepare-tol 1.666e-4] [--prepare-cap 2000] [--walls]
           [--relaxation 1.0] [--skip-open 0] [--check-every 1] [--threads 1] [--max-strips 64] [--state FILE]

A Lees-Edwards cell (the wall cell with --walls) of MATERIAL (disk0, disk01,
octagon, square) is sheared to --strain at the default tolerance, saved, and
loaded into a new cell (not compacted: the saved state replaces it) whose
solver has tolerance --tol and cap --cap; --steps steps are then made from
that state. Prints one JSON line: the fraction of
steps that reached the tolerance, their mean iterations, the mean
natural-map error and the seconds per step. A tolerance a whole run cannot
afford is measured here on the steps of a steady state instead; so is a
solver setting (--relaxation: the over-relaxation ω of the probe's NLGS;
--skip-open: the longest run of sweeps an open contact sits out).
With --state FILE the prepared state is kept in FILE and, when FILE exists,
read from it instead of shearing again (it must come from the same MATERIAL,
--particles and cell: the load refuses another cell), so that several
settings are probed on one state. The preparation uses the cell's defaults;
so does the probe where no option is named (the swept alert, the redetections
and the shape's test per contact, recorded in the JSON line from the probe's own settings).
"""
import argparse
import json
import os
import sys
import tempfile
import time

try:
    import gouge
except ImportError:
    sys.exit("probe_tolerance.py: error: no module gouge (set PYTHONPATH to the build's python/ directory)")

MATERIALS = {"disk0": ("disk", 0, 0.0), "disk01": ("disk", 0, 0.1), "octagon": ("polygon", 8, 0.0),
             "square": ("polygon", 4, 0.0)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("material", choices=sorted(MATERIALS))
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--strain", type=float, default=0.75, help="strain of the saved state")
    ap.add_argument("--steps", type=int, default=50, help="steps made at --tol from it")
    ap.add_argument("--tol", type=float, default=2e-5)
    ap.add_argument("--cap", type=int, default=4000)
    ap.add_argument("--strain-per-step", type=float, default=2e-4)
    ap.add_argument("--prepare-tol", type=float, default=1.666e-4, help="tolerance of the shear to --strain")
    ap.add_argument("--prepare-cap", type=int, default=2000, help="iteration cap of the shear to --strain")
    ap.add_argument("--walls", action="store_true", help="the wall cell instead of Lees-Edwards")
    ap.add_argument("--relaxation", type=float, default=1.0, help="over-relaxation of the probe's NLGS, in (0, 2)")
    ap.add_argument("--threads", type=int, default=1, help="NLGS threads of the probe's steps")
    ap.add_argument("--max-strips", type=int, default=64, help="at most this many strips (a multiple of 4 in 4..64)")
    ap.add_argument("--skip-open", type=int, default=gouge.ShearCellSettings().skip_open,
                    help="longest run of sweeps an open contact sits out in the probe (0: off; default: the cell's)")
    ap.add_argument("--check-every", type=int, default=gouge.ShearCellSettings().check_every,
                    help="the probe's NLGS tests its tolerance on the last two sweeps of every this many (1..64; "
                         "default: the cell's)")
    ap.add_argument("--state", help="keep the prepared state in this file; read it if it exists")
    a = ap.parse_args()
    if not 0.0 < a.relaxation < 2.0:
        sys.exit("probe_tolerance.py: error: --relaxation must lie in (0, 2)")
    if a.threads < 1 or not (4 <= a.max_strips <= 64 and a.max_strips % 4 == 0):
        sys.exit("probe_tolerance.py: error: --threads must be >= 1 and --max-strips a multiple of 4 in 4..64")
    if not 1 <= a.check_every <= 64:
        sys.exit("probe_tolerance.py: error: --check-every must lie in 1..64")
    if not 0 <= a.skip_open <= 4096:
        sys.exit("probe_tolerance.py: error: --skip-open must lie in 0..4096")
    if min(a.steps, a.cap, a.prepare_cap) < 1 or a.particles < 2:
        sys.exit("probe_tolerance.py: error: --steps, --cap and --prepare-cap must be >= 1, --particles >= 2")
    if not min(a.tol, a.prepare_tol, a.strain, a.strain_per_step) > 0:
        sys.exit("probe_tolerance.py: error: --tol, --prepare-tol, --strain and --strain-per-step must be > 0")
    shape, sides, mu_r = MATERIALS[a.material]

    def cell(tol, cap, prepare, relaxation=1.0, skip_open=None):
        s = gouge.ShearCellSettings()
        s.particles = a.particles
        s.lees_edwards = not a.walls
        s.strain = a.strain + 1.0
        s.strain_per_step = a.strain_per_step
        s.tolerance = tol
        s.max_iterations = cap
        s.relaxation = relaxation
        if skip_open is not None:
            s.skip_open = skip_open
        if not prepare:  # the probe's own threads, strips and test interval; the preparation keeps the defaults
            s.threads = a.threads
            s.max_strips = a.max_strips
            s.check_every = a.check_every
        s.compaction_tolerance = 1.666e-4  # the same packing whatever --tol
        c = gouge.ShearCell(s, shape=shape, sides=sides, mu_r=mu_r)
        if prepare:
            c.compact()
            c.start_shear()
        return c

    prepare_seconds = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        path = a.state or os.path.join(tmp, "state.bin")
        if not (a.state and os.path.exists(a.state)):
            prepared = cell(a.prepare_tol, a.prepare_cap, True)
            t = time.time()
            prepared.shear_to(a.strain)
            prepare_seconds = time.time() - t
            prepared.save_checkpoint(path)
        probe = cell(a.tol, a.cap, False, a.relaxation, a.skip_open)
        try:
            probe.load_checkpoint(path)  # the saved state replaces the new cell's
        except gouge.Error as e:
            sys.exit(f"probe_tolerance.py: error: {path}: {e}")
    t = time.time()
    reports = [probe.step(1) for _ in range(a.steps)]
    seconds = time.time() - t
    its = [r["iterations"] for r in reports]
    print(json.dumps({
        "material": a.material, "cell": "walls" if a.walls else "lees-edwards", "particles": a.particles,
        "strain": a.strain, "strain_per_step": a.strain_per_step, "prepare_tol": a.prepare_tol, "prepare_cap": a.prepare_cap, "tol": a.tol,
        "cap": a.cap, "relaxation": a.relaxation, "skip_open": a.skip_open, "check_every": a.check_every, "threads": a.threads, "max_strips": a.max_strips,
        "alert_sweep": probe.settings.alert_sweep, "redetect": probe.settings.redetect,
        "overlap_per_step": probe.overlap_per_step, "steps": a.steps, "converged_fraction": sum(bool(r["converged"]) for r in reports) / a.steps,
        "mean_iterations": sum(its) / a.steps, "median_iterations": sorted(its)[len(its) // 2],
        "max_iterations": max(its), "mean_updates": sum(r["updates_per_step"] for r in reports) / a.steps, "capped_steps": sum(i >= a.cap for i in its),
        "mean_natural_map_error": sum(r["natural_map_error"] for r in reports) / a.steps,
        "seconds_per_step": seconds / a.steps, "prepare_seconds": prepare_seconds}))


if __name__ == "__main__":
    main()
