/* SPDX-License-Identifier: Apache-2.0 */
/* trace.c — decimated plot buffers (trace.h). */
#include "trace.h"

#include <stdlib.h>
#include <string.h>

#include "status.h"

size_t sl_trace_bucket_samples(size_t n_samples)
{
    size_t per = n_samples / SL_TRACE_BUCKETS + (n_samples % SL_TRACE_BUCKETS != 0); /* ceil(n / buckets) */
    return per ? per : 1;
}

int sl_trace_init(sl_trace_t *t, size_t n_cols, size_t n_samples)
{
    return sl_trace_init_buckets(t, n_cols, n_samples, SL_TRACE_BUCKETS);
}

int sl_trace_init_buckets(sl_trace_t *t, size_t n_cols, size_t n_samples, size_t max_buckets)
{
    memset(t, 0, sizeof *t);
    if (max_buckets == 0 || max_buckets > SL_TRACE_BUCKETS)
        max_buckets = SL_TRACE_BUCKETS;
    size_t per = n_samples / max_buckets + (n_samples % max_buckets != 0);
    t->per_bucket = per ? per : 1;
    t->n_buckets = n_samples / t->per_bucket + (n_samples % t->per_bucket != 0);
    if (t->n_buckets == 0)
        t->n_buckets = 1;
    t->n_cols = n_cols;
    t->b = calloc(n_cols * t->n_buckets + 1, sizeof *t->b);
    return t->b ? SL_OK : SL_ENOMEM;
}

typedef struct {
    size_t k;
    double t, v;
} point_t;

size_t sl_trace_points(const sl_trace_t *t, size_t col, double *x, double *y)
{
    size_t n = 0;
    for (size_t k = 0; k < t->used; k++) {
        const sl_bucket_t *b = &t->b[col * t->n_buckets + k];
        point_t p[4] = {{b->k_first, b->t_first, b->first}, {b->k_lo, b->t_lo, b->lo},
                        {b->k_hi, b->t_hi, b->hi}, {b->k_last, b->t_last, b->last}};
        if (p[1].k > p[2].k) { /* the extremes in the order they occur */
            point_t q = p[1];
            p[1] = p[2];
            p[2] = q;
        }
        for (int i = 0; i < 4; i++) {
            if (i > 0 && p[i].k <= p[i - 1].k) /* the same sample as the previous point */
                continue;
            x[n] = p[i].t;
            y[n++] = p[i].v;
        }
    }
    return n;
}

void sl_trace_join(sl_trace_t *a, const sl_trace_t *b, size_t b_first)
{
    if (b->used == 0)
        return;
    for (size_t col = 0; col < a->n_cols && col < b->n_cols; col++)
        for (size_t k = b_first / a->per_bucket; k < b->used && k < a->n_buckets; k++) {
            const sl_bucket_t *y = &b->b[col * b->n_buckets + k];
            sl_bucket_t *x = &a->b[col * a->n_buckets + k];
            if (y->k_last < b_first) /* not filled by b (a zeroed bucket) */
                continue;
            if (k * a->per_bucket >= b_first || k >= a->used) { /* b's own bucket */
                *x = *y;
                continue;
            }
            if (y->lo < x->lo) { x->lo = y->lo; x->t_lo = y->t_lo; x->k_lo = y->k_lo; }
            if (y->hi > x->hi) { x->hi = y->hi; x->t_hi = y->t_hi; x->k_hi = y->k_hi; }
            x->last = y->last;
            x->t_last = y->t_last;
            x->k_last = y->k_last;
        }
    if (b->used > a->used)
        a->used = b->used;
}

void sl_trace_clear(sl_trace_t *t)
{
    free(t->b);
    memset(t, 0, sizeof *t);
}
