/* test_equilibration.c — the detector of transients against series whose
 * transient is known: an exponential relaxation A sd exp(-k / tau) on an
 * AR(1) noise of correlation c and standard deviation sd. Its bias falls
 * to one sd at t* = tau ln A; with A = 20 and tau = n / 20, t* = 0.15 n.
 * The band [0.10, 0.40] n holds the detected start in at least 90 of 100
 * seeds (measured: 2.5% and 97.5% quantiles 0.12 n and 0.44 n over 400):
 * neither a detector that keeps everything (0) nor the paper's half (0.5)
 * lies in it. The steady judgement of measure.h (start within half the
 * run, an error that converged, halves within BG_STEADY_MAX_DRIFT errors)
 * passes a stationary series and fails most transients longer than the
 * run. */
#include "check.h"
#include "equilibration.h"
#include <bagnold/measure.h>
#include "rng.h"

#include <stdlib.h>

static double gauss(bg_rng *r)
{
    double u = bg_rng_uniform(r), v = bg_rng_uniform(r);
    return sqrt(-2.0 * log(1.0 - u)) * cos(2.0 * 3.14159265358979323846 * v);
}

/* x[k] = A sd exp(-k / tau) + AR(1) noise of correlation c, sd its sd. */
static void relaxing(double *x, size_t n, double A, double tau, double c, unsigned seed)
{
    bg_rng r;
    bg_rng_seed(&r, seed);
    const double sd = 1.0 / sqrt(1.0 - c * c);
    double e = gauss(&r) * sd;
    for (size_t k = 0; k < n; k++) {
        e = c * e + gauss(&r);
        x[k] = A * sd * exp(-(double)k / tau) + e;
    }
}

static int steady(const double *x, size_t n, bg_equil e)
{
    return e.start <= BG_STEADY_MAX_TRANSIENT * n
           && fabs(bg_equil_drift(x + e.start, n - e.start, 1)) <= BG_STEADY_MAX_DRIFT;
}

int main(void)
{
    const size_t n = 2000;
    double *x = malloc(2 * n * sizeof *x);
    const double c = 0.9;

    /* the statistical inefficiency of AR(1): (1 + c) / (1 - c) = 19 */
    {
        const size_t long_n = 1 << 18;
        double *y = malloc(long_n * sizeof *y);
        relaxing(y, long_n, 0.0, 1.0, c, 1);
        const double g = bg_equil_inefficiency(y, long_n, 1);
        fprintf(stderr, "AR(1) c = %g: g = %.3g, exact %.3g\n", c, g, (1 + c) / (1 - c));
        /* the error's correction is conservative for AR(1) (stats.h): over
         * 200 seeds at n = 2^16, g / 19 has median 1.35 and 99% below 2.14;
         * never below 1 by more than the noise of the longest blocks */
        CHECK(g > 0.9 * 19 && g < 2.5 * 19);
        free(y);
    }

    /* the detected start of a known transient */
    int in_band = 0, covered = 0;
    double lo = 1, hi = 0;
    for (unsigned seed = 0; seed < 100; seed++) {
        relaxing(x, n, 20.0, n / 20.0, c, 100 + seed);
        const bg_equil e = bg_equil_detect(x, n, 1, n / 100);
        const double f = (double)e.start / n;
        lo = fmin(lo, f);
        hi = fmax(hi, f);
        in_band += f >= 0.10 && f <= 0.40;
        /* what is left of the transient is within the error it reports */
        double mean = 0;
        for (size_t k = e.start; k < n; k++)
            mean += x[k];
        mean /= (double)(n - e.start);
        const double err = sqrt(e.g / (n - e.start)) / sqrt(1 - c * c);
        covered += fabs(mean) < 2.0 * err;
        CHECK_NEAR(e.n_eff, (n - e.start) / e.g, 1e-9 * n);
    }
    fprintf(stderr, "start of the transient (t* = 0.15 n): %d of 100 seeds in [0.10, 0.40] n, "
            "range [%.2f, %.2f] n; mean within 2 errors in %d\n", in_band, lo, hi, covered);
    CHECK(in_band >= 90);
    CHECK(covered >= 85);

    /* stationary series are steady; transients longer than the run mostly not */
    int still = 0, relaxing_found = 0;
    for (unsigned seed = 0; seed < 100; seed++) {
        relaxing(x, n, 0.0, 1.0, c, 300 + seed);
        still += steady(x, n, bg_equil_detect(x, n, 1, n / 100));
        relaxing(x, n, 20.0, 2.0 * n, c, 500 + seed);
        relaxing_found += !steady(x, n, bg_equil_detect(x, n, 1, n / 100));
    }
    fprintf(stderr, "steady: %d of 100 stationary series; not steady: %d of 100 relaxing "
            "with tau = 2 n\n", still, relaxing_found);
    CHECK(still >= 95);
    CHECK(relaxing_found >= 50);

    /* A start-up spike K times the steady value mu over the first 1%, then
     * relaxing exponentially, its bias b_k reaching one noise sd at t1 = 6%
     * of the series (tau = 5% n / ln((K - 1) mu / sd)), on AR(1) noise. In
     * at least 95 of 100 seeds the window starts past the relaxation (what
     * is left of it, sum b_k / (n - start) over the window, biases the mean
     * by less than half the window's error), yet within three relaxation
     * times of t1, and its mean is within 3 errors of mu. */
    for (double K = 10; K <= 1000; K *= 10) {
        const double sd = 1.0 / sqrt(1.0 - c * c), mu = 2.0 * sd;
        const double t1 = 0.06 * n, tau = 0.05 * n / log((K - 1) * mu / sd);
        int past = 0, near = 0;
        size_t first = n, last = 0;
        for (unsigned seed = 0; seed < 100; seed++) {
            relaxing(x, n, 0.0, 1.0, c, 700 + seed);
            double *b = x + n;  /* the transient alone, in the second half of the buffer */
            for (size_t k = 0; k < n; k++) {
                b[k] = (K - 1) * mu * (k < n / 100 ? 1.0 : exp(-(k - n / 100.0) / tau));
                x[k] += mu + b[k];
            }
            const bg_equil e = bg_equil_detect(x, n, 1, n / 100);
            double mean, err, bias = 0;
            bg_stats_series(x + e.start, n - e.start, 1, &mean, &err);
            for (size_t k = e.start; k < n; k++)
                bias += b[k] / (n - e.start);
            past += bias < err && e.start <= t1 + 3.0 * tau;
            near += fabs(mean - mu) <= 3.0 * err;
            first = e.start < first ? e.start : first;
            last = e.start > last ? e.start : last;
        }
        fprintf(stderr, "spike %gx over 1%%, relaxed at %.0f: start past it in %d of 100 "
                "(range %zu..%zu, tau %.0f); mean within 3 errors in %d\n", K, t1, past, first,
                last, tau, near);
        CHECK(past >= 95);
        CHECK(near >= 95);
    }

    /* too short to judge: all of it */
    const bg_equil e = bg_equil_detect(x, 10, 1, 1);
    CHECK_EQ_INT(e.start, 0);
    free(x);
    return CHECK_DONE();
}
