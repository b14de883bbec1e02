/* SPDX-License-Identifier: Apache-2.0 */
/* test_sizing.c — the checks of a bearing over a duty, on a history whose answers are known
 * by hand: the ring oscillates q1 = theta0 sin(2 pi t / T) under constant Fa, Fr, M.
 * Then every sample has the same P, so Pe = P (rolling weighting of a constant), one cycle
 * rolls 4 theta0 (revolutions 4 theta0 / 2 pi), L10h = 10^6 (Ca/P)^3 / (rev per h) with
 * rev per h = cycles per hour * revolutions (kinematic rule), s0 = C0a / P0, the bolt force
 * is constant (no fatigue), one oscillation of range 2 theta0 per cycle. */
#include "analysis.h"
#include "check.h"
#include "cube.h"
#include "dutycycle.h"
#include "fatigue.h"
#include "lubrication.h"
#include "raceway_pass.h"
#include "rainflow.h"
#include "run.h"
#include "signals.h"
#include "sizing.h"
#include "sizing_acc.h"
#include "trace.h"

#include <stdint.h>
#include <stdlib.h>

#define PI 3.14159265358979323846

/* ---- reference values from outside the code (hand calculations from the cited standards) ---- */

/* a working cycle of 20 s (1001 samples): the ring oscillates as in main(), Fa and Fr are
 * constant and the tilting moment swings once, M = m0 + (dm / 2) sin(2 pi t / 20 s), from m0
 * back to m0: rainflow (residue closed as a repeated history, the cycle repeats) sees exactly
 * one cycle of range dm, whatever the residue rule gives for the open history */
static sl_ringload_history_t *moment_swing(double m0, double dm)
{
    size_t n = 1001;
    sl_ringload_history_t *h = sl_ringload_history_new(n, 1, NULL);
    for (size_t k = 0; h && k < n; k++) {
        h->t[k] = 20.0 * (double)k / (double)(n - 1);
        h->q[k] = 0.6 * sin(2.0 * PI * h->t[k] / 20.0);
        h->qd[k] = 0.6 * 2.0 * PI / 20.0 * cos(2.0 * PI * h->t[k] / 20.0);
        h->fa[k] = 1.2e5;
        h->fr[k] = 1.5e4;
        h->m[k] = m0 + 0.5 * dm * sin(2.0 * PI * h->t[k] / 20.0);
        for (int r = 0; r < 5; r++) /* no directions given: Fr along the side M presses down (raceway_pass.h) */
            h->lambda[r][k] = 0.0;
        h->lambda[2][k] = -1.2e5;
        h->phase[k] = 0;
    }
    return h;
}

/* one cycle "swing" of 20 s at 120 cycles per hour, 20000 h target: 2.4e6 cycles in the life */
/* A four-point bearing of the maker's ratings (Ca 450 kN, C0a 3000 kN, pitch 1 m); with bolts:
 * 40 M20 (stress area 245 mm²) on a 1.1 m circle, permissible force 171.5 kN, load factor 0.3 */
static void maker_bearing(sl_bearing_t *b, int bolted)
{
    memset(b, 0, sizeof *b);
    snprintf(b->name, sizeof b->name, "maker");
    b->type = SL_BEARING_FOUR_POINT_BALL;
    b->pitch_diameter = 1.0;
    b->ca = 450e3;
    b->c0a = 3.0e6;
    if (!bolted)
        return;
    b->has_bolts = 1;
    b->bolt_count = 40;
    b->bolt_circle = 1.1;
    b->bolt_stress_area = 245e-6;
    b->bolt_limit = 171.5e3;
    b->bolt_load_factor = 0.3;
}

static void duty_of_one_cycle(sl_dutycycle_t *dc, sl_cycle_t *cycle, sl_phase_t *phase)
{
    memset(dc, 0, sizeof *dc);
    snprintf(dc->path, sizeof dc->path, "synthetic");
    *phase = (sl_phase_t){.name = "swing", .duration = 20.0, .temperature = NAN};
    *cycle = (sl_cycle_t){.name = "swing", .n_joints = 1, .n_phases = 1, .phase = phase};
    dc->n_cycles = 1;
    dc->cycle = cycle;
    dc->duty = (sl_duty_t){.present = 1, .hours_per_year = 2000, .target_hours = 20000, .reliability = 90,
                           .application_factor = 1.45, .n_uses = 1};
    dc->duty.use[0] = (sl_use_t){.cycle = 0, .share = 1.0, .cycles_per_hour = 120};
}

/* the duty of one cycle (duty_of_one_cycle) and the maker's bearing (maker_bearing), bolted or not */
typedef struct {
    sl_dutycycle_t dc;
    sl_cycle_t cycle;
    sl_phase_t phase;
    sl_bearing_t b;
} duty_case_t;

static void duty_case(duty_case_t *u, int bolted)
{
    duty_of_one_cycle(&u->dc, &u->cycle, &u->phase);
    maker_bearing(&u->b, bolted);
}

/* Bolt fatigue damage by hand, EN 1993-1-9:2005.  Table 8.1 detail 14 (bolts in tension,
 * stress on the tensile stress area As): category dsC = 50 MPa at NC = 2e6; Fig. 7.1 / eq. 7.2:
 * m = 3 down to dsD = (2/5)^(1/3) dsC = 36.840 MPa at 5e6, m = 5 down to the cut-off
 * dsL = (5/100)^(1/5) dsD = 20.236 MPa at 1e8, no damage below.  Miner: D = sum n / N.
 * The bolt: 40 M20 (As = 245 mm^2) on a 1.1 m circle, load factor Phi = 0.3 (the share of
 * the external bolt force that reaches the bolt).  Rigid ring: F = 4 M / (n Db) - Fa / n, so
 * with Fa constant a moment range dM gives dF = 4 dM / (40 * 1.1 m) and
 * dsigma = Phi dF / As.
 *  dM = 539 kN m: dF = 4 * 539000 / 44 = 49000 N, dsigma = 0.3 * 49000 / 245e-6 = 60.0 MPa;
 *    N = 2e6 (50/60)^3 = 2e6 * 125/216 = 1 157 407.4; per cycle D = 8.64e-7; over the life
 *    (120/h * 20000 h = 2.4e6 cycles) D = 2.4e6 / 1 157 407.4 = 2.0736 (fails).
 *  dM = 269.5 kN m: dsigma = 30.0 MPa, between dsL and dsD: N = 5e6 (36.840/30)^5 =
 *    5e6 * 2.79261 = 1.39631e7; D = 2.4e6 / 1.39631e7 = 0.17188.
 *  dM = 134.75 kN m: dsigma = 15.0 MPa < dsL = 20.24 MPa: D = 0. */
static void test_bolt_fatigue_en1993(void)
{
    duty_case_t one;
    duty_case(&one, 1);
    const double dm[3] = {539e3, 269.5e3, 134.75e3};
    const double per_cycle[3] = {1.0 / 1157407.4074074074, 1.0 / 1.3963053583e7, 0.0};
    const double life[3] = {2.0736, 0.17188217, 0.0};
    for (int i = 0; i < 3; i++) {
        sl_ringload_history_t *h = moment_swing(400e3, dm[i]);
        const sl_ringload_history_t *hist[1] = {h};
        sl_sizing_t s;
        sl_diag_t d;
        CHECK(h && sl_sizing_evaluate(&one.dc, hist, &one.b, &s, &d) == SL_OK);
        CHECK_CLOSE(s.cycle[0].bolt_damage, per_cycle[i], 1e-9, 1e-20);
        CHECK_CLOSE(s.bolt_damage_life, life[i], 1e-7, 1e-15);
        const sl_check_t *c = NULL;
        for (size_t k = 0; k < s.n_checks; k++)
            if (strcmp(s.check[k].name, "bolt fatigue damage") == 0)
                c = &s.check[k];
        CHECK(c != NULL);
        if (c) {
            CHECK_CLOSE(c->value, life[i], 1e-7, 1e-15);
            CHECK(c->pass == (life[i] <= 1.0));
            CHECK_CONTAINS(c->basis, "category 50");
        }
        sl_sizing_clear(&s);
        sl_ringload_history_free(h);
    }
}

/* Damage of a structural detail by hand (Palmgren-Miner), EN 1993-1-9:2005 category 71:
 * dsC = 71 MPa at 2e6, m = 3 to dsD = (2/5)^(1/3) 71 = 52.313 MPa at 5e6, m = 5 to 1e8.
 * Detail stress = factor * M.
 *  factor 2e-4 MPa/(N m), dM = 500 kN m: dsigma = 100 MPa; N = 2e6 (71/100)^3 = 2e6 * 0.357911
 *    = 715 822; damage per hour = 120 / 715 822 = 1.67639e-4; over 20000 h D = 3.35279.
 *  factor 0.9e-4 MPa/(N m), dM = 500 kN m: dsigma = 45 MPa < dsD: N = 5e6 (52.313/45)^5 =
 *    5e6 * 2.12322 = 1.06161e7; D = 2.4e6 / 1.06161e7 = 0.226071. */
static void test_detail_damage_en1993(void)
{
    sl_dutycycle_t dc;
    sl_cycle_t cycle;
    sl_phase_t phase;
    duty_of_one_cycle(&dc, &cycle, &phase);
    dc.n_details = 1;
    snprintf(dc.detail[0].name, sizeof dc.detail[0].name, "ring-weld");
    snprintf(dc.detail[0].signal, sizeof dc.detail[0].signal, "M");
    snprintf(dc.detail[0].category, sizeof dc.detail[0].category, "EN1993-1-9:71");
    CHECK(sl_sn_parse(&dc.detail[0].curve, "EN1993-1-9:71", NULL) == SL_OK);
    const double factor[2] = {2e-4, 0.9e-4}, per_hour[2] = {120.0 / 715822.0, 120.0 / 1.06161203e7};
    const double life[2] = {3.3527888, 0.22607129};
    sl_ringload_history_t *h = moment_swing(400e3, 500e3);
    const sl_ringload_history_t *hist[1] = {h};
    for (int i = 0; i < 2; i++) {
        dc.detail[0].stress_factor = factor[i];
        sl_structure_t st;
        sl_diag_t d;
        CHECK(h && sl_sizing_structure(&dc, hist, &st, &d) == SL_OK);
        CHECK(st.n_checks == 1);
        CHECK_CLOSE(st.damage_per_hour[0], per_hour[i], 1e-7, 0);
        CHECK_CLOSE(st.check[0].value, life[i], 1e-7, 0);
        CHECK(st.check[0].pass == (life[i] <= 1.0) && st.pass == (life[i] <= 1.0));
    }
    sl_ringload_history_free(h);
}

/* The defaults of a case that gives no application factor and no conformity: the loader
 * takes fs = 1.45 and conformity 0.53, says so in its defaults list (written verbatim to the
 * results JSON's "defaults"), and the sizing uses them.
 *  fs = 1.45: Liyuan Drive, "slewing bearing selection" (liyuandrive.com/?p=16838), table of
 *    recommended fs: heavy duty, "Port Cranes, Excavators", 1.30 - 1.45 (1.45 the upper end);
 *    the code also names Rothe Erde's grab-duty value (not checked here: no copy of that
 *    catalogue was at hand).
 *  conformity 0.53 (groove radius / ball diameter of a four-point slewing ring): the code's
 *    default note names no source and none was verified for this test [U]; the test pins the
 *    value and that the note names it, and that the film uses it. */
static void test_defaults_of_a_case(void)
{
    FILE *f = fopen("cases/excavator-working-cycle.xml", "rb");
    CHECK(f != NULL);
    if (!f)
        return;
    static char buf[1 << 20];
    size_t len = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[len] = '\0';
    const char *cut[2] = {" application-factor=\"1.45\"", " conformity=\"0.53\""};
    for (int i = 0; i < 2; i++) { /* the case without them */
        char *at = strstr(buf, cut[i]);
        CHECK(at != NULL);
        if (at) {
            size_t n = strlen(cut[i]);
            memmove(at, at + n, strlen(at + n) + 1);
        }
    }
    sl_dutycycle_t dc;
    sl_diag_t d;
    int st = sl_dutycycle_load_buffer(buf, strlen(buf), "cases/excavator-working-cycle.xml", &dc, &d);
    CHECK(st == SL_OK);
    if (st != SL_OK) {
        fprintf(stderr, "%s\n", d.message);
        return;
    }
    CHECK_CLOSE(dc.duty.application_factor, 1.45, 0, 0);
    CHECK_CLOSE(dc.lubricant.conformity, 0.53, 0, 0);
    int named_fs = 0, named_conformity = 0;
    for (size_t k = 0; k < dc.n_defaults; k++) {
        if (strstr(dc.defaults[k], "application factor 1.45") && strstr(dc.defaults[k], "Liyuan") &&
            strstr(dc.defaults[k], "Rothe Erde"))
            named_fs = 1;
        if (strstr(dc.defaults[k], "conformity 0.53"))
            named_conformity = 1;
    }
    CHECK(named_fs);
    CHECK(named_conformity);
    /* the values used: fs is the limit of the static check, the conformity the groove radius of
     * the film (ry = f Dw / (2 f - 1), Hamrock-Dowson): the same film as at an explicit 0.53 */
    sl_cycle_t cycle;
    sl_phase_t phase;
    sl_dutycycle_t syn;
    duty_of_one_cycle(&syn, &cycle, &phase);
    syn.duty.application_factor = dc.duty.application_factor;
    sl_bearing_t b;
    maker_bearing(&b, 0);
    sl_ringload_history_t *h = moment_swing(400e3, 100e3);
    const sl_ringload_history_t *hist[1] = {h};
    sl_sizing_t s;
    CHECK(h && sl_sizing_evaluate(&syn, hist, &b, &s, &d) == SL_OK);
    CHECK(strcmp(s.check[0].name, "static safety") == 0);
    CHECK_CLOSE(s.check[0].limit, 1.45, 0, 0);
    CHECK_CLOSE(s.check[0].utilisation, 1.45 / s.static_safety, 1e-12, 0);
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
    sl_lubricant_t explicit_053 = dc.lubricant;
    explicit_053.conformity = 0.53;
    sl_film_t got = sl_lube_ball_film(&dc.lubricant, 5000.0, 0.2, 0.03, 1.0, 0.785398163397448);
    sl_film_t want = sl_lube_ball_film(&explicit_053, 5000.0, 0.2, 0.03, 1.0, 0.785398163397448);
    CHECK_CLOSE(got.h_min, want.h_min, 0, 0);
    sl_dutycycle_clear(&dc);
}


/* ---- the streaming analysis against the whole history held in memory (a second formulation:
 * the arrays that run held before it streamed) and against hand counts ---------------------- */

/* decimation by hand: 16386 samples fall into ceil(16386 / 4096) = 5 per bucket, ceil(16386 / 5)
 * = 3278 buckets; v_k = k for even k, -k for odd k, at t = k / 2.  Bucket 0 (k 0..4: 0, -1, 2,
 * -3, 4): first 0 at t 0, min -3 at t 1.5, max and last 4 at t 2; bucket 1 (k 5..9: -5, 6, -7,
 * 8, -9): first -5 at t 2.5, max 8 at t 4, min and last -9 at t 4.5; the last bucket holds
 * k 16385 alone (-16385 at t 8192.5).  Points: 3 a bucket, 1 for the last: 3 * 3277 + 1 =
 * 9832.  Up to 4096 samples: one a bucket. */
static void test_trace_by_hand(void)
{
    sl_trace_t tr;
    CHECK(sl_trace_init(&tr, 1, 16386) == SL_OK);
    CHECK(tr.per_bucket == 5 && tr.n_buckets == 3278);
    for (size_t k = 0; k < 16386; k++)
        sl_trace_add(&tr, 0, k, 0.5 * (double)k, k % 2 ? -(double)k : (double)k);
    double *x = malloc(SL_TRACE_POINTS(&tr) * sizeof *x), *y = malloc(SL_TRACE_POINTS(&tr) * sizeof *y);
    size_t n = sl_trace_points(&tr, 0, x, y);
    CHECK(n == 9832);
    CHECK(y[0] == 0.0 && x[0] == 0.0 && y[1] == -3.0 && x[1] == 1.5 && y[2] == 4.0 && x[2] == 2.0);
    CHECK(y[3] == -5.0 && x[3] == 2.5 && y[4] == 8.0 && x[4] == 4.0 && y[5] == -9.0 && x[5] == 4.5);
    CHECK(y[n - 1] == -16385.0 && x[n - 1] == 8192.5);
    free(x);
    free(y);
    sl_trace_clear(&tr);
    CHECK(sl_trace_init(&tr, 1, 4096) == SL_OK);
    CHECK(tr.per_bucket == 1 && tr.n_buckets == 4096);
    sl_trace_clear(&tr);
}

/* the paper's digging task (cases/salinic-digging.xml, 301 samples) and the same resampled to
 * 30001 samples: the analysis's peaks, M spectrum (counted on the turning points of M), q1
 * oscillations and kept samples against the whole history counted at once */
static void stream_against_history(size_t steps)
{
    sl_dutycycle_t dc;
    sl_diag_t d;
    CHECK(sl_dutycycle_load("cases/salinic-digging.xml", &dc, &d) == SL_OK);
    if (steps) {
        dc.cycle[0].phase[0].n_steps = steps;
        dc.cycle[0].phase[0].step = dc.cycle[0].phase[0].duration / (double)steps;
    }
    sl_ringload_history_t *h = sl_ringload_history_compute(&dc.machine, &dc.cycle[0], &d);
    CHECK(h != NULL);
    sl_probe_t probes[2] = {{.by_index = 1, .k = h ? h->n / 3 : 0}, {.t = h ? h->t[h->n / 2] : 0.0}};
    sl_analysis_pass_t pass = {.probes = probes, .n_probes = 2};
    sl_cycle_result_t r;
    CHECK(sl_analysis_cycle(&dc, 0, &pass, &r, &d) == SL_OK);
    if (h) {
        CHECK(r.n == h->n);
        char name[32];
        for (size_t s = 0; s < r.n_signals; s++) {
            sl_signal_name(sl_signals_at(r.n_joints, s), name, sizeof name);
            const double *v = sl_ringload_history_signal(h, name);
            size_t imin, imax;
            sl_ringload_extremes(v, h->n, &imin, &imax);
            CHECK(r.peak[s].min == v[imin] && r.peak[s].k_min == imin && r.peak[s].t_min == h->t[imin]);
            CHECK(r.peak[s].max == v[imax] && r.peak[s].k_max == imax && r.peak[s].t_max == h->t[imax]);
            CHECK(r.probe[0].value[s] == v[h->n / 3] && r.probe[1].value[s] == v[h->n / 2]);
        }
        CHECK(r.probe[0].found_k == h->n / 3 && r.probe[1].found_k == h->n / 2);
        double lo, hi;
        sl_rainflow_t *whole = sl_fatigue_spectrum(h->m, h->n, SL_ANALYSIS_SPECTRUM_BINS, &lo, &hi);
        CHECK(whole && lo == r.spectrum_lo && hi == r.spectrum_hi);
        const sl_rainflow_matrix_t *a = sl_rainflow_range_mean(whole), *b = sl_rainflow_range_mean(r.spectrum);
        for (size_t k = 0; whole && k < SL_ANALYSIS_SPECTRUM_BINS * SL_ANALYSIS_SPECTRUM_BINS; k++)
            CHECK(a->count[k] == b->count[k]);
        CHECK(whole && sl_rainflow_stats(whole)->full_cycles == sl_rainflow_stats(r.spectrum)->full_cycles);
        CHECK(whole && sl_rainflow_stats(r.spectrum)->samples < h->n); /* only the turning points */
        sl_rainflow_free(whole);
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.residue = SL_RAINFLOW_RESIDUE_REPEAT;
        o.keep_cycles = 1;
        sl_rainflow_t *q1 = sl_rainflow_new(&o, NULL);
        sl_rainflow_feed(q1, h->q, h->n);
        sl_rainflow_finish(q1);
        const sl_rainflow_cycle_t *cy;
        size_t nc = sl_rainflow_cycles(q1, &cy), shown = 0;
        for (size_t k = 0; k < nc && shown < SL_ANALYSIS_OSCILLATIONS; k++) {
            if (fabs(cy[k].to - cy[k].from) * 180.0 / PI < 1e-6)
                continue;
            CHECK(shown < r.n_oscillations && r.oscillation[shown].from == cy[k].from &&
                  r.oscillation[shown].start == cy[k].start && r.oscillation[shown].end == cy[k].end);
            shown++;
        }
        CHECK(shown == r.n_oscillations);
        sl_rainflow_free(q1);
        /* the static diagram keeps the sample of the largest M */
        double *pm = malloc(2 * r.n_buckets * sizeof *pm), *pf = malloc(2 * r.n_buckets * sizeof *pf), best = -INFINITY;
        size_t np = sl_cycle_result_static_points(&r, 0, pm, pf);
        for (size_t k = 0; k < np; k++)
            best = fmax(best, pm[k]);
        size_t imin, imax;
        sl_ringload_extremes(h->m, h->n, &imin, &imax);
        CHECK(best == h->m[imax]);
        CHECK(steps ? np < h->n : np == h->n);
        free(pm);
        free(pf);
    }
    sl_cycle_result_clear(&r);
    sl_ringload_history_free(h);
    sl_dutycycle_clear(&dc);
}

/* the pass's tap (analysis.h sl_analysis_pass_t.tap, a study's held samples): shown every sample
 * of the cycle once, in order, before it counts; its failure stops the pass with its status.
 * Reference: the paper's digging task (cases/salinic-digging.xml, 301 samples) as the kernel's
 * history of the whole cycle at once (sl_ringload_history_compute), sample by sample. */
typedef struct {
    const sl_ringload_history_t *h;
    size_t n, bad, fail_at;          /* fail_at: the sample whose tap fails (SIZE_MAX: none) */
} tap_seen_t;

static int tap_sample(void *ctx, const sl_ringload_sample_t *x)
{
    tap_seen_t *t = ctx;
    size_t k = x->index;
    t->bad += k != t->n || k >= t->h->n || x->m != t->h->m[k] || x->fa != t->h->fa[k] || x->q[0] != t->h->q[k];
    t->n++;
    return k == t->fail_at ? SL_EIO : SL_OK;
}

static void test_pass_tap(void)
{
    sl_dutycycle_t dc;
    sl_diag_t d;
    CHECK(sl_dutycycle_load("cases/salinic-digging.xml", &dc, &d) == SL_OK);
    sl_ringload_history_t *h = sl_ringload_history_compute(&dc.machine, &dc.cycle[0], &d);
    CHECK(h && h->n == 301);
    if (!h) {
        sl_dutycycle_clear(&dc);
        return;
    }
    tap_seen_t t = {h, 0, 0, 100};
    sl_analysis_pass_t pass = {.tap = tap_sample, .tap_ctx = &t};
    sl_cycle_result_t r;
    CHECK(sl_analysis_cycle(&dc, 0, &pass, &r, &d) == SL_EIO); /* bad first: the tap fails at sample 100 */
    CHECK(t.n == 101 && t.bad == 0);
    t = (tap_seen_t){h, 0, 0, SIZE_MAX};
    CHECK(sl_analysis_cycle(&dc, 0, &pass, &r, &d) == SL_OK);
    CHECK(t.n == h->n && t.bad == 0);
    size_t imin, imax;
    sl_ringload_extremes(h->m, h->n, &imin, &imax);
    long m = sl_signals_find(r.n_joints, "M");
    CHECK(m >= 0 && r.peak[m].max == h->m[imax] && r.peak[m].k_max == imax); /* the samples counted as well */
    sl_cycle_result_clear(&r);
    sl_ringload_history_free(h);
    sl_dutycycle_clear(&dc);
}

/* a run of the working-cycle case: every candidate's figures streamed in one pass equal the
 * same candidate checked on the histories held in memory */
static void test_run_against_history(void)
{
    sl_dutycycle_t dc, copy;
    sl_diag_t d;
    CHECK(sl_dutycycle_load("cases/excavator-working-cycle.xml", &dc, &d) == SL_OK);
    CHECK(sl_dutycycle_load("cases/excavator-working-cycle.xml", &copy, &d) == SL_OK);
    sl_run_t run;
    CHECK(sl_run_compute(&run, &dc, &d) == SL_OK);
    sl_ringload_history_t *h = sl_ringload_history_compute(&copy.machine, &copy.cycle[0], &d);
    const sl_ringload_history_t *hist[1] = {h};
    for (size_t b = 0; h && b < copy.n_bearings; b++) {
        sl_sizing_t s;
        CHECK(sl_sizing_evaluate(&copy, hist, &copy.bearing[b], &s, &d) == SL_OK);
        CHECK(s.static_safety == run.sizing[b].static_safety && s.static_sample == run.sizing[b].static_sample);
        CHECK(s.l10_hours == run.sizing[b].l10_hours && s.lnm_hours == run.sizing[b].lnm_hours);
        CHECK(s.equivalent_load == run.sizing[b].equivalent_load && s.n_checks == run.sizing[b].n_checks);
        CHECK(s.cycle[0].film.used == run.sizing[b].cycle[0].film.used);
        sl_sizing_clear(&s);
    }
    CHECK(run.has_structure);
    sl_structure_t st;
    CHECK(h && sl_sizing_structure(&copy, hist, &st, &d) == SL_OK && st.check[0].value == run.structure.check[0].value);
    sl_ringload_history_free(h);
    sl_run_clear(&run);
    sl_dutycycle_clear(&copy);
}


/* A load spectrum in the duty, by hand (the rating basis, ISO 281 with the DG03 dynamic load
 * P = 0.75 Fr + |Fa| + 2 M / Dpw and L10h = 10^6 Ca^p / sum over the duty of revolutions per
 * hour times P^p: Palmgren-Miner in revolutions).  The maker's bearing (Ca 450 kN, Dpw 1 m,
 * p = 3).  Duty A: the moment swing (M 400 +- 100 kN m, Fa 120 kN, Fr 15 kN) alone at 120/h.
 * Duty B: the same cycle with share 0.5, and a spectrum with share 0.5 of two rows:
 *   row 1: Fa 150 kN, Fr 10 kN, M 300 kN m at 2 r/min for 0.75 of the time: 90 rev/h,
 *          P1 = 7.5 + 150 + 600 = 757.5 kN;
 *   row 2: Fa 200 kN, Fr 20 kN, M 520 kN m, 30 revolutions an hour:
 *          P2 = 15 + 200 + 1040 = 1255 kN.
 * The cycle's weight is share times its rate (0.5 * 120 an operating hour), the rows' their
 * share times their revolutions, so 1 / L_B = 0.5 / L_A + 0.5 (90 P1^3 + 30 P2^3) / (10^6 Ca^3).
 * The rows enter the static check too: C0a / P0, P0 = |Fa| + 4.37 M / Dpw + 3.44 Fr: row 2
 * gives 3000 / (200 + 2272.4 + 68.8) = 1.180545, below the cycle's 3000 / (120 + 4.37 * 500 +
 * 3.44 * 15) = 1.273020 (its largest M, 500 kN m): row 2 governs. */
static void test_spectrum_in_the_duty(void)
{
    duty_case_t one;
    duty_case(&one, 0);
    sl_ringload_history_t *h = moment_swing(400e3, 200e3);
    const sl_ringload_history_t *hist[1] = {h};
    sl_sizing_t a, bb;
    sl_diag_t d;
    CHECK(h && sl_sizing_evaluate(&one.dc, hist, &one.b, &a, &d) == SL_OK);
    sl_spectrum_row_t rows[2] = {{150e3, 10e3, 300e3, 2.0 * 60.0 * 0.75, 0.75}, {200e3, 20e3, 520e3, 30.0, 0.0}};
    sl_spectrum_t sp = {.name = "sheet", .n_rows = 2, .row = rows};
    one.dc.n_spectra = 1;
    one.dc.spectrum = &sp;
    one.dc.duty.n_uses = 2;
    one.dc.duty.use[0].share = 0.5; /* half the hours at 120/h: 60 an operating hour */
    one.dc.duty.use[1] = (sl_use_t){.cycle = (size_t)-1, .spectrum = 0, .share = 0.5};
    CHECK(sl_sizing_evaluate(&one.dc, hist, &one.b, &bb, &d) == SL_OK);
    double p1 = 757.5e3, p2 = 1255e3, ca3 = pow(450e3, 3.0);
    CHECK_CLOSE(a.static_safety, 1.273020, 1e-6, 0);
    double inv = 0.5 / a.l10_hours + 0.5 * (90.0 * pow(p1, 3.0) + 30.0 * pow(p2, 3.0)) / (1e6 * ca3);
    CHECK_CLOSE(bb.l10_hours, 1.0 / inv, 1e-12, 0);
    CHECK_CLOSE(bb.revolutions_per_hour, 0.5 * a.revolutions_per_hour + 0.5 * (90.0 + 30.0), 1e-12, 0);
    CHECK_CLOSE(bb.static_safety, 3.0e6 / (200e3 + 4.37 * 520e3 + 3.44 * 20e3), 1e-12, 0);
    CHECK_CLOSE(bb.static_safety, 1.180545, 1e-6, 0);
    CHECK(strstr(bb.check[0].where, "spectrum 'sheet', row 2") != NULL);
    CHECK(bb.check[0].has_loads && bb.check[0].fa == 200e3 && bb.check[0].m == 520e3);
    /* the bolts: with row 2 at M = 600 kN m the most loaded bolt (4 M / (n Db) - Fa / n, 40 bolts
     * on 1.1 m) carries 4 * 600e3 / 44 - 200e3 / 40 = 49 545.45 N, above the cycle's
     * 4 * 500e3 / 44 - 120e3 / 40 = 42 454.55 N: the row governs, and the check says so */
    sl_sizing_t bolted;
    maker_bearing(&one.b, 1);
    rows[1].m = 600e3;
    CHECK(sl_sizing_evaluate(&one.dc, hist, &one.b, &bolted, &d) == SL_OK);
    const sl_check_t *bf = NULL;
    for (size_t k = 0; k < bolted.n_checks; k++)
        if (strcmp(bolted.check[k].id, SL_CHECK_BOLT_FORCE) == 0)
            bf = &bolted.check[k];
    CHECK(bf != NULL);
    if (bf) {
        CHECK_CLOSE(bf->value, 4.0 * 600e3 / 44.0 - 200e3 / 40.0, 1e-12, 0);
        CHECK(strstr(bf->where, "spectrum 'sheet', row 2") != NULL && !bf->at_sample);
        CHECK(bf->has_loads && bf->fa == 200e3 && bf->fr == 20e3 && bf->m == 600e3);
    }
    sl_sizing_clear(&bolted);
    sl_sizing_clear(&a);
    sl_sizing_clear(&bb);
    sl_ringload_history_free(h);
}

/* Load cases, by hand: the maker's bearing with a straight static curve (0, 2000 kN m) -
 * (6000 kN, 0) by KD 600's rule (four-point, the type's default series):
 *   "test": Fa 300 kN, Fr 40 kN, M 500 kN m, fstat 1.25:
 *     I  (300 + 5.046 * 40, 500) = (501.84, 500): s = 1 / (0.08364 + 0.25) = 2.997243;
 *     II (1.225 * 300 + 2.676 * 40, 1.225 * 500) = (474.54, 612.5): s = 1 / (0.07909 + 0.30625)
 *        = 2.595139; I governs: 2.997243 >= 1.25 passes;
 *   "uplift": Fa -100 kN, Fr 0, M 1900 kN m, fstat 1.45: I s = 1 / (100/6000 + 0.95) = 1.034483
 *     < 1.45 fails; and it is said to lift off.
 * Without a curve the generic C0a / P0: "test" 3000 / (300 + 2185 + 137.6) = 1.143901. */
static void test_load_cases(void)
{
    duty_case_t one;
    duty_case(&one, 0);
    one.b.n_curve = 2;
    one.b.curve[0] = (sl_curve_point_t){0.0, 2000e3};
    one.b.curve[1] = (sl_curve_point_t){6000e3, 0.0};
    sl_loadcase_t lc[2] = {{.name = "test", .fstat = 1.25, .kind = SL_LOADCASE_LOADS, .fa = 300e3, .fr = 40e3, .m = 500e3},
                           {.name = "uplift", .fstat = 1.45, .kind = SL_LOADCASE_LOADS, .fa = -100e3, .m = 1900e3}};
    one.dc.n_loadcases = 2;
    one.dc.loadcase = lc;
    sl_ringload_history_t *h = moment_swing(100e3, 50e3);
    const sl_ringload_history_t *hist[1] = {h};
    sl_sizing_t s;
    sl_diag_t d;
    CHECK(h && sl_sizing_evaluate(&one.dc, hist, &one.b, &s, &d) == SL_OK);
    const sl_check_t *t = NULL, *u = NULL;
    for (size_t k = 0; k < s.n_checks; k++) {
        if (strcmp(s.check[k].id, SL_CHECK_LOADCASE_STATIC) == 0 && strstr(s.check[k].name, "'test'")) t = &s.check[k];
        if (strcmp(s.check[k].id, SL_CHECK_LOADCASE_STATIC) == 0 && strstr(s.check[k].name, "'uplift'")) u = &s.check[k];
    }
    CHECK(t && u);
    if (t && u) {
        CHECK_CLOSE(t->value, 1.0 / (501.84 / 6000.0 + 0.25), 1e-12, 0);
        CHECK_CLOSE(t->value, 2.997243, 1e-6, 0);
        CHECK(t->pass && t->limit == 1.25 && t->factor == 1.25);
        CHECK_CLOSE(u->value, 1.0 / (100.0 / 6000.0 + 0.95), 1e-12, 0);
        CHECK(!u->pass && u->fa == -100e3);
    }
    CHECK(!s.pass);
    int lift = 0;
    for (size_t k = 0; k < s.n_notes; k++)
        lift |= strstr(s.note[k], "'uplift'") && strstr(s.note[k], "lifts off");
    CHECK(lift);
    sl_sizing_clear(&s);
    one.b.n_curve = 0; /* no curve: C0a / generic P0 */
    CHECK(sl_sizing_evaluate(&one.dc, hist, &one.b, &s, &d) == SL_OK);
    for (size_t k = 0; k < s.n_checks; k++)
        if (strcmp(s.check[k].id, SL_CHECK_LOADCASE_STATIC) == 0 && strstr(s.check[k].name, "'test'"))
            CHECK_CLOSE(s.check[k].value, 3.0e6 / (300e3 + 4.37 * 500e3 + 3.44 * 40e3), 1e-12, 0);
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* Each load case against its own fstat (RE-static: the loads times the case's fstat must lie
 * under the curve; here the generic C0a / P0 of the four-point type, P0 = Fa + 4.37 M + 3.44 Fr),
 * not the duty's application factor (1.45 in this duty): one case passes only by its own
 * smaller fstat, one fails only by its own larger one.  By hand, C0a = 3000 kN, Fr = 0:
 *   "mild":   Fa 300 kN, M 500 kN m, fstat 1.10: P0 = 300 + 2185 = 2485 kN, s0 = 1.2072435;
 *             utilisation 1.10 / 1.2072435 = 0.9111667 passes (against 1.45: 1.2011 fails);
 *   "strict": Fa 300 kN, M 380 kN m, fstat 1.60: P0 = 300 + 1660.6 = 1960.6 kN, s0 = 1.5301438;
 *             utilisation 1.60 / 1.5301438 = 1.0456533 fails (against 1.45: 0.9476 passes).
 * The most loaded bolt (40 bolts on Db = 1.1 m, rigid ring, F = 4 M / (n Db) - Fa / n) times the
 * case's fstat:
 *   "mild":   (4 * 500e3 / 44 - 300e3 / 40) * 1.10 = 37954.545 * 1.10 = 41750.000 N;
 *   "strict": (4 * 380e3 / 44 - 300e3 / 40) * 1.60 = 27045.455 * 1.60 = 43272.727 N (the largest);
 *   against the permissible 171.5 kN: 0.2434402 and 0.2523191. */
static void test_load_case_own_fstat(void)
{
    duty_case_t one;
    duty_case(&one, 1);
    sl_loadcase_t lc[2] = {{.name = "mild", .fstat = 1.10, .kind = SL_LOADCASE_LOADS, .fa = 300e3, .m = 500e3},
                           {.name = "strict", .fstat = 1.60, .kind = SL_LOADCASE_LOADS, .fa = 300e3, .m = 380e3}};
    one.dc.n_loadcases = 2;
    one.dc.loadcase = lc;
    CHECK(one.dc.duty.application_factor == 1.45);
    sl_ringload_history_t *h = moment_swing(100e3, 50e3);
    const sl_ringload_history_t *hist[1] = {h};
    sl_sizing_t s;
    sl_diag_t d;
    CHECK(h && sl_sizing_evaluate(&one.dc, hist, &one.b, &s, &d) == SL_OK);
    const sl_check_t *st[2] = {NULL, NULL}, *bf[2] = {NULL, NULL};
    for (size_t k = 0; k < s.n_checks; k++)
        for (int i = 0; i < 2; i++) {
            const char *quoted[2] = {"'mild'", "'strict'"};
            if (!strstr(s.check[k].name, quoted[i]))
                continue;
            if (strcmp(s.check[k].id, SL_CHECK_LOADCASE_STATIC) == 0)
                st[i] = &s.check[k];
            if (strcmp(s.check[k].id, SL_CHECK_LOADCASE_BOLT_FORCE) == 0)
                bf[i] = &s.check[k];
        }
    CHECK(st[0] && st[1] && bf[0] && bf[1]);
    if (st[0] && st[1]) {
        CHECK_CLOSE(st[0]->value, 1.2072435, 1e-7, 0);
        CHECK_CLOSE(st[0]->utilisation, 0.9111667, 1e-6, 0);
        CHECK(st[0]->pass && st[0]->limit == 1.10);
        CHECK_CLOSE(st[1]->value, 1.5301438, 1e-7, 0);
        CHECK_CLOSE(st[1]->utilisation, 1.0456533, 1e-6, 0);
        CHECK(!st[1]->pass && st[1]->limit == 1.60);
    }
    if (bf[0] && bf[1]) {
        CHECK_CLOSE(bf[0]->value, 41750.0, 1e-9, 0);
        CHECK_CLOSE(bf[0]->utilisation, 0.2434402, 1e-6, 0);
        CHECK_CLOSE(bf[1]->value, 43272.727, 1e-7, 0);
        CHECK_CLOSE(bf[1]->utilisation, 0.2523191, 1e-6, 0);
    }
    CHECK_CLOSE(s.acc->loadcase_bolt_max, 43272.727, 1e-7, 0);
    CHECK(!s.pass);
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* The life bases.  Rating (the default): L10 with a1 and no a_ISO, whatever the lubricant.
 * iso281: a1 a_ISO L10; below kappa = 0.1 a_ISO is its kappa = 0.1 value and never above 1,
 * so a warmer (thinner) grease never gives a longer life: the life is non-increasing in the
 * temperature over 20 ... 90 degC (the issue: 3 degC warmer moved kappa from 0.113 to 0.096
 * and the life from 22 h to 213 h). */
/* ---- issue 23: small oscillations and the DG03 option's cap, by hand ---------------------- */

/* the ring oscillates q1 = theta0 sin(2 pi t / 20 s) under constant Fa 120 kN, Fr 15 kN, M 200 kN m
 * (1001 samples, the extremes sampled exactly): one rainflow oscillation of range 2 theta0 a cycle,
 * 4 theta0 of rolling; 120 cycles per hour, 20000 h */
static sl_ringload_history_t *swing(double theta0)
{
    size_t n = 1001;
    sl_ringload_history_t *h = sl_ringload_history_new(n, 1, NULL);
    for (size_t k = 0; h && k < n; k++) {
        h->t[k] = 20.0 * (double)k / (double)(n - 1);
        h->q[k] = theta0 * sin(2.0 * PI * h->t[k] / 20.0);
        h->qd[k] = theta0 * 2.0 * PI / 20.0 * cos(2.0 * PI * h->t[k] / 20.0);
        h->fa[k] = 1.2e5; h->fr[k] = 1.5e4; h->m[k] = 2.0e5;
        for (int r = 0; r < 5; r++) /* no directions given: Fr along the side M presses down (raceway_pass.h) */
            h->lambda[r][k] = 0.0;
        h->lambda[2][k] = -1.2e5;
        h->phase[k] = 0;
    }
    return h;
}

static const sl_check_t *find_check(const sl_sizing_t *s, const char *id)
{
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, id) == 0)
            return &s->check[k];
    return NULL;
}

/* the swing of range 2 theta0 sized on the maker's bearing with the geometry Z = 90, Dw 30 mm,
 * alpha 45 deg, Dpw 1 m (geometry 0: without it) */
static int size_swing(double theta0, int geometry, int dg03, double full_per_hour, sl_sizing_t *s)
{
    sl_ringload_history_t *h = swing(theta0);
    sl_phase_t phase = {.name = "swing", .duration = 20.0, .temperature = NAN};
    sl_cycle_t cycle = {.name = "oscillate", .n_joints = 1, .n_phases = 1, .phase = &phase};
    sl_dutycycle_t dc;
    memset(&dc, 0, sizeof dc);
    snprintf(dc.path, sizeof dc.path, "synthetic");
    dc.n_cycles = 1;
    dc.cycle = &cycle;
    dc.duty = (sl_duty_t){.present = 1, .hours_per_year = 2000, .target_hours = 20000, .reliability = 90,
                          .application_factor = 1.45, .n_uses = 1, .dg03_oscillations = dg03,
                          .full_rotations_per_hour = full_per_hour};
    dc.duty.use[0] = (sl_use_t){.cycle = 0, .share = 1.0, .cycles_per_hour = 120};
    static sl_bearing_t b;
    maker_bearing(&b, 0);
    if (geometry) {
        b.has_geometry = 1;
        b.element_diameter = 0.03;
        b.elements_per_row = 90;
        b.rows = 1;
        b.contact_angle = PI / 4.0;
    }
    const sl_ringload_history_t *hist[1] = {h};
    sl_diag_t d;
    int st = sl_sizing_evaluate(&dc, hist, &b, s, &d);
    sl_ringload_history_free(h);
    return st;
}

/* A 2 deg swing (range 2 theta0, theta0 = 1 deg) is below the critical angle
 * theta_crit = 720 deg / (Z (1 - gamma)), gamma = Dw cos(alpha) / Dpw = 0.03 cos 45 deg = 0.0212132:
 * 720 / (90 x 0.9787868) = 8.17338 deg.  Its rating life passes plainly by hand: P = 0.75 Fr + Fa +
 * 2 M / Dpw = 531.25 kN, 4 theta0 / 2 pi = 1/90 rev a cycle, 120/90 = 1.3333 rev/h, L10 = 10^6
 * (450 / 531.25)^3 / 1.3333 = 455 829 h against 20 000 h.  The verdict must still fail on the
 * 120 oscillations per hour below theta_crit (false brinelling, fretting), unless the duty includes
 * periodic full rotations; without the geometry theta_crit is unknown: not verified. */
static void test_small_oscillations(void)
{
    sl_sizing_t s;
    CHECK(size_swing(1.0 * PI / 180.0, 1, 0, 0.0, &s) == SL_OK);
    CHECK_CLOSE(s.critical_angle * 180.0 / PI, 8.17338365, 1e-8, 0);
    CHECK_CLOSE(s.l10_hours, 455829.025, 1e-5, 0);
    const sl_check_t *life = find_check(&s, SL_CHECK_RATING_LIFE), *c = find_check(&s, SL_CHECK_SMALL_OSCILLATION);
    CHECK(life && life->pass);
    CHECK(c != NULL);
    if (c) {
        CHECK_CLOSE(c->value, 120.0, 1e-12, 0); /* one oscillation of 2 deg a cycle, 120 cycles an hour */
        CHECK(c->limit == 0.0 && !c->pass && !c->not_verified && isinf(c->utilisation));
        CHECK_CONTAINS(c->basis, "8.17 deg");
        CHECK_CONTAINS(c->basis, "full-rotations-per-hour");
    }
    CHECK(!s.pass);
    CHECK_CLOSE(s.small_oscillations_per_hour, 120.0, 1e-12, 0);
    CHECK(s.full_rotations_per_hour == 0.0);
    sl_sizing_clear(&s);
    /* one full rotation a shift of 8 h, stated: covered, the verdict passes on the other checks */
    CHECK(size_swing(1.0 * PI / 180.0, 1, 0, 0.125, &s) == SL_OK);
    c = find_check(&s, SL_CHECK_SMALL_OSCILLATION);
    CHECK(c && c->pass && isinf(c->limit) && c->utilisation == 0.0);
    if (c)
        CHECK_CONTAINS(c->basis, "0.125 full rotations per hour");
    CHECK_CLOSE(s.full_rotations_per_hour, 0.125, 1e-15, 0);
    CHECK(s.pass); /* s0 = 3000 / (120 + 4.37 x 200 + 3.44 x 15) = 2.87 >= 1.45, the life above: every check made passes */
    sl_sizing_clear(&s);
    /* a 20 deg swing is above theta_crit: nothing below it, the check passes with 0 */
    CHECK(size_swing(10.0 * PI / 180.0, 1, 0, 0.0, &s) == SL_OK);
    c = find_check(&s, SL_CHECK_SMALL_OSCILLATION);
    CHECK(c && c->pass && c->value == 0.0 && c->limit == 0.0);
    sl_sizing_clear(&s);
    /* without the geometry theta_crit is unknown: not verified (never a pass), unless full rotations */
    CHECK(size_swing(1.0 * PI / 180.0, 0, 0, 0.0, &s) == SL_OK);
    c = find_check(&s, SL_CHECK_SMALL_OSCILLATION);
    CHECK(c && c->not_verified && !c->pass);
    if (c)
        CHECK_CONTAINS(c->basis, "not verified: needs the rolling elements");
    sl_sizing_clear(&s);
    CHECK(size_swing(1.0 * PI / 180.0, 0, 0, 0.5, &s) == SL_OK);
    c = find_check(&s, SL_CHECK_SMALL_OSCILLATION);
    CHECK(c && c->pass && !c->not_verified);
    sl_sizing_clear(&s);
}

/* The DG03 option from theta_e = 180 deg: a swing of range 360 deg (theta0 = pi) rolls 4 pi a cycle,
 * 2 revolutions (kinematic rule: theta/180 = 2), 240 rev/h: the rotating life is L10 = 10^6
 * (450 / 531.25)^3 / 240 = 2532.38 h.  DG03's formula would give 10^6 (450 (180/360)^0.3 90^0.033 /
 * 531.25)^3 / 120 = 4237.43 h, 2 x 0.5^0.9 x 90^0.099 = 1.673 times more (unconservative): capped
 * at the rotating life.  Below 180 deg (range 170 deg) DG03's formula stands:
 * 10^6 (450 (180/170)^0.3 90^0.033 / 531.25)^3 / 120. */
static void test_dg03_cap(void)
{
    sl_sizing_t s;
    CHECK(size_swing(PI, 1, 1, 0.0, &s) == SL_OK);
    CHECK_CLOSE(s.mean_oscillation, 2.0 * PI, 1e-9, 0);
    CHECK_CLOSE(s.revolutions_per_hour, 240.0, 1e-9, 0);
    CHECK_CLOSE(s.l10_hours, 2532.38347, 1e-8, 0);
    CHECK(s.dg03_capped);
    CHECK_CLOSE(s.full_rotations_per_hour, 120.0, 1e-12, 0); /* each oscillation of 360 deg is a full rotation */
    const sl_check_t *life = find_check(&s, SL_CHECK_RATING_LIFE);
    CHECK(life != NULL);
    if (life)
        CHECK_CONTAINS(life->basis, "capped at the rotating life");
    sl_sizing_clear(&s);
    CHECK(size_swing(85.0 * PI / 180.0, 1, 1, 0.0, &s) == SL_OK);
    double p = 531.25e3, ca_osc = 450e3 * pow(180.0 / 170.0, 0.3) * pow(90.0, 0.033);
    CHECK_CLOSE(s.l10_hours, 1e6 * pow(ca_osc / p, 3.0) / 120.0, 1e-8, 0);
    CHECK(!s.dg03_capped);
    sl_sizing_clear(&s);
}

static void test_life_bases(void)
{
    duty_case_t one;
    duty_case(&one, 0);
    one.b.has_geometry = 1;
    one.b.element_diameter = 0.03;
    one.b.elements_per_row = 90;
    one.b.rows = 1;
    one.b.contact_angle = PI / 4.0;
    one.b.cu = 40e3;
    one.dc.has_lubricant = 1;
    one.dc.lubricant = (sl_lubricant_t){.name = "g", .grease = 1, .nu40 = 220, .nu100 = 19, .density = 900,
                                        .nlgi = 2, .temperature = 45, .cleanliness = 4, .roughness_raceway = 0.3e-6,
                                        .roughness_element = 0.05e-6, .conformity = 0.53, .thrust_a_iso = 1,
                                        .a_iso_cap = 50, .refill_fraction = 0.1};
    sl_ringload_history_t *h = moment_swing(300e3, 100e3);
    const sl_ringload_history_t *hist[1] = {h};
    sl_sizing_t s;
    sl_diag_t d;
    CHECK(h && sl_sizing_evaluate(&one.dc, hist, &one.b, &s, &d) == SL_OK);
    CHECK_CLOSE(s.lnm_hours, s.a1 * s.l10_hours, 1e-15, 0); /* rating: no a_ISO */
    CHECK(s.a_iso != 1.0);                                  /* although one was computed */
    sl_sizing_clear(&s);
    one.dc.duty.life_basis = SL_LIFE_ISO281;
    double prev = INFINITY;
    int crossed = 0;
    for (double t = 20.0; t <= 90.0; t += 0.5) {
        one.dc.lubricant.temperature = t;
        CHECK(sl_sizing_evaluate(&one.dc, hist, &one.b, &s, &d) == SL_OK);
        CHECK_CLOSE(s.lnm_hours, s.a1 * s.a_iso * s.l10_hours, 1e-15, 0);
        CHECK(s.lnm_hours <= prev * (1.0 + 1e-12)); /* warmer never lasts longer */
        if (s.lube.kappa < 0.1) {
            crossed = 1;
            CHECK(s.a_iso <= 1.0 && s.a_iso == fmin(s.lube.a_iso_at_kappa, 1.0));
        }
        prev = s.lnm_hours;
        sl_sizing_clear(&s);
    }
    CHECK(crossed); /* the sweep went below kappa = 0.1 */
    sl_ringload_history_free(h);
}


/* The gear's normal limit, by hand.  The makers' rule (Rothe Erde / Liebherr slewing-ring
 * catalogues): the normal tangential force is carried for the whole life, the maximum is the
 * occasional peak.  The ring gear d0 = 1.0 m, one pinion, Ft = 2 T / d0 (bearing.h), normal
 * 100 kN, maximum 200 kN, no friction: T = Q1 = 60 kN m sin(2 pi t / 20 s), so
 * Ft = 120 kN sin(2 pi t / 20 s), sampled every 0.02 s (the peak t = 5 s is a sample).
 *   |Ft| > 100 kN where |sin| > 5/6: two load cycles above normal a cycle (the positive and
 *   the negative half), each 20 s (pi - 2 asin(5/6)) / (2 pi) = 3.728553 s long; over the life
 *   (120/h * 20000 h = 2.4e6 cycles) 4.8e6 load cycles and 2 * 3.728553 * 2.4e6 / 3600 =
 *   4971.40 h above normal (sampled: a step counts at its larger force, so each excursion
 *   gains at most one step of 0.02 s at either end: at most 4 * 0.02 s * 2.4e6 / 3600 =
 *   53.3 h more, 5024.73 h).
 *   Without the maker's permitted count none is permitted: 120 kN against 100 kN, 1.2, fails.
 *   With 5e6 permitted: 4.8e6 / 5e6 = 0.96 passes; with 4e6: 1.2 fails.
 *   The peak 120 kN against the maximum 200 kN: 0.6 passes.  The collective counts the cycles'
 *   time, 20 s * 2.4e6 / 3600 = 13 333.3 h (the rest of the hours the machine idles). */
static void test_gear_normal_limit(void)
{
    duty_case_t one;
    duty_case(&one, 0);
    one.b.has_gear = 1;
    one.b.gear_diameter = 1.0;
    one.b.gear_pinions = 1;
    one.b.gear_ft_normal = 100e3;
    one.b.gear_ft_maximum = 200e3;
    sl_ringload_history_t *h = moment_swing(400e3, 0.0);
    for (size_t k = 0; h && k < h->n; k++)
        h->joint_force[k] = 60e3 * sin(2.0 * PI * h->t[k] / 20.0);
    const sl_ringload_history_t *hist[1] = {h};
    const double permitted[3] = {-1.0, 5e6, 4e6}, util[3] = {1.2, 0.96, 1.2};
    for (int i = 0; i < 3; i++) {
        one.b.has_gear_cycles = permitted[i] >= 0.0;
        one.b.gear_cycles_above_normal = permitted[i] >= 0.0 ? permitted[i] : 0.0;
        sl_sizing_t s;
        sl_diag_t d;
        CHECK(h && sl_sizing_evaluate(&one.dc, hist, &one.b, &s, &d) == SL_OK);
        CHECK(s.has_gear_collective);
        CHECK_CLOSE(s.cycle[0].gear_excursions, 2.0, 0, 0);
        CHECK_CLOSE(s.gear_cycles_above_normal, 4.8e6, 1e-12, 0);
        CHECK(s.gear_hours_above_normal >= 4971.40 && s.gear_hours_above_normal <= 5024.73);
        CHECK_CLOSE(s.gear_hours_total, 20.0 * 2.4e6 / 3600.0, 1e-9, 0); /* the cycles' time: 13 333.3 h */
        CHECK_CLOSE(s.gear_edge_force[4], 100e3, 0, 0);
        CHECK_CLOSE(s.gear_edge_torque[4], 50e3, 1e-15, 0); /* T = Ft d0 n / 2 */
        const sl_check_t *cn = NULL, *cm = NULL;
        for (size_t k = 0; k < s.n_checks; k++) {
            if (strcmp(s.check[k].id, SL_CHECK_GEAR_NORMAL) == 0)
                cn = &s.check[k];
            if (strcmp(s.check[k].id, SL_CHECK_GEAR_FORCE) == 0)
                cm = &s.check[k];
        }
        CHECK(cn != NULL && cm != NULL);
        if (cn && cm) {
            CHECK_CLOSE(cn->utilisation, util[i], 1e-12, 0);
            CHECK(cn->pass == (util[i] <= 1.0));
            CHECK_CLOSE(cm->value, 120e3, 1e-12, 0);
            CHECK_CLOSE(cm->utilisation, 0.6, 1e-12, 0);
            CHECK_CONTAINS(cn->basis, i == 0 ? "none" : "permitted");
        }
        sl_sizing_clear(&s);
    }
    sl_ringload_history_free(h);
}

/* Both rings bolted (issue 23): the 22 t maker case's MS4P-1120 with its outer circle (40 M20 on
 * 1230 mm, the first <bolts>, ring outer by default) and a second <bolts ring="inner">: 36 M16
 * (As 157 mm^2) on 1000 mm, its own class and <vdi2230>.  Friction taken out, the slew torque
 * Q1 a constant 30 kN m, Fa 120 kN, Fr 15 kN, M 400 +- 50 kN m (moment_swing), fs 1.45.
 * By hand, the most loaded bolt of each circle 4 M / (n Db) - Fa / n at M = 450 kN m:
 *   outer: 1.8e6 / (40 * 1.23) - 1.2e5 / 40 = 36 585.366 - 3 000 = 33 585.366 N;
 *   inner: 1.8e6 / (36 * 1.00) - 1.2e5 / 36 = 50 000 - 3 333.333 = 46 666.667 N.
 * R12 per circle, the turning torque through both joints (each its own n, Db), at the working
 * loads (VDI 2230-1:2015 R12: S_G is the whole safety on F_Qmax; F_KR,min at the working FA,max;
 * no application factor on top, issue 23; main took Fr, T and FA,max times fs 1.45 as well):
 *   Fr = 15 000 N, T = 30 000 N m;
 *   outer: F_Q = (15 000 + 2 * 30 000 / 1.23) / 40 = 1 594.512 N, S_G F_Q / (q_F mu_T) =
 *          1.8 * 1 594.512 / 0.1 = 28 701.22 N;
 *   inner: F_Q = (15 000 + 60 000 / 1.00) / 36 = 2 083.333 N, 1.8 * 2 083.333 / 0.1 = 37 500 N;
 *   the limit F_KR,min = FM,zul / alphaA - (1 - Phi) FA,max - FZ at FA,max = 33 585.366 N and
 *   46 666.667 N (the working bolt loads above), not at 1.45 times them. */
static void test_two_bolt_circles(void)
{
    FILE *f = fopen("cases/excavator-22t-maker.xml", "rb");
    CHECK(f != NULL);
    if (!f)
        return;
    static char buf[1 << 20];
    size_t len = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[len] = '\0';
    const char *after = "required-clamp-load=\"20\" unit=\"mm\" force-unit=\"kN\"/>\n    </bolts>";
    const char *inner = "\n    <bolts ring=\"inner\" count=\"36\" circle-diameter=\"1000\" stress-area=\"157\" load-factor=\"0.3\" "
                        "unit=\"mm\" area-unit=\"mm²\">\n      <vdi2230 property-class=\"10.9\" thread=\"16\" pitch=\"2\" "
                        "head-diameter=\"24\" hole-diameter=\"17.5\" clamp-length=\"100\" thread-friction=\"0.12\" "
                        "head-friction=\"0.12\" tightening-factor=\"1.6\" embedding-loss=\"8\" required-clamp-load=\"20\" "
                        "unit=\"mm\" force-unit=\"kN\"/>\n    </bolts>";
    char *at = strstr(buf, after);
    CHECK(at != NULL);
    if (!at)
        return;
    at += strlen(after);
    memmove(at + strlen(inner), at, strlen(at) + 1);
    memcpy(at, inner, strlen(inner));
    sl_dutycycle_t dc;
    sl_diag_t d;
    int st = sl_dutycycle_load_buffer(buf, strlen(buf), "cases/excavator-22t-maker.xml", &dc, &d);
    CHECK(st == SL_OK);
    if (st != SL_OK) {
        fprintf(stderr, "%s\n", d.message);
        return;
    }
    sl_bearing_t b = dc.bearing[0];
    CHECK(strcmp(b.name, "MS4P-1120") == 0);
    CHECK(strcmp(b.bolt_ring, "outer") == 0 && b.bolts2.present && strcmp(b.bolts2.ring, "inner") == 0);
    CHECK(b.bolts2.count == 36 && b.bolts2.has_vdi);
    CHECK_CLOSE(b.bolts2.circle, 1.0, 1e-12, 0);
    CHECK_CLOSE(b.bolts2.vdi.stress_area, 157e-6, 1e-12, 0);
    CHECK_CLOSE(b.bolts2.vdi.d, 0.016, 1e-12, 0);
    CHECK(!dc.bearing[1].bolts2.present); /* the other candidate keeps one circle */
    b.friction = 0.0;
    /* the maker's bolt curve, a straight line (0, 900 kN m) - (2000 kN, 0): along the load ray at
     * Fa 120 kN, M 450 kN m the safety is 1 / (120/2000 + 450/900) = 1 / 0.56 = 1.785714; one
     * <bolt-curve> is the first circle's: the inner circle's is not verified (issue 23) */
    b.n_bolt_curve = 2;
    b.bolt_curve[0] = (sl_curve_point_t){0.0, 900e3};
    b.bolt_curve[1] = (sl_curve_point_t){2000e3, 0.0};
    sl_cycle_t cycle;
    sl_phase_t phase;
    sl_dutycycle_t syn;
    duty_of_one_cycle(&syn, &cycle, &phase);
    sl_ringload_history_t *h = moment_swing(400e3, 100e3);
    for (size_t k = 0; h && k < h->n; k++)
        h->joint_force[k] = 30e3; /* Q1 of joint 0 */
    const sl_ringload_history_t *hist[1] = {h};
    sl_sizing_t s;
    CHECK(h && sl_sizing_evaluate(&syn, hist, &b, &s, &d) == SL_OK);
    CHECK_CLOSE(s.bolt_force_max, 33585.366, 1e-7, 0);
    CHECK_CLOSE(s.bolt2_force_max, 46666.667, 1e-7, 0);
    CHECK_CLOSE(s.bolt_fa_max, 1.45 * 33585.366, 1e-7, 0);
    CHECK_CLOSE(s.bolt2_fa_max, 1.45 * 46666.667, 1e-7, 0);
    CHECK(s.has_bolt_result && s.has_bolt2_result);
    CHECK_CLOSE(s.bolt_fr, 15000.0, 1e-12, 0);
    CHECK_CLOSE(s.bolt_torque, 30000.0, 1e-12, 0);
    CHECK_CLOSE(s.bolt2_torque, 30000.0, 1e-12, 0);
    CHECK_CLOSE(s.bolt.fq, 1594.512, 1e-6, 0);
    CHECK_CLOSE(s.bolt2.fq, 2083.333, 1e-6, 0);
    const sl_check_t *slip = find_check(&s, "bolt_slip"), *slip2 = find_check(&s, "bolt_slip_inner");
    CHECK(slip && slip2);
    if (slip && slip2) {
        CHECK_CLOSE(slip->value, 28701.22, 1e-6, 0);
        CHECK_CLOSE(slip2->value, 37500.0, 1e-6, 0);
        CHECK(strcmp(slip2->name, "inner-ring bolt slip (Fr and turning torque, VDI 2230)") == 0);
        sl_bolt_result_t w1, w2; /* F_KR,min at the working FA,max (bolt.h's R5 formula directly) */
        CHECK(sl_bolt_check(&b.vdi, 0.0, 33585.366, &w1, &d) == SL_OK);
        CHECK(sl_bolt_check(&b.bolts2.vdi, 0.0, 46666.667, &w2, &d) == SL_OK);
        CHECK_CLOSE(slip->limit, w1.fkr, 1e-6, 0);
        CHECK_CLOSE(slip2->limit, w2.fkr, 1e-6, 0);
        CHECK(slip2->limit > s.bolt2.fkr); /* R5's F_KR at 1.45 FA,max is the smaller */
        CHECK_CONTAINS(slip->basis, "working loads");
    }
    const sl_check_t *bc = find_check(&s, "bolt_static_safety"), *bc2 = find_check(&s, "bolt_static_safety_inner");
    CHECK(bc && bc2);
    if (bc && bc2) {
        CHECK_CLOSE(bc->value, 1.785714, 1e-6, 0);
        CHECK(!bc->not_verified && bc->pass);
        CHECK_CONTAINS(bc->basis, "first <bolts>' circle, the outer ring's");
        CHECK(bc2->not_verified && !bc2->pass && isnan(bc2->value));
        CHECK(strcmp(bc2->name, "inner-ring bolt static safety") == 0);
        CHECK_CONTAINS(bc2->basis, "limiting load curve of this circle's bolts");
    }
    CHECK(find_check(&s, "bolt_static_safety_outer") == NULL);
    /* the inner circle's R5, R8 against its own joint at its own load (bolt.h directly) */
    sl_bolt_result_t r2;
    CHECK(sl_bolt_check(&b.bolts2.vdi, 0.0, 1.45 * 46666.667, &r2, &d) == SL_OK);
    const sl_check_t *ws2 = find_check(&s, "bolt_working_stress_inner"), *cl2 = find_check(&s, "bolt_clamp_load_inner");
    CHECK(ws2 && cl2);
    if (ws2 && cl2) {
        CHECK_CLOSE(ws2->value, r2.sigma_red, 1e-6, 0);
        CHECK_CLOSE(cl2->value, s.bolt2.fkr, 0, 0);
        CHECK(s.bolt2.fkr < r2.fkr + 1e-6 * r2.fkr); /* FKR at FA,max (FA,min from the history) */
    }
    /* every check of the first circle once, each of the second with its suffix, none else */
    const char *ids[] = {"bolt_working_stress", "bolt_clamp_load", "bolt_endurance", "bolt_surface_pressure",
                         "bolt_thread_engagement", "bolt_slip"};
    for (size_t i = 0; i < sizeof ids / sizeof *ids; i++) {
        char id2[40];
        snprintf(id2, sizeof id2, "%s_inner", ids[i]);
        CHECK(find_check(&s, ids[i]) != NULL);
        CHECK(find_check(&s, id2) != NULL);
    }
    CHECK(find_check(&s, "bolt_slip_outer") == NULL);
    /* the second circle's endurance: its own spectrum, dsigma = Phi 4 dM / (n Db As) =
     * 0.3 * 4e5 / (36 * 157e-6) = 21.23 MPa range, 10.62 MPa amplitude, below sigma_ASV of an
     * M16 rolled before heat treatment 0.85 (150/16 + 45) = 46.22 MPa: no damage */
    const sl_check_t *en2 = find_check(&s, "bolt_endurance_inner");
    CHECK(en2 && en2->value == 0.0);
    sl_sizing_clear(&s);
    /* a second circle on the same ring is refused */
    char *ring = strstr(buf, "ring=\"inner\"");
    CHECK(ring != NULL);
    if (ring) {
        memcpy(ring, "ring=\"outer\"", 12);
        sl_dutycycle_t bad;
        CHECK(sl_dutycycle_load_buffer(buf, strlen(buf), "cases/excavator-22t-maker.xml", &bad, &d) != SL_OK);
        CHECK_CONTAINS(d.message, "both <bolts> on the outer ring");
    }
    sl_ringload_history_free(h);
    sl_dutycycle_clear(&dc);
}

/* A raceway softer than 58 HRC (issue 23): the static factor f_s = (HRC/58)^2 on C0a and the
 * pressure limit (x f_s^(1/3)) rests on no readable source (NREL DG03's and MESYS's formulas are
 * images), so a static check resting on it is not verified; the capacity only falls with the
 * hardness, so a check that fails at the 58 HRC basis fails at any softer raceway.  By hand at
 * 45 HRC: f_s = (45/58)^2 = 0.6019620; the pressure check's safety (p_lim/p_max)^3 fs is
 * proportional to p_lim^3, i.e. to f_s.  The maker's bearing (Ca 450 kN, C0a 3000 kN) with a
 * <raceway> (80 balls of 30 mm, Dpw 1 m, 45 deg, conformity 0.53), the moment swing at fs 1.45:
 *  - at M 400 +- 50 kN m the check passes at 58 HRC: at 45 HRC it is not verified (main gave a
 *    verdict, here a fail, p_max 3807 MPa against p_lim 3546, on the unverified factor);
 *  - at M 3000 +- 50 kN m it fails at 58 HRC: at 45 HRC it fails with the 58 HRC figure,
 *    i.e. the 45 HRC raw safety / 0.6019620. */
static void size_soft(double hrc, double m0, sl_sizing_t *s)
{
    sl_bearing_t b;
    maker_bearing(&b, 0);
    b.has_raceway = 1;
    sl_raceway_geometry_t *g = &b.raceway;
    g->ball_diameter = 0.030;
    g->balls = 80;
    g->pitch_diameter = 1.0;
    g->contact_angle = PI / 4.0;
    g->conformity_inner = g->conformity_outer = 0.53;
    g->hardness = hrc;
    g->hardness_scale = SL_RACEWAY_HRC;
    sl_cycle_t cycle;
    sl_phase_t phase;
    sl_dutycycle_t dc;
    duty_of_one_cycle(&dc, &cycle, &phase);
    sl_ringload_history_t *h = moment_swing(m0, 100e3);
    const sl_ringload_history_t *hist[1] = {h};
    sl_diag_t d;
    CHECK(h && sl_sizing_evaluate(&dc, hist, &b, s, &d) == SL_OK);
    sl_ringload_history_free(h);
}

static void test_soft_raceway_static(void)
{
    double fs45 = 0.6019620;
    CHECK_CLOSE(pow(45.0 / 58.0, 2.0), fs45, 1e-6, 0);
    sl_sizing_t hard, soft;
    size_soft(58.0, 400e3, &hard);
    size_soft(45.0, 400e3, &soft);
    const sl_check_t *ph = find_check(&hard, "raceway_pressure"), *ps = find_check(&soft, "raceway_pressure");
    CHECK(ph && ps);
    if (ph && ps) {
        CHECK(ph->pass && !ph->not_verified && ph->value > 1.45);
        CHECK(ps->not_verified && !ps->pass && isnan(ps->value) && isnan(ps->limit));
        CHECK_CONTAINS(ps->basis, "not verified: needs the maker's static rating");
        CHECK_CONTAINS(ps->basis, "45 HRC");
        CHECK_CONTAINS(ps->basis, "(HRC/58)^2 = 0.602");
        CHECK(soft.n_not_verified == hard.n_not_verified + 1);
    }
    sl_sizing_clear(&hard);
    sl_sizing_clear(&soft);
    size_soft(58.0, 3000e3, &hard);
    size_soft(45.0, 3000e3, &soft);
    ph = find_check(&hard, "raceway_pressure");
    ps = find_check(&soft, "raceway_pressure");
    CHECK(ph && ps);
    if (ph && ps) {
        CHECK(!ph->pass && ph->value < 1.45);
        CHECK(!ps->pass && !ps->not_verified && !soft.pass);
        CHECK_CLOSE(ps->value, ph->value, 1e-9, 0); /* raw 45 HRC safety / f_s: the 58 HRC figure */
        CHECK_CONTAINS(ps->basis, "at the 58 HRC basis");
        CHECK(soft.raceway && soft.raceway->pressure.valid);
        if (soft.raceway && soft.raceway->pressure.valid) /* the raw figure the pass found at 45 HRC */
            CHECK_CLOSE(soft.raceway->pressure.factor * soft.raceway->pressure.result.safety_load / fs45, ph->value,
                        1e-6, 0);
    }
    sl_sizing_clear(&hard);
    sl_sizing_clear(&soft);
}

/* A candidate sized with prefill notes of the text note given by hand (after sl_sizing_begin, so they
 * come first) and prefill_checks checks. */
static int notes_run_text(size_t prefill, const char *note, size_t prefill_checks, sl_sizing_t *s, sl_diag_t *d)
{
    duty_case_t one;
    duty_case(&one, 1);
    sl_ringload_history_t *h = moment_swing(400e3, 100e3);
    int st = sl_sizing_begin(&one.dc, &one.b, s, d);
    for (size_t k = 0; st == SL_OK && k < prefill; k++)
        sl_sizing_note(s, note);
    for (size_t k = 0; st == SL_OK && k < prefill_checks; k++)
        sl_sizing_push_check(s, SL_CHECK_SERIES_RULE, "a check given by hand", 0.5, 1.0, "-", 0.5, "by hand");
    double buf[8];
    sl_sizing_stream_t a;
    if (st == SL_OK)
        st = sl_sizing_stream_begin(&a, &one.dc, 0, s, h->n, d);
    for (size_t k = 0; st == SL_OK && k < h->n; k++) {
        sl_ringload_sample_t x;
        sl_sizing_history_sample(h, k, buf, buf + 2, buf + 4, buf + 6, &x);
        sl_sizing_stream_sample(&a, &x);
    }
    if (st == SL_OK)
        st = sl_sizing_stream_end(&a, d);
    if (st == SL_OK)
        st = sl_sizing_finish(&one.dc, s, d);
    sl_ringload_history_free(h);
    return st;
}

static int notes_run_with(size_t prefill, size_t prefill_checks, sl_sizing_t *s, sl_diag_t *d)
{
    return notes_run_text(prefill, "a note given by hand", prefill_checks, s, d);
}

/* The checks' cap of a candidate, sized to its case (sizing.h): SL_SIZING_FIXED_CHECKS = 48 for the
 * duty's kinds and three per load case: 48 for a case without load cases, 48 + 3 x 64 = 240 at the
 * XSD's maxOccurs of 64 load cases (SL_SIZING_MAX_CHECKS).  One more check than the cap fails the
 * sizing with SL_EINTERNAL naming it, never a silent drop; the cap itself fits. */
static void test_checks_limit(void)
{
    sl_dutycycle_t big;
    memset(&big, 0, sizeof big);
    big.n_loadcases = 64;
    CHECK(sl_sizing_check_cap(&big) == 240 && SL_SIZING_MAX_CHECKS == 240);
    sl_sizing_t s;
    sl_diag_t d;
    CHECK(notes_run_with(0, 0, &s, &d) == SL_OK);
    size_t n0 = s.n_checks;
    CHECK(s.acc->check_cap == 48 && n0 >= 1 && n0 < 48 && !s.acc->checks_full);
    sl_sizing_clear(&s);
    CHECK(notes_run_with(0, 48 - n0 + 1, &s, &d) == SL_EINTERNAL);
    CHECK_CONTAINS(d.message, "more than 48 checks");
    CHECK(s.acc->checks_full && !s.pass && s.n_checks == 48);
    sl_sizing_clear(&s);
    CHECK(notes_run_with(0, 48 - n0, &s, &d) == SL_OK);
    CHECK(!s.acc->checks_full && s.n_checks == 48 && strcmp(s.check[0].name, "a check given by hand") == 0);
    sl_sizing_clear(&s);
    CHECK(s.check == NULL && s.acc == NULL); /* cleared: the array and the accumulator are freed */
}

/* The notes are a list that grows, each kept whole (sizing.h sl_sizing_t.note): no count and no length
 * limit, no silent cut (the 16 x 256 array it replaces failed the 17th note and cut the 256th
 * character).  Reference: the texts the test gives, compared whole, in the order given.  Bad input
 * first: a NULL note fails the sizing (SL_ENOMEM naming it, pass 0) as a note out of memory would;
 * then 100 notes by hand before the candidate's own n0 (the maker's bearing without <lubricant>:
 * at least the a_ISO = 1 note), and a note of 1000 characters, by text and by format. */
static void test_notes_list(void)
{
    sl_sizing_t s;
    sl_diag_t d;
    CHECK(notes_run_text(1, NULL, 0, &s, &d) == SL_ENOMEM);
    CHECK_CONTAINS(d.message, "a note could not be kept");
    CHECK(s.acc->notes_failed && !s.pass);
    sl_sizing_clear(&s);
    CHECK(notes_run_with(0, 0, &s, &d) == SL_OK);
    size_t n0 = s.n_notes;
    CHECK(n0 >= 1 && !s.acc->notes_failed && strstr(s.note[0], "a_ISO = 1") != NULL);
    sl_sizing_clear(&s);
    CHECK(s.note == NULL && s.n_notes == 0);
    CHECK(notes_run_with(100, 0, &s, &d) == SL_OK);
    CHECK(!s.acc->notes_failed && s.n_notes == n0 + 100);
    size_t hand = 0;
    for (size_t k = 0; k < 100; k++)
        hand += strcmp(s.note[k], "a note given by hand") == 0;
    CHECK(hand == 100 && strstr(s.note[100], "a_ISO = 1") != NULL);
    char long_note[1001];
    memset(long_note, 'x', 1000);
    long_note[1000] = '\0';
    long_note[999] = 'y'; /* the last character: a cut would lose it */
    sl_sizing_note(&s, long_note);
    sl_sizing_notef(&s, "%s|%d", long_note, 7);
    CHECK(s.n_notes == n0 + 102 && strlen(s.note[n0 + 100]) == 1000 && strcmp(s.note[n0 + 100], long_note) == 0);
    CHECK(strlen(s.note[n0 + 101]) == 1002 && s.note[n0 + 101][999] == 'y' && strcmp(s.note[n0 + 101] + 1000, "|7") == 0);
    sl_sizing_clear(&s);
}

/* sl_cube_as_pow (cube.h, the rolling-weighted equivalent load's P^3) against its reference, glibc's
 * pow(x, 3.0), bit for bit: 10^6 values from 2^-21 to 2^60 by a fixed xorshift64 (Marsaglia 2003), half
 * of them float32's as a measured history's loads are, a seventh negative, and the edges */
static void test_cube_as_pow(void)
{
    uint64_t state = 88172645463325252ULL;
    long differ = 0;
    for (long i = 0; i < 1000000; i++) {
        uint64_t u[4];
        for (int j = 0; j < 4; j++) {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            u[j] = state;
        }
        double x = ldexp(0.5 + (double)(u[0] >> 11) * 0x1p-53, (int)(u[1] % 80) - 20);
        if (u[2] & 1)
            x = (double)(float)x;
        if (u[3] % 7 == 0)
            x = -x;
        double a = sl_cube_as_pow(x), b = pow(x, 3.0);
        differ += memcmp(&a, &b, sizeof a) != 0;
    }
    CHECK(differ == 0);
    /* where x^3 is about a power of two (a binade's edge, the double below r only half an ulp away):
     * the 2 x 2000 doubles about the cube roots of 2^-90 ... 2^90 */
    differ = 0;
    for (int e = -90; e <= 90; e++) {
        double x = cbrt(ldexp(1.0, e)), lo = x, hi = x;
        for (int k = 0; k < 2000; k++) {
            double a = sl_cube_as_pow(lo), b = pow(lo, 3.0), c = sl_cube_as_pow(hi), d = pow(hi, 3.0);
            differ += (memcmp(&a, &b, sizeof a) != 0) + (memcmp(&c, &d, sizeof c) != 0);
            lo = nextafter(lo, 0.0);
            hi = nextafter(hi, INFINITY);
        }
    }
    CHECK(differ == 0);
    const double edge[] = {0.0, -0.0, 1.0, 0x1p-300, 0x1p300, 1e-320, 1e200, INFINITY, -INFINITY, NAN, 3.0, 1e5};
    for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
        double a = sl_cube_as_pow(edge[i]), b = pow(edge[i], 3.0);
        CHECK(memcmp(&a, &b, sizeof a) == 0);
    }
}

int main(void)
{
    test_cube_as_pow();
    test_checks_limit();
    test_notes_list();
    test_small_oscillations();
    test_dg03_cap();
    test_gear_normal_limit();
    test_spectrum_in_the_duty();
    test_load_cases();
    test_load_case_own_fstat();
    test_life_bases();
    test_trace_by_hand();
    stream_against_history(0);
    stream_against_history(30000);
    test_pass_tap();
    test_run_against_history();
    test_bolt_fatigue_en1993();
    test_detail_damage_en1993();
    test_defaults_of_a_case();
    test_two_bolt_circles();
    test_soft_raceway_static();
    size_t n = 1001;
    sl_ringload_history_t *h = sl_ringload_history_new(n, 1, NULL);
    double theta0 = 0.6, fa = 1.2e5, fr = 1.5e4, m = 2.0e5;
    for (size_t k = 0; k < n; k++) {
        h->t[k] = 20.0 * (double)k / (double)(n - 1);
        h->q[k] = theta0 * sin(2.0 * PI * h->t[k] / 20.0);
        h->qd[k] = theta0 * 2.0 * PI / 20.0 * cos(2.0 * PI * h->t[k] / 20.0);
        h->fa[k] = fa; h->fr[k] = fr; h->m[k] = m;
        for (int r = 0; r < 5; r++) /* no directions given */
            h->lambda[r][k] = 0.0;
        h->lambda[2][k] = -fa;
        h->phase[k] = 0;
    }
    sl_phase_t phase = {.name = "swing", .duration = 20.0};
    sl_dutycycle_t dc;
    memset(&dc, 0, sizeof dc);
    snprintf(dc.path, sizeof dc.path, "synthetic");
    sl_cycle_t cycle = {.name = "oscillate", .n_joints = 1, .n_phases = 1, .phase = &phase};
    dc.n_cycles = 1;
    dc.cycle = &cycle;
    dc.duty = (sl_duty_t){.present = 1, .hours_per_year = 2000, .target_hours = 20000, .reliability = 90,
                          .application_factor = 1.45, .n_uses = 1};
    dc.duty.use[0] = (sl_use_t){.cycle = 0, .share = 1.0, .cycles_per_hour = 120};
    sl_bearing_t b;
    maker_bearing(&b, 1);
    const sl_ringload_history_t *hist[1] = {h};
    sl_sizing_t s;
    sl_diag_t d;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &s, &d) == SL_OK);
    double p = 0.75 * fr + fa + 2.0 * m / 1.0, p0 = fa + 4.37 * m + 3.44 * fr;
    CHECK_CLOSE(s.cycle[0].equivalent_load, p, 1e-12, 0);
    CHECK_CLOSE(s.cycle[0].rolling_angle, 4.0 * theta0, 1e-5, 0); /* sampled: exact at the extremes */
    double rev_h = 120.0 * s.cycle[0].revolutions;
    CHECK_CLOSE(s.revolutions_per_hour, rev_h, 1e-12, 0);
    CHECK_CLOSE(s.l10_hours, 1e6 * pow(450e3 / p, 3.0) / rev_h, 1e-12, 0);
    CHECK_CLOSE(s.lnm_hours, s.l10_hours, 1e-12, 0); /* a1 = 1 at 90 %, a_ISO = 1 (said in a note) */
    CHECK_CLOSE(s.static_safety, 3.0e6 / p0, 1e-12, 0);
    CHECK_CLOSE(s.cycle[0].oscillations, 1.0, 0, 1e-12);
    CHECK_CLOSE(s.cycle[0].max_oscillation, 2.0 * theta0, 1e-5, 0);
    CHECK_CLOSE(s.bolt_force_max, 4.0 * m / (40 * 1.1) - fa / 40.0, 1e-12, 0);
    CHECK_CLOSE(s.bolt_damage_life, 0.0, 0, 0);
    /* checks: static, life, bolt force, bolt fatigue; the life fails at 20000 h here? by hand;
     * not verified (issue 23: a bearing with less data never passes a check it could not make):
     * the small oscillations (no geometry, so no critical angle), the raceway's edge reach and
     * case depth (no <raceway>, no maker's curve) and VDI 2230's working stress, clamp load and
     * slip (no property class of the bolts) */
    CHECK(s.n_not_verified == 6);
    const char *nv[6] = {"small_oscillation", "raceway_truncation", "raceway_case_depth", "bolt_working_stress",
                         "bolt_clamp_load", "bolt_slip"};
    for (int i = 0; i < 6; i++) {
        const sl_check_t *c = NULL;
        for (size_t k = 0; k < s.n_checks; k++)
            if (strcmp(s.check[k].id, nv[i]) == 0)
                c = &s.check[k];
        CHECK(c && c->not_verified && !c->pass);
        if (c && i == 1)
            CHECK_CONTAINS(c->basis, "edge-angle-inner");
    }
    CHECK(strcmp(s.check[0].name, "static safety") == 0 && s.check[0].pass == (3.0e6 / p0 >= 1.45));
    CHECK_CLOSE(s.check[1].utilisation, 20000.0 / s.lnm_hours, 1e-12, 0);
    CHECK(s.pass == (s.lnm_hours >= 20000.0 && 3.0e6 / p0 >= 1.45));
    CHECK(s.n_notes >= 1);
    /* higher reliability lowers Lnm by a1 */
    dc.duty.reliability = 99.0;
    sl_sizing_t s99;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &s99, &d) == SL_OK);
    CHECK_CLOSE(s99.lnm_hours, sl_bearing_a1(99.0) * s.l10_hours, 1e-12, 0);
    CHECK_CLOSE(sl_bearing_a1(99.0), 0.25, 0, 0.005);
    /* the maker's bolt curve through (0, 1000 kN m) and (2000 kN, 0): along the ray
     * M = (m/fa) Fa it is met at Fa = 1e6 / (m/fa + 0.5) */
    b.n_bolt_curve = 2;
    b.bolt_curve[0] = (sl_curve_point_t){0.0, 1e6};
    b.bolt_curve[1] = (sl_curve_point_t){2e6, 0.0};
    sl_sizing_t sb;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &sb, &d) == SL_OK);
    const sl_check_t *bc = NULL;
    for (size_t k = 0; k < sb.n_checks; k++)
        if (strcmp(sb.check[k].id, "bolt_static_safety") == 0)
            bc = &sb.check[k];
    CHECK(bc && strcmp(bc->name, "bolt static safety") == 0);
    if (bc)
        CHECK_CLOSE(bc->value, 1e6 / (m / fa + 0.5) / fa, 1e-12, 0);
    sl_sizing_clear(&sb);
    b.n_bolt_curve = 0;
    /* the DG03 capacity correction instead of the kinematic rule: one oscillation of range
     * 2 theta0 per cycle, Ca,osc = Ca (180/theta_e)^0.3 Z^0.033; Z is required (maker data
     * alone are refused: Z = 1 would take a third off the life), here Z = 90 of its geometry
     * with the maker's Ca and C0a still the ratings */
    dc.duty.reliability = 90.0;
    dc.duty.dg03_oscillations = 1;
    sl_sizing_t sd;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &sd, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "needs the number of rolling elements Z");
    b.has_geometry = 1;
    b.element_diameter = 0.03;
    b.elements_per_row = 90;
    b.rows = 1;
    b.contact_angle = PI / 4.0;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &sd, &d) == SL_OK);
    double theta_deg = 2.0 * theta0 * 180.0 / PI;
    CHECK_CLOSE(sd.oscillations_per_hour, 120.0, 1e-12, 0);
    CHECK_CLOSE(sd.mean_oscillation, 2.0 * theta0, 1e-5, 0);
    CHECK_CLOSE(sd.l10_hours, 1e6 * pow(450e3 * pow(180.0 / theta_deg, 0.3) * pow(90.0, 0.033) / p, 3.0) / 120.0,
                1e-4, 0);
    sl_sizing_clear(&sd);
    b.has_geometry = 0;
    dc.duty.dg03_oscillations = 0;
    /* lubrication over the duty: nu weighted by rolling over the phases' temperatures, so a
     * phase at 80 degC gives nu(80) and a lower kappa than the lubricant's 40 degC */
    sl_lubricant_t lub;
    memset(&lub, 0, sizeof lub);
    snprintf(lub.name, sizeof lub.name, "g");
    lub.grease = 1; lub.nu40 = 220; lub.nu100 = 19; lub.density = 900; lub.temperature = 40;
    lub.cleanliness = 4; lub.roughness_raceway = 0.3e-6; lub.roughness_element = 0.05e-6;
    lub.conformity = 0.53; lub.thrust_a_iso = 1; lub.a_iso_cap = 50; lub.refill_fraction = 0.1;
    dc.lubricant = lub;
    dc.has_lubricant = 1;
    phase.temperature = NAN;
    sl_sizing_t l40, l80;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &l40, &d) == SL_OK);
    phase.temperature = 80.0;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &l80, &d) == SL_OK);
    CHECK_CLOSE(l40.lube.nu, 220.0, 1e-9, 0);
    CHECK_CLOSE(l80.lube.nu, sl_lube_viscosity(&lub, 80.0), 1e-9, 0);
    CHECK(l80.lube.kappa < l40.lube.kappa && l80.lube.nu1 == l40.lube.nu1);
    /* the effective speed: 4 theta0 of rolling over the 20 s the ring turns */
    CHECK_CLOSE(l40.lube.n_effective, 4.0 * theta0 / (2.0 * PI) / 20.0 * 60.0, 1e-4, 0);
    sl_sizing_clear(&l40);
    sl_sizing_clear(&l80);
    dc.has_lubricant = 0;
    /* the choice: the smallest passing bearing */
    sl_sizing_t r[3] = {s, s99, s};
    sl_bearing_t big = b, small = b;
    big.pitch_diameter = 1.2;
    small.pitch_diameter = 0.8;
    r[0].bearing = &big; r[0].pass = 1;
    r[1].bearing = &small; r[1].pass = 0;
    r[2].bearing = &b; r[2].pass = 1;
    CHECK(sl_sizing_choose(r, 3) == 2);
    r[0].pass = r[2].pass = 0;
    CHECK(sl_sizing_choose(r, 3) == -1);
    sl_sizing_clear(&s);
    sl_sizing_clear(&s99);
    /* no duty: refused */
    dc.duty.present = 0;
    CHECK(sl_sizing_evaluate(&dc, hist, &b, &s, &d) == SL_EINVAL);
    sl_ringload_history_free(h);
    return check_report("test_sizing");
}
