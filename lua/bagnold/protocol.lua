-- bagnold.protocol: the paper's protocols, built from bagnold's primitives.
--
--   ladder{system = sys, rates = {...}, strain = s | function(rate, Q), measure = {...}}
--     a strain-rate ladder: each rate starts from the previous rate's final
--     state (sys.rate = r keeps the strain offset continuous and rescales
--     the velocities by Bagnold scaling); returns the measurement per rate.
--
--   sweep{N = ..., phi = {...}, Q = {...}, rates = {...}, runs = 5, strain = ...,
--         seed = 1, measure = {...}, on_run = function(record) end}
--     the grid: for every (phi, Q) `runs` independent chains, each a ladder
--     down `rates` from its own random start. Returns one point per
--     (phi, Q, rate) with the runs combined (bagnold.combine), and the runs.
--
-- A chain depends only on its own parameters and seed, never on another
-- chain: sweep.chains() lists them, run_chain() runs one, so chains can be
-- farmed out to other processes or machines without changing scripts.
local bagnold = require "bagnold"

local M = {}

local function check_keys(who, t, known)
  if type(t) ~= "table" then
    error(who .. ": expected an options table, got " .. type(t), 3)
  end
  for k in pairs(t) do
    if not known[k] then
      local names = {}
      for n in pairs(known) do names[#names + 1] = n end
      table.sort(names)
      error(string.format("%s: unknown option '%s' (known: %s)", who, tostring(k),
                          table.concat(names, ", ")), 3)
    end
  end
end

local function list_of_numbers(who, name, v)
  if type(v) == "number" then return {v} end
  if type(v) ~= "table" or #v == 0 then
    error(string.format("%s: '%s' must be a number or a non-empty list of numbers", who, name), 3)
  end
  for i, x in ipairs(v) do
    if type(x) ~= "number" then
      error(string.format("%s: %s[%d] must be a number, got %s", who, name, i, type(x)), 3)
    end
  end
  return v
end

-- The strain to run at one point: a number, or a function of the point.
local function strain_of(who, strain, phi, Q, rate)
  local s = strain
  if type(strain) == "function" then s = strain(rate, Q, phi) end
  if type(s) ~= "number" or not (s > 0) then
    error(string.format("%s: strain for phi = %g, Q = %g, rate = %g must be a number > 0, got %s",
                        who, phi, Q, rate, tostring(s)), 3)
  end
  return s
end

local ladder_keys = {system = true, rates = true, strain = true, measure = true, on_rate = true}
local measure_keys = {every = true, discard = true}

function M.ladder(o)
  local who = "ladder"
  check_keys(who, o, ladder_keys)
  local sys = o.system
  if not sys then error("ladder: option 'system' is required", 2) end
  local rates = list_of_numbers(who, "rates", o.rates)
  if o.strain == nil then error("ladder: option 'strain' is required", 2) end
  local mo = o.measure or {}
  check_keys("ladder measure", mo, measure_keys)
  local results = {}
  for k, rate in ipairs(rates) do
    sys.rate = rate
    local strain = strain_of(who, o.strain, sys.phi, sys.Q, rate)
    local every = mo.every
    if type(every) == "function" then every = every(rate, sys.Q, sys.phi) end
    local m = sys:measure{strain = strain, every = every, discard = mo.discard}
    results[k] = m
    if o.on_rate then o.on_rate(m, sys) end
  end
  return results
end

local sweep_keys = {N = true, phi = true, Q = true, rates = true, runs = true, strain = true,
                    seed = true, measure = true, on_run = true, ratio = true, alpha = true,
                    dt = true}

-- The independent chains of a sweep, in a fixed order; each has its seed.
function M.chains(o)
  local who = "sweep"
  check_keys(who, o, sweep_keys)
  if type(o.N) ~= "number" then error("sweep: option 'N' is required (a number)", 3) end
  local phis = list_of_numbers(who, "phi", o.phi)
  local Qs = list_of_numbers(who, "Q", o.Q or 1)
  local rates = list_of_numbers(who, "rates", o.rates)
  local runs = o.runs or 1
  if math.type(runs) ~= "integer" or runs < 1 then
    error("sweep: runs must be a whole number >= 1", 3)
  end
  if o.strain == nil then error("sweep: option 'strain' is required", 3) end
  local seed = o.seed or 1
  local chains = {}
  for _, phi in ipairs(phis) do
    for _, Q in ipairs(Qs) do
      for run = 1, runs do
        local index = #chains + 1
        chains[index] = {phi = phi, Q = Q, run = run, index = index,
                         seed = seed * 1048576 + index}
      end
    end
  end
  return chains, rates
end

-- Runs one chain: a random start at the first rate, then the ladder.
-- Returns one record per rate: the parameters and the measurement.
function M.run_chain(o, chain, rates)
  local sys <close> = bagnold.system{N = o.N, phi = chain.phi, Q = chain.Q, rate = rates[1],
                                     seed = chain.seed, ratio = o.ratio, alpha = o.alpha,
                                     dt = o.dt}
  local records = {}
  M.ladder{system = sys, rates = rates, measure = o.measure,
           strain = function(rate, Q, phi) return strain_of("sweep", o.strain, phi, Q, rate) end,
           on_rate = function(m)
             local rec = {phi = chain.phi, Q = chain.Q, rate = m.rate, N = o.N,
                          seed = chain.seed, run = chain.run, chain = chain.index,
                          measurement = m}
             records[#records + 1] = rec
             if o.on_run then o.on_run(rec) end
           end}
  return records
end

-- The quantities combined over runs: every number measure returns with an error.
local function combine_runs(records)
  local first = records[1].measurement
  local point = {phi = records[1].phi, Q = records[1].Q, rate = records[1].rate,
                 N = records[1].N, runs = #records, err = {}}
  for name in pairs(first.err) do
    local means, errs = {}, {}
    for i, r in ipairs(records) do
      means[i] = r.measurement[name]
      errs[i] = r.measurement.err[name]
    end
    point[name], point.err[name] = bagnold.combine(means, errs)
  end
  return point
end

function M.sweep(o)
  local chains, rates = M.chains(o)
  local runs = {}
  for _, chain in ipairs(chains) do
    for _, rec in ipairs(M.run_chain(o, chain, rates)) do runs[#runs + 1] = rec end
  end
  -- group by (phi, Q, rate), in the order of the grid
  local points, by_key = {}, {}
  for _, r in ipairs(runs) do
    local key = string.format("%.17g|%.17g|%.17g", r.phi, r.Q, r.rate)
    if not by_key[key] then
      by_key[key] = {}
      points[#points + 1] = by_key[key]
    end
    table.insert(by_key[key], r)
  end
  for i, group in ipairs(points) do points[i] = combine_runs(group) end
  return {points = points, runs = runs}
end

return M
