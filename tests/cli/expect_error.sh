# expect_error "what it must mention" args...: runs "$exe" --out "$work/out"
# with the arguments and requires a one-line error naming `what`, exit status
# 2 and no output directory (nothing started). Sourced by the CLI tests, which
# set exe, work and fail.
expect_error() {
  local what="$1"; shift
  local err rc
  err=$("$exe" --out "$work/out" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ]; then echo "FAIL ($*): exit $rc, expected 2"; fail=1; return; fi
  if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then echo "FAIL ($*): error is not one line: $err"; fail=1; return; fi
  if ! printf '%s' "$err" | grep -q -- "$what"; then echo "FAIL ($*): '$err' does not name '$what'"; fail=1; return; fi
  if [ -e "$work/out" ]; then echo "FAIL ($*): work started"; fail=1; return; fi
  echo "ok   ($*): $err"
}
