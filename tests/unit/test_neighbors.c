/* test_neighbors.c — the Verlet list against an O(N^2) oracle, at random
 * configurations and strains, and along sheared runs with many rebuilds;
 * the near list (near.h) that the force loop reads, which must hold every
 * touching pair at every step; the pair words, and the loop's two sources
 * of pair sizes (class tables, or per pair from the radii), which must
 * give the same forces bit for bit, with 1, 2, 3 and many distinct radii. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "forces.h"
#include <bagnold/system.h>
#include "integrate.h"

/* Index of pair (i, j), i < j, in the list, or -1. */
static int32_t find(const bg_neighbors *nb, int i, int j)
{
    for (int32_t k = nb->start[i]; k < nb->start[i + 1]; k++)
        if (nb->j[k] == j)
            return k;
    return -1;
}

/* Separation of listed pair k of row i through its image code. */
static void listed_sep(const bg_system *s, int i, int32_t k, double *dx, double *dy)
{
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, s->params.rate, sx, sy, svx);
    int j = s->nb.j[k], c = s->nb.image[k];
    *dx = s->x[i] - s->x[j] + sx[c];
    *dy = s->y[i] - s->y[j] + sy[c];
}

/* Right after a build the list is exactly the pairs within d_ij + skin. */
static void check_exact(const bg_system *s)
{
    const bg_neighbors *nb = &s->nb;
    size_t expected = 0;
    for (int i = 0; i < s->N; i++)
        for (int j = i + 1; j < s->N; j++) {
            double dx = s->x[i] - s->x[j], dy = s->y[i] - s->y[j];
            bg_box_min_image(&s->box, &dx, &dy);
            double reach = s->rad[i] + s->rad[j] + nb->skin;
            int32_t k = find(nb, i, j);
            if (dx * dx + dy * dy < reach * reach) {
                expected++;
                CHECK(k >= 0);
                if (k >= 0) {
                    double ex, ey;
                    listed_sep(s, i, k, &ex, &ey);
                    CHECK_NEAR(ex, dx, 1e-9);
                    CHECK_NEAR(ey, dy, 1e-9);
                }
            } else {
                CHECK(k < 0);
            }
        }
    CHECK_EQ_INT(nb->npairs, expected);
    /* rows ascend, and the force loop's packed copy says the same */
    for (int i = 0; i < s->N; i++)
        for (int32_t k = nb->start[i]; k < nb->start[i + 1]; k++) {
            if (k > nb->start[i])
                CHECK(nb->j[k - 1] < nb->j[k]);
            const double dij = s->rad[i] + s->rad[nb->j[k]];
            CHECK_EQ_INT(bg_pair_i(nb->packed[k]), i);
            CHECK_EQ_INT(bg_pair_j(nb->packed[k]), nb->j[k]);
            CHECK_EQ_INT(bg_pair_image(nb->packed[k]), nb->image[k]);
            CHECK(nb->dij2[k] == dij * dij);
            if (nb->classes) {
                const int c = bg_pair_class(nb->packed[k]);
                CHECK(c < nb->classes);
                CHECK(nb->class_d[c] == dij && nb->class_d2[c] == dij * dij
                      && nb->class_inv_d[c] == 1.0 / dij);
            }
        }
}

/* The contact forces on s's disks into s->fx, s->fy. */
static void forces(bg_system *s)
{
    memset(s->fx, 0, (size_t)s->N * sizeof *s->fx);
    memset(s->fy, 0, (size_t)s->N * sizeof *s->fy);
    bg_forces_compute(s, s->vx, s->vy, 0.0);
}

/* The forces from the class tables and from the radii are the same bits. */
static void check_sizes_agree(bg_system *s)
{
    const size_t n = (size_t)s->N * sizeof(double);
    double *f = malloc(2 * n);
    forces(s);
    memcpy(f, s->fx, n);
    memcpy((char *)f + n, s->fy, n);
    const int classes = s->nb.classes;
    s->nb.classes = 0;
    forces(s);
    CHECK(!memcmp(f, s->fx, n) && !memcmp((char *)f + n, s->fy, n));
    s->nb.classes = classes;
    free(f);
}

/* Index in the near list of pair (i, j), i < j, or -1. */
static int32_t find_near(const bg_near *near, int i, int j)
{
    for (int32_t m = near->start[i]; m < near->start[i + 1]; m++)
        if (bg_pair_j(near->packed[m]) == j)
            return m;
    return -1;
}

/* The near list is pairs of the Verlet list, in its order, with the same
 * words, and (after a step) hints that say whether each touches now. */
static void check_near(const bg_system *s)
{
    const bg_near *near = &s->nb.near;
    CHECK(near->start[0] == 0 && near->start[s->N] == (int32_t)near->npairs);
    for (int i = 0; i < s->N; i++)
        for (int32_t m = near->start[i]; m < near->start[i + 1]; m++) {
            const int32_t k = near->pair[m];
            CHECK(k >= s->nb.start[i] && k < s->nb.start[i + 1]);
            CHECK(m == near->start[i] || near->pair[m - 1] < k);
            CHECK((near->packed[m] & ~BG_PAIR_HINT) == s->nb.packed[k]);
            double dx, dy;
            listed_sep(s, i, k, &dx, &dy);
            CHECK(bg_pair_hint(near->packed[m]) == (dx * dx + dy * dy < s->nb.dij2[k]));
        }
}

/* At any time every touching pair is listed, with the right separation,
 * and is in the near list. */
static int check_contacts(const bg_system *s)
{
    int touching = 0;
    for (int i = 0; i < s->N; i++)
        for (int j = i + 1; j < s->N; j++) {
            double dx = s->x[i] - s->x[j], dy = s->y[i] - s->y[j];
            bg_box_min_image(&s->box, &dx, &dy);
            double dij = s->rad[i] + s->rad[j];
            if (dx * dx + dy * dy >= dij * dij)
                continue;
            touching++;
            int32_t k = find(&s->nb, i, j);
            CHECK(k >= 0);
            CHECK(find_near(&s->nb.near, i, j) >= 0);
            if (k >= 0) {
                double ex, ey;
                listed_sep(s, i, k, &ex, &ey);
                CHECK_NEAR(ex, dx, 1e-9);
                CHECK_NEAR(ey, dy, 1e-9);
            }
        }
    return touching;
}

/* The rebuild rule under a scaling, exactly (neighbors.h): two small disks
 * just beyond the list's reach, the box scaled by S, then one disk moved
 * by delta toward the other. Where that makes them touch, unlisted, the
 * rule must call for a rebuild: |u| = delta above max_u. */
static void check_scaled_bound(void)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 2;
    p.ratio = 1.0;
    const double skin = p.skin, reach = 1.0 + skin;
    double x[2] = {-0.5 * (reach + 0.001), 0.5 * (reach + 0.001)}, y[2] = {0, 0}, d[2] = {1, 1};
    bg_system *s = NULL;
    char msg[256];
    if (bg_system_create_state(&p, 12.0, 0.0, x, y, NULL, NULL, d, &s, msg, sizeof msg) != BG_OK) {
        fprintf(stderr, "two disks: %s\n", msg);
        check_failures++;
        return;
    }
    CHECK_EQ_INT(s->nb.npairs, 0);  /* not listed */
    const double S = 1.0 - 0.9 * skin / reach, delta = 0.4 * skin;
    for (int i = 0; i < 2; i++) {
        s->x[i] *= S;
        s->y[i] *= S;
    }
    s->box.L *= S;
    bg_neighbors_rescale(&s->nb, S);
    const int a = s->x[0] < s->x[1] ? 0 : 1;  /* the left one moves right */
    s->x[a] += delta;
    const double r = fabs(s->x[1] - s->x[0]);
    const double u = sqrt(bg_displacement2(s->x[a], s->y[a], s->nb.x0[a], s->nb.y0[a],
                                           s->nb.dgamma, s->nb.scale));
    CHECK(r < 1.0);  /* they touch */
    CHECK_NEAR(u, delta, 1e-12);
    CHECK(u > bg_neighbors_max_displacement(&s->nb));  /* so the rule rebuilds */
    bg_system_destroy(s);
}

int main(void)
{
    check_scaled_bound();
    bg_params p;
    bg_params_init(&p);
    p.N = 300;
    p.phi = 0.8;
    /* random configurations at random strains, including near +-1/2 and 10^4 */
    const double strains[] = {0.0, 0.123, 0.49999, 0.5, -0.49999, 0.77, 1e4 + 0.3};
    for (size_t t = 0; t < sizeof strains / sizeof *strains; t++) {
        p.seed = 100 + t;
        bg_system *s0, *s;
        CHECK(bg_system_create(&p, &s0, NULL, 0) == BG_OK);
        /* the model's 2 diameters, then 1, 3, and all different */
        double *d = malloc(p.N * sizeof *d);
        const int kinds = (int)t % 4, classes[] = {3, 1, 0, 0};
        for (int i = 0; i < p.N; i++)
            d[i] = kinds == 0 ? 2 * s0->rad[i] : kinds == 1 ? 1.2 : kinds == 2 ? 1.0 + 0.2 * (i % 3)
                                                                   : 1.0 + 0.4 * i / p.N;
        CHECK(bg_system_create_state(&p, s0->box.L, strains[t], s0->x, s0->y, NULL, NULL, d,
                                     &s, NULL, 0) == BG_OK);
        check_exact(s);
        CHECK_EQ_INT(s->nb.classes, classes[kinds]);
        check_sizes_agree(s);
        free(d);
        bg_system_destroy(s0);
        bg_system_destroy(s);
    }

    /* sheared runs, fast enough for many rebuilds, checked every step */
    const double rates[] = {1e-2, 1e-3};
    const double Qs[] = {1.0, 20.0};
    for (int r = 0; r < 2; r++) {
        p.rate = rates[r];
        p.Q = Qs[r];
        p.seed = 7;
        bg_system *s;
        CHECK(bg_system_create(&p, &s, NULL, 0) == BG_OK);
        int64_t rebuilds0 = s->nb.rebuilds, last = rebuilds0, contacts = 0;
        const int64_t filters0 = s->nb.near.filters;
        double near_pairs = 0.0, listed_pairs = 0.0;
        for (int step = 0; step < 3000; step++) {
            CHECK(bg_integrate(s, 1) == BG_OK);
            contacts += check_contacts(s);
            check_near(s);
            near_pairs += (double)s->nb.near.npairs;
            listed_pairs += (double)s->nb.npairs;
            if (s->nb.rebuilds != last) {
                check_exact(s);
                last = s->nb.rebuilds;
            }
        }
        check_sizes_agree(s);
        const int64_t filters = s->nb.near.filters - filters0;
        fprintf(stderr, "rate %g: %lld rebuilds, %lld near-list filters (%.0f%% of the pairs), "
                "%.2f contacts per step, strain %.3f\n",
                rates[r], (long long)(s->nb.rebuilds - rebuilds0), (long long)filters,
                100.0 * near_pairs / listed_pairs, contacts / 3000.0, s->strain);
        CHECK(s->nb.rebuilds - rebuilds0 >= 5);
        CHECK(filters > s->nb.rebuilds - rebuilds0);  /* filtered between rebuilds too */
        CHECK(contacts > 0);
        bg_system_destroy(s);
    }

    /* under a barostat the box and the disks are scaled every step
     * (barostat.h), the lists' reference with them (neighbors.h): squeezed
     * by a pressure far above the flow's, then let expand by one far
     * below, fast (tau_p = 2000 time units: up to 2% of L per 100 steps),
     * every touching pair stays listed, checked every step */
    {
        p.rate = 1e-2;
        p.Q = 1.0;
        p.seed = 9;
        p.pressure = 0.2;
        p.pressure_time = 2000.0;
        bg_system *s;
        CHECK(bg_system_create(&p, &s, NULL, 0) == BG_OK);
        const double L0 = s->box.L;
        double scale_min = 1.0, scale_max = 1.0;
        const int64_t rebuilds0 = s->nb.rebuilds;
        for (int step = 0; step < 4000; step++) {
            if (step == 2000 && bg_system_set_pressure(s, 1e-3, 2000.0) != BG_OK) {
                fprintf(stderr, "set_pressure: %s\n", bg_system_error(s));
                check_failures++;
            }
            if (bg_integrate(s, 1) != BG_OK) {
                fprintf(stderr, "barostat run, step %d: %s\n", step, bg_system_error(s));
                check_failures++;
                break;
            }
            check_contacts(s);
            check_near(s);
            scale_min = fmin(scale_min, s->nb.scale);
            scale_max = fmax(scale_max, s->nb.scale);
            if (step == 1999)
                CHECK(s->box.L < 0.97 * L0);  /* squeezed */
        }
        CHECK(s->box.L > 1.02 * L0);  /* and let expand */
        CHECK(scale_min < 0.999 && scale_max > 1.001);
        CHECK(s->nb.rebuilds - rebuilds0 >= 5);
        bg_system_destroy(s);
        p.pressure = p.pressure_time = 0.0;
    }
    /* and with no flow at all, where only the scaling brings disks
     * together: relaxed at phi = 0.6, then squeezed at the barostat's
     * fastest (ln L down 5e-4 a step) to phi = 0.8; the lists rebuild for
     * the scaling alone, every touching pair listed */
    {
        bg_params q = p;
        q.phi = 0.6;
        q.rate = 0.0;
        q.seed = 11;
        bg_system *s;
        CHECK(bg_system_create(&q, &s, NULL, 0) == BG_OK);
        CHECK(bg_integrate(s, 2000) == BG_OK);
        CHECK(bg_system_set_pressure(s, 1.0, 200.0) == BG_OK);
        const int64_t rebuilds0 = s->nb.rebuilds;
        int touching = 0;
        for (int step = 0; step < 300 && check_failures == 0; step++) {
            CHECK(bg_integrate(s, 1) == BG_OK);
            touching += check_contacts(s);
            check_near(s);
        }
        fprintf(stderr, "squeezed at rest to phi %.3f: %lld rebuilds, %d contacts seen\n",
                s->params.phi, (long long)(s->nb.rebuilds - rebuilds0), touching);
        CHECK(s->params.phi > 0.78);
        CHECK(s->nb.rebuilds - rebuilds0 >= 2);
        CHECK(touching > 0);
        bg_system_destroy(s);
    }

    /* in a gentle flow (the model's workhorse rate, overlaps relaxed) the
     * near list lasts many steps and leaves out a good part of the pairs */
    {
        p.rate = 1e-4;
        p.Q = 1.0;
        bg_system *s;
        CHECK(bg_system_create(&p, &s, NULL, 0) == BG_OK);
        CHECK(bg_integrate(s, 20000) == BG_OK);
        /* the rebuild test is spared while its bound allows (neighbors.h),
         * and that rebuilds as the test made at every step does: a run
         * of one long advance and one of single steps (each of which
         * makes the test) move the disks to the same bits (their clocks,
         * time0 + n dt against n sums of dt, differ in rounding) */
        bg_system *stepped;
        CHECK(bg_system_copy(s, &stepped) == BG_OK);
        const int64_t rebuilds0 = s->nb.rebuilds;
        CHECK(bg_integrate(s, 6000) == BG_OK);
        CHECK(s->nb.checked_steps > 0);  /* it was spared */
        for (int step = 0; step < 6000; step++)
            CHECK(bg_integrate(stepped, 1) == BG_OK);
        CHECK(s->nb.rebuilds - rebuilds0 >= 3);
        CHECK_EQ_INT(s->nb.rebuilds, stepped->nb.rebuilds);
        const size_t bytes = (size_t)s->N * sizeof(double);
        CHECK(!memcmp(s->x, stepped->x, bytes) && !memcmp(s->y, stepped->y, bytes)
              && !memcmp(s->vx, stepped->vx, bytes) && !memcmp(s->vy, stepped->vy, bytes)
              && !memcmp(s->nb.x0, stepped->nb.x0, bytes));
        bg_system_destroy(stepped);
        const int64_t filters0 = s->nb.near.filters;
        double near_pairs = 0.0, listed_pairs = 0.0;
        for (int step = 0; step < 2000; step++) {
            CHECK(bg_integrate(s, 1) == BG_OK);
            near_pairs += (double)s->nb.near.npairs;
            listed_pairs += (double)s->nb.npairs;
        }
        check_near(s);
        const int64_t filters = s->nb.near.filters - filters0;
        fprintf(stderr, "rate 1e-4, relaxed: %lld near-list filters in 2000 steps, %.0f%% of the "
                "pairs\n", (long long)filters, 100.0 * near_pairs / listed_pairs);
        CHECK(filters < 2000 / 10 && near_pairs < 0.8 * listed_pairs);
        bg_system_destroy(s);
    }

    /* a box too small for the list is an error, not a crash */
    p.N = 4;
    p.rate = 0;
    bg_system *s;
    char msg[256];
    CHECK(bg_system_create(&p, &s, msg, sizeof msg) == BG_EBOX);
    CHECK(s == NULL);
    return CHECK_DONE();
}
