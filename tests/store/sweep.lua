-- sweep.lua — the sweep the kill-and-resume test runs: 2 Q x 2 runs, a
-- ladder of 2 rates, checkpoints at every sample. Prints the combined
-- points in hexadecimal, so that any difference in any bit shows.
-- adaptive=1: each rung measured to a target out of reach, in chunks of
-- `strain` up to three of them, with the automatic discard (kills then
-- land mid-way through the chunks).
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", strain = 1, adaptive = 0}
local measure = {every = 0.01}
if a.adaptive == 1 then
  measure = {every = 0.01, discard = "auto", target = {Bp = 1e-4}, max_strain = 3 * a.strain}
end
local r = protocol.sweep{N = 256, phi = 0.80, Q = {1, 10}, rates = {1e-3, 3e-4}, runs = 2,
                         strain = a.strain, measure = measure,
                         out = a.out ~= "" and a.out or nil,
                         checkpoint = a.out ~= "" and {wall = 0} or nil}
for _, p in ipairs(r.points) do
  io.write(string.format("%g %g %d", p.Q, p.rate, p.runs))
  for _, q in ipairs{"Bp", "Bs", "mu", "Z", "tau_dur", "nu_coll", "Bp_kin"} do
    io.write(string.format(" %a %a", p[q], p.err[q]))
  end
  io.write("\n")
end
