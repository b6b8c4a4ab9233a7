-- test_api.lua — every entry of the bagnold module and of a system.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
check.ok(bagnold == _G.bagnold, "the module is also the global bagnold")
check.ok(type(bagnold.version) == "string", "version")

local sys = bagnold.system{N = 128, phi = 0.80, Q = 2, rate = 1e-3, seed = 3}
check.eq(sys.N, 128, "N")
check.near(sys.phi, 0.80, 1e-15, "phi")
check.near(sys.L * sys.L, math.pi * 128 * (1 + 1.96) / (8 * 0.80), 1e-9, "L from phi")
check.eq(sys.Q, 2, "Q")
check.eq(sys.rate, 1e-3, "rate")
check.near(sys.dt, 0.1, 1e-15, "dt = min(0.5/Q, 0.1, 0.2 Q)")
check.eq(sys.steps, 0, "steps")
check.eq(sys.strain, 0, "strain")
check.ok(tostring(sys):find("bagnold.System", 1, true), "tostring")

-- diameters: half small, half big
local d = sys:diameters()
local small, big = 0, 0
for _, x in ipairs(d) do
  if x == 1 then small = small + 1 elseif math.abs(x - 1.4) < 1e-15 then big = big + 1 end
end
check.eq(small, 64, "small disks")
check.eq(big, 64, "big disks")

-- run: strain, steps, time
sys:run{strain = 0.1}
check.near(sys.strain, 0.1, 1e-12, "run strain")
check.eq(sys.steps, 1000, "steps for 0.1 strain")
sys:run{steps = 10}
check.eq(sys.steps, 1010, "run steps")
local t = sys.time
sys:run{time = 1.0}
check.near(sys.time, t + 1.0, 1e-9, "run time")

-- positions and velocities, wrapped into the box
local pos, vel = sys:positions(), sys:velocities()
check.eq(#pos, 128, "positions")
check.eq(#vel, 128, "velocities")
for i = 1, 128 do
  local x, y = pos[i][1], pos[i][2]
  check.ok(x >= -sys.L / 2 and x < sys.L / 2 and y >= -sys.L / 2 and y < sys.L / 2, "in the box")
end

-- pressure: parts add up to the total
local p = sys:pressure()
for _, c in ipairs{"xx", "xy", "yy"} do
  check.near(p.total[c], p.el[c] + p.dis[c] + p.kin[c], 1e-12 * math.abs(p.total.xx), "total " .. c)
end
check.ok(p.el.xx > 0, "elastic pressure is positive")

-- Q, rate and dt are writable
sys.Q = 10
check.eq(sys.Q, 10, "set Q")
check.near(sys.dt, 0.05, 1e-15, "dt follows Q")
sys.dt = 0.02
check.near(sys.dt, 0.02, 1e-15, "set dt")
sys.Q = 1
check.near(sys.dt, 0.02, 1e-15, "an explicit dt stays")
sys.dt = nil
check.near(sys.dt, 0.1, 1e-15, "dt = nil returns to the default")
sys.Q = 2

-- measure: every quantity with an error, the series, the histogram
local m = sys:measure{strain = 0.3, every = 0.003}
for _, name in ipairs{"Bp", "Bs", "mu", "I", "Bp_el", "Bp_dis", "Bp_kin", "Bs_el", "Bs_dis",
                      "Bs_kin", "dp", "sigma_dev", "Tg", "Z", "W", "D", "tau_dur", "nu_coll"} do
  check.ok(type(m[name]) == "number" and m[name] == m[name], "measure " .. name)
  -- a window of 0.15 strain is too short for most errors: NaN, never negative
  check.ok(type(m.err[name]) == "number" and not (m.err[name] < 0), "measure err." .. name)
end
check.near(m.Bp, m.Bp_el + m.Bp_dis + m.Bp_kin, 1e-9 * m.Bp, "Bp parts")
check.near(m.mu, m.Bs / m.Bp, 1e-12, "mu")
check.eq(#m.series.strain, 100, "samples")
check.eq(m.samples, 50, "half discarded")
check.eq(#m.theta.edges, #m.theta.density + 1, "theta bins")
local sum = 0
for i, dens in ipairs(m.theta.density) do sum = sum + dens * (m.theta.edges[i + 1] - m.theta.edges[i]) end
check.near(sum, 1, 1e-12, "theta density")

-- copy: same state, independent future
local c = sys:copy()
check.eq(c.steps, sys.steps, "copy steps")
check.near(c:pressure().total.xx, sys:pressure().total.xx, 0, "copy state")
c:run{steps = 100}
check.eq(c.steps, sys.steps + 100, "copy is independent")
c:close()
check.check_error("this system was closed", function() return c.N end)

-- to-be-closed
do
  local s2 <close> = bagnold.system{N = 64, phi = 0.5}
  check.eq(s2.N, 64, "close")
end

-- collide
local hit = bagnold.collide{pair = "ss", Q = 10, dt = 1e-3}
check.near(hit.e, 0.8373, 2e-3, "collide e")
check.near(hit.e_exact, 0.8373, 5e-5, "collide e_exact")
check.near(bagnold.collide{pair = "sb", Q = 500}.duration, 3.845, 0.005 * 3.845, "sb duration")
check.eq(bagnold.collide{pair = "bb", Q = 0.3}.e, 0, "overdamped")

-- average
local avg = bagnold.average()
for k = 1, 1000 do avg:add(k % 2) end
check.eq(avg:count(), 1000, "average count")
check.near(avg:mean(), 0.5, 1e-15, "average mean")
check.ok(avg:error() > 0 and avg:error() < 0.05, "average error")

-- combine
local mean, err = bagnold.combine({1, 2, 3}, {0.1, 0.1, 0.1})
check.near(mean, 2, 1e-15, "combine mean")
check.near(err, 1 / math.sqrt(3), 1e-12, "combine err")

-- args: key=value over defaults (arg holds this script's arguments)
arg = {[0] = "x.lua", "phi=0.7", "N=64", "name=abc", "flag=true"}
local a = bagnold.args{phi = 0.8, N = 16, name = "z", flag = false, Q = 1}
check.eq(a.phi, 0.7, "args number")
check.eq(a.N, 64, "args integer")
check.eq(a.name, "abc", "args string")
check.eq(a.flag, true, "args boolean")
check.eq(a.Q, 1, "args default")
check.check_error("unknown argument 'phj=1'", function()
  arg = {[0] = "x.lua", "phj=1"}
  bagnold.args{phi = 0.8}
end)
check.check_error("must be a number", function()
  arg = {[0] = "x.lua", "phi=abc"}
  bagnold.args{phi = 0.8}
end)
-- a value the shell split at its space: "Q=1, 10" arrives as "Q=1," and "10"
check.check_error("argument 2 '10' is not key=value", function()
  arg = {[0] = "x.lua", "Q=1,", "10"}
  bagnold.args{Q = "1"}
end)
check.done()
