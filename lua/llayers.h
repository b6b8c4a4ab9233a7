/* llayers.h — the System's layers method (llayers.c). */
#ifndef BG_LUA_LAYERS_H
#define BG_LUA_LAYERS_H

#include <lua.h>

/* Adds layers to the bagnold.System methods (after bg_lua_open_system). */
void bg_lua_open_layers(lua_State *L);

#endif
