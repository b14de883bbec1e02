/* SPDX-License-Identifier: Apache-2.0 */
/* rainflow.c — streaming rainflow counter: turning points, four-point closure, residue.
 *
 * Implements ASTM E1049-85 (reapproved 2017) section 5.4.4 rainflow counting, in the
 * equivalent form of McInnes & Meehan (Int. J. Fatigue 30 (2008)): four-point closure of
 * cycles while the history streams, the three-point rules of 5.4.4 on the residue at the
 * end.  Turning points are found without data-dependent branches in the ungated path.
 * Invariants: the stack holds the residue, a sequence of reversals with no inner range
 * that is <= both its neighbours; `pending` is the last extreme, not yet confirmed as a
 * reversal; after finish nothing more is accepted.
 */
#include "rainflow.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#define BLOCK 2048
#define GUARD 8        /* slots below the stack, so the closing loop may always read 7 below the top */
#define CYCLE_BUF 1024 /* cycles closed while streaming, binned in batches */

/* The counting path (feed_block, push_reversals, flush_cycles) is compiled twice from one body:
 * for any x86-64 (SSE2), and for AVX, taken at run time when the CPU has it (sl_rainflow_new).
 * The same IEEE 754 operations in both (AVX without FMA), so the same bits; AVX's three-operand
 * forms spare the register copies that SSE2's two-operand ones need in the closing loop (issue
 * 25, CPU time interleaved: counting 5-8 % faster, bench_rainflow_peer's 10^7 samples 7-12 %).
 * Elsewhere, or built with -DSL_RAINFLOW_PORTABLE_ONLY, only the portable path is built. */
#if defined(__GNUC__) && defined(__x86_64__) && !defined(SL_RAINFLOW_PORTABLE_ONLY)
#define WIDE_PATH 1
#define WIDE_TARGET __attribute__((target("avx")))
#endif

struct sl_rainflow {
    sl_rainflow_options_t opt;
    sl_rainflow_stats_t stats;
    /* turning-point state */
    int started;          /* the first sample was seen */
    double head;          /* the first sample: the start point, kept off the stack */
    uint64_t head_at;
    double dir;           /* +1 rising, -1 falling, 0 not known yet */
    double pending;       /* last extreme, value */
    uint64_t pending_at;  /* its index */
    uint64_t next_index;  /* index of the next sample */
    /* residue stack: entries [GUARD .. GUARD + sn) of the allocations: the values sv, their
     * sample indices si, and in sr the range from each value to the one below it, as the
     * bits of the double (see range_bits); the guard slots below hold NaN values and
     * negative ranges */
    double *sv;
    uint64_t *si;
    int64_t *sr;
    size_t sn, scap;
    /* full cycles closed while streaming, not yet binned */
    struct { double from, to; uint64_t start, end; } closed[CYCLE_BUF];
    size_t nc;
    int64_t push_range[BLOCK]; /* range_bits of each reversal pushed from the one before it */
    double range_scale, mean_scale;  /* bins per unit, for the range-mean matrix */
    /* results */
    sl_rainflow_matrix_t range_mean, from_to;
    sl_rainflow_cycle_t *cycles;
    size_t n_cycles, cap_cycles;
    int finished;
    int failed;           /* an allocation failed while counting */
    int wide;             /* the CPU runs the AVX build of the counting path */
};

sl_rainflow_options_t sl_rainflow_default_options(void)
{
    sl_rainflow_options_t o;
    memset(&o, 0, sizeof o);
    return o;
}

static int bins_ok(const sl_rainflow_bins_t *b)
{
    return b->n == 0 || (isfinite(b->lo) && isfinite(b->hi) && b->hi > b->lo && b->n <= 100000);
}

static int matrix_init(sl_rainflow_matrix_t *m, sl_rainflow_bins_t rows, sl_rainflow_bins_t cols)
{
    m->rows = rows;
    m->cols = cols;
    m->count = calloc(rows.n * cols.n, sizeof *m->count);
    return m->count ? SL_RAINFLOW_OK : SL_RAINFLOW_ENOMEM;
}

sl_rainflow_t *sl_rainflow_new(const sl_rainflow_options_t *options, int *status)
{
    int st = SL_RAINFLOW_OK;
    sl_rainflow_options_t o = options ? *options : sl_rainflow_default_options();
    if ((unsigned)o.method > SL_RAINFLOW_FOUR_POINT || (unsigned)o.residue > SL_RAINFLOW_RESIDUE_REPEAT ||
        !(o.gate >= 0.0) || !isfinite(o.gate) || !bins_ok(&o.range_bins) || !bins_ok(&o.mean_bins) ||
        !bins_ok(&o.value_bins) || ((o.range_bins.n == 0) != (o.mean_bins.n == 0)))
        st = SL_RAINFLOW_EINVAL;
    sl_rainflow_t *rf = st ? NULL : calloc(1, sizeof *rf);
    if (!st && !rf)
        st = SL_RAINFLOW_ENOMEM;
    if (rf) {
        rf->opt = o;
        rf->next_index = o.first_index;
#ifdef WIDE_PATH
        rf->wide = __builtin_cpu_supports("avx");
#endif
        rf->scap = 64;
        rf->sv = calloc(rf->scap + GUARD, sizeof *rf->sv);
        rf->si = calloc(rf->scap + GUARD, sizeof *rf->si);
        rf->sr = calloc(rf->scap + GUARD, sizeof *rf->sr);
        if (!rf->sv || !rf->si || !rf->sr)
            st = SL_RAINFLOW_ENOMEM;
        for (size_t k = 0; !st && k < GUARD; k++) { /* no four-point test closes on a guard */
            rf->sv[k] = NAN;
            rf->sr[k] = (int64_t)k - GUARD - 1; /* below the bottom range (-1): -2, -3, .. */
        }
        if (!st && o.range_bins.n) {
            st = matrix_init(&rf->range_mean, o.range_bins, o.mean_bins);
            rf->range_scale = (double)o.range_bins.n / (o.range_bins.hi - o.range_bins.lo);
            rf->mean_scale = (double)o.mean_bins.n / (o.mean_bins.hi - o.mean_bins.lo);
        }
        if (!st && o.value_bins.n)
            st = matrix_init(&rf->from_to, o.value_bins, o.value_bins);
        rf->stats.min_value = INFINITY;
        rf->stats.max_value = -INFINITY;
        if (st) {
            sl_rainflow_free(rf);
            rf = NULL;
        }
    }
    if (status)
        *status = st;
    return rf;
}

void sl_rainflow_free(sl_rainflow_t *rf)
{
    if (!rf)
        return;
    free(rf->sv);
    free(rf->si);
    free(rf->sr);
    free(rf->range_mean.count);
    free(rf->from_to.count);
    free(rf->cycles);
    free(rf);
}

/* bin of v on a grid, or (size_t)-1 outside; hi belongs to the last bin */
static size_t bin_of(const sl_rainflow_bins_t *b, double v)
{
    double t = (v - b->lo) / (b->hi - b->lo) * (double)b->n;
    if (!(t >= 0.0 && t <= (double)b->n))
        return (size_t)-1;
    size_t k = (size_t)t;
    return k < b->n ? k : b->n - 1;
}

static void matrix_add(sl_rainflow_matrix_t *m, double row_value, double col_value, double count)
{
    size_t r = bin_of(&m->rows, row_value), c = bin_of(&m->cols, col_value);
    if (r == (size_t)-1 || c == (size_t)-1)
        m->outside += count;
    else
        m->count[r * m->cols.n + c] += count;
}

static void emit(sl_rainflow_t *rf, double from, double to, uint64_t start, uint64_t end, double count)
{
    double range = fabs(to - from);
    if (count == 1.0)
        rf->stats.full_cycles += 1.0;
    else
        rf->stats.half_cycles += 1.0;
    if (range > rf->stats.max_range)
        rf->stats.max_range = range;
    if (rf->range_mean.count)
        matrix_add(&rf->range_mean, range, 0.5 * (from + to), count);
    if (rf->from_to.count)
        matrix_add(&rf->from_to, from, to, count);
    sl_rainflow_cycle_t c = {from, to, count, start, end};
    if (rf->opt.keep_cycles) {
        if (rf->n_cycles == rf->cap_cycles) {
            size_t cap = rf->cap_cycles ? 2 * rf->cap_cycles : 256;
            sl_rainflow_cycle_t *nc = realloc(rf->cycles, cap * sizeof *nc);
            if (!nc) {
                rf->failed = 1;
                return;
            }
            rf->cycles = nc;
            rf->cap_cycles = cap;
        }
        rf->cycles[rf->n_cycles++] = c;
    }
    if (rf->opt.sink)
        rf->opt.sink(rf->opt.sink_ctx, &c);
}

static int stack_reserve(sl_rainflow_t *rf, size_t extra)
{
    if (rf->sn + extra <= rf->scap)
        return SL_RAINFLOW_OK;
    size_t cap = rf->scap;
    while (cap < rf->sn + extra)
        cap *= 2;
    double *v = realloc(rf->sv, (cap + GUARD) * sizeof *v);
    if (v)
        rf->sv = v;
    uint64_t *i = realloc(rf->si, (cap + GUARD) * sizeof *i);
    if (i)
        rf->si = i;
    int64_t *r = realloc(rf->sr, (cap + GUARD) * sizeof *r);
    if (r)
        rf->sr = r;
    if (!v || !i || !r)
        return SL_RAINFLOW_ENOMEM;
    rf->scap = cap;
    return SL_RAINFLOW_OK;
}

/* Bin and hand on the full cycles closed while streaming (the fast path of emit). */
static inline __attribute__((always_inline)) void flush_cycles_body(sl_rainflow_t *rf)
{
    size_t nc = rf->nc;
    rf->nc = 0;
    if (nc == 0)
        return;
    int generic = rf->opt.keep_cycles || rf->opt.sink || rf->from_to.count;
    if (generic) {
        for (size_t k = 0; k < nc; k++)
            emit(rf, rf->closed[k].from, rf->closed[k].to, rf->closed[k].start, rf->closed[k].end, 1.0);
        return;
    }
    double max_range = rf->stats.max_range;
    sl_rainflow_matrix_t *m = &rf->range_mean;
    if (m->count) {
        const double rlo = m->rows.lo, mlo = m->cols.lo, rs = rf->range_scale, ms = rf->mean_scale;
        const size_t nr = m->rows.n, nm = m->cols.n;
        for (size_t k = 0; k < nc; k++) {
            double from = rf->closed[k].from, to = rf->closed[k].to;
            double range = fabs(to - from), mean = 0.5 * (from + to);
            double tr = (range - rlo) * rs, tm = (mean - mlo) * ms;
            max_range = range > max_range ? range : max_range;
            if (tr >= 0.0 && tm >= 0.0 && tr < (double)nr && tm < (double)nm)
                m->count[(size_t)tr * nm + (size_t)tm] += 1.0;
            else
                matrix_add(m, range, mean, 1.0); /* edges and outside: the exact rule */
        }
    } else {
        for (size_t k = 0; k < nc; k++) {
            double range = fabs(rf->closed[k].to - rf->closed[k].from);
            max_range = range > max_range ? range : max_range;
        }
    }
    rf->stats.max_range = max_range;
    rf->stats.full_cycles += (double)nc;
}

static void flush_cycles_portable(sl_rainflow_t *rf) { flush_cycles_body(rf); }
#ifdef WIDE_PATH
WIDE_TARGET static void flush_cycles_wide(sl_rainflow_t *rf) { flush_cycles_body(rf); }
#endif

static void flush_cycles(sl_rainflow_t *rf)
{
#ifdef WIDE_PATH
    if (rf->wide) {
        flush_cycles_wide(rf);
        return;
    }
#endif
    flush_cycles_portable(rf);
}

/* mask ? a : b, for a mask of all ones or all zeros: bit operations, which the compiler does
 * not turn back into a branch (as it may do with ?:) */
static inline int64_t select_bits(int64_t mask, int64_t a, int64_t b)
{
    return b ^ ((a ^ b) & mask);
}

static inline int64_t double_bits(double x)
{
    int64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return bits;
}

/* The bits of the range |x - y| as an integer.  For doubles that are not negative (and not
 * NaN) the order of their bits as integers is the order of their values (IEEE 754 binary64),
 * so the four-point test compares these integers: the very same outcome as comparing the
 * doubles, on the integer side, where a select is two bit operations off the test. */
static inline int64_t range_bits(double x, double y)
{
    return double_bits(fabs(x - y));
}

/* The closing loop of push_reversals over n <= BLOCK reversals v, at, whose ranges from the
 * reversal before are in rf->push_range; inlined twice: `loose` is a constant, 0 for the
 * three-point method, 1 for the four-point method.
 *
 * Branch-free: every step either closes the cycle B-C of the top four A B C D or pushes the
 * next reversal, whichever the four-point test says, with selects of bits under a mask
 * instead of a data-dependent branch (which the CPU would mispredict about once every two
 * reversals).  The test reads three ranges, right = |C - D|, r = |B - C|, left = |A - B|, kept in locals
 * with the range of a close's new right, |D - A| (cr).  A step computes all four for both
 * outcomes from what is known before the test (a push: the pushed range, the ranges shift
 * down; a close: the two ranges below come up from the range stack, the next |D - A| from
 * the value stack), so the loop's critical path is the integer test and the selects.  The
 * guard ranges below the bottom (-1, -2, ..) are negative: a test that reaches below the
 * bottom is false.  The stack in memory follows every step; the cycles closed go, in the
 * order they close, to a buffer that is binned in batches and flushed whenever it is full
 * (one reversal can close any number of them). */
static inline __attribute__((always_inline)) void close_loop(sl_rainflow_t *rf, const double *v,
                                                             const uint64_t *at, size_t n, const int loose)
{
    double *sv = rf->sv + GUARD;
    uint64_t *si = rf->si + GUARD;
    int64_t *sr = rf->sr + GUARD;
    const int64_t *rk = rf->push_range;
    ptrdiff_t sn = (ptrdiff_t)rf->sn; /* signed: the loop reads the guard below sv[0] */
    size_t nc = rf->nc, k = 1, last = n - 1;
    /* the stack closes nothing on entry (its invariant): the first step is a push; so the
     * top of the stack is always the reversal pushed last, v[k - 1], in the loop */
    sv[sn] = v[0];
    si[sn] = at[0];
    sr[sn] = rk[0];
    sn++;
    int64_t right = sr[sn - 1], r = sr[sn - 2], left = sr[sn - 3];
    int64_t cr = range_bits(sv[sn - 1], sv[sn - 4]);
    double lo = rf->stats.min_value, hi = rf->stats.max_value;
    lo = v[0] < lo ? v[0] : lo;
    hi = v[0] > hi ? v[0] : hi;
    for (;;) {
        /* four-point rule; ties on the A-B side as the method says (three-point equivalence,
         * McInnes & Meehan: B-C closes only if strictly smaller than A-B, since in ASTM
         * 5.4.4 an equal A-B would have been counted first) */
        size_t close = (size_t)((r <= right) & (loose ? r <= left : r < left));
        int64_t m = -(int64_t)close;
        if (((n - k) | close) == 0) /* all pushed, nothing closes: one test, no branch on close */
            break;
        if (nc == CYCLE_BUF) {
            rf->nc = nc;
            flush_cycles(rf);
            nc = 0;
        }
        rf->closed[nc].from = sv[sn - 3];
        rf->closed[nc].to = sv[sn - 2];
        rf->closed[nc].start = si[sn - 3];
        rf->closed[nc].end = si[sn - 2];
        nc += close;
        /* both outcomes: push -> the window (.., B, C, D, x), close -> (.., p6, p5, A, D) */
        size_t kx = k < last ? k : last; /* after the last push only closes follow */
        /* the extremes take the next reversal to push, in the order of the reversals (the
         * first of equal extremes is kept; taking one again changes nothing) */
        lo = v[kx] < lo ? v[kx] : lo;
        hi = v[kx] > hi ? v[kx] : hi;
        int64_t cr_push = range_bits(v[kx], sv[sn - 3]), cr_close = range_bits(v[k - 1], sv[sn - 6]);
        int64_t q4 = sr[sn - 4], q5 = sr[sn - 5], pushed = rk[kx];
        int64_t n_right = select_bits(m, cr, pushed), n_r = select_bits(m, q4, right);
        int64_t n_left = select_bits(m, q5, r), n_cr = select_bits(m, cr_close, cr_push);
        /* the new top, the reversal pushed last, goes to sv[sn] (push) or sv[sn - 3] (close) */
        ptrdiff_t w = sn - 3 * (ptrdiff_t)close;
        k += 1 - close;
        sv[w] = v[k - 1];
        si[w] = at[k - 1];
        sr[w] = n_right;
        sn = w + 1;
        right = n_right;
        r = n_r;
        left = n_left;
        cr = n_cr;
    }
    rf->nc = nc;
    rf->sn = (size_t)sn;
    rf->stats.min_value = lo;
    rf->stats.max_value = hi;
}

/* Push reversals onto the residue stack, closing cycles by the four-point rule (close_loop),
 * in pieces of BLOCK. */
static inline __attribute__((always_inline)) int push_reversals_body(sl_rainflow_t *rf, const double *v,
                                                                     const uint64_t *at, size_t n)
{
    if (n == 0)
        return SL_RAINFLOW_OK;
    if (stack_reserve(rf, n) != SL_RAINFLOW_OK)
        return SL_RAINFLOW_ENOMEM;
    for (size_t done = 0; done < n; done += BLOCK) {
        size_t m = n - done < BLOCK ? n - done : BLOCK;
        const double *x = v + done;
        /* the range of each reversal from the one before: the top of the stack for the first
         * (-1 on an empty stack: the bottom range, below which the guards go on) */
        rf->push_range[0] = rf->sn ? range_bits(x[0], rf->sv[GUARD + rf->sn - 1]) : -1;
        for (size_t k = 1; k < m; k++)
            rf->push_range[k] = range_bits(x[k], x[k - 1]);
        if (rf->opt.method == SL_RAINFLOW_THREE_POINT)
            close_loop(rf, x, at + done, m, 0);
        else
            close_loop(rf, x, at + done, m, 1);
    }
    flush_cycles(rf);
    rf->stats.reversals += n;
    return SL_RAINFLOW_OK;
}

static int push_reversals_portable(sl_rainflow_t *rf, const double *v, const uint64_t *at, size_t n)
{
    return push_reversals_body(rf, v, at, n);
}
#ifdef WIDE_PATH
WIDE_TARGET static int push_reversals_wide(sl_rainflow_t *rf, const double *v, const uint64_t *at, size_t n)
{
    return push_reversals_body(rf, v, at, n);
}
#endif

static int push_reversals(sl_rainflow_t *rf, const double *v, const uint64_t *at, size_t n)
{
#ifdef WIDE_PATH
    if (rf->wide)
        return push_reversals_wide(rf, v, at, n);
#endif
    return push_reversals_portable(rf, v, at, n);
}

/* Turning points of a block without plateaus (no two equal consecutive samples, the pending
 * extreme then being the last sample): sample j is a reversal when the differences into and
 * out of it have opposite signs, a test with no dependency from one sample to the next.
 * Returns (size_t)-1, having changed nothing, when the block has a plateau. */
static inline size_t turning_points_plain(sl_rainflow_t *rf, const double *restrict x, size_t n,
                                   uint64_t first, double *restrict out_v, uint64_t *restrict out_i)
{
    if (n == 0)
        return 0;
    double prev = rf->pending;
    int flat = x[0] == prev || rf->pending_at + 1 != first;
    for (size_t k = 1; k < n; k++)
        flat |= x[k] == x[k - 1];
    if (flat)
        return (size_t)-1;
    size_t m = 0;
    double d_out = x[0] - prev;
    out_v[m] = prev;                         /* the pending extreme: dir is its incoming sign */
    out_i[m] = rf->pending_at;
    m += (size_t)(rf->dir * d_out < 0.0);
    if (n >= 2) {
        out_v[m] = x[0];
        out_i[m] = first;
        m += (size_t)(d_out * (x[1] - x[0]) < 0.0);
    }
    for (size_t k = 2; k < n; k++) {
        out_v[m] = x[k - 1];
        out_i[m] = first + k - 1;
        m += (size_t)((x[k - 1] - x[k - 2]) * (x[k] - x[k - 1]) < 0.0);
    }
    rf->dir = x[n - 1] > (n >= 2 ? x[n - 2] : prev) ? 1.0 : -1.0;
    rf->pending = x[n - 1];
    rf->pending_at = first + n - 1;
    return m;
}

/* Turning points of a block without a gate, branch-free: a sample that moves against the
 * current direction confirms the pending extreme; one that moves with it replaces it; an
 * equal one (plateau) changes nothing, so a plateau keeps its first index. */
static inline size_t turning_points(sl_rainflow_t *rf, const double *x, size_t n, uint64_t first,
                             double *out_v, uint64_t *out_i)
{
    double dir = rf->dir, pend = rf->pending;
    uint64_t pend_at = rf->pending_at;
    size_t m = 0;
    for (size_t k = 0; k < n; k++) {
        double d = x[k] - pend;
        int reverse = d * dir < 0.0;
        int moved = d != 0.0;
        out_v[m] = pend;
        out_i[m] = pend_at;
        m += (size_t)reverse;
        dir = reverse ? -dir : dir;
        pend = moved ? x[k] : pend;
        pend_at = moved ? first + k : pend_at;
    }
    rf->dir = dir;
    rf->pending = pend;
    rf->pending_at = pend_at;
    return m;
}

/* Turning points with a hysteresis gate: a reversal is confirmed only when the signal has
 * come back from the pending extreme by more than the gate.  A sample changes the state only
 * when it moves beyond the pending extreme (d * dir > 0) or back from it by more than the gate
 * (|d| > gate); most samples do neither, so the loop tests 16 at a time with the very same
 * comparisons (no dependency between them, vectorized) and steps through the samples only
 * in a group that has such a sample (and in the group after one that changed the state: a
 * busy stretch is not tested twice).  The state is kept in locals meanwhile. */
#define GATE_GROUP 16
static inline size_t turning_points_gated(sl_rainflow_t *rf, const double *restrict x, size_t n, uint64_t first,
                                   double *restrict out_v, uint64_t *restrict out_i)
{
    const double gate = rf->opt.gate;
    double dir = rf->dir, pend = rf->pending;
    uint64_t pend_at = rf->pending_at;
    size_t m = 0, k = 0;
    for (; k < n && dir == 0.0; k++) { /* after the start point: wait for a move beyond the gate */
        double d = x[k] - pend;
        if (fabs(d) > gate) {
            dir = d > 0.0 ? 1.0 : -1.0;
            pend = x[k];
            pend_at = first + k;
        }
    }
    int quiet = 1; /* the last group stepped through changed nothing: test the next one */
    while (k < n) {
        size_t end = n - k > GATE_GROUP ? k + GATE_GROUP : n;
        if (quiet && end - k == GATE_GROUP) {
            int hit = 0;
            for (size_t j = k; j < k + GATE_GROUP; j++) {
                double d = x[j] - pend;
                hit |= (d * dir > 0.0) | (fabs(d) > gate);
            }
            if (!hit) {
                k = end;
                continue;
            }
        }
        uint64_t was_at = pend_at;
        for (; k < end; k++) {
            double d = x[k] - pend;
            if (d * dir > 0.0) {
                pend = x[k];
                pend_at = first + k;
            } else if (fabs(d) > gate) {
                out_v[m] = pend;
                out_i[m] = pend_at;
                m++;
                dir = -dir;
                pend = x[k];
                pend_at = first + k;
            }
        }
        quiet = pend_at == was_at;
    }
    rf->dir = dir;
    rf->pending = pend;
    rf->pending_at = pend_at;
    return m;
}

/* The first sample is the start of the history (ASTM: a reversal).  It is kept aside as the
 * head and joins the stack only when the history ends: a counter over a later piece of a
 * history must never close a cycle with a sample that may not be a reversal of the whole. */
static void take_head(sl_rainflow_t *rf, double v, uint64_t at)
{
    rf->started = 1;
    rf->head = v;
    rf->head_at = at;
    rf->pending = v;
    rf->pending_at = at;
    rf->stats.reversals++;
    rf->stats.min_value = v < rf->stats.min_value ? v : rf->stats.min_value;
    rf->stats.max_value = v > rf->stats.max_value ? v : rf->stats.max_value;
}

/* Until the direction is known: skip samples equal to the head (without a gate) and set the
 * direction from the first one that differs.  Returns how many samples were used. */
static inline size_t find_direction(sl_rainflow_t *rf, const double *x, size_t n, uint64_t first)
{
    size_t k = 0;
    for (; k < n && rf->dir == 0.0; k++) {
        if (x[k] == rf->pending)
            continue;
        rf->dir = x[k] > rf->pending ? 1.0 : -1.0;
        rf->pending = x[k];
        rf->pending_at = first + k;
    }
    return k;
}

static inline __attribute__((always_inline)) int feed_block_body(sl_rainflow_t *rf, const double *x, size_t n)
{
    double tv[BLOCK];
    uint64_t ti[BLOCK];
    /* x * 0 is NaN for NaN and infinities: one pass, no branch, four independent sums (one
     * serial sum would be bound by the latency of the additions) */
    double p0 = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0;
    size_t k = 0;
    for (; k + 4 <= n; k += 4) {
        p0 += x[k] * 0.0;
        p1 += x[k + 1] * 0.0;
        p2 += x[k + 2] * 0.0;
        p3 += x[k + 3] * 0.0;
    }
    for (; k < n; k++)
        p0 += x[k] * 0.0;
    if ((p0 + p1) + (p2 + p3) != 0.0) /* refuse the whole block before changing any state */
        return SL_RAINFLOW_EINVAL;
    if (n == 0)
        return SL_RAINFLOW_OK;
    size_t used = 0;
    if (!rf->started) {
        take_head(rf, x[0], rf->next_index);
        used = 1;
    }
    if (rf->dir == 0.0 && rf->opt.gate == 0.0)
        used += find_direction(rf, x + used, n - used, rf->next_index + used);
    size_t m = (size_t)-1;
    if (rf->opt.gate > 0.0)
        m = turning_points_gated(rf, x + used, n - used, rf->next_index + used, tv, ti);
    else if (rf->dir != 0.0)
        m = turning_points_plain(rf, x + used, n - used, rf->next_index + used, tv, ti);
    if (m == (size_t)-1) /* plateaus: the general detector */
        m = turning_points(rf, x + used, n - used, rf->next_index + used, tv, ti);
    rf->next_index += n;
    rf->stats.samples += n;
    return push_reversals(rf, tv, ti, m);
}

static int feed_block_portable(sl_rainflow_t *rf, const double *x, size_t n) { return feed_block_body(rf, x, n); }
#ifdef WIDE_PATH
WIDE_TARGET static int feed_block_wide(sl_rainflow_t *rf, const double *x, size_t n) { return feed_block_body(rf, x, n); }
#endif

static int feed_block(sl_rainflow_t *rf, const double *x, size_t n)
{
#ifdef WIDE_PATH
    if (rf->wide)
        return feed_block_wide(rf, x, n);
#endif
    return feed_block_portable(rf, x, n);
}

int sl_rainflow_feed(sl_rainflow_t *rf, const double *x, size_t n)
{
    if (rf->finished)
        return SL_RAINFLOW_ESTATE;
    for (size_t k = 0; k < n; k += BLOCK) {
        int st = feed_block(rf, x + k, n - k < BLOCK ? n - k : BLOCK);
        if (st != SL_RAINFLOW_OK)
            return st;
    }
    return rf->failed ? SL_RAINFLOW_ENOMEM : SL_RAINFLOW_OK;
}

/* Feed explicit (value, index) points through the turning-point detector: used to join the
 * residue of a following piece to this counter.  Indices must increase. */
static int feed_points(sl_rainflow_t *rf, const double *v, const uint64_t *at, size_t n)
{
    for (size_t k = 0; k < n; k++) {
        if (!rf->started) {
            take_head(rf, v[k], at[k]);
            continue;
        }
        double d = v[k] - rf->pending;
        if (d == 0.0)
            continue;
        if (rf->dir != 0.0 && d * rf->dir < 0.0 &&
            push_reversals(rf, &rf->pending, &rf->pending_at, 1) != SL_RAINFLOW_OK)
            return SL_RAINFLOW_ENOMEM;
        rf->dir = d > 0.0 ? 1.0 : -1.0;
        rf->pending = v[k];
        rf->pending_at = at[k];
    }
    return SL_RAINFLOW_OK;
}

int sl_rainflow_merge(sl_rainflow_t *a, sl_rainflow_t *b)
{
    if (a->finished || b->finished)
        return SL_RAINFLOW_ESTATE;
    if (a->opt.gate > 0.0 || b->opt.gate > 0.0 || a->opt.method != b->opt.method ||
        a->opt.residue != b->opt.residue || b->opt.first_index != a->next_index ||
        memcmp(&a->opt.range_bins, &b->opt.range_bins, sizeof a->opt.range_bins) ||
        memcmp(&a->opt.mean_bins, &b->opt.mean_bins, sizeof a->opt.mean_bins) ||
        memcmp(&a->opt.value_bins, &b->opt.value_bins, sizeof a->opt.value_bins))
        return SL_RAINFLOW_EINVAL;
    /* b's closed cycles are cycles of the joined history: take them over */
    for (size_t k = 0; a->range_mean.count && k < a->range_mean.rows.n * a->range_mean.cols.n; k++)
        a->range_mean.count[k] += b->range_mean.count[k];
    for (size_t k = 0; a->from_to.count && k < a->from_to.rows.n * a->from_to.cols.n; k++)
        a->from_to.count[k] += b->from_to.count[k];
    a->range_mean.outside += b->range_mean.outside;
    a->from_to.outside += b->from_to.outside;
    if (a->opt.keep_cycles && b->n_cycles) {
        size_t need = a->n_cycles + b->n_cycles;
        if (need > a->cap_cycles) {
            sl_rainflow_cycle_t *nc = realloc(a->cycles, need * sizeof *nc);
            if (!nc)
                return SL_RAINFLOW_ENOMEM;
            a->cycles = nc;
            a->cap_cycles = need;
        }
        memcpy(a->cycles + a->n_cycles, b->cycles, b->n_cycles * sizeof *b->cycles);
        a->n_cycles = need;
    }
    a->stats.full_cycles += b->stats.full_cycles;
    a->stats.half_cycles += b->stats.half_cycles;
    a->stats.max_range = fmax(a->stats.max_range, b->stats.max_range);
    a->stats.min_value = fmin(a->stats.min_value, b->stats.min_value);
    a->stats.max_value = fmax(a->stats.max_value, b->stats.max_value);
    a->stats.samples += b->stats.samples;
    /* b's residue and its pending point continue a's history; the residue points are
     * counted as reversals again only where they are reversals of the joined history */
    a->stats.reversals += b->stats.reversals - b->sn - (b->started ? 1 : 0);
    int st = SL_RAINFLOW_OK;
    if (b->started)
        st = feed_points(a, &b->head, &b->head_at, 1);
    if (st == SL_RAINFLOW_OK)
        st = feed_points(a, b->sv + GUARD, b->si + GUARD, b->sn);
    if (st == SL_RAINFLOW_OK && b->started && b->dir != 0.0)
        st = feed_points(a, &b->pending, &b->pending_at, 1);
    a->next_index = b->next_index;
    b->sn = 0;
    b->n_cycles = 0;
    b->started = 0;
    return st;
}

size_t sl_rainflow_open_count(const sl_rainflow_t *rf)
{
    return rf->started ? 1 + rf->sn + (rf->dir != 0.0) : 0;
}

size_t sl_rainflow_open_points(const sl_rainflow_t *rf, double *values, uint64_t *indices)
{
    if (!rf->started)
        return 0;
    size_t n = 0;
    values[n] = rf->head;
    indices[n++] = rf->head_at;
    memcpy(values + n, rf->sv + GUARD, rf->sn * sizeof *values);
    memcpy(indices + n, rf->si + GUARD, rf->sn * sizeof *indices);
    n += rf->sn;
    if (rf->dir != 0.0) {
        values[n] = rf->pending;
        indices[n++] = rf->pending_at;
    }
    return n;
}

int sl_rainflow_join(sl_rainflow_t *rf, const double *values, const uint64_t *indices, size_t n,
                     uint64_t next_index)
{
    if (rf->finished)
        return SL_RAINFLOW_ESTATE;
    if (rf->opt.gate > 0.0)
        return SL_RAINFLOW_EINVAL;
    for (size_t k = 0; k < n; k++)
        if (!isfinite(values[k]) || (k > 0 && indices[k] <= indices[k - 1]))
            return SL_RAINFLOW_EINVAL;
    int st = feed_points(rf, values, indices, n);
    rf->next_index = next_index;
    return st;
}

/* ASTM E1049-85 5.4.4 three-point rules applied to a residue r[0..n): returns cycles with
 * counts 0.5 (ranges that contain the start point) and 1. */
static void three_point_residue(sl_rainflow_t *rf, const double *rv, const uint64_t *ri, size_t n,
                                double half_weight)
{
    double *sv = malloc((n + 1) * sizeof *sv);
    uint64_t *si = malloc((n + 1) * sizeof *si);
    if (!sv || !si) {
        free(sv); free(si);
        rf->failed = 1;
        return;
    }
    size_t sn = 0, s0 = 0; /* stack is sv[s0 .. sn) */
    for (size_t k = 0; k < n; k++) {
        sv[sn] = rv[k];
        si[sn] = ri[k];
        sn++;
        while (sn - s0 >= 3) {
            double x = fabs(sv[sn - 1] - sv[sn - 2]), y = fabs(sv[sn - 2] - sv[sn - 3]);
            if (x < y)
                break;
            if (sn - s0 == 3) { /* Y contains the starting point: half cycle, drop it */
                emit(rf, sv[s0], sv[s0 + 1], si[s0], si[s0 + 1], half_weight);
                s0++;
            } else {            /* a full cycle; drop both points of Y */
                emit(rf, sv[sn - 3], sv[sn - 2], si[sn - 3], si[sn - 2], 1.0);
                sv[sn - 3] = sv[sn - 1];
                si[sn - 3] = si[sn - 1];
                sn -= 2;
            }
        }
    }
    for (size_t k = s0; k + 1 < sn; k++) /* the rest: half cycles */
        emit(rf, sv[k], sv[k + 1], si[k], si[k + 1], half_weight);
    free(sv);
    free(si);
}

/* push v (recorded at index at) onto the stack dv/di of sn points by the four-point rule,
 * emitting the full cycles that close; joint: v follows the end of a copy of the residue,
 * so a plateau or a point that is no reversal across the joint is merged */
static void push_four_point(sl_rainflow_t *rf, double *dv, uint64_t *di, size_t *sn_io, double v, uint64_t at,
                            int joint)
{
    size_t sn = *sn_io;
    if (joint && sn >= 1 && v == dv[sn - 1]) /* a plateau across the joint */
        return;
    if (joint && sn >= 2 && (dv[sn - 1] - dv[sn - 2]) * (v - dv[sn - 1]) > 0.0)
        sn--;                           /* the end point is no reversal across the joint */
    dv[sn] = v;
    di[sn] = at;
    sn++;
    while (sn >= 4) {                   /* four-point rule, as in push_reversals; a repeated
                                           history has no start point: ties close */
        double a = dv[sn - 4], b = dv[sn - 3], c = dv[sn - 2], d = dv[sn - 1];
        double r = fabs(b - c);
        if (r > fabs(c - d) || r > fabs(a - b))
            break;
        emit(rf, b, c, di[sn - 3], di[sn - 2], 1.0);
        dv[sn - 3] = d;
        di[sn - 3] = di[sn - 1];
        sn -= 2;
    }
    *sn_io = sn;
}

/* The residue closed as a repeated history.  The residue of the three-point method may hold
 * cycles the four-point rule closes (equal ranges stay there as half cycles): those are
 * cycles of every period, counted first; what is left is a four-point residue R4, and R4
 * followed by itself closes exactly the cycles of one period and leaves R4 again, which is
 * not counted (0-90-0-90-0-90-0 repeated: 3 cycles a period).  Indices are those of the
 * recorded history. */
static void repeat_residue(sl_rainflow_t *rf, const double *rv, const uint64_t *ri, size_t n)
{
    double *dv = malloc(2 * n * sizeof *dv), *r4v = malloc(n * sizeof *r4v);
    uint64_t *di = malloc(2 * n * sizeof *di), *r4i = malloc(n * sizeof *r4i);
    if (!dv || !di || !r4v || !r4i) {
        free(dv); free(di); free(r4v); free(r4i);
        rf->failed = 1;
        return;
    }
    size_t sn = 0;
    for (size_t k = 0; k < n; k++)      /* one period by the four-point rule */
        push_four_point(rf, dv, di, &sn, rv[k], ri[k], 0);
    size_t n4 = sn;
    memcpy(r4v, dv, n4 * sizeof *r4v);
    memcpy(r4i, di, n4 * sizeof *r4i);
    for (size_t k = 0; k < n4; k++)     /* R4 again: what closes across the joint */
        push_four_point(rf, dv, di, &sn, r4v[k], r4i[k], 1);
    free(dv); free(di); free(r4v); free(r4i);
}

int sl_rainflow_finish(sl_rainflow_t *rf)
{
    if (rf->finished)
        return SL_RAINFLOW_ESTATE;
    rf->finished = 1;
    if (rf->started && rf->dir != 0.0) { /* the last point is a reversal: the end */
        if (push_reversals(rf, &rf->pending, &rf->pending_at, 1) != SL_RAINFLOW_OK)
            return SL_RAINFLOW_ENOMEM;
    }
    if (rf->started) { /* the head joins the bottom of the stack: count the residue again */
        size_t n = rf->sn;
        double *v = malloc((n + 1) * sizeof *v);
        uint64_t *at = malloc((n + 1) * sizeof *at);
        if (!v || !at) {
            free(v); free(at);
            return SL_RAINFLOW_ENOMEM;
        }
        v[0] = rf->head;
        at[0] = rf->head_at;
        memcpy(v + 1, rf->sv + GUARD, n * sizeof *v);
        memcpy(at + 1, rf->si + GUARD, n * sizeof *at);
        rf->sn = 0;
        int st = push_reversals(rf, v, at, n + 1);
        rf->stats.reversals -= n + 1; /* they were counted when first found */
        free(v);
        free(at);
        if (st != SL_RAINFLOW_OK)
            return st;
        rf->started = 0;
    }
    size_t n = rf->sn;
    const double *v = rf->sv + GUARD;
    const uint64_t *at = rf->si + GUARD;
    switch (rf->opt.residue) {
    case SL_RAINFLOW_RESIDUE_DISCARD:
        break;
    case SL_RAINFLOW_RESIDUE_REPEAT:
        if (n >= 2)
            repeat_residue(rf, v, at, n);
        break;
    case SL_RAINFLOW_RESIDUE_HALF:
    case SL_RAINFLOW_RESIDUE_FULL: {
        double w = rf->opt.residue == SL_RAINFLOW_RESIDUE_HALF ? 0.5 : 1.0;
        if (rf->opt.method == SL_RAINFLOW_THREE_POINT)
            three_point_residue(rf, v, at, n, w);
        else
            for (size_t k = 0; k + 1 < n; k++)
                emit(rf, v[k], v[k + 1], at[k], at[k + 1], w);
        break;
    }
    }
    return rf->failed ? SL_RAINFLOW_ENOMEM : SL_RAINFLOW_OK;
}

const sl_rainflow_options_t *sl_rainflow_options(const sl_rainflow_t *rf)
{
    return &rf->opt;
}

const sl_rainflow_stats_t *sl_rainflow_stats(const sl_rainflow_t *rf) { return &rf->stats; }

const sl_rainflow_matrix_t *sl_rainflow_range_mean(const sl_rainflow_t *rf)
{
    return rf->range_mean.count ? &rf->range_mean : NULL;
}

const sl_rainflow_matrix_t *sl_rainflow_from_to(const sl_rainflow_t *rf)
{
    return rf->from_to.count ? &rf->from_to : NULL;
}

size_t sl_rainflow_cycles(const sl_rainflow_t *rf, const sl_rainflow_cycle_t **cycles)
{
    *cycles = rf->cycles;
    return rf->n_cycles;
}

size_t sl_rainflow_residue(const sl_rainflow_t *rf, const double **values, const uint64_t **indices)
{
    *values = rf->sv + GUARD;
    *indices = rf->si + GUARD;
    return rf->sn;
}

int sl_rainflow_range_counts(const sl_rainflow_t *rf, double *out)
{
    const sl_rainflow_matrix_t *m = sl_rainflow_range_mean(rf);
    if (!m)
        return SL_RAINFLOW_EINVAL;
    for (size_t r = 0; r < m->rows.n; r++) {
        out[r] = 0.0;
        for (size_t c = 0; c < m->cols.n; c++)
            out[r] += m->count[r * m->cols.n + c];
    }
    return SL_RAINFLOW_OK;
}

const char *sl_rainflow_method_name(sl_rainflow_method_t method)
{
    return method == SL_RAINFLOW_FOUR_POINT ? "four-point (McInnes & Meehan 2008)"
                                            : "three-point (ASTM E1049-85 5.4.4)";
}

const char *sl_rainflow_residue_name(sl_rainflow_residue_t residue)
{
    switch (residue) {
    case SL_RAINFLOW_RESIDUE_DISCARD: return "discarded";
    case SL_RAINFLOW_RESIDUE_FULL: return "counted as full cycles";
    case SL_RAINFLOW_RESIDUE_REPEAT: return "closed as a repeated history";
    case SL_RAINFLOW_RESIDUE_HALF:
    default: return "half cycles (ASTM)";
    }
}

int sl_rainflow_residue_parse(const char *text)
{
    static const char *names[] = {"half", "discard", "full", "repeat"};
    for (int k = 0; k < 4; k++)
        if (strcmp(text, names[k]) == 0)
            return k;
    return -1;
}

int sl_rainflow_method_parse(const char *text)
{
    if (strcmp(text, "three-point") == 0) return SL_RAINFLOW_THREE_POINT;
    if (strcmp(text, "four-point") == 0) return SL_RAINFLOW_FOUR_POINT;
    return -1;
}
