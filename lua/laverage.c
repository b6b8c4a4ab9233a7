/* laverage.c — bagnold.average(): a running mean with a block-averaged
 * error bar for users' own observables. */
#include <lauxlib.h>
#include "lbagnold.h"
#include <bagnold/stats.h>

#define AVERAGE_META "bagnold.Average"

static bg_average *check_average(lua_State *L, int i)
{
    return luaL_checkudata(L, i, AVERAGE_META);
}

static int l_new(lua_State *L)
{
    bg_average *a = lua_newuserdatauv(L, sizeof *a, 0);
    bg_average_init(a);
    luaL_setmetatable(L, AVERAGE_META);
    return 1;
}

static int l_add(lua_State *L)
{
    bg_average *a = check_average(L, 1);
    bg_average_add(a, luaL_checknumber(L, 2));
    lua_settop(L, 1);
    return 1;
}

static int l_mean(lua_State *L)
{
    lua_pushnumber(L, bg_average_mean(check_average(L, 1)));
    return 1;
}

static int l_error(lua_State *L)
{
    lua_pushnumber(L, bg_average_error(check_average(L, 1)));
    return 1;
}

static int l_count(lua_State *L)
{
    lua_pushinteger(L, (lua_Integer)bg_average_count(check_average(L, 1)));
    return 1;
}

static int l_tostring(lua_State *L)
{
    bg_average *a = check_average(L, 1);
    lua_pushfstring(L, "bagnold.Average (%f +- %f, %d values)", bg_average_mean(a),
                    bg_average_error(a), (int)bg_average_count(a));
    return 1;
}

static const luaL_Reg methods[] = {
    {"add", l_add}, {"mean", l_mean}, {"error", l_error}, {"count", l_count}, {NULL, NULL},
};

void bg_lua_open_average(lua_State *L)
{
    luaL_newmetatable(L, AVERAGE_META);
    luaL_newlib(L, methods);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, l_tostring);
    lua_setfield(L, -2, "__tostring");
    lua_pop(L, 1);
    lua_pushcfunction(L, l_new);
    lua_setfield(L, -2, "average");
}
