/* lprofile.c — a flow's profile in a file of its own with the system it
 * ended in (store.h: the profile file); bagnold.profile's save and read
 * are built on these:
 *   bagnold.save_profile(path, name, sys, {samples = n, every = t,
 *                        columns = {y = {...}, vx = {...}, vx_err = {...}, ...}})
 *   bagnold.read_profile(path [, name]) -> {samples, every, columns = {...}}
 * Every column holds a number per layer, the same layers for all. */
#include "lprofile.h"

#include <lauxlib.h>
#include <math.h>
#include <string.h>
#include <bagnold/store.h>
#include "lsystem.h"
#include "options.h"

static const char *const save_keys[] = {"samples", "every", "columns", NULL};

/* Whether the columns table on top names column `name`. */
static int has_column(lua_State *L, const char *name)
{
    const int there = lua_getfield(L, -1, name) == LUA_TTABLE;
    lua_pop(L, 1);
    return there;
}

static int l_save_profile(lua_State *L)
{
    const char *path = bg_lua_check_path(L, 1);
    const char *name = luaL_checkstring(L, 2);
    bg_system *s = bg_lua_check_system(L, 3);
    luaL_checktype(L, 4, LUA_TTABLE);
    bg_options_check(L, 4, "save_profile", save_keys);
    bg_profile_table t = {0};
    const double samples = bg_options_number(L, 4, "save_profile", "samples", NAN);
    t.every = bg_options_number(L, 4, "save_profile", "every", NAN);
    if (!(samples >= 1 && samples == floor(samples) && samples < 1e15))
        return bg_lua_error(L, "save_profile: samples = %g must be a whole number >= 1", samples);
    if (!(t.every > 0 && isfinite(t.every)))
        return bg_lua_error(L, "save_profile: every = %g must be a time > 0", t.every);
    t.samples = (int64_t)samples;
    if (lua_getfield(L, 4, "columns") != LUA_TTABLE)
        return bg_lua_error(L, "save_profile: columns must be a table of arrays, one per column");
    const int cols = lua_gettop(L);
    if (!has_column(L, "y"))
        return bg_lua_error(L, "save_profile: columns has no y, the layers' heights");
    for (lua_pushnil(L); lua_next(L, cols); lua_pop(L, 1)) {
        if (lua_type(L, -2) != LUA_TSTRING || lua_type(L, -1) != LUA_TTABLE)
            return bg_lua_error(L, "save_profile: each column is a name and an array of numbers");
        const char *q = lua_tostring(L, -2);
        const size_t qn = strlen(q);
        if (strcmp(q, "y") && !(qn > 4 && !strcmp(q + qn - 4, "_err"))) {  /* its error too */
            lua_pushfstring(L, "%s_err", q);
            const int with_err = lua_rawget(L, cols) == LUA_TTABLE;
            lua_pop(L, 1);
            if (!with_err)
                return bg_lua_error(L, "save_profile: column '%s' has no '%s_err' beside it", q, q);
        }
        const size_t n = lua_rawlen(L, -1);
        if (t.columns > 0 && n != t.layers)
            return bg_lua_error(L, "save_profile: column '%s' has %zu layers, another %zu",
                                lua_tostring(L, -2), n, t.layers);
        t.layers = n;
        t.columns++;
    }
    /* owned by userdata, so that an error below leaks nothing */
    t.names = lua_newuserdatauv(L, t.columns * sizeof *t.names + 1, 0);
    t.values = lua_newuserdatauv(L, t.columns * t.layers * sizeof *t.values + 1, 0);
    size_t k = 0;
    for (lua_pushnil(L); lua_next(L, cols); lua_pop(L, 1), k++) {
        t.names[k] = (char *)lua_tostring(L, -2);  /* held by the columns table */
        for (size_t i = 0; i < t.layers; i++) {
            const int ok = lua_rawgeti(L, -1, (lua_Integer)i + 1) == LUA_TNUMBER;
            t.values[k * t.layers + i] = lua_tonumber(L, -1);
            if (!ok)
                return bg_lua_error(L, "save_profile: column '%s', layer %zu is not a number",
                                    t.names[k], i + 1);
            lua_pop(L, 1);
        }
    }
    char msg[512];
    if (bg_profile_save(path, name, &t, s, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "save_profile: %s", msg);
    return 0;
}

/* The table read, owned by a userdata while Lua's tables are built: a
 * memory error there (a long jump) leaves it to the collector. */
#define BG_PROFILE_TABLE_META "bagnold.ProfileTable"

static int l_table_gc(lua_State *L)
{
    bg_profile_table_free(luaL_checkudata(L, 1, BG_PROFILE_TABLE_META));
    return 0;
}

static int l_read_profile(lua_State *L)
{
    const char *path = bg_lua_check_path(L, 1);
    const char *name = luaL_optstring(L, 2, NULL);
    bg_profile_table *held = bg_lua_new_held(L, sizeof *held, BG_PROFILE_TABLE_META);
    char msg[512];
    if (bg_profile_read(path, name, held, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "read_profile: %s", msg);
    const bg_profile_table t = *held;
    lua_createtable(L, 0, 3);
    lua_pushinteger(L, t.samples);
    lua_setfield(L, -2, "samples");
    lua_pushnumber(L, t.every);
    lua_setfield(L, -2, "every");
    lua_createtable(L, 0, (int)t.columns);
    for (size_t k = 0; k < t.columns; k++) {
        lua_createtable(L, (int)t.layers, 0);
        for (size_t i = 0; i < t.layers; i++) {
            lua_pushnumber(L, t.values[k * t.layers + i]);
            lua_rawseti(L, -2, (lua_Integer)i + 1);
        }
        lua_setfield(L, -2, t.names[k]);
    }
    lua_setfield(L, -2, "columns");
    bg_profile_table_free(held);  /* now, not at the next collection */
    return 1;
}

static const luaL_Reg functions[] = {
    {"save_profile", l_save_profile}, {"read_profile", l_read_profile}, {NULL, NULL},
};

void bg_lua_open_profile(lua_State *L)
{
    luaL_newmetatable(L, BG_PROFILE_TABLE_META);
    lua_pushcfunction(L, l_table_gc);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);
    luaL_setfuncs(L, functions, 0);  /* into the module table on top */
}
