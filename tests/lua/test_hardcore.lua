-- test_hardcore.lua — protocol.hardcore (issue 25 §3) on a small, fast
-- ladder: N = 64 at phi = 0.5, Q = 10, rates 0.1 to 0.0003, each rung to a
-- target of 3% in B_p within 4 strain. Known outcome (seed 2, the errors of
-- stats.h): the first rung never becomes steady within its 4 strain (B_p
-- 3.2 against 6.8 at the second), so the limit cannot hold at the second
-- rung; it holds at 0.01, the third, against the second. The rule is
-- checked against its definition on the points themselves; a ladder of two
-- disagreeing rungs does not reach the limit; the results directory shows
-- the limit rung in points and bagnold table, and a resume reads it all
-- back.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local dir = check.tmpdir()
local spec = {N = 64, phi = 0.5, Q = 10, rates = {1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4}, runs = 1,
              strain = 1, seed = 2, measure = {target = {Bp = 0.03}, max_strain = 4},
              agree = {Bp = 2, Bs = 2}, out = dir .. "/out"}
local r = protocol.hardcore(spec)
check.eq(#r.limits, 1, "one (phi, Q)")
local limit = r.limits[1]
check.eq(limit.reached, true, "the limit is reached")
check.eq(limit.rate, 1e-2, "at the third rung")
check.eq(limit.rungs, 3, "no rung run below it")
check.eq(#r.runs, 3, "three runs")

-- the rule, from its definition: rung k holds iff steady and |z| <= 2 in Bp and Bs
local points = r.points
table.sort(points, function(a, b) return a.rate > b.rate end)
local function holds(a, b)
  for _, q in ipairs{"Bp", "Bs"} do
    if math.abs(b[q] - a[q]) > 2 * math.sqrt(a.err[q] ^ 2 + b.err[q] ^ 2) then return false end
  end
  return b.steady == 1
end
for k = 2, #points do
  check.eq(holds(points[k - 1], points[k]), k == 3, "rung " .. k .. " against the rung above")
end
check.ok(math.abs(points[2].Bp - points[1].Bp) > 2 * math.sqrt(points[1].err.Bp ^ 2
                                                                + points[2].err.Bp ^ 2),
         "the first two rungs disagree: stopping there would be wrong")
for k, p in ipairs(points) do
  check.eq(p.limit, k == 3 and "limit" or "", "points mark the limit rung")
  check.ok(p.measured >= 1 - 1e-9 and p.measured <= 4 + 1e-9, "each rung measured to its target")
end
check.eq(limit.point.Bp, points[3].Bp, "the hard-core value is the limit rung's")
-- B_s rose over the three rates (1.15, 1.44, 2.04), and B_p with it (3.2,
-- 6.8, 7.2): trends
check.eq(table.concat(limit.trend, ","), "Bp,Bs", "the trend check")

-- the table shows it, and a resume reads the ladder back
local table_mod = require "bagnold.table"
local _, rows = table_mod.rows(dir .. "/out")
local marks = {}
for _, p in ipairs(rows) do marks[#marks + 1] = string.format("%g:%s", p.rate, p.limit) end
check.eq(table.concat(marks, " "), "0.01:limit 0.03: 0.1:",
         "bagnold table: the limit rung (no 0.003 run: the ladder stopped)")
bagnold.resuming = true
local again = protocol.hardcore(spec)
bagnold.resuming = false
check.eq(again.limits[1].rate, 1e-2, "resumed: the same limit")
check.eq(again.points[1].Bp, r.points[1].Bp, "resumed: read back")

-- two disagreeing rungs: not reached, marked on the last
local short = protocol.hardcore{N = 64, phi = 0.5, Q = 10, rates = {1e-1, 3e-2}, strain = 1,
                                seed = 2, measure = {target = {Bp = 0.03}, max_strain = 4},
                                agree = {Bp = 2}}
check.eq(short.limits[1].reached, false, "not reached")
table.sort(short.points, function(a, b) return a.rate > b.rate end)
check.eq(short.points[2].limit, "not reached", "marked on the last rung")

-- agree defaults to the documented {Bp = 2, Bs = 2}: the same ladder as
-- one that says so
local default = protocol.hardcore{N = 64, phi = 0.5, Q = 10, rates = {1e-1, 3e-2}, strain = 1,
                                  seed = 2, measure = {target = {Bp = 0.03}, max_strain = 4}}
local said = protocol.hardcore{N = 64, phi = 0.5, Q = 10, rates = {1e-1, 3e-2}, strain = 1,
                               seed = 2, measure = {target = {Bp = 0.03}, max_strain = 4},
                               agree = {Bp = 2, Bs = 2}}
check.eq(default.limits[1].reached, said.limits[1].reached, "agree's default")
check.eq(default.points[1].agree, "Bp=2,Bs=2", "agree's default is recorded")
check.check_error("no such quantity", function()
  protocol.hardcore{N = 64, phi = 0.5, rates = {1e-1, 3e-2}, strain = 1, agree = {Bx = 2}} end)
check.check_error("at least two rates", function()
  protocol.hardcore{N = 64, phi = 0.5, rates = {1e-1}, strain = 1, agree = {Bp = 2}} end)
os.execute("rm -rf '" .. dir .. "'")
check.done()
