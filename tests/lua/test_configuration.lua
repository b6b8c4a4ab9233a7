-- test_configuration.lua — a system started from a configuration file
-- (bagnold.configuration): a sheared state written as a snapshot, as
-- extended XYZ and as a LAMMPS data file (bagnold.export) is read back to
-- the same disks (positions to rounding, diameters, velocities, the
-- Lees-Edwards strain of its cell), and a system made from it has the
-- state's N, phi and sizes; a mixture of three sizes becomes a discrete
-- mixture; what a file cannot give is refused, saying why.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local configuration = require "bagnold.configuration"
local export = require "bagnold.export"
local E = check.check_error

local dir = check.tmpdir()
local s <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-2, seed = 5}
s:run{strain = 0.37}
s:save(dir .. "/c.h5", "a")
export.xyz(dir .. "/c.h5", nil, dir .. "/c.xyz")
export.lammps(dir .. "/c.h5", nil, dir .. "/c.data")
local pos, vel, diam = s:positions(), s:velocities(), s:diameters()

for _, file in ipairs{"c.h5", "c.xyz", "c.data"} do
  local c = configuration.read(dir .. "/" .. file)
  local worst, worst_v = 0, 0
  for i = 1, #pos do  -- x up to an image of the cell (the XYZ's origin is its corner)
    local dx = c.x[i] - pos[i][1]
    dx = dx - s.L * math.floor(dx / s.L + 0.5)
    worst = math.max(worst, math.abs(dx), math.abs(c.y[i] - pos[i][2]))
    worst_v = math.max(worst_v, math.abs(c.vx[i] - vel[i][1]), math.abs(c.vy[i] - vel[i][2]))
    check.ok(c.diameter[i] == diam[i], file .. ": disk " .. i .. "'s diameter")
  end
  check.ok(worst < 1e-12 and worst_v < 1e-15, file .. ": positions and velocities: " .. worst)
  check.near(c.L, s.L, 1e-14 * s.L, file .. ": the box")
  check.near(c.strain, s.strain, 1e-12, file .. ": the cell's strain")
  local t <close> = bagnold.system{configuration = c, rate = 1e-2, Q = 2}
  check.ok(t.N == 64 and math.abs(t.phi - 0.8) < 1e-12 and t.ratio == 1.4 and t.Q == 2,
           file .. ": N, phi and the paper's sizes from the disks, Q as given")
end

-- check_system takes a configuration as bagnold.system does
local ok, model = bagnold.check_system{configuration = configuration.read(dir .. "/c.h5"), Q = 2}
check.ok(ok and model.ratio == 1.4, "check_system of a configuration")

-- three sizes: a discrete mixture, fractions from the counts
local c = configuration.read(dir .. "/c.h5")
c.diameter[1], c.diameter[2] = 1.2, 1.2
local three <close> = bagnold.system{configuration = c, rate = 1e-2}
check.eq(three.mixture, "1:0.46875,1.2:0.03125,1.4:0.5", "a mixture of three sizes")

-- refused, saying why
E("N comes from the configuration", bagnold.system, {configuration = c, N = 64})
E("configuration.y has 3 entries, x has 64", bagnold.system,
  {configuration = {L = c.L, x = c.x, y = {1, 2, 3}, diameter = c.diameter}})
local f = assert(io.open(dir .. "/oblong.xyz", "w"))
f:write('2\nLattice="4 0 0 0 5 0 0 0 1" Properties=species:S:1:pos:R:3:radius:R:1\n'
        .. "small 1 1 0 0.5\nsmall 3 3 0 0.5\n")
f:close()
E("the box is 4 by 5: bagnold's is square", configuration.read, dir .. "/oblong.xyz")
f = assert(io.open(dir .. "/bare.xyz", "w"))
f:write('2\nLattice="4 0 0 0 4 0 0 0 1" Properties=species:S:1:pos:R:3\nA 1 1 0\nB 3 3 0\n')
f:close()
E("disk 1 has no radius: give diameters", configuration.read, dir .. "/bare.xyz")
local bare = configuration.read(dir .. "/bare.xyz", {diameters = {A = 1, B = 1.4}})
check.ok(bare.diameter[2] == 1.4 and bare.vx == nil, "diameters by species; no velocities")
E("convert it first, python3 scripts/from_gsd.py", configuration.read, dir .. "/x.gsd")
check.done()
