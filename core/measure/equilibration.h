/* equilibration.h — where a series' transient ends: the start whose
 * window has the smallest error of the mean (White's MSER, Simulation 69,
 * 323 (1997)), the error and the statistical inefficiency g from block
 * averages (stats.h). */
#ifndef BG_EQUILIBRATION_H
#define BG_EQUILIBRATION_H

#include <stddef.h>

/* A series shorter than this after a candidate start is not judged: its
 * g would rest on too few blocks. */
#define BG_EQUIL_MIN_TAIL 32

/* The start taken is the earliest whose error is within this factor of
 * the least over the candidates, the noise of a block error from 16 to 31
 * blocks (some 15-18%), and whose window's first tenth agrees with the
 * rest (equilibration.c). Chosen on test_equilibration's spikes: 1.05
 * lets the least fall late by chance, and both 1.05 and 1.1 start inside
 * the tail of a 10x spike in more than 5 of 100 seeds. */
#define BG_EQUIL_SLACK 1.2

/* The statistical inefficiency of x[0 .. n-1] (stride in doubles between
 * them): g = n err^2 / var, err the block-averaged error of the mean, var
 * the samples' variance; 1 for a constant or a single value, never below
 * 1; NaN where the error has not converged (stats.h). */
double bg_equil_inefficiency(const double *x, size_t n, size_t stride);

typedef struct bg_equil {
    size_t start;  /* first sample of the steady part */
    double g;      /* statistical inefficiency of x[start ..] */
    double n_eff;  /* (n - start) / g */
} bg_equil;

/* The candidate start among 0, step, 2 step, ... up to n / 2 (and leaving
 * at least max(BG_EQUIL_MIN_TAIL, n / 20) samples) whose error has converged
 * that minimises the error of the mean of x[start ..], var g / (n -
 * start); the earliest on ties. With too few samples for two candidates,
 * start 0; with none whose error converged, start 0 and g, n_eff NaN. */
bg_equil bg_equil_detect(const double *x, size_t n, size_t stride, size_t step);

/* The drift left in a window x[0 .. n-1]: the difference of the means of
 * its two halves over their combined errors, a z-score (Geweke's
 * diagnostic, Bayesian Statistics 4, 169 (1992), with halves for the
 * early and late parts), a half's error sqrt(2) times the window's where
 * its own has not converged; 0 for fewer than 2 BG_EQUIL_MIN_TAIL values
 * or a constant window, NaN where no error is known. */
double bg_equil_drift(const double *x, size_t n, size_t stride);

#endif
