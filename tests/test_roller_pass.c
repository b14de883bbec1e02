/* SPDX-License-Identifier: Apache-2.0 */
/* test_roller_pass.c — the roller raceway load distribution in the sizing (roller_pass.h).
 * Expected values from outside the pass:
 *   statics of a uniformly loaded row: a three-row ring under pure Fa puts fs Fa / Z on every
 *   roller of the main axial row and nothing on the retaining and radial rows; a crossed ring
 *   under pure Fa puts 2 fs Fa / (Z sin a) on the Z/2 rollers that face it, nothing on the others
 *   (hand);
 *   Hertz line contact p0 = sqrt(q' E* / (pi R)), R = Dwe / 2 on the flat raceway of an axial
 *   row, E* = E / (2 (1 - nu^2)) (Johnson, Contact Mechanics, eq. 4.45), and the line load's
 *   safety (p_lim / p0)^2 with ISO 76:2006's 4000 MPa for rollers;
 *   the case-core check at the row's largest line load (the ball raceway's rule on the Tresca
 *   shear under a line contact, Johnson sec. 4.2): on the axis beyond the maximum
 *   tau = p0 t (1 - t / sqrt(1 + t^2)), t = z / b, b = 2 q' / (pi p0) (Johnson eq. 4.44), solved here
 *   by bisection; the closed forms of the annex by hand: three-row C0a alone and C0a Dpw / 4.5 (the
 *   type's P0 = |Fa| + 4.5 M/Dpw), crossed IKO's C0a Dpw 0.44 / 2, and Harris's rigid-ring
 *   integral for line contact 2 pi / I, I = sqrt(pi) Gamma(14/9) / Gamma(37/18) = 1.53811 (so
 *   4.08499: test_roller.c's Qmax = 2 pi M / (Z Dpw I) against Fa / Z);
 *   a brute force: a cold-start sl_roller_solve at every sample at fs x its load (the streamed,
 *   warm-started pass must find the same governing sample and figures) and the trapezoid of
 *   the slice life's damage rate over |dq1| / 2 pi at the working load, written out here. */
#include "analysis.h"
#include "check.h"
#include "line_contact.h"
#include "dutycycle.h"
#include "roller.h"
#include "roller_pass.h"
#include "sizing.h"
#include "synthetic_duty.h"

#include <stdlib.h>

#define PI 3.14159265358979323846

/* a three-row ring of a 40 t excavator (test_roller.c's): axial rows Dpw 1.0 m, 100 rollers
 * 28 x 28 mm, radial row Dpw 0.96 m, 140 rollers 20 x 20 mm, straight; or a crossed ring of
 * 100 rollers 25 x 25 mm at 45 deg on Dpw 0.9 m */
static void roller_bearing(sl_bearing_t *b, int crossed)
{
    memset(b, 0, sizeof *b);
    snprintf(b->name, sizeof b->name, "rollers");
    b->type = crossed ? SL_BEARING_CROSSED_ROLLER : SL_BEARING_THREE_ROW_ROLLER;
    b->pitch_diameter = crossed ? 0.9 : 1.0;
    b->element_diameter = crossed ? 0.025 : 0.028;
    b->roller_length = b->element_diameter;
    b->elements_per_row = 100;
    b->rows = 1;
    b->contact_angle = crossed ? PI / 4.0 : PI / 2.0;
    b->ca = 800e3;
    b->c0a = 4.0e6;
    b->has_roller_raceway = 1;
    sl_roller_geometry_t *g = &b->roller;
    g->arrangement = crossed ? SL_ROLLER_CROSSED : SL_ROLLER_THREE_ROW;
    if (crossed) {
        g->row[0] = (sl_roller_row_t){0.025, 0.025, 100, 0.9, 0.0, 0.0, 0, 0, 0};
        g->contact_angle = PI / 4.0;
    } else {
        for (int r = 0; r < 2; r++)
            g->row[r] = (sl_roller_row_t){0.028, 0.028, 100, 1.0, r ? 1e-4 : 0.0, r == 0 ? 0.05 : -0.05, 0, 0, 0};
        g->row[2] = (sl_roller_row_t){0.020, 0.020, 140, 0.96, 1e-4, 0.0, 0, 0, 0};
    }
}

/* the one-cycle duty at application factor fs and the bearing (roller_bearing) */
static void roller_case(synthetic_case_t *u, double fs, int crossed)
{
    duty_of_one_cycle(&u->dc, &u->cy, &u->ph, fs);
    roller_bearing(&u->b, crossed);
}

/* the synthetic history about this test's levels */
static sl_ringload_history_t *history(size_t n, int vary, double fa, double fr, double m)
{
    return synthetic_history(n, vary, fa, fr, m, 2.0e5, 5.0e4, 6.0e5);
}

/* the three-row ring under pure Fa at fs = 1.5: every main-row roller carries fs Fa / Z */
static void test_three_row_pure_axial(void)
{
    synthetic_case_t u;
    double fs = 1.5, fa = 1.2e6;
    roller_case(&u, fs, 0);
    sl_ringload_history_t *h = history(21, 0, fa, 0.0, 0.0);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    CHECK(s.roller != NULL);
    if (!s.roller)
        return;
    const sl_roller_pass_t *p = s.roller;
    CHECK(p->pressure.valid && p->pressure.at_sample);
    double q = fs * fa / 100.0; /* statics, hand: 18 kN a roller */
    for (int j = 0; j < 100; j++)
        CHECK_CLOSE(p->q[0][j], q, 1e-9, 0);
    for (int j = 0; j < 100; j++)
        CHECK(p->q[1][j] == 0.0);
    for (int j = 0; j < 140; j++)
        CHECK(p->q[2][j] == 0.0);
    /* Hertz line contact on the flat axial raceway: R = Dwe / 2 */
    double estar = 207e9 / (2.0 * (1.0 - 0.09)), p0 = sqrt(q / 0.028 * estar / (PI * 0.014));
    CHECK_CLOSE(p->pressure.result.p_max, p0, 1e-9, 0);
    const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_PRESSURE);
    CHECK(c && !c->not_verified && c->has_loads);
    if (c) {
        CHECK_CLOSE(c->value, fs * pow(4000e6 / p0, 2.0), 1e-9, 0); /* fs (p_lim/p_max)^2, ISO 76 */
        CHECK_CLOSE(c->limit, fs, 0, 0);
        CHECK_CLOSE(c->factor, fs, 0, 0);
        CHECK_CLOSE(c->fa, fa, 0, 0);
    }
    printf("three-row pure Fa: q %.5g N (hand %.5g), p_max %.1f MPa (hand %.1f)\n", p->q[0][0], q,
           p->pressure.result.p_max * 1e-6, p0 * 1e-6);
    /* no data, no pass: the case depth and the truncation are not verified */
    const sl_check_t *depth = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
    const sl_check_t *trunc = find_check(&s, SL_CHECK_RACEWAY_TRUNCATION);
    CHECK(depth && depth->not_verified && !depth->pass);
    CHECK(trunc && trunc->not_verified && !trunc->pass);
    /* the closed form stays as a labelled cross-check outside the verdict */
    const sl_check_t *closed = find_check(&s, SL_CHECK_STATIC_SAFETY);
    CHECK(closed && closed->cross_check);
    /* the limiting diagram: at its axial end pure Fa reaches p_lim, hand: Fa = Z q_lim, q_lim from p0 */
    double q_lim = pow(4000e6, 2.0) * PI * 0.014 / estar * 0.028;
    CHECK(p->n_limit == SL_ROLLER_PASS_LIMIT_POINTS);
    CHECK_CLOSE(p->limit_fa[SL_ROLLER_PASS_LIMIT_POINTS - 1], 100.0 * q_lim, 1e-6, 0);
    CHECK_CLOSE(p->limit_fa_required[SL_ROLLER_PASS_LIMIT_POINTS - 1], 100.0 * q_lim / fs, 1e-6, 0);
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* the three-row ring under pure Fa with a case depth: the main axial row's uniform line load
 * q' = fs Fa / (Z Lwe) = 18 kN / 28 mm = 642.86 N/mm decides, p0 = sqrt(q' E* / (pi Dwe/2)), b =
 * 2 q' / (pi p0), the required depth t b where Rp0.2/2 = 325 MPa meets the axis' shear (hand); the
 * other rows carry nothing: no depth.  The annex by hand: C0a = 4000 kN alone, C0a Dpw / 4.5 =
 * 888.9 kN m alone (the three-row P0), the safety C0a / Fa = 3.333 at the governing load */
static void test_three_row_case_depth(void)
{
    synthetic_case_t u;
    double fs = 1.5, fa = 1.2e6;
    roller_case(&u, fs, 0);
    u.b.roller.case_depth = 0.002;
    u.b.roller.core_yield = 650e6;
    sl_ringload_history_t *h = history(21, 0, fa, 0.0, 0.0);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    CHECK(s.roller != NULL);
    if (!s.roller)
        return;
    const sl_roller_pass_t *p = s.roller;
    double q = fs * fa / 100.0 / 0.028, estar = 207e9 / (2.0 * (1.0 - 0.09));
    double p0 = sqrt(q * estar / (PI * 0.014)), bw = 2.0 * q / (PI * p0);
    double depth = deep_root(325e6 / p0) * bw;
    CHECK(p->has_case && p->case_governing == 0);
    CHECK_CLOSE(p->case_row[0].line_load, q, 1e-9, 0);
    CHECK_CLOSE(p->case_row[0].c.required_depth, depth, 1e-8, 0);
    CHECK(p->case_row[1].c.required_depth == 0.0 && p->case_row[2].c.required_depth == 0.0);
    const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
    CHECK(c && !c->not_verified && c->has_loads);
    if (c) {
        CHECK_CLOSE(c->value, depth, 1e-8, 0);
        CHECK_CLOSE(c->limit, 0.002, 0, 0);
        CHECK(c->pass == (depth <= 0.002));
        CHECK(strcmp(c->unit, "m") == 0);
    }
    printf("three-row case depth: q' %.1f N/mm, p0 %.1f MPa, b %.4f mm, required %.4f mm (hand %.4f)\n", q * 1e-3,
           p0 * 1e-6, bw * 1e3, p->case_row[0].c.required_depth * 1e3, depth * 1e3);
    CHECK(p->annex_valid && !p->annex_curve);
    CHECK_CLOSE(p->annex_fa_closed, 4.0e6, 1e-12, 0);
    CHECK_CLOSE(p->annex_m_closed, 4.0e6 * 1.0 / 4.5, 1e-12, 0);
    CHECK_CLOSE(p->annex_k_closed, 4.5, 1e-12, 0);
    CHECK_CLOSE(p->annex_safety_closed, 4.0e6 / fa, 1e-12, 0);
    CHECK_CLOSE(p->annex_safety_dist, fs * pow(4000e6 / p0, 2.0), 1e-9, 0);
    double q_lim = pow(4000e6, 2.0) * PI * 0.014 / estar * 0.028; /* test_three_row_pure_axial's */
    CHECK_CLOSE(p->annex_fa_dist, 100.0 * q_lim, 1e-6, 0);
    CHECK_CLOSE(p->annex_fa_ratio, 100.0 * q_lim / 4.0e6, 1e-6, 0);
    CHECK_CLOSE(p->annex_k_rigid, 4.08499, 1e-5, 0); /* two identical axial rows: the reference is shown */
    sl_sizing_clear(&s);
    /* deeper than given: the check fails, the verdict with it */
    u.b.roller.case_depth = 0.5 * depth;
    CHECK(evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    c = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
    CHECK(c && !c->pass && !c->not_verified && !s.pass);
    sl_sizing_clear(&s);
    /* a case depth without the core strength: not verified, naming it */
    u.b.roller.core_yield = 0.0;
    CHECK(evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    c = find_check(&s, SL_CHECK_RACEWAY_CASE_DEPTH);
    CHECK(c && c->not_verified);
    if (c)
        CHECK_CONTAINS(c->basis, "core-strength");
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* a 50 HRC raceway (raceway.h's hardness rule, one home): the pass' p_lim 4000 x 50/58 MPa (line
 * contact f_s^(1/2)), and the sizing's rule for a static factor no source confirms: the pressure
 * check is not verified when it passes at the 58 HRC basis (its safety / f_s, f_s = (50/58)^2),
 * as the ball raceway's; the closed-form ratings x f_H and f_s as well (hand) */
static void test_three_row_hardness(void)
{
    synthetic_case_t u;
    double fs = 1.5, fa = 1.2e6, f_s = pow(50.0 / 58.0, 2.0);
    roller_case(&u, fs, 0);
    u.b.roller.hardness = 50.0;
    u.b.roller.hardness_scale = SL_RACEWAY_HRC;
    sl_ringload_history_t *h = history(11, 0, fa, 0.0, 0.0);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    if (s.roller) {
        CHECK_CLOSE(s.roller->model.p_limit, 4000e6 * 50.0 / 58.0, 1e-14, 0);
        CHECK_CLOSE(s.ratings.c0a, 4.0e6 * f_s, 1e-14, 0);
        CHECK_CLOSE(s.ratings.ca, 800e3 * pow(50.0 / 58.0, 3.6), 1e-14, 0);
        const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_PRESSURE);
        CHECK(c && c->not_verified && !c->pass);
        if (c)
            CHECK_CONTAINS(c->basis, "58 HRC basis");
    }
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* the crossed ring under pure Fa: the Z/2 rollers facing it carry 2 fs Fa / (Z sin a), the others none */
static void test_crossed_pure_axial(void)
{
    synthetic_case_t u;
    double fs = 1.25, fa = 3e5;
    roller_case(&u, fs, 1);
    sl_ringload_history_t *h = history(11, 0, fa, 0.0, 0.0);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    CHECK(s.roller != NULL);
    if (!s.roller)
        return;
    const sl_roller_pass_t *p = s.roller;
    double q = 2.0 * fs * fa / (100.0 * sin(PI / 4.0)); /* statics, hand */
    int carrying = 0;
    for (int j = 0; j < 100; j++) {
        if (j % 2 == 0)
            CHECK_CLOSE(p->q[0][j], q, 1e-8, 0);
        else
            CHECK(p->q[0][j] == 0.0);
        carrying += p->q[0][j] > 0.0;
    }
    CHECK(carrying == 50);
    CHECK(p->pressure.result.row[0].loaded == 50);
    printf("crossed pure Fa: %d of 100 rollers carry %.5g N (hand %.5g)\n", carrying, p->q[0][0], q);
    /* the annex's closed form, IKO's P0 on the axial basis: M alone at C0a Dpw 0.44 / 2 (hand) */
    CHECK(p->annex_valid);
    CHECK_CLOSE(p->annex_m_closed, 4.0e6 * 0.9 * 0.44 / 2.0, 1e-12, 0);
    CHECK_CLOSE(p->annex_fa_closed, 4.0e6, 1e-12, 0);
    CHECK(isnan(p->annex_k_rigid));
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* issue 26, the roller's truncation: the three-row ring under pure Fa (straight rollers, every slice of
 * the main row loaded, hand: the loaded length is Lwe = L - 2 r) against the main row's raceway width W:
 * 2 (Lwe / 2) + e <= W, e the axial play given or W - L (roller_pass.h; ISO 281's Lwe); the
 * outermost slice's pressure is the row's uniform p0 (Johnson eq. 4.45, R = Dwe / 2): a straight
 * roller's edge stress.  The retaining and radial rows carry nothing and need no width. */
static const sl_check_t *truncation_of(double edge_radius, double width, int has_play, double play, sl_sizing_t *s)
{
    synthetic_case_t u;
    double fs = 1.5, fa = 1.2e6;
    roller_case(&u, fs, 0);
    u.b.roller.edge_radius = edge_radius;
    u.b.roller.row[0].raceway_width = width;
    u.b.roller.row[0].has_axial_play = has_play;
    u.b.roller.row[0].axial_play = play;
    sl_ringload_history_t *h = history(11, 0, fa, 0.0, 0.0);
    CHECK(h && evaluate(&u.dc, h, &u.b, s) == SL_OK);
    sl_ringload_history_free(h);
    return s->roller ? find_check(s, SL_CHECK_RACEWAY_TRUNCATION) : NULL;
}

static void test_three_row_truncation(void)
{
    sl_sizing_t s;
    double estar = 207e9 / (2.0 * (1.0 - 0.09));
    /* the play given, 1.5 mm: 28 + 1.5 = 29.5 mm on 30 mm, passes */
    const sl_check_t *c = truncation_of(0.0, 0.030, 1, 0.0015, &s);
    CHECK(c && !c->not_verified && c->pass && c->has_loads);
    if (c) {
        CHECK_CLOSE(c->value, 0.0295 / 0.030, 1e-12, 0); /* (2 a + e) / W against 1, as the ball's reach */
        CHECK_CLOSE(c->limit, 1.0, 0, 0);
        CHECK_CLOSE(c->utilisation, 0.0295 / 0.030, 1e-12, 0);
        CHECK_CLOSE(s.roller->trunc_required[0], 0.0295, 1e-12, 0);
        CHECK_CONTAINS(c->basis, "main axial row loaded 2 x 14.00 + play 1.50 mm <= width 30.00 mm");
        double q = 1.5 * 1.2e6 / 100.0, p0 = sqrt(q / 0.028 * estar / (PI * 0.014)); /* hand, as above */
        CHECK_CLOSE(s.roller->reach[0].pressure, p0, 1e-9, 0);
        CHECK(s.roller->trunc_governing == 0);
        printf("three-row truncation: 2 a + e = %.4g mm (hand 29.5) on 30 mm, end pressure %.1f MPa (hand %.1f)\n",
               c->value * 1e3, s.roller->reach[0].pressure * 1e-6, p0 * 1e-6);
    }
    sl_sizing_clear(&s);
    /* 2.5 mm: 30.5 mm on 30 mm, the contact 0.25 mm over the edge: fails, a check of the verdict */
    c = truncation_of(0.0, 0.030, 1, 0.0025, &s);
    CHECK(c && !c->not_verified && !c->pass && !c->cross_check);
    if (c) {
        CHECK_CLOSE(c->utilisation, 0.0305 / 0.030, 1e-12, 0);
        CHECK_CONTAINS(c->basis, "0.25 mm over the edge");
    }
    CHECK(!s.pass);
    sl_sizing_clear(&s);
    /* no play given, edge radii 1 mm: e = W - L = 2 mm, 26 + 2 = 28 mm on 30 mm */
    c = truncation_of(0.001, 0.030, 0, 0.0, &s);
    CHECK(c && !c->not_verified && c->pass);
    if (c) {
        CHECK_CLOSE(s.roller->trunc_required[0], 0.028, 1e-12, 0);
        CHECK_CLOSE(c->value, 0.028 / 0.030, 1e-12, 0);
        CHECK_CONTAINS(c->basis, "(W - L)");
    }
    sl_sizing_clear(&s);
}

/* the crossed ring under pure Fa with crowned rollers (Rc = 1 m): each facing roller carries
 * Q = 2 fs Fa / (Z sin a) with one approach d0 along it (no tilt), its slices
 * q_k = 35948 Lwe^(-1/9) w (d0 - s_k^2 / Rc)^(10/9) (N, mm; ISO/TS 16281's line contact, the crown's
 * drop s^2 / (2 Rc) on each raceway), d0 by bisection here: the loaded slices are the reach's, the
 * outermost's Hertz pressure p = sqrt(q' E* / (pi R')), R' = Dwe (1 - Dwe cos a / Dpw) / 2 (Johnson
 * eq. 4.45, Harris) */
static void test_crossed_crowned_truncation(void)
{
    double fs = 1.25, fa = 3e5, rc = 1000.0, lwe = 25.0, w = lwe / 20.0;
    double q = 2.0 * fs * fa / (100.0 * sin(PI / 4.0)), c_l = 35948.0 * pow(lwe, -1.0 / 9.0);
    double lo = 0.0, hi = 1.0, reach = 0.0, q_end = 0.0;
    for (int it = 0; it < 200; it++) {
        double d0 = 0.5 * (lo + hi), sum = 0.0;
        for (int k = 0; k < 20; k++) {
            double sk = -0.5 * lwe + (k + 0.5) * w, dk = d0 - sk * sk / rc;
            sum += dk > 0.0 ? c_l * w * pow(dk, 10.0 / 9.0) : 0.0;
        }
        *(sum > q ? &hi : &lo) = d0;
    }
    for (int k = 0; k < 20; k++) {
        double sk = -0.5 * lwe + (k + 0.5) * w, dk = lo - sk * sk / rc;
        if (dk > 0.0 && fabs(sk) + 0.5 * w > reach) {
            reach = fabs(sk) + 0.5 * w;
            q_end = c_l * w * pow(dk, 10.0 / 9.0);
        }
    }
    CHECK(reach < 0.5 * lwe); /* the crown leaves the ends unloaded at this load */
    double gam = 0.025 * cos(PI / 4.0) / 0.9, r_in = 0.5 * 0.025 * (1.0 - gam);
    double estar = 207e9 / (2.0 * (1.0 - 0.09)), p_end = sqrt(q_end / (w * 1e-3) * estar / (PI * r_in));
    for (int fail = 0; fail < 2; fail++) {
        synthetic_case_t u;
        roller_case(&u, fs, 1);
        u.b.roller.profile = SL_ROLLER_CROWNED;
        u.b.roller.crown_radius = rc * 1e-3;
        u.b.roller.row[0].raceway_width = 0.026; /* no play given: W - L = 1 mm; or the play 0.5 mm past the edge */
        u.b.roller.row[0].has_axial_play = fail;
        u.b.roller.row[0].axial_play = fail ? 0.026 - 2.0 * reach * 1e-3 + 0.0005 : 0.0;
        sl_ringload_history_t *h = history(11, 0, fa, 0.0, 0.0);
        sl_sizing_t s;
        CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
        const sl_check_t *c = s.roller ? find_check(&s, SL_CHECK_RACEWAY_TRUNCATION) : NULL;
        CHECK(c && !c->not_verified && c->pass == !fail);
        if (c && s.roller) {
            double e = fail ? u.b.roller.row[0].axial_play : 0.001;
            CHECK_CLOSE(s.roller->reach[0].reach, reach * 1e-3, 1e-12, 0);
            CHECK_CLOSE(s.roller->trunc_required[0], 2.0 * reach * 1e-3 + e, 1e-12, 0);
            CHECK_CLOSE(c->value, (2.0 * reach * 1e-3 + e) / 0.026, 1e-12, 0);
            CHECK_CLOSE(s.roller->reach[0].pressure, p_end, 1e-6, 0);
            if (!fail)
                printf("crossed crowned truncation: reach %.4g mm (hand %.4g) of Lwe/2 12.5, end pressure %.1f MPa "
                       "(hand %.1f)\n", s.roller->reach[0].reach * 1e3, reach, s.roller->reach[0].pressure * 1e-6,
                       p_end * 1e-6);
        }
        sl_sizing_clear(&s);
        sl_ringload_history_free(h);
    }
}

/* the run's check is the distribution at the governing sample x fs; the life is the trapezoid */
static void test_run_equals_distribution(void)
{
    synthetic_case_t u;
    double fs = 1.45;
    roller_case(&u, fs, 0);
    size_t n = 61;
    sl_ringload_history_t *h = history(n, 1, 0, 0, 0);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    CHECK(s.roller != NULL);
    if (!s.roller)
        return;
    sl_roller_model_t *m = malloc(sizeof *m);
    CHECK(m && sl_roller_model_init(m, &u.b.roller, NULL) == SL_OK);
    double best = -1.0, damage[SL_ROLLER_RACEWAYS] = {0}, prev[SL_ROLLER_RACEWAYS] = {0};
    size_t k_best = 0;
    int lift_off = 0;
    for (size_t k = 0; k < n; k++) {
        sl_raceway_load_t f = {fs * h->fa[k], fs * h->fr[k], fs * h->m[k], 0, 0}, w = {h->fa[k], h->fr[k], h->m[k], 0, 0};
        sl_roller_result_t r, rw;
        CHECK(sl_roller_solve(m, &f, NULL, &r, NULL) == SL_OK);
        CHECK(sl_roller_solve(m, &w, NULL, &rw, NULL) == SL_OK);
        double u = pow(r.p_max / 4000e6, 2.0);
        if (u > best) {
            best = u;
            k_best = k;
        }
        lift_off |= r.row[1].loaded > 0; /* the retaining row takes the negative Fa */
        sl_roller_life_t life;
        CHECK(sl_roller_life(m, &rw.disp, &life, NULL) == SL_OK);
        for (int i = 0; i < SL_ROLLER_RACEWAYS; i++) {
            double rate = isfinite(life.life[i]) ? 1.0 / (life.life[i] * 1e6) : 0.0;
            if (k > 0)
                damage[i] += 0.5 * (prev[i] + rate) * fabs(h->q[k] - h->q[k - 1]) / (2.0 * PI);
            prev[i] = rate;
        }
    }
    CHECK(lift_off);
    const sl_roller_cycle_t *rc = &s.roller->cycle[0];
    CHECK(rc->valid && rc->samples == n && rc->solved == n);
    CHECK(rc->governing.sample == k_best);
    const sl_check_t *c = find_check(&s, SL_CHECK_RACEWAY_PRESSURE);
    CHECK(c && c->at_sample && c->sample == k_best);
    sl_raceway_load_t f = {fs * h->fa[k_best], fs * h->fr[k_best], fs * h->m[k_best], 0, 0};
    sl_roller_result_t r;
    CHECK(sl_roller_solve(m, &f, NULL, &r, NULL) == SL_OK);
    if (c)
        CHECK_CLOSE(c->value, fs * r.safety_load, 1e-7, 0);
    CHECK_CLOSE(s.roller->pressure.result.p_max, r.p_max, 1e-8, 0);
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        CHECK_CLOSE(rc->damage[i], damage[i], 1e-6, 1e-30);
    /* the life over the duty: 120 cycles an hour, raceways in series by 9/8 */
    double inv = 0.0;
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        if (damage[i] > 0.0)
            inv += pow(1.0 / (120.0 * damage[i]), -9.0 / 8.0);
    CHECK_CLOSE(s.roller->l10r_hours, pow(inv, -8.0 / 9.0), 1e-6, 0);
    printf("run = distribution: governing sample %zu, safety %.4g, L10r %.4g h\n", k_best, c ? c->value : NAN,
           s.roller->l10r_hours);
    free(m);
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

/* two identical axial rows without play: the annex's rigid-ring k = 2 pi / I = 4.08499 (Harris's
 * integral, I = 1.53811 by hand), and the distribution's own k from it: straight rollers on rigid
 * rings without play, the tilt compresses a slice at radius R + s by theta (R + s) cos psi, so the
 * limit is reached at the outer slice (s_max = Lwe/2 - Lwe/40 = 13.3 mm on R = 500 mm) and the
 * moment limit falls by ((R + s_max)/R)^(10/9) on the line load: k = 4.08499 x 1.02660^(10/9) =
 * 4.2065 (hand; the slices' moment arms change M only to second order in s/R: 0.5 %) */
static void test_rigid_integral(void)
{
    synthetic_case_t u;
    roller_case(&u, 1.45, 0);
    u.b.roller.row[1].clearance = 0.0;
    u.b.roller.row[2].clearance = 0.0;
    sl_ringload_history_t *h = history(11, 0, 1e6, 0.0, 2e5);
    sl_sizing_t s;
    CHECK(h && evaluate(&u.dc, h, &u.b, &s) == SL_OK);
    if (s.roller) {
        CHECK_CLOSE(s.roller->annex_k_rigid, 4.08499, 1e-5, 0);
        CHECK_CLOSE(s.roller->annex_k_dist, 4.08499 * pow(513.3 / 500.0, 10.0 / 9.0), 0.005, 0);
        CHECK(fabs(s.roller->annex_k_dist / 4.08499 - 1.0) > 0.02); /* the outer slice shows */
        printf("rigid-ring k: 2 pi / I %.5f, the slices' %.5f\n", s.roller->annex_k_rigid, s.roller->annex_k_dist);
    }
    sl_sizing_clear(&s);
    sl_ringload_history_free(h);
}

int main(void)
{
    test_three_row_pure_axial();
    test_three_row_case_depth();
    test_three_row_hardness();
    test_crossed_pure_axial();
    test_three_row_truncation();
    test_crossed_crowned_truncation();
    test_run_equals_distribution();
    test_rigid_integral();
    return check_report("test_roller_pass");
}
