-- bench/friction_cost.lua — friction's step against the frictionless one at
-- the same (phi, Q, rate), per particle-step and per touching pair (issue 36 §3),
-- run by hand with nothing else running:
--
--   bagnold run --quiet bench/friction_cost.lua [N=1024] [phi=0.80] [Q=1] [rate=1e-4] [mu=0.5]
--
-- Each system is sheared from a random start (2 strain at 1e-3, then 0.5 at
-- the rate: its own steady state, frictional packings having more
-- contacts), then timed in turns, plain stepping, 5 rounds; the medians are
-- printed with the contacts a disk (pairs touching / N at the end of each
-- round, their mean), so that the cost per touching pair, ns per
-- particle-step over contacts a disk, compares the code and not the
-- packing.
local a = bagnold.args{N = 1024, phi = 0.80, Q = 1, rate = 1e-4, mu = 0.5, steps = 50000,
                       rounds = 5}

local function steady(friction)
  local sys = bagnold.system{N = a.N, phi = a.phi, Q = a.Q, rate = 1e-3, seed = 3,
                             friction = friction}
  sys:run{strain = 2}
  sys.rate = a.rate
  sys:run{strain = 0.5}
  return sys
end

local systems = {{name = "frictionless", sys = steady(nil)},
                 {name = string.format("mu = %g", a.mu), sys = steady({mu = a.mu})}}
for _ = 1, a.rounds do
  for _, s in ipairs(systems) do
    local t0 = bagnold.clock()
    s.sys:run{steps = a.steps}
    local t = bagnold.clock() - t0
    s.times = s.times or {}
    s.times[#s.times + 1] = t / (a.steps * a.N) * 1e9
    -- contacts a disk: pairs touching now (sys:measure would track events)
    local m = s.sys:measure{steps = 400, every = 20}
    s.Z = (s.Z or 0) + m.Z / 2 / a.rounds  -- Z counts each contact at both disks
  end
end

local function median(v)
  table.sort(v)
  local n = #v
  return n % 2 == 1 and v[(n + 1) // 2] or (v[n // 2] + v[n // 2 + 1]) / 2
end
print(string.format("# N = %d, phi = %g, Q = %g, rate = %g, dt = %g; medians of %d rounds",
                    a.N, a.phi, a.Q, a.rate, systems[1].sys.dt, a.rounds))
print(string.format("%-14s %12s %14s %18s", "", "ns/ps", "contacts/disk", "ns per contact"))
for _, s in ipairs(systems) do
  s.ns = median(s.times)
  print(string.format("%-14s %12.2f %14.3f %18.2f", s.name, s.ns, s.Z, s.ns / s.Z))
end
local f, b = systems[2], systems[1]
print(string.format("friction / frictionless: %.2fx per particle-step, %.2fx per touching pair",
                    f.ns / b.ns, (f.ns / f.Z) / (b.ns / b.Z)))
