/* oscillate.h — oscillatory shear, gamma(t) = gamma0 sin(omega t), and its
 * moduli G' and G'' (storage and loss) from the stress's first harmonic.
 *
 * The strain follows gamma(t) = strain0 + gamma0 sin(omega (t - t0)),
 * omega = 2 pi / T, from the system's strain and time t0 at the start;
 * the Lees–Edwards offset is set to gamma(t) L (modulo L) after every
 * step, so that it never drifts from the drive. The rate of each step is
 * its mean, [gamma(t + dt) - gamma(t)] / dt (the rate at t + dt/2 to
 * O((omega dt)^2)), so the images move exactly as the offset does.
 *
 * Two flows: with BG_FLOW_BOUNDARY (the default) the velocities are the
 * disks' own in the lab frame (system.h): a change of rate moves the
 * Lees–Edwards boundary and the affine reference gamma'(t) y x_hat, not
 * the disks, which learn of it through their contacts, as a fluid between
 * a rheometer's plates does; the bulk follows the drive while momentum
 * crosses the box within a period, T >> L / c (c the shear wave's speed
 * sqrt(G / rho), rho = 2 phi), or in a fluid of viscosity eta while the
 * penetration depth sqrt(2 eta / (rho omega)) exceeds L, which an
 * unjammed inertial fluid (eta ~ B rate, Bagnold) misses by far: its
 * shear stays near y = +-L/2. With BG_FLOW_AFFINE every disk's velocity
 * follows the affine profile's change, v += (rate' - rate) y x_hat at each
 * step, its fluctuation about the flow kept (as a body force m gamma'' y
 * x_hat would, g-SLLOD): a homogeneous drive, the bulk's response at any
 * frequency. Overdamped disks (v = gamma' y + F/k_b) follow the rate at
 * once under both. At the start the disks are given the affine profile of
 * the first step's rate in place of the system's (their fluctuations
 * kept, as bg_system_set_rate does from rate 0), and at the end the
 * system's rate back, so a cycle starts near its steady state.
 *
 * The step is shortened (never lengthened) to T / P, P a whole multiple of
 * the samples per cycle M, so that every cycle is P steps and the samples
 * fall at the phases theta_j = 2 pi (j + 1) / M exactly. The stress
 * sigma = -p_xy (observe.h: > 0 in steady shear at rate > 0) is sampled
 * there; over cycle c, with the rectangle rule (exact for a periodic
 * signal of harmonics below M/2),
 *   G'_c  = (2 / (gamma0 M)) sum_j sigma_j sin theta_j
 *         = (2 / (gamma0 T)) int_cycle sigma sin(omega t) dt,
 *   G''_c = (2 / (gamma0 M)) sum_j sigma_j cos theta_j,
 * so that sigma = gamma0 (G' sin omega t + G'' cos omega t) + ... : G' is
 * in phase with the strain, G'' with the rate (a Newtonian fluid of
 * viscosity eta has G' = 0, G'' = eta omega; an elastic solid G' = G,
 * G'' = 0). G' and G'' are the means over the cycles after the first
 * `discard` (a transient), each with its standard error over cycles,
 * s / sqrt(n). The harmonics' weight is
 *   harmonics = sqrt(sum_{h = 3, 5, ... < M/2} |c_h|^2) / |c_1|,
 *   c_h = (2 / M) sum_j sigma_j exp(-i h theta_j),
 * from the coefficients averaged over the kept cycles (which lowers the
 * noise floor: noise averages out of the phase-locked c_h, not out of
 * |c_h|^2), with a jackknife error over cycles. Odd harmonics only: a
 * shear stress odd in the strain, as a homogeneous material's is, has no
 * even ones, and those would add only noise. It is 0 for a linear
 * response, and grows as yielding sets in.
 *
 * Ownership: the caller owns the measurement bg_oscillate fills and frees
 * it with bg_measurement_free (measure.h). */
#ifndef BG_OSCILLATE_H
#define BG_OSCILLATE_H

#include <bagnold/measure.h>

#define BG_OSCILLATE_SAMPLES 64  /* samples per cycle, by default */

typedef enum bg_flow { BG_FLOW_BOUNDARY = 0, BG_FLOW_AFFINE } bg_flow;

typedef struct bg_oscillate_opts {
    double amplitude;   /* gamma0 > 0 */
    double period;      /* T > 0, in tau_e */
    int64_t cycles;     /* >= 1 */
    int64_t discard;    /* leading cycles left out, in [0, cycles) */
    int samples;        /* M per cycle: even, >= 8 */
    bg_flow flow;       /* how the drive reaches the disks (above) */
    bg_progress_fn progress;  /* may be NULL */
    void *user;
} bg_oscillate_opts;

/* What the Fourier estimator returns. */
typedef struct bg_moduli {
    bg_estimate storage, loss, harmonics;
} bg_moduli;

/* The estimator above over a series of n = cycles M stresses sampled at
 * theta_j of each cycle, its first `discard` cycles left out. BG_EINVAL
 * for M odd or < 8, n not a whole number of cycles, no cycle kept, or
 * gamma0 <= 0. One kept cycle gives NaN errors. */
bg_status bg_oscillate_moduli(const double *sigma, size_t n, int samples, int64_t discard,
                              double amplitude, bg_moduli *out);

/* The most steps a cycle may take. */
#define BG_OSCILLATE_MAX_CYCLE_STEPS 1e9

/* The steps of one cycle and the step dt' <= dt it runs at: a whole number
 * of steps a sample. BG_EINVAL where the period is shorter than samples
 * steps of dt, or a cycle would take more than BG_OSCILLATE_MAX_CYCLE_STEPS. */
bg_status bg_oscillate_plan(const bg_system *s, double period, int samples,
                            int64_t *steps_per_cycle, double *dt);

/* Runs the oscillation and fills m: the samples (every P/M steps; the
 * strain of each the oscillating one), the ordinary averages over the
 * kept cycles (rate 0: the Bagnold coefficients NaN), G_storage, G_loss
 * and harmonics; discard and measured are the strain path sum |d gamma|
 * (4 gamma0 a cycle) left out and run in all. m's plan: steps = cycles P,
 * every = P / M, discard the fraction of cycles left out. Constant
 * pressure is BG_EINVAL (the box would move under the drive). On an
 * interruption or a blow-up m holds what was sampled and the system its
 * rate, step and strain as they were. */
bg_status bg_oscillate(bg_system *s, const bg_oscillate_opts *o, bg_measurement *m);

/* Strains s affinely by dgamma now: x += dgamma y, the offset and the
 * strain with it, the velocities unchanged (the heights, and so the
 * affine flow, stay). The first half of a static step strain, whose
 * second is a relaxation at rate 0 (sys:run). BG_EINVAL for |dgamma| > 1
 * or a total strain that would turn negative. */
bg_status bg_system_affine_strain(bg_system *s, double dgamma);

#endif
