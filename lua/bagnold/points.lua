-- bagnold.points: runs combined into points, the one layer that
-- bagnold.protocol (a sweep's points), bagnold.table (summary.csv) and the
-- figures all read a results directory through.
--
--   of(runs)             the runs (a store's records, e.g. bagnold.open(dir):runs(), or a
--                        sweep's) grouped by (phi or pressure, Q, rate, dt, tag, model, N,
--                        alpha, ratio) in order of appearance and combined (bagnold.combine):
--                        a point has every quantity and its error (err), and limit on the
--                        rungs of a hard-core ladder. protocol.points is this function.
--                        The rule that selects a point's runs, the one rule of
--                        summary.csv, bagnold table, bagnold plot and the account: where
--                        two or more of its runs are steady, the point stands on those,
--                        its other runs left out (left_out counts them); with fewer it
--                        keeps every run, and its steady (the fraction of its runs that
--                        are) says it is not steady.
--                        A point's error: the larger of its runs' scatter (the standard
--                        error of their mean) and their errors propagated, sqrt(sum
--                        e^2) / n; where a run's error is unknown (NaN), the scatter
--                        alone; with one run, that run's. chi2[q] is the chi^2/dof of
--                        its runs about their mean with their own errors, and agree
--                        false where that of B_p, B_sigma or mu lies beyond the 99%
--                        interval of chi^2(n - 1)/(n - 1) (chi2_99).
--   chi2_99(k)           the 99% interval (lo, hi) of chi^2(k)/k (Wilson and Hilferty's cube,
--                        within 0.5% of the exact for k >= 10, 2% at k = 2)
--   combine(records)     one point from the records of its runs
--   kept(records)        the runs of one point that it stands on, by the rule above
--   model_of(o)          the model of a sweep or record, as run names and points say it:
--                        "" for the paper's (CD_n, inertial), "CDt", "RD0", "RD0_overdamped",
--                        with friction "mu0.5" ("CDt_mu0.5", "mu0.5_kt0.5" for kt other than 1/3),
--                        a model parameter newer than names with its value ("body_force0.01"),
--                        and a size mixture's label last ("CDt_mu0.5_flat0.2", mixture_label)
--   friction_of(o)       mu and kt of a sweep's friction = {mu, kt} or a record's
--                        friction_mu, friction_stiffness; nil for none (mu = 0)
--   model_keys           the options of a sweep's model: every model parameter's but the
--                        step's (bagnold.parameter: friction for friction_mu and _stiffness) and
--                        the size mixture's; a sweep sets the point's (N, phi, Q, rate,
--                        seed, pressure) and the step itself
--   model_options(o, t)  those of o, as given, copied into t (and returned)
--   mark_limits(points)  marks the rungs of hard-core ladders (limit, below)
--   z(a, b, q)           q's difference between two points over their combined error
--   with_error(fmt, x, e) x in format fmt with "± e" (%.2g), or "(error unknown)" where e
--                        is NaN (a window too short for its error, stats.h)
--   agree_rule(agree), holds(a, b, agree)
--                        the hard-core ladder's rule, as protocol.hardcore applies it and
--                        a run's record keeps it (agree = "Bp=2,Bs=2")
local bagnold = require "bagnold"

local M = {}

local default_kt = bagnold.parameter.friction_stiffness.default
-- what it reads of a measurement that some have only: a chain's tag and
-- rule of agreement, a hard-core ladder's mark (M.mark_limits)
bagnold.record_fields{"tag", "agree", "limit"}

M.model_keys = {"sizes", "fractions", "polydispersity"}  -- the size mixture's
for _, name in ipairs(bagnold.parameters) do
  local row, seen = bagnold.parameter[name], false
  local option = row.option:match("^[^.]+")  -- friction, of friction.mu
  for _, k in ipairs(M.model_keys) do seen = seen or k == option end
  if row.model and name ~= "dt" and not seen then M.model_keys[#M.model_keys + 1] = option end
end

function M.model_options(o, t)
  for _, k in ipairs(M.model_keys) do t[k] = o[k] end
  return t
end

-- A sweep's or record's friction: mu and kt, or nil for none (mu = 0).
function M.friction_of(o)
  local f = rawget(o, "friction")  -- a measurement has no such field (nor may it be asked)
  f = type(f) == "table" and f or {}
  local mu, kt = f.mu or o.friction_mu, f.stiffness or f.kt or o.friction_stiffness
  if not mu or mu == 0 then return nil end
  return mu, kt or default_kt
end

-- The model beyond the paper's that a sweep or record asks for, as a
-- part of run names and point keys: "" for the paper's (CD_n, inertial,
-- frictionless, bidisperse), else the law and, if overdamped, the dynamics
-- ("RD0", "RD0_overdamped"), the friction ("mu0.5") and the mixture ("flat0.2").
-- The model parameters that names said before the table of parameters
-- (above), that points group by (alpha, ratio, dt), or that names leave
-- out on purpose (skin, numerics; pressure_time, a barostat's time). Any
-- other, newer, is labelled with its value where it is not its default.
local in_names = {dissipation = true, dynamics = true, friction_mu = true, friction_stiffness = true,
                  ratio = true, alpha = true, dt = true, skin = true, pressure_time = true}

-- The newer model parameters (cohesion): those that model_of labels, in
-- the table's order. A point carries each (combine), and a table has its
-- column where some row has it (table.lua). The table is fixed: listed once.
local newer_keys = {}
for _, name in ipairs(bagnold.parameters) do
  if bagnold.parameter[name].model and not in_names[name] then newer_keys[#newer_keys + 1] = name end
end
function M.newer_model_keys() return newer_keys end

function M.model_of(o)
  local law = (o.dissipation or "CDn"):gsub("_", "")
  local dynamics = o.dynamics or "inertial"
  local model = ""
  if law ~= "CDn" or dynamics ~= "inertial" then
    model = law .. (dynamics == "inertial" and "" or "_" .. dynamics)
  end
  local mu, kt = M.friction_of(o)
  if mu then  -- frictionless models are named as they were
    local part = string.format("mu%.6g", mu) .. (kt ~= default_kt and string.format("_kt%.6g", kt) or "")
    model = model == "" and part or model .. "_" .. part
  end
  for _, name in ipairs(M.newer_model_keys()) do  -- a newer model parameter: "name0.5"
    local row = bagnold.parameter[name]
    local group, field = row.option:match("^([^.]+)%.(.+)$")  -- a field of a table option
    local v = group and type(rawget(o, group)) == "table" and o[group][field] or o[name]
    if v ~= nil and v ~= row.default then
      local part = name .. (type(v) == "number" and string.format("%.6g", v) or tostring(v))
      model = model == "" and part or model .. "_" .. part
    end
  end
  local sizes = M.mixture_label(o.mixture)
  if sizes ~= "" then model = model == "" and sizes or model .. "_" .. sizes end
  return model
end

-- A size mixture's text (bagnold.check_system's model.mixture, a run's
-- mixture: "1:0.5,1.4:0.5", "flat:0.2") as a part of run names, which
-- stay plain, short file names: "1x0.5+1.4x0.5", "flat0.2", each number in
-- 6 digits as phi and Q are (a resumed run's exact mixture is compared,
-- check_finished); "" for none (the paper's bidisperse ratio rule).
function M.mixture_label(text)
  if not text or text == "" then return "" end
  local short = text:gsub("[^:,]+", function(x)
    return tonumber(x) and string.format("%.6g", tonumber(x)) or x
  end)
  if short:find("^%a") then return (short:gsub(":", "")) end
  return (short:gsub(":", "x"):gsub(",", "+"))
end

function M.with_error(fmt, x, e)
  if e ~= e then return string.format(fmt .. " (error unknown)", x) end
  return string.format(fmt .. " ± %.2g", x, e)
end

function M.chi2_99(k)
  local function q(z)
    local c = 2 / (9 * k)
    return (1 - c + z * math.sqrt(c)) ^ 3
  end
  return q(-2.5758), q(2.5758)  -- the normal's quantiles at 0.005 and 0.995
end

-- chi^2/dof of values about their mean, each with its error; NaN with
-- fewer than two, or where an error is unknown or 0.
function M.chi2_dof(values, errors)
  local n, mean, sum = #values, 0, 0
  if n < 2 then return 0 / 0 end
  for _, v in ipairs(values) do mean = mean + v / n end
  for i, v in ipairs(values) do
    local e = errors[i]
    if not (e > 0) then return 0 / 0 end
    sum = sum + ((v - mean) / e) ^ 2
  end
  return sum / (n - 1)
end

-- The quantities combined over runs: every number measure returns with an error.
function M.combine(records)
  local first = records[1].measurement
  local r1 = records[1]
  local point = {phi = r1.phi, Q = r1.Q, rate = r1.rate, N = r1.N or first.N, dt = r1.dt,
                 tag = r1.tag, alpha = first.alpha, ratio = first.ratio, mixture = first.mixture,
                 dissipation = first.dissipation or "CD_n", dynamics = first.dynamics or "inertial",
                 dt_rule = r1.dt_rule or first.dt_rule, model = r1.model, runs = #records,
                 agree = r1.agree, err = {}, chi2 = {}}
  point.friction_mu, point.friction_stiffness = M.friction_of(first)
  for _, name in ipairs(M.newer_model_keys()) do point[name] = first[name] end
  for name in pairs(first.err) do
    local means, errs = {}, {}
    for i, r in ipairs(records) do
      local v = r.measurement[name]
      -- a run's flag (steady, target_met: a boolean, nil where unknown)
      -- counts 1 or 0, so that the point's is the fraction of its runs
      if type(v) == "boolean" then v = v and 1 or 0 elseif v == nil then v = 0 / 0 end
      means[i] = v
      errs[i] = r.measurement.err[name]
    end
    point[name], point.err[name] = bagnold.combine(means, errs)
    point.chi2[name] = M.chi2_dof(means, errs)
  end
  point.runs_agree = true
  for _, q in ipairs{"Bp", "Bs", "mu"} do
    local c = point.chi2[q]
    if c and c == c and c > select(2, M.chi2_99(#records - 1)) then point.runs_agree = false end
  end
  if #records < 2 then point.runs_agree = nil end
  point.chi2_Bp, point.chi2_Bs, point.chi2_mu = point.chi2.Bp, point.chi2.Bs, point.chi2.mu
  -- at constant volume phi is the parameter (runs from before phi was
  -- measured have none); at constant pressure it is the measured mean
  point.pressure = r1.pressure or first.pressure
  point.kind, point.amplitude, point.period, point.cycles = first.kind, first.amplitude,
                                                            first.period, first.cycles
  if not point.pressure then point.phi, point.err.phi = r1.phi, 0 end
  return point
end

-- The runs a point stands on, of the records of its runs (each with its
-- measurement): the steady ones where two or more are, else every one.
function M.kept(group)
  local steady, kept = 0, {}
  for _, r in ipairs(group) do steady = steady + (r.measurement.steady == true and 1 or 0) end
  for _, r in ipairs(group) do
    if steady < 2 or r.measurement.steady ~= false then kept[#kept + 1] = r end
  end
  return kept
end

-- Records (each with phi or pressure, Q, rate and a measurement, or a
-- store's records themselves) grouped by (phi or pressure, Q, rate, dt,
-- tag, model, N, alpha, ratio, mixture) in order of appearance, combined.
function M.of(runs)
  local points, by_key = {}, {}
  for _, r in ipairs(runs) do
    if not r.measurement then
      r = {phi = r.phi, pressure = r.pressure, Q = r.Q, rate = r.rate, N = r.N, dt = r.dt,
           tag = r.tag, agree = r.agree, measurement = r}
    end
    local dt = r.dt or r.measurement.dt
    r.dt = dt
    r.model = M.model_of(r.measurement)
    local state = r.pressure and string.format("P%.17g", r.pressure)
                  or string.format("%.17g", r.phi)
    local m = r.measurement  -- never two models in one point: their every parameter
    local key = string.format("%s|%.17g|%.17g|%.17g|%s|%s|%s|%.17g|%.17g|%s", state, r.Q, r.rate,
                              dt or 0, r.tag or "", r.model, r.N or m.N, m.alpha or 2,
                              m.ratio or 1.4, m.mixture or "")
    if m.kind == "oscillate" then  -- each drive its own point (bagnold.oscillatory)
      key = key .. string.format("|%.17g|%.17g|%d", m.amplitude, m.period, m.cycles)
    end
    if not by_key[key] then
      by_key[key] = {}
      points[#points + 1] = by_key[key]
    end
    table.insert(by_key[key], r)
  end
  for i, group in ipairs(points) do
    local kept = M.kept(group)
    points[i] = M.combine(kept)
    points[i].left_out = #group - #kept
  end
  M.mark_limits(points)
  return points
end

-- The hard-core ladder's rule (issue 25 §3). Two rungs agree in q when
-- |q_k - q_(k-1)| <= bound * sqrt(err_k^2 + err_(k-1)^2); the limit holds
-- at the first rung k >= 2 that agrees with the rung above in every named
-- quantity and whose runs are all steady. The rule is written into each
-- run's record (agree = "Bp=2,Bs=2"), so that the limit can be read off a
-- results directory by anyone (points, bagnold table), sharded or resumed.
function M.agree_rule(agree)
  local names = {}
  for q in pairs(agree) do names[#names + 1] = q end
  table.sort(names)
  local parts = {}
  for _, q in ipairs(names) do parts[#parts + 1] = string.format("%s=%.17g", q, agree[q]) end
  return table.concat(parts, ",")
end

local function parse_rule(rule)
  local agree = {}
  for q, bound in rule:gmatch("([%w_]+)=([^,]+)") do agree[q] = tonumber(bound) end
  return agree
end

-- The z of q between two points (rungs): their difference over the
-- combined error.
function M.z(a, b, q)
  return (a[q] - b[q]) / math.sqrt(a.err[q] ^ 2 + b.err[q] ^ 2)
end

-- Whether point b (a rung) holds the limit against a, the rung above.
function M.holds(a, b, agree)
  if b.steady ~= 1 then return false end
  for q, bound in pairs(agree) do
    if not (math.abs(M.z(b, a, q)) <= bound) then return false end
  end
  return true
end

-- Marks the points of hard-core ladders (those whose runs carry a rule):
-- limit = "limit" at the rung where the limit held, "not reached" at the
-- last rung of a ladder where it held nowhere, "" elsewhere on the ladder.
function M.mark_limits(points)
  local ladders, order = {}, {}
  for _, p in ipairs(points) do
    if p.agree then
      local key = string.format("%s|%.17g|%.17g|%s|%s|%s|%s", p.pressure or "", p.phi or 0, p.Q,
                                p.N or "", p.tag or "", p.model or "", p.agree)
      if not ladders[key] then ladders[key], order[#order + 1] = {}, key end
      table.insert(ladders[key], p)
    end
  end
  for _, key in ipairs(order) do
    local rungs = ladders[key]
    table.sort(rungs, function(a, b) return a.rate > b.rate end)
    local agree, found = parse_rule(rungs[1].agree), nil
    for k = 2, #rungs do
      if not found and M.holds(rungs[k - 1], rungs[k], agree) then found = k end
    end
    for k, p in ipairs(rungs) do
      p.limit = k == found and "limit" or (not found and k == #rungs) and "not reached" or ""
    end
  end
end

-- The runs that oscillated (sys:oscillate, bagnold.oscillatory), and the
-- others: records or what points.of takes.
function M.oscillated(runs)
  local yes, no = {}, {}
  for _, r in ipairs(runs) do
    local kind = r.kind or (r.measurement and r.measurement.kind)
    if kind == "oscillate" then yes[#yes + 1] = r else no[#no + 1] = r end
  end
  return yes, no
end

return M
