/* test_cohesion.c — cohesion, a constant pull-off force F_c between disks
 * in contact (contact.h), against what is known exactly, each check with
 * the bug it is there to catch:
 *
 *   collide   a head-on harmonic collision (d = 1 and 1, 1 and 1.4) at
 *     Q = 5 and Q = inf. In contact the overlap x obeys
 *       m x'' = -k x - eta x' + F_c,   k = 1/d_ij^2, eta = 1/Q,
 *     a damped oscillation about x_eq = F_c / k, from x = 0 at the
 *     approach speed v0; the pair parts where x returns to 0, with e and
 *     tau from the closed form (exact_collision). The step's error is
 *     first order at the edges, where the force jumps by F_c plus the
 *     dashpot's eta v within a step: each edge's impulse is off by at most
 *     that jump times dt, so |e - e_exact| <= sum over both edges of
 *     jump dt / (m v0), checked at two steps. Cohesion's share of e (its
 *     exact e against F_c = 0's) is ten times that bound and more, so a
 *     pull of the wrong size, or none, fails; at Q = inf the exact e is 1
 *     (the pull is conservative), so a pull that dissipates fails, and
 *     the pull's share of the duration is ten times its bound, dt/4.
 *   stick     below the critical speed (exact, by bisection on the closed
 *     form) the pair never parts and settles where the spring balances the
 *     pull: xi^(alpha-1) = F_c d_ij, for alpha = 2 and 5/2; at twice it,
 *     it parts.
 *   conserve  no dashpots, rate 0, a packing of 64 disks: E_el + E_kin,
 *     cohesion's energy -F_c d_ij xi in E_el, is conserved to what the
 *     edges' first-order error allows; without that energy (added back
 *     by brute force over all pairs) it is not.
 *   stress    the elastic pressure tensor against all N^2 pairs by brute
 *     force, the pull's tension in it, to rounding.
 *   same      cohesion = 0 is the paper's model bit for bit. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "check.h"
#include "make_system.h"
#include <bagnold/measure.h>
#include <bagnold/observe.h>
#include "integrate.h"
#include "same_state.h"

static double reduced_mass(double d1, double d2)
{
    const double m1 = 0.5 * BG_PI * d1 * d1, m2 = 0.5 * BG_PI * d2 * d2;
    return m1 * m2 / (m1 + m2);
}

/* The exact collision above: e and tau, or e = 0 and tau = inf if the
 * pair sticks (x never returns to 0 within one and a half periods: the
 * oscillation only decays after). */
static void exact_collision(double d1, double d2, double Q, double Fc, double v0, double *e,
                            double *tau)
{
    const double m = reduced_mass(d1, d2), dij = 0.5 * (d1 + d2);
    const double k = 1.0 / (dij * dij), eta = isinf(Q) ? 0.0 : 1.0 / Q;
    const double beta = eta / (2.0 * m), w = sqrt(k / m - beta * beta), xeq = Fc / k;
    const double A = -xeq, B = (v0 - beta * xeq) / w;
#define X(t) (xeq + exp(-beta * (t)) * (A * cos(w * (t)) + B * sin(w * (t))))
    const double span = 1.5 * 2.0 * BG_PI / w;
    const int n = 100000;
    *e = 0.0;
    *tau = INFINITY;
    for (int i = 1; i <= n; i++) {
        double lo = span * (i - 1) / n, hi = span * i / n;
        if (X(hi) > 0.0)
            continue;
        for (int b = 0; b < 200; b++) {
            const double mid = 0.5 * (lo + hi);
            if (X(mid) > 0.0) lo = mid; else hi = mid;
        }
        const double t = hi, decay = exp(-beta * t);
        const double v = decay * ((-beta * A + w * B) * cos(w * t) + (-beta * B - w * A) * sin(w * t));
        *e = -v / v0;
        *tau = t;
        return;
    }
#undef X
}

/* Two disks approaching head-on at v0 with pull F_c, elastic exponent
 * alpha: e and the duration, as collide.c measures them; the final
 * overlap of a pair that stuck, after t_end. */
static void simulate(double d1, double d2, double Q, double Fc, double alpha, double v0,
                     double dt, double t_end, double *e, double *tau, double *overlap)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 2;
    p.Q = Q;
    p.dt = dt;
    p.alpha = alpha;
    p.cohesion = Fc;
    const double dij = 0.5 * (d1 + d2), gap = 1e-4;
    const double m1 = 0.5 * BG_PI * d1 * d1, m2 = 0.5 * BG_PI * d2 * d2;
    double x[2] = {-0.5 * dij - gap, 0.5 * dij + gap}, y[2] = {0.0, 0.0};
    double vx[2] = {v0 * m2 / (m1 + m2), -v0 * m1 / (m1 + m2)}, vy[2] = {0.0, 0.0};
    double d[2] = {d1, d2};
    bg_system *s = NULL;
    char msg[256];
    CHECK(bg_system_create_state(&p, 20.0, 0.0, x, y, vx, vy, d, &s, msg, sizeof msg) == BG_OK);
    if (!s)
        return;
    int a = 0, b = 1;
    double h_prev = -gap, t_prev = 0.0, t_in = NAN, t_out = NAN;
    while (s->time < t_end && isnan(t_out)) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        a = s->id[0] == 0 ? 0 : 1;
        b = 1 - a;
        const double h = dij - (s->x[b] - s->x[a]);
        const double t_cross = t_prev + (s->time - t_prev) * h_prev / (h_prev - h);
        if (h_prev <= 0.0 && h > 0.0)
            t_in = t_cross;
        else if (h_prev > 0.0 && h <= 0.0 && !isnan(t_in))
            t_out = t_cross;
        h_prev = h;
        t_prev = s->time;
    }
    *e = isnan(t_out) ? 0.0 : (s->vx[b] - s->vx[a]) / v0;
    *tau = isnan(t_out) ? INFINITY : t_out - t_in;
    *overlap = dij - (s->x[b] - s->x[a]);
    bg_system_destroy(s);
}

static void collide_tests(void)
{
    const double Fc = 1e-3, v0 = 0.01;
    const double pairs[2][2] = {{1.0, 1.0}, {1.0, 1.4}}, Qs[2] = {5.0, INFINITY};
    for (int c = 0; c < 2; c++)
        for (int q = 0; q < 2; q++) {
            const double d1 = pairs[c][0], d2 = pairs[c][1], Q = Qs[q];
            double e, tau, e0, tau0;
            exact_collision(d1, d2, Q, Fc, v0, &e, &tau);
            exact_collision(d1, d2, Q, 0.0, v0, &e0, &tau0);
            if (isinf(Q))
                CHECK_NEAR(e, 1.0, 1e-9);  /* the closed form itself: the pull conserves */
            const double m = reduced_mass(d1, d2), eta = isinf(Q) ? 0.0 : 1.0 / Q;
            const double dt_big = 4e-3;
            for (double dt = dt_big; dt >= dt_big / 4; dt /= 4) {
                double es, taus, overlap;
                simulate(d1, d2, Q, Fc, 2.0, v0, dt, 100.0, &es, &taus, &overlap);
                const double jumps = (Fc + eta * v0) + (Fc + eta * e * v0);
                const double bound = jumps * dt / (m * v0);
                fprintf(stderr, "collide d %g %g, Q %g, dt %g: e %.8f (exact %.8f; %.8f without "
                        "the pull), |de| %.2e within %.2e; tau %.6f (exact %.6f)\n", d1, d2, Q,
                        dt, es, e, e0, fabs(es - e), bound, taus, tau);
                CHECK(fabs(es - e) <= bound);
                CHECK(fabs(taus - tau) <= 0.25 * dt);
                /* the checks can fail: the pull's share is far beyond them (at
                 * Q = inf in the duration alone) */
                if (dt == dt_big && isinf(Q))
                    CHECK(fabs(tau - tau0) > 10.0 * 0.25 * dt);
                else if (dt == dt_big)
                    CHECK(fabs(e - e0) > 10.0 * bound);
            }
        }
}

/* The slowest approach that parts, by bisection on the closed form. */
static double critical_speed(double d1, double d2, double Q, double Fc)
{
    double lo = 1e-8, hi = 1.0;
    for (int k = 0; k < 60; k++) {
        double e, tau;
        const double mid = sqrt(lo * hi);
        exact_collision(d1, d2, Q, Fc, mid, &e, &tau);
        if (isinf(tau)) lo = mid; else hi = mid;
    }
    return hi;
}

static void stick_tests(void)
{
    const double Fc = 1e-3, Q = 1.0, d1 = 1.0, d2 = 1.4, dij = 1.2;
    const double vc = critical_speed(d1, d2, Q, Fc);
    double e, tau, overlap;
    simulate(d1, d2, Q, Fc, 2.0, 2.0 * vc, 1e-3, 100.0, &e, &tau, &overlap);
    fprintf(stderr, "stick: critical speed %.6e; at twice it e = %.4f, tau %.4f\n", vc, e, tau);
    CHECK(e > 0.0 && isfinite(tau));
    const double alphas[2] = {2.0, 2.5};
    for (int k = 0; k < 2; k++) {
        simulate(d1, d2, Q, Fc, alphas[k], 0.5 * vc, 1e-2, 400.0, &e, &tau, &overlap);
        const double xi = pow(Fc * dij, 1.0 / (alphas[k] - 1.0));  /* xi^(alpha-1) = F_c d_ij */
        fprintf(stderr, "stick, alpha %g: at half the critical speed it stays: overlap %.12e, "
                "balance %.12e\n", alphas[k], overlap, xi * dij);
        CHECK(isinf(tau));
        CHECK_NEAR(overlap, xi * dij, 1e-9 * xi * dij);
    }
}

/* A packing of 64 disks with the pull, sheared a little, then left to
 * itself without dashpots at rate 0. */
static bg_system *cohesive(double Fc, uint64_t seed)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 64;
    p.phi = 0.80;
    p.Q = 1.0;
    p.rate = 1e-2;
    p.seed = seed;
    p.cohesion = Fc;
    bg_system *s = make_system_from(&p);
    int64_t steps;
    bg_steps_for_strain(s, 0.5, &steps);
    CHECK(bg_advance(s, steps, NULL, NULL) == BG_OK);
    return s;
}

/* Sum over touching pairs of F_c d_ij xi, by brute force over all pairs
 * and their images (what E_el holds of the pull, with its sign turned). */
static double pull_energy(const bg_system *s, double Fc)
{
    double sum = 0.0;
    for (int i = 0; i < s->N; i++)
        for (int j = i + 1; j < s->N; j++) {
            double dx = s->x[i] - s->x[j], dy = s->y[i] - s->y[j];
            bg_box_min_image(&s->box, &dx, &dy);
            const double r = sqrt(dx * dx + dy * dy), dij = s->rad[i] + s->rad[j];
            if (r < dij)
                sum += Fc * dij * (1.0 - r / dij);
        }
    return sum;
}

static void conserve(void)
{
    const double Fc = 2e-3;
    bg_system *s = cohesive(Fc, 5);
    CHECK(bg_system_set_rate(s, 0.0) == BG_OK);
    CHECK(bg_system_set_dt(s, 0.01) == BG_OK);
    CHECK(bg_system_set_Q(s, INFINITY) == BG_OK);
    bg_sample a, b;
    bg_observe(s, &a);
    const double E = a.E_el + a.E_kin, E_wrong = E + pull_energy(s, Fc);
    double worst = 0.0, worst_wrong = 0.0;
    for (int k = 0; k < 4000; k++) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        bg_observe(s, &b);
        worst = fmax(worst, fabs(b.E_el + b.E_kin - E));
        worst_wrong = fmax(worst_wrong, fabs(b.E_el + b.E_kin + pull_energy(s, Fc) - E_wrong));
    }
    /* each contact's edges err by at most some F_c v dt in energy (the
     * pull works over a step it should have spent only part of): 1e-3 of
     * E over these 4000 steps, a fortieth of what leaving the pull's
     * energy out of E_el makes */
    fprintf(stderr, "conserve: E = %.6e (kinetic %.3e), largest change %.2e; without the "
            "pull's energy %.2e\n", E, a.E_kin, worst, worst_wrong);
    CHECK(worst < 1e-3 * E);
    CHECK(worst_wrong > 10.0 * worst);
    bg_system_destroy(s);
}

static void stress(void)
{
    const double Fc = 2e-3;
    bg_system *s = cohesive(Fc, 7);
    bg_sample o;
    bg_observe(s, &o);
    double xx = 0.0, xy = 0.0, yy = 0.0, tension = 0.0;
    for (int i = 0; i < s->N; i++)
        for (int j = i + 1; j < s->N; j++) {
            double dx = s->x[i] - s->x[j], dy = s->y[i] - s->y[j];
            bg_box_min_image(&s->box, &dx, &dy);
            const double r = sqrt(dx * dx + dy * dy), dij = s->rad[i] + s->rad[j];
            if (r >= dij)
                continue;
            const double f = (1.0 - r / dij) / dij - Fc;  /* harmonic, along r_hat */
            xx += f * dx * dx / r;
            xy += f * dx * dy / r;
            yy += f * dy * dy / r;
            tension += Fc * r;
        }
    const double L2 = s->box.L * s->box.L;
    xx /= L2; xy /= L2; yy /= L2;
    const double scale = fabs(xx) + fabs(yy);
    fprintf(stderr, "stress: p_el %.8e (brute force %.8e), the pull's share %.3e\n",
            0.5 * (o.el.xx + o.el.yy), 0.5 * (xx + yy), -0.5 * tension / L2);
    CHECK_NEAR(o.el.xx, xx, 1e-12 * scale);
    CHECK_NEAR(o.el.xy, xy, 1e-12 * scale);
    CHECK_NEAR(o.el.yy, yy, 1e-12 * scale);
    CHECK(0.5 * tension / L2 > 1e3 * 1e-12 * scale);  /* the pull shows at this tolerance */
    bg_system_destroy(s);
}

static void same(void)
{
    bg_system *a = make_system(64, 0.80, 1.0, 1e-2, 3);
    bg_params p;
    bg_params_init(&p);
    p.N = 64;
    p.phi = 0.80;
    p.rate = 1e-2;
    p.seed = 3;
    p.cohesion = 0.0;
    bg_system *b = make_system_from(&p);
    CHECK(bg_integrate(a, 3000) == BG_OK && bg_integrate(b, 3000) == BG_OK);
    CHECK(same_state(a, b));
    bg_system_destroy(a);
    bg_system_destroy(b);
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[1] : "all";
    const int all = !strcmp(what, "all");
    if (all || !strcmp(what, "collide"))
        collide_tests();
    if (all || !strcmp(what, "stick"))
        stick_tests();
    if (all || !strcmp(what, "conserve"))
        conserve();
    if (all || !strcmp(what, "stress"))
        stress();
    if (all || !strcmp(what, "same"))
        same();
    return CHECK_DONE();
}
