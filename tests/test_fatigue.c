/* SPDX-License-Identifier: Apache-2.0 */
/* test_fatigue.c — S-N curves, Goodman, Palmgren-Miner damage and DEL against hand
 * computations.
 * Reference: EN 1993-1-9:2005 Fig. 7.1 construction: for category dsC at 2e6 cycles,
 * dsD = (2/5)^(1/3) dsC = 0.737 dsC at 5e6 and dsL = (5/100)^(1/5) dsD = 0.549 dsD at 1e8
 * (the standard prints 0.737 and 0.549); damage by hand with N = 2e6 (dsC/ds)^3 above dsD
 * and N = 5e6 (dsD/ds)^5 between dsL and dsD. */
#include "check.h"
#include "fatigue.h"
#include "rainflow.h"

#include <stdlib.h>

static void test_en1993_constants(void)
{
    sl_sn_curve_t c;
    CHECK(sl_sn_category(&c, "EN1993-1-9", 71.0, NULL) == SL_OK);
    double sd = sl_sn_range(&c, 5e6), sl = sl_sn_range(&c, 1e8);
    CHECK_CLOSE(sd / 71.0, 0.737, 0.0, 5e-4);      /* EN 1993-1-9 eq. 7.2 / Fig. 7.1 */
    CHECK_CLOSE(sl / sd, 0.549, 0.0, 5e-4);
    CHECK_CLOSE(sl_sn_cycles(&c, 71.0), 2e6, 1e-12, 0.0);
    CHECK_CLOSE(sl_sn_cycles(&c, 100.0), 2e6 * pow(0.71, 3), 1e-12, 0.0);
    CHECK_CLOSE(sl_sn_cycles(&c, 40.0), 5e6 * pow(sd / 40.0, 5), 1e-12, 0.0);
    CHECK(isinf(sl_sn_cycles(&c, 0.99 * sl)));
    CHECK(isinf(sl_sn_cycles(&c, 0.0)));
    CHECK(sl_sn_parse(&c, "IIW-2016:63", NULL) == SL_OK);
    CHECK_CLOSE(sl_sn_cycles(&c, 63.0), 2e6, 1e-12, 0.0);
    CHECK_CLOSE(sl_sn_range(&c, 1e7), 63.0 * pow(0.2, 1.0 / 3.0), 1e-12, 0.0);
    CHECK_CLOSE(sl_sn_cycles(&c, 20.0), 1e7 * pow(63.0 * pow(0.2, 1.0 / 3.0) / 20.0, 22.0), 1e-12, 0.0);
    sl_diag_t d;
    CHECK(sl_sn_parse(&c, "EN1993:71", &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "not in standards/sn-curves.csv");
    CHECK(sl_sn_parse(&c, "EN1993-1-9:-5", &d) == SL_EINVAL);
    /* the FAT class as the user typed it, a plain decimal: hexadecimal (0x47 = 71), blanks and
     * trailing text refused (issue 24: strtod read 0x47 as FAT 71, exit 0) */
    CHECK(sl_sn_parse(&c, "EN1993-1-9:0x47", &d) == SL_EINVAL);
    CHECK(sl_sn_parse(&c, "EN1993-1-9: 71", &d) == SL_EINVAL);
    CHECK(sl_sn_parse(&c, "EN1993-1-9:71 ", &d) == SL_EINVAL);
    CHECK(sl_sn_parse(&c, "EN1993-1-9:inf", &d) == SL_EINVAL);
    CHECK(sl_sn_parse(&c, "EN1993-1-9:71.0", NULL) == SL_OK);
    CHECK(sl_sn_parse(&c, "EN1993-1-9", &d) == SL_EINVAL);
}

static void test_basquin_haibach(void)
{
    sl_sn_curve_t b, h;
    CHECK(sl_sn_basquin(&b, 200.0, 1e6, 4.0, NULL) == SL_OK);
    CHECK_CLOSE(sl_sn_cycles(&b, 100.0), 1e6 * 16.0, 1e-12, 0.0);
    CHECK_CLOSE(sl_sn_cycles(&b, 1.0), 1e6 * pow(200.0, 4.0), 1e-12, 0.0); /* no knee */
    CHECK(sl_sn_haibach(&h, 100.0, 2e6, 3.0, 5e6, NULL) == SL_OK);
    CHECK_CLOSE(h.m2, 5.0, 0.0, 0.0);               /* Haibach: 2m - 1 */
    double sk = 100.0 * pow(0.4, 1.0 / 3.0);
    CHECK_CLOSE(sl_sn_cycles(&h, 10.0), 5e6 * pow(sk / 10.0, 5.0), 1e-12, 0.0); /* no cut-off */
    CHECK(sl_sn_two_slope(&h, 100.0, 2e6, 3.0, 1e6, 5.0, 1e8, NULL) == SL_EINVAL); /* knee < ref */
    CHECK(sl_sn_basquin(&b, NAN, 1e6, 3.0, NULL) == SL_EINVAL);
    CHECK(sl_sn_basquin(&b, 100.0, 1e6, 0.0, NULL) == SL_EINVAL);
}

static void test_goodman(void)
{
    CHECK_CLOSE(sl_sn_goodman(100.0, 0.0, 500.0), 100.0, 0, 0);
    CHECK_CLOSE(sl_sn_goodman(100.0, 250.0, 500.0), 200.0, 1e-15, 0);
    CHECK_CLOSE(sl_sn_goodman(100.0, -250.0, 500.0), 100.0, 0, 0); /* compressive mean: none */
    CHECK(isinf(sl_sn_goodman(100.0, 500.0, 500.0)));
}

static void test_spectrum_damage(void)
{
    /* a block spectrum by hand: 1e4 cycles of 100 MPa, 1e6 of 40 MPa, 1e7 of 20 MPa on
     * FAT 71; loads in kN m with 0.5 MPa per kN m */
    sl_sn_curve_t c;
    sl_sn_category(&c, "EN1993-1-9", 71.0, NULL);
    sl_fatigue_t f;
    CHECK(sl_fatigue_init(&f, &c, 0.5, 0.0, 3.0, NULL) == SL_OK);
    sl_fatigue_add(&f, 200.0, 0.0, 1e4);
    sl_fatigue_add(&f, 80.0, 0.0, 1e6);
    sl_fatigue_add(&f, 40.0, 0.0, 1e7);
    double sd = 71.0 * pow(0.4, 1.0 / 3.0), sl = sd * pow(0.05, 0.2);
    double d = 1e4 / (2e6 * pow(71.0 / 100.0, 3)) + 1e6 / (5e6 * pow(sd / 40.0, 5));
    CHECK(20.0 < sl); /* 20 MPa is below the cut-off: no damage */
    CHECK_CLOSE(f.damage, d, 1e-12, 0.0);
    double del = pow((1e4 * pow(200.0, 3) + 1e6 * pow(80.0, 3) + 1e7 * pow(40.0, 3)) / 1e7, 1.0 / 3.0);
    CHECK_CLOSE(sl_fatigue_del(&f, 1e7), del, 1e-12, 0.0);
    CHECK_CLOSE(f.cycles, 1e4 + 1e6 + 1e7, 1e-15, 0.0);
    /* one count's damage alone (sl_fatigue_damage: what the streamed counters sum), the same terms by
     * hand on each branch, f left as it was */
    CHECK_CLOSE(sl_fatigue_damage(&f, 200.0, 0.0, 1e4), 1e4 / (2e6 * pow(71.0 / 100.0, 3)), 1e-12, 0.0);
    CHECK_CLOSE(sl_fatigue_damage(&f, 80.0, 0.0, 1e6), 1e6 / (5e6 * pow(sd / 40.0, 5)), 1e-12, 0.0);
    CHECK(sl_fatigue_damage(&f, 40.0, 0.0, 1e7) == 0.0);
    CHECK_CLOSE(f.damage, d, 1e-12, 0.0);
    CHECK_CLOSE(f.cycles, 1e4 + 1e6 + 1e7, 1e-15, 0.0);
    /* a constant-amplitude spectrum: the DEL for its own count is its range */
    sl_fatigue_t g;
    sl_fatigue_init(&g, &c, 1.0, 0.0, 5.0, NULL);
    sl_fatigue_add(&g, 123.0, 10.0, 5e5);
    CHECK_CLOSE(sl_fatigue_del(&g, 5e5), 123.0, 1e-13, 0.0);
    CHECK(sl_fatigue_init(&g, &c, 0.0, 0.0, 3.0, NULL) == SL_EINVAL);
    CHECK(sl_fatigue_init(&g, &c, 1.0, -1.0, 3.0, NULL) == SL_EINVAL);
    CHECK(sl_fatigue_init(&g, &c, 1.0, 0.0, 0.0, NULL) == SL_EINVAL);
}

static void on_cycle(void *ctx, const sl_rainflow_cycle_t *cy)
{
    sl_fatigue_add(ctx, fabs(cy->to - cy->from), 0.5 * (cy->to + cy->from), cy->count);
}

static double damage_of(const double *x, size_t n, const sl_sn_curve_t *c)
{
    sl_fatigue_t f;
    sl_fatigue_init(&f, c, 1.0, 0.0, 3.0, NULL);
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.sink = on_cycle;
    o.sink_ctx = &f;
    sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
    sl_rainflow_feed(rf, x, n);
    sl_rainflow_finish(rf);
    sl_rainflow_free(rf);
    return f.damage;
}

static void test_adding_a_sample_never_lowers_damage(void)
{
    /* exact counting (no bins): one more sample at the end never lowers Miner's damage on
     * a Basquin curve (ASTM residue as half cycles) */
    sl_sn_curve_t c;
    sl_sn_basquin(&c, 100.0, 2e6, 3.0, NULL);
    unsigned long long r = 12345;
    double x[300];
    for (int trial = 0; trial < 300; trial++) {
        size_t n = 2 + (size_t)(trial % 290);
        for (size_t i = 0; i < n; i++) {
            r = r * 6364136223846793005ULL + 1442695040888963407ULL;
            x[i] = (double)((r >> 33) % 50) - 25.0;
        }
        double before = damage_of(x, n - 1, &c), after = damage_of(x, n, &c);
        CHECK(after >= before * (1.0 - 1e-12));
    }
}

static void test_spectrum_of_zero(void)
{
    /* a pure axial duty: M identically 0 (the grid of a constant signal is [lo, lo + 1]; by
     * definition a constant history has no cycle).  The zero span 0 >= 1e-9 * 0 left the
     * range grid empty and the counter was refused, read as "out of memory". */
    double x[5] = {0.0, 0.0, 0.0, 0.0, 0.0}, lo = -1.0, hi = -1.0;
    sl_rainflow_t *rf = sl_fatigue_spectrum(x, 5, 8, &lo, &hi);
    CHECK(rf != NULL);
    CHECK_CLOSE(lo, 0.0, 0.0, 0.0);
    CHECK_CLOSE(hi, 1.0, 0.0, 0.0);
    if (rf)
        CHECK(sl_rainflow_stats(rf)->full_cycles + sl_rainflow_stats(rf)->half_cycles == 0);
    sl_rainflow_free(rf);
    rf = sl_fatigue_spectrum_span(x, 0, 8, 0.0, 0.0, &lo, &hi); /* no turning point at all */
    CHECK(rf != NULL);
    sl_rainflow_free(rf);
}

int main(void)
{
    test_en1993_constants();
    test_basquin_haibach();
    test_goodman();
    test_spectrum_damage();
    test_spectrum_of_zero();
    test_adding_a_sample_never_lowers_damage();
    return check_report("test_fatigue");
}
