/* integrate.h — the integrator's entry, and pieces of it that system.c
 * also needs (internal to the core: callers outside it advance a system
 * with bg_advance, measure.h). */
#ifndef BG_INTEGRATE_H
#define BG_INTEGRATE_H

#include "system_impl.h"

/* Advances nsteps steps. Stops with BG_EUNSTABLE, and a message naming
 * the step, when the integration blows up. */
bg_status bg_integrate(bg_system *s, int64_t nsteps);

/* Wraps every disk into the box and rebuilds the neighbour list. */
bg_status bg_integrate_rebuild(bg_system *s);

/* Recomputes a(t) from the current positions and velocities (after a
 * change of velocities, Q or rate). */
void bg_integrate_accelerations(bg_system *s);

#endif
