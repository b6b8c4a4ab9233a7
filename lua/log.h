/* log.h — bagnold run --log FILE (or log=FILE, bagnold.log(FILE) in a
 * script): what the terminal sees, kept in a file (log.c).
 *
 * The file opens (appended to, so that a requeued job keeps one log) with
 * a header of '#' lines: the version, the start, the command line, the
 * script's SHA-256 and, once bagnold.args has read them, the parameters.
 * Then everything the process and its workers write to stdout and stderr,
 * each line commented with "# ", but the thermo rows (progress.h): their
 * header line once, uncommented and without its "thermo " tag, and each
 * row without it, so that
 *   pandas.read_csv(FILE, comment="#", sep=r"\s+")
 * reads the thermo rows, columns named by the header, in one call. */
#ifndef BG_LUA_LOG_H
#define BG_LUA_LOG_H

#include <lua.h>
#include <stddef.h>

/* What the header says of this command: the version line, argv[0..argc),
 * and the script run (a file's path, or the code of -e; NULL: neither).
 * The host sets it once, before a log may start; the strings must live. */
void bg_log_command(const char *version, int argc, char **argv, const char *script,
                    const char *code);

/* Starts the log: opens path (appending), writes the header, and from now
 * on copies stdout and stderr into it (by a process of its own, which a
 * stop signal to this one's group does not end). 0, or -1 with the reason
 * in msg. A second log is refused. */
int bg_log_start(const char *path, char *msg, size_t len);

/* Whether a log is being kept, and its path (NULL: none). */
const char *bg_log_path(void);

/* Writes "# parameters: key=value ..." (sorted) of the table at idx. */
void bg_log_parameters(lua_State *L, int idx);

/* Sends the standard output to /dev/null (what --estimate does to the
 * script's tables, which would hold NaN): returns what to give
 * bg_log_unmute_stdout, -1 if it could not. */
int bg_log_mute_stdout(void);
void bg_log_unmute_stdout(int kept);

/* Ends the log: stdout and stderr back to what they were, and waits for
 * the copy to finish. Safe to call without a log. */
void bg_log_finish(void);

#endif
