#!/bin/sh
# test_estimate.sh BAGNOLD SOURCE — every script in scripts/ has a cost
# under --estimate (a script that compares its numbers, or continues a
# finished run's state, included): it exits 0 and prints its runs and
# particle-steps (--estimate=count: at once, without the calibration that
# times them, which one script runs, to print its wall time). The
# README's figures for the paper campaign are what --estimate says.
set -u
bagnold=$1
source=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-estimate-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }
cd "$source" || fail "no $source"  # the scripts' data=data/paper is relative

for script in scripts/*.lua; do
  some=" [1-9][0-9]* chains"  # what it would simulate, counted (in this process, not -j's workers)
  case $script in  # what a script writes goes to the scratch directory
    */claims.lua) args="out=$work/REPRODUCTION.md" some="" ;;  # reads the committed data
    */friction_kinetic.lua) args="out=$work/fk" some="" ;;    # so does it
    */restitution.lua) args="" some="" ;;                       # two-body collisions only
    */boundaries.lua) args="out=$work/b figures=$work/bf" ;;   # writes its data and figure
    *) args="" ;;
  esac
  "$bagnold" run --estimate=count -j 2 "$script" $args > "$work/out" 2>&1 \
    || { cat "$work/out" >&2; fail "$script: --estimate exits non-zero"; }
  grep -q "^estimate: [0-9]* runs, [0-9]* chains or measurements, .* particle-steps$" \
    "$work/out" || { cat "$work/out" >&2; fail "$script: no cost printed"; }
  grep -q "^estimate: [0-9]* runs,$some" "$work/out" \
    || { cat "$work/out" >&2; fail "$script: its work was not counted"; }
  [ "$script" = scripts/paper.lua ] && cp "$work/out" "$work/paper"
done
# the wall time too, from the calibration (once: it simulates a little)
"$bagnold" run --estimate -j 2 scripts/demo.lua > "$work/out" 2>&1 || fail "demo --estimate"
grep -q "^estimate: about .* with -j 1, .* with -j 2" "$work/out" \
  || { cat "$work/out" >&2; fail "demo: no wall time"; }
# the calibration's short timings are nobody's results: no warning about
# their windows (it warned of "keeps 10 samples" for runs the script never made)
! grep -q "warning: measure" "$work/out" \
  || { cat "$work/out" >&2; fail "demo --estimate warns about the calibration's windows"; }

# the README's campaign: the runs and particle-steps --estimate prints
set -- $(sed -n 's/^estimate: \([0-9]*\) runs, .*, \([0-9.e+]*\) particle-steps$/\1 \2/p' \
         "$work/paper")
runs=$1
steps=$(printf '%.1e' "$2" | sed 's/e+/e/')
grep -q "$runs runs, $steps particle-steps" "$source/README.md" \
  || fail "README.md does not say '$runs runs, $steps particle-steps', as --estimate does"
echo "0 failed"
