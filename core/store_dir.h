/* store_dir.h — the temporary files of atomic writes (internal).
 *
 * A file is written as NAME.tmp-HOST-PID and renamed to NAME when whole,
 * so a crash leaves a leftover, never a torn file. The name tells who
 * wrote it, so that a later run can remove leftovers whose writer is gone
 * without breaking a write under way in another process sharing the
 * directory (MPI ranks, concurrent shards, other hosts on a shared disk). */
#ifndef BG_STORE_DIR_H
#define BG_STORE_DIR_H

#include <stddef.h>

/* The temporary name for path, in tmp; 0, or -1 if it does not fit. */
int bg_store_temporary_name(const char *path, char *tmp, size_t len);

#endif
