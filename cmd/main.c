/* main.c — the bagnold command, modelled on lua.c: the script runs under
 * lua_pcall with a message handler; errors print as `script.lua:LINE:
 * message` (with a traceback under --traceback, or for an internal error)
 * and exit 1; Ctrl-C (or SIGTERM, SIGHUP, SIGXCPU, SIGUSR1) stops the running system
 * at the next step boundary, closes what is open and exits 128 + the signal
 * (130 for Ctrl-C), saying how to resume. */
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "context.h"
#include "embedded.h"
#include "lbagnold.h"
#include <bagnold/system.h>
#include "log.h"
#include "lparallel.h"
#include "lstore.h"
#include "printable.h"
#include "progress.h"
#include "threads.h"
#ifdef BG_WITH_MPI
#include "lmpi.h"
#endif

static const char *progname = "bagnold";

static void usage(FILE *f)
{
    fprintf(f,
            "usage: %s run [-j K] [--threads T] [--shard I/N] [--quiet] [--resume] [--traceback]\n"
            "              [--thermo SECONDS] [--thermo-every STEPS|strain=X] [--log FILE]\n"
            "              [--estimate[=count]]\n"
            "              SCRIPT.lua [ARGS...]\n"
            "       %s run [options] -e 'lua code' [ARGS...]\n"
            "       %s plot RESULTS [FIGURE ...] [-o DIR] [--tag TAG]   (plot --help: the figures)\n"
            "       %s table RESULTS [--runs] [--tsv] | RESULTS --write\n"
            "       %s export FILE [NAME] --xyz OUT.xyz [--elements small=H,big=He]\n"
            "       %s export FILE [NAME] --lammps OUT.data\n"
            "       %s --version | --help\n\n"
            "Runs a Lua protocol with the bagnold module loaded (also as the\n"
            "global `bagnold`). ARGS are in `arg`; key=value ARGS are read with\n"
            "bagnold.args{key = default, ...}. A long run shows its progress on\n"
            "a terminal; off a terminal (a batch job's log) it prints a thermo line\n"
            "every --thermo SECONDS (default 60; 0: none), and every --thermo-every\n"
            "STEPS or strain=X, and a line per finished\n"
            "run; --quiet turns all that off. --log FILE (or log=FILE among the\n"
            "script's arguments) keeps what the terminal shows in FILE, after a\n"
            "header (version, command, the script's SHA-256, the parameters), every\n"
            "line '#'-commented but the thermo rows (pandas.read_csv(FILE,\n"
            "comment='#', sep=r'\\s+') reads them). Ctrl-C stops at a safe point\n"
            "(a sweep writing results stops at its next checkpoint). An error\n"
            "prints as `script.lua:LINE: message`; --traceback adds the Lua stack\n"
            "traceback (always shown for an internal error, a bug to report).\n"
            "--estimate runs the script but counts the work of every run, measure,\n"
            "ladder and sweep instead of doing it, and prints the runs, particle-steps\n"
            "and wall time it would take (a short calibration at each N and phi;\n"
            "--estimate=count: the runs and particle-steps alone, at once); the\n"
            "script's own standard output, its tables of NaN, is not shown.\n"
            "--resume continues a sweep's results directory: finished runs are\n"
            "skipped, an interrupted run continues from its last checkpoint.\n"
            "-j K runs independent tasks (a sweep's chains) K at a time in worker\n"
            "processes (default: one per core); --shard I/N runs only the I-th of\n"
            "N disjoint shares of them (cluster job arrays). Under mpirun the\n"
            "tasks are shared among the ranks. --threads T runs each system on T\n"
            "threads (default: one below 16384 disks, else the cores this\n"
            "process may use); results are the same for any T.\n"
            "plot draws the reference's figures from a results directory (PNG and\n"
            "SVG, by gnuplot), into RESULTS/figures unless -o DIR is given; of a\n"
            "profile's CSV or HDF5 file (bagnold.profile's; plot FILE.h5 NAME for one\n"
            "of a file's several), its velocity, phi, mu and I.\n"
            "table prints a results directory's points (or --runs) as CSV, as its\n"
            "summary.csv and runs.csv hold them (pandas.read_csv reads either).\n"
            "export writes a trajectory (measure{dump = ...}), snapshot or run\n"
            "file's configurations as extended XYZ, which OVITO opens (and ASE, with\n"
            "--elements: the species as chemical elements), or its last as a LAMMPS\n"
            "data file (read_data, atom_style sphere, 2d).\n",
            progname, progname, progname, progname, progname, progname, progname);
}

/* "bagnold VERSION (Lua ...; threads: ...; MPI: ...; HDF5: yes)", for
 * --version and the log's header. */
static const char *version_line(void)
{
#ifdef BG_WITH_MPI
    const char *with_mpi = "yes";
#else
    const char *with_mpi = "no";
#endif
    static char line[256];
    snprintf(line, sizeof line, "bagnold %s (Lua %s.%s; threads: %s; MPI: %s; HDF5: yes)",
             BG_VERSION, LUA_VERSION_MAJOR, LUA_VERSION_MINOR,
             bg_system_threads_available() ? "OpenMP" : "no", with_mpi);
    return line;
}

static void version(void)
{
    puts(version_line());
}

static int parse_jobs(const char *text, int *jobs)
{
    char *end;
    long k = strtol(text, &end, 10);
    if (*text == '\0' || *end != '\0' || k < 1 || k > 4096) {
        fprintf(stderr, "%s: -j %s: the number of jobs must be a whole number from 1 to 4096\n",
                progname, text);
        return 0;
    }
    *jobs = (int)k;
    return 1;
}

/* --thermo-every N (steps) or strain=X: thermo rows as often, too, into
 * the run context's fields. */
static int parse_thermo_every(const char *text, bg_run_context *run)
{
    char *end;
    const int strain = !strncmp(text, "strain=", 7);
    const char *num = strain ? text + 7 : !strncmp(text, "steps=", 6) ? text + 6 : text;
    double v = strtod(num, &end);
    if (*num == '\0' || *end != '\0' || !(v > 0) || (!strain && v != floor(v)) || v > 9e18) {
        fprintf(stderr, "%s: --thermo-every %s: give a whole number of steps, or strain=X "
                "(X > 0)\n", progname, text);
        return 0;
    }
    run->thermo_steps = strain ? 0 : (int64_t)v;
    run->thermo_strain = strain ? v : 0;
    return 1;
}

/* Whether a chunk is one of the library's embedded modules, not the user's. */
static int library_chunk(const char *source)
{
    for (const bg_embedded *e = bg_lua_embedded; e->module; e++)
        if (source[0] == '@' && !strcmp(source + 1, e->path))
            return 1;
    return 0;
}

/* The user's line that led to the error: the innermost frame of a Lua
 * chunk that is not the library's; 0 if there is none. */
static int user_line(lua_State *L, char *where, size_t len)
{
    lua_Debug ar;
    for (int level = 1; lua_getstack(L, level, &ar); level++) {
        if (!lua_getinfo(L, "Sl", &ar) || ar.currentline <= 0 || library_chunk(ar.source))
            continue;
        snprintf(where, len, "%s:%d:", ar.short_src, ar.currentline);
        return 1;
    }
    return 0;
}

static int show_traceback = 0;  /* --traceback */

/* Whether an error is bagnold's own fault, not the user's: one the Lua VM
 * or a standard function raised (attempt to index nil, bad argument #2 to
 * 'format', ...) with the library's Lua code the innermost on the stack.
 * bagnold's own checks never word a message so. */
static int internal_error(lua_State *L, const char *msg)
{
    lua_Debug ar;
    for (int level = 1; lua_getstack(L, level, &ar); level++) {
        if (!lua_getinfo(L, "Sl", &ar) || ar.currentline <= 0)
            continue;  /* a C function: what called it decides */
        if (!library_chunk(ar.source))
            return 0;
        const char *rest = strstr(msg, ": ");
        rest = rest ? rest + 2 : msg;
        static const char *const vm[] = {"attempt to ", "stack overflow", "table index is ",
                                         "bad argument #", NULL};
        for (int k = 0; vm[k]; k++)
            if (!strncmp(rest, vm[k], strlen(vm[k])))
                return 1;
        return 0;
    }
    return 0;
}

/* The position "CHUNK.lua:LINE:" a message starts with, if any: its length
 * (up to the second colon) and whether the chunk is the library's. */
static size_t message_position(const char *msg, int *in_library)
{
    const char *dot = strstr(msg, ".lua:");
    const char *colon = dot ? strchr(dot + 5, ':') : NULL;
    *in_library = 0;
    if (!colon || colon[1] != ' ' || dot - msg > 255 || memchr(msg, ' ', (size_t)(dot - msg))
        || memchr(msg, '\n', (size_t)(colon - msg)))
        return 0;
    char source[300];
    snprintf(source, sizeof source, "@%.*s", (int)(dot + 4 - msg), msg);
    *in_library = library_chunk(source);
    return (size_t)(colon - msg);
}

/* Makes the message name the user's line: an error raised inside the
 * library (or by C with no line) is told as the user's line's, with where
 * the library raised it after; a message that names a line of the user's
 * already is left as it is. A user's error is that message alone; with
 * --traceback, or for an internal error (a bug to report), the stack
 * traceback follows. */
static int message_handler(lua_State *L)
{
    const char *msg = lua_tostring(L, 1);
    if (!msg) {
        if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING)
            return 1;
        msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
    }
    char where[512];
    int in_library;
    size_t at = message_position(msg, &in_library);
    int user = (at == 0 || in_library) && user_line(L, where, sizeof where);
    if (user && !strncmp(where, "(bagnold ", 9) && strchr(where, ')')) {
        /* a tool's one-line chunk, "(bagnold plot):1:": the user wrote no
         * line, so the message is the tool's alone, "bagnold plot: ..." */
        char *close = strchr(where, ')');
        close[0] = ':';
        close[1] = '\0';
        const char *rest = msg + (at > 0 ? at + 2 : 0);
        msg = strncmp(rest, where + 1, strlen(where + 1)) == 0  /* it says so already */
                  ? lua_pushstring(L, rest)
                  : lua_pushfstring(L, "%s %s", where + 1, rest);
        user = 0;
    }
    if (user && strncmp(msg, where, strlen(where)) != 0) {  /* (command line):1: has no .lua */
        if (at > 0)
            msg = lua_pushfstring(L, "%s %s (raised at %s)", where, msg + at + 2,
                                  lua_pushlstring(L, msg, at));
        else
            msg = lua_pushfstring(L, "%s %s", where, msg);
    }
    if (show_traceback || internal_error(L, lua_tostring(L, 1) ? lua_tostring(L, 1) : ""))
        luaL_traceback(L, L, msg, 1);
    else
        lua_pushstring(L, msg);
    return 1;
}

/* Runs the chunk on the stack top with the script arguments. */
static int docall(lua_State *L, int nargs)
{
    int base = lua_gettop(L) - nargs;
    lua_pushcfunction(L, message_handler);
    lua_insert(L, base);
    int status = lua_pcall(L, nargs, 0, base);
    lua_remove(L, base);
    return status;
}

/* What the command line asks for. */
typedef struct command {
    bg_run_context run;  /* what it chooses for the whole script: the run context */
    int jobs, shard, shards;
    const char *log;     /* --log FILE, or NULL */
    const char *code;    /* -e CODE, or a tool's; NULL: a script */
    const char *script;  /* the chunk's name */
    int first;           /* argv[first..] are the script's arguments */
    int argc;
    char **argv;
} command;

/* The options of bagnold run, from argv[*a] on; 0, or an exit status. */
static int run_options(command *c, int *a)
{
    int argc = c->argc;
    char **argv = c->argv;
    for (; *a < argc && argv[*a][0] == '-' && argv[*a][1]; (*a)++) {
        const char *opt = argv[*a], *value = *a + 1 < argc ? argv[*a + 1] : NULL;
        char *end, tail;
        if (!strcmp(opt, "--quiet") || !strcmp(opt, "-q")) {
            c->run.quiet = 1;
        } else if (!strcmp(opt, "--traceback")) {
            show_traceback = 1;
        } else if (!strcmp(opt, "--resume")) {
            c->run.resuming = 1;
        } else if (!strcmp(opt, "--estimate")) {
            c->run.estimating = 1;
        } else if (!strcmp(opt, "--estimate=count")) {
            c->run.estimating = 2;  /* the work counted, not timed: no calibration */
        } else if (!strcmp(opt, "--thermo") && value) {
            double t = strtod(argv[++*a], &end);
            if (*end || !(t >= 0)) {
                fprintf(stderr, "%s: --thermo %s: give the seconds between thermo lines "
                        "(0: none)\n", progname, value);
                return 2;
            }
            c->run.thermo_seconds = t;
        } else if (!strcmp(opt, "--log") && value) {
            c->log = argv[++*a];
        } else if (!strcmp(opt, "--thermo-every") && value) {
            if (!parse_thermo_every(argv[++*a], &c->run))
                return 2;
        } else if ((!strcmp(opt, "-j") || !strcmp(opt, "--jobs")) && value) {
            if (!parse_jobs(argv[++*a], &c->jobs))
                return 2;
        } else if (!strncmp(opt, "-j", 2) || !strncmp(opt, "--jobs=", 7)) {
            if (!parse_jobs(opt + (opt[1] == 'j' ? 2 : 7), &c->jobs))
                return 2;
        } else if (!strcmp(opt, "--threads") && value) {
            long t = strtol(argv[++*a], &end, 10);
            if (*end || t < 1 || t > 4096) {
                fprintf(stderr, "%s: --threads %s: give a whole number from 1 to 4096\n",
                        progname, value);
                return 2;
            }
            c->run.threads = (int)t;
        } else if (!strcmp(opt, "--shard") && value) {
            if (sscanf(argv[++*a], "%d/%d%c", &c->shard, &c->shards, &tail) != 2
                || c->shards < 1 || c->shard < 1 || c->shard > c->shards) {
                fprintf(stderr, "%s: --shard %s: give I/N with 1 <= I <= N\n", progname, value);
                return 2;
            }
        } else if (!strcmp(opt, "-e") && value) {
            c->code = argv[++*a];
        } else if (!strcmp(opt, "--")) {
            (*a)++;
            break;
        } else {
            fprintf(stderr, "%s: unknown option '%s'\n", progname, opt);
            usage(stderr);
            return 2;
        }
    }
    return 0;
}

/* The command line: the command (run, or a tool) and its options; 0 to
 * go on, or an exit status (after --help, --version or a mistake). */
static int parse_command(command *c)
{
    int argc = c->argc;
    char **argv = c->argv;
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : -1;
    }
    if (!strcmp(argv[1], "--version")) {
        version();
        return -1;
    }
    /* bagnold TOOL ARGS... is bagnold run -e 'require("bagnold.MODULE").main(...)' ARGS...
     * (plot's module is bagnold.figures, the reference's figures, or for a
     * profile's CSV or file bagnold.profile; no tail call, which would take the
     * tool's chunk off the stack that names its errors) */
    static const struct { const char *name, *code, *chunk; } tools[] = {
        {"plot", "if tostring((...)):match('%.csv$') or tostring((...)):match('%.h5$') then "
                 "require('bagnold.profile').main(...) "
                 "else require('bagnold.figures').main(...) end", "=(bagnold plot)"},
        {"table", "require('bagnold.table').main(...)", "=(bagnold table)"},
        {"export", "require('bagnold.export').main(...)", "=(bagnold export)"},
    };
    for (size_t t = 0; t < sizeof tools / sizeof tools[0]; t++)
        if (!strcmp(argv[1], tools[t].name)) {  /* a tool: no run options */
            c->code = tools[t].code;
            c->script = tools[t].chunk;
            c->first = 2;
            return 0;
        }
    if (strcmp(argv[1], "run")) {
        fprintf(stderr, "%s: unknown command '%s'\n", progname, argv[1]);
        usage(stderr);
        return 2;
    }
    int a = 2, st = run_options(c, &a);
    if (st)
        return st;
    if (!c->code && a >= argc) {
        fprintf(stderr, "%s: run needs a script or -e 'code'\n", progname);
        return 2;
    }
    c->script = c->code ? "=(command line)" : argv[a++];
    c->first = a;
    return 0;
}

/* Under --estimate, after the script: what it would have cost. */
static int report_estimate(lua_State *L, const command *c)
{
    lua_pushcfunction(L, message_handler);
    lua_getglobal(L, "require");
    lua_pushliteral(L, "bagnold.estimate");
    int status = lua_pcall(L, 1, 1, -3);
    if (status == LUA_OK) {
        lua_getfield(L, -1, "report");
        lua_pushinteger(L, bg_lua_cores());
        lua_pushboolean(L, c->run.estimating == 2);
        status = lua_pcall(L, 2, 0, -5);
    }
    return status;
}

/* The protected main, as lua.c's pmain: the libraries, arg, the script
 * and its arguments. Pushes the status of the script's run (a message
 * below it on failure). */
static int pmain(lua_State *L)
{
    const command *c = lua_touserdata(L, 1);
    luaL_openlibs(L);
    bg_lua_preload(L);
    luaL_requiref(L, "bagnold", luaopen_bagnold, 1);  /* bagnold.resuming and the like: bg_context's */
    lua_pop(L, 1);
    if (c->run.estimating) {  /* the listener of their work (bagnold.on_work) */
        lua_getglobal(L, "require");
        lua_pushliteral(L, "bagnold.estimate");
        lua_call(L, 1, 0);
    }
    lua_createtable(L, c->argc - c->first, 1);  /* arg: the script at 0, its arguments from 1 */
    lua_pushstring(L, c->code ? "-e" : c->script);
    lua_rawseti(L, -2, 0);
    for (int k = c->first; k < c->argc; k++) {
        lua_pushstring(L, c->argv[k]);
        lua_rawseti(L, -2, k - c->first + 1);
    }
    lua_setglobal(L, "arg");
    int status = c->code ? luaL_loadbuffer(L, c->code, strlen(c->code), c->script)
                         : luaL_loadfile(L, c->script);
    if (status == LUA_OK) {
        for (int k = c->first; k < c->argc; k++)
            lua_pushstring(L, c->argv[k]);
        /* under --estimate the script's own output is its tables of NaN,
         * headers over nothing: only the cost, on stderr, is printed */
        const int saved = c->run.estimating ? bg_log_mute_stdout() : -1;
        status = docall(L, c->argc - c->first);
        bg_log_unmute_stdout(saved);
    }
    if (status == LUA_OK && c->run.estimating)
        status = report_estimate(L, c);
    lua_pushinteger(L, status);
    return status == LUA_OK ? 1 : 2;  /* a failure: its message, then its status */
}

/* A word in a command line a shell reads back as it is: quoted if need be. */
static void shell_word(FILE *f, const char *w)
{
    if (*w && strspn(w, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                        "_-+=.,/:@%") == strlen(w)) {
        fputs(w, f);
        return;
    }
    fputc('\'', f);
    for (; *w; w++) {
        if (*w == '\'')
            fputs("'\\'", f);  /* closes the quote, an escaped ', and reopens */
        fputc(*w, f);
    }
    fputc('\'', f);
}

/* After a stop signal: which, and the command that continues from the
 * checkpoints written (this one, with --resume), where a results
 * directory was written; a script that wrote none has nothing to resume. */
static void tell_resume(const command *c)
{
    fprintf(stderr, "%s: interrupted by %s", progname,
            bg_progress_signal_name(bg_progress_stop_signal()));
    if (strcmp(c->argv[1], "run")) {  /* a tool: nothing to resume */
        fputs("\n", stderr);
        return;
    }
    if (!bg_lua_store_opened_to_write()) {
        fputs("; it wrote no results directory, so there is nothing to resume\n", stderr);
        return;
    }
    fputs("; a sweep with a results directory continues from its checkpoints with:\n  ",
          stderr);
    for (int k = 0; k < c->argc; k++) {
        shell_word(stderr, c->argv[k]);
        fputc(' ', stderr);
        if (k == 1 && !c->run.resuming)
            fputs("--resume ", stderr);
    }
    fputs("\n", stderr);
}

int main(int argc, char **argv)
{
    if (argc >= 1 && argv[0] && argv[0][0])
        progname = argv[0];
    command c = {.run = bg_context, .shard = 1, .shards = 1, .argc = argc, .argv = argv};
    int st = parse_command(&c);
    if (st)
        return st < 0 ? 0 : st;
    /* the run context: what the command line chose for the whole script */
    c.run.shard = c.shard - 1;
    c.run.shards = c.shards;
    bg_context = c.run;
    bg_progress_setup();  /* SIGINT counted from here on (bg_mpi_start may raise it) */
    const bg_mpi_ops *mpi = NULL;
#ifdef BG_WITH_MPI
    if (bg_mpi_launched() && !(mpi = bg_mpi_start(&c.argc, &c.argv))) {
        fprintf(stderr, "%s: MPI_Init failed\n", progname);
        return 1;
    }
#endif
    bg_lua_parallel_set_mpi(mpi);
    bg_log_command(version_line(), argc, argv, c.code ? NULL : c.script, c.code);
    if (c.log && (!mpi || mpi->rank() == 0)) {  /* rank 0 keeps the job's log */
        char msg[1200];
        if (bg_log_start(c.log, msg, sizeof msg) != 0) {
            fprintf(stderr, "%s: --log: %s\n", progname, msg);
            return 1;
        }
        bg_progress_redirected();
    }
    /* under MPI each rank is one worker; alone, one worker per core */
    bg_context.jobs = c.jobs ? c.jobs : mpi ? 1 : bg_lua_cores();
    if (mpi && mpi->rank() > 0 && !freopen("/dev/null", "w", stdout))
        fprintf(stderr, "%s: cannot silence rank %d's output\n", progname, mpi->rank());
    lua_State *L = luaL_newstate();
    if (!L) {
        fprintf(stderr, "%s: cannot create the Lua state: out of memory\n", progname);
        return 1;
    }
    lua_pushcfunction(L, pmain);
    lua_pushlightuserdata(L, &c);
    bg_progress_watch(L);  /* a script's own loop stops on a signal too */
    int status = lua_pcall(L, 1, LUA_MULTRET, 0);  /* an error opening the libraries, too */
    bg_progress_watch(NULL);
    const int ran = status == LUA_OK;  /* pmain returned: its status, a message below */
    if (ran)
        status = (int)lua_tointeger(L, -1);
    int rc = 0;
    if (status != LUA_OK) {
        const char *msg = lua_tostring(L, ran ? -2 : -1);
        if (bg_context.interrupted) {
            if (!mpi || mpi->rank() == 0)  /* rank 0 says it for all */
                tell_resume(&c);
        } else {
            /* a message may quote a file's text (a run's name, a tag):
             * its control characters are escaped, never sent raw */
            char *shown = msg ? bg_printable_dup(msg, "\n\t") : NULL;
            fprintf(stderr, "%s: %s\n", progname, shown ? shown : msg ? msg
                                                   : "(error object is not a string)");
            free(shown);
        }
        rc = bg_context.interrupted ? 128 + bg_progress_stop_signal() : 1;
    }
    lua_close(L);  /* closes systems and files still open */
    bg_log_finish();
#ifdef BG_WITH_MPI
    if (mpi)
        bg_mpi_stop(rc);
#endif
    return rc;
}
