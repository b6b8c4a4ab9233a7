/* lmeasure.h — the System's run and measure methods (lmeasure.c). */
#ifndef BG_LUA_MEASURE_H
#define BG_LUA_MEASURE_H

#include <lua.h>

/* Adds run and measure to the bagnold.System methods (after bg_lua_open_system). */
void bg_lua_open_measure(lua_State *L);

#endif
