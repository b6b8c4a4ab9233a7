/* mixture.h — the disks' diameters from a size spec (mixture.c): the
 * engine's side of bg_mixture (params.h). */
#ifndef BG_MIXTURE_H
#define BG_MIXTURE_H

#include <stddef.h>
#include <bagnold/params.h>
#include "rng.h"

/* Checks p->mixture (with p->N: each size gets a disk); BG_EINVAL with a
 * message naming the problem. */
bg_status bg_mixture_check(const bg_params *p, char *msg, size_t len);

/* The N diameters of p's rule into d, by slot; a polydispersity draws
 * them from rng, the others draw nothing. */
void bg_mixture_diameters(const bg_params *p, bg_rng *rng, double *d);

/* The box side at which the N disks of diameters d fill phi (mixture.c:
 * for the ratio rule bit for bit bg_params_box_side). */
double bg_mixture_box_side(int N, const double *d, double phi);

/* The factor on the paper's (or the overdamped) default step:
 * min(1, d_min^2); exactly 1 for the ratio rule. */
double bg_mixture_step_scale(const bg_params *p);

/* Whether the N radii rad (p->N of them) are disks the mixture can give:
 * a discrete one's sizes in its counts, a polydispersity's within its
 * range; 0 with a message if not. */
int bg_mixture_radii_fit(const bg_params *p, const double *rad, char *msg, size_t len);

#endif
