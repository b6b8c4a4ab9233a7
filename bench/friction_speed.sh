#!/bin/sh
# friction_speed.sh — the frictional state point of bench/friction_lammps.in
# (N = 512, phi 0.70, Q = 1, rate 0.01, dt 0.02, mu 0.5, kt 1/3) timed in
# bagnold and in LAMMPS (Debian's lammps: pair granular, hooke +
# linear_history), in turns, ROUNDS rounds; prints each round's ns per
# particle-step and the medians' ratio (issue 36 §3). Run by hand, with
# nothing else running (pause a campaign: kill -STOP, then -CONT). Each
# side warms its own random start 10 strain, then times STEPS steps.
#   sh bench/friction_speed.sh [BUILD_DIR] [ROUNDS] [STEPS]
set -eu
build=${1:-build}
rounds=${2:-3}
steps=${3:-20000}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-friction-XXXXXX")
trap 'rm -rf "$work"' EXIT
cat > "$work/time.lua" <<LUA
local sys <close> = bagnold.system{N = 512, phi = 0.70, Q = 1, rate = 0.01, dt = 0.02, seed = 7,
                                   friction = {mu = 0.5, stiffness = 1 / 3}}
sys:run{strain = 10}
local t0 = bagnold.clock()
sys:run{steps = $steps}
local t = bagnold.clock() - t0
local m = sys:measure{steps = 500, every = 50}
print(string.format("%.2f %.3f", t / ($steps * 512) * 1e9, m.Z / 2))
LUA
for r in $(seq "$rounds"); do
  b=$("$build/bagnold" run --quiet "$work/time.lua")
  (cd "$work" && lmp -in "$here/friction_lammps.in" -var seed 7 -var warm 50000 \
     -var steps "$steps" -log none -echo none > lammps.log 2>&1) || {
    tail "$work/lammps.log" >&2; exit 1; }
  l=$(awk -v n="$steps" '/^Loop time/ { t = $4 } END { printf "%.2f", t / (n * 512) * 1e9 }' \
      "$work/lammps.log")
  z=$(awk 'END { printf "%.3f", $4 / 2 }' "$work/friction_lammps.dat")
  echo "round $r: bagnold $b  LAMMPS $l $z" | tee -a "$work/rounds"
done
awk '{ b[NR] = $4; l[NR] = $7 }
     function median(a, n,   i, j, t) {
       for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
       return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
     END { mb = median(b, NR); ml = median(l, NR)
           printf "ns per particle-step (rounds: bagnold ns, contacts a disk; LAMMPS ns, contacts a disk)\n"
           printf "medians: bagnold %.2f  LAMMPS %.2f  LAMMPS/bagnold %.2f\n", mb, ml, ml / mb }' \
    "$work/rounds"
