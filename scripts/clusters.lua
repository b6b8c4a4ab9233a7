-- clusters.lua — are collisions binary or correlated, on either side of Q*?
-- The reference's closing question, asked of the contact clusters that
-- measure keeps (clusters.h): a small sweep over Q at phi = 0.78 and 0.83,
-- its results in data/clusters, drawn by `bagnold plot data/clusters`
-- (figure clusters_Q: the fraction of disks in clusters of three or more,
-- and the largest cluster, against Q).
--
--   bagnold run -j 2 scripts/clusters.lua [out=data/clusters] [overwrite=true]
-- (committed runs are rewritten only with overwrite=true; --resume keeps them)
--
-- Small on purpose (N = 1024, 2 runs, a ladder 1e-3 -> 4e-4, each rung
-- measuring to 5% in B_p and B_sigma from 3 strain up to 12, which gives
-- most windows a calibrated error, doc/ERRORS.md): a picture of the trend
-- in minutes, not the paper's precision.
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "data/clusters", overwrite = false}
local result = protocol.sweep{N = 1024, phi = {0.78, 0.83}, Q = {0.1, 0.5, 1, 2, 5, 10, 20, 50, 500},
                              rates = {1e-3, 4e-4}, runs = 2, strain = 3, seed = 400,
                              measure = {target = {Bp = 0.05, Bs = 0.05}, max_strain = 12},
                              out = a.out, compact = true,
                              overwrite = a.overwrite and not bagnold.resuming}
io.write(string.format("%-6s %-6s %-22s %-22s %-22s\n", "phi", "Q", "f3 (3 or more)",
                       "cl2 (pairs)", "S_max"))
for _, p in ipairs(result.points) do
  if p.rate == 4e-4 then
    io.write(string.format("%-6g %-6g %-22s %-22s %-22s\n", p.phi, p.Q,
                           string.format("%.4f ± %.2g", p.f3, p.err.f3),
                           string.format("%.4f ± %.2g", p.cl2, p.err.cl2),
                           string.format("%.1f ± %.2g", p.S_max, p.err.S_max)))
  end
end
