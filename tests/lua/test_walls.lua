-- test_walls.lua — walls and gravity (walls.h, gravity.h) against what is
-- known exactly: a disk's free fall, its bounce off a flat wall (the
-- disks' law with the mirror image: the pair's restitution at 2Q), its
-- rest on a flat wall (the overlap 2 r m g), energy kept by flat and rough
-- walls without dissipation, the layers' stresses summing to the box's,
-- a resumed run bit for bit under each way the top wall moves, a top wall
-- driven by a shear stress and one held at a pressure transmitting them on
-- average, bagnold.profile over a Couette flow, and the options' checks;
-- with friction, a disk sliding on a flat wall: its deceleration mu g, its
-- angular momentum about the contact point kept, rolling at 2/3 of its
-- speed at the end, the friction's runs resumed bit for bit, and the
-- energy balance dE/dt = W - D with the walls' and gravity's power.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local E = check.check_error

-- two disks, the first at (0, y) moving at (0, vy), the second far away
local function pair(L, y, vy)
  return {L = L, x = {0, 0.3 * L}, y = {y, 0.1 * L}, diameter = {1, 1}, vx = {0, 0}, vy = {vy, 0}}
end

-- free fall: velocity Verlet integrates a constant force exactly
do
  local g, angle = 1e-3, 30
  local s <close> = bagnold.system{configuration = pair(20, 5, 0), Q = 1,
                                   walls = {kind = "flat", top = "none"},
                                   gravity = {g = g, angle = angle}}  -- 5 d_s down, far from the floor
  s:run{steps = 1000}
  local v, t = s:velocities()[1], s.time
  check.near(v[1], g * t * math.sin(math.rad(angle)), 1e-12, "free fall, v_x = g t sin a")
  check.near(v[2], -g * t * math.cos(math.rad(angle)), 1e-12, "free fall, v_y = -g t cos a")
end

-- a bounce off a flat wall: the disk meets its mirror image, the pair at
-- 2h whose dashpot sees half the pair's relative velocity, so e(Q) is the
-- head-on pair's e(2Q), at the same step to rounding
for _, Q in ipairs{1, 5} do
  local L, v0 = 10, -0.01
  local s <close> = bagnold.system{configuration = pair(L, -L / 2 + 1 + 0.52, v0), Q = Q,
                                   walls = {kind = "flat"}}
  local n = 0
  repeat
    s:run{steps = 1}
    n = n + 1
  until (s:velocities()[1][2] > 0 and s:positions()[1][2] - s.wall.bottom > 0.5) or n > 10000
  local e = s:velocities()[1][2] / -v0
  local c = bagnold.collide{pair = "ss", Q = 2 * Q, dt = s.dt}
  check.near(e, c.e, 1e-12, string.format("flat wall at Q %g: e %.12g is the pair's at 2Q", Q, e))
  check.near(e, c.e_exact, 0.02, "and near the exact " .. c.e_exact)
end

-- at rest on a flat wall under gravity: the mirror pair's overlap
-- xi = 2 r m g balances the weight, h = r (1 - xi)
do
  local g, m, r = 1e-3, math.pi / 2, 0.5
  local s <close> = bagnold.system{configuration = pair(10, -3.4, 0), Q = 0.5,
                                   walls = {kind = "flat", top = "none"}, gravity = {g = g}}
  s:run{time = 2000}
  check.near(s:positions()[1][2] - s.wall.bottom, r * (1 - 2 * r * m * g), 1e-12,
             "resting height on a flat wall")
end

-- without dissipation the walls keep the energy (a flat wall's contact
-- counts half its mirror pair's: the mirror is no disk); the start
-- relaxed at Q 1 first, a random start being violent
for _, kind in ipairs{"flat", "rough"} do
  local s <close> = bagnold.system{N = 64, phi = 0.5, Q = 1, dt = 0.01, seed = 4, walls = {kind = kind}}
  s:run{time = 100}
  s.Q = math.huge
  local lo, hi = math.huge, -math.huge
  for _ = 1, 100 do
    s:run{time = 1}
    local en = s:energy().total
    lo, hi = math.min(lo, en), math.max(hi, en)
  end
  check.ok((hi - lo) / hi < 5e-5, string.format("%s walls keep the energy: spread %.3g", kind,
                                                  (hi - lo) / hi))
end

-- a disk sliding on a flat wall with friction: the wall's force at its
-- contact point has no torque about that point, so m r v - I w = m r v0
-- at every step (velocity Verlet kicks v and w with the same mean force);
-- while it slides the Coulomb limit decelerates it at mu g, and from
-- t = v0 / (3 mu g) it rolls at 2 v0 / 3, its spring ringing about that
-- (the mean over many periods). Two disks half a box apart do the same,
-- never meeting.
for _, Q in ipairs{1, 10} do
  local g, v0, r, mu, L = 1e-3, 0.05, 0.5, 0.1, 40
  local m, y = math.pi * r * r, -L / 2 + 1 + r * (1 - 2 * r * math.pi * r * r * g)
  local I = m * r * r / 2
  local s <close> = bagnold.system{configuration = {L = L, x = {0, L / 2}, y = {y, y},
                                                    diameter = {1, 1}, vx = {v0, v0},
                                                    vy = {0, 0}},
                                   Q = Q, walls = {kind = "flat", top = "none"},
                                   gravity = {g = g}, friction = {mu = mu}}
  local worst, t_roll = 0, v0 / (3 * mu * g)
  local function speed()
    local v, w = s:velocities()[1][1], s:spins()[1]
    worst = math.max(worst, math.abs(m * r * v - I * w - m * r * v0) / (m * r * v0))
    return v
  end
  while s.time < t_roll / 2 do s:run{steps = 10}; speed() end
  -- the spring takes a fraction of its period to reach the limit: 1e-3 of v0
  check.near(speed(), v0 - mu * g * s.time, 1e-3 * v0,
             string.format("Q %g: sliding, v = v0 - mu g t", Q))
  while s.time < 2 * t_roll do s:run{steps = 10}; speed() end
  local sum, n, t0 = 0, 0, s.time
  while s.time < t0 + 1000 do s:run{steps = 1}; sum = sum + speed(); n = n + 1 end
  check.near(sum / n, 2 * v0 / 3, 1e-4 * v0, string.format("Q %g: rolling at 2 v0 / 3: %.8g v0",
                                                            Q, sum / n / v0))
  check.ok(worst < 1e-12, string.format("Q %g: angular momentum about the contact kept to %.2g",
                                        Q, worst))
  check.eq(s:velocities()[2][1], s:velocities()[1][1], "the second disk as the first")
end

-- the energy balance between walls, dE/dt = W - D: W the power the
-- moving top wall delivers through its contacts and gravity's, D every
-- contact's dissipation (the walls' with friction's slides). Summed step
-- by step over 400 tau_e, the slides' loss as it fell in each step and
-- the rest by the trapezoid rule (as test_friction.c's balance), what it
-- misses is the step's: below 2e-3 of D at dt = 0.05, and at half the
-- step 3 times less without friction (O(dt^2): 3.4 measured), 2 times
-- with (2.5-2.7; the pairs' own springs in a sheared box converge as
-- that, 2.9 and then 2.1, the contacts' openings between steps); the
-- top wall's vertical velocity left out of a spring's slide made it
-- grow 5-fold instead, and a term left out misses O(1).
for _, c in ipairs{{walls = {kind = "rough", velocity = 0.02, pressure = 1e-3}, gain = 3},
                   {walls = {kind = "rough", velocity = 0.02, pressure = 1e-3},
                    friction = {mu = 0.5}, gain = 2},
                   {walls = {kind = "flat", top = "none"}, friction = {mu = 0.3},
                    gravity = {g = 1e-3, angle = 25}, gain = 2}} do
  local missed = {}
  for k, dt in ipairs{0.05, 0.025} do
    local s <close> = bagnold.system{N = 128, phi = 0.8, Q = 1, seed = 3, dt = dt,
                                     walls = c.walls, gravity = c.gravity, friction = c.friction}
    s:run{time = 500}
    local first = s:energy()
    local before, work, loss = first, 0, 0
    for _ = 1, math.floor(400 / dt + 0.5) do
      s:run{steps = 1}
      local e = s:energy()
      work = work + 0.5 * dt * (before.W + e.W)
      loss = loss + 0.5 * dt * (before.D - before.D_slide + e.D - e.D_slide) + dt * e.D_slide
      before = e
    end
    missed[k] = math.abs(before.total - first.total - work + loss) / loss
  end
  local what = c.walls.kind .. " walls" .. (c.friction and ", friction" or "")
               .. (c.gravity and ", gravity" or "")
  check.ok(missed[1] < 2e-3, string.format("%s: the balance misses %.2g of D", what, missed[1]))
  check.ok(missed[2] < missed[1] / c.gain,
           string.format("%s: and %.2g at half the step", what, missed[2]))
end

-- the layers' contact stresses sum to the box's (walls' contacts included;
-- with friction, the springs' tangential part too)
for _, friction in ipairs{false, true} do
  local s <close> = bagnold.system{N = 128, phi = 0.8, Q = 1, seed = 2,
                                   walls = {kind = "rough", velocity = 0.01},
                                   friction = friction and {mu = 0.5} or nil}
  s:run{time = 200}
  local p, l = s:pressure(), s:layers{bins = 7}
  for _, part in ipairs(friction and {"el", "dis", "tan"} or {"el", "dis"}) do
    for _, c in ipairs{"xx", "xy", "yy"} do
      local sum = 0
      for k = 1, #l.y do sum = sum + l[part .. "_" .. c][k] * l.dy / s.L end
      check.near(sum, p[part][c], 1e-12 * math.abs(p[part].xx), "layers sum to " .. part .. "." .. c)
    end
  end
  local area = 0
  for k = 1, #l.y do area = area + l.phi[k] * l.dy end
  check.near(area / s.wall.height, s.phi, 1e-12, "the layers' phi is the channel's")
end

-- a resumed run repeats the uninterrupted one bit for bit: the top wall
-- at a velocity and a pressure, at a shear stress and a pressure, and a
-- free surface under gravity
local dir = check.tmpdir()
for k, w in ipairs{{kind = "rough", velocity = 0.02, pressure = 2e-3},
                   {kind = "flat", shear_stress = 2e-4, pressure = 1e-3, time = 500},
                   {kind = "rough", top = "none"},
                   {kind = "rough", velocity = 0.02, pressure = 2e-3, mu = 0.5},
                   {kind = "flat", top = "none", mu = 1}} do
  local mu = w.mu
  w.mu = nil
  local s <close> = bagnold.system{N = 128, phi = 0.8, Q = 1, seed = 2, walls = w,
                                   gravity = w.top and {g = 1e-3, angle = 20} or nil,
                                   friction = mu and {mu = mu} or nil}
  s:run{time = 300}
  local file = dir .. "/w" .. k .. ".h5"
  s:save(file, "a")
  local t <close> = bagnold.load(file, "a")
  s:run{time = 100}
  t:run{time = 100}
  local what = w.kind .. (mu and " frictional" or "") .. " walls"
  check.eq(check.state_bits(s), check.state_bits(t), what .. ", resumed bit for bit")
  check.eq(s.wall.height, t.wall.height, "and the top wall with it")
  if mu then
    check.eq(table.concat(s:spins(), " "), table.concat(t:spins(), " "), "and the spins")
    check.eq(s:energy().total, t:energy().total, "and the springs' energy")
  end
end
os.execute("rm -rf '" .. dir .. "'")

-- the top wall transmits what it imposes, on average: M dU/dt = s0 L + F_x
-- gives <-F_x / L> = s0 less the change of U over the window; and its
-- height, M dV/dt = F_y - P L - M V / tau, gives <F_y / L> = P less the
-- changes of V and H
do
  local s0, P = 2e-4, 1e-3
  local s <close> = bagnold.system{N = 256, phi = 0.8, Q = 1, seed = 3,
                                   walls = {kind = "rough", shear_stress = s0, pressure = P}}
  s:run{time = 2000}
  local u0, v0, h0, n = s.wall.velocity, s.wall.vy, s.wall.height, 2000
  local fx, fy = bagnold.average(), bagnold.average()
  for _ = 1, n do
    s:run{steps = 10}
    fx:add(-s.wall.force_x / s.L)
    fy:add(s.wall.force_y / s.L)
  end
  local M = math.pi / 2 * s.L  -- the wall's mass: its layer's
  local T = n * 10 * s.dt
  local du = M * (s.wall.velocity - u0) / (s.L * T)
  local dv = M * (s.wall.vy - v0 + (s.wall.height - h0) / s.walls_time) / (s.L * T)
  check.near(fx:mean() + du, s0, 4 * fx:error(),
             string.format("shear stress transmitted: %.4g +- %.2g", fx:mean(), fx:error()))
  check.near(fy:mean() - dv, P, 4 * fy:error(),
             string.format("pressure held: %.4g +- %.2g", fy:mean(), fy:error()))
end

-- bagnold.profile over a plane Couette flow: the velocity rises from the
-- floor to the moving wall, each layer's mean with its error, mu and I
-- from the means, and the long-format CSV has a row per layer and quantity
do
  local profile = require "bagnold.profile"
  local s <close> = bagnold.system{N = 256, phi = 0.8, Q = 1, seed = 5,
                                   walls = {kind = "rough", velocity = 0.05}}
  s:run{time = 2000}
  local prof = profile.measure(s, {time = 1000, every = 5, bins = 4})
  check.eq(#prof.y, 4, "four layers")
  check.eq(prof.samples, 200, "a sample every 5 tau_e")
  for k = 2, 4 do
    check.ok(prof.vx[k] > prof.vx[k - 1], "v_x rises towards the moving wall, layer " .. k)
  end
  check.ok(prof.vx[1] > 0 and prof.vx[4] < 0.05, "between the walls' velocities")
  -- the stresses decorrelate within the window, and have errors; the
  -- velocity profile's slow mode often not (seeds 1-6: a NaN, the
  -- estimator's refusal of a series correlated at its longest blocks, in
  -- half the layers), so its error is > 0 or NaN, never 0
  check.ok(prof.mu[2] > 0 and prof.I[2] > 0 and prof.err.p[2] > 0 and prof.err.mu[2] > 0,
           "mu, I and errors")
  check.ok(not (prof.err.vx[2] <= 0), "v_x's error is > 0 or refused (NaN)")
  check.near(prof.mu[2], prof.sigma[2] / prof.p[2], 1e-15, "mu is sigma / p of the means")
  local path = os.tmpname()
  profile.write(prof, path)
  local lines = 0
  for _ in io.lines(path) do lines = lines + 1 end
  check.eq(lines, 1 + 4 * #prof.quantities, "the CSV: a header and a row per layer and quantity")
  local back = profile.read(path)
  for _, q in ipairs(prof.quantities) do
    for k = 1, 4 do
      check.eq(back[q][k], prof[q][k], "read back to the bit: " .. q)
      check.eq(back.err[q][k], prof.err[q][k], "and its error")
    end
  end
  local dir = check.tmpdir()
  local drawn = profile.figure(back, dir, "p")
  check.ok(drawn and io.open(dir .. "/p.png") ~= nil, "its figure drawn")
  -- the profile file: the profile and the system it ended in, which
  -- continues as the system itself does; a second profile beside the first
  local file = dir .. "/flow.h5"
  profile.save(prof, file, s, "couette")
  local kept = profile.read(file)
  check.eq(table.concat(kept.quantities, " "), table.concat(prof.quantities, " "),
           "the file's quantities")
  check.eq(kept.samples, prof.samples, "and its samples")
  for _, q in ipairs(prof.quantities) do
    for k = 1, 4 do
      check.eq(kept[q][k], prof[q][k], "the file read back to the bit: " .. q)
      check.eq(kept.err[q][k], prof.err[q][k], "and its error")
    end
  end
  -- between walls y is no periodic direction, to readers of the file: H5MD's
  -- box says so (boundary periodic, none), and the XYZ export's pbc with it
  local frames = bagnold.read_frames(file, "couette")
  check.ok(frames.walled, "the H5MD box's y is not periodic between walls")
  require("bagnold.export").xyz(file, "couette", dir .. "/flow.xyz")
  local xyz = io.open(dir .. "/flow.xyz"):read("a")
  check.ok(xyz:find('pbc="T F F"', 1, true) ~= nil, "the XYZ export: pbc T F F")
  local t <close> = bagnold.load(file, "couette")
  local u <close> = s:copy()
  t:run{time = 50}
  u:run{time = 50}
  check.eq(check.state_bits(t), check.state_bits(u), "its system continues bit for bit")
  E("already holds a profile 'couette'", profile.save, prof, file, s, "couette")
  profile.save(prof, file, s, "again")
  check.eq(profile.read(file, "couette").vx[1], prof.vx[1], "the first kept beside a second")
  E("holds 2 profiles (again, couette): say which one", profile.read, file)
  E("holds no profile 'none'", profile.read, file, "none")
  -- a profile and its snapshot share a name: neither overwrites the other's,
  -- and a snapshot saved beside them keeps them
  E("holds a profile 'couette', whose system its snapshot", s.save, s, file, "couette",
    {replace = true})
  s:save(file, "later")
  check.eq(profile.read(file, "again").vx[1], prof.vx[1], "a snapshot saved keeps the profiles")
  E("already holds a snapshot 'later'", profile.save, prof, file, s, "later")
  s:save(dir .. "/snapshot.h5", "x")
  E("holds no profile (no /profiles", profile.read, dir .. "/snapshot.h5")
  E("save_profile: column 'vx' has no 'vx_err' beside it", bagnold.save_profile, dir .. "/b.h5",
    "p", s, {samples = 1, every = 1, columns = {y = {1}, vx = {1}}})
  E("save_profile: samples = 1.5 must be a whole number", bagnold.save_profile, dir .. "/b.h5",
    "p", s, {samples = 1.5, every = 1, columns = {y = {1}}})
  E("save_profile: column 'y', layer 1 is not a number", bagnold.save_profile, dir .. "/b.h5",
    "p", s, {samples = 1, every = 1, columns = {y = {"1"}}})
  E("is a CSV, which holds one profile", profile.read, path, "couette")
  os.execute("rm -rf '" .. dir .. "'")
  os.remove(path)
  E("is no profile", profile.read, arg[0])
  E("profile.measure: unknown option 'bin'", profile.measure, s, {time = 10, bin = 3})
  E("time (the length, in tau_e) must be a number > 0", profile.measure, s, {bins = 3})
  E("layers: bins = 0.5 must be a whole number", s.layers, s, {bins = 0.5})
end

-- a picture of a flow between walls is drawn (analysis/picture.c: the
-- walls in grey, the box's images along x only; what it shows is judged
-- by eye, not here)
do
  local s <close> = bagnold.system{N = 128, phi = 0.8, Q = 1, seed = 2,
                                   walls = {kind = "rough", velocity = 0.02}}
  local path = os.tmpname() .. ".png"
  s:picture(path, {size = 400})
  local f = io.open(path, "rb")
  check.ok(f and #f:read("a") > 1000, "the picture is written")
  if f then f:close() end
  os.remove(path)
end

-- what walls and gravity cannot go with, each named
local base = {N = 64, phi = 0.8, Q = 1, walls = {kind = "rough"}}
local function with(extra) return check.with(base, extra) end
E("walls with rate = 0.001: between walls the box is not sheared", bagnold.system, with{rate = 1e-3})
E("walls with friction.rolling = 0.1 are not implemented", bagnold.system,
  with{friction = {mu = 0.5, rolling = 0.1}})
E("walls with friction.tangential = \"mindlin\" are not implemented", bagnold.system,
  with{friction = {mu = 0.5, tangential = "mindlin"}, alpha = 2.5})
E("walls.top = \"none\" (a free surface) with walls.velocity", bagnold.system,
  with{walls = {kind = "flat", top = "none", velocity = 0.1}})
E("give one", bagnold.system, with{walls = {kind = "flat", velocity = 0.1, shear_stress = 1e-4}})
E("walls: kind = 'bumpy' is unknown (none, flat, rough)", bagnold.system,
  with{walls = {kind = "bumpy"}})
E("unknown option 'speed'", bagnold.system, with{walls = {kind = "flat", speed = 1}})
E("gravity.angle = 120", bagnold.system, with{gravity = {g = 1e-3, angle = 120}})
E("gravity without walls", bagnold.system, {N = 64, phi = 0.8, Q = 1, gravity = {g = 1e-3}})
E("gravity: option 'g' (gravity's acceleration) is required", bagnold.system,
  with{gravity = {angle = 10}})
E("walls: option 'kind' (the walls) is required", bagnold.system, {N = 64, phi = 0.8, walls = {}})
E("walls.velocity without walls (walls.kind is \"none\")", bagnold.system,
  {N = 64, phi = 0.8, walls = {kind = "none", velocity = 0.1}})
E("walls.time without walls.pressure or walls.shear_stress", bagnold.system,
  with{walls = {kind = "rough", velocity = 0.1, time = 5}})
E("walls.diameter with flat walls", bagnold.system, with{walls = {kind = "flat", diameter = 2}})
E("the channel's height H = ", bagnold.system,
  {N = 16, phi = 0.5, Q = 1, walls = {kind = "rough", diameter = 8}})
E("walls with pressure = 0.001: the box's barostat and walls do not go together", bagnold.system,
  with{pressure = 1e-3})
do
  local s <close> = bagnold.system(base)
  E("measure: a flow between walls has no shear rate", s.measure, s, {time = 10})
  E("oscillate: it shears the Lees-Edwards box", s.oscillate, s, {amplitude = 1e-3, period = 100})
  E("within the box's [-L/2, L/2]", s.layers, s, {from = -100, to = 1})
  local profile = require "bagnold.profile"
  E("sys must be a system", profile.measure, nil, {time = 10})
  E("its options must be a table", profile.measure, s)
  E("every = 0 must be a number of at least the step", profile.measure, s, {time = 10, every = 0})
  E("must be a number > 0, finite", profile.measure, s, {time = math.huge})
  E("the first argument must be a profile", profile.write, s:layers{bins = 2}, os.tmpname())
end
-- the layers' phi over the whole Lees-Edwards box is the box's: a disk
-- across its edge spreads over both ends
do
  local s <close> = bagnold.system{N = 64, phi = 0.8, Q = 1, rate = 1e-3}
  s:run{strain = 0.5}
  local l, sum = s:layers{bins = 7}, 0
  for k = 1, 7 do sum = sum + l.phi[k] / 7 end
  check.near(sum, s.phi, 1e-12, "the Lees-Edwards box's layers hold its phi")
  -- and their momentum is the disks': a disk unwrapped past the box's
  -- edge between rebuilds is binned as its image, with its image's
  -- velocity (without that, the mean v_x was off by 1e-3 at rate 1e-2)
  s.rate = 1e-2
  local worst = 0
  for _ = 1, 20 do
    s:run{steps = 7}
    local one, v, d = s:layers{bins = 1}, s:velocities(), s:diameters()
    local p, m = 0, 0
    for i = 1, #v do
      local mi = math.pi / 2 * d[i] ^ 2
      p, m = p + mi * v[i][1], m + mi
    end
    worst = math.max(worst, math.abs(one.vx[1] - p / m))
  end
  check.ok(worst < 1e-15, "the layer's mean v_x is the disks' (off by " .. worst .. ")")
  local prof = require("bagnold.profile").measure(s, {time = 100, every = 1, bins = 4})
  local sxy, syy = 0, 0
  for k = 1, 4 do sxy, syy = sxy + prof.y[k] * prof.vx[k], syy + prof.y[k] ^ 2 end
  check.near(sxy / syy, 1e-2, 0.2e-2, "the layers' v_x follows rate y")
end
E("walls.spacing = 2.5: the glued disks' gaps", bagnold.system,
  with{walls = {kind = "rough", spacing = 2.5}})
E("every disk's centre must lie between", bagnold.system,
  {configuration = pair(10, -4.8, 0), Q = 1, walls = {kind = "flat"}})
check.done()
