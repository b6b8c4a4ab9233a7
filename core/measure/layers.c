/* layers.c — a configuration's profile across y (layers.h). */
#include <bagnold/layers.h>

#include <math.h>
#include <string.h>
#include "contact.h"
#include "friction.h"
#include "system_impl.h"
#include "walls.h"

typedef struct band {
    double y0, inv_dy, L;
    int n;
    bg_layer *out;
} band;

/* The layer of height y (wrapped into the box), or NULL outside the band. */
static bg_layer *layer_at(const band *b, double y)
{
    y -= b->L * floor(y / b->L + 0.5);
    const double u = (y - b->y0) * b->inv_dy;
    return u >= 0.0 && u < b->n ? &b->out[(int)u] : NULL;
}

/* The area of a disk of radius r below the height u from its centre. */
static double area_below(double r, double u)
{
    if (u <= -r)
        return 0.0;
    if (u >= r)
        return BG_PI * r * r;
    return r * r * acos(-u / r) + u * sqrt(r * r - u * u);
}

/* Spreads the area of a disk of radius r, centre y, over the layers it
 * crosses, each its slice's. */
static void spread_slices(const band *b, double y, double r)
{
    const double dy = 1.0 / b->inv_dy;
    int first = (int)floor((y - r - b->y0) * b->inv_dy), last = (int)floor((y + r - b->y0) * b->inv_dy);
    first = first < 0 ? 0 : first;
    last = last >= b->n ? b->n - 1 : last;
    for (int k = first; k <= last; k++) {
        const double lo = b->y0 + k * dy - y;
        b->out[k].area += area_below(r, lo + dy) - area_below(r, lo);
    }
}

/* Spreads a disk's area (centre y, wrapped into the box) over the layers,
 * its images' too: a disk across the box's edge is half at the bottom of a
 * band that spans the box. */
static void spread_area(const band *b, double y, double r)
{
    y -= b->L * floor(y / b->L + 0.5);
    for (int image = -1; image <= 1; image++)
        spread_slices(b, y + image * b->L, r);
}

/* Adds share * (r (x) f) to t, xy being r_y f_x. */
static void add_share(bg_tensor *t, double share, double rx, double ry, double fx, double fy)
{
    t->xx += share * rx * fx;
    t->xy += share * ry * fx;
    t->yy += share * ry * fy;
}

typedef struct wall_ctx {
    const band *b;
    const bg_system *s;
} wall_ctx;

/* a wall's contact: its disk's share, the branch to the contact point */
static void wall_share(void *ctx, const bg_wall_contact *w)
{
    const wall_ctx *c = ctx;
    bg_layer *l = layer_at(c->b, c->s->y[w->i]);
    if (!l)
        return;
    bg_wall_shares(w, &l->el, &l->dis, &l->tan);
}

bg_status bg_observe_layers(const bg_system *s, int n, double y0, double y1, bg_layer *out)
{
    if (n < 1 || !(y1 > y0))
        return BG_EINVAL;
    memset(out, 0, (size_t)n * sizeof *out);
    const band b = {y0, n / (y1 - y0), s->box.L, n, out};
    const double rate = s->params.rate, alpha = s->params.alpha;
    const int harmonic = alpha == 2.0;
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, rate, sx, sy, svx);
    const bg_neighbors *nb = &s->nb;
    for (int i = 0; i < s->N; i++) {
        spread_area(&b, s->y[i], s->rad[i]);
        bg_layer *li = layer_at(&b, s->y[i]);
        if (li) {
            /* a disk unwrapped past the box's edge (neighbors.h) is binned as
             * its image in the box, whose velocity differs by the flow's rate L */
            const double image = floor(s->y[i] / b.L + 0.5);
            const double m = s->mass[i], vx = s->vx[i] - image * rate * b.L, vy = s->vy[i];
            li->disks += 1.0;
            li->mass += m;
            li->px += m * vx;
            li->py += m * vy;
            add_share(&li->mvv, m, vx, vy, vx, vy);
        }
        for (int32_t k = nb->start[i]; k < nb->start[i + 1]; k++) {
            const int32_t j = nb->j[k];
            const int c = nb->image[k];
            const double dx = s->x[i] - s->x[j] + sx[c], dy = s->y[i] - s->y[j] + sy[c];
            const double dij = s->rad[i] + s->rad[j], r2 = dx * dx + dy * dy;
            if (!bg_touching(r2, dij * dij))
                continue;
            bg_layer *lj = layer_at(&b, s->y[j]);
            if (!li && !lj)
                continue;
            const double dvx = s->vx[i] - s->vx[j] + svx[c], dvy = s->vy[i] - s->vy[j];
            const bg_contact f = bg_contact_eval(r2, dij, 1.0 / dij, dx, dy, dvx, dvy, alpha,
                                                 s->kd, s->kt, s->params.cohesion, harmonic);
            const double fex = f.fel * f.nx, fey = f.fel * f.ny;
            const double fdx = f.fdis * f.nx + f.ftx, fdy = f.fdis * f.ny + f.fty;
            double ftx = 0.0, fty = 0.0;
            if (nb->history) {  /* the spring as the last step left it (friction.h) */
                const double ks = bg_friction_stiffness_at(s, 1.0 / dij, f.xi, harmonic);
                ftx = -ks * nb->xi_x[k];
                fty = -ks * nb->xi_y[k];
            }
            bg_layer *each[2] = {li, lj};
            for (int e = 0; e < 2; e++)
                if (each[e]) {
                    add_share(&each[e]->el, 0.5, dx, dy, fex, fey);
                    add_share(&each[e]->dis, 0.5, dx, dy, fdx, fdy);
                    add_share(&each[e]->tan, 0.5, dx, dy, ftx, fty);
                }
        }
    }
    if (s->params.walls != BG_WALLS_NONE)
        bg_walls_each(s, s->vx, s->vy, wall_share, &(wall_ctx){&b, s});
    return BG_OK;
}

void bg_layers_band(const bg_system *s, double *y0, double *y1)
{
    if (s->params.walls == BG_WALLS_NONE) {
        *y0 = -0.5 * s->box.L;
        *y1 = 0.5 * s->box.L;
        return;
    }
    *y0 = s->wall_floor;
    *y1 = s->wall_y;  /* the top wall, or the lid above a free surface */
}
