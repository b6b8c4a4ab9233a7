/* forces.h — the pair-force loop (internal to the core). */
#ifndef BG_FORCES_H
#define BG_FORCES_H

#include "system.h"

/* Sums the contact forces on every disk into s->fx, s->fy, from the
 * positions s->x, s->y and the velocities (vx, vy) that the dashpot sees.
 * With event tracking on, records contacts that start or end. */
void bg_forces_compute(bg_system *s, const double *vx, const double *vy);

/* Frees the per-pair scratch of threaded runs (NULL-safe in s->pairs). */
void bg_forces_free(bg_system *s);

#endif
