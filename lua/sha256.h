/* sha256.h — SHA-256 (FIPS 180-4) of a byte string, for the log's record
 * of which script ran (sha256.c). */
#ifndef BG_LUA_SHA256_H
#define BG_LUA_SHA256_H

#include <stddef.h>

/* The digest of data[0..len) as 64 lowercase hex digits and a NUL. */
void bg_sha256_hex(const void *data, size_t len, char hex[65]);

#endif
