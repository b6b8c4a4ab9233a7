/* integrate.h — pieces of the integrator that system.c also needs
 * (internal to the core). */
#ifndef BG_INTEGRATE_H
#define BG_INTEGRATE_H

#include "system.h"

/* Wraps every disk into the box and rebuilds the neighbour list. */
bg_status bg_integrate_rebuild(bg_system *s);

/* Recomputes a(t) from the current positions and velocities (after a
 * change of velocities, Q or rate). */
void bg_integrate_accelerations(bg_system *s);

#endif
