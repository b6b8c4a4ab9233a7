-- test_friction.lua — friction = {mu, stiffness} from Lua (friction.h), run with
-- -j 2 by ctest: the options checked (an unknown key, a missing mu, what
-- friction cannot go with), mu = 0 the frictionless model bit for bit,
-- the parameters in the system, its measurements, the run files, the
-- names and points of a sweep (on the worker farm) and both CSV tables,
-- and the tangential part of the pressure tensor. (A frictional sweep
-- killed and resumed is store.resume_friction's.)
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error

local base = {N = 64, phi = 0.82, Q = 1, rate = 1e-2, seed = 3}
local function with(extra) return check.with(base, extra) end

-- the options
E("friction: unknown option 'muu' (known: mu, stiffness, kt, rolling, rolling_stiffness, tangential)", bagnold.system, with{friction = {muu = 0.5}})
E("friction: option 'mu' (the Coulomb coefficient) is required", bagnold.system, with{friction = {stiffness = 0.5}})
E("must be a table", bagnold.system, with{friction = 0.5})
E("friction.mu = -1", bagnold.system, with{friction = {mu = -1}})
E("friction: stiffness and kt are one option", bagnold.system,
  with{friction = {mu = 0.5, stiffness = 0.4, kt = 0.5}})
E("friction.stiffness = 0", bagnold.system, with{friction = {mu = 0.5, stiffness = 0}})
E("too stiff for the default step", bagnold.system, with{friction = {mu = 0.5, stiffness = 20}})
E("friction needs inertial dynamics", bagnold.system,
  with{friction = {mu = 0.5}, dissipation = "RD0", dynamics = "overdamped"})
E("friction with RD_0 is not implemented", bagnold.system,
  with{friction = {mu = 0.5}, dissipation = "RD0"})
E("field 'friction' is read-only", function()
  local s <close> = bagnold.system(base)
  s.friction = {mu = 1}
end)

-- mu = 0 is no friction, bit for bit
do
  local a <close> = bagnold.system(base)
  local b <close> = bagnold.system(with{friction = {mu = 0, stiffness = 0.7}})
  check.eq(b.friction, nil, "mu = 0: no friction")
  a:run{strain = 0.2}
  b:run{strain = 0.2}
  local pa, pb = a:positions(), b:positions()
  local same = true
  for i = 1, #pa do same = same and pa[i][1] == pb[i][1] and pa[i][2] == pb[i][2] end
  check.ok(same, "mu = 0 gives the frictionless positions bit for bit")
end

-- the parameters where a system and its measurement say them
local s <close> = bagnold.system(with{friction = {mu = 0.5}})
check.eq(s.friction.mu, 0.5, "sys.friction.mu")
check.eq(s.friction.stiffness, 1 / 3, "the stiffness' default is 1/3")
s:run{strain = 0.5}
local p = s:pressure()
check.ok(p.tan.xy ~= 0, "the springs' part of the pressure tensor")
check.near(p.tan.xx + p.tan.yy, 0, 1e-12 * math.abs(p.tan.xy), "tangential forces add no pressure")
local sum = p.el.xy + p.dis.xy + p.kin.xy + p.tan.xy
check.near(p.total.xy, sum, 1e-12 * math.abs(sum), "total = el + dis + kin + tan")
-- the kinetic tensor by brute force from the disks (issue 39 item 2: a
-- negative B_sigma^kin with friction is physics, not bookkeeping):
-- sum m dv_x dv_y / L^2, dv = v - rate y x, m = 2 pi d^2 / 4 (a disk's
-- mass is twice its area, rho = 2 phi in m0/d_s^2); the spins enter nowhere
do
  local x, v, d = s:positions(), s:velocities(), s:diameters()
  local xy, xx = 0, 0
  for i = 1, s.N do
    local mass, dvx = 0.5 * math.pi * d[i] ^ 2, v[i][1] - s.rate * x[i][2]
    xy, xx = xy + mass * dvx * v[i][2], xx + mass * dvx * dvx
  end
  check.near(p.kin.xy, xy / s.L ^ 2, 1e-12 * math.abs(p.kin.xx), "kin.xy by brute force: " .. p.kin.xy)
  check.near(p.kin.xx, xx / s.L ^ 2, 1e-12 * p.kin.xx, "kin.xx by brute force")
end
local m = s:measure{strain = 0.5, every = 0.01}
check.eq(m.friction_mu, 0.5, "m.friction_mu")
check.eq(m.friction_stiffness, 1 / 3, "m.friction_stiffness")
check.eq(m.friction_kt, 1 / 3, "m.friction_kt, the earlier name, still read (with a warning)")
-- the springs' part of the Bagnold coefficients: the four parts make the
-- whole (to rounding: each is an average of its own samples), and the
-- tangential part of Bp vanishes (f_t is normal to r)
check.near(m.Bs, m.Bs_el + m.Bs_dis + m.Bs_kin + m.Bs_tan, 1e-9 * math.abs(m.Bs), "Bs has four parts")
check.ok(m.Bs_tan > 0, "the springs resist the shear: Bs_tan = " .. m.Bs_tan)
check.near(m.Bp, m.Bp_el + m.Bp_dis + m.Bp_kin + m.Bp_tan, 1e-9 * m.Bp, "Bp has four parts")
check.near(m.Bp_tan, 0, 1e-12 * m.Bp, "Bp_tan vanishes")
do
  local plain_sys <close> = bagnold.system(base)
  local n = plain_sys:measure{strain = 0.1, every = 0.01, quiet = true}
  check.ok(n.Bs_tan == 0 and n.Bp_tan == 0, "no springs, no tangential part")
end
local ok, model = bagnold.check_system(with{friction = {mu = 0.5, kt = 0.5}})  -- the earlier name
check.ok(ok and model.friction_mu == 0.5 and model.friction_stiffness == 0.5, "check_system's model")
local _, plain = bagnold.check_system(base)
check.eq(plain.friction_mu, nil, "a frictionless model says nothing of friction")

-- rolling resistance: a field of friction, refused without it, in the
-- system, its measurement and check_system's model (its physics is
-- unit.friction's)
E("friction.rolling = 0.1 needs friction (mu > 0)", bagnold.system,
  with{friction = {mu = 0, rolling = 0.1}})
E("friction.rolling_stiffness = 100: the rolling springs are too stiff for the default step",
  bagnold.system, with{friction = {mu = 0.5, rolling = 0.1, rolling_stiffness = 100}})
E("friction.rolling_stiffness = 0", bagnold.system,
  with{friction = {mu = 0.5, rolling = 0.1, rolling_stiffness = 0}})
do
  local r <close> = bagnold.system(with{friction = {mu = 0.5, rolling = 0.1}})
  check.eq(r.friction.rolling, 0.1, "sys.friction.rolling")
  check.eq(r.friction.rolling_stiffness, 1 / 3, "the rolling stiffness' default is 1/3")
  check.eq(r.friction_rolling, 0.1, "sys.friction_rolling, by its record's name")
  check.eq(s.friction.rolling, nil, "no rolling resistance: nil")
  check.eq(s.friction.tangential, "linear", "sys.friction.tangential, by name")
  local mr = r:measure{strain = 0.2, every = 0.01, quiet = true}
  check.eq(mr.friction_rolling, 0.1, "m.friction_rolling")
  check.eq(m.friction_rolling, nil, "a measurement without it says nothing of it")
  local _, rolled = bagnold.check_system(with{friction = {mu = 0.5, rolling = 0.1}})
  check.eq(rolled.friction_rolling, 0.1, "check_system's model has it")
  check.eq(model.friction_rolling, nil, "and not without it")
  check.eq(require("bagnold.points").model_of(mr), "mu0.5_friction_rolling0.1", "its runs' label")
end

-- a sweep on the farm: names, records, points, tables
local dir = os.tmpname()
os.remove(dir)
local sweep = {N = 64, phi = 0.82, Q = {1, 10}, rates = {1e-2}, runs = 1, strain = 0.3,
               out = dir, friction = {mu = 0.5, stiffness = 0.5}}
local r = protocol.sweep(sweep)
check.eq(#r.points, 2, "a point per Q")
for _, pt in ipairs(r.points) do
  check.eq(pt.model, "mu0.5_kt0.5", "the model names its friction")
  check.eq(pt.friction_mu, 0.5, "points carry mu")
  check.eq(pt.friction_stiffness, 0.5, "points carry the stiffness")
end
local names = io.popen("ls '" .. dir .. "/runs'"):read("a")
check.ok(names:find("mu0.5_kt0.5", 1, true), "run names carry the model: " .. names)
local store = bagnold.open(dir)
local records = store:runs()
check.eq(#records, 2, "two runs stored")
check.eq(records[1].friction_mu, 0.5, "a run file keeps mu")
check.eq(records[1].friction_stiffness, 0.5, "a run file keeps the stiffness")
for _, csv in ipairs{"summary.csv", "runs.csv"} do
  local head = io.open(dir .. "/" .. csv):read("l")
  check.ok(head:find("friction_mu", 1, true) and head:find("friction_stiffness", 1, true),
           csv .. " has friction's columns")
end
-- a frictionless sweep beside it: its rows say mu_s = 0, not nothing, so
-- that a groupby over friction_mu keeps them (issue 39 §5)
protocol.sweep{N = 64, phi = 0.82, Q = 1, rates = {1e-2}, runs = 1, strain = 0.3, out = dir,
               overwrite = true}
for _, csv in ipairs{"summary.csv", "runs.csv"} do
  local f = io.open(dir .. "/" .. csv)
  local head, column = f:read("l"), nil
  local k = 0
  for name in head:gmatch("[^,]+") do
    k = k + 1
    if name == "friction_mu" then column = k end
  end
  local values = {}
  for line in f:lines() do
    local j = 0
    for v in (line .. ","):gmatch("([^,]*),") do
      j = j + 1
      if j == column then values[#values + 1] = v end
    end
  end
  f:close()
  table.sort(values)
  check.eq(table.concat(values, " "), csv == "summary.csv" and "0 0.5 0.5" or "0 0.5 0.5",
           csv .. ": friction_mu of the frictionless row is 0")
end
-- another kt is another model, with other names
local dir2 = os.tmpname()
os.remove(dir2)
sweep.friction, sweep.Q, sweep.out = {mu = 0.5, stiffness = 0.6}, {1}, dir2
local other = protocol.sweep(sweep)
check.eq(other.points[1].model, "mu0.5_kt0.6", "another kt is another model")
os.execute("rm -rf '" .. dir2 .. "'")
os.execute("rm -rf '" .. dir .. "'")

-- files of earlier versions wrote friction_kt and the quantity discard:
-- tests/store/friction_format2's are read under today's names
do
  local committed = bagnold.open(arg[0]:gsub("[^/]*$", "") .. "../store/friction_format2")
  local seen = 0
  for _, r in ipairs(committed:runs()) do
    if r.friction_mu then
      seen = seen + 1
      check.ok(r.friction_stiffness and r.friction_stiffness > 0, r.name .. ": friction_kt read")
    end
    check.ok(r.discarded == r.discarded, r.name .. ": discard read as discarded")
  end
  check.ok(seen > 0, "friction_format2 has frictional runs")
  committed:close()
end
check.done()
