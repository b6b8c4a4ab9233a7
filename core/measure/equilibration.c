/* equilibration.c — automatic detection of a transient (equilibration.h).
 *
 * Chodera's maximum effective sample size (J. D. Chodera, "A simple method
 * for automated equilibration detection in molecular simulations",
 * J. Chem. Theory Comput. 12, 1799 (2016); pymbar's detect_equilibration):
 * for each candidate start t0 the samples x[t0 ..] have statistical
 * inefficiency g(t0), and
 *
 *     N_eff(t0) = (n - t0) / g(t0);
 *
 * the transient ends at the t0 that maximises N_eff. A transient left in
 * the window inflates the variance of long blocks, so g grows faster than
 * the samples kept; discarding more than the transient throws samples away
 * for nothing. The method needs no threshold and no model of the
 * relaxation, and its byproducts, g and N_eff, are what the error of the
 * mean needs anyway (err^2 = var g / (n - t0)). It is chosen over MSER-5
 * (White 1997) for that reason: MSER's truncation rule gives no g, and its
 * minimum is known to fall spuriously near the end of a noisy series,
 * while N_eff there is small by construction.
 *
 * g here is the block-averaging estimate (stats.h) rather than pymbar's
 * integrated autocorrelation: g = n err^2 / var, err the largest
 * block-averaged error of the mean and var the samples' variance, so that
 * g and the error bars measure reports agree by construction. Every
 * candidate is a fresh pass over its tail: the blocks of a later start are
 * built from that start, never reused from an earlier one.
 *
 * A transient longer than the run has no steady part to find, and the
 * maximum of N_eff then falls anywhere in its slow tail. A window is
 * judged steady only if, besides starting within the run's first 90%
 * (measure.h), its two halves agree: Geweke's diagnostic (1992), the
 * difference of their means over the combined block errors. */
#include "equilibration.h"
#include <bagnold/stats.h>

#include <math.h>

double bg_equil_inefficiency(const double *x, size_t n, size_t stride)
{
    if (n < 2)
        return 1.0;
    bg_average a;
    bg_average_init(&a);
    for (size_t k = 0; k < n; k++)
        bg_average_add(&a, x[k * stride]);
    const double mean = bg_average_mean(&a);
    double var = 0.0;
    for (size_t k = 0; k < n; k++)
        var += (x[k * stride] - mean) * (x[k * stride] - mean);
    var /= n - 1.0;
    const double err = bg_average_error(&a);
    if (!(var > 0.0) || !isfinite(err))
        return 1.0;
    return fmax(1.0, n * err * err / var);
}

bg_equil bg_equil_detect(const double *x, size_t n, size_t stride, size_t step)
{
    size_t tail = n / 20 > BG_EQUIL_MIN_TAIL ? n / 20 : BG_EQUIL_MIN_TAIL;
    if (step < 1)
        step = 1;
    double g0 = bg_equil_inefficiency(x, n, stride);
    bg_equil best = {0, g0, n / g0};
    for (size_t t0 = step; t0 + tail <= n; t0 += step) {
        const double g = bg_equil_inefficiency(x + t0 * stride, n - t0, stride);
        const double n_eff = (n - t0) / g;
        if (n_eff > best.n_eff)
            best = (bg_equil){t0, g, n_eff};
    }
    return best;
}

double bg_equil_drift(const double *x, size_t n, size_t stride)
{
    if (n < 2 * BG_EQUIL_MIN_TAIL)
        return 0.0;
    double m[2], e[2];
    bg_stats_series(x, n / 2, stride, &m[0], &e[0]);
    bg_stats_series(x + (n - n / 2) * stride, n / 2, stride, &m[1], &e[1]);
    const double z = (m[1] - m[0]) / sqrt(e[0] * e[0] + e[1] * e[1]);
    return isfinite(z) ? z : 0.0;
}
