-- boundaries.lua — walls and gravity checked against what is known (issue
-- 40 §4), each part a committed experiment with its data, a figure and a
-- row of doc/BOUNDARIES.md:
--
--   bagnold run scripts/boundaries.lua part=hydrostatic|couette|incline|creep [out=data/boundaries]
--   bagnold run scripts/boundaries.lua part=couette_figure   (the figure again, from the data)
--                                      [figures=doc/boundaries]
--
-- hydrostatic: a packing at rest under gravity on a rough floor, its free
--   surface above. At rest each layer carries the weight of the disks above
--   it, p_yy(y) = g M(y) / L with M(y) the mass above height y, from the
--   measured density profile (rho = 2 phi; in the bulk, p_yy = rho g (h - y)).
--   Independent packings (seeds) give the error of each layer's p_yy - g M / L
--   (a packing at rest has no time average to speak of: its layers' values
--   are frozen into its configuration), and the verdict in the bulk, 3 d_s
--   and more from the floor and the surface, is |mean| <= 2 standard errors.
--
-- couette: plane shear between rough walls, the top one at a velocity U and
--   held at the pressure P, at two Q and three U. In the bulk, 5 d_s and more
--   from either wall, the local I = (d vx / dy) / sqrt(p), mu = sigma / p and
--   phi, each a time average with its block error; then a Lees-Edwards run
--   at the same Q and P (the barostat) and the rate I sqrt(P) gives mu and
--   phi at that I. Verdict: each differs by at most 2 combined errors.
--
-- incline: flow down a rough plane, a free surface above, at angles theta
--   of gravity from the plane's normal. Momentum balance in a steady flow
--   makes sigma_xy / p_yy = tan theta at every depth; mu = sigma / p (p the
--   mean normal stress) is tan theta where the normal stresses are equal,
--   and the verdict compares it in the bulk (5 d_s and more from the floor,
--   3 from the surface) within 2 errors. The velocity is fitted with
--   Bagnold's v = v0 + c (h^a - (h - y)^a) (h the surface, v0 the slip),
--   the exponent a against 3/2; and at one thickness the angle below which
--   the flow stops: the flow at the smallest angle tilted lower, its
--   surface's velocity traced until it is below 1e-3 sqrt(g d_s) or not.
--
-- creep: the top wall driven by a shear stress mu0 P at the pressure P.
--   Above the yield stress the middle third of the channel flows at some
--   I, and a Lees-Edwards run at that I and P must give back mu0 within 2
--   errors (the rate-controlled flow curve's rate for that stress). Below
--   it the flow arrests: the wall's velocity is traced as it decays.
local bagnold = require "bagnold"
local plot = require "bagnold.plot"
local profile = require "bagnold.profile"
local a = bagnold.args{part = "hydrostatic", seeds = 8, out = "data/boundaries",
                       figures = "doc/boundaries", N = 1024, g = 1e-4, Q = 0.5,
                       settle = 8000, bins = 24, P = 1e-3, strain = 30, warm = 10,
                       Q_incline = 1, g_incline = 1e-4, settle_incline = 20000, measure_incline = 10000,
                       bins_incline = 12, incline_seeds = 4}
local ANGLES, STOP_ANGLES = {8, 10, 12}, {6, 5, 4}  -- degrees: flowing, and where it may stop
local CREEP_FLOWING, CREEP_ARRESTED = {0.16, 0.2}, {0.06, 0.09}  -- mu0 = shear stress / P

local function mean_and_error(values)
  local n, s = #values, 0
  for _, v in ipairs(values) do s = s + v end
  local m, ss = s / n, 0
  for _, v in ipairs(values) do ss = ss + (v - m) ^ 2 end
  return m, math.sqrt(ss / (n - 1) / n)
end

-- the surface: the top of the highest layer at least half as dense as the bulk
local function surface_of(prof)
  local top = 0
  for k = 1, #prof.y do if prof.phi[k] > 0.4 then top = prof.y[k] + prof.dy / 2 end end
  return top
end

local function hydrostatic()
  local per_seed, y, dy, L, floor = {}, nil, nil, nil, nil
  local surface = {}
  for seed = 1, a.seeds do
    local sys <close> = bagnold.system{N = a.N, phi = 0.8, Q = a.Q, seed = seed,
                                       walls = {kind = "rough", top = "none"},
                                       gravity = {g = a.g}}
    sys:run{time = a.settle}
    local prof = profile.measure(sys, {time = 200, every = 10, bins = a.bins})
    y, dy, L, floor = prof.y, prof.dy, sys.L, sys.wall.bottom
    -- the mass above each layer's middle: the layers above, half its own
    local above, row = 0, {}
    for k = #y, 1, -1 do
      local m = 2 * prof.phi[k] * dy * L
      row[k] = {pyy = prof.total_yy[k], weight = a.g * (above + m / 2) / L, phi = prof.phi[k],
                Tg = prof.Tg[k]}
      above = above + m
    end
    local top = surface_of(prof)
    surface[seed] = top
    per_seed[seed] = row
    io.write(string.format("seed %d: surface at %.2f above the floor, E_kin %.3g\n", seed,
                           top - floor, sys:energy().kin))
  end
  local h = mean_and_error(surface)
  bagnold.make_dir(a.out)
  local csv = assert(io.open(a.out .. "/hydrostatic.csv.tmp", "w"))
  csv:write("layer,y,height,phi,phi_err,pyy,pyy_err,weight,weight_err,diff,diff_err,bulk\n")
  local rows, agree, bulk_n, worst = {}, 0, 0, 0
  for k = 1, #y do
    local col = function(key)
      local v = {}
      for s = 1, a.seeds do v[s] = per_seed[s][k][key] end
      return v
    end
    local diff = {}
    for s = 1, a.seeds do diff[s] = per_seed[s][k].pyy - per_seed[s][k].weight end
    local r = {y = y[k], height = y[k] - floor}
    r.phi, r.phi_err = mean_and_error(col("phi"))
    r.pyy, r.pyy_err = mean_and_error(col("pyy"))
    r.weight, r.weight_err = mean_and_error(col("weight"))
    r.diff, r.diff_err = mean_and_error(diff)
    r.bulk = r.height - dy / 2 >= 3 and y[k] + dy / 2 <= h - 3
    if r.bulk then
      bulk_n = bulk_n + 1
      local z = math.abs(r.diff) / r.diff_err
      worst = math.max(worst, z)
      if z <= 2 then agree = agree + 1 end
    end
    rows[k] = r
    csv:write(string.format("%d,%.10g,%.10g,%.6g,%.3g,%.8g,%.3g,%.8g,%.3g,%.4g,%.3g,%d\n", k,
                            r.y, r.height, r.phi, r.phi_err, r.pyy, r.pyy_err, r.weight,
                            r.weight_err, r.diff, r.diff_err, r.bulk and 1 or 0))
  end
  csv:close()
  assert(os.rename(a.out .. "/hydrostatic.csv.tmp", a.out .. "/hydrostatic.csv"))
  -- the bulk's slope, p_yy = c - rho g y, against the bulk's density
  local fx, fy, fe, phis = {}, {}, {}, {}
  for _, r in ipairs(rows) do
    if r.bulk then
      fx[#fx + 1], fy[#fy + 1], fe[#fe + 1] = r.height, r.pyy, r.pyy_err
      phis[#phis + 1] = r.phi
    end
  end
  local fit = bagnold.fit{model = "linear", x = fx, y = fy, err = fe, start = {a = fy[1], b = 0}}
  local phi_bulk, phi_bulk_err = mean_and_error(phis)
  local rho_fit, rho_fit_err = -fit.p.b / a.g, fit.err.b / a.g
  print(string.format("hydrostatic: N %d, g %g, Q %g, %d packings; surface %.2f above the floor",
                      a.N, a.g, a.Q, a.seeds, h - floor))
  print(string.format("  p_yy = g M(y) / L within 2 errors in %d of %d bulk layers (the worst %.2f errors)",
                      agree, bulk_n, worst))
  print(string.format("  bulk slope: rho = %.4f +- %.4f from dp_yy/dy, against 2 phi = %.4f +- %.4f "
                      .. "measured (chi2/dof %.2f)", rho_fit, rho_fit_err, 2 * phi_bulk,
                      2 * phi_bulk_err, fit.chi2_dof))
  bagnold.make_dir(a.figures)
  local series = {
    {label = "p_{yy} measured", x = {}, y = {}, err = {}, color = 0},
    {label = "g M(y) / L, the weight above", x = {}, y = {}, lines = true, color = 1},
  }
  for _, r in ipairs(rows) do
    if r.phi > 0.05 then
      table.insert(series[1].x, r.height)
      table.insert(series[1].y, r.pyy)
      table.insert(series[1].err, r.pyy_err)
      table.insert(series[2].x, r.height)
      table.insert(series[2].y, r.weight)
    end
  end
  plot.figure(a.figures, {name = "hydrostatic",
                          title = string.format("a packing at rest under gravity (N %d, g %g, %d packings): "
                                                .. "p_{yy} against the weight above", a.N, a.g, a.seeds),
                          xlabel = "height above the floor y - y_b [d_s]",
                          ylabel = "p_{yy} [m_0 τ_e^{-2}]", series = series,
                          marks = {{x = 3, label = "3 d_s"}, {x = h - floor - 3, label = "surface - 3 d_s"}}})
  print("drew " .. a.figures .. "/hydrostatic.png")
end

-- Bands of a flow between walls over `time`, a sample every `every`: in
-- each, mu, phi, p and the local rate with their block errors, mu's by the
-- delta method over its series (as bagnold.profile's). Each sample cuts
-- [y0, y1] into layers some 2 d_s thin, so that a layer's kinetic stress
-- (about its own mean flow) holds little of the shear's, rho (rate dy)^2
-- / 12; a band is the layers whose middles lie at least `margin` from
-- both walls, its stresses and phi their mean, its rate the slope of their
-- vx against y.
local function bands(sys, y0, y1, margins, time, every)
  local n, bins = math.floor(time / every + 0.5), math.max(2, math.floor((y1 - y0) / 2))
  local floor, top = sys.wall.bottom, sys.wall.top
  local series = {}
  for b = 1, #margins do series[b] = {sigma = {}, p = {}, phi = {}, rate = {}} end
  for i = 1, n do
    sys:run{time = every}
    local l = sys:layers{bins = bins, from = y0, to = y1}
    for b, margin in ipairs(margins) do
      local ks = {}
      for k = 1, bins do
        if l.y[k] - floor >= margin and top - l.y[k] >= margin then ks[#ks + 1] = k end
      end
      local m = #ks
      local sigma, p, phi, ym, vm = 0, 0, 0, 0, 0
      for _, k in ipairs(ks) do
        sigma, p, phi = sigma + l.sigma[k] / m, p + l.p[k] / m, phi + l.phi[k] / m
        ym, vm = ym + l.y[k] / m, vm + l.vx[k] / m
      end
      local sxy, syy = 0, 0
      for _, k in ipairs(ks) do
        sxy, syy = sxy + (l.y[k] - ym) * (l.vx[k] - vm), syy + (l.y[k] - ym) ^ 2
      end
      local sb = series[b]
      sb.sigma[i], sb.p[i], sb.phi[i], sb.rate[i] = sigma, p, phi, sxy / syy
    end
  end
  local out = {}
  for b = 1, #margins do
    local o, err = {margin = margins[b]}, {}
    for q, v in pairs(series[b]) do
      local avg = bagnold.average()
      for _, x in ipairs(v) do avg:add(x) end
      o[q], err[q] = avg:mean(), avg:error()
    end
    o.mu = o.sigma / o.p
    local z = bagnold.average()
    for i = 1, n do z:add((series[b].sigma[i] - o.mu * series[b].p[i]) / o.p) end
    err.mu = z:error()
    o.I = o.rate / math.sqrt(o.p)
    err.I = o.I * math.sqrt((err.rate / o.rate) ^ 2 + (0.5 * err.p / o.p) ^ 2)
    o.err = err
    out[b] = o
  end
  return out
end

-- The rows of a CSV with a header, each a table of numbers by column.
local function read_csv(path)
  local f = assert(io.open(path))
  local names, rows = {}, {}
  for name in f:read("l"):gmatch("[^,]+") do names[#names + 1] = name end
  for line in f:lines() do
    local row, k = {}, 0
    for v in line:gmatch("[^,]+") do
      k = k + 1
      row[names[k]] = tonumber(v) or (v:match("nan") and 0 / 0) or v
    end
    rows[#rows + 1] = row
  end
  f:close()
  return rows
end

-- mu and phi against the local I, the walls' bulk and middle third beside
-- Lees-Edwards, from couette.csv's rows
local function couette_figure(rows)
  bagnold.make_dir(a.figures)
  local panels = {}
  for _, q in ipairs{"mu", "phi"} do
    local series = {}
    for k, Q in ipairs{1, 10} do
      local function series_of(label, keep, x, y, e, pt)
        local out = {label = label, x = {}, y = {}, err = {}, color = 3 * (k - 1), points = true, pt = pt}
        for _, r in ipairs(rows) do
          if r.Q == Q and keep(r) then
            out.x[#out.x + 1], out.y[#out.y + 1], out.err[#out.err + 1] = r[x], r[y], r[e]
          end
        end
        return out
      end
      local bulk = function(r) return r.band == 5 end
      local middle = function(r) return r.band ~= 5 end
      series[#series + 1] = series_of(string.format("walls, Q %g, 5 d_s in", Q), bulk, "I", q,
                                      q .. "_err", 7)
      series[#series + 1] = series_of(string.format("walls, Q %g, the middle third", Q), middle, "I",
                                      q, q .. "_err", 5)
      series[#series + 1] = series_of(string.format("Lees-Edwards, Q %g", Q), bulk, "le_I", "le_" .. q,
                                      "le_" .. q .. "_err", 6)
    end
    panels[#panels + 1] = {title = q == "mu" and "μ = σ/p" or "φ",
                           xlabel = "local I = (dv_x/dy) / √p", ylabel = q == "mu" and "μ" or "φ",
                           logx = true, xrange = {0.003, 0.05},
                           key = q == "mu" and "inside left top" or "inside right top", series = series}
  end
  plot.figure(a.figures, {name = "couette", title = string.format(
    "plane Couette between rough walls at P = %g against Lees-Edwards at the same I", a.P),
    layout = {1, 2}, panels = panels})
  print("drew " .. a.figures .. "/couette.png")
end

local function couette()
  local rows = {}
  bagnold.make_dir(a.out)
  for _, Q in ipairs{1, 10} do
    for _, U in ipairs{0.005, 0.015, 0.05} do
      -- a dilute start, which the wall compresses after its hold: a dense
      -- random start's overlaps throw disks through the rough walls at Q 10
      local sys <close> = bagnold.system{N = 2 * a.N, phi = 0.5, Q = Q, seed = 1,
                                         walls = {kind = "rough", velocity = U, pressure = a.P}}
      sys:run{time = 5000}
      local rate0 = U / sys.wall.height  -- the wall's shear, for the strains
      sys:run{time = a.warm / rate0}
      local H = sys.wall.height
      -- the bulk 5 d_s from the walls, and the middle third of the channel
      local y0, y1 = sys.wall.bottom + 4, sys.wall.top - 4
      local measured = bands(sys, y0, y1, {5, H / 3}, a.strain / rate0, 0.02 / rate0)
      for _, w in ipairs(measured) do
        -- Lees-Edwards at the band's I and the walls' pressure
        local le <close> = bagnold.system{N = a.N, phi = w.phi, Q = Q, rate = w.I * math.sqrt(a.P),
                                          pressure = a.P, seed = 1}
        le:run{strain = a.warm}
        local m = le:measure{strain = a.strain, quiet = true}
        local row = {Q = Q, U = U, H = H, band = w.margin, wall = w, le = m}
        row.dmu = (w.mu - m.mu) / math.sqrt(w.err.mu ^ 2 + m.err.mu ^ 2)
        row.dphi = (w.phi - m.phi) / math.sqrt(w.err.phi ^ 2 + m.err.phi ^ 2)
        rows[#rows + 1] = row
        print(string.format("Q %g U %g, %.1f d_s from the walls: I %.4g +- %.2g, mu %.4f +- %.4f, "
                            .. "phi %.4f +- %.4f, p %.4g | Lees-Edwards at I %.4g: mu %.4f +- %.4f, "
                            .. "phi %.4f +- %.4f | %.1f and %.1f errors", Q, U, w.margin, w.I,
                            w.err.I, w.mu, w.err.mu, w.phi, w.err.phi, w.p, m.I, m.mu, m.err.mu,
                            m.phi, m.err.phi, row.dmu, row.dphi))
      end
    end
  end
  local csv = assert(io.open(a.out .. "/couette.csv.tmp", "w"))
  csv:write("Q,U,H,band,I,I_err,mu,mu_err,phi,phi_err,p,p_err,le_I,le_mu,le_mu_err,le_phi,le_phi_err,"
            .. "mu_errors_apart,phi_errors_apart\n")
  local agree = 0
  for _, r in ipairs(rows) do
    local w, m = r.wall, r.le
    csv:write(string.format("%g,%g,%.6g,%.4g,%.6g,%.3g,%.6g,%.3g,%.6g,%.3g,%.6g,%.3g,%.6g,%.6g,%.3g,%.6g,%.3g,"
                            .. "%.2f,%.2f\n", r.Q, r.U, r.H, r.band, w.I, w.err.I, w.mu, w.err.mu, w.phi,
                            w.err.phi, w.p, w.err.p, m.I, m.mu, m.err.mu, m.phi, m.err.phi, r.dmu,
                            r.dphi))
    if r.band == 5 and math.abs(r.dmu) <= 2 and math.abs(r.dphi) <= 2 then agree = agree + 1 end
  end
  csv:close()
  assert(os.rename(a.out .. "/couette.csv.tmp", a.out .. "/couette.csv"))
  print(string.format("couette: %d of %d points (bulk 5 d_s from the walls) agree with Lees-Edwards "
                      .. "in mu and phi within 2 errors", agree, #rows / 2))
  couette_figure(read_csv(a.out .. "/couette.csv"))
end

-- a flow down the plane at angle theta (degrees): the system after `time`
local function incline_run(theta, time, seed)
  local sys = bagnold.system{N = a.N, phi = 0.8, Q = a.Q_incline, seed = seed,
                             walls = {kind = "rough", top = "none"},
                             gravity = {g = a.g_incline, angle = theta}}
  sys:run{time = time}
  return sys
end

local function incline()
  local rows = {}
  bagnold.make_dir(a.out)
  local csv = assert(io.open(a.out .. "/incline.csv.tmp", "w"))
  csv:write("theta,layer,height,phi,phi_err,vx,vx_err,mu,mu_err,ratio,ratio_err,I,bulk\n")
  for _, theta in ipairs(ANGLES) do
    -- independent flows (seeds): a flow's slow fluctuations leave a single
    -- run's block errors unknown; the seeds' spread is the error
    local per, floor, dy, ys, h = {}, nil, nil, nil, 0
    for seed = 1, a.incline_seeds do
      local sys <close> = incline_run(theta, a.settle_incline, seed)
      floor = sys.wall.bottom
      local prof = profile.measure(sys, {time = a.measure_incline, every = 20, bins = a.bins_incline})
      per[seed], dy, ys = prof, prof.dy, prof.y
      h = h + surface_of(prof) / a.incline_seeds
    end
    local function across(f)  -- f(prof) over the seeds: mean and standard error
      local v = {}
      for seed = 1, a.incline_seeds do v[seed] = f(per[seed]) end
      return mean_and_error(v)
    end
    -- by layer, and the bulk (5 d_s above the floor, 3 below the surface)
    local layer, bulk_ks = {}, {}
    for k = 1, #ys do
      local r = {height = ys[k] - floor}
      r.phi, r.phi_err = across(function(pr) return pr.phi[k] end)
      r.vx, r.vx_err = across(function(pr) return pr.vx[k] end)
      r.mu, r.mu_err = across(function(pr) return pr.mu[k] end)
      r.ratio, r.ratio_err = across(function(pr) return pr.sigma[k] / pr.total_yy[k] end)
      r.I = across(function(pr) return pr.I[k] end)
      r.bulk = r.height - dy / 2 >= 5 and ys[k] + dy / 2 <= h - 3
      if r.bulk then bulk_ks[#bulk_ks + 1] = k end
      layer[k] = r
      csv:write(string.format("%g,%d,%.6g,%.5g,%.3g,%.6g,%.3g,%.5g,%.3g,%.5g,%.3g,%.4g,%d\n", theta, k,
                              r.height, r.phi, r.phi_err, r.vx, r.vx_err, r.mu, r.mu_err, r.ratio,
                              r.ratio_err, r.I, r.bulk and 1 or 0))
    end
    local function bulk_of(numerator, denominator)
      return across(function(pr)
        local n, d = 0, 0
        for _, k in ipairs(bulk_ks) do n, d = n + pr[numerator][k], d + pr[denominator][k] end
        return n / d
      end)
    end
    local mu, mu_err = bulk_of("sigma", "p")
    local ratio, ratio_err = bulk_of("sigma", "total_yy")
    local fx, fy, fe = {}, {}, {}
    for _, r in ipairs(layer) do
      if r.phi > 0.4 and r.vx_err > 0 then
        fx[#fx + 1], fy[#fy + 1], fe[#fe + 1] = r.height, r.vx, r.vx_err
      end
    end
    local depth = h - floor
    local ok, fit = pcall(bagnold.fit, {model = "bagnold_profile", x = fx, y = fy, err = fe,
                                        start = {v0 = fy[1], c = (fy[#fy] - fy[1]) / depth ^ 1.5, a = 1.5},
                                        fixed = {h = depth}})
    local row = {theta = theta, tan = math.tan(math.rad(theta)), h = depth, mu = mu, mu_err = mu_err,
                 ratio = ratio, ratio_err = ratio_err, fit = ok and fit or nil, layer = layer,
                 surface_v = fy[#fy]}
    rows[#rows + 1] = row
    print(string.format("theta %g (tan %.4f), %d flows: thickness %.1f, surface v %.4g; bulk sigma/p_yy %.4f "
                        .. "+- %.4f, mu %.4f +- %.4f (%.1f errors from tan); Bagnold's exponent %s",
                        theta, row.tan, a.incline_seeds, depth, row.surface_v, ratio, ratio_err, mu,
                        mu_err, (mu - row.tan) / mu_err,
                        ok and string.format("%.3f +- %.3f (chi2/dof %.2f)", fit.p.a, fit.err.a,
                                             fit.chi2_dof) or ("fit failed: " .. tostring(fit))))
  end
  csv:close()
  assert(os.rename(a.out .. "/incline.csv.tmp", a.out .. "/incline.csv"))
  -- where the flow stops: the flow at the first angle, its disks as they
  -- move, tilted to each lower angle and run on until the surface has
  -- stopped (its velocity below 1e-3 sqrt(g d_s)) or not
  local flowing <close> = incline_run(ANGLES[1], a.settle_incline, 1)
  local x, v = flowing:positions(), flowing:velocities()
  local start = {L = flowing.L, x = {}, y = {}, vx = {}, vy = {}, diameter = flowing:diameters()}
  for i = 1, #x do
    start.x[i], start.y[i], start.vx[i], start.vy[i] = x[i][1], x[i][2], v[i][1], v[i][2]
  end
  local surface_v = function(prof)
    local top = 0
    for k = 1, #prof.y do if prof.phi[k] > 0.4 then top = prof.vx[k] end end
    return top
  end
  local stops = {}
  for _, theta in ipairs(STOP_ANGLES) do
    local sys <close> = bagnold.system{configuration = start, Q = a.Q_incline,
                                       walls = {kind = "rough", top = "none"},
                                       gravity = {g = a.g_incline, angle = theta}}
    local trace = {}
    for chunk = 1, 6 do
      sys:run{time = a.measure_incline / 2}
      local v = surface_v(profile.measure(sys, {time = 500, every = 50, bins = a.bins_incline}))
      trace[chunk] = string.format("%.2g", v)
      stops[theta] = v
    end
    local stopped = math.abs(stops[theta]) < 1e-3 * math.sqrt(a.g_incline)
    print(string.format("theta %g, tilted from the flow at %g: the surface's v_x every %g tau_e: %s: %s",
                        theta, ANGLES[1], a.measure_incline / 2, table.concat(trace, ", "),
                        stopped and "stopped" or "flowing"))
  end
  bagnold.make_dir(a.figures)
  local vseries, mseries = {}, {}
  for k, r in ipairs(rows) do
    local v = {label = string.format("θ = %g°", r.theta), x = {}, y = {}, err = {}, color = k - 1, points = true}
    local m = {label = string.format("θ = %g°", r.theta), x = {}, y = {}, err = {}, color = k - 1}
    for _, l in ipairs(r.layer) do
      if l.phi > 0.4 then
        table.insert(v.x, l.height)
        table.insert(v.y, l.vx)
        table.insert(v.err, l.vx_err)
        table.insert(m.x, l.height)
        table.insert(m.y, l.mu)
        table.insert(m.err, l.mu_err)
      end
    end
    vseries[#vseries + 1] = v
    if r.fit then
      local c = {label = "", x = {}, y = {}, lines = true, color = k - 1}
      for j = 0, 50 do
        local y = r.h * j / 50
        c.x[#c.x + 1], c.y[#c.y + 1] = y, r.fit.p.v0 + r.fit.p.c * (r.h ^ r.fit.p.a - (r.h - y) ^ r.fit.p.a)
      end
      vseries[#vseries + 1] = c
    end
    mseries[#mseries + 1] = m
    mseries[#mseries + 1] = {label = "", x = {0, r.h}, y = {r.tan, r.tan}, lines = true, color = k - 1, dt = 2}
  end
  plot.figure(a.figures, {name = "incline", title = string.format(
    "flow down a rough incline (N %d, Q %g, g %g): Bagnold's profile, and mu against tan θ (dashed)",
    a.N, a.Q_incline, a.g_incline), layout = {1, 2},
    panels = {{title = "velocity; curves: v0 + c (h^a - (h - y)^a)", xlabel = "height above the floor [d_s]",
               ylabel = "v_x [d_s / τ_e]", series = vseries},
              {title = "μ = σ/p by layer", xlabel = "height above the floor [d_s]", ylabel = "μ",
               series = mseries}}})
  print("drew " .. a.figures .. "/incline.png")
end

-- a flow between rough walls driven by the shear stress mu0 P at the
-- pressure P: the system after its start and warm-up
local function stressed(mu0, Q)
  local sys = bagnold.system{N = 2 * a.N, phi = 0.5, Q = Q, seed = 1,
                             walls = {kind = "rough", shear_stress = mu0 * a.P, pressure = a.P}}
  sys:run{time = 5000}
  return sys
end

local function creep()
  bagnold.make_dir(a.out)
  local csv = assert(io.open(a.out .. "/creep.csv.tmp", "w"))
  csv:write("mu0,I,I_err,mu,mu_err,phi,phi_err,le_I,le_mu,le_mu_err,mu_errors_apart,wall_velocity\n")
  -- above the yield stress: the middle third's I, and Lees-Edwards at that
  -- I and P gives back mu0 (the flow curve's rate for the stress)
  for _, mu0 in ipairs(CREEP_FLOWING) do
    local sys <close> = stressed(mu0, 1)
    sys:run{time = 20000}
    local rate0 = math.max(sys.wall.velocity / sys.wall.height, 1e-5)
    local H = sys.wall.height
    local w = bands(sys, sys.wall.bottom + 4, sys.wall.top - 4, {H / 3}, a.strain / rate0,
                    0.02 / rate0)[1]
    local le <close> = bagnold.system{N = a.N, phi = w.phi, Q = 1, rate = w.I * math.sqrt(a.P),
                                      pressure = a.P, seed = 1}
    le:run{strain = a.warm}
    local m = le:measure{strain = a.strain, quiet = true}
    local apart = (m.mu - mu0) / m.err.mu
    csv:write(string.format("%g,%.6g,%.3g,%.6g,%.3g,%.6g,%.3g,%.6g,%.6g,%.3g,%.2f,%.6g\n", mu0, w.I,
                            w.err.I, w.mu, w.err.mu, w.phi, w.err.phi, m.I, m.mu, m.err.mu, apart,
                            sys.wall.velocity))
    print(string.format("mu0 %g: the middle third flows at I %.4g +- %.2g (mu there %.4f +- %.4f); "
                        .. "Lees-Edwards at that I: mu %.4f +- %.4f, %.1f errors from mu0",
                        mu0, w.I, w.err.I, w.mu, w.err.mu, m.mu, m.err.mu, apart))
  end
  csv:close()
  assert(os.rename(a.out .. "/creep.csv.tmp", a.out .. "/creep.csv"))
  -- below it: the wall's velocity, and the bulk's strain rate, decay
  local trace = assert(io.open(a.out .. "/creep_arrest.csv.tmp", "w"))
  trace:write("mu0,time,wall_velocity\n")
  local series = {}
  for k, mu0 in ipairs(CREEP_ARRESTED) do
    local sys <close> = stressed(mu0, 1)
    local s = {label = string.format("μ_0 = %g", mu0), x = {}, y = {}, color = k - 1}
    for _ = 1, 60 do
      sys:run{time = 500}
      trace:write(string.format("%g,%.6g,%.6g\n", mu0, sys.time, sys.wall.velocity))
      s.x[#s.x + 1], s.y[#s.y + 1] = sys.time, math.abs(sys.wall.velocity)
    end
    series[#series + 1] = s
    print(string.format("mu0 %g: the wall's velocity %.3g at %g tau_e, %.3g at %g", mu0, s.y[2], s.x[2],
                        s.y[#s.y], s.x[#s.x]))
  end
  trace:close()
  assert(os.rename(a.out .. "/creep_arrest.csv.tmp", a.out .. "/creep_arrest.csv"))
  bagnold.make_dir(a.figures)
  plot.figure(a.figures, {name = "creep", title = string.format(
    "below the yield stress the flow arrests: the top wall's velocity under the shear stress μ_0 P (P = %g)", a.P),
    xlabel = "time [τ_e]", ylabel = "|U| [d_s / τ_e]", logy = true, series = series})
  print("drew " .. a.figures .. "/creep.png")
end

local parts = {hydrostatic = hydrostatic, couette = couette, incline = incline, creep = creep,
               couette_figure = function() couette_figure(read_csv(a.out .. "/couette.csv")) end}
assert(parts[a.part], "part = " .. tostring(a.part)
                      .. ": unknown (hydrostatic, couette, couette_figure, incline, creep)")()
