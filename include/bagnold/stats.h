/* stats.h — means and error bars of correlated time series.
 *
 * Block averaging (Flyvbjerg & Petersen 1989), online: samples are paired
 * into blocks of 2, 4, 8, ... as they arrive, and each level k keeps the
 * sums of its block means. The naive error of the mean at level k,
 * sqrt(var_k / n_k), grows with k until blocks are longer than the
 * correlation time, then levels off. The reported error is the largest
 * over the levels with at least BG_MIN_BLOCKS blocks: correlated samples
 * cannot shrink it, and too few blocks cannot make it noise. O(log n)
 * memory, so a user's average of 10^9 values costs nothing. */
#ifndef BG_STATS_H
#define BG_STATS_H

#include <stddef.h>
#include <stdint.h>

#define BG_AVERAGE_LEVELS 64
#define BG_MIN_BLOCKS 16

typedef struct bg_average_level {
    int64_t n;
    double sum, sum2;  /* of (block mean - shift) */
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
/* The block-averaged error of the mean; NaN with fewer than 2 values. */
double bg_average_error(const bg_average *a);

/* Mean and error of n values x[0 .. n-1] (stride in doubles between them). */
void bg_stats_series(const double *x, size_t n, size_t stride, double *mean, double *err);

/* Combines independent estimates (means m[k] with errors e[k]) into one:
 * the plain mean, with the larger of the scatter's standard error and the
 * propagated error sqrt(sum e^2)/n, so that neither few runs nor short
 * runs make it look better than it is. With n = 1 it is that estimate. */
void bg_stats_combine(const double *m, const double *e, size_t n, double *mean, double *err);

#endif
