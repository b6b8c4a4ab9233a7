/* state.c — snapshots of a system: H5MD for readers, and the exact
 * state for continuing bit for bit (layout in store.h).
 *
 * The H5MD part gives the disks by original index with wrapped positions,
 * what a reader expects; the exact part (parameters/NAME) is the engine's
 * memory order with unwrapped positions and the neighbour list, since a
 * continuation from wrapped, reordered disks would sum forces in another
 * order and drift from the uninterrupted run in the last bits. */
#define _POSIX_C_SOURCE 200809L
#include <bagnold/store.h>
#include <bagnold/parameters.h>

#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "steppers.h"
#include "h5.h"
#include <bagnold/version.h>
#include "system_impl.h"
#include "walls.h"

#define MAX_PAIRS_PER_DISK 64  /* a sanity bound for reading: ~2 are listed at jamming */

/* An H5MD time-dependent element holding one frame. */
static void element(h5_ctx *c, hid_t loc, const char *name, const bg_system *s, hid_t type,
                    int rank, const hsize_t *dims, const void *value, const char *unit)
{
    hid_t g = h5_group_create(c, loc, name);
    const hsize_t one = 1;
    const int64_t step = s->steps;
    h5_write(c, g, "step", H5T_NATIVE_INT64, 1, &one, 1, &step);
    h5_write(c, g, "time", H5T_NATIVE_DOUBLE, 1, &one, 1, &s->time);
    h5_unit(c, g, "time", "tau_e");
    h5_write(c, g, "value", type, rank, dims, 1, value);
    h5_unit(c, g, "value", unit);
    h5_group_close(g);
}

void h5_write_h5md_header(h5_ctx *c, hid_t file)
{
    if (h5_exists(file, "h5md"))
        return;
    hid_t h = h5_group_create(c, file, "h5md");
    const int version[2] = {1, 1};
    h5_attr_ints(c, h, "version", version, 2);
    hid_t a = h5_group_create(c, h, "author");
    const char *user = getenv("USER");
    h5_attr_string(c, a, "name", user && *user ? user : "unknown");
    h5_group_close(a);
    hid_t k = h5_group_create(c, h, "creator");
    h5_attr_string(c, k, "name", "bagnold");
    h5_attr_string(c, k, "version", BG_VERSION);
    h5_group_close(k);
    h5_group_close(h);
}

void h5_write_particles_fixed(h5_ctx *c, hid_t p, const bg_system *s, double *d, double *m,
                              int32_t *species)
{
    hid_t box = h5_group_create(c, p, "box");
    h5_attr_int(c, box, "dimension", 2);
    /* between walls y is no periodic direction (walls.h: the margin keeps the
     * images apart), so that a reader's minimum image pairs no disk across them */
    const char *boundary[2] = {"periodic",
                               s->params.walls != BG_WALLS_NONE ? "none" : "periodic"};
    h5_attr_strings(c, box, "boundary", boundary, 2);
    const double edges[2] = {s->box.L, s->box.L};
    const hsize_t two = 2, n = (hsize_t)s->N;
    h5_write(c, box, "edges", H5T_NATIVE_DOUBLE, 1, &two, 0, edges);
    h5_unit(c, box, "edges", "d_s");
    h5_group_close(box);
    h5_per_disk(s, d, m, species);
    h5_write(c, p, "diameter", H5T_NATIVE_DOUBLE, 1, &n, 0, d);
    h5_unit(c, p, "diameter", "d_s");
    h5_write(c, p, "mass", H5T_NATIVE_DOUBLE, 1, &n, 0, m);
    h5_unit(c, p, "mass", "m_0");
    h5_write(c, p, "species", H5T_NATIVE_INT32, 1, &n, 0, species);
}

/* A disk's species: the paper's small 0 and big 1; a discrete mixture's
 * the rank of its size among the sizes (0 the smallest, so {1, 1.4} is
 * ratio's); a polydispersity's disks are one species of many diameters. */
static int32_t species_of(const bg_mixture *mix, double d, double dmin)
{
    if (mix->rule == BG_SIZES_RATIO)
        return d > dmin;
    int32_t rank = 0;
    for (int k = 0; mix->rule == BG_SIZES_DISCRETE && k < mix->count; k++)
        rank += mix->size[k] < d;
    return rank;
}

void h5_per_disk(const bg_system *s, double *d, double *m, int32_t *species)
{
    bg_system_diameters(s, d);
    double dmin = d[0];
    for (int i = 0; i < s->N; i++)
        dmin = d[i] < dmin ? d[i] : dmin;
    for (int i = 0; i < s->N; i++) {
        m[i] = 0.5 * BG_PI * d[i] * d[i];
        species[i] = species_of(&s->params.mixture, d[i], dmin);
    }
}

static void write_h5md(h5_ctx *c, hid_t file, const char *name, const bg_system *s)
{
    const int N = s->N;
    double *buf = malloc((size_t)N * 8 * sizeof *buf);
    int32_t *species = malloc((size_t)N * sizeof *species);
    if (!buf || !species) {
        h5_fail(c, BG_ENOMEM, "out of memory writing snapshot '%s'", name);
        free(buf);
        free(species);
        return;
    }
    double *x = buf, *y = x + N, *vx = y + N, *vy = vx + N, *d = vy + N, *m = d + N;
    double *pos = m + N, *vel = buf;  /* (N, 2) each: pos after m, vel over x and y */
    bg_system_state(s, x, y, vx, vy);
    for (int i = 0; i < N; i++) {
        pos[2 * i] = x[i];
        pos[2 * i + 1] = y[i];
    }
    char path[600];
    snprintf(path, sizeof path, "particles/%s", name);
    hid_t p = h5_group_create(c, file, path);
    h5_write_particles_fixed(c, p, s, d, m, species);
    hid_t box = h5_group_open(c, p, "box");
    const hsize_t one = 1;
    bg_box reduced = s->box;
    bg_box_reduce(&reduced);
    element(c, box, "lees_edwards_offset", s, H5T_NATIVE_DOUBLE, 1, &one, &reduced.offset,
            "d_s");
    hid_t le = h5_group_open(c, box, "lees_edwards_offset");
    h5_attr_string(c, le, "description",
                   "bagnold extension: x shift of the periodic image one box up, "
                   "strain * L reduced into [-L/2, L/2); image (m, n) of r is "
                   "r + (m L + n offset, n L)");
    h5_attr_double(c, le, "strain_rate", s->params.rate);
    h5_attr_double(c, le, "strain", s->strain);
    h5_group_close(le);
    h5_group_close(box);
    const hsize_t dims[3] = {1, (hsize_t)N, 2};
    element(c, p, "position", s, H5T_NATIVE_DOUBLE, 3, dims, pos, "d_s");
    for (int i = 0; i < N; i++) {
        vel[2 * i] = vx[i];   /* x, y are no longer needed; vx, vy lie beyond 2N */
        vel[2 * i + 1] = vy[i];
    }
    element(c, p, "velocity", s, H5T_NATIVE_DOUBLE, 3, dims, vel, "d_s tau_e-1");
    if (bg_system_spins(s, d))  /* friction turns the disks (d, written, is free again) */
        element(c, p, "spin", s, H5T_NATIVE_DOUBLE, 2, dims, d, "tau_e-1");
    h5_group_close(p);
    free(buf);
    free(species);
}

/* The exact state's fields, each once, for writing and reading alike. */
#define STATE_DOUBLES(X) X(L) X(offset) X(strain) X(time) X(dgamma)
#define STATE_INTS(X) X(steps) X(rebuilds) X(npairs)
/* fields newer than the format, each with the value a file without it means
 * (the parameters': their defaults, parameters.h) */
#define STATE_LATER(X) X(list_scale, 1.0) X(list_L, st->L) X(box_work, 0.0) X(grow, 1.0) \
                       X(barostat_p_el, 0.0) X(barostat_area, 0.0)
/* the walls', in a state with walls only (walls.h; 0 in one without) */
#define WALL_STATE(X) X(wall_floor) X(wall_x) X(wall_y) X(wall_u) X(wall_v) X(wall_fx) \
                      X(wall_fy)
/* friction's, in a frictional state only: its spins, by slot, and springs, by pair */
#define FRICTION_ARRAYS(X) X(w, slot_spin, n) X(aw, slot_spin_acceleration, n) \
                           X(xi_x, list_xi_x, np) X(xi_y, list_xi_y, np) X(slip, list_slip, np)
#define SLOT_ARRAYS(X) X(x, slot_x) X(y, slot_y) X(vx, slot_vx) X(vy, slot_vy) \
                       X(ax, slot_ax) X(ay, slot_ay) X(rad, slot_radius) \
                       X(x0, list_x0) X(y0, list_y0)

static void write_exact(h5_ctx *c, hid_t file, const char *name, const bg_system *s)
{
    bg_state st;
    bg_system_get_state(s, &st);
    char path[600];
    snprintf(path, sizeof path, "parameters/%s", name);
    hid_t g = h5_group_create(c, file, path);
    h5_attr_string(c, g, "description",
                   "bagnold's exact state of particles/NAME: disks in memory order "
                   "(slot_id: original index), unwrapped, and the neighbour list");
    h5_attr_string(c, g, "bagnold_version", BG_VERSION);
    for (int k = 0; k < bg_nparameters; k++) {  /* the named ones by name: "dissipation" */
        const char *value = bg_parameter_named_written(&s->params, k);
        if (value)
            h5_attr_string(c, g, bg_parameters[k].name, value);
    }
    h5_attr_string(c, g, "integrator", bg_integrator_name(s->params.dynamics));
    h5_attr_string(c, g, "dt_rule", bg_params_dt_rule_name(&s->params));
    h5_attr_int(c, g, "N", st.N);
    for (int k = 0; k < bg_nparameters; k++) {  /* each number as it is (parameters.h) */
        const bg_parameter *r = &bg_parameters[k];
        const double v = bg_parameter_get(&st.params, k);
        /* those of format 1, and a newer one where in effect or set (pressure_time
         * for later): a state without it was written as before, and reads as before */
        if (r->kind == BG_PARAM_REAL && ((r->flags & BG_PARAM_FORMAT_1)
                                         || bg_parameter_active(&st.params, k) || v != r->fallback))
            h5_attr_double(c, g, r->name, v);
    }
#define W_LATER(f, absent) h5_attr_double(c, g, #f, st.f);
    STATE_LATER(W_LATER)
#undef W_LATER
#define W_WALL(f) h5_attr_double(c, g, #f, st.f);
    if (st.params.walls != BG_WALLS_NONE)
        WALL_STATE(W_WALL)
#undef W_WALL
    h5_attr_uint64s(c, g, "seed", &st.params.seed, 0);
    if (st.params.mixture.rule != BG_SIZES_RATIO) {  /* none: the ratio rule, as before */
        char mixture[BG_MIXTURE_SIZES * 52];
        h5_attr_string(c, g, "mixture", bg_mixture_format(&st.params.mixture, 17, mixture,
                                                          sizeof mixture));
    }
#define W_DOUBLE(f) h5_attr_double(c, g, #f, st.f);
    STATE_DOUBLES(W_DOUBLE)
#undef W_DOUBLE
#define W_INT(f) h5_attr_int(c, g, #f, st.f);
    STATE_INTS(W_INT)
#undef W_INT
    h5_attr_uint64s(c, g, "rng", st.rng.s, 4);
    h5_attr_int(c, g, "events_tracking", st.events.tracking);
    h5_attr_int(c, g, "events_starts", st.events.starts);
    h5_attr_int(c, g, "events_ends", st.events.ends);
    h5_attr_int(c, g, "events_durations", st.events.durations);
    h5_attr_double(c, g, "events_duration_sum", st.events.duration_sum);
    const hsize_t n = (hsize_t)st.N, n1 = n + 1, np = (hsize_t)st.npairs, nb = BG_THETA_BINS;
#define W_SLOT(f, ds) h5_write(c, g, #ds, H5T_NATIVE_DOUBLE, 1, &n, 0, st.f);
    SLOT_ARRAYS(W_SLOT)
#undef W_SLOT
    h5_write(c, g, "slot_id", H5T_NATIVE_INT32, 1, &n, 0, st.id);
    h5_write(c, g, "list_start", H5T_NATIVE_INT32, 1, &n1, 0, st.start);
    h5_write(c, g, "list_j", H5T_NATIVE_INT32, 1, &np, 0, st.pair_j);
    h5_write(c, g, "list_image", H5T_NATIVE_UINT8, 1, &np, 0, st.image);
    h5_write(c, g, "list_contact", H5T_NATIVE_UINT8, 1, &np, 0, st.contact);
    h5_write(c, g, "list_since", H5T_NATIVE_DOUBLE, 1, &np, 0, st.since);
    h5_write(c, g, "events_hist", H5T_NATIVE_INT64, 1, &nb, 0, st.events.hist);
    if (st.w) {  /* friction's spins and springs (friction.h), in a frictional state only */
#define W_SPIN(f, ds, len) h5_write(c, g, #ds, H5T_NATIVE_DOUBLE, 1, &len, 0, st.f);
        FRICTION_ARRAYS(W_SPIN)
#undef W_SPIN
        if (st.roll)  /* rolling resistance's springs: a state without it as before */
            h5_write(c, g, "list_roll", H5T_NATIVE_DOUBLE, 1, &np, 0, st.roll);
        if (st.wall_key) {  /* the walls' springs, by original index (walls.h) */
            const hsize_t places = n * BG_WALL_SPRINGS;
            h5_write(c, g, "wall_spring_key", H5T_NATIVE_INT32, 1, &places, 0, st.wall_key);
            h5_write(c, g, "wall_spring_xi_x", H5T_NATIVE_DOUBLE, 1, &places, 0, st.wall_xi_x);
            h5_write(c, g, "wall_spring_xi_y", H5T_NATIVE_DOUBLE, 1, &places, 0, st.wall_xi_y);
            h5_attr_double(c, g, "wall_slip", st.wall_slip);
        }
    }
    h5_group_close(g);
}

void h5_write_snapshot(h5_ctx *c, hid_t file, const char *name, const bg_system *s)
{
    h5_write_h5md_header(c, file);
    write_h5md(c, file, name, s);
    write_exact(c, file, name, s);
}

/* The H5MD view must be the exact state's, to the bit: what another
 * reader of the file sees is what bagnold continues from. Reading it also
 * verifies its checksums. */
static void check_h5md(h5_ctx *c, hid_t file, const char *name, const bg_system *s)
{
    if (c->status != BG_OK)
        return;
    char path[600];
    snprintf(path, sizeof path, "particles/%s", name);
    if (!h5_exists(file, "h5md") || !h5_exists(file, path)) {
        h5_fail(c, BG_EFORMAT, "snapshot '%s': the H5MD part (/h5md, /%s) is missing", name,
                path);
        return;
    }
    const int N = s->N;
    double *mine = malloc((size_t)N * 8 * sizeof *mine), *theirs = mine + 6 * (size_t)N;
    int32_t *species = malloc(2 * (size_t)N * sizeof *species), *their_species = species + N;
    if (!mine || !species) {
        h5_fail(c, BG_ENOMEM, "out of memory checking snapshot '%s'", name);
        free(mine);
        free(species);
        return;
    }
    double *x = mine, *y = x + N, *vx = y + N, *vy = vx + N, *d = vy + N, *m = d + N;
    bg_system_state(s, x, y, vx, vy);
    h5_per_disk(s, d, m, species);
    hid_t p = h5_group_open(c, file, path);
    const hsize_t dims[3] = {1, (hsize_t)N, 2}, n = (hsize_t)N, two = 2, one = 1;
    const char *what = NULL;
    h5_read(c, p, "position/value", H5T_NATIVE_DOUBLE, 3, dims, theirs);
    for (int i = 0; c->status == BG_OK && !what && i < N; i++)
        if (theirs[2 * i] != x[i] || theirs[2 * i + 1] != y[i])
            what = "position";
    h5_read(c, p, "velocity/value", H5T_NATIVE_DOUBLE, 3, dims, theirs);
    for (int i = 0; c->status == BG_OK && !what && i < N; i++)
        if (theirs[2 * i] != vx[i] || theirs[2 * i + 1] != vy[i])
            what = "velocity";
    h5_read(c, p, "diameter", H5T_NATIVE_DOUBLE, 1, &n, theirs);
    for (int i = 0; c->status == BG_OK && !what && i < N; i++)
        if (theirs[i] != d[i])
            what = "diameter";
    h5_read(c, p, "mass", H5T_NATIVE_DOUBLE, 1, &n, theirs);
    for (int i = 0; c->status == BG_OK && !what && i < N; i++)
        if (theirs[i] != m[i])
            what = "mass";
    h5_read(c, p, "species", H5T_NATIVE_INT32, 1, &n, their_species);
    for (int i = 0; c->status == BG_OK && !what && i < N; i++)
        if (their_species[i] != species[i])
            what = "species";
    h5_read(c, p, "box/edges", H5T_NATIVE_DOUBLE, 1, &two, theirs);
    if (c->status == BG_OK && !what && (theirs[0] != s->box.L || theirs[1] != s->box.L))
        what = "box/edges";
    bg_box reduced = s->box;
    bg_box_reduce(&reduced);
    h5_read(c, p, "box/lees_edwards_offset/value", H5T_NATIVE_DOUBLE, 1, &one, theirs);
    if (c->status == BG_OK && !what && theirs[0] != reduced.offset)
        what = "box/lees_edwards_offset";
    if (what)
        h5_fail(c, BG_EFORMAT, "snapshot '%s': its H5MD %s disagrees with its exact state", name,
                what);
    h5_group_close(p);
    free(mine);
    free(species);
}

/* The named parameters of a state by their names (the dissipation law
 * "CD_n", the dynamics, the tangential spring's law); a file from before
 * one was chosen has none: its default (CD_n, inertial, linear). An
 * unknown name is refused. */
static void read_law(h5_ctx *c, hid_t g, bg_params *p)
{
    for (int k = 0; k < bg_nparameters; k++) {
        const bg_parameter *r = &bg_parameters[k];
        if (r->kind != BG_PARAM_NAMED || !h5_exists_attr(g, r->name))
            continue;
        char *name = h5_read_attr_string_dup(c, g, r->name);
        const int v = name ? r->from_name(name) : -1;
        if (name && v < 0)
            h5_fail(c, BG_EFORMAT, "%s '%s' is unknown", r->meaning, name);
        if (v >= 0)
            bg_parameter_set(p, k, v);
        free(name);
    }
    /* the step's rule; a file from before it was recorded used the paper's
     * (or its dt, "given": the step is then dt whatever the rule) */
    if (h5_exists_attr(g, "dt_rule")) {
        char *name = h5_read_attr_string_dup(c, g, "dt_rule");
        const int r = name && strcmp(name, "given") ? bg_dt_rule_from_name(name) : 0;
        if (r < 0)
            h5_fail(c, BG_EFORMAT, "dt_rule '%s' is unknown", name);
        p->dt_rule = r < 0 ? BG_DT_PAPER : (bg_dt_rule)r;
        free(name);
    }
}

/* The exact state's numbers (attributes of group g) into st; returns N. */
static int64_t read_state_numbers(h5_ctx *c, hid_t g, bg_state *st)
{
    memset(st, 0, sizeof *st);
    bg_params_init(&st->params);
    int64_t N = h5_read_attr_int(c, g, "N");
    for (int k = 0; k < bg_nparameters; k++) {  /* a newer one absent: its default */
        const bg_parameter *r = &bg_parameters[k];
        const char *then = bg_store_name_then(r->name), *name = r->name;
        if (then && !h5_exists_attr(g, name) && h5_exists_attr(g, then))
            name = then;  /* as an earlier version called it */
        if (r->kind == BG_PARAM_REAL && ((r->flags & BG_PARAM_FORMAT_1) || h5_exists_attr(g, name)))
            bg_parameter_set(&st->params, k, h5_read_attr_double(c, g, name));
    }
    h5_read_attr_uint64s(c, g, "seed", &st->params.seed, 0);
    read_law(c, g, &st->params);
    if (h5_exists_attr(g, "mixture")) {  /* the exact text of bg_mixture_format */
        char *text = h5_read_attr_string_dup(c, g, "mixture"), why[256];
        if (text && bg_mixture_parse(text, &st->params.mixture, why, sizeof why) != BG_OK)
            h5_fail(c, BG_EFORMAT, "%s", why);
        free(text);
    }
#define R_DOUBLE(f) st->f = h5_read_attr_double(c, g, #f);
    STATE_DOUBLES(R_DOUBLE)
#undef R_DOUBLE
#define R_LATER(f, absent) st->f = h5_exists_attr(g, #f) ? h5_read_attr_double(c, g, #f) : absent;
    STATE_LATER(R_LATER)
#undef R_LATER
#define R_WALL(f) st->f = st->params.walls != BG_WALLS_NONE ? h5_read_attr_double(c, g, #f) : 0.0;
    WALL_STATE(R_WALL)
#undef R_WALL
#define R_INT(f) st->f = h5_read_attr_int(c, g, #f);
    STATE_INTS(R_INT)
#undef R_INT
    h5_read_attr_uint64s(c, g, "rng", st->rng.s, 4);
    st->events.tracking = h5_read_attr_int(c, g, "events_tracking") != 0;
    st->events.starts = h5_read_attr_int(c, g, "events_starts");
    st->events.ends = h5_read_attr_int(c, g, "events_ends");
    st->events.durations = h5_read_attr_int(c, g, "events_durations");
    st->events.duration_sum = h5_read_attr_double(c, g, "events_duration_sum");
    return N;
}

/* The exact state's arrays (datasets of group g) into one block mem, laid
 * out as read_snapshot sized it, and st pointed at them. */
static void read_state_arrays(h5_ctx *c, hid_t g, bg_state *st, size_t n, void *mem)
{
    const size_t np = (size_t)st->npairs;
    double *d = mem;
    double *arrays[9];
    for (int k = 0; k < 9; k++)
        arrays[k] = d + k * n;
    double *since = d + 9 * n;
    int32_t *id = (int32_t *)(since + np), *start = id + n, *pj = start + n + 1;
    uint8_t *image = (uint8_t *)(pj + np), *contact = image + np;
    const hsize_t hn = n, hn1 = n + 1, hnp = np, hb = BG_THETA_BINS;
    int k = 0;
#define R_SLOT(f, ds) h5_read(c, g, #ds, H5T_NATIVE_DOUBLE, 1, &hn, arrays[k]); st->f = arrays[k++];
    SLOT_ARRAYS(R_SLOT)
#undef R_SLOT
    h5_read(c, g, "slot_id", H5T_NATIVE_INT32, 1, &hn, id);
    h5_read(c, g, "list_start", H5T_NATIVE_INT32, 1, &hn1, start);
    h5_read(c, g, "list_j", H5T_NATIVE_INT32, 1, &hnp, pj);
    h5_read(c, g, "list_image", H5T_NATIVE_UINT8, 1, &hnp, image);
    h5_read(c, g, "list_contact", H5T_NATIVE_UINT8, 1, &hnp, contact);
    h5_read(c, g, "list_since", H5T_NATIVE_DOUBLE, 1, &hnp, since);
    h5_read(c, g, "events_hist", H5T_NATIVE_INT64, 1, &hb, st->events.hist);
    st->N = (int)n;
    st->params.N = (int)n;
    st->id = id;
    st->start = start;
    st->pair_j = pj;
    st->image = image;
    st->contact = contact;
    st->since = since;
}

/* A frictional state's spins and springs, and with walls the walls'
 * (datasets of group g), into a block of their own, st pointed at them;
 * NULL (and c failed) if not. */
static void *read_friction(h5_ctx *c, hid_t g, bg_state *st, size_t n)
{
    const size_t np = (size_t)st->npairs;
    const size_t places = st->params.walls != BG_WALLS_NONE ? n * BG_WALL_SPRINGS : 0;
    /* the keys' int32s in doubles' room, two to a double */
    double *d = malloc((2 * n + 4 * np + 1 + 2 * places + (places + 1) / 2) * sizeof *d);
    if (!d) {
        h5_fail(c, BG_ENOMEM, "out of memory for the spins of %zu disks", n);
        return NULL;
    }
    const hsize_t hn = n, hnp = np;
    double *at = d;
#define R_SPIN(f, ds, len)                                                 \
    h5_read(c, g, #ds, H5T_NATIVE_DOUBLE, 1, &h##len, at);                 \
    st->f = at;                                                            \
    at += len;
    FRICTION_ARRAYS(R_SPIN)
#undef R_SPIN
    /* rolling resistance's springs, where it is in effect; a file without
     * them (from before it, or without it) has none */
    st->roll = NULL;
    if (st->params.friction_rolling > 0) {
        h5_read(c, g, "list_roll", H5T_NATIVE_DOUBLE, 1, &hnp, at);
        st->roll = at;
        at += np;
    }
    if (places) {  /* walls with friction came together: every such file has their springs */
        const hsize_t hp = places;
        h5_read(c, g, "wall_spring_xi_x", H5T_NATIVE_DOUBLE, 1, &hp, at);
        st->wall_xi_x = at;
        h5_read(c, g, "wall_spring_xi_y", H5T_NATIVE_DOUBLE, 1, &hp, at + places);
        st->wall_xi_y = at + places;
        int32_t *key = (int32_t *)(at + 2 * places);
        h5_read(c, g, "wall_spring_key", H5T_NATIVE_INT32, 1, &hp, key);
        st->wall_key = key;
        st->wall_slip = h5_read_attr_double(c, g, "wall_slip");
    }
    return d;
}

bg_system *h5_read_snapshot(h5_ctx *c, hid_t file, const char *name)
{
    char path[600];
    snprintf(path, sizeof path, "parameters/%s", name);
    if (c->status == BG_OK && !h5_exists(file, path)) {
        h5_fail(c, BG_EFORMAT, "no bagnold snapshot '%s' (group %s is missing)", name, path);
        return NULL;
    }
    hid_t g = h5_group_open(c, file, path);
    bg_state st;
    const int64_t N = read_state_numbers(c, g, &st);
    if (c->status == BG_OK && (N < 2 || N > (1 << 28) || st.npairs < 0
                               || st.npairs > MAX_PAIRS_PER_DISK * N))
        h5_fail(c, BG_EFORMAT, "snapshot '%s': N = %lld or npairs = %lld is out of range",
                name, (long long)N, (long long)st.npairs);
    bg_system *s = NULL;
    void *mem = NULL, *spin = NULL;
    if (c->status == BG_OK) {
        const size_t n = (size_t)N, np = (size_t)st.npairs;
        size_t bytes = 9 * n * sizeof(double) + np * sizeof(double)
                       + (2 * n + 1 + np) * sizeof(int32_t) + 2 * np;
        if (!(mem = malloc(bytes ? bytes : 1)))
            h5_fail(c, BG_ENOMEM, "out of memory for snapshot '%s' (N = %lld)", name,
                    (long long)N);
    }
    if (mem) {
        read_state_arrays(c, g, &st, (size_t)N, mem);
        if (c->status == BG_OK && st.params.friction_mu > 0)
            spin = read_friction(c, g, &st, (size_t)N);
        for (int b = 0; b < BG_THETA_BINS && c->status == BG_OK; b++)
            if (st.events.hist[b] < 0)
                h5_fail(c, BG_EFORMAT, "snapshot '%s': negative histogram count", name);
        char why[256];
        if (c->status == BG_OK && bg_system_create_from_state(&st, &s, why, sizeof why) != BG_OK)
            h5_fail(c, BG_EFORMAT, "snapshot '%s' is inconsistent: %s", name, why);
        free(mem);
        free(spin);
    }
    h5_group_close(g);
    if (s)
        check_h5md(c, file, name, s);
    if (s && c->status != BG_OK) {
        bg_system_destroy(s);
        s = NULL;
    }
    return s;
}

bg_status bg_snapshot_names(const char *path, char ***names, size_t *n, char *msg, size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    h5_names l = {0};
    hid_t f = h5_open(&c, path);
    h5_list(&c, f, "parameters", &l);
    h5_close_file(f);
    if (c.status != BG_OK) {
        bg_names_free(l.names, l.n);
        l.names = NULL;
        l.n = 0;
    }
    *names = l.names;
    *n = l.n;
    return c.status;
}

bg_status bg_snapshot_save(const char *path, const char *name, const bg_system *s,
                           int replace, char *msg, size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    if (!h5_valid_name(&c, name))
        return c.status;
    hid_t old = -1;
    if (access(path, F_OK) == 0) {  /* add to what is there */
        old = h5_open(&c, path);
        char group[600];
        snprintf(group, sizeof group, "parameters/%s", name);
        if (c.status == BG_OK && h5_exists(old, group) && !replace)
            h5_fail(&c, BG_EINVAL, "already holds a snapshot '%s' (choose another name, "
                    "or replace it)", name);
        snprintf(group, sizeof group, "profiles/%s", name);
        if (c.status == BG_OK && h5_exists(old, group))  /* its snapshot is the profile's */
            h5_fail(&c, BG_EINVAL, "holds a profile '%s', whose system its snapshot of that "
                    "name is: choose another name", name);
    }
    char tmp[1100];
    hid_t f = h5_create(&c, path, tmp, sizeof tmp);
    if (old >= 0) {  /* everything else the file holds: snapshots, and profiles (store.h) */
        h5_copy_groups(&c, old, f, "particles", name);
        h5_copy_groups(&c, old, f, "parameters", name);
        h5_copy_groups(&c, old, f, "profiles", NULL);
        h5_close_file(old);
    }
    h5_write_snapshot(&c, f, name, s);
    h5_commit(&c, f, tmp, path);
    return c.status;
}

bg_status bg_snapshot_load(const char *path, const char *name, bg_system **out,
                           char *msg, size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    *out = NULL;
    hid_t f = h5_open(&c, path);
    h5_names l = {0};
    if (!name) {
        h5_list(&c, f, "parameters", &l);
        if (c.status == BG_OK && l.n != 1)
            h5_fail(&c, BG_EINVAL, "holds %zu snapshots: say which one", l.n);
        else if (c.status == BG_OK)
            name = l.names[0];
    }
    if (name && h5_valid_name(&c, name))
        *out = h5_read_snapshot(&c, f, name);
    bg_names_free(l.names, l.n);
    h5_close_file(f);
    return c.status;
}
