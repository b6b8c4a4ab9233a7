#!/bin/sh
# test_detects.sh BAGNOLD SCRIPT DATA — the regression suite can fail: with
# the dashpot doubled (k_d = 2/Q) it must exit 1 and name failing points
# with both values and z.
set -u
out=$("$1" run --quiet -j 2 "$2" data="$3" perturb=kd2 2>&1)
rc=$?
[ "$rc" -eq 1 ] || { echo "$out"; echo "FAILED: exit status $rc with k_d doubled, not 1"; exit 1; }
echo "$out" | grep -q "^FAIL .*now .* committed .* z = " \
  || { echo "$out"; echo "FAILED: no failing point named with its values and z"; exit 1; }
echo "k_d doubled: $(echo "$out" | grep -c '^FAIL') points fail, as they must"
echo "0 failed"
