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
names=$("$bagnold" plot --help | sed -n 's/^  //p')
[ "$(echo "$names" | wc -l)" -ge 29 ] || fail "--help lists $(echo "$names" | wc -l) figures"
# every name plot accepts is drawn from these results, and every file it
# writes has a name it accepts
for f in $(ls "$work/fig" | sed 's/\.[a-z]*$//' | sort -u); do
  echo "$names" | grep -qx "$f" || fail "$f is written but is not a figure name plot accepts"
done
# Q*(phi) needs crossover fits that locate Q* (analysis.located): these
# short N = 128 runs do not, and the figure must say so rather than draw
# noise; the committed campaign's do, and there it is drawn
grep -q "^note: qstar_phi, q_phi: skipped, needs crossover fits" "$work/notes.txt" \
  || [ -s "$work/fig/qstar_phi.png" ] || fail "qstar_phi: neither drawn nor a note why not"
tag=grid  # the grid the committed account judges by default (scripts/claims.lua)
"$bagnold" plot "$here/../../data/paper" qstar_phi q_phi phiJ_I --tag "$tag" -o "$work/paper" \
  > /dev/null 2>&1 || fail "qstar_phi from data/paper"
for f in qstar_phi q_phi; do
  [ -s "$work/paper/$f.png" ] || fail "$f is not drawn from data/paper's located fits"
done
# one set of numbers: the figure's legend prints the account's x (phi_J
# fixed), drawn from the same data by the same fits
"$bagnold" run --quiet "$here/../../scripts/claims.lua" data="$here/../../data/paper" tag="$tag" \
  out="$work/account.md" > /dev/null 2>&1 || fail "the account"
# the claims table: claim | where | the paper | bagnold | ...
account=$(grep "φ_J = 0.84335 fixed: x |" "$work/account.md" | cut -d'|' -f5 | sed 's/ //g')
legend=$(grep -o "fixed: x = [0-9.]* ± [0-9.]*" "$work/paper/qstar_phi.svg" | head -n 1 \
         | sed 's/.*x = //; s/ //g')
awk -v a="$account" -v l="$legend" 'BEGIN {
  split(a, x, "±"); split(l, y, "±");
  exit !(x[1] != "" && y[1] != "" && (x[1] - y[1])^2 < 1e-4 && (x[2] - y[2])^2 < 1e-4) }' \
  || fail "qstar_phi's legend says x = $legend, the account $account"
# and a_eff at the largest Q, fitted over the points of least I in both
account=$(grep "^| a_eff at Q = 500 |" "$work/account.md" | cut -d'|' -f5 | sed 's/ //g')
legend=$(grep -o "<title>aeff = [0-9.]* ± [0-9.]* ([0-9]* least I), Q = 500" "$work/paper/phiJ_I.svg" \
         | sed 's/.*aeff = //; s/ (.*//; s/ //g')
awk -v a="$account" -v l="$legend" 'BEGIN {
  split(a, x, "±"); split(l, y, "±");
  exit !(x[1] != "" && y[1] != "" && (x[1] - y[1])^2 < 1e-4 && (x[2] - y[2])^2 < 1e-4) }' \
  || fail "phiJ_I's legend says a_eff = $legend at Q 500, the account $account"
for f in $names; do
  [ "$f" = G_gamma0 ] && continue  # oscillatory runs' (tests/lua/test_oscillate.lua draws it)
  case $f in qstar_phi|q_phi) [ -s "$work/fig/$f.png" ] || continue ;; esac  # above
  png="$work/fig/$f.png"
  svg="$work/fig/$f.svg"
  [ -s "$png" ] || fail "$f.png is missing or empty"
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] \
    || fail "$f.png is not a PNG"
  [ "$(wc -c < "$png")" -gt 5000 ] || fail "$f.png is suspiciously small"
  grep -q "<svg" "$svg" || fail "$f.svg is not an SVG"
  grep -q "</svg>" "$svg" || fail "$f.svg is cut short"
done
grep -q "files written to" "$work/out.txt" || fail "no summary line"
# nothing of gnuplot's reaches the terminal but as a note
if grep -v "^note: " "$work/notes.txt" | grep -q .; then
  cat "$work/notes.txt" >&2; fail "output beside the notes"
fi
"$bagnold" plot 2> "$work/err"; [ $? -eq 2 ] || fail "plot with no arguments: exit status"
grep -q "usage: bagnold plot" "$work/err" || fail "plot with no arguments prints no usage"
# a rerun replaces a figure's files, and leaves no stale one: a figure the
# data no longer supports is removed
touch "$work/fig/theta_Q.png.keep"
"$bagnold" plot "$work/r" mu_I -o "$work/fig" > /dev/null 2>&1 || fail "a rerun"
[ -e "$work/fig/theta_Q.png.keep" ] || fail "a file of another name was removed"

# one figure only, by any of the names (mu_I is drawn with phi_I), and the errors
"$bagnold" plot "$work/r" mu_I -o "$work/one" > /dev/null 2>&1 || fail "one figure"
[ "$(ls "$work/one" | wc -l)" -eq 2 ] || fail "one figure should be two files"
"$bagnold" plot "$work/r" nonsense -o "$work/x" 2> "$work/err" && fail "an unknown figure passed"
grep -q "unknown figure 'nonsense'" "$work/err" || fail "no message for an unknown figure"
mkdir -p "$work/empty/runs"
"$bagnold" plot "$work/empty" 2> "$work/err" && fail "an empty store passed"
grep -q "holds no finished runs" "$work/err" || fail "no message for an empty store"
"$bagnold" plot "$work/nowhere" 2> "$work/err" && fail "a missing store passed"
grep -q "not a bagnold results directory" "$work/err" || fail "no message for a missing store"

# friction's figures of a polydisperse sweep: one model beside its
# friction ("mu1_flat0.2" is "flat0.2" at mu_s 1); they said "needs two
# grain frictions" of two (issue 39 §3)
"$bagnold" run --quiet -e '
  local protocol = require "bagnold.protocol"
  for _, mu in ipairs{0, 1} do
    protocol.sweep{N = 64, phi = {0.76, 0.8}, rates = {1e-2}, strain = 0.2, out = arg[1],
                   polydispersity = {dist = "flat", width = 0.2}, friction = {mu = mu},
                   measure = {every = 0.01}, overwrite = true}
  end' "$work/poly" || fail "a polydisperse frictional sweep"
"$bagnold" plot "$work/poly" friction_Bp_phi friction_mu_I -o "$work/polyfig" > /dev/null 2> "$work/polynotes" \
  || fail "plot of the polydisperse sweep"
[ -s "$work/polyfig/friction_Bp_phi.png" ] && [ -s "$work/polyfig/friction_mu_I.png" ] \
  || { cat "$work/polynotes" >&2; fail "friction's figures of a polydisperse sweep"; }
grep -q "flat0.2" "$work/polyfig/friction_Bp_phi.svg" || fail "the figure names the mixture"

"$bagnold" run --quiet -e '
  local analysis = require "bagnold.analysis"
  local protocol = require "bagnold.protocol"
  local points = protocol.points(bagnold.open(arg[1]):runs())
  assert(#points == 60, "48 points of CD_n, 4 of RD_0 and 8 with friction")
  for _, r in ipairs(analysis.z_check(points)) do  -- RD_0 here: contacts outlast the run
    assert(math.abs(r.ratio - r.Z / r.two_tau_nu) < 1e-12)
    assert(r.model ~= "" or (r.ratio > 0.5 and r.ratio < 2))
  end
  assert(#analysis.values(points, "phi") == 4 and #analysis.values(points, "Q") == 6)
  assert(#analysis.select(points, {phi = 0.8, rate = 3e-3}, "Q") == 6)
  local c = analysis.constitutive(points, {Q = 1})
  assert(c.phi.p.phiJ > 0.8 and c.mu.p.muJ > 0, "constitutive fits")' "$work/r" \
  || fail "the analysis functions"
# a set of one's own on bagnold.plot alone, drawn as bagnold plot draws the
# reference's (bagnold.figures); plot.all names the figures' new home
"$bagnold" run --quiet -e '
  local plot = require "bagnold.plot"
  local analysis = require "bagnold.analysis"
  local given = 0  -- a set may say how its runs become points
  local mine = plot.set{who = "mine", points = function(runs)
    given = #runs
    return require("bagnold.points").of(runs)
  end}
  mine.add("mine_Bp_Q", function(points)
    local pts = analysis.select(points, {phi = 0.8, rate = 3e-3}, "Q")
    return {title = "B_p", xlabel = "Q", ylabel = "B_p", logx = true, logy = true,
            series = {plot.series(pts, "Q", plot.get("Bp"), "φ = " .. plot.fmt(0.8))}}
  end)
  local files, notes = mine.all(arg[1], {out = arg[2]})
  assert(#files == 2 and #notes == 0 and files[1]:find("mine_Bp_Q.png", 1, true), "one figure")
  assert(given > 0, "the set made its points")
  assert(not pcall(mine.all, arg[1], {out = arg[2], only = {"Bp_el_Q"}}), "not in this set")
  local ok, msg = pcall(plot.all, arg[1])
  assert(not ok and msg:find("bagnold.figures", 1, true), "plot.all: " .. tostring(msg))
  assert(#require("bagnold.figures").names() >= 29)' "$work/r" "$work/mine" \
  || fail "a set of figures of ones own"
[ "$(ls "$work/mine")" = "$(printf 'mine_Bp_Q.png\nmine_Bp_Q.svg')" ] || fail "files of ones own set"
# what every figure of the reference's obeys (each figure's spec, recorded
# in place of drawing it): a fit or guide never takes a data series'
# colour; a legend of at most 12 entries; every point inside the axes
# (which end near the data: a 1-1000 guide does not widen them)
"$bagnold" run --quiet -e '
  local plot = require "bagnold.plot"
  local specs = {}
  plot.figure = function(_, spec) specs[#specs + 1] = spec; return {} end
  require("bagnold.figures").all(arg[1], {out = arg[2]})
  assert(#specs >= 29, #specs .. " specs")
  for _, spec in ipairs(specs) do
    for _, p in ipairs(spec.panels or {spec}) do
      local data, entries = {}, 0
      for _, s in ipairs(p.series) do
        if not s.lines then data[s.color or 0] = true end
        if (s.label or "") ~= "" then entries = entries + 1 end
      end
      for _, s in ipairs(p.series) do
        assert(not (s.lines and data[s.color or 0]),
               spec.name .. ": the curve " .. tostring(s.label) .. " takes a data colour")
      end
      assert(entries <= 12, spec.name .. ": " .. entries .. " legend entries")
      local text = plot.program(p, "set terminal dumb", "/dev/null")
      local x1, x2 = text:match("set xrange %[([^:]+):([^%]]+)%]")
      local y1, y2 = text:match("set yrange %[([^:]+):([^%]]+)%]")
      x1, x2, y1, y2 = tonumber(x1), tonumber(x2), tonumber(y1), tonumber(y2)
      for _, s in ipairs(p.series) do
        for i = 1, s.lines and 0 or #s.x do
          local x, y = s.x[i], s.y[i]
          if x == x and y == y and (not p.logy or y > 0) and (not p.logx or x > 0) then
            assert(x > x1 and x < x2 and y > y1 and y < y2,
                   string.format("%s: (%g, %g) outside [%g, %g] x [%g, %g]", spec.name, x, y,
                                 x1, x2, y1, y2))
          end
        end
      end
    end
  end' "$work/r" "$work/specs" || fail "the figures' rules"
# the program: curves do not widen the axes and are drawn across them, marks and their labels, no
# legend entry for "", a legend-less panel, tics a narrow log axis can
# read, and panels drawn as one multiplot
"$bagnold" run --quiet -e '
  local plot = require "bagnold.plot"
  local spec = {name = "t", logx = true, logy = true, marks = {{x = 5, label = "Q^*", arrow = true}},
                series = {{x = {1, 2, 10}, y = {3, 4, 5}, err = {0.1, 0.1, 0.1}, label = "data"},
                          {x = {0.05, 1000}, y = {4, 4}, lines = true, color = -1, label = ""}}}
  local text = plot.program(spec, "set terminal dumb", "/dev/null")
  local x1, x2 = text:match("set xrange %[([^:]+):([^%]]+)%]")
  assert(tonumber(x1) > 0.9 and tonumber(x1) < 1 and tonumber(x2) > 10 and tonumber(x2) < 11,
         "x range " .. x1 .. " " .. x2)
  assert(text:find("set arrow from 5, graph 0.97", 1, true), "the arrow")
  assert(text:find("set label \x27Q^*\x27 at 5", 1, true), "the arrow label")
  assert(text:find("notitle", 1, true) and text:find("title \x27data\x27", 1, true), "legend")
  assert(text:find("set ytics %(\x273\x27 3, \x274\x27 4, \x275\x27 5%)"), "narrow log y tics")
  -- the guide runs from beyond the axes on both sides: gnuplot draws it only under clip two
  assert(text:find("set clip two", 1, true), "a guide with both ends off the axes")
  local two = plot.program({name = "two", layout = {1, 2}, panels = {
    {series = {{x = {1, 2}, y = {1, 2}, label = ""}}},
    {series = {{x = {1, 2}, y = {2, 1}, label = ""}}}}}, "set terminal dumb", "/dev/null")
  local _, plots = two:gsub("\nplot ", "")
  assert(two:find("set multiplot layout 1,2", 1, true) and plots == 2, "panels")
  assert(select(2, two:gsub("unset key", "")) == 2, "no legend where no entry")'   || fail "the gnuplot program"
# --tag draws a tagged sweep as the main grid; an unknown tag says which there are
"$bagnold" plot "$work/r" mu_I --tag nowhere -o "$work/x" 2> "$work/err" && fail "an unknown tag passed"
grep -q "holds no run tagged .nowhere. (its tags: none)" "$work/err" || fail "no message for an unknown tag"
# a rerun on results that no longer support a figure removes its old files
"$bagnold" plot "$work/r" -o "$work/one" > /dev/null 2>&1 || fail "plot into one"
[ -e "$work/one/Bp_el_Q.png" ] || fail "Bp_el_Q was not drawn"
"$bagnold" run --quiet -e '
  local store = bagnold.open(arg[1], "append")
  for _, r in ipairs(store:runs()) do
    if r.Q ~= 1 then os.remove(arg[1] .. "/runs/" .. r.name .. ".h5") end
  end' "$work/r"
"$bagnold" plot "$work/r" -o "$work/one" > /dev/null 2>&1 || fail "plot with one Q"
[ ! -e "$work/one/Bp_el_Q.png" ] || fail "a stale figure stayed after a rerun that skips it"
echo "0 failed"
