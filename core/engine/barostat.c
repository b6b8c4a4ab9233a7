/* barostat.c — shear at constant pressure (barostat.h). */
#include "barostat.h"

#include <math.h>
#include <stdio.h>
#include <bagnold/observe.h>
#include "stress.h"

double bg_params_pressure_time(const bg_params *p)
{
    return p->pressure_time > 0.0 ? p->pressure_time : 10.0 / p->rate;
}

/* The work since the last reading into box_work, by the trapezoid rule in
 * p_el, which is p_el now. */
static void book_work(bg_system *s, double p_el)
{
    s->box_work += bg_stress_open_work(s, p_el);
    s->barostat_p_el = p_el;
    s->barostat_area = s->box.L * s->box.L;
}

void bg_barostat_stop(bg_system *s)
{
    bg_sample o;
    bg_observe_stress(s, &o);
    book_work(s, bg_tensor_pressure(o.el));
    s->grow = 1.0;
    s->barostat_area = 0.0;
}

void bg_barostat_dilate(bg_system *s)
{
    const double f = s->grow;
    s->box.L *= f;
    s->box.offset *= f;
    bg_neighbors_rescale(&s->nb, f);
    s->params.phi = s->area / (s->box.L * s->box.L);
}

static bg_status dilation(bg_system *s, const bg_hook_call *c)
{
    (void)c;
    if (s->grow != 1.0)  /* the box, before the drift dilates the disks with it */
        bg_barostat_dilate(s);
    return BG_OK;
}

static bg_status reading(bg_system *s, const bg_hook_call *c)
{
    (void)c;
    return bg_barostat(s);
}

const bg_hook bg_barostat_dilation = {"barostat dilation", BG_HOOK_STEP_BEGIN, 0, dilation};
const bg_hook bg_barostat_reading = {"barostat reading", BG_HOOK_BETWEEN, BG_BAROSTAT_EVERY,
                                     reading};

bg_status bg_barostat(bg_system *s)
{
    bg_sample o;
    bg_observe_stress(s, &o);
    const double p = bg_tensor_pressure(o.total), P = s->params.pressure;
    if (!isfinite(p)) {
        snprintf(s->error, sizeof s->error, "barostat: the pressure is %g at step %lld", p,
                 (long long)s->steps);
        return BG_EUNSTABLE;
    }
    if (s->params.phi < BG_BAROSTAT_PHI_MIN) {
        snprintf(s->error, sizeof s->error, "barostat: the packing fraction fell to %.3g at "
                 "step %lld: at P = %g and rate %g (inertial number I = rate / sqrt(P) = %.3g) "
                 "the flow has no dense steady state, and the box would grow without end; "
                 "give a higher pressure or a lower rate", s->params.phi, (long long)s->steps,
                 P, s->params.rate, s->params.rate / sqrt(P));
        return BG_EUNSTABLE;
    }
    if (s->params.phi > BG_BAROSTAT_PHI_MAX) {
        snprintf(s->error, sizeof s->error, "barostat: P = %g squeezed the disks to a packing "
                 "fraction %.3g at step %lld, past %g, where the overlaps are no longer small: "
                 "give a lower pressure", P, s->params.phi, (long long)s->steps,
                 BG_BAROSTAT_PHI_MAX);
        return BG_EUNSTABLE;
    }
    if (s->box.L < 3.0 * s->nb.reach) {
        snprintf(s->error, sizeof s->error, "barostat: the box side shrank to %g at step %lld, "
                 "below 3 (d_max + skin) = %g: a pressure P = %g this high for %d disks needs "
                 "more disks or a smaller skin", s->box.L, (long long)s->steps,
                 3.0 * s->nb.reach, P, s->N);
        return BG_EBOX;
    }
    book_work(s, bg_tensor_pressure(o.el));
    const double x = fmax(-1.0, fmin(4.0, (p - P) / P));
    s->grow = exp(x * s->dt / bg_params_pressure_time(&s->params));
    return BG_OK;
}
