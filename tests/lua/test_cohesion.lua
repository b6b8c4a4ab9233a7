-- test_cohesion.lua — cohesion = F_c from Lua (contact.h; its physics is
-- unit.cohesion's): what it cannot go with, refused with why; the value in
-- the system and in check_system's model; and a sweep with and without it
-- in one directory: run names, two points, and the tables' column, where
-- a row without cohesion reads 0.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error

local base = {N = 64, phi = 0.80, Q = 1, rate = 1e-2, seed = 3}
local function with(extra) return check.with(base, extra) end

E("cohesion = -0.01: the pull-off force of a contact must be in [0, 10]", bagnold.system,
  with{cohesion = -0.01})
E("friction with cohesion is not implemented", bagnold.system,
  with{cohesion = 0.01, friction = {mu = 0.5}})
E("dt = \"accurate\" is derived for the paper's model only (CD_n, alpha = 2, inertial, finite "
  .. "Q, no cohesion)", bagnold.system, with{cohesion = 0.01, dt = "accurate"})

do
  local s <close> = bagnold.system(with{cohesion = 0.01})
  check.eq(s.cohesion, 0.01, "sys.cohesion")
  local t <close> = bagnold.system(base)
  check.eq(t.cohesion, nil, "no cohesion: sys.cohesion is nil")
  E("field 'cohesion' is read-only", function() s.cohesion = 0.02 end)
  local _, physics = bagnold.check_system(with{cohesion = 0.01})
  check.eq(physics.cohesion, 0.01, "check_system's model has cohesion")
  _, physics = bagnold.check_system(base)
  check.eq(physics.cohesion, nil, "and not without it")
end

local out = check.tmpdir() .. "/cohesion"
local sweep = {N = 64, phi = {0.80}, Q = {1}, rates = {1e-2}, strain = 0.3, out = out,
               measure = {every = 0.005}, overwrite = true}
protocol.sweep(sweep)
protocol.sweep(check.with(sweep, {cohesion = 0.01}))
local store = bagnold.open(out)
local names = {}
for _, r in ipairs(store:runs()) do names[#names + 1] = r.name end
table.sort(names)
check.eq(table.concat(names, " "), "N64_phi0.8_Q1_rate0.01_run1 N64_phi0.8_Q1_rate0.01_run1_cohesion0.01",
         "run names")
local function csv(name)
  local f = assert(io.open(out .. "/" .. name))
  local header = f:read("l")
  local rows = {}
  for line in f:lines() do rows[#rows + 1] = line end
  f:close()
  local col
  local k = 0
  for field in header:gmatch("[^,]+") do
    k = k + 1
    if field == "cohesion" then col = k end
  end
  check.ok(col, name .. " has a cohesion column")
  local values = {}
  for _, line in ipairs(rows) do
    local fields = {}
    for field in (line .. ","):gmatch("([^,]*),") do fields[#fields + 1] = field end
    values[#values + 1] = fields[col]
  end
  table.sort(values)
  return table.concat(values, " ")
end
check.eq(csv("summary.csv"), "0 0.01", "summary.csv: two points, cohesion 0 and 0.01")
check.eq(csv("runs.csv"), "0 0.01", "runs.csv: the same")
print("ok")
