-- account/reading.lua — the points the account's rows read (claims.lua),
-- and what each row read: its trace for the table of what would decide
-- the inconclusive rows.
local analysis = require "bagnold.analysis"

local M = {}
local points, slow  -- the grid judged and its rate (M.setup)

-- What a row read, for the account's last table (what would decide each
-- inconclusive row): the points pt() and sel() returned, the (phi, Q,
-- rate) asked for and missing, and by how much the errors that kept it
-- from deciding must shrink (need_precision). row() takes it and starts
-- afresh.
local reading
function M.fresh() reading = {points = {}, seen = {}, missing = {}, factor = 1} end
-- the reading so far, which row() takes before it starts afresh
function M.taken()
  local r = reading
  M.fresh()
  return r
end
function M.read_point(p)
  if p and not reading.seen[p] then
    reading.seen[p] = true
    reading.points[#reading.points + 1] = p
  end
end
function M.need_precision(f) if f == f and f > reading.factor then reading.factor = f end end
function M.sel(match, by)
  local list = analysis.select(points, match, by)
  for _, p in ipairs(list) do M.read_point(p) end
  return list
end
function M.pt(phi, Q, rate)
  local p = M.sel({phi = phi, Q = Q, rate = rate or slow})[1]
  if not p then reading.missing[#reading.missing + 1] = {phi = phi, Q = Q, rate = rate or slow} end
  return p
end
-- a lookup that no row's reading records: a scan for the point a row
-- will then read with pt()
function M.peek(phi, Q, rate)
  return analysis.select(points, {phi = phi, Q = Q, rate = rate or slow})[1]
end
-- the points a crossover fit stood on, read for the row that uses it
function M.read_fits(list)
  for _, f in ipairs(list) do
    if f and f.phi then M.sel({phi = f.phi, rate = f.rate or slow}) end
  end
end

-- the account's points and the rate judged, before any row reads
function M.setup(the_points, rate)
  points, slow = the_points, rate
  M.fresh()
end

return M
