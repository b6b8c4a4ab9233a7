-- test_parameters.lua — the table of parameters (parameters.h) as every
-- layer reads it: each row's option refused outside its range with its
-- name, meaning and range; each row's default and value in a system; the
-- model of check_system, which --resume compares, is the rows marked
-- model and in effect; a run records each row in effect and info may not
-- change one; and the options a sweep passes on are the model's.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local points = require "bagnold.points"
local E = check.check_error

local base = {N = 16, phi = 0.5}

-- an option of row `row` set to v, in a copy of base: friction.mu = v is
-- friction = {mu = v}, friction.stiffness = v friction = {mu = 0.5, stiffness = v}
local function with_option(row, v)
  local o = check.with(base, {})
  local group, field = row.option:match("^([^.]+)%.(.+)$")
  if group then
    o[group] = {[field] = v}
    -- each table's required field
    local required = {friction = {"mu", 0.5}, gravity = {"g", 1e-3}, walls = {"kind", "rough"}}
    local r = required[group]
    if r and field ~= r[1] then o[group][r[1]] = r[2] end
    -- and what the field needs beside it: walls' driven options a drive,
    -- gravity its walls
    if group == "walls" and (field == "time" or field == "mass" or field == "hold") then
      o.walls.pressure = 1e-3
    end
    if group == "gravity" then o.walls = {kind = "rough", top = "none"} end
  else
    o[row.option] = v
  end
  return o
end

check.ok(#bagnold.parameters >= 15, "the table has its rows")
local ranged = 0
for _, name in ipairs(bagnold.parameters) do
  local row = bagnold.parameter[name]
  check.ok(row.doc ~= "" and row.range ~= "" and row.unit ~= nil, name .. ": documented")
  -- outside its range, for the numbers with finite ends: the message names
  -- the option as given, what it means and the range
  local lo, hi = row.range:match("^in [%(%[]([^,]+), ([^%]%)]+)[%]%)]$")
  if lo and type(row.default) == "number" and name ~= "N" and name ~= "seed" then
    local bad = tonumber(hi) * 2 + 1
    ranged = ranged + 1
    local ok, msg = pcall(bagnold.system, with_option(row, bad))
    check.ok(not ok and msg:find(row.option .. " = " .. string.format("%.10g", bad), 1, true)
             and msg:find(row.doc, 1, true) and msg:find(row.range, 1, true),
             name .. ": out of range is refused by name: " .. tostring(msg))
  end
  -- a row whose 0 means its default may not be given as 0
  if row.zero then
    E(row.option .. " = 0: must be > 0 (leave it out for " .. row.zero, bagnold.system,
      with_option(row, 0))
  end
end

check.eq(ranged, 14, "phi, ratio, alpha, skin, friction's mu, kt, rolling and its stiffness, cohesion, gravity's g and angle, the walls' velocity, diameter and spacing tried out of range")

-- defaults, and a system's values, as the table gives them
local sys = bagnold.system(base)
for _, name in ipairs{"alpha", "skin", "ratio", "Q", "rate"} do
  check.eq(sys[name], bagnold.parameter[name].default, "sys." .. name .. " is its default")
end
check.eq(sys.dissipation, bagnold.parameter.dissipation.default, "a law's default by name")
check.eq(sys.pressure_time, nil, "not in effect at constant volume: nil")
local rough = bagnold.system(check.with(base, {friction = {mu = 0.4}, skin = 0.4, rate = 1e-2}))
check.eq(rough.friction_mu, 0.4, "a table's field, by its record's name")
check.eq(rough.friction_stiffness, bagnold.parameter.friction_stiffness.default, "kt's default from the table")
check.eq(rough.skin, 0.4, "a field that only the table names")

-- check_system's model: the rows marked model and in effect, as recorded
local function model_rows(o)
  local _, physics = bagnold.check_system(o)
  local got = {}
  for k in pairs(physics) do got[#got + 1] = k end
  table.sort(got)
  return table.concat(got, " "), physics
end
check.eq(model_rows(base), "alpha dissipation dt dynamics ratio skin", "the paper's model")
local rows, physics = model_rows(check.with(base, {friction = {mu = 0.3}, pressure = 1e-3,
                                                    rate = 1e-3}))
check.eq(rows, "alpha dissipation dt dynamics friction_mu friction_stiffness friction_tangential "
         .. "pressure_time ratio skin", "friction's and the barostat's in effect")
check.eq(physics.friction_tangential, "linear", "a named row by its name")
check.eq(physics.pressure_time, 10 / 1e-3, "recorded as derived: ten strain units")
check.eq(physics.dt, bagnold.default_dt(1), "dt recorded as derived")
for _, name in ipairs(bagnold.parameters) do
  if physics[name] ~= nil then check.ok(bagnold.parameter[name].model, name .. " is model") end
end

-- a run records every row in effect, and info may repeat one, never change it
local store <close> = bagnold.open(check.tmpdir() .. "/results", "new")
rough:measure{strain = 0.01, every = 0.001, store = store, name = "rough", info = {skin = 0.4}}
local record = store:runs()[1]
for _, name in ipairs{"N", "phi", "Q", "rate", "alpha", "skin", "dt", "friction_mu",
                      "friction_stiffness", "seed"} do
  check.eq(record[name], name == "dt" and rough.dt or rough[name], "the run records " .. name)
end
check.eq(record.pressure_time, nil, "and not what is not in effect")
E("info.alpha = 3.0 disagrees with the system's alpha", rough.measure, rough,
  {strain = 0.01, every = 0.001, store = store, name = "other", info = {alpha = 3}})

-- a sweep passes on the model's options: every model row's but dt's, and the mixture's
local keys = " " .. table.concat(points.model_keys, " ") .. " "
for _, k in ipairs{"sizes", "fractions", "polydispersity", "ratio", "alpha", "skin",
                   "dissipation", "dynamics", "pressure_time", "friction"} do
  check.ok(keys:find(" " .. k .. " ", 1, true), "a sweep passes on " .. k)
end
for _, k in ipairs{"dt", "phi", "Q", "rate", "seed", "N", "pressure", "friction_mu"} do
  check.ok(not keys:find(" " .. k .. " ", 1, true), "a sweep sets " .. k .. " itself")
end
check.eq(points.model_of{skin = 0.5, pressure_time = 3}, "", "numerics are not in names")

-- the discard, checked once in the core for measure and the protocols alike
check.eq(select(2, bagnold.check_discard(nil)), 0.5, "the paper's half by default")
check.eq(select(2, bagnold.check_discard("auto")), -1, "auto, as plans record it")
check.eq(bagnold.check_discard(1), false, "a whole run is no discard")
check.ok(select(2, bagnold.check_discard("half")):find("discard = half: must be a fraction", 1, true),
         "a word other than auto")
E("measure: discard = 1: must be a fraction in [0, 1)", rough.measure, rough,
  {strain = 0.01, discard = 1})
E("measure: discard = -1: must be a fraction", rough.measure, rough,  -- "auto"'s sentinel
  {strain = 0.01, discard = -1})

check.done()
