/* verlet.c — the inertial dynamics' stepper (dynamics.h): velocity Verlet
 * with a Heun-like prestep (Sec. II C), on the per-step frame of step.h.
 *
 * One force evaluation per step; the dashpot needs a velocity at t + dt,
 * which the prestep predicts:
 *   r(t+dt) = r + v dt + a dt^2 / 2
 *   v*      = v + a dt
 *   a(t+dt) = F(r(t+dt), v*) / m
 *   v(t+dt) = v + [a(t) + a(t+dt)] dt / 2
 * With k_d = 0 this is plain velocity Verlet (symplectic, energy error
 * O(dt^2) and bounded). The strain advances by rate dt per step. With
 * friction the spins follow the same scheme (friction.h), in a pass of
 * their own beside the disks' (friction's hook, hooks.h), and the
 * tangential springs advance in the step's force evaluation. The hooks of
 * a step's points (hooks.h) run where the step reaches them.
 *
 * The drift loop also measures, per disk, the non-affine displacement in
 * this step (a blow-up check: no disk may move 0.1 d_s in one step, nor
 * reach a non-finite position; and the largest, for the near list, near.h
 * and the rebuild test's bound) and, when that bound cannot spare it,
 * since the last rebuild (neighbors.h). */
#include "verlet.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "forces.h"
#include "near.h"
#ifdef _OPENMP
#include <omp.h>
#endif
#include "clones.h"
#include "hooks.h"
#include "step.h"
#include "system_impl.h"

#define MAX_STEP_MOVE 0.1 /* in d_s, per step, relative to the affine flow */

void bg_verlet_accelerations(bg_system *s)
{
    bg_step_zero_forces(s);
    bg_forces_compute(s, s->vx, s->vy, 0.0);
    /* a body force or a wall (hooks.h) adds its part; none of today's can fail */
    (void)bg_hooks_run(s, BG_HOOK_FORCES, &(bg_hook_call){.vx = s->vx, .vy = s->vy});
    for (int i = 0; i < s->N; i++) {
        s->ax[i] = s->fx[i] * s->inv_mass[i];
        s->ay[i] = s->fy[i] * s->inv_mass[i];
    }
    if (s->spin)
        for (int i = 0; i < s->N; i++)
            s->aw[i] = s->tq[i] * s->inv_inertia[i];
}

/* What a drift found: whether a disk moved too far in this step
 * (runaway); the largest squared move in this step; and with the rebuild
 * test, the largest |u|^2 of a non-affine displacement since the rebuild
 * (neighbors.h). The squares as the bits of doubles. */
typedef struct drift_flags {
    uint64_t runaway;
    int64_t largest, farthest;
} drift_flags;

/* The per-disk updates between two force evaluations, for disks [a, b):
 * with do_kick the kick that ends a step,
 *   v(t+dt) = v + [a(t) + a(t+dt)] dt/2, a(t+dt) replacing a(t),
 * which also zeroes the forces it used, for the next force loop,
 * then with do_drift the drift and prestep that begin the next, and with
 * do_test the displacements since the rebuild (neighbors.h). One pass
 * doing both reads each disk's arrays once instead of twice, which at
 * N = 262144 (from memory, not cache) is what the step waits for.
 *
 * The flags are ORed as 64-bit integers, which GCC vectorises; a sum of
 * doubles it must add in order, one scalar add after another, and that
 * chain was half the time of the drift. For the same reason the largest
 * move is taken over the bits of the squares as integers (the order of
 * non-negative doubles), as GCC will not vectorise a maximum of doubles.
 * Restrict parameters (not locals) are what lets GCC see that the arrays
 * do not overlap. */
BG_INLINE void update_range(int a, int b, double dt, double rate, double dgamma, double grow,
                            double scale,
                            double *restrict x, double *restrict y, double *restrict vx,
                            double *restrict vy, double *restrict ax, double *restrict ay,
                            double *restrict vpx, double *restrict vpy,
                            double *restrict fx, double *restrict fy,
                            const double *restrict inv_mass, const double *restrict x0,
                            const double *restrict y0, drift_flags *out, const int do_kick,
                            const int do_drift, const int do_test, const int dilate)
{
    const double half_dt = 0.5 * dt, half_dt2 = 0.5 * dt * dt;
    const double limit2 = MAX_STEP_MOVE * MAX_STEP_MOVE;
    uint64_t runaway = 0;
    int64_t most = 0, farthest = 0;
    for (int i = a; i < b; i++) {
        if (do_kick) {
            const double anx = fx[i] * inv_mass[i], any = fy[i] * inv_mass[i];
            fx[i] = fy[i] = 0.0;  /* for the next force loop: no pass of its own */
            vx[i] += (ax[i] + anx) * half_dt;
            vy[i] += (ay[i] + any) * half_dt;
            ax[i] = anx;
            ay[i] = any;
        }
        if (do_drift) {
            const double mx = (vx[i] - rate * y[i]) * dt + ax[i] * half_dt2;
            const double my = vy[i] * dt + ay[i] * half_dt2;
            /* the move as the lists see it: dilated with the box (exact without) */
            const double m2 = dilate ? grow * grow * (mx * mx + my * my) : mx * mx + my * my;
            int64_t bits;
            memcpy(&bits, &m2, sizeof bits);
            most = bits > most ? bits : most;
            runaway |= !(m2 <= limit2);  /* NaN counts */
            if (dilate) {  /* the barostat's (barostat.h) */
                x[i] = grow * (x[i] + (vx[i] * dt + ax[i] * half_dt2));
                const double yn = y[i] + my;
                y[i] = grow * yn;
                vx[i] += rate * (grow - 1.0) * yn;  /* the flow at the new height */
            } else {
                x[i] += vx[i] * dt + ax[i] * half_dt2;
                y[i] += my;
            }
            vpx[i] = vx[i] + ax[i] * dt;
            vpy[i] = vy[i] + ay[i] * dt;
            if (do_test) {
                const double u2 = bg_displacement2(x[i], y[i], x0[i], y0[i], dgamma, scale);
                memcpy(&bits, &u2, sizeof bits);
                farthest = bits > farthest ? bits : farthest;
            }
        }
    }
    *out = (drift_flags){runaway, most, farthest};
}

/* The range of disks of thread t of nt: equal shares. */
#define SHARE(N, t, nt) (int)((int64_t)(N) * (t) / (nt))

/* update_range over all disks, on s->threads threads (a serial loop for
 * one: an OpenMP region costs microseconds, a small system's whole step),
 * the flags of the drift combined in f. Compiled for AVX2 and AVX-512 too (clones.h). */
BG_CLONED
static void update(bg_system *s, const int do_kick, const int do_drift, const int do_test,
                   drift_flags *f)
{
#define UPDATE(a, b, out, k, d, u, g)                                                          \
    update_range(a, b, s->dt, s->params.rate, s->nb.dgamma, s->grow, s->nb.scale, s->x, s->y, \
                 s->vx, s->vy, s->ax, s->ay, s->vpx, s->vpy, s->fx, s->fy, s->inv_mass,        \
                 s->nb.x0, s->nb.y0, out, k, d, u, g)
#define UPDATE_VARIANT(a, b, out)                 \
    if (dilate && do_kick && do_test)             \
        UPDATE(a, b, out, 1, 1, 1, 1);            \
    else if (dilate && do_kick)                   \
        UPDATE(a, b, out, 1, 1, 0, 1);            \
    else if (dilate && do_test)                   \
        UPDATE(a, b, out, 0, 1, 1, 1);            \
    else if (dilate)                              \
        UPDATE(a, b, out, 0, 1, 0, 1);            \
    else if (do_kick && do_drift && do_test)      \
        UPDATE(a, b, out, 1, 1, 1, 0);            \
    else if (do_kick && do_drift)                 \
        UPDATE(a, b, out, 1, 1, 0, 0);            \
    else if (do_kick)                             \
        UPDATE(a, b, out, 1, 0, 0, 0);            \
    else if (do_test)                             \
        UPDATE(a, b, out, 0, 1, 1, 0);            \
    else                                          \
        UPDATE(a, b, out, 0, 1, 0, 0)
    /* at constant pressure the drift dilates (barostat.h) */
    const int dilate = do_drift && s->grow != 1.0;
    drift_flags all = {0, 0, 0};
#ifdef _OPENMP
    if (s->threads > 1) {
        uint64_t runaway = 0;
        int64_t largest = 0, farthest = 0;
#pragma omp parallel num_threads(s->threads) reduction(| : runaway) \
    reduction(max : largest, farthest)
        {
            const int t = omp_get_thread_num(), nt = omp_get_num_threads();
            drift_flags mine;
            UPDATE_VARIANT(SHARE(s->N, t, nt), SHARE(s->N, t + 1, nt), &mine);
            runaway |= mine.runaway;
            largest = mine.largest > largest ? mine.largest : largest;
            farthest = mine.farthest > farthest ? mine.farthest : farthest;
        }
        all = (drift_flags){runaway, largest, farthest};
    } else
#endif
        UPDATE_VARIANT(0, s->N, &all);
#undef UPDATE_VARIANT
#undef UPDATE
    *f = all;
}

/* The largest |u|^2 since the rebuild, for the rare step whose bound
 * failed after a drift without the test (neighbors.h). */
static double farthest_now(const bg_system *s)
{
    double most = 0.0;
    for (int i = 0; i < s->N; i++)
        most = fmax(most, bg_displacement2(s->x[i], s->y[i], s->nb.x0[i], s->nb.y0[i],
                                           s->nb.dgamma, s->nb.scale));
    return most;
}

static double from_bits(int64_t bits)
{
    double d;
    memcpy(&d, &bits, sizeof d);
    return d;
}

/* compiled for AVX2 and AVX-512 too (clones.h) */
BG_CLONED
bg_status bg_verlet(bg_system *s, int64_t nsteps)
{
    /* time and strain from a base, not summed step by step, so that 10^9
     * steps do not accumulate 10^9 rounding errors */
    const double dgamma_step = s->params.rate * s->dt;
    const double time0 = s->time, strain0 = s->strain;
    bg_step_zero_forces(s);  /* after that each kick zeroes them */
    double last_move = INFINITY;  /* the first step makes the rebuild test */
    for (int64_t n = 0; n < nsteps; n++) {
        double max_u;
        bg_status st = bg_step_begin(s, dgamma_step, &max_u);
        if (st != BG_OK)
            return st;
        /* the rebuild test in the drift when the bound, guessing this
         * step's largest move at twice the last one's, cannot spare it */
        int test = bg_neighbors_may_be_stale(&s->nb, max_u, 2.0 * last_move);
        /* the drift of step n, in one pass with the kick of step n - 1 */
        drift_flags f;
        update(s, n > 0, 1, test, &f);
        st = bg_hooks_run(s, BG_HOOK_DRIFT, &(bg_hook_call){.kick = n > 0, .drift = 1});  /* spins, a wall */
        if (st != BG_OK)
            return st;
        last_move = sqrt(from_bits(f.largest));
        bg_near_step(&s->nb.near, last_move, dgamma_step);
        double u2 = from_bits(f.farthest);
        if (!test) {
            bg_neighbors_unchecked_step(&s->nb, last_move);
            test = bg_neighbors_may_be_stale(&s->nb, max_u, 0.0);
            if (test)  /* the guess was short */
                u2 = farthest_now(s);
        }
        if (test)
            bg_neighbors_checked(&s->nb, sqrt(u2));
        const int stale = (test && u2 > max_u * max_u) || max_u <= 0.0;
        st = bg_step_end(s, n, time0, strain0, dgamma_step, f.runaway != 0, MAX_STEP_MOVE,
                         stale);
        if (st != BG_OK)
            return st;
        bg_forces_compute(s, s->vpx, s->vpy, s->dt);
        st = bg_hooks_run(s, BG_HOOK_FORCES,
                          &(bg_hook_call){.vx = s->vpx, .vy = s->vpy, .advance = s->dt});
        if (st != BG_OK)
            return st;
    }
    if (nsteps > 0) {  /* the kick of the last step */
        drift_flags unused;
        update(s, 1, 0, 0, &unused);
        return bg_hooks_run(s, BG_HOOK_DRIFT, &(bg_hook_call){.kick = 1});
    }
    return BG_OK;
}
