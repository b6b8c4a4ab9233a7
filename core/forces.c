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
 * which fixes the order of summation of every disk's force. */
#include "forces.h"

#include <string.h>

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
    if (harmonic && !track)
        pair_loop(s, vx, vy, 1, 0);
    else if (harmonic)
        pair_loop(s, vx, vy, 1, 1);
    else if (!track)
        pair_loop(s, vx, vy, 0, 0);
    else
        pair_loop(s, vx, vy, 0, 1);
}
