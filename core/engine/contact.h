/* contact.h — the force law between two disks, written once (Sec. II A):
 * the evaluator that the force loop (forces.c), the observables
 * (stress.c), the contact bookkeeping (system.c, near.c) and the
 * pictures all call, and the table of laws.
 *
 * Disks i and j with separation r_ij = r_i - r_j (r = |r_ij|) touch when
 * r < d_ij = (d_i + d_j)/2. With the overlap ratio xi = 1 - r/d_ij,
 * r_hat = r_ij / r and v_ij = v_i - v_j = v_n r_hat + v_t, disk i feels
 * from j
 *   elastic:     f_el  = (k_e/d_ij) xi^(alpha-1) r_hat,  V = (k_e/alpha) xi^alpha
 *   dissipative: f_dis = -k_d v_n r_hat - k_t v_t
 * with k_e = 1 in bagnold's units, and the pair dissipates
 * k_d v_n^2 + k_t |v_t|^2. The elastic part is fixed by alpha (2: harmonic,
 * 5/2: Hertzian); the dissipation law's row in the table (contact.c)
 * gives the dashpots: CD_n (the paper's) k_d = 1/Q, k_t = 0; CD_t
 * k_d = k_t = 1/Q, a dashpot on the whole v_ij; RD_0 none between disks,
 * but a drag on each disk against the affine flow at its position,
 * f_i = -k_b (v_i - rate y_i x_hat), k_b = 1/Q (forces.c adds it).
 *
 * Cohesion (params.h's cohesion F_c > 0) pulls touching disks together
 * with a constant force, as Derjaguin, Muller and Toporov's model (J.
 * Colloid Interface Sci. 53, 314 (1975)) does for Hertzian spheres, where
 * F_c = 4 pi gamma R_ij (LAMMPS' pair granular dmt): here the same F_c for
 * every pair. It is conservative, a part of the elastic force and its
 * energy:
 *   f_el = [(k_e/d_ij) xi^(alpha-1) - F_c] r_hat,  V = (k_e/alpha) xi^alpha - F_c d_ij xi,
 * V continuous where the disks meet (xi = 0) and the force not: the pull
 * switches on within a step. Disks apart feel nothing (no range beyond
 * contact), so a pair at rest in contact sits at the overlap where the two
 * balance, xi^(alpha-1) = F_c d_ij, and a slow one sticks.
 * Every function is inline: in the force loop `harmonic` is a
 * compile-time constant, so the loop over harmonic contacts carries no
 * pow(); with k_t = 0 there is no tangential term. */
#ifndef BG_CONTACT_H
#define BG_CONTACT_H

#include <math.h>
#include <bagnold/params.h>

/* The contact test: whether a pair at squared distance r2 touches. */
static inline int bg_touching(double r2, double dij2)
{
    return r2 < dij2;
}

/* Magnitude of the elastic force, k_e xi^(alpha-1) / d_ij (the harmonic
 * one from 1/d_ij, which the loop has at hand). */
static inline double bg_elastic_force(double alpha, double xi, double dij, double inv_d,
                                      const int harmonic)
{
    return harmonic ? xi * inv_d : pow(xi, alpha - 1.0) / dij;
}

/* Elastic energy of one contact, (1/alpha) xi^alpha - F_c d_ij xi (cohesion
 * F_c, above). */
static inline double bg_elastic_energy(double alpha, double xi, double dij, double cohesion,
                                       const int harmonic)
{
    return (harmonic ? xi * xi * 0.5 : pow(xi, alpha) / alpha) - cohesion * dij * xi;
}

/* One touching pair, evaluated: the unit normal, the parts of the normal
 * force on i (f_el + f_dis, along r_hat), the tangential dashpot's force
 * on i and the normal relative velocity. */
typedef struct bg_contact {
    double nx, ny;  /* r_hat */
    double r;       /* |r_ij| */
    double xi;      /* overlap ratio 1 - r/d_ij */
    double fel;     /* elastic force magnitude (repulsive > 0), cohesion's pull in it */
    double fdis;    /* normal dissipative force magnitude, -k_d v_n */
    double ftx, fty;  /* tangential dissipative force on i, -k_t v_t */
    double vn;      /* (v_i - v_j) . r_hat */
} bg_contact;

/* The tangential dashpot's force on i, -k_t v_t, into c (zero for k_t = 0). */
static inline void bg_contact_tangential(bg_contact *c, double kt, double dvx, double dvy)
{
    c->ftx = -kt * (dvx - c->vn * c->nx);
    c->fty = -kt * (dvy - c->vn * c->ny);
}

/* The pair at separation (dx, dy), r2 = dx^2 + dy^2, with relative velocity
 * (dvx, dvy), size d_ij and 1/d_ij, elastic exponent alpha and dashpots
 * kd (normal) and kt (tangential), and the pull-off force `cohesion` (0 for
 * none, which leaves f_el's bits as they were). One division, 1/r: divisions are the
 * force loop's slowest instructions. The force loop skips the tangential
 * part where k_t = 0 (a branch that always goes one way). */
static inline bg_contact bg_contact_eval(double r2, double dij, double inv_d, double dx,
                                         double dy, double dvx, double dvy, double alpha,
                                         double kd, double kt, double cohesion,
                                         const int harmonic)
{
    bg_contact c;
    c.r = sqrt(r2);
    const double inv_r = 1.0 / c.r;
    c.nx = dx * inv_r;
    c.ny = dy * inv_r;
    c.xi = 1.0 - c.r * inv_d;
    c.fel = bg_elastic_force(alpha, c.xi, dij, inv_d, harmonic) - cohesion;
    c.vn = dvx * c.nx + dvy * c.ny;
    c.fdis = -kd * c.vn;
    c.ftx = c.fty = 0.0;
    if (kt != 0.0)
        bg_contact_tangential(&c, kt, dvx, dvy);
    return c;
}

/* The rate at which the pair's dashpots dissipate energy,
 * k_d v_n^2 + k_t |v_t|^2 (the second is -f_t . v_t). */
static inline double bg_contact_dissipation(const bg_contact *c, double kd, double dvx,
                                            double dvy)
{
    return kd * c->vn * c->vn - (c->ftx * (dvx - c->vn * c->nx) + c->fty * (dvy - c->vn * c->ny));
}

/* RD_0's drag on a disk moving at u against the affine flow, -k_b u, and
 * the rate k_b |u|^2 at which it dissipates (overdamped.c solves the same
 * law for u, u = F / k_b). */
static inline void bg_flow_drag(double kb, double ux, double uy, double *fx, double *fy)
{
    *fx = -kb * ux;
    *fy = -kb * uy;
}

static inline double bg_flow_dissipation(double kb, double ux, double uy)
{
    return kb * (ux * ux + uy * uy);
}

/* A dissipation law: a row of the table of laws (contact.c), indexed by
 * bg_law (params.h). The row is everything special about the law: the
 * code that parses names (params.c, lua/lsystem.c), checks parameters,
 * derives the step and sets a system's dashpots loops over the table.
 * Each damping constant is a function of Q (0 for none).
 *
 * Adding a law of today's shape (pair dashpots k_d, k_t and a drag k_b):
 *   1. an enum value in bg_law (include/bagnold/params.h), just above
 *      BG_LAW_COUNT, so that the values before it stay as they are;
 *   2. its row in bg_dissipation_laws (contact.c): name, alias, summary,
 *      the three damping constants, drag, damped_mass, accurate_dt;
 *   3. its tests (tests/unit/test_laws.c, tests/lua/test_laws.lua) and a
 *      line in doc/ARCHITECTURE.md and the README's list of laws.
 * No other file changes: the force loop, the observables, the safe step,
 * the store and the Lua binding all read the row. A law of a new shape (a
 * force that is not one of these three) also needs a term in the
 * evaluator above and in the loops that call it (forces.c, stress.c). */
typedef struct bg_dissipation_type {
    const char *name;     /* short name, as in the literature ("CD_n") */
    const char *alias;    /* also accepted, as scripts write it ("CDn") */
    const char *summary;  /* one line for humans */
    double (*normal_damping)(double Q);      /* k_d, between disks in contact */
    double (*tangential_damping)(double Q);  /* k_t, between disks in contact */
    double (*flow_damping)(double Q);        /* k_b, of each disk against the flow */
    int drag;             /* 1: a drag against the flow, which a massless
                           * dynamics solves for the velocity (dynamics.h) */
    double damped_mass;   /* the mass the safe step's damping acts on, in
                           * reduced masses of two small disks: 1 for a pair's
                           * dashpot, 2 for a small disk's own drag (params.c) */
    int accurate_dt;      /* 1: the accurate step (timestep.c) is calibrated for it */
} bg_dissipation_type;

/* The table of laws, one row per bg_law; its first row, CD_n (k_d = 1/Q,
 * none for Q = inf), is the paper's and the default. */
extern const bg_dissipation_type bg_dissipation_laws[BG_LAW_COUNT];

/* A tangential spring's law (friction.h): a row of the table of them
 * (contact.c), indexed by bg_tangential. Its stiffness is friction's
 * stiffness k_e / d_ij^2 times the law's factor at overlap xi. */
typedef struct bg_tangential_type {
    const char *name;     /* as scripts and records give it ("mindlin") */
    const char *summary;  /* one line for humans */
    int follows_overlap;  /* 1: the factor is the normal law's stiffness, (alpha-1) xi^(alpha-2) */
} bg_tangential_type;

extern const bg_tangential_type bg_tangential_laws[BG_TANGENTIAL_COUNT];

/* The factor of tangential law `follows` at overlap xi: 1 for a linear
 * spring and for any law on the harmonic one (its stiffness is constant),
 * (alpha - 1) xi^(alpha - 2) for Mindlin's on another (0 before touching). */
static inline double bg_tangential_factor(int follows, double alpha, double xi, const int harmonic)
{
    if (!follows || harmonic)
        return 1.0;
    return xi > 0.0 ? (alpha - 1.0) * pow(xi, alpha - 2.0) : 0.0;
}

#endif
