/* SPDX-License-Identifier: Apache-2.0 */
/* test_raceway_pass.c — the raceway load distribution in the sizing (raceway_pass.h).
 * The expected values come from a second formulation, never from the pass itself: a cold-start
 * sl_raceway_solve at every sample (the brute force the streamed, warm-started pass must
 * equal), a direct solve at a load the test chooses, and hand arithmetic (the kinematic rule
 * for the revolutions, Lundberg-Palmgren's 10/9 summation) written out where used. */
#include "analysis.h"
#include "check.h"
#include "dutycycle.h"
#include "raceway.h"
#include "raceway_pass.h"
#include "random_ring.h"
#include "sizing.h"
#include "synthetic_duty.h"

#include <stdlib.h>

#define PI 3.14159265358979323846

/* an excavator-size four-point bearing (as test_raceway.c): Dpw 1 m, 80 balls of 30 mm,
 * conformity 0.53 both rings, 45 deg, no clearance */
static void raceway_bearing(sl_bearing_t *b, int with_raceway)
{
    memset(b, 0, sizeof *b);
    snprintf(b->name, sizeof b->name, "ring");
    b->type = SL_BEARING_FOUR_POINT_BALL;
    b->pitch_diameter = 1.0;
    b->ca = 450e3;
    b->c0a = 3.0e6;
    b->has_raceway = with_raceway;
    sl_raceway_geometry_t *g = &b->raceway;
    g->ball_diameter = 0.030;
    g->balls = 80;
    g->pitch_diameter = 1.0;
    g->contact_angle = PI / 4.0;
    g->conformity_inner = 0.53;
    g->conformity_outer = 0.53;
}

/* the one-cycle duty at application factor fs and the bearing (raceway_bearing) */
static void raceway_case(synthetic_case_t *u, double fs, int with_raceway)
{
    duty_of_one_cycle(&u->dc, &u->cy, &u->ph, fs);
    raceway_bearing(&u->b, with_raceway);
}

/* the synthetic history about this test's levels (Fa crosses zero: lift-off to pair 2) */
static sl_ringload_history_t *history(size_t n, int vary, double fa, double fr, double m)
{
    return synthetic_history(n, vary, fa, fr, m, 1.0e5, 3.0e4, 4.0e5);
}

/* The streamed governing p_max is the maximum of a brute-force loop (a cold-start solve at every
 * sample), at the same sample, and a direct solve at the governing sample's loads gives it; the
 * p_max trace is (n <= SL_TRACE_BUCKETS) the brute-force p_max sample by sample. */
static void test_stream_equals_brute_force(void)
{
    synthetic_case_t u;
    raceway_case(&u, 1.0, 1);
    size_t n = 301;
    sl_ringload_history_t *h = history(n, 1, 0, 0, 0);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &u.b.raceway, NULL) == SL_OK);
    CHECK(sl_raceway_model_rate(&m, s.ratings.ca, NULL) == SL_OK); /* the pass's Qc: from Ca (ISO/TS 16281) */
    double best = -1.0, *p_all = calloc(n, sizeof *p_all), damage[8] = {0}, prev_rate[8] = {0};
    size_t k_best = 0;
    int lift_off = 0;
    for (size_t k = 0; k < n; k++) {
        sl_raceway_load_t l = {h->fa[k], h->fr[k], h->m[k], 0, 0};
        sl_raceway_result_t r;
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        p_all[k] = r.p_max;
        /* Miner along the rolling, the trapezoid of 1/L (L in revolutions) over |dq1| / 2 pi */
        sl_raceway_life_t life;
        CHECK(sl_raceway_life(&m, &r.disp, &life, NULL) == SL_OK);
        for (int i = 0; i < 8; i++) {
            double rate = isfinite(life.life[i]) ? 1.0 / (life.life[i] * 1e6) : 0.0;
            if (k > 0)
                damage[i] += 0.5 * (prev_rate[i] + rate) * fabs(h->q[k] - h->q[k - 1]) / (2.0 * PI);
            prev_rate[i] = rate;
        }
        lift_off |= h->fa[k] < 0.0;
        if (r.p_max > best) {
            best = r.p_max;
            k_best = k;
        }
    }
    CHECK(lift_off); /* the history does lift off somewhere */
    CHECK(s.raceway != NULL);
    const sl_raceway_cycle_t *rc = &s.raceway->cycle[0];
    CHECK(rc->valid && rc->samples == n);
    CHECK(rc->governing.sample == k_best);
    for (int i = 0; i < 8; i++)
        CHECK_CLOSE(rc->damage[i], damage[i], 1e-8, 1e-30);
    CHECK_CLOSE(rc->governing.result.p_max, best, 1e-9, 0);
    sl_raceway_load_t l = {h->fa[k_best], h->fr[k_best], h->m[k_best], 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    CHECK_CLOSE(rc->governing.result.p_max, r.p_max, 1e-9, 0);
    CHECK_CLOSE(rc->governing.result.q_max, r.q_max, 1e-9, 0);
    CHECK(rc->governing.result.q_max_ball == r.q_max_ball && rc->governing.result.q_max_pair == r.q_max_pair);
    CHECK_CLOSE(rc->governing.fa, h->fa[k_best], 0, 0);
    /* the element loads kept for the report are those of the governing sample */
    double *q1 = calloc(80, sizeof *q1);
    sl_raceway_elements(&m, &r.disp, q1, NULL, NULL, NULL);
    CHECK(s.raceway->pressure.valid);
    for (int j = 0; j < 80; j++)
        CHECK_CLOSE(s.raceway->q1[j], q1[j], 1e-8, 1e-6 * r.q_max);
    /* the trace is the signal itself here */
    double *tx = malloc(SL_TRACE_POINTS(&rc->p_max) * sizeof *tx), *ty = malloc(SL_TRACE_POINTS(&rc->p_max) * sizeof *ty);
    size_t np = sl_trace_points(&rc->p_max, 0, tx, ty);
    CHECK(np == n);
    for (size_t k = 0; k < np && k < n; k++)
        CHECK_CLOSE(ty[k], p_all[k], 1e-9, 1.0);
    /* the pressure check names the governing sample and its load */
    const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_PRESSURE);
    CHECK(c && c->at_sample && c->sample == k_best && c->has_loads);
    if (c)
        CHECK_CLOSE(c->value, pow(4200e6 / best, 3.0), 1e-8, 0); /* (p_lim/p_max)^3, ISO 76's 4200 MPa */
    free(tx);
    free(ty);
    free(q1);
    free(p_all);
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* R repetitions of a period of P samples (q1 = 0.6 sin(2 pi t / 20) over the whole history), the loads
 * of each period the same bits (u = (k mod P) / P: Fa = 1e5 + 2.5e5 sin(2 pi u), Fr = 3e4 |cos(4 pi u)|,
 * M = 4e5 + 3e5 sin(6 pi u + 0.4)), or with shift each period's loads times (1 + shift x its index) */
static sl_ringload_history_t *repeated_history(size_t p, size_t reps, double shift)
{
    size_t n = p * reps;
    sl_ringload_history_t *h = sl_ringload_history_new(n, 1, NULL);
    for (size_t k = 0; h && k < n; k++) {
        double t = 20.0 * (double)k / (double)(n - 1), u = (double)(k % p) / (double)p;
        double f = 1.0 + shift * (double)(k / p);
        synthetic_sample(h, k, t, (1.0e5 + 2.5e5 * sin(2.0 * PI * u)) * f, 3.0e4 * fabs(cos(4.0 * PI * u)) * f,
                         (4.0e5 + 3.0e5 * sin(6.0 * PI * u + 0.4)) * f);
    }
    return h;
}

/* A bucketed cycle that repeats its loads bit for bit (raceway_pass.h, SL_RACEWAY_PASS_KNOWN).  The
 * reference is the brute force over one period, independent of the pass's buckets, bounds and table:
 * a solve from the solver's own start at each of its samples (sl_raceway_solve, factor 1), the
 * largest p_max and the first sample that has it.  The pass solves every sample from that start, so
 * its governing p_max is that maximum bit for bit, at that sample of the first period (of equal
 * loads the first); the periods after it need no solve of a load seen before, so it solves less
 * than half of what the same history whose periods differ by 1e-12 solves (no load seen before),
 * whose maximum is the brute force's times 1 + 1e-12 x 79 within the solver's 1e-9. */
static void test_repeated_loads(void)
{
    synthetic_case_t u;
    raceway_case(&u, 1.0, 1);
    size_t p = 249, reps = 81; /* 20169 samples: 5 a time bucket (bucketed), a period not a whole number of them */
    CHECK(!sl_raceway_pass_splits(p * reps));
    sl_ringload_history_t *h = repeated_history(p, reps, 0.0), *hs = repeated_history(p, reps, 1e-12);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &u.b.raceway, NULL) == SL_OK);
    double best = -1.0;
    size_t k_best = 0;
    for (size_t k = 0; k < p; k++) {
        sl_raceway_load_t l = {h->fa[k], h->fr[k], h->m[k], 0, 0};
        sl_raceway_result_t r;
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        if (r.p_max > best) {
            best = r.p_max;
            k_best = k;
        }
    }
    sl_sizing_t s, ss;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    CHECK(hs && evaluate(&u.dc, hs, &u.b, &ss) == SL_OK);
    const sl_raceway_cycle_t *rc = &s.raceway->cycle[0], *rs = &ss.raceway->cycle[0];
    fprintf(stderr, "repeated loads: %zu samples, %zu solved (periods apart by 1e-12: %zu); governing sample %zu "
            "(brute force %zu), p_max %.17g (brute force %.17g, apart %.17g)\n", rc->samples, rc->solved, rs->solved,
            rc->governing.sample, k_best, rc->governing.result.p_max, best, rs->governing.result.p_max);
    CHECK(rc->valid && rc->samples == p * reps && rc->bucket_samples > 0);
    CHECK(rc->governing.sample == k_best);
    CHECK(rc->governing.result.p_max == best); /* bit for bit: the same solve of the same load */
    CHECK(rc->truncation.valid == 0 || rc->truncation.sample < p); /* every maximum in the first period */
    CHECK_CLOSE(rs->governing.result.p_max, best * (1.0 + 1e-12 * (double)(reps - 1)), 1e-9, 0);
    CHECK(rc->solved <= 2 * p); /* each load at most twice: screened, and with its edge scan as a representative */
    CHECK(2 * rc->solved < rs->solved);
    sl_sizing_clear(&s);
    sl_sizing_clear(&ss);
    sl_ringload_history_free(h);
    sl_ringload_history_free(hs);
}

/* The computed limiting diagram: at each Fa its M gives p_max = p_lim when solved again (cold),
 * and the check's line gives (p_lim/p_max)^3 = fs. */
static void test_limit_diagram(void)
{
    synthetic_case_t u;
    raceway_case(&u, 1.5, 1);
    u.b.raceway.edge_angle_inner = u.b.raceway.edge_angle_outer = 70.0 * PI / 180.0;
    sl_ringload_history_t *h = history(41, 0, 2e5, 0, 3e5);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &u.b.raceway, NULL) == SL_OK);
    const sl_raceway_pass_t *p = s.raceway;
    CHECK(p && p->n_limit == SL_RACEWAY_PASS_LIMIT_POINTS && p->has_truncation_limit);
    for (size_t i = 1; p && i + 1 < p->n_limit; i += 3) {
        sl_raceway_load_t l = {p->limit_fa[i], 0, p->limit_m_pressure[i], 0, 0};
        sl_raceway_result_t r;
        CHECK(p->limit_m_pressure[i] > 0.0);
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        CHECK_CLOSE(r.p_max, 4200e6, 1e-6, 0);
        /* the check's lines are at fs x load: fs = 1.5 times a point of them is on the limit */
        l = (sl_raceway_load_t){1.5 * p->limit_fa_required[i], 0, 1.5 * p->limit_m_required[i], 0, 0};
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        CHECK_CLOSE(r.p_max, 4200e6, 1e-6, 0);
        l = (sl_raceway_load_t){1.5 * p->limit_fa_truncation_required[i], 0,
                                1.5 * 0.999 * p->limit_m_truncation_required[i], 0, 0};
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        CHECK(!r.truncated);
        l.m = 1.5 * 1.001 * p->limit_m_truncation_required[i];
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        CHECK(r.truncated);
        /* the truncation line: just inside no ellipse crosses an edge, just outside one does */
        l = (sl_raceway_load_t){p->limit_fa_truncation[i], 0, 0.999 * p->limit_m_truncation[i], 0, 0};
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        CHECK(!r.truncated);
        l.m = 1.001 * p->limit_m_truncation[i];
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        CHECK(r.truncated);
    }
    /* Fa's end point: pure axial load at the limit (the end of the line, M = 0) */
    if (p) {
        sl_raceway_load_t l = {p->limit_fa[p->n_limit - 1], 0, 0, 0, 0};
        sl_raceway_result_t r;
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        CHECK_CLOSE(r.p_max, 4200e6, 1e-6, 0);
    }
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* the load multiplier at which p_max reaches 4200 MPa: bisection with direct solves (the test's
 * own search, not the pass's) */
static double pressure_multiplier(const sl_raceway_model_t *m, sl_raceway_load_t l)
{
    double lo = 0.5, hi = 8.0;
    for (int it = 0; it < 80; it++) {
        double mid = 0.5 * (lo + hi);
        sl_raceway_load_t f = {mid * l.fa, mid * l.fr, mid * l.m, mid * l.fr_t, mid * l.m_t};
        sl_raceway_result_t r;
        if (sl_raceway_solve(m, &f, NULL, &r, NULL) != SL_OK)
            return NAN;
        if (r.p_max > 4200e6) hi = mid; else lo = mid;
    }
    return 0.5 * (lo + hi);
}

/* A constant load: the pressure check is made at fs x load (issue 23: every static check of the
 * raceway at the factored load), so it passes at fs just below the multiplier at which a direct
 * solve reaches p_lim and fails just above; its value is fs (p_lim/p_max(fs x load))^3.  The
 * closed form C0a/P0 (C0a made tiny so it fails) is a cross-check: it does not change the
 * verdict; without the raceway it does. */
static void test_pressure_flips_at_fstat(void)
{
    sl_bearing_t b;
    raceway_bearing(&b, 1);
    b.c0a = 1e5; /* C0a / P0 far below fs: the closed form fails */
    b.ca = 1e9;  /* the life passes */
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &b.raceway, NULL) == SL_OK);
    sl_raceway_load_t l = {4e5, 2e4, 6e5, 0, 0};
    sl_raceway_result_t r;
    double s_load = pressure_multiplier(&m, l);
    CHECK(s_load > 1.0);
    sl_ringload_history_t *h = history(21, 0, l.fa, l.fr, l.m);
    for (int side = 0; side < 2; side++) {
        sl_dutycycle_t dc;
        sl_cycle_t cy;
        sl_phase_t ph;
        double fs = s_load * (side == 0 ? 1.0 - 1e-6 : 1.0 + 1e-6);
        duty_of_one_cycle(&dc, &cy, &ph, fs);
        sl_sizing_t s;
        CHECK(h && evaluate(&dc, h, &b, &s) == SL_OK);
        const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_PRESSURE);
        CHECK(c != NULL);
        sl_raceway_load_t f = {fs * l.fa, fs * l.fr, fs * l.m, 0, 0};
        CHECK(sl_raceway_solve(&m, &f, NULL, &r, NULL) == SL_OK);
        if (c) {
            CHECK_CLOSE(c->value, fs * pow(4200e6 / r.p_max, 3.0), 1e-9, 0);
            CHECK_CLOSE(c->limit, fs, 0, 0);
            CHECK(c->pass == (side == 0));
            CHECK(!c->cross_check);
        }
        const sl_check_t *cf = find_check(&s, SL_CHECK_STATIC_SAFETY);
        CHECK(cf && cf->cross_check && !cf->pass);
        if (cf)
            CHECK_CONTAINS(cf->name, "cross-check");
        CHECK(s.pass == (side == 0)); /* the raceway decides, not the closed form */
        sl_sizing_clear(&s);
        /* the same bearing without its raceway: the closed form decides and fails */
        sl_bearing_t plain = b;
        plain.has_raceway = 0;
        CHECK(evaluate(&dc, h, &plain, &s) == SL_OK);
        CHECK(s.raceway == NULL);
        CHECK(find_check(&s, SL_CHECK_RACEWAY_PRESSURE) == NULL);
        const sl_check_t *nt = find_check(&s, SL_CHECK_RACEWAY_TRUNCATION); /* not verified: no raceway */
        const sl_check_t *nc = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
        CHECK(nt && nt->not_verified && !nt->pass && nc && nc->not_verified && !nc->pass);
        cf = find_check(&s, SL_CHECK_STATIC_SAFETY);
        CHECK(cf && !cf->cross_check && !cf->pass);
        CHECK(!s.pass);
        sl_sizing_clear(&s);
    }
    sl_ringload_history_free(h);
}

/* A spectrum row above the cycle's loads governs the pressure check (named as its source), and
 * its rolling enters the life. */
static void test_spectrum_row_governs(void)
{
    synthetic_case_t u;
    raceway_case(&u, 1.0, 1);
    sl_spectrum_row_t row = {.fa = 9e5, .fr = 0, .m = 8e5, .revolutions_per_hour = 30};
    sl_spectrum_t sp = {.name = "overload", .n_rows = 1, .row = &row};
    u.dc.spectrum = &sp;
    u.dc.n_spectra = 1;
    u.dc.duty.use[0].share = 0.9;
    u.dc.duty.use[1] = (sl_use_t){.cycle = (size_t)-1, .spectrum = 0, .share = 0.1};
    u.dc.duty.n_uses = 2;
    sl_ringload_history_t *h = history(41, 0, 2e5, 1e4, 3e5);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &u.b.raceway, NULL) == SL_OK);
    sl_raceway_load_t l = {row.fa, row.fr, row.m, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_PRESSURE);
    CHECK(c && !c->at_sample);
    if (c) {
        CHECK_CONTAINS(c->source, "spectrum 'overload', row 1");
        CHECK_CLOSE(c->value, pow(4200e6 / r.p_max, 3.0), 1e-9, 0);
    }
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* Truncation and case depth flip where they should: the truncation check at a constant load just
 * inside / outside the computed truncation line; the case-depth check with the given depth 1 %
 * above / below the required depth (the depth where the Tresca shear reaches Rp0.2/2, checked
 * against sl_raceway_axis_shear here, a second evaluation of the stress field). */
static void test_truncation_and_case_depth(void)
{
    synthetic_case_t u;
    raceway_case(&u, 1.0, 1);
    u.b.raceway.edge_angle_inner = u.b.raceway.edge_angle_outer = 70.0 * PI / 180.0;
    u.b.raceway.core_yield = 600e6;
    u.b.raceway.case_depth = 3e-3;
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &u.b.raceway, NULL) == SL_OK);
    double fa = 5e5, m_lim = 0.0;
    CHECK(sl_raceway_limit_moment(&m, fa, SL_RACEWAY_LIMIT_TRUNCATION, &m_lim, NULL) == SL_OK);
    double required = 0.0;
    for (int side = 0; side < 2; side++) {
        sl_ringload_history_t *h = history(21, 0, fa, 0, (side == 0 ? 0.999 : 1.001) * m_lim);
        sl_sizing_t s;
        CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
        const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_TRUNCATION);
        CHECK(c && c->pass == (side == 0));
        if (c)
            CHECK(side == 0 ? c->value < 1.0 : c->value > 1.0);
        const sl_check_t *cd = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
        CHECK(cd != NULL && s.raceway->has_case);
        if (cd && side == 0) {
            required = cd->value;
            const sl_raceway_result_t *r = &s.raceway->peak.result;
            CHECK_CLOSE(sl_raceway_axis_shear(r->p_max, r->a, r->b, 0.3, required), 300e6, 1e-6, 0);
        }
        sl_sizing_clear(&s);
        sl_ringload_history_free(h);
    }
    CHECK(required > 0.0);
    sl_ringload_history_t *h = history(21, 0, fa, 0, 0.999 * m_lim);
    for (int side = 0; side < 2; side++) {
        u.b.raceway.case_depth = required * (side == 0 ? 1.01 : 0.99);
        sl_sizing_t s;
        CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
        const sl_check_t *cd = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
        CHECK(cd && cd->pass == (side == 0));
        sl_sizing_clear(&s);
    }
    sl_ringload_history_free(h);
    /* at fs = 1.45 the truncation and the case depth are checked at 1.45 x the load: a working
     * moment just below m_lim / 1.45 passes, just above fails (at the working load alone both
     * would pass: the ellipse reaches the edge only at the factored load) */
    duty_of_one_cycle(&u.dc, &u.cy, &u.ph, 1.45);
    CHECK(sl_raceway_limit_moment(&m, fa, SL_RACEWAY_LIMIT_TRUNCATION, &m_lim, NULL) == SL_OK);
    u.b.raceway.case_depth = 3e-3;
    for (int side = 0; side < 2; side++) {
        sl_ringload_history_t *hf = history(21, 0, fa / 1.45, 0, (side == 0 ? 0.999 : 1.001) * m_lim / 1.45);
        sl_sizing_t s;
        CHECK(hf && evaluate(&u.dc, hf, &u.b, &s) == SL_OK);
        const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_TRUNCATION);
        CHECK(c && c->pass == (side == 0));
        const sl_check_t *cd = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
        CHECK(cd != NULL);
        if (cd && side == 0) { /* the required depth at 1.45 x load: the case depth at the limit found above */
            const sl_raceway_result_t *r = &s.raceway->peak.result;
            CHECK_CLOSE(sl_raceway_axis_shear(r->p_max, r->a, r->b, 0.3, cd->value), 300e6, 1e-6, 0);
            sl_raceway_load_t f = {fa, 0, 0.999 * m_lim, 0, 0};
            sl_raceway_result_t direct;
            CHECK(sl_raceway_solve(&m, &f, NULL, &direct, NULL) == SL_OK);
            CHECK_CLOSE(r->p_max, direct.p_max, 1e-9, 0);
        }
        sl_sizing_clear(&s);
        sl_ringload_history_free(hf);
    }
}

/* The life from the element loads at a constant load: each raceway's life in hours is its life in
 * revolutions over the revolutions per hour.  By hand: q1 = 0.6 sin(2 pi t/20) over one period
 * rolls 4 x 0.6 = 2.4 rad = 0.381972 revolutions; at 120 cycles per hour 45.8366 rev/h; the
 * raceways combine by (sum L^(-10/9))^(-0.9), which is sl_raceway_life's l10r at one load. */
static void test_life_constant_load(void)
{
    synthetic_case_t u;
    raceway_case(&u, 1.0, 1);
    sl_ringload_history_t *h = history(2001, 0, 3e5, 1e4, 4e5);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &u.b.raceway, NULL) == SL_OK);
    CHECK(sl_raceway_model_rate(&m, s.ratings.ca, NULL) == SL_OK); /* the pass's Qc: from Ca (ISO/TS 16281) */
    sl_raceway_load_t l = {3e5, 1e4, 4e5, 0, 0};
    sl_raceway_result_t r;
    sl_raceway_life_t life;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    CHECK(sl_raceway_life(&m, &r.disp, &life, NULL) == SL_OK);
    double rev_h = 120.0 * 2.4 / (2.0 * PI); /* 45.8366 */
    /* the sampled sine rolls a hair under 2.4 rad: 2001 samples reach the peaks exactly */
    CHECK_CLOSE(s.raceway->l10r_hours, life.l10r * 1e6 / rev_h, 1e-6, 0);
    CHECK_CLOSE(s.raceway->raceway_hours[0], life.life[0] * 1e6 / rev_h, 1e-6, 0);
    /* the closed form beside it: 10^6 (Ca/Pe)^3 / rev_h with DG03's P = 0.75 Fr + Fa + 2M/Dpw */
    double pe = 0.75 * 1e4 + 3e5 + 2.0 * 4e5 / 1.0;
    CHECK_CLOSE(s.raceway->l10_closed_hours, 1e6 * pow(450e3 / pe, 3.0) / rev_h, 1e-6, 0);
    CHECK_CLOSE(s.raceway->life_difference, (s.raceway->l10r_hours / s.raceway->l10_closed_hours - 1.0) * 100.0,
                1e-12, 0);
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* Fr's direction against M is the ring load's (issue 23): a history whose lambda puts Fr at an
 * angle phi from the side M presses down gives the distribution of the load (Fa, |Fr| cos phi,
 * M, |Fr| sin phi) solved directly; at phi = 180 deg Fr away from that side, which on this ring
 * loads the most loaded ball more than Fr towards it (the case the pass used to give for every
 * direction).  A hand rotation checks the five-degree-of-freedom solve itself: M turned by
 * two ball pitches with Fr along psi = 0 is the same distribution as Fr turned back by them. */
static void test_fr_direction(void)
{
    synthetic_case_t u;
    raceway_case(&u, 1.0, 1);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &u.b.raceway, NULL) == SL_OK);
    const double fa = 2e5, fr = 5e4, mm = 3e5;
    double toward_q = 0.0;
    for (int i = 0; i < 4; i++) {
        double phi = (double)i * PI / 2.0 + 0.3 * (i == 3); /* 0, 90, 180, 270 + 17 deg */
        sl_ringload_history_t *h = history(11, 0, fa, fr, mm);
        for (size_t k = 0; h && k < h->n; k++) {
            /* M presses down +x: (l5, -l4) = (M, 0); Fr at phi from +x, counter-clockwise */
            h->lambda[3][k] = 0.0;
            h->lambda[4][k] = mm;
            h->lambda[0][k] = fr * cos(phi);
            h->lambda[1][k] = fr * sin(phi);
        }
        sl_sizing_t s;
        CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
        sl_raceway_load_t l = {fa, fr * cos(phi), mm, fr * sin(phi), 0};
        sl_raceway_result_t r;
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
        const sl_raceway_point_t *g = s.raceway ? &s.raceway->pressure : NULL;
        CHECK(g && g->valid);
        if (g && g->valid) {
            CHECK_CLOSE(g->result.q_max, r.q_max, 1e-9, 0);
            CHECK_CLOSE(g->fr, fr * cos(phi), 1e-12, 1e-9);
            CHECK_CLOSE(g->fr_t, fr * sin(phi), 1e-12, 1e-9);
        }
        if (i == 0)
            toward_q = r.q_max;
        if (i == 2)
            CHECK(r.q_max > toward_q * 1.01); /* away from the pressed side is the worse here */
        sl_sizing_clear(&s);
        sl_ringload_history_free(h);
    }
    /* the hand rotation: 80 balls, two pitches = 9 deg */
    double rot = 2.0 * 2.0 * PI / 80.0;
    sl_raceway_load_t a = {fa, fr * cos(-rot), mm, fr * sin(-rot), 0};
    sl_raceway_load_t bl = {fa, fr, mm * cos(rot), 0, mm * sin(rot)};
    sl_raceway_result_t ra, rb;
    CHECK(sl_raceway_solve(&m, &a, NULL, &ra, NULL) == SL_OK);
    CHECK(sl_raceway_solve(&m, &bl, NULL, &rb, NULL) == SL_OK);
    CHECK_CLOSE(ra.q_max, rb.q_max, 1e-7, 0);
    CHECK_CLOSE(ra.p_max, rb.p_max, 1e-7, 0);
}

/* The screen's bound (sl_raceway_bound) against the full solve: random geometries (Dpw 0.6 ..
 * 1.2 m, Dw 20 .. 40 mm, 70 .. 95 % of the pitch circle filled, 40 .. 55 deg, conformities
 * 0.52 .. 0.55, play up to the reader's limit min(Dw/10, A/2) and preload of a fifth of it,
 * unequal edges 60 .. 80 deg, one and two rows) under random combined loads (signed Fa, Fr
 * along and across, M along and across, some terms zero) from 1 % to 150 % of the pressure
 * limit's load: q_max, p_max and the edge reach of the bound are never below the solve's.  The
 * same loads through sl_raceway_solve_screened at random floors around the solve's own figures. */
static void test_bound_never_below_solve(void)
{
    unsigned long long st = 25;
    int solved = 0, below = 0, skipped_scan = 0;
    double worst_q = 0.0, worst_reach = 0.0;
    for (int it = 0; it < 20000; it++) {
        sl_raceway_geometry_t g;
        random_ball_ring(&st, &g);
        sl_raceway_model_t m;
        sl_diag_t d;
        if (sl_raceway_model_init(&m, &g, &d) != SL_OK)
            continue;
        double p_coef = fmax(m.inner.p_coef, m.outer.p_coef);
        double q_lim = pow(4200e6 / p_coef, 3.0); /* the contact load at 4200 MPa, p0 = p_coef Q^(1/3) */
        double scale = q_lim * (double)g.balls * 0.45 * pow(10.0, -2.0 * lcg(&st));
        sl_raceway_load_t load = {(2.0 * lcg(&st) - 1.0) * scale, (2.0 * lcg(&st) - 1.0) * 0.3 * scale,
                                  (2.0 * lcg(&st) - 1.0) * scale * g.pitch_diameter / 3.0,
                                  lcg(&st) < 0.3 ? (2.0 * lcg(&st) - 1.0) * 0.1 * scale : 0.0,
                                  lcg(&st) < 0.2 ? (2.0 * lcg(&st) - 1.0) * 0.1 * scale * g.pitch_diameter : 0.0};
        if (lcg(&st) < 0.2) load.m = 0.0;
        if (lcg(&st) < 0.2) load.fa = 0.0;
        if (lcg(&st) < 0.1) load.fr = 0.0;
        sl_raceway_result_t r;
        if (sl_raceway_solve(&m, &load, NULL, &r, &d) != SL_OK)
            continue;
        solved++;
        sl_raceway_bound_t b;
        sl_raceway_bound(&m, &load, &b);
        if (!(b.q_max >= r.q_max && b.p_max >= r.p_max && b.reach >= r.reach)) {
            below++;
            fprintf(stderr, "bound below the solve: q %.6g < %.6g or p %.6g < %.6g or reach %.6g < %.6g\n",
                    b.q_max, r.q_max, b.p_max, r.p_max, b.reach, r.reach);
        }
        /* the screened solve: the same figures bit for bit where it scans the edges; where it leaves
         * the scan out, p_max is not above its floor and the reach's bound is never below the
         * solve's reach and below its floor */
        double p_floor = r.p_max * (0.5 + lcg(&st)), reach_floor = r.reach * (0.9 + 0.3 * lcg(&st));
        sl_raceway_result_t rs;
        if (sl_raceway_solve_screened(&m, &load, NULL, p_floor, reach_floor, &rs, &d) != SL_OK) {
            below++;
            continue;
        }
        if (rs.reach_is_bound) {
            skipped_scan++;
            if (!(rs.p_max <= p_floor && rs.reach >= r.reach && rs.reach < reach_floor && rs.truncation == 0.0))
                below++;
            rs.reach = r.reach; /* for the comparison of the rest below */
            rs.truncated = r.truncated;
            rs.truncation = r.truncation;
            rs.truncation_ball = r.truncation_ball;
            rs.truncation_pair = r.truncation_pair;
            rs.truncation_outer = r.truncation_outer;
            rs.reach_is_bound = 0;
        }
        if (memcmp(&rs, &r, sizeof r) != 0)
            below++;
        worst_q = fmax(worst_q, r.q_max / b.q_max);
        if (b.reach > 0.0)
            worst_reach = fmax(worst_reach, r.reach / b.reach);
    }
    CHECK(solved > 15000); /* the random cases are solved, not refused */
    CHECK(below == 0);
    CHECK(skipped_scan > 1000); /* the screened solve does leave scans out */
    CHECK(worst_q > 0.3);  /* not a vacuous bound: some load comes within 3x of it */
    CHECK(worst_reach > 0.7);
    fprintf(stderr, "bound: %d solves (%d edge scans left out), largest q_max / bound %.3f, reach / bound %.3f\n",
            solved, skipped_scan, worst_q, worst_reach);
}

/* The study's solve (sl_raceway_solve_study: the contacts' sums in four interleaved lanes) against
 * sl_raceway_solve_screened, the reference, at the same loads and floors (the random geometries and
 * loads above): the same sums in another order, so every figure within their rounding, 1e-10
 * relative (the study's screen is bounded at 1e-9, raceway_pass.h); the same verdict on the edge
 * scan wherever the floors are not within that of the figures. */
static void test_study_solve_is_the_screened_solve(void)
{
    unsigned long long st = 77;
    int solved = 0, bad = 0, exact = 0;
    double worst = 0.0;
    for (int it = 0; it < 4000; it++) {
        sl_raceway_geometry_t g;
        random_ball_ring(&st, &g);
        sl_raceway_model_t m;
        sl_diag_t d;
        if (sl_raceway_model_init(&m, &g, &d) != SL_OK)
            continue;
        double p_coef = fmax(m.inner.p_coef, m.outer.p_coef);
        double q_lim = pow(4200e6 / p_coef, 3.0);
        double scale = q_lim * (double)g.balls * 0.45 * pow(10.0, -2.0 * lcg(&st));
        sl_raceway_load_t load = {(2.0 * lcg(&st) - 1.0) * scale, (2.0 * lcg(&st) - 1.0) * 0.3 * scale,
                                  (2.0 * lcg(&st) - 1.0) * scale * g.pitch_diameter / 3.0,
                                  lcg(&st) < 0.3 ? (2.0 * lcg(&st) - 1.0) * 0.1 * scale : 0.0,
                                  lcg(&st) < 0.2 ? (2.0 * lcg(&st) - 1.0) * 0.1 * scale * g.pitch_diameter : 0.0};
        if (lcg(&st) < 0.2) load.m = 0.0;
        if (lcg(&st) < 0.2) load.fa = 0.0;
        sl_raceway_result_t r, rs;
        if (sl_raceway_solve(&m, &load, NULL, &r, &d) != SL_OK)
            continue;
        double p_floor = r.p_max * (0.5 + lcg(&st)), reach_floor = r.reach * (0.9 + 0.3 * lcg(&st));
        if (sl_raceway_solve_screened(&m, &load, NULL, p_floor, reach_floor, &r, &d) != SL_OK)
            continue;
        solved++;
        if (sl_raceway_solve_study(&m, &load, NULL, p_floor, reach_floor, &rs, &d) != SL_OK) {
            bad++;
            continue;
        }
        exact += memcmp(&rs, &r, sizeof r) == 0;
        double fig[][2] = {{r.q_max, rs.q_max}, {r.p_max, rs.p_max}, {r.a, rs.a}, {r.b, rs.b},
                           {r.safety_load, rs.safety_load}, {r.contact_angle, rs.contact_angle}};
        for (size_t k = 0; k < sizeof fig / sizeof fig[0]; k++) {
            double e = fabs(fig[k][1] - fig[k][0]) / fmax(fabs(fig[k][0]), 1e-300);
            worst = fmax(worst, fig[k][0] == 0.0 && fig[k][1] == 0.0 ? 0.0 : e);
        }
        int near_floor = fabs(r.p_max - p_floor) <= 1e-10 * p_floor || fabs(r.reach - reach_floor) <= 1e-9 * reach_floor;
        if (!near_floor && rs.reach_is_bound != r.reach_is_bound)
            bad++;
        if (!r.reach_is_bound && !rs.reach_is_bound && r.reach > 0.0)
            worst = fmax(worst, fabs(rs.reach - r.reach) / r.reach);
    }
    CHECK(solved > 3000);
    CHECK(bad == 0);
    CHECK(worst <= 1e-10);
    CHECK(exact < solved); /* not the same code: some figure differs in its last bits */
    fprintf(stderr, "study solve: %d solves, %d bit for bit, largest relative difference %.3g\n", solved, exact, worst);
}

/* The study's case-core check (sl_raceway_case_check_study: a shorter golden search, the depth by the
 * Illinois method) against sl_raceway_case_check (60 golden steps, bisection to 1e-12 of the depth),
 * the reference, at the equilibria of random geometries and loads, core strengths 300 .. 1100 MPa
 * (some contacts below the core's shear: a required depth of 0): the required depth and the largest
 * shear within 1e-11 relative, the same verdict against given depths away from the required one. */
static void test_study_case_check(void)
{
    unsigned long long st = 91;
    int checked = 0, zero = 0, bad = 0;
    double worst = 0.0;
    for (int it = 0; it < 300; it++) {
        sl_raceway_geometry_t g;
        random_ball_ring(&st, &g);
        g.core_yield = (300.0 + 800.0 * lcg(&st)) * 1e6;
        g.case_depth = (0.5 + 4.0 * lcg(&st)) * 1e-3;
        sl_raceway_model_t m;
        sl_diag_t d;
        if (sl_raceway_model_init(&m, &g, &d) != SL_OK)
            continue;
        double p_coef = fmax(m.inner.p_coef, m.outer.p_coef);
        double scale = pow(4200e6 / p_coef, 3.0) * (double)g.balls * 0.45 * pow(10.0, -2.0 * lcg(&st));
        sl_raceway_load_t load = {(2.0 * lcg(&st) - 1.0) * scale, 0.3 * lcg(&st) * scale,
                                  (2.0 * lcg(&st) - 1.0) * scale * g.pitch_diameter / 3.0, 0.0, 0.0};
        sl_raceway_result_t r;
        if (sl_raceway_solve(&m, &load, NULL, &r, &d) != SL_OK || !(r.p_max > 0.0))
            continue;
        sl_raceway_case_t ref, fast;
        if (sl_raceway_case_check(&m, &r, &ref, &d) != SL_OK || sl_raceway_case_check_study(&m, &r, &fast, &d) != SL_OK) {
            bad++;
            continue;
        }
        checked++;
        zero += ref.required_depth == 0.0;
        if ((ref.required_depth == 0.0) != (fast.required_depth == 0.0))
            bad++;
        if (ref.required_depth > 0.0)
            worst = fmax(worst, fabs(fast.required_depth - ref.required_depth) / ref.required_depth);
        worst = fmax(worst, fabs(fast.tau_max - ref.tau_max) / ref.tau_max);
        if (fabs(ref.required_depth - g.case_depth) > 1e-9 * g.case_depth && fast.ok != ref.ok)
            bad++;
    }
    CHECK(checked > 200);
    CHECK(zero > 0 && zero < checked); /* both branches of the rule */
    CHECK(bad == 0);
    CHECK(worst <= 1e-11);
    fprintf(stderr, "study case check: %d contacts (%d below the core's shear), largest relative difference %.3g\n",
            checked, zero, worst);
}

int main(void)
{
    test_study_case_check();
    test_bound_never_below_solve();
    test_study_solve_is_the_screened_solve();
    test_fr_direction();
    test_stream_equals_brute_force();
    test_repeated_loads();
    test_limit_diagram();
    test_pressure_flips_at_fstat();
    test_spectrum_row_governs();
    test_truncation_and_case_depth();
    test_life_constant_load();
    return check_report("raceway_pass");
}
