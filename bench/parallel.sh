#!/bin/sh
# parallel.sh [BUILD] [STRAIN] — wall time of a sweep of 8 equal chains
# (bench/chains.lua) with -j 1 and -j 2, and over 1 and 2 MPI ranks;
# medians of 3, interleaved so that a noisy neighbour hits all alike.
# Prints the times and the ratios the issue sets bars on. Run by hand.
set -eu
build=${1:-build}
strain=${2:-10}
here=$(cd "$(dirname "$0")" && pwd)
bagnold="$build/bagnold"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
t() { s=$(date +%s.%N); "$@" > /dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
median() { sort -n | sed -n 2p; }
: > /tmp/bagnold-par.$$
for r in 1 2 3; do
  echo "j1 $(t "$bagnold" run --quiet -j 1 "$here/chains.lua" strain=$strain)" >> /tmp/bagnold-par.$$
  echo "j2 $(t "$bagnold" run --quiet -j 2 "$here/chains.lua" strain=$strain)" >> /tmp/bagnold-par.$$
  if "$bagnold" --version | grep -q "MPI: yes"; then
    echo "n1 $(t mpirun -n 1 "$bagnold" run --quiet "$here/chains.lua" strain=$strain)" >> /tmp/bagnold-par.$$
    echo "n2 $(t mpirun --oversubscribe -n 2 "$bagnold" run --quiet "$here/chains.lua" strain=$strain)" >> /tmp/bagnold-par.$$
  fi
done
for k in j1 j2 n1 n2; do
  m=$(grep "^$k " /tmp/bagnold-par.$$ | awk '{print $2}' | median)
  [ -n "$m" ] && eval "$k=$m" && printf "%s: %.2f s (median of 3)\n" "$k" "$m"
done
printf -- "-j 2 / -j 1 wall time: %.3f (bar: <= 0.55)\n" "$(echo "$j2 / $j1" | bc -l)"
[ -n "${n2:-}" ] && printf "MPI speed-up, 2 ranks over 1: %.3f (bar: >= 1.8)\n" "$(echo "$n1 / $n2" | bc -l)"
rm -f /tmp/bagnold-par.$$
