/* clusters.c — clusters of touching disks, by union-find (clusters.h). */
#include "clusters.h"

#include <math.h>
#include <stdlib.h>

/* The root of i, halving the path on the way. */
static int32_t root(int32_t *parent, int32_t i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

int bg_clusters(const bg_system *s, double fraction[BG_CLUSTER_CLASSES], double *largest)
{
    const int N = s->N;
    int32_t *parent = malloc(2 * (size_t)N * sizeof *parent);
    if (!parent) {
        for (int k = 0; k < BG_CLUSTER_CLASSES; k++)
            fraction[k] = NAN;
        *largest = NAN;
        return -1;
    }
    int32_t *size = parent + N;
    for (int32_t i = 0; i < N; i++) {
        parent[i] = i;
        size[i] = 1;
    }
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, s->params.rate, sx, sy, svx);
    for (int32_t i = 0; i < N; i++)
        for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
            const int32_t j = s->nb.j[k];
            const int c = s->nb.image[k];
            const double dx = s->x[i] - s->x[j] + sx[c], dy = s->y[i] - s->y[j] + sy[c];
            const double dij = s->rad[i] + s->rad[j];
            if (!bg_touching(dx * dx + dy * dy, dij * dij))
                continue;
            int32_t a = root(parent, i), b = root(parent, j);
            if (a == b)
                continue;
            if (size[a] < size[b]) {  /* the smaller tree under the larger */
                int32_t t = a;
                a = b;
                b = t;
            }
            parent[b] = a;
            size[a] += size[b];
        }
    int64_t in_class[BG_CLUSTER_CLASSES] = {0};
    int32_t biggest = 0;
    for (int32_t i = 0; i < N; i++) {
        if (parent[i] != i)
            continue;  /* a root stands for its cluster */
        const int32_t n = size[i];
        int k = BG_CLUSTER_CLASSES - 1;
        while (k > 0 && n < bg_cluster_class_min(k))
            k--;
        in_class[k] += n;
        biggest = n > biggest ? n : biggest;
    }
    for (int k = 0; k < BG_CLUSTER_CLASSES; k++)
        fraction[k] = (double)in_class[k] / N;
    *largest = biggest;
    free(parent);
    return 0;
}
