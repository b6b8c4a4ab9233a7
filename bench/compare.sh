#!/bin/sh
# compare.sh — bagnold and LAMMPS on the same N = 1024, phi = 0.80 system,
# one after the other on the same machine (Debian's lammps package).
#   sh bench/compare.sh [BUILD_DIR]
set -eu
build=${1:-build}
steps=20000
input=$(cd "$(dirname "$0")" && pwd)/lammps.in
echo "== bagnold"
"$build/bagnold_bench" 1024:0.80
echo "== LAMMPS, $steps steps after 2000 of warm-up"
for k in 1 2 3; do
  (cd "${TMPDIR:-/tmp}" && lmp -in "$input" -var steps $steps -log none -echo none) 2>&1 |
    awk -v n=$steps '/^Loop time/ { t = $4 } END { printf "LAMMPS: %.2f ns per particle-step\n", t / (n * 1024) * 1e9 }'
done
