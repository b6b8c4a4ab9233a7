/* params.c — defaults, range checks and derived quantities of bg_params. */
#include <bagnold/params.h>
#include <bagnold/parameters.h>

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include "contact.h"
#include "mixture.h"
#include "steppers.h"

void bg_params_init(bg_params *p)
{
    memset(p, 0, sizeof *p);  /* the mixture's ratio rule, the paper's step rule */
    for (int k = 0; k < bg_nparameters; k++)
        bg_parameter_set(p, k, bg_parameters[k].fallback);
}

/* The names in a table's rows, "a, b, c", appended to buf (of size len,
 * holding n characters): the field at offset `field` of rows of `size`. */
static size_t list_names(char *buf, size_t len, size_t n, const void *rows, size_t size,
                         int count, size_t field)
{
    for (int k = 0; k < count && n < len; k++) {
        const char *name = *(const char *const *)((const char *)rows + k * size + field);
        n += (size_t)snprintf(buf + n, len - n, "%s%s", k ? ", " : "", name);
    }
    return n;
}

const char *bg_law_name(bg_law law) { return bg_dissipation_laws[law].name; }

int bg_law_from_name(const char *name)
{
    for (int k = 0; k < BG_LAW_COUNT; k++)
        if (!strcmp(bg_dissipation_laws[k].name, name)
            || !strcmp(bg_dissipation_laws[k].alias, name))
            return k;
    return -1;
}

const char *bg_law_names(char *buf, size_t len)
{
    const size_t rows = sizeof bg_dissipation_laws[0];
    buf[0] = '\0';
    size_t n = list_names(buf, len, 0, bg_dissipation_laws, rows, BG_LAW_COUNT,
                          offsetof(bg_dissipation_type, alias));
    if (n < len)
        n += (size_t)snprintf(buf + n, len - n, " (or ");
    n = list_names(buf, len, n, bg_dissipation_laws, rows, BG_LAW_COUNT,
                   offsetof(bg_dissipation_type, name));
    if (n < len)
        snprintf(buf + n, len - n, ")");
    return buf;
}

/* The laws with a drag against the flow, which a massless dynamics needs:
 * "RD0" (or "A or B"), into buf. */
static const char *drag_laws(char *buf, size_t len)
{
    size_t n = 0;
    buf[0] = '\0';
    for (int k = 0; k < BG_LAW_COUNT && n < len; k++)
        if (bg_dissipation_laws[k].drag)
            n += (size_t)snprintf(buf + n, len - n, "%s%s", n ? " or " : "",
                                  bg_dissipation_laws[k].alias);
    return buf;
}

const char *bg_dynamics_name(bg_dynamics d) { return bg_dynamics_types[d].name; }

int bg_dynamics_from_name(const char *name)
{
    for (int k = 0; k < BG_DYNAMICS_COUNT; k++)
        if (!strcmp(bg_dynamics_types[k].name, name))
            return k;
    return -1;
}

const char *bg_dynamics_names(char *buf, size_t len)
{
    buf[0] = '\0';
    list_names(buf, len, 0, bg_dynamics_types, sizeof bg_dynamics_types[0], BG_DYNAMICS_COUNT,
               offsetof(bg_dynamics_type, name));
    return buf;
}

double bg_params_step(const bg_params *p)
{
    if (p->dt > 0.0)
        return p->dt;
    return bg_dynamics_types[p->dynamics].default_dt(p);
}

static const char *const dt_rule_names[] = {"paper", "accurate", NULL};

const char *bg_params_dt_rule_name(const bg_params *p)
{
    return p->dt > 0.0 ? "given" : dt_rule_names[p->dt_rule];
}

int bg_dt_rule_from_name(const char *name)
{
    for (int k = 0; dt_rule_names[k]; k++)
        if (!strcmp(dt_rule_names[k], name))
            return k;
    return -1;
}

double bg_params_box_side(int N, double ratio, double phi)
{
    return sqrt(BG_PI * N * (1.0 + ratio * ratio) / (8.0 * phi));
}

double bg_params_pressure_time(const bg_params *p)
{
    return p->pressure_time > 0.0 ? p->pressure_time : 10.0 / p->rate;
}

#define FAIL(...) do { snprintf(msg, len, __VA_ARGS__); return BG_EINVAL; } while (0)

bg_status bg_params_check(const bg_params *p, char *msg, size_t len)
{
    const int mixed = p->mixture.rule != BG_SIZES_RATIO;  /* N need not be even then */
    if (p->N < 2 || (!mixed && p->N % 2 != 0) || p->N > (1 << 28))
        FAIL("N = %d: must be %sbetween 2 and 2^28", p->N, mixed ? "" : "even, ");
    for (int k = 0; k < bg_nparameters; k++)  /* each in its range (parameters.c) */
        if (bg_parameter_check(p, k, msg, len) != BG_OK)
            return BG_EINVAL;
    /* and what relates them */
    if (mixed && bg_mixture_check(p, msg, len) != BG_OK)
        return BG_EINVAL;
    if (p->dt == 0.0 && isinf(p->Q))
        FAIL("Q = inf has no default time step: give dt explicitly (e.g. dt = 0.02)");
    if (!((unsigned)p->dt_rule <= BG_DT_ACCURATE))
        FAIL("dt rule %d: unknown (paper, accurate)", (int)p->dt_rule);
    char names[128];
    if (bg_dynamics_types[p->dynamics].massless
        && (!bg_dissipation_laws[p->law].drag || isinf(p->Q)))
        FAIL("%s dynamics is the massless limit of %s: it needs dissipation = %s and a "
             "finite Q (k_d = 1/Q)", bg_dynamics_name(p->dynamics),
             drag_laws(names, sizeof names), names);
    double q_lo, q_hi;
    if (p->dt_rule == BG_DT_ACCURATE && p->dt == 0.0
        && bg_params_accurate_window(p, &q_lo, &q_hi))
        FAIL("dt = \"accurate\": at Q = %g some pairs of this %s polydispersity are near "
             "critical damping (Q from %.3g to %.3g), where a collision's duration diverges "
             "and no step meets the target: give dt as a number",
             p->Q, bg_size_rule_name(p->mixture.rule), q_lo, q_hi);
    if (p->dt_rule == BG_DT_ACCURATE && p->dt == 0.0 && !(bg_params_accurate_dt(p) > 0.0))
        FAIL("dt = \"accurate\" is derived for the paper's model only (CD_n, alpha = 2, "
             "inertial, finite Q): give dt as a number");
    if (p->pressure > 0.0 && p->rate == 0.0 && p->pressure_time == 0.0)
        FAIL("pressure = %g at rate 0: give pressure_time (the default, 10/rate, needs a "
             "rate)", p->pressure);
    if (p->friction_mu > 0.0 && bg_dynamics_types[p->dynamics].massless)
        FAIL("friction needs inertial dynamics: %s disks have no rotational inertia",
             bg_dynamics_name(p->dynamics));
    if (p->friction_mu > 0.0 && bg_dissipation_laws[p->law].drag)
        FAIL("friction with %s is not implemented: its drag against the flow has no "
             "rotational part yet (use CD_n or CD_t)", bg_law_name(p->law));
    /* the edges where a number goes silently wrong: B = stress / rate^2
     * overflows, and a step derived from a tiny Q underflows to 0 */
    if (p->rate > 0.0 && p->rate < BG_MIN_RATE)
        FAIL("rate = %g: below %g the Bagnold coefficients (stress / rate^2) overflow",
             p->rate, BG_MIN_RATE);
    if (!(bg_params_step(p) > 0.0))
        FAIL("Q = %g: the time step derived from it underflows to 0", p->Q);
    if (p->friction_mu > 0.0 && p->dt == 0.0 && bg_params_step(p) > bg_params_safe_dt(p))
        FAIL("friction.kt = %g: the tangential springs are too stiff for the default step "
             "%g (safe: %.3g): give dt", p->friction_kt, bg_params_step(p),
             bg_params_safe_dt(p));
    return BG_OK;
}
