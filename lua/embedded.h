/* embedded.h — the Lua protocol library compiled into the binary. */
#ifndef BG_LUA_EMBEDDED_H
#define BG_LUA_EMBEDDED_H

#include <stddef.h>

typedef struct bg_embedded {
    const char *module;  /* "bagnold.protocol" */
    const char *path;    /* "bagnold/protocol.lua", for messages */
    const char *source;
    size_t size;
} bg_embedded;

/* Terminated by an entry with module NULL. */
extern const bg_embedded bg_lua_embedded[];

#endif
