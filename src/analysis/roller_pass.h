/* SPDX-License-Identifier: Apache-2.0 */
/* roller_pass.h — the raceway load distribution of a roller slewing ring (bearing/roller.h: a
 * crossed-roller or a three-row roller ring with a roller <raceway>) over the duty, the roller
 * counterpart of raceway_pass.h and made the same way: every static check at the load its rule
 * states (the duty's application factor fs for the cycles and spectrum rows, a load case's fstat
 * for the case), Fr and M as the vectors they are in the ring plane.
 *
 * The cycles: every sample is solved at fs x its load, warm-started from the sample before (the
 * ball pass's screen and time buckets rest on bounds of the ball model, sl_raceway_metric_bound,
 * that the slice model has not got: so no sample is left out, whatever the cycle's length); the
 * governing sample is the one of the largest utilisation (p_max / p_lim)^2; the life from the
 * element loads at the working load (a second solve where the ring turns, fs > 1 only),
 * Palmgren-Miner along the rolling angle |dq1| / 2 pi, per raceway (roller.h's indices).  A
 * piece of a cycle (state.h) that begins at sample k0 > 0 replays the samples before it
 * (sl_roller_stream_replay: their solves and the life's damage sum only), so that each of its
 * solves starts from the bits the one run starts it from and its damage sum goes on from the same
 * partial sum; its figures join onto the pieces before (sl_roller_stream_join) bit for bit.  A
 * long cycle (more than SL_ROLLER_PASS_EXACT_PER_BUCKET samples a time bucket of trace.h, i.e. more
 * than 2 x SL_TRACE_BUCKETS samples) splits instead on a grid of every SL_ROLLER_PASS_RESTART_BUCKETS
 * time buckets without replaying (sl_roller_piece_grain): at each grid point (a sample k, k a
 * multiple of the grid's samples) both
 * warm-start chains restart from the solver's own start, so a solve depends only on the samples of
 * its own bucket; the grid point's life rate is solved whatever its step (the next step's first end,
 * in one run and in pieces alike); the damage steps are summed exactly (xsum.h); a piece that begins
 * at a grid point k0 > 0 keeps its head (q1, working load, solve and rate at k0) and the merge adds
 * the step from k0 - 1 into k0, so that each piece solves only its own samples and any split gives
 * the one run's bits.
 * Then the load cases and spectrum rows, the limiting load diagram from the geometry (Fr = 0,
 * Fa >= 0: the largest M with p_max = p_lim, bisection on M with the solver) and the checks:
 *   raceway_pressure   p_max(fs x load) <= p_lim (4000 MPa, ISO 76:2006's roller basis, or the
 *                      given pressure-limit), shown as the safety on the load fs (p_lim / p_max)^2
 *                      against fs (line contact: the line load grows as p^2);
 *   raceway_case_depth the hardening depth the line contact's subsurface shear needs <= the given
 *                      case depth (roller.h sl_roller_case_check: the ball raceway's case-core rule
 *                      on the Tresca shear under a line contact) at each row's governing slice, the
 *                      largest line load of the row at fs x load over every sample, spectrum row
 *                      and load case (p0 and b both grow with it, so does the depth); the row that
 *                      needs the deepest case decides; not verified without case-depth and
 *                      core-strength;
 *   raceway_truncation the roller's loaded length plus its axial play within the raceway's usable
 *                      width (<row> raceway-width, axial-play: given or the width less the roller
 *                      length, the roller's ends free to reach the raceway's edges), at fs x load:
 *                      2 a + e <= W, a the reach of the outermost loaded slice from the roller's
 *                      centre (sl_roller_reach, every roller of the row) at the row's largest line
 *                      load or the governing point, whichever reaches further; past it the
 *                      raceway's edge cuts the contact (ISO 281:2007's Lwe is the contact's length
 *                      where it is shortest, less chamfers and undercuts) and the edge stress of a
 *                      straight roller, its full line load to its end, sits on the raceway's edge:
 *                      the outermost slice's pressure is stated.  The row of the largest (2 a + e) /
 *                      W decides; not verified while a loaded row has no raceway width.
 * With the raceway solved these decide the static verdict; the closed form (C0a / P0 or the
 * maker's curve) stays as a labelled cross-check.  The life from the element loads
 * (ISO/TS 16281's slice method, sl_roller_life) is information beside the closed-form L10.  A
 * design study's variant (sizing.h) runs it too, every sample as in the run, without what only the
 * report draws (the limiting load diagram, the p_max trace keeps one bucket): its figures are the
 * sweep's roller columns (sweep.h). */
#ifndef SL_ROLLER_PASS_H
#define SL_ROLLER_PASS_H

#include <stddef.h>

#include "dutycycle.h"
#include "ringload.h"
#include "roller.h"
#include "roller_result.h"
#include "sizing.h"
#include "sizing_acc.h"
#include "status.h"
#include "trace.h"
#include "xsum.h"

#define SL_ROLLER_PASS_EXACT_PER_BUCKET 2 /* at most this many samples a time bucket: one warm-start chain,
                                             a piece replays the samples before it */
#define SL_ROLLER_PASS_RESTART_BUCKETS 16 /* longer cycles: time buckets between the warm starts' restarts
                                             (a solve from the solver's own start costs several warm ones:
                                             on the 40 t case at 10^4 samples a restart every bucket, 3
                                             samples, took 2.4 x one chain's CPU time; every 16 buckets,
                                             at most 256 restarts a cycle, the same within the noise) */


/* The streaming state of one cycle for one candidate. */
typedef struct sl_roller_stream {
    sl_roller_pass_t *p;
    sl_roller_cycle_t own;
    const sl_dutycycle_t *dc;
    size_t c;
    size_t k_first;                  /* the piece's first sample (0: the whole cycle) */
    double damage[SL_ROLLER_RACEWAYS]; /* the life's damage over samples [0, the piece's end): a replay adds
                                        the steps of the samples before the piece; own.damage at the end */
    double factor;
    int have_warm, have_life_warm;
    sl_raceway_displacement_t warm, life_warm;
    int rate_valid;                  /* rate holds the sample before's damage rate */
    double rate[SL_ROLLER_RACEWAYS];
    sl_raceway_load_t load_before;   /* the sample before's working load */
    double prev_q1;
    /* the split pass of a long cycle (grain > 1, sl_roller_piece_grain) */
    size_t grain;                    /* samples between the chains' restarts; 1: one chain, pieces replay */
    sl_xsum_t damage_sum[SL_ROLLER_RACEWAYS]; /* the damage steps within the piece, exact */
    int head;                        /* the piece begins at a grid point k0 > 0: the join's step into it */
    double head_q1;                  /* q1 at k0, rad */
    sl_raceway_load_t head_load;     /* its working load */
    sl_raceway_displacement_t head_warm; /* its solve at fs x load (the start of the sample before's rate) */
    double head_rate[SL_ROLLER_RACEWAYS]; /* its life rate at the working load */
    int status;
    char message[400];
} sl_roller_stream_t;

/* Start the roller figures of s (a roller <raceway>, a study's variant too): s->roller.  SL_EINVAL when the
 * geometry is refused. */
int sl_roller_pass_begin(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);

/* Start cycle c of n_samples samples, or a piece of it from sample a->k0: a->roller. */
int sl_roller_stream_begin(sl_sizing_stream_t *a, size_t n_samples, sl_diag_t *diag);

/* The grain of a piece's sample range in a cycle of n_samples samples: 1 where the roller pass
 * replays (at most SL_ROLLER_PASS_EXACT_PER_BUCKET samples a time bucket), else the samples of
 * SL_ROLLER_PASS_RESTART_BUCKETS time buckets (trace.h sl_trace_bucket_samples), the chains'
 * restart grid: a piece's first and end sample multiples of it (the cycle's end aside). */
size_t sl_roller_piece_grain(size_t n_samples);

/* 1 when a piece of r's cycle that begins after its first sample replays the samples before it
 * (sl_roller_stream_replay); 0 for the split pass of a long cycle. */
int sl_roller_stream_replays(const sl_roller_stream_t *r);

/* Sample k of the cycle. */
void sl_roller_stream_sample(sl_roller_stream_t *r, const sl_ringload_sample_t *x, size_t k);

/* Sample k < the piece's first, replayed: its solves (the warm starts, the life's rates) and its
 * step of the life's damage sum, nothing else (no maximum, count or trace). */
void sl_roller_stream_replay(sl_roller_stream_t *r, const sl_ringload_sample_t *x, size_t k);

/* The figures of b (the piece that follows a's samples) joined onto a's as one stream makes them:
 * counts added, the largest utilisation with its sample (of equal ones the earlier), the p_max
 * trace, the most evaluations; the damage is b's (its sum runs from the cycle's first sample); the
 * split pass: the step into b's first sample added (one solve where a's last rate is not held), the
 * exact sums merged.  A failure of b becomes a's. */
void sl_roller_stream_join(sl_roller_stream_t *a, const sl_roller_stream_t *b);

/* End the cycle: the figures moved into p->cycle[c]; the first failure of a solve, with its sample. */
int sl_roller_stream_end(sl_roller_stream_t *r, const char *bearing, sl_diag_t *diag);

void sl_roller_stream_free(sl_roller_stream_t *r);

/* Cycle c's figures (sl_roller_stream_end's) move from one candidate's pass to another's over the
 * same bearing (a merge ends its pieces over candidates other than the states'); to == from: none. */
void sl_roller_pass_take_cycle(sl_roller_pass_t *to, sl_roller_pass_t *from, size_t c);

/* After every other check of s: the load cases and spectrum rows, the limiting diagram, the
 * life, the raceway checks; the closed-form static checks become cross-checks. */
int sl_roller_pass_finish(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);

void sl_roller_pass_free(sl_roller_pass_t *p);

#endif
