#!/bin/sh
# bootstrap.sh — set-up on a fresh Debian machine, in one command.
#
#   sh scripts/bootstrap.sh demo   install, build, run the demo sweep
#   sh scripts/bootstrap.sh test   install, build, run the test suite
#
# Everything comes from Debian's packages; nothing is downloaded from
# anywhere else. Run as root, or with sudo available.
set -eu
mode=${1:-demo}
cd "$(dirname "$0")/.."

packages="build-essential cmake pkg-config liblua5.4-dev lua5.4 libhdf5-dev hdf5-tools man-db
          libopenmpi-dev openmpi-bin procps libgsl-dev libcairo2-dev gnuplot-nox"
# the tests also read bagnold's files the way h5py and pandas users do
# (and ASE and GSD theirs: the XYZ export and scripts/to_gsd.py), and
# read a data file that LAMMPS itself writes
[ "$mode" = test ] && packages="$packages python3-h5py python3-pandas python3-ase python3-gsd lammps"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing
fi

build=${BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DBAGNOLD_WERROR=ON
cmake --build "$build" -j "$(nproc)"

case "$mode" in
  demo) exec "$build/bagnold" run scripts/demo.lua ;;
  test) cd "$build" && exec ctest --output-on-failure -j "$(nproc)" -LE slow ;;
  *) echo "usage: sh scripts/bootstrap.sh demo|test" >&2; exit 2 ;;
esac
