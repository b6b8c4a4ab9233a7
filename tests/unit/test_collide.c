/* test_collide.c — two-body head-on collisions against the exact damped
 * oscillator: e = exp[-pi / sqrt(4 (m_ij/m0)(d_s/d_ij)^2 Q^2 - 1)], the
 * contact ending when the overlap returns to zero after pi / omega. */
#include "check.h"
#include <bagnold/collide.h>
#include <bagnold/params.h>
#include <bagnold/system.h>
#include "integrate.h"

/* The dashpot force jumps where a contact starts and ends, so one
 * collision's e carries an error of order k_d dt / m_ij that depends on
 * where the steps fall (up to 1% at Q = 2 with the default step, and of
 * either sign, so it averages out over many collisions). The exact
 * comparison uses dt = 1e-3 (the default for Q = 500). */
static bg_collision hit_dt(double d1, double d2, double Q, double dt)
{
    bg_collision c = {NAN, NAN};
    char msg[256];
    if (bg_collide(d1, d2, Q, dt, 2.0, &c, msg, sizeof msg) != BG_OK) {
        fprintf(stderr, "collide: %s\n", msg);
        check_failures++;
    }
    return c;
}

static bg_collision hit(double d1, double d2, double Q)
{
    return hit_dt(d1, d2, Q, fmin(1e-3, bg_params_default_dt(Q)));
}

int main(void)
{
    /* the paper's numbers for two small disks */
    CHECK_NEAR(bg_collide_restitution(1, 1, 2), 0.3970, 5e-5);
    CHECK_NEAR(bg_collide_restitution(1, 1, 10), 0.8373, 5e-5);
    CHECK_NEAR(bg_collide_restitution(1, 1, 500), 0.9965, 5e-5);
    CHECK_NEAR(bg_collide_restitution(1, 1, 0.563), 0.0, 0);
    CHECK(bg_collide_restitution(1, 1, 0.565) > 0.0);
    CHECK_NEAR(bg_collide_duration(1, 1.4, 500), 3.845, 5e-4);

    /* simulated: e within 2e-3 of exact, for every pair of species */
    const double Qs[] = {0.3, 0.6, 1.0, 2.0, 10.0, 50.0, 500.0};
    const double pairs[3][2] = {{1, 1}, {1, 1.4}, {1.4, 1.4}};
    for (int p = 0; p < 3; p++)
        for (size_t q = 0; q < sizeof Qs / sizeof *Qs; q++) {
            double d1 = pairs[p][0], d2 = pairs[p][1], Q = Qs[q];
            bg_collision c = hit(d1, d2, Q);
            double e = bg_collide_restitution(d1, d2, Q);
            CHECK_NEAR(c.e, e, 2e-3);
            if (e > 0.0 && Q >= 1.0)
                CHECK_NEAR(c.duration, bg_collide_duration(d1, d2, Q),
                           5e-3 * bg_collide_duration(d1, d2, Q));
        }
    CHECK_NEAR(hit(1, 1, 2).e, 0.3970, 2e-3);
    CHECK_NEAR(hit(1, 1, 10).e, 0.8373, 2e-3);
    CHECK_NEAR(hit(1, 1, 500).e, 0.9965, 2e-3);
    CHECK_NEAR(hit(1, 1, 0.5).e, 0.0, 0);
    /* small-big contact at Q = 500 lasts 3.845 tau_e, within 0.5% */
    CHECK_NEAR(hit(1, 1.4, 500).duration, 3.845, 0.005 * 3.845);
    /* elastic collisions (Q = inf, explicit step) bounce back fully */
    bg_collision c;
    char msg[256];
    CHECK(bg_collide(1, 1.4, INFINITY, 0.001, 2.0, &c, msg, sizeof msg) == BG_OK);
    CHECK_NEAR(c.e, 1.0, 1e-4);

    /* the event tracker sees one start, one end, at head-on angles, and
     * the duration to within a step */
    bg_params p;
    bg_params_init(&p);
    p.N = 2;
    p.Q = 500;
    double x[2] = {-0.65, 0.65}, y[2] = {0, 0}, vx[2] = {0.01, -0.01}, vy[2] = {0, 0},
           d[2] = {1, 1.4};
    bg_system *s;
    CHECK(bg_system_create_state(&p, 30.0, 0.0, x, y, vx, vy, d, &s, msg, sizeof msg) == BG_OK);
    bg_system_track_events(s, 1);
    CHECK(bg_integrate(s, 20000) == BG_OK);
    CHECK_EQ_INT(s->events.starts, 1);
    CHECK_EQ_INT(s->events.ends, 1);
    CHECK_EQ_INT(s->events.durations, 1);
    CHECK_NEAR(s->events.duration_sum, bg_collide_duration(1, 1.4, 500), 2 * s->dt);
    /* r_01 points from 1 to 0 (-x), v_01 approaches (+x): theta = 180 at
     * the start; at the end both flip: theta = 0 */
    int b180 = (int)((180.0 + 90.0) / 5.0), b0 = (int)((0.0 + 90.0) / 5.0);
    CHECK_EQ_INT(s->events.hist[b180] + s->events.hist[b180 - 1], 1);
    CHECK_EQ_INT(s->events.hist[b0] + s->events.hist[b0 - 1], 1);
    bg_system_destroy(s);
    return CHECK_DONE();
}
