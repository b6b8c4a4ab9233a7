-- test_newuser.lua — what a new user tripped over (issue 27 §2): messages
-- that name what went wrong, and mistakes refused instead of accepted.
--   bagnold run tests/lua/test_newuser.lua /path/to/bagnold
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local protocol = require "bagnold.protocol"
local exe = assert(arg[1], "usage: test_newuser.lua BAGNOLD")
local tmp = check.tmpdir()

local sh = check.sh

local function small(o)
  local spec = {N = 64, phi = 0.8, Q = 1, rate = 1e-3, seed = 1}
  for k, v in pairs(o or {}) do spec[k] = v end
  return bagnold.system(spec)
end

-- Messages. A tool's error is the tool's, without the library's line.
local out, rc = sh(exe .. " plot " .. tmp .. "/missing")
check.eq(rc, 1, "plot on a missing directory")
check.ok(out:find("bagnold plot: ", 1, true) and not out:find("raised at", 1, true)
         and not out:find(".lua:", 1, true), "a clean message: " .. out)
out = sh(exe .. " table " .. tmp .. "/missing")
check.ok(out:find("bagnold table: ", 1, true) and not out:find(".lua:", 1, true),
         "table too: " .. out)
-- a field set to what it cannot take is named, with what it takes
local sys = small()
check.check_error("setting rate = fast: rate takes a number", function() sys.rate = "fast" end)
check.check_error("setting Q = table: Q takes a number", function() sys.Q = {} end)
check.check_error("setting threads = 1.5: must be a whole number", function() sys.threads = 1.5 end)
sys.rate = "2e-3"  -- a string that reads as a number, as Lua's arithmetic takes it
check.eq(sys.rate, 2e-3, "a numeric string")
-- one run is one run
do
  local dir = tmp .. "/one"
  local store <close> = bagnold.open(dir, "new")
  small():measure{strain = 0.01, store = store, name = "a"}
end
check.check_error("holds 1 finished run: ", function() bagnold.open(tmp .. "/one", "new") end)
-- --estimate prints the cost, not the script's tables of NaN under their headers
out, rc = sh(exe .. " run --estimate=count -e 'print(\"header\")' 2>/dev/null")
check.eq(rc, 0, "--estimate exits 0")
check.ok(not out:find("header", 1, true), "--estimate prints no table: " .. out)

-- Integers where integers are meant.
check.check_error("every = 2.5: must be a whole number of steps",
                  function() small():measure{steps = 100, every = 2.5} end)
check.check_error("N = 64.5", function() small{N = 64.5} end)
check.check_error("steps = 10.5", function() small():run{steps = 10.5} end)
check.check_error("sweep: N = 64.5: must be a whole number", function()
  protocol.sweep{N = 64.5, phi = 0.8, Q = 1, rates = {1e-3}, strain = 0.01}
end)
check.check_error("size = 400.5 pixels: must be a whole number",
                  function() small():picture(tmp .. "/p.png", {size = 400.5}) end)

-- A measurement's unknown field is an error naming it and listing the known
-- ones; optional fields read as nil, and pairs() sees every field.
local m = small():measure{strain = 0.02}
check.check_error("a measurement has no field 'Bpp' (it has: Bp ", function() return m.Bpp end)
check.eq(m.pressure, nil, "an optional field is nil")
check.eq(m.tag, nil, "a sweep's optional field is nil")
local n = 0
for _ in pairs(m) do n = n + 1 end
check.ok(n > 40, "pairs() over a measurement")
do  -- the window is the series' last m.samples entries, as lua-api.md says
  local sum, series = 0, m.series.Bp
  for i = #series - m.samples + 1, #series do sum = sum + series[i] end
  check.near(sum / m.samples, m.Bp, 1e-9 * m.Bp, "m.Bp is the mean of the window")
end
do  -- from a -j worker too; a record read back from a store stays a plain table
  local store <close> = bagnold.open(tmp .. "/rec", "new")
  small():measure{strain = 0.01, store = store, name = "r", info = {label = "x"}}
  local r = store:read("r")
  check.eq(r.label, "x", "a record's info")
  check.eq(r.run, nil, "a record's optional field")
  local back = bagnold.parallel.map({1}, function() return small():measure{strain = 0.01} end)
  check.check_error("no field 'Bpp'", function() return back[1].Bpp end)
end

-- Too few samples for an honest error bar: said.
out = sh(exe .. " run -e 'bagnold.system{N = 64, phi = 0.8, rate = 1e-3}:measure{strain = 0.1, "
         .. "every = 0.02}'")
check.ok(out:find("keeps 3 samples, fewer than 16: its errors are unknown (NaN)", 1, true),
         "too few samples: " .. out)
out = sh(exe .. " run -e 'bagnold.system{N = 64, phi = 0.8, rate = 1e-3}:measure{strain = 0.1}'")
check.ok(not out:find("fewer than", 1, true), "enough samples, no warning: " .. out)

-- A dump whose directory is a file is refused before any step.
do
  local f = assert(io.open(tmp .. "/afile", "w"))
  f:write("x")
  f:close()
  local s = small()
  check.check_error("afile/traj.h5", function()
    s:measure{strain = 0.5, dump = {every = 0.1, file = tmp .. "/afile/traj.h5"}}
  end)
  check.eq(s.steps, 0, "refused at the start")
end

-- on_run sees every run, in the process that called sweep, whatever -j.
do
  local script = tmp .. "/on_run.lua"
  local f = assert(io.open(script, "w"))
  f:write([[
local protocol = require "bagnold.protocol"
local n, names = 0, {}
protocol.sweep{N = 64, phi = 0.8, Q = {1, 2}, rates = {1e-3}, strain = 0.02, runs = 1,
               on_run = function(rec) n = n + 1; names[#names + 1] = rec.name .. ":" .. rec.measurement.N end}
table.sort(names)
print("n = " .. n .. " " .. table.concat(names, " "))
]])
  f:close()
  local one = sh(exe .. " run --quiet -j 1 " .. script)
  local two = sh(exe .. " run --quiet -j 2 " .. script)
  check.ok(one:find("n = 2 ", 1, true), "on_run under -j 1: " .. one)
  check.eq(two, one, "on_run under -j 2 as under -j 1")
end

-- A figure into a directory that is not there: a message naming it, no PNG bytes.
do
  local spec = {name = "f", title = "t", xlabel = "x", ylabel = "y",
                series = {{label = "a", x = {1, 2}, y = {1, 2}}}}
  local ok, msg = pcall(require("bagnold.plot").figure, tmp .. "/myfigs", spec)
  check.ok(not ok and msg:find("myfigs is not a directory: make it first", 1, true)
           and #msg < 300 and not msg:find("PNG", 1, true), "figure: " .. tostring(msg))
end

-- summary.csv gives the step as its rule does: 0.2 Q at Q = 0.1 is 0.02, not
-- 0.020000000000000004; measured numbers keep every bit.
do
  local dir = tmp .. "/dt"
  protocol.sweep{N = 64, phi = 0.8, Q = 0.1, rates = {1e-3}, strain = 0.02, out = dir}
  local f = assert(io.open(dir .. "/summary.csv"))
  local text = f:read("a")
  f:close()
  local head, row = text:match("^([^\n]*)\n([^\n]*)")
  local cells, names = {}, {}
  for c in (row .. ","):gmatch("([^,]*),") do cells[#cells + 1] = c end
  for c in (head .. ","):gmatch("([^,]*),") do names[#names + 1] = c end
  local at = {}
  for i, n in ipairs(names) do at[n] = cells[i] end
  check.eq(at.dt, "0.02", "dt in summary.csv")
  local r = bagnold.open(dir):runs()[1]
  check.eq(tonumber(at.Bp), r.Bp, "Bp in summary.csv reads back exactly")
end

os.execute("rm -rf '" .. tmp .. "'")
check.done()
