-- test_fit.lua — each fit recovers known parameters from synthetic noisy
-- data within its reported errors: over 40 independent data sets, the true
-- value lies within one reported error about 68% of the time (accepted:
-- 45% to 90%), within four errors always, and chi^2/dof averages near 1.
-- Also the bad-input errors of bagnold.fit.
package.path = arg[0]:gsub("[^/]*$", "") .. "../lua/?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local E = check.check_error

math.randomseed(20261212)
local function gauss()
  local u, v = math.random(), math.random()
  return math.sqrt(-2 * math.log(1 - u)) * math.cos(2 * math.pi * v)
end

local cases = {
  {model = "crossover", truth = {C = 3, Qstar = 5, s = 2, q = 0.8},
   x = function(i) return 10 ^ (-1 + 0.1 * i) end, n = 30, rel = 0.02},
  {model = "qstar", truth = {Q0 = 0.5, c = 0.2, phiJ = 0.8433, x = 1.5},
   x = function(i) return 0.70 + 0.0045 * i end, n = 28, rel = 0.02},
  {model = "qstar", truth = {Q0 = 0.5, c = 0.2, phiJ = 0.8433, x = 1.5}, fixed = {"phiJ"},
   x = function(i) return 0.70 + 0.0045 * i end, n = 28, rel = 0.02},
  {model = "power", truth = {c = 0.5, phiJ = 0.8433, beta = 2.2}, fixed = {"phiJ"},
   x = function(i) return 0.70 + 0.005 * i end, n = 25, rel = 0.03},
  {model = "phi_of_I", truth = {phiJ = 0.8433, c = 1.2, a = 0.45},
   x = function(i) return 10 ^ (-5 + 0.15 * i) end, n = 25, abs = 0.001},
  {model = "mu_of_I", truth = {muJ = 0.1, c = 0.8, b = 0.4},
   x = function(i) return 10 ^ (-5 + 0.15 * i) end, n = 25, abs = 0.003},
}

for _, case in ipairs(cases) do
  local names = {}
  for k in pairs(case.truth) do names[#names + 1] = k end
  table.sort(names)
  local inside, chi2, trials = {}, 0, 40
  for _, k in ipairs(names) do inside[k] = 0 end
  local label = case.model .. (case.fixed and " (" .. case.fixed[1] .. " fixed)" or "")
  for t = 1, trials do
    local x, y, e = {}, {}, {}
    for i = 1, case.n do
      x[i] = case.x(i)
      local f = bagnold.fit_eval(case.model, case.truth, x[i])
      e[i] = case.abs or case.rel * math.abs(f)
      y[i] = f + e[i] * gauss()
    end
    local start, fixed = {}, nil
    for _, k in ipairs(names) do  -- starts off the truth; a divergence's phiJ above the data
      local off = (k == "phiJ" and case.model ~= "phi_of_I") and 0.005 * (t % 3) or 0.1 * (t % 3 - 1)
      start[k] = case.truth[k] * (1 + off)
    end
    if case.fixed then
      fixed = {}
      for _, k in ipairs(case.fixed) do fixed[k] = case.truth[k]; start[k] = nil end
    end
    local r = bagnold.fit{model = case.model, x = x, y = y, err = e, start = start, fixed = fixed}
    chi2 = chi2 + r.chi2_dof
    for _, k in ipairs(names) do
      local d = math.abs(r.p[k] - case.truth[k])
      if fixed and fixed[k] then
        check.eq(r.p[k], case.truth[k], label .. ": a fixed parameter stays")
        check.eq(r.err[k], 0, label .. ": a fixed parameter has no error")
        inside[k] = inside[k] + 1
      else
        check.ok(d <= 4 * r.err[k], string.format("%s: %s = %g +- %g, true %g", label, k,
                                                  r.p[k], r.err[k], case.truth[k]))
        if d <= r.err[k] then inside[k] = inside[k] + 1 end
      end
    end
  end
  for _, k in ipairs(names) do
    local frac = inside[k] / trials
    local fixed = case.fixed and case.fixed[1] == k
    if not fixed then
      check.ok(frac >= 0.45 and frac <= 0.9,
               string.format("%s: %s within one error in %.0f%% of the fits", label, k, 100 * frac))
    end
  end
  local mean = chi2 / trials
  check.ok(mean > 0.7 and mean < 1.3, string.format("%s: mean chi2/dof %.3f", label, mean))
  print(string.format("%-24s mean chi2/dof %.3f, one-error coverage %s", label, mean,
                      (function()
                        local t = {}
                        for _, k in ipairs(names) do t[#t + 1] = k .. " " .. inside[k] / trials end
                        return table.concat(t, ", ")
                      end)()))
end

-- The fits' errors are scaled by sqrt(chi2/dof) where the form misfits,
-- once: then the errors given with the data do not matter to the
-- parameters' errors, and doubling every one of them leaves those alone
-- (scaled twice, they would halve). Data with a scatter 5 times the
-- errors said, for a crossover fit, and for analysis.qstar over such fits.
do
  local analysis = require "bagnold.analysis"
  local truth = {C = 3, Qstar = 5, s = 2, q = 0.8}
  local function data(scale)
    math.randomseed(7)
    local x, y, e = {}, {}, {}
    for i = 1, 30 do
      x[i] = 10 ^ (-1 + 0.1 * i)
      local f = bagnold.fit_eval("crossover", truth, x[i])
      e[i] = 0.02 * f * scale
      y[i] = f + 5 * 0.02 * f * gauss()
    end
    return x, y, e
  end
  local x, y, e = data(1)
  local one = bagnold.fit{model = "crossover", x = x, y = y, err = e, start = truth}
  x, y, e = data(2)
  local two = bagnold.fit{model = "crossover", x = x, y = y, err = e, start = truth}
  check.ok(one.chi2_dof > 10, "the data misfit: chi2/dof " .. one.chi2_dof)
  for k in pairs(truth) do
    check.near(two.err[k], one.err[k], 1e-6 * one.err[k], "errors x2: " .. k .. "'s error unchanged")
  end
  local fits = {}
  for i, phi in ipairs{0.70, 0.74, 0.78, 0.80, 0.82} do  -- Q* off the form by 30%
    local q = bagnold.fit_eval("qstar", {Q0 = 0.5, c = 0.2, phiJ = 0.8433, x = 1.5}, phi)
    fits[i] = {phi = phi, p = {Qstar = q * (1 + 0.3 * (-1) ^ i)}, err = {Qstar = 0.01 * q}}
  end
  local a = analysis.qstar(fits, {phiJ = 0.8433})
  for _, f in ipairs(fits) do f.err.Qstar = 2 * f.err.Qstar end
  local b = analysis.qstar(fits, {phiJ = 0.8433})
  check.ok(a.chi2_dof > 10, "Q*(phi) misfits: chi2/dof " .. a.chi2_dof)
  check.near(b.err.x, a.err.x, 1e-6 * a.err.x, "qstar: Q* errors x2, x's error unchanged")
end

-- analysis.qstar with phi_J free: exact data of the form give back its
-- phi_J and x (the fit starts from the profile's least chi^2); data that
-- cannot bound phi_J (one Q* per phi with 40% errors near jamming, the
-- rest a pure power far out) say so rather than run away
do
  local analysis = require "bagnold.analysis"
  local truth = {Q0 = 1.9, c = 0.05, phiJ = 0.8425, x = 1.6}
  local exact = {}
  for i, phi in ipairs{0.70, 0.75, 0.78, 0.80, 0.82, 0.83} do
    local q = bagnold.fit_eval("qstar", truth, phi)
    exact[i] = {phi = phi, p = {Qstar = q * (1 + 0.01 * (-1) ^ i)}, err = {Qstar = 0.02 * q}}
  end
  local free = analysis.qstar(exact)
  check.ok(math.abs(free.p.phiJ - truth.phiJ) < 3 * free.err.phiJ and free.err.phiJ < 0.01,
           string.format("qstar free: phi_J %.4f +- %.4f, truth %.4f", free.p.phiJ, free.err.phiJ, truth.phiJ))
  check.ok(math.abs(free.p.x - truth.x) < 3 * free.err.x,
           string.format("qstar free: x %.3f +- %.3f, truth %.2f", free.p.x, free.err.x, truth.x))
  local far = {}
  for i, phi in ipairs{0.70, 0.75, 0.78, 0.80, 0.82} do
    local q = bagnold.fit_eval("qstar", {Q0 = 0, c = 1, phiJ = 1.2, x = 3}, phi)
    far[i] = {phi = phi, p = {Qstar = q}, err = {Qstar = 0.01 * q}}
  end
  local ok, why = pcall(analysis.qstar, far)
  check.ok(not ok and tostring(why):find("do not bound phi_J", 1, true),
           "qstar free: unbounded phi_J named, " .. tostring(why))
end

-- analysis.theta averages the histograms of one point's runs only: its tag
-- and model, not a tagged sweep's or another model's runs at the same
-- (phi, Q, rate)
do
  local analysis = require "bagnold.analysis"
  local function run(tag, law, d)
    return {phi = 0.8, Q = 1, rate = 1e-4, tag = tag, dissipation = law,
            theta = {edges = {0, 90, 180}, density = {d, 2 * d}}}
  end
  local runs = {run(nil, "CD_n", 1), run(nil, "CD_n", 3), run("paper-rates", "CD_n", 10),
                run(nil, "CD_t", 100)}
  local x, y, each = analysis.theta(runs, {phi = 0.8, Q = 1, rate = 1e-4})
  check.ok(x and x[1] == 45 and x[2] == 135 and y[1] == 2 and y[2] == 4,
           "theta: the untagged paper-model runs' mean, " .. tostring(y and y[1]))
  check.ok(each and #each == 2 and each[1][1] == 1 and each[2][2] == 6,
           "theta: each run's densities beside the mean")
  x, y = analysis.theta(runs, {phi = 0.8, Q = 1, rate = 1e-4, tag = "paper-rates"})
  check.ok(y and y[1] == 10, "theta: the tagged sweep's run alone")
  x, y = analysis.theta(runs, {phi = 0.8, Q = 1, rate = 1e-4, model = "CDt"})
  check.ok(y and y[1] == 100, "theta: the other model's run alone")
  check.ok(analysis.theta(runs, {phi = 0.7, Q = 1, rate = 1e-4}) == nil, "theta: nil where none")
  -- the runs the point stands on: the steady ones where two or more are
  local settled = {run(nil, "CD_n", 1), run(nil, "CD_n", 3), run(nil, "CD_n", 100)}
  settled[1].steady, settled[2].steady, settled[3].steady = true, true, false
  x, y, each = analysis.theta(settled, {phi = 0.8, Q = 1, rate = 1e-4})
  check.ok(y and y[1] == 2 and #each == 2, "theta: a point's unsteady run left out, as points.of leaves it")
  local pts = {{phi = 0.8, Q = 1, rate = 1e-4}, {phi = 0.8, Q = 50, rate = 1e-4},
               {phi = 0.7, Q = 500, rate = 1e-4}}
  local function crossing(Qstar, err)
    return {phi = 0.8, rate = 1e-4, p = {Qstar = Qstar}, err = {Qstar = err}}
  end
  check.ok(analysis.located(crossing(7, 1), pts), "located: inside the Q sampled at its phi")
  check.ok(not analysis.located(crossing(-7, 8), pts), "located: not to better than its size")
  check.ok(not analysis.located(crossing(200, 1), pts), "located: not beyond the Q of its phi")
  check.ok(not analysis.located({failed = "no"}, pts), "located: not a failed fit")
  -- points combined from files that lack a quantity have no error for it
  -- (issue 35 §20: 'attempt to perform arithmetic on a nil value')
  local bare = {}
  for i = 1, 6 do
    bare[i] = {phi = 0.7 + 0.02 * i, Q = 1, rate = 1e-4, I = 1e-3 * i, mu = 0.1 + 0.01 * i,
               tau_dur = 1, nu_coll = 0.1, Z = 0.2, err = {mu = 0.01}, runs = 2}
  end
  local ok, why = pcall(analysis.constitutive, bare, {Q = 1})
  check.ok(ok or not tostring(why):find("attempt to"), "constitutive: no I error is no fit, "
           .. "not a Lua error: " .. tostring(why))
  local rows = analysis.z_check(bare)
  check.ok(#rows == 6 and rows[1].err_two_tau_nu ~= rows[1].err_two_tau_nu,
           "z_check: an unknown error is NaN")
end

E("unknown model 'cross'", bagnold.fit, {model = "cross", x = {1}, y = {1}, err = {1}})
E("start.q is missing", bagnold.fit, {model = "crossover", x = {1, 2, 3, 4, 5}, y = {1, 2, 3, 4, 5},
  err = {1, 1, 1, 1, 1}, start = {C = 1, Qstar = 1, s = 1}})
E("cannot fit 4 free parameters", bagnold.fit, {model = "crossover", x = {1, 2, 3}, y = {1, 2, 3},
  err = {1, 1, 1}, start = {C = 1, Qstar = 1, s = 1, q = 1}})
E("needs finite values and an error > 0", bagnold.fit, {model = "power", x = {0.7, 0.75, 0.8, 0.82},
  y = {1, 2, 3, 4}, err = {1, 0, 1, 1}, start = {c = 1, phiJ = 0.84, beta = 2}})
E("'y' has 2 values, 'x' has 3", bagnold.fit, {model = "power", x = {1, 2, 3}, y = {1, 2},
  err = {1, 1, 1}})
E("unknown option 'errs'", bagnold.fit, {model = "power", errs = {}})
check.done()
