/* clusters.h — clusters of touching disks (the reference's closing
 * question: are collisions binary, or correlated, on either side of Q*?).
 *
 * At one instant, disks in contact (bg_touching) are joined, and a cluster
 * is a connected set (union-find over the contacts). What a sample keeps:
 * the fractions of the disks in clusters of 1 (no contact), 2 (a binary
 * collision), 3-4, 5-9 and 10 or more disks, and the size of the largest
 * cluster. */
#ifndef BG_CLUSTERS_H
#define BG_CLUSTERS_H

#include <bagnold/observe.h>
#include "system_impl.h"

/* The smallest size of class k (k < BG_CLUSTER_CLASSES). */
static inline int bg_cluster_class_min(int k)
{
    static const int min[BG_CLUSTER_CLASSES] = {1, 2, 3, 5, 10};
    return min[k];
}

/* The fractions of s's disks in each class of cluster size, and the size
 * of the largest cluster; 0 after filling them, -1 if out of memory (then
 * NaN). */
int bg_clusters(const bg_system *s, double fraction[BG_CLUSTER_CLASSES], double *largest);

#endif
