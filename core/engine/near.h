/* near.h — the pairs of the Verlet list that may touch soon.
 *
 * The Verlet list (neighbors.h) holds every pair within d_ij + 0.3, some
 * 2.6 per disk in a dense flow, of which a third of a pair touches: the
 * force loop spent most of its time testing pairs that could not touch
 * for many steps yet. The near list is the pairs of the Verlet list closer
 * than d_ij + skin at its filtering, for a small skin (BG_NEAR_SKIN), and
 * the force loop runs over it instead; it is filtered anew from the
 * Verlet list whenever it might miss a touching pair.
 *
 * When to filter: let P be the sum, over the steps since the filter, of
 * the largest non-affine move of any disk in that step. It bounds every
 * disk's non-affine displacement u_i since the filter (neighbors.h) by
 * |u_i| <= P (1 + |dgamma|): the moves add up to u_i but for the affine
 * flow at the heights the disk passed through, within P of the one it
 * started at. So a pair left out cannot touch while
 *   2 P (1 + |dgamma|) + (1 - s k)(d_max + skin) < skin,
 * the Verlet list's rule with this bound for max |u| (k the barostat's
 * scaling since the filter). It needs no
 * reference positions, so the drift loop reads no more arrays than
 * before; and over tens of steps the motion is ballistic, so the bound is
 * nearly tight (measured at N = 1024 and 16384: the near list is filtered
 * as often as it would be with each disk's exact displacement).
 *
 * The near list keeps the Verlet list's order, and a pair it leaves out
 * does not touch: each disk's force is the same sum in the same order.
 * Which pairs are near decides the time a step takes, never its numbers,
 * and nothing of it is stored: a loaded state filters afresh. */
#ifndef BG_NEAR_H
#define BG_NEAR_H

#include "neighbors.h"

/* The skin's bounds on a list's life, in steps (BG_NEAR_SKIN, neighbors.h). */
#define BG_NEAR_STEPS_MIN 16
#define BG_NEAR_STEPS_MAX 64

/* Counts a step whose largest non-affine move of a disk was move, and
 * whose strain was dgamma. */
void bg_near_step(bg_near *near, double move, double dgamma);

/* Whether nb's near list still holds every pair that may touch. */
int bg_near_current(const bg_neighbors *nb);

/* Filters nb's near list from its Verlet list at positions (x, y): pairs
 * within d_ij + skin, and pairs in contact at the last step (so that the
 * force loop sees their contact end). Hints say whether each touches or
 * is in contact (forces.c). */
void bg_near_filter(bg_neighbors *nb, const bg_box *box, const double *x,
                    const double *y);

#endif
