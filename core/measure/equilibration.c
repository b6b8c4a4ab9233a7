/* equilibration.c — automatic detection of a transient (equilibration.h).
 *
 * The start t0 whose window x[t0 ..] has the smallest error of the mean,
 *
 *     err^2(t0) = var(t0) g(t0) / (n - t0),
 *
 * var the window's variance and g its statistical inefficiency: White's
 * marginal standard error rule (MSER, Simulation 69, 323 (1997)), with
 * the batch means of MSER-5 replaced by the converged block error of
 * stats.h. A transient left in the window raises its variance (a spike
 * that relaxes within a few correlation times, however large) or its g
 * (a slow relaxation); discarding more than the transient throws samples
 * away for nothing. Chodera's maximum of N_eff = (n - t0) / g alone (J.
 * Chem. Theory Comput. 12, 1799 (2016)), which this file used before, is
 * blind to the first kind: a spike 1000 times the steady value relaxing
 * over 1% of a run raises var and err alike and leaves g as it is, so the
 * window kept it (test_equilibration). MSER's known fault, a spurious
 * minimum near the end of a series, is kept off by the candidates, which
 * lie in the first half (as MSER's practice has it): a late window's short
 * tail sees too little of a slow wander, so its variance and g are both
 * too small (the energy of runs at N 256 had its minimum at 0.86-0.92).
 *
 * g = n err^2 / var, err the block-averaged error (stats.h), so that g and
 * the error bars measure reports agree by construction. Every candidate
 * is a fresh pass over its tail: the blocks of a later start are built
 * from that start, never reused from an earlier one. A candidate whose
 * error has not converged (its longest blocks still correlated, as a
 * transient left in it makes them) has no error and is passed over; with
 * no candidate converged the start is 0 and g NaN, and the run is not
 * steady: so is a relaxation that outlasts half the run. A window is
 * judged steady only if, besides an error that converged, its two halves
 * agree: Geweke's diagnostic (1992),
 * the difference of their means over their combined errors, a half's
 * error from the window's (sqrt 2 times it) where its own has not
 * converged. */
#include "equilibration.h"
#include <bagnold/stats.h>

#include <math.h>
#include <stdlib.h>

/* The variance of x[0 .. n-1] and its block error's g (NaN where that has
 * not converged; 1 for a constant or a single value). */
static double inefficiency(const double *x, size_t n, size_t stride, double *var)
{
    *var = 0.0;
    if (n < 2)
        return 1.0;
    bg_average a;
    bg_average_init(&a);
    for (size_t k = 0; k < n; k++)
        bg_average_add(&a, x[k * stride]);
    const double mean = bg_average_mean(&a);
    for (size_t k = 0; k < n; k++)
        *var += (x[k * stride] - mean) * (x[k * stride] - mean);
    *var /= n - 1.0;
    if (!(*var > 0.0))
        return 1.0;
    const double err = bg_average_error(&a);
    return isfinite(err) ? fmax(1.0, n * err * err / *var) : NAN;
}

double bg_equil_inefficiency(const double *x, size_t n, size_t stride)
{
    double var;
    return inefficiency(x, n, stride, &var);
}

/* Whether the first tenth of a window x[0 .. n-1] agrees with the rest
 * within 2 combined errors, as a transient left at its start would not;
 * rest_err2 is the squared error of the rest's mean, whose samples
 * scaled to the head's number give the head's. */
static int head_agrees(const double *x, size_t n, size_t stride, double rest_err2)
{
    const size_t head = n / 10;
    if (head < 1 || !isfinite(rest_err2))
        return 1;
    double sum_head = 0.0, sum_rest = 0.0;
    for (size_t k = 0; k < n; k++)
        *(k < head ? &sum_head : &sum_rest) += x[k * stride];
    const double d = sum_head / head - sum_rest / (n - head);
    return d * d <= 4.0 * rest_err2 * (1.0 + (double)(n - head) / head);
}

/* The candidate nearest the start of the rest of candidate j's window,
 * past its first tenth. */
static size_t rest_of(size_t j, size_t n, size_t step, size_t candidates)
{
    const size_t k = j + ((n - j * step) / 10 + step / 2) / step;
    return k < candidates ? k : candidates - 1;
}

bg_equil bg_equil_detect(const double *x, size_t n, size_t stride, size_t step)
{
    size_t tail = n / 20 > BG_EQUIL_MIN_TAIL ? n / 20 : BG_EQUIL_MIN_TAIL;
    if (step < 1)
        step = 1;
    /* candidates in the first half only: a late window's short tail sees
     * too little of a slow wander, its variance and g both too small, and
     * MSER would take it (E of a run at N 256 did, at 0.86-0.92 of it) */
    const size_t last = n / 2 < n - tail ? n / 2 : (n > tail ? n - tail : 0);
    size_t candidates = 1 + last / step;
    double *err2 = malloc(candidates * sizeof *err2), *gs = malloc(candidates * sizeof *gs);
    bg_equil best = {0, NAN, NAN};
    if (!err2 || !gs) {
        free(err2);
        free(gs);
        return best;
    }
    double least = INFINITY;
    size_t pick = 0;  /* the least's candidate, the first that has it */
    for (size_t j = 0; j < candidates; j++) {
        const size_t t0 = j * step;
        double var;
        gs[j] = inefficiency(x + t0 * stride, n - t0, stride, &var);
        err2[j] = isfinite(gs[j]) ? var * gs[j] / (n - t0) : INFINITY;
        if (err2[j] < least)
            least = err2[j], pick = j;
    }
    /* the earliest start within the noise of the least error (the least
     * itself, among many noisy candidates, falls late by chance) whose
     * window's head agrees with the rest of it; failing that, the least */
    for (size_t j = 0; j < candidates; j++)
        if (err2[j] <= BG_EQUIL_SLACK * BG_EQUIL_SLACK * least
            && head_agrees(x + j * step * stride, n - j * step, stride,
                           err2[rest_of(j, n, step, candidates)])) {
            pick = j;
            break;
        }
    if (isfinite(least))
        best = (bg_equil){pick * step, gs[pick], (n - pick * step) / gs[pick]};
    free(err2);
    free(gs);
    return best;
}

double bg_equil_drift(const double *x, size_t n, size_t stride)
{
    if (n < 2 * BG_EQUIL_MIN_TAIL)
        return 0.0;
    double m[2], e[2], whole, err = NAN;
    bg_stats_series(x, n / 2, stride, &m[0], &e[0]);
    bg_stats_series(x + (n - n / 2) * stride, n / 2, stride, &m[1], &e[1]);
    /* a half whose own error has not converged has the window's
     * correlation on half its samples: sqrt(2) err */
    if (!isfinite(e[0]) || !isfinite(e[1]))
        bg_stats_series(x, n, stride, &whole, &err);
    for (int h = 0; h < 2; h++)
        if (!isfinite(e[h]))
            e[h] = sqrt(2.0) * err;
    const double d = sqrt(e[0] * e[0] + e[1] * e[1]);
    return d == 0.0 ? 0.0 : (m[1] - m[0]) / d;
}
