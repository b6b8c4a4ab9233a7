-- bagnold.profile — a flow's profile across y, averaged in time with error
-- bars as every quantity of a measurement is: between walls (plane Couette,
-- an inclined plane, a packing at rest under gravity) or in the Lees–Edwards
-- box (a shear band).
--
--   local profile = require "bagnold.profile"
--   local prof = profile.measure(sys, {time = 2000, every = 10, bins = 20})
--   prof.y[k], prof.vx[k], prof.err.vx[k], prof.total_yy[k], prof.mu[k], prof.I[k] ...
--   profile.write(prof, "profile.csv")   -- long format: layer, y, quantity, value, err
--   profile.save(prof, "flow.h5", sys [, name])  -- HDF5: the profile and the system it
--                                           ended in (store.h's profile file; name
--                                           default "profile"), as a run file holds a run
--   profile.read("profile.csv")          -- back, as measure returned it (its means and
--   profile.read("flow.h5" [, name])        errors), from either
--   profile.figure(prof, dir [, name])   -- DIR/NAME.png and .svg (default "profile"): v_x,
--                                           phi, mu and I against y, with their errors
--   bagnold plot profile.csv [-o DIR]    -- the same from the command line
--
-- Each sample is sys:layers{bins, from, to} (its quantities: the layers of
-- llayers.c); each layer's quantity is the mean of its samples, its error
-- the block-averaged one of bagnold.average (NaN where the samples are too
-- few or too correlated to say). From the means, per layer:
--   rate = d vx / dy  (central differences; one-sided at the ends)
--   mu   = sigma / p, its error from the series (sigma - mu p) / <p>
--          (the delta method, the samples' correlations kept)
--   I    = rate / sqrt(p), as bagnold's I (measure.h) is: rate d_s / sqrt(p / m0 d_s^-2)
local bagnold = require "bagnold"

local M = {}

-- A binding's message without the place it gave (this file's line), the
-- caller's being the one to name, and without its own name (binding).
local function unplaced(why, binding)
  local text = tostring(why):gsub("^[^:\n]*:%d+: ", "")
  return binding and text:gsub("^" .. binding .. ": ", "") or text
end

local KEYS = {time = true, every = true, bins = true, from = true, to = true}

-- the quantities of a layers table: every array but y
local function quantities_of(layers)
  local names = {}
  for name, v in pairs(layers) do
    if type(v) == "table" and name ~= "y" then names[#names + 1] = name end
  end
  table.sort(names)
  return names
end

-- over the samples where it is defined: a layer at a free surface, empty
-- at some samples, has a velocity only at the others (NaN at none)
local function mean_and_error(series)
  local a = bagnold.average()
  for _, v in ipairs(series) do
    if v == v then a:add(v) end
  end
  if a:count() == 0 then return 0 / 0, 0 / 0 end
  return a:mean(), a:error()
end

-- rate and its error by differences of the mean vx
local function shear_rate(prof)
  local n, dy = #prof.y, prof.dy
  prof.rate, prof.err.rate = {}, {}
  for k = 1, n do
    local lo, hi = math.max(1, k - 1), math.min(n, k + 1)
    local span = (hi - lo) * dy
    prof.rate[k] = (prof.vx[hi] - prof.vx[lo]) / span
    prof.err.rate[k] = math.sqrt(prof.err.vx[hi] ^ 2 + prof.err.vx[lo] ^ 2) / span
  end
end

function M.measure(sys, o)
  if bagnold.type(sys) ~= "system" then
    error("profile.measure(sys, {time, every, bins, from, to}): sys must be a system, got "
          .. tostring(bagnold.type(sys) or type(sys)), 2)
  end
  if type(o) ~= "table" then
    error("profile.measure: its options must be a table {time, every, bins, from, to}", 2)
  end
  for k in pairs(o) do
    if not KEYS[k] then
      error(string.format("profile.measure: unknown option '%s' (known: bins, every, from, "
                          .. "time, to)", tostring(k)), 2)
    end
  end
  if not (type(o.time) == "number" and o.time > 0 and o.time < math.huge) then
    error("profile.measure: time (the length, in tau_e) must be a number > 0, finite", 2)
  end
  local every = o.every or o.time / 200
  if not (type(every) == "number" and every >= sys.dt) then
    error(string.format("profile.measure: every = %s must be a number of at least the step "
                        .. "dt = %g (each sample follows the whole steps that span it)",
                        tostring(every), sys.dt), 2)
  end
  local n = math.floor(o.time / every + 0.5)
  if not (n >= 1) then
    error(string.format("profile.measure: every = %g gives no sample in time = %g", every,
                        o.time), 2)
  end
  local shape = {bins = o.bins or 10, from = o.from, to = o.to}
  local fits, why = pcall(sys.layers, sys, shape)  -- its shape checked before the system moves
  if not fits then error("profile.measure: " .. unplaced(why), 2) end
  local series, names, first = {}, nil, nil
  for i = 1, n do
    sys:run{time = every}
    local l = sys:layers(shape)
    if not names then
      names, first = quantities_of(l), l
      for _, q in ipairs(names) do
        series[q] = {}
        for k = 1, #l.y do series[q][k] = {} end
      end
    end
    for _, q in ipairs(names) do
      for k = 1, #l.y do series[q][k][i] = l[q][k] end
    end
  end
  local prof = {y = first.y, dy = first.dy, samples = n, every = every, err = {}}
  for _, q in ipairs(names) do
    prof[q], prof.err[q] = {}, {}
    for k = 1, #first.y do prof[q][k], prof.err[q][k] = mean_and_error(series[q][k]) end
  end
  prof.mu, prof.err.mu, prof.I, prof.err.I = {}, {}, {}, {}
  shear_rate(prof)
  for k = 1, #first.y do
    local p, sigma = prof.p[k], prof.sigma[k]
    local mu = sigma / p
    local z = {}
    for i = 1, n do z[i] = (series.sigma[k][i] - mu * series.p[k][i]) / p end
    local _, e = mean_and_error(z)
    prof.mu[k], prof.err.mu[k] = mu, e
    prof.I[k] = math.abs(prof.rate[k]) / math.sqrt(p)
    prof.err.I[k] = prof.I[k] * math.sqrt((prof.err.rate[k] / prof.rate[k]) ^ 2
                                          + (0.5 * prof.err.p[k] / p) ^ 2)
  end
  names[#names + 1], names[#names + 2], names[#names + 3] = "rate", "mu", "I"
  table.sort(names)
  prof.quantities = names
  return prof
end

-- The profile as a long-format CSV: one row a layer and quantity.
function M.write(prof, path)
  if type(prof) ~= "table" or type(prof.quantities) ~= "table" or type(prof.y) ~= "table" then
    error("profile.write: the first argument must be a profile (profile.measure's, or "
          .. "profile.read's), not " .. type(prof), 2)
  end
  local f, why = io.open(path .. ".tmp", "w")
  if not f then error("profile.write: cannot write " .. tostring(path) .. " (" .. why .. ")", 2) end
  f:write("layer,y,quantity,value,err\n")
  for k = 1, #prof.y do
    for _, q in ipairs(prof.quantities) do
      f:write(string.format("%d,%.17g,%s,%.17g,%.17g\n", k, prof.y[k], q, prof[q][k],
                            prof.err[q][k]))
    end
  end
  f:close()
  assert(os.rename(path .. ".tmp", path))
end

-- The profile and the system it ended in, into an HDF5 file (store.h's
-- profile file; one of that name already there is refused).
function M.save(prof, path, sys, name)
  if type(prof) ~= "table" or type(prof.quantities) ~= "table" or type(prof.y) ~= "table" then
    error("profile.save: the first argument must be a profile (profile.measure's, or "
          .. "profile.read's), not " .. type(prof), 2)
  end
  local columns = {y = prof.y}
  for _, q in ipairs(prof.quantities) do
    columns[q], columns[q .. "_err"] = prof[q], prof.err[q]
  end
  local ok, why = pcall(bagnold.save_profile, path, name or "profile", sys,
                        {samples = prof.samples, every = prof.every, columns = columns})
  if not ok then error("profile.save: " .. unplaced(why, "save_profile"), 2) end
end

-- A profile file's (M.save's) profile back.
local function read_h5(path, name)
  local ok, t = pcall(bagnold.read_profile, path, name)
  if not ok then error("profile.read: " .. unplaced(t, "read_profile"), 3) end
  local prof = {y = t.columns.y, err = {}, quantities = {}, samples = t.samples, every = t.every}
  if not prof.y then error("profile.read: " .. path .. ": its profile has no column y", 3) end
  for q, v in pairs(t.columns) do
    if q ~= "y" and not q:match("_err$") then
      prof.quantities[#prof.quantities + 1], prof[q] = q, v
      prof.err[q] = t.columns[q .. "_err"]
      if not prof.err[q] then
        error(string.format("profile.read: %s: its profile has %s but no %s_err", path, q, q), 3)
      end
    end
  end
  table.sort(prof.quantities)
  prof.dy = #prof.y > 1 and prof.y[2] - prof.y[1] or nil
  return prof
end

-- A number as %.17g wrote it: nan, -nan, inf and -inf too.
local function number(text)
  if text == "nan" or text == "-nan" then return 0 / 0 end
  if text == "inf" then return math.huge end
  if text == "-inf" then return -math.huge end
  return tonumber(text)
end

-- A profile CSV (M.write's) or file (M.save's, NAME of it) back: y, the
-- quantities' means and errors.
function M.read(path, name)
  if type(path) == "string" and path:match("%.h5$") then return read_h5(path, name) end
  if name ~= nil then
    error("profile.read: " .. tostring(path) .. " is a CSV, which holds one profile: no name", 2)
  end
  local f, why = io.open(path)
  if not f then error("profile.read: " .. tostring(why), 2) end
  local header = f:read("l")
  if header == nil then
    f:close()
    error("profile.read: " .. path .. " is empty, or no file", 2)
  end
  if header ~= "layer,y,quantity,value,err" then
    f:close()
    error(string.format("profile.read: %s is no profile (its header: %s; a profile's: "
                        .. "layer,y,quantity,value,err)", path, tostring(header)), 2)
  end
  local prof, seen, line_no = {y = {}, err = {}, quantities = {}}, {}, 1
  local function bad(why)
    f:close()
    error(string.format("profile.read: %s:%d: %s", path, line_no, why), 3)
  end
  for line in f:lines() do
    line_no = line_no + 1
    if line ~= "" then
      local k, y, q, v, e = line:match("^(%d+),([^,]+),([%w_]+),([^,]+),([^,]+)$")
      k, y, v, e = tonumber(k), number(y), number(v), number(e)
      if not (k and y and v and e) then bad("not a row layer,y,quantity,value,err: " .. line) end
      if prof.y[k] and prof.y[k] ~= y then
        bad(string.format("layer %d at y = %.17g, where an earlier row put it at %.17g", k, y, prof.y[k]))
      end
      if not seen[q] then
        seen[q] = true
        prof.quantities[#prof.quantities + 1], prof[q], prof.err[q] = q, {}, {}
      end
      prof.y[k], prof[q][k], prof.err[q][k] = y, v, e
    end
  end
  -- layers 1 to n, each with every quantity
  local n = 0
  for k in pairs(prof.y) do n = math.max(n, k) end
  if n == 0 then bad("no layers") end
  for k = 1, n do
    if not prof.y[k] then bad(string.format("layer %d is missing (the layers run 1 to %d)", k, n)) end
    for _, q in ipairs(prof.quantities) do
      if prof[q][k] == nil then bad(string.format("layer %d has no %s", k, q)) end
    end
  end
  f:close()
  prof.dy = #prof.y > 1 and prof.y[2] - prof.y[1] or nil
  return prof
end

-- v_x, phi, mu and I against y, four panels, into dir/name.png and .svg.
function M.figure(prof, dir, name)
  if type(prof) ~= "table" or type(prof.y) ~= "table" then
    error("profile.figure: the first argument must be a profile, not " .. type(prof), 2)
  end
  local plot = require "bagnold.plot"
  local panels = {}
  for _, q in ipairs{{"vx", "v_x [d_s/τ_e]"}, {"phi", "φ"}, {"mu", "μ = σ/p"},
                     {"I", "I = (dv_x/dy)/√p"}} do
    local s = {label = "", x = {}, y = {}, err = {}, color = 0}
    for k = 1, #prof.y do
      if prof[q[1]] and prof[q[1]][k] == prof[q[1]][k] then
        s.x[#s.x + 1], s.y[#s.y + 1], s.err[#s.err + 1] = prof.y[k], prof[q[1]][k], prof.err[q[1]][k]
      end
    end
    panels[#panels + 1] = {title = q[2], xlabel = "y [d_s]", ylabel = q[2], series = {s}}
  end
  bagnold.make_dir(dir)
  return plot.figure(dir, {name = name or "profile", title = "the profile across the flow",
                           layout = {2, 2}, panels = panels})
end

-- bagnold plot PROFILE.csv|PROFILE.h5 [NAME] [-o DIR]: its figure (NAME: of
-- a file's profiles, where it holds several), into DIR (default: beside it).
function M.main(path, ...)
  local args, which, dir = {...}, nil, nil
  local k = 1
  while args[k] do
    if args[k] == "-o" and args[k + 1] then dir, k = args[k + 1], k + 2
    elseif not which and args[k] ~= "-o" and path:match("%.h5$") then which, k = args[k], k + 1
    else
      error(path .. " is a profile: only " .. (path:match("%.h5$") and "a profile's NAME and " or "")
            .. "-o DIR may follow, not " .. tostring(args[k]), 0)
    end
  end
  local out = dir or (path:match("^(.*)/[^/]*$") or ".")
  local name = which or path:match("([^/]*)%.[%w]+$")
  local ok, prof = pcall(M.read, path, which)
  if not ok then error(unplaced(prof), 0) end
  local drawn, why = M.figure(prof, out, name)
  if not drawn then error(tostring(why), 0) end
  io.write(string.format("drew %s/%s.png and .svg\n", out, name))
end

return M
