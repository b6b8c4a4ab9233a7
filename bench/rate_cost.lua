-- rate_cost.lua — what a particle-step costs at a slow rung's own rate,
-- against the calibration of --estimate.
--
--   bagnold run bench/rate_cost.lua phi=0.835 Q=1 rate=1e-5
--
-- --estimate times every (N, phi, Q) at rate 1e-4 (bagnold.estimate's
-- calibrate), where the disks move farther per step than at 1e-5 or 1e-6
-- and the neighbour list is rebuilt more often; so at the slow rungs it
-- overestimates. This shears a chain down to the rate asked for (1e-3,
-- then 1e-4, then the rate, with dt = "accurate"), times 1e5 steps of
-- measuring there, and prints both costs per particle-step and their
-- ratio (CPU time, os.clock): divide a slow rung's estimate by it.
local estimate = require "bagnold.estimate"
local a = bagnold.args{phi = 0.835, Q = 1, rate = 1e-5, steps = 100000}
local sys <close> = bagnold.system{N = 1024, phi = a.phi, Q = a.Q, rate = 1e-3, seed = 3,
                                   dt = "accurate"}
sys:run{strain = 1}
sys.rate = 1e-4
sys:run{strain = 0.3}
sys.rate = a.rate
sys:run{steps = 20000}
local t0 = os.clock()
sys:measure{steps = a.steps, every = 1000}
local real = (os.clock() - t0) / (a.steps * sys.N)
local calibrated = estimate.calibrate(sys.N, a.phi, a.Q, sys.dt)
print(string.format("phi %g Q %g rate %g dt %.4g: %.3g ns a particle-step, calibrated %.3g "
                    .. "(the estimate's /%.2f)", a.phi, a.Q, a.rate, sys.dt, real * 1e9,
                    calibrated * 1e9, calibrated / real))
