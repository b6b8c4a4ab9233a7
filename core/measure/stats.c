/* stats.c — online block averaging and the combination of runs (stats.h). */
#include <bagnold/stats.h>

#include <math.h>
#include <string.h>

void bg_average_init(bg_average *a)
{
    memset(a, 0, sizeof *a);
}

void bg_average_add(bg_average *a, double x)
{
    if (a->n == 0)
        a->shift = x;
    a->n++;
    double v = x - a->shift;
    for (int k = 0; k < BG_AVERAGE_LEVELS; k++) {
        bg_average_level *l = &a->level[k];
        if (l->n == 0)
            l->first = v;
        else
            l->lag += l->last * v;
        l->last = v;
        l->n++;
        l->sum += v;
        l->sum2 += v * v;
        if (!l->has_pending) {
            l->pending = v;
            l->has_pending = 1;
            return;
        }
        v = 0.5 * (l->pending + v);
        l->has_pending = 0;
    }
}

int64_t bg_average_count(const bg_average *a)
{
    return a->n;
}

double bg_average_mean(const bg_average *a)
{
    return a->n ? a->shift + a->level[0].sum / a->n : NAN;
}

static double level_error(const bg_average_level *l)
{
    double n = (double)l->n, mean = l->sum / n;
    double var = (l->sum2 / n - mean * mean) * n / (n - 1.0);
    return sqrt(fmax(var, 0.0) / n);
}

double bg_average_error_bound(const bg_average *a)
{
    if (a->n < 2)
        return NAN;
    double err = level_error(&a->level[0]);
    for (int k = 1; k < BG_AVERAGE_LEVELS && a->level[k].n >= BG_MIN_BLOCKS; k++)
        err = fmax(err, level_error(&a->level[k]));
    return err;
}

/* The lag-1 autocorrelation of a level's block means about their mean:
 * c1 / c0, with c1 = sum_i (x_i - m)(x_{i+1} - m) / n; 0 for a constant. */
static double level_rho(const bg_average_level *l)
{
    const double n = (double)l->n, m = l->sum / n;
    const double c0 = l->sum2 / n - m * m;
    const double c1 = (l->lag - m * (2.0 * l->sum - l->first - l->last) + (n - 1.0) * m * m) / n;
    return c0 > 0.0 ? c1 / c0 : 0.0;
}

/* Whether a level's block means are correlated beyond k standard errors
 * of a correlation of n uncorrelated values, 1 / sqrt(n). */
static int level_correlated(const bg_average_level *l, double k)
{
    return level_rho(l) > k / sqrt((double)l->n);
}

/* The naive error at a level, corrected for its blocks' lag-1 correlation
 * where that is significant: a correlation within its noise, inflated
 * as if real, would only add noise to the largest of the levels. */
static double level_error_corrected(const bg_average_level *l)
{
    const double rho = level_correlated(l, 2.0) ? level_rho(l) : 0.0;
    return rho < 1.0 ? level_error(l) * sqrt((1.0 + rho) / (1.0 - rho)) : INFINITY;
}

double bg_average_error(const bg_average *a)
{
    int top = -1;
    while (top + 1 < BG_AVERAGE_LEVELS && a->level[top + 1].n >= BG_MIN_BLOCKS)
        top++;
    if (top < 0)
        return NAN;
    /* still correlated at the longest blocks: not converged. At three
     * standard errors, so that a converged series is refused in 0.13% of
     * cases (two would refuse one of some 40 quantities in most runs) */
    if (level_correlated(&a->level[top], 3.0))
        return NAN;
    double err = 0.0;
    for (int k = 0; k <= top; k++)
        err = fmax(err, level_error_corrected(&a->level[k]));
    return err;
}

void bg_stats_series(const double *x, size_t n, size_t stride, double *mean, double *err)
{
    bg_average a;
    bg_average_init(&a);
    for (size_t k = 0; k < n; k++)
        bg_average_add(&a, x[k * stride]);
    *mean = bg_average_mean(&a);
    *err = bg_average_error(&a);
}

void bg_stats_combine(const double *m, const double *e, size_t n, double *mean, double *err)
{
    if (n == 0) {
        *mean = *err = NAN;
        return;
    }
    double sum = 0.0, sum_e2 = 0.0;
    for (size_t k = 0; k < n; k++) {
        sum += m[k];
        sum_e2 += e[k] * e[k];
    }
    *mean = sum / n;
    if (n == 1) {
        *err = e[0];
        return;
    }
    double var = 0.0;
    for (size_t k = 0; k < n; k++)
        var += (m[k] - *mean) * (m[k] - *mean);
    var /= n - 1.0;
    *err = fmax(sqrt(var / n), sqrt(sum_e2) / n);
}
