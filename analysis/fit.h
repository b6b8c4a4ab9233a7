/* fit.h — the forms the reference fits to its data (Secs. III–IV), as
 * weighted nonlinear least squares (fit.c, GSL):
 *   crossover  B = C [1 + (Q/Qstar)^s]^(q/s)        x = Q    (per phi)
 *   qstar      Qstar = Q0 + c (phiJ - phi)^(-x)     x = phi
 *   power      B = c (phiJ - phi)^(-beta)           x = phi  (a window)
 *   phi_of_I   phi = phiJ - c I^a                   x = I
 *   mu_of_I    mu = muJ + c I^b                     x = I
 * Any parameter can be held fixed (phiJ, say). */
#ifndef BG_FIT_H
#define BG_FIT_H

#include <stddef.h>
#include <bagnold/status.h>

#define BG_FIT_MAX_PARAMS 4

typedef struct bg_fit_model {
    const char *name;
    const char *formula;
    int nparams;
    const char *const *params;   /* their names, in order */
    double (*f)(double x, const double *p);
} bg_fit_model;

/* The models above, ended by one with name NULL. */
extern const bg_fit_model bg_fit_models[];

/* The model of that name, or NULL. */
const bg_fit_model *bg_fit_find(const char *name);

typedef struct bg_fit_result {
    double p[BG_FIT_MAX_PARAMS];    /* in: start values; out: the fit */
    double err[BG_FIT_MAX_PARAMS];  /* out: errors (0 for fixed ones) */
    double chi2_dof;
    int dof, iterations;
} bg_fit_result;

/* Fits n points (x, y +- err, err > 0) from the start values in out->p,
 * holding fixed[k] != 0 parameters (fixed may be NULL). BG_EINVAL with a
 * message for bad points, too few of them, or no convergence. */
bg_status bg_fit(const bg_fit_model *model, const double *x, const double *y,
                 const double *err, size_t n, const int *fixed, bg_fit_result *out,
                 char *msg, size_t len);

#endif
