/* SPDX-License-Identifier: Apache-2.0 */
/* test_ring.c — flexible rings and their structures (ring.h) against outside references:
 *   Roark's Formulas for Stress and Strain (7th ed.) table 10.7 case 4: the torsion constant of
 *   a square, J = 0.1406 a^4 (its tabulated value);
 *   Hetenyi, Beams on Elastic Foundation (1946): the infinite beam under a point load,
 *   w(x) = P beta / (2 k) e^(-beta x) (cos beta x + sin beta x), beta = (k / (4 EI))^(1/4), which a
 *   ring of large radius against its characteristic length 1/beta must approach;
 *   statics written out here: a rigid ring on a uniform Winkler foundation under a point load P
 *   sinks by P / (2 pi R k) and tilts by P / (pi k R^2) (moment P R against pi k R^3);
 *   the rigid-ring solution of raceway.c (its own tests hold it to Harris, Stribeck) as the
 *   limit of a stiff structure;
 *   the first-order perturbation of a ring on a foundation k0 (1 + eps cos 2 theta) under a
 *   uniform axial ball load, solved by hand here: the balls' load harmonic Q2/Q0 =
 *   s eps / (k0 + k2 + s), s the balls' axial bed stiffness per unit length, k2 the ring's;
 *   tests/fe/brick.mtx, a .mtx CalculiX 2.20 wrote (tests/fe/brick.inp): its printed entries;
 *   the same for a face waviness A cos 2 theta: Q2 = s k0/(k0 + k2) A / (1 + s/(k0 + k2)) 2 pi R / (Z sin a);
 *   the structure's frame by hand: lambda of a moment pressing beta from the boom at q1 written out
 *   (the pressed side at 90 deg + beta + q1 in Oxyz), a sector on the undercarriage centred under
 *   the pressed side at q1 = (its angle - beta), mirror symmetry about it; turning structure and
 *   moment alike changes nothing (to 1e-9), a structure on the upper carriage not q1;
 *   Roark's Formulas for Stress and Strain (the circular rings' table, case 1) and Castigliano's
 *   closed forms: a thin ring pinched by two opposite loads P, the loaded diameter -0.1488 P R^3/(EI)
 *   (pi/4 - 2/pi), the other +0.1366 P R^3/(EI) (2/pi - 1/2);
 *   the statics of a bolted flange: pure Fa on a uniform structure gives every bolt Fa / n_b; a ring
 *   stiff against its structure (a rigid flange) under Fa and M gives the cosine 4 M cos psi /
 *   (n_b Db) - Fa / n_b; any ring's bolt forces sum to Fa and their moment about the axis is M.
 */
#include "ring.h"
#include "raceway_pass.h"
#include "check.h"

#include <stdlib.h>
#include <unistd.h>

#define PI 3.14159265358979323846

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

/* a ring of rectangular section 80 x 60 mm on a uniform structure */
static sl_ring_t beam_ring(double foundation)
{
    sl_ring_t r;
    memset(&r, 0, sizeof r);
    r.kind = SL_RING_BEAM;
    sl_ring_rectangle(0.08, 0.06, &r.area, &r.i_bending, &r.torsion, NULL);
    r.foundation = foundation;
    return r;
}

static void test_bad_input(void)
{
    sl_raceway_geometry_t g = slewing(40, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_model_t rm;
    sl_diag_t d;
    double a, i, j;
    CHECK(sl_ring_rectangle(0.0, 0.05, &a, &i, &j, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "width");
    sl_ring_t r = beam_ring(1e9);
    r.i_bending = -1.0;
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "inner ring");
    r = beam_ring(0.0);
    CHECK(sl_ring_model_init(&rm, &m, NULL, &r, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "outer ring: the structure's stiffness");
    r = beam_ring(1e9);
    r.foundation_table.n = 2;
    r.foundation_table.angle[0] = 1.0, r.foundation_table.angle[1] = 0.5;
    r.foundation_table.value[0] = r.foundation_table.value[1] = 1e9;
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "ascend");
    r = beam_ring(1e9);
    r.radial_foundation = -1e9;
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "inner ring: the radial stiffness");
    r = beam_ring(1e9);
    r.i_inplane = NAN;
    CHECK(sl_ring_model_init(&rm, &m, NULL, &r, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "outer ring: the radial stiffness and the in-plane I");
    r = beam_ring(1e9);
    r.bolt_stiffness = 1e9; /* without their number */
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "number of bolts");
    /* a singular condensed matrix (a free body) is refused */
    sl_ring_t c;
    memset(&c, 0, sizeof c);
    c.kind = SL_RING_CONDENSED;
    double ang[3] = {0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0}, k[9] = {1, -0.5, -0.5, -0.5, 1, -0.5, -0.5, -0.5, 1};
    c.nodes = 3, c.node_angle = ang, c.stiffness = k;
    CHECK(sl_ring_model_init(&rm, &m, &c, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "positive definite");
}

static void test_section(void)
{
    double a, i, j;
    CHECK(sl_ring_rectangle(0.1, 0.1, &a, &i, &j, NULL) == SL_OK);
    CHECK_CLOSE(j, 0.1406e-4, 2e-3, 0); /* Roark 10.7: square, 0.1406 a^4 */
    CHECK_CLOSE(i, 1e-4 / 12.0, 1e-12, 0);
    CHECK(sl_ring_rectangle(0.2, 0.02, &a, &i, &j, NULL) == SL_OK);
    CHECK_CLOSE(j, 0.2 * 8e-6 * (1.0 / 3.0 - 0.21 * 0.1 * (1.0 - 1e-4 / 12.0)), 1e-12, 0); /* thin: ~ a b^3 / 3 */
    CHECK_CLOSE(i, 0.2 * 8e-6 / 12.0, 1e-12, 0); /* b h^3/12: a flat 200 x 20 mm ring bends easily out of plane */
}

/* the ring of large radius against Hetenyi's infinite beam; a very stiff ring against statics */
static void test_point_load(void)
{
    sl_ring_t r;
    memset(&r, 0, sizeof r);
    r.kind = SL_RING_BEAM;
    r.i_bending = 1e-6, r.torsion = 2e-6, r.foundation = 1e9;
    double radius = 5.0, ei = 207e9 * r.i_bending, beta = pow(r.foundation / (4.0 * ei), 0.25);
    CHECK(beta * radius > 25.0);
    double w0 = sl_ring_point_deflection(&r, radius, 0.0, 4000);
    CHECK_CLOSE(w0, beta / (2.0 * r.foundation), 5e-3, 0); /* Hetenyi: P beta / 2k */
    double x = 1.0 / beta, w1 = sl_ring_point_deflection(&r, radius, x / radius, 4000);
    CHECK_CLOSE(w1, beta / (2.0 * r.foundation) * exp(-1.0) * (cos(1.0) + sin(1.0)), 1e-2, 0);
    double x2 = PI / beta; /* beyond the first zero: the beam lifts, e^-pi (cos pi + sin pi) < 0 */
    CHECK(sl_ring_point_deflection(&r, radius, x2 / radius, 4000) < 0.0);
    /* a very stiff ring: only lift and tilt, statics */
    r.i_bending = r.torsion = 1e6;
    radius = 0.5;
    for (int k = 0; k < 4; k++) {
        double th = k * 0.7, expect = 1.0 / (2.0 * PI * radius * r.foundation) + cos(th) / (PI * r.foundation * radius);
        CHECK_CLOSE(sl_ring_point_deflection(&r, radius, th, 200), expect, 1e-6, 0);
    }
    /* the Galerkin compliance at 40 balls (uniform: diagonal) against the series */
    sl_raceway_geometry_t g = slewing(40, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t b = beam_ring(2e9);
    sl_ring_model_t rm;
    CHECK(sl_ring_model_init(&rm, &m, &b, NULL, NULL) == SL_OK);
    for (int l = 0; l < 40; l += 7)
        CHECK_CLOSE(rm.compliance[l * 40], sl_ring_point_deflection(&b, 0.5, 2.0 * PI * l / 40.0, 80), 1e-9, 1e-18);
    sl_ring_model_free(&rm);
    /* the Galerkin of a varying foundation at a constant table equals the uniform one */
    sl_ring_t t = b;
    t.foundation = 0.0;
    t.foundation_table.n = 3;
    for (int k = 0; k < 3; k++) t.foundation_table.angle[k] = k * 2.0, t.foundation_table.value[k] = 2e9;
    sl_ring_model_t rt;
    CHECK(sl_ring_model_init(&rt, &m, &t, NULL, NULL) == SL_OK);
    for (int l = 0; l < 40; l += 7)
        CHECK_CLOSE(rt.compliance[l * 40 + 3], sl_ring_point_deflection(&b, 0.5, 2.0 * PI * (l - 3) / 40.0, 80), 1e-9,
                    1e-18);
    sl_ring_model_free(&rt);
}

static sl_raceway_load_t combined(void)
{
    sl_raceway_load_t l = {0};
    l.fa = 200e3, l.m = 150e3, l.fr = 20e3;
    return l;
}

/* a flexible solve at the rigid limit: the rigid solution's element loads and angle to 1e-9, converged */
static void check_rigid_solution(const sl_ring_result_t *res)
{
    CHECK_CLOSE(res->q_max, res->rigid.q_max, 1e-9, 0);
    CHECK(res->q_max_ball == res->rigid.q_max_ball && res->q_max_pair == res->rigid.q_max_pair);
    CHECK(res->residual < 1e-9);
    CHECK_CLOSE(res->contact_angle, res->rigid.contact_angle, 1e-9, 0);
}

/* stiff rings on a stiff structure: the rigid solution to 1e-9 (the limit; the difference is
 * the structure's compliance, linear in it: 5e-8 at 1e17 N/m^2, 5e-11 at 1e20) */
static void test_rigid_limit(void)
{
    for (int rows = 1; rows <= 2; rows++) {
        sl_raceway_geometry_t g = slewing(60, 0.0002);
        g.rows = rows;
        g.row_distance = rows == 2 ? 0.05 : 0.0;
        g.edge_angle_inner = g.edge_angle_outer = 50.0 * PI / 180.0; /* the ellipse reaches over it */
        sl_raceway_model_t m;
        CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
        sl_ring_t r = beam_ring(1e20);
        r.i_bending = r.torsion = 1.0;
        sl_ring_model_t rm;
        CHECK(sl_ring_model_init(&rm, &m, &r, &r, NULL) == SL_OK);
        sl_raceway_load_t l = combined();
        sl_ring_result_t res;
        CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        check_rigid_solution(&res);
        CHECK_CLOSE(res.p_max, res.rigid.p_max, 1e-9, 0);
        CHECK(res.truncated == res.rigid.truncated && res.truncated); /* raceway.c's rule, the same verdict */
        CHECK_CLOSE(res.truncation, res.rigid.truncation, 1e-9, 0);
        sl_ring_model_free(&rm);
        /* both rings rigid (no structure): raceway.c's solution bit for bit */
        CHECK(sl_ring_model_init(&rm, &m, NULL, NULL, NULL) == SL_OK && rm.rigid);
        CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        CHECK(res.q_max == res.rigid.q_max && res.ratio == 1.0);
        sl_ring_model_free(&rm);
    }
}

/* the rings in their plane (ring.h radial): stiff beds and sections give the rigid solution to 1e-9
 * (the rigid limit, as test_rigid_limit), in the solve in x + w and in w alone */
static void test_inplane_rigid_limit(void)
{
    for (int pass = 0; pass < 4; pass++) {
        int rows = 1 + pass % 2;
        sl_raceway_geometry_t g = slewing(60, 0.0002);
        g.rows = rows;
        g.row_distance = rows == 2 ? 0.05 : 0.0;
        sl_raceway_model_t m;
        CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
        sl_ring_t r = beam_ring(1e20);
        r.i_bending = r.torsion = r.i_inplane = 1.0;
        r.radial_foundation = 1e20;
        sl_ring_model_t rm;
        CHECK(sl_ring_model_init(&rm, &m, &r, &r, NULL) == SL_OK);
        CHECK(rm.radial == 1 && rm.radial_stiffness != NULL);
        if (pass >= 2) rm.modes = 0; /* the solve in w alone */
        sl_raceway_load_t l = combined();
        sl_ring_result_t res;
        CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        check_rigid_solution(&res);
        sl_ring_model_free(&rm);
    }
}

/* pure Fa on rings stiff axially and soft in their plane, written out by hand: every ball carries
 * the same Q at the contact angle alpha of its centre line, so (statics, springs in series)
 *   z Q sin alpha = Fa,   u = -c Q cos alpha   (the rings' radial give, the same at every ball),
 *   dr = A0 cos a0 + u, dz = A0 sin a0 + x0, Q = K (|(dr, dz)| - A)^1.5, alpha = atan2(dz, dr),
 * c the sum of a row of C_u: the uniform ball load's harmonics are those of z, 2 z, ... (the balls'
 * Fourier aliasing, sum_j cos(n 2 pi j / z) = z where z divides n, else 0), so per ring
 *   c = z / (2 pi R (k_r + E A / R^2)) + sum_{n = z, 2 z ..<= nh} z / (pi R (k_r + k_n)),
 * the hoop's n = 0 on the bed and the ring's harmonics by sl_ring_inplane_stiffness (tested above);
 * the two equations solved here by bisection, nested */
static double hoop_axial(const sl_raceway_model_t *m, double u, double fa, double *q, double *alpha)
{
    double lo = -m->a_contact, hi = m->a_contact; /* x0 such that z Q sin alpha = Fa */
    for (int it = 0; it < 200; it++) {
        double x0 = 0.5 * (lo + hi), dr = m->line_r0 + u, dz = m->line_z0 + x0, len = sqrt(dr * dr + dz * dz);
        double d = len - m->a_contact, qq = d > 0.0 ? m->k_pair * d * sqrt(d) : 0.0;
        *q = qq, *alpha = atan2(dz, dr);
        if (m->g.balls * qq * dz / len > fa) hi = x0;
        else lo = x0;
    }
    return 0.5 * (lo + hi);
}

static void test_inplane_hoop(void)
{
    sl_raceway_geometry_t g = slewing(60, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    int z = g.balls;
    sl_ring_t r = beam_ring(1e20);
    r.i_bending = r.torsion = 1.0;
    r.i_inplane = 0.06 * 0.08 * 0.08 * 0.08 / 12.0;
    r.radial_foundation = 2e9;
    sl_ring_model_t rm;
    CHECK(sl_ring_model_init(&rm, &m, &r, &r, NULL) == SL_OK);
    double radius = 0.5, c = 2.0 * z / (2.0 * PI * radius * (r.radial_foundation + sl_ring_inplane_stiffness(&r, radius, 0)));
    for (int n = z; n <= 120; n += z) /* nh = 2 z = 120 harmonics (ring.c) */
        c += 2.0 * z / (PI * radius * (r.radial_foundation + sl_ring_inplane_stiffness(&r, radius, n)));
    double sum = 0.0;
    for (int j = 0; j < z; j++) sum += rm.radial_compliance[j];
    CHECK_CLOSE(sum, c, 1e-9, 0); /* the model's row sum against the aliasing by hand */
    sl_raceway_load_t l = {0};
    l.fa = 300e3;
    double q = 0.0, alpha = 0.0, u = 0.0, ulast = 1.0;
    for (int it = 0; it < 500 && fabs(u - ulast) > 1e-18; it++) { /* u = -c Q cos alpha, damped */
        hoop_axial(&m, u, l.fa, &q, &alpha);
        ulast = u;
        u = 0.5 * u + 0.5 * (-c * q * cos(alpha));
    }
    CHECK(fabs(u - ulast) <= 1e-18);
    double *q1 = malloc(sizeof(double) * z), *q2 = malloc(sizeof(double) * z);
    sl_ring_result_t res;
    CHECK(sl_ring_solve(&m, &rm, &l, &res, q1, q2, NULL, NULL, NULL) == SL_OK);
    double q2max = 0.0;
    for (int j = 0; j < z; j++) q2max = fmax(q2max, q2[j]);
    CHECK(q2max == 0.0); /* the other pair stays open */
    CHECK_CLOSE(q1[0], q, 1e-8, 0);
    CHECK_CLOSE(q1[z / 3], q, 1e-8, 0);
    CHECK_CLOSE(res.contact_angle, alpha, 1e-8, 0);
    CHECK(u < 0.0 && q < 0.99 * res.rigid.q_max && alpha > res.rigid.contact_angle); /* the rings give apart
                                       radially: the centre line steepens, sin alpha grows, less Q carries Fa */
    printf("in-plane hoop: Q %.6f N (by hand %.6f), alpha %.5f deg (rigid rings' Q %.3f), u %.4g um\n", q1[0], q,
           alpha * 180.0 / PI, res.rigid.q_max, u * 1e6);
    free(q1), free(q2);
    sl_ring_model_free(&rm);
}

/* a pure radial load on rings soft in their plane: the balls' compression is the rigid rings'
 * delta_r cos psi - e less the rings' radial give (through cos alpha), so the same Fr needs a larger
 * delta_r and the load zone cos psi_l = e / delta_r (Harris and Kotzalas, Essential Concepts of
 * Bearing Technology, 5th ed. 2007, ch. 7, the radial load zone of a bearing with play) widens, and the
 * most loaded ball carries less; rings soft only axially (the radial support rigid, today's model) keep
 * the rigid rings' zone under a radial load that has no axial part */
static void test_inplane_radial_zone(void)
{
    sl_raceway_geometry_t g = slewing(60, 0.0002);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    int z = g.balls;
    sl_raceway_load_t l = {0};
    l.fr = 100e3;
    double *q1 = malloc(sizeof(double) * z), *q2 = malloc(sizeof(double) * z), rq[2] = {0.0}, zone[2] = {0.0};
    for (int soft = 0; soft < 2; soft++) {
        sl_ring_t r = beam_ring(1e20);
        r.i_bending = r.torsion = 1.0;
        r.i_inplane = 0.06 * 0.04 * 0.04 * 0.04 / 12.0; /* a slender ring in its plane */
        r.radial_foundation = soft ? 2e8 : 0.0;
        sl_ring_model_t rm;
        CHECK(sl_ring_model_init(&rm, &m, &r, &r, NULL) == SL_OK);
        CHECK(rm.radial == soft);
        sl_ring_result_t res;
        CHECK(sl_ring_solve(&m, &rm, &l, &res, q1, q2, NULL, NULL, NULL) == SL_OK);
        CHECK(res.residual < 1e-9);
        int loaded = 0, rigid_loaded = 0;
        for (int j = 0; j < z; j++) loaded += q1[j] > 0.0 || q2[j] > 0.0;
        rq[soft] = res.ratio;
        zone[soft] = loaded;
        /* the rigid rings' zone from raceway.c's own element loads */
        double rq1[1024], rq2[1024];
        sl_raceway_result_t rr;
        CHECK(sl_raceway_solve(&m, &l, NULL, &rr, NULL) == SL_OK);
        sl_raceway_elements(&m, &rr.disp, rq1, rq2, NULL, NULL);
        for (int j = 0; j < z; j++) rigid_loaded += rq1[j] > 0.0 || rq2[j] > 0.0;
        if (!soft) CHECK(loaded == rigid_loaded && fabs(res.ratio - 1.0) < 1e-9);
        else CHECK(loaded > rigid_loaded);
        printf("radial zone: %s: %d of %d balls loaded (rigid %d), Qmax / rigid %.4f\n", soft ? "soft in plane" : "rigid radially",
               loaded, z, rigid_loaded, res.ratio);
        sl_ring_model_free(&rm);
    }
    CHECK(rq[1] < 0.97); /* the most loaded ball relieved */
    CHECK(zone[1] > zone[0]);
    free(q1), free(q2);
}

/* the balls' axial bed stiffness per unit length at the rigid solution of an axial load: dF/du of
 * one contact pair-1 (Hertz 1.5 Q / delta along the line, sin^2 a; the line's turn Q/|d| cos^2 a), Z per 2 pi R */
static double ball_bed(const sl_raceway_model_t *m, double q0, double alpha, double radius)
{
    double delta = pow(q0 / m->k_pair, 2.0 / 3.0), len = m->a_contact + delta;
    double kax = 1.5 * q0 / delta * sin(alpha) * sin(alpha) + q0 / len * cos(alpha) * cos(alpha);
    return m->g.balls * kax / (2.0 * PI * radius);
}

static double harmonic(const double *q, int z, int n, double *mean)
{
    double c = 0.0, s0 = 0.0;
    for (int j = 0; j < z; j++) {
        c += q[j] * cos(n * 2.0 * PI * j / z);
        s0 += q[j];
    }
    *mean = s0 / z;
    return 2.0 * c / z;
}

/* the 2-harmonic foundation, by hand; and a soft sector between stiff webs */
static void test_varying_structure(void)
{
    int z = 96;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    double k0 = 2e9, eps = 0.1, radius = 0.5;
    sl_ring_t r = beam_ring(0.0);
    r.area = 0.0; /* Euler-Bernoulli, as the hand solution */
    r.foundation_table.n = 360;
    for (int k = 0; k < 360; k++) {
        double th = k * PI / 180.0;
        r.foundation_table.angle[k] = th;
        r.foundation_table.value[k] = k0 * (1.0 + eps * cos(2.0 * th));
    }
    sl_ring_model_t rm;
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, NULL) == SL_OK);
    sl_raceway_load_t l = {0};
    l.fa = 400e3;
    sl_ring_result_t res;
    double *q1 = calloc((size_t)z, sizeof(double));
    CHECK(sl_ring_solve(&m, &rm, &l, &res, q1, NULL, NULL, NULL, NULL) == SL_OK);
    double mean, q2 = harmonic(q1, z, 2, &mean);
    double e = 207e9, gm = e / 2.6, ei = e * r.i_bending, gj = gm * r.torsion;
    double k2 = 4.0 * 9.0 * ei * gj / (pow(radius, 4.0) * (ei + 4.0 * gj)); /* n = 2 of the ring, n^2 (n^2-1)^2 */
    double s = ball_bed(&m, mean, res.rigid.contact_angle, radius);
    CHECK_CLOSE(q2 / mean, s * eps / (k0 + k2 + s), 0.03, 0);
    CHECK(res.q_max > res.rigid.q_max * (1.0 + 0.5 * s * eps / (k0 + k2 + s))); /* over the stiff parts */
    CHECK(res.q_max_ball == 0 || res.q_max_ball == z / 2);
    sl_ring_model_free(&rm);

    /* a soft sector (+-40 deg about 90 deg, a tenth of the stiffness) between stiff webs */
    sl_ring_t w = beam_ring(0.0);
    sl_ring_table_t *t = &w.foundation_table;
    double pts[][2] = {{0, 5e9}, {45, 5e9}, {55, 5e8}, {125, 5e8}, {135, 5e9}};
    t->n = 5;
    for (int k = 0; k < 5; k++) t->angle[k] = pts[k][0] * PI / 180.0, t->value[k] = pts[k][1];
    CHECK(sl_ring_model_init(&rm, &m, &w, NULL, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rm, &l, &res, q1, NULL, NULL, NULL, NULL) == SL_OK);
    CHECK(res.q_max > 1.05 * res.rigid.q_max); /* the stiff parts carry more than the rigid share */
    CHECK(q1[z / 4] < 0.9 * res.rigid.q_max);   /* the ball at 90 deg, over the soft sector, less */
    CHECK(res.ratio > 1.05);
    CHECK(res.deflection_max[0] > 0.0 && res.deflection_max[1] == 0.0);
    free(q1);
    sl_ring_model_free(&rm);
}

/* a face waviness of order 2 and 3: the balls' loads follow it; order 2 against the hand solution */
static void test_waviness(void)
{
    int z = 96;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    double k0 = 2e9, radius = 0.5, amp = 2e-6;
    sl_ring_t r = beam_ring(k0);
    r.area = 0.0;
    r.wave_amplitude = amp, r.wave_order = 2;
    sl_ring_model_t rm;
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, NULL) == SL_OK);
    double e = 207e9, gm = e / 2.6, ei = e * r.i_bending, gj = gm * r.torsion;
    double k2 = 4.0 * 9.0 * ei * gj / (pow(radius, 4.0) * (ei + 4.0 * gj));
    CHECK_CLOSE(rm.w0[0], amp * k0 / (k0 + k2), 1e-6, 0); /* the seat on the face: k/(k + k_n) of the wave */
    CHECK_CLOSE(rm.w0[z / 4], -amp * k0 / (k0 + k2), 1e-6, 0);
    sl_raceway_load_t l = {0};
    l.fa = 400e3;
    sl_ring_result_t res;
    double *q1 = calloc((size_t)z, sizeof(double));
    CHECK(sl_ring_solve(&m, &rm, &l, &res, q1, NULL, NULL, NULL, NULL) == SL_OK);
    double mean, q2 = harmonic(q1, z, 2, &mean);
    double s = ball_bed(&m, mean, res.rigid.contact_angle, radius), kr = k0 + k2;
    /* the axial load per unit length, per ball, along the contact line (Q = F / sin a) */
    double expect = s * (k0 / kr) * amp / (1.0 + s / kr) * 2.0 * PI * radius / z / sin(res.rigid.contact_angle);
    CHECK_CLOSE(q2, expect, 0.03, 0);
    CHECK(res.q_max_ball == 0 || res.q_max_ball == z / 2); /* at the crests */
    sl_ring_model_free(&rm);
    /* order 3: the loads' pattern is cos 3 psi, crests at 0, 120, 240 deg */
    r.wave_order = 3;
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rm, &l, &res, q1, NULL, NULL, NULL, NULL) == SL_OK);
    double q3 = harmonic(q1, z, 3, &mean), q2b = harmonic(q1, z, 2, &mean);
    CHECK(q3 > 0.0 && fabs(q2b) < 1e-3 * q3);
    CHECK(q1[0] > q1[z / 6] && q1[z / 3] > q1[z / 6] && fabs(q1[0] - q1[z / 3]) < 1e-6 * q1[0]);
    free(q1);
    sl_ring_model_free(&rm);
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (!f) return;
    fputs(text, f);
    fclose(f);
}

/* the matrix files: CalculiX's .mtx (lower triangle, nodes sorted by their angles), the text format */
static void test_read_condensed(void)
{
    sl_ring_t r;
    memset(&r, 0, sizeof r);
    sl_diag_t d;
    CHECK(sl_ring_read_condensed(&r, "tests/fe/brick.mtx", "tests/fe/brick.angles", &d) == SL_OK);
    CHECK(r.nodes == 3 && r.kind == SL_RING_CONDENSED && !r.compliance);
    if (r.nodes == 3) { /* file nodes 5, 6, 7 at 240, 0, 120 deg: sorted 6, 7, 5 */
        double a = 0.4935897435897E+05, b = 0.1121794871795E+05, c = -0.1121794871795E+04;
        CHECK_CLOSE(r.node_angle[1], 2.0 * PI / 3.0, 1e-12, 0);
        CHECK_CLOSE(r.stiffness[0], a, 1e-15, 0);
        CHECK_CLOSE(r.stiffness[0 * 3 + 2], b, 1e-15, 0); /* nodes 6 and 5 */
        CHECK_CLOSE(r.stiffness[1 * 3 + 2], c, 1e-15, 0); /* nodes 7 and 5 */
        CHECK_CLOSE(r.stiffness[2 * 3 + 1], c, 1e-15, 0);
    }
    free(r.node_angle), free(r.stiffness);
    char path[] = "/tmp/test_ring_XXXXXX";
    int fd = mkstemp(path);
    CHECK(fd >= 0);
    if (fd < 0) return;
    close(fd);
    write_text(path, "# three nodes\ncompliance 3\n0 120 240\n2e-9 1e-9 1e-9\n1e-9 2e-9 1e-9\n1e-9 1e-9 2e-9\n");
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_OK && r.compliance && r.stiffness[1] == 1e-9);
    free(r.node_angle), free(r.stiffness);
    write_text(path, "nodes 3\n0 120 240\n2 1 1\n1 2 1\n1 1\n");
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "expected 3 angles and 3 x 3 entries");
    write_text(path, "nodes 3\n0 120 240\n2 1 1\n1 2 1\n1 1.5 2\n");
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "not symmetric");
    write_text(path, "stiff 3\n0 120 240\n2 1 1\n1 2 1\n1 1 2\n");
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "'stiff'");
    write_text(path, "nodes 3\n0 240 120\n2 1 1\n1 2 1\n1 1 2\n");
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "must ascend");
    CHECK(r.node_angle == NULL && r.stiffness == NULL);
    CHECK(sl_ring_read_condensed(&r, "tests/fe/brick.mtx", path, &d) == SL_EINVAL); /* 6 entries, 3 angles + 9 */
    unlink(path);
    CHECK(sl_ring_read_condensed(&r, "tests/fe/none.mtx", NULL, &d) == SL_EIO);
}

/* the bolt block of the text format (ring.h): read, and refused when malformed.  The hand example: three
 * nodes (0, 120, 240 deg) on three bolts between them (60, 180, 300 deg), each node's unit load shared
 * by its two neighbouring bolts (statics of a ring resting on the bolts: a column sums to 1); six balls
 * g = 1 .. 6 N at 0, 60, ... 300 deg go to the nodes by the interpolation's weights (a ball midway: half
 * each), nodes 1 + (2 + 6)/2 = 5, 3 + (2 + 4)/2 = 6, 5 + (4 + 6)/2 = 10 N, bolts (5 + 6)/2 = 5.5,
 * (6 + 10)/2 = 8, (10 + 5)/2 = 7.5 N: the most loaded at 180 deg; turned by 120 deg the balls meet the
 * nodes one further: nodes 10, 5, 6, bolts 7.5, 5.5, 8, the most loaded at 300 - 120 = 180 deg. */
static void test_read_bolt_block(void)
{
    static const char head[] = "nodes 3\n0 120 240\n2 1 1\n1 2 1\n1 1 2\n";
    char path[] = "/tmp/test_ring_XXXXXX", text[512];
    int fd = mkstemp(path);
    CHECK(fd >= 0);
    if (fd < 0) return;
    close(fd);
    sl_ring_t r;
    memset(&r, 0, sizeof r);
    sl_diag_t d;
    /* bad input first */
    snprintf(text, sizeof text, "%sbolts 3\n60 180 300\n0.5 0.5 0\n0 0.5 0.5\n0.5 0\n", head);
    write_text(path, text);
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "B angles and B x 3 influences");
    CHECK(r.node_angle == NULL && r.bolt_angle == NULL && r.bolt_influence == NULL && r.bolt_nodes == 0);
    snprintf(text, sizeof text, "%sscrews 3\n60 180 300\n0.5 0.5 0\n0 0.5 0.5\n0.5 0 0.5\n", head);
    write_text(path, text);
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "'screws' after the 3 x 3 matrix");
    snprintf(text, sizeof text, "%sbolts 3\n60 300 180\n0.5 0.5 0\n0 0.5 0.5\n0.5 0 0.5\n", head);
    write_text(path, text);
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "bolt 3's angle 180 deg");
    snprintf(text, sizeof text, "%sbolts 3\n60 180 300\n0.5 0.5 0\n0 0.5 0.5\n0.5 0 0.4\n", head);
    write_text(path, text);
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "node 3 sum to 0.9, not 1");
    snprintf(text, sizeof text, "%sbolts 3\n60 180 300\n0.5 0.5 0\n0 0.5 -0.5\n0.5 0 -0.5\n", head);
    write_text(path, text);
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "node 3 sum to -1, not 1"); /* node 1: 1 */
    /* without a bolt block: none; then the hand example */
    write_text(path, head);
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_OK && r.bolt_nodes == 0 && r.bolt_influence == NULL);
    sl_raceway_geometry_t g = slewing(6, 0.0002);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    double gb[6] = {1, 2, 3, 4, 5, 6}, force[3], fmax = 0.0, psi = 0.0;
    CHECK(sl_ring_condensed_bolt_forces(&r, &m, 0.0, gb, force, &fmax, &psi, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "no bolt block");
    free(r.node_angle), free(r.stiffness);
    snprintf(text, sizeof text, "%sbolts 3\n60 180 300\n0.5 0.5 0\n0 0.5 0.5\n0.5 0 0.5\n", head);
    write_text(path, text);
    CHECK(sl_ring_read_condensed(&r, path, NULL, &d) == SL_OK && r.bolt_nodes == 3);
    CHECK(sl_ring_condensed_bolt_forces(&r, &m, 0.0, gb, force, &fmax, &psi, &d) == SL_OK);
    CHECK_CLOSE(force[0], 5.5, 1e-12, 0);
    CHECK_CLOSE(force[1], 8.0, 1e-12, 0);
    CHECK_CLOSE(force[2], 7.5, 1e-12, 0);
    CHECK_CLOSE(fmax, 8.0, 1e-12, 0);
    CHECK_CLOSE(psi, PI, 1e-12, 0);
    CHECK(sl_ring_condensed_bolt_forces(&r, &m, 2.0 * PI / 3.0, gb, force, &fmax, &psi, &d) == SL_OK);
    CHECK_CLOSE(force[0], 7.5, 1e-12, 0);
    CHECK_CLOSE(force[1], 5.5, 1e-12, 0);
    CHECK_CLOSE(force[2], 8.0, 1e-12, 0);
    CHECK_CLOSE(psi, PI, 1e-12, 0);
    free(r.node_angle), free(r.stiffness), free(r.bolt_angle), free(r.bolt_influence);
    unlink(path);
}

/* the inverse of the n x n a by Gauss-Jordan with partial pivoting (the test's own, not ring.c's
 * Cholesky): 0 if singular */
static int gauss_jordan_inverse(const double *a, int n, double *inv)
{
    double *w = malloc(sizeof(double) * (size_t)n * 2 * n);
    if (!w) return 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < 2 * n; j++) w[(size_t)i * 2 * n + j] = j < n ? a[(size_t)i * n + j] : (j - n == i);
    for (int col = 0; col < n; col++) {
        int piv = col;
        for (int i = col + 1; i < n; i++)
            if (fabs(w[(size_t)i * 2 * n + col]) > fabs(w[(size_t)piv * 2 * n + col])) piv = i;
        if (w[(size_t)piv * 2 * n + col] == 0.0) {
            free(w);
            return 0;
        }
        for (int j = 0; j < 2 * n; j++) {
            double t = w[(size_t)col * 2 * n + j];
            w[(size_t)col * 2 * n + j] = w[(size_t)piv * 2 * n + j], w[(size_t)piv * 2 * n + j] = t;
        }
        double d = w[(size_t)col * 2 * n + col];
        for (int j = 0; j < 2 * n; j++) w[(size_t)col * 2 * n + j] /= d;
        for (int i = 0; i < n; i++) {
            double f = w[(size_t)i * 2 * n + col];
            if (i == col || f == 0.0) continue;
            for (int j = 0; j < 2 * n; j++) w[(size_t)i * 2 * n + j] -= f * w[(size_t)col * 2 * n + j];
        }
    }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) inv[(size_t)i * n + j] = w[(size_t)i * 2 * n + n + j];
    free(w);
    return 1;
}

/* level 2 against level 1: the beam's compliance at 4 x 96 nodes, read as a condensed compliance
 * and interpolated to the 96 balls, gives the beam's own solution (the nodes include the balls:
 * the interpolation is exact there; the 384 nodes sum 256 harmonics against the balls' 192: 1e-4) and,
 * at 291 nodes off the balls, within 1 %; given as its inverse, a stiffness matrix (Gauss-Jordan
 * here), the same solution to 1e-9 */
static void test_condensed_interpolation(void)
{
    sl_raceway_geometry_t g = slewing(96, 0.0), gn = g;
    sl_raceway_model_t m, mn;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t b = beam_ring(0.0);
    double pts[][2] = {{0, 5e8}, {30, 5e8}, {45, 8e9}, {135, 8e9}, {150, 5e8}, {210, 5e8}, {225, 8e9}, {315, 8e9}};
    b.foundation_table.n = 8;
    for (int k = 0; k < 8; k++) b.foundation_table.angle[k] = pts[k][0] * PI / 180.0, b.foundation_table.value[k] = pts[k][1];
    sl_raceway_load_t l = combined();
    sl_ring_model_t rb;
    sl_ring_result_t beam, cond;
    CHECK(sl_ring_model_init(&rb, &m, &b, NULL, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rb, &l, &beam, NULL, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rb);
    int nodes[2] = {384, 291};
    for (int k = 0; k < 2; k++) {
        gn.balls = nodes[k], gn.ball_diameter = 0.008; /* only the node positions matter */
        CHECK(sl_raceway_model_init(&mn, &gn, NULL) == SL_OK);
        sl_ring_model_t rn, rc;
        CHECK(sl_ring_model_init(&rn, &mn, &b, NULL, NULL) == SL_OK);
        sl_ring_t c;
        memset(&c, 0, sizeof c);
        c.kind = SL_RING_CONDENSED, c.compliance = 1, c.nodes = nodes[k], c.stiffness = rn.compliance;
        c.node_angle = malloc(sizeof(double) * (size_t)nodes[k]);
        for (int i = 0; c.node_angle && i < nodes[k]; i++) c.node_angle[i] = 2.0 * PI * i / nodes[k];
        CHECK(sl_ring_model_init(&rc, &m, &c, NULL, NULL) == SL_OK);
        CHECK(sl_ring_solve(&m, &rc, &l, &cond, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        CHECK_CLOSE(cond.q_max, beam.q_max, k == 0 ? 1e-4 : 1e-2, 0);
        CHECK(beam.ratio > 1.1);
        sl_ring_model_free(&rc);
        double *stiff = malloc(sizeof(double) * (size_t)nodes[k] * nodes[k]);
        CHECK(stiff && gauss_jordan_inverse(rn.compliance, nodes[k], stiff));
        sl_ring_result_t from_k;
        c.compliance = 0, c.stiffness = stiff;
        CHECK(sl_ring_model_init(&rc, &m, &c, NULL, NULL) == SL_OK);
        CHECK(sl_ring_solve(&m, &rc, &l, &from_k, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        CHECK_CLOSE(from_k.q_max, cond.q_max, 1e-9, 0);
        CHECK_CLOSE(from_k.deflection_max[0], cond.deflection_max[0], 1e-9, 0);
        free(stiff);
        free(c.node_angle);
        sl_ring_model_free(&rn);
        sl_ring_model_free(&rc);
    }
}

/* a stiff discrete ring at 384 nodes (fourth differences EI/h^3, EI 6e5 N m^2, on 2e9 N/m^2, a
 * soft sector of 1e8 over -30 ... 30 deg; bench_flexible's): as a stiffness matrix and as its
 * compliance (the test's Gauss-Jordan inverse) the same solution to 1e-7, both in a few Newton
 * iterations (the nodes' explicit inverse, interpolated and inverted again at the balls, left
 * Newton at a residual of 8e-8 for 87 iterations) */


static void test_stiff_structure(void)
{
    enum { N = 384 };
    sl_raceway_geometry_t g = slewing(97, 0.0001);
    g.pitch_diameter = 1.25, g.ball_diameter = 0.035, g.clearance_kind = SL_RACEWAY_PLAY_AXIAL;
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    double *k = calloc((size_t)N * N, sizeof(double)), *c = malloc(sizeof(double) * (size_t)N * N);
    double ang[N], h = PI * 1.25 / N, band[3] = {6.0, -4.0, 1.0};
    CHECK(k && c);
    if (!k || !c) return;
    for (int i = 0; i < N; i++) {
        ang[i] = 2.0 * PI * i / N;
        double deg = 360.0 * i / N;
        for (int d = -2; d <= 2; d++) k[i * N + (i + d + N) % N] += 6e5 / (h * h * h) * band[abs(d)];
        k[i * N + i] += (deg < 30.0 || deg >= 330.0 ? 1e8 : 2e9) * h;
    }
    CHECK(gauss_jordan_inverse(k, N, c));
    sl_raceway_load_t l = {500e3, 40e3, 1.2e6, 0.0, 0.0};
    sl_ring_result_t res[2];
    for (int route = 0; route < 2; route++) {
        sl_ring_t r;
        memset(&r, 0, sizeof r);
        r.kind = SL_RING_CONDENSED, r.nodes = N, r.node_angle = ang;
        r.stiffness = route ? c : k, r.compliance = route;
        sl_ring_model_t rm;
        CHECK(sl_ring_model_init(&rm, &m, &r, NULL, NULL) == SL_OK);
        CHECK(sl_ring_solve(&m, &rm, &l, &res[route], NULL, NULL, NULL, NULL, NULL) == SL_OK);
        CHECK(res[route].iterations < 20 && res[route].residual < 1e-7);
        sl_ring_model_free(&rm);
    }
    CHECK_CLOSE(res[1].q_max, res[0].q_max, 1e-7, 0);
    CHECK(res[0].ratio > 1.2); /* the soft sector under the moment's most loaded balls */
    free(k), free(c);
}

/* ---- the structure's frame (ring.h sl_ring_frame_angle, raceway_pass.h sl_raceway_pass_load_frame) */

/* lambda (Oxyz, the undercarriage's frame) of Fa and a moment M pressing the side at beta from the
 * boom (the upper carriage's +y) at the slewing angle q1, written out by hand: that side lies at
 * phi = 90 deg + beta + q1 from Oxyz's x; a moment (l4, l5) presses (l5, -l4) / M (loadcase.c) */
static void upper_load(double fa, double mm, double beta, double q1, double lambda[5])
{
    double phi = 0.5 * PI + beta + q1;
    lambda[0] = lambda[1] = 0.0;
    lambda[2] = -fa;
    lambda[3] = -mm * sin(phi);
    lambda[4] = mm * cos(phi);
}

/* a ring on stiff webs with a soft sector between them (5e9 N/m^2, a tenth over 160 ... 200 deg,
 * 5 deg ramps), its centre at 180 deg (a point of ring.c's quadrature grid: the grid is symmetric
 * about it) */
static sl_ring_t sector_ring(sl_ring_frame_t frame)
{
    sl_ring_t w = beam_ring(0.0);
    w.frame = frame;
    double pts[][2] = {{0, 5e9}, {155, 5e9}, {160, 5e8}, {200, 5e8}, {205, 5e9}};
    w.foundation_table.n = 5;
    for (int k = 0; k < 5; k++)
        w.foundation_table.angle[k] = pts[k][0] * PI / 180.0, w.foundation_table.value[k] = pts[k][1];
    return w;
}

/* the flexible solution at a load of Fa, M pressing beta from the boom, slewed to q1 (q: its pair-1
 * element loads, or NULL) */
static sl_ring_result_t slewed(const sl_raceway_model_t *m, const sl_ring_t *r, double beta, double q1, double *q)
{
    double lambda[5], frame[2];
    upper_load(150e3, 300e3, beta, q1, lambda);
    sl_raceway_pass_load_frame(lambda, q1, frame);
    double angle[2] = {sl_ring_frame_angle(r, frame[0], frame[1]), 0.0};
    sl_ring_model_t rm;
    CHECK(sl_ring_model_init_at(&rm, m, r, NULL, angle, NULL) == SL_OK);
    sl_raceway_load_t l = {0};
    l.fa = 150e3, l.m = 300e3; /* in the load's frame: the pressed side at psi = 0 */
    sl_ring_result_t res;
    CHECK(sl_ring_solve(m, &rm, &l, &res, q, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    return res;
}

/* the load frame from lambda: the pressed side's angle from the boom, q1; Fr's without a moment */
static void test_load_frame(void)
{
    double lambda[5], frame[2];
    upper_load(100e3, 200e3, 0.3, 1.1, lambda);
    sl_raceway_pass_load_frame(lambda, 1.1, frame);
    CHECK_CLOSE(frame[0], 0.3, 0, 1e-12);
    CHECK(frame[1] == 1.1);
    /* a downward force at the boom's tip, the boom along +y of the upper carriage slewed by 90 deg
     * (along -x of Oxyz): the side pressed is the boom's, direction 0 (r x F = (-L, 0, 0) x (0, 0, -f)
     * = (0, -L f, 0): l4 = 0, l5 = -L f) */
    double tip[5] = {0.0, 0.0, 50e3, 0.0, -8.0 * 50e3};
    sl_raceway_pass_load_frame(tip, 0.5 * PI, frame);
    CHECK_CLOSE(frame[0], 0.0, 0, 1e-12);
    /* no moment: psi = 0 along Fr, here 45 deg of Oxyz at q1 = 0: 45 - 90 = -45 deg from the boom */
    double radial[5] = {1e3, 1e3, 0.0, 0.0, 0.0};
    sl_raceway_pass_load_frame(radial, 0.0, frame);
    CHECK_CLOSE(frame[0], -0.25 * PI, 0, 1e-12);
    /* a ring the same all round does not turn; a table turns by direction (+ q1 on the undercarriage) */
    sl_ring_t u = beam_ring(1e9), up = sector_ring(SL_RING_FRAME_UPPER), lo = sector_ring(SL_RING_FRAME_LOWER);
    CHECK(sl_ring_frame_angle(&u, 0.4, 1.0) == 0.0 && sl_ring_frame_angle(NULL, 0.4, 1.0) == 0.0);
    CHECK(sl_ring_frame_angle(&up, 0.4, 1.0) == 0.4);
    CHECK_CLOSE(sl_ring_frame_angle(&lo, 0.4, 1.0), 1.4, 0, 1e-15);
}

/* (a) the soft sector on the undercarriage at 180 deg, the moment pressing 60 deg from the boom,
 * slewed from 0 to 180 deg by 3.75 deg at a constant ring load.  By hand: the pressed side (60 deg
 * + q1 on the undercarriage) is over the sector's centre at q1 = 120 deg; the case is mirror
 * symmetric about that q1 (the table about 180 deg, the load about its pressed side), so every
 * figure is: Qmax(120 + d) = Qmax(120 - d) to 1e-9.  The ring's seat sinks most there (the pressed
 * side on the soft foundation); the largest element load does not: the soft balls give load to the
 * webs beside them, and Qmax peaks with the pressed side on a web next to the sector (within 45 deg
 * of its centre), above the rigid rings' by more than 10 %; at q1 = 0 (the pressed side at 60 deg,
 * the sector 120 deg away on the little-loaded side) it is the rigid rings' within 2 %.  The rigid
 * Qmax is the same at every q1. */
static void test_lower_frame_slewing(void)
{
    int z = 96;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t w = sector_ring(SL_RING_FRAME_LOWER);
    double beta = 60.0 * PI / 180.0, qmax[49], sag[49], rigid0 = 0.0;
    int best = 0, deepest = 0;
    for (int i = 0; i <= 48; i++) { /* q1 = 0 ... 180 deg by 3.75 deg */
        sl_ring_result_t r = slewed(&m, &w, beta, i * PI / 48.0, NULL);
        qmax[i] = r.q_max, sag[i] = r.deflection_max[0];
        if (i == 0) rigid0 = r.rigid.q_max;
        CHECK_CLOSE(r.rigid.q_max, rigid0, 1e-9, 0);
        if (qmax[i] > qmax[best]) best = i;
        if (sag[i] > sag[deepest]) deepest = i;
    }
    CHECK_CLOSE(qmax[0], rigid0, 0.02, 0);
    for (int d = 1; d <= 16; d++) CHECK_CLOSE(qmax[32 + d], qmax[32 - d], 1e-9, 0); /* about q1 = 120 deg */
    CHECK(deepest == 32);                          /* the seat sinks most at q1 = 120 deg */
    CHECK(fabs(60.0 + best * 3.75 - 180.0) <= 45.0); /* Qmax peaks beside the sector */
    CHECK(qmax[best] > 1.1 * rigid0);
    printf("lower-frame sector (hand: centred at q1 = 120 deg): Qmax %.4g kN at q1 = 0 (rigid %.4g), %.4g kN at "
           "120, its peak %.4g kN at q1 = %.2f deg; the seat's deepest sag at q1 = %.2f deg\n", qmax[0] * 1e-3,
           rigid0 * 1e-3, qmax[32] * 1e-3, qmax[best] * 1e-3, best * 3.75, deepest * 3.75);
    /* the same sector on the upper carriage does not slew: the same Qmax at every q1 */
    sl_ring_t u = sector_ring(SL_RING_FRAME_UPPER);
    double q0 = slewed(&m, &u, beta, 0.0, NULL).q_max;
    for (int i = 1; i <= 4; i++) CHECK_CLOSE(slewed(&m, &u, beta, i * 0.7, NULL).q_max, q0, 1e-9, 0);
}

/* (b) the structure and the moment both turned by alpha = 90 deg (a multiple of the foundation's
 * quadrature step 2 pi / 4096, ring.c): the same element loads to 1e-9; the moment turned alone
 * moves them.  (c) frame upper: the element loads do not depend on q1 (to 1e-9), frame lower's do. */
static void test_frame_symmetry(void)
{
    int z = 96;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    double alpha = 0.5 * PI;
    sl_ring_t a = sector_ring(SL_RING_FRAME_LOWER), b = a;
    a.flatness.n = 3; /* a face with a bump at 60 deg (m) */
    double fl[][2] = {{0, 0.0}, {60, 40e-6}, {200, -10e-6}};
    for (int k = 0; k < 3; k++) a.flatness.angle[k] = fl[k][0] * PI / 180.0, a.flatness.value[k] = fl[k][1];
    b = a;
    for (int k = 0; k < b.foundation_table.n; k++) b.foundation_table.angle[k] += alpha; /* still ascending < 360 */
    for (int k = 0; k < b.flatness.n; k++) b.flatness.angle[k] += alpha;
    sl_ring_t o = beam_ring(3e9); /* the outer ring on a uniform structure, with a waviness turned alike */
    o.frame = SL_RING_FRAME_UPPER, o.wave_amplitude = 20e-6, o.wave_order = 3, o.wave_phase = 0.2;
    sl_ring_t ob = o;
    ob.wave_phase += alpha;
    sl_raceway_load_t l = {0};
    l.fa = 150e3, l.m = 250e3, l.fr = 30e3, l.fr_t = -10e3;
    double *q = calloc((size_t)z, sizeof(double)), *qb = calloc((size_t)z, sizeof(double));
    double *qc = calloc((size_t)z, sizeof(double));
    double dir = 0.35, q1 = 0.8;
    double ang_a[2] = {sl_ring_frame_angle(&a, dir, q1), sl_ring_frame_angle(&o, dir, q1)};
    double ang_b[2] = {sl_ring_frame_angle(&b, dir + alpha, q1), sl_ring_frame_angle(&ob, dir + alpha, q1)};
    double ang_c[2] = {sl_ring_frame_angle(&a, dir + alpha, q1), sl_ring_frame_angle(&o, dir + alpha, q1)};
    sl_ring_model_t rm;
    sl_ring_result_t ra, rb, rc;
    CHECK(sl_ring_model_init_at(&rm, &m, &a, &o, ang_a, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rm, &l, &ra, q, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    CHECK(sl_ring_model_init_at(&rm, &m, &b, &ob, ang_b, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rm, &l, &rb, qb, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    CHECK(sl_ring_model_init_at(&rm, &m, &a, &o, ang_c, NULL) == SL_OK); /* the moment turned alone */
    CHECK(sl_ring_solve(&m, &rm, &l, &rc, qc, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    double worst = 0.0, moved = 0.0;
    for (int j = 0; j < z; j++) {
        worst = fmax(worst, fabs(qb[j] - q[j]) / ra.q_max);
        moved = fmax(moved, fabs(qc[j] - q[j]) / ra.q_max);
    }
    CHECK(worst < 1e-9);
    CHECK(moved > 1e-3);
    /* (c) through the load frame of lambda: frame upper the same at every q1, frame lower not */
    sl_ring_t u = a;
    u.frame = SL_RING_FRAME_UPPER;
    double q_at0[96], dev_upper = 0.0, dev_lower = 0.0;
    for (int i = 0; i < 4; i++) {
        double s = i * 1.3;
        slewed(&m, &u, 0.35, s, qb);
        slewed(&m, &a, 0.35, s, qc);
        if (i == 0) memcpy(q_at0, qb, sizeof q_at0), memcpy(q, qc, sizeof(double) * (size_t)z);
        for (int j = 0; j < z; j++) {
            dev_upper = fmax(dev_upper, fabs(qb[j] - q_at0[j]) / ra.q_max);
            dev_lower = fmax(dev_lower, fabs(qc[j] - q[j]) / ra.q_max);
        }
    }
    CHECK(dev_upper < 1e-9);
    CHECK(dev_lower > 1e-3);
    free(q), free(qb), free(qc);
}

/* (b) for a condensed compliance (level 2): nodes every 1.875 deg, the compliance a function of the
 * nodes' angles (a soft stretch of the structure and a coupling decaying with the distance); the
 * structure turned by alpha = 90 deg (48 node steps: the same nodes, each value taken 90 deg back)
 * and the moment turned alike give the same element loads to 1e-9, the moment alone does not */
static double node_compliance(double ti, double tj)
{
    double d = fabs(remainder(ti - tj, 2.0 * PI));
    double soft = 1.0 + 3.0 * exp(-pow(remainder(ti - 2.0, 2.0 * PI), 2.0) / 0.1);
    return 1e-8 * (d < 1e-12 ? soft : 0.3 * exp(-d / 0.2) * sqrt(soft * (1.0 + 3.0 * exp(-pow(remainder(tj - 2.0, 2.0 * PI), 2.0) / 0.1))));
}

static void test_frame_condensed(void)
{
    int z = 96, n = 192;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    double alpha = 0.5 * PI, *ang = malloc(sizeof(double) * (size_t)n);
    double *ca = malloc(sizeof(double) * (size_t)n * n), *cb = malloc(sizeof(double) * (size_t)n * n);
    for (int i = 0; i < n; i++) ang[i] = 2.0 * PI * i / n;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            ca[(size_t)i * n + j] = node_compliance(ang[i], ang[j]);
            cb[(size_t)i * n + j] = node_compliance(ang[i] - alpha, ang[j] - alpha);
        }
    sl_ring_t a = {0};
    a.kind = SL_RING_CONDENSED, a.compliance = 1, a.nodes = n, a.node_angle = ang, a.stiffness = ca;
    a.frame = SL_RING_FRAME_LOWER;
    sl_ring_t b = a;
    b.stiffness = cb;
    sl_raceway_load_t l = {0};
    l.fa = 150e3, l.m = 250e3, l.fr = 30e3;
    double *q = calloc((size_t)z, sizeof(double)), *qb = calloc((size_t)z, sizeof(double));
    double *qc = calloc((size_t)z, sizeof(double));
    double dir = 0.4, q1 = -0.3;
    double aa[2] = {sl_ring_frame_angle(&a, dir, q1), 0.0}, ab[2] = {sl_ring_frame_angle(&b, dir + alpha, q1), 0.0};
    double ac[2] = {sl_ring_frame_angle(&a, dir + alpha, q1), 0.0};
    sl_ring_model_t rm;
    sl_ring_result_t ra, rb, rc;
    CHECK(sl_ring_model_init_at(&rm, &m, &a, NULL, aa, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rm, &l, &ra, q, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    CHECK(sl_ring_model_init_at(&rm, &m, &b, NULL, ab, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rm, &l, &rb, qb, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    CHECK(sl_ring_model_init_at(&rm, &m, &a, NULL, ac, NULL) == SL_OK);
    CHECK(sl_ring_solve(&m, &rm, &l, &rc, qc, NULL, NULL, NULL, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    double worst = 0.0, moved = 0.0;
    for (int j = 0; j < z; j++) {
        worst = fmax(worst, fabs(qb[j] - q[j]) / ra.q_max);
        moved = fmax(moved, fabs(qc[j] - q[j]) / ra.q_max);
    }
    CHECK(worst < 1e-9);
    CHECK(moved > 1e-3);
    printf("condensed frame: ratio %.4f, deflection %.3g mm, turned %.3g, moment alone %.3g\n", ra.ratio, ra.deflection_max[0] * 1e3, worst, moved);
    free(q), free(qb), free(qc), free(ang), free(ca), free(cb);
}

/* the in-plane ring pinched by two opposite loads: Roark's two diameters (Castigliano's closed forms) */
static void test_inplane_pinch(void)
{
    double r = 0.6, e = 207e9, iz = 2.5e-6, p = 1.0, unit = p * r * r * r / (e * iz);
    double loaded = 2.0 * sl_ring_inplane_pinch(r, e, iz, 0.0, 4000), other = 2.0 * sl_ring_inplane_pinch(r, e, iz, PI / 2, 4000);
    CHECK_CLOSE(loaded / unit, -(PI / 4.0 - 2.0 / PI), 1e-9, 0);
    CHECK_CLOSE(other / unit, 2.0 / PI - 0.5, 1e-9, 0);
    CHECK_CLOSE(loaded / unit, -0.1488, 5e-4, 0); /* Roark's four figures */
    CHECK_CLOSE(other / unit, 0.1366, 5e-4, 0);
    CHECK_CLOSE(sl_ring_inplane_pinch(2.0 * r, e, iz, 0.0, 4000), 8.0 * loaded / 2.0, 1e-12, 0); /* R^3 */
}

/* the in-plane ring's harmonics (ring.h sl_ring_inplane_stiffness) against Castigliano's closed
 * form of the thin ring pinched by two opposite inward loads P, written out here: cut at the
 * diameter across the loads, normal force P/2, no shear (symmetry), M0 from the cut's rotation 0,
 * M0 = -(P R / 2)(1 - 2/pi); at phi from the cut M = (P R / 2)(2/pi - cos phi), N = (P/2) cos phi,
 * V = (P/2) sin phi; the loaded diameter shortens by dU/dP (four quadrants) =
 *   P R^3 / (E I) (pi/4 - 2/pi) + (pi/4) P R / (E A) + (pi/4) P R / (kappa G A)
 * (bending: Roark's 0.1488 P R^3 / (E I), the circular rings' table case 1 with alpha = beta = 0;
 * hoop and shear: the thin ring's terms, Roark's alpha and beta corrections of the same case);
 * and the straight-beam limit on a radial bed k: u(0) = P beta / (2 k), beta = (k / (4 E I_z))^(1/4)
 * (Hetenyi, Beams on Elastic Foundation, 1946) for a ring of large radius */
static void test_inplane_stiffness(void)
{
    double r = 0.6, e = 207e9, g = e / 2.6, kappa = 5.0 / 6.0, p = 1.0;
    sl_ring_t ring = beam_ring(1e9), bend = beam_ring(1e9);
    ring.i_inplane = 0.06 * 0.08 * 0.08 * 0.08 / 12.0; /* h b^3 / 12 about the axis-parallel axis */
    bend.i_inplane = ring.i_inplane;
    bend.area = 0.0; /* bending alone: the inextensional ring */
    double iz = ring.i_inplane, a = ring.area;
    CHECK_CLOSE(sl_ring_inplane_stiffness(&ring, r, 1), 0.0, 0.0, 0); /* the translation is free */
    CHECK_CLOSE(sl_ring_inplane_stiffness(&ring, r, 0), e * a / (r * r), 1e-12, 0); /* the hoop */
    CHECK(sl_ring_inplane_stiffness(&ring, r, 0) < sl_ring_inplane_stiffness(&bend, r, 0));
    /* the two loads' series: q_0 = -2 P / (2 pi R), q_n = -2 P / (pi R) for n = 2, 4, ... */
    double sums[2];
    const sl_ring_t *rings[2] = {&bend, &ring};
    for (int k = 0; k < 2; k++) {
        double k0 = sl_ring_inplane_stiffness(rings[k], r, 0), u = -2.0 * p / (2.0 * PI * r * k0);
        for (int n = 2; n <= 2000000; n += 2) u -= 2.0 * p / (PI * r * sl_ring_inplane_stiffness(rings[k], r, n));
        sums[k] = -2.0 * u; /* the loaded diameter's shortening */
    }
    double bending = p * r * r * r / (e * iz) * (PI / 4.0 - 2.0 / PI);
    double full = bending + PI / 4.0 * p * r / (e * a) + PI / 4.0 * p * r / (kappa * g * a);
    CHECK_CLOSE(sums[0], bending, 1e-9, 0);
    CHECK_CLOSE(sums[1], full, 1e-7, 0);
    CHECK(full / bending - 1.0 > 1e-2); /* hoop and shear are seen: 3 % here */
    CHECK_CLOSE(sums[0], 2.0 * -sl_ring_inplane_pinch(r, e, iz, 0.0, 4000), 1e-9, 0); /* the older inextensional one */
    /* the straight-beam limit on a radial bed (area 0: bending alone) */
    bend.radial_foundation = 1e9;
    double radius = 50.0, beta = pow(bend.radial_foundation / (4.0 * e * iz), 0.25);
    CHECK(beta * radius > 200.0); /* the inextensional hoop lacks the beam's n = 0 share, 1 / (pi beta R) of it */
    CHECK_CLOSE(sl_ring_radial_deflection(&bend, radius, 0.0, 4000), beta / (2.0 * bend.radial_foundation), 5e-3, 0);
    /* a ring stiff against its bed: a rigid ring's translation P / (pi R k) and hoop (statics) */
    bend.radial_foundation = 1e4;
    double u0 = sl_ring_radial_deflection(&bend, r, 0.0, 400), upi = sl_ring_radial_deflection(&bend, r, PI, 400);
    CHECK_CLOSE(0.5 * (u0 - upi), p / (PI * r * bend.radial_foundation), 1e-4, 0); /* + n = 3, 5 ...: k_r / k_3 */
    printf("in-plane: pinched %.6g m (closed form %.6g), bending alone %.6g\n", sums[1], full, sums[0]);
}

/* the bolts' working forces from the flexible solution (ring.h sl_ring_bolt_forces) */
static void bolts_of(const sl_raceway_model_t *m, const sl_ring_t *r, const sl_raceway_load_t *l, int nb, double db,
                     double *force, double *fmx, sl_ring_result_t *res)
{
    sl_ring_model_t rm;
    int z = m->g.balls;
    double *g = calloc((size_t)z, sizeof(double)), psi;
    CHECK(sl_ring_model_init(&rm, m, r, NULL, NULL) == SL_OK);
    CHECK(sl_ring_solve(m, &rm, l, res, NULL, NULL, NULL, g, NULL) == SL_OK);
    CHECK(sl_ring_bolt_forces(r, m, 0.0, l, g, nb, db, 720, force, fmx, &psi, NULL) == SL_OK);
    sl_ring_model_free(&rm);
    free(g);
}

static void test_bolt_forces(void)
{
    int z = 60, nb = 36, np = 720;
    double db = 1.08, *f = calloc((size_t)np, sizeof(double)), fbolt, psi;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t rigid = {0};
    sl_diag_t d;
    double gz[60] = {0};
    sl_raceway_load_t l = {0};
    CHECK(sl_ring_bolt_forces(&rigid, &m, 0.0, &l, gz, nb, db, np, f, &fbolt, &psi, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "level-1 ring");
    sl_ring_t r = beam_ring(2e9);
    CHECK(sl_ring_bolt_forces(&r, &m, 0.0, &l, gz, 0, db, np, f, &fbolt, &psi, &d) == SL_EINVAL);
    sl_ring_result_t res;
    /* pure Fa on a uniform structure, the flexible 80 x 60 ring: every bolt Fa / n_b in compression */
    l.fa = 400e3;
    bolts_of(&m, &r, &l, nb, db, f, &fbolt, &res);
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i < np; i++) lo = fmin(lo, f[i]), hi = fmax(hi, f[i]);
    CHECK_CLOSE(hi, -l.fa / nb, 1e-9, 0);
    CHECK_CLOSE(lo, -l.fa / nb, 1e-9, 0);
    /* one ball's force P at psi = 0 on the uniform structure (Hetenyi's ring, its harmonics written out
     * here): the compression's n-th harmonic k P / (pi (k + k_n)), n = 2 ... min(Z, n_b)/2, so a bolt
     * at psi carries -P/n_b - (2 P / n_b) sum k / (k + k_n) cos(n psi) */
    sl_ring_t eb = beam_ring(2e9);
    eb.area = 0.0;
    double one[60] = {0}, e = 207e9, ei = e * eb.i_bending, gj = e / 2.6 * eb.torsion, rad = 0.5;
    one[0] = 50e3;
    l.fa = one[0];
    CHECK(sl_ring_bolt_forces(&eb, &m, 0.0, &l, one, nb, db, np, f, &fbolt, &psi, NULL) == SL_OK);
    double hand0 = -one[0] / nb, hand90 = -one[0] / nb;
    for (int n = 2; n <= 18; n++) {
        double nn = (double)n * n, kn = nn * (nn - 1.0) * (nn - 1.0) * ei * gj / (pow(rad, 4.0) * (ei + nn * gj));
        hand0 -= 2.0 * one[0] / nb * 2e9 / (2e9 + kn);
        hand90 -= 2.0 * one[0] / nb * 2e9 / (2e9 + kn) * cos(n * PI / 2.0);
    }
    CHECK_CLOSE(f[0], hand0, 1e-9, 0);
    CHECK_CLOSE(f[np / 4], hand90, 1e-9, 0);
    CHECK(f[0] < 1.5 * (-one[0] / nb)); /* under the ball the structure is pressed: the bolt relieved */
    /* a ring stiff against its structure under Fa and M: the rigid flange 4 M cos psi / (n_b Db) - Fa / n_b */
    sl_ring_t stiff = beam_ring(2e9);
    stiff.i_bending = stiff.torsion = 10.0;
    stiff.area = 0.0; /* no shear flexibility: the 80 x 60 section's kappa G A would be as soft as the structure */
    l = combined();
    bolts_of(&m, &stiff, &l, nb, db, f, &fbolt, &res);
    double worst = 0.0, scale = 4.0 * l.m / (nb * db);
    for (int i = 0; i < np; i++) worst = fmax(worst, fabs(f[i] - (-scale * cos(2.0 * PI * i / np) - l.fa / nb)));
    CHECK(worst < 1e-4 * scale && worst > 0.0); /* the ring's n >= 2 against the structure: k / k_2 ~ 1e-5 */
    CHECK_CLOSE(fbolt, scale - l.fa / nb, 1e-4, 0);
    /* a soft sector between stiff webs, the flexible ring: the same statics, another distribution */
    sl_ring_t w = beam_ring(0.0);
    double pts[][2] = {{0, 5e9}, {45, 5e9}, {55, 5e8}, {125, 5e8}, {135, 5e9}};
    w.foundation_table.n = 5;
    for (int k = 0; k < 5; k++) w.foundation_table.angle[k] = pts[k][0] * PI / 180.0, w.foundation_table.value[k] = pts[k][1];
    l.fa = 100e3, l.m = 200e3, l.fr = 0.0, l.m_t = 150e3; /* the moment's pressed side at 37 deg, near the sector */
    bolts_of(&m, &w, &l, nb, db, f, &fbolt, &res);
    double mean = 0.0, mc = 0.0, ms = 0.0, rigid_max = 4.0 * hypot(l.m, l.m_t) / (nb * db) - l.fa / nb;
    for (int i = 0; i < np; i++) {
        mean += f[i] / np;
        mc += 2.0 * f[i] * cos(2.0 * PI * i / np) / np;
        ms += 2.0 * f[i] * sin(2.0 * PI * i / np) / np;
    }
    CHECK_CLOSE(mean, -l.fa / nb, 1e-9, 0);                    /* the bolts carry Fa */
    CHECK_CLOSE(-mc, 4.0 * l.m / (nb * db), 1e-9, 0);          /* and M about both axes */
    CHECK_CLOSE(-ms, 4.0 * l.m_t / (nb * db), 1e-9, 0);
    CHECK(fabs(fbolt / rigid_max - 1.0) > 0.02); /* the soft sector moves the most loaded bolt's force */
    printf("bolt forces: rigid flange %.2f kN, soft sector %.2f kN (x %.3f); stiff ring off by %.2g of 4M/(n Db)\n",
           rigid_max * 1e-3, fbolt * 1e-3, fbolt / rigid_max, worst / scale);
    free(f);
}

/* the face's lift-off: a cosine bolt force A cos psi - B above f_open over 2 acos((f_open + B) / A) */
static void test_lift_off(void)
{
    int np = 1440;
    double *f = malloc(sizeof(double) * (size_t)np), arc, span, centre, a = 40e3, b = 5e3, open = 20e3;
    sl_diag_t d;
    for (int i = 0; i < np; i++) f[i] = a * cos(2.0 * PI * i / np + 0.3) - b;
    CHECK(sl_ring_lift_off(f, 0, open, &arc, &span, &centre, &d) == SL_EINVAL);
    CHECK(sl_ring_lift_off(f, np, NAN, &arc, &span, &centre, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "lift-off");
    CHECK(sl_ring_lift_off(f, np, open, &arc, &span, &centre, NULL) == SL_OK);
    double hand = 2.0 * acos((open + b) / a), step = 2.0 * PI / np;
    CHECK(fabs(arc - hand) <= 2.0 * step);
    CHECK(span == arc);                               /* one run, across psi = 0 */
    CHECK(fabs(centre - (2.0 * PI - 0.3)) <= step);   /* about the most loaded bolt */
    CHECK(sl_ring_lift_off(f, np, a, &arc, &span, &centre, NULL) == SL_OK && arc == 0.0 && span == 0.0);
    CHECK(sl_ring_lift_off(f, np, -a - b, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(arc, 2.0 * PI, 1e-12, 0);             /* open all round */
    for (int i = 0; i < np; i++) f[i] = a * cos(2.0 * 2.0 * PI * i / np) - b; /* two lobes */
    CHECK(sl_ring_lift_off(f, np, open, &arc, &span, &centre, NULL) == SL_OK);
    CHECK(fabs(arc - 2.0 * acos((open + b) / a)) <= 4.0 * step && fabs(span - 0.5 * arc) <= 2.0 * step);
    free(f);
}

/* the face's lift-off at a condensed ring's bolt block (ring.h sl_ring_condensed_lift_off), by hand:
 * five bolts at 0, 45, 90, 180 and 270 deg stand for half the gaps to their neighbours, 67.5, 45,
 * 67.5, 90 and 90 deg (summing to 360); a bolt lifts at F >= f_open (VDI 2230 R5's F_KR <= 0).  The
 * bolts at 270, 0 and 90 deg lifted: two runs, 270 and 0 across 0 deg (90 + 67.5 = 157.5 deg) and 90
 * alone (67.5), an arc of 225 deg; with the one at 180 deg too, the runs join: 90, 180, 270, 0, one
 * run of 315 deg; the most loaded bolt's angle in the load frame is its angle less the structure's
 * turn. */
static void test_condensed_lift_off(void)
{
    double ang[5] = {0.0, 0.25 * PI, 0.5 * PI, PI, 1.5 * PI}, arc, span, centre;
    double f[5] = {30e3, 10e3, 25e3, 5e3, 21e3}, open = 20e3, deg = PI / 180.0;
    sl_ring_t r;
    sl_diag_t d;
    memset(&r, 0, sizeof r);
    r.kind = SL_RING_CONDENSED; /* bad input first: no bolt block, a non-finite opening force */
    CHECK(sl_ring_condensed_lift_off(&r, 0.0, f, open, &arc, &span, &centre, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "no bolt block");
    r.bolt_nodes = 5, r.bolt_angle = ang;
    CHECK(sl_ring_condensed_lift_off(&r, 0.0, f, NAN, &arc, &span, &centre, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "opening force");
    CHECK(sl_ring_condensed_lift_off(&r, 0.0, f, open, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(arc, 225.0 * deg, 1e-12, 0);
    CHECK_CLOSE(span, 157.5 * deg, 1e-12, 0);
    CHECK(centre == 0.0);
    f[3] = 40e3; /* the bolt at 180 deg lifts too, joins the runs and is the most loaded */
    CHECK(sl_ring_condensed_lift_off(&r, 0.25 * PI, f, open, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(arc, 315.0 * deg, 1e-12, 0);
    CHECK_CLOSE(span, 315.0 * deg, 1e-12, 0);
    CHECK_CLOSE(centre, 0.75 * PI, 1e-12, 0);
    CHECK(sl_ring_condensed_lift_off(&r, 0.0, f, 41e3, &arc, &span, &centre, NULL) == SL_OK && arc == 0.0 && span == 0.0);
    CHECK(sl_ring_condensed_lift_off(&r, 0.0, f, 0.0, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(arc, 2.0 * PI, 1e-12, 0); /* open all round: one run */
    CHECK_CLOSE(span, 2.0 * PI, 1e-12, 0);
}


/* rings prepared once for many turns (ring.h sl_ring_prep_t): the models the same bit for bit as
 * sl_ring_model_init_at's whatever the order of the turns (the kept compliance redone when a ring's
 * angle changes); and the reference by symmetry: turning a structure by one ball pitch 2 pi / Z
 * moves every ball onto its neighbour's place, so the compliance is the old one shifted by one ball,
 * C'(l, j) = C(l + 1, j + 1) (to rounding: the balls' angles are not exact in binary) */
static void test_prepared_rings(void)
{
    int z = 48;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t a = sector_ring(SL_RING_FRAME_LOWER), o = beam_ring(3e9);
    a.wave_amplitude = 15e-6, a.wave_order = 2, a.wave_phase = 0.4; /* a varying structure and a wavy face */
    sl_ring_prep_t p;
    sl_diag_t d;
    sl_ring_t bad = beam_ring(-1.0); /* bad input first: a negative structure named */
    CHECK(sl_ring_prep_init(&p, &m, &bad, NULL, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "structure's stiffness");
    CHECK(sl_ring_prep_init(&p, &m, &a, &o, NULL) == SL_OK);
    double turns[][2] = {{0.3, 0.0}, {1.7, 0.0}, {0.3, 0.0}, {0.3 + 2.0 * PI / 48, 0.0}};
    sl_ring_model_t rp[4];
    int same = 1;
    for (int t = 0; t < 4; t++) {
        sl_ring_model_t rf;
        CHECK(sl_ring_model_init_prep(&rp[t], &m, &p, turns[t], NULL) == SL_OK);
        CHECK(sl_ring_model_init_at(&rf, &m, &a, &o, turns[t], NULL) == SL_OK);
        same &= memcmp(rp[t].compliance, rf.compliance, sizeof(double) * (size_t)z * z) == 0;
        same &= memcmp(rp[t].w0, rf.w0, sizeof(double) * (size_t)z) == 0;
        sl_ring_model_free(&rf);
    }
    CHECK(same);
    CHECK(memcmp(rp[0].compliance, rp[1].compliance, sizeof(double) * (size_t)z * z) != 0); /* the turn counts */
    double worst = 0.0, scale = rp[0].compliance[0];
    for (int l = 0; l < z; l++)
        for (int j = 0; j < z; j++)
            worst = fmax(worst, fabs(rp[3].compliance[(size_t)l * z + j] -
                                     rp[0].compliance[(size_t)((l + 1) % z) * z + (j + 1) % z]));
    CHECK(worst < 1e-9 * scale);
    for (int j = 0; j < z; j++) worst = fmax(worst, fabs(rp[3].w0[j] - rp[0].w0[(j + 1) % z]) / 15e-6);
    CHECK(worst < 1e-9);
    /* the bolts on the prepared ring: the same bits as sl_ring_bolt_forces' */
    sl_raceway_load_t l = combined();
    double *gv = calloc((size_t)z, sizeof(double)), f1[720], f2[720], m1, m2, s1, s2;
    sl_ring_result_t res;
    CHECK(sl_ring_solve(&m, &rp[1], &l, &res, NULL, NULL, NULL, gv, NULL) == SL_OK);
    CHECK(sl_ring_prep_bolt_forces(&p, 0, &m, 1.7, &l, gv, 36, 1.08, 720, f1, &m1, &s1, NULL) == SL_OK);
    CHECK(sl_ring_bolt_forces(&a, &m, 1.7, &l, gv, 36, 1.08, 720, f2, &m2, &s2, NULL) == SL_OK);
    CHECK(memcmp(f1, f2, sizeof f1) == 0 && m1 == m2 && s1 == s2);
    sl_ring_bolt_map_t map; /* the map on the turned, varying, wavy ring: the same to rounding */
    CHECK(sl_ring_prep_bolt_map(&p, 0, &m, 1.7, 36, 1.08, 720, &map, NULL) == SL_OK);
    sl_ring_bolt_map_force(&map, &l, gv, &m2, &s2);
    CHECK_CLOSE(m2, m1, 1e-12, 0);
    CHECK(s2 == s1);
    sl_ring_bolt_map_free(&map);
    CHECK(sl_ring_prep_bolt_forces(&p, 1, &m, 0.0, &l, gv, 0, 1.08, 720, f1, &m1, &s1, &d) == SL_EINVAL);
    for (int t = 0; t < 4; t++) sl_ring_model_free(&rp[t]);
    sl_ring_prep_free(&p);
    free(gv);
}

/* the bolts' map (ring.h sl_ring_bolt_map_t) under pure M on a uniform structure, against the thin
 * ring on a Winkler foundation (Hetenyi, Beams on Elastic Foundation, 1946, the ring's harmonics
 * as test_bolt_forces writes them out): the balls' forces g_j from the flexible solve, the
 * structure's n-th harmonic k / (k + k_n) of theirs (n = 2 .. min(Z, n_b)/2), n = 1 the statics
 * -4 M cos psi / (n_b Db) (psi = 0 the side M presses down); a bolt at psi carries
 *   F(psi) = -4 M cos psi / (n_b Db) - (2 / n_b) sum_n k / (k + k_n) sum_j g_j cos n (psi - psi_j) */
static void test_bolt_map(void)
{
    int z = 60, nb = 36, np = 720;
    double db = 1.08, e = 207e9, k = 2e9, rad = 0.5;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t eb = beam_ring(k);
    eb.area = 0.0; /* no shear flexibility: the closed form's k_n */
    sl_ring_prep_t p;
    sl_ring_bolt_map_t map;
    sl_diag_t d;
    CHECK(sl_ring_prep_init(&p, &m, &eb, NULL, NULL) == SL_OK);
    CHECK(sl_ring_prep_bolt_map(&p, 0, &m, 0.0, 0, db, np, &map, &d) == SL_EINVAL); /* bad input first: no bolts */
    CHECK(sl_ring_prep_bolt_map(&p, 1, &m, 0.0, nb, db, np, &map, &d) == SL_EINVAL); /* a rigid ring */
    CHECK(sl_ring_prep_bolt_map(&p, 0, &m, 0.0, nb, db, np, &map, NULL) == SL_OK);
    sl_ring_model_t rm;
    sl_ring_result_t res;
    sl_raceway_load_t l = {0};
    l.m = 150e3;
    double gv[60], f[720], fmax_direct, psi_direct, fmax_map, psi_map;
    CHECK(sl_ring_model_init(&rm, &m, &eb, NULL, NULL) == SL_OK);
    rm.newton_max = 1; /* the caller's cap (ring.h newton_max): one step from the rigid start does not converge */
    CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, gv, &d) == SL_ECHECK);
    CHECK(res.iterations == 1 && res.residual > 1e-7);
    rm.newton_max = 0;
    CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, gv, NULL) == SL_OK);
    CHECK(res.iterations > 1 && res.residual < 1e-7);
    CHECK(sl_ring_bolt_forces(&eb, &m, 0.0, &l, gv, nb, db, np, f, &fmax_direct, &psi_direct, NULL) == SL_OK);
    sl_ring_bolt_map_force(&map, &l, gv, &fmax_map, &psi_map);
    double ei = e * eb.i_bending, gj = e / 2.6 * eb.torsion, rigid = 4.0 * l.m / (nb * db), worst = 0.0, hand_max = -INFINITY;
    for (int i = 0; i < np; i++) {
        double psi = 2.0 * PI * i / np, hand = -rigid * cos(psi);
        for (int n = 2; n <= 18; n++) {
            double nn = (double)n * n, kn = nn * (nn - 1.0) * (nn - 1.0) * ei * gj / (pow(rad, 4.0) * (ei + nn * gj));
            double sum = 0.0;
            for (int j = 0; j < z; j++) sum += gv[j] * cos(n * (psi - atan2(m.sin_psi[j], m.cos_psi[j])));
            hand -= 2.0 / nb * k / (k + kn) * sum;
        }
        worst = fmax(worst, fabs(f[i] - hand));
        hand_max = fmax(hand_max, hand);
    }
    CHECK(worst < 1e-9 * rigid);                          /* the direct forces: the closed form */
    CHECK_CLOSE(fmax_map, hand_max, 1e-9, 0);             /* the map's most loaded bolt: the same */
    CHECK_CLOSE(fmax_map, fmax_direct, 1e-12, 0);         /* and the direct one's to rounding */
    CHECK(psi_map == psi_direct && fabs(psi_map - PI) < 1e-12); /* opposite the pressed side */
    CHECK(fabs(fmax_map / rigid - 1.0) < 0.1 && fmax_map != rigid); /* cosine-distributed, the load zone's
                                                             harmonics a few per cent (printed) */
    printf("bolt map: pure M on a uniform structure, most loaded bolt %.4f kN, 4M/(n Db) %.4f kN (x %.4f); "
           "closed form to %.2g of it\n", fmax_map * 1e-3, rigid * 1e-3, fmax_map / rigid, worst / rigid);
    sl_ring_model_free(&rm);
    sl_ring_bolt_map_free(&map);
    sl_ring_prep_free(&p);
}


/* the classic bolted flange's neutral axis, written out here: a rigid circular flange of radius R
 * under a moment M (Fa = 0) on a support that takes compression with k_c per unit length and, where
 * it opens, tension through the bolts alone with k_o; rotating by phi about an axis at R cos a from
 * the centre, the support's force per radian is R k R phi (cos psi' - cos a) (psi' from the tension
 * side's middle), and
 *   sum of forces 0:   k_o (sin a - a cos a) = k_c (sin a + (pi - a) cos a)
 *   moment:            M = R^3 phi [k_o (a - sin a cos a) + k_c (pi - a + sin a cos a)]
 *   top bolt:          F = (2 pi / n_b) R^2 k_o phi (1 - cos a)
 * (the same equilibrium as the cracked annular section's neutral axis, and k_o = k_c gives a =
 * pi/2 and the rigid flange's F = 4 M / (n_b Db)).  The face opens over 2 a. */
static double flange_axis(double ko, double kc)
{
    double lo = 1e-9, hi = PI - 1e-9; /* k_o (sin a - a cos a) - k_c (sin a + (pi - a) cos a) rises from < 0 */
    for (int i = 0; i < 200; i++) {
        double a = 0.5 * (lo + hi), v = ko * (sin(a) - a * cos(a)) - kc * (sin(a) + (PI - a) * cos(a));
        if (v > 0.0) hi = a;
        else lo = a;
    }
    return 0.5 * (lo + hi);
}


/* the preloaded rigid flange by hand (numerically): the support's tension per radian at the
 * displacement delta = R phi (cos psi - cos a0) (psi from the tension side's middle) is R k_c delta
 * up to the opening c_open, beyond it c_open + R k_o (delta - c_open / (R k_c)); phi and the
 * neutral axis a0 from the sum of forces 0 and the moment M (nested bisections, the integrals by
 * the midpoint rule on 20000 points) */
static double flange_tension(double rad, double kc, double ko, double c_open, double phi, double ca0, double psi)
{
    double delta = rad * phi * (cos(psi) - ca0), t = rad * kc * delta;
    return t <= c_open ? t : c_open + rad * ko * (delta - c_open / (rad * kc));
}

static void flange_preloaded(double rad, double kc, double ko, double c_open, double mom, double *phi_out,
                             double *ca0_out)
{
    int n = 20000;
    double plo = 0.0, phi_hi = 1.0, ca0 = 0.0;
    while (1) { /* bracket phi */
        double lo = -1.0, hi = 1.0, sum = 0.0, mo = 0.0;
        for (int b = 0; b < 100; b++) { /* cos a0: the sum of forces falls as it rises */
            ca0 = 0.5 * (lo + hi), sum = 0.0;
            for (int i = 0; i < n; i++) sum += flange_tension(rad, kc, ko, c_open, phi_hi, ca0, 2.0 * PI * (i + 0.5) / n);
            if (sum > 0.0) lo = ca0;
            else hi = ca0;
        }
        for (int i = 0; i < n; i++) {
            double psi = 2.0 * PI * (i + 0.5) / n;
            mo += flange_tension(rad, kc, ko, c_open, phi_hi, ca0, psi) * rad * cos(psi) * 2.0 * PI / n;
        }
        if (mo > mom) break;
        phi_hi *= 2.0;
    }
    for (int a = 0; a < 60; a++) {
        double phi = 0.5 * (plo + phi_hi), lo = -1.0, hi = 1.0, mo = 0.0;
        for (int b = 0; b < 100; b++) {
            double sum = 0.0;
            ca0 = 0.5 * (lo + hi);
            for (int i = 0; i < n; i++) sum += flange_tension(rad, kc, ko, c_open, phi, ca0, 2.0 * PI * (i + 0.5) / n);
            if (sum > 0.0) lo = ca0;
            else hi = ca0;
        }
        for (int i = 0; i < n; i++) {
            double psi = 2.0 * PI * (i + 0.5) / n;
            mo += flange_tension(rad, kc, ko, c_open, phi, ca0, psi) * rad * cos(psi) * 2.0 * PI / n;
        }
        if (mo > mom) phi_hi = phi;
        else plo = phi;
        *phi_out = phi, *ca0_out = ca0;
    }
}

static void test_open_face(void)
{
    int z = 60, nb = 60, np = 1440, it;
    double db = 1.08, rad = 0.54, kbs = 2e9, phi = 0.3, mom = 400e3;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t r = beam_ring(1e16);
    r.i_bending = r.torsion = 10.0, r.area = 0.0, r.radius = rad; /* a rigid flange at the bolt circle */
    r.bolts = nb, r.bolt_stiffness = kbs * 2.0 * PI * rad / nb;
    double gv[60], f[1440], fl[1440], fmax, fmax_l, psi, arc;
    sl_raceway_load_t l = {0};
    l.m = mom;
    for (int j = 0; j < z; j++) /* the balls' forces: the moment M at the pitch radius, no Fa */
        gv[j] = 2.0 * mom / (z * 0.5) * m.cos_psi[j];
    sl_diag_t d;
    CHECK(sl_ring_bolt_forces_open(&r, &m, 0.0, &l, gv, nb, db, -1.0, phi, np, f, &fmax, &psi, &arc, &it, &d) ==
          SL_EINVAL); /* bad input first: an opening force below 0, a load factor outside (0, 1] */
    CHECK_CONTAINS(d.message, "open face");
    CHECK(sl_ring_bolt_forces_open(&r, &m, 0.0, &l, gv, nb, db, 0.0, 0.0, np, f, &fmax, &psi, &arc, &it, &d) ==
          SL_EINVAL);
    /* the bolts as stiff as the clamped joint (Phi = 1): nothing redistributes, the linear solution */
    CHECK(sl_ring_bolt_forces(&r, &m, 0.0, &l, gv, nb, db, np, fl, &fmax_l, &psi, NULL) == SL_OK);
    CHECK(sl_ring_bolt_forces_open(&r, &m, 0.0, &l, gv, nb, db, 0.0, 1.0, np, f, &fmax, &psi, &arc, &it, NULL) == SL_OK);
    CHECK_CLOSE(fmax, fmax_l, 1e-9, 0);
    CHECK_CLOSE(fmax_l, 4.0 * mom / (nb * db), 1e-4, 0);
    CHECK(fabs(arc - PI) < 4.0 * 2.0 * PI / 4096); /* opens over the tension half */
    /* Phi = 0.3: the open half softer, the neutral axis moves to the pressed side */
    double kc = 1.0 / (1.0 / 1e16 + 1.0 / kbs), ko = 1.0 / (1.0 / 1e16 + 1.0 / (phi * kbs));
    double a = flange_axis(ko, kc);
    double rot = mom / (pow(rad, 3.0) * (ko * (a - sin(a) * cos(a)) + kc * (PI - a + sin(a) * cos(a))));
    double hand = 2.0 * PI / nb * rad * rad * ko * rot * (1.0 - cos(a));
    CHECK(sl_ring_bolt_forces_open(&r, &m, 0.0, &l, gv, nb, db, 0.0, phi, np, f, &fmax, &psi, &arc, &it, NULL) == SL_OK);
    CHECK(fabs(arc - 2.0 * a) < 4.0 * 2.0 * PI / 4096);
    CHECK(a > 0.5 * PI + 0.1); /* the case is not the trivial one */
    CHECK_CLOSE(fmax, hand, 0.005, 0); /* the bolts resolve the harmonics n <= 30 of the kinked distribution */
    CHECK(fabs(psi - PI) < 1e-9);
    CHECK(it >= 2 && fmax < 0.9 * fmax_l); /* by hand 0.835 x: the softer open half spreads the tension */
    double sum = 0.0, mo = 0.0; /* the statics: every bolt's force sums to Fa = 0, their moment M */
    for (int i = 0; i < np; i++) sum += f[i] * nb / np, mo -= f[i] * nb / np * 0.5 * db * cos(2.0 * PI * i / np);
    CHECK(fabs(sum) < 1e-6 * hand * nb);
    CHECK_CLOSE(mo, mom, 1e-9, 0);
    printf("open face: neutral axis a = %.2f deg (hand %.2f), top bolt %.4g kN (hand %.4g, linear %.4g), %d passes\n",
           0.5 * arc * 180.0 / PI, a * 180.0 / PI, fmax * 1e-3, hand * 1e-3, fmax_l * 1e-3, it);
    /* a preload's opening force: the face opens over less (the tension up to f_open on the stiff joint) */
    double f_open = 0.3 * hand, arc_p, fmax_p;
    CHECK(sl_ring_bolt_forces_open(&r, &m, 0.0, &l, gv, nb, db, f_open, phi, np, f, &fmax_p, &psi, &arc_p, &it, NULL) ==
          SL_OK);
    printf("open face with f_open %.4g kN: arc %.1f deg, top bolt %.4g kN\n", f_open * 1e-3, arc_p * 180.0 / PI, fmax_p * 1e-3);
    CHECK(arc_p < arc && arc_p > 0.0 && fmax_p < fmax_l);
    double ph, ca0, c_open = f_open * nb / (2.0 * PI);
    flange_preloaded(rad, kc, ko, c_open, mom, &ph, &ca0);
    double hand_p = 2.0 * PI / nb * flange_tension(rad, kc, ko, c_open, ph, ca0, 0.0);
    double hand_arc = 2.0 * acos(ca0 + c_open / (rad * rad * kc * ph)); /* where R k_c delta = c_open */
    printf("open face, preloaded: hand arc %.1f deg, top bolt %.4g kN\n", hand_arc * 180.0 / PI, hand_p * 1e-3);
    CHECK(fabs(arc_p - hand_arc) < 4.0 * 2.0 * PI / 4096);
    CHECK_CLOSE(fmax_p, hand_p, 0.005, 0);
    sum = mo = 0.0; /* the statics hold as well */
    for (int i = 0; i < np; i++) sum += f[i] * nb / np, mo -= f[i] * nb / np * 0.5 * db * cos(2.0 * PI * i / np);
    CHECK(fabs(sum) < 1e-6 * hand * nb);
    CHECK_CLOSE(mo, mom, 1e-9, 0);
}

/* the open face's workspace (ring.h sl_ring_open_ws_t) reused over loads and angles, more angles than
 * it keeps (SL_RING_OPEN_ANGLES): each call's forces, arc and passes equal a fresh
 * sl_ring_bolt_forces_open's bit for bit (the reference: the call that builds everything anew), on a
 * soft sector between stiff webs and a wavy face (the ring's angle matters) */
static void test_open_workspace(void)
{
    int z = 40, nb = 12, np = 720, it, it_w;
    double db = 1.08, phi = 0.3, f_open = 5e3;
    sl_raceway_geometry_t g = slewing(z, 0.0);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t r = beam_ring(0.0);
    double pts[][2] = {{0, 5e9}, {45, 5e9}, {55, 5e8}, {125, 5e8}, {135, 5e9}};
    r.foundation_table.n = 5;
    for (int k = 0; k < 5; k++) r.foundation_table.angle[k] = pts[k][0] * PI / 180.0, r.foundation_table.value[k] = pts[k][1];
    r.wave_amplitude = 20e-6, r.wave_order = 3, r.radius = 0.54;
    r.bolts = nb, r.bolt_stiffness = 2e9 * 2.0 * PI * 0.54 / nb;
    sl_ring_open_ws_t ws;
    sl_diag_t d;
    CHECK(sl_ring_open_ws_init(&ws, &r, &m, 0.0, np, &d) == SL_EINVAL); /* phi outside (0, 1] */
    CHECK(sl_ring_open_ws_init(&ws, &r, &m, phi, np, NULL) == SL_OK);
    double gv[40], f[720], fw[720], fmax, fmax_w, psi, psi_w, arc, arc_w;
    int calls = SL_RING_OPEN_ANGLES + 8, opened = 0; /* 14 angles */
    for (int c = 0; c < calls; c++) {
        double angle = (c % 3 == 2 ? c - 2 : c) * 0.37; /* repeats an angle kept before, and overflows the slots */
        sl_raceway_load_t l = {0};
        l.m = 200e3 * (1.0 + 0.25 * c), l.fa = 50e3 * (c % 4);
        for (int j = 0; j < z; j++) gv[j] = l.fa / z + 2.0 * l.m / (z * 0.5) * m.cos_psi[j];
        CHECK(sl_ring_bolt_forces_open(&r, &m, angle, &l, gv, nb, db, f_open, phi, np, f, &fmax, &psi, &arc, &it, NULL) ==
              SL_OK);
        CHECK(sl_ring_open_ws_forces(&ws, &m, angle, &l, gv, nb, db, f_open, fw, &fmax_w, &psi_w, &arc_w, &it_w, NULL) ==
              SL_OK);
        CHECK(memcmp(f, fw, sizeof f) == 0 && fmax == fmax_w && psi == psi_w && arc == arc_w && it == it_w);
        opened += arc > 0.0;
    }
    CHECK(opened == calls); /* every call opens the face: the iterated path, not the closed one */
    sl_raceway_geometry_t g2 = slewing(z + 2, 0.0);
    sl_raceway_model_t m2;
    CHECK(sl_raceway_model_init(&m2, &g2, NULL) == SL_OK);
    sl_raceway_load_t l = {0};
    CHECK(sl_ring_open_ws_forces(&ws, &m2, 0.0, &l, gv, nb, db, f_open, fw, &fmax_w, &psi_w, &arc_w, &it_w, &d) ==
          SL_EINVAL); /* another ball count than the workspace's */
    CHECK_CONTAINS(d.message, "open face");
    sl_ring_open_ws_free(&ws);
    sl_ring_open_ws_free(&ws); /* freed twice: nothing */
}

/* a condensed stiffness (level 2) of a ring on a soft structure, the solve in x + w (ring.h; issue 27):
 * 96 nodes, the ring's discrete stiffness circulant with eigenvalues h (k + k_n) per harmonic n (h =
 * 2 pi R / 96 a node's length; k_n a b x 0.75 b ring's out-of-plane harmonic stiffness, ring.h's
 * formula, k_0 = k_1 = 0: a ring on a Winkler foundation, Hetenyi), the 60 balls between the nodes.
 * References: the solve in w alone (modes 0) is the same physics for a condensed ring (its modes are
 * axial fields at the nodes, none in x): where it converges (k = 1e9 N/m^2) the two agree to 1e-9; the
 * structure's axial statics: the balls' axial forces on the rings sum to Fa; convergence: SL_OK at a
 * residual below 1e-10 in a few steps, where the solve in w alone stalls: a 1 x 0.75 m ring on 1 N/mm per
 * mm (1e6 N/m^2), its C^-1 cancelling the body's travel to rounding, ends at a residual of 6.8e-6 of the
 * load (its rounding rule, said SL_OK); the same structure given as its compliance (split from the
 * compliance's inverse at the nodes) gives the same Qmax to 1e-5. */
static void condensed_circulant(double k, double side, double *kmat, double *angle, int n)
{
    double area, ib, tor, e = 207e9, gm = 207e9 / 2.6, rr = 0.5, h = 2.0 * PI * rr / n;
    sl_ring_rectangle(side, 0.75 * side, &area, &ib, &tor, NULL);
    for (int i = 0; i < n; i++) angle[i] = 2.0 * PI * i / n;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double v = 0.0;
            for (int q = 0; q < n; q++) {
                int hn = q <= n / 2 ? q : n - q;
                double n2 = (double)hn * hn;
                double kn = n2 * (n2 - 1.0) * (n2 - 1.0) * e * ib * gm * tor / (pow(rr, 4.0) * (e * ib + n2 * gm * tor));
                v += h * (k + kn) * cos(2.0 * PI * q * (i - j) / n) / n;
            }
            kmat[(size_t)i * n + j] = v;
        }
}

static void test_soft_condensed(void)
{
    enum { N = 96 };
    sl_raceway_geometry_t g = slewing(60, 0.0002);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_raceway_load_t l = combined();
    static double kmat[N * N], angle[N];
    sl_ring_t r, rigid;
    memset(&r, 0, sizeof r), memset(&rigid, 0, sizeof rigid);
    r.kind = SL_RING_CONDENSED, r.nodes = N, r.node_angle = angle, r.stiffness = kmat;
    sl_ring_model_t rm;
    sl_ring_result_t split, alone;
    double f[60];
    /* k = 1e9: both solves converge, the same */
    condensed_circulant(1e9, 0.08, kmat, angle, N);
    CHECK(sl_ring_model_init(&rm, &m, &r, &rigid, NULL) == SL_OK && rm.modes == 3);
    CHECK(sl_ring_solve(&m, &rm, &l, &split, NULL, NULL, NULL, f, NULL) == SL_OK && split.residual < 1e-10);
    rm.modes = 0;
    CHECK(sl_ring_solve(&m, &rm, &l, &alone, NULL, NULL, NULL, NULL, NULL) == SL_OK);
    rm.modes = 3;
    CHECK_CLOSE(split.q_max, alone.q_max, 1e-9, 0);
    CHECK(fabs(split.ratio - 1.0) > 0.01); /* the structure matters (0.94 x the rigid Qmax) */
    double sum = 0.0;
    for (int j = 0; j < 60; j++) sum += f[j];
    CHECK_CLOSE(sum, l.fa, 1e-9, 0);
    sl_ring_model_free(&rm);
    /* a 1 x 0.75 m ring on 1e6 N/m^2: the solve in w alone stalls, the split converges */
    condensed_circulant(1e6, 1.0, kmat, angle, N);
    CHECK(sl_ring_model_init(&rm, &m, &r, &rigid, NULL) == SL_OK && rm.modes == 3);
    int st = sl_ring_solve(&m, &rm, &l, &split, NULL, NULL, NULL, f, NULL);
    CHECK(st == SL_OK && split.residual < 1e-10 && split.iterations <= 12);
    rm.modes = 0;
    int st0 = sl_ring_solve(&m, &rm, &l, &alone, NULL, NULL, NULL, NULL, NULL);
    rm.modes = 3;
    CHECK(st0 != SL_OK || alone.residual > 1e-6); /* its rounding rule ends it at 6.8e-6 of the load, SL_OK */
    sum = 0.0;
    for (int j = 0; j < 60; j++) sum += f[j];
    CHECK_CLOSE(sum, l.fa, 1e-9, 0);
    printf("soft condensed structure (1 x 0.75 m ring on 1e6 N/m^2): split %d iterations, residual %.2g; in w alone "
           "status %d, %d iterations, residual %.2g\n", split.iterations, split.residual, st0, alone.iterations,
           alone.residual);
    sl_ring_model_free(&rm);
    /* a 0.3 x 0.225 m ring on 1e6 N/m^2 as a stiffness and as its compliance (the test's own Gauss-Jordan
     * inverse): the compliance split from its inverse, the same solution to the inversions' rounding */
    condensed_circulant(1e6, 0.3, kmat, angle, N);
    static double cmat[N * N];
    CHECK(gauss_jordan_inverse(kmat, N, cmat));
    sl_ring_t rc = r;
    rc.stiffness = cmat, rc.compliance = 1;
    sl_ring_result_t fromc;
    CHECK(sl_ring_model_init(&rm, &m, &r, &rigid, NULL) == SL_OK && rm.modes == 3);
    CHECK(sl_ring_solve(&m, &rm, &l, &split, NULL, NULL, NULL, NULL, NULL) == SL_OK && split.residual < 1e-10);
    sl_ring_model_free(&rm);
    CHECK(sl_ring_model_init(&rm, &m, &rc, &rigid, NULL) == SL_OK && rm.modes == 3);
    CHECK(sl_ring_solve(&m, &rm, &l, &fromc, NULL, NULL, NULL, NULL, NULL) == SL_OK && fromc.residual < 1e-10);
    CHECK_CLOSE(fromc.q_max, split.q_max, 1e-5, 0);
    printf("soft condensed structure as its compliance: Qmax %.9g N, from the stiffness %.9g N\n", fromc.q_max,
           split.q_max);
    sl_ring_model_free(&rm);
}

/* a ring stiff against a soft structure, the solve in x + w (ring.h; issue 27), swept over 0.01 ... 1e9
 * N/mm per mm (1e4 ... 1e15 N/m^2).  References:
 *   statics by hand: a rigid ring on a uniform Winkler foundation k resists a lift of its balls by
 *   2 pi R k and a tilt of axial amplitude 1 at the balls (cos psi) by pi R k (R int k cos^2 dtheta):
 *   the split's mode stiffness S = diag(2 pi R k, pi R k, pi R k) and no elastic part (a uniform
 *   foundation decouples the harmonics, Hetenyi); the modes move the body as x's lift and tilts
 *   (R = Dpw/2: x0 = a0, x2 = a1); the structures then move by both rings' sinking Fa / (2 pi R k)
 *   and turn M / (pi k R^3), at any turn of the rings;
 *   raceway.c's rigid solution: a ring of I = J = 1e6 m^4 (k_2 ~ 2e19 N/m^2) moves on any structure as a
 *   body, its element loads the rigid rings' to 1e-9 (the solve in w alone took the body's tilt as an
 *   axial field: 340 x the rigid Qmax at 0.01 N/mm per mm);
 *   the solve in w alone (modes 0), an independent formulation: where the body's tilt on the structure
 *   vanishes the two agree, their difference (the tilt's radial part, zeta x2) falling as 1 / k;
 *   convergence: SL_OK at a residual below 1e-10 (no stall rule in the split solve) in a few steps. */
static void test_soft_structure(void)
{
    sl_raceway_geometry_t g = slewing(60, 0.0002);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_raceway_load_t l = combined();
    sl_ring_model_t rm;
    sl_ring_result_t res;
    /* the split at a uniform structure: the statics */
    double k = 1e6, radius = 0.5;
    sl_ring_t big = beam_ring(k);
    big.i_bending = big.torsion = 1e6, big.area = 0.0; /* k_2 ~ 2e19 N/m^2 */
    CHECK(sl_ring_model_init(&rm, &m, &big, &big, NULL) == SL_OK);
    CHECK(rm.modes == 6);
    if (rm.modes == 6) {
        double expect[3] = {2.0 * PI * radius * k, PI * radius * k, PI * radius * k}, worst = 0.0;
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 6; b++)
                CHECK_CLOSE(rm.mode_stiffness[a * 6 + b], a == b ? expect[a % 3] : 0.0, 1e-9, 1e-9 * expect[0]);
        for (int i = 0; i < 6 * 60; i++) worst = fmax(worst, fabs(rm.mode_shape[i]));
        CHECK(worst < 1e-9);
        CHECK(rm.mode_rigid[0] == 1.0 && rm.mode_rigid[3 * 5] == 1.0);
        CHECK(rm.mode_rigid[5 + 2] == 1.0 && rm.mode_rigid[10 + 4] == 1.0); /* R = Dpw/2: x2 = a */
    }
    sl_ring_model_free(&rm);
    /* the structures' displacement: both rigid rings sink by Fa / (2 pi R k) and turn by M / (pi k R^3) on
     * their foundations (statics above), the contacts the rigid rings'; the same with the rings turned */
    for (int t = 0; t < 2; t++) {
        double turned[2] = {t ? 0.9 : 0.0, t ? -2.3 : 0.0};
        CHECK(sl_ring_model_init_at(&rm, &m, &big, &big, turned, NULL) == SL_OK && rm.modes == 6);
        sl_raceway_load_t lt = l;
        lt.m_t = 50e3, lt.fr_t = 5e3;
        CHECK(sl_ring_solve(&m, &rm, &lt, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        CHECK_CLOSE(res.disp.axial - res.rigid.disp.axial, 2.0 * lt.fa / (2.0 * PI * radius * k), 1e-9, 0);
        CHECK_CLOSE(res.disp.tilt - res.rigid.disp.tilt, 2.0 * lt.m / (PI * k * pow(radius, 3.0)), 1e-9, 0);
        CHECK_CLOSE(res.disp.tilt_t - res.rigid.disp.tilt_t, 2.0 * lt.m_t / (PI * k * pow(radius, 3.0)), 1e-9, 0);
        CHECK_CLOSE(res.disp.radial, res.rigid.disp.radial, 1e-9, 0);
        CHECK_CLOSE(res.q_max, res.rigid.q_max, 1e-9, 0);
        sl_ring_model_free(&rm);
    }
    /* the sweep: a stiff body on any structure is the rigid solution; 1 m and 80 mm rings converge */
    for (int kind = 0; kind < 3; kind++) {
        double worst_res = 0.0;
        int worst_it = 0;
        for (double kf = 1e4; kf < 2e15; kf *= 10.0) {
            sl_ring_t r = beam_ring(kf);
            if (kind == 0) r.i_bending = r.torsion = 1e6, r.area = 0.0;
            if (kind == 1) sl_ring_rectangle(1.0, 1.0, &r.area, &r.i_bending, &r.torsion, NULL);
            CHECK(sl_ring_model_init(&rm, &m, &r, &r, NULL) == SL_OK);
            CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK);
            worst_res = fmax(worst_res, res.residual);
            worst_it = res.iterations > worst_it ? res.iterations : worst_it;
            if (kind == 0) CHECK_CLOSE(res.q_max, res.rigid.q_max, 1e-9, 0);
            sl_ring_model_free(&rm);
        }
        printf("soft structure sweep (ring %s): 1e4 ... 1e15 N/m^2, largest residual %.2g, at most %d iterations\n",
               kind == 0 ? "I = J = 1e6 m^4" : kind == 1 ? "1 x 1 m" : "80 x 60 mm", worst_res, worst_it);
        CHECK(worst_res < 1e-10);
        CHECK(worst_it <= 12);
    }
    /* the solve in w alone, where the body's tilt vanishes: the same to its radial part, falling as 1 / k */
    double diff[2];
    for (int i = 0; i < 2; i++) {
        big.foundation = i == 0 ? 1e12 : 1e13;
        CHECK(sl_ring_model_init(&rm, &m, &big, &big, NULL) == SL_OK && rm.modes == 6);
        sl_ring_result_t split, alone;
        CHECK(sl_ring_solve(&m, &rm, &l, &split, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        rm.modes = 0;
        CHECK(sl_ring_solve(&m, &rm, &l, &alone, NULL, NULL, NULL, NULL, NULL) == SL_OK);
        rm.modes = 6;
        diff[i] = split.q_max / alone.q_max - 1.0;
        CHECK(fabs(diff[i]) < 1e-6);
        sl_ring_model_free(&rm);
    }
    CHECK_CLOSE(diff[0] / diff[1], 10.0, 0.1, 0);
    /* a stiff body on a varying soft structure turned to the load (its modes' tilts turn with it): rigid */
    sl_ring_t tab = big;
    tab.foundation = 0.0;
    tab.foundation_table.n = 4;
    for (int i = 0; i < 4; i++) tab.foundation_table.angle[i] = i * PI / 2.0, tab.foundation_table.value[i] = i == 1 ? 1e5 : 1e7;
    double turn[2] = {0.7, 2.1};
    CHECK(sl_ring_model_init_at(&rm, &m, &tab, &tab, turn, NULL) == SL_OK && rm.modes == 6);
    CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK && res.residual < 1e-10);
    CHECK_CLOSE(res.q_max, res.rigid.q_max, 1e-9, 0);
    sl_ring_model_free(&rm);
    /* a ring soft against its structure (the soft-sector case's 80 x 70 mm on 1e9): split as well */
    sl_ring_t soft = beam_ring(1e9);
    CHECK(sl_ring_model_init(&rm, &m, &soft, NULL, NULL) == SL_OK && rm.modes == 3);
    sl_ring_model_free(&rm);
}

/* one physics for every level-1 ring (issue 27): the split used to switch on where the ring's k_2 passed
 * its structure's k, the solve in w alone below, and Qmax jumped there by the body tilt's radial part.
 * References: k_2 by hand from ring.h's formula (k_n = n^2 (n^2 - 1)^2 EI GJ / (R^4 (EI + n^2 GJ)), shear
 * R^2 / (n^2 kappa G A) in series; E 207 GPa, G = E / 2.6); Qmax is smooth in k (an independent statement:
 * the contacts' and the foundation's energies are smooth in k), so each side's linear extrapolation to k_2
 * from two points at k_2 (1 -+ d), (1 -+ 2 d) meets the other's to second order, d^2 = 1e-6 times Qmax's
 * curvature (measured 3e-11), against the old switch's jump (the two solves at k_2, measured here: above 1e-4 of Qmax). */
static void test_split_continuity(void)
{
    sl_raceway_geometry_t g = slewing(60, 0.0002);
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_raceway_load_t l = combined();
    sl_ring_t r = beam_ring(1.0);
    double e = 207e9, gm = e / 2.6, radius = 0.5, ei = e * r.i_bending, gj = gm * r.torsion;
    double k2 = 4.0 * 9.0 * ei * gj / (pow(radius, 4.0) * (ei + 4.0 * gj)); /* ring.h, n = 2 */
    k2 = 1.0 / (1.0 / k2 + radius * radius / (4.0 * (5.0 / 6.0) * gm * r.area)); /* Timoshenko in series */
    double d = 1e-3, q[5], jump = 0.0;
    for (int i = 0; i < 5; i++) {
        sl_ring_model_t rm;
        sl_ring_result_t res, alone;
        r.foundation = k2 * (1.0 + (i - 2) * d);
        CHECK(sl_ring_model_init(&rm, &m, &r, NULL, NULL) == SL_OK && rm.modes == 3);
        CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK && res.residual < 1e-10);
        q[i] = res.q_max;
        if (i == 2) { /* the old switch's two sides at k_2: the split and the solve in w alone */
            rm.modes = 0;
            CHECK(sl_ring_solve(&m, &rm, &l, &alone, NULL, NULL, NULL, NULL, NULL) == SL_OK);
            jump = fabs(alone.q_max / res.q_max - 1.0);
        }
        sl_ring_model_free(&rm);
    }
    double left = 2.0 * q[1] - q[0], right = 2.0 * q[3] - q[4]; /* each side extrapolated to k_2 */
    printf("split continuity at k_2 = %.4g N/m^2: Qmax %.6f N, sides' extrapolations %.3g and %.3g of it apart from "
           "it, the old switch's jump %.3g\n", k2, q[2], left / q[2] - 1.0, right / q[2] - 1.0, jump);
    CHECK(fabs(left / right - 1.0) < 1e-9);
    CHECK(fabs(left / q[2] - 1.0) < 1e-9);
    CHECK(jump > 1e-4);
}

/* the modes cannot be split where the elastic harmonics (2 nh - 2 = 510 at the cap nh = 256) are fewer than
 * the balls: C_e = phi_e' K_ee^-1 phi_e (Z x Z) has rank 510 < Z = 512, not definite (linear algebra), and
 * the model keeps the solve in w alone (modes 0); at Z = 256 (two elastic harmonics a ball, the cap's
 * last 2 Z) the split holds on soft, middling and stiff structures */
static void test_split_too_many_balls(void)
{
    sl_raceway_geometry_t g = slewing(512, 0.0002);
    g.pitch_diameter = 8.0;
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t r = beam_ring(1e9);
    sl_ring_model_t rm;
    CHECK(sl_ring_model_init(&rm, &m, &r, NULL, NULL) == SL_OK);
    CHECK(rm.modes == 0 && rm.mode_shape == NULL && rm.elastic_stiffness == NULL);
    sl_ring_model_free(&rm);
    g.balls = 256, g.pitch_diameter = 4.0;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    for (double k = 1e4; k < 2e15; k *= 1e5) {
        r.foundation = k;
        CHECK(sl_ring_model_init(&rm, &m, &r, NULL, NULL) == SL_OK && rm.modes == 3);
        sl_ring_model_free(&rm);
    }
}


/* the tie rule (raceway.h sl_raceway_tie_before) on the flexible rings and the bolts, its expectations
 * the rule as raceway.h states it: a uniform structure under a pure thrust loads every ball alike, the
 * ball nearest psi = 0 (by hand: psi_j = 0.3 + 2 pi j / 61, j = 58 at 0.3 - 6 pi / 61 = -0.0090) is
 * named; bolts' forces of two equal maxima at +-60 deg: the one at +60 deg, at 170 and -60 deg: -60 deg */
static void test_tie_rule(void)
{
    sl_raceway_geometry_t g = slewing(61, 0.0);
    g.first_ball_angle = 0.3;
    sl_raceway_model_t m;
    CHECK(sl_raceway_model_init(&m, &g, NULL) == SL_OK);
    sl_ring_t r = beam_ring(1e9);
    sl_ring_model_t rm;
    CHECK(sl_ring_model_init(&rm, &m, &r, &r, NULL) == SL_OK);
    sl_raceway_load_t l = {1e6, 0, 0, 0, 0};
    sl_ring_result_t res;
    CHECK(sl_ring_solve(&m, &rm, &l, &res, NULL, NULL, NULL, NULL, NULL) == SL_OK);
    CHECK(res.q_max_ball == 58 && res.q_max_pair == 1);
    CHECK_CLOSE(res.q_max_psi, 0.3 - 6 * PI / 61, 1e-12, 1e-12);
    sl_ring_model_free(&rm);
    enum { POINTS = 360 };
    double f[POINTS], arc, span, centre;
    for (int i = 0; i < POINTS; i++) /* two equal maxima at 60 and 300 deg (cos 3 psi's peaks at 0 lower) */
        f[i] = 1000.0 * cos(3.0 * 2.0 * PI * i / POINTS) - (i == 0 ? 1.0 : 0.0);
    f[60] = f[300] = 2000.0, f[180] = 1999.0;
    CHECK(sl_ring_lift_off(f, POINTS, 5000.0, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(centre, 60.0 * PI / 180.0, 1e-12, 0);
    f[60] = 1000.0, f[170] = 2000.0; /* equal maxima at 170 and 300 deg: the nearer the pressed side, -60 deg */
    CHECK(sl_ring_lift_off(f, POINTS, 5000.0, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(centre, 300.0 * PI / 180.0, 1e-12, 0);
    f[170] = 1000.0, f[60] = 2000.0;
    f[300] = 2000.0 * (1.0 + 1e-12); /* within the tie of the largest: the same bolt */
    CHECK(sl_ring_lift_off(f, POINTS, 5000.0, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(centre, 60.0 * PI / 180.0, 1e-12, 0);
    f[300] = 2000.0 * (1.0 + 1e-6); /* beyond it: the larger */
    CHECK(sl_ring_lift_off(f, POINTS, 5000.0, &arc, &span, &centre, NULL) == SL_OK);
    CHECK_CLOSE(centre, 300.0 * PI / 180.0, 1e-12, 0);
}

int main(void)
{
    test_lift_off();
    test_condensed_lift_off();
    test_inplane_pinch();
    test_inplane_stiffness();
    test_inplane_rigid_limit();
    test_inplane_radial_zone();
    test_inplane_hoop();
    test_bolt_forces();
    test_stiff_structure();
    test_read_condensed();
    test_condensed_interpolation();
    test_bad_input();
    test_section();
    test_point_load();
    test_rigid_limit();
    test_varying_structure();
    test_waviness();
    test_load_frame();
    test_lower_frame_slewing();
    test_frame_symmetry();
    test_frame_condensed();
    test_prepared_rings();
    test_open_face();
    test_open_workspace();
    test_bolt_map();
    test_soft_structure();
    test_soft_condensed();
    test_read_bolt_block();
    test_split_continuity();
    test_split_too_many_balls();
    test_tie_rule();
    return check_report("test_ring");
}
