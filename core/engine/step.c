/* step.c — the frame of a step that every stepper shares (step.h): the
 * rebuild, with the disks put in cell order (system_impl.h), the forces
 * to zero before a force loop, the hooks of a step's start (hooks.h), the
 * clock and the box's shear after a drift, the rebuild when the list went
 * stale, and the blow-up check's message. verlet.c and overdamped.c fill
 * in the drift between. */
#include "step.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include "hooks.h"

/* Puts the disks in cell order: a[k] = a[order[k]] for every per-disk
 * array. Returns the renumbering old index -> new index in s->scratch. */
static void reorder(bg_system *s)
{
    const int N = s->N;
    int32_t *order = s->scratch;
    bg_neighbors_cell_order(&s->nb, &s->box, s->x, s->y, order);
    double *tmp = s->spare;
#define PERMUTE(a)                                   \
    for (int k = 0; k < N; k++) tmp[k] = s->a[order[k]]; \
    memcpy(s->a, tmp, (size_t)N * sizeof *tmp);
    PERMUTE(x) PERMUTE(y) PERMUTE(vx) PERMUTE(vy) PERMUTE(ax) PERMUTE(ay)
    PERMUTE(vpx) PERMUTE(vpy) PERMUTE(rad) PERMUTE(mass) PERMUTE(inv_mass)
    if (s->spin) {  /* friction's rotation (friction.h) */
        PERMUTE(w) PERMUTE(aw) PERMUTE(wp) PERMUTE(tq) PERMUTE(inv_inertia)
    }
#undef PERMUTE
    int32_t *ids = (int32_t *)tmp;  /* N int32 fit in N doubles */
    for (int k = 0; k < N; k++)
        ids[k] = s->id[order[k]];
    memcpy(s->id, ids, (size_t)N * sizeof *ids);
    for (int k = 0; k < N; k++)  /* invert in place of order: scratch = old -> new */
        ids[order[k]] = k;
    memcpy(order, ids, (size_t)N * sizeof *ids);
}

bg_status bg_step_rebuild(bg_system *s)
{
    const double rate = s->params.rate;
    bg_box_reduce(&s->box);
    for (int i = 0; i < s->N; i++) {
        double vx = s->vx[i];
        bg_box_wrap(&s->box, rate, &s->x[i], &s->y[i], &s->vx[i]);
        s->vpx[i] += s->vx[i] - vx;  /* the predicted velocity moves with it */
    }
    reorder(s);
    return bg_neighbors_build(&s->nb, &s->box, s->x, s->y, s->rad, s->scratch);
}

/* The force loop adds to fx, fy (forces.h): they start from zero. */
void bg_step_zero_forces(bg_system *s)
{
    memset(s->fx, 0, (size_t)s->N * sizeof *s->fx);
    memset(s->fy, 0, (size_t)s->N * sizeof *s->fy);
    if (s->tq)
        memset(s->tq, 0, (size_t)s->N * sizeof *s->tq);
}

bg_status bg_step_blow_up(bg_system *s, double limit)
{
    int worst = 0;
    double worst_move = -1.0;
    for (int i = 0; i < s->N; i++) {
        const double ux = s->vx[i] - s->params.rate * s->y[i];  /* against the flow */
        double v2 = ux * ux + s->vy[i] * s->vy[i];
        double a2 = s->ax[i] * s->ax[i] + s->ay[i] * s->ay[i];
        double move = sqrt(v2) * s->dt + 0.5 * sqrt(a2) * s->dt * s->dt;
        if (!isfinite(move) || move > worst_move) {
            worst = i;
            worst_move = isfinite(move) ? move : INFINITY;
            if (!isfinite(move))
                break;
        }
    }
    char what[64];
    if (isfinite(worst_move))
        snprintf(what, sizeof what, "moved more than %g d_s in one step", limit);
    else
        snprintf(what, sizeof what, "reached a non-finite position or velocity");
    snprintf(s->error, sizeof s->error,
             "integration blew up at step %lld (time %g, strain %g): disk %d %s; "
             "try a smaller dt (now %g)",
             (long long)s->steps, s->time, s->strain, worst, what, s->dt);
    return BG_EUNSTABLE;
}


bg_status bg_step_begin(bg_system *s, double dgamma_step, double *max_u)
{
    const bg_status st = bg_hooks_run(s, BG_HOOK_STEP_BEGIN, &(bg_hook_call){.kick = 0});
    if (st != BG_OK)
        return st;
    s->nb.dgamma += dgamma_step;
    *max_u = bg_neighbors_max_displacement(&s->nb);
    return BG_OK;
}

bg_status bg_step_end(bg_system *s, int64_t n, double time0, double strain0,
                      double dgamma_step, int runaway, double limit, int stale)
{
    s->steps++;
    s->time = time0 + (double)(n + 1) * s->dt;
    s->strain = strain0 + (double)(n + 1) * dgamma_step;
    bg_box_shear(&s->box, dgamma_step);
    if (runaway)
        return bg_step_blow_up(s, limit);
    if (stale) {
        bg_status st = bg_step_rebuild(s);
        if (st != BG_OK) {
            snprintf(s->error, sizeof s->error, "neighbour list: %s", bg_strerror(st));
            return st;
        }
    }
    return BG_OK;
}
