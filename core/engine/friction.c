/* friction.c — a frictional system's rotation arrays and springs
 * (friction.h): I = m a^2 / 2 per disk, w, alpha, the predicted w and the
 * torques in one block, allocated only with friction, so that a
 * frictionless system is as it was. */
#include "friction.h"

#include <stdlib.h>
#include <string.h>

#define FOR_EACH_SPIN_ARRAY(X) X(w) X(aw) X(wp) X(tq) X(inv_inertia)
#define SPIN_ARRAYS 5

static bg_status alloc_spin(bg_system *s)
{
    const size_t n = (size_t)s->N;
    double *block = calloc(SPIN_ARRAYS * n, sizeof *block);
    if (!block)
        return BG_ENOMEM;
    s->spin = block;
#define PLACE(a) s->a = block; block += n;
    FOR_EACH_SPIN_ARRAY(PLACE)
#undef PLACE
    return BG_OK;
}

void bg_friction_inertia(bg_system *s)
{
    if (!s->inv_inertia)
        return;
    for (int i = 0; i < s->N; i++)
        s->inv_inertia[i] = 2.0 * s->inv_mass[i] / (s->rad[i] * s->rad[i]);
}

bg_status bg_friction_setup(bg_system *s)
{
    s->mu = s->params.friction_mu;
    s->ktan = s->mu > 0.0 ? s->params.friction_stiffness : 0.0;
    s->mu_roll = s->mu > 0.0 ? s->params.friction_rolling : 0.0;
    s->kroll = s->mu_roll > 0.0 ? s->params.friction_rolling_stiffness : 0.0;
    s->tangential_follows = s->mu > 0.0
                            && bg_tangential_laws[s->params.friction_tangential].follows_overlap;
    if (s->mu == 0.0 || s->spin)
        return BG_OK;
    bg_status st = alloc_spin(s);
    if (st == BG_OK)
        st = bg_neighbors_keep_history(&s->nb);
    if (st == BG_OK)
        bg_friction_inertia(s);
    return st;
}

bg_status bg_friction_copy(bg_system *c, const bg_system *s)
{
    c->spin = NULL;
#define NONE(a) c->a = NULL;
    FOR_EACH_SPIN_ARRAY(NONE)
#undef NONE
    if (!s->spin)
        return BG_OK;
    if (alloc_spin(c) != BG_OK)
        return BG_ENOMEM;
    memcpy(c->spin, s->spin, SPIN_ARRAYS * (size_t)s->N * sizeof(double));
    return BG_OK;
}

void bg_friction_free(bg_system *s)
{
    free(s->spin);
    s->spin = NULL;
}

static bg_status spin_step(bg_system *s, const bg_hook_call *c)
{
    const int do_kick = c->kick, do_drift = c->drift;
    const double dt = s->dt, half_dt = 0.5 * dt;
    double *restrict w = s->w, *restrict aw = s->aw, *restrict wp = s->wp;
    double *restrict tq = s->tq;
    const double *restrict inv_inertia = s->inv_inertia;
    for (int i = 0; i < s->N; i++) {
        if (do_kick) {
            const double an = tq[i] * inv_inertia[i];
            tq[i] = 0.0;
            w[i] += (aw[i] + an) * half_dt;
            aw[i] = an;
        }
        if (do_drift)
            wp[i] = w[i] + aw[i] * dt;
    }
    return BG_OK;
}

const bg_hook bg_friction_spin_step = {"friction's spins", BG_HOOK_DRIFT, 0, spin_step};
