/* forces.c — contact forces over the Verlet list.
 *
 * For each listed pair (i, j) with the image shift of its code,
 *   r_ij = r_i - r_j + s,  touching when |r_ij| < d_ij = rad_i + rad_j,
 *   f_ij = [ (1/d_ij) xi^(alpha-1) - k_d (v_ij . r_hat) ] r_hat,  xi = 1 - r/d_ij
 * added to i and subtracted from j (Newton's third law, exactly).
 *
 * Speed: at the densities of interest there are about two listed pairs and
 * a quarter of a contact per disk, so the loop is the pair test; the force
 * law and event tracking are compile-time variants of one loop, so that
 * the plain variant carries no trace of the others. Rows are sorted by j,
 * which fixes the order of summation of every disk's force.
 *
 * With threads (OpenMP), the same sums in the same order: pass 1 computes
 * each pair's force once into a per-pair array (rows split among the
 * threads), pass 2 lets every disk sum its own pairs, first those where it
 * is j (in increasing pair order, subtracted), then its own row (added,
 * into a sum of its own): exactly the operations of the serial loop, so
 * the results are bit for bit the same for any number of threads. Contact
 * events are recorded in pair order afterwards, for the same reason. */
#include "forces.h"

#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

/* Per-pair scratch of the threaded loop, sized to the list. */
struct bg_pair_scratch {
    size_t cap;              /* pairs */
    double *fx, *fy;         /* force on i from pair k */
    uint8_t *touch;          /* pair k in contact this step */
    uint8_t *event;          /* 0, or 1: contact starts, 2: it ends */
    double *ev;              /* 5 per pair: dx, dy, dvx, dvy, duration */
    int32_t *col_start;      /* N + 1: pairs where a disk is j, by disk... */
    int32_t *col_pair;       /* ...in increasing pair order */
    int64_t built;           /* the rebuild the columns belong to (-1: none) */
    int N;
};

void bg_forces_free(bg_system *s)
{
    bg_pair_scratch *p = s->pairs;
    if (!p)
        return;
    free(p->fx);
    free(p->fy);
    free(p->touch);
    free(p->event);
    free(p->ev);
    free(p->col_start);
    free(p->col_pair);
    free(p);
    s->pairs = NULL;
}

/* Sizes the scratch to the list and indexes its columns after a rebuild;
 * 0 when out of memory (the caller falls back to the serial loop). */
static int prepare(bg_system *s)
{
    const size_t np = s->nb.npairs;
    const int N = s->N;
    bg_pair_scratch *p = s->pairs;
    if (!p) {
        p = s->pairs = calloc(1, sizeof *p);
        if (!p)
            return 0;
        p->built = -1;
    }
    if (p->cap < np || p->N != N) {
        size_t cap = np + np / 4 + 64;
        free(p->fx); free(p->fy); free(p->touch); free(p->event); free(p->ev);
        free(p->col_start); free(p->col_pair);
        p->fx = malloc(cap * sizeof *p->fx);
        p->fy = malloc(cap * sizeof *p->fy);
        p->touch = malloc(cap);
        p->event = calloc(cap, 1);
        p->ev = malloc(5 * cap * sizeof *p->ev);
        p->col_start = malloc(((size_t)N + 1) * sizeof *p->col_start);
        p->col_pair = malloc(cap * sizeof *p->col_pair);
        p->cap = cap;
        p->N = N;
        p->built = -1;
        if (!p->fx || !p->fy || !p->touch || !p->event || !p->ev || !p->col_start
            || !p->col_pair) {
            bg_forces_free(s);
            return 0;
        }
    }
    if (p->built != s->nb.rebuilds) {  /* counting sort of the pairs by j */
        int32_t *cs = p->col_start;
        memset(cs, 0, ((size_t)N + 1) * sizeof *cs);
        for (size_t k = 0; k < np; k++)
            cs[s->nb.j[k] + 1]++;
        for (int i = 0; i < N; i++)
            cs[i + 1] += cs[i];
        for (size_t k = 0; k < np; k++)
            p->col_pair[cs[s->nb.j[k]]++] = (int32_t)k;
        for (int i = N; i > 0; i--)
            cs[i] = cs[i - 1];
        cs[0] = 0;
        memset(p->event, 0, np);
        p->built = s->nb.rebuilds;
    }
    return 1;
}

/* Pass 1 for rows [a, b): each pair's force, contact flags, events. */
static inline void pair_forces(bg_system *s, bg_pair_scratch *p, const double *restrict vx,
                               const double *restrict vy, int a, int b, const double *sx,
                               const double *sy, const double *svx, const int harmonic,
                               const int track)
{
    const double alpha = s->params.alpha, kd = s->kd, now = s->time;
    const double *restrict x = s->x, *restrict y = s->y, *restrict rad = s->rad;
    const int32_t *restrict start = s->nb.start, *restrict nbr = s->nb.j;
    const uint8_t *restrict image = s->nb.image;
    uint8_t *restrict contact = s->nb.contact, *restrict touch = p->touch;
    double *restrict since = s->nb.since, *restrict pfx = p->fx, *restrict pfy = p->fy;
    for (int i = a; i < b; i++) {
        const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], ri = rad[i];
        for (int32_t k = start[i]; k < start[i + 1]; k++) {
            const int32_t j = nbr[k];
            const int c = image[k];
            const double dx = xi - x[j] + sx[c], dy = yi - y[j] + sy[c];
            const double dij = ri + rad[j], r2 = dx * dx + dy * dy;
            touch[k] = r2 < dij * dij;
            if (touch[k]) {
                const double r = sqrt(r2), nx = dx / r, ny = dy / r;
                const double overlap = 1.0 - r / dij;
                const double fel = harmonic ? overlap / dij : bg_elastic_force(alpha, overlap, dij);
                const double dvx = vxi - vx[j] + svx[c], dvy = vyi - vy[j];
                const double fn = fel - kd * (dvx * nx + dvy * ny);
                pfx[k] = fn * nx;
                pfy[k] = fn * ny;
                if (track && !contact[k]) {
                    contact[k] = 1;
                    since[k] = now;
                    p->event[k] = 1;
                    double *e = &p->ev[5 * (size_t)k];
                    e[0] = dx; e[1] = dy; e[2] = dvx; e[3] = dvy;
                }
            } else if (track && contact[k]) {
                contact[k] = 0;
                p->event[k] = 2;
                double *e = &p->ev[5 * (size_t)k];
                e[0] = dx; e[1] = dy; e[2] = vxi - vx[j] + svx[c]; e[3] = vyi - vy[j];
                e[4] = now - since[k];
            }
        }
    }
}

/* Pass 2 for disks [a, b): as the serial loop sums them (see above). */
static void disk_sums(bg_system *s, const bg_pair_scratch *p, int a, int b)
{
    const int32_t *restrict start = s->nb.start, *restrict cs = p->col_start,
                  *restrict cp = p->col_pair;
    const uint8_t *restrict touch = p->touch;
    const double *restrict pfx = p->fx, *restrict pfy = p->fy;
    for (int i = a; i < b; i++) {
        double fx = 0.0, fy = 0.0, fxi = 0.0, fyi = 0.0;
        for (int32_t m = cs[i]; m < cs[i + 1]; m++) {
            const int32_t k = cp[m];
            if (touch[k]) {
                fx -= pfx[k];
                fy -= pfy[k];
            }
        }
        for (int32_t k = start[i]; k < start[i + 1]; k++)
            if (touch[k]) {
                fxi += pfx[k];
                fyi += pfy[k];
            }
        s->fx[i] = fx + fxi;
        s->fy[i] = fy + fyi;
    }
}

/* The events of this step, in pair order, as the serial loop records them. */
static void record_events(bg_system *s, bg_pair_scratch *p)
{
    const size_t np = s->nb.npairs;
    for (size_t k = 0; k < np; k++) {
        if (!p->event[k])
            continue;
        const double *e = &p->ev[5 * k];
        if (p->event[k] == 1)
            bg_events_start(&s->events, e[0], e[1], e[2], e[3]);
        else
            bg_events_end(&s->events, e[0], e[1], e[2], e[3], e[4]);
        p->event[k] = 0;
    }
}

static void threaded(bg_system *s, const double *vx, const double *vy, const int harmonic,
                     const int track)
{
    bg_pair_scratch *p = s->pairs;
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, s->params.rate, sx, sy, svx);
    const int N = s->N;
#ifdef _OPENMP
#pragma omp parallel num_threads(s->threads)
#endif
    {
#ifdef _OPENMP
        const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
        const int t = 0, nt = 1;
#endif
        /* equal shares of rows (disks are in cell order, so of space) */
        const int a = (int)((int64_t)N * t / nt), b = (int)((int64_t)N * (t + 1) / nt);
        if (harmonic && !track)
            pair_forces(s, p, vx, vy, a, b, sx, sy, svx, 1, 0);
        else if (harmonic)
            pair_forces(s, p, vx, vy, a, b, sx, sy, svx, 1, 1);
        else
            pair_forces(s, p, vx, vy, a, b, sx, sy, svx, 0, track);
#ifdef _OPENMP
#pragma omp barrier
#endif
        disk_sums(s, p, a, b);
    }
    if (track)
        record_events(s, p);
}

static inline void pair_loop(bg_system *s, const double *restrict vx, const double *restrict vy,
                             const int harmonic, const int track)
{
    const int N = s->N;
    const double alpha = s->params.alpha, kd = s->kd, now = s->time;
    const double *restrict x = s->x, *restrict y = s->y, *restrict rad = s->rad;
    double *restrict fx = s->fx, *restrict fy = s->fy;
    const int32_t *restrict start = s->nb.start, *restrict nbr = s->nb.j;
    const uint8_t *restrict image = s->nb.image;
    uint8_t *restrict contact = s->nb.contact;
    double *restrict since = s->nb.since;
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, s->params.rate, sx, sy, svx);

    memset(fx, 0, (size_t)N * sizeof *fx);
    memset(fy, 0, (size_t)N * sizeof *fy);
    for (int i = 0; i < N; i++) {
        const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], ri = rad[i];
        double fxi = 0.0, fyi = 0.0;
        for (int32_t k = start[i]; k < start[i + 1]; k++) {
            const int32_t j = nbr[k];
            const int c = image[k];
            const double dx = xi - x[j] + sx[c], dy = yi - y[j] + sy[c];
            const double dij = ri + rad[j], r2 = dx * dx + dy * dy;
            if (r2 < dij * dij) {
                const double r = sqrt(r2), nx = dx / r, ny = dy / r;
                const double overlap = 1.0 - r / dij;
                const double fel = harmonic ? overlap / dij : bg_elastic_force(alpha, overlap, dij);
                const double dvx = vxi - vx[j] + svx[c], dvy = vyi - vy[j];
                const double fn = fel - kd * (dvx * nx + dvy * ny);
                fxi += fn * nx;
                fyi += fn * ny;
                fx[j] -= fn * nx;
                fy[j] -= fn * ny;
                if (track && !contact[k]) {
                    contact[k] = 1;
                    since[k] = now;
                    bg_events_start(&s->events, dx, dy, dvx, dvy);
                }
            } else if (track && contact[k]) {
                contact[k] = 0;
                bg_events_end(&s->events, dx, dy, vxi - vx[j] + svx[c], vyi - vy[j],
                              now - since[k]);
            }
        }
        fx[i] += fxi;
        fy[i] += fyi;
    }
}

void bg_forces_compute(bg_system *s, const double *vx, const double *vy)
{
    const int harmonic = s->params.alpha == 2.0, track = s->events.tracking;
    if (s->threads > 1 && prepare(s))
        threaded(s, vx, vy, harmonic, track);
    else if (harmonic && !track)
        pair_loop(s, vx, vy, 1, 0);
    else if (harmonic)
        pair_loop(s, vx, vy, 1, 1);
    else if (!track)
        pair_loop(s, vx, vy, 0, 0);
    else
        pair_loop(s, vx, vy, 0, 1);
}
