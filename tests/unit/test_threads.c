/* test_threads.c — a run gives the same numbers bit for bit on 1, 2, 3
 * and 4 threads, with the force loop's pair hints all wrong, with a near
 * list (near.h) of any skin, and with the loop screening its pairs
 * (forces.c) or not: positions, velocities, accelerations,
 * contact events and a measurement's averages, through many neighbour-list
 * rebuilds, with and without event tracking, harmonic and Hertzian. */
#include <stdio.h>
#include <string.h>
#include "check.h"
#include "make_system.h"
#include <bagnold/measure.h>
#include "same_state.h"
#include "integrate.h"

static void compare(double alpha)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 2048;
    p.phi = 0.84;
    p.Q = 2.0;
    p.rate = 1e-2;
    p.alpha = alpha;
    p.seed = 17;
    bg_system *ref = make_system_from(&p);
    CHECK(bg_integrate(ref, 200) == BG_OK);
    /* 1-4 threads, then 1 and 3 threads with every pair's hint (forces.c)
     * wrong at the start: in a loop that guesses (this system's) a
     * hint picks a branch, never a result; then 1
     * and 2 threads with near lists from other skins (they adapt, but
     * take other paths): which pairs the force loop tests changes no
     * result either; then 1 and 2 threads screening the pairs, as a big
     * system does, where this one guesses */
    enum { RUNS = 10 };
    const int threads[RUNS] = {1, 2, 3, 4, 1, 3, 1, 2, 1, 2};
    const double near_skin[RUNS] = {0, 0, 0, 0, 0, 0, 0.3, 1e-3, 0, 0};
    bg_system *runs[RUNS] = {NULL};
    bg_measurement m[RUNS];
    int64_t filtered[RUNS];
    for (int t = 0; t < RUNS; t++) {
        CHECK(bg_system_copy(ref, &runs[t]) == BG_OK);
        CHECK(bg_system_set_threads(runs[t], threads[t]) == BG_OK);
        bg_system *s = runs[t];
        for (size_t k = 0; (t == 4 || t == 5) && k < s->nb.near.npairs; k++)
            s->nb.near.packed[k] ^= BG_PAIR_HINT;
        if (near_skin[t] > 0) {
            s->nb.near.skin = near_skin[t];
            s->nb.near.of_rebuild = -1;  /* filter again, with this skin */
        }
        if (t >= 8)
            s->screen_above = 0;
        CHECK(ref->nb.near.npairs <= ref->screen_above);  /* it guesses */
        const int64_t filters = s->nb.near.filters;
        CHECK(bg_integrate(s, 1500) == BG_OK);       /* plain steps */
        bg_measure_opts o = {.steps = 1500, .every = 50, .discard = 0.5};
        CHECK(bg_measure(s, &o, &m[t]) == BG_OK);         /* events tracked */
        filtered[t] = s->nb.near.filters - filters;
    }
    CHECK(runs[0]->nb.rebuilds - ref->nb.rebuilds > 10);
    for (int t = 1; t < RUNS; t++) {
        if (!bg_system_threads_available() && threads[t] > 1)
            continue;
        CHECK_EQ_INT(runs[t]->threads, threads[t]);
        CHECK(same_state(runs[0], runs[t]));
        for (int q = 0; q < BG_NQUANTITIES; q++)
            CHECK(!memcmp(&m[0].q[q], &m[t].q[q], sizeof m[0].q[q]));
        CHECK_EQ_INT(m[0].theta_events, m[t].theta_events);
    }
    /* the near lists did take other paths */
    CHECK(filtered[0] > 100 && filtered[6] != filtered[0] && filtered[7] != filtered[0]);
    fprintf(stderr, "alpha %g: %lld rebuilds, %lld contact starts, identical on 1-4 threads, "
            "with wrong hints, and with near lists filtered %lld, %lld and %lld times\n",
            alpha, (long long)(runs[0]->nb.rebuilds - ref->nb.rebuilds),
            (long long)runs[0]->events.starts, (long long)filtered[0], (long long)filtered[6],
            (long long)filtered[7]);
    for (int t = 0; t < RUNS; t++) {
        bg_measurement_free(&m[t]);
        bg_system_destroy(runs[t]);
    }
    bg_system_destroy(ref);
}

int main(void)
{
    compare(2.0);
    compare(2.5);
    bg_system *s = make_system(64, 0.8, 1.0, 0.0, 1);  /* the defaults' Q, rate and seed */
    CHECK(s && bg_system_set_threads(s, 0) == BG_EINVAL);
    CHECK(s && strstr(s->error, "threads = 0") != NULL);
    bg_system_destroy(s);
    return CHECK_DONE();
}
