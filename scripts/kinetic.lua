-- kinetic.lua — which convention gives the reference's kinetic fraction?
-- The reference finds B_p^kin / B_p "roughly 10%" at phi = 0.60 (its Fig.
-- 4); bagnold's committed runs give 16-25%. Two candidates:
--
--  1. The profile. bagnold's delta v is the velocity against the imposed
--     linear profile, v - rate y x_hat (the reference's Eq. 8). If the
--     flow's mean profile leaves the line (at phi = 0.60 it forms bands),
--     that mean motion counts as kinetic. Here delta v is also taken
--     against the measured mean profile: the mass-weighted mean x velocity
--     of each of `bins` layers, averaged over the window ("layer mean"),
--     or at each sample ("layer now").
--  2. The factor 2. The reference defines T_g = (1/N) sum m |delta v|^2 and
--     writes p^kin = n T_g; with p = (p_xx + p_yy)/2 (its Eq. 9) the
--     kinetic pressure is (1/2L^2) sum m |delta v|^2 = n T_g / 2. So n T_g
--     over p is twice bagnold's fraction, and a p of the full trace instead
--     of its half would give half of it.
--
--   bagnold run -j 2 scripts/kinetic.lua [data=data/paper] [phi=0.6]
--       [Q=0.1,1,2,10] [seeds=1,2,3] [rate=1e-4] [strain=2] [bins=8] > FILE
--
-- Each (Q, seed) is a fresh system brought to its steady state at `rate` by
-- the campaign's ladder (4 strain at 1e-3 and 4e-4, 3 at the rate), then
-- sampled every 0.01 strain for `strain`. Printed per run: the kinetic
-- fraction p^kin/p against the imposed profile (bagnold's, recomputed here
-- from the velocities, and the engine's own beside it as a check), against
-- the layer mean and the instantaneous layer mean; then the same fractions
-- of sigma, and the committed runs' fraction at the point.
local bagnold = require "bagnold"

local a = bagnold.args{data = "data/paper", phi = 0.6, Q = "0.1,1,2,10", seeds = "1,2,3",
                      rate = 1e-4, strain = 2, bins = 8}
local function numbers(text)
  local out = {}
  for v in tostring(text):gmatch("[^,]+") do out[#out + 1] = tonumber(v) end
  return out
end
local tasks = {}
for _, Q in ipairs(numbers(a.Q)) do
  for _, seed in ipairs(numbers(a.seeds)) do tasks[#tasks + 1] = {Q = Q, seed = seed} end
end

local function run(task)
  local sys <close> = bagnold.system{N = 1024, phi = a.phi, Q = task.Q, rate = 1e-3,
                                     seed = task.seed}
  for _, rung in ipairs{{1e-3, 4}, {4e-4, 4}, {a.rate, 3}} do
    sys.rate = rung[1]
    sys:run{strain = rung[2]}
  end
  if bagnold.estimating then  -- the sampled strain is counted, and nothing sampled
    sys:run{strain = a.strain}
    return {Q = task.Q, seed = task.seed}
  end
  local L, d, bins = sys.L, sys:diameters(), a.bins
  local mass = {}
  for i, di in ipairs(d) do mass[i] = 0.5 * math.pi * di * di end  -- as core/engine/system.c
  -- per layer: sums of m, m u, m u^2 over all samples (u = vx - rate y)
  local M, MU, MU2, MV = {}, {}, {}, {}
  for b = 1, bins do M[b], MU[b], MU2[b], MV[b] = 0, 0, 0, 0 end
  local s = {p = 0, sigma = 0, engine_kin = 0, kin = 0, kin_now = 0,
             kin_xy = 0, kin_xy_now = 0, vy2 = 0}
  local samples = math.floor(a.strain / 0.01 + 0.5)
  for _ = 1, samples do
    sys:run{strain = 0.01}
    local pr, pos, vel = sys:pressure(), sys:positions(), sys:velocities()
    s.p = s.p + 0.5 * (pr.total.xx + pr.total.yy)
    s.sigma = s.sigma - pr.total.xy
    s.engine_kin = s.engine_kin + 0.5 * (pr.kin.xx + pr.kin.yy)
    local m, mu, n = {}, {}, {}
    for b = 1, bins do m[b], mu[b], n[b] = 0, 0, 0 end
    local layer = {}
    for i, p in ipairs(pos) do
      local b = math.min(bins, math.floor((p[2] / L + 0.5) * bins) + 1)
      local u, vy = vel[i][1] - sys.rate * p[2], vel[i][2]
      layer[i] = b
      m[b], mu[b] = m[b] + mass[i], mu[b] + mass[i] * u
      M[b], MU[b], MU2[b] = M[b] + mass[i], MU[b] + mass[i] * u, MU2[b] + mass[i] * u * u
      MV[b] = MV[b] + mass[i] * vy
      s.kin = s.kin + 0.5 * mass[i] * (u * u + vy * vy) / (L * L)
      s.kin_xy = s.kin_xy - mass[i] * u * vy / (L * L)
      s.vy2 = s.vy2 + 0.5 * mass[i] * vy * vy / (L * L)
    end
    for i, p in ipairs(pos) do
      local b = layer[i]
      local u, vy = vel[i][1] - sys.rate * p[2] - mu[b] / m[b], vel[i][2]
      s.kin_now = s.kin_now + 0.5 * mass[i] * (u * u + vy * vy) / (L * L)
      s.kin_xy_now = s.kin_xy_now - mass[i] * u * vy / (L * L)
    end
  end
  -- against the window's layer means: sum m (u - U_b)^2 = sum m u^2 - (sum m u)^2 / sum m
  -- and -sum m (u - U_b) vy = -sum m u vy + sum_b U_b sum m vy
  local layer_x, layer_xy = 0, s.kin_xy
  for b = 1, bins do
    layer_x = layer_x + (MU2[b] - MU[b] * MU[b] / M[b])
    layer_xy = layer_xy + (MU[b] / M[b]) * MV[b] / (L * L)
  end
  local kin_layer = 0.5 * layer_x / (L * L) + s.vy2
  local out = {Q = task.Q, seed = task.seed}
  for k, v in pairs(s) do out[k] = v / samples end
  out.kin_layer, out.kin_xy_layer = kin_layer / samples, layer_xy / samples
  return out
end

local results = bagnold.parallel.map(tasks, run)
if bagnold.estimating then return end

local committed = {}
for _, r in ipairs(bagnold.open(a.data):runs()) do
  if not r.tag and r.phi == a.phi and r.rate == a.rate then
    committed[r.Q] = committed[r.Q] or {}
    table.insert(committed[r.Q], string.format("%.3f", r.Bp_kin / r.Bp))
  end
end

local lines = {}
local function say(fmt, ...) lines[#lines + 1] = string.format(fmt, ...) end
say("# kinetic.lua: phi %g, rate %g, %g strain sampled every 0.01, %d layers, N 1024", a.phi,
    a.rate, a.strain, a.bins)
say("# p^kin / p: bagnold's (imposed profile; engine's own beside), against the layer mean,")
say("# the instantaneous layer mean, n T_g / p with the reference's T_g (twice bagnold's),")
say("# then |sigma^kin| / sigma the same three ways, and the committed runs' p fraction")
say("%-6s %-5s %-8s %-8s %-8s %-8s %-8s %-9s %-9s %-9s  %s", "Q", "seed", "imposed", "engine",
    "layer", "now", "nTg/p", "s_imp", "s_layer", "s_now", "committed")
for _, r in ipairs(results) do
  say("%-6g %-5d %-8.4f %-8.4f %-8.4f %-8.4f %-8.4f %-9.4f %-9.4f %-9.4f  %s", r.Q, r.seed,
      r.kin / r.p, r.engine_kin / r.p, r.kin_layer / r.p, r.kin_now / r.p, 2 * r.kin / r.p,
      math.abs(r.kin_xy) / r.sigma, math.abs(r.kin_xy_layer) / r.sigma,
      math.abs(r.kin_xy_now) / r.sigma,
      table.concat(committed[r.Q] or {}, " "))
end
io.write(table.concat(lines, "\n"), "\n")
