-- oscillatory.lua — linear and non-linear viscoelasticity of the paper's
-- model (CD_n, inertial, Q = 1) under oscillatory shear gamma(t) = gamma0
-- sin(2 pi t / T): an amplitude sweep at phi = 0.80 (below phi_J = 0.8433),
-- 0.86 and 0.90 (above), gamma0 from 1e-4 to 1, each step seeded from the
-- last, its storage and loss moduli G', G'' and the odd harmonics' weight
-- (oscillate.h) in data/oscillatory, drawn by
--   bagnold plot data/oscillatory -o doc/beyond G_gamma0
--
--   bagnold run -j 2 scripts/oscillatory.lua [out=data/oscillatory] [overwrite=true]
-- (committed runs are rewritten only with overwrite=true; --resume keeps them)
--
-- N = 1024 at T = 1000 tau_e (omega = 6.3e-3, 10^4 steps a cycle), 8 cycles
-- a step of which the first 2 are left out, flow = "affine" (every disk
-- follows the drive, so that the unjammed fluid's bulk is sheared, not
-- only the layer the boundary reaches: oscillate.h): 39 steps of 8 10^4
-- steps, about a minute of CPU (56 s), 1 min 40 s of wall time with -j 2
-- on a shared two-core machine.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "data/oscillatory", overwrite = false}
local amplitudes = {1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1}
local result = protocol.amplitude_sweep{N = 1024, phi = {0.80, 0.86, 0.90}, Q = 1,
                                        amplitudes = amplitudes, period = 1000, cycles = 8,
                                        discard = 2, flow = "affine", relax = 4000, seed = 29,
                                        out = a.out, compact = true,
                                        overwrite = a.overwrite and not bagnold.resuming}
io.write(string.format("%-5s %-8s %-24s %-24s %s\n", "phi", "gamma0", "G'", "G''", "harmonics"))
for _, r in ipairs(result.runs) do
  local m = r.measurement
  io.write(string.format("%-5g %-8g %-24s %-24s %.3g ± %.2g\n", r.phi, r.amplitude,
                         string.format("%.5g ± %.2g", m.G_storage, m.err.G_storage),
                         string.format("%.5g ± %.2g", m.G_loss, m.err.G_loss),
                         m.harmonics, m.err.harmonics))
end
