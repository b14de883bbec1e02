/* SPDX-License-Identifier: Apache-2.0 */
/* analysis.h — one streaming pass over a working cycle: everything the checks, the report
 * pages, the JSON and the CSVs need, made while the kernel hands over the samples, in memory
 * that does not depend on the number of samples (the M spectrum keeps the turning points of
 * M, which depend on the motion, not on the sampling step).
 *
 * Per cycle: the peaks of every signal of the table (signals.h), a decimated trace of every
 * signal (trace.h), the static diagram's points (per time bucket the sample of the largest M
 * and the one of the largest |Fa|: with one sample per bucket, every sample), the rainflow
 * spectrum of M, the first oscillations of q1, and the samples the reference cases probe.
 * The candidates' accumulators (sizing.h) and the structural details are updated in the
 * same pass, so the kernel runs once per cycle. */
#ifndef SL_ANALYSIS_H
#define SL_ANALYSIS_H

#include <stddef.h>

#include "collective.h"
#include "dutycycle.h"
#include "hydraulics.h"
#include "rainflow.h"
#include "ringload.h"
#include "signals.h"
#include "sizing.h"
#include "status.h"
#include "trace.h"
#include "turning.h"

#define SL_ANALYSIS_SPECTRUM_BINS 20 /* the range-mean grid of M, bins a side */
#define SL_ANALYSIS_OSCILLATIONS 8   /* the oscillations of q1 listed on the spectrum page */

typedef struct {
    double min, max, t_min, t_max; /* the first minimum and the first maximum */
    size_t k_min, k_max;
} sl_peak_t;

/* a point of the static diagram */
typedef struct {
    double m, fa;     /* M (N m) and |Fa| (N) */
    size_t phase, k;
} sl_static_point_t;

/* a sample the caller asked for (the reference cases): by time (the nearest sample, the
 * first of two as near) or by index */
typedef struct {
    int by_index;
    double t;
    size_t k;
    /* results */
    size_t found_k;
    double found_t;
    double *value;    /* one per signal of the table, owned */
} sl_probe_t;

typedef struct {
    size_t n;                       /* samples */
    size_t n_joints, n_signals;
    sl_peak_t *peak;                /* per signal of the table */
    sl_trace_t trace;               /* column = signal index */
    size_t n_buckets, per_bucket;
    sl_static_point_t *point;       /* 2 per bucket: largest M, largest |Fa| */
    size_t n_points_used;           /* buckets used */
    sl_rainflow_t *spectrum;        /* M: finished counter with the range-mean grid */
    double spectrum_lo, spectrum_hi;/* the grid's span of M, N m */
    size_t n_oscillations;
    sl_rainflow_cycle_t oscillation[SL_ANALYSIS_OSCILLATIONS]; /* of q1, the first non-zero ones */
    size_t n_probes;
    sl_probe_t *probe;
    sl_collective_acc_t *collective; /* the cycle's time in fine bins of M (collective.h), owned; NULL when
                                        the pass takes none (sl_analysis_pass_t.no_collective, candidates_only) */
} sl_cycle_result_t;

/* A sink of a run's full-rate samples (the CSVs, present/run_outputs.h), a callback and its context.  Per
 * cycle of the run: begin (*takes 0: it wants none of the cycle's samples, which then cost it nothing; a
 * begin that fails takes none), then, when it takes them, every sample of the cycle once and in order
 * (sample: the pass's tap), then end with the cycle's status (SL_OK after its last sample, else the
 * failure: end then only closes, and says in diag why when the failure was its own).  A status other
 * than SL_OK from any of them stops the run. */
typedef struct {
    int (*begin)(void *ctx, const sl_dutycycle_t *dc, size_t c, int *takes, sl_diag_t *diag);
    sl_ringload_sink_t sample;
    int (*end)(void *ctx, int status, sl_diag_t *diag);
    void *ctx;
} sl_analysis_sink_t;

/* What one pass updates besides the cycle's own result. */
typedef struct {
    sl_sizing_t *sizing;            /* the candidates (begun), n_sizing of them; may be NULL */
    size_t n_sizing;
    double *detail_damage;          /* [d * n_cycles + c]: one cycle's damage of each detail, or NULL */
    const sl_probe_t *probes;       /* the samples asked for (copied), may be NULL */
    size_t n_probes;
    size_t trace_buckets;           /* the most buckets of the traces and static points (0: SL_TRACE_BUCKETS);
                                       a design study's variant: SL_STUDY_TRACE_BUCKETS */
    sl_hydraulics_t *hydraulics;    /* the cylinders (begun), fed the samples of whole cycles they take; or NULL */
    int no_collective;              /* 1: the cycle takes no collective (its result's NULL: a design study's
                                       variant; only the report reads it, run.h) */
    int candidates_only;            /* 1: the samples feed the candidates alone, the cycle's own figures (peaks,
                                       traces, static points, spectrum, oscillations, collective) left empty
                                       (a study's candidate solved again over samples seen before, run.c) */
    sl_ringload_sink_t tap;         /* shown every streamed sample of the piece once, before it counts (a study
                                       holds them, run.c; the full-rate CSVs: sl_analysis_sink_t.sample); its
                                       status other than SL_OK stops the pass; or NULL */
    void *tap_ctx;
} sl_analysis_pass_t;

/* A piece of one cycle's pass: the samples [k0, k1) of cycle c, streamed with their global
 * indices onto the grid of the whole cycle (r.n samples: the trace and static-point buckets
 * are the whole cycle's), with every accumulator in a form that joins exactly: pieces
 * begun, fed, paused and joined in order (sl_analysis_piece_join) end in the very result of
 * one pass over the whole cycle (sums exact, xsum.h; extremes the first of equals; the
 * rainflow counters joined by their open points).  The oscillations of q1 listed are the
 * first ones in time (by their starting sample). */
typedef struct {
    const sl_dutycycle_t *dc;
    size_t c, k0, k1;               /* samples [k0, k1) of cycle c */
    size_t n_seen;                  /* samples fed */
    sl_cycle_result_t r;            /* the piece's part of the cycle's result (r.n: the whole cycle's) */
    sl_signal_t *sig;               /* the table */
    double *row;                    /* the sample's signals */
    long m_index;                   /* the table index of M */
    sl_turning_t rev;               /* turning points of M (in bounded memory, turning.h) */
    sl_rainflow_t *q1;              /* oscillations of q1 for the page */
    size_t q1_n;
    double q1_buf[256];
    size_t n_sizing;
    struct sl_sizing_stream *cand;  /* one per candidate of the pass (sizing_acc.h) */
    sl_cycle_sizing_t *cand_cycle;  /* their cycle records (the piece's own) */
    size_t n_details;
    struct sl_damage_count *det;    /* per detail (rf NULL: outside the duty; sizing_acc.h) */
    long *det_signal;
    sl_hydraulics_t *hydraulics;    /* the pass's cylinders, when they take this cycle (whole cycles only) */
    int no_collective, candidates_only; /* the pass's (sl_analysis_pass_t) */
    sl_ringload_sink_t tap;         /* the pass's tap and its context (sl_analysis_pass_t) */
    void *tap_ctx;
    char message[320];              /* a cylinder's dead centre: what the piece failed on */
    int status;
} sl_analysis_piece_t;

/* Begin the piece [k0, k1) of cycle c (k1 <= the cycle's samples) for the candidates and
 * details that pass names (pass->sizing begun; the piece keeps its own records).  Release
 * with sl_analysis_piece_free, also on failure. */
int sl_analysis_piece_begin(sl_analysis_piece_t *p, const sl_dutycycle_t *dc, size_t c, size_t k0, size_t k1,
                            const sl_analysis_pass_t *pass, sl_diag_t *diag);

/* The next sample (x->index from k0 on, in order).  Returns SL_OK or the first failure. */
int sl_analysis_piece_sample(sl_analysis_piece_t *p, const sl_ringload_sample_t *x);

/* A sample before the piece's first (x->index from 0 on, in order, up to k0), replayed: a
 * piece that begins at k0 > 0 and sl_analysis_piece_replays is given each sample of the cycle
 * before k0 this way first (its raceway solves, raceway_pass.h; nothing is counted). */
int sl_analysis_piece_replays(const sl_analysis_piece_t *p);
int sl_analysis_piece_replay(sl_analysis_piece_t *p, const sl_ringload_sample_t *x);

/* Run the kernel over the cycle, feeding the piece's samples (after the samples before them
 * replayed where the piece needs them: sl_analysis_piece_replays), and pause the piece. */
int sl_analysis_piece_run(sl_analysis_piece_t *p, sl_diag_t *diag);

/* The piece's last sample was given: count what is buffered (the piece stays joinable). */
int sl_analysis_piece_pause(sl_analysis_piece_t *p, sl_diag_t *diag);

/* p, over samples [0, k), continues with b, the paused piece [k, ..) of the same cycle and
 * pass: p then covers both; b is freed.  Refused (SL_EINVAL) if b does not begin at k. */
int sl_analysis_piece_join(sl_analysis_piece_t *p, sl_analysis_piece_t *b, sl_diag_t *diag);

/* End p, which must cover the whole cycle: the candidates' cycle figures into
 * pass->sizing[b].cycle[c], the details' damage into pass->detail_damage, the cycle's result
 * into r (release with sl_cycle_result_clear).  p is freed. */
int sl_analysis_piece_end(sl_analysis_piece_t *p, const sl_analysis_pass_t *pass, sl_cycle_result_t *r,
                          sl_diag_t *diag);

void sl_analysis_piece_free(sl_analysis_piece_t *p);

/* Stream cycle c of dc through the kernel once and fill r (release with
 * sl_cycle_result_clear, also on failure) and what pass names.  Errors name the case. */
int sl_analysis_cycle(const sl_dutycycle_t *dc, size_t c, const sl_analysis_pass_t *pass,
                      sl_cycle_result_t *r, sl_diag_t *diag);

/* Hand every sample of cycle c to sink in time order: from the kernel (sl_ringload_run), or
 * from the file of a measured cycle (measured.h, sl_measured_run).  Errors name the case or
 * the measured file. */
int sl_analysis_stream(const sl_dutycycle_t *dc, size_t c, sl_ringload_sink_t sink, void *ctx, sl_diag_t *diag);

/* The same for samples k0 to k1 - 1 of cycle c only, each bit for bit as sl_analysis_stream
 * gives it: the kernel from sample k0 on (sl_ringload_run_range), a measured file from the
 * rows around them (sl_measured_run_range). */
int sl_analysis_stream_range(const sl_dutycycle_t *dc, size_t c, size_t k0, size_t k1, sl_ringload_sink_t sink,
                             void *ctx, sl_diag_t *diag);

/* The points of phase ph of the static diagram, in time order (m and fa hold 2 n_buckets):
 * the count. */
size_t sl_cycle_result_static_points(const sl_cycle_result_t *r, size_t ph, double *m, double *fa);

void sl_cycle_result_clear(sl_cycle_result_t *r);

#endif
