-- boundaries.lua — walls and gravity checked against what is known (issue
-- 40 §4), each part a committed experiment with its data, a figure and a
-- row of doc/BOUNDARIES.md:
--
--   bagnold run scripts/boundaries.lua part=hydrostatic [seeds=8] [out=data/boundaries]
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
local bagnold = require "bagnold"
local plot = require "bagnold.plot"
local profile = require "bagnold.profile"
local a = bagnold.args{part = "hydrostatic", seeds = 8, out = "data/boundaries",
                       figures = "doc/boundaries", N = 1024, g = 1e-4, Q = 0.5,
                       settle = 8000, bins = 24}

local function mean_and_error(values)
  local n, s = #values, 0
  for _, v in ipairs(values) do s = s + v end
  local m, ss = s / n, 0
  for _, v in ipairs(values) do ss = ss + (v - m) ^ 2 end
  return m, math.sqrt(ss / (n - 1) / n)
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
    -- the surface: the highest layer still half full
    local top = 0
    for k = 1, #y do if prof.phi[k] > 0.4 then top = y[k] + dy / 2 end end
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

local parts = {hydrostatic = hydrostatic}
assert(parts[a.part], "part = " .. tostring(a.part) .. ": unknown (hydrostatic)")()
