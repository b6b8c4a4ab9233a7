-- test_mixtures.lua — size mixtures through Lua (issue 29 §2): the
-- bidisperse mixture is ratio's system to the bit; phi from the disks;
-- misuse named; the mixture in measurements, the store, run names,
-- points and the CSV tables; a polydisperse state stored and continued
-- bit for bit; a sweep resumed, and under -j 2, alike; bagnold plot.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local bagnold = require "bagnold"
local check = require "check"
local protocol = require "bagnold.protocol"
local E = check.check_error
local exe = arg[1]

-- the paper's bidisperse system, given as a mixture: the same bits
local base = {N = 64, phi = 0.8, Q = 2, rate = 1e-2, seed = 5}
local function with(extra) return check.with(base, extra) end
local a = bagnold.system(base)
local b = bagnold.system(with{sizes = {1, 1.4}, fractions = {0.5, 0.5}})
check.eq(check.state_bits(b), check.state_bits(a), "sizes {1, 1.4}: the start of ratio 1.4")
check.eq(b.dt, a.dt, "the same step")
local ma, mb = a:measure{strain = 0.2}, b:measure{strain = 0.2}
check.eq(check.state_bits(b), check.state_bits(a), "and the same run, bit for bit")
for _, q in ipairs{"Bp", "Bs", "Z", "tau_dur", "E_el"} do check.eq(mb[q], ma[q], q) end
check.eq(ma.mixture, nil, "a ratio system has no mixture")
check.eq(mb.mixture, "1:0.5,1.4:0.5", "the mixture's text")
check.eq(b.mixture, "1:0.5,1.4:0.5", "sys.mixture")

-- phi exact from the disks, whatever the counts the fractions round to
local function phi_of(sys)
  local area = 0
  for _, d in ipairs(sys:diameters()) do area = area + math.pi * d * d / 4 end
  return area / (sys.L * sys.L)
end
local c = bagnold.system{N = 101, phi = 0.7, sizes = {1, 1.2, 2}, fractions = {0.3, 0.3, 0.4}}
check.near(phi_of(c), 0.7, 1e-14, "three sizes, N = 101: phi from the disks")
local counts = {}
for _, d in ipairs(c:diameters()) do counts[d] = (counts[d] or 0) + 1 end
check.eq(counts[1], 30, "30 of size 1")
check.eq(counts[1.2], 31, "31 of size 1.2 (boundaries at 30.3 and 60.6, rounded)")
check.eq(counts[2], 40, "40 of size 2: the counts sum to N")
local poly = bagnold.system{N = 128, phi = 0.8, Q = 1, rate = 1e-2, seed = 9,
                            polydispersity = {dist = "lognormal", width = 0.2}}
check.near(phi_of(poly), 0.8, 1e-14, "lognormal: phi from the disks")
local again = bagnold.system{N = 128, phi = 0.8, Q = 1, rate = 1e-2, seed = 9,
                             polydispersity = {dist = "lognormal", width = 0.2}}
check.eq(table.concat(again:diameters(), " "), table.concat(poly:diameters(), " "),
         "a seed gives the same disks")
local other = bagnold.system{N = 128, phi = 0.8, Q = 1, rate = 1e-2, seed = 10,
                             polydispersity = {dist = "lognormal", width = 0.2}}
check.ok(table.concat(other:diameters(), " ") ~= table.concat(poly:diameters(), " "),
         "another seed other disks")

-- misuse, each named
local S = "bagnold.system: "
E("fractions sum to 1.1", bagnold.system, with{sizes = {1, 1.4}, fractions = {0.5, 0.6}})
E("sizes[1] = -1: a diameter must be in [1e-6, 1e6]", bagnold.system,
  with{sizes = {-1, 1.4}, fractions = {0.5, 0.5}})
E("sizes[1] = 1e+300: a diameter must be in [1e-6, 1e6]", bagnold.system,  -- the box overflowed
  with{sizes = {1e300, 2e300}, fractions = {0.5, 0.5}})
E("polydispersity width = 0.9: must be in (0, 0.5]", bagnold.system,
  with{polydispersity = {dist = "flat", width = 0.9}})
E("give ratio or sizes, not both", bagnold.system,
  with{ratio = 1.4, sizes = {1, 1.4}, fractions = {0.5, 0.5}})
E(S .. "polydispersity: dist = 'gauss' is unknown (flat, lognormal)", bagnold.system,
  with{polydispersity = {dist = "gauss", width = 0.1}})
E("fractions is missing", bagnold.system, with{sizes = {1, 2}})
E("2 sizes but a different number of fractions", bagnold.system,
  with{sizes = {1, 2}, fractions = {1}})
E("polydispersity: unknown option 'wdith'", bagnold.system,
  with{polydispersity = {dist = "flat", wdith = 0.1}})
E("not both", bagnold.system, with{sizes = {1}, fractions = {1},
                                   polydispersity = {dist = "flat", width = 0.1}})
-- a polydispersity's accurate step: its worst pair's (timestep.c), none
-- near critical damping
E("near critical damping (Q from 0.536 to 0.62)", bagnold.system,
  with{polydispersity = {dist = "flat", width = 0.1}, dt = "accurate", Q = 0.58})
local accurate = bagnold.system(with{polydispersity = {dist = "flat", width = 0.1},
                                     dt = "accurate", Q = 50})
local paper = bagnold.system(with{polydispersity = {dist = "flat", width = 0.1}, Q = 50})
check.ok(accurate.dt > 2 * paper.dt and accurate.dt < bagnold.accurate_dt(50),
         "at Q = 50 over twice the paper's step, below the bidisperse one: " .. accurate.dt)
E("is no disk of size 2", bagnold.system, with{sizes = {1, 2}, fractions = {0.999, 0.001}})

-- the store: the mixture in the run, and a polydisperse state continues bit for bit
local dir = check.tmpdir() .. "/store"
do
  local store <close> = bagnold.open(dir, "new")
  poly:measure{strain = 0.1, store = store, name = "poly"}
  E("info.mixture = flat:0.3 disagrees with the system's mixture 'lognormal:0.2'",
    poly.measure, poly, {strain = 0.01, store = store, name = "x", info = {mixture = "flat:0.3"}})
  local r = store:runs()[1]
  check.eq(r.mixture, "lognormal:0.2", "the run's mixture")
  local later <close> = store:state("poly")
  check.eq(later.mixture, "lognormal:0.2", "the stored state's mixture")
  check.eq(table.concat(later:diameters(), " "), table.concat(poly:diameters(), " "),
           "the stored radii")
  later:run{strain = 0.05}
  poly:run{strain = 0.05}
  check.eq(check.state_bits(later), check.state_bits(poly), "continued bit for bit")
end
os.execute("rm -rf '" .. dir .. "'")

-- three sizes in a file: species are the sizes' ranks, and export names them
dir = check.tmpdir()
do
  local store <close> = bagnold.open(dir .. "/three", "new")
  c.rate = 1e-2
  c:measure{strain = 0.01, store = store, name = "three", every = 0.001}
end
local t = bagnold.read_frames(dir .. "/three/runs/three.h5")
local seen = {}
for i = 1, t.N do seen[t.species[i]] = (seen[t.species[i]] or 0) + 1 end
check.eq(seen[0] .. " " .. seen[1] .. " " .. seen[2], "30 31 40", "species 0, 1, 2 by size")
check.eq(require("bagnold.export").xyz(dir .. "/three/runs/three.h5", nil, dir .. "/three.xyz"),
         1, "exported")
local xyz = io.open(dir .. "/three.xyz"):read("a")
check.ok(xyz:find("\nsize2 ", 1, true) and xyz:find("\nbig ", 1, true), "the third size's name")
os.execute("rm -rf '" .. dir .. "'")

-- a sweep: names, points, tables; --resume and -j 2 alike; bagnold plot
local script = check.tmpdir() .. "/sweep.lua"
local f = assert(io.open(script, "w"))
f:write([[
local protocol = require "bagnold.protocol"
local rates = {1e-2, 5e-3}
if arg[2] == "one" then rates = {1e-2} end
local r = protocol.sweep{N = 64, phi = 0.8, Q = 1, rates = rates, strain = 0.1, out = arg[1],
  polydispersity = {dist = "flat", width = 0.2}}
for _, rec in ipairs(r.runs) do
  print(rec.name, string.format("%a %a", rec.measurement.Bp, rec.measurement.Z))
end
print(r.points[1].mixture)
]])
f:close()
local out2, d1, d2 = check.resumed_as_farmed(exe, script, "one")
check.ok(out2:find("N64_phi0.8_Q1_rate0.01_run1_flat0.2", 1, true), "the run's name: " .. out2)
check.ok(out2:find("\nflat:0.2\n", 1, true), "the point's mixture: " .. out2)
local csv = check.sh(string.format("%q table %q", exe, d2))
check.ok(csv:find(",mixture,", 1, true) and csv:find(",flat:0.2,", 1, true),
         "summary.csv has the mixture: " .. csv:sub(1, 300))
local runs_csv = check.sh(string.format("%q table %q --runs", exe, d2))
check.ok(runs_csv:find(",flat:0.2,", 1, true), "runs.csv too")
local plotted, rcp = check.sh(string.format("%q plot %q", exe, d2))
check.eq(rcp, 0, "bagnold plot: " .. plotted)
os.execute("rm -rf '" .. d1 .. "' '" .. d2 .. "' '" .. script:gsub("/sweep.lua$", "") .. "'")

-- an amplitude sweep of a mixture: its runs named and recorded so
local osc = protocol.amplitude_sweep{N = 64, phi = 0.8, amplitudes = {1e-2}, period = 50,
                                     cycles = 2, relax = 50, sizes = {1, 2},
                                     fractions = {0.75, 0.25}}
check.ok(osc.runs[1].name:find("_1x0.75+2x0.25", 1, true), "the oscillatory run's name: "
         .. osc.runs[1].name)
check.eq(osc.runs[1].measurement.mixture, "1:0.75,2:0.25", "its measurement's mixture")

-- a bidisperse directory's tables keep their columns
local plain = bagnold.system(base):measure{strain = 0.05}
check.eq(plain.mixture, nil, "no mixture field for the paper's model")

if check.failures > 0 then error(check.failures .. " check(s) failed", 0) end
