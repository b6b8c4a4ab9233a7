/* make_system.c — the unit tests' maker of systems (make_system.h). */
#include "make_system.h"

#include <stdio.h>
#include <stdlib.h>

bg_system *make_system_from(const bg_params *p)
{
    bg_system *s = NULL;
    char msg[256];
    if (bg_system_create(p, &s, msg, sizeof msg) != BG_OK) {
        fprintf(stderr, "FAILED: creating the test's system: %s\n", msg);
        exit(1);
    }
    return s;
}

bg_system *make_system(int N, double phi, double Q, double rate, uint64_t seed)
{
    bg_params p;
    bg_params_init(&p);
    p.N = N;
    p.phi = phi;
    p.Q = Q;
    p.rate = rate;
    p.seed = seed;
    return make_system_from(&p);
}

void set_sizes(bg_params *p, int n, const double *size, const double *fraction)
{
    p->mixture.rule = BG_SIZES_DISCRETE;
    p->mixture.count = n;
    for (int k = 0; k < n; k++) {
        p->mixture.size[k] = size[k];
        p->mixture.fraction[k] = fraction[k];
    }
}
