/* SPDX-License-Identifier: Apache-2.0 */
/* measured.h — a measured load history as a working cycle: the samples of a cycle come from
 * a file (CSV or HDF5) instead of the kernel, and go to the same sink (sl_ringload_sink_t) so
 * that every consumer of a computed cycle (peaks, traces, static points, the spectrum of M,
 * the candidates' accumulators, the structural details, the loads CSV) works unchanged.
 *
 * Columns are mapped by name, each with its unit: the time t plus either the bearing loads
 * Fa, Fr, M (signed; optionally the moment's direction M-angle in the ring plane) or the ring
 * load lambda1..lambda5; the slewing angle q1; optionally the other joint angles q2..qN, the
 * slew rate qd1 and the joint forces Q1..QN.  The mapping to the kernel's sample:
 *   lambda from Fa, Fr, M, psi: lambda1 = Fr, lambda2 = 0 (Fr along the ring frame's x: its
 *     direction is not measured), lambda3 = -Fa, lambda4 = -M sin psi, lambda5 = M cos psi
 *     (the load case convention of analysis/loadcase.c; psi = 0 without M-angle); then
 *     sl_ringload_bearing_loads gives back Fa = -lambda3, Fr = hypot(l1, l2) = |Fr|,
 *     M = hypot(l4, l5) = |M| (a negative M is a moment turned by pi);
 *   fa, fr, m from lambda1..5 by sl_ringload_bearing_loads;
 *   qd1 (when not measured) by central differences of q1 in time, one-sided at the ends;
 *   qdd1 by the second difference of q1 (the three-point formula on unequal steps);
 *   not measured, never zero: FW, q2..qN, qd2..qdN, qdd2..qddN and the joint forces are NaN
 *   (the checks that need the slew torque Q1 say "not computed"); the cycle has one phase
 *   named "measured" (no payload, the lubricant's own temperature).
 * Time must increase strictly; with a step given, every time step must equal it within the
 * tolerance (a gap, a dropped sample, is refused).  Values must be finite.
 *
 * CSV: read with the reader of `slewlife rainflow` (series.h: UTF-8 with or without a
 * byte-order mark, a header row naming the columns, ','; a ';' or decimal-comma file is
 * refused with a hint, not guessed).  HDF5: one 1-D dataset per column (any floating-point
 * type; the same length), named by the column's name (a path such as /loads/M is allowed),
 * its unit in a string attribute "unit" of the dataset; read in chunks of
 * SL_MEASURED_CHUNK samples, so memory does not depend on the length.  Every libhdf5 call is
 * made in a child process (one a source, reaped when it closes) under a memory limit and a
 * timeout: a file that crashes, exhausts or hangs the library is SL_EINVAL, "a damaged HDF5
 * file: ...", never a crash of the caller.
 * Errors: "FILE:LINE: error:" for CSV (the line of the row), "FILE: error: dataset 'NAME'
 * sample K:" for HDF5.
 */
#ifndef SL_MEASURED_H
#define SL_MEASURED_H

#include <stddef.h>

#include "ringload.h"
#include "status.h"

#define SL_MEASURED_MAX_COLUMNS 32
#define SL_MEASURED_CHUNK 65536 /* samples per read */
#define SL_MEASURED_INDEX 4096  /* places of rows a CSV scan keeps, for a piece to start near its rows */

typedef enum { SL_MEASURED_CSV = 0, SL_MEASURED_HDF5 } sl_measured_format_t;

/* What a column holds (the quantity attribute of <column>). */
typedef enum {
    SL_MQ_T = 0, SL_MQ_FA, SL_MQ_FR, SL_MQ_M, SL_MQ_M_ANGLE, SL_MQ_LAMBDA, /* index 0..4 */
    SL_MQ_Q, SL_MQ_QD1, SL_MQ_JOINT_FORCE /* index: the joint, 0-based */
} sl_measured_kind_t;

/* Where a measured cycle's ring load lambda_(i+1) comes from, the loader's rule where the file
 * gives F_a, F_r and M instead of lambda1..5 (measured.c's loads_of_row): F_r's direction is not
 * measured, so lambda1 = F_r and lambda2 = 0 (F_r along O*xi*); without an M-angle column
 * lambda4 = 0 and lambda5 = M (M about O*eta*); lambda3 = -F_a always measured. */
typedef enum {
    SL_LAMBDA_GIVEN = 0, /* computed by the kernel, a lambda column, -F_a, or M at its measured angle */
    SL_LAMBDA_IS_FR,     /* = F_r as measured, along O*xi* */
    SL_LAMBDA_ZERO,      /* 0 taken, not measured */
    SL_LAMBDA_IS_M       /* = M as measured, about O*eta* */
} sl_lambda_source_t;

typedef struct {
    sl_measured_kind_t kind;
    size_t index;
    char quantity[16];          /* as written: "t", "Fa", "lambda3", "q2", "Q1" */
    char name[256];             /* the CSV header field or the HDF5 dataset */
    char unit[32];              /* as given, "" to take the file's (CSV: NAME_UNIT suffix; HDF5: "unit") */
    double scale;               /* to SI, set by sl_measured_open */
} sl_measured_column_t;

typedef struct {
    int present;
    char file[SL_PATH_MAX];     /* as written in the case */
    char path[SL_PATH_MAX];     /* the file from the working folder */
    sl_measured_format_t format;
    double step;                /* s, 0: not checked */
    double step_tolerance;      /* s */
    size_t n_joints;
    size_t n_columns;
    sl_measured_column_t column[SL_MEASURED_MAX_COLUMNS];
    sl_lambda_source_t lambda_source[5]; /* set by sl_measured_set_lambda_sources (the loader) */
    /* from sl_measured_scan */
    size_t n_samples;
    double t_first, t_last;     /* s */
    double q1_min, q1_max;      /* rad, the slewing angle's range over the file */
    unsigned char sha256[32];   /* of the file's bytes (not taken by sl_measured_open_light) */
    int light;                  /* 1: opened by sl_measured_open_light (no row checked, q1's range NaN) */
    /* CSV: where rows 0, index_every, 2 index_every, ... start (byte offset, lines before) */
    size_t index_every, n_index;
    struct { long long offset; long lines; } index[SL_MEASURED_INDEX];
} sl_measured_t;

/* The quantity of a column from its name ("t", "Fa", "Fr", "M", "M-angle", "lambda1".."5",
 * "q1".."qN", "qd1", "Q1".."QN" for N = n_joints): SL_OK, or SL_EINVAL with what is allowed. */
int sl_measured_column_kind(const char *quantity, size_t n_joints, sl_measured_column_t *col, sl_diag_t *diag);

/* Check the set of columns (t; Fa, Fr, M or lambda1..5, not both; q1; each once): SL_OK or
 * SL_EINVAL naming what is missing or twice (diag's file: the case, line 0). */
int sl_measured_check_columns(const sl_measured_t *m, const char *case_path, sl_diag_t *diag);

/* m->lambda_source from the columns (checked): every lambda given where the file has lambda
 * columns, else the rule of sl_lambda_source_t, M at its angle where M-angle is a column. */
void sl_measured_set_lambda_sources(sl_measured_t *m);

/* Read the whole file once: its units, every row's checks, the number of samples, the first
 * and last time and the SHA-256 of its bytes.  Errors name the file and the line (CSV) or the
 * dataset and sample (HDF5). */
int sl_measured_scan(sl_measured_t *m, sl_diag_t *diag);

/* The light open of an HDF5 history for a piece of it: the datasets opened and checked as the
 * scan does (layout, storage, lengths, units), the number of samples from their extent, the
 * first and last time from two one-sample reads; no other row read or checked (the piece
 * checks its own rows, `merge` the whole file), the file not hashed (the piece's state holds
 * sl_measured_rows_sha256 of its rows), q1_min and q1_max NaN.  SL_OK with m->light = 1.  A
 * CSV history likewise: its header and units as the scan checks them, its rows counted by their
 * line ends alone (a line is a row unless blank or a comment, as series.h skips them; no row
 * parsed), the index of where every index_every-th row starts kept as the scan keeps it, the
 * first and last time from the first and last row. */
int sl_measured_open_light(sl_measured_t *m, sl_diag_t *diag);

/* The rows sl_measured_run_range(m, k0, k1) reads: [*first, *end) (empty when k0 == k1). */
void sl_measured_piece_rows(const sl_measured_t *m, size_t k0, size_t k1, size_t *first, size_t *end);

/* The SHA-256 of the file's number of samples and columns and of the rows first to end - 1 as
 * read (the file's values, each column's double as its 8 IEEE 754 bytes, little-endian, row
 * after row): what a piece's state records of a light history, and what `merge` checks it
 * against (the file as it is then).  end <= n_samples. */
int sl_measured_rows_sha256(const sl_measured_t *m, size_t first, size_t end, unsigned char out[32], sl_diag_t *diag);

/* Hand every sample to sink in time order (index 0..n_samples-1), as sl_ringload_run does.
 * A file that changed since the scan (another count of samples) is refused. */
int sl_measured_run(const sl_measured_t *m, sl_ringload_sink_t sink, void *ctx, sl_diag_t *diag);

/* The samples k0 to k1 - 1 only (a piece of the history), as sl_measured_run hands them, bit
 * for bit: the rows k0 - 1 to k1 (the neighbours give the slew rate and acceleration) are read
 * and checked, no other: HDF5 by a hyperslab from the first, CSV from the indexed row before
 * it (the scan's index).  k0 <= k1 <= n_samples. */
int sl_measured_run_range(const sl_measured_t *m, size_t k0, size_t k1, sl_ringload_sink_t sink, void *ctx,
                          sl_diag_t *diag);

/* 1 when the signal named (signals.h: "FW", "q2", "Q1", ...) has a value in a measured
 * cycle: measured, or derived from what was measured (lambda, Fa, Fr, M, t, q1, qd1, qdd1). */
int sl_measured_has_signal(const sl_measured_t *m, const char *signal);

/* "csv" or "hdf5". */
const char *sl_measured_format_name(sl_measured_format_t f);

/* 1 when HDF5 support was built in. */
int sl_measured_hdf5_available(void);

#endif
