/* collide.h — one isolated head-on collision of two disks, the exact check
 * of the contact law (Sec. II A).
 *
 * For a harmonic contact the overlap obeys a damped oscillator with
 * omega0^2 = k_e / (d_ij^2 m_ij) and damping k_d / (2 m_ij); the disks part
 * when the overlap returns to zero, after tau = pi / omega, with
 *   e = exp[-pi / sqrt(4 (m_ij/m0) (d_s/d_ij)^2 Q^2 - 1)],
 * and e = 0 (they never part) below the critical Q. */
#ifndef BG_COLLIDE_H
#define BG_COLLIDE_H

#include <bagnold/status.h>
#include <stddef.h>

typedef struct bg_collision {
    double e;         /* coefficient of restitution, 0 if they never part */
    double duration;  /* time in contact; INFINITY if they never part */
} bg_collision;

/* The most steps one collision may take: a Q or dt that needs more is
 * refused (BG_EINVAL) rather than run for hours. */
#define BG_COLLIDE_MAX_STEPS 1e8

/* Simulates a head-on collision of a disk of diameter d1 with one of
 * diameter d2 (d_s = 1 units) at collision elasticity Q, with step dt
 * (0: the default for Q), elastic exponent alpha, through the same force
 * loop and integrator as a sheared system. The contact's start and end
 * are located between steps by linear interpolation of the overlap. */
bg_status bg_collide(double d1, double d2, double Q, double dt, double alpha,
                     bg_collision *out, char *msg, size_t len);

/* The exact harmonic results above (alpha = 2). */
double bg_collide_restitution(double d1, double d2, double Q);
double bg_collide_duration(double d1, double d2, double Q);

#endif
