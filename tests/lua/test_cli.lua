-- test_cli.lua — the bagnold command: exit status, file:line in error
-- messages (a traceback only with --traceback, or for an internal error),
-- -e, --help, --version, and Ctrl-C.
--   bagnold run tests/lua/test_cli.lua /path/to/bagnold
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local exe = assert(arg[1], "usage: test_cli.lua BAGNOLD")
local tmp = os.tmpname()

local sh = check.sh

local function script(text)
  local f = assert(io.open(tmp, "w"))
  f:write(text)
  f:close()
  return tmp
end

local out, rc = sh(exe .. " --version")
check.eq(rc, 0, "--version exits 0")
check.ok(out:find("bagnold %d+%.%d+"), "--version prints the version")
check.ok(out:find("HDF5"), "--version lists the build's options")
out, rc = sh(exe .. " --help")
check.eq(rc, 0, "--help")
check.ok(out:find("usage"), "--help prints usage")
check.ok(out:find("plot RESULTS [FIGURE ...] [-o DIR] [--tag TAG]", 1, true),
         "--help's plot line has every option plot takes")
out, rc = sh(exe)
check.eq(rc, 2, "no command")
out, rc = sh(exe .. " frobnicate")
check.eq(rc, 2, "unknown command")

out, rc = sh(exe .. " run -e 'print(1 + 1)'")
check.eq(rc, 0, "-e")
check.ok(out:find("^2"), "-e runs the code")

-- a Lua error: script:LINE: message, traceback, exit 1
local path = script("local x = 1\n\nerror('broken here')\n")
out, rc = sh(exe .. " run " .. path)
check.eq(rc, 1, "error exits 1")
check.ok(out:find(path .. ":3: broken here", 1, true), "file:line: " .. out)
check.ok(not out:find("stack traceback", 1, true), "a user's error: no traceback: " .. out)
out, rc = sh(exe .. " run --traceback " .. path)
check.ok(out:find(path .. ":3: broken here", 1, true) and out:find("stack traceback", 1, true),
         "--traceback shows it: " .. out)
-- an internal error (a bug in the library) always shows the traceback
out, rc = sh(exe .. " run -e \"require('bagnold.protocol').points({{phi = 1}})\"")
check.eq(rc, 1, "an internal error exits 1")
check.ok(out:find("stack traceback", 1, true), "an internal error shows the traceback: " .. out)
-- off a terminal: thermo lines at the --thermo cadence, a line per finished run
local long = script([[
  local p = require 'bagnold.protocol'
  local out = os.tmpname()
  os.remove(out)
  p.sweep{N = 1024, phi = 0.8, Q = 1, rates = {1e-3}, strain = 3, out = out}
  os.execute("rm -rf '" .. out .. "'")]])
out, rc = sh(exe .. " run --thermo 0.1 " .. long)
check.eq(rc, 0, "the thermo run")
check.ok(out:find("thermo run step strain[1] time[tau_e] p[m_0.tau_e-2] sigma[m_0.tau_e-2] "
                  .. "mu[1] Z[1] Tg[m_0.d_s+2.tau_e-2] E[m_0.d_s+2.tau_e-2] wall[s] "
                  .. "speed[particle-steps/s] ETA[s]\n", 1, true), "the thermo header: " .. out)
check.ok(out:find("finished N1024_phi0.8_Q1_rate0.001_run1: B_p = [%d.]+ ± [%d.e-]+, mu = ")
         or out:find("finished N1024_phi0.8_Q1_rate0.001_run1: B_p = [%d.]+ %(error unknown%), mu = "),
         "a line per finished run: " .. out)
local n = select(2, ("\n" .. out):gsub("\nthermo run ", ""))
check.eq(n, 1, "one thermo header: " .. out)
check.ok(("\n" .. out):find("\nthermo N1024_phi0.8_Q1_rate0.001_run1 %d+" .. (" [-+%d.e]+"):rep(10)
                  .. " [%d]+\n"), "a thermo row: " .. out)
-- every N steps or strain, besides every T seconds
local function rows(text) return select(2, text:gsub("\nthermo N1024", "")) end
out, rc = sh(exe .. " run --thermo 0 --thermo-every strain=1 " .. long)
check.eq(rc, 0, "--thermo-every strain=1")
check.eq(rows(out), 3, "a thermo row at strain 1, 2 and 3: " .. out)
out = sh(exe .. " run --thermo 0 --thermo-every 3000 " .. long)
check.eq(rows(out), 10, "a row every 3000 steps of 30000 (checked at every sample): " .. out)
out, rc = sh(exe .. " run --thermo-every 0.5 -e 'x = 1'")
check.eq(rc, 2, "--thermo-every 0.5: steps are whole")
check.ok(out:find("give a whole number of steps, or strain=X", 1, true), out)
out = sh(exe .. " run --thermo 0 " .. long)
check.ok(not out:find("thermo", 1, true), "--thermo 0: none: " .. out)
out = sh(exe .. " run --quiet --thermo 0.1 " .. long)
check.eq(out, "", "--quiet: nothing")
-- --estimate: the work of a campaign of days added up, none of it done
local days = script([[
  local p = require 'bagnold.protocol'
  local s = bagnold.system{N = 1024, phi = 0.8, rate = 1e-4}
  s:run{strain = 1000}
  local m = s:measure{strain = 1000}
  -- on stderr: under --estimate a script's stdout (its tables of NaN) is not shown
  io.stderr:write('steps\t', s.steps, '\t', tostring(m.Bp ~= m.Bp), '\n')
  local r = p.sweep{N = 4096, phi = {0.8, 0.82}, Q = {1, 50}, rates = {1e-4, 1e-5}, runs = 5,
                    strain = 100, out = os.getenv('BAGNOLD_TEST_DIR') .. '/never'}
  io.stderr:write('points\t', #r.points, '\n')]])
local tdir = os.tmpname()
os.remove(tdir)
assert(os.execute("mkdir -p '" .. tdir .. "'"))
out, rc = sh("BAGNOLD_TEST_DIR='" .. tdir .. "' " .. exe .. " run --estimate " .. days)
check.eq(rc, 0, "--estimate: " .. out)
check.ok(out:find("steps\t0\ttrue", 1, true), "nothing ran, and the measurement is NaN: " .. out)
check.ok(out:find("points\t0", 1, true), "the sweep ran no chain: " .. out)
-- 2 x 1000 strain / (1e-4 x 0.1) steps of 1024, and 20 chains of 100 strain at
-- 1e-4 (1e5 steps/strain at Q 1; 1e6 at Q 50) and 1e-5 (ten times that), 4096 disks
local lone = 2 * 1000 / (1e-4 * 0.1) * 1024
local chains = 5 * 2 * 4096 * 100 * (1 / (1e-4 * 0.1) + 1 / (1e-5 * 0.1) + 1 / (1e-4 * 0.01)
                                     + 1 / (1e-5 * 0.01))
local counted = tonumber(out:match("steps, ([%d.e+]+) particle%-steps"))
check.ok(counted and math.abs(counted / (lone + chains) - 1) < 1e-3,
         "the particle-steps counted: " .. tostring(counted) .. " vs " .. (lone + chains))
check.ok(out:find("estimate: 40 runs", 1, true), "the runs counted: " .. out)
check.ok(out:find("with %-j 1, .* with %-j %d+"), "the wall time, -j 1 and the cores: " .. out)
check.eq(io.open(tdir .. "/never") == nil, true, "no results directory was made")
os.execute("rm -rf '" .. tdir .. "'")
-- a bad argument to the API names the script line too
path = script("local b = require 'bagnold'\nlocal s = b.system{N = 64, phi = 0.8, Qq = 1}\n")
out, rc = sh(exe .. " run " .. path)
check.eq(rc, 1, "bad option exits 1")
check.ok(out:find(path .. ":2:", 1, true) and out:find("unknown option 'Qq'", 1, true),
         "bad option: " .. out)
-- arguments reach the script
path = script("print(arg[0], arg[1], select('#', ...), bagnold.args{phi = 0.5}.phi)\n")
out, rc = sh(exe .. " run " .. path .. " phi=0.75")
check.eq(rc, 0, "args")
check.ok(out:find(path .. "\tphi=0.75\t1\t0.75", 1, true), "arg table: " .. out)
-- a missing script
out, rc = sh(exe .. " run /nonexistent/x.lua")
check.eq(rc, 1, "missing script")
check.ok(out:find("cannot open", 1, true), "missing script message")

-- Ctrl-C: stops at a safe point, exits 130, runs __close handlers
path = script([[
local b = require 'bagnold'
local marker <close> = setmetatable({}, {__close = function() io.write('closed\n') io.flush() end})
local s = b.system{N = 1024, phi = 0.8, rate = 1e-6}
io.write('started\n') io.flush()
s:run{strain = 100}
]])
out, rc = sh(exe .. " run " .. path .. " & pid=$!; sleep 1; kill -INT $pid; wait $pid")
check.eq(rc, 130, "SIGINT exits 130: " .. out)
check.ok(out:find("started", 1, true) and out:find("closed", 1, true), "closed on SIGINT: " .. out)
check.ok(out:find("interrupted", 1, true), "says interrupted")
os.remove(tmp)
-- a script's own endless loop, which never enters the engine, stops on
-- SIGTERM and on SIGINT too (a hook, as the stock lua's); a SIGKILL after
-- 30 s only keeps a failure from hanging the suite (rc 137)
for _, sig in ipairs{{"TERM", 143}, {"INT", 130}} do
  out = sh(exe .. " run -e 'while true do end' & p=$!; sleep 0.5; kill -" .. sig[1] .. " $p; "
           .. "(sleep 30; kill -9 $p 2>/dev/null) & w=$!; wait $p; echo rc=$?; kill $w 2>/dev/null")
  check.ok(out:find("rc=" .. sig[2], 1, true) and out:find("interrupted", 1, true),
           "a Lua loop stops on SIG" .. sig[1] .. ": " .. out)
  -- it wrote no results directory: --resume would carry on from nothing
  check.ok(out:find("nothing to resume", 1, true) and not out:find("--resume", 1, true),
           "no --resume offered where no results directory was written: " .. out)
end
-- and bagnold plot, some 6 s over data/paper, exits 130 on SIGINT (it
-- ignored the signal and exited 0)
local paper = arg[0]:gsub("[^/]*$", "") .. "../../data/paper"
local figs = os.tmpname()
os.remove(figs)
out = sh(exe .. " plot '" .. paper .. "' -o '" .. figs .. "' & p=$!; sleep 1; kill -INT $p; "
         .. "(sleep 60; kill -9 $p 2>/dev/null) & w=$!; wait $p; echo rc=$?; kill $w 2>/dev/null")
check.ok(out:find("rc=130", 1, true), "bagnold plot stops on SIGINT: " .. out)
os.execute("rm -rf '" .. figs .. "'")
check.done()
