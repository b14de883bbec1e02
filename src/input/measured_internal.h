/* SPDX-License-Identifier: Apache-2.0 */
/* measured_internal.h — what measured.c and measured_hdf5.c share: the source of rows.  Not
 * part of the module's interface. */
#ifndef SL_MEASURED_INTERNAL_H
#define SL_MEASURED_INTERNAL_H

#include <stddef.h>

#include "measured.h"
#include "series.h"

typedef struct {
    const sl_measured_t *m;
    sl_measured_t *mw;          /* the scan: units are set here; NULL in a run */
    sl_series_t *csv[SL_MEASURED_MAX_COLUMNS];
    struct sl_h5_child *h5;     /* the process that reads an HDF5 file (measured_hdf5.c), NULL when none */
    size_t h5_n, h5_pos;        /* samples of every dataset, the next one to read */
    size_t end;                 /* the rows to read end here ((size_t)-1: at the file's end) */
    double *buf;                /* n_columns x SL_MEASURED_CHUNK, column c at c * SL_MEASURED_CHUNK (HDF5:
                                 * a block of the memory shared with the reading process, not allocated) */
    size_t n;                   /* rows in buf after a read, 0 at the end */
    unsigned char f32[SL_MEASURED_MAX_COLUMNS]; /* HDF5: column c of buf holds floats (the file's IEEE
                                 * float32, converted to double exactly where read: sl_measured_raw) */
    int derive;                 /* HDF5: ask the reading process for the derivatives of q1 (a run) */
    const double *d1, *d2;      /* HDF5, derive: the derivatives of q1 at rows 1 to n - 2 of buf (row r at
                                 * d1[r]: sl_measured_middle_derivatives of its neighbours), NULL when none */
} source_t;

/* the file's value of column c, row r of a block buf read from src (a double, or a float made one) */
static inline double sl_measured_raw(const source_t *src, const double *buf, size_t c, size_t r)
{
    return src->f32[c] ? (double)((const float *)(buf + c * SL_MEASURED_CHUNK))[r] : buf[c * SL_MEASURED_CHUNK + r];
}

/* out = raw * scale for n values of a block's column (floats when f32, each made a double
 * exactly first); 1 when every one is finite.  The core's conversion, which the HDF5 reading
 * process makes too for the derivatives it hands over: the same bits */
int sl_measured_scale(const double *raw, int f32, double scale, size_t n, double *out);

/* d/dt and d2/dt2 at the middle node of t[r..r+2], q[r..r+2] into d1[r], d2[r], r < n: the
 * core's derivatives of q1 (Lagrange's quadratic through three samples), bit for bit */
void sl_measured_middle_derivatives(const double *t, const double *q, size_t n, double *d1, double *d2);

/* the column's SI scale from its unit: the case's, else the file's (file_unit NULL or "");
 * suffix: the file's unit is a CSV header's NAME_UNIT suffix, ignored when the case gives a
 * unit and it is no unit of the quantity; where both are units they must agree */
int sl_measured_unit(sl_measured_column_t *c, const char *file_unit, int suffix, const char *path, long line,
                     sl_diag_t *diag);

/* measured_hdf5.c: open the datasets (units: set each column's scale from the case and the
 * "unit" attributes), read the next chunk, close (a source never opened is a no-op).  Every
 * libhdf5 call is made by a child process (forked by the open, reaped by the close). */
int sl_measured_hdf5_open(source_t *src, int units, sl_diag_t *diag);
int sl_measured_hdf5_read(source_t *src, sl_diag_t *diag);
void sl_measured_hdf5_close(source_t *src);

/* the longest wait for an answer of the reading process, in ms (default 60000); tests and the
 * fuzz target shorten it */
void sl_measured_hdf5_set_timeout(int ms);

#endif
