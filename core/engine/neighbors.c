/* neighbors.c — O(N) cell-list construction of the Lees–Edwards Verlet list.
 *
 * Cells of width >= d_max + skin tile the box, nc >= 3 per side and at
 * most about 2 sqrt(N), so that memory goes by N, not by area. A disk
 * in cell (cx, cy) finds every partner within reach in the 3 x 3 block
 * around it; for a row across the top or bottom edge the block is centred
 * on x -/+ offset, where the sheared images of that row lie. */
#include "neighbors.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Each array with an entry per pair, for allocation, copying and growth
 * in one place. */
#define FOR_EACH_PAIR_ARRAY(X) \
    X(packed) X(dij2) X(j) X(image) X(contact) X(since) X(near.packed) X(near.pair)
/* and friction's, with nb->history only (bg_neighbors_keep_history) */
#define FOR_EACH_HISTORY_ARRAY(X) X(xi_x) X(xi_y) X(slip) X(roll)

static void *grow(void *p, size_t n, size_t size)
{
    return realloc(p, n > 0 ? n * size : 1);
}

/* Cells per side for box side L: cells at least reach wide, but no more
 * than about 4 N of them: a dilute box would otherwise take memory by its
 * area, not by N (computed in double: L / reach may exceed any int).
 * 0 when fewer than 3 fit. */
static int cells_per_side(const bg_neighbors *nb, double L)
{
    double nc = floor(L / nb->reach);
    if (!(nc >= 3))
        return 0;
    double nc_max = ceil(2.0 * sqrt((double)nb->N));
    return (int)(nc < nc_max ? nc : nc_max < 3 ? 3 : nc_max);
}

bg_status bg_neighbors_keep_history(bg_neighbors *nb)
{
    if (nb->history)
        return BG_OK;
    int ok = 1;
#define ALLOC(a) ok = ok && (nb->a = calloc(nb->capacity, sizeof *nb->a)) != NULL;
    FOR_EACH_HISTORY_ARRAY(ALLOC)
#undef ALLOC
    if (!ok) {
#define FREE(a) free(nb->a); nb->a = NULL;
        FOR_EACH_HISTORY_ARRAY(FREE)
#undef FREE
        return BG_ENOMEM;
    }
    nb->history = 1;
    return BG_OK;
}

bg_status bg_neighbors_init(bg_neighbors *nb, int N, double L, double d_max, double skin)
{
    memset(nb, 0, sizeof *nb);
    nb->N = N;
    nb->skin = skin;
    nb->reach = d_max + skin;
    nb->scale = 1.0;
    nb->near.scale = 1.0;
    nb->nc = cells_per_side(nb, L);
    if (nb->nc == 0)
        return BG_EBOX;
    nb->cw = L / nb->nc;
    nb->built_L = L;
    size_t ncell = (size_t)nb->nc * nb->nc;
    nb->cells_allocated = ncell;
    nb->start = calloc((size_t)N + 1, sizeof *nb->start);
    nb->near.start = calloc((size_t)N + 1, sizeof *nb->near.start);
    nb->near.skin = BG_NEAR_SKIN;
    nb->near.of_rebuild = -1;
    nb->checked_u = INFINITY;  /* no test yet: x0 and y0 may come from a stored state */
    nb->cell_start = calloc(ncell + 1, sizeof *nb->cell_start);
    nb->cell_item = calloc((size_t)N, sizeof *nb->cell_item);
    nb->cell_of = calloc((size_t)N, sizeof *nb->cell_of);
    nb->x0 = calloc((size_t)N, sizeof *nb->x0);
    nb->y0 = calloc((size_t)N, sizeof *nb->y0);
    nb->capacity = 4 * (size_t)N;
    int ok = 1;
#define ALLOC(a) ok = ok && (nb->a = calloc(nb->capacity, sizeof *nb->a)) != NULL;
    FOR_EACH_PAIR_ARRAY(ALLOC)
#undef ALLOC
    if (!ok || !nb->start || !nb->near.start || !nb->cell_start || !nb->cell_item
        || !nb->cell_of || !nb->x0 || !nb->y0) {
        bg_neighbors_free(nb);
        return BG_ENOMEM;
    }
    return BG_OK;
}

void bg_neighbors_free(bg_neighbors *nb)
{
    free(nb->start);
    free(nb->near.start);
#define FREE(a) free(nb->a);
    FOR_EACH_PAIR_ARRAY(FREE)
    FOR_EACH_HISTORY_ARRAY(FREE)
#undef FREE
    free(nb->cell_start);
    free(nb->cell_item);
    free(nb->cell_of);
    free(nb->x0);
    free(nb->y0);
    memset(nb, 0, sizeof *nb);
}

static void *dup(const void *src, size_t bytes)
{
    void *p = malloc(bytes ? bytes : 1);
    if (p)
        memcpy(p, src, bytes);
    return p;
}

bg_status bg_neighbors_copy(bg_neighbors *dst, const bg_neighbors *src)
{
    size_t N = (size_t)src->N, ncell = (size_t)src->nc * src->nc, cap = src->capacity;
    *dst = *src;
    dst->start = dup(src->start, (N + 1) * sizeof *src->start);
    dst->near.start = dup(src->near.start, (N + 1) * sizeof *src->near.start);
    int ok = 1;
#define DUP(a) ok = (dst->a = dup(src->a, cap * sizeof *src->a)) != NULL && ok;
    FOR_EACH_PAIR_ARRAY(DUP)
    if (src->history) {
        FOR_EACH_HISTORY_ARRAY(DUP)
    }
#undef DUP
    dst->cell_start = dup(src->cell_start, (ncell + 1) * sizeof *src->cell_start);
    dst->cells_allocated = ncell;
    dst->cell_item = dup(src->cell_item, N * sizeof *src->cell_item);
    dst->cell_of = dup(src->cell_of, N * sizeof *src->cell_of);
    dst->x0 = dup(src->x0, N * sizeof *src->x0);
    dst->y0 = dup(src->y0, N * sizeof *src->y0);
    if (!ok || !dst->start || !dst->near.start || !dst->cell_start || !dst->cell_item
        || !dst->cell_of || !dst->x0 || !dst->y0) {
        bg_neighbors_free(dst);
        return BG_ENOMEM;
    }
    return BG_OK;
}

static int cell_column(const bg_neighbors *nb, double x, double L)
{
    int c = (int)((x + 0.5 * L) / nb->cw);
    return c < 0 ? 0 : c >= nb->nc ? nb->nc - 1 : c;
}

static void bin_disks(bg_neighbors *nb, double L, const double *x, const double *y)
{
    const int nc = nb->nc;
    int32_t *count = nb->cell_start;
    memset(count, 0, ((size_t)nc * nc + 1) * sizeof *count);
    for (int i = 0; i < nb->N; i++) {
        int c = cell_column(nb, y[i], L) * nc + cell_column(nb, x[i], L);
        nb->cell_of[i] = c;
        count[c + 1]++;
    }
    for (int c = 0; c < nc * nc; c++)
        count[c + 1] += count[c];
    /* fill, then shift starts back: cell_start[c] ends as the first slot */
    for (int i = 0; i < nb->N; i++)
        nb->cell_item[count[nb->cell_of[i]]++] = i;
    for (int c = nc * nc; c > 0; c--)
        count[c] = count[c - 1];
    count[0] = 0;
}

bg_status bg_neighbors_reserve(bg_neighbors *nb, size_t cap)
{
    if (cap <= nb->capacity)
        return BG_OK;
    /* each array is grown in place; one that fails leaves the others
     * larger than capacity says, which is harmless */
#define GROW(a)                                             \
    {                                                       \
        void *p = grow(nb->a, cap, sizeof *nb->a);          \
        if (!p)                                             \
            return BG_ENOMEM;                               \
        nb->a = p;                                          \
    }
    FOR_EACH_PAIR_ARRAY(GROW)
    if (nb->history) {
        FOR_EACH_HISTORY_ARRAY(GROW)
    }
#undef GROW
    nb->capacity = cap;
    return BG_OK;
}

/* Appends pair (i, j) with image code; grows the arrays as needed. */
static bg_status push_pair(bg_neighbors *nb, int32_t j, uint8_t code)
{
    if (nb->npairs == nb->capacity) {
        bg_status st = bg_neighbors_reserve(nb, 2 * nb->capacity + 16);
        if (st != BG_OK)
            return st;
    }
    nb->j[nb->npairs] = j;
    nb->image[nb->npairs] = code;
    nb->contact[nb->npairs] = 0;
    nb->since[nb->npairs] = NAN;
    nb->npairs++;
    return BG_OK;
}

/* Sorts row [a, b) by partner, carrying the image codes (rows are short). */
static void sort_row(bg_neighbors *nb, size_t a, size_t b)
{
    for (size_t k = a + 1; k < b; k++) {
        int32_t j = nb->j[k];
        uint8_t c = nb->image[k];
        size_t m = k;
        for (; m > a && nb->j[m - 1] > j; m--) {
            nb->j[m] = nb->j[m - 1];
            nb->image[m] = nb->image[m - 1];
        }
        nb->j[m] = j;
        nb->image[m] = c;
    }
}

/* A pair in contact before the rebuild, or with a tangential spring, to
 * be found again after it. The spring is keyed by the pair's two disks,
 * as the contact is: renumbered with them, and turned round (xi -> -xi,
 * the elongation of the other disk's contact point) when the renumbering
 * swaps which of the two comes first. Its image may change with the
 * wrap; r_ij, and so xi, do not. */
typedef struct held {
    int32_t i, j;
    int contact;
    double since;
    double xi_x, xi_y, slip, roll;
} held;

static int holds(const bg_neighbors *nb, size_t k)
{
    return nb->contact[k] || (nb->history && bg_neighbors_has_history(nb, k));
}

static bg_status hold_contacts(const bg_neighbors *nb, held **out, size_t *count)
{
    size_t n = 0;
    if (nb->history)
        for (size_t k = 0; k < nb->npairs; k++)
            n += (size_t)holds(nb, k);
    else
        for (size_t k = 0; k < nb->npairs; k++)
            n += nb->contact[k];
    *count = n;
    *out = NULL;
    if (n == 0)
        return BG_OK;
    held *h = malloc(n * sizeof *h);
    if (!h)
        return BG_ENOMEM;
    size_t m = 0;
    for (int i = 0; i < nb->N; i++)
        for (int32_t k = nb->start[i]; k < nb->start[i + 1]; k++)
            if (holds(nb, (size_t)k)) {
                h[m] = (held){i, nb->j[k], nb->contact[k], nb->since[k], 0.0, 0.0, 0.0, 0.0};
                if (nb->history) {
                    h[m].xi_x = nb->xi_x[k];
                    h[m].xi_y = nb->xi_y[k];
                    h[m].slip = nb->slip[k];
                    h[m].roll = nb->roll[k];
                }
                m++;
            }
    *out = h;
    return BG_OK;
}

static void restore_contacts(bg_neighbors *nb, held *h, size_t n, const int32_t *renumber)
{
    for (size_t m = 0; m < n; m++) {
        double turn = 1.0;
        if (renumber) {
            int32_t a = renumber[h[m].i], b = renumber[h[m].j];
            h[m].i = a < b ? a : b;
            h[m].j = a < b ? b : a;
            turn = a < b ? 1.0 : -1.0;
        }
        for (int32_t k = nb->start[h[m].i]; k < nb->start[h[m].i + 1]; k++)
            if (nb->j[k] == h[m].j) {
                if (h[m].contact) {
                    nb->contact[k] = 1;
                    nb->since[k] = h[m].since;
                }
                if (nb->history) {
                    nb->xi_x[k] = turn * h[m].xi_x;
                    nb->xi_y[k] = turn * h[m].xi_y;
                    nb->slip[k] = h[m].slip;
                    /* along t_hat, which the swap turns; an unused one stays +0, as a
                     * state without rolling resistance loads it */
                    nb->roll[k] = h[m].roll != 0.0 ? turn * h[m].roll : 0.0;
                }
                break;
            }
    }
}

/* The distinct radii, at most BG_PAIR_RADII of them; 0 if there are more. */
static int distinct_radii(const double *rad, int N, double *radii)
{
    int n = 0;
    for (int i = 0; i < N; i++) {
        int r = 0;
        while (r < n && radii[r] != rad[i])
            r++;
        if (r == n && n++ == BG_PAIR_RADII)
            return 0;
        radii[r] = rad[i];
    }
    return n;
}

static int radius_index(const double *radii, double r)
{
    int a = 0;
    while (radii[a] != r)
        a++;
    return a;
}

/* The class of radii a <= b of n: 0, ..., n (n + 1) / 2 - 1. */
static int pair_class(int a, int b, int n)
{
    if (a > b) {
        int t = a;
        a = b;
        b = t;
    }
    return a * n - a * (a - 1) / 2 + (b - a);
}

void bg_neighbors_pack(bg_neighbors *nb, const double *rad)
{
    double radii[BG_PAIR_RADII];
    const int n = distinct_radii(rad, nb->N, radii);
    nb->classes = n * (n + 1) / 2;
    for (int a = 0; a < n; a++)
        for (int b = a; b < n; b++) {
            const int c = pair_class(a, b, n);
            const double dij = radii[a] + radii[b];  /* as rad[i] + rad[j], either order */
            nb->class_d[c] = dij;
            nb->class_d2[c] = dij * dij;
            nb->class_inv_d[c] = 1.0 / dij;
        }
    for (int i = 0; i < nb->N; i++) {
        const int a = n ? radius_index(radii, rad[i]) : 0;
        for (int32_t k = nb->start[i]; k < nb->start[i + 1]; k++) {
            const int32_t j = nb->j[k];
            const int cls = n ? pair_class(a, radius_index(radii, rad[j]), n) : 0;
            const uint64_t kind = (uint64_t)(nb->image[k] * BG_PAIR_CLASSES + cls);
            const double dij = rad[i] + rad[j];
            nb->packed[k] = (uint64_t)i | (uint64_t)j << 28 | kind << 59;
            nb->dij2[k] = dij * dij;
        }
    }
}

void bg_neighbors_cell_order(bg_neighbors *nb, const bg_box *box, const double *x,
                             const double *y, int32_t *order)
{
    bin_disks(nb, box->L, x, y);
    for (int k = 0; k < nb->N; k++)
        order[k] = nb->cell_item[k];
}

/* The image of j nearest to i for disks inside the box and an offset in
 * [-L/2, L/2), as at a rebuild: then one fold per axis is enough, and
 * comparisons make it, where bg_box_min_image takes separations of any
 * size with two divisions and two calls of nearbyint (a fifth of a
 * rebuild). The two differ only at half a box, far beyond any listed
 * pair. n: boxes j's image was moved up; m: boxes along x. */
static inline void nearest_image(const bg_box *box, double *dx, double *dy, int *n, int *m)
{
    const double L = box->L, half = 0.5 * L;
    *n = (*dy > half) - (*dy < -half);
    *dy -= *n * L;
    *dx -= *n * box->offset;
    *m = (*dx > half) - (*dx < -half);
    *dx -= *m * L;
}

/* The grid for box side L, which a barostat changes (barostat.h): the
 * cells of init's rule for this L, more memory for them if needed. */
static bg_status fit_grid(bg_neighbors *nb, double L)
{
    const int nc = cells_per_side(nb, L);
    if (nc == 0)
        return BG_EBOX;
    const size_t ncell = (size_t)nc * nc;
    if (ncell > nb->cells_allocated) {
        int32_t *more = realloc(nb->cell_start, (ncell + 1) * sizeof *more);
        if (!more)
            return BG_ENOMEM;
        nb->cell_start = more;
        nb->cells_allocated = ncell;
    }
    nb->nc = nc;
    nb->cw = L / nc;
    nb->scale = 1.0;
    nb->built_L = L;
    return BG_OK;
}

/* Long by design: the rebuild's passes (cells, order, pairs, contacts
 * carried over) in the order they run; each is a loop the profile watches. */
bg_status bg_neighbors_build(bg_neighbors *nb, const bg_box *box, const double *x,
                             const double *y, const double *rad, const int32_t *renumber)
{
    const double L = box->L, skin = nb->skin;
    bg_status st = fit_grid(nb, L);
    if (st != BG_OK)
        return st;
    const int nc = nb->nc;
    held *kept;
    size_t nkept;
    st = hold_contacts(nb, &kept, &nkept);
    if (st != BG_OK)
        return st;

    bin_disks(nb, L, x, y);
    nb->npairs = 0;
    for (int i = 0; i < nb->N && st == BG_OK; i++) {
        nb->start[i] = (int32_t)nb->npairs;
        int cy = nb->cell_of[i] / nc, cx = nb->cell_of[i] % nc;
        for (int dr = -1; dr <= 1 && st == BG_OK; dr++) {
            int row = cy + dr, centre = cx;
            if (row == nc) {           /* row 0 seen through the top edge */
                double u = x[i] - box->offset;
                row = 0;
                centre = cell_column(nb, u - L * floor(u / L + 0.5), L);
            } else if (row == -1) {    /* row nc-1 seen through the bottom */
                double u = x[i] + box->offset;
                row = nc - 1;
                centre = cell_column(nb, u - L * floor(u / L + 0.5), L);
            }
            for (int dc = -1; dc <= 1 && st == BG_OK; dc++) {
                int col = (centre + dc + nc) % nc, c = row * nc + col;
                int32_t s = nb->cell_start[c];
                const int32_t end = nb->cell_start[c + 1];
                /* a cell's disks ascend (bin_disks): pass over those <= i,
                 * which a cell before i's holds all of */
                if (s == end || nb->cell_item[end - 1] <= i)
                    continue;
                while (nb->cell_item[s] <= i)
                    s++;
                for (; s < end; s++) {
                    int32_t j = nb->cell_item[s];
                    double dx = x[i] - x[j], dy = y[i] - y[j];
                    int n, m;
                    nearest_image(box, &dx, &dy, &n, &m);
                    double reach = rad[i] + rad[j] + skin;
                    if (dx * dx + dy * dy >= reach * reach)
                        continue;
                    st = push_pair(nb, j, (uint8_t)((m + 1) * 3 + (n + 1)));
                    if (st != BG_OK)
                        break;
                }
            }
        }
        sort_row(nb, nb->start[i], nb->npairs);
    }
    nb->start[nb->N] = (int32_t)nb->npairs;
    if (st == BG_OK) {
        bg_neighbors_pack(nb, rad);
        if (nb->history) {  /* no spring but those carried over */
            memset(nb->xi_x, 0, nb->npairs * sizeof *nb->xi_x);
            memset(nb->xi_y, 0, nb->npairs * sizeof *nb->xi_y);
            memset(nb->slip, 0, nb->npairs * sizeof *nb->slip);
            memset(nb->roll, 0, nb->npairs * sizeof *nb->roll);
        }
        restore_contacts(nb, kept, nkept, renumber);
        memcpy(nb->x0, x, (size_t)nb->N * sizeof *x);
        memcpy(nb->y0, y, (size_t)nb->N * sizeof *y);
        nb->dgamma = 0.0;
        nb->rebuilds++;
        bg_neighbors_checked(nb, 0.0);  /* u = 0 for every disk */
    }
    free(kept);
    return st;
}

int bg_neighbors_may_be_stale(const bg_neighbors *nb, double max_u, double move)
{
    const double g = fabs(nb->dgamma - nb->checked_dgamma);
    /* each step's rounding of positions, some ulps of the box side */
    const double ulps = 8.0 * DBL_EPSILON * nb->cw * nb->nc;
    const double rounding = 1e-12 + ulps * (double)(nb->checked_steps + 1);
    const double bound = (nb->checked_u + nb->checked_path + move) / (1.0 - g) + rounding;
    return !(g < 0.5 && bound < max_u);  /* NaN and infinity too */
}

void bg_neighbors_unchecked_step(bg_neighbors *nb, double move)
{
    nb->checked_path += move;
    nb->checked_steps++;
}

void bg_neighbors_checked(bg_neighbors *nb, double u)
{
    nb->checked_u = u;
    nb->checked_dgamma = nb->dgamma;
    nb->checked_path = 0.0;
    nb->checked_steps = 0;
}

double bg_neighbors_max_displacement(const bg_neighbors *nb)
{
    double g = fabs(nb->dgamma);
    double stretch = sqrt(1.0 + 0.25 * g * g) - 0.5 * g;
    return 0.5 * (nb->skin - (1.0 - stretch * nb->scale) * nb->reach);
}

void bg_neighbors_rescale(bg_neighbors *nb, double s)
{
    nb->scale *= s;
    nb->checked_u *= s;
    nb->checked_path *= s;
    nb->near.path *= s;
    nb->near.scale *= s;
}

void bg_neighbors_shifts(const bg_box *box, double rate,
                         double sx[9], double sy[9], double svx[9])
{
    for (int m = -1; m <= 1; m++)
        for (int n = -1; n <= 1; n++) {
            int c = (m + 1) * 3 + (n + 1);
            sx[c] = -m * box->L - n * box->offset;
            sy[c] = -n * box->L;
            svx[c] = -n * rate * box->L;
        }
}
