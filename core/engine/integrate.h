/* integrate.h — the integrator's entry (internal to the core: callers
 * outside it advance a system with bg_advance, measure.h). */
#ifndef BG_INTEGRATE_H
#define BG_INTEGRATE_H

#include "system_impl.h"

/* Advances nsteps steps with the system's dynamics (dynamics.h), and the
 * hooks that act between its calls (hooks.h). Stops with BG_EUNSTABLE, and a
 * message naming the step, when the integration blows up. */
bg_status bg_integrate(bg_system *s, int64_t nsteps);

/* Recomputes a(t), or a massless dynamics' v(t), from the current
 * positions and velocities (after a change of velocities, Q or rate). */
void bg_integrate_accelerations(bg_system *s);

#endif
