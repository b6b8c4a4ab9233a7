-- bagnold.continuation: finished runs sheared on from their final states,
-- each as a new run beside the one it continues.
--
--   continue_runs{out = DIR, runs = {{name = NAME, strain = S}, ...}, round = 1,
--                 measure = {discard =, target =, max_strain =}, checkpoint = {...}}
--     each named run of DIR (finished, its final state in DIR/states/)
--     sheared S more at its own rate, step and physics, from where it
--     ended, and written to DIR as NAME_more1 (round 2 continues NAME_more1
--     as NAME_more2, and so on: a round's names never depend on what an
--     earlier round finished). A continuation keeps its original's record
--     (phi, Q, rate, N, tag, run, seed...) and adds continues = the name it
--     continued, so it joins the original's point: a point then has twice
--     the runs. The two are nearly independent: the continuation's window
--     begins where the original's ended, and both are longer than the
--     correlation time that doc/ERRORS.md calibrates. Where the original
--     was not steady, its continuation usually is, and the point stands on
--     its steady runs (bagnold.points). measure as a sweep's (discard,
--     target, max_strain: a number, or function(rate, Q, phi)); S is the
--     first chunk. Farmed as a sweep is (-j, MPI ranks, --shard); --resume
--     skips finished continuations and goes on from their checkpoints.
--     Returns the continuations' measurements. Under --estimate, only counts.
local bagnold = require "bagnold"
local estimate = require "bagnold.estimate"
local results = require "bagnold.results"

local M = {}

local keys = {out = true, runs = true, round = true, measure = true, checkpoint = true}
local measure_keys = {discard = true, target = true, max_strain = true}

-- the name of round `round`'s continuation of run `name`, and the run it continues
local function names(name, round)
  local from = round == 1 and name or string.format("%s_more%d", name, round - 1)
  return string.format("%s_more%d", name, round), from
end

-- the record a continuation is written with: its original's, less what
-- the store writes itself, and the run it continued
local RECORD_KEYS = {"phi", "pressure", "Q", "rate", "N", "seed", "run", "chain", "rung", "tag",
                     "sample_every", "agree"}
bagnold.record_fields{"continues"}  -- the run a continuation continued
local function info_of(original, from)
  local info = {continues = from}
  for _, k in ipairs(RECORD_KEYS) do info[k] = original[k] end
  return info
end

local function max_strain_of(mo, r)
  local m = mo.max_strain
  if type(m) == "function" then return m(r.rate, r.Q, r.phi) end
  return m
end

function M.continue_runs(o)
  local who = "continue_runs"
  for k in pairs(o) do
    if not keys[k] then error(string.format("%s: unknown option '%s'", who, tostring(k)), 2) end
  end
  local mo = o.measure or {}
  for k in pairs(mo) do
    if not measure_keys[k] then
      error(string.format("%s: unknown measure option '%s'", who, tostring(k)), 2)
    end
  end
  if (mo.target == nil) ~= (mo.max_strain == nil) then
    error(who .. ": measure.target and measure.max_strain go together", 2)
  end
  local round = o.round or 1
  if math.type(round) ~= "integer" or round < 1 then
    error(who .. ": round must be a whole number from 1", 2)
  end
  if type(o.out) ~= "string" then error(who .. ": out (the results directory) is needed", 2) end
  local reader = bagnold.open(o.out)
  local by_name = {}
  for _, r in ipairs(reader:runs()) do by_name[r.name] = r end
  reader:close()
  local tasks = {}
  for i, want in ipairs(o.runs or {}) do
    local original = by_name[want.name]
    if not original then
      error(string.format("%s: run %d, %s, is not a finished run of %s", who, i,
                          tostring(want.name), o.out), 2)
    end
    if not (type(want.strain) == "number" and want.strain > 0) then
      error(string.format("%s: run %s: strain must be a number above 0", who, want.name), 2)
    end
    local name, from = names(want.name, round)
    if round > 1 and not by_name[from] and not bagnold.estimating then
      error(string.format("%s: round %d continues %s, which is not finished: run round %d first",
                          who, round, from, round - 1), 2)
    end
    tasks[#tasks + 1] = {original = original, name = name, from = from, strain = want.strain,
                         max_strain = max_strain_of(mo, original)}
  end
  if bagnold.estimating then
    for _, t in ipairs(tasks) do
      local steps = math.ceil(t.strain / (t.original.rate * t.original.dt))
      local most = math.ceil((t.max_strain or t.strain) / (t.original.rate * t.original.dt))
      estimate.add(t.original.N, t.original.phi, t.original.Q, steps, 1, t.original.dt, most)
    end
    return {}
  end
  local store = results.open(who, {out = o.out, compact = true, checkpoint = o.checkpoint,
                                   append = true})
  local tables <close> = results.tables(store)
  local done = bagnold.parallel.map(tasks, function(t)
    -- a chain of one run, started from the state it continues; a finished
    -- continuation is read back whether resuming or not (the directory
    -- holds runs by design), and must be the one asked for
    local walker = require("bagnold.chain").walker{
      store = store, compact = false, resumable = true, reuse = true,
      start = function() return store:state(t.from) end,
      name = function() return t.name end,
      info = function() return info_of(t.original, t.from) end,
      prepare = function() end,
      measure = function(_, sys, how)
        return sys:measure{strain = t.strain, every = t.original.sample_every,
                           discard = mo.discard, resume = how.pending,
                           target = not how.pending and mo.target or nil,
                           max_strain = not how.pending and t.max_strain or nil,
                           store = how.store, name = how.name, info = how.info,
                           checkpoint = o.checkpoint}
      end,
      check = function(_, name, m)
        local function differs(what, have, want)
          error(string.format("%s: %s in %s has %s %s, not the %s asked: remove it to continue "
                              .. "%s afresh", who, name, o.out, what, tostring(have),
                              tostring(want), t.from), 0)
        end
        require("bagnold.chain").check_plan(m, t.strain, mo, differs)
      end,
      finished = function(name, m, seconds)
        return string.format("finished %s (continuing %s): B_p = %.5g, wall %d s\n", name,
                             t.from, m.Bp, seconds)
      end,
    }
    local _, _, m = walker:rung(1)
    walker:close()
    return m
  end, function() tables.finished() end)
  return done
end

return M
