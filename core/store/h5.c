/* h5.c — checked HDF5 primitives for the store (h5.h).
 *
 * Files are written in the newest format HDF5 1.10 knows, whose metadata
 * carry checksums, and datasets carry Fletcher-32 checksums, so a damaged
 * file reads as an error instead of as wrong numbers. A new file appears
 * only once complete: built in memory, written under a temporary name,
 * fsync'ed, renamed. */
#define _POSIX_C_SOURCE 200809L
#include "h5.h"
#include "atomic_file.h"
#include <bagnold/store.h>  /* bg_names_free */

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define CHUNK_BYTES (1 << 16)

int h5_fail(h5_ctx *c, bg_status st, const char *fmt, ...)
{
    if (c->status != BG_OK)
        return -1;
    c->status = st;
    if (c->msg && c->len) {
        int n = snprintf(c->msg, c->len, "%s: ", c->path ? c->path : "HDF5");
        if (n < 0 || (size_t)n >= c->len)
            n = 0;
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(c->msg + n, c->len - (size_t)n, fmt, ap);
        va_end(ap);
    }
    return -1;
}

void h5_quiet(void)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

static int ok(const h5_ctx *c)
{
    return c->status == BG_OK;
}

/* Reads n elements of type t (the file's own) into a scratch buffer and
 * drops them: what checks a dataset's or attribute's checksum and format. */
static int read_through(hid_t obj, int dataset, hid_t t, hid_t space)
{
    hssize_t n = H5Sget_simple_extent_npoints(space);
    size_t size = H5Tget_size(t);
    if (n < 0 || size == 0 || (n > 0 && size > ((size_t)1 << 31) / (size_t)n))
        return -1;  /* not a size a bagnold file holds */
    void *buf = malloc(n > 0 ? (size_t)n * size : 1);
    if (!buf)
        return -1;
    herr_t r = n == 0 ? 0
               : dataset ? H5Dread(obj, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) : H5Aread(obj, t, buf);
    if (r >= 0 && n > 0 && H5Tdetect_class(t, H5T_VLEN) + H5Tis_variable_str(t) > 0)
        H5Dvlen_reclaim(t, space, H5P_DEFAULT, buf);
    free(buf);
    return r < 0 ? -1 : 0;
}

static herr_t verify_attribute(hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
    (void)info;
    (void)data;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t t = a >= 0 ? H5Aget_type(a) : -1, sp = a >= 0 ? H5Aget_space(a) : -1;
    int r = t >= 0 && sp >= 0 ? read_through(a, 0, t, sp) : -1;
    if (sp >= 0) H5Sclose(sp);
    if (t >= 0) H5Tclose(t);
    if (a >= 0) H5Aclose(a);
    return r;
}

/* Whether a dataset keeps its data in this file, and no more of it than
 * the file can hold: raw data in other files (external storage, virtual
 * datasets) may be a FIFO that blocks the reader for ever, and a dataset
 * declared far larger than what is stored (unallocated, or compressed
 * beyond what any data of ours compresses to) only makes a reader
 * allocate. bagnold writes neither. */
#define MAX_EXPANSION 256  /* logical bytes per byte stored, at most */
static int data_here(hid_t d)
{
    hid_t dcpl = H5Dget_create_plist(d), t = H5Dget_type(d), sp = H5Dget_space(d);
    int here = dcpl >= 0 && t >= 0 && sp >= 0 && H5Pget_layout(dcpl) != H5D_VIRTUAL
               && H5Pget_external_count(dcpl) == 0;
    if (here && H5Pget_layout(dcpl) != H5D_COMPACT) {
        const hssize_t n = H5Sget_simple_extent_npoints(sp);
        const double logical = (double)(n > 0 ? n : 0) * (double)H5Tget_size(t);
        const double stored = (double)H5Dget_storage_size(d);
        here = logical <= MAX_EXPANSION * stored + 4096;
    }
    if (sp >= 0) H5Sclose(sp);
    if (t >= 0) H5Tclose(t);
    if (dcpl >= 0) H5Pclose(dcpl);
    return here;
}

/* One link of the file: hard and soft ones stay in it; an external (or
 * user-defined) link would have HDF5 open another file, whatever it is. */
#if H5_VERSION_GE(1, 12, 0)
typedef H5L_info2_t link_info;
#define visit_links H5Lvisit2
#else
typedef H5L_info_t link_info;
#define visit_links H5Lvisit
#endif
/* How deep a file's groups may nest, and how many links it may hold: a
 * bagnold file nests 5 deep and holds some hundred; HDF5 opens each object
 * by its whole path, so 3000 nested groups took 220 s to check. */
#define MAX_DEPTH 32
#define MAX_LINKS 100000

typedef struct link_check {
    char bad[256];
    const char *why;
    long links;
} link_check;

static herr_t verify_link(hid_t g, const char *name, const link_info *info, void *data)
{
    (void)g;
    link_check *c = data;
    int depth = 1;
    for (const char *p = name; *p; p++)
        depth += *p == '/';
    c->why = depth > MAX_DEPTH ? "groups nested deeper than bagnold writes"
             : ++c->links > MAX_LINKS ? "more objects than bagnold writes"
             : info->type == H5L_TYPE_HARD || info->type == H5L_TYPE_SOFT ? NULL
             : "links to another file, which bagnold does not follow";
    if (!c->why)
        return 0;
    snprintf(c->bad, sizeof c->bad, "%s", name);
    return -1;
}

/* One object of the file: its attributes, and a dataset's every element. */
static herr_t verify_object(hid_t file, const char *name, const H5O_info_t *info, void *data)
{
    char *bad = data;  /* HDF5 lends the name for this call only: copied */
    hid_t o = H5Oopen(file, name, H5P_DEFAULT);
    int r = o >= 0 && H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_NATIVE, NULL, verify_attribute,
                                  NULL) >= 0 ? 0 : -1;
    if (r == 0 && info->type == H5O_TYPE_DATASET && !data_here(o)) {
        snprintf(bad, 256, "%s", name);
        H5Oclose(o);
        return 1;  /* stops the visit: not damage, a dataset we do not read */
    }
    if (r == 0 && info->type == H5O_TYPE_DATASET) {
        hid_t t = H5Dget_type(o), sp = H5Dget_space(o);
        r = t >= 0 && sp >= 0 ? read_through(o, 1, t, sp) : -1;
        if (sp >= 0) H5Sclose(sp);
        if (t >= 0) H5Tclose(t);
    }
    if (o >= 0)
        H5Oclose(o);
    if (r != 0)
        snprintf(bad, 256, "%s", name);
    return r;
}

/* Reads every object and attribute of the file through once, so that a
 * damaged byte anywhere is found as another reader (h5dump) would find it,
 * not only in the parts bagnold uses. */
static void verify_file(h5_ctx *c, hid_t f)
{
    char bad[256] = "", where[300] = "";
    link_check links = {"", NULL, 0};
    if (visit_links(f, H5_INDEX_NAME, H5_ITER_NATIVE, verify_link, &links) != 0) {
        if (links.why)
            h5_fail(c, BG_EFORMAT, "%s (at /%.120s%s)", links.why, links.bad,
                    strlen(links.bad) > 120 ? "..." : "");
        else
            h5_fail(c, BG_EFORMAT, "damaged: HDF5 cannot list its links");
        return;
    }
    herr_t visited = H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_NATIVE, verify_object, bad,
                               H5O_INFO_BASIC);
    if (visited > 0) {
        h5_fail(c, BG_EFORMAT, "dataset /%.250s keeps its data elsewhere (another file, a "
                "virtual dataset) or declares far more than the file stores: refused", bad);
        return;
    }
    if (visited < 0) {
        if (bad[0])
            snprintf(where, sizeof where, " (at /%.250s)", bad);
        h5_fail(c, BG_EFORMAT, "damaged: HDF5 cannot read all of it back%s", where);
    }
}

static uint64_t le64(const unsigned char *p)
{
    uint64_t v = 0;
    for (int k = 7; k >= 0; k--)
        v = v << 8 | p[k];
    return v;
}

/* Whether the global heap collections of a file image (HDF5's store of
 * variable-length strings, which no checksum covers) are whole: each
 * "GCOL" of version 1 whose objects tile it exactly, with distinct
 * indices. HDF5 1.10 crashes reading a string from a collection whose
 * sizes or indices were damaged; a damaged letter only changes a string. */
static int global_heaps_whole(const unsigned char *b, size_t n)
{
    unsigned char seen[65536 / 8];
    for (size_t at = 0; at + 16 <= n; at++) {
        if (memcmp(b + at, "GCOL", 4))
            continue;
        const uint64_t size = le64(b + at + 8);
        if (b[at + 4] != 1 || b[at + 5] || b[at + 6] || b[at + 7] || size < 4096
            || size > n - at)
            continue;  /* no heap's header: those bytes are data that happen to spell it */
        memset(seen, 0, sizeof seen);
        uint64_t off = 16;
        while (size - off >= 16) {  /* a tail under one header is free space without one */
            const unsigned idx = (unsigned)b[at + off] | (unsigned)b[at + off + 1] << 8;
            const uint64_t osz = le64(b + at + off + 8);
            if (idx == 0) {  /* the free space: the rest of the collection, header included */
                if (osz != size - off)
                    return 0;
                off = size;
                break;
            }
            if (seen[idx / 8] & (1u << idx % 8) || osz > size - off - 16)
                return 0;
            seen[idx / 8] |= (unsigned char)(1u << idx % 8);
            off += 16 + (osz + 7) / 8 * 8;
        }
        if (off > size)
            return 0;
        at += size - 1;
    }
    return 1;
}

/* The check above on the file at path (read whole: bagnold's files are
 * small; one beyond 1 GB, a long trajectory, is left to HDF5). */
static int heaps_checked(const char *path, off_t size)
{
    if (size > ((off_t)1 << 30))
        return 1;
    unsigned char *b = malloc(size ? (size_t)size : 1);
    FILE *f = b ? fopen(path, "rb") : NULL;
    int whole = f && fread(b, 1, (size_t)size, f) == (size_t)size
                && global_heaps_whole(b, (size_t)size);
    if (f)
        fclose(f);
    free(b);
    return whole;
}

/* Why a file is not opened or replaced in place: not a regular file, or
 * one with more names than its own. */
static void in_place_refused(h5_ctx *c, const struct stat *st)
{
    if (S_ISLNK(st->st_mode))
        h5_fail(c, BG_EINVAL, "it is a symbolic link, and bagnold writes through none; remove it");
    else if (!S_ISREG(st->st_mode))  /* a FIFO or device would block or mislead the reader */
        h5_fail(c, BG_EFORMAT, "not a regular file");
    else
        h5_fail(c, BG_EINVAL, "it has %lu names (hard links), and bagnold writes in place into "
                "no file that another name shares; remove it", (unsigned long)st->st_nlink);
}

static hid_t open_checked(h5_ctx *c, const char *path, unsigned flags);

hid_t h5_open(h5_ctx *c, const char *path)
{
    return open_checked(c, path, H5F_ACC_RDONLY);
}

hid_t h5_open_rw(h5_ctx *c, const char *path)
{
    return open_checked(c, path, H5F_ACC_RDWR);
}

/* A file on the disk at path itself, built as it is written: HDF5's own
 * file driver, and the oldest format (no file-consistency flags, which a
 * writer killed would leave set and readers then refuse); h5_flush makes
 * what was written so far readable, whatever happens to the writer. */
hid_t h5_create_streamed(h5_ctx *c, const char *path)
{
    if (!ok(c))
        return H5I_INVALID_HID;
    h5_quiet();
    /* an old file of that name is replaced, its directory entry removed:
     * truncating it in place would write through a link planted there, or
     * into a file that a hard link shares; and the exclusive creation
     * (O_EXCL, which follows no link) refuses one planted after */
    struct stat st;
    if (lstat(path, &st) == 0) {
        if (!S_ISREG(st.st_mode) || st.st_nlink != 1) {
            in_place_refused(c, &st);
            return H5I_INVALID_HID;
        }
        if (unlink(path) != 0) {
            h5_fail(c, BG_EIO, "cannot replace it (%s)", strerror(errno));
            return H5I_INVALID_HID;
        }
    }
    hid_t f = H5Fcreate(path, H5F_ACC_EXCL, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0)
        h5_fail(c, BG_EIO, "cannot create it (%s)", errno == EEXIST
                ? "something else was put there meanwhile" : strerror(errno));
    return f;
}

void h5_flush(h5_ctx *c, hid_t file)
{
    if (ok(c) && H5Fflush(file, H5F_SCOPE_LOCAL) < 0)
        h5_fail(c, BG_EIO, "cannot write it to the disk (%s)", strerror(errno));
}

void h5_truncate(h5_ctx *c, hid_t loc, const char *name, hsize_t rows)
{
    if (!ok(c))
        return;
    hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
    hid_t space = d >= 0 ? H5Dget_space(d) : -1;
    hsize_t dims[3];
    int rank = space >= 0 ? H5Sget_simple_extent_dims(space, dims, NULL) : -1;
    if (space >= 0)
        H5Sclose(space);
    if (rank >= 1 && rank <= 3 && dims[0] > rows)
        dims[0] = rows;
    if (rank < 1 || rank > 3 || H5Dset_extent(d, dims) < 0)
        h5_fail(c, BG_EIO, "cannot shorten dataset '%s'", name);
    if (d >= 0)
        H5Dclose(d);
}

static hid_t open_checked(h5_ctx *c, const char *path, unsigned flags)
{
    if (!ok(c))
        return H5I_INVALID_HID;
    h5_quiet();
    /* opened once and checked by its descriptor; HDF5 then reopens that
     * very file through /proc/self/fd, so that a rename between the check
     * and the open cannot put a FIFO (which would block) or another file
     * in its place. To write in place: never through a link, and never
     * into a file that another name shares. */
    const int rw = flags & H5F_ACC_RDWR;
    int fd = open(path, (rw ? O_RDWR | O_NOFOLLOW : O_RDONLY) | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    struct stat st;
    if (fd < 0 || fstat(fd, &st) != 0) {
        h5_fail(c, BG_EIO, "cannot %s it (%s)", rw ? "write" : "read", bg_atomic_why(errno));
        if (fd >= 0)
            close(fd);
        return H5I_INVALID_HID;
    }
    if (!S_ISREG(st.st_mode) || (rw && st.st_nlink != 1)) {
        in_place_refused(c, &st);
        close(fd);
        return H5I_INVALID_HID;
    }
    char via[64];
    snprintf(via, sizeof via, "/proc/self/fd/%d", fd);
    struct stat same;
    const char *name = stat(via, &same) == 0 && same.st_ino == st.st_ino
                       && same.st_dev == st.st_dev ? via : path;  /* no /proc: the path */
    hid_t f = H5I_INVALID_HID;
    if (H5Fis_hdf5(name) <= 0)
        h5_fail(c, BG_EFORMAT, "not an HDF5 file (or truncated)");
    else if (!heaps_checked(name, st.st_size))
        h5_fail(c, BG_EFORMAT, "damaged: its store of strings (global heap) is broken");
    else if ((f = H5Fopen(name, flags, H5P_DEFAULT)) < 0)
        h5_fail(c, BG_EFORMAT, "HDF5 cannot open it (damaged or truncated)");
    close(fd);
    if (f < 0)
        return H5I_INVALID_HID;
    verify_file(c, f);
    if (!ok(c)) {
        H5Fclose(f);
        return H5I_INVALID_HID;
    }
    return f;
}

hid_t h5_create(h5_ctx *c, const char *path, char *tmp, size_t tmplen)
{
    if (!ok(c))
        return H5I_INVALID_HID;
    h5_quiet();
    if (bg_atomic_temporary_name(path, tmp, tmplen) != 0) {
        h5_fail(c, BG_EINVAL, "the path is too long");
        return H5I_INVALID_HID;
    }
    /* built in memory (the core driver, no backing file) and written out
     * by h5_commit: a full disk or an I/O error then fails in our write(),
     * with its errno, and never leaves HDF5 holding a half-flushed file
     * that its own shutdown would try to flush again */
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl < 0 || H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST) < 0
        || H5Pset_fapl_core(fapl, 1 << 20, 0) < 0) {
        if (fapl >= 0)
            H5Pclose(fapl);
        h5_fail(c, BG_EIO, "HDF5 refused the file access settings");
        return H5I_INVALID_HID;
    }
    hid_t f = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (f < 0)
        h5_fail(c, BG_EIO, "cannot create %s in memory", tmp);
    return f;
}


/* Bob Jenkins' lookup3 hash (hashlittle, public domain), HDF5's checksum
 * of metadata. */
#define ROT(x, k) (((x) << (k)) | ((x) >> (32 - (k))))
static uint32_t lookup3(const unsigned char *k, size_t n)
{
    uint32_t a, b, c;
    a = b = c = 0xdeadbeefu + (uint32_t)n;
    for (; n > 12; n -= 12, k += 12) {
        a += k[0] | (uint32_t)k[1] << 8 | (uint32_t)k[2] << 16 | (uint32_t)k[3] << 24;
        b += k[4] | (uint32_t)k[5] << 8 | (uint32_t)k[6] << 16 | (uint32_t)k[7] << 24;
        c += k[8] | (uint32_t)k[9] << 8 | (uint32_t)k[10] << 16 | (uint32_t)k[11] << 24;
        a -= c; a ^= ROT(c, 4);  c += b;
        b -= a; b ^= ROT(a, 6);  a += c;
        c -= b; c ^= ROT(b, 8);  b += a;
        a -= c; a ^= ROT(c, 16); c += b;
        b -= a; b ^= ROT(a, 19); a += c;
        c -= b; c ^= ROT(b, 4);  b += a;
    }
    if (n == 0)
        return c;
    uint32_t w[3] = {0, 0, 0};
    for (size_t i = 0; i < n; i++)
        w[i / 4] |= (uint32_t)k[i] << (8 * (i % 4));
    a += w[0];
    b += w[1];
    c += w[2];
    c ^= b; c -= ROT(b, 14);
    a ^= c; a -= ROT(c, 11);
    b ^= a; b -= ROT(a, 25);
    c ^= b; c -= ROT(b, 16);
    a ^= c; a -= ROT(c, 4);
    b ^= a; b -= ROT(a, 14);
    c ^= b; c -= ROT(b, 24);
    return c;
}
#undef ROT

/* HDF5 1.10's H5Fget_file_image clears the write-access flag of a version
 * 2 or 3 superblock without updating the superblock's checksum, so the
 * image would not open: the checksum is set right where it is wrong. */
static void mend_superblock(unsigned char *image, size_t n)
{
    static const unsigned char signature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    if (n < 48 || memcmp(image, signature, 8) != 0 || image[8] < 2 || image[9] != 8
        || image[10] != 8)
        return;  /* not the layout we write: 8-byte offsets and lengths */
    uint32_t sum = lookup3(image, 44);
    for (int i = 0; i < 4; i++)
        image[44 + i] = (unsigned char)(sum >> (8 * i));
}

void h5_commit(h5_ctx *c, hid_t file, const char *tmp, const char *path)
{
    void *image = NULL;
    ssize_t n = -1;
    if (file >= 0 && ok(c) && H5Fflush(file, H5F_SCOPE_GLOBAL) >= 0
        && (n = H5Fget_file_image(file, NULL, 0)) > 0 && (image = malloc((size_t)n)))
        n = H5Fget_file_image(file, image, (size_t)n);
    if (file >= 0 && H5Fclose(file) < 0)
        h5_fail(c, BG_EIO, "HDF5 could not finish building %s", tmp);
    if (ok(c) && (!image || n <= 0))
        h5_fail(c, image ? BG_EIO : BG_ENOMEM, "HDF5 could not give the file's bytes");
    if (ok(c))
        mend_superblock(image, (size_t)n);
    if (ok(c) && bg_atomic_write(path, image, (size_t)n) != 0)
        h5_fail(c, BG_EIO, "cannot write it (%s)", bg_atomic_why(errno));
    free(image);
}

void h5_close_file(hid_t file)
{
    if (file >= 0)
        H5Fclose(file);
}

#define MAX_COMPACT_ATTRS 1000

hid_t h5_group_create(h5_ctx *c, hid_t loc, const char *name)
{
    if (!ok(c))
        return H5I_INVALID_HID;
    if (h5_exists(loc, name))
        return h5_group_open(c, loc, name);
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    if (lcpl >= 0)
        H5Pset_create_intermediate_group(lcpl, 1);
    /* attributes kept compact, in the group's header, however many: HDF5
     * 1.10 crashes copying (H5Ocopy) variable-length strings from dense
     * attribute storage, and a run's parameters are some 40 attributes */
    hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
    if (gcpl >= 0)
        H5Pset_attr_phase_change(gcpl, MAX_COMPACT_ATTRS, MAX_COMPACT_ATTRS);
    hid_t g = H5Gcreate2(loc, name, lcpl, gcpl, H5P_DEFAULT);
    if (gcpl >= 0)
        H5Pclose(gcpl);
    if (lcpl >= 0)
        H5Pclose(lcpl);
    if (g < 0)
        h5_fail(c, BG_EIO, "cannot create group '%s'", name);
    return g;
}

hid_t h5_group_open(h5_ctx *c, hid_t loc, const char *name)
{
    if (!ok(c))
        return H5I_INVALID_HID;
    hid_t g = h5_exists(loc, name) ? H5Gopen2(loc, name, H5P_DEFAULT) : H5I_INVALID_HID;
    if (g < 0)
        h5_fail(c, BG_EFORMAT, "no group '%s'", name);
    return g;
}

int h5_exists(hid_t loc, const char *name)
{
    /* each component in turn: H5Lexists fails on a missing parent */
    char part[512];
    const char *p = name;
    while (*p) {
        const char *slash = strchr(p, '/');
        size_t n = slash ? (size_t)(slash - name) : strlen(name);
        if (n >= sizeof part)
            return 0;
        memcpy(part, name, n);
        part[n] = '\0';
        if (H5Lexists(loc, part, H5P_DEFAULT) <= 0)
            return 0;
        if (!slash)
            break;
        p = slash + 1;
    }
    return H5Oexists_by_name(loc, name, H5P_DEFAULT) > 0;
}

void h5_group_close(hid_t g)
{
    if (g >= 0)
        H5Gclose(g);
}

/* Writes an attribute of the given type and shape (n = 0: scalar). */
static void attr(h5_ctx *c, hid_t loc, const char *name, hid_t type, size_t n, const void *v)
{
    if (!ok(c))
        return;
    hsize_t dim = n;
    hid_t space = n ? H5Screate_simple(1, &dim, NULL) : H5Screate(H5S_SCALAR);
    if (H5Aexists(loc, name) > 0)
        H5Adelete(loc, name);
    hid_t a = space >= 0 ? H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT) : -1;
    if (a < 0 || H5Awrite(a, type, v) < 0)
        h5_fail(c, BG_EIO, "cannot write attribute '%s'", name);
    if (a >= 0)
        H5Aclose(a);
    if (space >= 0)
        H5Sclose(space);
}

void h5_attr_double(h5_ctx *c, hid_t loc, const char *name, double v)
{
    attr(c, loc, name, H5T_NATIVE_DOUBLE, 0, &v);
}

void h5_attr_int(h5_ctx *c, hid_t loc, const char *name, int64_t v)
{
    attr(c, loc, name, H5T_NATIVE_INT64, 0, &v);
}

void h5_attr_uint64s(h5_ctx *c, hid_t loc, const char *name, const uint64_t *v, size_t n)
{
    attr(c, loc, name, H5T_NATIVE_UINT64, n, v);
}

void h5_attr_ints(h5_ctx *c, hid_t loc, const char *name, const int *v, size_t n)
{
    attr(c, loc, name, H5T_NATIVE_INT, n, v);
}

/* A fixed-length string type of n bytes (at least 1): how earlier
 * versions wrote strings, still read. */
static hid_t fixed_string_type(size_t n)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    if (t >= 0 && (H5Tset_size(t, n ? n : 1) < 0 || H5Tset_strpad(t, H5T_STR_NULLPAD) < 0)) {
        H5Tclose(t);
        return -1;
    }
    return t;
}

/* Variable-length UTF-8: what h5py reads as str (a fixed-length string
 * comes back as bytes). */
static hid_t utf8_string_type(void)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    if (t >= 0 && (H5Tset_size(t, H5T_VARIABLE) < 0 || H5Tset_cset(t, H5T_CSET_UTF8) < 0)) {
        H5Tclose(t);
        return -1;
    }
    return t;
}

void h5_attr_string(h5_ctx *c, hid_t loc, const char *name, const char *v)
{
    h5_attr_strings(c, loc, name, &v, 0);
}

void h5_attr_strings(h5_ctx *c, hid_t loc, const char *name, const char *const *v, size_t n)
{
    if (!ok(c))
        return;
    hid_t t = utf8_string_type();
    if (t < 0)
        h5_fail(c, BG_ENOMEM, "cannot write attribute '%s'", name);
    else
        attr(c, loc, name, t, n, v);  /* a vlen string's element is its char pointer */
    if (t >= 0)
        H5Tclose(t);
}

/* Object name of loc, opened for its attributes (-1 after a failure). */
static hid_t open_object(h5_ctx *c, hid_t loc, const char *name)
{
    if (!ok(c))
        return -1;
    hid_t o = h5_exists(loc, name) ? H5Oopen(loc, name, H5P_DEFAULT) : -1;
    if (o < 0)
        h5_fail(c, BG_EFORMAT, "object '%s' is missing", name);
    return o;
}

void h5_unit(h5_ctx *c, hid_t loc, const char *name, const char *unit)
{
    hid_t o = open_object(c, loc, name);
    h5_attr_string(c, o, "unit", unit);
    if (o >= 0)
        H5Oclose(o);
}

void h5_attr_on(h5_ctx *c, hid_t loc, const char *name, const char *key, double v)
{
    hid_t o = open_object(c, loc, name);
    h5_attr_double(c, o, key, v);
    if (o >= 0)
        H5Oclose(o);
}

double h5_read_attr_on(h5_ctx *c, hid_t loc, const char *name, const char *key)
{
    hid_t o = open_object(c, loc, name);
    double v = h5_read_attr_double(c, o, key);
    if (o >= 0)
        H5Oclose(o);
    return v;
}

int h5_exists_attr(hid_t loc, const char *name)
{
    return H5Aexists(loc, name) > 0;
}

void h5_link(h5_ctx *c, hid_t loc, const char *target, const char *group, const char *name)
{
    if (!ok(c))
        return;
    char path[300];
    snprintf(path, sizeof path, "%s/%s", group, name);
    if (H5Lcreate_hard(loc, target, loc, path, H5P_DEFAULT, H5P_DEFAULT) < 0)
        h5_fail(c, BG_EIO, "cannot link '%s' to '%s'", path, target);
}

/* Opens attribute name of loc, checking that it holds n values (n = 0:
 * a scalar) of the class wanted. */
static hid_t open_attr(h5_ctx *c, hid_t loc, const char *name, H5T_class_t cls, size_t n)
{
    if (!ok(c))
        return -1;
    if (H5Aexists(loc, name) <= 0) {
        h5_fail(c, BG_EFORMAT, "attribute '%s' is missing", name);
        return -1;
    }
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t t = a >= 0 ? H5Aget_type(a) : -1;
    hid_t s = a >= 0 ? H5Aget_space(a) : -1;
    hssize_t count = s >= 0 ? H5Sget_simple_extent_npoints(s) : -1;
    int rank = s >= 0 ? H5Sget_simple_extent_ndims(s) : -1;
    int good = t >= 0 && count == (hssize_t)(n ? n : 1) && rank == (n ? 1 : 0)
               && (H5Tget_class(t) == cls
                   || (cls == H5T_FLOAT && H5Tget_class(t) == H5T_INTEGER));
    if (t >= 0)
        H5Tclose(t);
    if (s >= 0)
        H5Sclose(s);
    if (!good) {
        if (a >= 0)
            H5Aclose(a);
        h5_fail(c, BG_EFORMAT, "attribute '%s' has the wrong type or shape", name);
        return -1;
    }
    return a;
}

static void read_attr(h5_ctx *c, hid_t loc, const char *name, H5T_class_t cls, hid_t mem,
                      size_t n, void *v)
{
    hid_t a = open_attr(c, loc, name, cls, n);
    if (a < 0)
        return;
    if (H5Aread(a, mem, v) < 0)
        h5_fail(c, BG_EFORMAT, "cannot read attribute '%s'", name);
    H5Aclose(a);
}

double h5_read_attr_double(h5_ctx *c, hid_t loc, const char *name)
{
    double v = 0.0;
    read_attr(c, loc, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, 0, &v);
    return ok(c) ? v : 0.0;
}

int64_t h5_read_attr_int(h5_ctx *c, hid_t loc, const char *name)
{
    int64_t v = 0;
    read_attr(c, loc, name, H5T_INTEGER, H5T_NATIVE_INT64, 0, &v);
    return ok(c) ? v : 0;
}

void h5_read_attr_uint64s(h5_ctx *c, hid_t loc, const char *name, uint64_t *v, size_t n)
{
    read_attr(c, loc, name, H5T_INTEGER, H5T_NATIVE_UINT64, n, v);
}

int h5_attr_string_is(hid_t loc, const char *name, size_t k, const char *text)
{
    if (H5Aexists(loc, name) <= 0)
        return 0;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t space = a >= 0 ? H5Aget_space(a) : -1;
    const hssize_t n = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
    hid_t ft = a >= 0 ? H5Aget_type(a) : -1;
    int is = 0;
    if (n > 0 && (size_t)n > k && n < 64 && ft >= 0 && H5Tget_class(ft) == H5T_STRING
        && H5Tis_variable_str(ft) > 0) {
        char *v[64] = {0};
        hid_t t = H5Tcopy(H5T_C_S1);
        if (t >= 0 && H5Tset_size(t, H5T_VARIABLE) >= 0 && H5Aread(a, t, v) >= 0)
            is = v[k] && !strcmp(v[k], text);
        for (hssize_t i = 0; i < n; i++)
            if (v[i])
                H5free_memory(v[i]);
        if (t >= 0)
            H5Tclose(t);
    }
    if (ft >= 0)
        H5Tclose(ft);
    if (space >= 0)
        H5Sclose(space);
    if (a >= 0)
        H5Aclose(a);
    return is;
}

/* The longest text attribute read, fixed or variable length. */
#define MAX_STRING ((size_t)1 << 24)

char *h5_read_attr_string_dup(h5_ctx *c, hid_t loc, const char *name)
{
    hid_t a = open_attr(c, loc, name, H5T_STRING, 0);
    if (a < 0)
        return NULL;
    char *out = NULL;
    hid_t ft = H5Aget_type(a);
    size_t size = ft >= 0 ? H5Tget_size(ft) : 0;
    htri_t vlen = ft >= 0 ? H5Tis_variable_str(ft) : -1;
    if (ft >= 0)
        H5Tclose(ft);
    if (vlen > 0) {  /* a variable-length string: HDF5 allocates it */
        hid_t t = H5Tcopy(H5T_C_S1);
        char *v = NULL;
        const int read_ok = t >= 0 && H5Tset_size(t, H5T_VARIABLE) >= 0
                            && H5Aread(a, t, &v) >= 0 && v;
        /* HDF5 holds it whole once; a text beyond the fixed-length bound
         * (a 200 MB tag cost 1.4 GB in copies and tables) goes no further */
        const size_t len = read_ok ? strnlen(v, MAX_STRING + 1) : 0;
        if (read_ok && len <= MAX_STRING)
            out = strdup(v);
        if (v)
            H5free_memory(v);
        if (t >= 0)
            H5Tclose(t);
        if (read_ok && len > MAX_STRING)
            h5_fail(c, BG_EFORMAT, "attribute '%s' is a string of more than %zu bytes", name,
                    MAX_STRING);
        else if (read_ok && !out)
            h5_fail(c, BG_ENOMEM, "out of memory for attribute '%s'", name);
        else if (!out)
            h5_fail(c, BG_EFORMAT, "cannot read attribute '%s'", name);
    } else if (vlen < 0 || size == 0 || size > MAX_STRING) {
        h5_fail(c, BG_EFORMAT, "attribute '%s' is not a string of a sane length", name);
    } else if (!(out = malloc(size + 1))) {
        h5_fail(c, BG_ENOMEM, "out of memory for attribute '%s'", name);
    } else {
        hid_t t = fixed_string_type(size);
        if (t < 0 || H5Aread(a, t, out) < 0) {
            h5_fail(c, BG_EFORMAT, "cannot read attribute '%s'", name);
            free(out);
            out = NULL;
        } else {
            out[size] = '\0';
        }
        if (t >= 0)
            H5Tclose(t);
    }
    H5Aclose(a);
    return out;
}


/* Creates dataset name with the dataspace and creation properties given
 * (both closed here) and writes data into it unless it is empty. */
static void create_dataset(h5_ctx *c, hid_t loc, const char *name, hid_t type, hid_t space,
                           hid_t dcpl, int good, int empty, const void *data)
{
    good = good && space >= 0 && dcpl >= 0;
    hid_t d = good ? H5Dcreate2(loc, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT) : -1;
    if (d < 0 || (!empty && H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
        h5_fail(c, BG_EIO, "cannot write dataset '%s'", name);
    if (d >= 0)
        H5Dclose(d);
    if (dcpl >= 0)
        H5Pclose(dcpl);
    if (space >= 0)
        H5Sclose(space);
}

void h5_write(h5_ctx *c, hid_t loc, const char *name, hid_t type, int rank,
              const hsize_t *dims, int extendible, const void *data)
{
    if (!ok(c))
        return;
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (rank == 0) {  /* one number: compact, beside the object header */
        int good = dcpl >= 0 && H5Pset_layout(dcpl, H5D_COMPACT) >= 0;
        create_dataset(c, loc, name, type, H5Screate(H5S_SCALAR), dcpl, good, 0, data);
        return;
    }
    hsize_t maxdims[3], chunk[3], total = 1;
    size_t row = H5Tget_size(type);
    for (int d = 0; d < rank; d++) {
        maxdims[d] = d == 0 && extendible ? H5S_UNLIMITED : dims[d];
        chunk[d] = dims[d] ? dims[d] : 1;
        total *= dims[d];
        if (d > 0)
            row *= chunk[d];
    }
    /* chunks of about CHUNK_BYTES along the first dimension */
    hsize_t rows = row ? CHUNK_BYTES / row : 1;
    chunk[0] = rows < 1 ? 1 : rows < chunk[0] ? rows : chunk[0];
    int good = dcpl >= 0 && H5Pset_chunk(dcpl, rank, chunk) >= 0
               && H5Pset_fletcher32(dcpl) >= 0;
    create_dataset(c, loc, name, type, H5Screate_simple(rank, dims, maxdims), dcpl, good,
                   total == 0, data);
}

void h5_append(h5_ctx *c, hid_t loc, const char *name, hid_t type, const void *row)
{
    if (!ok(c))
        return;
    hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
    hid_t space = d >= 0 ? H5Dget_space(d) : -1;
    hsize_t dims[3] = {0, 1, 1}, start[3] = {0, 0, 0}, count[3];
    int rank = space >= 0 ? H5Sget_simple_extent_dims(space, dims, NULL) : -1;
    if (space >= 0)
        H5Sclose(space);
    int good = rank >= 1 && rank <= 3;
    if (good) {
        start[0] = dims[0]++;
        memcpy(count, dims, sizeof count);
        count[0] = 1;
        good = H5Dset_extent(d, dims) >= 0;
    }
    hid_t file_space = good ? H5Dget_space(d) : -1;
    hid_t mem = good ? H5Screate_simple(rank, count, NULL) : -1;
    good = good && file_space >= 0 && mem >= 0
           && H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, NULL, count, NULL) >= 0
           && H5Dwrite(d, type, mem, file_space, H5P_DEFAULT, row) >= 0;
    if (!good)
        h5_fail(c, BG_EIO, "cannot append to dataset '%s'", name);
    if (mem >= 0)
        H5Sclose(mem);
    if (file_space >= 0)
        H5Sclose(file_space);
    if (d >= 0)
        H5Dclose(d);
}

/* Opens a dataset and checks its rank and, where dims is given, its shape. */
static hid_t open_dataset(h5_ctx *c, hid_t loc, const char *name, int rank,
                          const hsize_t *dims, hsize_t *first)
{
    if (!ok(c))
        return -1;
    if (!h5_exists(loc, name)) {
        h5_fail(c, BG_EFORMAT, "dataset '%s' is missing", name);
        return -1;
    }
    hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
    hid_t s = d >= 0 ? H5Dget_space(d) : -1;
    hsize_t have[H5S_MAX_RANK];
    int r = s >= 0 ? H5Sget_simple_extent_ndims(s) : -1;
    int good = r == rank && H5Sget_simple_extent_dims(s, have, NULL) == rank;
    for (int k = 0; good && dims && k < rank; k++)
        good = have[k] == dims[k];
    if (good && first)
        *first = have[0];
    if (s >= 0)
        H5Sclose(s);
    if (!good) {
        if (d >= 0)
            H5Dclose(d);
        if (r != rank) {
            h5_fail(c, BG_EFORMAT, "dataset '%s' has rank %d, expected %d", name, r, rank);
        } else {  /* the whole shapes: the first extents may be the ones that agree */
            char got[96] = "", want[96] = "";
            for (int k = 0; k < rank; k++) {
                snprintf(got + strlen(got), sizeof got - strlen(got), "%s%llu", k ? ", " : "",
                         (unsigned long long)have[k]);
                snprintf(want + strlen(want), sizeof want - strlen(want), "%s%llu", k ? ", " : "",
                         (unsigned long long)(dims ? dims[k] : 0));
            }
            h5_fail(c, BG_EFORMAT, "dataset '%s' has the shape (%s), expected (%s)", name, got,
                    want);
        }
        return -1;
    }
    return d;
}

void h5_read(h5_ctx *c, hid_t loc, const char *name, hid_t type, int rank,
             const hsize_t *dims, void *data)
{
    hid_t d = open_dataset(c, loc, name, rank, dims, NULL);
    if (d < 0)
        return;
    hsize_t total = 1;
    for (int k = 0; k < rank; k++)
        total *= dims[k];
    hid_t ft = H5Dget_type(d);
    H5T_class_t have = ft >= 0 ? H5Tget_class(ft) : H5T_NO_CLASS;
    H5T_class_t want = H5Tget_class(type);
    size_t have_size = ft >= 0 ? H5Tget_size(ft) : 0, want_size = H5Tget_size(type);
    int same_sign = ft < 0 || want != H5T_INTEGER || H5Tget_sign(ft) == H5Tget_sign(type);
    if (ft >= 0)
        H5Tclose(ft);
    /* exactly the type written: a float32 or integer copy of a double
     * would be converted silently, and no longer be the state it claims */
    if (have != want || have_size != want_size || !same_sign)
        h5_fail(c, BG_EFORMAT, "dataset '%s' is not stored as the %zu-byte %s it must be", name,
                want_size, want == H5T_FLOAT ? "float" : "integer");
    else if (total > 0 && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        h5_fail(c, BG_EFORMAT, "cannot read dataset '%s' (damaged: checksum or format)", name);
    H5Dclose(d);
}

hsize_t h5_length(h5_ctx *c, hid_t loc, const char *name)
{
    hsize_t n = 0;
    hid_t d = open_dataset(c, loc, name, 1, NULL, &n);
    if (d >= 0)
        H5Dclose(d);
    return ok(c) ? n : 0;
}

/* the names under a group, their freeing (store.h), a name's check and a
 * copy of groups (h5.h) */
void bg_names_free(char **names, size_t n)
{
    for (size_t i = 0; i < n; i++)
        free(names[i]);
    free(names);
}

static int add_name(h5_names *l, const char *name)
{
    if (l->n == l->cap) {
        size_t cap = 2 * l->cap + 8;
        char **p = realloc(l->names, cap * sizeof *p);
        if (!p)
            return -1;
        l->names = p;
        l->cap = cap;
    }
    if (!(l->names[l->n] = strdup(name)))
        return -1;
    l->n++;
    return 0;
}

void h5_list(h5_ctx *c, hid_t loc, const char *parent, h5_names *l)
{
    if (c->status != BG_OK || !h5_exists(loc, parent))
        return;
    hid_t g = h5_group_open(c, loc, parent);
    H5G_info_t info;
    if (g >= 0 && H5Gget_info(g, &info) < 0)
        h5_fail(c, BG_EFORMAT, "cannot list group '%s'", parent);
    for (hsize_t k = 0; c->status == BG_OK && k < info.nlinks; k++) {
        char name[256];
        ssize_t n = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name,
                                       H5P_DEFAULT);
        if (n <= 0 || (size_t)n >= sizeof name)
            h5_fail(c, BG_EFORMAT, "cannot read a name in group '%s'", parent);
        else if (add_name(l, name) != 0)
            h5_fail(c, BG_ENOMEM, "out of memory listing group '%s'", parent);
    }
    h5_group_close(g);
}

/* A name usable as an HDF5 link and a file name: no '/', not "." or "..". */
int h5_valid_name(h5_ctx *c, const char *name)
{
    if (!name || !*name || strchr(name, '/') || !strcmp(name, ".") || !strcmp(name, "..")
        || strlen(name) > 200)
    {
        h5_fail(c, BG_EINVAL, "'%s' is not a valid name (1 to 200 characters, no '/')",
                name ? name : "(null)");
        return 0;
    }
    return 1;
}

/* Copies every object under group `parent` of src into dst, except `skip`. */
void h5_copy_groups(h5_ctx *c, hid_t src, hid_t dst, const char *parent, const char *skip)
{
    h5_names l = {0};
    h5_list(c, src, parent, &l);
    if (l.n > 0) {
        hid_t from = h5_group_open(c, src, parent);
        hid_t to = h5_group_create(c, dst, parent);
        for (size_t i = 0; i < l.n && c->status == BG_OK; i++)
            if (!skip || strcmp(l.names[i], skip))
                if (H5Ocopy(from, l.names[i], to, l.names[i], H5P_DEFAULT, H5P_DEFAULT) < 0)
                    h5_fail(c, BG_EIO, "cannot copy %s/%s", parent, l.names[i]);
        h5_group_close(to);
        h5_group_close(from);
    }
    bg_names_free(l.names, l.n);
}
