-- bagnold.analysis: from a sweep's points to the reference's fits.
--
-- Points are what protocol.sweep returns, or bagnold.points.of(store:runs()):
-- one per (phi, Q, rate), every quantity of measure with its error. Every
-- fit is weighted by the error bars and returns {p = {...}, err = {...},
-- chi2_dof, dof} (bagnold.fit, GSL underneath).
--
--   crossover(points, quantity, {phi =, rate =, tag =, model =})
--                                                  B = C [1 + (Q/Qstar)^s]^(q/s), per phi
--   crossovers(points, quantity, {rate =, tag =, model =})
--                                                  the crossover fits that the account and the
--                                                  figures judge and draw: each phi's fit on its
--                                                  steady points (steady(points)), those that
--                                                  located their Q*; and those that did not
--   steady(points)                                 the points whose runs are steady (steady 1,
--                                                  or not known), and the others
--   qstar(fits, {phiJ = fixed or nil})             Qstar(phi) = Q0 + c (phiJ - phi)^(-x); phiJ
--                                                  free: from a profile in phiJ, an error
--                                                  where the data do not bound it
--   located(fit, points)                           whether a crossover's Q* lies inside the
--                                                  Q sampled, to better than its own size
--                                                  where the form misfits (chi2/dof > 1)
--   power_law(points, quantity, {Q =, rate =, lo =, hi =, phiJ =, tag =, model =})
--                                                  B = c (phiJ - phi)^(-beta) in [lo, hi]
--   constitutive(points, {Q =, phiJ =, muJ =, least =, tag =, model =})
--                                                  phi = phiJ - c_phi I^a, mu = muJ + c_mu I^b
--                                                  (phiJ, muJ: held fixed when given; least: the
--                                                  points of least I only), and the points fitted;
--                                                  a_window: how many of least I a_eff takes
--   jamming(points, {model =, slow =, fast =})      the apparent phi_J: bracketed where B_p
--                                                  starts to grow with 1/rate, and fitted
--   linear_phi(points, {Q =, tag =, model =})      phi = phi0 + slope I, unweighted
--   z_check(points)                                <Z> against 2 tau_dur nu_coll, a table
--   theta(runs, {phi =, Q =, rate =, tag =, model =})  P(theta) averaged over the runs
--                                                  the point stands on (points.kept): bin
--                                                  centres (degrees), densities, each run's
--                                                  densities, the bins' edges
--   abs_cos(centres, density)                      C of P = C |cos theta| (least squares)
--                                                  and its rms residual over the mean
--   nearest(list, x)                               the value in list nearest to x
--   select(points, {phi =, Q =, rate =, tag =, model =})  the points that match, sorted
--   values(points, key, {tag =, model =})          the distinct values of phi, Q or rate
--   layers(sys, strain, bins)                      density contrast and profile deviation
--                                                  of a running system (density bands)
-- Every function sees the main grid, the points without a tag (a sweep's
-- tag marks a check beside it, such as the Delta t one) of the paper's
-- model (CD_n, inertial), unless it is asked for a tag or a model ("RD0",
-- bagnold.points.model_of). A tag and model that no point has is an error
-- that lists those the points have: never an empty answer without a word.
local bagnold = require "bagnold"
local points_lib = require "bagnold.points"

local M = {}

M.phiJ = 0.84335  -- jamming of this bidisperse mixture (the reference's value)
M.muJ = 0.093     -- the friction at jamming (the reference's Ref. [VOTBagnold1])

local function close(a, b)
  return math.abs(a - b) <= 1e-9 * math.max(math.abs(a), math.abs(b))
end

-- Whether a point is of the sweep asked for: its tag and model (a point
-- of a model beyond the paper's, like a tagged one, is left out unless
-- asked for: the paper's figures are the paper's model's). Where none of
-- the points is, an error names what they are.
local function of_sweep(p, match)
  return p.tag == match.tag and (p.model or "") == (match.model or "")
end

local function heard(points, match)
  for _, p in ipairs(points) do if of_sweep(p, match) then return end end
  if #points == 0 then return end  -- nothing asked of nothing
  local seen, list = {}, {}
  for _, p in ipairs(points) do
    local k = string.format("tag %s, model %s", p.tag and "'" .. p.tag .. "'" or "none",
                            (p.model or "") ~= "" and "'" .. p.model .. "'" or "the paper's")
    if not seen[k] then seen[k], list[#list + 1] = true, k end
  end
  table.sort(list)
  error(string.format("analysis: no point of tag %s and model %s; the points are of: %s",
                      match.tag and "'" .. match.tag .. "'" or "none",
                      (match.model or "") ~= "" and "'" .. match.model .. "'" or "the paper's",
                      table.concat(list, "; ")), 3)
end

function M.values(points, key, match)
  match = match or {}
  heard(points, match)
  local seen, list = {}, {}
  for _, p in ipairs(points) do
    local v = p[key]
    local known = not of_sweep(p, match)
    for _, w in ipairs(list) do if close(v, w) then known = true end end
    if not known and not seen[v] then
      seen[v] = true
      list[#list + 1] = v
    end
  end
  table.sort(list)
  return list
end

-- The points matching every key given (phi, Q, rate), sorted by `by`.
function M.select(points, match, by)
  heard(points, match)
  local out = {}
  for _, p in ipairs(points) do
    local ok = of_sweep(p, match)
    for k, v in pairs(match) do
      if k ~= "tag" and k ~= "model" and not close(p[k], v) then ok = false end
    end
    if ok then out[#out + 1] = p end
  end
  if by then table.sort(out, function(a, b) return a[by] < b[by] end) end
  return out
end

-- The smallest rate at which a point of the sweep exists: the Bagnold regime.
local function slowest(points, o)
  local r = M.values(points, "rate", o)
  return r[1]
end

-- The tag and model of options o, as select matches them.
local function sweep_of(o, extra)
  local m = {tag = o.tag, model = o.model}
  for k, v in pairs(extra or {}) do m[k] = v end
  return m
end

-- Whether point p has quantity q with a known, positive error: a point
-- combined from files that lack q has neither.
local function known(p, q)
  local v, s = p[q], p.err[q]
  return v ~= nil and v == v and s ~= nil and s == s and s > 0
end

-- x, y, err columns of points, keeping those with finite values and err > 0.
local function columns(pts, xkey, quantity)
  local x, y, e = {}, {}, {}
  for _, p in ipairs(pts) do
    if known(p, quantity) and p[xkey] == p[xkey] then
      x[#x + 1], y[#y + 1], e[#e + 1] = p[xkey], p[quantity], p.err[quantity]
    end
  end
  return x, y, e
end

function M.crossover(points, quantity, o)
  o = o or {}
  local rate = o.rate or slowest(points, o)
  local out = {}
  for _, phi in ipairs(o.phi and {o.phi} or M.values(points, "phi", o)) do
    local pts = M.select(points, sweep_of(o, {phi = phi, rate = rate}), "Q")
    local x, y, e = columns(pts, "Q", quantity)
    if #x >= 5 then
      local n = #x
      local q0 = math.log(y[n] / y[n - 1]) / math.log(x[n] / x[n - 1])
      local start = {C = y[1], Qstar = math.sqrt(x[1] * x[n]), s = 2, q = q0}
      local ok, fit = pcall(bagnold.fit, {model = "crossover", x = x, y = y, err = e,
                                          start = start})
      if ok then
        fit.phi, fit.rate, fit.quantity, fit.tag, fit.model = phi, rate, quantity, o.tag, o.model
        out[#out + 1] = fit
      else
        out[#out + 1] = {phi = phi, rate = rate, quantity = quantity, failed = fit}
      end
    end
  end
  return out
end

-- The points whose kept runs are all steady (bagnold.points: a point
-- stands on its steady runs where it has two), or whose steadiness is
-- not known; and the others.
function M.steady(points)
  local kept, left = {}, {}
  for _, p in ipairs(points) do
    if p.steady ~= nil and p.steady < 1 then left[#left + 1] = p else kept[#kept + 1] = p end
  end
  return kept, left
end

-- The crossover fits a verdict or a figure may use: fitted at each phi to
-- its steady points, and located (below); those fitted that did not
-- locate their Q* come second, failed fits in neither.
function M.crossovers(points, quantity, o)
  local steady = M.steady(points)
  local good, beyond = {}, {}
  for _, f in ipairs(M.crossover(steady, quantity, o)) do
    if M.located(f, steady) then good[#good + 1] = f
    elseif not f.failed then beyond[#beyond + 1] = f end
  end
  return good, beyond
end

-- Whether a crossover fit located its Q*: inside the Q sampled at its phi
-- and rate (points: those it was fitted to), and to better than its own
-- size. Outside, the data do not fix it, and its error lets anything pass.
function M.located(fit, points)
  if fit.failed then return false end
  local lo, hi = math.huge, -math.huge
  for _, p in ipairs(M.select(points, sweep_of(fit, {phi = fit.phi, rate = fit.rate}))) do
    lo, hi = math.min(lo, p.Q), math.max(hi, p.Q)
  end
  local Qstar = math.abs(fit.p.Qstar)
  return Qstar >= lo and Qstar <= hi and fit.err.Qstar < Qstar
end

-- Q*(phi) = Q0 + c (phi_J - phi)^-x through crossover fits (o.phiJ: phi_J
-- fixed). Every fit's errors are scaled by sqrt(chi2/dof) where it misfits,
-- once, by bagnold.fit itself (analysis/fit.c): nothing here scales again.
-- With phi_J free, the fit starts from the least chi^2 of the fits with
-- phi_J fixed along a line of phi_J beyond the largest phi (a profile),
-- and where that chi^2 has no minimum inside the line the data do not
-- bound phi_J: an error that says so, rather than a fit that runs away.
local PROFILE_STEPS, PROFILE_SPAN = 60, 0.06  -- phi_J from just above the largest phi
local function qstar_with_phiJ(x, y, e, phiJ)
  return bagnold.fit{model = "qstar", x = x, y = y, err = e, fixed = {phiJ = phiJ},
                     start = {Q0 = 0, c = y[1] * (phiJ - x[1]), phiJ = phiJ, x = 1}}
end
-- the fits with phi_J fixed along the line beyond the largest phi, and the
-- least chi^2 among them (an error where that lies at an end of the line)
local function qstar_profile(x, y, e)
  local top = math.max(table.unpack(x))
  local profile, best = {}, nil
  for k = 1, PROFILE_STEPS do
    local phiJ = top + PROFILE_SPAN * k / PROFILE_STEPS
    local ok, f = pcall(qstar_with_phiJ, x, y, e, phiJ)
    if ok then
      profile[#profile + 1] = {phiJ = phiJ, chi2 = f.chi2_dof * f.dof, fit = f}
      if not best or profile[#profile].chi2 < best.chi2 then best = profile[#profile] end
    end
  end
  if not best then error("qstar: no fit with phi_J fixed converges beyond the largest phi", 3) end
  if best == profile[1] or best == profile[#profile] then
    error(string.format("qstar: the data do not bound phi_J: chi2 of the fits with phi_J fixed "
                        .. "%s from %.3g at phi_J %.4g to %.3g at %.4g, least at the %s end",
                        best == profile[#profile] and "falls" or "rises", profile[1].chi2,
                        profile[1].phiJ, profile[#profile].chi2, profile[#profile].phiJ,
                        best == profile[1] and "near" or "far"), 3)
  end
  return best
end
function M.qstar(fits, o)
  o = o or {}
  local x, y, e = {}, {}, {}
  for _, f in ipairs(fits) do
    if not f.failed and f.err.Qstar > 0 then
      x[#x + 1], y[#y + 1] = f.phi, math.abs(f.p.Qstar)
      e[#e + 1] = f.err.Qstar
    end
  end
  -- three parameters with phi_J fixed; free, four and a degree of freedom
  local least = o.phiJ and 3 or 5
  if #x < least then
    error(string.format("qstar: needs crossover fits at %d or more phi (has %d)", least, #x), 2)
  end
  if o.phiJ then return qstar_with_phiJ(x, y, e, o.phiJ) end
  local best = qstar_profile(x, y, e)
  local start = {Q0 = best.fit.p.Q0, c = best.fit.p.c, phiJ = best.phiJ, x = best.fit.p.x}
  return bagnold.fit{model = "qstar", x = x, y = y, err = e, start = start}
end

function M.power_law(points, quantity, o)
  o = o or {}
  local phiJ = o.phiJ or M.phiJ
  local match = sweep_of(o, {rate = o.rate or slowest(points, o)})
  if o.Q then match.Q = o.Q end
  local pts = {}
  for _, p in ipairs(M.select(points, match, "phi")) do
    if (not o.lo or p.phi >= o.lo) and (not o.hi or p.phi <= o.hi) then pts[#pts + 1] = p end
  end
  local x, y, e = columns(pts, "phi", quantity)
  if #x < 2 then
    error(string.format("power_law: %s at %d phi (with a finite value and error): it needs 2 or "
                        .. "more", quantity, #x), 0)
  end
  local beta0 = #x >= 2 and math.log(y[#y] / y[1]) / math.log((phiJ - x[1]) / (phiJ - x[#x])) or 2
  return bagnold.fit{model = "power", x = x, y = y, err = e, fixed = {phiJ = phiJ},
                     start = {c = y[1] * (phiJ - x[1]) ^ beta0, beta = beta0}}
end

-- phi = phiJ - c I^a and mu = muJ + c I^b over the points at one Q (o.least:
-- only that many of least I). The error of I enters as an effective
-- variance: err_y^2 + (dy/dI err_I)^2, the slope from a first pass.
-- a_eff, the slope of ln(phi_J - phi) in ln I as I -> 0 (the reference's
-- Fig. 14b), is fitted over the a_window points of least I at its Q (as
-- beta_eff takes the phi nearest jamming), not over the whole range, where
-- the form misfits: the account's rows and the figure phiJ_I alike.
M.a_window = 5
function M.constitutive(points, o)
  o = o or {}
  local pts = M.select(points, sweep_of(o, {Q = o.Q}), "I")
  local I, phi, mu, eI, emu, fitted = {}, {}, {}, {}, {}, {}
  for _, p in ipairs(pts) do
    if known(p, "I") and known(p, "mu") and #I < (o.least or math.huge) then
      fitted[#fitted + 1] = p
      I[#I + 1], phi[#phi + 1], mu[#mu + 1] = p.I, p.phi, p.mu
      eI[#eI + 1], emu[#emu + 1] = p.err.I, p.err.mu
    end
  end
  local function slope(model, p, x)
    local h = 1e-6 * x
    return (bagnold.fit_eval(model, p, x + h) - bagnold.fit_eval(model, p, x - h)) / (2 * h)
  end
  local function two_pass(model, y, ey, start, fixed)
    local e = {}
    for i = 1, #y do e[i] = math.max(ey and ey[i] or 0, 1e-4) end
    local first = bagnold.fit{model = model, x = I, y = y, err = e, start = start, fixed = fixed}
    for i = 1, #y do
      local dy = slope(model, first.p, I[i]) * eI[i]
      e[i] = math.sqrt((ey and ey[i] or 0) ^ 2 + dy * dy)
      if not (e[i] > 0) then e[i] = 1e-6 end
    end
    return bagnold.fit{model = model, x = I, y = y, err = e, start = first.p, fixed = fixed}
  end
  local fixed = o.phiJ and {phiJ = o.phiJ} or nil
  local phi_fit = two_pass("phi_of_I", phi, nil, {phiJ = o.phiJ or M.phiJ, c = 1, a = 0.5}, fixed)
  local mu_fit = two_pass("mu_of_I", mu, emu, {muJ = o.muJ or 0.1, c = 1, b = 0.5},
                          o.muJ and {muJ = o.muJ} or nil)
  return {phi = phi_fit, mu = mu_fit, points = fitted}
end

-- The apparent jamming point of one model's points at two rates: jammed
-- where B_p at the slower rate exceeds twice B_p at the faster (a jammed
-- packing's p hardly moves with the rate, so B_p = p / rate^2 grows 100x
-- over a decade of rate; in Bagnold's regime it does not move). phi_J
-- lies between the densest unjammed phi and the loosest jammed one (the
-- bracket, free of any form), and B_p = c (phi_J - phi)^(-beta) fitted
-- with phi_J free over the densest `window` (4) unjammed phi at the slower
-- rate places it (its errors scaled by sqrt(chi2/dof) where it misfits,
-- once, by the fit).
-- o = {model, slow, fast, window}; returns {below, above (nil: none
-- jammed), jammed = {[phi] = true}, fit (nil: fewer than window points, or
-- failed), why (when no fit)}.
function M.jamming(points, o)
  local out = {jammed = {}}
  local unjammed = {}
  for _, p in ipairs(M.select(points, {rate = o.slow, model = o.model}, "phi")) do
    local q = M.select(points, {rate = o.fast, model = o.model, phi = p.phi})[1]
    if q then
      if p.Bp > 2 * q.Bp then
        out.jammed[p.phi] = true
        out.above = out.above or p.phi
      elseif not out.above then
        unjammed[#unjammed + 1] = p
        out.below = p.phi
      end
    end
  end
  local window = o.window or 4
  if #unjammed < window then
    out.why = string.format("%d unjammed phi, the fit needs %d", #unjammed, window)
    return out
  end
  local x, y, e = {}, {}, {}
  for i = #unjammed - window + 1, #unjammed do
    local p = unjammed[i]
    x[#x + 1], y[#y + 1], e[#e + 1] = p.phi, p.Bp, p.err.Bp
  end
  local top = out.above or x[#x] + 0.05
  local ok, fit = pcall(bagnold.fit, {model = "power", x = x, y = y, err = e,
                                      start = {phiJ = (x[#x] + top) / 2,
                                               c = y[#y] * ((top - x[#x]) / 2) ^ 2, beta = 2}})
  if ok then  -- its errors scaled by sqrt(chi2/dof) already, by the fit
    fit.lo, fit.hi = x[1], x[#x]
    out.fit = fit
  else
    out.why = tostring(fit)
  end
  return out
end

-- The straight line phi = phi0 + slope I through the points at one Q
-- (the reference's Fig. 14a), least squares with equal weights (phi is
-- set, not measured); the errors from the scatter about the line.
function M.linear_phi(points, o)
  o = o or {}
  local pts = M.select(points, sweep_of(o, {Q = o.Q}), "I")
  local n, sx, sy, sxx, sxy = 0, 0, 0, 0, 0
  for _, p in ipairs(pts) do
    if p.I == p.I then
      n, sx, sy = n + 1, sx + p.I, sy + p.phi
      sxx, sxy = sxx + p.I * p.I, sxy + p.I * p.phi
    end
  end
  if n < 3 then error(string.format("linear_phi: needs 3 points, has %d", n), 2) end
  local d = n * sxx - sx * sx
  local slope = (n * sxy - sx * sy) / d
  local phi0 = (sy - slope * sx) / n
  local ss = 0
  for _, p in ipairs(pts) do
    if p.I == p.I then ss = ss + (p.phi - phi0 - slope * p.I) ^ 2 end
  end
  local s2 = ss / (n - 2)
  return {p = {phi0 = phi0, slope = slope},
          err = {phi0 = math.sqrt(s2 * sxx / d), slope = math.sqrt(s2 * n / d)},
          rms = math.sqrt(ss / n), dof = n - 2}
end

function M.nearest(list, target)
  local best
  for _, v in ipairs(list) do
    if not best or math.abs(v - target) < math.abs(best - target) then best = v end
  end
  return best
end

-- The mean histogram of collision angles over the runs of one point
-- (match: phi, Q, rate, and tag and model as select takes them: nil for
-- the untagged grid of the paper's model), of the runs the point stands on
-- (points.kept): its bins' centres and densities, each run's densities
-- (for their scatter), and the bins' edges; or nil where no run holds one.
function M.theta(runs, match)
  local group = {}
  for _, r in ipairs(runs) do
    local m = r.measurement or r
    if r.tag == match.tag and points_lib.model_of(r) == (match.model or "") and m.theta
       and close(r.phi, match.phi) and close(r.Q, match.Q)
       and close(r.rate, match.rate) then
      group[#group + 1] = {measurement = m}
    end
  end
  if #group == 0 then return nil end
  local sum, per_run, edges = {}, {}, nil
  for _, r in ipairs(points_lib.kept(group)) do
    edges, per_run[#per_run + 1] = r.measurement.theta.edges, r.measurement.theta.density
    for i, d in ipairs(r.measurement.theta.density) do sum[i] = (sum[i] or 0) + d end
  end
  local centres = {}
  for i = 1, #sum do
    centres[i], sum[i] = 0.5 * (edges[i] + edges[i + 1]), sum[i] / #per_run
  end
  return centres, sum, per_run, edges
end

function M.abs_cos(centres, density)
  local sxy, sxx, mean = 0, 0, 0
  for i, t in ipairs(centres) do
    local c = math.abs(math.cos(math.rad(t)))
    sxy, sxx, mean = sxy + c * density[i], sxx + c * c, mean + density[i] / #centres
  end
  local C, rss = sxy / sxx, 0
  for i, t in ipairs(centres) do
    rss = rss + (density[i] - C * math.abs(math.cos(math.rad(t)))) ^ 2
  end
  return C, math.sqrt(rss / #centres) / mean
end

function M.z_check(points)
  local rows = {}
  for _, p in ipairs(points) do
    local two = 2 * p.tau_dur * p.nu_coll
    local e_tau, e_nu = p.err.tau_dur or 0 / 0, p.err.nu_coll or 0 / 0  -- unknown, not an error
    local err = two * math.sqrt((e_tau / p.tau_dur) ^ 2 + (e_nu / p.nu_coll) ^ 2)
    rows[#rows + 1] = {phi = p.phi, Q = p.Q, rate = p.rate, tag = p.tag, model = p.model,
                       Z = p.Z, err_Z = p.err.Z or 0 / 0,
                       two_tau_nu = two, err_two_tau_nu = err, ratio = p.Z / two}
  end
  return rows
end

-- Density bands and the flow profile of a running system: continues sys
-- for `strain`, every 0.01 strain binning the disks by height into `bins`
-- layers. Returns the density contrast (max - min) / mean of the layers'
-- time-averaged area fractions, and the rms deviation of the layers' mean
-- x velocity from the imposed profile rate y, over rate L / 2 (the
-- profile's amplitude). A uniform flow shows sampling noise only.
function M.layers(sys, strain, bins)
  local L, d = sys.L, sys:diameters()
  local area, vx, n = {}, {}, {}
  for b = 1, bins do area[b], vx[b], n[b] = 0, 0, 0 end
  local samples = math.floor(strain / 0.01 + 0.5)
  for _ = 1, samples do
    sys:run{strain = 0.01}
    local pos, vel = sys:positions(), sys:velocities()
    for i, p in ipairs(pos) do
      local b = math.min(bins, math.floor((p[2] / L + 0.5) * bins) + 1)
      area[b] = area[b] + math.pi * d[i] * d[i] / 4
      vx[b] = vx[b] + vel[i][1] - sys.rate * p[2]  -- against the imposed profile
      n[b] = n[b] + 1
    end
  end
  local lo, hi, mean, dev = math.huge, 0, 0, 0
  for b = 1, bins do
    local f = area[b] / samples / (L * L / bins)
    lo, hi, mean = math.min(lo, f), math.max(hi, f), mean + f / bins
    dev = dev + (vx[b] / n[b]) ^ 2 / bins
  end
  return (hi - lo) / mean, math.sqrt(dev) / (sys.rate * L / 2)
end

return M
