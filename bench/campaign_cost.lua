-- campaign_cost.lua — what a committed campaign cost, from its run files.
--
--   bagnold run bench/campaign_cost.lua [data=data/paper] [tag=paper-rates] [time=true]
--
-- Every finished run records the steps it took (plan_done), so the
-- particle-steps of each rung are exact. Its CPU time is not recorded
-- (several sessions, resumed from checkpoints, beside other work), so
-- time=true times a particle-step here, at each (phi, rate) of the
-- campaign (estimate.at_rate: a fresh chain sheared down to the rate under
-- the campaign's step rule, then 32 samples of measuring at the sampling
-- interval that point's runs used, 50000 steps at least), at the
-- smallest and the largest Q the campaign ran at that phi and rate (their
-- mean stands for every Q there). Run it with nothing else running; it prints each rung's
-- runs, particle-steps and CPU-hours, and the total.
local a = bagnold.args{data = "data/paper", tag = "paper-rates", time = false, steps = 50000}
local runs = {}
for _, r in ipairs(bagnold.open(a.data):runs()) do
  if (r.tag or "none") == a.tag and r.finished == 1 then runs[#runs + 1] = r end
end
if #runs == 0 then error("campaign_cost: no finished runs tagged " .. a.tag .. " in " .. a.data, 0) end

local function key(x) return string.format("%g", x) end
local rates, phis, Qs, seen = {}, {}, {}, {}
for _, r in ipairs(runs) do
  for list, v in pairs{[rates] = r.rate, [phis] = r.phi, [Qs] = r.Q} do
    seen[list] = seen[list] or {}
    if not seen[list][key(v)] then seen[list][key(v)] = true; list[#list + 1] = v end
  end
end
table.sort(rates, function(x, y) return x > y end)
table.sort(phis)
table.sort(Qs)

-- seconds per particle-step at (phi, rate), the mean over the smallest and
-- largest Q that the campaign ran there (a rung may not span the grid's Q:
-- part=grid's 1e-6 stops at Q 10); nil where it ran none
local estimate = require "bagnold.estimate"
local cost = {}
local function seconds(phi, rate)
  local lo, hi = math.huge, -math.huge
  for _, r in ipairs(runs) do
    if key(r.phi) == key(phi) and key(r.rate) == key(rate) then
      lo, hi = math.min(lo, r.Q), math.max(hi, r.Q)
    end
  end
  if lo > hi then return nil end
  local total = 0
  for _, Q in ipairs{lo, hi} do
    local every = 1000  -- as that point's runs sampled, and over 32 samples
    for _, r in ipairs(runs) do
      if key(r.phi) == key(phi) and key(r.Q) == key(Q) and key(r.rate) == key(rate) then
        every = r.plan_every
      end
    end
    total = total + estimate.at_rate{N = runs[1].N, phi = phi, Q = Q, rate = rate,
                                     dt = runs[1].dt_rule, steps = math.max(a.steps, 32 * every),
                                     every = every, seed = 11}
  end
  return total / 2
end
if a.time then
  for _, rate in ipairs(rates) do
    for _, phi in ipairs(phis) do
      local s = seconds(phi, rate)
      cost[key(phi) .. "@" .. key(rate)] = s
      if s then
        io.stderr:write(string.format("timed phi %g rate %g: %.3g ns a particle-step\n", phi, rate,
                                      s * 1e9))
      end
    end
  end
end

print(string.format("# %s, tag %s: %d finished runs%s", a.data, a.tag, #runs,
                    a.time and "; CPU-hours at the ns per particle-step timed here" or ""))
print(string.format("%-8s %6s %16s %12s %10s", "rate", "runs", "particle-steps", "ns/p-step", "CPU-hours"))
local all_steps, all_hours = 0, 0
for _, rate in ipairs(rates) do
  local n, steps, hours = 0, 0, 0
  for _, r in ipairs(runs) do
    if key(r.rate) == key(rate) then
      local ps = r.plan_done * r.N
      n, steps = n + 1, steps + ps
      if a.time then hours = hours + ps * cost[key(r.phi) .. "@" .. key(rate)] / 3600 end
    end
  end
  all_steps, all_hours = all_steps + steps, all_hours + hours
  print(string.format("%-8g %6d %16.4g %12s %10s", rate, n, steps,
                      a.time and string.format("%.3g", hours * 3600 / steps * 1e9) or "-",
                      a.time and string.format("%.2f", hours) or "-"))
end
print(string.format("%-8s %6d %16.4g %12s %10s", "all", #runs, all_steps, "",
                    a.time and string.format("%.2f", all_hours) or "-"))
