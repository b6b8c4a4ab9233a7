/* loscillate.c — sys:oscillate{amplitude = gamma0, period = T, cycles = n,
 * discard = 1, samples = 64, flow = "boundary" | "affine", store, name,
 * info}: oscillatory shear
 * gamma(t) = gamma0 sin(2 pi t / T) run in C (oscillate.h), returning a
 * measurement with G_storage, G_loss and harmonics (errors in m.err) beside
 * the ordinary averages over the kept cycles. With a store, the finished
 * run is written as measure writes one (lmeasure.c), its record carrying
 * kind = "oscillate", amplitude, period, cycles, cycle_samples,
 * cycles_discarded, flow and oscillate_dt (the step it ran at, T / P) with the
 * caller's info. No checkpoint is written during an oscillation: an
 * interrupted one is run again whole. */
#include "loscillate.h"

#include <lauxlib.h>
#include <math.h>
#include <string.h>
#include "lmeasure.h"
#include "lsystem.h"
#include "options.h"
#include <bagnold/oscillate.h>

static const char *const keys[] = {"amplitude", "period", "cycles", "discard", "samples",
                                   "flow", "store", "name", "info", NULL};
static const char *const flows[] = {"boundary", "affine", NULL};  /* bg_flow's order */

/* The record's own keys, which info may not give. */
static const char *const own[] = {"kind", "amplitude", "period", "cycles", "cycle_samples",
                                  "cycles_discarded", "flow", "oscillate_dt", NULL};

static int64_t whole(lua_State *L, const char *key, double def, double least)
{
    const double v = bg_options_number(L, 2, "oscillate", key, def);
    if (!(v == floor(v) && v >= least && v <= 1e6))
        bg_lua_error(L, "oscillate: %s = %g: must be a whole number from %g to 1e6", key, v,
                     least);
    return (int64_t)v;
}

static bg_oscillate_opts read_opts(lua_State *L)
{
    bg_oscillate_opts o = {0};
    if (!bg_options_has(L, 2, "amplitude") || !bg_options_has(L, 2, "period")
        || !bg_options_has(L, 2, "cycles"))
        bg_lua_error(L, "oscillate: 'amplitude', 'period' and 'cycles' are required");
    o.amplitude = bg_options_number(L, 2, "oscillate", "amplitude", NAN);
    if (!(o.amplitude > 0 && o.amplitude < 10))
        bg_lua_error(L, "oscillate: amplitude = %g: must be in (0, 10)", o.amplitude);
    o.period = bg_options_number(L, 2, "oscillate", "period", NAN);
    if (!(o.period > 0 && isfinite(o.period)))
        bg_lua_error(L, "oscillate: period = %g: must be > 0 (in tau_e)", o.period);
    o.cycles = whole(L, "cycles", 1, 1);
    o.discard = whole(L, "discard", 1, 0);
    if (o.discard >= o.cycles)
        bg_lua_error(L, "oscillate: discard = %lld leaves none of the %lld cycles",
                     (long long)o.discard, (long long)o.cycles);
    o.samples = (int)whole(L, "samples", BG_OSCILLATE_SAMPLES, 8);
    if (o.samples % 2)
        bg_lua_error(L, "oscillate: samples = %d: must be even", o.samples);
    const char *flow = bg_options_string(L, 2, "oscillate", "flow", "boundary");
    int k = 0;
    while (flows[k] && strcmp(flows[k], flow))
        k++;
    if (!flows[k])
        bg_lua_error(L, "oscillate: flow = '%s' is unknown (boundary, affine)", flow);
    o.flow = (bg_flow)k;
    return o;
}

/* Sets the drive's parameters in the table on top. */
static void set_drive(lua_State *L, const bg_oscillate_opts *o, double dt)
{
    lua_pushliteral(L, "oscillate");
    lua_setfield(L, -2, "kind");
    lua_pushnumber(L, o->amplitude);
    lua_setfield(L, -2, "amplitude");
    lua_pushnumber(L, o->period);
    lua_setfield(L, -2, "period");
    lua_pushinteger(L, o->cycles);
    lua_setfield(L, -2, "cycles");
    lua_pushinteger(L, o->samples);
    lua_setfield(L, -2, "cycle_samples");
    lua_pushinteger(L, o->discard);
    lua_setfield(L, -2, "cycles_discarded");
    lua_pushstring(L, flows[o->flow]);
    lua_setfield(L, -2, "flow");
    lua_pushnumber(L, dt);
    lua_setfield(L, -2, "oscillate_dt");
}

/* Replaces the options at 2 by store, name and an info that holds the
 * caller's and the drive's parameters. */
static void store_options(lua_State *L, const bg_oscillate_opts *o, double dt)
{
    lua_createtable(L, 0, 3);  /* 3 */
    lua_getfield(L, 2, "store");
    lua_setfield(L, 3, "store");
    lua_getfield(L, 2, "name");
    lua_setfield(L, 3, "name");
    if (bg_options_has(L, 2, "store")) {
        lua_newtable(L);  /* 4: info */
        lua_getfield(L, 2, "info");  /* 5 */
        if (!lua_isnil(L, 5)) {
            luaL_checktype(L, 5, LUA_TTABLE);
            for (lua_pushnil(L); lua_next(L, 5); lua_pop(L, 1)) {
                for (int k = 0; own[k]; k++)
                    if (lua_type(L, -2) == LUA_TSTRING && !strcmp(lua_tostring(L, -2), own[k]))
                        bg_lua_error(L, "oscillate: info.%s is the drive's own: oscillate "
                                     "writes it", own[k]);
                lua_pushvalue(L, -2);
                lua_pushvalue(L, -2);
                lua_settable(L, 4);
            }
        }
        lua_pop(L, 1);
        set_drive(L, o, dt);
        lua_setfield(L, 3, "info");
    } else if (bg_options_has(L, 2, "info")) {
        bg_lua_error(L, "oscillate: 'name' and 'info' need a 'store'");
    }
    lua_replace(L, 2);
}

static bg_status run(bg_system *s, bg_progress_fn progress, void *user, void *ctx,
                     bg_measurement *m)
{
    bg_oscillate_opts *o = ctx;
    o->progress = progress;
    o->user = user;
    return bg_oscillate(s, o, m);
}

static int l_oscillate(lua_State *L)
{
    bg_system *s = bg_lua_check_system(L, 1);
    bg_options_check(L, 2, "oscillate", keys);
    if (bg_system_params(s)->walls != BG_WALLS_NONE)
        return bg_lua_error(L, "oscillate: it shears the Lees-Edwards box, and a system with "
                            "walls has none to shear");
    lua_settop(L, 2);
    bg_oscillate_opts o = read_opts(L);
    int64_t P;
    double dt;
    if (bg_oscillate_plan(s, o.period, o.samples, &P, &dt) != BG_OK)
        return bg_lua_error(L, "oscillate: period = %.17g must lie between samples x dt = %g "
                            "(a step of dt = %g a sample; fewer samples or a smaller dt allow a "
                            "shorter period) and %g steps a cycle", o.period,
                            o.samples * bg_system_dt(s), bg_system_dt(s),
                            BG_OSCILLATE_MAX_CYCLE_STEPS);
    store_options(L, &o, dt);
    bg_lua_measure_with(L, s, (double)o.cycles * o.period, run, &o);
    set_drive(L, &o, dt);
    return 1;
}

static const luaL_Reg methods[] = {
    {"oscillate", l_oscillate},
    {NULL, NULL},
};

void bg_lua_open_oscillate(lua_State *L)
{
    bg_lua_add_methods(L, BG_SYSTEM_META, methods);
    static const char *const fields[] = {"kind", "amplitude", "period", "cycles", NULL};  /* the drive */
    bg_lua_record_fields(L, fields);
}
