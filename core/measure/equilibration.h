/* equilibration.h — where a series' transient ends: the start that
 * maximises the effective number of independent samples after it
 * (Chodera, J. Chem. Theory Comput. 12, 1799 (2016)), with the statistical
 * inefficiency g from block averages (stats.h). */
#ifndef BG_EQUILIBRATION_H
#define BG_EQUILIBRATION_H

#include <stddef.h>

/* A series shorter than this after a candidate start is not judged: its
 * g would rest on too few blocks. */
#define BG_EQUIL_MIN_TAIL 32

/* The statistical inefficiency of x[0 .. n-1] (stride in doubles between
 * them): g = n err^2 / var, err the block-averaged error of the mean, var
 * the samples' variance; 1 for a constant or too short series, never
 * below 1. */
double bg_equil_inefficiency(const double *x, size_t n, size_t stride);

typedef struct bg_equil {
    size_t start;  /* first sample of the steady part */
    double g;      /* statistical inefficiency of x[start ..] */
    double n_eff;  /* (n - start) / g */
} bg_equil;

/* The candidate start among 0, step, 2 step, ... (those that leave at
 * least max(BG_EQUIL_MIN_TAIL, n / 20) samples) that maximises
 * (n - start) / g(x[start ..]); the earliest on ties. With too few samples
 * for two candidates, start 0. */
bg_equil bg_equil_detect(const double *x, size_t n, size_t stride, size_t step);

/* The drift left in a window x[0 .. n-1]: the difference of the means of
 * its two halves over their combined block errors, a z-score (Geweke's
 * diagnostic, Bayesian Statistics 4, 169 (1992), with halves for the
 * early and late parts); 0 for fewer than 2 BG_EQUIL_MIN_TAIL values. */
double bg_equil_drift(const double *x, size_t n, size_t stride);

#endif
