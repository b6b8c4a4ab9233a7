/* system.h — a sheared system of bidisperse soft disks: the particles,
 * their box and neighbour list, and the clock.
 *
 * Particles are stored as structure-of-arrays. Disks 0 .. N/2-1 are small
 * (d = 1), N/2 .. N-1 big (d = ratio) in a random start; a state given by
 * the caller may hold any diameters. Mass is proportional to area,
 * m_i = (pi/2) d_i^2 in units of m0 = rho0 d_s^2 / 2.
 *
 * Positions are not kept inside the box between neighbour-list rebuilds
 * (see neighbors.h), and at rebuilds the disks are reordered in memory by
 * cell, so that neighbours are close in memory at any N; id[] keeps each
 * slot's original index. bg_system_state and bg_system_diameters return
 * disks by original index, positions wrapped. The fields are
 * public for reading; change a system only through its functions.
 *
 * Ownership: bg_system_create* allocates a system the caller owns and frees
 * with bg_system_destroy. Arrays passed in are copied. */
#ifndef BG_SYSTEM_H
#define BG_SYSTEM_H

#include <stdint.h>
#include "box.h"
#include "contact.h"
#include "events.h"
#include "neighbors.h"
#include "params.h"
#include "rng.h"
#include "status.h"

typedef struct bg_pair_scratch bg_pair_scratch;

typedef struct bg_system {
    bg_params params;        /* as given, with the current Q, rate and dt */
    const bg_dissipation_type *dissipation;
    int N;
    double dt;               /* the step in use */
    double kd;               /* pair dashpot constant of the dissipation law */
    bg_box box;
    double strain;           /* total strain gamma, for reporting */
    double time;
    int64_t steps;
    /* particles */
    double *x, *y;           /* positions (unwrapped since the last rebuild) */
    double *vx, *vy;         /* velocities, lab frame */
    double *ax, *ay;         /* accelerations at the current time */
    double *vpx, *vpy;       /* predicted velocities (scratch of a step) */
    double *fx, *fy;         /* forces (scratch of a step) */
    double *rad, *mass, *inv_mass;
    int32_t *id;             /* original index of the disk in each slot */
    int32_t *scratch;        /* N ints, for reordering */
    double *spare;           /* N doubles, for reordering */
    void *arrays;            /* the block that holds the arrays above (system.c) */
    bg_neighbors nb;
    bg_events events;
    bg_rng rng;
    int threads;             /* OpenMP threads of the step's loops (1: serial) */
    size_t screen_above;     /* the force loop screens near lists longer than this (forces.c) */
    struct bg_pair_scratch *pairs;  /* per-pair scratch of threaded steps */
    char error[1024];        /* the last failure, in words */
} bg_system;

/* A new system from a random start: uniform random positions (overlaps are
 * fine, the disks are soft) moving with the affine profile v = rate y x_hat.
 * On failure *out is NULL; a message for BG_EINVAL goes to msg (may be NULL). */
bg_status bg_system_create(const bg_params *p, bg_system **out, char *msg, size_t len);

/* A new system from a given state of p->N disks in a box of side L at
 * strain `strain` (p->phi is ignored and recomputed). vx, vy may be NULL:
 * the affine profile. */
bg_status bg_system_create_state(const bg_params *p, double L, double strain,
                                 const double *x, const double *y,
                                 const double *vx, const double *vy,
                                 const double *diameter,
                                 bg_system **out, char *msg, size_t len);

/* An independent copy. */
bg_status bg_system_copy(const bg_system *s, bg_system **out);

/* NULL-safe. */
void bg_system_destroy(bg_system *s);

/* The message of the last failure of s. */
const char *bg_system_error(const bg_system *s);

/* The packing fraction of the current diameters and box. */
double bg_system_phi(const bg_system *s);

/* Changes the strain rate. The offset stays continuous. With both rates
 * > 0 the velocities follow Bagnold scaling, v -> rate' y x_hat +
 * (rate'/rate) dv, so a ladder starts near the new steady state; otherwise
 * the fluctuation dv = v - rate y x_hat is kept. */
bg_status bg_system_set_rate(bg_system *s, double rate);

/* Changes Q; the step is re-derived from Q unless it was set explicitly. */
bg_status bg_system_set_Q(bg_system *s, double Q);

/* Sets the step explicitly; 0 returns to the default for Q. */
bg_status bg_system_set_dt(bg_system *s, double dt);

/* Replaces the velocities, given by original index and for the wrapped
 * positions (as bg_system_state returns them), and recomputes the
 * accelerations, which the dashpot makes depend on them. BG_EINVAL if any
 * is not finite. */
bg_status bg_system_set_velocities(bg_system *s, const double *vx, const double *vy);

/* Runs the step's loops on T threads (OpenMP; 1: serial). The results
 * are bit for bit the same for every T. BG_EINVAL for T < 1; without
 * OpenMP in the build any T is accepted and one thread is used. */
bg_status bg_system_set_threads(bg_system *s, int T);

/* Whether this build can run threads (OpenMP). */
int bg_system_threads_available(void);

/* Starts or stops tracking contact events. Contacts present when tracking
 * starts count as ongoing with an unknown start. */
void bg_system_track_events(bg_system *s, int on);

/* Copies the state with positions wrapped into the box and velocities
 * matched to the wrapped images. Any pointer may be NULL. */
void bg_system_state(const bg_system *s, double *x, double *y, double *vx, double *vy);

/* Diameters by original index. */
void bg_system_diameters(const bg_system *s, double *d);

/* The complete state of a system as plain arrays: everything a continued
 * run needs to reproduce an uninterrupted one bit for bit, in the engine's
 * own memory order (slots; id[] gives each slot's original index) and with
 * positions unwrapped since the last rebuild, as they are. What is not
 * here is scratch of a step, or follows from it (masses from radii, k_d
 * and the step from params). A snapshot file stores exactly this. */
typedef struct bg_state {
    bg_params params;        /* current Q, rate; dt as set (0: derived) */
    int N;
    double L, offset, strain, time;
    int64_t steps;
    const double *x, *y, *vx, *vy, *ax, *ay, *rad;  /* N each, by slot */
    const int32_t *id;                             /* N */
    /* the neighbour list and its reference state (neighbors.h) */
    const double *x0, *y0;                         /* N each */
    double dgamma;
    int64_t rebuilds;
    int64_t npairs;
    const int32_t *start;                          /* N + 1 */
    const int32_t *pair_j;                         /* npairs each: */
    const uint8_t *image, *contact;
    const double *since;
    bg_events events;
    bg_rng rng;
} bg_state;

/* Fills st with views of s's arrays, valid until s changes. */
void bg_system_get_state(const bg_system *s, bg_state *st);

/* A new system holding a copy of st, after checking every field for
 * consistency (a state read from a damaged file must fail here, with a
 * message in msg naming what is wrong, not crash later). */
bg_status bg_system_create_from_state(const bg_state *st, bg_system **out, char *msg,
                                      size_t len);


#endif
