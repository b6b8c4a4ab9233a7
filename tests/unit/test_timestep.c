/* test_timestep.c — the accurate step (timestep.c) against its own target:
 * with its step, the mean over where the steps fall of a head-on
 * collision's 1 - e is within 1% and its contact duration within 0.5% of
 * the exact damped oscillator's, for small-small, small-big and big-big
 * pairs at Q from 0.1 to 1000, and the spring's edge error at its worst
 * phase (measured without a dashpot, times e) is within the same 1%
 * budget, as the rule bounds it; and a step twice as coarse fails one of
 * them, so the rule is not loose by 2x. (The edges' worst phase is what
 * sets the step at Q >= 10: there the mean alone would pass at 2x.)
 *
 * The phase: bg_collide starts the disks 4 d_ij / v0-units of time from
 * contact; stretching the step by (k + 1/2) / K of a step over that
 * approach moves the contact's start through K evenly spaced fractions of
 * a step (and its end with it). */
#include <string.h>

#include "check.h"
#include <bagnold/collide.h>
#include <bagnold/params.h>

#define K 128
#define RATIO 1.4

typedef struct phase_mean {
    double de;     /* mean of (1 - e_sim) / (1 - e) - 1; e_sim itself where e = 0 */
    double dtau;   /* mean of tau_sim / tau - 1 (0 where the pair never parts) */
    double spread; /* largest |1 - e_sim| over the phases (for Q = inf) */
    int never;     /* phases whose pair never parted */
} phase_mean;

static phase_mean over_phases(double d1, double d2, double Q, double h)
{
    const double e = bg_collide_restitution(d1, d2, Q), tau = bg_collide_duration(d1, d2, Q);
    const double n = 4.0 * 0.5 * (d1 + d2) / h;  /* steps of the approach */
    phase_mean m = {0, 0, 0, 0};
    for (int k = 0; k < K; k++) {
        bg_collision c = {NAN, NAN};
        char msg[256];
        if (bg_collide(d1, d2, Q, h * (1.0 + (k + 0.5) / K / n), 2.0, &c, msg, sizeof msg)
            != BG_OK) {
            fprintf(stderr, "collide: %s\n", msg);
            check_failures++;
            continue;
        }
        m.de += (e > 0.0 ? (1.0 - c.e) / (1.0 - e) - 1.0 : c.e) / K;
        m.dtau += (isfinite(tau) ? c.duration / tau - 1.0 : 0.0) / K;
        m.spread = fmax(m.spread, fabs(1.0 - c.e));
        m.never += !isfinite(c.duration);
    }
    return m;
}

static const double pairs[3][2] = {{1.0, 1.0}, {1.0, RATIO}, {RATIO, RATIO}};
static const char *const pair_names[3] = {"ss", "sb", "bb"};

static int meets(const phase_mean *m)
{
    return fabs(m->de) <= 0.01 && fabs(m->dtau) <= 0.005;
}

int main(void)
{
    const double Qs[] = {0.1, 0.3, 0.5, 0.6, 0.7, 1, 1.5, 2, 3, 5, 10, 20, 50, 100, 200, 500, 1000};
    bg_params p;
    bg_params_init(&p);
    p.ratio = RATIO;
    printf("%7s %8s %8s  %-36s  %s\n", "Q", "dt", "2 dt", "mean error of 1-e, tau (%): ss sb bb",
           "twice as coarse");
    for (size_t q = 0; q < sizeof Qs / sizeof *Qs; q++) {
        p.Q = Qs[q];
        const double h = bg_params_accurate_dt(&p);
        const double cap = fmin(0.2 * p.Q, bg_params_safe_dt(&p));
        CHECK(h > 0.0 && h <= cap);
        if (p.Q <= 0.5)  /* no pair rebounds: the paper's step */
            CHECK_NEAR(h, bg_params_default_dt(p.Q), 0.0);
        int fails_2x = 0;
        const char *how = "";
        printf("%7g %8.4g %8.4g ", p.Q, h, 2.0 * h);
        for (int k = 0; k < 3; k++) {
            const double d1 = pairs[k][0], d2 = pairs[k][1];
            const double e = bg_collide_restitution(d1, d2, p.Q);
            phase_mean m = over_phases(d1, d2, p.Q, h);
            printf(" %s %+.3f %+.3f", pair_names[k], 100 * m.de, 100 * m.dtau);
            if (!meets(&m)) {
                fprintf(stderr, "Q = %g, pair %s, dt = %g: mean error of 1 - e %.3g%%, of tau "
                        "%.3g%% (bounds 1%%, 0.5%%)\n", p.Q, pair_names[k], h, 100 * m.de,
                        100 * m.dtau);
                check_failures++;
            }
            if (e == 0.0)  /* no rebound, exactly: none simulated either */
                CHECK_EQ_INT(m.never, K);
            else  /* the spring's edge at its worst phase, within the budget too */
                CHECK(e * over_phases(d1, d2, INFINITY, h).spread <= 0.01 * (1.0 - e));
            if (h >= cap || fails_2x)
                continue;
            if (2.0 * h > bg_params_safe_dt(&p)) {
                fails_2x = 1;
                how = "fails: beyond the safe step";
                continue;
            }
            /* twice as coarse: the means, or the spring's edge alone (Q = inf:
             * no dashpot), at its worst phase, beyond the whole budget */
            phase_mean m2 = over_phases(d1, d2, p.Q, 2.0 * h);
            if (!meets(&m2)) {
                fails_2x = 1;
                how = "fails: the mean";
            } else if (e > 0.0
                       && e * over_phases(d1, d2, INFINITY, 2.0 * h).spread
                              > 0.01 * (1.0 - e)) {
                fails_2x = 1;
                how = "fails: the spring's edge, worst phase";
            }
        }
        printf("  %s\n", h >= cap ? "(the step is the cap: 0.2 Q or safe)" : how);
        if (h < cap && !fails_2x) {
            fprintf(stderr, "Q = %g: dt = %g, twice the rule's, still meets the bounds\n", p.Q,
                    2.0 * h);
            check_failures++;
        }
    }

    /* the derivation's bound on the spring's edges: |1 - e| <= (w0 h)^2 / 4
     * without a dashpot, whatever the phase */
    for (int k = 0; k < 3; k++) {
        const double d1 = pairs[k][0], d2 = pairs[k][1];
        const double m1 = 0.5 * BG_PI * d1 * d1, m2 = 0.5 * BG_PI * d2 * d2;
        const double w0 = 1.0 / (0.5 * (d1 + d2) * sqrt(m1 * m2 / (m1 + m2)));
        for (double h = 0.005; h < 0.2; h *= 2) {
            phase_mean m = over_phases(d1, d2, INFINITY, h);
            CHECK(m.spread <= w0 * h * w0 * h / 4.0);
            CHECK(m.spread >= w0 * h * w0 * h / 16.0);  /* and it is the error's size */
        }
    }

    /* the rule is the paper's model's only */
    p.Q = 10;
    p.law = BG_RD0;
    CHECK_NEAR(bg_params_accurate_dt(&p), 0.0, 0.0);
    p.law = BG_CDN;
    p.alpha = 2.5;
    CHECK_NEAR(bg_params_accurate_dt(&p), 0.0, 0.0);
    p.alpha = 2.0;
    p.dt_rule = BG_DT_ACCURATE;
    CHECK_NEAR(bg_params_step(&p), bg_params_accurate_dt(&p), 0.0);
    CHECK(!strcmp(bg_params_dt_rule_name(&p), "accurate"));
    p.dt = 0.01;
    CHECK(!strcmp(bg_params_dt_rule_name(&p), "given"));
    CHECK_NEAR(bg_params_step(&p), 0.01, 0.0);
    p.dt = 0.0;
    p.dt_rule = BG_DT_PAPER;
    CHECK_NEAR(bg_params_step(&p), bg_params_default_dt(10), 0.0);
    CHECK(!strcmp(bg_params_dt_rule_name(&p), "paper"));

    /* a polydispersity's step meets the target for pairs of sizes that
     * are not among the 33 the rule takes (3 sizes between its ends, off
     * its grid, and the ends), away from critical damping (the first two
     * just above its window, where every pair rebounds); near it there is
     * none, and a system asking for one is refused */
    const bg_size_rule rules[] = {BG_SIZES_FLAT, BG_SIZES_LOGNORMAL};
    double poly_Qs[] = {0, 0, 2, 5, 50, 500};  /* the first two: just above the window */
    for (int r = 0; r < 2; r++) {
        bg_params_init(&p);
        p.mixture.rule = rules[r];
        p.mixture.width = 0.2;
        double lo, hi, d_min, d_max;
        bg_mixture_range(&p, &d_min, &d_max);
        p.Q = 1.0;
        bg_params_accurate_window(&p, &lo, &hi);
        poly_Qs[0] = 1.02 * hi;
        poly_Qs[1] = 1.3 * hi;
        for (size_t q = 0; q < sizeof poly_Qs / sizeof *poly_Qs; q++) {
            p.Q = poly_Qs[q];
            const double h = bg_params_accurate_dt(&p);
            CHECK(!bg_params_accurate_window(&p, &lo, &hi) && h > 0.0);
            static const int picks[] = {0, 2, 5, 8, 10};  /* the ends, and 3 between */
            for (int ia = 0; ia < 5; ia++)
                for (int ib = ia; ib < 5; ib++) {
                    const int a = picks[ia], b = picks[ib];
                    const double off = 0.37;  /* between the rule's sizes */
                    const double d1 = a == 0 ? d_min : a == 10 ? d_max
                                      : d_min + (d_max - d_min) * (a - 1 + off) / 9.0;
                    const double d2 = b == 10 ? d_max : b == 0 ? d_min
                                      : d_min + (d_max - d_min) * (b - 1 + off) / 9.0;
                    phase_mean m = over_phases(d1, d2, p.Q, h);
                    if (!meets(&m)) {
                        fprintf(stderr, "%s, Q = %g, d = %.4f, %.4f, dt = %g: mean error of "
                                "1 - e %.3g%%, of tau %.3g%%\n", bg_size_rule_name(rules[r]),
                                p.Q, d1, d2, h, 100 * m.de, 100 * m.dtau);
                        check_failures++;
                    }
                }
            printf("%-9s width 0.2, Q %5g: dt %.4g\n", bg_size_rule_name(rules[r]), p.Q, h);
        }
        p.Q = 0.62;  /* within the window: an equal pair's Q_d is 1/sqrt(pi) */
        CHECK(bg_params_accurate_window(&p, &lo, &hi) && lo < 0.5642 && hi > 0.6785);
        CHECK_NEAR(bg_params_accurate_dt(&p), 0.0, 0.0);
        p.dt_rule = BG_DT_ACCURATE;
        p.N = 256;
        p.phi = 0.8;
        char msg[512];
        const bg_status st = bg_params_check(&p, msg, sizeof msg);
        if (!(st != BG_OK && strstr(msg, "critical damping")))
            fprintf(stderr, "the check said: %s\n", msg);
        CHECK(st != BG_OK && strstr(msg, "critical damping"));
    }
    return CHECK_DONE();
}
