/* contact.h — the force law between two disks in contact (Sec. II A).
 *
 * With r = |r_i - r_j| < d_ij = (d_i + d_j)/2 and the overlap ratio
 * xi = 1 - r/d_ij, disk i feels from j
 *   elastic:     f_el  = (k_e/d_ij) xi^(alpha-1) r_hat,  V = (k_e/alpha) xi^alpha
 *   dissipative: f_dis = -k_d [(v_i - v_j) . r_hat] r_hat        (CD_n)
 * with k_e = 1 in bagnold's units. The elastic law is fixed by alpha
 * (2: harmonic, 5/2: Hertzian); the dissipation law is a method table, so
 * another law plugs in beside CD_n without touching the force loop. */
#ifndef BG_CONTACT_H
#define BG_CONTACT_H

#include <math.h>

/* Magnitude of the elastic force divided by nothing: k_e xi^(alpha-1) / d_ij. */
static inline double bg_elastic_force(double alpha, double xi, double dij)
{
    return (alpha == 2.0 ? xi : pow(xi, alpha - 1.0)) / dij;
}

/* Elastic energy of one contact, (1/alpha) xi^alpha. */
static inline double bg_elastic_energy(double alpha, double xi)
{
    return (alpha == 2.0 ? xi * xi : pow(xi, alpha)) / alpha;
}

/* A dissipation law. */
typedef struct bg_dissipation_type {
    const char *name;     /* short name, as in the literature ("CD_n") */
    const char *summary;  /* one line for humans */
    /* The normal dashpot constant k_d between disks in contact for
     * collision elasticity Q (0 for a law without a pair dashpot). */
    double (*pair_damping)(double Q);
} bg_dissipation_type;

/* Normal contact dissipation: k_d = 1/Q, none for Q = inf. */
extern const bg_dissipation_type bg_dissipation_cdn;

#endif
