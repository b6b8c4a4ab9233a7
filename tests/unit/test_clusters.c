/* test_clusters.c — clusters of touching disks: a configuration built by
 * hand, whose clusters are known, and a sheared steady state against a
 * brute-force union-find over every pair (nearest images, Lees-Edwards). */
#include "check.h"
#include "clusters.h"
#include "integrate.h"

#include <stdlib.h>

/* Sixteen unit disks: a chain of three touching, a touching pair, and
 * eleven alone on a grid far from them. */
static void test_by_hand(void)
{
    enum { N = 16 };
    double x[N], y[N], d[N];
    const double chain[5][2] = {{1, 1}, {1.9, 1}, {2.8, 1}, {6, 6}, {6.9, 6}};
    for (int i = 0; i < N; i++) {
        d[i] = 1.0;
        x[i] = i < 5 ? chain[i][0] : 10 + 3 * ((i - 5) % 3);
        y[i] = i < 5 ? chain[i][1] : 2 + 3 * ((i - 5) / 3);
    }
    bg_params p;
    bg_params_init(&p);
    p.N = N;
    p.rate = 0;
    bg_system *s = NULL;
    char msg[256];
    CHECK(bg_system_create_state(&p, 20.0, 0.0, x, y, NULL, NULL, d, &s, msg, sizeof msg)
          == BG_OK);
    double f[BG_CLUSTER_CLASSES], largest;
    CHECK(s && bg_clusters(s, f, &largest) == 0);
    CHECK_NEAR(f[0], 11.0 / N, 0);
    CHECK_NEAR(f[1], 2.0 / N, 0);
    CHECK_NEAR(f[2], 3.0 / N, 0);
    CHECK_NEAR(f[3] + f[4], 0, 0);
    CHECK_NEAR(largest, 3, 0);
    bg_system_destroy(s);
}

static int32_t root(int32_t *parent, int32_t i)
{
    while (parent[i] != i)
        i = parent[i];
    return i;
}

/* Every pair at its nearest image, joined when touching: the clusters by
 * their definition, with nothing of the neighbour list. */
static void brute_force(const bg_system *s, double *f, double *largest)
{
    const int N = s->N;
    double *x = malloc(3 * (size_t)N * sizeof *x), *y = x + N, *d = y + N;
    int32_t *parent = malloc(2 * (size_t)N * sizeof *parent), *size = parent + N;
    bg_system_state(s, x, y, NULL, NULL);
    bg_system_diameters(s, d);
    for (int i = 0; i < N; i++)
        parent[i] = i, size[i] = 0;
    for (int i = 0; i < N; i++)
        for (int j = i + 1; j < N; j++) {
            double dx = x[i] - x[j], dy = y[i] - y[j];
            bg_box_min_image(&s->box, &dx, &dy);
            const double dij = 0.5 * (d[i] + d[j]);
            const int32_t a = root(parent, i), b = root(parent, j);
            if (dx * dx + dy * dy < dij * dij && a != b)
                parent[a] = b;
        }
    for (int i = 0; i < N; i++)
        size[root(parent, i)]++;
    for (int k = 0; k < BG_CLUSTER_CLASSES; k++)
        f[k] = 0;
    *largest = 0;
    for (int i = 0; i < N; i++) {
        if (!size[i])
            continue;
        int k = BG_CLUSTER_CLASSES - 1;
        while (k > 0 && size[i] < bg_cluster_class_min(k))
            k--;
        f[k] += (double)size[i] / N;
        *largest = size[i] > *largest ? size[i] : *largest;
    }
    free(x);
    free(parent);
}

static void test_sheared(double phi)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 512;
    p.phi = phi;
    p.Q = 1;
    p.rate = 1e-3;
    p.seed = 11;
    bg_system *s = NULL;
    CHECK(bg_system_create(&p, &s, NULL, 0) == BG_OK);
    for (int round = 0; s && round < 4; round++) {
        CHECK(bg_integrate(s, 700) == BG_OK);
        double f[BG_CLUSTER_CLASSES], largest, g[BG_CLUSTER_CLASSES], big;
        CHECK(bg_clusters(s, f, &largest) == 0);
        brute_force(s, g, &big);
        double sum = 0;
        for (int k = 0; k < BG_CLUSTER_CLASSES; k++) {
            CHECK_NEAR(f[k], g[k], 1e-12);
            sum += f[k];
        }
        CHECK_NEAR(sum, 1.0, 1e-12);
        CHECK_NEAR(largest, big, 0);
    }
    bg_system_destroy(s);
}

int main(void)
{
    test_by_hand();
    test_sheared(0.80);
    test_sheared(0.86);  /* above jamming: one cluster spans the box */
    return CHECK_DONE();
}
