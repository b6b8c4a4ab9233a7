/* h5.h — the HDF5 calls the store is made of (internal to the store's files;
 * the only header that includes hdf5.h).
 *
 * Every call takes an h5_ctx that remembers the first failure, with a
 * message naming the file and the object; after a failure the writers do
 * nothing and the readers return zeros, so a sequence of calls is checked
 * once at its end and no handle is ever used after an error. */
#ifndef BG_STORE_H5_H
#define BG_STORE_H5_H

#include <hdf5.h>
#include <stddef.h>
#include <stdint.h>
#include <bagnold/status.h>

typedef struct h5_ctx {
    const char *path;   /* the file, for messages */
    char *msg;
    size_t len;
    bg_status status;   /* BG_OK until the first failure */
} h5_ctx;

#ifdef __GNUC__
#define BG_PRINTF_LIKE __attribute__((format(printf, 3, 4)))
#else
#define BG_PRINTF_LIKE
#endif

/* Records a failure (the first one wins); returns -1. */
int h5_fail(h5_ctx *c, bg_status st, const char *fmt, ...) BG_PRINTF_LIKE;

/* Turns off HDF5's own printing of errors: the core never prints. */
void h5_quiet(void);

/* Files. h5_create writes a new file at a temporary name beside path;
 * h5_commit closes it, flushes it to the disk and renames it over path,
 * so that path holds either its old content or the whole new one. */
hid_t h5_open(h5_ctx *c, const char *path);
hid_t h5_create(h5_ctx *c, const char *path, char *tmp, size_t tmplen);
void h5_commit(h5_ctx *c, hid_t file, const char *tmp, const char *path);
void h5_close_file(hid_t file);
/* h5_open to write (checked as h5_open checks). */
hid_t h5_open_rw(h5_ctx *c, const char *path);
/* A file written in place, for a trajectory streamed to the disk: each
 * h5_flush leaves it whole, readable if the writer dies after. */
hid_t h5_create_streamed(h5_ctx *c, const char *path);
void h5_flush(h5_ctx *c, hid_t file);
/* An extendible dataset cut to its first `rows` rows (if it has more). */
void h5_truncate(h5_ctx *c, hid_t loc, const char *name, hsize_t rows);

/* Groups: create (with parents), open, exists. */
hid_t h5_group_create(h5_ctx *c, hid_t loc, const char *name);
hid_t h5_group_open(h5_ctx *c, hid_t loc, const char *name);
int h5_exists(hid_t loc, const char *name);
void h5_group_close(hid_t g);

/* Attributes. */
void h5_attr_double(h5_ctx *c, hid_t loc, const char *name, double v);
void h5_attr_int(h5_ctx *c, hid_t loc, const char *name, int64_t v);
void h5_attr_uint64s(h5_ctx *c, hid_t loc, const char *name, const uint64_t *v, size_t n);
void h5_attr_ints(h5_ctx *c, hid_t loc, const char *name, const int *v, size_t n);
void h5_attr_string(h5_ctx *c, hid_t loc, const char *name, const char *v);
void h5_attr_strings(h5_ctx *c, hid_t loc, const char *name, const char *const *v, size_t n);
/* Strings are written as variable-length UTF-8 (h5py's str), and read in
 * any form. Attributes of the object (dataset or group) name of loc: its
 * H5MD "unit", or a number. */
void h5_unit(h5_ctx *c, hid_t loc, const char *name, const char *unit);
void h5_attr_on(h5_ctx *c, hid_t loc, const char *name, const char *key, double v);
double h5_read_attr_on(h5_ctx *c, hid_t loc, const char *name, const char *key);
int h5_exists_attr(hid_t loc, const char *name);
/* A second name group/name for the object at target (H5MD's shared step
 * and time); the group must exist. */
void h5_link(h5_ctx *c, hid_t loc, const char *target, const char *group, const char *name);
double h5_read_attr_double(h5_ctx *c, hid_t loc, const char *name);
int64_t h5_read_attr_int(h5_ctx *c, hid_t loc, const char *name);
void h5_read_attr_uint64s(h5_ctx *c, hid_t loc, const char *name, uint64_t *v, size_t n);
/* Any length, fixed or variable: a string to free, or NULL after a failure. */
char *h5_read_attr_string_dup(h5_ctx *c, hid_t loc, const char *name);
/* Whether the k-th string of a variable-length string array attribute
 * (H5MD's box/boundary) equals text; 0, not a failure, where it has no
 * such element. */
int h5_attr_string_is(hid_t loc, const char *name, size_t k, const char *text);

/* Datasets of rank <= 3, chunked and checksummed (Fletcher-32), or of
 * rank 0 (one number, stored compact in its header); with
 * extendible set the first dimension is unlimited (time series, H5MD's
 * time-dependent elements). type is a native type (H5T_NATIVE_DOUBLE...). */
void h5_write(h5_ctx *c, hid_t loc, const char *name, hid_t type, int rank,
              const hsize_t *dims, int extendible, const void *data);
/* Appends one row (one element of the first dimension) to an extendible
 * dataset. */
void h5_append(h5_ctx *c, hid_t loc, const char *name, hid_t type, const void *row);
/* Reads a dataset whose shape must equal dims exactly. */
void h5_read(h5_ctx *c, hid_t loc, const char *name, hid_t type, int rank,
             const hsize_t *dims, void *data);
/* The length of a one-dimensional dataset (0 after a failure). */
hsize_t h5_length(h5_ctx *c, hid_t loc, const char *name);

/* The names under group loc/parent, in HDF5's (alphabetical) order, added
 * to l (free l.names with bg_names_free); none where there is no parent. */
typedef struct h5_names {
    char **names;
    size_t n, cap;
} h5_names;
void h5_list(h5_ctx *c, hid_t loc, const char *parent, h5_names *l);
/* Whether name is usable as an HDF5 link and a file name (no '/', not "."
 * or "..", 1 to 200 characters); c failed, naming it, if not. */
int h5_valid_name(h5_ctx *c, const char *name);
/* Copies every object under group `parent` of src into dst, except `skip`
 * (NULL: none). */
void h5_copy_groups(h5_ctx *c, hid_t src, hid_t dst, const char *parent, const char *skip);

/* Shared by the store's files (state.c): a system's snapshot (H5MD
 * and exact state, layout in store.h) written into or read from an open
 * file. The reader returns NULL after a failure. */
struct bg_system;
void h5_write_h5md_header(h5_ctx *c, hid_t file);  /* /h5md, once per file */
/* The H5MD view's per-disk arrays, by original index: diameter, mass
 * (proportional to area) and species (0 small, 1 big). */
void h5_per_disk(const struct bg_system *s, double *d, double *m, int32_t *species);
/* A particle group's fixed parts at p: its box (dimension, boundary,
 * edges) and the per-disk diameter, mass and species, computed into the
 * scratch d, m, species (N each). */
void h5_write_particles_fixed(h5_ctx *c, hid_t p, const struct bg_system *s, double *d,
                              double *m, int32_t *species);
void h5_write_snapshot(h5_ctx *c, hid_t file, const char *name, const struct bg_system *s);
struct bg_system *h5_read_snapshot(h5_ctx *c, hid_t file, const char *name);

#endif
