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

-- A value as text, canonical (keys sorted, a sequence's keys left out,
-- numbers that read back exactly, functions left out); a value that has
-- no text the same in every process (userdata, a table too deep) is an
-- error naming its key.
local CANONICAL_DEPTH = 16

local function canonical(v, where, depth)
  if type(v) == "number" then
    local short = string.format("%.15g", v)  -- 15 digits where they read back exactly
    return math.type(v) == "integer" and tostring(v)
           or tonumber(short) == v and short or string.format("%.17g", v)
  elseif type(v) == "string" then
    return (string.format("%q", v):gsub("\\\n", "\\n"))
  elseif type(v) == "boolean" then
    return tostring(v)
  elseif type(v) ~= "table" or depth > CANONICAL_DEPTH then
    error(string.format("--shard: option %s is a %s, which shards cannot compare", where,
                        type(v) == "table" and "table nested too deep" or type(v)), 0)
  end
  local keys = {}
  for k, x in pairs(v) do
    if type(x) ~= "function" then keys[#keys + 1] = k end
  end
  table.sort(keys, function(a, b)
    if type(a) == type(b) and (type(a) == "number" or type(a) == "string") then return a < b end
    return type(a) < type(b)
  end)
  local sequence = #keys == #v
  local parts = {}
  for _, k in ipairs(keys) do
    local key = sequence and "" or "[" .. canonical(k, where, depth + 1) .. "] = "
    parts[#parts + 1] = key .. canonical(v[k], where .. "." .. tostring(k), depth + 1)
  end
  return "{" .. table.concat(parts, ", ") .. "}"
end

-- A sweep's options as one line: "key = value" items in key order, apart
-- by tabs (which canonical text never holds: %q writes a tab as \9).
local function options_line(options)
  local keys, items = {}, {}
  for k, v in pairs(options) do
    if type(v) ~= "function" then keys[#keys + 1] = tostring(k) end
  end
  table.sort(keys)
  for _, k in ipairs(keys) do items[#items + 1] = k .. " = " .. canonical(options[k], k, 1) end
  return table.concat(items, "\t")
end

-- The first option, by name, where two options lines differ: theirs, then mine.
local function first_difference(mine, theirs)
  local function by_name(line)
    local out, names = {}, {}
    for item in (line .. "\t"):gmatch("([^\t]*)\t") do
      local name = item:match("^(.-) = ") or item
      out[name] = item
      names[#names + 1] = name
    end
    return out, names
  end
  local a, names_a = by_name(mine)
  local b, names_b = by_name(theirs)
  for _, n in ipairs(names_b) do names_a[#names_a + 1] = n end
  table.sort(names_a)
  for _, n in ipairs(names_a) do
    if a[n] ~= b[n] then
      return b[n] or n .. " not given", a[n] or n .. " not given"
    end
  end
end

-- Under --shard, the k-th sweep of this process must be the k-th sweep
-- of every shard of the job: the same options and the same shard count,
-- else the directory would mix two sweeps (ratio 1.4 beside 1.3) or miss
-- runs (--shard 2/3 beside 1/2).
local sweeps_opened = 0

local function agree_with_shards(store, who, o)
  sweeps_opened = sweeps_opened + 1
  local options = {}
  for k, v in pairs(o) do options[k] = v end
  options.out, options.shard_count = nil, bagnold.parallel.shards
  local text = options_line(options)
  local same, theirs = store:agree(who .. " " .. sweeps_opened, text)
  if not same then
    local there, here = first_difference(text, theirs)
    store:close()
    error(string.format("%s: --shard %d/%d: %s holds %s #%d of shards that ran it with %s, "
                        .. "where this one has %s: run every shard with the same script, "
                        .. "arguments and --shard count (or, for another sweep, another out; "
                        .. "what the shards ran is in %s/.sweeps)", who, bagnold.parallel.shard,
                        bagnold.parallel.shards, o.out, who, sweeps_opened, there, here, o.out), 4)
  end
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
  -- a directory whose runs are continued (o.append) holds runs by design
  local mode = (bagnold.resuming or shard or o.append) and "append" or o.overwrite and "update"
               or "new"
  -- the shards and ranks of one job share the directory's lock; anyone
  -- else writing there is refused at once (core/store/lock.c)
  -- a refusal (another writer, a file in the way) is the user's to act on,
  -- whole in its message: raised from the script's line, not this one's
  local ok, store = pcall(bagnold.open, o.out, mode,
                          {compact = o.compact, shared = shard or bagnold.parallel.ranks > 1})
  if not ok then error((tostring(store):gsub("^[^\n]-%.lua:%d+: ", "")), 0) end
  if shard then agree_with_shards(store, who, o) end
  return store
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
