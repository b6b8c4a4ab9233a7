/* lsystem.h — the bagnold.System userdata. */
#ifndef BG_LUA_SYSTEM_H
#define BG_LUA_SYSTEM_H

#include <lua.h>
#include "system.h"

#define BG_SYSTEM_META "bagnold.System"

/* Registers the metatable; pushes nothing. */
void bg_lua_open_system(lua_State *L);

/* bagnold.system{...} */
int bg_lua_system_new(lua_State *L);

/* The system at index i (an error if it is not one, or was closed). */
bg_system *bg_lua_check_system(lua_State *L, int i);

#endif
