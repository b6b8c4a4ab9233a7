-- paper.lua — the campaign that reproduces Vågberg, Olsson & Teitel (2017):
-- the data of every figure, in one results directory.
--
--   bagnold run -j 2 scripts/paper.lua                 the reduced campaign (default)
--   bagnold run -j 2 --resume scripts/paper.lua        carry on from what is there
--   bagnold run scripts/paper.lua size=paper out=DIR   the paper's own grid (a cluster's)
--   bagnold run scripts/paper.lua estimate=true        the cost only (and its short calibration)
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
--   Figs. 10-12). Our slowest rate is 10x the paper's: a 1e-5 rung costs
--   10x per strain, and Q = 500 alone (dt = 0.001) would take the whole
--   budget. The rung at 4e-4 is 4x faster than the one at 1e-4, so every
--   phi and Q has the pair the hard-core test needs (rates at least 3x
--   apart agreeing within errors); the three rates at phi = 0.78 give
--   Figs. 10-12 one decade of rate where the paper has two.
--   Strains: 4 at 1e-3 and 4e-4; at 1e-4, 8 for Q < 50 and 4 for Q >= 50
--   (the paper: 4 to 100 at 1e-5, the longest at intermediate Q). Q >= 50
--   got the shorter runs because it costs most per strain (dt = 0.5/Q). That
--   was a mistake at Q = 500: nearly elastic disks lose 0.7% of their
--   energy per collision and relax slowest, and its runs were still
--   relaxing when they ended (scripts/steady.lua; doc/REPRODUCTION.md).
--   Q = 50 is steady.
--   The Delta t check: phi = 0.78, Q = 1 and 50 (below and above Q*),
--   the whole ladder again at half the heuristic step (tag dthalf).
--
-- Two supplements, added after the first campaign's account showed where
-- its hard-core test could not decide (doc/REPRODUCTION.md, causes A, C):
--   tag slow: at phi = 0.80, 0.82, 0.83, where B still rose from 4e-4 to
--   1e-4, the ladder goes on to 3e-5 (4 strain a rung), at a small and a
--   large Q (0.1 and 50), so that the test compares 1e-4 with 3e-5 there.
--   tag long: phi = 0.78, Q = 500 with 16 strain at 4e-4 and 1e-4, four
--   times the main grid's, to see whether Q = 500 agrees across rates once
--   its runs are steady. All phi at 16 strain would be some 8 CPU-hours,
--   beyond the reduced budget; 0.78 is the phi of Figs. 9-12. They did not
--   agree (4e-4 below 1e-4 by a quarter), so the ladder goes on to 3e-5
--   (8 strain), to see whether 1e-4 is the hard-core limit at Q = 500.
--   tag denseQ: phi = 0.78 gets the paper's three other values of Q (0.2,
--   100, 200; the main grid's protocol), so that Q* there is fitted on the
--   paper's 12 values of Q as well as on our 9: whether the grid is what
--   keeps Q*(0.78) from the paper's 7.35.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local a = bagnold.args{size = "reduced", out = "data/paper", estimate = false}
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
-- timed by a short calibration here (under --estimate the host prints it)
if not bagnold.estimating then
  local estimate = require "bagnold.estimate"
  for _, s in ipairs(sweeps) do protocol.estimate(s, a.out, true) end  -- resuming: what is left
  io.write(string.format("paper campaign (size = %s):\n", a.size))
  io.stdout:flush()
  estimate.report(math.max(bagnold.parallel.jobs, bagnold.parallel.ranks, 2))
  estimate.reset()
  if a.estimate then return end
end

local result = protocol.campaign(sweeps, {out = a.out, compact = true,
                                          checkpoint = {wall = 120}})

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
