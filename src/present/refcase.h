/* SPDX-License-Identifier: Apache-2.0 */
/* refcase.h — reference cases: expected results beside each duty cycle in cases/.
 *
 * A case CASE.xml has its expected results in CASE.expected, a CSV with the columns
 *   kind,cycle,signal,t,value,tolerance
 * kind "at" (the value at sample time t), "min" or "max" (the extreme value, reached at t);
 * signal a loads-CSV column name or Q1..QN; tolerance absolute, in the signal's SI unit.
 * Sizing results: kind "sizing" with the bearing's name in the cycle column and one of
 * static_safety, Lnmh, equivalent_load, pass (1 or 0) as the signal (t unused, 0); kind
 * "chosen" with the chosen bearing's name (or "none") in the cycle column.
 * Lines starting with '#' are comments.  sl_refcase_check recomputes the case and compares.
 */
#ifndef SL_REFCASE_H
#define SL_REFCASE_H

#include <stdio.h>

#include "analysis.h"
#include "dutycycle.h"
#include "ringload.h"
#include "sizing.h"
#include "status.h"

/* Path of the expected-results file of a case: CASE.xml -> CASE.expected. */
void sl_refcase_expected_path(const char *case_path, char *out, size_t size);

/* Compare histories (one per cycle of dc) with the expected file; every drift is reported
 * as one line "FILE:LINE: drift: ..." on report; *n_compared values compared, *n_drifted of
 * them drifted.  Returns SL_OK, SL_ECHECK (a value
 * drifted), SL_EINVAL (a bad expected file) or SL_EIO. */
typedef struct {
    const sl_dutycycle_t *dutycycle;
    const sl_cycle_result_t *cycle;              /* one per cycle (analysis.h) */
    const sl_sizing_t *sizing;                   /* one per candidate, may be NULL */
    size_t n_sizing;
    int chosen;
} sl_refcase_t;

/* The samples a check of expected_path (update 0) or a write of it (update 1) needs, per
 * cycle of dc: probes[c][0..n[c]) (malloc'ed; free with sl_refcase_probes_free).  Lines that
 * do not parse are left to sl_refcase_check to report.  SL_OK or SL_ENOMEM. */
int sl_refcase_probes(const sl_dutycycle_t *dc, const char *expected_path, int update, sl_probe_t ***probes,
                      size_t **n, sl_diag_t *diag);
void sl_refcase_probes_free(size_t n_cycles, sl_probe_t **probes, size_t *n); /* n_cycles: the case's */

int sl_refcase_check(const sl_refcase_t *rc, const char *expected_path, FILE *report,
                     size_t *n_compared, size_t *n_drifted, sl_diag_t *diag);

/* Write an expected file from the results: 11 evenly spaced samples and the extremes of
 * every signal, tolerance 1e-6 of the signal's largest magnitude (at least 1e-9); the sizing
 * figures of every candidate with a relative tolerance of 1e-6, and the choice. */
int sl_refcase_write(const sl_refcase_t *rc, const char *expected_path, const char *version,
                     sl_diag_t *diag);

#endif
