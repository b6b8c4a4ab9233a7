/* progress.c — terminal progress, and the signals that stop a run: SIGINT
 * (Ctrl-C) and what batch systems send before they kill a job, SIGTERM
 * (SLURM, PBS at the time limit), SIGHUP, SIGXCPU (the CPU-time limit) and
 * SIGUSR1 (SLURM's --signal). Each only sets a flag: the run stops at its
 * next safe point, a measurement with a store after writing a checkpoint. */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"
#include "context.h"

#include <math.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>
#include <bagnold/measure.h>
#include <bagnold/observe.h>
#include <lauxlib.h>
#include <lua.h>

static lua_State *watched;  /* the script's state, stopped by a hook where Lua runs */

/* A repeated SIGINT is a person who will not wait for the checkpoint; a
 * batch system's signal is counted once, however often it comes (SLURM may
 * signal a worker itself and its parent, which forwards it). */
/* The hook a stop sets: Lua code that never enters the engine (a loop of
 * a script's own) is stopped at its next instruction, as the stock lua
 * stops it; the engine's own runs stop at their safe points, and never
 * see the hook, which runs only where Lua does. */
static void stop_lua(lua_State *L, lua_Debug *ar)
{
    (void)ar;
    lua_sethook(L, NULL, 0, 0);
    luaL_error(L, "interrupted by %s", bg_progress_signal_name(bg_progress_stop_signal()));
}

static void on_stop(int sig)
{
    if (bg_context.interrupted < (sig == SIGINT ? 100 : 1)) {
        bg_context.interrupted = bg_context.interrupted + 1;
        bg_context.stop_signal = sig;
    }
    if (watched)  /* lua_sethook may be called from a signal handler (lua.c does) */
        lua_sethook(watched, stop_lua, LUA_MASKCALL | LUA_MASKRET | LUA_MASKCOUNT, 1);
}

void bg_progress_watch(lua_State *L)
{
    watched = L;
}

static const int stop_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGXCPU, SIGUSR1};

int bg_progress_stop_signal(void)
{
    return bg_context.stop_signal ? bg_context.stop_signal : SIGINT;
}

const char *bg_progress_signal_name(int sig)
{
    static const char *const names[] = {"SIGINT", "SIGTERM", "SIGHUP", "SIGXCPU", "SIGUSR1"};
    for (size_t k = 0; k < sizeof stop_signals / sizeof *stop_signals; k++)
        if (stop_signals[k] == sig)
            return names[k];
    return "a signal";
}

void bg_progress_setup(void)
{
    struct sigaction sa;
    sa.sa_handler = on_stop;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    for (size_t k = 0; k < sizeof stop_signals / sizeof *stop_signals; k++)
        sigaction(stop_signals[k], &sa, NULL);
    bg_context.drawing = !bg_context.quiet && isatty(STDERR_FILENO);
}

void bg_progress_redirected(void)
{
    bg_context.drawing = 0;  /* stderr goes into a log now: thermo lines, never a bar */
}

void bg_progress_in_worker(void)
{
    bg_context.drawing = 0;  /* the parent draws; a worker's thermo lines still go to the log */
}

int bg_progress_thermo(void)
{
    return !bg_context.quiet
           && (bg_context.thermo_seconds > 0 || bg_context.thermo_steps > 0 || bg_context.thermo_strain > 0)
           && !isatty(STDERR_FILENO);
}

int bg_progress_verbose(void)
{
    return !bg_context.quiet;
}

/* The thermo header: the columns of thermo rows, with their units. */
static void thermo_header(void)
{
    static int done = 0;  /* once per process (a worker forked after it has it too) */
    if (done++)
        return;
    char stress[32], energy[32];
    snprintf(stress, sizeof stress, "%s", BG_STRESS);
    snprintf(energy, sizeof energy, "%s", BG_ENERGY);
    for (char *c = stress; *c; c++)
        *c = *c == ' ' ? '.' : *c;
    for (char *c = energy; *c; c++)
        *c = *c == ' ' ? '.' : *c;
    fprintf(stderr, "thermo run step strain[1] time[tau_e] p[%s] sigma[%s] mu[1] Z[1] Tg[%s] "
            "E[%s] wall[s] speed[particle-steps/s] ETA[s]\n", stress, stress, energy, energy);
}

/* Seconds left: what this process did in `elapsed` against what is left.
 * A resumed measurement's done counts the steps before its checkpoint,
 * which took this process no time (done0). */
static double eta_of(const bg_progress *p, double elapsed, double done)
{
    return done > p->done0 ? elapsed * (1.0 - done) / (done - p->done0) : NAN;
}

/* A thermo row, as LAMMPS prints one: where the run is and its state, in
 * the columns of thermo_header. */
static void thermo_line(bg_progress *p, const bg_system *s, double t, double done)
{
    bg_sample o;
    bg_observe(s, &o);
    const double pr = bg_tensor_pressure(o.total), sg = bg_tensor_shear(o.total);
    const double elapsed = t - p->start_time;
    const double speed = (double)(bg_system_steps(s) - p->steps0) * bg_system_N(s) / (elapsed > 0 ? elapsed : 1e-9);
    const double eta = eta_of(p, elapsed, done);
    thermo_header();
    fprintf(stderr, "thermo %s %lld %.10g %.10g %.6g %.6g %.5g %.4g %.5g %.6g %.1f %.3g %.0f\n",
            p->name ? p->name : p->what, (long long)bg_system_steps(s), bg_system_strain(s),
            bg_system_time(s), pr, sg, pr != 0 ? sg / pr : NAN, o.Z, o.Tg, o.E_el + o.E_kin,
            elapsed, speed, eta);
    fflush(stderr);
}

/* Whether a thermo row is due: thermo_seconds after the last, or past a
 * multiple of thermo_steps steps or of thermo_strain strain. */
static int thermo_due(const bg_progress *p, const bg_system *s, double t)
{
    const double e = 1e-9;  /* strain 3 reached as 2.9999999999 is strain 3 */
    const int64_t thermo_steps = bg_context.thermo_steps;
    const double thermo_strain = bg_context.thermo_strain;
    return (bg_context.thermo_seconds > 0 && t - p->last_thermo >= bg_context.thermo_seconds)
           || (thermo_steps > 0
               && bg_system_steps(s) / thermo_steps > p->last_thermo_step / thermo_steps)
           || (thermo_strain > 0 && floor(bg_system_strain(s) / thermo_strain + e)
                                        > floor(p->last_thermo_strain / thermo_strain + e));
}

int bg_progress_drawing(void)
{
    return bg_context.drawing;
}

const char *bg_progress_line_start(void)
{
    /* a worker's line to the terminal its parent's bar is on: clear the bar */
    return !bg_context.quiet && isatty(STDERR_FILENO) ? "\r\033[K" : "";
}

void bg_progress_tasks_line(char *buf, size_t len, long long done, long long total, int workers,
                            double elapsed)
{
    if (done > 0) {
        const double eta = elapsed * (double)(total - done) / (double)done;
        snprintf(buf, len, "parallel: %lld of %lld tasks done on %d workers, ETA %d:%02d", done,
                 total, workers, (int)eta / 60, (int)eta % 60);
    } else {  /* no task done yet: no speed to tell the time left from */
        snprintf(buf, len, "parallel: 0 of %lld tasks done on %d workers, ETA after the first",
                 total, workers);
    }
}

double bg_progress_wall(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

void bg_progress_begin(bg_progress *p, const bg_system *s, const char *what,
                       double target_strain, double target_time)
{
    p->what = what;
    p->start_time = p->last_draw = bg_progress_wall();
    p->strain0 = bg_system_strain(s);
    p->time0 = bg_system_time(s);
    p->steps0 = bg_system_steps(s);
    p->target_strain = target_strain;
    p->target_time = target_time;
    p->drawn = 0;
    p->defer = 0;
    p->name = NULL;
    p->last_thermo = p->start_time;
    p->last_thermo_step = p->steps0;
    p->last_thermo_strain = p->strain0;
    p->done0 = 0.0;
}


int bg_progress_update(void *user, const bg_system *s, double done)
{
    bg_progress *p = user;
    if (bg_context.interrupted > (p->defer ? 1 : 0))
        return 1;
    if (!bg_context.drawing && !bg_progress_thermo())
        return 0;
    double t = bg_progress_wall();
    if (!bg_context.drawing) {
        if (thermo_due(p, s, t)) {
            p->last_thermo = t;
            p->last_thermo_step = bg_system_steps(s);
            p->last_thermo_strain = bg_system_strain(s);
            thermo_line(p, s, t, done);
        }
        return 0;
    }
    if (t - p->last_draw < 0.2)
        return 0;
    p->last_draw = t;
    double elapsed = t - p->start_time;
    double rate = (double)(bg_system_steps(s) - p->steps0) * bg_system_N(s) / (elapsed > 0 ? elapsed : 1e-9);
    double eta = eta_of(p, elapsed, done);
    char where[96];
    if (isfinite(p->target_strain))
        snprintf(where, sizeof where, "strain %.4g of %.4g", bg_system_strain(s) - p->strain0,
                 p->target_strain);
    else
        snprintf(where, sizeof where, "time %.4g of %.4g", bg_system_time(s) - p->time0, p->target_time);
    fprintf(stderr, "\r\033[K%s: %s (%3.0f%%), %.3g particle-steps/s, ETA %d:%02d", p->what,
            where, 100 * done, rate, isfinite(eta) ? (int)eta / 60 : 0,
            isfinite(eta) ? (int)eta % 60 : 0);
    fflush(stderr);
    p->drawn = 1;
    return 0;
}

void bg_progress_end(bg_progress *p)
{
    if (p->drawn) {
        fprintf(stderr, "\r\033[K");
        fflush(stderr);
    }
}
