/* near.c — filtering the near list from the Verlet list (near.h). */
#include "near.h"

#include <math.h>
#include "clones.h"
#include "contact.h"
#include "neighbors.h"

void bg_near_step(bg_near *near, double move, double dgamma)
{
    near->path += move;
    near->dgamma += dgamma;
    near->steps++;
}

/* A list that ran out by itself (not by a rebuild of the Verlet list)
 * lasted near->steps: widen or narrow the skin for the next one. */
static void adapt_skin(bg_neighbors *nb)
{
    bg_near *near = &nb->near;
    if (near->of_rebuild != nb->rebuilds)
        return;
    if (near->steps < BG_NEAR_STEPS_MIN)
        near->skin = fmin(2.0 * near->skin, nb->skin);
    else if (near->steps > BG_NEAR_STEPS_MAX)
        near->skin = fmax(0.5 * near->skin, BG_NEAR_SKIN_LEAST * BG_NEAR_SKIN);
}

int bg_near_current(const bg_neighbors *nb)
{
    const bg_near *near = &nb->near;
    if (near->of_rebuild != nb->rebuilds)
        return 0;
    const double g = fabs(near->dgamma), stretch = sqrt(1.0 + 0.25 * g * g) - 0.5 * g;
    const double d_max = nb->reach - nb->skin;
    const double shrink = 1.0 - stretch * near->scale;
    return 2.0 * near->path * (1.0 + g) + shrink * (d_max + near->skin) < near->skin;
}

/* The pairs of rows of nb's Verlet list that are near, into the near
 * list; with `history` (friction) a pair with a tangential spring counts
 * as in contact, so that the force loop sees its contact end and clears
 * it (friction.h). A compile-time variant: the frictionless filter is as
 * it was. */
BG_INLINE int32_t filter_rows(bg_neighbors *nb, const double *x, const double *y,
                              const double *restrict kx, const double *restrict ky,
                              const double *restrict d2, const double *restrict reach2,
                              const int history)
{
    bg_near *near = &nb->near;
    const int classed = nb->classes > 0;
    uint64_t *restrict packed = near->packed;
    int32_t *restrict pair = near->pair;
    int32_t m = 0;
    for (int32_t i = 0; i < nb->N; i++) {
        near->start[i] = m;
        for (int32_t k = nb->start[i]; k < nb->start[i + 1]; k++) {
            const uint64_t q = nb->packed[k];
            const int32_t j = bg_pair_j(q);
            const int kind = bg_pair_kind(q);
            const double dx = x[i] - x[j] + kx[kind], dy = y[i] - y[j] + ky[kind];
            const double r2 = dx * dx + dy * dy;
            double touch2 = d2[kind], far2 = reach2[kind];
            if (!classed) {
                const double reach = sqrt(nb->dij2[k]) + near->skin;
                touch2 = nb->dij2[k];
                far2 = reach * reach;
            }
            /* written always, kept or overwritten: no branch to mispredict;
             * hinted if touching, or in contact (forces.c) */
            const int in_contact = (nb->contact[k] != 0)
                                   | (history && bg_neighbors_has_history(nb, (size_t)k));
            packed[m] = bg_touching(r2, touch2) | in_contact ? q | BG_PAIR_HINT : q;
            pair[m] = k;
            m += (r2 < far2) | in_contact;
        }
    }
    return m;
}

/* The variant with history apart, so that the frictionless filter is
 * compiled as it was. */
__attribute__((noinline)) static int32_t filter_history(
    bg_neighbors *nb, const double *x, const double *y, const double *kx, const double *ky,
    const double *d2, const double *reach2)
{
    return filter_rows(nb, x, y, kx, ky, d2, reach2, 1);
}

void bg_near_filter(bg_neighbors *nb, const bg_box *box, const double *x, const double *y)
{
    bg_near *near = &nb->near;
    adapt_skin(nb);
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(box, 0.0, sx, sy, svx);
    /* by kind (neighbors.h): shifts, and d_ij^2 and (d_ij + skin)^2 when
     * the disks have classes; else those come per pair */
    double kx[BG_PAIR_KINDS], ky[BG_PAIR_KINDS], d2[BG_PAIR_KINDS], reach2[BG_PAIR_KINDS];
    for (int kind = 0; kind < BG_PAIR_KINDS; kind++) {
        const int cls = kind % BG_PAIR_CLASSES;
        const double reach = nb->class_d[cls] + near->skin;
        kx[kind] = sx[kind / BG_PAIR_CLASSES];
        ky[kind] = sy[kind / BG_PAIR_CLASSES];
        d2[kind] = nb->class_d2[cls];
        reach2[kind] = reach * reach;
    }
    const int32_t m = nb->history ? filter_history(nb, x, y, kx, ky, d2, reach2)
                                  : filter_rows(nb, x, y, kx, ky, d2, reach2, 0);
    near->start[nb->N] = m;
    near->npairs = (size_t)m;
    near->path = 0.0;
    near->dgamma = 0.0;
    near->scale = 1.0;
    near->steps = 0;
    near->of_rebuild = nb->rebuilds;
    near->filters++;
}
