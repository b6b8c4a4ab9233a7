/* fit.c — weighted nonlinear least squares for the rheology's forms
 * (fit.h), by GSL's trust-region solver (Levenberg–Marquardt, Jacobian by
 * finite differences).
 *
 * Minimises chi^2 = sum_i [(y_i - f(x_i; p)) / err_i]^2 over the free
 * parameters. The errors are the square roots of the diagonal of the
 * covariance (J^T W J)^-1, scaled by sqrt(chi^2/dof) when that exceeds 1
 * (a fit worse than its error bars does not pretend to be better). */
#include "fit.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* (phi_J - phi) stays positive while a fit explores: the power laws
 * diverge at phi_J and a step past it must not produce NaN. */
static double gap(double a)
{
    return a > 1e-12 ? a : 1e-12;
}

static double crossover(double x, const double *p)
{
    return p[0] * pow(1.0 + pow(x / fabs(p[1]), p[2]), p[3] / p[2]);
}

static double qstar(double x, const double *p)
{
    return p[0] + p[1] * pow(gap(p[2] - x), -p[3]);
}

static double power(double x, const double *p)
{
    return p[0] * pow(gap(p[1] - x), -p[2]);
}

static double phi_of_I(double x, const double *p)
{
    return p[0] - p[1] * pow(x, p[2]);
}

static double mu_of_I(double x, const double *p)
{
    return p[0] + p[1] * pow(x, p[2]);
}

static double linear(double x, const double *p)
{
    return p[0] + p[1] * x;
}

/* Bagnold's profile down an inclined plane: v = v0 + c (h^a - (h - y)^a),
 * y the height above the bottom, h the surface's (held fixed, as known) */
static double bagnold_profile(double x, const double *p)
{
    return p[0] + p[1] * (pow(p[3], p[2]) - pow(gap(p[3] - x), p[2]));
}

static const char *const linear_p[] = {"a", "b"};
static const char *const bagnold_p[] = {"v0", "c", "a", "h"};
static const char *const crossover_p[] = {"C", "Qstar", "s", "q"};
static const char *const qstar_p[] = {"Q0", "c", "phiJ", "x"};
static const char *const power_p[] = {"c", "phiJ", "beta"};
static const char *const phi_p[] = {"phiJ", "c", "a"};
static const char *const mu_p[] = {"muJ", "c", "b"};

const bg_fit_model bg_fit_models[] = {
    {"crossover", "B = C [1 + (Q/Qstar)^s]^(q/s)", 4, crossover_p, crossover},
    {"qstar", "Qstar = Q0 + c (phiJ - phi)^(-x)", 4, qstar_p, qstar},
    {"power", "B = c (phiJ - phi)^(-beta)", 3, power_p, power},
    {"phi_of_I", "phi = phiJ - c I^a", 3, phi_p, phi_of_I},
    {"mu_of_I", "mu = muJ + c I^b", 3, mu_p, mu_of_I},
    {"linear", "y = a + b x", 2, linear_p, linear},
    {"bagnold_profile", "v = v0 + c (h^a - (h - y)^a)", 4, bagnold_p, bagnold_profile},
    {NULL, NULL, 0, NULL, NULL},
};

const bg_fit_model *bg_fit_find(const char *name)
{
    for (const bg_fit_model *m = bg_fit_models; m->name; m++)
        if (!strcmp(m->name, name))
            return m;
    return NULL;
}

typedef struct problem {
    const bg_fit_model *model;
    const double *x, *y;
    size_t n;
    double p[BG_FIT_MAX_PARAMS];   /* all parameters; the free ones vary */
    int free_index[BG_FIT_MAX_PARAMS];
    size_t nfree;
} problem;

/* Residuals y_i - f(x_i); GSL applies the weights 1/err^2. */
static int residuals(const gsl_vector *q, void *data, gsl_vector *r)
{
    problem *pb = data;
    double p[BG_FIT_MAX_PARAMS];
    memcpy(p, pb->p, sizeof p);
    for (size_t k = 0; k < pb->nfree; k++)
        p[pb->free_index[k]] = gsl_vector_get(q, k);
    for (size_t i = 0; i < pb->n; i++) {
        double f = pb->model->f(pb->x[i], p);
        gsl_vector_set(r, i, isfinite(f) ? pb->y[i] - f : 1e300);
    }
    return GSL_SUCCESS;
}

/* Long by design: GSL's nonlinear least-squares driver set up, run and
 * read out in its own sequence of calls. */
bg_status bg_fit(const bg_fit_model *model, const double *x, const double *y,
                 const double *err, size_t n, const int *fixed, bg_fit_result *out,
                 char *msg, size_t len)
{
    problem pb = {model, x, y, n, {0}, {0}, 0};
    memcpy(pb.p, out->p, (size_t)model->nparams * sizeof *pb.p);
    for (int k = 0; k < model->nparams; k++)
        if (!(fixed && fixed[k]))
            pb.free_index[pb.nfree++] = k;
    for (int k = 0; k < model->nparams; k++)
        if (!isfinite(pb.p[k])) {
            snprintf(msg, len, "%s: the start value of %s is not finite", model->name,
                     model->params[k]);
            return BG_EINVAL;
        }
    for (size_t i = 0; i < n; i++)
        if (!(isfinite(x[i]) && isfinite(y[i]) && err[i] > 0 && isfinite(err[i]))) {
            snprintf(msg, len, "%s: point %zu (x = %g, y = %g, err = %g) needs finite values "
                     "and an error > 0", model->name, i + 1, x[i], y[i], err[i]);
            return BG_EINVAL;
        }
    if (pb.nfree == 0 || n <= pb.nfree) {
        snprintf(msg, len, "%s: %zu points cannot fit %zu free parameters (need more points)",
                 model->name, n, pb.nfree);
        return BG_EINVAL;
    }
    gsl_set_error_handler_off();  /* errors are values here too */
    gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
    gsl_multifit_nlinear_workspace *w =
        gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, pb.nfree);
    gsl_vector *q = gsl_vector_alloc(pb.nfree), *wts = gsl_vector_alloc(n);
    gsl_matrix *covar = gsl_matrix_alloc(pb.nfree, pb.nfree);
    bg_status st = BG_OK;
    if (!w || !q || !wts || !covar) {
        snprintf(msg, len, "%s: out of memory", model->name);
        st = BG_ENOMEM;
    } else {
        for (size_t k = 0; k < pb.nfree; k++)
            gsl_vector_set(q, k, pb.p[pb.free_index[k]]);
        for (size_t i = 0; i < n; i++)
            gsl_vector_set(wts, i, 1.0 / (err[i] * err[i]));
        gsl_multifit_nlinear_fdf fdf = {residuals, NULL, NULL, n, pb.nfree, &pb, 0, 0, 0};
        int info = 0;
        int gs = gsl_multifit_nlinear_winit(q, wts, &fdf, w);
        if (gs == GSL_SUCCESS)
            gs = gsl_multifit_nlinear_driver(500, 1e-10, 1e-10, 1e-12, NULL, NULL, &info, w);
        gsl_vector *r = gsl_multifit_nlinear_residual(w);
        double chi2 = 0.0;
        gsl_blas_ddot(r, r, &chi2);  /* r is already weighted */
        const double dof = (double)(n - pb.nfree);
        gsl_matrix *J = gsl_multifit_nlinear_jac(w);
        int cs = gsl_multifit_nlinear_covar(J, 0.0, covar);
        if (gs != GSL_SUCCESS || cs != GSL_SUCCESS || !isfinite(chi2)) {
            snprintf(msg, len, "%s: the fit did not converge (%s); try other start values",
                     model->name, gsl_strerror(gs != GSL_SUCCESS ? gs : cs));
            st = BG_EINVAL;
        } else {
            const double scale = fmax(1.0, sqrt(chi2 / dof));
            for (int k = 0; k < model->nparams; k++) {
                out->p[k] = pb.p[k];
                out->err[k] = 0.0;  /* fixed */
            }
            for (size_t k = 0; k < pb.nfree; k++) {
                out->p[pb.free_index[k]] = gsl_vector_get(gsl_multifit_nlinear_position(w), k);
                out->err[pb.free_index[k]] = scale * sqrt(gsl_matrix_get(covar, k, k));
            }
            out->chi2_dof = chi2 / dof;
            out->dof = (int)dof;
            out->iterations = (int)gsl_multifit_nlinear_niter(w);
        }
    }
    gsl_matrix_free(covar);
    gsl_vector_free(wts);
    gsl_vector_free(q);
    if (w)
        gsl_multifit_nlinear_free(w);
    return st;
}
