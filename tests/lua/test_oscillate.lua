-- test_oscillate.lua — sys:oscillate and protocol.amplitude_sweep through
-- Lua, the store, --resume, -j, bagnold table and bagnold plot.
--   bagnold run test_oscillate.lua BAGNOLD   (the command, for -j and plot)
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local exe = arg[1]

-- misuse is an error naming the option
local sys = bagnold.system{N = 64, phi = 0.90, Q = 1, seed = 2}
sys:run{time = 4000}
check.check_error("'amplitude', 'period' and 'cycles' are required",
                  function() sys:oscillate{period = 100, cycles = 2} end)
check.check_error("unknown option 'amplitud'", function() sys:oscillate{amplitud = 1e-3} end)
check.check_error("discard = 2 leaves none of the 2 cycles",
                  function() sys:oscillate{amplitude = 1e-3, period = 100, cycles = 2, discard = 2} end)
check.check_error("samples = 9: must be even",
                  function() sys:oscillate{amplitude = 1e-3, period = 100, cycles = 2, samples = 9} end)
check.check_error("flow = 'lab' is unknown",
                  function() sys:oscillate{amplitude = 1e-3, period = 100, cycles = 2, flow = "lab"} end)
check.check_error("amplitude = -1: must be in (0, 10)",
                  function() sys:oscillate{amplitude = -1, period = 100, cycles = 2} end)
-- a sample shorter than a step (G' = -4.5e8 at 1e-9), a cycle that never ends
check.check_error("period = 1.0000000000000001e-09 must lie between samples x dt = 6.4",
                  function() sys:oscillate{amplitude = 1e-3, period = 1e-9, cycles = 2} end)
check.check_error("period = 1000000000000 must lie between",
                  function() sys:oscillate{amplitude = 1e-3, period = 1e12, cycles = 2} end)
check.check_error("'name' and 'info' need a 'store'",
                  function() sys:oscillate{amplitude = 1e-3, period = 100, cycles = 2, info = {}} end)

-- a measurement with its drive; the system back at its strain and rate
local strain, steps = sys.strain, sys.steps
local m = sys:oscillate{amplitude = 1e-3, period = 1000, cycles = 3}
check.ok(m.G_storage > 0 and m.err.G_storage >= 0, "G' of a jammed packing > 0")
check.ok(m.G_loss > 0 and m.G_loss < m.G_storage, "0 < G'' < G' for a solid")
check.ok(m.harmonics >= 0 and m.harmonics < 0.1, "harmonics small at 1e-3")
check.eq(m.kind, "oscillate", "kind")
check.eq(m.amplitude, 1e-3, "amplitude")
check.eq(m.cycles, 3, "cycles")
check.eq(m.flow, "boundary", "the default flow")
check.ok(m.Bp ~= m.Bp, "no Bagnold coefficient at rate 0")
check.eq(sys.strain, strain, "the strain after whole cycles")
check.eq(sys.rate, 0, "the rate back")
check.eq(sys.steps - steps, 3 * math.ceil(1000 / (64 * sys.dt) - 1e-9) * 64, "whole cycles of steps")
check.near(m.measured, 4 * 1e-3 * 3, 1e-15, "the strain path")
check.near(m.discarded, 4 * 1e-3, 1e-15, "the path left out")

-- the store: the run, its record and its state; older records read alike
local dir = check.tmpdir()
do
  local store <close> = bagnold.open(dir, "new")
  local copy = sys:copy()
  local a = sys:oscillate{amplitude = 2e-3, period = 100, cycles = 3, flow = "affine",
                          store = store, name = "osc", info = {tag = "t"}}
  check.check_error("info.amplitude is the drive's own", function()
    copy:oscillate{amplitude = 2e-3, period = 100, cycles = 2, store = store, name = "x",
                   info = {amplitude = 1}}
  end)
  local r = store:read("osc")
  check.eq(r.G_storage, a.G_storage, "G' read back, to the bit")
  check.eq(r.err.G_loss, a.err.G_loss, "its error read back")
  check.eq(r.harmonics, a.harmonics, "harmonics read back")
  check.eq(r.kind, "oscillate", "the record's kind")
  check.eq(r.amplitude, 2e-3, "the record's amplitude")
  check.eq(r.period, 100, "the record's period")
  check.eq(r.cycles, 3, "the record's cycles")
  check.eq(r.flow, "affine", "the record's flow")
  check.eq(r.tag, "t", "the caller's info")
  local b = copy:oscillate{amplitude = 2e-3, period = 100, cycles = 3, flow = "affine"}
  check.eq(b.G_storage, a.G_storage, "a copy oscillates alike, to the bit")
  local later = store:state("osc")
  check.eq(check.state_bits(later), check.state_bits(sys), "the state stored is the system's")
  local c1 = later:oscillate{amplitude = 1e-3, period = 100, cycles = 2}
  local c2 = sys:oscillate{amplitude = 1e-3, period = 100, cycles = 2}
  check.eq(c1.G_loss, c2.G_loss, "continued from the stored state, bit for bit")
  local rows = require("bagnold.table").rows(store)
  check.eq(rows[1].amplitude, 2e-3, "bagnold table's row")
end
local csv = check.sh(string.format("%q table %q --runs", exe, dir))
check.ok(csv:find("kind,amplitude,period,cycles", 1, true) and csv:find("G_storage,G_storage_err", 1, true),
         "runs.csv has the drive's and the moduli's columns: " .. csv:sub(1, 200))
os.execute("rm -rf '" .. dir .. "'")

-- steady measurements are untouched: no drive columns, moduli NaN
local steady = bagnold.system{N = 64, phi = 0.80, Q = 1, rate = 1e-2, seed = 1}
local s = steady:measure{strain = 0.5, every = 0.01}
check.ok(s.G_storage ~= s.G_storage and s.harmonics ~= s.harmonics, "no moduli in steady shear")
check.eq(s.kind, nil, "no kind in steady shear")

-- the sweep: a chain per phi; --resume reads finished steps back and goes
-- on from the last one's state; -j 2 gives the same numbers
local script = check.tmpdir() .. "/sweep.lua"
local f = assert(io.open(script, "w"))
f:write([[
local protocol = require "bagnold.protocol"
local amplitudes = {1e-3, 1e-2, 0.1}
if arg[2] == "two" then amplitudes = {1e-3, 1e-2} end
local r = protocol.amplitude_sweep{N = 64, phi = {0.80, 0.90}, amplitudes = amplitudes,
  period = 100, cycles = 2, relax = 200, out = arg[1]}
for _, rec in ipairs(r.runs) do
  print(rec.name, string.format("%a %a %a", rec.measurement.G_storage, rec.measurement.G_loss,
                                rec.measurement.harmonics))
end
]])
f:close()
local out2, a, b = check.resumed_as_farmed(exe, script, "two")
check.ok(select(2, out2:gsub("\n", "")) == 6, "six steps: " .. out2)
local plotted, rcp = check.sh(string.format("%q plot %q G_gamma0", exe, b))
check.eq(rcp, 0, "bagnold plot: " .. plotted)
local png = io.open(b .. "/figures/G_gamma0.png", "rb")
check.ok(png and png:read(4) == "\137PNG", "G_gamma0.png drawn")
if png then png:close() end
-- the tables sort the steps numerically, amplitude included (they came
-- 0.1, 0.001, 0.01: amplitude was no key of the order)
do
  local f = assert(io.open(b .. "/summary.csv"))
  local head = f:read("l")
  local column = 0
  for name in head:gmatch("[^,]+") do
    column = column + 1
    if name == "amplitude" then break end
  end
  local last_phi, last = nil, -1
  for line in f:lines() do
    local cells = {}
    for c in (line .. ","):gmatch("([^,]*),") do cells[#cells + 1] = c end
    local phi, amplitude = tonumber(cells[1]), tonumber(cells[column])
    if phi ~= last_phi then last_phi, last = phi, -1 end
    check.ok(amplitude > last, "summary.csv in amplitude order at phi " .. phi)
    last = amplitude
  end
  f:close()
end
-- friction, as sys:oscillate takes it (issue 39 §4): the steps' names and
-- records carry it, and the tangential springs store G' beyond the frictionless
do
  local dir = check.tmpdir() .. "/osc_friction"
  local fr = protocol.amplitude_sweep{N = 64, phi = 0.86, amplitudes = {1e-2}, period = 100,
                                      cycles = 2, relax = 200, out = dir, friction = {mu = 0.5}}
  local rec = fr.runs[1]
  check.ok(rec.name:find("_mu0.5", 1, true), "a frictional step's name: " .. rec.name)
  check.eq(rec.measurement.friction_mu, 0.5, "its measurement's friction")
  local plain = protocol.amplitude_sweep{N = 64, phi = 0.86, amplitudes = {1e-2}, period = 100,
                                         cycles = 2, relax = 200}
  check.ok(rec.measurement.G_storage ~= plain.runs[1].measurement.G_storage,
           "friction changes the response")
end
check.check_error("amplitude 0.1 is given twice", function()
  protocol.amplitude_sweep{N = 64, phi = 0.9, amplitudes = {0.1, 0.1}, period = 1, cycles = 1}
end)
os.execute("rm -rf '" .. a .. "' '" .. b .. "' '" .. script:gsub("/sweep.lua$", "") .. "'")

if check.failures > 0 then error(check.failures .. " check(s) failed", 0) end
