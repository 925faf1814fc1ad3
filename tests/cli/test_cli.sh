#!/usr/bin/env bash
# Bad options of gouge-shear: a one-line error naming the problem, exit status 2,
# before any work starts (no output directory is created).
set -u
exe="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
expect_error() {  # expect_error "what it must mention" args...
  local what="$1"; shift
  local err rc
  err=$("$exe" --out "$work/out" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL ($*): exit $rc, expected 2"; fail=1; return; fi
  if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then echo "FAIL ($*): error is not one line: $err"; fail=1; return; fi
  if ! printf '%s' "$err" | grep -q -- "$what"; then echo "FAIL ($*): '$err' does not name '$what'"; fail=1; return; fi
  if [ -e "$work/out" ]; then echo "FAIL ($*): work started"; fail=1; return; fi
  echo "ok   ($*): $err"
}
expect_error "mu-s" --mu-s -0.1
expect_error "mu-r" --mu-r -1
expect_error "dmin" --dmin 2.5 --dmax 2.4
expect_error "unknown option --frobnicate" --frobnicate 3
expect_error "particles" --particles abc
expect_error "strain" --strain 1e
expect_error "needs a value" --particles
expect_error "threads" --threads 2
expect_error "inertial-number" --inertial-number 2
expect_error "sides: 9 is not supported" --shape polygon --sides 9
expect_error "sides" --shape polygon --sides 2
expect_error "needs --shape polygon" --sides 6
expect_error "rolling friction is for disks" --shape polygon --sides 6 --mu-r 0.1
expect_error "not one of" --shape ellipse
"$exe" --help | grep -q -- "--mu-r" || { echo "FAIL: --help lists no --mu-r"; fail=1; }
exit $fail
