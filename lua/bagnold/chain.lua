-- bagnold.chain: a chain of runs in a results directory, each started from
-- the state the one before it ended in: the part every protocol shares
-- (sweeps and campaigns, the hard-core ladder, amplitude sweeps,
-- continuations). A protocol gives what is its own — how a chain starts,
-- what run k is called and records, how it is measured, and what a
-- finished run must hold — and the walker does the rest, in one place:
--
--   - a finished run is read back and checked (under --resume, or always
--     with reuse = true), not run again;
--   - a run is claimed by one process (shards, MPI ranks) while it runs,
--     and the parent is told when it ends (bagnold.parallel.note);
--   - a run with a checkpoint goes on from it (resumable = true), once its
--     plan is checked;
--   - a run after one read back starts from that run's saved state, or,
--     where a compact directory's state is missing (states/ not
--     committed), from the chain run again up to it, unwritten: a chain
--     depends only on its own seed, so it ends in the same state bit for
--     bit.
--
--   local w = chain.walker{
--     store = STORE or nil,       nothing read back or written without one
--     compact = bool,             states may be missing (recompute them)
--     resumable = bool,           runs are checkpointed: go on from one
--     reuse = true,               read finished runs back always (else under --resume)
--     start = function() -> sys,  the chain's first system
--     name = function(k) -> NAME, info = function(k) -> INFO (the record's attributes),
--     prepare = function(k, sys), before run k (sys.rate = ...), and each run replayed;
--                                 not on a checkpoint, which holds its system as it was
--     measure = function(k, sys, how) -> m, run k: how = {store, name, info,
--                                 pending (a checkpoint's measurement), replay}
--                                 (replay: run k again unwritten, for a missing state)
--     check = function(k, name, m, kind, info), raises where a finished run
--                                 (kind "run") or a checkpoint ("checkpoint") is not run k
--     finished = function(name, m, seconds) -> text, the log's line (bagnold.verbose)
--   }
--   w:rung(k) -> name, info, m, sys (sys nil where run k was read back)
--   w:close()
--   chain.check_plan(m, strain, mo, differs): a finished run's or a
--     checkpoint's strain, discard and target against those asked, for a
--     protocol's check (differs(what, have, want) raises)
local bagnold = require "bagnold"
-- what the runs of a chain record beside their point (the info its
-- protocols give: a sweep's, an amplitude sweep's, a continuation's), and
-- some runs only: nil where a measurement lacks one
bagnold.record_fields{"run", "chain", "rung", "tag", "sample_every", "agree"}

local M = {}

-- Whether the measurement plan a finished run or a checkpoint (m, its
-- record) was made with is the one asked: its strain (the first chunk of
-- a run to a target), its discard and whether it had a target. A protocol's
-- check calls it; differs(what, have, want) raises, in the protocol's words.
function M.check_plan(m, strain, mo, differs)
  local step = m.dt * m.rate
  local done = (m.plan_chunk or m.plan_steps) * step
  -- a run to a target grew by chunks of the strain asked for
  if math.abs(done - strain) > 1.0001 * step + (m.plan_chunk and (m.sample_every or strain / 1000) or 0)
  then differs("strain", done, strain) end
  local _, discard = bagnold.check_discard(mo.discard)  -- as the plan records it (-1: "auto")
  if m.plan_discard ~= discard then
    local function shown(d) return d == -1 and '"auto"' or d end
    differs("discard", shown(m.plan_discard), shown(discard))
  end
  if (m.plan_chunk ~= nil) ~= (mo.target ~= nil) then
    differs("target", m.plan_chunk and "a target" or "none", mo.target and "a target" or "none")
  end
end

function M.walker(c)
  local w = {}
  local store = c.store
  local reuse = store and (c.reuse or bagnold.resuming)
  local sys
  local previous  -- the last run read back

  -- the system as run k ended: its saved state, or the chain run again
  local function state_after(k)
    if not c.compact or store:has(c.name(k), "states") then return store:state(c.name(k)) end
    local s = c.start()
    for j = 1, k do
      c.prepare(j, s)
      c.measure(j, s, {replay = true})
    end
    return s
  end

  function w.rung(_, k)
    local name, info = c.name(k), c.info(k)
    if reuse and store:has(name) then
      local m = store:read(name)
      c.check(k, name, m, "run", info)
      if sys then sys:close() end
      sys, previous = nil, k
      return name, info, m, nil
    end
    if store then store:claim(name) end
    local pending
    if reuse and c.resumable then
      local saved, p, so_far = store:resume(name)
      if saved then
        local ok, msg = pcall(c.check, k, name, so_far, "checkpoint", info)
        if not ok then saved:close(); error(msg, 0) end
        if sys then sys:close() end
        sys, pending = saved, p
      end
    end
    if not pending then
      sys = sys or (previous and state_after(previous) or c.start())
      c.prepare(k, sys)
    end
    local started = os.time()
    local m = c.measure(k, sys, {store = store, name = store and name, info = store and info,
                                 pending = pending})
    if store then store:release(name) end
    if bagnold.verbose and c.finished then  -- one write: the parent's bar never splits it
      io.stderr:write(bagnold.line_start() .. c.finished(name, m, os.time() - started))
    end
    if store then bagnold.parallel.note(name) end  -- the tables, in the parent
    return name, info, m, sys
  end

  function w.close()
    if sys then sys:close() end
    sys = nil
  end
  return w
end

return M
