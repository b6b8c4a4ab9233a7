-- check.lua — assertions for the Lua tests, in the style of Lua's own
-- testes/errors.lua: check_error runs f and demands an error whose message
-- contains `pattern` (plain text).
local M = {}

M.failures = 0

local function fail(msg)
  M.failures = M.failures + 1
  io.stderr:write(debug.traceback("FAILED: " .. msg, 3), "\n")
end

-- A copy of base with the keys of extra set over it (a system's options
-- varied one key at a time).
function M.with(base, extra)
  local o = {}
  for k, v in pairs(base) do o[k] = v end
  for k, v in pairs(extra) do o[k] = v end
  return o
end

function M.ok(cond, what)
  if not cond then fail(what or "condition is false") end
end

function M.near(a, b, tol, what)
  if not (math.abs(a - b) <= tol) then
    fail(string.format("%s: %.17g vs %.17g (tolerance %g)", what or "near", a, b, tol))
  end
end

-- NaN equals NaN here: a value read back exactly may be an unknown error.
function M.eq(a, b, what)
  if a ~= b and not (a ~= a and b ~= b) then fail(string.format("%s: %s vs %s", what or "eq", tostring(a), tostring(b))) end
end

function M.check_error(pattern, f, ...)
  local ok, msg = pcall(f, ...)
  if ok then
    fail("expected an error containing '" .. pattern .. "', got none")
  elseif not tostring(msg):find(pattern, 1, true) then
    fail("expected an error containing '" .. pattern .. "', got: " .. tostring(msg))
  end
end

-- Runs a shell command; returns its output (stdout and stderr) and exit code.
function M.sh(cmd)
  local f = io.popen("(" .. cmd .. ") 2>&1; echo \"rc=$?\"")
  local out = f:read("a")
  f:close()
  local rc = tonumber(out:match("rc=(%d+)%s*$"))
  return out:gsub("rc=%d+%s*$", ""), rc
end

-- A protocol script run in part (its arg[2] = part), then --resume'd into
-- one fresh directory, and whole under -j 2 into another: checks each
-- ends well and that the two print the same, to the bit; returns the
-- resumed run's output and the two directories (the caller removes them).
function M.resumed_as_farmed(exe, script, part)
  local a, b = M.tmpdir(), M.tmpdir()
  os.execute("rm -rf '" .. a .. "' '" .. b .. "'")
  local out1, rc1 = M.sh(string.format("%q run --quiet %q %q %s", exe, script, a, part))
  M.eq(rc1, 0, "the first part: " .. out1)
  local out2, rc2 = M.sh(string.format("%q run --quiet --resume %q %q", exe, script, a))
  M.eq(rc2, 0, "resumed: " .. out2)
  local out3, rc3 = M.sh(string.format("%q run --quiet -j 2 %q %q", exe, script, b))
  M.eq(rc3, 0, "-j 2: " .. out3)
  M.eq(out2, out3, "resumed and -j 2 alike, to the bit")
  return out2, a, b
end

-- A fresh directory for a test's files (the caller removes it).
function M.tmpdir()
  local dir = os.tmpname()
  os.remove(dir)
  assert(os.execute("mkdir -p '" .. dir .. "'"))
  return dir
end

-- A system's positions and velocities (and box side), to the bit, as one
-- string: two systems that continue alike give the same.
function M.state_bits(sys)
  local out = {string.format("%a", sys.L)}
  for _, p in ipairs(sys:positions()) do out[#out + 1] = string.format("%a %a", p[1], p[2]) end
  for _, v in ipairs(sys:velocities()) do out[#out + 1] = string.format("%a %a", v[1], v[2]) end
  return table.concat(out, ";")
end

function M.done()
  if M.failures > 0 then
    io.stderr:write(M.failures, " check(s) failed\n")
    os.exit(1)
  end
  print("0 failed")
end

return M
