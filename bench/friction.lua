-- bench/friction.lua — bagnold's side of bench/friction_compare.sh: the
-- frictional state point of bench/friction_lammps.in (N = 512, phi 0.70,
-- Q = 1, rate 0.01, dt 0.02, mu 0.5, kt 1/3; rolling = mu_r, its
-- stiffness 1/3; mindlin = 1: Hertz, alpha 5/2, and Mindlin's spring),
-- warm = strain before sampling, strain = strain sampled (every 0.01, as
-- LAMMPS's 50 steps).
-- Prints p, sigma and Z with their block-averaged errors.
local a = bagnold.args{seed = 7, warm = 10, strain = 200, rolling = 0, mindlin = 0}
local sys <close> = bagnold.system{N = 512, phi = 0.70, Q = 1, rate = 0.01, dt = 0.02,
                                   seed = a.seed, alpha = a.mindlin > 0 and 2.5 or 2,
                                   friction = {mu = 0.5, stiffness = 1 / 3,
                                   rolling = a.rolling > 0 and a.rolling or nil,
                                   tangential = a.mindlin > 0 and "mindlin" or nil}}
sys:run{strain = a.warm}
local m = sys:measure{strain = a.strain, every = 0.01, discard = 0}
print(string.format("bagnold  p = %.5e +- %.1e  sigma = %.5e +- %.1e  Z = %.4f +- %.4f  "
                    .. "(mu = sigma/p = %.4f +- %.4f)", m.p, m.err.p, m.sigma, m.err.sigma,
                    m.Z, m.err.Z, m.mu, m.err.mu))
