/* measure.c — sampling runs and their averages (definitions in measure.h).
 *
 * The averaging window is the paper's (the samples after a fixed fraction
 * `discard`) or, with BG_DISCARD_AUTO, the one the detector chooses
 * (equilibration.h) for each of p, sigma and E = E_el + E_kin: the latest
 * of the three starts, so that none of them is averaged over its own
 * transient. A measurement to a target error grows by chunks; after each,
 * the window is chosen afresh over all the samples so far and every
 * average and block error recomputed from it (block() starts its blocks at
 * the window's first sample), so an error never rests on blocks that
 * straddle a discarded transient, and longer blocks join the estimate as
 * soon as there are BG_MIN_BLOCKS of them (stats.h). The run stops at the
 * first chunk end where every error is within its target (and, under the
 * automatic discard, the window is steady). */
#include <bagnold/measure.h>
#include "equilibration.h"
#include "integrate.h"
#include "system_impl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BG_NAME(q, unit, doc, in_sample) #q,
#define BG_UNIT(q, unit, doc, in_sample) unit,
#define BG_DOC(q, unit, doc, in_sample) doc,
const char *const bg_quantity_names[BG_NQUANTITIES] = {BG_QUANTITIES(BG_NAME)};
const char *const bg_quantity_units[BG_NQUANTITIES] = {BG_QUANTITIES(BG_UNIT)};
const char *const bg_quantity_docs[BG_NQUANTITIES] = {BG_QUANTITIES(BG_DOC)};
#undef BG_NAME
#undef BG_UNIT
#undef BG_DOC

/* Steps per progress call: about 2^22 particle-steps, a few ms. */
static int64_t chunk_steps(const bg_system *s)
{
    int64_t c = (INT64_C(1) << 22) / s->N;
    return c < 1 ? 1 : c;
}

bg_status bg_advance(bg_system *s, int64_t steps, bg_progress_fn progress, void *user)
{
    const int64_t chunk = chunk_steps(s);
    for (int64_t done = 0; done < steps;) {
        int64_t n = steps - done < chunk ? steps - done : chunk;
        bg_status st = bg_integrate(s, n);
        if (st != BG_OK)
            return st;
        done += n;
        if (progress && progress(user, s, (double)done / steps)) {
            snprintf(s->error, sizeof s->error, "interrupted at step %lld", (long long)s->steps);
            return BG_EINTERRUPT;
        }
    }
    return BG_OK;
}

static bg_status steps_for(bg_system *s, double amount, double per_step, const char *what,
                           int64_t *steps)
{
    if (!(amount >= 0.0 && isfinite(amount))) {
        snprintf(s->error, sizeof s->error, "%s = %g: must be finite and >= 0", what, amount);
        return BG_EINVAL;
    }
    if (amount > 0.0 && !(per_step > 0.0)) {
        snprintf(s->error, sizeof s->error,
                 "%s = %g cannot be reached at rate 0: give a time or a number of steps",
                 what, amount);
        return BG_EINVAL;
    }
    double n = amount > 0.0 ? ceil(amount / per_step - 1e-9) : 0.0;
    if (n > 9e18) {
        snprintf(s->error, sizeof s->error, "%s = %g needs more than 9e18 steps", what, amount);
        return BG_EINVAL;
    }
    *steps = (int64_t)n;
    return BG_OK;
}

bg_status bg_steps_for_strain(bg_system *s, double strain, int64_t *steps)
{
    return steps_for(s, strain, s->params.rate * s->dt, "strain", steps);
}

bg_status bg_steps_for_time(bg_system *s, double time, int64_t *steps)
{
    return steps_for(s, time, s->dt, "time", steps);
}

static bg_event_mark mark_events(const bg_events *ev)
{
    return (bg_event_mark){ev->starts, ev->durations, ev->duration_sum};
}

void bg_measurement_free(bg_measurement *m)
{
    free(m->series);
    free(m->marks);
    free(m->theta_at);
    memset(m, 0, sizeof *m);
}

double bg_quantity_in_sample(const bg_sample *x, bg_quantity q, double b)
{
    switch (q) {  /* the rows' own expressions (measure.h) */
#define BG_IN_SAMPLE(q, unit, doc, in_sample) case BG_Q_##q: return in_sample;
    BG_QUANTITIES(BG_IN_SAMPLE)
#undef BG_IN_SAMPLE
    default: return NAN;
    }
}

int bg_quantity_relative(bg_quantity q)
{
    const char *name = bg_quantity_names[q];
    return name[0] == 'B' || !strncmp(name, "dp", 2) || q == BG_Q_sigma_dev
           || strcmp(bg_quantity_units[q], "1") != 0;
}

/* The series the detector judges: p, sigma and E = E_el + E_kin. */
static const size_t judged = 3;

static double judged_term(const bg_sample *x, size_t j)
{
    return j == 0 ? bg_tensor_pressure(x->total)
           : j == 1 ? bg_tensor_shear(x->total) : x->E_el + x->E_kin;
}

/* The detector's candidate starts: every 1% of the samples, or where a
 * histogram was kept, every snap_every samples or a multiple of it so that
 * a run grown by many chunks still has at most some 200 candidates (each
 * costs a pass over its tail). */
static size_t candidate_step(const bg_measurement *m)
{
    if (m->snap_every > 0) {
        const size_t every = (size_t)m->snap_every, most = 200 * every;
        return every * ((m->nseries + most - 1) / most > 1 ? (m->nseries + most - 1) / most : 1);
    }
    return m->nseries / 100 > 1 ? m->nseries / 100 : 1;
}

/* What the detector finds in p, sigma and E: the latest of their
 * detected starts over all samples (the largest discard of the three),
 * and in the window from `first` the largest g and the largest drift of
 * those whose error is known; whether the stresses' errors are (E's, a
 * hot or dilute flow's kinetic energy wandering for strains, converges
 * later than theirs, and where it has not it judges nothing). */
typedef struct verdict {
    size_t start;
    double g, drift;
    int stresses_known;
} verdict;

static verdict detect(const bg_measurement *m, size_t first)
{
    const size_t n = m->nseries;
    double *x = malloc((n ? n : 1) * sizeof *x);
    verdict v = {0, NAN, NAN, 1};
    if (!x || n == 0) {
        free(x);
        return v;
    }
    for (size_t j = 0; j < judged; j++) {
        for (size_t k = 0; k < n; k++)
            x[k] = judged_term(&m->series[k], j);
        bg_equil e = bg_equil_detect(x, n, 1, candidate_step(m));
        const double g = bg_equil_inefficiency(x + first, n - first, 1);
        const double drift = fabs(bg_equil_drift(x + first, n - first, 1));
        v.start = e.start > v.start ? e.start : v.start;
        if (j < 2)
            v.stresses_known = v.stresses_known && isfinite(g);
        if (isfinite(g) && !(g <= v.g))  /* the largest known (NaN: none known) */
            v.g = g;
        if (isfinite(drift) && !(drift <= v.drift))
            v.drift = drift;
    }
    free(x);
    return v;
}

/* The window's description: discard and measured strain, g, n_eff and
 * whether the detected transient leaves the run steady. */
static void describe_window(bg_measurement *m, size_t first)
{
    bg_estimate *q = m->q;
    const size_t n = m->nseries;
    const verdict v = detect(m, first);
    /* the strain of one sampling interval: samples are `every` steps apart */
    const double per = n >= 2 ? (m->series[n - 1].strain - m->series[0].strain) / (n - 1.0)
                              : NAN;
    q[BG_Q_discarded].mean = per * (double)first;
    q[BG_Q_measured].mean = per * (double)m->done / (double)m->every;
    q[BG_Q_g].mean = v.g;
    q[BG_Q_n_eff].mean = (double)(n - first) / v.g;
    /* a window whose stresses' errors are not known cannot be shown steady */
    q[BG_Q_steady].mean = v.start <= BG_STEADY_MAX_TRANSIENT * n && v.stresses_known
                          && v.drift <= BG_STEADY_MAX_DRIFT ? 1.0 : 0.0;
}

/* Mean and block error of f(k) over samples [a, n). */
typedef double (*term_fn)(const bg_measurement *m, size_t k, const void *ctx);

static bg_estimate block(const bg_measurement *m, size_t a, term_fn f, const void *ctx)
{
    bg_average avg;
    bg_average_init(&avg);
    for (size_t k = a; k < m->nseries; k++)
        bg_average_add(&avg, f(m, k, ctx));
    return (bg_estimate){bg_average_mean(&avg), bg_average_error(&avg)};
}

typedef struct direct_ctx {
    bg_quantity q;
    double b;
} direct_ctx;

static double direct_term(const bg_measurement *m, size_t k, const void *ctx)
{
    const direct_ctx *c = ctx;
    return bg_quantity_in_sample(&m->series[k], c->q, c->b);
}

/* Linearised ratio y/x around the means: (y_k - r x_k) / <x>. */
typedef struct ratio_ctx {
    bg_quantity y, x;
    double b, r, xmean;
} ratio_ctx;

static double ratio_term(const bg_measurement *m, size_t k, const void *ctx)
{
    const ratio_ctx *c = ctx;
    const bg_sample *s = &m->series[k];
    return (bg_quantity_in_sample(s, c->y, c->b) - c->r * bg_quantity_in_sample(s, c->x, c->b)) / c->xmean;
}

/* Linearised sigma_dev = sqrt(dp^2 + s^2): (dp dp_k + s s_k) / sigma_dev. */
typedef struct dev_ctx {
    double b, dp, s, dev;
} dev_ctx;

static double dev_term(const bg_measurement *m, size_t k, const void *ctx)
{
    const dev_ctx *c = ctx;
    const bg_sample *s = &m->series[k];
    return (c->dp * bg_quantity_in_sample(s, BG_Q_dp, c->b) + c->s * bg_quantity_in_sample(s, BG_Q_Bs, c->b)) / c->dev;
}

/* Events between samples k-1 and k: starts per time per disk. */
static double rate_term(const bg_measurement *m, size_t k, const void *ctx)
{
    (void)ctx;
    double dt = m->series[k].time - m->series[k - 1].time;
    return (double)(m->marks[k].starts - m->marks[k - 1].starts) / (m->N * dt);
}

/* Durations between samples k-1 and k, linearised ratio sum / count. */
typedef struct dur_ctx {
    double tau, nmean;
} dur_ctx;

static double dur_term(const bg_measurement *m, size_t k, const void *ctx)
{
    const dur_ctx *c = ctx;
    double sum = m->marks[k].duration_sum - m->marks[k - 1].duration_sum;
    double n = (double)(m->marks[k].durations - m->marks[k - 1].durations);
    return (sum - c->tau * n) / c->nmean;
}

void bg_measurement_average(bg_measurement *m, size_t first)
{
    const double b = m->rate > 0.0 ? 1.0 / (m->rate * m->rate) : NAN;
    size_t a = first;
    if (a >= m->nseries && m->nseries > 0)
        a = m->nseries - 1;
    m->used = (int64_t)(m->nseries - a);
    const bg_estimate met = m->q[BG_Q_target_met];
    for (int q = 0; q < BG_NQUANTITIES; q++)
        m->q[q] = (bg_estimate){NAN, NAN};
    m->q[BG_Q_target_met] = met;
    if (m->nseries == 0)
        return;
    describe_window(m, a);

    for (int q = 0; q < BG_NQUANTITIES; q++) {
        direct_ctx c = {(bg_quantity)q, b};
        if (!isnan(bg_quantity_in_sample(&m->series[a], (bg_quantity)q, 1.0)))
            m->q[q] = block(m, a, direct_term, &c);
    }
    bg_estimate *q = m->q;
    ratio_ctx mu = {BG_Q_Bs, BG_Q_Bp, b, q[BG_Q_Bs].mean / q[BG_Q_Bp].mean, q[BG_Q_Bp].mean};
    q[BG_Q_mu] = (bg_estimate){mu.r, block(m, a, ratio_term, &mu).err};
    double p = q[BG_Q_p].mean;
    q[BG_Q_I].mean = m->rate / sqrt(p);
    q[BG_Q_I].err = 0.5 * q[BG_Q_I].mean * q[BG_Q_p].err / p;
    dev_ctx dev = {b, q[BG_Q_dp].mean, q[BG_Q_Bs].mean, hypot(q[BG_Q_dp].mean, q[BG_Q_Bs].mean)};
    q[BG_Q_sigma_dev] = (bg_estimate){dev.dev, block(m, a, dev_term, &dev).err};

    /* events: intervals between consecutive used samples */
    size_t e = a + 1;
    if (e < m->nseries) {
        q[BG_Q_nu_coll] = block(m, e, rate_term, NULL);
        double n = (double)(m->marks[m->nseries - 1].durations - m->marks[a].durations);
        double sum = m->marks[m->nseries - 1].duration_sum - m->marks[a].duration_sum;
        if (n > 0) {
            dur_ctx d = {sum / n, n / (double)(m->nseries - e)};
            q[BG_Q_tau_dur] = (bg_estimate){d.tau, block(m, e, dur_term, &d).err};
        }
    }
}

bg_status bg_measurement_reserve(bg_measurement *m, size_t cap)
{
    if (cap > BG_MAX_SAMPLES + 1)  /* also keeps cap * sizeof from wrapping */
        return BG_EINVAL;
    bg_sample *s = realloc(m->series, (cap ? cap : 1) * sizeof *s);
    if (!s)
        return BG_ENOMEM;
    m->series = s;
    bg_event_mark *k = realloc(m->marks, (cap ? cap : 1) * sizeof *k);
    if (!k)
        return BG_ENOMEM;
    m->marks = k;
    return BG_OK;
}

bg_status bg_measurement_reserve_snaps(bg_measurement *m, size_t n)
{
    if (n > BG_MAX_SAMPLES + 1)
        return BG_EINVAL;
    int64_t *t = realloc(m->theta_at, (n ? n : 1) * BG_THETA_BINS * sizeof *t);
    if (!t)
        return BG_ENOMEM;
    m->theta_at = t;
    return BG_OK;
}

/* The window's first sample where it is chosen at the end (the detector's,
 * or the fixed fraction of a grown run rounded up to a histogram's sample),
 * and the histogram there. */
static void choose_window(bg_measurement *m)
{
    if (m->snap_every == 0 || m->nsnap == 0)
        return;
    const size_t every = (size_t)m->snap_every;
    size_t first;
    if (m->discard < 0) {
        first = detect(m, 0).start;
    } else {
        first = (size_t)floor(m->discard * m->nseries);
        first = (first + every - 1) / every * every;
    }
    size_t j = first / every < m->nsnap ? first / every : m->nsnap - 1;
    m->first = j * every;
    memcpy(m->theta0, &m->theta_at[j * BG_THETA_BINS], sizeof m->theta0);
}

/* Whether every targeted error is within its target, and, under the
 * automatic discard, the window steady: where the detector finds the run
 * still relaxing, its errors rest on a drifting mean and meet no target,
 * so a run with strain left to its max_steps goes on. */
static int targets_met(const bg_measurement *m)
{
    if (m->discard < 0 && !(m->q[BG_Q_steady].mean == 1))
        return 0;
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        if (isnan(m->target[q]))
            continue;
        const double bound = bg_quantity_relative((bg_quantity)q)
                             ? m->target[q] * fabs(m->q[q].mean) : m->target[q];
        if (!(m->q[q].err <= bound))
            return 0;
    }
    return 1;
}

/* The histogram of the used samples' window, and the averages. */
static void finish(bg_system *s, bg_measurement *m)
{
    choose_window(m);
    int64_t total = 0;
    for (int b = 0; b < BG_THETA_BINS; b++)
        total += s->events.hist[b] - m->theta0[b];
    m->theta_events = total;
    for (int b = 0; b < BG_THETA_BINS; b++)
        m->theta_density[b] = total ? (double)(s->events.hist[b] - m->theta0[b])
                                          / (total * (360.0 / BG_THETA_BINS)) : 0.0;
    bg_system_track_events(s, m->was_tracking);
    bg_measurement_average(m, m->first);
    m->q[BG_Q_target_met] = (bg_estimate){m->chunk > 0 ? targets_met(m) : NAN, NAN};
}

/* Samples from m->nseries on; the loop both bg_measure and a resume run. */
static bg_status sample(bg_system *s, const bg_measure_opts *o, bg_measurement *m)
{
    const size_t nsamples = (size_t)(m->steps / m->every);
    const int64_t chunk = chunk_steps(s);
    bg_status st = BG_OK;
    for (size_t k = m->nseries; k < nsamples && st == BG_OK; k++) {
        for (int64_t left = m->every; left > 0 && st == BG_OK;) {
            int64_t n = left < chunk ? left : chunk;
            st = bg_integrate(s, n);
            left -= n;
            m->done += n;
            if (st == BG_OK && o->progress && o->progress(o->user, s, (double)m->done / m->steps)) {
                snprintf(s->error, sizeof s->error, "interrupted at step %lld",
                         (long long)s->steps);
                st = BG_EINTERRUPT;
            }
        }
        if (st != BG_OK)
            break;
        bg_observe(s, &m->series[k]);
        m->marks[k] = mark_events(&s->events);
        m->nseries = k + 1;
        if (k == m->first)
            memcpy(m->theta0, s->events.hist, sizeof m->theta0);
        if (m->snap_every > 0 && k % (size_t)m->snap_every == 0) {
            if (bg_measurement_reserve_snaps(m, m->nsnap + 1) != BG_OK) {
                snprintf(s->error, sizeof s->error, "out of memory for the histograms");
                st = BG_ENOMEM;
                break;
            }
            memcpy(&m->theta_at[m->nsnap++ * BG_THETA_BINS], s->events.hist,
                   sizeof m->theta0);
        }
        if (o->on_sample)
            st = o->on_sample(o->user, s, m);
    }
    if (st == BG_OK && m->done < m->steps) {  /* the tail shorter than one interval */
        st = bg_advance(s, m->steps - m->done, NULL, NULL);
        if (st == BG_OK)
            m->done = m->steps;
    }
    return st;
}

/* Samples to the end of the plan; a run to a target then grows by a
 * chunk at a time while a target is missed and a chunk more fits. */
static bg_status run_plan(bg_system *s, const bg_measure_opts *o, bg_measurement *m)
{
    for (;;) {
        bg_status st = sample(s, o, m);
        if (st != BG_OK || m->chunk == 0 || m->steps + m->chunk > m->max_steps)
            return st;
        choose_window(m);
        bg_measurement_average(m, m->first);
        if (targets_met(m))
            return st;
        if (bg_measurement_reserve(m, (size_t)((m->steps + m->chunk) / m->every) + 1) != BG_OK) {
            snprintf(s->error, sizeof s->error, "out of memory for the samples");
            return BG_ENOMEM;
        }
        m->steps += m->chunk;
    }
}

/* The plan's targets and chunks, and where the window's histograms are
 * kept; BG_EINVAL (s->error says why) for a plan that cannot run. */
static bg_status plan_window(bg_system *s, const bg_measure_opts *o, bg_measurement *m)
{
    for (int q = 0; q < BG_NQUANTITIES; q++)
        m->target[q] = o->target ? o->target[q] : NAN;
    const size_t nsamples = (size_t)(o->steps / o->every);
    if (o->target) {
        m->chunk = nsamples * o->every;
        m->max_steps = o->max_steps;
        if (m->chunk < 1 || o->max_steps < m->chunk
            || o->max_steps / o->every > (int64_t)BG_MAX_SAMPLES) {
            snprintf(s->error, sizeof s->error, "a measurement to a target needs chunks of at "
                     "least one sample, and a longest run (%lld steps) of at least one chunk "
                     "(%lld) and at most %zu samples", (long long)o->max_steps,
                     (long long)m->chunk, BG_MAX_SAMPLES);
            return BG_EINVAL;
        }
        m->steps = m->chunk;
    }
    if (o->target || o->discard < 0)
        m->snap_every = nsamples / 100 > 1 ? (int64_t)(nsamples / 100) : 1;
    return BG_OK;
}

bg_status bg_measure_check_discard(double discard, char *msg, size_t len)
{
    if ((discard >= 0.0 && discard < 1.0) || discard == BG_DISCARD_AUTO)
        return BG_OK;
    snprintf(msg, len, "discard = %g: must be a fraction in [0, 1) (of the samples dropped "
             "before the window), or \"auto\" (the detector's choice)", discard);
    return BG_EINVAL;
}

bg_status bg_measure(bg_system *s, const bg_measure_opts *o, bg_measurement *m)
{
    memset(m, 0, sizeof *m);
    m->rate = s->params.rate;
    m->N = s->N;
    if (bg_measure_check_discard(o->discard, s->error, sizeof s->error) != BG_OK)
        return BG_EINVAL;
    if (o->steps < 0 || o->every < 1) {
        snprintf(s->error, sizeof s->error, "steps (%lld) must be >= 0 and every (%lld) >= 1",
                 (long long)o->steps, (long long)o->every);
        return BG_EINVAL;
    }
    m->steps = o->steps;
    m->every = o->every;
    m->discard = o->discard;
    if (o->steps / o->every > (int64_t)BG_MAX_SAMPLES) {
        snprintf(s->error, sizeof s->error,
                 "%lld steps sampled every %lld would be %lld samples; at most %zu "
                 "fit in memory: sample less often (every)", (long long)o->steps,
                 (long long)o->every, (long long)(o->steps / o->every), BG_MAX_SAMPLES);
        return BG_EINVAL;
    }
    if (plan_window(s, o, m) != BG_OK)
        return BG_EINVAL;
    const size_t nsamples = (size_t)(m->steps / o->every);
    m->first = m->snap_every ? 0 : (size_t)floor(o->discard * nsamples);
    if (bg_measurement_reserve(m, nsamples + 1) != BG_OK) {
        snprintf(s->error, sizeof s->error, "out of memory for %zu samples", nsamples);
        return BG_ENOMEM;
    }
    m->was_tracking = s->events.tracking;
    bg_system_track_events(s, 1);
    memcpy(m->theta0, s->events.hist, sizeof m->theta0);
    bg_status st = run_plan(s, o, m);
    finish(s, m);
    return st;
}

bg_status bg_measure_resume(bg_system *s, const bg_measure_opts *o, bg_measurement *m)
{
    const size_t nsamples = m->every > 0 && m->steps >= 0 ? (size_t)(m->steps / m->every) : 0;
    if (m->every < 1 || m->steps < 0 || nsamples > BG_MAX_SAMPLES || m->N != s->N
        || m->nseries > nsamples || m->first > nsamples
        || m->done != (int64_t)m->nseries * m->every || !s->events.tracking
        || m->snap_every < 0 || (m->discard < 0 && m->snap_every == 0)
        || m->nsnap != (m->snap_every && m->nseries
                        ? (m->nseries - 1) / (size_t)m->snap_every + 1 : 0)
        || (m->chunk > 0 && (m->steps % m->chunk || m->steps > m->max_steps))) {
        snprintf(s->error, sizeof s->error,
                 "the interrupted measurement does not fit this system "
                 "(%zu of %zu samples, N = %d and %d)", m->nseries, nsamples, m->N, s->N);
        return BG_EINVAL;
    }
    if (bg_measurement_reserve(m, nsamples + 1) != BG_OK) {
        snprintf(s->error, sizeof s->error, "out of memory for %zu samples", nsamples);
        return BG_ENOMEM;
    }
    bg_status st = run_plan(s, o, m);
    finish(s, m);
    return st;
}
