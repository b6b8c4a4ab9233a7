/* loscillate.h — the System's oscillate method (loscillate.c). */
#ifndef BG_LUA_OSCILLATE_H
#define BG_LUA_OSCILLATE_H

#include <lua.h>

/* Adds oscillate to the bagnold.System methods (after bg_lua_open_system). */
void bg_lua_open_oscillate(lua_State *L);

#endif
