/* steppers.c — the table of dynamics (steppers.h): velocity Verlet with a
 * Heun prestep (verlet.c), and the massless limit of RD_0 stepped by
 * explicit Euler (overdamped.c). */
#include "steppers.h"

#include "mixture.h"
#include "overdamped.h"
#include "timestep.h"
#include "verlet.h"

/* Inertial: the paper's heuristic step, or the accurate one (timestep.c). */
static double inertial_dt(const bg_params *p)
{
    if (p->dt_rule == BG_DT_ACCURATE)
        return bg_timestep_accurate(p);
    if (p->mixture.rule == BG_SIZES_RATIO)
        return bg_params_default_dt(p->Q);
    return bg_params_default_dt(p->Q) * bg_mixture_step_scale(p);  /* disks below d = 1 */
}

/* Overdamped: 0.1 tau_0, the relaxation time tau_0 = k_d d_s^2 / k_e = 1/Q. */
static double overdamped_dt(const bg_params *p)
{
    return 0.1 / p->Q * bg_mixture_step_scale(p);  /* exactly 1 for the ratio rule */
}

const bg_dynamics_type bg_dynamics_types[BG_DYNAMICS_COUNT] = {
    [BG_INERTIAL] = {"inertial", "velocity Verlet with a Heun prestep", bg_verlet,
                     bg_verlet_accelerations, .massless = 0, .default_dt = inertial_dt},
    [BG_OVERDAMPED] = {"overdamped", "explicit Euler, overdamped", bg_overdamped,
                       bg_overdamped_velocities, .massless = 1, .default_dt = overdamped_dt},
};

const char *bg_integrator_name(bg_dynamics d)
{
    return bg_dynamics_types[d].integrator;
}

/* The public step rules, for p's dynamics (params.h). */
double bg_params_step(const bg_params *p)
{
    if (p->dt > 0.0)
        return p->dt;
    return bg_dynamics_types[p->dynamics].default_dt(p);
}

double bg_params_safe_dt(const bg_params *p)
{
    return bg_timestep_safe(p, bg_dynamics_types[p->dynamics].massless);
}

double bg_params_accurate_dt(const bg_params *p)
{
    return bg_dynamics_types[p->dynamics].massless ? 0.0 : bg_timestep_accurate(p);
}
