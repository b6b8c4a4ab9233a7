/* dynamics.h — a row of the table of dynamics (internal to the core; the
 * table is steppers.h's): one row per bg_dynamics (params.h), which is
 * everything special about it. The integrator dispatches through the row
 * (integrate.c), the force loop and the stresses ask it whether disks have
 * mass, params.c takes its default step and the store its integrator's
 * name from it: no other code names a dynamics. A new one is an enum value
 * just above BG_DYNAMICS_COUNT, a stepper (a file beside verlet.c and
 * overdamped.c, on step.h's shared frame) and its row in steppers.c.
 * The row's type stands apart from the table so that the force loop,
 * which the steppers call, can read a row without including the steppers. */
#ifndef BG_DYNAMICS_H
#define BG_DYNAMICS_H

#include <stdint.h>
#include <bagnold/params.h>
#include <bagnold/status.h>

struct bg_system;

typedef struct bg_dynamics_type {
    const char *name;        /* as params and files name it ("inertial") */
    const char *integrator;  /* the integrator in words, as the store records it */
    /* advances nsteps steps (as bg_integrate does, without the barostat) */
    bg_status (*step)(struct bg_system *s, int64_t nsteps);
    /* the velocity rule: a(t), or for a massless dynamics v(t), from the
     * current positions and velocities, after any change of them or of Q
     * or the rate */
    void (*velocity_rule)(struct bg_system *s);
    int massless;            /* 1: no inertia, v follows F; needs a law with a drag */
    double (*default_dt)(const bg_params *p);  /* the step when dt = 0 */
} bg_dynamics_type;

#endif
