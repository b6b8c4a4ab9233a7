/* make_system.h — the one way a unit test makes a system: bagnold's
 * defaults (bg_params_init) with what the test sets, created or the test
 * stops there, saying why (a test without its system tests nothing). */
#ifndef BG_TEST_MAKE_SYSTEM_H
#define BG_TEST_MAKE_SYSTEM_H

#include <stdint.h>
#include <bagnold/system.h>

/* A random start of N disks at packing fraction phi, collision
 * elasticity Q, strain rate `rate` and seed `seed`; the caller destroys it. */
bg_system *make_system(int N, double phi, double Q, double rate, uint64_t seed);

/* The same from parameters the test filled in itself (bg_params_init first). */
bg_system *make_system_from(const bg_params *p);

/* Makes p's disks a discrete mixture of the n sizes in number fractions
 * (params.h, bg_mixture), unchecked: a test of the checks sets wrong ones. */
void set_sizes(bg_params *p, int n, const double *size, const double *fraction);

#endif
