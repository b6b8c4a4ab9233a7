/* test_laws.c — the dissipation laws and the overdamped dynamics against
 * what is known exactly (contact.h, overdamped.c):
 *   CD_t: a head-on collision has no tangential velocity, so it is CD_n's
 *     (to rounding); in a sliding contact the relative angular momentum
 *     l = r_ij x v_ij, which central forces conserve, decays as
 *     exp(-k_t t / m_ij), the tangential dashpot being its only torque.
 *   RD_0: a lone disk's velocity against the flow, u = v - rate y x_hat,
 *     obeys m du/dt = -k_b u - m rate u_y x_hat, so
 *     u_y = u_y0 e^(-t/tau), u_x = (u_x0 - rate u_y0 t) e^(-t/tau),
 *     tau = m / k_b, across the Lees-Edwards boundary too.
 *   overdamped: the massless limit of RD_0: an inertial RD_0 pair pushed
 *     apart follows it with an error that falls as the mass time m/k_b
 *     against k_b/k_e, i.e. as Q^2. */
#include <math.h>
#include "check.h"
#include "integrate.h"
#include <bagnold/measure.h>
#include <bagnold/params.h>
#include <bagnold/system.h>
#include "system_impl.h"

#define BOX 12.0

static bg_system *pair(bg_law law, bg_dynamics dyn, double Q, double dt, const double *x,
                       const double *y, const double *vx, const double *vy, double rate)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 2;
    p.Q = Q;
    p.dt = dt;
    p.rate = rate;
    p.law = law;
    p.dynamics = dyn;
    const double d[2] = {1.0, 1.0};
    bg_system *s = NULL;
    char msg[256];
    if (bg_system_create_state(&p, BOX, 0.0, x, y, vx, vy, d, &s, msg, sizeof msg) != BG_OK) {
        fprintf(stderr, "create: %s\n", msg);
        check_failures++;
    }
    return s;
}

/* disk k's slot (rebuilds reorder them) */
static int slot(const bg_system *s, int k)
{
    return s->id[0] == k ? 0 : 1;
}

static void head_on(void)
{
    const double x[2] = {-0.52, 0.52}, y[2] = {0, 0}, vx[2] = {0.01, -0.01}, vy[2] = {0, 0};
    bg_system *n = pair(BG_CDN, BG_INERTIAL, 2.0, 1e-3, x, y, vx, vy, 0.0);
    bg_system *t = pair(BG_CDT, BG_INERTIAL, 2.0, 1e-3, x, y, vx, vy, 0.0);
    CHECK(bg_integrate(n, 8000) == BG_OK);
    CHECK(bg_integrate(t, 8000) == BG_OK);
    for (int k = 0; k < 2; k++) {  /* r_hat is (1, 0) but for rounding: v_t is 1e-17 */
        CHECK_NEAR(n->vx[slot(n, k)], t->vx[slot(t, k)], 1e-15);
        CHECK_NEAR(n->x[slot(n, k)], t->x[slot(t, k)], 1e-14);
    }
    /* and both give the exact e of two small disks at Q = 2 (0.3970) */
    const double e = (t->vx[slot(t, 1)] - t->vx[slot(t, 0)]) / 0.02;
    CHECK_NEAR(e, 0.3970, 2e-3);
    bg_system_destroy(n);
    bg_system_destroy(t);
}

/* the relative angular momentum r_ij x v_ij (per unit reduced mass) */
static double spin(const bg_system *s)
{
    const int a = slot(s, 0), b = slot(s, 1);
    const double dx = s->x[a] - s->x[b], dy = s->y[a] - s->y[b];
    const double dvx = s->vx[a] - s->vx[b], dvy = s->vy[a] - s->vy[b];
    return dx * dvy - dy * dvx;
}

static void sliding(void)
{
    /* overlapping by 0.1, sliding past each other at 0.02; Q = 0.5 damps
     * the normal motion (e = 0), so they stay in contact for t = 2 */
    const double x[2] = {-0.45, 0.45}, y[2] = {0, 0}, vx[2] = {0, 0}, vy[2] = {0.01, -0.01};
    const double Q = 0.5, dt = 1e-4, t_end = 2.0, m_red = BG_PI / 4.0;
    for (int law = BG_CDN; law <= BG_CDT; law++) {
        bg_system *s = pair((bg_law)law, BG_INERTIAL, Q, dt, x, y, vx, vy, 0.0);
        const double l0 = spin(s);
        CHECK(bg_integrate(s, (int64_t)llround(t_end / dt)) == BG_OK);
        const int a = slot(s, 0), b = slot(s, 1);
        const double r = hypot(s->x[a] - s->x[b], s->y[a] - s->y[b]);
        CHECK(r < 1.0);  /* still in contact */
        const double kt = law == BG_CDT ? 1.0 / Q : 0.0;
        CHECK_NEAR(spin(s) / l0, exp(-kt * t_end / m_red), 1e-6);
        bg_system_destroy(s);
    }
}

static void lone_disk(void)
{
    /* disk 0 starts near the top, against the flow by (0.05, 0.5): it
     * crosses the Lees-Edwards boundary; disk 1 rests with the flow far off */
    const double rate = 0.01, Q = 10.0, m = BG_PI / 2.0, tau = m * Q;  /* k_b = 1/Q */
    const double y0 = 0.5 * BOX - 0.3, ux0 = 0.05, uy0 = 0.5;
    const double x[2] = {0.0, -0.5 * BOX}, y[2] = {y0, 0.0};
    const double vx[2] = {rate * y0 + ux0, rate * y[1]}, vy[2] = {uy0, 0.0};
    bg_system *s = pair(BG_RD0, BG_INERTIAL, Q, 1e-3, x, y, vx, vy, rate);
    int crossed = 0;
    for (int k = 1; k <= 20; k++) {
        CHECK(bg_integrate(s, 1000) == BG_OK);
        const int a = slot(s, 0);
        crossed |= s->y[a] < 0.0;
        const double t = s->time, decay = exp(-t / tau);
        CHECK_NEAR(s->vy[a], uy0 * decay, 1e-9);
        CHECK_NEAR(s->vx[a] - rate * s->y[a], (ux0 - rate * uy0 * t) * decay, 1e-9);
        const int b = slot(s, 1);  /* the resting one stays with the flow */
        CHECK_NEAR(s->vx[b] - rate * s->y[b], 0.0, 1e-12);
    }
    CHECK(crossed);
    bg_system_destroy(s);
}

/* separation at t_end of two small disks pushed apart from an overlap of
 * 0.3, inertial or overdamped, at drag k_b = 1/Q, step dt */
static double pushed_apart(bg_dynamics dyn, double Q, double dt, double t_end)
{
    const double x[2] = {-0.35, 0.35}, y[2] = {0, 0}, v[2] = {0, 0};
    bg_system *s = pair(BG_RD0, dyn, Q, dt, x, y, v, v, 0.0);
    CHECK(bg_integrate(s, (int64_t)llround(t_end / dt)) == BG_OK);
    const double r = fabs(s->x[0] - s->x[1]);
    bg_system_destroy(s);
    return r;
}

static void massless_limit(void)
{
    /* massless, the overlap xi = 1 - r relaxes as xi0 exp(-2 t / k_b);
     * compared at t = k_b, where the inertial pair's slower start and
     * slower rate (both of relative order 2 m k_e / k_b^2 = 2 m Q^2) do
     * not cancel as they do at t = k_b / 2 */
    double inertial[2];
    for (int k = 0; k < 2; k++) {
        const double Q = k == 0 ? 0.02 : 0.01, t = 1.0 / Q;
        const double exact = 1.0 - 0.3 * exp(-2.0);
        /* Euler is first order: its error at dt = 1e-4 k_b is
         * (lambda t)(lambda dt)/2 xi = 2 (2e-4) / 2 xi, ten times that at 1e-5 */
        const double coarse = pushed_apart(BG_OVERDAMPED, Q, 1e-4 / Q, t) - exact;
        const double fine = pushed_apart(BG_OVERDAMPED, Q, 1e-5 / Q, t) - exact;
        CHECK_NEAR(coarse, 2e-4 * (1.0 - exact), 0.02 * 2e-4 * (1.0 - exact));
        CHECK_NEAR(coarse / fine, 10.0, 0.2);
        inertial[k] = pushed_apart(BG_INERTIAL, Q, 0.01 * Q, t) - exact;
    }
    const double order = log(inertial[0] / inertial[1]) / log(2.0);  /* ~ Q^2 */
    const double predicted = 2.0 * (BG_PI / 2.0) * 0.01 * 0.01 * 0.3 * exp(-2.0);
    if (!(order > 1.8 && order < 2.2 && fabs(fabs(inertial[1]) / predicted - 1.0) < 0.2)) {
        fprintf(stderr, "massless limit: inertial - overdamped %.3g at Q 0.02, %.3g at 0.01 "
                "(order %.2f, not 2; predicted %.3g at 0.01)\n", inertial[0], inertial[1],
                order, predicted);
        check_failures++;
    }
}

int main(void)
{
    head_on();
    sliding();
    lone_disk();
    massless_limit();
    return CHECK_DONE();
}
