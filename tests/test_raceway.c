/* SPDX-License-Identifier: Apache-2.0 */
/* test_raceway.c — the four-point contact ball raceway (raceway.h) against outside references.
 * References, each at its test:
 *   A&S Table 17.1 (K, E of m = 0.5); Hertz/Johnson's circular contact (Contact Mechanics eq.
 *   4.22-4.23) and its axis stresses (eq. 3.46, tau1 max 0.31 p0 at 0.48 a); McEwen's line
 *   contact (tau1 max 0.300 p0 at 0.786 b, Johnson 4.49); ISO 76:2006 f0 of thrust ball
 *   bearings (standards/iso76-thrust-ball-f0.csv, 4200 MPa, f = 0.54, E 207 GPa, nu 0.3);
 *   ISO/TS 16281's contact stiffness c_p = 1.48 E/(1-nu^2) [sum K(chi)(sum rho/(chi^2
 *   E(chi)))^(1/3)]^-1.5 (N, mm; as transcribed in minzhun/ISO16281 BallBearing.py) [S];
 *   Hamrock & Brewe 1983 approximations (k = 1.0339 (Ry/Rx)^0.636, E = 1.0003 + 0.5968
 *   Rx/Ry) [S]; Harris' implicit equation of a thrust-loaded angular contact bearing
 *   Q = K A^1.5 (cos a0/cos a - 1)^1.5; Stribeck's 4.37 (zero clearance, Hertz exponent 1.5);
 *   ISO 281:2007 Table 4 fc of thrust ball bearings (standards/iso281-thrust-ball-fc.csv)
 *   for the Lundberg-Palmgren contact ratings; statics written out here for the equilibrium.
 */
#include "raceway.h"
#include "check.h"
#include "table.h"

#include <stdlib.h>

#define PI 3.14159265358979323846

extern const char sl_standard_iso76_f0[];
extern const char sl_standard_iso281_fc[];

/* an excavator-size four-point bearing: Dpw 1 m, 80 balls of 30 mm, f 0.53, 45 deg */
static sl_raceway_geometry_t slewing(int z, double clearance)
{
    sl_raceway_geometry_t g;
    memset(&g, 0, sizeof g);
    g.ball_diameter = 0.030;
    g.balls = z;
    g.pitch_diameter = 1.0;
    g.contact_angle = PI / 4.0;
    g.conformity_inner = 0.53;
    g.conformity_outer = 0.53;
    g.clearance = clearance;
    return g;
}

static void init(sl_raceway_model_t *m, const sl_raceway_geometry_t *g)
{
    sl_diag_t d;
    sl_diag_clear(&d);
    int rc = sl_raceway_model_init(m, g, &d);
    if (rc) fprintf(stderr, "init: %s\n", d.message);
    CHECK(rc == SL_OK);
}

static double uniform(unsigned long long *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static void test_elliptic(void)
{
    double k, e;
    sl_raceway_elliptic(0.0, &k, &e);
    CHECK_CLOSE(k, PI / 2, 1e-15, 0);
    CHECK_CLOSE(e, PI / 2, 1e-15, 0);
    sl_raceway_elliptic(0.5, &k, &e); /* A&S Table 17.1, m = 0.5 (modular angle 45 deg) */
    CHECK_CLOSE(k, 1.854074677301372, 1e-14, 0);
    CHECK_CLOSE(e, 1.350643881047675, 1e-14, 0);
}

static void test_hertz_circular(void)
{
    /* sphere R = 10 mm on a flat, steel both: Johnson a = (3 P R / (4 E*))^(1/3),
     * 1/E* = 2 (1 - nu^2)/E, p0 = 3P/(2 pi a^2), delta = a^2/R */
    double r = 0.010, p = 1000.0, ef = 2 * (1 - 0.09) / 207e9;
    sl_raceway_contact_t c;
    CHECK(sl_raceway_hertz(2.0 / r, 0.0, ef, &c, NULL) == SL_OK);
    double a = cbrt(3 * p * r * ef / 4);
    CHECK_CLOSE(c.kappa, 1.0, 1e-12, 0);
    CHECK_CLOSE(c.a_coef * cbrt(p), a, 1e-12, 0);
    CHECK_CLOSE(c.p_coef * cbrt(p), 3 * p / (2 * PI * a * a), 1e-12, 0);
    CHECK_CLOSE(pow(p / c.k, 2.0 / 3.0), a * a / r, 1e-12, 0);
    /* Lundberg-Palmgren at b/a = 1: tau0 = 0.21 p0 at 0.35 a (Johnson Fig. 3.9 / Harris) */
    CHECK_CLOSE(c.tau0_ratio, 0.214, 0, 0.002);
    CHECK_CLOSE(c.z0_ratio, 0.35, 0, 0.005);
    sl_diag_t d;
    CHECK(sl_raceway_hertz(2.0 / r, 1.0, ef, &c, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "F(rho)");
}

/* ISO 76: C0a = f0 Z Dw^2 sin a (N, mm), equal ball loads Q0 = C0a / (Z sin a) = f0 Dw^2,
 * at which the more stressed contact (the shaft washer, convex rolling curvature) has
 * 4200 MPa: inner sum rho = (4 - 1/f + 2g/(1-g))/Dw, F = (1/f + 2g/(1-g)) / (same), f = 0.54 */
static void test_iso76_f0(void)
{
    sl_table_t t;
    CHECK(sl_table_parse(sl_standard_iso76_f0, "f0", &t, NULL) == SL_OK);
    double dw = 0.025, ef = 2 * (1 - 0.09) / 207e9, f = 0.54;
    for (size_t i = 0; i < t.rows; i++) {
        double g = t.v[i * t.cols], f0 = t.v[i * t.cols + 1];
        double s = (4 - 1 / f + 2 * g / (1 - g)) / dw, fr = (1 / f + 2 * g / (1 - g)) / (4 - 1 / f + 2 * g / (1 - g));
        sl_raceway_contact_t c;
        CHECK(sl_raceway_hertz(s, fr, ef, &c, NULL) == SL_OK);
        double q0 = f0 * (dw * 1e3) * (dw * 1e3);
        /* f0 has 3 digits: 0.05 / 34.6 in Q, a third of it in p0 */
        CHECK_CLOSE(c.p_coef * cbrt(q0), 4200e6, 0.05 / f0 / 3 + 1e-4, 0);
    }
    sl_table_clear(&t);
}

/* ISO/TS 16281 c_p (N/mm^1.5, E in MPa, sum rho in 1/mm) of a ball between both rings */
static double iso16281_cp(const sl_raceway_model_t *m)
{
    const sl_raceway_contact_t *c[2] = {&m->inner, &m->outer};
    double sum = 0;
    for (int i = 0; i < 2; i++) {
        double k, e, chi = c[i]->kappa;
        sl_raceway_elliptic(1 - 1 / (chi * chi), &k, &e);
        sum += k * cbrt(c[i]->sum_rho * 1e-3 / (chi * chi * e));
    }
    return 1.48 * 207000.0 / (1 - 0.09) * pow(sum, -1.5);
}

/* curvature sums and differences by hand (Harris & Kotzalas; ISO/TS 16281 as transcribed):
 * inner sum = 2/Dw (2 + g/(1-g) - 1/(2f)), F = (g/(1-g) + 1/(2f)) / (2 + g/(1-g) - 1/(2f));
 * outer the same with g/(1-g) -> -g/(1+g) */
static void check_curvatures(const sl_raceway_model_t *m)
{
    const sl_raceway_geometry_t *g = &m->g;
    double dw = g->ball_diameter, gam = dw * cos(g->contact_angle) / g->pitch_diameter;
    double fi = g->conformity_inner, fo = g->conformity_outer, ti = gam / (1 - gam), to = -gam / (1 + gam);
    CHECK_CLOSE(m->inner.sum_rho, 2 / dw * (2 + ti - 0.5 / fi), 1e-13, 0);
    CHECK_CLOSE(m->inner.f_rho, (ti + 0.5 / fi) / (2 + ti - 0.5 / fi), 1e-13, 0);
    CHECK_CLOSE(m->outer.sum_rho, 2 / dw * (2 + to - 0.5 / fo), 1e-13, 0);
    CHECK_CLOSE(m->outer.f_rho, (to + 0.5 / fo) / (2 + to - 0.5 / fo), 1e-13, 0);
}

static void test_stiffness_iso16281(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(80, 0);
    init(&m, &g);
    check_curvatures(&m);
    /* 1.48 is rounded from 1.4809: 1e-3 */
    CHECK_CLOSE(m.k_pair * pow(1e-3, 1.5), iso16281_cp(&m), 1e-3, 0);
    g.conformity_inner = 0.52;
    g.conformity_outer = 0.56;
    init(&m, &g);
    check_curvatures(&m);
    CHECK_CLOSE(m.k_pair * pow(1e-3, 1.5), iso16281_cp(&m), 1e-3, 0);
}

/* Hamrock & Brewe (1983): Rx rolling, Ry transverse; R = 1/(1/Rx + 1/Ry), E' = 2/ef,
 * a = (6 k^2 E W R/(pi E'))^(1/3), b = (6 E W R/(pi k E'))^(1/3); their stated accuracy
 * is a few per cent for k and better for E */
static void test_hamrock_brewe(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(80, 0);
    init(&m, &g);
    double dw = g.ball_diameter, gam = dw * cos(g.contact_angle) / g.pitch_diameter, w = 50e3;
    double ef = 2 * (1 - 0.09) / 207e9, ep = 2 / ef;
    double rx = 0.5 * dw * (1 - gam), ry = 0.53 * dw / (2 * 0.53 - 1); /* inner ring */
    double k = 1.0339 * pow(ry / rx, 0.636), el = 1.0003 + 0.5968 * rx / ry;
    double r = 1 / (1 / rx + 1 / ry);
    double a = cbrt(6 * k * k * el * w * r / (PI * ep)), b = cbrt(6 * el * w * r / (PI * k * ep));
    CHECK_CLOSE(m.inner.sum_rho, 1 / r, 1e-12, 0);
    CHECK_CLOSE(m.inner.kappa, k, 0.03, 0);
    CHECK_CLOSE(m.inner.a_coef * cbrt(w), a, 0.02, 0);
    CHECK_CLOSE(m.inner.b_coef * cbrt(w), b, 0.02, 0);
    CHECK_CLOSE(m.inner.p_coef * cbrt(w), 3 * w / (2 * PI * a * b), 0.02, 0);
}

/* statics of the contact forces on the inner ring, each along its centre line through the
 * inner arc's centre (rho_i, +-z_i), rho_i = Dpw/2 + (f_i - 1/2) Dw cos a0 (Harris' R_i),
 * z_i = (f_i - 1/2) Dw sin a0, ball j at psi = psi_0 + 2 pi j / Z: fa, fr, m about the
 * bearing centre, from the geometry alone */
static void statics(const sl_raceway_model_t *m, const double *q1, const double *q2, const double *a1,
                    const double *a2, sl_raceway_load_t *f)
{
    memset(f, 0, sizeof *f);
    const sl_raceway_geometry_t *g = &m->g;
    double e = (g->conformity_inner - 0.5) * g->ball_diameter;
    double ri = 0.5 * g->pitch_diameter + e * cos(g->contact_angle), zi = e * sin(g->contact_angle);
    int rows = g->rows == 2 ? 2 : 1;
    for (int j = 0; j < rows * g->balls; j++) {
        double psi = g->first_ball_angle + 2 * PI * (j % g->balls) / g->balls, c = cos(psi), s = sin(psi);
        double zr = rows == 1 ? 0.0 : (j < g->balls ? 0.5 : -0.5) * g->row_distance; /* row 0 above */
        double fr1 = q1[j] * cos(a1[j]), fz1 = q1[j] * sin(a1[j]);
        double fr2 = q2[j] * cos(a2[j]), fz2 = -q2[j] * sin(a2[j]);
        f->fa += fz1 + fz2;
        f->fr += (fr1 + fr2) * c;
        f->fr_t += (fr1 + fr2) * s;
        double my = (fz1 * ri - fr1 * (zr + zi)) + (fz2 * ri - fr2 * (zr - zi)); /* r x F, arm rho_i, z_row +- z_i */
        f->m += my * c;
        f->m_t += my * s;
    }
}

static double q1[2 * SL_RACEWAY_MAX_BALLS], q2[2 * SL_RACEWAY_MAX_BALLS], a1[2 * SL_RACEWAY_MAX_BALLS],
    a2[2 * SL_RACEWAY_MAX_BALLS];

static void test_pure_axial(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(81, 0);
    init(&m, &g);
    double fa = 2e6;
    sl_raceway_load_t l = {fa, 0, 0, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    /* Harris: Q = K A^1.5 (cos a0/cos a - 1)^1.5 and Fa = Z Q sin a: bisection on a */
    double a0 = g.contact_angle, A = (0.53 + 0.53 - 1) * g.ball_diameter, lo = a0, hi = 1.5;
    for (int i = 0; i < 200; i++) {
        double a = 0.5 * (lo + hi);
        double f = g.balls * m.k_pair * pow(A, 1.5) * sin(a) * pow(cos(a0) / cos(a) - 1, 1.5);
        if (f < fa) lo = a; else hi = a;
    }
    double al = 0.5 * (lo + hi);
    CHECK_CLOSE(r.contact_angle, al, 1e-9, 0);
    CHECK_CLOSE(r.q_max, fa / (g.balls * sin(al)), 1e-9, 0);
    CHECK(r.contact_angle > a0 + 1e-3); /* the angle grows under load */
    sl_raceway_elements(&m, &r.disp, q1, q2, a1, a2);
    for (int j = 0; j < g.balls; j++) {
        CHECK_CLOSE(q1[j], r.q_max, 1e-9, 0);
        CHECK(q2[j] == 0.0);
    }
    CHECK(r.q_max_pair == 1);
    CHECK_CLOSE(r.p_max, m.inner.p_coef * cbrt(r.q_max), 1e-12, 0);
}

static void test_equilibrium_random(void)
{
    unsigned long long seed = 0x9E3779B97F4A7C15ULL;
    double clear[3] = {0.0, 0.2e-3, -0.02e-3};
    int zs[3] = {80, 97, 101};
    for (int c = 0; c < 3; c++) {
        sl_raceway_model_t m;
        sl_raceway_geometry_t g = slewing(zs[c], clear[c]);
        g.first_ball_angle = 0.3 * c;
        init(&m, &g);
        for (int k = 0; k < 30; k++) {
            sl_raceway_load_t l = {(uniform(&seed) - 0.3) * 3e6, (uniform(&seed) - 0.5) * 5e5,
                                   (uniform(&seed) - 0.5) * 2e6, 0, 0};
            if (k % 3 == 0) {
                l.fr_t = (uniform(&seed) - 0.5) * 2e5;
                l.m_t = (uniform(&seed) - 0.5) * 5e5;
            }
            sl_raceway_result_t r;
            sl_diag_t d;
            int rc = sl_raceway_solve(&m, &l, NULL, &r, &d);
            if (rc) fprintf(stderr, "solve: %s\n", d.message);
            CHECK(rc == SL_OK);
            sl_raceway_elements(&m, &r.disp, q1, q2, a1, a2);
            sl_raceway_load_t f;
            statics(&m, q1, q2, a1, a2, &f);
            double sc = fmax(fmax(fabs(l.fa), fabs(l.fr)), fmax(fabs(l.m), fabs(l.m_t)) / 0.5);
            CHECK_CLOSE(f.fa, l.fa, 0, 1e-9 * sc);
            CHECK_CLOSE(f.fr, l.fr, 0, 1e-9 * sc);
            CHECK_CLOSE(f.fr_t, l.fr_t, 0, 1e-9 * sc);
            CHECK_CLOSE(f.m, l.m, 0, 1e-9 * sc * 0.5);
            CHECK_CLOSE(f.m_t, l.m_t, 0, 1e-9 * sc * 0.5);
            CHECK(isfinite(r.q_max) && isfinite(r.p_max) && isfinite(r.contact_angle));
            double qm = fmax(q1[r.q_max_ball], q2[r.q_max_ball]), psi = g.first_ball_angle + 2 * PI * r.q_max_ball / g.balls;
            CHECK_CLOSE(r.q_max, qm, 1e-15, 0);
            CHECK_CLOSE(cos(r.q_max_psi), cos(psi), 1e-12, 1e-12);
            CHECK_CLOSE(sin(r.q_max_psi), sin(psi), 1e-12, 1e-12);
            /* warm start from a perturbed solution reaches the same */
            sl_raceway_displacement_t w = r.disp;
            w.axial *= 1.01;
            w.tilt *= 0.99;
            sl_raceway_result_t r2;
            CHECK(sl_raceway_solve(&m, &l, &w, &r2, NULL) == SL_OK);
            CHECK_CLOSE(r2.q_max, r.q_max, 1e-8, 0);
            CHECK(r2.iterations <= r.iterations + 2);
        }
    }
}

/* the tangent stiffness against central differences of the contact forces; convergence
 * from 20 random starts to one solution (the energy is convex) */
static void check_jacobian(const sl_raceway_model_t *mp, const sl_raceway_result_t *rp)
{
    const sl_raceway_model_t m = *mp;
    const sl_raceway_result_t *r = rp;
    double k[5][5];
    sl_raceway_stiffness(&m, &r->disp, k);
    double h[5] = {1e-9, 1e-9, 2e-9, 1e-9, 2e-9};
    for (int j = 0; j < 5; j++) {
        sl_raceway_displacement_t dp = r->disp, dm = r->disp;
        double *pp = &dp.axial + j, *pm = &dm.axial + j;
        *pp += h[j];
        *pm -= h[j];
        sl_raceway_load_t fp, fm;
        sl_raceway_forces(&m, &dp, &fp);
        sl_raceway_forces(&m, &dm, &fm);
        const double *a = &fp.fa, *b = &fm.fa;
        double kmax = 0;
        for (int i = 0; i < 5; i++) kmax = fmax(kmax, fabs(k[i][j]));
        for (int i = 0; i < 5; i++) CHECK_CLOSE(k[i][j], (a[i] - b[i]) / (2 * h[j]), 0, 2e-5 * kmax);
    }
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < i; j++) CHECK_CLOSE(k[i][j], k[j][i], 1e-12, 0);
}

static void test_jacobian_and_starts(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(97, 0.15e-3);
    g.first_ball_angle = 0.1;
    init(&m, &g);
    sl_raceway_load_t l = {6e5, 1.5e5, 1.5e6, 3e4, -2e5};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    check_jacobian(&m, &r);
    g.rows = 2;
    g.row_distance = 0.07;
    sl_raceway_model_t m2;
    init(&m2, &g);
    sl_raceway_result_t r2;
    CHECK(sl_raceway_solve(&m2, &l, NULL, &r2, NULL) == SL_OK);
    check_jacobian(&m2, &r2);
    unsigned long long seed = 12345;
    for (int s = 0; s < 20; s++) {
        sl_raceway_displacement_t st = {(uniform(&seed) - 0.5) * 2e-3, (uniform(&seed) - 0.5) * 2e-3,
                                        (uniform(&seed) - 0.5) * 4e-3, (uniform(&seed) - 0.5) * 2e-3,
                                        (uniform(&seed) - 0.5) * 4e-3};
        sl_raceway_result_t rs;
        CHECK(sl_raceway_solve(&m, &l, &st, &rs, NULL) == SL_OK);
        CHECK_CLOSE(rs.disp.axial, r.disp.axial, 1e-8, 0);
        CHECK_CLOSE(rs.disp.tilt, r.disp.tilt, 1e-8, 0);
        CHECK_CLOSE(rs.disp.radial, r.disp.radial, 1e-7, 0);
        CHECK_CLOSE(rs.q_max, r.q_max, 1e-9, 0);
    }
}

/* a published Hertz example (eng-tools.dev "A2 Hertz contact", Hamrock-Brewe): 6206 inner
 * ring, Dw 9.525 mm, r_i 4.89 mm, Dpw 46 mm, alpha 0, E 210 GPa, nu 0.3; R_eq 3.700 mm,
 * k 12.19, a x b = 1.368 x 0.112 mm, p0 1728 MPa.  The ball load is not printed; it is
 * Stribeck's 5 Fr / Z = 555.6 N (Fr 1000 N, Z 9), which their a, b, p0 reproduce:
 * 2 pi a b p0 / 3 = 554.5 N.  Exact Hertz against their approximation: a few per cent. */
static void test_published_hertz(void)
{
    double dw = 9.525e-3, ri = 4.89e-3, gam = dw / 46e-3, f = ri / dw;
    double s = (4 - 1 / f + 2 * gam / (1 - gam)) / dw, fr = (1 / f + 2 * gam / (1 - gam)) / (4 - 1 / f + 2 * gam / (1 - gam));
    sl_raceway_contact_t c;
    CHECK(sl_raceway_hertz(s, fr, 2 * (1 - 0.09) / 210e9, &c, NULL) == SL_OK);
    double q = 5 * 1000.0 / 9;
    CHECK_CLOSE(1 / s, 3.700e-3, 5e-4, 0);
    CHECK_CLOSE(c.kappa, 12.19, 0.03, 0);
    CHECK_CLOSE(c.a_coef * cbrt(q), 1.368e-3, 0.025, 0);
    CHECK_CLOSE(c.b_coef * cbrt(q), 0.112e-3, 0.02, 0);
    CHECK_CLOSE(c.p_coef * cbrt(q), 1728e6, 0.02, 0);
}

static void test_symmetry(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(80, 0.1e-3); /* Z divisible by 4: psi = 90 deg is a ball */
    init(&m, &g);
    sl_raceway_load_t lx = {4e5, 1e5, 1.2e6, 0, 0}, ly = {4e5, 0, 0, 1e5, 1.2e6};
    sl_raceway_result_t rx, ry;
    CHECK(sl_raceway_solve(&m, &lx, NULL, &rx, NULL) == SL_OK);
    CHECK(sl_raceway_solve(&m, &ly, NULL, &ry, NULL) == SL_OK);
    CHECK_CLOSE(ry.q_max, rx.q_max, 1e-9, 0);
    CHECK_CLOSE(ry.disp.tilt_t, rx.disp.tilt, 1e-8, 0);
    CHECK_CLOSE(ry.disp.radial_t, rx.disp.radial, 1e-8, 0);
    CHECK_CLOSE(ry.disp.tilt, 0.0, 0, 1e-9 * fabs(rx.disp.tilt));
    CHECK(ry.q_max_ball == (rx.q_max_ball + 20) % 80);
    /* mirror: -Fa, -Fr, M with psi + 180 deg... simplest: Fa -> -Fa with Fr = M = 0 swaps the pairs */
    sl_raceway_load_t lp = {1e6, 0, 0, 0, 0}, ln = {-1e6, 0, 0, 0, 0};
    sl_raceway_result_t rp, rn;
    CHECK(sl_raceway_solve(&m, &lp, NULL, &rp, NULL) == SL_OK);
    CHECK(sl_raceway_solve(&m, &ln, NULL, &rn, NULL) == SL_OK);
    CHECK_CLOSE(rn.q_max, rp.q_max, 1e-9, 0);
    CHECK_CLOSE(rn.disp.axial, -rp.disp.axial, 1e-9, 0);
    CHECK(rp.q_max_pair == 1 && rn.q_max_pair == 2);
    /* the mirror z -> -z with psi -> psi + 180 deg maps (Fa, Fr, M) to (-Fa, -Fr, M) */
    sl_raceway_load_t la = {5e5, 8e4, 1e6, 0, 0}, lb = {-5e5, -8e4, 1e6, 0, 0};
    sl_raceway_result_t ra, rb;
    CHECK(sl_raceway_solve(&m, &la, NULL, &ra, NULL) == SL_OK);
    CHECK(sl_raceway_solve(&m, &lb, NULL, &rb, NULL) == SL_OK);
    CHECK_CLOSE(rb.q_max, ra.q_max, 1e-9, 0);
    CHECK(ra.q_max_pair + rb.q_max_pair == 3);
    CHECK(rb.q_max_ball == (ra.q_max_ball + 40) % 80);
}

/* DG03's closed form assumes a linear distribution at zero clearance.  Its axial term is
 * exact at small loads; under a pure moment (or radial force) the Hertz exponent 1.5 turns
 * the 4 (2) into Stribeck's 4.37 (4.37/2): Qmax = M / (R sin a Z mean|cos|^2.5),
 * mean |cos|^2.5 = 2 Gamma(1.75) / (sqrt(pi) Gamma(2.25)) / 2 = 0.45769 */
static void test_dg03_limit(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(100, 0);
    init(&m, &g);
    sl_raceway_result_t r;
    sl_raceway_load_t la = {1e2, 0, 0, 0, 0};
    CHECK(sl_raceway_solve(&m, &la, NULL, &r, NULL) == SL_OK);
    CHECK_CLOSE(r.q_max, sl_raceway_dg03_qmax(&g, &la), 1e-3, 0);
    double jmean = tgamma(1.75) / (sqrt(PI) * tgamma(2.25));
    CHECK_CLOSE(2 / jmean, 4.37, 0, 0.001); /* Stribeck's figure */
    sl_raceway_load_t lm = {0, 0, 50.0, 0, 0};
    CHECK(sl_raceway_solve(&m, &lm, NULL, &r, NULL) == SL_OK);
    /* arms: the inner arcs' centres (rho_i, not Dpw/2) and their z offset: 0.3 % here */
    CHECK_CLOSE(r.q_max * g.balls * sin(g.contact_angle) * g.pitch_diameter / lm.m, 2 / jmean, 4e-3, 0);
    CHECK_CLOSE(r.q_max / sl_raceway_dg03_qmax(&g, &lm), 2 / jmean / 4, 4e-3, 0);
    sl_raceway_load_t lr = {0, 50.0, 0, 0, 0};
    CHECK(sl_raceway_solve(&m, &lr, NULL, &r, NULL) == SL_OK);
    CHECK_CLOSE(r.q_max * g.balls * cos(g.contact_angle) / lr.fr, 1 / jmean, 2e-3, 0);
}

static void test_lift_off(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(97, 0.3e-3);
    init(&m, &g);
    sl_raceway_load_t loads[4] = {{-3e6, 0, 0, 0, 0}, {0, 0, 2e6, 0, 0}, {-1e6, 2e5, 3e6, 0, 0}, {0, 0, 0, 0, 0}};
    for (int i = 0; i < 4; i++) {
        sl_raceway_result_t r;
        CHECK(sl_raceway_solve(&m, &loads[i], NULL, &r, NULL) == SL_OK);
        CHECK(isfinite(r.q_max) && isfinite(r.disp.axial) && isfinite(r.disp.tilt) && isfinite(r.residual));
        sl_raceway_elements(&m, &r.disp, q1, q2, a1, a2);
        int n1 = 0, n2 = 0;
        for (int j = 0; j < g.balls; j++) {
            CHECK(isfinite(q1[j]) && isfinite(q2[j]) && isfinite(a1[j]) && isfinite(a2[j]));
            n1 += q1[j] > 0;
            n2 += q2[j] > 0;
        }
        if (i == 0) CHECK(n1 == 0 && n2 == g.balls); /* uplift: pair 2 alone */
        if (i == 1) CHECK(n1 > 0 && n2 > 0 && n1 + n2 < 2 * g.balls);
        if (i == 3) CHECK(r.floating && r.q_max == 0.0 && r.q_max_pair == 0);
    }
    /* preload: at no load every contact carries; a large moment lifts one pair off */
    g = slewing(97, -0.02e-3);
    init(&m, &g);
    sl_raceway_result_t r;
    sl_raceway_load_t zero = {0, 0, 0, 0, 0}, big = {0, 0, 3e6, 0, 0};
    CHECK(sl_raceway_solve(&m, &zero, NULL, &r, NULL) == SL_OK);
    CHECK(r.loaded_contacts == 2 * g.balls);
    /* all equal: delta = -s, Q = K (-s)^1.5 */
    CHECK_CLOSE(r.q_max, m.k_pair * pow(-m.play, 1.5), 1e-9, 0);
    CHECK(sl_raceway_solve(&m, &big, NULL, &r, NULL) == SL_OK);
    CHECK(r.loaded_contacts < 2 * g.balls);
}

/* cold starts over seven decades of load (10 N .. 100 MN, every component sometimes zero),
 * with no play, 1 mm of play and preload: every solve converges, finite, in equilibrium */
static void test_cold_starts(void)
{
    double clear[3] = {0.0, 1e-3, -0.05e-3};
    unsigned long long seed = 99;
    for (int c = 0; c < 3; c++) {
        sl_raceway_model_t m;
        sl_raceway_geometry_t g = slewing(97, clear[c]);
        g.conformity_inner = 0.52;
        g.conformity_outer = 0.55;
        g.first_ball_angle = 0.2;
        init(&m, &g);
        for (int k = 0; k < 300; k++) {
            double sc = pow(10, 1 + 7 * uniform(&seed));
            sl_raceway_load_t l = {(uniform(&seed) - 0.5) * sc * (uniform(&seed) < 0.2 ? 0 : 1),
                                   (uniform(&seed) - 0.5) * sc * 0.3 * (uniform(&seed) < 0.3 ? 0 : 1),
                                   (uniform(&seed) - 0.5) * sc * (uniform(&seed) < 0.2 ? 0 : 1), 0, 0};
            sl_raceway_result_t r;
            sl_diag_t d;
            int rc = sl_raceway_solve(&m, &l, NULL, &r, &d);
            if (rc) fprintf(stderr, "cold start: %s\n", d.message);
            CHECK(rc == SL_OK);
            CHECK(r.residual <= 1e-9 && isfinite(r.q_max) && isfinite(r.disp.axial) && isfinite(r.disp.tilt));
        }
    }
}

/* the play conversion: moved radially by Pd/2 the ball at psi = 0 just touches */
static void test_clearance(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(80, 0.4e-3);
    g.contact_angle = 50 * PI / 180; /* not 45 deg: radial and axial play differ */
    init(&m, &g);
    CHECK_CLOSE(m.radial_play, 0.4e-3, 1e-12, 0);
    sl_raceway_displacement_t d = {0, 0.2e-3 * (1 - 1e-6), 0, 0, 0};
    sl_raceway_elements(&m, &d, q1, q2, a1, a2);
    CHECK(q1[0] == 0.0 && q2[0] == 0.0);
    d.radial = 0.2e-3 * (1 + 1e-6);
    sl_raceway_elements(&m, &d, q1, q2, a1, a2);
    CHECK(q1[0] > 0.0 && q2[0] > 0.0);
    g.clearance_kind = SL_RACEWAY_PLAY_AXIAL;
    init(&m, &g);
    CHECK_CLOSE(m.axial_play, 0.4e-3, 1e-12, 0);
    sl_raceway_displacement_t e = {0.2e-3 * (1 - 1e-6), 0, 0, 0, 0};
    sl_raceway_elements(&m, &e, q1, q2, a1, a2);
    CHECK(q1[5] == 0.0);
    e.axial = 0.2e-3 * (1 + 1e-6);
    sl_raceway_elements(&m, &e, q1, q2, a1, a2);
    CHECK(q1[5] > 0.0 && q2[5] == 0.0);
}

static void test_validation(void)
{
    sl_raceway_model_t m;
    sl_diag_t d;
    struct { void (*set)(sl_raceway_geometry_t *); const char *field; } cases[] = {0};
    (void)cases;
    sl_raceway_geometry_t g = slewing(80, 0);
    g.ball_diameter = -1;
    CHECK(sl_raceway_model_init(&m, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "ball-diameter");
    g = slewing(80, 0);
    g.conformity_inner = 0.5;
    CHECK(sl_raceway_model_init(&m, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "conformity-inner");
    g = slewing(2, 0);
    CHECK(sl_raceway_model_init(&m, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "balls");
    g = slewing(80, 0);
    g.contact_angle = PI / 2;
    CHECK(sl_raceway_model_init(&m, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "contact-angle");
    g = slewing(80, 0);
    g.core_yield = NAN;
    CHECK(sl_raceway_model_init(&m, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "core-strength");
    g = slewing(120, 0);
    g.ball_diameter = 0.03;
    g.pitch_diameter = 1.0;
    g.balls = 105; /* 105 x 30 mm > pi x 1 m */
    CHECK(sl_raceway_model_init(&m, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "pitch circle");
    g = slewing(80, 0);
    init(&m, &g);
    sl_raceway_load_t l = {NAN, 0, 0, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, &d) == SL_EINVAL);
    CHECK(sl_raceway_limit_moment(&m, 0, SL_RACEWAY_LIMIT_TRUNCATION, &l.m, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "edge-angle");
}

/* the end points of the limiting diagram a second way */
static void test_limit_diagram(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(80, 0);
    init(&m, &g);
    sl_diag_t d;
    double fa_lim, m_lim;
    CHECK(sl_raceway_limit_axial(&m, SL_RACEWAY_LIMIT_PRESSURE, &fa_lim, &d) == SL_OK);
    /* M = 0: Q at 4200 MPa from p0 = c Q^(1/3); the angle from Harris' implicit equation:
     * cos a = cos a0 / (1 + (Q/K)^(2/3) / A); Fa = Z Q sin a */
    double ql = pow(4200e6 / m.inner.p_coef, 3);
    double al = acos(cos(g.contact_angle) / (1 + pow(ql / m.k_pair, 2.0 / 3.0) / m.a_contact));
    CHECK_CLOSE(fa_lim, g.balls * ql * sin(al), 1e-8, 0);
    CHECK(al > 50 * PI / 180); /* the "52-58 deg at the pressure limit" */
    CHECK(sl_raceway_limit_moment(&m, fa_lim * 1.001, SL_RACEWAY_LIMIT_PRESSURE, &m_lim, &d) == SL_OK);
    CHECK(m_lim == 0.0);
    /* Fa = 0: by symmetry (Z even) only the tilt moves; bisection on the tilt until the most
     * loaded contact reaches Q at 4200 MPa, then the moment by statics */
    CHECK(sl_raceway_limit_moment(&m, 0.0, SL_RACEWAY_LIMIT_PRESSURE, &m_lim, &d) == SL_OK);
    double lo = 0, hi = 0.05;
    for (int i = 0; i < 200; i++) {
        double th = 0.5 * (lo + hi), qm = 0;
        sl_raceway_displacement_t dd = {0, 0, th, 0, 0};
        sl_raceway_elements(&m, &dd, q1, q2, a1, a2);
        for (int j = 0; j < g.balls; j++) qm = fmax(qm, fmax(q1[j], q2[j]));
        if (qm < ql) lo = th; else hi = th;
    }
    sl_raceway_displacement_t dd = {0, 0, 0.5 * (lo + hi), 0, 0};
    sl_raceway_elements(&m, &dd, q1, q2, a1, a2);
    sl_raceway_load_t f;
    statics(&m, q1, q2, a1, a2, &f);
    CHECK_CLOSE(m_lim, f.m, 1e-7, 0);
    CHECK_CLOSE(f.fa, 0.0, 0, 1e-6 * fa_lim);
    /* inside: at (Fa, M_lim(Fa)) p_max is the limit */
    CHECK(sl_raceway_limit_moment(&m, 0.4 * fa_lim, SL_RACEWAY_LIMIT_PRESSURE, &m_lim, &d) == SL_OK);
    sl_raceway_load_t l = {0.4 * fa_lim, 0, m_lim, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    CHECK_CLOSE(r.p_max, 4200e6, 1e-9, 0);
    CHECK_CLOSE(r.safety_load, 1.0, 1e-8, 0);
    /* truncation: edge 70 deg on both rings; at the limit the ellipse ends at the edge */
    g.edge_angle_inner = g.edge_angle_outer = 70 * PI / 180;
    init(&m, &g);
    CHECK(sl_raceway_limit_moment(&m, 0.2 * fa_lim, SL_RACEWAY_LIMIT_TRUNCATION, &m_lim, &d) == SL_OK);
    CHECK(m_lim > 0);
    l.fa = 0.2 * fa_lim;
    l.m = m_lim * 0.999;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    CHECK(!r.truncated);
    l.m = m_lim * 1.001;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    CHECK(r.truncated && r.truncation > 0);
    /* the edge by hand: alpha + asin(2a/Dw) = edge at the truncating contact */
    sl_raceway_elements(&m, &r.disp, q1, q2, a1, a2);
    int j = r.truncation_ball;
    double q = r.truncation_pair == 1 ? q1[j] : q2[j], al2 = r.truncation_pair == 1 ? a1[j] : a2[j];
    const sl_raceway_contact_t *c = r.truncation_outer ? &m.outer : &m.inner;
    double ex = (al2 + asin(2 * c->a_coef * cbrt(q) / g.ball_diameter) - g.edge_angle_inner) * 0.5 * g.ball_diameter;
    CHECK_CLOSE(r.truncation, ex, 1e-9, 0);
}

/* The edge reach of a solve (result.reach, found with the truncation scan's bounds) against a
 * brute force over every contact from the element loads: max over the loaded contacts and the
 * rings with an edge of (alpha + asin(2 a_coef Q^(1/3) / Dw)) / edge (the definition, raceway.h).
 * Random combined loads, tilts past the reversal and lift-off, edges unequal on the two rings,
 * one and two rows. */
static void test_reach_brute_force(void)
{
    unsigned long long seed = 0x9E3779B97F4A7C15ULL;
    for (int trial = 0; trial < 300; trial++) {
        sl_raceway_geometry_t g = slewing(60 + (int)(40 * uniform(&seed)), 0.2e-3 * uniform(&seed));
        g.edge_angle_inner = (60.0 + 20.0 * uniform(&seed)) * PI / 180.0;
        g.edge_angle_outer = trial % 3 == 0 ? 0.0 : (60.0 + 20.0 * uniform(&seed)) * PI / 180.0;
        if (trial % 4 == 1) {
            g.rows = 2;
            g.row_distance = 0.06;
        }
        sl_raceway_model_t m;
        init(&m, &g);
        sl_raceway_load_t l = {(uniform(&seed) - 0.3) * 2e6, uniform(&seed) * 2e5, uniform(&seed) * 1.5e6,
                               (uniform(&seed) - 0.5) * 1e5, (uniform(&seed) - 0.5) * 5e5};
        sl_raceway_result_t r;
        if (sl_raceway_solve(&m, &l, NULL, &r, NULL) != SL_OK)
            continue;
        sl_raceway_elements(&m, &r.disp, q1, q2, a1, a2);
        double edge[2] = {g.edge_angle_inner, g.edge_angle_outer}, coef[2] = {m.inner.a_coef, m.outer.a_coef};
        double best = 0.0;
        for (int j = 0; j < m.rows * g.balls; j++)
            for (int pair = 0; pair < 2; pair++) {
                double q = pair == 0 ? q1[j] : q2[j], alpha = pair == 0 ? a1[j] : a2[j];
                for (int ring = 0; q > 0.0 && ring < 2; ring++)
                    if (edge[ring] > 0.0)
                        best = fmax(best, (alpha + asin(fmin(1.0, 2.0 * coef[ring] * cbrt(q) / g.ball_diameter))) /
                                              edge[ring]);
            }
        CHECK(r.reach == best);
    }
}

/* Issue 23: the element-load life against ISO 281's closed form at a pure axial 500 kN on the
 * 1250 mm ring (97 balls of 35 mm at 45 deg, conformity 0.53, no play).  ISO 281 6.1 eq. (19)
 * (Dw > 25.4 mm): Ca = 3.647 b_m fc (cos a)^0.7 tan a Z^(2/3) Dw^1.4 with b_m = 1.3 (Table 1) and
 * fc at gamma = 35 cos 45 / 1250 = 0.0197990 from standards/iso281-thrust-ball-fc.csv by linear
 * interpolation, 42.1 + 0.97990 (51.7 - 42.1) = 51.5070: Ca = 586.94 kN, L10 = (Ca/Fa)^3 =
 * 1.6176 10^6 rev.  The contact ratings from the geometry alone (Lundberg-Palmgren, no b_m, no
 * reduction lambda eta = 0.9 (1 - sin(a)/3), Dw^1.8 also above 25.4 mm, f 0.53 where Table 4 has
 * 0.535) gave L10r = 4.294 10^6 rev, 2.655 x the closed form: 3.072 (1/(lambda eta))^3 x 0.455
 * (1/b_m^3) x 1.469 ((Dw/25.4)^1.2) x 1.195 (conformity) x 1.078 (loaded angle) x 1.003 (Table 4's
 * rounding).  With the ratings from Ca (ISO/TS 16281, sl_raceway_model_rate) every factor of the
 * rating is Ca's, and all balls carry Q = Fa / (Z sin a'), so L10r = (Ca sin a' / (Fa sin a))^3
 * exactly (to 1e-9: rounding only): the one difference left is the loaded contact angle a'
 * (46.47 deg here: +7.8 %), which the closed form cannot know and ISO/TS 16281 takes. */
static void test_life_from_ca(void)
{
    sl_raceway_geometry_t g = slewing(97, 0);
    g.pitch_diameter = 1.25;
    g.ball_diameter = 0.035;
    sl_raceway_model_t m;
    init(&m, &g);
    double gam = 35 * cos(PI / 4) / 1250, fc = 42.1 + (gam - 0.01) / 0.01 * (51.7 - 42.1);
    CHECK_CLOSE(fc, 51.5070, 0, 5e-5);
    double ca = 3.647 * 1.3 * fc * pow(cos(PI / 4), 0.7) * tan(PI / 4) * pow(97, 2.0 / 3.0) * pow(35, 1.4);
    CHECK_CLOSE(ca, 586.94e3, 0, 10.0);
    sl_raceway_load_t l = {5e5, 0, 0, 0, 0};
    sl_raceway_result_t r;
    sl_raceway_life_t life;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    CHECK(sl_raceway_life(&m, &r.disp, &life, NULL) == SL_OK);
    double closed = pow(ca / 5e5, 3.0);
    CHECK_CLOSE(closed, 1.6176, 1e-4, 0);
    CHECK_CLOSE(life.l10r / closed, 2.655, 1e-3, 0); /* the geometry's ratings: the factors above */
    CHECK(sl_raceway_model_rate(&m, ca, NULL) == SL_OK);
    CHECK(sl_raceway_life(&m, &r.disp, &life, NULL) == SL_OK);
    double a1 = r.contact_angle; /* every ball alike: the loaded angle of each */
    CHECK_CLOSE(a1 * 180 / PI, 46.47, 0, 0.01);
    CHECK_CLOSE(life.l10r, pow(ca * sin(a1) / (5e5 * sin(PI / 4)), 3.0), 1e-9, 0);
    CHECK_CLOSE(life.l10r / closed, 1.0778, 1e-4, 0);
    /* the raceways' ratio stays Lundberg-Palmgren's, and Ca = Z sin a [Qci^(-10/3) + Qce^(-10/3)]^(-0.3) */
    CHECK_CLOSE(97 * sin(PI / 4) * pow(pow(life.qc[0], -10.0 / 3.0) + pow(life.qc[2], -10.0 / 3.0), -0.3), ca, 1e-12, 0);
    CHECK(sl_raceway_model_rate(&m, 0.0, NULL) == SL_EINVAL);
}

/* ISO 281 Table 4: Ca = fc (cos a)^0.7 tan a Z^(2/3) Dw^1.8 (N, mm), fc including the
 * reduction lambda eta = 0.9 (1 - sin(a)/3) (ISO/TR 1281-1; test_bearing.c's closed form)
 * and f = 0.535.  Lundberg-Palmgren: all balls equal Q, both pair-1 raceways at Qe = Q:
 * L = [(Qci/Q)^(-10/3) + (Qce/Q)^(-10/3)]^(-0.9); Ca,LP = Z Q sin(a) at L = 1 */
static void test_life_iso281(void)
{
    sl_table_t t;
    CHECK(sl_table_parse(sl_standard_iso281_fc, "fc", &t, NULL) == SL_OK);
    double dpw = 0.5, dw = 0.025; /* gamma = 0.0354 at 45 deg */
    sl_raceway_geometry_t g = slewing(50, 0);
    g.pitch_diameter = dpw;
    g.ball_diameter = dw;
    g.conformity_inner = g.conformity_outer = 0.535;
    sl_raceway_model_t m;
    init(&m, &g);
    double gam = dw * cos(g.contact_angle) / dpw;
    /* fc at gamma by linear interpolation in the table's 45 deg column */
    double fc = NAN;
    for (size_t i = 0; i + 1 < t.rows; i++) {
        double g0 = t.v[i * t.cols], g1 = t.v[(i + 1) * t.cols];
        if (gam >= g0 && gam <= g1)
            fc = t.v[i * t.cols + 1] + (gam - g0) / (g1 - g0) * (t.v[(i + 1) * t.cols + 1] - t.v[i * t.cols + 1]);
    }
    sl_table_clear(&t);
    CHECK(isfinite(fc));
    double lam_eta = 0.9 * (1 - sin(g.contact_angle) / 3);
    double ca_lp = fc / lam_eta * pow(cos(g.contact_angle), 0.7) * tan(g.contact_angle) * pow(50, 2.0 / 3.0) *
                   pow(dw * 1e3, 1.8);
    sl_raceway_load_t l = {1e5, 0, 0, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    sl_raceway_life_t life;
    CHECK(sl_raceway_life(&m, &r.disp, &life, NULL) == SL_OK);
    /* the table's interpolation and rounding (0.05 in fc of ~60) */
    CHECK_CLOSE(life.l10r, pow(ca_lp / (g.balls * r.q_max * sin(g.contact_angle)), 3), 3 * 0.003, 0);
    CHECK(life.life[1] == HUGE_VAL && life.life[3] == HUGE_VAL);
    /* Qc by hand (ISO/TR 1281-1, Lundberg-Palmgren; N, mm): inner
     * 98.0665 (2f/(2f-1))^0.41 (1-g)^1.39 (1+g)^(-1/3) (g/cos a)^0.3 Dw^1.8 Z^(-1/3), outer
     * with g -> -g; gamma = 25 cos 45 / 500 = 0.0353553, f = 0.535, Dw = 25, Z = 50 */
    double g0 = 25 * cos(PI / 4) / 500, base = 98.0665 * pow(1.07 / 0.07, 0.41) * pow(g0 / cos(PI / 4), 0.3) *
                                           pow(25, 1.8) / cbrt(50);
    CHECK_CLOSE(life.qc[0], base * pow(1 - g0, 1.39) / cbrt(1 + g0), 1e-12, 0);
    CHECK_CLOSE(life.qc[2], base * pow(1 + g0, 1.39) / cbrt(1 - g0), 1e-12, 0);
    CHECK(life.qc[0] < life.qc[2]); /* the inner contact is the weaker */
    /* the rotating ring: under a moment the stationary ring's 10/3 mean exceeds the cube mean */
    sl_raceway_load_t lm = {0, 0, 2e5, 0, 0};
    CHECK(sl_raceway_solve(&m, &lm, NULL, &r, NULL) == SL_OK);
    CHECK(sl_raceway_life(&m, &r.disp, &life, NULL) == SL_OK);
    sl_raceway_elements(&m, &r.disp, q1, q2, a1, a2);
    double s3 = 0, s10 = 0;
    for (int j = 0; j < g.balls; j++) {
        s3 += pow(q1[j], 3);
        s10 += pow(q1[j], 10.0 / 3.0);
    }
    CHECK_CLOSE(life.qe[0], cbrt(s3 / g.balls), 1e-12, 0);             /* inner rotates */
    CHECK_CLOSE(life.qe[2], pow(s10 / g.balls, 0.3), 1e-12, 0);        /* outer stands */
    CHECK(life.qe[2] > life.qe[0]);
    double inv = 0;
    for (int k = 0; k < 4; k++) inv += pow(pow(life.qc[k] / life.qe[k], 3), -10.0 / 9.0);
    CHECK_CLOSE(life.l10r, pow(inv, -0.9), 1e-12, 0);
}

/* axis shear: Johnson eq. 3.46 for a circular contact; McEwen's line contact for b/a -> 0 */
static void test_axis_shear(void)
{
    double nu = 0.3, a = 1e-3, p0 = 1e9;
    for (int i = 1; i <= 6; i++) {
        double z = 0.25 * i * a, za = z / a;
        double sz = -1 / (1 + za * za);
        double sr = -(1 + nu) * (1 - za * atan(1 / za)) + 0.5 / (1 + za * za);
        CHECK_CLOSE(sl_raceway_axis_shear(p0, a, a, nu, z), 0.5 * fabs(sr - sz) * p0, 2e-4, 0);
    }
    CHECK_CLOSE(sl_raceway_axis_shear(p0, a, a, nu, 0.48 * a), 0.31 * p0, 0, 0.005 * p0);
    double b = a / 200; /* the ellipse tends to the line contact slowly: 0.304 p0 at b/a = 0.02 */
    CHECK_CLOSE(sl_raceway_axis_shear(p0, a, b, nu, 0.786 * b), 0.300 * p0, 0.005, 0);
}

static void test_case_check(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(80, 0);
    g.core_yield = 600e6;
    g.case_depth = 3e-3;
    init(&m, &g);
    sl_raceway_load_t l = {3e6, 0, 0, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    sl_raceway_case_t c;
    CHECK(sl_raceway_case_check(&m, &r, &c, NULL) == SL_OK);
    /* the shear at the required depth is the core's Tresca yield, the maximum lies above */
    CHECK_CLOSE(sl_raceway_axis_shear(r.p_max, r.a, r.b, 0.3, c.required_depth), 300e6, 1e-6, 0);
    CHECK(c.z_tau_max < c.required_depth);
    CHECK(c.tau_max > 0.29 * r.p_max && c.tau_max < 0.32 * r.p_max);
    CHECK(c.ok == (3e-3 >= c.required_depth));
}

/* eight-point: two identical four-point rows 60 mm apart.  Pure axial: both rows carry
 * Fa/2, each as the single row at Fa/2 (Harris' implicit equation per row); the life of the
 * eight raceways is 2^(-0.9) that of one row's four (Lundberg-Palmgren summation); random
 * loads in equilibrium by the statics with the rows' planes at +-30 mm */
static void test_two_rows(void)
{
    sl_raceway_model_t m1, m2;
    sl_raceway_geometry_t g = slewing(81, 0);
    init(&m1, &g);
    g.rows = 2;
    g.row_distance = 0.060;
    init(&m2, &g);
    sl_raceway_load_t l2 = {2e6, 0, 0, 0, 0}, l1 = {1e6, 0, 0, 0, 0};
    sl_raceway_result_t r1, r2;
    CHECK(sl_raceway_solve(&m1, &l1, NULL, &r1, NULL) == SL_OK);
    CHECK(sl_raceway_solve(&m2, &l2, NULL, &r2, NULL) == SL_OK);
    CHECK_CLOSE(r2.q_max, r1.q_max, 1e-9, 0);
    CHECK_CLOSE(r2.contact_angle, r1.contact_angle, 1e-9, 0);
    sl_raceway_elements(&m2, &r2.disp, q1, q2, a1, a2);
    for (int j = 0; j < 2 * g.balls; j++) CHECK_CLOSE(q1[j], r1.q_max, 1e-9, 0);
    sl_raceway_life_t life1, life2;
    CHECK(sl_raceway_life(&m1, &r1.disp, &life1, NULL) == SL_OK);
    CHECK(sl_raceway_life(&m2, &r2.disp, &life2, NULL) == SL_OK);
    CHECK_CLOSE(life2.l10r, pow(2.0, -0.9) * life1.l10r, 1e-9, 0);
    CHECK(life1.life[4] == HUGE_VAL && life1.qc[4] == 0.0);
    unsigned long long seed = 777;
    for (int k = 0; k < 20; k++) {
        sl_raceway_load_t l = {(uniform(&seed) - 0.3) * 4e6, (uniform(&seed) - 0.5) * 6e5,
                               (uniform(&seed) - 0.5) * 3e6, (uniform(&seed) - 0.5) * 1e5, 0};
        sl_raceway_result_t r;
        CHECK(sl_raceway_solve(&m2, &l, NULL, &r, NULL) == SL_OK);
        sl_raceway_elements(&m2, &r.disp, q1, q2, a1, a2);
        sl_raceway_load_t f;
        statics(&m2, q1, q2, a1, a2, &f);
        double sc = fmax(fmax(fabs(l.fa), fabs(l.fr)), fabs(l.m) / 0.5);
        CHECK_CLOSE(f.fa, l.fa, 0, 1e-9 * sc);
        CHECK_CLOSE(f.fr, l.fr, 0, 1e-9 * sc);
        CHECK_CLOSE(f.fr_t, l.fr_t, 0, 1e-9 * sc);
        CHECK_CLOSE(f.m, l.m, 0, 1e-9 * sc * 0.5);
        CHECK_CLOSE(f.m_t, 0.0, 0, 1e-9 * sc * 0.5);
        int row = r.q_max_ball / g.balls;
        CHECK(row == 0 || row == 1);
        CHECK_CLOSE(r.q_max, fmax(q1[r.q_max_ball], q2[r.q_max_ball]), 1e-15, 0);
    }
    /* kinematics by hand: tilt theta about the load plane's axis moves the inner arc's centre
     * of row 0 (z = +30 mm), pair 1 (z_i above it), at psi = 0 by dz = rho_i theta,
     * drho = -(30 mm + z_i) theta; delta = |(A cos a + drho, A sin a + dz)| - A */
    double th = 2e-4, e = (0.53 - 0.5) * g.ball_diameter, A = 0.06 * g.ball_diameter;
    double rho_i = 0.5 + e * cos(PI / 4), zi = e * sin(PI / 4);
    g.row_distance = 0.060;
    init(&m2, &g);
    sl_raceway_displacement_t dd = {0, 0, th, 0, 0};
    sl_raceway_elements(&m2, &dd, q1, q2, a1, a2);
    double dz0 = A * sin(PI / 4) + rho_i * th, dr0 = A * cos(PI / 4) - (0.030 + zi) * th;
    double dl = sqrt(dz0 * dz0 + dr0 * dr0) - A;
    CHECK_CLOSE(q1[0], m2.k_pair * pow(dl, 1.5), 1e-9, 0);
    CHECK_CLOSE(a1[0], atan2(dz0, dr0), 1e-12, 0);
    double dz1 = A * sin(PI / 4) + rho_i * th, dr1 = A * cos(PI / 4) - (-0.030 + zi) * th; /* row 1 */
    CHECK_CLOSE(q1[g.balls], m2.k_pair * pow(sqrt(dz1 * dz1 + dr1 * dr1) - A, 1.5), 1e-9, 0);
    sl_diag_t d;
    g.row_distance = 0.02;
    CHECK(sl_raceway_model_init(&m2, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "row-distance");
    g.rows = 3;
    CHECK(sl_raceway_model_init(&m2, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "rows");
}

/* The hardness of the raceway, by hand (NREL DG03, Harris, Rumbarger, Butterfield 2009: the
 * capacities' basis is through-hardened 58 HRC; below it the dynamic capacity x (HRC/58)^3.6,
 * the static x (HRC/58)^2, so the point contact's permissible pressure, Q ~ p^3, x
 * (HRC/58)^(2/3)).  At 45 HRC: r = 45/58 = 0.7758621;
 *   f_s = r^2 = 0.6019620, p_limit = 4200 MPa r^(2/3) = 4200 * 0.8443510 = 3546.274 MPa;
 *   f_H = r^3.6 = 0.4010738: the contact ratings Qc x f_H, the life from the element loads
 *   (~ Qc^3) x f_H^3 = 0.0645168; the pressure safety x 0.8443510, the load safety x f_s.
 * 446.0909 HV is 45 HRC by HV = (223 HRC + 14500) / (100 - HRC) (Schlecht 2010): the same.
 * 58 and 62 HRC change nothing; 39 HRC is refused (the factor's range: at least 40 HRC). */
static void test_hardness(void)
{
    sl_raceway_geometry_t g = slewing(80, 0);
    sl_raceway_model_t hard, soft, vick;
    g.hardness = 58.0;
    g.hardness_scale = SL_RACEWAY_HRC;
    init(&hard, &g);
    CHECK_CLOSE(hard.p_limit, 4200e6, 0, 0);
    g.hardness = 62.0;
    sl_raceway_model_t harder;
    init(&harder, &g);
    CHECK_CLOSE(harder.p_limit, 4200e6, 0, 0);
    CHECK_CLOSE(harder.rating[0], hard.rating[0], 0, 0);
    g.hardness = 45.0;
    init(&soft, &g);
    CHECK_CLOSE(soft.p_limit, 3546.274e6, 1e-6, 0);
    CHECK_CLOSE(soft.hardness.static_capacity, 0.6019620, 1e-6, 0);
    CHECK_CLOSE(soft.rating[0] / hard.rating[0], 0.4010738, 1e-6, 0);
    CHECK_CLOSE(soft.rating[1] / hard.rating[1], 0.4010738, 1e-6, 0);
    g.hardness = 446.09090909090907;
    g.hardness_scale = SL_RACEWAY_HV;
    init(&vick, &g);
    CHECK_CLOSE(vick.p_limit, soft.p_limit, 1e-12, 0);
    sl_raceway_load_t l = {1e6, 0, 5e5, 0, 0};
    sl_raceway_result_t rh, rs;
    CHECK(sl_raceway_solve(&hard, &l, NULL, &rh, NULL) == SL_OK);
    CHECK(sl_raceway_solve(&soft, &l, NULL, &rs, NULL) == SL_OK);
    CHECK_CLOSE(rs.p_max, rh.p_max, 1e-12, 0); /* the same contact, a lower limit */
    CHECK_CLOSE(rs.safety_pressure / rh.safety_pressure, 0.8443510, 1e-6, 0);
    CHECK_CLOSE(rs.safety_load / rh.safety_load, 0.6019620, 1e-6, 0);
    sl_raceway_life_t lh, ls;
    CHECK(sl_raceway_life(&hard, &rh.disp, &lh, NULL) == SL_OK);
    CHECK(sl_raceway_life(&soft, &rs.disp, &ls, NULL) == SL_OK);
    CHECK_CLOSE(ls.l10r / lh.l10r, 0.0645168, 1e-5, 0);
    g.hardness = 39.0;
    g.hardness_scale = SL_RACEWAY_HRC;
    sl_diag_t d;
    sl_diag_clear(&d);
    CHECK(sl_raceway_model_init(&soft, &g, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "at least 40 HRC");
}

/* loads near zero (issue 23: 1e-10 N and 1e-6 N did not converge, the run stopped).  Without
 * play a pure axial load Fa loads every ball alike: Q = Fa / (Z sin a), and as Fa -> 0 the
 * contact angle tends to the nominal a0 (Harris' Q = K A^1.5 (cos a0/cos a - 1)^1.5: a - a0 is
 * of order (Q/K)^(2/3) / A); Hertz p0 = p_coef Q^(1/3).  With play, once the elastic approach
 * is far below it, the ring sits on the play's geometry and the contact loads are linear in
 * the load: Q(1e-10 F) = 1e-4 Q(1e-6 F) for any direction F.  Below what the centre distance
 * resolves (1e-20 N here) no contact is loaded: p_max 0, the safety infinite. */
static void test_near_zero(void)
{
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(81, 0);
    init(&m, &g);
    double fa[2] = {1e-6, 1e-10}, tol[2] = {1e-5, 1e-2}; /* the approach resolved to 8 ulps of A */
    for (int i = 0; i < 2; i++) {
        sl_raceway_load_t l = {fa[i], 0, 0, 0, 0};
        sl_raceway_result_t r;
        sl_diag_t d;
        CHECK(sl_raceway_solve(&m, &l, NULL, &r, &d) == SL_OK);
        CHECK_CLOSE(r.q_max, fa[i] / (g.balls * sin(g.contact_angle)), tol[i], 0);
        CHECK_CLOSE(r.contact_angle, g.contact_angle, 1e-6, 0);
        CHECK_CLOSE(r.p_max, m.inner.p_coef * cbrt(r.q_max), 1e-12, 0);
        CHECK(r.loaded_contacts == g.balls && isfinite(r.safety_load) && r.safety_load > 1e12);
    }
    g = slewing(97, 0.1e-3);
    init(&m, &g);
    sl_raceway_load_t dirs[4] = {{1, 0, 0, 0, 0}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}, {1, 1, 1, 0, 0}};
    for (int i = 0; i < 4; i++) {
        sl_raceway_result_t big, small;
        sl_raceway_load_t lb = dirs[i], ls = dirs[i];
        lb.fa *= 1e-6; lb.fr *= 1e-6; lb.m *= 1e-6;
        ls.fa *= 1e-10; ls.fr *= 1e-10; ls.m *= 1e-10;
        CHECK(sl_raceway_solve(&m, &lb, NULL, &big, NULL) == SL_OK);
        CHECK(sl_raceway_solve(&m, &ls, NULL, &small, NULL) == SL_OK);
        CHECK_CLOSE(small.q_max, 1e-4 * big.q_max, 1e-2, 0);
    }
    sl_raceway_load_t tiny = {1e-20, 0, 0, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &tiny, NULL, &r, NULL) == SL_OK);
    CHECK(r.loaded_contacts == 0 && r.q_max == 0.0 && r.p_max == 0.0 && isinf(r.safety_load));
}


/* the tie rule of the most loaded contact (raceway.h sl_raceway_tie_before), its expectations the rule
 * as raceway.h states it, by hand: nearest the pressed side, then the positive side, then the first */
static int nearest_ball(double first, int z)
{
    int best = 0; /* the ball of the smallest |psi| in (-pi, pi], psi_j = first + 2 pi j / z, by hand */
    double best_abs = HUGE_VAL;
    for (int j = 0; j < z; j++) {
        double a = fmod(first + 2 * PI * j / z, 2 * PI);
        if (a > PI) a -= 2 * PI;
        if (fabs(a) < best_abs - 1e-12) best_abs = fabs(a), best = j;
    }
    return best;
}

static void test_tie_rule(void)
{
    CHECK(sl_raceway_tie_before(0.1, 0.2) == 1 && sl_raceway_tie_before(0.2, 0.1) == 0);
    CHECK(sl_raceway_tie_before(0.1, -0.1) == 1 && sl_raceway_tie_before(-0.1, 0.1) == 0); /* mirror: positive */
    CHECK(sl_raceway_tie_before(-0.1 + 1e-12, 0.1) == 0);       /* mirror to rounding: still the positive one */
    CHECK(sl_raceway_tie_before(2 * PI - 0.1, 0.1) == 0);       /* 2 pi - 0.1 is -0.1 */
    CHECK(sl_raceway_tie_before(0.1, 0.1 + 2 * PI) == 0);       /* the same angle: the first stays */
    CHECK(sl_raceway_tie_before(3.0, -3.0) == 1 && sl_raceway_tie_before(-0.05, 3.0) == 1);
    /* a pure axial load loads every ball alike (test_pure_axial): the ball nearest psi = 0 is named */
    sl_raceway_model_t m;
    sl_raceway_geometry_t g = slewing(81, 0);
    g.first_ball_angle = 0.3;
    init(&m, &g);
    sl_raceway_load_t l = {2e6, 0, 0, 0, 0};
    sl_raceway_result_t r;
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK);
    CHECK(nearest_ball(0.3, 81) == 77 && r.q_max_ball == 77 && r.q_max_pair == 1); /* psi = 0.3 - 8 pi / 81 */
    CHECK_CLOSE(r.q_max_psi, 0.3 - 8 * PI / 81, 1e-12, 1e-12);
    /* half a pitch off: balls 0 and 80 at +-pi / 81 are mirror images under a moment; the positive one */
    g.first_ball_angle = PI / 81;
    init(&m, &g);
    sl_raceway_load_t lm = {1e6, 0, 2e5, 0, 0}; /* the thrust keeps pair 1 the most loaded, at psi = 0 */
    CHECK(sl_raceway_solve(&m, &lm, NULL, &r, NULL) == SL_OK);
    CHECK(r.q_max_ball == 0 && r.q_max_pair == 1 && r.q_max_psi > 0.0);
    CHECK(sl_raceway_solve(&m, &l, NULL, &r, NULL) == SL_OK); /* and every ball alike */
    CHECK(r.q_max_ball == 0);
}

int main(void)
{
    test_hardness();
    test_elliptic();
    test_hertz_circular();
    test_iso76_f0();
    test_stiffness_iso16281();
    test_hamrock_brewe();
    test_pure_axial();
    test_equilibrium_random();
    test_jacobian_and_starts();
    test_published_hertz();
    test_symmetry();
    test_dg03_limit();
    test_lift_off();
    test_clearance();
    test_cold_starts();
    test_validation();
    test_limit_diagram();
    test_life_iso281();
    test_life_from_ca();
    test_reach_brute_force();
    test_axis_shear();
    test_case_check();
    test_two_rows();
    test_near_zero();
    test_tie_rule();
    return check_report("test_raceway");
}
