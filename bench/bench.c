/* bench.c — ns per particle-step of the engine, run by hand.
 *
 *   bagnold_bench [--quick] [--threads T] [--cache DIR] [--skin S] [N:phi ...]
 *
 * For each system (default: N = 1024 at phi = 0.80 and 0.60, 16384 and
 * 262144 at 0.80; Q = 1, rate = 1e-4) it shears from a random start to a
 * steady state, then times plain stepping and a measuring run (a sample
 * every 0.01 strain, contact events tracked), five repeats each, and
 * prints the medians, with the list's pairs and the contacts per disk
 * (the work of the force loop). The repeats go round the systems in turn
 * (bench()), and "vs first" is each system's cost over the first's. With
 * --threads T, plain stepping on T threads is timed too, each repeat
 * right after the one-thread repeat, and the speed-up is the ratio of the
 * medians.
 *
 * A random start takes a long shear to forget: its overlaps explode into
 * a granular temperature that collisions take strains to carry away, and
 * while it lasts there are more contacts and more rebuilds. Measured at
 * N = 1024: T_g fell 15-fold and the steps per rebuild rose from 940 to
 * 2600-2900 over 5 strain at phi = 0.80, and over 10 at phi = 0.60 (from
 * 380 to 2900-3100); at 16384 the steps per rebuild settled after 6. So
 * a random start is sheared WARM_STRAIN, and a system of 16384 k^2 disks
 * starts from k x k tiles of the steady 16384 and is sheared HEAL_STRAIN
 * to heal the seams (a random start of 262144 disks still had 1.5 times
 * the contacts of the steady state after 1.3 strain). --quick shears a
 * tenth of that, so its states are not steady: a check that the bench
 * runs, not figures to quote. --cache DIR keeps each steady state as a
 * snapshot there, so it is paid once. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <bagnold/measure.h>
#include <bagnold/observe.h>
#include <bagnold/store.h>
#include <bagnold/system.h>
#include "integrate.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int compare(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}



static void die(const char *what, const char *msg)
{
    fprintf(stderr, "bagnold_bench: %s: %s\n", what, msg);
    exit(1);
}

static double skin = 0.0;  /* --skin: 0 keeps the default */

#define TILE_N 16384 /* larger systems start from tiles of this one */
#define WARM_STRAIN 10.0 /* from a random start, up to TILE_N */
#define HEAL_STRAIN 0.5  /* for the seams of tiles */

/* k x k copies of a steady state, side by side at strain 0, each moving
 * with the affine flow of its place: the local structure of a steady
 * state at once (only the seams need a little shear to heal), where a
 * random start of 262144 disks takes tens of strains to forget itself. */
static bg_system *tiled(bg_system *base, int k)
{
    const int n = base->N, N = n * k * k;
    const double L = base->box.L, rate = base->params.rate;
    double *a = malloc(5 * sizeof(double) * n), *b = malloc(5 * sizeof(double) * N);
    if (!a || !b)
        die("tiling", "out of memory");
    bg_system_state(base, a, a + n, a + 2 * n, a + 3 * n);
    bg_system_diameters(base, a + 4 * n);
    for (int t = 0, m = 0; t < k * k; t++)
        for (int i = 0; i < n; i++, m++) {
            const double shift_y = (t / k - 0.5 * (k - 1)) * L;
            b[m] = a[i] + (t % k - 0.5 * (k - 1)) * L;
            b[N + m] = a[n + i] + shift_y;
            b[2 * N + m] = a[2 * n + i] + rate * shift_y;
            b[3 * N + m] = a[3 * n + i];
            b[4 * N + m] = a[4 * n + i];
        }
    bg_params p = base->params;
    p.N = N;
    char msg[512];
    bg_system *s;
    if (bg_system_create_state(&p, k * L, 0.0, b, b + N, b + 2 * N, b + 3 * N, b + 4 * N, &s,
                               msg, sizeof msg) != BG_OK)
        die("tiling", msg);
    free(a);
    free(b);
    return s;
}

/* One benchmarked case: N disks at phi, Q and rate, at the paper's step
 * or the accurate one. */
typedef struct bench_case {
    int N;
    double phi, Q, rate;
    int accurate;
} bench_case;

#define SLOW_STRAIN 0.3  /* from the steady state at 1e-4 down to a slower rate */

static bg_system *steady(int N, double phi, int quick, int threads, const char *cache);

/* The steady state at a case's Q, rate and step: the one at Q = 1 and
 * 1e-4 (steady, below), then sheared SLOW_STRAIN at the case's own (a
 * campaign's rung starts from the one above it, too); cached as well. */
static bg_system *steady_at(bench_case c, int quick, int threads, const char *cache)
{
    bg_system *s = steady(c.N, c.phi, quick, threads, cache);
    if (c.Q == 1.0 && c.rate == 1e-4 && !c.accurate)
        return s;
    char msg[512], path[1024] = "";
    if (cache)
        snprintf(path, sizeof path, "%s/steady-N%d-phi%g-Q%g-rate%g-%s-skin%g.h5", cache, c.N,
                 c.phi, c.Q, c.rate, c.accurate ? "accurate" : "paper", s->params.skin);
    bg_system *t = NULL;
    if (cache && bg_snapshot_load(path, NULL, &t, msg, sizeof msg) == BG_OK) {
        bg_system_destroy(s);
        return t;
    }
    bg_params p = s->params;
    p.Q = c.Q;
    p.dt = c.accurate ? bg_params_accurate_dt(&p) : bg_params_default_dt(c.Q);
    double *a = malloc(5 * sizeof(double) * c.N);
    if (!a)
        die("state", "out of memory");
    bg_system_state(s, a, a + c.N, a + 2 * c.N, a + 3 * c.N);
    bg_system_diameters(s, a + 4 * c.N);
    if (bg_system_create_state(&p, s->box.L, s->strain, a, a + c.N, a + 2 * c.N,
                               a + 3 * c.N, a + 4 * c.N, &t, msg, sizeof msg) != BG_OK)
        die("slow state", msg);
    free(a);
    bg_system_destroy(s);
    bg_system_set_rate(t, c.rate);
    int64_t steps;
    bg_steps_for_strain(t, (quick ? 0.1 : 1.0) * SLOW_STRAIN, &steps);
    bg_system_set_threads(t, threads);
    if (bg_advance(t, steps, NULL, NULL) != BG_OK)
        die("slowing down", bg_system_error(t));
    bg_system_set_threads(t, 1);
    if (cache && !quick && bg_snapshot_save(path, "steady", t, 1, msg, sizeof msg) != BG_OK)
        die("cache", msg);
    return t;
}

/* The steady state of N disks at phi: from the cache, or sheared to it
 * from a random start (or, above TILE_N, from tiles of a smaller one). */
static bg_system *steady(int N, double phi, int quick, int threads, const char *cache)
{
    bg_params p;
    bg_params_init(&p);
    p.N = N;
    p.phi = phi;
    p.Q = 1.0;
    p.rate = 1e-4;
    if (skin > 0)
        p.skin = skin;
    int k = 1;
    while (TILE_N * (k + 1) * (k + 1) <= N)
        k++;
    const int tiles = N > TILE_N && N == TILE_N * k * k;
    const double strain = (quick ? 0.1 : 1.0) * (tiles ? HEAL_STRAIN : WARM_STRAIN);
    char msg[512], path[1024] = "";
    bg_system *s = NULL;
    if (cache)
        snprintf(path, sizeof path, "%s/steady-N%d-phi%g-skin%g-warm%g.h5", cache, N, phi,
                 p.skin, strain);
    if (cache && bg_snapshot_load(path, NULL, &s, msg, sizeof msg) == BG_OK)
        return s;
    if (tiles) {
        bg_system *base = steady(TILE_N, phi, quick, threads, cache);
        s = tiled(base, k);
        bg_system_destroy(base);
    } else if (bg_system_create(&p, &s, msg, sizeof msg) != BG_OK) {
        die("create", msg);
    }
    int64_t warm;
    bg_steps_for_strain(s, strain, &warm);
    bg_system_set_threads(s, threads);  /* the same numbers, sooner */
    if (bg_advance(s, warm, NULL, NULL) != BG_OK)
        die("warm-up", bg_system_error(s));
    bg_system_set_threads(s, 1);
    if (cache && !quick && bg_snapshot_save(path, "steady", s, 1, msg, sizeof msg) != BG_OK)
        die("cache", msg);
    return s;
}

#define REPEATS 5
#define MAX_SYSTEMS 16

/* The median of n <= REPEATS values, left in their order (the rounds of
 * two systems are paired by index). */
static double median(const double *values, int n)
{
    double v[REPEATS];
    memcpy(v, values, (size_t)n * sizeof *v);
    qsort(v, (size_t)n, sizeof *v, compare);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* One benchmarked system and its timings, ns per particle-step by repeat. */
typedef struct timed {
    bg_system *s;
    bench_case c;
    int64_t steps;  /* per repeat */
    double plain[REPEATS], measuring[REPEATS], par[REPEATS];
    double per_rebuild, per_filter;
} timed;

static double per_particle_step(double seconds, int64_t steps, const timed *b)
{
    return seconds / ((double)steps * b->s->N) * 1e9;
}

/* Repeat r of plain stepping, and on T threads right after it. */
static void time_plain(timed *b, int r, int threads)
{
    double t = now();
    if (bg_integrate(b->s, b->steps) != BG_OK)
        die("run", bg_system_error(b->s));
    b->plain[r] = per_particle_step(now() - t, b->steps, b);
    if (threads > 1) {
        bg_system_set_threads(b->s, threads);
        t = now();
        if (bg_integrate(b->s, b->steps) != BG_OK)
            die("run", bg_system_error(b->s));
        b->par[r] = per_particle_step(now() - t, b->steps, b);
        bg_system_set_threads(b->s, 1);
    }
}

/* Repeat r of a measuring run, over two samples at least: a big system's
 * plain repeat is shorter than one interval, and would take none. */
static void time_measuring(timed *b, int r)
{
    int64_t every;
    bg_steps_for_strain(b->s, 0.01, &every);
    const int64_t steps = b->steps > 2 * every ? b->steps : 2 * every;
    bg_measure_opts o = {.steps = steps, .every = every, .discard = 0.5};
    bg_measurement m;
    double t = now();
    if (bg_measure(b->s, &o, &m) != BG_OK)
        die("measure", bg_system_error(b->s));
    b->measuring[r] = per_particle_step(now() - t, steps, b);
    bg_measurement_free(&m);
}

/* Every system's repeats taken in turn, round by round, so that a slow
 * spell of this shared machine falls on all of them alike; the cost of
 * each system relative to the first is the median of the rounds' ratios. */
static void bench(timed *b, int n, int threads)
{
    int64_t rebuilds0[MAX_SYSTEMS], filters0[MAX_SYSTEMS], steps0[MAX_SYSTEMS];
    double near_pairs[MAX_SYSTEMS] = {0};
    for (int k = 0; k < n; k++) {
        rebuilds0[k] = b[k].s->nb.rebuilds;
        filters0[k] = b[k].s->nb.near.filters;
        steps0[k] = b[k].s->steps;
    }
    for (int r = 0; r < REPEATS; r++)
        for (int k = 0; k < n; k++) {
            time_plain(&b[k], r, threads);
            near_pairs[k] += (double)b[k].s->nb.near.npairs / b[k].s->N / REPEATS;
        }
    for (int k = 0; k < n; k++) {
        const double steps = (double)(b[k].s->steps - steps0[k]);
        b[k].per_rebuild = steps / (b[k].s->nb.rebuilds - rebuilds0[k] + 1e-300);
        b[k].per_filter = steps / (b[k].s->nb.near.filters - filters0[k] + 1e-300);
    }
    for (int r = 0; r < REPEATS; r++)
        for (int k = 0; k < n; k++)
            time_measuring(&b[k], r);
    for (int k = 0; k < n; k++) {
        const bg_system *s = b[k].s;
        double relative[REPEATS];
        for (int r = 0; r < REPEATS; r++)
            relative[r] = b[k].plain[r] / b[0].plain[r];
        const double pairs = (double)s->nb.npairs / s->N;
        bg_sample last;  /* its contacts: the work of the force loop beyond the pair test */
        bg_observe(s, &last);
        const double plain = median(b[k].plain, REPEATS);
        const double measuring = median(b[k].measuring, REPEATS);
        printf("%8d  %5.3f  %10.2f  %10.2f  %6.2f  %6.2f  %8.1f  %6.2f  %6.2f  %5g  %6g  %-8s  "
               "%8.1f  %6.2f", s->N, b[k].c.phi, plain, measuring, measuring / plain,
               median(relative, REPEATS), b[k].per_rebuild, pairs,
               (double)last.contacts / s->N, b[k].c.Q, b[k].c.rate,
               b[k].c.accurate ? "accurate" : "paper", b[k].per_filter, near_pairs[k]);
        if (threads > 1)
            printf("  %10.2f  %6.2f", median(b[k].par, REPEATS), plain / median(b[k].par, REPEATS));
        printf("\n");
    }
}

/* N:phi, or N:phi:Q:rate, or N:phi:Q:rate:accurate. */
static int parse_case(const char *arg, bench_case *c)
{
    char step[16] = "";
    *c = (bench_case){0, 0.0, 1.0, 1e-4, 0};
    const int n = sscanf(arg, "%d:%lf:%lf:%lf:%15s", &c->N, &c->phi, &c->Q, &c->rate, step);
    c->accurate = n == 5 && !strcmp(step, "accurate");
    return (n == 2 || n == 4 || (n == 5 && c->accurate)) && c->N > 0 && c->Q > 0 && c->rate > 0;
}

int main(int argc, char **argv)
{
    int quick = 0, nsys = 0, threads = 1;
    const char *cache = NULL;
    bench_case cases[MAX_SYSTEMS];
    for (int a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--quick"))
            quick = 1;
        else if (!strcmp(argv[a], "--threads") && a + 1 < argc)
            threads = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--cache") && a + 1 < argc)
            cache = argv[++a];
        else if (!strcmp(argv[a], "--skin") && a + 1 < argc)
            skin = atof(argv[++a]);
        else if (nsys < MAX_SYSTEMS && parse_case(argv[a], &cases[nsys]))
            nsys++;
        else
            die("usage", "bagnold_bench [--quick] [--threads T] [--cache DIR] [--skin S] "
                "[N:phi[:Q:rate[:accurate]] ...]");
    }
    if (nsys == 0) {
        int dN[] = {1024, 1024, 16384, 262144};
        double dphi[] = {0.80, 0.60, 0.80, 0.80};
        for (nsys = 0; nsys < 4; nsys++)
            cases[nsys] = (bench_case){dN[nsys], dphi[nsys], 1.0, 1e-4, 0};
    }
    printf("# one thread; medians of %d repeats, the systems in turn; measure samples every "
           "0.01 strain\n# vs first: plain ns/ps over the first system's, the median of the "
           "rounds\n", REPEATS);
    printf("#      N    phi  plain ns/ps  measure ns/ps  ratio  vs first  steps/rebuild  "
           "pairs/disk  contacts/disk  Q  rate  step  steps/filter  near/disk%s\n",
           threads > 1 ? "  T-thread ns/ps  speed-up" : "");
    timed b[MAX_SYSTEMS] = {{0}};
    for (int k = 0; k < nsys; k++) {
        b[k].s = steady_at(cases[k], quick, threads, cache);
        b[k].c = cases[k];
        const double target = quick ? 2e7 : 1e8; /* particle-steps per repeat */
        b[k].steps = (int64_t)(target / cases[k].N);
        if (b[k].steps < 1000)
            b[k].steps = 1000;
    }
    bench(b, nsys, threads);
    for (int k = 0; k < nsys; k++)
        bg_system_destroy(b[k].s);
    return 0;
}
