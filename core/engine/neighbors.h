/* neighbors.h — cell list and Verlet list under Lees–Edwards shear.
 *
 * The list holds every pair closer than d_ij + skin at the last rebuild,
 * once (row i holds j > i, ascending j), with the Lees–Edwards image of j
 * that was nearest then. Between rebuilds the disks are not wrapped, so a
 * pair keeps its image and its separation is
 *   r_ij = r_i - r_j + (-m L - n offset(t), -n L),
 * the offset growing with strain; bg_neighbors_shifts gives those
 * shifts per image code.
 *
 * When to rebuild (accounting for the images' drift with strain): let
 * u_i = r_i(t) - r_i(0) - dgamma y_i(0) x_hat be the non-affine displacement
 * since the rebuild. Then r_ij(t) = S r_ij(0) + u_i - u_j with S the shear
 * by dgamma, whose smallest stretch is s = sqrt(1 + dgamma^2/4) - |dgamma|/2.
 * A pair not listed (|r_ij(0)| >= d_ij + skin) cannot touch while
 *   2 max|u| + (1 - s k)(d_max + skin) < skin,
 * k the barostat's scaling of the box since the rebuild (1 at constant
 * volume; bg_neighbors_rescale), and that is the test. A lab-frame rule would count the affine flow
 * (up to rate L/2 at the box edge) as motion and rebuild far more often.
 *
 * Each pair carries a payload that survives rebuilds: whether it was in
 * contact at the last step, and since when (used by forces.c to date
 * events); with friction also its tangential spring (friction.h). */
#ifndef BG_NEIGHBORS_H
#define BG_NEIGHBORS_H

#include <stddef.h>
#include <stdint.h>
#include "box.h"
#include <bagnold/status.h>

#define BG_PAIR_RADII 2                                      /* distinct radii */
#define BG_PAIR_CLASSES (BG_PAIR_RADII * (BG_PAIR_RADII + 1) / 2) /* pairs of them */

/* The near list's data, a part of the Verlet list's: its rule and its
 * filter are near.h's. */
/* The near list's skin, in d_s, at the start. At N = 1024, phi = 0.8,
 * Q = 1, rate 1e-4 it holds 1.7 pairs per disk (2.6 in the Verlet list)
 * and lasts some 30 steps. Filtering costs about as much as 2-3 steps of
 * the force loop, so a list that lasts too few steps is worse than none:
 * the skin doubles when one lasts fewer than BG_NEAR_STEPS_MIN steps and
 * halves when one lasts more than BG_NEAR_STEPS_MAX, between
 * BG_NEAR_SKIN_LEAST of this and the Verlet list's skin. (The time is flat
 * within a factor 4 of the best skin at N = 1024 and 16384.) */
#define BG_NEAR_SKIN 0.02
/* At the paper's rates the disks move so little that a quarter of the skin
 * (the old floor) lasted 440 steps at 1e-5: down to a hundredth it lasts
 * 40, and holds 1.13 pairs per disk where it held 1.46 (N = 1024, phi =
 * 0.80, Q = 1; at phi 0.78, Q = 500: 0.02 where 0.29). Inelastic disks at
 * slow rates keep a pair per disk within 1e-4 of touching, so a thinner
 * skin gains little more. */
#define BG_NEAR_SKIN_LEAST 0.01

typedef struct bg_near {
    double skin;
    int32_t *start;      /* N + 1 row starts */
    uint64_t *packed;    /* the pairs' words (neighbors.h), hints up to date */
    int32_t *pair;       /* each pair's index in the Verlet list (its payload) */
    size_t npairs;
    double path;         /* P since the filter */
    double dgamma;       /* strain since the filter */
    double scale;        /* the box's affine rescaling since the filter (neighbors.h) */
    int64_t steps;       /* steps since the filter */
    int64_t of_rebuild;  /* the Verlet list's rebuild it was filtered from (-1: none) */
    int64_t filters;     /* filters so far: each makes a new list */
} bg_near;

typedef struct bg_neighbors {
    int N;
    double skin;
    double reach;        /* d_max + skin: the largest listed distance */
    /* the pair list, CSR */
    int32_t *start;      /* N + 1 row starts */
    int32_t *j;          /* partner of each pair */
    uint8_t *image;      /* image code (m + 1) * 3 + (n + 1) */
    /* the same pairs as the force loop reads them, one load instead of
     * five: i | j << 28 | hint << 58 | kind << 59, kind = 3 image + class.
     * The hint is whether the pair touched when the force loop last saw it
     * (forces.c), a guess that never changes a result. The class names the
     * pair's two radii when the disks have at most BG_PAIR_RADII distinct
     * ones (the bidisperse model): then d_ij, d_ij^2 and 1/d_ij come from
     * the small tables below, else (class 0) from dij2[] and the radii.
     * Both give the same bits. The force loop reads the near list's copy
     * of the words (near.h), which has hints; these have none. */
    uint64_t *packed;
    double *dij2;
    int classes;         /* pair classes in the tables; 0: too many radii */
    double class_d[BG_PAIR_CLASSES], class_d2[BG_PAIR_CLASSES], class_inv_d[BG_PAIR_CLASSES];
    bg_near near;        /* the pairs that may touch soon (near.h) */
    uint8_t *contact;    /* payload: in contact at the last step */
    double *since;       /* payload: time the contact began (NaN: unknown) */
    /* payload with friction only (NULL without, bg_neighbors_keep_history):
     * the tangential spring's elongation of pair (i, j), i's contact point
     * relative to j's, and the energy its Coulomb limit took at the last
     * step; and the rolling spring's elongation along t_hat (friction.h) */
    double *xi_x, *xi_y, *slip, *roll;
    int history;
    size_t npairs, capacity;
    /* the cell grid */
    int nc;              /* cells per side, >= 3 */
    double cw;           /* cell width >= reach */
    int32_t *cell_start; /* nc * nc + 1 */
    size_t cells_allocated;  /* cells cell_start has room for */
    int32_t *cell_item;  /* disks sorted by cell */
    int32_t *cell_of;    /* cell of each disk */
    /* reference state of the last rebuild */
    double *x0, *y0;
    double dgamma;       /* strain since the last rebuild */
    double scale;        /* the box's scaling since the last rebuild (1: none); the
                          * reference positions are x0, y0 times it */
    double built_L;      /* the box side at the last rebuild, which made the grid */
    int64_t rebuilds;
    /* the last exact rebuild test (bg_neighbors_may_be_stale) */
    double checked_u;       /* max |u| then (infinite: none since the list was made) */
    double checked_dgamma;  /* dgamma then */
    double checked_path;    /* sum since then of each step's largest move */
    int64_t checked_steps;  /* steps since then */
} bg_neighbors;

/* Allocates a list for N disks with the given skin and largest diameter,
 * in a box of side L. Fails with BG_EBOX when L < 3 (d_max + skin). */
bg_status bg_neighbors_init(bg_neighbors *nb, int N, double L, double d_max, double skin);

/* Gives each pair the friction's payload (xi_x, xi_y, slip, roll), zero, kept
 * through rebuilds and copies from now on. */
bg_status bg_neighbors_keep_history(bg_neighbors *nb);

/* Whether pair k carries a tangential or rolling spring or its last step's loss. */
static inline int bg_neighbors_has_history(const bg_neighbors *nb, size_t k)
{
    return nb->xi_x[k] != 0.0 || nb->xi_y[k] != 0.0 || nb->slip[k] != 0.0 || nb->roll[k] != 0.0;
}

/* Frees what init allocated; safe on a zeroed or half-built struct. */
void bg_neighbors_free(bg_neighbors *nb);

/* Deep copy into an uninitialised dst. */
bg_status bg_neighbors_copy(bg_neighbors *dst, const bg_neighbors *src);

/* Makes room for at least cap pairs. */
bg_status bg_neighbors_reserve(bg_neighbors *nb, size_t cap);

/* Rebuilds the list for wrapped positions (x, y), an offset reduced to
 * [-L/2, L/2) (bg_box_reduce) and radii rad, keeping the payload of
 * pairs that stay listed; resets the reference state.
 * renumber, if not NULL, maps each disk's index at the last build to its
 * index now (the caller has reordered the disks in between). */
bg_status bg_neighbors_build(bg_neighbors *nb, const bg_box *box, const double *x,
                             const double *y, const double *rad, const int32_t *renumber);

/* Fills packed[], dij2[] and the class tables from start, j, image and
 * the radii (a build does it; a list set by other means, e.g. from a
 * stored state, needs it). */
void bg_neighbors_pack(bg_neighbors *nb, const double *rad);

/* The parts of packed pair word q. */
#define BG_PAIR_HINT ((uint64_t)1 << 58)
#define BG_PAIR_KINDS (9 * BG_PAIR_CLASSES)
static inline int32_t bg_pair_i(uint64_t q) { return (int32_t)(q & 0x0fffffffu); }
static inline int32_t bg_pair_j(uint64_t q) { return (int32_t)((q >> 28) & 0x0fffffffu); }
static inline int bg_pair_hint(uint64_t q) { return (q & BG_PAIR_HINT) != 0; }
static inline int bg_pair_kind(uint64_t q) { return (int)(q >> 59); }
static inline int bg_pair_image(uint64_t q) { return bg_pair_kind(q) / BG_PAIR_CLASSES; }
static inline int bg_pair_class(uint64_t q) { return bg_pair_kind(q) % BG_PAIR_CLASSES; }

/* The disks in cell order (row by row), for reordering them so that
 * neighbours sit close in memory: order[k] is the disk to put in slot k.
 * Row by row, a disk's partners in the next row of cells come as one more
 * sequential stream, which the processor prefetches: Z order, or strips
 * of 8 cells, made the step 30-60% slower at N = 262144. */
void bg_neighbors_cell_order(bg_neighbors *nb, const bg_box *box, const double *x,
                             const double *y, int32_t *order);

/* The rebuild test above as a bound: the list is stale once some disk's
 * |u| exceeds this, [skin - (1 - s k)(d_max + skin)] / 2 at the current
 * dgamma and scaling k (negative once strain and scaling alone have used
 * up the skin). */
double bg_neighbors_max_displacement(const bg_neighbors *nb);

/* Whether some disk's |u| may exceed max_u if this step's largest
 * non-affine move is `move`: the rebuild test, which reads every disk's
 * x0 and y0 (4 MB a step at N = 262144), is only made when this bound
 * cannot exclude it. Each move of a disk adds to its u the move and the
 * strain's shift of its height since the rebuild, so from the last exact
 * test on, max |u| <= (U + P) / (1 - |dgamma since then|), U the max |u|
 * then and P the sum of each step's largest move; rounding is allowed
 * for. The test decides every rebuild, exactly as if made at each step. */
int bg_neighbors_may_be_stale(const bg_neighbors *nb, double max_u, double move);

/* A step whose largest non-affine move was `move`, made without the test. */
void bg_neighbors_unchecked_step(bg_neighbors *nb, double move);

/* The test was made now, and max |u| is u. */
void bg_neighbors_checked(bg_neighbors *nb, double u);

/* The box and every position in it are scaled by s about the centre
 * (barostat.h): the reference state with them (x0, y0 are kept as they
 * were and read scaled by `scale`, k above), and the bounds on u, so that
 * u stays the non-affine displacement in today's lengths: every distance
 * of the rebuild has shrunk at most by k times the shear's stretch. */
void bg_neighbors_rescale(bg_neighbors *nb, double s);

/* |u|^2 of a disk at (x, y), at (x0, y0) at the rebuild, dgamma since and
 * the box scaled by `scale` since (bg_neighbors_rescale): the non-affine
 * displacement of the rebuild test. scale = 1 takes the same operations
 * as a test without it. */
static inline double bg_displacement2(double x, double y, double x0, double y0, double dgamma,
                                      double scale)
{
    const double sy0 = scale * y0;  /* scale = 1: the same operations as without it */
    const double ux = x - scale * x0 - dgamma * sy0, uy = y - sy0;
    return ux * ux + uy * uy;
}

/* Shifts of each of the 9 image codes at the box's current offset:
 * separation shifts sx, sy and relative-velocity shift svx for rate. */
void bg_neighbors_shifts(const bg_box *box, double rate,
                         double sx[9], double sy[9], double svx[9]);

#endif
