/* forces.c — contact forces over the Verlet list.
 *
 * For each listed pair (i, j) with the image shift of its code,
 *   r_ij = r_i - r_j + s,  touching when |r_ij| < d_ij = rad_i + rad_j,
 *   f_ij = [ (1/d_ij) xi^(alpha-1) - k_d (v_ij . r_hat) ] r_hat - k_t v_t,
 * xi = 1 - r/d_ij (contact.h), added to i and subtracted from j (Newton's
 * third law, exactly); then RD_0's drag of each disk against the flow.
 * With friction the pair's tangential spring f_t = -k_t xi is added too,
 * and its torques on both disks (friction.h); the spring, in the Verlet
 * list's payload, is advanced only by a step's evaluation.
 *
 * Speed: at the densities of interest a disk has a third of a contact, so
 * the loop is the pair test. It runs over the near list (near.h), 1.7
 * pairs per disk where the Verlet list has 2.6: one word per pair
 * (neighbors.h) whose kind indexes the image shifts and the pair sizes at
 * once, and a branch on the pair's hint (touching()), or in a big system
 * a screening pass without branches first (sum_pair_forces). The force
 * law, event tracking and where pair sizes come from are compile-time
 * variants of one loop, so that the plain variant carries no trace of the
 * others. Pairs are summed in pair order (rows ascending, each sorted by
 * j), which fixes the order of summation of every disk's force.
 *
 * With T threads (OpenMP) thread t owns the rows of a block of disks
 * [a_t, a_t+1); disks are in cell order, so a block is a band of space and
 * only pairs near its edges reach into a later block ("cross" pairs).
 * Phase 1 computes the cross pairs' forces into a per-pair array; phase 2
 * gives each block its disks' contributions from earlier blocks first (in
 * pair order: they precede every pair of the block), then runs the serial
 * loop over its own rows, taking cross pairs from the array. Every sum is
 * thus made of the same terms in the same order as with one thread: the
 * numbers are bit for bit the same for any T. Contact events are recorded
 * in pair order afterwards, for the same reason. */
#include "forces.h"

#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include "clones.h"
#include "dynamics.h"
#include "friction.h"
#include "near.h"
#include "system_impl.h"

/* One touching pair's force on i, (gx, gy): the law's evaluator
 * (contact.h), the same wherever a pair is computed. */
static inline void pair_force(double r2, double dij, double inv_d, double dx, double dy,
                              double dvx, double dvy, double alpha, double kd, double kt,
                              double cohesion, const int harmonic, double *gx, double *gy,
                              double *nx, double *ny, double *f_n, double *xi)
{
    const bg_contact c =
        bg_contact_eval(r2, dij, inv_d, dx, dy, dvx, dvy, alpha, kd, kt, cohesion, harmonic);
    const double fn = c.fel + c.fdis;
    *nx = c.nx;  /* for friction's spring; unused, they cost nothing */
    *ny = c.ny;
    *xi = c.xi;
    *f_n = fn;
    *gx = fn * c.nx;
    *gy = fn * c.ny;
    if (kt != 0.0) {
        *gx += c.ftx;
        *gy += c.fty;
    }
}

#ifdef __GNUC__
#define LIKELY(c) __builtin_expect(!!(c), 1)
#else
#define LIKELY(c) (c)
#endif

/* Whether pair k touches, r2 < dij2, keeping the hint bit of its word up
 * to date. Which pairs touch changes little from step to step, but in a
 * big system the branch predictor cannot learn the pattern, and a wrong
 * guess on r2 waits first for the loads of both disks' positions: a third
 * of a step at N = 262144 went there. So the guess is made on the hint,
 * known as soon as the word is loaded, and the test of r2 after it is
 * nearly always as the hint says (a contact lasts hundreds of steps). The
 * answer is r2 < dij2 whatever the hint says; the hint picks the branch,
 * and which pairs a screening loop visits (sum_pair_forces), so a pair in
 * contact must have its hint set: the near list's filter sets it, and
 * this keeps it. */
static inline int touching(uint64_t *packed, int32_t k, uint64_t q, double r2, double dij2)
{
    if (bg_pair_hint(q)) {
        if (LIKELY(bg_touching(r2, dij2)))
            return 1;
        packed[k] = q & ~BG_PAIR_HINT;
        return 0;
    }
    if (LIKELY(!bg_touching(r2, dij2)))
        return 0;
    packed[k] = q | BG_PAIR_HINT;
    return 1;
}

/* The tangential stiffness of pair (i, j) at overlap xi (friction.h), by
 * its law; and in *then, with Mindlin's on a law not harmonic, the one it
 * had at the step's start, at the overlap xi + v_n dt / d_ij by the
 * step's mean normal velocity (mvx, mvy) . r_hat (dt = advance; else
 * *then = the stiffness now). */
BG_INLINE double tangential_stiffness(const bg_system *s, double inv_d, double xi, double nx,
                                      double ny, double mvx, double mvy, double advance,
                                      const int harmonic, double *then)
{
    const double ks = bg_friction_stiffness_at(s, inv_d, xi, harmonic);
    *then = !s->tangential_follows || harmonic
                ? ks
                : bg_friction_stiffness_at(s, inv_d, xi + (mvx * nx + mvy * ny) * advance * inv_d,
                                           harmonic);
    return ks;
}

/* The mean relative velocity of pair (i, j) over the step, of v(t) (s->vx)
 * and the predicted v(t + dt) (vx), the image's svx in both. */
BG_INLINE void mean_velocity(const bg_system *s, const double *restrict vx,
                             const double *restrict vy, int32_t i, int32_t j, double svx,
                             double *mvx, double *mvy)
{
    *mvx = 0.5 * ((vx[i] - vx[j] + svx) + (s->vx[i] - s->vx[j] + svx));
    *mvy = 0.5 * ((vy[i] - vy[j]) + (s->vy[i] - s->vy[j]));
}

/* Friction's part of touching pair (i, j), of kind c and Verlet-list
 * index v, with r_hat (nx, ny), normal force fn, 1/d_ij and overlap xi:
 * its spring (friction.h) added to the force (gx, gy) on i; returns r_hat x
 * f_t, the torques' lever, and with rolling resistance its torque on i in
 * *roll (-*roll on j). A step's evaluation (advance = dt) moves the springs
 * with the mean of the velocities now (s->vx, s->w) and predicted (vx, wp). */
BG_INLINE double friction_pair(bg_system *s, const double *restrict vx,
                               const double *restrict vy, int32_t v, int32_t i, int32_t j,
                               double svx, double nx, double ny, double fn, double inv_d,
                               double xi, double advance, const int harmonic, double *gx,
                               double *gy, double *roll)
{
    bg_neighbors *nb = &s->nb;
    const double *restrict w = s->w, *restrict wp = s->wp, *restrict rad = s->rad;
    double vcx = 0.0, vcy = 0.0, mx = 0.0, my = 0.0;
    if (advance > 0.0) {
        mean_velocity(s, vx, vy, i, j, svx, &mx, &my);
        const double spin = 0.5 * (rad[i] * (w[i] + wp[i]) + rad[j] * (w[j] + wp[j]));
        vcx = mx + spin * ny;  /* - spin t_hat, t_hat = (-ny, nx) */
        vcy = my - spin * nx;
    }
    double then;
    const double ks = tangential_stiffness(s, inv_d, xi, nx, ny, mx, my, advance, harmonic, &then);
    /* Mindlin's spring stiffened or softened with the overlap at the
     * elongation it had: its energy changed with no work done, which the
     * step books as the spring's loss (none for a constant stiffness) */
    const double restiffened = ks != then ? -0.5 * (ks - then) * (nb->xi_x[v] * nb->xi_x[v]
                                                                  + nb->xi_y[v] * nb->xi_y[v])
                                          : 0.0;
    double ftx, fty;
    const double loss = bg_friction_spring(nx, ny, fn, ks, s->mu, vcx, vcy, advance,
                                           &nb->xi_x[v], &nb->xi_y[v], &ftx, &fty);
    if (advance > 0.0)
        nb->slip[v] = ks != then ? loss + restiffened : loss;
    *gx += ftx;
    *gy += fty;
    *roll = 0.0;
    if (s->mu_roll > 0.0) {  /* the rolling spring, along t_hat (friction.h) */
        const double R = rad[i] * rad[j] / (rad[i] + rad[j]);
        const double turn = advance > 0.0 ? 0.5 * ((w[i] + wp[i]) - (w[j] + wp[j])) : 0.0;
        double f, unused, across = 0.0;
        const double lost = bg_friction_spring(0.0, 1.0, fn, bg_friction_stiffness(s->kroll, inv_d),
                                               s->mu_roll, R * turn, 0.0, advance, &nb->roll[v],
                                               &across, &f, &unused);
        if (advance > 0.0)
            nb->slip[v] += lost;
        *roll = R * f;
    }
    return bg_friction_lever(nx, ny, ftx, fty);
}

/* Whether a step's evaluation (advance > 0) finds a spring, or a loss,
 * on pair v of the Verlet list that no longer touches: friction_release's
 * test, made before its 1/d_ij is looked up. */
static inline int friction_held(const bg_system *s, int32_t v, double advance)
{
    return advance > 0.0 && bg_neighbors_has_history(&s->nb, (size_t)v);
}

/* The stiffness that the spring of pair (i, j), apart now at (dx, dy),
 * had at the step's start (tangential_stiffness): what its energy was. */
BG_INLINE double release_stiffness(const bg_system *s, const double *restrict vx,
                                   const double *restrict vy, int32_t i, int32_t j, double svx,
                                   double dx, double dy, double r2, double inv_d, double advance,
                                   const int harmonic)
{
    if (!s->tangential_follows || harmonic)
        return bg_friction_stiffness_at(s, inv_d, 0.0, harmonic);  /* the same at any overlap */
    const double r = sqrt(r2);
    double mx, my, then;
    mean_velocity(s, vx, vy, i, j, svx, &mx, &my);
    (void)tangential_stiffness(s, inv_d, 1.0 - r * inv_d, dx / r, dy / r, mx, my, advance, 0,
                               &then);
    return then;
}

/* Near pair k, of Verlet-list index v and 1/d_ij inv_d, held a spring of
 * stiffness ks and no longer touches (friction_held): the spring is let
 * go, and the energy it held is its loss in this step (friction.h); the
 * pair stays hinted while that is not zero, so that the next step visits
 * it and clears it. */
static inline void friction_release(bg_system *s, int32_t k, int32_t v, double ks, double inv_d)
{
    bg_neighbors *nb = &s->nb;
    const double x = nb->xi_x[v], y = nb->xi_y[v], r = nb->roll[v];
    nb->slip[v] = 0.5 * ks * (x * x + y * y);
    if (r != 0.0)  /* and the rolling spring's (zero without rolling resistance) */
        nb->slip[v] += 0.5 * bg_friction_stiffness(s->kroll, inv_d) * r * r;
    nb->xi_x[v] = nb->xi_y[v] = nb->roll[v] = 0.0;
    if (nb->slip[v] != 0.0)
        nb->near.packed[k] |= BG_PAIR_HINT;
}

/* What the force loop looks up by a pair's kind (neighbors.h): the shifts
 * of its image at this step, and its size, d_ij^2, d_ij and 1/d_ij, from
 * the class tables when the disks have few radii (else dij2[] and the
 * radii serve). One small table, built per call, so that one index in
 * the pair word gives both. */
typedef struct pair_tables {
    double sx[BG_PAIR_KINDS], sy[BG_PAIR_KINDS], svx[BG_PAIR_KINDS];
    double d2[BG_PAIR_KINDS], d[BG_PAIR_KINDS], inv_d[BG_PAIR_KINDS];
} pair_tables;

static void tables_now(pair_tables *t, const bg_system *s)
{
    double sx[9], sy[9], svx[9];
    bg_neighbors_shifts(&s->box, s->params.rate, sx, sy, svx);
    for (int kind = 0; kind < BG_PAIR_KINDS; kind++) {
        const int c = kind / BG_PAIR_CLASSES, cls = kind % BG_PAIR_CLASSES;
        t->sx[kind] = sx[c];
        t->sy[kind] = sy[c];
        t->svx[kind] = svx[c];
        t->d2[kind] = s->nb.class_d2[cls];
        t->d[kind] = s->nb.class_d[cls];
        t->inv_d[kind] = s->nb.class_inv_d[cls];
    }
}

/* Pairs per batch of a screening loop (sum_pair_forces): the list on the
 * stack, and no more pairs than stay in L1 cache between its two passes. */
#define SCREEN_BATCH 256

static int screening(const bg_system *s)
{
    return s->nb.near.npairs > s->screen_above;
}

#define PAIR_D2(k) (classed ? tab->d2[c] : dij2[pair[k]])
#define PAIR_D() (classed ? tab->d[c] : rad[i] + rad[j])
#define PAIR_INV_D(dij) (classed ? tab->inv_d[c] : 1.0 / (dij))

/* Per-thread scratch of the threaded loop. */
struct bg_pair_scratch {
    size_t cap;              /* pairs */
    double *fx, *fy;         /* force on i from cross pair k */
    double *tc;              /* its torques' lever with friction (friction.h) */
    double *tr;              /* its rolling torque on i */
    uint8_t *touch;          /* cross pair k in contact this step */
    uint8_t *event;          /* 0, or 1: contact starts, 2: it ends */
    double *ev;              /* 5 per pair: dx, dy, dvx, dvy, duration */
    int32_t *out_start;      /* T + 1: cross pairs from the rows of block t... */
    int32_t *out_pair;       /* ...their pair index, by pair */
    int32_t *in_start;       /* T + 1: cross pairs into block t... */
    int32_t *in_pair;        /* ...by pair */
    size_t ncap;             /* room in the cross lists */
    int64_t built;           /* the near-list filter the lists belong to (-1: none) */
    int N, T;
};

void bg_forces_free(bg_system *s)
{
    bg_pair_scratch *p = s->pairs;
    if (!p)
        return;
    free(p->fx);
    free(p->fy);
    free(p->tc);
    free(p->tr);
    free(p->touch);
    free(p->event);
    free(p->ev);
    free(p->out_start);
    free(p->out_pair);
    free(p->in_start);
    free(p->in_pair);
    free(p);
    s->pairs = NULL;
}

#define BLOCK(N, t, T) (int32_t)((int64_t)(N) * (t) / (T))

/* The block that disk j belongs to. */
static int block_of(int32_t j, int N, int T)
{
    int t = (int)((((int64_t)j + 1) * T - 1) / N);  /* a guess within one of the truth */
    while (t + 1 < T && j >= BLOCK(N, t + 1, T))
        t++;
    while (t > 0 && j < BLOCK(N, t, T))
        t--;
    return t;
}

/* The per-pair scratch sized for the near list and thread count; 0 when
 * out of memory (then freed). */
static int size_scratch(bg_system *s)
{
    const bg_near *near = &s->nb.near;
    const size_t np = near->npairs;
    const int N = s->N, T = s->threads;
    bg_pair_scratch *p = s->pairs;
    if (!p) {
        p = s->pairs = calloc(1, sizeof *p);
        if (!p)
            return 0;
        p->built = -1;
    }
    if (p->cap < np || p->N != N || p->T != T) {
        size_t cap = np + np / 4 + 64;
        free(p->fx); free(p->fy); free(p->tc); free(p->tr); free(p->touch); free(p->event);
        free(p->ev);
        free(p->out_start); free(p->in_start);
        p->fx = malloc(cap * sizeof *p->fx);
        p->fy = malloc(cap * sizeof *p->fy);
        p->tc = malloc(cap * sizeof *p->tc);
        p->tr = malloc(cap * sizeof *p->tr);
        p->touch = calloc(cap, 1);
        p->event = calloc(cap, 1);
        p->ev = malloc(5 * cap * sizeof *p->ev);
        p->out_start = malloc(((size_t)T + 1) * sizeof *p->out_start);
        p->in_start = malloc(((size_t)T + 1) * sizeof *p->in_start);
        p->cap = cap;
        p->N = N;
        p->T = T;
        p->built = -1;
        if (!p->fx || !p->fy || !p->tc || !p->tr || !p->touch || !p->event || !p->ev
            || !p->out_start
            || !p->in_start) {
            bg_forces_free(s);
            return 0;
        }
    }
    return 1;
}

/* Sizes the scratch and lists the cross pairs after a filter of the near
 * list (or a new thread count); 0 when out of memory (the caller falls
 * back to one thread). */
static int prepare(bg_system *s)
{
    if (!size_scratch(s))
        return 0;
    bg_pair_scratch *p = s->pairs;
    const bg_near *near = &s->nb.near;
    const int N = s->N, T = s->threads;
    if (p->built == near->filters)
        return 1;
    /* the cross pairs: row in block t, partner in a later block */
    const int32_t *start = near->start;
    const uint64_t *packed = near->packed;
    size_t ncross = 0;
    for (int t = 0; t < T; t++) {
        const int32_t b = BLOCK(N, t + 1, T);
        for (int32_t i = BLOCK(N, t, T); i < b; i++)
            for (int32_t k = start[i]; k < start[i + 1]; k++)
                ncross += bg_pair_j(packed[k]) >= b;
    }
    if (p->ncap < ncross || !p->out_pair) {
        size_t cap = ncross + ncross / 4 + 64;
        free(p->out_pair); free(p->in_pair);
        p->out_pair = malloc(cap * sizeof *p->out_pair);
        p->in_pair = malloc(cap * sizeof *p->in_pair);
        p->ncap = cap;
        if (!p->out_pair || !p->in_pair) {
            bg_forces_free(s);
            return 0;
        }
    }
    size_t m = 0;
    for (int t = 0; t < T; t++) {  /* out: in pair order, block by block */
        p->out_start[t] = (int32_t)m;
        const int32_t b = BLOCK(N, t + 1, T);
        for (int32_t i = BLOCK(N, t, T); i < b; i++)
            for (int32_t k = start[i]; k < start[i + 1]; k++)
                if (bg_pair_j(packed[k]) >= b)
                    p->out_pair[m++] = k;
    }
    p->out_start[T] = (int32_t)m;
    /* in: by the partner's block, in pair order (a stable counting sort
     * whose cursors are in_start itself, shifted back afterwards) */
    memset(p->in_start, 0, ((size_t)T + 1) * sizeof *p->in_start);
    for (size_t c = 0; c < m; c++)
        p->in_start[block_of(bg_pair_j(packed[p->out_pair[c]]), N, T) + 1]++;
    for (int t = 0; t < T; t++)
        p->in_start[t + 1] += p->in_start[t];
    for (size_t c = 0; c < m; c++) {
        int32_t k = p->out_pair[c];
        p->in_pair[p->in_start[block_of(bg_pair_j(packed[k]), N, T)]++] = k;
    }
    for (int t = T; t > 0; t--)
        p->in_start[t] = p->in_start[t - 1];
    p->in_start[0] = 0;
    p->built = near->filters;
    return 1;
}

/* Pair q's disks and kind, and its separation (dx, dy) and |r|^2. */
#define PAIR_GEOMETRY(q)                                                            \
    const int32_t i = bg_pair_i(q), j = bg_pair_j(q);                               \
    const int c = bg_pair_kind(q);                                                  \
    const double dx = x[i] - x[j] + tab->sx[c], dy = y[i] - y[j] + tab->sy[c];      \
    const double r2 = dx * dx + dy * dy

/* Records a start or an end of pair k for record_events, in pair order. */
static inline void defer_event(bg_pair_scratch *p, int32_t k, int kind, double dx, double dy,
                               double dvx, double dvy, double duration)
{
    p->event[k] = (uint8_t)kind;
    double *e = &p->ev[5 * (size_t)k];
    e[0] = dx; e[1] = dy; e[2] = dvx; e[3] = dvy; e[4] = duration;
}

/* A contact of pair k begins (if it had not) or ends now: the payload
 * (in_contact, began) changes at once, the event is recorded later in
 * pair order. */
static inline void deferred_start(bg_pair_scratch *p, int32_t k, uint8_t *in_contact,
                                  double *began, double now, double dx, double dy, double dvx,
                                  double dvy)
{
    if (!*in_contact) {
        *in_contact = 1;
        *began = now;
        defer_event(p, k, 1, dx, dy, dvx, dvy, 0.0);
    }
}

static inline void deferred_end(bg_pair_scratch *p, int32_t k, uint8_t *in_contact,
                                double began, double now, double dx, double dy, double dvx,
                                double dvy)
{
    *in_contact = 0;
    defer_event(p, k, 2, dx, dy, dvx, dvy, now - began);
}

/* Phase 1: the cross pairs of block t. */
BG_INLINE void cross_forces(bg_system *s, bg_pair_scratch *p, const double *restrict vx,
                            const double *restrict vy, int t,
                            const pair_tables *restrict tab, double advance,
                            const int harmonic, const int track, const int classed,
                            const int fric)
{
    const double alpha = s->params.alpha, kd = s->kd, kt = s->kt, now = s->time;
    const double cohesion = s->params.cohesion;
    const double *restrict x = s->x, *restrict y = s->y, *restrict rad = s->rad;
    uint64_t *restrict packed = s->nb.near.packed;
    const int32_t *restrict pair = s->nb.near.pair;
    const double *restrict dij2 = s->nb.dij2;
    uint8_t *restrict contact = s->nb.contact;
    double *restrict since = s->nb.since;
    for (int32_t m = p->out_start[t]; m < p->out_start[t + 1]; m++) {
        const int32_t k = p->out_pair[m];
        const uint64_t q = packed[k];
        PAIR_GEOMETRY(q);
        p->touch[k] = (uint8_t)touching(packed, k, q, r2, PAIR_D2(k));
        if (p->touch[k]) {
            const double dvx = vx[i] - vx[j] + tab->svx[c], dvy = vy[i] - vy[j];
            const double dij = PAIR_D(), inv_d = PAIR_INV_D(dij);
            double nx, ny, fn, xi;
            pair_force(r2, dij, inv_d, dx, dy, dvx, dvy, alpha, kd, kt, cohesion, harmonic,
                       &p->fx[k], &p->fy[k], &nx, &ny, &fn, &xi);
            if (fric)
                p->tc[k] = friction_pair(s, vx, vy, pair[k], i, j, tab->svx[c], nx, ny, fn,
                                         inv_d, xi, advance, harmonic, &p->fx[k], &p->fy[k],
                                         &p->tr[k]);
            if (track)
                deferred_start(p, k, &contact[pair[k]], &since[pair[k]], now, dx, dy, dvx, dvy);
        } else {
            if (fric && friction_held(s, pair[k], advance)) {
                const double dij = PAIR_D(), inv_d = PAIR_INV_D(dij);
                friction_release(s, k, pair[k],
                                 release_stiffness(s, vx, vy, i, j, tab->svx[c], dx, dy, r2, inv_d,
                                                   advance, harmonic), inv_d);
            }
            if (track && bg_pair_hint(q) && contact[pair[k]])  /* as sum_pair_forces */
                deferred_end(p, k, &contact[pair[k]], since[pair[k]], now, dx, dy,
                             vx[i] - vx[j] + tab->svx[c], vy[i] - vy[j]);
        }
    }
}

/* Pairs [k0, k1) that the loop must visit when it screens (see
 * sum_pair_forces), listed into `list`; returns how many: those that touch,
 * and those whose hint says they did at the last step (a contact that may
 * end now). No branch: each index is written, and kept by advancing the
 * count. */
BG_INLINE int screen_pairs(const bg_system *s, int32_t k0, int32_t k1,
                           const pair_tables *restrict tab, int32_t *restrict list,
                           const int classed)
{
    const double *restrict x = s->x, *restrict y = s->y;
    const uint64_t *restrict packed = s->nb.near.packed;
    const int32_t *restrict pair = s->nb.near.pair;
    const double *restrict dij2 = s->nb.dij2;
    int n = 0;
    for (int32_t k = k0; k < k1; k++) {
        const uint64_t q = packed[k];
        PAIR_GEOMETRY(q);
        list[n] = k;
        n += bg_touching(r2, PAIR_D2(k)) | bg_pair_hint(q);
    }
    return n;
}

/* The serial loop over the pairs of rows [a, b), in pair order: each
 * pair's force added to i and subtracted from j. One flat loop over pairs,
 * not rows: rows hold 0 to 5 pairs, and the exit of a loop per row is a
 * branch the processor cannot predict. With `blocked` (a thread's block,
 * b its end), pairs reaching past b come from phase 1 and events are
 * deferred to be recorded in pair order; without it, a plain loop.
 *
 * Whether a pair touches is a branch all the same. In a small system the
 * processor learns the pattern of the whole list, with touching() to help
 * it; beyond some 10^4 pairs it cannot, and guesses wrong at one pair in
 * five, a pipeline flushed each time: a sixth of a step at N = 262144. So
 * a big system's loop `screened` first lists, without a branch, the pairs
 * it must visit (touching, or hinted to have touched: a contact may end)
 * in a batch of SCREEN_BATCH, and then visits only those, in the same
 * order: the same sums, from branches that go one way. */
BG_INLINE void sum_pair_forces(bg_system *s, bg_pair_scratch *p, const double *restrict vx,
                          const double *restrict vy, int32_t a, int32_t b,
                          const pair_tables *restrict tab, double advance, const int harmonic,
                          const int track, const int classed, const int fric,
                          const int blocked, const int screened)
{
    const double alpha = s->params.alpha, kd = s->kd, kt = s->kt, now = s->time;
    const double cohesion = s->params.cohesion;
    const double *restrict x = s->x, *restrict y = s->y, *restrict rad = s->rad;
    double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;
    uint64_t *restrict packed = s->nb.near.packed;
    const int32_t *restrict pair = s->nb.near.pair;
    const double *restrict dij2 = s->nb.dij2;
    uint8_t *restrict contact = s->nb.contact;
    double *restrict since = s->nb.since;
    const int32_t end = s->nb.near.start[b];
    int32_t list[SCREEN_BATCH];
    for (int32_t k0 = s->nb.near.start[a], k1; k0 < end; k0 = k1) {
        k1 = screened && end - k0 > SCREEN_BATCH ? k0 + SCREEN_BATCH : end;
        const int n = screened ? screen_pairs(s, k0, k1, tab, list, classed) : k1 - k0;
        for (int m = 0; m < n; m++) {
            const int32_t k = screened ? list[m] : k0 + m;
            const uint64_t q = packed[k];
            if (blocked && bg_pair_j(q) >= b) {  /* a cross pair: phase 1 has it */
                if (p->touch[k]) {
                    fx[bg_pair_i(q)] += p->fx[k];
                    fy[bg_pair_i(q)] += p->fy[k];
                    if (fric)
                        tq[bg_pair_i(q)] -= rad[bg_pair_i(q)] * p->tc[k] - p->tr[k];
                }
                continue;
            }
            PAIR_GEOMETRY(q);
            if (touching(packed, k, q, r2, PAIR_D2(k))) {
                const double dij = PAIR_D(), inv_d = PAIR_INV_D(dij);
                double gx, gy, nx, ny, fn, xi;
                const double dvx = vx[i] - vx[j] + tab->svx[c], dvy = vy[i] - vy[j];
                pair_force(r2, dij, inv_d, dx, dy, dvx, dvy, alpha, kd, kt, cohesion,
                           harmonic, &gx, &gy, &nx, &ny, &fn, &xi);
                if (fric) {
                    double roll;
                    const double lever = friction_pair(s, vx, vy, pair[k], i, j, tab->svx[c],
                                                       nx, ny, fn, inv_d, xi, advance, harmonic,
                                                       &gx, &gy, &roll);
                    tq[i] -= rad[i] * lever - roll;
                    tq[j] -= rad[j] * lever + roll;
                }
                fx[i] += gx;
                fy[i] += gy;
                fx[j] -= gx;
                fy[j] -= gy;
                if (track && blocked) {
                    deferred_start(p, k, &contact[pair[k]], &since[pair[k]], now, dx, dy, dvx, dvy);
                } else if (track && !contact[pair[k]]) {
                    contact[pair[k]] = 1;
                    since[pair[k]] = now;
                    bg_events_start(&s->events, dx, dy, dvx, dvy);
                }
            } else if (fric || (track && bg_pair_hint(q) && contact[pair[k]])) {
                /* a contact can end only where the pair touched at the last
                 * step, hinted in q (touching()): the others' flags are 0,
                 * and loading them cost a tenth of a measuring step */
                if (fric && friction_held(s, pair[k], advance)) {
                    const double dij = PAIR_D(), inv_d = PAIR_INV_D(dij);
                    friction_release(s, k, pair[k],
                                     release_stiffness(s, vx, vy, i, j, tab->svx[c], dx, dy, r2,
                                                       inv_d, advance, harmonic), inv_d);
                }
                if (!(track && bg_pair_hint(q) && contact[pair[k]]))
                    continue;
                const double dvx = vx[i] - vx[j] + tab->svx[c], dvy = vy[i] - vy[j];
                if (blocked) {
                    deferred_end(p, k, &contact[pair[k]], since[pair[k]], now, dx, dy, dvx, dvy);
                } else {
                    contact[pair[k]] = 0;
                    bg_events_end(&s->events, dx, dy, dvx, dvy, now - since[pair[k]]);
                }
            }
        }
    }
}

/* sum_pair_forces over rows [a, b), screening when the near list is long. */
BG_INLINE void rows_forces(bg_system *s, bg_pair_scratch *p, const double *restrict vx,
                         const double *restrict vy, int32_t a, int32_t b,
                         const pair_tables *restrict tab, double advance, const int harmonic,
                         const int track, const int classed, const int fric,
                         const int blocked)
{
    if (screening(s))
        sum_pair_forces(s, p, vx, vy, a, b, tab, advance, harmonic, track, classed, fric,
                        blocked, 1);
    else
        sum_pair_forces(s, p, vx, vy, a, b, tab, advance, harmonic, track, classed, fric,
                        blocked, 0);
}

/* Phase 2: block t's disks, their contributions from earlier blocks first,
 * then the serial loop over the block's rows. */
BG_INLINE void block_forces(bg_system *s, bg_pair_scratch *p, const double *restrict vx,
                            const double *restrict vy, int t,
                            const pair_tables *restrict tab, double advance,
                            const int harmonic, const int track, const int classed,
                            const int fric)
{
    const int N = s->N, T = p->T;
    const int32_t a = BLOCK(N, t, T), b = BLOCK(N, t + 1, T);
    double *restrict fx = s->fx, *restrict fy = s->fy, *restrict tq = s->tq;
    const double *restrict rad = s->rad;
    const uint64_t *restrict packed = s->nb.near.packed;
    for (int32_t m = p->in_start[t]; m < p->in_start[t + 1]; m++) {
        const int32_t k = p->in_pair[m];
        if (p->touch[k]) {
            const int32_t j = bg_pair_j(packed[k]);
            fx[j] -= p->fx[k];
            fy[j] -= p->fy[k];
            if (fric)
                tq[j] -= rad[j] * p->tc[k] + p->tr[k];
        }
    }
    rows_forces(s, p, vx, vy, a, b, tab, advance, harmonic, track, classed, fric, 1);
}

/* The events of this step, in pair order, as the serial loop records them. */
static void record_events(bg_system *s, bg_pair_scratch *p)
{
    const size_t np = s->nb.near.npairs;
    for (size_t k = 0; k < np; k++) {
        if (!p->event[k])
            continue;
        const double *e = &p->ev[5 * k];
        if (p->event[k] == 1)
            bg_events_start(&s->events, e[0], e[1], e[2], e[3]);
        else
            bg_events_end(&s->events, e[0], e[1], e[2], e[3], e[4]);
        p->event[k] = 0;
    }
}

/* f(args..., harmonic, track, classed, fric = 0), the common cases as
 * compile-time constants, so that each is a loop of its own. */
#define DISPATCH(f, ...)                                                      \
    do {                                                                      \
        if (harmonic && !track && classed) f(__VA_ARGS__, 1, 0, 1, 0);        \
        else if (harmonic && !track) f(__VA_ARGS__, 1, 0, 0, 0);              \
        else if (harmonic && classed) f(__VA_ARGS__, 1, 1, 1, 0);             \
        else if (harmonic) f(__VA_ARGS__, 1, 1, 0, 0);                        \
        else f(__VA_ARGS__, 0, track, classed, 0);                            \
    } while (0)

/* Friction's one loop more (the other flags at run time), or DISPATCH:
 * fric is a compile-time constant wherever this stands. */
#define DISPATCH_AS(fric, f, ...)                                             \
    do {                                                                      \
        if (fric) f(__VA_ARGS__, harmonic, track, classed, 1);                \
        else DISPATCH(f, __VA_ARGS__);                                        \
    } while (0)

BG_INLINE void threaded(bg_system *s, const double *vx, const double *vy, double advance,
                        const int harmonic, const int track, const int classed,
                        const int fric)
{
    bg_pair_scratch *p = s->pairs;
    pair_tables tables, *tab = &tables;
    tables_now(tab, s);
#ifdef _OPENMP
#pragma omp parallel num_threads(p->T)
#endif
    {
#ifdef _OPENMP
        const int me = omp_get_thread_num(), team = omp_get_num_threads();
#else
        const int me = 0, team = 1;
#endif
        /* block t on thread t, or round the team if it came out smaller */
        for (int t = me; t < p->T; t += team)
            DISPATCH_AS(fric, cross_forces, s, p, vx, vy, t, tab, advance);
#ifdef _OPENMP
#pragma omp barrier
#endif
        for (int t = me; t < p->T; t += team)
            DISPATCH_AS(fric, block_forces, s, p, vx, vy, t, tab, advance);
    }
    if (track)
        record_events(s, p);
}

/* One thread: the plain loop over every row. */
BG_INLINE void single_thread_forces(bg_system *s, const double *restrict vx,
                                    const double *restrict vy, double advance,
                                    const int harmonic, const int track, const int classed,
                                    const int fric)
{
    pair_tables tab;
    tables_now(&tab, s);
    rows_forces(s, NULL, vx, vy, 0, s->N, &tab, advance, harmonic, track, classed, fric, 0);
}

/* RD_0's drag of each disk against the affine flow at its position,
 * -k_b (v_i - rate y_i x_hat): velocities are in the lab frame and y is
 * unwrapped since the rebuild, whose wrap moved v_x with it, so the
 * flow at y is rate y (box.h). */
BG_INLINE void flow_drag(bg_system *s, const double *restrict vx, const double *restrict vy)
{
    const double kb = s->kb, rate = s->params.rate;
    const double *restrict y = s->y;
    double *restrict fx = s->fx, *restrict fy = s->fy;
    for (int i = 0; i < s->N; i++) {
        double gx, gy;
        bg_flow_drag(kb, vx[i] - rate * y[i], vy[i], &gx, &gy);
        fx[i] += gx;
        fy[i] += gy;
    }
}

/* Friction's loops (friction.h), in a function of their own: compiled
 * into bg_forces_compute beside the others, they changed how GCC compiled
 * those (1.3% more instructions in the frictionless loop at N = 1024,
 * counted by callgrind); apart, the frictionless loops are as they were.
 * Compiled for AVX2 and AVX-512 too (clones.h). */
BG_CLONED __attribute__((noinline))
static void friction_forces(bg_system *s, const double *vx, const double *vy, double advance,
                            const int harmonic, const int track, const int classed)
{
    if (s->threads > 1 && prepare(s))
        threaded(s, vx, vy, advance, harmonic, track, classed, 1);
    else
        single_thread_forces(s, vx, vy, advance, harmonic, track, classed, 1);
}

/* compiled for AVX2 and AVX-512 too (clones.h) */
BG_CLONED
void bg_forces_compute(bg_system *s, const double *vx, const double *vy, double advance)
{
    if (!bg_near_current(&s->nb))
        bg_near_filter(&s->nb, &s->box, s->x, s->y);
    const int harmonic = s->params.alpha == 2.0, track = s->events.tracking;
    const int classed = s->nb.classes > 0;
    if (s->mu > 0.0)
        friction_forces(s, vx, vy, advance, harmonic, track, classed);
    else if (s->threads > 1 && prepare(s))
        threaded(s, vx, vy, advance, harmonic, track, classed, 0);
    else
        DISPATCH(single_thread_forces, s, vx, vy, advance);
    if (s->kb > 0.0 && !s->motion->massless)  /* massless: v follows F */
        flow_drag(s, vx, vy);
}
