/* integrate.c — a system's steps: each dynamics' stepper (dynamics.h),
 * with the barostat's readings between them at constant pressure. */
#include "integrate.h"

#include "barostat.h"
#include "dynamics.h"

void bg_integrate_accelerations(bg_system *s)
{
    s->motion->velocity_rule(s);
}

static bg_status steps(bg_system *s, int64_t n)
{
    return s->motion->step(s, n);
}

/* At constant pressure the barostat acts between the steps, at multiples
 * of BG_BAROSTAT_EVERY of the system's clock (barostat.h). */
bg_status bg_integrate(bg_system *s, int64_t nsteps)
{
    if (s->params.pressure == 0.0)
        return steps(s, nsteps);
    while (nsteps > 0) {
        int64_t n = BG_BAROSTAT_EVERY - s->steps % BG_BAROSTAT_EVERY;
        n = n < nsteps ? n : nsteps;
        bg_status st = steps(s, n);
        nsteps -= n;
        if (st == BG_OK && s->steps % BG_BAROSTAT_EVERY == 0)
            st = bg_barostat(s);
        if (st != BG_OK)
            return st;
    }
    return BG_OK;
}
