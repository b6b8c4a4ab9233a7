/* run.c — a run file: one measurement, its parameters and the
 * system's state with it (layout in store.h).
 *
 * The same file serves a finished run and a checkpoint of a run in
 * progress: the measurement carries its plan and how far it got, so a
 * reader can finish it (bg_measure_resume) from the state saved beside. */
#define _POSIX_C_SOURCE 200809L
#include <bagnold/store.h>
#include <bagnold/parameters.h>

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include "steppers.h"
#include "h5.h"
#include <bagnold/version.h>
#include "system_impl.h"

/* The sampled fields of bg_sample and bg_event_mark, with their dataset
 * names and units: one table for writing and reading. */
typedef struct field {
    const char *name;
    size_t offset;
    int in_mark;   /* a field of bg_event_mark, not of bg_sample */
    int integer;   /* int64_t, not double */
    const char *unit;
    int optional;  /* newer than some files: missing reads as NaN */
    int friction;  /* friction's parts (observe.h): written by frictional runs only,
                    * missing reads as 0 */
} field;

#define SAMPLE_D(n, m, u) {#n, offsetof(bg_sample, m), 0, 0, u, 0, 0}
#define CLUSTER(n, m) {#n, offsetof(bg_sample, m), 0, 0, "1", 1, 0}
#define FRICTION(n, m, u) {#n, offsetof(bg_sample, m), 0, 0, u, 1, 1}
static const field fields[] = {
    SAMPLE_D(time, time, "tau_e"), SAMPLE_D(strain, strain, "1"),
    SAMPLE_D(p_el_xx, el.xx, BG_STRESS), SAMPLE_D(p_el_xy, el.xy, BG_STRESS),
    SAMPLE_D(p_el_yy, el.yy, BG_STRESS),
    SAMPLE_D(p_dis_xx, dis.xx, BG_STRESS), SAMPLE_D(p_dis_xy, dis.xy, BG_STRESS),
    SAMPLE_D(p_dis_yy, dis.yy, BG_STRESS),
    SAMPLE_D(p_kin_xx, kin.xx, BG_STRESS), SAMPLE_D(p_kin_xy, kin.xy, BG_STRESS),
    SAMPLE_D(p_kin_yy, kin.yy, BG_STRESS),
    SAMPLE_D(p_total_xx, total.xx, BG_STRESS), SAMPLE_D(p_total_xy, total.xy, BG_STRESS),
    SAMPLE_D(p_total_yy, total.yy, BG_STRESS),
    SAMPLE_D(E_el, E_el, BG_ENERGY), SAMPLE_D(E_kin, E_kin, BG_ENERGY),
    SAMPLE_D(Tg, Tg, BG_ENERGY), SAMPLE_D(D, D, BG_POWER), SAMPLE_D(W, W, BG_POWER),
    SAMPLE_D(Z, Z, "1"),
    {"contacts", offsetof(bg_sample, contacts), 0, 1, "1", 0, 0},
    {"starts", offsetof(bg_event_mark, starts), 1, 1, "1", 0, 0},
    {"durations", offsetof(bg_event_mark, durations), 1, 1, "1", 0, 0},
    {"duration_sum", offsetof(bg_event_mark, duration_sum), 1, 0, "tau_e", 0, 0},
    CLUSTER(cl1, cluster[0]), CLUSTER(cl2, cluster[1]), CLUSTER(cl3, cluster[2]),
    CLUSTER(cl5, cluster[3]), CLUSTER(cl10, cluster[4]), CLUSTER(S_max, largest),
    {"phi", offsetof(bg_sample, phi), 0, 0, "1", 1, 0},
    {"W_box", offsetof(bg_sample, W_box), 0, 0, BG_ENERGY, 1, 0},
    FRICTION(p_tan_xx, tan.xx, BG_STRESS), FRICTION(p_tan_xy, tan.xy, BG_STRESS),
    FRICTION(p_tan_yy, tan.yy, BG_STRESS), FRICTION(E_rot, E_rot, BG_ENERGY),
    FRICTION(E_tan, E_tan, BG_ENERGY), FRICTION(D_slide, D_slide, BG_POWER),
};
#undef SAMPLE_D
#undef CLUSTER
#undef FRICTION
#define NFIELDS (sizeof fields / sizeof fields[0])

/* The file layouts: 1, of bagnold 0.1 (averages as attributes, the series
 * under runs/NAME/series, N, the seed and the caller's numbers as doubles,
 * strings fixed-length), and
 * 2, written now (averages as datasets with units, the series as H5MD
 * observables, the caller's whole numbers, N and the seed as integers,
 * strings as UTF-8). Both are read; the cluster, phi and W_box fields
 * and averages, newer than either's first files, may be missing (NaN). */
#define FORMAT 2

static void *field_at(const bg_measurement *m, const field *f, size_t k)
{
    char *base = f->in_mark ? (char *)&m->marks[k] : (char *)&m->series[k];
    return base + f->offset;
}

/* The series as H5MD observables: /observables/NAME/FIELD/{step, time,
 * value}, one per field but time; step and time are written once, with
 * the strain, and linked from every other (H5MD allows the sharing).
 * Sample k was taken at step start + (k + 1) every. */
static void write_series(h5_ctx *c, hid_t file, const char *name, const bg_measurement *m,
                         int64_t start, int friction)
{
    char path[300];
    snprintf(path, sizeof path, "observables/%s", name);
    hid_t g = h5_group_create(c, file, path);
    const hsize_t n = m->nseries;
    void *col = malloc((n ? n : 1) * sizeof(double));
    if (!col)
        h5_fail(c, BG_ENOMEM, "out of memory writing the series");
    for (size_t k = 0; col && k < n; k++)
        ((int64_t *)col)[k] = start + ((int64_t)k + 1) * m->every;
    h5_group_close(h5_group_create(c, g, "strain"));
    h5_write(c, g, "strain/step", H5T_NATIVE_INT64, 1, &n, 1, col);
    for (size_t f = 0; col && f < NFIELDS; f++) {
        if (fields[f].friction && !friction)
            continue;
        for (size_t k = 0; k < n; k++)
            memcpy((char *)col + k * 8, field_at(m, &fields[f], k), 8);
        const int is_time = !strcmp(fields[f].name, "time");
        char value[64];
        snprintf(value, sizeof value, "%s/%s", is_time ? "strain" : fields[f].name,
                 is_time ? "time" : "value");
        if (!is_time && strcmp(fields[f].name, "strain")) {
            h5_group_close(h5_group_create(c, g, fields[f].name));
            h5_link(c, g, "strain/step", fields[f].name, "step");
            h5_link(c, g, "strain/time", fields[f].name, "time");
        }
        h5_write(c, g, value, fields[f].integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE,
                 1, &n, 1, col);
        h5_unit(c, g, value, fields[f].unit);
    }
    free(col);
    h5_group_close(g);
}

/* The series of either format: format 1's runs/NAME/series/FIELD, or the
 * observables of format 2. */
static void read_series(h5_ctx *c, hid_t g, int format, bg_measurement *m, size_t n)
{
    void *col = malloc((n ? n : 1) * sizeof(double));
    if (!col || bg_measurement_reserve(m, n + 1) != BG_OK)
        h5_fail(c, BG_ENOMEM, "out of memory for %zu samples", n);
    const hsize_t hn = n;
    for (size_t f = 0; col && f < NFIELDS && c->status == BG_OK; f++) {
        char where[64];
        if (format == 1)
            snprintf(where, sizeof where, "%s", fields[f].name);
        else if (!strcmp(fields[f].name, "time"))
            snprintf(where, sizeof where, "strain/time");
        else
            snprintf(where, sizeof where, "%s/value", fields[f].name);
        if (fields[f].optional && !h5_exists(g, where)) {
            const double nan = fields[f].friction ? 0.0 : NAN;
            for (size_t k = 0; k < n; k++)
                memcpy((char *)col + k * 8, &nan, 8);
        } else {
            h5_read(c, g, where, fields[f].integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE,
                    1, &hn, col);
        }
        for (size_t k = 0; c->status == BG_OK && k < n; k++)
            memcpy(field_at(m, &fields[f], k), (char *)col + k * 8, 8);
    }
    if (c->status == BG_OK)
        m->nseries = n;
    free(col);
}

/* The plan and progress of m, and the averaging window. */
#define PLAN_INTS(X) X(steps) X(every) X(done) X(used) X(theta_events) X(N)
#define PLAN_DOUBLES(X) X(discard) X(rate)

/* The plan of a window chosen at the end and of a run to a target, newer
 * than format 2's first files (so optional): the histograms at the
 * window's candidate starts (theta_at, nsnap x BG_THETA_BINS), their
 * spacing, the chunks and the targets (plan_target_Q, one per target).
 * The histograms go only where the series goes (a checkpoint, a whole
 * run): they serve to choose the window again, which needs the samples
 * too, and in a compact run they would be 100 kB of a 20 kB file. */
static void write_window_plan(h5_ctx *c, hid_t run, const bg_measurement *m, int parts)
{
    if (m->snap_every > 0 && m->nsnap > 0) {
        const hsize_t ns = m->nsnap * BG_THETA_BINS;
        h5_attr_int(c, run, "plan_snap_every", m->snap_every);
        if (parts & BG_RUN_SERIES)
            h5_write(c, run, "theta_at", H5T_NATIVE_INT64, 1, &ns, 0, m->theta_at);
    }
    if (m->chunk > 0) {
        h5_attr_int(c, run, "plan_chunk", m->chunk);
        h5_attr_int(c, run, "plan_max_steps", m->max_steps);
    }
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        char key[64];
        snprintf(key, sizeof key, "plan_target_%s", bg_quantity_names[q]);
        if (!isnan(m->target[q]))
            h5_attr_double(c, run, key, m->target[q]);
    }
}

static void read_window_plan(h5_ctx *c, hid_t run, bg_measurement *m)
{
    if (h5_exists_attr(run, "plan_snap_every") && h5_exists(run, "theta_at")) {
        m->snap_every = h5_read_attr_int(c, run, "plan_snap_every");
        const hsize_t ns = h5_length(c, run, "theta_at");
        if (c->status == BG_OK && (m->snap_every < 1 || ns % BG_THETA_BINS))
            h5_fail(c, BG_EFORMAT, "its window's histograms are inconsistent");
        else if (c->status == BG_OK
                 && bg_measurement_reserve_snaps(m, ns / BG_THETA_BINS) != BG_OK)
            h5_fail(c, BG_ENOMEM, "out of memory for %llu histograms",
                    (unsigned long long)(ns / BG_THETA_BINS));
        h5_read(c, run, "theta_at", H5T_NATIVE_INT64, 1, &ns, m->theta_at);
        if (c->status == BG_OK)
            m->nsnap = ns / BG_THETA_BINS;
    }
    if (h5_exists_attr(run, "plan_chunk")) {
        m->chunk = h5_read_attr_int(c, run, "plan_chunk");
        m->max_steps = h5_read_attr_int(c, run, "plan_max_steps");
    }
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        char key[64];
        snprintf(key, sizeof key, "plan_target_%s", bg_quantity_names[q]);
        m->target[q] = h5_exists_attr(run, key) ? h5_read_attr_double(c, run, key) : NAN;
    }
}

/* Long by design: the file's layout (store.h), written top to bottom in one
 * place, so that it reads as the layout does. */
bg_status bg_run_write(const char *path, const char *name, const bg_attr *attrs,
                       size_t nattrs, const bg_measurement *m, const bg_system *s,
                       int parts, char *msg, size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    if (!name || !*name || strchr(name, '/') || strlen(name) > 200) {
        h5_fail(&c, BG_EINVAL, "'%s' is not a valid run name", name ? name : "(null)");
        return c.status;
    }
    char tmp[1100], group[300];
    hid_t f = h5_create(&c, path, tmp, sizeof tmp);
    snprintf(group, sizeof group, "runs/%s", name);
    hid_t run = h5_group_create(&c, f, group);
    for (size_t a = 0; a < nattrs; a++) {
        if (attrs[a].string)
            h5_attr_string(&c, run, attrs[a].name, attrs[a].string);
        else if (attrs[a].integer)
            h5_attr_int(&c, run, attrs[a].name, (int64_t)attrs[a].number);
        else
            h5_attr_double(&c, run, attrs[a].name, attrs[a].number);
    }
    /* the system's parameters, unless the caller named them */
#define OWN(key, write, value)                                  \
    do {                                                        \
        int given = 0;                                          \
        for (size_t a = 0; a < nattrs; a++)                     \
            given |= !strcmp(attrs[a].name, key);               \
        if (!given)                                             \
            write(&c, run, key, value);                         \
    } while (0)
    for (int k = 0; k < bg_nparameters; k++) {  /* those in effect (parameters.h) */
        const bg_parameter *r = &bg_parameters[k];
        if (r->kind == BG_PARAM_NAMED || !bg_parameter_active(&s->params, k))
            continue;  /* the names are written below, whatever the caller says */
        double v = bg_parameter_recorded(&s->params, k);
        if (!strcmp(r->name, "phi") && s->params.pressure > 0)
            v = m->q[BG_Q_phi].mean;  /* phi follows the pressure: the measurement's mean */
        else if (!strcmp(r->name, "rate"))
            v = m->rate;
        if (r->kind == BG_PARAM_REAL)
            OWN(r->name, h5_attr_double, v);
        else
            OWN(r->name, h5_attr_int, (int64_t)v);
    }
    OWN("dt_rule", h5_attr_string, bg_params_dt_rule_name(&s->params));
    if (s->params.mixture.rule != BG_SIZES_RATIO) {  /* a bidisperse run writes as before */
        char mixture[BG_MIXTURE_SIZES * 52];
        OWN("mixture", h5_attr_string, bg_mixture_format(&s->params.mixture, 17, mixture,
                                                         sizeof mixture));
    }
#undef OWN
    h5_attr_int(&c, run, "bagnold_format", FORMAT);
    h5_attr_string(&c, run, "bagnold_version", BG_VERSION);
    for (int k = 0; k < bg_nparameters; k++) {  /* the named ones by name: "dissipation" */
        const char *value = bg_parameter_named_written(&s->params, k);
        if (value)
            h5_attr_string(&c, run, bg_parameters[k].name, value);
    }
    h5_attr_string(&c, run, "integrator", bg_integrator_name(s->params.dynamics));
    h5_attr_int(&c, run, "finished", m->done >= m->steps);
    h5_attr_int(&c, run, "first", (int64_t)m->first);
    h5_attr_int(&c, run, "was_tracking", m->was_tracking);
#define W_INT(k) h5_attr_int(&c, run, "plan_" #k, (int64_t)m->k);
    PLAN_INTS(W_INT)
#undef W_INT
#define W_DOUBLE(k) h5_attr_double(&c, run, "plan_" #k, m->k);
    PLAN_DOUBLES(W_DOUBLE)
#undef W_DOUBLE
    write_window_plan(&c, run, m, parts);
    /* each average a dataset of one number, with its error and unit */
    hid_t avg = h5_group_create(&c, run, "averages");
    for (int q = 0; q < BG_NQUANTITIES; q++) {
        h5_write(&c, avg, bg_quantity_names[q], H5T_NATIVE_DOUBLE, 0, NULL, 0, &m->q[q].mean);
        h5_unit(&c, avg, bg_quantity_names[q], bg_quantity_units[q]);
        h5_attr_on(&c, avg, bg_quantity_names[q], "err", m->q[q].err);
    }
    h5_group_close(avg);
    const hsize_t nb = BG_THETA_BINS, ne = BG_THETA_BINS + 1;
    double edges[BG_THETA_BINS + 1];
    for (int b = 0; b <= BG_THETA_BINS; b++)
        edges[b] = bg_events_bin_edge(b);
    h5_write(&c, run, "theta", H5T_NATIVE_DOUBLE, 1, &nb, 0, m->theta_density);
    h5_unit(&c, run, "theta", "degree-1");
    h5_write(&c, run, "theta_edges", H5T_NATIVE_DOUBLE, 1, &ne, 0, edges);
    h5_unit(&c, run, "theta_edges", "degree");
    h5_write(&c, run, "theta0", H5T_NATIVE_INT64, 1, &nb, 0, m->theta0);
    h5_group_close(run);
    h5_write_h5md_header(&c, f);
    if (parts & BG_RUN_SERIES)
        write_series(&c, f, name, m, s->steps - m->done, s->params.friction_mu > 0);
    if (parts & BG_RUN_STATE)
        h5_write_snapshot(&c, f, name, s);
    h5_commit(&c, f, tmp, path);
    return c.status;
}

void bg_run_record_free(bg_run_record *rec)
{
    for (size_t a = 0; a < rec->nattrs; a++) {
        free(rec->attrs[a].name);
        free(rec->attrs[a].string);
    }
    free(rec->attrs);
    bg_measurement_free(&rec->m);
    memset(rec, 0, sizeof *rec);
}

/* The averages and their errors: attributes X and X_err of the group
 * averages (format 1), or its datasets X with attribute err (format 2). */
static void read_averages(h5_ctx *c, hid_t run, int format, bg_measurement *m)
{
    hid_t avg = h5_group_open(c, run, "averages");
    for (int q = 0; q < BG_NQUANTITIES && c->status == BG_OK; q++) {
        const char *name = bg_quantity_names[q], *then = bg_store_name_then(name);
        int there = format == 1 ? h5_exists_attr(avg, name) : h5_exists(avg, name);
        if (!there && then && (format == 1 ? h5_exists_attr(avg, then) : h5_exists(avg, then))) {
            name = then;  /* as an earlier version called it */
            there = 1;
        }
        if (q >= BG_Q_FIRST_OPTIONAL && !there) {  /* a run from before it was measured */
            m->q[q] = (bg_estimate){NAN, NAN};
        } else if (format == 1) {
            char key[64];
            m->q[q].mean = h5_read_attr_double(c, avg, name);
            snprintf(key, sizeof key, "%s_err", name);
            m->q[q].err = h5_read_attr_double(c, avg, key);
        } else {
            h5_read(c, avg, name, H5T_NATIVE_DOUBLE, 0, NULL, &m->q[q].mean);
            m->q[q].err = h5_read_attr_on(c, avg, name, "err");
        }
    }
    h5_group_close(avg);
}

/* Collects the numeric and string attributes of the run group. */
typedef struct attr_walk {
    bg_run_record *rec;
    h5_ctx *c;
} attr_walk;

static herr_t add_attr(hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
    (void)info;
    attr_walk *w = data;
    bg_run_record *r = w->rec;
    hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
    hid_t t = a >= 0 ? H5Aget_type(a) : -1;
    H5T_class_t cls = t >= 0 ? H5Tget_class(t) : H5T_NO_CLASS;
    if (t >= 0)
        H5Tclose(t);
    if (a >= 0)
        H5Aclose(a);
    if (cls != H5T_FLOAT && cls != H5T_INTEGER && cls != H5T_STRING)
        return 0;  /* other kinds (arrays of the plan) are not parameters */
    bg_attr *p = realloc(r->attrs, (r->nattrs + 1) * sizeof *p);
    if (!p)
        return -1;
    r->attrs = p;
    bg_attr *at = &r->attrs[r->nattrs];
    memset(at, 0, sizeof *at);
    if (!(at->name = strdup(bg_store_name_now(name))))
        return -1;
    r->nattrs++;
    if (cls == H5T_STRING) {
        if (!(at->string = h5_read_attr_string_dup(w->c, loc, name)))
            return -1;
    } else {
        at->number = h5_read_attr_double(w->c, loc, name);
        at->integer = cls == H5T_INTEGER;
    }
    return w->c->status == BG_OK ? 0 : -1;
}

/* The name of the one run in group runs. */
static void read_name(h5_ctx *c, hid_t runs, char *name, size_t len)
{
    if (c->status != BG_OK)
        return;
    H5G_info_t info;
    if (H5Gget_info(runs, &info) < 0 || info.nlinks != 1) {
        h5_fail(c, BG_EFORMAT, "group 'runs' must hold exactly one run");
        return;
    }
    ssize_t got = H5Lget_name_by_idx(runs, ".", H5_INDEX_NAME, H5_ITER_INC, 0, name, len,
                                     H5P_DEFAULT);
    if (got <= 0 || (size_t)got >= len)
        h5_fail(c, BG_EFORMAT, "cannot read the run's name");
}

/* The numbers a reader sorts, groups and resumes by: finite (Q may be
 * infinite: no dissipation), not negative, and for some above zero. A run
 * whose file says otherwise is no run of bagnold's. The parameters' (their
 * ranges, parameters.h), and those a protocol records. */
static const struct { const char *name; int positive; } protocol_numbers[] = {
    {"run", 0}, {"chain", 0}, {"rung", 0}, {"sample_every", 1},
};

/* Whether attribute name is one of those numbers; and then whether it must
 * be > 0 (a row whose 0 means "derived" records what was derived) and may
 * be infinite. */
static int recorded_number(const char *name, int *positive, int *may_be_inf)
{
    *may_be_inf = 0;
    const int k = bg_parameter_find(name);
    if (k >= 0 && bg_parameters[k].kind != BG_PARAM_NAMED) {
        const bg_parameter *r = &bg_parameters[k];
        *positive = r->lo > 0 || ((r->flags & BG_PARAM_LO_OPEN) && (!r->zero || r->recorded));
        *may_be_inf = isinf(r->hi) && !(r->flags & BG_PARAM_HI_OPEN);
        return 1;
    }
    for (size_t j = 0; j < sizeof protocol_numbers / sizeof *protocol_numbers; j++)
        if (!strcmp(name, protocol_numbers[j].name)) {
            *positive = protocol_numbers[j].positive;
            return 1;
        }
    return 0;
}

/* An integrator's name, as one of the dynamics records it (dynamics.h). */
static int integrator_known(const char *value)
{
    for (int d = 0; d < BG_DYNAMICS_COUNT; d++)
        if (!strcmp(value, bg_dynamics_types[d].integrator))
            return 1;
    return 0;
}

/* The names that say which model ran: one of the known ones. */
static int known_model_name(const char *attr, const char *value)
{
    const int k = bg_parameter_find(attr);
    if (k >= 0 && bg_parameters[k].kind == BG_PARAM_NAMED)  /* the law, the dynamics, ... */
        return bg_parameters[k].from_name(value) >= 0;
    if (!strcmp(attr, "integrator"))
        return integrator_known(value);
    return 1;
}

static void check_parameters(h5_ctx *c, const bg_run_record *rec)
{
    for (size_t a = 0; a < rec->nattrs; a++) {
        const bg_attr *at = &rec->attrs[a];
        int positive, may_be_inf;
        if (recorded_number(at->name, &positive, &may_be_inf)) {
            const int finite = isfinite(at->number) || (may_be_inf && at->number > 0);
            if (at->string || !finite || at->number < 0 || (positive && at->number == 0)) {
                h5_fail(c, BG_EFORMAT, "run '%s': its parameter %s is %s%s, not a %s number",
                        rec->name, at->name, at->string ? "the text " : "",
                        at->string ? at->string : isnan(at->number) ? "NaN" : "out of range",
                        positive ? "positive" : "finite, non-negative");
                return;
            }
        }
        if (!known_model_name(at->name, at->string ? at->string : "")) {
            h5_fail(c, BG_EFORMAT, "run '%s': its %s is not one that bagnold knows", rec->name,
                    at->name);
            return;
        }
    }
    const bg_measurement *m = &rec->m;
    for (int q = 0; q < BG_NQUANTITIES; q++)
        if (m->q[q].err < 0) {  /* NaN is honest: an error that could not be estimated */
            h5_fail(c, BG_EFORMAT, "run '%s': the error of %s is negative", rec->name,
                    bg_quantity_names[q]);
            return;
        }
}

/* The attribute named name, or NULL. */
static const bg_attr *attr_of(const bg_run_record *rec, const char *name)
{
    for (size_t a = 0; a < rec->nattrs; a++)
        if (!strcmp(rec->attrs[a].name, name))
            return &rec->attrs[a];
    return NULL;
}

/* What a reader can check of a record beyond its shapes: the numbers a
 * measurement cannot have produced (a damaged or crafted file). */
static void check_record(h5_ctx *c, const bg_run_record *rec)
{
    const bg_measurement *m = &rec->m;
    check_parameters(c, rec);
    if (c->status != BG_OK)
        return;
    /* an oscillation's record carries its drive, which its readers group by */
    const bg_attr *kind = attr_of(rec, "kind");
    if (kind && kind->string && !strcmp(kind->string, "oscillate"))
        for (const char *const *k = (const char *const[]){"amplitude", "period", "cycles", NULL};
             *k; k++) {
            const bg_attr *d = attr_of(rec, *k);
            if (!d || d->string || !isfinite(d->number)) {
                h5_fail(c, BG_EFORMAT, "run '%s': kind = \"oscillate\" without a finite %s",
                        rec->name, *k);
                return;
            }
        }
    for (size_t a = 0; a < rec->nattrs; a++)
        if (!strcmp(rec->attrs[a].name, "N") && !rec->attrs[a].string
            && rec->attrs[a].number != m->N) {
            h5_fail(c, BG_EFORMAT, "run '%s': its parameter N = %g disagrees with its "
                    "measurement's N = %d", rec->name, rec->attrs[a].number, m->N);
            return;
        }
    for (int b = 0; b < BG_THETA_BINS; b++)
        if (m->theta0[b] < 0 || !(m->theta_density[b] >= 0)) {
            h5_fail(c, BG_EFORMAT, "run '%s': a negative or NaN count in P(theta)", rec->name);
            return;
        }
    for (size_t k = 0; k < m->nseries; k++)
        if (m->marks[k].starts < 0 || m->marks[k].durations < 0
            || !(m->marks[k].duration_sum >= 0) || m->series[k].contacts < 0
            || (k > 0 && (m->marks[k].starts < m->marks[k - 1].starts
                          || m->marks[k].durations < m->marks[k - 1].durations))) {
            h5_fail(c, BG_EFORMAT, "run '%s': sample %zu has event counters that are negative "
                    "or run backwards", rec->name, k);
            return;
        }
    /* the averages of a finished run are finite, whatever the physics, but
     * for the Bagnold coefficients at rate 0 (stress / rate^2) and the
     * contact times when no contact began or ended */
    for (int q = 0; rec->finished && m->used > 0 && q < BG_NQUANTITIES; q++) {
        int may_be_nan = q == BG_Q_tau_dur || q == BG_Q_nu_coll || q >= BG_Q_FIRST_OPTIONAL
                         || (m->rate == 0 && q != BG_Q_p && q != BG_Q_sigma && q != BG_Q_Tg
                             && q != BG_Q_Z && q != BG_Q_W && q != BG_Q_D && q != BG_Q_E_el
                             && q != BG_Q_E_kin);
        if (!may_be_nan && !isfinite(m->q[q].mean)) {
            h5_fail(c, BG_EFORMAT, "run '%s': its average %s is not a finite number", rec->name,
                    bg_quantity_names[q]);
            return;
        }
    }
}

/* Long by design: the layout read back in the order it is written, each
 * field checked where it is read. */
bg_status bg_run_read(const char *path, bg_run_record *rec, bg_system **state,
                      char *msg, size_t len)
{
    h5_ctx c = {path, msg, len, BG_OK};
    memset(rec, 0, sizeof *rec);
    if (state)
        *state = NULL;
    hid_t f = h5_open(&c, path);
    hid_t runs = h5_group_open(&c, f, "runs");
    read_name(&c, runs, rec->name, sizeof rec->name);
    hid_t run = h5_group_open(&c, runs, rec->name);
    bg_measurement *m = &rec->m;
    rec->finished = h5_read_attr_int(&c, run, "finished") != 0;
    m->first = (size_t)h5_read_attr_int(&c, run, "first");
    m->was_tracking = h5_read_attr_int(&c, run, "was_tracking") != 0;
#define R_INT(k) m->k = h5_read_attr_int(&c, run, "plan_" #k);
    PLAN_INTS(R_INT)
#undef R_INT
#define R_DOUBLE(k) m->k = h5_read_attr_double(&c, run, "plan_" #k);
    PLAN_DOUBLES(R_DOUBLE)
#undef R_DOUBLE
    read_window_plan(&c, run, m);
    const int format = h5_exists_attr(run, "bagnold_format")
                       ? (int)h5_read_attr_int(&c, run, "bagnold_format") : 1;
    if (c.status == BG_OK && (format < 1 || format > FORMAT))
        h5_fail(&c, BG_EFORMAT, "run '%s' is in format %d; this bagnold (%s) reads 1 to %d%s",
                rec->name, format, BG_VERSION, FORMAT,
                format > FORMAT ? ": a newer bagnold wrote it" : ", and no bagnold wrote that");
    char observables[300];
    snprintf(observables, sizeof observables, "observables/%s", rec->name);
    hid_t series = -1;
    if (c.status == BG_OK && (format == 1 ? h5_exists(run, "series")
                                           : h5_exists(f, observables)))
        series = format == 1 ? h5_group_open(&c, run, "series")
                             : h5_group_open(&c, f, observables);
    rec->parts = (series >= 0 ? BG_RUN_SERIES : 0)
                 | (h5_exists(f, "parameters") ? BG_RUN_STATE : 0);
    const hsize_t n = series < 0 ? 0
                      : h5_length(&c, series, format == 1 ? "time" : "strain/time");
    const size_t planned = m->every > 0 && m->steps >= 0 ? (size_t)(m->steps / m->every) : 0;
    if (c.status == BG_OK && planned > BG_MAX_SAMPLES)
        h5_fail(&c, BG_EFORMAT, "run '%s': its plan of %zu samples is more than %zu",
                rec->name, planned, BG_MAX_SAMPLES);
    if (c.status == BG_OK && (m->every < 1 || m->steps < 0 || n > planned || m->first > planned
                              || m->N < 2 || m->used < 0 || m->done < 0 || m->done > m->steps
                              || m->theta_events < 0 || !(m->rate >= 0 && m->rate < INFINITY)
                              || rec->finished != (m->done == m->steps)))
        h5_fail(&c, BG_EFORMAT, "run '%s': its plan is inconsistent", rec->name);
    if (series >= 0) {
        read_series(&c, series, format, m, (size_t)n);
        h5_group_close(series);
    }
    read_averages(&c, run, format, m);
    const hsize_t nb = BG_THETA_BINS;
    h5_read(&c, run, "theta", H5T_NATIVE_DOUBLE, 1, &nb, m->theta_density);
    h5_read(&c, run, "theta0", H5T_NATIVE_INT64, 1, &nb, m->theta0);
    attr_walk w = {rec, &c};
    if (c.status == BG_OK
        && H5Aiterate2(run, H5_INDEX_NAME, H5_ITER_INC, NULL, add_attr, &w) < 0)
        h5_fail(&c, BG_EFORMAT, "cannot read the attributes of run '%s'", rec->name);
    if (c.status == BG_OK)
        check_record(&c, rec);
    h5_group_close(run);
    h5_group_close(runs);
    if (state && c.status == BG_OK && !(rec->parts & BG_RUN_STATE))
        h5_fail(&c, BG_EFORMAT, "run '%s' is compact: its file holds no state", rec->name);
    if (state && c.status == BG_OK) {
        *state = h5_read_snapshot(&c, f, rec->name);
        if (*state && (*state)->N != m->N)
            h5_fail(&c, BG_EFORMAT, "run '%s': its state has N = %d, its measurement %d",
                    rec->name, (*state)->N, m->N);
        if (*state && (*state)->params.rate != m->rate)
            h5_fail(&c, BG_EFORMAT, "run '%s': its state has rate %g, its measurement %g",
                    rec->name, (*state)->params.rate, m->rate);
        if (c.status != BG_OK) {
            bg_system_destroy(*state);
            *state = NULL;
        }
    }
    h5_close_file(f);
    if (c.status != BG_OK)
        bg_run_record_free(rec);
    return c.status;
}
