#!/bin/sh
# test_calibrate.sh BAGNOLD — the short variant of scripts/calibrate_errors.lua:
# 32 independent runs at phi 0.80, Q 1, N 256, 1e-3, a window of 2 strain;
# the variance of each quantity's z-scores lies in its 99% chi^2 interval.
# The old rule (the largest naive block error over the levels with 16
# blocks) fails it: B_p 2.97, B_sigma 2.75 against an upper bound of 1.78.
set -u
bagnold=$1
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-calibrate-XXXXXX")
trap 'rm -rf "$work"' EXIT
"$bagnold" run --quiet -j 2 "$here/scripts/calibrate_errors.lua" point=test out="$work/cal" \
  > "$work/report" 2>&1
rc=$?
cat "$work/report"
[ "$rc" -eq 0 ] || { echo "1 failed: errors not calibrated at the test point"; exit 1; }
echo "1 passed, 0 failed"
