-- test_errors.lua — every documented error: unknown keys, bad ranges,
-- wrong types, misuse of methods.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local E = check.check_error

E("unknown option 'phj'", bagnold.system, {N = 64, phj = 0.8})
E("known: N, phi, Q", bagnold.system, {N = 64, phi = 0.8, typo = 1})
E("option 'phi' (the packing fraction) is required", bagnold.system, {N = 64})
E("N = 63", bagnold.system, {N = 63, phi = 0.8})
E("N = 1", bagnold.system, {N = 1, phi = 0.8})
E("N = 64.5", bagnold.system, {N = 64.5, phi = 0.8})
E("phi = 0", bagnold.system, {N = 64, phi = 0})
E("phi = 2", bagnold.system, {N = 64, phi = 2})
E("Q = -1", bagnold.system, {N = 64, phi = 0.8, Q = -1})
E("Q = 0", bagnold.system, {N = 64, phi = 0.8, Q = 0})
E("rate = -1e-05", bagnold.system, {N = 64, phi = 0.8, rate = -1e-5})
E("dt = -0.1", bagnold.system, {N = 64, phi = 0.8, dt = -0.1})
E("alpha = 1", bagnold.system, {N = 64, phi = 0.8, alpha = 1})
E("give dt explicitly", bagnold.system, {N = 64, phi = 0.8, Q = math.huge})
E("option 'phi' must be a number, got string", bagnold.system, {N = 64, phi = "0.8"})
E("box side", bagnold.system, {N = 4, phi = 0.8})
E("table expected", bagnold.system, 5)

local sys = bagnold.system{N = 64, phi = 0.8, rate = 1e-3}
E("read-only", function() sys.N = 3 end)
E("read-only", function() sys.strain = 3 end)
E("unknown (writable: Q, rate, dt, threads, P, pressure_time)", function() sys.foo = 3 end)
E("no field or method 'fooo'", function() return sys.fooo end)
E("setting Q: Q = -2", function() sys.Q = -2 end)
E("setting rate: rate = -1", function() sys.rate = -1 end)
E("exactly one of 'strain', 'time' or 'steps'", sys.run, sys, {})
E("exactly one of 'strain', 'time' or 'steps'", sys.run, sys, {strain = 1, steps = 3})
E("unknown option 'strian'", sys.run, sys, {strian = 1})
E("strain = -1", sys.run, sys, {strain = -1})
E("unknown option 'evry'", sys.measure, sys, {strain = 0.1, evry = 0.01})
E("discard = 1", sys.measure, sys, {strain = 0.1, discard = 1})
E("every = 0", sys.measure, sys, {strain = 0.1, every = 0})
E("gives 0 samples in a run of", sys.measure, sys, {strain = 0.01, every = 1})
-- one sample has no interval: its discard and measured strain were NaN (issue 35 §19)
E("gives 1 sample in a run of 100 steps; a window needs at least 2", sys.measure, sys,
  {strain = 0.01, every = 0.01, discard = "auto"})
-- calling a method on a non-system
E("bagnold.System expected", sys.run, {}, {strain = 0.1})
E("bagnold.System expected", sys.pressure, 42)
-- strain at rate 0 cannot be reached
sys.rate = 0
E("cannot be reached at rate 0", sys.run, sys, {strain = 0.1})
sys:run{time = 1}
-- collide
E("pair = 'xs'", bagnold.collide, {pair = "xs", Q = 1})
E("unknown option 'q'", bagnold.collide, {pair = "ss", q = 1})
E("Q = inf has no default time step", bagnold.collide, {pair = "ss", Q = math.huge})
-- average
local avg = bagnold.average()
E("number expected", avg.add, avg, "x")
E("bagnold.Average expected", avg.add, sys, 1)
-- the protocol library checks its options too
local protocol = require "bagnold.protocol"
E("unknown option 'rate'", protocol.ladder, {system = sys, rate = {1e-3}, strain = 1})
E("'rates' must be a number or a non-empty list", protocol.ladder, {system = sys, strain = 1})
E("strain for phi", protocol.ladder, {system = sys, rates = {1e-3}, strain = function() return -1 end})
E("unknown option 'phi_list'", protocol.sweep, {N = 64, phi_list = {0.8}, rates = {1e-3}, strain = 1})
E("runs must be a whole number", protocol.sweep, {N = 64, phi = 0.8, rates = {1e-3}, strain = 1, runs = 0})
-- a sampling interval under a step is a slip, said, not rounded up to one step
E("every = 1e-09 strain is shorter than one step (0.0001 strain)", sys.measure, sys,
  {strain = 0.01, every = 1e-9})
-- a message states the value given, as given
E("max_strain = NaN: must be finite", sys.measure, sys,
  {strain = 0.01, target = {Bp = 0.1}, max_strain = 0 / 0})
E("polydispersity width = 0.5000001: must be in (0, 0.5]", bagnold.system,
  {N = 64, phi = 0.8, polydispersity = {dist = "flat", width = 0.5000001}})
check.done()
