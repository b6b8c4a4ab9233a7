/* observe.h — instantaneous observables of a configuration (Sec. II B).
 *
 * Pressure tensors per unit area, in units of m0 / tau_e^2:
 *   p_el  = (1/L^2) sum_{i<j} f_el_ij (x) r_ij
 *   p_dis = (1/L^2) sum_{i<j} f_dis_ij (x) r_ij
 *   p_kin = (1/L^2) sum_i m_i dv_i (x) dv_i,  dv = v - rate y x_hat
 * p = (p_xx + p_yy)/2, sigma = -p_xy. A tangential dashpot (CD_t) makes
 * p_dis asymmetric: its xy is sum f_x r_y, the part the shear works
 * against. RD_0's drag acts on single disks and adds no pair stress;
 * overdamped disks are massless (p_kin = 0). Energies: E_el = sum V_ij,
 * E_kin = sum m dv^2 / 2; T_g = (1/2N) sum m dv^2, the temperature per
 * degree of freedom, so that p_kin = n T_g with n = N/L^2 as the paper
 * uses it (its Eq. for T_g omits the 1/2 of two dimensions). Dissipation
 * rate D: what the law dissipates, sum_contacts k_d (v_ij . r_hat)^2 for
 * the paper's CD_n, plus k_t |v_t|^2 for CD_t, and sum_i k_b |dv_i|^2 for
 * RD_0; shear work rate W = sigma rate L^2; in steady state <W> = <D>,
 * since d(E_el + E_kin)/dt = W - D exactly. Z = 2 contacts / N.
 *
 * With friction (friction.h) the tangential springs f_t = -k_t xi make a
 * fourth part, p_tan = (1/L^2) sum f_t (x) r_ij, elastic and tangential,
 * beside p_el (elastic normal), p_dis and p_kin; total holds all four.
 * Like CD_t's dashpot it is asymmetric, and kept so: its xy is
 * sum f_t,x r_y, the part the shear works against (W = sigma rate L^2
 * needs that one), and its yx (sum f_t,y r_x) is not reported: the disks'
 * spins take up the difference (sum of the torques). E_kin then includes
 * the rotational sum I w^2 / 2 (E_rot, in the lab frame), E_el the
 * springs' sum k_t xi^2 / 2 (E_tan), and D the sliding contacts' loss
 * (D_slide, the energy the Coulomb limit took at the last step over dt),
 * so that d(E_el + E_kin)/dt = W - D still holds; each is also apart.
 *
 * Computed on demand only: the stepping loop pays nothing for them. */
#ifndef BG_OBSERVE_H
#define BG_OBSERVE_H

#include <bagnold/system.h>

#define BG_CLUSTER_CLASSES 5  /* cluster sizes 1, 2, 3-4, 5-9, >= 10 */

typedef struct bg_tensor {
    double xx, xy, yy;
} bg_tensor;

typedef struct bg_sample {
    double time, strain;
    bg_tensor el, dis, kin, total;
    double E_el, E_kin, Tg;
    double D, W;
    bg_tensor tan;   /* friction's springs (0 without): in total, not in el */
    double E_rot, E_tan, D_slide;  /* friction's parts of E_kin, E_el and D */
    int64_t contacts;
    /* clusters of touching disks (core/measure/clusters.c): the fractions of the
     * disks in clusters of 1, 2, 3-4, 5-9 and >= 10 disks, the largest's size */
    double cluster[BG_CLUSTER_CLASSES];
    double largest;
    double Z;
    double phi;      /* packing fraction now (a barostat moves it) */
    double W_box;    /* the barostat's work on the disks so far (barostat.h) */
} bg_sample;

/* Observes s now, with its current velocities. */
void bg_observe(const bg_system *s, bg_sample *out);

/* Pressure (xx + yy)/2, shear stress -xy, anisotropy (xx - yy)/2. */
static inline double bg_tensor_pressure(bg_tensor t) { return 0.5 * (t.xx + t.yy); }
static inline double bg_tensor_shear(bg_tensor t) { return -t.xy; }
static inline double bg_tensor_anisotropy(bg_tensor t) { return 0.5 * (t.xx - t.yy); }

#endif
