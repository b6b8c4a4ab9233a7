-- bagnold.figures: the reference's figures from a results directory, a set
-- of bagnold.plot's (plot.set) drawn by gnuplot (PNG and SVG).
--
--   bagnold plot RESULTS [FIGURE ...] [-o DIR]      (DIR defaults to RESULTS/figures)
--   bagnold plot --help                             the figures' names
--   require("bagnold.figures").all(store_or_dir, {out = DIR, only = {...}})
--   require("bagnold.figures").names()
--
-- Figures are drawn from the main grid (runs without a tag; --tag picks
-- another sweep) at its slowest rate where the grid is nearly whole, with
-- a slower rate's few points drawn filled over it, unless they are about rates. A figure the results cannot
-- support, or a fit they cannot support, is skipped with a one-line note.
-- Drawing a figure replaces its old files; files of other names are left.
-- Each figure is one add(names, make) below; a figure of your own needs
-- only bagnold.plot (see its top).
local bagnold = require "bagnold"
local plot = require "bagnold.plot"
local analysis = require "bagnold.analysis"
local points_of = require "bagnold.points"
local oscillatory = require "bagnold.oscillatory"

-- the reference's figures are of steady shear: an oscillation's runs are
-- left to G_gamma0 (bagnold.oscillatory), which reads the runs themselves
local function steady_points(runs)
  local _, steady = points_of.oscillated(runs)
  return points_of.of(steady)
end
local M = plot.set{who = "plot", command = "bagnold plot", about = "the reference's figures",
                   points = steady_points}
local add = M.add
local series, get, ratio, curve, fmt = plot.series, plot.get, plot.ratio, plot.curve, plot.fmt

-- Why a fit failed, for a note: its message without the code position
-- ("bagnold/analysis.lua:236: "), which tells a reader of figures nothing.
local function why_not(err) return (tostring(err):gsub("^[%w_/.-]+%.lua:%d+: ", "")) end

local function close_enough(a, b) return math.abs(a - b) <= 1e-9 * math.max(1, math.abs(a)) end

-- The rate a figure is drawn at: the slowest at which the grid is nearly
-- whole (3/4 of the (phi, Q) of the best-covered rate), so that a rung
-- still being run, or one kept for a few phi (the reference's 1e-6 at 0.60
-- and 0.835), is drawn beside it, not in its place. Also the next slower
-- rate (nil: none), drawn over it where it exists, and the next faster.
local function main_rate(points)
  local rates = analysis.values(points, "rate")
  local most, count = 0, {}
  for i, rate in ipairs(rates) do
    count[i] = #analysis.select(points, {rate = rate})
    most = math.max(most, count[i])
  end
  for i, rate in ipairs(rates) do
    if count[i] >= 0.75 * most then return rate, rates[i - 1], rates[i + 1] end
  end
end

-- A fit's curve is black and dashed, never a data series' colour; the
-- first of a figure's fits has the legend entry `label`, the rest none.
local function fit_style(line, list, label)
  line.color, line.dt = -1, 2
  local first = true
  for _, s in ipairs(list) do if s.lines and s.color == -1 and s.dt == 2 then first = false end end
  line.label = first and label or ""
  return line
end

-- The points at the main rate, one series per phi, against Q, with the
-- slower rate's points (filled, dashed) where there are any; with the
-- crossover fits drawn, and a note for each phi where there is none.
-- Returns the series, the rate and the slower rate if it was drawn
-- (main_only: never, where a figure's filled marks mean something else).
local function per_phi(points, f, fits, notes, what, main_only)
  local rate, slower = main_rate(points)
  if main_only then slower = nil end
  local list, curves, overlaid = {}, {}, nil
  for k, phi in ipairs(analysis.values(points, "phi")) do
    local pts = analysis.select(points, {phi = phi, rate = rate}, "Q")
    local s = series(pts, "Q", f, "φ = " .. fmt(phi))
    s.color = k
    list[#list + 1] = s
    local slow = slower and analysis.select(points, {phi = phi, rate = slower}, "Q") or {}
    if #slow > 0 then
      local o = series(slow, "Q", f, "")
      o.color, o.filled, o.dt = k, true, 2
      list[#list + 1], overlaid = o, slower
    end
    if fits then
      local found = false
      for _, fit in ipairs(fits) do
        if close_enough(fit.phi, phi) then
          found = true
          if fit.failed then
            notes[#notes + 1] = string.format("%s: no crossover fit at φ = %s: it did not "
                                              .. "converge", what, fmt(phi))
          else
            curves[#curves + 1] = fit_style(curve("crossover", fit.p, pts[1].Q, pts[#pts].Q),
                                            curves, "crossover fits")
          end
        end
      end
      if not found then
        notes[#notes + 1] = string.format("%s: no crossover fit at φ = %s: it needs at least 5 "
                                          .. "values of Q, and has %d", what, fmt(phi), #pts)
      end
    end
  end
  table.move(curves, 1, #curves, #list + 1, list)  -- the legend's data first, then the fits
  return list, rate, overlaid
end

-- "rate R", or "rate R (filled: S)" where the slower rate is drawn too.
local function rates_said(rate, slower)
  return "rate " .. fmt(rate) .. (slower and ", filled: " .. fmt(slower) or "")
end

-- Q* at phi from the crossover fit of B_p^el at the main rate (nil: none).
local function qstar_at(points, phi)
  local fit = analysis.crossover(points, "Bp_el", {phi = phi, rate = main_rate(points)})[1]
  if fit and not fit.failed then return math.abs(fit.p.Qstar) end
end

-- The dashed vertical line at the reference's phi_J.
local function phiJ_mark() return {x = analysis.phiJ, label = "φ_J"} end

local function per_Q(points, key, f, match)
  local rate = main_rate(points)
  local list = {}
  for k, Q in ipairs(analysis.values(points, "Q")) do
    local m = {Q = Q, rate = rate}
    for a, b in pairs(match or {}) do m[a] = b end
    local pts = analysis.select(points, m, key)
    local s = series(pts, key, f, "Q = " .. fmt(Q))
    s.color = k
    list[#list + 1] = s
  end
  return list, rate
end

local function needs(points, key, n, what)
  local have = #analysis.values(points, key)
  if have < n then return string.format("needs at least %d values of %s (has %d)", n, what, have) end
end

-- Figs. 1-3: each part of B_p and B_sigma against Q, per phi. The elastic
-- parts and B_p^kin on log axes with their crossover fits (Fig. 5 reads Q*
-- from them); the dissipative parts, zero within errors, and B_sigma^kin,
-- which changes sign, on linear ones, as the reference draws them.
local parts = {{"el", "elastic"}, {"dis", "dissipative"}, {"kin", "kinetic"}}
for _, stress in ipairs{{"Bp", "B_p"}, {"Bs", "B_σ"}} do
  for _, part in ipairs(parts) do
    local q = stress[1] .. "_" .. part[1]
    local name = q .. "_Q"
    local logy = part[1] == "el" or q == "Bp_kin"
    add(name, function(points, _, _, _, notes)
      local why = needs(points, "Q", 2, "Q")
      if why then return nil, why end
      local fits = logy and analysis.crossover(points, q, {rate = main_rate(points)}) or nil
      local s, rate, slower = per_phi(points, get(q), fits, notes, name)
      local negative = 0
      for _, x in ipairs(s) do
        for i = 1, #x.y do if x.y[i] < 0 and not x.lines then negative = negative + 1 end end
      end
      if logy and negative > 0 then
        notes[#notes + 1] = string.format("%s: %d negative values not drawn on the log axis",
                                          name, negative)
      end
      return {title = string.format("%s part of %s (%s)", part[2], stress[2],
                                    rates_said(rate, slower)),
              xlabel = "Q", ylabel = stress[2] .. "^{" .. part[1] .. "}", logx = true,
              logy = logy, zero = not logy, series = s}
    end)
  end
end

-- Fig. 4: the kinetic fractions.
add({"kinetic_fraction_p_Q", "kinetic_fraction_s_Q"}, function(points)
  local why = needs(points, "Q", 2, "Q")
  if why then return nil, why end
  local p, rate, slower = per_phi(points, ratio("Bp_kin", "Bp"))
  local s = per_phi(points, ratio("Bs_kin", "Bs", true))
  local said = " (" .. rates_said(rate, slower) .. ")"
  return {{name = "kinetic_fraction_p_Q", title = "kinetic fraction of the pressure" .. said,
           xlabel = "Q", ylabel = "B_p^{kin}/B_p", logx = true, logy = true, series = p},
          {name = "kinetic_fraction_s_Q", title = "kinetic fraction of the shear stress" .. said,
           xlabel = "Q", ylabel = "|B_σ^{kin}|/B_σ", logx = true, logy = true, series = s}}
end)

-- Fig. 5: Q*(phi) from three quantities, the fits with phi_J fixed and free, and q(phi).
add({"qstar_phi", "q_phi"}, function(points, _, _, _, notes)
  local list, qs = {}, {}
  local sources = {{"Bp_el", "B_p^{el}"}, {"Bs_el", "B_σ^{el}"}, {"Bp_kin", "B_p^{kin}"}}
  local lo, hi = math.huge, -math.huge
  local rate = main_rate(points)
  for k, src in ipairs(sources) do
    -- the fits the account judges: steady points, located Q* (analysis.crossovers)
    local good, unlocated = analysis.crossovers(points, src[1], {rate = rate})
    local beyond = {}
    for _, f in ipairs(unlocated) do beyond[#beyond + 1] = string.format("%g", f.phi) end
    if #beyond > 0 then
      notes[#notes + 1] = string.format("qstar_phi, q_phi: %s's Q* not located at φ = %s (outside "
                                        .. "the Q sampled or its error above it): left out", src[1],
                                        table.concat(beyond, ", "))
    end
    local s = {x = {}, y = {}, err = {}, label = "from " .. src[2], color = k, pt = 4 + 2 * k}
    local q = {x = {}, y = {}, err = {}, label = "from " .. src[2], color = k, pt = 4 + 2 * k}
    for i, f in ipairs(good) do
      s.x[i], s.y[i], s.err[i] = f.phi, math.abs(f.p.Qstar), f.err.Qstar
      q.x[i], q.y[i], q.err[i] = f.phi, f.p.q, f.err.q
      lo, hi = math.min(lo, f.phi), math.max(hi, f.phi)
    end
    if #good > 0 then list[#list + 1], qs[#qs + 1] = s, q end
    if k == 1 then
      if #good < 4 then
        return nil, string.format("needs crossover fits of B_p^{el} at 4 or more phi (has %d)", #good)
      end
      for _, which in ipairs{{analysis.phiJ, "φ_J fixed"}, {nil, "φ_J free"}} do
        local ok, fit = pcall(analysis.qstar, good, {phiJ = which[1]})
        if ok then
          local line = {x = {}, y = {}, lines = true, color = -1, dt = which[1] and 1 or 2,
                        label = string.format("fit, %s: x = %.2f ± %.2f", which[2], fit.p.x,
                                              fit.err.x)}
          for i = 0, 40 do
            local phi = lo + (hi - lo) * i / 40
            line.x[#line.x + 1], line.y[#line.y + 1] = phi, bagnold.fit_eval("qstar", fit.p, phi)
          end
          list[#list + 1] = line
        else
          notes[#notes + 1] = "qstar_phi: the fit with " .. which[2] .. " failed: " .. why_not(fit)
        end
      end
    end
  end
  local said = " (rate " .. fmt(rate) .. ")"
  return {{name = "qstar_phi", title = "crossover Q^*" .. said, xlabel = "φ", ylabel = "Q^*",
           logy = true, marks = {phiJ_mark()}, series = list},
          {name = "q_phi", title = "large-Q exponent q of the crossover fits" .. said,
           xlabel = "φ", ylabel = "q", marks = {phiJ_mark()}, series = qs}}
end)

-- Figs. 6-7: B against phi and against phi_J - phi per Q, with beta_eff at the smallest and
-- largest Q.
add({"Bp_phi", "Bs_phi", "Bp_gap", "Bs_gap"}, function(points, _, _, _, notes)
  local why = needs(points, "phi", 2, "phi")
  if why then return nil, why end
  local specs = {}
  local rate = main_rate(points)
  local said = " (rate " .. fmt(rate) .. ")"
  for _, q in ipairs{{"Bp", "B_p"}, {"Bs", "B_σ"}} do
    specs[#specs + 1] = {name = q[1] .. "_phi", title = q[2] .. " against φ" .. said,
                         xlabel = "φ", ylabel = q[2], logy = true, marks = {phiJ_mark()},
                         series = (per_Q(points, "phi", get(q[1])))}
    local gap = {}
    local list = per_Q(points, "phi", get(q[1]))
    for _, x in ipairs(list) do
      local g = {x = {}, y = x.y, err = x.err, label = x.label, color = x.color}
      for i, phi in ipairs(x.x) do g.x[i] = analysis.phiJ - phi end
      gap[#gap + 1] = g
    end
    local Qs = analysis.values(points, "Q")
    local phis = analysis.values(points, "phi")
    for m, Q in ipairs{Qs[1], Qs[#Qs]} do
      -- beta_eff from the three phi closest to jamming, as the paper's bold lines
      local lo = phis[math.max(1, #phis - 2)]
      local ok, fit = pcall(analysis.power_law, points, q[1], {Q = Q, lo = lo, rate = rate})
      if ok then
        local line = {x = {}, y = {}, lines = true, color = -1, dt = m,
                      label = string.format("β_{eff} = %.2f ± %.2f, Q = %s", fit.p.beta,
                                            fit.err.beta, fmt(Q))}
        for i = 0, 20 do
          local d = (analysis.phiJ - phis[#phis]) * ((analysis.phiJ - lo) / (analysis.phiJ - phis[#phis])) ^ (i / 20)
          line.x[#line.x + 1] = d
          line.y[#line.y + 1] = bagnold.fit_eval("power", fit.p, analysis.phiJ - d)
        end
        gap[#gap + 1] = line
      else
        notes[#notes + 1] = string.format("%s_gap: no β_eff fit at Q = %s: %s", q[1], fmt(Q),
                                          why_not(fit))
      end
    end
    specs[#specs + 1] = {name = q[1] .. "_gap", title = q[2] .. " against the distance to jamming"
                                                       .. said,
                         xlabel = "φ_J - φ  (φ_J = " .. analysis.phiJ .. ")", ylabel = q[2],
                         logx = true, logy = true, series = gap}
  end
  return specs
end)

-- Fig. 8: mu against phi per Q.
add("mu_phi", function(points)
  local why = needs(points, "phi", 2, "phi")
  if why then return nil, why end
  local list, rate = per_Q(points, "phi", get("mu"))
  return {title = "macroscopic friction (rate " .. fmt(rate) .. ")", xlabel = "φ",
          ylabel = "μ = σ/p", marks = {phiJ_mark()}, series = list}
end)

-- Figs. 14-15: phi against I with its straight-line fits; phi_J - phi
-- against I with a_eff at the smallest and largest Q; mu against I with
-- the one fit the reference makes, mu = mu_J + c I^b at the smallest Q,
-- where the form holds (the strongly inelastic region).
add({"phi_I", "phiJ_I", "mu_I"}, function(points, _, _, _, notes)
  local why = needs(points, "phi", 2, "phi")
  if why then return nil, why end
  local rate = main_rate(points)
  local lin, lines, gap, mu, mu_fit, mu_line = {}, {}, {}, {}, nil, nil
  local Qs = analysis.values(points, "Q")
  for k, Q in ipairs(Qs) do
    local pts = analysis.select(points, {Q = Q, rate = rate}, "I")
    local s = series(pts, "I", function(p) return p.phi end, "Q = " .. fmt(Q))
    s.err, s.color, s.points, s.pt = nil, k, true, 7
    lin[#lin + 1] = s
    local g = series(pts, "I", function(p) return analysis.phiJ - p.phi end, "Q = " .. fmt(Q))
    g.err, g.color = nil, k
    gap[#gap + 1] = g
    local m = series(pts, "I", get("mu"), "Q = " .. fmt(Q))
    m.color = k
    mu[#mu + 1] = m
    local I1, I2 = pts[1] and pts[1].I, pts[#pts] and pts[#pts].I
    if #pts >= 3 then
      local line = analysis.linear_phi(pts)
      lines[#lines + 1] = fit_style({x = {I1, I2}, y = {line.p.phi0 + line.p.slope * I1,
                                                        line.p.phi0 + line.p.slope * I2},
                                     lines = true}, lines, "linear fits")
    end
    if k == 1 or k == #Qs then
      if #pts >= 4 then
        local ok, fit = pcall(analysis.constitutive, pts, {phiJ = analysis.phiJ,
                                                           muJ = analysis.muJ})
        -- a_eff as the account fits it: over the points of least I, drawn there
        local ok_a, small = pcall(analysis.constitutive, pts, {phiJ = analysis.phiJ,
                                                               muJ = analysis.muJ,
                                                               least = analysis.a_window})
        if ok_a and #small.points >= analysis.a_window then
          local Ia = small.points[#small.points].I
          local line = {x = {}, y = {}, lines = true, color = -1, dt = k == 1 and 1 or 2,
                        label = string.format("a_{eff} = %.2f ± %.2f (%d least I), Q = %s",
                                              small.phi.p.a, small.phi.err.a, analysis.a_window,
                                              fmt(Q))}
          for i = 0, 40 do
            local I = I1 * (Ia / I1) ^ (i / 40)
            line.x[#line.x + 1] = I
            line.y[#line.y + 1] = analysis.phiJ - bagnold.fit_eval("phi_of_I", small.phi.p, I)
          end
          gap[#gap + 1] = line
        else
          notes[#notes + 1] = string.format("phiJ_I: no a_eff fit at Q = %s: %s", fmt(Q),
                                            ok_a and string.format("it needs %d points, and has %d",
                                                                   analysis.a_window, #small.points)
                                                 or why_not(small))
        end
        if ok then
          if k == 1 then
            mu_line = curve("mu_of_I", fit.mu.p, I1, I2, string.format(
              "fit: b_{eff} = %.2f ± %.2f", fit.mu.p.b, fit.mu.err.b), -1)
            mu_fit = " at Q = " .. fmt(Q)
          end
        else
          notes[#notes + 1] = string.format("phiJ_I, mu_I: no constitutive fit at Q = %s: %s",
                                            fmt(Q), why_not(fit))
        end
      else
        notes[#notes + 1] = string.format("phiJ_I, mu_I: no constitutive fit at Q = %s: it "
                                          .. "needs 4 values of φ, and has %d", fmt(Q), #pts)
      end
    end
  end
  local said = " (rate " .. fmt(rate) .. ")"
  table.move(lines, 1, #lines, #lin + 1, lin)  -- the legend's data first, then the fits
  mu[#mu + 1] = mu_line
  return {{name = "phi_I", title = "packing against inertial number" .. said,
           xlabel = "I", ylabel = "φ", series = lin},
          {name = "phiJ_I", title = "distance to jamming against inertial number" .. said,
           xlabel = "I", ylabel = "φ_J - φ  (φ_J = " .. analysis.phiJ .. ")", logx = true,
           logy = true, series = gap},
          {name = "mu_I", title = "friction against inertial number" .. said
                                  .. (mu_fit and "; dashed: μ_J + c I^b" .. mu_fit .. ", μ_J = "
                                      .. analysis.muJ or ""),
           xlabel = "I", ylabel = "μ", logx = true, series = mu}}
end)

-- Fig. 10: P(theta) at phi near 0.78, one panel per Q (the reference's six,
-- Q = 500, 50, 20, 10, 5 and 0.1, where the data has them), with
-- C |cos theta| fitted at the largest Q in its panel.
add("theta_Q", function(points, runs)
  local phi = analysis.nearest(analysis.values(points, "phi"), 0.78)
  local rate = main_rate(points)
  local order = {}
  for _, Q in ipairs(analysis.values(points, "Q")) do
    if analysis.theta(runs, {phi = phi, Q = Q, rate = rate}) then order[#order + 1] = Q end
  end
  if #order == 0 then return nil, "no run holds an angle histogram" end
  table.sort(order, function(a, b) return a > b end)
  local panels = {}
  for _, Q in ipairs(order) do
    for _, want in ipairs{500, 50, 20, 10, 5, 0.1} do
      if close_enough(Q, want) then panels[#panels + 1] = Q end
    end
  end
  if #panels >= 4 then order = panels end
  while #order > 6 do table.remove(order, #order // 2 + 1) end  -- six panels at most
  local list = {}
  for k, Q in ipairs(order) do
    local x, y = analysis.theta(runs, {phi = phi, Q = Q, rate = rate})
    local s = {{x = x, y = y, label = "", color = 1, pt = 7}}
    local title = string.format("(%s) Q = %s", string.char(96 + k), fmt(Q))
    if k == 1 then
      local C = analysis.abs_cos(x, y)
      title = title .. string.format(";  dotted: C|cos θ|, C = %.3g", C)
      local fit = {x = {}, y = {}, lines = true, color = -1, dt = 3, label = ""}
      for i = 0, 180 do
        local t = -90 + 2 * i
        fit.x[#fit.x + 1], fit.y[#fit.y + 1] = t, C * math.abs(math.cos(math.rad(t)))
      end
      s[2] = fit
    end
    list[k] = {title = title, xlabel = "θ (degrees)", ylabel = "P(θ) (per degree)",
               xrange = {-90, 270}, xtics = 90, zero = true, yformat = "%g", series = s}
  end
  return {title = string.format("collision angles at the start and end of contacts "
                                .. "(φ = %s, rate %s)", fmt(phi), fmt(rate)),
          layout = {2, 3}, panels = list}
end)

-- The points at one phi (the paper's 0.78) against Q, one series per rate
-- of the three slowest there (the reference's 1e-4, 1e-5 and 1e-6), and
-- those rates.
local function per_rate(points, phi, f, label)
  local list, rates = {}, {}
  for _, rate in ipairs(analysis.values(points, "rate")) do
    if #rates < 3 and #analysis.select(points, {phi = phi, rate = rate}) > 0 then
      rates[#rates + 1] = rate
    end
  end
  for k, rate in ipairs(rates) do
    local s = series(analysis.select(points, {phi = phi, rate = rate}, "Q"), "Q", f,
                     (label or "") .. "rate " .. fmt(rate))
    s.color = k
    list[#list + 1] = s
  end
  return list, rates
end

-- The arrow at Q* (from B_p^el's crossover fit at the main rate), or none.
local function qstar_marks(points, phi, color)
  local Qs = qstar_at(points, phi)
  return Qs and {{x = Qs, label = "Q^*", arrow = true, color = color}} or {}
end

-- Figs. 11-12: contact durations, collision rates and <Z> against 2 tau nu at phi = 0.78.
add({"tau_dur_Q", "nu_coll_Q", "Z_Q"}, function(points)
  local why = needs(points, "Q", 2, "Q")
  if why then return nil, why end
  local phi = analysis.nearest(analysis.values(points, "phi"), 0.78)
  local z = per_rate(points, phi, get("Z"), "⟨Z⟩, ")
  for _, s in ipairs(per_rate(points, phi, function(p)
    local v = 2 * p.tau_dur * p.nu_coll
    return v, v * math.sqrt((p.err.tau_dur / p.tau_dur) ^ 2 + (p.err.nu_coll / p.nu_coll) ^ 2)
  end, "2τ_{dur}ν_{coll}, ")) do
    s.filled, s.dt = true, 2
    z[#z + 1] = s
  end
  local marks = qstar_marks(points, phi)
  return {{name = "tau_dur_Q", title = string.format("contact duration (φ = %s)", fmt(phi)),
           xlabel = "Q", ylabel = "τ_{dur}/τ_e", logx = true, logy = true, marks = marks,
           series = (per_rate(points, phi, get("tau_dur")))},
          {name = "nu_coll_Q", title = string.format("collision rate (φ = %s)", fmt(phi)),
           xlabel = "Q", ylabel = "ν_{coll} / strain rate", logx = true, logy = true,
           marks = marks, series = (per_rate(points, phi, function(p)
             return p.nu_coll / p.rate, p.err.nu_coll / p.rate end))},
          {name = "Z_Q", title = string.format("⟨Z⟩ (open) and 2τ_{dur}ν_{coll} (filled), φ = %s",
                                               fmt(phi)),
           xlabel = "Q", ylabel = "Z", logx = true, logy = true, marks = marks, series = z}}
end)

-- Fig. 13: <Z> against the rate at phi = 0.78, per Q, with a line of slope
-- one through the largest Q's slowest point; <Z>/rate against Q per phi
-- at the main rate (open) and the next slower (filled), Q* arrowed.
add({"Z_rate", "Z_over_rate_Q"}, function(points)
  local why = needs(points, "rate", 2, "strain rates")
  if why then return nil, why end
  local phi = analysis.nearest(analysis.values(points, "phi"), 0.78)
  local list = {}
  local Qs = analysis.values(points, "Q")
  for k, Q in ipairs(Qs) do
    local s = series(analysis.select(points, {phi = phi, Q = Q}, "rate"), "rate", get("Z"),
                     "Q = " .. fmt(Q))
    s.color = k
    list[#list + 1] = s
  end
  local top = list[#list]
  if #top.x >= 2 then
    local r1, r2 = top.x[1], top.x[#top.x]
    list[#list + 1] = {x = {r1, r2}, y = {top.y[1], top.y[1] * r2 / r1}, lines = true,
                       color = -1, dt = 2, label = "slope 1"}
  end
  local rate, slower = main_rate(points)
  local over, marks = {}, {}
  for k, p in ipairs(analysis.values(points, "phi")) do
    for m, r in ipairs{rate, slower} do
      local pts = analysis.select(points, {phi = p, rate = r}, "Q")
      if #pts > 0 then
        local s = series(pts, "Q", function(x) return x.Z / x.rate, x.err.Z / x.rate end,
                         m == 1 and "φ = " .. fmt(p) or "")
        s.color, s.filled, s.dt = k, m == 2, m == 2 and 2 or nil
        over[#over + 1] = s
      end
    end
    for _, mark in ipairs(qstar_marks(points, p, k)) do
      mark.label = nil
      marks[#marks + 1] = mark
    end
  end
  return {{name = "Z_rate", title = string.format("contact number against strain rate (φ = %s)",
                                                  fmt(phi)),
           xlabel = "strain rate", ylabel = "⟨Z⟩", logx = true, logy = true, series = list},
          {name = "Z_over_rate_Q", title = "⟨Z⟩ / strain rate (" .. rates_said(rate, slower)
                                           .. "; arrows: Q^*)",
           xlabel = "Q", ylabel = "⟨Z⟩ / strain rate", logx = true, logy = true, marks = marks,
           series = over}}
end)

-- The appendix: the normal-stress anisotropy and sigma_dev against Q.
add({"dp_Q", "sigma_dev_Q"}, function(points)
  local why = needs(points, "Q", 2, "Q")
  if why then return nil, why end
  local dev, rate, slower = per_phi(points, function(p)
    local v = (p.sigma_dev - p.Bs) / p.Bs
    return v, math.abs(p.sigma_dev / p.Bs) * math.sqrt((p.err.sigma_dev / p.sigma_dev) ^ 2
                                                        + (p.err.Bs / p.Bs) ^ 2)
  end)
  local said = " (" .. rates_said(rate, slower) .. ")"
  return {{name = "dp_Q", title = "normal-stress anisotropy" .. said, xlabel = "Q",
           ylabel = "δp/p", logx = true, zero = true,
           series = (per_phi(points, ratio("dp", "Bp")))},
          {name = "sigma_dev_Q", title = "deviatoric against shear stress" .. said, xlabel = "Q",
           ylabel = "(σ_{dev} - σ)/σ", logx = true, zero = true, series = dev}}
end)

-- Beyond the paper: clusters of touching disks against Q (its closing
-- question, whether collisions are binary or correlated either side of Q*).
add({"clusters_Q"}, function(points)
  local why = needs(points, "Q", 2, "Q")
  if why then return nil, why end
  local measured = false
  for _, p in ipairs(points) do measured = measured or p.f3 == p.f3 end
  if not measured then
    return nil, "no cluster data (runs stored before bagnold 0.2 measured clusters)"
  end
  -- at the main rate only (filled says pairs here, not a slower rate), each
  -- phi's two series in its colour, the legend naming the phi once
  local list, rate = per_phi(points, get("f3"), nil, nil, nil, true)
  for _, s in ipairs(per_phi(points, get("cl2"), nil, nil, nil, true)) do
    s.label, s.filled = "", true
    list[#list + 1] = s
  end
  return {{name = "clusters_Q", title = string.format("disks in clusters of three or more "
                                                      .. "(open) and in pairs (filled), rate %s",
                                                      fmt(rate)),
           xlabel = "Q", ylabel = "fraction of the disks", logx = true, series = list}}
end)

-- Beyond the paper: the dissipation laws side by side, B_p and mu against
-- phi at the smallest Q, one series per model (the paper's CD_n among them;
-- frictionless bidisperse disks only).
add({"laws_Bp_phi", "laws_mu_phi"}, function(points)
  local models, seen, rate, Q = {}, {}, math.huge, math.huge
  for _, p in ipairs(points) do
    if not p.tag and not p.friction_mu and not p.mixture then  -- friction has figures of its own
      if not seen[p.model or ""] then
        seen[p.model or ""] = true
        models[#models + 1] = p.model or ""
      end
      rate, Q = math.min(rate, p.rate), math.min(Q, p.Q)
    end
  end
  if #models < 2 then return nil, "needs points of at least two models (dissipation laws)" end
  table.sort(models)
  local bp, mu = {}, {}
  for k, model in ipairs(models) do
    local pts = analysis.select(points, {Q = Q, rate = rate, model = model}, "phi")
    local first = pts[1] or {}
    local label = model == "" and "CD_n (the paper's)"
                  or (first.dissipation or model) .. (first.dynamics == "overdamped"
                                                      and ", overdamped" or "")
    local a, b = series(pts, "phi", get("Bp"), label), series(pts, "phi", get("mu"), label)
    a.color, b.color = k, k
    bp[#bp + 1], mu[#mu + 1] = a, b
  end
  local what = string.format("Q = %s, rate %s", fmt(Q), fmt(rate))
  return {{name = "laws_Bp_phi", title = "B_p of each dissipation law (" .. what .. ")",
           xlabel = "φ", ylabel = "B_p", logy = true, series = bp},
          {name = "laws_mu_phi", title = "μ of each dissipation law (" .. what .. ")",
           xlabel = "φ", ylabel = "μ", series = mu}}
end)

-- Beyond the paper: grain friction (Cundall–Strack, friction = {mu}) over
-- phi, one series per mu_s, at the slowest two rates: B_p with the
-- apparent jamming point of each (analysis.jamming: its fit, and a line
-- at its phi_J), and mu against I.
add({"friction_Bp_phi", "friction_mu_I"}, function(points, _, _, _, notes)
  -- the models by what they are beside their friction ("mu0.1_flat0.2" is
  -- "flat0.2" with mu_s 0.1, its name as model_of gives it frictionless):
  -- the one with the most frictions is drawn
  local function beside_friction(p)
    return points_of.model_of(setmetatable({friction_mu = 0}, {__index = p}))
  end
  local families = {}
  for _, p in ipairs(points) do
    local model = p.model or ""
    if not p.tag then
      local base = beside_friction(p)
      local f = families[base] or {seen = {}, frictions = {}, base = base}
      families[base] = f
      local mu = p.friction_mu or 0
      if not f.seen[mu] then f.seen[mu], f.frictions[#f.frictions + 1] = model, mu end
    end
  end
  local bases = {}
  for base in pairs(families) do bases[#bases + 1] = base end
  table.sort(bases)  -- "" (the paper's sizes) first: a tie goes to it, then by name
  local family = {frictions = {}}
  for _, base in ipairs(bases) do
    if #families[base].frictions > #family.frictions then family = families[base] end
  end
  local frictions, seen = family.frictions, family.seen
  if #frictions < 2 then
    return nil, "needs untagged points of one model at two grain frictions or more (friction = "
                .. "{mu}; the points have " .. #frictions .. " at most)"
  end
  table.sort(frictions)
  local rates = {}
  for _, p in ipairs(points) do
    if seen[p.friction_mu or 0] == (p.model or "") then rates[p.rate] = true end
  end
  local list = {}
  for r in pairs(rates) do list[#list + 1] = r end
  table.sort(list)
  local slow, fast = list[1], list[2]
  local bp, mu, curves, marks = {}, {}, {}, {}
  for k, f in ipairs(frictions) do
    local model = seen[f] ~= "" and seen[f] or nil
    for m, rate in ipairs{slow, fast} do
      local pts = analysis.select(points, {rate = rate, model = model}, "phi")
      local label = m == 1 and "μ_s = " .. fmt(f) or ""
      local a, b = series(pts, "phi", get("Bp"), label), series(pts, "I", get("mu"), label)
      a.color, b.color, a.filled, b.filled = k, k, m == 2, m == 2
      a.dt, b.dt = m == 2 and 2 or nil, m == 2 and 2 or nil
      bp[#bp + 1], mu[#mu + 1] = a, b
    end
    if fast then
      local j = analysis.jamming(points, {model = model, slow = slow, fast = fast})
      if j.fit then
        local line = {x = {}, y = {}, lines = true}
        for i = 0, 30 do
          local phi = j.fit.lo + (j.fit.hi - j.fit.lo) * i / 30
          line.x[#line.x + 1], line.y[#line.y + 1] = phi, bagnold.fit_eval("power", j.fit.p, phi)
        end
        curves[#curves + 1] = fit_style(line, curves, "fits c(φ_J - φ)^{-β}")
        marks[#marks + 1] = {x = j.fit.p.phiJ, color = k}
      else
        notes[#notes + 1] = string.format("friction_Bp_phi: no φ_J fit at μ_s = %s: %s", fmt(f), j.why)
      end
    end
  end
  table.move(curves, 1, #curves, #bp + 1, bp)
  local said = fast and string.format("open: rate %s, filled: %s", fmt(slow), fmt(fast))
               or "rate " .. fmt(slow)
  local of = family.base ~= "" and ", " .. family.base or ""
  return {{name = "friction_Bp_phi", title = "B_p with grain friction μ_s (" .. said .. of
                                             .. (fast and "; lines: the fits' φ_J" or "") .. ")",
           xlabel = "φ", ylabel = "B_p", logy = true, marks = marks, series = bp},
          {name = "friction_mu_I", title = "macroscopic friction against I with grain friction μ_s ("
                                           .. said .. of .. ")",
           xlabel = "I", ylabel = "μ = σ/p", logx = true, series = mu}}
end)

-- The hard-core limit: B at the next faster rate over B at the main rate.
add({"hardcore_p_Q", "hardcore_s_Q"}, function(points)
  local why = needs(points, "rate", 2, "strain rates")
  if why then return nil, why end
  local slow, _, fast = main_rate(points)
  if not fast then return nil, "needs a rate faster than the main one" end
  local specs = {}
  for _, q in ipairs{{"Bp", "B_p", "p"}, {"Bs", "B_σ", "s"}} do
    local list = {}
    for k, phi in ipairs(analysis.values(points, "phi")) do
      local s = {x = {}, y = {}, err = {}, label = "φ = " .. fmt(phi), color = k}
      for _, a in ipairs(analysis.select(points, {phi = phi, rate = fast}, "Q")) do
        local b = analysis.select(points, {phi = phi, rate = slow, Q = a.Q})[1]
        if b then
          local r = a[q[1]] / b[q[1]]
          s.x[#s.x + 1], s.y[#s.y + 1] = a.Q, r
          s.err[#s.err + 1] = r * math.sqrt((a.err[q[1]] / a[q[1]]) ^ 2 + (b.err[q[1]] / b[q[1]]) ^ 2)
        end
      end
      list[#list + 1] = s
    end
    list[#list + 1] = {x = {0.05, 1000}, y = {1, 1}, lines = true, color = -1, label = "1"}
    specs[#specs + 1] = {name = "hardcore_" .. q[3] .. "_Q",
                         title = string.format("hard-core limit: %s at rate %s over %s at %s",
                                               q[2], fmt(fast), q[2], fmt(slow)),
                         xlabel = "Q", ylabel = "ratio", logx = true, series = list}
  end
  return specs
end)

add("configuration", function(points, runs, store, dir)
  if not store then return nil, "needs a results directory" end
  -- the densest, slowest state that loads: a state stored apart first, the
  -- main grid's before any other's
  local stored = {}
  local function before(x, y)
    if stored[x] ~= stored[y] then return stored[x] end
    if (not x.tag) ~= (not y.tag) then return not x.tag end
    if x.phi ~= y.phi then return x.phi > y.phi end
    if x.rate ~= y.rate then return x.rate < y.rate end
    return x.Q < y.Q
  end
  local function densest(list)
    local candidates, why = {}, nil
    for _, r in ipairs(list) do
      stored[r] = store:has(r.name, "states")
      if stored[r] or #r.series.time > 0 then candidates[#candidates + 1] = r end
    end
    table.sort(candidates, before)
    for _, r in ipairs(candidates) do
      local ok, s = pcall(store.state, store, r.name)
      if ok then return r, s end
      why = why or s
    end
    return nil, why
  end
  local best, loaded = densest(runs)
  -- a tagged sweep drawn as the main grid (plot --tag) may keep no states:
  -- then any sweep's of the directory
  if not best then best, loaded = densest(store:runs()) end
  if not best then
    return nil, loaded and "no state loads: " .. tostring(loaded) or "no run with its state stored"
  end
  local sys <close> = loaded
  local caption = string.format("φ = %s, Q = %s, strain rate %s, run %s", fmt(best.phi),
                                fmt(best.Q), fmt(best.rate), tostring(best.run or "?"))
  sys:picture(dir .. "/configuration.png", {caption = caption})
  sys:picture(dir .. "/configuration.svg", {size = 600, caption = caption})
  return "drawn"
end)

oscillatory.add_figures(M)  -- G' and G'' against gamma0

return M
