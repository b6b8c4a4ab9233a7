/* test_params.c — defaults, the heuristic step and every range check. */
#include <string.h>
#include "check.h"
#include "make_system.h"
#include <bagnold/params.h>

static bg_params good(void)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 64;
    p.phi = 0.8;
    return p;
}

/* The check fails and its message names the parameter. */
static void rejects(bg_params p, const char *name)
{
    char msg[256] = "";
    CHECK(bg_params_check(&p, msg, sizeof msg) == BG_EINVAL);
    if (!strstr(msg, name)) {
        fprintf(stderr, "message '%s' does not name '%s'\n", msg, name);
        check_failures++;
    }
}

/* good()'s parameters with a discrete mixture of n sizes, or a
 * polydispersity (params.h). */
static bg_params mixed(int n, const double *size, const double *fraction)
{
    bg_params p = good();
    set_sizes(&p, n, size, fraction);
    return p;
}

static bg_params poly(bg_size_rule rule, double width)
{
    bg_params p = good();
    p.mixture.rule = rule;
    p.mixture.width = width;
    return p;
}

/* Each wrong size spec is refused, the message naming what is wrong. */
static void check_mixtures(void)
{
    const double two[] = {1.0, 1.4};
    rejects(mixed(2, two, (double[]){0.5, 0.6}), "fractions sum to 1.1");
    rejects(mixed(2, (double[]){-1.0, 1.4}, (double[]){0.5, 0.5}), "sizes[1] = -1");
    rejects(mixed(2, two, (double[]){0.0, 1.0}), "fractions[1] = 0");
    rejects(mixed(2, (double[]){1.0, 1.0}, (double[]){0.5, 0.5}), "each size once");
    rejects(mixed(2, (double[]){1.0, 20.0}, (double[]){0.5, 0.5}), "at most 10 times");
    rejects(mixed(0, two, two), "0 sizes given");
    rejects(mixed(2, two, (double[]){0.999, 0.001}), "no disk of size 1.4");
    rejects(poly(BG_SIZES_FLAT, 0.0), "width = 0");
    rejects(poly(BG_SIZES_LOGNORMAL, 0.7), "width = 0.7");
    rejects(poly((bg_size_rule)9, 0.1), "unknown (flat, lognormal)");
    bg_params accurate = poly(BG_SIZES_FLAT, 0.1);
    accurate.dt_rule = BG_DT_ACCURATE;
    accurate.Q = 0.58;  /* near critical damping: no accurate step (timestep.c) */
    rejects(accurate, "near critical damping");
}

int main(void)
{
    char msg[256];
    bg_params p = good();
    CHECK(bg_params_check(&p, msg, sizeof msg) == BG_OK);
    CHECK_NEAR(p.ratio, 1.4, 0);
    CHECK_NEAR(p.alpha, 2.0, 0);

    /* dt = min(0.5/Q, 0.1, 0.2 Q) */
    CHECK_NEAR(bg_params_default_dt(0.1), 0.02, 1e-15);
    CHECK_NEAR(bg_params_default_dt(1.0), 0.1, 1e-15);
    CHECK_NEAR(bg_params_default_dt(10.0), 0.05, 1e-15);
    CHECK_NEAR(bg_params_default_dt(500.0), 0.001, 1e-15);
    CHECK_NEAR(bg_params_default_dt(INFINITY), 0.0, 0);

    /* L from phi = (pi N / 2 L^2)(1/4 + ratio^2/4) */
    double L = bg_params_box_side(1024, 1.4, 0.8);
    CHECK_NEAR(BG_PI * 1024 / (2 * L * L) * (0.25 + 0.49), 0.8, 1e-12);

    p = good(); p.N = 1;        rejects(p, "N");
    p = good(); p.N = 63;       rejects(p, "N");
    p = good(); p.N = -4;       rejects(p, "N");
    p = good(); p.phi = 0;      rejects(p, "phi");
    p = good(); p.phi = 3;      rejects(p, "phi");
    p = good(); p.phi = NAN;    rejects(p, "phi");
    p = good(); p.Q = 0;        rejects(p, "Q");
    p = good(); p.Q = -1;       rejects(p, "Q");
    p = good(); p.Q = NAN;      rejects(p, "Q");
    p = good(); p.rate = -1e-5; rejects(p, "rate");
    p = good(); p.rate = INFINITY; rejects(p, "rate");
    p = good(); p.dt = -0.1;    rejects(p, "dt");
    p = good(); p.alpha = 1.0;  rejects(p, "alpha");
    p = good(); p.alpha = NAN;  rejects(p, "alpha");
    p = good(); p.ratio = 0.5;  rejects(p, "ratio");
    p = good(); p.skin = 0;     rejects(p, "skin");
    /* Q = inf is legal, but only with an explicit step */
    p = good(); p.Q = INFINITY; rejects(p, "dt");
    p.dt = 0.01;
    CHECK(bg_params_check(&p, msg, sizeof msg) == BG_OK);
    p = good(); p.rate = 0;
    CHECK(bg_params_check(&p, msg, sizeof msg) == BG_OK);

    /* the tables of laws and dynamics: every row's names parse back, the
     * lists of names hold them all, and a value past the count is refused */
    char names[128];
    bg_law_names(names, sizeof names);
    for (int k = 0; k < BG_LAW_COUNT; k++) {
        CHECK(bg_law_from_name(bg_law_name((bg_law)k)) == k);
        CHECK(strstr(names, bg_law_name((bg_law)k)) != NULL);
    }
    CHECK(!strncmp(names, "CDn, CDt, RD0", 13) && strstr(names, " (or CD_n, CD_t, RD_0"));
    CHECK(bg_law_from_name("CDt") == BG_CDT && bg_law_from_name("CD_x") == -1);
    bg_dynamics_names(names, sizeof names);
    CHECK(!strncmp(names, "inertial, overdamped", 20));
    for (int k = 0; k < BG_DYNAMICS_COUNT; k++)
        CHECK(bg_dynamics_from_name(bg_dynamics_name((bg_dynamics)k)) == k);
    p = good(); p.law = BG_LAW_COUNT;             rejects(p, "CDn, CDt, RD0");
    p = good(); p.dynamics = BG_DYNAMICS_COUNT;   rejects(p, "inertial, overdamped");
    p = good(); p.dynamics = BG_OVERDAMPED;       rejects(p, "massless limit of RD0");
    p.law = BG_RD0;
    CHECK(bg_params_check(&p, msg, sizeof msg) == BG_OK);
    CHECK_NEAR(bg_params_step(&p), 0.1 / p.Q, 0);  /* the overdamped row's step */
    check_mixtures();
    return CHECK_DONE();
}
