/* test_mixture.c — size mixtures (mixture.c) against what is known exactly:
 * the bidisperse mixture {1, 1.4} in fractions {1/2, 1/2} is the ratio
 * rule's system to the bit (start, step, run); phi = sum_i pi d_i^2 / (4 L^2)
 * from the disks themselves; the forces of a 20% polydispersity against an
 * O(N^2) sum of the law's forces, f = (1/d_ij)(1 - r/d_ij) r_hat
 * - (1/Q)(v_ij . r_hat) r_hat, at the start and along a sheared run; the
 * extreme pair's collision (smallest with largest disk) against the damped
 * oscillator with that pair's m_ij = m_i m_j / (m_i + m_j), m = (pi/2) d^2,
 * and d_ij: w0^2 = 1 / (d_ij^2 m_ij), g = 1 / (Q m_ij), tau = pi / sqrt(w0^2
 * - g^2/4), e = exp(-g tau / 2); the steps from the smallest disks; a
 * polydisperse state continued bit for bit; the text form. */
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include "forces.h"
#include "make_system.h"
#include "mixture.h"
#include <bagnold/collide.h>
#include <bagnold/system.h>
#include "integrate.h"

static bg_params base(int N)
{
    bg_params p;
    bg_params_init(&p);
    p.N = N;
    p.phi = 0.85;
    p.Q = 2.0;
    p.rate = 1e-2;
    p.seed = 11;
    return p;
}

static bg_params discrete(int N, int count, const double *size, const double *fraction)
{
    bg_params p = base(N);
    set_sizes(&p, count, size, fraction);
    return p;
}

static bg_params polydisperse(int N, bg_size_rule rule, double width)
{
    bg_params p = base(N);
    p.mixture.rule = rule;
    p.mixture.width = width;
    return p;
}

static int same(const double *a, const double *b, int n)
{
    return !memcmp(a, b, (size_t)n * sizeof *a);
}

/* The bidisperse mixture is ratio's system, bit for bit, also under dt = "accurate". */
static void check_bidisperse(void)
{
    for (int accurate = 0; accurate <= 1; accurate++) {
        bg_params r = base(128);
        r.dt_rule = accurate ? BG_DT_ACCURATE : BG_DT_PAPER;
        bg_params m = discrete(128, 2, (double[]){1.0, 1.4}, (double[]){0.5, 0.5});
        m.dt_rule = r.dt_rule;
        bg_system *a = make_system_from(&r), *b = make_system_from(&m);
        CHECK(a->box.L == b->box.L && a->dt == b->dt);
        CHECK(same(a->rad, b->rad, a->N) && same(a->x, b->x, a->N) && same(a->y, b->y, a->N));
        CHECK(bg_params_safe_dt(&r) == bg_params_safe_dt(&m));
        CHECK(bg_integrate(a, 400) == BG_OK && bg_integrate(b, 400) == BG_OK);
        CHECK(same(a->x, b->x, a->N) && same(a->vx, b->vx, a->N) && same(a->vy, b->vy, a->N));
        bg_system_destroy(a);
        bg_system_destroy(b);
    }
}

static double disk_phi(const bg_system *s)
{
    double area = 0.0;
    for (int i = 0; i < s->N; i++)
        area += BG_PI * s->rad[i] * s->rad[i];
    return area / (s->box.L * s->box.L);
}

/* phi from the disks: counts that the fractions round to, and drawn sizes. */
static void check_phi(void)
{
    bg_params ps[3] = {discrete(101, 3, (double[]){1.0, 1.2, 2.0}, (double[]){0.3, 0.3, 0.4}),
                       polydisperse(101, BG_SIZES_FLAT, 0.2),
                       polydisperse(101, BG_SIZES_LOGNORMAL, 0.3)};
    for (int k = 0; k < 3; k++) {
        bg_system *s = make_system_from(&ps[k]);
        CHECK_NEAR(disk_phi(s), ps[k].phi, 1e-14);
        CHECK_NEAR(bg_system_phi(s), ps[k].phi, 1e-14);
        double d_min, d_max;
        bg_mixture_range(&ps[k], &d_min, &d_max);
        for (int i = 0; i < s->N; i++)
            CHECK(2 * s->rad[i] >= d_min && 2 * s->rad[i] <= d_max);
        bg_system_destroy(s);
    }
    /* the three-size counts: boundaries at 30.3 and 60.6 of 101 */
    bg_system *s = make_system_from(&ps[0]);
    int n[3] = {0, 0, 0};
    for (int i = 0; i < s->N; i++)
        n[(s->rad[i] > 0.5) + (s->rad[i] > 0.6)]++;
    CHECK_EQ_INT(n[0], 30);
    CHECK_EQ_INT(n[1], 31);
    CHECK_EQ_INT(n[2], 40);
    bg_system_destroy(s);
}

/* The contact forces by the law, over every pair and its nearest image. */
static void brute_forces(const bg_system *s, double *fx, double *fy)
{
    const double rate = s->params.rate, L = s->box.L, kd = 1.0 / s->params.Q;
    memset(fx, 0, (size_t)s->N * sizeof *fx);
    memset(fy, 0, (size_t)s->N * sizeof *fy);
    for (int i = 0; i < s->N; i++)
        for (int j = i + 1; j < s->N; j++) {
            double dx = s->x[i] - s->x[j], dy = s->y[i] - s->y[j];
            const int up = bg_box_min_image(&s->box, &dx, &dy);  /* j's image moved up */
            const double r = sqrt(dx * dx + dy * dy), dij = s->rad[i] + s->rad[j];
            if (!(r < dij))
                continue;
            const double nx = dx / r, ny = dy / r;
            const double dvx = s->vx[i] - (s->vx[j] + up * rate * L), dvy = s->vy[i] - s->vy[j];
            const double f = (1.0 - r / dij) / dij - kd * (dvx * nx + dvy * ny);
            fx[i] += f * nx;
            fy[i] += f * ny;
            fx[j] -= f * nx;
            fy[j] -= f * ny;
        }
}

static void compare_forces(bg_system *s)
{
    const int N = s->N;
    double *fx = malloc(2 * (size_t)N * sizeof *fx), *fy = fx + N;
    brute_forces(s, fx, fy);
    memset(s->fx, 0, (size_t)N * sizeof *s->fx);
    memset(s->fy, 0, (size_t)N * sizeof *s->fy);
    bg_forces_compute(s, s->vx, s->vy, 0.0);
    int contacts = 0;
    for (int i = 0; i < N; i++) {
        CHECK_NEAR(s->fx[i], fx[i], 1e-12);
        CHECK_NEAR(s->fy[i], fy[i], 1e-12);
        contacts += fx[i] != 0.0;
    }
    CHECK(contacts > N / 2);  /* a dense packing: most disks touch */
    free(fx);
}

/* The neighbour list's forces against the brute sum, at 20% polydispersity. */
static void check_forces(void)
{
    const bg_size_rule rules[] = {BG_SIZES_FLAT, BG_SIZES_LOGNORMAL};
    for (int k = 0; k < 2; k++) {
        bg_params p = polydisperse(300, rules[k], 0.2);
        bg_system *s = make_system_from(&p);
        CHECK_EQ_INT(s->nb.classes, 0);  /* every disk its own size: per-pair d_ij */
        compare_forces(s);
        const int64_t rebuilds = s->nb.rebuilds;
        for (int chunk = 0; chunk < 6; chunk++) {  /* sheared, with rebuilds between */
            CHECK(bg_integrate(s, 250) == BG_OK);
            compare_forces(s);
        }
        CHECK(s->nb.rebuilds > rebuilds);
        bg_system_destroy(s);
    }
}

/* The smallest with the largest disk of a polydisperse packing, head on. */
static void check_extreme_pair(void)
{
    bg_params p = polydisperse(400, BG_SIZES_FLAT, 0.2);
    bg_system *s = make_system_from(&p);
    double d1 = INFINITY, d2 = 0.0;
    for (int i = 0; i < s->N; i++) {
        d1 = fmin(d1, 2 * s->rad[i]);
        d2 = fmax(d2, 2 * s->rad[i]);
    }
    bg_system_destroy(s);
    CHECK(d2 / d1 > 1.9);  /* 1 -+ sqrt(3) 0.2 = 0.65 .. 1.35 */
    const double m1 = 0.5 * BG_PI * d1 * d1, m2 = 0.5 * BG_PI * d2 * d2;
    const double m = m1 * m2 / (m1 + m2), dij = 0.5 * (d1 + d2);
    const double Qs[] = {1.0, 5.0, 50.0};
    for (int q = 0; q < 3; q++) {
        const double Q = Qs[q], w0 = 1.0 / (dij * sqrt(m)), g = 1.0 / (Q * m);
        const double tau = BG_PI / sqrt(w0 * w0 - 0.25 * g * g), e = exp(-0.5 * g * tau);
        bg_collision c;
        char msg[256];
        CHECK(bg_collide(d1, d2, Q, 1e-3, 2.0, &c, msg, sizeof msg) == BG_OK);
        CHECK_NEAR(c.e, e, 2e-3);
        CHECK_NEAR(c.duration, tau, 2e-3 * tau);
        fprintf(stderr, "extreme pair d = %.4f, %.4f, Q = %g: e %.7f (exact %.7f), "
                "duration %.7f (exact %.7f)\n", d1, d2, Q, c.e, e, c.duration, tau);
    }
}

/* The steps follow the smallest disks: the safe step is that of two disks
 * of d_min; the default the paper's times d_min^2; the accurate step takes
 * every pair type. */
static void check_steps(void)
{
    bg_params r = base(64), m = discrete(64, 2, (double[]){0.5, 1.0}, (double[]){0.5, 0.5});
    r.ratio = 1.0;  /* two disks of d = 1 against two of d = 0.5 */
    const double k = 1.0 / 0.25, mr = BG_PI / 4.0 * 0.25, gamma = (1.0 / m.Q) / mr;
    CHECK_NEAR(bg_params_safe_dt(&m), 0.5 / (0.5 * gamma + sqrt(0.25 * gamma * gamma + k / mr)),
               1e-15);
    CHECK(bg_params_safe_dt(&m) < bg_params_safe_dt(&r));
    CHECK_NEAR(bg_params_step(&m), 0.25 * bg_params_default_dt(m.Q), 1e-17);
    m.dt_rule = r.dt_rule = BG_DT_ACCURATE;
    CHECK(bg_params_accurate_dt(&m) > 0 && bg_params_accurate_dt(&m) < bg_params_accurate_dt(&r));
    bg_params big = discrete(64, 2, (double[]){2.0, 3.0}, (double[]){0.5, 0.5});
    CHECK(bg_params_step(&big) == bg_params_default_dt(big.Q));  /* never longer than the paper's */
}

/* A polydisperse state, taken and rebuilt, continues bit for bit; one
 * whose radius was changed is refused. */
static void check_state(void)
{
    bg_params p = polydisperse(200, BG_SIZES_LOGNORMAL, 0.2);
    bg_system *a = make_system_from(&p), *b = NULL;
    CHECK(bg_integrate(a, 300) == BG_OK);
    bg_state st;
    bg_system_get_state(a, &st);
    char msg[256];
    CHECK(bg_system_create_from_state(&st, &b, msg, sizeof msg) == BG_OK);
    CHECK(bg_integrate(a, 300) == BG_OK && bg_integrate(b, 300) == BG_OK);
    CHECK(same(a->x, b->x, a->N) && same(a->vx, b->vx, a->N) && same(a->rad, b->rad, a->N));
    bg_system_destroy(b);
    bg_system_get_state(a, &st);
    double *rad = malloc((size_t)a->N * sizeof *rad);
    memcpy(rad, a->rad, (size_t)a->N * sizeof *rad);
    rad[3] = 10.0;
    st.rad = rad;
    CHECK(bg_system_create_from_state(&st, &b, msg, sizeof msg) == BG_EINVAL);
    CHECK(strstr(msg, "outside the polydispersity") != NULL);
    free(rad);
    bg_system_destroy(a);
}

/* The text form reads back what it wrote; a text that is none is refused. */
static void check_text(void)
{
    bg_params ps[2] = {discrete(64, 3, (double[]){1.0, 1.0 / 3.0, 2.5}, (double[]){0.2, 0.3, 0.5}),
                       polydisperse(64, BG_SIZES_LOGNORMAL, 0.1)};
    char text[1024], msg[256];
    for (int k = 0; k < 2; k++) {
        bg_mixture back;
        bg_mixture_format(&ps[k].mixture, 17, text, sizeof text);
        CHECK(bg_mixture_parse(text, &back, msg, sizeof msg) == BG_OK);
        CHECK(!memcmp(&back, &ps[k].mixture, sizeof back));
    }
    CHECK(!strcmp(bg_mixture_format(&ps[1].mixture, 17, text, sizeof text), "lognormal:0.1"));
    bg_mixture m;
    CHECK(bg_mixture_parse("1:0.5;2", &m, msg, sizeof msg) == BG_EINVAL);
    CHECK(bg_mixture_parse("flat:x", &m, msg, sizeof msg) == BG_EINVAL);
    CHECK(bg_mixture_parse("", &m, msg, sizeof msg) == BG_OK && m.rule == BG_SIZES_RATIO);
}

/* N need not be even for a mixture; the distributions' names (the range
 * checks' messages are test_params.c's). */
static void check_names(void)
{
    bg_params odd = polydisperse(63, BG_SIZES_FLAT, 0.1);
    char msg[256];
    CHECK(bg_params_check(&odd, msg, sizeof msg) == BG_OK);
    CHECK(!strcmp(bg_size_rule_name(BG_SIZES_FLAT), "flat"));
    CHECK(bg_size_rule_from_name("lognormal") == BG_SIZES_LOGNORMAL);
    CHECK(bg_size_rule_from_name("sizes") < 0 && bg_size_rule_from_name("gauss") < 0);
}

int main(void)
{
    check_bidisperse();
    check_phi();
    check_forces();
    check_extreme_pair();
    check_steps();
    check_state();
    check_text();
    check_names();
    return CHECK_DONE();
}
