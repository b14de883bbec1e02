/* refcase.h — reference cases: expected results beside each duty cycle in cases/.
 *
 * A case CASE.xml has its expected results in CASE.expected, a CSV with the columns
 *   kind,cycle,signal,t,value,tolerance
 * kind "at" (the value at sample time t), "min" or "max" (the extreme value, reached at t);
 * signal a loads-CSV column name or Q1..QN; tolerance absolute, in the signal's SI unit.
 * Lines starting with '#' are comments.  sl_refcase_check recomputes the case and compares.
 */
#ifndef SL_REFCASE_H
#define SL_REFCASE_H

#include <stdio.h>

#include "dutycycle.h"
#include "ringload.h"
#include "status.h"

/* Path of the expected-results file of a case: CASE.xml -> CASE.expected. */
void sl_refcase_expected_path(const char *case_path, char *out, size_t size);

/* Compare histories (one per cycle of dc) with the expected file; every drift is reported
 * as one line "FILE:LINE: drift: ..." on report.  Returns SL_OK, SL_ECHECK (a value
 * drifted), SL_EINVAL (a bad expected file) or SL_EIO. */
int sl_refcase_check(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                     const char *expected_path, FILE *report, size_t *n_compared, sl_diag_t *diag);

/* Write an expected file from the histories: 11 evenly spaced samples and the extremes of
 * every signal, tolerance 1e-6 of the signal's largest magnitude (at least 1e-9). */
int sl_refcase_write(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                     const char *expected_path, const char *version, sl_diag_t *diag);

#endif
