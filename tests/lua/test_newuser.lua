-- test_newuser.lua — what a new user tripped over (issue 27 §2): messages
-- that name what went wrong, and mistakes refused instead of accepted.
--   bagnold run tests/lua/test_newuser.lua /path/to/bagnold
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local protocol = require "bagnold.protocol"
local exe = assert(arg[1], "usage: test_newuser.lua BAGNOLD")
local tmp = check.tmpdir()

-- runs a shell command; returns its output (stdout and stderr) and exit code
local function sh(cmd)
  local f = io.popen("(" .. cmd .. ") 2>&1; echo \"rc=$?\"")
  local out = f:read("a")
  f:close()
  local rc = tonumber(out:match("rc=(%d+)%s*$"))
  return out:gsub("rc=%d+%s*$", ""), rc
end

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

os.execute("rm -rf '" .. tmp .. "'")
check.done()
