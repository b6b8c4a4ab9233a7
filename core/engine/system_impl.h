/* system_impl.h — the inside of a bg_system (internal to the core: the
 * public face is bagnold/system.h). Particles are stored as
 * structure-of-arrays; positions are not kept inside the box between
 * neighbour-list rebuilds (neighbors.h), and at rebuilds the disks are
 * reordered in memory by cell, so that neighbours are close in memory at
 * any N; id[] keeps each slot's original index. */
#ifndef BG_SYSTEM_IMPL_H
#define BG_SYSTEM_IMPL_H

#include <stdint.h>
#include "box.h"
#include "contact.h"
#include "events.h"
#include "hook.h"
#include "neighbors.h"
#include <bagnold/params.h>
#include "rng.h"
#include <bagnold/status.h>

typedef struct bg_pair_scratch bg_pair_scratch;
typedef struct bg_system bg_system;  /* as system.h has it: this header stands below it */

struct bg_system {
    bg_params params;        /* as given, with the current Q, rate and dt */
    const bg_dissipation_type *dissipation;  /* the law's row (contact.h) */
    const struct bg_dynamics_type *motion;   /* the dynamics' row (dynamics.h) */
    int N;
    double dt;               /* the step in use */
    double kd, kt;           /* the law's normal and tangential pair dashpots (contact.h) */
    double kb;               /* the law's drag of each disk against the flow (RD_0) */
    double mu, ktan;         /* friction (friction.h): Coulomb coefficient (0: none) and
                              * tangential stiffness over the normal one */
    double mu_roll, kroll;   /* and its rolling resistance (0: none) and stiffness */
    int tangential_follows;  /* its spring's law follows the overlap (Mindlin's, contact.h) */
    bg_box box;
    double strain;           /* total strain gamma, for reporting */
    double box_work;         /* work the barostat has done on the disks so far (barostat.h) */
    double grow;             /* the barostat's dilation per step (1: none) */
    double barostat_p_el, barostat_area;  /* p_el and L^2 at its last reading (0: none) */
    double area;             /* of all disks, for phi = area / L^2 (walls: / L H) */
    /* the walls (walls.h): the bottom's height; the top's glued disks' offset
     * along x, its height, velocity, and the disks' force on it at the last
     * force loop (0 without walls) */
    double wall_floor, wall_x, wall_y, wall_u, wall_v, wall_fx, wall_fy;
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
    /* rotation, with friction only (NULL without: friction.h) */
    double *w, *aw;          /* angular velocity and acceleration at the current time */
    double *wp;              /* predicted angular velocity (scratch of a step) */
    double *tq;              /* torques (scratch of a step) */
    double *inv_inertia;     /* 1/I, I = m r^2 / 2 */
    void *spin;              /* the block that holds the five above (friction.c) */
    /* friction's springs with the walls (walls.h), with both only (NULL
     * without): by original index, BG_WALL_SPRINGS each, their keys and
     * elongations, which a step found (scratch), and the last step's slide loss */
    int32_t *wall_key;
    double *wall_xi_x, *wall_xi_y;
    uint8_t *wall_held;
    double wall_slip;
    void *wall_springs;      /* the block that holds the four above (walls.c) */
    int32_t *scratch;        /* N ints, for reordering */
    double *spare;           /* N doubles, for reordering */
    void *arrays;            /* the block that holds the arrays above (system.c) */
    bg_neighbors nb;
    bg_events events;
    bg_rng rng;
    int threads;             /* OpenMP threads of the step's loops (1: serial) */
    bg_hooks hooks;          /* the model's parts at the step's points (hook.h, hooks.h) */
    size_t screen_above;     /* the force loop screens near lists longer than this (forces.c) */
    struct bg_pair_scratch *pairs;  /* per-pair scratch of threaded steps */
    char error[1024];        /* the last failure, in words */
};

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
    double list_scale, list_L;  /* the rescaling since the rebuild, and L at it */
    double box_work, grow, barostat_p_el, barostat_area;  /* the barostat's (barostat.h) */
    double wall_floor, wall_x, wall_y, wall_u, wall_v, wall_fx, wall_fy;  /* walls.h's */
    int64_t rebuilds;
    int64_t npairs;
    const int32_t *start;                          /* N + 1 */
    const int32_t *pair_j;                         /* npairs each: */
    const uint8_t *image, *contact;
    const double *since;
    /* friction's (friction.h): NULL for a frictionless state */
    const double *w, *aw;                          /* N each, by slot */
    const double *xi_x, *xi_y, *slip;              /* npairs each */
    const double *roll;  /* npairs, with rolling resistance only (NULL: none, or a file
                          * from before it) */
    /* the walls' springs, with walls and friction only (NULL: none; walls.h) */
    const int32_t *wall_key;                       /* N BG_WALL_SPRINGS each, by id */
    const double *wall_xi_x, *wall_xi_y;
    double wall_slip;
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
