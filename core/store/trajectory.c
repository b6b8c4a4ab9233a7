/* trajectory.c — multi-frame H5MD trajectories (layout in
 * trajectory.h), streamed: each frame is appended to the file's chunked
 * extendible datasets and flushed, so that a run killed loses at most the
 * frame it was writing; a resumed run cuts the frames after its checkpoint
 * and appends its own. */
#define _POSIX_C_SOURCE 200809L
#include <bagnold/trajectory.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "h5.h"
#include "system_impl.h"

struct bg_trajectory {
    h5_ctx c;
    hid_t file;
    char path[1024];
    char msg[512];     /* h5_ctx's, copied out to the caller's */
    int N;
    size_t frames;
    double *frame;     /* 7N scratch of a frame: x, y, vx, vy, then (N, 2) pairs */
};

static bg_status report(bg_trajectory *t, char *msg, size_t len)
{
    if (t->c.status != BG_OK && msg && len)
        snprintf(msg, len, "%s", t->msg);
    return t->c.status;
}

/* An empty extendible time-dependent element, its step and time linked
 * from position's (written first). */
static void element(h5_ctx *c, hid_t g, const char *name, int rank, const hsize_t *frame,
                    const char *unit)
{
    hsize_t dims[3] = {0, frame[0], frame[1]};
    char value[64];
    snprintf(value, sizeof value, "%s/value", name);
    h5_group_close(h5_group_create(c, g, name));
    if (!strcmp(name, "position")) {
        const hsize_t zero = 0;
        h5_write(c, g, "position/step", H5T_NATIVE_INT64, 1, &zero, 1, NULL);
        h5_write(c, g, "position/time", H5T_NATIVE_DOUBLE, 1, &zero, 1, NULL);
        h5_unit(c, g, "position/time", "tau_e");
    } else {
        h5_link(c, g, "position/step", name, "step");
        h5_link(c, g, "position/time", name, "time");
    }
    h5_write(c, g, value, H5T_NATIVE_DOUBLE, rank, dims, 1, NULL);
    h5_unit(c, g, value, unit);
}

/* The trajectory's struct for s, its path set; NULL (and msg) if not. */
static bg_trajectory *allocate(const char *path, const bg_system *s, char *msg, size_t len,
                               bg_status *st)
{
    bg_trajectory *t = calloc(1, sizeof *t);
    double *frame = malloc((size_t)s->N * 7 * sizeof *frame);
    if (!t || !frame || strlen(path) >= sizeof t->path) {
        if (msg && len)
            snprintf(msg, len, "%s: %s", path, t && frame ? "the path is too long" : "out of memory");
        *st = t && frame ? BG_EINVAL : BG_ENOMEM;
        free(t);
        free(frame);
        return NULL;
    }
    snprintf(t->path, sizeof t->path, "%s", path);
    t->c = (h5_ctx){t->path, t->msg, sizeof t->msg, BG_OK};
    t->N = s->N;
    t->frame = frame;
    t->file = H5I_INVALID_HID;
    return t;
}

/* The frames of an open trajectory up to step (those after it cut). */
static void keep_until(bg_trajectory *t, int64_t step)
{
    h5_ctx *c = &t->c;
    hid_t g = h5_group_open(c, t->file, "particles/all");
    hsize_t F = h5_length(c, g, "position/step");
    if (c->status == BG_OK && h5_length(c, g, "diameter") != (hsize_t)t->N)
        h5_fail(c, BG_EINVAL, "its disks are not the %d of this system", t->N);
    int64_t *steps = c->status == BG_OK ? malloc((F ? F : 1) * sizeof *steps) : NULL;
    if (c->status == BG_OK && !steps)
        h5_fail(c, BG_ENOMEM, "out of memory for %llu frames", (unsigned long long)F);
    h5_read(c, g, "position/step", H5T_NATIVE_INT64, 1, &F, steps);
    hsize_t keep = 0;
    while (c->status == BG_OK && keep < F && steps[keep] <= step)
        keep++;
    static const char *const series[] = {"position/step", "position/time", "position/value",
                                         "velocity/value", "box/lees_edwards_offset/value"};
    for (size_t k = 0; k < sizeof series / sizeof *series; k++)
        h5_truncate(c, g, series[k], keep);
    if (c->status == BG_OK && h5_exists(g, "spin"))  /* a frictional run's */
        h5_truncate(c, g, "spin/value", keep);
    t->frames = keep;
    free(steps);
    h5_group_close(g);
    h5_flush(c, t->file);
}

bg_status bg_trajectory_continue(const char *path, const bg_system *s, bg_trajectory **out,
                                 char *msg, size_t len)
{
    *out = NULL;
    if (access(path, F_OK) != 0)  /* none to continue: a new one */
        return bg_trajectory_open(path, s, out, msg, len);
    bg_status st = BG_OK;
    bg_trajectory *t = allocate(path, s, msg, len, &st);
    if (!t)
        return st;
    t->file = h5_open_rw(&t->c, path);
    keep_until(t, s->steps);
    if ((st = report(t, msg, len)) != BG_OK) {
        bg_trajectory_close(t, 0, NULL, 0);
        return st;
    }
    *out = t;
    return BG_OK;
}

bg_status bg_trajectory_open(const char *path, const bg_system *s, bg_trajectory **out,
                             char *msg, size_t len)
{
    *out = NULL;
    bg_status st = BG_OK;
    bg_trajectory *t = allocate(path, s, msg, len, &st);
    if (!t)
        return st;
    double *frame = t->frame;
    h5_ctx *c = &t->c;
    t->file = h5_create_streamed(c, path);
    h5_write_h5md_header(c, t->file);
    hid_t g = h5_group_create(c, t->file, "particles/all");
    const hsize_t disks[2] = {(hsize_t)s->N, 2}, scalar[2] = {0, 0};
    element(c, g, "position", 3, disks, "d_s");
    element(c, g, "velocity", 3, disks, "d_s tau_e-1");
    double *d = frame, *m = frame + s->N;
    int32_t *species = (int32_t *)(frame + 2 * (size_t)s->N);
    h5_write_particles_fixed(c, g, s, d, m, species);
    element(c, g, "box/lees_edwards_offset", 1, scalar, "d_s");
    if (s->w)  /* friction turns the disks: their angular velocities about z */
        element(c, g, "spin", 2, disks, "tau_e-1");
    h5_group_close(g);
    h5_flush(c, t->file);
    st = report(t, msg, len);
    if (st != BG_OK) {
        bg_trajectory_close(t, 0, NULL, 0);
        return st;
    }
    *out = t;
    return BG_OK;
}

bg_status bg_trajectory_append(bg_trajectory *t, const bg_system *s, char *msg, size_t len)
{
    h5_ctx *c = &t->c;
    if (c->status == BG_OK && s->N != t->N)
        h5_fail(c, BG_EINVAL, "a frame of %d disks in a trajectory of %d", s->N, t->N);
    const int N = t->N;
    if (c->status == BG_OK) {
        double *x = t->frame, *y = x + N, *vx = y + N, *vy = vx + N, *xy = vy + N;
        bg_system_state(s, x, y, vx, vy);
        hid_t g = h5_group_open(c, t->file, "particles/all");
        const int64_t step = s->steps;
        h5_append(c, g, "position/step", H5T_NATIVE_INT64, &step);
        h5_append(c, g, "position/time", H5T_NATIVE_DOUBLE, &s->time);
        for (int i = 0; i < N; i++)
            xy[2 * i] = x[i], xy[2 * i + 1] = y[i];
        h5_append(c, g, "position/value", H5T_NATIVE_DOUBLE, xy);
        for (int i = 0; i < N; i++)
            xy[2 * i] = vx[i], xy[2 * i + 1] = vy[i];
        h5_append(c, g, "velocity/value", H5T_NATIVE_DOUBLE, xy);
        if (bg_system_spins(s, xy) && h5_exists(g, "spin"))
            h5_append(c, g, "spin/value", H5T_NATIVE_DOUBLE, xy);
        bg_box reduced = s->box;
        bg_box_reduce(&reduced);
        h5_append(c, g, "box/lees_edwards_offset/value", H5T_NATIVE_DOUBLE, &reduced.offset);
        h5_group_close(g);
        h5_flush(c, t->file);  /* on the disk, readable, before the run goes on */
    }
    if (c->status == BG_OK)
        t->frames++;
    return report(t, msg, len);
}

size_t bg_trajectory_frames(const bg_trajectory *t)
{
    return t->frames;
}

bg_status bg_trajectory_close(bg_trajectory *t, int commit, char *msg, size_t len)
{
    if (!t)
        return BG_OK;
    if (commit && t->file >= 0)
        h5_flush(&t->c, t->file);
    if (t->file >= 0 && H5Fclose(t->file) < 0 && commit)
        h5_fail(&t->c, BG_EIO, "HDF5 could not close it");
    bg_status st = commit ? report(t, msg, len) : BG_OK;
    free(t->frame);
    free(t);
    return st;
}

void bg_frames_free(bg_frames *f)
{
    free(f->diameter);
    free(f->species);
    free(f->step);
    free(f->time);
    free(f->offset);
    free(f->position);
    free(f->velocity);
    free(f->spin);
    memset(f, 0, sizeof *f);
}

/* The name of the only group under particles/ (a snapshot's or "all"). */
static void only_group(h5_ctx *c, hid_t particles, char *name, size_t len)
{
    H5G_info_t info;
    if (c->status != BG_OK)
        return;
    if (H5Gget_info(particles, &info) < 0 || info.nlinks != 1) {
        h5_fail(c, BG_EINVAL, "it holds %llu particle groups: name the one to read",
                (unsigned long long)(info.nlinks));
        return;
    }
    ssize_t got = H5Lget_name_by_idx(particles, ".", H5_INDEX_NAME, H5_ITER_INC, 0, name, len,
                                     H5P_DEFAULT);
    if (got <= 0 || (size_t)got >= len)
        h5_fail(c, BG_EFORMAT, "cannot read the particle group's name");
}

bg_status bg_frames_read(const char *path, const char *group, bg_frames *out, char *msg,
                         size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    memset(out, 0, sizeof *out);
    hid_t f = h5_open(&c, path);
    if (c.status == BG_OK && !h5_exists(f, "particles"))
        h5_fail(&c, BG_EFORMAT, "no /particles: not a snapshot, trajectory or run with a state");
    hid_t particles = h5_group_open(&c, f, "particles");
    char name[256] = "";
    if (group)
        snprintf(name, sizeof name, "%s", group);
    else
        only_group(&c, particles, name, sizeof name);
    if (c.status == BG_OK && !h5_exists(particles, name))
        h5_fail(&c, BG_EINVAL, "no particle group '%s'", name);
    hid_t g = h5_group_open(&c, particles, name);
    const hsize_t F = h5_length(&c, g, "position/step");
    hsize_t n = h5_length(&c, g, "diameter");
    if (c.status == BG_OK && (n < 1 || n > (1u << 28) || F > (1u << 24)
                              || (double)F * n > 1e9))
        h5_fail(&c, BG_EFORMAT, "%llu frames of %llu disks: not a size bagnold writes",
                (unsigned long long)F, (unsigned long long)n);
    if (c.status == BG_OK) {
        out->N = (int)n;
        out->count = F;
        out->diameter = malloc(n * sizeof *out->diameter);
        out->species = malloc(n * sizeof *out->species);
        out->step = malloc((F ? F : 1) * sizeof *out->step);
        out->time = malloc((F ? F : 1) * sizeof *out->time);
        out->offset = malloc((F ? F : 1) * sizeof *out->offset);
        out->position = malloc((F ? F : 1) * n * 2 * sizeof *out->position);
        out->velocity = malloc((F ? F : 1) * n * 2 * sizeof *out->velocity);
        if (!out->diameter || !out->species || !out->step || !out->time || !out->offset
            || !out->position || !out->velocity)
            h5_fail(&c, BG_ENOMEM, "out of memory for %llu frames", (unsigned long long)F);
    }
    const hsize_t two = 2, disks[3] = {F, n, 2};
    double edges[2] = {0, 0};
    h5_read(&c, g, "box/edges", H5T_NATIVE_DOUBLE, 1, &two, edges);
    if (c.status == BG_OK && h5_exists(g, "box")) {
        hid_t box = h5_group_open(&c, g, "box");
        out->walled = h5_attr_string_is(box, "boundary", 1, "none");
        h5_group_close(box);
    }
    h5_read(&c, g, "diameter", H5T_NATIVE_DOUBLE, 1, &n, out->diameter);
    h5_read(&c, g, "species", H5T_NATIVE_INT32, 1, &n, out->species);
    h5_read(&c, g, "position/step", H5T_NATIVE_INT64, 1, &F, out->step);
    h5_read(&c, g, "position/time", H5T_NATIVE_DOUBLE, 1, &F, out->time);
    h5_read(&c, g, "box/lees_edwards_offset/value", H5T_NATIVE_DOUBLE, 1, &F, out->offset);
    h5_read(&c, g, "position/value", H5T_NATIVE_DOUBLE, 3, disks, out->position);
    h5_read(&c, g, "velocity/value", H5T_NATIVE_DOUBLE, 3, disks, out->velocity);
    if (c.status == BG_OK && h5_exists(g, "spin")) {  /* a frictional system's */
        out->spin = malloc((F ? F : 1) * n * sizeof *out->spin);
        if (!out->spin)
            h5_fail(&c, BG_ENOMEM, "out of memory for %llu frames", (unsigned long long)F);
        h5_read(&c, g, "spin/value", H5T_NATIVE_DOUBLE, 2, disks, out->spin);
    }
    out->L = edges[0];
    if (c.status == BG_OK && !(edges[0] > 0 && edges[0] == edges[1]))
        h5_fail(&c, BG_EFORMAT, "the box edges are not a square's");
    h5_group_close(g);
    h5_group_close(particles);
    h5_close_file(f);
    if (c.status != BG_OK)
        bg_frames_free(out);
    return c.status;
}
