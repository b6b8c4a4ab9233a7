/* store.h — snapshots, results and checkpoints in HDF5 files.
 *
 * Snapshot (H5MD 1.1, readable by any H5MD reader) of a system saved as
 * NAME: the disks by original index, positions wrapped into the box.
 *   /h5md                          version = [1, 1]; author, creator groups
 *   /particles/NAME/box            dimension = 2, boundary = [periodic, periodic]
 *                                  ([periodic, none] between walls: y is then no
 *                                  periodic direction), edges = [L, L] (x and y
 *                                  in [-L/2, L/2))
 *   /particles/NAME/box/lees_edwards_offset/{step, time, value}
 *                                  bagnold's extension: the x shift of the
 *                                  image one box up (strain L, reduced into
 *                                  [-L/2, L/2)); the image at (m, n) of a disk
 *                                  at r is r + (m L + n offset, n L)
 *   /particles/NAME/{position, velocity}/{step, time, value}  value (1, N, 2)
 *                                  velocities are the disks' own, the affine
 *                                  flow rate y x_hat included, consistent with
 *                                  the wrapped positions (a disk wrapped
 *                                  across y = +-L/2 has rate L taken off or
 *                                  added to its x velocity)
 *   /particles/NAME/{diameter, mass, species}  (N): species 0 small, 1 big (a
 *                                          mixture: the rank of its size; 0 polydisperse)
 *   /parameters/NAME               the exact state (system.h, bg_state):
 *                                  parameters, clock, RNG as attributes; the
 *                                  disks in memory order, unwrapped, with the
 *                                  neighbour list (slot_*, list_*): what a
 *                                  bit-identical continuation needs (every
 *                                  number of the table of parameters,
 *                                  parameters.h); with friction also
 *                                  slot_spin, slot_spin_acceleration,
 *                                  list_xi_x, list_xi_y, list_slip (a state
 *                                  without them is frictionless)
 * Run file (format 2, attribute bagnold_format): one finished run, or a
 * run in progress at a checkpoint:
 *   /runs/NAME                     attributes: the caller's (phi, Q, rate, N,
 *                                  seed, run, ...), the system's parameters,
 *                                  integrator, bagnold version, and the plan
 *                                  (steps, every, discard, done, finished);
 *                                  whole numbers as int64, strings UTF-8
 *   /runs/NAME/averages/X          each quantity of measure.h (Bp, Bs, mu,
 *                                  ...) a scalar dataset, attributes unit and
 *                                  err (its error, in the same unit)
 *   /observables/NAME/X/{step, time, value}  the series, H5MD observables:
 *                                  strain, p_{el,dis,kin,total}_{xx,xy,yy},
 *                                  E_el, E_kin, Tg, D, W, contacts, Z, the
 *                                  event counters starts, durations,
 *                                  duration_sum, and the clusters cl1, cl2,
 *                                  cl3, cl5, cl10, S_max; with friction also
 *                                  p_tan_{xx,xy,yy}, E_rot, E_tan, D_slide
 *                                  (missing: 0); step and time are
 *                                  one pair of datasets, linked into every one
 *   /runs/NAME/theta               P(theta) per degree, 72 bins; theta_edges;
 *                                  theta0 (the counts at the first sample kept)
 *   plus the snapshot NAME of the system at the run's end (or checkpoint).
 * An oscillation (oscillate.h, sys:oscillate) is stored as such a run: rate
 * 0, the plan's steps and every those of its cycles, the averages
 * G_storage, G_loss and harmonics (NaN in steady runs) beside the others,
 * and among the caller's attributes kind = "oscillate", amplitude,
 * period, cycles, cycle_samples, cycles_discarded, flow, oscillate_dt.
 * Units (attribute unit, H5MD's notation) are the paper's: lengths d_s,
 * masses m_0, times tau_e. Format 1 (bagnold 0.1: averages as attributes
 * X and X_err of runs/NAME/averages, the series in runs/NAME/series/X,
 * N, the seed and the caller's numbers as doubles, strings fixed-length)
 * is still read. Runs stored before clusters were measured read the
 * cluster quantities as NaN.
 *
 * Profile file (bagnold.profile's save): a flow's profile across y and the
 * system it ended in, as a run file holds a run:
 *   /profiles/NAME                 attributes samples, every (tau_e) and
 *                                  description; one dataset (layers) per
 *                                  column: y, each quantity (vx, phi, p,
 *                                  mu, I, ...) and its error (vx_err, ...)
 *   plus the snapshot NAME of the system at the profile's end.
 * The walls' state (walls.h) is among the exact state's attributes
 * (wall_floor, wall_x, wall_y, wall_u, wall_v, wall_fx, wall_fy); with
 * friction too their springs, wall_spring_{key,xi_x,xi_y} (N x 4, by
 * original index) and wall_slip.
 *
 * Every file is written whole under a temporary name, flushed to the disk
 * and renamed into place: a crash at any moment leaves the old file or
 * the new one, never a mixture. Readers check every dataset's type and
 * shape and the state's consistency; a damaged file is an error naming
 * the file and the object (BG_EFORMAT), or BG_EIO if it cannot be read. */
#ifndef BG_STORE_H
#define BG_STORE_H

#include <stddef.h>
#include <bagnold/measure.h>
#include <bagnold/system.h>

/* A named number or string: parameters of a run, as attributes. */
typedef struct bg_attr {
    char *name;
    char *string;    /* NULL for a number */
    double number;
    int integer;     /* a whole number, stored as an integer (N, seed, run) */
} bg_attr;

/* Saves s as snapshot `name` in the file at path, adding it to the
 * snapshots already there (the file is rewritten whole). A snapshot of
 * that name already there is BG_EINVAL unless replace is set. */
bg_status bg_snapshot_save(const char *path, const char *name, const bg_system *s,
                           int replace, char *msg, size_t len);

/* A new system continuing from snapshot `name` (NULL: the file's only
 * snapshot) of the file at path. */
bg_status bg_snapshot_load(const char *path, const char *name, bg_system **out,
                           char *msg, size_t len);

/* The names of the snapshots in a file; free with bg_names_free. */
bg_status bg_snapshot_names(const char *path, char ***names, size_t *n, char *msg, size_t len);
void bg_names_free(char **names, size_t n);

/* What a run file holds beside its parameters, averages and P(theta). */
enum bg_run_parts {
    BG_RUN_SERIES = 1,  /* the time series of every sample */
    BG_RUN_STATE = 2,   /* the system at the run's end (or checkpoint) */
    BG_RUN_WHOLE = BG_RUN_SERIES | BG_RUN_STATE
};

/* Writes the run file at path: run `name` with the caller's attributes,
 * the measurement m (finished, or in progress) and, as parts says, its
 * series and the state of s. A checkpoint needs both to be resumed. */
bg_status bg_run_write(const char *path, const char *name, const bg_attr *attrs,
                       size_t nattrs, const bg_measurement *m, const bg_system *s,
                       int parts, char *msg, size_t len);

/* A run read back. */
typedef struct bg_run_record {
    char name[256];
    bg_attr *attrs;      /* every attribute of /runs/NAME */
    size_t nattrs;
    int finished;
    int parts;           /* enum bg_run_parts: what the file holds */
    bg_measurement m;    /* averages, theta, series, plan */
} bg_run_record;

/* Reads the run file at path; with state not NULL, also the system saved
 * with the run (a continuation from where it ended or was interrupted). */
bg_status bg_run_read(const char *path, bg_run_record *rec, bg_system **state,
                      char *msg, size_t len);
void bg_run_record_free(bg_run_record *rec);

/* A flow's profile (layout above): columns[k] named names[k], each of
 * `layers` numbers (values[k * layers + i], layer i). */
typedef struct bg_profile_table {
    size_t layers, columns;
    char **names;
    double *values;
    int64_t samples;
    double every;
} bg_profile_table;

/* Writes profile t and the state of s as NAME into the file at path,
 * keeping the profiles and snapshots of other names already there (the
 * file is rewritten whole); one of that name already there is BG_EINVAL. */
bg_status bg_profile_save(const char *path, const char *name, const bg_profile_table *t,
                          const bg_system *s, char *msg, size_t len);

/* Reads profile NAME (NULL: the file's only one) of the file at path into
 * t, its columns in HDF5's (alphabetical) order; free with
 * bg_profile_table_free. */
bg_status bg_profile_read(const char *path, const char *name, bg_profile_table *t, char *msg,
                          size_t len);
void bg_profile_table_free(bg_profile_table *t);

/* A results directory: one file per run, so that a crash can only lose
 * the run in progress, and parallel workers never write the same file.
 *   DIR/runs/NAME.h5          a finished run
 *   DIR/checkpoints/NAME.h5   the last checkpoint of a run in progress
 *   DIR/states/NAME.h5        a compact run's final state (a snapshot)
 *   DIR/trajectories/NAME.h5  a run's trajectory, where one was asked for
 *                             (measure{dump = ...}; trajectory.h)
 * Modes: READ an existing store; NEW creates one and refuses a directory
 * that holds runs already; APPEND keeps what is there (resuming) and never
 * replaces a finished run; UPDATE keeps what is there, and a run written
 * under a finished run's name replaces that run alone; REPLACE deletes
 * every run, checkpoint, state and trajectory that is there. */
typedef enum bg_store_mode {
    BG_STORE_READ, BG_STORE_NEW, BG_STORE_APPEND, BG_STORE_REPLACE, BG_STORE_UPDATE
} bg_store_mode;

bg_status bg_store_prepare(const char *dir, bg_store_mode mode, char *msg, size_t len);

/* The path of run NAME's file of a kind ("runs" or "checkpoints");
 * BG_EINVAL for a name that is not a plain file name. */
bg_status bg_store_path(const char *dir, const char *kind, const char *name, char *path,
                        size_t pathlen, char *msg, size_t len);

/* Whether run NAME is finished (kind "runs"), has a checkpoint
 * ("checkpoints") or a separate state ("states"): a regular file. */
int bg_store_has(const char *dir, const char *kind, const char *name);

/* The names of the finished runs, sorted; free with bg_names_free. */
bg_status bg_store_runs(const char *dir, char ***names, size_t *n, char *msg, size_t len);

/* How bg_store_finish writes a run. */
enum bg_finish_flags {
    BG_FINISH_REPLACE = 1,  /* it may replace a finished run of that name */
    BG_FINISH_COMPACT = 2   /* the run file holds no series and no state;
                             * the state goes to DIR/states/NAME.h5 */
};

/* BG_OK if run NAME may be finished with these flags (a plain name, and
 * no finished run of that name unless BG_FINISH_REPLACE): what
 * bg_store_finish checks, for a caller to check before the work. */
bg_status bg_store_may_finish(const char *dir, const char *name, int flags, char *msg,
                              size_t len);

/* Writes run NAME finished, then drops its checkpoint. A finished run of
 * that name is BG_EEXIST unless flags has BG_FINISH_REPLACE. */
bg_status bg_store_finish(const char *dir, const char *name, int flags, const bg_attr *attrs,
                          size_t nattrs, const bg_measurement *m, const bg_system *s,
                          char *msg, size_t len);

/* Writes DIR/FILE (a plain name) whole with n bytes of data: under a
 * temporary name, synced and renamed, so a reader sees the old or the new. */
bg_status bg_store_write_file(const char *dir, const char *file, const void *data, size_t n,
                              char *msg, size_t len);

/* One writer at a time (core/store/lock.c): takes DIR's lock, exclusive, or
 * shared among the shards and ranks of one job; *handle is for
 * bg_store_unlock. BG_EEXIST, with a message naming the holder (pid, host,
 * since when), if another process writes there; a lock whose holder died
 * is taken over. Forked children inherit it; a second lock of the same
 * directory in one process shares the first. */
bg_status bg_store_lock(const char *dir, int shared, int *handle, char *msg, size_t len);
void bg_store_unlock(int handle);

/* Claims run NAME for this process (take = 1) or lets it go (0), among
 * writers sharing DIR: BG_EEXIST if another process computes it now. The
 * claim ends with the process at the latest. */
bg_status bg_store_claim(const char *dir, const char *name, int take, char *msg, size_t len);

/* The shards of one job agree on what a sweep is: the first to reach it
 * records TEXT under KEY in DIR/.sweeps; a later one with the same TEXT
 * gets BG_OK, one with another BG_EEXIST and the recorded text in theirs
 * (so that ratio = 1.4 beside 1.3, or --shard 2/3 beside 1/2, is refused
 * rather than mixed). KEY and TEXT are one line each. */
bg_status bg_store_agree(const char *dir, const char *key, const char *text, char *theirs,
                         size_t tlen, char *msg, size_t len);

/* Writes (replaces) run NAME's checkpoint. */
bg_status bg_store_checkpoint(const char *dir, const char *name, const bg_attr *attrs,
                              size_t nattrs, const bg_measurement *m, const bg_system *s,
                              char *msg, size_t len);

/* Names that files of earlier versions wrote and are called otherwise now
 * (the strain discarded was "discard", beside the option discard, a
 * fraction; friction's stiffness ratio "friction_kt", beside CD_t's
 * dashpot k_t): the current name of a name read from a file (itself if
 * not renamed), and the earlier name of a current one (NULL if none). A
 * reader of the store takes an old name as the new. */
const char *bg_store_name_now(const char *name);
const char *bg_store_name_then(const char *name);

#endif
