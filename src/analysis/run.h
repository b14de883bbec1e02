/* SPDX-License-Identifier: Apache-2.0 */
/* run.h — the computing pipeline of `slewlife run` for one case, as a library: one streaming
 * pass per cycle (analysis.h) that updates every candidate bearing and structural detail sample
 * by sample, then the sizing's checks and the choice, the load collective, the governing pose
 * and the cylinders: the one analysis result that every output reads (run_outputs.h writes
 * them).  Memory does not grow with the samples.  The command line and the whole-pipeline
 * fuzz target call the same functions.
 */
#ifndef SL_RUN_H
#define SL_RUN_H

#include "analysis.h"
#include "dutycycle.h"
#include "hydraulics.h"
#include "pose.h"
#include "ringload.h"
#include "sizing.h"
#include "status.h"

typedef struct {
    const sl_dutycycle_t *dc;        /* the case the run reads: its own (owned) or the caller's */
    sl_dutycycle_t *owned;           /* the case taken over (sl_run_take_case), released by sl_run_clear;
                                        NULL when borrowed (sl_run_compute_borrowed) */
    sl_cycle_result_t *cycle;        /* one per cycle: the streaming analysis (analysis.h) */
    sl_sizing_t *sizing;             /* one per candidate, NULL when there are none */
    int chosen;                      /* index into sizing, -1 when none passes */
    int shown;                       /* the candidate shown in detail (sl_sizing_shown), -1 none */
    int has_structure;
    sl_structure_t structure;
    sl_collective_t collective;      /* the duty's load collective for the bearing maker */
    sl_pose_t pose;                  /* the machine at the governing instant (pose.h) */
    sl_hydraulics_t hydraulics;      /* the cylinders (n_cylinders 0 when the case has none) */
    int cylinders_in_pass;           /* they rode the cycles' analysis pass (else sl_run_finish computes them) */
    int study;                       /* a design study's variant (sl_run_options_t.study) */
    const char *study_bearing;       /* and the candidate it always solves in full, or NULL */
    struct sl_run_held *held;        /* a study's computed cycles as the kernel gave them, for the candidates it
                                        solves later (run.c: no second kernel pass), or NULL */
} sl_run_t;

/* What a run may be asked for besides the default. */
typedef struct {
    const sl_probe_t *const *probes; /* per cycle, the samples to keep (reference cases); may be NULL */
    const size_t *n_probes;          /* per cycle */
    int study;                       /* a design study's variant (sweep.h), which writes no report: the
                                        checks, the choice and the peaks as a full run gives them, with
                                        nothing drawn (traces of one bucket, sl_sizing_begin_study); a
                                        candidate with <raceway> gets its load distribution only when
                                        the choice can fall on it (in the choice's order, until the
                                        choice is certain; every one when none passes), so only the
                                        chosen, the shown and the undecided candidates carry it; no load
                                        collective and no governing pose (the report's: collective and pose
                                        stay zeroed, the cycles' collectives empty) */
    const char *study_bearing;       /* a candidate the study always solves in full (the case's own
                                        bearing, which a tornado and a Monte Carlo follow); may be NULL */
    int study_every_candidate;       /* with study: every candidate's distribution at once (the study's
                                        base run, whose columns are every candidate's checks) */
    const sl_analysis_sink_t *sink;  /* the full-rate samples of the cycles it takes, each once, handed over by
                                        the cycles' passes (analysis.h; a study holds no sample of a cycle it
                                        takes); may be NULL */
} sl_run_options_t;

/* Zero run and take over the loaded case dc: its record moves to the heap (run->owned; the arrays
 * it points to are not copied), released by sl_run_clear, and here on failure.  The merges
 * (run_state.h) need a run that owns its case. */
int sl_run_take_case(sl_run_t *run, const sl_dutycycle_t *dc, sl_diag_t *diag);

/* Compute everything for a loaded case in one streaming pass per cycle (the kernel runs once
 * per cycle, every candidate and detail updated per sample); takes over dc (cleared by
 * sl_run_clear, also on failure).  Errors name the case file.  options may be NULL. */
int sl_run_compute_with(sl_run_t *run, const sl_dutycycle_t *dc, const sl_run_options_t *options,
                        sl_diag_t *diag);

/* sl_run_compute_with over a case the caller keeps (run->owned NULL): dc must outlive the run,
 * and is never written; several runs may read one case. */
int sl_run_compute_borrowed(sl_run_t *run, const sl_dutycycle_t *dc, const sl_run_options_t *options,
                            sl_diag_t *diag);

/* After every cycle's pass (or the merge of their states): the sizing's checks and choice, the
 * load collective, the governing pose and the structural details (damage[d * n_cycles + c]). */
int sl_run_finish(sl_run_t *run, const double *damage, sl_diag_t *diag);

/* Hand sink the full-rate samples of every cycle it takes, each once and in order, from one stream of
 * the cycle (the kernel, or its measured file): for a run whose passes did not carry the sink (a merge
 * of states, run_state.h; a result written after its run, slewlife.h). */
int sl_run_stream(const sl_run_t *run, const sl_analysis_sink_t *sink, sl_diag_t *diag);

/* sl_run_compute_with without options. */
int sl_run_compute(sl_run_t *run, const sl_dutycycle_t *dc, sl_diag_t *diag);

/* The run's verdict, the exit status of `slewlife run`: SL_OK when a candidate is chosen that
 * passes every check with the data for all of them, and every structural detail and cylinder
 * passes; SL_ECHECK when none passes, the chosen one is not verified (a check it could not be
 * given the data for), or a detail or cylinder fails. */
int sl_run_verdict(const sl_run_t *run);

/* The run's verdict in the words of its JSON ("verdict", results.c): "fail" when no candidate
 * passes or a detail or cylinder fails, else "not verified" when the chosen one, a detail or a
 * cylinder has a check it could not be given the data for, else "pass"; without a bearing the
 * structure's and cylinders' verdict, or "not sized".  "pass" exactly when sl_run_verdict is SL_OK. */
const char *sl_run_verdict_name(const sl_run_t *run);

/* The checks beside the bearing's that could not be made for lack of data: the cylinders' and the
 * structural details' (never a pass: they make the verdict "not verified"). */
size_t sl_run_others_not_verified(const sl_run_t *run);

/* Release what a run owns.  A zeroed run is a no-op. */
void sl_run_clear(sl_run_t *run);

/* Release what the design studies' runs keep on this thread for the next variant (the cycles of
 * their load distributions solved so far: sl_raceway_pass_set_study_cache). */
void sl_run_study_release(void);

#endif
