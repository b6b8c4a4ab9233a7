/* gravity.c — a body force on every disk (gravity.h). */
#include "gravity.h"

#include <math.h>
#include "system_impl.h"

static void acceleration(const bg_system *s, double *gx, double *gy)
{
    const double a = s->params.gravity_angle * (BG_PI / 180.0), g = s->params.gravity_g;
    *gx = g * sin(a);
    *gy = -g * cos(a);
}

double bg_gravity_power(const bg_system *s)
{
    double gx, gy, power = 0.0;
    acceleration(s, &gx, &gy);
    for (int i = 0; i < s->N; i++)
        power += s->mass[i] * (gx * s->vx[i] + gy * s->vy[i]);
    return power;
}

static bg_status pull(bg_system *s, const bg_hook_call *c)
{
    (void)c;
    double gx, gy;
    acceleration(s, &gx, &gy);
    for (int i = 0; i < s->N; i++) {
        s->fx[i] += s->mass[i] * gx;
        s->fy[i] += s->mass[i] * gy;
    }
    return BG_OK;
}

const bg_hook bg_gravity = {"gravity", BG_HOOK_FORCES, 0, pull};
