/* lbagnold.h — the bagnold Lua module: one opener for the embedded
 * interpreter (bagnold run) and, later, a stock lua5.4. */
#ifndef BG_LUA_BAGNOLD_H
#define BG_LUA_BAGNOLD_H

#include <lua.h>
#include <bagnold/version.h>

/* require "bagnold": the module table. */
int luaopen_bagnold(lua_State *L);

/* require "bagnold.protocol" (.analysis, .plot, .table) from a stock
 * lua5.4 with only bagnold.so on package.cpath. */
int luaopen_bagnold_protocol(lua_State *L);
int luaopen_bagnold_analysis(lua_State *L);
int luaopen_bagnold_points(lua_State *L);
int luaopen_bagnold_plot(lua_State *L);
int luaopen_bagnold_figures(lua_State *L);
int luaopen_bagnold_table(lua_State *L);
int luaopen_bagnold_export(lua_State *L);

/* Makes require "bagnold.protocol" (etc.) find the embedded Lua library. */
void bg_lua_preload(lua_State *L);

/* Adds bagnold.average to the module table on the stack top. */
void bg_lua_open_average(lua_State *L);

#endif
