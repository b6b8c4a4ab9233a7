/* lbagnold.c — the module table: bagnold.system, bagnold.collide,
 * bagnold.average, bagnold.combine, bagnold.version. */
#include "lbagnold.h"

#include <lauxlib.h>
#include <math.h>
#include <string.h>
#include <bagnold/collide.h>
#include "context.h"
#include "embedded.h"
#include "lfit.h"
#include "log.h"
#include "lmeasure.h"
#include <bagnold/measure.h>
#include "llayers.h"
#include "loscillate.h"
#include "lparallel.h"
#include "lprofile.h"
#include "lstore.h"
#include "lsystem.h"
#include "options.h"
#include "printable.h"
#include "progress.h"
#include <bagnold/params.h>
#include <bagnold/parameters.h>
#include <bagnold/stats.h>

static const char *const collide_keys[] = {"pair", "Q", "dt", "ratio", "alpha", NULL};

/* bagnold.collide{pair = "ss"|"sb"|"bb", Q = q, dt = nil} */
static int l_collide(lua_State *L)
{
    const char *who = "bagnold.collide";
    bg_options_check(L, 1, who, collide_keys);
    const char *pair = bg_options_string(L, 1, who, "pair", "ss");
    double ratio = bg_options_number(L, 1, who, "ratio", 1.4);
    double Q = bg_options_number(L, 1, who, "Q", 1.0);
    double dt = bg_options_number(L, 1, who, "dt", 0.0);
    double alpha = bg_options_number(L, 1, who, "alpha", 2.0);
    if (!(ratio >= 1 && ratio <= 10))  /* checked for every pair: a typo is never ignored */
        return bg_lua_error(L, "%s: ratio = %g: the diameter ratio must be in [1, 10]", who, ratio);
    double d1, d2;
    if (!strcmp(pair, "ss")) d1 = 1, d2 = 1;
    else if (!strcmp(pair, "sb")) d1 = 1, d2 = ratio;
    else if (!strcmp(pair, "bb")) d1 = ratio, d2 = ratio;
    else return bg_lua_error(L, "%s: pair = '%s': must be \"ss\", \"sb\" or \"bb\"", who, pair);
    if (!(Q > 0))
        return bg_lua_error(L, "%s: Q = %g: must be > 0", who, Q);
    if (bg_options_has(L, 1, "dt") && !(dt > 0))
        return bg_lua_error(L, "%s: dt = %g: must be > 0", who, dt);
    if (isinf(Q) && dt == 0)
        return bg_lua_error(L, "%s: Q = inf has no default time step: give dt", who);
    bg_collision c;
    char msg[256];
    if (bg_collide(d1, d2, Q, dt, alpha, &c, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "%s: %s", who, msg);
    lua_createtable(L, 0, 5);
    lua_pushnumber(L, c.e);
    lua_setfield(L, -2, "e");
    lua_pushnumber(L, c.duration);
    lua_setfield(L, -2, "duration");
    if (alpha == 2.0) {
        lua_pushnumber(L, bg_collide_restitution(d1, d2, Q));
        lua_setfield(L, -2, "e_exact");
        lua_pushnumber(L, bg_collide_duration(d1, d2, Q));
        lua_setfield(L, -2, "duration_exact");
    }
    lua_pushnumber(L, dt > 0 ? dt : bg_params_default_dt(Q));
    lua_setfield(L, -2, "dt");
    return 1;
}

/* bagnold.combine(means, errors) -> mean, error of independent runs */
static int l_combine(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, 2, LUA_TTABLE);
    lua_Integer n = luaL_len(L, 1);
    if (luaL_len(L, 2) != n)
        return bg_lua_error(L, "bagnold.combine: %d means but %d errors", (int)n,
                          (int)luaL_len(L, 2));
    double *buf = lua_newuserdatauv(L, 2 * (size_t)(n ? n : 1) * sizeof *buf, 0);
    for (lua_Integer k = 0; k < n; k++) {
        lua_geti(L, 1, k + 1);
        lua_geti(L, 2, k + 1);
        buf[k] = luaL_checknumber(L, -2);
        buf[n + k] = luaL_checknumber(L, -1);
        lua_pop(L, 2);
    }
    double mean, err;
    bg_stats_combine(buf, buf + n, (size_t)n, &mean, &err);
    lua_pushnumber(L, mean);
    lua_pushnumber(L, err);
    return 2;
}

/* bagnold.default_dt(Q): the paper's step min(0.5/Q, 0.1, 0.2 Q), that of
 * a system created without dt */
static int l_default_dt(lua_State *L)
{
    double Q = luaL_checknumber(L, 1);
    if (!(Q > 0))
        return bg_lua_error(L, "bagnold.default_dt: Q = %g: must be > 0", Q);
    lua_pushnumber(L, bg_params_default_dt(Q));
    return 1;
}

/* bagnold.accurate_dt(Q [, ratio]): the accurate step (timestep.c), that of
 * a system created with dt = "accurate" */
static int l_accurate_dt(lua_State *L)
{
    bg_params p;
    bg_params_init(&p);
    p.Q = luaL_checknumber(L, 1);
    p.ratio = luaL_optnumber(L, 2, p.ratio);
    if (!(p.Q > 0) || isinf(p.Q))
        return bg_lua_error(L, "bagnold.accurate_dt: Q = %g: must be > 0 and finite", p.Q);
    if (!(p.ratio >= 1.0 && p.ratio <= 10.0))
        return bg_lua_error(L, "bagnold.accurate_dt: ratio = %g: must be in [1, 10]", p.ratio);
    lua_pushnumber(L, bg_params_accurate_dt(&p));
    return 1;
}

/* bagnold.type(x): "system", "closed system", "store", "closed store" or
 * nil, as io.type tells files */
static int l_type(lua_State *L)
{
    luaL_checkany(L, 1);
    if (luaL_testudata(L, 1, BG_SYSTEM_META))
        lua_pushstring(L, bg_lua_system_open(L, 1) ? "system" : "closed system");
    else if (luaL_testudata(L, 1, BG_STORE_META))
        lua_pushstring(L, bg_lua_store_open(L, 1) ? "store" : "closed store");
    else
        lua_pushnil(L);
    return 1;
}

/* bagnold.clock(): seconds on a monotonic wall clock (os.clock counts the
 * CPU time of this process alone, os.time whole seconds). */
static int l_clock(lua_State *L)
{
    lua_pushnumber(L, bg_progress_wall());
    return 1;
}

/* Starts the log (log.h) at path, on rank 0 alone under MPI, with the
 * parameters bagnold.args has read, if it has. */
static void start_log(lua_State *L, const char *path)
{
    lua_getfield(L, LUA_REGISTRYINDEX, "bagnold.parameters");
    int rank = 0;
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    if (lua_getfield(L, -1, "bagnold") == LUA_TTABLE
        && lua_getfield(L, -1, "parallel") == LUA_TTABLE
        && lua_getfield(L, -1, "rank") == LUA_TNUMBER)
        rank = (int)lua_tointeger(L, -1);
    lua_settop(L, lua_gettop(L) - 4);  /* the parameters stay */
    if (rank > 0)
        return;
    char msg[1200];
    if (bg_log_start(path, msg, sizeof msg) != 0)
        bg_lua_error(L, "log: %s", msg);
    bg_progress_redirected();
    if (lua_istable(L, -1))
        bg_log_parameters(L, -1);
    lua_pop(L, 1);
}

/* bagnold.log(path): from here on, what the terminal shows is kept in
 * path too (bagnold run --log, from a script). */
static int l_log(lua_State *L)
{
    start_log(L, luaL_checkstring(L, 1));
    return 0;
}

static int l_args(lua_State *L);

/* bagnold.line_start(): what a line to stderr starts with, so that it does
 * not run into a progress bar on the terminal ("\r\033[K" there, else ""). */
static int l_line_start(lua_State *L)
{
    lua_pushstring(L, bg_progress_line_start());
    return 1;
}

static const luaL_Reg functions[] = {
    {"clock", l_clock},
    {"log", l_log},
    {"line_start", l_line_start},
    {"type", l_type},
    {"check_system", bg_lua_system_check},
    {"record_fields", bg_lua_declare_record_fields},
    {"args", l_args},
    {"default_dt", l_default_dt},
    {"accurate_dt", l_accurate_dt},
    {"system", bg_lua_system_new},
    {"collide", l_collide},
    {"combine", l_combine},
    {"printable", bg_lua_printable},
    {"check_discard", bg_lua_check_discard},
    {"on_work", bg_lua_on_work},
    {NULL, NULL},
};

static void preload_embedded(lua_State *L);

/* bagnold.parameters, the names of the table of parameters in order
 * (parameters.h), and bagnold.parameter, each row by name: its option,
 * unit, doc, default (a name for a law or dynamics; 0 where `zero` says
 * what it means), range, and whether it is a point's coordinate or part
 * of the model. */
static void push_parameters(lua_State *L)
{
    lua_createtable(L, bg_nparameters, 0);
    for (int k = 0; k < bg_nparameters; k++) {
        lua_pushstring(L, bg_parameters[k].name);
        lua_rawseti(L, -2, k + 1);
    }
    lua_setfield(L, -2, "parameters");
    lua_createtable(L, 0, bg_nparameters);
    for (int k = 0; k < bg_nparameters; k++) {
        const bg_parameter *r = &bg_parameters[k];
        char range[128];
        lua_createtable(L, 0, 8);
        lua_pushstring(L, r->option);
        lua_setfield(L, -2, "option");
        lua_pushstring(L, r->unit);
        lua_setfield(L, -2, "unit");
        lua_pushstring(L, r->meaning);
        lua_setfield(L, -2, "doc");
        if (r->kind == BG_PARAM_NAMED)
            lua_pushstring(L, r->name_of((int)r->fallback));
        else if (r->kind == BG_PARAM_REAL)
            lua_pushnumber(L, r->fallback);
        else
            lua_pushinteger(L, (lua_Integer)r->fallback);
        lua_setfield(L, -2, "default");
        if (r->zero) {
            lua_pushstring(L, r->zero);
            lua_setfield(L, -2, "zero");
        }
        lua_pushstring(L, bg_parameter_range(k, range, sizeof range));
        lua_setfield(L, -2, "range");
        lua_pushboolean(L, (r->flags & BG_PARAM_POINT) != 0);
        lua_setfield(L, -2, "point");
        lua_pushboolean(L, (r->flags & BG_PARAM_MODEL) != 0);
        lua_setfield(L, -2, "model");
        lua_setfield(L, -2, r->name);
    }
    lua_setfield(L, -2, "parameter");
}

/* The module's view of the run context (context.h): bagnold.resuming,
 * bagnold.estimating and bagnold.verbose read it; assigning the first two
 * sets it (a test resuming by hand, the estimate's own calibration). */
static int module_index(lua_State *L)
{
    const char *k = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : NULL;
    if (k && !strcmp(k, "resuming"))
        lua_pushboolean(L, bg_context.resuming);
    else if (k && !strcmp(k, "estimating"))
        lua_pushboolean(L, bg_context.estimating);
    else if (k && !strcmp(k, "verbose"))  /* false under --quiet */
        lua_pushboolean(L, !bg_context.quiet);
    else
        lua_pushnil(L);
    return 1;
}

static int module_newindex(lua_State *L)
{
    const char *k = lua_type(L, 2) == LUA_TSTRING ? lua_tostring(L, 2) : NULL;
    if (k && !strcmp(k, "resuming"))
        bg_context.resuming = lua_toboolean(L, 3);
    else if (k && !strcmp(k, "estimating"))
        bg_context.estimating = lua_toboolean(L, 3);
    else if (k && !strcmp(k, "verbose"))
        return bg_lua_error(L, "bagnold.verbose is read-only (bagnold run --quiet sets it)");
    else
        lua_rawset(L, 1);
    return 0;
}

/* The one opener, for bagnold run and for require "bagnold" in a stock
 * lua5.4 alike; it also makes the embedded protocol library requirable. */
int luaopen_bagnold(lua_State *L)
{
    preload_embedded(L);
    bg_lua_open_system(L);
    bg_lua_open_measure(L);  /* its run and measure methods */
    bg_lua_open_oscillate(L);  /* and oscillate */
    bg_lua_open_layers(L);     /* and layers */
    luaL_newlib(L, functions);
    bg_lua_open_average(L);
    bg_lua_open_store(L);
    bg_lua_open_profile(L);
    bg_lua_open_parallel(L);
    bg_lua_open_fit(L);
    lua_pushliteral(L, BG_VERSION);
    lua_setfield(L, -2, "version");
    lua_createtable(L, BG_NQUANTITIES, 0);  /* the names measure returns, in order */
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        lua_pushstring(L, bg_quantity_names[q]);
        lua_rawseti(L, -2, q + 1);
    }
    lua_setfield(L, -2, "quantities");
    lua_createtable(L, 0, BG_NQUANTITIES);  /* their units and docs, by name */
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        lua_createtable(L, 0, 2);
        lua_pushstring(L, bg_quantity_units[q]);
        lua_setfield(L, -2, "unit");
        lua_pushstring(L, bg_quantity_docs[q]);
        lua_setfield(L, -2, "doc");
        lua_setfield(L, -2, bg_quantity_names[q]);
    }
    lua_setfield(L, -2, "quantity");
    push_parameters(L);
    lua_createtable(L, 0, 2);
    lua_pushcfunction(L, module_index);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, module_newindex);
    lua_setfield(L, -2, "__newindex");
    lua_setmetatable(L, -2);
    return 1;
}

/* A module of the Lua library (bagnold.protocol, ...) required on its own
 * from a stock lua5.4: Lua's all-in-one C searcher finds it in bagnold.so
 * as luaopen_bagnold_NAME. The engine's module is opened first (its opener
 * preloads the library), then the library module itself. */
static int open_library_module(lua_State *L, const char *name)
{
    luaL_requiref(L, "bagnold", luaopen_bagnold, 0);
    lua_pop(L, 1);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
    if (lua_getfield(L, -1, name) != LUA_TNIL)
        return 1;
    lua_pop(L, 2);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
    lua_getfield(L, -1, name);
    lua_pushstring(L, name);
    lua_call(L, 1, 1);
    return 1;
}

int luaopen_bagnold_protocol(lua_State *L) { return open_library_module(L, "bagnold.protocol"); }
int luaopen_bagnold_analysis(lua_State *L) { return open_library_module(L, "bagnold.analysis"); }
int luaopen_bagnold_points(lua_State *L) { return open_library_module(L, "bagnold.points"); }
int luaopen_bagnold_plot(lua_State *L) { return open_library_module(L, "bagnold.plot"); }
int luaopen_bagnold_figures(lua_State *L) { return open_library_module(L, "bagnold.figures"); }
int luaopen_bagnold_table(lua_State *L) { return open_library_module(L, "bagnold.table"); }
int luaopen_bagnold_export(lua_State *L) { return open_library_module(L, "bagnold.export"); }

/* package.preload loader of an embedded module; upvalue: its entry. */
static int load_embedded(lua_State *L)
{
    const bg_embedded *e = lua_touserdata(L, lua_upvalueindex(1));
    lua_pushfstring(L, "@%s", e->path);
    if (luaL_loadbuffer(L, e->source, e->size, lua_tostring(L, -1)) != LUA_OK)
        return lua_error(L);
    lua_pushstring(L, e->module);
    lua_call(L, 1, 1);
    return 1;
}

static void preload_embedded(lua_State *L)
{
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
    for (const bg_embedded *e = bg_lua_embedded; e->module; e++) {
        lua_pushlightuserdata(L, (void *)e);
        lua_pushcclosure(L, load_embedded, 1);
        lua_setfield(L, -2, e->module);
    }
    lua_pop(L, 1);
}

void bg_lua_preload(lua_State *L)
{
    preload_embedded(L);
    luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
    lua_pushcfunction(L, luaopen_bagnold);
    lua_setfield(L, -2, "bagnold");
    lua_pop(L, 1);
}

/* bagnold.args(defaults): the script's key=value arguments over defaults,
 * each converted to the type of its default; an unknown key, or an
 * argument that is not key=value, is an error, but log=FILE (unless the
 * defaults name log), which starts the log (bagnold.log). The parameters
 * go into the log's header. */
static int l_args(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    lua_settop(L, 1);
    lua_newtable(L);  /* 2: result, a copy of the defaults */
    lua_pushnil(L);
    while (lua_next(L, 1)) {
        lua_pushvalue(L, -2);
        lua_insert(L, -2);
        lua_settable(L, 2);
    }
    if (lua_getglobal(L, "arg") != LUA_TTABLE)
        return 1;
    for (lua_Integer k = 1; lua_geti(L, 3, k) == LUA_TSTRING; k++) {
        const char *a = lua_tostring(L, -1), *eq = strchr(a, '=');
        if (!eq || eq == a)  /* "Q=1, 10": the shell split a value at its space */
            return bg_lua_error(L, "argument %d '%s' is not key=value (a value with a space "
                                "must be quoted: key='a, b')", (int)k, a);
        {
            lua_pushlstring(L, a, (size_t)(eq - a));  /* key */
            const char *key = lua_tostring(L, -1), *val = eq + 1;
            int t = lua_getfield(L, 1, key);
            lua_pop(L, 1);
            if (t == LUA_TNIL && !strcmp(key, "log")) {  /* log=FILE: every script's */
                lua_pushstring(L, val);
                lua_setfield(L, LUA_REGISTRYINDEX, "bagnold.log");
                lua_pop(L, 2);
                continue;
            }
            if (t == LUA_TNIL) {
                luaL_Buffer b;
                luaL_buffinit(L, &b);
                lua_pushnil(L);
                for (int first = 1; lua_next(L, 1); first = 0) {
                    lua_pop(L, 1);
                    if (!first)
                        luaL_addstring(&b, ", ");
                    luaL_addstring(&b, luaL_tolstring(L, -1, NULL));
                    lua_pop(L, 1);
                }
                luaL_pushresult(&b);
                return bg_lua_error(L, "unknown argument '%s' (known: %s)", a, lua_tostring(L, -1));
            }
            if (t == LUA_TNUMBER) {
                if (!lua_stringtonumber(L, val))
                    return bg_lua_error(L, "argument '%s': %s must be a number", a, key);
            } else if (t == LUA_TBOOLEAN) {
                if (strcmp(val, "true") && strcmp(val, "false"))
                    return bg_lua_error(L, "argument '%s': %s must be true or false", a, key);
                lua_pushboolean(L, !strcmp(val, "true"));
            } else {
                lua_pushstring(L, val);
            }
            lua_setfield(L, 2, key);
            lua_pop(L, 1);  /* key */
        }
        lua_pop(L, 1);
    }
    lua_settop(L, 2);
    lua_pushvalue(L, 2);  /* what a log started later records */
    lua_setfield(L, LUA_REGISTRYINDEX, "bagnold.parameters");
    if (lua_getfield(L, LUA_REGISTRYINDEX, "bagnold.log") == LUA_TSTRING) {
        lua_pushnil(L);
        lua_setfield(L, LUA_REGISTRYINDEX, "bagnold.log");
        start_log(L, lua_tostring(L, -1));
    } else {
        bg_log_parameters(L, 2);  /* into the log of --log, if there is one */
    }
    lua_settop(L, 2);
    return 1;
}
