/* hooks.h — the named points of a step where the parts of a model beyond
 * the disks and their pair forces act (internal to the core): LAMMPS'
 * fixes in miniature. A stepper (verlet.c, overdamped.c, on step.h's
 * frame) runs the hooks of each point where it reaches it; a part of the
 * model (the barostat, friction's spins, gravity, the walls, and a drive
 * to come) is a hook in a file of its own plus its row in hooks.c's table,
 * and no stepper names it.
 *
 * The points, in the order a step meets them:
 *   BG_HOOK_STEP_BEGIN  before the drift (the barostat's dilation of the box)
 *   BG_HOOK_DRIFT       after the disks' kick and drift, with what the pass
 *                       did (kick: the kick that ends a step; drift: the
 *                       drift and prestep that begin the next): friction's
 *                       spins follow the same scheme, the top wall moves
 *   BG_HOOK_FORCES      after the force loop, before any kick reads the
 *                       forces: gravity and the walls add to fx, fy here,
 *                       the call saying which velocities the loop saw.
 *                       The velocity rules (a change of Q, rate or
 *                       velocities) run it too, and cannot report a
 *                       failure: a hook here must not fail
 *   BG_HOOK_BETWEEN     between a stepper's calls, on multiples of a hook's
 *                       `every` steps of the system's clock (the barostat's
 *                       reading), so that a resumed run meets them at the
 *                       same steps
 *
 * Which hooks a system has follows from its state (the table's `wanted`),
 * collected where the integrator starts (bg_hooks_collect): nothing to
 * keep in step with a change of parameters, nothing in a file. Without
 * hooks a point costs a test per step; the numbers of a model are those of
 * the same operations in the same order, so moving a part into a hook
 * leaves every result bit for bit (bench/hashes.lua). */
#ifndef BG_HOOKS_H
#define BG_HOOKS_H

#include "hook.h"
#include "system_impl.h"

/* The hooks system s wants now (hooks.c's table), into s->hooks. */
void bg_hooks_collect(struct bg_system *s);

/* Runs the hooks of one point in the table's order; the first failure
 * ends it (its message in s->error). Inline, so that a point without
 * hooks costs the step one test and no call. */
bg_status bg_hooks_run_all(struct bg_system *s, bg_hook_point at, const bg_hook_call *c);
static inline bg_status bg_hooks_run(bg_system *s, bg_hook_point at, const bg_hook_call *c)
{
    return s->hooks.n[at] ? bg_hooks_run_all(s, at, c) : BG_OK;
}

/* The steps from the clock `steps` to the next multiple of a BETWEEN
 * hook's period, at most `most` (all of them without such a hook). */
int64_t bg_hooks_until_between(const bg_hooks *h, int64_t steps, int64_t most);

/* Runs the BETWEEN hooks whose period divides the clock `steps`. */
bg_status bg_hooks_between(struct bg_system *s, int64_t steps);

#endif
