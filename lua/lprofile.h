/* lprofile.h — a profile's file (lprofile.c). */
#ifndef BG_LUA_PROFILE_H
#define BG_LUA_PROFILE_H

#include <lua.h>

/* Adds save_profile and read_profile to the module table on top. */
void bg_lua_open_profile(lua_State *L);

#endif
