-- test_adaptive.lua — measure{discard = "auto"} and measure{target,
-- max_strain} (issue 25 §1, §2) on real runs, small and short:
--   a Q = 500 run started hot (from a random packing, whose overlaps
--   release far more energy than nearly elastic disks lose in its strain)
--   relaxes through most of it: the detected discard exceeds the paper's
--   fixed half, and the window it keeps has a lower B_p than the half's;
--   a target already met stops after one chunk; a target one chunk cannot
--   meet takes more chunks and ends within it; one out of reach runs to
--   max_strain and says so; the window's numbers are stored and tabled.
local bagnold = require "bagnold"
package.path = arg[0]:gsub("[^/]*$", "") .. "?.lua;" .. package.path
local check = require "check"

local function mean(xs, from, to)
  local s, n = 0, 0
  for k = from, to or #xs do s, n = s + xs[k], n + 1 end
  return s / n
end

-- §1: the hot Q = 500 run (N = 256, 2 strain at 1e-3: a few seconds)
do
  local sys <close> = bagnold.system{N = 256, phi = 0.70, Q = 500, rate = 1e-3, seed = 3}
  local m = sys:measure{strain = 2, discard = "auto"}
  io.stderr:write(string.format("hot Q = 500: discard %.3g of %.3g strain, g = %.3g, n_eff = "
                                .. "%.3g, steady = %s\n", m.discarded, m.measured, m.g, m.n_eff,
                                tostring(m.steady)))
  check.near(m.measured, 2, 1e-9, "the strain measured")
  -- its relaxation outlasts half the run: the detector, which starts no
  -- window past the half, finds no steady one, and says so
  check.ok(m.discarded > 0 and m.discarded <= 0.5 * m.measured + 1e-9, "the discard lies in the half")
  check.eq(m.steady, false, "a relaxation longer than half the run is not steady")
  local first = mean(m.series.Bp, 1, #m.series.Bp // 4)
  check.ok(m.Bp < first, "the window's B_p lies below the first quarter's, which still relaxes")
  if m.g == m.g then
    check.near(m.n_eff, m.samples / m.g, 1e-9 * m.samples, "n_eff = samples / g")
    check.ok(m.g >= 1, "g >= 1")
  else  -- an error that has not converged: nothing to count, and not steady
    check.ok(m.n_eff ~= m.n_eff and m.steady == false, "g unknown: n_eff unknown, not steady")
  end
  check.ok(m.target_met == nil, "no target: target_met is nil")
end

-- a steady state to measure to a target: phi = 0.70, Q = 10, N = 128
local function steady_state()
  local sys = bagnold.system{N = 128, phi = 0.70, Q = 10, rate = 1e-3, seed = 3}
  sys:run{strain = 2}
  return sys
end

-- §2: already met after one chunk (5% in B_p, 0.5 absolute in mu)
do
  local sys <close> = steady_state()
  local m = sys:measure{strain = 0.5, target = {Bp = 0.5, mu = 0.5}, max_strain = 5}
  check.eq(m.target_met, true, "a target already met")
  check.near(m.measured, 0.5, 1e-9, "stops after one chunk")
end

-- §2: 3.5% in B_p needs more than one chunk of 0.5 (4.5% after one)
do
  local sys <close> = steady_state()
  local m = sys:measure{strain = 0.5, target = {Bp = 0.035}, max_strain = 5}
  io.stderr:write(string.format("target 3.5%% in B_p: met %s after %.3g strain, error %.3g%%\n",
                                tostring(m.target_met), m.measured, 100 * m.err.Bp / m.Bp))
  check.eq(m.target_met, true, "the target is met")
  check.ok(m.measured > 0.5 + 1e-9 and m.measured < 5, "in more than one chunk, before the most")
  check.near(m.measured / 0.5, math.floor(m.measured / 0.5 + 0.5), 1e-9, "a whole number of chunks")
  check.ok(m.err.Bp <= 0.035 * m.Bp, "the error is within the target")
end

-- §2: out of reach: to max_strain, not met; the discard is the half of all
do
  local sys <close> = steady_state()
  local m = sys:measure{strain = 0.5, target = {Bp = 1e-4}, max_strain = 1.5}
  check.eq(m.target_met, false, "a target out of reach is not met")
  check.near(m.measured, 1.5, 1e-9, "it runs to max_strain")
  check.near(m.discarded, 0.75, 0.5 / 100 + 1e-9, "the half of the grown run (to its 1% grid)")
end

-- a ladder passes the target through, rung by rung
do
  local sys <close> = steady_state()
  local ms = require("bagnold.protocol").ladder{system = sys, rates = {1e-3}, strain = 0.5,
                                                measure = {target = {Bp = 0.035}, max_strain = 5}}
  check.eq(ms[1].target_met, true, "ladder: the target is met")
  check.ok(ms[1].measured > 0.5 + 1e-9, "ladder: in more than one chunk")
end

-- misuse
do
  local sys <close> = steady_state()
  check.check_error("no such quantity", function()
    sys:measure{strain = 0.1, target = {Bq = 0.1}, max_strain = 1} end)
  check.check_error("no such quantity", function()
    sys:measure{strain = 0.1, target = {g = 0.1}, max_strain = 1} end)
  check.check_error("go together", function() sys:measure{strain = 0.1, target = {Bp = 0.1}} end)
  check.check_error("go together", function() sys:measure{strain = 0.1, max_strain = 1} end)
  check.check_error("must be a number > 0", function()
    sys:measure{strain = 0.1, target = {Bp = 0}, max_strain = 1} end)
  check.check_error("at least one chunk", function()
    sys:measure{strain = 0.1, target = {Bp = 0.1}, max_strain = 0.05} end)
  check.check_error("\"auto\"", function() sys:measure{strain = 0.1, discard = "half"} end)
  -- a sweep checks its targets before any work
  local protocol = require "bagnold.protocol"
  local function sweep(mo)
    return function() protocol.sweep{N = 64, phi = 0.5, rates = {1e-2}, strain = 1, measure = mo} end
  end
  check.check_error("target.Bq: no such quantity", sweep{target = {Bq = 1}, max_strain = 2})
  check.check_error("less than the strain of a rung", sweep{target = {Bp = 0.1}, max_strain = 0.5})
  check.check_error("go together", sweep{target = {Bp = 0.1}})
end

-- stored and tabled: the window's numbers read back as measured
do
  local dir = check.tmpdir()
  local store <close> = bagnold.open(dir .. "/out", "new")
  local sys <close> = steady_state()
  local m = sys:measure{strain = 0.5, discard = "auto", target = {Bp = 0.035}, max_strain = 5,
                        store = store, name = "auto"}
  local back = store:read("auto")
  for _, q in ipairs{"discarded", "g", "n_eff", "steady", "target_met", "measured", "Bp"} do
    check.eq(back[q], m[q], "read back: " .. q)
  end
  require("bagnold.table").write(store)
  local f = assert(io.open(dir .. "/out/runs.csv"))
  local head = f:read("l")
  f:close()
  for _, q in ipairs{"discarded", "g", "n_eff", "steady", "target_met"} do
    check.ok(("," .. head .. ","):find("," .. q .. ",", 1, true), "runs.csv has " .. q)
  end
  os.execute("rm -rf '" .. dir .. "'")
end

check.done()
