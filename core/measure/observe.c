/* observe.c — a configuration's observables (observe.h): the engine's
 * stresses, energies and dissipation (stress.c) and the clusters of
 * touching disks (clusters.c). */
#include <bagnold/observe.h>

#include "clusters.h"
#include "stress.h"
#include "system_impl.h"

void bg_observe(const bg_system *s, bg_sample *out)
{
    bg_observe_stress(s, out);
    bg_clusters(s, out->cluster, &out->largest);  /* NaN if out of memory */
}
