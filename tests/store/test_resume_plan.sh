#!/bin/sh
# test_resume_plan.sh BAGNOLD — a run stopped by SIGTERM (its checkpoint
# written) and resumed under settings other than its own is refused, by
# the rule that refuses finished runs, with a message naming the setting;
# resumed under its own it finishes.
set -u
bagnold=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-plan-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

"$bagnold" run --quiet "$here/plan.lua" out="$work/out" 2>/dev/null &
pid=$!
for _ in $(seq 1 100); do  # until the run has begun measuring
  [ -d "$work/out/checkpoints" ] && break
  sleep 0.1
done
sleep 1
kill -TERM "$pid"
wait "$pid"
flock -w 60 "$work/out/.lock" true  # a forked helper may hold the lock a moment longer
[ -n "$(ls "$work/out/checkpoints")" ] || fail "no checkpoint after SIGTERM"

failed=0
refused() {  # refused WHAT ARGS...: a resume with ARGS must name WHAT
  what=$1
  shift
  if "$bagnold" run --quiet --resume "$here/plan.lua" out="$work/out" "$@" > "$work/log" 2>&1; then
    echo "not refused: $*"; failed=$((failed + 1))
  elif ! grep -q "interrupted run .* has $what = .*remove .*checkpoints" "$work/log"; then
    echo "refused without naming $what ($*):"; cat "$work/log"; failed=$((failed + 1))
  fi
}
refused discard discard=0.3
refused discard discard=auto
refused dt dt=accurate
refused target target=1
[ -n "$(ls "$work/out/checkpoints")" ] || fail "a refused resume lost the checkpoint"
"$bagnold" run --quiet --resume "$here/plan.lua" out="$work/out" > "$work/log" 2>&1 \
  || { cat "$work/log"; fail "the resume under the run's own settings"; }
[ "$(ls "$work/out/runs" | wc -l)" -eq 1 ] || fail "the run did not finish"
echo "$failed failed, 0 skipped"
[ "$failed" -eq 0 ]
