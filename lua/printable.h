/* printable.h — text from files and names made safe to show: control
 * characters (a run name's ESC or OSC sequence would reach the terminal
 * raw) and bytes that are not UTF-8 written as \xHH. */
#ifndef BG_LUA_PRINTABLE_H
#define BG_LUA_PRINTABLE_H

#include <lua.h>
#include <stddef.h>

/* s with its control characters (C0, DEL and C1; those in keep stay) and
 * its invalid UTF-8 written as \xHH, into out (len bytes, truncated, always
 * terminated); returns out. */
char *bg_printable(char *out, size_t len, const char *s, const char *keep);

/* The same, in a new string the caller frees (NULL when out of memory). */
char *bg_printable_dup(const char *s, const char *keep);

/* Writes "bagnold: warning: " and the formatted text, made printable (line
 * breaks and tabs kept), and a line break, to stderr. */
void bg_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* bagnold.printable(s [, keep]): s made printable, keep the control
 * characters to leave (default "\n\t"). */
int bg_lua_printable(lua_State *L);

#endif
