-- make_results.lua — a small results directory for the plotting test: 4
-- packing fractions, 6 Q, 2 strain rates, N = 128 (seconds, not physics), and
-- the same phi in RD_0 at one Q and rate, and with friction at one Q.
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "results", strain = 1}
protocol.sweep{N = 128, phi = {0.76, 0.78, 0.80, 0.82}, Q = {0.5, 1, 2, 5, 10, 30},
               rates = {1e-2, 3e-3}, runs = 2, strain = a.strain, out = a.out, overwrite = true,
               measure = {every = 0.01}}
-- a second model beside the paper's, for the figures of the laws
protocol.sweep{N = 128, phi = {0.76, 0.78, 0.80, 0.82}, Q = 0.5, rates = {3e-3}, runs = 1,
               strain = a.strain, out = a.out, overwrite = true, dissipation = "RD0"}
-- a grain friction beside the paper's frictionless disks, for the figures
-- of friction (two rates: the jamming point's test)
protocol.sweep{N = 128, phi = {0.76, 0.78, 0.80, 0.82}, Q = 0.5, rates = {1e-2, 3e-3}, runs = 1,
               strain = a.strain, out = a.out, overwrite = true, friction = {mu = 1}}
