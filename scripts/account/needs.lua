-- account/needs.lua — what would decide each inconclusive row of the
-- account (claims.lua), and its price in CPU-hours.
local bagnold = require "bagnold"

local M = {}

-- What would decide each inconclusive claim (issue 37 §4), from what its
-- row read: a row whose points are not steady needs them run on, another
-- window as long as the one they have; a row whose errors were too wide to
-- decide needs them f times smaller, f^2 times the strain (errors fall as
-- the window's square root once it is calibrated); a row that asked for a
-- point not there needs it run (3 runs, the grid's first chunk). The cost
-- in CPU-hours: each run's steps at the point's step, times the ns per
-- particle-step that bench/campaign_cost.lua timed at each rate (README).
-- A row over many points counts them all, so its cost is an upper bound.
local NS_PER_PARTICLE_STEP = {{1e-3, 17.7e-9}, {4e-4, 14.0e-9}, {1e-4, 7.8e-9}, {1e-5, 4.4e-9},
                              {1e-6, 5.1e-9}}
M.FAR = 10  -- errors to shrink by more than this: beyond any campaign's reach
local function ns_at(rate)
  local best = NS_PER_PARTICLE_STEP[1]
  for _, x in ipairs(NS_PER_PARTICLE_STEP) do
    if math.abs(math.log(x[1] / rate)) < math.abs(math.log(best[1] / rate)) then best = x end
  end
  return best[2]
end
local function strain_cost(N, rate, dt, runs, strain)
  return runs * strain / (rate * dt) * N * ns_at(rate) / 3600
end
local function first_chunk(rate) return rate < 5e-6 and 5 or 3 end
-- the strain a point's runs measured; files older than `measured` (NaN)
-- count as a first chunk
local function measured_of(p)
  return p.measured == p.measured and p.measured or first_chunk(p.rate)
end
-- a missing point costs its chain: the first chunk of each rung of part
-- grid's ladder down to its rate
local LADDER = {1e-3, 1e-4, 1e-5, 1e-6}
local function chain_cost(Q, rate)
  local dt, cost = bagnold.accurate_dt(Q), 0
  for _, r in ipairs(LADDER) do
    if r >= rate * (1 - 1e-9) then cost = cost + strain_cost(1024, r, dt, 3, first_chunk(r)) end
  end
  return cost
end

-- The rows' needs, cheapest first, and the points they want (wanted[key] =
-- {phi, Q, rate, tag, strain, ...}: the union): o.tag the grid judged,
-- o.fast the rung above it, o.peek(phi, Q, rate) a lookup that reads
-- nothing, o.relaxing(p) whether a point is not steady.
function M.price(rows, o)
  -- a point's tag as its runs carry it (the grid judged is untagged here, and
  -- the untagged grid of part=reduced is "grid-1e-4")
  local function runs_tag(p)
    if p.tag == nil then return o.tag ~= "none" and o.tag or "" end
    return p.tag == "grid-1e-4" and "" or p.tag
  end
  local need_rows, wanted = {}, {}  -- wanted[key] = {phi, Q, rate, tag, strain}: the points' union
  local function want(phi, Q, rate, strain, runs, dt, tag)
    local key = string.format("%g|%g|%g", phi, Q, rate)
    local w = wanted[key]
    if not w then
      w = {phi = phi, Q = Q, rate = rate, strain = 0, runs = runs, dt = dt, tag = tag, rows = 0,
           missing = not o.peek(phi, Q, rate)}
      wanted[key] = w
    end
    w.strain = math.max(w.strain, strain)
    w.rows = w.rows + 1
    return key
  end
  for _, r in ipairs(rows) do
    if r.verdict == "inconclusive" and not r.check then
      local n = r.needs
      local unsteady_pts, items, what = {}, {}, nil
      local judged = {}  -- the rungs the rows judge: not the seeds' rungs above them
      for _, p in ipairs(n.points) do
        if p.rate <= o.fast * (1 + 1e-9) then judged[#judged + 1] = p end
      end
      for _, p in ipairs(judged) do
        if o.relaxing(p) then unsteady_pts[#unsteady_pts + 1] = p end
      end
      local cost, keys, far = 0, {}, false
      local function add(p, strain, priced_only)  -- priced_only: not a point to run
        local runs = p.runs + (p.left_out or 0)
        cost = cost + strain_cost(p.N or 1024, p.rate, p.dt, runs, strain)
        if not priced_only then
          keys[#keys + 1] = want(p.phi, p.Q, p.rate, strain, runs, p.dt, runs_tag(p))
        end
        items[#items + 1] = string.format("φ %g Q %g %g", p.phi, p.Q, p.rate)
      end
      if #unsteady_pts > 0 then
        what = "steady runs: another window as long, at the points not steady"
        for _, p in ipairs(unsteady_pts) do add(p, measured_of(p)) end
      elseif n.factor > 1 and (#judged > 0 or n.factor > M.FAR) then
        far = n.factor > M.FAR  -- priced, but not a campaign's to run
        if far then
          local function times(x) return string.format(x < 1e6 and "%.0f" or "%.2g", x) end
          what = string.format("errors %s× smaller: beyond reach (%s× the strain)", times(n.factor),
                               times(n.factor ^ 2))
        else
          what = string.format("errors %.2g× smaller: %.2g× the strain", n.factor, n.factor ^ 2)
        end
        for _, p in ipairs(judged) do add(p, measured_of(p) * (n.factor ^ 2 - 1), far) end
      elseif #n.missing > 0 then
        what = "points not in the grid"
        for _, m in ipairs(n.missing) do
          local dt = bagnold.accurate_dt(m.Q)
          cost = cost + chain_cost(m.Q, m.rate)
          keys[#keys + 1] = want(m.phi, m.Q, m.rate, first_chunk(m.rate), 3, dt, o.tag)
          items[#items + 1] = string.format("φ %g Q %g %g (missing)", m.phi, m.Q, m.rate)
        end
      else
        what = r.decide and r.decide .. ": no price here"
               or "nothing this table can price (a rule in words, or no trace of what it read)"
      end
      need_rows[#need_rows + 1] = {row = r, what = what, items = items, cost = cost, keys = keys,
                                   far = far and #items > 0}
    end
  end
  -- an order for the data: the rows with something to run, cheapest first
  -- (rows decided per CPU-hour), each point's cost counted once, at the
  -- most strain any row wants of it
  table.sort(need_rows, function(x, y)
    local cx, cy = #x.keys > 0 and x.cost or math.huge, #y.keys > 0 and y.cost or math.huge
    if cx ~= cy then return cx < cy end
    return x.row.claim < y.row.claim
  end)
  local counted, cumulative = {}, 0
  for _, nr in ipairs(need_rows) do
    for _, key in ipairs(nr.keys) do
      if not counted[key] then
        counted[key] = true
        local w = wanted[key]
        cumulative = cumulative + (w.missing and chain_cost(w.Q, w.rate)
                                   or strain_cost(1024, w.rate, w.dt, w.runs, w.strain))
      end
    end
    nr.cumulative = #nr.keys > 0 and cumulative or nil
  end
  return need_rows, wanted
end

-- The union, for scripts/paper.lua part=needs: one line a point.
function M.write(path, wanted)
  local list = {}
  for _, w in pairs(wanted) do list[#list + 1] = w end
  table.sort(list, function(x, y)
    if x.rate ~= y.rate then return x.rate > y.rate end
    if x.phi ~= y.phi then return x.phi < y.phi end
    return x.Q < y.Q
  end)
  local f = assert(io.open(path, "w"))
  f:write("phi,Q,rate,tag,runs,strain,dt,cpu_h,rows\n")
  for _, w in ipairs(list) do
    f:write(string.format("%g,%g,%g,%s,%d,%.3g,%.6g,%.3g,%d\n", w.phi, w.Q, w.rate, w.tag, w.runs,
                          w.strain, w.dt, w.missing and chain_cost(w.Q, w.rate)
                            or strain_cost(1024, w.rate, w.dt, w.runs, w.strain), w.rows))
  end
  f:close()
end

return M
