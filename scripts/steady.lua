-- steady.lua — was a finished run in its steady state? Continues the run's
-- final state (states/) at its own rate for `windows` windows of `strain`
-- each, and prints B_p, B_sigma, <Z> and T_g per window beside the run's
-- committed values. A steady run's windows agree with it within errors; a
-- run still relaxing drifts from window to window.
--
--   bagnold run -j 2 scripts/steady.lua [data=data/paper] phi=0.6 Q=500 [rate=1e-4]
--                                       [runs=1,2,3] [strain=2] [windows=2]
local bagnold = require "bagnold"
local a = bagnold.args{data = "data/paper", phi = 0.6, Q = 500, rate = 1e-4, runs = "1",
                       strain = 2, windows = 2}

local store = bagnold.open(a.data)
local wanted = {}
for r in a.runs:gmatch("[^,]+") do wanted[tonumber(r)] = true end
local tasks = {}
for _, r in ipairs(store:runs()) do
  if not r.tag and r.phi == a.phi and r.Q == a.Q and r.rate == a.rate and wanted[r.run] then
    tasks[#tasks + 1] = r
  end
end
if #tasks == 0 then
  error(string.format("steady: no run at phi %g, Q %g, rate %g in %s", a.phi, a.Q, a.rate,
                      a.data), 0)
end
table.sort(tasks, function(x, y) return x.run < y.run end)
local windows = bagnold.parallel.map(tasks, function(r)
  local sys <close> = require("bagnold.estimate").state(store, r)
  local out = {}
  for w = 1, a.windows do
    local m = sys:measure{strain = a.strain, discard = 0}
    out[w] = {Bp = m.Bp, eBp = m.err.Bp, Bs = m.Bs, eBs = m.err.Bs, Z = m.Z, Tg = m.Tg}
  end
  return out
end)
io.write(string.format("phi %g, Q %g, rate %g: the committed run, then %d windows of %g strain "
                       .. "continuing it\n", a.phi, a.Q, a.rate, a.windows, a.strain))
for k, r in ipairs(tasks) do
  io.write(string.format("run %d  committed  B_p %.5g ± %.2g  B_s %.5g ± %.2g  Z %.4g  Tg %.4g\n",
                         r.run, r.Bp, r.err.Bp, r.Bs, r.err.Bs, r.Z, r.Tg))
  for w, x in ipairs(windows[k]) do
    io.write(string.format("run %d  window %d   B_p %.5g ± %.2g  B_s %.5g ± %.2g  Z %.4g  Tg %.4g\n",
                           r.run, w, x.Bp, x.eBp, x.Bs, x.eBs, x.Z, x.Tg))
  end
end
