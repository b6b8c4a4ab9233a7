/* system.c — creating, copying and reconfiguring a sheared system. */
#include <bagnold/system.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "barostat.h"
#include "steppers.h"
#include "forces.h"
#include "friction.h"
#include "integrate.h"
#include "mixture.h"
#include "step.h"
#include "system_impl.h"
#include "walls.h"

/* Each per-disk array, for allocation and copying in one place. */
#define FOR_EACH_ARRAY(X) X(x) X(y) X(vx) X(vy) X(ax) X(ay) X(vpx) X(vpy) \
                          X(fx) X(fy) X(rad) X(mass) X(inv_mass) X(id) X(scratch) X(spare)

/* The per-disk arrays live in one block, each starting on a page plus
 * one cache line more than the one before. Allocated one by one, big
 * arrays come page-aligned from the system (and small ones 16 bytes
 * apart), so that x[i], y[i], vx[i], ... share their low 12 address bits,
 * and the processor takes each store to one for a store to the loads
 * from the others that follow (4K aliasing): the kick and drift ran 1.5-2
 * times slower, by how the allocator happened to place the arrays. */
#define ARRAY_PAGE 4096
#define ARRAY_STAGGER 64

static size_t whole_pages(size_t bytes)
{
    return (bytes + ARRAY_PAGE - 1) / ARRAY_PAGE * ARRAY_PAGE;
}

static size_t array_room(size_t bytes)
{
    return whole_pages(bytes) + ARRAY_STAGGER;
}

static bg_system *alloc_system(int N)
{
    bg_system *s = calloc(1, sizeof *s);
    if (!s)
        return NULL;
    s->N = N;
    s->threads = 1;
    s->screen_above = BG_SCREEN_PAIRS;
    size_t total = 0;
#define ROOM(a) total += array_room((size_t)N * sizeof *s->a);
    FOR_EACH_ARRAY(ROOM)
#undef ROOM
    char *block = s->arrays = aligned_alloc(ARRAY_PAGE, whole_pages(total));  /* as it wants */
    if (!block) {
        free(s);
        return NULL;
    }
#define PLACE(a) s->a = (void *)block; block += array_room((size_t)N * sizeof *s->a);
    FOR_EACH_ARRAY(PLACE)
#undef PLACE
    return s;
}

/* The memory a system of N disks takes as it runs (its arrays, cells and
 * neighbour lists), measured: 244 bytes a disk at N = 10^6 and 4 10^6
 * (peak resident size), and some room above that. */
#define BYTES_PER_DISK 300.0

/* The memory this process may have: the machine's, or its cgroup's limit
 * (a batch job's) where that is less; 0 if neither is known. */
static double memory_available(void)
{
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    double have = pages > 0 && size > 0 ? (double)pages * (double)size : 0.0;
    static const char *const limits[] = {"/sys/fs/cgroup/memory.max",
                                         "/sys/fs/cgroup/memory/memory.limit_in_bytes"};
    for (size_t k = 0; k < sizeof limits / sizeof *limits; k++) {
        FILE *f = fopen(limits[k], "r");
        double limit = 0.0;
        if (f && fscanf(f, "%lf", &limit) == 1 && limit > 0 && (have == 0 || limit < have))
            have = limit;  /* "max" (no limit) does not scan */
        if (f)
            fclose(f);
    }
    return have;
}

/* A system of N disks, its arrays allocated, or NULL with a message: one
 * that cannot fit in memory is refused before it is allocated, not left
 * to the kernel's out-of-memory killer minutes later. */
static bg_system *new_system(int N, char *msg, size_t len)
{
    const double need = BYTES_PER_DISK * N, have = memory_available();
    if (have > 0 && need > have) {
        snprintf(msg, len, "N = %d disks need about %.3g GB of memory, and this machine (or "
                 "job) has %.3g GB", N, need / 1e9, have / 1e9);
        return NULL;
    }
    bg_system *s = alloc_system(N);
    if (!s)
        snprintf(msg, len, "out of memory for %d disks", N);
    return s;
}

void bg_system_destroy(bg_system *s)
{
    if (!s)
        return;
    free(s->arrays);
    bg_friction_free(s);
    bg_walls_springs_free(s);
    bg_neighbors_free(&s->nb);
    bg_forces_free(s);
    free(s);
}

const char *bg_system_error(const bg_system *s)
{
    return s->error;
}

int bg_system_N(const bg_system *s) { return s->N; }
const bg_params *bg_system_params(const bg_system *s) { return &s->params; }
double bg_system_dt(const bg_system *s) { return s->dt; }
double bg_system_L(const bg_system *s) { return s->box.L; }
double bg_system_strain(const bg_system *s) { return s->strain; }
double bg_system_time(const bg_system *s) { return s->time; }
int64_t bg_system_steps(const bg_system *s) { return s->steps; }
int bg_system_threads(const bg_system *s) { return s->threads; }
const char *bg_system_dissipation(const bg_system *s) { return s->dissipation->name; }
double bg_system_box_work(const bg_system *s) { return s->box_work; }

int bg_system_walls(const bg_system *s, bg_wall_state *out)
{
    if (s->params.walls == BG_WALLS_NONE)
        return 0;
    *out = (bg_wall_state){s->wall_floor, s->wall_y, s->wall_x, s->wall_u, s->wall_v,
                           s->wall_fx, s->wall_fy};
    return 1;
}

double bg_system_phi(const bg_system *s)
{
    const double height = s->params.walls != BG_WALLS_NONE ? s->wall_y - s->wall_floor : s->box.L;
    return s->area / (s->box.L * height);
}

/* Masses from the radii, and the disks' area; the largest diameter. */
static double set_masses(bg_system *s)
{
    double d_max = 0.0;
    s->area = 0.0;
    for (int i = 0; i < s->N; i++) {
        double d = 2.0 * s->rad[i];
        s->mass[i] = 0.5 * BG_PI * d * d;
        s->inv_mass[i] = 1.0 / s->mass[i];
        s->area += BG_PI * s->rad[i] * s->rad[i];
        d_max = fmax(d_max, d);
    }
    return d_max;
}

/* The law's constants at s->params' law and Q (contact.h), and the row of
 * its dynamics (dynamics.h). */
static void set_law(bg_system *s)
{
    const bg_dissipation_type *law = &bg_dissipation_laws[s->params.law];
    const double Q = s->params.Q;
    s->dissipation = law;
    s->motion = &bg_dynamics_types[s->params.dynamics];
    s->kd = law->normal_damping(Q);
    s->kt = law->tangential_damping(Q);
    s->kb = law->flow_damping(Q);
}

/* Common tail of both creators: masses, the clock, the list, a(0). */
static bg_status finish(bg_system *s, const bg_params *p, double strain, char *msg, size_t len)
{
    s->params = *p;
    set_law(s);
    s->dt = bg_params_step(p);
    s->strain = strain;
    s->box.offset = strain * s->box.L;
    s->grow = 1.0;
    const double d_max = set_masses(s);
    bg_status st = bg_neighbors_init(&s->nb, s->N, s->box.L, d_max, p->skin);
    if (st == BG_EBOX && msg)
        snprintf(msg, len, "box side L = %g is too small: it must be at least "
                 "3 (d_max + skin) = %g (more disks, or a smaller skin)",
                 s->box.L, 3.0 * (d_max + p->skin));
    if (st == BG_OK)
        st = bg_friction_setup(s);
    if (st == BG_OK)
        st = bg_walls_springs_setup(s);
    if (st == BG_OK)
        st = bg_step_rebuild(s);
    if (st == BG_OK)
        bg_integrate_accelerations(s);
    if (st == BG_ENOMEM && msg)
        snprintf(msg, len, "out of memory for %d disks", s->N);
    return st;
}

bg_status bg_system_create(const bg_params *p, bg_system **out, char *msg, size_t len)
{
    char scratch[256];
    *out = NULL;
    if (!msg) {
        msg = scratch;
        len = sizeof scratch;
    }
    bg_status st = bg_params_check(p, msg, len);
    if (st != BG_OK)
        return st;
    bg_system *s = new_system(p->N, msg, len);
    if (!s)
        return BG_ENOMEM;
    bg_rng_seed(&s->rng, p->seed);
    /* the diameters first (a polydispersity draws them), and the box they fill */
    bg_mixture_diameters(p, &s->rng, s->rad);
    double L = bg_mixture_box_side(p->N, s->rad, p->phi), area = 0.0, d_max = 0.0, H = 0.0;
    if (p->walls != BG_WALLS_NONE) {  /* phi is the channel's between them (walls.h) */
        for (int i = 0; i < p->N; i++) {
            area += 0.25 * BG_PI * s->rad[i] * s->rad[i];
            d_max = fmax(d_max, s->rad[i]);
        }
        bg_walls_geometry(p, area, d_max, &L, &H);
    }
    s->box.L = L;
    for (int i = 0; i < p->N; i++) {
        s->x[i] = (bg_rng_uniform(&s->rng) - 0.5) * L;
        s->y[i] = (bg_rng_uniform(&s->rng) - 0.5) * L;
        s->vx[i] = p->rate * s->y[i];
        s->vy[i] = 0.0;
        s->rad[i] *= 0.5;  /* the diameter drawn above */
        s->id[i] = i;
    }
    st = p->walls != BG_WALLS_NONE ? bg_walls_place(s, p, d_max, H, msg, len) : BG_OK;
    if (st == BG_OK)
        st = finish(s, p, 0.0, msg, len);
    if (st != BG_OK) {
        bg_system_destroy(s);
        return st;
    }
    *out = s;
    return BG_OK;
}

bg_status bg_system_create_state(const bg_params *p, double L, double strain,
                                 const double *x, const double *y,
                                 const double *vx, const double *vy,
                                 const double *diameter,
                                 bg_system **out, char *msg, size_t len)
{
    char scratch[256];
    *out = NULL;
    if (!msg) {
        msg = scratch;
        len = sizeof scratch;
    }
    bg_params q = *p;
    q.phi = 0.5;  /* checked below from the state itself */
    bg_status st = bg_params_check(&q, msg, len);
    if (st != BG_OK)
        return st;
    if (!(L > 0.0 && isfinite(L))) {
        snprintf(msg, len, "box side L = %g: must be finite and > 0", L);
        return BG_EINVAL;
    }
    if (!isfinite(strain)) {
        snprintf(msg, len, "strain = %g: must be finite", strain);
        return BG_EINVAL;
    }
    for (int i = 0; i < p->N; i++) {
        if (!(isfinite(x[i]) && isfinite(y[i]) && (!vx || isfinite(vx[i]))
              && (!vy || isfinite(vy[i])))) {
            snprintf(msg, len, "disk %d: position or velocity is not finite", i);
            return BG_EINVAL;
        }
        if (!(diameter[i] > 0.0 && diameter[i] < 0.25 * L)) {
            snprintf(msg, len, "disk %d: diameter %g must be in (0, L/4)", i, diameter[i]);
            return BG_EINVAL;
        }
    }
    bg_system *s = new_system(p->N, msg, len);
    if (!s)
        return BG_ENOMEM;
    s->box.L = L;
    bg_rng_seed(&s->rng, p->seed);
    for (int i = 0; i < p->N; i++) {
        s->x[i] = x[i];
        s->y[i] = y[i];
        s->vx[i] = vx ? vx[i] : p->rate * y[i];
        s->vy[i] = vy ? vy[i] : 0.0;
        s->rad[i] = 0.5 * diameter[i];
        s->id[i] = i;
    }
    if (p->walls != BG_WALLS_NONE && bg_walls_enclose(s, p, diameter, msg, len) != BG_OK) {
        bg_system_destroy(s);
        return BG_EINVAL;
    }
    /* a mixture's parameters claim its disks: a state that said otherwise
     * could be stored but never read back (state_is_consistent) */
    if (p->mixture.rule != BG_SIZES_RATIO && !bg_mixture_radii_fit(p, s->rad, msg, len)) {
        bg_system_destroy(s);
        return BG_EINVAL;
    }
    st = finish(s, p, strain, msg, len);
    if (st != BG_OK) {
        bg_system_destroy(s);
        return st;
    }
    s->params.phi = bg_system_phi(s);
    *out = s;
    return BG_OK;
}

bg_status bg_system_copy(const bg_system *s, bg_system **out)
{
    *out = NULL;
    bg_system *c = alloc_system(s->N);
    if (!c)
        return BG_ENOMEM;
    /* keep c's arrays, take everything else from s */
    bg_system tmp = *c;
    *c = *s;
    c->arrays = tmp.arrays;
    c->pairs = NULL;  /* scratch: rebuilt on demand */
#define KEEP(a) c->a = tmp.a; memcpy(c->a, s->a, (size_t)s->N * sizeof *c->a);
    FOR_EACH_ARRAY(KEEP)
#undef KEEP
    /* both, each first forgetting s's block that *c = *s gave c */
    const bg_status spins = bg_friction_copy(c, s), springs = bg_walls_springs_copy(c, s);
    if (spins != BG_OK || springs != BG_OK) {
        memset(&c->nb, 0, sizeof c->nb);
        bg_system_destroy(c);
        return BG_ENOMEM;
    }
    if (bg_neighbors_copy(&c->nb, &s->nb) != BG_OK) {
        memset(&c->nb, 0, sizeof c->nb);
        bg_system_destroy(c);
        return BG_ENOMEM;
    }
    *out = c;
    return BG_OK;
}

/* What every setter of a parameter does first: q, a copy of s's
 * parameters with the setter's change, checked as a whole (the rate
 * against a barostat's time that follows it, Q against the step), and
 * made s's, with the step that follows from them (s->dt is always
 * bg_params_step of s->params); a change that fails leaves s as it was,
 * the message in s->error. */
static bg_status adopt(bg_system *s, const bg_params *q)
{
    bg_status st = bg_params_check(q, s->error, sizeof s->error);
    if (st == BG_OK) {
        s->params = *q;
        s->dt = bg_params_step(&s->params);
    }
    return st;
}

bg_status bg_system_set_rate(bg_system *s, double rate)
{
    const double old = s->params.rate;
    bg_params q = s->params;
    q.rate = rate;
    bg_status st = adopt(s, &q);
    if (st != BG_OK)
        return st;
    const double scale = old > 0.0 && rate > 0.0 ? rate / old : 1.0;
    for (int i = 0; i < s->N; i++) {
        double dvx = s->vx[i] - old * s->y[i];
        s->vx[i] = rate * s->y[i] + scale * dvx;
        s->vy[i] *= scale;
        if (s->w)  /* spins scale as velocities do */
            s->w[i] *= scale;
    }
    bg_integrate_accelerations(s);
    return BG_OK;
}

bg_status bg_system_set_Q(bg_system *s, double Q)
{
    bg_params q = s->params;
    q.Q = Q;
    bg_status st = adopt(s, &q);
    if (st == BG_OK) {
        set_law(s);
        bg_integrate_accelerations(s);
    }
    return st;
}

bg_status bg_system_set_pressure(bg_system *s, double P, double tau)
{
    const int stopping = P == 0.0 && s->params.pressure > 0.0;
    bg_params q = s->params;
    q.pressure = P;
    q.pressure_time = tau;
    bg_status st = adopt(s, &q);
    if (st == BG_OK && stopping)
        bg_barostat_stop(s);  /* the work since its last reading, and the box stays */
    return st;
}

bg_status bg_system_set_dt(bg_system *s, double dt)
{
    bg_params q = s->params;
    q.dt = dt;
    return adopt(s, &q);
}

bg_status bg_system_set_velocities(bg_system *s, const double *vx, const double *vy)
{
    for (int i = 0; i < s->N; i++)
        if (!(isfinite(vx[i]) && isfinite(vy[i]))) {
            snprintf(s->error, sizeof s->error, "velocity of disk %d is not finite", i);
            return BG_EINVAL;
        }
    /* the velocities given belong to the wrapped positions: wrap first */
    bg_box_reduce(&s->box);
    for (int i = 0; i < s->N; i++) {
        double ignored = 0.0;
        bg_box_wrap(&s->box, s->params.rate, &s->x[i], &s->y[i], &ignored);
        s->vx[i] = vx[s->id[i]];
        s->vy[i] = vy[s->id[i]];
    }
    bg_status st = bg_step_rebuild(s);
    if (st != BG_OK)
        return st;
    bg_integrate_accelerations(s);
    return BG_OK;
}

bg_status bg_system_set_threads(bg_system *s, int T)
{
    if (T < 1 || T > 4096) {
        snprintf(s->error, sizeof s->error, "threads = %d: must be between 1 and 4096", T);
        return BG_EINVAL;
    }
    s->threads = bg_system_threads_available() ? T : 1;
    return BG_OK;
}

int bg_system_threads_available(void)
{
#ifdef _OPENMP
    return 1;
#else
    return 0;
#endif
}

void bg_system_track_events(bg_system *s, int on)
{
    if (on && !s->events.tracking) {
        /* mark the contacts present now as ongoing, start unknown */
        double sx[9], sy[9], svx[9];
        bg_neighbors_shifts(&s->box, s->params.rate, sx, sy, svx);
        for (int i = 0; i < s->N; i++)
            for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
                int32_t j = s->nb.j[k];
                int c = s->nb.image[k];
                double dx = s->x[i] - s->x[j] + sx[c], dy = s->y[i] - s->y[j] + sy[c];
                double dij = s->rad[i] + s->rad[j];
                s->nb.contact[k] = (uint8_t)bg_touching(dx * dx + dy * dy, dij * dij);
                s->nb.since[k] = NAN;
            }
        s->nb.near.of_rebuild = -1;  /* filtered anew: every contact hinted (forces.c) */
    }
    s->events.tracking = on;
}

void bg_system_state(const bg_system *s, double *x, double *y, double *vx, double *vy)
{
    bg_box box = s->box;
    bg_box_reduce(&box);
    for (int i = 0; i < s->N; i++) {
        double xi = s->x[i], yi = s->y[i], vxi = s->vx[i];
        bg_box_wrap(&box, s->params.rate, &xi, &yi, &vxi);
        const int32_t k = s->id[i];
        if (x) x[k] = xi;
        if (y) y[k] = yi;
        if (vx) vx[k] = vxi;
        if (vy) vy[k] = s->vy[i];
    }
}

int bg_system_spins(const bg_system *s, double *w)
{
    if (!s->w)
        return 0;
    for (int i = 0; i < s->N; i++)
        w[s->id[i]] = s->w[i];
    return 1;
}

void bg_system_diameters(const bg_system *s, double *d)
{
    for (int i = 0; i < s->N; i++)
        d[s->id[i]] = 2.0 * s->rad[i];
}


void bg_system_get_state(const bg_system *s, bg_state *st)
{
    *st = (bg_state){
        .params = s->params, .N = s->N, .L = s->box.L, .offset = s->box.offset,
        .strain = s->strain, .time = s->time, .steps = s->steps,
        .x = s->x, .y = s->y, .vx = s->vx, .vy = s->vy, .ax = s->ax, .ay = s->ay,
        .rad = s->rad, .id = s->id, .x0 = s->nb.x0, .y0 = s->nb.y0,
        .dgamma = s->nb.dgamma, .list_scale = s->nb.scale, .list_L = s->nb.built_L,
        .box_work = s->box_work, .grow = s->grow, .barostat_p_el = s->barostat_p_el,
        .barostat_area = s->barostat_area,
        .wall_floor = s->wall_floor, .wall_x = s->wall_x, .wall_y = s->wall_y,
        .wall_u = s->wall_u, .wall_v = s->wall_v, .wall_fx = s->wall_fx, .wall_fy = s->wall_fy,
        .rebuilds = s->nb.rebuilds,
        .npairs = (int64_t)s->nb.npairs, .start = s->nb.start, .pair_j = s->nb.j,
        .image = s->nb.image, .contact = s->nb.contact, .since = s->nb.since,
        .w = s->w, .aw = s->aw, .xi_x = s->nb.xi_x, .xi_y = s->nb.xi_y, .slip = s->nb.slip,
        .roll = s->params.friction_rolling > 0 ? s->nb.roll : NULL,
        .wall_key = s->wall_key, .wall_xi_x = s->wall_xi_x, .wall_xi_y = s->wall_xi_y,
        .wall_slip = s->wall_slip,
        .events = s->events, .rng = s->rng,
    };
}

static int all_finite(const double *a, int64_t n)
{
    for (int64_t i = 0; i < n; i++)
        if (!isfinite(a[i]))
            return 0;
    return 1;
}

/* Everything bg_system_create_from_state relies on; 0 with a message if not. */
/* Long by design: one check a line, every one a way a damaged or crafted
 * state could crash a continuation. */
static int state_is_consistent(const bg_state *st, char *msg, size_t len)
{
    const int N = st->N;
    bg_params q = st->params;
    q.phi = 0.5;  /* follows from the radii and L */
    if (bg_params_check(&q, msg, len) != BG_OK)
        return 0;
    if (st->params.N != N) {
        snprintf(msg, len, "N = %d disagrees with the parameters' N = %d", N, st->params.N);
        return 0;
    }
#define REQUIRE(cond, ...) if (!(cond)) { snprintf(msg, len, __VA_ARGS__); return 0; }
    REQUIRE(st->L > 0 && isfinite(st->L), "box side L = %g: must be finite and > 0", st->L);
    REQUIRE(isfinite(st->offset) && isfinite(st->strain) && isfinite(st->time)
            && isfinite(st->dgamma) && st->steps >= 0 && st->rebuilds >= 0,
            "the clock or box offset is not finite (or a count is negative)");
    REQUIRE(st->time >= 0 && st->strain >= 0 && st->dgamma >= 0,
            "time %g, strain %g or the strain since the last rebuild %g is negative", st->time,
            st->strain, st->dgamma);
    REQUIRE(fabs(st->offset) <= 2 * st->L, "the Lees-Edwards offset %g lies beyond 2 L = %g",
            st->offset, 2 * st->L);
    /* the disks are half small (d = 1), half big (d = ratio), or the
     * mixture's, and with L they make the packing fraction the parameters claim */
    int small = 0;
    double area = 0;
    const int mixed = q.mixture.rule != BG_SIZES_RATIO;
    if (mixed && !bg_mixture_radii_fit(&q, st->rad, msg, len))
        return 0;
    for (int i = 0; i < N; i++) {
        const double r = st->rad[i];
        REQUIRE(mixed || r == 0.5 || r == 0.5 * q.ratio, "disk in slot %d: radius %.17g is "
                "neither 1/2 nor ratio/2 = %.17g", i, r, 0.5 * q.ratio);
        small += r == 0.5;
        area += BG_PI * r * r;
    }
    REQUIRE(mixed || q.ratio == 1 || small == N / 2, "%d of %d disks are small: half must be",
            small, N);
    const int walls = q.walls != BG_WALLS_NONE;
    REQUIRE(!walls || (st->wall_y > st->wall_floor && fabs(st->wall_floor) < 0.5 * st->L
                       && st->wall_y < 0.5 * st->L && isfinite(st->wall_x)
                       && isfinite(st->wall_u) && isfinite(st->wall_v)
                       && isfinite(st->wall_fx) && isfinite(st->wall_fy)),
            "the walls' state is inconsistent (bottom at %g, top at %g, box side %g)",
            st->wall_floor, st->wall_y, st->L);
    const double phi = area / (st->L * (walls ? st->wall_y - st->wall_floor : st->L));
    const int surface = walls && q.walls_top == BG_TOP_NONE;  /* phi: the start's (walls.h) */
    REQUIRE(!(st->params.phi > 0) || surface || fabs(phi - st->params.phi) <= 1e-9 * phi,
            "the disks fill phi = %.9g of the box of side L = %g, not the parameters' phi = %g",
            phi, st->L, st->params.phi);
    REQUIRE(st->list_L > 0 && st->list_scale > 0 && isfinite(st->list_scale)
            && fabs(st->list_L * st->list_scale - st->L) <= 1e-9 * st->L,
            "the box side at the last rebuild %g, scaled by %g since, is not L = %g",
            st->list_L, st->list_scale, st->L);
    /* a barostat's dilation per step is within exp(-dt/tau) .. exp(4 dt/tau) */
    const double tau = bg_params_pressure_time(&st->params);
    const double most = st->params.pressure > 0 ? 4.0 * bg_params_step(&st->params) / tau : 0.0;
    REQUIRE(st->grow > 0 && fabs(log(st->grow)) <= most * (1 + 1e-9) + 1e-300
            && isfinite(st->box_work) && isfinite(st->barostat_p_el)
            && st->barostat_area >= 0 && isfinite(st->barostat_area),
            "the barostat's state is inconsistent (dilation %.17g a step, its work %g)",
            st->grow, st->box_work);
    REQUIRE(all_finite(st->x, N) && all_finite(st->y, N) && all_finite(st->vx, N)
            && all_finite(st->vy, N) && all_finite(st->ax, N) && all_finite(st->ay, N)
            && all_finite(st->x0, N) && all_finite(st->y0, N),
            "a position, velocity or acceleration is not finite");
    for (int i = 0; i < N; i++) {
        REQUIRE(st->rad[i] > 0 && st->rad[i] < 0.125 * st->L,
                "disk in slot %d: radius %g must be in (0, L/8)", i, st->rad[i]);
        REQUIRE(fabs(st->x[i]) < 2 * st->L && fabs(st->y[i]) < 2 * st->L,
                "disk in slot %d lies far outside the box", i);
        REQUIRE(st->id[i] >= 0 && st->id[i] < N, "slot %d: id %d is not in [0, N)", i,
                (int)st->id[i]);
    }
    REQUIRE(st->npairs >= 0 && st->npairs <= (int64_t)N * (N - 1) / 2 && st->start[0] == 0
            && st->start[N] == st->npairs, "the neighbour list's row starts are inconsistent");
    for (int i = 0; i < N; i++) {
        REQUIRE(st->start[i] <= st->start[i + 1], "neighbour list row %d has negative length", i);
        for (int32_t k = st->start[i]; k < st->start[i + 1]; k++)
            REQUIRE(st->pair_j[k] > i && st->pair_j[k] < N && st->image[k] < 9
                    && st->contact[k] <= 1 && !isinf(st->since[k]),
                    "neighbour list pair %d (row %d) is invalid", (int)k, i);
    }
    const int friction = st->params.friction_mu > 0;
    REQUIRE(!friction == !st->w && !friction == !st->aw && !friction == !st->xi_x
            && !friction == !st->xi_y && !friction == !st->slip,
            "friction mu = %g, but the state %s its disks' spins and springs",
            st->params.friction_mu, friction ? "lacks" : "holds");
    REQUIRE(!friction || (all_finite(st->w, N) && all_finite(st->aw, N)
                          && all_finite(st->xi_x, st->npairs) && all_finite(st->xi_y, st->npairs)
                          && all_finite(st->slip, st->npairs)
                          && (!st->roll || all_finite(st->roll, st->npairs))),
            "a spin, angular acceleration or tangential spring is not finite");
    const int wall_springs = friction && st->params.walls != BG_WALLS_NONE;
    const int64_t places = (int64_t)N * BG_WALL_SPRINGS;
    REQUIRE(!wall_springs == !st->wall_key && !wall_springs == !st->wall_xi_x
            && !wall_springs == !st->wall_xi_y,
            "walls with friction mu = %g, but the state %s the walls' tangential springs",
            st->params.friction_mu, wall_springs ? "lacks" : "holds");
    REQUIRE(!wall_springs || (all_finite(st->wall_xi_x, places)
                              && all_finite(st->wall_xi_y, places) && isfinite(st->wall_slip)),
            "a wall's tangential spring is not finite");
    for (int64_t k = 0; wall_springs && k < places; k++)
        REQUIRE(st->wall_key[k] >= -1, "wall spring %lld: key %d is not a wall's", (long long)k,
                (int)st->wall_key[k]);
    REQUIRE(st->events.starts >= 0 && st->events.ends >= 0 && st->events.durations >= 0
            && isfinite(st->events.duration_sum), "the contact event counters are invalid");
#undef REQUIRE
    return 1;
}

/* Long by design: every field of bg_state copied into the system, in the
 * struct's order, so that a field left out shows. */
bg_status bg_system_create_from_state(const bg_state *st, bg_system **out, char *msg,
                                      size_t len)
{
    char scratch[256];
    *out = NULL;
    if (!msg) {
        msg = scratch;
        len = sizeof scratch;
    }
    if (st->N < 2 || !state_is_consistent(st, msg, len))
        return BG_EINVAL;
    const int N = st->N;
    bg_system *s = new_system(N, msg, len);
    if (!s)
        return BG_ENOMEM;
    /* the id permutation must be one: each original index once */
    memset(s->scratch, 0, (size_t)N * sizeof *s->scratch);
    for (int i = 0; i < N; i++)
        if (s->scratch[st->id[i]]++) {
            snprintf(msg, len, "original index %d appears twice in id", (int)st->id[i]);
            bg_system_destroy(s);
            return BG_EINVAL;
        }
    /* each pair once in the neighbour list: a duplicate would count its force twice */
    for (int i = 0; i < N; i++)
        s->scratch[i] = -1;
    for (int i = 0; i < N; i++)
        for (int32_t k = st->start[i]; k < st->start[i + 1]; k++) {
            if (s->scratch[st->pair_j[k]] == i) {
                snprintf(msg, len, "the neighbour list holds the pair (%d, %d) twice", i,
                         (int)st->pair_j[k]);
                bg_system_destroy(s);
                return BG_EINVAL;
            }
            s->scratch[st->pair_j[k]] = i;
        }
    const size_t bytes = (size_t)N * sizeof(double);
    memcpy(s->x, st->x, bytes);
    memcpy(s->y, st->y, bytes);
    memcpy(s->vx, st->vx, bytes);
    memcpy(s->vy, st->vy, bytes);
    memcpy(s->ax, st->ax, bytes);
    memcpy(s->ay, st->ay, bytes);
    memcpy(s->rad, st->rad, bytes);
    memcpy(s->id, st->id, (size_t)N * sizeof *s->id);
    s->params = st->params;
    set_law(s);
    s->dt = bg_params_step(&st->params);
    s->box = (bg_box){st->L, st->offset};
    s->strain = st->strain;
    s->time = st->time;
    s->box_work = st->box_work;
    s->grow = st->grow;
    s->barostat_p_el = st->barostat_p_el;
    s->barostat_area = st->barostat_area;
    s->wall_floor = st->wall_floor;
    s->wall_x = st->wall_x;
    s->wall_y = st->wall_y;
    s->wall_u = st->wall_u;
    s->wall_v = st->wall_v;
    s->wall_fx = st->wall_fx;
    s->wall_fy = st->wall_fy;
    s->steps = st->steps;
    s->events = st->events;
    s->rng = st->rng;
    const double d_max = set_masses(s);
    /* the grid of the last rebuild, at the box side it was made for */
    bg_status stt = bg_neighbors_init(&s->nb, N, st->list_L, d_max, st->params.skin);
    if (stt == BG_OK)
        stt = bg_neighbors_reserve(&s->nb, (size_t)st->npairs);
    if (stt != BG_OK) {
        snprintf(msg, len, stt == BG_EBOX ? "box side L = %g is too small for its disks"
                                          : "out of memory for the neighbour list (L = %g)",
                 s->box.L);
        bg_system_destroy(s);
        return stt;
    }
    if (bg_friction_setup(s) != BG_OK || bg_walls_springs_setup(s) != BG_OK) {
        snprintf(msg, len, "out of memory for the disks' spins");
        bg_system_destroy(s);
        return BG_ENOMEM;
    }
    bg_neighbors *nb = &s->nb;
    memcpy(nb->x0, st->x0, bytes);
    memcpy(nb->y0, st->y0, bytes);
    memcpy(nb->start, st->start, ((size_t)N + 1) * sizeof *nb->start);
    const size_t np = (size_t)st->npairs;
    memcpy(nb->j, st->pair_j, np * sizeof *nb->j);
    memcpy(nb->image, st->image, np * sizeof *nb->image);
    memcpy(nb->contact, st->contact, np * sizeof *nb->contact);
    memcpy(nb->since, st->since, np * sizeof *nb->since);
    if (s->spin) {
        memcpy(s->w, st->w, bytes);
        memcpy(s->aw, st->aw, bytes);
        memcpy(nb->xi_x, st->xi_x, np * sizeof *nb->xi_x);
        memcpy(nb->xi_y, st->xi_y, np * sizeof *nb->xi_y);
        memcpy(nb->slip, st->slip, np * sizeof *nb->slip);
        if (st->roll)
            memcpy(nb->roll, st->roll, np * sizeof *nb->roll);
        else
            memset(nb->roll, 0, np * sizeof *nb->roll);
    }
    if (s->wall_springs) {  /* the walls' springs, by id (walls.h) */
        const size_t places = (size_t)N * BG_WALL_SPRINGS;
        memcpy(s->wall_key, st->wall_key, places * sizeof *s->wall_key);
        memcpy(s->wall_xi_x, st->wall_xi_x, places * sizeof *s->wall_xi_x);
        memcpy(s->wall_xi_y, st->wall_xi_y, places * sizeof *s->wall_xi_y);
        s->wall_slip = st->wall_slip;
    }
    nb->npairs = np;
    bg_neighbors_pack(nb, s->rad);
    nb->dgamma = st->dgamma;
    nb->scale = st->list_scale;
    nb->rebuilds = st->rebuilds;
    if (!(s->params.phi > 0.0 && s->params.phi <= 1.0))
        s->params.phi = bg_system_phi(s);
    *out = s;
    return BG_OK;
}
