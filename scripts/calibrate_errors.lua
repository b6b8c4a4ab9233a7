-- calibrate_errors.lua — are bagnold's error bars right? Independent runs
-- (seeds) at one state point each give a mean x_i and an error e_i per
-- quantity; if the errors are right, z_i = (x_i - xbar) / e_i has variance
-- 1, and over n runs the sample variance lies in the chi^2(n - 1)/(n - 1)
-- interval, 99% of the time. Each run is brought to its steady state by a
-- ladder from a random start, then measured in consecutive windows (no
-- discard) of each length asked for: a window's runs are independent of
-- each other, whatever the windows of one run share.
--
--   bagnold run -j 2 scripts/calibrate_errors.lua [point=all|short|hot|jam|band|test]
--       [seeds=32] [out=data/calibration] [doc=doc/ERRORS.md]
--
-- The points (ERRORS.md says why each):
--   short  phi 0.835, Q 1, N 1024, windows of 0.3, 0.5 and 1 strain at 1e-5:
--          the short windows of the campaign's slowest rungs
--   hot    phi 0.78, Q 500, N 256, 1e-4, dt = "accurate": hot, elastic
--   jam    phi 0.83, Q 1, N 1024, 1e-4: near phi_J
--   band   phi 0.60, Q 1, N 1024, 1e-4: the banded flow
-- (the ladders' last rungs are long where the stress relaxes slowly after
-- a change of rate: at 2 strain of 1e-4 every run at Q 500 and at phi 0.60
-- still relaxed, its B_p falling window by window)
--   test   phi 0.80, Q 1, N 256, 1e-3, a window of 2 strain: the short
--          variant the test suite runs (tests/scripts/test_calibrate.sh)
--   blocking  the figure of ERRORS.md (figure=DIR): one run of 800 strain
--          at the test point, sampled every 0.01 strain; its blocking
--          curves, g(b) = b var_b / var_1 against the block length b, for
--          B_p, B_sigma and Z, naive and corrected (stats.h), against the
--          blocks of 16 that the old rule stopped at in windows of 1, 2, 4
-- The runs go to OUT/NAME (compact run files); the report is printed, and
-- with doc= the table is written into that file between its markers.
-- Run again with the runs there, it reads them back (bagnold run --resume).
local bagnold = require "bagnold"

local a = bagnold.args{point = "all", seeds = 32, out = "data/calibration", doc = "",
                      figure = "doc/errors"}

-- The blocking curves of one long run (point=blocking): per level, the
-- naive g and the one corrected as stats.h corrects it.
if a.point == "blocking" then
  local plot = require "bagnold.plot"
  local sys <close> = bagnold.system{N = 256, phi = 0.80, Q = 1, rate = 1e-3, seed = 1}
  sys:run{strain = 5}
  local m = sys:measure{strain = 800, every = 0.01, discard = 0}
  local series, rows = {}, {"quantity,block_strain,blocks,g_naive,g_corrected"}
  for k, q in ipairs{"Bp", "Bs", "Z"} do
    local x, var1 = m.series[q], nil
    local naive = {x = {}, y = {}, label = q .. ", naive", color = k, pt = 7}
    local fixed = {x = {}, y = {}, label = q .. ", corrected", color = k, pt = 6, dt = 2}
    local b = 1
    while #x >= 16 do
      local n, mean = #x, 0
      for _, v in ipairs(x) do mean = mean + v / n end
      local c0, c1 = 0, 0
      for i, v in ipairs(x) do
        c0 = c0 + (v - mean) ^ 2
        if i > 1 then c1 = c1 + (v - mean) * (x[i - 1] - mean) end
      end
      local var = c0 / (n - 1)
      var1 = var1 or var
      local rho = c1 / c0
      if not (rho > 2 / math.sqrt(n)) then rho = 0 end  -- as stats.h: where significant
      local g = b * var / var1
      local gc = g * (1 + rho) / (1 - rho)
      naive.x[#naive.x + 1], naive.y[#naive.y + 1] = 0.01 * b, g
      fixed.x[#fixed.x + 1], fixed.y[#fixed.y + 1] = 0.01 * b, gc
      rows[#rows + 1] = string.format("%s,%g,%d,%.6g,%.6g", q, 0.01 * b, n, g, gc)
      local y = {}
      for i = 1, n - 1, 2 do y[#y + 1] = 0.5 * (x[i] + x[i + 1]) end
      x, b = y, 2 * b
    end
    series[#series + 1], series[#series + 2] = naive, fixed
  end
  local marks = {}
  for _, w in ipairs{1, 2, 4} do
    marks[#marks + 1] = {x = w / 16, label = string.format("%g/16", w)}
  end
  bagnold.make_dir(a.figure)
  bagnold.make_dir(a.out)
  bagnold.write_file(a.out, "blocking.csv", table.concat(rows, "\n") .. "\n")
  local ok, why = plot.figure(a.figure, {name = "blocking", title = "blocking curves, one "
    .. "800-strain run (φ 0.80, Q 1, N 256, 1e-3); W/16: a W-strain window's 16 blocks",
    xlabel = "block length (strain)",
    ylabel = "g(b) = b var_b / var_1", logx = true, logy = true, marks = marks, series = series})
  print(ok and "drawn: " .. a.figure .. "/blocking.png" or "not drawn: " .. tostring(why))
  return
end

local points = {
  {name = "short", N = 1024, phi = 0.835, Q = 1, rate = 1e-5, ladder = {{1e-4, 3}, {1e-5, 3}},
   windows = {0.3, 0.5, 1}},
  {name = "hot", N = 256, phi = 0.78, Q = 500, rate = 1e-4, dt = "accurate",
   ladder = {{1e-3, 5}, {1e-4, 15}}, windows = {0.5, 1, 2, 4}},
  {name = "jam", N = 1024, phi = 0.83, Q = 1, rate = 1e-4, ladder = {{1e-3, 3}, {1e-4, 2}},
   windows = {0.5, 1, 2, 4}},
  {name = "band", N = 1024, phi = 0.60, Q = 1, rate = 1e-4, ladder = {{1e-3, 3}, {1e-4, 15}},
   windows = {0.5, 1, 2, 4}},
  {name = "test", N = 256, phi = 0.80, Q = 1, rate = 1e-3, ladder = {{1e-3, 3}}, windows = {2}},
}
local quantities = {"Bp", "Bs", "mu", "Z", "tau_dur"}

local chosen = {}
for _, p in ipairs(points) do
  if a.point == p.name or (a.point == "all" and p.name ~= "test") then chosen[#chosen + 1] = p end
end
if #chosen == 0 then error("calibrate_errors: no point named " .. a.point, 0) end

local function run_name(p, seed, w)
  return string.format("%s_seed%02d_w%g", p.name, seed, w)
end

-- One seed: the ladder from a random start, then its windows one after
-- the other, each a run of the store (read back where it is there).
local stores = {}  -- opened here, before the workers fork: they share its lock
local function calibrate(task)
  local p, seed = task.point, task.seed
  local store = stores[p.name]  -- none under --estimate: timed, nothing written
  local done = store ~= nil
  for _, w in ipairs(p.windows) do done = done and store:has(run_name(p, seed, w)) end
  local out = {}
  if not done then
    local sys <close> = bagnold.system{N = p.N, phi = p.phi, Q = p.Q, rate = p.ladder[1][1],
                                       seed = 1000 * seed + 7, dt = p.dt}
    for _, rung in ipairs(p.ladder) do
      sys.rate = rung[1]
      sys:run{strain = rung[2]}
    end
    for _, w in ipairs(p.windows) do
      local name = run_name(p, seed, w)
      sys:measure{strain = w, every = w / 500, discard = 0, store = store,
                  name = store and name, info = store and {run = seed, window = w}}
    end
  end
  if bagnold.estimating then return out end  -- timed, nothing written
  for _, w in ipairs(p.windows) do
    local r = store:read(run_name(p, seed, w))
    out[w] = {}
    for _, q in ipairs(quantities) do out[w][q] = {r[q], r.err[q], r.steady} end
  end
  return out
end

local tasks = {}
if not bagnold.estimating then bagnold.make_dir(a.out) end
for _, p in ipairs(chosen) do
  if not bagnold.estimating then
    stores[p.name] = bagnold.open(a.out .. "/" .. p.name, "append", {compact = true})
  end
  for seed = 1, a.seeds do tasks[#tasks + 1] = {point = p, seed = seed} end
end
local results = bagnold.parallel.map(tasks, calibrate)
if bagnold.estimating then return end

local chi2_99 = require("bagnold.points").chi2_99  -- the 99% interval of chi^2(k)/k

-- The report: per point, window and quantity, the z-scores' variance over
-- the runs that are steady with a known error (an error is a claim about
-- a steady window only: a run still relaxing is flagged, and its mean
-- moves by more than its error says), and how many those are.
local lines = {"| point | window (strain) | quantity | steady runs with an error | var(z) | 99% interval | verdict |",
               "|---|---|---|---|---|---|---|"}
local failures = 0
for _, p in ipairs(chosen) do
  for _, w in ipairs(p.windows) do
    for _, q in ipairs(quantities) do
      local xs, es, runs = {}, {}, 0
      for i, t in ipairs(tasks) do
        if t.point == p then
          local v = results[i][w][q]
          runs = runs + 1
          if v[3] then xs[#xs + 1], es[#es + 1] = v[1], v[2] end
        end
      end
      local mean = 0
      for _, x in ipairs(xs) do mean = mean + x / #xs end
      local z = {}
      for i, x in ipairs(xs) do
        if es[i] == es[i] and es[i] > 0 then z[#z + 1] = (x - mean) / es[i] end
      end
      local n, var = #z, 0 / 0
      if n >= 3 then
        local zm = 0
        for _, v in ipairs(z) do zm = zm + v / n end
        var = 0
        for _, v in ipairs(z) do var = var + (v - zm) ^ 2 / (n - 1) end
      end
      local lo, hi = chi2_99(n - 1)
      local verdict = n < 3 and "unknown: too few steady runs with an error"
                      or (var >= lo and var <= hi) and "calibrated"
                      or var > hi and "too small" or "too large"
      if verdict ~= "calibrated" and w >= 1 then failures = failures + 1 end
      lines[#lines + 1] = string.format("| %s | %g | %s | %d of %d (%d steady) | %s | %s | %s |",
                                        p.name, w, q, n, runs, #xs,
                                        n >= 3 and string.format("%.2f", var) or "—",
                                        n >= 3 and string.format("%.2f–%.2f", lo, hi) or "—",
                                        verdict)
    end
  end
end
local report = table.concat(lines, "\n")
print(report)
print(string.format("\n%d of the rows at windows of 1 strain or more are not calibrated", failures))

if a.doc ~= "" then  -- the table between the markers of the document
  local f = assert(io.open(a.doc))
  local text = f:read("a")
  f:close()
  local begin, finish = "<!-- calibration table: scripts/calibrate_errors.lua -->",
                        "<!-- end of the calibration table -->"
  local i, j = text:find(begin, 1, true), text:find(finish, 1, true)
  if not (i and j) then error("calibrate_errors: " .. a.doc .. " has no markers for the table", 0) end
  text = text:sub(1, i + #begin) .. "\n" .. report .. "\n\n" .. text:sub(j)
  bagnold.write_file(a.doc:match("^(.*)/[^/]*$") or ".", a.doc:match("[^/]*$"), text)
end
for _, s in pairs(stores) do s:close() end
os.exit(a.point == "test" and failures > 0 and 1 or 0)
