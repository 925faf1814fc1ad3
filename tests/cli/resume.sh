#!/usr/bin/env bash
# Checkpoint and restart of gouge-shear: a run stopped midway (simulated with
# --stop-after-steps, and by a real SIGINT) and resumed with --resume ends in
# the same state, bit for bit (state_hash), with the same time series and
# summary as the run that was never stopped; a SIGINT during the compaction
# stops it at once (exit 130, nothing written); broken or foreign checkpoints
# are refused with a one-line error and exit 2.
set -u
exe="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
same_run() {  # same_run name dirA dirB
  /usr/bin/python3 - "$2" "$3" "$1" <<'PY' || fail=1
import json, sys
a, b, name = sys.argv[1], sys.argv[2], sys.argv[3]
ja, jb = json.load(open(a + "/summary.json")), json.load(open(b + "/summary.json"))
timing = {"wall_seconds", "step_seconds", "stage_seconds", "contact_updates_per_second", "resumed"}
diff = [k for k in ja if k not in timing and ja[k] != jb.get(k)]
assert not diff, f"{name}: summaries differ in {diff}"
assert ja["state_hash"] == jb["state_hash"], (ja["state_hash"], jb["state_hash"])
assert jb["resumed"] is True and ja["status"] == jb["status"] == "completed"
for f in ("timeseries.csv", "pdf.csv", "profiles.csv"):
    assert open(a + "/" + f).read() == open(b + "/" + f).read(), f"{name}: {f} differs"
print(f"ok   {name}: state {ja['state_hash']} after {ja['steps']} steps, identical summaries and time series")
PY
}
for args in "--particles 80 --strain 0.04" "--particles 80 --strain 0.04 --mu-r 0.1" \
            "--particles 60 --strain 0.03 --shape polygon --sides 6" \
            "--particles 80 --strain 0.04 --mu-r 0.1 --cell lees-edwards" \
            "--particles 80 --strain 0.04 --mu-r 0.1 --check-every 8 --skip-open 16" \
            "--particles 60 --strain 0.03 --shape polygon --sides 6 --overlap-per-step 0"; do
  # shellcheck disable=SC2086
  "$exe" $args --quiet --checkpoint-every 40 --out "$work/a" >/dev/null || { echo "FAIL: $args"; fail=1; }
  # shellcheck disable=SC2086
  "$exe" $args --quiet --checkpoint-every 40 --out "$work/b" --stop-after-steps 70 >/dev/null 2>&1
  rc=$?; [ $rc -eq 130 ] || { echo "FAIL: the stopped run exited $rc, not 130"; fail=1; }
  # shellcheck disable=SC2086
  "$exe" $args --quiet --checkpoint-every 40 --out "$work/b" --resume >/dev/null || { echo "FAIL: resume $args"; fail=1; }
  same_run "$args" "$work/a" "$work/b"
  rm -rf "$work/a" "$work/b"
done

# a real SIGINT in the middle of the shear
args=(--particles 150 --strain 0.25 --quiet --checkpoint-every 0)
"$exe" "${args[@]}" --out "$work/a" >/dev/null
"$exe" "${args[@]}" --out "$work/b" >"$work/b.log" 2>&1 &
pid=$!
for _ in $(seq 1 400); do [ -f "$work/b/timeseries.csv" ] && break; sleep 0.05; done  # the shear has begun
sleep 0.5
kill -INT $pid; wait $pid; rc=$?
[ $rc -eq 130 ] || { echo "FAIL: SIGINT: exit $rc, not 130"; fail=1; }
[ -f "$work/b/checkpoint.bin" ] || { echo "FAIL: SIGINT left no checkpoint"; fail=1; }
"$exe" "${args[@]}" --out "$work/b" --resume >/dev/null || { echo "FAIL: resume after SIGINT"; fail=1; }
same_run "SIGINT at step $(grep -o 'interrupted at step [0-9]*' "$work/b.log" | grep -o '[0-9]*$')" "$work/a" "$work/b"

# a real SIGINT during the compaction (before anything is on disk): a prompt stop, exit 130, no output directory
"$exe" --particles 4000 --strain 0.1 --out "$work/d" >"$work/d.log" 2>&1 &
pid=$!
bad=0
for _ in $(seq 1 600); do grep -q "compacting: step" "$work/d.log" && break; sleep 0.05; done  # the compaction has begun
kill -INT "$pid"
for _ in $(seq 1 600); do kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
if kill -0 "$pid" 2>/dev/null; then
  echo "FAIL: SIGINT during the compaction did not stop it within 30 s"; kill -9 "$pid"; bad=1
fi
wait "$pid"; rc=$?
[ $rc -eq 130 ] || { echo "FAIL: SIGINT during the compaction: exit $rc, not 130"; bad=1; }
grep -q "interrupted during the compaction" "$work/d.log" || { echo "FAIL: no message: $(tail -1 "$work/d.log")"; bad=1; }
[ ! -e "$work/d" ] || { echo "FAIL: an interrupted compaction left $work/d"; bad=1; }
[ $bad -ne 0 ] || echo "ok   SIGINT during the compaction: $(grep "interrupted during" "$work/d.log")"
[ $bad -eq 0 ] || fail=1

# refusals: other options, a corrupted, a truncated, a foreign checkpoint, none at all
refuse() {  # refuse "what" args...
  local what="$1"; shift
  local err rc
  err=$("$exe" "$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 2 ] || [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ] || ! printf '%s' "$err" | grep -q -- "$what"; then
    echo "FAIL ($what): exit $rc, '$err'"; fail=1
  else
    echo "ok   $err"
  fi
}
"$exe" --particles 60 --strain 0.03 --quiet --out "$work/c" --stop-after-steps 20 >/dev/null 2>&1
cp "$work/c/checkpoint.bin" "$work/good.bin"
refuse "checkpoint was written with --mu-s 0.4, not 0.5" --particles 60 --strain 0.03 --mu-s 0.5 --out "$work/c" --resume
refuse "checkpoint was written with --particles 60, not 61" --particles 61 --strain 0.03 --out "$work/c" --resume
refuse "checkpoint was written with --check-every 1, not 4" --particles 60 --strain 0.03 --check-every 4 \
  --out "$work/c" --resume
refuse "checkpoint was written with --overlap-per-step 0.0, not 0.001" --particles 60 --strain 0.03 \
  --overlap-per-step 1e-3 --out "$work/c" --resume
# an option off its default is refused when the resume leaves it out, or gives another value
"$exe" --particles 60 --strain 0.03 --quiet --check-every 4 --out "$work/e" --stop-after-steps 20 >/dev/null 2>&1
refuse "checkpoint was written with --check-every 4, not 1" --particles 60 --strain 0.03 --out "$work/e" --resume
refuse "checkpoint was written with --check-every 4, not 5" --particles 60 --strain 0.03 --check-every 5 \
  --out "$work/e" --resume
# a checkpoint of before --check-every (its fingerprint without the key) resumes as k = 1, and one that names
# an option this program does not have is refused: the fingerprint (the payload's first string) rewritten
fingerprint() {  # fingerprint in out python-expression-on-j
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import json, struct, sys
src, dst, edit = sys.argv[1], sys.argv[2], sys.argv[3]
raw = open(src, "rb").read()
head, n = raw[:12], struct.unpack_from("<Q", raw, 12)[0]
payload = raw[20:20 + n]
size = struct.unpack_from("<Q", payload, 0)[0]
j = json.loads(payload[8:8 + size])
exec(edit)
text = json.dumps(j, separators=(",", ":")).encode()
payload = struct.pack("<Q", len(text)) + text + payload[8 + size:]
h = 1469598103934665603
for byte in payload:
    h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
open(dst, "wb").write(head + struct.pack("<Q", len(payload)) + payload + struct.pack("<Q", h))
PY
}
mkdir -p "$work/old" "$work/alien"
fingerprint "$work/good.bin" "$work/old/checkpoint.bin" 'del j["check-every"]; del j["polygon-contacts"]'
refuse "checkpoint was written with --check-every 1, not 4" --particles 60 --strain 0.03 --check-every 4 \
  --out "$work/old" --resume
if "$exe" --particles 60 --strain 0.03 --quiet --out "$work/old" --resume >/dev/null 2>&1; then
  echo "ok   a disk checkpoint without check-every and polygon-contacts resumes as --check-every 1"
else
  echo "FAIL: a checkpoint without check-every did not resume"; fail=1
fi
# a polygon checkpoint of before the polygon contacts' revision 2 (its fingerprint without the key) is refused;
# a disk checkpoint resumed as polygons is refused by its options, named before any revision
"$exe" --particles 60 --strain 0.03 --shape polygon --sides 6 --quiet --out "$work/p" --stop-after-steps 20 >/dev/null 2>&1
mkdir -p "$work/oldpoly" "$work/disk"
cp "$work/good.bin" "$work/disk/checkpoint.bin"
fingerprint "$work/p/checkpoint.bin" "$work/oldpoly/checkpoint.bin" 'del j["polygon-contacts"]'
refuse "checkpoint's polygon-contacts are of revision 1, this gouge-shear's of revision 2" --particles 60 --strain 0.03 \
  --shape polygon --sides 6 --out "$work/oldpoly" --resume
refuse "checkpoint was written with --shape \"disk\", not \"polygon\"" --particles 60 --strain 0.03 --overlap-per-step 0 \
  --shape polygon --sides 6 --out "$work/disk" --resume
fingerprint "$work/good.bin" "$work/alien/checkpoint.bin" 'j["frobnicate"] = 3'
refuse "checkpoint was written with --frobnicate 3, an option this gouge-shear does not have" --particles 60 \
  --strain 0.03 --out "$work/alien" --resume
/usr/bin/python3 -c "
import sys; p = sys.argv[1]; b = bytearray(open(p, 'rb').read()); b[len(b) // 2] ^= 0x40; open(p, 'wb').write(b)" \
  "$work/c/checkpoint.bin"
refuse "corrupted checkpoint (checksum mismatch)" --particles 60 --strain 0.03 --out "$work/c" --resume
head -c 5000 "$work/good.bin" > "$work/c/checkpoint.bin"
refuse "truncated or padded checkpoint" --particles 60 --strain 0.03 --out "$work/c" --resume
printf 'not a checkpoint at all, but long enough to have a header' > "$work/c/checkpoint.bin"
refuse "not a checkpoint of this program" --particles 60 --strain 0.03 --out "$work/c" --resume
refuse "no checkpoint in" --particles 60 --strain 0.03 --out "$work/none" --resume
exit $fail
