-- paper.lua — the campaign that reproduces Vågberg, Olsson & Teitel (2017):
-- the data of every figure, in one results directory.
--
--   bagnold run -j 2 scripts/paper.lua                 the reduced campaign (default)
--   bagnold run -j 2 --resume scripts/paper.lua        carry on from what is there
--   bagnold run scripts/paper.lua size=paper out=DIR   the paper's own grid (a cluster's)
--   bagnold run scripts/paper.lua estimate=true        the cost only (and its short calibration)
--   bagnold run -j 2 --resume scripts/paper.lua part=rates   the campaign at the paper's rates
--                                                      (part=all: both; estimate=true: per rung)
--   bagnold run -j 2 --resume scripts/paper.lua part=finite  N = 4096 beside the grid (tag N4096)
--
-- Every chain is the paper's protocol: a random start sheared at the
-- largest rate, then a ladder down the rates, each rung seeded from the
-- final state of the rung above; the first half of every rung is discarded.
-- It farms with -j, under mpirun and with --shard like any sweep, and it
-- resumes bit for bit. Runs are written compact (no series; final states
-- in states/, not committed), so that the finished reduced campaign fits
-- in data/paper/; a chain whose earlier state is missing recomputes it.
--
-- The reduced grid, and what it cuts from the paper's:
--   N = 1024 as in the paper. phi: 7 values from 0.60 to 0.83 (the paper:
--   11, up to 0.835, where rates of 1e-6 are needed). Q: 9 values from 0.1
--   to 500, denser around the crossover Q* (the paper: about 12).
--   3 runs per point (the paper: 5).
--   Rates: a ladder 1e-3 -> 4e-4 -> 1e-4 at every phi, where the paper
--   shows 1e-5 (and 1e-6 at 0.60 and 0.835, and 1e-4..1e-6 at 0.78 for
--   Figs. 11-13). Our slowest rate is 10x the paper's: a 1e-5 rung costs
--   10x per strain, and Q = 500 alone (dt = 0.001) would take the whole
--   budget. The rung at 4e-4 is 4x faster than the one at 1e-4, so every
--   phi and Q has the pair the hard-core test needs (rates at least 3x
--   apart agreeing within errors); the three rates at phi = 0.78 give
--   Figs. 11-13 one decade of rate where the paper has two.
--   Strains: 4 at 1e-3 and 4e-4; at 1e-4, 8 for Q < 50 and 4 for Q >= 50
--   (the paper: 4 to 100 at 1e-5, the longest at intermediate Q). Q >= 50
--   got the shorter runs because it costs most per strain (dt = 0.5/Q). That
--   was a mistake at Q = 500: nearly elastic disks lose 0.7% of their
--   energy per collision and relax slowest, and its runs were still
--   relaxing when they ended (scripts/steady.lua; doc/REPRODUCTION_1e-4.md).
--   Q = 50 is steady.
--   The Delta t check: phi = 0.78, Q = 1 and 50 (below and above Q*),
--   the whole ladder again at half the heuristic step (tag dthalf).
--
-- Two supplements, added after the first campaign's account showed where
-- its hard-core test could not decide (doc/REPRODUCTION_1e-4.md, causes A, C):
--   tag slow: at phi = 0.80, 0.82, 0.83, where B still rose from 4e-4 to
--   1e-4, the ladder goes on to 3e-5 (4 strain a rung), at a small and a
--   large Q (0.1 and 50), so that the test compares 1e-4 with 3e-5 there.
--   tag long: phi = 0.78, Q = 500 with 16 strain at 4e-4 and 1e-4, four
--   times the main grid's, to see whether Q = 500 agrees across rates once
--   its runs are steady. All phi at 16 strain would be some 8 CPU-hours,
--   beyond the reduced budget; 0.78 is the phi of Figs. 10-13. They did not
--   agree (4e-4 below 1e-4 by a quarter), so the ladder goes on to 3e-5
--   (8 strain), to see whether 1e-4 is the hard-core limit at Q = 500.
--   tag denseQ: phi = 0.78 gets the paper's three other values of Q (0.2,
--   100, 200; the main grid's protocol), so that Q* there is fitted on the
--   paper's 12 values of Q as well as on our 9: whether the grid is what
--   keeps Q*(0.78) from the paper's 7.35.
--
-- part = rates: the campaign at the paper's own rates (issue 26 §1). The
-- part above stays as it was, bit for bit, and is the default; this one
-- adds 924 runs, tagged paper-rates (names end in _paper-rates), to the
-- same directory. 216 new chains, 3 runs per point:
--   1e-5 at every (phi, Q) of the reduced grid, and at phi = 0.835 (the
--   paper's largest), each chain 1e-3 -> 4e-4 -> 1e-4 -> 1e-5;
--   1e-6 below it at phi = 0.60 and 0.835 for Q <= 10 (the paper's solid
--   symbols, Figs. 1-4), and at phi = 0.78 for Q <= 50 (Figs. 11-13 at
--   1e-4, 1e-5 and 1e-6).
-- Seeds. The committed 1e-4 states are not stored (compact runs), and a
-- chain of the main grid rebuilt to seed 1e-5 would recompute its upper
-- rungs at the paper's step, 10.5x finer at Q = 500. So every chain here
-- is new, under the accurate step from its random start, and writes its
-- own 1e-3, 4e-4 and 1e-4 rungs (compact, like the rest): those are the
-- seeds of its slow rungs, and they give the hard-core test 1e-4 against
-- 1e-5 (and 1e-5 against 1e-6) at one step rule, within one chain.
-- Step. dt = "accurate" everywhere (recorded in every run as dt_rule):
-- doc/DT.md validates it at every Q used here (the reduced grid's; at
-- Q = 0.1 and 0.5 it is the paper's step anyway). phi = 0.835 lies 0.005
-- beyond the table's densest row (0.83, where all nine Q agree); the rule
-- is a bound on each two-body contact, whatever phi. The paper's Q = 0.2,
-- 100 and 200 are not in the table, so Figs. 11-13 get the reduced grid's
-- 9 values of Q at 1e-5 (denseQ keeps the other three at 1e-4).
-- Steady and errors. Every rung measures with discard = "auto" (Chodera's
-- largest effective sample) to a target of 5% relative error per run in
-- B_p and B_sigma (3 runs: some 3% a point), in chunks, up to max_strain;
-- a window the detector finds still relaxing meets no target, so such a
-- run goes on to its max_strain, and one that ends there unsteady says
-- so (steady = 0, and "not steady" in the report below); one that runs
-- out of strain before its errors are met says "target missed". Nowhere
-- is a fixed half kept where the detector disagrees. Strain per rung (first chunk / most):
--   1e-3 and 4e-4: 3 / 3 (seeds; one chunk, so the target is not sought)
--   1e-4: 3 / 9; Q = 500: 6 / 12 (cause A: Q = 500 relaxes slowest, and
--         its 1e-4 state seeds the 1e-5 rung; under the accurate step
--         its strain costs a tenth of the paper's step's, 3x Q = 50's)
--   1e-5: 2 / 6; Q = 500: 3 / 6 (the paper: 4 to 100)
--   1e-6: 0.4 / 1.2 (the paper: 0.12 to 10)
-- (A first try with 1.5 / 3 at 1e-5 found phi = 0.60, Q = 0.1 not steady
-- at any rung, the banding of cause B: hence the longer most.)
-- Cost (`bagnold run --resume scripts/paper.lua part=rates estimate=true`
-- prints it per rung; CPU-hours, -j 1, expected from the first chunk / at
-- most, every run to its max_strain; the calibration moves some 20% with
-- the machine's load):
--   1e-3    216 runs   0.05-0.07 h
--   4e-4    216 runs   0.13-0.18 h
--   1e-4    216 runs   0.7-0.85 / 1.7-2.1 h
--   1e-5    216 runs   4.2 / 10.8 h (Q = 500 and Q = 0.1 are half of it:
--                                    dt 0.0105 and 0.02)
--   1e-6     60 runs   1.2-1.8 / 3.7-4.4 h
--   in all  924 runs   6.2 / 16.1 h by the estimate.
-- The estimate overstates the slow rungs: it calibrates at 1e-4, where
-- the disks move farther per step and the neighbour list is rebuilt more
-- often. Timed at the rung's own rate (bench/rate_cost.lua), a
-- particle-step costs 1.6-4.3x less than calibrated at 1e-5 and 1.9-2.5x
-- less at 1e-6 (phi 0.60-0.835, Q 0.1-500), and the first 1e-5 runs (phi
-- 0.60, Q 0.1) ran 3.8x faster than calibrated. Divided by the smallest
-- of those, 1.6: some 4 CPU-hours expected and 10 at most, within the 15
-- allowed. What it took (`bagnold run bench/campaign_cost.lua time=true`:
-- each committed run's steps, at the ns per particle-step timed at each
-- phi and rate on the project's 2-core machine, quiet):
--   1e-3    216 runs   1.90e10 particle-steps   17.7 ns   0.09 h
--   4e-4    216 runs   4.74e10                  14.0 ns   0.18 h
--   1e-4    216 runs   4.73e11                   7.8 ns   1.03 h
--   1e-5    216 runs   3.53e12                   4.4 ns   4.34 h
--   1e-6     60 runs   1.39e12                   5.1 ns   1.94 h
--   in all  924 runs   5.46e12                            7.6 CPU-hours
-- (most runs went to their max_strain: a window the detector finds
-- relaxing meets no target). It ran over four sittings at nice 19.
-- What it cuts from the paper's grid, and why:
--   phi: the reduced grid's 7 and 0.835 (the paper: 11; 0.65, 0.74, 0.76,
--   0.81 are left out: a phi's 1e-5 rung costs 0.36 h, at most 0.86 h,
--   on average, and the Q* fits have 8 phi).
--   Q: the reduced grid's 9 (the paper: 12; see Step). 3 runs (the paper:
--   5): the target errors stand in for the two more runs, which would
--   cost 5/3 of it all.
--   1e-6 at phi = 0.78 stops at Q = 50 (above Q* ~ 7, so Figs. 11-13 see
--   both sides of the crossover): Q = 500 there costs 10x per strain what
--   it does at 1e-5, and it relaxes over several strain (cause A), more
--   than the 1.2 a 1e-6 rung can afford; Q = 100 and 200 are not in the
--   step's validation. Figs. 11-13 at 1e-6 thus cover 0.1 <= Q <= 50.
--   Strains at 1e-5 and 1e-6 are at the low end of the paper's: the
--   detector and the target, not a guess, say whether they were enough.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local a = bagnold.args{size = "reduced", part = "reduced", out = "data/paper", estimate = false,
                       needs = "doc/REPRODUCTION_needs.csv", round = 1}
local N = 1024

-- the reduced grid's strain per rung (its supplement denseQ takes the same)
local function reduced_strain(rate, Q)
  if rate > 2e-4 then return 4 end
  return Q >= 50 and 4 or 8
end

local grids = {
  reduced = {
    phi = {0.60, 0.70, 0.75, 0.78, 0.80, 0.82, 0.83},
    Q = {0.1, 0.5, 1, 2, 5, 10, 20, 50, 500},
    runs = 3,
    ladders = {{phi = "all", rates = {1e-3, 4e-4, 1e-4}}},
    strain = reduced_strain,
    supplements = {
      {N = N, phi = {0.80, 0.82, 0.83}, Q = {0.1, 50}, rates = {1e-3, 4e-4, 1e-4, 3e-5},
       runs = 3, strain = 4, seed = 200, tag = "slow"},
      {N = N, phi = 0.78, Q = 500, rates = {1e-3, 4e-4, 1e-4, 3e-5}, runs = 3, seed = 300,
       tag = "long", strain = function(rate) return rate > 5e-4 and 4 or rate > 5e-5 and 16 or 8 end},
      {N = N, phi = 0.78, Q = {0.2, 100, 200}, rates = {1e-3, 4e-4, 1e-4}, runs = 3, seed = 400,
       tag = "denseQ", strain = reduced_strain},
    },
  },
  paper = {
    phi = {0.60, 0.65, 0.70, 0.74, 0.76, 0.78, 0.80, 0.81, 0.82, 0.83, 0.835},
    Q = {0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500},
    runs = 5,
    ladders = {{phi = {0.60, 0.78, 0.835}, rates = {1e-4, 1e-5, 1e-6}},
               {phi = "rest", rates = {1e-4, 1e-5}}},
    strain = function(rate, Q)
      local middle = Q >= 0.5 and Q <= 10  -- the slowest to relax
      if rate > 5e-5 then return 4 end
      if rate > 5e-6 then return middle and 40 or 10 end
      return middle and 4 or 1
    end,
  },
}
local g = grids[a.size]
if not g then error("paper.lua: size must be 'reduced' or 'paper', got '" .. a.size .. "'", 0) end
local parts = {reduced = {reduced = true}, rates = {rates = true}, finite = {finite = true},
               grid = {grid = true}, needs = {needs = true}, all = {reduced = true, rates = true}}
local part = parts[a.part]
if not part then
  error("paper.lua: part must be 'reduced', 'rates', 'grid', 'needs', 'finite' or 'all', got '"
        .. a.part .. "'", 0)
end
if (part.rates or part.grid) and a.size ~= "reduced" then
  error("paper.lua: part = '" .. a.part .. "' goes with the reduced grid's directory "
        .. "(size = 'reduced')", 0)
end

-- part = "rates": the campaign at the paper's rates (the header says why
-- each choice). Every chain is new, under the accurate step, and writes
-- its own upper rungs (compact, tagged) as the seeds of its slow ones.
local TAG = "paper-rates"
local R5 = {1e-3, 4e-4, 1e-4, 1e-5}
local R6 = {1e-3, 4e-4, 1e-4, 1e-5, 1e-6}
-- a rung's first chunk, and the most it may grow to under the target
local function rates_strain(rate, Q)
  if rate > 2e-4 then return 3 end                       -- 1e-3, 4e-4: the seeds
  if rate > 5e-5 then return Q >= 500 and 6 or 3 end    -- 1e-4
  if rate > 5e-6 then return Q >= 500 and 3 or 2 end    -- 1e-5
  return 0.4                                              -- 1e-6
end
local function rates_max_strain(rate, Q)
  if rate > 2e-4 then return 3 end
  if rate > 5e-5 then return Q >= 500 and 12 or 9 end
  if rate > 5e-6 then return 6 end
  return 1.2
end
local function rates_sweep(phi, Q, rates, seed)
  return {N = N, phi = phi, Q = Q, rates = rates, runs = 3, seed = seed, tag = TAG,
          dt = "accurate", strain = rates_strain,
          measure = {discard = "auto", target = {Bp = 0.05, Bs = 0.05},
                     max_strain = rates_max_strain}}
end
local Q6 = {0.1, 0.5, 1, 2, 5, 10}  -- the paper's solid symbols, Figs. 1-4: Q <= 10
local rates_sweeps = {
  rates_sweep({0.60, 0.835}, Q6, R6, 600),
  rates_sweep(0.78, {0.1, 0.5, 1, 2, 5, 10, 20, 50}, R6, 601),  -- Figs. 11-13
  rates_sweep({0.60, 0.835}, {20, 50, 500}, R5, 602),
  rates_sweep(0.78, 500, R5, 603),
  rates_sweep({0.70, 0.75, 0.80, 0.82, 0.83}, grids.reduced.Q, R5, 604),
}

-- part = grid: the paper's whole grid at its rates, measured under the
-- calibrated errors (doc/ERRORS.md; issue 34 §9, issue 37 §3). Tag grid.
-- Every chain is new: the detector and the errors of part rates' runs
-- changed, so their windows and lengths would, and with them every seed
-- below. 11 phi x 12 Q at 1e-5, 3 runs a point, each chain a random start
-- at 1e-3 (its transient discarded by the detector), 1e-4, 1e-5; at phi =
-- 0.60, 0.78 and 0.835 and Q <= 10 on to 1e-6 (the paper's solid symbols
-- and Figs. 11-13), 5 strain there (the paper: 0.12 to 10). dt =
-- "accurate" everywhere (doc/DT.md validates it at all 12 Q; at Q = 100
-- and 200 at phi 0.78 alone). 4e-4 is left out: the detector finds the
-- end of a 10x faster rung's transient (doc/ERRORS.md, real starts), and
-- the hard-core test compares 1e-4 with 1e-5 and 1e-5 with 1e-6.
-- Strain per rung (first chunk / most, to a 5% target per run in B_p and
-- B_sigma, the detector's window):
--   1e-3: 3 / 3; 1e-4: 3 / 6, Q >= 100: 6 / 12 (cause A: slowest to relax)
--   1e-5: 3 / 16 for 0.5 <= Q <= 10 (the paper's longest runs there, and
--         the cheapest: dt ~ 0.1), 3 / 8 elsewhere
--   1e-6: 5 / 5 (one chunk: issue 37 asks 5 strain, and a strain there
--         costs 10x one at 1e-5)
-- Beside it, tag grid-dthalf: phi 0.78, Q 50 and 500, three chains of
-- their own (independent of the grid's, as the z test wants them) at half
-- the accurate step, the Delta t check at the judged rate (issue 37 §5),
-- where the accurate step departs most from the paper's (3.2x, 10.5x).
-- Cost: 1269 runs. From each rung's steps (first chunk / most) at the ns
-- per particle-step bench/campaign_cost.lua timed for part rates (17.7,
-- 7.8, 4.4 and 5.1 ns at 1e-3, 1e-4, 1e-5, 1e-6; the 1e-4 and 1e-5 rungs
-- 10-15% faster since issue 36's list):
--   1e-3   396 runs   0.2 h
--   1e-4   396 runs   1.2 / 2.3 h
--   1e-5   396 runs   4.1 / 12.5 h (the most strain in effect 6 and 15:
--                                    chunks of 3 that stay within 8 and 16)
--   1e-6    63 runs   8.4 h (one chunk)
--   and tag grid-dthalf's 18 runs (6 chains)
--   in all 1269 runs  14 / 23 h
-- The first 1e-6 runs ran at 1.8, 3.8 and 13 ns per particle-step at phi
-- 0.60, 0.78 and 0.835 (Q = 0.1, their thermo lines), where 5.1 was
-- assumed: the 1e-6 rung is more like 11 h, the whole 16 / 26 h.
-- `bagnold run --resume scripts/paper.lua part=grid estimate=true` prints
-- what is left (it calibrates at 1e-4 and overstates the slow rungs: 38 /
-- 67 h for the whole).
local GRID_TAG = "grid"
local G5 = {1e-3, 1e-4, 1e-5}
local G6 = {1e-3, 1e-4, 1e-5, 1e-6}
local function grid_strain(rate, Q)
  if rate > 5e-4 then return 3 end
  if rate > 5e-5 then return Q >= 100 and 6 or 3 end
  if rate > 5e-6 then return 3 end
  return 5
end
local function grid_max_strain(rate, Q)
  if rate > 5e-4 then return 3 end
  if rate > 5e-5 then return Q >= 100 and 12 or 6 end
  if rate > 5e-6 then return (Q >= 0.5 and Q <= 10) and 16 or 8 end
  return 5
end
local function grid_sweep(phi, Q, rates, seed, tag, dt)
  return {N = N, phi = phi, Q = Q, rates = rates, runs = 3, seed = seed, tag = tag or GRID_TAG,
          dt = dt or "accurate", strain = grid_strain,
          measure = {discard = "auto", target = {Bp = 0.05, Bs = 0.05},
                     max_strain = grid_max_strain}}
end
local SLOWEST = {0.60, 0.78, 0.835}
local grid_rest = {}
for _, phi in ipairs(grids.paper.phi) do
  if phi ~= 0.60 and phi ~= 0.78 and phi ~= 0.835 then grid_rest[#grid_rest + 1] = phi end
end
local grid_sweeps = {
  grid_sweep(SLOWEST, {0.1, 0.2, 0.5, 1, 2, 5, 10}, G6, 800),  -- the longest chains first
  grid_sweep(SLOWEST, {20, 50, 100, 200, 500}, G5, 801),
  grid_sweep(grid_rest, grids.paper.Q, G5, 802),
  grid_sweep(0.78, {50, 500}, G5, 803, "grid-dthalf",
             function(Q) return bagnold.accurate_dt(Q) / 2 end),
}

-- part = needs: the data the account says would decide its inconclusive
-- rows (scripts/claims.lua writes them to doc/REPRODUCTION_needs.csv: a
-- point, its tag and the strain more it needs), run as the account says:
-- every run of each point continued from its final state by that strain
-- (bagnold.continuation: NAME_more1, joining the point), not its chain
-- recomputed. round = 2 continues the first round's continuations, after
-- the account is regenerated on them. The states are those the campaign
-- left in data/paper/states (not committed: a fresh clone has none, and
-- must run the campaign first).
local function needs_runs()
  local f = io.open(a.needs)
  if not f then
    error(string.format("paper.lua: part = 'needs' reads %s, which is not there: run "
                        .. "scripts/claims.lua first", a.needs), 0)
  end
  local header = f:read("l")
  if header ~= "phi,Q,rate,tag,runs,strain,dt,cpu_h,rows" then
    f:close()
    error(string.format("paper.lua: %s does not start with the account's header", a.needs), 0)
  end
  local wanted = {}
  for line in f:lines() do
    local phi, Q, rate, tag, _, strain = line:match("^([^,]+),([^,]+),([^,]+),([^,]*),([^,]+),([^,]+)")
    if not phi then f:close(); error("paper.lua: " .. a.needs .. ": a line unread: " .. line, 0) end
    wanted[#wanted + 1] = {phi = tonumber(phi), Q = tonumber(Q), rate = tonumber(rate),
                           tag = tag ~= "" and tag or nil, strain = tonumber(strain)}
  end
  f:close()
  local close = function(x, y) return math.abs(x - y) <= 1e-9 * math.abs(y) end
  local reader = bagnold.open(a.out)
  local list = {}
  for _, r in ipairs(reader:runs()) do
    if not rawget(r, "continues") then  -- a record field of continuations alone
      for _, w in ipairs(wanted) do
        if r.tag == w.tag and close(r.phi, w.phi) and close(r.Q, w.Q) and close(r.rate, w.rate)
           and not r.pressure and (r.model or "") == "" then
          list[#list + 1] = {name = r.name, strain = w.strain}
          w.matched = true
        end
      end
    end
  end
  reader:close()
  for _, w in ipairs(wanted) do  -- a point not there needs its chain: a campaign's work
    if not w.matched then
      io.write(string.format("part = needs: phi %g, Q %g, rate %g (tag %s) has no runs in %s to "
                             .. "continue: run its chain (part=grid) first\n", w.phi, w.Q, w.rate,
                             w.tag or "none", a.out))
    end
  end
  return list, #wanted
end
if part.needs then
  local list, points_wanted = needs_runs()
  io.write(string.format("part = needs: %d runs of %d points from %s, round %d\n", #list,
                         points_wanted, a.needs, a.round))
  io.stdout:flush()
  protocol.continue_runs{out = a.out, runs = list, round = math.tointeger(a.round) or a.round,
                         measure = {discard = "auto"}, checkpoint = {wall = 120}}
  return
end

-- part = finite: the finite-size check (issue 26 §4): N = 4096 at phi = 0.78
-- and 0.80, Q = 1 and 50 (below and above Q*), with the reduced grid's
-- ladder and protocol (tag N4096), against the grid's N = 1024 at 1e-4.
local size_sweeps = {
  {N = 4096, phi = {0.78, 0.80}, Q = {1, 50}, rates = {1e-3, 4e-4, 1e-4}, runs = 3, seed = 700,
   tag = "N4096", strain = reduced_strain},
}

-- the sweeps: the grid's ladders, and the Delta t check
local sweeps = {}
local claimed = {}
for k, ladder in ipairs(g.ladders) do
  local phis = {}
  for _, phi in ipairs(g.phi) do
    local listed = ladder.phi == "all"
    if type(ladder.phi) == "table" then
      for _, p in ipairs(ladder.phi) do listed = listed or p == phi end
    end
    if ladder.phi == "rest" then listed = not claimed[phi] end
    if listed then phis[#phis + 1] = phi; claimed[phi] = true end
  end
  sweeps[#sweeps + 1] = {N = N, phi = phis, Q = g.Q, rates = ladder.rates, runs = g.runs,
                         strain = g.strain, seed = k}
end
local main_rates = g.ladders[#g.ladders].rates
sweeps[#sweeps + 1] = {N = N, phi = 0.78, Q = {1, 50}, rates = main_rates, runs = g.runs,
                       strain = g.strain, seed = 100, tag = "dthalf",
                       dt = function(Q) return bagnold.default_dt(Q) / 2 end}
for _, s in ipairs(g.supplements or {}) do sweeps[#sweeps + 1] = s end

-- the cost, before anything is simulated: the steps of every chain, each
-- timed by a short calibration here, part by part (under --estimate the
-- host prints the total after them)
local estimate = require "bagnold.estimate"
local cores = math.max(bagnold.parallel.jobs, bagnold.parallel.ranks, 2)
local chosen, all = {}, {}
if part.reduced then chosen[#chosen + 1] = {name = "size = " .. a.size, sweeps = sweeps} end
if part.rates then chosen[#chosen + 1] = {name = "part = rates", sweeps = rates_sweeps} end
if part.finite then chosen[#chosen + 1] = {name = "part = finite", sweeps = size_sweeps} end
if part.grid then chosen[#chosen + 1] = {name = "part = grid", sweeps = grid_sweeps} end

-- under estimate=true, what each rung of part rates costs, the whole
-- design (not only what is left): its first chunk, and at most max_strain
local function rung_costs()
  for _, rate in ipairs(R6) do
    for _, s in ipairs(rates_sweeps) do
      local listed = false
      for _, r in ipairs(s.rates) do listed = listed or r == rate end
      for _, c in ipairs(listed and protocol.chains(s) or {}) do
        local dt = bagnold.accurate_dt(c.Q)
        estimate.add(N, c.phi, c.Q, math.ceil(rates_strain(rate, c.Q) / (rate * dt)), 1, dt,
                     math.ceil(rates_max_strain(rate, c.Q) / (rate * dt)))
      end
    end
    io.write(string.format("part = rates, the rung at %g (whole, with -j 1 the CPU time):\n",
                           rate))
    io.stdout:flush()
    estimate.report(cores)
    estimate.reset()
  end
end
if part.rates and a.estimate then rung_costs() end

for _, c in ipairs(chosen) do
  for _, s in ipairs(c.sweeps) do
    protocol.estimate(s, a.out, true)  -- resuming: what is left
    all[#all + 1] = s
  end
  io.write(string.format("paper campaign (%s):\n", c.name))
  io.stdout:flush()
  estimate.report(cores)
  estimate.reset()
end
if #chosen > 1 and not bagnold.estimating then
  for _, s in ipairs(all) do protocol.estimate(s, a.out, true) end
  io.write("paper campaign, in all:\n")
  io.stdout:flush()
  estimate.report(cores)
  estimate.reset()
end
if a.estimate and not bagnold.estimating then return end

local result = protocol.campaign(all, {out = a.out, compact = true,
                                       checkpoint = {wall = 120}})

-- part rates: per point its slowest rungs, whether every run was steady
-- and met its target, and the hard-core test between neighbouring rungs
local function z_of(p1, p2, k)
  return (p1[k] - p2[k]) / math.sqrt(p1.err[k] ^ 2 + p2.err[k] ^ 2)
end
local function report_rates()
  local by = {}
  for _, p in ipairs(result.points) do
    if p.tag == TAG then by[string.format("%g|%g|%g", p.phi, p.Q, p.rate)] = p end
  end
  io.write(string.format("\npart rates (tag %s): Bp, Bs at each rate; 'not steady' where a "
                         .. "run's detector found it relaxing, 'target missed' where one "
                         .. "ended at max_strain first\n", TAG))
  for _, s in ipairs(rates_sweeps) do
    for _, c in ipairs(protocol.chains(s)) do
      if c.run == 1 then
        for k = 3, #s.rates do  -- 1e-4 and below
          local p = by[string.format("%g|%g|%g", c.phi, c.Q, s.rates[k])]
          local up = by[string.format("%g|%g|%g", c.phi, c.Q, s.rates[k - 1])]
          if p then
            local z = up and string.format("  vs %g: z Bp %+.1f Bs %+.1f", up.rate,
                                           z_of(up, p, "Bp"), z_of(up, p, "Bs")) or ""
            io.write(string.format("phi %-5g Q %-4g rate %-6g Bp %.4g ± %.2g  Bs %.4g ± %.2g"
                                   .. "%s%s%s\n", c.phi, c.Q, p.rate, p.Bp, p.err.Bp, p.Bs,
                                   p.err.Bs, z, p.steady < 1 and string.format(
                                     "  not steady (%d of %d runs)",
                                     math.floor((1 - p.steady) * p.runs + 0.5), p.runs) or "",
                                   p.target_met < 1 and "  target missed" or ""))
          end
        end
      end
    end
  end
end
if part.rates and not bagnold.estimating then report_rates() end
if not part.reduced then return end

-- what it measured: the points at the slowest rate, then the two checks
local function row(p, keys)
  local out = {}
  for _, k in ipairs(keys) do
    out[#out + 1] = string.format("%.4g ± %.2g", p[k], p.err[k])
  end
  return table.concat(out, "  ")
end
local slow = main_rates[#main_rates]
local keys = {"Bp", "Bs", "mu", "Bp_kin", "Z", "tau_dur"}
io.write(string.format("\n%-6s %-6s %-8s  %s\n", "phi", "Q", "rate", table.concat(keys, " / ")))
for _, p in ipairs(result.points) do
  if p.rate == slow and not p.tag then
    io.write(string.format("%-6g %-6g %-8g  %s\n", p.phi, p.Q, p.rate, row(p, keys)))
  end
end

-- the hard-core limit: the two slowest rates, at least 3x apart, agree?
local function z(a1, a2, k)
  return (a1[k] - a2[k]) / math.sqrt(a1.err[k] ^ 2 + a2.err[k] ^ 2)
end
local function find(phi, Q, rate, tag)
  for _, p in ipairs(result.points) do
    if p.phi == phi and p.Q == Q and p.rate == rate and p.tag == tag then return p end
  end
end
local fast = main_rates[#main_rates - 1]
io.write(string.format("\nhard-core limit: B at rate %g against %g (z = difference / "
                       .. "combined error)\n", fast, slow))
for _, phi in ipairs(g.phi) do
  for _, Q in ipairs(g.Q) do
    local p1, p2 = find(phi, Q, fast), find(phi, Q, slow)
    if p1 and p2 then
      io.write(string.format("phi %-5g Q %-5g  Bp %.4g / %.4g (z %+.1f)  Bs %.4g / %.4g (z %+.1f)\n",
                             phi, Q, p1.Bp, p2.Bp, z(p1, p2, "Bp"), p1.Bs, p2.Bs, z(p1, p2, "Bs")))
    end
  end
end
for _, s in ipairs(g.supplements or {}) do  -- the supplements' two slowest rates
  local r1, r2 = s.rates[#s.rates - 1], s.rates[#s.rates]
  io.write(string.format("\nhard-core limit, supplement %s: B at rate %g against %g\n", s.tag,
                         r1, r2))
  for _, phi in ipairs(type(s.phi) == "table" and s.phi or {s.phi}) do
    for _, Q in ipairs(type(s.Q) == "table" and s.Q or {s.Q}) do
      local p1, p2 = find(phi, Q, r1, s.tag), find(phi, Q, r2, s.tag)
      if p1 and p2 then
        io.write(string.format("phi %-5g Q %-5g  Bp %.4g / %.4g (z %+.1f)  Bs %.4g / %.4g "
                               .. "(z %+.1f)\n", phi, Q, p1.Bp, p2.Bp, z(p1, p2, "Bp"), p1.Bs,
                               p2.Bs, z(p1, p2, "Bs")))
      end
    end
  end
end
io.write("\nDelta t: the heuristic step against half of it, at the slowest rate\n")
for _, Q in ipairs{1, 50} do
  local p1, p2 = find(0.78, Q, slow), find(0.78, Q, slow, "dthalf")
  if p1 and p2 then
    io.write(string.format("phi 0.78 Q %-3g  dt %g: Bp %.4g ± %.2g   dt %g: Bp %.4g ± %.2g  (z %+.1f)\n",
                           Q, p1.dt, p1.Bp, p1.err.Bp, p2.dt, p2.Bp, p2.err.Bp, z(p1, p2, "Bp")))
  end
end
