/* integrate.c — a system's steps: its dynamics' stepper (dynamics.h), with
 * the hooks that act between its calls (hooks.h: the barostat's readings
 * at constant pressure) on the multiples of their periods. */
#include "integrate.h"

#include "dynamics.h"
#include "hooks.h"

void bg_integrate_accelerations(bg_system *s)
{
    bg_hooks_collect(s);
    s->motion->velocity_rule(s);
}

bg_status bg_integrate(bg_system *s, int64_t nsteps)
{
    bg_hooks_collect(s);
    if (nsteps == 0)  /* the stepper's frame all the same, as a call of many steps has it */
        return s->motion->step(s, 0);
    while (nsteps > 0) {
        const int64_t n = bg_hooks_until_between(&s->hooks, s->steps, nsteps);
        bg_status st = s->motion->step(s, n);
        nsteps -= n;
        if (st == BG_OK)
            st = bg_hooks_between(s, s->steps);
        if (st != BG_OK)
            return st;
    }
    return BG_OK;
}
