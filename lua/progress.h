/* progress.h — the progress line of long runs, and Ctrl-C.
 *
 * One updating line on stderr (strain reached of the target, particle-steps
 * per second, ETA), only when stderr is a terminal and not --quiet. When
 * stderr is not a terminal (a batch job's log), thermo rows instead,
 * every --thermo seconds (default 60; 0: none) and --thermo-every steps
 * or strain: "thermo" and the run's name, step, strain, time, p, sigma,
 * mu, Z, T_g, energy, wall seconds, particle-steps/s and ETA seconds, under
 * a header line "thermo run step strain[1] ..." naming them with units. SIGINT,
 * SIGTERM, SIGHUP, SIGXCPU and SIGUSR1 set a flag that the next progress
 * check turns into a stop at a safe point (between steps): the run raises
 * "interrupted" and the host exits 128 + the signal's number (130 for
 * SIGINT). A measurement that writes checkpoints defers the stop to its
 * next sample, so that what it did is saved; a second Ctrl-C stops at once
 * (a batch system's signal, repeated, does not). */
#ifndef BG_LUA_PROGRESS_H
#define BG_LUA_PROGRESS_H

#include <stddef.h>
#include <bagnold/system.h>

/* The signal of the last stop request (SIGINT if none came). */
int bg_progress_stop_signal(void);

/* "SIGTERM" and the like, for messages. */
const char *bg_progress_signal_name(int sig);

/* Seconds on a monotonic clock. */
double bg_progress_wall(void);

/* Installs the handlers of the stop signals and decides whether to draw
 * (bg_context.quiet: never). */
void bg_progress_setup(void);

/* The Lua state a stop signal interrupts where it runs Lua code (NULL:
 * none): a hook raises "interrupted by SIGTERM" at its next instruction. */
struct lua_State;
void bg_progress_watch(struct lua_State *L);

/* Whether progress is drawn (a terminal, not --quiet). */
/* What a line written to stderr starts with so that it does not run into
 * a progress bar drawn there (by this process or a -j parent): "\r\033[K"
 * on a terminal, else "". */
const char *bg_progress_line_start(void);

/* The line of -j's progress: tasks done of total, and the time left
 * (none before the first task is done, when there is nothing to tell it from). */
void bg_progress_tasks_line(char *buf, size_t len, long long done, long long total, int workers,
                            double elapsed);

int bg_progress_drawing(void);

/* stderr now goes into a log (log.h): no drawing, thermo lines. */
void bg_progress_redirected(void);

/* In a worker process: no drawing (the parent draws), thermo lines as set. */
void bg_progress_in_worker(void);

/* Whether thermo lines are printed (stderr not a terminal, not --quiet). */
int bg_progress_thermo(void);

/* Whether anything beside results may be printed (not --quiet). */
int bg_progress_verbose(void);

typedef struct bg_progress {
    const char *what;       /* "run" or "measure" */
    double start_time;      /* wall clock at the start */
    double last_draw;
    double strain0, time0;
    int64_t steps0;
    double target_strain;   /* NaN: show time instead */
    double target_time;
    int drawn;
    int defer;              /* let the first Ctrl-C through to the next sample */
    const char *name;       /* the run's name in thermo lines (NULL: what) */
    double last_thermo;     /* wall clock, step and strain of the last thermo row */
    int64_t last_thermo_step;
    double last_thermo_strain;
    double done0;           /* the fraction done before this process began (a resume's) */
} bg_progress;

void bg_progress_begin(bg_progress *p, const bg_system *s, const char *what,
                       double target_strain, double target_time);

/* The core's progress callback (user = bg_progress *). */
int bg_progress_update(void *user, const bg_system *s, double done);

/* Clears the line. */
void bg_progress_end(bg_progress *p);

#endif
