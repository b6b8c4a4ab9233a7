/* stress.h — what the engine itself computes of the observables (internal
 * to the core): a sample's stresses, energies and dissipation, which the
 * barostat reads at its steps and the measurement's bg_observe
 * (observe.h) completes with the clusters, and the barostat's work not
 * yet booked, which a sample adds to be of one instant. */
#ifndef BG_STRESS_H
#define BG_STRESS_H

#include <bagnold/observe.h>
#include "system_impl.h"

/* Observes s now as bg_observe does (observe.h), without the clusters. */
void bg_observe_stress(const bg_system *s, bg_sample *out);

/* The work of the barostat's steps since its last reading, not yet in
 * box_work, by the trapezoid rule with p_el now (0 without a barostat):
 * what an observation adds to box_work to be of one instant with the
 * energies (barostat.h). */
double bg_stress_open_work(const bg_system *s, double p_el);

#endif
