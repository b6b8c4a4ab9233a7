/* params.c — the table of parameters (parameters.h) and what every row
 * shares (its default, its range check, its value as recorded); the
 * relations between parameters that the check adds; and the names of the
 * laws, dynamics and step rules. */
#include <bagnold/params.h>
#include <bagnold/parameters.h>

#include <math.h>
#include <stdint.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include "contact.h"
#include "mixture.h"
#include "steppers.h"
#include "walls.h"

/* the enums' names, as the rows call them */
static const char *law_name(int v) { return bg_law_name((bg_law)v); }
static const char *dynamics_name(int v) { return bg_dynamics_name((bg_dynamics)v); }
static const char *tangential_name(int v) { return bg_tangential_laws[v].name; }
static int tangential_from_name(const char *name)
{
    for (int k = 0; k < BG_TANGENTIAL_COUNT; k++)
        if (!strcmp(bg_tangential_laws[k].name, name))
            return k;
    return -1;
}
static const char *tangential_names(char *buf, size_t len);
static const char *const walls_names[BG_WALLS_COUNT] = {"none", "flat", "rough"};
static const char *const top_names[BG_TOP_COUNT] = {"wall", "none"};
static const char *walls_name(int v) { return walls_names[v]; }
static const char *top_name(int v) { return top_names[v]; }
static int name_in(const char *const *names, int n, const char *name)
{
    for (int k = 0; k < n; k++)
        if (!strcmp(names[k], name))
            return k;
    return -1;
}
static int walls_from_name(const char *name) { return name_in(walls_names, BG_WALLS_COUNT, name); }
static int top_from_name(const char *name) { return name_in(top_names, BG_TOP_COUNT, name); }
static const char *walls_all(char *buf, size_t len)
{
    snprintf(buf, len, "none, flat, rough");
    return buf;
}
static const char *top_all(char *buf, size_t len)
{
    snprintf(buf, len, "wall, none");
    return buf;
}

/* when a parameter is in effect */
static int has_pressure(const bg_params *p) { return p->pressure > 0.0; }
static int has_friction(const bg_params *p) { return p->friction_mu > 0.0; }
static int has_cohesion(const bg_params *p) { return p->cohesion > 0.0; }
static int has_rolling(const bg_params *p) { return has_friction(p) && p->friction_rolling > 0.0; }
static int ratio_rule(const bg_params *p) { return p->mixture.rule == BG_SIZES_RATIO; }
static int has_gravity(const bg_params *p) { return p->gravity_g > 0.0; }
static int has_walls(const bg_params *p) { return p->walls != BG_WALLS_NONE; }
static int has_top_wall(const bg_params *p) { return has_walls(p) && p->walls_top == BG_TOP_WALL; }
static int has_rough_walls(const bg_params *p) { return p->walls == BG_WALLS_ROUGH; }
static int has_wall_barostat(const bg_params *p) { return has_top_wall(p) && p->walls_pressure > 0.0; }
static int has_wall_drive(const bg_params *p)
{
    return has_top_wall(p) && (p->walls_pressure > 0.0 || p->walls_shear_stress > 0.0);
}

#define AT(field) offsetof(bg_params, field)
#define OPEN_LO BG_PARAM_LO_OPEN
#define OPEN_HI BG_PARAM_HI_OPEN
#define OPEN (BG_PARAM_LO_OPEN | BG_PARAM_HI_OPEN)
#define BIG 9007199254740992.0  /* 2^53 */
#define UNNAMED NULL, NULL, NULL  /* a row not NAMED has no names */

/* A new parameter is a row: its name, option, the option's earlier name,
 * kind, field, default, range, flags, what 0 means, when in effect, as
 * recorded, unit and meaning. */
const bg_parameter bg_parameters[] = {
    {"N", "N", NULL, BG_PARAM_COUNT, AT(N), 0, 2, 1 << 28,
     BG_PARAM_REQUIRED | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the number of disks", UNNAMED},
    {"phi", "phi", NULL, BG_PARAM_REAL, AT(phi), 0, 0, 1,
     OPEN_LO | BG_PARAM_REQUIRED | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the packing fraction", UNNAMED},
    {"Q", "Q", NULL, BG_PARAM_REAL, AT(Q), 1, 0, INFINITY,  /* inf: elastic collisions */
     OPEN_LO | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the collision elasticity tau_d / tau_e", UNNAMED},
    {"rate", "rate", NULL, BG_PARAM_REAL, AT(rate), 0, 0, INFINITY,
     OPEN_HI | BG_PARAM_POINT | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "tau_e-1",
     "the strain rate", UNNAMED},
    {"seed", "seed", NULL, BG_PARAM_SEED, AT(seed), 1, 0, BIG, BG_PARAM_POINT, NULL, NULL, NULL, "1",
     "the seed of the random start", UNNAMED},
    {"pressure", "pressure", NULL, BG_PARAM_REAL, AT(pressure), 0, 0, INFINITY,
     OPEN | BG_PARAM_POINT, "constant volume", has_pressure, NULL, "m_0 tau_e-2",
     "the imposed pressure", UNNAMED},
    {"ratio", "ratio", NULL, BG_PARAM_REAL, AT(ratio), 1.4, 1, 10,
     BG_PARAM_MODEL | BG_PARAM_FORMAT_1, NULL, ratio_rule, NULL, "1",
     "the diameter ratio d_b / d_s", UNNAMED},
    {"alpha", "alpha", NULL, BG_PARAM_REAL, AT(alpha), 2, 1, 10,
     OPEN_LO | BG_PARAM_MODEL | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "1",
     "the elastic exponent", UNNAMED},
    {"dt", "dt", NULL, BG_PARAM_REAL, AT(dt), 0, 0, INFINITY,
     OPEN | BG_PARAM_MODEL | BG_PARAM_FORMAT_1, "the step derived from Q", NULL, bg_params_step,
     "tau_e", "the time step", UNNAMED},
    {"skin", "skin", NULL, BG_PARAM_REAL, AT(skin), 0.3, 0, 5,
     OPEN_LO | BG_PARAM_MODEL | BG_PARAM_FORMAT_1, NULL, NULL, NULL, "d_s",
     "the neighbour-list skin", UNNAMED},
    {"dissipation", "dissipation", NULL, BG_PARAM_NAMED, AT(law), BG_CDN, 0, BG_LAW_COUNT - 1,
     BG_PARAM_MODEL, NULL, NULL, NULL, "", "the dissipation law", law_name, bg_law_from_name,
     bg_law_names},
    {"dynamics", "dynamics", NULL, BG_PARAM_NAMED, AT(dynamics), BG_INERTIAL, 0,
     BG_DYNAMICS_COUNT - 1, BG_PARAM_MODEL, NULL, NULL, NULL, "", "the equations of motion",
     dynamics_name, bg_dynamics_from_name, bg_dynamics_names},
    {"pressure_time", "pressure_time", NULL, BG_PARAM_REAL, AT(pressure_time), 0, 0, INFINITY,
     OPEN | BG_PARAM_MODEL, "ten strain units, 10 / rate", has_pressure,
     bg_params_pressure_time, "tau_e", "the barostat's relaxation time", UNNAMED},
    {"friction_mu", "friction.mu", NULL, BG_PARAM_REAL, AT(friction_mu), 0, 0, 100,
     BG_PARAM_REQUIRED | BG_PARAM_MODEL, NULL, has_friction, NULL, "1",  /* in its table */
     "the Coulomb coefficient", UNNAMED},
    {"friction_stiffness", "friction.stiffness", "friction.kt", BG_PARAM_REAL,
     AT(friction_stiffness), BG_FRICTION_KT, 0, 100,
     OPEN_LO | BG_PARAM_MODEL, NULL, has_friction, NULL, "1",
     "the tangential stiffness over the normal one", UNNAMED},
    {"cohesion", "cohesion", NULL, BG_PARAM_REAL, AT(cohesion), 0, 0, 10, BG_PARAM_MODEL, NULL,
     has_cohesion, NULL, "m_0 d_s tau_e-2", "the pull-off force of a contact", UNNAMED},
    {"friction_rolling", "friction.rolling", NULL, BG_PARAM_REAL, AT(friction_rolling), 0, 0, 100,
     BG_PARAM_MODEL, NULL, has_rolling, NULL, "1", "the rolling resistance coefficient",
     UNNAMED},
    {"friction_rolling_stiffness", "friction.rolling_stiffness", NULL, BG_PARAM_REAL,
     AT(friction_rolling_stiffness), BG_FRICTION_KT, 0, 100, OPEN_LO | BG_PARAM_MODEL, NULL,
     has_rolling, NULL, "1", "the rolling stiffness over the normal one", UNNAMED},
    {"friction_tangential", "friction.tangential", NULL, BG_PARAM_NAMED, AT(friction_tangential),
     BG_TANGENTIAL_LINEAR, 0, BG_TANGENTIAL_COUNT - 1, BG_PARAM_MODEL, NULL, has_friction, NULL,
     "", "the tangential spring's law", tangential_name, tangential_from_name, tangential_names},
    {"gravity_g", "gravity.g", NULL, BG_PARAM_REAL, AT(gravity_g), 0, 0, 1,
     BG_PARAM_REQUIRED | BG_PARAM_MODEL, NULL,  /* in its table */
     has_gravity, NULL, "d_s tau_e-2", "gravity's acceleration", UNNAMED},
    {"gravity_angle", "gravity.angle", NULL, BG_PARAM_REAL, AT(gravity_angle), 0, -90, 90,
     BG_PARAM_MODEL, NULL, has_gravity, NULL, "degree", "gravity's angle from -y towards +x",
     UNNAMED},
    {"walls", "walls.kind", NULL, BG_PARAM_NAMED, AT(walls), BG_WALLS_NONE, 0, BG_WALLS_COUNT - 1,
     BG_PARAM_REQUIRED | BG_PARAM_MODEL, NULL, has_walls, NULL, "", "the walls", walls_name,
     walls_from_name,
     walls_all},
    {"walls_top", "walls.top", NULL, BG_PARAM_NAMED, AT(walls_top), BG_TOP_WALL, 0,
     BG_TOP_COUNT - 1, BG_PARAM_MODEL, NULL, has_walls, NULL, "", "what bounds the disks above",
     top_name, top_from_name, top_all},
    {"walls_velocity", "walls.velocity", NULL, BG_PARAM_REAL, AT(walls_velocity), 0, -1, 1,
     BG_PARAM_MODEL, NULL, has_top_wall, NULL, "d_s tau_e-1", "the top wall's velocity",
     UNNAMED},
    {"walls_pressure", "walls.pressure", NULL, BG_PARAM_REAL, AT(walls_pressure), 0, 0, INFINITY,
     OPEN | BG_PARAM_MODEL, "the wall's height fixed", has_top_wall, NULL, "m_0 tau_e-2",
     "the top wall's normal stress", UNNAMED},
    {"walls_shear_stress", "walls.shear_stress", NULL, BG_PARAM_REAL, AT(walls_shear_stress), 0,
     0, INFINITY, OPEN | BG_PARAM_MODEL, "the wall's velocity imposed", has_top_wall, NULL, "m_0 tau_e-2",
     "the top wall's shear stress", UNNAMED},
    {"walls_time", "walls.time", NULL, BG_PARAM_REAL, AT(walls_time), 0, 0, INFINITY,
     OPEN | BG_PARAM_MODEL, "10 tau_e", has_wall_barostat, bg_walls_time,
     "tau_e", "the top wall's damping time", UNNAMED},
    {"walls_mass", "walls.mass", NULL, BG_PARAM_REAL, AT(walls_mass), 0, 0, INFINITY,
     OPEN | BG_PARAM_MODEL, "its layer's, pi/2 L d_w", has_top_wall, NULL, "m_0",
     "the top wall's mass", UNNAMED},
    {"walls_diameter", "walls.diameter", NULL, BG_PARAM_REAL, AT(walls_diameter), 1, 0, 10,
     OPEN_LO | BG_PARAM_MODEL, NULL, has_rough_walls, NULL, "d_s",
     "the rough walls' glued disks' diameter", UNNAMED},
    {"walls_hold", "walls.hold", NULL, BG_PARAM_REAL, AT(walls_hold), BG_WALLS_HOLD, 0, INFINITY,
     OPEN_HI | BG_PARAM_MODEL, NULL, has_wall_drive, NULL, "tau_e",
     "the time a driven top wall holds still from the start", UNNAMED},
    {"walls_spacing", "walls.spacing", NULL, BG_PARAM_REAL, AT(walls_spacing), 0, 0, 20,
     OPEN | BG_PARAM_MODEL, "the glued disks touching, d_w", has_rough_walls, NULL, "d_s",
     "the rough walls' glued disks' spacing", UNNAMED},
};
const int bg_nparameters = (int)(sizeof bg_parameters / sizeof *bg_parameters);

_Static_assert(sizeof(bg_law) == sizeof(int) && sizeof(bg_dynamics) == sizeof(int)
                   && sizeof(bg_tangential) == sizeof(int) && sizeof(bg_walls) == sizeof(int)
                   && sizeof(bg_wall_top) == sizeof(int),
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

const char *bg_parameter_named_written(const bg_params *p, int k)
{
    const bg_parameter *r = &bg_parameters[k];
    const int written = r->kind == BG_PARAM_NAMED
                        && (!r->in_effect || (r->in_effect(p) && bg_parameter_get(p, k) != r->fallback));
    return written ? r->name_of((int)bg_parameter_get(p, k)) : NULL;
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

static const char *tangential_names(char *buf, size_t len)
{
    buf[0] = '\0';
    list_names(buf, len, 0, bg_tangential_laws, sizeof bg_tangential_laws[0], BG_TANGENTIAL_COUNT,
               offsetof(bg_tangential_type, name));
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

#define FAIL(...) do { snprintf(msg, len, __VA_ARGS__); return BG_EINVAL; } while (0)

bg_status bg_params_check(const bg_params *p, char *msg, size_t len)
{
    const int mixed = p->mixture.rule != BG_SIZES_RATIO;  /* N need not be even then */
    if (p->N < 2 || (!mixed && p->N % 2 != 0) || p->N > (1 << 28))
        FAIL("N = %d: must be %sbetween 2 and 2^28", p->N, mixed ? "" : "even, ");
    for (int k = 0; k < bg_nparameters; k++)  /* each in its range (the table, above) */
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
             "inertial, finite Q, no cohesion): give dt as a number");
    if (p->walls != BG_WALLS_NONE && bg_walls_check(p, msg, len) != BG_OK)
        return BG_EINVAL;
    for (int k = 0; p->walls == BG_WALLS_NONE && k < bg_nparameters; k++) {
        /* a walls option without walls: each row's default says what is unset */
        const bg_parameter *r = &bg_parameters[k];
        if (!strncmp(r->option, "walls.", 6) && r->offset != offsetof(bg_params, walls)
            && bg_parameter_get(p, k) != r->fallback)
            FAIL("%s without walls (walls.kind is \"none\"): give kind = \"flat\" or \"rough\"",
                 r->option);
    }
    if (p->gravity_g == 0.0 && p->gravity_angle != 0.0)
        FAIL("gravity.angle = %g without gravity.g: give g (the acceleration), or leave "
             "gravity out", p->gravity_angle);
    if (p->gravity_g > 0.0 && p->walls == BG_WALLS_NONE)
        FAIL("gravity without walls: in the periodic box every disk would fall for ever; "
             "give walls (a floor) too");
    if (p->pressure > 0.0 && p->rate == 0.0 && p->pressure_time == 0.0)
        FAIL("pressure = %g at rate 0: give pressure_time (the default, 10/rate, needs a "
             "rate)", p->pressure);
    if (p->friction_mu > 0.0 && bg_dynamics_types[p->dynamics].massless)
        FAIL("friction needs inertial dynamics: %s disks have no rotational inertia",
             bg_dynamics_name(p->dynamics));
    if (p->friction_mu > 0.0 && bg_dissipation_laws[p->law].drag)
        FAIL("friction with %s is not implemented: its drag against the flow has no "
             "rotational part yet (use CD_n or CD_t)", bg_law_name(p->law));
    if (p->friction_rolling > 0.0 && p->friction_mu == 0.0)
        FAIL("friction.rolling = %g needs friction (mu > 0): rolling resistance acts on the "
             "spins that friction gives the disks", p->friction_rolling);
    if (p->friction_mu > 0.0 && bg_tangential_laws[p->friction_tangential].follows_overlap
        && p->alpha < 2.0)
        FAIL("friction.tangential = \"%s\" with alpha = %g: the normal law's stiffness, which "
             "the spring follows, diverges where the disks meet (alpha < 2); give alpha >= 2 or "
             "the linear spring", bg_tangential_laws[p->friction_tangential].name, p->alpha);
    if (p->friction_mu > 0.0 && p->cohesion > 0.0)
        FAIL("friction with cohesion is not implemented: which normal force bounds the "
             "tangential one under a pull-off force (the whole, or the elastic part plus F_c "
             "as LAMMPS's DMT takes it) is not chosen yet");
    /* the edges where a number goes silently wrong: B = stress / rate^2
     * overflows, and a step derived from a tiny Q underflows to 0 */
    if (p->rate > 0.0 && p->rate < BG_MIN_RATE)
        FAIL("rate = %g: below %g the Bagnold coefficients (stress / rate^2) overflow",
             p->rate, BG_MIN_RATE);
    if (!(bg_params_step(p) > 0.0))
        FAIL("Q = %g: the time step derived from it underflows to 0", p->Q);
    if (p->friction_mu > 0.0 && p->dt == 0.0 && bg_params_step(p) > bg_params_safe_dt(p)) {
        /* the stiffer of the two springs, as the safe step weighs them (timestep.c) */
        const int rolling = p->friction_rolling > 0.0
                            && 0.5 * p->friction_rolling_stiffness > 3.0 * p->friction_stiffness;
        FAIL("friction.%s = %g: the %s springs are too stiff for the default step %g (safe: "
             "%.3g): give dt", rolling ? "rolling_stiffness" : "stiffness",
             rolling ? p->friction_rolling_stiffness : p->friction_stiffness,
             rolling ? "rolling" : "tangential", bg_params_step(p), bg_params_safe_dt(p));
    }
    return BG_OK;
}
