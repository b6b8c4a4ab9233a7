-- chains.lua — the parallel benchmark's sweep: 8 equal chains (N = 1024,
-- phi = 0.80, Q = 1, rate 1e-3, `strain` each), nothing written.
local protocol = require "bagnold.protocol"
local a = bagnold.args{strain = 10}
local r = protocol.sweep{N = 1024, phi = 0.80, Q = 1, rates = {1e-3}, runs = 8, strain = a.strain}
print(string.format("%a", r.points[1].Bp))
