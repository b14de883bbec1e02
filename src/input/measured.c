/* SPDX-License-Identifier: Apache-2.0 */
/* measured.c — a measured load history read from a file and handed to a ring-load sink
 * (measured.h).  CSV goes through the series reader (series.h), one reader per column, so
 * that every rule of `slewlife rainflow`'s files holds here too; HDF5 through libhdf5
 * (measured_hdf5.c).  One streaming core (push_row, emit) checks every row, keeps a window of
 * four rows for the derivatives of q1 and builds the kernel's sample. */
#include "measured.h"

#include <errno.h>
#include <float.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base.h"
#include "measured_internal.h"
#include "sha256.h"
#include "series.h"
#include "signals.h"

/* ---- columns and units --------------------------------------------------------------------- */

const char *sl_measured_format_name(sl_measured_format_t f) { return f == SL_MEASURED_HDF5 ? "hdf5" : "csv"; }

/* "q12" -> 12 with prefix "q"; 0 when it is not prefix + a positive decimal */
static size_t numbered(const char *s, const char *prefix)
{
    size_t n = strlen(prefix), v = 0;
    if (strncmp(s, prefix, n) != 0 || s[n] < '1' || s[n] > '9')
        return 0;
    for (const char *p = s + n; *p; p++) {
        if (*p < '0' || *p > '9' || v > 100000)
            return 0;
        v = 10 * v + (size_t)(*p - '0');
    }
    return v;
}

int sl_measured_column_kind(const char *q, size_t n_joints, sl_measured_column_t *col, sl_diag_t *diag)
{
    static const struct { const char *name; sl_measured_kind_t kind; } fixed[] = {
        {"t", SL_MQ_T}, {"Fa", SL_MQ_FA}, {"Fr", SL_MQ_FR}, {"M", SL_MQ_M}, {"M-angle", SL_MQ_M_ANGLE},
        {"qd1", SL_MQ_QD1}};
    col->index = 0;
    for (size_t k = 0; k < sizeof fixed / sizeof fixed[0]; k++)
        if (strcmp(q, fixed[k].name) == 0) {
            col->kind = fixed[k].kind;
            return SL_OK;
        }
    size_t i;
    if ((i = numbered(q, "lambda")) >= 1 && i <= 5) {
        col->kind = SL_MQ_LAMBDA;
        col->index = i - 1;
        return SL_OK;
    }
    if ((i = numbered(q, "q")) >= 1 && i <= n_joints) {
        col->kind = SL_MQ_Q;
        col->index = i - 1;
        return SL_OK;
    }
    if ((i = numbered(q, "Q")) >= 1 && i <= n_joints) {
        col->kind = SL_MQ_JOINT_FORCE;
        col->index = i - 1;
        return SL_OK;
    }
    return sl_diag_set(diag, SL_EINVAL, NULL, 0, "unknown quantity '%.64s': a measured column is one of t, Fa, Fr, M, "
                       "M-angle, lambda1..lambda5, q1..q%zu, qd1, Q1..Q%zu", q, n_joints, n_joints);
}

typedef enum { DIM_TIME, DIM_FORCE, DIM_MOMENT, DIM_ANGLE, DIM_RATE } dim_t;

static dim_t column_dim(const sl_measured_column_t *c)
{
    switch (c->kind) {
    case SL_MQ_T: return DIM_TIME;
    case SL_MQ_FA: case SL_MQ_FR: return DIM_FORCE;
    case SL_MQ_M: return DIM_MOMENT;
    case SL_MQ_LAMBDA: return c->index < 3 ? DIM_FORCE : DIM_MOMENT;
    case SL_MQ_JOINT_FORCE: return DIM_MOMENT; /* revolute joints: a torque */
    case SL_MQ_QD1: return DIM_RATE;
    default: return DIM_ANGLE;
    }
}

static const sl_unit_kind_t dim_kind[] = {SL_UNIT_TIME, SL_UNIT_FORCE, SL_UNIT_MOMENT, SL_UNIT_ANGLE, SL_UNIT_RATE};

/* the units of dimension d as a message lists them (the one unit table, base/units.c) */
static const char *dim_units(dim_t d, char *buf, size_t size)
{
    sl_unit_names(dim_kind[d], buf, size);
    return buf;
}

/* the SI factor of unit for dimension d, 0 when it is not one of its units */
static double unit_scale(dim_t d, const char *u)
{
    return sl_unit_factor(dim_kind[d], u); /* the one unit table, base/units.c */
}

/* the column's scale from its unit (given in the case, else the file's unit: NULL or "" when
 * the file has none); where names the column for the message */
int sl_measured_unit(sl_measured_column_t *c, const char *file_unit, int suffix, const char *path, long line,
                     sl_diag_t *diag)
{
    dim_t d = column_dim(c);
    int given = c->unit[0] != '\0', in_file = file_unit && file_unit[0];
    char units[160];
    if (!given && !in_file)
        return sl_diag_set(diag, SL_EINVAL, path, line, "column '%s' (%s): no unit: give <column unit=...> (%s)",
                           c->name, c->quantity, dim_units(d, units, sizeof units));
    /* a CSV header's suffix that is no unit of this quantity (Fa_left) says nothing when the case gives the unit */
    if (given && in_file && suffix && unit_scale(d, file_unit) == 0.0)
        in_file = 0;
    const char *u = given ? c->unit : file_unit;
    double s = unit_scale(d, u);
    if (s == 0.0)
        return sl_diag_set(diag, SL_EINVAL, path, line, "column '%s' (%s): unknown unit '%.32s'%s: the units of %s are %s",
                           c->name, c->quantity, u, given ? "" : " (the file's)", c->quantity,
                           dim_units(d, units, sizeof units));
    if (given && in_file && unit_scale(d, file_unit) != 0.0 && unit_scale(d, file_unit) != s)
        return sl_diag_set(diag, SL_EINVAL, path, line, "column '%s' (%s): the case says unit '%s', the file '%.32s'",
                           c->name, c->quantity, c->unit, file_unit);
    c->scale = s;
    return SL_OK;
}

int sl_measured_check_columns(const sl_measured_t *m, const char *case_path, sl_diag_t *diag)
{
    int seen_fixed[8] = {0}, lambdas = 0, loads = 0;
    unsigned char seen_q[SL_MEASURED_MAX_COLUMNS * 4] = {0};
    for (size_t k = 0; k < m->n_columns; k++) {
        const sl_measured_column_t *c = &m->column[k];
        int twice = 0;
        if (c->kind == SL_MQ_Q || c->kind == SL_MQ_JOINT_FORCE || c->kind == SL_MQ_LAMBDA) {
            size_t slot = (c->kind == SL_MQ_LAMBDA ? 0 : c->kind == SL_MQ_Q ? 1 : 2) * SL_MEASURED_MAX_COLUMNS + c->index;
            if (c->index < SL_MEASURED_MAX_COLUMNS)
                twice = seen_q[slot]++ > 0;
        } else
            twice = seen_fixed[c->kind]++ > 0;
        if (twice)
            return sl_diag_set(diag, SL_EINVAL, case_path, 0, "measured file '%s': quantity %s is mapped twice",
                               m->file, c->quantity);
        lambdas += c->kind == SL_MQ_LAMBDA;
        loads += c->kind == SL_MQ_FA || c->kind == SL_MQ_FR || c->kind == SL_MQ_M;
    }
    const char *missing = !seen_fixed[SL_MQ_T] ? "t (the time)" : !seen_q[SL_MEASURED_MAX_COLUMNS] ? "q1 (the slewing angle)" : NULL;
    if (!missing && lambdas && loads)
        return sl_diag_set(diag, SL_EINVAL, case_path, 0, "measured file '%s': give either Fa, Fr, M or lambda1..lambda5, "
                           "not both", m->file);
    if (!missing && lambdas && lambdas < 5)
        missing = "lambda1..lambda5 (all five)";
    if (!missing && !lambdas && loads < 3)
        missing = !seen_fixed[SL_MQ_FA] ? "Fa" : !seen_fixed[SL_MQ_FR] ? "Fr" : "M";
    if (!missing && seen_fixed[SL_MQ_M_ANGLE] && lambdas)
        return sl_diag_set(diag, SL_EINVAL, case_path, 0, "measured file '%s': M-angle goes with Fa, Fr, M; the ring "
                           "load lambda1..lambda5 has the moment's direction already", m->file);
    if (missing)
        return sl_diag_set(diag, SL_EINVAL, case_path, 0, "measured file '%s': no column for %s: a measured cycle needs "
                           "t, q1 and either Fa, Fr, M or lambda1..lambda5", m->file, missing);
    return SL_OK;
}

void sl_measured_set_lambda_sources(sl_measured_t *m)
{
    int lambdas = 0, angle = 0;
    for (size_t k = 0; k < m->n_columns; k++) {
        lambdas |= m->column[k].kind == SL_MQ_LAMBDA;
        angle |= m->column[k].kind == SL_MQ_M_ANGLE;
    }
    for (int i = 0; i < 5; i++)
        m->lambda_source[i] = SL_LAMBDA_GIVEN;
    if (lambdas)
        return;
    m->lambda_source[0] = SL_LAMBDA_IS_FR; /* loads_of_row: lambda1 = Fr, its direction not measured */
    m->lambda_source[1] = SL_LAMBDA_ZERO;  /* lambda2 = 0 */
    if (!angle) {
        m->lambda_source[3] = SL_LAMBDA_ZERO; /* psi = 0: lambda4 = -M sin 0 */
        m->lambda_source[4] = SL_LAMBDA_IS_M; /* lambda5 = M cos 0 */
    }
}

int sl_measured_has_signal(const sl_measured_t *m, const char *signal)
{
    sl_signal_t s; /* the one table of names, kernel/signals.c */
    if (!sl_signal_parse(signal, &s))
        return 0;
    if (s.kind == SL_SIGNAL_T || sl_signal_is_ring_load(s) || (s.kind <= SL_SIGNAL_QDD && s.index == 0))
        return 1; /* always there: t, the ring load and the slewing joint's q1, qd1, qdd1 */
    size_t i;
    sl_measured_kind_t kind;
    if ((i = numbered(signal, "q")) >= 1)
        kind = SL_MQ_Q;
    else if ((i = numbered(signal, "Q")) >= 1)
        kind = SL_MQ_JOINT_FORCE;
    else
        return 0; /* FW, qd2.., qdd2.. */
    for (size_t k = 0; k < m->n_columns; k++)
        if (m->column[k].kind == kind && m->column[k].index == i - 1)
            return 1;
    return 0;
}

/* ---- the sources: one interface for CSV and HDF5 ----------------------------------------- */

static int csv_open(source_t *src, int units, sl_diag_t *diag)
{
    const sl_measured_t *m = src->m;
    for (size_t c = 0; c < m->n_columns; c++) {
        src->csv[c] = sl_series_open(m->path, m->column[c].name, diag);
        if (!src->csv[c] && diag && strncmp(diag->message, "--column", 8) == 0) { /* the reader speaks of rainflow's option */
            char text[SL_DIAG_TEXT];
            snprintf(text, sizeof text, "%s", diag->message + 8);
            snprintf(diag->message, sizeof diag->message, "measured column (%s)%.900s", m->column[c].quantity, text);
        }
        if (!src->csv[c])
            return diag ? (int)diag->status : SL_EINVAL;
        if (!units)
            continue;
        /* the unit of a header field NAME_UNIT (as the loads CSV writes them: t_s, M_Nm) */
        const char *found = sl_series_column(src->csv[c]);
        size_t n = strlen(m->column[c].name);
        const char *file_unit = strlen(found) > n + 1 && found[n] == '_' ? found + n + 1 : NULL;
        int st = sl_measured_unit(&src->mw->column[c], file_unit, 1, m->path, 1, diag);
        if (st != SL_OK)
            return st;
    }
    return SL_OK;
}

static int csv_read(source_t *src, sl_diag_t *diag)
{
    const sl_measured_t *m = src->m;
    size_t n0 = 0, cap = src->end - src->h5_pos < SL_MEASURED_CHUNK ? src->end - src->h5_pos : SL_MEASURED_CHUNK;
    for (size_t c = 0; c < m->n_columns && cap > 0; c++) {
        size_t n;
        int st = sl_series_read(src->csv[c], src->buf + c * SL_MEASURED_CHUNK, cap, &n, diag);
        if (st != SL_OK)
            return st;
        if (c > 0 && n != n0) /* every reader sees the same rows: a file that changed while read */
            return sl_diag_set(diag, SL_EIO, m->path, sl_series_line(src->csv[c]),
                               "the columns have different lengths (the file changed while it was read?)");
        n0 = n;
    }
    src->n = n0;
    src->h5_pos += n0;
    return SL_OK;
}

/* the scan keeps where every index_every-th row starts (index[i]: row (i + 1) index_every),
 * halving the places kept when they are all taken */
static void csv_index(source_t *src)
{
    sl_measured_t *mw = src->mw;
    long long offset;
    long lines;
    if (!mw || src->n == 0 || src->h5_pos % mw->index_every != 0 || sl_series_tell(src->csv[0], &offset, &lines) != SL_OK)
        return;
    if (mw->n_index == SL_MEASURED_INDEX) {
        for (size_t i = 0; 2 * i + 1 < SL_MEASURED_INDEX; i++)
            mw->index[i] = mw->index[2 * i + 1];
        mw->n_index = SL_MEASURED_INDEX / 2;
        mw->index_every *= 2;
        if (src->h5_pos % mw->index_every != 0)
            return;
    }
    mw->index[mw->n_index].offset = offset;
    mw->index[mw->n_index++].lines = lines;
}

/* a run from row first: every column's reader to the indexed row at or before it, then the
 * rows between read and dropped */
static int csv_start(source_t *src, size_t first, sl_diag_t *diag)
{
    const sl_measured_t *m = src->m;
    size_t i = m->index_every ? first / m->index_every : 0;
    if (i > m->n_index)
        i = m->n_index;
    for (size_t c = 0; i > 0 && c < m->n_columns; c++) {
        int st = sl_series_seek(src->csv[c], m->index[i - 1].offset, m->index[i - 1].lines, diag);
        if (st != SL_OK)
            return st;
    }
    src->h5_pos = i * m->index_every;
    size_t end = src->end;
    src->end = first;
    int st = SL_OK;
    while (st == SL_OK && src->h5_pos < first && (st = csv_read(src, diag)) == SL_OK && src->n > 0)
        ;
    src->end = end;
    src->n = 0;
    if (st == SL_OK && src->h5_pos != first)
        st = sl_diag_set(diag, SL_EIO, m->path, 0, "the file has fewer than the %zu samples it had when the case was "
                         "read: it changed since", first);
    return st;
}

/* the line of data row `row` (0-based) of the file, by reading it again (errors only) */
static long csv_line(const source_t *src, size_t row)
{
    sl_diag_t d;
    sl_series_t *s = sl_series_open(src->m->path, src->m->column[0].name, &d);
    double *buf = malloc(4096 * sizeof *buf);
    long line = 0;
    size_t left = row + 1, n;
    while (s && buf && left > 0 && sl_series_read(s, buf, left < 4096 ? left : 4096, &n, &d) == SL_OK && n > 0)
        left -= n;
    if (s && left == 0)
        line = sl_series_line(s);
    free(buf);
    sl_series_close(s);
    return line;
}

static void source_close(source_t *src)
{
    for (size_t c = 0; c < SL_MEASURED_MAX_COLUMNS; c++)
        sl_series_close(src->csv[c]);
    sl_measured_hdf5_close(src); /* HDF5: buf is shared memory, unmapped and set to NULL here */
    free(src->buf);
}

/* a source of the rows first to end - 1 ((size_t)-1: to the file's end) */
static int source_open(source_t *src, sl_measured_t *mw, const sl_measured_t *m, size_t first, size_t end,
                       sl_diag_t *diag)
{
    memset(src, 0, sizeof *src);
    src->m = m;
    src->mw = mw;
    src->end = end;
    if (mw) {
        mw->index_every = SL_MEASURED_CHUNK;
        mw->n_index = 0;
    }
    if (m->format == SL_MEASURED_HDF5) { /* its blocks come in memory shared with the reading process */
        int st = sl_measured_hdf5_open(src, mw != NULL, diag);
        src->h5_pos = first;
        return st;
    }
    src->buf = malloc(m->n_columns * SL_MEASURED_CHUNK * sizeof *src->buf);
    if (!src->buf)
        return sl_diag_set(diag, SL_ENOMEM, m->path, 0, "out of memory for the measured history");
    int st = csv_open(src, mw != NULL, diag);
    return st == SL_OK && first > 0 ? csv_start(src, first, diag) : st;
}

static int source_read(source_t *src, sl_diag_t *diag)
{
    if (src->m->format == SL_MEASURED_HDF5)
        return sl_measured_hdf5_read(src, diag);
    int st = csv_read(src, diag);
    if (st == SL_OK)
        csv_index(src);
    return st;
}

/* "FILE:LINE:" of a CSV row, or the HDF5 dataset and sample, for a bad value of column c */
static int row_error(const source_t *src, size_t row, size_t c, sl_diag_t *diag, const char *what)
{
    const sl_measured_t *m = src->m;
    if (m->format == SL_MEASURED_HDF5)
        return sl_diag_set(diag, SL_EINVAL, m->path, 0, "dataset '%s' sample %zu: %s", m->column[c].name, row, what);
    return sl_diag_set(diag, SL_EINVAL, m->path, csv_line(src, row), "column '%s': %s", m->column[c].name, what);
}

/* ---- the streaming core ------------------------------------------------------------------ */

/* Rows go through in blocks (a read of the source): the block is made SI and checked in one
 * pass per column (finite values, increasing time, the step), the derivatives of q1 of all
 * its interior samples in one pass, then one sample at a time to the sink.  A block that
 * fails a check goes again row by row (push_row), so that the first bad row is named as it
 * comes in the file and the samples before it reach the sink as they did. */

#define WIN 3                              /* rows before the block kept: the derivatives' neighbours */
/* a block goes through the core SL_MEASURED_SUB rows at a time: each part's SI values, their
 * derivatives and the samples made of them stay in the cache (L1, L2) between the passes, and
 * the window that holds them is the same memory for every part (a window of a whole block,
 * 2.6 MB for 5 columns, was written to the outer cache and read back from it) */
#define SL_MEASURED_SUB 1024
/* doubles of one column in core_t.si: WIN rows and a part, and a pad that puts the columns 9
 * cache lines apart modulo 4 KiB (a multiple of it would put the same row of every column in
 * one set of the L1 cache and make emit's reads of a row evict each other): 1096 doubles are
 * 8768 bytes, 576 = 9 x 64 beyond 2 x 4096 */
#define SI_STRIDE (SL_MEASURED_SUB + 72)

/* where emit finds a sample's values: offsets in its row (c * SI_STRIDE), -1 when not mapped;
 * push_rows holds a copy in locals (registers), which the sink's calls leave alone */
typedef struct {
    long t, qd1, fa, fr, m, angle;
    int by_lambda;
    sl_ringload_sink_t sink;
    void *ctx;
} plan_t;

typedef struct {
    const sl_measured_t *m;
    plan_t plan;
    sl_ringload_sink_t sink;
    void *ctx;
    size_t n_joints;
    size_t first;                     /* the first row pushed */
    size_t pushed;                    /* rows pushed: the next row is first + pushed */
    size_t e0, e1;                    /* the samples handed to the sink */
    size_t base;                      /* the row at offset WIN of si (rows base - WIN.. are kept) */
    double *si;                       /* rows in SI, column c at si + c * SI_STRIDE: the WIN rows
                                       * before a part of a block, then the part */
    double *d1, *d2;                  /* the derivatives of q1 of a block's samples */
    double scale[SL_MEASURED_MAX_COLUMNS];
    long col_t, col_q1, col_qd1, col_angle, col_fa, col_fr, col_m, col_lambda[5];
    size_t n_q, n_jf;                 /* the measured joint angles and joint forces */
    size_t q_col[SL_MEASURED_MAX_COLUMNS], q_index[SL_MEASURED_MAX_COLUMNS];
    size_t jf_col[SL_MEASURED_MAX_COLUMNS], jf_index[SL_MEASURED_MAX_COLUMNS];
    int by_lambda;                    /* the ring load is given as lambda1..5 */
    double *q, *qd, *qdd, *jf;        /* n_joints each */
    sl_ringload_sample_t x;           /* the sample handed on (every field set before each sink call) */
} core_t;

/* column c of row r (r >= base - WIN) */
static double value(const core_t *k, size_t r, long c)
{
    return k->si[(size_t)c * SI_STRIDE + WIN + r - k->base];
}

/* d/dt and d2/dt2 at node j of the quadratic through three samples (Lagrange's
 * interpolation polynomial differentiated: exact for q = a + b t + c t^2, any steps) */
static void quadratic_derivatives(const double t[3], const double q[3], int j, double *d1, double *d2)
{
    double x = t[j], s1 = 0.0, s2 = 0.0;
    for (int i = 0; i < 3; i++) {
        int a = (i + 1) % 3, b = (i + 2) % 3;
        double den = (t[i] - t[a]) * (t[i] - t[b]);
        s1 += q[i] * ((x - t[a]) + (x - t[b])) / den; /* L_i'(x) */
        s2 += q[i] * 2.0 / den;                        /* L_i'' */
    }
    *d1 = s1;
    *d2 = s2;
}

/* quadratic_derivatives at the middle node (j = 1) of t[r..r+2], q[r..r+2] for r < n, the same
 * operations in the same order (the same bits), as one loop the compiler vectorises */
__attribute__((target_clones("avx2", "default")))
static void middle_derivatives(const double *t, const double *q, size_t n, double *d1, double *d2)
{
    for (size_t r = 0; r < n; r++) {
        double t0 = t[r], t1 = t[r + 1], t2 = t[r + 2], x = t1, s1 = 0.0, s2 = 0.0;
        double den0 = (t0 - t1) * (t0 - t2), den1 = (t1 - t2) * (t1 - t0), den2 = (t2 - t0) * (t2 - t1);
        s1 += q[r] * ((x - t1) + (x - t2)) / den0;     /* L_0'(x) */
        s2 += q[r] * 2.0 / den0;                       /* L_0'' */
        s1 += q[r + 1] * ((x - t2) + (x - t0)) / den1; /* L_1'(x) */
        s2 += q[r + 1] * 2.0 / den1;
        s1 += q[r + 2] * ((x - t0) + (x - t1)) / den2; /* L_2'(x) */
        s2 += q[r + 2] * 2.0 / den2;
        d1[r] = s1;
        d2[r] = s2;
    }
}

/* out = raw * scale for n values; 1 when every one is finite */
__attribute__((target_clones("avx2", "default")))
static int scale_finite(const double *raw, double scale, size_t n, double *out)
{
    int bad = 0;
    for (size_t r = 0; r < n; r++) {
        double v = raw[r] * scale;
        out[r] = v;
        bad |= !(fabs(v) <= DBL_MAX);
    }
    return !bad;
}

/* scale_finite of n floats (the file's float32: each made a double exactly, then scaled) */
__attribute__((target_clones("avx2", "default")))
static int scale_finite_f32(const float *raw, double scale, size_t n, double *out)
{
    int bad = 0;
    for (size_t r = 0; r < n; r++) {
        double v = (double)raw[r] * scale;
        out[r] = v;
        bad |= !(fabs(v) <= DBL_MAX);
    }
    return !bad;
}

int sl_measured_scale(const double *raw, int f32, double scale, size_t n, double *out)
{
    return f32 ? scale_finite_f32((const float *)raw, scale, n, out) : scale_finite(raw, scale, n, out);
}

void sl_measured_middle_derivatives(const double *t, const double *q, size_t n, double *d1, double *d2)
{
    middle_derivatives(t, q, n, d1, d2);
}

/* 1 when t[r + 1] > t[r] for r < n and, step > 0, |t[r + 1] - t[r] - step| <= tolerance */
__attribute__((target_clones("avx2", "default")))
static int times_increase(const double *t, size_t n, double step, double tolerance)
{
    int bad = 0;
    for (size_t r = 0; r < n; r++)
        bad |= !(t[r + 1] > t[r]);
    if (step > 0.0)
        for (size_t r = 0; r < n; r++)
            bad |= fabs((t[r + 1] - t[r]) - step) > tolerance;
    return !bad;
}

/* the derivatives of q1 at sample idx (its neighbours, or the first or last three rows; n rows
 * in all, (size_t)-1 while they come) */
static void derivatives_at(const core_t *k, size_t idx, size_t n, double *d1, double *d2)
{
    size_t r0 = idx == 0 ? 0 : idx + 1 == n ? idx - 2 : idx - 1;
    double t3[3], q3[3];
    for (int i = 0; i < 3; i++) {
        t3[i] = value(k, r0 + (size_t)i, k->col_t);
        q3[i] = value(k, r0 + (size_t)i, k->col_q1);
    }
    quadratic_derivatives(t3, q3, (int)(idx - r0), d1, d2);
}

/* a row's Fa, Fr, M (and the lambdas they stand for) where the file gives loads, not lambdas */
static inline __attribute__((always_inline)) void loads_of_row(const plan_t *p, const double *r, sl_ringload_sample_t *x)
{
    double fa = p->fa >= 0 ? r[p->fa] : 0.0, fr = p->fr >= 0 ? r[p->fr] : 0.0;
    double mm = p->m >= 0 ? r[p->m] : 0.0;
    x->lambda[0] = fr;               /* Fr along x: its direction is not measured */
    x->lambda[1] = 0.0;
    x->lambda[2] = -fa;              /* Fa = -lambda3 (ringload.h) */
    if (p->angle >= 0) {
        double psi = r[p->angle];
        x->lambda[3] = -mm * sin(psi); /* analysis/loadcase.c: M at angle psi from Fr's direction */
        x->lambda[4] = mm * cos(psi);
        sl_ringload_bearing_loads(x->lambda, &x->fa, &x->fr, &x->m);
    } else {
        x->lambda[3] = -mm * 0.0;    /* psi = 0: -M sin 0, the zero's sign as the angle's formula gives it */
        x->lambda[4] = mm;           /* M cos 0 */
        x->fa = -x->lambda[2];        /* sl_ringload_bearing_loads: Fa = -l3, */
        x->fr = fabs(fr);            /* hypot(l1, 0) = |l1| (C11 F.10.4.3), */
        x->m = fabs(mm);             /* hypot(+-0, l5) = |l5| */
    }
}

/* the kernel's sample idx (its row in the window) with the derivatives of q1 d1, d2 */
static inline __attribute__((always_inline)) int emit_at(core_t *k, const plan_t *p, size_t idx, double d1, double d2,
                                                         sl_diag_t *diag)
{
    const double *r = k->si + WIN + idx - k->base; /* column c at r[c * SI_STRIDE] */
    /* not measured: never a zero (the arrays hold NaN from core_begin; only these change) */
    for (size_t i = 0; i < k->n_q; i++)
        k->q[k->q_index[i]] = r[k->q_col[i] * SI_STRIDE];
    for (size_t i = 0; i < k->n_jf; i++)
        k->jf[k->jf_index[i]] = r[k->jf_col[i] * SI_STRIDE];
    k->qd[0] = p->qd1 >= 0 ? r[p->qd1] : d1;
    k->qdd[0] = d2;
    sl_ringload_sample_t *x = &k->x; /* its pointers, phase and digging force set by core_begin */
    x->index = idx;
    x->info.t = r[p->t];
    if (p->by_lambda) {
        for (int i = 0; i < 5; i++)
            x->lambda[i] = k->col_lambda[i] >= 0 ? r[k->col_lambda[i] * SI_STRIDE] : 0.0;
        sl_ringload_bearing_loads(x->lambda, &x->fa, &x->fr, &x->m); /* Fa = -l3, Fr = hypot(l1, l2), M = hypot(l4, l5) */
    } else {
        loads_of_row(p, r, x);
    }
    int st = p->sink ? p->sink(p->ctx, x) : SL_OK;
    if (st != SL_OK && diag && diag->message[0] == '\0') /* a sink that says nothing */
        sl_diag_set(diag, st, k->m->path, 0, "t = %.6g s: the sample could not be taken (%s)", x->info.t, sl_strerror(st));
    return st;
}

static int emit(core_t *k, size_t idx, double d1, double d2, sl_diag_t *diag)
{
    return emit_at(k, &k->plan, idx, d1, d2, diag);
}

/* the samples of the window's rows w0 to wb - 1 (row base + w, at offset WIN + w, completes
 * sample base + w - 2, its derivatives of q1 at d1s[w - w0], d2s[w - w0]) to the sink, field for field as emit_at makes them, with
 * what does not change from sample to sample in locals (registers: the stores into the sample
 * and the sink's calls leave them alone) */
static int emit_rows(core_t *k, size_t w0, size_t wb, const double *d1s, const double *d2s, sl_diag_t *diag)
{
    const plan_t p = k->plan;
    sl_ringload_sample_t *x = &k->x;
    double *q = k->q, *qd = k->qd, *qdd = k->qdd, *jf = k->jf;
    const double *row0 = k->si + WIN - 2; /* sample base + w - 2 at row0 + w */
    const size_t base = k->base, e0 = k->e0, e1 = k->e1, n_q = k->n_q, n_jf = k->n_jf;
    size_t q_at[SL_MEASURED_MAX_COLUMNS], q_to[SL_MEASURED_MAX_COLUMNS];
    size_t jf_at[SL_MEASURED_MAX_COLUMNS], jf_to[SL_MEASURED_MAX_COLUMNS];
    long lambda_at[5];
    for (size_t i = 0; i < n_q; i++)
        q_at[i] = k->q_col[i] * SI_STRIDE, q_to[i] = k->q_index[i];
    for (size_t i = 0; i < n_jf; i++)
        jf_at[i] = k->jf_col[i] * SI_STRIDE, jf_to[i] = k->jf_index[i];
    for (int i = 0; i < 5; i++)
        lambda_at[i] = k->col_lambda[i] >= 0 ? k->col_lambda[i] * SI_STRIDE : -1;
    for (size_t w = w0; w < wb; w++) {
        size_t idx = base + w - 2;
        if (idx < e0 || idx >= e1)
            continue;
        double d1 = d1s[w - w0], d2 = d2s[w - w0];
        if (idx == 0) /* the first sample: the first three rows */
            derivatives_at(k, 0, (size_t)-1, &d1, &d2);
        const double *r = row0 + w; /* column c at r[c * SI_STRIDE] */
        for (size_t i = 0; i < n_q; i++) /* not measured: NaN from core_begin, never changed */
            q[q_to[i]] = r[q_at[i]];
        for (size_t i = 0; i < n_jf; i++)
            jf[jf_to[i]] = r[jf_at[i]];
        qd[0] = p.qd1 >= 0 ? r[p.qd1] : d1;
        qdd[0] = d2;
        x->index = idx;
        x->info.t = r[p.t];
        if (p.by_lambda) {
            for (int i = 0; i < 5; i++)
                x->lambda[i] = lambda_at[i] >= 0 ? r[lambda_at[i]] : 0.0;
            sl_ringload_bearing_loads(x->lambda, &x->fa, &x->fr, &x->m); /* Fa = -l3, Fr = hypot(l1, l2), M = hypot(l4, l5) */
        } else {
            loads_of_row(&p, r, x);
        }
        int st = p.sink ? p.sink(p.ctx, x) : SL_OK;
        if (st != SL_OK) {
            if (diag && diag->message[0] == '\0') /* a sink that says nothing */
                sl_diag_set(diag, st, k->m->path, 0, "t = %.6g s: the sample could not be taken (%s)", x->info.t,
                            sl_strerror(st));
            return st;
        }
    }
    return SL_OK;
}

/* check row r of the block (raw: the file's values, column c at raw[c * SL_MEASURED_CHUNK];
 * its SI values are in the window already, the part that starts at row ra of the block at its
 * offset WIN) as it comes, and emit the sample it completes */
static int push_row(core_t *k, const source_t *src, const double *raw, size_t ra, size_t r, sl_diag_t *diag)
{
    const sl_measured_t *m = k->m;
    size_t idx = k->base + (r - ra);
    char what[256];
    for (size_t c = 0; c < m->n_columns; c++) {
        double v = sl_measured_raw(src, raw, c, r), w = value(k, idx, (long)c);
        if (!isfinite(w)) { /* the CSV reader refuses NaN and inf already; HDF5 can hold them */
            snprintf(what, sizeof what, isfinite(v) ? "%g overflows a double in SI units" : "%g is not a finite number", v);
            return row_error(src, idx, c, diag, what);
        }
    }
    if (k->pushed > 0) {
        double t0 = value(k, idx - 1, k->col_t), t1 = value(k, idx, k->col_t), dt = t1 - t0;
        if (!(t1 > t0)) {
            snprintf(what, sizeof what, "time %.9g s does not increase (the previous row: %.9g s): a measured history "
                     "must be in strictly increasing time", t1, t0);
            return row_error(src, idx, (size_t)k->col_t, diag, what);
        }
        if (m->step > 0.0 && fabs(dt - m->step) > m->step_tolerance) {
            snprintf(what, sizeof what, "time step %.9g s where the case says step %.9g s (a gap or a dropped sample? "
                     "measured@step-tolerance sets the tolerance)", dt, m->step);
            return row_error(src, idx, (size_t)k->col_t, diag, what);
        }
    }
    k->pushed++;
    /* sample idx-2 has its neighbours now (and sample 0 the first three rows) */
    if (k->pushed >= 3 && idx - 2 >= k->e0 && idx - 2 < k->e1) {
        double d1, d2;
        derivatives_at(k, idx - 2, (size_t)-1, &d1, &d2);
        return emit(k, idx - 2, d1, d2, diag);
    }
    return SL_OK;
}

/* rows ra to rb - 1 of the block (raw, as push_row; at most SL_MEASURED_SUB) through the core:
 * their SI values at offset WIN of the window (row base + w at offset WIN + w) */
static int push_rows(core_t *k, const source_t *src, const double *raw, size_t ra, size_t rb, sl_diag_t *diag)
{
    const sl_measured_t *m = k->m;
    size_t n = rb - ra;
    int clean = 1, st = SL_OK;
    for (size_t c = 0; c < m->n_columns; c++)
        clean &= src->f32[c] ? scale_finite_f32((const float *)(raw + c * SL_MEASURED_CHUNK) + ra, k->scale[c], n,
                                                k->si + c * SI_STRIDE + WIN)
                             : scale_finite(raw + c * SL_MEASURED_CHUNK + ra, k->scale[c], n, k->si + c * SI_STRIDE + WIN);
    const double *t = k->si + (size_t)k->col_t * SI_STRIDE;
    if (clean) /* each row's time against the row before (the first row of all: none) */
        clean = k->pushed > 0 ? times_increase(t + WIN - 1, n, m->step, m->step_tolerance)
                              : times_increase(t + WIN, n - 1, m->step, m->step_tolerance);
    if (!clean) {
        for (size_t r = ra; r < rb && st == SL_OK; r++)
            st = push_row(k, src, raw, ra, r, diag);
        return st;
    }
    /* row base + w completes sample base + w - 2 (block row ra + w - 2), once three rows are in;
     * its rows are at w..w+2.  The reading process gave the derivatives of block rows 1 to n - 2
     * (src->d1): those from w1 on are its; before, the block's first rows, this core's */
    size_t w0 = k->first + 2 > k->base ? k->first + 2 - k->base : 0, w1 = n;
    if (src->d1)
        w1 = ra >= 3 ? 0 : 3 - ra < n ? 3 - ra : n;
    if (w1 < w0)
        w1 = w0;
    if (w0 < w1) {
        middle_derivatives(t + w0, k->si + (size_t)k->col_q1 * SI_STRIDE + w0, w1 - w0, k->d1, k->d2);
        st = emit_rows(k, w0, w1, k->d1, k->d2, diag);
    }
    if (st == SL_OK && w1 < n)
        st = emit_rows(k, w1, n, src->d1 + ra + w1 - 2, src->d2 + ra + w1 - 2, diag);
    k->pushed += n;
    return st;
}

/* the block of n rows read through the core, SL_MEASURED_SUB rows at a time, each part's last
 * WIN rows kept at the window's start for the next */
static int push_block(core_t *k, const source_t *src, const double *raw, size_t n, sl_diag_t *diag)
{
    int st = SL_OK;
    for (size_t ra = 0; ra < n && st == SL_OK; ra += SL_MEASURED_SUB) {
        size_t rb = ra + SL_MEASURED_SUB < n ? ra + SL_MEASURED_SUB : n;
        if ((st = push_rows(k, src, raw, ra, rb, diag)) != SL_OK)
            break;
        for (size_t c = 0; c < k->m->n_columns; c++)
            memmove(k->si + c * SI_STRIDE, k->si + c * SI_STRIDE + (rb - ra), WIN * sizeof *k->si);
        k->base += rb - ra;
    }
    return st;
}

static int core_begin(core_t *k, const sl_measured_t *m, sl_ringload_sink_t sink, void *ctx, sl_diag_t *diag)
{
    memset(k, 0, sizeof *k);
    k->m = m;
    k->sink = sink;
    k->ctx = ctx;
    k->n_joints = m->n_joints ? m->n_joints : 1;
    k->col_t = k->col_q1 = k->col_qd1 = k->col_angle = k->col_fa = k->col_fr = k->col_m = -1;
    for (int i = 0; i < 5; i++)
        k->col_lambda[i] = -1;
    for (size_t c = 0; c < m->n_columns; c++) {
        const sl_measured_column_t *col = &m->column[c];
        k->scale[c] = col->scale;
        switch (col->kind) {
        case SL_MQ_T: k->col_t = (long)c; break;
        case SL_MQ_FA: k->col_fa = (long)c; break;
        case SL_MQ_FR: k->col_fr = (long)c; break;
        case SL_MQ_M: k->col_m = (long)c; break;
        case SL_MQ_M_ANGLE: k->col_angle = (long)c; break;
        case SL_MQ_QD1: k->col_qd1 = (long)c; break;
        case SL_MQ_LAMBDA:
            k->by_lambda = 1;
            k->col_lambda[col->index] = (long)c;
            break;
        case SL_MQ_Q:
            if (col->index == 0)
                k->col_q1 = (long)c;
            if (col->index < k->n_joints) {
                k->q_col[k->n_q] = c;
                k->q_index[k->n_q++] = col->index;
            }
            break;
        case SL_MQ_JOINT_FORCE:
            if (col->index < k->n_joints) {
                k->jf_col[k->n_jf] = c;
                k->jf_index[k->n_jf++] = col->index;
            }
            break;
        }
    }
    long *place[] = {&k->plan.t, &k->plan.qd1, &k->plan.fa, &k->plan.fr, &k->plan.m, &k->plan.angle};
    const long col[] = {k->col_t, k->col_qd1, k->col_fa, k->col_fr, k->col_m, k->col_angle};
    for (size_t i = 0; i < sizeof col / sizeof col[0]; i++)
        *place[i] = col[i] >= 0 ? col[i] * SI_STRIDE : -1;
    k->plan.by_lambda = k->by_lambda;
    k->plan.sink = sink;
    k->plan.ctx = ctx;
    k->q = calloc(4 * k->n_joints, sizeof *k->q);
    k->si = calloc((m->n_columns + 2) * SI_STRIDE, sizeof *k->si); /* the columns, then d1 and d2 */
    if (!k->q || !k->si)
        return sl_diag_set(diag, SL_ENOMEM, m->path, 0, "out of memory for the measured history");
    k->d1 = k->si + m->n_columns * SI_STRIDE;
    k->d2 = k->d1 + SI_STRIDE;
    k->qd = k->q + k->n_joints;
    k->qdd = k->qd + k->n_joints;
    k->jf = k->qdd + k->n_joints;
    for (size_t j = 0; j < 4 * k->n_joints; j++)
        k->q[j] = NAN; /* not measured: never a zero */
    k->x.info.phase = 0;
    k->x.info.fw = NAN;
    k->x.q = k->q;
    k->x.qd = k->qd;
    k->x.qdd = k->qdd;
    k->x.joint_force = k->jf;
    if (k->col_t < 0 || k->col_q1 < 0)
        return sl_diag_set(diag, SL_EINTERNAL, m->path, 0, "internal error: the measured columns were not checked");
    return SL_OK;
}

/* the last samples, once the rows are all in; n: the file's samples ((size_t)-1: the rows
 * pushed, a scan) */
static int core_end(core_t *k, const sl_measured_t *m, size_t n, sl_diag_t *diag)
{
    if (n == (size_t)-1)
        n = k->first + k->pushed;
    if (n < 3)
        return sl_diag_set(diag, SL_EINVAL, m->path, 0, "%zu sample%s: a measured history needs at least 3 (the slew "
                           "rate and acceleration come from q1 by differences)", n, n == 1 ? "" : "s");
    size_t end = k->first + k->pushed, from = end >= 2 ? end - 2 : 0;
    int st = SL_OK;
    for (size_t idx = from > k->e0 ? from : k->e0; idx < end && idx < k->e1 && st == SL_OK; idx++) {
        double d1, d2;
        derivatives_at(k, idx, n, &d1, &d2);
        st = emit(k, idx, d1, d2, diag);
    }
    return st;
}

/* the rows first to end - 1 of the file through the core, the samples e0 to e1 - 1 to the sink;
 * n: the file's samples as the scan found them ((size_t)-1 in the scan itself, which reads to
 * the end); a file longer than n is refused */
static int stream(const sl_measured_t *m, sl_measured_t *mw, sl_ringload_sink_t sink, void *ctx, size_t first,
                  size_t end, size_t e0, size_t e1, size_t n, core_t *k, sl_diag_t *diag)
{
    source_t src;
    memset(k, 0, sizeof *k);
    int st = source_open(&src, mw, m, first, end == n ? (size_t)-1 : end, diag);
    src.derive = 1; /* HDF5: the reading process makes the derivatives of q1 too */
    if (st == SL_OK)
        st = core_begin(k, m, sink, ctx, diag);
    k->first = k->base = first;
    k->e0 = e0;
    k->e1 = e1;
    while (st == SL_OK && (st = source_read(&src, diag)) == SL_OK && src.n > 0) {
        if (first + k->pushed + src.n > n) {
            st = sl_diag_set(diag, SL_EIO, m->path, 0, "the file has more than the %zu samples it had when the case was "
                             "read: it changed since", n);
            break;
        }
        st = push_block(k, &src, src.buf, src.n, diag);
    }
    if (st == SL_OK && n != (size_t)-1 && first + k->pushed != end)
        st = sl_diag_set(diag, SL_EIO, m->path, 0, "the file has %zu samples, %zu when the case was read: it changed "
                         "since", first + k->pushed, n);
    if (st == SL_OK)
        st = core_end(k, m, n, diag);
    source_close(&src);
    free(k->q);
    free(k->si);
    k->q = NULL;
    k->si = NULL;
    return st;
}

/* the first and last time of the scan and the slewing angle's range (kept by a sink, since
 * the window forgets them) */
typedef struct {
    double first, last, q1_min, q1_max;
} span_t;

static int span_sink(void *ctx, const sl_ringload_sample_t *x)
{
    span_t *s = ctx;
    if (x->index == 0) {
        s->first = x->info.t;
        s->q1_min = s->q1_max = x->q[0];
    }
    s->last = x->info.t;
    s->q1_min = fmin(s->q1_min, x->q[0]);
    s->q1_max = fmax(s->q1_max, x->q[0]);
    return SL_OK;
}

int sl_measured_scan(sl_measured_t *m, sl_diag_t *diag)
{
    core_t k;
    span_t span = {NAN, NAN, NAN, NAN};
    int st = stream(m, m, span_sink, &span, 0, (size_t)-1, 0, (size_t)-1, (size_t)-1, &k, diag);
    if (st != SL_OK)
        return st;
    m->n_samples = k.pushed;
    m->t_first = span.first;
    m->t_last = span.last;
    m->q1_min = span.q1_min;
    m->q1_max = span.q1_max;
    return sl_sha256_file(m->path, m->sha256, diag);
}

/* a row of the light count: the index keeps where every index_every-th row starts (csv_index's
 * places: index[i] is row (i + 1) index_every, halved when they are all taken) */
static void light_index(sl_measured_t *m, size_t row, long long offset, long lines)
{
    if (row == 0 || row % m->index_every != 0)
        return;
    if (m->n_index == SL_MEASURED_INDEX) {
        for (size_t i = 0; 2 * i + 1 < SL_MEASURED_INDEX; i++)
            m->index[i] = m->index[2 * i + 1];
        m->n_index = SL_MEASURED_INDEX / 2;
        m->index_every *= 2;
        if (row % m->index_every != 0)
            return;
    }
    m->index[m->n_index].offset = offset;
    m->index[m->n_index++].lines = lines;
}

/* The data rows of a CSV history counted by its line ends alone, as series.c splits and skips
 * lines (a line is a row unless blank, spaces and tabs before its end or its CR LF, or a comment,
 * '#' after them; the first row is the header: csv_open found the columns' names in it), and
 * the index of where rows start; no row is parsed or checked (the piece checks its own, `merge`
 * the whole file).  A BOM is skipped. */
static int csv_count_light(sl_measured_t *m, size_t *n_rows, sl_diag_t *diag)
{
    int fd = open(m->path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return sl_diag_set(diag, SL_EIO, m->path, 0, "cannot open: %s", strerror(errno));
    enum { START, LEAD, CR, REST } at = START; /* where in a line: its start, its leading blanks, a CR after them */
    size_t cap = 1 << 20, rows = 0;
    long long off = 0, line_start = 0;
    long lines = 0;
    int first = 1, header = 0, st = SL_OK;
    unsigned char *buf = malloc(cap);
    m->index_every = SL_MEASURED_CHUNK;
    m->n_index = 0;
    if (!buf)
        st = sl_diag_set(diag, SL_ENOMEM, m->path, 0, "out of memory for the measured history");
    for (;;) {
        ssize_t got = st == SL_OK ? read(fd, buf, cap) : 0;
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            st = sl_diag_set(diag, SL_EIO, m->path, 0, "read error: %s", strerror(errno));
        if (got <= 0)
            break;
        size_t i = 0;
        if (first && got >= 3 && buf[0] == 0xEF && buf[1] == 0xBB && buf[2] == 0xBF) /* check_encoding's */
            i = 3, line_start = 3;
        first = 0;
        for (; i < (size_t)got; i++) {
            unsigned char c = buf[i];
            if (c == '\n') {
                lines++;
                line_start = off + (long long)i + 1;
                at = START;
                continue;
            }
            if (at == REST) { /* the rest of a line counted: on to its end */
                const unsigned char *nl = memchr(buf + i, '\n', (size_t)got - i);
                if (!nl)
                    break;
                i = (size_t)(nl - buf) - 1;
                continue;
            }
            if ((c == ' ' || c == '\t') && at != CR) {
                at = LEAD;
                continue;
            }
            if (c == '\r' && at != CR) {
                at = CR; /* blank when the line ends next */
                continue;
            }
            if (at == CR || c != '#') { /* a row begins (a CR not at the line's end is text) */
                if (header)
                    light_index(m, rows, line_start, lines), rows++;
                header = 1;
            }
            at = REST;
        }
        off += got;
    }
    free(buf);
    close(fd);
    *n_rows = rows;
    return st;
}

/* a light open's end: its first and last times strictly increasing, the history's span set (its
 * whole-file digest and q1 range unknown: merge checks the file) */
static int light_opened(sl_measured_t *m, size_t n, const double t[2], const char *name, const char *what,
                        sl_diag_t *diag)
{
    if (!(isfinite(t[0]) && isfinite(t[1]) && t[1] > t[0]))
        return sl_diag_set(diag, SL_EINVAL, m->path, 0, "%s '%s': the first time %.9g s and the last %.9g s: a "
                           "measured history must be in strictly increasing time", what, name, t[0], t[1]);
    m->n_samples = n;
    m->t_first = t[0];
    m->t_last = t[1];
    m->q1_min = m->q1_max = NAN;
    memset(m->sha256, 0, sizeof m->sha256);
    m->light = 1;
    return SL_OK;
}

/* the light open of a CSV history: its columns and units as the scan finds them, its rows counted
 * by csv_count_light, its first and last time read from the first and last row */
static int csv_open_light(sl_measured_t *m, sl_diag_t *diag)
{
    source_t src;
    int st = source_open(&src, m, m, 0, (size_t)-1, diag); /* the header checked, the units set */
    size_t n = 0;
    if (st == SL_OK)
        st = csv_count_light(m, &n, diag);
    if (st == SL_OK && n < 3)
        st = sl_diag_set(diag, SL_EINVAL, m->path, 0, "%zu sample%s: a measured history needs at least 3 (the slew "
                         "rate and acceleration come from q1 by differences)", n, n == 1 ? "" : "s");
    long col_t = 0;
    for (size_t c = 0; c < m->n_columns; c++)
        if (m->column[c].kind == SL_MQ_T)
            col_t = (long)c;
    double t[2] = {NAN, NAN};
    for (int i = 0; i < 2 && st == SL_OK; i++) { /* the first row, then the last from the index's place before it */
        if (i == 1) {
            source_close(&src);
            st = source_open(&src, NULL, m, n - 1, n, diag);
        } else {
            src.end = 1;
        }
        if (st == SL_OK && (st = csv_read(&src, diag)) == SL_OK && src.n != 1)
            st = sl_diag_set(diag, SL_EIO, m->path, 0, "row %zu cannot be read (the file changed while it was read?)",
                             i == 0 ? (size_t)0 : n - 1);
        if (st == SL_OK)
            t[i] = src.buf[(size_t)col_t * SL_MEASURED_CHUNK] * m->column[col_t].scale;
    }
    source_close(&src);
    return st == SL_OK ? light_opened(m, n, t, m->column[col_t].name, "column", diag) : st;
}

int sl_measured_open_light(sl_measured_t *m, sl_diag_t *diag)
{
    if (m->format != SL_MEASURED_HDF5)
        return csv_open_light(m, diag);
    source_t src;
    int st = source_open(&src, m, m, 0, (size_t)-1, diag); /* the datasets checked, the units set */
    long col_t = -1;
    for (size_t c = 0; c < m->n_columns; c++)
        if (m->column[c].kind == SL_MQ_T)
            col_t = (long)c;
    size_t n = src.h5_n;
    if (st == SL_OK && n < 3)
        st = sl_diag_set(diag, SL_EINVAL, m->path, 0, "%zu sample%s: a measured history needs at least 3 (the slew "
                         "rate and acceleration come from q1 by differences)", n, n == 1 ? "" : "s");
    double t[2] = {NAN, NAN};
    for (int i = 0; i < 2 && st == SL_OK; i++) { /* the first and the last row */
        src.h5_pos = i == 0 ? 0 : n - 1;
        src.end = src.h5_pos + 1;
        if ((st = source_read(&src, diag)) == SL_OK && src.n != 1)
            st = sl_diag_set(diag, SL_EIO, m->path, 0, "dataset '%s': sample %zu cannot be read", m->column[col_t].name,
                             (size_t)src.h5_pos);
        if (st == SL_OK)
            t[i] = sl_measured_raw(&src, src.buf, (size_t)col_t, 0) * m->column[col_t].scale;
    }
    source_close(&src);
    return st == SL_OK ? light_opened(m, n, t, m->column[col_t].name, "dataset", diag) : st;
}

void sl_measured_piece_rows(const sl_measured_t *m, size_t k0, size_t k1, size_t *first, size_t *end)
{
    size_t n = m->n_samples;
    *first = *end = 0;
    if (k0 >= k1 || k1 > n)
        return;
    /* the rows of the derivatives: the neighbours, or the first or last three (emit) */
    *first = k0 == 0 ? 0 : k0 - 1;
    if (k0 + 1 == n && n >= 3)
        *first = n - 3;
    *end = k1 + 1 < n ? k1 + 1 : n;
    if (*end < 3 && n >= 3)
        *end = 3;
}

int sl_measured_run_range(const sl_measured_t *m, size_t k0, size_t k1, sl_ringload_sink_t sink, void *ctx,
                          sl_diag_t *diag)
{
    size_t n = m->n_samples;
    if (k0 > k1 || k1 > n)
        return sl_diag_set(diag, SL_EINVAL, m->path, 0, "samples %zu to %zu are not a piece of its %zu", k0, k1, n);
    if (k0 == k1)
        return SL_OK;
    size_t first, end;
    sl_measured_piece_rows(m, k0, k1, &first, &end);
    core_t k;
    return stream(m, NULL, sink, ctx, first, end, k0, k1, n, &k, diag);
}

/* v as 8 little-endian bytes at p */
static void put_le64(unsigned char *p, uint64_t v)
{
    for (int i = 0; i < 8; i++)
        p[i] = (unsigned char)(v >> (8 * i));
}

int sl_measured_rows_sha256(const sl_measured_t *m, size_t first, size_t end, unsigned char out[32], sl_diag_t *diag)
{
    if (first > end || end > m->n_samples)
        return sl_diag_set(diag, SL_EINVAL, m->path, 0, "rows %zu to %zu are not rows of its %zu", first, end,
                           m->n_samples);
    sl_sha256_t *h = sl_sha256_new();
    unsigned char *bytes = malloc(8 * SL_MEASURED_MAX_COLUMNS * 1024);
    if (!h || !bytes) {
        if (h)
            sl_sha256_finish(h, out);
        free(bytes);
        return sl_diag_set(diag, SL_ENOMEM, m->path, 0, "out of memory for the measured history");
    }
    unsigned char head[16];
    put_le64(head, m->n_samples);
    put_le64(head + 8, m->n_columns);
    sl_sha256_update(h, head, sizeof head);
    source_t src;
    int st = first < end ? source_open(&src, NULL, m, first, end, diag) : SL_OK;
    size_t got = first;
    while (first < end && st == SL_OK && (st = source_read(&src, diag)) == SL_OK && src.n > 0) {
        for (size_t r = 0; r < src.n; r += 1024) { /* row after row, 1024 rows a hash update */
            size_t rows = src.n - r < 1024 ? src.n - r : 1024, b = 0;
            for (size_t i = r; i < r + rows; i++)
                for (size_t c = 0; c < m->n_columns; c++, b += 8) {
                    uint64_t bits;
                    double v = sl_measured_raw(&src, src.buf, c, i);
                    memcpy(&bits, &v, sizeof bits);
                    put_le64(bytes + b, bits);
                }
            sl_sha256_update(h, bytes, b);
        }
        got += src.n;
    }
    if (first < end)
        source_close(&src);
    if (st == SL_OK && got != end)
        st = sl_diag_set(diag, SL_EIO, m->path, 0, "the file has fewer than the %zu samples it had when the case was "
                         "read: it changed since", end);
    sl_sha256_finish(h, out);
    free(bytes);
    return st;
}

int sl_measured_run(const sl_measured_t *m, sl_ringload_sink_t sink, void *ctx, sl_diag_t *diag)
{
    return sl_measured_run_range(m, 0, m->n_samples, sink, ctx, diag);
}
