#!/bin/sh
# test_log.sh BAGNOLD — the log a batch job keeps (--log FILE, log=FILE):
# its header names the version, the command, the script's SHA-256 (as
# Python's hashlib computes it) and the parameters; it holds what the
# terminal shows (the script's output, the finished runs, the thermo rows,
# the interruption and how to resume, after a SIGTERM to the whole group);
# a second start appends to it; and pandas reads its thermo rows in one
# call, columns named with units as the header names them.
set -u
bagnold=$1
python=/usr/bin/python3
if ! $python -c "import pandas" 2>/dev/null; then
  echo "SKIPPED: pandas missing (sh scripts/bootstrap.sh test installs it)"
  exit 77
fi
sweep="$(cd "$(dirname "$0")" && pwd)/sweep.lua"
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-log-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
args="runs=1 rungs=1 strain=20 wall=1000"

# a first part, stopped by SIGTERM to the job's process group, as a batch
# system signals it (the log's writer outlives it and keeps the last lines)
setsid "$bagnold" run --log "$work/job.log" --thermo 0 --thermo-every 5000 -j 2 "$sweep" \
  $args out="$work/out" > "$work/stdout" 2> "$work/stderr" &
pid=$!
n=0
until grep -q "^thermo N" "$work/stderr"; do
  n=$((n + 1)); [ "$n" -lt 200 ] || fail "no thermo row after 20 s"; sleep 0.1
done
kill -TERM -"$pid"  # setsid: its pid is its group's
wait "$pid"
[ $? -eq 143 ] || fail "the first part did not exit 143"
# the second part: log=FILE among the script's arguments, appended
"$bagnold" run --resume --thermo-every 5000 "$sweep" $args out="$work/out" \
  log="$work/job.log" > "$work/stdout2" 2> "$work/stderr2" || fail "the resumed part"

# a log that cannot be written is refused at once, and one that never
# ends when read (/dev/full reads zeros for ever) is not read: the log's
# copier spun at 100% CPU for as long as the run lasted
out=$(timeout 30 "$bagnold" run --log /dev/full -e 'print(1)' 2>&1)
rc=$?
[ "$rc" -eq 1 ] && echo "$out" | grep -q "/dev/full: cannot be written (No space left" \
  || fail "--log /dev/full: rc $rc: $out"

$python - "$work" "$sweep" "$bagnold" <<'PY' || fail "the log, read by Python"
import hashlib, sys, pandas
work, sweep, exe = sys.argv[1:4]
log = open(work + "/job.log").read()
def need(cond, what):
    if not cond:
        print(log, file=sys.stderr)
        sys.exit("FAILED: " + what)
heads = [l for l in log.splitlines() if l.startswith("# bagnold ")]
need(len(heads) == 2, "a header per part")
need("# command: %s run --log %s/job.log" % (exe, work) in log, "the command line")
digest = hashlib.sha256(open(sweep, "rb").read()).hexdigest()
need(log.count("# script: %s sha256 %s" % (sweep, digest)) == 2, "the script's SHA-256")
need("# parameters: adaptive=0 friction=0 out=%s/out poly=0 rungs=1 runs=1 strain=20 wall=1000" % work in log,
     "the parameters")
need(": interrupted by SIGTERM; a sweep" in log and "run --resume" in log,
     "the interruption and how to resume")
need("# finished N256_phi0.8_Q" in log, "the finished runs")
printed = open(work + "/stdout2").read().splitlines()
need(all("# " + l in log for l in printed) and len(printed) == 2, "the script's output")
t = pandas.read_csv(work + "/job.log", comment="#", sep=r"\s+")
need(list(t.columns) == ["run", "step", "strain[1]", "time[tau_e]", "p[m_0.tau_e-2]",
                         "sigma[m_0.tau_e-2]", "mu[1]", "Z[1]", "Tg[m_0.d_s+2.tau_e-2]",
                         "E[m_0.d_s+2.tau_e-2]", "wall[s]", "speed[particle-steps/s]", "ETA[s]"],
     "the columns: %s" % list(t.columns))
rows = sum(open(work + f).read().count("\nthermo N") + open(work + f).read().startswith("thermo N")
           for f in ("/stderr", "/stderr2"))
need(len(t) == rows, "%d thermo rows of the terminal's %d" % (len(t), rows))
need(t["step"].dtype.kind == "i" and t["p[m_0.tau_e-2]"].dtype.kind == "f", "numbers")
need(set(t["run"]) <= {"N256_phi0.8_Q1_rate0.001_run1", "N256_phi0.8_Q10_rate0.001_run1"},
     "the runs' names")
need(((t["step"] % 5000) == 0).all(), "a row every 5000 steps")
PY
echo "0 failed"
