#!/usr/bin/python3
"""Records the physics bands of the end-to-end test (tests/cli/physics_bands.sh).

Usage: scripts/record_bands.py --exe GOUGE_SHEAR [--seeds 8] [--jobs 2]
                               [--out out/bands] [--write tests/data/physics_bands.json]

Runs the test's cell (ARGS below) with seeds 1..K, reads each run's bulk q/p
and solid fraction (means over the last half of the strain), and derives the
bands the test's fixed-seed run (seed 1) must fall in:
  centre  = the mean over the seeds of the runs' means,
  spread  = their standard deviation s (one run's mean is one draw of it),
  band    = centre ± 3 s.
A band must be tight enough that a 15 % error of q/p, or an error of 0.01 in
solid fraction, moves the fixed-seed value out of it:
  |x₁ − centre| + 3 s < 0.15 q/p   and   |ν₁ − centre| + 3 s < 0.01;
the script refuses to write bands that fail this. The file it writes says how
they were derived, with every seed's value, the command and the commit.
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys

# The test's cell: 1000 Coulomb disks in the Lees-Edwards cell sheared to 2
# with a coarse step and tolerance, to keep the test under a minute. The bands
# hold for these settings (docs/accuracy.md says how far they are from the
# converged values). 300 disks to a strain of 1 left a spread over seeds of
# 0.022 in q/p, too wide to catch a 15 % error.
ARGS = ["--particles", "1000", "--cell", "lees-edwards", "--strain", "2.0", "--strain-per-step", "4e-4",
        "--tol", "1e-3", "--quiet"]


def run(exe, out, seed):
    d = os.path.join(out, f"seed{seed}")
    if not os.path.exists(os.path.join(d, "summary.json")):
        subprocess.run([exe] + ARGS + ["--seed", str(seed), "--out", d], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(d, "summary.json")) as f:
        j = json.load(f)
    return j["bulk"]["q_over_p"]["mean"], j["bulk"]["solid_fraction"]["mean"], j["state_hash"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--exe", required=True)
    ap.add_argument("--seeds", type=int, default=8)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="out/bands")
    ap.add_argument("--write", default=None)
    a = ap.parse_args()
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        res = list(pool.map(lambda k: run(a.exe, a.out, k), range(1, a.seeds + 1)))
    qp = [r[0] for r in res]
    nu = [r[1] for r in res]
    bands = {}
    ok = True
    for name, x, tol in (("q_over_p", qp, lambda c: 0.15 * c), ("solid_fraction", nu, lambda c: 0.01)):
        c, s = statistics.mean(x), statistics.stdev(x)
        margin = tol(c) - abs(x[0] - c) - 3 * s
        bands[name] = {"centre": c, "seed_sd": s, "band": [c - 3 * s, c + 3 * s], "seed_values": x,
                       "margin_to_error": margin}
        print(f"{name}: centre {c:.5f}, sd over seeds {s:.5f}, band [{c - 3 * s:.5f}, {c + 3 * s:.5f}], "
              f"seed 1 {x[0]:.5f}, margin to the error to catch {margin:.5f}")
        ok = ok and margin > 0
    if not ok:
        sys.exit("record_bands.py: the bands are too wide to catch the errors the test is for: use a larger "
                 "or longer cell (ARGS)")
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
    doc = {"how": "scripts/record_bands.py: seeds 1..K of the cell below; centre = mean of the seeds' bulk means, "
                  "band = centre +- 3 sd of them; checked to exclude a 15 % error of q/p and 0.01 of nu",
           "args": ARGS, "seeds": a.seeds, "commit": commit, "seed1_state_hash": res[0][2], **bands}
    if a.write:
        with open(a.write, "w") as f:
            json.dump(doc, f, indent=2)
            f.write("\n")
        print(f"wrote {a.write}")


if __name__ == "__main__":
    main()
