/* verlet.h — the inertial dynamics' stepper and velocity rule (internal to
 * the core: its row in dynamics.c points here). */
#ifndef BG_VERLET_H
#define BG_VERLET_H

#include "system_impl.h"

/* Advances nsteps steps (as bg_integrate does, without the barostat). */
bg_status bg_verlet(bg_system *s, int64_t nsteps);

/* a(t) = F / m from the current positions and velocities. */
void bg_verlet_accelerations(bg_system *s);

#endif
