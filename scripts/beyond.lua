-- beyond.lua — the models beyond the paper, in two small sweeps, for the
-- figures of the README's "Beyond the paper" (doc/beyond/):
--   laws: the four models (CD_n, the paper's; CD_t; RD_0; RD_0 overdamped)
--     at the same Q and rate over phi, in data/laws, drawn as
--     `bagnold plot data/laws -o doc/beyond laws_Bp_phi laws_mu_phi`;
--   pressure: the paper's model at constant pressure, 6 pressures at one
--     rate (the inertial number I = rate / sqrt(P) from 0.018 to 0.18), in
--     data/pressure, drawn as `bagnold plot data/pressure -o doc/beyond
--     phi_I phiJ_I mu_I`, the constitutive figures of the paper's Sec. V
--     from pressure-controlled data.
--
--   bagnold run -j 2 scripts/beyond.lua [laws=data/laws] [pressure=data/pressure]
--   bagnold run -j 2 scripts/beyond.lua overwrite=true    computes the committed runs anew
--
-- Committed data is rewritten only on request: without overwrite=true (or
-- --resume, which keeps what is there) a directory holding runs is refused.
--
-- Small on purpose (N = 1024, 2 runs, rate 1e-3): the trends in minutes.
-- Each run of the laws measures to 5% in B_p and B_sigma, from 6 strain
-- up to 30: 6 alone left half the windows too short for a calibrated
-- error (doc/ERRORS.md), their errors unknown.
-- CD_t and RD_0 damp the sliding that CD_n leaves free, and at this rate
-- their stress is viscous (p of order k_d rate, B_p = p / rate^2 large),
-- not Bagnold's. RD_0 and its overdamped limit agree within errors here
-- although Q = 1: the disks' mass time m/k_d is short beside 1/rate. At
-- the lowest pressure (I = 0.18) the flow is near where a sheared gas
-- takes over (barostat.h): its points relax slowest.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local a = bagnold.args{laws = "data/laws", pressure = "data/pressure", overwrite = false}
local fresh = a.overwrite and not bagnold.resuming

local models = {{}, {dissipation = "CDt"}, {dissipation = "RD0"},
                {dissipation = "RD0", dynamics = "overdamped"}}
local sweeps = {}
for k, m in ipairs(models) do
  sweeps[k] = {N = 1024, phi = {0.70, 0.74, 0.78, 0.80, 0.82}, Q = 1, rates = {1e-3},
               runs = 2, strain = 6, seed = 500, dissipation = m.dissipation,
               measure = {target = {Bp = 0.05, Bs = 0.05}, max_strain = 30},
               dynamics = m.dynamics}
end
local laws = protocol.campaign(sweeps, {out = a.laws, compact = true, overwrite = fresh})
io.write(string.format("%-16s %-6s %-20s %-20s\n", "model", "phi", "B_p", "mu"))
for _, p in ipairs(laws.points) do
  io.write(string.format("%-16s %-6g %-20s %-20s\n", p.model == "" and "CD_n" or p.model, p.phi,
                         string.format("%.4g ± %.2g", p.Bp, p.err.Bp),
                         string.format("%.4f ± %.2g", p.mu, p.err.mu)))
end

local cp = protocol.sweep{N = 1024, pressure = {3e-5, 6e-5, 1e-4, 3e-4, 1e-3, 3e-3}, phi = 0.8,
                          Q = {1, 10}, rates = {1e-3}, runs = 2, strain = 12, seed = 600,
                          out = a.pressure, compact = true, overwrite = fresh}
io.write(string.format("\n%-8s %-4s %-22s %-20s %-20s %-20s\n", "P", "Q", "p", "phi", "I", "mu"))
for _, p in ipairs(cp.points) do
  io.write(string.format("%-8g %-4g %-22s %-20s %-20s %-20s\n", p.pressure, p.Q,
                         string.format("%.4g ± %.2g", p.p, p.err.p),
                         string.format("%.4f ± %.2g", p.phi, p.err.phi),
                         string.format("%.4f ± %.2g", p.I, p.err.I),
                         string.format("%.4f ± %.2g", p.mu, p.err.mu)))
end
