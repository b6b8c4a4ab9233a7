/* params.h — the physical and numerical parameters of one sheared system.
 *
 * Units (Sec. II C of Vågberg, Olsson & Teitel 2017): the small diameter
 * d_s = 1, the mass m0 = rho0 d_s^2 / 2 = 1 and the elastic time
 * tau_e = sqrt(m0 d_s^2 / k_e) = 1, so k_e = 1 and k_d = 1/Q. */
#ifndef BG_PARAMS_H
#define BG_PARAMS_H

#include <stddef.h>
#include <stdint.h>
#include <bagnold/status.h>

#define BG_PI 3.14159265358979323846

/* The dissipation laws (contact.h has their forces and the table of
 * laws, one row each): */
typedef enum bg_law {
    BG_CDN = 0,  /* the paper's: a normal dashpot between disks in contact, k_d = 1/Q */
    BG_CDT,      /* a dashpot on the full relative velocity of disks in contact, k_d = 1/Q */
    BG_RD0,      /* each disk dragged against the affine flow at its position, k_b = 1/Q */
    BG_LAW_COUNT /* the number of laws, not a law: a new law goes just above */
} bg_law;

/* The tangential spring's stiffness with friction (contact.h has the table
 * of these laws, one row each): constant, Cundall and Strack's linear
 * spring; or Mindlin's, following the normal law's stiffness as the
 * overlap changes (for Hertz, alpha = 5/2, as sqrt(xi)). */
typedef enum bg_tangential {
    BG_TANGENTIAL_LINEAR = 0,
    BG_TANGENTIAL_MINDLIN,
    BG_TANGENTIAL_COUNT  /* the number of laws, not one */
} bg_tangential;

/* The equations of motion: Newton's, or the massless limit of RD_0
 * (Durian's bubble model), k_d (v_i - rate y_i x) = F_i, stepped by Euler
 * (the table of dynamics, one row each, is the engine's dynamics.h). */
typedef enum bg_dynamics {
    BG_INERTIAL = 0,
    BG_OVERDAMPED,
    BG_DYNAMICS_COUNT  /* the number of dynamics, not one */
} bg_dynamics;

/* Walls (walls.h): none, the Lees-Edwards box of the paper; a flat wall
 * below and above, each a plane the disks touch with their own contact
 * law; or rough ones, each a row of glued disks. */
typedef enum bg_walls {
    BG_WALLS_NONE = 0,
    BG_WALLS_FLAT,
    BG_WALLS_ROUGH,
    BG_WALLS_COUNT  /* the number of kinds, not one */
} bg_walls;

/* What bounds the disks from above, with walls: a wall, or nothing (a
 * free surface, under gravity). */
typedef enum bg_wall_top {
    BG_TOP_WALL = 0,
    BG_TOP_NONE,
    BG_TOP_COUNT  /* the number of kinds, not one */
} bg_wall_top;

/* The rule that derives the step when dt = 0: the paper's heuristic, or
 * the accurate step of timestep.c (CD_n, alpha = 2, inertial only). */
typedef enum bg_dt_rule { BG_DT_PAPER = 0, BG_DT_ACCURATE } bg_dt_rule;

/* How the disks' diameters are chosen (mixture.c): the paper's bidisperse
 * 1 and ratio, half each; a discrete mixture of sizes in number fractions;
 * or a continuous polydispersity of mean diameter 1. */
typedef enum bg_size_rule {
    BG_SIZES_RATIO = 0,   /* the paper's: half d = 1, half d = ratio */
    BG_SIZES_DISCRETE,    /* diameters size[k] in number fractions fraction[k] */
    BG_SIZES_FLAT,        /* d uniform in [1 - sqrt(3) w, 1 + sqrt(3) w] */
    BG_SIZES_LOGNORMAL,   /* ln d normal, mean d 1 and std w, cut at 3 of its std */
    BG_SIZE_RULE_COUNT    /* the number of rules, not one */
} bg_size_rule;

#define BG_MIXTURE_SIZES 16  /* the most sizes of a discrete mixture */

typedef struct bg_mixture {
    bg_size_rule rule;                /* default BG_SIZES_RATIO: the fields below unused */
    int count;                        /* BG_SIZES_DISCRETE: the number of sizes */
    double size[BG_MIXTURE_SIZES];    /* their diameters, > 0 */
    double fraction[BG_MIXTURE_SIZES];/* their number fractions, summing to 1 */
    double width;                     /* flat, lognormal: std(d) / mean(d) */
} bg_mixture;

typedef struct bg_params {
    int N;          /* number of disks: even, half small and half big (the ratio rule) */
    double phi;     /* packing fraction, sets the box side L */
    double ratio;   /* d_b / d_s (default 1.4); or the sizes of mixture, below */
    double alpha;   /* elastic exponent, V = (1/alpha)(1 - r/d)^alpha, > 1 (default 2) */
    double Q;       /* collision elasticity tau_d / tau_e; INFINITY: no dissipation */
    double rate;    /* strain rate gamma-dot, >= 0 (default 0) */
    double dt;      /* time step; 0 derives it from Q (bg_params_default_dt) */
    double skin;    /* Verlet-list skin in units of d_s (default 0.3) */
    uint64_t seed;  /* seed of the random start (default 1) */
    bg_law law;     /* the dissipation law (default BG_CDN, the paper's) */
    bg_dynamics dynamics;  /* default BG_INERTIAL; BG_OVERDAMPED needs BG_RD0 */
    double pressure;       /* > 0: the box side follows the pressure to this mean
                            * (barostat.h), and phi with it; 0: constant volume */
    double pressure_time;  /* the barostat's relaxation time; 0: 10 / rate */
    bg_dt_rule dt_rule;    /* how dt = 0 derives the step (default BG_DT_PAPER) */
    /* Cundall-Strack friction (friction.h): the Coulomb coefficient mu
     * (0: frictionless, the paper's model, bit for bit) and the tangential
     * spring's stiffness relative to the normal one, k_t = kt k_e / d_ij^2
     * (default 1/3: for disks, I = m r^2 / 2, the tangential oscillation
     * of a sticking pair then has the normal one's period) */
    double friction_mu;
    double friction_stiffness;
    /* the disks' sizes (default: the ratio rule, as ever); last, so that the
     * fields above keep their offsets, and the hot loops their encodings */
    bg_mixture mixture;
    /* a constant pull-off force F_c between disks in contact (contact.h),
     * the same for every pair; 0: none, the paper's model bit for bit.
     * After the mixture, so that every field above keeps its offset */
    double cohesion;
    /* friction's rolling resistance (friction.h): a spring on the contact's
     * rolling displacement, k_r = friction_rolling_stiffness k_e / d_ij^2,
     * held to |f_r| <= friction_rolling |f_n| (0: none, as before), its
     * torque R_ij f_r on the disks' relative rotation */
    double friction_rolling;
    double friction_rolling_stiffness;
    bg_tangential friction_tangential;  /* the tangential spring's law (default linear) */
    /* gravity (gravity.h): every disk accelerated by g at gravity_angle
     * degrees from -y towards +x, (g sin a, -g cos a); 0: none */
    double gravity_g;
    double gravity_angle;
    /* walls (walls.h), in a box not sheared (rate 0): the bottom one at
     * rest, the top one moving along x at walls_velocity, or with
     * walls_shear_stress > 0 at the velocity that stress drives; with
     * walls_pressure > 0 its height follows that normal stress, its motion
     * damped in walls_time (0: 10 tau_e); walls_mass the top wall's (0: its
     * layer's of glued disks, pi/2 L d_w); walls_diameter d_w the glued
     * disks' */
    bg_walls walls;
    bg_wall_top walls_top;
    double walls_velocity;
    double walls_pressure;
    double walls_shear_stress;
    double walls_time;
    double walls_mass;
    double walls_diameter;
    double walls_hold;  /* until this time a driven top wall holds still (walls.h) */
    double walls_spacing;  /* a rough wall's glued disks' spacing (0: d_w, touching) */
} bg_params;

/* The default tangential stiffness, relative to the normal one. */
#define BG_FRICTION_KT (1.0 / 3.0)

/* Fills in the defaults: N = 0 and phi = 0, which the caller must set,
 * ratio 1.4, alpha 2, Q 1, rate 0, dt 0 (derived), skin 0.3, seed 1, CD_n,
 * inertial, constant volume, no friction (mu 0, kt BG_FRICTION_KT). */
void bg_params_init(bg_params *p);

#define BG_MIN_RATE 1e-100  /* a smaller strain rate leaves B = p / rate^2 no digits */

/* Checks every field. On failure returns BG_EINVAL and writes a message
 * naming the parameter and its allowed range into msg (of size len). */
bg_status bg_params_check(const bg_params *p, char *msg, size_t len);

/* The paper's heuristic step, min(0.5/Q, 0.1, 0.2 Q) tau_e; for Q = inf
 * there is none and it returns 0. */
double bg_params_default_dt(double Q);

/* The largest step bagnold lets a user choose without asking: a quarter
 * of 2 / lambda, where lambda = gamma/2 + sqrt(gamma^2/4 + omega0^2) is
 * the fastest rate of the stiffest contact (two small disks, or two of a
 * mixture's smallest, spring plus dashpot, the stiffness at the largest
 * overlap for alpha > 2), beyond
 * which an explicit step goes unstable. Closer to that bound the physics
 * is already wrong (at Q = 1 and dt = 0.7, D is 3.8 times W). The paper's
 * default step stays below it for every Q. */
double bg_params_safe_dt(const bg_params *p);

/* The accurate step (timestep.c): the largest at which a head-on collision
 * of each pair type (of a discrete mixture: of its sizes; of a
 * polydispersity: of 33 sizes over its range) has its mean 1 - e within 1%
 * and its duration within 0.5% of the exact values, at most the safe step
 * and 0.2 Q; 0 where it is not derived (Q = inf, a law other than CD_n,
 * alpha != 2, overdamped, cohesion, a polydispersity near critical damping). */
double bg_params_accurate_dt(const bg_params *p);

/* For a polydispersity: the window [lo, hi] of Q where some pair of its
 * range is near critical damping and no accurate step is derived, and
 * whether p->Q lies in it (0 for other size rules). */
int bg_params_accurate_window(const bg_params *p, double *lo, double *hi);

/* The step a system with these parameters integrates with: dt if set,
 * else the rule's for Q (0 when neither exists; a mixture's paper step
 * times min(1, d_min^2), mixture.c); overdamped, 0.1 tau_0 (times the same),
 * the relaxation time tau_0 = k_d d_s^2 / k_e = 1/Q. */
double bg_params_step(const bg_params *p);

/* The rule behind the step, as runs record it: "paper" or "accurate", or
 * "given" for a step set by hand; and back (-1 for an unknown name; only
 * the rules, not "given"). */
const char *bg_params_dt_rule_name(const bg_params *p);
int bg_dt_rule_from_name(const char *name);

/* The law's and the dynamics' names ("CD_n", "CD_t", "RD_0"; "inertial",
 * "overdamped"), and back, a law also without its underscore ("CDn"):
 * -1 for an unknown name. */
const char *bg_law_name(bg_law law);
int bg_law_from_name(const char *name);
const char *bg_dynamics_name(bg_dynamics d);
int bg_dynamics_from_name(const char *name);

/* Every name that bg_law_from_name (bg_dynamics_from_name) accepts, for a
 * message: "CDn, CDt, RD0 (or CD_n, CD_t, RD_0)" ("inertial, overdamped"),
 * from the tables, into buf of size len; returns buf. */
const char *bg_law_names(char *buf, size_t len);
const char *bg_dynamics_names(char *buf, size_t len);

/* Box side for N disks of diameters 1 and ratio at packing fraction phi:
 * phi = (pi N / 2 L^2) [(1/2)^2 + (ratio/2)^2]. */
double bg_params_box_side(int N, double ratio, double phi);

/* The mixture's text, as files, run names and tables record it:
 * "1:0.5,1.4:0.5" (size:fraction, in the order given), "flat:0.2" or
 * "lognormal:0.2", each number with `digits` significant digits (17
 * reads back exactly); "" for the ratio rule. Into buf of size len;
 * returns buf. */
const char *bg_mixture_format(const bg_mixture *m, int digits, char *buf, size_t len);

/* The text of bg_mixture_format back into m ("" is the ratio rule); BG_EINVAL
 * with a message naming the problem for a text that is none. Checks the
 * form only: bg_params_check checks the values. */
bg_status bg_mixture_parse(const char *text, bg_mixture *m, char *msg, size_t len);

/* The polydispersity's distribution by name ("flat", "lognormal"), and
 * back; -1 for an unknown name. */
const char *bg_size_rule_name(bg_size_rule rule);
int bg_size_rule_from_name(const char *name);

/* The smallest and largest diameter the mixture can give (ratio: 1 and
 * ratio; a polydispersity: the ends of its distribution). */
void bg_mixture_range(const bg_params *p, double *d_min, double *d_max);

/* The barostat's relaxation time: pressure_time, or 10 strain units. */
double bg_params_pressure_time(const bg_params *p);

#endif
