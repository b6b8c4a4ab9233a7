/* system.h — a sheared system of soft disks (bidisperse, or any mixture): the particles,
 * their box and neighbour list, and the clock, behind an opaque handle.
 *
 * Disks 0 .. N/2-1 are small (d = 1), N/2 .. N-1 big (d = ratio) in a
 * random start, or those of p->mixture (params.h: sizes in blocks of slots,
 * or drawn from the seed's generator); a state given by the caller may hold
 * any diameters (under a mixture, only those it can give). Mass
 * is proportional to area, m_i = (pi/2) d_i^2 in units of m0 = rho0 d_s^2 / 2.
 * The engine reorders disks in memory as it likes; bg_system_state and
 * bg_system_diameters return them by original index, positions wrapped
 * into the box and velocities (the affine flow included) matched to the
 * wrapped images. Read a system through its accessors, change it through
 * its functions.
 *
 * Ownership: bg_system_create* allocates a system the caller owns and frees
 * with bg_system_destroy. Arrays passed in are copied. */
#ifndef BG_SYSTEM_H
#define BG_SYSTEM_H

#include <stdint.h>
#include <bagnold/params.h>
#include <bagnold/status.h>

typedef struct bg_system bg_system;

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

/* The packing fraction of the current diameters and box; with walls, of
 * the channel between them (walls.h). */
double bg_system_phi(const bg_system *s);

/* Changes the strain rate. The offset stays continuous. With both rates
 * > 0 the velocities follow Bagnold scaling, v -> rate' y x_hat +
 * (rate'/rate) dv, so a ladder starts near the new steady state; otherwise
 * the fluctuation dv = v - rate y x_hat is kept. */
bg_status bg_system_set_rate(bg_system *s, double rate);

/* Changes Q; the step is re-derived from Q unless it was set explicitly. */
bg_status bg_system_set_Q(bg_system *s, double Q);

/* Holds the pressure at P from now on (barostat.h: the box follows it),
 * with relaxation time tau (0: 10 / rate), which is kept for later when
 * P = 0; P = 0 returns to constant volume at the box as it is. A random
 * start works (the barostat's cap keeps the hot gas of its overlaps from
 * blowing the box up); a steady state at constant volume is gentler. */
bg_status bg_system_set_pressure(bg_system *s, double P, double tau);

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

/* Angular velocities (about z, in tau_e^-1) by original index, with
 * friction; returns 0 and writes nothing for a frictionless system,
 * whose disks do not turn. */
int bg_system_spins(const bg_system *s, double *w);

/* What a system is now. */
int bg_system_N(const bg_system *s);
const bg_params *bg_system_params(const bg_system *s);  /* current Q, rate; dt as set */
double bg_system_dt(const bg_system *s);      /* the step in use */
double bg_system_L(const bg_system *s);       /* the box side */
double bg_system_strain(const bg_system *s);  /* total strain */
double bg_system_time(const bg_system *s);
int64_t bg_system_steps(const bg_system *s);
int bg_system_threads(const bg_system *s);
const char *bg_system_dissipation(const bg_system *s);  /* the law's name, "CD_n" */
double bg_system_box_work(const bg_system *s);  /* the barostat's work on the disks so far */

/* The walls now (walls.h): the bottom's height, the top's, its glued
 * disks' offset along x, its velocity (u, v) and the disks' force on it
 * at the last force evaluation (fx, fy); returns 0, writing nothing,
 * without walls. */
typedef struct bg_wall_state {
    double bottom, top, x, u, v, fx, fy;
} bg_wall_state;
int bg_system_walls(const bg_system *s, bg_wall_state *out);

#endif
