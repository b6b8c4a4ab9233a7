-- dt.lua — the cost of one rung of the reduced grid under each step rule
-- (and, once issue 25 §1's automatic discard lands, under each discard):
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
-- The second axis: how much of each run is discarded. "auto" (issue 25 §1,
-- measure{discard = "auto"}) is a row here once it exists; a fixed discard
-- does not change the cost of a rung of fixed strain.
local DISCARDS = {{name = "fixed 0.5", measure = {discard = 0.5}}}

local function strain(rate, Q) return (rate > 2e-4 or Q >= 50) and 4 or 8 end

io.write(string.format("one rung at rate %g: N = 1024, %d phi x %d Q, %d runs a point\n\n",
                       a.rate, #PHI, #QS, a.runs))
io.write(string.format("%-10s %-10s %16s %12s %10s\n", "dt rule", "discard", "particle-steps",
                       "CPU-hours", "vs paper"))
local base
for _, d in ipairs(DISCARDS) do
  for _, rule in ipairs(RULES) do
    estimate.reset()
    protocol.estimate{N = 1024, phi = PHI, Q = QS, rates = {a.rate}, runs = a.runs,
                      strain = strain, measure = d.measure, dt = rule}
    local r = estimate.report(2)
    base = base or r
    io.write(string.format("%-10s %-10s %16.4g %12.3g %9.2fx\n", rule, d.name, r.particle_steps,
                           r.serial / 3600, base.serial / r.serial))
    io.stdout:flush()
  end
end
estimate.reset()
