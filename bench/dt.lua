-- dt.lua — the cost of one rung of the reduced grid under each step rule
-- and each discard:
-- particle-steps, and CPU-hours from bagnold.estimate's calibration (the
-- one `bagnold run --estimate` uses), nothing simulated beyond it.
--
--   bagnold run bench/dt.lua [rate=1e-5] [runs=3]
--
-- The rung: scripts/paper.lua's reduced grid (N = 1024, 7 phi x 9 Q, `runs`
-- runs a point) at `rate`, with its strain per rung (8 for Q < 50, 4 for
-- Q >= 50), each chain timed at its own step: a coarser step rebuilds the
-- neighbour list more often, so CPU-hours are not particle-steps alone.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local estimate = require "bagnold.estimate"

local a = bagnold.args{rate = 1e-5, runs = 3}
local PHI = {0.60, 0.70, 0.75, 0.78, 0.80, 0.82, 0.83}
local QS = {0.1, 0.5, 1, 2, 5, 10, 20, 50, 500}
local RULES = {"paper", "accurate"}
local function strain(rate, Q) return (rate > 2e-4 or Q >= 50) and 4 or 8 end
local function half_strain(rate, Q) return strain(rate, Q) / 2 end

-- The second axis: how much of each run is discarded, and how long it
-- runs. At a fixed strain the automatic discard costs what the fixed half
-- does (it only chooses the window); measured to a target, a run costs at
-- least its first chunk (here half the rung's strain) and at most its
-- max_strain (twice it): both are printed, the truth lies between.
local DISCARDS = {{name = "fixed 0.5", measure = {discard = 0.5}},
                  {name = "auto", measure = {discard = "auto"}},
                  {name = "auto+tgt", half = true,
                   measure = {discard = "auto", target = {Bp = 0.02},
                              max_strain = function(rate, Q) return 2 * strain(rate, Q) end}}}

io.write(string.format("one rung at rate %g: N = 1024, %d phi x %d Q, %d runs a point\n\n",
                       a.rate, #PHI, #QS, a.runs))
io.write(string.format("%-10s %-10s %16s %12s %10s %14s\n", "dt rule", "discard",
                       "particle-steps", "CPU-hours", "vs paper", "at most (h)"))
local base
for _, d in ipairs(DISCARDS) do
  for _, rule in ipairs(RULES) do
    estimate.reset()
    protocol.estimate{N = 1024, phi = PHI, Q = QS, rates = {a.rate}, runs = a.runs,
                      strain = d.half and half_strain or strain, measure = d.measure, dt = rule}
    local r = estimate.report(2)
    base = base or r
    io.write(string.format("%-10s %-10s %16.4g %12.3g %9.2fx %14.3g\n", rule, d.name,
                           r.particle_steps, r.serial / 3600, base.serial / r.serial,
                           math.max(r.most or 0, r.serial) / 3600))
    io.stdout:flush()
  end
end
estimate.reset()
