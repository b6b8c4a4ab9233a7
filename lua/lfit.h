/* lfit.h — bagnold.fit and bagnold.fit_eval (lfit.c). */
#ifndef BG_LUA_FIT_H
#define BG_LUA_FIT_H

#include <lua.h>

/* Sets fit and fit_eval in the module table on top. */
void bg_lua_open_fit(lua_State *L);

#endif
