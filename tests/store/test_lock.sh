#!/bin/sh
# test_lock.sh BAGNOLD — one writer at a time in a results directory: a
# second sweep into a directory being written is refused at once, naming
# the holder, whether it runs the same script or another; the first loses
# nothing and mixes nothing in; a lock whose holder was killed is taken
# over; the shards of one sweep, run at the same time, share the directory
# and compute each run once.
set -u
bagnold=$1
here=$(cd "$(dirname "$0")" && pwd)
sweep="$here/sweep.lua"
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-lock-XXXXXX")
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
other="$work/other.lua"
cat > "$other" <<LUA
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = ""}
protocol.sweep{N = 64, phi = 0.7, Q = 3, rates = {1e-2}, runs = 1, strain = 0.1, out = a.out}
LUA

"$bagnold" run --quiet -j 1 "$sweep" > "$work/serial.txt" || fail "serial run"
# the first writer: the sweep with checkpoints, slowed to a long run
"$bagnold" run --quiet -j 2 "$sweep" out="$work/d" strain=4 > "$work/first.txt" 2>&1 &
first=$!
for _ in $(seq 100); do [ -s "$work/d/.lock" ] && break; sleep 0.1; done
[ -s "$work/d/.lock" ] || fail "the first sweep took no lock"
for script in "$sweep" "$other"; do
  for resume in "" --resume; do
    out=$("$bagnold" run --quiet $resume "$script" out="$work/d" 2>&1)
    rc=$?
    [ "$rc" -eq 1 ] || fail "a second writer ($script $resume) exited $rc: $out"
    echo "$out" | grep -q "is being written by another bagnold (pid $first on host" \
      || fail "the refusal does not name the holder: $out"
  done
done
echo "second writers refused while pid $first writes"
# killed: its lock goes with it, and the directory is anyone's again
kill -9 "$first"
wait "$first" 2>/dev/null
"$bagnold" run --quiet --resume -j 2 "$sweep" out="$work/d" strain=4 > /dev/null \
  || fail "the lock of a killed writer was not taken over"
[ "$(ls "$work/d/runs" | grep -c '\.h5$')" -eq 8 ] || fail "not 8 runs after the takeover"
echo "a killed writer's lock taken over"

# two shards at once: one directory, disjoint runs, the union is the sweep
"$bagnold" run --quiet --shard 1/2 "$sweep" out="$work/s" > /dev/null 2> "$work/s1.err" &
s1=$!
"$bagnold" run --quiet --shard 2/2 "$sweep" out="$work/s" > /dev/null 2> "$work/s2.err" \
  || { cat "$work/s2.err" >&2; fail "shard 2/2 beside shard 1/2"; }
wait "$s1" || { cat "$work/s1.err" >&2; fail "shard 1/2 beside shard 2/2"; }
"$bagnold" run --quiet --resume "$sweep" out="$work/s" > "$work/union.txt" || fail "union"
cmp -s "$work/serial.txt" "$work/union.txt" || fail "the concurrent shards' union differs"
# a shard run twice at once: each run is computed by one process only
"$bagnold" run --quiet --shard 1/2 "$sweep" out="$work/t" strain=2 > /dev/null 2> "$work/t1.err" &
t1=$!
sleep 1
"$bagnold" run --quiet --shard 1/2 --resume "$sweep" out="$work/t" strain=2 > /dev/null 2> "$work/t2.err"
t2=$?
wait "$t1"
[ "$t2" -eq 1 ] && grep -q "is being computed by another process" "$work/t2.err" \
  || { cat "$work/t2.err" >&2; fail "the same shard twice at once was not refused per run"; }
echo "concurrent shards: the union is the sweep; a run is never computed twice"
echo "1 passed, 0 failed"
