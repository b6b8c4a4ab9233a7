/* log.c — the log a batch job keeps (log.h): a header, then the terminal's
 * lines, copied by a child process from two pipes that replace stdout and
 * stderr (workers forked later write into them too). The child passes
 * each stream through to where it went before, and writes each whole line
 * into the file: a thermo row (progress.h) without its "thermo " tag, the
 * first thermo header likewise (later ones, and one already in an
 * appended file, commented), every other line commented with "# ". It
 * ignores the stop signals, so that the last lines (the interruption, how
 * to resume) are kept, and ends when every writer has closed its pipe. */
#define _POSIX_C_SOURCE 200809L
#include "log.h"

#include <errno.h>
#include <fcntl.h>
#include <lauxlib.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include "sha256.h"

static struct {
    const char *version, *script, *code;
    int argc;
    char **argv;
} cmd;

static char log_path[1024];
static int log_fd = -1;            /* the file, for the header and the parameters */
static int saved[2] = {-1, -1};    /* stdout and stderr as they were */
static pid_t copier = -1;

void bg_log_command(const char *version, int argc, char **argv, const char *script,
                    const char *code)
{
    cmd.version = version;
    cmd.argc = argc;
    cmd.argv = argv;
    cmd.script = script;
    cmd.code = code;
}

const char *bg_log_path(void)
{
    return log_fd >= 0 ? log_path : NULL;
}

/* Writes s whole; 0, or -1 (errno says why). */
static int put(int fd, const char *s, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, s, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)  /* a full disk: the copier loses log lines, never the run */
            return errno = w == 0 ? ENOSPC : errno, -1;
        s += w;
        n -= (size_t)w;
    }
    return 0;
}

static int puts_fd(int fd, const char *s)
{
    return put(fd, s, strlen(s));
}

/* The SHA-256 of the script file (or the -e code), or why there is none. */
static void script_hash(char *out, size_t len)
{
    if (cmd.code) {
        char hex[65];
        bg_sha256_hex(cmd.code, strlen(cmd.code), hex);
        snprintf(out, len, "(command line) sha256 %s", hex);
        return;
    }
    FILE *f = cmd.script ? fopen(cmd.script, "rb") : NULL;
    char *buf = NULL;
    size_t n = 0, cap = 0;
    for (size_t r = 1; f && r > 0;) {
        if (n == cap) {
            char *b = realloc(buf, cap = cap ? 2 * cap : 1 << 16);
            if (!b)
                break;
            buf = b;
        }
        r = fread(buf + n, 1, cap - n, f);
        n += r;
    }
    if (f && !ferror(f) && feof(f)) {
        char hex[65];
        bg_sha256_hex(buf, n, hex);
        snprintf(out, len, "%s sha256 %s", cmd.script, hex);
    } else {
        snprintf(out, len, "%s (unreadable: no hash)", cmd.script ? cmd.script : "(none)");
    }
    if (f)
        fclose(f);
    free(buf);
}

/* The log's opening lines; 0, or -1 where the log cannot be written
 * (errno says why: a full disk, /dev/full). */
static int write_header(int fd)
{
    char line[4096], when[64], host[256] = "";
    time_t now = time(NULL);
    strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
    gethostname(host, sizeof host - 1);
    snprintf(line, sizeof line, "# %s\n# started %s on %s, pid %ld\n# command:", cmd.version,
             when, host, (long)getpid());
    int failed = puts_fd(fd, line);
    for (int k = 0; k < cmd.argc; k++)
        failed |= puts_fd(fd, " ") | puts_fd(fd, cmd.argv[k]);
    script_hash(line, sizeof line);
    failed |= puts_fd(fd, "\n# script: ") | puts_fd(fd, line);
    return failed | puts_fd(fd, "\n");
}

/* Whether the log file already holds the thermo header (an appended log).
 * Only a regular file is read: a device or a FIFO may never end (/dev/full
 * reads zeros for ever). */
static int has_header(void)
{
    struct stat st;
    if (stat(log_path, &st) != 0 || !S_ISREG(st.st_mode))
        return 0;
    FILE *f = fopen(log_path, "r");
    char line[512];
    int found = 0;
    while (f && !found && fgets(line, sizeof line, f))
        found = !strncmp(line, "run step ", 9);
    if (f)
        fclose(f);
    return found;
}

/* One stream the copier reads: its pipe, where it went, the partial line. */
typedef struct stream {
    int from, to;
    char line[8192];
    size_t n;
} stream;

/* A whole line (or what is left at the end) into the file. */
static void log_line(int fd, const char *s, size_t n, int *header)
{
    static const char tag[] = "thermo ", head[] = "thermo run step ";
    const size_t t = sizeof tag - 1, h = sizeof head - 1;
    const int is_head = n >= h && !memcmp(s, head, h);
    const int is_row = !is_head && n >= t && !memcmp(s, tag, t);
    if ((is_head && !*header) || is_row) {
        *header |= is_head;
        put(fd, s + t, n - t);
    } else {
        if (s[0] != '#')
            put(fd, "# ", 2);
        put(fd, s, n);
    }
    if (n == 0 || s[n - 1] != '\n')
        put(fd, "\n", 1);
}

static void take(stream *st, const char *buf, size_t r, int fd, int *header)
{
    for (size_t k = 0; k < r; k++) {
        st->line[st->n++] = buf[k];
        if (buf[k] == '\n' || st->n == sizeof st->line) {
            log_line(fd, st->line, st->n, header);
            st->n = 0;
        }
    }
}

static void copy_loop(stream *s, int fd)
{
    int header = has_header();
    char buf[8192];
    for (int open = 2; open > 0;) {
        struct pollfd p[2] = {{.fd = s[0].from, .events = POLLIN},
                              {.fd = s[1].from, .events = POLLIN}};
        if (poll(p, 2, -1) < 0) {
            if (errno == EINTR)
                continue;
            break;
        }
        for (int k = 0; k < 2; k++) {
            if (s[k].from < 0 || !(p[k].revents & (POLLIN | POLLHUP | POLLERR)))
                continue;
            ssize_t r = read(s[k].from, buf, sizeof buf);
            if (r < 0 && errno == EINTR)
                continue;
            if (r <= 0) {
                if (s[k].n)
                    log_line(fd, s[k].line, s[k].n, &header);
                close(s[k].from);
                s[k].from = -1;
                open--;
                continue;
            }
            put(s[k].to, buf, (size_t)r);
            take(&s[k], buf, (size_t)r, fd, &header);
        }
    }
}

int bg_log_start(const char *path, char *msg, size_t len)
{
    if (log_fd >= 0) {
        snprintf(msg, len, "a log is already kept in %s", log_path);
        return -1;
    }
    if (strlen(path) >= sizeof log_path) {
        snprintf(msg, len, "%s: the path is too long", path);
        return -1;
    }
    int fd = open(path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
    int po[2] = {-1, -1}, pe[2] = {-1, -1};
    const int failed = fd < 0 || pipe(po) != 0 || pipe(pe) != 0 ? 1
                       : write_header(fd) != 0                ? 2 : 0;
    if (failed) {
        snprintf(msg, len, failed == 1 ? "%s: %s" : "%s: cannot be written (%s)", path,
                 strerror(errno));
        if (fd >= 0)
            close(fd);
        for (int k = 0; k < 2; k++) {
            if (po[k] >= 0) close(po[k]);
            if (pe[k] >= 0) close(pe[k]);
        }
        return -1;
    }
    snprintf(log_path, sizeof log_path, "%s", path);
    fflush(NULL);
    pid_t pid = fork();
    if (pid == 0) {
        static const int stops[] = {SIGINT, SIGTERM, SIGHUP, SIGXCPU, SIGUSR1, SIGPIPE};
        for (size_t k = 0; k < sizeof stops / sizeof *stops; k++)
            signal(stops[k], SIG_IGN);
        close(po[1]);
        close(pe[1]);
        stream s[2] = {{.from = po[0], .to = STDOUT_FILENO}, {.from = pe[0], .to = STDERR_FILENO}};
        copy_loop(s, fd);
        _exit(0);
    }
    close(po[0]);
    close(pe[0]);
    if (pid < 0) {
        snprintf(msg, len, "%s: cannot start the process that writes it (%s)", path,
                 strerror(errno));
        close(po[1]);
        close(pe[1]);
        close(fd);
        return -1;
    }
    saved[0] = dup(STDOUT_FILENO);
    saved[1] = dup(STDERR_FILENO);
    dup2(po[1], STDOUT_FILENO);
    dup2(pe[1], STDERR_FILENO);
    close(po[1]);
    close(pe[1]);
    setvbuf(stdout, NULL, _IOLBF, 0);  /* lines as a terminal shows them, in order */
    copier = pid;
    log_fd = fd;
    return 0;
}

static int by_key(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

void bg_log_parameters(lua_State *L, int idx)
{
    if (log_fd < 0)
        return;
    idx = lua_absindex(L, idx);
    const char *keys[256];
    size_t n = 0;
    for (lua_pushnil(L); lua_next(L, idx); lua_pop(L, 1))
        if (lua_type(L, -2) == LUA_TSTRING && n < sizeof keys / sizeof *keys)
            keys[n++] = lua_tostring(L, -2);  /* alive: keys of the table */
    qsort(keys, n, sizeof *keys, by_key);
    char line[8192] = "# parameters:";
    size_t at = strlen(line);
    for (size_t k = 0; k < n && at < sizeof line; k++) {
        lua_getfield(L, idx, keys[k]);
        at += (size_t)snprintf(line + at, sizeof line - at, " %s=%s", keys[k],
                               luaL_tolstring(L, -1, NULL));
        lua_pop(L, 2);
    }
    fflush(NULL);  /* after what was printed before it */
    puts_fd(log_fd, line);
    puts_fd(log_fd, "\n");
}

void bg_log_finish(void)
{
    if (log_fd < 0)
        return;
    fflush(NULL);
    dup2(saved[0], STDOUT_FILENO);  /* the pipes' last ends here closed: the copier ends */
    dup2(saved[1], STDERR_FILENO);
    close(saved[0]);
    close(saved[1]);
    while (waitpid(copier, NULL, 0) < 0 && errno == EINTR)
        ;
    close(log_fd);
    log_fd = -1;
}

int bg_log_mute_stdout(void)
{
    fflush(stdout);
    const int null = open("/dev/null", O_WRONLY);
    const int kept = null < 0 ? -1 : dup(STDOUT_FILENO);
    if (kept >= 0)
        dup2(null, STDOUT_FILENO);
    if (null >= 0)
        close(null);
    return kept;
}

void bg_log_unmute_stdout(int kept)
{
    if (kept < 0)
        return;
    fflush(stdout);
    dup2(kept, STDOUT_FILENO);
    close(kept);
}
