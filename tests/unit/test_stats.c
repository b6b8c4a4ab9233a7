/* test_stats.c — block-averaged errors against known answers: independent
 * samples (error sigma/sqrt(n)) and an AR(1) series with correlation a,
 * whose error of the mean is sigma sqrt((1 + a)/(1 - a) / n). */
#include "check.h"
#include "rng.h"
#include <bagnold/stats.h>

static double gauss(bg_rng *r)
{
    double u = bg_rng_uniform(r), v = bg_rng_uniform(r);
    return sqrt(-2.0 * log(1.0 - u)) * cos(2.0 * 3.14159265358979323846 * v);
}

int main(void)
{
    bg_rng r;
    bg_rng_seed(&r, 5);
    const int n = 1 << 18;

    /* independent samples, offset far from zero (the shift keeps precision) */
    bg_average a;
    bg_average_init(&a);
    for (int k = 0; k < n; k++)
        bg_average_add(&a, 1e6 + gauss(&r));
    CHECK_EQ_INT(bg_average_count(&a), n);
    CHECK_NEAR(bg_average_mean(&a), 1e6, 5.0 / sqrt(n));
    CHECK_NEAR(bg_average_error(&a), 1.0 / sqrt(n), 0.15 / sqrt(n));

    /* AR(1): the naive error is too small by sqrt((1+a)/(1-a)) = 7.1 */
    const double c = 0.96, sigma = 1.0 / sqrt(1.0 - c * c);
    const double exact = sigma * sqrt((1.0 + c) / (1.0 - c) / n);
    int within = 0;
    for (int trial = 0; trial < 10; trial++) {
        bg_average_init(&a);
        double x = gauss(&r) * sigma;
        for (int k = 0; k < n; k++) {
            x = c * x + gauss(&r);
            bg_average_add(&a, x);
        }
        double err = bg_average_error(&a);
        CHECK(err > 0.6 * exact && err < 1.6 * exact);
        within += fabs(bg_average_mean(&a)) < 2.0 * err;
        if (trial == 0)
            fprintf(stderr, "AR(1): block error %.4g, exact %.4g, naive %.4g\n", err, exact,
                    sigma / sqrt(n));
    }
    CHECK(within >= 8);  /* the error bar covers the truth about 95% of the time */

    /* a window too short for its correlation (AR(1) with c = 0.995, a
     * correlation time of some 200 samples, in 1000 samples: blocks of 62
     * at the 16-block level) has no error, only its lower bound: the old
     * rule, the largest naive error over the levels with 16 blocks, gave
     * the bound as the error, some 3 times too small */
    {
        const double cc = 0.995, sd = 1.0 / sqrt(1.0 - cc * cc);
        const double truth = sd * sqrt((1.0 + cc) / (1.0 - cc) / 1000);
        int unknown = 0, bound_low = 0;
        for (int trial = 0; trial < 20; trial++) {
            bg_average_init(&a);
            double x = gauss(&r) * sd;
            for (int k = 0; k < 1000; k++) {
                x = cc * x + gauss(&r);
                bg_average_add(&a, x);
            }
            unknown += isnan(bg_average_error(&a));
            bound_low += bg_average_error_bound(&a) < 0.6 * truth;
        }
        fprintf(stderr, "AR(1) c = 0.995 in 1000 samples: error unknown in %d of 20, its bound "
                "below 0.6 of the truth in %d\n", unknown, bound_low);
        CHECK(unknown >= 18);
        CHECK(bound_low >= 18);
    }

    /* a constant: error 0, known */
    bg_average_init(&a);
    for (int k = 0; k < 100; k++)
        bg_average_add(&a, 2.5);
    CHECK_NEAR(bg_average_error(&a), 0.0, 0);

    /* too few values: no error bar */
    bg_average_init(&a);
    CHECK(isnan(bg_average_mean(&a)));
    bg_average_add(&a, 3.0);
    CHECK(isnan(bg_average_error(&a)));
    CHECK_NEAR(bg_average_mean(&a), 3.0, 0);
    for (int k = 0; k < BG_MIN_BLOCKS - 2; k++)  /* fewer than the levels need */
        bg_average_add(&a, gauss(&r));
    CHECK(isnan(bg_average_error(&a)) && isfinite(bg_average_error_bound(&a)));

    /* combining runs */
    double m[] = {1.0, 2.0, 3.0}, e[] = {0.1, 0.1, 0.1}, mean, err;
    bg_stats_combine(m, e, 3, &mean, &err);
    CHECK_NEAR(mean, 2.0, 1e-15);
    CHECK_NEAR(err, 1.0 / sqrt(3.0), 1e-12);   /* scatter dominates */
    double m2[] = {1.0, 1.0}, e2[] = {0.4, 0.3};
    bg_stats_combine(m2, e2, 2, &mean, &err);
    CHECK_NEAR(err, 0.25, 1e-12);              /* propagated: sqrt(0.16 + 0.09)/2 */
    bg_stats_combine(m, e, 1, &mean, &err);
    CHECK_NEAR(mean, 1.0, 0);
    CHECK_NEAR(err, 0.1, 0);
    return CHECK_DONE();
}
