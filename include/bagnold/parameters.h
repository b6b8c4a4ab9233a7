/* parameters.h — the table of bg_params' parameters, one row each.
 *
 * Every layer that lists the parameters loops over this table instead:
 * the defaults (bg_params_init), the range checks (bg_params_check), the
 * options of bagnold.system and the model of bagnold.check_system, the
 * system's fields in Lua, a run's attributes and their check on reading,
 * the exact state's attributes, and bagnold.parameters, which the
 * protocols loop over (the options a sweep passes on, the model compared
 * on --resume). A new model parameter is a row here and its physics.
 *
 * What the table does not say is written where it belongs: relations
 * between parameters (params.c's bg_params_check), the size mixture (a
 * struct of its own, mixture.c), and the step's rule, which the option dt
 * takes as a name instead of a number. */
#ifndef BG_PARAMETERS_H
#define BG_PARAMETERS_H

#include <stddef.h>
#include <bagnold/params.h>

typedef enum bg_parameter_kind {
    BG_PARAM_REAL = 0,  /* a double */
    BG_PARAM_COUNT,     /* an int (N) */
    BG_PARAM_SEED,      /* a uint64_t, whole numbers up to 2^53 (a double holds them) */
    BG_PARAM_NAMED      /* an enum, given and recorded by name (the laws, the dynamics) */
} bg_parameter_kind;

enum bg_parameter_flags {
    BG_PARAM_LO_OPEN = 1 << 0,   /* the range excludes lo */
    BG_PARAM_HI_OPEN = 1 << 1,   /* ... and hi */
    BG_PARAM_REQUIRED = 1 << 2,  /* bagnold.system needs it (N, phi) */
    BG_PARAM_POINT = 1 << 3,     /* a coordinate of the point a run measures (N, phi, Q,
                                  * rate, seed): a sweep sets it per chain or rung */
    BG_PARAM_MODEL = 1 << 4,     /* part of the model: bagnold.check_system reports it, and
                                  * --resume compares it with what a run recorded */
    BG_PARAM_FORMAT_1 = 1 << 5   /* in every exact state since the first format */
};

typedef struct bg_parameter {
    const char *name;     /* as records, tables and bagnold.parameters name it */
    const char *option;   /* the bagnold.system option: "Q"; "friction.mu" for field mu of
                           * the option friction, a table */
    const char *was;      /* NULL, or the option's earlier name, still read with a
                           * deprecation warning ("friction.kt"; the store reads the
                           * records' earlier names, store.h) */
    bg_parameter_kind kind;
    size_t offset;        /* of its field in bg_params */
    double fallback;      /* the default (NAMED: the enum's value) */
    double lo, hi;        /* the range (NAMED: the enum's values) */
    unsigned flags;       /* enum bg_parameter_flags */
    const char *zero;     /* NULL, or what 0 means where it is outside the range: 0 is
                           * then the default, and a script may not give it */
    /* NULL (always), or whether p uses it: a run records it, check_system
     * reports it and --resume compares it only then (it is always checked) */
    int (*in_effect)(const bg_params *p);
    /* NULL (the field), or its value as a run records it: the step derived */
    double (*recorded)(const bg_params *p);
    const char *unit;     /* in units of d_s, m_0 and tau_e (params.h) */
    const char *meaning;  /* "the packing fraction", for messages and documentation */
    /* NAMED only: the enum's names, and back (-1 for an unknown name), and
     * all of them for a message */
    const char *(*name_of)(int value);
    int (*from_name)(const char *name);
    const char *(*names)(char *buf, size_t len);
} bg_parameter;

extern const bg_parameter bg_parameters[];
extern const int bg_nparameters;

/* The row named name (its record's name, or its option: "friction.mu"),
 * or -1. */
int bg_parameter_find(const char *name);

/* The value of row k in p, as a number (NAMED: the enum's value), and set. */
double bg_parameter_get(const bg_params *p, int k);
void bg_parameter_set(bg_params *p, int k, double value);

/* The name a record writes for NAMED row k of p ("CD_n"), or NULL where it
 * writes none: a row always in effect (the law, the dynamics) always has
 * one, another where in effect and not at its default, so that a record
 * without it reads as before. */
const char *bg_parameter_named_written(const bg_params *p, int k);

/* Whether row k is in effect in p (its in_effect, or always). */
int bg_parameter_active(const bg_params *p, int k);

/* Row k's value as a run records it (its `recorded`, or the field), and 0
 * for a row not in effect. */
double bg_parameter_recorded(const bg_params *p, int k);

/* Checks row k's value in p against its range: BG_EINVAL and a message
 * naming the option, its meaning and its range in msg, or BG_OK. */
bg_status bg_parameter_check(const bg_params *p, int k, char *msg, size_t len);

/* Row k's range as text, "in (0, 1]", "> 0, finite" or "CDn, CDt, RD0", into buf;
 * returns buf. */
const char *bg_parameter_range(int k, char *buf, size_t len);

#endif
