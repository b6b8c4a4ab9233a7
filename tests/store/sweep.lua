-- sweep.lua — the sweep the kill-and-resume test runs: 2 Q x 2 runs, a
-- ladder of 2 rates, checkpoints at every sample. Prints the combined
-- points in hexadecimal, so that any difference in any bit shows.
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", strain = 1}
local r = protocol.sweep{N = 256, phi = 0.80, Q = {1, 10}, rates = {1e-3, 3e-4}, runs = 2,
                         strain = a.strain, measure = {every = 0.01},
                         out = a.out ~= "" and a.out or nil,
                         checkpoint = a.out ~= "" and {wall = 0} or nil}
for _, p in ipairs(r.points) do
  io.write(string.format("%g %g %d", p.Q, p.rate, p.runs))
  for _, q in ipairs{"Bp", "Bs", "mu", "Z", "tau_dur", "nu_coll", "Bp_kin"} do
    io.write(string.format(" %a %a", p[q], p.err[q]))
  end
  io.write("\n")
end
