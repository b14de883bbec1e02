/* series.h — reading one numeric column of a CSV file (or a file of one number per line),
 * in one streaming pass, for `slewlife rainflow` and measured load histories.
 *
 * Accepted: a header row (detected: a row with a field that is not a number) or none;
 * ',' separated fields with optional spaces and double quotes around header names; LF or
 * CRLF line ends; '#' comment lines and blank lines anywhere.  Refused with FILE:LINE:
 * a ragged row, a field that is not a finite number, a line over SL_SERIES_MAX_LINE bytes,
 * a missing column, a file without data rows.
 */
#ifndef SL_SERIES_H
#define SL_SERIES_H

#include <stddef.h>

#include "status.h"

#define SL_SERIES_MAX_LINE 65536

typedef struct sl_series sl_series_t;

/* Open path and choose the column: `column` names a header field; NULL takes the first
 * numeric column.  NULL on failure (diag filled). */
sl_series_t *sl_series_open(const char *path, const char *column, sl_diag_t *diag);

/* Read up to cap values into buf; *n is the number read, 0 at the end of the file.
 * Returns SL_OK, SL_EINVAL (a bad row, named in diag) or SL_EIO. */
int sl_series_read(sl_series_t *s, double *buf, size_t cap, size_t *n, sl_diag_t *diag);

/* The chosen column's name ("" without a header) and 1-based position. */
const char *sl_series_column(const sl_series_t *s);
size_t sl_series_column_index(const sl_series_t *s);

/* 1-based line number of the last row read. */
long sl_series_line(const sl_series_t *s);

void sl_series_close(sl_series_t *s);

#endif
