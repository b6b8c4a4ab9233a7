/* options.h — reading a Lua options table: unknown keys are errors. */
#ifndef BG_LUA_OPTIONS_H
#define BG_LUA_OPTIONS_H

#include <lauxlib.h>
#include <lua.h>

/* Raises an error naming the first key of the table at idx that is not
 * in known (NULL-terminated); `who` names the function for the message. */
void bg_options_check(lua_State *L, int idx, const char *who, const char *const known[]);

/* Field `key` of the table at idx as a number, or def when absent (nil);
 * an error naming the key if it is there but not a number. */
double bg_options_number(lua_State *L, int idx, const char *who, const char *key, double def);

/* Whether field `key` of the table at idx is present (not nil). */
int bg_options_has(lua_State *L, int idx, const char *key);

/* Field `key` as a string, or def when absent. */
const char *bg_options_string(lua_State *L, int idx, const char *who, const char *key,
                              const char *def);

/* A name that scripts or files used before and that is called `now`
 * today: warns once per process (naming both and why), so that a script
 * keeps running and its author learns the new name. */
void bg_lua_deprecated(const char *old, const char *now, const char *why);

#endif

/* Registers metatable `meta` with its metamethods and, under __methods,
 * the methods that an __index function finds with bg_lua_push_method. */
void bg_lua_new_type(lua_State *L, const char *meta, const luaL_Reg *metamethods,
                     const luaL_Reg *methods);

/* Pushes method `key` of type `meta`; an error naming the type and key if
 * there is none. Returns 1, for __index functions to return. */
int bg_lua_push_method(lua_State *L, const char *meta, const char *key);

/* Pushes a zeroed userdata of `size` bytes with metatable `meta`, whose
 * __gc frees what a reader puts in it: C arrays that a memory error while
 * Lua's tables are built from them (a long jump) leaves to the collector. */
void *bg_lua_new_held(lua_State *L, size_t size, const char *meta);

/* Adds methods to the type meta made by bg_lua_new_type. */
void bg_lua_add_methods(lua_State *L, const char *meta, const luaL_Reg *methods);

/* luaL_error with printf's formats (%g included), adding the position. */
int bg_lua_error(lua_State *L, const char *fmt, ...);

/* Argument i as a path or name: a string without NUL bytes, which C would
 * cut it at (an error naming it otherwise). */
const char *bg_lua_check_path(lua_State *L, int i);
