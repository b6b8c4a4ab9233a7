/* forces.h — the pair-force loop (internal to the core). */
#ifndef BG_FORCES_H
#define BG_FORCES_H

#include "system_impl.h"

/* Adds the contact forces on every disk to s->fx, s->fy (which the
 * caller zeroes: the integrator's kick does, in its pass), from the
 * positions s->x, s->y and the velocities (vx, vy) that the dashpot sees.
 * With event tracking on, records contacts that start or end. With
 * friction also the torques to s->tq, and a step's evaluation (advance =
 * its dt; 0 for one that only recomputes) moves the tangential springs
 * (friction.h), the predicted spins s->wp going with (vx, vy). */
void bg_forces_compute(bg_system *s, const double *vx, const double *vy, double advance);

/* The loop screens its pairs (forces.c) when the near list holds more
 * than this, s->screen_above by default. Measured at N = 1024, 16384 and
 * 262144 (1 700, 28 000 and 450 000 pairs), screening took 15% longer, as
 * long, and 15% less time than guessing. */
#define BG_SCREEN_PAIRS 32768

/* Frees the per-pair scratch of threaded runs (NULL-safe in s->pairs). */
void bg_forces_free(bg_system *s);

#endif
