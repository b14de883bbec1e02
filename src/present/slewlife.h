/* SPDX-License-Identifier: Apache-2.0 */
/* slewlife.h — the installed library's interface: size a slewing bearing as `slewlife run`
 * does, without the analysis's structures.  Two opaque objects (in the manner of cairo's and
 * SQLite's objects and Lua's lua_State): a case loaded from its XML file, and a result, the
 * case computed; each made with a status and a message (sl_diag_t), asked for its candidates,
 * their figures and checks, and the choice, and written as the report, the JSON and the CSVs.
 * Every figure it gives is the one the run's JSON prints (the same double).  This header and
 * status.h are the only ones installed: the stages' structures may change between releases.
 *
 *     sl_diag_t diag;
 *     sl_case_t *c = sl_case_load("cases/excavator-working-cycle.xml", &diag);
 *     sl_result_t *r = c ? sl_result_run(c, &diag) : NULL;
 *     if (!r) { fprintf(stderr, "%s: %s\n", diag.file, diag.message); return 2; }
 *     long k = sl_result_chosen(r);
 *     sl_candidate_view_t v;
 *     if (k >= 0 && sl_result_candidate_view(r, (size_t)k, &v) == SL_OK)
 *         printf("%s: L10 %.0f h, static safety %.2f\n", v.name, v.l10_life / 3600, v.static_safety);
 *     sl_result_write_into(r, "reports", &diag);  (reports/excavator-working-cycle.pdf, .json, -*.csv)
 *     sl_result_free(r);
 *     sl_case_free(c);
 */
#ifndef SL_SLEWLIFE_H
#define SL_SLEWLIFE_H

#include <stddef.h>

#include "status.h"

typedef struct sl_case sl_case_t;     /* one loaded case: opaque */
typedef struct sl_result sl_result_t; /* one case's analysis: opaque */

/* One candidate's figures, as the JSON's candidates[] give them (SI units). */
typedef struct {
    const char *name;              /* the catalogue's name (name) */
    int pass;                      /* 1: passes every check of its verdict (pass) */
    size_t not_verified;           /* checks it lacks the data for (not_verified); never chosen then */
    double pitch_diameter;         /* m (pitch_diameter) */
    double static_safety;          /* C0a / P0, the static cross-check (static_safety) */
    double smallest_static_safety; /* the smallest over the static checks of the verdict
                                      (smallest_static_safety.safety), NAN when it has none */
    double equivalent_load;        /* N, the dynamic equivalent load of the life (equivalent_load) */
    double l10_life;               /* s (L10_life); INFINITY when the ring does not turn (null there) */
    double lnm_life;               /* s, the life of the verdict's basis (Lnm_life) */
} sl_candidate_view_t;

/* One check of a candidate, as the JSON's candidates[].checks[] give it (SI units). */
typedef struct {
    const char *id;     /* the kind of check, a stable identifier ("static_safety", "rating_life", ...) */
    const char *name;   /* what is checked, in words */
    const char *unit;   /* of value and limit, SI as the JSON's ("1" for a ratio, "s" for a life) */
    double value;       /* the figure (NAN when not verified) */
    double limit;       /* its limit */
    double utilisation; /* demand over capacity, 1 at the limit (NAN when not verified) */
    int pass;           /* 1: passes; 0: fails or not verified */
    int not_verified;   /* 1: could not be made for lack of data (never a pass) */
    int in_verdict;     /* 0: a labelled cross-check beside the check that decides */
    const char *basis;  /* the rule, or for a check not verified the data it needs */
} sl_check_view_t;

/* ---- the case ---------------------------------------------------------------------------- */

/* Load the case at path with its catalogue and measured histories, validated against the
 * schema: NULL with diag set (status, file, line, message) when it cannot be read. */
sl_case_t *sl_case_load(const char *path, sl_diag_t *diag);

/* Release a case (after every result run on it); NULL is a no-op. */
void sl_case_free(sl_case_t *c);

/* The case's path as given, and its number of candidate bearings. */
const char *sl_case_path(const sl_case_t *c);
size_t sl_case_candidates(const sl_case_t *c);

/* ---- the result -------------------------------------------------------------------------- */

/* Compute the case: NULL with diag set when it cannot be computed.  The result reads the case,
 * which must outlive it and is not changed: one case may be run more than once. */
sl_result_t *sl_result_run(const sl_case_t *c, sl_diag_t *diag);

/* sl_case_load and sl_result_run in one: the result owns its case. */
sl_result_t *sl_result_compute(const char *path, sl_diag_t *diag);

/* Release a result; NULL is a no-op. */
void sl_result_free(sl_result_t *r);

/* The verdict, the exit status of `slewlife run`: SL_OK when the chosen candidate passes every
 * check with the data for all of them (and every structural detail and cylinder passes), else
 * SL_ECHECK. */
int sl_result_verdict(const sl_result_t *r);

/* The candidates in the case's order, and the index of the chosen one (-1 when none passes). */
size_t sl_result_candidates(const sl_result_t *r);
const char *sl_result_candidate(const sl_result_t *r, size_t k);
long sl_result_chosen(const sl_result_t *r);

/* Candidate k's figures (SL_EINVAL when k is out of range).  The strings live as long as the
 * result. */
int sl_result_candidate_view(const sl_result_t *r, size_t k, sl_candidate_view_t *out);

/* The checks of candidate k: their number, and check i (SL_EINVAL when k or i is out of range).
 * The strings live as long as the result. */
size_t sl_result_checks(const sl_result_t *r, size_t k);
int sl_result_check(const sl_result_t *r, size_t k, size_t i, sl_check_view_t *out);

/* Write the report base.pdf, the results base.json and the CSVs base-*.csv, all or none: they
 * are published together, and none may overwrite a file the case reads. */
int sl_result_write(const sl_result_t *r, const char *base, sl_diag_t *diag);

/* The same into folder (made when missing) under the case file's name, as `slewlife run` names
 * them by default: folder/NAME.pdf, NAME.json, NAME-*.csv for the case NAME.xml. */
int sl_result_write_into(const sl_result_t *r, const char *folder, sl_diag_t *diag);

#endif
