-- pressure.lua — ns per particle-step at constant volume and at constant pressure
-- (the barostat, core/engine/barostat.h), the two systems stepped in turn, medians of
-- 5: `bagnold run bench/pressure.lua` by hand, with nothing else running.
local N, steps = 4096, 20000
local function make(P)
  local s = bagnold.system{N = N, phi = 0.8, Q = 1, rate = 1e-3, seed = 2}
  s:run{strain = 1}
  if P then s.P = P end
  s:run{strain = 1}
  return s
end
local cv = make(nil)
local cp = make(cv:measure{strain = 0.5}.p)
local t = {cv = {}, cp = {}}
for r = 1, 5 do
  for _, k in ipairs{"cv", "cp"} do
    local s = k == "cv" and cv or cp
    local c = os.clock()
    s:run{steps = steps}
    t[k][r] = (os.clock() - c) / (N * steps) * 1e9
  end
end
for _, k in ipairs{"cv", "cp"} do table.sort(t[k]) end
print(string.format("N %d: constant volume %.2f ns/particle-step, constant pressure %.2f (median of 5), ratio %.3f", N, t.cv[3], t.cp[3], t.cp[3] / t.cv[3]))
