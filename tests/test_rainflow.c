/* SPDX-License-Identifier: Apache-2.0 */
/* test_rainflow.c — the rainflow counter against published examples and invariants.
 *
 * Golden cases (values transcribed into this file):
 *  - ASTM E1049-85 section 5.4.4 worked example (Fig. 6 series -2 1 -3 5 -1 3 -4 4 -2), the
 *    cycle table as reproduced in iamlikeme/rainflow TEST_CASE_1;
 *  - iamlikeme/rainflow TEST_CASE_2 (ASTM three-point, residue as half cycles);
 *  - the Wikipedia "Rainflow-counting algorithm" example (range table quoted in fatpack#21);
 *  - ISO 12110-2 example as in fatpack's test.py (four-point cycles, residue, and the cycles
 *    of the residue concatenated with itself).
 * Properties on random series with many ties (fixed seeds): the library equals a direct,
 * separately written ASTM three-point counter (McInnes & Meehan's equivalence); chunked
 * feeding and merged counters equal one counter; the largest range equals the span.
 * Convention checked: first and last samples are reversals; a plateau is indexed by its
 * first sample.
 */
#include "check.h"
#include "rainflow.h"

#include <stdlib.h>

static unsigned long long rng = 0x9E3779B97F4A7C15ULL;
static unsigned long long next_rand(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

typedef struct {
    sl_rainflow_cycle_t *c;
    size_t n;
} cycles_t;

static int cycle_cmp(const void *pa, const void *pb)
{
    const sl_rainflow_cycle_t *a = pa, *b = pb;
    if (a->start != b->start) return a->start < b->start ? -1 : 1;
    if (a->end != b->end) return a->end < b->end ? -1 : 1;
    if (a->count != b->count) return a->count < b->count ? -1 : 1;
    if (a->from != b->from) return a->from < b->from ? -1 : 1;
    return a->to < b->to ? -1 : a->to > b->to;
}

/* a copy of a counter's cycle list */
static cycles_t take_cycles(const sl_rainflow_t *rf)
{
    const sl_rainflow_cycle_t *c;
    cycles_t out;
    out.n = sl_rainflow_cycles(rf, &c);
    out.c = malloc((out.n + 1) * sizeof *out.c);
    if (out.n) memcpy(out.c, c, out.n * sizeof *c);
    return out;
}

/* one counter fed in chunks of random length 1 .. max_chunk */
static cycles_t count_in_chunks(const double *x, size_t n, sl_rainflow_options_t o, size_t max_chunk,
                                uint64_t *samples)
{
    o.keep_cycles = 1;
    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
    for (size_t i = 0; i < n;) {
        size_t len = 1 + next_rand() % max_chunk;
        if (len > n - i) len = n - i;
        sl_rainflow_feed(rf, x + i, len);
        i += len;
    }
    sl_rainflow_finish(rf);
    cycles_t out = take_cycles(rf);
    if (samples) *samples = sl_rainflow_stats(rf)->samples;
    sl_rainflow_free(rf);
    return out;
}

static cycles_t count_all(const double *x, size_t n, sl_rainflow_options_t o)
{
    o.keep_cycles = 1;
    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
    sl_rainflow_feed(rf, x, n);
    sl_rainflow_finish(rf);
    cycles_t out = take_cycles(rf);
    sl_rainflow_free(rf);
    return out;
}

static int same_cycles(cycles_t a, cycles_t b)
{
    if (a.n != b.n) return 0;
    qsort(a.c, a.n, sizeof *a.c, cycle_cmp);
    qsort(b.c, b.n, sizeof *b.c, cycle_cmp);
    for (size_t i = 0; i < a.n; i++)
        if (cycle_cmp(&a.c[i], &b.c[i]) != 0)
            return 0;
    return 1;
}

/* the same spectrum: equal multisets of (range, mean, count) */
static int spectrum_cmp(const void *pa, const void *pb)
{
    const sl_rainflow_cycle_t *a = pa, *b = pb;
    double ra = fabs(a->to - a->from), rb = fabs(b->to - b->from);
    double ma = a->to + a->from, mb = b->to + b->from;
    if (ra != rb) return ra < rb ? -1 : 1;
    if (ma != mb) return ma < mb ? -1 : 1;
    return a->count < b->count ? -1 : a->count > b->count;
}

static int same_spectrum(cycles_t a, cycles_t b)
{
    if (a.n != b.n) return 0;
    qsort(a.c, a.n, sizeof *a.c, spectrum_cmp);
    qsort(b.c, b.n, sizeof *b.c, spectrum_cmp);
    for (size_t i = 0; i < a.n; i++)
        if (spectrum_cmp(&a.c[i], &b.c[i]) != 0)
            return 0;
    return 1;
}

/* ---- a direct ASTM E1049-85 5.4.4 three-point counter, written separately ---------------- */

static cycles_t astm_direct(const double *x, size_t n)
{
    /* turning points on exact values, plateau -> first sample, ends included */
    double *pv = malloc((n + 1) * sizeof *pv);
    uint64_t *pi = malloc((n + 1) * sizeof *pi);
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (m > 0 && x[i] == pv[m - 1]) continue;
        if (m >= 2 && (pv[m - 1] - pv[m - 2]) * (x[i] - pv[m - 1]) > 0) { pv[m - 1] = x[i]; pi[m - 1] = i; continue; }
        pv[m] = x[i]; pi[m] = i; m++;
    }
    cycles_t out = {malloc((m + 1) * sizeof(sl_rainflow_cycle_t)), 0};
    double *sv = malloc((m + 1) * sizeof *sv);
    uint64_t *si = malloc((m + 1) * sizeof *si);
    size_t top = 0, bottom = 0;
    for (size_t k = 0; k < m; k++) {
        sv[top] = pv[k]; si[top] = pi[k]; top++;
        while (top - bottom >= 3) {
            double X = fabs(sv[top - 1] - sv[top - 2]), Y = fabs(sv[top - 2] - sv[top - 3]);
            if (X < Y) break;
            if (top - bottom == 3) {
                out.c[out.n++] = (sl_rainflow_cycle_t){sv[bottom], sv[bottom + 1], 0.5, si[bottom], si[bottom + 1]};
                bottom++;
            } else {
                out.c[out.n++] = (sl_rainflow_cycle_t){sv[top - 3], sv[top - 2], 1.0, si[top - 3], si[top - 2]};
                sv[top - 3] = sv[top - 1]; si[top - 3] = si[top - 1];
                top -= 2;
            }
        }
    }
    for (size_t k = bottom; k + 1 < top; k++)
        out.c[out.n++] = (sl_rainflow_cycle_t){sv[k], sv[k + 1], 0.5, si[k], si[k + 1]};
    free(pv); free(pi); free(sv); free(si);
    return out;
}

/* ---- golden cases ------------------------------------------------------------------------ */

typedef struct { double range, mean, count; uint64_t start, end; } expected_t;

static void check_expected(const double *x, size_t n, const expected_t *e, size_t ne, const char *name)
{
    cycles_t got = count_all(x, n, sl_rainflow_default_options());
    cycles_t want = {malloc(ne * sizeof(sl_rainflow_cycle_t)), ne};
    for (size_t i = 0; i < ne; i++) { /* rebuild from/to from the sample indices */
        want.c[i].from = x[e[i].start];
        want.c[i].to = x[e[i].end];
        want.c[i].count = e[i].count;
        want.c[i].start = e[i].start;
        want.c[i].end = e[i].end;
        CHECK_CLOSE(fabs(want.c[i].to - want.c[i].from), e[i].range, 1e-12, 0.0);
        CHECK_CLOSE(0.5 * (want.c[i].to + want.c[i].from), e[i].mean, 1e-12, 1e-12);
    }
    int ok = same_cycles(got, want);
    if (!ok) fprintf(stderr, "golden case %s: cycle lists differ (%zu vs %zu)\n", name, got.n, want.n);
    CHECK(ok);
    free(got.c);
    free(want.c);
}

static void test_astm_example(void)
{
    /* ASTM E1049-85 Fig. 6; expected table: range 3 x0.5, 4 x1.5, 6 x0.5, 8 x1.0, 9 x0.5 */
    const double x[] = {-2, 1, -3, 5, -1, 3, -4, 4, -2};
    const expected_t e[] = {{3, -0.5, 0.5, 0, 1}, {4, -1.0, 0.5, 1, 2}, {4, 1.0, 1.0, 4, 5},
                            {8, 1.0, 0.5, 2, 3}, {9, 0.5, 0.5, 3, 6}, {8, 0.0, 0.5, 6, 7},
                            {6, 1.0, 0.5, 7, 8}};
    check_expected(x, 9, e, 7, "ASTM E1049-85 5.4.4");
    /* the range-count table of the standard, through the range-mean matrix (bins of 1) */
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.range_bins = (sl_rainflow_bins_t){-0.5, 10.5, 11};
    o.mean_bins = (sl_rainflow_bins_t){-5.0, 5.0, 1};
    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
    sl_rainflow_feed(rf, x, 9);
    sl_rainflow_finish(rf);
    double counts[11];
    sl_rainflow_range_counts(rf, counts);
    const double table[11] = {0, 0, 0, 0.5, 1.5, 0, 0.5, 0, 1.0, 0.5, 0};
    for (int r = 0; r < 11; r++) CHECK_CLOSE(counts[r], table[r], 0.0, 0.0);
    CHECK_CLOSE(sl_rainflow_stats(rf)->max_range, 9.0, 0.0, 0.0);
    CHECK_CLOSE(sl_rainflow_stats(rf)->full_cycles, 1.0, 0.0, 0.0);
    CHECK_CLOSE(sl_rainflow_stats(rf)->half_cycles, 6.0, 0.0, 0.0);
    CHECK(sl_rainflow_stats(rf)->reversals == 9);
    CHECK(sl_rainflow_stats(rf)->min_value == -4.0 && sl_rainflow_stats(rf)->max_value == 5.0);
    sl_rainflow_free(rf);
    /* every sample duplicated (plateaus): same cycles, indices of the first of each pair */
    double dup[18];
    for (int i = 0; i < 9; i++) dup[2 * i] = dup[2 * i + 1] = x[i];
    cycles_t a = count_all(dup, 18, sl_rainflow_default_options());
    for (size_t i = 0; i < a.n; i++) CHECK(a.c[i].start % 2 == 0 && a.c[i].end % 2 == 0);
    CHECK(a.n == 7);
    free(a.c);
}

static void test_iamlikeme_case2(void)
{
    const double x[] = {-1.5, 1.0, -3.0, 10.0, -1.0, 3.0, -8.0, 4.0, -2.0, 6.0, -1.0, -4.0, -8.0, 2.0,
                        1.0, -5.0, 0.0, 2.5, -4.0, 1.0, 0.0, 2.0, -0.5};
    const expected_t e[] = {{2.5, -0.25, 0.5, 0, 1}, {4.0, -1.0, 0.5, 1, 2}, {4.0, 1.0, 1.0, 4, 5},
                            {13.0, 3.5, 0.5, 2, 3}, {6.0, 1.0, 1.0, 7, 8}, {14.0, -1.0, 1.0, 6, 9},
                            {7.0, -1.5, 1.0, 13, 15}, {1.0, 0.5, 1.0, 19, 20}, {18.0, 1.0, 0.5, 3, 12},
                            {10.5, -2.75, 0.5, 12, 17}, {6.5, -0.75, 0.5, 17, 18}, {6.0, -1.0, 0.5, 18, 21},
                            {2.5, 0.75, 0.5, 21, 22}};
    check_expected(x, 23, e, 13, "iamlikeme TEST_CASE_2");
}

static void test_wikipedia_example(void)
{
    const double x[] = {2, -14, 10, 0, 13, -9, 11, -8, 8, -9, 15, -4, 10, 0, 13, 0};
    /* published: range: count (full + 0.5 half) */
    const double range[] = {10, 13, 16, 17, 19, 20, 22, 29};
    const double count[] = {2.0, 0.5, 1.5, 0.5, 0.5, 1.0, 1.0, 0.5};
    cycles_t got = count_all(x, 16, sl_rainflow_default_options());
    for (int r = 0; r < 8; r++) {
        double s = 0.0;
        for (size_t i = 0; i < got.n; i++)
            if (fabs(got.c[i].to - got.c[i].from) == range[r]) s += got.c[i].count;
        CHECK_CLOSE(s, count[r], 0.0, 0.0);
    }
    double total = 0.0;
    for (size_t i = 0; i < got.n; i++) total += got.c[i].count;
    CHECK_CLOSE(total, 7.5, 0.0, 0.0);
    free(got.c);
}

static void test_iso12110_four_point(void)
{
    /* ISO 12110-2 example, reversals after classification, as in fatpack test.py */
    const double x[] = {4, 7, 2, 10, 5, 9, 3, 4, 2, 12, 5, 11, 1, 4, 3, 10, 6, 12, 4, 8, 1, 9, 4, 6};
    const double cyc[8][2] = {{5, 9}, {3, 4}, {10, 2}, {5, 11}, {4, 3}, {10, 6}, {4, 8}, {1, 12}};
    const double residue[8] = {4, 7, 2, 12, 1, 9, 4, 6};
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.method = SL_RAINFLOW_FOUR_POINT;
    o.residue = SL_RAINFLOW_RESIDUE_DISCARD;
    o.keep_cycles = 1;
    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
    sl_rainflow_feed(rf, x, 24);
    sl_rainflow_finish(rf);
    const sl_rainflow_cycle_t *c;
    size_t n = sl_rainflow_cycles(rf, &c);
    CHECK(n == 8);
    for (size_t i = 0; i < n && i < 8; i++) { /* same order as fatpack: the order of closing */
        CHECK_CLOSE(c[i].from, cyc[i][0], 0.0, 0.0);
        CHECK_CLOSE(c[i].to, cyc[i][1], 0.0, 0.0);
    }
    const double *rv;
    const uint64_t *ri;
    size_t nr = sl_rainflow_residue(rf, &rv, &ri);
    CHECK(nr == 8);
    for (size_t i = 0; i < nr && i < 8; i++) CHECK_CLOSE(rv[i], residue[i], 0.0, 0.0);
    sl_rainflow_free(rf);

    /* residue closed as a repeated history: fatpack's cycles of concatenate(residue, residue) */
    const double rep[4][2] = {{4, 6}, {4, 7}, {9, 2}, {1, 12}};
    o.residue = SL_RAINFLOW_RESIDUE_REPEAT;
    rf = sl_rainflow_new(&o, NULL);
    sl_rainflow_feed(rf, x, 24);
    sl_rainflow_finish(rf);
    n = sl_rainflow_cycles(rf, &c);
    CHECK(n == 12);
    for (size_t i = 8; i < n && i < 12; i++) {
        CHECK_CLOSE(c[i].from, rep[i - 8][0], 0.0, 0.0);
        CHECK_CLOSE(c[i].to, rep[i - 8][1], 0.0, 0.0);
        CHECK(c[i].count == 1.0);
    }
    sl_rainflow_free(rf);
}

static void test_small_series(void)
{
    const double one[] = {1.0}, two[] = {1.0, 2.0}, three[] = {1.0, 2.0, 3.0}, flat[] = {5, 5, 5, 5};
    cycles_t c = count_all(one, 1, sl_rainflow_default_options());
    CHECK(c.n == 0);
    free(c.c);
    c = count_all(two, 2, sl_rainflow_default_options());
    CHECK(c.n == 1 && c.c[0].count == 0.5 && c.c[0].start == 0 && c.c[0].end == 1);
    free(c.c);
    c = count_all(three, 3, sl_rainflow_default_options()); /* a ramp: one half cycle 1 -> 3 */
    CHECK(c.n == 1 && c.c[0].from == 1.0 && c.c[0].to == 3.0 && c.c[0].end == 2);
    free(c.c);
    c = count_all(flat, 4, sl_rainflow_default_options());
    CHECK(c.n == 0);
    free(c.c);
    c = count_all(NULL, 0, sl_rainflow_default_options());
    CHECK(c.n == 0);
    free(c.c);
    /* plateau at a peak: index of its first sample */
    const double plateau[] = {0, 3, 3, 3, 0, 2};
    c = count_all(plateau, 6, sl_rainflow_default_options());
    int found = 0;
    for (size_t i = 0; i < c.n; i++) found |= c.c[i].from == 3.0 && c.c[i].start == 1;
    CHECK(found);
    free(c.c);
}

static void test_bad_input(void)
{
    sl_rainflow_options_t o = sl_rainflow_default_options();
    int st = 0;
    o.gate = -1.0;
    CHECK(sl_rainflow_new(&o, &st) == NULL && st == SL_RAINFLOW_EINVAL);
    o = sl_rainflow_default_options();
    o.range_bins = (sl_rainflow_bins_t){1.0, 1.0, 10};
    o.mean_bins = (sl_rainflow_bins_t){0.0, 1.0, 10};
    CHECK(sl_rainflow_new(&o, &st) == NULL && st == SL_RAINFLOW_EINVAL);
    o = sl_rainflow_default_options();
    o.range_bins = (sl_rainflow_bins_t){0.0, 1.0, 10}; /* mean bins missing */
    CHECK(sl_rainflow_new(&o, &st) == NULL && st == SL_RAINFLOW_EINVAL);
    o = sl_rainflow_default_options();
    o.keep_cycles = 1;
    sl_rainflow_t *rf = sl_rainflow_new(&o, &st);
    const double good[] = {0, 1, 0, 2}, bad[] = {1, NAN, 3};
    CHECK(sl_rainflow_feed(rf, good, 4) == SL_RAINFLOW_OK);
    CHECK(sl_rainflow_feed(rf, bad, 3) == SL_RAINFLOW_EINVAL);
    CHECK(sl_rainflow_stats(rf)->samples == 4);
    const double inf[] = {INFINITY};
    CHECK(sl_rainflow_feed(rf, inf, 1) == SL_RAINFLOW_EINVAL);
    CHECK(sl_rainflow_finish(rf) == SL_RAINFLOW_OK);
    CHECK(sl_rainflow_finish(rf) == SL_RAINFLOW_ESTATE);
    CHECK(sl_rainflow_feed(rf, good, 1) == SL_RAINFLOW_ESTATE);
    sl_rainflow_free(rf);
    sl_rainflow_free(NULL);
    CHECK(sl_rainflow_residue_parse("repeat") == SL_RAINFLOW_RESIDUE_REPEAT);
    CHECK(sl_rainflow_residue_parse("halves") == -1);
    CHECK(sl_rainflow_method_parse("four-point") == SL_RAINFLOW_FOUR_POINT);
}

/* ---- properties -------------------------------------------------------------------------- */

static void random_series(double *x, size_t n, int levels)
{
    for (size_t i = 0; i < n; i++) /* few levels: many ties and plateaus */
        x[i] = (double)(next_rand() % (unsigned)levels) - levels / 2;
}

static void test_three_point_equivalence(void)
{
    double x[600];
    for (int trial = 0; trial < 400; trial++) {
        size_t n = 1 + next_rand() % 600;
        random_series(x, n, 2 + trial % 9);
        cycles_t direct = astm_direct(x, n);
        cycles_t lib = count_all(x, n, sl_rainflow_default_options());
        int ok = same_cycles(direct, lib);
        if (!ok) fprintf(stderr, "three-point equivalence fails: trial %d, n %zu\n", trial, n);
        CHECK(ok);
        /* the largest range is the span of the signal */
        double lo = x[0], hi = x[0], big = 0.0;
        for (size_t i = 0; i < n; i++) { lo = fmin(lo, x[i]); hi = fmax(hi, x[i]); }
        for (size_t i = 0; i < lib.n; i++) big = fmax(big, fabs(lib.c[i].to - lib.c[i].from));
        CHECK_CLOSE(big, hi - lo, 0.0, 0.0);
        free(direct.c);
        free(lib.c);
    }
}

static void test_plain_fast_path(void)
{
    /* series without equal neighbours take the plateau-free turning-point path: the same
     * cycles as the direct ASTM counter, fed whole, in chunks, or with a plateau in between */
    static double x[5000];
    for (int trial = 0; trial < 200; trial++) {
        size_t n = 2 + next_rand() % 4999;
        x[0] = 0.0;
        for (size_t i = 1; i < n; i++) /* a random walk of non-zero steps, or white noise */
            x[i] = (trial % 2 ? x[i - 1] : 0.0) + ((double)(next_rand() >> 11) * 0x1p-53 - 0.5) + 1e-3;
        if (trial % 5 == 0 && n > 10) x[n / 2] = x[n / 2 - 1]; /* one plateau */
        cycles_t direct = astm_direct(x, n);
        uint64_t samples;
        cycles_t lib = count_in_chunks(x, n, sl_rainflow_default_options(), trial % 3 ? 5000 : 37, &samples);
        CHECK(same_cycles(direct, lib));
        CHECK(samples == n);
        free(direct.c);
        free(lib.c);
    }
}

static void test_methods_agree_without_ties(void)
{
    /* the methods differ only in how ties and the start point split into half cycles: on
     * series without equal ranges they give the same cycles under every residue policy */
    double x[400];
    for (int trial = 0; trial < 200; trial++) {
        size_t n = 2 + next_rand() % 399;
        for (size_t i = 0; i < n; i++) x[i] = (double)(next_rand() >> 11) * 0x1p-53;
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.residue = (sl_rainflow_residue_t)(trial % 4);
        cycles_t a = count_all(x, n, o);
        o.method = SL_RAINFLOW_FOUR_POINT;
        cycles_t b = count_all(x, n, o);
        CHECK(same_cycles(a, b));
        free(a.c);
        free(b.c);
    }
    /* with ties they differ: 0 1 0 1 0 is two half cycles per swing in ASTM, while the
     * four-point rule closes the inner 1-0 as a full cycle */
    const double tie[] = {0, 1, 0, 1, 0};
    sl_rainflow_options_t o = sl_rainflow_default_options();
    cycles_t a = count_all(tie, 5, o);
    o.method = SL_RAINFLOW_FOUR_POINT;
    cycles_t b = count_all(tie, 5, o);
    CHECK(a.n == 4 && b.n == 3);
    free(a.c);
    free(b.c);
}

static void test_chunks_and_merge(void)
{
    double x[3000];
    for (int trial = 0; trial < 300; trial++) {
        size_t n = 1 + next_rand() % 3000;
        if (trial % 3 == 0) random_series(x, n, 2 + trial % 5);
        else { /* a random walk with steps of a few levels */
            x[0] = 0.0;
            for (size_t i = 1; i < n; i++) x[i] = x[i - 1] + (double)((int)(next_rand() % 5) - 2);
        }
        sl_rainflow_residue_t policy = (sl_rainflow_residue_t)(trial % 4);
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.residue = policy;
        o.method = trial % 8 < 4 ? SL_RAINFLOW_THREE_POINT : SL_RAINFLOW_FOUR_POINT;
        cycles_t whole = count_all(x, n, o);

        /* chunks of random size into one counter */
        cycles_t chunked = count_in_chunks(x, n, o, trial % 2 ? 7 : 3000, NULL);
        o.keep_cycles = 1;
        CHECK(same_cycles(whole, chunked)); /* one stream: exact for both methods */

        /* up to 4 counters over consecutive pieces, merged left to right */
        size_t cut[5] = {0, 0, 0, 0, n};
        for (int k = 1; k < 4; k++) cut[k] = next_rand() % (n + 1);
        for (int a = 1; a < 4; a++) /* sort the cuts */
            for (int b = a; b > 0 && cut[b] < cut[b - 1]; b--) { size_t t = cut[b]; cut[b] = cut[b - 1]; cut[b - 1] = t; }
        sl_rainflow_t *piece[4];
        for (int k = 0; k < 4; k++) {
            o.first_index = cut[k];
            piece[k] = sl_rainflow_new(&o, NULL);
            sl_rainflow_feed(piece[k], x + cut[k], cut[k + 1] - cut[k]);
        }
        for (int k = 1; k < 4; k++) CHECK(sl_rainflow_merge(piece[0], piece[k]) == SL_RAINFLOW_OK);
        sl_rainflow_finish(piece[0]);
        cycles_t merged = take_cycles(piece[0]);
        /* three-point: the very same cycles; four-point: equal ranges next to each other may
         * pair differently (ties are where the methods differ), the spectrum is the same */
        int ok = o.method == SL_RAINFLOW_THREE_POINT ? same_cycles(whole, merged)
                                                      : same_spectrum(whole, merged);
        if (!ok) fprintf(stderr, "merge differs: trial %d n %zu cuts %zu %zu %zu\n", trial, n, cut[1], cut[2], cut[3]);
        CHECK(ok);
        CHECK(sl_rainflow_stats(piece[0])->samples == n);
        for (int k = 0; k < 4; k++) sl_rainflow_free(piece[k]);
        free(whole.c);
        free(chunked.c);
        free(merged.c);
    }
    /* pieces that do not join are refused */
    sl_rainflow_options_t o = sl_rainflow_default_options();
    sl_rainflow_t *a = sl_rainflow_new(&o, NULL);
    o.first_index = 5;
    sl_rainflow_t *b = sl_rainflow_new(&o, NULL);
    CHECK(sl_rainflow_merge(a, b) == SL_RAINFLOW_EINVAL);
    sl_rainflow_free(a);
    sl_rainflow_free(b);
}

static void test_repeat_is_steady_state(void)
{
    /* with the history repeated, every further repetition adds exactly the cycles of the
     * repeated-history closure: counts(x x x) - counts(x x) == counts(x, repeat) */
    double x[200], xx[600];
    for (int trial = 0; trial < 100; trial++) {
        size_t n = 2 + next_rand() % 199;
        /* a repeated history repeats its values exactly, so it is full of ties; only the
         * four-point rule (ties close) reaches a steady state: the three-point rule keeps
         * equal ranges, the max-min swing among them, in the residue for ever */
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.method = SL_RAINFLOW_FOUR_POINT;
        if (trial % 2)
            random_series(x, n, 3 + trial % 6);
        else
            for (size_t i = 0; i < n; i++) x[i] = (double)(next_rand() >> 11) * 0x1p-53;
        for (int k = 0; k < 3; k++) memcpy(xx + k * n, x, n * sizeof *x);
        o.residue = SL_RAINFLOW_RESIDUE_DISCARD;
        cycles_t c2 = count_all(xx, 2 * n, o), c3 = count_all(xx, 3 * n, o);
        o.residue = SL_RAINFLOW_RESIDUE_REPEAT;
        cycles_t r = count_all(x, n, o);
        double s2 = 0, s3 = 0, sr = 0, d2 = 0, d3 = 0, dr = 0;
        for (size_t i = 0; i < c2.n; i++) { s2 += c2.c[i].count; d2 += pow(fabs(c2.c[i].to - c2.c[i].from), 3); }
        for (size_t i = 0; i < c3.n; i++) { s3 += c3.c[i].count; d3 += pow(fabs(c3.c[i].to - c3.c[i].from), 3); }
        for (size_t i = 0; i < r.n; i++) { sr += r.c[i].count; dr += pow(fabs(r.c[i].to - r.c[i].from), 3); }
        CHECK_CLOSE(s3 - s2, sr, 0.0, 1e-12);
        CHECK_CLOSE(d3 - d2, dr, 1e-12, 1e-9); /* the same ranges, by their cubes */
        free(c2.c); free(c3.c); free(r.c);
    }
}

/* A repeated history has no start point, so the method cannot matter: the three-point and
 * the four-point counter give the same cycles a period with the residue closed as repeated
 * (equal ranges included).  By hand: 0-90-0-90-0-90-0 repeated holds three cycles of 90 a
 * period (six ranges of 90 in it); counting its three-point residue doubled gave 5. */
static void test_repeat_method_free(void)
{
    const double h[7] = {0, 90, 0, 90, 0, 90, 0};
    for (int method = 0; method < 2; method++) {
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.method = (sl_rainflow_method_t)method;
        o.residue = SL_RAINFLOW_RESIDUE_REPEAT;
        cycles_t c = count_all(h, 7, o);
        double full = 0.0;
        for (size_t i = 0; i < c.n; i++) { full += c.c[i].count; CHECK(fabs(c.c[i].to - c.c[i].from) == 90.0); }
        CHECK(full == 3.0);
        free(c.c);
    }
    double x[200];
    for (int trial = 0; trial < 200; trial++) {
        size_t n = 2 + next_rand() % 199;
        random_series(x, n, 2 + trial % 5); /* few levels: many ties */
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.residue = SL_RAINFLOW_RESIDUE_REPEAT;
        o.method = SL_RAINFLOW_THREE_POINT;
        cycles_t a = count_all(x, n, o);
        o.method = SL_RAINFLOW_FOUR_POINT;
        cycles_t b = count_all(x, n, o);
        double sa = 0, sb = 0, da = 0, db = 0;
        for (size_t i = 0; i < a.n; i++) { sa += a.c[i].count; da += pow(fabs(a.c[i].to - a.c[i].from), 3); }
        for (size_t i = 0; i < b.n; i++) { sb += b.c[i].count; db += pow(fabs(b.c[i].to - b.c[i].from), 3); }
        CHECK_CLOSE(sa, sb, 0.0, 1e-12);
        CHECK_CLOSE(da, db, 1e-12, 1e-9);
        free(a.c); free(b.c);
    }
}

static void test_gate(void)
{
    /* a gate drops the small reversals and keeps the big swing */
    const double x[] = {0, 10, 9.5, 10.2, 0, 0.3, -0.1, 10};
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.gate = 1.0;
    cycles_t c = count_all(x, 8, o);
    for (size_t i = 0; i < c.n; i++) CHECK(fabs(c.c[i].to - c.c[i].from) > 1.0);
    double total = 0.0;
    for (size_t i = 0; i < c.n; i++) total += c.c[i].count;
    CHECK(total > 0.0);
    free(c.c);
    o.gate = 0.0;
    c = count_all(x, 8, o);
    int small = 0;
    for (size_t i = 0; i < c.n; i++) small |= fabs(c.c[i].to - c.c[i].from) < 1.0;
    CHECK(small);
    free(c.c);
}

/* A gate of every size on random walks, fed in chunks of every size: the cycles of the ASTM
 * counter over the reversals of a textbook gated detector (one sample at a time).  The
 * counter tests the samples in groups and steps through a group only when a sample in it
 * moves the state: groups that straddle chunks, a busy stretch then a quiet one, a gate
 * larger than the whole signal. */
static size_t ref_gated(const double *x, size_t n, double gate, double *pv, uint64_t *pi)
{
    size_t m = 0;
    double dir = 0.0, pend = x[0];
    uint64_t pend_at = 0;
    pv[m] = x[0]; pi[m] = 0; m++;
    for (size_t i = 1; i < n; i++) {
        double d = x[i] - pend;
        if (dir == 0.0) {
            if (fabs(d) > gate) { dir = d > 0.0 ? 1.0 : -1.0; pend = x[i]; pend_at = i; }
        } else if (d * dir > 0.0) {
            pend = x[i]; pend_at = i;
        } else if (fabs(d) > gate) {
            pv[m] = pend; pi[m] = pend_at; m++;
            dir = -dir; pend = x[i]; pend_at = i;
        }
    }
    if (dir != 0.0) { pv[m] = pend; pi[m] = pend_at; m++; }
    return m;
}

static void test_gate_groups(void)
{
    static double x[6000], pv[6001];
    static uint64_t pi[6001];
    const double gates[] = {0.01, 0.3, 1.0, 3.0, 10.0, 1e6};
    for (int trial = 0; trial < 120; trial++) {
        size_t n = 1 + next_rand() % 6000;
        double step = trial % 4 == 0 ? 0.02 : 1.0; /* quiet stretches: tiny steps */
        x[0] = 0.0;
        for (size_t i = 1; i < n; i++) {
            double u = (double)(next_rand() >> 11) * 0x1p-53 - 0.5;
            x[i] = x[i - 1] + (i % 1000 < 500 ? step : 1.0) * u;
            if (trial % 7 == 0 && i % 50 == 0) x[i] = x[i - 1]; /* plateaus */
        }
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.gate = gates[trial % 6];
        size_t m = ref_gated(x, n, o.gate, pv, pi);
        cycles_t ref = astm_direct(pv, m);
        for (size_t i = 0; i < ref.n; i++) { ref.c[i].start = pi[ref.c[i].start]; ref.c[i].end = pi[ref.c[i].end]; }
        size_t max_chunk = trial % 3 == 0 ? 7 : trial % 3 == 1 ? 40 : 6000;
        cycles_t lib = count_in_chunks(x, n, o, max_chunk, NULL);
        CHECK(same_cycles(ref, lib));
        free(ref.c);
        free(lib.c);
    }
}

static void test_matrices(void)
{
    double x[5000];
    random_series(x, 5000, 21);
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.keep_cycles = 1;
    o.range_bins = (sl_rainflow_bins_t){0.0, 10.0, 10}; /* ranges up to 20 fall partly outside */
    o.mean_bins = (sl_rainflow_bins_t){-10.0, 10.0, 20};
    o.value_bins = (sl_rainflow_bins_t){-10.0, 10.0, 20};
    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
    sl_rainflow_feed(rf, x, 5000);
    sl_rainflow_finish(rf);
    const sl_rainflow_cycle_t *c;
    size_t n = sl_rainflow_cycles(rf, &c);
    double total = 0.0, outside = 0.0;
    for (size_t i = 0; i < n; i++) {
        total += c[i].count;
        if (fabs(c[i].to - c[i].from) > 10.0) outside += c[i].count;
    }
    const sl_rainflow_matrix_t *rm = sl_rainflow_range_mean(rf), *ft = sl_rainflow_from_to(rf);
    double sum_rm = rm->outside, sum_ft = ft->outside;
    for (size_t k = 0; k < 200; k++) sum_rm += rm->count[k];
    for (size_t k = 0; k < 400; k++) sum_ft += ft->count[k];
    CHECK_CLOSE(sum_rm, total, 1e-12, 0.0); /* no cycle lost in binning */
    CHECK_CLOSE(sum_ft, total, 1e-12, 0.0);
    CHECK_CLOSE(rm->outside, outside, 1e-12, 0.0);
    CHECK_CLOSE(ft->outside, 0.0, 0.0, 0.0);
    sl_rainflow_free(rf);
}


/* ---- ring-downs: one reversal that closes any number of cycles ----------------------------
 * A decaying oscillation (every sample a reversal, each range smaller than the one before)
 * closes no cycle: the residue grows to the whole ring-down.  One large excursion after it
 * (an impact) then closes about half of them at once.  The counter once kept those in a
 * 1,024-entry buffer that it checked only after the closing loop: more than ~2,048
 * reversals and an impact wrote past it.  Checked here against plain textbook counters:
 * the ASTM three-point counter above (residue half cycles) and a four-point stack counter
 * over the whole list of turning points, fed whole and in chunks, every residue policy and
 * both methods, the cycle list kept or not, the bins on or off. */

/* turning points on exact values: plateau -> first sample, first and last samples included */
static size_t ref_turning(const double *x, size_t n, double *pv, uint64_t *pi)
{
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (m > 0 && x[i] == pv[m - 1]) continue;
        if (m >= 2 && (pv[m - 1] - pv[m - 2]) * (x[i] - pv[m - 1]) > 0) { pv[m - 1] = x[i]; pi[m - 1] = i; continue; }
        pv[m] = x[i]; pi[m] = i; m++;
    }
    return m;
}

/* the four-point rule over a list of reversals (B-C closes when it is <= both neighbours;
 * strictly smaller than A-B when `strict`); the stack that is left is the residue */
static size_t ref_four_point(const double *pv, const uint64_t *pi, size_t m, int strict, cycles_t *out,
                             double *sv, uint64_t *si)
{
    size_t top = 0;
    for (size_t k = 0; k < m; k++) {
        sv[top] = pv[k]; si[top] = pi[k]; top++;
        while (top >= 4) {
            double r = fabs(sv[top - 3] - sv[top - 2]), left = fabs(sv[top - 4] - sv[top - 3]);
            double right = fabs(sv[top - 2] - sv[top - 1]);
            if (!(r <= left && r <= right) || (strict && r == left)) break;
            out->c[out->n++] = (sl_rainflow_cycle_t){sv[top - 3], sv[top - 2], 1.0, si[top - 3], si[top - 2]};
            sv[top - 3] = sv[top - 1]; si[top - 3] = si[top - 1];
            top -= 2;
        }
    }
    return top;
}

/* the reference result of a policy and method */
static cycles_t ref_count(const double *x, size_t n, sl_rainflow_method_t method, sl_rainflow_residue_t residue)
{
    if (method == SL_RAINFLOW_THREE_POINT && (residue == SL_RAINFLOW_RESIDUE_HALF || residue == SL_RAINFLOW_RESIDUE_FULL)) {
        cycles_t c = astm_direct(x, n); /* ASTM 5.4.4 as printed */
        for (size_t i = 0; residue == SL_RAINFLOW_RESIDUE_FULL && i < c.n; i++) c.c[i].count = 1.0;
        return c;
    }
    double *pv = malloc((2 * n + 1) * sizeof *pv), *sv = malloc((2 * n + 1) * sizeof *sv);
    uint64_t *pi = malloc((2 * n + 1) * sizeof *pi), *si = malloc((2 * n + 1) * sizeof *si);
    size_t m = ref_turning(x, n, pv, pi);
    cycles_t out = {malloc((2 * m + 2) * sizeof(sl_rainflow_cycle_t)), 0};
    size_t r = ref_four_point(pv, pi, m, method == SL_RAINFLOW_THREE_POINT, &out, sv, si);
    if (residue == SL_RAINFLOW_RESIDUE_HALF || residue == SL_RAINFLOW_RESIDUE_FULL) {
        double w = residue == SL_RAINFLOW_RESIDUE_HALF ? 0.5 : 1.0; /* four-point: every range */
        for (size_t k = 0; k + 1 < r; k++)
            out.c[out.n++] = (sl_rainflow_cycle_t){sv[k], sv[k + 1], w, si[k], si[k + 1]};
    } else if (residue == SL_RAINFLOW_RESIDUE_REPEAT && r >= 2) {
        /* a repeated history has no start point: what the four-point rule closes in the
         * (three-point) residue closes in every period; then the residue followed by itself:
         * its turning points, closed by the four-point rule */
        memcpy(pv, sv, r * sizeof *pv);
        memcpy(pi, si, r * sizeof *pi);
        r = ref_four_point(pv, pi, r, 0, &out, sv, si);
        double *dv = malloc(2 * r * sizeof *dv);
        uint64_t *di = malloc(2 * r * sizeof *di);
        for (size_t k = 0; k < 2 * r; k++) { dv[k] = sv[k % r]; di[k] = si[k % r]; }
        double *tv = malloc(2 * r * sizeof *tv);
        uint64_t *ti = malloc(2 * r * sizeof *ti);
        size_t mt = 0; /* turning points of the doubled residue, with their own indices */
        for (size_t k = 0; k < 2 * r; k++) {
            if (mt > 0 && dv[k] == tv[mt - 1]) continue;
            if (mt >= 2 && (tv[mt - 1] - tv[mt - 2]) * (dv[k] - tv[mt - 1]) > 0) { tv[mt - 1] = dv[k]; ti[mt - 1] = di[k]; continue; }
            tv[mt] = dv[k]; ti[mt] = di[k]; mt++;
        }
        ref_four_point(tv, ti, mt, 0, &out, dv, di);
        free(dv); free(di); free(tv); free(ti);
    }
    free(pv); free(sv); free(pi); free(si);
    return out;
}

/* x[0..n): a ring-down of `reversals` samples, alternating about `mid`, then an impact */
typedef enum { RING_LINEAR, RING_EXPONENTIAL, RING_PLATEAUS, RING_TWICE } ring_t;

static size_t ring_down(double *x, size_t reversals, ring_t kind, double impact_sign)
{
    size_t n = 0;
    double amp = (double)reversals;
    for (int pass = 0; pass < (kind == RING_TWICE ? 2 : 1); pass++) {
        for (size_t k = 0; k < reversals; k++) {
            double a = kind == RING_EXPONENTIAL ? 1000.0 * pow(0.99999, (double)k) : (double)(reversals - k);
            double v = (k % 2 ? -a : a) + 0.25;
            x[n++] = v;
            if (kind == RING_PLATEAUS) x[n++] = v; /* every value twice: the general detector */
        }
        x[n++] = impact_sign * (kind == RING_EXPONENTIAL ? 4000.0 : 3.0 * amp); /* the impact */
    }
    return n;
}

typedef struct { double full, half, max_range, count_sum; size_t n; } sink_tally_t;

static void tally_sink(void *ctx, const sl_rainflow_cycle_t *c)
{
    sink_tally_t *t = ctx;
    t->n++;
    t->count_sum += c->count;
    if (c->count == 1.0) t->full += 1.0; else t->half += 1.0;
    t->max_range = fmax(t->max_range, fabs(c->to - c->from));
}

/* the reference cycles binned as the counter bins them (grids of powers of two: exact) */
static void ref_matrix(cycles_t ref, const sl_rainflow_bins_t *rb, const sl_rainflow_bins_t *mb, double *count, double *outside)
{
    memset(count, 0, rb->n * mb->n * sizeof *count);
    *outside = 0.0;
    for (size_t i = 0; i < ref.n; i++) {
        double range = fabs(ref.c[i].to - ref.c[i].from), mean = 0.5 * (ref.c[i].to + ref.c[i].from);
        double tr = (range - rb->lo) / (rb->hi - rb->lo) * (double)rb->n, tm = (mean - mb->lo) / (mb->hi - mb->lo) * (double)mb->n;
        if (!(tr >= 0.0 && tr <= (double)rb->n && tm >= 0.0 && tm <= (double)mb->n)) { *outside += ref.c[i].count; continue; }
        size_t r = (size_t)tr < rb->n ? (size_t)tr : rb->n - 1, m = (size_t)tm < mb->n ? (size_t)tm : mb->n - 1;
        count[r * mb->n + m] += ref.c[i].count;
    }
}

static void check_ring(const double *x, size_t n, const size_t *chunks, size_t n_chunks, double min_full, const char *name)
{
    double lo = x[0], hi = x[0];
    for (size_t i = 0; i < n; i++) { lo = fmin(lo, x[i]); hi = fmax(hi, x[i]); }
    double p2 = 1.0;
    while (p2 < 2.0 * (hi - lo)) p2 *= 2.0;
    const sl_rainflow_bins_t rb = {0.0, p2, 64}, mb = {-p2, p2, 64};
    double *want_m = malloc(64 * 64 * sizeof *want_m);
    for (int method = 0; method < 2; method++) {
        for (int residue = 0; residue < 4; residue++) {
            cycles_t ref = ref_count(x, n, (sl_rainflow_method_t)method, (sl_rainflow_residue_t)residue);
            qsort(ref.c, ref.n, sizeof *ref.c, cycle_cmp);
            double full = 0, half = 0, big = 0, want_out;
            for (size_t i = 0; i < ref.n; i++) {
                if (ref.c[i].count == 1.0) full++; else half++;
                big = fmax(big, fabs(ref.c[i].to - ref.c[i].from));
            }
            ref_matrix(ref, &rb, &mb, want_m, &want_out);
            /* the largest range is the peak-to-valley span (it is in the residue: not
             * counted when the residue is discarded) */
            if (residue == SL_RAINFLOW_RESIDUE_DISCARD) CHECK(big <= hi - lo);
            else CHECK(big == hi - lo);
            CHECK(full >= min_full); /* the impact closes about half the ring-down at once */
            for (size_t ck = 0; ck < n_chunks; ck++) {
                for (int variant = 0; variant < 4; variant++) {
                    if (n >= 1000000 && (variant + (int)ck) % 2) continue; /* the longest: all 4 over 2 chunks */
                    int keep = variant & 1, bins = (variant >> 1) & 1;
                    sl_rainflow_options_t o = sl_rainflow_default_options();
                    o.method = (sl_rainflow_method_t)method;
                    o.residue = (sl_rainflow_residue_t)residue;
                    o.keep_cycles = keep;
                    sink_tally_t tally = {0};
                    if (bins) {
                        o.range_bins = rb;
                        o.mean_bins = mb;
                        if (ck % 2) o.value_bins = (sl_rainflow_bins_t){-p2, p2, 32}; /* the generic path */
                    }
                    if (!keep && !bins) { o.sink = tally_sink; o.sink_ctx = &tally; }
                    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
                    int ok = rf != NULL;
                    size_t step = chunks[ck] ? chunks[ck] : n;
                    for (size_t i = 0; ok && i < n; i += step)
                        ok = sl_rainflow_feed(rf, x + i, n - i < step ? n - i : step) == SL_RAINFLOW_OK;
                    ok = ok && sl_rainflow_finish(rf) == SL_RAINFLOW_OK;
                    const sl_rainflow_stats_t *st = sl_rainflow_stats(rf);
                    ok = ok && st->samples == n && st->full_cycles == full && st->half_cycles == half &&
                         st->max_range == big && st->min_value == lo && st->max_value == hi;
                    if (keep) {
                        cycles_t got = take_cycles(rf);
                        qsort(got.c, got.n, sizeof *got.c, cycle_cmp);
                        int same = got.n == ref.n;
                        for (size_t i = 0; same && i < got.n; i++) same = cycle_cmp(&got.c[i], &ref.c[i]) == 0;
                        ok = ok && same;
                        free(got.c);
                    }
                    if (bins) {
                        const sl_rainflow_matrix_t *rm = sl_rainflow_range_mean(rf);
                        int same = rm && rm->outside == want_out && memcmp(rm->count, want_m, 64 * 64 * sizeof *want_m) == 0;
                        const sl_rainflow_matrix_t *ft = sl_rainflow_from_to(rf);
                        if (ft) {
                            double sum = ft->outside;
                            for (size_t k = 0; k < 32 * 32; k++) sum += ft->count[k];
                            same = same && sum == full + 0.5 * half * (residue == SL_RAINFLOW_RESIDUE_FULL ? 2.0 : 1.0) +
                                                  (residue == SL_RAINFLOW_RESIDUE_FULL ? 0.0 : 0.0);
                        }
                        ok = ok && same;
                    }
                    if (!keep && !bins)
                        ok = ok && tally.full == full && tally.half == half && tally.max_range == big && tally.n == ref.n;
                    if (!ok)
                        fprintf(stderr, "ring-down %s n %zu: %s, residue %s, chunks of %zu, keep %d, bins %d: "
                                "full %.0f half %.0f max %.17g, want %.0f %.0f %.17g\n", name, n,
                                sl_rainflow_method_name(o.method), sl_rainflow_residue_name(o.residue), step, keep,
                                bins, rf ? st->full_cycles : -1, rf ? st->half_cycles : -1, rf ? st->max_range : -1,
                                full, half, big);
                    CHECK(ok);
                    sl_rainflow_free(rf);
                }
            }
            free(ref.c);
        }
    }
    free(want_m);
}

/* the ring-downs of sizes[from .. to) (their parts: 2,049 to 5,000 reversals, 100,000, 10^6) */
static void test_ring_down_then_impact(size_t from, size_t to)
{
    /* 2,049 reversals close 1,023 or 1,024 cycles at the impact (the old buffer just held
     * them), 2,053 close 1,025 or more (it overflowed) */
    static const size_t sizes[] = {2049, 2053, 5000, 100000, 1000000};
    static const size_t chunks_small[] = {0, 1, 7, 1000, 2047, 2048, 2049, 8192};
#if defined(__SANITIZE_ADDRESS__)
    /* sanitizers: slow (100,000 reversals: 33.9 s of CPU with all five chunks, 21.8 with these three);
     * whole, a chunk under the counter's block of 2,048 and one over it: one sample a call and the
     * other chunk under the block are ASan's at 2,049 to 5,000 (every chunk, every ring-down), the
     * release build's here */
    static const size_t chunks_big[] = {0, 7, 8192};
    static const size_t chunks_huge[] = {0, 7}; /* sanitizers: slow; the overrun shows at 2,053 */
#else
    static const size_t chunks_big[] = {0, 1, 7, 1000, 8192};
    static const size_t chunks_huge[] = {0, 1, 7, 1000};
#endif
    double *x = malloc((2 * 2 * 1000000 + 8) * sizeof *x);
    for (size_t s = from; s < to && s < sizeof sizes / sizeof *sizes; s++) {
        int big = sizes[s] >= 100000;
        double min_full = (double)((sizes[s] - 3) / 2);
        const size_t *chunks = sizes[s] >= 1000000 ? chunks_huge : big ? chunks_big : chunks_small;
        size_t nc = sizes[s] >= 1000000 ? sizeof chunks_huge / sizeof *chunks_huge : big ? sizeof chunks_big / sizeof *chunks_big : sizeof chunks_small / sizeof *chunks_small;
        size_t n = ring_down(x, sizes[s], RING_LINEAR, 1.0);
        check_ring(x, n, chunks, nc, min_full, "linear, impact up");
        if (sizes[s] >= 1000000) continue;
        n = ring_down(x, sizes[s], RING_LINEAR, -1.0);
        check_ring(x, n, chunks, nc, min_full, "linear, impact down");
        n = ring_down(x, sizes[s], RING_EXPONENTIAL, 1.0);
        check_ring(x, n, chunks, nc, min_full, "exponential");
        n = ring_down(x, sizes[s], RING_PLATEAUS, -1.0);
        check_ring(x, n, chunks, nc, min_full, "plateaus");
        n = ring_down(x, sizes[s], RING_TWICE, 1.0);
        check_ring(x, n, chunks, nc, min_full, "twice");
    }
    free(x);
}

/* ---- the closing loop against the textbook stack algorithm, on random series --------------
 * The counter's closing loop is branch-free and keeps the top of its stack in locals; here it
 * is held to the plain algorithms above (ref_turning and ref_four_point: the four-point
 * stack of McInnes & Meehan, one reversal at a time; astm_direct: ASTM E1049-85 5.4.4 as
 * printed) on random series of every kind it meets: white noise, random walks, few levels
 * (equal values and plateaus), repeated samples, short series; both methods, every residue
 * policy, fed whole or in random chunks, the cycle list kept (every cycle: from, to, count
 * and indices equal as doubles and integers, so ranges and means are the same bits; with
 * the four-point method and equal ranges, the same ranges, means and counts) and the
 * binned path (the range-mean matrix on a grid of powers of two, where binning is exact, and
 * the counts, the largest range and the extremes).  A NaN or an infinity inside the series:
 * EINVAL, and the counter holds the blocks of 2,048 samples before the one with it. */

static size_t random_kind_series(double *x, size_t n, int kind)
{
    for (size_t i = 0; i < n; i++) {
        double u = (double)(next_rand() >> 11) * 0x1p-53;
        switch (kind) {
        case 0: x[i] = u; break;                                           /* white noise */
        case 1: x[i] = (i ? x[i - 1] : 0.0) + u - 0.5; break;              /* random walk */
        case 2: x[i] = (double)(next_rand() % 4); break;                   /* few levels */
        case 3: x[i] = (i ? x[i - 1] : 0.0) + (double)((int)(next_rand() % 3) - 1); break; /* walk on levels */
        default: x[i] = i && next_rand() % 3 == 0 ? x[i - 1] : u; break;   /* repeated samples */
        }
    }
    return n;
}

/* the reversals of the textbook turning points (the start and end points included) */
static uint64_t ref_reversals(const double *x, size_t n)
{
    double *pv = malloc((n + 1) * sizeof *pv);
    uint64_t *pi = malloc((n + 1) * sizeof *pi);
    size_t m = ref_turning(x, n, pv, pi);
    free(pv);
    free(pi);
    return m;
}

/* one counter over x (whole, or in chunks of random length 1 .. chunk), checked against ref */
static int same_as_textbook(const double *x, size_t n, sl_rainflow_method_t method, sl_rainflow_residue_t residue,
                            size_t chunk, int keep, cycles_t ref)
{
    double lo = n ? x[0] : INFINITY, hi = n ? x[0] : -INFINITY, full = 0, half = 0, big = 0, want_out;
    for (size_t i = 0; i < n; i++) { lo = fmin(lo, x[i]); hi = fmax(hi, x[i]); }
    for (size_t i = 0; i < ref.n; i++) {
        if (ref.c[i].count == 1.0) full++; else half++;
        big = fmax(big, fabs(ref.c[i].to - ref.c[i].from));
    }
    double p2 = 1.0;
    while (n && p2 < 2.0 * fmax(fabs(lo), fabs(hi))) p2 *= 2.0;
    const sl_rainflow_bins_t rb = {0.0, 2.0 * p2, 32}, mb = {-p2, p2, 32};
    double want_m[32 * 32];
    ref_matrix(ref, &rb, &mb, want_m, &want_out);
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.method = method;
    o.residue = residue;
    o.keep_cycles = keep;
    if (!keep) { o.range_bins = rb; o.mean_bins = mb; }
    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
    int ok = rf != NULL;
    for (size_t i = 0; ok && i < n;) {
        size_t len = chunk ? 1 + next_rand() % chunk : n;
        if (len > n - i) len = n - i;
        ok = sl_rainflow_feed(rf, x + i, len) == SL_RAINFLOW_OK;
        i += len;
    }
    ok = ok && sl_rainflow_finish(rf) == SL_RAINFLOW_OK;
    const sl_rainflow_stats_t *st = sl_rainflow_stats(rf);
    ok = ok && st->samples == n && st->reversals == ref_reversals(x, n) && st->full_cycles == full &&
         st->half_cycles == half && st->max_range == big && st->min_value == lo && st->max_value == hi;
    if (ok && keep && method == SL_RAINFLOW_THREE_POINT) {
        cycles_t got = take_cycles(rf);
        qsort(got.c, got.n, sizeof *got.c, cycle_cmp);
        ok = got.n == ref.n;
        for (size_t i = 0; ok && i < got.n; i++) ok = cycle_cmp(&got.c[i], &ref.c[i]) == 0;
        free(got.c);
    } else if (ok && keep) { /* four-point: the start point is kept off the stack until the
                              * end, so equal ranges next to it may pair with other
                              * indices: the same ranges, means and counts */
        cycles_t got = take_cycles(rf), want = {malloc((ref.n + 1) * sizeof *ref.c), ref.n};
        memcpy(want.c, ref.c, ref.n * sizeof *ref.c);
        ok = same_spectrum(got, want);
        free(got.c);
        free(want.c);
    } else if (ok) {
        const sl_rainflow_matrix_t *m = sl_rainflow_range_mean(rf);
        ok = m && m->outside == want_out && memcmp(m->count, want_m, sizeof want_m) == 0;
    }
    sl_rainflow_free(rf);
    return ok;
}

static void test_random_against_textbook(void)
{
    static double x[20000];
    for (int trial = 0; trial < 600; trial++) {
        int kind = trial % 5;
        size_t n = trial % 4 == 0 ? next_rand() % 13 : trial % 50 == 1 ? 20000 : next_rand() % 5000;
        random_kind_series(x, n, kind);
        for (int method = 0; method < 2; method++) {
            for (int residue = 0; residue < 4; residue++) {
                cycles_t ref = ref_count(x, n, (sl_rainflow_method_t)method, (sl_rainflow_residue_t)residue);
                qsort(ref.c, ref.n, sizeof *ref.c, cycle_cmp);
                size_t chunk = trial % 3 == 0 ? 0 : trial % 3 == 1 ? 3000 : 9;
                int ok = same_as_textbook(x, n, (sl_rainflow_method_t)method, (sl_rainflow_residue_t)residue,
                                          chunk, 1, ref) &&
                         same_as_textbook(x, n, (sl_rainflow_method_t)method, (sl_rainflow_residue_t)residue,
                                          chunk, 0, ref);
                if (!ok)
                    fprintf(stderr, "textbook: trial %d kind %d n %zu, %s, residue %s, chunks of up to %zu\n", trial,
                            kind, n, sl_rainflow_method_name((sl_rainflow_method_t)method),
                            sl_rainflow_residue_name((sl_rainflow_residue_t)residue), chunk);
                CHECK(ok);
                free(ref.c);
            }
        }
    }
    /* four-point, without equal ranges: the very cycles of the textbook stack, indices too
     * (those on the start point close only when the history ends: the order differs) */
    for (int trial = 0; trial < 60; trial++) {
        size_t n = next_rand() % 5000;
        random_kind_series(x, n, (int[]){0, 1, 4}[trial % 3]);
        double *pv = malloc((n + 1) * sizeof *pv), *sv = malloc((n + 1) * sizeof *sv);
        uint64_t *pi = malloc((n + 1) * sizeof *pi), *si = malloc((n + 1) * sizeof *si);
        cycles_t ref = {malloc((n + 1) * sizeof(sl_rainflow_cycle_t)), 0};
        ref_four_point(pv, pi, ref_turning(x, n, pv, pi), 0, &ref, sv, si);
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.method = SL_RAINFLOW_FOUR_POINT;
        o.residue = SL_RAINFLOW_RESIDUE_DISCARD;
        cycles_t got = count_in_chunks(x, n, o, 1 + trial * 100, NULL);
        CHECK(same_cycles(got, ref));
        free(pv); free(sv); free(pi); free(si); free(ref.c); free(got.c);
    }
    /* a NaN or an infinity: EINVAL; the counter holds the 2,048-sample blocks before it */
    const double bad[] = {NAN, INFINITY, -INFINITY};
    for (int trial = 0; trial < 30; trial++) {
        size_t n = 1 + next_rand() % 10000, at = next_rand() % n, before = at / 2048 * 2048;
        random_kind_series(x, n, trial % 5);
        x[at] = bad[trial % 3];
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.keep_cycles = 1;
        sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
        CHECK(sl_rainflow_feed(rf, x, n) == SL_RAINFLOW_EINVAL);
        CHECK(sl_rainflow_stats(rf)->samples == before);
        CHECK(sl_rainflow_finish(rf) == SL_RAINFLOW_OK);
        cycles_t got = take_cycles(rf), ref = astm_direct(x, before);
        CHECK(same_cycles(got, ref));
        sl_rainflow_free(rf);
        free(got.c);
        free(ref.c);
    }
}

/* the parts of this test, each a ctest of its own (rainflow_PART) so that ctest -j runs them side
 * by side; each starts from the same seed, so that a part alone and the whole run (no argument,
 * or "all") count the same series */
static const char *const parts[] = {"examples", "ringdown", "ringdown_100k", "ringdown_1m", "textbook"};

static int run_part(const char *part)
{
    int all = strcmp(part, "all") == 0, known = all;
    if (all || strcmp(part, "examples") == 0) {
        known = 1;
        rng = 0x9E3779B97F4A7C15ULL;
        test_astm_example();
        test_iamlikeme_case2();
        test_wikipedia_example();
        test_iso12110_four_point();
        test_small_series();
        test_bad_input();
        test_three_point_equivalence();
        test_plain_fast_path();
        test_methods_agree_without_ties();
        test_chunks_and_merge();
        test_repeat_is_steady_state();
        test_repeat_method_free();
        test_gate();
        test_gate_groups();
        test_matrices();
    }
    if (all || strcmp(part, "ringdown") == 0) { known = 1; test_ring_down_then_impact(0, 3); }
    if (all || strcmp(part, "ringdown_100k") == 0) { known = 1; test_ring_down_then_impact(3, 4); }
    if (all || strcmp(part, "ringdown_1m") == 0) { known = 1; test_ring_down_then_impact(4, 5); }
    if (all || strcmp(part, "textbook") == 0) {
        known = 1;
        rng = 0x9E3779B97F4A7C15ULL;
        test_random_against_textbook();
    }
    return known;
}

int main(int argc, char **argv)
{
    if (argc > 2 || !run_part(argc == 2 ? argv[1] : "all")) {
        fprintf(stderr, "usage: test_rainflow [all");
        for (size_t i = 0; i < sizeof parts / sizeof *parts; i++) fprintf(stderr, " | %s", parts[i]);
        fprintf(stderr, "]\n");
        return 2;
    }
    return check_report("test_rainflow");
}
