#!/bin/sh
# test_resume.sh BAGNOLD KILLS [ARGS] — a sweep killed with SIGKILL at random
# moments, KILLS times, then resumed, gives the same numbers bit for bit as
# one uninterrupted run; after every kill each finished run file is whole
# (h5dump reads it); and a snapshot's layout is H5MD as an independent
# reader (h5ls, h5dump) sees it.
set -u
bagnold=$1
kills=${2:-10}
args=${3:-}  # the sweep's own, e.g. "adaptive=1 strain=0.3"
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-resume-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

"$bagnold" run --quiet "$here/sweep.lua" $args > "$work/reference.txt" || fail "reference run"

# random moments: the total run takes a few seconds
seed=$$
for i in $(seq 1 "$kills"); do
  # --resume once the directory is there (a missing one is refused, as a typo)
  resume=$([ -d "$work/out/runs" ] && echo --resume)
  "$bagnold" run --quiet $resume "$here/sweep.lua" out="$work/out" $args > /dev/null 2>"$work/err" &
  pid=$!
  seed=$(( (seed * 1103515245 + 12345) % 2147483648 ))
  sleep "0.$(( seed % 900 + 50 ))"
  kill -9 "$pid" 2>/dev/null
  wait "$pid"
  rc=$?
  # a process forked from the killed one (LeakSanitizer's tracer) may hold
  # the directory's lock a moment longer: a batch system's restart waits too
  [ -e "$work/out/.lock" ] && flock -w 60 "$work/out/.lock" true
  [ "$rc" -eq 137 ] || [ "$rc" -eq 0 ] || { cat "$work/err" >&2; fail "run $i ended with $rc"; }
  for f in "$work"/out/runs/*.h5; do
    [ -e "$f" ] || continue
    h5dump -H "$f" > /dev/null 2>&1 || fail "after kill $i, $f is not readable"
  done
done
"$bagnold" run --quiet --resume "$here/sweep.lua" out="$work/out" $args > "$work/resumed.txt" \
  || fail "the final resume"
cmp "$work/reference.txt" "$work/resumed.txt" || {
  diff "$work/reference.txt" "$work/resumed.txt" >&2; fail "resumed numbers differ"; }
[ "$(ls "$work/out/runs" | wc -l)" -eq 8 ] || fail "expected 8 finished runs"
[ -z "$(ls "$work/out/checkpoints")" ] || {
  ls -l "$work/out/checkpoints" >&2; fail "checkpoints left behind"; }

# an interrupted measurement resumed with another length: the message says
# which option, the length it was started with, and what to do
cat > "$work/long.lua" <<'LUA'
local a = bagnold.args{out = "", strain = 1}
local store = bagnold.open(a.out, bagnold.resuming and "append" or "new")
local sys, pending = store:resume("long")
if not sys then
  sys = bagnold.system{N = 256, phi = 0.8, Q = 1, rate = 1e-3, seed = 2}
end
sys:measure{strain = a.strain, resume = pending, store = store, name = "long",
            checkpoint = {wall = 0, strain = 0.01}}
LUA
"$bagnold" run --quiet "$work/long.lua" out="$work/long" strain=50 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do [ -e "$work/long/checkpoints/long.h5" ] && break; sleep 0.05; done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
[ -e "$work/long/checkpoints/long.h5" ] || fail "the long measurement left no checkpoint"
[ -e "$work/long/.lock" ] && flock -w 60 "$work/long/.lock" true
out=$("$bagnold" run --quiet --resume "$work/long.lua" out="$work/long" strain=30 2>&1) \
  && fail "a resume with another length went on: $out"
echo "$out" | grep -q "started with strain = 50 (500000 steps), not the strain = 30 asked: resume with the length" \
  || fail "the message does not say which length: $out"

# the H5MD layout of a run's final snapshot, seen by h5ls and h5dump
f=$(ls "$work"/out/runs/*.h5 | head -n 1)
name=$(basename "$f" .h5)
h5ls -r "$f" > "$work/ls.txt" || fail "h5ls"
for want in "/h5md " "/particles/$name/position/value Dataset {1/Inf, 256, 2}" \
            "/particles/$name/velocity/value Dataset {1/Inf, 256, 2}" \
            "/particles/$name/position/step Dataset {1/Inf}" \
            "/particles/$name/box/edges Dataset {2}" \
            "/particles/$name/box/lees_edwards_offset/value Dataset {1/Inf}" \
            "/particles/$name/species Dataset {256}" "/observables/$name/Z/value Dataset {" \
            "/runs/$name/averages/Bp Dataset {SCALAR}" \
            "/runs/$name/theta Dataset {72}"; do
  grep -qF "$want" "$work/ls.txt" || { cat "$work/ls.txt" >&2; fail "h5ls lacks '$want'"; }
done
h5dump -a /h5md/version "$f" | grep -q "1, 1" || fail "h5md version is not 1.1"
h5dump -a "/particles/$name/box/boundary" "$f" | grep -q '"periodic"' \
  || fail "box boundary is not periodic"
h5dump -a "/particles/$name/box/dimension" "$f" | grep -q "(0): 2" || fail "box dimension"
# what h5py users expect: integers as integers, strings as UTF-8 str,
# a unit on every average and series, and step and time shared (H5MD)
h5dump -a "/runs/$name/N" "$f" | grep -q "H5T_STD_I64LE" || fail "N is not stored as an integer"
h5dump -a "/runs/$name/seed" "$f" | grep -q "H5T_STD_I64LE" || fail "seed is not an integer"
h5dump -a "/runs/$name/phi" "$f" | grep -q "H5T_IEEE_F64LE" || fail "phi is not a double"
h5dump -a "/runs/$name/bagnold_version" "$f" | grep -q "H5T_CSET_UTF8" \
  || fail "strings are not UTF-8"
h5dump -a "/runs/$name/bagnold_version" "$f" | grep -q "STRSIZE H5T_VARIABLE" \
  || fail "strings are not variable-length"
h5dump -a "/runs/$name/averages/p/unit" "$f" | grep -q '"m_0 tau_e-2"' || fail "unit of p"
h5dump -a "/runs/$name/averages/Bp/unit" "$f" | grep -q '"1"' || fail "unit of Bp"
h5dump -a "/runs/$name/averages/Bp/err" "$f" | grep -q "H5T_IEEE_F64LE" || fail "err of Bp"
h5dump -a "/observables/$name/E_kin/value/unit" "$f" | grep -q '"m_0 d_s+2 tau_e-2"' \
  || fail "unit of the E_kin series"
h5dump -a "/particles/$name/position/value/unit" "$f" | grep -q '"d_s"' || fail "unit of position"
[ "$(h5ls -v "$f/observables/$name/Z/step" | grep Location)" = \
  "$(h5ls -v "$f/observables/$name/strain/step" | grep Location)" ] \
  || fail "the series' step is not shared (one dataset, linked)"
echo "0 failed ($kills kills)"
