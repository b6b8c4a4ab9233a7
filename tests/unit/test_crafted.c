/* test_crafted.c — files crafted to lie: a snapshot or run file edited
 * with HDF5 itself (so every checksum is right) into something a
 * measurement cannot have written. Each must be refused, with a message
 * naming the file and what is wrong; none may crash or load (run under
 * the sanitizer build). Then one-bit flips: every flipped file that loads
 * must also read whole in h5dump, so that bagnold verifies what another
 * reader verifies.
 *   test_crafted [FLIPS]   (default 150) */
#define _POSIX_C_SOURCE 200809L
#include <hdf5.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "check.h"
#include <bagnold/measure.h>
#include "rng.h"
#include <bagnold/store.h>
#include "integrate.h"

static char dir[256];
static char good_snap[300], good_run[300], work[300];

static bg_system *sheared(void)
{
    bg_params p;
    bg_params_init(&p);
    p.N = 64;
    p.phi = 0.8;
    p.rate = 1e-2;
    p.seed = 3;
    bg_system *s = NULL;
    CHECK(bg_system_create(&p, &s, NULL, 0) == BG_OK);
    CHECK(bg_integrate(s, 400) == BG_OK);
    return s;
}

static void copy_file(const char *from, const char *to)
{
    char cmd[700];
    snprintf(cmd, sizeof cmd, "cp '%s' '%s'", from, to);
    CHECK(system(cmd) == 0);
}

/* Edits of the copy at `work`, through HDF5. */
static void set_attr(const char *object, const char *name, double v)
{
    hid_t f = H5Fopen(work, H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t o = H5Oopen(f, object, H5P_DEFAULT);
    hid_t a = H5Aopen(o, name, H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    if (H5Tget_class(t) == H5T_INTEGER) {
        int64_t i = (int64_t)v;
        CHECK(H5Awrite(a, H5T_NATIVE_INT64, &i) >= 0);
    } else {
        CHECK(H5Awrite(a, H5T_NATIVE_DOUBLE, &v) >= 0);
    }
    H5Tclose(t);
    H5Aclose(a);
    H5Oclose(o);
    H5Fclose(f);
}

/* Replaces dataset `name` by one of another type or shape, holding the
 * old values (converted) or a value edited at `at`. */
static void rewrite_dataset(const char *name, hid_t type, int drop_last, int at, double value)
{
    hid_t f = H5Fopen(work, H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    hid_t sp = H5Dget_space(d);
    hsize_t dims[3] = {0, 0, 0};
    int rank = H5Sget_simple_extent_dims(sp, dims, NULL);
    hssize_t n = H5Sget_simple_extent_npoints(sp);
    double *v = malloc((size_t)n * sizeof *v);
    CHECK(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
    H5Sclose(sp);
    H5Dclose(d);
    if (at >= 0)
        v[at] = value;
    for (hssize_t k = 0; at == -2 && k < n; k++)  /* -2: every element */
        v[k] = value;
    if (drop_last)
        dims[rank > 1 ? 1 : 0]--;
    CHECK(H5Ldelete(f, name, H5P_DEFAULT) >= 0);
    sp = H5Screate_simple(rank, dims, NULL);
    d = H5Dcreate2(f, name, type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    CHECK(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) >= 0);
    free(v);
    H5Dclose(d);
    H5Sclose(sp);
    H5Fclose(f);
}

static void set_scalar(const char *name, double v)
{
    hid_t f = H5Fopen(work, H5F_ACC_RDWR, H5P_DEFAULT);
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    CHECK(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) >= 0);
    H5Dclose(d);
    H5Fclose(f);
}

static void remove_object(const char *name)
{
    hid_t f = H5Fopen(work, H5F_ACC_RDWR, H5P_DEFAULT);
    CHECK(H5Ldelete(f, name, H5P_DEFAULT) >= 0);
    H5Fclose(f);
}

/* The edited snapshot must be refused with a message containing `why`. */
static void snapshot_refused(const char *what, const char *why)
{
    char msg[512] = "";
    bg_system *s = NULL;
    bg_status st = bg_snapshot_load(work, "steady", &s, msg, sizeof msg);
    if (st == BG_OK || !strstr(msg, why) || !strstr(msg, work))
        fprintf(stderr, "%s: expected a refusal with '%s', got %d: %s\n", what, why, st, msg);
    CHECK(st != BG_OK && s == NULL && strstr(msg, why) && strstr(msg, work));
    bg_system_destroy(s);
}

static void run_refused(const char *what, const char *why)
{
    char msg[512] = "";
    bg_run_record rec;
    bg_system *s = NULL;
    bg_status st = bg_run_read(work, &rec, &s, msg, sizeof msg);
    if (st == BG_OK || !strstr(msg, why))
        fprintf(stderr, "%s: expected a refusal with '%s', got %d: %s\n", what, why, st, msg);
    CHECK(st != BG_OK && s == NULL && strstr(msg, why));
    if (st == BG_OK) {
        bg_run_record_free(&rec);
        bg_system_destroy(s);
    }
}

#define EXACT "parameters/steady"
#define VIEW "particles/steady"

static void test_snapshots(void)
{
    copy_file(good_snap, work);  /* the copy itself loads */
    char msg[512];
    bg_system *s = NULL;
    CHECK(bg_snapshot_load(work, "steady", &s, msg, sizeof msg) == BG_OK);
    bg_system_destroy(s);

    copy_file(good_snap, work), set_attr(EXACT, "L", 1e6);
    snapshot_refused("L = 1e6", "not the parameters' phi");
    copy_file(good_snap, work), rewrite_dataset(EXACT "/slot_radius", H5T_NATIVE_DOUBLE, 0, 0, 0.55);
    snapshot_refused("a radius", "is neither 1/2 nor ratio/2");
    copy_file(good_snap, work), rewrite_dataset(EXACT "/slot_radius", H5T_NATIVE_DOUBLE, 0, -2, 0.5);
    snapshot_refused("every disk made small", "disks are small: half must be");
    copy_file(good_snap, work), set_attr(EXACT, "offset", 1e300);
    snapshot_refused("offset 1e300", "offset");
    copy_file(good_snap, work), set_attr(EXACT, "time", -5);
    snapshot_refused("a negative time", "is negative");
    copy_file(good_snap, work), rewrite_dataset(EXACT "/slot_x", H5T_NATIVE_FLOAT, 0, -1, 0);
    snapshot_refused("positions as float32", "slot_x' is not stored as the 8-byte float");
    copy_file(good_snap, work), rewrite_dataset(EXACT "/slot_x", H5T_NATIVE_INT32, 0, -1, 0);
    snapshot_refused("positions as int32", "slot_x' is not stored as the 8-byte float");
    /* a duplicated pair: list_j[1] = list_j[0] within row 0's slots, if row 0 has two */
    copy_file(good_snap, work);
    {
        hid_t f = H5Fopen(work, H5F_ACC_RDWR, H5P_DEFAULT);
        hid_t d = H5Dopen2(f, EXACT "/list_start", H5P_DEFAULT);
        int32_t start[65];
        CHECK(H5Dread(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, start) >= 0);
        H5Dclose(d);
        int row = 0;
        while (row < 64 && start[row + 1] - start[row] < 2)
            row++;
        CHECK(row < 64);
        d = H5Dopen2(f, EXACT "/list_j", H5P_DEFAULT);
        hid_t sp = H5Dget_space(d);
        hssize_t n = H5Sget_simple_extent_npoints(sp);
        int32_t *j = malloc((size_t)n * sizeof *j);
        CHECK(H5Dread(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j) >= 0);
        j[start[row] + 1] = j[start[row]];
        CHECK(H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, j) >= 0);
        free(j);
        H5Sclose(sp);
        H5Dclose(d);
        H5Fclose(f);
    }
    snapshot_refused("a duplicated pair", "holds the pair");
    /* the H5MD view against the exact state */
    copy_file(good_snap, work), rewrite_dataset(VIEW "/position/value", H5T_NATIVE_DOUBLE, 1, -1, 0);
    snapshot_refused("a position shape of N - 1", "position/value");
    copy_file(good_snap, work), rewrite_dataset(VIEW "/position/value", H5T_NATIVE_DOUBLE, 0, 7, NAN);
    snapshot_refused("a NaN position", "its H5MD position disagrees");
    const double edges[] = {0, -1, 2};
    for (int k = 0; k < 3; k++) {
        copy_file(good_snap, work);
        hid_t f = H5Fopen(work, H5F_ACC_RDWR, H5P_DEFAULT);
        hid_t d = H5Dopen2(f, VIEW "/box/edges", H5P_DEFAULT);
        double e[2];
        CHECK(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, e) >= 0);
        e[0] = e[1] = edges[k] == 2 ? 2 * e[0] : edges[k] * e[0];
        CHECK(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, e) >= 0);
        H5Dclose(d);
        H5Fclose(f);
        snapshot_refused("box edges", "box/edges disagrees");
    }
    copy_file(good_snap, work), remove_object("particles");
    snapshot_refused("no /particles", "the H5MD part");
    copy_file(good_snap, work), remove_object("h5md");
    snapshot_refused("no /h5md", "the H5MD part");
}

static void test_run_files(void)
{
    copy_file(good_run, work), set_attr("runs/r", "N", 999);
    run_refused("N = 999 in the record", "disagrees with its measurement's N");
    copy_file(good_run, work), set_scalar("runs/r/averages/Bp", NAN);
    run_refused("a NaN average", "its average Bp is not a finite number");
    copy_file(good_run, work), set_scalar("runs/r/averages/W", NAN);
    run_refused("a NaN sampled average", "its average W is not a finite number");
    copy_file(good_run, work), rewrite_dataset("observables/r/starts/value", H5T_NATIVE_INT64, 0, 3,
                                                 -4);
    run_refused("a negative event counter", "event counters");
    copy_file(good_run, work), set_attr("runs/r", "plan_rate", 0);
    run_refused("a rate of 0 beside a sheared state", "its state has rate");
    copy_file(good_run, work), set_attr("runs/r", "plan_steps", 2305843009213693952.0);
    run_refused("a plan of 2^61 steps", "samples is more than");
}

static void test_flips(int flips)
{
    if (system("h5dump --version > /dev/null 2>&1") != 0) {
        fprintf(stderr, "bit flips: skipped, h5dump (Debian's hdf5-tools) is not installed\n");
        return;
    }
    long n;
    FILE *f = fopen(good_snap, "rb");
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *orig = malloc((size_t)n), *copy = malloc((size_t)n);
    CHECK(fread(orig, 1, (size_t)n, f) == (size_t)n);
    fclose(f);
    bg_rng rng;
    bg_rng_seed(&rng, 21);
    int loaded = 0, unread = 0;
    for (int t = 0; t < flips; t++) {
        memcpy(copy, orig, (size_t)n);
        long at = (long)(bg_rng_uniform(&rng) * n);
        copy[at] ^= (unsigned char)(1u << (bg_rng_next(&rng) % 8));
        FILE *g = fopen(work, "wb");
        fwrite(copy, 1, (size_t)n, g);
        fclose(g);
        char msg[512];
        bg_system *s = NULL;
        if (bg_snapshot_load(work, "steady", &s, msg, sizeof msg) != BG_OK)
            continue;
        bg_system_destroy(s);
        loaded++;
        char cmd[600];
        snprintf(cmd, sizeof cmd, "h5dump '%s' > /dev/null 2>&1", work);
        if (system(cmd) != 0) {
            fprintf(stderr, "a flip at byte %ld loads, but h5dump cannot read the file\n", at);
            unread++;
        }
    }
    fprintf(stderr, "bit flips: %d of %d load, each readable by h5dump too\n", loaded, flips);
    CHECK(unread == 0);
    CHECK(loaded < flips / 4);  /* most flips are found: the check is not vacuous */
    free(orig);
    free(copy);
}

int main(int argc, char **argv)
{
    int flips = argc > 1 ? atoi(argv[1]) : 150;
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/bagnold-test-crafted-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir))
        return perror("mkdtemp"), 1;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    snprintf(good_snap, sizeof good_snap, "%s/snap.h5", dir);
    snprintf(good_run, sizeof good_run, "%s/run.h5", dir);
    snprintf(work, sizeof work, "%s/work.h5", dir);
    bg_system *s = sheared();
    char msg[512];
    CHECK(bg_snapshot_save(good_snap, "steady", s, 0, msg, sizeof msg) == BG_OK);
    bg_measure_opts o = {.steps = 400, .every = 20, .discard = 0.5};
    bg_measurement m;
    CHECK(bg_measure(s, &o, &m) == BG_OK);
    CHECK(bg_run_write(good_run, "r", NULL, 0, &m, s, BG_RUN_WHOLE, msg, sizeof msg) == BG_OK);
    bg_measurement_free(&m);
    bg_system_destroy(s);
    test_snapshots();
    test_run_files();
    test_flips(flips);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return CHECK_DONE();
}
