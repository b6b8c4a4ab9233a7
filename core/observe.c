/* observe.c — pressure tensors, energies, dissipation and contacts from one
 * pass over the Verlet list (formulas in observe.h). */
#include "observe.h"

void bg_observe(const bg_system *s, bg_sample *out)
{
    const double L2 = s->box.L * s->box.L, rate = s->params.rate;
    const double kd = s->kd, alpha = s->params.alpha;
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, rate, sx, sy, svx);
    bg_tensor el = {0, 0, 0}, dis = {0, 0, 0}, kin = {0, 0, 0};
    double E_el = 0.0, E_kin = 0.0, D = 0.0;
    int64_t contacts = 0;

    for (int i = 0; i < s->N; i++) {
        const double dvx = s->vx[i] - rate * s->y[i], dvy = s->vy[i];
        kin.xx += s->mass[i] * dvx * dvx;
        kin.xy += s->mass[i] * dvx * dvy;
        kin.yy += s->mass[i] * dvy * dvy;
        for (int32_t k = s->nb.start[i]; k < s->nb.start[i + 1]; k++) {
            const int32_t j = s->nb.j[k];
            const int c = s->nb.image[k];
            const double dx = s->x[i] - s->x[j] + sx[c], dy = s->y[i] - s->y[j] + sy[c];
            const double dij = s->rad[i] + s->rad[j], r2 = dx * dx + dy * dy;
            if (r2 >= dij * dij)
                continue;
            const double r = sqrt(r2), nx = dx / r, ny = dy / r;
            const double overlap = 1.0 - r / dij;
            const double fel = bg_elastic_force(alpha, overlap, dij);
            const double vn = (s->vx[i] - s->vx[j] + svx[c]) * nx + (s->vy[i] - s->vy[j]) * ny;
            const double fdis = -kd * vn;
            /* f (x) r with f = f_n r_hat: f_n r (r_hat (x) r_hat) */
            el.xx += fel * r * nx * nx;
            el.xy += fel * r * nx * ny;
            el.yy += fel * r * ny * ny;
            dis.xx += fdis * r * nx * nx;
            dis.xy += fdis * r * nx * ny;
            dis.yy += fdis * r * ny * ny;
            E_el += bg_elastic_energy(alpha, overlap);
            D += kd * vn * vn;
            contacts++;
        }
    }
    el.xx /= L2; el.xy /= L2; el.yy /= L2;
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
    out->E_el = E_el;
    out->E_kin = E_kin;
    out->D = D;
    out->W = bg_tensor_shear(out->total) * rate * L2;
    out->contacts = contacts;
    out->Z = 2.0 * (double)contacts / s->N;
}
