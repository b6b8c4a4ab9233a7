-- bagnold.plot: the reference's figures from a results directory, drawn by
-- gnuplot (PNG through its cairo terminal, and SVG).
--
--   bagnold plot RESULTS [FIGURE ...] [-o DIR]      (DIR defaults to RESULTS/figures)
--   require("bagnold.plot").all(store_or_dir, {out = DIR, only = {...}})
--   require("bagnold.plot").figure(DIR, spec)       one figure of your own
--
-- A figure the results have no data for is skipped with a one-line note.
-- spec = {name, title, xlabel, ylabel, logx, logy, key,
--         series = {{label, x, y, err, lines = true|nil}, ...}}
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local analysis = require "bagnold.analysis"

local M = {}

local function quote(s)
  return '"' .. tostring(s):gsub('\\', '\\\\'):gsub('"', '\\"') .. '"'
end

-- The gnuplot program for one output terminal.
local function program(spec, terminal, path)
  local out = {terminal, "set output " .. quote(path), "set encoding utf8"}
  out[#out + 1] = "set title " .. quote(spec.title or spec.name)
  out[#out + 1] = "set xlabel " .. quote(spec.xlabel or "")
  out[#out + 1] = "set ylabel " .. quote(spec.ylabel or "")
  if spec.logx then out[#out + 1] = "set logscale x" end
  if spec.logy then out[#out + 1] = "set logscale y" end
  if spec.xrange then out[#out + 1] = string.format("set xrange [%s:%s]", spec.xrange[1], spec.xrange[2]) end
  out[#out + 1] = "set key " .. (spec.key or "outside right top") .. " box"
  out[#out + 1] = "set grid"
  local plots = {}
  for k, s in ipairs(spec.series) do
    local rows = {}
    for i = 1, #s.x do
      local y = s.y[i]
      if y == y and s.x[i] == s.x[i] and (not spec.logy or y > 0) and (not spec.logx or s.x[i] > 0) then
        rows[#rows + 1] = string.format("%.10g %.10g %.10g", s.x[i], y, s.err and s.err[i] or 0)
      end
    end
    if #rows == 0 then goto next end  -- nothing drawable (say, negative on a log scale)
    out[#out + 1] = string.format("$D%d << EOD", k)
    for _, r in ipairs(rows) do out[#out + 1] = r end
    out[#out + 1] = "EOD"
    local style
    if s.lines then
      style = string.format("with lines lw 2 lc %d", s.color or k)
    elseif s.err then
      style = string.format("with yerrorlines pt %d lc %d", 6 + (k % 6), s.color or k)
    else
      style = string.format("with linespoints pt %d lc %d", 6 + (k % 6), s.color or k)
    end
    local using = s.err and not s.lines and "1:2:3" or "1:2"
    plots[#plots + 1] = string.format("$D%d using %s %s title %s", k, using, style, quote(s.label or ""))
    ::next::
  end
  if #plots == 0 then return nil end
  out[#out + 1] = "plot " .. table.concat(plots, ", \\\n     ")
  return table.concat(out, "\n") .. "\n"
end

local function run_gnuplot(text, what)
  local g = io.popen("gnuplot 2>&1", "w")
  if not g then error("plot: cannot start gnuplot (install Debian's gnuplot-nox)", 0) end
  g:write(text)
  local ok, how, code = g:close()
  if not ok then
    error(string.format("plot: gnuplot failed on %s (%s %s); is gnuplot-nox installed?",
                        what, tostring(how), tostring(code)), 0)
  end
end

-- Writes DIR/NAME.png and DIR/NAME.svg; returns their paths.
function M.figure(dir, spec)
  local nonempty = false
  for _, s in ipairs(spec.series) do
    for i = 1, #s.y do if s.y[i] == s.y[i] then nonempty = true end end
  end
  if not nonempty then return nil, "no data" end
  local png, svg = dir .. "/" .. spec.name .. ".png", dir .. "/" .. spec.name .. ".svg"
  local text = program(spec, "set terminal pngcairo size 1000,700 enhanced font 'DejaVu Sans,12'", png)
  if not text then return nil, "no data that can be drawn" end
  run_gnuplot(text, png)
  run_gnuplot(program(spec, "set terminal svg size 1000,700 enhanced font 'DejaVu Sans,12'", svg), svg)
  return {png, svg}
end

-- Columns of a quantity over points sorted by key; f(p) -> value, error.
local function series(pts, key, f, label)
  local s = {x = {}, y = {}, err = {}, label = label}
  for i, p in ipairs(pts) do
    s.x[i] = p[key]
    s.y[i], s.err[i] = f(p)
  end
  return s
end

local function get(q)
  return function(p) return p[q], p.err[q] end
end

-- a/b with the errors added in quadrature, relative (correlations ignored)
local function ratio(a, b)
  return function(p)
    local r = p[a] / p[b]
    return r, math.abs(r) * math.sqrt((p.err[a] / p[a]) ^ 2 + (p.err[b] / p[b]) ^ 2)
  end
end

local function fmt(v) return string.format("%.4g", v) end

local function close_enough(a, b) return math.abs(a - b) < 1e-9 end

-- The points at the slowest rate, one series per phi, against Q.
local function per_phi(points, f, fits)
  local rate = analysis.values(points, "rate")[1]
  local list = {}
  for k, phi in ipairs(analysis.values(points, "phi")) do
    local pts = analysis.select(points, {phi = phi, rate = rate}, "Q")
    local s = series(pts, "Q", f, "φ = " .. fmt(phi))
    s.color = k
    list[#list + 1] = s
    for _, fit in ipairs(fits or {}) do
      if not fit.failed and close_enough(fit.phi, phi) then
        local line = {x = {}, y = {}, lines = true, color = k, label = "fit"}
        local q1, q2 = pts[1].Q, pts[#pts].Q
        for i = 0, 60 do
          local Q = q1 * (q2 / q1) ^ (i / 60)
          line.x[#line.x + 1], line.y[#line.y + 1] = Q, bagnold.fit_eval("crossover", fit.p, Q)
        end
        list[#list + 1] = line
      end
    end
  end
  return list, rate
end


local parts = {{"el", "elastic"}, {"dis", "dissipative"}, {"kin", "kinetic"}}

-- The figures, in order: name, and a function(points, runs, store) -> spec(s) or nil, why.
M.figures = {}
local function add(name, make) M.figures[#M.figures + 1] = {name = name, make = make} end

for _, stress in ipairs{{"p", "Bp", "B_p"}, {"sigma", "Bs", "B_σ"}} do
  for _, part in ipairs(parts) do
    local q = stress[2] .. "_" .. part[1]
    add(q .. "_Q", function(points)
      if #analysis.values(points, "Q") < 2 then return nil, "needs at least 2 values of Q" end
      local fits = (part[1] ~= "dis") and analysis.crossover(points, q) or nil
      local s, rate = per_phi(points, get(q), fits)
      return {title = string.format("%s part of %s (rate %g)", part[2], stress[3], rate),
              xlabel = "Q", ylabel = stress[3] .. "^{" .. part[1] .. "}", logx = true, logy = true,
              series = s}
    end)
  end
end

add("kinetic_fraction_Q", function(points)
  if #analysis.values(points, "Q") < 2 then return nil, "needs at least 2 values of Q" end
  local s1 = per_phi(points, ratio("Bp_kin", "Bp"))
  for _, s in ipairs(s1) do s.label = "p: " .. s.label end
  local s2 = per_phi(points, ratio("Bs_kin", "Bs"))
  for _, s in ipairs(s2) do s.label = "σ: " .. s.label; s1[#s1 + 1] = s end
  return {title = "kinetic fractions", xlabel = "Q", ylabel = "B^{kin}/B", logx = true,
          series = s1}
end)

add("qstar_phi", function(points)
  local fits = analysis.crossover(points, "Bp_el")
  local good = {}
  for _, f in ipairs(fits) do if not f.failed then good[#good + 1] = f end end
  if #good < 4 then return nil, "needs crossover fits at 4 or more phi (has " .. #good .. ")" end
  local s = {x = {}, y = {}, err = {}, label = "Q^*(φ) from B_p^{el}"}
  local q = {x = {}, y = {}, err = {}, label = "q(φ)"}
  for i, f in ipairs(good) do
    s.x[i], s.y[i], s.err[i] = f.phi, math.abs(f.p.Qstar), f.err.Qstar
    q.x[i], q.y[i], q.err[i] = f.phi, f.p.q, f.err.q
  end
  local list = {s}
  local ok, fit = pcall(analysis.qstar, good)
  if ok then
    local line = {x = {}, y = {}, lines = true, label = "Q_0 + c(φ_J - φ)^{-x}"}
    for i = 0, 40 do
      local phi = s.x[1] + (s.x[#s.x] - s.x[1]) * i / 40
      line.x[#line.x + 1], line.y[#line.y + 1] = phi, bagnold.fit_eval("qstar", fit.p, phi)
    end
    list[2] = line
  end
  return {{name = "qstar_phi", title = "crossover Q^*", xlabel = "φ", ylabel = "Q^*",
           logy = true, series = list},
          {name = "q_phi", title = "large-Q exponent q", xlabel = "φ", ylabel = "q",
           series = {q}}}
end)

local function per_Q(points, key, f)
  local rate = analysis.values(points, "rate")[1]
  local list = {}
  for k, Q in ipairs(analysis.values(points, "Q")) do
    local pts = analysis.select(points, {Q = Q, rate = rate}, key)
    local s = series(pts, key, f, "Q = " .. fmt(Q))
    s.color = k
    list[#list + 1] = s
  end
  return list, rate
end

add("B_phi", function(points)
  if #analysis.values(points, "phi") < 2 then return nil, "needs at least 2 values of phi" end
  local s = per_Q(points, "phi", get("Bp"))
  local gap = {}
  for _, q in ipairs{{"Bp", "B_p"}, {"Bs", "B_σ"}} do
    for _, x in ipairs((per_Q(points, "phi", get(q[1])))) do
      local g = {x = {}, y = x.y, err = x.err, label = q[2] .. ", " .. x.label, color = x.color}
      for i, phi in ipairs(x.x) do g.x[i] = analysis.phiJ - phi end
      gap[#gap + 1] = g
    end
  end
  return {{name = "B_phi", title = "pressure Bagnold coefficient", xlabel = "φ", ylabel = "B_p",
           logy = true, series = s},
          {name = "Bs_phi", title = "shear Bagnold coefficient", xlabel = "φ", ylabel = "B_σ",
           logy = true, series = (per_Q(points, "phi", get("Bs")))},
          {name = "B_gap", title = "Bagnold coefficients against the distance to jamming",
           xlabel = "φ_J - φ  (φ_J = " .. analysis.phiJ .. ")", ylabel = "B", logx = true,
           logy = true, series = gap}}
end)

add("mu_phi", function(points)
  if #analysis.values(points, "phi") < 2 then return nil, "needs at least 2 values of phi" end
  return {title = "macroscopic friction", xlabel = "φ", ylabel = "μ = σ/p",
          series = (per_Q(points, "phi", get("mu")))}
end)

add("phi_I", function(points)
  local list = {}
  for k, Q in ipairs(analysis.values(points, "Q")) do
    local pts = analysis.select(points, {Q = Q}, "I")
    local s = series(pts, "I", function(p) return p.phi, 0 end, "Q = " .. fmt(Q))
    s.err, s.color = nil, k
    list[#list + 1] = s
  end
  if #points < 3 then return nil, "needs at least 3 points" end
  local mu = {}
  for k, Q in ipairs(analysis.values(points, "Q")) do
    local pts = analysis.select(points, {Q = Q}, "I")
    local s = series(pts, "I", get("mu"), "Q = " .. fmt(Q))
    s.color = k
    mu[#mu + 1] = s
    local ok, fit = pcall(analysis.constitutive, points, {Q = Q})
    if ok and #pts >= 4 then
      local line = {x = {}, y = {}, lines = true, color = k, label = "μ_J + c I^b"}
      for i = 0, 40 do
        local I = pts[1].I * (pts[#pts].I / pts[1].I) ^ (i / 40)
        line.x[#line.x + 1], line.y[#line.y + 1] = I, bagnold.fit_eval("mu_of_I", fit.mu.p, I)
      end
      mu[#mu + 1] = line
    end
  end
  local gap = {}
  for k, Q in ipairs(analysis.values(points, "Q")) do
    local pts = analysis.select(points, {Q = Q}, "I")
    local s = series(pts, "I", function(p) return analysis.phiJ - p.phi, 0 end, "Q = " .. fmt(Q))
    s.err, s.color = nil, k
    gap[#gap + 1] = s
    local ok, fit = pcall(analysis.constitutive, points, {Q = Q, phiJ = analysis.phiJ})
    if ok and #pts >= 4 then
      local line = {x = {}, y = {}, lines = true, color = k, label = "c_φ I^a"}
      for i = 0, 40 do
        local I = pts[1].I * (pts[#pts].I / pts[1].I) ^ (i / 40)
        line.x[#line.x + 1] = I
        line.y[#line.y + 1] = analysis.phiJ - bagnold.fit_eval("phi_of_I", fit.phi.p, I)
      end
      gap[#gap + 1] = line
    end
  end
  return {{name = "phi_I", title = "packing against inertial number", xlabel = "I",
           ylabel = "φ", logx = true, series = list},
          {name = "phiJ_I", title = "distance to jamming against inertial number",
           xlabel = "I", ylabel = "φ_J - φ  (φ_J = " .. analysis.phiJ .. ")", logx = true,
           logy = true, series = gap},
          {name = "mu_I", title = "friction against inertial number", xlabel = "I",
           ylabel = "μ", logx = true, series = mu}}
end)

add("theta_Q", function(points, runs)
  local by = {}
  local order = {}
  local phi = analysis.values(points, "phi")[1]
  local rate = analysis.values(points, "rate")[1]
  for _, r in ipairs(runs) do
    local m = r.measurement or r
    if math.abs(r.phi - phi) < 1e-9 and math.abs(r.rate - rate) < 1e-12 * rate + 1e-300
       and m.theta then
      if not by[r.Q] then by[r.Q] = {n = 0, sum = {}, edges = m.theta.edges}; order[#order + 1] = r.Q end
      local b = by[r.Q]
      b.n = b.n + 1
      for i, d in ipairs(m.theta.density) do b.sum[i] = (b.sum[i] or 0) + d end
    end
  end
  if #order == 0 then return nil, "no run holds an angle histogram" end
  table.sort(order)
  local list = {}
  for k, Q in ipairs(order) do
    local b = by[Q]
    local s = {x = {}, y = {}, label = "Q = " .. fmt(Q), color = k}
    for i, v in ipairs(b.sum) do
      s.x[i] = 0.5 * (b.edges[i] + b.edges[i + 1])
      s.y[i] = v / b.n
    end
    list[#list + 1] = s
  end
  return {title = string.format("collision angles (φ = %s)", fmt(phi)), xlabel = "θ (degrees)",
          ylabel = "P(θ) (per degree)", xrange = {-90, 270}, series = list}
end)

add("collisions_Q", function(points)
  if #analysis.values(points, "Q") < 2 then return nil, "needs at least 2 values of Q" end
  local nu = per_phi(points, function(p) return p.nu_coll / p.rate, p.err.nu_coll / p.rate end)
  return {{name = "tau_dur_Q", title = "contact duration", xlabel = "Q", ylabel = "τ_{dur}/τ_e",
           logx = true, logy = true, series = (per_phi(points, get("tau_dur")))},
          {name = "nu_coll_Q", title = "collision rate", xlabel = "Q",
           ylabel = "ν_{coll} / strain rate", logx = true, logy = true, series = nu}}
end)

add("Z_Q", function(points)
  if #analysis.values(points, "Q") < 2 then return nil, "needs at least 2 values of Q" end
  local z = per_phi(points, get("Z"))
  for _, s in ipairs(z) do s.label = "⟨Z⟩, " .. s.label end
  local two = per_phi(points, function(p)
    local v = 2 * p.tau_dur * p.nu_coll
    return v, v * math.sqrt((p.err.tau_dur / p.tau_dur) ^ 2 + (p.err.nu_coll / p.nu_coll) ^ 2)
  end)
  for _, s in ipairs(two) do s.label = "2τ_{dur}ν_{coll}, " .. s.label; z[#z + 1] = s end
  return {title = "contacts: ⟨Z⟩ and 2 τ_{dur} ν_{coll}", xlabel = "Q", ylabel = "Z",
          logx = true, series = z}
end)

add("Z_rate", function(points)
  if #analysis.values(points, "rate") < 2 then return nil, "needs at least 2 strain rates" end
  local list = {}
  for k, phi in ipairs(analysis.values(points, "phi")) do
    for m, Q in ipairs(analysis.values(points, "Q")) do
      local s = series(analysis.select(points, {phi = phi, Q = Q}, "rate"), "rate", get("Z"),
                       "φ = " .. fmt(phi) .. ", Q = " .. fmt(Q))
      s.color = (k - 1) * 8 + m
      list[#list + 1] = s
    end
  end
  return {title = "contact number against strain rate", xlabel = "strain rate", ylabel = "⟨Z⟩",
          logx = true, series = list}
end)

add("anisotropy_Q", function(points)
  if #analysis.values(points, "Q") < 2 then return nil, "needs at least 2 values of Q" end
  local s = per_phi(points, ratio("dp", "Bp"))
  for _, x in ipairs(s) do x.label = "δp/p, " .. x.label end
  local t = per_phi(points, function(p)
    local v = (p.sigma_dev - p.Bs) / p.Bs
    return v, math.abs(p.sigma_dev / p.Bs) * math.sqrt((p.err.sigma_dev / p.sigma_dev) ^ 2
                                                        + (p.err.Bs / p.Bs) ^ 2)
  end)
  for _, x in ipairs(t) do x.label = "(σ_{dev} - σ)/σ, " .. x.label; s[#s + 1] = x end
  return {title = "normal-stress anisotropy", xlabel = "Q", ylabel = "ratio", logx = true,
          series = s}
end)

add("configuration", function(points, runs, store, dir)
  if not store then return nil, "needs a results directory" end
  local best
  for _, r in ipairs(runs) do
    if not best or r.phi > best.phi or (r.phi == best.phi and r.rate < best.rate) then best = r end
  end
  if not best then return nil, "no runs" end
  local sys <close> = store:state(best.name)
  sys:picture(dir .. "/configuration.png")
  sys:picture(dir .. "/configuration.svg", {size = 600})
  return "drawn"
end)

-- Draws every figure (or those in o.only) of a store or results directory
-- into o.out; returns the files written and the notes of those skipped.
function M.all(store, o)
  o = o or {}
  if type(store) == "string" then store = bagnold.open(store) end
  local out = o.out or (store.dir .. "/figures")
  assert(os.execute("mkdir -p '" .. out:gsub("'", "'\\''") .. "'"),
         "plot: cannot create " .. out)
  local runs = store:runs()
  if #runs == 0 then error("plot: " .. store.dir .. " holds no finished runs", 0) end
  local points = protocol.points(runs)
  local wanted = nil
  if o.only and #o.only > 0 then
    wanted = {}
    for _, n in ipairs(o.only) do wanted[n] = true end
  end
  local files, notes = {}, {}
  for _, fig in ipairs(M.figures) do
    if not wanted or wanted[fig.name] then
      local specs, why = fig.make(points, runs, store, out)
      if specs == "drawn" then
        files[#files + 1] = out .. "/" .. fig.name .. ".png"
        files[#files + 1] = out .. "/" .. fig.name .. ".svg"
      elseif not specs then
        notes[#notes + 1] = fig.name .. ": skipped, " .. why
      else
        if specs.series then specs = {specs} end
        for _, spec in ipairs(specs) do
          spec.name = spec.name or fig.name
          local written, why2 = M.figure(out, spec)
          if written then
            for _, f in ipairs(written) do files[#files + 1] = f end
          else
            notes[#notes + 1] = spec.name .. ": skipped, " .. why2
          end
        end
      end
    end
  end
  if wanted then
    for n in pairs(wanted) do
      local known = false
      for _, fig in ipairs(M.figures) do if fig.name == n then known = true end end
      if not known then
        local names = {}
        for _, fig in ipairs(M.figures) do names[#names + 1] = fig.name end
        error("plot: unknown figure '" .. n .. "' (known: " .. table.concat(names, ", ") .. ")", 0)
      end
    end
  end
  return files, notes
end

-- bagnold plot RESULTS [FIGURE ...] [-o DIR]
function M.main(...)
  local args = {...}
  local dir, out, only = nil, nil, {}
  local i = 1
  while i <= #args do
    local a = args[i]
    if a == "-o" then
      out = args[i + 1]
      if not out then error("plot: -o needs a directory", 0) end
      i = i + 1
    elseif not dir then
      dir = a
    else
      only[#only + 1] = a
    end
    i = i + 1
  end
  if not dir then error("usage: bagnold plot RESULTS [FIGURE ...] [-o DIR]", 0) end
  local files, notes = M.all(dir, {out = out, only = only})
  for _, n in ipairs(notes) do io.stderr:write("note: ", n, "\n") end
  io.write(string.format("%d files written to %s\n", #files, out or (dir .. "/figures")))
  return files
end

return M
