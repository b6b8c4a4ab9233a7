/* progress.c — terminal progress and the SIGINT flag. */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <math.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>
#include "observe.h"

volatile sig_atomic_t bg_interrupted = 0;
static int draw_enabled = 0;
static int quiet_mode = 0;
static double thermo_every = 60.0;  /* seconds between thermo lines; 0: none */

static void on_sigint(int sig)
{
    (void)sig;
    if (bg_interrupted < 100)
        bg_interrupted = bg_interrupted + 1;
}

void bg_progress_setup(int quiet)
{
    struct sigaction sa;
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    sigaction(SIGINT, &sa, NULL);
    quiet_mode = quiet;
    draw_enabled = !quiet && isatty(STDERR_FILENO);
}

void bg_progress_set_thermo(double seconds)
{
    thermo_every = seconds > 0 ? seconds : 0;
}

void bg_progress_in_worker(void)
{
    draw_enabled = 0;  /* the parent draws; a worker's thermo lines still go to the log */
}

int bg_progress_thermo(void)
{
    return !quiet_mode && thermo_every > 0 && !isatty(STDERR_FILENO);
}

int bg_progress_verbose(void)
{
    return !quiet_mode;
}

/* A thermo line, as LAMMPS prints one: where the run is and its state. */
static void thermo_line(bg_progress *p, const bg_system *s, double t, double done)
{
    bg_sample o;
    bg_observe(s, &o);
    const double pr = bg_tensor_pressure(o.total), sg = bg_tensor_shear(o.total);
    const double elapsed = t - p->start_time;
    const double speed = (double)(bg_system_steps(s) - p->steps0) * bg_system_N(s) / (elapsed > 0 ? elapsed : 1e-9);
    const double eta = done > 0 ? elapsed * (1.0 - done) / done : NAN;
    fprintf(stderr, "thermo %s step %lld strain %.6g p %.6g sigma %.6g mu %.5g Z %.4g Tg %.5g "
            "E %.6g particle-steps/s %.3g ETA %d:%02d:%02d\n", p->name ? p->name : p->what,
            (long long)bg_system_steps(s), bg_system_strain(s), pr, sg, pr != 0 ? sg / pr : NAN, o.Z, o.Tg,
            o.E_el + o.E_kin, speed, isfinite(eta) ? (int)eta / 3600 : 0,
            isfinite(eta) ? (int)eta / 60 % 60 : 0, isfinite(eta) ? (int)eta % 60 : 0);
    fflush(stderr);
}

int bg_progress_drawing(void)
{
    return draw_enabled;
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
}

int bg_progress_update(void *user, const bg_system *s, double done)
{
    bg_progress *p = user;
    if (bg_interrupted > (p->defer ? 1 : 0))
        return 1;
    if (!draw_enabled && !bg_progress_thermo())
        return 0;
    double t = bg_progress_wall();
    if (!draw_enabled) {
        if (t - p->last_thermo >= thermo_every) {
            p->last_thermo = t;
            thermo_line(p, s, t, done);
        }
        return 0;
    }
    if (t - p->last_draw < 0.2)
        return 0;
    p->last_draw = t;
    double elapsed = t - p->start_time;
    double rate = (double)(bg_system_steps(s) - p->steps0) * bg_system_N(s) / (elapsed > 0 ? elapsed : 1e-9);
    double eta = done > 0 ? elapsed * (1.0 - done) / done : NAN;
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
