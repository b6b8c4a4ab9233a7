/* atomic_file.h — files that appear whole or not at all (internal to the
 * store, below it: it knows nothing of HDF5 or of results directories).
 *
 * A file is written as PATH.tmp-HOST-PID, flushed to the disk and renamed
 * to PATH, and the directory flushed: a crash at any moment leaves the old
 * file or the new one, and at worst a leftover whose name tells who wrote
 * it, so that a later run can remove leftovers whose writer is gone
 * without breaking a write under way in another process sharing the
 * directory (MPI ranks, concurrent shards, other hosts on a shared disk). */
#ifndef BG_ATOMIC_FILE_H
#define BG_ATOMIC_FILE_H

#include <stddef.h>

#define BG_TEMPORARY ".tmp-"  /* in the names of files being written */

/* Writes n bytes as the file at path; 0, or -1 with errno set (ENOSPC,
 * EIO, ...) and the old file, if any, untouched. A path that is a symbolic
 * link (ELOOP) or anything but a regular file (EEXIST) is refused: what is
 * written lands in its directory and nowhere else. */
int bg_atomic_write(const char *path, const void *data, size_t n);

/* What went wrong, for a message: strerror's words, or for ELOOP that the
 * path is a link bagnold does not write through, for EEXIST that it is
 * not a regular file. */
const char *bg_atomic_why(int err);

/* The temporary name for path, in tmp; 0, or -1 if it does not fit. */
int bg_atomic_temporary_name(const char *path, char *tmp, size_t len);

/* Whether the writer of the temporary file at path is gone: a process of
 * this host that no longer runs, or anyone after an hour untouched. */
int bg_atomic_writer_gone(const char *path);

#endif
