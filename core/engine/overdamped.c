/* overdamped.c — the massless limit of RD_0 (Durian's bubble model):
 *   k_b (v_i - rate y_i x_hat) = F_i,   so   v_i = rate y_i x_hat + F_i / k_b,
 * stepped by explicit Euler, r(t+dt) = r + v(t) dt, with one force
 * evaluation per step. The velocities always belong to the current
 * positions (the force loop runs after the drift, and after any change
 * of the system's parameters), so that what measure
 * samples, D = k_b sum |v_i - rate y_i|^2 = sum |F_i|^2 / k_b among it,
 * is of one instant. Euler is stable while dt < k_b / k for the stiffest
 * contact (params.c gives the safe step); the default is 0.1 tau_0,
 * tau_0 = k_b d_s^2 / k_e. The neighbour list and the blow-up check are
 * the frame every stepper shares (step.c), with the rebuild test made at
 * every step: its cost is beside a force loop's. A move of 0.1 F d_s a
 * step is no blow-up here, as it would be with inertia: the overlaps of a
 * random start push disks apart that fast at the default step, so the
 * check allows 0.5 d_s, far beyond any stable step's. */
#include "overdamped.h"

#include <math.h>
#include "forces.h"
#include "hooks.h"
#include "near.h"
#include "step.h"
#include "system_impl.h"

#define OVERDAMPED_MAX_MOVE 0.5 /* in d_s, per step, relative to the affine flow */

void bg_overdamped_velocities(bg_system *s)
{
    bg_step_zero_forces(s);
    bg_forces_compute(s, s->vx, s->vy, 0.0);  /* no pair dashpot: vx, vy only date events */
    /* a body force or a wall (hooks.h) adds its part; none of today's can fail */
    (void)bg_hooks_run(s, BG_HOOK_FORCES, &(bg_hook_call){.vx = s->vx, .vy = s->vy});
    const double inv_kb = 1.0 / s->kb, rate = s->params.rate;
    for (int i = 0; i < s->N; i++) {
        s->vx[i] = rate * s->y[i] + s->fx[i] * inv_kb;
        s->vy[i] = s->fy[i] * inv_kb;
        s->ax[i] = s->ay[i] = 0.0;
    }
}

/* r += v dt for every disk; the largest squared non-affine move, and the
 * largest |u|^2 since the rebuild; whether a move was too far. */
static int drift(bg_system *s, double *largest2, double *farthest2)
{
    const double dt = s->dt, rate = s->params.rate, dgamma = s->nb.dgamma, grow = s->grow;
    const double limit2 = OVERDAMPED_MAX_MOVE * OVERDAMPED_MAX_MOVE;
    double most = 0.0, far = 0.0;
    int runaway = 0;
    for (int i = 0; i < s->N; i++) {
        const double mx = (s->vx[i] - rate * s->y[i]) * dt, my = s->vy[i] * dt;
        const double m2 = grow * grow * (mx * mx + my * my);  /* as the lists see it */
        runaway |= !(m2 <= limit2);  /* NaN counts */
        most = fmax(most, m2);
        s->x[i] = grow * (s->x[i] + s->vx[i] * dt);  /* the barostat's dilation with it */
        s->y[i] = grow * (s->y[i] + my);
        far = fmax(far, bg_displacement2(s->x[i], s->y[i], s->nb.x0[i], s->nb.y0[i], dgamma,
                                         s->nb.scale));
    }
    *largest2 = most;
    *farthest2 = far;
    return runaway;
}

bg_status bg_overdamped(bg_system *s, int64_t nsteps)
{
    const double dgamma_step = s->params.rate * s->dt;
    const double time0 = s->time, strain0 = s->strain;
    /* the velocities are those of the positions already: each step ends
     * with them, and so does every change of rate, Q or velocities
     * (bg_integrate_accelerations) */
    for (int64_t n = 0; n < nsteps; n++) {
        double max_u, move2, u2;
        bg_status st = bg_step_begin(s, dgamma_step, &max_u);
        if (st != BG_OK)
            return st;
        const int runaway = drift(s, &move2, &u2);
        bg_near_step(&s->nb.near, sqrt(move2), dgamma_step);
        bg_neighbors_checked(&s->nb, sqrt(u2));
        st = bg_step_end(s, n, time0, strain0, dgamma_step, runaway, OVERDAMPED_MAX_MOVE,
                         u2 > max_u * max_u || max_u <= 0.0);
        if (st != BG_OK)
            return st;
        bg_overdamped_velocities(s);
    }
    return BG_OK;
}
