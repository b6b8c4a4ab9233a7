/* stress.c — pressure tensors, energies, dissipation and contacts from one
 * pass over the Verlet list (formulas in observe.h): bg_observe_stress,
 * the engine's, since the barostat reads the pressure at its steps; the
 * measurement's bg_observe (observe.c) adds the clusters to it. And the
 * barostat's work not yet booked, which both need. */
#include "stress.h"

#include "dynamics.h"
#include "friction.h"
#include "gravity.h"
#include "walls.h"
#include <bagnold/observe.h>

void bg_observe_stress(const bg_system *s, bg_sample *out)
{
    const double L2 = s->box.L * s->box.L, rate = s->params.rate;
    const double kd = s->kd, kt = s->kt, kb = s->kb, alpha = s->params.alpha;
    const double cohesion = s->params.cohesion;
    const int massless = s->motion->massless;
    const int harmonic = alpha == 2.0;
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, rate, sx, sy, svx);
    bg_tensor el = {0, 0, 0}, dis = {0, 0, 0}, kin = {0, 0, 0}, tan = {0, 0, 0};
    double E_el = 0.0, E_kin = 0.0, D = 0.0, E_rot = 0.0, E_tan = 0.0, slip = 0.0;
    const bg_neighbors *nb = &s->nb;
    int64_t contacts = 0;

    for (int i = 0; i < s->N; i++) {
        const double ux = s->vx[i] - rate * s->y[i], uy = s->vy[i];  /* against the flow */
        if (!massless) {
            kin.xx += s->mass[i] * ux * ux;
            kin.xy += s->mass[i] * ux * uy;
            kin.yy += s->mass[i] * uy * uy;
        }
        D += bg_flow_dissipation(kb, ux, uy);  /* RD_0's drag */
        if (s->spin)  /* I w^2 / 2 */
            E_rot += 0.5 * s->w[i] * s->w[i] / s->inv_inertia[i];
        for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
            if (nb->history)  /* the loss of the last step, also where the contact opened */
                slip += nb->slip[k];
            const int32_t j = s->nb.j[k];
            const int c = s->nb.image[k];
            const double dx = s->x[i] - s->x[j] + sx[c], dy = s->y[i] - s->y[j] + sy[c];
            const double dij = s->rad[i] + s->rad[j], r2 = dx * dx + dy * dy;
            if (!bg_touching(r2, dij * dij))
                continue;
            const double dvx = s->vx[i] - s->vx[j] + svx[c], dvy = s->vy[i] - s->vy[j];
            const bg_contact f = bg_contact_eval(r2, dij, 1.0 / dij, dx, dy, dvx, dvy, alpha,
                                                 kd, kt, cohesion, harmonic);
            /* f (x) r with f = f_n r_hat: f_n r (r_hat (x) r_hat) */
            el.xx += f.fel * f.r * f.nx * f.nx;
            el.xy += f.fel * f.r * f.nx * f.ny;
            el.yy += f.fel * f.r * f.ny * f.ny;
            /* a tangential part makes r (x) f asymmetric: xy is r_y f_x, the
             * part that the shear works against (observe.h) */
            dis.xx += f.fdis * f.r * f.nx * f.nx + f.r * f.nx * f.ftx;
            dis.xy += f.fdis * f.r * f.nx * f.ny + f.r * f.ny * f.ftx;
            dis.yy += f.fdis * f.r * f.ny * f.ny + f.r * f.ny * f.fty;
            E_el += bg_elastic_energy(alpha, f.xi, dij, cohesion, harmonic);
            D += bg_contact_dissipation(&f, kd, dvx, dvy);
            contacts++;
            if (nb->history) {  /* the spring as the last step left it (friction.h) */
                const double ks = bg_friction_stiffness_at(s, 1.0 / dij, f.xi, harmonic);
                const double ftx = -ks * nb->xi_x[k], fty = -ks * nb->xi_y[k];
                tan.xx += ftx * dx;
                tan.xy += ftx * dy;
                tan.yy += fty * dy;
                E_tan += 0.5 * ks * (nb->xi_x[k] * nb->xi_x[k] + nb->xi_y[k] * nb->xi_y[k]);
                if (nb->roll[k] != 0.0)  /* the rolling spring's: a couple, no stress */
                    E_tan += 0.5 * bg_friction_stiffness(s->kroll, 1.0 / dij) * nb->roll[k]
                             * nb->roll[k];
            }
        }
    }
    el.xx /= L2; el.xy /= L2; el.yy /= L2;
    tan.xx /= L2; tan.xy /= L2; tan.yy /= L2;
    dis.xx /= L2; dis.xy /= L2; dis.yy /= L2;
    E_kin = 0.5 * (kin.xx + kin.yy);
    out->Tg = 0.5 * (kin.xx + kin.yy) / s->N;  /* per degree of freedom */
    kin.xx /= L2; kin.xy /= L2; kin.yy /= L2;

    out->time = s->time;
    out->strain = s->strain;
    out->el = el;
    out->dis = dis;
    out->kin = kin;
    out->total = (bg_tensor){el.xx + dis.xx + kin.xx, el.xy + dis.xy + kin.xy,
                             el.yy + dis.yy + kin.yy};
    out->tan = tan;
    out->E_rot = E_rot;
    out->E_tan = E_tan;
    out->D_slide = s->dt > 0.0 ? slip / s->dt : 0.0;
    out->E_el = E_el;
    out->E_kin = E_kin;
    out->D = D;
    if (s->spin) {  /* friction's parts in the sums (observe.h); without, as before */
        out->total.xx += tan.xx;
        out->total.xy += tan.xy;
        out->total.yy += tan.yy;
        out->E_el += E_tan;
        out->E_kin += E_rot;
        out->D += out->D_slide;
    }
    out->W = bg_tensor_shear(out->total) * rate * L2;
    if (s->params.walls != BG_WALLS_NONE)  /* their contacts' part and power (walls.h) */
        bg_walls_observe(s, out);
    if (s->params.gravity_g > 0.0)  /* its power in W (gravity.h) */
        out->W += bg_gravity_power(s);
    out->contacts = contacts;
    out->Z = 2.0 * (double)contacts / s->N;
    out->phi = s->params.phi;
    out->W_box = s->box_work + bg_stress_open_work(s, bg_tensor_pressure(el));
}

double bg_stress_open_work(const bg_system *s, double p_el)
{
    if (!(s->barostat_area > 0.0))
        return 0.0;
    return -0.5 * (s->barostat_p_el + p_el) * (s->box.L * s->box.L - s->barostat_area);
}
