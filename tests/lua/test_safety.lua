-- test_safety.lua — no command loses a finished run it did not write
-- itself, and no store replaces a finished run unless asked by name; a
-- compact results directory (no series, states beside the runs) gives the
-- same numbers as a whole one, and recomputes a state that is missing.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error
local exe = assert(arg[1], "usage: test_safety.lua BAGNOLD")

local base = os.tmpname()
os.remove(base)
assert(os.execute("mkdir -p '" .. base .. "'"))
local function path(name) return base .. "/" .. name end
local function exists(p)
  local f = io.open(p)
  if f then f:close() end
  return f ~= nil
end

-- a finished run that some other protocol wrote into the directory
local function foreign_run(dir)
  local store <close> = bagnold.open(dir, "update")
  local sys <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-2, seed = 9}
  return sys:measure{strain = 0.05, store = store, name = "foreign"}.Bp
end

-- 1. an overwriting sweep (the demo's) replaces its own runs only
do
  local dir = path("shared")
  local foreign = foreign_run(dir)
  local o = {N = 64, phi = 0.8, Q = 1, rates = {1e-2}, runs = 1, strain = 0.05, out = dir,
             overwrite = true}
  local first = protocol.sweep(o)
  local again = protocol.sweep(o)
  check.eq(again.points[1].Bp, first.points[1].Bp, "the overwritten run, recomputed")
  local kept = bagnold.open(dir):read("foreign")
  check.eq(kept.Bp, foreign, "the other protocol's finished run is still there, unchanged")
  check.eq(#bagnold.open(dir):runs(), 2, "its run and the sweep's")
  -- the demo itself, into a directory with another finished run
  local demo = arg[0]:gsub("[^/]*$", "") .. "../../scripts/demo.lua"
  local cmd = string.format("'%s' run --quiet '%s' N=64 strain=0.05 runs=1 rate=1e-2 out='%s' "
                            .. ">/dev/null", exe, demo, dir)
  check.ok(os.execute(cmd), "the demo runs into a directory holding other runs")
  check.eq(bagnold.open(dir):read("foreign").Bp, foreign, "the demo left the other run alone")
end

-- 2. "append" never replaces a finished run, and says so before the work
do
  local dir = path("append")
  foreign_run(dir)
  local store <close> = bagnold.open(dir, "append")
  local sys <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-2, seed = 1}
  local steps = sys.steps
  E("run foreign is finished in " .. dir .. " already", sys.measure, sys,
    {strain = 0.05, store = store, name = "foreign"})
  E("open it \"update\" to replace runs by name", sys.measure, sys,
    {strain = 0.05, store = store, name = "foreign"})
  check.eq(sys.steps, steps, "refused before any step")
  local new <close> = bagnold.open(path("fresh"), "new")
  sys:measure{strain = 0.05, store = new, name = "once"}
  E("run once is finished", sys.measure, sys, {strain = 0.05, store = new, name = "once"})
  -- "update" replaces by name, and only that run
  local upd <close> = bagnold.open(dir, "update")
  local m = sys:measure{strain = 0.05, store = upd, name = "foreign"}
  check.eq(bagnold.open(dir):read("foreign").Bp, m.Bp, "update replaced the run of that name")
end

-- 3. a compact sweep: the same numbers, no series, states in states/
do
  local o = {N = 64, phi = 0.8, Q = 2, rates = {1e-2, 3e-3}, runs = 1, strain = 0.05,
             out = path("whole")}
  local whole = protocol.sweep(o)
  o.out, o.compact = path("compact"), true
  local compact = protocol.sweep(o)
  for k = 1, 2 do
    check.eq(compact.points[k].Bp, whole.points[k].Bp, "compact and whole agree, rung " .. k)
  end
  local store = bagnold.open(path("compact"))
  local r = store:runs()
  check.eq(#r, 2, "two runs")
  check.eq(#r[1].series.time, 0, "a compact run keeps no series")
  check.ok(#bagnold.open(path("whole")):runs()[1].series.time > 0, "a whole run keeps them")
  check.ok(store:has(r[1].name, "states"), "its state is in states/")
  -- a fresh clone of a compact directory has no states: resuming recomputes
  -- the missing state of rung 1 to continue with rung 2, bit for bit
  os.execute("rm -rf '" .. path("compact") .. "/states' '" .. path("compact") .. "/runs/"
             .. r[2].name .. ".h5'")
  bagnold.resuming = true
  local resumed = protocol.sweep(o)
  bagnold.resuming = false
  check.eq(resumed.points[2].Bp, whole.points[2].Bp, "rung 2 from a recomputed state")
  check.eq(exists(path("compact") .. "/runs/" .. r[2].name .. ".h5"), true, "rung 2 written")
end

-- 4. a plan too long to hold is refused before anything is allocated (it
-- once wrapped cap * sizeof and overflowed the heap)
do
  local sys <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-2}
  E("would be 2305843009213693952 samples; at most 16777216 fit in memory", sys.measure, sys,
    {steps = 2^61, every = 1})
  check.eq(sys.steps, 0, "nothing ran")
end

-- 5. a dilute box: the cell grid goes by N, not by the box's area
do
  local sys <close> = bagnold.system{N = 1024, phi = 1e-7, rate = 1e-2}
  sys:run{steps = 10}
  check.eq(sys.steps, 10, "phi = 1e-7 runs, in little memory")
end

-- 6. a sweep checks every option before it makes a directory or a worker,
-- and says what is wrong in one error (not once per task)
do
  local function sweep_with(extra)
    local o = {N = 64, phi = 0.8, Q = {1, 2}, rates = {1e-2}, strain = 0.05,
               out = path("never")}
    for k, v in pairs(extra) do o[k] = v end
    return function() return protocol.sweep(o) end
  end
  local cases = {
    {{ratio = 0.5}, "ratio = 0.5: the diameter ratio"},
    {{alpha = 0.5}, "alpha"},
    {{dt = -1}, "dt for phi = 0.8, Q = 1 must be a number > 0, got -1"},
    {{dt = function() return "x" end}, "dt for phi = 0.8, Q = 1 must be a number > 0"},
    {{seed = {}}, "seed must be a whole number"},
    {{N = 0 / 0}, ": must be a whole number"},
    {{phi = 2}, "phi"},
    {{Q = {1, -1}}, "Q = -1"},
    {{rates = {0}}, "rates must be > 0"},
    {{measure = {evry = 1}}, "unknown option 'evry'"},
    {{measure = {every = 1}}, "measure.every for phi = 0.8, Q = 1, rate = 0.01 must be a strain"},
    {{measure = {discard = 1}}, "measure.discard = 1: must be a fraction in [0, 1)"},
    {{on_run = 3}, "on_run must be a function"},
    {{runs = math.maxinteger}, "is more than 1000000 chains"},
  }
  for _, c in ipairs(cases) do
    local ok, msg = pcall(sweep_with(c[1]))
    check.ok(not ok and msg:find(c[2], 1, true), "sweep refuses: " .. c[2] .. ", got "
             .. tostring(msg))
    check.ok(not ok and not msg:find("task", 1, true), "one error, not one per task: "
             .. tostring(msg))
  end
  check.eq(exists(path("never")), false, "no directory was made for a refused sweep")
  E("ladder: option 'system' must be an open bagnold.System, got table", protocol.ladder,
    {system = {}, rates = {1e-2}, strain = 1})
  check.eq(bagnold.type(bagnold.system{N = 64, phi = 0.8}), "system", "bagnold.type")
  check.eq(bagnold.type({}), nil, "bagnold.type of a table")
end

-- 7. calls that could hang are refused; metatables are not the user's to change
do
  E("would take", bagnold.collide, {Q = 2^62})
  E("would take", bagnold.collide, {Q = 1e-300})
  E("would take", bagnold.collide, {dt = 1e-300})
  E("ratio = -1", bagnold.collide, {pair = "ss", ratio = -1})
  local sys = bagnold.system{N = 64, phi = 0.8}
  check.eq(getmetatable(sys), "bagnold.System", "the metatable is protected")
  check.ok(not pcall(setmetatable, sys, {}), "and cannot be replaced")
  local store = bagnold.open(path("append"))
  check.eq(getmetatable(store), "bagnold.Store", "the store's too")
end

-- 8. an error raised inside the library names the user's line
do
  local script = path("user.lua")
  local f = assert(io.open(script, "w"))
  f:write('local protocol = require "bagnold.protocol"\n\n'
          .. 'protocol.sweep{N = 64, phi = 0.8, rates = {1e-2}, strain = 0.05, ratio = 0.5}\n')
  f:close()
  local p = io.popen(string.format("'%s' run '%s' 2>&1", exe, script))
  local out = p:read("a")
  p:close()
  check.ok(out:find(script .. ":3: bagnold.system: ratio = 0.5", 1, true),
           "the message names the user's line: " .. out)
end

-- 9. files in a results directory that are not what they claim
do
  local dir = path("odd")
  local store <close> = bagnold.open(dir, "new")
  local sys <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-2, seed = 3}
  local long = string.rep("x", 600)
  local m = sys:measure{strain = 0.05, store = store, name = "good", info = {note = long}}
  store:close()  -- the writer's lock: the processes below write there too
  local function sh(cmd) assert(os.execute(cmd), cmd) end
  local runs = dir .. "/runs/"
  -- a long info string reads back (it once broke runs() for the whole directory)
  check.eq(bagnold.open(dir):read("good").note, long, "a 600-character info string")
  -- a checkpoint copied into runs/, a copy under another name, a stray
  -- name, a FIFO, a temporary file: runs() skips them all, and lists the good
  -- a real checkpoint: a run killed (-9) once its first checkpoint is written
  local cut = string.format([[
    local store = bagnold.open('%s', 'append')
    local s = bagnold.system{N = 64, phi = 0.8, rate = 1e-2, seed = 5}
    s:measure{strain = 1000, store = store, name = 'cut', checkpoint = {strain = 0.01}}]], dir)
  local child = io.popen(string.format("'%s' run --quiet -e \"%s\" & echo $!", exe, cut))
  local pid = child:read("l")
  for _ = 1, 1000 do
    if exists(dir .. "/checkpoints/cut.h5") then break end
    os.execute("sleep 0.01")
  end
  sh("kill -9 " .. pid)
  child:close()
  sh("cp '" .. dir .. "/checkpoints/cut.h5' '" .. runs .. "cut.h5'")
  sh("cp '" .. runs .. "good.h5' '" .. runs .. "copy.h5'")
  sh("cp '" .. runs .. "good.h5' '" .. runs .. "bad name!.h5'")
  sh("cp '" .. runs .. "good.h5' '" .. runs .. "good.h5.tmp-elsewhere-1.h5'")
  sh("mkfifo '" .. runs .. "fifo.h5'")
  local listed = bagnold.open(dir):runs()
  local names = {}
  for _, r in ipairs(listed) do names[#names + 1] = r.name end
  table.sort(names)
  check.eq(table.concat(names, " "), "good", "only the finished runs are listed")
  E("is not finished (a checkpoint copied into runs/?)", function()
    return bagnold.open(dir):read("cut") end)
  E("holds another run (a copy under a new name?)", function()
    return bagnold.open(dir):read("copy") end)
  E("not a regular file", bagnold.load, runs .. "fifo.h5")
  E("not a regular file", function() return bagnold.open(dir):read("fifo") end)
  check.eq(bagnold.open(dir):has("fifo"), false, "a FIFO is no finished run")
  -- a stale checkpoint beside its finished run goes when the store is opened to write
  sh("cp '" .. runs .. "good.h5' '" .. dir .. "/checkpoints/good.h5'")
  bagnold.open(dir, "append")
  check.eq(exists(dir .. "/checkpoints/good.h5"), false, "the served checkpoint is removed")
  check.eq(m.Bp, bagnold.open(dir):read("good").Bp, "the finished run is untouched")
end

-- 10. resuming a sweep with another sampling plan is refused
do
  local o = {N = 64, phi = 0.8, Q = 1, rates = {1e-2}, strain = 0.05, out = path("plan")}
  protocol.sweep(o)
  bagnold.resuming = true
  o.measure = {every = 0.01}
  E("has measure.every = the default, but this sweep asks for 0.01", protocol.sweep, o)
  bagnold.resuming = false
end

-- 11. a step that gives wrong physics is refused unless asked for, and a
-- measurement whose energy does not balance says so
do
  E("dt = 0.7 is above the safe step 0.259 for Q = 1", bagnold.system,
    {N = 64, phi = 0.8, Q = 1, dt = 0.7})
  E("dt = 0.8 is above the safe step", bagnold.system, {N = 64, phi = 0.8, Q = 10, dt = 0.8})
  local sys <close> = bagnold.system{N = 64, phi = 0.8, Q = 1, dt = 0.2}
  E("setting dt: dt = 0.7 is above", function() sys.dt = 0.7 end)
  E("setting Q: dt = 0.2 is above the safe step", function() sys.Q = 0.05 end)
  check.eq(bagnold.system{N = 64, phi = 0.8, Q = 1, dt = 0.7, unsafe_dt = true}.dt, 0.7,
           "unsafe_dt = true: as asked")
  for _, Q in ipairs{1e-3, 0.01, 0.1, 0.5, 1, 2, 10, 100, 1e4} do
    check.ok(bagnold.default_dt(Q) <= 0.5 * 0.52 / (0.5 * 4 / (math.pi * Q)
             + math.sqrt((2 / (math.pi * Q)) ^ 2 + 4 / math.pi)) * 2,
             "the paper's default step is safe at Q = " .. Q)
    bagnold.system{N = 64, phi = 0.8, Q = Q, dt = bagnold.default_dt(Q)}
  end
  local code = [[
    local u = bagnold.system{N = 1024, phi = 0.8, Q = 1, rate = 1e-3, unsafe_dt = true}
    u:run{strain = 2}
    u.dt = 0.7
    u:measure{strain = 4}]]
  local p = io.popen(string.format("'%s' run --quiet -e \"%s\" 2>&1", exe, code))
  local out = p:read("a")
  p:close()
  check.ok(out:find("the energy does not balance", 1, true), "the imbalance is reported: " .. out)
end

-- 12. a stop signal sent to the parent of -j 2 workers alone reaches them:
-- tests/store/test_signals.sh

-- 13. runs that are doomed are said to be: at rate 0 a measurement is
-- refused; at or above jamming, and for a hand-set step that makes hours,
-- a warning comes before any work
do
  local sys <close> = bagnold.system{N = 64, phi = 0.8}
  E("measure: the system is at rate 0", sys.measure, sys, {time = 10})
  local function stderr_of(code)
    local p = io.popen(string.format("'%s' run -e \"%s\" 2>&1", exe, code))
    local out = p:read("a")
    p:close()
    return out
  end
  check.ok(stderr_of("bagnold.system{N = 64, phi = 0.85, rate = 1e-3}")
           :find("phi = 0.85 is at or above jamming", 1, true), "the jamming warning")
  check.ok(not stderr_of("bagnold.system{N = 64, phi = 0.84, rate = 1e-3}"):find("warning"),
           "no warning below jamming")
  -- friction and other mixtures jam elsewhere (issue 39 §6): at 0.80 with
  -- mu_s 0.5 a run looked jammed (B_p 1528 at 1e-3, 11561 at 1e-4)
  local rough = "bagnold.system{N = 64, phi = %g, rate = 1e-3, friction = {mu = 0.5}}"
  check.ok(stderr_of(rough:format(0.80)):find("phi = 0.8 may be jammed (friction lowers phi_J",
                                              1, true), "the frictional jamming warning")
  check.ok(not stderr_of(rough:format(0.76)):find("warning"), "none below 2D's frictional range")
  check.ok(stderr_of("bagnold.system{N = 64, phi = 0.83, rate = 1e-3, polydispersity = "
                     .. "{dist = 'flat', width = 0.2}}"):find("phi_J of this size mixture is not "
                                                               .. "known", 1, true),
           "a mixture's phi_J unknown, said")
  local long = stderr_of("local s = bagnold.system{N = 65536, phi = 0.8, rate = 1e-6, dt = 0.01}; "
                         .. "pcall(s.measure, s, {strain = 1, every = 2})")
  check.ok(long:find("at the hand-set dt = 0.01 (the default is 0.1) make some", 1, true),
           "the warning of hours: " .. long)
end

-- 14. numbers that would go silently wrong at the edges are refused, before
-- any work: integers a run's numbers cannot hold, wrapped thread counts,
-- NUL bytes, rates and steps that overflow or underflow, info keys that
-- would shadow what was measured
do
  local dir = path("edges")
  local store <close> = bagnold.open(dir, "new")
  local sys <close> = bagnold.system{N = 64, phi = 0.8, rate = 1e-2}
  local function info(i, what)
    E(what, sys.measure, sys, {strain = 1e9, store = store, name = "edge", info = i})
    check.eq(sys.steps, 0, "refused before any step: " .. what)
  end
  info({k = math.maxinteger}, "more than 53 bits")
  info({k = (1 << 53) + 1}, "more than 53 bits")
  info({[""] = 1}, "empty or holds a NUL")
  info({["a\0b"] = 1}, "empty or holds a NUL")
  info({k = "a\0b"}, "info.k holds a NUL byte")
  info({Bp = 1e9}, "info.Bp names what the run measures")
  info({Bp_err = 1}, "info.Bp_err names what the run measures")
  info({err = "x"}, "info.err names what the run measures")
  info({measurement = "x"}, "info.measurement names")
  E("seed = 9007199254740993: must be a whole number from 0 to 2^53", bagnold.system,
    {N = 64, phi = 0.8, seed = (1 << 53) + 1})
  check.ok(bagnold.system{N = 64, phi = 0.8, seed = 1 << 53}, "seed 2^53 is held exactly")
  E("setting threads = 4294967298", function() sys.threads = (1 << 32) + 2 end)
  E("NUL byte", bagnold.open, dir .. "\0x")
  E("rate = 1e-200: below 1e-100", bagnold.system, {N = 64, phi = 0.8, rate = 1e-200})
  E("Q = 4.94066e-324: the time step derived from it underflows", bagnold.system,
    {N = 64, phi = 0.8, Q = 5e-324})
  E("memory", bagnold.system, {N = 170000000, phi = 0.8})
end

os.execute("rm -rf '" .. base .. "'")
check.done()
