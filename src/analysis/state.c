/* SPDX-License-Identifier: Apache-2.0 */
/* state.c — analysis state files and their merge (state.h). */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include "state.h"
#include "sizing_acc.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "raceway_pass.h"
#include "roller_pass.h"
#include "sha256.h"

static const char magic[16] = "SLEWLIFE-STATE\n";

/* ---- the case's fingerprint --------------------------------------------------------------- */

size_t sl_state_piece_grain(const sl_dutycycle_t *dc, size_t c)
{
    size_t n = sl_cycle_sample_count(&dc->cycle[c]), grain = 1;
    for (size_t b = 0; b < dc->n_bearings; b++) {
        size_t g = dc->bearing[b].has_raceway          ? sl_raceway_piece_grain(n)
                   : dc->bearing[b].has_roller_raceway ? sl_roller_piece_grain(n)
                                                       : 1;
        grain = g > grain ? g : grain; /* each is 1 or trace.h's bucket: the largest is a multiple of all */
    }
    return grain;
}

/* the samples [k0, k1) of piece `part` of `parts` of cycle c (sl_state_compute): n part / parts
 * rounded down to the grain, the last piece to the cycle's end */
static void piece_samples(const sl_dutycycle_t *dc, size_t c, size_t part, size_t parts, size_t *k0, size_t *k1)
{
    size_t n = sl_cycle_sample_count(&dc->cycle[c]), grain = sl_state_piece_grain(dc, c);
    *k0 = (size_t)((unsigned long long)n * part / parts) / grain * grain;
    *k1 = part + 1 == parts ? n : (size_t)((unsigned long long)n * (part + 1) / parts) / grain * grain;
}

int sl_state_input_digests_piece(const sl_dutycycle_t *dc, const int *cycles, size_t part, size_t parts,
                                 sl_state_info_t *info, sl_diag_t *diag)
{
    info->n_inputs = 0;
    int st = SL_OK;
    if (dc->catalogue[0]) {
        sl_state_input_t *in = &info->input[info->n_inputs++];
        memset(in, 0, sizeof *in);
        st = sl_sha256_file(dc->catalogue, in->sha256, diag);
    }
    for (size_t c = 0; st == SL_OK && dc->measured && c < dc->n_cycles; c++) {
        const sl_measured_t *m = &dc->measured[c];
        if (!m->present)
            continue;
        if (info->n_inputs >= SL_STATE_MAX_INPUTS)
            return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "more than %d files read: an analysis state records "
                               "at most that many", SL_STATE_MAX_INPUTS);
        sl_state_input_t *in = &info->input[info->n_inputs++];
        memset(in, 0, sizeof *in);
        in->measured = 1;
        in->cycle = c;
        if (!m->light) {
            memcpy(in->sha256, m->sha256, sizeof in->sha256); /* hashed by its load */
            continue;
        }
        size_t k0 = 0, k1 = 0;
        if (!cycles || cycles[c])
            piece_samples(dc, c, part, parts, &k0, &k1);
        in->rows = 1;
        sl_measured_piece_rows(m, k0, k1, &in->first, &in->end);
        st = sl_measured_rows_sha256(m, in->first, in->end, in->sha256, diag);
    }
    return st;
}

int sl_state_input_digests(const sl_dutycycle_t *dc, sl_state_info_t *info, sl_diag_t *diag)
{
    return sl_state_input_digests_piece(dc, NULL, 0, 1, info, diag);
}

int sl_state_inputs_check(const sl_state_info_t *info, const sl_dutycycle_t *dc, const char *state,
                          sl_diag_t *diag)
{
    sl_state_info_t *now = malloc(sizeof *now);
    if (!now)
        return sl_diag_set(diag, SL_ENOMEM, state, 0, "out of memory");
    int st = sl_state_input_digests(dc, now, diag);
    if (st == SL_OK && now->n_inputs != info->n_inputs)
        st = sl_diag_set(diag, SL_EINVAL, state, 0, "the state was made from %zu files besides the case, the case "
                         "reads %zu now", info->n_inputs, now->n_inputs);
    for (size_t k = 0; st == SL_OK && k < now->n_inputs; k++) {
        const sl_state_input_t *a = &info->input[k], *b = &now->input[k];
        const char *file = b->measured ? dc->measured[b->cycle].path : dc->catalogue;
        unsigned char rows[32];
        if (a->measured != b->measured || a->cycle != b->cycle) {
            st = sl_diag_set(diag, SL_EINVAL, state, 0, "the state was made from another %s than %s as it is now",
                             b->measured ? "measured history" : "catalogue", file);
            break;
        }
        if (a->rows && a->end > dc->measured[b->cycle].n_samples)
            st = sl_diag_set(diag, SL_EINVAL, state, 0, "the state was made from another measured history than %s "
                             "as it is now (its piece read rows %zu to %zu, the file has %zu: it changed since the "
                             "piece ran)", file, a->first, a->end - 1, dc->measured[b->cycle].n_samples);
        else if (a->rows && (st = sl_measured_rows_sha256(&dc->measured[b->cycle], a->first, a->end, rows, diag)) != SL_OK)
            break;
        else if (a->rows && memcmp(a->sha256, rows, 32) != 0)
            st = sl_diag_set(diag, SL_EINVAL, state, 0, "the state was made from another measured history than %s "
                             "as it is now (the SHA-256 of its sample count, %zu now, and of rows %zu to %zu, its "
                             "piece's, differs: it changed since the piece ran)", file,
                             dc->measured[b->cycle].n_samples, a->first, a->end ? a->end - 1 : 0);
        else if (!a->rows && (b->rows || memcmp(a->sha256, b->sha256, 32) != 0))
            st = sl_diag_set(diag, SL_EINVAL, state, 0, "the state was made from another %s than %s as it is now "
                             "(its SHA-256 differs: it changed since the piece ran)", b->measured ? "measured history"
                             : "catalogue", file);
    }
    free(now);
    return st;
}

/* ---- a state in memory ------------------------------------------------------------------ */

/* the state begun over dc, its candidates shared (a merge's, n = dc->n_bearings) or, shared NULL, its own */
static int state_begin(sl_state_t *s, const sl_dutycycle_t *dc, const sl_state_info_t *info, sl_sizing_t *shared,
                       sl_diag_t *diag)
{
    memset(s, 0, sizeof *s);
    s->info = *info;
    s->info.n_pieces = 0;
    s->dc = dc;
    size_t nc = dc->n_cycles ? dc->n_cycles : 1;
    s->piece = calloc(nc, sizeof *s->piece);
    s->damage = calloc(dc->n_details * nc + 1, sizeof *s->damage);
    if (!s->piece || !s->damage)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "out of memory for the analysis state");
    if (shared) {
        s->sizing = shared;
        s->n_sizing = dc->n_bearings;
        s->shared_sizing = 1;
        return SL_OK;
    }
    if (dc->n_bearings > 0) {
        s->sizing = calloc(dc->n_bearings, sizeof *s->sizing);
        if (!s->sizing)
            return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "out of memory for the analysis state");
        s->n_sizing = dc->n_bearings;
        for (size_t b = 0; b < dc->n_bearings; b++) {
            int st = sl_sizing_begin(dc, &dc->bearing[b], &s->sizing[b], diag);
            if (st != SL_OK)
                return st;
        }
    }
    return SL_OK;
}

int sl_state_begin(sl_state_t *s, const sl_dutycycle_t *dc, const sl_state_info_t *info, sl_diag_t *diag)
{
    return state_begin(s, dc, info, NULL, diag);
}

static sl_analysis_pass_t state_pass(const sl_state_t *s)
{
    sl_analysis_pass_t pass = {.sizing = s->sizing, .n_sizing = s->n_sizing,
                               .detail_damage = s->dc->n_details > 0 ? s->damage : NULL};
    return pass;
}

sl_analysis_piece_t *sl_state_add_piece(sl_state_t *s, size_t c, size_t k0, size_t k1, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = s->dc;
    if (c >= dc->n_cycles || s->n_pieces >= dc->n_cycles) {
        sl_diag_set(diag, SL_EINVAL, dc->path, 0, "the analysis state: no cycle %zu, or one piece a cycle", c);
        return NULL;
    }
    for (size_t i = 0; i < s->n_pieces; i++)
        if (s->piece[i]->c == c) {
            sl_diag_set(diag, SL_EINVAL, dc->path, 0, "the analysis state holds cycle '%s' once", dc->cycle[c].name);
            return NULL;
        }
    size_t grain = sl_state_piece_grain(dc, c), n = sl_cycle_sample_count(&dc->cycle[c]);
    if (k0 % grain != 0 || (k1 % grain != 0 && k1 != n)) {
        sl_diag_set(diag, SL_EINVAL, dc->path, 0, "the analysis state: a piece of cycle '%s' begins and ends on its "
                    "raceway pass's time buckets (%zu samples each)", dc->cycle[c].name, grain);
        return NULL;
    }
    sl_analysis_pass_t pass = state_pass(s);
    sl_analysis_piece_t *p = calloc(1, sizeof *p);
    if (!p) {
        sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "out of memory for the analysis state");
        return NULL;
    }
    s->piece[s->n_pieces++] = p;
    s->info.n_pieces = s->n_pieces;
    if (sl_analysis_piece_begin(p, dc, c, k0, k1, &pass, diag) != SL_OK)
        return NULL;
    return p;
}

int sl_state_compute(sl_state_t *s, const int *cycles, size_t part, size_t parts, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = s->dc;
    if (parts == 0 || part >= parts)
        return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "piece %zu of %zu does not exist", part + 1, parts);
    for (size_t c = 0; c < dc->n_cycles; c++) {
        if (cycles && !cycles[c])
            continue;
        size_t k0, k1;
        piece_samples(dc, c, part, parts, &k0, &k1);
        sl_analysis_piece_t *p = sl_state_add_piece(s, c, k0, k1, diag);
        if (!p)
            return diag->status;
        int st = sl_analysis_piece_run(p, diag);
        if (st != SL_OK)
            return st;
    }
    return SL_OK;
}

void sl_state_clear(sl_state_t *s)
{
    for (size_t i = 0; s->piece && i < s->n_pieces; i++) {
        if (s->piece[i])
            sl_analysis_piece_free(s->piece[i]);
        free(s->piece[i]);
    }
    free(s->piece);
    for (size_t b = 0; !s->shared_sizing && s->sizing && b < s->n_sizing; b++)
        sl_sizing_clear(&s->sizing[b]);
    if (!s->shared_sizing)
        free(s->sizing);
    free(s->damage);
    memset(s, 0, sizeof *s);
}

/* ---- the file: fields, little-endian ------------------------------------------------------ */

typedef struct {
    FILE *f;
    const char *path;
    int failed;        /* a read or write failed, or the file ended early */
    int bad;           /* what was read makes no sense */
    sl_sha256_t *sum;  /* of every byte written or read (NULL: none kept) */
} io_t;

static void put(io_t *io, const void *p, size_t n)
{
    if (!io->failed && n > 0 && fwrite(p, 1, n, io->f) != n)
        io->failed = 1;
    sl_sha256_update(io->sum, p, n);
}

static void get(io_t *io, void *p, size_t n)
{
    if (io->failed || io->bad) {
        memset(p, 0, n);
        return;
    }
    if (n > 0 && fread(p, 1, n, io->f) != n) {
        io->failed = 1;
        memset(p, 0, n);
    }
    sl_sha256_update(io->sum, p, n);
}

/* an unsigned integer of `bytes` bytes, least significant first */
static void put_uint(io_t *io, uint64_t v, int bytes)
{
    unsigned char b[8];
    for (int i = 0; i < bytes; i++)
        b[i] = (unsigned char)(v >> (8 * i));
    put(io, b, (size_t)bytes);
}

static uint64_t get_uint(io_t *io, int bytes)
{
    unsigned char b[8];
    get(io, b, (size_t)bytes);
    uint64_t v = 0;
    for (int i = 0; i < bytes; i++)
        v |= (uint64_t)b[i] << (8 * i);
    return v;
}

static void put_u64(io_t *io, uint64_t v) { put_uint(io, v, 8); }
static uint64_t get_u64(io_t *io) { return get_uint(io, 8); }

/* a double as its IEEE 754 bits */
static void put_f64(io_t *io, double v)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    put_u64(io, bits);
}

static double get_f64(io_t *io)
{
    uint64_t bits = get_u64(io);
    double v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

/* a count read back that must not exceed limit */
static size_t get_count(io_t *io, size_t limit)
{
    uint64_t v = get_u64(io);
    if (v > limit) {
        io->bad = 1;
        return 0;
    }
    return (size_t)v;
}

/* a double read back that must be finite (extreme: or an infinity, where an extreme starts) */
static double get_real(io_t *io, int extreme)
{
    double v = get_f64(io);
    if (isnan(v) || (!extreme && !isfinite(v)))
        io->bad = 1;
    return v;
}

static void put_string(io_t *io, const char *s)
{
    size_t n = strlen(s);
    put_u64(io, n);
    put(io, s, n);
}

static void get_string(io_t *io, char *s, size_t size)
{
    size_t n = get_count(io, size - 1);
    get(io, s, n);
    s[n] = '\0';
    if (strlen(s) != n) /* a NUL inside */
        io->bad = 1;
}

/* an exact sum, its carries propagated (so one value has one form): its special part, then its
 * non-zero digits as (index, value) */
static void put_xsum(io_t *io, const sl_xsum_t *x)
{
    sl_xsum_t t;
    sl_xsum_zero(&t);
    sl_xsum_merge(&t, x); /* t = x with every digit below the top in [0, 2^32) */
    size_t n = 0;
    for (int i = 0; i < SL_XSUM_LIMBS; i++)
        n += t.limb[i] != 0;
    put_f64(io, t.special);
    put_u64(io, n);
    for (int i = 0; i < SL_XSUM_LIMBS; i++)
        if (t.limb[i] != 0) {
            put_u64(io, (uint64_t)i);
            put_u64(io, (uint64_t)t.limb[i]);
        }
}

/* the special part 0 or an infinity; the digits in increasing order, those below the top in
 * (0, 2^32), the top one below 2^32 in magnitude (a sum of doubles never nears it) */
static void get_xsum(io_t *io, sl_xsum_t *x)
{
    sl_xsum_zero(x);
    x->special = get_f64(io);
    if (!(x->special == 0.0 || isinf(x->special)))
        io->bad = 1;
    size_t n = get_count(io, SL_XSUM_LIMBS);
    long last = -1;
    for (size_t k = 0; k < n && !io->bad; k++) {
        uint64_t i = get_u64(io);
        int64_t v = (int64_t)get_u64(io);
        if ((long)i <= last || i >= SL_XSUM_LIMBS || v == 0 || v <= -(INT64_C(1) << 32) || v >= (INT64_C(1) << 32) ||
            (i < SL_XSUM_LIMBS - 1 && v < 0)) {
            io->bad = 1;
            return;
        }
        x->limb[i] = v;
        last = (long)i;
    }
}

/* an exact sum of amounts (each term >= 0): a negative sum is a forgery */
static void get_xsum_amount(io_t *io, sl_xsum_t *x)
{
    get_xsum(io, x);
    if (!io->bad && !(sl_xsum_value(x) >= 0.0))
        io->bad = 1;
}

/* ---- records, field by field --------------------------------------------------------------- */

/* what a stored field is, and what it must be when read back */
typedef enum {
    F_REAL,     /* double, finite */
    F_EXTREME,  /* double, finite or an infinity (an extreme not yet met) */
    F_AMOUNT,   /* double, finite and >= 0 (a count, a time, a damage, a magnitude) */
    F_SAFETY,   /* double, >= 0 or +infinity (a safety or a life not yet bounded) */
    F_SAMPLE,   /* size_t, a sample index of the cycle (< its samples) */
    F_PHASE,    /* size_t, a phase index of the cycle (< its phases) */
    F_COUNT,    /* size_t, a count of samples (<= the cycle's) */
    F_FLAG,     /* int, 0 or 1 */
    F_PICKS,    /* int, 0 to 6 (film picks) */
    F_ITER,     /* int, 0 to 2^24 (a count of a solve's evaluations or contacts) */
    F_PAIR,     /* int, 0 to 2 (a contact pair, 0: none) */
    F_BALL      /* int, a rolling element of the bearing (< its rows x Z) */
} field_kind_t;

typedef struct {
    size_t offset;
    field_kind_t kind;
} field_t;

/* the bounds of the cycle a record belongs to */
typedef struct {
    size_t samples, phases;
    size_t elements;   /* the bearing's rolling elements (F_BALL) */
} bounds_t;

static void put_fields(io_t *io, const void *rec, const field_t *f, size_t n)
{
    const char *base = rec;
    for (size_t i = 0; i < n; i++) {
        const void *at = base + f[i].offset;
        if (f[i].kind == F_REAL || f[i].kind == F_EXTREME || f[i].kind == F_AMOUNT || f[i].kind == F_SAFETY)
            put_f64(io, *(const double *)at);
        else if (f[i].kind == F_FLAG || f[i].kind == F_PICKS || f[i].kind == F_ITER || f[i].kind == F_PAIR ||
                 f[i].kind == F_BALL)
            put_u64(io, (uint64_t)(int64_t) * (const int *)at);
        else
            put_u64(io, *(const size_t *)at);
    }
}

static void get_fields(io_t *io, void *rec, const field_t *f, size_t n, bounds_t b)
{
    char *base = rec;
    for (size_t i = 0; i < n; i++) {
        void *at = base + f[i].offset;
        switch (f[i].kind) {
        case F_REAL:
        case F_EXTREME:
            *(double *)at = get_real(io, f[i].kind == F_EXTREME);
            break;
        case F_AMOUNT:
        case F_SAFETY: /* a pass never makes one negative (a forged -1 damage lengthened the life) */
            *(double *)at = get_real(io, f[i].kind == F_SAFETY);
            if (!(*(double *)at >= 0.0))
                io->bad = 1;
            break;
        case F_FLAG:
            *(int *)at = (int)get_count(io, 1);
            break;
        case F_PICKS:
            *(int *)at = (int)get_count(io, 6);
            break;
        case F_ITER:
            *(int *)at = (int)get_count(io, (size_t)1 << 24);
            break;
        case F_PAIR:
            *(int *)at = (int)get_count(io, 2);
            break;
        case F_BALL:
            *(int *)at = (int)get_count(io, b.elements ? b.elements - 1 : 0);
            break;
        case F_SAMPLE:
            *(size_t *)at = get_count(io, b.samples ? b.samples - 1 : 0);
            break;
        case F_PHASE:
            *(size_t *)at = get_count(io, b.phases ? b.phases - 1 : 0);
            break;
        case F_COUNT:
            *(size_t *)at = get_count(io, b.samples);
            break;
        }
    }
}

#define N_FIELDS(t) (sizeof t / sizeof t[0])

/* a candidate's cycle record (sizing.h sl_cycle_sizing_t), its film trace aside */
static const field_t cycle_fields[] = {
    {offsetof(sl_cycle_sizing_t, rolling_angle), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, revolutions), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, equivalent_load), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, oscillations), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, small_oscillations), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, full_rotations), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, max_oscillation), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, mean_oscillation), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, static_safety), F_SAFETY},
    {offsetof(sl_cycle_sizing_t, static_sample), F_SAMPLE},
    {offsetof(sl_cycle_sizing_t, bolt_force_max), F_EXTREME},
    {offsetof(sl_cycle_sizing_t, bolt_sample), F_SAMPLE},
    {offsetof(sl_cycle_sizing_t, bolt_damage), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, slewing_time), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, l10_hours), F_SAFETY},
    {offsetof(sl_cycle_sizing_t, ball_load_turning), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, load_temperature), F_REAL},
    {offsetof(sl_cycle_sizing_t, viscosity_rolling), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, static_phase), F_PHASE},
    {offsetof(sl_cycle_sizing_t, static_time), F_REAL},
    {offsetof(sl_cycle_sizing_t, static_m), F_REAL},
    {offsetof(sl_cycle_sizing_t, static_fa), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt_phase), F_PHASE},
    {offsetof(sl_cycle_sizing_t, bolt_time), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt_curve_safety), F_SAFETY},
    {offsetof(sl_cycle_sizing_t, bolt_curve_sample), F_SAMPLE},
    {offsetof(sl_cycle_sizing_t, bolt_curve_phase), F_PHASE},
    {offsetof(sl_cycle_sizing_t, bolt_curve_time), F_REAL},
    {offsetof(sl_cycle_sizing_t, in_duty), F_FLAG},
    {offsetof(sl_cycle_sizing_t, static_fr), F_REAL},
    {offsetof(sl_cycle_sizing_t, static_ref_fa), F_EXTREME},
    {offsetof(sl_cycle_sizing_t, static_ref_m), F_EXTREME},
    {offsetof(sl_cycle_sizing_t, bolt_m), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt_fa), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt_fr), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt_force_min), F_EXTREME},
    {offsetof(sl_cycle_sizing_t, service_damage), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, vdi_damage), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, fr_max), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, samples), F_COUNT},
    {offsetof(sl_cycle_sizing_t, lift_off_samples), F_COUNT},
    {offsetof(sl_cycle_sizing_t, lift_off_time), F_REAL},
    {offsetof(sl_cycle_sizing_t, lift_off_phase), F_PHASE},
    {offsetof(sl_cycle_sizing_t, reversed_samples), F_COUNT},
    {offsetof(sl_cycle_sizing_t, rule_share), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, rule_sample), F_SAMPLE},
    {offsetof(sl_cycle_sizing_t, rule_phase), F_PHASE},
    {offsetof(sl_cycle_sizing_t, rule_time), F_REAL},
    {offsetof(sl_cycle_sizing_t, rule_fa), F_REAL},
    {offsetof(sl_cycle_sizing_t, rule_fr), F_REAL},
    {offsetof(sl_cycle_sizing_t, rule_m), F_REAL},
    {offsetof(sl_cycle_sizing_t, outside_rule_samples), F_COUNT},
    {offsetof(sl_cycle_sizing_t, torque_max), F_REAL},
    {offsetof(sl_cycle_sizing_t, torque_time), F_REAL},
    {offsetof(sl_cycle_sizing_t, torque_phase), F_PHASE},
    {offsetof(sl_cycle_sizing_t, torque_sample), F_SAMPLE},
    {offsetof(sl_cycle_sizing_t, torque_unknown), F_FLAG},
    {offsetof(sl_cycle_sizing_t, gear_time[0]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_time[1]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_time[2]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_time[3]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_time[4]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_time[5]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_time[6]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_time[7]), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, gear_excursions), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, bolt2_force_max), F_EXTREME},
    {offsetof(sl_cycle_sizing_t, bolt2_force_min), F_EXTREME},
    {offsetof(sl_cycle_sizing_t, bolt2_sample), F_SAMPLE},
    {offsetof(sl_cycle_sizing_t, bolt2_phase), F_PHASE},
    {offsetof(sl_cycle_sizing_t, bolt2_time), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt2_fa), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt2_fr), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt2_m), F_REAL},
    {offsetof(sl_cycle_sizing_t, bolt2_damage), F_AMOUNT},
    {offsetof(sl_cycle_sizing_t, vdi2_damage), F_AMOUNT},
};

/* a candidate's stream (sl_sizing_stream_t): the figures it carries to the next piece; its links,
 * lubricant cache, curves and contact constants are the piece's own (sl_sizing_stream_begin_piece) */
static const field_t stream_fields[] = {
    {offsetof(sl_sizing_stream_t, k), F_COUNT},
    {offsetof(sl_sizing_stream_t, prev_load), F_REAL},
    {offsetof(sl_sizing_stream_t, prev_q1), F_REAL},
    {offsetof(sl_sizing_stream_t, prev_qd1), F_REAL},
    {offsetof(sl_sizing_stream_t, prev_t), F_REAL},
    {offsetof(sl_sizing_stream_t, phase), F_PHASE},
    {offsetof(sl_sizing_stream_t, osc_small), F_AMOUNT},
    {offsetof(sl_sizing_stream_t, osc_total), F_AMOUNT},
    {offsetof(sl_sizing_stream_t, osc_largest), F_AMOUNT},
    {offsetof(sl_sizing_stream_t, osc_full), F_AMOUNT},
    {offsetof(sl_sizing_stream_t, first_q1), F_REAL},
    {offsetof(sl_sizing_stream_t, first_qd1), F_REAL},
    {offsetof(sl_sizing_stream_t, first_load), F_REAL},
    {offsetof(sl_sizing_stream_t, prev_ft), F_REAL},
    {offsetof(sl_sizing_stream_t, first_ft), F_REAL},
    {offsetof(sl_sizing_stream_t, gear_up), F_REAL},
    {offsetof(sl_sizing_stream_t, film_head_open), F_FLAG},
    {offsetof(sl_sizing_stream_t, film_head_picks), F_PICKS},
    {offsetof(sl_sizing_stream_t, film_picks), F_PICKS},
    /* the piece's first sample, as the join's step from the sample before reads it */
    {offsetof(sl_sizing_stream_t, first.info.t), F_REAL},
    {offsetof(sl_sizing_stream_t, first.info.phase), F_PHASE},
    {offsetof(sl_sizing_stream_t, first.fa), F_REAL},
    {offsetof(sl_sizing_stream_t, first.fr), F_REAL},
    {offsetof(sl_sizing_stream_t, first.m), F_REAL},
};

static const field_t pick_fields[] = {
    {offsetof(sl_film_pick_t, fa), F_REAL}, {offsetof(sl_film_pick_t, fr), F_REAL},
    {offsetof(sl_film_pick_t, m), F_REAL},  {offsetof(sl_film_pick_t, qd1), F_REAL},
    {offsetof(sl_film_pick_t, t), F_REAL},  {offsetof(sl_film_pick_t, q), F_REAL},
    {offsetof(sl_film_pick_t, k), F_SAMPLE}, {offsetof(sl_film_pick_t, phase), F_PHASE},
};

static const field_t peak_fields[] = {
    {offsetof(sl_peak_t, min), F_EXTREME}, {offsetof(sl_peak_t, max), F_EXTREME},
    {offsetof(sl_peak_t, t_min), F_REAL},  {offsetof(sl_peak_t, t_max), F_REAL},
    {offsetof(sl_peak_t, k_min), F_SAMPLE}, {offsetof(sl_peak_t, k_max), F_SAMPLE},
};

static const field_t point_fields[] = {
    {offsetof(sl_static_point_t, m), F_REAL}, {offsetof(sl_static_point_t, fa), F_REAL},
    {offsetof(sl_static_point_t, phase), F_PHASE}, {offsetof(sl_static_point_t, k), F_SAMPLE},
};

/* a roller raceway load point of a cycle's sample (roller_pass.h sl_roller_point_t): its cycle is the
 * piece's, its source text made again from it; then its distribution (roller.h sl_roller_result_t)
 * without its rows, which follow (roller_row_fields) */
static const field_t roller_point_fields[] = {
    {offsetof(sl_roller_point_t, at_sample), F_FLAG},
    {offsetof(sl_roller_point_t, phase), F_PHASE},
    {offsetof(sl_roller_point_t, sample), F_SAMPLE},
    {offsetof(sl_roller_point_t, time), F_REAL},
    {offsetof(sl_roller_point_t, fa), F_REAL},
    {offsetof(sl_roller_point_t, fr), F_REAL},
    {offsetof(sl_roller_point_t, m), F_REAL},
    {offsetof(sl_roller_point_t, fr_t), F_REAL},
    {offsetof(sl_roller_point_t, factor), F_REAL},
    {offsetof(sl_roller_point_t, result.disp.axial), F_REAL},
    {offsetof(sl_roller_point_t, result.disp.radial), F_REAL},
    {offsetof(sl_roller_point_t, result.disp.tilt), F_REAL},
    {offsetof(sl_roller_point_t, result.disp.radial_t), F_REAL},
    {offsetof(sl_roller_point_t, result.disp.tilt_t), F_REAL},
    {offsetof(sl_roller_point_t, result.iterations), F_ITER},
    {offsetof(sl_roller_point_t, result.residual), F_REAL},
    {offsetof(sl_roller_point_t, result.floating), F_FLAG},
    {offsetof(sl_roller_point_t, result.p_max), F_REAL},
    {offsetof(sl_roller_point_t, result.p_max_row), F_PAIR},
    {offsetof(sl_roller_point_t, result.q_max), F_REAL},
    {offsetof(sl_roller_point_t, result.q_max_row), F_PAIR},
    {offsetof(sl_roller_point_t, result.safety_pressure), F_EXTREME},
    {offsetof(sl_roller_point_t, result.safety_load), F_EXTREME},
};

/* a row of a roller distribution (roller.h sl_roller_row_result_t): rollers against the row's (F_BALL:
 * the bounds' elements are the row's rollers), the slice against the model's slices (checked after) */
static const field_t roller_row_fields[] = {
    {offsetof(sl_roller_row_result_t, loaded), F_ITER},
    {offsetof(sl_roller_row_result_t, q_max), F_REAL},
    {offsetof(sl_roller_row_result_t, q_max_roller), F_BALL},
    {offsetof(sl_roller_row_result_t, q_max_psi), F_REAL},
    {offsetof(sl_roller_row_result_t, line_max), F_REAL},
    {offsetof(sl_roller_row_result_t, p_max), F_REAL},
    {offsetof(sl_roller_row_result_t, p_max_roller), F_BALL},
    {offsetof(sl_roller_row_result_t, p_max_slice), F_ITER},
    {offsetof(sl_roller_row_result_t, fa), F_REAL},
    {offsetof(sl_roller_row_result_t, fr), F_REAL},
    {offsetof(sl_roller_row_result_t, m), F_REAL},
};

/* a raceway load point of a cycle's sample (raceway_pass.h sl_raceway_point_t): its cycle is the
 * piece's, its source text made again from it; then its distribution (sl_raceway_result_t) */
static const field_t raceway_point_fields[] = {
    {offsetof(sl_raceway_point_t, at_sample), F_FLAG},
    {offsetof(sl_raceway_point_t, phase), F_PHASE},
    {offsetof(sl_raceway_point_t, sample), F_SAMPLE},
    {offsetof(sl_raceway_point_t, time), F_REAL},
    {offsetof(sl_raceway_point_t, fa), F_REAL},
    {offsetof(sl_raceway_point_t, fr), F_REAL},
    {offsetof(sl_raceway_point_t, m), F_REAL},
    {offsetof(sl_raceway_point_t, fr_t), F_REAL},
    {offsetof(sl_raceway_point_t, direction), F_REAL},
    {offsetof(sl_raceway_point_t, slew), F_REAL},
    {offsetof(sl_raceway_point_t, factor), F_REAL},
    {offsetof(sl_raceway_point_t, result.disp.axial), F_REAL},
    {offsetof(sl_raceway_point_t, result.disp.radial), F_REAL},
    {offsetof(sl_raceway_point_t, result.disp.tilt), F_REAL},
    {offsetof(sl_raceway_point_t, result.disp.radial_t), F_REAL},
    {offsetof(sl_raceway_point_t, result.disp.tilt_t), F_REAL},
    {offsetof(sl_raceway_point_t, result.iterations), F_ITER},
    {offsetof(sl_raceway_point_t, result.floating), F_FLAG},
    {offsetof(sl_raceway_point_t, result.residual), F_REAL},
    {offsetof(sl_raceway_point_t, result.loaded_contacts), F_ITER},
    {offsetof(sl_raceway_point_t, result.q_max), F_REAL},
    {offsetof(sl_raceway_point_t, result.q_max_ball), F_BALL},
    {offsetof(sl_raceway_point_t, result.q_max_pair), F_PAIR},
    {offsetof(sl_raceway_point_t, result.q_max_psi), F_REAL},
    {offsetof(sl_raceway_point_t, result.contact_angle), F_REAL},
    {offsetof(sl_raceway_point_t, result.p_max), F_REAL},
    {offsetof(sl_raceway_point_t, result.p_max_outer), F_FLAG},
    {offsetof(sl_raceway_point_t, result.a), F_REAL},
    {offsetof(sl_raceway_point_t, result.b), F_REAL},
    {offsetof(sl_raceway_point_t, result.tau0), F_REAL},
    {offsetof(sl_raceway_point_t, result.z0), F_REAL},
    {offsetof(sl_raceway_point_t, result.safety_pressure), F_EXTREME},
    {offsetof(sl_raceway_point_t, result.safety_load), F_EXTREME},
    {offsetof(sl_raceway_point_t, result.truncated), F_FLAG},
    {offsetof(sl_raceway_point_t, result.truncation), F_REAL},
    {offsetof(sl_raceway_point_t, result.truncation_ball), F_BALL},
    {offsetof(sl_raceway_point_t, result.truncation_pair), F_PAIR},
    {offsetof(sl_raceway_point_t, result.truncation_outer), F_FLAG},
    {offsetof(sl_raceway_point_t, result.reach), F_REAL},
    {offsetof(sl_raceway_point_t, result.reach_is_bound), F_FLAG},
};

/* the open points of a rainflow counter */
static int put_counter(io_t *io, const sl_rainflow_t *rf)
{
    size_t n = sl_rainflow_open_count(rf);
    double *v = malloc((n + 1) * sizeof *v);
    uint64_t *at = malloc((n + 1) * sizeof *at);
    if (!v || !at) {
        free(v);
        free(at);
        return SL_ENOMEM;
    }
    sl_rainflow_open_points(rf, v, at);
    put_u64(io, n);
    for (size_t i = 0; i < n; i++) {
        put_f64(io, v[i]);
        put_u64(io, at[i]);
    }
    free(v);
    free(at);
    return SL_OK;
}

/* a fresh counter continued by the stored open points of the samples [k0, next): finite values
 * at increasing samples of the piece */
static int get_counter(io_t *io, sl_rainflow_t *rf, uint64_t k0, uint64_t next)
{
    /* at most one open point a sample (a forged count must not size an allocation) */
    size_t n = get_count(io, next - k0 < SIZE_MAX / 16 ? (size_t)(next - k0) : SIZE_MAX / 16);
    double *v = malloc((n + 1) * sizeof *v);
    uint64_t *at = malloc((n + 1) * sizeof *at);
    int st = v && at ? SL_OK : SL_ENOMEM;
    for (size_t i = 0; st == SL_OK && i < n && !io->bad; i++) {
        v[i] = get_real(io, 0);
        at[i] = get_u64(io);
        if (at[i] < k0 || at[i] >= next || (i > 0 && at[i] <= at[i - 1]))
            io->bad = 1;
    }
    if (st == SL_OK && !io->failed && !io->bad && rf && sl_rainflow_join(rf, v, at, n, next) != SL_RAINFLOW_OK)
        io->bad = 1;
    free(v);
    free(at);
    return st;
}

/* a damage count's sums and counter (its curves are the piece's own) */
static int put_damage(io_t *io, const sl_damage_count_t *d)
{
    for (size_t i = 0; i < d->n_curves; i++)
        put_xsum(io, &d->damage[i]);
    return put_counter(io, d->rf);
}

static int get_damage(io_t *io, sl_damage_count_t *d, uint64_t k0, uint64_t next)
{
    for (size_t i = 0; i < d->n_curves; i++)
        get_xsum_amount(io, &d->damage[i]);
    return get_counter(io, d->rf, k0, next);
}

/* the buckets [b0, b1) of a trace's columns that samples [k0, k1) fill */
static void bucket_span(const sl_trace_t *t, size_t k0, size_t k1, size_t *b0, size_t *b1)
{
    *b0 = k0 / t->per_bucket;
    *b1 = k1 > k0 ? (k1 - 1) / t->per_bucket + 1 : *b0;
    if (*b1 > t->n_buckets) /* a range beyond the cycle (a damaged piece): never past the arrays */
        *b1 = t->n_buckets;
    if (*b0 > *b1)
        *b0 = *b1;
}

/* the forms of a stored bucket: untouched (zero), of one sample (lo = hi = first = last at one time
 * and sample: its value, time and sample), or in full */
enum { BUCKET_ZERO = 0, BUCKET_ONE = 1, BUCKET_FULL = 2 };

static int bucket_form(const sl_bucket_t *x)
{
    static const sl_bucket_t zero;
    if (memcmp(x, &zero, sizeof zero) == 0)
        return BUCKET_ZERO;
    sl_bucket_t one = {x->lo, x->lo, x->t_lo, x->t_lo, x->k_lo, x->k_lo, x->lo, x->lo, x->t_lo, x->t_lo, x->k_lo,
                       x->k_lo};
    return memcmp(x, &one, sizeof one) == 0 ? BUCKET_ONE : BUCKET_FULL;
}

static void put_trace(io_t *io, const sl_trace_t *t, size_t k0, size_t k1)
{
    size_t b0, b1;
    bucket_span(t, k0, k1, &b0, &b1);
    put_u64(io, t->used);
    for (size_t col = 0; col < t->n_cols; col++)
        for (size_t b = b0; b < b1; b++) {
            const sl_bucket_t *x = &t->b[col * t->n_buckets + b];
            int form = bucket_form(x);
            put_uint(io, (uint64_t)form, 1);
            if (form == BUCKET_ONE) {
                put_f64(io, x->lo);
                put_f64(io, x->t_lo);
                put_u64(io, x->k_lo);
            } else if (form == BUCKET_FULL) {
                double v[8] = {x->lo, x->hi, x->t_lo, x->t_hi, x->first, x->last, x->t_first, x->t_last};
                size_t k[4] = {x->k_lo, x->k_hi, x->k_first, x->k_last};
                for (int i = 0; i < 8; i++)
                    put_f64(io, v[i]);
                for (int i = 0; i < 4; i++)
                    put_u64(io, k[i]);
            }
        }
}

/* a bucket read back: untouched (zero: a film bucket whose samples are still picks), or its
 * samples of the piece and of the bucket, its times finite, its values finite (nan: or NaN
 * throughout, the signal of a measured cycle that was not measured) with lo <= first, last <= hi */
static int bucket_ok(const sl_bucket_t *x, size_t b, size_t per_bucket, size_t k0, size_t k1, int nan)
{
    if (bucket_form(x) == BUCKET_ZERO)
        return 1;
    size_t k[4] = {x->k_lo, x->k_hi, x->k_first, x->k_last};
    for (int i = 0; i < 4; i++)
        if (k[i] < k0 || k[i] >= k1 || k[i] / per_bucket != b)
            return 0;
    if (!isfinite(x->t_lo) || !isfinite(x->t_hi) || !isfinite(x->t_first) || !isfinite(x->t_last))
        return 0;
    if (nan && isnan(x->lo) && isnan(x->hi) && isnan(x->first) && isnan(x->last))
        return 1;
    double v[4] = {x->lo, x->hi, x->first, x->last};
    for (int i = 0; i < 4; i++)
        if (!(fabs(v[i]) < 1e300))
            return 0;
    return x->lo <= x->first && x->first <= x->hi && x->lo <= x->last && x->last <= x->hi;
}

static void get_trace(io_t *io, sl_trace_t *t, size_t k0, size_t k1, int nan)
{
    size_t b0, b1;
    bucket_span(t, k0, k1, &b0, &b1);
    t->used = get_count(io, t->n_buckets);
    if (b1 > t->n_buckets) {
        io->bad = 1;
        return;
    }
    for (size_t col = 0; col < t->n_cols && !io->bad && !io->failed; col++)
        for (size_t b = b0; b < b1; b++) {
            sl_bucket_t *x = &t->b[col * t->n_buckets + b];
            int form = (int)get_uint(io, 1);
            if (form == BUCKET_ZERO) {
                memset(x, 0, sizeof *x);
            } else if (form == BUCKET_ONE) {
                double v = get_f64(io), time = get_f64(io);
                size_t k = (size_t)get_u64(io);
                *x = (sl_bucket_t){v, v, time, time, k, k, v, v, time, time, k, k};
            } else if (form == BUCKET_FULL) {
                double *v[8] = {&x->lo, &x->hi, &x->t_lo, &x->t_hi, &x->first, &x->last, &x->t_first, &x->t_last};
                size_t *k[4] = {&x->k_lo, &x->k_hi, &x->k_first, &x->k_last};
                for (int i = 0; i < 8; i++)
                    *v[i] = get_f64(io);
                for (int i = 0; i < 4; i++)
                    *k[i] = (size_t)get_u64(io);
            } else {
                io->bad = 1;
            }
            if (!bucket_ok(x, b, t->per_bucket, k0, k1, nan))
                io->bad = 1;
        }
}

static void put_collective(io_t *io, const sl_collective_acc_t *a)
{
    put_f64(io, a->width);
    const sl_xsum_t *sums[5] = {a->time, a->revolutions, a->fa_time, a->fr_time, a->m_time};
    for (int k = 0; k < 5; k++)
        for (size_t b = 0; b < SL_COLLECTIVE_BINS; b++)
            put_xsum(io, &sums[k][b]);
    for (size_t b = 0; b < SL_COLLECTIVE_BINS; b++)
        put_f64(io, a->m_max[b]);
    put_u64(io, (uint64_t)a->started);
    for (int k = 0; k < 5; k++)
        put_f64(io, a->first[k]);
    put_f64(io, a->t_prev);
    put_f64(io, a->q1_prev);
}

static void get_collective(io_t *io, sl_collective_acc_t *a)
{
    sl_collective_begin(a);
    a->width = get_f64(io);
    sl_xsum_t *sums[5] = {a->time, a->revolutions, a->fa_time, a->fr_time, a->m_time};
    for (int k = 0; k < 5; k++)
        for (size_t b = 0; b < SL_COLLECTIVE_BINS; b++)
            get_xsum(io, &sums[k][b]);
    for (size_t b = 0; b < SL_COLLECTIVE_BINS; b++)
        a->m_max[b] = get_f64(io);
    a->started = (int)get_count(io, 1);
    for (int k = 0; k < 5; k++)
        a->first[k] = get_f64(io);
    a->t_prev = get_f64(io);
    a->q1_prev = get_f64(io);
    if (!sl_collective_valid(a)) /* widths, maxima and the carried samples as a pass makes them */
        io->bad = 1;
}

/* a working load of the bucketed life: its five components */
static void put_load(io_t *io, const sl_raceway_load_t *l)
{
    const double v[5] = {l->fa, l->fr, l->m, l->fr_t, l->m_t};
    for (int i = 0; i < 5; i++)
        put_f64(io, v[i]);
}

/* read back: finite and below 1e15 N (N m) in magnitude, as a point's loads */
static void get_load(io_t *io, sl_raceway_load_t *l)
{
    double v[5];
    for (int i = 0; i < 5; i++) {
        v[i] = get_real(io, 0);
        if (!(fabs(v[i]) < 1e15))
            io->bad = 1;
    }
    *l = (sl_raceway_load_t){v[0], v[1], v[2], v[3], v[4]};
}

/* the bucketed life of the piece (raceway_pass.c bucket_life): its closed buckets' damage (exact
 * sums), its head (the first sample's q1 and load, for the join) and its open bucket (node,
 * load, rate, rolling sums, the last sample's q1) */
static void put_bucket_life(io_t *io, const sl_raceway_stream_t *r)
{
    for (int i = 0; i < 8; i++)
        put_xsum(io, &r->damage_sum[i]);
    put_u64(io, (uint64_t)r->head);
    put_f64(io, r->head_q1);
    put_load(io, &r->head_load);
    put_u64(io, r->node_k);
    put_load(io, &r->node_load);
    put_u64(io, (uint64_t)r->node_rate_valid);
    for (int i = 0; i < 8; i++)
        put_f64(io, r->node_rate[i]);
    put_f64(io, r->roll);
    put_f64(io, r->roll_late);
    put_f64(io, r->prev_q1);
}

/* read back as a pass over samples [k0, k1) makes it: the head exactly when the piece begins after
 * the cycle's first sample and has samples, its node a sample of the piece on the bucket grid,
 * damages, rates and rolling sums finite and not negative (R_b no larger than R), angles finite */
static void get_bucket_life(io_t *io, sl_raceway_stream_t *r, size_t k0, size_t k1)
{
    for (int i = 0; i < 8; i++) {
        get_xsum(io, &r->damage_sum[i]);
        double v = sl_xsum_value(&r->damage_sum[i]);
        if (!(v >= 0.0 && v < 1e300))
            io->bad = 1;
    }
    r->head = (int)get_count(io, 1);
    r->head_q1 = get_real(io, 0);
    get_load(io, &r->head_load);
    r->node_k = get_count(io, k1 > 0 ? k1 - 1 : 0);
    get_load(io, &r->node_load);
    r->node_rate_valid = (int)get_count(io, 1);
    for (int i = 0; i < 8; i++) {
        r->node_rate[i] = get_real(io, 0);
        if (!(r->node_rate[i] >= 0.0))
            io->bad = 1;
    }
    r->roll = get_real(io, 0);
    r->roll_late = get_real(io, 0);
    r->prev_q1 = get_real(io, 0);
    size_t last = r->n_samples ? r->n_samples - 1 : 0;
    if (r->head != (k0 > 0 && k1 > k0) || (k1 > k0 && (r->node_k < k0 || (r->node_k % r->per_bucket != 0 &&
        r->node_k != last))) || !(r->roll >= 0.0 && r->roll_late >= 0.0 && r->roll_late <= r->roll))
        io->bad = 1;
}

/* a candidate's raceway pass over the piece (raceway_pass.h): its counts, governing points, p_max
 * trace and the damage's running sum; the chains and rates are the next piece's own (it replays the
 * samples before it) */
static void put_raceway_point(io_t *io, const sl_raceway_point_t *pt)
{
    put_u64(io, (uint64_t)pt->valid);
    if (pt->valid)
        put_fields(io, pt, raceway_point_fields, N_FIELDS(raceway_point_fields));
}

static void put_raceway(io_t *io, const sl_raceway_stream_t *r, const sl_analysis_piece_t *p)
{
    const sl_raceway_cycle_t *cy = r->cy;
    put_u64(io, cy->samples);
    put_u64(io, cy->solved);
    put_f64(io, cy->max_iterations);
    put_raceway_point(io, &cy->governing);
    put_raceway_point(io, &cy->truncation);
    put_u64(io, (uint64_t)r->candidates.n); /* the flexible rings' candidates (with a <structure>) */
    for (int i = 0; i < r->candidates.n; i++)
        put_raceway_point(io, &r->candidates.point[i]);
    put_trace(io, &cy->p_max, p->k0, p->k1);
    for (int i = 0; i < 8; i++)
        put_f64(io, r->damage[i]);
    if (r->bucketed && r->with_life)
        put_bucket_life(io, r);
}

/* a point read back: a sample of the piece at the duty's factor, its loads and figures in their
 * ranges, its edge scan made (a kept point is never a screened one: raceway.h), except a flexible
 * rings' candidate (screened like any sample: raceway_flexible.c solves it again) */
static void get_raceway_point(io_t *io, sl_raceway_point_t *pt, const sl_raceway_stream_t *r,
                              const sl_analysis_piece_t *p, bounds_t bd, int candidate)
{
    memset(pt, 0, sizeof *pt);
    pt->valid = (int)get_count(io, 1);
    if (!pt->valid)
        return;
    get_fields(io, pt, raceway_point_fields, N_FIELDS(raceway_point_fields), bd);
    const sl_raceway_result_t *x = &pt->result;
    pt->cycle = p->c;
    int loads = fabs(pt->fa) < 1e15 && fabs(pt->fr) < 1e15 && fabs(pt->m) < 1e15 && fabs(pt->fr_t) < 1e15;
    int figures = x->p_max >= 0.0 && x->p_max < 1e15 && x->q_max >= 0.0 && x->q_max < 1e15 && x->reach >= 0.0 &&
                  x->reach < 1e6 && x->a >= 0.0 && x->b >= 0.0 && x->residual >= 0.0 && x->safety_load > 0.0 &&
                  x->safety_pressure > 0.0 && (size_t)x->loaded_contacts <= 2 * bd.elements;
    if (!pt->at_sample || pt->sample < p->k0 || pt->sample >= p->k1 || pt->factor != r->factor ||
        (x->reach_is_bound && !candidate) || !loads || !figures)
        io->bad = 1;
    sl_raceway_point_name(pt, p->dc); /* from its cycle, phase (in range) and time: never the file's text */
}

static void get_raceway(io_t *io, sl_raceway_stream_t *r, const sl_analysis_piece_t *p, bounds_t bd)
{
    sl_raceway_cycle_t *cy = r->cy;
    size_t n = p->k1 - p->k0;
    bd.elements = (size_t)r->p->n_elements;
    cy->samples = get_count(io, n);
    cy->solved = get_count(io, n);
    cy->max_iterations = get_real(io, 0);
    /* every sample of the piece, each solved unless bucketed (sl_raceway_pass_splits), on the bucket grid when
     * bucketed (sl_raceway_piece_grain), one governing point when there are any */
    int grid = !r->bucketed || (p->k0 % r->per_bucket == 0 && (p->k1 % r->per_bucket == 0 || p->k1 == p->r.n));
    if (cy->samples != n || (r->bucketed ? cy->solved > n : cy->solved != n) || !grid ||
        !(cy->max_iterations >= 0.0 && cy->max_iterations <= 1 << 24))
        io->bad = 1;
    get_raceway_point(io, &cy->governing, r, p, bd, 0);
    get_raceway_point(io, &cy->truncation, r, p, bd, 0);
    if (cy->governing.valid != (n > 0))
        io->bad = 1;
    /* the candidates: only with a structure, each a valid point of its own sample */
    sl_raceway_candidates_t *cand = &r->candidates;
    cand->n = (int)get_count(io, r->p->acc->collect ? SL_RACEWAY_PASS_CANDIDATES : 0);
    for (int i = 0; i < cand->n; i++) {
        get_raceway_point(io, &cand->point[i], r, p, bd, 1);
        if (!cand->point[i].valid)
            io->bad = 1;
        for (int j = 0; j < i; j++)
            if (cand->point[j].sample == cand->point[i].sample)
                io->bad = 1;
    }
    get_trace(io, &cy->p_max, p->k0, p->k1, 0);
    for (int i = 0; i < 8; i++) {
        r->damage[i] = get_real(io, 0);
        if (!(r->damage[i] >= 0.0 && r->damage[i] < 1e300))
            io->bad = 1;
    }
    if (r->bucketed && r->with_life)
        get_bucket_life(io, r, p->k0, p->k1);
}

/* a roller load point (the sample, its load and its distribution, every row), when valid */
static void put_roller_point(io_t *io, const sl_roller_point_t *g)
{
    put_u64(io, (uint64_t)g->valid);
    if (!g->valid)
        return;
    put_fields(io, g, roller_point_fields, N_FIELDS(roller_point_fields));
    for (int k = 0; k < SL_ROLLER_MAX_ROWS; k++)
        put_fields(io, &g->result.row[k], roller_row_fields, N_FIELDS(roller_row_fields));
}

/* a displacement of the rings: its five components (finite when read back) */
static void put_displacement(io_t *io, const sl_raceway_displacement_t *d)
{
    const double v[5] = {d->axial, d->radial, d->tilt, d->radial_t, d->tilt_t};
    for (int i = 0; i < 5; i++)
        put_f64(io, v[i]);
}

static void get_displacement(io_t *io, sl_raceway_displacement_t *d)
{
    double v[5];
    for (int i = 0; i < 5; i++)
        v[i] = get_real(io, 0);
    *d = (sl_raceway_displacement_t){v[0], v[1], v[2], v[3], v[4]};
}

/* life rates of the roller raceways: finite, not negative (when read back) */
static void put_roller_rates(io_t *io, const double rate[SL_ROLLER_RACEWAYS])
{
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        put_f64(io, rate[i]);
}

static void get_roller_rates(io_t *io, double rate[SL_ROLLER_RACEWAYS])
{
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++) {
        rate[i] = get_real(io, 0);
        if (!(rate[i] >= 0.0))
            io->bad = 1;
    }
}

/* the split roller pass of a long cycle (roller_pass.c life_join): the piece's exact damage sums, its
 * head (the first sample's q1, load, solve and rate, for the join's step into it) and its tail (the
 * last sample's rate when held, load and q1, for the step out of it) */
static void put_roller_split(io_t *io, const sl_roller_stream_t *r)
{
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        put_xsum(io, &r->damage_sum[i]);
    put_u64(io, (uint64_t)r->head);
    put_f64(io, r->head_q1);
    put_load(io, &r->head_load);
    put_displacement(io, &r->head_warm);
    put_roller_rates(io, r->head_rate);
    put_u64(io, (uint64_t)r->rate_valid);
    put_roller_rates(io, r->rate);
    put_load(io, &r->load_before);
    put_f64(io, r->prev_q1);
}

/* read back as a split pass over samples [k0, k1) makes it: on the grid, the head exactly when the
 * piece begins after the cycle's first sample and has samples, sums, rates and angles finite, the
 * sums and rates not negative */
static void get_roller_split(io_t *io, sl_roller_stream_t *r, const sl_analysis_piece_t *p)
{
    if (p->k0 % r->grain != 0 || (p->k1 % r->grain != 0 && p->k1 != p->r.n))
        io->bad = 1;
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++) {
        get_xsum(io, &r->damage_sum[i]);
        double v = sl_xsum_value(&r->damage_sum[i]);
        if (!(v >= 0.0 && v < 1e300))
            io->bad = 1;
    }
    r->head = (int)get_count(io, 1);
    if (r->head != (p->k0 > 0 && p->k1 > p->k0))
        io->bad = 1;
    r->head_q1 = get_real(io, 0);
    get_load(io, &r->head_load);
    get_displacement(io, &r->head_warm);
    get_roller_rates(io, r->head_rate);
    r->rate_valid = (int)get_count(io, 1);
    get_roller_rates(io, r->rate);
    get_load(io, &r->load_before);
    r->prev_q1 = get_real(io, 0);
}

/* a candidate's roller raceway pass over the piece (roller_pass.h): its counts, governing point
 * (the largest utilisation), each row's peak (its largest line load: the case depth's slice), p_max
 * trace and the damage's running sum; the warm starts and rates are the next piece's own (it
 * replays the samples before it) */
static void put_roller(io_t *io, const sl_roller_stream_t *r, const sl_analysis_piece_t *p)
{
    const sl_roller_cycle_t *cy = &r->own;
    put_u64(io, cy->samples);
    put_u64(io, cy->solved);
    put_f64(io, cy->max_iterations);
    put_roller_point(io, &cy->governing);
    for (int w = 0; w < r->p->model.rows; w++)
        put_roller_point(io, &cy->row_peak[w]);
    put_trace(io, &cy->p_max, p->k0, p->k1);
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        put_f64(io, r->damage[i]);
    if (r->grain > 1)
        put_roller_split(io, r);
}

/* 1 when a roller distribution read back is one the model makes: its rows' rollers, slices and
 * figures in range (a row the model has not got all zero), the largest p_max and q_max of its rows */
static int roller_result_ok(const sl_roller_model_t *m, const sl_roller_result_t *x)
{
    static const sl_roller_row_result_t zero;
    if (x->p_max_row >= m->rows || x->q_max_row >= m->rows)
        return 0;
    for (int k = 0; k < SL_ROLLER_MAX_ROWS; k++) {
        const sl_roller_row_result_t *w = &x->row[k];
        if (k >= m->rows) {
            if (memcmp(w, &zero, sizeof zero) != 0)
                return 0;
            continue;
        }
        if (w->loaded > m->row[k].z || w->q_max_roller >= m->row[k].z || w->p_max_roller >= m->row[k].z ||
            w->p_max_slice >= m->slices || !(w->q_max >= 0.0 && w->q_max < 1e15) ||
            !(w->p_max >= 0.0 && w->p_max < 1e15) || !(w->line_max >= 0.0 && w->line_max < 1e15) ||
            !(fabs(w->fa) < 1e15 && fabs(w->fr) < 1e15 && fabs(w->m) < 1e15))
            return 0;
    }
    return x->p_max == x->row[x->p_max_row].p_max && x->q_max == x->row[x->q_max_row].q_max &&
           x->residual >= 0.0 && x->safety_load > 0.0 && x->safety_pressure > 0.0;
}

/* a roller load point read back: one when the piece has samples (a sample of the piece at the
 * duty's factor, its loads and figures in their ranges) */
static void get_roller_point(io_t *io, sl_roller_point_t *g, const sl_roller_stream_t *r, const sl_analysis_piece_t *p,
                             bounds_t bd)
{
    const sl_roller_model_t *m = &r->p->model;
    memset(g, 0, sizeof *g);
    g->valid = (int)get_count(io, 1);
    if (g->valid != (p->k1 > p->k0))
        io->bad = 1;
    if (!g->valid || io->bad)
        return;
    get_fields(io, g, roller_point_fields, N_FIELDS(roller_point_fields), bd);
    for (int k = 0; k < SL_ROLLER_MAX_ROWS; k++) {
        bounds_t rb = bd;
        rb.elements = k < m->rows ? (size_t)m->row[k].z : 1;
        get_fields(io, &g->result.row[k], roller_row_fields, N_FIELDS(roller_row_fields), rb);
    }
    g->cycle = p->c;
    int loads = fabs(g->fa) < 1e15 && fabs(g->fr) < 1e15 && fabs(g->m) < 1e15 && fabs(g->fr_t) < 1e15;
    if (!g->at_sample || g->sample < p->k0 || g->sample >= p->k1 || g->factor != r->factor || !loads ||
        !roller_result_ok(m, &g->result))
        io->bad = 1;
    if (!io->bad) /* from its cycle, phase (in range) and time: never the file's text */
        snprintf(g->source, sizeof g->source, "cycle '%.63s' / %.63s, t = %.2f s", p->dc->cycle[p->c].name,
                 p->dc->cycle[p->c].phase[g->phase].name, g->time);
}

/* read back: every sample of the piece solved, the governing point and each row's peak (its
 * largest line load) when there are samples, damages finite, >= 0 */
static void get_roller(io_t *io, sl_roller_stream_t *r, const sl_analysis_piece_t *p, bounds_t bd)
{
    sl_roller_cycle_t *cy = &r->own;
    size_t n = p->k1 - p->k0;
    cy->samples = get_count(io, n);
    cy->solved = get_count(io, n);
    cy->max_iterations = get_real(io, 0);
    if (cy->samples != n || cy->solved != n || !(cy->max_iterations >= 0.0 && cy->max_iterations <= 1 << 24))
        io->bad = 1;
    get_roller_point(io, &cy->governing, r, p, bd);
    for (int w = 0; w < r->p->model.rows && !io->bad; w++)
        get_roller_point(io, &cy->row_peak[w], r, p, bd);
    get_trace(io, &cy->p_max, p->k0, p->k1, 0);
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++) {
        r->damage[i] = get_real(io, 0);
        if (!(r->damage[i] >= 0.0 && r->damage[i] < 1e300))
            io->bad = 1;
    }
    if (r->grain > 1)
        get_roller_split(io, r, p);
}

/* a candidate's stream and its cycle record */
static int put_stream(io_t *io, const sl_sizing_stream_t *a, const sl_analysis_piece_t *p)
{
    put_fields(io, a, stream_fields, N_FIELDS(stream_fields));
    const sl_xsum_t *sums[6] = {&a->sum_p, &a->sum_theta, &a->slewing_time, &a->viscosity_rolling,
                                &a->service_damage, &a->osc_sum_range};
    for (int i = 0; i < 6; i++)
        put_xsum(io, sums[i]);
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++)
        put_xsum(io, &a->gear_time[l]);
    for (int i = 0; i < 6; i++)
        put_fields(io, &a->film_head[i], pick_fields, N_FIELDS(pick_fields));
    for (int i = 0; i < 6; i++)
        put_fields(io, &a->film_pick[i], pick_fields, N_FIELDS(pick_fields));
    put_fields(io, a->cs, cycle_fields, N_FIELDS(cycle_fields));
    if (p->dc->has_lubricant)
        put_trace(io, &a->cs->film, p->k0, p->k1);
    int st = SL_OK;
    if (a->q1)
        st = put_counter(io, a->q1);
    if (st == SL_OK && a->bolts.rf)
        st = put_damage(io, &a->bolts);
    if (st == SL_OK && a->bolts2.rf)
        st = put_damage(io, &a->bolts2);
    if (st == SL_OK && a->raceway)
        put_raceway(io, a->raceway, p);
    if (st == SL_OK && a->roller)
        put_roller(io, a->roller, p);
    return st;
}

static int get_stream(io_t *io, sl_sizing_stream_t *a, const sl_analysis_piece_t *p)
{
    bounds_t bd = {p->r.n, p->dc->cycle[p->c].n_phases, 0};
    int in_duty = a->cs->in_duty;
    get_fields(io, a, stream_fields, N_FIELDS(stream_fields), bd);
    if (a->k > p->k1 - p->k0)
        io->bad = 1;
    sl_xsum_t *sums[6] = {&a->sum_p, &a->sum_theta, &a->slewing_time, &a->viscosity_rolling, &a->service_damage,
                          &a->osc_sum_range};
    for (int i = 0; i < 6; i++) /* sums of amounts (loads to a power, angles, times, damages): never negative */
        get_xsum_amount(io, sums[i]);
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++)
        get_xsum_amount(io, &a->gear_time[l]);
    for (int i = 0; i < 6; i++)
        get_fields(io, &a->film_head[i], pick_fields, N_FIELDS(pick_fields), bd);
    for (int i = 0; i < 6; i++)
        get_fields(io, &a->film_pick[i], pick_fields, N_FIELDS(pick_fields), bd);
    get_fields(io, a->cs, cycle_fields, N_FIELDS(cycle_fields), bd);
    if (a->cs->in_duty != in_duty) /* the piece's own reading of the duty */
        io->bad = 1;
    if (p->dc->has_lubricant)
        get_trace(io, &a->cs->film, p->k0, p->k1, 0);
    int st = SL_OK;
    if (a->q1)
        st = get_counter(io, a->q1, p->k0, p->k1);
    if (st == SL_OK && a->bolts.rf)
        st = get_damage(io, &a->bolts, p->k0, p->k1);
    if (st == SL_OK && a->bolts2.rf)
        st = get_damage(io, &a->bolts2, p->k0, p->k1);
    if (st == SL_OK && a->raceway)
        get_raceway(io, a->raceway, p, bd);
    if (st == SL_OK && a->roller)
        get_roller(io, a->roller, p, bd);
    return st;
}

/* the pieces' directory: cycle, first and end sample of each */
static void put_directory(io_t *io, const sl_state_t *s)
{
    for (size_t i = 0; i < s->n_pieces; i++) {
        put_u64(io, s->piece[i]->c);
        put_u64(io, s->piece[i]->k0);
        put_u64(io, s->piece[i]->k1);
    }
}

/* a block of the turning points of M */
static int put_turning_points(void *ctx, const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        put_f64(ctx, v[i]);
    return SL_OK;
}

static int put_piece(io_t *io, const sl_analysis_piece_t *p)
{
    const sl_cycle_result_t *r = &p->r;
    const sl_dutycycle_t *dc = p->dc;
    for (size_t i = 0; i < r->n_signals; i++)
        put_fields(io, &r->peak[i], peak_fields, N_FIELDS(peak_fields));
    put_trace(io, &r->trace, p->k0, p->k1);
    size_t b0, b1;
    bucket_span(&r->trace, p->k0, p->k1, &b0, &b1);
    put_u64(io, r->n_points_used);
    for (size_t b = 2 * b0; b < 2 * b1; b++)
        put_fields(io, &r->point[b], point_fields, N_FIELDS(point_fields));
    put_u64(io, r->n_oscillations);
    for (size_t i = 0; i < r->n_oscillations; i++) {
        const sl_rainflow_cycle_t *o = &r->oscillation[i];
        put_f64(io, o->from);
        put_f64(io, o->to);
        put_f64(io, o->count);
        put_u64(io, o->start);
        put_u64(io, o->end);
    }
    put_collective(io, r->collective);
    put_u64(io, sl_turning_count(&p->rev));
    put_u64(io, (uint64_t)(p->rev.dir + 1));
    int st = sl_turning_each(&p->rev, put_turning_points, io);
    if (st == SL_OK)
        st = put_counter(io, p->q1);
    for (size_t b = 0; st == SL_OK && b < p->n_sizing; b++)
        st = put_stream(io, &p->cand[b], p);
    for (size_t d = 0; st == SL_OK && p->det && d < p->n_details; d++)
        if (p->det[d].rf)
            st = put_damage(io, &p->det[d]);
    (void)dc;
    return st;
}

/* what the writer refuses: a piece it cannot store (probes, a failure, counts still buffered) */
static int writable(const sl_state_t *s, const char *path, sl_diag_t *diag)
{
    for (size_t i = 0; i < s->n_pieces; i++) {
        const sl_analysis_piece_t *p = s->piece[i];
        if (p->r.n_probes)
            return sl_diag_set(diag, SL_EINVAL, path, 0, "an analysis state holds no probes of reference cases");
        if (p->status != SL_OK || p->q1_n || p->n_seen != p->k1 - p->k0)
            return sl_diag_set(diag, SL_EINVAL, path, 0, "the analysis state of a failed or running pass");
        for (size_t b = 0; b < p->n_sizing; b++)
            if (p->cand[b].status != SL_OK || p->cand[b].q1_n || p->cand[b].bolts.n || p->cand[b].bolts2.n ||
                (p->cand[b].raceway && p->cand[b].raceway->status != SL_OK) ||
                (p->cand[b].roller && p->cand[b].roller->status != SL_OK))
                return sl_diag_set(diag, SL_EINVAL, path, 0, "the analysis state of a failed or running pass");
        for (size_t d = 0; p->det && d < p->n_details; d++)
            if (p->det[d].status != SL_OK || p->det[d].n)
                return sl_diag_set(diag, SL_EINVAL, path, 0, "the analysis state of a failed or running pass");
    }
    return SL_OK;
}

int sl_state_write(const sl_state_t *s, FILE *f, const char *path, sl_diag_t *diag)
{
    int st = writable(s, path, diag);
    if (st != SL_OK)
        return st;
    io_t io = {f, path, 0, 0, sl_sha256_new()};
    if (!io.sum)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory for the analysis state");
    put(&io, magic, sizeof magic);
    put_uint(&io, SL_STATE_VERSION, 4);
    put_string(&io, s->info.case_path);
    put(&io, s->info.case_sha256, sizeof s->info.case_sha256);
    put_string(&io, s->info.machine);
    put_f64(&io, s->info.hours);
    put_u64(&io, s->info.n_inputs);
    for (size_t k = 0; k < s->info.n_inputs; k++) {
        put_u64(&io, (uint64_t)s->info.input[k].measured);
        put_u64(&io, s->info.input[k].cycle);
        put_u64(&io, (uint64_t)s->info.input[k].rows);
        put_u64(&io, s->info.input[k].first);
        put_u64(&io, s->info.input[k].end);
        put(&io, s->info.input[k].sha256, 32);
    }
    put_u64(&io, s->dc->n_cycles);
    put_u64(&io, s->dc->n_bearings);
    put_u64(&io, s->dc->n_details);
    put_u64(&io, s->n_pieces);
    put_directory(&io, s);
    for (size_t i = 0; st == SL_OK && i < s->n_pieces; i++)
        st = put_piece(&io, s->piece[i]);
    put(&io, "END\n", 4);
    unsigned char digest[32];
    sl_sha256_finish(io.sum, digest); /* of every byte before it */
    io.sum = NULL;
    put(&io, digest, sizeof digest);
    int err = errno;
    if (st == SL_OK && io.failed)
        st = sl_diag_set(diag, SL_EIO, path, 0, "cannot write the analysis state: %s", err ? strerror(err) : "write error");
    else if (st != SL_OK)
        st = sl_diag_set(diag, st, path, 0, "the analysis state: %s", sl_strerror(st));
    return st; /* the caller's output (output.h) removes its own temporary file on failure, nothing else */
}

/* the head: what the state says about itself, its counts and its pieces' directory (*dir: malloc'ed,
 * n_pieces rows of cycle, first and end sample; dir NULL: not kept) */
static int read_head(io_t *io, sl_state_info_t *info, uint64_t counts[3], size_t (**dir)[3], sl_diag_t *diag)
{
    char m[16];
    memset(info, 0, sizeof *info);
    get(io, m, sizeof m);
    if (io->failed || memcmp(m, magic, sizeof m) != 0)
        return sl_diag_set(diag, SL_EINVAL, io->path, 0, "not an analysis state of slewlife (no magic "
                           "'SLEWLIFE-STATE')");
    uint32_t version = (uint32_t)get_uint(io, 4);
    if (version >= 2 && version <= 8)
        return sl_diag_set(diag, SL_EINVAL, io->path, 0, "analysis state version %u (%s, written by an older "
                           "slewlife): this slewlife reads version %u only; run the pieces again with it",
                           (unsigned)version, version == 2 ? "raw records"
                           : version == 3 ? "no raceway pass, every measured history by the SHA-256 of its file"
                           : version == 4 ? "no candidates of the flexible rings"
                           : version == 5 ? "no load frame of the raceway's points"
                           : version == 6 ? "no bucketed raceway pass"
                           : version == 7 ? "no roller raceway pass"
                                          : "no split roller pass of a long cycle",
                           (unsigned)SL_STATE_VERSION);
    if (version != SL_STATE_VERSION)
        return sl_diag_set(diag, SL_EINVAL, io->path, 0, "analysis state version %u; this slewlife reads version %u",
                           (unsigned)version, (unsigned)SL_STATE_VERSION);
    get_string(io, info->case_path, sizeof info->case_path);
    get(io, info->case_sha256, sizeof info->case_sha256);
    get_string(io, info->machine, sizeof info->machine);
    info->hours = get_f64(io);
    info->n_inputs = get_count(io, SL_STATE_MAX_INPUTS);
    for (size_t k = 0; k < info->n_inputs; k++) {
        info->input[k].measured = (int)get_count(io, 1);
        info->input[k].cycle = (size_t)get_u64(io);
        info->input[k].rows = (int)get_count(io, 1);
        info->input[k].first = (size_t)get_u64(io);
        info->input[k].end = (size_t)get_u64(io);
        if (info->input[k].first > info->input[k].end || (info->input[k].rows && !info->input[k].measured))
            io->bad = 1;
        get(io, info->input[k].sha256, 32);
    }
    for (int i = 0; i < 3; i++)
        counts[i] = get_u64(io);
    for (size_t k = 0; k < info->n_inputs; k++) /* a measured history is a cycle's */
        if (info->input[k].cycle >= (info->input[k].measured ? counts[0] : 1))
            io->bad = 1;
    /* one piece a cycle at most */
    info->n_pieces = get_count(io, counts[0] < SL_STATE_MAX_PIECES ? counts[0] : SL_STATE_MAX_PIECES);
    info->first_sample = SIZE_MAX;
    size_t (*rows)[3] = dir && !io->bad ? calloc(info->n_pieces + 1, sizeof *rows) : NULL;
    if (dir && !io->bad && !rows)
        return sl_diag_set(diag, SL_ENOMEM, io->path, 0, "out of memory for the analysis state");
    for (size_t i = 0; i < info->n_pieces && !io->bad && !io->failed; i++) {
        size_t row[3];
        row[0] = get_count(io, counts[0] ? counts[0] - 1 : 0);
        row[1] = (size_t)get_u64(io);
        row[2] = (size_t)get_u64(io);
        if (row[1] > row[2])
            io->bad = 1;
        if (rows)
            memcpy(rows[i], row, sizeof row);
        if (row[1] < info->first_sample)
            info->first_sample = row[1];
    }
    if (dir)
        *dir = rows;
    /* the hours as a user would give them: 0 (not given) up to a million (a century and more) */
    if (io->failed || io->bad || !(info->hours >= 0.0 && info->hours <= 1e6))
        return sl_diag_set(diag, SL_EINVAL, io->path, 0, "the analysis state is truncated or damaged");
    return SL_OK;
}

/* a state file for reading: a regular file only (a FIFO would block the read, a device never ends) */
static FILE *open_state(const char *path, sl_diag_t *diag)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    struct stat sb;
    if (fd < 0) {
        sl_diag_set(diag, SL_EIO, path, 0, "cannot read the analysis state: %s", strerror(errno));
        return NULL;
    }
    if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        close(fd);
        sl_diag_set(diag, SL_EINVAL, path, 0, "not an analysis state: not a regular file (a FIFO, a device or a "
                    "folder)");
        return NULL;
    }
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        close(fd);
        sl_diag_set(diag, SL_EIO, path, 0, "cannot read the analysis state: %s", strerror(errno));
    }
    return f;
}

int sl_state_read_info(const char *path, sl_state_info_t *info, sl_diag_t *diag)
{
    FILE *f = open_state(path, diag);
    if (!f)
        return diag ? diag->status : SL_EIO;
    io_t io = {f, path, 0, 0, NULL};
    uint64_t counts[3];
    int st = read_head(&io, info, counts, NULL, diag);
    fclose(f);
    return st;
}

/* the peaks read back as a user's figures would be checked: of the piece's own samples and times,
 * finite and below 1e15 in SI units (a computed cycle's every signal is finite: the kernel
 * refuses others); a measured cycle's signal that was not measured is NaN throughout, min
 * and max alike (measured.c: never a zero) */
static int peaks_ok(const sl_cycle_result_t *r, const sl_dutycycle_t *dc, size_t c, size_t k0, size_t k1)
{
    int measured = dc->measured && dc->measured[c].present;
    for (size_t i = 0; k1 > k0 && i < r->n_signals; i++) {
        const sl_peak_t *pk = &r->peak[i];
        if (pk->k_min < k0 || pk->k_min >= k1 || pk->k_max < k0 || pk->k_max >= k1 || !isfinite(pk->t_min) ||
            !isfinite(pk->t_max))
            return 0;
        if (measured && isnan(pk->min) && isnan(pk->max))
            continue;
        if (!(fabs(pk->min) < 1e15 && fabs(pk->max) < 1e15 && pk->min <= pk->max))
            return 0;
    }
    return 1;
}

/* the peaks as stored: NaN let through here for peaks_ok to judge (a measured cycle's unmeasured signal) */
static void get_peak(io_t *io, sl_peak_t *pk, bounds_t bd)
{
    pk->min = get_f64(io);
    pk->max = get_f64(io);
    pk->t_min = get_real(io, 0);
    pk->t_max = get_real(io, 0);
    pk->k_min = get_count(io, bd.samples ? bd.samples - 1 : 0);
    pk->k_max = get_count(io, bd.samples ? bd.samples - 1 : 0);
}

static int get_piece(io_t *io, sl_state_t *s, const size_t row[3], sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = s->dc;
    size_t c = row[0], k0 = row[1], k1 = row[2], n = sl_cycle_sample_count(&dc->cycle[c]);
    if (k1 > n)
        return sl_diag_set(diag, SL_EINVAL, io->path, 0, "the analysis state is truncated or damaged: its piece of "
                           "samples %zu to %zu lies beyond cycle %zu of %s (%zu samples)", k0, k1, c, dc->path, n);
    sl_analysis_piece_t *p = sl_state_add_piece(s, c, k0, k1, diag);
    if (!p)
        return diag->status;
    sl_cycle_result_t *r = &p->r;
    bounds_t bd = {n, dc->cycle[c].n_phases, 0};
    int measured = dc->measured && dc->measured[c].present;
    p->n_seen = k1 - k0;
    for (size_t i = 0; i < r->n_signals; i++)
        get_peak(io, &r->peak[i], bd);
    if (!peaks_ok(r, dc, c, k0, k1))
        io->bad = 1;
    get_trace(io, &r->trace, k0, k1, measured);
    size_t b0, b1;
    bucket_span(&r->trace, k0, k1, &b0, &b1);
    r->n_points_used = get_count(io, r->n_buckets);
    static const sl_static_point_t zero;
    for (size_t b = 2 * b0; b < 2 * b1 && b < 2 * r->n_buckets && !io->bad; b++) {
        sl_static_point_t *pt = &r->point[b];
        get_fields(io, pt, point_fields, N_FIELDS(point_fields), bd);
        if (memcmp(pt, &zero, sizeof zero) != 0 && (pt->k < k0 || pt->k >= k1 || pt->k / r->per_bucket != b / 2))
            io->bad = 1;
    }
    r->n_oscillations = get_count(io, SL_ANALYSIS_OSCILLATIONS);
    for (size_t i = 0; i < r->n_oscillations; i++) {
        sl_rainflow_cycle_t *o = &r->oscillation[i];
        o->from = get_real(io, 0);
        o->to = get_real(io, 0);
        o->count = get_real(io, 0);
        o->start = get_u64(io);
        o->end = get_u64(io);
        if (!(o->count == 0.5 || o->count == 1.0) || o->start >= k1 || o->end >= k1)
            io->bad = 1;
    }
    get_collective(io, r->collective);
    size_t n_rev = get_count(io, k1 - k0);
    sl_turning_free(&p->rev);
    p->rev.dir = (int)get_count(io, 2) - 1;
    int st = SL_OK;
    for (size_t i = 0; i < n_rev && st == SL_OK; i++)
        st = sl_turning_append(&p->rev, get_real(io, 0)); /* as stored: the list of the piece's pass */
    if (st == SL_EIO)
        return sl_diag_set(diag, st, io->path, 0, "the turning points of M cannot be spilled to a temporary file: %s",
                           strerror(errno));
    if (st != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, io->path, 0, "out of memory for the analysis state");
    st = get_counter(io, p->q1, k0, k1);
    for (size_t b = 0; st == SL_OK && b < p->n_sizing && !io->bad; b++)
        st = get_stream(io, &p->cand[b], p);
    for (size_t d = 0; st == SL_OK && p->det && d < p->n_details && !io->bad; d++)
        if (p->det[d].rf)
            st = get_damage(io, &p->det[d], k0, k1);
    if (st != SL_OK)
        return sl_diag_set(diag, st, io->path, 0, "the analysis state: %s", sl_strerror(st));
    return SL_OK;
}

static const char damaged[] = "the analysis state is truncated or damaged (a field out of its range, or its SHA-256 "
                              "does not match its content)";

/* read a whole state over dc, its candidates shared (a merge's) or its own (shared NULL) */
static int state_read(const char *path, const sl_dutycycle_t *dc, sl_sizing_t *shared, sl_state_t *s,
                      sl_diag_t *diag)
{
    memset(s, 0, sizeof *s);
    FILE *f = open_state(path, diag);
    if (!f)
        return diag ? diag->status : SL_EIO;
    io_t io = {f, path, 0, 0, sl_sha256_new()};
    sl_state_info_t *info = malloc(sizeof *info);
    size_t (*dir)[3] = NULL;
    if (!io.sum || !info) {
        unsigned char unused[32];
        fclose(f);
        sl_sha256_finish(io.sum, unused);
        free(info);
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory for the analysis state");
    }
    uint64_t counts[3];
    int st = read_head(&io, info, counts, &dir, diag);
    if (st == SL_OK && (counts[0] != dc->n_cycles || counts[1] != dc->n_bearings || counts[2] != dc->n_details))
        st = sl_diag_set(diag, SL_EINVAL, path, 0, "the analysis state was not made from %s as it is now (cycles, "
                         "candidates or details differ)", dc->path);
    if (st == SL_OK)
        st = state_begin(s, dc, info, shared, diag);
    for (size_t i = 0; st == SL_OK && i < info->n_pieces && !io.bad && !io.failed; i++)
        st = get_piece(&io, s, dir[i], diag);
    char end[4];
    get(&io, end, sizeof end);
    unsigned char want[32], got[32];
    sl_sha256_finish(io.sum, want); /* of every byte before the digest */
    io.sum = NULL;
    get(&io, got, sizeof got);
    if (st == SL_OK && (io.failed || io.bad || memcmp(end, "END\n", 4) != 0 || fgetc(f) != EOF ||
                        memcmp(want, got, sizeof got) != 0))
        st = sl_diag_set(diag, SL_EINVAL, path, 0, "%s", damaged);
    fclose(f);
    free(dir);
    free(info);
    return st;
}

int sl_state_read(const char *path, const sl_dutycycle_t *dc, sl_state_t *s, sl_diag_t *diag)
{
    return state_read(path, dc, NULL, s, diag);
}

/* ---- the merge ------------------------------------------------------------------------------ */

int sl_state_merge_begin(sl_state_merge_t *m, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    memset(m, 0, sizeof *m);
    m->dc = dc;
    size_t nc = dc->n_cycles ? dc->n_cycles : 1;
    m->acc = calloc(nc, sizeof *m->acc);
    m->acc_state = calloc(nc, sizeof *m->acc_state);
    m->owner = calloc(nc, sizeof *m->owner);
    m->sizing = calloc(dc->n_bearings + 1, sizeof *m->sizing);
    if (!m->acc || !m->acc_state || !m->owner || !m->sizing)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "out of memory for the merge");
    for (size_t b = 0; b < dc->n_bearings; b++) {
        m->n_sizing = b + 1;
        int st = sl_sizing_begin(dc, &dc->bearing[b], &m->sizing[b], diag);
        if (st != SL_OK)
            return st;
    }
    return SL_OK;
}

void sl_state_merge_clear(sl_state_merge_t *m)
{
    size_t nc = m->dc && m->dc->n_cycles ? m->dc->n_cycles : 1;
    for (size_t c = 0; m->acc && c < nc; c++)
        if (m->acc[c]) {
            sl_analysis_piece_free(m->acc[c]);
            free(m->acc[c]);
        }
    for (size_t i = 0; i < m->n_pending; i++) {
        sl_analysis_piece_free(m->pending[i]);
        free(m->pending[i]);
    }
    for (size_t i = 0; i < m->n_seen; i++)
        free(m->seen[i].name);
    for (size_t b = 0; m->sizing && b < m->n_sizing; b++)
        sl_sizing_clear(&m->sizing[b]);
    free(m->sizing);
    free(m->acc);
    free(m->acc_state);
    free(m->owner);
    free(m->pending);
    free(m->pending_state);
    free(m->seen);
    memset(m, 0, sizeof *m);
}

/* the piece p of state i joins cycle c's accumulator, whose end it begins at (p is taken) */
static int merge_join(sl_state_merge_t *m, sl_analysis_piece_t *p, size_t i, sl_diag_t *diag)
{
    size_t c = p->c;
    m->acc_state[c] = i;
    if (!m->acc[c]) {
        m->acc[c] = p;
        return SL_OK;
    }
    int st = sl_analysis_piece_join(m->acc[c], p, diag); /* frees p's content */
    free(p);
    return st;
}

/* the pending pieces that now follow their cycle's accumulator join it, until none does */
static int merge_drain(sl_state_merge_t *m, sl_diag_t *diag)
{
    int joined = 1, st = SL_OK;
    while (joined && st == SL_OK) {
        joined = 0;
        for (size_t k = 0; k < m->n_pending && st == SL_OK; k++) {
            sl_analysis_piece_t *p = m->pending[k];
            size_t end = m->acc[p->c] ? m->acc[p->c]->k1 : 0;
            if (p->k0 != end)
                continue;
            size_t i = m->pending_state[k];
            m->pending[k] = m->pending[m->n_pending - 1];
            m->pending_state[k] = m->pending_state[m->n_pending - 1];
            m->n_pending--;
            st = merge_join(m, p, i, diag);
            joined = 1;
        }
    }
    return st;
}

/* the piece of cycle c overlaps the samples before (their end: end) */
static int overlap(const sl_state_merge_t *m, const sl_analysis_piece_t *p, size_t i, size_t end, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = m->dc;
    return sl_diag_set(diag, SL_EINVAL, m->seen[i].name, 0, "cycle '%s': samples %zu to %zu overlap the piece of %s "
                       "(to %zu)", dc->cycle[p->c].name, p->k0, p->k1, m->seen[m->acc_state[p->c]].name, end);
}

/* the piece p of state i (taken): joined when it follows its cycle's samples so far, else kept for later */
static int merge_piece(sl_state_merge_t *m, sl_analysis_piece_t *p, size_t i, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = m->dc;
    size_t c = p->c, end = m->acc[c] ? m->acc[c]->k1 : 0;
    int first = !m->acc[c];
    for (size_t k = 0; first && k < m->n_pending; k++)
        first = m->pending[k]->c != c;
    if (first)
        m->owner[c] = i;
    int st = SL_OK;
    if (strcmp(m->seen[i].machine, m->seen[m->owner[c]].machine) != 0)
        st = sl_diag_set(diag, SL_EINVAL, m->seen[i].name, 0, "cycle '%s' is in the states of two machines ('%s' "
                         "and '%s')", dc->cycle[c].name, m->seen[m->owner[c]].machine, m->seen[i].machine);
    else if (p->k1 == p->k0) { /* no samples: it adds nothing, wherever it lies */
        sl_analysis_piece_free(p);
        free(p);
        return SL_OK;
    } else if (p->k0 < end)
        st = overlap(m, p, i, end, diag);
    else if (p->k0 == end)
        return merge_join(m, p, i, diag) == SL_OK ? merge_drain(m, diag) : (int)diag->status;
    if (st != SL_OK) {
        sl_analysis_piece_free(p);
        free(p);
        return st;
    }
    if (m->n_pending == m->cap_pending) { /* it comes early: it waits for the samples before it */
        size_t cap = m->cap_pending ? 2 * m->cap_pending : 16;
        sl_analysis_piece_t **np = realloc(m->pending, cap * sizeof *np);
        size_t *ns = np ? realloc(m->pending_state, cap * sizeof *ns) : NULL;
        if (np)
            m->pending = np;
        if (ns)
            m->pending_state = ns;
        if (!np || !ns) {
            sl_analysis_piece_free(p);
            free(p);
            return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "out of memory for the merge");
        }
        m->cap_pending = cap;
    }
    m->pending[m->n_pending] = p;
    m->pending_state[m->n_pending++] = i;
    return SL_OK;
}

/* the state holds a piece of a cycle the duty uses */
static int covers_used(const sl_state_t *s, const sl_dutycycle_t *dc)
{
    for (size_t k = 0; k < s->n_pieces; k++)
        for (size_t u = 0; u < dc->duty.n_uses; u++)
            if (dc->duty.use[u].cycle == s->piece[k]->c)
                return 1;
    return 0;
}

int sl_state_merge_add(sl_state_merge_t *m, sl_state_t *s, const char *name, sl_diag_t *diag)
{
    if (m->n_seen == m->cap_seen) {
        size_t cap = m->cap_seen ? 2 * m->cap_seen : 16;
        sl_state_seen_t *ns = realloc(m->seen, cap * sizeof *ns);
        if (!ns)
            return sl_diag_set(diag, SL_ENOMEM, name, 0, "out of memory for the merge");
        m->seen = ns;
        m->cap_seen = cap;
    }
    size_t i = m->n_seen;
    sl_state_seen_t *v = &m->seen[i];
    memset(v, 0, sizeof *v);
    v->name = strdup(name);
    if (!v->name)
        return sl_diag_set(diag, SL_ENOMEM, name, 0, "out of memory for the merge");
    m->n_seen++;
    snprintf(v->machine, sizeof v->machine, "%s", s->info.machine);
    v->hours = s->info.hours;
    v->n_pieces = s->n_pieces;
    v->covers_used = covers_used(s, m->dc);
    int st = SL_OK;
    for (size_t k = 0; k < s->n_pieces; k++) {
        sl_analysis_piece_t *p = s->piece[k];
        s->piece[k] = NULL;
        if (st == SL_OK)
            st = merge_piece(m, p, i, diag);
        else {
            sl_analysis_piece_free(p);
            free(p);
        }
    }
    s->n_pieces = 0;
    return st;
}

/* two heads that name the same files (the digests the merge checked, and those the whole read found) */
static int same_inputs(const sl_state_info_t *a, const sl_state_info_t *b)
{
    if (a->n_inputs != b->n_inputs)
        return 0;
    for (size_t k = 0; k < a->n_inputs; k++) {
        const sl_state_input_t *x = &a->input[k], *y = &b->input[k];
        if (x->measured != y->measured || x->cycle != y->cycle || x->rows != y->rows || x->first != y->first ||
            x->end != y->end || memcmp(x->sha256, y->sha256, 32) != 0)
            return 0;
    }
    return 1;
}

int sl_state_merge_read(sl_state_merge_t *m, const char *path, sl_diag_t *diag)
{
    /* every file the piece read is the one the case reads now, byte for byte: checked on the head
     * first, so that a state of another catalogue is named so (its records no longer fit the
     * candidates: read whole, it was "truncated or damaged") */
    sl_state_info_t *head = malloc(sizeof *head);
    if (!head)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory for the analysis state");
    int st = sl_state_read_info(path, head, diag);
    if (st == SL_OK)
        st = sl_state_inputs_check(head, m->dc, path, diag);
    if (st != SL_OK) {
        free(head);
        return st;
    }
    sl_state_t s;
    st = state_read(path, m->dc, m->sizing, &s, diag);
    if (st == SL_OK && !same_inputs(head, &s.info)) /* the file changed between the two reads */
        st = sl_diag_set(diag, SL_EINVAL, path, 0, "the analysis state changed while it was read");
    free(head);
    if (st == SL_OK)
        st = sl_state_merge_add(m, &s, path, diag);
    sl_state_clear(&s);
    return st;
}

/* the number of machines the states name */
static size_t machine_count(const sl_state_merge_t *m)
{
    size_t n_machines = 0;
    for (size_t i = 0; i < m->n_seen; i++) {
        int first = 1;
        for (size_t j = 0; j < i; j++)
            first &= strcmp(m->seen[i].machine, m->seen[j].machine) != 0;
        n_machines += first;
    }
    return n_machines;
}

/* every state holds a piece, and in a fleet a piece of a cycle the duty uses: a machine's
 * hours go only to the uses its pieces cover (a state that covers none would dilute the
 * other machines' shares) */
static int used_cycles_check(const sl_state_merge_t *m, sl_diag_t *diag)
{
    int fleet = machine_count(m) >= 2;
    for (size_t i = 0; i < m->n_seen; i++) {
        const sl_state_seen_t *v = &m->seen[i];
        if (v->n_pieces == 0)
            return sl_diag_set(diag, SL_EINVAL, v->name, 0, "the state of machine '%s' holds no piece of any cycle: "
                               "nothing to merge", v->machine);
        if (fleet && !v->covers_used)
            return sl_diag_set(diag, SL_EINVAL, v->name, 0, "the state of machine '%s' covers no cycle the duty "
                               "uses: its %g h would dilute the other machines' shares (run it with --cycle= a cycle "
                               "of the duty)", v->machine, v->hours);
    }
    return SL_OK;
}

/* the fleet's duty: each machine's uses scaled to its share of the machines' hours */
static int fleet_duty(const sl_state_merge_t *m, sl_diag_t *diag)
{
    sl_dutycycle_t *dc = m->dc;
    if (machine_count(m) < 2)
        return SL_OK; /* one machine's history: the case's duty */
    double hours_all = 0.0;
    for (size_t i = 0; i < m->n_seen; i++) {
        if (!(m->seen[i].hours > 0.0))
            return sl_diag_set(diag, SL_EINVAL, m->seen[i].name, 0, "a fleet merge needs each machine's operating "
                               "hours (run --hours) and machine '%s' has none", m->seen[i].machine);
        hours_all += m->seen[i].hours;
    }
    double share[SL_DUTY_MAX_USES]; /* the case's shares, before any is scaled */
    for (size_t u = 0; u < dc->duty.n_uses; u++)
        share[u] = dc->duty.use[u].share;
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        sl_use_t *use = &dc->duty.use[u];
        if (use->cycle == (size_t)-1)
            return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "a fleet merge takes a duty of working cycles only (a "
                               "load spectrum belongs to no machine)");
        const char *machine = m->seen[m->owner[use->cycle]].machine;
        double hours = 0.0, case_share = 0.0; /* the machine's hours (its pieces') and its uses' shares in the case */
        for (size_t i = 0; i < m->n_seen; i++)
            if (strcmp(m->seen[i].machine, machine) == 0)
                hours += m->seen[i].hours;
        for (size_t v = 0; v < dc->duty.n_uses; v++)
            if (strcmp(m->seen[m->owner[dc->duty.use[v].cycle]].machine, machine) == 0)
                case_share += share[v];
        use->share = share[u] / case_share * (hours / hours_all); /* time share = the machine's hours share */
    }
    return SL_OK;
}

/* cycle c is not whole: what is missing, or which piece overlaps which */
static int incomplete(const sl_state_merge_t *m, size_t c, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = m->dc;
    size_t end = m->acc[c] ? m->acc[c]->k1 : 0, n = sl_cycle_sample_count(&dc->cycle[c]);
    const sl_analysis_piece_t *next = NULL;
    size_t state = 0;
    for (size_t k = 0; k < m->n_pending; k++)
        if (m->pending[k]->c == c && (!next || m->pending[k]->k0 < next->k0)) {
            next = m->pending[k];
            state = m->pending_state[k];
        }
    if (!m->acc[c] && !next)
        return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "no state holds cycle '%s'", dc->cycle[c].name);
    if (next && next->k0 < end)
        return overlap(m, next, state, end, diag);
    if (next)
        return sl_diag_set(diag, SL_EINVAL, m->seen[state].name, 0, "cycle '%s': samples %zu to %zu leave a gap after "
                           "sample %zu (no state holds samples %zu to %zu)", dc->cycle[c].name, next->k0, next->k1,
                           end, end, next->k0);
    return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "cycle '%s': the states end at sample %zu of its %zu",
                       dc->cycle[c].name, end, n);
}

int sl_state_merge_end(sl_state_merge_t *m, sl_cycle_result_t *cycle, sl_sizing_t *sizing, double *damage,
                       sl_diag_t *diag)
{
    sl_dutycycle_t *dc = m->dc;
    int rc = used_cycles_check(m, diag);
    for (size_t c = 0; rc == SL_OK && c < dc->n_cycles; c++) {
        if (!m->acc[c] || m->acc[c]->k1 != sl_cycle_sample_count(&dc->cycle[c])) {
            rc = incomplete(m, c, diag);
            break;
        }
        sl_analysis_pass_t pass = {.sizing = sizing, .n_sizing = dc->n_bearings,
                                   .detail_damage = dc->n_details > 0 ? damage : NULL};
        rc = sl_analysis_piece_end(m->acc[c], &pass, &cycle[c], diag); /* frees the piece's content */
        free(m->acc[c]);
        m->acc[c] = NULL;
    }
    for (size_t k = 0; rc == SL_OK && k < m->n_pending; k++) /* a piece left over lies inside the whole */
        rc = overlap(m, m->pending[k], m->pending_state[k], sl_cycle_sample_count(&dc->cycle[m->pending[k]->c]),
                     diag);
    if (rc == SL_OK)
        rc = fleet_duty(m, diag);
    return rc;
}

int sl_state_merge(sl_state_t *st, const char *const *names, size_t n, sl_dutycycle_t *dc,
                   sl_cycle_result_t *cycle, sl_sizing_t *sizing, double *damage, sl_diag_t *diag)
{
    sl_state_merge_t m;
    int rc = sl_state_merge_begin(&m, dc, diag);
    for (size_t i = 0; rc == SL_OK && i < n; i++)
        rc = sl_state_merge_add(&m, &st[i], names[i], diag);
    if (rc == SL_OK)
        rc = sl_state_merge_end(&m, cycle, sizing, damage, diag);
    sl_state_merge_clear(&m);
    return rc;
}
