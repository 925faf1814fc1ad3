#!/usr/bin/env bash
# Bad options of gouge-shear: a one-line error naming the problem, exit status 2,
# before any work starts (no output directory is created).
set -u
exe="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
# shellcheck source=expect_error.sh
source "$(dirname "$0")/expect_error.sh"
expect_error "mu-s" --mu-s -0.1
expect_error "mu-r" --mu-r -1
expect_error "dmin" --dmin 2.5 --dmax 2.4
expect_error "not expected: 3 --frobnicate" --frobnicate 3
expect_error "particles" --particles abc
expect_error "strain" --strain 1e
expect_error "particles: 1 required" --particles
expect_error "threads" --threads 0
expect_error "threads" --threads 65
expect_error "relaxation: 2 is out of range" --relaxation 2
expect_error "relaxation: 0 is out of range" --relaxation 0
expect_error "inertial-number" --inertial-number 2
expect_error "sides: 9 is not supported" --shape polygon --sides 9
expect_error "sides" --shape polygon --sides 2
expect_error "needs --shape polygon" --sides 6
expect_error "rolling friction is for disks" --shape polygon --sides 6 --mu-r 0.1
expect_error "shape: ellipse not in {disk,polygon}" --shape ellipse
expect_error "max-overlap" --max-overlap -1
expect_error "redetect needs a swept alert" --alert-sweep 0 --redetect 2
expect_error "alert-sweep: -1 is out of range" --alert-sweep -1
expect_error "max-unconverged-steps" --max-unconverged-steps -3
expect_error "fc2d-at: 'x' is not a number" --fc2d-at 3,x
expect_error "fc2d-at: 0 is out of range \[1, " --fc2d-at 0
expect_error "config.toml was not readable" --config /nonexistent/config.toml
printf 'frobnicate=3\n' > "$work/unknown.toml"
expect_error "frobnicate" --config "$work/unknown.toml"
printf 'particles=abc\n' > "$work/malformed.toml"
expect_error "particles: 'abc' is not a number" --config "$work/malformed.toml"
expect_error "tol: 'abc' is not a number" --tol abc
expect_error "no rolling unknown" --fc2d-at 3 --mu-r 0.1
expect_error "bulk-margin 30 leaves no bulk window" --particles 100 --bulk-margin 30
"$exe" --help | grep -q -- "--mu-r" || { echo "FAIL: --help lists no --mu-r"; fail=1; }

# failures detected while running: exit 3, the step, the quantity and the bound named, results kept
expect_failure() {  # expect_failure "what" args...
  local what="$1"; shift
  rm -rf "$work/run"
  local err rc
  err=$("$exe" --particles 60 --strain 0.02 --quiet --out "$work/run" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 3 ]; then echo "FAIL ($*): exit $rc, expected 3"; fail=1; return; fi
  if ! printf '%s' "$err" | grep -q -- "$what"; then echo "FAIL ($*): '$err' does not name '$what'"; fail=1; return; fi
  if ! grep -q '"status": "failed"' "$work/run/summary.json"; then echo "FAIL ($*): no failed summary"; fail=1; return; fi
  if [ "$(wc -l < "$work/run/timeseries.csv")" -lt 2 ]; then echo "FAIL ($*): the time series was lost"; fail=1; return; fi
  echo "ok   ($*): $err"
}
expect_failure "step 1: the largest overlap is .* beyond the bound 1e-09 d (--max-overlap)" --max-overlap 1e-9
expect_failure "step 4: the solver hit its iteration cap on 4 consecutive steps" --max-iter 1 --max-overlap 0 \
  --max-unconverged-steps 4
exit $fail
