/* measure.h — running a system while sampling it, and the averages.
 *
 * A measurement advances a system by `steps` steps, observes it every
 * `every` steps, discards the leading fraction `discard` of the samples
 * as transient (the paper drops the first half) and averages the rest:
 * block-averaged errors (stats.h) for the sampled quantities, the delta
 * method over the same samples for ratios (mu, I, sigma_dev, tau_dur).
 *
 * Bagnold coefficients are stresses over m0 rate^2 (so NaN at rate 0):
 * Bp = p / rate^2, Bs = sigma / rate^2, likewise for the el, dis and kin
 * parts, dp (anisotropy) and sigma_dev = sqrt(dp^2 + sigma^2). mu = Bs/Bp,
 * I = rate / sqrt(p) = 1/sqrt(Bp). Contact events are tracked every step
 * during a measurement: tau_dur is the mean duration of contacts that end
 * in the window, nu_coll the starts per unit time per disk, theta the
 * histogram of start and end angles (events.h). */
#ifndef BG_MEASURE_H
#define BG_MEASURE_H

#include <bagnold/angles.h>
#include <bagnold/observe.h>
#include <bagnold/stats.h>
#include <bagnold/system.h>

/* Called between chunks of steps with the fraction done; a nonzero return
 * stops the run at that step with BG_EINTERRUPT. */
typedef int (*bg_progress_fn)(void *user, const bg_system *s, double done);

/* Every average a measurement returns: name, unit (H5MD's notation, in
 * the paper's units: lengths d_s, masses m_0, times tau_e; "1" for a pure
 * number), a line of doc, and its value in a sample x (a const bg_sample
 * *, observe.h), b = 1 / (m_0 rate^2) making a stress a Bagnold
 * coefficient; NAN for those no one sample holds (a ratio of averages, a
 * contact's duration, the window's own numbers, an oscillation's moduli),
 * which measure.c or oscillate.c derives.
 * The C enum, bg_quantity_in_sample, the Lua fields, the store's datasets
 * with their unit attributes and the CSV columns all come from this one
 * list. */
#define BG_STRESS "m_0 tau_e-2"
#define BG_ENERGY "m_0 d_s+2 tau_e-2"
#define BG_POWER "m_0 d_s+2 tau_e-3"
#define BG_QUANTITIES(X) \
    X(Bp, "1", "Bagnold coefficient of pressure, p / (m_0 rate^2)", bg_tensor_pressure(x->total) * b) \
    X(Bs, "1", "Bagnold coefficient of shear stress, sigma / (m_0 rate^2)", bg_tensor_shear(x->total) * b) \
    X(mu, "1", "macroscopic friction sigma / p", NAN) \
    X(I, "1", "inertial number rate / sqrt(p)", NAN) \
    X(Bp_el, "1", "elastic part of Bp", bg_tensor_pressure(x->el) * b) \
    X(Bp_dis, "1", "dissipative part of Bp", bg_tensor_pressure(x->dis) * b) \
    X(Bp_kin, "1", "kinetic part of Bp", bg_tensor_pressure(x->kin) * b) \
    X(Bs_el, "1", "elastic part of Bs", bg_tensor_shear(x->el) * b) \
    X(Bs_dis, "1", "dissipative part of Bs", bg_tensor_shear(x->dis) * b) \
    X(Bs_kin, "1", "kinetic part of Bs", bg_tensor_shear(x->kin) * b) \
    X(dp, "1", "normal-stress anisotropy (p_xx - p_yy) / 2 over m_0 rate^2", bg_tensor_anisotropy(x->total) * b) \
    X(sigma_dev, "1", "deviatoric stress sqrt(dp^2 + Bs^2)", NAN) \
    X(p, BG_STRESS, "pressure (p_xx + p_yy) / 2", bg_tensor_pressure(x->total)) \
    X(sigma, BG_STRESS, "shear stress -p_xy", bg_tensor_shear(x->total)) \
    X(Tg, BG_ENERGY, "granular temperature per degree of freedom", x->Tg) \
    X(Z, "1", "contacts per disk, 2 contacts / N", x->Z) \
    X(W, BG_POWER, "shear work rate sigma rate L^2", x->W) \
    X(D, BG_POWER, "dissipation rate", x->D) \
    X(E_el, BG_ENERGY, "elastic energy of all contacts", x->E_el) \
    X(E_kin, BG_ENERGY, "kinetic energy relative to the affine flow", x->E_kin) \
    X(tau_dur, "tau_e", "mean duration of a contact", NAN) \
    X(nu_coll, "tau_e-1", "contacts begun per disk per unit time", NAN) \
    X(cl1, "1", "fraction of disks touching none", x->cluster[0]) \
    X(cl2, "1", "fraction of disks in clusters of two (binary collisions)", x->cluster[1]) \
    X(cl3, "1", "fraction of disks in clusters of 3 or 4", x->cluster[2]) \
    X(cl5, "1", "fraction of disks in clusters of 5 to 9", x->cluster[3]) \
    X(cl10, "1", "fraction of disks in clusters of 10 or more", x->cluster[4]) \
    X(f3, "1", "fraction of disks in clusters of three or more", x->cluster[2] + x->cluster[3] + x->cluster[4]) \
    X(S_max, "1", "disks in the largest cluster of touching disks", x->largest) \
    X(phi, "1", "packing fraction (it moves at constant pressure)", x->phi) \
    X(dp_el, "1", "elastic part of dp", bg_tensor_anisotropy(x->el) * b) \
    X(dp_dis, "1", "dissipative part of dp", bg_tensor_anisotropy(x->dis) * b) \
    X(dp_kin, "1", "kinetic part of dp", bg_tensor_anisotropy(x->kin) * b) \
    X(G_storage, BG_STRESS, "storage modulus G' of sys:oscillate (stress in phase with the strain)", NAN) \
    X(G_loss, BG_STRESS, "loss modulus G'' of sys:oscillate (stress in phase with the rate)", NAN) \
    X(harmonics, "1", "sys:oscillate's odd higher harmonics of the stress over the first, |c_3,5,..| / |c_1|", NAN) \
    X(Bp_tan, "1", "tangential part of Bp: friction's springs (0 without friction; NaN in older files)", bg_tensor_pressure(x->tan) * b) \
    X(Bs_tan, "1", "tangential part of Bs: friction's springs, Bs = Bs_el + Bs_dis + Bs_kin + Bs_tan", bg_tensor_shear(x->tan) * b) \
    X(discarded, "1", "strain discarded as transient before the averaging window (older files: discard)", NAN) \
    X(g, "1", "statistical inefficiency in the window, the largest of p, sigma and E", NAN) \
    X(n_eff, "1", "independent samples in the window, samples / g", NAN) \
    X(steady, "1", "1 where the transient is at most half the run, the window's error converged and the window does not drift", NAN) \
    X(target_met, "1", "1 where every target error was met, 0 where not, NaN without targets", NAN) \
    X(measured, "1", "strain measured, the discarded lead included", NAN)

/* The quantities from cl1 on are newer than some stored runs: a file
 * without them reads them as NaN (G_storage, G_loss and harmonics are
 * measured by bg_oscillate only, oscillate.h, and NaN in other runs). From discarded on they describe the
 * window rather than average a sample (equilibration.h), and have no
 * error (NaN). */
#define BG_Q_FIRST_OPTIONAL BG_Q_cl1
#define BG_Q_FIRST_WINDOW BG_Q_discarded

/* A run whose detected transient is longer than this fraction of it is
 * not steady, nor one whose window's error has not converged (stats.h), nor
 * one whose window's halves differ by more than BG_STEADY_MAX_DRIFT
 * combined errors in p, sigma or E (equilibration.h). Half, as the
 * paper's own discard, and as far as the detector's candidates go: one
 * that passes over windows its blocks see correlated would otherwise pick
 * ever later starts in a relaxation longer than the run, where the drift
 * hides in the noise (test_equilibration: 84 of 100 such runs found now,
 * 17 with candidates and this bound at 90%). */
#define BG_STEADY_MAX_TRANSIENT 0.5
#define BG_STEADY_MAX_DRIFT 3.0

typedef enum bg_quantity {
#define BG_ENUM(q, unit, doc, in_sample) BG_Q_##q,
    BG_QUANTITIES(BG_ENUM)
#undef BG_ENUM
    BG_NQUANTITIES
} bg_quantity;

/* Their names ("Bp", "Bs", ...), units and docs, in enum order. */
extern const char *const bg_quantity_names[BG_NQUANTITIES];
extern const char *const bg_quantity_units[BG_NQUANTITIES];
extern const char *const bg_quantity_docs[BG_NQUANTITIES];

/* The value of quantity q in one sample, the Bagnold coefficients scaled
 * by b = 1/rate^2; NaN for those that are no average over samples (mu, I,
 * sigma_dev: ratios of averages; tau_dur, nu_coll: from events). */
double bg_quantity_in_sample(const bg_sample *x, bg_quantity q, double b);

/* Whether a target error for q is relative to |mean| (the Bagnold
 * coefficients and their parts, dp, sigma_dev, and quantities with a
 * unit) or absolute (pure numbers of order one: mu, I, Z, the cluster
 * fractions, S_max, phi). */
int bg_quantity_relative(bg_quantity q);

typedef struct bg_estimate {
    double mean, err;
} bg_estimate;

struct bg_measurement;

/* Called after every sample with the measurement so far; a status other
 * than BG_OK stops the run with it (the callback explains in s->error).
 * A checkpoint writer saves the system and m here: a measurement resumed
 * from them continues exactly (bg_measure_resume). */
typedef bg_status (*bg_sample_fn)(void *user, bg_system *s, const struct bg_measurement *m);

/* discard = BG_DISCARD_AUTO: the detector chooses the window; the paper's
 * protocol drops the first half, BG_DISCARD_DEFAULT. */
#define BG_DISCARD_AUTO (-1.0)
#define BG_DISCARD_DEFAULT 0.5

/* Checks a discard: a fraction in [0, 1) or BG_DISCARD_AUTO; BG_EINVAL and
 * a message naming it otherwise (the one check, which the Lua layer and
 * the protocols call before any work). */
bg_status bg_measure_check_discard(double discard, char *msg, size_t len);

typedef struct bg_measure_opts {
    int64_t steps;     /* length of the run (of its first chunk, with targets) */
    int64_t every;     /* steps between samples, >= 1 */
    double discard;    /* leading fraction of the samples dropped, [0, 1), or BG_DISCARD_AUTO */
    /* measuring to a target: NULL, or an error per quantity (NaN for none,
     * bg_quantity_relative says of what); the run grows by `steps` at a
     * time, a whole number of samples, until every target is met or one
     * more chunk would pass max_steps */
    const double *target;
    int64_t max_steps;
    bg_progress_fn progress;  /* may be NULL */
    bg_sample_fn on_sample;   /* may be NULL */
    void *user;               /* passed to both */
} bg_measure_opts;

/* One sample's event counters, for differences between samples. */
typedef struct bg_event_mark {
    int64_t starts, durations;
    double duration_sum;
} bg_event_mark;

typedef struct bg_measurement {
    bg_estimate q[BG_NQUANTITIES];
    int64_t used;                        /* samples averaged */
    double theta_density[BG_THETA_BINS]; /* per degree, sums to 1 over 360 degrees */
    int64_t theta_events;
    /* every sample, discarded ones included; owned, bg_measurement_free */
    bg_sample *series;
    bg_event_mark *marks;
    size_t nseries;
    double rate;
    int N;
    /* the plan and how far it got, for checkpoints */
    int64_t steps, every, done;
    double discard;
    size_t first;                        /* first sample averaged */
    int64_t theta0[BG_THETA_BINS];       /* histogram at the first sample averaged */
    int was_tracking;                    /* events tracking before the run */
    /* a window chosen at the end (auto discard, or a run that grows): the
     * histogram every snap_every samples, from sample 0 (nsnap of them;
     * owned); the window then starts at one of these; snap_every 0: none */
    int64_t snap_every;
    size_t nsnap;
    int64_t *theta_at;                   /* nsnap x BG_THETA_BINS */
    /* measuring to a target: chunk steps per chunk (0: none), the most
     * steps, and the targets (NaN for none) */
    int64_t chunk, max_steps;
    double target[BG_NQUANTITIES];
} bg_measurement;

/* Advances s by steps, calling progress between chunks. */
bg_status bg_advance(bg_system *s, int64_t steps, bg_progress_fn progress, void *user);

/* Runs and measures; *m is filled (and must be freed) even when the run is
 * interrupted, with the averages of what was sampled by then. */
bg_status bg_measure(bg_system *s, const bg_measure_opts *opts, bg_measurement *m);

/* Continues a measurement interrupted after a sample (m as a checkpoint
 * held it, s the system saved with it); opts gives only the callbacks.
 * The result is bit-identical to the uninterrupted run's. */
bg_status bg_measure_resume(bg_system *s, const bg_measure_opts *opts, bg_measurement *m);

/* The most samples one measurement holds (240 bytes each, about 4 GB):
 * a longer plan is refused (BG_EINVAL) before anything is allocated. */
#define BG_MAX_SAMPLES ((size_t)1 << 24)

/* Space for n samples (a reader filling m from a file); BG_EINVAL for
 * more than BG_MAX_SAMPLES + 1. */
bg_status bg_measurement_reserve(bg_measurement *m, size_t n);

/* Recomputes the averages of m from its samples first .. nseries-1, and
 * the window's discard, g, n_eff and steady (the detector's verdict) with
 * them; target_met stays as it was. */
void bg_measurement_average(bg_measurement *m, size_t first);

/* Space for n histograms of the window's start (a reader). */
bg_status bg_measurement_reserve_snaps(bg_measurement *m, size_t n);

void bg_measurement_free(bg_measurement *m);

/* Steps that cover a strain (rate > 0) or a time; BG_EINVAL with a message
 * in s->error when the request is impossible (strain at rate 0, negative). */
bg_status bg_steps_for_strain(bg_system *s, double strain, int64_t *steps);
bg_status bg_steps_for_time(bg_system *s, double time, int64_t *steps);

#endif
