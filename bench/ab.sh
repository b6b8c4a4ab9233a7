#!/bin/sh
# ab.sh A B [ROUNDS] [N:phi[:Q:rate[:accurate]] ...] — two builds of bagnold_bench timed in turn,
# A B A B ..., on the same steady states (a cache in $CACHE, default
# /tmp/bagnold-bench-cache, made by the first run), so that the noise of a
# shared machine falls on both alike. Prints each build's median plain and
# measuring ns per particle-step per system, and B over A. Run by hand,
# with nothing else running (pause a campaign: kill -STOP, then -CONT).
set -eu
a=$1 b=$2
rounds=${3:-5}
shift 2; [ $# -gt 0 ] && shift
systems=${*:-1024:0.80 262144:0.80}
cache=${CACHE:-/tmp/bagnold-bench-cache}
mkdir -p "$cache"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$rounds"); do
  for which in a b; do
    eval bin=\$$which
    "$bin" --cache "$cache" $systems 2>/dev/null | grep -v '^#' >> "$out/$which"
  done
done
median() { sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
printf '%-24s  %10s %10s %7s  %10s %10s %7s\n' system "A plain" "B plain" "B/A" "A measure" \
  "B measure" "B/A"
count=$(echo $systems | wc -w)
k=0
for sys in $systems; do
  k=$((k + 1))
  # each round prints one line a system, in the order given (N:phi:Q:rate
  # cases share N and phi, so the line's place names the system)
  pick() { awk -v k="$k" -v m="$count" -v col="$2" '(NR - 1) % m == k - 1 {print $col}' "$out/$1"; }
  ap=$(pick a 3 | median) bp=$(pick b 3 | median) am=$(pick a 4 | median) bm=$(pick b 4 | median)
  awk -v sys="$sys" -v ap="$ap" -v bp="$bp" -v am="$am" -v bm="$bm" 'BEGIN {
    printf "%-24s  %10s %10s %7.3f  %10s %10s %7.3f\n", sys, ap, bp, bp / ap, am, bm, bm / am }'
done
