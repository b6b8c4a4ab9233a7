-- test_store.lua — the HDF5 store from Lua: snapshots continue bit for bit,
-- measurements written to a results directory read back exactly, finished
-- runs are not overwritten unless asked, and bad files and misuse raise
-- errors that name the problem.
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local E = check.check_error

local base = check.tmpdir()
local function path(name) return base .. "/" .. name end

-- a snapshot continues exactly like the system it was taken from
do
  local sys <close> = bagnold.system{N = 128, phi = 0.82, Q = 2, rate = 1e-3, seed = 4}
  sys:run{strain = 0.3}
  check.eq(sys:save(path("snap.h5"), "steady"), sys, "save returns the system")
  local copy <close> = bagnold.load(path("snap.h5"))
  check.eq(copy.steps, sys.steps, "steps")
  check.eq(copy.strain, sys.strain, "strain")
  check.eq(copy.Q, sys.Q, "Q")
  check.eq(check.state_bits(copy), check.state_bits(sys), "state after loading")
  sys:run{strain = 0.2}
  copy:run{strain = 0.2}
  check.eq(check.state_bits(copy), check.state_bits(sys), "state after continuing both")
  -- seeding a slower rate from a saved steady state
  copy.rate = 1e-4
  check.eq(copy.rate, 1e-4, "a loaded system takes a new rate")
  E("already holds a snapshot 'steady'", sys.save, sys, path("snap.h5"), "steady")
  sys:save(path("snap.h5"), "steady", {replace = true})
  sys:save(path("snap.h5"), "later")
  E("holds 2 snapshots: say which one", bagnold.load, path("snap.h5"))
  check.eq(bagnold.load(path("snap.h5"), "later").steps, sys.steps, "load by name")
  E("no bagnold snapshot 'nope'", bagnold.load, path("snap.h5"), "nope")
  E("unknown option 'replac'", sys.save, sys, path("snap.h5"), "x", {replac = true})
end

-- bad files: the message names the file and the problem
do
  E(path("missing.h5") .. ": cannot read it", bagnold.load, path("missing.h5"))
  local f = assert(io.open(path("text.h5"), "w"))
  f:write("this is not HDF5\n")
  f:close()
  E(path("text.h5") .. ": not an HDF5 file", bagnold.load, path("text.h5"))
  local good = assert(io.open(path("snap.h5"), "rb")):read("a")
  local cut = assert(io.open(path("cut.h5"), "wb"))
  cut:write(good:sub(1, #good // 2))
  cut:close()
  E(path("cut.h5"), bagnold.load, path("cut.h5"), "steady")
end

-- a results directory
do
  local dir = path("results")
  E("not a bagnold results directory", bagnold.open, dir)
  local store <close> = bagnold.open(dir, "new")
  local sys <close> = bagnold.system{N = 128, phi = 0.80, Q = 1, rate = 1e-3, seed = 2}
  local m = sys:measure{strain = 0.4, every = 0.01, store = store, name = "one",
                        info = {phi = 0.80, Q = 1, run = 1, label = "first", flag = true}}
  check.ok(store:has("one"), "the run is in the store")
  check.ok(not store:has("two"), "no other run")
  local runs = store:runs()
  check.eq(#runs, 1, "one run")
  local r = runs[1]
  check.eq(r.name, "one", "name")
  check.eq(r.label, "first", "a string parameter")
  check.eq(r.flag, 1, "a boolean parameter, as a number")
  check.eq(r.run, 1, "run")
  check.eq(math.type(r.N), "integer", "N is an integer")
  check.eq(r.N, 128, "N")
  for _, q in ipairs{"Bp", "Bs", "mu", "I", "Z", "tau_dur", "nu_coll", "Bp_kin", "E_el"} do
    check.eq(r[q], m[q], q .. " reads back exactly")
    check.eq(r.err[q], m.err[q], q .. " error reads back exactly")
  end
  check.eq(#r.series.Bp, #m.series.Bp, "series length")
  check.eq(r.series.Bp[7], m.series.Bp[7], "a series value")
  check.eq(r.theta.density[40], m.theta.density[40], "theta")
  check.eq(r.samples, m.samples, "samples")
  -- the state at the end of the run seeds the next one
  local next_sys <close> = store:state("one")
  check.eq(check.state_bits(next_sys), check.state_bits(sys), "the run's final state")
  check.eq(store:resume("one"), nil, "a finished run has no checkpoint")
  -- misuse
  E("with a store, 'name' (a string) names the run", sys.measure, sys,
    {strain = 0.1, store = store})
  E("need a 'store'", sys.measure, sys, {strain = 0.1, name = "x"})
  E("info.bad must be a number, string or boolean", sys.measure, sys,
    {strain = 0.1, store = store, name = "x", info = {bad = {}}})
  E("run name 'a/b'", sys.measure, sys, {strain = 0.1, store = store, name = "a/b"})
  E("unknown option 'wal'", sys.measure, sys,
    {strain = 0.1, store = store, name = "x", checkpoint = {wal = 1}})
  local ro <close> = bagnold.open(dir)
  E("opened read-only", sys.measure, sys, {strain = 0.1, store = ro, name = "x"})
  E("invalid option 'bogus'", bagnold.open, dir, "bogus")
  -- no silent overwrite
  E("already holds 1 finished run:", bagnold.open, dir, "new")
  check.eq(#bagnold.open(dir, "append"):runs(), 1, "append keeps the runs")
  -- leftovers of cut-short writes, NAME.tmp-HOST-PID: removed when their
  -- writer is gone (a dead process of this host, or an hour untouched),
  -- kept when it may be a write under way (another host's, a live process)
  local function exists(name)
    local f = io.open(dir .. "/checkpoints/" .. name)
    if f then f:close() end
    return f ~= nil
  end
  local host = io.popen("uname -n"):read("l")
  local dead = io.popen("sh -c 'echo $$'"):read("l")
  local live = io.popen("echo $PPID"):read("l")  -- this test's own process
  -- a killed worker whose parent died too stays a zombie where PID 1 never
  -- reaps (some containers): here `sleep 60` inherits a child that ends
  -- after it started (so the shell cannot reap it first) and never waits
  local parent = io.popen("sh -c 'sleep 0.3 & echo $! $$; exec sleep 60'")
  local zombie, sleeper = parent:read("n", "n")
  local function state(pid)
    local f = io.open("/proc/" .. pid .. "/stat")
    local s = f and f:read("a"):match("%) (%a)")
    if f then f:close() end
    return s
  end
  -- wait until it is one: under load the child may not have run, or even
  -- shown in /proc, for a while (a nil state is not yet, not done)
  for _ = 1, 3000 do
    local st = state(zombie)
    if st ~= nil and st ~= "R" and st ~= "S" and st ~= "D" then break end
    os.execute("sleep 0.01")
  end
  check.eq(state(zombie), "Z", "the test's zombie is a zombie")
  local files = {stale = "a.h5.tmp-elsewhere-1", other = "b.h5.tmp-elsewhere-2",
                 dead = "c.h5.tmp-" .. host .. "-" .. dead,
                 live = "d.h5.tmp-" .. host .. "-" .. live,
                 zombie = "e.h5.tmp-" .. host .. "-" .. zombie}
  for _, name in pairs(files) do
    assert(os.execute("touch '" .. dir .. "/checkpoints/" .. name .. "'"))
  end
  assert(os.execute("touch -d '2 hours ago' '" .. dir .. "/checkpoints/" .. files.stale .. "'"))
  bagnold.open(dir, "append")
  check.eq(exists(files.stale), false, "an hour-old temporary file is removed")
  check.eq(exists(files.dead), false, "a dead local writer's temporary file is removed")
  check.eq(exists(files.other), true, "another host's fresh temporary file stays")
  check.eq(exists(files.live), true, "a live writer's temporary file stays")
  check.eq(exists(files.zombie), false, "an unreaped dead writer's temporary file is removed")
  os.execute("kill " .. sleeper)
  parent:close()
  check.eq(#bagnold.open(dir, "replace"):runs(), 0, "replace empties it")
end

-- a sweep into a directory: refused the second time without --resume
do
  local o = {N = 64, phi = 0.8, Q = 1, rates = {1e-3}, runs = 1, strain = 0.2,
             out = path("sweep")}
  local first = protocol.sweep(o)
  E("already holds 1 finished run:", protocol.sweep, o)
  o.overwrite = true
  local again = protocol.sweep(o)
  check.eq(again.points[1].Bp, first.points[1].Bp, "same seed, same numbers")
  local back = protocol.points(bagnold.open(path("sweep")):runs())
  check.eq(back[1].Bp, first.points[1].Bp, "points from the stored runs")
  local points = require "bagnold.points"  -- their home; protocol's names are its functions
  check.eq(protocol.points, points.of, "protocol.points is bagnold.points.of")
  check.eq(protocol.model_of, points.model_of, "protocol.model_of is bagnold.points.model_of")
  check.eq(points.combine(first.runs).Bp, first.points[1].Bp, "points.combine: one point")
  -- resuming reads the finished runs back, and refuses other parameters
  bagnold.resuming, o.overwrite = true, nil
  check.eq(protocol.sweep(o).points[1].Bp, first.points[1].Bp, "resumed: read back")
  o.strain = 0.3
  E("has strain = 0.2", protocol.sweep, o)
  o.strain, o.measure = 0.2, {discard = 0.25}
  E("has discard = 0.5", protocol.sweep, o)
  -- the cost under --resume: only what is left (nothing here; the second
  -- rung of a longer ladder, alone)
  local estimate = require "bagnold.estimate"
  o.strain, o.measure = 0.2, nil
  estimate.reset()
  protocol.estimate(o, o.out)
  check.eq(estimate.totals().runs, 0, "resuming a finished sweep costs nothing")
  local longer = {}
  for k, v in pairs(o) do longer[k] = v end
  longer.rates = {1e-3, 5e-4}
  estimate.reset()
  protocol.estimate(longer, o.out)
  local t = estimate.totals()
  check.eq(t.runs, 1, "one rung left")
  check.eq(t.steps, protocol.cost(longer).steps - protocol.cost(o).steps,
           "its steps alone: the first rung's state is there")
  estimate.reset()
  bagnold.resuming = false
  protocol.estimate(o, o.out)
  check.eq(estimate.totals().runs, 1, "not resuming: the whole sweep")
  estimate.reset()
  E("'checkpoint', 'overwrite' and 'compact' need 'out'", protocol.sweep,
    {N = 64, phi = 0.8, rates = {1e-3}, strain = 0.2, overwrite = true})
end

-- a trajectory: a frame at the start and every 0.1 strain, the last one
-- the system's own configuration; its export holds every frame
do
  local sys <close> = bagnold.system{N = 64, phi = 0.8, Q = 1, rate = 1e-2, seed = 5}
  local start = sys:positions()
  sys:measure{strain = 0.5, every = 0.01, dump = {every = 0.1, file = path("traj.h5")}}
  local t = bagnold.read_frames(path("traj.h5"))
  check.eq(t.walled, false, "a Lees-Edwards trajectory's y is periodic")
  check.eq(#t.frames, 6, "frames at strain 0, 0.1, ..., 0.5")
  check.eq(t.N, 64, "N")
  check.eq(t.frames[1].position[7][1], start[7][1], "the first frame is the start")
  local last, now, v = t.frames[6], sys:positions(), sys:velocities()
  check.eq(last.step, sys.steps, "the last frame's step")
  check.eq(last.position[64][2], now[64][2], "the last frame is the end")
  check.eq(last.velocity[3][1], v[3][1], "its velocities, as sys:velocities()")
  check.near(t.frames[4].offset, 0.3 * t.L, 1e-9, "the LE offset: strain L")
  for k = 2, 6 do
    check.eq(t.frames[k].step - t.frames[k - 1].step, t.frames[2].step - t.frames[1].step,
             "evenly spaced frames")
  end
  local export = require "bagnold.export"
  check.eq(export.xyz(path("traj.h5"), nil, path("traj.xyz")), 6, "frames exported")
  local lines = 0
  for _ in io.lines(path("traj.xyz")) do lines = lines + 1 end
  check.eq(lines, 6 * (64 + 2), "extended XYZ: N + 2 lines a frame")
  E("dump.every = nan: a strain > 0 is required", sys.measure, sys,
    {strain = 0.1, dump = {file = path("t2.h5")}})
  E("dump needs a 'file', or a store", sys.measure, sys, {strain = 0.1, dump = {every = 0.05}})
  E("unknown option 'evry'", sys.measure, sys, {strain = 0.1, dump = {evry = 0.05}})
  E("no particle group 'nope'", bagnold.read_frames, path("traj.h5"), "nope")
  E("measure.dump takes no 'file'", protocol.sweep,
    {N = 64, phi = 0.8, rates = {1e-2}, strain = 0.2, out = path("dumps"),
     measure = {dump = {every = 0.1, file = path("one.h5")}}})
  E("dump: cannot write", sys.measure, sys,
    {strain = 0.1, dump = {every = 0.05, file = "/nonexistent-dir/t.h5"}})
  E("sweep: measure.dump needs 'out'", protocol.sweep,
    {N = 64, phi = 0.8, rates = {1e-2}, strain = 0.2, measure = {dump = {every = 0.1}}})
end

-- a mistyped directory: under --resume one that is not there is refused by
-- name (not recomputed afresh), and no store makes a missing parent
do
  local function exists(p) return os.rename(p, p) ~= nil end
  local o = {N = 64, phi = 0.8, Q = 1, rates = {1e-2}, strain = 0.05, out = path("ladder-otu")}
  bagnold.resuming = true
  E("sweep: --resume: " .. path("ladder-otu") .. ": it does not exist", protocol.sweep, o)
  E("campaign: --resume: " .. path("ladder-otu") .. ": it does not exist", protocol.campaign,
    {{N = 64, phi = 0.8, rates = {1e-2}, strain = 0.05}}, {out = o.out})
  bagnold.resuming = false
  check.eq(exists(path("ladder-otu")), false, "nothing made")
  E("its parent " .. path("typo") .. " does not exist", bagnold.open, path("typo/run"), "new")
  o.out = path("typo/run")
  E("its parent " .. path("typo") .. " does not exist", protocol.sweep, o)
  check.eq(exists(path("typo")), false, "no parent made")
  o.out = path("made")
  check.eq(#protocol.sweep(o).runs, 1, "the directory itself is made")
end

os.execute("rm -rf '" .. base .. "'")
check.done()
