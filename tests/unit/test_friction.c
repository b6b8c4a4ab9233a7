/* test_friction.c — Cundall–Strack friction (friction.h) against what is
 * known exactly, each check with the bug it is there to catch:
 *
 *   collide   two disks (d = 1 and 1.4) in an oblique collision, Q = inf.
 *     Sticking (mu = 100, v_t = 0.05 v_n): the contact points' tangential
 *     velocity oscillates at w_t = sqrt(3 k_t / m_red) while the normal
 *     overlap makes half an oscillation at w_n = sqrt(k_n / m_red), so
 *     v_t,out = cos(pi w_t / w_n) v_t,in = cos(pi sqrt(3 kt)) v_t,in:
 *     -v_t,in for kt = 1/3, +v_t,in for kt = 4/3 (both springs relax as
 *     the contact opens, so the Coulomb limit never acts). A tangential
 *     mass without rotation (m_red, not m_red / 3) gives cos(pi / sqrt 3)
 *     = -0.24 and cos(2 pi / sqrt 3) = -0.88 instead. Each disk's spin
 *     follows from its tangential impulse J: I dw = -a J.
 *     Sliding (mu = 0.1, v_t = v_n, kt = 1/3: sliding from first touch to
 *     the end): the tangential impulse is the Coulomb bound mu J_n, with
 *     J_n = 2 m_red v_n, so v_t changes by 3 mu J_n / m_red = 6 mu v_n.
 *     An un-truncated spring gives the sticking answer instead.
 *     Hertz-Mindlin (alpha = 5/2, friction.tangential = "mindlin"):
 *     sticking, the tangential speed out over in against the two-body
 *     equations integrated by RK4 (-1 for kt = 1/3), where the linear
 *     spring on the same contact is far off.
 *     Rolling resistance (two disks d = 1 spinning at w and -w, so that
 *     their contact points move together and only the rolling spring
 *     acts): sticking, the relative spin out over in is cos(pi sqrt(k_r /
 *     2)); sliding from first touch, it falls by (2 R / I) mu_r J_n.
 *   conserve  mu = 0 or sticking friction (mu = 100), with and without
 *     sticking rolling resistance, and Hertz-Mindlin, Q = inf, rate 0:
 *     E_el + E_kin (springs and spins included) plus the energy the
 *     Coulomb limit took (where contacts open) is conserved to O(dt^2);
 *     without the spins' energy or the springs' it is not.
 *   balance   d(E_el + E_kin)/dt = W - D at every step of a sheared
 *     frictional run, with and without rolling resistance, and with
 *     Hertz-Mindlin (the sliding
 *     losses in D, as they fell in each step), to
 *     O(dt^2), and <W> = <D> in steady shear; leaving D_slide out of D,
 *     or the loss at the Coulomb limit counted without the kick's share
 *     (friction.h), breaks both.
 *   brute     a short sheared run at 2 threads and events tracked, whose
 *     forces and torques at every step are checked against all N^2 pairs
 *     with springs kept by this test, keyed by the disks' original
 *     indices: a spring lost (or turned the wrong way) at a rebuild, or
 *     a pair missing from the near list, shows at once.
 *   same      mu = 0 gives the frictionless system bit for bit; friction
 *     is bit for bit the same on 1 and 3 threads, and across a snapshot
 *     saved and loaded (bg_snapshot_save/load) mid-run, with rolling
 *     resistance too. */
#define _POSIX_C_SOURCE 200809L
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "check.h"
#include "make_system.h"
#include <bagnold/measure.h>
#include <bagnold/observe.h>
#include <bagnold/store.h>
#include "friction.h"
#include "integrate.h"
#include "same_state.h"

/* The tangential velocity of the contact points, (v_0 - v_1) . t_hat -
 * (a_0 w_0 + a_1 w_1), and the normal one, by original index. */
typedef struct two {
    double vt, vn, w[2], vcm_t[2];
} two;

static two read_two(const bg_system *s, double nx, double ny)
{
    int a = s->id[0] == 0 ? 0 : 1, b = 1 - a;
    const double tx = -ny, ty = nx;
    two o;
    const double dvx = s->vx[a] - s->vx[b], dvy = s->vy[a] - s->vy[b];
    o.vn = dvx * nx + dvy * ny;
    o.vt = dvx * tx + dvy * ty - (s->rad[a] * s->w[a] + s->rad[b] * s->w[b]);
    o.w[0] = s->w[a];
    o.w[1] = s->w[b];
    o.vcm_t[0] = s->vx[a] * tx + s->vy[a] * ty;
    o.vcm_t[1] = s->vx[b] * tx + s->vy[b] * ty;
    return o;
}

/* Disk 0 (d = 1) at the left, disk 1 (d = 1.4) at the right, approaching
 * along x at vn with tangential (y) relative velocity vt; returns the
 * state after they part. n_hat = r_0 - r_1 over its length = -x. */
static two collide_law(double mu, double kt, double alpha, bg_tangential law, double vn,
                       double vt, double dt, two *before)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 2;
    p.Q = INFINITY;
    p.dt = dt;
    p.alpha = alpha;
    p.friction_mu = mu;
    p.friction_stiffness = kt;
    p.friction_tangential = law;
    const double d0 = 1.0, d1 = 1.4, dij = 0.5 * (d0 + d1), gap = 1e-6;
    const double m0 = 0.5 * BG_PI * d0 * d0, m1 = 0.5 * BG_PI * d1 * d1, M = m0 + m1;
    double x[2] = {-0.5 * dij - gap, 0.5 * dij + gap}, y[2] = {0.0, 0.0};
    double vx[2] = {vn * m1 / M, -vn * m0 / M}, vy[2] = {vt * m1 / M, -vt * m0 / M};
    double d[2] = {d0, d1};
    bg_system *s = NULL;
    char msg[256];
    CHECK(bg_system_create_state(&p, 20.0, 0.0, x, y, vx, vy, d, &s, msg, sizeof msg)
          == BG_OK);
    const double nx = -1.0, ny = 0.0;
    *before = read_two(s, nx, ny);
    int touched = 0;
    for (int k = 0; k < 200000; k++) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        const int a = s->id[0] == 0 ? 0 : 1, b = 1 - a;
        const double dx = s->x[a] - s->x[b], dy = s->y[a] - s->y[b];
        const int touching = dx * dx + dy * dy < dij * dij;
        touched |= touching;
        if (touched && !touching)
            break;
    }
    CHECK(touched);
    /* along the first n_hat: it turns by some v_t T / d_ij during the
     * contact, which the slow approach keeps within 1e-3 */
    two after = read_two(s, nx, ny);
    bg_system_destroy(s);
    return after;
}

static two collide(double mu, double kt, double vn, double vt, double dt, two *before)
{
    return collide_law(mu, kt, 2.0, BG_TANGENTIAL_LINEAR, vn, vt, dt, before);
}

/* The sticking Hertz-Mindlin collision of disks d = 1 and 1.4 (d_ij =
 * 1.2) as two equations, integrated by RK4 at 1e-5 of its duration: the
 * overlap m_red delta'' = -(delta/d_ij)^(3/2) / d_ij, the contact points'
 * tangential displacement (m_red/3) u'' = -k_t(delta) u, with Mindlin's
 * k_t = kt (3/2) (delta/d_ij)^(1/2) / d_ij^2, from delta = u = 0 at
 * speeds vn and vt; returns u'(out) / vt where delta returns to 0. */
static double hertz_mindlin_exact(double kt, double vn)
{
    const double d = 1.2, m1 = 0.5 * BG_PI, m2 = 0.5 * BG_PI * 1.96, m = m1 * m2 / (m1 + m2);
    double y[4] = {0.0, vn, 0.0, 1.0};  /* delta, delta', u, u' (vt = 1: linear in vt) */
#define RHS(s, out)                                                                        \
    do {                                                                                   \
        const double x = (s)[0] > 0.0 ? (s)[0] / d : 0.0;                                  \
        const double k = kt / (d * d) * 1.5 * sqrt(x);                                     \
        (out)[0] = (s)[1];                                                                 \
        (out)[1] = -pow(x, 1.5) / d / m;                                                   \
        (out)[2] = (s)[3];                                                                 \
        (out)[3] = -k * (s)[2] / (m / 3.0);                                                \
    } while (0)
    /* the duration, 3.22 (m_red^2 d_ij^5 / vn)^(1/5) for this law, sets the step */
    const double h = 3.3 * pow(m * m * pow(d, 5.0) / vn, 0.2) * 1e-5;
    for (int n = 0; n < 10000000; n++) {
        double k1[4], k2[4], k3[4], k4[4], t[4];
        RHS(y, k1);
        for (int c = 0; c < 4; c++) t[c] = y[c] + 0.5 * h * k1[c];
        RHS(t, k2);
        for (int c = 0; c < 4; c++) t[c] = y[c] + 0.5 * h * k2[c];
        RHS(t, k3);
        for (int c = 0; c < 4; c++) t[c] = y[c] + h * k3[c];
        RHS(t, k4);
        for (int c = 0; c < 4; c++) y[c] += h / 6.0 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
        if (n > 10 && y[0] <= 0.0)
            break;
    }
#undef RHS
    return y[3];
}

/* Hertz-Mindlin (friction.tangential = "mindlin", alpha = 5/2) against
 * hertz_mindlin_exact: the tangential speed out over in of a sticking
 * oblique collision, to 2e-3 as the linear law's is (collide_tests). The
 * speed is low, 1e-5, because the Hertz contact lasts long (39 here) and
 * the contact normal turns by v_t T / d_ij meanwhile, which mixes T v_n /
 * d_ij of the normal speed into the tangential one read along the first
 * normal (1.3% at v_n = 1e-3, 3e-4 here). For kt = 1/3 Mindlin's answer
 * is -1 at any speed (the equations give it to 1e-8). The linear spring
 * on the Hertz law gives another, beyond ten times the tolerance, so a
 * stiffness that does not follow the overlap fails (that one is not the
 * equations' sticking answer: where the normal force vanishes at the
 * edges, a constant stiffness outgrows the Coulomb limit and slides,
 * which Mindlin's, vanishing with it, never does here). */
static void mindlin_tests(void)
{
    const double vn = 1e-5, kt = 1.0 / 3.0;
    const double exact = hertz_mindlin_exact(kt, vn);
    two in, out = collide_law(100.0, kt, 2.5, BG_TANGENTIAL_MINDLIN, vn, 0.05 * vn, 0.002, &in);
    two in_l, out_l = collide_law(100.0, kt, 2.5, BG_TANGENTIAL_LINEAR, vn, 0.05 * vn, 0.002,
                                  &in_l);
    fprintf(stderr, "Hertz-Mindlin, sticking, kt = %.4f: v_t out/in = %.6f (two-body equations "
            "%.6f); the linear spring %.6f\n", kt, out.vt / in.vt, exact, out_l.vt / in_l.vt);
    CHECK_NEAR(out.vt / in.vt, exact, 2e-3);
    CHECK(fabs(out_l.vt / in_l.vt - exact) > 10.0 * 2e-3);
}

static void collide_tests(void)
{
    const double vn = 1e-4, m_red = (BG_PI / 2) * (BG_PI / 2 * 1.96) / (BG_PI / 2 * 2.96);
    /* sticking: v_t,out = cos(pi sqrt(3 kt)) v_t,in */
    const double kts[2] = {1.0 / 3.0, 4.0 / 3.0};
    for (int c = 0; c < 2; c++) {
        two in, out = collide(100.0, kts[c], vn, 0.05 * vn, 0.002, &in);
        const double ratio = out.vt / in.vt, exact = cos(BG_PI * sqrt(3.0 * kts[c]));
        fprintf(stderr, "sticking, kt = %.4f: v_t out/in = %.6f (exact %.6f), v_n out/in = "
                "%.6f\n", kts[c], ratio, exact, out.vn / in.vn);
        CHECK_NEAR(ratio, exact, 2e-3);
        CHECK_NEAR(out.vn / in.vn, -1.0, 1e-3);
        /* I dw = -/+ a J . t_hat for disk 0 (contact point at -a n_hat) and
         * disk 1 (at +a n_hat), J = m dv_t of its centre (I = m a^2 / 2) */
        const double a[2] = {0.5, 0.7}, side[2] = {-1.0, 1.0};
        for (int i = 0; i < 2; i++) {
            const double m = 0.5 * BG_PI * 4.0 * a[i] * a[i];
            const double J = m * (out.vcm_t[i] - in.vcm_t[i]);
            CHECK_NEAR(0.5 * m * a[i] * a[i] * (out.w[i] - in.w[i]), side[i] * a[i] * J,
                       1e-3 * a[i] * m_red * fabs(in.vt));  /* J vanishes for kt = 4/3 */
        }
    }
    /* sliding: the Coulomb bound, dv_t = 6 mu v_n (J_t = mu J_n, J_n = 2 m_red v_n) */
    const double mu = 0.1;
    two in, out = collide(mu, 1.0 / 3.0, vn, vn, 0.002, &in);
    const double J_n = m_red * fabs(in.vn - out.vn), dvt = fabs(in.vt - out.vt);
    fprintf(stderr, "sliding, mu = %g: dv_t = %.6e, 3 mu J_n / m_red = %.6e (6 mu v_n = %.6e)\n",
            mu, dvt, 3.0 * mu * J_n / m_red, 6.0 * mu * vn);
    CHECK_NEAR(dvt, 3.0 * mu * J_n / m_red, 2e-3 * dvt);
    CHECK_NEAR(J_n, 2.0 * m_red * vn, 1e-3 * J_n);
}

/* Two equal disks (d = 1) meeting head-on at vn, spinning at w and -w
 * (their contact points then move together: no tangential spring, and
 * the rolling torques, equal and opposite on equal disks, keep it so),
 * with rolling resistance mu_r of stiffness kr, Q = inf: the relative
 * spin w_0 - w_1 before and after the contact. */
static void rolling_collide(double mu_r, double kr, double vn, double w, double dt,
                            double *before, double *after)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 2;
    p.Q = INFINITY;
    p.dt = dt;
    p.friction_mu = 100.0;
    p.friction_rolling = mu_r;
    p.friction_rolling_stiffness = kr;
    const double d = 1.0, gap = 1e-6;
    double x[2] = {-0.5 * d - gap, 0.5 * d + gap}, y[2] = {0.0, 0.0};
    double vx[2] = {0.5 * vn, -0.5 * vn}, vy[2] = {0.0, 0.0}, dd[2] = {d, d};
    bg_system *s = NULL;
    char msg[256];
    CHECK(bg_system_create_state(&p, 20.0, 0.0, x, y, vx, vy, dd, &s, msg, sizeof msg) == BG_OK);
    if (!s)
        return;
    s->w[0] = w;
    s->w[1] = -w;
    CHECK(bg_system_set_velocities(s, s->vx, s->vy) == BG_OK);  /* the accelerations anew */
    *before = s->w[0] - s->w[1];
    int touched = 0;
    for (int k = 0; k < 200000; k++) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        const double dx = s->x[0] - s->x[1], dy = s->y[0] - s->y[1];
        const int touching = dx * dx + dy * dy < d * d;
        touched |= touching;
        if (touched && !touching)
            break;
    }
    CHECK(touched);
    CHECK(s->nb.npairs == 0 || (s->nb.xi_x[0] == 0.0 && s->nb.xi_y[0] == 0.0));
    const int a = s->id[0] == 0 ? 0 : 1, b = 1 - a;
    *after = s->w[a] - s->w[b];
    bg_system_destroy(s);
}

/* Rolling resistance (friction.h), against the exact two-body answers.
 * Sticking: the rolling displacement psi' = R Omega and I Omega' / 2 =
 * -R k_r psi make an oscillation at w_r^2 = 2 R^2 k_r / I while the
 * contact lasts pi / w_n, so Omega_out = cos(pi w_r / w_n) Omega_in =
 * cos(pi sqrt(k_r / 2)) Omega_in for d = 1 (R = 1/4, I = pi/16, m_red =
 * pi/4). Sliding from first touch: |dOmega| = (2 R / I) mu_r J_n, J_n =
 * 2 m_red v_n. A torque on one disk only, or of the wrong sign, or the
 * limit not applied, fails. */
static void rolling_tests(void)
{
    const double vn = 1e-3, kr = 1.0 / 3.0, R = 0.25, I = BG_PI / 16.0, m_red = BG_PI / 4.0;
    double in, out;
    rolling_collide(100.0, kr, vn, 1e-3, 0.002, &in, &out);
    const double exact = cos(BG_PI * sqrt(kr / 2.0));
    fprintf(stderr, "rolling, sticking, kr = %.4f: Omega out/in = %.6f (exact %.6f)\n", kr,
            out / in, exact);
    CHECK_NEAR(out / in, exact, 2e-3);
    const double mu_r = 0.01;
    rolling_collide(mu_r, kr, vn, 1.0, 0.002, &in, &out);
    const double change = 2.0 * R / I * mu_r * 2.0 * m_red * vn;
    fprintf(stderr, "rolling, sliding, mu_r = %g: dOmega = %.6e (exact %.6e)\n", mu_r,
            in - out, change);
    CHECK_NEAR(in - out, change, 2e-3 * change);
}

/* The frictional model of a test: mu, rolling resistance (0: none), the
 * elastic exponent and the tangential spring's law. */
typedef struct model {
    double mu, rolling, alpha;
    bg_tangential tangential;
} model;

/* A sheared frictional system (N = 256, phi 0.82) of model m after some strain. */
static bg_system *sheared_model(model m, double Q, double rate, double strain, uint64_t seed)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 256;
    p.phi = 0.82;
    p.Q = Q;
    p.rate = rate;
    p.seed = seed;
    p.friction_mu = m.mu;
    p.friction_rolling = m.rolling;
    p.alpha = m.alpha;
    p.friction_tangential = m.tangential;
    bg_system *s = make_system_from(&p);
    int64_t steps;
    bg_steps_for_strain(s, strain, &steps);
    CHECK(bg_advance(s, steps, NULL, NULL) == BG_OK);
    return s;
}

static bg_system *sheared(double mu, double Q, double rate, double strain, uint64_t seed)
{
    return sheared_model((model){mu, 0.0, 2.0, BG_TANGENTIAL_LINEAR}, Q, rate, strain, seed);
}

/* Energy conserved without dashpots, at rate 0: E_el + E_kin exactly
 * for mu = 0, and with sticking friction E_el + E_kin + the integral of
 * D dt (the springs slide only where a contact opens, f_n -> 0); with
 * sticking rolling resistance too, its springs' energy in E_el. Over 100
 * time units at step dt; returns the largest change over E. */
static double conserve_at(model m, double dt)
{
    const double mu = m.mu, rolling = m.rolling;
    bg_system *s = sheared_model(m, 1.0, 1e-2, 0.5, 5);
    CHECK(bg_system_set_rate(s, 0.0) == BG_OK);
    CHECK(bg_system_set_dt(s, dt) == BG_OK);
    CHECK(bg_system_set_Q(s, INFINITY) == BG_OK);
    bg_sample a, b;
    bg_observe(s, &a);
    const double E = a.E_el + a.E_kin;
    double worst = 0.0, rot = 0.0, tan = 0.0, lost = 0.0;
    for (int k = 0; k < (int)lround(100.0 / dt); k++) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        bg_observe(s, &b);
        lost += b.D * s->dt;  /* the energy the limit took in this step */
        worst = fmax(worst, fabs(b.E_el + b.E_kin + lost - E));
        rot = fmax(rot, b.E_rot);
        tan = fmax(tan, b.E_tan);
    }
    fprintf(stderr, "conserve mu = %g, rolling %g, alpha %g, %s spring, dt %g: E = %.6e, "
            "largest change of E + lost %.2e over 100 time units (E_rot up to %.2e, E_tan up "
            "to %.2e, lost to sliding %.2e)\n", mu, rolling, m.alpha,
            m.tangential ? "Mindlin's" : "linear", dt, E, worst, rot, tan, lost);
    if (mu == 0) {
        CHECK(lost == 0.0 && rot == 0.0 && tan == 0.0);
    } else {
        CHECK(rot > 2e-2 * E && tan > 2e-2 * E);  /* both matter at this tolerance */
    }
    bg_system_destroy(s);
    return worst / E;
}

/* conserve_at's tolerances: frictionless O(dt^2), 2e-5 of E at dt 0.02;
 * with friction the steps where contacts open are the integrator's worst,
 * 1e-3. Mindlin's spring books the energy its stiffness moves with the
 * overlap from the step's mean normal velocity (forces.c), first-order
 * where a contact begins (the stiffness goes as sqrt(xi) from 0): there
 * the change must shrink with the step, at least by 1.7 when it halves
 * (measured: 1.41e-3, 7.3e-4, 3.7e-4 of E at 0.02, 0.01, 0.005), where
 * with that energy left out of the books it is 0.28 and 0.27 of E. */
static void conserve(model m)
{
    const double at = conserve_at(m, 0.02);
    if (m.tangential == BG_TANGENTIAL_MINDLIN && m.alpha != 2.0) {
        const double half = conserve_at(m, 0.01);
        CHECK(at < 3e-3 && half < at / 1.7);
    } else {
        CHECK(at < (m.mu == 0.0 ? 2e-5 : 1e-3));
    }
}

/* d(E_el + E_kin)/dt = W - D step by step, as test_physics checks it
 * without friction (the residual is the integrator's). */
static void exact_balance(model m, double dt_factor, double *residual, double *drift)
{
    const double rolling = m.rolling;
    bg_system *s = sheared_model(m, 1.0, 1e-2, 0.2, 21);
    CHECK(bg_system_set_dt(s, dt_factor * s->dt) == BG_OK);
    bg_sample a, b;
    bg_observe(s, &a);
    double worst = 0.0, scale = 0.0, work = 0.0, change = 0.0, slide = 0.0, D = 0.0;
    for (int k = 0; k < 4000; k++) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        bg_observe(s, &b);
        const double dE = (b.E_el + b.E_kin) - (a.E_el + a.E_kin);
        /* the dashpots' D by the trapezoid, the limit's loss as it fell in this step */
        const double flux = 0.5 * s->dt * ((a.W - a.D + a.D_slide) + (b.W - b.D + b.D_slide))
                            - s->dt * b.D_slide;
        worst = fmax(worst, fabs(dE - flux));
        scale = fmax(scale, 0.5 * s->dt * (a.W + a.D + b.W + b.D));
        work += flux;
        change += dE;
        slide += b.D_slide;
        D += b.D;
        a = b;
    }
    fprintf(stderr, "balance rolling %g, alpha %g, %s spring, dt %g: per-step residual %.2e of "
            "flux %.2e; dE = %.5e, integral (W - D) dt = %.5e; sliding %.1f%% of D\n", rolling,
            m.alpha, m.tangential ? "Mindlin's" : "linear", s->dt, worst, scale, change, work,
            100.0 * slide / D);
    CHECK(slide > 0.1 * D);  /* sliding matters here */
    CHECK_NEAR(change, work, 0.03 * fabs(work) + 1e-3 * scale);
    *residual = worst / scale;
    *drift = fabs(change - work) / fabs(work);
    bg_system_destroy(s);
}

static void steady_balance(void)
{
    bg_system *s = sheared(0.5, 1.0, 1e-2, 2.0, 31);
    int64_t steps, every;
    bg_steps_for_strain(s, 8.0, &steps);
    bg_steps_for_strain(s, 0.01, &every);
    bg_measurement m;
    bg_measure_opts o = {.steps = steps, .every = every, .discard = 0.0};
    CHECK(bg_measure(s, &o, &m) == BG_OK);
    bg_average diff, slide;
    bg_average_init(&diff);
    bg_average_init(&slide);
    for (size_t k = m.nseries - (size_t)m.used; k < m.nseries; k++) {
        bg_average_add(&diff, m.series[k].W - m.series[k].D);
        bg_average_add(&slide, m.series[k].D_slide);
    }
    const double mean = bg_average_mean(&diff), err = bg_average_error(&diff);
    const double D = m.q[BG_Q_D].mean;
    fprintf(stderr, "steady mu 0.5: <W> = %.5e +- %.1e, <D> = %.5e +- %.1e (sliding %.5e), "
            "<W - D> = %.2e +- %.2e\n", m.q[BG_Q_W].mean, m.q[BG_Q_W].err, D, m.q[BG_Q_D].err,
            bg_average_mean(&slide), mean, err);
    CHECK(fabs(mean) < 3.0 * err);
    CHECK(bg_average_mean(&slide) > 3.0 * err);  /* leaving sliding out would show */
    bg_measurement_free(&m);
    bg_system_destroy(s);
}

/* The springs of the brute force, by original indices (i < j). */
typedef struct spring {
    double x, y;
} spring;

/* Forces and torques on every disk from all pairs, springs advanced with
 * the step's mean velocities, as friction.h has it, by original index. */
static void brute_forces(const bg_system *s, const double *x, const double *y, const double *v0x,
                         const double *v0y, const double *w0, const double *vpx,
                         const double *vpy, const double *wp, const double *rad, spring *xi,
                         double *fx, double *fy, double *tq)
{
    const int N = s->N;
    const double L = s->box.L, off = s->box.offset, rate = s->params.rate, dt = s->dt;
    const double kd = s->kd, mu = s->mu;
    memset(fx, 0, (size_t)N * sizeof *fx);
    memset(fy, 0, (size_t)N * sizeof *fy);
    memset(tq, 0, (size_t)N * sizeof *tq);
    for (int i = 0; i < N; i++)
        for (int j = i + 1; j < N; j++) {
            spring *z = &xi[(size_t)i * N + j];
            double dx = x[i] - x[j], dy = y[i] - y[j];
            const double n = nearbyint(dy / L);
            dy -= n * L;
            dx -= n * off;
            dx -= L * nearbyint(dx / L);
            const double dij = rad[i] + rad[j], r = sqrt(dx * dx + dy * dy);
            if (!(r < dij)) {
                z->x = z->y = 0.0;
                continue;
            }
            const double nx = dx / r, ny = dy / r;
            const double dvx = vpx[i] - vpx[j] - n * rate * L, dvy = vpy[i] - vpy[j];
            const double fn = (1.0 - r / dij) / dij - kd * (dvx * nx + dvy * ny);
            /* the spring: turned, advanced, held to the Coulomb limit */
            double ax = z->x, ay = z->y;
            const double along = ax * nx + ay * ny, m2 = ax * ax + ay * ay;
            ax -= along * nx;
            ay -= along * ny;
            const double p2 = ax * ax + ay * ay;
            if (p2 > 0) {
                ax *= sqrt(m2 / p2);
                ay *= sqrt(m2 / p2);
            }
            const double mx = 0.5 * (dvx + v0x[i] - v0x[j] - n * rate * L);
            const double my = 0.5 * (dvy + v0y[i] - v0y[j]);
            const double spin = 0.5 * (rad[i] * (w0[i] + wp[i]) + rad[j] * (w0[j] + wp[j]));
            const double cx = mx + spin * ny, cy = my - spin * nx, cn = cx * nx + cy * ny;
            ax += (cx - cn * nx) * dt;
            ay += (cy - cn * ny) * dt;
            const double ks = s->ktan / (dij * dij), f = ks * sqrt(ax * ax + ay * ay);
            if (f > mu * fabs(fn)) {
                ax *= mu * fabs(fn) / f;
                ay *= mu * fabs(fn) / f;
            }
            z->x = ax;
            z->y = ay;
            const double gx = fn * nx - ks * ax, gy = fn * ny - ks * ay;
            fx[i] += gx;
            fy[i] += gy;
            fx[j] -= gx;
            fy[j] -= gy;
            const double lever = nx * (-ks * ay) - ny * (-ks * ax);
            tq[i] -= rad[i] * lever;
            tq[j] -= rad[j] * lever;
        }
}

static void brute(void)
{
    bg_system *s = sheared(0.3, 1.0, 3e-2, 0.3, 9);
    CHECK(bg_system_set_threads(s, 2) == BG_OK);
    bg_system_track_events(s, 1);
    const int N = s->N;
    spring *xi = calloc((size_t)N * N, sizeof *xi);
    double *buf = calloc(14 * (size_t)N, sizeof *buf);
    double *x = buf, *y = x + N, *v0x = y + N, *v0y = v0x + N, *w0 = v0y + N, *vpx = w0 + N;
    double *vpy = vpx + N, *wp = vpy + N, *rad = wp + N, *fx = rad + N, *fy = fx + N;
    double *tq = fy + N, *ex = tq + N, *et = ex + N;
    /* the springs now, from the engine: the brute force keeps its own from here */
    for (int i = 0; i < N; i++)
        for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
            int a = s->id[i], b = s->id[s->nb.j[k]];
            const double sign = a < b ? 1.0 : -1.0;
            spring *z = &xi[(size_t)(a < b ? a : b) * N + (a < b ? b : a)];
            z->x = sign * s->nb.xi_x[k];
            z->y = sign * s->nb.xi_y[k];
        }
    const int64_t rebuilds = s->nb.rebuilds;
    double worst_f = 0.0, worst_t = 0.0, fscale = 0.0;
    int sliding = 0;
    for (int step = 0; step < 600; step++) {
        for (int i = 0; i < N; i++) {  /* a(t), w(t) by original index */
            v0x[s->id[i]] = s->ax[i];
            v0y[s->id[i]] = s->ay[i];
            w0[s->id[i]] = s->w[i];
        }
        CHECK(bg_integrate(s, 1) == BG_OK);
        for (int i = 0; i < N; i++) {
            const int k = s->id[i];
            x[k] = s->x[i];
            y[k] = s->y[i];
            vpx[k] = s->vpx[i];
            vpy[k] = s->vpy[i];
            /* v(t) as the step's rebuild has it (a wrap moves v_x by rate L):
             * the prediction v + a dt less a dt */
            v0x[k] = s->vpx[i] - v0x[k] * s->dt;
            v0y[k] = s->vpy[i] - v0y[k] * s->dt;
            wp[k] = s->wp[i];
            rad[k] = s->rad[i];
        }
        brute_forces(s, x, y, v0x, v0y, w0, vpx, vpy, wp, rad, xi, fx, fy, tq);
        for (int i = 0; i < N; i++) {
            const int k = s->id[i];
            const double m = s->mass[i], I = 1.0 / s->inv_inertia[i];
            worst_f = fmax(worst_f, fmax(fabs(s->ax[i] * m - fx[k]), fabs(s->ay[i] * m - fy[k])));
            worst_t = fmax(worst_t, fabs(s->aw[i] * I - tq[k]));
            fscale = fmax(fscale, fabs(fx[k]) + fabs(fy[k]));
        }
        for (size_t k = 0; k < s->nb.npairs; k++)
            sliding += s->nb.slip[k] > 0;
    }
    (void)ex;
    (void)et;
    fprintf(stderr, "brute force, 600 steps, %lld rebuilds, %d sliding contact-steps: "
            "largest force difference %.2e (of %.2e), torque %.2e\n",
            (long long)(s->nb.rebuilds - rebuilds), sliding, worst_f, fscale, worst_t);
    CHECK(s->nb.rebuilds - rebuilds >= 3);
    CHECK(sliding > 100);
    CHECK(worst_f < 1e-12 * fscale + 1e-15);
    CHECK(worst_t < 1e-12 * fscale + 1e-15);
    free(buf);
    free(xi);
    bg_system_destroy(s);
}

static void same(void)
{
    /* mu = 0, with any kt, is the frictionless model bit for bit */
    bg_params p;
    bg_params_init(&p);
    p.N = 512;
    p.phi = 0.82;
    p.rate = 1e-2;
    p.seed = 3;
    bg_system *plain = make_system_from(&p);
    p.friction_stiffness = 0.7;
    bg_system *zero = make_system_from(&p);
    CHECK(bg_integrate(plain, 3000) == BG_OK);
    CHECK(bg_integrate(zero, 3000) == BG_OK);
    CHECK(same_state(plain, zero) && !zero->spin);
    bg_system_destroy(plain);
    bg_system_destroy(zero);
    /* friction on 1 and 3 threads, and through a snapshot, without and with
     * rolling resistance */
    for (int rolling = 0; rolling < 2; rolling++) {
    const model m = rolling ? (model){0.5, 0.1, 2.5, BG_TANGENTIAL_MINDLIN}
                            : (model){0.5, 0.0, 2.0, BG_TANGENTIAL_LINEAR};
    bg_system *one = sheared_model(m, 1.0, 1e-2, 0.1, 4), *three = NULL, *loaded = NULL;
    CHECK(bg_system_copy(one, &three) == BG_OK);
    CHECK(bg_system_set_threads(three, 3) == BG_OK);
    char path[] = "/tmp/bagnold_friction_XXXXXX";
    const int fd = mkstemp(path);
    CHECK(fd >= 0);
    close(fd);
    unlink(path);
    char msg[512];
    CHECK(bg_snapshot_save(path, "mid", one, 0, msg, sizeof msg) == BG_OK);
    CHECK(bg_snapshot_load(path, "mid", &loaded, msg, sizeof msg) == BG_OK);
    unlink(path);
    CHECK(loaded && same_state(one, loaded));
    const int64_t rebuilds = one->nb.rebuilds;
    CHECK(bg_integrate(one, 3000) == BG_OK);
    CHECK(bg_integrate(three, 3000) == BG_OK);
    if (loaded)
        CHECK(bg_integrate(loaded, 3000) == BG_OK);
    CHECK(one->nb.rebuilds - rebuilds > 5);
    CHECK(!bg_system_threads_available() || same_state(one, three));
    CHECK(loaded && same_state(one, loaded));
    fprintf(stderr, "same: mu = 0 frictionless bit for bit; friction (rolling %g, alpha %g, "
            "%s spring) the same on 1 and 3 threads and through a snapshot, over %lld "
            "rebuilds\n", m.rolling, m.alpha, m.tangential ? "Mindlin's" : "a linear",
            (long long)(one->nb.rebuilds - rebuilds));
    bg_system_destroy(one);
    bg_system_destroy(three);
    bg_system_destroy(loaded);
    }
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[1] : "all";
    const int all = !strcmp(what, "all");
    if (all || !strcmp(what, "collide")) {
        collide_tests();
        rolling_tests();
        mindlin_tests();
    }
    if (all || !strcmp(what, "conserve")) {
        conserve((model){0.0, 0.0, 2.0, BG_TANGENTIAL_LINEAR});
        conserve((model){100.0, 0.0, 2.0, BG_TANGENTIAL_LINEAR});
        conserve((model){100.0, 100.0, 2.0, BG_TANGENTIAL_LINEAR});
        conserve((model){100.0, 0.0, 2.5, BG_TANGENTIAL_MINDLIN});
    }
    if (all || !strcmp(what, "balance")) {
        /* as friction is, with rolling resistance, and Hertz with Mindlin's spring */
        const model models[3] = {{0.5, 0.0, 2.0, BG_TANGENTIAL_LINEAR},
                                 {0.5, 0.1, 2.0, BG_TANGENTIAL_LINEAR},
                                 {0.5, 0.0, 2.5, BG_TANGENTIAL_MINDLIN}};
        for (int k = 0; k < 3; k++) {
            double r1, r2, d1, d2;  /* the integrator's errors: O(dt^2) */
            exact_balance(models[k], 1.0, &r1, &d1);
            exact_balance(models[k], 0.5, &r2, &d2);
            CHECK(r1 < 0.05);
            CHECK(r2 < r1 / 1.5);
            CHECK(d2 < d1 / 3.0);
        }
        steady_balance();
    }
    if (all || !strcmp(what, "brute"))
        brute();
    if (all || !strcmp(what, "same"))
        same();
    return CHECK_DONE();
}
