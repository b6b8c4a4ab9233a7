/* lsystem.h — the bagnold.System userdata. */
#ifndef BG_LUA_SYSTEM_H
#define BG_LUA_SYSTEM_H

#include <lua.h>
#include <bagnold/system.h>

#define BG_SYSTEM_META "bagnold.System"

/* Registers the metatable; pushes nothing. */
void bg_lua_open_system(lua_State *L);

/* bagnold.system{...} */
int bg_lua_system_new(lua_State *L);

/* bagnold.check_system{...}: the checks of bagnold.system, creating nothing. */
int bg_lua_system_check(lua_State *L);

/* Pushes a new userdata owning s. */
void bg_lua_push_system(lua_State *L, bg_system *s);

/* Pushes the metatable of what sys:measure returns (created on first
 * use): reading a field it lacks is an error naming it, not nil. */
#define BG_MEASUREMENT_META "bagnold.Measurement"
void bg_lua_measurement_meta(lua_State *L);

/* Declares fields that a layer adds to some measurements or records only
 * (NULL-terminated; a name ending in '*' declares a prefix): reading one a
 * record lacks gives nil, not an error. Each layer declares its own when
 * it opens; bagnold.record_fields{...} is the Lua layers' (lua function). */
void bg_lua_record_fields(lua_State *L, const char *const *names);
int bg_lua_declare_record_fields(lua_State *L);

/* Pushes a measurement's table: averages, err, theta, series, samples, rate, N. */
struct bg_measurement;
void bg_lua_push_measurement(lua_State *L, const struct bg_measurement *m);

/* The same, with the system's phi, Q, dt and strain beside. */
void bg_lua_push_system_measurement(lua_State *L, const bg_system *s,
                                    const struct bg_measurement *m);

/* Whether the bagnold.System at index i is open (not closed). */
int bg_lua_system_open(lua_State *L, int i);

/* The system at index i (an error if it is not one, or was closed). */
bg_system *bg_lua_check_system(lua_State *L, int i);

#endif
