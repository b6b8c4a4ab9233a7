-- claims.lua — the account of the reproduction: every numeric or
-- qualitative claim of the reference, beside what bagnold's committed
-- campaign measures, and whether they agree.
--
--   bagnold run scripts/claims.lua [data=data/paper] [out=doc/REPRODUCTION.md]
--       [tag=grid] [rate=1e-5] [above=1e-4]
--
-- doc/REPRODUCTION.md is this script's output, with OUT_needs.csv (the
-- points that would decide its inconclusive rows) and OUT_verdicts.csv (a
-- row's verdict a line: git diff shows those that moved): regenerate them,
-- never edit them. The grid is the runs tagged `tag` (paper.lua part=grid:
-- "grid", the paper's whole grid under the calibrated errors; part=rates:
-- "paper-rates"; "none": the untagged grid of part=reduced), judged at `rate` (the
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
-- This file reads the grid, holds what many rules share and runs the
-- claims; beside it, in scripts/account/:
--   claims/*.lua  the claims, as data, in the account's order (the
--                 topics of topics.lua): one entry a claim;
--   rules/*.lua   the rules by name, each a function of an entry that
--                 finds our number and adds the claim's row;
--   judges.lua    how numbers become a verdict and its tolerance in words;
--   reading.lua   what each row read; needs.lua the price of what would
--                 decide each inconclusive row; causes.lua and
--                 experiments.lua the causes found by experiment (the
--                 latter from the experiments' committed data);
--   render.lua    the Markdown.
-- An entry's fields:
--   id, rule      the row's group, and the rule (a name in rules/*.lua)
--   claim         the row's claim; $name is filled in by the rule (the φ
--                 or Q it found, say)
--   words, where  the paper's words, and where they are (section, figure)
--   paper         the paper's value as the row shows it
--   value, paper_err, range  the paper's value, its error, its range
--   allowance, why, resolution  the tolerance's systematic allowance and
--                 its reason, the smallest difference that matters (as
--                 judges.judge reads them)
--   quantity, select  what is measured, and at which points
--   check         a check of the campaign's premises, not a claim
--   data          the rule's own words after the data column's grid
--   and what the rule names beyond these (its comment says).
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path  -- account/
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local analysis = require "bagnold.analysis"
local points_lib = require "bagnold.points"
local z_of = points_lib.z

local DEFAULTS = {data = "data/paper", out = "doc/REPRODUCTION.md", tag = "grid",
                  rate = 1e-5, above = 1e-4}
local a = bagnold.args(DEFAULTS)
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
-- nothing to judge: say what is there, before any analysis asks for it
local judged_rates, tags, seen = {}, {}, {}
for _, p in ipairs(points) do
  if p.tag == nil and points_lib.model_of(p) == "" then judged_rates[string.format("%g", p.rate)] = true end
end
for _, r in ipairs(runs) do
  if r.tag and not seen[r.tag] then seen[r.tag] = true; tags[#tags + 1] = r.tag end
end
if not next(judged_rates) then
  error(string.format("claims: %s holds no runs of the paper's model %s (tags there: %s)", a.data,
                      a.tag == "none" and "without a tag" or "tagged " .. a.tag,
                      #tags > 0 and table.concat(tags, ", ") or "none"), 0)
end
if not judged_rates[string.format("%g", a.rate)] then
  local there = {}
  for r in pairs(judged_rates) do there[#there + 1] = r end
  table.sort(there, function(x, y) return tonumber(x) > tonumber(y) end)
  error(string.format("claims: the runs %s have no rate %g to judge (rates there: %s)",
                      a.tag == "none" and "without a tag" or "tagged " .. a.tag, a.rate,
                      table.concat(there, ", ")), 0)
end
local rates = analysis.values(points, "rate")
local slow, fast = a.rate, a.above
local phis, Qs = analysis.values(points, "phi"), analysis.values(points, "Q")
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
local entry  -- the claim whose rule runs now: its rows carry its entry
-- v = {verdict, tolerance}: from judge, judge_range or a
-- qualitative rule in words
local function row(id, claim, paper, ours, v, data)
  if ours:find("%f[%w]-?nan%f[%W]") or ours:find("%f[%w]-?inf%f[%W]") then
    v = {"inconclusive", "no data"}
  end
  rows[#rows + 1] = {id = id, claim = claim, paper = paper, ours = ours, verdict = v[1],
                     tolerance = v[2], decide = v.decide, data = data, needs = reading.taken(),
                     check = entry and entry.check or nil, entry = entry}
end
-- a claim's template with its $names filled in: numbers as %g, strings as
-- they are
local function fill(template, values)
  return (template:gsub("%$([%a_][%w_]*)", function(name)
    local v = values[name]
    if v == nil then error(string.format("claims: '%s' has no value for $%s", template, name), 0) end
    return type(v) == "number" and string.format("%g", v) or v
  end))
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
-- A row that says two numbers are the same (overlap, flat, rate-free)
-- could not have seen a gap of SAME_RESOLUTION of the value when its 2
-- sigma exceeds that: too_wide says so and asks for the errors that would.
local SAME_RESOLUTION = 0.1
local function too_wide(sigma, v)
  if not (sigma == sigma and v == v) then return true end  -- unknown: it decides nothing
  if K * sigma > SAME_RESOLUTION * math.abs(v) then
    need_precision(K * sigma / (SAME_RESOLUTION * math.abs(v)))
    return true
  end
  return false
end
local SAME_WORDS = string.format("2σ ≤ %g%% of the value", 100 * SAME_RESOLUTION)
local function leaving(v, left)
  if #left == 0 then return v end
  return {v[1], v[2] .. "; left out, not steady: " .. table.concat(left, ", ")}
end

-- How far apart the Q are at each phi in quantity q, over the three
-- largest phi and the Q steady at all three (one set of Q, so that the
-- spreads compare like with like): spread(lo, hi) of the smallest and
-- largest, with its error, and whether it shrinks toward phi_J. Agree when
-- each step of phi shrinks it by 2 sigma, disagree when one widens it
-- beyond Bonferroni's one-sided z over the steps, inconclusive otherwise or
-- with fewer than two such Q.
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
  -- each step must fall by 2 sigma; one rising beyond Bonferroni's
  -- one-sided z over the steps disagrees
  local kz = bonferroni_z(#spreads - 1, true)
  local falls, rises = true, false
  for k = 2, #spreads do
    local d, e = spreads[k].v - spreads[k - 1].v, math.sqrt(spreads[k].e ^ 2 + spreads[k - 1].e ^ 2)
    falls = falls and d < -K * e
    rises = rises or d > kz * e
  end
  local names = {}
  for _, Q in ipairs(common) do names[#names + 1] = string.format("%g", Q) end
  local words = "over Q " .. table.concat(names, ", ") .. " (steady at all three φ): the "
                .. "spread falls by 2σ at each step of the three largest φ"
                .. string.format("; a step rising beyond %.2fσ (Bonferroni for %d one-sided): disagree",
                                 kz, #spreads - 1)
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
-- A sign claimed in several tests, each a z-score signed by the claim
-- ({where, z}): every z above 2 agrees; one below minus Bonferroni's
-- one-sided z disagrees; else inconclusive. `each` says what one test is
-- ("each Q's line in φ of the claimed sign by 2σ"), `any` where one is
-- ("Q"). Returns the verdict and the z's in words.
local function judge_signs(zs, each, any)
  if #zs == 0 then return {"inconclusive", "no tests"}, "" end
  local kz = bonferroni_z(#zs, true)
  local wrong, weak, text = {}, {}, {}
  for _, x in ipairs(zs) do
    if x.z < -kz then wrong[#wrong + 1] = x.where
    elseif not (x.z > K) then  -- NaN too: a test that could not be made decides nothing
      weak[#weak + 1] = x.where
      if x.z > 0 then need_precision(K / x.z) end
    end
    text[#text + 1] = string.format("%s: z %+.1f", x.where, x.z)
  end
  return {#wrong > 0 and "disagree" or #weak == 0 and "agree" or "inconclusive",
          string.format("%s; the other way beyond %.2fσ (Bonferroni for %d one-sided tests) at any "
                        .. "%s: disagree%s", each, kz, #zs, any,
                        #weak > 0 and "; not by 2σ at " .. table.concat(weak, ", ") or "")},
         table.concat(text, ", ")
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
      local s, e = slope_in_phi(line, value)
      if s == s then zs[#zs + 1] = {where = string.format("Q %g", Q), z = sign * s / e} end
    end
  end
  local v, text = judge_signs(zs, "each Q's line in φ of the claimed sign by 2σ", "Q")
  row(id, claim, paper, #zs > 0 and "the slope in φ over its error, signed by the claim: " .. text
                                 or "no Q with three steady φ",
      #zs == 0 and {"inconclusive", "no data"} or leaving(v, all_left), grid)
end

-- The rules (account/rules/*.lua), each module handing what later ones
-- use on in c; then the claims (account/claims/*.lua), in the account's
-- order, each judged by its rule; then the causes the data adds.
local c = {K = K, Qs = Qs, a = a, analysis = analysis, bagnold = bagnold,
  bonferroni_words = bonferroni_words, bonferroni_z = bonferroni_z, cause = cause,
  causes = causes, closing_in = closing_in, common_curve = common_curve, fast = fast,
  fill = fill, fmt_rates = fmt_rates, found = found, grid = grid, judge = judge,
  judge_range = judge_range,
  leaving = leaving, need_precision = need_precision, no_data = no_data, peek = peek,
  phi_top = phi_top, phis = phis, pm = pm, points = points, pt = pt, ratio = ratio,
  read_fits = read_fits, read_point = read_point, reading = reading, row = row, rows = rows,
  rule = rule, runs = runs, sel = sel, too_wide = too_wide, same_words = SAME_WORDS, sign_at_each_Q = sign_at_each_Q, slope = slope,
  slope_in_phi = slope_in_phi, slow = slow, steady_only = steady_only, steady_or = steady_or,
  judge_signs = judge_signs, erfc = judges.erfc, t_quantile = judges.t_quantile,
  fit_dof = judges.fit_dof, k_for = judges.k_for, k_words = judges.k_words,
  bonferroni_k = judges.bonferroni_k, fewer_dof = judges.fewer_dof,
  unsteady = unsteady, within = within, z_of = z_of}
local TOPICS = require "account.topics"
local rules, entries = {}, {}
for _, topic in ipairs(TOPICS) do
  for name, f in pairs(require("account.rules." .. topic)(c)) do
    assert(not rules[name], "claims: two rules named " .. name)
    rules[name] = f
  end
end
for _, topic in ipairs(TOPICS) do
  for k, e in ipairs(require("account.claims." .. topic)) do
    entry = e
    entries[#entries + 1] = e
    local judged = rules[e.rule]
    if not judged then
      error(string.format("claims: claim %d of account/claims/%s.lua (%s) names no rule '%s'", k,
                          topic, e.claim, tostring(e.rule)), 0)
    end
    judged(e)
  end
end
entry = nil
require("account.experiments")(c)

-- What would decide each inconclusive claim, and its price (account/needs.lua)
local needs = require "account.needs"
local need_rows, wanted = needs.price(rows, {tag = a.tag, fast = fast, peek = peek,
                                              relaxing = relaxing})
local stem = a.out:gsub("%.md$", "")  -- the account's other files beside it
local needs_file = stem .. "_needs.csv"
needs.write(needs_file, wanted)

-- the account (account/render.lua)
local claims, checks, count = require("account.render").account{
  a = a, defaults = DEFAULTS, rows = rows, entries = entries, phis = phis, Qs = Qs, pt = pt, all_runs = all_runs, dropped = dropped,
  disagreeing = disagreeing, CALIBRATED = CALIBRATED, slow = slow, need_rows = need_rows,
  needs_file = needs_file, far = needs.FAR, cause_of = cause_of, causes = causes,
  same_words = SAME_WORDS}
require("account.render").verdicts(stem .. "_verdicts.csv", rows)
io.write(string.format("%d claims: %d agree, %d disagree, %d inconclusive; %d checks: %s\n",
                       #claims, count.agree, count.disagree, count.inconclusive, #checks, a.out))
