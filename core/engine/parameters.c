/* parameters.c — the table of bg_params' parameters (parameters.h), and
 * what every row shares: its default, its range check and its value as
 * recorded. */
#include <bagnold/parameters.h>

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* the enums' names, as the rows call them */
static const char *law_name(int v) { return bg_law_name((bg_law)v); }
static const char *dynamics_name(int v) { return bg_dynamics_name((bg_dynamics)v); }

/* when a parameter is in effect */
static int has_pressure(const bg_params *p) { return p->pressure > 0.0; }
static int has_friction(const bg_params *p) { return p->friction_mu > 0.0; }
static int ratio_rule(const bg_params *p) { return p->mixture.rule == BG_SIZES_RATIO; }

#define AT(field) offsetof(bg_params, field)
#define OPEN_LO BG_PARAM_LO_OPEN
#define OPEN_HI BG_PARAM_HI_OPEN
#define OPEN (BG_PARAM_LO_OPEN | BG_PARAM_HI_OPEN)
#define BIG 9007199254740992.0  /* 2^53 */
#define UNNAMED NULL, NULL, NULL  /* a row not NAMED has no names */

/* A new parameter is a row: its name, option, kind, field, default, range,
 * flags, what 0 means, when in effect, as recorded, unit and meaning. */
const bg_parameter bg_parameters[] = {
    {"N", "N", BG_PARAM_COUNT, AT(N), 0, 2, 1 << 28,
     BG_PARAM_REQUIRED | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the number of disks", UNNAMED},
    {"phi", "phi", BG_PARAM_REAL, AT(phi), 0, 0, 1,
     OPEN_LO | BG_PARAM_REQUIRED | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the packing fraction", UNNAMED},
    {"Q", "Q", BG_PARAM_REAL, AT(Q), 1, 0, INFINITY,  /* inf: elastic collisions */
     OPEN_LO | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the collision elasticity tau_d / tau_e", UNNAMED},
    {"rate", "rate", BG_PARAM_REAL, AT(rate), 0, 0, INFINITY,
     OPEN_HI | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "tau_e-1",
     "the strain rate", UNNAMED},
    {"seed", "seed", BG_PARAM_SEED, AT(seed), 1, 0, BIG, BG_PARAM_POINT, NULL, NULL, NULL, "1",
     "the seed of the random start", UNNAMED},
    {"pressure", "pressure", BG_PARAM_REAL, AT(pressure), 0, 0, INFINITY,
     OPEN | BG_PARAM_POINT, "constant volume", has_pressure, NULL, "m_0 tau_e-2",
     "the imposed pressure", UNNAMED},
    {"ratio", "ratio", BG_PARAM_REAL, AT(ratio), 1.4, 1, 10,
     BG_PARAM_MODEL | BG_PARAM_FORMAT_1, NULL, ratio_rule, NULL, "1",
     "the diameter ratio d_b / d_s", UNNAMED},
    {"alpha", "alpha", BG_PARAM_REAL, AT(alpha), 2, 1, 10,
     OPEN_LO | BG_PARAM_MODEL | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the elastic exponent", UNNAMED},
    {"dt", "dt", BG_PARAM_REAL, AT(dt), 0, 0, INFINITY,
     OPEN | BG_PARAM_MODEL | BG_PARAM_FORMAT_1, "the step derived from Q", NULL, bg_params_step,
     "tau_e", "the time step", UNNAMED},
    {"skin", "skin", BG_PARAM_REAL, AT(skin), 0.3, 0, 5,
     OPEN_LO | BG_PARAM_MODEL | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "d_s",
     "the neighbour-list skin", UNNAMED},
    {"dissipation", "dissipation", BG_PARAM_NAMED, AT(law), BG_CDN, 0, BG_LAW_COUNT - 1,
     BG_PARAM_MODEL, NULL, NULL, NULL, "", "the dissipation law", law_name, bg_law_from_name,
     bg_law_names},
    {"dynamics", "dynamics", BG_PARAM_NAMED, AT(dynamics), BG_INERTIAL, 0,
     BG_DYNAMICS_COUNT - 1, BG_PARAM_MODEL, NULL, NULL, NULL, "", "the equations of motion",
     dynamics_name, bg_dynamics_from_name, bg_dynamics_names},
    {"pressure_time", "pressure_time", BG_PARAM_REAL, AT(pressure_time), 0, 0, INFINITY,
     OPEN | BG_PARAM_MODEL, "ten strain units, 10 / rate", has_pressure,
     bg_params_pressure_time, "tau_e", "the barostat's relaxation time", UNNAMED},
    {"friction_mu", "friction.mu", BG_PARAM_REAL, AT(friction_mu), 0, 0, 100,
     BG_PARAM_REQUIRED | BG_PARAM_MODEL, NULL, has_friction, NULL, "1",  /* in its table */
     "the Coulomb coefficient", UNNAMED},
    {"friction_kt", "friction.kt", BG_PARAM_REAL, AT(friction_kt), BG_FRICTION_KT, 0, 100,
     OPEN_LO | BG_PARAM_MODEL, NULL, has_friction, NULL, "1",
     "the tangential stiffness over the normal one", UNNAMED},
};
const int bg_nparameters = (int)(sizeof bg_parameters / sizeof *bg_parameters);

_Static_assert(sizeof(bg_law) == sizeof(int) && sizeof(bg_dynamics) == sizeof(int),
               "the NAMED rows read their enums as ints");

int bg_parameter_find(const char *name)
{
    for (int k = 0; k < bg_nparameters; k++)
        if (!strcmp(bg_parameters[k].name, name) || !strcmp(bg_parameters[k].option, name))
            return k;
    return -1;
}

double bg_parameter_get(const bg_params *p, int k)
{
    const char *at = (const char *)p + bg_parameters[k].offset;
    switch (bg_parameters[k].kind) {
    case BG_PARAM_REAL: return *(const double *)at;
    case BG_PARAM_COUNT: return *(const int *)at;
    case BG_PARAM_SEED: return (double)*(const uint64_t *)at;
    case BG_PARAM_NAMED: return *(const int *)at;
    }
    return NAN;
}

void bg_parameter_set(bg_params *p, int k, double value)
{
    char *at = (char *)p + bg_parameters[k].offset;
    switch (bg_parameters[k].kind) {
    case BG_PARAM_REAL: *(double *)at = value; break;
    case BG_PARAM_COUNT: *(int *)at = (int)value; break;
    case BG_PARAM_SEED: *(uint64_t *)at = (uint64_t)value; break;
    case BG_PARAM_NAMED: *(int *)at = (int)value; break;
    }
}

int bg_parameter_active(const bg_params *p, int k)
{
    return !bg_parameters[k].in_effect || bg_parameters[k].in_effect(p);
}

double bg_parameter_recorded(const bg_params *p, int k)
{
    if (!bg_parameter_active(p, k))
        return 0.0;
    return bg_parameters[k].recorded ? bg_parameters[k].recorded(p) : bg_parameter_get(p, k);
}

const char *bg_parameter_range(int k, char *buf, size_t len)
{
    const bg_parameter *r = &bg_parameters[k];
    if (r->kind == BG_PARAM_NAMED)
        return r->names(buf, len);
    const int open_lo = r->flags & BG_PARAM_LO_OPEN, open_hi = r->flags & BG_PARAM_HI_OPEN;
    if (isinf(r->hi))  /* "> 0, finite", or "> 0, or inf" where inf is allowed */
        snprintf(buf, len, "%s %.16g%s", open_lo ? ">" : ">=", r->lo, open_hi ? ", finite" : ", or inf");
    else
        snprintf(buf, len, "in %c%.16g, %.16g%c", open_lo ? '(' : '[', r->lo, r->hi,
                 open_hi ? ')' : ']');
    return buf;
}

bg_status bg_parameter_check(const bg_params *p, int k, char *msg, size_t len)
{
    const bg_parameter *r = &bg_parameters[k];
    const double v = bg_parameter_get(p, k);
    if (r->zero && v == 0.0)
        return BG_OK;
    const int above = r->flags & BG_PARAM_LO_OPEN ? v > r->lo : v >= r->lo;
    const int below = r->flags & BG_PARAM_HI_OPEN ? v < r->hi : v <= r->hi;
    const int whole = r->kind == BG_PARAM_REAL || v == floor(v);
    if (above && below && whole)
        return BG_OK;
    char range[128];
    bg_parameter_range(k, range, sizeof range);
    if (r->kind == BG_PARAM_NAMED)
        snprintf(msg, len, "%s %d: unknown (%s)", r->meaning, (int)v, range);
    else
        snprintf(msg, len, "%s = %.10g: %s must be %s%s%s%s%s", r->option, v, r->meaning,
                 r->kind == BG_PARAM_REAL ? "" : "a whole number ", range,
                 r->zero ? " (0: " : "", r->zero ? r->zero : "", r->zero ? ")" : "");
    return BG_EINVAL;
}
