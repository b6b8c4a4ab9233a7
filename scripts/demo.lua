-- demo.lua — the main job: a Q sweep at one packing fraction.
--
-- N = 1024 bidisperse disks at phi = 0.80 sheared at rate 1e-3, for four
-- collision elasticities from strongly inelastic (Q = 0.5, e = 0) to
-- nearly elastic (Q = 50, e = 0.97); three independent runs per point,
-- each 6 strains with the first half discarded as transient. Prints the
-- total Bagnold coefficients, the macroscopic friction and the kinetic
-- fraction, with error bars. Every run is written, as it ends, to the
-- HDF5 results directory `out` (each demo run recomputes its own runs
-- there and leaves any others alone): read it back
-- with bagnold.open(out):runs(), or with h5py / h5dump.
--
--   bagnold run scripts/demo.lua [N=1024] [phi=0.80] [rate=1e-3] [strain=6] [runs=3]
--                                [out=demo-results]
local bagnold = require "bagnold"
local protocol = require "bagnold.protocol"

local a = bagnold.args{N = 1024, phi = 0.80, rate = 1e-3, strain = 6, runs = 3,
                       out = "demo-results"}
local Qs = {0.5, 2, 10, 50}

io.write(string.format("bagnold %s demo: N = %d, phi = %.2f, rate = %g, %d runs of %g strain\n\n",
                       bagnold.version, a.N, a.phi, a.rate, a.runs, a.strain))
local result = protocol.sweep{N = a.N, phi = a.phi, Q = Qs, rates = {a.rate}, runs = a.runs,
                              strain = a.strain, seed = 1, out = a.out, overwrite = true}

io.write(string.format("%6s %6s %18s %18s %16s %9s %6s\n", "Q", "e_ss", "B_p", "B_sigma", "mu",
                       "Bp_kin/Bp", "Z"))
for _, pt in ipairs(result.points) do
  local e = bagnold.collide{pair = "ss", Q = pt.Q}.e_exact
  io.write(string.format("%6g %6.3f %10.4g ± %-6.2g %10.4g ± %-6.2g %8.4f ± %-6.2g %9.4f %6.3f\n",
                         pt.Q, e, pt.Bp, pt.err.Bp, pt.Bs, pt.err.Bs, pt.mu, pt.err.mu,
                         pt.Bp_kin / pt.Bp, pt.Z))
end

io.write(string.format("\n%d runs written to %s/runs/ (HDF5; each with its final state as an H5MD snapshot)\n",
                       #result.runs, a.out))
