"""Prints benchmarks/results/shear_step.csv as a Markdown table (for docs/performance.md).
Usage: /usr/bin/python3 scripts/bench_table.py [CSV]"""
import csv
import sys

path = sys.argv[1] if len(sys.argv) > 1 else "benchmarks/results/shear_step.csv"
rows = list(csv.DictReader(open(path)))
print("| shape | N | μ_r | steps/s | ms/step | contact points | side–side pairs | iterations/step "
      "| contact updates/s | broad+narrow | converged | commit |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
for r in rows:
    sps = float(r["steps_per_second"])
    print(f"| {r['shape']} | {r['particles']} | {r['mu_r']} | {sps:.2f} | {1000 / sps:.1f} | {float(r['contacts']):.0f} "
          f"| {float(r['side_side_pairs']):.0f} | {float(r['iterations_per_step']):.0f} "
          f"| {float(r['contact_updates_per_second']):.3g} | {100 * float(r['detect_fraction']):.1f} % "
          f"| {100 * float(r['converged_fraction']):.0f} % | {r['commit']} |")
machines = {}
for r in rows:
    machines.setdefault(r["machine"], set()).add(r["commit"])
for m, commits in machines.items():
    print(f"\nmachine of commits {', '.join(sorted(commits))}: {m}")
