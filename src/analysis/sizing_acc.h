/* SPDX-License-Identifier: Apache-2.0 */
/* sizing_acc.h — the analysis' own state of a candidate while it sizes it (sizing.h holds the product
 * the presenters read): the accumulator sl_sizing_acc_t that a candidate's sizing owns (sl_sizing_t.acc),
 * the streaming pass of a cycle (sl_sizing_stream_t) and the functions that fill a sizing.  Only
 * src/analysis, the stages that run it (study, cli) and the tests include it; a presenter cannot:
 * tests/test_layers.py, and sl_sizing_t.acc is an incomplete type without this header. */
#ifndef SL_SIZING_ACC_H
#define SL_SIZING_ACC_H

#include <stddef.h>

#include "bearing.h"
#include "dutycycle.h"
#include "fatigue.h"
#include "ringload.h"
#include "sizing.h"
#include "status.h"
#include "trace.h"
#include "xsum.h"

/* What a design study's variant wants of a candidate's load distribution (sl_sizing_acc_t.raceway_want;
 * rigid rings with every sample solved, else every figure): */
#define SL_SIZING_RACEWAY_ALL 0         /* every figure */
#define SL_SIZING_RACEWAY_VERDICT 1     /* whether it passes: a cycle's stream stops at the first sample whose
                                           truncation fails it (the reach only grows), no case check then */
#define SL_SIZING_RACEWAY_SAFETY 2      /* its static safety and whether it passes: once the truncation fails
                                           it, no more edge scans than the pressure needs and no case check */
#define SL_SIZING_RACEWAY_SAFETY_ONLY 3 /* its static safety alone (a bearing the choice cannot fall on): no
                                           case check */
#define SL_STUDY_TRACE_BUCKETS 1 /* a design study's variant draws nothing: its traces keep one bucket */

/* What the analysis keeps of a candidate while it sizes it, apart from the product that the
 * presenters read (sl_sizing_t: the checks, notes and figures), which owns it (sl_sizing_t.acc): how the
 * candidate is to be computed, the state of its caps, and the running figures of sl_sizing_finish
 * that its checks take (the product keeps the checks made of them).  Only src/analysis and the tests read it
 * (tests/test_layers.py fails on a presenter that does). */
typedef struct sl_sizing_acc {
    int study;                   /* a design study's variant (sl_sizing_begin_study): nothing is drawn */
    int raceway_deferred;        /* its <raceway> left out for now: the finish leaves its verdict undecided
                                    (sl_sizing_t.raceway_undecided, may_pass) */
    int raceway_want;            /* what a study wants of its load distribution (SL_SIZING_RACEWAY_*, run.c) */
    int raceway_partial;         /* the distribution gave less than every figure (raceway_want) */
    size_t check_cap;            /* the checks the array holds: sl_sizing_check_cap of the case */
    int checks_full;             /* a check found the array full (sl_sizing_new_check): the sizing fails */
    size_t note_cap;             /* the notes the list sl_sizing_t.note has room for (it grows by doubling) */
    int notes_failed;            /* a note could not be kept (out of memory, sl_sizing_note): the sizing fails */
    /* the finish's running figures over the spectra's rows and the load cases, which its checks take */
    double loadcase_bolt_max;    /* N, the largest bolt force of a load case times its fstat */
    double loadcase_fr_max;      /* N, the largest |Fr| of a load case (a working load: the slip check R12) */
    double loadcase_bolt_work;   /* N, the largest bolt force of a load case without its fstat (R12's FA,max) */
    double loadcase_bolt2_max, loadcase_bolt2_work; /* the same for the second bolt circle */
    double static_ref_fa, static_ref_m; /* a spectrum row's reference load when it governs the static check */
    size_t bolt_flexible_cycle[2]; /* the cycle whose governing sample gives circle k's largest flexible bolt
                                      force (no spectrum row; sl_sizing_t.bolt_flexible) */
    double rule_share;           /* the largest Fr / |Fa| of the spectra's rows and the load cases (the cycles':
                                    in their records), with its load and source */
    double rule_fa, rule_fr, rule_m;
    char rule_source[192];
    size_t outside_rule_states;  /* spectrum rows and load cases outside the rule */
} sl_sizing_acc_t;

/* a sample kept for the film of a decimated trace */
typedef struct {
    double fa, fr, m, qd1, t, q;
    size_t k, phase;
} sl_film_pick_t;

/* A rainflow count of a load history (residue closed as a repeated history) with its
 * Palmgren-Miner damage on one or two S-N curves, in a form that merges exactly: the damage of
 * every closed cycle is summed without rounding (xsum.h), so consecutive pieces of a history
 * joined (sl_damage_count_join) give the very damage of the whole.  The curves' fatigue
 * records give the S-N line and the stress factor; their own sums are not used. */
typedef struct sl_damage_count {
    sl_rainflow_t *rf;
    size_t n_curves;
    sl_fatigue_t fatigue[2];
    sl_xsum_t damage[2];
    size_t n;
    double buf[256];
    int status;                 /* SL_OK or the first failure */
} sl_damage_count_t;

/* Start counting the piece whose first load is sample first_index. */
int sl_damage_count_begin(sl_damage_count_t *d, const sl_fatigue_t *curves, size_t n_curves, uint64_t first_index);
void sl_damage_count_add(sl_damage_count_t *d, double load);
/* Count what is buffered (the end of a piece; the counter stays open). */
int sl_damage_count_pause(sl_damage_count_t *d);
/* d continues with b, the counter of the piece that follows (paused); b is freed. */
int sl_damage_count_join(sl_damage_count_t *d, sl_damage_count_t *b);
/* End the history: damage[i] per curve; frees the counter. */
int sl_damage_count_end(sl_damage_count_t *d, double *damage);
void sl_damage_count_abort(sl_damage_count_t *d);

/* One pass of a cycle for one candidate: the accumulators that every check of the bearing
 * needs, updated sample by sample (sl_sizing_stream_sample) in memory that does not grow
 * with the samples.  The caller streams the samples (run.c / analysis.c, or a history). */
typedef struct sl_sizing_stream {
    const sl_dutycycle_t *dc;
    const sl_cycle_t *cy;
    size_t c;
    const sl_sizing_t *s;       /* read only: what sl_sizing_begin set (bearing, ratings, rule, ...) */
    sl_cycle_sizing_t *cs;      /* the accumulator the stream adds to (with the raceway's pass) */
    size_t k;                   /* samples seen */
    double prev_load, prev_q1, prev_qd1, prev_t;
    size_t phase;               /* the phase whose lubricant is cached */
    sl_lubricant_t lub;         /* the lubricant at that phase's temperature */
    double nu;                  /* its viscosity, mm^2/s */
    sl_rainflow_t *q1;          /* rainflow of the slewing angle, residue repeated */
    size_t q1_n;
    double q1_buf[256];
    double osc_small, osc_total, osc_largest, osc_full;
    sl_fatigue_t bolt_fatigue;
    sl_fatigue_t vdi_fatigue;   /* the same bolt stress on VDI 2230's S-N line (with <vdi2230>) */
    sl_damage_count_t bolts;    /* the bolt stress: damage on bolt_fatigue's and vdi_fatigue's lines */
    sl_fatigue_t bolt2_fatigue, vdi2_fatigue; /* the same for the second circle (bearing bolts2) */
    sl_damage_count_t bolts2;
    struct sl_flexible_fatigue *bolt_flex; /* the bolts' force on the flexible rings for the fatigue, or NULL */
    /* the piece of history this stream sees, samples k0.. (all of the cycle: k0 = 0), and its
     * sums kept exact (xsum.h) so that pieces join into the sums of the whole */
    size_t k0;
    sl_xsum_t sum_p, sum_theta, slewing_time, viscosity_rolling, service_damage, osc_sum_range;
    sl_ringload_sample_t first; /* the piece's first sample (q, qd point at first_q1, first_qd1) */
    double first_q1, first_qd1, first_load;
    double prev_ft, first_ft;   /* the tangential force per pinion of the sample before and of the piece's first */
    sl_xsum_t gear_time[SL_GEAR_LEVELS]; /* s in each level of the tooth force collective */
    double gear_up;             /* up-crossings of the normal force inside the piece */
    int film_head_open;         /* the piece began inside a film bucket still being filled */
    sl_film_pick_t film_head[6];/* that bucket's picks, once the piece has moved past it */
    int film_head_picks;
    double cos_a, sin_a, z;     /* of the contact angle, and the elements per load direction */
    /* a film trace of more than one sample per bucket: the film at each bucket's samples of the
     * smallest and largest speed |qd1| and ball load, its first and its last (film_pick),
     * evaluated when the bucket ends */
    sl_film_pick_t film_pick[6];
    int film_picks;
    int status;                 /* SL_OK or the first failure */
    const char *what;           /* what failed, for the message */
    char refusal[320];          /* the message of a sample the bearing's static rule refused */
    struct sl_raceway_stream *raceway; /* the load distribution's pass (raceway_pass.h), owned; or NULL */
    struct sl_roller_stream *roller;   /* a roller <raceway>'s pass (roller_pass.h), owned; or NULL */
} sl_sizing_stream_t;

/* Start bearing b over the duty of dc (which must have one): ratings, one cycle record per
 * cycle.  Fills s (release with sl_sizing_clear, also on failure). */
int sl_sizing_begin(const sl_dutycycle_t *dc, const sl_bearing_t *b, sl_sizing_t *s, sl_diag_t *diag);

/* Start the piece of cycle c (n_samples samples in all) that begins at sample k0, for s
 * (begun), into the cycle record cs (s->cycle[c] or the piece's own). */
int sl_sizing_stream_begin_piece(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, const sl_sizing_t *s,
                                 size_t n_samples, size_t k0, sl_cycle_sizing_t *cs, sl_diag_t *diag);

/* The piece has ended (its last sample given): count what is buffered; the stream stays open
 * for sl_sizing_stream_join. */
int sl_sizing_stream_pause(sl_sizing_stream_t *a, sl_diag_t *diag);

/* a, over samples [0, k) of the cycle, continues with b, the paused piece that begins at
 * sample k: a then holds the figures of [0, end of b), bit for bit as one stream over them;
 * b's counters are freed (its cycle record's film trace is left to its owner). */
int sl_sizing_stream_join(sl_sizing_stream_t *a, sl_sizing_stream_t *b, sl_diag_t *diag);

/* sl_sizing_begin for a variant of a design study, which draws nothing: its traces keep
 * SL_STUDY_TRACE_BUCKETS, and the raceway's limiting load diagram and its life from the element loads
 * (information, in no check) are not computed; every check is the same.
 * With defer_raceway a bearing with <raceway> begins without its load distribution
 * (raceway_deferred): its result is undecided (sl_sizing_t.raceway_undecided: pass 0; may_pass 1
 * when every check the distribution leaves in the verdict passes), for run.h to begin it again in full when the
 * choice can fall on it. */
int sl_sizing_begin_study(const sl_dutycycle_t *dc, const sl_bearing_t *b, int defer_raceway, sl_sizing_t *s,
                          sl_diag_t *diag);

/* Start cycle c of n_samples samples for s (begun). */
int sl_sizing_stream_begin(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, const sl_sizing_t *s,
                           size_t n_samples, sl_diag_t *diag);

/* The next sample of the cycle. */
void sl_sizing_stream_sample(sl_sizing_stream_t *a, const sl_ringload_sample_t *x);

/* 1 when the stream of a piece that begins after the cycle's first sample needs the samples
 * before it replayed (sl_sizing_stream_replay): the raceway pass's warm-started solves. */
int sl_sizing_stream_replays(const sl_sizing_stream_t *a);

/* A sample before the piece's first, replayed: the raceway's solves only (raceway_pass.h
 * sl_raceway_stream_replay), nothing counted. */
void sl_sizing_stream_replay(sl_sizing_stream_t *a, const sl_ringload_sample_t *x);

/* End the cycle: the per-cycle figures of s->cycle[c].  Errors name the bearing and cycle. */
int sl_sizing_stream_end(sl_sizing_stream_t *a, sl_diag_t *diag);

/* Free what a stream holds (after a failure elsewhere).  A zeroed stream is a no-op. */
void sl_sizing_stream_abort(sl_sizing_stream_t *a);

/* Every check of the bearing from its cycles (all streamed). */
int sl_sizing_finish(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);

/* Run every check of bearing b over the duty of dc, streaming the histories history[c]
 * (for tests and library users that hold them).  Fills s (release with sl_sizing_clear). */
int sl_sizing_evaluate(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                       const sl_bearing_t *b, sl_sizing_t *s, sl_diag_t *diag);

/* Sample k of a history as the kernel hands it to a sink; q, qd, qdd, joint_force are the
 * caller's arrays of h->n_joints. */
void sl_sizing_history_sample(const sl_ringload_history_t *h, size_t k, double *q, double *qd,
                              double *qdd, double *joint_force, sl_ringload_sample_t *x);

int sl_sizing_structure(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                        sl_structure_t *s, sl_diag_t *diag);

/* The structure's checks from the damage of one cycle of each detail, damage[d * n_cycles + c]
 * (cycles outside the duty: ignored). */
void sl_sizing_structure_from(const sl_dutycycle_t *dc, const double *damage, sl_structure_t *s);

/* Weight of cycle c in the duty: cycles per operating hour of the machine. */
double sl_sizing_cycles_per_hour(const sl_dutycycle_t *dc, size_t c);

/* The checks a candidate of dc can have: SL_SIZING_FIXED_CHECKS and three per load case. */
size_t sl_sizing_check_cap(const sl_dutycycle_t *dc);

/* The next free check of s, cleared; NULL when its acc->check_cap are taken (then s fails:
 * acc->checks_full, pass 0, and sl_sizing_finish returns SL_EINTERNAL naming it). */
sl_check_t *sl_sizing_new_check(sl_sizing_t *s);

/* A note of the candidate: text, whole, at the end of s->note (the list grows: no count or length
 * cut).  Should the memory for it run out, s fails as with the checks: acc->notes_failed, pass 0,
 * and sl_sizing_finish returns SL_ENOMEM naming it; a NULL text is the caller's error: the same. */
void sl_sizing_note(sl_sizing_t *s, const char *text);
/* sl_sizing_note of the text fmt and its arguments make (as printf), kept whole */
void sl_sizing_notef(sl_sizing_t *s, const char *fmt, ...);

/* A new check filled in (id, name, value, limit, unit, utilisation, basis; pass when the
 * utilisation is at most 1), or NULL when the array is full; the candidate's verdict is left
 * to the caller (sizing.c's own checks take it, the load distribution's passes take it again). */
sl_check_t *sl_sizing_push_check(sl_sizing_t *s, const char *id, const char *name, double value, double limit,
                                 const char *unit, double utilisation, const char *basis);

/* A check of kind id that cannot be made for lack of data: "not verified" (sl_check_t.not_verified),
 * never a pass; needs names the data the maker must supply.  It leaves s->pass as it is and
 * counts in s->n_not_verified. */
void sl_sizing_add_not_verified(sl_sizing_t *s, const char *id, const char *name, const char *needs);

#endif
