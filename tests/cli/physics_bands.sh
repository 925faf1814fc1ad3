#!/usr/bin/env bash
# End-to-end physics regression: a fixed-seed Lees-Edwards cell of 1000
# Coulomb disks (the arguments are in the bands file) must give a bulk q/p and solid fraction inside the bands of
# tests/data/physics_bands.json, derived from eight seeds by
# scripts/record_bands.py (centre +- 3 sd of the seeds' means, checked to
# exclude a 15 % error of q/p and 0.01 of the solid fraction).
set -euo pipefail
exe="$1"; bands="$2"; out="$3"
rm -rf "$out"
[ -f "$bands" ] || { echo "FAIL: no bands file $bands (scripts/record_bands.py --write makes it)"; exit 1; }
mapfile -t args < <(/usr/bin/python3 -c "import json,sys; print('\n'.join(json.load(open(sys.argv[1]))['args']))" "$bands")
[ ${#args[@]} -gt 0 ] || { echo "FAIL: $bands names no arguments"; exit 1; }
"$exe" "${args[@]}" --seed 1 --out "$out" >/dev/null
/usr/bin/python3 - "$bands" "$out/summary.json" <<'PY'
import json, sys
bands, s = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
bad = []
for key in ("q_over_p", "solid_fraction"):
    lo, hi = bands[key]["band"]
    v = s["bulk"][key]["mean"]
    print(f"{key}: {v:.5f} in [{lo:.5f}, {hi:.5f}]?", "yes" if lo <= v <= hi else "NO")
    if not lo <= v <= hi:
        bad.append(key)
if bad:
    sys.exit("FAIL: outside the recorded bands: " + ", ".join(bad))
PY
