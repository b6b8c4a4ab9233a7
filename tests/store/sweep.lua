-- sweep.lua — the sweep the kill-and-resume tests run: 2 Q x 2 runs, a
-- ladder of 2 rates, checkpoints at every sample (wall = 0; wall = 1000:
-- only when a signal stops it); runs = 1 rungs = 1 makes it two runs.
-- poly=1: a 20% flat polydispersity (its drawn radii in every checkpoint).
-- adaptive=1: each rung measured to a target out of reach, in chunks of
-- `strain` up to three of them, with the automatic discard (kills then
-- land mid-way through the chunks). friction=MU: with Cundall-Strack
-- friction, whose springs and spins must resume bit for bit. Prints the combined points in
-- hexadecimal, so that any difference in any bit shows.
local protocol = require "bagnold.protocol"
local a = bagnold.args{out = "", strain = 1, runs = 2, rungs = 2, wall = 0, adaptive = 0, poly = 0,
                       friction = 0}
local measure = {every = 0.01}
if a.adaptive == 1 then
  measure = {every = 0.01, discard = "auto", target = {Bp = 1e-4}, max_strain = 3 * a.strain}
end
local r = protocol.sweep{N = 256, phi = 0.80, Q = {1, 10}, rates = table.move({1e-3, 3e-4},
                                                                                1, a.rungs, 1, {}),
                         runs = a.runs, strain = a.strain, measure = measure,
                         polydispersity = a.poly == 1 and {dist = "flat", width = 0.2} or nil,
                         out = a.out ~= "" and a.out or nil,
                         checkpoint = a.out ~= "" and {wall = a.wall} or nil,
                         friction = a.friction > 0 and {mu = a.friction} or nil}
for _, p in ipairs(r.points) do
  io.write(string.format("%g %g %d", p.Q, p.rate, p.runs))
  for _, q in ipairs{"Bp", "Bs", "mu", "Z", "tau_dur", "nu_coll", "Bp_kin"} do
    io.write(string.format(" %a %a", p[q], p.err[q]))
  end
  io.write("\n")
end
