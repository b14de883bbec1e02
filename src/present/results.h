/* SPDX-License-Identifier: Apache-2.0 */
/* results.h — machine-readable results beside the PDF: NAME.json. */
#ifndef SL_RESULTS_H
#define SL_RESULTS_H

#include "report.h"
#include "status.h"

#define SL_RESULTS_SCHEMA_VERSION 2

/* Write the JSON results of a run (schema: standards/results.schema.json): schema and tool
 * version, input SHA-256, for every cycle its samples and the extremes (value and time) of
 * each ring-load signal, the checks (a stable "id" per kind of check, sizing.h SL_CHECK_*,
 * beside the human "name"; the governing sample as cycle, phase, time and sample index),
 * the candidates, the outputs of the run and the warnings.  Every real-valued quantity is
 * {"value": number, "unit": SI unit}; null for a value that does not exist (an infinite
 * life).  A NaN is an internal error (nothing is published).  Through a temporary file. */
int sl_results_write_json(const sl_report_t *run, const char *path, sl_diag_t *diag);

/* The "outputs" list of an earlier results file at path (the files that run wrote), as n
 * malloc'ed strings in a malloc'ed array; none (SL_OK, *n = 0) when there is no such file or
 * list.  Reads only what sl_results_write_json writes. */
int sl_results_previous_outputs(const char *path, char ***list, size_t *n, sl_diag_t *diag);

/* The tables of the report as CSVs beside it (C locale, shortest round-trip numbers, a unit
 * in every numeric column name: NAME_UNIT; an empty numeric field: no value):
 * BASE-peaks.csv (cycle,signal,unit,min,t_min_s,max,t_max_s), BASE-spectrum.csv (the
 * rainflow matrices of M the report plots, one per cycle of the duty), and with a sizing
 * BASE-candidates.csv, BASE-checks.csv (every check of every candidate and of the structural
 * details, with its id and governing cycle, phase, t_s, sample), BASE-lubrication.csv
 * (cycle, bearing, t_s, kappa, h_min_m, Lambda over every cycle, for the candidate shown) and BASE-lubrication-curves.csv
 * (nu(T), a_ISO(kappa), units in x_unit, y_unit).  Each through a temporary file. */
int sl_results_write_tables(const sl_report_t *run, const char *base, sl_diag_t *diag);

/* The SI unit in which the JSON and the CSVs give check c's value and limit ("1" for a ratio,
 * "s" for a life the check holds in hours, "1/s" for a rate per hour), and the factor to it. */
const char *sl_results_check_unit(const sl_check_t *c, double *scale);

#endif
