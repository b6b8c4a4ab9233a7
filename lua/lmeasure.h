/* lmeasure.h — the System's run and measure methods (lmeasure.c). */
#ifndef BG_LUA_MEASURE_H
#define BG_LUA_MEASURE_H

#include <lua.h>
#include <bagnold/measure.h>

/* Adds run and measure to the bagnold.System methods (after bg_lua_open_system). */
void bg_lua_open_measure(lua_State *L);

/* bagnold.on_work(f), the listener of --estimate (lmeasure.c). */
int bg_lua_on_work(lua_State *L);

/* bagnold.check_discard(d) (lmeasure.c). */
int bg_lua_check_discard(lua_State *L);

/* A measurement made by run(s, progress, user, ctx, m) rather than by
 * bg_measure (sys:oscillate, loscillate.c), with measure's store options
 * (store, name, info) read from the table at 2 and measure's end: the
 * progress line, the finished run stored, the measurement pushed (or the
 * error raised). `time` is the run's length, for the progress line. */
typedef bg_status (*bg_lua_measure_fn)(bg_system *s, bg_progress_fn progress, void *user,
                                       void *ctx, bg_measurement *m);
int bg_lua_measure_with(lua_State *L, bg_system *s, double time, bg_lua_measure_fn run,
                        void *ctx);

#endif
