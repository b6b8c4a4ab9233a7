/* hook.h — a hook, and the hooks a system has at each point of a step
 * (internal to the core): the types alone, which the system's struct
 * holds (system_impl.h); the points, the table and the running are
 * hooks.h's. */
#ifndef BG_HOOK_H
#define BG_HOOK_H

#include <stdint.h>
#include <bagnold/status.h>

struct bg_system;

/* The points of a step, in the order a step meets them (hooks.h). */
typedef enum bg_hook_point {
    BG_HOOK_STEP_BEGIN,
    BG_HOOK_DRIFT,
    BG_HOOK_FORCES,
    BG_HOOK_BETWEEN,
    BG_HOOK_POINTS
} bg_hook_point;

/* What the pass before BG_HOOK_DRIFT did (the other points: zeros); at
 * BG_HOOK_FORCES, the velocities the force loop saw (a dashpot's), and
 * whether it moved friction's springs: dt in a step's evaluation, 0 where
 * it only read them (friction.h). */
typedef struct bg_hook_call {
    int kick, drift;
    const double *vx, *vy;
    double advance;
} bg_hook_call;

typedef struct bg_hook {
    const char *name;
    bg_hook_point at;
    int64_t every;  /* BG_HOOK_BETWEEN: the period in steps of the clock */
    bg_status (*run)(struct bg_system *s, const bg_hook_call *c);
} bg_hook;

#define BG_HOOKS_MAX 8  /* per point: the table's rows */

typedef struct bg_hooks {
    const bg_hook *at[BG_HOOK_POINTS][BG_HOOKS_MAX];
    int n[BG_HOOK_POINTS];
} bg_hooks;

#endif
