#!/bin/sh
# test_parallel.sh BAGNOLD [mpi|nompi] — a sweep gives the same numbers, bit for bit,
# run serially, with -j 2 and -j 3, in three shards, and over 2 MPI ranks
# (when built with MPI); a worker killed mid-sweep loses only its chain's
# unfinished run, and --resume completes the sweep.
set -u
bagnold=$1
with_mpi=${2:-mpi}
sweep="$(cd "$(dirname "$0")/.." && pwd)/store/sweep.lua"
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-parallel-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
# whether process $1 has ended: a dead rank nobody reaps (PID 1 of some
# containers never waits) lingers as a zombie that kill -0 still finds
gone() { ! kill -0 "$1" 2> /dev/null || grep -q ') [ZX] ' "/proc/$1/stat" 2> /dev/null; }
same() { cmp -s "$work/serial.txt" "$1" || { diff "$work/serial.txt" "$1" >&2; fail "$2"; }; }

"$bagnold" run --quiet -j 1 "$sweep" > "$work/serial.txt" || fail "serial run"
for j in 2 3; do
  "$bagnold" run --quiet -j $j "$sweep" > "$work/j$j.txt" || fail "-j $j"
  same "$work/j$j.txt" "-j $j differs from -j 1"
done

# shards into one directory: disjoint files, the union is the whole sweep
# (the first makes it: --resume refuses a directory that is not there)
for i in 1 2 3; do
  "$bagnold" run --quiet --shard $i/3 $([ $i -gt 1 ] && echo --resume) "$sweep" \
    out="$work/shards" > /dev/null \
    || fail "shard $i/3"
done
[ "$(ls "$work/shards/runs" | wc -l)" -eq 8 ] || fail "the shards did not write 8 runs"
# shards run one after another without --resume share the directory too,
# and each says that its table covers its own share
for i in 1 2 3; do
  "$bagnold" run --quiet --shard $i/3 "$sweep" out="$work/shards2" > "$work/shard$i.txt" \
    || fail "shard $i/3 without --resume"
done
[ "$(ls "$work/shards2/runs" | grep -c '\.h5$')" -eq 8 ] || fail "sequential shards: not 8 runs"
# shards that disagree on the sweep are refused, saying how: another
# argument (ratio = 1.4 beside 1.3 mixed two sweeps in one directory) or
# another count (--shard 2/3 beside 1/2 left runs uncomputed)
short="runs=1 rungs=1"
for bad in "2/2|strain=0.06|strain = 0.05, where this one has strain = 0.06" \
           "2/3|strain=0.05|shard_count = 2, where this one has shard_count = 3"; do
  shard=${bad%%|*} rest=${bad#*|}
  arg=${rest%%|*} said=${rest#*|}
  rm -rf "$work/disagree"
  "$bagnold" run --quiet --shard 1/2 "$sweep" $short strain=0.05 out="$work/disagree" \
    > /dev/null || fail "shard 1/2 of a pair"
  "$bagnold" run --quiet --shard "$shard" "$sweep" $short "$arg" out="$work/disagree" \
    > /dev/null 2> "$work/disagree.err" && fail "--shard $shard $arg beside 1/2 was accepted"
  grep -qF "$said" "$work/disagree.err" || fail "--shard $shard: $(cat "$work/disagree.err")"
  [ "$(ls "$work/disagree/runs" | wc -l)" -eq 1 ] || fail "--shard $shard $arg wrote a run"
done
"$bagnold" run --quiet --resume "$sweep" out="$work/shards" > "$work/union.txt" \
  || fail "reading the shards' union"
same "$work/union.txt" "the union of the shards differs from the serial sweep"

# kill one worker of a -j 2 sweep: its unfinished run is lost, nothing else
"$bagnold" run --quiet -j 2 "$sweep" out="$work/killed" > /dev/null 2> "$work/err" &
parent=$!
sleep 0.4
child=$(pgrep -P "$parent" | head -n 1)
[ -n "$child" ] && kill -9 "$child"
wait "$parent"
rc=$?
if [ -n "$child" ]; then
  [ "$rc" -eq 1 ] || fail "a sweep with a killed worker ended with $rc"
  grep -q "killed by signal 9" "$work/err" || { cat "$work/err" >&2; fail "no message"; }
fi
for f in "$work"/killed/runs/*.h5; do
  [ -e "$f" ] || continue
  h5dump -H "$f" > /dev/null 2>&1 || fail "$f damaged"
done
"$bagnold" run --quiet --resume -j 2 "$sweep" out="$work/killed" > "$work/resumed.txt" \
  || fail "resuming after the killed worker"
same "$work/resumed.txt" "resumed after a killed worker differs"

# MPI, two ranks on this machine
if [ "$with_mpi" = mpi ] && "$bagnold" --version | grep -q "MPI: yes" \
   && command -v mpirun > /dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  mpirun --oversubscribe -n 2 "$bagnold" run --quiet "$sweep" out="$work/mpi" > "$work/mpi.txt" \
    || fail "mpirun -n 2"
  same "$work/mpi.txt" "2 MPI ranks differ from serial"
  [ "$(ls "$work/mpi/runs" | wc -l)" -eq 8 ] || fail "MPI did not write 8 runs"
  # a rank killed mid-sweep: mpirun ends the job, the finished runs stay
  # whole, and --resume under mpirun completes the sweep
  timeout 120 mpirun --oversubscribe -n 2 "$bagnold" run --quiet "$sweep" out="$work/mpikill" \
    > /dev/null 2>&1 &
  launcher=$!
  sleep 1
  # a rank, not mpirun: the launcher is timeout, its child mpirun, whose
  # children are the ranks (killing mpirun itself would orphan the ranks,
  # which would go on writing beside the resumed sweep)
  ranks=$(pgrep -P "$(pgrep -P "$launcher" | head -n 1)" -x bagnold)
  rank=$(echo "$ranks" | head -n 1)
  [ -n "$rank" ] && kill -9 "$rank"
  wait "$launcher"
  # the other rank may outlive mpirun for a moment, as on a cluster until
  # the scheduler reaps it: reap it here, so that the resumed sweep below
  # runs alone (the store tolerates it, but the comparison wants one writer)
  for r in $ranks; do kill -9 "$r" 2> /dev/null; done
  for r in $ranks; do
    n=0
    until gone "$r"; do
      n=$((n + 1)); [ "$n" -lt 300 ] || fail "rank $r outlived SIGKILL by 30 s"; sleep 0.1
    done
  done
  for f in "$work"/mpikill/runs/*.h5; do
    [ -e "$f" ] || continue
    h5dump -H "$f" > /dev/null 2>&1 || fail "$f damaged by the killed rank"
  done
  mpirun --oversubscribe -n 2 "$bagnold" run --quiet --resume "$sweep" out="$work/mpikill" \
    > "$work/mpiresumed.txt" || fail "resuming under mpirun"
  same "$work/mpiresumed.txt" "resumed after a killed rank differs"
  # mpirun itself killed: its ranks notice (their parent is gone), write a
  # checkpoint and stop, instead of running on as orphans
  mpirun --oversubscribe -n 2 "$bagnold" run --quiet "$sweep" out="$work/mpiorphan" strain=50 \
    > /dev/null 2>&1 &
  runner=$!
  sleep 2
  ranks=$(pgrep -P "$runner" -x bagnold)
  [ -n "$ranks" ] || fail "no ranks found under mpirun"
  kill -9 "$runner"
  for r in $ranks; do
    n=0
    until gone "$r"; do
      n=$((n + 1)); [ "$n" -lt 300 ] || fail "rank $r outlived its killed mpirun by 30 s"
      sleep 0.1
    done
  done
  ls "$work"/mpiorphan/checkpoints/*.h5 > /dev/null 2>&1 \
    || fail "the orphaned ranks left no checkpoint"
else
  echo "(MPI part skipped: not built with MPI, or not asked for)"
fi
echo "0 failed"
