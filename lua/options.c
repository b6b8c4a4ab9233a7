/* options.c — checked access to Lua options tables. */
#include "options.h"
#include "printable.h"

#include <lauxlib.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

void bg_options_check(lua_State *L, int idx, const char *who, const char *const known[])
{
    idx = lua_absindex(L, idx);
    luaL_checktype(L, idx, LUA_TTABLE);
    lua_pushnil(L);
    while (lua_next(L, idx)) {
        lua_pop(L, 1);
        int ok = 0;
        if (lua_type(L, -1) == LUA_TSTRING)
            for (int k = 0; known[k] && !ok; k++)
                ok = strcmp(lua_tostring(L, -1), known[k]) == 0;
        if (!ok) {
            const char *key = luaL_tolstring(L, -1, NULL);  /* pushed */
            luaL_Buffer b;
            luaL_buffinit(L, &b);
            for (int k = 0; known[k]; k++) {
                luaL_addstring(&b, k ? ", " : "");
                luaL_addstring(&b, known[k]);
            }
            luaL_pushresult(&b);
            bg_lua_error(L, "%s: unknown option '%s' (known: %s)", who, key, lua_tostring(L, -1));
        }
    }
}

int bg_options_has(lua_State *L, int idx, const char *key)
{
    int t = lua_getfield(L, idx, key);
    lua_pop(L, 1);
    return t != LUA_TNIL;
}

double bg_options_number(lua_State *L, int idx, const char *who, const char *key, double def)
{
    int t = lua_getfield(L, idx, key);
    double v = def;
    if (t != LUA_TNIL) {
        int isnum;
        v = lua_tonumberx(L, -1, &isnum);
        if (!isnum || t != LUA_TNUMBER)
            bg_lua_error(L, "%s: option '%s' must be a number, got %s", who, key, luaL_typename(L, -1));
    }
    lua_pop(L, 1);
    return v;
}

const char *bg_options_string(lua_State *L, int idx, const char *who, const char *key,
                              const char *def)
{
    int t = lua_getfield(L, idx, key);
    const char *v = def;
    if (t == LUA_TSTRING)
        v = lua_tostring(L, -1);
    else if (t != LUA_TNIL)
        bg_lua_error(L, "%s: option '%s' must be a string, got %s", who, key, luaL_typename(L, -1));
    lua_pop(L, 1);  /* the string stays alive: it is in the options table */
    return v;
}

int bg_lua_error(lua_State *L, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    luaL_where(L, 1);
    lua_pushstring(L, msg);
    lua_concat(L, 2);
    return lua_error(L);
}

void bg_lua_new_type(lua_State *L, const char *meta, const luaL_Reg *metamethods,
                     const luaL_Reg *methods)
{
    luaL_newmetatable(L, meta);
    luaL_setfuncs(L, metamethods, 0);
    lua_pushstring(L, meta);  /* getmetatable() sees the name, never the table */
    lua_setfield(L, -2, "__metatable");
    if (methods) {
        lua_newtable(L);
        luaL_setfuncs(L, methods, 0);
        lua_setfield(L, -2, "__methods");
    }
    lua_pop(L, 1);
}

void *bg_lua_new_held(lua_State *L, size_t size, const char *meta)
{
    void *held = lua_newuserdatauv(L, size, 0);
    memset(held, 0, size);
    luaL_setmetatable(L, meta);
    return held;
}

void bg_lua_add_methods(lua_State *L, const char *meta, const luaL_Reg *methods)
{
    luaL_getmetatable(L, meta);
    lua_getfield(L, -1, "__methods");
    luaL_setfuncs(L, methods, 0);
    lua_pop(L, 2);
}

int bg_lua_push_method(lua_State *L, const char *meta, const char *key)
{
    luaL_getmetatable(L, meta);
    lua_getfield(L, -1, "__methods");
    lua_getfield(L, -1, key);
    if (lua_isnil(L, -1))
        return bg_lua_error(L, "%s has no field or method '%s'", meta, key);
    return 1;
}

const char *bg_lua_check_path(lua_State *L, int i)
{
    size_t n;
    const char *s = luaL_checklstring(L, i, &n);
    if (strlen(s) != n)
        luaL_argerror(L, i, "holds a NUL byte, which no path or name may");
    return s;
}

void bg_lua_deprecated(const char *old, const char *now, const char *why)
{
    static char warned[16][64];  /* the names warned of, copied (a Lua string may go) */
    static int n = 0;
    for (int k = 0; k < n; k++)
        if (!strcmp(warned[k], old))
            return;
    if (n < 16)
        snprintf(warned[n++], sizeof warned[0], "%s", old);
    bg_warn("'%s' is called '%s' now (%s): read as '%s'; this name will go", old, now, why, now);
}
