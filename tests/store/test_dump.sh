#!/bin/sh
# test_dump.sh BAGNOLD — measure{dump = ...} streams its trajectory to the
# disk: killed with SIGKILL mid-run, a run leaves a readable trajectory of
# the frames so far (those of an uninterrupted run, bit for bit, as
# bagnold export writes them); resumed from its last checkpoint, it cuts
# the frames made after it and appends its own, ending with the
# uninterrupted run's trajectory. A dump.every that is no whole number of
# samples is said.
set -u
bagnold=$1
dump="$(cd "$(dirname "$0")" && pwd)/dump.lua"
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-dump-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
traj=trajectories/N256_phi0.8_Q10_rate0.001_run1.h5
export_of() { "$bagnold" export "$1/$traj" --xyz "$2" > /dev/null || fail "export of $1"; }

"$bagnold" run --quiet "$dump" out="$work/ref" || fail "the uninterrupted run"
export_of "$work/ref" "$work/ref.xyz"
[ "$(grep -c Lattice "$work/ref.xyz")" -eq 41 ] || fail "not 41 frames in 20 strain"

# killed after its first checkpoint (strain 3), with frames made since
"$bagnold" run --quiet "$dump" out="$work/killed" cstrain=3 2> /dev/null &
pid=$!
n=0
until ls "$work"/killed/checkpoints/*.h5 > /dev/null 2>&1; do
  n=$((n + 1)); [ "$n" -lt 300 ] || fail "no checkpoint after 30 s"; sleep 0.1
done
sleep 0.2
kill -9 "$pid"
wait "$pid"
[ $? -eq 137 ] || fail "the run ended before it was killed: make it longer"
h5dump -H "$work/killed/$traj" > /dev/null 2>&1 || fail "the killed run's trajectory is unreadable"
export_of "$work/killed" "$work/killed.xyz"
frames=$(grep -c Lattice "$work/killed.xyz")
[ "$frames" -ge 7 ] || fail "only $frames frames after strain 3"
head -n "$(wc -l < "$work/killed.xyz")" "$work/ref.xyz" | cmp -s - "$work/killed.xyz" \
  || fail "the killed run's $frames frames are not the uninterrupted run's"
"$bagnold" run --quiet --resume "$dump" out="$work/killed" cstrain=3 || fail "the resume"
export_of "$work/killed" "$work/resumed.xyz"
cmp -s "$work/ref.xyz" "$work/resumed.xyz" || fail "the resumed trajectory differs: $(grep -c \
  Lattice "$work/resumed.xyz") frames"
[ ! -e "$work/killed/trajectories/N256_phi0.8_Q10_rate0.001_run1.from"* ] \
  || fail "a second trajectory file"

# every 0.05 strain of samples every 0.013: a frame every 4 samples, said
"$bagnold" run -e "local s = bagnold.system{N = 64, phi = 0.8, Q = 1, rate = 1e-3}
  s:measure{strain = 0.2, every = 0.013, dump = {every = 0.05, file = '$work/t.h5'}}" \
  2> "$work/err" || fail "the dump with a rounded every"
grep -q "dump.every = 0.05 is not a whole number of samples .*strain 0.052" "$work/err" \
  || { cat "$work/err" >&2; fail "no word of the rounded dump.every"; }
echo "0 failed"
