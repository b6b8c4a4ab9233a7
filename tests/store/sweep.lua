-- sweep.lua — the sweep the kill-and-resume tests run: 2 Q x 2 runs, a
-- ladder of 2 rates, checkpoints at every sample (wall = 0; wall = 1000:
-- only when a signal stops it); runs = 1 rungs = 1 makes it two runs.
-- Prints the combined points in hexadecimal, so that any difference in
-- any bit shows.
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", strain = 1, runs = 2, rungs = 2, wall = 0}
local r = protocol.sweep{N = 256, phi = 0.80, Q = {1, 10}, rates = table.move({1e-3, 3e-4},
                                                                                1, a.rungs, 1, {}),
                         runs = a.runs, strain = a.strain, measure = {every = 0.01},
                         out = a.out ~= "" and a.out or nil,
                         checkpoint = a.out ~= "" and {wall = a.wall} or nil}
for _, p in ipairs(r.points) do
  io.write(string.format("%g %g %d", p.Q, p.rate, p.runs))
  for _, q in ipairs{"Bp", "Bs", "mu", "Z", "tau_dur", "nu_coll", "Bp_kin"} do
    io.write(string.format(" %a %a", p[q], p.err[q]))
  end
  io.write("\n")
end
