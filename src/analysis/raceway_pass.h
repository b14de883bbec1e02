/* SPDX-License-Identifier: Apache-2.0 */
/* raceway_pass.h — the raceway load distribution (bearing/raceway.h) of a candidate bearing
 * with <raceway> geometry, over the duty.  Every static check of the raceway is made at the
 * load its rule states: the required safety fs times the ring load (the duty's application
 * factor for the cycles and spectrum rows, a load case's fstat for the case), Fr and M as the
 * vectors they are in the ring plane (Fr split along and across the side M presses down, from
 * lambda1, lambda2, lambda4, lambda5).  In the streaming pass of each cycle one solve per
 * sample at fs x its load (warm-started from the samples before), the governing sample
 * (largest p_max) with its element loads, p_max(t) at fs x load as a decimated trace, the
 * largest edge reach, the case-core check at the governing contact; the life from the element
 * loads at the working load (a second solve where the ring turns, fs > 1 only); then the load
 * cases and spectrum rows, the static limiting load diagram from the geometry and the checks:
 *   raceway_pressure   p_max(fs x load) <= p_lim; shown as the safety on the load
 *                      fs (p_lim / p_max)^3 against fs (ISO 76's basis: p0 grows as Q^(1/3));
 *   raceway_truncation the ellipse's end (contact angle + its half-angle on the ball) inside
 *                      the raceway edge at fs x load, where an edge is given;
 *   raceway_case_depth the hardening depth the subsurface shear at fs x load needs <= the given
 *                      case depth, where the case depth and the core strength are given.
 * With the raceway given these decide the static verdict; the closed form (C0a / P0 or the
 * maker's curve) stays as a labelled cross-check (sl_check_t.cross_check) outside the verdict.
 * The life from the element loads (ISO/TS 16281 style, sl_raceway_life) is information beside
 * the closed-form L10; it never drives the verdict, and a design study's variant (sizing.h,
 * study) leaves it out (NAN).
 * Memory per cycle does not depend on the number of samples. */
#ifndef SL_RACEWAY_PASS_H
#define SL_RACEWAY_PASS_H

#include <stddef.h>

#include "dutycycle.h"
#include "raceway.h"
#include "raceway_result.h"
#include "ring.h"
#include "ringload.h"
#include "sizing.h"
#include "sizing_acc.h"
#include "status.h"
#include "trace.h"
#include "xsum.h"

/* A chain of warm-started solves along a cycle's samples: the last three displacements and
 * their times (the start of the next: the parabola through them). */
typedef struct {
    int have;                        /* solves kept (0..3) */
    sl_raceway_displacement_t warm;  /* the last solve's displacement */
    sl_raceway_displacement_t before, before2; /* and the two before it */
    double t_warm, t_before, t_before2; /* their times, s */
    size_t k_warm;                   /* the last solve's sample */
} sl_raceway_chain_t;

/* A time bucket's samples held for the bucketed static checks (raceway_pass.c). */
struct sl_raceway_held;
/* A study's cycle held to its end (raceway_pass.c: the cache of a study's cycles). */
struct sl_raceway_hold;
/* The loads of a bucketed cycle seen before and their figures (raceway_pass.c: SL_RACEWAY_PASS_KNOWN). */
struct sl_raceway_known;
#define SL_RACEWAY_PASS_DEFERRED 4       /* buckets held back until the cycle's end, per candidate */
/* A range of at most this many held samples whose bound reaches the maxima is screened sample by
 * sample from its solved sample's metric (raceway_pass.c held_samples) instead of bisected: on a
 * noisy history (a measured ring's) the spread of a range's loads finds no radius, while one
 * sample's own load, a step or a few from the solved one, mostly does, its bound within some 0.3 %
 * of its solve (measured on measured_h5gen --synthetic-nonrep). */
#define SL_RACEWAY_PASS_PER_SAMPLE 64

/* The flexible rings' candidates (issue 27): load points of the rigid screen to solve again on the
 * flexible rings, at most SL_RACEWAY_PASS_CANDIDATES (raceway_pass.c: a cycle's by phase and sixteenth
 * of the cycle, the pass's by utilisation). */
typedef struct {
    int n;
    sl_raceway_point_t point[SL_RACEWAY_PASS_CANDIDATES];
} sl_raceway_candidates_t;

/* The pass's running state of a candidate (sl_raceway_pass_t.acc, owned; raceway_result.h holds what it
 * gives): with a <structure>, each cycle's candidates as its stream ends (sl_raceway_stream_end) and the
 * pass's, chosen among them, the spectrum rows and the load cases by sl_raceway_pass_finish, which
 * sl_raceway_pass_flexible solves again.  No presenter reads it (tests/test_layers.py). */
typedef struct sl_raceway_pass_acc {
    int collect;                     /* a <structure> is given: the candidates are kept */
    sl_raceway_candidates_t *cycle;  /* collect: one per cycle of the duty (n_cycles), else NULL */
    sl_raceway_candidates_t pass;    /* the SL_RACEWAY_PASS_CANDIDATES largest utilisations over the duty */
} sl_raceway_pass_acc_t;

/* The streaming state of one cycle for one candidate. */
typedef struct sl_raceway_stream {
    sl_raceway_pass_t *p;
    sl_raceway_cycle_t *cy;          /* &own: the piece's figures, moved into p->cycle[c] at the cycle's end */
    sl_raceway_cycle_t own;
    sl_raceway_candidates_t candidates; /* with a <structure>: the piece's largest p_max of each phase and
                                        sixteenth of the cycle, the SL_RACEWAY_PASS_CANDIDATES largest of them
                                        (among the solved samples of a bucketed cycle); p->acc->cycle[c] at the
                                        cycle's end */
    double damage[8];                /* the life's damage over samples [0, the piece's end): a piece adds the
                                        steps of the samples before it as it replays them (in the order of one
                                        stream: the same bits whatever the split); cy->damage at the end */
    const sl_dutycycle_t *dc;
    size_t c;
    size_t k_first;                  /* the piece's first sample (0: the whole cycle) */
    double factor;                   /* the application factor fs: every sample is solved at fs x its load */
    double frame[2];                 /* the sample being considered: its load frame (direction, q1) */
    int direction_known;             /* 0: a measured Fa, Fr, M (no lambda): M taken at the boom's side */
    sl_raceway_chain_t chain;        /* the solves at fs x load, every sample */
    int with_life;                   /* the life from the element loads (not in a study: sizing.h) */
    sl_raceway_load_t load_before;   /* the previous sample's working load (its life rate, on demand) */
    double t_before_sample;          /* and its time, s */
    sl_raceway_chain_t life_chain;   /* fs > 1: the solves at the working load (where the ring turns) */
    int rate_valid;
    double rate[8];                  /* 1 / life of each raceway at the previous sample */
    double prev_q1;
    /* the life by time buckets (more than SL_RACEWAY_PASS_EXACT_PER_BUCKET samples a bucket) */
    size_t n_samples, per_bucket;    /* the cycle's samples; samples a bucket (SL_TRACE_BUCKETS of them) */
    int bucketed;                    /* 1: the life and the static checks by bucket */
    size_t node_k;                   /* the open bucket's first sample (its node) */
    sl_raceway_load_t node_load;     /* its working load */
    int node_rate_valid;
    double node_rate[8];             /* its life rate, when solved */
    double roll, roll_late;          /* the bucket's rolling sum |dq1| and its share weighted toward the next node */
    sl_xsum_t damage_sum[8];         /* bucketed: the closed buckets' damage, exact (the sum of any split is the
                                        one run's); cy->damage at the end */
    int head;                        /* bucketed, k_first > 0: the piece's first sample is held for the join (the
                                        step into it and the close of the bucket before: bucket_life) */
    double head_q1;                  /* its q1, rad */
    sl_raceway_load_t head_load;     /* its working load */
    struct sl_raceway_held *held;    /* the bucket being filled */
    struct sl_raceway_held *deferred[SL_RACEWAY_PASS_DEFERRED]; /* buckets whose bound reached the maxima so far */
    int n_deferred;
    struct sl_raceway_held *spare[SL_RACEWAY_PASS_DEFERRED]; /* empty ones */
    int n_spare;
    struct sl_raceway_known *known;  /* bucketed: the loads solved or bounded so far in this stream (NULL: none yet) */
    struct sl_raceway_cells *cells;  /* bucketed: the cells of load space bounded so far (NULL: none yet) */
    size_t k;
    int want;                        /* sl_sizing_acc_t.raceway_want (SL_SIZING_RACEWAY_ALL when it cannot apply) */
    struct sl_raceway_hold *hold;    /* a study's cycle: its samples held, solved at its end unless cached */
    int screened;                    /* its held samples went through the screen (hold_solve_screened) */
    int stopped;                     /* SL_SIZING_RACEWAY_VERDICT and the truncation failed: later samples left out */
    int status;
    char message[400];
} sl_raceway_stream_t;

/* At most this many samples a time bucket (SL_TRACE_BUCKETS to a cycle) and every sample's
 * working load is solved for the life, as the static checks at fs x load; above it the life is
 * integrated per bucket from the solves at its ends (raceway_pass.c bucket_life). */
#define SL_RACEWAY_PASS_EXACT_PER_BUCKET 2

/* A bucketed cycle solves every held sample from the solver's own start, so a sample's figures are a
 * function of its working load alone (bit for bit), and keeps, for up to 3/4 of SL_RACEWAY_PASS_KNOWN
 * distinct working loads of its stream, that solve's figures, the life rate of a node, and the
 * bound of a range the load was dismissed in: a load seen before is not solved again, and a sample
 * whose load is known below the maxima so far (or equal to one, later than its sample: of equal
 * values the earlier governs) needs no solve and no bound, nor does a range of them.  What a piece
 * keeps changes only what it solves, never a figure, so the split stays bit for bit (the table is
 * each stream's own, a piece starts with none); a history that repeats itself bit for bit (a
 * synthetic one, a measured cycle looped) is solved about once a period. */
#define SL_RACEWAY_PASS_KNOWN 16384 /* a power of two (the index is the hash's low bits) */

/* Cells of load space (issue 25): a bucketed cycle's held sample whose working load lies in a cell
 * whose bound (sl_raceway_box_bound at fs x the cell, one solve at its centre and one metric for
 * the whole cell) is below the maxima so far of p_max and the reach is dismissed by a lookup and
 * two compares, before the time buckets' screens; a sample in a cell that could govern goes to them.
 * The cells are a grid of Fa, Fr (along), M and Fr across (a zero Fr across its own value) at the
 * bearing's load scale, the contact load at the pressure limit on every ball (F0 = Z Qlim sin a0, Qlim
 * = (p_lim / p_coef)^3, Hertz): dFa = F0 / L, dFr = dFa tan(a0) / 2, dM = dFa Dpw / 4 (equal steps of
 * DG03's Qmax, sl_raceway_dg03_qmax), L = SL_RACEWAY_PASS_CELL_DIVISIONS; where a cell's bound reaches
 * the maxima, the cell of half its side, down to SL_RACEWAY_PASS_CELL_LEVELS levels (the level that
 * dismissed the last sample tried first).  A cell's bound is valid for its whole box whatever solve
 * its centre starts from (the centre of the cell above it: fewer iterations), the maxima only rise: a
 * dismissed sample is below the cycle's maxima, and every figure is still a solved sample's own.
 * Each stream keeps SL_RACEWAY_PASS_CELLS cells at most, 108 bytes each with its tag and centre (7.1 MB;
 * what a lookup reads in one cache line, the centre, read as a cell below it is made, apart), whatever
 * the length: a cell lies in one of the SL_RACEWAY_PASS_CELL_WINDOW slots from its hash (a probe reads the
 * slots' tags, a cell only where its tag matches), and a new cell whose window is
 * full takes the place of the window's least used one: LFU with dynamic aging (Arlitt, Cherkasova et al.,
 * "Evaluating content management techniques for Web proxy caches", 2000): a cell's uses are its lookups
 * plus, when made, the uses of the last cell replaced, so that a cell used much but long ago gives way.
 * Measured with 4096 slots on the non-repeating 10^6 history (test_raceway_bucket CASE 0 x), cells bounded
 * for SL4P-700 / SL4P-1600 and CPU: 65536 slots 10087 / 16556 6.9 s; LFU with aging 13288 / 23656 6.6 s;
 * LFU alone 15505 / 24301 6.4 s; LFU halving the window's others at each replacement 14236 / 27034 7.9 s;
 * the window's first 93024 / 71236 19 s; the most used 278960 / 246003 67 s; no new cell once full (the
 * pass before) 2569 / 1722 cells, 525260 / 447322 samples dismissed of 995846 / 995868, 49 s.  A cell dropped is only bounded again when a sample
 * comes back to it: the cells are a cache, the dismissal of a sample never depends on what was kept.  Measured on measured_h5gen --synthetic-nonrep, 10^6 samples, the
 * shipped catalogue's 8 candidates (test_raceway_bucket CASE 0 x prints it): L = 64 and 4 levels
 * dismissed 0 to 99.6 % of the samples by candidate (none for the largest), L = 256 and 5 levels
 * 97.7 to 99.6 %, 9 levels or more 99.6 % for every candidate (the rest: the buckets' solved
 * representatives); 12 levels made 96,000 cells over the 8 candidates, their bounds some 30 % of the
 * run's CPU time, 7.1 us a sample in all against 84 us before. */
#define SL_RACEWAY_PASS_CELL_DIVISIONS 256
#define SL_RACEWAY_PASS_CELL_LEVELS 12
#define SL_RACEWAY_PASS_CELL_DIRECT 16 /* at most this many of a bucket's samples left by the cells: each solved (a
                                         bound of each costs about a solve and mostly reaches the maxima there) */
#define SL_RACEWAY_PASS_CELLS 65536 /* slots, a power of two */
#define SL_RACEWAY_PASS_CELL_WINDOW 8 /* a cell's slots: its hash's and the 7 after it */
/* slots > 0: the cell tables of the streams made from now on have that many slots (to the power of two at or
 * above it, at most SL_RACEWAY_PASS_CELLS: a full table, tests only); 0: SL_RACEWAY_PASS_CELLS.  Process-wide. */
void sl_raceway_pass_set_cell_slots(size_t slots);
/* The cells of a bucketed stream (raceway_pass.c). */
struct sl_raceway_cells;

/* The bucketed life's largest relative difference from every sample's, as measured
 * (test_raceway_bucket: the working cycle at 1e5 and 1e6 samples 5.1e-7, the measured case
 * interpolated to 20 x its rate, 108001 samples, 1.4e-4: its noise between the nodes; the measured
 * record six times over at scaled loads, 32401 samples, 4.2e-4: noise at every sample) and tested on
 * each.  Measured, not proved: the buckets integrate from solves at their ends, and noise between them
 * is seen only through the load spread. */
#define SL_RACEWAY_PASS_LIFE_BOUND 1e-3

/* every_sample = 1: every sample is solved whatever the length of the cycle (the reference the
 * bucketed forms are measured against, tests and measurements only); 0: the default.  Process-wide. */
void sl_raceway_pass_set_every_sample(int every_sample);

/* A design study's cycle of every sample solved (not bucketed, rigid rings, no life, one piece)
 * holds its samples to the cycle's end, then solves them along the chain in their order, as they
 * would have been solved as they came (the same bits), unless the same cycle was solved before on
 * this thread: the same raceway model (byte for byte), application factor, what the study wants
 * of it (sl_sizing_acc_t.raceway_want), the screen on or off (below), cycle, and every sample's time, phase
 * and ring load, bit for bit.
 * Then its figures are that solve's (the pass is a function of those alone: no solve differs),
 * their points named again from this case.  A study's variants that move no load (the duty's
 * years, cycles an hour, the lubricant, a check's limit) solve each candidate's distribution once.
 * The last SL_RACEWAY_PASS_CACHED cycles are kept (about 100 kB each at 2000 samples).
 * sl_raceway_pass_set_study_cache(0): every cycle solved (held and screened as below: the reference;
 * tests and measurements); 1 the default.  Process-wide. */
#define SL_RACEWAY_PASS_CACHED 16
void sl_raceway_pass_set_study_cache(int on);

/* A study's held cycle (above) is screened: its coarse samples (every SL_RACEWAY_PASS_SCREEN_STRIDE-th,
 * the first and last of the cycle and of each phase) are solved first along their own chain, then the
 * samples between two coarse ones only where they may hold the largest p_max or (while the reach is
 * wanted, with an edge) the largest reach: each solved sample's figure over its closed-form bound
 * (sl_raceway_bound at fs x load, which follows the load sample by sample) is smooth along a phase, so
 * an interval is left out when that ratio at both its ends agrees within half of its margin and the
 * larger ratio times the interval's largest bound, widened by the margin, stays below the maximum
 * solved so far (the intervals refined in decreasing estimate, the maxima rising as they go).  On the
 * working cycle, every candidate, an interior sample's ratio exceeds the larger of its ends' by at most
 * 0.09 % for p_max and 0.5 % for the reach over a stride (3.7 % and 1.5 % at twice it, across a change
 * of the load's kind): a fiftieth and a quarter of the margins.  The governing
 * samples are then solved as every sample is, from a start its solved neighbours give (raceway_pass.c
 * screen_start: a parabola through them): the figures differ from
 * every sample's by the chain's rounding alone, at most SL_RACEWAY_PASS_SCREEN_BOUND relative
 * (test_study_screen: variants against their full runs), the verdicts and the choice the same.  The
 * study's one-bucket p_max trace holds the solved samples.  sl_raceway_pass_set_study_screen(0): every
 * held sample solved along the chain (bit for bit the unheld pass); 1 the default.  Process-wide. */
#define SL_RACEWAY_PASS_SCREEN_STRIDE 8
#define SL_RACEWAY_PASS_SCREEN_MARGIN 0.05       /* of p_max */
#define SL_RACEWAY_PASS_SCREEN_REACH_MARGIN 0.02 /* of the reach (its range over a cycle is narrower) */
#define SL_RACEWAY_PASS_SCREEN_BOUND 1e-9
void sl_raceway_pass_set_study_screen(int on);

/* The cycles kept for studies on this thread (sl_raceway_pass_set_study_cache) released. */
void sl_raceway_pass_cache_clear(void);

/* The cycles of this thread whose figures were those of a cycle solved before, so far. */
size_t sl_raceway_pass_cache_hits(void);

/* The ring load of a sample as the distribution takes it: Fa signed, |Fr| split along (fr) and
 * across (fr_t) the side M presses down by the directions of lambda1, lambda2 and lambda4,
 * lambda5 (ringload.h); Fr along that side when either vector of lambda is zero (no moment, or
 * a history that gives no directions). */
void sl_raceway_pass_ring_load(double fa, double fr, double m, const double lambda[5], sl_raceway_load_t *load);

/* Where that load frame (raceway.h: psi = 0 the side M presses down, Fr's direction without a
 * moment) lies in the machine, for the flexible rings' structures that stay with their frames
 * (ring.h sl_ring_frame_angle): frame[0] its angle from the boom's side (the upper carriage's +y,
 * eta: its bodies' forward axis, README), counter-clockwise seen from above, in (-pi, pi];
 * frame[1] = q1, rad.  lambda is in the undercarriage's Oxyz (ringload.h), the upper carriage
 * turned on it by q1 about +z: frame[0] = (the side's angle from Oxyz's x) - q1 - 90 deg; 0
 * without a moment and a radial force. */
void sl_raceway_pass_load_frame(const double lambda[5], double q1, double frame[2]);

/* The same load times factor. */
sl_raceway_load_t sl_raceway_pass_factored(const sl_raceway_load_t *load, double factor);

/* A check's governing point as the raceway's and the roller's passes hold it: its source, its
 * sample when it is one, its working ring load (Fr along and across, N; M, N m) and the factor. */
typedef struct {
    const char *source;
    int at_sample;
    size_t cycle, phase, sample;
    double time;
    double fa, fr, fr_t, m, factor;
} sl_raceway_pass_governing_t;

/* The governing point of check c (c may be NULL: nothing): where (its sample or its source), the
 * source, the load with |Fr| = hypot(fr, fr_t), and the factor. */
void sl_raceway_pass_governed_by(sl_check_t *c, const sl_dutycycle_t *dc, const sl_raceway_pass_governing_t *g);

/* Start the raceway figures of s (begun, bearing with has_raceway): s->raceway.  SL_EINVAL when
 * the geometry is refused (the message names the bearing). */
int sl_raceway_pass_begin(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);

/* Start cycle c (of the duty) of n_samples samples, or a piece of it from sample a->k0: a->raceway. */
int sl_raceway_stream_begin(sl_sizing_stream_t *a, size_t n_samples, sl_diag_t *diag);

/* 1 when the pass over a cycle of n_samples samples solves every sample (at most
 * SL_RACEWAY_PASS_EXACT_PER_BUCKET a time bucket, or every_sample): a piece of it replays the
 * samples before it (sl_raceway_stream_replay).  0: the bucketed pass (longer cycles), which
 * splits bit for bit on the time-bucket grid (trace.h: ceil(n / SL_TRACE_BUCKETS) samples a
 * bucket) without replaying: each bucket's representative is solved from the solver's own start
 * and so is every other sample solved (SL_RACEWAY_PASS_KNOWN), a sample left unsolved is bounded
 * below the maxima so far, the life's nodes are solved from the solver's own start and its damage
 * summed exactly (xsum.h); a piece
 * there begins and ends on that grid (sl_raceway_piece_grain) and each solves only its own. */
int sl_raceway_pass_splits(size_t n_samples);

/* The grain of a piece's sample range in a cycle of n_samples samples: 1 where the pass replays,
 * the time bucket's samples where it goes by bucket (a piece's first and end sample multiples of
 * it, the cycle's end aside). */
size_t sl_raceway_piece_grain(size_t n_samples);

/* 1 when a piece of r's cycle that begins after its first sample replays the samples before
 * (sl_raceway_stream_replay); 0 for the bucketed pass. */
int sl_raceway_stream_replays(const sl_raceway_stream_t *r);

/* The piece's samples are all given: the bucketed pass solves its held-back buckets against the
 * piece's maxima (a no-op otherwise, and when called again). */
void sl_raceway_stream_pause(sl_raceway_stream_t *r);

/* Sample k (0-based, of the duty's samples of the cycle). */
void sl_raceway_stream_sample(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k);

/* Sample k < the piece's first, replayed (not in the bucketed pass): its solves (the warm-start chain, the life's rates) and
 * its step of the life's damage sum, nothing else (no maximum, count or trace).  A piece that
 * begins at k0 > 0 is given every sample of the cycle before k0 this way, so that each of its
 * solves starts from the bits the whole cycle's pass starts it from and its damage sum goes on
 * from the same partial sum (a split pass only: sl_raceway_pass_splits). */
void sl_raceway_stream_replay(sl_raceway_stream_t *r, const sl_ringload_sample_t *x, size_t k);

/* The figures of b (the piece that follows a's samples, from sample b->k_first) joined onto a's,
 * as one stream over both makes them: counts added, the largest p_max and reach with their
 * sample (of equal ones the earlier), the p_max trace; the damage is b's (its sum runs from the
 * cycle's first sample); bucketed: the bucket a's samples leave open closed at b's first sample
 * (one or two solves), the damage sums added exactly.  A failure of b becomes a's. */
void sl_raceway_stream_join(sl_raceway_stream_t *a, const sl_raceway_stream_t *b);

/* The source text of a cycle's sample point (its cycle, phase and time), as the pass writes it. */
void sl_raceway_point_name(sl_raceway_point_t *pt, const sl_dutycycle_t *dc);

/* End the cycle (the stream holds every sample of it, joined): the governing element loads and
 * the case check, the figures moved into p->cycle[c]; the first failure of a solve, with its sample. */
int sl_raceway_stream_end(sl_raceway_stream_t *r, const char *bearing, sl_diag_t *diag);

void sl_raceway_stream_free(sl_raceway_stream_t *r);

/* Cycle c's figures (sl_raceway_stream_end's) move from one candidate's pass to another's over the
 * same bearing (a merge ends its pieces over candidates other than the states'); to == from: none. */
void sl_raceway_pass_take_cycle(sl_raceway_pass_t *to, sl_raceway_pass_t *from, size_t c);

/* After every other check of s: the load cases and spectrum rows, the limiting diagram, the
 * life, the raceway checks; the closed-form static checks become cross-checks and s->pass
 * is taken again without them. */
int sl_raceway_pass_finish(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);

void sl_raceway_pass_free(sl_raceway_pass_t *p);

/* With the bearing's <structure>: the rigid screen's candidates (the SL_RACEWAY_PASS_CANDIDATES
 * largest utilisations: each cycle's largest p_max of each phase and sixteenth, spectrum rows,
 * load cases) and
 * the rigid truncation point solved again on the flexible rings (ring.h); pressure and peak become
 * the candidates governing there (a structure may move them: a note names both points), the
 * truncation point the largest reach among them, the case-core check redone at peak, the check
 * structure_deflection added (checks.h; not verified without the maker's permissible deflection).  Called by
 * sl_raceway_pass_finish before the raceway's checks; a no-op without a structure.  A point the
 * rigid screen ranks below the candidates is not re-solved. */
int sl_raceway_pass_flexible(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag);

/* The fixing bolts' working force on the flexible rings of the bearing's <structure> (ring.h
 * sl_ring_bolt_forces): a bolt circle whose ring is level 1 (a beam on its structure) takes the
 * most loaded bolt's force from the flexible solution at a load (fa, fr along the pressed side, m);
 * a structure that varies around is turned through SL_FLEXIBLE_BOLT_TURNS orientations to the load,
 * both rings' together, and the largest force is taken (the bolts' governing samples keep no
 * direction: the bound).  A circle on a rigid or condensed ring keeps the rigid ring's 4 M / (n Db) -
 * Fa / n (a condensed matrix's bolt block, ring.h, is slewlife distribution's; the run's notes say so). */
#define SL_FLEXIBLE_BOLT_TURNS 12

/* A candidate's flexible rings, made once and kept with its raceway pass (sl_raceway_pass_t.rings)
 * until the sizing is freed, never written to a state (a state's reader makes them again when it
 * needs them): the structure's rings with their matrices read and prepared once (ring.h
 * sl_ring_prep_t), and, where a bolt circle is on a level-1 ring, the models at the bolts'
 * SL_FLEXIBLE_BOLT_TURNS orientations and each circle's bolt maps.  The raceway's flexible points
 * (sl_raceway_pass_flexible), the static bolt check (sl_flexible_bolts_*) and the bolts' fatigue
 * grid of every cycle and piece (sl_flexible_fatigue_*) read the same ones.  A model is a function
 * of the structure and its turn alone (ring.h: the prepared models are fresh ones bit for bit, in
 * any order; the prepared rings' last compliance, their one mutable part, changes no bit), so the
 * sharing changes no figure.  Each part is made when first asked for; a part that fails is not
 * kept (the next caller makes it again and meets the same failure). */
typedef struct sl_flexible_rings {
    sl_ring_t *rings;                /* the structure's rings, their matrices read */
    const sl_ring_structure_t *structure; /* the bearing's, which they were read from (sl_ring_structure_close
                                        frees them and the matrices read) */
    sl_ring_prep_t prep;             /* prepared once for every turn (ring.h) */
    int prepared;
    int bolts_made;                  /* 1: the bolts' part below is made */
    int on[2];                       /* circle k (0: the first <bolts>, 1: bolts2) from the flexible rings */
    int ring[2];                     /* its ring (inner 0, outer 1) */
    int count[2];
    double circle[2];                /* Db, m */
    int level2[2];                   /* circle k is on a condensed ring (level 2) */
    int block[2];                    /* ... whose bolt block has its count of bolts: its forces from the block
                                        (ring.h sl_ring_condensed_bolt_forces, linear in the balls' forces) */
    int turns;                       /* orientations of the structure (1: the same all round) */
    sl_ring_model_t model[SL_FLEXIBLE_BOLT_TURNS]; /* the models at the turns (newton_max 0: ring.h's own) */
    double angle[SL_FLEXIBLE_BOLT_TURNS][2];
    int mapped[2];                   /* circle k's maps made */
    sl_ring_bolt_map_t map[2][SL_FLEXIBLE_BOLT_TURNS]; /* circle k's bolt forces at each turn as a map of the
                                                         balls' forces (ring.h), SL_FLEXIBLE_FATIGUE_POINTS */
} sl_flexible_rings_t;

/* s's flexible rings (s->raceway with a <structure>), the rings read and prepared on the first call.
 * SL_EINVAL (a bad structure), SL_ENOMEM. */
int sl_flexible_rings_get(const sl_sizing_t *s, sl_flexible_rings_t **rings, sl_diag_t *diag);
/* Freed with the raceway pass (sl_raceway_pass_free); NULL: nothing. */
void sl_flexible_rings_free(sl_flexible_rings_t *fr);

/* The static check's use of the candidate's flexible rings (sl_flexible_rings_t: the orientation models
 * are the candidate's, shared) and its governing loads. */
typedef struct {
    sl_flexible_rings_t *fr;         /* the candidate's rings (not owned); NULL when no circle is on them */
    int on[2];                       /* circle k from the flexible rings (fr's) */
    int turns;                       /* fr's */
    int rows;                        /* the caller's: 1 while the spectra's rows are taken */
    /* circle k's governing load: the largest factor x force so far (sl_flexible_bolts_force) */
    double top[2], top_factor[2];
    sl_raceway_load_t top_load[2];
    int top_turn[2];
} sl_flexible_bolts_t;

/* Open the flexible bolts of s's bearing: fb->on[] 0 for both (and SL_OK) without a <structure> or
 * <raceway>, or when no bolted ring is level 1.  SL_EINVAL (a bad structure), SL_ENOMEM. */
int sl_flexible_bolts_open(const sl_sizing_t *s, sl_flexible_bolts_t *fb, sl_diag_t *diag);

/* The most loaded bolt's working force of circle k at the ring load (N, tension > 0), the largest
 * over the orientations; factor (the load's required safety) only ranks the governing load for
 * sl_flexible_bolts_lift_off.  SL_EINTERNAL when the equilibrium is not found. */
int sl_flexible_bolts_force(sl_flexible_bolts_t *fb, const sl_sizing_t *s, int k, double fa, double fr, double m,
                            double factor, double *force, sl_diag_t *diag);

/* Where circle k's mounting face lifts (ring.h sl_ring_lift_off) at its governing load times its
 * factor, against the opening force f_open.  Where the linear solution opens the face, the face is
 * iterated as a support in compression only (ring.h sl_ring_bolt_forces_open, phi the bolts' load
 * factor Phi) and the lift-off is that solution's: the bolts' forces redistributed.  A circle on a
 * level-2 ring's bolt block lifts at its bolts (ring.h sl_ring_condensed_lift_off): the block's forces
 * are linear, so an open face is found and said, its redistribution not iterated (lift->block). */
typedef struct {
    double arc, span;                /* rad: the lifted part of the circumference, its longest run */
    double centre;                   /* rad from the pressed side (the load frame): the most loaded bolt */
    double force;                    /* N, factored: the most loaded bolt's (redistributed when iterated) */
    double force_linear;             /* N, factored: the same from the linear support */
    int iterated;                    /* 1: the face opened and was iterated in compression only */
    int iterations;                  /* its active-set passes */
    int block;                       /* 1: a level-2 ring's bolt block (ring.h sl_ring_condensed_lift_off): the
                                        FE model's linear statics, an open face's redistribution not verified */
} sl_flexible_lift_t;

/* SL_EINVAL without a governing load, SL_EINTERNAL when the open face finds no equilibrium. */
int sl_flexible_bolts_lift_off(const sl_flexible_bolts_t *fb, const sl_sizing_t *s, int k, double f_open, double phi,
                               sl_flexible_lift_t *lift, sl_diag_t *diag);
void sl_flexible_bolts_close(const sl_sizing_t *s, sl_flexible_bolts_t *fb);

/* The bolts' fatigue on the flexible rings (issue 27): the most loaded bolt's working force of a
 * circle on a level-1 ring as a function of the ring load, for the bolt stress history of the
 * cycles.  The structure is linear, the balls' contacts are not (the load zone, the contact
 * angles): the force is solved exactly (sl_flexible_bolts_force's envelope over the orientations)
 * at the nodes of a grid of load levels, Fa, Fr and M at the spacings
 *   dFa = dFr = C0a / L, dM = C0a Dpw / (4 L), L = SL_FLEXIBLE_FATIGUE_LEVELS
 * (the bearing's own load scale: the load zone and the contacts change with the loads relative to
 * the rating, not with the bolts' size), nodes solved when a
 * sample first needs them, and interpolated linearly in each of Fa, Fr and M in between (no ratio
 * of one load applied to others).  A node whose Newton stalls (ring.h sl_ring_solve) below a residual of
 * SL_FLEXIBLE_FATIGUE_RESIDUAL of its load is taken (counted: its forces err by about that fraction of
 * the load, far below the interpolation's).  Where the linear solution opens the mounting face at a node
 * (with VDI 2230 data: a bolt beyond (FM,min - FZ) / (1 - Phi), R5) the node is the open face's
 * non-linear solution (ring.h sl_ring_bolt_forces_open) at that load.  Interpolation error: zero
 * where the force is linear in the loads (the rigid ring's limit is reproduced to rounding); else
 * bounded by the second differences over a cell (tests/test_boltfat.c measures it at the cells'
 * centres).  The grid's nodes are the stream's own (no state shared between pieces); its rings, models
 * and bolt maps are the candidate's (sl_flexible_rings_t: made once for every stream and the static
 * check), each solve on a copy of the turn's model capped as below.  A node's bolt force at each
 * turn comes from the turn's bolt map (ring.h sl_ring_bolt_map_t: the same forces as the static
 * check's sl_ring_prep_bolt_forces to rounding, 1e-12 in tests/test_ring.c), the full forces all
 * round only where the face may open; its Newton stops after SL_FLEXIBLE_FATIGUE_NEWTON steps (a
 * solve stalled at the rounding, residual 1e-10 .. 1e-7, is taken there: its forces err by about
 * that fraction of the load).  On cases/excavator-soft-sector.xml the figures are the same to the
 * last printed digit as the direct solves'. */
#define SL_FLEXIBLE_FATIGUE_LEVELS 64      /* the grid's spacing: C0a / 64 in Fa and Fr, C0a Dpw / 256 in M */
#define SL_FLEXIBLE_FATIGUE_POINTS 1440   /* the bolts' circle resolved as the static check's */
#define SL_FLEXIBLE_FATIGUE_RESIDUAL 1e-4  /* a stalled node's largest residual taken */
#define SL_FLEXIBLE_FATIGUE_NEWTON 20      /* a node's Newton iterations at most (ring.h newton_max): a converging
                                              solve takes 4 .. 15 here, one stalled at the rounding 200 */
/* The grid's cost is its node solves (soft sector: 50 nodes x 12 turns, 2911 Newton iterations, two
 * thirds of their time in each iteration's Cholesky factor of the Z x Z system and its solves, ring.c).
 * Warm starts do not pay there (measured on that case at load factor 1, a local build, not kept): from the
 * last solve of the same turn at a neighbouring node 3873 iterations, from the node's previous turn 2837:
 * ring.h's own start, the rigid solution at the node's load, is as good. */
typedef struct {
    int i, j, l;                     /* the node: Fa = i dFa, Fr = j dFr, M = l dM */
    int used;
    int lifted;                      /* 1: the face opens there (the open face's solution) */
    double force;                    /* N, the most loaded bolt's working force there */
} sl_flexible_node_t;
typedef struct sl_flexible_fatigue {
    sl_flexible_bolts_t fb;          /* the candidate's flexible rings of both circles (sl_flexible_bolts_open) and
                                        their maps (sl_flexible_rings_t) */
    int on[2];                       /* circle k's fatigue from the grid */
    double step[2][3];               /* circle k's spacings dFa, dFr (N), dM (N m) */
    double f_open[2], phi[2];        /* the opening force (INFINITY: not known) and Phi */
    sl_flexible_node_t *node[2];     /* open addressing on (i, j, l) */
    size_t cap[2], n[2];
    int lifted[2];                   /* nodes where the face opened */
    int stalled[2];                  /* node solves taken at a stalled residual, and its largest */
    double residual[2];
    int opened[2];                   /* circle k's open-face workspace made (on the first node that opens) */
    sl_ring_open_ws_t open[2];       /* ... its ring's load-independent part (ring.h), for every node and turn */
} sl_flexible_fatigue_t;

/* Open the grids of s's bolt circles (fa->on[] 0 for both, SL_OK, when no circle's bolts are on
 * the flexible rings).  SL_EINVAL, SL_ENOMEM. */
int sl_flexible_fatigue_open(const sl_sizing_t *s, sl_flexible_fatigue_t *fa, sl_diag_t *diag);
/* The most loaded bolt's working force (N) of circle k at the ring load (fa, fr, m >= 0), from
 * the grid; *opened 1 when a node it used opens the face.  SL_EINTERNAL when a node's equilibrium
 * is not found, SL_ENOMEM. */
int sl_flexible_fatigue_force(sl_flexible_fatigue_t *fa, const sl_sizing_t *s, int k, double fa_, double fr,
                              double m, double *force, int *opened, sl_diag_t *diag);
/* The node's force solved directly (no grid): for the tests and the grid itself. */
int sl_flexible_fatigue_solve(sl_flexible_fatigue_t *fa, const sl_sizing_t *s, int k, double fa_, double fr,
                              double m, double *force, int *lifted, sl_diag_t *diag);
void sl_flexible_fatigue_close(const sl_sizing_t *s, sl_flexible_fatigue_t *fa);

#endif
