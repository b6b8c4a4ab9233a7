/* trajectory.h — a multi-frame H5MD trajectory of a system, for viewers
 * and analysis (h5py; OVITO through bagnold export's extended XYZ).
 *
 * Layout, the snapshot's (store.h) with F frames and one particle group
 * "all":
 *   /h5md                                  version [1, 1], author, creator
 *   /particles/all/box                     dimension 2, periodic, edges [L, L]
 *   /particles/all/box/lees_edwards_offset/{step, time, value (F)}
 *   /particles/all/{position, velocity}/{step, time, value (F, N, 2)}
 *   /particles/all/{diameter, mass, species}  (N)
 * Positions are wrapped into [-L/2, L/2), velocities include the affine
 * flow; step and time are one pair of datasets, linked into each element.
 * Each frame is written to the file as it is made, and flushed: a run that
 * dies (SIGKILL included) leaves a readable trajectory of the frames made
 * so far, but at most the one it was writing. */
#ifndef BG_TRAJECTORY_H
#define BG_TRAJECTORY_H

#include <stddef.h>
#include <stdint.h>
#include <bagnold/status.h>
#include <bagnold/system.h>

typedef struct bg_trajectory bg_trajectory;

/* A new trajectory at path (one there is replaced), for systems of s's size. */
bg_status bg_trajectory_open(const char *path, const bg_system *s, bg_trajectory **out,
                             char *msg, size_t len);

/* The trajectory at path continued: its frames after s's step (made after
 * the checkpoint s was resumed from) cut, the next appended after the
 * rest; a new one if there is none. */
bg_status bg_trajectory_continue(const char *path, const bg_system *s, bg_trajectory **out,
                                 char *msg, size_t len);

/* Appends s now as a frame. */
bg_status bg_trajectory_append(bg_trajectory *t, const bg_system *s, char *msg, size_t len);

/* The frames so far. */
size_t bg_trajectory_frames(const bg_trajectory *t);

/* Flushes and closes the file (commit != 0: errors reported; 0: ignored,
 * the frames so far stay), and frees t (NULL is fine). */
bg_status bg_trajectory_close(bg_trajectory *t, int commit, char *msg, size_t len);

/* Frames read back from any H5MD file of bagnold's: a trajectory, a
 * snapshot, or a run file holding its state. */
typedef struct bg_frames {
    int N;
    size_t count;          /* frames */
    double L;              /* the box side (edges) */
    double *diameter;      /* (N) */
    int32_t *species;      /* (N): 0 small, 1 big (a mixture: its size's rank) */
    int64_t *step;         /* (count) */
    double *time, *offset; /* (count): the clock and the Lees-Edwards offset */
    double *position;      /* (count, N, 2), wrapped into [-L/2, L/2) */
    double *velocity;      /* (count, N, 2), the affine flow included */
    double *spin;          /* (count, N) angular velocities with friction; NULL without */
    int walled;            /* y is no periodic direction (H5MD's boundary: walls, walls.h) */
} bg_frames;

/* Reads particle group `group` of the file at path (NULL: its only group). */
bg_status bg_frames_read(const char *path, const char *group, bg_frames *out, char *msg,
                         size_t len);
void bg_frames_free(bg_frames *f);

#endif
