-- friction.lua — how grain friction moves jamming and mu(I): the paper's
-- model (CD_n, inertial, Q = 1, in its strongly inelastic region) with
-- Cundall–Strack friction of mu_s = 0 (the paper's), 0.1 and 1, swept over
-- phi at one rate, in data/friction, drawn by
--   bagnold plot data/friction -o doc/beyond friction_Bp_phi friction_mu_I
--
--   bagnold run -j 2 scripts/friction.lua [out=data/friction] [overwrite=true]
-- (committed runs are rewritten only with overwrite=true; --resume keeps them)
--
-- Twelve phi, 0.01 apart from 0.76 up, where the jamming points lie. Each
-- (mu_s, phi) is a ladder 1e-3 -> 1e-4 of 2 runs, 8 strain a rung
-- with the automatic discard. The apparent jamming point phi_J(mu_s)
-- (analysis.jamming): jammed where B_p at 1e-4 exceeds twice B_p at 1e-3
-- (a jammed packing's p hardly moves with the rate, so B_p = p / rate^2
-- grows 100x; in Bagnold's regime it does not move), so that phi_J lies
-- between the densest unjammed phi and the loosest jammed one; and
-- B_p = c (phi_J - phi)^(-beta) fitted with phi_J free over the densest
-- unjammed phi places it inside. A finite rate rounds the divergence, so
-- the fit's phi_J errs high. The literature puts phi_J near 0.843 for
-- mu_s = 0 and near 0.77-0.78 for mu_s >= 1 in 2D.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local analysis = require "bagnold.analysis"
local a = bagnold.args{out = "data/friction", overwrite = false}

local frictions = {0, 0.1, 1}
local phis = {0.70, 0.72, 0.74, 0.76, 0.77, 0.78, 0.79, 0.80, 0.81, 0.82, 0.83, 0.84}
local sweeps = {}
for k, mu in ipairs(frictions) do
  sweeps[k] = {N = 1024, phi = phis, Q = 1, rates = {1e-3, 1e-4}, runs = 2, strain = 8,
               seed = 700, measure = {every = 0.02, discard = "auto"},
               friction = mu > 0 and {mu = mu} or nil}
end
local result = protocol.campaign(sweeps, {out = a.out, compact = true,
                                          overwrite = a.overwrite and not bagnold.resuming})

local function model(mu) return mu > 0 and string.format("mu%g", mu) or nil end
io.write(string.format("%-5s %-5s %-22s %-22s %-18s %s\n", "mu_s", "phi", "B_p (1e-4)",
                       "B_p (1e-3)", "mu", "I"))
local found = {}
for k, mu in ipairs(frictions) do
  found[k] = analysis.jamming(result.points, {model = model(mu), slow = 1e-4, fast = 1e-3})
  for _, p in ipairs(analysis.select(result.points, {rate = 1e-4, model = model(mu)}, "phi")) do
    local q = analysis.select(result.points, {rate = 1e-3, model = model(mu), phi = p.phi})[1]
    io.write(string.format("%-5g %-5g %-22s %-22s %-18s %.3g%s\n", mu, p.phi,
                           string.format("%.5g ± %.2g", p.Bp, p.err.Bp),
                           q and string.format("%.5g ± %.2g", q.Bp, q.err.Bp) or "-",
                           string.format("%.4f ± %.2g", p.mu, p.err.mu), p.I,
                           found[k].jammed[p.phi] and "  jammed" or ""))
  end
end

-- phi_J(mu_s): bracketed, and fitted over the densest unjammed phi
io.write("\napparent jamming point (jammed: B_p at 1e-4 above twice B_p at 1e-3; the fit\n"
         .. "B_p = c (phi_J - phi)^(-beta) at 1e-4 over the densest 4 unjammed phi, errors\n"
         .. "scaled by sqrt(chi2/dof)):\n")
for k, mu in ipairs(frictions) do
  local j = found[k]
  local bracket = not j.below and (j.above and string.format("below %g", j.above) or "no points")
                  or j.above and string.format("between %g and %g", j.below, j.above)
                  or string.format("above %g", j.below)
  local fit = j.fit and string.format("phi_J = %.4f ± %.4f, beta = %.2f ± %.2f (phi %g to %g, "
                                      .. "chi2/dof %.2g)", j.fit.p.phiJ, j.fit.err.phiJ,
                                      j.fit.p.beta, j.fit.err.beta, j.fit.lo, j.fit.hi,
                                      j.fit.chi2_dof)
              or "no fit: " .. j.why
  io.write(string.format("mu_s = %-4g %s; %s\n", mu, bracket, fit))
end
