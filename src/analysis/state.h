/* SPDX-License-Identifier: Apache-2.0 */
/* state.h — the analysis state of a run, or of a piece of one, in a file; and the merge of
 * such states into the figures of one run.
 *
 * A state holds, per cycle it covers, the paused pass over a piece of that cycle's samples
 * (analysis.h sl_analysis_piece_t): peaks, decimated traces on the whole cycle's bucket grid,
 * static-diagram points, the turning points of M, the open points of every rainflow counter,
 * per candidate the sizing accumulators (exact sums, extremes, film picks), per structural
 * detail its damage count.  Nothing grows with the samples beyond what those accumulators
 * already keep (the turning points of M, beyond 2^20 of them in a temporary file: turning.h,
 * and the counters' residues).
 *
 * Format (version 8): fields, never records.  Every number is written on its own, little-endian
 * whatever the machine: an unsigned integer or a count as 8 bytes, a double as the 8 bytes of
 * its IEEE 754 bits, an exact sum (xsum.h) with its carries propagated as its special part and
 * its non-zero digits (index and value), so that two runs of one piece write the same bytes.
 * The file: the magic "SLEWLIFE-STATE\n\0", the version (4 bytes), the case's path and SHA-256,
 * the machine's name and operating hours, the SHA-256 of every other file the case read (the
 * catalogue, the measured histories; a history a piece opened light, measured.h, by the
 * SHA-256 of the rows its piece read, with their first and end row), the counts of cycles, candidates and details, the
 * pieces' directory (cycle, first and end sample of each), then per piece only what the merge
 * needs of its accumulators, "END\n" and the SHA-256 of every byte before it (a damaged or cut
 * state is refused, never read).  Every value read back is checked as if a user had given it:
 * counts against their arrays, sample and phase indices against the cycle, doubles finite (or
 * the infinities an extreme starts from), sizes against the case; a state that fails any
 * check is "truncated or damaged".  Versions 2 (raw records), 3 (every history by the digest
 * of its file, and no raceway pass), 4 (no candidates of the flexible rings), 5 (no load frame of
 * a raceway point), 6 (no bucketed raceway pass), 7 (no roller raceway pass) and 8 (no split roller
 * pass of a long cycle) are refused with their own messages.
 *
 * A candidate with a roller <raceway> (roller_pass.h) stores per piece its counts, its governing
 * point (the largest utilisation: the sample, its load, its distribution with every row), its
 * p_max trace and the life's damage sum from the cycle's first sample (a piece replays the
 * samples before it, as the ball pass that does not go by time bucket).  A long cycle (more than
 * 2 x SL_TRACE_BUCKETS samples) splits on a grid of every 16th bucket of the ball pass's (roller_pass.h
 * sl_roller_piece_grain) and replays nothing: it stores too the piece's damage steps as exact
 * sums, its head (the first sample's q1, load, solve and life rate) and its tail (the last
 * sample's rate flag and rate, load and q1), for the merge's step across the join.
 *
 * A candidate with <raceway> (raceway_pass.h) stores per piece its counts, its governing points
 * (largest p_max, largest reach: the sample, its load and its distribution), with a <structure>
 * the flexible rings' candidates (raceway_pass.h: points as the governing ones), its p_max trace and
 * the life's damage sum from the cycle's first sample (a piece replays the samples before it:
 * its warm-started solves start from the whole run's bits).  A cycle whose raceway pass goes by
 * time bucket (more than 2 x SL_TRACE_BUCKETS samples) is split on its bucket grid (a piece's
 * first and end sample multiples of ceil(n / SL_TRACE_BUCKETS), the cycle's end aside) and
 * replays nothing: its solved count is at most its samples, and it stores its bucketed life
 * (raceway_pass.c bucket_life: the closed buckets' damage as exact sums, the first sample's q1
 * and load for the join, the open bucket's node, load, rate and rolling sums, the last q1).
 *
 * Merging: pieces of one cycle are joined in the order of their sample ranges (consecutive
 * pieces in time of one machine's history; an overlap or a gap is refused; a piece without
 * samples adds nothing, wherever it comes; the states may come in any order).  States of
 * different machines (names) cover different cycles of one fleet case; their duty is the
 * case's, each machine's uses scaled to its share of the machines' operating hours. */
#ifndef SL_STATE_H
#define SL_STATE_H

#include <stddef.h>
#include <stdio.h>

#include "analysis.h"
#include "dutycycle.h"
#include "sizing.h"
#include "status.h"

#define SL_STATE_VERSION 9 /* the format above; 2: raw records, 3: no digests of rows, no raceway pass, 4: no
                              candidates of the flexible rings, 5: no load frame of a raceway point, 6: no
                              bucketed raceway pass, 7: no roller raceway pass, 8: no split roller pass of
                              a long cycle: refused */
#define SL_STATE_MAX_PATH 4096
#define SL_STATE_MAX_INPUTS 257 /* the catalogue and one measured history a cycle */
#define SL_STATE_MAX_PIECES 65536 /* pieces a state file may hold (one a cycle) */

/* A file the case read besides itself, by its role, and the SHA-256 of its bytes. */
typedef struct {
    int measured;                      /* 0: the catalogue; 1: the measured history of cycle `cycle` */
    size_t cycle;
    int rows;                          /* 1: sha256 is of the rows first to end - 1 (sl_measured_rows_sha256) */
    size_t first, end;
    unsigned char sha256[32];
} sl_state_input_t;

/* What a state file says about itself (read first, to load its case). */
typedef struct {
    char case_path[SL_STATE_MAX_PATH]; /* the case as the run read it (absolute when it could be made so) */
    unsigned char case_sha256[32];     /* of the case file's bytes */
    char machine[64];                  /* the machine whose history it is ("" : the case's) */
    double hours;                      /* the machine's operating hours in the history (0: not given) */
    size_t n_inputs;                   /* every other file the case read (sl_state_input_digests) */
    sl_state_input_t input[SL_STATE_MAX_INPUTS];
    size_t n_pieces;
    size_t first_sample;               /* the smallest first sample of its pieces (the merge reads in this order) */
} sl_state_info_t;

/* A state in memory: the pieces over the case dc, with the candidates it was begun for. */
typedef struct {
    sl_state_info_t info;
    const sl_dutycycle_t *dc;
    sl_sizing_t *sizing;               /* the candidates, begun (n_sizing = dc->n_bearings) */
    size_t n_sizing;
    int shared_sizing;                 /* sizing is a merge's (sl_state_merge_read), not the state's own */
    double *damage;                    /* the pass's detail-damage array (filled at the end) */
    size_t n_pieces;
    sl_analysis_piece_t **piece;       /* paused, one per cycle covered, each its own allocation (a piece
                                          points into itself: it is handed on, never moved) */
} sl_state_t;

/* The digests of every file dc read besides the case: its catalogue (sl_sha256_file) and each
 * cycle's measured history (the digest its load took, sl_measured_scan: never read twice; HDF5
 * external links and storage are refused by the reader). */
int sl_state_input_digests(const sl_dutycycle_t *dc, sl_state_info_t *info, sl_diag_t *diag);

/* The same for the piece `part` of `parts` of the cycles with cycles[c] non-zero (NULL: all):
 * a history opened light (measured.h) by the SHA-256 of the rows the piece reads (none for a
 * cycle it does not cover). */
int sl_state_input_digests_piece(const sl_dutycycle_t *dc, const int *cycles, size_t part, size_t parts,
                                 sl_state_info_t *info, sl_diag_t *diag);

/* SL_OK when info's inputs are those dc reads now, byte for byte (a history by rows: those rows
 * read again from the file as it is now, and its number of samples); else SL_EINVAL naming the
 * file that differs (state: the state's file, for the message). */
int sl_state_inputs_check(const sl_state_info_t *info, const sl_dutycycle_t *dc, const char *state,
                          sl_diag_t *diag);

/* Begin a state over dc (loaded from info's case_path): the candidates begun, no pieces. */
int sl_state_begin(sl_state_t *s, const sl_dutycycle_t *dc, const sl_state_info_t *info, sl_diag_t *diag);

/* Compute the piece `part` of `parts` (samples [part n / parts, (part + 1) n / parts) of each
 * cycle, each bound rounded down to a multiple of the cycle's grain: the time bucket of a
 * bucketed raceway pass, raceway_pass.h sl_raceway_piece_grain, else 1; the last piece to the
 * cycle's end) of every cycle c whose cycles[c] is non-zero (cycles NULL: every cycle).
 * sl_state_add_piece refuses a piece off that grain. */
int sl_state_compute(sl_state_t *s, const int *cycles, size_t part, size_t parts, sl_diag_t *diag);

/* The grain of cycle c's pieces (sl_state_compute, sl_state_add_piece): the bucketed raceway
 * pass's time bucket where a bearing has a ball <raceway> (raceway_pass.h sl_raceway_piece_grain),
 * the split roller pass's where one has a roller <raceway> (roller_pass.h sl_roller_piece_grain),
 * else 1; each is 1 or trace.h's bucket, so the largest is a multiple of every one. */
size_t sl_state_piece_grain(const sl_dutycycle_t *dc, size_t c);

/* Add the piece [k0, k1) of cycle c, fed sample by sample by the caller (for library users
 * that hold samples: the returned piece is begun; give it sl_analysis_piece_sample for each
 * sample, then sl_analysis_piece_pause).  NULL and a diagnostic on failure. */
sl_analysis_piece_t *sl_state_add_piece(sl_state_t *s, size_t c, size_t k0, size_t k1, sl_diag_t *diag);

/* Write the state to f (an output of an output set, output.h: published with the run's other
 * outputs, its temporary removed when anything fails; path names it in messages), or read a
 * state file: sl_state_read_info reads only what the state says about itself; sl_state_read
 * a whole state over dc (the case of its info, checked by SHA-256). */
int sl_state_write(const sl_state_t *s, FILE *f, const char *path, sl_diag_t *diag);
int sl_state_read_info(const char *path, sl_state_info_t *info, sl_diag_t *diag);
int sl_state_read(const char *path, const sl_dutycycle_t *dc, sl_state_t *s, sl_diag_t *diag);

/* What the merge keeps of a state it has folded in. */
typedef struct {
    char *name;                        /* the state's file, for messages (owned) */
    char machine[64];
    double hours;
    size_t n_pieces;
    int covers_used;                   /* it holds a piece of a cycle the duty uses */
} sl_state_seen_t;

/* A merge in progress: each state is folded into the accumulator as it comes (its pieces
 * joined onto the samples before them, the state then freed), so that the memory held is
 * one state and the accumulator, whatever the number of states.  A piece that comes before
 * the pieces it follows waits (pending) until they have come. */
typedef struct {
    sl_dutycycle_t *dc;
    sl_sizing_t *sizing;               /* the candidates the states read here refer to (begun) */
    size_t n_sizing;
    sl_analysis_piece_t **acc;         /* per cycle: its pieces joined so far, samples [0, acc[c]->k1), or NULL */
    size_t *acc_state;                 /* per cycle: the state of its last piece joined */
    size_t *owner;                     /* per cycle: the state of its first piece */
    sl_analysis_piece_t **pending;     /* pieces that came early */
    size_t *pending_state;
    size_t n_pending, cap_pending;
    sl_state_seen_t *seen;             /* the states folded in */
    size_t n_seen, cap_seen;
} sl_state_merge_t;

/* Begin a merge over the case dc (which the end may rewrite: the fleet's shares). */
int sl_state_merge_begin(sl_state_merge_t *m, sl_dutycycle_t *dc, sl_diag_t *diag);

/* Fold in the state s (over m's dc) named name: its pieces are taken (s holds none after; clear
 * it as usual).  Pieces refer to their state's candidates: s must outlive the merge, unless it
 * was read by sl_state_merge_read.  An overlap with the pieces before is refused here. */
int sl_state_merge_add(sl_state_merge_t *m, sl_state_t *s, const char *name, sl_diag_t *diag);

/* Read the state file path over m's candidates, check that every file its piece read is the one
 * the case reads now (sl_state_inputs_check), fold it in and free it. */
int sl_state_merge_read(sl_state_merge_t *m, const char *path, sl_diag_t *diag);

/* End the merge: every cycle whole (a gap or an overlap is refused naming the state), each
 * cycle's result into cycle[c], the candidates' cycle figures into sizing (begun by the
 * caller: finish it after), the structure's damage into damage[d * n_cycles + c]; in a fleet
 * the duty's shares become the machines' hours. */
int sl_state_merge_end(sl_state_merge_t *m, sl_cycle_result_t *cycle, sl_sizing_t *sizing, double *damage,
                       sl_diag_t *diag);

void sl_state_merge_clear(sl_state_merge_t *m);

/* The merge of the states st[0..n) in one call (sl_state_merge_begin, _add each, _end).  The
 * states' pieces are consumed (the states may then only be cleared).  Errors name the state
 * files (names[i]). */
int sl_state_merge(sl_state_t *st, const char *const *names, size_t n, sl_dutycycle_t *dc,
                   sl_cycle_result_t *cycle, sl_sizing_t *sizing, double *damage, sl_diag_t *diag);

void sl_state_clear(sl_state_t *s);

#endif
