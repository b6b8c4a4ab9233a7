#!/bin/sh
# test_readers.sh BAGNOLD — a small sweep with a trajectory, exported to
# extended XYZ, then read by h5py and pandas (Debian's python3-h5py and
# python3-pandas, installed by scripts/bootstrap.sh test): test_readers.py.
set -eu
bagnold=$1
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3
if ! $python -c "import h5py, pandas" 2>/dev/null; then
  echo "SKIPPED: h5py or pandas missing (sh scripts/bootstrap.sh test installs them)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/sweep.lua" <<LUA
local protocol = require "bagnold.protocol"
protocol.sweep{N = 64, phi = 0.8, Q = {2, 0.5}, rates = {1e-2}, runs = 1, strain = 0.5,
               out = "$work/out", measure = {dump = {every = 0.1}}}
LUA
"$bagnold" run --quiet "$work/sweep.lua"
traj=$(ls "$work"/out/trajectories/*.h5 | head -n 1)
"$bagnold" export "$traj" --xyz "$work/t.xyz" > /dev/null
$python "$here/test_readers.py" "$work/out" "$work/t.xyz"
