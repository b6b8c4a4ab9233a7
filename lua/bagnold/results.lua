-- bagnold.results: a protocol's results directory, the store side of every
-- sweep, ladder and campaign (bagnold.protocol, bagnold.oscillatory):
--
--   results.open(who, o)       the store of o.out (nil without one), in the mode
--                              --resume, --shard and o.overwrite ask for
--   results.resumed(who, out)  out opened for reading under --resume, or an error
--                              that names it
--   results.tables(store)      its CSV tables kept as runs finish (t.finished()),
--                              written once more and the store closed with t
--                              (local t <close> = results.tables(store))
local bagnold = require "bagnold"
local csv = require "bagnold.table"

local M = {}

-- Under --resume, the results directory out, open for reading: one that
-- is not there is a mistyped name far more often than a first start, and
-- recomputing everything in a new directory would hide it.
function M.resumed(who, out)
  local ok, store = pcall(bagnold.open, out, "r")
  if not ok then
    local why = os.rename(out, out) and tostring(store):gsub("^.*: ", "") or "it does not exist"
    error(string.format("%s: --resume: %s: %s: check its name, or start without --resume",
                        who, out, why), 4)
  end
  return store
end

-- The store of a sweep or campaign from its directory options (or nil).
function M.open(who, o)
  if o.out == nil then
    if o.checkpoint ~= nil or o.overwrite ~= nil or o.compact ~= nil then
      error(who .. ": 'checkpoint', 'overwrite' and 'compact' need 'out' (a results directory)", 3)
    end
    return nil
  end
  if type(o.out) ~= "string" then error(who .. ": out must be a directory name", 3) end
  -- shards of one sweep share its directory by design (run one after
  -- another, or at once), so a shard appends; a finished run is never
  -- replaced in "append" mode, and each shard writes its own runs
  local shard = bagnold.parallel.shards > 1
  if bagnold.resuming then M.resumed(who, o.out):close() end
  local mode = (bagnold.resuming or shard) and "append" or o.overwrite and "update" or "new"
  -- the shards and ranks of one job share the directory's lock; anyone
  -- else writing there is refused at once (core/store/lock.c)
  return bagnold.open(o.out, mode, {compact = o.compact,
                                    shared = shard or bagnold.parallel.ranks > 1})
end

-- The directory's CSV tables, kept by this process (the parent of -j's
-- workers; rank 0 under MPI) as the runs finish: rewritten whole from the
-- store whenever a task notes a finished run (bagnold.parallel.note), but
-- no sooner after the last rewrite than ten times what that one took, so
-- that a store of many runs costs this process at most a tenth of its
-- time; and once more when the work ends, stops (a signal) or fails: the
-- tables are closed with the store (local t <close> = M.tables(store)).
local TABLE_SHARE = 10

function M.tables(store)
  local t = {next = -math.huge, stale = false}
  local function write()
    if not store or bagnold.parallel.rank ~= 0 then return end
    local t0 = bagnold.clock()
    csv.write(store)
    t.stale, t.next = false, bagnold.clock() + TABLE_SHARE * (bagnold.clock() - t0)
  end
  function t.finished()  -- a run has finished: the tables, if due
    t.stale = true
    if bagnold.clock() >= t.next then write() end
  end
  return setmetatable(t, {__close = function()
    if store and bagnold.type(store) == "store" then
      write()
      store:close()
    end
  end})
end

return M
