-- test_dt.lua — the step's rule from Lua: dt = "accurate" in bagnold.system
-- and a sweep, recorded as dt_rule in the run, its table and its state (a
-- continued system keeps the rule, bit for bit); the default stays the
-- paper's; runs written before dt_rule existed read it as nil (empty in the
-- tables). The two-body test of the rule itself is tests/unit/test_timestep.c.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error

local base = check.tmpdir()

-- the system: its step, its rule, a new Q taking the rule along
do
  local sys <close> = bagnold.system{N = 64, phi = 0.8, Q = 500, rate = 1e-3, dt = "accurate"}
  check.eq(sys.dt, bagnold.accurate_dt(500), "accurate dt at Q = 500")
  check.ok(sys.dt > 5 * bagnold.default_dt(500), "accurate dt coarser than the paper's at Q 500")
  check.eq(sys.dt_rule, "accurate", "sys.dt_rule")
  sys.Q = 50
  check.eq(sys.dt, bagnold.accurate_dt(50), "setting Q keeps the rule")
  sys.dt = 0.01
  check.eq(sys.dt_rule, "given", "a step set by hand")
  sys.dt = nil
  check.eq(sys.dt, bagnold.accurate_dt(50), "dt = nil returns to the rule")
  local paper <close> = bagnold.system{N = 64, phi = 0.8, Q = 500}
  check.eq(paper.dt, bagnold.default_dt(500), "the default stays the paper's")
  check.eq(paper.dt_rule, "paper", "default dt_rule")
  local named <close> = bagnold.system{N = 64, phi = 0.8, Q = 500, dt = "paper"}
  check.eq(named.dt, bagnold.default_dt(500), "dt = 'paper'")
  check.eq(bagnold.accurate_dt(0.1), bagnold.default_dt(0.1), "Q = 0.1: the paper's step")
end
E("dt = 'fast' is unknown", bagnold.system, {N = 64, phi = 0.8, dt = "fast"})
E("derived for the paper's model only", bagnold.system,
  {N = 64, phi = 0.8, dt = "accurate", dissipation = "RD0"})
E("derived for the paper's model only", bagnold.system,
  {N = 64, phi = 0.8, dt = "accurate", alpha = 2.5})
E("is read-only", function() local s <close> = bagnold.system{N = 64, phi = 0.8}
  s.dt_rule = "accurate" end)

-- a sweep (and so a ladder's chain) passes it on and records it
local dir = base .. "/dt"
local sweep = {N = 64, phi = 0.8, Q = {2, 500}, rates = {1e-2, 4e-3}, strain = 0.05, runs = 1,
               dt = "accurate", out = dir, compact = true}
local res = protocol.sweep(sweep)
for _, p in ipairs(res.points) do
  check.eq(p.dt, bagnold.accurate_dt(p.Q), "point dt at Q " .. p.Q)
  check.eq(p.dt_rule, "accurate", "point dt_rule at Q " .. p.Q)
end
local store = bagnold.open(dir)
for _, r in ipairs(store:runs()) do check.eq(r.dt_rule, "accurate", "run " .. r.name) end
local csv = assert(io.open(dir .. "/summary.csv")):read("a")
check.ok(csv:find(",dt_rule,", 1, true), "summary.csv has a dt_rule column")
check.ok(csv:find(",accurate,", 1, true), "summary.csv records the rule")
-- the state continues with the rule
local name = protocol.run_name(64, {phi = 0.8, Q = 500, run = 1}, 4e-3)
do
  local sys <close> = store:state(name)
  check.eq(sys.dt_rule, "accurate", "the state keeps the rule")
  check.eq(sys.dt, bagnold.accurate_dt(500), "and its step")
  sys.Q = 50
  check.eq(sys.dt, bagnold.accurate_dt(50), "a continued system follows the rule")
end
-- the estimate counts the rule's steps
local cost = protocol.cost(sweep)
local expect = 0
for _, Q in ipairs{2, 500} do
  for _, rate in ipairs{1e-2, 4e-3} do
    expect = expect + math.ceil(0.05 / (rate * bagnold.accurate_dt(Q)))
  end
end
check.eq(cost.steps, expect, "cost: the accurate steps")

-- a run written before dt_rule: nil, and an empty column
local old = bagnold.open(arg[0]:gsub("[^/]*$", "") .. "../store/format1")
for _, r in ipairs(old:runs()) do check.eq(r.dt_rule, nil, "format1 run " .. r.name) end

os.execute("rm -rf '" .. base .. "'")
check.done()
