-- bagnold.table: a results directory as tables other tools read.
--
--   bagnold table DIR [--runs] [--tsv]     prints summary.csv (or runs.csv)
--   bagnold table DIR --write              rebuilds both from the run files
--   require("bagnold.table").write(dir)    rewrites DIR/summary.csv and DIR/runs.csv
--   require("bagnold.table").rows(dir)     the two tables, as Lua rows
--
-- runs.csv has a row per finished run; summary.csv a row per (phi, Q,
-- rate, dt, tag, dissipation law and dynamics) point, the runs combined (bagnold.points: on
-- its steady runs where it has two or more, left_out counting the others; runs_agree 0
-- where the chi^2/dof of its runs about their mean, chi2_Bp, chi2_Bs or chi2_mu, lies
-- beyond the 99% interval, and empty for one run). Both carry
-- every quantity of measure and its error (X, X_err), sorted numerically
-- by pressure, phi, Q, rate, then tag, dissipation and dynamics (and run). A sweep rewrites them as its runs finish
-- (in the process that farms them out: workers do not race for them), each whole and atomically (written under
-- a temporary name, synced, renamed), so pandas.read_csv("DIR/summary.csv")
-- always reads a consistent table; bagnold table DIR --write rebuilds them.
local bagnold = require "bagnold"
local points = require "bagnold.points"

local M = {}

local run_keys = {"name", "phi", "pressure", "Q", "rate", "N", "run", "seed", "tag",
                  "dissipation", "dynamics", "dt", "dt_rule", "alpha", "ratio", "samples"}
local point_keys = {"phi", "pressure", "Q", "rate", "N", "dt", "dt_rule", "tag", "dissipation",
                    "dynamics", "alpha", "ratio", "runs", "left_out", "runs_agree", "chi2_Bp",
                    "chi2_Bs", "chi2_mu", "limit"}
-- and a size mixture's (its text, params.h), where some row has one, and
-- friction's, where some row has it (tables of bidisperse frictionless runs
-- keep their columns), a newer model parameter's (cohesion), where some
-- row has it away from its default, and an oscillatory drive's, where
-- some row has one (bagnold.oscillatory)
local function drive_keys(rows, keys)
  local mixed, frictional, newer = false, false, {}
  for _, r in ipairs(rows) do
    mixed = mixed or r.mixture ~= nil
    frictional = frictional or points.friction_of(r) ~= nil
  end
  for _, k in ipairs(points.newer_model_keys()) do
    for _, r in ipairs(rows) do
      if r[k] ~= nil and r[k] ~= bagnold.parameter[k].default then
        newer[#newer + 1] = k
        break
      end
    end
  end
  local oscillated = #points.oscillated(rows) > 0
  if not oscillated and not mixed and not frictional and #newer == 0 then return keys end
  local all = {}
  for _, k in ipairs(keys) do all[#all + 1] = k end
  if mixed then all[#all + 1] = "mixture" end
  if frictional then
    for _, k in ipairs{"friction_mu", "friction_stiffness"} do all[#all + 1] = k end
  end
  for _, k in ipairs(newer) do all[#all + 1] = k end
  if oscillated then
    for _, k in ipairs{"kind", "amplitude", "period", "cycles"} do all[#all + 1] = k end
  end
  return all
end
-- a quantity that is also a key (phi: at constant pressure the measured
-- mean) has its value in the key's column and only its error beside
local is_key = {phi = true}

-- Rows by their point, numerically, then by what tells points apart (a
-- friction, an amplitude: osc's rows came 0.1, 0.001, 0.01), then as text.
local function before(a, b)
  for _, k in ipairs{"pressure", "phi", "Q", "rate", "friction_mu", "friction_stiffness",
                     "amplitude", "period", "N", "alpha", "ratio"} do
    if a[k] ~= b[k] then return (a[k] or 0) < (b[k] or 0) end
  end
  for _, k in ipairs(points.newer_model_keys()) do  -- a number's numerically, a name's as text
    local x, y = a[k] or bagnold.parameter[k].default, b[k] or bagnold.parameter[k].default
    if x ~= y then
      if type(x) == "number" and type(y) == "number" then return x < y end
      return tostring(x) < tostring(y)
    end
  end
  for _, k in ipairs{"tag", "dissipation", "dynamics", "mixture"} do  -- as text: a hostile tag may be a number
    local x, y = tostring(a[k] or ""), tostring(b[k] or "")
    if x ~= y then return x < y end
  end
  return (a.run or 0) < (b.run or 0)
end

local function cell(v, sep)
  if v == nil then return "" end
  if type(v) == "boolean" then return v and "1" or "0" end  -- a run's flag, as its file keeps it
  if math.type(v) == "integer" then return tostring(v) end
  if type(v) == "number" then
    if v ~= v then return "nan" end
    if v == math.huge then return "inf" elseif v == -math.huge then return "-inf" end
    local short = string.format("%.15g", v)  -- 15 digits where they read back exactly, else 17
    return tonumber(short) == v and short or string.format("%.17g", v)
  end
  local s = tostring(v)
  -- a text that is not UTF-8 (a hostile tag's raw bytes), or that holds
  -- control characters other than the line breaks quoted below, has them
  -- written as \xHH: pandas and every CSV reader expect UTF-8 text
  s = bagnold.printable(s, "\n\r")
  -- a text a spreadsheet would run as a formula gets a leading ' (the
  -- usual defence against CSV injection); one with a separator, a quote or
  -- a line break (\n or a bare \r) is quoted, so a row never splits
  if s:find("^[=+%-@\t\r]") then s = "'" .. s end
  if s:find('[' .. sep .. '"\n\r]') then s = '"' .. s:gsub('"', '""') .. '"' end
  return s
end

local function header(keys)
  local h = {}
  for _, k in ipairs(keys) do h[#h + 1] = k end
  for _, q in ipairs(bagnold.quantities) do
    if not is_key[q] then h[#h + 1] = q end
    h[#h + 1] = q .. "_err"
  end
  return h
end

-- dt is a rule's (0.2 Q at Q = 0.1 is 0.020000000000000004 in binary): the
-- table says it as the rule does, in 15 digits, which every double holds
-- in decimal; the run file keeps the exact step. Measured numbers keep
-- every bit (cell), so that a table reads back what was measured.
local decimal = {dt = true}

-- where a table has friction's columns, a frictionless row's mu_s is 0,
-- not nothing: a groupby over friction_mu (pandas) keeps it; so is a newer
-- model parameter's default (a row without cohesion has cohesion 0)
local absent_is = {friction_mu = 0}
for _, k in ipairs(points.newer_model_keys()) do absent_is[k] = bagnold.parameter[k].default end

local function line(row, keys, sep)
  local out = {}
  for _, k in ipairs(keys) do
    local v = row[k]
    if v == nil then v = absent_is[k] end
    out[#out + 1] = decimal[k] and math.type(v) == "float" and v == v
                    and string.format("%.15g", v) or cell(v, sep)
  end
  for _, q in ipairs(bagnold.quantities) do
    if not is_key[q] then out[#out + 1] = cell(row[q], sep) end
    out[#out + 1] = cell(row.err[q], sep)
  end
  return table.concat(out, sep)
end

-- The runs and the points of a results directory (or store), sorted.
function M.rows(dir)
  local store = type(dir) == "string" and bagnold.open(dir) or dir
  local runs = store:runs()
  table.sort(runs, before)
  local pts = points.of(runs)
  table.sort(pts, before)
  return runs, pts
end

local function text(rows, keys, sep)
  local out = {table.concat(header(keys), sep)}
  for _, r in ipairs(rows) do out[#out + 1] = line(r, keys, sep) end
  return table.concat(out, "\n") .. "\n"
end

function M.write(dir)
  local store = type(dir) == "string" and bagnold.open(dir, "append") or dir
  local runs, points = M.rows(store)
  store:write_file("runs.csv", text(runs, drive_keys(runs, run_keys), ","))
  store:write_file("summary.csv", text(points, drive_keys(points, point_keys), ","))
end

-- bagnold table DIR [--runs] [--tsv]
function M.main(...)
  local dir, which, sep, rewrite = nil, "points", ",", false
  for _, a in ipairs{...} do
    if a == "--write" then rewrite = true
    elseif a == "--runs" then which = "runs"
    elseif a == "--tsv" then sep = "\t"
    elseif a == "--help" or a == "-h" then
      io.write("usage: bagnold table DIR [--runs] [--tsv] | DIR --write\n\nPrints the results "
               .. "directory's points (a row per phi, Q, rate; --runs: a row per run)\nas CSV "
               .. "(--tsv: tab-separated), every quantity with its error; --write\nrebuilds "
               .. "DIR/summary.csv and DIR/runs.csv from the run files instead.\n")
      return
    elseif a:sub(1, 1) == "-" then error("table: unknown option '" .. a .. "'", 0)
    elseif dir then error("table: one results directory, please (got '" .. dir .. "' and '"
                          .. a .. "')", 0)
    else dir = a end
  end
  if not dir then
    io.stderr:write("usage: bagnold table DIR [--runs] [--tsv] | DIR --write\n")
    os.exit(2)
  end
  if rewrite then return M.write(dir) end
  local runs, points = M.rows(dir)
  if which == "runs" then io.write(text(runs, drive_keys(runs, run_keys), sep))
  else io.write(text(points, drive_keys(points, point_keys), sep)) end
end

return M
