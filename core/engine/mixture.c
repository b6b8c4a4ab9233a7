/* mixture.c — the disks' diameters from a size spec (params.h, bg_mixture).
 *
 * Rules (diameters in units of d_s = 1; masses stay m = (pi/2) d^2):
 *   ratio      the paper's: slots [0, N/2) d = 1, [N/2, N) d = ratio.
 *   discrete   sizes d_k in number fractions f_k (sum f_k = 1): species k
 *              takes the slots [b_(k-1), b_k), b_k = floor(N F_k + 1/2) with
 *              F_k = f_1 + ... + f_k and b_K = N, so the counts n_k sum to
 *              N and sizes {1, r}, fractions {1/2, 1/2} is the ratio rule's
 *              disks exactly.
 *   flat       d uniform in [1 - sqrt(3) w, 1 + sqrt(3) w]: mean 1, std w.
 *   lognormal  ln d ~ Normal(mu, s^2), s^2 = ln(1 + w^2), mu = -s^2/2 (mean 1,
 *              std w), cut at |ln d - mu| <= 3 s (redrawn beyond, Box–Muller),
 *              so that the smallest and largest disk are known beforehand.
 * Polydisperse diameters are drawn from the system's seeded generator
 * before the positions, so a seed gives the same disks.
 *
 * The box side follows from the disks themselves, L^2 = sum_i pi d_i^2 /
 * (4 phi), summed as  L = sqrt(pi N S / (8 phi)),  S = sum_runs (2 n / N) d^2
 * over runs of n consecutive slots of equal d: for the ratio rule
 * S = 1 + ratio^2 in the same operations as bg_params_box_side, so the
 * paper's box is the same to the bit.
 *
 * The step: the paper's heuristic is for contacts of d = 1. A contact of
 * diameter d between masses ~ d^2 has w0^2 = k_e / (d^2 m) ~ d^-4 and a
 * damping rate k_d / m ~ d^-2, so a mixture's default step is the paper's
 * times min(1, d_min^2), d_min the smallest diameter the rule can give. */
#include <bagnold/params.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "mixture.h"

#define MAX_SPREAD 10.0      /* d_max / d_min, as the ratio's bound */
#define LOGNORMAL_CUT 3.0    /* in standard deviations of ln d */
#define FRACTION_SUM_TOL 1e-9

static const char *const rule_names[BG_SIZE_RULE_COUNT] = {
    [BG_SIZES_RATIO] = "ratio", [BG_SIZES_DISCRETE] = "sizes",
    [BG_SIZES_FLAT] = "flat", [BG_SIZES_LOGNORMAL] = "lognormal"};

const char *bg_size_rule_name(bg_size_rule rule)
{
    return (unsigned)rule < BG_SIZE_RULE_COUNT ? rule_names[rule] : "?";
}

int bg_size_rule_from_name(const char *name)
{
    for (int k = BG_SIZES_FLAT; k < BG_SIZE_RULE_COUNT; k++)  /* the distributions only */
        if (!strcmp(rule_names[k], name))
            return k;
    return -1;
}

/* The lognormal's s and mu for mean 1 and std w (above). */
static void lognormal_of(double w, double *s, double *mu)
{
    *s = sqrt(log1p(w * w));
    *mu = -0.5 * *s * *s;
}

void bg_mixture_range(const bg_params *p, double *d_min, double *d_max)
{
    const bg_mixture *m = &p->mixture;
    double s, mu;
    switch (m->rule) {
    case BG_SIZES_DISCRETE:
        *d_min = INFINITY;
        *d_max = 0.0;
        for (int k = 0; k < m->count; k++) {
            *d_min = fmin(*d_min, m->size[k]);
            *d_max = fmax(*d_max, m->size[k]);
        }
        return;
    case BG_SIZES_FLAT:
        *d_min = 1.0 - sqrt(3.0) * m->width;
        *d_max = 1.0 + sqrt(3.0) * m->width;
        return;
    case BG_SIZES_LOGNORMAL:
        lognormal_of(m->width, &s, &mu);
        *d_min = exp(mu - LOGNORMAL_CUT * s);
        *d_max = exp(mu + LOGNORMAL_CUT * s);
        return;
    default:
        *d_min = 1.0;
        *d_max = p->ratio;
    }
}

/* The first slot of species k + 1 of a discrete mixture of N disks. */
static int species_end(const bg_mixture *m, int k, int N)
{
    if (k == m->count - 1)
        return N;
    double F = 0.0;
    for (int j = 0; j <= k; j++)
        F += m->fraction[j];
    return (int)floor(N * F + 0.5);
}

#define FAIL(...) do { snprintf(msg, len, __VA_ARGS__); return BG_EINVAL; } while (0)

static bg_status check_discrete(const bg_mixture *m, int N, char *msg, size_t len)
{
    if (m->count < 1 || m->count > BG_MIXTURE_SIZES)
        FAIL("sizes: %d sizes given: a mixture has 1 to %d", m->count, BG_MIXTURE_SIZES);
    double sum = 0.0;
    for (int k = 0; k < m->count; k++) {
        /* in units of the small disk's diameter of the paper: a box and a
         * step from 1e300 overflow (L = inf), and the run blew up at once */
        if (!(m->size[k] >= 1e-6 && m->size[k] <= 1e6))
            FAIL("sizes[%d] = %g: a diameter must be in [1e-6, 1e6] (d_s, the unit of length)",
                 k + 1, m->size[k]);
        if (!(m->fraction[k] > 0.0 && m->fraction[k] <= 1.0))
            FAIL("fractions[%d] = %g: a number fraction must be in (0, 1]", k + 1,
                 m->fraction[k]);
        for (int j = 0; j < k; j++)
            if (m->size[j] == m->size[k])
                FAIL("sizes[%d] = sizes[%d] = %g: each size once", j + 1, k + 1, m->size[k]);
        sum += m->fraction[k];
    }
    if (!(fabs(sum - 1.0) <= FRACTION_SUM_TOL))
        FAIL("fractions sum to %.17g: they must sum to 1", sum);
    for (int k = 0, start = 0; k < m->count; k++) {
        const int end = species_end(m, k, N);
        if (end <= start)
            FAIL("fractions[%d] = %g of N = %d disks is no disk of size %g: more disks, or "
                 "a larger fraction", k + 1, m->fraction[k], N, m->size[k]);
        start = end;
    }
    return BG_OK;
}

bg_status bg_mixture_check(const bg_params *p, char *msg, size_t len)
{
    const bg_mixture *m = &p->mixture;
    const double wide = 0.5;  /* flat: d_min = 0.13; lognormal: d_max / d_min = 15 */
    switch (m->rule) {
    case BG_SIZES_RATIO:
        return BG_OK;
    case BG_SIZES_DISCRETE: {
        bg_status st = check_discrete(m, p->N, msg, len);
        if (st != BG_OK)
            return st;
        double d_min, d_max;
        bg_mixture_range(p, &d_min, &d_max);
        if (!(d_max <= MAX_SPREAD * d_min))
            FAIL("sizes from %g to %g: the largest may be at most %g times the smallest",
                 d_min, d_max, MAX_SPREAD);
        return BG_OK;
    }
    case BG_SIZES_FLAT:
    case BG_SIZES_LOGNORMAL:
        if (!(m->width > 0.0 && m->width <= wide))
            FAIL("polydispersity width = %.9g: must be in (0, %g] (std(d) / mean(d))",
                 m->width, wide);
        return BG_OK;
    default:
        FAIL("polydispersity dist %d: unknown (flat, lognormal)", (int)m->rule);
    }
}

#undef FAIL

/* A lognormal diameter (above), from two uniforms a draw. */
static double lognormal_draw(double w, bg_rng *rng)
{
    double s, mu, z;
    lognormal_of(w, &s, &mu);
    do {
        const double u = bg_rng_uniform(rng), v = bg_rng_uniform(rng);
        z = sqrt(-2.0 * log1p(-u)) * cos(2.0 * BG_PI * v);
    } while (!(fabs(z) <= LOGNORMAL_CUT));
    return exp(mu + s * z);
}

void bg_mixture_diameters(const bg_params *p, bg_rng *rng, double *d)
{
    const bg_mixture *m = &p->mixture;
    const int N = p->N;
    switch (m->rule) {
    case BG_SIZES_DISCRETE:
        for (int k = 0, i = 0; k < m->count; k++)
            for (const int end = species_end(m, k, N); i < end; i++)
                d[i] = m->size[k];
        return;
    case BG_SIZES_FLAT:
        for (int i = 0; i < N; i++)
            d[i] = 1.0 + sqrt(3.0) * m->width * (2.0 * bg_rng_uniform(rng) - 1.0);
        return;
    case BG_SIZES_LOGNORMAL:
        for (int i = 0; i < N; i++)
            d[i] = lognormal_draw(m->width, rng);
        return;
    default:
        for (int i = 0; i < N; i++)
            d[i] = i < N / 2 ? 1.0 : p->ratio;
    }
}

double bg_mixture_box_side(int N, const double *d, double phi)
{
    double S = 0.0;
    for (int i = 0; i < N;) {
        int n = 1;
        while (i + n < N && d[i + n] == d[i])
            n++;
        S += (2.0 * n / N) * (d[i] * d[i]);
        i += n;
    }
    return sqrt(BG_PI * N * S / (8.0 * phi));
}

double bg_mixture_step_scale(const bg_params *p)
{
    if (p->mixture.rule == BG_SIZES_RATIO)
        return 1.0;
    double d_min, d_max;
    bg_mixture_range(p, &d_min, &d_max);
    return fmin(1.0, d_min * d_min);
}

int bg_mixture_radii_fit(const bg_params *p, const double *rad, char *msg, size_t len)
{
    const bg_mixture *m = &p->mixture;
    double d_min, d_max;
    bg_mixture_range(p, &d_min, &d_max);
    int count[BG_MIXTURE_SIZES] = {0};
    for (int i = 0; i < p->N; i++) {
        const double d = 2.0 * rad[i];
        if (m->rule != BG_SIZES_DISCRETE) {
            if (!(d >= d_min * (1 - 1e-12) && d <= d_max * (1 + 1e-12))) {
                snprintf(msg, len, "disk in slot %d: diameter %.17g lies outside the "
                         "polydispersity's [%.17g, %.17g]", i, d, d_min, d_max);
                return 0;
            }
            continue;
        }
        int k = 0;
        while (k < m->count && 0.5 * m->size[k] != rad[i])
            k++;
        if (k == m->count) {
            snprintf(msg, len, "disk in slot %d: diameter %.17g is none of the mixture's sizes",
                     i, d);
            return 0;
        }
        count[k]++;
    }
    for (int k = 0, start = 0; m->rule == BG_SIZES_DISCRETE && k < m->count; k++) {
        const int end = species_end(m, k, p->N);
        if (count[k] != end - start) {
            snprintf(msg, len, "%d disks have size %g: the mixture's fractions make %d",
                     count[k], m->size[k], end - start);
            return 0;
        }
        start = end;
    }
    return 1;
}

/* x with `digits` significant digits, or at 17 the fewest from 15 that
 * read back exactly ("1.4", not "1.3999999999999999"), after prefix. */
static size_t put_number(char *buf, size_t len, const char *prefix, double x, int digits)
{
    char text[40];
    for (int p = digits < 17 ? digits : 15; p <= digits; p++) {
        snprintf(text, sizeof text, "%.*g", p, x);
        if (p == digits || strtod(text, NULL) == x)
            break;
    }
    return (size_t)snprintf(buf, len, "%s%s", prefix, text);
}

const char *bg_mixture_format(const bg_mixture *m, int digits, char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    if (m->rule == BG_SIZES_DISCRETE) {
        for (int k = 0; k < m->count && n < len; k++) {
            n += put_number(buf + n, len - n, k ? "," : "", m->size[k], digits);
            if (n < len)
                n += put_number(buf + n, len - n, ":", m->fraction[k], digits);
        }
    } else if (m->rule != BG_SIZES_RATIO) {
        n = (size_t)snprintf(buf, len, "%s", bg_size_rule_name(m->rule));
        if (n < len)
            put_number(buf + n, len - n, ":", m->width, digits);
    }
    return buf;
}

/* A number at *text, past it; 0 if there is none. */
static int read_number(const char **text, double *x)
{
    char *end;
    *x = strtod(*text, &end);
    if (end == *text)
        return 0;
    *text = end;
    return 1;
}

bg_status bg_mixture_parse(const char *text, bg_mixture *m, char *msg, size_t len)
{
    memset(m, 0, sizeof *m);
    m->rule = BG_SIZES_RATIO;
    if (!*text)
        return BG_OK;
    const char *colon = strchr(text, ':');
    char name[16];
    const size_t head = colon ? (size_t)(colon - text) : 0;
    if (colon && head < sizeof name) {
        memcpy(name, text, head);
        name[head] = '\0';
        const int rule = bg_size_rule_from_name(name);
        const char *at = colon + 1;
        if (rule >= 0) {
            m->rule = (bg_size_rule)rule;
            if (read_number(&at, &m->width) && !*at)
                return BG_OK;
            snprintf(msg, len, "mixture '%s': the width after '%s:' is no number", text, name);
            return BG_EINVAL;
        }
    }
    m->rule = BG_SIZES_DISCRETE;
    for (const char *at = text; *at; m->count++) {
        if (m->count == BG_MIXTURE_SIZES
            || !read_number(&at, &m->size[m->count]) || *at++ != ':'
            || !read_number(&at, &m->fraction[m->count]) || (*at && *at++ != ',')) {
            snprintf(msg, len, "mixture '%s' is not 'size:fraction,...' (at most %d) nor "
                     "'flat:w' or 'lognormal:w'", text, BG_MIXTURE_SIZES);
            return BG_EINVAL;
        }
    }
    return BG_OK;
}
