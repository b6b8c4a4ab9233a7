/* walls.h — walls below and above the disks (internal to the core).
 *
 * With params.walls the box is not sheared (rate 0) and stays periodic
 * along x and y, but the disks live between two walls parallel to x: the
 * bottom one at y_b = -L/2 + m, at rest, and the top one at y_t, which
 * moves. The margin m, the largest diameter of disks and glued disks, keeps
 * the disks near the bottom from touching those near the top across the
 * periodic boundary, so the box's images never matter. The channel has
 * the height H = y_t - y_b, and phi is the disks' area over L H.
 *
 * A flat wall is the plane y = y_b (y_t): a disk of radius r at height h
 * above it meets it as it would meet its mirror image, with the disks'
 * own contact law (the pair at distance 2h, diameter 2r, the dashpot on
 * the disk's velocity relative to the wall's), and the energy half the
 * pair's, the mirror being no disk. A rough wall is a row of glued disks
 * of diameter d_w (walls_diameter), their centres on the line y = y_b
 * (y_t), n of them evenly spaced, n = floor(L / a) for the spacing a
 * (walls_spacing, default d_w: touching), whose gaps a - d_w stay below
 * the smallest disk, so that none passes between them (gaps make the
 * wall rougher: frictionless disks slide over a row of touching ones at
 * a small enough shear stress); a disk meets them as it meets a disk at
 * rest (the top wall's: moving with it). Glued disks are no disks of the
 * system: they are found from a disk's x (the row is periodic in L).
 *
 * With walls_top = none the disks have a free surface: they start in the
 * lower half of the box (L = 2 H + 2 m), and a flat lid at the box's top
 * edge less the margin, at rest, keeps a disk thrown that high from
 * crossing the periodic boundary to come back below the bottom wall.
 * phi is then the start's, in its lower half (the profile has the rest).
 *
 * The top wall (walls_top = wall) moves along x at
 * walls_velocity U, or, with walls_shear_stress s_0 > 0, at the velocity
 * that stress drives: M dU/dt = s_0 L + F_x, F the force of the disks on
 * the wall and M = walls_mass (default its layer's, pi/2 L d_w). With
 * walls_pressure P > 0 its height follows the pressure the disks exert,
 * a body of mass M under P and the disks' push, its motion damped:
 *   M dV/dt = F_y - P L - M V / tau_w,   dH/dt = V,
 * tau_w = walls_time (default BG_WALLS_TIME). The disks' own dashpots damp
 * it too; tau_w damps the wall's ringing on the packing (its period some
 * 2 pi sqrt(M / L) tau_e: a few tau_e) where they do not, and it is short
 * beside a flow's times, so the mean push is P. (Following the pressure
 * as the barostat does, d ln H / dt from (p_w - P) / P, is unstable for a
 * wall: it compresses the top layer only, not the box, so the push jumps
 * with each step's move and the wall rattles between its caps.)
 *
 * A driven wall (by a pressure or a shear stress) holds still until the
 * time walls_hold (default 100 tau_e): a random start's overlaps push it
 * far harder than the flow will, and would throw it out of the box before
 * they relax. The wall's velocities change at the drift of each step from
 * the force of the step before (semi-implicit Euler, stable while dt is
 * short beside that period), and its position and the force are in the
 * state, so a resumed run repeats the uninterrupted one bit for bit. A
 * disk that goes through a wall (its centre past a rough wall's row, or a
 * radius past a flat wall's plane) stops the run with an error naming it.
 *
 * With friction (friction.h) a disk's contact with a wall has the pairs'
 * tangential spring too, with their mu and stiffness k_t = kt k_e / d^2
 * (d the diameter the normal law sees: 2 r at a flat wall, r + d_w / 2 at
 * a glued disk), moved by the slide of the disk's contact point against
 * the wall, v_c = v - U - r w t_hat (U the wall's velocity; a wall and its
 * glued disks do not turn), and its torque -r (n x f_t) on the disk. A
 * disk sliding on a flat wall ends rolling at 2/3 of its speed, whatever
 * mu (the test). The springs are kept by the disk's original index, so a
 * reordering leaves them, BG_WALL_SPRINGS per disk, each keyed by the
 * wall and glued disk it holds on to: bg_wall_key. A contact that opens
 * lets its spring go, and the energy it held, with the Coulomb limit's,
 * is the step's slide loss (wall_slip, in D_slide as the pairs' are). The
 * linear spring only, without rolling resistance (bg_walls_check). */
#ifndef BG_WALLS_H
#define BG_WALLS_H

#include <bagnold/observe.h>
#include "contact.h"
#include "hook.h"
#include "system_impl.h"

#define BG_WALLS_TIME 10.0  /* tau_e: the top wall's damping time by default */
#define BG_WALLS_HOLD 100.0 /* tau_e: how long a driven top wall holds still by default */
#define BG_WALL_SPRINGS 4   /* per disk: its tangential springs with walls, at most */

/* The key of a contact's spring: the flat wall (0 bottom, 1 top or lid),
 * or glued disk k of the bottom (2 + 2 k) or top (3 + 2 k) rough wall;
 * -1 an empty place. */
static inline int32_t bg_wall_key(int top, int32_t glued)
{
    return glued < 0 ? top : 2 + 2 * glued + top;
}

/* Gives s its wall springs (none, by key -1), when it has walls and
 * friction; their copy for a copy c of s; and their freeing (NULL-safe). */
bg_status bg_walls_springs_setup(bg_system *s);
bg_status bg_walls_springs_copy(bg_system *c, const bg_system *s);
void bg_walls_springs_free(bg_system *s);

/* The top wall's damping time: walls_time, or BG_WALLS_TIME. */
double bg_walls_time(const bg_params *p);

/* What relates the walls' parameters to the others, as bg_params_check
 * (params.c) calls it: BG_EINVAL with a message naming the problem. */
bg_status bg_walls_check(const bg_params *p, char *msg, size_t len);

/* The margin m between the box's edge and the bottom wall; and the box
 * side L and the channel's height H for N disks of total area `area` at
 * packing fraction p->phi: L H = area / phi, L = H + 2 m, or with
 * walls_pressure L = 2 H + 2 m, room for the wall to rise (it starts at
 * the bottom of that room), and with a free surface the same room above
 * it. */
double bg_walls_margin(const bg_params *p, double d_max);
void bg_walls_geometry(const bg_params *p, double area, double d_max, double *L, double *H);

/* The walls at their start: the bottom at y_b = -L/2 + m, the top at
 * y_b + H, at rest; draws the disks' heights between them again (y
 * uniform in [y_b + r + c, y_b + H - r - c], c = d_w / 2 for rough walls,
 * else 0) from s's generator. BG_EINVAL, saying so, for a channel too
 * low for its largest disk. */
bg_status bg_walls_place(bg_system *s, const bg_params *p, double d_max, double H, char *msg,
                         size_t len);

/* The walls around a given configuration (diameters d, by slot): the
 * bottom at -L/2 + m, the top at L/2 - m, at rest; BG_EINVAL naming the
 * first disk whose centre is not between them. */
bg_status bg_walls_enclose(bg_system *s, const bg_params *p, const double *d, char *msg,
                           size_t len);

/* The top wall's mass: walls_mass, or its layer's, pi/2 L d (d the glued
 * disks' diameter, 1 for a flat wall). */
double bg_walls_mass(const bg_params *p, double L);

/* The glued disks' spacing of a rough wall (L / n). */
double bg_walls_spacing(const bg_system *s);

/* A disk's contact with a wall: which wall (0 bottom, 1 top), the contact
 * as the law evaluates it (n from the wall into the disk), the branch
 * vector from the disk's centre to the contact point (-r/2 n), the relative
 * velocity, whether its energy counts half (a flat wall's mirror), and
 * with friction its spring's key, place (-1: none yet), stiffness and
 * force (stx, sty), as the last step left it. */
typedef struct bg_wall_contact {
    int i, top;
    bg_contact c;
    double bx, by, dvx, dvy;
    double dij;           /* the diameter the law saw: 2 r (flat), r + d_w / 2 (rough) */
    double energy_share;
    int32_t key, spring;
    double ks, stx, sty;
} bg_wall_contact;

/* Calls visit for each contact of a disk with a wall, the disks moving at
 * (vx, vy). */
void bg_walls_each(const bg_system *s, const double *vx, const double *vy,
                   void (*visit)(void *ctx, const bg_wall_contact *w), void *ctx);

/* The force of contact w on its disk (the wall's is minus it). */
static inline void bg_wall_force(const bg_wall_contact *w, double *fx, double *fy)
{
    const double fn = w->c.fel + w->c.fdis;
    *fx = fn * w->c.nx + w->c.ftx + w->stx;
    *fy = fn * w->c.ny + w->c.fty + w->sty;
}

/* Adds contact w's share of r (x) f to el, dis and tan (the disk's half,
 * as the pairs' half each in stress.c: -b (x) f, b the branch to the
 * contact; xy is r_y f_x): the spring's in tan, as the pairs' are. */
void bg_wall_shares(const bg_wall_contact *w, bg_tensor *el, bg_tensor *dis, bg_tensor *tan);

/* The walls' part of a sample's stresses (in total too), energy and
 * dissipation: each contact's branch times its force, per area L^2 as the
 * pairs' (a channel's own stress is its profile's, bg_observe_layers),
 * with friction their springs' energy and slide loss; and their power in
 * W: the top wall's, sum f . (U, V) over its contacts (f the force on the
 * disk: the part of f . v that no contact's energy or dissipation takes).
 * With gravity's (bg_gravity_power, which stress.c adds), dE/dt = W - D
 * between walls, E = E_kin + E_el, as in the box. */
void bg_walls_observe(const bg_system *s, bg_sample *out);

/* The hooks (hooks.c): the walls' forces, after the force loop; the top
 * wall's motion, at the drift. */
extern const bg_hook bg_walls_forces;
extern const bg_hook bg_walls_motion;

#endif
