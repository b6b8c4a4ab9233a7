/* progress.c — terminal progress and the SIGINT flag. */
#define _POSIX_C_SOURCE 200809L
#include "progress.h"

#include <math.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

volatile sig_atomic_t bg_interrupted = 0;
static int draw_enabled = 0;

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
    draw_enabled = !quiet && isatty(STDERR_FILENO);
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
    p->strain0 = s->strain;
    p->time0 = s->time;
    p->steps0 = s->steps;
    p->target_strain = target_strain;
    p->target_time = target_time;
    p->drawn = 0;
    p->defer = 0;
}

int bg_progress_update(void *user, const bg_system *s, double done)
{
    bg_progress *p = user;
    if (bg_interrupted > (p->defer ? 1 : 0))
        return 1;
    if (!draw_enabled)
        return 0;
    double t = bg_progress_wall();
    if (t - p->last_draw < 0.2)
        return 0;
    p->last_draw = t;
    double elapsed = t - p->start_time;
    double rate = (double)(s->steps - p->steps0) * s->N / (elapsed > 0 ? elapsed : 1e-9);
    double eta = done > 0 ? elapsed * (1.0 - done) / done : NAN;
    char where[96];
    if (isfinite(p->target_strain))
        snprintf(where, sizeof where, "strain %.4g of %.4g", s->strain - p->strain0,
                 p->target_strain);
    else
        snprintf(where, sizeof where, "time %.4g of %.4g", s->time - p->time0, p->target_time);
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
