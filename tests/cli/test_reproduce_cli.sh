#!/usr/bin/env bash
# Bad options of gouge-reproduce: a one-line error naming the problem, exit 2,
# nothing started (no output directory).
set -u
exe="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
# shellcheck source=expect_error.sh
source "$(dirname "$0")/expect_error.sh"
expect_error "mu-r: 'x' is not a number" --mu-r 0,x
expect_error "mu-r: -0.1 is outside" --mu-r -0.1
expect_error "sides: 9 is not supported" --sides 4,9
expect_error "sides: 4.5 is not supported" --sides 4.5
expect_error "no runs" --mu-r "" --sides ""
expect_error "seeds" --seeds 0
expect_error "particles" --particles 1
expect_error "exclude each other" --list --collect
expect_error "is not an executable" --gouge-shear /nonexistent/gouge-shear
expect_error "not expected: --frobnicate" --frobnicate
expect_error "threads" --threads 0
exit $fail
