#!/bin/sh
# friction_compare.sh — one frictional steady-shear state point in bagnold
# and in LAMMPS (Debian's lammps package; pair granular: hooke normal,
# linear_history tangential), side by side with their errors (by hand:
# it needs lmp). The models are the same but for two details: LAMMPS
# puts the torque's lever at r_i - delta/2 where bagnold takes r_i
# (delta/d ~ 1% here), and its velocity Verlet feeds the dashpot v(t +
# dt/2) where bagnold's predicts v(t + dt); both are small at this dt.
# ROLLING > 0 adds rolling resistance of that coefficient to both (LAMMPS'
# rolling sds, k_roll = k_n / 3, no dashpot); MINDLIN = 1 makes both
# Hertz-Mindlin instead (LAMMPS' hertz and tangential mindlin).
#   sh bench/friction_compare.sh [BUILD_DIR] [STRAIN] [ROLLING] [MINDLIN]
set -eu
build=${1:-build}
strain=${2:-200}
rolling=${3:-0}
mindlin=${4:-0}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-friction-XXXXXX")
trap 'rm -rf "$work"' EXIT
steps=$(/usr/bin/python3 -c "print(int(round($strain / (0.01 * 0.02))))")
(cd "$work" && lmp -in "$here/friction_lammps.in" -var seed 7 -var warm 50000 \
   -var steps "$steps" -var rolling "$rolling" -var mindlin "$mindlin" -log none -echo none \
   > lammps.log 2>&1) || {
  tail "$work/lammps.log" >&2; exit 1; }
/usr/bin/python3 "$here/lammps_blocks.py" "$work/friction_lammps.dat"
"$build/bagnold" run --quiet "$here/friction.lua" strain="$strain" rolling="$rolling" \
  mindlin="$mindlin"
