/* system.c — creating, copying and reconfiguring a sheared system. */
#include "system.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "integrate.h"

/* Each per-disk array, for allocation and copying in one place. */
#define FOR_EACH_ARRAY(X) X(x) X(y) X(vx) X(vy) X(ax) X(ay) X(vpx) X(vpy) \
                          X(fx) X(fy) X(rad) X(mass) X(inv_mass) X(id) X(scratch) X(spare)

static bg_system *alloc_system(int N)
{
    bg_system *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->N = N;
    int ok = 1;
#define ALLOC(a) ok = ok && (s->a = malloc((size_t)N * sizeof *s->a)) != NULL;
    FOR_EACH_ARRAY(ALLOC)
#undef ALLOC
    if (!ok) {
        bg_system_destroy(s);
        return NULL;
    }
    return s;
}

void bg_system_destroy(bg_system *s)
{
    if (!s)
        return;
#define FREE(a) free(s->a);
    FOR_EACH_ARRAY(FREE)
#undef FREE
    bg_neighbors_free(&s->nb);
    free(s);
}

const char *bg_system_error(const bg_system *s)
{
    return s->error;
}

double bg_system_phi(const bg_system *s)
{
    double area = 0.0;
    for (int i = 0; i < s->N; i++)
        area += BG_PI * s->rad[i] * s->rad[i];
    return area / (s->box.L * s->box.L);
}

/* Common tail of both creators: masses, the clock, the list, a(0). */
static bg_status finish(bg_system *s, const bg_params *p, double strain, char *msg, size_t len)
{
    s->params = *p;
    s->dissipation = &bg_dissipation_cdn;
    s->kd = s->dissipation->pair_damping(p->Q);
    s->dt = bg_params_step(p);
    s->strain = strain;
    s->box.offset = strain * s->box.L;
    double d_max = 0.0;
    for (int i = 0; i < s->N; i++) {
        double d = 2.0 * s->rad[i];
        s->mass[i] = 0.5 * BG_PI * d * d;
        s->inv_mass[i] = 1.0 / s->mass[i];
        d_max = fmax(d_max, d);
    }
    bg_status st = bg_neighbors_init(&s->nb, s->N, s->box.L, d_max, p->skin);
    if (st == BG_EBOX && msg)
        snprintf(msg, len, "box side L = %g is too small: it must be at least "
                 "3 (d_max + skin) = %g (more disks, or a smaller skin)",
                 s->box.L, 3.0 * (d_max + p->skin));
    if (st == BG_OK)
        st = bg_integrate_rebuild(s);
    if (st == BG_OK)
        bg_integrate_accelerations(s);
    if (st == BG_ENOMEM && msg)
        snprintf(msg, len, "out of memory for %d disks", s->N);
    return st;
}

bg_status bg_system_create(const bg_params *p, bg_system **out, char *msg, size_t len)
{
    char scratch[256];
    *out = NULL;
    if (!msg) {
        msg = scratch;
        len = sizeof scratch;
    }
    bg_status st = bg_params_check(p, msg, len);
    if (st != BG_OK)
        return st;
    bg_system *s = alloc_system(p->N);
    if (!s) {
        snprintf(msg, len, "out of memory for %d disks", p->N);
        return BG_ENOMEM;
    }
    const double L = bg_params_box_side(p->N, p->ratio, p->phi);
    s->box.L = L;
    bg_rng_seed(&s->rng, p->seed);
    for (int i = 0; i < p->N; i++) {
        s->x[i] = (bg_rng_uniform(&s->rng) - 0.5) * L;
        s->y[i] = (bg_rng_uniform(&s->rng) - 0.5) * L;
        s->vx[i] = p->rate * s->y[i];
        s->vy[i] = 0.0;
        s->rad[i] = i < p->N / 2 ? 0.5 : 0.5 * p->ratio;
        s->id[i] = i;
    }
    st = finish(s, p, 0.0, msg, len);
    if (st != BG_OK) {
        bg_system_destroy(s);
        return st;
    }
    *out = s;
    return BG_OK;
}

bg_status bg_system_create_state(const bg_params *p, double L, double strain,
                                 const double *x, const double *y,
                                 const double *vx, const double *vy,
                                 const double *diameter,
                                 bg_system **out, char *msg, size_t len)
{
    char scratch[256];
    *out = NULL;
    if (!msg) {
        msg = scratch;
        len = sizeof scratch;
    }
    bg_params q = *p;
    q.phi = 0.5;  /* checked below from the state itself */
    bg_status st = bg_params_check(&q, msg, len);
    if (st != BG_OK)
        return st;
    if (!(L > 0.0 && isfinite(L))) {
        snprintf(msg, len, "box side L = %g: must be finite and > 0", L);
        return BG_EINVAL;
    }
    if (!isfinite(strain)) {
        snprintf(msg, len, "strain = %g: must be finite", strain);
        return BG_EINVAL;
    }
    for (int i = 0; i < p->N; i++) {
        if (!(isfinite(x[i]) && isfinite(y[i]) && (!vx || isfinite(vx[i]))
              && (!vy || isfinite(vy[i])))) {
            snprintf(msg, len, "disk %d: position or velocity is not finite", i);
            return BG_EINVAL;
        }
        if (!(diameter[i] > 0.0 && diameter[i] < 0.25 * L)) {
            snprintf(msg, len, "disk %d: diameter %g must be in (0, L/4)", i, diameter[i]);
            return BG_EINVAL;
        }
    }
    bg_system *s = alloc_system(p->N);
    if (!s) {
        snprintf(msg, len, "out of memory for %d disks", p->N);
        return BG_ENOMEM;
    }
    s->box.L = L;
    bg_rng_seed(&s->rng, p->seed);
    for (int i = 0; i < p->N; i++) {
        s->x[i] = x[i];
        s->y[i] = y[i];
        s->vx[i] = vx ? vx[i] : p->rate * y[i];
        s->vy[i] = vy ? vy[i] : 0.0;
        s->rad[i] = 0.5 * diameter[i];
        s->id[i] = i;
    }
    st = finish(s, p, strain, msg, len);
    if (st != BG_OK) {
        bg_system_destroy(s);
        return st;
    }
    s->params.phi = bg_system_phi(s);
    *out = s;
    return BG_OK;
}

bg_status bg_system_copy(const bg_system *s, bg_system **out)
{
    *out = NULL;
    bg_system *c = alloc_system(s->N);
    if (!c)
        return BG_ENOMEM;
    /* keep c's arrays, take everything else from s */
    bg_system tmp = *c;
    *c = *s;
#define KEEP(a) c->a = tmp.a; memcpy(c->a, s->a, (size_t)s->N * sizeof *c->a);
    FOR_EACH_ARRAY(KEEP)
#undef KEEP
    if (bg_neighbors_copy(&c->nb, &s->nb) != BG_OK) {
        memset(&c->nb, 0, sizeof c->nb);
        bg_system_destroy(c);
        return BG_ENOMEM;
    }
    *out = c;
    return BG_OK;
}

bg_status bg_system_set_rate(bg_system *s, double rate)
{
    if (!(rate >= 0.0 && isfinite(rate))) {
        snprintf(s->error, sizeof s->error,
                 "rate = %g: the strain rate must be finite and >= 0", rate);
        return BG_EINVAL;
    }
    const double old = s->params.rate;
    const double scale = old > 0.0 && rate > 0.0 ? rate / old : 1.0;
    for (int i = 0; i < s->N; i++) {
        double dvx = s->vx[i] - old * s->y[i];
        s->vx[i] = rate * s->y[i] + scale * dvx;
        s->vy[i] *= scale;
    }
    s->params.rate = rate;
    bg_integrate_accelerations(s);
    return BG_OK;
}

bg_status bg_system_set_Q(bg_system *s, double Q)
{
    bg_params q = s->params;
    q.Q = Q;
    bg_status st = bg_params_check(&q, s->error, sizeof s->error);
    if (st != BG_OK)
        return st;
    s->params.Q = Q;
    s->kd = s->dissipation->pair_damping(Q);
    s->dt = bg_params_step(&s->params);
    bg_integrate_accelerations(s);
    return BG_OK;
}

bg_status bg_system_set_dt(bg_system *s, double dt)
{
    bg_params q = s->params;
    q.dt = dt;
    bg_status st = bg_params_check(&q, s->error, sizeof s->error);
    if (st != BG_OK)
        return st;
    s->params.dt = dt;
    s->dt = bg_params_step(&s->params);
    return BG_OK;
}

bg_status bg_system_set_velocities(bg_system *s, const double *vx, const double *vy)
{
    for (int i = 0; i < s->N; i++)
        if (!(isfinite(vx[i]) && isfinite(vy[i]))) {
            snprintf(s->error, sizeof s->error, "velocity of disk %d is not finite", i);
            return BG_EINVAL;
        }
    /* the velocities given belong to the wrapped positions: wrap first */
    bg_box_reduce(&s->box);
    for (int i = 0; i < s->N; i++) {
        double ignored = 0.0;
        bg_box_wrap(&s->box, s->params.rate, &s->x[i], &s->y[i], &ignored);
        s->vx[i] = vx[s->id[i]];
        s->vy[i] = vy[s->id[i]];
    }
    bg_status st = bg_integrate_rebuild(s);
    if (st != BG_OK)
        return st;
    bg_integrate_accelerations(s);
    return BG_OK;
}

void bg_system_track_events(bg_system *s, int on)
{
    if (on && !s->events.tracking) {
        /* mark the contacts present now as ongoing, start unknown */
        double sx[9], sy[9], svx[9];
        bg_neighbors_shifts(&s->box, s->params.rate, sx, sy, svx);
        for (int i = 0; i < s->N; i++)
            for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
                int32_t j = s->nb.j[k];
                int c = s->nb.image[k];
                double dx = s->x[i] - s->x[j] + sx[c], dy = s->y[i] - s->y[j] + sy[c];
                double dij = s->rad[i] + s->rad[j];
                s->nb.contact[k] = dx * dx + dy * dy < dij * dij;
                s->nb.since[k] = NAN;
            }
    }
    s->events.tracking = on;
}

void bg_system_state(const bg_system *s, double *x, double *y, double *vx, double *vy)
{
    bg_box box = s->box;
    bg_box_reduce(&box);
    for (int i = 0; i < s->N; i++) {
        double xi = s->x[i], yi = s->y[i], vxi = s->vx[i];
        bg_box_wrap(&box, s->params.rate, &xi, &yi, &vxi);
        const int32_t k = s->id[i];
        if (x) x[k] = xi;
        if (y) y[k] = yi;
        if (vx) vx[k] = vxi;
        if (vy) vy[k] = s->vy[i];
    }
}

void bg_system_diameters(const bg_system *s, double *d)
{
    for (int i = 0; i < s->N; i++)
        d[s->id[i]] = 2.0 * s->rad[i];
}

