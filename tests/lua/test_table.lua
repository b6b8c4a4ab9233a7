-- test_table.lua — a results directory's CSV tables: a sweep keeps
-- summary.csv and runs.csv, sorted numerically, with every quantity and
-- its error, numbers that read back exactly, and bagnold table prints them.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local exe = assert(arg[1], "usage: test_table.lua BAGNOLD")

local dir = os.tmpname()
os.remove(dir)
local result = protocol.sweep{N = 64, phi = 0.8, Q = {10, 0.5, 50, 2}, rates = {1e-2}, runs = 2,
                              strain = 0.05, out = dir}

local function read(path)
  local rows = {}
  for l in io.lines(path) do
    local row = {}
    for c in (l .. ","):gmatch("([^,]*),") do row[#row + 1] = c end
    rows[#rows + 1] = row
  end
  return rows
end
local summary, runs = read(dir .. "/summary.csv"), read(dir .. "/runs.csv")
check.eq(#summary, 1 + 4, "a header and a row per point")
check.eq(#runs, 1 + 8, "a header and a row per run")
local col = {}
for i, name in ipairs(summary[1]) do col[name] = i end
for _, q in ipairs(bagnold.quantities) do
  check.ok(col[q] and col[q .. "_err"], "summary.csv has " .. q .. " and " .. q .. "_err")
end
local Qs = {}
for k = 2, #summary do Qs[#Qs + 1] = summary[k][col.Q] end
check.eq(table.concat(Qs, " "), "0.5 2 10 50", "rows sorted numerically by Q")
for k = 2, #summary do  -- every number as the sweep computed it, to the last bit
  local Q = tonumber(summary[k][col.Q])
  for _, p in ipairs(result.points) do
    if p.Q == Q then
      check.eq(tonumber(summary[k][col.Bp]), p.Bp, "Bp at Q = " .. Q)
      check.eq(tonumber(summary[k][col.Z_err]), p.err.Z, "Z_err at Q = " .. Q)
    end
  end
end
local leftovers = io.popen("ls -a '" .. dir .. "' | grep -c tmp"):read("n")
check.eq(leftovers, 0, "no temporary file left beside the tables")
-- bagnold table prints the same table, and --runs the runs, --tsv with tabs
local function run(cmd)
  local p = io.popen(cmd)
  local out = p:read("a")
  p:close()
  return out
end
local printed = run(string.format("'%s' table '%s'", exe, dir))
local f = io.open(dir .. "/summary.csv")
check.eq(printed, f:read("a"), "bagnold table prints summary.csv")
f:close()
check.eq(select(2, run(string.format("'%s' table '%s' --runs", exe, dir)):gsub("\n", "")), 9,
         "--runs: a row per run")
check.ok(run(string.format("'%s' table '%s' --tsv", exe, dir)):find("^phi\tpressure\tQ\trate"), "--tsv")
os.execute("rm -rf '" .. dir .. "'")
check.done()
