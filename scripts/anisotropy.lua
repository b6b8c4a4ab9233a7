-- anisotropy.lua — what sets the pressure anisotropy dp/p, and with it
-- (sigma_dev - sigma)/sigma, at small phi: run length, or the rate? By the
-- reference's own identity (its Appendix),
--   (sigma_dev - sigma)/sigma = sqrt[((dp/p)/mu)^2 + 1] - 1,
-- so the second follows from dp/p and mu. Fresh chains of the campaign's
-- protocol at (phi, Q) (ladder 1e-3 -> 4e-4 -> 1e-4, 4, 4 and 8 strain,
-- the first half of each rung discarded), then the 1e-4 rung continued for
-- another 8 strain, then a rung at 3e-5 (8 strain): each stage's dp/p, mu
-- and (sigma_dev - sigma)/sigma, per run; then 2 strain more at 3e-5 in 8
-- layers (bagnold.analysis.layers, as scripts/banding.lua): each run's
-- density contrast, to see whether a seed's anisotropy goes with its bands.
--
--   bagnold run -j 2 scripts/anisotropy.lua [phi=0.6] [Q=2] [runs=3] [N=1024]
local bagnold = require "bagnold"
local analysis = require "bagnold.analysis"
local a = bagnold.args{phi = 0.6, Q = 2, runs = 3, N = 1024}

local stages = {
  {label = "1e-4, as the campaign", rate = 1e-4, strain = 8, ladder = true},
  {label = "1e-4, 8 strain more", rate = 1e-4, strain = 8},
  {label = "3e-5", rate = 3e-5, strain = 8},
}
local tasks = {}
for run = 1, a.runs do tasks[run] = run end
local results = bagnold.parallel.map(tasks, function(run)
  local sys <close> = bagnold.system{N = a.N, phi = a.phi, Q = a.Q, rate = 1e-3, seed = 700 + run}
  sys:run{strain = 4}
  sys.rate = 4e-4
  sys:run{strain = 4}
  local out = {}
  for k, s in ipairs(stages) do
    sys.rate = s.rate
    local m = sys:measure{strain = s.strain, discard = s.ladder and 0.5 or 0}
    out[k] = {dp = m.dp / m.Bp, edp = m.err.dp / m.Bp, mu = m.mu, emu = m.err.mu,
              dev = (m.sigma_dev - m.Bs) / m.Bs, kin = m.Bp_kin / m.Bp}
  end
  out.contrast = analysis.layers(sys, 2, 8)
  return out
end)

io.write(string.format("phi %g, Q %g, N %d: dp/p, mu and (sigma_dev - sigma)/sigma by stage\n",
                       a.phi, a.Q, a.N))
for k, s in ipairs(stages) do
  for run, r in ipairs(results) do
    local x = r[k]
    local identity = math.sqrt((x.dp / x.mu) ^ 2 + 1) - 1
    io.write(string.format("%-22s run %d  dp/p %.3f ± %.3f  mu %.3f ± %.3f  (sdev-s)/s %.4f "
                           .. "(identity %.4f)  Bp_kin/Bp %.3f\n", s.label, run, x.dp, x.edp,
                           x.mu, x.emu, x.dev, identity, x.kin))
  end
end
for run, r in ipairs(results) do
  io.write(string.format("run %d: density contrast of 8 layers %.3f\n", run, r.contrast))
end
