-- test_ladder.lua — a strain-rate ladder continues correctly across
-- rates: one system, its strain and strain offset continuous, each rate
-- seeded from the previous state; and a sweep combines its runs.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local sys = bagnold.system{N = 128, phi = 0.80, Q = 1, rate = 1e-2, seed = 5}
local strains = {}
local results = protocol.ladder{system = sys, rates = {1e-2, 3e-3, 1e-3},
                                strain = function(rate) return rate * 50 end,
                                measure = {discard = 0.5},
                                on_rate = function(m, s) strains[#strains + 1] = s.strain end}
check.eq(#results, 3, "one measurement per rate")
check.near(strains[1], 0.5, 1e-9, "strain after rate 1")
check.near(strains[2], 0.5 + 0.15, 1e-9, "strain continues across rates")
check.near(strains[3], 0.5 + 0.15 + 0.05, 1e-9, "and again")
check.near(sys.strain, 0.7, 1e-9, "final strain")
check.eq(results[3].rate, 1e-3, "last rate")
-- Bagnold scaling: B = p / rate^2 stays of the same order across rates
for k = 1, 3 do check.ok(results[k].Bp > 10 and results[k].Bp < 1e4, "Bp in range " .. k) end
-- the second rate starts from the first's final state: its first sample
-- sits just past the strain where the first ended
local s2 = results[2].series.strain
check.ok(s2[1] > strains[1] and s2[1] < strains[1] + 0.01, "seeded from the previous state")

-- a sweep: chains are independent, points combine runs
local out = protocol.sweep{N = 64, phi = {0.7, 0.8}, Q = {1, 10}, rates = {1e-2, 5e-3},
                           runs = 2, strain = 0.5, seed = 2}
check.eq(#out.points, 8, "points: 2 phi x 2 Q x 2 rates")
check.eq(#out.runs, 16, "runs: 8 points x 2")
for _, p in ipairs(out.points) do
  check.eq(p.runs, 2, "runs per point")
  check.ok(p.Bp == p.Bp and p.err.Bp >= 0, "combined Bp")
end
-- the same chain gives the same numbers when run alone
local chains, rates = protocol.chains{N = 64, phi = {0.7, 0.8}, Q = {1, 10}, rates = {1e-2, 5e-3},
                                      runs = 2, strain = 0.5, seed = 2}
local again = protocol.run_chain({N = 64, strain = 0.5}, chains[3], rates)
check.eq(again[2].measurement.Bp, out.runs[6].measurement.Bp, "a chain is reproducible alone")
check.done()
