/* printable.c — see printable.h. What a message shows of a file (a run's
 * name, a tag, a reason read from an attribute) is someone else's text:
 * escaped here, once, for every message and table. */
#include "printable.h"

#include <lauxlib.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The length of the valid UTF-8 sequence at s (its first byte >= 0x80), or 0. */
static size_t utf8_length(const unsigned char *s)
{
    size_t n = s[0] >= 0xf0 && s[0] <= 0xf4 ? 4 : s[0] >= 0xe0 ? 3 : s[0] >= 0xc2 ? 2 : 0;
    if (n == 0 || s[0] > 0xf4)
        return 0;
    for (size_t k = 1; k < n; k++)
        if ((s[k] & 0xc0) != 0x80)
            return 0;
    /* overlong three- and four-byte forms, surrogates and beyond U+10FFFF */
    if ((s[0] == 0xe0 && s[1] < 0xa0) || (s[0] == 0xed && s[1] >= 0xa0)
        || (s[0] == 0xf0 && s[1] < 0x90) || (s[0] == 0xf4 && s[1] >= 0x90))
        return 0;
    return n;
}

char *bg_printable(char *out, size_t len, const char *s, const char *keep)
{
    const unsigned char *p = (const unsigned char *)s;
    size_t o = 0;
    while (*p && o + 1 < len) {
        size_t n = *p < 0x80 ? 1 : utf8_length(p);
        /* C1 controls (U+0080..U+009F, CSI among them) are \xc2\x80..\x9f */
        const int control = (*p < 0x20 || *p == 0x7f || (n == 2 && p[0] == 0xc2 && p[1] < 0xa0))
                            && !(*p && strchr(keep, *p));
        if (n == 0 || control) {
            const size_t bytes = n == 0 ? 1 : n;
            for (size_t k = 0; k < bytes && o + 4 < len; k++)
                o += (size_t)snprintf(out + o, len - o, "\\x%02x", p[k]);
            if (o + 4 >= len)
                break;
            p += bytes;
            continue;
        }
        if (o + n >= len)
            break;
        memcpy(out + o, p, n);
        o += n;
        p += n;
    }
    out[o] = '\0';
    return out;
}

char *bg_printable_dup(const char *s, const char *keep)
{
    const size_t len = 4 * strlen(s) + 1;  /* every byte may become \xHH */
    char *out = malloc(len);
    return out ? bg_printable(out, len, s, keep) : NULL;
}

void bg_warn(const char *fmt, ...)
{
    va_list ap, again;
    va_start(ap, fmt);
    va_copy(again, ap);
    const int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    char *raw = n >= 0 ? malloc((size_t)n + 1) : NULL, *shown = NULL;
    if (raw) {
        vsnprintf(raw, (size_t)n + 1, fmt, again);
        shown = bg_printable_dup(raw, "\n\t");
    }
    va_end(again);
    fprintf(stderr, "bagnold: warning: %s\n", shown ? shown : "(out of memory for its text)");
    free(raw);
    free(shown);
}

int bg_lua_printable(lua_State *L)
{
    size_t n;
    const char *s = luaL_checklstring(L, 1, &n);
    const char *keep = luaL_optstring(L, 2, "\n\t");
    luaL_Buffer b;  /* piece by piece: an embedded NUL would end a C string */
    luaL_buffinit(L, &b);
    for (size_t at = 0; at <= n;) {
        const size_t piece = strlen(s + at);
        char *out = luaL_prepbuffsize(&b, 4 * piece + 1);
        bg_printable(out, 4 * piece + 1, s + at, keep);
        luaL_addsize(&b, strlen(out));
        at += piece + 1;
        if (at <= n)
            luaL_addstring(&b, "\\x00");
    }
    luaL_pushresult(&b);
    return 1;
}
