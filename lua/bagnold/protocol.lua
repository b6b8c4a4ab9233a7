-- bagnold.protocol: the paper's protocols, built from bagnold's primitives.
--
--   ladder{system = sys, rates = {...}, strain = s | function(rate, Q), measure = {...}}
--     a strain-rate ladder: each rate starts from the previous rate's final
--     state (sys.rate = r keeps the strain offset continuous and rescales
--     the velocities by Bagnold scaling); returns the measurement per rate.
--
--   sweep{N = ..., phi = {...}, Q = {...}, rates = {...}, runs = 5, strain = ...,
--         seed = 1, measure = {...}, on_run = function(record) end,
--         out = "results", overwrite = false, compact = false,
--         checkpoint = {wall = 300, strain = ...}}
--     the grid: for every (phi, Q) `runs` independent chains, each a ladder
--     down `rates` from its own random start. Returns one point per
--     (phi, Q, rate) with the runs combined (bagnold.combine), and the runs.
--     With `out`, every run is written to that results directory the moment
--     it ends, and checkpointed while it runs; `bagnold run --resume` skips
--     the finished runs and continues an interrupted one from its checkpoint,
--     bit for bit as if it had never stopped. Without --resume a directory
--     holding runs is refused unless overwrite = true, which computes this
--     sweep's runs afresh and replaces those of the same names only (the
--     store's "update" mode): other runs in the directory are never
--     touched. compact = true writes runs without their series, and their
--     final states beside them in states/ (a results directory small
--     enough to commit); a chain whose earlier rung's state is missing
--     (a fresh clone of such a directory) recomputes that rung, bit for bit.
--
--     measure = {dump = {every = STRAIN}} writes each run's trajectory,
--     a frame every STRAIN, to OUT/trajectories/NAME.h5 (H5MD; bagnold
--     export turns it into extended XYZ for OVITO).
--
--     tag = "name" marks a sweep's runs (their names end in _name, their
--     records carry tag), so that two sweeps over the same points can share
--     a directory; dt may be a function(Q, phi) as strain may be one.
--
--     dissipation = "CDt" or "RD0", dynamics = "overdamped" (RD0 only):
--     a model beyond the paper's (contact.h); run names then end in _CDt,
--     _RD0 or _RD0_overdamped, and points keep the models apart.
--     pressure = {...} in place of the list of phi: constant pressure
--     (barostat.h), the chains over the pressures, each starting at phi
--     (one number, default 0.8); pressure_time = tau_p (default 10/rate).
--     Run names then read P<pressure> for phi<phi>, and a point's phi is
--     the measured mean, with its error.
--
--   campaign(sweeps, {out =, overwrite =, compact =, checkpoint =})
--     several sweeps (option tables as for sweep, without the directory
--     options) as one: their chains go through one parallel map, the
--     costliest first, so that no core idles while another finishes the
--     last long chain of one sweep. Returns {points, runs} like sweep.
--
--   cost(sweep): runs, steps and particle-steps a sweep would take, and
--     the steps of each chain (without simulating anything); estimate(sweep
--     [, out [, compact]]) adds its chains to bagnold.estimate, to be timed
--     and reported (under --resume, only what is not finished in out, a
--     store written compact or not).
--
--   continue_runs{out =, runs = {{name =, strain =}, ...}, round =, measure =}:
--     finished runs sheared on from their final states, as new runs that
--     join their originals' points (home: bagnold.continuation).
--
--   points(runs): the runs grouped by (phi or pressure, Q, rate, dt, tag,
--     model) and combined, e.g. from bagnold.open(dir):runs(): bagnold.points.of,
--     whose home is bagnold.points (as model_of and mark_limits are).
--
-- A sweep's chains run through bagnold.parallel.map: K at a time with
-- `bagnold run -j K` (on_run is called in this process all the same, as
-- each run's record comes up from its worker), shared among
-- the ranks under mpirun, and only this share with --shard I/N (the
-- points then cover this shard's runs). The numbers of every run are the
-- same in every case: a chain depends only on its own seed.
--
-- A chain depends only on its own parameters and seed, never on another
-- chain: sweep.chains() lists them, run_chain() runs one, so chains can be
-- farmed out to other processes or machines without changing scripts.
local bagnold = require "bagnold"
local points = require "bagnold.points"
local estimate = require "bagnold.estimate"
local results = require "bagnold.results"
local oscillatory = require "bagnold.oscillatory"

local M = {}

-- Runs become points in bagnold.points, the layer below this one and
-- bagnold.table; the names stay here for the scripts that call them so.
M.points, M.model_of, M.mark_limits = points.of, points.model_of, points.mark_limits
-- oscillatory shear's sweep of amplitudes, each step seeded from the last
M.amplitude_sweep = oscillatory.amplitude_sweep
M.continue_runs = require("bagnold.continuation").continue_runs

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
local check_target  -- below, where rung_plan is known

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
local measure_keys = {every = true, discard = true, target = true, max_strain = true}
local sweep_measure_keys = {every = true, discard = true, dump = true, target = true,
                            max_strain = true}

-- measure.max_strain of a rung: a number, or a function(rate, Q, phi), or nil.
local function max_strain_of(who, mo, phi, Q, rate)
  if mo.max_strain == nil then return nil end
  return strain_of(who, mo.max_strain, phi, Q, rate)
end

function M.ladder(o)
  local who = "ladder"
  check_keys(who, o, ladder_keys)
  local sys = o.system
  if bagnold.type(sys) ~= "system" then
    error("ladder: option 'system' must be an open bagnold.System, got "
          .. (bagnold.type(sys) or type(sys)), 2)
  end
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
    local m = sys:measure{strain = strain, every = every, discard = mo.discard, target = mo.target,
                          max_strain = max_strain_of(who, mo, sys.phi, sys.Q, rate)}
    results[k] = m
    if o.on_rate then o.on_rate(m, sys) end
  end
  return results
end

-- a sweep's own options, and its model's (points.model_options)
local sweep_keys = {N = true, phi = true, Q = true, rates = true, runs = true, strain = true,
                    seed = true, measure = true, on_run = true, dt = true, out = true,
                    overwrite = true, checkpoint = true, compact = true, tag = true,
                    pressure = true}
for _, k in ipairs(points.model_keys) do sweep_keys[k] = true end
local directory_keys = {out = true, overwrite = true, checkpoint = true, compact = true}

-- The step of a chain: the sweep's dt (a number, a rule's name "paper" or
-- "accurate", or a function of Q and phi giving one), or nil for the
-- system's default.
function M.dt_of(o, chain)
  local dt = o.dt
  if type(dt) == "function" then dt = dt(chain.Q, chain.phi) end
  if dt ~= nil and dt ~= "paper" and dt ~= "accurate" and (type(dt) ~= "number" or not (dt > 0))
  then
    error(string.format("sweep: dt for phi = %g, Q = %g must be a number > 0, got %s (or a "
                        .. "rule: \"paper\", \"accurate\")", chain.phi, chain.Q, tostring(dt)), 0)
  end
  return dt
end

-- The step a chain integrates with, as a number: its model's, as the core
-- derives it (bagnold.check_system, when M.chains planned it: the step
-- rules are the core's alone).
local function step_of(chain)
  return assert(chain.physics, "a chain planned by protocol.chains").dt
end

-- The measure options of one rung: its strain (a chunk, with a target),
-- sampling and most strain.
local function rung_plan(o, mo, chain, rate)
  local every = mo.every
  if type(every) == "function" then every = every(rate, chain.Q, chain.phi) end
  return strain_of("sweep", o.strain, chain.phi, chain.Q, rate), every,
         max_strain_of("sweep", mo, chain.phi, chain.Q, rate)
end

-- The options of a chain's random start, for bagnold.system (and its check).
local function chain_options(o, chain, rates)
  return points.model_options(o, {N = o.N, phi = chain.phi, Q = chain.Q, rate = rates[1],
                                  seed = chain.seed, dt = M.dt_of(o, chain),
                                  pressure = chain.pressure})
end

local function chain_start(o, chain, rates)
  return bagnold.system(chain_options(o, chain, rates))
end

-- measure.target names quantities with errors > 0 (not the window's own
-- numbers), and max_strain is at least a rung's strain, at every rate.
local window = {discarded = true, g = true, n_eff = true, steady = true, target_met = true,
                measured = true}
check_target = function(mo, o, chain, rates)
  local known = {}
  for _, q in ipairs(bagnold.quantities) do known[q] = not window[q] end
  if type(mo.target) ~= "table" then error("sweep: measure.target must be a table", 0) end
  for q, e in pairs(mo.target) do
    if not known[q] then error("sweep: measure.target." .. tostring(q) .. ": no such quantity", 0) end
    if type(e) ~= "number" or not (e > 0) then
      error("sweep: measure.target." .. q .. " must be a number > 0", 0)
    end
  end
  for _, rate in ipairs(rates) do
    local strain, _, max_strain = rung_plan(o, mo, chain, rate)
    if max_strain < strain then
      error(string.format("sweep: measure.max_strain (%g) is less than the strain of a rung "
                          .. "(%g) at rate %g", max_strain, strain, rate), 0)
    end
  end
end

local MAX_CHAINS = 1000000  -- a grid beyond this is surely a typo, and would fill memory

-- The independent chains of a sweep, in a fixed order; each has its seed.
-- Every option is checked here, before a directory is made or a worker
-- forked: a mistake is one error, at the caller's line.
function M.chains(o)
  local who = "sweep"
  check_keys(who, o, sweep_keys)
  if math.type(o.N) ~= "integer" and not (type(o.N) == "number" and o.N == math.floor(o.N)) then
    error(o.N == nil and "sweep: option 'N' is required (a whole number)"
          or "sweep: N = " .. tostring(o.N) .. ": must be a whole number", 3)
  end
  -- at constant pressure the chains go over the pressures, from one packing
  local pressures = o.pressure ~= nil and list_of_numbers(who, "pressure", o.pressure) or nil
  if pressures and type(o.phi) == "table" then
    error("sweep: with 'pressure', phi is where each chain starts (one number, default 0.8): "
          .. "the barostat sets the packing", 3)
  end
  local phis = pressures and {o.phi or 0.8} or list_of_numbers(who, "phi", o.phi)
  local Qs = list_of_numbers(who, "Q", o.Q or 1)
  local rates = list_of_numbers(who, "rates", o.rates)
  local runs = o.runs or 1
  if math.type(runs) ~= "integer" or runs < 1 then
    error("sweep: runs must be a whole number >= 1", 3)
  end
  local states = pressures or phis
  if runs > MAX_CHAINS or #states * #Qs * runs > MAX_CHAINS then  -- the first: no wrap-around
    error(string.format("sweep: %d %s x %d Q x %d runs is more than %d chains", #states,
                        pressures and "pressures" or "phi", #Qs, runs, MAX_CHAINS), 3)
  end
  if o.strain == nil then error("sweep: option 'strain' is required", 3) end
  if o.tag ~= nil and (type(o.tag) ~= "string" or not o.tag:match("^[%w.+=,-]+$")
                       or o.tag:find(".tmp-", 1, true)) then
    error("sweep: tag must be a string of letters, digits and . + = , - (without '.tmp-')", 3)
  end
  local seed = o.seed or 1
  if math.type(seed) ~= "integer" or seed < 0 or seed >= 2^32 then
    error("sweep: seed must be a whole number in [0, 2^32), got " .. tostring(seed), 3)
  end
  if o.on_run ~= nil and type(o.on_run) ~= "function" then
    error("sweep: on_run must be a function, got " .. type(o.on_run), 3)
  end
  local mo = o.measure or {}
  check_keys("sweep measure", mo, sweep_measure_keys)
  if mo.dump ~= nil and o.out == nil then
    error("sweep: measure.dump needs 'out': each run's trajectory goes to "
          .. "OUT/trajectories/NAME.h5", 3)
  end
  if type(mo.dump) == "table" and mo.dump.file ~= nil then
    error("sweep: measure.dump takes no 'file': every run would write the same one "
          .. "(each goes to OUT/trajectories/NAME.h5)", 3)
  end
  for _, rate in ipairs(rates) do
    if not (rate > 0 and rate < math.huge) then
      error(string.format("sweep: rates must be > 0 (a ladder runs by strain), got %g", rate), 3)
    end
  end
  local chains = {}
  for _, state in ipairs(states) do
    local phi, pressure = pressures and phis[1] or state, pressures and state or nil
    for _, Q in ipairs(Qs) do
      for run = 1, runs do
        local index = #chains + 1
        chains[index] = {phi = phi, pressure = pressure, Q = Q, run = run, index = index,
                         seed = seed * 1048576 + index, model = points.model_of(o)}
      end
      -- what each chain will ask of bagnold.system, and of its measure
      local chain = chains[#chains]
      local ok, msg = pcall(function()
        local _, physics = bagnold.check_system(chain_options(o, chain, rates))
        for j = #chains - runs + 1, #chains do  -- seeds apart, one model
          chains[j].physics = physics
          chains[j].model = points.model_of(points.model_options(o, {mixture = physics.mixture}))
        end
        for _, rate in ipairs(rates) do
          local strain, every = rung_plan(o, mo, chain, rate)
          if every ~= nil and not (type(every) == "number" and every > 0 and every <= strain) then
            error(string.format("sweep: measure.every for %s = %g, Q = %g, rate = %g must be "
                                .. "a strain in (0, %g], got %s", pressure and "pressure" or "phi",
                                state, Q, rate, strain, tostring(every)), 0)
          end
        end
        local ok, why = bagnold.check_discard(mo.discard)
        if not ok then error("sweep: measure." .. why, 0) end
        if (mo.target == nil) ~= (mo.max_strain == nil) then
          error("sweep: measure.target and measure.max_strain go together", 0)
        end
        if mo.target ~= nil then check_target(mo, o, chain, rates) end
      end)
      if not ok then error(tostring(msg):gsub("^[^:]*:%d+: ", ""), 3) end
    end
  end
  return chains, rates
end

-- The name of a run in a results directory: its parameters (and model, tag).
function M.run_name(N, chain, rate, tag)
  local model = chain.model or ""
  local state = chain.pressure and string.format("P%.6g", chain.pressure)
                or string.format("phi%.6g", chain.phi)
  return string.format("N%d_%s_Q%.6g_rate%.6g_run%d%s%s", N, state, chain.Q, rate, chain.run,
                       model ~= "" and "_" .. model or "", tag and "_" .. tag or "")
end

-- A finished run read back, or a checkpoint continued, must be the run
-- this sweep asks for: resuming with other parameters would mix two
-- sweeps' numbers without a word, or finish a run under settings the
-- script no longer says. One rule for both: every parameter that changes
-- the physics is compared, the model's (chain.physics, from
-- bagnold.check_system) with its defaults filled in (runs written before a
-- law or dynamics was recorded ran the paper's), and every part of the
-- measurement's plan (strain, discard, sampling, targets, max_strain).
-- kind is "run" (m from store:read) or "checkpoint" (from store:resume).
local function check_plan(kind, name, m, info, strain, max_strain, mo, store, physics)
  local function differs(what, have, want)
    local remedy = kind == "checkpoint"
      and string.format("resume with the same parameters, or remove %s/checkpoints/%s.h5 to "
                        .. "start that run afresh", store.dir, name)
      or "resume with the same parameters, or write elsewhere (out) or afresh (overwrite = true)"
    error(string.format("sweep: %s %s in %s has %s = %s, but this sweep asks for %s: %s",
                        kind == "checkpoint" and "the interrupted run" or "run", name,
                        store.dir, what, tostring(have), tostring(want), remedy), 0)
  end
  for _, k in ipairs(bagnold.parameters) do  -- the point's, phi measured at a pressure
    local row = bagnold.parameter[k]
    if row.point and not (k == "phi" and info.pressure) and m[k] ~= info[k] then
      differs(k, m[k], info[k])
    end
  end
  for _, k in ipairs(bagnold.parameters) do  -- the model's
    local have = m[k]
    if have == nil and type(bagnold.parameter[k].default) == "string" then  -- a law, dynamics
      have = bagnold.parameter[k].default  -- not recorded before there was a choice
    end
    if bagnold.parameter[k].model and physics[k] ~= nil and have ~= physics[k] then
      differs(k, have, physics[k])
    end
  end
  -- the sizes: a size mixture's text, or none (the ratio rule, compared above)
  if m.mixture ~= physics.mixture then
    differs("mixture", m.mixture or "none", physics.mixture or "none")
  end
  require("bagnold.chain").check_plan(m, strain, mo, differs)
  local recorded = false  -- the targets' values, in files that record them
  for _, q in ipairs(bagnold.quantities) do recorded = recorded or m["plan_target_" .. q] end
  for _, q in ipairs(recorded and bagnold.quantities or {}) do
    local have, want = m["plan_target_" .. q], mo.target and mo.target[q]
    if have ~= want then differs("measure.target." .. q, have or "none", want or "none") end
  end
  if m.plan_max_steps ~= nil and max_strain ~= nil
     and math.abs(m.plan_max_steps * m.dt * m.rate - max_strain) > 1.0001 * m.dt * m.rate then
    differs("measure.max_strain", m.plan_max_steps * m.dt * m.rate, max_strain)
  end
  if m.sample_every ~= info.sample_every then
    differs("measure.every", m.sample_every or "the default", info.sample_every or "the default")
  end
end

-- Runs one chain: a random start at the first rate, then the ladder.
-- Returns one record per rate: the parameters and the measurement. With a
-- store, finished rungs are read back instead of run, and a rung with a
-- checkpoint continues from it; the next rung starts from the state saved
-- with the previous one, so the chain's numbers do not depend on where it
-- was interrupted (bagnold.chain).
-- A chain walked one rung at a time (run_chain, and hardcore, which
-- decides after each rung whether to go on): walker:rung(k) runs or reads
-- back rung k and returns its record; walker:close() frees the system.
local function chain_walker(o, chain, rates, store, report)
  local mo = o.measure or {}
  check_keys("sweep measure", mo, sweep_measure_keys)
  local function plan(k) return rung_plan(o, mo, chain, rates[k]) end
  local walker = require("bagnold.chain").walker{
    store = store, compact = o.compact, resumable = true,
    start = function() return chain_start(o, chain, rates) end,
    name = function(k) return M.run_name(o.N, chain, rates[k], o.tag) end,
    info = function(k)
      local _, every = plan(k)
      return {phi = not chain.pressure and chain.phi or nil, pressure = chain.pressure,
              Q = chain.Q, rate = rates[k], N = o.N, seed = chain.seed, run = chain.run,
              chain = chain.index, rung = k, tag = o.tag, sample_every = every,
              agree = o.agree_rule}
    end,
    prepare = function(k, sys) sys.rate = rates[k] end,
    measure = function(k, sys, how)
      local strain, every, max_strain = plan(k)
      return sys:measure{strain = strain, every = every, discard = mo.discard,
                         resume = how.pending, target = not how.pending and mo.target or nil,
                         max_strain = not how.pending and max_strain or nil,
                         store = how.store, name = how.name, info = how.info,
                         checkpoint = how.store and o.checkpoint, dump = how.store and mo.dump}
    end,
    check = function(k, name, m, kind, info)
      local strain, _, max_strain = plan(k)
      check_plan(kind, name, m, info, strain, max_strain, mo, store, chain.physics)
    end,
    finished = function(name, m, seconds)
      return string.format("finished %s: B_p = %s, mu = %s, wall %d s\n", name,
                           points.with_error("%.5g", m.Bp, m.err.Bp),
                           points.with_error("%.4g", m.mu, m.err.mu), seconds)
    end,
  }
  local w = {}
  function w.rung(_, k)
    local name, info, m, sys = walker:rung(k)
    local rec = info
    rec.name, rec.measurement = name, m
    rec.dt_rule = m.dt_rule or (sys and sys.dt_rule)  -- read back, or just measured
    if o.on_run then (report or o.on_run)(rec) end
    return rec
  end
  function w.close() walker:close() end
  return w
end

function M.run_chain(o, chain, rates, store, report)
  local walker = chain_walker(o, chain, rates, store, report)
  local records = {}
  for k = 1, #rates do records[k] = walker:rung(k) end
  walker:close()
  return records
end

-- Runs tasks {spec, chain, rates} through one parallel map, in the order
-- given, with the store and its tables; returns every run's record in
-- task order.
local function run_tasks(tasks, store, tables)
  -- the chains are independent: bagnold.parallel runs them on every core
  -- (-j), over MPI ranks or in this shard only (--shard), results in order;
  -- each run finished is noted to this process, which keeps the tables and
  -- calls on_run with the run's record (so that on_run sees every run, in
  -- one process, whatever -j)
  local index = {}
  for i, t in ipairs(tasks) do index[t] = i end
  local per_chain = bagnold.parallel.map(tasks, function(t)
    return M.run_chain(t.spec, t.chain, t.rates, store, function(rec)
      bagnold.parallel.note({task = index[t], record = rec})
    end)
  end, function(noted)
    if type(noted) == "table" then tasks[noted.task].spec.on_run(noted.record)
    else tables.finished() end
  end)
  local runs = {}
  for i = 1, #tasks do
    for _, rec in ipairs(per_chain[i] or {}) do
      rec.order = tasks[i].order
      runs[#runs + 1] = rec
    end
  end
  return runs
end

-- The steps of a chain, and its rungs; with a store (resuming), only what
-- is left: rungs not finished, and before the first of them the rungs a
-- compact store must run again for want of the last finished one's state.
local function chain_steps(o, chain, rates, store)
  local dt = step_of(chain)
  local mo = o.measure or {}
  local rung, most = {}, {}
  for k, rate in ipairs(rates) do
    local strain, _, max_strain = rung_plan(o, mo, chain, rate)
    rung[k] = math.ceil(strain / (rate * dt))
    most[k] = math.max(rung[k], math.ceil((max_strain or 0) / (rate * dt)))
  end
  local steps, max_steps, runs, first = 0, 0, 0, nil
  for k, rate in ipairs(rates) do
    if not (store and store:has(M.run_name(o.N, chain, rate, o.tag))) then
      steps, max_steps, runs, first = steps + rung[k], max_steps + most[k], runs + 1, first or k
    end
  end
  local prior_run = first and first > 1 and M.run_name(o.N, chain, rates[first - 1], o.tag)
  if prior_run and o.compact and not store:has(prior_run, "states") then
    for k = 1, first - 1 do steps, max_steps = steps + rung[k], max_steps + most[k] end
  end
  return steps, runs, max_steps
end

-- Under --estimate: the chains' work added up, none of it done. With a
-- results directory under --resume, what is finished there is left out.
local function estimate_only(who, tasks, out)
  local store = out and bagnold.resuming and results.resumed(who, out) or nil
  for _, t in ipairs(tasks) do
    local steps, runs, max_steps = chain_steps(t.spec, t.chain, t.rates, store)
    local dt = M.dt_of(t.spec, t.chain) and step_of(t.chain)
    if runs > 0 then
      estimate.add(t.spec.N, t.chain.phi, t.chain.Q, steps, runs, dt, max_steps)
    end
  end
  if store then store:close() end
  return {points = {}, runs = {}}
end

-- The tasks of one sweep, a chain each.
local function sweep_tasks(o)
  local chains, rates = M.chains(o)
  local tasks = {}
  for i, chain in ipairs(chains) do tasks[i] = {spec = o, chain = chain, rates = rates} end
  return tasks
end

function M.estimate(o, out, compact)
  if compact ~= nil then  -- a campaign's option, for the sweeps it is given to
    local spec = {}
    for k, v in pairs(o) do spec[k] = v end
    spec.compact = compact
    o = spec
  end
  estimate_only("estimate", sweep_tasks(o), out)
end

function M.sweep(o)
  local tasks = sweep_tasks(o)
  if bagnold.estimating then return estimate_only("sweep", tasks, o.out) end
  local store = results.open("sweep", o)
  local tables <close> = results.tables(store)
  local runs = run_tasks(tasks, store, tables)
  return {points = points.of(runs), runs = runs}
end

function M.cost(o)
  local chains, rates = M.chains(o)
  local c = {runs = #chains * #rates, steps = 0, particle_steps = 0, chains = {}}
  for i, chain in ipairs(chains) do
    local n = chain_steps(o, chain, rates)
    c.chains[i] = n
    c.steps = c.steps + n
    c.particle_steps = c.particle_steps + n * o.N
  end
  return c
end

-- protocol.hardcore{N, phi, Q, rates, runs, strain, measure = {...},
--   agree = {Bp = 2, Bs = 2} (the default), out, ...}: per (phi, Q) a ladder down the
-- rates (each rung seeded from the one above, measured to measure.target
-- with discard "auto" unless measure says otherwise) that stops at the
-- first rung whose runs are steady and that agrees with the rung above in
-- every quantity of agree (|z| <= its bound, z on the combined errors of
-- the two rungs' points). Two agreeing rungs are necessary for the limit,
-- not sufficient: near phi_J the soft-core side of Bagnold scaling makes B
-- rise slowly as the rate falls, and two neighbouring rungs can agree
-- within their errors while the ladder as a whole still drifts; so with
-- three rungs a `trend` check warns when a quantity moved the same way
-- twice, even inside the errors. Returns {limits, points, runs}: limits
-- per (phi, Q) with the rate where the limit held (nil: "not reached"),
-- the hard-core point (the limit rung's, else the last rung's), and the
-- quantities of agree that showed a trend (a sorted list). Points are
-- farmed out whole (-j, mpirun, --shard), written to out and resumed as a
-- sweep's runs are.
local hardcore_keys = {agree = true}

local function check_agree(agree)
  if type(agree) ~= "table" or next(agree) == nil then
    error("hardcore: agree must be a table of bounds on |z|, e.g. {Bp = 2, Bs = 2}", 3)
  end
  local known = {}
  for _, q in ipairs(bagnold.quantities) do known[q] = true end
  for q, bound in pairs(agree) do
    if not known[q] then error("hardcore: agree." .. tostring(q) .. ": no such quantity", 3) end
    if type(bound) ~= "number" or not (bound > 0) then
      error("hardcore: agree." .. q .. " must be a number > 0", 3)
    end
  end
end

-- The spec of the ladders' chains: the options but agree, measure with
-- discard "auto" by default, and the rule the runs record.
local function hardcore_spec(o)
  local spec, mo = {}, {}
  for k, v in pairs(o) do if not hardcore_keys[k] then spec[k] = v end end
  for k, v in pairs(o.measure or {}) do mo[k] = v end
  if mo.discard == nil then mo.discard = "auto" end
  spec.measure = mo
  return spec
end

-- Warns where three rungs moved the same way twice in a quantity of
-- agree; adds those quantities to the set `seen`.
local function trend(point_name, p3, agree, seen)
  local a, b, c = p3[1], p3[2], p3[3]
  for q in pairs(agree) do
    local d1, d2 = b[q] - a[q], c[q] - b[q]
    if d1 * d2 > 0 then
      seen[q] = true
      io.stderr:write(string.format("bagnold: warning: hardcore: %s: trend: %s moved the same "
                                    .. "way over rates %g, %g, %g (%.5g, %.5g, %.5g), even if "
                                    .. "inside the errors: the limit may not hold (soft-core "
                                    .. "drift near phi_J)\n", point_name, q, a.rate, b.rate,
                                    c.rate, a[q], b[q], c[q]))
    end
  end
end

-- One (phi, Q): its runs' chains stepped down together, rung by rung,
-- until the limit holds or the rates run out.
local function hardcore_point(spec, chains, rates, store, agree)
  local walkers, runs, rungs = {}, {}, {}
  local function report(rec) bagnold.parallel.note({record = rec}) end  -- on_run in the parent
  for i, chain in ipairs(chains) do walkers[i] = chain_walker(spec, chain, rates, store, report) end
  local c = chains[1]
  local point_name = string.format("%s %g, Q %g", c.pressure and "P" or "phi",
                                   c.pressure or c.phi, c.Q)
  local limit, seen = nil, {}
  for k = 1, #rates do
    local records = {}
    for i, w in ipairs(walkers) do
      records[i] = w:rung(k)
      runs[#runs + 1] = records[i]
    end
    rungs[k] = points.combine(records)
    if k >= 3 then trend(point_name, {rungs[k - 2], rungs[k - 1], rungs[k]}, agree, seen) end
    if k >= 2 and points.holds(rungs[k - 1], rungs[k], agree) then
      limit = k
      break
    end
  end
  for _, w in ipairs(walkers) do w:close() end
  local last, trends = limit or #rungs, {}
  for q in pairs(seen) do trends[#trends + 1] = q end
  table.sort(trends)
  return {limit = {phi = c.phi, pressure = c.pressure, Q = c.Q, rate = limit and rates[limit],
                   reached = limit ~= nil, rungs = #rungs, point = rungs[last], trend = trends},
          runs = runs}
end

function M.hardcore(o)
  local known = {agree = true}
  for k in pairs(sweep_keys) do known[k] = true end
  check_keys("hardcore", o, known)
  if o.strain == nil then error("hardcore: option 'strain' is required", 2) end
  local agree = o.agree == nil and {Bp = 2, Bs = 2} or o.agree  -- the documented default
  check_agree(agree)
  local spec = hardcore_spec(o)
  local chains, rates = M.chains(spec)
  if #rates < 2 then error("hardcore: give at least two rates: the limit is where two agree", 2) end
  spec.agree_rule = points.agree_rule(agree)
  local tasks = {}
  for _, chain in ipairs(chains) do  -- the runs of one (phi, Q) are consecutive
    if chain.run == 1 then tasks[#tasks + 1] = {chains = {}} end
    table.insert(tasks[#tasks].chains, chain)
  end
  if bagnold.estimating then  -- the most it may take: every rung
    local per_chain = {}
    for _, chain in ipairs(chains) do
      per_chain[#per_chain + 1] = {spec = spec, chain = chain, rates = rates}
    end
    estimate_only("hardcore", per_chain, o.out)
    return {limits = {}, points = {}, runs = {}}
  end
  local store = results.open("hardcore", o)
  local tables <close> = results.tables(store)
  local done = bagnold.parallel.map(tasks, function(t)
    return hardcore_point(spec, t.chains, rates, store, agree)
  end, function(noted)
    if type(noted) == "table" then spec.on_run(noted.record) else tables.finished() end
  end)
  local limits, runs = {}, {}
  for i = 1, #tasks do
    if done[i] then
      limits[#limits + 1] = done[i].limit
      for _, r in ipairs(done[i].runs) do runs[#runs + 1] = r end
    end
  end
  return {limits = limits, points = points.of(runs), runs = runs}
end

function M.campaign(sweeps, o)
  local who = "campaign"
  check_keys(who, o, directory_keys)
  if type(sweeps) ~= "table" or #sweeps == 0 then
    error("campaign: expected a non-empty list of sweeps", 2)
  end
  local tasks, names = {}, {}
  for k, spec in ipairs(sweeps) do
    for key in pairs(directory_keys) do
      if spec[key] ~= nil then
        error(string.format("campaign: sweep %d sets '%s': give it to the campaign", k, key), 2)
      end
    end
    local full = {}
    for key, v in pairs(spec) do full[key] = v end
    for key, v in pairs(o) do full[key] = v end
    local chains, rates = M.chains(full)
    for _, chain in ipairs(chains) do
      for _, rate in ipairs(rates) do  -- two sweeps must not write one run
        local name = M.run_name(full.N, chain, rate, full.tag)
        if names[name] then
          error(string.format("campaign: sweeps %d and %d both make run %s: give one a tag",
                              names[name], k, name), 2)
        end
        names[name] = k
      end
      tasks[#tasks + 1] = {spec = full, chain = chain, rates = rates,
                           steps = chain_steps(full, chain, rates) * full.N, order = #tasks + 1}
    end
  end
  if bagnold.estimating then return estimate_only(who, tasks, o.out) end
  local store = results.open(who, o)
  local tables <close> = results.tables(store)
  local by_cost = {}
  for i, t in ipairs(tasks) do by_cost[i] = t end
  table.sort(by_cost, function(a, b)
    if a.steps ~= b.steps then return a.steps > b.steps end
    return a.order < b.order
  end)
  local runs = run_tasks(by_cost, store, tables)
  table.sort(runs, function(x, y)  -- back in the sweeps' order, not the costs'
    if x.order ~= y.order then return x.order < y.order end
    return x.rung < y.rung
  end)
  for _, r in ipairs(runs) do r.order = nil end
  return {points = points.of(runs), runs = runs}
end

return M
