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
#include "system.h"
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
    bg_forces_compute(s, s->vx, s->vy);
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

int main(void)
{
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
