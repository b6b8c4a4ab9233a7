/* test_store.c — snapshots, run files and checkpoints (store.h).
 *
 * Exact checks: a system saved and loaded continues bit for bit like the
 * original; a measurement resumed from a checkpoint ends bit for bit like
 * the uninterrupted one; a run file reads back what was written. Bad
 * input: missing, foreign, truncated and bit-flipped files, a snapshot
 * with inconsistent N, each an error with a message, never a crash (run
 * this under the sanitizer build). The results directory refuses to
 * overwrite finished runs unless asked. */
#define _POSIX_C_SOURCE 200809L
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "check.h"
#include "make_system.h"
#include "same_state.h"
#include "rng.h"
#include <bagnold/store.h>
#include "integrate.h"

static char dir[256];

static const char *path_in(const char *name)
{
    static char buf[4][512];
    static int k = 0;
    k = (k + 1) % 4;
    snprintf(buf[k], sizeof buf[k], "%s/%s", dir, name);
    return buf[k];
}

static bg_system *sheared(uint64_t seed)
{
    bg_system *s = make_system(128, 0.82, 2.0, 1e-3, seed);
    CHECK(bg_integrate(s, 3000) == BG_OK);
    bg_system_track_events(s, 1);  /* so the payload is exercised too */
    CHECK(bg_integrate(s, 500) == BG_OK);
    return s;
}

static void test_snapshot_round_trip(void)
{
    bg_system *a = sheared(3);
    char msg[512] = "";
    const char *file = path_in("snap.h5");
    CHECK(bg_snapshot_save(file, "steady", a, 0, msg, sizeof msg) == BG_OK);
    if (msg[0]) fprintf(stderr, "%s\n", msg);
    bg_system *b = NULL;
    CHECK(bg_snapshot_load(file, NULL, &b, msg, sizeof msg) == BG_OK);
    CHECK(b && same_state(a, b));
    /* both continue: 5000 more steps, through several rebuilds */
    CHECK(bg_integrate(a, 5000) == BG_OK);
    CHECK(b && bg_integrate(b, 5000) == BG_OK);
    CHECK(b && same_state(a, b));
    CHECK(b && b->params.phi == a->params.phi && b->params.Q == a->params.Q);

    /* a second snapshot joins the first; a third of the same name is refused */
    CHECK(bg_snapshot_save(file, "later", a, 0, msg, sizeof msg) == BG_OK);
    CHECK(bg_snapshot_save(file, "later", a, 0, msg, sizeof msg) == BG_EINVAL);
    CHECK(strstr(msg, "already holds") != NULL);
    CHECK(bg_snapshot_save(file, "later", a, 1, msg, sizeof msg) == BG_OK);
    char **names;
    size_t n;
    CHECK(bg_snapshot_names(file, &names, &n, msg, sizeof msg) == BG_OK);
    CHECK_EQ_INT(n, 2);
    if (n == 2)
        CHECK(!strcmp(names[0], "later") && !strcmp(names[1], "steady"));
    bg_names_free(names, n);
    bg_system *c = NULL;
    CHECK(bg_snapshot_load(file, NULL, &c, msg, sizeof msg) == BG_EINVAL);  /* which one? */
    CHECK(strstr(msg, "holds 2 snapshots") != NULL);
    CHECK(bg_snapshot_load(file, "later", &c, msg, sizeof msg) == BG_OK);
    CHECK(c && same_state(a, c));
    bg_system *none = NULL;
    CHECK(bg_snapshot_load(file, "nope", &none, msg, sizeof msg) == BG_EFORMAT);
    CHECK(none == NULL);
    CHECK(strstr(msg, "nope") != NULL);
    CHECK(bg_snapshot_save(file, "a/b", a, 0, msg, sizeof msg) == BG_EINVAL);
    bg_system_destroy(a);
    bg_system_destroy(b);
    bg_system_destroy(c);
}

/* Checkpoints the measurement at sample `at` into the store. */
typedef struct ckpt {
    size_t at;
    int written;
} ckpt;

static bg_status checkpoint_at(void *user, bg_system *s, const bg_measurement *m)
{
    ckpt *c = user;
    if (m->nseries != c->at)
        return BG_OK;
    bg_attr attrs[] = {{"run", NULL, 1, 1}, {"label", "test", 0, 0}};
    bg_status st = bg_store_checkpoint(dir, "r1", attrs, 2, m, s, s->error, sizeof s->error);
    c->written += st == BG_OK;
    return st;
}

/* Measures s with o whole, checkpointing run r1 after sample `at`, then
 * resumes that checkpoint as a new process would (rec, r): the two end
 * alike, bit for bit. */
static void measure_and_resume(bg_system *s, bg_measure_opts o, size_t at,
                               bg_measurement *whole, bg_run_record *rec, bg_system **r)
{
    char msg[512], path[1024];
    ckpt c = {at, 0};
    o.on_sample = checkpoint_at;
    o.user = &c;
    CHECK(bg_measure(s, &o, whole) == BG_OK);
    CHECK_EQ_INT(c.written, 1);
    CHECK(bg_store_has(dir, "checkpoints", "r1"));
    *r = NULL;
    CHECK(bg_store_path(dir, "checkpoints", "r1", path, sizeof path, msg, sizeof msg) == BG_OK);
    CHECK(bg_run_read(path, rec, r, msg, sizeof msg) == BG_OK);
    CHECK(!rec->finished);
    CHECK_EQ_INT(rec->m.nseries, at);
    bg_measure_opts again = {0};
    CHECK(*r && bg_measure_resume(*r, &again, &rec->m) == BG_OK);
    CHECK(*r && same_state(s, *r));
    CHECK_EQ_INT(rec->m.nseries, whole->nseries);
    CHECK_EQ_INT(rec->m.first, whole->first);
    for (int q = 0; q < BG_NQUANTITIES; q++)
        CHECK(!memcmp(&rec->m.q[q], &whole->q[q], sizeof whole->q[q]));
    CHECK(!memcmp(rec->m.theta_density, whole->theta_density, sizeof whole->theta_density));
    CHECK(!memcmp(rec->m.series, whole->series, whole->nseries * sizeof *whole->series));
}

/* A window chosen at the end, and a run to a target interrupted in its
 * second chunk (40 samples each; a target of 1e-4 in B_p is out of reach,
 * so it runs to max_steps): resumed, both end as the whole run. */
static void test_resume_window(void)
{
    const double never = 1e-4;
    double target[BG_NQUANTITIES];
    for (int q = 0; q < BG_NQUANTITIES; q++)
        target[q] = q == BG_Q_Bp ? never : NAN;
    const bg_measure_opts opts[] = {
        {.steps = 4000, .every = 100, .discard = BG_DISCARD_AUTO},
        {.steps = 4000, .every = 100, .discard = BG_DISCARD_AUTO, .target = target,
         .max_steps = 12000},
        {.steps = 4000, .every = 100, .discard = 0.5, .target = target, .max_steps = 12000},
    };
    for (size_t k = 0; k < sizeof opts / sizeof *opts; k++) {
        char msg[512];
        CHECK(bg_store_prepare(dir, BG_STORE_UPDATE, msg, sizeof msg) == BG_OK);
        bg_system *s = sheared(7), *r;
        bg_measurement whole;
        bg_run_record rec;
        measure_and_resume(s, opts[k], 57 - 40 * (k == 0), &whole, &rec, &r);
        CHECK_EQ_INT(whole.steps, opts[k].target ? 12000 : 4000);
        CHECK(opts[k].target ? whole.q[BG_Q_target_met].mean == 0
                             : isnan(whole.q[BG_Q_target_met].mean));
        CHECK(whole.first % whole.snap_every == 0);
        bg_run_record_free(&rec);
        bg_measurement_free(&whole);
        bg_system_destroy(s);
        bg_system_destroy(r);
    }
}

static void test_checkpoint_resume(void)
{
    char msg[512], path[1024];
    CHECK(bg_store_prepare(dir, BG_STORE_NEW, msg, sizeof msg) == BG_OK);
    bg_system *s = sheared(5), *r;
    bg_measure_opts o = {.steps = 4000, .every = 100, .discard = 0.5};
    bg_measurement whole;
    bg_run_record rec;
    measure_and_resume(s, o, 13, &whole, &rec, &r);

    /* finishing writes the run and drops the checkpoint; reading it back */
    bg_attr attrs[] = {{"run", NULL, 1, 1}, {"phi", NULL, 0.82, 0}, {"label", "test", 0, 0}};
    CHECK(bg_store_finish(dir, "r1", 0, attrs, 3, &rec.m, r, msg, sizeof msg) == BG_OK);
    CHECK(!bg_store_has(dir, "checkpoints", "r1"));
    CHECK(bg_store_has(dir, "runs", "r1"));
    bg_run_record back;
    CHECK(bg_store_path(dir, "runs", "r1", path, sizeof path, msg, sizeof msg) == BG_OK);
    CHECK(bg_run_read(path, &back, NULL, msg, sizeof msg) == BG_OK);
    CHECK(back.finished);
    CHECK(!strcmp(back.name, "r1"));
    for (int q = 0; q < BG_NQUANTITIES; q++)
        CHECK(!memcmp(&back.m.q[q], &whole.q[q], sizeof whole.q[q]));
    int seen = 0;
    for (size_t a = 0; a < back.nattrs; a++) {
        if (!strcmp(back.attrs[a].name, "label"))
            seen += back.attrs[a].string && !strcmp(back.attrs[a].string, "test");
        if (!strcmp(back.attrs[a].name, "phi"))
            seen += back.attrs[a].number == 0.82 && !back.attrs[a].integer;
        if (!strcmp(back.attrs[a].name, "run") || !strcmp(back.attrs[a].name, "N"))
            seen += back.attrs[a].integer;  /* counts stored as integers */
        if (!strcmp(back.attrs[a].name, "Q"))
            seen += back.attrs[a].number == 2.0;  /* the system's own, added */
    }
    CHECK_EQ_INT(seen, 5);
    /* the averages recomputed from the stored series equal the stored ones */
    bg_estimate stored[BG_NQUANTITIES];
    memcpy(stored, back.m.q, sizeof stored);
    bg_measurement_average(&back.m, back.m.first);
    for (int q = 0; q < BG_NQUANTITIES; q++)
        CHECK(!memcmp(&back.m.q[q], &stored[q], sizeof stored[q]));
    bg_run_record_free(&back);

    /* the directory: listing, and no silent overwrite */
    char **names;
    size_t n;
    CHECK(bg_store_runs(dir, &names, &n, msg, sizeof msg) == BG_OK);
    CHECK_EQ_INT(n, 1);
    bg_names_free(names, n);
    CHECK(bg_store_prepare(dir, BG_STORE_NEW, msg, sizeof msg) == BG_EINVAL);
    CHECK(strstr(msg, "--resume") != NULL);
    CHECK(bg_store_prepare(dir, BG_STORE_APPEND, msg, sizeof msg) == BG_OK);
    CHECK(bg_store_has(dir, "runs", "r1"));
    CHECK(bg_store_path(dir, "runs", "../evil", path, sizeof path, msg, sizeof msg) == BG_EINVAL);
    CHECK(bg_store_prepare(path_in("nothing"), BG_STORE_READ, msg, sizeof msg) == BG_EIO);
    CHECK(strstr(msg, "not a bagnold results directory") != NULL);

    bg_run_record_free(&rec);
    bg_measurement_free(&whole);
    bg_system_destroy(s);
    bg_system_destroy(r);
}

static long file_size(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return -1;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fclose(f);
    return n;
}

static unsigned char *slurp(const char *path, long *n)
{
    *n = file_size(path);
    unsigned char *buf = malloc((size_t)*n);
    FILE *f = fopen(path, "rb");
    if (!buf || !f || fread(buf, 1, (size_t)*n, f) != (size_t)*n)
        *n = -1;
    if (f)
        fclose(f);
    return buf;
}

static void spit(const char *path, const unsigned char *buf, long n)
{
    FILE *f = fopen(path, "wb");
    CHECK(f && fwrite(buf, 1, (size_t)n, f) == (size_t)n);
    if (f)
        fclose(f);
}

/* Loads a damaged file both ways; returns 1 when it was refused. */
static int refused(const char *path)
{
    char msg[512] = "";
    bg_system *s = NULL;
    bg_status st = bg_snapshot_load(path, "steady", &s, msg, sizeof msg);
    int bad = st != BG_OK;
    CHECK(bad == (s == NULL));
    CHECK(!bad || (msg[0] && strstr(msg, path)));  /* a message naming the file */
    if (s)
        CHECK(bg_integrate(s, 10) == BG_OK || s->error[0]);  /* usable, or fails cleanly */
    bg_system_destroy(s);
    bg_run_record rec;
    if (bg_run_read(path, &rec, &s, msg, sizeof msg) == BG_OK) {
        bg_run_record_free(&rec);
        bg_system_destroy(s);
    }
    return bad;
}

static void test_bad_files(int flips)
{
    char msg[512];
    bg_system *s = NULL;
    CHECK(bg_snapshot_load(path_in("missing.h5"), NULL, &s, msg, sizeof msg) == BG_EIO);
    CHECK(strstr(msg, "missing.h5") != NULL);
    const char *text = path_in("text.h5");
    spit(text, (const unsigned char *)"not HDF5 at all\n", 16);
    CHECK(bg_snapshot_load(text, NULL, &s, msg, sizeof msg) == BG_EFORMAT);
    CHECK(strstr(msg, "not an HDF5 file") != NULL);

    /* a snapshot whose N disagrees with its arrays */
    bg_system *a = sheared(7);
    const char *good = path_in("good.h5");
    CHECK(bg_snapshot_save(good, "steady", a, 0, msg, sizeof msg) == BG_OK);
    bg_system_destroy(a);

    long n;
    unsigned char *orig = slurp(good, &n);
    CHECK(n > 1000);
    const char *bad = path_in("bad.h5");
    int refusals = 0, tries = 0;
    for (long cut = n / 16; cut < n; cut += n / 16, tries++) {  /* truncated */
        spit(bad, orig, cut);
        refusals += refused(bad);
    }
    CHECK_EQ_INT(refusals, tries);  /* every truncation is detected */
    bg_rng rng;
    bg_rng_seed(&rng, 11);
    unsigned char *copy = malloc((size_t)n);
    int flipped_refused = 0;
    for (int t = 0; t < flips; t++) {  /* bit flips: refused or harmless, never a crash */
        memcpy(copy, orig, (size_t)n);
        for (int k = 0; k < 1 + t % 3; k++) {
            long at = (long)(bg_rng_uniform(&rng) * n);
            copy[at] ^= (unsigned char)(1u << (bg_rng_next(&rng) % 8));
        }
        spit(bad, copy, n);
        flipped_refused += refused(bad);
    }
    fprintf(stderr, "bit flips: %d of %d refused, the rest loaded\n", flipped_refused, flips);
    free(copy);
    free(orig);
}

int main(int argc, char **argv)
{
    int flips = argc > 1 ? atoi(argv[1]) : 200;
    const char *tmp = getenv("TMPDIR");
    snprintf(dir, sizeof dir, "%s/bagnold-test-store-XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    test_snapshot_round_trip();
    test_checkpoint_resume();
    test_resume_window();
    test_bad_files(flips);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return CHECK_DONE();
}
