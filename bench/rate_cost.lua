-- rate_cost.lua — what a particle-step costs at a slow rung's own rate,
-- against the calibration of --estimate.
--
--   bagnold run bench/rate_cost.lua phi=0.835 Q=1 rate=1e-5
--
-- --estimate times every (N, phi, Q) at rate 1e-4 (bagnold.estimate's
-- calibrate), where the disks move farther per step than at 1e-5 or 1e-6
-- and the neighbour list is rebuilt more often; so at the slow rungs it
-- overestimates. This times a particle-step at the rate asked for
-- (estimate.at_rate: a chain sheared down to it under dt = "accurate", then
-- 1e5 steps of measuring) and prints both costs per particle-step and
-- their ratio (CPU time, os.clock): divide a slow rung's estimate by it.
local estimate = require "bagnold.estimate"
local a = bagnold.args{phi = 0.835, Q = 1, rate = 1e-5, steps = 100000}
local real, dt = estimate.at_rate{phi = a.phi, Q = a.Q, rate = a.rate, steps = a.steps}
local calibrated = estimate.calibrate(1024, a.phi, a.Q, dt)
print(string.format("phi %g Q %g rate %g dt %.4g: %.3g ns a particle-step, calibrated %.3g "
                    .. "(the estimate's /%.2f)", a.phi, a.Q, a.rate, dt, real * 1e9,
                    calibrated * 1e9, calibrated / real))
