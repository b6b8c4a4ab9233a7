-- hashes.lua — a fingerprint of the engine's results, to show that a change
-- meant to move code (not physics) leaves every result bit for bit:
--
--   bagnold run bench/hashes.lua > before.txt   (on the old build)
--   bagnold run bench/hashes.lua > after.txt    (on the new one)
--   diff before.txt after.txt                   (must print nothing)
--
-- Each case shears a fresh system a little, then measures: one line names
-- the case and hashes (64-bit FNV-1a over the exact hex digits, %a) of the
-- positions, the velocities, B_p, D = the dissipated power, and the contact
-- events (tau_dur and nu_coll). With friction the spins are in every hash:
-- their torques' tangential forces move the disks.
local bagnold = require "bagnold"

local function fnv(values)
  local h = -3750763034362895579  -- 14695981039346656037, the FNV offset, as a signed integer
  for _, v in ipairs(values) do
    for c in string.format("%a;", v):gmatch(".") do
      h = (h ~ c:byte()) * 1099511628211
    end
  end
  return string.format("%016x", h)
end

local function flat(pairs_)
  local out = {}
  for _, xy in ipairs(pairs_) do out[#out + 1] = xy[1]; out[#out + 1] = xy[2] end
  return out
end

local cases = {
  {"CD_n harmonic N=1024", {N = 1024, phi = 0.80, Q = 10, rate = 1e-3}},
  {"CD_n Hertzian N=1024", {N = 1024, phi = 0.82, Q = 10, rate = 1e-3, alpha = 2.5}},
  {"CD_n N=20000", {N = 20000, phi = 0.80, Q = 2, rate = 1e-3}, 400},
  {"CD_n 2 threads N=4096", {N = 4096, phi = 0.84, Q = 10, rate = 1e-3}, 1000, 2},
  {"CD_t N=1024", {N = 1024, phi = 0.80, Q = 5, rate = 1e-3, dissipation = "CDt"}},
  {"RD_0 inertial N=1024", {N = 1024, phi = 0.80, Q = 5, rate = 1e-3, dissipation = "RD0"}},
  {"RD_0 overdamped N=1024", {N = 1024, phi = 0.84, Q = 1, rate = 1e-3, dissipation = "RD0",
                              dynamics = "overdamped"}},
  {"CD_n constant pressure N=1024", {N = 1024, phi = 0.85, Q = 10, rate = 1e-3, pressure = 1e-2,
                                     pressure_time = 50}},
  {"CD_n accurate dt N=1024", {N = 1024, phi = 0.83, Q = 100, rate = 1e-3, dt = "accurate"}},
  {"CD_n friction N=1024", {N = 1024, phi = 0.80, Q = 2, rate = 1e-3, friction = {mu = 0.5}}},
  {"CD_n friction, pressure N=1024", {N = 1024, phi = 0.80, Q = 2, rate = 1e-3,
                                      friction = {mu = 0.5}, pressure = 1e-2,
                                      pressure_time = 50}},
}

for _, case in ipairs(cases) do
  local name, params, steps, threads = case[1], case[2], case[3] or 2000, case[4]
  local sys <close> = bagnold.system(params)
  if threads then sys.threads = threads end
  sys:run{steps = steps}
  local m = sys:measure{steps = steps, every = math.max(1, steps // 64)}
  -- the contact events too: the collisions' durations and rate
  local v = flat(sys:velocities())
  print(string.format("%-32s x %s v %s Bp %s D %s events %s", name, fnv(flat(sys:positions())),
                      fnv(v), fnv{m.Bp}, fnv{m.D},
                      fnv{m.tau_dur, m.nu_coll}))
end
