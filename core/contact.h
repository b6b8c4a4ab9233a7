/* contact.h — the force law between two disks, written once (Sec. II A):
 * the evaluator that the force loop (forces.c), the observables
 * (observe.c), the contact bookkeeping (system.c, near.c) and the
 * pictures all call, and the table of laws.
 *
 * Disks i and j with separation r_ij = r_i - r_j (r = |r_ij|) touch when
 * r < d_ij = (d_i + d_j)/2. With the overlap ratio xi = 1 - r/d_ij and
 * r_hat = r_ij / r, disk i feels from j
 *   elastic:     f_el  = (k_e/d_ij) xi^(alpha-1) r_hat,  V = (k_e/alpha) xi^alpha
 *   dissipative: f_dis = -k_d [(v_i - v_j) . r_hat] r_hat        (CD_n)
 * with k_e = 1 in bagnold's units, and dissipates k_d [(v_i - v_j) . r_hat]^2.
 * The elastic part is fixed by alpha (2: harmonic, 5/2: Hertzian); the
 * dissipation law's row in the table (contact.c) gives its dashpot k_d.
 * The evaluator below is CD_n's normal dashpot: a law of another form (a
 * tangential dashpot, a drag against the flow) adds its evaluator here
 * and its row there. Every function is inline: in the force
 * loop `harmonic` is a compile-time constant, so the loop over harmonic
 * contacts carries no pow(). */
#ifndef BG_CONTACT_H
#define BG_CONTACT_H

#include <math.h>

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

/* Elastic energy of one contact, (1/alpha) xi^alpha. */
static inline double bg_elastic_energy(double alpha, double xi, const int harmonic)
{
    return (harmonic ? xi * xi * 0.5 : pow(xi, alpha) / alpha);
}

/* One touching pair, evaluated: the unit normal, the parts of the normal
 * force on i (f_el + f_dis, along r_hat) and the normal relative velocity. */
typedef struct bg_contact {
    double nx, ny;  /* r_hat */
    double r;       /* |r_ij| */
    double xi;      /* overlap ratio 1 - r/d_ij */
    double fel;     /* elastic force magnitude (repulsive > 0) */
    double fdis;    /* dissipative force magnitude, -k_d v_n */
    double vn;      /* (v_i - v_j) . r_hat */
} bg_contact;

/* The pair at separation (dx, dy), r2 = dx^2 + dy^2, with relative velocity
 * (dvx, dvy), size d_ij and 1/d_ij, elastic exponent alpha and dashpot kd.
 * One division, 1/r: divisions are the force loop's slowest instructions. */
static inline bg_contact bg_contact_eval(double r2, double dij, double inv_d, double dx,
                                         double dy, double dvx, double dvy, double alpha,
                                         double kd, const int harmonic)
{
    bg_contact c;
    c.r = sqrt(r2);
    const double inv_r = 1.0 / c.r;
    c.nx = dx * inv_r;
    c.ny = dy * inv_r;
    c.xi = 1.0 - c.r * inv_d;
    c.fel = bg_elastic_force(alpha, c.xi, dij, inv_d, harmonic);
    c.vn = dvx * c.nx + dvy * c.ny;
    c.fdis = -kd * c.vn;
    return c;
}

/* The rate at which the pair's dashpot dissipates energy, k_d v_n^2. */
static inline double bg_contact_dissipation(const bg_contact *c, double kd)
{
    return kd * c->vn * c->vn;
}

/* A dissipation law: a row of the table of laws (contact.c). */
typedef struct bg_dissipation_type {
    const char *name;     /* short name, as in the literature ("CD_n") */
    const char *summary;  /* one line for humans */
    /* The normal dashpot constant k_d between disks in contact for
     * collision elasticity Q (0 for a law without a pair dashpot). */
    double (*pair_damping)(double Q);
} bg_dissipation_type;

/* The table of laws, ended by a row with name NULL; its first row, CD_n
 * (k_d = 1/Q, none for Q = inf), is the paper's and the default. */
extern const bg_dissipation_type bg_dissipation_laws[];
#define bg_dissipation_cdn (bg_dissipation_laws[0])

#endif
