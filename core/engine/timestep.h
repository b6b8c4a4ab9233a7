/* timestep.h — the step rules of timestep.c (internal to the core), which
 * the table of dynamics (steppers.c) dispatches to: the public
 * bg_params_safe_dt and bg_params_accurate_dt are these for p's dynamics,
 * so that the rules read no table that points back at them. */
#ifndef BG_TIMESTEP_H
#define BG_TIMESTEP_H

#include <bagnold/params.h>

/* The safe step (params.h) of disks with mass, or massless ones. */
double bg_timestep_safe(const bg_params *p, int massless);

/* The accurate step (params.h) of disks with mass: 0 where not derived. */
double bg_timestep_accurate(const bg_params *p);

#endif
