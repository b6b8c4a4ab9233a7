/* integrate.h — the integrator's entry, and pieces of it that system.c
 * also needs (internal to the core: callers outside it advance a system
 * with bg_advance, measure.h). */
#ifndef BG_INTEGRATE_H
#define BG_INTEGRATE_H

#include "overdamped.h"
#include "system_impl.h"

/* Advances nsteps steps. Stops with BG_EUNSTABLE, and a message naming
 * the step, when the integration blows up. */
bg_status bg_integrate(bg_system *s, int64_t nsteps);

/* The inertial dynamics' stepper and velocity rule (dynamics.h). */
bg_status bg_verlet(bg_system *s, int64_t nsteps);
void bg_verlet_accelerations(bg_system *s);

/* Wraps every disk into the box and rebuilds the neighbour list. */
bg_status bg_integrate_rebuild(bg_system *s);

/* Recomputes a(t) from the current positions and velocities (after a
 * change of velocities, Q or rate). */
void bg_integrate_accelerations(bg_system *s);

/* The pieces both steppers share: forces to zero before a force loop, and
 * the failure of a step in which a disk moved more than `limit` d_s
 * relative to the flow, or to a non-finite place. */
void bg_integrate_zero_forces(bg_system *s);
bg_status bg_integrate_blow_up(bg_system *s, double limit);

#endif
