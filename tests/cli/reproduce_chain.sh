#!/usr/bin/env bash
# The whole reproduction chain at a toy size: gouge-reproduce runs three cases
# in parallel (with VTK output), skips them when run again, lists its commands,
# collects; gouge-rolling-work gives the Fig. 1b data; scripts/plot draws every
# figure; the outputs parse (CSV, JSON, VTK XML, PNG). The science is checked
# by the documented runs (docs/reproduction.md), not here.
set -euo pipefail
bin="$1"; root="$2"; out="$3"
rm -rf "$out"
py=/usr/bin/python3
common=(--out "$out" --particles 80 --strain 0.05 --seeds 1 --mu-r 0,0.05 --sides 8 --jobs 2
        --shear-args "--vtk-every 50")
"$bin/gouge-reproduce" "${common[@]}"
again=$("$bin/gouge-reproduce" "${common[@]}")
echo "$again" | grep -q "3 runs (3 already done, skipped)" || { echo "FAIL: a second run recomputed: $again"; exit 1; }
n=$("$bin/gouge-reproduce" "${common[@]}" --list | grep -c "gouge-shear --particles 80")
[ "$n" -eq 3 ] || { echo "FAIL: --list printed $n commands, expected 3"; exit 1; }
"$bin/gouge-reproduce" "${common[@]}" --collect | grep -q "collected 3 of 3 runs"
# the Lees-Edwards cell through gouge-reproduce, two seeds pooled: the standard error across seeds
"$bin/gouge-reproduce" --out "$out/le" --particles 60 --strain 0.02 --seeds 2 --mu-r 0 --sides '' --jobs 2 \
  --cell lees-edwards | grep -q "collected 2 of 2 runs"
"$py" - "$out/le" <<'PY'
import csv, json, math, os, statistics, sys
out = sys.argv[1]
runs = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
point = list(csv.DictReader(open(os.path.join(out, "points.csv"))))[0]
for r in runs:
    assert json.load(open(os.path.join(out, "cases", r["case"], "summary.json")))["cell"] == "lees-edwards"
means = [float(r["bulk_q_over_p"]) for r in runs]
assert abs(float(point["bulk_q_over_p"]) - statistics.mean(means)) < 1e-9
assert abs(float(point["bulk_q_over_p_sem"]) - statistics.stdev(means) / math.sqrt(2)) < 1e-9, point
PY
mkdir -p "$out/rolling"
"$bin/gouge-rolling-work" --shape polygon --sides 5 --steps 2000 --csv "$out/rolling/pentagon.csv" >/dev/null
"$py" "$root/scripts/plot" "$out"
"$py" - "$out" <<'PY'
import csv, json, math, os, sys
import xml.etree.ElementTree as ET
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "points.csv"))))
assert len(rows) == 3, rows
for r in rows:
    for k in ("q_over_p", "solid_fraction", "a_c", "a_n", "a_t", "harmonic_q_over_p"):
        assert math.isfinite(float(r[k])), (k, r[k])
results = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
assert len(results) == 3
for r in results:  # the PDF's exponents carry the run's own block-averaged errors
    pdf = json.load(open(os.path.join(out, "cases", r["case"], "summary.json")))["pdf"]
    for k in ("alpha", "beta"):
        assert math.isclose(float(r[k + "_sem"]), pdf[k + "_sem"], rel_tol=1e-9), (r["case"], k, r[k + "_sem"])
for r in rows:  # and in points.csv, a one-seed point's are its run's, the bulk's too (nan where the fit had none)
    name = ("disks_mur" + r["mu_r"] if r["set"] == "disks" else f"polygons_ns{int(r['sides']):02d}") + "_seed1"
    s = json.load(open(os.path.join(out, "cases", name, "summary.json")))
    for prefix, pdf in (("", s["pdf"]), ("bulk_", s["bulk"]["pdf"])):
        for k in ("alpha_sem", "beta_sem"):
            want, got = pdf[k], float(r[prefix + k])
            assert (math.isnan(got) if want is None else math.isclose(got, want, rel_tol=1e-9)), (name, prefix + k, got, want)
s = json.load(open(os.path.join(out, "cases", "polygons_ns08_seed1", "summary.json")))
for k in ("a_c", "a_n", "a_t", "harmonic_q_over_p"):
    assert math.isfinite(s["anisotropy"][k]["mean"]), k
assert "alpha" in s["pdf"] and "beta" in s["pdf"] and "floating_fraction" in s
for f in ("fig1b", "fig2a", "fig2b", "fig3", "fig5", "fig6"):
    with open(os.path.join(out, "figures", f + ".png"), "rb") as png:
        assert png.read(8) == b"\x89PNG\r\n\x1a\n", f
vtk = os.path.join(out, "cases", "disks_mur0.05_seed1", "vtk")
frames = ET.parse(os.path.join(vtk, "particles.pvd")).getroot().findall(".//DataSet")
assert len(frames) >= 2, len(frames)
for stem in ("particles", "contacts"):
    root = ET.parse(os.path.join(vtk, f"{stem}_000001.vtp")).getroot()
    piece = root.find(".//Piece")
    points = int(piece.get("NumberOfPoints"))
    cells = int(piece.get("NumberOfVerts")) + int(piece.get("NumberOfLines"))
    for a in root.iter("DataArray"):
        n, comp = len(a.text.split()), int(a.get("NumberOfComponents"))
        parent = [p for p in root.iter() if a in list(p)][0].tag
        want = {"PointData": points, "Points": points, "CellData": cells}.get(parent)
        if want is not None:
            assert n == want * comp, (stem, a.get("Name"), n, want, comp)
print("chain ok:", len(rows), "points,", len(frames), "VTK frames")
PY
# The bulk PDF's errors reach results.csv and points.csv as numbers. The toy's bulk fits have none (null,
# which the check above can only compare with nan), so a copy of its runs gets numbers in their place and is
# collected again.
inj="$out/injected"; rm -rf "$inj"; mkdir -p "$inj"; cp -r "$out/cases" "$inj/"
cat > "$out/bulk_sem.py" <<'PY'
import csv, glob, json, math, os, sys
out, mode = sys.argv[1], sys.argv[2]
paths = sorted(glob.glob(os.path.join(out, "cases", "*", "summary.json")))
assert len(paths) == 3, paths
want = {os.path.basename(os.path.dirname(p)): {"alpha": 1.0 + k, "alpha_sem": 0.01 * (k + 1),
                                               "beta": 2.0 + k, "beta_sem": 0.02 * (k + 1)}
        for k, p in enumerate(paths)}
if mode == "inject":
    for p in paths:
        s = json.load(open(p))
        s["bulk"]["pdf"].update(want[os.path.basename(os.path.dirname(p))])
        json.dump(s, open(p, "w"))
    sys.exit(0)
for f in ("results.csv", "points.csv"):
    rows = list(csv.DictReader(open(os.path.join(out, f))))
    assert len(rows) == 3, (f, rows)
    for r in rows:
        name = r["case"] if f == "results.csv" else \
            ("disks_mur" + r["mu_r"] if r["set"] == "disks" else f"polygons_ns{int(r['sides']):02d}") + "_seed1"
        for k, v in want[name].items():
            assert math.isclose(float(r["bulk_" + k]), v, rel_tol=1e-12), (f, name, k, r["bulk_" + k], v)
print("bulk PDF errors collected:", {n: (w["alpha_sem"], w["beta_sem"]) for n, w in want.items()})
PY
"$py" "$out/bulk_sem.py" "$inj" inject
"$bin/gouge-reproduce" --out "$inj" --particles 80 --strain 0.05 --seeds 1 --mu-r 0,0.05 --sides 8 --collect \
  | grep -q "collected 3 of 3 runs"
"$py" "$out/bulk_sem.py" "$inj" check
