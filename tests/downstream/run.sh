#!/usr/bin/env bash
# Installs gouge from the build tree into a scratch prefix, then configures and
# builds each project of examples/downstream against it with find_package(gouge)
# and runs it briefly: the inclined plane (a scene of its own) and the wet
# column (a law of its own, with its tests).
set -euo pipefail
build="$1"; src="$2"
work="$build/downstream-test"
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
for project in inclined_plane wet_column; do
  cmake -S "$src/examples/downstream/$project" -B "$work/$project" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$work/$project" >/dev/null
done
# the downstream law against its enumeration oracle and closed forms
"$work/wet_column/test-capillary-coulomb"
# a short wet column: dry collapses, strongly wet stands
"$work/wet_column/wet-column" --columns 4 --rows 12 --bond 0,100 --time 12 --out "$work/wet"
awk -F, 'NR == 2 && $2 > 0.8 { print "dry column did not collapse: height " $2 " of the column'"'"'s"; bad = 1 }
         NR == 3 && $2 < 0.95 { print "wet column did not stand: height " $2 " of the column'"'"'s"; bad = 1 }
         END { exit bad }' "$work/wet/summary.csv"
# a short inclined plane: a layer left at rest at 8 degrees carries its weight on the base, ratio tan(8 deg)
"$work/inclined_plane/inclined-plane" --width 10 --thickness 5 --angles 8 --launch-angle 0 --launch-time 0 \
  --time 6 --out "$work/incline"
awk -F, 'NR == 2 && ($3 != "stopped" || ($6 - $2) > 0.01 || ($2 - $6) > 0.01) {
           print "inclined plane at 8 degrees: " $3 ", base ratio " $6 " against tan " $2; bad = 1 }
         END { exit bad }' "$work/incline/summary.csv"
# bad input: a clear message and a non-zero exit
if "$work/inclined_plane/inclined-plane" --angles 90 --out "$work/bad" 2>"$work/bad.err"; then
  echo "inclined-plane accepted an angle of 90 degrees"; exit 1
fi
grep -q "angles" "$work/bad.err" || { echo "no message naming --angles:"; cat "$work/bad.err"; exit 1; }
echo "downstream projects built against the installed package and ran"
