/* lserial.h — Lua values as bytes, exactly: what a worker process or an
 * MPI rank sends back (lserial.c gives the format). */
#ifndef BG_LUA_SERIAL_H
#define BG_LUA_SERIAL_H

#include <lua.h>
#include <stddef.h>

/* Encodes the value at idx; pushes a userdata holding the bytes (which it
 * returns, *len of them). An error names a value that cannot travel. */
const void *bg_serial_encode(lua_State *L, int idx, size_t *len);

/* Pushes the value encoded at the start of data; *used (may be NULL) is
 * the bytes it took. Returns 0, pushing nothing, if the bytes are malformed. */
int bg_serial_decode(lua_State *L, const void *data, size_t len, size_t *used);

#endif
