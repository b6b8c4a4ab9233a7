-- bench/cohesion.lua — bagnold's side of bench/cohesion_compare.sh: the
-- cohesive state point of bench/cohesion_lammps.in (N = 512, phi 0.80,
-- Q = 1, rate 0.01, dt 0.02, alpha 5/2, cohesion Fc), warm = strain before
-- sampling, strain = strain sampled (every 0.01, as LAMMPS's 50 steps).
-- Prints p, sigma and Z with their errors, as bench/lammps_blocks.py does.
local a = bagnold.args{seed = 7, warm = 10, strain = 100, Fc = 0.002}
local sys <close> = bagnold.system{N = 512, phi = 0.80, Q = 1, rate = 0.01, dt = 0.02,
                                   alpha = 2.5, seed = a.seed, cohesion = a.Fc}
sys:run{strain = a.warm}
local m = sys:measure{strain = a.strain, every = 0.01, discard = 0}
print(string.format("bagnold  p = %.5e +- %.1e  sigma = %.5e +- %.1e  Z = %.4f +- %.4f  "
                    .. "(mu = sigma/p = %.4f +- %.4f)", m.p, m.err.p, m.sigma, m.err.sigma,
                    m.Z, m.err.Z, m.mu, m.err.mu))
