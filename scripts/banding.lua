-- banding.lua — does a sheared state form density bands, and does its flow
-- leave the imposed linear profile? Near phi = 0.60 the reference warns
-- that it may, and the kinetic part, measured against the linear profile
-- v = rate y x_hat, then varies from seed to seed.
--
--   bagnold run scripts/banding.lua [data=data/paper] [phi=0.6] [Q=1] [strain=1] [bins=8]
--
-- For each run of (phi, Q) at the slowest rate in the results directory,
-- continues its final state (states/) for `strain`, and every 0.01 strain
-- bins the disks by height into `bins` layers: the area fraction of each
-- layer, and the mean x velocity of each layer against rate * y. Prints,
-- per run, the density contrast (max - min) / mean of the layers' time-
-- averaged area fractions, and the rms deviation of the layers' mean
-- velocity from the linear profile, over rate L / 2 (the profile's
-- amplitude), beside B_p^kin of the run: banding shows as a contrast and a
-- deviation well above those of a uniform flow, and as B_p^kin spread
-- among the runs. (Layers of a uniform flow differ by sampling noise only:
-- compare with a dense phi, where no bands form.)
local bagnold = require "bagnold"
local analysis = require "bagnold.analysis"
local a = bagnold.args{data = "data/paper", phi = 0.6, Q = 1, strain = 1, bins = 8}

local store = bagnold.open(a.data)
local chosen = {}
for _, r in ipairs(store:runs()) do
  if not r.tag and r.phi == a.phi and r.Q == a.Q then chosen[#chosen + 1] = r end
end
if #chosen == 0 then error(string.format("banding: no runs at phi %g, Q %g in %s", a.phi, a.Q,
                                         a.data), 0) end
local slowest = math.huge
for _, r in ipairs(chosen) do slowest = math.min(slowest, r.rate) end

io.write(string.format("phi %g, Q %g, rate %g, %g strain in %d layers\n", a.phi, a.Q, slowest,
                       a.strain, a.bins))
io.write(string.format("%-6s %-12s %-14s %-14s\n", "run", "Bp_kin", "contrast", "v deviation"))
for _, r in ipairs(chosen) do
  if r.rate == slowest then
    local sys <close> = require("bagnold.estimate").state(store, r)
    local contrast, deviation = analysis.layers(sys, a.strain, a.bins)
    io.write(string.format("%-6d %-12.5g %-14.4f %-14.4f\n", r.run, r.Bp_kin, contrast,
                           deviation))
  end
end
