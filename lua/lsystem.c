/* lsystem.c — Lua binding of a sheared system: bagnold.system{...},
 * its fields (N, phi, L, strain, time, steps read-only; Q, rate, dt,
 * threads writable) and methods (run, measure, pressure, positions, velocities,
 * diameters, copy, save). Modelled on liolib.c: a registry metatable, a
 * checked accessor, method and metamethod tables.
 *
 * measure{..., store = S, name = NAME, info = {...}} writes the finished
 * run into the results directory S, and checkpoints it while it runs
 * (checkpoint = {wall = seconds, strain = ...}; by default every 300 s of
 * wall time); resume = P continues the interrupted measurement P that
 * store:resume(NAME) returned with its system. */
#include "lsystem.h"

#include <lauxlib.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "lparallel.h"
#include "lstore.h"
#include "measure.h"
#include "observe.h"
#include "options.h"
#include "picture.h"
#include "progress.h"
#include "store.h"
#include "trajectory.h"

#define CHECKPOINT_WALL 300.0  /* seconds between checkpoints, by default */
#define BG_PHI_J 0.8433        /* shear-driven jamming of this mixture (the reference's Ref. [8]) */
#define NS_PER_PARTICLE_STEP 5e-9  /* a steady step on this project's machines, for warnings */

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
    bg_system_set_threads(s, bg_lua_threads_for(s->N));
}

static const char *const system_keys[] = {"N", "phi", "Q", "rate", "seed", "ratio", "alpha",
                                          "dt", "skin", "unsafe_dt", NULL};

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

/* The parameters of bagnold.system{...} at idx, checked: what a system
 * would be created with, or an error naming the option. */
static bg_params read_params(lua_State *L, int idx, const char *who, int *unsafe_dt)
{
    bg_options_check(L, idx, who, system_keys);
    bg_params p;
    bg_params_init(&p);
    if (!bg_options_has(L, idx, "N") || !bg_options_has(L, idx, "phi"))
        bg_lua_error(L, "%s: options 'N' and 'phi' are required", who);
    double N = bg_options_number(L, idx, who, "N", 0);
    if (N != floor(N) || N < 2 || N > (1 << 28))
        bg_lua_error(L, "%s: N = %g: must be an even integer, between 2 and 2^28", who, N);
    p.N = (int)N;
    p.phi = bg_options_number(L, idx, who, "phi", 0);
    p.Q = bg_options_number(L, idx, who, "Q", p.Q);
    p.rate = bg_options_number(L, idx, who, "rate", p.rate);
    p.ratio = bg_options_number(L, idx, who, "ratio", p.ratio);
    p.alpha = bg_options_number(L, idx, who, "alpha", p.alpha);
    p.dt = bg_options_number(L, idx, who, "dt", p.dt);
    if (bg_options_has(L, idx, "dt") && !(p.dt > 0))
        bg_lua_error(L, "%s: dt = %g: the time step must be > 0", who, p.dt);
    p.skin = bg_options_number(L, idx, who, "skin", p.skin);
    double seed = bg_options_number(L, idx, who, "seed", 1);
    if (seed != floor(seed) || seed < 0 || seed > 9007199254740992.0)
        bg_lua_error(L, "%s: seed = %g: must be a whole number >= 0", who, seed);
    p.seed = (uint64_t)seed;
    char msg[256];
    if (bg_params_check(&p, msg, sizeof msg) != BG_OK)
        bg_lua_error(L, "%s: %s", who, msg);
    lua_getfield(L, idx, "unsafe_dt");
    *unsafe_dt = lua_toboolean(L, -1);
    lua_pop(L, 1);
    check_dt(L, who, &p, *unsafe_dt);
    return p;
}

int bg_lua_system_new(lua_State *L)
{
    const char *who = "bagnold.system";
    int unsafe_dt;
    bg_params p = read_params(L, 1, who, &unsafe_dt);
    lsystem *u = push_empty(L);  /* before allocating: __gc copes with NULL */
    u->unsafe_dt = unsafe_dt;
    char msg[256];
    if (bg_system_create(&p, &u->s, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "%s: %s", who, msg);
    bg_system_set_threads(u->s, bg_lua_threads_for(p.N));
    if (p.phi >= BG_PHI_J && p.rate > 0 && bg_progress_verbose())
        fprintf(stderr, "bagnold: warning: %s: phi = %g is at or above jamming (phi_J = %g): "
                "the flow there is not Bagnold's (the stresses do not scale as rate^2 and "
                "a yield stress remains), so B_p and B_sigma depend on the rate\n", who, p.phi,
                BG_PHI_J);
    return 1;
}

/* bagnold.check_system{...}: true, or the error bagnold.system{...} would
 * raise, without creating anything (protocols check before any work). */
int bg_lua_system_check(lua_State *L)
{
    int unsafe_dt;
    read_params(L, 1, "bagnold.system", &unsafe_dt);
    lua_pushboolean(L, 1);
    return 1;
}

/* Raises the system's last error, prefixed with the method's name. */
static int fail(lua_State *L, bg_system *s, const char *who, bg_status st)
{
    if (st == BG_EINTERRUPT)
        return bg_lua_error(L, "interrupted");
    return bg_lua_error(L, "%s: %s", who, bg_system_error(s));
}

/* The length of a run from {strain = | time = | steps =}. */
typedef struct span {
    int64_t steps;
    double strain, time;  /* NaN where not given */
    const char *unit;     /* "strain", "time" or "steps" */
} span;

static span read_span(lua_State *L, bg_system *s, int idx, const char *who)
{
    span sp = {0, NAN, NAN, NULL};
    int given = bg_options_has(L, idx, "strain") + bg_options_has(L, idx, "time")
                + bg_options_has(L, idx, "steps");
    if (given != 1)
        bg_lua_error(L, "%s: give exactly one of 'strain', 'time' or 'steps'", who);
    bg_status st = BG_OK;
    if (bg_options_has(L, idx, "strain")) {
        sp.strain = bg_options_number(L, idx, who, "strain", 0);
        sp.unit = "strain";
        st = bg_steps_for_strain(s, sp.strain, &sp.steps);
    } else if (bg_options_has(L, idx, "time")) {
        sp.time = bg_options_number(L, idx, who, "time", 0);
        sp.unit = "time";
        st = bg_steps_for_time(s, sp.time, &sp.steps);
    } else {
        double n = bg_options_number(L, idx, who, "steps", 0);
        if (!(n >= 0 && n == floor(n) && n < 9e18))
            bg_lua_error(L, "%s: steps = %g: must be a whole number >= 0", who, n);
        sp.steps = (int64_t)n;
        sp.unit = "steps";
        sp.time = sp.steps * s->dt;
    }
    if (st != BG_OK)
        fail(L, s, who, st);
    const double seconds = (double)sp.steps * s->N * NS_PER_PARTICLE_STEP;
    if (seconds > 3600 && s->params.dt > 0 && s->dt < bg_params_default_dt(s->params.Q)
        && bg_progress_verbose())
        fprintf(stderr, "bagnold: warning: %s: %lld steps at the hand-set dt = %g (the default "
                "is %g) make some %.1f hours at %g ns per particle-step\n", who,
                (long long)sp.steps, s->dt, bg_params_default_dt(s->params.Q), seconds / 3600,
                NS_PER_PARTICLE_STEP * 1e9);
    return sp;
}

/* The steps between samples from {every = ...} in the unit of the span at
 * idx; by default 1000 samples over the span; at least 1. */
static int64_t read_every(lua_State *L, bg_system *s, int idx, const span *sp)
{
    int64_t every = sp->steps / 1000;
    if (bg_options_has(L, idx, "every")) {
        double e = bg_options_number(L, idx, "measure", "every", 0);
        if (!(e > 0))
            bg_lua_error(L, "measure: every = %g: must be > 0 (in %s)", e, sp->unit);
        bg_status se = !strcmp(sp->unit, "strain") ? bg_steps_for_strain(s, e, &every)
                       : !strcmp(sp->unit, "time") ? bg_steps_for_time(s, e, &every)
                                                   : (every = (int64_t)e, BG_OK);
        if (se != BG_OK)
            fail(L, s, "measure", se);
    }
    return every < 1 ? 1 : every;
}

/* Under bagnold run --estimate: adds a run of `steps` to the estimate
 * (bagnold.estimate) and returns 1, so that the caller does no work. */
static int estimated(lua_State *L, const bg_system *s, int64_t steps, int runs)
{
    const int top = lua_gettop(L);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    int on = lua_getfield(L, -1, "bagnold") == LUA_TTABLE
             && lua_getfield(L, -1, "estimating") == LUA_TBOOLEAN && lua_toboolean(L, -1);
    lua_settop(L, top);
    if (!on)
        return 0;
    lua_getglobal(L, "require");
    lua_pushliteral(L, "bagnold.estimate");
    lua_call(L, 1, 1);
    lua_getfield(L, -1, "add");
    lua_pushinteger(L, s->N);
    lua_pushnumber(L, s->params.phi);
    lua_pushnumber(L, s->params.Q);
    lua_pushinteger(L, (lua_Integer)steps);
    lua_pushinteger(L, runs);
    lua_call(L, 5, 0);
    lua_pop(L, 1);
    return 1;
}

static const char *const run_keys[] = {"strain", "time", "steps", NULL};

static int l_run(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    bg_options_check(L, 2, "run", run_keys);
    span sp = read_span(L, s, 2, "run");
    if (estimated(L, s, sp.steps, 0)) {
        lua_settop(L, 1);
        return 1;
    }
    bg_progress pr;
    bg_progress_begin(&pr, s, "run", sp.strain, sp.time);
    bg_status st = bg_run(s, sp.steps, bg_progress_update, &pr);
    bg_progress_end(&pr);
    if (st != BG_OK)
        return fail(L, s, "run", st);
    lua_settop(L, 1);
    return 1;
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

/* m.series: columns of the sampled time series, one array per field. */
static void push_series(lua_State *L, const bg_measurement *m)
{
    static const char *const cols[] = {"strain", "time", "Bp", "Bs", "Bp_el", "Bs_el",
                                       "Bp_kin", "Bs_kin", "Bp_dis", "Bs_dis", "Z", "W", "D",
                                       "E_el", "E_kin", "Tg", NULL};
    const double b = m->rate > 0 ? 1.0 / (m->rate * m->rate) : NAN;
    lua_createtable(L, 0, 16);
    for (int c = 0; cols[c]; c++) {
        lua_createtable(L, (int)m->nseries, 0);
        for (size_t k = 0; k < m->nseries; k++) {
            const bg_sample *x = &m->series[k];
            double v;
            switch (c) {
            case 0: v = x->strain; break;
            case 1: v = x->time; break;
            case 2: v = bg_tensor_pressure(x->total) * b; break;
            case 3: v = bg_tensor_shear(x->total) * b; break;
            case 4: v = bg_tensor_pressure(x->el) * b; break;
            case 5: v = bg_tensor_shear(x->el) * b; break;
            case 6: v = bg_tensor_pressure(x->kin) * b; break;
            case 7: v = bg_tensor_shear(x->kin) * b; break;
            case 8: v = bg_tensor_pressure(x->dis) * b; break;
            case 9: v = bg_tensor_shear(x->dis) * b; break;
            case 10: v = x->Z; break;
            case 11: v = x->W; break;
            case 12: v = x->D; break;
            case 13: v = x->E_el; break;
            case 14: v = x->E_kin; break;
            default: v = x->Tg; break;
            }
            lua_pushnumber(L, v);
            lua_rawseti(L, -2, (lua_Integer)k + 1);
        }
        lua_setfield(L, -2, cols[c]);
    }
}

void bg_lua_push_measurement(lua_State *L, const bg_measurement *m)
{
    lua_createtable(L, 0, BG_NQUANTITIES + 8);
    lua_createtable(L, 0, BG_NQUANTITIES);
    for (int q = 0; q < BG_NQUANTITIES; q++)
        set_number(L, bg_quantity_names[q], m->q[q].err);
    lua_setfield(L, -2, "err");
    for (int q = 0; q < BG_NQUANTITIES; q++)
        set_number(L, bg_quantity_names[q], m->q[q].mean);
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

static void push_measurement(lua_State *L, const bg_system *s, const bg_measurement *m)
{
    bg_lua_push_measurement(L, m);
    set_number(L, "phi", s->params.phi);
    set_number(L, "Q", s->params.Q);
    set_number(L, "dt", s->dt);
    set_number(L, "strain", s->strain);
}

static const char *const measure_keys[] = {"strain", "time", "steps", "every", "discard",
                                           "store", "name", "info", "checkpoint", "resume",
                                           "dump", NULL};
static const char *const checkpoint_keys[] = {"wall", "strain", NULL};
static const char *const dump_keys[] = {"every", "file", NULL};

/* A trajectory written while measuring: a frame every `samples` samples. */
typedef struct dumping {
    bg_trajectory *t;     /* NULL: none asked for */
    int64_t samples;
    char path[1024];
} dumping;

/* Where a measurement saves itself, and when it last did. */
typedef struct saving {
    bg_progress pr;       /* first: the progress callback takes this struct */
    const char *dir;      /* NULL: no store */
    const char *name;
    bg_attr *attrs;
    size_t nattrs;
    int finish_flags;     /* enum bg_finish_flags */
    double wall_every, strain_every, last_wall, last_strain;
    dumping dump;
} saving;

/* An info key that names one of the system's own parameters must give its
 * value: a record whose N or Q disagrees with its state would mislead. */
static void check_own(lua_State *L, const bg_system *s, const bg_attr *a)
{
    const struct { const char *name; double value; } own[] = {
        {"N", s->N}, {"phi", s->params.phi}, {"Q", s->params.Q}, {"rate", s->params.rate},
        {"ratio", s->params.ratio}, {"alpha", s->params.alpha}, {"dt", s->dt},
        {"skin", s->params.skin}, {"seed", (double)s->params.seed},
    };
    for (size_t k = 0; k < sizeof own / sizeof *own; k++)
        if (!strcmp(a->name, own[k].name) && (a->string || a->number != own[k].value))
            bg_lua_error(L, "measure: info.%s = %s disagrees with the system's %s = %.17g: "
                         "info may repeat a parameter, never change it", a->name,
                         a->string ? a->string : lua_pushfstring(L, "%f", a->number),
                         own[k].name, own[k].value);
}

/* The run's parameters from the info table at idx, as attributes, in a
 * buffer pushed on the stack; the strings stay owned by that table, which
 * lives as long as the call. */
static void read_info(lua_State *L, int idx, saving *sv, const bg_system *s)
{
    size_t n = 0;
    if (!lua_isnil(L, idx)) {
        luaL_checktype(L, idx, LUA_TTABLE);
        for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1))
            n++;
    }
    sv->attrs = lua_newuserdatauv(L, (n ? n : 1) * sizeof *sv->attrs, 0);  /* GC frees */
    sv->nattrs = 0;
    if (n == 0)
        return;
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
        bg_attr *a = &sv->attrs[sv->nattrs++];
        if (lua_type(L, -2) != LUA_TSTRING)
            bg_lua_error(L, "measure: info keys must be strings");
        a->name = (char *)lua_tostring(L, -2);
        a->string = NULL;
        a->number = 0;
        if (!strcmp(a->name, "name"))
            bg_lua_error(L, "measure: info.name is reserved (the run's name is 'name')");
        static const char *const reserved[] = {"finished", "first", "was_tracking",
                                               "bagnold_version", "bagnold_format", "dissipation",
                                               "integrator",
                                               NULL};
        for (int r = 0; reserved[r]; r++)
            if (!strcmp(a->name, reserved[r]) || !strncmp(a->name, "plan_", 5))
                bg_lua_error(L, "measure: info.%s is reserved: the store writes it", a->name);
        if (strlen(a->name) > 200)
            bg_lua_error(L, "measure: info key '%.40s...' is longer than 200 characters",
                         a->name);
        a->integer = lua_isinteger(L, -1) || lua_type(L, -1) == LUA_TBOOLEAN;
        if (lua_type(L, -1) == LUA_TNUMBER)
            a->number = lua_tonumber(L, -1);
        else if (lua_type(L, -1) == LUA_TBOOLEAN)
            a->number = lua_toboolean(L, -1);
        else if (lua_type(L, -1) == LUA_TSTRING)
            a->string = (char *)lua_tostring(L, -1);
        else
            bg_lua_error(L, "measure: info.%s must be a number, string or boolean, got %s",
                         a->name, luaL_typename(L, -1));
        check_own(L, s, a);
    }
}

static bg_status save_sample(void *user, bg_system *s, const bg_measurement *m)
{
    saving *sv = user;
    if (sv->dump.t && m->nseries % sv->dump.samples == 0) {
        bg_status st = bg_trajectory_append(sv->dump.t, s, s->error, sizeof s->error);
        if (st != BG_OK)
            return st;
    }
    if (!sv->dir)
        return BG_OK;
    double now = bg_progress_wall();
    int stop = bg_interrupted > 0;
    if (!stop && now - sv->last_wall < sv->wall_every
        && fabs(s->strain - sv->last_strain) < sv->strain_every)
        return BG_OK;
    bg_status st = bg_store_checkpoint(sv->dir, sv->name, sv->attrs, sv->nattrs, m, s,
                                       s->error, sizeof s->error);
    if (st != BG_OK)
        return st;  /* the message names the checkpoint file */
    sv->last_wall = bg_progress_wall();
    sv->last_strain = s->strain;
    if (stop) {
        snprintf(s->error, sizeof s->error, "interrupted at step %lld (checkpoint written)",
                 (long long)s->steps);
        return BG_EINTERRUPT;
    }
    return BG_OK;
}

/* d(E_el + E_kin)/dt = W - D exactly (observe.h): a measurement whose
 * mean W - D differs from the energy's change over its window by many
 * standard errors (and by more than 2% of W) is not to be trusted, most
 * often for a step too coarse. A transient passes: its energy changes. */
static void warn_balance(const bg_system *s, const bg_measurement *m)
{
    if (m->nseries < m->first + 2)
        return;
    const bg_sample *a = &m->series[m->first], *b = &m->series[m->nseries - 1];
    const double dEdt = (b->E_el + b->E_kin - a->E_el - a->E_kin) / (b->time - a->time);
    const bg_estimate W = m->q[BG_Q_W], D = m->q[BG_Q_D];
    const double r = W.mean - D.mean - dEdt;
    const double z = fabs(r) / sqrt(W.err * W.err + D.err * D.err);
    if (isfinite(z) && z > 5 && fabs(r) > 0.02 * fabs(W.mean))
        fprintf(stderr, "bagnold: warning: measure: the energy does not balance: work W = %.4g, "
                "dissipation D = %.4g, energy change dE/dt = %.4g, %.0f standard errors "
                "apart: dt = %g may be too coarse\n", W.mean, D.mean, dEdt, z, s->dt);
}

/* measure{dump = {every = STRAIN, file = PATH}}: a trajectory, its first
 * frame now, then one every `every` strain (a whole number of samples,
 * every steps each). The file defaults to DIR/trajectories/NAME.h5 with a
 * store. Its frames are held in memory until the measurement ends. */
static void open_dump(lua_State *L, int idx, bg_system *s, saving *sv, int64_t every,
                      int64_t steps, int resuming)
{
    lua_getfield(L, idx, "dump");
    const int d = lua_gettop(L);
    if (lua_isnil(L, d)) {
        lua_pop(L, 1);
        return;
    }
    bg_options_check(L, d, "measure dump", dump_keys);
    double strain = bg_options_number(L, d, "dump", "every", NAN);
    int64_t dump_steps = 0;
    if (!(strain > 0) || bg_steps_for_strain(s, strain, &dump_steps) != BG_OK)
        bg_lua_error(L, "measure: dump.every = %g: a strain > 0 is required", strain);
    sv->dump.samples = (int64_t)llround((double)dump_steps / every);
    if (sv->dump.samples < 1)
        sv->dump.samples = 1;
    const char *file = bg_options_string(L, d, "dump", "file", NULL);
    char msg[512];
    if (file) {
        snprintf(sv->dump.path, sizeof sv->dump.path, "%s", file);
    } else if (!sv->dir) {
        bg_lua_error(L, "measure: dump needs a 'file', or a store to write it in");
    } else if (bg_store_path(sv->dir, "trajectories", sv->name, sv->dump.path,
                             sizeof sv->dump.path, msg, sizeof msg) != BG_OK) {
        bg_lua_error(L, "measure: dump: %s", msg);
    }
    const double frames = (double)steps / every / sv->dump.samples + 1;
    const double bytes = frames * s->N * 32.0;
    if (bytes > 8e9)
        bg_lua_error(L, "measure: dump: %.0f frames of %d disks are %.1f GB, held in memory "
                     "until the run ends: dump less often (every)", frames, s->N, bytes / 1e9);
    if (bg_trajectory_open(sv->dump.path, s, &sv->dump.t, msg, sizeof msg) != BG_OK
        || (!resuming && bg_trajectory_append(sv->dump.t, s, msg, sizeof msg) != BG_OK)) {
        bg_trajectory_close(sv->dump.t, 0, NULL, 0);
        bg_lua_error(L, "measure: dump: %s", msg);
    }
    if (resuming && bg_progress_verbose())
        fprintf(stderr, "bagnold: warning: measure: the trajectory %s starts at step %lld, "
                "where the checkpoint left off: earlier frames went with the process\n",
                sv->dump.path, (long long)s->steps);
    lua_pop(L, 1);
}

/* Writes the trajectory, whatever became of the run: its frames up to a
 * failure are what one looks at to see why. */
static bg_status close_dump(saving *sv, char *msg, size_t len)
{
    bg_status st = bg_trajectory_close(sv->dump.t, 1, msg, len);
    sv->dump.t = NULL;
    return st;
}

static int l_measure(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    bg_options_check(L, 2, "measure", measure_keys);
    if (!(s->params.rate > 0))  /* its Bagnold coefficients would all be NaN */
        return bg_lua_error(L, "measure: the system is at rate 0, where Bagnold coefficients "
                            "(stress / rate^2) are undefined: set sys.rate, or use sys:run{} "
                            "and sys:pressure()");
    lua_settop(L, 2);
    saving sv = {0};
    sv.wall_every = CHECKPOINT_WALL;
    sv.strain_every = INFINITY;
    if (bg_options_has(L, 2, "store")) {
        lua_getfield(L, 2, "store");          /* 3 */
        sv.dir = bg_lua_check_store(L, 3, 1);
        lua_getfield(L, 2, "name");           /* 4 */
        if (lua_type(L, 4) != LUA_TSTRING)
            return bg_lua_error(L, "measure: with a store, 'name' (a string) names the run");
        sv.name = lua_tostring(L, 4);
        sv.finish_flags = bg_lua_store_finish_flags(L, 3);
        char msg[512];  /* what the store would refuse, refused before the work */
        if (bg_store_may_finish(sv.dir, sv.name, sv.finish_flags, msg, sizeof msg) != BG_OK)
            return bg_lua_error(L, "measure: %s", msg);
        lua_getfield(L, 2, "info");           /* 5 */
        read_info(L, 5, &sv, s);              /* 6: the attributes */
        lua_getfield(L, 2, "checkpoint");     /* 7 */
        if (!lua_isnil(L, 7)) {
            bg_options_check(L, 7, "measure checkpoint", checkpoint_keys);
            sv.wall_every = bg_options_number(L, 7, "checkpoint", "wall", sv.wall_every);
            sv.strain_every = bg_options_number(L, 7, "checkpoint", "strain", sv.strain_every);
            if (!(sv.wall_every >= 0) || !(sv.strain_every > 0))
                return bg_lua_error(L, "measure: checkpoint wall must be >= 0 and strain > 0");
        }
    } else if (bg_options_has(L, 2, "name") || bg_options_has(L, 2, "info")
               || bg_options_has(L, 2, "checkpoint")) {
        return bg_lua_error(L, "measure: 'name', 'info' and 'checkpoint' need a 'store'");
    }
    bg_measurement m;
    bg_status st;
    const int resuming = bg_options_has(L, 2, "resume");
    span sp = {0, NAN, NAN, NULL};
    if (!resuming) {  /* the span, once; under --estimate, counted, not run, numbers NaN */
        sp = read_span(L, s, 2, "measure");
        if (estimated(L, s, sp.steps, sv.dir != NULL)) {
            memset(&m, 0, sizeof m);
            for (int q = 0; q < BG_NQUANTITIES; q++)
                m.q[q] = (bg_estimate){NAN, NAN};
            m.rate = s->params.rate;
            m.N = s->N;
            push_measurement(L, s, &m);
            return 1;
        }
    }
    if (resuming) {
        lua_getfield(L, 2, "resume");
        const bg_measurement *p = bg_lua_check_pending(L, lua_gettop(L));
        int64_t planned = p->steps;
        if (bg_options_has(L, 2, "strain") + bg_options_has(L, 2, "time")
            + bg_options_has(L, 2, "steps") > 0) {
            sp = read_span(L, s, 2, "measure");
            if (sp.steps != planned)
                return bg_lua_error(L, "measure: the interrupted measurement was planned for "
                                    "%lld steps, not this length", (long long)planned);
            int64_t every = read_every(L, s, 2, &sp);
            if (every != p->every)  /* two sampling plans must not mix in one run */
                return bg_lua_error(L, "measure: the interrupted measurement samples every %lld "
                                    "steps, not every %lld as asked", (long long)p->every,
                                    (long long)every);
        }
        open_dump(L, 2, s, &sv, p->every, p->steps - p->done, 1);
        m = bg_lua_take_pending(L, lua_gettop(L));  /* ours now */
        bg_progress_begin(&sv.pr, s, "measure", NAN, (m.steps - m.done) * s->dt);
        sv.pr.name = sv.name;
        sv.pr.defer = sv.dir != NULL;
        sv.last_wall = bg_progress_wall();
        sv.last_strain = s->strain;
        bg_measure_opts o = {.progress = bg_progress_update,
                             .on_sample = sv.dir || sv.dump.t ? save_sample : NULL, .user = &sv};
        st = bg_measure_resume(s, &o, &m);
    } else {
        double discard = bg_options_number(L, 2, "measure", "discard", 0.5);
        if (!(discard >= 0 && discard < 1))
            return bg_lua_error(L, "measure: discard = %g: must be in [0, 1)", discard);
        int64_t every = read_every(L, s, 2, &sp);
        if (every > sp.steps)
            return bg_lua_error(L, "measure: every is longer than the run: no samples");
        open_dump(L, 2, s, &sv, every, sp.steps, 0);
        bg_progress_begin(&sv.pr, s, "measure", sp.strain, sp.time);
        sv.pr.name = sv.name;
        sv.pr.defer = sv.dir != NULL;
        sv.last_wall = bg_progress_wall();
        sv.last_strain = s->strain;
        bg_measure_opts o = {.steps = sp.steps, .every = every, .discard = discard,
                             .progress = bg_progress_update,
                             .on_sample = sv.dir || sv.dump.t ? save_sample : NULL,
                             .user = &sv};
        st = bg_measure(s, &o, &m);
    }
    bg_progress_end(&sv.pr);
    char dmsg[512];
    if (close_dump(&sv, dmsg, sizeof dmsg) != BG_OK) {
        bg_measurement_free(&m);
        return bg_lua_error(L, "measure: dump: %s", dmsg);
    }
    if (st == BG_OK && sv.dir) {
        char msg[512];
        if (bg_store_finish(sv.dir, sv.name, sv.finish_flags, sv.attrs, sv.nattrs, &m, s, msg,
                            sizeof msg) != BG_OK) {
            bg_measurement_free(&m);
            return bg_lua_error(L, "measure: saving run %s: %s", sv.name, msg);
        }
    }
    if (st != BG_OK) {
        bg_measurement_free(&m);
        return fail(L, s, "measure", st);
    }
    warn_balance(s, &m);
    push_measurement(L, s, &m);
    bg_measurement_free(&m);
    return 1;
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
        o.size = (int)bg_options_number(L, 3, "picture", "size", 800);
        if (o.size < 16 || o.size > 20000)
            return bg_lua_error(L, "picture: size = %d pixels: must be in [16, 20000]", o.size);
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
    push_tensor(L, o.total);
    lua_setfield(L, -2, "total");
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
    double *buf = lua_newuserdatauv(L, 2 * (size_t)s->N * sizeof *buf, 0);  /* freed by GC */
    double *a = buf, *b = buf + s->N;
    if (velocities)
        bg_system_state(s, NULL, NULL, a, b);
    else
        bg_system_state(s, a, b, NULL, NULL);
    push_pairs(L, s->N, a, b);
    return 1;
}

static int l_positions(lua_State *L) { return push_state(L, 0); }
static int l_velocities(lua_State *L) { return push_state(L, 1); }

static int l_diameters(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    double *d = lua_newuserdatauv(L, (size_t)s->N * sizeof *d, 0);  /* freed by GC */
    bg_system_diameters(s, d);
    lua_createtable(L, s->N, 0);
    for (int i = 0; i < s->N; i++) {
        lua_pushnumber(L, d[i]);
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
                        u->s->N, u->s->params.phi, u->s->params.Q, u->s->params.rate,
                        u->s->strain);
    return 1;
}

static const luaL_Reg methods[] = {
    {"run", l_run},
    {"measure", l_measure},
    {"pressure", l_pressure},
    {"positions", l_positions},
    {"velocities", l_velocities},
    {"diameters", l_diameters},
    {"copy", l_copy},
    {"save", l_save},
    {"picture", l_picture},
    {"close", l_close},
    {NULL, NULL},
};

static int l_index(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    const char *k = luaL_checkstring(L, 2);
    if (!strcmp(k, "N")) lua_pushinteger(L, s->N);
    else if (!strcmp(k, "phi")) lua_pushnumber(L, s->params.phi);
    else if (!strcmp(k, "L")) lua_pushnumber(L, s->box.L);
    else if (!strcmp(k, "strain")) lua_pushnumber(L, s->strain);
    else if (!strcmp(k, "time")) lua_pushnumber(L, s->time);
    else if (!strcmp(k, "steps")) lua_pushinteger(L, (lua_Integer)s->steps);
    else if (!strcmp(k, "Q")) lua_pushnumber(L, s->params.Q);
    else if (!strcmp(k, "rate")) lua_pushnumber(L, s->params.rate);
    else if (!strcmp(k, "dt")) lua_pushnumber(L, s->dt);
    else if (!strcmp(k, "seed")) lua_pushinteger(L, (lua_Integer)s->params.seed);
    else if (!strcmp(k, "ratio")) lua_pushnumber(L, s->params.ratio);
    else if (!strcmp(k, "alpha")) lua_pushnumber(L, s->params.alpha);
    else if (!strcmp(k, "threads")) lua_pushinteger(L, s->threads);
    else
        return bg_lua_push_method(L, BG_SYSTEM_META, k);
    return 1;
}

static int is_readonly(const char *k)
{
    static const char *const fields[] = {"N", "phi", "L", "strain", "time", "steps", "seed",
                                         "ratio", "alpha", NULL};
    for (int i = 0; fields[i]; i++)
        if (!strcmp(fields[i], k))
            return 1;
    return 0;
}

static int l_newindex(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    const char *k = luaL_checkstring(L, 2);
    bg_status st;
    if (!strcmp(k, "Q")) {
        bg_params q = s->params;
        q.Q = luaL_checknumber(L, 3);
        if (q.dt > 0)  /* a step set by hand may not suit the new Q */
            check_dt(L, "setting Q", &q, ((lsystem *)lua_touserdata(L, 1))->unsafe_dt);
        st = bg_system_set_Q(s, q.Q);
    }
    else if (!strcmp(k, "rate"))
        st = bg_system_set_rate(s, luaL_checknumber(L, 3));
    else if (!strcmp(k, "dt")) {
        bg_params q = s->params;
        q.dt = lua_isnil(L, 3) ? 0.0 : luaL_checknumber(L, 3);
        check_dt(L, "setting dt", &q, ((lsystem *)lua_touserdata(L, 1))->unsafe_dt);
        st = bg_system_set_dt(s, q.dt);
    }
    else if (!strcmp(k, "threads"))
        st = bg_system_set_threads(s, (int)luaL_checkinteger(L, 3));
    else
        return bg_lua_error(L, "bagnold.System field '%s' is %s", k,
                          is_readonly(k) ? "read-only" : "unknown (writable: Q, rate, dt, threads)");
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
}
