#!/bin/sh
# test_eta.sh BAGNOLD — the ETA of a resumed measurement counts what this
# process does against what is left (issue 39 §8). One run of 6e6 steps is
# stopped by SIGTERM at 80% and resumed; at the resumed part's first thermo
# row past 85%, ETA[s] must lie within a factor 3 of the time the run then
# took to end (wall[s] of its last row, plus that row's ETA). Counting the
# steps before the checkpoint at this process's speed, as it once did, gives
# 0.05/0.85 of that: 17 times too short.
set -u
bagnold=$1
script="$(cd "$(dirname "$0")" && pwd)/eta.lua"
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-eta-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; cat "$work/stderr2" >&2 2>/dev/null; exit 1; }
steps=6000000  # 600 strain at rate 1e-3, dt 0.1
setsid "$bagnold" run --thermo 0 --thermo-every 60000 "$script" out="$work/out" \
  > /dev/null 2> "$work/stderr" &
pid=$!
n=0
until awk -v s=$((steps * 8 / 10)) '/^thermo N/ && $3 >= s { found = 1 } END { exit !found }' \
      "$work/stderr" 2>/dev/null; do
  n=$((n + 1)); [ "$n" -lt 3000 ] || fail "not at 80% after 300 s"; sleep 0.1
  kill -0 "$pid" 2>/dev/null || fail "the first part ended before 80%"
done
kill -TERM -"$pid"
wait "$pid"
[ $? -eq 143 ] || fail "the first part did not exit 143"
"$bagnold" run --resume --thermo 0 --thermo-every 60000 "$script" out="$work/out" \
  > /dev/null 2> "$work/stderr2" || fail "the resumed part"
# columns: thermo run step ... wall[s] (12) speed (13) ETA[s] (14)
awk -v s=$((steps * 85 / 100)) '
  /^thermo N/ { if (!row && $3 >= s) { row = 1; wall = $12; eta = $14 }
                last_wall = $12; last_eta = $14 }
  END {
    if (!row) { print "no resumed row past 85%"; exit 1 }
    left = last_wall - wall + last_eta
    printf "ETA %g s at 85%%; the run then took %g s more\n", eta, left
    if (!(eta > left / 3 && eta < 3 * left)) { print "not within a factor 3"; exit 1 }
  }' "$work/stderr2" || fail "the resumed ETA"
echo "0 failed"
