-- test_laws.lua — the dissipation laws and the overdamped dynamics from Lua:
-- in a sheared steady state the shear's work equals what each law
-- dissipates (d(E_el + E_kin)/dt = W - D exactly, so <W> = <D>); a saved
-- state of each continues bit for bit; a sweep keeps the laws apart; misuse
-- is refused with a message. The exact two-body and one-body checks are in
-- tests/unit/test_laws.c.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error

local base = check.tmpdir()

local models = {
  {dissipation = "CDn", name = "CD_n"},
  {dissipation = "CDt", name = "CD_t"},
  {dissipation = "RD0", name = "RD_0"},
  {dissipation = "RD0", dynamics = "overdamped", name = "RD_0"},
}

for _, c in ipairs(models) do
  local what = c.dissipation .. " " .. (c.dynamics or "inertial")
  local sys <close> = bagnold.system{N = 256, phi = 0.80, Q = 1, rate = 1e-3, seed = 3,
                                     dissipation = c.dissipation, dynamics = c.dynamics}
  check.eq(sys.dissipation, c.name, what .. ": sys.dissipation")
  check.eq(sys.dynamics, c.dynamics or "inertial", what .. ": sys.dynamics")
  sys:run{strain = 1}
  local m = sys:measure{strain = 12}  -- a window of 6 strain: errors that converge (CD_t, RD_0 at 2 do not)
  -- W and D are sampled at the same instants and strongly correlated, so the
  -- errors added in quadrature overstate the difference's: a safe bound
  local z = (m.W - m.D) / math.sqrt(m.err.W ^ 2 + m.err.D ^ 2)
  check.ok(math.abs(z) < 3, string.format("%s: W %.5g ± %.2g against D %.5g ± %.2g (z %.1f)",
                                          what, m.W, m.err.W, m.D, m.err.D, z))
  check.ok(m.D > 0, what .. ": the law dissipates")
  if c.dissipation == "RD0" then
    check.eq(m.Bp_dis, 0, what .. ": a drag on single disks adds no pair stress")
  end
  if c.dynamics == "overdamped" then
    check.eq(m.Bp_kin, 0, what .. ": massless disks carry no kinetic stress")
    check.eq(m.Tg, 0, what .. ": and no granular temperature")
  end
  check.eq(m.dissipation, c.name, what .. ": the measurement names its law")
  -- a state saved and loaded continues as the original does
  local file = base .. "/" .. c.dissipation .. (c.dynamics or "") .. ".h5"
  sys:save(file, "s")
  local copy <close> = bagnold.load(file)
  check.eq(copy.dissipation, c.name, what .. ": loaded law")
  check.eq(copy.dynamics, c.dynamics or "inertial", what .. ": loaded dynamics")
  sys:run{strain = 0.1}
  copy:run{strain = 0.1}
  check.eq(check.state_bits(copy), check.state_bits(sys), what .. ": continued bit for bit")
end

-- the tangential dashpot acts: at the same Q and rate CD_t, which damps
-- sliding too, dissipates several times what CD_n does (an observed
-- factor, about 50 here, not an exact one)
do
  local D = {}
  for _, law in ipairs{"CDn", "CDt"} do
    local sys <close> = bagnold.system{N = 256, phi = 0.80, Q = 1, rate = 1e-3, seed = 3,
                                       dissipation = law}
    sys:run{strain = 1}
    D[law] = sys:measure{strain = 1}.D
  end
  check.ok(D.CDt > 2 * D.CDn, string.format("CD_t dissipates %.3g, CD_n %.3g", D.CDt, D.CDn))
end

-- a sweep keeps the laws apart: names, points, tables
do
  local out = base .. "/sweep"
  for _, c in ipairs(models) do
    protocol.sweep{N = 64, phi = 0.8, Q = 1, rates = {1e-3}, strain = 0.1, runs = 1, out = out,
                   overwrite = true, dissipation = c.dissipation, dynamics = c.dynamics}
  end
  local points = protocol.points(bagnold.open(out):runs())
  check.eq(#points, #models, "one point per model")
  local seen = {}
  for _, p in ipairs(points) do seen[p.dissipation .. "/" .. p.dynamics] = p.model end
  check.eq(seen["CD_n/inertial"], "", "the paper's model has no suffix")
  check.eq(seen["RD_0/overdamped"], "RD0_overdamped", "an overdamped point")
  check.ok(bagnold.open(out):has("N64_phi0.8_Q1_rate0.001_run1_CDt"), "a CD_t run's name")
end

-- misuse
E("dissipation = 'RD1' is unknown (CDn, CDt, RD0", bagnold.system,
  {N = 16, phi = 0.5, dissipation = "RD1"})
E("dynamics = 'brownian' is unknown (inertial, overdamped)", bagnold.system,
  {N = 16, phi = 0.5, dissipation = "RD0", dynamics = "brownian"})
E("overdamped dynamics is the massless limit of RD0", bagnold.system,
  {N = 16, phi = 0.5, dynamics = "overdamped"})
E("unknown option 'dissipaton'", bagnold.system, {N = 16, phi = 0.5, dissipaton = "CDt"})
E("read-only", function()
  local sys <close> = bagnold.system{N = 16, phi = 0.5}
  sys.dissipation = "RD0"
end)
E("unknown option 'dynamic'", protocol.sweep,
  {N = 16, phi = 0.5, rates = {1e-3}, strain = 0.1, dynamic = "overdamped"})

os.execute("rm -rf '" .. base .. "'")
check.done()
