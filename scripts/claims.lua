-- claims.lua — the account of the reproduction: every numeric or
-- qualitative claim of the reference, beside what bagnold's committed
-- campaign measures, and whether they agree.
--
--   bagnold run scripts/claims.lua [data=data/paper] [out=doc/REPRODUCTION.md]
--       [tag=paper-rates] [rate=1e-5] [above=1e-4]
--
-- doc/REPRODUCTION.md is this script's output: regenerate it, never edit
-- it. The grid is the runs tagged `tag` (paper.lua part=rates: "paper-rates";
-- "none": the untagged grid of part=reduced), judged at `rate` (the
-- paper's figures are at 1e-5), with `above` the rung above it for the
-- hard-core and rate rows.
--
-- Three verdicts. A row AGREES when ours lies within its tolerance of the
-- paper's value, DISAGREES beyond it, and is INCONCLUSIVE when it could not
-- have failed: when twice the combined error alone exceeds the row's
-- resolution (the smallest difference that matters to the claim), or when
-- its data is not steady or not there. Every row states its tolerance:
-- k = 2 combined standard errors (ours, and the paper's where it gives
-- one: quoted in the row) plus a systematic allowance whose size and reason
-- the row gives. Tolerances are set by these rules, never widened until a
-- row passes. The causes of disagreements, and the experiments that found
-- them, are in `causes` below.
--
-- Beside this file, in scripts/account/: the rules that turn a row's
-- numbers into a verdict (judges.lua), what each row read (reading.lua),
-- the causes found by experiment (causes.lua), the price of what would
-- decide each inconclusive row (needs.lua) and the Markdown (render.lua).
-- The claims themselves are still code here, one row() each.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path  -- account/
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local analysis = require "bagnold.analysis"
local z_of = require("bagnold.points").z

local a = bagnold.args{data = "data/paper", out = "doc/REPRODUCTION.md", tag = "paper-rates",
                      rate = 1e-5, above = 1e-4}
-- the grids measured under the calibrated errors (doc/ERRORS.md): their
-- runs' own errors are calibrated, the older grids' are a lower bound
local CALIBRATED = {grid = true}
local store = bagnold.open(a.data)
local all_runs = store:runs()
-- A point's runs are selected by bagnold.points' one rule, as summary.csv,
-- bagnold table and bagnold plot select them: where at least two of its
-- runs are steady, the point stands on those, the others left out; with
-- fewer, all its runs stay, and the point says it is not steady (a row
-- then leaves it out or says inconclusive).
local runs, dropped, disagreeing = all_runs, 0, 0
-- The grid judged is the runs tagged a.tag, untagged here so that the
-- analysis sees them as the main grid; the other grid keeps a tag of its
-- own ("grid-1e-4" for the untagged runs of part=reduced) beside it.
local points = {}
for _, p in ipairs(protocol.points(runs)) do
  dropped = dropped + p.left_out
  if p.runs_agree == false then disagreeing = disagreeing + 1 end
  if a.tag ~= "none" then
    if p.tag == a.tag then p.tag = nil elseif p.tag == nil then p.tag = "grid-1e-4" end
  end
  points[#points + 1] = p
end
-- Where an experiment found the untagged grid still relaxing, its points
-- count as not steady whatever the detector said: Q = 500 at phi 0.60
-- (cause A's continuation, scripts/steady.lua) and 0.78 (the supplement
-- tag long), at 1e-4 and 4e-4.
for _, p in ipairs(points) do
  if p.tag == (a.tag ~= "none" and "grid-1e-4" or nil) and p.Q == 500
     and (math.abs(p.phi - 0.6) < 1e-9 or math.abs(p.phi - 0.78) < 1e-9)
     and (math.abs(p.rate - 1e-4) < 1e-12 or math.abs(p.rate - 4e-4) < 1e-12) then
    p.steady, p.relaxing = 0, "cause A"
  end
end
local rates = analysis.values(points, "rate")
local slow, fast = a.rate, a.above
local phis, Qs = analysis.values(points, "phi"), analysis.values(points, "Q")
if #phis == 0 then  -- nothing to judge: say what is there
  local tags, seen = {}, {}
  for _, r in ipairs(runs) do
    if r.tag and not seen[r.tag] then seen[r.tag] = true; tags[#tags + 1] = r.tag end
  end
  error(string.format("claims: %s holds no runs of the paper's model %s (tags there: %s)", a.data,
                      a.tag == "none" and "without a tag" or "tagged " .. a.tag,
                      #tags > 0 and table.concat(tags, ", ") or "none"), 0)
end
local phi_top = phis[#phis]

-- Causes of disagreements, found by experiment (account/causes.lua), and
-- which a row is about; a cause holds at the rates its experiment measured.
local found = require "account.causes"
local causes, cause = found.list, found.cause
local function cause_of(r) return found.of(r, slow) end
local function fmt_rates(list)
  local out = {}
  for k = #list, 1, -1 do out[#out + 1] = string.format("%g", list[k]) end
  return table.concat(out, " to ")
end

-- The points a row reads, and what it read (account/reading.lua), for the
-- account's last table: what would decide each inconclusive row.
local reading = require "account.reading"
reading.setup(points, slow)
local sel, pt, peek, read_fits = reading.sel, reading.pt, reading.peek, reading.read_fits
local need_precision, read_point = reading.need_precision, reading.read_point

local rows = {}
-- v = {verdict, tolerance}: from judge, judge_range or a
-- qualitative rule in words
local function row(id, claim, paper, ours, v, data)
  if ours:find("%f[%w]-?nan%f[%W]") or ours:find("%f[%w]-?inf%f[%W]") then
    v = {"inconclusive", "no data"}
  end
  rows[#rows + 1] = {id = id, claim = claim, paper = paper, ours = ours, verdict = v[1],
                     tolerance = v[2], data = data, needs = reading.taken()}
end
-- the rules (account/judges.lua)
local judges = require "account.judges"
local pm, within, ratio, K = judges.pm, judges.within, judges.ratio, judges.K
local bonferroni_z, bonferroni_words, g2 = judges.bonferroni_z, judges.bonferroni_words, judges.g2
local judge, judge_range, slope, rule = judges.judge, judges.judge_range, judges.slope, judges.rule

local grid = string.format("%s, rate %g", a.data, slow)
-- a claim the data cannot judge: its row says so, where it would vanish
local function no_data(id, claim, paper, why)
  row(id, claim, paper, "no data", {"inconclusive", "no data: " .. why}, grid)
end
-- a point's data unsteady: a verdict from it would rest on a drifting mean
local function relaxing(p) return p.steady ~= nil and p.steady < 1 end
local function why(p) return p.relaxing and " (" .. p.relaxing .. ")" or "" end
local function unsteady(list)
  local names = {}
  for _, p in ipairs(list) do
    if p and relaxing(p) then
      names[#names + 1] = string.format("φ %g Q %g rate %g%s", p.phi, p.Q, p.rate, why(p))
    end
  end
  return #names > 0 and names or nil
end
local function steady_or(v, list)
  local bad = unsteady(list)
  if bad then return {"inconclusive", v[2] .. "; not steady: " .. table.concat(bad, ", ")} end
  return v
end
-- A row over many points judges the steady ones (the point's every run
-- steady), and says which it left out.
local function steady_only(list)
  local kept, left = {}, {}
  for _, p in ipairs(list) do
    if relaxing(p) then left[#left + 1] = string.format("φ %g Q %g%s", p.phi, p.Q, why(p))
    else kept[#kept + 1] = p end
  end
  return kept, left
end
local function leaving(v, left)
  if #left == 0 then return v end
  return {v[1], v[2] .. "; left out, not steady: " .. table.concat(left, ", ")}
end

-- How far apart the Q are at each phi in quantity q, over the three
-- largest phi and the Q steady at all three (one set of Q, so that the
-- spreads compare like with like): spread(lo, hi) of the smallest and
-- largest, with its error, and whether it shrinks toward phi_J. Agree when
-- each step of phi shrinks it by 2 sigma, disagree when one widens it by
-- 2 sigma, inconclusive otherwise or with fewer than two such Q.
local function closing_in(q, spread, describe)
  local top = {}
  for k = math.max(1, #phis - 2), #phis do top[#top + 1] = phis[k] end
  local common = {}
  for _, Q in ipairs(Qs) do
    local all = true
    for _, phi in ipairs(top) do
      local p = pt(phi, Q)
      all = all and p ~= nil and not relaxing(p)
    end
    if all then common[#common + 1] = Q end
  end
  if #top < 3 or #common < 2 then
    return {"inconclusive", "no data: fewer than two Q steady at each of the three largest φ"}, ""
  end
  local spreads, text = {}, {}
  for _, phi in ipairs(top) do
    local lo, hi
    for _, Q in ipairs(common) do
      local p = pt(phi, Q)
      if not lo or p[q] < lo[q] then lo = p end
      if not hi or p[q] > hi[q] then hi = p end
    end
    local v, e = spread(lo[q], hi[q], lo.err[q], hi.err[q])
    spreads[#spreads + 1] = {v = v, e = e}
    text[#text + 1] = string.format("φ %g: %s", phi, describe(v, e))
  end
  local falls, rises = true, false
  for k = 2, #spreads do
    local d, e = spreads[k].v - spreads[k - 1].v, math.sqrt(spreads[k].e ^ 2 + spreads[k - 1].e ^ 2)
    falls = falls and d < -K * e
    rises = rises or d > K * e
  end
  local names = {}
  for _, Q in ipairs(common) do names[#names + 1] = string.format("%g", Q) end
  local words = "over Q " .. table.concat(names, ", ") .. " (steady at all three φ): the "
                .. "spread falls by 2σ at each step of the three largest φ"
  local verdict = rises and "disagree" or falls and "agree" or "inconclusive"
  return {verdict, words .. (verdict == "inconclusive" and "; not by 2σ" or "")},
         table.concat(text, "; ")
end
local function ratio_spread(lo, hi, elo, ehi) return ratio(hi, ehi, lo, elo) end

-- The row of a claim that the curves of all Q approach one near jamming:
-- at each phi the largest over the smallest q over Q, falling toward phi_J.
local function common_curve(id, q, label, claim)
  local v, text = closing_in(q, ratio_spread, function(r, e) return pm(r, e) end)
  row(id, claim, "common curve", "largest over smallest " .. label .. " over Q: " .. text, v, grid)
end

-- a line's slope in phi through steady points: s, e, the points' count
local function slope_in_phi(list, value)
  local xs, ys, es = {}, {}, {}
  for _, p in ipairs(list) do
    local v, e = value(p)
    if v == v and e == e and e > 0 then xs[#xs + 1], ys[#ys + 1], es[#es + 1] = p.phi, v, e end
  end
  if #xs < 3 then return 0 / 0, 0 / 0, #xs end
  local s, e = slope(xs, ys, es)
  return s, e, #xs
end
-- a sign claimed at each Q (sign +1 rises with phi, -1 falls), over the Q
-- chosen: every Q's slope of that sign by 2 sigma agrees; the other sign
-- beyond Bonferroni's one-sided z disagrees
local function sign_at_each_Q(id, claim, paper, sign, value, Q_ok)
  local zs, all_left = {}, {}
  for _, Q in ipairs(Qs) do
    if not Q_ok or Q_ok(Q) then
      local line, left = steady_only(sel({Q = Q, rate = slow}, "phi"))
      for _, x in ipairs(left) do all_left[#all_left + 1] = x end
      local s, e, n = slope_in_phi(line, value)
      if s == s then zs[#zs + 1] = {Q = Q, z = sign * s / e, n = n} end
    end
  end
  local kz = #zs > 0 and bonferroni_z(#zs, true) or K
  local wrong, weak, text = {}, {}, {}
  for _, x in ipairs(zs) do
    if x.z < -kz then wrong[#wrong + 1] = string.format("Q %g", x.Q)
    elseif x.z <= K then
      weak[#weak + 1] = string.format("Q %g", x.Q)
      if x.z > 0 then need_precision(K / x.z) end
    end
    text[#text + 1] = string.format("Q %g: z %+.1f", x.Q, x.z)
  end
  row(id, claim, paper, #zs > 0 and "the slope in φ over its error, signed by the claim: "
                                 .. table.concat(text, ", ") or "no Q with three steady φ",
      #zs == 0 and {"inconclusive", "no data"}
        or leaving({#wrong > 0 and "disagree" or #weak == 0 and "agree" or "inconclusive",
                    string.format("each Q's line in φ of the claimed sign by 2σ; the other way "
                                  .. "beyond %.2fσ (Bonferroni for %d one-sided tests) at any Q: "
                                  .. "disagree%s", kz, #zs,
                                  #weak > 0 and "; not by 2σ at " .. table.concat(weak, ", ") or "")},
                   all_left), grid)
end
-- e(Q) and the contact duration: exact, from the contact law
for _, c in ipairs{{0.5, 0}, {2, 0.3970}, {10, 0.8373}, {500, 0.9965}} do
  local e = bagnold.collide{pair = "ss", Q = c[1]}.e_exact
  row("e", string.format("e of two small disks at Q = %g", c[1]), string.format("%.4f", c[2]),
      string.format("%.4f (exact)", e),
      judge{ours = e, err = 0, paper = c[2], allowance = 5e-5, why = "the paper's 4 digits"},
      "contact law")
end
local Qd = 0.5 * math.sqrt(4 / math.pi)
row("e", "e = 0 below Q_d", "Q_d = 0.564", string.format("Q_d = %.4f", Qd),
    judge{ours = Qd, err = 0, paper = 0.564, allowance = 5e-4, why = "the paper's 3 digits"},
    "contact law")
local sb = bagnold.collide{pair = "sb", Q = 500}
row("tau", "small-big contact duration at large Q", "3.84 τ_e",
    string.format("%.3f (exact), %.3f (simulated)", sb.duration_exact, sb.duration),
    judge{ours = sb.duration_exact, err = 0, paper = 3.84, allowance = 0.005,
          why = "the paper's 3 digits"}, "contact law, Q = 500")

-- Q* and its divergence
-- The crossovers are fitted to steady points only; one that did not
-- locate its Q* (analysis.located) is left out, and named. The figures
-- draw the same fits (analysis.crossovers).
local fits, beyond = {}, {}
for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do
  local unlocated
  fits[q], unlocated = analysis.crossovers(points, q, {rate = slow})
  for _, f in ipairs(unlocated) do
    beyond[#beyond + 1] = string.format("%s at φ %g (Q* %s)", q, f.phi,
                                        pm(math.abs(f.p.Qstar), f.err.Qstar))
  end
end
local beyond_text = #beyond > 0 and ("; fits whose Q* lies outside the Q sampled or is "
                                     .. "smaller than its error, left out: "
                                     .. table.concat(beyond, ", ")) or ""
local function fit_at(q, phi)
  for _, f in ipairs(fits[q]) do if math.abs(f.phi - phi) < 1e-9 then return f end end
end
local f78 = fit_at("Bp_el", analysis.nearest(phis, 0.78))
read_fits{f78 or {phi = analysis.nearest(phis, 0.78)}}
if f78 then
  row("Qstar", "Q* at φ = 0.78 (from B_p^el)", "≈ 7.35",
      pm(math.abs(f78.p.Qstar), f78.err.Qstar)
        .. string.format(" (χ²/dof %.2g)", f78.chi2_dof),
      judge{ours = math.abs(f78.p.Qstar), err = f78.err.Qstar, paper = 7.35,
            allowance = 0.05, why = "the paper's 3 digits", resolution = 0.25 * 7.35},
      grid .. " (steady points; error scaled by sqrt(χ²/dof); resolution: a quarter of Q*)")
else
  no_data("Qstar", "Q* at φ = 0.78 (from B_p^el)", "≈ 7.35",
          "no crossover fit at φ 0.78 (it needs 5 steady values of Q at the rate judged)")
end
local ok, fixed = pcall(analysis.qstar, fits.Bp_el, {phiJ = analysis.phiJ})
read_fits(fits.Bp_el)
if ok then
  row("Qstar_fit", "Q*(φ) = Q0 + c(φ_J - φ)^-x, φ_J = 0.84335 fixed: x", "1.65 ± 0.02",
      pm(fixed.p.x, fixed.err.x),
      judge{ours = fixed.p.x, err = fixed.err.x, paper = 1.65, paper_err = 0.02,
            resolution = 1.65},
      grid .. string.format(", %d φ, χ²/dof %.2g (judged at 2σ of the two errors combined; a "
                            .. "resolution of a few of the paper's errors would need Q* to "
                            .. "about 1%%, which no campaign here reaches, so the resolution is "
                            .. "the value itself: a 2σ that cannot tell x from 0 decides "
                            .. "nothing)%s", #fits.Bp_el, fixed.chi2_dof, beyond_text))
  read_fits(fits.Bp_el)
  row("Qstar_fit", "the same fit: Q0", "1.89 ± 0.06", pm(fixed.p.Q0, fixed.err.Q0),
      judge{ours = fixed.p.Q0, err = fixed.err.Q0, paper = 1.89, paper_err = 0.06,
            resolution = 1.89},
      grid .. " (judged at 2σ, its resolution its value, as x's)")
  -- the paper's central claim: Q* diverges at phi_J
  read_fits(fits.Bp_el)
  row("Qstar_fit", "Q* diverges as φ → φ_J: x > 0", "x = 1.65 ± 0.02", pm(fixed.p.x, fixed.err.x),
      {fixed.p.x > K * fixed.err.x and "agree" or fixed.p.x < -K * fixed.err.x and "disagree"
         or "inconclusive", "x above zero by 2σ; below zero by 2σ: disagree"},
      grid .. string.format(", the fit above (φ_J fixed), %d φ", #fits.Bp_el))
else
  row("Qstar_fit", "Q*(φ) fit with φ_J fixed", "x = 1.65, Q0 = 1.89", "fit failed: " .. tostring(fixed),
      {"inconclusive", "the fit failed"}, grid)
  row("Qstar_fit", "Q* diverges as φ → φ_J: x > 0", "x = 1.65 ± 0.02", "fit failed",
      {"inconclusive", "the fit failed"}, grid)
end
-- The free fit has four parameters, judged at 2 sigma as the fixed one is;
-- on few values of phi its errors are wide, and the row shows them.
local okf, free = pcall(analysis.qstar, fits.Bp_el)
if okf then
  for _, c in ipairs{{"phiJ", "φ_J", 0.8425, 0.0010, 4}, {"x", "x", 1.59, 0.07, 3},
                     {"Q0", "Q0", 1.8, 0.1, 3}} do
    read_fits(fits.Bp_el)
    row("Qstar_fit", "the fit with φ_J free: " .. c[2], string.format("%g ± %g", c[3], c[4]),
        pm(free.p[c[1]], free.err[c[1]], c[5]),
        judge{ours = free.p[c[1]], err = free.err[c[1]], paper = c[3], paper_err = c[4],
              resolution = c[1] == "phiJ" and c[3] - phi_top or c[3]},
        grid .. string.format(", %d φ, 4 parameters, χ²/dof %.2g (judged at 2σ, as the fit "
                              .. "with φ_J fixed; resolution: for x and Q0 their values, for "
                              .. "φ_J its distance beyond our densest φ)", #fits.Bp_el,
                              free.chi2_dof))
  end
else
  row("Qstar_fit", "the fit with φ_J free", "φ_J = 0.8425, x = 1.59", "fit failed: " .. tostring(free),
      {"inconclusive", "the fit failed"}, grid)
end
-- the free fit as the phi window shrinks from below
do
  local parts = {}
  for drop = 0, 2 do
    local list = {}
    for k, f in ipairs(fits.Bp_el) do if k > drop then list[#list + 1] = f end end
    local okw, w = pcall(analysis.qstar, list)
    if okw and #list >= 5 then
      parts[#parts + 1] = string.format("φ ≥ %g: φ_J %s, x %s", list[1].phi,
                                        pm(w.p.phiJ, w.err.phiJ, 4), pm(w.p.x, w.err.x))
    end
  end
  row("Qstar_fit", "the free fit as the φ window shrinks", "stable (φ_J 0.8425 ± 0.0010)",
      #parts > 0 and table.concat(parts, "; ") or "no fit",
      {"inconclusive", string.format("four parameters on %d points or fewer: the free fit "
                                     .. "cannot decide (above)", #fits.Bp_el)},
      grid)
end
-- The three estimates of Q*, phi by phi: at how many of the phi with all
-- three they agree pairwise within 2 sigma, with each fit's errors (scaled
-- by sqrt(chi2/dof) where the fit is worse than its errors, by the fit).
-- The crossover form misfits (chi2/dof up to 20), so a Q* moves with the
-- points that enter by more than its error says (cause E). Its systematic
-- allowance: how far Q* moves when the largest steady Q at that phi is left
-- out of the fit (0 where that fit does not locate its Q*).
local misfit = {}
local function misfit_of(q, phi)
  local key = q .. "|" .. phi
  if misfit[key] == nil then
    local f = fit_at(q, phi)
    local steady_pts = analysis.steady(sel({phi = phi, rate = slow}, "Q"))
    local fewer = {}
    for k = 1, #steady_pts - 1 do fewer[k] = steady_pts[k] end
    local g = analysis.crossover(fewer, q, {phi = phi, rate = slow})[1]
    misfit[key] = (f and g and analysis.located(g, fewer))
                  and math.abs(math.abs(f.p.Qstar) - math.abs(g.p.Qstar)) or 0
  end
  return misfit[key]
end
-- A pair whose tolerance exceeds a quarter of the smaller Q* (the Q* row's
-- resolution) could not have failed: it counts as loose.
local function three_agree()
  local parts, agree, n, loose = {}, 0, 0, 0
  local tested = 0  -- phi with all three fits: 3 pairwise tests each, Bonferroni over them all
  for _, phi in ipairs(phis) do
    if fit_at("Bp_el", phi) and fit_at("Bs_el", phi) and fit_at("Bp_kin", phi) then
      tested = tested + 1
    end
  end
  local k = tested > 0 and bonferroni_z(3 * tested) or K
  for _, phi in ipairs(phis) do
    local e = {}
    for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do
      local f = fit_at(q, phi)
      e[#e + 1] = f and {math.abs(f.p.Qstar), f.err.Qstar, misfit_of(q, phi)} or nil
    end
    if #e == 3 then
      n = n + 1
      local good, wide = true, false
      for i = 1, 3 do
        for j = i + 1, 3 do
          local tol = k * math.sqrt(e[i][2] ^ 2 + e[j][2] ^ 2) + math.sqrt(e[i][3] ^ 2 + e[j][3] ^ 2)
          good = good and math.abs(e[i][1] - e[j][1]) <= tol
          wide = wide or tol > 0.25 * math.min(e[i][1], e[j][1])
        end
      end
      agree = agree + (good and 1 or 0)
      if good and wide then loose = loose + 1 end
      parts[#parts + 1] = string.format("φ %g: %.3g, %.3g, %.3g ± %.2g, %.2g, %.2g (misfit %.2g, "
                                        .. "%.2g, %.2g)%s", phi, e[1][1], e[2][1], e[3][1],
                                        e[1][2], e[2][2], e[3][2], e[1][3], e[2][3], e[3][3],
                                        good and (wide and ", too wide to fail" or "")
                                          or ", apart")
    end
  end
  return agree, n, parts, k, loose
end
do
  local agree, n, parts, k, loose = three_agree()
  for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do read_fits(fits[q]) end
  row("Qstar_three", "Q* from B_p^el, B_σ^el and B_p^kin agree", "agree",
      n == 0 and "no φ with all three fits"
             or string.format("within %.2fσ at %d of %d φ (%s)", k, agree, n, table.concat(parts, "; ")),
      n == 0 and {"inconclusive", "no data"}
        or {agree < n and "disagree" or loose > 0 and "inconclusive" or "agree",
            string.format("each pair within %.2fσ at every φ (Bonferroni for %d tests at 1%%), "
                          .. "errors scaled by sqrt(χ²/dof), + the form's misfit: how far each Q* "
                          .. "moves when its largest steady Q is left out, in quadrature; a "
                          .. "tolerance above a quarter of the smaller Q* could not have failed",
                          k, 3 * n)},
      grid .. beyond_text)
end
do  -- q, the large-Q exponent: the claim is a trend, q rising as phi nears
  -- phi_J from 1.1 to 1.5 for the pressure's parts and from 0.6 to 1.0 for
  -- B_sigma^el over 0.60 to 0.835. Judged three ways, each of which can
  -- fail: q at the smallest and at the largest phi fitted against the
  -- paper's value there, within 2 sigma + Q_RES (its one decimal read as
  -- +- 0.1), and the line through each phi's q rising by 2 sigma. All three
  -- agree: agree; any disagrees (an end off, or the slope below zero by
  -- 2 sigma): disagree; else inconclusive.
  local Q_RES = 0.1
  for _, c in ipairs{{"Bp_el", 1.1, 1.5}, {"Bp_kin", 1.1, 1.5}, {"Bs_el", 0.6, 1.0}} do
    local xs, ys, es, list = {}, {}, {}, {}
    for _, f in ipairs(fits[c[1]]) do
      xs[#xs + 1], ys[#ys + 1], es[#es + 1] = f.phi, f.p.q, f.err.q
      list[#list + 1] = string.format("%.2f ± %.2g at φ %g", f.p.q, f.err.q, f.phi)
    end
    local claim = "q of " .. c[1] .. " rises as φ → φ_J"
    read_fits(fits[c[1]])
    local paper = string.format("%.1f to %.1f over φ 0.60 to 0.835", c[2], c[3])
    if #xs >= 3 then
      local s, e = slope(xs, ys, es)
      -- the ends: the paper's value at our smallest and largest phi, on its
      -- line from 0.60 to 0.835
      local function paper_at(phi) return c[2] + (c[3] - c[2]) * (phi - 0.60) / (0.835 - 0.60) end
      local lo = judge{ours = ys[1], err = es[1], paper = paper_at(xs[1]), allowance = Q_RES,
                       why = "the paper's one decimal"}
      local hi = judge{ours = ys[#ys], err = es[#es], paper = paper_at(xs[#xs]),
                       allowance = Q_RES, why = "the paper's one decimal"}
      local rising = s > K * e and "agree" or s < -K * e and "disagree" or "inconclusive"
      if rising == "inconclusive" and s ~= 0 then need_precision(K * e / math.abs(s)) end
      local parts = {lo[1], hi[1], rising}
      local verdict = "agree"
      for _, v in ipairs(parts) do
        if v == "disagree" then verdict = "disagree"
        elseif v == "inconclusive" and verdict == "agree" then verdict = "inconclusive" end
      end
      row("q", claim, paper, string.format("%s; slope %s", table.concat(list, ", "), pm(s, e)),
          {verdict, string.format("q at φ %g against %.2f: %s (%s); at φ %g against %.2f: %s "
                                  .. "(%s); the slope above zero by 2σ: %s", xs[1],
                                  paper_at(xs[1]), lo[2], lo[1], xs[#xs], paper_at(xs[#xs]),
                                  hi[2], hi[1], rising)},
          grid .. " (each φ's q; the paper's value at a φ read off its line from 0.60 to 0.835)"
                .. beyond_text)
    else
      no_data("q", claim, paper, "fewer than three φ with a crossover fit")
    end
  end
  -- q of B_sigma^el clearly below the pressure's (the paper: 0.6-1.0 against
  -- 1.1-1.5): at every phi with both fits, below by Bonferroni's one-sided z
  local below, above, n, parts = 0, 0, 0, {}
  for _, f in ipairs(fits.Bs_el) do
    local g = fit_at("Bp_el", f.phi)
    if g then n = n + 1 end
  end
  local k = n > 0 and bonferroni_z(n, true) or K
  for _, f in ipairs(fits.Bs_el) do
    local g = fit_at("Bp_el", f.phi)
    if g then
      local z = (g.p.q - f.p.q) / math.sqrt(g.err.q ^ 2 + f.err.q ^ 2)
      if z > k then below = below + 1 elseif z < -k then above = above + 1 end
      parts[#parts + 1] = string.format("φ %g: %.2f against %.2f (z %+.1f)", f.phi, f.p.q, g.p.q, z)
    end
  end
  read_fits(fits.Bs_el)
  read_fits(fits.Bp_el)
  row("q", "q of B_σ^el clearly smaller than q of the pressure's parts", "0.6-1.0 against 1.1-1.5",
      n > 0 and table.concat(parts, "; ") or "no φ with both fits",
      n == 0 and {"inconclusive", "no data"}
        or {above > 0 and "disagree" or below == n and "agree" or "inconclusive",
            string.format("below q of B_p^el at every φ by %.2fσ (Bonferroni for %d one-sided "
                          .. "tests at 1%%); above it by as much at any φ: disagree", k, n)},
      grid .. beyond_text)
end

-- "Negligible": each item {part, err, whole, where}, |part| against 5% of
-- |whole|: above it by k sigma somewhere, disagree; under it by k sigma
-- everywhere, agree; else inconclusive (k Bonferroni's for the items).
local function negligible(items, words)
  if #items == 0 then return {"inconclusive", "no data"} end
  local k = bonferroni_z(#items)
  local over, loose = {}, {}
  for _, x in ipairs(items) do
    local d, limit = math.abs(x.part), 0.05 * math.abs(x.whole)
    if d - k * x.err > limit then over[#over + 1] = x.where
    elseif d + k * x.err > limit then
      loose[#loose + 1] = x.where
      need_precision(k * x.err / math.max(limit - d, 1e-300))
    end
  end
  words = string.format("%s, by %.2fσ (Bonferroni for %d at 1%%)", words, k, #items)
  if #over > 0 then return {"disagree", words .. "; above it at " .. table.concat(over, ", ")} end
  if #loose > 0 then
    return {"inconclusive", words .. "; the errors reach 5% at " .. #loose .. " of " .. #items}
  end
  return {"agree", words}
end

-- the dissipative parts, negligible beside the elastic ones but at the
-- smallest Q and largest phi: at each steady point, negligible when
-- |B^dis| + 2 sigma stays under 5% of B^el, not when |B^dis| - 2 sigma
-- exceeds it; a point between could not decide.
for _, c in ipairs{{"Bp_dis", "Bp_el", "B_p"}, {"Bs_dis", "Bs_el", "B_σ"}} do
  local kept, left = steady_only(sel({rate = slow}))
  local items, worst, where = {}, 0, ""
  for _, p in ipairs(kept) do
    if not (p.Q == Qs[1] and p.phi == phi_top) then
      local at = string.format("φ %g Q %g", p.phi, p.Q)
      items[#items + 1] = {part = p[c[1]], err = p.err[c[1]], whole = p[c[2]], where = at}
      local r = math.abs(p[c[1]] / p[c[2]])
      if r > worst then worst, where = r, at end
    end
  end
  local e = pt(phi_top, Qs[1])
  row("dis", c[3] .. "^dis negligible against " .. c[3] .. "^el (the smallest Q at the largest "
             .. "φ, the exception, shown, not judged)",
      "negligible", string.format("largest |%s^dis/%s^el| %.2g (%s), over %d points; at φ %g, "
                                  .. "Q %g: %s^dis = %s", c[3], c[3], worst, where, #items, phi_top,
                                  Qs[1], c[3], e and pm(e[c[1]], e.err[c[1]]) or "no data"),
      leaving(negligible(items, "each |" .. c[3] .. "^dis| under 5% of " .. c[3] .. "^el "
                                .. "('completely negligible' read as under 5%)"), left), grid)
end
do  -- Fig. 2's exception: at the smallest Q and largest phi, B^dis is not
  -- negligible, and B_sigma^dis "decreases substantially" from 1e-5 to 1e-6
  -- (the paper's words; its "suggest B ~ rate" from rates it does not show
  -- cannot be judged from two)
  local p1 = pt(phi_top, Qs[1], slow)
  local where = string.format("Q %g, φ %g", Qs[1], phi_top)
  if p1 then
    local r, e = ratio(math.abs(p1.Bs_dis), p1.err.Bs_dis, p1.Bs_el, p1.err.Bs_el)
    row("dis", "B^dis not negligible at the smallest Q and largest φ (" .. where .. ")",
        "not negligible", string.format("|B_σ^dis/B_σ^el| = %s", pm(r, e)),
        steady_or({r - K * e > 0.05 and "agree" or r + K * e < 0.05 and "disagree"
                     or "inconclusive", "above 5% (the 'negligible' of the row above) by 2σ; "
                     .. "below it by 2σ: disagree"}, {p1}), grid)
  else
    no_data("dis", "B^dis not negligible at the smallest Q and largest φ", "not negligible",
            "no point at " .. where)
  end
  local claim = string.format("B_σ^dis decreases substantially from %g to %g (%s)", slow,
                              slow / 10, where)
  read_point(p1)
  local p2 = pt(phi_top, Qs[1], slow / 10)
  if p1 and p2 then
    local d, e = p1.Bs_dis - p2.Bs_dis, math.sqrt(p1.err.Bs_dis ^ 2 + p2.err.Bs_dis ^ 2)
    if math.abs(d) <= K * e then need_precision(K * e / math.max(math.abs(d), 1e-300)) end
    row("dis", claim, "decreases substantially",
        string.format("B_σ^dis %s at %g, %s at %g: fall %s", pm(p1.Bs_dis, p1.err.Bs_dis), slow,
                      pm(p2.Bs_dis, p2.err.Bs_dis), slow / 10, pm(d, e)),
        steady_or({(d > K * e and d >= 0.25 * p1.Bs_dis) and "agree" or d < -K * e and "disagree"
                     or "inconclusive", "the fall above zero by 2σ and a quarter of the faster's "
                     .. "value or more ('substantially'); a rise by 2σ: disagree"}, {p1, p2}),
        string.format("%s, rates %g and %g", a.data, slow, slow / 10))
  else
    no_data("dis", claim, "decreases substantially", "needs the rates " .. slow .. " and "
            .. slow / 10 .. " at " .. where)
  end
end

-- 1/Z of the elastic binary hard-disk fluid (sizes 1 and 1.4, equal
-- numbers) at packing fraction eta: Santos, López de Haro and Yuste, J.
-- Chem. Phys. 103, 4622 (1995), Z = 1/(1-eta) + (<s>^2/<s^2>) [Z_s - 1/(1-eta)],
-- with Henderson's Z_s = (1 + eta^2/8)/(1-eta)^2 (Mol. Phys. 30, 971, 1975)
local function eos_fraction(eta)
  local r = 1.2 ^ 2 / ((1 + 1.4 ^ 2) / 2)
  local zs = (1 + eta * eta / 8) / (1 - eta) ^ 2
  return 1 / (1 / (1 - eta) + r * (zs - 1 / (1 - eta)))
end
assert(math.abs(eos_fraction(0.60) - 0.1557) < 5e-4, "eos_fraction is off")

-- kinetic fractions; the paper's B_p^kin/B_p at 0.835 (cause G reads it too)
-- read off Fig. 3's log axis: a reading good to a tenth of a decade, so
-- the range widened by the factor LOG_READ at each end (the same wherever
-- a range is read off a log axis)
local LOG_READ = 10 ^ 0.1
local KIN_TOP = {0.001 / LOG_READ, 0.005 * LOG_READ}
local SIG_TOP = {0.0005 / LOG_READ, 0.001 * LOG_READ}
local LOG_WORDS = " (read off the paper's log axis: a tenth of a decade, ×1.26, at each end)"
local function fractions(phi, num, den, absolute)
  local list = {}
  local kept, left = steady_only(sel({phi = phi, rate = slow}, "Q"))
  for _, p in ipairs(kept) do
    local r, e = ratio(p[num], p.err[num], p[den], p.err[den])
    list[#list + 1] = {v = absolute and math.abs(r) or r, e = e, where = string.format("Q %g", p.Q), p = p}
  end
  return list, left
end
local function span_text(list, scale, digits)
  local lo, hi = math.huge, -math.huge
  for _, x in ipairs(list) do lo, hi = math.min(lo, x.v), math.max(hi, x.v) end
  local f = "%." .. digits .. "f%%"
  return string.format(f .. " to " .. f, scale * lo, scale * hi)
end
do
  local list, left = fractions(phis[1], "Bp_kin", "Bp")
  row("kin", string.format("kinetic fraction of p at the smallest φ (%g)", phis[1]), "≈ 10%",
      span_text(list, 100, 1),
      leaving(judge_range(list, 0.07, 0.13, 0, nil), left),
      grid .. " ('roughly 10%' read as 7% to 13%)")
  list, left = fractions(phi_top, "Bp_kin", "Bp")
  row("kin", string.format("kinetic fraction of p near φ_J (ours %g)", phi_top),
      "0.1% to 0.5% at 0.835", span_text(list, 100, 2),
      leaving(judge_range(list, KIN_TOP[1], KIN_TOP[2], 0, nil), left), grid .. LOG_WORDS)
  list, left = fractions(phi_top, "Bs_kin", "Bs", true)
  row("kin", string.format("|B_σ^kin|/B_σ near φ_J (ours %g)", phi_top), "0.05% to 0.1% at 0.835",
      span_text(list, 100, 3), leaving(judge_range(list, SIG_TOP[1], SIG_TOP[2], 0, nil), left),
      grid .. LOG_WORDS)
  -- Beyond the paper's words: at large Q, collisions nearly elastic, the
  -- kinetic fraction n T_g / p is 1/Z of the elastic hard-disk fluid at the
  -- same phi (eos_fraction: 15.6% at 0.60, 8.6% at 0.70). The allowance, 5% of the value: the EOS's
  -- own accuracy near 0.70 (a few percent against simulations there) and a
  -- sheared state's departure from equilibrium, which nobody has estimated.
  for _, phi in ipairs{phis[1], phis[2]} do
    local kept = (steady_only(sel({phi = phi, rate = slow}, "Q")))
    local p = kept[#kept]
    if p and p.Q >= 100 then
      local r, e = ratio(p.Bp_kin, p.err.Bp_kin, p.Bp, p.err.Bp)
      local f = eos_fraction(phi)
      row("kin", string.format("kinetic fraction of p at large Q against the elastic binary "
                               .. "hard-disk EOS (φ %g)", phi),
          string.format("1/Z = %.2f%% (SHY 1995, Henderson)", 100 * f),
          string.format("%s%% at Q %g", pm(100 * r, 100 * e), p.Q),
          judge{ours = r, err = e, paper = f, allowance = 0.05 * f,
                why = "5%: the EOS's accuracy, the shear's departure from equilibrium"}, grid)
      rows[#rows].check = true  -- physics beyond the paper's words, beside its 'roughly 10%'
    end
  end
  -- Fig. 3's order: B_p^kin rises and B_sigma^kin falls with phi, at each Q,
  -- each Q's slope of the claimed sign by 2 sigma, so that a flat series
  -- cannot pass
  sign_at_each_Q("kin", "Bp_kin rises with φ at every Q (Fig. 3)", "rises", 1,
                 function(p) return p.Bp_kin, p.err.Bp_kin end)
  sign_at_each_Q("kin", "Bs_kin falls with φ at every Q (Fig. 3)", "falls", -1,
                 function(p) return p.Bs_kin, p.err.Bs_kin end)
  local negative, positive = {}, 0
  local top_points, top_left = steady_only(sel({phi = phi_top, rate = slow}, "Q"))
  for _, p in ipairs(top_points) do
    if p.Bs_kin + K * p.err.Bs_kin < 0 then negative[#negative + 1] = string.format("%g", p.Q) end
    if p.Bs_kin - K * p.err.Bs_kin > 0 then positive = positive + 1 end
  end
  row("kin", "B_σ^kin turns negative near φ_J", "negative",
      #negative > 0 and ("below zero by 2σ at φ " .. phi_top .. ", Q = " .. table.concat(negative, ", "))
                    or ("never below zero by 2σ at φ " .. phi_top),
      leaving({#top_points == 0 and "inconclusive" or #negative > 0 and "agree"
                 or positive == #top_points and "disagree" or "inconclusive",
               "below zero by 2σ at some Q; above zero by 2σ at every Q: disagree"}, top_left), grid)
  -- n T_g / p depends on Q (the fraction is not a function of phi alone)
  local parts, n_dep = {}, 0
  for _, phi in ipairs(phis) do
    local l = fractions(phi, "Bp_kin", "Bp")  -- steady points
    if #l >= 2 then
      local lo, hi = l[1], l[1]
      for _, x in ipairs(l) do
        if x.v < lo.v then lo = x end
        if x.v > hi.v then hi = x end
      end
      parts[#parts + 1] = {phi = phi, lo = lo, hi = hi,
                           z = (hi.v - lo.v) / math.sqrt(hi.e ^ 2 + lo.e ^ 2)}
    end
  end
  local zmax, text = #parts > 0 and bonferroni_z(#parts, true) or 0, {}
  for _, x in ipairs(parts) do
    if x.z > zmax then n_dep = n_dep + 1 end
    text[#text + 1] = string.format("φ %g: %.3g to %.3g", x.phi, x.lo.v, x.hi.v)
  end
  row("kin", "n T_g / p depends on Q", "depends on Q, most at large φ",
      string.format("largest and smallest over Q apart by %.2fσ at %d of %d φ (%s)", zmax, n_dep,
                    #parts, table.concat(text, "; ")),
      #parts == 0 and {"inconclusive", "no data"}
        or rule(n_dep > 0 and 2 * n_dep >= #parts, "apart at half the φ or more, "
                .. bonferroni_words(#parts, true) .. " (where it is largest is not judged)"), grid)
end

-- B independent of Q below Q*: the central claim. At each phi, the points
-- with Q at most a third of that phi's Q* (from B_p^el) against their mean
do
  local parts, bad, n = {}, {}, 0
  for _, phi in ipairs(phis) do
    local f = fit_at("Bp_el", phi)
    if f then
      local below = {}
      for _, p in ipairs((steady_only(sel({phi = phi, rate = slow}, "Q")))) do
        if p.Q <= math.abs(f.p.Qstar) / 3 then below[#below + 1] = p end
      end
      if #below >= 2 then
        for _, q in ipairs{"Bp", "Bs"} do
          local sw, swx = 0, 0
          for _, p in ipairs(below) do
            sw, swx = sw + 1 / p.err[q] ^ 2, swx + p[q] / p.err[q] ^ 2
          end
          local mean, chi2 = swx / sw, 0
          for _, p in ipairs(below) do chi2 = chi2 + ((p[q] - mean) / p.err[q]) ^ 2 end
          local dof = #below - 1
          n = n + 1
          -- chi2 beyond its 99.9% point for dof: rough, chi2 > dof + 4.5 sqrt(2 dof)
          if chi2 > dof + 4.5 * math.sqrt(2 * dof) then
            bad[#bad + 1] = string.format("%s at φ %g (χ² %.1f on %d)", q, phi, chi2, dof)
          end
        end
        parts[#parts + 1] = string.format("φ %g: %d Q ≤ %.2g", phi, #below, math.abs(f.p.Qstar) / 3)
      end
    end
  end
  row("flat", "B_p and B_σ independent of Q below Q*", "flat in Q for Q < Q*",
      n == 0 and "no data" or #bad == 0 and string.format("constant within errors in all %d tests (%s)", n,
                                  table.concat(parts, "; "))
                 or string.format("%d of %d tests not constant: %s", #bad, n, table.concat(bad, "; ")),
      n == 0 and {"inconclusive", "fewer than two Q below Q*/3 at every φ"}
        or rule(#bad == 0, "χ² about the weighted mean of the points with Q ≤ Q*/3 below "
                .. "dof + 4.5 sqrt(2 dof), about its 99.9% point"),
      grid)
end

-- Figs. 5, 6 and 8: the smallest Q overlap at every phi; the curves of all
-- Q close in on a common one as phi -> phi_J
do
  for _, q in ipairs{"Bp", "Bs", "mu"} do
    local zs, left = {}, {}
    for _, phi in ipairs(phis) do
      local p1, p2 = pt(phi, Qs[1]), pt(phi, Qs[2])
      if p1 and p2 then
        if unsteady({p1, p2}) then left[#left + 1] = string.format("φ %g", phi)
        else zs[#zs + 1] = {phi, z_of(p1, p2, q)} end
      end
    end
    local n, off = #zs, {}
    local zmax = n > 0 and bonferroni_z(n) or 0
    for _, x in ipairs(zs) do
      if math.abs(x[2]) > zmax then off[#off + 1] = string.format("φ %g (z = %+.1f)", x[1], x[2]) end
    end
    row("flat", string.format("%s at the two smallest Q (%g, %s) overlap at every φ", q, Qs[1],
                              Qs[2] and string.format("%g", Qs[2]) or "none"), "overlap",
        n == 0 and "no φ with both steady" or #off == 0 and string.format("within %.2fσ at all %d φ", zmax, n)
                   or string.format("apart by more than %.2fσ at %d of %d φ: %s", zmax, #off, n,
                                    table.concat(off, ", ")),
        n == 0 and {"inconclusive", "no data"}
          or leaving(rule(#off == 0, bonferroni_words(n) .. ", at every φ"), left), grid)
  end
  common_curve("flat", "Bp", "B_p", "B_p of all Q approaches a common curve as φ → φ_J (Fig. 6)")
  common_curve("flat", "Bs", "B_σ", "B_σ of all Q approaches a common curve as φ → φ_J (Fig. 6)")
end

-- beta_eff: the power law's exponent over the largest phi, by window
for _, c in ipairs{{"Bp", Qs[1], 3.3, 0.3}, {"Bs", Qs[1], 3.0, 0.3}, {"Bp", Qs[#Qs], 1.3, 0.1},
                   {"Bs", Qs[#Qs], 1.4, 0.1}} do
  local windows, vals = {}, {}
  for w = 3, 5 do
    local lo = phis[math.max(1, #phis - w + 1)]
    local okb, fit = pcall(analysis.power_law, points, c[1], {Q = c[2], lo = lo, rate = slow})
    if okb and #phis >= w then
      local e = fit.err.beta
      vals[#vals + 1] = {v = fit.p.beta, e = e, where = string.format("φ ≥ %g", lo)}
      windows[#windows + 1] = string.format("%s with φ ≥ %g (χ²/dof %.2g)", pm(fit.p.beta, e), lo,
                                            fit.chi2_dof)
    end
  end
  if #vals > 0 then
    -- the windows must agree among themselves before the exponent is one number
    local spread = false
    for i = 2, #vals do
      if not within(vals[i].v, math.sqrt(vals[i].e ^ 2 + vals[1].e ^ 2), vals[1].v) then
        spread = true
      end
    end
    -- resolution: the paper's two exponents at this Q (B_p's and B_sigma's)
    -- differ by c[4]; a 2 sigma wider than that cannot tell one from the other
    local v = judge{ours = vals[1].v, err = vals[1].e, paper = c[3], allowance = 0.05 * c[3],
                    why = "the paper's 2 digits", resolution = c[4]}
    if spread then v = {"inconclusive", v[2] .. "; the exponent moves with the window beyond its errors"} end
    local window = {}  -- the points of the widest window fitted
    for _, p in ipairs(sel({Q = c[2], rate = slow})) do
      if p.phi >= phis[math.max(1, #phis - 4)] - 1e-9 then window[#window + 1] = p end
    end
    local bad = unsteady(window)
    if bad then v = {"inconclusive", v[2] .. "; not steady: " .. table.concat(bad, ", ")} end
    row("beta", string.format("β_eff of %s at Q = %g", c[1], c[2]), string.format("≈ %.1f", c[3]),
        table.concat(windows, "; "), v, grid .. string.format(" (errors scaled by sqrt(χ²/dof); "
                                     .. "resolution %g: the paper's β of B_p and B_σ at this Q "
                                     .. "differ by that)", c[4]))
  else
    no_data("beta", string.format("β_eff of %s at Q = %g", c[1], c[2]), string.format("≈ %.1f", c[3]),
            "no power-law fit over the largest φ at the rate judged")
  end
end

-- friction. The paper's mu_J claim is a limit, mu -> mu_J at every Q as
-- phi -> phi_J: the spread of mu over Q must shrink toward phi_J, and the
-- limit itself lies beyond our largest phi.
do
  local v, text = closing_in("mu", function(lo, hi, elo, ehi)
    return hi - lo, math.sqrt(elo ^ 2 + ehi ^ 2)
  end, function(d, e) return "spread " .. pm(d, e) end)
  row("mu", "μ over Q closes in on a common μ_J as φ → φ_J", "μ → μ_J ≈ 0.093 at every Q",
      "μ over Q: " .. text, v, grid)
  local p = pt(phi_top, Qs[1])
  row("mu", "the limit μ_J itself", "0.093 (the paper's Ref. 15, at φ_J)",
      p and string.format("μ = %s at φ %g, Q %g, the nearest to φ_J", pm(p.mu, p.err.mu), phi_top,
                          Qs[1]) or "no data",
      {"inconclusive", "a limit at φ_J = 0.84335, beyond our largest φ " .. phi_top}, grid)
  rows[#rows].check = true  -- an input (the paper's Ref. 15), not a claim of the paper's data
  local below, above = {}, 0
  local large, large_left = steady_only(sel({Q = Qs[#Qs], rate = slow}, "phi"))
  for _, q in ipairs(large) do
    if q.mu + K * q.err.mu < 0.093 then below[#below + 1] = string.format("%g", q.phi) end
    if q.mu - K * q.err.mu > 0.093 then above = above + 1 end
  end
  row("mu", "at large Q, μ falls below μ_J", "below 0.093",
      #below > 0 and string.format("at Q = %g, below by 2σ at φ = %s", Qs[#Qs], table.concat(below, ", "))
                 or "never below by 2σ",
      leaving({#large == 0 and "inconclusive" or #below > 0 and "agree"
                 or above == #large and "disagree" or "inconclusive",
               "below 0.093 by 2σ at some φ; above it by 2σ at every φ: disagree"}, large_left), grid)
  -- mu rises as phi falls at the smallest Q
  local line, left = steady_only(sel({Q = Qs[1], rate = slow}, "phi"))
  local xs, ys, es = {}, {}, {}
  for _, q in ipairs(line) do xs[#xs + 1], ys[#ys + 1], es[#es + 1] = q.phi, q.mu, q.err.mu end
  local s, e = 0 / 0, 0 / 0
  if #xs >= 3 then s, e = slope(xs, ys, es) end
  row("mu", string.format("μ rises as φ falls (Q = %g)", Qs[1]), "rises",
      string.format("dμ/dφ = %s over %d steady φ", pm(s, e), #xs),
      (s == s) and leaving({s < -K * e and "agree" or s > K * e and "disagree" or "inconclusive",
                            "the line's slope below zero by 2σ (above zero by 2σ: disagree)"}, left)
        or {"inconclusive", "no data"}, grid)
end

-- collision angles: at Q = 500 only from steady data
do
  local phi = analysis.nearest(phis, 0.78)
  local centres, h = analysis.theta(runs, {phi = phi, Q = Qs[#Qs], rate = slow,
                                           tag = a.tag ~= "none" and a.tag or nil})
  if centres then
    local _, rel = analysis.abs_cos(centres, h)
    row("theta", string.format("P(θ) ∝ |cos θ| at Q = %g (φ %g)", Qs[#Qs], phi), "C|cos θ|",
        string.format("rms residual of the fit %.1f%% of the mean", 100 * rel),
        steady_or(rule(rel < 0.1, "rms residual below 10% of the mean"), {pt(phi, Qs[#Qs])}),
        grid)
  else
    no_data("theta", string.format("P(θ) ∝ |cos θ| at Q = %g (φ %g)", Qs[#Qs], phi), "C|cos θ|",
            "no angle histogram at the rate judged")
  end
  centres, h = analysis.theta(runs, {phi = phi, Q = Qs[1], rate = slow,
                                     tag = a.tag ~= "none" and a.tag or nil})
  if centres then
    local best = 1
    for i = 1, #h do if h[i] > h[best] then best = i end end
    local at = centres[best]
    local folded = math.abs(((at + 90) % 180) - 90)
    row("theta", string.format("peaks of P(θ) at ±90° at Q = %g", Qs[1]), "±90°",
        string.format("largest bin at %g°", at),
        steady_or(rule(folded > 70, "largest bin within 20° of ±90°"), {pt(phi, Qs[1])}), grid)
  else
    no_data("theta", string.format("peaks of P(θ) at ±90° at Q = %g", Qs[1]), "±90°",
            "no angle histogram at the rate judged")
  end
end

-- durations, rates, contacts at phi = 0.78
do
  local phi = analysis.nearest(phis, 0.78)
  local hiQ = {}
  for _, Q in ipairs(Qs) do if Q >= 20 then hiQ[#hiQ + 1] = Q end end
  local values, parts = {}, {}
  local tau_left = {}
  for _, Q in ipairs(hiQ) do
    local p = pt(phi, Q)
    if p and unsteady({p}) then tau_left[#tau_left + 1] = string.format("φ %g Q %g", phi, Q)
    elseif p then
      parts[#parts + 1] = string.format("%s at Q %g", pm(p.tau_dur, p.err.tau_dur), Q)
      values[#values + 1] = {v = p.tau_dur, e = p.err.tau_dur, where = string.format("Q %g", Q)}
    end
  end
  row("tau", string.format("τ_dur ≈ 4 τ_e for Q > Q* (φ %g)", phi), "≈ 4, a little above 3.84",
      table.concat(parts, "; "), leaving(judge_range(values, 3.84, 4.5, 0, nil), tau_left),
      grid .. " ('≈ 4, slightly bigger than 3.84' read as 3.84 to 4.5)")
  local p1, p2 = pt(phi, Qs[1]), pt(phi, Qs[#Qs])
  if p1 and p2 then
    local r, e = ratio(p1.tau_dur, p1.err.tau_dur, p2.tau_dur, p2.err.tau_dur)
    row("tau", "τ_dur rises by two orders of magnitude at small Q", "× 100 or more",
        string.format("τ_dur(Q %g) / τ_dur(Q %g) = %s", Qs[1], Qs[#Qs], pm(r, e)),
        steady_or(rule(r + K * e >= 100, "the ratio reaches 100 within 2σ"), {p1, p2}), grid)
  else
    no_data("tau", "τ_dur rises by two orders of magnitude at small Q", "× 100 or more",
            string.format("φ %g lacks Q %g or %g at the rate judged", phi, Qs[1], Qs[#Qs]))
  end
  -- "varies little with the rate" (Fig. 11a, rates 1e-4 to 1e-6): each
  -- slower rung against the one above, at every Q with both steady
  local moved, left, n, used = {}, {}, 0, {}
  local ladder = {fast, slow, slow / 10}
  for _, Q in ipairs(Qs) do
    for k = 2, #ladder do
      local q1, q2 = pt(phi, Q, ladder[k - 1]), pt(phi, Q, ladder[k])
      if q1 and q2 and unsteady({q1, q2}) then
        left[#left + 1] = string.format("Q %g at %g/%g", Q, ladder[k - 1], ladder[k])
      elseif q1 and q2 then
        n, used[k - 1], used[k] = n + 1, true, true
        local r, e = ratio(q1.tau_dur, q1.err.tau_dur, q2.tau_dur, q2.err.tau_dur)
        if math.abs(r - 1) > 0.2 + K * e then
          moved[#moved + 1] = string.format("Q %g: %.3g → %.3g (%g → %g)", Q, q1.tau_dur,
                                            q2.tau_dur, ladder[k - 1], ladder[k])
        end
      end
    end
  end
  local rungs = {}
  for k = #ladder, 1, -1 do if used[k] then rungs[#rungs + 1] = ladder[k] end end
  row("tau", string.format("τ_dur varies little with the rate (φ %g, rates %s)", phi,
                           fmt_rates(rungs)),
      "little", #moved == 0 and string.format("within 20%% + 2σ in all %d pairs of rungs", n)
                             or string.format("moves by more than 20%% + 2σ in %d of %d pairs (%s)",
                                              #moved, n, table.concat(moved, "; ")),
      n == 0 and {"inconclusive", "no data"}
        or leaving(rule(#moved == 0, "each rung within 20% + 2σ of the one above ('little' on "
                                     .. "the paper's log axis of two decades)"), left),
      string.format("%s, rates %s", a.data, fmt_rates(rungs)))
  -- the slopes of nu_coll and Z in the rate: one rule for both. Over the
  -- paper's two decades of rate a slope off by 0.03 moves a curve by 15%,
  -- about what its log-log figures resolve: that is the allowance.
  local function rate_slope(p1, p2, q)
    local s = math.log(p1[q] / p2[q]) / math.log(p1.rate / p2.rate)
    local e = math.sqrt((p1.err[q] / p1[q]) ^ 2 + (p2.err[q] / p2[q]) ^ 2)
              / math.abs(math.log(p1.rate / p2.rate))
    return s, e
  end
  -- above Q*: the largest Q above 2 Q*(phi) (B_p^el) with both rates steady
  local big
  local f_here = fit_at("Bp_el", phi)
  for k = #Qs, 1, -1 do
    local p1, p2 = peek(phi, Qs[k], fast), peek(phi, Qs[k], slow)
    if f_here and Qs[k] > 2 * math.abs(f_here.p.Qstar) and p1 and p2 and not unsteady({p1, p2}) then
      big = Qs[k]
      break
    end
  end
  for _, q in ipairs{{"nu_coll", "ν_coll"}, {"Z", "⟨Z⟩"}} do
    local p1, p2
    if big then p1, p2 = pt(phi, big, fast), pt(phi, big, slow) end
    if not big then
      no_data(q[1] == "Z" and "Z" or "nu", string.format("%s ∝ rate for Q > Q* (φ %g)", q[2], phi),
              "slope 1", "no Q above 2 Q* with both rates steady")
    elseif p1 and p2 then
      local s, e = rate_slope(p1, p2, q[1])
      row(q[1] == "Z" and "Z" or "nu", string.format("%s ∝ rate for Q > Q* (φ %g, Q %g)", q[2], phi,
                                                     big), "slope 1",
          string.format("d ln %s / d ln rate = %s (rates %g and %g)", q[2], pm(s, e), fast, slow),
          steady_or(judge{ours = s, err = e, paper = 1, allowance = 0.03,
                          why = "15% over two decades, what a log-log figure resolves"}, {p1, p2}),
          string.format("%s, rates %g and %g", a.data, fast, slow))
    end
    p1, p2 = pt(phi, Qs[1], fast), pt(phi, Qs[1], slow)
    if p1 and p2 then
      local s, e = rate_slope(p1, p2, q[1])
      row(q[1] == "Z" and "Z" or "nu", string.format("%s slower than linear in rate for Q < Q* "
                                                     .. "(φ %g, Q %g)", q[2], phi, Qs[1]),
          "slope below 1",
          string.format("d ln %s / d ln rate = %s (rates %g and %g)", q[2], pm(s, e), fast, slow),
          steady_or({s + K * e < 1 - 0.03 and "agree" or s - K * e >= 1 - 0.03 and "disagree"
                       or "inconclusive", "below 1 - 0.03 (the allowance above) by 2σ; at or "
                       .. "above it by 2σ: disagree"}, {p1, p2}),
          string.format("%s, rates %g and %g", a.data, fast, slow))
    end
  end
  local lo, hi = math.huge, 0
  for _, p in ipairs(sel({rate = slow})) do
    local r = p.Z / (2 * p.tau_dur * p.nu_coll)
    if r == r then lo, hi = math.min(lo, r), math.max(hi, r) end
  end
  -- bagnold's tau_dur is the number-weighted mean over contacts begun and
  -- ended in the window, for which <Z> = 2 tau nu is Little's law (cause D):
  -- the row checks the bookkeeping and could not fail as a test of the paper
  row("Z", "⟨Z⟩ = 2 τ_dur ν_coll", "equal", string.format("⟨Z⟩/(2τν) from %.3f to %.3f", lo, hi),
      {"inconclusive", "an identity of the number-weighted mean (Little's law, cause D): within "
                       .. "10% everywhere checks the counting, and could not have failed"}, grid)
  rows[#rows].check = true  -- an identity of the estimator, not a finding
  -- Z / rate independent of the rate above Q*, at several phi (Fig. 12b):
  -- at each phi the largest Q above twice its Q* (B_p^el) with both the
  -- rate judged and the one a decade below, both steady
  local verdicts, parts2, left = {}, {}, {}
  for _, ph in ipairs(phis) do
    local f = fit_at("Bp_el", ph)
    for k = #Qs, 1, -1 do
      local Q = Qs[k]
      local p1, p2 = peek(ph, Q, slow), peek(ph, Q, slow / 10)  -- where both rates are
      if f and Q > 2 * math.abs(f.p.Qstar) and p1 and p2 then
        read_point(p1)
        read_point(p2)
        if unsteady({p1, p2}) then left[#left + 1] = string.format("φ %g Q %g", ph, Q)
        else  -- the largest steady one
          local s, e = rate_slope(p1, p2, "Z")
          local v = judge{ours = s, err = e, paper = 1, allowance = 0.03, why = "as above"}
          verdicts[#verdicts + 1] = v[1]
          parts2[#parts2 + 1] = string.format("φ %g Q %g: %s", ph, Q, pm(s, e))
          break
        end
      end
    end
  end
  local worst = #verdicts < 2 and "inconclusive" or "agree"
  for _, v in ipairs(verdicts) do
    if v == "disagree" then worst = "disagree" elseif v ~= "agree" and worst == "agree" then
      worst = "inconclusive"
    end
  end
  row("Z", "⟨Z⟩/rate independent of the rate for Q > Q* at several φ (Fig. 12b)", "independent",
      #parts2 > 0 and string.format("d ln ⟨Z⟩ / d ln rate, rates %g and %g: %s", slow, slow / 10,
                                    table.concat(parts2, "; "))
                  or (#left > 0 and "no steady φ with a Q above 2 Q* at two rates"
                                    or "no φ with a Q above 2 Q* at two rates"),
      leaving({worst, "slope 1 within 2σ + 0.03 at each φ (the largest Q above 2 Q*(φ) with both "
                      .. "rates steady), at two φ or more" .. (#verdicts == 1 and "; one φ only" or "")},
              left), string.format("%s, rates %g and %g", a.data, slow, slow / 10))
  -- <Z> non-monotonic in Q (Fig. 13b, several phi): at each phi, a Q inside
  -- the range below both ends by 2 sigma, or the smallest at an end
  local inside_n, end_n, zparts, zleft = 0, 0, {}, {}
  for _, ph in ipairs(phis) do
    local z, z_left = steady_only(sel({phi = ph, rate = slow}, "Q"))
    for _, x in ipairs(z_left) do zleft[#zleft + 1] = x end
    if #z >= 3 then
      local imin = 1
      for i, p in ipairs(z) do if p.Z < z[imin].Z then imin = i end end
      local m = z[imin]
      local inside = imin > 1 and imin < #z
      if inside and -z_of(m, z[1], "Z") > K and -z_of(m, z[#z], "Z") > K then
        inside_n = inside_n + 1
      elseif not inside then  -- at an end, and below its neighbour inside by 2 sigma
        local next_in = imin == 1 and z[2] or z[#z - 1]
        if -z_of(m, next_in, "Z") > K then end_n = end_n + 1 end
      end
      zparts[#zparts + 1] = string.format("φ %g: least at Q %g", ph, m.Q)
    end
  end
  row("Z", "⟨Z⟩ non-monotonic in Q at several φ (Fig. 13b)", "a minimum inside the Q range",
      #zparts > 0 and string.format("a minimum inside, below both ends by 2σ, at %d φ; the least "
                                    .. "at an end at %d (%s)", inside_n, end_n,
                                    table.concat(zparts, "; ")) or "no data",
      leaving({inside_n >= 2 and end_n == 0 and "agree" or end_n > inside_n and "disagree"
                 or "inconclusive", "inside and below both ends by 2σ at two φ or more, at an "
                 .. "end (below the next Q by 2σ) at none; at an end at more φ than inside: "
                 .. "disagree"}, zleft), grid)
  -- <Z> -> 0 as the rate -> 0, below Q* and above it: each pair of
  -- neighbouring rungs (the rung above and the rate judged, the rate judged
  -- and a decade below), both steady, <Z> smaller at the slower by 2 sigma
  local falls, against, pairs, regions = 0, {}, 0, {}
  local pairs_list = {}
  for _, ph in ipairs(phis) do
    local f = fit_at("Bp_el", ph)
    for _, Q in ipairs(Qs) do
      for _, rr in ipairs{{fast, slow}, {slow, slow / 10}} do
        local p1, p2 = peek(ph, Q, rr[1]), peek(ph, Q, rr[2])  -- where both rungs are
        if p1 and p2 then
          read_point(p1)
          read_point(p2)
          if not unsteady({p1, p2}) then pairs_list[#pairs_list + 1] = {p1, p2, f} end
        end
      end
    end
  end
  local kz = #pairs_list > 0 and bonferroni_z(#pairs_list, true) or K
  for _, x in ipairs(pairs_list) do
    local p1, p2, f = x[1], x[2], x[3]
    pairs = pairs + 1
    local zz = z_of(p1, p2, "Z")  -- faster minus slower
    if zz > K then
      falls = falls + 1
      if f then regions[p1.Q < math.abs(f.p.Qstar) and "below" or "above"] = true end
    elseif zz < -kz then
      against[#against + 1] = string.format("φ %g Q %g %g→%g", p1.phi, p1.Q, p1.rate, p2.rate)
    end
  end
  row("Z", "⟨Z⟩ → 0 as the rate → 0, below and above Q*", "falls with the rate in every region",
      string.format("smaller at the slower rung by 2σ in %d of %d pairs of rungs%s", falls, pairs,
                    #against > 0 and "; larger beyond " .. string.format("%.2fσ", kz) .. " at "
                      .. table.concat(against, ", ") or ""),
      pairs == 0 and {"inconclusive", "no data"}
        or {#against > 0 and "disagree" or (falls == pairs and regions.below and regions.above)
              and "agree" or "inconclusive",
            string.format("every pair of steady neighbouring rungs (%g/%g, %g/%g) falls by 2σ, "
                          .. "with pairs below and above Q*; one rising beyond %.2fσ (Bonferroni "
                          .. "for %d one-sided tests at 1%%): disagree", fast, slow, slow,
                          slow / 10, kz, pairs)},
      string.format("%s, rates %g, %g, %g", a.data, fast, slow, slow / 10))
  -- Fig. 13b below Q*: <Z>/rate at a decade below the rate judged lies above
  -- its value at the rate judged (<Z> falls slower than the rate): at each
  -- phi with both rungs, the smallest steady Q below Q*/2
  local above_n, flat_n, bparts = 0, 0, {}
  for _, ph in ipairs(phis) do
    local f = fit_at("Bp_el", ph)
    for _, Q in ipairs(Qs) do
      local p1, p2 = peek(ph, Q, slow), peek(ph, Q, slow / 10)  -- where both rates are
      if f and Q < math.abs(f.p.Qstar) / 2 and p1 and p2 then
        read_point(p1)
        read_point(p2)
      end
      if f and Q < math.abs(f.p.Qstar) / 2 and p1 and p2 and not unsteady({p1, p2}) then
        local s, e = rate_slope(p2, p1, "Z")
        if s < 1 - K * e then above_n = above_n + 1
        elseif s > 1 + K * e then flat_n = flat_n + 1 end
        bparts[#bparts + 1] = string.format("φ %g Q %g: slope %s", ph, Q, pm(s, e))
        break
      end
    end
  end
  row("Z", "⟨Z⟩/rate at 1e-6 above 1e-5 for Q < Q*, at several φ (Fig. 13b)", "above",
      #bparts > 0 and "d ln ⟨Z⟩ / d ln rate: " .. table.concat(bparts, "; ") or "no data",
      #bparts == 0 and {"inconclusive", "no φ with a steady Q below Q*/2 at both rates"}
        or {above_n >= 2 and flat_n == 0 and "agree" or flat_n > 0 and "disagree" or "inconclusive",
            "the slope below 1 by 2σ (⟨Z⟩/rate larger at the slower rate) at two φ or more, "
            .. "the smallest steady Q below Q*/2 at each; above 1 by 2σ anywhere: disagree"},
      string.format("%s, rates %g and %g", a.data, slow, slow / 10))
end

-- the constitutive fits at one Q (phi_J and mu_J fixed), each made once:
-- ok, the fit (or why not), and the points at the rate judged
local constitutive = {}
local function constitutive_at(Q)
  if not constitutive[Q] then
    local pts = sel({Q = Q, rate = slow}, "I")
    local ok, fit = pcall(analysis.constitutive, pts, {phiJ = analysis.phiJ, muJ = analysis.muJ})
    constitutive[Q] = {ok, fit, pts}
  end
  return table.unpack(constitutive[Q])
end

-- a_eff is the slope of ln(phi_J - phi) in ln I as I -> 0 (Fig. 14b): the
-- fit over the smallest-I window, the A_WINDOW points of least I at that Q
-- (as beta_eff takes the largest phi), not over the whole range, where
-- the form misfits (chi2/dof 21-31 on the paper-rates grid)
local A_WINDOW = 5
local windowed = {}
local function constitutive_small(Q)
  if not windowed[Q] then
    local all = sel({Q = Q, rate = slow}, "I")
    local pts = {}
    for k = 1, math.min(A_WINDOW, #all) do pts[k] = all[k] end
    local ok, fit = pcall(analysis.constitutive, pts, {phiJ = analysis.phiJ, muJ = analysis.muJ})
    if ok and #pts < A_WINDOW then ok, fit = false, "fewer than " .. A_WINDOW .. " points" end
    windowed[Q] = {ok, fit, pts}
  end
  return table.unpack(windowed[Q])
end

-- the constitutive exponents; a_eff's resolution is half its distance
-- from 1 (the claim is that a_eff is not 1: a 2 sigma wider cannot say)
for _, c in ipairs{{Qs[1], "a", 0.6}, {Qs[#Qs], "a", 1.5}, {Qs[1], "b", 0.46, 0.02}} do
  local okc, fit, pts
  if c[2] == "a" then okc, fit, pts = constitutive_small(c[1])
  else okc, fit, pts = constitutive_at(c[1]) end
  if okc then
    local f = c[2] == "a" and fit.phi or fit.mu
    local v = judge{ours = f.p[c[2]], err = f.err[c[2]], paper = c[3], paper_err = c[4],
                    allowance = c[4] and 0 or 0.05 * c[3],
                    why = "the paper's 2 digits, read off its figure",
                    resolution = c[2] == "a" and math.abs(c[3] - 1) / 2 or nil}
    row("I", string.format("%s_eff at Q = %g", c[2], c[1]),
        c[4] and pm(c[3], c[4]) or string.format("≈ %.2g", c[3]), pm(f.p[c[2]], f.err[c[2]]),
        steady_or(v, pts), grid .. " (φ_J = 0.84335 and μ_J = 0.093 fixed; error scaled by "
                                   .. "sqrt(χ²/dof)"
                                   .. (c[2] == "a" and string.format("; the %d points of least I; "
                                       .. "resolution %g, half of |a - 1|)", A_WINDOW,
                                       math.abs(c[3] - 1) / 2) or "; over every I)"))
  else
    no_data("I", string.format("%s_eff at Q = %g", c[2], c[1]),
            c[4] and pm(c[3], c[4]) or string.format("≈ %.2g", c[3]),
            string.format("no constitutive fit (%d points at Q %g): %s", #pts, c[1], tostring(fit)))
  end
end

-- Fig. 14a: straight lines fit phi(I) over the wide range of I, but miss
-- near I -> 0; the paper's evidence is Fig. 14b, whose slopes at small I
-- (a_eff) are not 1. The row judges that: agree when a_eff at the
-- smallest and the largest Q are each away from 1 by more than 2 sigma;
-- disagree when one is within 2 sigma of 1 and further than 2 sigma from
-- the paper's (0.6, 1.5); inconclusive when 2 sigma spans both. The lines'
-- rms residuals are given beside it (the paper gives no measure of "well").
do
  local parts, aeff = {}, {}
  for k, Q in ipairs(Qs) do
    local pts = sel({Q = Q, rate = slow}, "I")
    if #pts >= 4 then
      local line = analysis.linear_phi(pts)
      parts[#parts + 1] = string.format("Q %g: %.1f%%", Q,
                                        100 * line.rms / math.abs(pts[#pts].phi - pts[1].phi))
      if k == 1 or k == #Qs then
        local okc, fit, used = constitutive_small(Q)
        if okc then
          aeff[#aeff + 1] = {Q = Q, v = fit.phi.p.a, e = fit.phi.err.a, pts = used}
        end
      end
    end
  end
  local claim = "straight lines fit φ(I), but miss as I → 0: φ_J - φ ∝ I^{a_eff}, a_eff ≠ 1 (Fig. 14)"
  if #aeff == 2 then
    local text, off, at_one, used = {}, true, {}, {}
    for i, x in ipairs(aeff) do
      text[#text + 1] = string.format("a_eff %s at Q %g", pm(x.v, x.e), x.Q)
      off = off and math.abs(x.v - 1) > K * x.e
      if math.abs(x.v - 1) <= K * x.e and math.abs(x.v - ({0.6, 1.5})[i]) > K * x.e then
        at_one[#at_one + 1] = string.format("Q %g", x.Q)
      end
      for _, p in ipairs(x.pts) do used[#used + 1] = p end
    end
    local words = "a_eff away from 1 by 2σ at both ends of Q (errors scaled by sqrt(χ²/dof)); "
                  .. "within 2σ of 1 and not of the paper's: disagree"
    local v = off and {"agree", words} or #at_one > 0
              and {"disagree", words .. ": at " .. table.concat(at_one, ", ")}
              or {"inconclusive", words .. "; 2σ spans both 1 and the paper's value"}
    row("I", claim, "linear over a wide range of I; a_eff 0.6 and 1.5",
        table.concat(text, ", ") .. "; the lines' rms residual over the φ span: "
          .. table.concat(parts, ", "), steady_or(v, used), grid)
  else
    no_data("I", claim, "a_eff 0.6 and 1.5", "no constitutive fit at the smallest and largest Q")
  end
  -- Fig. 14b: at fixed phi, I of all Q closing in as phi -> phi_J is the
  -- phi(I) curves approaching one as I -> 0
  common_curve("I", "I", "I", "φ(I) of all Q approaches a common curve as I → 0 (Fig. 14b)")
end

-- the appendix
local anisotropy_worst  -- the point with the largest (sigma_dev - sigma)/sigma, for cause F
do
  local list = {}
  local small, small_left = steady_only(sel({phi = phis[1], rate = slow}, "Q"))
  for _, p in ipairs(small) do
    if p.Q <= 10 then
      local r, e = ratio(p.dp, p.err.dp, p.Bp, p.err.Bp)
      list[#list + 1] = {v = r, e = e, where = string.format("Q %g", p.Q)}
    end
  end
  row("dp", string.format("δp/p at small φ (%g) for Q ≤ 10", phis[1]), "5% to 12%",
      span_text(list, 100, 1), leaving(judge_range(list, 0.05, 0.12, 0, nil), small_left), grid)
  -- (sigma_dev - sigma)/sigma = sqrt(x^2 + 1) - 1 with x = dp/sigma (the
  -- Appendix's identity): its error propagated from x's (dp's and sigma's)
  local aniso, kept, left = {}, steady_only(sel({rate = slow}))
  for _, p in ipairs(kept) do
    local x = p.dp / p.Bs
    local e = p.dp == 0 and 0 or math.abs(x) / math.sqrt(x * x + 1)
              * math.abs(x) * math.sqrt((p.err.dp / p.dp) ^ 2 + (p.err.Bs / p.Bs) ^ 2)
    aniso[#aniso + 1] = {v = math.abs((p.sigma_dev - p.Bs) / p.Bs), e = e, p = p,
                         where = string.format("φ %g Q %g", p.phi, p.Q)}
  end
  table.sort(aniso, function(u, w) return u.v > w.v end)
  anisotropy_worst = aniso[1] and aniso[1].p
  row("dp", "(σ_dev - σ)/σ at most about 2%", "≤ ~2%",
      aniso[1] and string.format("largest %.2f%% ± %.2g%% (%s) of %d steady points",
                                 100 * aniso[1].v, 100 * aniso[1].e, aniso[1].where, #aniso)
               or "no data",
      leaving(judge_range(aniso, 0, 0.02, 0.01, "'about 2%' read to its first digit"), left), grid)
  -- δp's parts (measured by runs from 2026-12-20 on; NaN before)
  local parted = {}
  for _, p in ipairs((steady_only(sel({rate = slow})))) do
    if p.dp_dis == p.dp_dis and math.abs(p.dp) > K * p.err.dp then parted[#parted + 1] = p end
  end
  local claim = "the dissipative part of δp is always negligible"
  if #parted > 0 then
    local items, largest, at = {}, 0, ""
    for _, p in ipairs(parted) do
      local share = math.abs(p.dp_dis / p.dp)
      if share > largest then largest, at = share, string.format("φ %g, Q %g", p.phi, p.Q) end
      items[#items + 1] = {part = p.dp_dis, err = p.err.dp_dis, whole = p.dp,
                           where = string.format("φ %g Q %g", p.phi, p.Q)}
    end
    row("dp", claim, "negligible",
        string.format("|δp^dis/δp| at most %.1f%% (%s), over %d steady points where δp ≠ 0 by 2σ",
                      100 * largest, at, #parted),
        negligible(items, "each |δp^dis| under 5% of |δp| ('negligible' read as under 5%)"), grid)
  else
    no_data("dp", claim, "negligible", "δp's parts are measured by runs from 2026-12-20 on")
  end
  local list = {}
  for _, p in ipairs(parted) do
    if math.abs(p.phi - phis[1]) < 1e-9 and p.Q <= 10 then
      local r, e = ratio(p.dp_el, p.err.dp_el, p.dp_kin, p.err.dp_kin)
      list[#list + 1] = {v = r, e = e, where = string.format("Q %g", p.Q)}
    end
  end
  claim = string.format("the elastic part of δp about twice the kinetic at low φ (%g, Q ≤ 10)",
                        phis[1])
  for _, p in ipairs(parted) do if math.abs(p.phi - phis[1]) < 1e-9 and p.Q <= 10 then read_point(p) end end
  if #list > 0 then
    local text = {}
    for _, x in ipairs(list) do text[#text + 1] = string.format("%s at %s", pm(x.v, x.e), x.where) end
    row("dp", claim, "δp^el/δp^kin ≈ 2", "δp^el/δp^kin " .. table.concat(text, "; "),
        judge_range(list, 1.5, 2.5, 0, nil), grid .. " ('roughly twice' read as 1.5 to 2.5)")
  else
    no_data("dp", claim, "δp^el/δp^kin ≈ 2", "δp's parts are measured by runs from 2026-12-20 on")
  end
end

-- Claims with no row before issue 37 (§2), each by the rules above.
do
  -- Q* increases with phi (Sec. III): each step of phi between crossover fits
  local list, ups, downs, text = fits.Bp_el, 0, {}, {}
  local steps = math.max(#list - 1, 0)
  local kq = steps > 0 and bonferroni_z(steps, true) or K
  for k = 2, #list do
    local f0, f1 = list[k - 1], list[k]
    local d = math.abs(f1.p.Qstar) - math.abs(f0.p.Qstar)
    local e = math.sqrt(f1.err.Qstar ^ 2 + f0.err.Qstar ^ 2)
    if d > K * e then ups = ups + 1 elseif d < -kq * e then downs[#downs + 1] = f1.phi end
    text[#text + 1] = string.format("φ %g→%g: %+.3g ± %.2g", f0.phi, f1.phi, d, e)
  end
  read_fits(list)
  row("Qstar", "Q* increases with φ at each step of φ", "increases",
      steps > 0 and table.concat(text, "; ") or "fewer than two φ with a crossover fit",
      steps == 0 and {"inconclusive", "no data"}
        or {#downs > 0 and "disagree" or ups == steps and "agree" or "inconclusive",
            string.format("each step up by 2σ; one down beyond %.2fσ (Bonferroni for %d "
                          .. "one-sided tests): disagree", kq, steps)}, grid .. beyond_text)
end
-- at large Q, mu decreases as phi decreases (Fig. 9): its slope in phi
-- above zero by 2 sigma at the largest Q
sign_at_each_Q("mu", string.format("at large Q (%g), μ decreases as φ decreases (Fig. 9)", Qs[#Qs]),
               "decreases", 1, function(p) return p.mu, p.err.mu end,
               function(Q) return Q == Qs[#Qs] end)
-- Fig. 4: the kinetic fraction of p is largest at the smallest phi and
-- drops as phi rises, at each Q
sign_at_each_Q("kin", "B_p^kin/B_p falls as φ rises at every Q (Fig. 4)", "falls", -1,
               function(p) return ratio(p.Bp_kin, p.err.Bp_kin, p.Bp, p.err.Bp) end)
-- the appendix: delta p / p's order in phi (the curves fall as phi rises,
-- Fig. 16), at Q <= 10 where it is not small
sign_at_each_Q("dp", "δp/p falls as φ rises at each Q ≤ 10 (Fig. 16)", "falls", -1,
               function(p) return ratio(p.dp, p.err.dp, p.Bp, p.err.Bp) end,
               function(Q) return Q <= 10 end)
-- ... and the kinetic part's share of delta p rises as phi falls
sign_at_each_Q("dp", "the kinetic part's share of δp rises as φ falls, at Q ≤ 10", "rises as φ falls", -1,
               function(p) return ratio(p.dp_kin, p.err.dp_kin, p.dp, p.err.dp) end,
               function(Q) return Q <= 10 end)
do  -- delta p / p "very small at high Q", at every phi: under 1% at the
  -- largest Q ("very small" beside the 5-12% at small Q), by Bonferroni's z
  local items, left = {}, {}
  local kept, l = steady_only(sel({Q = Qs[#Qs], rate = slow}, "phi"))
  for _, x in ipairs(l) do left[#left + 1] = x end
  for _, p in ipairs(kept) do
    local r, e = ratio(p.dp, p.err.dp, p.Bp, p.err.Bp)
    items[#items + 1] = {v = math.abs(r), e = e, where = string.format("φ %g", p.phi)}
  end
  local kd = #items > 0 and bonferroni_z(#items, true) or K
  local over, loose, largest = {}, 0, 0
  for _, x in ipairs(items) do
    largest = math.max(largest, x.v)
    if x.v - kd * x.e > 0.01 then over[#over + 1] = x.where
    elseif x.v + K * x.e > 0.01 then loose = loose + 1 end
  end
  row("dp", string.format("δp/p very small at high Q (Q %g), at every φ", Qs[#Qs]), "very small",
      #items > 0 and string.format("largest |δp/p| %.2f%% over %d φ", 100 * largest, #items) or "no data",
      #items == 0 and {"inconclusive", "no data"}
        or leaving({#over > 0 and "disagree" or loose == 0 and "agree" or "inconclusive",
                    string.format("under 1%% ('very small' beside the 5-12%% at small Q) by 2σ at "
                                  .. "every φ; above it beyond %.2fσ anywhere: disagree%s", kd,
                                  #over > 0 and "; above at " .. table.concat(over, ", ") or "")},
                   left), grid)
end
do  -- (sigma_dev - sigma)/sigma largest at the smallest phi and Q <= 1: the
  -- largest there, or one elsewhere above the region's largest by 2 sigma
  -- (disagree); the error by the Appendix's identity, as the row above
  local kept = steady_only(sel({rate = slow}))
  local best, best_in
  local function inside(p) return math.abs(p.phi - phis[1]) < 1e-9 and p.Q <= 2 end
  for _, p in ipairs(kept) do
    local x = p.dp / p.Bs
    local v = math.abs((p.sigma_dev - p.Bs) / p.Bs)
    local e = p.dp == 0 and 0 or math.abs(x) / math.sqrt(x * x + 1)
              * math.abs(x) * math.sqrt((p.err.dp / p.dp) ^ 2 + (p.err.Bs / p.Bs) ^ 2)
    if v == v then
      if not best or v > best.v then best = {v = v, e = e, p = p} end
      if inside(p) and (not best_in or v > best_in.v) then best_in = {v = v, e = e, p = p} end
    end
  end
  local verdict = "inconclusive"
  if best and inside(best.p) then verdict = "agree"
  elseif best and best_in and best.v - best_in.v > K * math.sqrt(best.e ^ 2 + best_in.e ^ 2) then
    verdict = "disagree"
  end
  row("dp", string.format("(σ_dev - σ)/σ largest at the smallest φ (%g), Q ≲ 1", phis[1]),
      "φ 0.60, Q ≲ 1",
      best and string.format("largest %.2f%% ± %.2g%% at φ %g, Q %g", 100 * best.v, 100 * best.e,
                             best.p.phi, best.p.Q) or "no data",
      best and {verdict, "the largest over the steady points at the smallest φ and Q ≤ 2 ('≲ 1' "
                         .. "to the next Q of the grid); one elsewhere above the largest there "
                         .. "by 2σ: disagree"} or {"inconclusive", "no data"}, grid)
end
do  -- P(theta) similar at other phi (Fig. 10): at every phi, |cos| at the
  -- largest Q and peaks at +-90 at the smallest, where both are steady
  local tag = a.tag ~= "none" and a.tag or nil
  local good, bad, parts = 0, {}, {}
  for _, phi in ipairs(phis) do
    local hi_p, lo_p = pt(phi, Qs[#Qs]), pt(phi, Qs[1])
    local c1, h1 = analysis.theta(runs, {phi = phi, Q = Qs[#Qs], rate = slow, tag = tag})
    local c2, h2 = analysis.theta(runs, {phi = phi, Q = Qs[1], rate = slow, tag = tag})
    if c1 and c2 and hi_p and lo_p and not unsteady({hi_p, lo_p}) then
      local _, rel = analysis.abs_cos(c1, h1)
      local best = 1
      for i = 1, #h2 do if h2[i] > h2[best] then best = i end end
      local folded = math.abs(((c2[best] + 90) % 180) - 90)
      local ok_here = rel < 0.1 and folded > 70
      if ok_here then good = good + 1 else bad[#bad + 1] = string.format("φ %g", phi) end
      parts[#parts + 1] = string.format("φ %g: %.1f%%, %g°", phi, 100 * rel, c2[best])
    end
  end
  row("theta", "P(θ) similar at other φ: |cos θ| at the largest Q, peaks at ±90° at the smallest",
      "similar", #parts > 0 and "the |cos| fit's rms residual, the smallest Q's largest bin: "
                              .. table.concat(parts, "; ") or "no data",
      #parts == 0 and {"inconclusive", "no φ with both steady and histograms"}
        or {#bad > 0 and "disagree" or good >= 2 and "agree" or "inconclusive",
            "both rules of the φ 0.78 rows (residual under 10%, the largest bin within 20° of "
              .. "±90°) at every φ with both steady, two φ or more"
              .. (#bad > 0 and "; not at " .. table.concat(bad, ", ") or "")}, grid)
end
do  -- collisions binary above Q*, clusters below it, growing with phi
  -- (Sec. V): the share of the touching disks in clusters of three or more,
  -- f3 / (1 - cl1), at each phi's largest Q above 2 Q* and smallest Q below Q*/3
  local function share(p)
    local touching = 1 - p.cl1
    if not (touching > 0) then return 0 / 0, 0 / 0 end
    return p.f3 / touching, math.sqrt(p.err.f3 ^ 2 + (p.f3 / touching * p.err.cl1) ^ 2) / touching
  end
  local above, below, texts = {}, {}, {}
  for _, phi in ipairs(phis) do
    local f = fit_at("Bp_el", phi)
    if f then
      local Qs_here = (steady_only(sel({phi = phi, rate = slow}, "Q")))
      local hi, lo
      for _, p in ipairs(Qs_here) do
        if p.Q > 2 * math.abs(f.p.Qstar) then hi = p end
        if not lo and p.Q < math.abs(f.p.Qstar) / 3 then lo = p end
      end
      if hi then local v, e = share(hi); if v == v then above[#above + 1] = {v = v, e = e, p = hi} end end
      if lo then local v, e = share(lo); if v == v then below[#below + 1] = {v = v, e = e, p = lo} end end
      texts[#texts + 1] = string.format("φ %g: %s above (Q %s), %s below (Q %s)", phi,
                                        hi and string.format("%.1f%%", 100 * share(hi)) or "-",
                                        hi and hi.Q or "-",
                                        lo and string.format("%.1f%%", 100 * share(lo)) or "-",
                                        lo and lo.Q or "-")
    end
  end
  local binary, multi = 0, 0
  for _, x in ipairs(above) do if x.v + K * x.e < 0.1 then binary = binary + 1 end end
  local n_multi, fewer = 0, 0
  for _, x in ipairs(below) do
    for _, y in ipairs(above) do
      if y.p.phi == x.p.phi then
        n_multi = n_multi + 1
        local z = (x.v - y.v) / math.sqrt(x.e ^ 2 + y.e ^ 2)
        if z > K then multi = multi + 1 elseif z < -K then fewer = fewer + 1 end
      end
    end
  end
  local data_text = "the share of touching disks in clusters of three or more, f3/(1 - cl1): "
                    .. (#texts > 0 and table.concat(texts, "; ") or "no crossover fits")
  row("cl", "collisions binary for Q > Q*: few touching disks in clusters of three or more",
      "essentially all binary", data_text,
      #above == 0 and {"inconclusive", "no data"}
        or {binary == #above and "agree" or "inconclusive",
            "under 10% by 2σ at every φ's largest steady Q above 2 Q* ('essentially all' read "
            .. "as nine in ten); the paper gives no number to disagree with"}, grid)
  row("cl", "multi-particle clusters below Q*: more than above it", "many collisions multi-particle",
      string.format("below Q*/3 above the share above 2 Q* by 2σ at %d of %d φ", multi, n_multi),
      n_multi == 0 and {"inconclusive", "no data"}
        or {fewer > 0 and "disagree" or multi == n_multi and "agree" or "inconclusive",
            "larger by 2σ at every φ with both; smaller by 2σ at any: disagree"}, grid)
  local s, e, n = slope_in_phi((function()
    local l = {}
    for _, x in ipairs(below) do l[#l + 1] = x.p end
    return l
  end)(), share)
  row("cl", "the clusters below Q* grow as φ increases", "grows with φ",
      s == s and string.format("the share's slope in φ %s over %d φ", pm(s, e), n) or "no data",
      s == s and {s > K * e and "agree" or s < -K * e and "disagree" or "inconclusive",
                  "the slope above zero by 2σ; below zero by 2σ: disagree"}
             or {"inconclusive", "fewer than three φ below Q*/3"}, grid)
end
do  -- mu of each Q joins the smallest Q's curve near jamming and peels off
  -- below it at phi*(Q), I*(Q) (Figs. 9, 15: I* falls as Q rises). Compared
  -- at the same phi, point by point, so that no curve is interpolated:
  -- from the largest phi down, a Q has joined while its mu is within 2 sigma
  -- of the smallest Q's, and peels off at the first phi where it is below
  -- by 2 sigma; I* is its I there.
  local stars, text, never = {}, {}, {}
  for k = 2, #Qs do
    local joined, star = false, nil
    for j = #phis, 1, -1 do
      local p, b0 = pt(phis[j], Qs[k]), pt(phis[j], Qs[1])
      if p and b0 and not unsteady({p, b0}) then
        local z = z_of(p, b0, "mu")
        if z < -K then
          if joined then star = p end
          break
        end
        joined = true
      end
    end
    if star then
      stars[#stars + 1] = {Q = Qs[k], I = star.I, phi = star.phi}
      text[#text + 1] = string.format("Q %g: φ* %g, I* %.2g", Qs[k], star.phi, star.I)
    elseif not joined then never[#never + 1] = string.format("%g", Qs[k]) end
  end
  local falls, rises = 0, {}
  for k = 2, #stars do
    if stars[k].I < stars[k - 1].I then falls = falls + 1
    elseif stars[k].I > stars[k - 1].I then rises[#rises + 1] = string.format("Q %g", stars[k].Q) end
  end
  row("I", "μ of each Q follows a common curve near jamming and peels off at an I*(Q) that "
           .. "falls as Q rises (Figs. 9, 15)", "I* falls as Q rises",
      (#stars > 0 and "where μ first lies below the smallest Q's by 2σ, from the largest φ down: "
                      .. table.concat(text, ", ") or "no Q joins and then leaves")
        .. (#never > 0 and "; below it already at the largest φ: Q " .. table.concat(never, ", ") or ""),
      #stars < 3 and {"inconclusive", "fewer than three Q with an I*"}
        or {#rises == 0 and falls >= 1 and "agree" or #rises > falls and "disagree" or "inconclusive",
            "I* at no larger Q above the one before (the grid's φ, so equal steps are ties); "
              .. "more rises than falls: disagree"
              .. (#rises > 0 and "; rises at " .. table.concat(rises, ", ") or "")}, grid)
end

-- The hard-core limit. The paper's claim is that its 1e-5 results do not
-- move at 1e-6 (it shows both at phi = 0.60 and 0.835, Figs. 1-4, and says
-- rates down to 1e-6 are hard-core): those rows are claims, at every phi
-- and Q with both rungs (0.78 too). The rung above against the rate judged
-- (1e-4 against 1e-5) is no claim of the paper but the premise of
-- comparing with it at our rate: a check of the campaign, kept apart from
-- the tally, at a small, a middle and the largest Q. protocol.hardcore's
-- rule is the judge (both rungs steady, |z| <= 2 in B_p and B_sigma), and
-- two things it only warns about make a row inconclusive: a hidden drift,
-- the last three rungs each within 2 sigma of the next yet together a
-- slope in ln(rate) beyond 2 sigma (near phi_J the soft-core side of
-- Bagnold scaling; a first step beyond its errors is a ladder still
-- converging, and the rows' own z judges its last step), and a combined
-- error above 10% of the value, too wide to see a soft-core gap of that size.
-- Each row makes two tests (B_p, B_sigma) and a family of rows (the
-- claims, the checks) some 40 or more: each |z| is judged against
-- Bonferroni's bound for the family's tests together at 1% (|z| <= 2 in
-- each would fail about two rows by chance), k.
local function hardcore_row(phi, Q, r1, r2, check, k)
  local p1, p2 = pt(phi, Q, r1), pt(phi, Q, r2)
  if not (p1 and p2) then return end
  local ladder = sel({phi = phi, Q = Q}, "rate")  -- slowest first
  local above = {}
  for _, p in ipairs(ladder) do if p.rate >= r2 * (1 - 1e-9) then above[#above + 1] = p end end
  local parts, verdict, why = {}, "agree", {}
  for _, q in ipairs{"Bp", "Bs"} do
    local sigma = math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2)
    local z = z_of(p1, p2, q)
    parts[#parts + 1] = string.format("%s %.4g / %.4g (z = %+.1f)", q, p1[q], p2[q], z)
    if math.abs(z) > k then verdict = "disagree" end
    if verdict ~= "disagree" and K * sigma > 0.1 * math.abs(p2[q]) then
      need_precision(K * sigma / (0.1 * math.abs(p2[q])))
      verdict, why[#why + 1] = "inconclusive", q .. "'s 2σ above 10%"
    end
    if verdict ~= "disagree" and #above >= 3 then
      local xs, ys, es = {}, {}, {}
      for r = 1, 3 do
        xs[r], ys[r], es[r] = math.log(above[r].rate), above[r][q], above[r].err[q]
      end
      local s, e = slope(xs, ys, es)
      local hidden = math.abs(z_of(above[1], above[2], q)) <= K
                     and math.abs(z_of(above[2], above[3], q)) <= K
      if hidden and math.abs(s) > K * e then
        verdict = "inconclusive"
        why[#why + 1] = string.format("%s drifts over rates %g, %g, %g (%.4g, %.4g, %.4g: slope "
                                      .. "in ln rate %s)", q, above[3].rate, above[2].rate,
                                      above[1].rate, ys[3], ys[2], ys[1], pm(s, e, 2))
      end
    end
  end
  local bad = unsteady({p1, p2})
  if bad then verdict, why[#why + 1] = "inconclusive", "not steady: " .. table.concat(bad, ", ") end
  row("hardcore", string.format("hard-core limit at φ %g, Q = %g: rates %g and %g agree", phi, Q,
                                r1, r2), check and "(a premise, not a claim)" or "agree",
      table.concat(parts, ", "),
      {verdict, string.format("both steady, |z| ≤ %.2f (Bonferroni for the %s' tests at 1%%); "
                              .. "no hidden drift over three rungs by 2σ; 2σ ≤ 10%%",
                              k, check and "checks" or "rows")
                .. (#why > 0 and ("; " .. table.concat(why, "; ")) or "")}, a.data)
  if check then rows[#rows].check = true end
end
do
  local claimed, checked = {}, {}
  for _, phi in ipairs(phis) do
    for _, Q in ipairs(Qs) do
      if pt(phi, Q, slow) and pt(phi, Q, slow / 10) then claimed[#claimed + 1] = {phi, Q} end
    end
    for _, Q in ipairs{Qs[1], 50, Qs[#Qs]} do
      if pt(phi, Q, fast) and pt(phi, Q, slow) then checked[#checked + 1] = {phi, Q} end
    end
  end
  reading.fresh()  -- the scan above read every point: no row's reading
  local k1 = #claimed > 0 and bonferroni_z(2 * #claimed) or K
  local k2 = #checked > 0 and bonferroni_z(2 * #checked) or K
  for _, c in ipairs(claimed) do hardcore_row(c[1], c[2], slow, slow / 10, false, k1) end
  for _, c in ipairs(checked) do hardcore_row(c[1], c[2], fast, slow, true, k2) end
end
local base_tag = a.tag ~= "none" and "grid-1e-4" or nil  -- the grid the Delta t check sits beside
local function old(phi, Q, rate, tag)
  return sel({phi = phi, Q = Q, rate = rate, tag = tag or base_tag})[1]
end
-- Delta t against Delta t / 2: a check row, each of 4 quantities within
-- Bonferroni's bound for 4 tests
local function dt_row(p1, p2, claim, data)
  local parts, good = {}, true
  for _, q in ipairs{"Bp", "Bs", "Z", "tau_dur"} do
    local z = (p1[q] - p2[q]) / math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2)
    good = good and math.abs(z) <= bonferroni_z(4)
    parts[#parts + 1] = string.format("%s z = %+.1f", q, z)
  end
  row("dt", claim, "agree", table.concat(parts, ", "),
      steady_or({good and "agree" or "disagree", bonferroni_words(4) .. ", in each of 4 quantities"},
                {p1, p2}), data)
  rows[#rows].check = true
end
for _, Q in ipairs{1, 50} do
  local phi = analysis.nearest(phis, 0.78)
  local p2 = sel({phi = phi, Q = Q, rate = 1e-4, tag = "dthalf"})[1]
  local p1 = old(phi, Q, 1e-4)
  if p1 and p2 then
    dt_row(p1, p2, string.format("Δt and Δt/2 agree (φ %g, Q %g, dt %g and %g)", phi, Q, p1.dt,
                                 p2.dt), a.data .. ", tag dthalf, rate 1e-4")
  end
end

-- Delta t against Delta t / 2 at the rate judged (issue 37 §5): the grid's
-- accurate step against chains of their own at half of it (tag <tag>-dthalf)
for _, Q in ipairs{50, 500} do
  local phi = analysis.nearest(phis, 0.78)
  local p1 = pt(phi, Q, slow)
  local p2
  for _, p in ipairs(points) do
    if p.tag == a.tag .. "-dthalf" and p.phi == phi and p.Q == Q
       and math.abs(p.rate - slow) <= 1e-9 * slow then
      p2 = p
    end
  end
  if p1 and p2 then
    dt_row(p1, p2, string.format("Δt and Δt/2 agree at the rate judged (φ %g, Q %g, dt %.3g and "
                                 .. "%.3g)", phi, Q, p1.dt, p2.dt),
           string.format("%s, tag %s-dthalf, rate %g", a.data, a.tag, slow))
  end
end

-- no finite-size effect at N = 1024: the part=finite points at N = 4096
-- (tag N4096, the 1e-4 grid's protocol) against the grid's N = 1024
do
  local parts, worst, n, loose, zs = {}, "agree", 0, false, {}
  for _, phi in ipairs{0.78, 0.80} do
    for _, Q in ipairs{1, 50} do
      local big, small = old(phi, Q, 1e-4, "N4096"), old(phi, Q, 1e-4)
      if big and small then
        n = n + 1
        for _, q in ipairs{"Bp", "Bs"} do
          local sigma = math.sqrt(big.err[q] ^ 2 + small.err[q] ^ 2)
          local z = (big[q] - small[q]) / sigma
          parts[#parts + 1] = string.format("φ %g Q %g %s z = %+.1f", phi, Q, q, z)
          zs[#zs + 1] = z
          if K * sigma > 0.1 * math.abs(small[q]) then loose = true end
        end
      end
    end
  end
  for _, z in ipairs(zs) do if math.abs(z) > bonferroni_z(#zs) then worst = "disagree" end end
  if worst == "agree" and loose then worst = "inconclusive" end
  row("N", "no finite-size effect at N = 1024", "N = 1024 suffices away from φ_J",
      n > 0 and table.concat(parts, "; ") or "no N = 4096 data (scripts/paper.lua part=finite)",
      n == 0 and {"inconclusive", "no data"}
        or {worst, bonferroni_words(#zs) .. ", in each; 2σ ≤ 10%"},
      a.data .. ", tag N4096 against N = 1024, rate 1e-4")
end

-- the older grid's evidence for causes A and C (1e-3, 4e-4, 1e-4: the
-- untagged runs of part=reduced, tagged grid-1e-4 here), and its
-- supplements at phi 0.78, Q = 500 (tag long) and near jamming (tag slow)
local old_rates = {1e-4, 4e-4, 1e-3}
do  -- cause C: how the kinetic fraction and mu at phi_top move with the rate
  local parts = {}
  for _, Q in ipairs{Qs[1], Qs[#Qs]} do
    local f, m = {}, {}
    for k = #old_rates, 1, -1 do
      local p = old(0.83, Q, old_rates[k])
      if p then
        f[#f + 1] = string.format("%.2f%%", 100 * p.Bp_kin / p.Bp)
        m[#m + 1] = string.format("%.3f", p.mu)
      end
    end
    if #f > 0 then
      parts[#parts + 1] = string.format("at Q = %g, B_p^kin/B_p %s and μ %s", Q,
                                        table.concat(f, " → "), table.concat(m, " → "))
    end
  end
  if #parts > 0 then
    cause("C").text = cause("C").text .. " The kinetic fraction and μ at φ 0.83 still move "
          .. "with the rate, from " .. fmt_rates(old_rates) .. ": " .. table.concat(parts, "; ")
          .. ": neither had reached its hard-core value at 1e-4."
  end
end
do
  local phi, Q = 0.78, 500
  local m4, l4 = old(phi, Q, 4e-4), old(phi, Q, 4e-4, "long")
  local m1, l1 = old(phi, Q, 1e-4), old(phi, Q, 1e-4, "long")
  if m4 and l4 and m1 and l1 then
    local z = (l4.Bp - l1.Bp) / math.sqrt(l4.err.Bp ^ 2 + l1.err.Bp ^ 2)
    local text = string.format(" The supplement (tag long, %d runs) sheared φ = %g, Q = %g "
      .. "for 16 strain at 4e-4 and at 1e-4, four times the 1e-4 grid's: B_p went from %s "
      .. "(grid) to %s at 4e-4 and from %s to %s at 1e-4, so the grid's runs had not "
      .. "relaxed; yet the two rates still disagree (z = %+.1f), B_p rising as the rate falls",
      l1.runs, phi, Q, pm(m4.Bp, m4.err.Bp, 4), pm(l4.Bp, l4.err.Bp, 4),
      pm(m1.Bp, m1.err.Bp, 4), pm(l1.Bp, l1.err.Bp, 4), z)
    local l3 = old(phi, Q, 3e-5, "long")
    if l3 then
      local z3 = (l1.Bp - l3.Bp) / math.sqrt(l1.err.Bp ^ 2 + l3.err.Bp ^ 2)
      text = text .. string.format("; taken on to 3e-5 (8 strain, %d runs), B_p is %s "
        .. "(z = %+.1f against 1e-4)", l3.runs, pm(l3.Bp, l3.err.Bp, 4), z3)
    end
    cause("A").text = cause("A").text .. text .. ". At Q = 500 run length is not the only "
      .. "cause: the rate 4e-4 is not in the hard-core limit there, even at φ = 0.78."
  end
  local agree, total = 0, 0
  for _, ph in ipairs{0.80, 0.82, 0.83} do
    for _, q in ipairs{0.1, 50} do
      local p1, p2 = old(ph, q, 1e-4, "slow"), old(ph, q, 3e-5, "slow")
      if p1 and p2 then
        total = total + 1
        local ok2 = true
        for _, x in ipairs{"Bp", "Bs"} do
          ok2 = ok2 and math.abs(p1[x] - p2[x]) <= K * math.sqrt(p1.err[x] ^ 2 + p2.err[x] ^ 2)
        end
        agree = agree + (ok2 and 1 or 0)
      end
    end
  end
  if total > 0 then
    cause("C").text = cause("C").text .. string.format(" The supplement (tag slow) took the "
      .. "ladder on to 3e-5 at φ ≥ 0.80, for Q = 0.1 and 50: there 1e-4 and 3e-5 agree within "
      .. "2σ in B_p and B_σ at %d of %d points.", agree, total)
  end
end

-- D: what tau_dur counts, from scripts/durations.lua (data/experiments):
-- each contact followed step by step at phi 0.78, rate 1e-4
do
  local function table_of(file)
    local f = io.open(file)
    if not f then return nil end
    local t = {header = {}}
    for line in f:lines() do
      if line:sub(1, 1) == "#" then t.header[#t.header + 1] = line
      else
        local gap, n, nu, tau_n, tau_t, tau_c, little = line:match(
          "^(%d+)%s+(%d+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)")
        if gap then
          t[tonumber(gap)] = {n = tonumber(n), nu = tonumber(nu), tau_n = tonumber(tau_n),
                              tau_t = tonumber(tau_t), tau_c = tonumber(tau_c),
                              little = tonumber(little)}
        end
      end
    end
    f:close()
    return t
  end
  -- the experiment at the rate judged where it ran there (1e-4's tables
  -- have no rate in their names), else at 1e-4
  local function tables(rate)
    local suffix = math.abs(rate - 1e-4) < 1e-12 and "" or string.format("_rate%g", rate)
    return table_of("data/experiments/durations_phi0.78_Q0.1" .. suffix .. ".txt"),
           table_of("data/experiments/durations_phi0.78_Q500" .. suffix .. ".txt")
  end
  local d_rate = 1e-4
  local lo, hi = tables(slow)
  if lo and hi then d_rate = slow else lo, hi = tables(1e-4) end
  local function at_d(phi, Q)  -- the grid judged at its rate, else the 1e-4 grid
    local tag = base_tag
    if math.abs(d_rate - slow) < 1e-12 * slow then tag = nil end
    return sel({phi = phi, Q = Q, rate = d_rate, tag = tag})[1]
  end
  local p1, p2 = at_d(0.78, 0.1), at_d(0.78, 500)
  local ladder = {}
  for _, r in ipairs{1e-4, 1e-5, 1e-6} do
    local q1, q2 = pt(0.78, Qs[1], r), pt(0.78, Qs[#Qs], r)
    if q1 and q2 then ladder[#ladder + 1] = string.format("%.3g-fold at %g", q1.tau_dur / q2.tau_dur, r) end
  end
  local text = "The paper's τ_dur rises over two orders of magnitude from Q = 500 to 0.1 at "
    .. "φ = 0.78 and 'varies little' with the rate over 1e-4 to 1e-6 (its Fig. 11a, which "
    .. "includes 1e-4); ours rises " .. (#ladder > 0 and table.concat(ladder, ", ") or "(no data)")
    .. " in the grid judged. The "
    .. "time step is ruled out: at φ 0.78, Q 0.1, 1e-4 one chain gave τ_dur 85.6 ± 1.1, "
    .. "84.4 ± 1.0 and 85.8 ± 1.1 at Δt = 0.02, 0.01 and 0.005. "
    .. string.format("`bagnold run scripts/durations.lua phi=0.78 Q=0.1 rate=%g time=3000` (and "
                     .. "`Q=500 time=300 dt=accurate`) ", d_rate)
    .. "follows every contact of a steady state step by step and computes τ_dur under the "
    .. "candidate definitions (data/experiments/durations_*.txt)"
  if lo and hi and lo[0] and hi[0] then
    local function ratio(k, key) return lo[k] and hi[k] and lo[k][key] / hi[k][key] or 0 / 0 end
    text = text .. string.format(": bagnold's own count (gap 0) gives %.3g τ_e at Q 0.1 and "
      .. "%.3g at Q 500, a ratio of %.3g (the campaign's %.3g / %.3g). The time-weighted "
      .. "mean ⟨τ²⟩/⟨τ⟩, the duration of the contact a disk is in at a random instant, gives "
      .. "%.3g and %.3g, a ratio of %.3g; counting contacts still open at the window's end "
      .. "(censored) moves the number-weighted mean to %.3g and %.3g. Merging a pair's "
      .. "contacts broken for at most 1, 2, 5, 20 and 100 steps gives ratios %.3g, %.3g, "
      .. "%.3g, %.3g and %.3g. ⟨Z⟩ = 2 τ_dur ν_coll, which the paper finds in its data, "
      .. "holds for the number-weighted mean under every gap (Little's law: Z/2ν is %.3g, "
      .. "%.3g at gap 0 against τ_n %.3g, %.3g) and fails for the time-weighted one by the "
      .. "factor ⟨τ²⟩/⟨τ⟩², %.2g at Q 0.1. So no definition that keeps ⟨Z⟩ = 2τν gives two "
      .. "orders of magnitude", lo[0].tau_n, hi[0].tau_n, ratio(0, "tau_n"),
      p1 and p1.tau_dur or 0 / 0, p2 and p2.tau_dur or 0 / 0, lo[0].tau_t, hi[0].tau_t,
      ratio(0, "tau_t"), lo[0].tau_c, hi[0].tau_c, ratio(1, "tau_n"), ratio(2, "tau_n"),
      ratio(5, "tau_n"), ratio(20, "tau_n"), ratio(100, "tau_n"), lo[0].little, hi[0].little,
      lo[0].tau_n, hi[0].tau_n, lo[0].tau_t / lo[0].tau_n)
    text = text .. (ratio(0, "tau_t") >= 100
      and "; the time-weighted mean does, at the price of that identity. The paper's "
          .. "τ_dur is most likely time-weighted, or a reading that weights long contacts."
      or "; nor does the time-weighted one. The cause of the gap is not found by this "
          .. "experiment: the paper's Q = 0.1 contacts last longer than ours, whichever way "
          .. "they are counted.")
  else
    text = text .. ": not yet run."
  end
  causes[#causes + 1] = {label = "D", text = text, at = {d_rate}}  -- where durations.lua ran
end

-- E: why Q* at phi 0.78 misses 7.35 (the 1e-4 grid and its supplement denseQ)
do
  local phi = 0.78
  local function untagged(p)  -- a copy in the main grid, for a fit that reads only that
    local c = {}
    for k, v in pairs(p) do c[k] = v end
    c.tag = nil
    return c
  end
  local at = {}
  for _, r in ipairs{4e-4, 1e-4} do
    local list = sel({phi = phi, rate = r, tag = base_tag})
    local cp = {}
    for _, p in ipairs(list) do cp[#cp + 1] = untagged(p) end
    local f = analysis.crossover(cp, "Bp_el", {phi = phi, rate = r})[1]
    if f and not f.failed then
      at[#at + 1] = string.format("%s at %g", pm(math.abs(f.p.Qstar), f.err.Qstar), r)
    end
  end
  -- the grid: the 1e-4 grid's Q at phi with the paper's three others
  -- (tag denseQ), and the window: without Q = 500 (not steady, cause A)
  local function grid_fit(with_dense, below)
    local list = {}
    for _, p in ipairs(points) do
      if math.abs(p.phi - phi) < 1e-9 and math.abs(p.rate - 1e-4) < 1e-12 and p.Q < below
         and (p.tag == base_tag or (with_dense and p.tag == "denseQ")) then
        list[#list + 1] = untagged(p)  -- one grid for the fit
      end
    end
    local f = analysis.crossover(list, "Bp_el", {phi = phi, rate = 1e-4})[1]
    return f and not f.failed and f or nil, #list
  end
  local f9, n9 = grid_fit(false, math.huge)
  local f12, n12 = grid_fit(true, math.huge)
  local f8, n8 = grid_fit(false, 500)
  local scaled, n3 = three_agree()
  local corners = {}
  for _, f in ipairs(fits.Bs_el) do
    if f.p.s > 20 then corners[#corners + 1] = string.format("s = %.0f at φ %g", f.p.s, f.phi) end
  end
  if f9 and f12 and f8 then
    causes[#causes + 1] = {label = "E", at = {1e-4}, text = string.format("Q* at φ = %g from B_p^el is the "
      .. "same at the 1e-4 grid's two slowest rates (%s): the rate is not what keeps it from "
      .. "the paper's 7.35. Nor is our grid: with the paper's %d values of Q (the supplement "
      .. "tag denseQ adds 0.2, 100 and 200) Q* is %s, against %s with our %d. What does is "
      .. "the estimator: the form C[1 + (Q/Q*)^s]^(q/s) does not fit B_p^el within its "
      .. "errors (χ²/dof %.2g with %d values of Q, %.2g with %d), so Q* depends on which "
      .. "points enter by more than its error says: without Q = 500 (cause A) it is %s with "
      .. "the remaining %d. The estimate's systematic spread, %.2g, is as large as the gap "
      .. "to 7.35 (%.2g). With each fit's errors scaled by sqrt(χ²/dof) (the usual "
      .. "correction for a form that misfits, used in the rows above), the three estimates "
      .. "agree within 2σ at %d of %d φ at the rate judged" .. (scaled < n3 and (". Where they "
      .. "do not, the B_σ^el fit runs to a sharp corner (%s), where Q* is the corner's place, "
      .. "not a crossover's, and φ = 0.60 bands (B).") or ".%s"), phi, table.concat(at, " and "), n12,
      pm(math.abs(f12.p.Qstar), f12.err.Qstar), pm(math.abs(f9.p.Qstar), f9.err.Qstar), n9,
      f9.chi2_dof, n9, f12.chi2_dof, n12, pm(math.abs(f8.p.Qstar), f8.err.Qstar), n8,
      math.abs(math.abs(f9.p.Qstar) - math.abs(f8.p.Qstar)), 7.35 - math.abs(f9.p.Qstar),
      scaled, n3, scaled < n3 and (#corners > 0 and table.concat(corners, ", ") or "none") or "")}
  end
end

-- F: (sigma_dev - sigma)/sigma at the row's worst point, run by run
do
  local w, per_run = anisotropy_worst, {}
  for _, r in ipairs(runs) do
    if w and r.phi == w.phi and r.Q == w.Q and math.abs(r.rate - slow) < 1e-12 * slow
       and (r.tag or "none") == a.tag then
      per_run[#per_run + 1] = (r.sigma_dev - r.Bs) / r.Bs
    end
  end
  table.sort(per_run)
  for k, v in ipairs(per_run) do per_run[k] = string.format("%.1f%%", 100 * v) end
  causes[#causes + 1] = {label = "F", text = (w and string.format("At φ = %g, Q = %g, the "
    .. "largest of the row, the grid's runs at %g give (σ_dev - σ)/σ = %s, run by run. ", w.phi,
    w.Q, slow, table.concat(per_run, ", ")) or "") .. found.anisotropy,
    at = {1e-4, 3e-5}}  -- anisotropy.lua's rungs
end

-- G: the kinetic fraction at phi 0.60, from scripts/kinetic.lua (data/experiments)
do
  local function read(file)
    local f = io.open(file)
    if not f then return nil end
    local rows_ = {}
    for line in f:lines() do
      local Q, seed, imposed, engine, layer, now, nTg = line:match(
        "^(%S+)%s+(%d+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)%s+(%S+)")
      if Q and tonumber(Q) then
        rows_[#rows_ + 1] = {Q = tonumber(Q), seed = tonumber(seed), imposed = tonumber(imposed),
                             engine = tonumber(engine), layer = tonumber(layer),
                             now = tonumber(now), nTg = tonumber(nTg)}
      end
    end
    f:close()
    return rows_
  end
  local function span(list, key, where)
    local lo, hi = math.huge, -math.huge
    for _, x in ipairs(list) do
      if not where or where(x) then lo, hi = math.min(lo, x[key]), math.max(hi, x[key]) end
    end
    return string.format("%.0f-%.0f%%", 100 * lo, 100 * hi)
  end
  local r4 = read("data/experiments/kinetic_phi0.6_rate1e-4.txt")
  local r16 = read("data/experiments/kinetic_phi0.6_rate1e-4_bins16.txt")
  local r5 = read("data/experiments/kinetic_phi0.6_rate1e-5.txt")
  local text = "The paper's B_p^kin/B_p at φ = 0.60 is 'roughly 10%'; ours is higher (rows "
    .. "above). `bagnold run scripts/kinetic.lua` brings fresh systems (Q = 0.1, 1, 2, 10; "
    .. "three seeds) to their steady state by the campaign's ladder and samples 2 strain, "
    .. "computing p^kin against the imposed profile (bagnold's, the paper's Eq. 8) and "
    .. "against the measured mean profile of 8 layers"
  if r4 then
    local check, now = 0, 0
    for _, x in ipairs(r4) do
      check = math.max(check, math.abs(x.imposed - x.engine))
      now = math.max(now, math.abs(x.layer - x.now))
    end
    text = text .. string.format(". At 1e-4: against the imposed profile %s (%s); against "
      .. "the layers' mean %s (Q ≥ 1: %s), and against each sample's own layer mean the same "
      .. "within %.1g", span(r4, "imposed"), check < 5e-5
        and "the script's own sum equals the engine's in every digit printed"
        or string.format("the script's sum and the engine's differ by up to %.1g", check),
      span(r4, "layer"),
      span(r4, "layer", function(x) return x.Q >= 1 end), now)
    if r16 then
      text = text .. string.format("; with 16 layers %s (Q = 1 and 10)", span(r16, "layer"))
    end
    if r5 then
      text = text .. string.format(". At 1e-5: imposed %s, layers %s", span(r5, "imposed"),
                                   span(r5, "layer"))
    end
    local sum_i, sum_l = 0, 0
    for _, x in ipairs(r4) do
      if x.Q >= 1 then sum_i, sum_l = sum_i + x.imposed, sum_l + x.layer end
    end
    local halved = {}
    for _, x in ipairs(r4) do halved[#halved + 1] = {imposed = x.imposed / 2} end
    local top = fractions(phi_top, "Bp_kin", "Bp")
    local top_half = {}
    for _, x in ipairs(top) do top_half[#top_half + 1] = {v = x.v / 2, e = x.e / 2, where = x.where} end
    local sig = fractions(phi_top, "Bs_kin", "Bs", true)
    local top_whole = judge_range(top, KIN_TOP[1], KIN_TOP[2], 0, nil)[1]
    local top_halved = judge_range(top_half, KIN_TOP[1], KIN_TOP[2], 0, nil)[1]
    text = text .. string.format(". At Q ≥ 1 the mean flow off the line (the bands of cause B) "
      .. "is %.0f%% of bagnold's kinetic part, yet against the layers' profile the fraction "
      .. "stays at %s there. The factor 2 goes the wrong way: the paper's T_g = (1/N) Σ m|δv|² "
      .. "with p^kin = n T_g gives %s. Only a kinetic part half of ours, the rest of p as it "
      .. "is (p^kin = (1/2L²) Σ ½ m|δv|²), comes near 10%%: the experiment's imposed-profile "
      .. "fractions halved are %s. Near φ_J the same halving does not fit both ends: the "
      .. "grid's fractions at φ %g are %s as they are and %s halved (the paper: 0.1-0.5%% at "
      .. "0.835; as they are they %s, halved they %s). |B_σ^kin|/B_σ at φ %g, which that "
      .. "convention does not touch, is %s (the paper: 0.05-0.1%%). Which convention the paper "
      .. "used cannot be decided from its text; the measured fact is that no choice of profile "
      .. "gives 10%% at φ = 0.60. And the elastic hard-disk fluid says the same: the binary "
      .. "mixture's equation of state (Santos, López de Haro and Yuste 1995, with Henderson's) "
      .. "gives 1/Z = %.1f%% at φ 0.60 and %.1f%% at 0.70, which nearly elastic disks (large Q) "
      .. "should approach, and ours do (the EOS rows among the checks); 10%% at 0.60 would need "
      .. "a pressure some 50%% above the equilibrium fluid's.", 100 * (1 - sum_l / sum_i),
      span(r4, "layer", function(x) return x.Q >= 1 end), span(r4, "nTg"), span(halved, "imposed"),
      phi_top, span_text(top, 100, 2), span_text(top_half, 100, 2),
      top_whole == "agree" and "agree" or top_whole == "disagree" and "do not" or "cannot decide",
      top_halved == "agree" and "agree" or top_halved == "disagree" and "do not" or "cannot decide",
      phi_top, span_text(sig, 100, 3), 100 * eos_fraction(0.60), 100 * eos_fraction(0.70))
  else
    text = text .. ": not yet run."
  end
  causes[#causes + 1] = {label = "G", text = text, at = r5 and {1e-4, 1e-5} or {1e-4}}
end

-- What would decide each inconclusive claim, and its price (account/needs.lua)
local needs = require "account.needs"
local need_rows, wanted = needs.price(rows, {tag = a.tag, fast = fast, peek = peek,
                                              relaxing = relaxing})
local needs_file = a.out:gsub("%.md$", "") .. "_needs.csv"
needs.write(needs_file, wanted)

-- the account (account/render.lua)
local claims, checks, count = require("account.render").account{
  a = a, rows = rows, phis = phis, Qs = Qs, pt = pt, all_runs = all_runs, dropped = dropped,
  disagreeing = disagreeing, CALIBRATED = CALIBRATED, slow = slow, need_rows = need_rows,
  needs_file = needs_file, cause_of = cause_of, causes = causes}
io.write(string.format("%d claims: %d agree, %d disagree, %d inconclusive; %d checks: %s\n",
                       #claims, count.agree, count.disagree, count.inconclusive, #checks, a.out))
