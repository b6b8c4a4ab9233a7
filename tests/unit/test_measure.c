/* test_measure.c — a measurement's averages are consistent with each
 * other and with the raw counters: parts add up to totals, ratios are
 * ratios of means, event statistics match the tracker's counts. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "make_system.h"
#include <bagnold/measure.h>
#include "system_impl.h"

int main(void)
{
    bg_system *s = make_system(256, 0.80, 2.0, 1e-3, 9);
    const bg_params p = *bg_system_params(s);
    int64_t steps, every;
    CHECK(bg_steps_for_strain(s, 0.5, &steps) == BG_OK);
    CHECK(bg_advance(s, steps, NULL, NULL) == BG_OK);
    CHECK_NEAR(s->strain, 0.5, 1e-12);
    CHECK(bg_steps_for_strain(s, 1.0, &steps) == BG_OK);
    CHECK(bg_steps_for_strain(s, 0.005, &every) == BG_OK);
    CHECK_EQ_INT(steps, 10000);
    CHECK_EQ_INT(every, 50);

    bg_events before = s->events;
    double t0 = s->time;
    bg_measurement m;
    bg_measure_opts o = {.steps = steps, .every = every, .discard = 0.5};
    CHECK(bg_measure(s, &o, &m) == BG_OK);
    CHECK_EQ_INT(m.nseries, 200);
    CHECK_EQ_INT(m.used, 100);
    CHECK_NEAR(s->strain, 1.5, 1e-12);
    const bg_estimate *q = m.q;
#define MEAN(x) q[BG_Q_##x].mean
#define ERR(x) q[BG_Q_##x].err
    CHECK_NEAR(MEAN(Bp), MEAN(Bp_el) + MEAN(Bp_dis) + MEAN(Bp_kin), 1e-9 * MEAN(Bp));
    CHECK_NEAR(MEAN(Bs), MEAN(Bs_el) + MEAN(Bs_dis) + MEAN(Bs_kin), 1e-9 * MEAN(Bp));
    CHECK_NEAR(MEAN(mu), MEAN(Bs) / MEAN(Bp), 1e-12);
    CHECK_NEAR(MEAN(I), 1.0 / sqrt(MEAN(Bp)), 1e-9);
    CHECK_NEAR(MEAN(p), MEAN(Bp) * p.rate * p.rate, 1e-9 * MEAN(p));
    CHECK_NEAR(MEAN(sigma_dev), hypot(MEAN(dp), MEAN(Bs)), 1e-12 * MEAN(Bp));
    /* the anisotropy's parts add up to it, and each is its own tensor's */
    CHECK_NEAR(MEAN(dp), MEAN(dp_el) + MEAN(dp_dis) + MEAN(dp_kin), 1e-9 * MEAN(Bp));
    CHECK(MEAN(dp_el) != MEAN(dp) && MEAN(dp_kin) != MEAN(dp) && MEAN(dp_dis) != 0);
    CHECK(!(ERR(dp_el) <= 0) && !(ERR(dp_kin) <= 0));  /* positive, or unknown (NaN) */
    /* p_kin = n T_g */
    CHECK_NEAR(MEAN(Bp_kin), MEAN(Tg) * p.N / (s->box.L * s->box.L) / (p.rate * p.rate),
               1e-9 * MEAN(Bp_kin));
    /* which targets are relative (measure.h) */
    CHECK(bg_quantity_relative(BG_Q_Bp) && bg_quantity_relative(BG_Q_Bs_kin)
          && bg_quantity_relative(BG_Q_dp) && bg_quantity_relative(BG_Q_sigma_dev)
          && bg_quantity_relative(BG_Q_p) && bg_quantity_relative(BG_Q_tau_dur));
    CHECK(!bg_quantity_relative(BG_Q_mu) && !bg_quantity_relative(BG_Q_Z)
          && !bg_quantity_relative(BG_Q_I) && !bg_quantity_relative(BG_Q_cl2)
          && !bg_quantity_relative(BG_Q_f3) && !bg_quantity_relative(BG_Q_phi));
    /* the window: the paper's half, its g and n_eff, no target */
    CHECK_NEAR(MEAN(discarded), 0.5 * MEAN(measured), 1e-9 * MEAN(measured));
    /* a window of 0.5 strain: its errors mostly unknown (stats.h), and g
     * with them; n_eff = used / g either way */
    CHECK(isnan(MEAN(g)) ? isnan(MEAN(n_eff)) && MEAN(steady) == 0
                         : fabs(MEAN(n_eff) - m.used / MEAN(g)) <= 1e-9 * m.used);
    CHECK(!(MEAN(g) < 1) && (MEAN(steady) == 0 || MEAN(steady) == 1));
    CHECK(isnan(MEAN(target_met)) && isnan(ERR(target_met)) && isnan(ERR(g)));
    for (int k = 0; k < BG_Q_FIRST_WINDOW; k++) {
        if (k == BG_Q_G_storage || k == BG_Q_G_loss || k == BG_Q_harmonics)
            continue;  /* oscillatory shear's (oscillate.h): NaN in steady shear */
        if (!(isfinite(q[k].mean) && !(q[k].err < 0) && !isinf(q[k].err))) {
            fprintf(stderr, "%s = %g +- %g\n", bg_quantity_names[k], q[k].mean, q[k].err);
            check_failures++;
        }
    }
    CHECK(!(ERR(Bp) <= 0) && !(ERR(Bp) >= 0.2 * MEAN(Bp)));
    /* theta: a density over 360 degrees */
    double total = 0;
    for (int b = 0; b < BG_THETA_BINS; b++)
        total += m.theta_density[b] * (360.0 / BG_THETA_BINS);
    CHECK_NEAR(total, 1.0, 1e-12);
    CHECK(m.theta_events > 100);
    /* every start lies in (90, 270), every end in (-90, 90): the halves
     * hold the same number of events up to the contacts still open */
    int64_t starts_half = 0, ends_half = 0, open = 0;
    for (int b = 0; b < BG_THETA_BINS; b++) {
        int64_t n = s->events.hist[b] - before.hist[b];
        *(bg_events_bin_edge(b) >= 90.0 ? &starts_half : &ends_half) += n;
    }
    for (size_t k = 0; k < s->nb.npairs; k++)
        open += s->nb.contact[k];
    CHECK(llabs((long long)(starts_half - ends_half)) <= open + 2 * p.N);
    /* nu_coll and tau_dur against the raw counters over the used window */
    const bg_event_mark *first = &m.marks[m.nseries - m.used], *last = &m.marks[m.nseries - 1];
    double window = m.series[m.nseries - 1].time - m.series[m.nseries - m.used].time;
    CHECK_NEAR(MEAN(nu_coll), (last->starts - first->starts) / (p.N * window), 1e-9);
    CHECK_NEAR(MEAN(tau_dur), (last->duration_sum - first->duration_sum)
                                  / (last->durations - first->durations), 1e-9);
    CHECK(s->events.starts - before.starts > 0);
    CHECK(s->time > t0);
    /* the tracker is off again, as it was */
    CHECK(!s->events.tracking);
    bg_measurement_free(&m);

    /* a window of 4 strain: B_p's error converged, a few per cent of it */
    CHECK(bg_steps_for_strain(s, 8.0, &steps) == BG_OK);
    bg_measure_opts longer = {.steps = steps, .every = 2 * every, .discard = 0.5};
    CHECK(bg_measure(s, &longer, &m) == BG_OK);
    fprintf(stderr, "4 strain: B_p = %g +- %g, g = %g\n", MEAN(Bp), ERR(Bp), MEAN(g));
    CHECK(ERR(Bp) > 0 && ERR(Bp) < 0.2 * MEAN(Bp) && ERR(Bs) > 0 && ERR(Z) > 0);
    CHECK(MEAN(g) >= 1 && fabs(MEAN(n_eff) - m.used / MEAN(g)) <= 1e-9 * m.used);
    bg_measurement_free(&m);

    /* bad options are refused with a message */
    bg_measure_opts bad = {.steps = 100, .every = 0, .discard = 0.5};
    CHECK(bg_measure(s, &bad, &m) == BG_EINVAL);
    CHECK(strstr(bg_system_error(s), "every") != NULL);
    bg_measurement_free(&m);
    /* strain at rate 0 cannot be reached */
    CHECK(bg_system_set_rate(s, 0.0) == BG_OK);
    CHECK(bg_steps_for_strain(s, 1.0, &steps) == BG_EINVAL);
    CHECK(strstr(bg_system_error(s), "rate 0") != NULL);
    CHECK(bg_steps_for_time(s, 1.0, &steps) == BG_OK);
    CHECK_EQ_INT(steps, 10);  /* dt = min(0.25, 0.1, 0.4) */
    bg_system_destroy(s);
    return CHECK_DONE();
}
