/* test_physics.c — validations of the sheared steady state.
 *
 *   test_physics balance short|long
 *     1. exact energy balance: d(E_el + E_kin)/dt = W - D at every instant,
 *        so over each step E changes by the trapezoid of W - D, to O(dt^2);
 *        this checks the stress tensor, the dissipation rate and the
 *        Lees–Edwards velocity shifts together, step by step.
 *     2. in steady shear <W> = <D> within the error bar of <W - D>.
 *   test_physics regression
 *     fixed-seed B_p and B_sigma of a small system. A REGRESSION CHECK of
 *     the default build (no -march=native): the values are this code's own
 *     output, not physics; they guard against unintended changes. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "make_system.h"
#include <bagnold/measure.h>
#include "integrate.h"

#define REGRESSION_BP 3.318971416610e+02
#define REGRESSION_BS 5.577574935001e+01

/* Largest per-step residual of the balance relative to the flux, over
 * 4000 steps of step dt (after 0.05 strain from a random start). */
static double exact_balance_at(double phi, double Q, double rate, double dt_factor)
{
    bg_system *s = make_system(256, phi, Q, rate, 21);
    int64_t steps;
    bg_steps_for_strain(s, 0.05, &steps);
    CHECK(bg_advance(s, steps, NULL, NULL) == BG_OK);
    CHECK(bg_system_set_dt(s, dt_factor * s->dt) == BG_OK);
    bg_sample a, b;
    bg_observe(s, &a);
    double worst = 0.0, scale = 0.0, work = 0.0, change = 0.0;
    for (int k = 0; k < 4000; k++) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        bg_observe(s, &b);
        double dE = (b.E_el + b.E_kin) - (a.E_el + a.E_kin);
        double flux = 0.5 * s->dt * ((a.W - a.D) + (b.W - b.D));
        worst = fmax(worst, fabs(dE - flux));
        scale = fmax(scale, 0.5 * s->dt * (a.W + a.D + b.W + b.D));
        work += flux;
        change += dE;
        a = b;
    }
    fprintf(stderr, "phi %.2f Q %g rate %g dt %g: per-step residual %.2e of flux %.2e; "
            "over the run dE = %.5e, integral (W - D) dt = %.5e\n",
            phi, Q, rate, s->dt, worst, scale, change, work);
    CHECK_NEAR(change, work, 0.02 * fabs(work) + 1e-3 * scale);
    bg_system_destroy(s);
    return worst / scale;
}

/* The residual is the integrator's error (the dashpot force jumps where
 * contacts start and end): small at the default step, and it shrinks
 * with the step. */
static void exact_balance(double phi, double Q, double rate)
{
    double r1 = exact_balance_at(phi, Q, rate, 1.0), r2 = exact_balance_at(phi, Q, rate, 0.5);
    CHECK(r1 < 0.15);
    CHECK(r2 < r1 / 1.5);
}

static void steady_balance(int N, double Q, double rate, double strain)
{
    bg_system *s = make_system(N, 0.80, Q, rate, 31);
    int64_t steps, every;
    bg_steps_for_strain(s, strain, &steps);
    bg_steps_for_strain(s, 0.002, &every);
    bg_measurement m;
    bg_measure_opts o = {.steps = steps, .every = every, .discard = 0.5};
    CHECK(bg_measure(s, &o, &m) == BG_OK);
    /* <W - D> with its own block error (W and D are correlated) */
    size_t first = m.nseries - (size_t)m.used;
    bg_average diff;
    bg_average_init(&diff);
    for (size_t k = first; k < m.nseries; k++)
        bg_average_add(&diff, m.series[k].W - m.series[k].D);
    double mean = bg_average_mean(&diff), err = bg_average_error(&diff);
    double D = m.q[BG_Q_D].mean;
    fprintf(stderr, "N %d Q %g rate %g strain %g: <W> = %.5e, <D> = %.5e, <W - D> = %.2e +- %.2e"
            " (Bp = %.4g +- %.2g, Bs = %.4g +- %.2g)\n", N, Q, rate, strain,
            m.q[BG_Q_W].mean, D, mean, err, m.q[BG_Q_Bp].mean, m.q[BG_Q_Bp].err,
            m.q[BG_Q_Bs].mean, m.q[BG_Q_Bs].err);
    CHECK(fabs(mean) < 3.0 * err);
    CHECK(err < 0.1 * D);  /* the test has the power to see a 30% imbalance */
    bg_measurement_free(&m);
    bg_system_destroy(s);
}

static void regression(void)
{
    bg_system *s = make_system(128, 0.80, 1.0, 1e-3, 4);
    int64_t steps, every;
    bg_steps_for_strain(s, 0.2, &steps);
    bg_steps_for_strain(s, 0.002, &every);
    bg_measurement m;
    bg_measure_opts o = {.steps = steps, .every = every, .discard = 0.5};
    CHECK(bg_measure(s, &o, &m) == BG_OK);
    double Bp = m.q[BG_Q_Bp].mean, Bs = m.q[BG_Q_Bs].mean;
    fprintf(stderr, "regression: Bp = %.12e, Bs = %.12e\n", Bp, Bs);
    CHECK_NEAR(Bp, REGRESSION_BP, 1e-8 * fabs(REGRESSION_BP));
    CHECK_NEAR(Bs, REGRESSION_BS, 1e-8 * fabs(REGRESSION_BS));
    bg_measurement_free(&m);
    bg_system_destroy(s);
}

int main(int argc, char **argv)
{
    if (argc >= 2 && !strcmp(argv[1], "regression")) {
        regression();
    } else if (argc >= 3 && !strcmp(argv[1], "balance")) {
        int lng = !strcmp(argv[2], "long");
        exact_balance(0.80, 1.0, 1e-3);
        exact_balance(0.60, 10.0, 1e-3);
        if (lng) {
            exact_balance(0.83, 0.2, 1e-4);
            steady_balance(1024, 1.0, 1e-4, 5.0);
            steady_balance(1024, 20.0, 1e-4, 5.0);
        } else {
            steady_balance(256, 1.0, 1e-3, 4.0);
        }
    } else {
        fprintf(stderr, "usage: test_physics balance short|long | regression\n");
        return 2;
    }
    return CHECK_DONE();
}
