/* stats.h — means and error bars of correlated time series.
 *
 * Block averaging (Flyvbjerg & Petersen 1989), online: samples are paired
 * into blocks of 2, 4, 8, ... as they arrive, and each level k keeps the
 * sums of its block means and of the products of consecutive ones. The
 * naive error of the mean at level k, sqrt(var_k / n_k), grows with k
 * until blocks are longer than the correlation time, then levels off.
 * Where it has not levelled off, consecutive block means are still
 * correlated, and the naive error is a lower bound: each level's error is
 * corrected for the lag-1 correlation rho_k of its block means as an
 * AR(1) sequence's is, by sqrt((1 + rho_k) / (1 - rho_k)), where rho_k is
 * significant (beyond two standard errors, 2 / sqrt(n_k)), and the error
 * is the largest corrected one over the levels with at least
 * BG_MIN_BLOCKS blocks. It is known to have converged only if the top
 * such level's block means are not correlated beyond three standard
 * errors; where they are,
 * the window is too short for its correlations and the error is NaN,
 * never a lower bound passed off as an error. Calibrated against
 * independent runs in doc/ERRORS.md. O(log n) memory, so a user's average
 * of 10^9 values costs nothing. */
#ifndef BG_STATS_H
#define BG_STATS_H

#include <stddef.h>
#include <stdint.h>

#define BG_AVERAGE_LEVELS 64
#define BG_MIN_BLOCKS 16

typedef struct bg_average_level {
    int64_t n;
    double sum, sum2;  /* of (block mean - shift) */
    double lag;        /* of the products of consecutive block means */
    double first, last;
    double pending;
    int has_pending;
} bg_average_level;

typedef struct bg_average {
    int64_t n;
    double shift;      /* the first value: sums are taken about it */
    bg_average_level level[BG_AVERAGE_LEVELS];
} bg_average;

void bg_average_init(bg_average *a);
void bg_average_add(bg_average *a, double x);
int64_t bg_average_count(const bg_average *a);
/* NaN when empty. */
double bg_average_mean(const bg_average *a);
/* The block-averaged error of the mean, corrected level by level for the
 * correlation left between blocks; NaN where it has not converged (the top
 * level's blocks still correlated) or with fewer than BG_MIN_BLOCKS values;
 * 0 for a constant series. */
double bg_average_error(const bg_average *a);
/* The old rule, a lower bound where the error has not converged: the
 * largest naive error over the levels with BG_MIN_BLOCKS blocks or more
 * (level 0's with fewer values); NaN with fewer than 2. For a message
 * that says how small the error is at least, never as the error. */
double bg_average_error_bound(const bg_average *a);

/* Mean and error of n values x[0 .. n-1] (stride in doubles between them). */
void bg_stats_series(const double *x, size_t n, size_t stride, double *mean, double *err);

/* Combines independent estimates (means m[k] with errors e[k]) into one:
 * the plain mean, with the larger of the scatter's standard error and the
 * propagated error sqrt(sum e^2)/n, so that neither few runs nor short
 * runs make it look better than it is. With n = 1 it is that estimate. */
void bg_stats_combine(const double *m, const double *e, size_t n, double *mean, double *err);

#endif
