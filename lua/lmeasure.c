/* lmeasure.c — sys:run{...} and sys:measure{...}: a run's length, its
 * sampling, and what a measurement writes while it runs: the finished run
 * and its checkpoints into a results directory (store = S, name = NAME,
 * info = {...}; checkpoint = {wall = seconds, strain = ...}, by default
 * every 300 s of wall time), a trajectory (dump = {...}), and the
 * continuation of an interrupted measurement (resume = P, from
 * store:resume(NAME)). It joins the System (lsystem.c) and the Store
 * (lstore.c), which know nothing of each other's insides. */
#include "lmeasure.h"

#include <lauxlib.h>
#include <math.h>
#include <stdio.h>
#include <errno.h>
#include <string.h>
#include <unistd.h>
#include <bagnold/cadence.h>
#include "lstore.h"
#include "lsystem.h"
#include <bagnold/measure.h>
#include <bagnold/parameters.h>
#include "options.h"
#include "context.h"
#include "progress.h"
#include "printable.h"
#include <bagnold/store.h>
#include <bagnold/trajectory.h>

#define CHECKPOINT_WALL 300.0  /* seconds between checkpoints, by default */
#define NS_PER_PARTICLE_STEP 5e-9  /* a steady step on this project's machines, for warnings */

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
        sp.time = sp.steps * bg_system_dt(s);
    }
    if (st != BG_OK)
        fail(L, s, who, st);
    const double seconds = (double)sp.steps * bg_system_N(s) * NS_PER_PARTICLE_STEP;
    if (seconds > 3600 && bg_system_params(s)->dt > 0 && bg_system_dt(s) < bg_params_default_dt(bg_system_params(s)->Q)
        && bg_progress_verbose())
        bg_warn("%s: %lld steps at the hand-set dt = %g (the default "
                "is %g) make some %.1f hours at %g ns per particle-step", who,
                (long long)sp.steps, bg_system_dt(s), bg_params_default_dt(bg_system_params(s)->Q), seconds / 3600,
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
        if (!strcmp(sp->unit, "steps") && !(e == floor(e) && e < 9e18))
            bg_lua_error(L, "measure: every = %g: must be a whole number of steps", e);
        bg_status se = !strcmp(sp->unit, "strain") ? bg_steps_for_strain(s, e, &every)
                       : !strcmp(sp->unit, "time") ? bg_steps_for_time(s, e, &every)
                                                   : (every = (int64_t)e, BG_OK);
        if (se != BG_OK)
            fail(L, s, "measure", se);
        /* a sample per step is the most there can be: less than half a
         * step asked for is a slip (a unit), not rounded up in silence */
        const double step = !strcmp(sp->unit, "strain") ? bg_system_params(s)->rate * bg_system_dt(s)
                            : !strcmp(sp->unit, "time") ? bg_system_dt(s) : 1.0;
        if (e < 0.5 * step)
            bg_lua_error(L, "measure: every = %.9g %s is shorter than one step (%.6g %s): "
                         "sample at most every step", e, sp->unit, step, sp->unit);
    }
    return every < 1 ? 1 : every;
}

#define WORK_LISTENER "bagnold.on_work"  /* the registry's key of the listener */

/* bagnold.on_work(f): f(N, phi, Q, steps, runs, dt, max_steps) hears of
 * each run and measure's work under bagnold.estimating, which then does
 * none (the Lua library's bagnold.estimate listens: the bindings call up
 * to no module). */
int bg_lua_on_work(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TFUNCTION);
    lua_settop(L, 1);
    lua_setfield(L, LUA_REGISTRYINDEX, WORK_LISTENER);
    return 0;
}

/* Under bagnold run --estimate: tells the listener of a run of `steps`
 * and returns 1, so that the caller does no work. */
static int estimated(lua_State *L, const bg_system *s, int64_t steps, int runs,
                     int64_t max_steps)
{
    if (!bg_context.estimating)
        return 0;
    if (lua_getfield(L, LUA_REGISTRYINDEX, WORK_LISTENER) != LUA_TFUNCTION)
        return bg_lua_error(L, "bagnold.estimating is set but no one listens for the work "
                            "(bagnold.on_work; require \"bagnold.estimate\")");
    lua_pushinteger(L, bg_system_N(s));
    lua_pushnumber(L, bg_system_params(s)->phi);
    lua_pushnumber(L, bg_system_params(s)->Q);
    lua_pushinteger(L, (lua_Integer)steps);
    lua_pushinteger(L, runs);
    if (bg_system_dt(s) != bg_params_default_dt(bg_system_params(s)->Q))
        lua_pushnumber(L, bg_system_dt(s));  /* the calibration times this step */
    else
        lua_pushnil(L);
    lua_pushinteger(L, (lua_Integer)max_steps);
    lua_call(L, 7, 0);
    return 1;
}

static const char *const run_keys[] = {"strain", "time", "steps", NULL};

static int l_run(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    bg_options_check(L, 2, "run", run_keys);
    span sp = read_span(L, s, 2, "run");
    if (estimated(L, s, sp.steps, 0, sp.steps)) {
        lua_settop(L, 1);
        return 1;
    }
    bg_progress pr;
    bg_progress_begin(&pr, s, "run", sp.strain, sp.time);
    bg_status st = bg_advance(s, sp.steps, bg_progress_update, &pr);
    bg_progress_end(&pr);
    if (st != BG_OK)
        return fail(L, s, "run", st);
    lua_settop(L, 1);
    return 1;
}

static const char *const measure_keys[] = {"strain", "time", "steps", "every", "discard",
                                           "store", "name", "info", "checkpoint", "resume",
                                           "dump", "target", "max_strain", "quiet", NULL};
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
    bg_cadence cadence;   /* when to checkpoint */
    char msg[1024];       /* why a sample callback stopped the run (else the system says) */
    dumping dump;
    int quiet;            /* measure{quiet = true}: no warnings about the window */
} saving;

/* An info key that names one of the system's own parameters must give its
 * value: a record whose N or Q disagrees with its state would mislead. */
static void check_own(lua_State *L, const bg_system *s, const bg_attr *a)
{
    const bg_params *p = bg_system_params(s);
    const int k = bg_parameter_find(a->name);  /* as a run records it (parameters.h) */
    if (k >= 0 && bg_parameters[k].kind != BG_PARAM_NAMED && !strchr(a->name, '.')) {
        const double own = bg_parameter_recorded(p, k);
        if (a->string || a->number != own)
            bg_lua_error(L, "measure: info.%s = %s disagrees with the system's %s = %.17g: "
                         "info may repeat a parameter, never change it", a->name,
                         a->string ? a->string : lua_pushfstring(L, "%f", a->number),
                         a->name, own);
    }
    char text[BG_MIXTURE_SIZES * 52];  /* and the size mixture's text (params.h) */
    bg_mixture_format(&p->mixture, 17, text, sizeof text);
    if (!strcmp(a->name, "mixture") && (!a->string || strcmp(a->string, text)))
        bg_lua_error(L, "measure: info.mixture = %s disagrees with the system's mixture '%s': "
                     "info may repeat a parameter, never change it",
                     a->string ? a->string : "a number", text);
}

/* An info key may not be a name a record's readers take from the
 * measurement: an average, its error, or what points and tables compute. */
static void check_not_measured(lua_State *L, const char *key)
{
    static const char *const fields[] = {"theta", "series", "samples", NULL};
    int taken = bg_lua_reader_key(key);
    for (int k = 0; fields[k]; k++)
        taken |= !strcmp(key, fields[k]);
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        if (q == BG_Q_phi && !strcmp(key, "phi"))
            continue;  /* also a parameter: check_own holds it to the system's */
        const size_t n = strlen(bg_quantity_names[q]);
        taken |= !strncmp(key, bg_quantity_names[q], n)
                 && (key[n] == '\0' || !strcmp(key + n, "_err"));
    }
    if (taken)
        bg_lua_error(L, "measure: info.%s names what the run measures or its readers derive: "
                     "choose another key", key);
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
        size_t klen;
        a->name = (char *)lua_tolstring(L, -2, &klen);
        a->string = NULL;
        a->number = 0;
        if (klen == 0 || strlen(a->name) != klen)
            bg_lua_error(L, "measure: an info key is empty or holds a NUL byte");
        if (!strcmp(a->name, "name"))
            bg_lua_error(L, "measure: info.name is reserved (the run's name is 'name')");
        check_not_measured(L, a->name);
        static const char *const reserved[] = {"finished", "first", "was_tracking",
                                               "bagnold_version", "bagnold_format", "dissipation",
                                               "integrator", "dynamics",
                                               NULL};
        for (int r = 0; reserved[r]; r++)
            if (!strcmp(a->name, reserved[r]) || !strncmp(a->name, "plan_", 5))
                bg_lua_error(L, "measure: info.%s is reserved: the store writes it", a->name);
        if (strlen(a->name) > 200)
            bg_lua_error(L, "measure: info key '%.40s...' is longer than 200 characters",
                         a->name);
        a->integer = lua_isinteger(L, -1) || lua_type(L, -1) == LUA_TBOOLEAN;
        const lua_Integer limit = (lua_Integer)1 << 53;  /* what a double holds exactly */
        if (lua_isinteger(L, -1) && (lua_tointeger(L, -1) > limit
                                     || lua_tointeger(L, -1) < -limit))
            bg_lua_error(L, "measure: info.%s = %lld: a whole number of more than 53 bits, "
                         "which the run's numbers cannot hold exactly", a->name,
                         (long long)lua_tointeger(L, -1));
        size_t vlen;
        if (lua_type(L, -1) == LUA_TSTRING
            && strlen(lua_tolstring(L, -1, &vlen)) != vlen)
            bg_lua_error(L, "measure: info.%s holds a NUL byte", a->name);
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
        bg_status st = bg_trajectory_append(sv->dump.t, s, sv->msg, sizeof sv->msg);
        if (st != BG_OK)
            return st;
    }
    if (!sv->dir)
        return BG_OK;
    double now = bg_progress_wall();
    int stop = bg_context.interrupted > 0;
    if (!stop && !bg_cadence_due(&sv->cadence, now, bg_system_strain(s)))
        return BG_OK;
    bg_status st = bg_store_checkpoint(sv->dir, sv->name, sv->attrs, sv->nattrs, m, s,
                                       sv->msg, sizeof sv->msg);
    if (st != BG_OK)
        return st;  /* the message names the checkpoint file */
    bg_cadence_mark(&sv->cadence, bg_progress_wall(), bg_system_strain(s));
    if (stop) {
        snprintf(sv->msg, sizeof sv->msg, "interrupted at step %lld (checkpoint written)",
                 (long long)bg_system_steps(s));
        return BG_EINTERRUPT;
    }
    return BG_OK;
}

/* d(E_el + E_kin)/dt = W - D exactly (observe.h), plus the barostat's
 * work at constant pressure: a measurement whose mean W - D differs from
 * the energy's change over its window (less the barostat's work) by many
 * standard errors (and by more than 2% of W) is not to be trusted, most
 * often for a step too coarse. A transient passes: its energy changes. */
static void warn_balance(const bg_system *s, const bg_measurement *m)
{
    /* rate 0: an oscillation (oscillate.h), where E_kin is measured against
     * a reference that moves with the drive, and the balance has more terms */
    if (m->nseries < m->first + 2 || m->rate == 0)
        return;
    const bg_sample *a = &m->series[m->first], *b = &m->series[m->nseries - 1];
    const double dEdt = (b->E_el + b->E_kin - a->E_el - a->E_kin - (b->W_box - a->W_box))
                        / (b->time - a->time);
    const bg_estimate W = m->q[BG_Q_W], D = m->q[BG_Q_D];
    const double r = W.mean - D.mean - dEdt;
    const double z = fabs(r) / sqrt(W.err * W.err + D.err * D.err);
    if (isfinite(z) && z > 5 && fabs(r) > 0.02 * fabs(W.mean))
        bg_warn("measure: the energy does not balance: work W = %.4g, "
                "dissipation D = %.4g, energy change dE/dt = %.4g, %.0f standard errors "
                "apart: dt = %g may be too coarse", W.mean, D.mean, dEdt, z, bg_system_dt(s));
}

/* A run the detector finds still relaxing at its end, or whose targets
 * were not reached, is said so, by name: its numbers are not a steady
 * state's, or not as precise as asked. */
static void warn_window(const bg_system *s, const saving *sv, const bg_measurement *m)
{
    char who[300];
    if (sv->name)
        snprintf(who, sizeof who, "run %s", sv->name);
    else
        snprintf(who, sizeof who, "the run at phi = %g, Q = %g, rate = %g",
                 bg_system_params(s)->phi, bg_system_params(s)->Q, m->rate);
    if (m->discard < 0 && m->q[BG_Q_steady].mean == 0)  /* the paper's protocol only records it */
        bg_warn("measure: %s is not steady (the detected transient "
                "takes more than %.0f%% of the strain %g, or the window's halves differ by "
                "more than %g errors): run longer", who, 100 * BG_STEADY_MAX_TRANSIENT,
                m->q[BG_Q_measured].mean, BG_STEADY_MAX_DRIFT);
    /* the block error rests on the levels with BG_MIN_BLOCKS blocks or
     * more, and is known only where the longest of them are uncorrelated
     * (stats.h): otherwise it is NaN, and said so here */
    static const bg_quantity named[] = {BG_Q_Bp, BG_Q_Bs, BG_Q_mu, BG_Q_Z, BG_Q_tau_dur};
    char unknown[128] = "";
    for (size_t k = 0; k < sizeof named / sizeof *named; k++)
        if (isfinite(m->q[named[k]].mean) && isnan(m->q[named[k]].err))
            snprintf(unknown + strlen(unknown), sizeof unknown - strlen(unknown), "%s%s",
                     unknown[0] ? ", " : "", bg_quantity_names[named[k]]);
    if (m->used < BG_MIN_BLOCKS && bg_progress_verbose())
        bg_warn("measure: %s keeps %lld samples, fewer than %d: its "
                "errors are unknown (NaN); sample more often (every) or measure longer", who,
                (long long)m->used, BG_MIN_BLOCKS);
    else if (unknown[0] && bg_progress_verbose())
        bg_warn("measure: %s: the window (%.3g strain) is too short "
                "for its samples' correlations, and the errors of %s are unknown (NaN): "
                "measure longer", who, m->q[BG_Q_measured].mean - m->q[BG_Q_discarded].mean,
                unknown);
    if (m->q[BG_Q_target_met].mean == 0)
        bg_warn("measure: %s did not reach its target errors in the "
                "%g strain max_strain allowed: run longer", who, m->q[BG_Q_measured].mean);
}

/* Whether the directory of path can be written (a wrong directory must
 * show at the start, not as the first frame fails). */
static int writable_dir_of(const char *path)
{
    char dir[1100];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (!slash)
        return access(".", W_OK) == 0;
    *slash = '\0';
    return access(dir[0] ? dir : "/", W_OK) == 0;
}

/* measure{dump = {every = STRAIN, file = PATH}}: a trajectory, its first
 * frame now, then one every `every` strain (a whole number of samples,
 * every steps each; a warning when that is not `every`). The file
 * defaults to DIR/trajectories/NAME.h5 with a store. Each frame is on the
 * disk as soon as it is made; a resumed measurement appends to the file. */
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
    /* frames come with samples: an every between two whole numbers of them is said */
    const double actual = (double)(sv->dump.samples * every) * bg_system_dt(s)
                          * bg_system_params(s)->rate;
    if (sv->dump.samples * every != dump_steps && fabs(actual - strain) > 1e-9 * strain
        && bg_progress_verbose() && !resuming)
        bg_warn("measure: dump.every = %g is not a whole number of "
                "samples (every %lld steps): a frame every %lld samples, strain %.6g; give "
                "measure's every a divisor of it to have it exactly", strain,
                (long long)every, (long long)sv->dump.samples, actual);
    const char *file = bg_options_string(L, d, "dump", "file", NULL);
    char msg[512];
    if (file && strlen(file) >= sizeof sv->dump.path)
        bg_lua_error(L, "measure: dump.file is longer than %zu characters",
                     sizeof sv->dump.path - 1);
    if (file) {
        snprintf(sv->dump.path, sizeof sv->dump.path, "%s", file);
    } else if (!sv->dir) {
        bg_lua_error(L, "measure: dump needs a 'file', or a store to write it in");
    } else if (bg_store_path(sv->dir, "trajectories", sv->name ? sv->name : "", sv->dump.path,
                             sizeof sv->dump.path, msg, sizeof msg) != BG_OK) {
        bg_lua_error(L, "measure: dump: %s", msg);
    }
    if (!writable_dir_of(sv->dump.path))  /* said now, not at the first frame */
        bg_lua_error(L, "measure: dump: cannot write %s (%s)", sv->dump.path, strerror(errno));
    /* positions that bagnold export and read_frames read back whole: at most 1 GB */
    const double frames = (double)steps / every / sv->dump.samples + 1;
    const double bytes = frames * bg_system_N(s) * 16.0;
    if (bytes > 1e9)
        bg_lua_error(L, "measure: dump: %.0f frames of %d disks make positions of %.1f GB; "
                     "at most 1 GB: dump less often (every)", frames, bg_system_N(s),
                     bytes / 1e9);
    /* a resumed run appends to its trajectory, after the frames up to its checkpoint */
    bg_status st = resuming ? bg_trajectory_continue(sv->dump.path, s, &sv->dump.t, msg, sizeof msg)
                            : bg_trajectory_open(sv->dump.path, s, &sv->dump.t, msg, sizeof msg);
    if (st != BG_OK || (bg_trajectory_frames(sv->dump.t) == 0
                        && bg_trajectory_append(sv->dump.t, s, msg, sizeof msg) != BG_OK)) {
        bg_trajectory_close(sv->dump.t, 0, NULL, 0);
        sv->dump.t = NULL;
        bg_lua_error(L, "measure: dump: %s", msg);
    }
    lua_pop(L, 1);
}

/* Closes the trajectory, whatever became of the run: its frames up to a
 * failure are what one looks at to see why. */
static bg_status close_dump(saving *sv, char *msg, size_t len)
{
    bg_status st = bg_trajectory_close(sv->dump.t, 1, msg, len);
    sv->dump.t = NULL;
    return st;
}

/* The options of a measurement that writes into a store: store, name,
 * info and checkpoint, at stack slots 3 to 7 (left there: info's strings
 * and the attributes live as long as the call). */
static void read_store(lua_State *L, bg_system *s, saving *sv)
{
    double wall_every = CHECKPOINT_WALL, strain_every = INFINITY;
    if (!bg_options_has(L, 2, "store")) {
        if (bg_options_has(L, 2, "name") || bg_options_has(L, 2, "info")
            || bg_options_has(L, 2, "checkpoint"))
            bg_lua_error(L, "measure: 'name', 'info' and 'checkpoint' need a 'store'");
        return;
    }
    lua_getfield(L, 2, "store");          /* 3 */
    sv->dir = bg_lua_check_store(L, 3, 1);
    lua_getfield(L, 2, "name");           /* 4 */
    if (lua_type(L, 4) != LUA_TSTRING)
        bg_lua_error(L, "measure: with a store, 'name' (a string) names the run");
    sv->name = lua_tostring(L, 4);
    sv->finish_flags = bg_lua_store_finish_flags(L, 3);
    char msg[512];  /* what the store would refuse, refused before the work */
    if (bg_store_may_finish(sv->dir, sv->name, sv->finish_flags, msg, sizeof msg) != BG_OK)
        bg_lua_error(L, "measure: %s", msg);
    lua_getfield(L, 2, "info");           /* 5 */
    read_info(L, 5, sv, s);               /* 6: the attributes */
    lua_getfield(L, 2, "checkpoint");     /* 7 */
    if (!lua_isnil(L, 7)) {
        bg_options_check(L, 7, "measure checkpoint", checkpoint_keys);
        wall_every = bg_options_number(L, 7, "checkpoint", "wall", wall_every);
        strain_every = bg_options_number(L, 7, "checkpoint", "strain", strain_every);
        if (!(wall_every >= 0) || !(strain_every > 0))
            bg_lua_error(L, "measure: checkpoint wall must be >= 0 and strain > 0");
    }
    sv->cadence = bg_cadence_start(wall_every, strain_every, 0, 0);
}

/* The progress line, the cadence's clock and the sample callback, as a
 * run of `time` (or strain) starts. */
static bg_measure_opts begin(bg_system *s, saving *sv, double strain, double time)
{
    bg_progress_begin(&sv->pr, s, "measure", strain, time);
    sv->pr.name = sv->name;
    sv->pr.defer = sv->dir != NULL;
    bg_cadence_mark(&sv->cadence, bg_progress_wall(), bg_system_strain(s));
    return (bg_measure_opts){.progress = bg_progress_update,
                             .on_sample = sv->dir || sv->dump.t ? save_sample : NULL,
                             .user = sv};
}

/* measure{resume = P, ...}: the interrupted measurement P continued; a
 * length or sampling given must be P's own. */
static bg_status measure_resumed(lua_State *L, bg_system *s, saving *sv, bg_measurement *m)
{
    lua_getfield(L, 2, "resume");
    const bg_measurement *p = bg_lua_check_pending(L, lua_gettop(L));
    if (bg_options_has(L, 2, "strain") + bg_options_has(L, 2, "time")
        + bg_options_has(L, 2, "steps") > 0) {
        span sp = read_span(L, s, 2, "measure");
        const int64_t planned = p->chunk > 0 ? p->chunk : p->steps;  /* a chunk, with targets */
        if ((p->chunk > 0 ? sp.steps / p->every * p->every : sp.steps) != planned) {
            /* said in the unit the script gave, with the length it was started with */
            const double dt = bg_system_dt(s), rate = bg_system_params(s)->rate;
            const double scale = !strcmp(sp.unit, "strain") ? dt * rate
                                 : !strcmp(sp.unit, "time") ? dt : 1.0;
            bg_lua_error(L, "measure: the interrupted measurement was started with %s = %.10g "
                         "(%lld steps%s), not the %s = %.10g asked: resume with the length it "
                         "was started with, or remove its checkpoint to start it afresh",
                         sp.unit, (double)planned * scale, (long long)planned,
                         p->chunk > 0 ? ", a chunk of its target's" : "", sp.unit,
                         (double)sp.steps * scale);
        }
        int64_t every = read_every(L, s, 2, &sp);
        if (every != p->every)  /* two sampling plans must not mix in one run */
            bg_lua_error(L, "measure: the interrupted measurement samples every %lld steps, "
                         "not every %lld as asked", (long long)p->every, (long long)every);
    }
    open_dump(L, 2, s, sv, p->every, p->steps - p->done, 1);
    *m = bg_lua_take_pending(L, lua_gettop(L));  /* ours now */
    bg_measure_opts o = begin(s, sv, NAN, (m->steps - m->done) * bg_system_dt(s));
    sv->pr.done0 = m->steps > 0 ? (double)m->done / m->steps : 0.0;  /* the checkpoint's */
    return bg_measure_resume(s, &o, m);
}

/* A discard at idx (F, "auto" or nil) as the core takes it: the fraction,
 * BG_DISCARD_AUTO or BG_DISCARD_DEFAULT, checked (bg_measure_check_discard);
 * NAN and a message in msg where it is none. */
static double to_discard(lua_State *L, int idx, char *msg, size_t len)
{
    const int type = lua_type(L, idx);
    double d = type == LUA_TNIL ? BG_DISCARD_DEFAULT
               : type == LUA_TNUMBER ? lua_tonumber(L, idx)
               : type == LUA_TSTRING && !strcmp(lua_tostring(L, idx), "auto") ? BG_DISCARD_AUTO
               : NAN;
    if (d != d || (type == LUA_TNUMBER && !(d >= 0 && d < 1))) {  /* -1 is "auto"'s, not a number's */
        snprintf(msg, len, "discard = %s: must be a fraction in [0, 1) or \"auto\"",
                 luaL_tolstring(L, idx, NULL));
        lua_pop(L, 1);
        return NAN;
    }
    return bg_measure_check_discard(d, msg, len) == BG_OK ? d : NAN;
}

/* measure{discard = F | "auto"}: the fraction, or BG_DISCARD_AUTO. */
static double read_discard(lua_State *L)
{
    char msg[256];
    lua_getfield(L, 2, "discard");
    const double d = to_discard(L, -1, msg, sizeof msg);
    lua_pop(L, 1);
    if (d != d)
        bg_lua_error(L, "measure: %s", msg);
    return d;
}

/* bagnold.check_discard(d): true and the fraction the core takes (-1 for
 * "auto"), or false and the message: the one check, for protocols that
 * check their options before any work. */
int bg_lua_check_discard(lua_State *L)
{
    char msg[256];
    const double d = to_discard(L, 1, msg, sizeof msg);
    if (d != d) {
        lua_pushboolean(L, 0);
        lua_pushstring(L, msg);
        return 2;
    }
    lua_pushboolean(L, 1);
    lua_pushnumber(L, d);
    return 2;
}

/* measure{target = {Q = error, ...}, max_strain = M}: the errors per
 * quantity in target[] (NaN where none), the most steps in *max_steps;
 * returns 0 without a target. */
static int read_target(lua_State *L, bg_system *s, double *target, int64_t *max_steps)
{
    const int has = bg_options_has(L, 2, "target");
    if (has != bg_options_has(L, 2, "max_strain"))
        bg_lua_error(L, "measure: 'target' and 'max_strain' go together: the errors to "
                     "reach, and the strain at which to give up");
    if (!has)
        return 0;
    lua_getfield(L, 2, "target");
    const int t = lua_gettop(L);
    luaL_checktype(L, t, LUA_TTABLE);
    for (int q = 0; q < BG_NQUANTITIES; q++)
        target[q] = NAN;
    int n = 0;
    for (lua_pushnil(L); lua_next(L, t); lua_pop(L, 1)) {
        int q = 0;
        while (q < BG_Q_FIRST_WINDOW && (lua_type(L, -2) != LUA_TSTRING
                                         || strcmp(lua_tostring(L, -2), bg_quantity_names[q])))
            q++;
        if (q == BG_Q_FIRST_WINDOW)
            bg_lua_error(L, "measure: target.%s: no such quantity (a target names one of "
                         "bagnold.quantities, as Bp, Bs, mu, Z)", luaL_tolstring(L, -2, NULL));
        if (!lua_isnumber(L, -1) || !(lua_tonumber(L, -1) > 0))
            bg_lua_error(L, "measure: target.%s must be a number > 0", bg_quantity_names[q]);
        target[q] = lua_tonumber(L, -1);
        n++;
    }
    lua_pop(L, 1);
    if (n == 0)
        bg_lua_error(L, "measure: target names no quantity");
    double max_strain = bg_options_number(L, 2, "measure", "max_strain", 0);
    if (!(max_strain >= 0 && isfinite(max_strain))) {  /* named as the option it is */
        char v[32];
        snprintf(v, sizeof v, isnan(max_strain) ? "NaN" : "%g", max_strain);
        bg_lua_error(L, "measure: max_strain = %s: must be finite and >= 0", v);
    }
    bg_status st = bg_steps_for_strain(s, max_strain, max_steps);
    if (st != BG_OK)
        fail(L, s, "measure", st);
    return 1;
}

/* measure{strain = | time = | steps =, every, discard, target, max_strain}:
 * a new measurement. */
static bg_status measure_new(lua_State *L, bg_system *s, saving *sv, const span *sp,
                             bg_measurement *m)
{
    const double discard = read_discard(L);
    double target[BG_NQUANTITIES];
    int64_t max_steps = 0;
    const int targeted = read_target(L, s, target, &max_steps);
    int64_t every = read_every(L, s, 2, sp);
    /* one sample has no interval to say what strain it stands for (its
     * window's discard and measured strain were NaN), nor an error */
    if (every > sp->steps / 2)
        bg_lua_error(L, "measure: every %lld steps gives %lld sample%s in a run of %lld steps; "
                     "a window needs at least 2: sample more often (every) or measure longer",
                     (long long)every, (long long)(sp->steps / every),
                     sp->steps / every == 1 ? "" : "s", (long long)sp->steps);
    open_dump(L, 2, s, sv, every, sp->steps, 0);
    bg_measure_opts o = begin(s, sv, sp->strain, sp->time);
    o.steps = sp->steps;
    o.every = every;
    o.discard = discard;
    o.target = targeted ? target : NULL;
    o.max_steps = max_steps;
    return bg_measure(s, &o, m);
}

/* The end of a measurement, however it went: the trajectory written, the
 * finished run stored, and the measurement pushed (or the error raised). */
static int measure_end(lua_State *L, bg_system *s, saving *sv, bg_measurement *m,
                       bg_status st)
{
    bg_progress_end(&sv->pr);
    char msg[512];
    if (st == BG_OK && sv->dir
        && bg_store_finish(sv->dir, sv->name, sv->finish_flags, sv->attrs, sv->nattrs, m, s,
                           msg, sizeof msg) != BG_OK) {
        close_dump(sv, msg, sizeof msg);
        bg_measurement_free(m);
        return bg_lua_error(L, "measure: saving run %s: %s", sv->name, msg);
    }
    /* the trajectory after the run: a dump that cannot be written costs no result */
    if (close_dump(sv, msg, sizeof msg) != BG_OK)
        bg_warn("measure: the trajectory was not written: %s", msg);
    if (st != BG_OK) {
        bg_measurement_free(m);
        if (sv->msg[0] && st != BG_EINTERRUPT)
            return bg_lua_error(L, "measure: %s", sv->msg);
        return fail(L, s, "measure", st);
    }
    if (!sv->quiet) {  /* a timing's measurement (bagnold.estimate) has no reader to warn */
        warn_balance(s, m);
        warn_window(s, sv, m);
    }
    bg_lua_push_system_measurement(L, s, m);
    bg_measurement_free(m);
    return 1;
}

int bg_lua_measure_with(lua_State *L, bg_system *s, double time, bg_lua_measure_fn run,
                        void *ctx)
{
    lua_settop(L, 2);
    saving sv = {0};
    read_store(L, s, &sv);
    bg_measurement m;
    bg_measure_opts o = begin(s, &sv, NAN, time);
    /* a drive of its own (oscillate) writes no checkpoint at a sample, so
     * a stop is taken at once: its finished runs stay, this one is redone
     * (amplitude_sweep ran every amplitude to its end after a SIGTERM) */
    sv.pr.defer = 0;
    bg_status st = run(s, o.progress, o.user, ctx, &m);
    return measure_end(L, s, &sv, &m, st);
}

static int l_measure(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    bg_options_check(L, 2, "measure", measure_keys);
    if (bg_system_params(s)->walls != BG_WALLS_NONE)
        return bg_lua_error(L, "measure: a flow between walls has no shear rate of its box to "
                            "scale by; measure its profile: sys:layers{bins} now, or "
                            "require(\"bagnold.profile\").measure(sys, {time, every, bins})");
    if (!(bg_system_params(s)->rate > 0))  /* its Bagnold coefficients would all be NaN */
        return bg_lua_error(L, "measure: the system is at rate 0, where Bagnold coefficients "
                            "(stress / rate^2) are undefined: set sys.rate, or use sys:run{} "
                            "and sys:pressure()");
    lua_settop(L, 2);
    saving sv = {0};
    read_store(L, s, &sv);
    if (lua_getfield(L, 2, "quiet") != LUA_TNIL && !lua_isboolean(L, -1))
        return bg_lua_error(L, "measure: quiet must be true or false");
    sv.quiet = lua_toboolean(L, -1);
    lua_pop(L, 1);
    bg_measurement m;
    if (bg_options_has(L, 2, "resume")) {
        bg_status st = measure_resumed(L, s, &sv, &m);
        return measure_end(L, s, &sv, &m, st);
    }
    span sp = read_span(L, s, 2, "measure");
    double target[BG_NQUANTITIES];
    int64_t max_steps = sp.steps;
    read_target(L, s, target, &max_steps);
    if (estimated(L, s, sp.steps, sv.dir != NULL, max_steps)) {  /* --estimate: numbers NaN */
        memset(&m, 0, sizeof m);
        for (int q = 0; q < BG_NQUANTITIES; q++)
            m.q[q] = (bg_estimate){NAN, NAN};
        m.rate = bg_system_params(s)->rate;
        m.N = bg_system_N(s);
        bg_lua_push_system_measurement(L, s, &m);
        return 1;
    }
    bg_status st = measure_new(L, s, &sv, &sp, &m);
    return measure_end(L, s, &sv, &m, st);
}


static const luaL_Reg methods[] = {
    {"run", l_run},
    {"measure", l_measure},
    {NULL, NULL},
};

void bg_lua_open_measure(lua_State *L)
{
    bg_lua_add_methods(L, BG_SYSTEM_META, methods);
    static const char *const fields[] = {"target_met", NULL};  /* known only with targets */
    bg_lua_record_fields(L, fields);
}
