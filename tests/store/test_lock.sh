#!/bin/sh
# test_lock.sh BAGNOLD — one writer at a time in a results directory: a
# second sweep into a directory being written is refused at once, naming
# the holder, whether it runs the same script or another; a lock whose
# holder was killed is taken over; the shards of one sweep, run at the
# same time, share the directory, and each run is computed by one process.
set -u
bagnold=$1
here=$(cd "$(dirname "$0")" && pwd)
sweep="$here/sweep.lua"
small="runs=1 rungs=1"
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-lock-XXXXXX")
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
# waits (at most 60 s) for file $1 to be there
await() {
  n=0
  until [ -e "$1" ]; do n=$((n + 1)); [ "$n" -lt 600 ] || fail "no $1"; sleep 0.1; done
}
other="$work/other.lua"
cat > "$other" <<LUA
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = ""}
protocol.sweep{N = 64, phi = 0.7, Q = 3, rates = {1e-2}, runs = 1, strain = 0.1, out = a.out}
LUA

# the first writer, long enough to be there while the others try
"$bagnold" run --quiet -j 2 "$sweep" $small strain=200 out="$work/d" > /dev/null 2>&1 &
first=$!
await "$work/d/.lock"
sleep 0.2  # its holder's line follows the lock at once
for script in "$sweep" "$other"; do
  for resume in "" --resume; do
    out=$("$bagnold" run --quiet $resume "$script" out="$work/d" 2>&1)
    rc=$?
    [ "$rc" -eq 1 ] || fail "a second writer ($script $resume) exited $rc: $out"
    echo "$out" | grep -q "is being written by another bagnold (pid $first on host" \
      || fail "the refusal does not name the holder: $out"
    # a refusal is the user's to act on, not a bug: it names the script's
    # line, not the library's (it ended "(raised at bagnold/results.lua:46)")
    ! echo "$out" | grep -q "raised at" || fail "the refusal names the library's line: $out"
  done
done
echo "second writers refused while pid $first writes"
# killed: its lock goes with it, and the directory is anyone's again
kill -9 "$first"
wait "$first" 2>/dev/null
"$bagnold" run -e "bagnold.open('$work/d', 'append')" || fail "a killed writer's lock was not taken over"
echo "a killed writer's lock taken over"

# a writer's lock file removed under it: a second writer is refused all
# the same (it locked a new .lock beside the first, and wrote)
"$bagnold" run --quiet "$sweep" $small strain=200 out="$work/r" > /dev/null 2>&1 &
third=$!
await "$work/r/.lock"
sleep 0.2
rm "$work/r/.lock"
for writer in "table $work/r --write" "run -e bagnold.open('$work/r','update')"; do
  # shellcheck disable=SC2086
  out=$("$bagnold" $writer 2>&1) && fail "with .lock removed, a second writer ($writer) ran"
  echo "$out" | grep -q "whose lock file .* was removed or replaced" \
    || fail "the refusal does not say the lock file went: $out"
done
kill -9 "$third"
wait "$third" 2>/dev/null
echo "second writers refused with the lock file removed"

# two shards at once: one directory, disjoint runs, the union is the sweep
"$bagnold" run --quiet -j 1 "$sweep" $small > "$work/serial.txt" || fail "serial run"
"$bagnold" run --quiet --shard 1/2 "$sweep" $small out="$work/s" > /dev/null 2> "$work/s1.err" &
s1=$!
"$bagnold" run --quiet --shard 2/2 "$sweep" $small out="$work/s" > /dev/null 2> "$work/s2.err" \
  || { cat "$work/s2.err" >&2; fail "shard 2/2 beside shard 1/2"; }
wait "$s1" || { cat "$work/s1.err" >&2; fail "shard 1/2 beside shard 2/2"; }
"$bagnold" run --quiet --resume "$sweep" $small out="$work/s" > "$work/union.txt" || fail "union"
cmp -s "$work/serial.txt" "$work/union.txt" || fail "the concurrent shards' union differs"
# a shard run twice at once: its run is computed by one process only
"$bagnold" run --quiet --shard 1/2 "$sweep" $small strain=200 out="$work/t" > /dev/null 2>&1 &
t1=$!
await "$work/t/.runs.lock"
sleep 0.2  # the claim follows the file's creation at once
"$bagnold" run --quiet --shard 1/2 --resume "$sweep" $small strain=200 out="$work/t" \
  > /dev/null 2> "$work/t2.err"
t2=$?
kill -9 "$t1"
[ "$t2" -eq 1 ] && grep -q "is being computed by another process (pid $t1)" "$work/t2.err" \
  || { cat "$work/t2.err" >&2; fail "the same shard twice at once was not refused per run"; }
echo "concurrent shards: the union is the sweep; a run is never computed twice"
echo "1 passed, 0 failed"
