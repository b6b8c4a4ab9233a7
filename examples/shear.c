/* shear.c — embedding the bagnold engine in a C program: create a system,
 * shear it to a steady state, read its pressure tensor, and measure the
 * Bagnold coefficients with error bars.
 *
 *   cc shear.c $(pkg-config --cflags --libs bagnold) -o shear && ./shear
 *
 * Units: d_s = m0 = tau_e = 1 (bagnold.h). Prints the pressure tensor and
 * B_p, B_sigma and mu; exits non-zero, with the library's message, on any
 * failure. */
#include <bagnold/bagnold.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char **argv)
{
    bg_params p;
    bg_params_init(&p);          /* defaults: ratio 1.4, alpha 2, Q 1, ... */
    p.N = argc > 1 ? atoi(argv[1]) : 256;
    p.phi = 0.80;
    p.Q = 1.0;
    p.rate = 1e-3;
    p.seed = 1;

    char msg[256];
    bg_system *s = NULL;         /* ours to destroy */
    if (bg_system_create(&p, &s, msg, sizeof msg) != BG_OK) {
        fprintf(stderr, "shear: %s\n", msg);
        return 1;
    }
    int64_t steps;
    bg_status st = bg_steps_for_strain(s, 1.0, &steps);   /* to a steady state */
    if (st == BG_OK)
        st = bg_advance(s, steps, NULL, NULL);
    if (st != BG_OK) {
        fprintf(stderr, "shear: %s: %s\n", bg_strerror(st), bg_system_error(s));
        bg_system_destroy(s);
        return 1;
    }

    bg_sample now;               /* the pressure tensor at this moment */
    bg_observe(s, &now);
    printf("strain %.3f: p_xx = %.6g, p_xy = %.6g, p_yy = %.6g (elastic part p_xx %.6g)\n",
           bg_system_strain(s), now.total.xx, now.total.xy, now.total.yy, now.el.xx);

    int64_t every;
    bg_steps_for_strain(s, 0.01, &every);
    bg_steps_for_strain(s, 1.0, &steps);
    bg_measure_opts o = {.steps = steps, .every = every, .discard = 0.5};
    bg_measurement m;            /* ours to free, even after a failure */
    st = bg_measure(s, &o, &m);
    if (st == BG_OK)
        printf("B_p = %.4g +- %.2g, B_sigma = %.4g +- %.2g, mu = %.4f +- %.4f\n",
               m.q[BG_Q_Bp].mean, m.q[BG_Q_Bp].err, m.q[BG_Q_Bs].mean, m.q[BG_Q_Bs].err,
               m.q[BG_Q_mu].mean, m.q[BG_Q_mu].err);
    else
        fprintf(stderr, "shear: %s\n", bg_system_error(s));
    bg_measurement_free(&m);
    bg_system_destroy(s);
    return st == BG_OK ? 0 : 1;
}
