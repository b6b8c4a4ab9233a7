/* same_state.h — two systems compared bit for bit in every field the
 * dynamics reads (the tests of exact continuation and of threads). */
#ifndef BG_SAME_STATE_H
#define BG_SAME_STATE_H

#include <string.h>
#include <bagnold/system.h>
#include "system_impl.h"

/* friction's spins and springs (friction.h), where either has them */
static int same_spin(const bg_system *a, const bg_system *b)
{
    const size_t n = (size_t)a->N * sizeof(double), np = a->nb.npairs * sizeof(double);
    if (!a->spin || !b->spin)
        return !a->spin && !b->spin;
    return !memcmp(a->w, b->w, n) && !memcmp(a->aw, b->aw, n)
           && !memcmp(a->nb.xi_x, b->nb.xi_x, np) && !memcmp(a->nb.xi_y, b->nb.xi_y, np)
           && !memcmp(a->nb.slip, b->nb.slip, np) && !memcmp(a->nb.roll, b->nb.roll, np);
}

static int same_state(const bg_system *a, const bg_system *b)
{
    const size_t n = (size_t)a->N * sizeof(double);
    return a->N == b->N && a->nb.npairs == b->nb.npairs && same_spin(a, b) && a->steps == b->steps && a->time == b->time
           && a->strain == b->strain && a->box.offset == b->box.offset
           && a->nb.npairs == b->nb.npairs && a->nb.dgamma == b->nb.dgamma
           && !memcmp(a->x, b->x, n) && !memcmp(a->y, b->y, n)
           && !memcmp(a->vx, b->vx, n) && !memcmp(a->vy, b->vy, n)
           && !memcmp(a->ax, b->ax, n) && !memcmp(a->ay, b->ay, n)
           && !memcmp(a->id, b->id, (size_t)a->N * sizeof *a->id)
           && a->events.starts == b->events.starts && a->events.ends == b->events.ends
           && a->events.duration_sum == b->events.duration_sum
           && !memcmp(a->events.hist, b->events.hist, sizeof a->events.hist)
           && !memcmp(a->rng.s, b->rng.s, sizeof a->rng.s);
}

#endif
