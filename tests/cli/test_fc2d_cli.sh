#!/usr/bin/env bash
# gouge-fc2d as a user runs it: JSON with the documented keys for a solved
# problem (exit 0), a clear "not converged" (exit 1) for a capped one, and a
# one-line error naming the file and the line (exit 2) for broken files.
set -u
exe="$1"; data="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
out=$("$exe" "$data/FrictionContactProblem00237.dat" --out "$work/sol.txt"); rc=$?
[ $rc -eq 0 ] || { echo "FAIL: exit $rc on 00237"; fail=1; }
/usr/bin/python3 - "$out" "$work/sol.txt" <<'PY' || fail=1
import json, sys
j = json.loads(sys.argv[1])
for k in ("contacts", "solver", "iterations", "seconds", "error", "converged"):
    assert k in j, k
assert j["contacts"] == 376 and j["converged"] and j["error"] <= 1e-8, j
lines = open(sys.argv[2]).read().split()
assert len(lines) == 4 * 376, len(lines)
print("ok   00237:", j["solver"], j["iterations"], "iterations, error", j["error"])
PY
err=$("$exe" "$data/fc2d_granularflowonwall_02020_00213.dat" --max-iter 50 2>&1 >/dev/null); rc=$?
[ $rc -eq 1 ] && echo "$err" | grep -q "not converged" && echo "ok   capped: $err" || { echo "FAIL: capped run: exit $rc, '$err'"; fail=1; }
expect_error() {  # file-content what
  printf '%s' "$1" > "$work/bad.dat"
  local err rc
  err=$("$exe" "$work/bad.dat" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 2 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || ! printf '%s' "$err" | grep -q -- "$2"; then
    echo "FAIL: '$1' -> exit $rc, '$err' (wanted '$2')"; fail=1
  else
    echo "ok   $err"
  fi
}
expect_error "" "bad.dat: line 1: the file ends"
expect_error "2 2 0 4 4 4 4 1 2 3" "line 1: the file ends where an entry of the dense W was expected"
expect_error "$(head -c 3000 "$data/FrictionContactProblem00031.dat")" "the file ends"
expect_error "2 x" "'x' is not an integer"
err=$("$exe" "$work/missing.dat" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$err" | grep -q "cannot open" || { echo "FAIL: missing file: $rc '$err'"; fail=1; }
err=$("$exe" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$err" | grep -q "FILE is required" || { echo "FAIL: no file: $rc '$err'"; fail=1; }
err=$("$exe" "$data/FrictionContactProblem00031.dat" --solver apgd 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$err" | grep -q "solver" || { echo "FAIL: bad solver: $rc '$err'"; fail=1; }
exit $fail
