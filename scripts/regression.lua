-- regression.lua — does bagnold still reproduce its committed campaign?
--
--   bagnold run -j 2 scripts/regression.lua [data=data/paper] [runs=3] [perturb=none|kd2]
--
-- 1. The exact two-body results: e(Q) of the reference (Q < Q_d = 0.5642
--    gives e = 0; e(2) = 0.3970, e(10) = 0.8373, e(500) = 0.9965), the
--    small-big contact duration 3.84 tau_e at large Q, and the simulated
--    head-on collision against the exact damped oscillator.
-- 2. A handful of the campaign's points recomputed: the campaign's first
--    rung (a random start sheared 4 strain at rate 1e-3, the first half
--    discarded) with fresh seeds, `runs` chains per point, against the
--    committed value: z = (new - committed) / sqrt(err_new^2 + err_old^2)
--    for B_p, B_sigma and <Z>. Both sides are independent estimates of
--    the same mean, so z is about standard normal. Testing 36 z at once,
--    the bar is |z| < 4: a single z passes it with probability 1 - 6e-5
--    if normal, so all 36 pass with 99.8% (Bonferroni); the error bars of
--    three chains from random starts are themselves uncertain, which
--    widens z's tails (measured: 2 of the 36 beyond 3, where a normal z
--    puts 0.1), and 4 rather than the bare 3.6 of alpha = 1% allows for
--    it. The runs are deterministic (fixed seeds), so the suite gives the
--    same z every time on the same build: it cannot flicker.
--    A failing point prints itself, both values and z, and the script
--    exits 1.
-- perturb=kd2 doubles the dashpot (k_d = 1/Q, so the runs use Q/2): the
-- physics is then wrong, and this script must fail (tests/regression).
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local a = bagnold.args{data = "data/paper", runs = 3, perturb = "none", seed = 77}
if a.perturb ~= "none" and a.perturb ~= "kd2" then
  error("regression: perturb must be 'none' or 'kd2', got '" .. a.perturb .. "'", 0)
end
local failures = 0
local function report(ok, line)
  io.write(ok and "ok    " or "FAIL  ", line, "\n")
  if not ok then failures = failures + 1 end
end

-- 1. exact values
local exact = {{0.5, 0}, {0.564, 0}, {2, 0.3970}, {10, 0.8373}, {500, 0.9965}}
for _, c in ipairs(exact) do
  local e = bagnold.collide{pair = "ss", Q = c[1]}.e_exact
  report(math.abs(e - c[2]) < 5e-5, string.format("e(Q = %g) = %.4f, the reference's %.4f",
                                                  c[1], e, c[2]))
end
local sb = bagnold.collide{pair = "sb", Q = 500}
report(math.abs(sb.duration_exact - 3.84) < 0.005,
       string.format("small-big contact duration at Q = 500: %.4f, the reference's 3.84",
                     sb.duration_exact))
for _, Q in ipairs{2, 10, 500} do
  local c = bagnold.collide{pair = "sb", Q = Q, dt = math.min(1e-3, 0.2 * Q)}
  report(math.abs(c.e - c.e_exact) < 2e-3 and math.abs(c.duration - c.duration_exact) < 2e-3,
         string.format("simulated head-on collision at Q = %g: e %.5f (exact %.5f), "
                       .. "duration %.4f (exact %.4f)", Q, c.e, c.e_exact, c.duration,
                       c.duration_exact))
end

-- 2. committed points, recomputed
local rate = 1e-3
local phis, Qs = {0.60, 0.78, 0.83}, {0.1, 1, 10, 50}
local store = bagnold.open(a.data)
local committed = {}
for _, p in ipairs(protocol.points(store:runs())) do
  if not p.tag and p.rate == rate then committed[string.format("%g|%g", p.phi, p.Q)] = p end
end
local chains = {}
for _, phi in ipairs(phis) do
  for _, Q in ipairs(Qs) do
    local old = committed[string.format("%g|%g", phi, Q)]
    if not old then
      error(string.format("regression: %s holds no point phi = %g, Q = %g at rate %g",
                          a.data, phi, Q, rate), 0)
    end
    for run = 1, a.runs do
      chains[#chains + 1] = {phi = phi, Q = Q, run = run, old = old, index = #chains + 1}
    end
  end
end
local kd = a.perturb == "kd2" and 2 or 1
local results = bagnold.parallel.map(chains, function(c)
  -- fresh seeds (the campaign's are below 2^20 * 200); with kd2, the
  -- paper's step for the doubled dashpot (the old one blows up at Q = 0.05)
  local sys <close> = bagnold.system{N = c.old.N, phi = c.phi, Q = c.Q / kd, rate = rate,
                                     seed = a.seed * 1048576 + c.index}
  return sys:measure{strain = 4}
end)
if bagnold.estimating then return end  -- counted, not computed: nothing to compare
local k = 0
for _, phi in ipairs(phis) do
  for _, Q in ipairs(Qs) do
    local group = {}
    for _ = 1, a.runs do
      k = k + 1
      group[#group + 1] = {phi = phi, Q = Q, rate = rate, measurement = results[k]}
    end
    local new = protocol.points(group)[1]
    local old = committed[string.format("%g|%g", phi, Q)]
    for _, q in ipairs{"Bp", "Bs", "Z"} do
      local z = (new[q] - old[q]) / math.sqrt(new.err[q] ^ 2 + old.err[q] ^ 2)
      report(math.abs(z) < 4, string.format("phi %-4g Q %-4g %-2s now %.5g ± %.2g, committed "
                                            .. "%.5g ± %.2g, z = %+.2f", phi, Q, q, new[q],
                                            new.err[q], old[q], old.err[q], z))
    end
  end
end
io.write(string.format("%d passed, %d failed\n", #exact + 4 + #phis * #Qs * 3 - failures,
                       failures))
if failures > 0 then os.exit(1) end
