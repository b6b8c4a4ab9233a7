/* steppers.h — the table of dynamics (internal to the core): one row
 * (dynamics.h) per bg_dynamics, each pointing at its stepper. */
#ifndef BG_STEPPERS_H
#define BG_STEPPERS_H

#include "dynamics.h"

extern const bg_dynamics_type bg_dynamics_types[BG_DYNAMICS_COUNT];

/* The integrator of dynamics d, in words (the store records it). */
const char *bg_integrator_name(bg_dynamics d);

#endif
