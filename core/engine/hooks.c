/* hooks.c — the table of hooks (hooks.h): each row a part of the model,
 * the test for whether a system has it, and its hook. A new part is a
 * file with its hook and a row here. */
#include "hooks.h"

#include <assert.h>

#include "barostat.h"
#include "friction.h"
#include "gravity.h"
#include "system_impl.h"
#include "walls.h"

static int at_constant_pressure(const bg_system *s)
{
    return s->params.pressure > 0.0;
}

static int with_spins(const bg_system *s)
{
    return s->spin != NULL;
}

static int with_gravity(const bg_system *s)
{
    return s->params.gravity_g > 0.0;
}

static int with_walls(const bg_system *s)
{
    return s->params.walls != BG_WALLS_NONE;
}

static const struct {
    int (*wanted)(const bg_system *s);
    const bg_hook *hook;
} table[] = {
    {at_constant_pressure, &bg_barostat_dilation},
    {at_constant_pressure, &bg_barostat_reading},
    {with_spins, &bg_friction_spin_step},
    {with_walls, &bg_walls_motion},
    {with_walls, &bg_walls_forces},
    {with_gravity, &bg_gravity},
};

void bg_hooks_collect(bg_system *s)
{
    bg_hooks *h = &s->hooks;
    for (int p = 0; p < BG_HOOK_POINTS; p++)
        h->n[p] = 0;
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++)
        if (table[k].wanted(s)) {
            const bg_hook *hook = table[k].hook;
            assert(h->n[hook->at] < BG_HOOKS_MAX);
            assert(hook->at != BG_HOOK_BETWEEN || hook->every > 0);  /* a divisor */
            h->at[hook->at][h->n[hook->at]++] = hook;
        }
}

bg_status bg_hooks_run_all(bg_system *s, bg_hook_point at, const bg_hook_call *c)
{
    const bg_hooks *h = &s->hooks;
    for (int k = 0; k < h->n[at]; k++) {
        const bg_status st = h->at[at][k]->run(s, c);
        if (st != BG_OK)
            return st;
    }
    return BG_OK;
}

int64_t bg_hooks_until_between(const bg_hooks *h, int64_t steps, int64_t most)
{
    int64_t n = most;
    for (int k = 0; k < h->n[BG_HOOK_BETWEEN]; k++) {
        const int64_t every = h->at[BG_HOOK_BETWEEN][k]->every;
        const int64_t to_next = every - steps % every;
        n = to_next < n ? to_next : n;
    }
    return n;
}

bg_status bg_hooks_between(bg_system *s, int64_t steps)
{
    const bg_hooks *h = &s->hooks;
    for (int k = 0; k < h->n[BG_HOOK_BETWEEN]; k++) {
        const bg_hook *hook = h->at[BG_HOOK_BETWEEN][k];
        if (steps % hook->every == 0) {
            const bg_status st = hook->run(s, &(bg_hook_call){.kick = 0});
            if (st != BG_OK)
                return st;
        }
    }
    return BG_OK;
}
