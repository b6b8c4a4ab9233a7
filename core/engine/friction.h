/* friction.h — Cundall–Strack friction between disks in contact: a
 * tangential spring with a Coulomb limit, and the disks' rotation.
 *
 * Disk i of radius a_i has mass m_i, moment of inertia I_i = m_i a_i^2 / 2
 * and angular velocity w_i (counter-clockwise). For the pair (i, j) with
 * r_hat = r_ij / r and t_hat = z x r_hat = (-n_y, n_x), i's contact point
 * (at -a_i r_hat from its centre) moves against j's (at +a_j r_hat) at
 *   v_c = v_i - v_j - (a_i w_i + a_j w_j) t_hat,
 * and the spring's elongation xi (a length, in the tangent plane) follows
 * its tangential part over a step, xi <- R xi + (v_c - (v_c . r_hat) r_hat) dt:
 * R turns the xi of the last step into the tangent plane of this one,
 * keeping |xi| (a contact that rolls round its partner carries its spring
 * along). The force on i is
 *   f_t = -k_t xi,  k_t = kt k_e / d_ij^2   (kt: params' friction_stiffness),
 * the normal stiffness of the harmonic law times kt, and where
 * |f_t| > mu |f_n|, f_n the whole normal force (elastic and dashpot), xi
 * is shortened to |k_t xi| = mu |f_n|: the contact slides, and the
 * spring's energy beyond the limit, (|f_t|^2 - mu^2 f_n^2) / (2 k_t), is
 * dissipated, less (f_t - f_held) . m / 2 for the step's slide m (the
 * velocity Verlet kick gives the disks the work of the mean of the
 * force at the step's two ends, and the end's is the held one): what the
 * step's energy balance has the limit take, to O(dt^2), where the first
 * term alone is off by O(dt) (the pair's `slip`, D_slide = sum slip / dt).
 * The torques,
 * from f_t at the contact points, are
 *   tau_i = -a_i (r_hat x f_t),  tau_j = -a_j (r_hat x f_t).
 * For two disks the spring acts on the tangential reduced mass m_red / 3
 * (1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j = 3/m_red): a sticking pair
 * oscillates tangentially at sqrt(3 k_t / m_red), and kt = 1/3 (the
 * default) gives it the normal period. A contact that opens lets its
 * spring go, and the energy k_t xi^2 / 2 it held is dissipated too, the
 * pair's slip in that step: in discrete time a contact opens at a step
 * where f_n is not yet 0, so a sticking spring may still hold energy.
 *
 * The step (verlet.c): xi advances with the relative displacement of the
 * contact points, the mean of v(t) and the predicted v(t + dt) (which is
 * what moves the disks, v dt + a dt^2 / 2), in the one force evaluation of
 * the step; an evaluation that only recomputes accelerations (a change of
 * Q, rate or velocities) reads the springs as they are. Rotation is
 * integrated like translation: w(t+dt) = w + [alpha(t) + alpha(t+dt)] dt/2,
 * the dashpot seeing the predicted w + alpha dt.
 *
 * Rolling resistance (friction_rolling mu_r > 0; the spring-dashpot-
 * slider of LAMMPS' pair granular `rolling sds`, after Luding, Granular
 * Matter 10, 235 (2008), without its dashpot): the contact's rolling
 * velocity v_r = R_ij (w_i - w_j) t_hat, R_ij = a_i a_j / (a_i + a_j),
 * moves a second spring, psi along t_hat (in 2D a number), by the same
 * rule as xi in one dimension (bg_friction_spring, with its Coulomb
 * limit mu_r |f_n| and its losses), of stiffness k_r = kr k_e / d_ij^2
 * (kr: friction_rolling_stiffness). Its force f_r = -k_r psi acts on no
 * centre, only as a couple: torque R_ij f_r on i and -R_ij f_r on j. Its
 * energy k_r psi^2 / 2 is in E_el with the tangential springs'; a
 * contact that opens lets it go too.
 *
 * Where the springs live: in the Verlet list's payload (neighbors.h), one
 * per listed pair (i < j), beside the contact events' — the force loop
 * reaches it through the near list's pair index as it does those, a
 * pair's spring is written only by the thread that computes the pair
 * (forces.c), so threads change nothing, and a rebuild carries it over
 * with the contacts, keyed by the pair's disks through the reordering
 * (neighbors.c). Per-disk lists of partners would need the reorder to
 * rewrite them and a lookup per contact. */
#ifndef BG_FRICTION_H
#define BG_FRICTION_H

#include <math.h>
#include "contact.h"
#include "system_impl.h"

/* Pair (i, j)'s spring xi = (*xix, *xiy): turned into the tangent plane
 * of r_hat = (nx, ny) and, for dt > 0, advanced by the contact points'
 * relative velocity (vcx, vcy) over dt and held to the Coulomb limit
 * mu |fn|, with tangential stiffness ks. Gives the force on i, (ftx, fty),
 * and returns the energy the limit took (0 where the contact sticks).
 * With dt = 0, f_t = -ks xi as it is. */
static inline double bg_friction_spring(double nx, double ny, double fn, double ks, double mu,
                                        double vcx, double vcy, double dt, double *xix,
                                        double *xiy, double *ftx, double *fty)
{
    double x = *xix, y = *xiy;
    if (dt == 0.0) {
        *ftx = -ks * x;
        *fty = -ks * y;
        return 0.0;
    }
    const double along = x * nx + y * ny;
    if (along != 0.0) {  /* the contact turned: turn xi with it */
        const double m2 = x * x + y * y;
        x -= along * nx;
        y -= along * ny;
        const double p2 = x * x + y * y;
        const double keep = p2 > 0.0 ? sqrt(m2 / p2) : 0.0;
        x *= keep;
        y *= keep;
    }
    const double vn = vcx * nx + vcy * ny;
    const double mx = (vcx - vn * nx) * dt, my = (vcy - vn * ny) * dt;  /* the step's slide */
    x += mx;
    y += my;
    double fx = -ks * x, fy = -ks * y;
    const double f2 = fx * fx + fy * fy, limit = mu * fabs(fn);
    double loss = 0.0;
    if (f2 > limit * limit) {  /* sliding */
        const double shrink = limit / sqrt(f2);
        /* the spring's energy beyond the limit, and the work the disks do
         * not receive because the force at the step's end is the held
         * one, not the trial one: (f_trial - f_held) . m / 2 */
        loss = 0.5 * (f2 - limit * limit) / ks + 0.5 * (1.0 - shrink) * (fx * mx + fy * my);
        x *= shrink;
        y *= shrink;
        fx = -ks * x;
        fy = -ks * y;
    }
    *xix = x;
    *xiy = y;
    *ftx = fx;
    *fty = fy;
    return loss;
}

/* The tangential stiffness of a pair of size d_ij (1/d_ij given). */
static inline double bg_friction_stiffness(double ktan, double inv_d)
{
    return ktan * inv_d * inv_d;
}

/* s's tangential spring's stiffness for that pair at overlap xi, by its law
 * (contact.h: Mindlin's follows the normal law's, a linear one does not). */
static inline double bg_friction_stiffness_at(const bg_system *s, double inv_d, double xi,
                                              const int harmonic)
{
    return bg_friction_stiffness(s->ktan, inv_d)
           * bg_tangential_factor(s->tangential_follows, s->params.alpha, xi, harmonic);
}

/* r_hat x f_t, whose torque on i is -a_i times it and on j -a_j times it. */
static inline double bg_friction_lever(double nx, double ny, double ftx, double fty)
{
    return nx * fty - ny * ftx;
}

/* Gives s rotation (w = 0) and its neighbour list springs, when its
 * parameters ask for friction; s->mu and s->ktan from them. */
bg_status bg_friction_setup(bg_system *s);

/* The moments of inertia from the masses and radii. */
void bg_friction_inertia(bg_system *s);

/* The rotation's arrays of a copy c of s (c's own, copied from s's). */
bg_status bg_friction_copy(bg_system *c, const bg_system *s);

/* Frees the rotation's arrays (NULL-safe). */
void bg_friction_free(bg_system *s);

/* The spins' step (a hook at BG_HOOK_DRIFT, hooks.h), as verlet.c's pass
 * moves the disks: with the call's kick w(t+dt) = w + [alpha(t) +
 * alpha(t+dt)] dt/2, zeroing the torques it used; with its drift the
 * predicted w + alpha dt, which the step's force evaluation sees. */
extern const bg_hook bg_friction_spin_step;

#endif
