#!/bin/sh
# cohesion_compare.sh — one cohesive steady-shear state point in bagnold
# and in LAMMPS (Debian's lammps package; pair granular dmt, the same
# Hertzian law and pull-off force: bench/cohesion_lammps.in says how the
# parameters map), side by side with their errors, for each pull-off
# force given (default: 0, the Hertzian control, and 0.002), by hand: it
# needs lmp. The models differ in one detail: LAMMPS's velocity Verlet
# feeds the dashpot v(t + dt/2) where bagnold's predicts v(t + dt), small
# at this dt.
#   sh bench/cohesion_compare.sh [BUILD_DIR] [STRAIN] [FC ...]
set -eu
build=${1:-build}
strain=${2:-100}
[ $# -gt 2 ] && shift 2 || set -- 0 0.002
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-cohesion-XXXXXX")
trap 'rm -rf "$work"' EXIT
steps=$(/usr/bin/python3 -c "print(int(round($strain / (0.01 * 0.02))))")
for fc in "$@"; do
  echo "== F_c = $fc, $strain strain sampled after 10"
  (cd "$work" && lmp -in "$here/cohesion_lammps.in" -var seed 7 -var warm 50000 \
     -var steps "$steps" -var Fc "$fc" -log none -echo none > lammps.log 2>&1) || {
    tail "$work/lammps.log" >&2; exit 1; }
  /usr/bin/python3 "$here/lammps_blocks.py" "$work/cohesion_lammps.dat"
  "$build/bagnold" run --quiet "$here/cohesion.lua" strain="$strain" Fc="$fc"
done
