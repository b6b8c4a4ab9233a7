-- bagnold.oscillatory: oscillatory shear protocols (sys:oscillate, C's
-- oscillate.h): amplitude sweeps, and G' and G'' against gamma0 for
-- bagnold plot.
--
--   protocol.amplitude_sweep{N, phi = x | {x, ...}, amplitudes = {g1, g2, ...},
--                            period, cycles, discard = 1, samples = 64,
--                            flow = "boundary" | "affine", Q = 1,
--                            seed = 1, relax = 2000, ratio, alpha, dt,
--                            dissipation, dynamics, sizes, fractions, polydispersity,
--                            friction = {mu, kt},
--                            tag, out, overwrite, compact, on_run}
--
-- One chain per phi: a random start at rate 0, relaxed for `relax` tau_e
-- (the forces of a jammed packing balance; an unjammed one comes apart),
-- then sys:oscillate at each amplitude in the order given, each seeded
-- from the state the last one ended in (gamma0 stepped up: a yielded
-- packing's rearrangements carry on into the next step, as in a
-- rheometer's amplitude sweep). Each step's stress sigma(t) against
-- gamma(t) = gamma0 sin(2 pi t / T) gives G_storage, G_loss and harmonics
-- (oscillate.h), each with its error over the cycles after the first
-- `discard`. Returns {runs = records}: per chain, per amplitude, the
-- parameters (N, phi, Q, seed, chain, rung, tag, kind = "oscillate",
-- amplitude, period, cycles) and the measurement.
--
-- With out (a results directory) every step is a run, named
-- N<N>_phi<phi>_Q<Q>_osc<gamma0>_T<T>[_affine][_model][_tag], written as it
-- finishes; --resume reads finished steps back and goes on from the state
-- saved with the last one (bit for bit as if never stopped: the step in
-- progress is run again whole; oscillations are not checkpointed). With
-- compact = true the states go to DIR/states (not committed): where one is
-- missing, the chain up to it is run again, unwritten. The
-- chains are independent: -j K runs them on K cores (bagnold.parallel),
-- the numbers the same for every K.
local bagnold = require "bagnold"
local points = require "bagnold.points"
local results = require "bagnold.results"
local estimate = require "bagnold.estimate"

local M = {}

-- a sweep's own options, and its model's (points.model_options)
local sweep_keys = {N = true, phi = true, amplitudes = true, period = true, cycles = true,
                    discard = true, samples = true, flow = true, Q = true, seed = true, relax = true,
                    dt = true, tag = true, out = true, overwrite = true, compact = true,
                    on_run = true}
for _, k in ipairs(points.model_keys) do sweep_keys[k] = true end
sweep_keys.pressure_time = nil  -- at constant volume: no barostat to time

-- The options of a chain's system at phi, for bagnold.system (and its check).
local function system_options(o, phi)
  return points.model_options(o, {N = o.N, phi = phi, Q = o.Q, seed = o.seed, dt = o.dt})
end

local function fail(fmt, ...) error("amplitude_sweep: " .. string.format(fmt, ...), 3) end

local function numbers(name, v)
  if type(v) == "number" then v = {v} end
  if type(v) ~= "table" or #v == 0 then fail("'%s' must be a number or a list of them", name) end
  for i, x in ipairs(v) do
    if type(x) ~= "number" or not (x > 0) then fail("%s[%d] must be a number > 0", name, i) end
  end
  return v
end

-- The options checked, before a directory is made or a worker forked.
local function check(o)
  if type(o) ~= "table" then fail("expected an options table") end
  for k in pairs(o) do
    if not sweep_keys[k] then
      local names = {}
      for n in pairs(sweep_keys) do names[#names + 1] = n end
      table.sort(names)
      fail("unknown option '%s' (known: %s)", tostring(k), table.concat(names, ", "))
    end
  end
  for _, k in ipairs{"N", "phi", "amplitudes", "period", "cycles"} do
    if o[k] == nil then fail("'%s' is required", k) end
  end
  local amplitudes = numbers("amplitudes", o.amplitudes)
  local seen = {}
  for _, g in ipairs(amplitudes) do
    if seen[g] then fail("amplitude %g is given twice", g) end
    seen[g] = true
  end
  if o.tag ~= nil and (type(o.tag) ~= "string" or not o.tag:find("^[%w.-]+$")) then
    fail("tag must be letters, digits, '.' and '-'")
  end
  local ok, why = bagnold.check_system(system_options(o, numbers("phi", o.phi)[1]))
  if not ok then fail("%s", why) end
  return amplitudes
end

-- The name of step `gamma0` of a chain.
function M.run_name(o, phi, gamma0)
  local _, physics = bagnold.check_system(system_options(o, phi))
  local model = points.model_of(points.model_options(o, {mixture = physics.mixture}))
  return string.format("N%d_phi%.6g_Q%.6g_osc%.6g_T%.6g%s%s%s", o.N, phi, o.Q or 1, gamma0,
                       o.period, o.flow == "affine" and "_affine" or "",
                       model ~= "" and "_" .. model or "",
                       o.tag and "_" .. o.tag or "")
end

local function chain_start(o, phi)
  local sys = bagnold.system(system_options(o, phi))
  sys:run{time = o.relax or 2000}
  return sys
end

-- A finished step read back must be the step asked for.
local function check_finished(name, r, o, gamma0)
  for k, want in pairs{kind = "oscillate", amplitude = gamma0, period = o.period,
                       cycles = o.cycles, cycles_discarded = o.discard or 1,
                       cycle_samples = o.samples or 64, seed = o.seed or 1,
                       flow = o.flow or "boundary"} do
    if r[k] ~= want then
      error(string.format("amplitude_sweep: run %s has %s = %s, but this sweep asks for %s: "
                          .. "resume with the options it was started with, or use another out",
                          name, k, tostring(r[k]), tostring(want)), 0)
    end
  end
end

-- One chain, the amplitudes in order; one record per amplitude. The chain
-- (read back, claimed, started from the last step's state) is
-- bagnold.chain's; a step is not checkpointed: one in progress when a run
-- stops is run again whole.
local function run_chain(o, chain, amplitudes, store)
  local walker = require("bagnold.chain").walker{
    store = store, compact = o.compact, resumable = false,
    start = function() return chain_start(o, chain.phi) end,
    name = function(k) return M.run_name(o, chain.phi, amplitudes[k]) end,
    info = function(k)
      return {N = o.N, phi = chain.phi, Q = o.Q or 1, seed = o.seed or 1, chain = chain.index,
              rung = k, tag = o.tag}
    end,
    prepare = function() end,
    measure = function(k, sys, how)
      return sys:oscillate{amplitude = amplitudes[k], period = o.period, cycles = o.cycles,
                           discard = o.discard, samples = o.samples, flow = o.flow,
                           store = how.store, name = how.name, info = how.info}
    end,
    check = function(k, name, m) check_finished(name, m, o, amplitudes[k]) end,
    finished = function(name, m, seconds)
      return string.format("finished %s: G' = %s, G'' = %s, wall %d s\n", name,
                           points.with_error("%.5g", m.G_storage, m.err.G_storage),
                           points.with_error("%.5g", m.G_loss, m.err.G_loss), seconds)
    end,
  }
  local records = {}
  for k, gamma0 in ipairs(amplitudes) do
    local name, info, m = walker:rung(k)
    local rec = info
    rec.name, rec.measurement = name, m
    rec.kind, rec.amplitude, rec.period, rec.cycles = "oscillate", gamma0, o.period, o.cycles
    rec.flow = o.flow or "boundary"
    records[k] = rec
  end
  walker:close()
  return records
end

-- Under bagnold run --estimate: each chain's steps counted (its relaxation
-- and whole cycles of T / dt' steps, dt' <= dt as oscillate.h cuts them),
-- none run.
local function estimate_only(o, amplitudes, tasks)
  local _, model = bagnold.check_system(system_options(o, tasks[1].phi))
  local M_ = o.samples or 64
  local per_cycle = math.max(1, math.ceil(o.period / (M_ * model.dt) - 1e-9)) * M_
  local steps = math.ceil((o.relax or 2000) / model.dt) + #amplitudes * o.cycles * per_cycle
  for _, t in ipairs(tasks) do
    estimate.add(o.N, t.phi, o.Q or 1, steps, o.out and #amplitudes or 0,
                                    o.dt and model.dt or nil)
  end
  return {runs = {}}
end

function M.amplitude_sweep(o)
  local amplitudes = check(o)
  local tasks = {}
  for i, phi in ipairs(numbers("phi", o.phi)) do tasks[i] = {phi = phi, index = i} end
  if bagnold.estimating then return estimate_only(o, amplitudes, tasks) end
  local store = results.open("amplitude_sweep", o)
  local tables <close> = results.tables(store)
  local per_chain = bagnold.parallel.map(tasks, function(chain)
    return run_chain(o, chain, amplitudes, store)
  end, function() tables.finished() end)
  local runs = {}
  for i = 1, #tasks do
    for _, rec in ipairs(per_chain[i] or {}) do
      runs[#runs + 1] = rec
      if o.on_run then o.on_run(rec) end
    end
  end
  return {runs = runs}
end

-- The runs of a store that oscillated, and those that did not.
M.oscillated = points.oscillated

-- bagnold plot's figure G_gamma0: G' (filled, full lines) and G'' (open,
-- dashed) against gamma0, log-log, one colour per (phi, N, Q, T, model,
-- tag, flow); a point whose G is not > 0 (noise about zero) is left out of the
-- log axes.
local function G_gamma0(_, runs)
  local osc = M.oscillated(runs)
  if #osc == 0 then return nil, "no oscillatory runs (protocol.amplitude_sweep)" end
  local groups, order = {}, {}
  for _, r in ipairs(osc) do
    local key = string.format("%.6g|%d|%.6g|%.6g|%s|%s|%s", r.phi, r.N, r.Q, r.period,
                              points.model_of(r), r.tag or "", r.flow or "boundary")
    if not groups[key] then
      groups[key] = {}
      order[#order + 1] = key
    end
    table.insert(groups[key], r)
  end
  table.sort(order, function(a, b)  -- by phi, then the rest
    local pa, pb = groups[a][1].phi, groups[b][1].phi
    if pa ~= pb then return pa < pb end
    return a < b
  end)
  -- each series is labelled by what sets it apart; what all share goes
  -- to the title, so that the legend stays small
  local function parts(r)
    return {string.format("φ = %.4g", r.phi), string.format("N = %d", r.N),
            string.format("Q = %g", r.Q), string.format("T = %g", r.period),
            r.flow == "affine" and "affine flow" or "boundary drive", r.tag or ""}
  end
  local first, shared = parts(groups[order[1]][1]), {}
  for j in ipairs(first) do shared[j] = true end
  for _, key in ipairs(order) do
    for j, v in ipairs(parts(groups[key][1])) do shared[j] = shared[j] and v == first[j] end
  end
  local common = {}
  for j, v in ipairs(first) do if shared[j] and v ~= "" then common[#common + 1] = v end end
  local series = {}
  for k, key in ipairs(order) do
    local g = groups[key]
    table.sort(g, function(a, b) return a.amplitude < b.amplitude end)
    local own = {}
    for j, v in ipairs(parts(g[1])) do if not shared[j] and v ~= "" then own[#own + 1] = v end end
    local label = table.concat(own, ", ")
    for _, which in ipairs{{"G_storage", "G′ ", true, 1}, {"G_loss", "G″ ", false, 2}} do
      local s = {x = {}, y = {}, err = {}, label = which[2] .. label,
                 color = k, filled = which[3], dt = which[4], pt = which[3] and 7 or 6}
      for i, r in ipairs(g) do
        s.x[i], s.y[i], s.err[i] = r.amplitude, r[which[1]], r.err[which[1]]
      end
      series[#series + 1] = s
    end
  end
  return {title = "oscillatory shear: G′ and G″ against the amplitude ("
                  .. table.concat(common, ", ") .. ")",
          xlabel = "strain amplitude γ_0", ylabel = "G′, G″  (m_0 / τ_e^2)", logx = true,
          logy = true, key = "bottom left", series = series}
end

-- Adds this module's figures to a set of figures (plot.set; bagnold.figures
-- calls it, so that bagnold plot draws them).
function M.add_figures(set)
  set.add("G_gamma0", G_gamma0)
end

return M
