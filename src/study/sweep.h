/* SPDX-License-Identifier: Apache-2.0 */
/* sweep.h — design studies of a case: sweeps over a grid of parameters, tornado
 * sensitivities and Monte Carlo of the duty.
 *
 * A parameter is an XPath (libxml2, XPath 1.0) to numeric attributes or element texts of the
 * case, written without namespace prefixes (/dutycycle/machine/payload/@mass).  It must select
 * at least one node and every node must hold one finite number; every selected node gets the
 * parameter's value (a tornado scales each from its own value).  Each variant is the parsed
 * case with its parameters' values written in (shortest round-trip text, numfmt.h),
 * serialised and loaded with sl_dutycycle_load_buffer_with, so it is validated like a case (a
 * variant that fails becomes a row with its error), its candidates the study's catalogue read
 * once when it opened (a variant reads no file), then run through sl_run_compute.  The text is
 * parsed once: the values are written into that document (the study's held case) and it is
 * validated and loaded as it is (sl_dutycycle_load_document), unless a value's text could move the
 * lines the messages name or the size the loader bounds (then each variant is serialised and parsed).
 *
 * Variants are numbered 0..n_variants-1: in a grid the last parameter varies fastest; in a
 * tornado variant 0 is the case itself, then parameter p down (1 + 2p) and up (2 + 2p); in
 * a Monte Carlo study variant i draws its values from its own stream (xoshiro256**, seeded
 * by splitmix64 from the seed and i), so a row depends on the seed and i only.
 * sl_sweep_run computes the variants K, K+M, K+2M, ... of a slice K/M (0/1: all) on `jobs`
 * worker processes (fork: the loader and libxml2's error handler use process-wide state, so
 * workers are processes, not threads); rows land at their variant's index whatever the
 * scheduling.
 */
#ifndef SL_SWEEP_H
#define SL_SWEEP_H

#include <stddef.h>
#include <stdio.h>
#include <time.h>

#include "output.h"
#include "roller.h"
#include "sizing.h"
#include "status.h"

#define SL_SWEEP_MAX_PARAMS 8
#define SL_SWEEP_MAX_VARIANTS 100000UL /* a larger study is refused (rows are held in memory) */
#define SL_SWEEP_MAX_COLUMNS (SL_SIZING_MAX_CHECKS + SL_DUTYCYCLE_MAX_DETAILS)
#define SL_SWEEP_PATH_TEXT 512
#define SL_SWEEP_ERROR_TEXT 320

typedef enum { SL_SWEEP_GRID, SL_SWEEP_TORNADO, SL_SWEEP_MC } sl_sweep_kind_t;

typedef enum { SL_DIST_NORMAL, SL_DIST_LOGNORMAL, SL_DIST_UNIFORM, SL_DIST_TRIANGULAR } sl_dist_kind_t;

typedef struct {
    char path[SL_SWEEP_PATH_TEXT];  /* the XPath as given */
    char name[80];                  /* its CSV column: the node's element and attribute names, [A-Za-z0-9_] */
    char unit[24];                  /* the node's unit as the schema documents it ("unit: kg"), or "" unknown */
    double base;                    /* the value of its first node in the case */
    size_t n_nodes;                 /* nodes it selects */
    void **nodes;                   /* the selected nodes (xmlNode *), private */
    void **held_nodes;              /* the same nodes of the study's held case (sl_sweep_t.held), private */
    double *node_base;              /* each node's value in the case */
    size_t n_values;                /* grid: the values */
    double *values;                 /* owned */
    double percent;                 /* tornado: moved by +-percent of each node's value */
    sl_dist_kind_t dist;            /* Monte Carlo */
    double a, b, c;                 /* normal: mean, sd; lognormal: mu, sigma of ln; uniform: lo, hi;
                                       triangular: lo, mode, hi */
} sl_sweep_param_t;

/* One column of checks: a check of the candidates or of the structure, by id and name. */
typedef struct {
    char id[32];
    char name[112];
    char label[160];                /* the CSV column stem: id, or id_name when the id repeats ([A-Za-z0-9_]) */
    char unit[16];                  /* the check's own unit ("h" a life in hours, "" dimensionless) */
} sl_sweep_column_t;

typedef struct {
    int done;                       /* computed (rows of other slices stay 0) */
    int status;                     /* SL_OK, or the variant's error */
    char error[SL_SWEEP_ERROR_TEXT];
    char chosen[64];                /* "" when none passes */
    char shown[64];                 /* the candidate shown (sl_sizing_shown), "" when none */
    int pass;                       /* the run's verdict is "pass": every check of the chosen bearing, the
                                       structure and the cylinders made and passed */
    char verdict[16];               /* the run's verdict in its JSON's words (sl_run_verdict_name): "pass",
                                       "fail", "not verified" (a check it lacks the data for), "not sized" */
    double value[SL_SWEEP_MAX_PARAMS];     /* the parameters' values (a tornado: the first node's) */
    double check_value[SL_SWEEP_MAX_COLUMNS], check_util[SL_SWEEP_MAX_COLUMNS]; /* NaN: no such check */
    double lnm_hours, l10_hours, static_safety;  /* of the shown candidate (NaN without one) */
    double fa_peak, fr_peak, m_peak;             /* largest |Fa| (N), |Fr| (N), |M| (N m) over every cycle */
    double case_lnm_hours, case_static_safety;   /* of the case's bearing (NaN when the variant lacks it) */
    double target_hours;                         /* the variant's target life (NaN without a duty) */
    /* the shown candidate's roller rows (roller_pass.h; row 1 the crossed or the main axial row, 2 the
     * retaining, 3 the radial row) at its governing point: NaN when it has no such row */
    double roller_line_max[SL_ROLLER_MAX_ROWS];  /* the largest slice line load, N/m */
    double roller_p_max[SL_ROLLER_MAX_ROWS];     /* the largest slice pressure, Pa */
    double roller_safety[SL_ROLLER_MAX_ROWS];    /* the row's load safety fs (p_lim / p_max)^2 */
    double roller_hours[SL_ROLLER_MAX_ROWS];     /* the row's slice life over the duty, its raceways in series, h */
} sl_sweep_row_t;

typedef struct {
    sl_sweep_kind_t kind;
    char case_path[SL_PATH_MAX];
    unsigned char case_sha256[32];  /* of the case file as read (the report's document control) */
    size_t n_reads;                 /* the files the case reads besides itself (its catalogue, each measured
                                       history): inputs no output may overwrite */
    char (*reads)[SL_PATH_MAX];     /* n_reads paths, owned */
    size_t n_params;
    sl_sweep_param_t param[SL_SWEEP_MAX_PARAMS];
    size_t n_columns;
    sl_sweep_column_t column[SL_SWEEP_MAX_COLUMNS];
    double target_hours;            /* the case's target life (NaN without a duty) */
    int roller_rows;                /* the most rows of a candidate with a roller <raceway> (0: none): the
                                       sweep CSV's roller_rowN columns, N = 1..roller_rows */
    char case_bearing[64];          /* the candidate the case itself shows ("" none): tornado and
                                       Monte Carlo follow this one bearing, a sweep's CSV gives both */
    unsigned long long seed;        /* Monte Carlo */
    size_t n_variants;              /* of the whole study (every slice) */
    size_t slice_k, slice_m;        /* the slice last run */
    sl_sweep_row_t *row;            /* n_variants, shared with the workers while they run */
    size_t row_bytes;
    void *doc;                      /* the parsed case (xmlDoc), private */
    void *held;                     /* the case as each variant's text would parse (xmlDoc; NULL: each variant
                                       is serialised and parsed): its values written in, it is loaded as it
                                       is (sl_sweep_plan), private */
    sl_catalogue_t catalogue;       /* the case's catalogue, read once (n 0: none), every variant's candidates */
} sl_sweep_t;

/* Read the case, validate it and run it once (its checks name the columns).  s is zeroed
 * first; release with sl_sweep_free. */
int sl_sweep_open(sl_sweep_t *s, const char *case_path, sl_diag_t *diag);

/* Add a parameter.  Grid: "PATH=FROM:TO:N" or "PATH=v1,v2,...".  Tornado: "PATH=±PCT" (also
 * "+-PCT" or "PCT").  Monte Carlo: "PATH=normal:MEAN:SD", "lognormal:MU:SIGMA" (of ln x),
 * "uniform:LO:HI", "triangular:LO:MODE:HI".  Every kind of a study must be the same. */
int sl_sweep_add(sl_sweep_t *s, sl_sweep_kind_t kind, const char *spec, sl_diag_t *diag);

/* Fix the number of variants (n_mc: Monte Carlo samples), allocate the rows and hold the case
 * for the variants (held); a study of more than SL_SWEEP_MAX_VARIANTS variants is refused. */
int sl_sweep_plan(sl_sweep_t *s, size_t n_mc, unsigned long long seed, sl_diag_t *diag);

/* The values of variant i (n_params of them), as written into the case. */
void sl_sweep_values(const sl_sweep_t *s, size_t i, double *values);

/* Compute the variants of slice k/m with jobs worker processes (jobs 1: in this process). */
int sl_sweep_run(sl_sweep_t *s, size_t k, size_t m, int jobs, sl_diag_t *diag);

/* The rows of the slice as CSV (header first): variant, the parameters, status, chosen,
 * shown, pass, verdict, each column's value and utilisation, life, static safety, peaks, the case's
 * bearing, target, with a roller <raceway> candidate for each roller row N its
 * roller_rowN_line_load_max_N_m, roller_rowN_p_max_Pa, roller_rowN_load_safety and
 * roller_rowN_life_s (the shown candidate's), error; plain NAME_UNIT columns, lives in s. */
int sl_sweep_write_csv(const sl_sweep_t *s, FILE *f);

/* The parameters' sidecar BASE-sweep-parameters.csv: each parameter's column in the sweep
 * CSV, its unit (the schema's documentation, the case's unit attribute), its XPath, the
 * number of nodes it selects and the case's value of the first. */
int sl_sweep_write_params_csv(const sl_sweep_t *s, FILE *f);

/* Tornado: for parameter p the lives and safeties of the case's bearing down / base / up and
 * the elasticities d ln L / d ln p and d ln S0 / d ln p (central difference; NaN when not
 * finite).  One bearing throughout: a derivative across a change of the chosen bearing
 * would mean nothing. */
typedef struct {
    double low, high;                   /* the parameter's values */
    double life[3], safety[3];          /* down, base, up */
    double life_elasticity, safety_elasticity;
} sl_sweep_tornado_t;

void sl_sweep_tornado(const sl_sweep_t *s, size_t p, sl_sweep_tornado_t *t);
int sl_sweep_write_tornado_csv(const sl_sweep_t *s, FILE *f);

/* Monte Carlo: of the first n_first rows computed without error, the probability that the
 * life of the case's bearing misses the variant's target, with its 95 % Wilson interval;
 * mean and quantiles of that bearing's life and static safety. */
typedef struct {
    size_t n, misses, failed;           /* rows counted, lives below the target, rows in error or without the bearing */
    double p_miss, p_lo, p_hi;
    double life_mean, life_p05, life_p50, life_p95;
    double safety_mean, safety_p05, safety_p50, safety_p95;
} sl_sweep_mc_t;

void sl_sweep_mc_summary(const sl_sweep_t *s, size_t n_first, sl_sweep_mc_t *mc);
int sl_sweep_write_mc_csv(const sl_sweep_t *s, FILE *f);

/* The PDF of the study (sweep_report.c): curves against each parameter, a heat map for a
 * two-parameter grid, the tornado chart and table, the Monte Carlo histograms and
 * convergence.  date: the PDF's creation date (sl_report_date). */
int sl_sweep_report_write(const sl_sweep_t *s, const char *path, sl_outset_t *set, time_t date, sl_diag_t *diag);

/* A standard uniform, normal from the variant's stream (exposed for the tests). */
typedef struct {
    unsigned long long s[4];
} sl_sweep_rng_t;

void sl_sweep_rng_seed(sl_sweep_rng_t *r, unsigned long long seed, unsigned long long stream);
unsigned long long sl_sweep_rng_next(sl_sweep_rng_t *r);

void sl_sweep_free(sl_sweep_t *s);

#endif
