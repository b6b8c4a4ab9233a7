/* lserial.c — Lua values to bytes and back, for results that travel from
 * a worker process or an MPI rank to the others (lserial.h).
 *
 * Format: a tag byte, then the value: numbers as their 8 bytes (floats
 * keep every bit, so a result is the same number on every side), strings
 * and tables with a length, tables as key-value pairs. Nil, booleans,
 * integers, floats, strings and tables (without cycles) travel; functions,
 * userdata and threads do not, and say so. */
#include "lserial.h"

#include <lauxlib.h>
#include <stdint.h>
#include <string.h>
#include "lsystem.h"
#include "options.h"

enum { T_NIL, T_FALSE, T_TRUE, T_INT, T_FLOAT, T_STRING, T_TABLE, T_MEASUREMENT };

#define MAX_DEPTH 64

/* Two passes: the first (data NULL) counts the bytes, the second writes
 * them into a userdata of that size, which the garbage collector owns, so
 * an error halfway (a function among the values) leaks nothing. */
typedef struct writer {
    unsigned char *data;
    size_t n;
} writer;

static void put(writer *w, const void *p, size_t n)
{
    if (w->data)
        memcpy(w->data + w->n, p, n);
    w->n += n;
}

static void put_tag(writer *w, unsigned char tag)
{
    put(w, &tag, 1);
}

/* Whether the table at idx is a measurement (bg_lua_measurement_meta). */
static int is_measurement(lua_State *L, int idx)
{
    if (!lua_getmetatable(L, idx))
        return 0;
    bg_lua_measurement_meta(L);
    const int same = lua_rawequal(L, -1, -2);
    lua_pop(L, 2);
    return same;
}

static void encode(lua_State *L, writer *w, int idx, int depth)
{
    switch (lua_type(L, idx)) {
    case LUA_TNIL:
        put_tag(w, T_NIL);
        break;
    case LUA_TBOOLEAN:
        put_tag(w, lua_toboolean(L, idx) ? T_TRUE : T_FALSE);
        break;
    case LUA_TNUMBER:
        if (lua_isinteger(L, idx)) {
            lua_Integer v = lua_tointeger(L, idx);
            put_tag(w, T_INT);
            put(w, &v, sizeof v);
        } else {
            lua_Number v = lua_tonumber(L, idx);
            put_tag(w, T_FLOAT);
            put(w, &v, sizeof v);
        }
        break;
    case LUA_TSTRING: {
        size_t n;
        const char *s = lua_tolstring(L, idx, &n);
        uint64_t len = n;
        put_tag(w, T_STRING);
        put(w, &len, sizeof len);
        put(w, s, n);
        break;
    }
    case LUA_TTABLE: {
        if (depth > MAX_DEPTH)
            bg_lua_error(L, "cannot send a table nested deeper than %d (a cycle?)", MAX_DEPTH);
        luaL_checkstack(L, 3, "encoding a result");
        uint64_t count = 0;
        for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1))
            count++;
        put_tag(w, is_measurement(L, idx) ? T_MEASUREMENT : T_TABLE);  /* its metatable goes too */
        put(w, &count, sizeof count);
        for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1)) {
            int top = lua_gettop(L);
            encode(L, w, top - 1, depth + 1);
            encode(L, w, top, depth + 1);
        }
        break;
    }
    default:
        bg_lua_error(L, "cannot send a %s between processes (only nil, booleans, numbers, "
                     "strings and tables)", luaL_typename(L, idx));
    }
}

const void *bg_serial_encode(lua_State *L, int idx, size_t *len)
{
    idx = lua_absindex(L, idx);
    writer w = {NULL, 0};
    encode(L, &w, idx, 0);
    *len = w.n;
    w.data = lua_newuserdatauv(L, w.n ? w.n : 1, 0);
    w.n = 0;
    encode(L, &w, idx, 0);
    return w.data;
}

typedef struct reader {
    const unsigned char *p, *end;
} reader;

static int take(reader *r, void *out, size_t n)
{
    if ((size_t)(r->end - r->p) < n)
        return 0;
    memcpy(out, r->p, n);
    r->p += n;
    return 1;
}

/* Pushes one decoded value; 0 on malformed input (nothing pushed). */
static int decode(lua_State *L, reader *r, int depth)
{
    unsigned char tag;
    if (depth > MAX_DEPTH + 1 || !take(r, &tag, 1))
        return 0;
    luaL_checkstack(L, 3, "decoding a result");
    switch (tag) {
    case T_NIL: lua_pushnil(L); return 1;
    case T_FALSE: lua_pushboolean(L, 0); return 1;
    case T_TRUE: lua_pushboolean(L, 1); return 1;
    case T_INT: {
        lua_Integer v;
        if (!take(r, &v, sizeof v)) return 0;
        lua_pushinteger(L, v);
        return 1;
    }
    case T_FLOAT: {
        lua_Number v;
        if (!take(r, &v, sizeof v)) return 0;
        lua_pushnumber(L, v);
        return 1;
    }
    case T_STRING: {
        uint64_t n;
        if (!take(r, &n, sizeof n) || n > (uint64_t)(r->end - r->p)) return 0;
        lua_pushlstring(L, (const char *)r->p, (size_t)n);
        r->p += n;
        return 1;
    }
    case T_TABLE:
    case T_MEASUREMENT: {
        uint64_t n;
        if (!take(r, &n, sizeof n) || n > (uint64_t)(r->end - r->p)) return 0;
        lua_createtable(L, 0, n < 1024 ? (int)n : 1024);
        for (uint64_t k = 0; k < n; k++) {
            if (!decode(L, r, depth + 1))
                return lua_pop(L, 1), 0;
            if (!decode(L, r, depth + 1) || lua_isnil(L, -2))
                return lua_pop(L, 2), 0;
            lua_rawset(L, -3);
        }
        if (tag == T_MEASUREMENT) {
            bg_lua_measurement_meta(L);
            lua_setmetatable(L, -2);
        }
        return 1;
    }
    default:
        return 0;
    }
}

int bg_serial_decode(lua_State *L, const void *data, size_t len, size_t *used)
{
    reader r = {data, (const unsigned char *)data + len};
    if (!decode(L, &r, 0))
        return 0;
    if (used)
        *used = (size_t)(r.p - (const unsigned char *)data);
    return 1;
}
