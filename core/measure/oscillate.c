/* oscillate.c — oscillatory shear and its moduli (definitions and
 * conventions in oscillate.h).
 *
 * Step n of the run (n = 0, 1, ...) goes from gamma_n to gamma_{n+1},
 *   gamma_k = strain0 + gamma0 sin(2 pi (k mod P) / P),
 * P steps a cycle, at the constant rate (gamma_{n+1} - gamma_n) / dt':
 * the engine's steady stepper (integrate.c) one step at a time, its strain
 * and offset then set from gamma_{n+1} directly (the phase from the whole
 * step count, so that neither drifts over 10^7 steps). The steady code
 * paths are untouched: nothing here runs unless bg_oscillate is called. */
#include <bagnold/oscillate.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <bagnold/observe.h>
#include "dynamics.h"
#include "integrate.h"
#include "step.h"
#include "system_impl.h"

/* The Fourier coefficients c_h, h = 1 .. H-1, of each of the `cycles`
 * cycles of x (M samples each) into re, im [c * H + h], and their means
 * over the cycles into row `cycles`. */
static void coefficients(const double *x, size_t M, size_t cycles, double *re, double *im)
{
    const size_t H = M / 2;
    for (size_t c = 0; c < cycles; c++, x += M)
        for (size_t h = 1; h < H; h++)
            for (size_t j = 0; j < M; j++) {
                /* exp(-i h theta) with theta = 2 pi (j + 1) / M; h (j + 1) mod M exact */
                const double a = 2.0 * BG_PI * (double)((h * (j + 1)) % M) / (double)M;
                re[c * H + h] += 2.0 / M * x[j] * cos(a);
                im[c * H + h] -= 2.0 / M * x[j] * sin(a);
            }
    for (size_t c = 0; c < cycles; c++)
        for (size_t h = 1; h < H; h++) {
            re[cycles * H + h] += re[c * H + h] / (double)cycles;
            im[cycles * H + h] += im[c * H + h] / (double)cycles;
        }
}

/* sigma = A sin + B cos has c_1 = B - i A: G' = -Im c_1 / gamma0 and
 * G'' = Re c_1 / gamma0, the means over cycles with their scatter about
 * them (two passes). */
static void first_harmonic(const double *re, const double *im, size_t H, size_t cycles,
                           double amplitude, bg_moduli *out)
{
    const double k = (double)cycles;
    out->storage = (bg_estimate){-im[cycles * H + 1] / amplitude, NAN};
    out->loss = (bg_estimate){re[cycles * H + 1] / amplitude, NAN};
    double ss = 0, sl = 0;
    for (size_t c = 0; c < cycles; c++) {
        const double ds = -im[c * H + 1] / amplitude - out->storage.mean;
        const double dl = re[c * H + 1] / amplitude - out->loss.mean;
        ss += ds * ds, sl += dl * dl;
    }
    if (cycles > 1) {
        out->storage.err = sqrt(ss / (k - 1) / k);
        out->loss.err = sqrt(sl / (k - 1) / k);
    }
}

/* The odd harmonics' weight of the mean coefficients, with the jackknife
 * over the leave-one-out means (leave == cycles: none left out). */
static bg_status odd_harmonics(const double *re, const double *im, size_t H, size_t cycles,
                               bg_estimate *out)
{
    const double k = (double)cycles;
    double *weight = malloc((cycles + 1) * sizeof *weight);
    if (!weight)
        return BG_ENOMEM;
    for (size_t leave = 0; leave <= cycles; leave++) {
        const double kept = leave < cycles ? k - 1 : k;
        double w[2] = {0, 0};  /* |c_1|^2, and the sum over h = 3, 5, ... */
        for (size_t h = 1; h < H; h += 2) {
            double a = re[cycles * H + h] * k, b = im[cycles * H + h] * k;
            if (leave < cycles)
                a -= re[leave * H + h], b -= im[leave * H + h];
            w[h > 1] += (a * a + b * b) / (kept * kept);
        }
        weight[leave] = sqrt(w[1] / w[0]);
    }
    *out = (bg_estimate){weight[cycles], NAN};
    if (cycles > 1) {
        double mean = 0, var = 0;
        for (size_t c = 0; c < cycles; c++)
            mean += weight[c] / k;
        for (size_t c = 0; c < cycles; c++)
            var += (weight[c] - mean) * (weight[c] - mean);
        out->err = sqrt(var * (k - 1) / k);
    }
    free(weight);
    return BG_OK;
}

bg_status bg_oscillate_moduli(const double *sigma, size_t n, int samples, int64_t discard,
                              double amplitude, bg_moduli *out)
{
    const size_t M = (size_t)(samples > 0 ? samples : 1);
    if (samples < 8 || samples % 2 || n % M || discard < 0 || (size_t)discard >= n / M
        || !(amplitude > 0))
        return BG_EINVAL;
    const size_t cycles = n / M - (size_t)discard, H = M / 2;  /* harmonics h < M/2 */
    double *re = calloc(2 * H * (cycles + 1), sizeof *re);  /* c_h per cycle, and the mean */
    if (!re)
        return BG_ENOMEM;
    double *im = re + H * (cycles + 1);
    coefficients(sigma + (size_t)discard * M, M, cycles, re, im);
    first_harmonic(re, im, H, cycles, amplitude, out);
    const bg_status st = odd_harmonics(re, im, H, cycles, &out->harmonics);
    free(re);
    return st;
}

bg_status bg_oscillate_plan(const bg_system *s, double period, int samples,
                            int64_t *steps_per_cycle, double *dt)
{
    if (!(period > 0 && isfinite(period)) || samples < 8 || samples % 2)
        return BG_EINVAL;
    /* a sample shorter than one step would shrink the step below the
     * system's (a period of 1e-9 ran at 1.6e-11 and returned G' = -4.5e8,
     * the disks' inertia); a cycle beyond BG_OSCILLATE_MAX_CYCLE_STEPS
     * would not end in any run's lifetime */
    const double per_sample = ceil(period / (samples * s->dt) - 1e-9);
    if (!(per_sample >= 1 && per_sample * samples <= BG_OSCILLATE_MAX_CYCLE_STEPS))
        return BG_EINVAL;
    *steps_per_cycle = (int64_t)per_sample * samples;
    *dt = period / (double)*steps_per_cycle;
    return BG_OK;
}

/* gamma_k - strain0 of oscillate.c's opening comment. */
static double drive(double amplitude, int64_t k, int64_t P)
{
    return amplitude * sin(2.0 * BG_PI * (double)(k % P) / (double)P);
}

/* Sets the rate for the next step: a massless dynamics' velocities follow
 * it (they are rate y + F/k_b, and F does not depend on the rate); inertial ones
 * are the disks' own and stay, but where `affine` asks (the start and the
 * end, and every step of BG_FLOW_AFFINE) the affine profile changes with
 * the rate. */
static void set_rate(bg_system *s, double rate, int affine)
{
    const double dr = rate - s->params.rate;
    if (affine || s->motion->massless)
        for (int i = 0; i < s->N; i++)
            s->vx[i] += dr * s->y[i];
    s->params.rate = rate;
}

/* After step n: the strain and offset from the drive itself. */
static void set_strain(bg_system *s, double strain)
{
    const double L = s->box.L, target = strain * L;
    s->strain = strain;
    s->box.offset = target - L * nearbyint((target - s->box.offset) / L);
}

/* The plan in m, its samples reserved. */
static bg_status plan(bg_system *s, const bg_oscillate_opts *o, int64_t P, bg_measurement *m)
{
    memset(m, 0, sizeof *m);
    m->N = s->N;
    m->rate = 0.0;  /* no steady rate: the Bagnold coefficients are NaN */
    m->steps = o->cycles * P;
    m->every = P / o->samples;
    m->discard = (double)o->discard / (double)o->cycles;
    m->first = (size_t)(o->discard * o->samples);
    m->was_tracking = s->events.tracking;
    for (int q = 0; q < BG_NQUANTITIES; q++)
        m->target[q] = NAN;
    const size_t n = (size_t)(o->cycles * o->samples);
    if (n > BG_MAX_SAMPLES) {
        snprintf(s->error, sizeof s->error, "oscillate: %zu samples, more than %zu", n,
                 BG_MAX_SAMPLES);
        return BG_EINVAL;
    }
    if (bg_measurement_reserve(m, n + 1) != BG_OK) {
        snprintf(s->error, sizeof s->error, "out of memory for %zu samples", n);
        return BG_ENOMEM;
    }
    return BG_OK;
}

static bg_status check(bg_system *s, const bg_oscillate_opts *o)
{
    if (!(o->amplitude > 0 && isfinite(o->amplitude) && o->amplitude < 10) || o->cycles < 1
        || o->cycles > 1000000 || o->discard < 0 || o->discard >= o->cycles
        || o->samples < 8 || o->samples % 2 || o->samples > 100000
        || (o->flow != BG_FLOW_BOUNDARY && o->flow != BG_FLOW_AFFINE)
        || !(o->period > 0 && isfinite(o->period))) {
        snprintf(s->error, sizeof s->error,
                 "oscillate: amplitude = %g must be in (0, 10), period = %g > 0, cycles = %lld "
                 ">= 1, discard = %lld in [0, cycles) and samples = %d even and >= 8",
                 o->amplitude, o->period, (long long)o->cycles, (long long)o->discard,
                 o->samples);
        return BG_EINVAL;
    }
    if (s->params.pressure > 0) {
        snprintf(s->error, sizeof s->error,
                 "oscillate: the system is at constant pressure; oscillate at constant volume");
        return BG_EINVAL;
    }
    return BG_OK;
}

/* The averages over the kept cycles, the moduli, and the strain path. */
static void average(const bg_oscillate_opts *o, bg_measurement *m)
{
    bg_measurement_average(m, m->first);
    const size_t n = m->nseries - m->nseries % (size_t)o->samples;
    double *sigma = malloc((n ? n : 1) * sizeof *sigma);
    bg_moduli g = {{NAN, NAN}, {NAN, NAN}, {NAN, NAN}};
    for (size_t k = 0; sigma && k < n; k++)
        sigma[k] = bg_tensor_shear(m->series[k].total);
    if (sigma)  /* too few cycles (an interrupted run): BG_EINVAL, and NaN */
        (void)bg_oscillate_moduli(sigma, n, o->samples, o->discard, o->amplitude, &g);
    free(sigma);
    m->q[BG_Q_G_storage] = g.storage;
    m->q[BG_Q_G_loss] = g.loss;
    m->q[BG_Q_harmonics] = g.harmonics;
    const double path = 4.0 * o->amplitude / (double)o->samples;  /* per sample */
    m->q[BG_Q_discarded] = (bg_estimate){path * (double)m->first, NAN};
    m->q[BG_Q_measured] = (bg_estimate){path * (double)m->nseries, NAN};
    m->q[BG_Q_steady] = (bg_estimate){NAN, NAN};  /* a steady state's verdict: not one */
    m->q[BG_Q_target_met] = (bg_estimate){NAN, NAN};
}

/* Steps between progress calls: about 2^22 particle-steps. */
static int64_t chunk_of(const bg_system *s)
{
    const int64_t c = (INT64_C(1) << 22) / s->N;
    return c < 1 ? 1 : c;
}

/* The steps and samples; returns the status that ended them. */
static bg_status drive_loop(bg_system *s, const bg_oscillate_opts *o, int64_t P,
                            double strain0, bg_measurement *m)
{
    const int64_t total = o->cycles * P, chunk = chunk_of(s);
    for (int64_t n = 0; n < total; n++) {
        const double g0 = drive(o->amplitude, n, P), g1 = drive(o->amplitude, n + 1, P);
        set_rate(s, (g1 - g0) / s->dt, n == 0 || o->flow == BG_FLOW_AFFINE);
        if (n == 0)
            bg_integrate_accelerations(s);
        bg_status st = bg_integrate(s, 1);
        if (st != BG_OK)
            return st;
        set_strain(s, strain0 + g1);
        m->done = n + 1;
        if ((n + 1) % m->every == 0) {
            const size_t k = m->nseries;
            bg_observe(s, &m->series[k]);
            m->marks[k] = (bg_event_mark){s->events.starts, s->events.durations,
                                          s->events.duration_sum};
            m->nseries = k + 1;
        }
        if ((n + 1) % chunk == 0 && o->progress
            && o->progress(o->user, s, (double)(n + 1) / (double)total)) {
            snprintf(s->error, sizeof s->error, "interrupted at step %lld",
                     (long long)s->steps);
            return BG_EINTERRUPT;
        }
    }
    return BG_OK;
}

bg_status bg_oscillate(bg_system *s, const bg_oscillate_opts *o, bg_measurement *m)
{
    memset(m, 0, sizeof *m);
    bg_status st = check(s, o);
    int64_t P = 0;
    double dt = 0;
    if (st == BG_OK && bg_oscillate_plan(s, o->period, o->samples, &P, &dt) != BG_OK) {
        snprintf(s->error, sizeof s->error, "oscillate: period = %g must lie between samples x "
                 "dt = %g (a step a sample) and %g steps a cycle", o->period, o->samples * s->dt,
                 BG_OSCILLATE_MAX_CYCLE_STEPS);
        st = BG_EINVAL;
    }
    if (st == BG_OK)
        st = plan(s, o, P, m);
    if (st != BG_OK)
        return st;
    const double rate0 = s->params.rate, dt0 = s->dt, strain0 = s->strain;
    s->dt = dt;
    st = drive_loop(s, o, P, strain0, m);
    /* the system as it was, at the strain it ends at (strain0 after whole cycles) */
    set_rate(s, rate0, 1);
    s->dt = dt0;
    bg_status rebuilt = bg_step_rebuild(s);  /* the strain since the rebuild back to 0 */
    if (rebuilt == BG_OK)
        bg_integrate_accelerations(s);
    else if (st == BG_OK)
        st = rebuilt;
    average(o, m);
    return st;
}

bg_status bg_system_affine_strain(bg_system *s, double dgamma)
{
    if (!isfinite(dgamma) || !(s->strain + dgamma >= 0) || fabs(dgamma) > 1) {
        snprintf(s->error, sizeof s->error, "affine strain %g: must be finite, at most 1 in "
                 "size, and leave the total strain >= 0", dgamma);
        return BG_EINVAL;
    }
    for (int i = 0; i < s->N; i++)  /* heights, and so the affine flow, stay */
        s->x[i] += dgamma * s->y[i];
    bg_box_shear(&s->box, dgamma);
    s->strain += dgamma;
    bg_status st = bg_step_rebuild(s);
    if (st != BG_OK)
        return st;
    bg_integrate_accelerations(s);
    return BG_OK;
}
