/* test_integrate.c — conservation laws of the integrator.
 *
 * Without dissipation and shear, velocity Verlet conserves energy to
 * O(dt^2): halving dt cuts the energy error by 4. Pair forces cancel
 * exactly, so momentum is conserved: under Lees–Edwards shear what is
 * conserved is the momentum of the fluctuations, sum m (v - rate y x_hat)
 * (both components, given sum m v_y = 0, which the affine start has):
 * d/dt sum m dv_x = sum F_x - rate sum m v_y = 0, and a wrap through the
 * top changes v_x and y together, leaving dv_x alone. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "make_system.h"
#include <bagnold/observe.h>
#include <bagnold/system.h>
#include "integrate.h"

static double energy(const bg_system *s)
{
    bg_sample o;
    bg_observe(s, &o);
    return o.E_el + o.E_kin;
}

/* Largest |E(t) - E(0)| over `time` of elastic dynamics with step dt. */
static double energy_error(const bg_system *start, double dt, double time)
{
    bg_system *s;
    CHECK(bg_system_copy(start, &s) == BG_OK);
    CHECK(bg_system_set_dt(s, 0.0) == BG_OK);
    CHECK(bg_system_set_Q(s, INFINITY) == BG_EINVAL);  /* no default step for Q = inf */
    CHECK(bg_system_set_dt(s, dt) == BG_OK);
    CHECK(bg_system_set_Q(s, INFINITY) == BG_OK);
    double e0 = energy(s), worst = 0.0;
    int64_t steps = (int64_t)(time / dt + 0.5);
    for (int64_t k = 0; k < steps; k++) {
        CHECK(bg_integrate(s, 1) == BG_OK);
        worst = fmax(worst, fabs(energy(s) - e0));
    }
    bg_system_destroy(s);
    return worst / e0;
}

static void momentum(const bg_system *s, double *px, double *py, double *scale)
{
    *px = *py = *scale = 0.0;
    for (int i = 0; i < s->N; i++) {
        *px += s->mass[i] * (s->vx[i] - s->params.rate * s->y[i]);
        *py += s->mass[i] * s->vy[i];
        *scale += s->mass[i] * (fabs(s->vx[i]) + fabs(s->vy[i]));
    }
}

int main(void)
{
    /* energy: a dense liquid, relaxed at Q = 1, then made elastic and
     * given kinetic energy by a short elastic shake */
    bg_system *s = make_system(256, 0.85, 1.0, 0.0, 3);
    CHECK(bg_integrate(s, 2000) == BG_OK);
    double *vx = malloc(s->N * sizeof *vx), *vy = malloc(s->N * sizeof *vy);
    bg_system_state(s, NULL, NULL, vx, vy);
    for (int i = 0; i < s->N; i++) {
        vx[i] += 0.01 * sin(7.0 * i);
        vy[i] += 0.01 * cos(5.0 * i);
    }
    CHECK(bg_system_set_velocities(s, vx, vy) == BG_OK);
    free(vx);
    free(vy);
    double e1 = energy_error(s, 0.04, 40.0), e2 = energy_error(s, 0.02, 40.0);
    fprintf(stderr, "energy error %.3g (dt 0.04), %.3g (dt 0.02): ratio %.2f\n", e1, e2, e1 / e2);
    CHECK(e1 < 1e-3);
    CHECK(e1 / e2 > 3.0 && e1 / e2 < 5.0);
    bg_system_destroy(s);

    /* momentum, without and with shear, with dissipation, across rebuilds */
    const double rates[] = {0.0, 1e-3};
    for (int r = 0; r < 2; r++) {
        s = make_system(512, 0.8, 1.0, rates[r], 11);
        double *noise = malloc(s->N * sizeof *noise), *ux = malloc(s->N * sizeof *ux);
        bg_system_state(s, NULL, NULL, ux, NULL);
        for (int i = 0; i < s->N; i++)  /* momentum-free noise: disks i, i+N/2 */
            noise[i] = i < s->N / 2 ? 1e-3 / (0.5 * BG_PI) : -1e-3 / (0.5 * BG_PI * 1.96);
        CHECK(bg_system_set_velocities(s, ux, noise) == BG_OK);
        free(noise);
        free(ux);
        double px0, py0, scale;
        momentum(s, &px0, &py0, &scale);
        int64_t rebuilds = s->nb.rebuilds;
        CHECK(bg_integrate(s, 20000) == BG_OK);
        double px, py, scale1;
        momentum(s, &px, &py, &scale1);
        fprintf(stderr, "rate %g: momentum %.3g %.3g (scale %.3g), %lld rebuilds\n", rates[r],
                px, py, scale1, (long long)(s->nb.rebuilds - rebuilds));
        CHECK_NEAR(px, px0, 1e-12 * scale1 + 1e-15);
        CHECK_NEAR(py, py0, 1e-12 * scale1 + 1e-15);
        CHECK(s->nb.rebuilds > rebuilds);
        bg_system_destroy(s);
    }

    /* a blown-up integration stops with a message naming the step */
    s = make_system(256, 0.8, 1.0, 0.0, 5);
    CHECK(bg_system_set_dt(s, 3.0) == BG_OK);
    bg_status st = BG_OK;
    for (int k = 0; k < 100 && st == BG_OK; k++)
        st = bg_integrate(s, 10);
    CHECK(st == BG_EUNSTABLE);
    CHECK(strstr(bg_system_error(s), "step") != NULL);
    CHECK(strstr(bg_system_error(s), "smaller dt") != NULL);
    fprintf(stderr, "blow-up: %s\n", bg_system_error(s));
    bg_system_destroy(s);
    return CHECK_DONE();
}
