-- plan.lua — the run test_resume_plan.sh stops and then resumes under
-- other settings: one run long enough to be stopped mid-way, checkpointed
-- when a signal stops it. discard= a fraction or "auto"; dt= "" (the
-- default) or "accurate"; target=1 measures to a target (max_strain 60).
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", discard = "0.5", dt = "", target = 0}
protocol.sweep{N = 1024, phi = 0.8, Q = 10, rates = {1e-3}, strain = 30, out = a.out,
               dt = a.dt ~= "" and a.dt or nil, checkpoint = {wall = 1000},
               measure = {every = 0.01, discard = tonumber(a.discard) or a.discard,
                          target = a.target == 1 and {Bp = 1e-6} or nil,
                          max_strain = a.target == 1 and 60 or nil}}
