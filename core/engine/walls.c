/* walls.c — walls below and above the disks (walls.h): their contacts,
 * forces, motion and part of the stress. */
#include "walls.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "friction.h"
#include "rng.h"

#define FAIL(...) return (snprintf(msg, len, __VA_ARGS__), BG_EINVAL)

bg_status bg_walls_check(const bg_params *p, char *msg, size_t len)
{
    const int top = p->walls_top == BG_TOP_WALL;
    if (p->rate != 0.0)
        FAIL("walls with rate = %g: between walls the box is not sheared; the top wall "
             "drives the flow (walls.velocity or walls.shear_stress)", p->rate);
    if (p->pressure > 0.0)
        FAIL("walls with pressure = %g: the box's barostat and walls do not go together; "
             "walls.pressure sets the top wall's normal stress", p->pressure);
    if (p->friction_mu > 0.0 && p->friction_rolling > 0.0)
        FAIL("walls with friction.rolling = %g are not implemented: a disk's contact with a "
             "wall has the tangential spring, not yet the rolling one", p->friction_rolling);
    if (p->friction_mu > 0.0 && bg_tangential_laws[p->friction_tangential].follows_overlap)
        FAIL("walls with friction.tangential = \"%s\" are not implemented: a disk's contact "
             "with a wall has the linear spring only",
             bg_tangential_laws[p->friction_tangential].name);
    if (p->dynamics != BG_INERTIAL)
        FAIL("walls need inertial dynamics: a massless disk has no momentum for a wall to "
             "turn back");
    if (!top && (p->walls_velocity != 0.0 || p->walls_pressure > 0.0
                 || p->walls_shear_stress > 0.0))
        FAIL("walls.top = \"none\" (a free surface) with walls.%s: there is no top wall to "
             "move", p->walls_velocity != 0.0 ? "velocity"
                     : p->walls_pressure > 0.0 ? "pressure" : "shear_stress");
    if (p->walls == BG_WALLS_ROUGH && p->walls_spacing > 0.0) {
        double d_min, d_max;
        bg_mixture_range(p, &d_min, &d_max);
        if (!(p->walls_spacing < p->walls_diameter + d_min) || p->walls_spacing < p->walls_diameter)
            FAIL("walls.spacing = %g: the glued disks' gaps, spacing - d_w, must lie in [0, %g), "
                 "below the smallest disk's diameter, or disks pass through the wall",
                 p->walls_spacing, d_min);
    }
    const int driven = p->walls_pressure > 0.0 || p->walls_shear_stress > 0.0;
    if (!driven && (p->walls_time > 0.0 || p->walls_mass > 0.0 || p->walls_hold != BG_WALLS_HOLD))
        FAIL("walls.%s without walls.pressure or walls.shear_stress: it is the driven top "
             "wall's, and this one is not driven", p->walls_time > 0.0 ? "time"
             : p->walls_mass > 0.0 ? "mass" : "hold");
    if (p->walls == BG_WALLS_FLAT && (p->walls_diameter != 1.0 || p->walls_spacing > 0.0))
        FAIL("walls.%s with flat walls: it is a rough wall's glued disks'",
             p->walls_spacing > 0.0 ? "spacing" : "diameter");
    if (p->walls_shear_stress > 0.0 && p->walls_velocity != 0.0)
        FAIL("walls.shear_stress = %g with walls.velocity = %g: give one (the stress drives "
             "the wall's velocity, or the velocity is imposed)", p->walls_shear_stress,
             p->walls_velocity);
    return BG_OK;
}

/* the springs' block: keys, elongations x and y, and the held flags */
static size_t springs_bytes(int N)
{
    const size_t n = (size_t)N * BG_WALL_SPRINGS;
    return n * (sizeof(int32_t) + 2 * sizeof(double) + sizeof(uint8_t));
}

static void place_springs(bg_system *s, void *block)
{
    const size_t n = (size_t)s->N * BG_WALL_SPRINGS;
    s->wall_springs = block;
    s->wall_xi_x = block;
    s->wall_xi_y = s->wall_xi_x + n;
    s->wall_key = (int32_t *)(s->wall_xi_y + n);
    s->wall_held = (uint8_t *)(s->wall_key + n);
}

bg_status bg_walls_springs_setup(bg_system *s)
{
    if (s->params.walls == BG_WALLS_NONE || s->params.friction_mu == 0.0 || s->wall_springs)
        return BG_OK;
    void *block = calloc(1, springs_bytes(s->N));
    if (!block)
        return BG_ENOMEM;
    place_springs(s, block);
    for (size_t k = 0; k < (size_t)s->N * BG_WALL_SPRINGS; k++)
        s->wall_key[k] = -1;
    s->wall_slip = 0.0;
    return BG_OK;
}

bg_status bg_walls_springs_copy(bg_system *c, const bg_system *s)
{
    c->wall_springs = NULL;
    c->wall_key = NULL;
    c->wall_xi_x = c->wall_xi_y = NULL;
    c->wall_held = NULL;
    if (!s->wall_springs)
        return BG_OK;
    void *block = malloc(springs_bytes(s->N));
    if (!block)
        return BG_ENOMEM;
    memcpy(block, s->wall_springs, springs_bytes(s->N));
    place_springs(c, block);
    return BG_OK;
}

void bg_walls_springs_free(bg_system *s)
{
    free(s->wall_springs);
    s->wall_springs = NULL;
}

double bg_walls_time(const bg_params *p)
{
    return p->walls_time > 0.0 ? p->walls_time : BG_WALLS_TIME;
}

double bg_walls_margin(const bg_params *p, double d_max)
{
    return p->walls == BG_WALLS_ROUGH ? fmax(d_max, p->walls_diameter) : d_max;
}

void bg_walls_geometry(const bg_params *p, double area, double d_max, double *L, double *H)
{
    const double m = bg_walls_margin(p, d_max);
    const double room = p->walls_pressure > 0.0 || p->walls_top == BG_TOP_NONE ? 2.0 : 1.0;
    /* L H = area / phi, L = room H + 2 m */
    *H = (-m + sqrt(m * m + room * area / p->phi)) / room;
    *L = room * *H + 2.0 * m;
}

bg_status bg_walls_place(bg_system *s, const bg_params *p, double d_max, double H, char *msg,
                         size_t len)
{
    const double L = s->box.L, yb = -0.5 * L + bg_walls_margin(p, d_max);
    s->wall_floor = yb;
    s->wall_y = yb + H;
    const double lid = -yb;  /* a free surface's (walls.h) */
    s->wall_x = s->wall_u = s->wall_v = s->wall_fx = s->wall_fy = 0.0;
    /* clear of a rough wall's glued disks: one started on them could be
     * pushed through the row */
    const double clear = p->walls == BG_WALLS_ROUGH ? 0.5 * p->walls_diameter : 0.0;
    if (!(H > d_max + 2.0 * clear))
        FAIL("walls: the channel's height H = %g is too small for its disks (it must exceed "
             "the largest diameter%s, %g): more disks, or a lower phi%s", H,
             clear > 0.0 ? " plus walls.diameter" : "", d_max + 2.0 * clear,
             clear > 0.0 ? ", or a smaller walls.diameter" : "");
    for (int i = 0; i < s->N; i++) {
        const double r = s->rad[i] + clear;
        s->y[i] = yb + r + bg_rng_uniform(&s->rng) * (H - 2.0 * r);
    }
    if (p->walls_top == BG_TOP_NONE)
        s->wall_y = lid;
    return BG_OK;
}

bg_status bg_walls_enclose(bg_system *s, const bg_params *p, const double *d, char *msg,
                           size_t len)
{
    double d_max = 0.0;
    for (int i = 0; i < s->N; i++)
        d_max = fmax(d_max, d[i]);
    const double L = s->box.L, m = bg_walls_margin(p, d_max);
    if (!(L > 2.0 * m + 1.0))
        FAIL("walls in a box of side L = %g: it needs more than 2 m + 1 = %g (m = %g, the "
             "margin outside the walls)", L, 2.0 * m + 1.0, m);
    s->wall_floor = -0.5 * L + m;
    s->wall_y = 0.5 * L - m;
    s->wall_x = s->wall_u = s->wall_v = s->wall_fx = s->wall_fy = 0.0;
    for (int i = 0; i < s->N; i++)
        if (!(s->y[i] > s->wall_floor && s->y[i] < s->wall_y))
            FAIL("disk %d at y = %g: with walls every disk's centre must lie between the "
                 "bottom wall at %g and the top at %g (the box's edges less the margin %g)",
                 i, s->y[i], s->wall_floor, s->wall_y, m);
    return BG_OK;
}

double bg_walls_spacing(const bg_system *s)
{
    const double a = s->params.walls_spacing > 0.0 ? s->params.walls_spacing : s->params.walls_diameter;
    return s->box.L / floor(s->box.L / a);
}

/* Contact w's spring (key: bg_wall_key), as the last step left it: its
 * place among disk w->i's, -1 where it has none, and its force. */
static void spring_of(const bg_system *s, bg_wall_contact *w, int32_t key)
{
    w->key = key;
    w->spring = -1;
    w->ks = w->stx = w->sty = 0.0;
    if (!s->wall_key)
        return;
    w->ks = bg_friction_stiffness(s->ktan, 1.0 / w->dij);
    const int32_t base = s->id[w->i] * BG_WALL_SPRINGS;
    for (int q = 0; q < BG_WALL_SPRINGS; q++)
        if (s->wall_key[base + q] == key) {
            w->spring = base + q;
            w->stx = -w->ks * s->wall_xi_x[base + q];
            w->sty = -w->ks * s->wall_xi_y[base + q];
            return;
        }
}

/* Disk i's contact with the flat wall at height yw (side +1: the disk
 * above it, -1: below; top: whether it is the top wall or lid), the
 * relative velocity (dvx, dvy), to visit. The normal is the wall's
 * whatever the overlap: a disk driven past the plane is pushed back, not
 * through (the mirror pair's n would flip). */
static void flat_contact(const bg_system *s, int i, int top, double yw, double side, double dvx,
                         double dvy, void (*visit)(void *ctx, const bg_wall_contact *w),
                         void *ctx)
{
    const double h = side * (s->y[i] - yw), r = s->rad[i];
    if (!(h < r))
        return;
    const double dij = 2.0 * r, inv_d = 1.0 / dij, alpha = s->params.alpha;
    bg_wall_contact w = {.i = i, .top = top, .bx = 0.0, .by = -side * h, .dvx = dvx,
                         .dvy = dvy, .dij = dij, .energy_share = 0.5};
    bg_contact *c = &w.c;
    c->r = 2.0 * h;
    c->nx = 0.0;
    c->ny = side;
    c->xi = 1.0 - c->r * inv_d;
    c->fel = bg_elastic_force(alpha, c->xi, dij, inv_d, alpha == 2.0) - s->params.cohesion;
    c->vn = dvy * side;
    c->fdis = -s->kd * c->vn;
    c->ftx = c->fty = 0.0;
    if (s->kt != 0.0)
        bg_contact_tangential(c, s->kt, dvx, dvy);
    spring_of(s, &w, bg_wall_key(top, -1));
    visit(ctx, &w);
}

/* The contacts of disk i with the rough wall whose n glued disks sit at
 * x0 + k a, height yw. */
static void rough_contacts(const bg_system *s, int i, int top, double x0, double yw, double a,
                           int32_t n, double dvx, double dvy,
                           void (*visit)(void *ctx, const bg_wall_contact *w), void *ctx)
{
    const double rw = 0.5 * s->params.walls_diameter;
    const double dij = s->rad[i] + rw, dy = s->y[i] - yw;
    if (!(fabs(dy) < dij))
        return;
    const double u = (s->x[i] - x0) / a;
    const double reach = dij / a;
    for (double k = floor(u - reach); k <= u + reach; k++) {
        const double dx = s->x[i] - (x0 + k * a), r2 = dx * dx + dy * dy;
        if (!bg_touching(r2, dij * dij))
            continue;
        bg_wall_contact w = {.i = i, .top = top, .dvx = dvx, .dvy = dvy, .dij = dij,
                             .energy_share = 1.0};
        w.c = bg_contact_eval(r2, dij, 1.0 / dij, dx, dy, dvx, dvy, s->params.alpha, s->kd,
                              s->kt, s->params.cohesion, s->params.alpha == 2.0);
        w.bx = -0.5 * w.c.r * w.c.nx;
        w.by = -0.5 * w.c.r * w.c.ny;
        const int32_t glued = (int32_t)(k - n * floor(k / n));  /* k mod n: the row's period */
        spring_of(s, &w, bg_wall_key(top, glued));
        visit(ctx, &w);
    }
}

void bg_walls_each(const bg_system *s, const double *vx, const double *vy,
                   void (*visit)(void *ctx, const bg_wall_contact *w), void *ctx)
{
    const int rough = s->params.walls == BG_WALLS_ROUGH;
    const int top = s->params.walls_top == BG_TOP_WALL;
    const double a = rough ? bg_walls_spacing(s) : 0.0;  /* once, not per disk */
    const int32_t n = rough ? (int32_t)lround(s->box.L / a) : 0;
    for (int i = 0; i < s->N; i++) {
        const double r = s->rad[i], y = s->y[i];
        const double near = r + (rough ? 0.5 * s->params.walls_diameter : 0.0);
        if (y - s->wall_floor < near) {
            if (rough)
                rough_contacts(s, i, 0, 0.0, s->wall_floor, a, n, vx[i], vy[i], visit, ctx);
            else
                flat_contact(s, i, 0, s->wall_floor, 1.0, vx[i], vy[i], visit, ctx);
        }
        if (!top && s->wall_y - y < r)  /* the lid, far above a free surface */
            flat_contact(s, i, 1, s->wall_y, -1.0, vx[i], vy[i], visit, ctx);
        if (top && s->wall_y - y < near) {
            const double dvx = vx[i] - s->wall_u, dvy = vy[i] - s->wall_v;
            if (rough)
                rough_contacts(s, i, 1, s->wall_x, s->wall_y, a, n, dvx, dvy, visit, ctx);
            else
                flat_contact(s, i, 1, s->wall_y, -1.0, dvx, dvy, visit, ctx);
        }
    }
}

/* the forces hook: each contact's force on its disk, and the top wall's sum */
typedef struct wall_load {
    bg_system *s;
    const bg_hook_call *call;
    double fx, fy;  /* on the top wall */
    double slip;    /* the springs' slide loss in this step */
    int crowded;    /* a disk with more springs than places (-1: none) */
} wall_load;

/* A step's evaluation moves contact w's spring (friction.h) with the
 * slide of the disk's contact point over the step, the mean of its
 * velocity and spin now and predicted, and holds it to the Coulomb limit;
 * a new contact takes a free place. */
static void move_spring(wall_load *p, bg_wall_contact *w)
{
    bg_system *s = p->s;
    const int i = w->i;
    if (w->spring < 0) {
        const int32_t base = s->id[i] * BG_WALL_SPRINGS;
        for (int q = 0; q < BG_WALL_SPRINGS && w->spring < 0; q++)
            if (s->wall_key[base + q] < 0)
                w->spring = base + q;
        if (w->spring < 0) {
            p->crowded = i;
            return;
        }
        s->wall_key[w->spring] = w->key;
        s->wall_xi_x[w->spring] = s->wall_xi_y[w->spring] = 0.0;
    }
    const int moving = w->top && s->params.walls_top == BG_TOP_WALL;  /* not the lid */
    const double u = moving ? s->wall_u : 0.0, v = moving ? s->wall_v : 0.0;
    const double *vx = p->call->vx, *vy = p->call->vy;
    const double spin = 0.5 * s->rad[i] * (s->w[i] + s->wp[i]);
    const double nx = w->c.nx, ny = w->c.ny;
    const double vcx = 0.5 * (vx[i] + s->vx[i]) - u + spin * ny;  /* - r w t_hat */
    const double vcy = 0.5 * (vy[i] + s->vy[i]) - v - spin * nx;
    p->slip += bg_friction_spring(nx, ny, w->c.fel + w->c.fdis, w->ks, s->mu, vcx, vcy,
                                  p->call->advance, &s->wall_xi_x[w->spring],
                                  &s->wall_xi_y[w->spring], &w->stx, &w->sty);
    s->wall_held[w->spring] = 1;
}

static void push_disk(void *ctx, const bg_wall_contact *contact)
{
    wall_load *p = ctx;
    bg_system *s = p->s;
    bg_wall_contact w = *contact;
    if (s->wall_key && p->call->advance > 0.0)
        move_spring(p, &w);
    double fx, fy;
    bg_wall_force(&w, &fx, &fy);
    s->fx[w.i] += fx;
    s->fy[w.i] += fy;
    if (s->tq)  /* the spring's torque on the disk, its contact point at -r n */
        s->tq[w.i] -= s->rad[w.i] * bg_friction_lever(w.c.nx, w.c.ny, w.stx, w.sty);
    if (w.top) {
        p->fx -= fx;
        p->fy -= fy;
    }
}

/* After a step's evaluation: the springs no contact held any more let go,
 * the energy they held lost in this step (friction.h). */
static double release_springs(bg_system *s)
{
    double lost = 0.0;
    const double rw = 0.5 * s->params.walls_diameter;
    for (int i = 0; i < s->N; i++) {
        const int32_t base = s->id[i] * BG_WALL_SPRINGS;
        for (int32_t k = base; k < base + BG_WALL_SPRINGS; k++) {
            if (s->wall_key[k] < 0 || s->wall_held[k])
                continue;
            const double d = s->wall_key[k] < 2 ? 2.0 * s->rad[i] : s->rad[i] + rw;
            const double x = s->wall_xi_x[k], y = s->wall_xi_y[k];
            lost += 0.5 * bg_friction_stiffness(s->ktan, 1.0 / d) * (x * x + y * y);
            s->wall_key[k] = -1;
            s->wall_xi_x[k] = s->wall_xi_y[k] = 0.0;
        }
    }
    return lost;
}

static bg_status forces(bg_system *s, const bg_hook_call *c)
{
    wall_load p = {s, c, 0.0, 0.0, 0.0, -1};
    const int advancing = s->wall_key && c->advance > 0.0;  /* the springs, in a step */
    if (advancing)
        memset(s->wall_held, 0, (size_t)s->N * BG_WALL_SPRINGS);
    bg_walls_each(s, c->vx, c->vy, push_disk, &p);
    s->wall_fx = p.fx;
    s->wall_fy = p.fy;
    if (!advancing)
        return BG_OK;
    s->wall_slip = p.slip + release_springs(s);
    if (p.crowded >= 0) {
        snprintf(s->error, sizeof s->error, "disk %d touches more than %d glued disks or walls "
                 "at once, the places its tangential springs have (a rough wall's glued disks "
                 "far smaller than the disks: a larger walls.diameter)", s->id[p.crowded],
                 BG_WALL_SPRINGS);
        return BG_EUNSTABLE;
    }
    return BG_OK;
}

const bg_hook bg_walls_forces = {"walls", BG_HOOK_FORCES, 0, forces};

double bg_walls_mass(const bg_params *p, double L)
{
    const double d = p->walls == BG_WALLS_ROUGH ? p->walls_diameter : 1.0;
    return p->walls_mass > 0.0 ? p->walls_mass : 0.5 * BG_PI * L * d;
}

/* A disk that went through a wall, a start or a drive too violent for
 * the step (-1: none): its centre past a rough wall's row, or a radius
 * past a flat wall's plane (which still pushes it back). */
static int escaped(const bg_system *s)
{
    const int top = s->params.walls_top == BG_TOP_WALL;
    const int flat = s->params.walls == BG_WALLS_FLAT;
    for (int i = 0; i < s->N; i++) {
        const double past = flat ? s->rad[i] : 0.0;
        if (!(s->y[i] > s->wall_floor - past) || (top && !(s->y[i] < s->wall_y + past)))
            return i;
    }
    return -1;
}

static bg_status motion(bg_system *s, const bg_hook_call *c)
{
    if (!c->drift)
        return BG_OK;
    const int out = escaped(s);
    if (out >= 0) {
        snprintf(s->error, sizeof s->error, "disk %d went through a wall (its centre at "
                 "y = %g, the walls at %g and %g): a start or drive too violent for the step "
                 "(a smaller dt, a smaller walls.velocity, or a softer start)", s->id[out],
                 s->y[out], s->wall_floor, s->wall_y);
        return BG_EUNSTABLE;
    }
    if (s->params.walls_top != BG_TOP_WALL)
        return BG_OK;
    const bg_params *p = &s->params;
    const double L = s->box.L, H = s->wall_y - s->wall_floor;
    const double M = bg_walls_mass(p, L), dt = s->dt;
    const int held = s->time < p->walls_hold;  /* the start's push, far from steady */
    if (p->walls_shear_stress > 0.0)
        s->wall_u = held ? 0.0 : s->wall_u + dt * (p->walls_shear_stress * L + s->wall_fx) / M;
    else
        s->wall_u = p->walls_velocity;
    if (p->walls_pressure > 0.0)
        s->wall_v = held ? 0.0
                         : s->wall_v + dt * ((s->wall_fy - p->walls_pressure * L) / M
                                             - s->wall_v / bg_walls_time(p));
    /* modulo L, the row's period, not the spacing: glued disk k stays k, and
     * a spring keeps its key (walls.h) */
    s->wall_x = fmod(s->wall_x + s->wall_u * s->dt, L);
    s->wall_y += s->wall_v * s->dt;
    if (s->wall_v != 0.0)
        s->params.phi = s->area / (L * (s->wall_y - s->wall_floor));
    /* the room: down to a channel one small disk high (none fits below), up
     * to the box's edge less the margin, -y_b, where the top's glued disks
     * would come within reach of the floor's across the periodic boundary */
    const double height = s->wall_y - s->wall_floor, ceiling = -s->wall_floor * (1.0 + 1e-12);
    if (!(isfinite(s->wall_y) && isfinite(s->wall_u)) || height < 1.0 || s->wall_y > ceiling) {
        snprintf(s->error, sizeof s->error, "the top wall left the box: height H = %g (it was "
                 "%g; the room is 1 to %g), velocity %g (the imposed stress too large or too "
                 "small for the disks, or walls.time too short)", height, H,
                 -2.0 * s->wall_floor, s->wall_u);
        return BG_EUNSTABLE;
    }
    return BG_OK;
}

const bg_hook bg_walls_motion = {"walls' motion", BG_HOOK_DRIFT, 0, motion};

/* the walls' part of a sample */
typedef struct walls_sample {
    const bg_system *s;
    bg_sample *o;
} walls_sample;

void bg_wall_shares(const bg_wall_contact *w, bg_tensor *el, bg_tensor *dis, bg_tensor *tan)
{
    double fx, fy;
    bg_wall_force(w, &fx, &fy);
    const double fex = w->c.fel * w->c.nx, fey = w->c.fel * w->c.ny;
    const double fdx = fx - fex - w->stx, fdy = fy - fey - w->sty;
    el->xx -= w->bx * fex;
    el->xy -= w->by * fex;
    el->yy -= w->by * fey;
    dis->xx -= w->bx * fdx;
    dis->xy -= w->by * fdx;
    dis->yy -= w->by * fdy;
    tan->xx -= w->bx * w->stx;
    tan->xy -= w->by * w->stx;
    tan->yy -= w->by * w->sty;
}

static void add_to_sample(void *ctx, const bg_wall_contact *w)
{
    const walls_sample *p = ctx;
    bg_sample *o = p->o;
    bg_wall_shares(w, &o->el, &o->dis, &o->tan);
    o->E_tan += 0.5 * (w->stx * w->stx + w->sty * w->sty) / (w->ks > 0.0 ? w->ks : 1.0);
    const double alpha = p->s->params.alpha;
    o->E_el += w->energy_share * bg_elastic_energy(alpha, w->c.xi, w->dij, p->s->params.cohesion,
                                                   alpha == 2.0);
    o->D += bg_contact_dissipation(&w->c, p->s->kd, w->dvx, w->dvy);
    if (w->top && p->s->params.walls_top == BG_TOP_WALL) {  /* the moving wall's power */
        double fx, fy;
        bg_wall_force(w, &fx, &fy);
        o->W += fx * p->s->wall_u + fy * p->s->wall_v;
    }
}

void bg_walls_observe(const bg_system *s, bg_sample *out)
{
    const double L2 = s->box.L * s->box.L;
    bg_sample part = {0};
    bg_walls_each(s, s->vx, s->vy, add_to_sample, &(walls_sample){s, &part});
    bg_tensor *to[] = {&out->el, &out->dis, &out->tan, &out->total, &out->total, &out->total};
    const bg_tensor from[] = {part.el, part.dis, part.tan, part.el, part.dis, part.tan};
    for (int k = 0; k < 6; k++) {
        to[k]->xx += from[k].xx / L2;
        to[k]->xy += from[k].xy / L2;
        to[k]->yy += from[k].yy / L2;
    }
    /* the springs' energy in E_el and their slide loss in D, as the pairs' (stress.c) */
    const double slide = s->wall_key && s->dt > 0.0 ? s->wall_slip / s->dt : 0.0;
    out->E_tan += part.E_tan;
    out->E_el += part.E_el + part.E_tan;
    out->D_slide += slide;
    out->D += part.D + slide;
    out->W += part.W;  /* the top wall's power through its contacts */
}
