/* overdamped.h — the massless limit of RD_0, stepped by Euler (internal to
 * the core: its row in dynamics.c points here). */
#ifndef BG_OVERDAMPED_H
#define BG_OVERDAMPED_H

#include <stdint.h>
#include <bagnold/status.h>

struct bg_system;

/* Advances nsteps steps (as bg_integrate does, overdamped.c). */
bg_status bg_overdamped(struct bg_system *s, int64_t nsteps);

/* The velocities of the current positions, v = rate y x_hat + F / k_b. */
void bg_overdamped_velocities(struct bg_system *s);

#endif
