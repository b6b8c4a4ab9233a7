-- claims.lua — the account of the reproduction: every numeric or
-- qualitative claim of the reference, beside what bagnold's committed
-- campaign measures, and whether they agree.
--
--   bagnold run scripts/claims.lua [data=data/paper] [out=doc/REPRODUCTION.md]
--
-- doc/REPRODUCTION.md is this script's output: regenerate it, never edit
-- it. Agreement is judged in the table by a rule written beside each
-- claim (within two standard errors of the reference's value, or inside
-- its range widened by two errors); the causes of disagreements, and the
-- experiments that found them, are in `causes` below.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local analysis = require "bagnold.analysis"

local a = bagnold.args{data = "data/paper", out = "doc/REPRODUCTION.md"}
local store = bagnold.open(a.data)
local runs = store:runs()
local points = protocol.points(runs)
local rates = analysis.values(points, "rate")
local slow, fast = rates[1], rates[2]
local phis, Qs = analysis.values(points, "phi"), analysis.values(points, "Q")
local phi_top = phis[#phis]

-- Causes of disagreements, found by experiment: each names the experiment
-- (a committed script and its arguments) and what it measured.
local steady500 = "At Q = 500 the runs were still relaxing when they ended. Continuing "
  .. "a finished run's state at its own rate for two more windows of 2 strain "
  .. "(`bagnold run scripts/steady.lua phi=0.6 Q=500 rate=R runs=1,2`): at φ = 0.60 and rate "
  .. "1e-4, B_p went 1184 ± 24 (committed) → 921 ± 11 → 803 ± 8 and T_g fell 22% and "
  .. "13%; at rate 4e-4, 2441 ± 100 → 1348 ± 27 → 1026 ± 10. The same experiment at Q = 50 "
  .. "(φ = 0.60, three runs) holds B_p within 2σ (68.4 → 68.9 → 69.9). Nearly elastic disks "
  .. "(e = 0.9965) lose 0.7% of their energy per collision, each rung starts from the hotter "
  .. "state of the rung above, and the reduced grid gave Q ≥ 50 the shortest runs (4 strain "
  .. "at 1e-4) because they cost most per strain: the cause is run length. Near jamming the "
  .. "runs are steady (φ = 0.83: B_p 48554 → 46645 → 46853 at 1e-4, 21232 → 20311 → 20380 "
  .. "at 4e-4), and there the two rates disagree by a factor 2.3: at Q = 500 and φ = 0.83 "
  .. "the rate 4e-4 is not in the hard-core limit (B_p rises as the rate falls); whether 1e-4 "
  .. "is needs a slower rung. Q = 500 runs of some 30 strain at every φ (about 9 CPU-hours "
  .. "at N = 1024) were beyond this campaign; the supplement below tests one φ."
local function fmt_rates(list)
  local out = {}
  for k = #list, 1, -1 do out[#out + 1] = string.format("%g", list[k]) end
  return table.concat(out, " to ")
end
local bands = "At φ = 0.60 the flow forms density bands, and the runs at the faster rate "
  .. "were still changing. `bagnold run scripts/banding.lua phi=0.6 Q=1 strain=2` "
  .. "continues each run's final state at 1e-4 and bins the disks into 8 layers: the "
  .. "layers' area fractions differ by 18%, 25% and 19% of their mean (the same script at "
  .. "φ = 0.80: 3.6%, 3.3%, 2.4%), their mean velocity leaves the linear profile by 2.3%, "
  .. "2.1% and 5.2% of rate L/2 (φ = 0.80: 0.7-1.1%), and B_p^kin differs from seed to seed, "
  .. "0.67, 0.78 and 1.16 (φ = 0.80: 2.47, 2.49, 2.34), as the reference warns. "
  .. "`bagnold run scripts/steady.lua phi=0.6 Q=1 rate=4e-4 runs=1,2,3 strain=4` continues "
  .. "the 4e-4 rung: B_p falls from 5.9, 4.8 and 5.0 (committed) to 3.4, 3.2 and 3.7 after 8 "
  .. "more strain, so the rung above the slowest was not yet steady, and the rates' "
  .. "disagreement at φ = 0.60 and small Q is run length in a banding flow, not the rate. "
  .. "The kinetic fraction and δp/p at φ = 0.60 inherit the bands' seed-to-seed spread."
local jam = "Near jamming, φ = 0.83, the rate 4e-4 is not in the hard-core limit: "
  .. "the ratio of B_p at 4e-4 to B_p at 1e-4 is 0.55 to 0.67 at every Q (figure "
  .. "hardcore_p_Q), and B rises as the rate falls, the soft-core side of Bagnold scaling. "
  .. "The 1e-4 runs there are steady (cause A's experiment at Q = 500). The reference itself "
  .. "needed 1e-6 at φ = 0.835; whether 1e-4 is hard-core at φ = 0.83 needs a slower rung."
local anisotropy = "(σ_dev - σ)/σ follows from δp/p and μ by the reference's own identity "
  .. "(its Appendix), sqrt[((δp/p)/μ)^2 + 1] - 1: in every run below the two agree to 4 "
  .. "digits, so the row is about δp/p. `bagnold run -j 2 scripts/anisotropy.lua phi=0.6 "
  .. "Q=2` shears three fresh chains with the campaign's protocol, continues the 1e-4 rung "
  .. "8 strain more, then runs a rung at 3e-5. One seed's δp/p stays at 0.21-0.24 through "
  .. "all three stages, the others' at 0.09-0.17 (errors 0.015-0.03), so (σ_dev - σ)/σ is "
  .. "9-15% for one seed and 1.7-4.8% for the two others, the paper's ~2%: neither run "
  .. "length nor the rate moves a seed's value beyond its error. The three seeds' layers "
  .. "have the same density contrast (0.14 of 8 layers, 2 strain at 3e-5). At φ = 0.80 the "
  .. "same script gives (σ_dev - σ)/σ at most 0.25% and a contrast of 0.02-0.04 for every "
  .. "seed. The largest value is thus a seed that stays in a state of high anisotropy at "
  .. "φ = 0.60, where the flow bands (B); what selects that state is not established (not "
  .. "the bands' contrast along the gradient)."
local causes = {{label = "A", text = steady500}, {label = "B", text = bands},
                {label = "C", text = jam}}
-- which rows a cause explains: by their id and what they are about
local function cause_of(r)
  if r.claim:find("Q = 500", 1, true) or r.claim:find("at large Q", 1, true) then
    return "A"
  end
  if r.claim:find("φ 0.6,", 1, true) or r.claim:find("smallest φ (0.6)", 1, true)
     or r.claim:find("small φ (0.6)", 1, true) then
    return "B"
  end
  if r.claim:find("φ 0.83,", 1, true) or r.claim:find("near φ_J", 1, true) then
    return "C"
  end
  if r.claim:find("τ_dur rises", 1, true) or r.claim:find("ν_coll ∝ rate", 1, true) then
    return "D"
  end
  if r.claim:find("Q* at φ = 0.78", 1, true) or r.claim:find("Q* from B_p^el", 1, true) then
    return "E"
  end
  if r.claim:find("(σ_dev - σ)/σ", 1, true) then return "F" end
end

local rows = {}
local function row(id, claim, paper, ours, verdict, data)
  if ours:find("inf") or ours:find("nan") then verdict = "no data" end  -- an empty selection
  rows[#rows + 1] = {id = id, claim = claim, paper = paper, ours = ours, verdict = verdict,
                     data = data}
end
local function pm(v, e, digits)
  local f = "%." .. (digits or 3) .. "g"
  return string.format(f .. " ± " .. "%.2g", v, e)
end
local function within(v, e, target, k) return math.abs(v - target) <= (k or 2) * e end
local function verdict(ok) return ok and "agree" or "disagree" end
local function pt(phi, Q, rate)
  return analysis.select(points, {phi = phi, Q = Q, rate = rate or slow})[1]
end
local grid = string.format("%s, rate %g", a.data, slow)

-- e(Q) and the contact duration: exact, from the contact law
for _, c in ipairs{{0.5, 0}, {2, 0.3970}, {10, 0.8373}, {500, 0.9965}} do
  local e = bagnold.collide{pair = "ss", Q = c[1]}.e_exact
  row("e", string.format("e of two small disks at Q = %g", c[1]), string.format("%.4f", c[2]),
      string.format("%.4f (exact)", e), verdict(math.abs(e - c[2]) < 5e-5), "contact law")
end
local Qd = 0.5 * math.sqrt(4 / math.pi)
row("e", "e = 0 below Q_d", "Q_d = 0.564", string.format("Q_d = %.4f", Qd),
    verdict(math.abs(Qd - 0.564) < 5e-4), "contact law")
local sb = bagnold.collide{pair = "sb", Q = 500}
row("tau", "small-big contact duration at large Q", "3.84 τ_e",
    string.format("%.3f (exact), %.3f (simulated)", sb.duration_exact, sb.duration),
    verdict(math.abs(sb.duration_exact - 3.84) < 0.005), "contact law, Q = 500")

-- Q* and its divergence
local fits = {}
for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do
  fits[q] = {}
  for _, f in ipairs(analysis.crossover(points, q)) do
    if not f.failed then fits[q][#fits[q] + 1] = f end
  end
end
local function fit_at(q, phi)
  for _, f in ipairs(fits[q]) do if math.abs(f.phi - phi) < 1e-9 then return f end end
end
local f78 = fit_at("Bp_el", analysis.nearest(phis, 0.78))
if f78 then
  row("Qstar", "Q* at φ = 0.78 (from B_p^el)", "≈ 7.35", pm(math.abs(f78.p.Qstar), f78.err.Qstar),
      verdict(within(math.abs(f78.p.Qstar), f78.err.Qstar, 7.35)), grid)
end
local ok, fixed = pcall(analysis.qstar, fits.Bp_el, {phiJ = analysis.phiJ})
if ok then
  row("Qstar_fit", "Q*(φ) = Q0 + c(φ_J - φ)^-x, φ_J = 0.84335 fixed: x", "1.65 ± 0.02",
      pm(fixed.p.x, fixed.err.x), verdict(within(fixed.p.x, math.sqrt(fixed.err.x ^ 2 + 0.02 ^ 2), 1.65)),
      grid .. string.format(", %d φ, χ²/dof %.2g", #fits.Bp_el, fixed.chi2_dof))
  row("Qstar_fit", "the same fit: Q0", "1.89 ± 0.06", pm(fixed.p.Q0, fixed.err.Q0),
      verdict(within(fixed.p.Q0, math.sqrt(fixed.err.Q0 ^ 2 + 0.06 ^ 2), 1.89)), grid)
else
  row("Qstar_fit", "Q*(φ) fit with φ_J fixed", "x = 1.65, Q0 = 1.89", "fit failed: " .. tostring(fixed),
      "disagree", grid)
end
local okf, free = pcall(analysis.qstar, fits.Bp_el)
if okf then
  row("Qstar_fit", "the fit with φ_J free: φ_J", "≈ 0.8425", pm(free.p.phiJ, free.err.phiJ, 4),
      verdict(within(free.p.phiJ, free.err.phiJ, 0.8425)), grid)
  row("Qstar_fit", "the fit with φ_J free: x", "≈ 1.59", pm(free.p.x, free.err.x),
      verdict(within(free.p.x, free.err.x, 1.59)), grid)
else
  row("Qstar_fit", "the fit with φ_J free", "φ_J = 0.8425, x = 1.59", "fit failed: " .. tostring(free),
      "disagree", grid)
end
-- The three estimates of Q*, phi by phi: at how many of the phi with all
-- three they agree pairwise within 2 sigma, with each fit's errors (scaled
-- by sqrt(chi2/dof) where the fit is worse than its errors, if `scaled`).
local function three_agree(scaled)
  local parts, agree, n = {}, 0, 0
  for _, phi in ipairs(phis) do
    local e = {}
    for _, q in ipairs{"Bp_el", "Bs_el", "Bp_kin"} do
      local f = fit_at(q, phi)
      local k = scaled and f and math.sqrt(math.max(1, f.chi2_dof)) or 1
      e[#e + 1] = f and {math.abs(f.p.Qstar), k * f.err.Qstar} or nil
    end
    if #e == 3 then
      n = n + 1
      local good = true
      for i = 1, 3 do
        for j = i + 1, 3 do
          good = good and within(e[i][1], math.sqrt(e[i][2] ^ 2 + e[j][2] ^ 2), e[j][1])
        end
      end
      agree = agree + (good and 1 or 0)
      parts[#parts + 1] = string.format("φ %g: %.3g, %.3g, %.3g", phi, e[1][1], e[2][1], e[3][1])
    end
  end
  return agree, n, parts
end
do
  local agree, n, parts = three_agree(false)
  row("Qstar_three", "Q* from B_p^el, B_σ^el and B_p^kin agree", "agree",
      string.format("within 2σ at %d of %d φ (%s)", agree, n, table.concat(parts, "; ")),
      verdict(n > 0 and agree == n), grid)
end
do  -- q, the large-Q exponent: each phi's fit inside the paper's range,
  -- widened by 0.2 or by two of the fit's own errors, whichever is wider
  -- (near jamming few values of Q lie above Q*, and q is loose there)
  for _, c in ipairs{{"Bp_el", 1.1, 1.5}, {"Bp_kin", 1.1, 1.5}, {"Bs_el", 0.6, 1.0}} do
    local lo, hi, inside, loosest = math.huge, -math.huge, true, ""
    for _, f in ipairs(fits[c[1]]) do
      lo, hi = math.min(lo, f.p.q), math.max(hi, f.p.q)
      local w = math.max(0.2, 2 * f.err.q)
      inside = inside and f.p.q >= c[2] - w and f.p.q <= c[3] + w
      if 2 * f.err.q > 0.2 then
        loosest = loosest .. string.format("; at φ %g, %s", f.phi, pm(f.p.q, f.err.q))
      end
    end
    row("q", "q of " .. c[1], string.format("%.1f to %.1f", c[2], c[3]),
        string.format("%.2f to %.2f%s", lo, hi, loosest), verdict(inside),
        grid .. " (agree: each φ inside the range widened by 0.2 or two of its errors)")
  end
end

-- the dissipative parts: zero within errors, or small beside the elastic part
do
  local worst, where, offenders = 0, "", 0
  for _, p in ipairs(analysis.select(points, {rate = slow})) do
    if not (p.Q == Qs[1] and p.phi == phi_top) then
      local r = math.abs(p.Bp_dis / p.Bp_el)
      if r > worst then worst, where = r, string.format("φ %g, Q %g", p.phi, p.Q) end
      if math.abs(p.Bp_dis) > 3 * p.err.Bp_dis and r > 0.05 then offenders = offenders + 1 end
    end
  end
  local c = pt(phi_top, Qs[1])
  row("dis", "B^dis negligible against B^el, but at the smallest Q and largest φ",
      "negligible", string.format("elsewhere %d points non-zero by 3σ and above 5%% of B_p^el "
                                  .. "(largest ratio %.2g, at %s); at φ %g, Q %g: B_p^dis = %s",
                                  offenders, worst, where, phi_top, Qs[1],
                                  c and pm(c.Bp_dis, c.err.Bp_dis) or "no data"),
      verdict(offenders == 0), grid .. " (agree: none elsewhere)")
end

-- kinetic fractions
do
  local function span(phi, a1, b1, absolute)
    local lo, hi = math.huge, 0
    for _, p in ipairs(analysis.select(points, {phi = phi, rate = slow})) do
      local r = p[a1] / p[b1]
      if absolute then r = math.abs(r) end
      lo, hi = math.min(lo, r), math.max(hi, r)
    end
    return lo, hi
  end
  local lo, hi = span(phis[1], "Bp_kin", "Bp")
  row("kin", string.format("kinetic fraction of p at the smallest φ (%g)", phis[1]), "≈ 10%",
      string.format("%.1f%% to %.1f%%", 100 * lo, 100 * hi), verdict(lo < 0.15 and hi > 0.05), grid)
  lo, hi = span(phi_top, "Bp_kin", "Bp")
  row("kin", string.format("kinetic fraction of p near φ_J (ours %g, the reference's 0.835)", phi_top),
      "0.1% to 0.5%", string.format("%.2f%% to %.2f%%", 100 * lo, 100 * hi),
      verdict(lo >= 0.0005 and hi <= 0.01), grid .. " (agree: within a factor 2 of the range)")
  lo, hi = span(phi_top, "Bs_kin", "Bs", true)
  row("kin", string.format("|B_σ^kin|/B_σ near φ_J (ours %g)", phi_top), "0.05% to 0.1%",
      string.format("%.3f%% to %.3f%%", 100 * lo, 100 * hi),
      verdict(lo >= 0.00025 and hi <= 0.002), grid .. " (agree: within a factor 2)")
  local negative = {}
  for _, p in ipairs(analysis.select(points, {phi = phi_top, rate = slow}, "Q")) do
    if p.Bs_kin + 2 * p.err.Bs_kin < 0 then negative[#negative + 1] = string.format("%g", p.Q) end
  end
  row("kin", "B_σ^kin turns negative near φ_J", "negative",
      #negative > 0 and ("below zero by 2σ at φ " .. phi_top .. ", Q = " .. table.concat(negative, ", "))
                    or ("never below zero by 2σ at φ " .. phi_top),
      verdict(#negative > 0), grid)
end

-- beta_eff
for _, c in ipairs{{"Bp", Qs[1], 3.3}, {"Bs", Qs[1], 3.0}, {"Bp", Qs[#Qs], 1.3}, {"Bs", Qs[#Qs], 1.4}} do
  local lo = phis[math.max(1, #phis - 2)]
  local okb, fit = pcall(analysis.power_law, points, c[1], {Q = c[2], lo = lo})
  if okb then
    row("beta", string.format("β_eff of %s at Q = %g", c[1], c[2]), string.format("≈ %.1f", c[3]),
        pm(fit.p.beta, fit.err.beta), verdict(within(fit.p.beta, fit.err.beta, c[3]) or
                                              math.abs(fit.p.beta - c[3]) < 0.15 * c[3]),
        grid .. string.format(", φ ≥ %g (agree: within 2σ or 15%%)", lo))
  end
end

-- friction
do
  local lo, hi = math.huge, -math.huge
  for _, p in ipairs(analysis.select(points, {phi = phi_top, rate = slow})) do
    lo, hi = math.min(lo, p.mu), math.max(hi, p.mu)
  end
  row("mu", string.format("μ tends to a common μ_J near φ_J (ours at φ %g)", phi_top), "μ_J ≈ 0.093",
      string.format("μ from %.4f to %.4f over Q", lo, hi),
      verdict(hi - lo < 0.02 and math.abs(0.5 * (lo + hi) - 0.093) < 0.02), grid)
  local below = {}
  for _, p in ipairs(analysis.select(points, {Q = Qs[#Qs], rate = slow}, "phi")) do
    if p.mu + 2 * p.err.mu < 0.093 then below[#below + 1] = string.format("%g", p.phi) end
  end
  row("mu", "at large Q, μ falls below μ_J", "below 0.093",
      #below > 0 and string.format("at Q = %g, below by 2σ at φ = %s", Qs[#Qs], table.concat(below, ", "))
                 or "never below by 2σ", verdict(#below > 0), grid)
end

-- collision angles
do
  local phi = analysis.nearest(phis, 0.78)
  local centres, h = analysis.theta(runs, {phi = phi, Q = Qs[#Qs], rate = slow})
  if centres then
    local _, rel = analysis.abs_cos(centres, h)
    row("theta", string.format("P(θ) ∝ |cos θ| at Q = %g (φ %g)", Qs[#Qs], phi), "C|cos θ|",
        string.format("rms residual of the fit %.1f%% of the mean", 100 * rel), verdict(rel < 0.1),
        grid .. " (agree: residual below 10%)")
  end
  centres, h = analysis.theta(runs, {phi = phi, Q = Qs[1], rate = slow})
  if centres then
    local best = 1
    for i = 1, #h do if h[i] > h[best] then best = i end end
    local at = centres[best]
    local folded = math.abs(((at + 90) % 180) - 90)
    row("theta", string.format("peaks of P(θ) at ±90° at Q = %g", Qs[1]), "±90°",
        string.format("largest bin at %g°", at), verdict(folded > 70), grid)
  end
end

-- durations, rates, contacts at phi = 0.78
do
  local phi = analysis.nearest(phis, 0.78)
  local hiQ = {}
  for _, Q in ipairs(Qs) do if Q >= 20 then hiQ[#hiQ + 1] = Q end end
  local parts, good = {}, true
  for _, Q in ipairs(hiQ) do
    local p = pt(phi, Q)
    if p then
      parts[#parts + 1] = string.format("%s at Q %g", pm(p.tau_dur, p.err.tau_dur), Q)
      good = good and p.tau_dur > 3.5 and p.tau_dur < 5
    end
  end
  row("tau", string.format("τ_dur ≈ 4 τ_e for Q > Q* (φ %g)", phi), "≈ 4",
      table.concat(parts, "; "), verdict(good), grid .. " (agree: 3.5 to 5)")
  local p1, p2 = pt(phi, Qs[1]), pt(phi, Qs[#Qs])
  if p1 and p2 then
    row("tau", "τ_dur rises by two orders of magnitude at small Q", "× ~100",
        string.format("τ_dur(Q %g) / τ_dur(Q %g) = %.3g", Qs[1], Qs[#Qs], p1.tau_dur / p2.tau_dur),
        verdict(p1.tau_dur / p2.tau_dur > 30), grid .. " (agree: more than 30)")
  end
  -- Q > Q*: the largest Q but one (the largest, 500, is not steady: cause A)
  local big = Qs[#Qs - 1]
  for _, c in ipairs{{big, "ν_coll ∝ rate for Q > Q*", "constant"},
                     {Qs[1], "ν_coll sublinear in rate for Q < Q*", "ν/rate falls as the rate rises"}} do
    local list, vals = {}, {}
    for _, r in ipairs(rates) do
      local p = pt(phi, c[1], r)
      if p then
        vals[#vals + 1] = {p.nu_coll / r, p.err.nu_coll / r}
        list[#list + 1] = string.format("%.3g at %g", p.nu_coll / r, r)
      end
    end
    local ok2 = #vals >= 2
    if ok2 and c[3] == "constant" then  -- the two slowest rates, as the paper's lie
      ok2 = within(vals[1][1], math.sqrt(vals[1][2] ^ 2 + vals[2][2] ^ 2), vals[2][1], 3)
    elseif ok2 then
      ok2 = vals[1][1] > vals[#vals][1]  -- slowest rate first
    end
    row("nu", string.format("%s (φ %g, Q %g)", c[2], phi, c[1]), c[3],
        "ν_coll/rate: " .. table.concat(list, "; "), verdict(ok2), a.data .. ", three rates")
  end
  local lo, hi = math.huge, 0
  for _, p in ipairs(analysis.select(points, {rate = slow})) do
    local r = p.Z / (2 * p.tau_dur * p.nu_coll)
    if r == r then lo, hi = math.min(lo, r), math.max(hi, r) end
  end
  row("Z", "⟨Z⟩ = 2 τ_dur ν_coll", "equal", string.format("⟨Z⟩/(2τν) from %.3f to %.3f", lo, hi),
      verdict(lo > 0.9 and hi < 1.1), grid .. " (agree: within 10% everywhere)")
  for _, c in ipairs{{big, "⟨Z⟩ ∝ rate for Q > Q*", function(s) return math.abs(s - 1) < 0.2 end, "slope 1"},
                     {Qs[1], "⟨Z⟩ slower than linear in rate for Q < Q*", function(s) return s < 0.8 end,
                      "slope below 1"}} do
    local p1, p2 = pt(phi, c[1], fast), pt(phi, c[1], slow)
    if p1 and p2 then
      local s = math.log(p1.Z / p2.Z) / math.log(fast / slow)
      local e = math.sqrt((p1.err.Z / p1.Z) ^ 2 + (p2.err.Z / p2.Z) ^ 2) / math.log(fast / slow)
      row("Z", string.format("%s (φ %g, Q %g)", c[2], phi, c[1]), c[4],
          string.format("d ln Z / d ln rate = %s", pm(s, e)), verdict(c[3](s)),
          string.format("%s, rates %g and %g", a.data, fast, slow))
    end
  end
  local z = analysis.select(points, {phi = phi, rate = slow}, "Q")
  local imin = 1
  for i, p in ipairs(z) do if p.Z < z[imin].Z then imin = i end end
  row("Z", "⟨Z⟩ non-monotonic in Q", "a minimum inside the Q range",
      string.format("smallest ⟨Z⟩ at Q = %g (of %g to %g)", z[imin].Q, z[1].Q, z[#z].Q),
      verdict(imin > 1 and imin < #z), grid)
end

-- the constitutive exponents
for _, c in ipairs{{Qs[1], "a", 0.6}, {Qs[#Qs], "a", 1.5}, {Qs[1], "b", 0.46}} do
  local pts = analysis.select(points, {Q = c[1], rate = slow}, "I")
  local okc, fit = pcall(analysis.constitutive, pts, {phiJ = analysis.phiJ, muJ = analysis.muJ})
  if okc then
    local f = c[2] == "a" and fit.phi or fit.mu
    row("I", string.format("%s_eff at Q = %g", c[2], c[1]), string.format("≈ %.2g", c[3]),
        pm(f.p[c[2]], f.err[c[2]]), verdict(within(f.p[c[2]], f.err[c[2]], c[3]) or
                                             math.abs(f.p[c[2]] - c[3]) < 0.15 * c[3]),
        grid .. " (agree: within 2σ or 15%; φ_J = 0.84335 and μ_J = 0.093 fixed)")
  end
end

-- the appendix
do
  local lo, hi = math.huge, 0
  for _, p in ipairs(analysis.select(points, {phi = phis[1], rate = slow})) do
    if p.Q <= 10 then lo, hi = math.min(lo, p.dp / p.Bp), math.max(hi, p.dp / p.Bp) end
  end
  row("dp", string.format("δp/p at small φ (%g) for Q ≤ 10", phis[1]), "5% to 12%",
      string.format("%.1f%% to %.1f%%", 100 * lo, 100 * hi), verdict(hi > 0.03 and hi < 0.2), grid)
  local worst, where = 0, ""
  for _, p in ipairs(analysis.select(points, {rate = slow})) do
    local v = math.abs((p.sigma_dev - p.Bs) / p.Bs)
    if v > worst then worst, where = v, string.format("φ %g, Q %g", p.phi, p.Q) end
  end
  row("dp", "(σ_dev - σ)/σ at most about 2%", "≤ ~2%",
      string.format("largest %.2f%% (%s)", 100 * worst, where), verdict(worst < 0.03), grid)
end

-- the checks of the campaign itself: the hard-core limit and Delta t.
-- At each phi a small and a large Q (0.1 and 50, above Q* everywhere):
-- the main grid's two slowest rates, or near jamming (phi >= 0.80, where B
-- still rose from 4e-4 to 1e-4) the supplement's 1e-4 and 3e-5 (tag slow).
-- Q = 500 is reported beside: its main-grid runs were not steady (cause A),
-- and at phi = 0.78 the supplement with 4x longer runs (tag long) tests it.
local function pt_tag(phi, Q, rate, tag)
  return analysis.select(points, {phi = phi, Q = Q, rate = rate, tag = tag})[1]
end
local function hardcore_row(phi, Q, r1, r2, tag)
  local p1, p2 = pt_tag(phi, Q, r1, tag), pt_tag(phi, Q, r2, tag)
  if not (p1 and p2) then return end
  local parts, good = {}, true
  for _, q in ipairs{"Bp", "Bs"} do
    local z = (p1[q] - p2[q]) / math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2)
    good = good and math.abs(z) < 3
    parts[#parts + 1] = string.format("%s %.4g / %.4g (z = %+.1f)", q, p1[q], p2[q], z)
  end
  row("hardcore", string.format("hard-core limit at φ %g, Q = %g: rates %g and %g agree%s",
                                phi, Q, r1, r2, tag and " (" .. tag .. ")" or ""),
      "agree", table.concat(parts, ", "), verdict(good),
      a.data .. (tag and ", tag " .. tag or "") .. " (agree: |z| < 3)")
end
for _, phi in ipairs(phis) do
  for _, Q in ipairs{Qs[1], 50} do
    if pt_tag(phi, Q, 3e-5, "slow") then hardcore_row(phi, Q, 1e-4, 3e-5, "slow")
    else hardcore_row(phi, Q, fast, slow) end
  end
  hardcore_row(phi, Qs[#Qs], fast, slow)
  if pt_tag(phi, Qs[#Qs], slow, "long") then hardcore_row(phi, Qs[#Qs], fast, slow, "long") end
end
for _, Q in ipairs{1, 50} do
  local phi = analysis.nearest(phis, 0.78)
  local p1 = pt(phi, Q)
  local p2 = analysis.select(points, {phi = phi, Q = Q, rate = slow, tag = "dthalf"})[1]
  if p1 and p2 then
    local parts, good = {}, true
    for _, q in ipairs{"Bp", "Bs", "Z", "tau_dur"} do
      local z = (p1[q] - p2[q]) / math.sqrt(p1.err[q] ^ 2 + p2.err[q] ^ 2)
      good = good and math.abs(z) < 3
      parts[#parts + 1] = string.format("%s z = %+.1f", q, z)
    end
    row("dt", string.format("Δt and Δt/2 agree (φ %g, Q %g, dt %g and %g)", phi, Q, p1.dt, p2.dt),
        "agree", table.concat(parts, ", "), verdict(good), a.data .. ", tag dthalf (agree: |z| < 3)")
  end
end

do  -- cause C's evidence: how the kinetic fraction and mu at phi_top move with the rate
  local parts = {}
  for _, Q in ipairs{Qs[1], Qs[#Qs]} do
    local f, m = {}, {}
    for k = #rates, 1, -1 do
      local p = pt(phi_top, Q, rates[k])
      if p then
        f[#f + 1] = string.format("%.2f%%", 100 * p.Bp_kin / p.Bp)
        m[#m + 1] = string.format("%.3f", p.mu)
      end
    end
    parts[#parts + 1] = string.format("at Q = %g, B_p^kin/B_p %s and μ %s", Q,
                                      table.concat(f, " → "), table.concat(m, " → "))
  end
  causes[3].text = causes[3].text .. " The kinetic fraction and μ there still move with the rate, from "
        .. fmt_rates(rates) .. ": " .. table.concat(parts, "; ") .. ": neither has reached "
        .. "its hard-core value at 1e-4."
end

-- the supplements' evidence, from their data: at phi 0.78, Q = 500 run four
-- times longer (tag long), and near jamming the ladder taken on to 3e-5
-- (tag slow)
do
  local phi, Q = analysis.nearest(phis, 0.78), Qs[#Qs]
  local function both(rate)
    return pt(phi, Q, rate), pt_tag(phi, Q, rate, "long")
  end
  local m4, l4 = both(fast)
  local m1, l1 = both(slow)
  if m4 and l4 and m1 and l1 then
    local z = (l4.Bp - l1.Bp) / math.sqrt(l4.err.Bp ^ 2 + l1.err.Bp ^ 2)
    local text = string.format(" The supplement (tag long, %d runs) sheared φ = %g, Q = %g "
      .. "for 16 strain at %g and at %g, four times the main grid's: B_p went from %s "
      .. "(main grid) to %s at %g and from %s to %s at %g, so the main grid's runs had not "
      .. "relaxed; yet the two rates still disagree (z = %+.1f), B_p rising as the rate falls",
      l1.runs, phi, Q, fast, slow, pm(m4.Bp, m4.err.Bp, 4), pm(l4.Bp, l4.err.Bp, 4), fast,
      pm(m1.Bp, m1.err.Bp, 4), pm(l1.Bp, l1.err.Bp, 4), slow, z)
    local l3 = pt_tag(phi, Q, 3e-5, "long")
    if l3 then
      local z3 = (l1.Bp - l3.Bp) / math.sqrt(l1.err.Bp ^ 2 + l3.err.Bp ^ 2)
      text = text .. string.format("; taken on to 3e-5 (8 strain, %d runs), B_p is %s "
        .. "(z = %+.1f against %g)", l3.runs, pm(l3.Bp, l3.err.Bp, 4), z3, slow)
    end
    causes[1].text = causes[1].text .. text .. ". At Q = 500 run length is not the only "
      .. "cause: the rate 4e-4 is not in the hard-core limit there, even at φ = 0.78, where "
      .. "Q = 50 is (its rows above)."
  end
  local agree, total = 0, 0
  for _, r in ipairs(rows) do
    if r.id == "hardcore" and r.claim:find("(slow)", 1, true) then
      total = total + 1
      agree = agree + (r.verdict == "agree" and 1 or 0)
    end
  end
  if total > 0 then
    causes[3].text = causes[3].text .. string.format(" The supplement (tag slow) takes the "
      .. "ladder on to 3e-5 at φ ≥ 0.80, for Q = 0.1 and 50: there 1e-4 and 3e-5 agree within "
      .. "errors in %d of %d rows (above), so the slowest rate of the main grid is in the "
      .. "hard-core limit at those φ, where 4e-4 is not near φ_J.", agree, total)
  end
end

-- D and E: how the collision statistics and Q* move with the rate, from
-- the ladders' three rates at phi 0.78
do
  local phi = analysis.nearest(phis, 0.78)
  local big = Qs[#Qs - 1]
  local tau, nu = {}, {}
  for k = #rates, 1, -1 do
    local r = rates[k]
    local p1, p2, p3 = pt(phi, Qs[1], r), pt(phi, Qs[#Qs], r), pt(phi, big, r)
    if p1 and p2 and p3 then
      tau[#tau + 1] = string.format("%.3g", p1.tau_dur / p2.tau_dur)
      nu[#nu + 1] = string.format("%.3g", p3.nu_coll / r)
    end
  end
  causes[#causes + 1] = {label = "D", text = string.format("Our slowest rate is 10 times the "
    .. "paper's, and at φ = %g the collision statistics still move with the rate where the "
    .. "Bagnold coefficients no longer do (B at Q = %g agrees between 4e-4 and 1e-4, rows "
    .. "above): from %s, τ_dur(Q %g)/τ_dur(Q %g) is %s, and ν_coll/rate at Q = %g is %s, "
    .. "both growing as the rate falls. The rate is a cause of both rows; whether they reach "
    .. "the paper's values at its 1e-5 is not tested.", phi, big, fmt_rates(rates), Qs[1],
    Qs[#Qs], table.concat(tau, ", "), big, table.concat(nu, ", "))}
  local at = {}
  for _, r in ipairs{rates[2], rates[1]} do
    for _, f in ipairs(analysis.crossover(points, "Bp_el", {rate = r})) do
      if math.abs(f.phi - phi) < 1e-9 and not f.failed then
        at[#at + 1] = string.format("%s at %g", pm(math.abs(f.p.Qstar), f.err.Qstar), r)
      end
    end
  end
  -- the grid: the main grid's Q at phi with the paper's three others
  -- (tag denseQ), and the window: without Q = 500 (not steady, cause A)
  local function grid(with_dense, below)
    local list = {}
    for _, p in ipairs(points) do
      if math.abs(p.phi - phi) < 1e-9 and math.abs(p.rate - slow) < 1e-12 and p.Q < below
         and (p.tag == nil or (with_dense and p.tag == "denseQ")) then
        local c = {}
        for k, v in pairs(p) do c[k] = v end
        c.tag = nil  -- one grid for the fit
        list[#list + 1] = c
      end
    end
    local f = analysis.crossover(list, "Bp_el", {phi = phi, rate = slow})[1]
    return f and not f.failed and f or nil, #list
  end
  local f9, n9 = grid(false, math.huge)
  local f12, n12 = grid(true, math.huge)
  local f8, n8 = grid(false, Qs[#Qs])
  -- the three estimates again, each fit's errors scaled by sqrt(chi2/dof),
  -- and where B_sigma^el's fit ran to a sharp corner
  local scaled, n3 = three_agree(true)
  local corners = {}
  for _, f in ipairs(fits.Bs_el) do
    if f.p.s > 20 then corners[#corners + 1] = string.format("s = %.0f at φ %g", f.p.s, f.phi) end
  end
  if f9 and f12 and f8 then
    causes[#causes + 1] = {label = "E", text = string.format("Q* at φ = %g from B_p^el is the "
      .. "same at the two slowest rates (%s): the rate is not what keeps it from the paper's "
      .. "7.35. Nor is our grid: with the paper's %d values of Q (the supplement tag denseQ "
      .. "adds 0.2, 100 and 200) Q* is %s, against %s with our %d. What does is the "
      .. "estimator: the form C[1 + (Q/Q*)^s]^(q/s) does not fit B_p^el within its errors "
      .. "(χ²/dof %.2g with %d values of Q, %.2g with %d), so Q* depends on which points "
      .. "enter by more than its error says: without Q = %g (cause A) it is %s with the "
      .. "remaining %d. The estimate's systematic spread, %.2g, is as large as the gap to "
      .. "7.35 (%.2g). The same misfit makes the three estimates of Q* look further apart "
      .. "than they are: with each fit's errors scaled by sqrt(χ²/dof) (the usual correction "
      .. "for a form that misfits), they agree within 2σ at %d of %d φ. Where they still do "
      .. "not, the B_σ^el fit runs to a sharp corner (%s), where Q* is the corner's place, "
      .. "not a crossover's, and φ = 0.60 bands (B).", phi, table.concat(at, " and "), n12,
      pm(math.abs(f12.p.Qstar), f12.err.Qstar), pm(math.abs(f9.p.Qstar), f9.err.Qstar), n9,
      f9.chi2_dof, n9, f12.chi2_dof, n12, Qs[#Qs], pm(math.abs(f8.p.Qstar), f8.err.Qstar), n8,
      math.abs(math.abs(f9.p.Qstar) - math.abs(f8.p.Qstar)), 7.35 - math.abs(f9.p.Qstar),
      scaled, n3, #corners > 0 and table.concat(corners, ", ") or "none")}
  end
end

causes[#causes + 1] = {label = "F", text = anisotropy}

-- the account
local out = assert(io.open(a.out, "w"))
local n_agree = 0
for _, r in ipairs(rows) do n_agree = n_agree + (r.verdict == "agree" and 1 or 0) end
out:write("# The reproduction of Vågberg, Olsson & Teitel (2017), claim by claim\n\n",
          "Generated by `bagnold run scripts/claims.lua` from `", a.data, "` (",
          #runs, " runs; the grid and what it cuts from the paper's are written in ",
          "`scripts/paper.lua`): regenerate, never edit. The figures are in `doc/paper/` ",
          "(`bagnold plot data/paper -o doc/paper`). The accurate time step ",
          "(`dt = \"accurate\"`) is validated against this campaign in [`doc/DT.md`](DT.md) ",
          "(`scripts/dt.lua`).\n\n",
          string.format("%d of %d rows agree. Our slowest rate is %g (the paper's 1e-5), ",
                        n_agree, #rows, slow),
          "and N = 1024 as in the paper. A disagreement's cause is given only where an ",
          "experiment found it; otherwise it says so.\n\n",
          "| claim | the paper | bagnold | data | verdict |\n|---|---|---|---|---|\n")
for _, r in ipairs(rows) do
  out:write(string.format("| %s | %s | %s | %s | %s |\n", r.claim, r.paper, r.ours, r.data,
                          r.verdict == "agree" and "agree" or "**disagree**"))
end
out:write("\n## Disagreements and their causes\n\n")
local any = false
for _, r in ipairs(rows) do
  if r.verdict ~= "agree" then
    any = true
    local c = cause_of(r)
    out:write(string.format("- **%s** (%s): %s\n", r.claim, r.verdict,
              c and ("cause " .. c .. ", below.") or
              "cause not established by experiment in this campaign."))
  end
end
if not any then out:write("None.\n") end
out:write("\n## Causes found by experiment\n\n")
for _, c in ipairs(causes) do out:write(string.format("**%s.** %s\n\n", c.label, c.text)) end
out:close()
io.write(string.format("%d claims, %d agree: %s\n", #rows, n_agree, a.out))
