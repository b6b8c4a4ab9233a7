/* test_oscillate.c — oscillatory shear (oscillate.h) against what is known:
 *   1. the Fourier estimator on a synthetic stress
 *        sigma = s0 + gamma0 (G' sin wt + G'' cos wt) + a3 sin(3 wt + 0.7) + noise
 *      recovers G', G'' (the sign of G'' included: a stress leading the
 *      strain by a quarter period is loss, not -loss) and the harmonics'
 *      weight a3 / (gamma0 |G*|), exactly without noise and within its
 *      errors with it, the errors as large as the noise makes them;
 *   2. the drive: the strain and the Lees–Edwards offset follow
 *      gamma0 sin(omega t) exactly at every step, and return to the start;
 *   3. a linear elastic solid, a packing of the paper's model (CD_n,
 *      inertial, Q = 1) at phi = 0.90 well above phi_J = 0.8433 at
 *      gamma0 = 1e-4 and T = 4000 (beyond its slowest relaxation): G'' <<
 *      G', G'' > 0 (it dissipates: pi gamma0^2 G'' L^2 a cycle, which the
 *      dashpots' mean dissipation D T must match), and G' equals within 1% the shear
 *      modulus of a static step strain (affine by 1e-4, relaxed at rate 0
 *      until the forces balance, G = delta sigma / delta gamma);
 *   4. a viscous fluid: overdamped RD_0 disks at phi = 0.75, below
 *      jamming, whose stress follows the rate, at gamma0 = 8 (far beyond
 *      the strain that rebuilds the contacts after a reversal): G' < G''/8. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "integrate.h"
#include "stress.h"
#include <bagnold/observe.h>
#include <bagnold/oscillate.h>
#include "system_impl.h"

/* A normal deviate (Box–Muller) from a fixed LCG: the test is reproducible. */
static double normal(uint64_t *state)
{
    double u[2];
    for (int k = 0; k < 2; k++) {
        *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
        u[k] = ((double)(*state >> 11) + 0.5) / 9007199254740992.0;
    }
    return sqrt(-2.0 * log(u[0])) * cos(2.0 * BG_PI * u[1]);
}

static void synthetic(void)
{
    enum { M = 64, CYCLES = 40 };
    const double g0 = 0.02, Gs = 3.0, Gl = 0.8, a3 = 0.25 * g0 * hypot(Gs, Gl), noise = 0.01;
    static double sigma[M * CYCLES];
    for (int pass = 0; pass < 2; pass++) {
        uint64_t rng = 12345;
        for (int k = 0; k < M * CYCLES; k++) {
            const double th = 2.0 * BG_PI * (double)((k % M) + 1) / M;
            sigma[k] = 0.3 + g0 * (Gs * sin(th) + Gl * cos(th)) + a3 * sin(3 * th + 0.7)
                       + (pass ? noise * normal(&rng) : 0.0);
            if (k < M)  /* a transient in the first cycle, which discard leaves out */
                sigma[k] += 5.0 * g0 * sin(th) * (1.0 - (double)k / M);
        }
        bg_moduli g;
        CHECK(bg_oscillate_moduli(sigma, M * CYCLES, M, 1, g0, &g) == BG_OK);
        if (pass == 0) {  /* exact without noise */
            CHECK_NEAR(g.storage.mean, Gs, 1e-12);
            CHECK_NEAR(g.loss.mean, Gl, 1e-12);
            CHECK_NEAR(g.harmonics.mean, 0.25, 1e-12);
            CHECK(g.storage.err < 1e-12 && g.loss.err < 1e-12);
        } else {
            /* the error of one cycle's G' is noise sqrt(2/M) / gamma0 */
            const double se = noise * sqrt(2.0 / M) / g0 / sqrt(CYCLES - 1.0);
            printf("synthetic: G' = %.5f +- %.5f (3.0), G'' = %.5f +- %.5f (0.8), "
                   "harmonics = %.5f +- %.5f (0.25), expected error %.5f\n", g.storage.mean,
                   g.storage.err, g.loss.mean, g.loss.err, g.harmonics.mean, g.harmonics.err,
                   se);
            CHECK_NEAR(g.storage.mean, Gs, 4 * g.storage.err);
            CHECK_NEAR(g.loss.mean, Gl, 4 * g.loss.err);
            CHECK_NEAR(g.harmonics.mean, 0.25, 4 * g.harmonics.err + 0.01);
            CHECK(g.storage.err > 0.5 * se && g.storage.err < 2 * se);
            CHECK(g.loss.err > 0.5 * se && g.loss.err < 2 * se);
        }
    }
    /* a stress a quarter period ahead of the strain, gamma0 cos: all loss, positive */
    for (int k = 0; k < M * 3; k++)
        sigma[k] = g0 * 2.0 * cos(2.0 * BG_PI * ((k % M) + 1) / M);
    bg_moduli g;
    CHECK(bg_oscillate_moduli(sigma, M * 3, M, 0, g0, &g) == BG_OK);
    CHECK_NEAR(g.loss.mean, 2.0, 1e-12);
    CHECK_NEAR(g.storage.mean, 0.0, 1e-12);
    CHECK(bg_oscillate_moduli(sigma, M * 3, M, 3, g0, &g) == BG_EINVAL);  /* no cycle kept */
    CHECK(bg_oscillate_moduli(sigma, M * 3 - 1, M, 0, g0, &g) == BG_EINVAL);
    CHECK(bg_oscillate_moduli(sigma, M * 3, 7, 0, g0, &g) == BG_EINVAL);
}

/* A packing at phi relaxed at rate 0: the paper's model, or overdamped RD_0. */
static bg_system *packing(double phi, int N, int overdamped)
{
    bg_params p;
    bg_params_init(&p);
    p.N = N;
    p.phi = phi;
    p.Q = 1.0;
    p.rate = 0.0;
    p.seed = 3;
    if (overdamped) {
        p.law = BG_RD0;
        p.dynamics = BG_OVERDAMPED;
    }
    bg_system *s;
    CHECK(bg_system_create(&p, &s, NULL, 0) == BG_OK);
    CHECK(bg_integrate(s, (int64_t)(16000 / s->dt)) == BG_OK);
    return s;
}

static double shear_stress(const bg_system *s)
{
    bg_sample x;
    bg_observe_stress(s, &x);
    return bg_tensor_shear(x.total);
}

/* The largest force on a disk (at rest: m a), against contact forces of 1e-2 */
static double largest_force(const bg_system *s)
{
    double most = 0;
    for (int i = 0; i < s->N; i++)
        most = fmax(most, hypot(s->ax[i], s->ay[i]) * s->mass[i]);
    return most;
}

typedef struct drive_check {
    double strain0, time0, g0, omega, worst_strain, worst_offset;
} drive_check;

static int follow(void *user, const bg_system *s, double done)
{
    (void)done;
    drive_check *d = user;
    const double want = d->strain0 + d->g0 * sin(d->omega * (s->time - d->time0));
    d->worst_strain = fmax(d->worst_strain, fabs(s->strain - want));
    const double L = s->box.L, off = s->box.offset - s->strain * L;
    d->worst_offset = fmax(d->worst_offset, fabs(off - L * nearbyint(off / L)));
    return 0;
}

static void elastic(void)
{
    bg_system *s = packing(0.90, 128, 0);
    CHECK(largest_force(s) < 1e-10);
    /* the static modulus: affine by dg, then relaxed at rate 0 */
    bg_system *c;
    CHECK(bg_system_copy(s, &c) == BG_OK);
    const double dg = 1e-4, sigma0 = shear_stress(c);
    CHECK(bg_system_affine_strain(c, dg) == BG_OK);
    const double affine = (shear_stress(c) - sigma0) / dg;
    CHECK(bg_integrate(c, (int64_t)(8000 / c->dt)) == BG_OK);
    const double G = (shear_stress(c) - sigma0) / dg;
    CHECK(largest_force(c) < 1e-10);
    bg_system_destroy(c);

    const double T = 4000.0;
    drive_check d = {s->strain, s->time, 1e-4, 2 * BG_PI / T, 0, 0};
    bg_oscillate_opts o = {.amplitude = 1e-4, .period = T, .cycles = 3, .discard = 1,
                           .samples = 64, .progress = follow, .user = &d};
    int64_t P;
    double dt;
    CHECK(bg_oscillate_plan(s, T, 64, &P, &dt) == BG_OK);
    CHECK(P % 64 == 0 && dt <= s->dt && dt > s->dt * (1 - 64.0 / P) && P * dt == T);
    const int64_t steps0 = s->steps;
    const double strain0 = s->strain, dt0 = s->dt;
    bg_measurement m;
    CHECK(bg_oscillate(s, &o, &m) == BG_OK);
    const bg_estimate Gs = m.q[BG_Q_G_storage], Gl = m.q[BG_Q_G_loss], H = m.q[BG_Q_harmonics];
    printf("elastic, phi 0.90: static G = %.5f (affine %.5f), G' = %.5f +- %.2g, "
           "G'' = %.5f +- %.2g, harmonics %.3g +- %.2g; drive off by %.2g in strain, "
           "%.2g in offset\n", G, affine, Gs.mean, Gs.err, Gl.mean, Gl.err, H.mean, H.err,
           d.worst_strain, d.worst_offset);
    CHECK_EQ_INT(m.nseries, 3 * 64);
    CHECK_EQ_INT(s->steps - steps0, 3 * P);
    CHECK(s->strain == strain0 && s->dt == dt0 && s->params.rate == 0.0);
    CHECK(d.worst_strain < 1e-12 && d.worst_offset < 1e-12 * s->box.L);
    CHECK(G > 0.01 && G < 0.5 * affine);  /* non-affine relaxation softens it */
    CHECK_NEAR(Gs.mean, G, 0.01 * G + 3 * Gs.err);
    CHECK(Gl.mean > 0 && Gl.mean < 0.03 * Gs.mean);
    /* the work of a cycle, pi gamma0^2 G'' L^2, is what the dashpots dissipate in it */
    const double L2 = s->box.L * s->box.L, work = BG_PI * 1e-8 * Gl.mean * L2;
    const bg_estimate D = m.q[BG_Q_D];
    printf("a cycle's work pi gamma0^2 G'' L^2 = %.5g, dissipation <D> T = %.5g +- %.2g\n", work,
           D.mean * T, D.err * T);
    CHECK_NEAR(work, D.mean * T, 0.02 * work + 3 * D.err * T);
    CHECK(H.mean < 1e-3);
    CHECK(isnan(m.q[BG_Q_Bp].mean) && isfinite(m.q[BG_Q_p].mean));
    bg_measurement_free(&m);

    /* misuse */
    o.discard = 4;
    CHECK(bg_oscillate(s, &o, &m) == BG_EINVAL);
    bg_measurement_free(&m);
    bg_system_destroy(s);
}

static void viscous(void)
{
    bg_system *s = packing(0.75, 128, 1);
    bg_oscillate_opts o = {.amplitude = 8, .period = 2000.0, .cycles = 3, .discard = 1,
                           .samples = 32};
    bg_measurement m;
    CHECK(bg_oscillate(s, &o, &m) == BG_OK);
    const bg_estimate Gs = m.q[BG_Q_G_storage], Gl = m.q[BG_Q_G_loss];
    printf("viscous, phi 0.75 overdamped: G' = %.3g +- %.2g, G'' = %.3g +- %.2g, "
           "eta = G'' / omega = %.3g, harmonics %.3g\n", Gs.mean, Gs.err, Gl.mean, Gl.err,
           Gl.mean * o.period / (2 * BG_PI), m.q[BG_Q_harmonics].mean);
    CHECK(Gl.mean > 0);
    CHECK(fabs(Gs.mean) < Gl.mean / 8);
    bg_measurement_free(&m);
    bg_system_destroy(s);
}

int main(void)
{
    synthetic();
    elastic();
    viscous();
    return check_failures ? 1 : 0;
}
