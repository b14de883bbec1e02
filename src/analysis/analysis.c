/* SPDX-License-Identifier: Apache-2.0 */
/* analysis.c — the streaming pass over one working cycle (analysis.h). */
#include "analysis.h"
#include "sizing_acc.h"

#include "base.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fatigue.h"
#include "progress.h"
#include "raceway_pass.h"
#include "roller_pass.h"
#include "signals.h"


/* the turning points of M (turning.h): the rainflow of these is the rainflow of the whole signal;
 * a failed spill is said in the piece's message */
static int add_reversal(sl_analysis_piece_t *p, double v)
{
    int st = sl_turning_add(&p->rev, v);
    if (st == SL_EIO)
        snprintf(p->message, sizeof p->message, "cycle '%.100s': the turning points of M cannot be spilled to a "
                 "temporary file in %.60s: %.40s", p->dc->cycle[p->c].name, sl_turning_spill_folder(), strerror(errno));
    return st;
}

/* the oscillations of q1 listed on the spectrum page: the first ones in time (by their
 * starting sample, then their end) of a range over 1e-6 deg, kept sorted */
static void keep_oscillation(sl_cycle_result_t *r, const sl_rainflow_cycle_t *c)
{
    if (fabs(c->to - c->from) * 180.0 / SL_PI < 1e-6)
        return;
    size_t n = r->n_oscillations, i = n;
    while (i > 0 && (r->oscillation[i - 1].start > c->start ||
                     (r->oscillation[i - 1].start == c->start && r->oscillation[i - 1].end > c->end)))
        i--;
    if (i >= SL_ANALYSIS_OSCILLATIONS)
        return;
    if (n == SL_ANALYSIS_OSCILLATIONS)
        n--;
    memmove(&r->oscillation[i + 1], &r->oscillation[i], (n - i) * sizeof r->oscillation[0]);
    r->oscillation[i] = *c;
    r->n_oscillations = n + 1;
}

static void on_q1_cycle(void *ctx, const sl_rainflow_cycle_t *c)
{
    keep_oscillation(ctx, c);
}

static void feed_q1(sl_analysis_piece_t *p)
{
    if (p->q1_n > 0 && p->status == SL_OK && sl_rainflow_feed(p->q1, p->q1_buf, p->q1_n) != SL_RAINFLOW_OK)
        p->status = SL_EINVAL;
    p->q1_n = 0;
}

/* the bucket of the static diagram; first: the sample begins the bucket or the piece */
static void static_point(sl_cycle_result_t *r, const sl_ringload_sample_t *x, int first)
{
    size_t bucket = x->index / r->per_bucket;
    sl_static_point_t pt = {x->m, fabs(x->fa), x->info.phase, x->index}, *b = &r->point[2 * bucket];
    if (first) {
        b[0] = b[1] = pt;
        if (bucket + 1 > r->n_points_used)
            r->n_points_used = bucket + 1;
        return;
    }
    if (pt.m > b[0].m)
        b[0] = pt;
    if (pt.fa > b[1].fa)
        b[1] = pt;
}

/* the probes: by index the sample itself, by time the nearest (the first of two as near) */
static void probe_sample(sl_cycle_result_t *r, const sl_ringload_sample_t *x, const double *row, size_t k0)
{
    for (size_t q = 0; q < r->n_probes; q++) {
        sl_probe_t *pr = &r->probe[q];
        int take = pr->by_index ? x->index == pr->k
                                : x->index == k0 || fabs(x->info.t - pr->t) < fabs(pr->found_t - pr->t);
        if (take) {
            pr->found_k = x->index;
            pr->found_t = x->info.t;
            memcpy(pr->value, row, r->n_signals * sizeof *row);
        }
    }
}

/* the cycle's own figures of sample x: the signals' peaks and traces, the static points, the collective,
 * the turning points of M and the slewing angle's oscillations */
static int cycle_sample(sl_analysis_piece_t *p, const sl_ringload_sample_t *x, int first)
{
    sl_cycle_result_t *r = &p->r;
    size_t k = x->index;
    for (size_t s = 0; s < r->n_signals; s++) {
        double v = sl_signal_value(p->sig[s], x);
        p->row[s] = v;
        sl_peak_t *pk = &r->peak[s];
        if (first) {
            *pk = (sl_peak_t){v, v, x->info.t, x->info.t, k, k};
        } else {
            if (v < pk->min) { pk->min = v; pk->t_min = x->info.t; pk->k_min = k; }
            if (v > pk->max) { pk->max = v; pk->t_max = x->info.t; pk->k_max = k; }
        }
        sl_trace_put(&r->trace, s, k, x->info.t, v, first || k % r->trace.per_bucket == 0);
    }
    static_point(r, x, first || k % r->per_bucket == 0);
    if (!p->no_collective)
        sl_collective_sample(r->collective, x->info.t, x->q[0], x->fa, x->fr, x->m);
    if (r->n_probes)
        probe_sample(r, x, p->row, p->k0);
    int st = add_reversal(p, x->m);
    if (st != SL_OK)
        return st;
    p->q1_buf[p->q1_n++] = x->q[0];
    if (p->q1_n == sizeof p->q1_buf / sizeof p->q1_buf[0])
        feed_q1(p);
    return SL_OK;
}

int sl_analysis_piece_sample(sl_analysis_piece_t *p, const sl_ringload_sample_t *x)
{
    int first = p->n_seen++ == 0;
    int st = p->candidates_only ? SL_OK : cycle_sample(p, x, first);
    if (st != SL_OK)
        return st;
    for (size_t b = 0; b < p->n_sizing; b++)
        sl_sizing_stream_sample(&p->cand[b], x);
    for (size_t d = 0; p->det && d < p->n_details; d++)
        if (p->det[d].rf)
            sl_damage_count_add(&p->det[d], p->row[p->det_signal[d]]);
    sl_diag_t d;
    if (p->hydraulics && p->status == SL_OK && sl_hydraulics_sample(p->hydraulics, p->dc, p->c, x, &d) != SL_OK) {
        p->status = d.status;
        snprintf(p->message, sizeof p->message, "%.300s", d.message);
    }
    return p->status;
}

static int on_sample(void *ctx, const sl_ringload_sample_t *x)
{
    sl_analysis_piece_t *p = ctx;
    sl_progress_samples(1); /* the progress line of a long run (progress.h; off unless the CLI enables it) */
    if (x->index < p->k0 || x->index >= p->k1)
        return SL_OK;
    int st = p->tap ? p->tap(p->tap_ctx, x) : SL_OK;
    return st == SL_OK ? sl_analysis_piece_sample(p, x) : st;
}

/* the cycle's result begun; its collective (717 KiB of exact sums to clear) only when the pass takes one */
static int result_init(sl_cycle_result_t *r, const sl_dutycycle_t *dc, size_t c, const sl_analysis_pass_t *pass,
                       int takes_collective)
{
    memset(r, 0, sizeof *r);
    r->n = sl_cycle_sample_count(&dc->cycle[c]);
    r->n_joints = dc->machine.n_bodies;
    r->n_signals = sl_signals_count(r->n_joints);
    r->peak = calloc(r->n_signals, sizeof *r->peak);
    if (!r->peak || sl_trace_init_buckets(&r->trace, r->n_signals, r->n, pass->trace_buckets) != SL_OK)
        return SL_ENOMEM;
    r->n_buckets = r->trace.n_buckets;
    r->per_bucket = r->trace.per_bucket;
    r->point = calloc(2 * r->n_buckets, sizeof *r->point);
    if (!r->point)
        return SL_ENOMEM;
    if (takes_collective) {
        r->collective = malloc(sizeof *r->collective);
        if (!r->collective)
            return SL_ENOMEM;
        sl_collective_begin(r->collective);
    }
    if (pass->n_probes) {
        r->probe = calloc(pass->n_probes, sizeof *r->probe);
        if (!r->probe)
            return SL_ENOMEM;
        r->n_probes = pass->n_probes;
        for (size_t q = 0; q < pass->n_probes; q++) {
            r->probe[q] = pass->probes[q];
            r->probe[q].found_t = INFINITY;
            r->probe[q].value = calloc(r->n_signals, sizeof *r->probe[q].value);
            if (!r->probe[q].value)
                return SL_ENOMEM;
        }
    }
    return SL_OK;
}

void sl_analysis_piece_free(sl_analysis_piece_t *p)
{
    for (size_t b = 0; p->cand && b < p->n_sizing; b++) {
        sl_sizing_stream_abort(&p->cand[b]);
        sl_trace_clear(&p->cand_cycle[b].film);
    }
    for (size_t d = 0; p->det && d < p->n_details; d++)
        sl_damage_count_abort(&p->det[d]);
    free(p->cand);
    free(p->cand_cycle);
    free(p->det);
    free(p->det_signal);
    free(p->sig);
    free(p->row);
    sl_turning_free(&p->rev);
    sl_rainflow_free(p->q1);
    sl_cycle_result_clear(&p->r);
    memset(p, 0, sizeof *p);
}

/* the counters of the structural details (the cycles outside the duty count nothing) */
static int details_begin(sl_analysis_piece_t *p, const sl_analysis_pass_t *pass, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = p->dc;
    if (!pass->detail_damage || dc->n_details == 0 || p->candidates_only) /* a detail reads the cycle's signals */
        return SL_OK;
    p->n_details = dc->n_details;
    p->det = calloc(dc->n_details, sizeof *p->det);
    p->det_signal = calloc(dc->n_details, sizeof *p->det_signal);
    if (!p->det || !p->det_signal)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "structure: out of memory");
    double w = dc->duty.present ? sl_sizing_cycles_per_hour(dc, p->c) : 0.0;
    for (size_t d = 0; w != 0.0 && d < dc->n_details; d++) {
        const sl_detail_t *det = &dc->detail[d];
        sl_fatigue_t f;
        p->det_signal[d] = sl_signals_find(p->r.n_joints, det->signal);
        int st = p->det_signal[d] >= 0
                     ? sl_fatigue_init(&f, &det->curve, det->stress_factor, 0.0, det->curve.m1, NULL)
                     : SL_EINVAL;
        if (st == SL_OK)
            st = sl_damage_count_begin(&p->det[d], &f, 1, p->k0);
        if (st != SL_OK)
            return sl_diag_set(diag, st, dc->path, 0, "damage of detail '%s' in cycle '%s' (signal %s, "
                               "rainflow and Miner) failed: %s", det->name, dc->cycle[p->c].name, det->signal,
                               sl_strerror(st));
    }
    return SL_OK;
}

static int details_end(sl_analysis_piece_t *p, const sl_analysis_pass_t *pass, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = p->dc;
    size_t nc = dc->n_cycles ? dc->n_cycles : 1;
    for (size_t d = 0; p->det && d < p->n_details; d++) {
        if (!p->det[d].rf)
            continue;
        double damage = NAN;
        int st = sl_damage_count_end(&p->det[d], &damage);
        pass->detail_damage[d * nc + p->c] = damage;
        if (st != SL_OK)
            return sl_diag_set(diag, st, dc->path, 0, "damage of detail '%s' in cycle '%s' (signal %s, "
                               "rainflow and Miner) failed: %s", dc->detail[d].name, dc->cycle[p->c].name,
                               dc->detail[d].signal, sl_strerror(st));
    }
    return SL_OK;
}

int sl_analysis_piece_begin(sl_analysis_piece_t *p, const sl_dutycycle_t *dc, size_t c, size_t k0, size_t k1,
                            const sl_analysis_pass_t *pass, sl_diag_t *diag)
{
    memset(p, 0, sizeof *p);
    p->dc = dc;
    p->c = c;
    p->k0 = k0;
    p->k1 = k1;
    sl_cycle_result_t *r = &p->r;
    p->no_collective = pass->no_collective || pass->candidates_only;
    if (result_init(r, dc, c, pass, !p->no_collective) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "cycle '%s': out of memory for the analysis", dc->cycle[c].name);
    if (k0 > k1 || k1 > r->n)
        return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "cycle '%s': samples %zu to %zu are not a piece of its %zu "
                           "samples", dc->cycle[c].name, k0, k1, r->n);
    p->n_sizing = pass->sizing ? pass->n_sizing : 0;
    p->candidates_only = pass->candidates_only;
    p->sig = calloc(r->n_signals, sizeof *p->sig);
    p->row = calloc(r->n_signals, sizeof *p->row);
    p->cand = calloc(p->n_sizing + 1, sizeof *p->cand);
    p->cand_cycle = calloc(p->n_sizing + 1, sizeof *p->cand_cycle);
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.residue = SL_RAINFLOW_RESIDUE_REPEAT; /* the cycle repeats in the duty */
    o.sink = on_q1_cycle;
    o.sink_ctx = r;
    o.first_index = k0;
    p->q1 = sl_rainflow_new(&o, NULL);
    if (!p->sig || !p->row || !p->cand || !p->cand_cycle || !p->q1)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "cycle '%s': out of memory for the analysis", dc->cycle[c].name);
    for (size_t s = 0; s < r->n_signals; s++)
        p->sig[s] = sl_signals_at(r->n_joints, s);
    p->m_index = sl_signals_find(r->n_joints, "M");
    p->tap = pass->tap;
    p->tap_ctx = pass->tap_ctx;
    if (pass->hydraulics && k0 == 0 && k1 == r->n && sl_hydraulics_takes(dc, c))
        p->hydraulics = pass->hydraulics;
    for (size_t b = 0; b < p->n_sizing; b++) {
        int st = sl_sizing_stream_begin_piece(&p->cand[b], dc, c, &pass->sizing[b], r->n, k0, &p->cand_cycle[b], diag);
        if (st != SL_OK)
            return st;
    }
    return details_begin(p, pass, diag);
}

int sl_analysis_piece_pause(sl_analysis_piece_t *p, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = p->dc;
    feed_q1(p);
    if (p->status != SL_OK)
        return sl_diag_set(diag, p->status, dc->path, 0, "cycle '%s': the rainflow count of the slewing angle "
                           "failed", dc->cycle[p->c].name);
    for (size_t b = 0; b < p->n_sizing; b++) {
        int st = sl_sizing_stream_pause(&p->cand[b], diag);
        if (st != SL_OK)
            return st;
    }
    for (size_t d = 0; p->det && d < p->n_details; d++)
        if (p->det[d].rf && sl_damage_count_pause(&p->det[d]) != SL_OK)
            return sl_diag_set(diag, p->det[d].status, dc->path, 0, "damage of detail '%s' in cycle '%s' failed: %s",
                               dc->detail[d].name, dc->cycle[p->c].name, sl_strerror(p->det[d].status));
    return SL_OK;
}

int sl_analysis_stream_range(const sl_dutycycle_t *dc, size_t c, size_t k0, size_t k1, sl_ringload_sink_t sink,
                             void *ctx, sl_diag_t *diag)
{
    if (dc->measured && dc->measured[c].present) { /* a measured history: the file's samples */
        sl_diag_clear(diag);
        return sl_measured_run_range(&dc->measured[c], k0, k1, sink, ctx, diag);
    }
    sl_ringload_t *w = sl_ringload_new(&dc->machine, diag);
    if (!w)
        return diag && diag->status ? (int)diag->status : SL_ENOMEM;
    sl_diag_clear(diag);
    int st = sl_ringload_run_range(w, &dc->cycle[c], k0, k1, sink, ctx, diag);
    sl_ringload_free(w);
    if (st != SL_OK && st != SL_ENOMEM)
        sl_diag_default_file(diag, dc->path); /* the kernel knows no file: the case is the file */
    return st;
}

int sl_analysis_stream(const sl_dutycycle_t *dc, size_t c, sl_ringload_sink_t sink, void *ctx, sl_diag_t *diag)
{
    return sl_analysis_stream_range(dc, c, 0, sl_cycle_sample_count(&dc->cycle[c]), sink, ctx, diag);
}

int sl_analysis_piece_replays(const sl_analysis_piece_t *p)
{
    for (size_t b = 0; p->k0 > 0 && p->k1 > p->k0 && b < p->n_sizing; b++)
        if (sl_sizing_stream_replays(&p->cand[b]))
            return 1;
    return 0;
}

int sl_analysis_piece_replay(sl_analysis_piece_t *p, const sl_ringload_sample_t *x)
{
    for (size_t b = 0; b < p->n_sizing; b++)
        sl_sizing_stream_replay(&p->cand[b], x);
    return SL_OK;
}

static int on_replay(void *ctx, const sl_ringload_sample_t *x)
{
    sl_analysis_piece_t *p = ctx;
    if (x->index >= p->k0)
        return SL_OK;
    return sl_analysis_piece_replay(p, x);
}

int sl_analysis_piece_run(sl_analysis_piece_t *p, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = p->dc;
    int st = SL_OK;
    if (sl_analysis_piece_replays(p)) /* the samples before, for the raceway's warm-started solves */
        st = sl_analysis_stream_range(dc, p->c, 0, p->k0, on_replay, p, diag);
    if (st == SL_OK)
        st = sl_analysis_stream_range(dc, p->c, p->k0, p->k1, on_sample, p, diag); /* the piece's samples */
    if (st != SL_OK && p->message[0])
        return sl_diag_set(diag, st, dc->path, 0, "%s", p->message);
    if (st == SL_ENOMEM && !(diag && diag->status == SL_ENOMEM))
        sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "cycle '%s': out of memory for the turning points of M",
                    dc->cycle[p->c].name);
    return st == SL_OK ? sl_analysis_piece_pause(p, diag) : st;
}

/* the turning points of another piece after p's */
static int add_reversals(void *ctx, const double *v, size_t n)
{
    int st = SL_OK;
    for (size_t i = 0; i < n && st == SL_OK; i++)
        st = add_reversal(ctx, v[i]);
    return st;
}

/* the peaks, trace, static points and probes of b after p's */
static void result_join(sl_cycle_result_t *r, const sl_cycle_result_t *b, size_t b_first)
{
    for (size_t s = 0; s < r->n_signals; s++) {
        sl_peak_t *x = &r->peak[s];
        const sl_peak_t *y = &b->peak[s];
        if (y->min < x->min) { x->min = y->min; x->t_min = y->t_min; x->k_min = y->k_min; }
        if (y->max > x->max) { x->max = y->max; x->t_max = y->t_max; x->k_max = y->k_max; }
    }
    sl_trace_join(&r->trace, &b->trace, b_first);
    for (size_t k = b_first / r->per_bucket; k < b->n_points_used && k < r->n_buckets; k++) {
        sl_static_point_t *x = &r->point[2 * k];
        const sl_static_point_t *y = &b->point[2 * k];
        if (k * r->per_bucket >= b_first || k >= r->n_points_used) {
            x[0] = y[0];
            x[1] = y[1];
            continue;
        }
        if (y[0].m > x[0].m)
            x[0] = y[0];
        if (y[1].fa > x[1].fa)
            x[1] = y[1];
    }
    if (b->n_points_used > r->n_points_used)
        r->n_points_used = b->n_points_used;
    for (size_t q = 0; q < r->n_probes && q < b->n_probes; q++) {
        sl_probe_t *x = &r->probe[q];
        const sl_probe_t *y = &b->probe[q];
        if (y->found_t == INFINITY)
            continue;
        if (x->by_index || x->found_t == INFINITY || fabs(y->found_t - x->t) < fabs(x->found_t - x->t)) {
            x->found_k = y->found_k;
            x->found_t = y->found_t;
            memcpy(x->value, y->value, r->n_signals * sizeof *x->value);
        }
    }
    for (size_t i = 0; i < b->n_oscillations; i++)
        keep_oscillation(r, &b->oscillation[i]);
    if (r->collective && b->collective) /* pieces of one pass: both or neither */
        sl_collective_join(r->collective, b->collective);
}

int sl_analysis_piece_join(sl_analysis_piece_t *p, sl_analysis_piece_t *b, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = p->dc;
    if (b->c != p->c || b->k0 != p->k1 || b->r.n != p->r.n || b->n_sizing != p->n_sizing ||
        b->n_details != p->n_details || b->r.n_probes != p->r.n_probes) {
        int st = sl_diag_set(diag, SL_EINVAL, dc->path, 0, "cycle '%s': the piece of samples %zu to %zu does not "
                             "follow the samples 0 to %zu", dc->cycle[p->c].name, b->k0, b->k1, p->k1);
        sl_analysis_piece_free(b);
        return st;
    }
    int st = SL_OK;
    if (b->n_seen == 0) { /* an empty piece adds nothing */
        sl_analysis_piece_free(b);
        return SL_OK;
    }
    result_join(&p->r, &b->r, b->k0);
    st = sl_turning_each(&b->rev, add_reversals, p);
    if (st == SL_EIO && p->message[0])
        st = sl_diag_set(diag, st, dc->path, 0, "%s", p->message);
    else if (st != SL_OK)
        st = sl_diag_set(diag, st, dc->path, 0, "cycle '%s': %s for the turning points of M", dc->cycle[p->c].name,
                         st == SL_EIO ? "the temporary file cannot be read back" : "out of memory");
    if (st == SL_OK) {
        size_t n = sl_rainflow_open_count(b->q1);
        double *v = malloc((n + 1) * sizeof *v);
        uint64_t *at = malloc((n + 1) * sizeof *at);
        int rs = v && at ? SL_RAINFLOW_OK : SL_RAINFLOW_ENOMEM;
        if (rs == SL_RAINFLOW_OK) {
            sl_rainflow_open_points(b->q1, v, at);
            rs = sl_rainflow_join(p->q1, v, at, n, b->k1);
        }
        free(v);
        free(at);
        if (rs != SL_RAINFLOW_OK)
            st = sl_diag_set(diag, rs == SL_RAINFLOW_ENOMEM ? SL_ENOMEM : SL_EINVAL, dc->path, 0, "cycle '%s': the "
                             "rainflow count of the slewing angle failed", dc->cycle[p->c].name);
    }
    for (size_t k = 0; st == SL_OK && k < p->n_sizing; k++)
        st = sl_sizing_stream_join(&p->cand[k], &b->cand[k], diag);
    for (size_t d = 0; st == SL_OK && p->det && d < p->n_details; d++)
        if (p->det[d].rf && sl_damage_count_join(&p->det[d], &b->det[d]) != SL_OK)
            st = sl_diag_set(diag, p->det[d].status, dc->path, 0, "damage of detail '%s' in cycle '%s' failed: %s",
                             dc->detail[d].name, dc->cycle[p->c].name, sl_strerror(p->det[d].status));
    p->k1 = b->k1;
    p->n_seen += b->n_seen;
    sl_analysis_piece_free(b);
    return st;
}

/* a block of turning points into the spectrum's counter */
static int feed_spectrum(void *ctx, const double *v, size_t n)
{
    return sl_rainflow_feed(ctx, v, n) == SL_RAINFLOW_OK ? SL_OK : SL_ENOMEM;
}

/* M's peaks and turning points are finite (a NaN fails the spectrum's rainflow count: that is
 * no lack of memory) */
static int moment_finite(const sl_analysis_piece_t *p)
{
    const sl_peak_t *m = &p->r.peak[p->m_index];
    if (p->n_seen > 0 && (!isfinite(m->min) || !isfinite(m->max)))
        return 0;
    return sl_turning_finite(&p->rev);
}

int sl_analysis_piece_end(sl_analysis_piece_t *p, const sl_analysis_pass_t *pass, sl_cycle_result_t *r,
                          sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = p->dc;
    int st = SL_OK;
    if (p->k0 != 0 || p->k1 != p->r.n)
        st = sl_diag_set(diag, SL_EINVAL, dc->path, 0, "cycle '%s': the pieces cover samples %zu to %zu of its %zu",
                         dc->cycle[p->c].name, p->k0, p->k1, p->r.n);
    for (size_t b = 0; st == SL_OK && b < p->n_sizing; b++) {
        const sl_sizing_t *from = p->cand[b].s; /* the candidate the piece was begun over (a state's, in a merge) */
        st = sl_sizing_stream_end(&p->cand[b], diag);
        if (st == SL_OK) { /* the raceway's figures too, ball or roller */
            sl_raceway_pass_take_cycle(pass->sizing[b].raceway, from->raceway, p->c);
            sl_roller_pass_take_cycle(pass->sizing[b].roller, from->roller, p->c);
        }
        if (st == SL_OK) { /* the record moves to the candidate */
            sl_trace_clear(&pass->sizing[b].cycle[p->c].film);
            pass->sizing[b].cycle[p->c] = p->cand_cycle[b];
            memset(&p->cand_cycle[b], 0, sizeof p->cand_cycle[b]);
        }
    }
    if (st == SL_OK)
        st = details_end(p, pass, diag);
    if (st == SL_OK && p->candidates_only) { /* no figure of the cycle's own: its result is left empty */
        *r = p->r;
        memset(&p->r, 0, sizeof p->r);
    }
    if (p->candidates_only) {
        sl_analysis_piece_free(p);
        return st;
    }
    feed_q1(p);
    if (st == SL_OK && (p->status != SL_OK || sl_rainflow_finish(p->q1) != SL_RAINFLOW_OK))
        st = sl_diag_set(diag, SL_EINVAL, dc->path, 0, "cycle '%s': the rainflow count of the slewing angle "
                         "failed", dc->cycle[p->c].name);
    if (st == SL_OK && !moment_finite(p))
        st = sl_diag_set(diag, SL_EINVAL, dc->path, 0, "cycle '%s': the tilting moment M is not a finite number "
                         "(NaN or infinite) at some sample: no spectrum of M, no check", dc->cycle[p->c].name);
    if (st == SL_OK) {
        const sl_peak_t *m = &p->r.peak[p->m_index];
        p->r.spectrum = sl_fatigue_spectrum_begin(SL_ANALYSIS_SPECTRUM_BINS, m->min, m->max, &p->r.spectrum_lo,
                                                  &p->r.spectrum_hi);
        st = p->r.spectrum ? sl_turning_each(&p->rev, feed_spectrum, p->r.spectrum) : SL_ENOMEM;
        if (st == SL_OK && sl_rainflow_finish(p->r.spectrum) != SL_RAINFLOW_OK)
            st = SL_ENOMEM;
        if (st != SL_OK) /* its values finite: only an allocation or the spill's read fails it */
            st = sl_diag_set(diag, st, dc->path, 0, "cycle '%s': %s for the spectrum of M", dc->cycle[p->c].name,
                             st == SL_EIO ? "the temporary file of the turning points of M cannot be read back"
                                          : "out of memory");
    }
    if (st == SL_OK) {
        *r = p->r;
        memset(&p->r, 0, sizeof p->r);
    }
    sl_analysis_piece_free(p);
    return st;
}

int sl_analysis_cycle(const sl_dutycycle_t *dc, size_t c, const sl_analysis_pass_t *pass,
                      sl_cycle_result_t *r, sl_diag_t *diag)
{
    sl_analysis_piece_t p;
    memset(r, 0, sizeof *r);
    int st = sl_analysis_piece_begin(&p, dc, c, 0, sl_cycle_sample_count(&dc->cycle[c]), pass, diag);
    if (st == SL_OK)
        st = sl_analysis_piece_run(&p, diag);
    if (st != SL_OK) {
        sl_analysis_piece_free(&p);
        return st;
    }
    return sl_analysis_piece_end(&p, pass, r, diag);
}

size_t sl_cycle_result_static_points(const sl_cycle_result_t *r, size_t ph, double *m, double *fa)
{
    size_t n = 0;
    for (size_t b = 0; b < r->n_points_used; b++) {
        const sl_static_point_t *pt = &r->point[2 * b];
        int first = pt[0].k <= pt[1].k ? 0 : 1;
        for (int i = 0; i < 2; i++) {
            const sl_static_point_t *q = &pt[i == 0 ? first : 1 - first];
            if (i == 1 && pt[1].k == pt[0].k)
                break;
            if (q->phase == ph) {
                m[n] = q->m;
                fa[n++] = q->fa;
            }
        }
    }
    return n;
}

void sl_cycle_result_clear(sl_cycle_result_t *r)
{
    free(r->peak);
    sl_trace_clear(&r->trace);
    free(r->point);
    free(r->collective);
    sl_rainflow_free(r->spectrum);
    for (size_t q = 0; r->probe && q < r->n_probes; q++)
        free(r->probe[q].value);
    free(r->probe);
    memset(r, 0, sizeof *r);
}
