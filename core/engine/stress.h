/* stress.h — what the engine itself needs of the observables (internal to
 * the core): bg_observe_stress (observe.h) is the engine's, as the
 * barostat reads the pressure at its steps, and so is the barostat's work
 * not yet booked, which a sample adds to be of one instant. */
#ifndef BG_STRESS_H
#define BG_STRESS_H

#include "system_impl.h"

/* The work of the barostat's steps since its last reading, not yet in
 * box_work, by the trapezoid rule with p_el now (0 without a barostat):
 * what an observation adds to box_work to be of one instant with the
 * energies (barostat.h). */
double bg_stress_open_work(const bg_system *s, double p_el);

#endif
