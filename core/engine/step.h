/* step.h — the frame of a step that every stepper shares (internal to the
 * core): verlet.c and overdamped.c each write the drift between
 * bg_step_begin and bg_step_end, and nothing else about a step. */
#ifndef BG_STEP_H
#define BG_STEP_H

#include <stdint.h>
#include "system_impl.h"

/* Wraps every disk into the box, puts the disks in cell order and
 * rebuilds the neighbour list. */
bg_status bg_step_rebuild(bg_system *s);

/* Forces to zero before a force loop, which adds to them (forces.h). */
void bg_step_zero_forces(bg_system *s);

/* The start of a step that shears the list's reference by dgamma_step:
 * the hooks of BG_HOOK_STEP_BEGIN first (hooks.h: the barostat's dilation
 * of the box). Gives in *max_u the list's bound on a disk's displacement
 * since the rebuild (neighbors.h); fails where a hook does. */
bg_status bg_step_begin(bg_system *s, double dgamma_step, double *max_u);

/* The end of step n of a call that began at time0 and strain0: the clock
 * and the box's shear; then the failure of a runaway step (a disk moved
 * more than `limit` d_s relative to the flow, or to a non-finite place),
 * else the rebuild of a stale list. */
bg_status bg_step_end(bg_system *s, int64_t n, double time0, double strain0,
                      double dgamma_step, int runaway, double limit, int stale);

/* The failure of a step in which a disk moved more than `limit` d_s, in
 * s->error, naming the step and the disk. */
bg_status bg_step_blow_up(bg_system *s, double limit);

#endif
