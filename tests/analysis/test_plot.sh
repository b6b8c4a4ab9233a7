#!/bin/sh
# test_plot.sh BAGNOLD — from a small results directory, bagnold plot draws
# every figure the data allow, each a valid, non-empty PNG and SVG; a
# figure without data is a one-line note, not an error; an unknown figure
# and an empty directory are errors that say so. The analysis functions
# run on the same results (z_check's table is consistent).
set -u
bagnold=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/bagnold-plot-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

"$bagnold" run --quiet "$here/make_results.lua" out="$work/r" strain=0.5 || fail "the results"
"$bagnold" plot "$work/r" -o "$work/fig" > "$work/out.txt" 2> "$work/notes.txt" || {
  cat "$work/notes.txt" >&2; fail "bagnold plot"; }
for f in Bp_el_Q Bp_dis_Q Bp_kin_Q Bs_el_Q Bs_dis_Q Bs_kin_Q kinetic_fraction_Q B_phi Bs_phi \
         B_gap mu_phi phi_I phiJ_I mu_I theta_Q tau_dur_Q nu_coll_Q Z_Q Z_rate anisotropy_Q \
         configuration; do
  png="$work/fig/$f.png"
  svg="$work/fig/$f.svg"
  [ -s "$png" ] || fail "$f.png is missing or empty"
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
    || fail "$f.png is not a PNG"
  [ "$(wc -c < "$png")" -gt 5000 ] || fail "$f.png is suspiciously small"
  grep -q "<svg" "$svg" || fail "$f.svg is not an SVG"
  grep -q "</svg>" "$svg" || fail "$f.svg is cut short"
done
# four phi, but the crossover needs fits at four of them: drawn or noted
[ -s "$work/fig/qstar_phi.png" ] || grep -q "qstar_phi: skipped" "$work/notes.txt" \
  || fail "qstar_phi neither drawn nor noted"
grep -q "files written to" "$work/out.txt" || fail "no summary line"

# one figure only, and the errors
"$bagnold" plot "$work/r" theta_Q -o "$work/one" > /dev/null 2>&1 || fail "one figure"
[ "$(ls "$work/one" | wc -l)" -eq 2 ] || fail "one figure should be two files"
"$bagnold" plot "$work/r" nonsense -o "$work/x" 2> "$work/err" && fail "an unknown figure passed"
grep -q "unknown figure 'nonsense'" "$work/err" || fail "no message for an unknown figure"
mkdir -p "$work/empty/runs"
"$bagnold" plot "$work/empty" 2> "$work/err" && fail "an empty store passed"
grep -q "holds no finished runs" "$work/err" || fail "no message for an empty store"
"$bagnold" plot "$work/nowhere" 2> "$work/err" && fail "a missing store passed"
grep -q "not a bagnold results directory" "$work/err" || fail "no message for a missing store"

"$bagnold" run --quiet -e '
  local analysis = require "bagnold.analysis"
  local protocol = require "bagnold.protocol"
  local points = protocol.points(bagnold.open(arg[1]):runs())
  assert(#points == 48, "48 points")
  for _, r in ipairs(analysis.z_check(points)) do
    assert(math.abs(r.ratio - r.Z / r.two_tau_nu) < 1e-12 and r.ratio > 0.5 and r.ratio < 2)
  end
  assert(#analysis.values(points, "phi") == 4 and #analysis.values(points, "Q") == 6)
  assert(#analysis.select(points, {phi = 0.8, rate = 3e-3}, "Q") == 6)
  local c = analysis.constitutive(points, {Q = 1})
  assert(c.phi.p.phiJ > 0.8 and c.mu.p.muJ > 0, "constitutive fits")' "$work/r" \
  || fail "the analysis functions"
echo "0 failed"
