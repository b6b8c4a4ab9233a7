/* dir.c — the results directory (store.h): file names, listing,
 * creation and the modes that keep finished runs from being overwritten. */
#define _POSIX_C_SOURCE 200809L
#include <bagnold/store.h>
#include "atomic_file.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SUFFIX ".h5"

static bg_status fail(char *msg, size_t len, bg_status st, const char *dir, const char *what)
{
    if (msg && len)
        snprintf(msg, len, "%s: %s", dir, what);
    return st;
}

/* dir/entry into buf; -1 (errno ENAMETOOLONG) if it does not fit. */
static int join(char *buf, size_t len, const char *dir, const char *entry)
{
    int n = snprintf(buf, len, "%s/%s", dir, entry);
    if (n < 0 || (size_t)n >= len)
        return errno = ENAMETOOLONG, -1;
    return 0;
}

/* A run name is a plain file name: letters, digits and . _ - + = , */
static int plain_name(const char *name)
{
    if (!name || !*name || name[0] == '.' || strlen(name) > 200 || strstr(name, BG_TEMPORARY))
        return 0;  /* ".tmp-" marks a write under way */
    for (const char *p = name; *p; p++)
        if (!(('a' <= *p && *p <= 'z') || ('A' <= *p && *p <= 'Z') || ('0' <= *p && *p <= '9')
              || strchr("._-+=,", *p)))
            return 0;
    return 1;
}

bg_status bg_store_path(const char *dir, const char *kind, const char *name, char *path,
                        size_t pathlen, char *msg, size_t len)
{
    if (!plain_name(name)) {
        if (msg && len)
            snprintf(msg, len, "run name '%s': use letters, digits and . _ - + = , only "
                     "(at most 200, not starting with '.', without '.tmp-')",
                     name ? name : "(null)");
        return BG_EINVAL;
    }
    int n = snprintf(path, pathlen, "%s/%s/%s" SUFFIX, dir, kind, name);
    if (n < 0 || (size_t)n >= pathlen)
        return fail(msg, len, BG_EINVAL, dir, "the path is too long");
    return BG_OK;
}

static int is_regular(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

int bg_store_has(const char *dir, const char *kind, const char *name)
{
    char path[4096];
    return bg_store_path(dir, kind, name, path, sizeof path, NULL, 0) == BG_OK
           && is_regular(path);
}

static int is_dir(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* mkdir: the directory, in a parent that must exist (a mistyped parent
 * is an error naming it, never a tree made silently). */
static bg_status make_dir(const char *path, char *msg, size_t len)
{
    if (mkdir(path, 0777) == 0 || (errno == EEXIST && is_dir(path)))
        return BG_OK;
    if (msg && len) {
        const char *slash = strrchr(path, '/');
        int n = slash ? (int)(slash - path) : 0;
        if (errno == EEXIST)
            snprintf(msg, len, "%s is there, but is not a directory (a file, a FIFO or a "
                     "link to one): remove it", path);
        else if (errno == ENOENT && n > 0)
            snprintf(msg, len, "%s: cannot create the directory: its parent %.*s does not "
                     "exist (make it first)", path, n, path);
        else
            snprintf(msg, len, "%s: cannot create the directory (%s)", path, strerror(errno));
    }
    return BG_EIO;
}

/* Calls f on every regular entry of dir/kind ending in SUFFIX (or, with
 * any set, every entry but . and ..). */
typedef int (*entry_fn)(void *ctx, const char *dirpath, const char *entry);

static bg_status each_entry(const char *dir, const char *kind, int any, entry_fn f, void *ctx,
                            char *msg, size_t len)
{
    char sub[4096];
    if (join(sub, sizeof sub, dir, kind) != 0)
        return fail(msg, len, BG_EINVAL, dir, "the path is too long");
    DIR *d = opendir(sub);
    if (!d) {
        if (errno == ENOENT)
            return BG_OK;
        if (msg && len)
            snprintf(msg, len, "%s: cannot list it (%s)", sub, strerror(errno));
        return BG_EIO;
    }
    bg_status st = BG_OK;
    for (struct dirent *e; st == BG_OK && (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        int tagged = n > strlen(SUFFIX) && !strcmp(e->d_name + n - strlen(SUFFIX), SUFFIX)
                     && !strstr(e->d_name, BG_TEMPORARY);  /* a write under way is no run */
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || (!any && !tagged))
            continue;
        if (f(ctx, sub, e->d_name) != 0) {
            if (msg && len)
                snprintf(msg, len, "%s/%s: %s", sub, e->d_name, strerror(errno));
            st = errno == ENOMEM ? BG_ENOMEM : BG_EIO;
        }
    }
    closedir(d);
    return st;
}

static int count_entry(void *ctx, const char *dirpath, const char *entry)
{
    (void)dirpath;
    (void)entry;
    (*(size_t *)ctx)++;
    return 0;
}

static int remove_entry(void *ctx, const char *dirpath, const char *entry)
{
    (void)ctx;
    char path[4096];
    return join(path, sizeof path, dirpath, entry) == 0 ? unlink(path) : -1;
}

/* Leftovers of writes that a crash cut short (atomic_file.h). */
static int remove_temporary(void *ctx, const char *dirpath, const char *entry)
{
    (void)ctx;
    char path[4096];
    if (!strstr(entry, SUFFIX BG_TEMPORARY))
        return 0;
    if (join(path, sizeof path, dirpath, entry) != 0)
        return -1;
    if (!bg_atomic_writer_gone(path))
        return 0;
    return unlink(path) == 0 || errno == ENOENT ? 0 : -1;
}

/* A checkpoint whose run is finished: a crash between writing the run and
 * removing its checkpoint left it, and resuming must not see it. */
static int remove_served_checkpoint(void *ctx, const char *dirpath, const char *entry)
{
    const char *dir = ctx;
    char path[4096], name[256];
    size_t n = strlen(entry) - strlen(SUFFIX);
    if (n >= sizeof name)
        return 0;
    memcpy(name, entry, n);
    name[n] = '\0';
    if (!bg_store_has(dir, "runs", name) || join(path, sizeof path, dirpath, entry) != 0)
        return 0;
    return unlink(path) == 0 || errno == ENOENT ? 0 : -1;
}

/* The folders of a results directory (store.h). */
static const char *const kinds[] = {"runs", "checkpoints", "states", "trajectories"};
#define NKINDS (sizeof kinds / sizeof kinds[0])

static bg_status remove_leftovers(const char *dir, char *msg, size_t len)
{
    bg_status st = BG_OK;
    for (size_t k = 0; k < NKINDS && st == BG_OK; k++)
        st = each_entry(dir, kinds[k], 1, remove_temporary, NULL, msg, len);
    if (st == BG_OK)
        st = each_entry(dir, "checkpoints", 0, remove_served_checkpoint, (void *)dir, msg, len);
    return st;
}

bg_status bg_store_prepare(const char *dir, bg_store_mode mode, char *msg, size_t len)
{
    char sub[4096];
    if (join(sub, sizeof sub, dir, "runs") != 0)
        return fail(msg, len, BG_EINVAL, dir, "the path is too long");
    if (mode == BG_STORE_READ) {
        if (!is_dir(sub))
            return fail(msg, len, BG_EIO, dir, "not a bagnold results directory (no runs/ in it)");
        return BG_OK;
    }
    size_t runs = 0;
    bg_status st = each_entry(dir, "runs", 0, count_entry, &runs, msg, len);
    if (st != BG_OK)
        return st;
    if (mode == BG_STORE_NEW && runs > 0) {
        if (msg && len)
            snprintf(msg, len, "%s already holds %zu finished run%s: resume them (bagnold run "
                     "--resume, or mode \"append\"), write elsewhere, or recompute runs over "
                     "those of the same names (overwrite = true in a sweep, mode \"update\")",
                     dir, runs, runs == 1 ? "" : "s");
        return BG_EINVAL;
    }
    for (size_t k = 0; mode == BG_STORE_REPLACE && k < NKINDS; k++)
        if ((st = each_entry(dir, kinds[k], 0, remove_entry, NULL, msg, len)) != BG_OK)
            return st;
    if ((st = make_dir(dir, msg, len)) != BG_OK)
        return st;
    for (size_t k = 0; k < NKINDS; k++) {
        if (join(sub, sizeof sub, dir, kinds[k]) != 0)
            return fail(msg, len, BG_EINVAL, dir, "the path is too long");
        if ((st = make_dir(sub, msg, len)) != BG_OK)
            return st;
        struct stat link;
        if (lstat(sub, &link) == 0 && S_ISLNK(link.st_mode)) {  /* writes would land elsewhere */
            if (msg && len)
                snprintf(msg, len, "%s: is a symbolic link; the folders of a results directory "
                         "must be its own", sub);
            return BG_EINVAL;
        }
        if (access(sub, W_OK) != 0) {  /* a read-only disk: said now, not after the work */
            if (msg && len)
                snprintf(msg, len, "%s: cannot write there (%s)", sub, strerror(errno));
            return BG_EIO;
        }
    }
    if (mode == BG_STORE_APPEND || mode == BG_STORE_UPDATE)
        st = remove_leftovers(dir, msg, len);
    return st;
}

typedef struct name_acc {
    char **names;
    size_t n, cap;
} name_acc;

static int add_entry(void *ctx, const char *dirpath, const char *entry)
{
    (void)dirpath;
    name_acc *a = ctx;
    if (a->n == a->cap) {
        size_t cap = 2 * a->cap + 16;
        char **p = realloc(a->names, cap * sizeof *p);
        if (!p)
            return errno = ENOMEM, -1;
        a->names = p;
        a->cap = cap;
    }
    size_t n = strlen(entry) - strlen(SUFFIX);
    char *name = malloc(n + 1);
    if (!name)
        return errno = ENOMEM, -1;
    memcpy(name, entry, n);
    name[n] = '\0';
    a->names[a->n++] = name;
    return 0;
}

static int by_name(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

bg_status bg_store_runs(const char *dir, char ***names, size_t *n, char *msg, size_t len)
{
    name_acc a = {0};
    bg_status st = bg_store_prepare(dir, BG_STORE_READ, msg, len);
    if (st == BG_OK)
        st = each_entry(dir, "runs", 0, add_entry, &a, msg, len);
    if (st != BG_OK) {
        bg_names_free(a.names, a.n);
        a.names = NULL;
        a.n = 0;
    } else if (a.n > 1) {
        qsort(a.names, a.n, sizeof *a.names, by_name);
    }
    *names = a.names;
    *n = a.n;
    return st;
}

/* Writes run NAME's file of a kind. */
static bg_status write_run(const char *dir, const char *kind, const char *name,
                           const bg_attr *attrs, size_t nattrs, const bg_measurement *m,
                           const bg_system *s, int parts, char *msg, size_t len)
{
    char path[4096];
    bg_status st = bg_store_path(dir, kind, name, path, sizeof path, msg, len);
    return st == BG_OK ? bg_run_write(path, name, attrs, nattrs, m, s, parts, msg, len) : st;
}

bg_status bg_store_may_finish(const char *dir, const char *name, int flags, char *msg,
                              size_t len)
{
    char path[4096];
    bg_status st = bg_store_path(dir, "runs", name, path, sizeof path, msg, len);
    if (st == BG_OK && !(flags & BG_FINISH_REPLACE) && bg_store_has(dir, "runs", name)) {
        if (msg && len)
            snprintf(msg, len, "run %s is finished in %s already, and a store opened \"new\" "
                     "or \"append\" never replaces a finished run: choose another name, or "
                     "open it \"update\" to replace runs by name (overwrite = true in a "
                     "sweep)", name, dir);
        return BG_EEXIST;
    }
    return st;
}

/* Removes run NAME's file of a kind, if there is one. */
static bg_status remove_run_file(const char *dir, const char *kind, const char *name, char *msg,
                                 size_t len)
{
    char path[4096];
    bg_status st = bg_store_path(dir, kind, name, path, sizeof path, msg, len);
    if (st == BG_OK && unlink(path) != 0 && errno != ENOENT) {
        if (msg && len)
            snprintf(msg, len, "%s: cannot remove it (%s)", path, strerror(errno));
        return BG_EIO;
    }
    return st;
}

bg_status bg_store_finish(const char *dir, const char *name, int flags, const bg_attr *attrs,
                          size_t nattrs, const bg_measurement *m, const bg_system *s,
                          char *msg, size_t len)
{
    bg_status st = bg_store_may_finish(dir, name, flags, msg, len);
    /* a state in states/ is the compact run's; any other finish drops an
     * old one, which would otherwise seed the next rung instead of this run */
    if (st == BG_OK)
        st = remove_run_file(dir, "states", name, msg, len);
    if (st == BG_OK && (flags & BG_FINISH_COMPACT)) {  /* first: it can seed the next rung */
        char state[4096];
        st = bg_store_path(dir, "states", name, state, sizeof state, msg, len);
        if (st == BG_OK)
            st = bg_snapshot_save(state, name, s, 0, msg, len);
    }
    if (st == BG_OK)
        st = write_run(dir, "runs", name, attrs, nattrs, m, s,
                       flags & BG_FINISH_COMPACT ? 0 : BG_RUN_WHOLE, msg, len);
    if (st == BG_OK)  /* finished: the checkpoint has served */
        (void)remove_run_file(dir, "checkpoints", name, NULL, 0);
    if (st == BG_OK)   /* and tidy: writers killed since the start are gone by now */
        (void)each_entry(dir, "checkpoints", 1, remove_temporary, NULL, NULL, 0);
    return st;
}

bg_status bg_store_write_file(const char *dir, const char *file, const void *data, size_t n,
                              char *msg, size_t len)
{
    char path[4096];
    if (!plain_name(file) || join(path, sizeof path, dir, file) != 0)
        return fail(msg, len, BG_EINVAL, dir, "not a plain file name, or the path is too long");
    if (bg_atomic_write(path, data, n) != 0) {
        if (msg && len)
            snprintf(msg, len, "%s: cannot write it (%s)", path, bg_atomic_why(errno));
        return BG_EIO;
    }
    return BG_OK;
}

bg_status bg_store_checkpoint(const char *dir, const char *name, const bg_attr *attrs,
                              size_t nattrs, const bg_measurement *m, const bg_system *s,
                              char *msg, size_t len)
{
    return write_run(dir, "checkpoints", name, attrs, nattrs, m, s, BG_RUN_WHOLE, msg, len);
}
