-- bagnold.estimate: what a script would cost, without running it.
--
-- Under `bagnold run --estimate SCRIPT`, every sweep, campaign, ladder,
-- run and measure only adds its work here and does none of it (a
-- measurement comes back with every number NaN, and nothing is written);
-- at the end, report() prints the runs, the particle-steps and the wall
-- time they would take, calibrated by a short run at each (N, phi, Q)
-- involved, for -j 1 and for the cores of this machine. A script that
-- continues a finished run's state takes it from state(store, record), a
-- script that compares its numbers skips the comparison (NaN under
-- bagnold.estimating), so that every script has a cost.
local bagnold = require "bagnold"

local M = {}

local tasks = {}   -- {N, phi, Q, steps, max_steps}: one chain or one run/measure each
local runs = 0

-- A chain (or a lone run) of `steps` steps of N disks at phi and Q; `count`
-- runs it writes; dt its step where not Q's default (the calibration then
-- times that step: a coarser one rebuilds the neighbour list more often);
-- at most max_steps (default steps) where it measures to a target.
function M.add(N, phi, Q, steps, count, dt, max_steps)
  tasks[#tasks + 1] = {N = N, phi = phi, Q = Q, steps = steps, dt = dt,
                       max_steps = math.max(steps, max_steps or steps)}
  runs = runs + (count or 0)
end
bagnold.on_work(M.add)  -- run and measure tell it their work under bagnold.estimating

-- What was added: the runs, and the steps summed over every task (and the
-- most they may take, max_steps).
function M.totals()
  local steps, max_steps = 0, 0
  for _, t in ipairs(tasks) do steps, max_steps = steps + t.steps, max_steps + t.max_steps end
  return {runs = runs, tasks = #tasks, steps = steps, max_steps = max_steps}
end

-- The final state of finished run `record` (a store's record: name, N,
-- phi, Q, rate, dt) of store, for a script to continue; under --estimate
-- a fresh system with the run's parameters instead, whose runs and
-- measurements are only counted: a state may not be there (a compact
-- store's states/ is not committed), and is not needed to count.
function M.state(store, record)
  if not bagnold.estimating then return store:state(record.name) end
  return bagnold.system{N = record.N, phi = record.phi, Q = record.Q, rate = record.rate,
                        dt = record.dt, unsafe_dt = true}
end

-- Forgets what was added (a script that prints its own estimate first).
function M.reset()
  tasks, runs = {}, 0
end

local CALIBRATION_N = 16384   -- larger systems are timed at this size, per particle-step

-- Seconds per particle-step at (N, phi, Q), at Q's step: a random start
-- relaxed at Q = 1 and a fast rate, then timed measuring at Q and a slow
-- rate. (Timed
-- straight from the random start, the cost is 2 to 3 times a steady
-- state's: the transient rebuilds its neighbour list far more often; and
-- the step, which Q sets, sets how often a steady state rebuilds.)
function M.calibrate(N, phi, Q, dt)
  local n = math.max(64, math.min(N, CALIBRATION_N))
  n = n - n % 2
  local was = bagnold.estimating
  bagnold.estimating = false  -- the calibration itself runs
  local ok, cost = pcall(function()
    -- relaxed at Q = 1 (its large step relaxes fast), then at the task's Q and step
    local sys <close> = bagnold.system{N = n, phi = phi, Q = 1, rate = 1e-2, seed = 7}
    sys:run{steps = 3000}
    sys.rate, sys.Q = 1e-4, Q or 1
    if dt then sys.dt = dt end
    sys:run{steps = 500}
    local t0 = os.clock()
    sys:measure{steps = 2000, every = 100, quiet = true}  -- a timing: its window is no one's
    return (os.clock() - t0) / (2000 * sys.N)
  end)
  bagnold.estimating = was
  if not ok then error(cost, 0) end
  return cost
end

-- Seconds per particle-step at a slow rung's own rate (o: N, phi, Q, rate,
-- dt = a step rule, steps, seed, and every = the steps between samples as
-- the rung takes them, since each sample costs a pass over the pairs and
-- the clusters): a fresh chain sheared down to the rate as a campaign's
-- ladder does (strain 1 at 1e-3, 0.3 at 1e-4, 20000 steps at the rate),
-- then timed measuring. calibrate times at 1e-4, where the disks move
-- farther per step and the neighbour list is rebuilt more often, so at
-- 1e-5 and 1e-6 it overstates; this is what such a rung costs.
function M.at_rate(o)
  local sys <close> = bagnold.system{N = o.N or 1024, phi = o.phi, Q = o.Q, rate = 1e-3,
                                     seed = o.seed or 3, dt = o.dt or "accurate"}
  sys:run{strain = 1}
  if o.rate < 1e-3 then sys.rate = math.max(o.rate, 1e-4); sys:run{strain = 0.3} end
  sys.rate = o.rate
  sys:run{steps = 20000}
  local steps = o.steps or 100000
  local t0 = os.clock()
  sys:measure{steps = steps, every = o.every or math.max(1, steps // 100), quiet = true}
  return (os.clock() - t0) / (steps * sys.N), sys.dt
end

-- The longest a list of task times takes on k workers, the longest first.
local function makespan(times, k)
  table.sort(times, function(a, b) return a > b end)
  local free = {}
  for w = 1, k do free[w] = 0 end
  for _, t in ipairs(times) do
    table.sort(free)
    free[1] = free[1] + t
  end
  table.sort(free)
  return free[#free]
end

local function hours(s)
  if s < 120 then return string.format("%.0f s", s) end
  if s < 7200 then return string.format("%.0f min", s / 60) end
  return string.format("%.1f h", s / 3600)
end

-- Prints the estimate (stderr) and returns it: runs, steps,
-- particle_steps, and serial, the seconds with -j 1 (and max_steps and
-- most, the seconds, where measurements to a target run to max_strain); with count_only
-- (--estimate=count) the work added alone, without the calibration that
-- times it.
function M.report(cores, count_only)
  local steps, particle_steps, max_steps = 0, 0, 0
  for _, t in ipairs(tasks) do
    steps, particle_steps = steps + t.steps, particle_steps + t.steps * t.N
    max_steps = max_steps + t.max_steps
  end
  io.stderr:write(string.format("estimate: %d runs, %d chains or measurements, %.4g steps, "
                                .. "%.4g particle-steps\n", runs, #tasks, steps, particle_steps))
  if count_only then return {runs = runs, steps = steps, particle_steps = particle_steps} end
  local cost, times, most = {}, {}, {}
  for i, t in ipairs(tasks) do
    local key = string.format("%d|%.17g|%.17g|%.17g", math.min(t.N, CALIBRATION_N), t.phi, t.Q,
                              t.dt or 0)
    cost[key] = cost[key] or M.calibrate(t.N, t.phi, t.Q, t.dt)
    times[i], most[i] = t.steps * t.N * cost[key], t.max_steps * t.N * cost[key]
  end
  local serial, upper = 0, 0
  for i, t in ipairs(times) do serial, upper = serial + t, upper + most[i] end
  io.stderr:write(string.format("estimate: about %s with -j 1, %s with -j %d (this machine's "
                                .. "cores), from a short calibration at each (N, phi, Q)\n",
                                hours(serial),
                                hours(makespan(times, cores)), cores))
  if upper > serial then  -- measurements to a target: the first chunk expected, max_strain at most
    io.stderr:write(string.format("estimate: at most %.4g steps, %s with -j 1, %s with -j %d, "
                                  .. "where every measurement to a target runs to its "
                                  .. "max_strain\n", max_steps, hours(upper),
                                  hours(makespan(most, cores)), cores))
  end
  return {runs = runs, steps = steps, particle_steps = particle_steps, serial = serial,
          max_steps = max_steps, most = upper}
end

return M
