#!/bin/sh
# test_signals.sh BAGNOLD [mpi|nompi] [STRAIN] — what a batch system sends before
# it kills a job (TERM at the time limit, HUP, XCPU, USR1), and Ctrl-C,
# stop a sweep at a safe point: under -j 1, under -j 2 (the signal sent to
# the parent alone and forwarded to its workers) and under mpirun (sent to
# mpirun), every live run writes its checkpoint, the command exits non-zero
# (128 + the signal, but for mpirun's own status) saying how to resume, and
# --resume finishes the sweep bit for bit as one uninterrupted run. The
# tables (runs.csv, summary.csv) follow the runs as they finish. STRAIN
# (default 20) is each run's: the sanitizers' build, some 8 times slower,
# takes 4 and still runs longer than the plain build does.
set -u
bagnold=$1
with_mpi=${2:-mpi}
strain=${3:-20}
sweep="$(cd "$(dirname "$0")" && pwd)/sweep.lua"
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-signals-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
# two runs (Q = 1 and 10) of a second or so; checkpoints only when stopped;
# long enough (some 2e5 steps a run) that a loaded machine still signals a run under way
args="runs=1 rungs=1 strain=$strain wall=1000"
thermo="--thermo 0 --thermo-every 4000"

"$bagnold" run --quiet -j 1 "$sweep" $args > "$work/reference.txt" || fail "reference run"

# interrupt NAME SIGNAL NUMBER COMMAND...: COMMAND (which ends in out=DIR),
# sent SIGNAL once a run has made its first thermo row; DIR then holds a checkpoint of
# every run that had not finished, and a resume ends as the reference
interrupt() {
  name=$1 sig=$2 num=$3
  shift 3
  dir="$work/$name"
  "$@" out="$dir" > /dev/null 2> "$work/$name.err" &
  pid=$!
  n=0
  until grep -qs "^thermo N" "$work/$name.err"; do  # a run under way
    n=$((n + 1)); [ "$n" -lt 200 ] || fail "$name: no thermo row after 20 s"; sleep 0.1
  done
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  if [ "$num" -gt 0 ]; then
    [ "$rc" -eq $((128 + num)) ] || { cat "$work/$name.err" >&2; fail "$name: exit $rc"; }
    grep -q "interrupted by SIG$sig" "$work/$name.err" \
      && grep -q -- "run --resume" "$work/$name.err" \
      || { cat "$work/$name.err" >&2; fail "$name: no word of how to resume"; }
  else
    [ "$rc" -ne 0 ] || fail "$name: exit 0"
  fi
  stopped=$(ls "$dir/checkpoints" | wc -l)
  finished=$(ls "$dir/runs" | wc -l)
  [ "$stopped" -ge 1 ] || { cat "$work/$name.err" >&2; fail "$name: no checkpoint written"; }
  [ "$want_all" -eq 0 ] || [ $((stopped + finished)) -eq 2 ] \
    || fail "$name: $stopped checkpoints and $finished finished runs of 2 running"
  "$bagnold" run --quiet --resume "$sweep" $args out="$dir" > "$work/$name.txt" \
    || fail "$name: the resume"
  cmp -s "$work/${reference:-reference}.txt" "$work/$name.txt" || {
    diff "$work/${reference:-reference}.txt" "$work/$name.txt" >&2
    fail "$name: resumed numbers differ"; }
}

for s in TERM:15 HUP:1 XCPU:24 USR1:10 INT:2; do
  sig=${s%:*} num=${s#*:}
  # -j 1 runs one run at a time: the second may not have started
  [ "$sig" = INT ] || want_all=0 interrupt "j1-$sig" "$sig" "$num" \
    "$bagnold" run $thermo -j 1 "$sweep" $args
  want_all=1 interrupt "j2-$sig" "$sig" "$num" "$bagnold" run $thermo -j 2 "$sweep" $args
done

# the tables follow the finished runs while the sweep runs (in the parent,
# which the workers tell), and a stopped sweep leaves the tables of every
# run it finished: 4 chains of 2 rungs, stopped once 3 runs are in runs.csv
# (strain 20: some 5 s in all, so that a fast machine has not finished all 8
# runs by the time the poll below sees the third row and the TERM lands; the
# poll waits up to 300 s, for the sanitizers' build, some 10x slower)
rows() { [ -f "$1" ] && echo $(($(wc -l < "$1") - 1)) || echo 0; }
"$bagnold" run --quiet -j 2 "$sweep" strain="$strain" wall=1000 out="$work/tables" 2> /dev/null &
pid=$!
n=0
until [ "$(rows "$work/tables/runs.csv")" -ge 3 ]; do
  n=$((n + 1)); [ "$n" -lt 3000 ] || fail "runs.csv did not follow the finished runs in 300 s"
  sleep 0.1
done
kill -TERM "$pid"
wait "$pid"
finished=$(ls "$work/tables/runs" | wc -l)
[ "$finished" -lt 8 ] || fail "the sweep finished before it was stopped"
[ "$(rows "$work/tables/runs.csv")" -eq "$finished" ] \
  || fail "runs.csv holds $(rows "$work/tables/runs.csv") runs of the $finished finished"
[ "$(rows "$work/tables/summary.csv")" -ge 1 ] || fail "summary.csv holds no point"

# an amplitude sweep (its drive writes no checkpoint) stops at once, under
# -j 1 and -j 2 alike: it ran the amplitude under way to its end after TERM
# (every amplitude, with more chains under -j 2 after HUP and USR1);
# --resume then does the rest
cat > "$work/osc.lua" <<'LUA'
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = ""}
protocol.amplitude_sweep{N = 128, phi = 0.8, amplitudes = {1e-2, 2e-2},
                         period = 30000, cycles = 4, relax = 100, out = a.out}
LUA
for stop in "1 TERM 143" "2 HUP 129" "2 USR1 138"; do
  set -- $stop
  dir="$work/osc-$1-$2"
  "$bagnold" run --quiet -j "$1" "$work/osc.lua" out="$dir" 2> /dev/null &
  pid=$!
  n=0
  until [ "$(ls "$dir/runs" 2> /dev/null | wc -l)" -ge 1 ]; do  # the first amplitude done
    n=$((n + 1)); [ "$n" -lt 600 ] || fail "amplitude sweep: no run after 60 s"; sleep 0.1
  done
  kill -"$2" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -eq "$3" ] || fail "amplitude sweep -j $1, SIG$2: rc $rc, not $3"
  # the signal came during the second amplitude (0.6 s, polled every 0.1 s),
  # which it stops: the first run alone is kept
  [ "$(ls "$dir/runs" | wc -l)" -eq 1 ] \
    || fail "amplitude sweep -j $1: SIG$2 let the amplitude under way finish"
  "$bagnold" run --quiet --resume -j "$1" "$work/osc.lua" out="$dir" > /dev/null \
    || fail "amplitude sweep -j $1: --resume after SIG$2"
  [ "$(ls "$dir/runs" | wc -l)" -eq 2 ] || fail "amplitude sweep: --resume did not finish"
done

if [ "$with_mpi" = mpi ] && "$bagnold" --version | grep -q "MPI: yes" \
   && command -v mpirun > /dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  # mpirun passes TERM (and INT, as TERM) to its ranks, and SIGKILLs them a
  # second later unless they have stopped (odls_base_sigkill_timeout)
  # mpirun forwards its ranks' output late: runs long enough that the
  # signal, sent once a thermo row shows, still finds them running
  args="runs=1 rungs=1 strain=$((strain * 4)) wall=1000"
  "$bagnold" run --quiet -j 1 "$sweep" $args > "$work/reference_mpi.txt" || fail "reference run"
  for sig in TERM INT; do
    reference=reference_mpi want_all=1 interrupt "mpi-$sig" "$sig" 0 \
      mpirun -n 2 "$bagnold" run $thermo "$sweep" $args
  done
else
  echo "(MPI part skipped: not built with MPI, or not asked for)"
fi
echo "0 failed"
