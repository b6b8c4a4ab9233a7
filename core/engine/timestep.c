/* timestep.c — the step rules: the paper's (bg_params_default_dt), the
 * safe step of the stiffest, most damped pair (bg_params_safe_dt), and the
 * accurate step: the largest Delta t at which a head-on collision of every
 * pair type meets a stated error target. (params.c's check calls these;
 * nothing here calls params.c: one way.)
 *
 * The target (dt = "accurate"): for each pair type (small-small, small-big,
 * big-big: reduced mass m_ij = m_i m_j / (m_i + m_j), m = (pi/2) d^2, and
 * contact diameter d_ij), the systematic error of a collision, its mean over
 * where the contact begins and ends within a step (a sheared packing's
 * contacts begin at every phase of the step), is
 *   |delta (1 - e)| <= 0.01 (1 - e)        and   |delta tau_dur| <= 0.005 tau_dur.
 * The step must also stay at or below the safe step (bg_params_safe_dt) and
 * the paper's dissipative bound 0.2 Q (below).
 *
 * The exact collision (alpha = 2, CD_n; tests/unit/test_collide.c): the
 * overlap x obeys x'' = -w0^2 x - g x' with w0^2 = k_e / (d_ij^2 m_ij) and
 * g = k_d / m_ij = 1 / (Q m_ij); with wd^2 = w0^2 - g^2/4 > 0 it rebounds
 * after tau = pi / wd with e = exp(-g tau / 2).
 *
 * The step's error has two parts.
 *
 * 1. Inside the contact (the bulk) the scheme (verlet.c: r += v h + a h^2/2,
 *    v* = v + a h, a' = F(r, v*)/m, v += (a + a') h/2) is a linear map of
 *    (x, v, a), with matrix M below. Its complex pair of eigenvalues
 *    r exp(+-i theta) is the simulated oscillation, exactly: per step the
 *    amplitude falls by r and the phase turns by theta, so the bulk's own
 *    restitution and duration are
 *      e_h = r^(pi / theta),   tau_h = pi h / theta.
 *    For small g this is the known error of velocity Verlet: the frequency
 *    w0 (1 + (w0 h)^2 / 24), and the predicted velocity v* damps faster,
 *    g (1 + (w0 h)^2 / 2), so delta(1 - e)/(1 - e) -> (11/24)(w0 h)^2 at
 *    large Q; the map gives it at every Q, also near critical damping,
 *    where tau is ill-conditioned (Q -> Q_d, tau diverges).
 *
 * 2. At the contact's edges the force switches on and off within a step
 *    (u: the fraction of the step spent in contact, uniform over [0, 1]).
 *    (a) The dashpot's force jumps there by k_d v: a step gives it half a
 *    step's impulse whatever u, an error g v h (u - 1/2), first order in h
 *    but of zero mean: it spreads single collisions, it does not bias their
 *    mean. At the next order it does: the exact impulse over the partial
 *    step is g v u h - g^2 v (u h)^2 / 2, a difference of at most (g h)^2 / 2
 *    of the speed, of mean (g h)^2 / 6 at the entry and (time run backwards
 *    turns g into -g, g^2 stays) the same at the exit, both making 1 - e
 *    too large; and the first-order errors of the two edges multiply.
 *    (b) The spring switches on with a kink: the scheme's velocity is off by
 *    (w0^2 v / 2) h^2 u (u - 1), at most (w0 h)^2 / 8 of the speed, and as
 *    much at the exit; its mean cancels at this order (the exit is the
 *    entry run backwards). It does not change tau (a linear oscillator's
 *    duration does not depend on the amplitude); locating the edges by
 *    linear interpolation (collide.c) costs at most g h^2 / 8 of time each.
 *    (c) A cross term of (a) and (b) (the predictor's third mode, excited at
 *    the entry) was not derived.
 *    What remains at the edges is thus not derived to the end, so the rule
 *    bounds each second-order term by its worst phase, at both edges (the
 *    exit at speed e v): the spring's 2 (w0 h)^2 / 8, the dashpot's
 *    2 (g h)^2 / 2, and the cross term by the product of the first-order
 *    worst cases, 2 (g h / 2)(w0 h / 2):
 *      |delta e|_edges <= e [(w0 h)^2 / 4 + (w0 h)(g h) / 2 + (g h)^2].
 * So the rule takes, for every pair that rebounds,
 *      |e_h - e| + |delta e|_edges  <=  0.01 (1 - e),
 *      |tau_h - tau| + g h^2 / 4    <=  0.005 tau,
 * and the largest h meeting both for all three pairs, found by bisection
 * and rounded down to 3 significant digits (so it reads back as the value
 * recorded). At large Q the spring's edge sets it: (w0 h)^2 / 4 ~ 0.01 (1 - e),
 * 1 - e ~ pi g / (2 w0), so h ~ Q^(-1/2) (0.0105 at Q = 500, 0.032 at
 * Q = 50); near Q = 1 the duration does, near Q = 2-5 the bulk and the
 * dashpot's edge. The edges are bounded by their worst phase, so for the
 * mean the rule is conservative where they set it: at Q >= 10 the mean of
 * a step twice as coarse still meets 1%, while the spring's edge at its
 * worst phase does not (tests/unit/test_timestep.c checks both).
 * The target is a two-body one: a packing's contacts are not isolated
 * head-on collisions (several at once, sliding, larger overlaps), so the
 * rule is validated on the sheared system itself (scripts/dt.lua, doc/DT.md).
 *
 * Where no pair rebounds (Q below every Q_d = d_ij / (2 sqrt(m_ij)), about
 * 0.56 to 0.59 at ratio 1.4), e = 0 and tau = infinity are met by any stable
 * step; the rule keeps the paper's 0.2 Q there, which bounds the dashpot's
 * relaxation per step (g h <= 0.2 / m_ij), so Q <= 0.5 runs are the paper's
 * to the bit. It is derived for the paper's model only: CD_n, alpha = 2,
 * inertial dynamics, no cohesion (whose pull switches on at the edges, a
 * first-order error this rule does not bound). A discrete mixture
 * (mixture.c) takes every pair type of its sizes, the same two-body
 * target (validated in a sheared packing
 * for the bidisperse one only).
 *
 * A continuous polydispersity (flat, lognormal) has a continuum of pair
 * types, d1 <= d2 in [d_min, d_max]: the rule takes CONTINUUM_SIZES sizes
 * evenly over the range, its ends included, and every pair of them. Away
 * from critical damping the worst pair is an end's (the two smallest
 * disks, and at Q below 1 the smallest with the largest), and 33 sizes give
 * the same step as 129 within 1e-3 (measured at widths 0.1 and 0.2 over
 * Q = 0.2 to 2.5). But a pair near its own critical damping (Q just above its Q_d)
 * rebounds after a duration that diverges, so the duration's target needs
 * a step that falls to zero there (the bidisperse rule's steps at Q = 0.57
 * to 0.62 are already 3 to 10 times the paper's smaller), and in a
 * continuum some pair is near its Q_d for every Q between the smallest and
 * the largest Q_d of the range (0.564 to 0.679 at a flat width 0.2; an
 * equal pair's is 1/sqrt(pi) whatever its size). There no grid bounds the
 * worst pair, and the rule is not derived: within CRITICAL_MARGIN of that
 * window bg_params_accurate_window says so, and the step is 0. */
#include <bagnold/params.h>

#include "contact.h"
#include "mixture.h"
#include "timestep.h"

#include <math.h>

double bg_params_default_dt(double Q)
{
    if (isinf(Q))
        return 0.0;
    return fmin(fmin(0.5 / Q, 0.1), 0.2 * Q);
}

/* d_min^2 of the smallest disk p's sizes can give (1 for the ratio rule). */
static double smallest_d2(const bg_params *p)
{
    double d_min, d_max;
    bg_mixture_range(p, &d_min, &d_max);
    return d_min * d_min;
}

double bg_timestep_safe(const bg_params *p, int massless)
{
    const double m_red = BG_PI / 4.0;  /* two small disks: the smallest reduced mass */
    double k = fmax(1.0, p->alpha - 1.0);  /* stiffness k_e/d^2 at d = 1, at most
                                            * (alpha - 1) times that up to full overlap */
    if (p->friction_mu > 0.0)  /* a sticking pair's tangential spring acts on m_red / 3 */
        k = fmax(k, 3.0 * p->friction_stiffness);
    if (p->friction_mu > 0.0 && p->friction_rolling > 0.0)  /* the rolling one on I_red / R^2 */
        k = fmax(k, 0.5 * p->friction_rolling_stiffness);
    /* the law's dashpot or drag, whichever it has (contact.h) */
    const bg_dissipation_type *law = &bg_dissipation_laws[p->law];
    const double kd = law->normal_damping(p->Q) + law->flow_damping(p->Q);
    /* a mixture's two smallest disks, of d_min: the mass ~ d^2, the
     * stiffness k_e/d^2 (d2 = 1 exactly for the ratio rule) */
    const double d2 = smallest_d2(p), m_small = m_red * d2, k_small = k / d2;
    if (massless)  /* the pair's overlap relaxes at rate 2k/k_d */
        return 0.5 / (2.0 * k_small / kd);
    /* the pair's damping rate: its dashpot on the reduced mass, or each
     * disk's drag (RD_0) on its own mass, pi/2 for a small disk (the
     * law's damped_mass, contact.h) */
    const double gamma = kd / (law->damped_mass * m_small);
    const double lambda = 0.5 * gamma + sqrt(0.25 * gamma * gamma + k_small / m_small);
    return 0.5 / lambda;
}

#define TARGET_E 0.01      /* |delta (1 - e)| / (1 - e) */
#define TARGET_TAU 0.005   /* |delta tau| / tau */

/* The bulk's e_h and tau_h of the scheme's map at w0, g, h (above); 0 on
 * success, -1 if the map does not oscillate (no rebound inside). */
static int bulk(double w0, double g, double h, double *e_h, double *tau_h)
{
    const double w2 = w0 * w0;
    /* rows: x, v, a after one step, in terms of x, v, a before it */
    const double M[3][3] = {
        {1.0, h, 0.5 * h * h},
        {-0.5 * w2 * h, 1.0 - 0.5 * h * (w2 * h + g), 0.5 * h * (1.0 - 0.5 * w2 * h * h - g * h)},
        {-w2, -(w2 * h + g), -(0.5 * w2 * h * h + g * h)},
    };
    const double tr = M[0][0] + M[1][1] + M[2][2];
    const double c2 = M[0][0] * M[1][1] - M[0][1] * M[1][0] + M[0][0] * M[2][2]
                      - M[0][2] * M[2][0] + M[1][1] * M[2][2] - M[1][2] * M[2][1];
    const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1])
                       - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0])
                       + M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    /* l^3 - tr l^2 + c2 l - det: its real root near 0 (the predictor's
     * spurious mode, exactly 0 at g = 0) by Newton, then the quadratic left */
    double l0 = 0.0;
    for (int k = 0; k < 100; k++) {
        const double f = ((l0 - tr) * l0 + c2) * l0 - det;
        const double df = (3.0 * l0 - 2.0 * tr) * l0 + c2;
        if (df == 0.0)
            break;
        const double step = f / df;
        l0 -= step;
        if (fabs(step) <= 1e-16)
            break;
    }
    const double p = l0 - tr, q = c2 + l0 * p;  /* l^2 + p l + q */
    const double disc = q - 0.25 * p * p;
    if (!(disc > 0.0))
        return -1;
    const double re = -0.5 * p, im = sqrt(disc);
    const double r = sqrt(re * re + im * im), theta = atan2(im, re);
    *e_h = exp(BG_PI * log(r) / theta);
    *tau_h = BG_PI * h / theta;
    return 0;
}

/* The collision of diameters d1, d2 as an oscillator: w0 and g (above). */
static void pair_oscillator(double d1, double d2, double Q, double *w0, double *g)
{
    const double m1 = 0.5 * BG_PI * d1 * d1, m2 = 0.5 * BG_PI * d2 * d2;
    const double m = m1 * m2 / (m1 + m2), dij = 0.5 * (d1 + d2);
    *w0 = 1.0 / (dij * sqrt(m));
    *g = 1.0 / (Q * m);
}

/* Whether step h meets the target for the pair of diameters d1, d2. */
static int pair_meets(double d1, double d2, double Q, double h)
{
    double w0, g;
    pair_oscillator(d1, d2, Q, &w0, &g);
    const double wd2 = w0 * w0 - 0.25 * g * g;
    if (!(wd2 > 0.0))
        return 1;  /* no rebound: e = 0, tau infinite, met by any stable step */
    const double tau = BG_PI / sqrt(wd2), e = exp(-0.5 * g * tau);
    double e_h, tau_h;
    if (bulk(w0, g, h, &e_h, &tau_h) != 0)
        return 0;
    const double wh = w0 * h, gh = g * h;
    const double de = fabs(e_h - e) + e * (wh * wh / 4.0 + wh * gh / 2.0 + gh * gh);
    const double dtau = fabs(tau_h - tau) + g * h * h / 4.0;
    return de <= TARGET_E * (1.0 - e) && dtau <= TARGET_TAU * tau;
}

#define CONTINUUM_SIZES 33
#define CRITICAL_MARGIN 0.05  /* relative, on either side of the window of Q_d */

static int continuum(const bg_params *p)
{
    return p->mixture.rule == BG_SIZES_FLAT || p->mixture.rule == BG_SIZES_LOGNORMAL;
}

/* The CONTINUUM_SIZES sizes evenly over the polydispersity's range, its
 * ends exactly. */
static void continuum_sizes(const bg_params *p, double d[CONTINUUM_SIZES])
{
    double lo, hi;
    bg_mixture_range(p, &lo, &hi);
    for (int k = 0; k < CONTINUUM_SIZES; k++)
        d[k] = k == CONTINUUM_SIZES - 1 ? hi : lo + (hi - lo) * k / (CONTINUUM_SIZES - 1.0);
}

/* Q_d = d_ij / (2 sqrt(m_ij)) of a pair: below it the pair does not
 * rebound. Critical damping is g = 2 w0 (pair_oscillator's), and g ~ 1/Q. */
static double critical_Q(double d1, double d2)
{
    double w0, g;
    pair_oscillator(d1, d2, 1.0, &w0, &g);
    return g / (2.0 * w0);
}

int bg_params_accurate_window(const bg_params *p, double *lo, double *hi)
{
    *lo = INFINITY;
    *hi = 0.0;
    if (!continuum(p))
        return 0;
    /* Q_d depends on the sizes' ratio alone, least for an equal pair
     * (1/sqrt(pi)) and growing with the ratio: the range's ends bound it */
    double d_min, d_max;
    bg_mixture_range(p, &d_min, &d_max);
    *lo = critical_Q(d_min, d_min);
    *hi = critical_Q(d_min, d_max);
    *lo *= 1.0 - CRITICAL_MARGIN;
    *hi *= 1.0 + CRITICAL_MARGIN;
    return p->Q >= *lo && p->Q <= *hi;
}

static int meets(const bg_params *p, double h)
{
    const bg_mixture *m = &p->mixture;
    if (continuum(p)) {  /* the grid of sizes over the range, every pair of them */
        double d[CONTINUUM_SIZES];
        continuum_sizes(p, d);
        for (int a = 0; a < CONTINUUM_SIZES; a++)
            for (int b = a; b < CONTINUUM_SIZES; b++)
                if (!pair_meets(d[a], d[b], p->Q, h))
                    return 0;
        return 1;
    }
    if (m->rule == BG_SIZES_DISCRETE) {  /* every pair type of the mixture's sizes */
        for (int a = 0; a < m->count; a++)
            for (int b = a; b < m->count; b++)
                if (!pair_meets(m->size[a], m->size[b], p->Q, h))
                    return 0;
        return 1;
    }
    return pair_meets(1.0, 1.0, p->Q, h) && pair_meets(1.0, p->ratio, p->Q, h)
           && pair_meets(p->ratio, p->ratio, p->Q, h);
}

/* Rounded down to 3 significant digits. */
static double round_down(double h)
{
    const double scale = pow(10.0, floor(log10(h)) - 2.0);
    return floor(h / scale) * scale;
}

double bg_timestep_accurate(const bg_params *p)
{
    if (!(p->Q > 0.0) || isinf(p->Q) || !bg_dissipation_laws[p->law].accurate_dt
        || p->alpha != 2.0 || p->cohesion > 0.0)
        return 0.0;
    double q_lo, q_hi;
    if (bg_params_accurate_window(p, &q_lo, &q_hi))
        return 0.0;
    const double cap = fmin(0.2 * p->Q, bg_timestep_safe(p, 0));
    if (meets(p, cap))
        return cap;
    double lo = cap * 1e-6, hi = cap;  /* meets(lo): the errors vanish as h^2 */
    for (int k = 0; k < 60; k++) {
        const double mid = sqrt(lo * hi);
        if (meets(p, mid))
            lo = mid;
        else
            hi = mid;
    }
    return round_down(lo);
}
