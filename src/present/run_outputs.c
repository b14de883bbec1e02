/* SPDX-License-Identifier: Apache-2.0 */
/* run_outputs.c — the outputs of one computed run (run_outputs.h).
 *
 * Outputs are written in this order, all into one output set: per cycle the loads and drive
 * CSVs, the result tables, the PDF, and last the JSON, which lists every file of the set.
 *
 * The loads and drives CSVs (and report_hydraulics.c's cylinders CSV) hold every sample at full
 * rate, so they are written while the analysis streams the samples (the sink of its passes,
 * analysis.h sl_analysis_sink_t), not read from the analysis: it keeps per cycle only trace.h's
 * SL_TRACE_BUCKETS buckets a column, so that its memory does not grow with the cycle (a measured
 * history of 10^7 rows of 22 columns kept whole would be 1.8 GB).  Nothing is judged from them.
 * The cylinders CSV of a cycle is written with its loads but listed after the cylinders' table
 * (sl_outset_list_last), where the outputs have always listed it.
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "run_outputs.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "numfmt.h"
#include "report.h"
#include "results.h"
#include "signals.h"

/* ---- the loads CSV ---------------------------------------------------------------------- */

struct sl_run_loads {
    FILE *fp, *drives;       /* drives: the joint forces' CSV, or NULL */
    size_t n_signals, first_force;
    sl_signal_t *sig;
};

/* ",number": the shortest round-trip text (numfmt.h); a non-finite value is an empty field */
static void csv_num(FILE *f, double v)
{
    fputc(',', f);
    sl_numfmt_put(f, v);
}

/* one row a sample: the signals of the table up to M in the loads CSV, t and the joint
 * forces in the drives CSV */
int sl_run_loads_row(void *ctx, const sl_ringload_sample_t *s)
{
    sl_run_loads_t *c = ctx;
    FILE *f = c->fp;
    sl_numfmt_put(f, s->info.t);
    for (size_t k = 1; k < c->first_force; k++) csv_num(f, sl_signal_value(c->sig[k], s));
    fputc('\n', f);
    if (c->drives) {
        sl_numfmt_put(c->drives, s->info.t);
        for (size_t k = c->first_force; k < c->n_signals; k++) csv_num(c->drives, sl_signal_value(c->sig[k], s));
        fputc('\n', c->drives);
    }
    return ferror(f) || (c->drives && ferror(c->drives)) ? SL_EIO : SL_OK;
}

/* a header: t_s, then NAME_UNIT of the signals [from, to) of the table */
static void csv_header(FILE *f, const sl_signal_t *sig, size_t from, size_t to)
{
    fprintf(f, "t_s");
    for (size_t k = from; k < to; k++) {
        char name[32];
        sl_signal_name(sig[k], name, sizeof name);
        fprintf(f, ",%s_%s", name, sl_signal_column_unit(sig[k]));
    }
    fputc('\n', f);
}

sl_run_loads_t *sl_run_loads_new(const sl_dutycycle_t *dc, FILE *f, FILE *drives, const char *name, sl_diag_t *diag)
{
    size_t nj = dc->machine.n_bodies, n = sl_signals_count(nj);
    sl_run_loads_t *w = calloc(1, sizeof *w);
    if (w)
        *w = (sl_run_loads_t){.fp = f, .drives = drives, .n_signals = n, .first_force = n - nj,
                              .sig = calloc(n, sizeof *w->sig)};
    if (!w || !w->sig) {
        free(w);
        sl_diag_set(diag, SL_ENOMEM, name, 0, "out of memory");
        return NULL;
    }
    for (size_t k = 0; k < n; k++)
        w->sig[k] = sl_signals_at(nj, k);
    csv_header(f, w->sig, 1, w->first_force);
    if (drives)
        csv_header(drives, w->sig, w->first_force, n);
    return w;
}

int sl_run_loads_end(sl_run_loads_t *w, int status, const sl_dutycycle_t *dc, const char *name, sl_diag_t *diag)
{
    int err = errno, bad = w && (ferror(w->fp) || (w->drives && ferror(w->drives)));
    free(w ? w->sig : NULL);
    free(w);
    if (status == SL_EIO && bad) /* the CSV failed to write: say why */
        sl_diag_set(diag, SL_EIO, name, 0, "cannot write output: %s", err ? strerror(err) : "write error");
    else if (status != SL_OK)
        sl_diag_default_file(diag, dc->path);
    return status;
}

/* ---- the full-rate CSVs as the sink of the run's passes ---------------------------------- */

struct sl_run_csv {
    const sl_run_names_t *names;
    sl_outset_t *set;
    const sl_dutycycle_t *dc;
    sl_analysis_sink_t sink;
    sl_output_t loads, drives, cylinders; /* the cycle's, open while it streams (cylinders.set NULL: none) */
    sl_run_loads_t *rows;                  /* the loads and drives rows, NULL when the cycle has none */
    char *loads_name;
    char cylinders_name[4200];
    int cylinders_failed;                  /* the cylinders CSV failed to write */
};

/* BASE-CYCLE-SUFFIX.csv, however many cycles the case has: adding a cycle renames no file
 * (malloc'ed) */
static char *cycle_csv_name(const sl_run_names_t *names, const sl_dutycycle_t *dc, size_t c, const char *suffix)
{
    size_t n = strlen(names->base) + strlen(dc->cycle[c].name) + strlen(suffix) + 8;
    char *p = malloc(n);
    if (!p)
        return NULL;
    snprintf(p, n, "%s-%s-%s.csv", names->base, dc->cycle[c].name, suffix);
    return p;
}

static int csv_sample(void *ctx, const sl_ringload_sample_t *x)
{
    sl_run_csv_t *w = ctx;
    int st = w->rows ? sl_run_loads_row(w->rows, x) : SL_OK;
    if (st == SL_OK && w->cylinders.set && sl_report_cylinders_csv_row(w->dc, w->cylinders.fp, x) != SL_OK) {
        w->cylinders_failed = 1;
        st = SL_EIO;
    }
    return st;
}

/* close the cycle's outputs: committed after its last sample (status SL_OK), else removed */
static int csv_end(void *ctx, int status, sl_diag_t *diag)
{
    sl_run_csv_t *w = ctx;
    if (w->rows)
        status = sl_run_loads_end(w->rows, status, w->dc, w->loads_name, diag);
    w->rows = NULL;
    if (status == SL_EIO && w->cylinders_failed)
        status = sl_diag_set(diag, SL_EIO, w->cylinders_name, 0, "cannot write output");
    sl_output_t *out[3] = {&w->loads, &w->drives, &w->cylinders};
    for (int k = 0; k < 3; k++) {
        if (!out[k]->set)
            continue;
        if (status == SL_OK)
            status = sl_output_commit(out[k], diag);
        else
            sl_output_abort(out[k]);
        out[k]->set = NULL;
    }
    free(w->loads_name);
    w->loads_name = NULL;
    w->cylinders_failed = 0;
    return status;
}

/* open the CSVs cycle c has: the loads and drives unless the cycle is long and not asked for, the
 * cylinders' (sl_report_cylinders_csv_path) */
static int csv_begin(void *ctx, const sl_dutycycle_t *dc, size_t c, int *takes, sl_diag_t *diag)
{
    sl_run_csv_t *w = ctx;
    const sl_run_names_t *names = w->names;
    w->dc = dc;
    *takes = 0;
    int loads = sl_cycle_sample_count(&dc->cycle[c]) <= SL_RUN_CSV_MAX_SAMPLES || names->full_csv;
    int cylinders = sl_report_cylinders_csv_path(dc, c, names->base, w->cylinders_name, sizeof w->cylinders_name);
    if (!loads && !cylinders)
        return SL_OK; /* a long cycle: its full-rate CSVs only when asked for */
    *takes = 1;
    int st = SL_OK;
    if (loads) {
        char *drives = cycle_csv_name(names, dc, c, "drives");
        w->loads_name = cycle_csv_name(names, dc, c, "loads");
        st = w->loads_name && drives ? sl_output_open(&w->loads, w->set, w->loads_name, diag)
                                     : sl_diag_set(diag, SL_ENOMEM, names->base, 0, "out of memory");
        if (st == SL_OK)
            st = sl_output_open(&w->drives, w->set, drives, diag);
        if (st == SL_OK && !(w->rows = sl_run_loads_new(dc, w->loads.fp, w->drives.fp, w->loads_name, diag)))
            st = SL_ENOMEM;
        free(drives);
    }
    if (st == SL_OK && cylinders && (st = sl_output_open(&w->cylinders, w->set, w->cylinders_name, diag)) == SL_OK)
        sl_report_cylinders_csv_header(dc, w->cylinders.fp);
    if (st == SL_OK)
        return SL_OK;
    *takes = 0; /* what was opened is removed here */
    return csv_end(w, st, diag);
}

sl_run_csv_t *sl_run_csv_new(const sl_run_names_t *names, sl_outset_t *set, sl_diag_t *diag)
{
    sl_run_csv_t *w = calloc(1, sizeof *w);
    if (!w) {
        sl_diag_set(diag, SL_ENOMEM, names->base, 0, "out of memory");
        return NULL;
    }
    w->names = names;
    w->set = set;
    w->sink = (sl_analysis_sink_t){.begin = csv_begin, .sample = csv_sample, .end = csv_end, .ctx = w};
    return w;
}

const sl_analysis_sink_t *sl_run_csv_sink(const sl_run_csv_t *csv)
{
    return csv && csv->names->base ? &csv->sink : NULL;
}

void sl_run_csv_free(sl_run_csv_t *csv)
{
    if (csv)
        csv_end(csv, SL_EINTERNAL, NULL);
    free(csv);
}

int sl_run_protect_inputs(sl_outset_t *set, const char *input, const sl_dutycycle_t *dc, sl_diag_t *diag)
{
    int st = sl_outset_protect(set, input, diag);
    if (st == SL_OK && dc->catalogue[0])
        st = sl_outset_protect(set, dc->catalogue, diag);
    for (size_t c = 0; st == SL_OK && dc->measured && c < dc->n_cycles; c++)
        if (dc->measured[c].present)
            st = sl_outset_protect(set, dc->measured[c].path, diag);
    return st;
}

int sl_run_write(const sl_run_t *run, const sl_run_names_t *names, sl_outset_t *set, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = run->dc;
    sl_report_t rep = {.dutycycle = dc, .cycle = run->cycle,
                       .input_name = names->input_name, .version = names->version, .date = sl_report_date(),
                       .sizing = run->sizing, .n_sizing = run->sizing ? dc->n_bearings : 0, .chosen = run->chosen,
                       .shown = run->shown,
                       .structure = run->has_structure ? &run->structure : NULL, .outputs = set,
                       .collective = run->collective.level ? &run->collective : NULL,
                       .pose = &run->pose};
    rep.hydraulics = run->hydraulics.n_cylinders ? &run->hydraulics : NULL;
    rep.verdict = sl_run_verdict_name(run);
    rep.others_not_verified = sl_run_others_not_verified(run);
    int st = SL_OK; /* the full-rate CSVs were written while the samples streamed (sl_run_csv_t) */
    if (st == SL_OK && names->base)
        st = sl_results_write_tables(&rep, names->base, diag);
    if (st == SL_OK && names->base && rep.hydraulics)
        st = sl_report_hydraulics_tables(&rep, names->base, diag);
    if (st == SL_OK)
        st = sl_report_write(&rep, names->pdf, diag);
    if (st == SL_OK && names->json)
        st = sl_results_write_json(&rep, names->json, diag);
    return st;
}

/* ---- publishing ------------------------------------------------------------------------- */

/* the canonical folder of a path and its last component (malloc'ed folder, NULL if none) */
static char *real_folder(const char *path, const char **last)
{
    const char *slash = strrchr(path, '/');
    *last = slash ? slash + 1 : path;
    char *dir = slash ? strndup(path, (size_t)(slash - path) + (slash == path)) : strdup(".");
    char *real = dir ? realpath(dir, NULL) : NULL;
    free(dir);
    return real;
}

/* 1 when an earlier output is a CSV of this base that this run did not write */
static int is_stale(const char *old, const sl_outset_t *set, const char *base_dir, const char *base_name)
{
    struct stat so, sc;
    if (lstat(old, &so) != 0 || !S_ISREG(so.st_mode))
        return 0;
    for (size_t k = 0; k < sl_outset_count(set); k++)
        if (strcmp(sl_outset_path(set, k), old) == 0 ||
            (stat(sl_outset_path(set, k), &sc) == 0 && sc.st_dev == so.st_dev && sc.st_ino == so.st_ino))
            return 0;
    const char *last;
    char *dir = real_folder(old, &last);
    size_t nb = strlen(base_name), nl = strlen(last);
    int ours = dir && strcmp(dir, base_dir) == 0 && nl > nb + 5 && strncmp(last, base_name, nb) == 0 &&
               last[nb] == '-' && strcmp(last + nl - 4, ".csv") == 0;
    free(dir);
    return ours;
}

int sl_run_publish(sl_outset_t *set, const sl_run_names_t *names, sl_diag_t *diag)
{
    char **old = NULL;
    size_t n_old = 0;
    int st = names->json && names->base ? sl_results_previous_outputs(names->json, &old, &n_old, diag) : SL_OK;
    if (st == SL_OK)
        st = sl_outset_publish(set, diag);
    const char *base_name;
    char *base_dir = st == SL_OK && names->base ? real_folder(names->base, &base_name) : NULL;
    for (size_t k = 0; k < n_old; k++) {
        if (base_dir && is_stale(old[k], set, base_dir, base_name))
            unlink(old[k]);
        free(old[k]);
    }
    free(old);
    free(base_dir);
    return st;
}
