-- bagnold.configuration: a configuration of disks read from a file, to
-- start a system from: bagnold.system{configuration = C, Q = ..., rate = ...}
-- (N, phi and the sizes come from C; the rest as for any system).
--
--   configuration.read(path [, {format, frame, diameters}]) -> C
--     format: "xyz", "lammps" or "bagnold" (by default from the name: .xyz,
--       .data / .lmp, .h5); a GSD file converts first, with
--       python3 scripts/from_gsd.py IN.gsd OUT.xyz
--     frame: which frame of an XYZ or bagnold file (default the last)
--     diameters: {[type] = d} where the file names types and no diameters
--       (a LAMMPS atom_style atomic, an XYZ without radius)
--   C = {L, strain, x = {...}, y = {...}, diameter = {...}, vx, vy}: the
--     box side, the Lees-Edwards strain (its offset over L), and per disk its
--     position (y from -L/2 to L/2: the flow is rate y), diameter and, where
--     the file has them, velocity (else the affine profile).
--
-- The box must be square, in the units of the file (bagnold's are d_s, m_0
-- and tau_e: a small disk has d = 1, and its mass is pi d^2 / 2); a tilted
-- one (XYZ's Lattice b = (offset, L), LAMMPS' xy) is a Lees-Edwards cell at
-- strain offset / L. What bagnold writes it reads back: `bagnold export
-- --xyz` and `--lammps`, snapshots and trajectories.
local bagnold = require "bagnold"

local M = {}

local function fail(path, fmt, ...)
  error("bagnold.configuration: " .. path .. ": " .. string.format(fmt, ...), 0)
end

-- The square box (side, tilt) checked, and a position moved to bagnold's
-- frame: origin at the box's middle.
local function box(path, lx, ly, tilt)
  if not (lx > 0 and math.abs(lx - ly) <= 1e-9 * lx) then
    fail(path, "the box is %.17g by %.17g: bagnold's is square (Lees-Edwards in x, periodic "
         .. "in y)", lx, ly)
  end
  return lx, (tilt or 0) / lx
end

local function new(L, strain)
  return {L = L, strain = strain, x = {}, y = {}, diameter = {}}
end

-- One frame of an extended XYZ file: Lattice="ax ay az bx by bz ..." and
-- Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1 (any order; velo and
-- radius optional), as bagnold export --xyz, OVITO and ASE write it.
function M.xyz(path, o)
  local f = io.open(path) or fail(path, "cannot be read")
  local frames = {}
  while true do
    local count = f:read("l")
    if not count or count:match("^%s*$") then break end
    local n = tonumber(count) or fail(path, "a frame starts with %q, not its number of disks",
                                      count)
    frames[#frames + 1] = {n = n, header = f:read("l") or "", lines = {}}
    for i = 1, n do
      frames[#frames].lines[i] = f:read("l") or fail(path, "frame %d ends at disk %d of %d",
                                                    #frames, i - 1, n)
    end
  end
  f:close()
  if #frames == 0 then fail(path, "holds no frame") end
  local k = o.frame or #frames
  local fr = frames[k] or fail(path, "has %d frames, not frame %d", #frames, k)
  local lattice = fr.header:match('Lattice="([^"]+)"') or fail(path, "frame %d has no "
                                                               .. "Lattice=\"...\"", k)
  local a = {}
  for v in lattice:gmatch("%S+") do a[#a + 1] = tonumber(v) end
  if #a ~= 9 or a[2] ~= 0 or a[3] ~= 0 or a[6] ~= 0 then
    fail(path, "Lattice %q is not a 2D cell with a along x", lattice)
  end
  local L, strain = box(path, a[1], a[5], a[4])
  local props = fr.header:match("Properties=(%S+)") or "species:S:1:pos:R:3"
  local column, at = {}, 1
  for name, _, n in props:gmatch("(%w+):(%a):(%d+)") do
    column[name] = at
    at = at + tonumber(n)
  end
  if not column.pos then fail(path, "Properties %s has no pos", props) end
  local c = new(L, strain)
  if column.velo then c.vx, c.vy = {}, {} end
  for i, line in ipairs(fr.lines) do
    local w = {}
    for v in line:gmatch("%S+") do w[#w + 1] = v end
    local x, y = tonumber(w[column.pos]), tonumber(w[column.pos + 1])
    if not (x and y) then fail(path, "disk %d: no position in %q", i, line) end
    c.x[i], c.y[i] = x - L / 2, y - L / 2
    local d = column.radius and 2 * tonumber(w[column.radius])
              or (o.diameters or {})[w[column.species or 1]]
    c.diameter[i] = d or fail(path, "disk %d has no radius: give diameters = {[species] = d}",
                              i)
    if c.vx then c.vx[i], c.vy[i] = tonumber(w[column.velo]), tonumber(w[column.velo + 1]) end
  end
  return c
end

-- A LAMMPS data file (read_data): the box with its tilt xy, "Atoms #
-- sphere" (id type diameter density x y z) or "# atomic" (id type x y z,
-- the diameters by type), and Velocities if there.
function M.lammps(path, o)
  local f = io.open(path) or fail(path, "cannot be read")
  local text = f:read("a")
  f:close()
  local function num(pattern)
    local a, b = text:match(pattern)
    return tonumber(a), tonumber(b)
  end
  local n = num("\n%s*(%d+)%s+atoms") or fail(path, "says no number of atoms")
  local xlo, xhi = num("\n%s*(%S+)%s+(%S+)%s+xlo xhi")
  local ylo, yhi = num("\n%s*(%S+)%s+(%S+)%s+ylo yhi")
  if not (xlo and ylo) then fail(path, "has no xlo xhi and ylo yhi") end
  local tilt = num("\n%s*(%S+)%s+%S+%s+%S+%s+xy xz yz") or 0
  local L, strain = box(path, xhi - xlo, yhi - ylo, tilt)
  local style, atoms = text:match("\nAtoms%s*#?%s*(%a*)[^\n]*\n%s*\n(.-)\n%s*\n")
  if not atoms then atoms = text:match("\nAtoms[^\n]*\n%s*\n(.*)$") end
  if not atoms then fail(path, "has no Atoms section") end
  style = style ~= "" and style or "atomic"
  if style ~= "sphere" and style ~= "atomic" then
    fail(path, "Atoms # %s: bagnold reads sphere (id type diameter density x y z) or atomic "
         .. "(id type x y z)", style)
  end
  local c, by_id = new(L, strain), {}
  for line in atoms:gmatch("[^\n]+") do
    local w = {}
    for v in line:gmatch("%S+") do w[#w + 1] = v end
    local id, d, x, y
    if style == "sphere" then
      id, d, x, y = tonumber(w[1]), tonumber(w[3]), tonumber(w[5]), tonumber(w[6])
    else
      id, x, y = tonumber(w[1]), tonumber(w[3]), tonumber(w[4])
      d = (o.diameters or {})[tonumber(w[2])]
      if not d then fail(path, "atom %s of type %s: give diameters = {[type] = d}", w[1], w[2]) end
    end
    if not (id and x and y and d) then fail(path, "an atom line %q is not %s's", line, style) end
    by_id[#by_id + 1] = {id = id, x = x - xlo - L / 2, y = y - ylo - L / 2, d = d}
  end
  if #by_id ~= n then fail(path, "says %d atoms and lists %d", n, #by_id) end
  table.sort(by_id, function(a, b) return a.id < b.id end)
  local index = {}
  for i, a in ipairs(by_id) do
    c.x[i], c.y[i], c.diameter[i], index[a.id] = a.x, a.y, a.d, i
  end
  local vel = text:match("\nVelocities[^\n]*\n%s*\n(.-)\n%s*\n") or text:match("\nVelocities[^\n]*\n%s*\n(.*)$")
  if vel then
    c.vx, c.vy = {}, {}
    for line in vel:gmatch("[^\n]+") do
      local id, vx, vy = line:match("^%s*(%d+)%s+(%S+)%s+(%S+)")
      local i = index[tonumber(id)]
      if i then c.vx[i], c.vy[i] = tonumber(vx), tonumber(vy) end
    end
    for i = 1, n do
      if not c.vx[i] then fail(path, "Velocities lacks atom %d", by_id[i].id) end
    end
  end
  return c
end

-- A frame of a bagnold file: a snapshot (sys:save), a trajectory or a run
-- file with its state.
function M.bagnold(path, o)
  local ok, t = pcall(bagnold.read_frames, path)
  if not ok then fail(path, "%s", tostring(t):gsub("^bagnold.read_frames: ", "")) end
  local k = o.frame or #t.frames
  local fr = t.frames[k] or fail(path, "has %d frames, not frame %d", #t.frames, k)
  local c = new(t.L, fr.offset / t.L)
  c.vx, c.vy = {}, {}
  for i = 1, t.N do
    c.x[i], c.y[i] = fr.position[i][1], fr.position[i][2]
    c.vx[i], c.vy[i] = fr.velocity[i][1], fr.velocity[i][2]
    c.diameter[i] = t.diameter[i]
  end
  return c
end

local by_extension = {xyz = "xyz", data = "lammps", lmp = "lammps", h5 = "bagnold"}
local readers = {xyz = M.xyz, lammps = M.lammps, bagnold = M.bagnold}

function M.read(path, o)
  o = o or {}
  local format = o.format or by_extension[(path:match("%.(%w+)$") or ""):lower()]
  if path:match("%.gsd$") then
    fail(path, "GSD: convert it first, python3 scripts/from_gsd.py %s OUT.xyz", path)
  end
  if not readers[format] then
    fail(path, "format %s: give format = \"xyz\", \"lammps\" or \"bagnold\"", tostring(format))
  end
  return readers[format](path, o)
end

return M
