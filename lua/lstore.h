/* lstore.h — the bagnold.Store userdata (a results directory) and the
 * bagnold.Pending one (a measurement interrupted at a checkpoint). */
#ifndef BG_LUA_STORE_H
#define BG_LUA_STORE_H

#include <lua.h>
#include <bagnold/store.h>

#define BG_STORE_META "bagnold.Store"
#define BG_PENDING_META "bagnold.Pending"

/* Registers the metatables and sets open and load in the module table on top. */
void bg_lua_open_store(lua_State *L);

/* The directory of the store at index i; with writable, an error if it
 * was opened read-only. */
const char *bg_lua_check_store(lua_State *L, int i, int writable);

/* Whether the bagnold.Store at index i is open (not closed). */
int bg_lua_store_open(lua_State *L, int i);

/* Whether this process has opened a results directory to write (what a
 * --resume carries on from). */
int bg_lua_store_opened_to_write(void);

/* How measure writes a finished run into the (writable) store at index i:
 * enum bg_finish_flags, from its mode and compactness. */
int bg_lua_store_finish_flags(lua_State *L, int i);

/* The interrupted measurement at index i, to look at, or to take over:
 * the caller then owns it (bg_measurement_free); it can be taken once. */
const bg_measurement *bg_lua_check_pending(lua_State *L, int i);
bg_measurement bg_lua_take_pending(lua_State *L, int i);

/* Whether key is a name that a record's readers give a meaning of their
 * own (name, measurement, model, err): never taken from a file's attributes. */
int bg_lua_reader_key(const char *key);

#endif
