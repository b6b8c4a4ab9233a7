-- eta.lua — the one run that store.eta stops and resumes: N 256, phi 0.80,
-- Q 1, rate 1e-3, `strain` measured, checkpointed only when a signal stops it.
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", strain = 600}
protocol.sweep{N = 256, phi = 0.80, Q = {1}, rates = {1e-3}, runs = 1, strain = a.strain,
               measure = {every = 0.01}, out = a.out, checkpoint = {wall = 1000}}
