/* stats.c — online block averaging and the combination of runs. */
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

double bg_average_error(const bg_average *a)
{
    if (a->n < 2)
        return NAN;
    double err = level_error(&a->level[0]);
    for (int k = 1; k < BG_AVERAGE_LEVELS && a->level[k].n >= BG_MIN_BLOCKS; k++)
        err = fmax(err, level_error(&a->level[k]));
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
