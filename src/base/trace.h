/* SPDX-License-Identifier: Apache-2.0 */
/* trace.h — decimated plot buffers of a streamed signal, bounded in memory.
 *
 * The n samples of a cycle fall into at most SL_TRACE_BUCKETS time buckets of equal sample
 * count (ceil(n / SL_TRACE_BUCKETS) samples each); every column of a trace keeps, per bucket,
 * its first and last samples and its minimum and maximum (the first of equal values), with
 * their times and sample indices, so that a plot spans the whole cycle.  With
 * n <= SL_TRACE_BUCKETS every bucket holds one sample: the trace is the signal itself.
 * Memory: 8 doubles and 4 indices per bucket and column, whatever n is. */
#ifndef SL_TRACE_H
#define SL_TRACE_H

#include <stddef.h>

#define SL_TRACE_BUCKETS 4096

typedef struct {
    double lo, hi, t_lo, t_hi;
    size_t k_lo, k_hi;
    double first, last, t_first, t_last;
    size_t k_first, k_last;
} sl_bucket_t;

typedef struct {
    size_t n_cols, n_buckets, per_bucket;
    size_t used;        /* buckets that hold samples */
    sl_bucket_t *b;     /* [col * n_buckets + bucket] */
} sl_trace_t;

/* The samples of one time bucket of a cycle of n_samples samples, ceil(n / SL_TRACE_BUCKETS) (1 for
 * an empty cycle): the grid a run's traces share and a split pass's pieces begin on. */
size_t sl_trace_bucket_samples(size_t n_samples);

/* A trace of n_cols columns for a stream of n_samples samples: SL_OK or SL_ENOMEM. */
int sl_trace_init(sl_trace_t *t, size_t n_cols, size_t n_samples);

/* The same on at most max_buckets buckets (0 or more than SL_TRACE_BUCKETS: SL_TRACE_BUCKETS);
 * a design study's variant, which draws nothing, keeps one. */
int sl_trace_init_buckets(sl_trace_t *t, size_t n_cols, size_t n_samples, size_t max_buckets);

/* Sample k (0-based, k in order within a bucket) at time `time` has the value v in column
 * col; first: the first value given for k's bucket (it starts the bucket). */
static inline void sl_trace_put(sl_trace_t *t, size_t col, size_t k, double time, double v, int first)
{
    size_t bucket = k / t->per_bucket;
    sl_bucket_t *b = &t->b[col * t->n_buckets + bucket];
    if (first) {
        *b = (sl_bucket_t){v, v, time, time, k, k, v, v, time, time, k, k};
        if (bucket + 1 > t->used)
            t->used = bucket + 1;
        return;
    }
    b->last = v;
    b->t_last = time;
    b->k_last = k;
    if (v < b->lo) { b->lo = v; b->t_lo = time; b->k_lo = k; }
    if (v > b->hi) { b->hi = v; b->t_hi = time; b->k_hi = k; }
}

/* Sample k (0-based, every sample in order) at time `time` has the value v in column col. */
static inline void sl_trace_add(sl_trace_t *t, size_t col, size_t k, double time, double v)
{
    sl_trace_put(t, col, k, time, v, k % t->per_bucket == 0);
}

/* The points of column col for a line plot, in time order: per bucket its first sample,
 * minimum, maximum and last sample, each sample once (one point for a bucket of one sample).
 * x and y hold SL_TRACE_POINTS(t).  Returns the number of points. */
#define SL_TRACE_POINTS(t) (4 * (t)->n_buckets)
size_t sl_trace_points(const sl_trace_t *t, size_t col, double *x, double *y);

/* Join b, the trace of the piece of the same stream that begins at sample b_first, to a, the
 * trace of the samples before it (the same grid): a bucket the two share is combined (the
 * first of equal extremes kept), b's other buckets taken over; buckets b has not filled are
 * left.  The result is the trace of one stream over both pieces. */
void sl_trace_join(sl_trace_t *a, const sl_trace_t *b, size_t b_first);

void sl_trace_clear(sl_trace_t *t);

#endif
