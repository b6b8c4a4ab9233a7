-- dump.lua — the run the streamed-trajectory test kills and resumes: one
-- run with a frame every 0.5 strain, checkpoints every `cstrain` strain
-- (and on a stop signal).
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", strain = 20, cstrain = 1000}
protocol.sweep{N = 256, phi = 0.8, Q = 10, rates = {1e-3}, strain = a.strain, out = a.out,
               measure = {every = 0.01, dump = {every = 0.5}},
               checkpoint = {wall = 1000, strain = a.cstrain}}
