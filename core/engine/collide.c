/* collide.c — the two-body collision experiment and its exact answer. */
#include <bagnold/collide.h>

#include <math.h>
#include <stdio.h>
#include <bagnold/params.h>
#include <bagnold/system.h>
#include "integrate.h"
#include "system_impl.h"

static double reduced_mass(double d1, double d2)
{
    double m1 = 0.5 * BG_PI * d1 * d1, m2 = 0.5 * BG_PI * d2 * d2;
    return m1 * m2 / (m1 + m2);
}

double bg_collide_restitution(double d1, double d2, double Q)
{
    double dij = 0.5 * (d1 + d2);
    double arg = 4.0 * reduced_mass(d1, d2) * Q * Q / (dij * dij) - 1.0;
    if (isinf(Q))
        return 1.0;
    return arg > 0.0 ? exp(-BG_PI / sqrt(arg)) : 0.0;
}

double bg_collide_duration(double d1, double d2, double Q)
{
    double dij = 0.5 * (d1 + d2), mij = reduced_mass(d1, d2);
    double w0sq = 1.0 / (dij * dij * mij);
    double g = isinf(Q) ? 0.0 : 1.0 / (2.0 * Q * mij);
    double w2 = w0sq - g * g;
    return w2 > 0.0 ? BG_PI / sqrt(w2) : INFINITY;
}

bg_status bg_collide(double d1, double d2, double Q, double dt, double alpha,
                     bg_collision *out, char *msg, size_t len)
{
    if (!(d1 > 0.0 && d1 <= 10.0 && d2 > 0.0 && d2 <= 10.0)) {
        snprintf(msg, len, "diameters %g and %g: must be in (0, 10]", d1, d2);
        return BG_EINVAL;
    }
    bg_params p;
    bg_params_init(&p);
    p.N = 2;
    p.Q = Q;
    p.dt = dt;
    p.alpha = alpha;
    const double dij = 0.5 * (d1 + d2), v0 = 0.01, gap = 0.02 * dij;
    const double m1 = 0.5 * BG_PI * d1 * d1, m2 = 0.5 * BG_PI * d2 * d2;
    /* centre of mass at rest, approaching at v0 */
    double x[2] = {-0.5 * dij - gap, 0.5 * dij + gap}, y[2] = {0.0, 0.0};
    double vx[2] = {v0 * m2 / (m1 + m2), -v0 * m1 / (m1 + m2)}, vy[2] = {0.0, 0.0};
    double d[2] = {d1, d2};
    bg_system *s;
    bg_status st = bg_system_create_state(&p, 10.0 * (d1 + d2 + 1.0), 0.0, x, y, vx, vy, d,
                                          &s, msg, len);
    if (st != BG_OK)
        return st;

    /* overlap h = d_ij - r, located between steps by linear interpolation;
     * a and b: the slots of disks 0 and 1 (rebuilds may swap them) */
    int a = s->id[0] == 0 ? 0 : 1, b = 1 - a;
    double h_prev = dij - (s->x[b] - s->x[a]), t_prev = 0.0, t_in = NAN, t_out = NAN;
    const double t_max = 20.0 * (gap / v0 + bg_collide_duration(d1, d2, INFINITY)) + 200.0;
    if (!(t_max / s->dt <= BG_COLLIDE_MAX_STEPS)) {
        snprintf(msg, len, "Q = %g with dt = %g would take %.3g steps to follow the collision; "
                 "at most %.0e: give a larger dt, or a Q nearer 1", Q, s->dt, t_max / s->dt,
                 BG_COLLIDE_MAX_STEPS);
        bg_system_destroy(s);
        return BG_EINVAL;
    }
    while (st == BG_OK && s->time < t_max && isnan(t_out)) {
        st = bg_integrate(s, 1);
        a = s->id[0] == 0 ? 0 : 1;
        b = 1 - a;
        double h = dij - (s->x[b] - s->x[a]);
        double t_cross = t_prev + (s->time - t_prev) * h_prev / (h_prev - h);
        if (h_prev <= 0.0 && h > 0.0)
            t_in = t_cross;
        else if (h_prev > 0.0 && h <= 0.0 && !isnan(t_in))
            t_out = t_cross;
        h_prev = h;
        t_prev = s->time;
    }
    if (st != BG_OK) {
        snprintf(msg, len, "%s", bg_system_error(s));
    } else {
        out->e = fmax(0.0, (s->vx[b] - s->vx[a]) / v0);  /* approach was -v0 */
        out->duration = isnan(t_out) ? INFINITY : t_out - t_in;
        if (isnan(t_out))
            out->e = 0.0;
    }
    bg_system_destroy(s);
    return st;
}
