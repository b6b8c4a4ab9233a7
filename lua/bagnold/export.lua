-- bagnold.export: configurations as other programs read them.
--
--   bagnold export FILE [NAME] --xyz OUT.xyz [--elements small=H,big=He]
--   bagnold export FILE [NAME] --lammps OUT.data
--   require("bagnold.export").xyz(FILE, NAME, OUT [, {small = "H", big = "He"}])
--   require("bagnold.export").lammps(FILE, NAME, OUT)
--     (NAME may be nil)
--
-- FILE is a trajectory (measure{dump = ...}), a snapshot (sys:save) or a
-- run file holding its state; NAME picks its particle group where it has
-- more than one. OUT is extended XYZ, one block per frame, which OVITO
-- (and ASE) open: for each disk its species ("small" or "big"; a mixture's third
-- size and on "size2", "size3", ..., its rank), position,
-- velocity and radius, in the paper's units (d_s, tau_e). The box is the
-- Lees-Edwards cell, sheared: Lattice="L 0 0  offset L 0  0 0 1" with
-- pbc="T T F", so that OVITO draws the periodic images where the
-- boundaries put them (between walls pbc="T F F": y is no periodic
-- direction, and no image pairs disks across the walls). Positions are moved into that cell (origin at 0):
-- the snapshot's [-L/2, L/2) shifted by L/2, then each disk along x by a
-- multiple of L, an image of itself. Velocities are the disks' own, the
-- affine flow included, as stored. ASE takes the species column for
-- chemical elements and refuses "small" and "big": --elements names an
-- element for each (small=H,big=He, say), which ASE and OVITO both read.
-- For HOOMD-blue's GSD, scripts/to_gsd.py converts a trajectory.
--
-- --lammps writes the last frame as a LAMMPS data file (read_data) for
-- atom_style sphere in 2d: a type per size class (1 small, 2 big, 3 on a
-- mixture's further sizes), each disk's diameter and a density that gives
-- it its mass (read_data makes the mass density 4/3 pi r^3 even in 2d, so
-- 3 / d for the paper's mass pi d^2 / 2), its position in the cell and its
-- velocity; the box is the Lees-Edwards cell as a triclinic one, tilt xy
-- = the offset (in [-L/2, L/2), as LAMMPS wants), and z a slab of one d_s.
-- Units: d_s, m_0, tau_e (LAMMPS' lj). LAMMPS gives a sphere the inertia
-- 2/5 m r^2, where bagnold's disks have 1/2 m r^2: a frictional run
-- continued there spins otherwise.
local bagnold = require "bagnold"

local M = {}

local function usage()
  return "usage: bagnold export FILE [NAME] --xyz OUT.xyz [--elements small=H,big=He]\n"
         .. "       bagnold export FILE [NAME] --lammps OUT.data   (the last frame, read_data)\n"
         .. "  FILE: a trajectory (measure{dump = ...}), snapshot or run file with its state\n"
         .. "  --elements: the species as chemical elements, for ASE (which refuses others)"
end

-- x moved by a multiple of L into the cell spanned by (L, 0) and (offset, L)
local function into_cell(x, y, L, offset)
  local sy = y / L
  return x - L * math.floor((x - offset * sy) / L)
end

-- "small=H,big=He" as {small = "H", big = "He"}: both species, each an
-- element's symbol (a capital and at most two small letters).
function M.elements(spec)
  local map = {}
  for pair in (spec .. ","):gmatch("([^,]*),") do
    local species, symbol = pair:match("^%s*(%a+)%s*=%s*(%a+)%s*$")
    if not species or (species ~= "small" and species ~= "big")
       or not symbol:match("^%u%l?%l?$") then
      error("bagnold export: --elements " .. spec .. ": give small=SYMBOL,big=SYMBOL with "
            .. "element symbols (small=H,big=He)", 0)
    end
    map[species] = symbol
  end
  if not (map.small and map.big) or map.small == map.big then
    error("bagnold export: --elements " .. spec .. ": give the two species two elements "
          .. "(small=H,big=He)", 0)
  end
  return map
end

-- The frames of file (NAME picks its group), their species checked.
local function read_checked(file, name, out, elements)
  if bagnold.same_file(file, out) then
    error("bagnold export: " .. out .. " is the file read (" .. file .. "): give another to "
          .. "write", 0)
  end
  local ok, t = pcall(bagnold.read_frames, file, name)
  if not ok then error("bagnold export: " .. tostring(t):gsub("^bagnold.read_frames: ", ""), 0) end
  for i = 1, t.N do  -- checked before anything is written
    local s = t.species[i]
    if math.type(s) ~= "integer" or s < 0 then
      error(string.format("bagnold export: %s: disk %d has species %s, which no size class is "
                          .. "(damaged?)", file, i, tostring(s)), 0)
    elseif elements and s > 1 then
      error(string.format("bagnold export: %s: disk %d is of size class %d, and --elements "
                          .. "names two (small, big): export without --elements (size2, ...)",
                          file, i, s), 0)
    end
  end
  return t
end

local function written(f, out)
  local ok, e = f:close()
  if not ok then error("bagnold export: writing " .. out .. ": " .. tostring(e), 0) end
end

function M.xyz(file, name, out, elements)
  local t = read_checked(file, name, out, elements)
  local f, err = io.open(out, "w")
  if not f then error("bagnold export: cannot write " .. tostring(err), 0) end
  local kinds = {[0] = "small", [1] = "big"}
  local sizes, seen, one_species = 0, {}, true  -- a polydispersity: one species, many sizes
  for i = 1, t.N do
    if not seen[t.diameter[i]] then seen[t.diameter[i]], sizes = true, sizes + 1 end
    one_species = one_species and t.species[i] == 0
  end
  if one_species and sizes > 1 then kinds = {[0] = "disk"} end
  if elements then kinds = {[0] = elements.small, [1] = elements.big} end
  local L, h = t.L, t.L / 2
  local pbc = t.walled and "T F F" or "T T F"
  for _, frame in ipairs(t.frames) do
    local offset = frame.offset % L  -- the same images; a cell leaning forward
    f:write(t.N, "\n")
    f:write(string.format('Lattice="%.17g 0 0 %.17g %.17g 0 0 0 1" '
                          .. 'Properties=species:S:1:pos:R:3:velo:R:3:radius:R:1%s '
                          .. 'Time=%.17g Step=%d pbc="%s"\n', L, offset, L,
                          frame.spin and ":omega:R:1" or "", frame.time, frame.step, pbc))
    for i = 1, t.N do
      local p, v = frame.position[i], frame.velocity[i]
      local x, y = p[1] + h, p[2] + h
      local kind = t.species[i]  -- a mixture's third size on: "size2", ... (its rank)
      f:write(string.format("%s %.17g %.17g 0 %.17g %.17g 0 %.17g", kinds[kind] or "size" .. kind,
                            into_cell(x, y, L, offset), y, v[1], v[2], t.diameter[i] / 2))
      f:write(frame.spin and string.format(" %.17g\n", frame.spin[i]) or "\n")
    end
  end
  written(f, out)
  return #t.frames
end

function M.lammps(file, name, out)
  local t = read_checked(file, name, out)
  local frame = t.frames[#t.frames]
  local types = 0
  for i = 1, t.N do types = math.max(types, t.species[i] + 1) end
  local f, err = io.open(out, "w")
  if not f then error("bagnold export: cannot write " .. tostring(err), 0) end
  local L, h = t.L, t.L / 2
  local offset = (frame.offset + h) % L - h  -- the tilt LAMMPS takes, |xy| <= L/2
  f:write(string.format("LAMMPS data file from bagnold: %s, step %d, time %.17g "
                        .. "(units d_s, m_0, tau_e; atom_style sphere, dimension 2)\n\n",
                        file, frame.step, frame.time))
  f:write(string.format("%d atoms\n%d atom types\n\n", t.N, types))
  f:write(string.format("0 %.17g xlo xhi\n0 %.17g ylo yhi\n-0.5 0.5 zlo zhi\n"
                        .. "%.17g 0 0 xy xz yz\n\nAtoms # sphere\n\n", L, L, offset))
  for i = 1, t.N do
    local p = frame.position[i]
    local x, y = p[1] + h, p[2] + h
    local d = t.diameter[i]
    f:write(string.format("%d %d %.17g %.17g %.17g %.17g 0\n", i, t.species[i] + 1, d, 3 / d,
                          into_cell(x, y, L, offset), y))
  end
  f:write("\nVelocities\n\n")
  for i = 1, t.N do
    local v = frame.velocity[i]
    f:write(string.format("%d %.17g %.17g 0 0 0 %.17g\n", i, v[1], v[2],  -- wz: a spin
                          frame.spin and frame.spin[i] or 0))
  end
  written(f, out)
  return 1
end

function M.main(...)
  local args = {...}
  local file, name, out, elements, format
  local i = 1
  while i <= #args do
    local a = args[i]
    if a == "--help" or a == "-h" then
      io.write(usage(), "\n")
      return
    elseif a == "--xyz" or a == "--lammps" then
      if format then
        io.stderr:write("bagnold export: one format at a time (--xyz or --lammps)\n")
        os.exit(2)
      end
      format, out = a:sub(3), args[i + 1]
      i = i + 1
    elseif a == "--elements" then
      elements = M.elements(args[i + 1] or "")
      i = i + 1
    elseif a:sub(1, 1) == "-" then
      io.stderr:write("bagnold export: unknown option '", a, "'\n", usage(), "\n")
      os.exit(2)
    elseif not file then
      file = a
    elseif not name then
      name = a
    else
      io.stderr:write("bagnold export: too many arguments\n", usage(), "\n")
      os.exit(2)
    end
    i = i + 1
  end
  if not file or not out then
    io.stderr:write(usage(), "\n")
    os.exit(2)
  end
  if elements and format ~= "xyz" then
    io.stderr:write("bagnold export: --elements goes with --xyz\n")
    os.exit(2)
  end
  local frames = format == "xyz" and M.xyz(file, name, out, elements) or M.lammps(file, name, out)
  io.write(string.format("%s: %d frame%s written\n", out, frames, frames == 1 and "" or "s"))
end

return M
