/* lsystem.c — Lua binding of a sheared system: bagnold.system{...},
 * its fields (N, phi, L, strain, time, steps, dissipation, dynamics,
 * box_work, friction read-only; Q, rate, dt, threads, P (the imposed pressure),
 * pressure_time writable) and methods (pressure, positions, velocities,
 * diameters, copy, save, picture). Modelled on liolib.c: a registry metatable, a
 * checked accessor, method and metamethod tables.
 *
 * sys:run and sys:measure are lmeasure.c's. */
#include "lsystem.h"

#include <lauxlib.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <bagnold/measure.h>
#include <bagnold/observe.h>
#include <bagnold/parameters.h>
#include "options.h"
#include "picture.h"
#include "progress.h"
#include "threads.h"
#include "printable.h"
#include <bagnold/store.h>

#define BG_PHI_J 0.8433        /* shear-driven jamming of this mixture (the reference's Ref. [8]) */

typedef struct lsystem {
    bg_system *s;  /* NULL until built, and after close */
    int unsafe_dt; /* the user asked for steps above bg_params_safe_dt */
} lsystem;

bg_system *bg_lua_check_system(lua_State *L, int i)
{
    lsystem *u = luaL_checkudata(L, i, BG_SYSTEM_META);
    if (!u->s)
        bg_lua_error(L, "this system was closed");
    return u->s;
}

int bg_lua_system_open(lua_State *L, int i)
{
    return ((lsystem *)luaL_checkudata(L, i, BG_SYSTEM_META))->s != NULL;
}

static lsystem *push_empty(lua_State *L)
{
    lsystem *u = lua_newuserdatauv(L, sizeof *u, 0);
    u->s = NULL;
    u->unsafe_dt = 0;
    luaL_setmetatable(L, BG_SYSTEM_META);
    return u;
}

void bg_lua_push_system(lua_State *L, bg_system *s)
{
    push_empty(L)->s = s;
    bg_system_set_threads(s, bg_lua_threads_for(bg_system_N(s)));
}

/* Options of bagnold.system that are no parameter's: the size mixture's
 * (a struct of its own, read_mixture) and the consent to a large step. */
static const char *const other_keys[] = {"sizes", "fractions", "polydispersity", "unsafe_dt",
                                         "configuration"};
#define NOTHER (sizeof other_keys / sizeof *other_keys)
#define MAX_PARAMETERS 64  /* rows of bg_parameters, at most */

/* The option of row k before its dot ("friction" of "friction.mu"), into
 * buf; returns whether it has a dot (a field of a table option). */
static int option_table(int k, char *buf, size_t len)
{
    const char *option = bg_parameters[k].option, *dot = strchr(option, '.');
    snprintf(buf, len, "%.*s", dot ? (int)(dot - option) : (int)strlen(option), option);
    return dot != NULL;
}

/* The options bagnold.system knows, NULL-terminated, into keys: each
 * parameter's (a table once), then the others; tables holds the names. */
static void system_keys(const char *keys[], char tables[][32])
{
    int n = 0;
    for (int k = 0; k < bg_nparameters; k++) {
        option_table(k, tables[k], sizeof tables[k]);
        int seen = 0;
        for (int j = 0; j < n; j++)
            seen |= !strcmp(keys[j], tables[k]);
        if (!seen)
            keys[n++] = tables[k];
        if (bg_parameters[k].was && !strchr(bg_parameters[k].was, '.'))
            keys[n++] = bg_parameters[k].was;  /* an earlier name, still read */
    }
    for (size_t j = 0; j < NOTHER; j++)
        keys[n++] = other_keys[j];
    keys[n] = NULL;
}

/* Option `key` (a name that back() turns into an index, def if absent),
 * or an error listing the names allowed. */
static int named_option(lua_State *L, int idx, const char *who, const char *key,
                        const char *def, int (*back)(const char *), const char *allowed)
{
    const char *name = bg_options_string(L, idx, who, key, def);
    const int k = back(name);
    if (k < 0)
        bg_lua_error(L, "%s: %s = '%s' is unknown (%s)", who, key, name, allowed);
    return k;
}

/* A step above the safe one is refused unless asked for: it gives wrong
 * numbers well before it blows up. */
static void check_dt(lua_State *L, const char *who, const bg_params *p, int unsafe)
{
    double safe = bg_params_safe_dt(p);
    if (p->dt > safe && !unsafe)
        bg_lua_error(L, "%s: dt = %g is above the safe step %.3g for Q = %g (a quarter of the "
                     "stability bound of the stiffest contact; the default is %g): give "
                     "unsafe_dt = true to run it anyway", who, p->dt, safe, p->Q,
                     bg_params_default_dt(p->Q));
}

/* Field `key` of the table at idx, a list of 1 to BG_MIXTURE_SIZES numbers,
 * into out; returns its length. */
static int number_list(lua_State *L, int idx, const char *who, const char *key, double *out)
{
    lua_getfield(L, idx, key);
    const lua_Integer n = lua_istable(L, -1) ? luaL_len(L, -1) : 0;
    if (!lua_istable(L, -1) || n < 1 || n > BG_MIXTURE_SIZES)
        bg_lua_error(L, "%s: %s must be a list of 1 to %d numbers", who, key, BG_MIXTURE_SIZES);
    for (lua_Integer k = 1; k <= n; k++) {
        if (lua_geti(L, -1, k) != LUA_TNUMBER)
            bg_lua_error(L, "%s: %s[%d] must be a number, got %s", who, key, (int)k,
                         luaL_typename(L, -1));
        out[k - 1] = lua_tonumber(L, -1);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return (int)n;
}

/* The size mixture of the options at idx (params.h): sizes and fractions,
 * or polydispersity = {dist = ..., width = ...}, or neither (the ratio
 * rule); only their form, bg_params_check the values. */
static void read_mixture(lua_State *L, int idx, const char *who, bg_mixture *m)
{
    const int sizes = bg_options_has(L, idx, "sizes"), fractions = bg_options_has(L, idx,
                                                                                  "fractions");
    const int poly = bg_options_has(L, idx, "polydispersity");
    if ((sizes || poly) && bg_options_has(L, idx, "ratio"))
        bg_lua_error(L, "%s: give ratio or %s, not both (ratio is the bidisperse sizes {1, "
                     "ratio})", who, sizes ? "sizes" : "polydispersity");
    if (sizes && poly)
        bg_lua_error(L, "%s: give sizes (a discrete mixture) or polydispersity, not both", who);
    if (sizes != fractions)
        bg_lua_error(L, "%s: sizes and fractions go together (the diameters and their number "
                     "fractions); %s is missing", who, sizes ? "fractions" : "sizes");
    if (sizes) {
        m->rule = BG_SIZES_DISCRETE;
        m->count = number_list(L, idx, who, "sizes", m->size);
        if (number_list(L, idx, who, "fractions", m->fraction) != m->count)
            bg_lua_error(L, "%s: %d sizes but a different number of fractions: one fraction "
                         "a size", who, m->count);
    }
    if (poly) {
        lua_getfield(L, idx, "polydispersity");
        const int t = lua_gettop(L);
        if (!lua_istable(L, t))
            bg_lua_error(L, "%s: polydispersity must be a table {dist = \"flat\" or "
                         "\"lognormal\", width = w}", who);
        static const char *const keys[] = {"dist", "width", NULL};
        bg_options_check(L, t, "polydispersity", keys);
        if (!bg_options_has(L, t, "dist") || !bg_options_has(L, t, "width"))
            bg_lua_error(L, "%s: polydispersity needs dist (\"flat\" or \"lognormal\") and "
                         "width (std(d) / mean(d))", who);
        char where[64];
        snprintf(where, sizeof where, "%s: polydispersity", who);
        const int rule = named_option(L, t, where, "dist", "", bg_size_rule_from_name,
                                      "flat, lognormal");
        m->rule = (bg_size_rule)rule;
        m->width = bg_options_number(L, t, who, "width", 0);
        lua_pop(L, 1);
    }
}

/* Row k's option from the table at t (the options, or the option's table:
 * field mu of friction), into p if given. Its form only, whole numbers,
 * names and the step's rule: bg_params_check checks the values. */
static void read_parameter(lua_State *L, int t, const char *who, int k, bg_params *p)
{
    const bg_parameter *r = &bg_parameters[k];
    const char *dot = strchr(r->option, '.'), *key = dot ? dot + 1 : r->option;
    if (r->was) {  /* the option's earlier name */
        const char *then = strchr(r->was, '.') ? strchr(r->was, '.') + 1 : r->was;
        const int now_given = bg_options_has(L, t, key), then_given = bg_options_has(L, t, then);
        if (now_given && then_given)
            bg_lua_error(L, "%s: %s and %s are one option (its name now and before): give one",
                         who, key, then);
        if (then_given) {
            bg_lua_deprecated(r->was, r->option, r->meaning);
            key = then;
        }
    }
    const int type = lua_getfield(L, t, key);
    const lua_Integer whole = lua_isinteger(L, -1) ? lua_tointeger(L, -1) : 0;
    lua_pop(L, 1);
    if (type == LUA_TNIL)
        return;
    if (r->kind == BG_PARAM_NAMED) {
        char names[128];
        bg_parameter_set(p, k, named_option(L, t, who, key, "", r->from_name,
                                            r->names(names, sizeof names)));
        return;
    }
    if (!strcmp(r->name, "dt") && type == LUA_TSTRING) {  /* the rule's name (params.h) */
        p->dt_rule = (bg_dt_rule)named_option(L, t, who, "dt", "paper", bg_dt_rule_from_name,
                                               "a number > 0, \"paper\" or \"accurate\"");
        return;
    }
    /* a seed past 2^53 would round as a float: two seeds, one system */
    if (r->kind == BG_PARAM_SEED && (whole < 0 || whole > ((lua_Integer)1 << 53)))
        bg_lua_error(L, "%s: %s = %lld: must be a whole number from 0 to 2^53", who, r->option,
                     (long long)whole);
    const double v = bg_options_number(L, t, who, key, 0);
    if (r->zero && v == 0)  /* 0 stands for the default, which leaving it out gives */
        bg_lua_error(L, "%s: %s = 0: must be > 0 (leave it out for %s)", who, r->option,
                     r->zero);
    if (r->kind != BG_PARAM_REAL && !(v == floor(v) && v >= r->lo && v <= r->hi)) {
        char range[64];
        bg_lua_error(L, "%s: %s = %.17g: must be a whole number %s", who, r->option, v,
                     bg_parameter_range(k, range, sizeof range));
    }
    bg_parameter_set(p, k, v);
}

/* The option `table` of the options at idx (friction = {mu = ...}) on the
 * stack, its fields checked against the rows it holds; or 0, and nothing
 * pushed, when it is absent. */
static int option_group(lua_State *L, int idx, const char *who, const char *table)
{
    if (lua_getfield(L, idx, table) == LUA_TNIL) {
        lua_pop(L, 1);
        return 0;
    }
    const char *keys[2 * MAX_PARAMETERS + 1];  /* the fields, and their earlier names */
    const size_t len = strlen(table);
    int n = 0;
    for (int k = 0; k < bg_nparameters; k++)
        if (!strncmp(bg_parameters[k].option, table, len) && bg_parameters[k].option[len] == '.') {
            keys[n++] = bg_parameters[k].option + len + 1;
            if (bg_parameters[k].was)  /* an earlier name, still read */
                keys[n++] = strchr(bg_parameters[k].was, '.') + 1;
        }
    keys[n] = NULL;
    char sub[128];
    snprintf(sub, sizeof sub, "%.64s: %s", who, table);
    if (!lua_istable(L, -1))
        bg_lua_error(L, "%s = %s: must be a table {%s = ...}", sub, luaL_typename(L, -1), keys[0]);
    bg_options_check(L, lua_gettop(L), sub, keys);
    return 1;
}

/* The parameters of bagnold.system{...} at idx, checked: what a system
 * would be created with, or an error naming the option. */
static bg_params read_params(lua_State *L, int idx, const char *who, int *unsafe_dt)
{
    const char *keys[2 * MAX_PARAMETERS + NOTHER + 1];  /* options, earlier names, others */
    char tables[MAX_PARAMETERS][32];
    if (bg_nparameters > MAX_PARAMETERS)
        bg_lua_error(L, "%s: %d parameters, more than lsystem.c's MAX_PARAMETERS", who,
                     bg_nparameters);
    system_keys(keys, tables);
    bg_options_check(L, idx, who, keys);
    bg_params p;
    bg_params_init(&p);
    for (int k = 0; k < bg_nparameters; k++) {
        const bg_parameter *r = &bg_parameters[k];
        const int in_table = option_table(k, tables[k], sizeof tables[k]);
        if (in_table && !option_group(L, idx, who, tables[k]))
            continue;
        const int t = in_table ? lua_gettop(L) : idx;
        const char *key = in_table ? strchr(r->option, '.') + 1 : r->option;
        char where[128];
        snprintf(where, sizeof where, "%.64s: %.31s", who, tables[k]);
        if ((r->flags & BG_PARAM_REQUIRED) && !bg_options_has(L, t, key))
            bg_lua_error(L, "%s: option '%s' (%s) is required", in_table ? where : who, key,
                         r->meaning);
        read_parameter(L, t, in_table ? where : who, k, &p);
        if (in_table)
            lua_pop(L, 1);
    }
    read_mixture(L, idx, who, &p.mixture);
    char msg[256];
    if (bg_params_check(&p, msg, sizeof msg) != BG_OK)
        bg_lua_error(L, "%s: %s", who, msg);
    lua_getfield(L, idx, "unsafe_dt");
    *unsafe_dt = lua_toboolean(L, -1);
    lua_pop(L, 1);
    check_dt(L, who, &p, *unsafe_dt);
    return p;
}

/* Field mixture of the table on top: the mixture's exact text
 * (bg_mixture_format), none for the ratio rule. */
static void push_mixture(lua_State *L, const bg_params *p)
{
    if (p->mixture.rule == BG_SIZES_RATIO)
        return;
    char text[BG_MIXTURE_SIZES * 52];
    lua_pushstring(L, bg_mixture_format(&p->mixture, 17, text, sizeof text));
    lua_setfield(L, -2, "mixture");
}

/* A configuration's disks (bagnold.configuration reads one from a file):
 * positions, diameters and, if given, velocities, in a box of side L at
 * Lees-Edwards strain `strain`; the arrays live in a userdata on the stack. */
typedef struct configuration {
    int N;
    double L, strain;
    double *x, *y, *vx, *vy, *d;
} configuration;

/* Field key of the configuration at t, a list of n numbers, into out;
 * returns n, or 0 where absent and optional. */
static int config_list(lua_State *L, int t, const char *key, int n, double *out, int optional)
{
    const int type = lua_getfield(L, t, key);
    if (type == LUA_TNIL && optional) {
        lua_pop(L, 1);
        return 0;
    }
    if (type != LUA_TTABLE)
        bg_lua_error(L, "bagnold.system: configuration.%s must be a list of numbers", key);
    const lua_Integer len = luaL_len(L, -1);
    if (len != n)
        bg_lua_error(L, "bagnold.system: configuration.%s has %lld entries, x has %d", key,
                     (long long)len, n);
    for (int i = 0; i < n; i++) {
        if (lua_geti(L, -1, i + 1) != LUA_TNUMBER)
            bg_lua_error(L, "bagnold.system: configuration.%s[%d] is not a number", key, i + 1);
        out[i] = lua_tonumber(L, -1);
        lua_pop(L, 1);
    }
    lua_pop(L, 1);
    return n;
}

static int by_value(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The options at idx with configuration = {...}: its disks into c (their
 * arrays in a userdata left on the stack), and a copy of the options on
 * the stack above it with N, phi and the sizes the disks have (the ratio
 * rule for 1 and r half each, else a discrete mixture of up to
 * BG_MIXTURE_SIZES sizes; a polydispersity given claims them instead). */
static void read_configuration(lua_State *L, int idx, configuration *c)
{
    static const char *const derived[] = {"N", "phi", "ratio", "sizes", "fractions", NULL};
    for (int k = 0; derived[k]; k++)
        if (bg_options_has(L, idx, derived[k]))
            bg_lua_error(L, "bagnold.system: %s comes from the configuration: leave it out",
                         derived[k]);
    lua_getfield(L, idx, "configuration");
    const int t = lua_gettop(L);
    if (!lua_istable(L, t))
        bg_lua_error(L, "bagnold.system: configuration must be a table {L, strain, x, y, "
                     "diameter, vx, vy} (bagnold.configuration reads one from a file)");
    c->L = bg_options_number(L, t, "bagnold.system: configuration", "L", NAN);
    c->strain = bg_options_number(L, t, "bagnold.system: configuration", "strain", 0);
    lua_getfield(L, t, "x");
    const lua_Integer n = lua_istable(L, -1) ? luaL_len(L, -1) : 0;
    lua_pop(L, 1);
    if (n < 2 || n > (1 << 28))
        bg_lua_error(L, "bagnold.system: configuration.x must list 2 to 2^28 positions");
    c->N = (int)n;
    double *mem = lua_newuserdatauv(L, 6 * (size_t)n * sizeof *mem, 0);
    c->x = mem, c->y = mem + n, c->vx = mem + 2 * n, c->vy = mem + 3 * n, c->d = mem + 4 * n;
    config_list(L, t, "x", c->N, c->x, 0);
    config_list(L, t, "y", c->N, c->y, 0);
    config_list(L, t, "diameter", c->N, c->d, 0);
    const int moving = config_list(L, t, "vx", c->N, c->vx, 1);
    if (moving != config_list(L, t, "vy", c->N, c->vy, 1))
        bg_lua_error(L, "bagnold.system: configuration: give vx and vy together, or neither");
    if (!moving)
        c->vx = c->vy = NULL;  /* the affine profile */
    if (!(c->L > 0 && isfinite(c->L)))
        bg_lua_error(L, "bagnold.system: configuration.L = %g: the box side must be > 0", c->L);
    /* the sizes: sorted copies, counted */
    double *sorted = mem + 5 * n, area = 0;
    memcpy(sorted, c->d, (size_t)n * sizeof *sorted);
    qsort(sorted, (size_t)n, sizeof *sorted, by_value);
    double size[BG_MIXTURE_SIZES];
    int count[BG_MIXTURE_SIZES], kinds = 0;
    for (int i = 0; i < c->N; i++) {
        area += BG_PI * sorted[i] * sorted[i] / 4;
        if (i == 0 || sorted[i] != sorted[i - 1]) {
            if (kinds < BG_MIXTURE_SIZES)
                size[kinds] = sorted[i], count[kinds] = 0;
            kinds++;
        }
        if (kinds <= BG_MIXTURE_SIZES)
            count[kinds - 1]++;
    }
    lua_newtable(L);  /* the options, as bagnold.system takes them */
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1))
        if (!(lua_type(L, -2) == LUA_TSTRING && !strcmp(lua_tostring(L, -2), "configuration"))) {
            lua_pushvalue(L, -2);
            lua_pushvalue(L, -2);
            lua_settable(L, -5);
        }
    lua_pushinteger(L, c->N);
    lua_setfield(L, -2, "N");
    lua_pushnumber(L, area / (c->L * c->L));
    lua_setfield(L, -2, "phi");
    if (bg_options_has(L, idx, "polydispersity"))
        return;  /* it claims the sizes, and bg_system_create_state checks them */
    if (kinds == 1 && size[0] == 1 && c->N % 2 == 0) {
        lua_pushnumber(L, 1);
        lua_setfield(L, -2, "ratio");
    } else if (kinds == 2 && size[0] == 1 && count[0] == count[1]) {
        lua_pushnumber(L, size[1]);  /* the paper's rule: half 1, half ratio */
        lua_setfield(L, -2, "ratio");
    } else if (kinds <= BG_MIXTURE_SIZES) {
        lua_createtable(L, kinds, 0);
        lua_createtable(L, kinds, 0);
        for (int k = 0; k < kinds; k++) {
            lua_pushnumber(L, size[k]);
            lua_rawseti(L, -3, k + 1);
            lua_pushnumber(L, (double)count[k] / c->N);
            lua_rawseti(L, -2, k + 1);
        }
        lua_setfield(L, -3, "fractions");
        lua_setfield(L, -2, "sizes");
    } else {
        bg_lua_error(L, "bagnold.system: the configuration has %d sizes, more than a discrete "
                     "mixture's %d: give the polydispersity they were drawn from "
                     "(polydispersity = {dist, width})", kinds, BG_MIXTURE_SIZES);
    }
}

/* Friction lowers phi_J: to 0.77-0.78 in 2D at mu_s >= 1 (the literature;
 * data/friction's apparent 0.8010 +- 0.0031 at mu_s = 1, at 1e-4, lies
 * above it), somewhere between for smaller mu_s. */
#define BG_PHI_J_FRICTION 0.77

/* Whether p's phi is at or above where its model jams (1), or may be (2),
 * and why, into why: the paper's mixture's phi_J; with friction the
 * frictional range's lower end; for another size mixture, whose phi_J
 * bagnold does not know, near the paper's (2D mixtures jam near 0.84). */
static int near_jamming(const bg_params *p, char *why, size_t len)
{
    if (p->friction_mu > 0) {
        snprintf(why, len, "friction lowers phi_J from %g to %g-0.78 at mu_s >= 1 in 2D; at "
                 "mu_s = %g it lies between", BG_PHI_J, BG_PHI_J_FRICTION, p->friction_mu);
        return p->phi >= BG_PHI_J ? 1 : p->phi >= BG_PHI_J_FRICTION ? 2 : 0;
    }
    const int paper = p->mixture.rule == BG_SIZES_RATIO && p->ratio == 1.4;
    if (!paper) {
        snprintf(why, len, "phi_J of this size mixture is not known to bagnold; the paper's "
                 "1:1.4 disks jam at %g, and 2D mixtures near 0.84", BG_PHI_J);
        return p->phi >= BG_PHI_J - 0.02 ? 2 : 0;
    }
    snprintf(why, len, "phi_J = %g", BG_PHI_J);
    return p->phi >= BG_PHI_J;
}

/* The index of bagnold.system's options as read_params takes them: 1, or
 * with configuration = {...} the copy read_configuration derives (its
 * disks into c). */
static int system_options(lua_State *L, configuration *c)
{
    if (!(lua_istable(L, 1) && bg_options_has(L, 1, "configuration")))
        return 1;
    read_configuration(L, 1, c);
    return lua_gettop(L);
}

int bg_lua_system_new(lua_State *L)
{
    const char *who = "bagnold.system";
    int unsafe_dt;
    configuration c = {0};
    const int options = system_options(L, &c), from_file = options != 1;
    bg_params p = read_params(L, options, who, &unsafe_dt);
    lsystem *u = push_empty(L);  /* before allocating: __gc copes with NULL */
    u->unsafe_dt = unsafe_dt;
    char msg[256];
    const bg_status made = from_file
        ? bg_system_create_state(&p, c.L, c.strain, c.x, c.y, c.vx, c.vy, c.d, &u->s, msg,
                                 sizeof msg)
        : bg_system_create(&p, &u->s, msg, sizeof msg);
    if (made != BG_OK)
        return bg_lua_error(L, "%s: %s", who, msg);
    bg_system_set_threads(u->s, bg_lua_threads_for(p.N));
    char why[200];
    const int jams = p.rate > 0 && bg_progress_verbose() ? near_jamming(&p, why, sizeof why) : 0;
    if (jams)
        bg_warn("%s: phi = %g %s (%s): the flow there is not Bagnold's (the stresses do not "
                "scale as rate^2 and a yield stress remains), so B_p and B_sigma depend on the "
                "rate", who, p.phi, jams == 1 ? "is at or above jamming" : "may be jammed", why);
    return 1;
}

/* bagnold.check_system{...}: true and the model the options give (every
 * parameter that changes the physics, defaults and the derived step
 * filled in), or the error bagnold.system{...} would raise, without
 * creating anything (protocols check before any work, and a resumed run
 * must have been run with that model). */
int bg_lua_system_check(lua_State *L)
{
    int unsafe_dt;
    configuration c = {0};  /* as bagnold.system takes it: N, phi and sizes from the disks */
    const bg_params p = read_params(L, system_options(L, &c), "bagnold.system", &unsafe_dt);
    lua_pushboolean(L, 1);
    lua_createtable(L, 0, 8);
    for (int k = 0; k < bg_nparameters; k++) {  /* the model's parameters in effect */
        const bg_parameter *r = &bg_parameters[k];
        if (!(r->flags & BG_PARAM_MODEL) || !bg_parameter_active(&p, k))
            continue;
        if (r->kind == BG_PARAM_NAMED)
            lua_pushstring(L, r->name_of((int)bg_parameter_get(&p, k)));
        else
            lua_pushnumber(L, bg_parameter_recorded(&p, k));
        lua_setfield(L, -2, r->name);
    }
    push_mixture(L, &p);  /* a mixture's text, instead of ratio */
    return 2;
}

static void set_number(lua_State *L, const char *key, double v)
{
    lua_pushnumber(L, v);
    lua_setfield(L, -2, key);
}

static void push_tensor(lua_State *L, bg_tensor t)
{
    lua_createtable(L, 0, 3);
    set_number(L, "xx", t.xx);
    set_number(L, "xy", t.xy);
    set_number(L, "yy", t.yy);
}

/* m.series: columns of the sampled time series, one array per field: the
 * strain, the time, the barostat's work so far (0 at constant volume) and
 * every quantity that is sampled directly (measure.h). */
static void push_column(lua_State *L, const bg_measurement *m, const char *name, int q,
                        double b)
{
    lua_createtable(L, (int)m->nseries, 0);
    for (size_t k = 0; k < m->nseries; k++) {
        const bg_sample *x = &m->series[k];
        lua_pushnumber(L, q == -3 ? x->W_box : q == -2 ? x->strain : q == -1 ? x->time
                                  : bg_quantity_in_sample(x, (bg_quantity)q, b));
        lua_rawseti(L, -2, (lua_Integer)k + 1);
    }
    lua_setfield(L, -2, name);
}

static void push_series(lua_State *L, const bg_measurement *m)
{
    const double b = m->rate > 0 ? 1.0 / (m->rate * m->rate) : NAN;
    const bg_sample probe = {.time = 1, .strain = 1};
    lua_createtable(L, 0, BG_NQUANTITIES + 2);
    push_column(L, m, "strain", -2, b);
    push_column(L, m, "time", -1, b);
    push_column(L, m, "W_box", -3, b);  /* the barostat's work so far, for energy balances */
    for (int q = 0; q < BG_NQUANTITIES; q++)
        if (!isnan(bg_quantity_in_sample(&probe, (bg_quantity)q, 1.0)))
            push_column(L, m, bg_quantity_names[q], q, b);
}

/* Fields a measurement may lack, read as nil: every parameter (one not in
 * effect is not recorded, and files older than a parameter lack it), and
 * those a layer declares that it adds to some records only
 * (bg_lua_record_fields: the system's phi or pressure, the store's plan, a
 * protocol's tag), which code reading them tests for nil. Any other
 * missing field is a typo (m.Bpp), an error. The declared names are kept
 * per Lua state, in the registry; a name ending in '*' declares a prefix. */
#define RECORD_FIELDS "bagnold.record_fields"

void bg_lua_record_fields(lua_State *L, const char *const *names)
{
    luaL_getsubtable(L, LUA_REGISTRYINDEX, RECORD_FIELDS);
    for (int i = 0; names[i]; i++) {
        lua_pushboolean(L, 1);
        lua_setfield(L, -2, names[i]);
    }
    lua_pop(L, 1);
}

/* bagnold.record_fields{NAME, ...}: a Lua layer's declaration of the
 * fields it adds to some records only. */
int bg_lua_declare_record_fields(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, RECORD_FIELDS);
    for (lua_Integer i = 1; lua_geti(L, 1, i) != LUA_TNIL; i++) {
        if (lua_type(L, -1) != LUA_TSTRING)
            return bg_lua_error(L, "bagnold.record_fields: field %d is no name", (int)i);
        lua_pushboolean(L, 1);
        lua_rawset(L, -3);
    }
    return 0;
}

static int declared_field(lua_State *L, const char *k)
{
    luaL_getsubtable(L, LUA_REGISTRYINDEX, RECORD_FIELDS);
    int found = lua_getfield(L, -1, k) != LUA_TNIL;
    lua_pop(L, 1);
    for (lua_pushnil(L); !found && lua_next(L, -2); lua_pop(L, 1)) {
        size_t n;
        const char *name = lua_tolstring(L, -2, &n);
        found = n > 0 && name[n - 1] == '*' && !strncmp(k, name, n - 1);
    }
    lua_pop(L, found ? 2 : 1);  /* the table, and the nil or key the loop was left with */
    return found;
}

static int cmp_names(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

/* __index of a measurement: nil for an optional field or a non-string key,
 * else an error naming the field and listing those the table has. */
static int measurement_index(lua_State *L)
{
    if (lua_type(L, 2) != LUA_TSTRING)
        return 0;
    const char *k = lua_tostring(L, 2), *now = bg_store_name_now(k);
    if (strcmp(now, k)) {  /* a field's earlier name (store.h) */
        bg_lua_deprecated(k, now, "renamed so that no two things share a name");
        lua_getfield(L, 1, now);
        return 1;
    }
    if (declared_field(L, k) || (bg_parameter_find(k) >= 0 && !strchr(k, '.')))
        return 0;
    const char *names[256];
    int n = 0;
    for (lua_pushnil(L); lua_next(L, 1); lua_pop(L, 1))
        if (lua_type(L, -2) == LUA_TSTRING && n < 256)
            names[n++] = lua_tostring(L, -2);  /* alive: keys of table 1 */
    qsort(names, (size_t)n, sizeof names[0], cmp_names);
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    for (int i = 0; i < n; i++) {
        luaL_addstring(&b, i ? " " : "");
        luaL_addstring(&b, names[i]);
    }
    luaL_pushresult(&b);
    return bg_lua_error(L, "a measurement has no field '%s' (it has: %s; errors in m.err)", k,
                        lua_tostring(L, -1));
}

void bg_lua_measurement_meta(lua_State *L)
{
    if (luaL_newmetatable(L, BG_MEASUREMENT_META)) {
        lua_pushcfunction(L, measurement_index);
        lua_setfield(L, -2, "__index");
    }
}

void bg_lua_push_measurement(lua_State *L, const bg_measurement *m)
{
    lua_createtable(L, 0, BG_NQUANTITIES + 8);
    lua_createtable(L, 0, BG_NQUANTITIES);
    for (int q = 0; q < BG_NQUANTITIES; q++)
        set_number(L, bg_quantity_names[q], m->q[q].err);
    lua_setfield(L, -2, "err");
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        if (q == BG_Q_steady || q == BG_Q_target_met) {
            /* flags are Lua's booleans (0 is true in Lua), nil where not
             * known (target_met without targets); the store keeps 0/1 */
            const double v = m->q[q].mean;
            if (isnan(v))
                continue;
            lua_pushboolean(L, v != 0);
            lua_setfield(L, -2, bg_quantity_names[q]);
            continue;
        }
        set_number(L, bg_quantity_names[q], m->q[q].mean);
    }
    /* theta: bin edges (degrees) and densities per degree */
    lua_createtable(L, 0, 3);
    lua_createtable(L, BG_THETA_BINS + 1, 0);
    for (int b = 0; b <= BG_THETA_BINS; b++) {
        lua_pushnumber(L, bg_events_bin_edge(b));
        lua_rawseti(L, -2, b + 1);
    }
    lua_setfield(L, -2, "edges");
    lua_createtable(L, BG_THETA_BINS, 0);
    for (int b = 0; b < BG_THETA_BINS; b++) {
        lua_pushnumber(L, m->theta_density[b]);
        lua_rawseti(L, -2, b + 1);
    }
    lua_setfield(L, -2, "density");
    lua_pushinteger(L, m->theta_events);
    lua_setfield(L, -2, "events");
    lua_setfield(L, -2, "theta");
    push_series(L, m);
    lua_setfield(L, -2, "series");
    lua_pushinteger(L, m->used);
    lua_setfield(L, -2, "samples");
    set_number(L, "rate", m->rate);
    lua_pushinteger(L, m->N);
    lua_setfield(L, -2, "N");
}

void bg_lua_push_system_measurement(lua_State *L, const bg_system *s, const bg_measurement *m)
{
    bg_lua_push_measurement(L, m);
    if (bg_system_params(s)->pressure > 0) {  /* phi is the measured mean, with its error */
        set_number(L, "pressure", bg_system_params(s)->pressure);
    } else {
        set_number(L, "phi", bg_system_params(s)->phi);
    }
    set_number(L, "Q", bg_system_params(s)->Q);
    set_number(L, "alpha", bg_system_params(s)->alpha);
    if (bg_system_params(s)->mixture.rule == BG_SIZES_RATIO)
        set_number(L, "ratio", bg_system_params(s)->ratio);
    push_mixture(L, bg_system_params(s));  /* or the mixture's text */
    set_number(L, "dt", bg_system_dt(s));
    set_number(L, "strain", bg_system_strain(s));
    for (int k = 0; k < bg_nparameters; k++) {  /* the named ones, as a run records them */
        const char *value = bg_parameter_named_written(bg_system_params(s), k);
        if (value) {
            lua_pushstring(L, value);
            lua_setfield(L, -2, bg_parameters[k].name);
        }
    }
    if (bg_system_params(s)->friction_mu > 0) {  /* frictionless measurements are as before */
        set_number(L, "friction_mu", bg_system_params(s)->friction_mu);
        set_number(L, "friction_stiffness", bg_system_params(s)->friction_stiffness);
    }
    if (bg_system_params(s)->friction_rolling > 0) {  /* and those without it */
        set_number(L, "friction_rolling", bg_system_params(s)->friction_rolling);
        set_number(L, "friction_rolling_stiffness", bg_system_params(s)->friction_rolling_stiffness);
    }
    /* what sys:measure returns, whole: a field it lacks is a typo (records
     * read back from a store stay plain tables: older files lack fields
     * that readers test for nil) */
    bg_lua_measurement_meta(L);
    lua_setmetatable(L, -2);
}

/* sys:picture(path [, {size = 800, images = true, forces = true, caption = TEXT}]) */
static int l_picture(lua_State *L)
{
    static const char *const keys[] = {"size", "images", "forces", "caption", NULL};
    bg_system *s = bg_lua_check_system(L, 1);
    const char *path = luaL_checkstring(L, 2);
    bg_picture_opts o = {800, 1, 1, NULL};
    if (!lua_isnoneornil(L, 3)) {
        bg_options_check(L, 3, "picture", keys);
        const double size = bg_options_number(L, 3, "picture", "size", 800);
        if (!(size >= 16 && size <= 20000) || size != floor(size))
            return bg_lua_error(L, "picture: size = %g pixels: must be a whole number in "
                                "[16, 20000]", size);
        o.size = (int)size;
        lua_getfield(L, 3, "images");
        o.images = lua_isnil(L, -1) || lua_toboolean(L, -1);
        lua_getfield(L, 3, "forces");
        o.forces = lua_isnil(L, -1) || lua_toboolean(L, -1);
        o.caption = bg_options_string(L, 3, "picture", "caption", NULL);
    }
    char msg[512];
    if (bg_picture_write(s, path, &o, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "picture: %s", msg);
    lua_settop(L, 1);
    return 1;
}

/* sys:save(path, name [, {replace = true}]): an H5MD snapshot. */
static int l_save(lua_State *L)
{
    static const char *const keys[] = {"replace", NULL};
    bg_system *s = bg_lua_check_system(L, 1);
    const char *path = luaL_checkstring(L, 2);
    const char *name = luaL_checkstring(L, 3);
    int replace = 0;
    if (!lua_isnoneornil(L, 4)) {
        bg_options_check(L, 4, "save", keys);
        lua_getfield(L, 4, "replace");
        replace = lua_toboolean(L, -1);
    }
    char msg[512];
    if (bg_snapshot_save(path, name, s, replace, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "save: %s", msg);
    lua_settop(L, 1);
    return 1;
}

static int l_pressure(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    bg_sample o;
    bg_observe(s, &o);
    lua_createtable(L, 0, 4);
    push_tensor(L, o.el);
    lua_setfield(L, -2, "el");
    push_tensor(L, o.dis);
    lua_setfield(L, -2, "dis");
    push_tensor(L, o.kin);
    lua_setfield(L, -2, "kin");
    push_tensor(L, o.tan);  /* friction's springs (observe.h): 0 without */
    lua_setfield(L, -2, "tan");
    push_tensor(L, o.total);
    lua_setfield(L, -2, "total");
    return 1;
}

/* sys:energy(): {el, kin, total} now (observe.h: with friction el holds
 * the springs' and kin the spins'), the rate D that the dashpots
 * dissipate (with friction, D_slide of it: what the Coulomb limit took in
 * the last step, over dt) and the power W the drive delivers (the
 * shear's, or between walls the top wall's and gravity's): dE/dt = W - D,
 * D_slide as it fell in each step, the rest by the trapezoid. */
static int l_energy(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    bg_sample o;
    bg_observe(s, &o);
    lua_createtable(L, 0, 4);
    set_number(L, "el", o.E_el);
    set_number(L, "kin", o.E_kin);
    set_number(L, "total", o.E_el + o.E_kin);
    set_number(L, "D", o.D);
    set_number(L, "D_slide", o.D_slide);
    set_number(L, "W", o.W);
    return 1;
}

/* Pushes {{a1, b1}, {a2, b2}, ...} from two arrays. */
static void push_pairs(lua_State *L, int N, const double *a, const double *b)
{
    lua_createtable(L, N, 0);
    for (int i = 0; i < N; i++) {
        lua_createtable(L, 2, 0);
        lua_pushnumber(L, a[i]);
        lua_rawseti(L, -2, 1);
        lua_pushnumber(L, b[i]);
        lua_rawseti(L, -2, 2);
        lua_rawseti(L, -2, i + 1);
    }
}

/* positions or velocities, wrapped into the box */
static int push_state(lua_State *L, int velocities)
{
    bg_system *s = bg_lua_check_system(L, 1);
    double *buf = lua_newuserdatauv(L, 2 * (size_t)bg_system_N(s) * sizeof *buf, 0);  /* freed by GC */
    double *a = buf, *b = buf + bg_system_N(s);
    if (velocities)
        bg_system_state(s, NULL, NULL, a, b);
    else
        bg_system_state(s, a, b, NULL, NULL);
    push_pairs(L, bg_system_N(s), a, b);
    return 1;
}

static int l_positions(lua_State *L) { return push_state(L, 0); }
static int l_velocities(lua_State *L) { return push_state(L, 1); }

static int l_diameters(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    double *d = lua_newuserdatauv(L, (size_t)bg_system_N(s) * sizeof *d, 0);  /* freed by GC */
    bg_system_diameters(s, d);
    lua_createtable(L, bg_system_N(s), 0);
    for (int i = 0; i < bg_system_N(s); i++) {
        lua_pushnumber(L, d[i]);
        lua_rawseti(L, -2, i + 1);
    }
    return 1;
}

/* sys:spins(): the angular velocities by disk, with friction; nil without
 * (the disks do not turn) */
static int l_spins(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    double *w = lua_newuserdatauv(L, (size_t)bg_system_N(s) * sizeof *w, 0);  /* freed by GC */
    if (!bg_system_spins(s, w)) {
        lua_pushnil(L);
        return 1;
    }
    lua_createtable(L, bg_system_N(s), 0);
    for (int i = 0; i < bg_system_N(s); i++) {
        lua_pushnumber(L, w[i]);
        lua_rawseti(L, -2, i + 1);
    }
    return 1;
}

static int l_copy(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    lsystem *u = push_empty(L);
    if (bg_system_copy(s, &u->s) != BG_OK)
        return bg_lua_error(L, "copy: out of memory");
    return 1;
}

static int l_close(lua_State *L)
{
    lsystem *u = luaL_checkudata(L, 1, BG_SYSTEM_META);
    bg_system_destroy(u->s);
    u->s = NULL;
    return 0;
}

static int l_tostring(lua_State *L)
{
    lsystem *u = luaL_checkudata(L, 1, BG_SYSTEM_META);
    if (!u->s)
        lua_pushliteral(L, "bagnold.System (closed)");
    else
        lua_pushfstring(L, "bagnold.System (N = %d, phi = %f, Q = %f, rate = %f, strain = %f)",
                        bg_system_N(u->s), bg_system_params(u->s)->phi, bg_system_params(u->s)->Q, bg_system_params(u->s)->rate,
                        bg_system_strain(u->s));
    return 1;
}

static const luaL_Reg methods[] = {
    {"pressure", l_pressure},
    {"energy", l_energy},
    {"positions", l_positions},
    {"velocities", l_velocities},
    {"diameters", l_diameters},
    {"spins", l_spins},
    {"copy", l_copy},
    {"save", l_save},
    {"picture", l_picture},
    {"close", l_close},
    {NULL, NULL},
};

/* __index of sys.friction: its fields' earlier names, with a warning. */
static int friction_earlier(lua_State *L)
{
    if (lua_type(L, 2) == LUA_TSTRING && !strcmp(lua_tostring(L, 2), "kt")) {
        bg_lua_deprecated("friction.kt", "friction.stiffness", "CD_t's dashpot is k_t too");
        lua_getfield(L, 1, "stiffness");
        return 1;
    }
    return 0;
}

static int has_method(lua_State *L, const char *k)
{
    luaL_getmetatable(L, BG_SYSTEM_META);
    lua_getfield(L, -1, "__methods");
    const int has = lua_getfield(L, -1, k) != LUA_TNIL;
    lua_pop(L, 3);
    return has;
}

/* Field k of a system that only the table of parameters names: its value
 * as a run records it, nil when not in effect; 0 for no such parameter.
 * (Those above have forms of their own: friction's table, ratio's nil for
 * a mixture.) */
static int push_parameter(lua_State *L, const bg_params *p, const char *k)
{
    const int row = bg_parameter_find(k);
    if (row < 0 || strchr(k, '.'))
        return 0;
    if (!bg_parameter_active(p, row))
        lua_pushnil(L);
    else if (bg_parameters[row].kind == BG_PARAM_NAMED)
        lua_pushstring(L, bg_parameters[row].name_of((int)bg_parameter_get(p, row)));
    else
        lua_pushnumber(L, bg_parameter_recorded(p, row));
    return 1;
}

static int l_index(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    const char *k = luaL_checkstring(L, 2);
    if (!strcmp(k, "N")) lua_pushinteger(L, bg_system_N(s));
    else if (!strcmp(k, "phi")) lua_pushnumber(L, bg_system_params(s)->phi);
    else if (!strcmp(k, "L")) lua_pushnumber(L, bg_system_L(s));
    else if (!strcmp(k, "strain")) lua_pushnumber(L, bg_system_strain(s));
    else if (!strcmp(k, "time")) lua_pushnumber(L, bg_system_time(s));
    else if (!strcmp(k, "steps")) lua_pushinteger(L, (lua_Integer)bg_system_steps(s));
    else if (!strcmp(k, "Q")) lua_pushnumber(L, bg_system_params(s)->Q);
    else if (!strcmp(k, "rate")) lua_pushnumber(L, bg_system_params(s)->rate);
    else if (!strcmp(k, "dt")) lua_pushnumber(L, bg_system_dt(s));
    else if (!strcmp(k, "dt_rule")) lua_pushstring(L, bg_params_dt_rule_name(bg_system_params(s)));
    else if (!strcmp(k, "seed")) lua_pushinteger(L, (lua_Integer)bg_system_params(s)->seed);
    else if (!strcmp(k, "ratio")) {  /* nil for a mixture (sys.mixture) */
        if (bg_system_params(s)->mixture.rule == BG_SIZES_RATIO)
            lua_pushnumber(L, bg_system_params(s)->ratio);
        else
            lua_pushnil(L);
    }
    else if (!strcmp(k, "alpha")) lua_pushnumber(L, bg_system_params(s)->alpha);
    else if (!strcmp(k, "mixture")) {  /* nil for the ratio rule */
        lua_createtable(L, 0, 1);
        push_mixture(L, bg_system_params(s));
        lua_getfield(L, -1, "mixture");
    }
    else if (!strcmp(k, "threads")) lua_pushinteger(L, bg_system_threads(s));
    else if (!strcmp(k, "dissipation")) lua_pushstring(L, bg_law_name(bg_system_params(s)->law));
    else if (!strcmp(k, "box_work")) lua_pushnumber(L, bg_system_box_work(s));
    else if (!strcmp(k, "wall")) {  /* the walls' state now, or nil without (walls.h) */
        bg_wall_state w;
        if (bg_system_walls(s, &w)) {
            lua_createtable(L, 0, 8);
            set_number(L, "bottom", w.bottom);
            set_number(L, "top", w.top);
            set_number(L, "height", w.top - w.bottom);
            set_number(L, "x", w.x);
            set_number(L, "velocity", w.u);
            set_number(L, "vy", w.v);
            set_number(L, "force_x", w.fx);
            set_number(L, "force_y", w.fy);
        } else {
            lua_pushnil(L);
        }
    }
    else if (!strcmp(k, "friction")) {  /* {mu, stiffness}, or nil: frictionless */
        const bg_params *p = bg_system_params(s);
        if (p->friction_mu > 0) {
            lua_createtable(L, 0, 4);
            set_number(L, "mu", p->friction_mu);
            set_number(L, "stiffness", p->friction_stiffness);
            if (p->friction_rolling > 0) {  /* rolling resistance: nil without */
                set_number(L, "rolling", p->friction_rolling);
                set_number(L, "rolling_stiffness", p->friction_rolling_stiffness);
            }
            const int law = bg_parameter_find("friction_tangential");  /* by its name */
            lua_pushstring(L, bg_parameters[law].name_of((int)p->friction_tangential));
            lua_setfield(L, -2, "tangential");
            lua_createtable(L, 0, 1);  /* sys.friction.kt, the earlier name */
            lua_pushcfunction(L, friction_earlier);
            lua_setfield(L, -2, "__index");
            lua_setmetatable(L, -2);
        } else {
            lua_pushnil(L);
        }
    }
    else if (!strcmp(k, "pressure_time")) {  /* in use, or set for later; nil: none */
        if (bg_system_params(s)->pressure_time > 0 || bg_system_params(s)->pressure > 0)
            lua_pushnumber(L, bg_params_pressure_time(bg_system_params(s)));
        else
            lua_pushnil(L);
    }
    else if (!strcmp(k, "P")) {  /* the imposed pressure (sys:pressure() measures it) */
        if (bg_system_params(s)->pressure > 0) lua_pushnumber(L, bg_system_params(s)->pressure);
        else lua_pushnil(L);  /* constant volume */
    }
    else if (!strcmp(k, "dynamics"))
        lua_pushstring(L, bg_dynamics_name(bg_system_params(s)->dynamics));
    else if (!has_method(L, k) && push_parameter(L, bg_system_params(s), k))
        return 1;
    else
        return bg_lua_push_method(L, BG_SYSTEM_META, k);
    return 1;
}

/* Whether k is a field a script may read and not set: those below, and
 * every parameter of the table that sys.X reads (skin, cohesion). */
static int is_readonly(const char *k)
{
    if (bg_parameter_find(k) >= 0 && !strchr(k, '.'))
        return 1;
    static const char *const fields[] = {"N", "phi", "L", "strain", "time", "steps", "seed",
                                         "dt_rule", "mixture",
                                         "ratio", "alpha", "dissipation", "dynamics",
                                         "box_work", "friction", "wall", NULL};
    for (int i = 0; fields[i]; i++)
        if (!strcmp(fields[i], k))
            return 1;
    return 0;
}

/* The value being set as field k, a number (or a string that reads as one,
 * as Lua's arithmetic takes), else an error naming the field and what it takes. */
static double field_number(lua_State *L, const char *k, const char *takes)
{
    if (!lua_isnumber(L, 3))
        bg_lua_error(L, "setting %s = %s: %s takes %s", k,
                     lua_type(L, 3) == LUA_TSTRING ? lua_tostring(L, 3) : luaL_typename(L, 3),
                     k, takes);
    return lua_tonumber(L, 3);
}

static int l_newindex(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    const char *k = luaL_checkstring(L, 2);
    bg_status st;
    if (!strcmp(k, "Q")) {
        bg_params q = (*bg_system_params(s));
        q.Q = field_number(L, k, "a number > 0 (the quality factor)");
        if (q.dt > 0)  /* a step set by hand may not suit the new Q */
            check_dt(L, "setting Q", &q, ((lsystem *)lua_touserdata(L, 1))->unsafe_dt);
        st = bg_system_set_Q(s, q.Q);
    }
    else if (!strcmp(k, "rate"))
        st = bg_system_set_rate(s, field_number(L, k, "a number >= 0 (the shear rate, per tau_e)"));
    else if (!strcmp(k, "dt")) {
        bg_params q = (*bg_system_params(s));
        q.dt = lua_isnil(L, 3) ? 0.0 : field_number(L, k, "a number > 0, or nil (the default step)");
        check_dt(L, "setting dt", &q, ((lsystem *)lua_touserdata(L, 1))->unsafe_dt);
        st = bg_system_set_dt(s, q.dt);
    }
    else if (!strcmp(k, "threads")) {
        const double t = field_number(L, k, "a whole number from 1 to 4096");
        if (t != floor(t) || !(t >= 1 && t <= 4096))
            return bg_lua_error(L, "setting threads = %.17g: must be a whole number from 1 to 4096", t);
        const lua_Integer T = (lua_Integer)t;
        if (T < 1 || T > INT_MAX)  /* never wrapped into range by the cast */
            return bg_lua_error(L, "setting threads = %lld: must be between 1 and 4096",
                                (long long)T);
        st = bg_system_set_threads(s, (int)T);
    }
    else if (!strcmp(k, "P")) {  /* nil: back to constant volume */
        const double P = lua_isnil(L, 3) ? 0.0 : field_number(L, k, "a number > 0, or nil (constant volume)");
        if (!lua_isnil(L, 3) && !(P > 0))
            return bg_lua_error(L, "setting P = %g: must be > 0 (nil: constant volume)", P);
        st = bg_system_set_pressure(s, P, bg_system_params(s)->pressure_time);
    }
    else if (!strcmp(k, "pressure_time")) {  /* nil: 10 / rate; kept while P is nil */
        const double tau = lua_isnil(L, 3) ? 0.0 : field_number(L, k, "a number > 0, or nil (10 / rate)");
        if (!lua_isnil(L, 3) && !(tau > 0))
            return bg_lua_error(L, "setting pressure_time = %g: must be > 0 (nil: 10 / rate)",
                                tau);
        st = bg_system_set_pressure(s, bg_system_params(s)->pressure, tau);
    }
    else
        return bg_lua_error(L, "bagnold.System field '%s' is %s", k,
                          is_readonly(k) ? "read-only"
                                         : "unknown (writable: Q, rate, dt, threads, P, "
                                           "pressure_time)");
    if (st != BG_OK)
        return bg_lua_error(L, "setting %s: %s", k, bg_system_error(s));
    return 0;
}

static const luaL_Reg meta[] = {
    {"__index", l_index},
    {"__newindex", l_newindex},
    {"__gc", l_close},
    {"__close", l_close},
    {"__tostring", l_tostring},
    {NULL, NULL},
};

void bg_lua_open_system(lua_State *L)
{
    bg_lua_new_type(L, BG_SYSTEM_META, meta, methods);
    /* a system's record: phi or pressure (one of the two), a name given,
     * a size mixture's text (and then no ratio), the step's rule */
    static const char *const fields[] = {"phi", "pressure", "name", "mixture", "dt_rule", NULL};
    bg_lua_record_fields(L, fields);
}
