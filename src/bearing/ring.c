/* SPDX-License-Identifier: Apache-2.0 */
/* ring.c — flexible rings and their structures (ring.h): the rings' compliance at the ball
 * positions (level 1: curved beam on a Winkler foundation, harmonics; level 2: a condensed
 * finite-element matrix) and the raceway equilibrium on them. */
#include "ring.h"

#include "base.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STEEL_NU 0.3
#define SHEAR_KAPPA (5.0 / 6.0) /* Timoshenko's shear coefficient of a rectangle [textbook] */
#define HARMONICS_MIN 64
#define HARMONICS_MAX 256
#define GRID_MIN 4096            /* trapezoidal points around the circumference */
#define GRID_BLOCK 4             /* grid points whose harmonics' recurrences run side by side (beam_system_k) */
#define NEWTON_MAX 200
#define NDOF 5

/* ---------------------------------------------------------------- dense linear algebra */

/* Cholesky factor of the n x n symmetric a (row-major, lower triangle overwritten): 0 if not
 * positive definite */
static int cholesky(double *a, int n)
{
    for (int j = 0; j < n; j++) {
        double d = a[(size_t)j * n + j];
        for (int k = 0; k < j; k++) d -= a[(size_t)j * n + k] * a[(size_t)j * n + k];
        if (!(d > 0.0)) return 0;
        d = sqrt(d);
        a[(size_t)j * n + j] = d;
        const double *rj = a + (size_t)j * n;
        int i = j + 1;
        for (; i + 3 < n; i += 4) { /* four rows' sums side by side: each in its own order (the same bits) */
            const double *r0 = a + (size_t)i * n, *r1 = r0 + n, *r2 = r1 + n, *r3 = r2 + n;
            double s0 = r0[j], s1 = r1[j], s2 = r2[j], s3 = r3[j];
            for (int k = 0; k < j; k++) {
                s0 -= r0[k] * rj[k];
                s1 -= r1[k] * rj[k];
                s2 -= r2[k] * rj[k];
                s3 -= r3[k] * rj[k];
            }
            a[(size_t)i * n + j] = s0 / d;
            a[(size_t)(i + 1) * n + j] = s1 / d;
            a[(size_t)(i + 2) * n + j] = s2 / d;
            a[(size_t)(i + 3) * n + j] = s3 / d;
        }
        for (; i < n; i++) {
            double s = a[(size_t)i * n + j];
            const double *ri = a + (size_t)i * n;
            for (int k = 0; k < j; k++) s -= ri[k] * rj[k];
            a[(size_t)i * n + j] = s / d;
        }
    }
    return 1;
}

/* back substitution (L' x = b) with the leading n x n block of a Cholesky factor of row stride ld */
static void upper_solve_ld(const double *l, int n, int ld, double *b)
{
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int k = i + 1; k < n; k++) s -= l[(size_t)k * ld + i] * b[k];
        b[i] = s / l[(size_t)i * ld + i];
    }
}

/* solve L L' x = b in place with the factor of cholesky() */
static void cholesky_solve(const double *l, int n, double *b)
{
    for (int i = 0; i < n; i++) {
        double s = b[i];
        for (int k = 0; k < i; k++) s -= l[(size_t)i * n + k] * b[k];
        b[i] = s / l[(size_t)i * n + i];
    }
    upper_solve_ld(l, n, n, b);
}

/* cholesky_solve for m right-hand sides at once with the leading n x n block of a factor of row stride
 * ld: b is n x m, row i the i-th entries of all m; each column sees cholesky_solve's operations in its
 * order (the same bits), the rows contiguous; lower_solve_many_ld its forward half, L y = b */
/* row i of lower_solve_many_ld: its updates by the rows k = k0 .. i - 1 (those before k0 made), then its pivot */
static void lower_row_finish(const double *l, int ld, double *b, int m, int i, int k0)
{
    double *bi = b + (size_t)i * m;
    for (int k = k0; k < i; k++) {
        double lik = l[(size_t)i * ld + k];
        const double *bk = b + (size_t)k * m;
        for (int j = 0; j < m; j++) bi[j] -= lik * bk[j];
    }
    double d = l[(size_t)i * ld + i];
    for (int j = 0; j < m; j++) bi[j] /= d;
}

/* four rows at a time: the rows before the four update all four as each is read (a fourth of the reads),
 * then the four finish in order; every entry sees the updates in k's order (the same bits) */
static void lower_solve_many_ld(const double *l, int n, int ld, double *b, int m)
{
    int i0 = 0;
    for (; i0 + 3 < n; i0 += 4) {
        double *b0 = b + (size_t)i0 * m, *b1 = b0 + m, *b2 = b1 + m, *b3 = b2 + m;
        const double *l0 = l + (size_t)i0 * ld, *l1 = l0 + ld, *l2 = l1 + ld, *l3 = l2 + ld;
        for (int k = 0; k < i0; k++) {
            const double *bk = b + (size_t)k * m;
            double a0 = l0[k], a1 = l1[k], a2 = l2[k], a3 = l3[k];
            for (int j = 0; j < m; j++) {
                double v = bk[j];
                b0[j] -= a0 * v;
                b1[j] -= a1 * v;
                b2[j] -= a2 * v;
                b3[j] -= a3 * v;
            }
        }
        for (int i = i0; i < i0 + 4; i++) lower_row_finish(l, ld, b, m, i, i0);
    }
    for (; i0 < n; i0++) lower_row_finish(l, ld, b, m, i0, 0);
}

static void cholesky_solve_many_ld(const double *l, int n, int ld, double *b, int m)
{
    lower_solve_many_ld(l, n, ld, b, m);
    for (int i = n - 1; i >= 0; i--) {
        double *bi = b + (size_t)i * m;
        for (int k = i + 1; k < n; k++) {
            double lki = l[(size_t)k * ld + i];
            const double *bk = b + (size_t)k * m;
            for (int j = 0; j < m; j++) bi[j] -= lki * bk[j];
        }
        double d = l[(size_t)i * ld + i];
        for (int j = 0; j < m; j++) bi[j] /= d;
    }
}

/* the inverse of the symmetric positive definite a (n x n) into inv; 0 if not definite */
static int spd_inverse(const double *a, int n, double *inv, double *work)
{
    memcpy(work, a, sizeof(double) * (size_t)n * n);
    if (!cholesky(work, n)) return 0;
    double *col = malloc(sizeof(double) * (size_t)n);
    if (!col) return -1;
    for (int j = 0; j < n; j++) {
        memset(col, 0, sizeof(double) * (size_t)n);
        col[j] = 1.0;
        cholesky_solve(work, n, col);
        for (int i = 0; i < n; i++) inv[(size_t)i * n + j] = col[i];
    }
    free(col);
    for (int i = 0; i < n; i++) /* exactly symmetric */
        for (int j = 0; j < i; j++) {
            double s = 0.5 * (inv[(size_t)i * n + j] + inv[(size_t)j * n + i]);
            inv[(size_t)i * n + j] = inv[(size_t)j * n + i] = s;
        }
    return 1;
}

/* ---------------------------------------------------------------- sections and validation */

int sl_ring_rectangle(double width, double height, double *area, double *i_bending, double *torsion,
                      sl_diag_t *diag)
{
    if (!(width > 0.0) || !(height > 0.0) || !isfinite(width) || !isfinite(height))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "ring section: width %g m and height %g m must be above 0",
                           width, height);
    double a = fmax(width, height), b = fmin(width, height);
    *area = width * height;
    *i_bending = width * height * height * height / 12.0; /* b h^3/12 about the radial axis: bending out of plane */
    *torsion = a * b * b * b * (1.0 / 3.0 - 0.21 * (b / a) * (1.0 - pow(b / a, 4.0) / 12.0)); /* Roark 10.7 case 4 */
    return SL_OK;
}

/* linear interpolation in a periodic table (angles ascending in [0, 2 pi)) */
static double table_at(const sl_ring_table_t *t, double theta)
{
    if (t->n == 1) return t->value[0];
    double th = fmod(theta, 2.0 * SL_PI);
    if (th < 0.0) th += 2.0 * SL_PI;
    int hi = 0;
    while (hi < t->n && t->angle[hi] <= th) hi++;
    int lo = hi - 1;
    double a_lo, a_hi, v_lo, v_hi;
    if (lo < 0) { /* before the first point: from the last, one turn back */
        a_lo = t->angle[t->n - 1] - 2.0 * SL_PI;
        v_lo = t->value[t->n - 1];
    } else {
        a_lo = t->angle[lo];
        v_lo = t->value[lo];
    }
    if (hi >= t->n) {
        a_hi = t->angle[0] + 2.0 * SL_PI;
        v_hi = t->value[0];
    } else {
        a_hi = t->angle[hi];
        v_hi = t->value[hi];
    }
    return v_lo + (v_hi - v_lo) * (th - a_lo) / (a_hi - a_lo);
}

static int check_table(const sl_ring_table_t *t, const char *field, int positive, sl_diag_t *diag)
{
    if (t->n < 1 || t->n > SL_RING_MAX_POINTS)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s: %d points; allowed 1 ... %d", field, t->n, SL_RING_MAX_POINTS);
    for (int i = 0; i < t->n; i++) {
        if (!(t->angle[i] >= 0.0 && t->angle[i] < 2.0 * SL_PI) || (i > 0 && !(t->angle[i] > t->angle[i - 1])))
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s: the angles must ascend in 0 ... 360 deg (point %d)",
                               field, i + 1);
        if (!isfinite(t->value[i]) || (positive && !(t->value[i] > 0.0)))
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s: value %g at point %d must be %s", field, t->value[i],
                               i + 1, positive ? "above 0" : "finite");
    }
    return SL_OK;
}

static int validate(const sl_ring_t *r, const char *name, sl_diag_t *diag)
{
    if (r->kind == SL_RING_RIGID) return SL_OK;
    if (r->kind == SL_RING_CONDENSED) {
        if (r->nodes < 3 || r->nodes > SL_RING_MAX_NODES || !r->node_angle || !r->stiffness)
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: a condensed matrix needs 3 ... %d nodes", name,
                               SL_RING_MAX_NODES);
        for (int i = 0; i < r->nodes; i++)
            if (!(r->node_angle[i] >= 0.0 && r->node_angle[i] < 2.0 * SL_PI) ||
                (i > 0 && !(r->node_angle[i] > r->node_angle[i - 1])))
                return sl_diag_set(diag, SL_EINVAL, NULL, 0,
                                   "%s ring: the condensed matrix's node angles must ascend in 0 ... 360 deg", name);
    } else {
        if (!(r->i_bending > 0.0) || !(r->torsion > 0.0) || !isfinite(r->i_bending) || !isfinite(r->torsion))
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: the section's I and J must be above 0", name);
        if (!(r->area >= 0.0) || !(r->radius >= 0.0) || !(r->youngs_modulus >= 0.0) || !(r->shear_modulus >= 0.0))
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: area, radius and moduli must not be negative", name);
        if (r->foundation_table.n > 0) {
            int st = check_table(&r->foundation_table, "structure stiffness table", 1, diag);
            if (st) return st;
        } else if (!(r->foundation > 0.0) || !isfinite(r->foundation)) {
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: the structure's stiffness must be above 0", name);
        }
        if (!(r->radial_foundation >= 0.0) || !isfinite(r->radial_foundation) || !(r->i_inplane >= 0.0) ||
            !isfinite(r->i_inplane))
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: the radial stiffness and the in-plane I must not be "
                               "negative", name);
        if (r->bolt_stiffness < 0.0 || (r->bolt_stiffness > 0.0 && r->bolts < 1))
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: bolt stiffness needs the number of bolts", name);
    }
    if (r->flatness.n > 0) return check_table(&r->flatness, "flatness table", 0, diag);
    if (!isfinite(r->wave_amplitude) || r->wave_order < 0 || r->wave_order > 1000)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: waviness order %d must be 0 ... 1000", name,
                           r->wave_order);
    return SL_OK;
}

/* ---------------------------------------------------------------- level 1: the beam on its foundation */

static double ring_radius(const sl_ring_t *r, double fallback) { return r->radius > 0.0 ? r->radius : fallback; }

/* the free ring's axial stiffness of harmonic n per unit length, N/m^2 (ring.h) */
static double ring_harmonic(const sl_ring_t *r, double radius, int n)
{
    if (n < 2) return 0.0;
    double e = r->youngs_modulus > 0.0 ? r->youngs_modulus : SL_STEEL_YOUNGS_MODULUS;
    double g = r->shear_modulus > 0.0 ? r->shear_modulus : e / (2.0 * (1.0 + STEEL_NU));
    double ei = e * r->i_bending, gj = g * r->torsion, nn = (double)n * n, r4 = pow(radius, 4.0);
    double k = nn * (nn - 1.0) * (nn - 1.0) * ei * gj / (r4 * (ei + nn * gj)); /* out-of-plane ring, bending + twist */
    if (r->area > 0.0) /* Timoshenko: the shear flexibility R^2 / (n^2 kappa G A) in series */
        k = 1.0 / (1.0 / k + radius * radius / (nn * SHEAR_KAPPA * g * r->area));
    return k;
}

double sl_ring_inplane_stiffness(const sl_ring_t *r, double radius, int n)
{
    double e = r->youngs_modulus > 0.0 ? r->youngs_modulus : SL_STEEL_YOUNGS_MODULUS;
    double g = r->shear_modulus > 0.0 ? r->shear_modulus : e / (2.0 * (1.0 + STEEL_NU));
    double iz = r->i_inplane > 0.0 ? r->i_inplane : r->i_bending, r2 = radius * radius;
    if (n == 0) return r->area > 0.0 ? e * r->area / r2 : HUGE_VAL; /* the hoop: k_0 = E A / R^2 (ring.h) */
    if (n == 1) return 0.0;                                         /* the translation */
    double nn = (double)n * n, flex = r2 * r2 / (e * iz);           /* bending R^4 / (E I_z) */
    if (r->area > 0.0) flex += r2 / (e * r->area) + nn * r2 / (SHEAR_KAPPA * g * r->area); /* hoop, shear in series */
    return (nn - 1.0) * (nn - 1.0) / flex; /* 1/k_n = flex / (n^2 - 1)^2, Castigliano (ring.h) */
}

double sl_ring_radial_deflection(const sl_ring_t *r, double radius, double theta, int nmax)
{
    double k = r->radial_foundation;
    double u = 1.0 / (2.0 * SL_PI * radius * (k + sl_ring_inplane_stiffness(r, radius, 0))); /* n = 0 */
    for (int n = 1; n <= nmax; n++)
        u += cos(n * theta) / (SL_PI * radius * (k + sl_ring_inplane_stiffness(r, radius, n))); /* ring on its bed */
    return u;
}

/* the foundation stiffness per unit length at theta: structure in series with the smeared bolts */
static double foundation_at(const sl_ring_t *r, double radius, double theta)
{
    double ks = r->foundation_table.n > 0 ? table_at(&r->foundation_table, theta) : r->foundation;
    if (r->bolt_stiffness > 0.0) {
        double kb = r->bolts * r->bolt_stiffness / (2.0 * SL_PI * radius); /* n_b k_b over the circumference */
        ks = 1.0 / (1.0 / ks + 1.0 / kb);
    }
    return ks;
}

static double face_height(const sl_ring_t *r, double theta)
{
    if (r->flatness.n > 0) return table_at(&r->flatness, theta);
    return r->wave_amplitude * cos(r->wave_order * (theta - r->wave_phase));
}

static int has_flatness(const sl_ring_t *r) { return r->flatness.n > 0 || r->wave_amplitude != 0.0; }

double sl_ring_point_deflection(const sl_ring_t *ring, double radius, double theta, int nmax)
{
    double k = ring->foundation;
    double w = 1.0 / (2.0 * SL_PI * radius * k); /* n = 0: P / (2 pi R k) */
    for (int n = 1; n <= nmax; n++)
        w += cos(n * theta) / (SL_PI * radius * (k + ring_harmonic(ring, radius, n))); /* Hetenyi's ring */
    return w;
}

/* basis phi_0 = 1, phi_{2n-1} = cos n theta, phi_{2n} = sin n theta */
static void basis_at(int nh, double theta, double *phi)
{
    phi[0] = 1.0;
    for (int n = 1; n <= nh; n++) {
        phi[2 * n - 1] = cos(n * theta);
        phi[2 * n] = sin(n * theta);
    }
}

/* the Galerkin matrix of ring and foundation (nb x nb) and, when h is wanted, the face's load
 * vector R int k h phi dtheta */
/* the trapezoidal grid's points around the circumference for nh harmonics */
static int grid_of(int nh) { return GRID_MIN > 16 * nh ? GRID_MIN : 16 * nh; }

static int beam_system_k(const sl_ring_t *r, double radius, int nh, const double *kgrid, double *kk, double *bh);

static int beam_system(const sl_ring_t *r, double radius, int nh, double *kk, double *bh)
{
    return beam_system_k(r, radius, nh, NULL, kk, bh);
}

/* beam_system with the foundation's stiffness given at the grid's points (kgrid, grid_of(nh)
 * values, N/m^2), or foundation_at's when NULL */
static int beam_system_k(const sl_ring_t *r, double radius, int nh, const double *kgrid, double *kk, double *bh)
{
    int nb = 2 * nh + 1, ng = grid_of(nh), nm = 2 * nh;
    double *a = calloc((size_t)(nm + 1), sizeof(double)), *b = calloc((size_t)(nm + 1), sizeof(double));
    double *phi = malloc(sizeof(double) * (size_t)nb);
    if (!a || !b || !phi) {
        free(a), free(b), free(phi);
        return SL_ENOMEM;
    }
    double dt = 2.0 * SL_PI / ng;
    for (int i0 = 0; i0 < ng; i0 += GRID_BLOCK) { /* A_m = int k cos m theta, B_m = int k sin m theta (trapezoidal, periodic) */
        int nbk = ng - i0 < GRID_BLOCK ? ng - i0 : GRID_BLOCK;
        double k[GRID_BLOCK], c1[GRID_BLOCK], s1[GRID_BLOCK], c[GRID_BLOCK], s[GRID_BLOCK];
        for (int e = 0; e < nbk; e++) {
            double th = (i0 + e) * dt;
            k[e] = (kgrid ? kgrid[i0 + e] : foundation_at(r, radius, th)) * dt, c1[e] = cos(th), s1[e] = sin(th);
            c[e] = 1.0, s[e] = 0.0;
        }
        for (int m = 0; m <= nm; m++)
            for (int e = 0; e < nbk; e++) { /* the block's points in turn: A_m, B_m summed in the grid's order */
                a[m] += k[e] * c[e];
                b[m] += k[e] * s[e];
                double cn = c[e] * c1[e] - s[e] * s1[e]; /* angle addition */
                s[e] = s[e] * c1[e] + c[e] * s1[e];
                c[e] = cn;
            }
        for (int e = 0; bh && e < nbk; e++) {
            double th = (i0 + e) * dt;
            basis_at(nh, th, phi);
            double kh = radius * k[e] * face_height(r, th);
            for (int q = 0; q < nb; q++) bh[q] += kh * phi[q];
        }
    }
    /* int k cos n cos p = (A_|n-p| + A_n+p)/2, sin sin = (A_|n-p| - A_n+p)/2, cos n sin p = (B_p+n + B_p-n)/2 */
    for (int i = 0; i < nb; i++) {
        int ni = (i + 1) / 2, si = i > 0 && i % 2 == 0;
        for (int j = 0; j < nb; j++) {
            int nj = (j + 1) / 2, sj = j > 0 && j % 2 == 0;
            int dif = abs(ni - nj), sum = ni + nj;
            double v;
            if (!si && !sj) v = 0.5 * (a[dif] + a[sum]);
            else if (si && sj) v = 0.5 * (a[dif] - a[sum]);
            else {
                int nc = si ? nj : ni, ns = si ? ni : nj; /* cos nc, sin ns */
                double bd = ns - nc >= 0 ? b[ns - nc] : -b[nc - ns];
                v = 0.5 * (b[ns + nc] + bd);
            }
            kk[(size_t)i * nb + j] = radius * v;
        }
        kk[(size_t)i * nb + i] += SL_PI * radius * ring_harmonic(r, radius, ni); /* the ring: pi R k_n of cos, sin */
    }
    free(a), free(b), free(phi);
    return SL_OK;
}

/* the number of harmonics of a level-1 ring at z balls: 2 z, in HARMONICS_MIN ... HARMONICS_MAX */
static int harmonics_of(int z) { return 2 * z < HARMONICS_MIN ? HARMONICS_MIN : (2 * z > HARMONICS_MAX ? HARMONICS_MAX : 2 * z); }

/* a level-1 ring's Galerkin system factored (kk: nb x nb, its Cholesky factor) and the face's load
 * vector bh (nb, zero on a flat face): what does not depend on the ring's turn to the load; lp (nb x nb)
 * or NULL: the same system reordered, the elastic harmonics (basis 3 .. nb - 1) first and the rigid
 * ones (1, cos, sin) last, Cholesky-factored: its leading block factors K_ee, its last rows hold
 * L_re = K_re L_ee'^-1 and the factor of S = K_rr - K_re K_ee^-1 K_er (the split, ring.h x + w) */
static int beam_factor(const sl_ring_t *r, double radius, int nh, double *kk, double *bh, double *lp)
{
    int nb = 2 * nh + 1, ne = nb - 3, st;
    memset(bh, 0, sizeof(double) * (size_t)nb);
    if ((st = beam_system(r, radius, nh, kk, has_flatness(r) ? bh : NULL))) return st;
    for (int i = 0; lp && i < nb; i++) { /* the system built once for both factors */
        int pi = i < ne ? i + 3 : i - ne;
        for (int j = 0; j < nb; j++) lp[(size_t)i * nb + j] = kk[(size_t)pi * nb + (j < ne ? j + 3 : j - ne)];
    }
    if (!cholesky(kk, nb)) return SL_EINVAL;
    return !lp || cholesky(lp, nb) ? SL_OK : SL_EINVAL;
}

/* a level-1 ring's seat's offset w0 (z) at the z ball angles from its factored system (beam_factor): the
 * seat on the wavy face (K_ring + K_f) w0 = K_f h, at the balls phi(psi_j)' w0 (its compliance: beam_split_at) */
static int beam_seat(const double *kk, const double *bh0, int nh, int z, const double *psi, double *w0)
{
    int nb = 2 * nh + 1;
    double *phi = malloc(sizeof(double) * (size_t)nb), *bh = malloc(sizeof(double) * (size_t)nb);
    if (!phi || !bh) {
        free(phi), free(bh);
        return SL_ENOMEM;
    }
    memcpy(bh, bh0, sizeof(double) * (size_t)nb);
    cholesky_solve(kk, nb, bh);
    for (int j = 0; j < z; j++) {
        basis_at(nh, psi[j], phi);
        double s = 0.0;
        for (int q = 0; q < nb; q++) s += phi[q] * bh[q];
        w0[j] = s;
    }
    free(phi), free(bh);
    return SL_OK;
}

/* the split compliance at the z ball angles from beam_factor's lp (ring.h, x + w): the modes'
 * elastic parts u (3 x z), U_mj - phi_r,m(psi_j) = -phi_e(psi_j)' K_ee^-1 K_er e_m, their stiffness S (3 x 3),
 * the elastic compliance ce (z x z) = phi_e' K_ee^-1 phi_e, and, when c is wanted, the whole compliance
 * c (z x z) = U' S^-1 U + C_e (block inversion of the symmetric K, ring.h); with S = L_rr L_rr' and
 * W = L_rr^-1 U: U' S^-1 U = W' W */
static int beam_split_at(const double *lp, int nh, int z, const double *psi, double *u, double *sm, double *ce,
                         double *c)
{
    int nb = 2 * nh + 1, ne = nb - 3, st = SL_ENOMEM;
    double *phi = malloc(sizeof(double) * (size_t)z * nb), *y = malloc(sizeof(double) * (size_t)ne * z);
    double *wm = malloc(sizeof(double) * (size_t)3 * z);
    if (!phi || !y || !wm) goto out;
    for (int j = 0; j < z; j++) basis_at(nh, psi[j], phi + (size_t)j * nb);
    for (int j = 0; j < z; j++) /* column j = phi_e(psi_j), then K_ee^-1 phi_e(psi_j) */
        for (int q = 0; q < ne; q++) y[(size_t)q * z + j] = phi[(size_t)j * nb + 3 + q];
    lower_solve_many_ld(lp, ne, nb, y, z); /* Y = L_ee^-1 phi_e: K_ee^-1 = L_ee'^-1 L_ee^-1 */
    for (int l = 0; l < z; l++) { /* ce_lj = phi_e(psi_l)' K_ee^-1 phi_e(psi_j) = Y_l . Y_j, summed over q in order */
        double *cl = ce + (size_t)l * z;
        memset(cl, 0, sizeof(double) * (size_t)z);
        for (int q = 0; q < ne; q++) {
            const double *yq = y + (size_t)q * z;
            double pq = yq[l];
            for (int j = 0; j <= l; j++) cl[j] += pq * yq[j];
        }
        for (int j = 0; j < l; j++) ce[(size_t)j * z + l] = cl[j]; /* exactly symmetric */
    }
    for (int m = 0; m < 3; m++) { /* the elastic part -phi_e' K_ee^-1 K_er e_m = -Y' (row m of L_re)', K_er = L_ee L_re' */
        const double *lm = lp + (size_t)(ne + m) * nb;
        double *um = u + (size_t)m * z;
        memset(um, 0, sizeof(double) * (size_t)z);
        for (int q = 0; q < ne; q++) {
            const double *yq = y + (size_t)q * z;
            for (int j = 0; j < z; j++) um[j] -= lm[q] * yq[j];
        }
    }
    for (int a = 0; a < 3; a++) /* S = L_rr L_rr' */
        for (int b = 0; b < 3; b++) {
            double v = 0.0;
            for (int k = 0; k <= (a < b ? a : b); k++) v += lp[(size_t)(ne + a) * nb + ne + k] * lp[(size_t)(ne + b) * nb + ne + k];
            sm[a * 3 + b] = v;
        }
    if (c) {
        for (int j = 0; j < z; j++) /* W = L_rr^-1 (phi_r(psi_j) + u_j), forward substitution */
            for (int a = 0; a < 3; a++) {
                const double *la = lp + (size_t)(ne + a) * nb + ne;
                double v = phi[(size_t)j * nb + a] + u[(size_t)a * z + j];
                for (int k = 0; k < a; k++) v -= la[k] * wm[(size_t)k * z + j];
                wm[(size_t)a * z + j] = v / la[a];
            }
        for (int l = 0; l < z; l++) /* c = W' W + C_e, exactly symmetric */
            for (int j = 0; j <= l; j++) {
                double v = ce[(size_t)l * z + j];
                for (int a = 0; a < 3; a++) v += wm[(size_t)a * z + l] * wm[(size_t)a * z + j];
                c[(size_t)l * z + j] = c[(size_t)j * z + l] = v;
            }
    }
    st = SL_OK;
out:
    free(phi), free(y), free(wm);
    return st;
}

/* ---------------------------------------------------------------- level 2: a condensed matrix */

/* the bracketing nodes of angle th and the weight of the upper one (periodic) */
static void node_bracket(const sl_ring_t *r, double th, int *lo, int *hi, double *t)
{
    th = fmod(th, 2.0 * SL_PI);
    if (th < 0.0) th += 2.0 * SL_PI;
    int n = r->nodes, h = 0;
    while (h < n && r->node_angle[h] <= th) h++;
    int l = h - 1;
    double al = l < 0 ? r->node_angle[n - 1] - 2.0 * SL_PI : r->node_angle[l];
    double ah = h >= n ? r->node_angle[0] + 2.0 * SL_PI : r->node_angle[h];
    *lo = l < 0 ? n - 1 : l;
    *hi = h >= n ? 0 : h;
    *t = (th - al) / (ah - al);
}

/* a condensed matrix's check (a compliance: a positive diagonal) or its stiffness's Cholesky
 * factor into fac (n x n): what does not depend on the ring's turn to the load */
static int condensed_factor(const sl_ring_t *r, double *fac, sl_diag_t *diag)
{
    int n = r->nodes, ok = 1;
    if (r->compliance) {
        for (int i = 0; i < n && ok; i++) ok = r->stiffness[(size_t)i * n + i] > 0.0;
    } else {
        memcpy(fac, r->stiffness, sizeof(double) * (size_t)n * n);
        ok = cholesky(fac, n);
    }
    return ok ? SL_OK
              : sl_diag_set(diag, SL_EINVAL, NULL, 0,
                            "the condensed stiffness matrix is not positive definite (is the structure held? a free "
                            "body's matrix is singular)");
}

/* the compliance at the balls, bilinear in both angles between the nodes: C = P' C_n P, P the
 * interpolation (two weights a ball); from a stiffness matrix by its Cholesky factor fac
 * (condensed_factor) and a solve K y = P e_j a ball (not the nodes' whole inverse) */
static int condensed_compliance(const sl_ring_t *r, const double *fac, int z, const double *psi, double *c, double *w0)
{
    int n = r->nodes, st = SL_ENOMEM;
    int *lo = malloc(sizeof(int) * (size_t)z), *hi = malloc(sizeof(int) * (size_t)z);
    double *t = malloc(sizeof(double) * (size_t)z), *y = NULL;
    if (!lo || !hi || !t) goto out;
    for (int j = 0; j < z; j++) {
        node_bracket(r, psi[j], &lo[j], &hi[j], &t[j]);
        w0[j] = face_height(r, psi[j]); /* the seat follows the face (ring.h) */
    }
    if (r->compliance) { /* the compliance itself: symmetric, a positive diagonal */
        const double *cn = r->stiffness;
        for (int j = 0; j < z; j++)
            for (int l = 0; l < z; l++)
                c[(size_t)j * z + l] =
                    (1 - t[j]) * ((1 - t[l]) * cn[(size_t)lo[j] * n + lo[l]] + t[l] * cn[(size_t)lo[j] * n + hi[l]]) +
                    t[j] * ((1 - t[l]) * cn[(size_t)hi[j] * n + lo[l]] + t[l] * cn[(size_t)hi[j] * n + hi[l]]);
    } else {
        y = malloc(sizeof(double) * (size_t)n);
        if (!y) goto out;
        for (int j = 0; j < z; j++) { /* the nodes' deflections under the unit load at ball j */
            memset(y, 0, sizeof(double) * (size_t)n);
            y[lo[j]] += 1.0 - t[j];
            y[hi[j]] += t[j];
            cholesky_solve(fac, n, y);
            for (int l = 0; l < z; l++) c[(size_t)l * z + j] = (1.0 - t[l]) * y[lo[l]] + t[l] * y[hi[l]];
        }
        for (int j = 0; j < z; j++) /* exactly symmetric */
            for (int l = 0; l < j; l++)
                c[(size_t)j * z + l] = c[(size_t)l * z + j] = 0.5 * (c[(size_t)j * z + l] + c[(size_t)l * z + j]);
    }
    st = SL_OK;
out:
    free(lo), free(hi), free(t), free(y);
    return st;
}

/* the split of a condensed stiffness K (n nodes, ring.h x + w) into out: the rigid modes R (1, cos, sin of the
 * node angles) against the other nodes' motion, three master nodes (near 0, 120, 240 deg) carrying them:
 * u = R a + E e, E the unit columns of the n - 3 others, so K_ee is K's principal block.  Block
 * inversion of a symmetric matrix: C = U S^-1 U' + E K_ee^-1 E', U = R - E K_ee^-1 K_er, S = U' K U (K U
 * vanishes off the masters).  That elastic part is singular on the span of U; a share eps of the modes'
 * compliance is moved to it, C = U (S / (1 - eps))^-1 U' + C_v, C_v = E K_ee^-1 E' + eps U S^-1 U' (exact
 * for any 0 < eps < 1; eps = the elastic part's largest diagonal over the modes', at most 1/2: C_v keeps
 * the elastic scale).  out: U (3 x n), S / (1 - eps) (3 x 3), C_v (n x n).  0: not split (K_ee or S not
 * definite: the solve in w alone) */
#define CONDENSED_SPLIT_MAX 1024 /* nodes: the split's n^3 work beyond it is left to the solve in w alone */
static int condensed_split_factor(const sl_ring_t *r, double *out)
{
    int n = r->nodes, ne = n - 3, mst[3], ok = 0;
    double *u = out, *sm = out + (size_t)3 * n, *cv = sm + 9;
    for (int m = 0; m < 3; m++) { /* the master nodes: nearest to 0, 120, 240 deg */
        double best = HUGE_VAL;
        for (int i = 0; i < n; i++) {
            double d = fabs(remainder(r->node_angle[i] - 2.0 * SL_PI * m / 3.0, 2.0 * SL_PI));
            if (d < best) best = d, mst[m] = i;
        }
    }
    if (mst[0] == mst[1] || mst[1] == mst[2] || mst[0] == mst[2]) return 0;
    int *idx = malloc(sizeof(int) * (size_t)ne);
    double *kee = malloc(sizeof(double) * (size_t)ne * ne), *y = malloc(sizeof(double) * (size_t)3 * ne);
    double *ku = malloc(sizeof(double) * (size_t)3 * n), *inv = malloc(sizeof(double) * (size_t)ne * ne);
    if (!idx || !kee || !y || !ku || !inv) goto out;
    for (int i = 0, q = 0; i < n; i++)
        if (i != mst[0] && i != mst[1] && i != mst[2]) idx[q++] = i;
    for (int a = 0; a < ne; a++)
        for (int b = 0; b < ne; b++) kee[(size_t)a * ne + b] = r->stiffness[(size_t)idx[a] * n + idx[b]];
    if (!cholesky(kee, ne)) goto out;
    for (int m = 0; m < 3; m++) { /* y_m = K_ee^-1 K_er e_m, K_er e_m = K[others, :] R e_m */
        for (int a = 0; a < ne; a++) {
            double v = 0.0;
            for (int i = 0; i < n; i++) {
                double th = r->node_angle[i], rm = m == 0 ? 1.0 : (m == 1 ? cos(th) : sin(th));
                v += r->stiffness[(size_t)idx[a] * n + i] * rm;
            }
            y[(size_t)m * ne + a] = v;
        }
        cholesky_solve(kee, ne, y + (size_t)m * ne);
        for (int i = 0; i < n; i++) { /* U = R - E y */
            double th = r->node_angle[i];
            u[(size_t)m * n + i] = m == 0 ? 1.0 : (m == 1 ? cos(th) : sin(th));
        }
        for (int a = 0; a < ne; a++) u[(size_t)m * n + idx[a]] -= y[(size_t)m * ne + a];
        for (int i = 0; i < n; i++) { /* K U e_m */
            double v = 0.0;
            for (int l = 0; l < n; l++) v += r->stiffness[(size_t)i * n + l] * u[(size_t)m * n + l];
            ku[(size_t)m * n + i] = v;
        }
    }
    double sfac[9], sinv[9];
    for (int a = 0; a < 3; a++) /* S = U' K U */
        for (int b = 0; b < 3; b++) {
            double v = 0.0;
            for (int i = 0; i < n; i++) v += u[(size_t)a * n + i] * ku[(size_t)b * n + i];
            sm[a * 3 + b] = v;
        }
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < a; b++) sm[a * 3 + b] = sm[b * 3 + a] = 0.5 * (sm[a * 3 + b] + sm[b * 3 + a]);
    memcpy(sfac, sm, sizeof sfac);
    if (!cholesky(sfac, 3)) goto out;
    for (int a = 0; a < 3; a++) { /* S^-1 */
        double e[3] = {a == 0, a == 1, a == 2};
        cholesky_solve(sfac, 3, e);
        for (int b = 0; b < 3; b++) sinv[b * 3 + a] = e[b];
    }
    for (int a = 0; a < ne; a++) { /* K_ee^-1, column by column */
        double *col = inv + (size_t)a * ne;
        memset(col, 0, sizeof(double) * (size_t)ne);
        col[a] = 1.0;
        cholesky_solve(kee, ne, col);
    }
    memset(cv, 0, sizeof(double) * (size_t)n * n);
    double emax = 0.0, mmax = 0.0;
    for (int a = 0; a < ne; a++)
        for (int b = 0; b < ne; b++) cv[(size_t)idx[a] * n + idx[b]] = 0.5 * (inv[(size_t)a * ne + b] + inv[(size_t)b * ne + a]);
    for (int i = 0; i < n; i++) {
        double d = 0.0;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) d += u[(size_t)a * n + i] * sinv[a * 3 + b] * u[(size_t)b * n + i];
        emax = fmax(emax, cv[(size_t)i * n + i]), mmax = fmax(mmax, d);
    }
    double eps = mmax > 0.0 ? fmin(0.5, emax / mmax) : 0.5;
    for (int i = 0; i < n; i++) /* C_v = E K_ee^-1 E' + eps U S^-1 U' */
        for (int l = 0; l < n; l++) {
            double d = 0.0;
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) d += u[(size_t)a * n + i] * sinv[a * 3 + b] * u[(size_t)b * n + l];
            cv[(size_t)i * n + l] += eps * d;
        }
    for (int a = 0; a < 9; a++) sm[a] /= 1.0 - eps;
    ok = 1;
out:
    free(idx), free(kee), free(y), free(ku), free(inv);
    return ok;
}

/* the split condensed ring at the ball angles (psi): the modes' shapes at the balls P' U (3 x z; the whole
 * shape, body and elastic: the contacts see it as w, the FE route's axial nodes), S, and P' C_v P (z x z) */
static int condensed_split_at(const sl_ring_t *r, const double *sp, int z, const double *psi, double *us, double *sm,
                              double *ce)
{
    int n = r->nodes;
    int *lo = malloc(sizeof(int) * (size_t)z), *hi = malloc(sizeof(int) * (size_t)z);
    double *t = malloc(sizeof(double) * (size_t)z);
    if (!lo || !hi || !t) {
        free(lo), free(hi), free(t);
        return SL_ENOMEM;
    }
    const double *u = sp, *cv = sp + (size_t)3 * n + 9;
    for (int j = 0; j < z; j++) node_bracket(r, psi[j], &lo[j], &hi[j], &t[j]);
    for (int m = 0; m < 3; m++)
        for (int j = 0; j < z; j++) us[(size_t)m * z + j] = (1 - t[j]) * u[(size_t)m * n + lo[j]] + t[j] * u[(size_t)m * n + hi[j]];
    memcpy(sm, sp + (size_t)3 * n, sizeof(double) * 9);
    for (int j = 0; j < z; j++) /* bilinear in both angles, as condensed_compliance */
        for (int l = 0; l < z; l++)
            ce[(size_t)j * z + l] =
                (1 - t[j]) * ((1 - t[l]) * cv[(size_t)lo[j] * n + lo[l]] + t[l] * cv[(size_t)lo[j] * n + hi[l]]) +
                t[j] * ((1 - t[l]) * cv[(size_t)hi[j] * n + lo[l]] + t[l] * cv[(size_t)hi[j] * n + hi[l]]);
    free(lo), free(hi), free(t);
    return SL_OK;
}

/* ---------------------------------------------------------------- the model */

void sl_ring_model_free(sl_ring_model_t *rm)
{
    if (!rm) return;
    free(rm->compliance);
    free(rm->w0);
    free(rm->stiffness);
    free(rm->mode_rigid), free(rm->mode_shape), free(rm->mode_stiffness), free(rm->elastic_stiffness);
    free(rm->radial_compliance), free(rm->radial_stiffness);
    for (int k = 0; k < 2; k++) {
        free(rm->ring_compliance[k]);
        free(rm->ring_w0[k]);
    }
    memset(rm, 0, sizeof *rm);
}

double sl_ring_frame_angle(const sl_ring_t *r, double direction, double q1)
{
    if (!r || r->kind == SL_RING_RIGID) return 0.0;
    if (r->kind == SL_RING_BEAM && r->foundation_table.n == 0 && !has_flatness(r)) return 0.0; /* the same all round */
    return r->frame == SL_RING_FRAME_LOWER ? direction + q1 : direction; /* ring.h: psi_table = theta - direction - q1 */
}

int sl_ring_model_init(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_t *inner,
                       const sl_ring_t *outer, sl_diag_t *diag)
{
    static const double none[2] = {0.0, 0.0};
    return sl_ring_model_init_at(rm, m, inner, outer, none, diag);
}

void sl_ring_prep_free(sl_ring_prep_t *p)
{
    if (!p) return;
    for (int k = 0; k < 2; k++) {
        free(p->factor[k]), free(p->face[k]);
        free(p->compliance[k]), free(p->w0[k]);
        free(p->split[k]), free(p->mode_shape[k]), free(p->mode_stiffness[k]), free(p->elastic[k]);
    }
    memset(p, 0, sizeof *p);
}

int sl_ring_prep_init(sl_ring_prep_t *p, const sl_raceway_model_t *m, const sl_ring_t *inner, const sl_ring_t *outer,
                      sl_diag_t *diag)
{
    memset(p, 0, sizeof *p);
    const sl_ring_t *rings[2] = {inner, outer};
    const char *names[2] = {"inner", "outer"};
    for (int k = 0; k < 2; k++) {
        int st = rings[k] ? validate(rings[k], names[k], diag) : SL_OK;
        if (st) return st;
    }
    int z = m->g.balls;
    p->balls = z;
    for (int k = 0; k < 2; k++) {
        const sl_ring_t *r = rings[k];
        p->ring[k] = r && r->kind != SL_RING_RIGID ? r : NULL;
        if (!p->ring[k]) continue;
        int st = SL_ENOMEM;
        p->compliance[k] = malloc(sizeof(double) * (size_t)z * z);
        p->w0[k] = malloc(sizeof(double) * (size_t)z);
        if (r->kind == SL_RING_BEAM) {
            int nh = harmonics_of(z), nb = 2 * nh + 1;
            p->nh[k] = nh;
            p->radius[k] = ring_radius(r, 0.5 * m->g.pitch_diameter);
            p->factor[k] = malloc(sizeof(double) * (size_t)nb * nb);
            p->face[k] = malloc(sizeof(double) * (size_t)nb);
            /* every level-1 ring's rigid modes apart (ring.h, x + w): the split factor beside the system's */
            p->split[k] = malloc(sizeof(double) * (size_t)nb * nb);
            p->mode_shape[k] = malloc(sizeof(double) * (size_t)3 * z);
            p->mode_stiffness[k] = malloc(sizeof(double) * 9);
            p->elastic[k] = malloc(sizeof(double) * (size_t)z * z);
            if (p->factor[k] && p->face[k] && p->compliance[k] && p->w0[k] && p->split[k] && p->mode_shape[k] &&
                p->mode_stiffness[k] && p->elastic[k])
                st = beam_factor(r, p->radius[k], nh, p->factor[k], p->face[k], p->split[k]);
        } else {
            p->factor[k] = r->compliance ? NULL : malloc(sizeof(double) * (size_t)r->nodes * r->nodes);
            if ((p->factor[k] || r->compliance) && p->compliance[k] && p->w0[k]) st = condensed_factor(r, p->factor[k], diag);
            if (st == SL_OK && r->nodes <= CONDENSED_SPLIT_MAX) { /* its rigid modes apart (x + w) */
                size_t nn = (size_t)r->nodes;
                p->split[k] = malloc(sizeof(double) * (3 * nn + 9 + nn * nn));
                p->mode_shape[k] = malloc(sizeof(double) * (size_t)3 * z);
                p->mode_stiffness[k] = malloc(sizeof(double) * 9);
                p->elastic[k] = malloc(sizeof(double) * (size_t)z * z);
                sl_ring_t kr = *r; /* a compliance's stiffness: its inverse at the nodes (the file's data to rounding) */
                double *kinv = r->compliance ? malloc(sizeof(double) * nn * nn) : NULL;
                double *work = r->compliance ? malloc(sizeof(double) * nn * nn) : NULL;
                int inv = r->compliance ? (kinv && work ? spd_inverse(r->stiffness, r->nodes, kinv, work) : -1) : 1;
                kr.stiffness = r->compliance ? kinv : r->stiffness;
                if (!p->split[k] || !p->mode_shape[k] || !p->mode_stiffness[k] || !p->elastic[k] || inv < 0) st = SL_ENOMEM;
                else if (inv == 0 || !condensed_split_factor(&kr, p->split[k])) free(p->split[k]), p->split[k] = NULL;
                free(kinv), free(work);
            }
        }
        if (st == SL_EINVAL && diag && !diag->message[0])
            sl_diag_set(diag, SL_EINVAL, NULL, 0, "%s ring: its stiffness matrix is not positive definite", names[k]);
        if (st) {
            sl_ring_prep_free(p);
            return st;
        }
    }
    return SL_OK;
}

/* ring k's compliance and seat at the balls turned by angle (ring.h), kept for the next turn */
static int prep_ring_at(sl_ring_prep_t *p, const sl_raceway_model_t *m, int k, double angle, double *c, double *w0)
{
    int z = p->balls;
    if (!p->have[k] || p->angle[k] != angle) {
        double *psi = malloc(sizeof(double) * (size_t)z);
        if (!psi) return SL_ENOMEM;
        for (int j = 0; j < z; j++) /* the balls in the structure's frame: its tables stay with it */
            psi[j] = atan2(m->sin_psi[j], m->cos_psi[j]) + angle;
        p->have[k] = 0;
        int beam = p->ring[k]->kind == SL_RING_BEAM; /* level 1: C from its split parts (beam_split_at) */
        int st = beam ? beam_seat(p->factor[k], p->face[k], p->nh[k], z, psi, p->w0[k])
                      : condensed_compliance(p->ring[k], p->factor[k], z, psi, p->compliance[k], p->w0[k]);
        if (st == SL_OK && beam)
            st = beam_split_at(p->split[k], p->nh[k], z, psi, p->mode_shape[k], p->mode_stiffness[k], p->elastic[k],
                               p->compliance[k]);
        else if (st == SL_OK && p->split[k])
            st = condensed_split_at(p->ring[k], p->split[k], z, psi, p->mode_shape[k], p->mode_stiffness[k], p->elastic[k]);
        free(psi);
        if (st) return st;
        p->have[k] = 1;
        p->angle[k] = angle;
    }
    memcpy(c, p->compliance[k], sizeof(double) * (size_t)z * z);
    memcpy(w0, p->w0[k], sizeof(double) * (size_t)z);
    return SL_OK;
}

/* the compliance's inverse for sl_ring_solve, once per model (left NULL where it is not positive
 * definite: the solve reports it) */
static int model_stiffness(sl_ring_model_t *rm, int z)
{
    rm->stiffness = malloc(sizeof(double) * (size_t)z * z);
    double *work = malloc(sizeof(double) * (size_t)z * z);
    int inv = rm->stiffness && work ? spd_inverse(rm->compliance, z, rm->stiffness, work) : -1;
    free(work);
    if (inv <= 0) {
        free(rm->stiffness);
        rm->stiffness = NULL;
    }
    if (inv < 0) {
        sl_ring_model_free(rm);
        return SL_ENOMEM;
    }
    return SL_OK;
}

/* the split model (ring.h, x + w) of the prepared rings at their last angles: the modes of each split
 * ring, their stiffness, and the elastic compliance (a split ring's C_e, another ring's whole C) inverted */
static int model_split(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_prep_t *p, int z)
{
    int modes = 0;
    for (int k = 0; k < 2; k++) modes += p->ring[k] && p->split[k] ? 3 : 0;
    if (!modes) return SL_OK;
    double *ce = calloc((size_t)z * z, sizeof(double)), *work = malloc(sizeof(double) * (size_t)z * z);
    rm->mode_rigid = calloc((size_t)modes * NDOF, sizeof(double));
    rm->mode_shape = malloc(sizeof(double) * (size_t)modes * z);
    rm->mode_stiffness = calloc((size_t)modes * modes, sizeof(double));
    rm->elastic_stiffness = malloc(sizeof(double) * (size_t)z * z);
    int inv = -1, at = 0;
    if (ce && work && rm->mode_rigid && rm->mode_shape && rm->mode_stiffness && rm->elastic_stiffness) {
        for (int k = 0; k < 2; k++) {
            if (!p->ring[k]) continue;
            const double *c = p->split[k] ? p->elastic[k] : rm->ring_compliance[k];
            for (size_t i = 0; i < (size_t)z * z; i++) ce[i] += c[i];
            if (!p->split[k]) continue;
            memcpy(rm->mode_shape + (size_t)at * z, p->mode_shape[k], sizeof(double) * (size_t)3 * z);
            /* the body's lift and tilts as x's (x0, and x2, x4 = the tilt times Dpw/2): the amplitude a of
             * cos(psi + angle) = cos psi cos angle - sin psi sin angle (and sin) on the ring's circle R is
             * the ring's rotation a / R about its centre (statics of a rigid ring: a moment M against
             * pi k R^3 turns it by M / (pi k R^3)) */
            double ca = cos(p->angle[k]), sa = sin(p->angle[k]), *pr = rm->mode_rigid + (size_t)at * NDOF;
            if (p->ring[k]->kind == SL_RING_BEAM) { /* a condensed ring's modes: axial at its nodes alone, in w (none in x) */
                double arm = 0.5 * m->g.pitch_diameter / p->radius[k];
                pr[0] = 1.0;
                pr[NDOF + 2] = ca * arm, pr[NDOF + 4] = -sa * arm;
                pr[2 * NDOF + 2] = sa * arm, pr[2 * NDOF + 4] = ca * arm;
            }
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) rm->mode_stiffness[(size_t)(at + a) * modes + at + b] = p->mode_stiffness[k][a * 3 + b];
            at += 3;
        }
        inv = spd_inverse(ce, z, rm->elastic_stiffness, work);
    }
    free(ce), free(work);
    if (inv > 0) {
        rm->modes = modes;
        return SL_OK;
    }
    free(rm->mode_rigid), free(rm->mode_shape), free(rm->mode_stiffness), free(rm->elastic_stiffness);
    rm->mode_rigid = rm->mode_shape = rm->mode_stiffness = rm->elastic_stiffness = NULL;
    if (inv < 0) {
        sl_ring_model_free(rm);
        return SL_ENOMEM;
    }
    return SL_OK; /* not definite: the solve in w alone */
}

/* the rings' radial compliance at the balls (ring.h radial): each level-1 ring on a radial bed, its
 * harmonics 0 .. nh on the uniform bed (sl_ring_radial_deflection), c_lj = c(psi_l - psi_j) summed
 * over the rings (the ball presses the inner ring in and the outer out: their relative approach adds),
 * and its inverse; a function of the balls' spacing alone (the same at every turn of the structure) */
static int model_radial(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_prep_t *p, int z,
                        sl_diag_t *diag)
{
    int any = 0;
    for (int k = 0; k < 2; k++) any |= p->ring[k] && p->ring[k]->kind == SL_RING_BEAM && p->ring[k]->radial_foundation > 0.0;
    if (!any) return SL_OK;
    double *c = calloc((size_t)z * z, sizeof(double)), *cd = malloc(sizeof(double) * (size_t)z);
    double *work = malloc(sizeof(double) * (size_t)z * z);
    rm->radial_compliance = c;
    rm->radial_stiffness = malloc(sizeof(double) * (size_t)z * z);
    int inv = -1;
    if (c && cd && work && rm->radial_stiffness) {
        for (int k = 0; k < 2; k++) {
            const sl_ring_t *r = p->ring[k];
            if (!r || r->kind != SL_RING_BEAM || !(r->radial_foundation > 0.0)) continue;
            for (int d = 0; d < z; d++) /* at the even spacing's differences 2 pi d / z: a circulant */
                cd[d] = sl_ring_radial_deflection(r, p->radius[k], 2.0 * SL_PI * d / z, p->nh[k]);
            for (int l = 0; l < z; l++)
                for (int j = 0; j < z; j++) {
                    double dpsi = atan2(m->sin_psi[l], m->cos_psi[l]) - atan2(m->sin_psi[j], m->cos_psi[j]);
                    int d = ((l - j) % z + z) % z;
                    double even = fabs(remainder(dpsi - 2.0 * SL_PI * d / z, 2.0 * SL_PI)) < 1e-12;
                    c[(size_t)l * z + j] += even ? cd[d] : sl_ring_radial_deflection(r, p->radius[k], dpsi, p->nh[k]);
                }
        }
        inv = spd_inverse(c, z, rm->radial_stiffness, work);
    }
    free(cd), free(work);
    if (inv > 0) {
        rm->radial = 1;
        return SL_OK;
    }
    sl_ring_model_free(rm);
    return inv < 0 ? SL_ENOMEM
                   : sl_diag_set(diag, SL_EINVAL, NULL, 0,
                                 "the rings' radial compliance at the balls is not positive definite (too many balls for "
                                 "the harmonics)");
}

int sl_ring_model_init_prep(sl_ring_model_t *rm, const sl_raceway_model_t *m, sl_ring_prep_t *p,
                            const double angle[2], sl_diag_t *diag)
{
    memset(rm, 0, sizeof *rm);
    int z = m->g.balls;
    if (p->balls != z)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "rings prepared for %d balls, a raceway of %d", p->balls, z);
    rm->balls = z;
    rm->rigid = 1;
    rm->compliance = calloc((size_t)z * z, sizeof(double));
    rm->w0 = calloc((size_t)z, sizeof(double));
    if (!rm->compliance || !rm->w0) {
        sl_ring_model_free(rm);
        return SL_ENOMEM;
    }
    for (int k = 0; k < 2; k++) {
        if (!p->ring[k]) continue;
        rm->rigid = 0;
        rm->ring_compliance[k] = malloc(sizeof(double) * (size_t)z * z);
        rm->ring_w0[k] = malloc(sizeof(double) * (size_t)z);
        int st = !rm->ring_compliance[k] || !rm->ring_w0[k] ? SL_ENOMEM
                                                             : prep_ring_at(p, m, k, angle[k], rm->ring_compliance[k], rm->ring_w0[k]);
        if (st) {
            sl_ring_model_free(rm);
            return st;
        }
        for (size_t i = 0; i < (size_t)z * z; i++) rm->compliance[i] += rm->ring_compliance[k][i];
        for (int j = 0; j < z; j++) rm->w0[j] += rm->ring_w0[k][j];
    }
    if (rm->rigid) return SL_OK;
    int st = model_radial(rm, m, p, z, diag);
    if (st) return st;
    st = model_split(rm, m, p, z);
    return st || rm->modes ? st : model_stiffness(rm, z); /* C^-1 for the solve in w alone only */
}

int sl_ring_model_init_at(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_t *inner,
                          const sl_ring_t *outer, const double angle[2], sl_diag_t *diag)
{
    sl_ring_prep_t p;
    memset(rm, 0, sizeof *rm);
    int st = sl_ring_prep_init(&p, m, inner, outer, diag);
    if (st == SL_OK) st = sl_ring_model_init_prep(rm, m, &p, angle, diag);
    sl_ring_prep_free(&p);
    return st;
}

/* ---------------------------------------------------------------- the flexible equilibrium */

/* the contacts at (x, w): energy, gradient (gx 5, gw z), Hessian (hxx 5 x 5, hxw 5 x z, the
 * diagonal hww z); x scaled as raceway.c: (axial, radial, R tilt, radial_t, R tilt_t) */
typedef struct {
    int nw;                      /* the rings' unknowns: z axial, then (sl_ring_model_t radial) z radial */
    double energy;
    double gx[NDOF], hxx[NDOF][NDOF];
    double *gw, *hxw, *hww;      /* nw, NDOF x nw, nw (the diagonal) */
    double *hwu;                 /* z: ball j's (axial, radial) cross term, when nw = 2 z */
} eval_t;

/* the centre line of row's ball j, pair sigma, with the rings' relative deflection w added to
 * the axial approach and their relative radial displacement u (the inner ring's raceway outward
 * against the outer's, as x's radial at psi_j) to the radial one (raceway.c centre_line): the
 * compression's change nr du + nz dw, the contact angle's sine and cosine (nz = sin alpha, nr =
 * cos alpha of the line's slope, alpha from the radial plane); its derivatives by x (dr_x, dz_x),
 * by w (dz_w = sigma) and by u (dr_u = 1) */
static void line_at(const sl_raceway_model_t *m, int row, int j, double sigma, const double *x, double w, double u,
                    double *dr, double *dz, double *drx, double *dzx)
{
    double c = m->cos_psi[j], s = m->sin_psi[j], zc = m->row_zeta[row] + sigma * m->zeta;
    double tilt = x[2] * c + x[4] * s, radial = x[1] * c + x[3] * s;
    *dr = m->line_r0 + radial - zc * tilt;
    if (u != 0.0) *dr += u; /* the rings' in-plane deflection (0: the bits of the rigid radial support) */
    *dz = m->line_z0 + sigma * (x[0] + m->eta * tilt + w);
    double r[NDOF] = {0.0, c, -zc * c, s, -zc * s};
    double a[NDOF] = {sigma, 0.0, sigma * m->eta * c, 0.0, sigma * m->eta * s};
    memcpy(drx, r, sizeof r);
    memcpy(dzx, a, sizeof a);
}

static double contact_q(const sl_raceway_model_t *m, double dr, double dz)
{
    double delta = sqrt(dr * dr + dz * dz) - m->a_contact;
    return delta > 0.0 ? m->k_pair * delta * sqrt(delta) : 0.0; /* Q = K delta^1.5, Hertz */
}

static void evaluate(const sl_raceway_model_t *m, const double *x, const double *w, eval_t *ev)
{
    int z = m->g.balls, nw = ev->nw, radial = nw > z;
    ev->energy = 0.0;
    memset(ev->gx, 0, sizeof ev->gx);
    memset(ev->hxx, 0, sizeof ev->hxx);
    memset(ev->gw, 0, sizeof(double) * (size_t)nw);
    memset(ev->hww, 0, sizeof(double) * (size_t)nw);
    memset(ev->hxw, 0, sizeof(double) * (size_t)nw * NDOF);
    if (radial) memset(ev->hwu, 0, sizeof(double) * (size_t)z);
    for (int row = 0; row < m->rows; row++)
        for (int j = 0; j < z; j++)
            for (int p = 0; p < 2; p++) {
                double sigma = p == 0 ? 1.0 : -1.0, dr, dz, drx[NDOF], dzx[NDOF];
                line_at(m, row, j, sigma, x, w[j], radial ? w[z + j] : 0.0, &dr, &dz, drx, dzx);
                double len = sqrt(dr * dr + dz * dz), delta = len - m->a_contact;
                if (!(delta > 0.0)) continue;
                double sq = sqrt(delta), q = m->k_pair * delta * sq;
                double nr = dr / len, nz = dz / len, kn = 1.5 * m->k_pair * sq, kt = q / len;
                /* d delta = nr d dr + nz d dz; its second derivative (nr d dz - nz d dr)^2 / |d| */
                double gd[NDOF + 1], vd[NDOF + 1];
                for (int i = 0; i < NDOF; i++) {
                    gd[i] = nr * drx[i] + nz * dzx[i];
                    vd[i] = nr * dzx[i] - nz * drx[i];
                }
                gd[NDOF] = nz * sigma;
                vd[NDOF] = nr * sigma;
                double gu = nr, vu = -nz; /* by u: d delta = cos alpha du (dr_u = 1) */
                ev->energy += 0.4 * q * delta; /* U = 2/5 K delta^2.5 */
                for (int i = 0; i < NDOF; i++) {
                    ev->gx[i] += q * gd[i];
                    for (int k = 0; k < NDOF; k++) ev->hxx[i][k] += kn * gd[i] * gd[k] + kt * vd[i] * vd[k];
                    ev->hxw[(size_t)i * nw + j] += kn * gd[i] * gd[NDOF] + kt * vd[i] * vd[NDOF];
                    if (radial) ev->hxw[(size_t)i * nw + z + j] += kn * gd[i] * gu + kt * vd[i] * vu;
                }
                ev->gw[j] += q * gd[NDOF];
                ev->hww[j] += kn * gd[NDOF] * gd[NDOF] + kt * vd[NDOF] * vd[NDOF];
                if (radial) { /* the radial force q cos alpha on the rings and its stiffness */
                    ev->gw[z + j] += q * gu;
                    ev->hww[z + j] += kn * gu * gu + kt * vu * vu;
                    ev->hwu[j] += kn * gd[NDOF] * gu + kt * vd[NDOF] * vu;
                }
            }
}

/* the rings' part: 1/2 (w - w0)' K (w - w0) and its gradient K (w - w0) into kw; *magnitude the
 * largest sum_j |K_ij u_j| (what K u's rounding is relative to) */
static double ring_energy(const double *kmat, int z, const double *w, const double *w0, double *u, double *kw,
                          double *magnitude)
{
    double e = 0.0;
    *magnitude = 0.0;
    for (int j = 0; j < z; j++) u[j] = w[j] - w0[j];
    for (int i = 0; i < z; i++) {
        double s = 0.0, a = 0.0;
        for (int j = 0; j < z; j++) {
            double t = kmat[(size_t)i * z + j] * u[j];
            s += t;
            a += fabs(t);
        }
        kw[i] = s;
        *magnitude = fmax(*magnitude, a);
        e += 0.5 * u[i] * s;
    }
    return e;
}

typedef struct {
    const sl_raceway_model_t *m;
    const double *kmat, *w0;
    double f[NDOF];
    int z, nw;                   /* balls; the rings' unknowns (z, or 2 z with the radial ones) */
    eval_t ev;
    double *u, *kw, *a, *y, *yy; /* work; yy: A^-1 B' as nw rows of the right-hand sides' entries */
    double kw_magnitude;         /* the last potential()'s largest sum_j |K_ij u_j|, N */
    int newton_max;              /* the iterations' cap (ring.h sl_ring_model_t) */
} solver_t;

/* the total potential and its gradient at (x, w): gx, gw (the contacts' plus the rings') */
static double potential(solver_t *s, const double *x, const double *w, double *gx, double *gw)
{
    evaluate(s->m, x, w, &s->ev);
    double e = s->ev.energy + ring_energy(s->kmat, s->nw, w, s->w0, s->u, s->kw, &s->kw_magnitude);
    for (int i = 0; i < NDOF; i++) {
        e -= s->f[i] * x[i];
        gx[i] = s->ev.gx[i] - s->f[i];
    }
    for (int j = 0; j < s->nw; j++) gw[j] = s->ev.gw[j] + s->kw[j];
    return e;
}

/* the rings' block of the Hessian, A = K + the contacts' (nw x nw: their diagonal and, with the
 * radial unknowns, ball j's axial-radial cross term at (j, z + j)) */
static void ring_hessian(const double *kmat, const eval_t *ev, int z, double *a)
{
    int nw = ev->nw;
    for (int i = 0; i < nw; i++) {
        memcpy(a + (size_t)i * nw, kmat + (size_t)i * nw, sizeof(double) * (size_t)nw);
        a[(size_t)i * nw + i] += ev->hww[i];
    }
    for (int j = 0; nw > z && j < z; j++) {
        a[(size_t)j * nw + z + j] += ev->hwu[j];
        a[(size_t)(z + j) * nw + j] += ev->hwu[j];
    }
}

/* the Newton step (px, pw) from the Hessian at the last potential(): Schur complement on x */
static int newton_step(solver_t *s, const double *gx, const double *gw, double *px, double *pw)
{
    int z = s->nw;
    ring_hessian(s->kmat, &s->ev, s->z, s->a);
    if (!cholesky(s->a, z)) return 0;
    for (int j = 0; j < z; j++) /* Y = A^-1 B' (z x NDOF: its columns solved together, cholesky_solve's bits) */
        for (int i = 0; i < NDOF; i++) s->yy[(size_t)j * NDOF + i] = s->ev.hxw[(size_t)i * z + j];
    cholesky_solve_many_ld(s->a, z, z, s->yy, NDOF);
    memcpy(s->y, gw, sizeof(double) * (size_t)z);
    cholesky_solve(s->a, z, s->y);
    double sc[NDOF * NDOF], rhs[NDOF], trace = 0.0;
    for (int i = 0; i < NDOF; i++) {
        rhs[i] = -gx[i];
        for (int j = 0; j < z; j++) rhs[i] += s->ev.hxw[(size_t)i * z + j] * s->y[j];
        for (int k = 0; k < NDOF; k++) {
            double v = s->ev.hxx[i][k];
            for (int j = 0; j < z; j++) v -= s->ev.hxw[(size_t)i * z + j] * s->yy[(size_t)j * NDOF + k];
            sc[i * NDOF + k] = v;
        }
        trace += fabs(sc[i * NDOF + i]);
    }
    double mu = 0.0, fac[NDOF * NDOF];
    for (int tries = 0; tries < 12; tries++) { /* Levenberg: a floating direction gets a small spring */
        memcpy(fac, sc, sizeof sc);
        for (int i = 0; i < NDOF; i++) fac[i * NDOF + i] += mu;
        if (cholesky(fac, NDOF)) break;
        mu = mu > 0.0 ? mu * 100.0 : 1e-12 * (trace > 0.0 ? trace : 1.0);
        if (tries == 11) return 0;
    }
    memcpy(px, rhs, sizeof rhs);
    cholesky_solve(fac, NDOF, px);
    for (int j = 0; j < z; j++) { /* pw = -A^-1 (gw + B' px) */
        double v = -s->y[j];
        for (int i = 0; i < NDOF; i++) v -= s->yy[(size_t)j * NDOF + i] * px[i];
        pw[j] = v;
    }
    return 1;
}

static double residual_of(const double *gx, const double *gw, int z, double fscale)
{
    double r = 0.0;
    for (int i = 0; i < NDOF; i++) r = fmax(r, fabs(gx[i]));
    for (int j = 0; j < z; j++) r = fmax(r, fabs(gw[j]));
    return r / fscale;
}

/* Newton with backtracking on the convex potential; x and w in, the equilibrium out */
static int newton(solver_t *s, double *x, double *w, double fscale, double *residual, int *iterations)
{
    int z = s->nw, st = SL_ECHECK; /* the rings' unknowns */
    double *gw = malloc(sizeof(double) * (size_t)z), *pw = malloc(sizeof(double) * (size_t)z);
    double *wt = malloc(sizeof(double) * (size_t)z), *gwt = malloc(sizeof(double) * (size_t)z);
    if (!gw || !pw || !wt || !gwt) {
        st = SL_ENOMEM;
        goto out;
    }
    double gx[NDOF], px[NDOF], xt[NDOF], gxt[NDOF];
    double e = potential(s, x, w, gx, gw);
    for (*iterations = 0; *iterations < s->newton_max; (*iterations)++) {
        *residual = residual_of(gx, gw, z, fscale);
        /* the gradient's own resolution: K (w - w0) sums terms up to s->kw_magnitude (a soft structure
         * under a stiff ring: the ring's seat moves as a body by centimetres, K's entries ~1e12 N/m,
         * their sum cancels to the ring's force by 1e8), each rounded to DBL_EPSILON; below 64 times
         * that (z = 97..300 terms, their roundings' random sum ~ sqrt(z) eps) no step can resolve more */
        double floor_ = 64.0 * DBL_EPSILON * s->kw_magnitude / fscale;
        if (*residual < 1e-10 || *residual < floor_) {
            st = SL_OK;
            break;
        }
        if (!newton_step(s, gx, gw, px, pw)) break;
        double slope = 0.0;
        for (int i = 0; i < NDOF; i++) slope += gx[i] * px[i];
        for (int j = 0; j < z; j++) slope += gw[j] * pw[j];
        double t = 1.0, et = e;
        int accepted = 0;
        for (int ls = 0; ls < 40; ls++, t *= 0.5) { /* Armijo */
            for (int i = 0; i < NDOF; i++) xt[i] = x[i] + t * px[i];
            for (int j = 0; j < z; j++) wt[j] = w[j] + t * pw[j];
            et = potential(s, xt, wt, gxt, gwt);
            if (et <= e + 1e-4 * t * slope || (ls == 0 && fabs(et - e) <= 1e-15 * fabs(e))) { /* a shorter step
                                           at the potential's rounding is no progress: the merit below */
                accepted = 1;
                break;
            }
            if (ls == 0 && residual_of(gxt, gwt, z, fscale) < 0.5 * residual_of(gx, gw, z, fscale)) {
                accepted = 1; /* near the minimum the potential's decrease (the residual squared) falls below its
                                 rounding before the residual does: the full step that halves the residual is
                                 taken (the gradient's norm as the merit, Nocedal and Wright 2006, 11.2) */
                break;
            }
        }
        if (!accepted) { /* the potential is flat to second order at its minimum: its rounding (the rings'
                            1/2 u' K u sums terms up to kw_magnitude |u|) can hide the Newton step's decrease;
                            the full step is then taken while it halves the residual (the gradient's norm as
                            the merit, Nocedal and Wright, Numerical Optimization, 2nd ed. 2006, 11.2) */
            for (int i = 0; i < NDOF; i++) xt[i] = x[i] + px[i];
            for (int j = 0; j < z; j++) wt[j] = w[j] + pw[j];
            et = potential(s, xt, wt, gxt, gwt);
            if (residual_of(gxt, gwt, z, fscale) < 0.5 * residual_of(gx, gw, z, fscale)) {
                memcpy(x, xt, sizeof xt);
                memcpy(w, wt, sizeof(double) * (size_t)z);
                memcpy(gx, gxt, sizeof gxt);
                memcpy(gw, gwt, sizeof(double) * (size_t)z);
                e = et;
                continue;
            }
            *residual = residual_of(gx, gw, z, fscale);
            if (*residual < 1e-7) st = SL_OK; /* at the potential's resolution */
            potential(s, x, w, gx, gw);
            break;
        }
        memcpy(x, xt, sizeof xt);
        memcpy(w, wt, sizeof(double) * (size_t)z);
        memcpy(gx, gxt, sizeof gxt);
        memcpy(gw, gwt, sizeof(double) * (size_t)z);
        e = et;
    }
    if (st == SL_ECHECK && *residual < 1e-7) st = SL_OK; /* the last iterations at the rounding */
out:
    free(gw), free(pw), free(wt), free(gwt);
    return st;
}

/* ---- the solve in x + w (ring.h): y = (x, a) the structures' five rigid displacements and the rings'
 * mode amplitudes, v the elastic field; the contacts see the rings' bodies moved with x,
 * xe = x + P' a (P the modes' body motions, mode_rigid), and the rings' elastic deflection at the
 * balls we = w0 + U' a + v (U the modes' elastic parts, mode_shape) */
#define NY_MAX (NDOF + 6)
#define CHORD_BELOW 1e-4 /* the residual (of the load) below which newton_split tries the chord step first */

typedef struct {
    solver_t *s;
    int nm, ny;
    const double *pr, *us, *sm, *ke; /* P (nm x 5), U (nm x z), S (nm x nm), C_e^-1 (z x z) */
    double xe[NDOF], *we;            /* what the contacts see at the last potential */
    double *hyv;                     /* ny x z: the Hessian's (y, v) block */
    double fac[NY_MAX * NY_MAX];     /* the last split_step's Schur complement factored (s->a: its A's factor) */
    int have_factor;                 /* fac, s->a, s->yy and hyv hold the last split_step's Hessian */
} split_t;

static void split_at(split_t *p, const double *y, const double *v)
{
    int z = p->s->z;
    for (int i = 0; i < NDOF; i++) {
        double t = y[i];
        for (int m = 0; m < p->nm; m++) t += p->pr[(size_t)m * NDOF + i] * y[NDOF + m];
        p->xe[i] = t;
    }
    for (int j = 0; j < z; j++) {
        double t = p->s->w0[j] + v[j];
        for (int m = 0; m < p->nm; m++) t += p->us[(size_t)m * z + j] * y[NDOF + m];
        p->we[j] = t;
    }
    for (int j = z; j < p->s->nw; j++) p->we[j] = v[j]; /* the radial field (no rigid modes apart) */
}

/* the potential U_c(xe, we) + 1/2 a' S a + 1/2 v' C_e^-1 v - F.x and its gradient (gy, gv) */
static double split_potential(split_t *p, const double *y, const double *v, double *gy, double *gv)
{
    solver_t *s = p->s;
    int z = s->z, nw = s->nw;
    split_at(p, y, v);
    evaluate(s->m, p->xe, p->we, &s->ev);
    double e = s->ev.energy;
    for (int j = 0; j < nw; j++) s->u[j] = 0.0;
    e += ring_energy(p->ke, nw, v, s->u, s->y, s->kw, &s->kw_magnitude); /* 1/2 v' K_e v, K_e v into kw */
    for (int i = 0; i < NDOF; i++) {
        e -= s->f[i] * y[i];
        gy[i] = s->ev.gx[i] - s->f[i];
    }
    for (int m = 0; m < p->nm; m++) { /* d/da_m: P_m . gx + U_m . gw + (S a)_m */
        double g = 0.0, sa = 0.0;
        for (int i = 0; i < NDOF; i++) g += p->pr[(size_t)m * NDOF + i] * s->ev.gx[i];
        for (int j = 0; j < z; j++) g += p->us[(size_t)m * z + j] * s->ev.gw[j];
        for (int n = 0; n < p->nm; n++) sa += p->sm[(size_t)m * p->nm + n] * y[NDOF + n];
        gy[NDOF + m] = g + sa;
        e += 0.5 * y[NDOF + m] * sa;
    }
    for (int j = 0; j < nw; j++) gv[j] = s->ev.gw[j] + s->kw[j];
    return e;
}

/* the Newton step (py, pv): the contacts' Hessian in (xe, we) carried to (y, v) by the chain rule,
 * A = C_e^-1 + diag(hww) on v, the Schur complement on y */
static int split_step(split_t *p, const double *gy, const double *gv, double *py, double *pv)
{
    solver_t *s = p->s;
    int z = s->z, nw = s->nw, ny = p->ny, nm = p->nm;
    ring_hessian(p->ke, &s->ev, z, s->a);
    if (!cholesky(s->a, nw)) return 0;
    /* the map of y to (xe, we): column i < 5 is x_i itself, column 5 + m is (P_m, U_m) */
    double jx[NY_MAX][NDOF], hyy[NY_MAX * NY_MAX];
    memset(jx, 0, sizeof jx);
    for (int i = 0; i < NDOF; i++) jx[i][i] = 1.0;
    for (int m = 0; m < nm; m++) memcpy(jx[NDOF + m], p->pr + (size_t)m * NDOF, sizeof(double) * NDOF);
    for (int a = 0; a < ny; a++) { /* hyv_aj = jx_a . hxw_.j + U_aj hww_j; hxw_a = sum_j hxw_.j U_aj (hxw U') */
        const double *ua = a >= NDOF ? p->us + (size_t)(a - NDOF) * z : NULL;
        double hxu[NDOF] = {0.0};
        for (int j = 0; j < z; j++) {
            double v = ua ? ua[j] * s->ev.hww[j] : 0.0;
            for (int i = 0; i < NDOF; i++) v += jx[a][i] * s->ev.hxw[(size_t)i * nw + j];
            p->hyv[(size_t)a * nw + j] = v;
            if (ua)
                for (int i = 0; i < NDOF; i++) hxu[i] += s->ev.hxw[(size_t)i * nw + j] * ua[j];
        }
        for (int j = z; j < nw; j++) { /* the radial field: the contacts' cross term with the axial U_a */
            double v = ua ? ua[j - z] * s->ev.hwu[j - z] : 0.0;
            for (int i = 0; i < NDOF; i++) v += jx[a][i] * s->ev.hxw[(size_t)i * nw + j];
            p->hyv[(size_t)a * nw + j] = v;
        }
        for (int b = 0; b <= a; b++) { /* jx_a' hxx jx_b + jx_b . hxu_a + jx_a . hxu_b + U_a diag(hww) U_b */
            const double *ub = b >= NDOF ? p->us + (size_t)(b - NDOF) * z : NULL;
            double v = 0.0;
            for (int i = 0; i < NDOF; i++)
                for (int k = 0; k < NDOF; k++) v += jx[a][i] * s->ev.hxx[i][k] * jx[b][k];
            for (int i = 0; i < NDOF; i++) v += jx[b][i] * hxu[i];
            if (ub)
                for (int j = 0; j < z; j++) {
                    double hb = 0.0;
                    for (int i = 0; i < NDOF; i++) hb += jx[a][i] * s->ev.hxw[(size_t)i * nw + j];
                    v += hb * ub[j] + (ua ? ua[j] * s->ev.hww[j] * ub[j] : 0.0);
                }
            if (a >= NDOF && b >= NDOF) v += p->sm[(size_t)(a - NDOF) * nm + (b - NDOF)];
            hyy[a * ny + b] = hyy[b * ny + a] = v;
        }
    }
    for (int j = 0; j < nw; j++) /* Y = A^-1 B' (nw x ny: its columns solved together, cholesky_solve's bits) */
        for (int i = 0; i < ny; i++) s->yy[(size_t)j * ny + i] = p->hyv[(size_t)i * nw + j];
    cholesky_solve_many_ld(s->a, nw, nw, s->yy, ny);
    memcpy(s->y, gv, sizeof(double) * (size_t)nw);
    cholesky_solve(s->a, nw, s->y);
    double sc[NY_MAX * NY_MAX], rhs[NY_MAX], fac[NY_MAX * NY_MAX], trace = 0.0;
    for (int i = 0; i < ny; i++) {
        rhs[i] = -gy[i];
        for (int j = 0; j < nw; j++) rhs[i] += p->hyv[(size_t)i * nw + j] * s->y[j];
        for (int k = 0; k < ny; k++) {
            double v = hyy[i * ny + k];
            for (int j = 0; j < nw; j++) v -= p->hyv[(size_t)i * nw + j] * s->yy[(size_t)j * ny + k];
            sc[i * ny + k] = v;
        }
        trace += fabs(sc[i * ny + i]);
    }
    double mu = 0.0;
    for (int tries = 0; tries < 12; tries++) { /* Levenberg, as newton_step */
        memcpy(fac, sc, sizeof(double) * (size_t)ny * ny);
        for (int i = 0; i < ny; i++) fac[i * ny + i] += mu;
        if (cholesky(fac, ny)) break;
        mu = mu > 0.0 ? mu * 100.0 : 1e-12 * (trace > 0.0 ? trace : 1.0);
        if (tries == 11) return 0;
    }
    memcpy(py, rhs, sizeof(double) * (size_t)ny);
    cholesky_solve(fac, ny, py);
    for (int j = 0; j < nw; j++) { /* pv = -A^-1 (gv + B' py) */
        double v = -s->y[j];
        for (int i = 0; i < ny; i++) v -= s->yy[(size_t)j * ny + i] * py[i];
        pv[j] = v;
    }
    memcpy(p->fac, fac, sizeof(double) * (size_t)ny * ny);
    p->have_factor = 1;
    return 1;
}

/* the chord step (py, pv) at a new gradient with the last split_step's Hessian, its factors kept: two
 * triangular solves in A and one in the Schur complement instead of A's factorisation (the simplified
 * Newton method, Deuflhard, Newton Methods for Nonlinear Problems, 2004, 2.1.4: its contraction the
 * Hessian's change over the last step, small once Newton's steps are) */
static void split_chord(split_t *p, const double *gy, const double *gv, double *py, double *pv)
{
    solver_t *s = p->s;
    int nw = s->nw, ny = p->ny;
    memcpy(s->y, gv, sizeof(double) * (size_t)nw);
    cholesky_solve(s->a, nw, s->y);
    for (int i = 0; i < ny; i++) {
        py[i] = -gy[i];
        for (int j = 0; j < nw; j++) py[i] += p->hyv[(size_t)i * nw + j] * s->y[j];
    }
    cholesky_solve(p->fac, ny, py);
    for (int j = 0; j < nw; j++) {
        double v = -s->y[j];
        for (int i = 0; i < ny; i++) v -= s->yy[(size_t)j * ny + i] * py[i];
        pv[j] = v;
    }
}

static double split_residual(const double *gy, int ny, const double *gv, int nw, double fscale)
{
    double r = 0.0;
    for (int i = 0; i < ny; i++) r = fmax(r, fabs(gy[i]));
    for (int j = 0; j < nw; j++) r = fmax(r, fabs(gv[j]));
    return r / fscale;
}

/* Newton with backtracking (newton's rules) in (y, v); y and v in, the equilibrium out */
static int newton_split(split_t *p, double *y, double *v, double fscale, double *residual, int *iterations)
{
    solver_t *s = p->s;
    int nw = s->nw, ny = p->ny, st = SL_ECHECK;
    double *gv = malloc(sizeof(double) * (size_t)nw), *pv = malloc(sizeof(double) * (size_t)nw);
    double *vt = malloc(sizeof(double) * (size_t)nw), *gvt = malloc(sizeof(double) * (size_t)nw);
    if (!gv || !pv || !vt || !gvt) {
        st = SL_ENOMEM;
        goto out;
    }
    double gy[NY_MAX], py[NY_MAX], yt[NY_MAX], gyt[NY_MAX], et;
    size_t ys = sizeof(double) * (size_t)ny, vs = sizeof(double) * (size_t)nw;
    double e = split_potential(p, y, v, gy, gv);
    p->have_factor = 0;
    for (*iterations = 0; *iterations < s->newton_max; (*iterations)++) {
        *residual = split_residual(gy, ny, gv, nw, fscale);
        if (*residual < 1e-10) {
            st = SL_OK;
            break;
        }
        if (p->have_factor && *residual < CHORD_BELOW) { /* the chord step, taken while it quarters the residual */
            split_chord(p, gy, gv, py, pv);
            for (int i = 0; i < ny; i++) yt[i] = y[i] + py[i];
            for (int j = 0; j < nw; j++) vt[j] = v[j] + pv[j];
            et = split_potential(p, yt, vt, gyt, gvt);
            if (split_residual(gyt, ny, gvt, nw, fscale) < 0.25 * *residual) {
                memcpy(y, yt, ys), memcpy(v, vt, vs), memcpy(gy, gyt, ys), memcpy(gv, gvt, vs);
                e = et;
                continue;
            }
            split_potential(p, y, v, gy, gv); /* the Hessian back at y for Newton's step */
        }
        if (!split_step(p, gy, gv, py, pv)) break;
        double slope = 0.0, t = 1.0;
        et = e;
        for (int i = 0; i < ny; i++) slope += gy[i] * py[i];
        for (int j = 0; j < nw; j++) slope += gv[j] * pv[j];
        int accepted = 0;
        for (int ls = 0; ls < 40; ls++, t *= 0.5) { /* Armijo, or the full step halving the residual */
            for (int i = 0; i < ny; i++) yt[i] = y[i] + t * py[i];
            for (int j = 0; j < nw; j++) vt[j] = v[j] + t * pv[j];
            et = split_potential(p, yt, vt, gyt, gvt);
            if (et <= e + 1e-4 * t * slope ||
                (ls == 0 && split_residual(gyt, ny, gvt, nw, fscale) < 0.5 * split_residual(gy, ny, gv, nw, fscale))) {
                accepted = 1;
                break;
            }
        }
        if (!accepted) {
            split_potential(p, y, v, gy, gv);
            break;
        }
        memcpy(y, yt, ys), memcpy(v, vt, vs), memcpy(gy, gyt, ys), memcpy(gv, gvt, vs);
        e = et;
    }
    if (st == SL_ECHECK && *residual < 1e-7) st = SL_OK; /* the last iterations at the rounding */
    if (st != SL_ENOMEM) split_at(p, y, v);
out:
    free(gv), free(pv), free(vt), free(gvt);
    return st;
}

static void disp_to_x(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d, double *x)
{
    double r = 0.5 * m->g.pitch_diameter;
    double v[NDOF] = {d->axial, d->radial, d->tilt * r, d->radial_t, d->tilt_t * r};
    memcpy(x, v, sizeof v);
}

/* the excess of a loaded contact's ellipses over the given edges (raceway.c's truncation_at):
 * (alpha + asin(2a/Dw) - edge) Dw/2, a = a_coef Q^(1/3) */
static void truncation_of(const sl_raceway_model_t *m, double q, double alpha, sl_ring_result_t *r)
{
    double edges[2] = {m->g.edge_angle_inner, m->g.edge_angle_outer};
    double a_coef[2] = {m->inner.a_coef, m->outer.a_coef};
    for (int ring = 0; ring < 2; ring++) {
        if (!(edges[ring] > 0.0)) continue;
        double end = alpha + asin(fmin(1.0, 2.0 * a_coef[ring] * cbrt(q) / m->g.ball_diameter));
        double ex = (end - edges[ring]) * 0.5 * m->g.ball_diameter;
        if (ex > r->truncation) r->truncation = ex;
        if (end / edges[ring] > r->reach) r->reach = end / edges[ring];
        if (ex > 0.0) r->truncated = 1;
    }
}

/* the element loads, q_max and the deflections at the solution */
static void result_fill(const sl_raceway_model_t *m, const sl_ring_model_t *rm, const double *x, const double *w,
                        const double *gw, sl_ring_result_t *r, double *q1, double *q2)
{
    int z = m->g.balls, radial = rm->radial && rm->radial_stiffness; /* w holds u beside it (sl_ring_solve's nw) */
    double rr = 0.5 * m->g.pitch_diameter;
    r->disp.axial = x[0], r->disp.radial = x[1], r->disp.tilt = x[2] / rr;
    r->disp.radial_t = x[3], r->disp.tilt_t = x[4] / rr;
    r->q_max = 0.0;
    r->q_max_pair = 0;
    r->truncated = 0;
    r->truncation = 0.0;
    r->reach = 0.0;
    r->contact_angle = m->g.contact_angle;
    for (int row = 0; row < m->rows; row++)
        for (int j = 0; j < z; j++)
            for (int p = 0; p < 2; p++) {
                double dr, dz, drx[NDOF], dzx[NDOF];
                line_at(m, row, j, p == 0 ? 1.0 : -1.0, x, w[j], radial ? w[z + j] : 0.0, &dr, &dz, drx, dzx);
                double q = contact_q(m, dr, dz), alpha = atan2(dz, dr); /* the centre line's slope */
                if (p == 0 && q1) q1[row * z + j] = q;
                if (p == 1 && q2) q2[row * z + j] = q;
                if (q > r->q_max) r->q_max = q;
                if (q > 0.0) truncation_of(m, q, alpha, r);
            }
    double best_psi = 0.0;
    for (int row = 0; row < m->rows && r->q_max > 0.0; row++) /* which of equal loads is named (raceway.h's tie) */
        for (int j = 0; j < z; j++)
            for (int p = 0; p < 2; p++) {
                double dr, dz, drx[NDOF], dzx[NDOF], psi = atan2(m->sin_psi[j], m->cos_psi[j]);
                line_at(m, row, j, p == 0 ? 1.0 : -1.0, x, w[j], radial ? w[z + j] : 0.0, &dr, &dz, drx, dzx);
                if (!(contact_q(m, dr, dz) >= r->q_max * (1.0 - SL_RACEWAY_TIE))) continue;
                if (r->q_max_pair && !sl_raceway_tie_before(psi, best_psi)) continue;
                r->q_max_ball = row * z + j;
                r->q_max_pair = p + 1;
                r->contact_angle = atan2(dz, dr);
                best_psi = psi;
            }
    r->q_max_psi = atan2(m->sin_psi[r->q_max_ball % z], m->cos_psi[r->q_max_ball % z]);
    double pc = m->inner.p_coef >= m->outer.p_coef ? m->inner.p_coef : m->outer.p_coef;
    r->p_max = pc * cbrt(r->q_max); /* p0 = p_coef Q^(1/3), Hertz (raceway.h) */
    r->safety_pressure = r->p_max > 0.0 ? m->p_limit / r->p_max : HUGE_VAL;
    r->ratio = r->rigid.q_max > 0.0 ? r->q_max / r->rigid.q_max : 1.0;
    for (int k = 0; k < 2; k++) { /* each ring's elastic deflection -C_k gw (the contacts' axial forces) */
        r->deflection_max[k] = 0.0;
        if (!rm->ring_compliance[k] || !gw) continue;
        for (int i = 0; i < z; i++) {
            double s = 0.0;
            for (int j = 0; j < z; j++) s += rm->ring_compliance[k][(size_t)i * z + j] * gw[j];
            r->deflection_max[k] = fmax(r->deflection_max[k], fabs(s));
        }
    }
}

int sl_ring_solve(const sl_raceway_model_t *m, const sl_ring_model_t *rm, const sl_raceway_load_t *load,
                  sl_ring_result_t *r, double *q1, double *q2, double *w, double *f_axial, sl_diag_t *diag)
{
    memset(r, 0, sizeof *r);
    int z = m->g.balls, st = sl_raceway_solve(m, load, NULL, &r->rigid, diag);
    if (st) return st;
    if (rm->balls != z)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "ring model of %d balls for a raceway of %d", rm->balls, z);
    double x[NDOF], rr = 0.5 * m->g.pitch_diameter;
    double xs[NDOF] = {0.0}, *wbody = NULL; /* the split solve: the structures' x, the rings' bodies' axial motion */
    int split = 0;
    disp_to_x(m, &r->rigid.disp, x);
    solver_t s;
    memset(&s, 0, sizeof s);
    int nw = rm->radial && rm->radial_stiffness ? 2 * z : z; /* the rings' unknowns: axial, then radial */
    double *wv = calloc((size_t)nw, sizeof(double)), *kmat = calloc((size_t)nw * nw, sizeof(double));
    double *work = malloc(sizeof(double) * (size_t)z * z), *gwc = calloc((size_t)nw, sizeof(double));
    double *w0 = calloc((size_t)nw, sizeof(double)), *ke = NULL;
    s.ev.nw = nw;
    s.ev.gw = malloc(sizeof(double) * (size_t)nw);
    s.ev.hww = malloc(sizeof(double) * (size_t)nw);
    s.ev.hxw = malloc(sizeof(double) * (size_t)nw * NDOF);
    s.ev.hwu = malloc(sizeof(double) * (size_t)z);
    s.u = malloc(sizeof(double) * (size_t)nw);
    s.kw = malloc(sizeof(double) * (size_t)nw);
    s.a = malloc(sizeof(double) * (size_t)nw * nw);
    s.y = malloc(sizeof(double) * (size_t)nw);
    s.yy = malloc(sizeof(double) * (size_t)nw * NDOF);
    st = SL_ENOMEM;
    if (!wv || !kmat || !work || !gwc || !w0 || !s.ev.gw || !s.ev.hww || !s.ev.hxw || !s.ev.hwu || !s.u || !s.kw ||
        !s.a || !s.y || !s.yy)
        goto out;
    if (rm->rigid) { /* the rigid rings: raceway.c's solution itself */
        result_fill(m, rm, x, wv, NULL, r, q1, q2);
        if (f_axial) {
            evaluate(m, x, wv, &s.ev);
            memcpy(f_axial, s.ev.gw, sizeof(double) * (size_t)z);
        }
        r->residual = r->rigid.residual;
        r->iterations = 0;
        st = SL_OK;
        goto out;
    }
    int inv = 1;
    split = rm->modes > 0 && rm->modes <= 6 && rm->mode_rigid && rm->mode_shape && rm->mode_stiffness &&
            rm->elastic_stiffness;
    if (split) /* the split solve needs no C^-1 (a soft structure's is not definite to rounding) */
        memset(kmat, 0, sizeof(double) * (size_t)z * z);
    else if (rm->stiffness) /* the model's own (sl_ring_model_init_prep), the same bits */
        memcpy(kmat, rm->stiffness, sizeof(double) * (size_t)z * z);
    else
        inv = spd_inverse(rm->compliance, z, kmat, work);
    if (inv <= 0) {
        st = inv < 0 ? SL_ENOMEM
                     : sl_diag_set(diag, SL_EINVAL, NULL, 0, "the rings' compliance at the balls is not positive definite");
        goto out;
    }
    if (nw > z) { /* the axial block spread to rows of nw, the radial block beside it: K = diag(C^-1, C_u^-1) */
        if (!(ke = calloc((size_t)nw * nw, sizeof(double)))) goto out;
        for (int i = z - 1; i >= 0; i--) /* the last row first: a row's new place is at or after its old */
            memmove(kmat + (size_t)i * nw, kmat + (size_t)i * z, sizeof(double) * (size_t)z);
        for (int i = 0; i < z; i++) {
            memset(kmat + (size_t)i * nw + z, 0, sizeof(double) * (size_t)z);
            memcpy(kmat + (size_t)(z + i) * nw + z, rm->radial_stiffness + (size_t)i * z, sizeof(double) * (size_t)z);
            if (rm->elastic_stiffness) memcpy(ke + (size_t)i * nw, rm->elastic_stiffness + (size_t)i * z, sizeof(double) * (size_t)z);
            memcpy(ke + (size_t)(z + i) * nw + z, rm->radial_stiffness + (size_t)i * z, sizeof(double) * (size_t)z);
        }
    }
    memcpy(w0, rm->w0, sizeof(double) * (size_t)z); /* radial: no initial gap */
    memcpy(wv, rm->w0, sizeof(double) * (size_t)z); /* the rigid rings seated on their faces */
    s.m = m, s.kmat = kmat, s.w0 = w0, s.z = z, s.nw = nw;
    s.newton_max = rm->newton_max > 0 ? rm->newton_max : NEWTON_MAX;
    double f[NDOF] = {load->fa, load->fr, load->m / rr, load->fr_t, load->m_t / rr};
    memcpy(s.f, f, sizeof f);
    double fscale = 0.0;
    for (int i = 0; i < NDOF; i++) fscale = fmax(fscale, fabs(f[i]));
    if (!(fscale > 0.0)) fscale = m->k_pair * pow(m->g.ball_diameter * 1e-3, 1.5) * z; /* no load: a small Hertz load */
    if (split) {
        split_t sp = {&s, rm->modes, NDOF + rm->modes, rm->mode_rigid, rm->mode_shape, rm->mode_stiffness,
                      nw > z ? ke : rm->elastic_stiffness, {0.0}, wv,
                      malloc(sizeof(double) * (size_t)(NDOF + rm->modes) * nw), {0.0}, 0};
        double y[NY_MAX] = {0.0}, *v = calloc((size_t)nw, sizeof(double));
        double *yy = realloc(s.yy, sizeof(double) * (size_t)(NDOF + rm->modes) * nw);
        wbody = calloc((size_t)z, sizeof(double));
        if (yy) s.yy = yy;
        memcpy(y, x, sizeof x);
        st = sp.hyv && v && yy && wbody ? newton_split(&sp, y, v, fscale, &r->residual, &r->iterations) : SL_ENOMEM;
        memcpy(xs, y, sizeof xs);
        memcpy(x, sp.xe, sizeof x); /* the contacts' view: result_fill's element loads */
        for (int j = 0; j < z && wbody; j++) /* the bodies' axial motion at the balls (line_at's axial of P' a) */
            for (int mo = 0; mo < rm->modes; mo++) {
                const double *pm = rm->mode_rigid + (size_t)mo * NDOF;
                wbody[j] += y[NDOF + mo] * (pm[0] + m->eta * (pm[2] * m->cos_psi[j] + pm[4] * m->sin_psi[j]));
            }
        free(sp.hyv), free(v);
    } else {
        st = newton(&s, x, wv, fscale, &r->residual, &r->iterations);
    }
    if (st != SL_OK && st != SL_ECHECK) goto out;
    if (st == SL_ECHECK) /* the last iterate is filled in all the same, its residual said */
        sl_diag_set(diag, SL_ECHECK, NULL, 0, "the flexible rings' equilibrium did not converge (residual %.3g)",
                    r->residual);
    evaluate(m, x, wv, &s.ev);
    memcpy(gwc, s.ev.gw, sizeof(double) * (size_t)nw);
    result_fill(m, rm, x, wv, gwc, r, q1, q2);
    if (split) { /* the structures' displacement; the rings' whole deflection, body and elastic */
        r->disp.axial = xs[0], r->disp.radial = xs[1], r->disp.tilt = xs[2] / rr;
        r->disp.radial_t = xs[3], r->disp.tilt_t = xs[4] / rr;
        for (int j = 0; j < z && wbody; j++) wv[j] += wbody[j];
    }
    if (w) memcpy(w, wv, sizeof(double) * (size_t)z);
    if (f_axial) memcpy(f_axial, gwc, sizeof(double) * (size_t)z); /* dU/dw_j: the contacts' axial force */
out:
    if (st == SL_OK && w && rm->rigid) memset(w, 0, sizeof(double) * (size_t)z);
    free(wv), free(kmat), free(work), free(gwc), free(wbody), free(w0), free(ke);
    free(s.ev.gw), free(s.ev.hww), free(s.ev.hxw), free(s.ev.hwu), free(s.u), free(s.kw), free(s.a), free(s.y), free(s.yy);
    return st;
}

/* ---------------------------------------------------------------- reading a condensed matrix */

/* the numbers of a file, '#' (text format) and '*' lines (CalculiX's keywords, "**" comments)
 * left out, separated by blanks or commas; a word (such as "nodes") is skipped and counted */
typedef struct {
    double *v;
    size_t n, cap;
    int words;
    char first[16];            /* the first word */
    char second[16];           /* the second word (the text format's "bolts") */
    size_t second_at;          /* the numbers before it */
} numbers_t;

static int numbers_push(numbers_t *nb, double x)
{
    if (nb->n == nb->cap) {
        size_t cap = nb->cap ? 2 * nb->cap : 1024;
        double *v = realloc(nb->v, cap * sizeof *v);
        if (!v) return SL_ENOMEM;
        nb->v = v, nb->cap = cap;
    }
    nb->v[nb->n++] = x;
    return SL_OK;
}

/* read the numbers of path; after_keyword: only those after a line starting with it (NULL: all) */
static int read_numbers(const char *path, const char *after_keyword, numbers_t *nb, sl_diag_t *diag)
{
    FILE *f = fopen(path, "r");
    if (!f) return sl_diag_set(diag, SL_EIO, path, 0, "cannot read the condensed matrix: %s", strerror(errno));
    char line[4096];
    int on = after_keyword == NULL, st = SL_OK;
    long ln = 0;
    while (st == SL_OK && fgets(line, sizeof line, f)) {
        ln++;
        if (line[0] == '*') {
            if (after_keyword) on = strncmp(line, after_keyword, strlen(after_keyword)) == 0;
            continue;
        }
        if (!on) continue;
        char *p = line;
        while (*p && *p != '#') {
            while (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r' || *p == '\n') p++;
            if (!*p || *p == '#') break;
            char *end;
            errno = 0;
            double x = strtod(p, &end);
            if (end == p) { /* a word: the first is kept */
                char *w = p;
                while (*p && *p != ' ' && *p != '\t' && *p != ',' && *p != '\n') p++;
                if (nb->words == 0) snprintf(nb->first, sizeof nb->first, "%.*s", (int)(p - w), w);
                if (nb->words == 1) snprintf(nb->second, sizeof nb->second, "%.*s", (int)(p - w), w), nb->second_at = nb->n;
                nb->words++;
                continue;
            }
            if (!isfinite(x) || errno == ERANGE)
                st = sl_diag_set(diag, SL_EINVAL, path, ln, "condensed matrix: a number out of range");
            else
                st = numbers_push(nb, x);
            p = end;
        }
    }
    if (ferror(f) && st == SL_OK) st = sl_diag_set(diag, SL_EIO, path, 0, "read error");
    fclose(f);
    return st;
}

static int set_nodes(sl_ring_t *ring, int n, const double *angle_deg, const char *path, sl_diag_t *diag)
{
    if (n < 3 || n > SL_RING_MAX_NODES)
        return sl_diag_set(diag, SL_EINVAL, path, 0, "condensed matrix: %d nodes; allowed 3 ... %d", n,
                           SL_RING_MAX_NODES);
    ring->nodes = n;
    ring->node_angle = malloc(sizeof(double) * (size_t)n);
    ring->stiffness = malloc(sizeof(double) * (size_t)n * n);
    if (!ring->node_angle || !ring->stiffness) return SL_ENOMEM;
    for (int i = 0; i < n; i++) {
        double a = angle_deg[i];
        if (!(a >= 0.0 && a < 360.0) || (i > 0 && !(a > angle_deg[i - 1])))
            return sl_diag_set(diag, SL_EINVAL, path, 0,
                               "condensed matrix: node %d's angle %g deg; the angles must ascend in 0 ... 360 deg", i + 1,
                               a);
        ring->node_angle[i] = a * SL_PI / 180.0;
    }
    return SL_OK;
}

/* the text format's bolt block after the matrix (ring.h): "bolts B", B angles (deg, ascending), B x n
 * influences (N per N); its equilibrium: a ring held on its bolts alone carries each unit load on them,
 * sum_b T_bj = +1 or -1, the same for every node (the axial statics of the free ring, to the file's 1e-4) */
static int read_bolt_block(sl_ring_t *ring, const numbers_t *nb, int n, const char *path, sl_diag_t *diag)
{
    size_t at = nb->second_at, left = nb->n - at;
    if (strcmp(nb->second, "bolts") != 0 || nb->words > 2)
        return sl_diag_set(diag, SL_EINVAL, path, 0, "condensed matrix: '%s' after the %d x %d matrix; only a bolt "
                           "block 'bolts B' (B angles, B x %d influences) may follow", nb->second, n, n, n);
    int b = left > 0 && nb->v[at] == floor(nb->v[at]) && nb->v[at] >= 3 && nb->v[at] <= SL_RING_MAX_BOLTS ? (int)nb->v[at] : 0;
    if (!b || left != 1 + (size_t)b + (size_t)b * n)
        return sl_diag_set(diag, SL_EINVAL, path, 0, "condensed matrix: the bolt block 'bolts B' needs B of 3 ... %d, "
                           "B angles and B x %d influences (%zu numbers after 'bolts')", SL_RING_MAX_BOLTS, n,
                           left ? left - 1 : 0);
    const double *ang = nb->v + at + 1, *inf = nb->v + at + 1 + b;
    ring->bolt_angle = malloc(sizeof(double) * (size_t)b);
    ring->bolt_influence = malloc(sizeof(double) * (size_t)b * n);
    if (!ring->bolt_angle || !ring->bolt_influence) return SL_ENOMEM;
    for (int i = 0; i < b; i++) {
        if (!(ang[i] >= 0.0 && ang[i] < 360.0) || (i > 0 && !(ang[i] > ang[i - 1])))
            return sl_diag_set(diag, SL_EINVAL, path, 0,
                               "condensed matrix: bolt %d's angle %g deg; the angles must ascend in 0 ... 360 deg", i + 1,
                               ang[i]);
        ring->bolt_angle[i] = ang[i] * SL_PI / 180.0;
    }
    double sense = 0.0;
    for (int j = 0; j < n; j++) {
        double sum = 0.0;
        for (int i = 0; i < b; i++) sum += inf[(size_t)i * n + j];
        if (j == 0) sense = sum < 0.0 ? -1.0 : 1.0;
        if (fabs(sum - sense) > 1e-4)
            return sl_diag_set(diag, SL_EINVAL, path, 0,
                               "condensed matrix: the bolts' forces under the unit load at node %d sum to %.6g, not %g as "
                               "at node 1: the ring must rest on its bolts alone (springs to the structure) and the block "
                               "be the bolts' tension per N of the balls' force", j + 1, sum, sense);
    }
    memcpy(ring->bolt_influence, inf, sizeof(double) * (size_t)b * n);
    ring->bolt_nodes = b;
    return SL_OK;
}

int sl_ring_read_condensed(sl_ring_t *ring, const char *path, const char *angles_path, sl_diag_t *diag)
{
    numbers_t nb = {0}, an = {0};
    ring->node_angle = NULL, ring->stiffness = NULL, ring->nodes = 0, ring->compliance = 0;
    ring->bolt_angle = NULL, ring->bolt_influence = NULL, ring->bolt_nodes = 0;
    int st;
    if (!angles_path) { /* the text format: "nodes N", N angles, N x N */
        st = read_numbers(path, NULL, &nb, diag);
        if (st == SL_OK && (nb.n < 1 || nb.words < 1 || nb.v[0] != floor(nb.v[0])))
            st = sl_diag_set(diag, SL_EINVAL, path, 0,
                             "condensed matrix: expected 'nodes N' (or 'compliance N'), N angles (deg), N x N");
        int n = st == SL_OK ? (int)nb.v[0] : 0;
        size_t matrix_end = nb.words > 1 ? nb.second_at : nb.n; /* the bolt block after the matrix (ring.h) */
        if (st == SL_OK && (n < 3 || n > SL_RING_MAX_NODES || matrix_end != 1 + (size_t)n + (size_t)n * n))
            st = sl_diag_set(diag, SL_EINVAL, path, 0,
                             "condensed matrix: %zu numbers after 'nodes %d'; expected %d angles and %d x %d entries",
                             matrix_end ? matrix_end - 1 : 0, n, n, n, n);
        if (st == SL_OK && nb.words > 1) st = read_bolt_block(ring, &nb, n, path, diag);
        if (st == SL_OK && strcmp(nb.first, "nodes") != 0 && strcmp(nb.first, "compliance") != 0)
            st = sl_diag_set(diag, SL_EINVAL, path, 0, "condensed matrix: '%s': the file starts with 'nodes N' "
                             "(a stiffness matrix, N/m) or 'compliance N' (m/N)", nb.first);
        ring->compliance = strcmp(nb.first, "compliance") == 0;
        if (st == SL_OK) st = set_nodes(ring, n, nb.v + 1, path, diag);
        for (int i = 0; st == SL_OK && i < n; i++)
            for (int j = 0; j < n; j++) {
                double a = nb.v[1 + n + (size_t)i * n + j], b = nb.v[1 + n + (size_t)j * n + i];
                if (fabs(a - b) > 1e-6 * (fabs(a) + fabs(b)))
                    st = sl_diag_set(diag, SL_EINVAL, path, 0, "condensed matrix: not symmetric at (%d, %d)", i + 1,
                                     j + 1);
                ring->stiffness[(size_t)i * n + j] = 0.5 * (a + b);
            }
    } else { /* CalculiX: the lower triangle after *MATRIX,TYPE=STIFFNESS; the angles from their file */
        st = read_numbers(path, "*MATRIX,TYPE=STIFFNESS", &nb, diag);
        if (st == SL_OK) st = read_numbers(angles_path, NULL, &an, diag);
        int n = (int)an.n;
        if (st == SL_OK && nb.n != (size_t)n * (n + 1) / 2)
            st = sl_diag_set(diag, SL_EINVAL, path, 0,
                             "condensed matrix: %zu entries after *MATRIX,TYPE=STIFFNESS, but %d node angles in %s need "
                             "%d (one retained degree of freedom per node, the axial: *RETAINED NODAL DOFS n, 3, 3)",
                             nb.n, n, angles_path, n * (n + 1) / 2);
        /* CalculiX orders the retained nodes by their numbers: sort them by angle, the matrix with them */
        int *order = st == SL_OK ? malloc(sizeof(int) * (size_t)(n > 0 ? n : 1)) : NULL;
        double *sorted = st == SL_OK ? malloc(sizeof(double) * (size_t)(n > 0 ? n : 1)) : NULL;
        if (st == SL_OK && (!order || !sorted)) st = SL_ENOMEM;
        for (int i = 0; st == SL_OK && i < n; i++) order[i] = i;
        for (int i = 1; st == SL_OK && i < n; i++) /* insertion sort of the node indices by angle */
            for (int j = i; j > 0 && an.v[order[j - 1]] > an.v[order[j]]; j--) {
                int t = order[j];
                order[j] = order[j - 1];
                order[j - 1] = t;
            }
        for (int i = 0; st == SL_OK && i < n; i++) sorted[i] = an.v[order[i]];
        if (st == SL_OK) st = set_nodes(ring, n, sorted, angles_path, diag);
        for (int i = 0; st == SL_OK && i < n; i++) /* sorted i, j: file rows order[i], order[j] */
            for (int j = 0; j < n; j++) {
                int a = order[i] > order[j] ? order[i] : order[j], b = order[i] > order[j] ? order[j] : order[i];
                ring->stiffness[(size_t)i * n + j] = nb.v[(size_t)a * (a + 1) / 2 + b]; /* row a holds columns 0 .. a */
            }
        free(order), free(sorted);
    }
    free(nb.v), free(an.v);
    if (st) {
        free(ring->node_angle), free(ring->stiffness), free(ring->bolt_angle), free(ring->bolt_influence);
        ring->node_angle = NULL, ring->stiffness = NULL, ring->nodes = 0;
        ring->bolt_angle = NULL, ring->bolt_influence = NULL, ring->bolt_nodes = 0;
        return st;
    }
    ring->kind = SL_RING_CONDENSED;
    return SL_OK;
}

int sl_ring_structure_open(const sl_ring_structure_t *s, sl_ring_t **rings, sl_diag_t *diag)
{
    sl_ring_t *r = malloc(2 * sizeof *r); /* about 12 kB each: not on the stack */
    *rings = r;
    if (!r) return SL_ENOMEM;
    memcpy(r, s->ring, 2 * sizeof *r);
    for (int k = 0; k < 2; k++)
        if (s->condensed[k][0]) r[k].node_angle = NULL, r[k].stiffness = NULL, r[k].bolt_angle = NULL, r[k].bolt_influence = NULL;
    int st = SL_OK;
    for (int k = 0; k < 2 && st == SL_OK; k++) {
        if (!s->condensed[k][0]) continue;
        st = sl_ring_read_condensed(&r[k], s->condensed[k], s->condensed_angles[k][0] ? s->condensed_angles[k] : NULL,
                                    diag);
        if (st == SL_OK && s->matrix_kind[k] && s->matrix_kind[k] != (r[k].compliance ? 2 : 1))
            st = sl_diag_set(diag, SL_EINVAL, s->condensed[k], 0, "the %s ring's matrix-unit is a %s's, and the file "
                             "holds a %s", k ? "outer" : "inner", s->matrix_kind[k] == 1 ? "stiffness" : "compliance",
                             r[k].compliance ? "compliance" : "stiffness");
        if (st == SL_OK)
            for (size_t i = 0; i < (size_t)r[k].nodes * r[k].nodes; i++) r[k].stiffness[i] *= s->matrix_scale[k];
    }
    if (st != SL_OK) {
        sl_ring_structure_close(s, r);
        *rings = NULL;
    }
    return st;
}

void sl_ring_structure_close(const sl_ring_structure_t *s, sl_ring_t *rings)
{
    if (!rings) return;
    for (int k = 0; k < 2; k++)
        if (s->condensed[k][0])
            free(rings[k].node_angle), free(rings[k].stiffness), free(rings[k].bolt_angle), free(rings[k].bolt_influence);
    free(rings);
}

int sl_ring_structure_model(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_structure_t *s,
                            sl_diag_t *diag)
{
    sl_ring_t *r;
    int st = sl_ring_structure_open(s, &r, diag);
    if (st == SL_OK) st = sl_ring_model_init(rm, m, &r[0], &r[1], diag);
    sl_ring_structure_close(s, r);
    return st;
}

/* ---------------------------------------------------------------- level 2's bolt block */

/* the most loaded of n bolts' forces f at psi (rad in the load frame; NULL: psi_i = i dpsi) by the tie
 * rule of raceway.h (sl_raceway_tie_before): of those within SL_RACEWAY_TIE of the largest force, the
 * nearest the pressed side, then the positive side of mirror images, then the first */
static int bolt_top(const double *f, const double *psi, int n, double dpsi)
{
    double top = -INFINITY;
    for (int i = 0; i < n; i++)
        if (f[i] > top) top = f[i];
    double floor_ = top - SL_RACEWAY_TIE * fabs(top);
    int best = -1;
    for (int i = 0; i < n; i++)
        if (f[i] >= floor_ &&
            (best < 0 || sl_raceway_tie_before(psi ? psi[i] : i * dpsi, psi ? psi[best] : best * dpsi)))
            best = i;
    return best < 0 ? 0 : best;
}

int sl_ring_condensed_bolt_forces(const sl_ring_t *ring, const sl_raceway_model_t *m, double angle, const double *g,
                                  double *force, double *force_max, double *psi_max, sl_diag_t *diag)
{
    if (!ring || ring->kind != SL_RING_CONDENSED || ring->bolt_nodes < 1 || !ring->bolt_influence || !g)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "the condensed matrix has no bolt block (ring.h)");
    int n = ring->nodes, z = m->g.balls, b = ring->bolt_nodes;
    double *gn = calloc((size_t)n, sizeof(double)), fb[SL_RING_MAX_BOLTS], pb[SL_RING_MAX_BOLTS];
    if (!gn) return SL_ENOMEM;
    for (int j = 0; j < z; j++) { /* the ball's force onto its nodes: P g (condensed_compliance's weights) */
        int lo, hi;
        double t;
        node_bracket(ring, atan2(m->sin_psi[j], m->cos_psi[j]) + angle, &lo, &hi, &t);
        gn[lo] += (1.0 - t) * g[j];
        gn[hi] += t * g[j];
    }
    for (int i = 0; i < b; i++) {
        double f = 0.0; /* F_b = sum_n T_bn g_n: the FE model's linear statics (ring.h) */
        for (int k = 0; k < n; k++) f += ring->bolt_influence[(size_t)i * n + k] * gn[k];
        if (force) force[i] = f;
        double psi = fmod(ring->bolt_angle[i] - angle, 2.0 * SL_PI);
        fb[i] = f, pb[i] = psi < 0.0 ? psi + 2.0 * SL_PI : psi;
    }
    int top = bolt_top(fb, pb, b, 0.0); /* which of equal forces is named (raceway.h's tie) */
    *force_max = fb[top], *psi_max = pb[top];
    free(gn);
    return SL_OK;
}

/* ---------------------------------------------------------------- in-plane bending, bolt forces */

double sl_ring_inplane_pinch(double radius, double youngs_modulus, double i_inplane, double theta, int nmax)
{
    double w = 0.0, qn = 2.0 / (SL_PI * radius); /* two unit loads' series, n = 2, 4, ... (ring.h) */
    for (int n = 2; n <= nmax; n += 2) {
        double nn1 = (double)n * n - 1.0;
        w -= qn * pow(radius, 4.0) / (youngs_modulus * i_inplane * nn1 * nn1) * cos(n * theta); /* inextensional ring */
    }
    return w;
}

/* the bolts' working forces from the structure's compression per radian comp (points, psi =
 * 2 pi i / points): its harmonics n <= keep (trapezoidal, periodic; ca, cb keep + 1 zeroed), n = 0
 * and 1 by the statics of the load (ring.h), a bolt's pitch share -(2 pi / n_b) C(psi) */
/* the circle's table: ct[k], st[k] = cos, sin 2 pi k / points (cos n psi_i = ct[n i mod points]: the
 * angle reduced exactly, no sine of n psi each) */
static void circle_table(int points, double *ct, double *st)
{
    for (int k = 0; k < points; k++) {
        ct[k] = cos(2.0 * SL_PI * k / points);
        st[k] = sin(2.0 * SL_PI * k / points);
    }
}

static int forces_from_compression(const double *comp, int points, int keep, const sl_raceway_load_t *load, int bolts,
                                   double db, double *ca, double *cb, double *force, double *force_max, double *psi_max)
{
    if (points < 1) return SL_EINVAL;
    double *ct = malloc(sizeof(double) * (size_t)(points > 0 ? points : 1)), *st = malloc(sizeof(double) * (size_t)(points > 0 ? points : 1));
    if (!ct || !st) {
        free(ct), free(st);
        return SL_ENOMEM;
    }
    circle_table(points, ct, st);
    for (int i = 0; i < points; i++)
        for (int n = 0, k = 0; n <= keep; n++, k = (k + i) % points) { /* its harmonics (trapezoidal, periodic) */
            ca[n] += comp[i] * ct[k] * (n ? 2.0 : 1.0) / points; /* k = n i mod points */
            cb[n] += comp[i] * st[k] * 2.0 / points;
        }
    ca[0] = load->fa / (2.0 * SL_PI); /* n = 0: the balls' axial forces sum to Fa (the flatness's part is 0) */
    if (keep >= 1) { /* n = 1: the load's moment over the bolt circle (ring.h) */
        ca[1] = load->m / (SL_PI * 0.5 * db);
        cb[1] = load->m_t / (SL_PI * 0.5 * db);
    }
    double *fs = force ? force : malloc(sizeof(double) * (size_t)points);
    if (!fs) {
        free(ct), free(st);
        return SL_ENOMEM;
    }
    for (int i = 0; i < points; i++) {
        double c = ca[0];
        for (int n = 1, k = i % points; n <= keep; n++, k = (k + i) % points) c += ca[n] * ct[k] + cb[n] * st[k];
        fs[i] = -2.0 * SL_PI / bolts * c; /* the bolt's pitch share, tension > 0 */
    }
    free(ct), free(st);
    int top = bolt_top(fs, NULL, points, 2.0 * SL_PI / points); /* which of equal forces is named (raceway.h's tie) */
    *force_max = fs[top];
    *psi_max = 2.0 * SL_PI * top / points;
    if (fs != force) free(fs);
    return SL_OK;
}

/* the working force of the bolts (sl_ring_bolt_forces) from a level-1 ring's factored system kk
 * and face vector bh (beam_factor) */
static int bolt_forces(const sl_ring_t *ring, double radius, int nh, const double *kk, const double *bh,
                       const sl_raceway_model_t *m, double angle, const sl_raceway_load_t *load, const double *g,
                       int bolts, double db, int points, double *force, double *force_max, double *psi_max)
{
    int z = m->g.balls, keep = (z < bolts ? z : bolts) / 2, nb = 2 * nh + 1, st = SL_ENOMEM;
    double *coef = malloc(sizeof(double) * (size_t)nb);
    double *phi = malloc(sizeof(double) * (size_t)nb), *comp = malloc(sizeof(double) * (size_t)points);
    double *ca = calloc((size_t)keep + 1, sizeof(double)), *cb = calloc((size_t)keep + 1, sizeof(double));
    double *ct = malloc(sizeof(double) * (size_t)points), *sn = malloc(sizeof(double) * (size_t)points);
    double *an = malloc(sizeof(double) * (size_t)(nh + 1)), *bn = malloc(sizeof(double) * (size_t)(nh + 1));
    if (!coef || !phi || !comp || !ca || !cb || !ct || !sn || !an || !bn) goto out;
    /* the seat's coefficients K^-1 (b_h - sum_j phi(theta_j) g_j) (ring.h) */
    memcpy(coef, bh, sizeof(double) * (size_t)nb);
    for (int j = 0; j < z; j++) { /* the balls push the seat by -g_j (g opens pair 1) */
        basis_at(nh, atan2(m->sin_psi[j], m->cos_psi[j]) + angle, phi);
        for (int q = 0; q < nb; q++) coef[q] -= g[j] * phi[q];
    }
    cholesky_solve(kk, nb, coef);
    /* u at theta = psi + angle in the load frame's harmonics: cos n theta = cos n psi cos n angle - sin n psi
     * sin n angle (and sin), so u = coef_0 + sum_n A_n cos n psi + B_n sin n psi, A_n = c_n cos na + s_n sin na,
     * B_n = s_n cos na - c_n sin na (c_n, s_n the cos and sin coefficients); cos n psi_i from the circle's table */
    circle_table(points, ct, sn);
    for (int n = 1; n <= nh; n++) {
        double cna = cos(n * angle), sna = sin(n * angle), cn = coef[2 * n - 1], sn_ = coef[2 * n];
        an[n] = cn * cna + sn_ * sna;
        bn[n] = sn_ * cna - cn * sna;
    }
    for (int i = 0; i < points; i++) { /* the structure's compression per radian, R k (h - u) */
        double th = 2.0 * SL_PI * i / points + angle, u = coef[0];
        for (int n = 1, k = i % points; n <= nh; n++, k = (k + i) % points) u += an[n] * ct[k] + bn[n] * sn[k];
        comp[i] = radius * foundation_at(ring, radius, th) * (face_height(ring, th) - u);
    }
    st = forces_from_compression(comp, points, keep, load, bolts, db, ca, cb, force, force_max, psi_max);
out:
    free(coef), free(phi), free(comp), free(ca), free(cb), free(ct), free(sn), free(an), free(bn);
    return st;
}

static int bolt_args_ok(const sl_ring_t *ring, int bolts, double db, int points)
{
    return ring && ring->kind == SL_RING_BEAM && bolts >= 1 && db > 0.0 && points >= 64;
}

int sl_ring_bolt_forces(const sl_ring_t *ring, const sl_raceway_model_t *m, double angle, const sl_raceway_load_t *load,
                        const double *g, int bolts, double db, int points, double *force, double *force_max,
                        double *psi_max, sl_diag_t *diag)
{
    if (!bolt_args_ok(ring, bolts, db, points))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "bolt forces: a level-1 ring, bolts and a bolt circle needed");
    int nh = harmonics_of(m->g.balls), nb = 2 * nh + 1, st = SL_ENOMEM;
    double radius = ring_radius(ring, 0.5 * m->g.pitch_diameter);
    double *kk = malloc(sizeof(double) * (size_t)nb * nb), *bh = malloc(sizeof(double) * (size_t)nb);
    if (kk && bh) st = beam_factor(ring, radius, nh, kk, bh, NULL);
    if (st == SL_EINVAL) sl_diag_set(diag, st, NULL, 0, "bolt forces: the ring's system is not positive definite");
    if (st == SL_OK)
        st = bolt_forces(ring, radius, nh, kk, bh, m, angle, load, g, bolts, db, points, force, force_max, psi_max);
    free(kk), free(bh);
    return st;
}

int sl_ring_prep_bolt_forces(const sl_ring_prep_t *p, int k, const sl_raceway_model_t *m, double angle,
                             const sl_raceway_load_t *load, const double *g, int bolts, double db, int points,
                             double *force, double *force_max, double *psi_max, sl_diag_t *diag)
{
    if (k < 0 || k > 1 || !bolt_args_ok(p->ring[k], bolts, db, points) || p->balls != m->g.balls)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "bolt forces: a level-1 ring, bolts and a bolt circle needed");
    return bolt_forces(p->ring[k], p->radius[k], p->nh[k], p->factor[k], p->face[k], m, angle, load, g, bolts, db,
                       points, force, force_max, psi_max);
}

/* the bolts' forces as an affine map of the balls' forces (ring.h sl_ring_bolt_map_t): bolt_forces'
 * chain is linear in g (the Galerkin solve, the Winkler compression, its harmonics); each harmonic
 * n = 2 .. keep of the compression, c_r = a_r - e_r' K^-1 (b_h - Phi_b g) with e_r = sum_i d_r(psi_i)
 * R k(theta_i) phi(theta_i) (d_r the trapezoidal rule's cos or sin n psi 2 / points) */
int sl_ring_prep_bolt_map(const sl_ring_prep_t *p, int k, const sl_raceway_model_t *m, double angle, int bolts,
                          double db, int points, sl_ring_bolt_map_t *map, sl_diag_t *diag)
{
    memset(map, 0, sizeof *map);
    if (k < 0 || k > 1 || !bolt_args_ok(p->ring[k], bolts, db, points) || p->balls != m->g.balls)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "bolt forces: a level-1 ring, bolts and a bolt circle needed");
    const sl_ring_t *ring = p->ring[k];
    int z = m->g.balls, keep = (z < bolts ? z : bolts) / 2, nh = p->nh[k], nb = 2 * nh + 1;
    int rows = keep >= 2 ? 2 * (keep - 1) : 0; /* (cos, sin) of n = 2 .. keep */
    if (keep > SL_RING_BOLT_MAP_KEEP || points > SL_RING_BOLT_MAP_POINTS)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "bolt map: %d harmonics (at most %d), %d points (at most %d)", keep,
                           SL_RING_BOLT_MAP_KEEP, points, SL_RING_BOLT_MAP_POINTS);
    map->balls = z, map->keep = keep, map->rows = rows, map->points = points, map->bolts = bolts, map->db = db;
    map->c0 = calloc((size_t)rows + 1, sizeof(double));
    map->h = calloc((size_t)rows * z + 1, sizeof(double));
    map->cs = malloc(sizeof(double) * (size_t)points * (keep + 1));
    map->sn = malloc(sizeof(double) * (size_t)points * (keep + 1));
    int mm = nh + keep; /* the foundation's harmonics C_m, S_m that e_r's products reach */
    double *e = calloc((size_t)rows * nb + 1, sizeof(double)), *phi = malloc(sizeof(double) * (size_t)nb);
    double *d = malloc(sizeof(double) * ((size_t)rows + 1)), *cw = calloc((size_t)mm + 1, sizeof(double));
    double *sw = calloc((size_t)mm + 1, sizeof(double));
    int st = SL_ENOMEM;
    if (!map->c0 || !map->h || !map->cs || !map->sn || !e || !phi || !d || !cw || !sw) goto out;
    for (int i = 0; i < points; i++) {
        double psi = 2.0 * SL_PI * i / points, th = psi + angle;
        for (int n = 0; n <= keep; n++) { /* the synthesis' table */
            map->cs[(size_t)i * (keep + 1) + n] = cos(n * psi);
            map->sn[(size_t)i * (keep + 1) + n] = sin(n * psi);
        }
        double w = p->radius[k] * foundation_at(ring, p->radius[k], th), hgt = face_height(ring, th);
        for (int n = 2; n <= keep; n++) { /* a_r: the face's own compression's harmonics */
            map->c0[2 * (n - 2)] += w * map->cs[(size_t)i * (keep + 1) + n] * 2.0 / points * hgt;
            map->c0[2 * (n - 2) + 1] += w * map->sn[(size_t)i * (keep + 1) + n] * 2.0 / points * hgt;
        }
        /* C_m, S_m = (2 / points) sum_i R k(theta_i) (cos, sin) m theta_i; m theta by the angle addition */
        double c1 = cos(th), s1 = sin(th), c = 1.0, sn = 0.0, wt = 2.0 * w / points;
        for (int m_ = 0; m_ <= mm; m_++) {
            cw[m_] += wt * c, sw[m_] += wt * sn;
            double cn = c * c1 - sn * s1;
            sn = sn * c1 + c * s1, c = cn;
        }
    }
    /* e_r = sum_i d_r(psi_i) R k phi(theta_i), psi = theta - angle, by the products' sums:
     * cos n psi = cos n th cos na + sin n th sin na, sin n psi = sin n th cos na - cos n th sin na, and
     * sum w cos n th cos p th = (C_{n+p} + C_|n-p|) / 2, sin sin = (C_|n-p| - C_{n+p}) / 2,
     * cos n th sin p th = (S_{n+p} - S_{n-p}) / 2, sin n th cos p th = (S_{n+p} + S_{n-p}) / 2 (S_-m = -S_m) */
    for (int n = 2; n <= keep; n++) {
        double ca = cos(n * angle), sa = sin(n * angle);
        double *ec = e + (size_t)(2 * (n - 2)) * nb, *es = ec + nb;
        for (int q = 0; q < nb; q++) {
            int pq = (q + 1) / 2, dn = n - pq, ad = dn < 0 ? -dn : dn;
            double sd = dn < 0 ? -sw[ad] : sw[ad]; /* S_{n-p} */
            double cc, sc; /* sum w cos n th phi_q, sum w sin n th phi_q */
            if (q == 0)
                cc = cw[n], sc = sw[n];
            else if (q % 2) /* phi_q = cos p th */
                cc = 0.5 * (cw[n + pq] + cw[ad]), sc = 0.5 * (sw[n + pq] + sd);
            else /* phi_q = sin p th */
                cc = 0.5 * (sw[n + pq] - sd), sc = 0.5 * (cw[ad] - cw[n + pq]);
            ec[q] = cc * ca + sc * sa;
            es[q] = sc * ca - cc * sa;
        }
    }
    if (rows > 0) { /* y_r = K^-1 e_r (K symmetric), the rows solved together (cholesky_solve's bits each) */
        double *et = malloc(sizeof(double) * (size_t)nb * rows);
        if (!et) goto out;
        for (int r = 0; r < rows; r++)
            for (int q = 0; q < nb; q++) et[(size_t)q * rows + r] = e[(size_t)r * nb + q];
        cholesky_solve_many_ld(p->factor[k], nb, nb, et, rows);
        for (int r = 0; r < rows; r++)
            for (int q = 0; q < nb; q++) e[(size_t)r * nb + q] = et[(size_t)q * rows + r];
        free(et);
    }
    for (int r = 0; r < rows; r++) /* c_r = a_r - y_r' b_h + y_r' Phi_b g */
        for (int q = 0; q < nb; q++) map->c0[r] -= e[(size_t)r * nb + q] * p->face[k][q];
    for (int j = 0; j < z; j++) {
        basis_at(nh, atan2(m->sin_psi[j], m->cos_psi[j]) + angle, phi);
        for (int r = 0; r < rows; r++) {
            double v = 0.0;
            for (int q = 0; q < nb; q++) v += e[(size_t)r * nb + q] * phi[q];
            map->h[(size_t)r * z + j] = v;
        }
    }
    st = SL_OK;
out:
    free(e), free(phi), free(d), free(cw), free(sw);
    if (st != SL_OK) sl_ring_bolt_map_free(map);
    return st;
}

void sl_ring_bolt_map_free(sl_ring_bolt_map_t *map)
{
    free(map->c0), free(map->h), free(map->cs), free(map->sn);
    memset(map, 0, sizeof *map);
}

void sl_ring_bolt_map_force(const sl_ring_bolt_map_t *map, const sl_raceway_load_t *load, const double *g,
                            double *force_max, double *psi_max)
{
    int keep = map->keep, z = map->balls;
    double ca[SL_RING_BOLT_MAP_KEEP + 1] = {0}, cb[SL_RING_BOLT_MAP_KEEP + 1] = {0};
    ca[0] = load->fa / (2.0 * SL_PI); /* n = 0 and 1 by the statics of the load, as bolt_forces */
    if (keep >= 1) {
        ca[1] = load->m / (SL_PI * 0.5 * map->db);
        cb[1] = load->m_t / (SL_PI * 0.5 * map->db);
    }
    for (int n = 2; n <= keep; n++) { /* c_r = c0_r + H_r g */
        const double *hc = map->h + (size_t)(2 * (n - 2)) * z, *hs = hc + z;
        double vc = map->c0[2 * (n - 2)], vs = map->c0[2 * (n - 2) + 1];
        for (int j = 0; j < z; j++) vc += hc[j] * g[j], vs += hs[j] * g[j];
        ca[n] = vc, cb[n] = vs;
    }
    double fs[SL_RING_BOLT_MAP_POINTS];
    for (int i = 0; i < map->points; i++) {
        const double *c = map->cs + (size_t)i * (keep + 1), *s = map->sn + (size_t)i * (keep + 1);
        double v = ca[0];
        for (int n = 1; n <= keep; n++) v += ca[n] * c[n] + cb[n] * s[n];
        fs[i] = -2.0 * SL_PI / map->bolts * v; /* the bolt's pitch share, tension > 0 */
    }
    int top = bolt_top(fs, NULL, map->points, 2.0 * SL_PI / map->points); /* which of equal forces (raceway.h's tie) */
    *force_max = fs[top];
    *psi_max = 2.0 * SL_PI * top / map->points;
}

/* the support's stiffness per unit length where the face is open: the structure in series with the
 * bolts alone, phi times the clamped joint's smeared n_b k_b / (2 pi R) (VDI 2230: a bolt's share
 * of the clamped joint's stiffness is Phi = k_b / (k_b + k_p)); bolts given rigid: the structure's */
static double open_foundation_at(const sl_ring_t *r, double radius, double theta, double phi)
{
    double ks = r->foundation_table.n > 0 ? table_at(&r->foundation_table, theta) : r->foundation;
    if (r->bolt_stiffness > 0.0) {
        double kb = phi * r->bolts * r->bolt_stiffness / (2.0 * SL_PI * radius);
        ks = 1.0 / (1.0 / ks + 1.0 / kb);
    }
    return ks;
}

/* the support's compression per radian at the compression d = h - u (m): closed R k_c d while that
 * stays above -c_open, beyond it the open joint's -c_open + R k_o (d - d_open), d_open = -c_open / (R k_c) */
static double support_law(double radius, double kc, double ko, double c_open, double d)
{
    double closed = radius * kc * d;
    if (closed >= -c_open) return closed;
    return -c_open + radius * ko * (d + c_open / (radius * kc));
}

static int open_args_ok(const sl_ring_t *ring, int bolts, double db, int points, double f_open, double phi)
{
    return bolt_args_ok(ring, bolts, db, points) && f_open >= 0.0 && isfinite(f_open) && phi > 0.0 && phi <= 1.0;
}

static void open_points_free(sl_ring_open_points_t *at)
{
    free(at->base), free(at->kc), free(at->ko), free(at->h);
    memset(at, 0, sizeof *at);
}

void sl_ring_open_ws_free(sl_ring_open_ws_t *ws)
{
    if (!ws) return;
    free(ws->base), free(ws->kc), free(ws->ko), free(ws->h);
    for (int a = 0; a < ws->n_at; a++) open_points_free(&ws->at[a]);
    memset(ws, 0, sizeof *ws);
}

int sl_ring_open_ws_init(sl_ring_open_ws_t *ws, const sl_ring_t *ring, const sl_raceway_model_t *m, double phi,
                         int points, sl_diag_t *diag)
{
    memset(ws, 0, sizeof *ws);
    if (!bolt_args_ok(ring, 1, 1.0, points) || !(phi > 0.0 && phi <= 1.0))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "open face: a level-1 ring, %d >= 64 points and a load factor in "
                           "(0, 1] (%g) needed", points, phi);
    ws->ring = ring, ws->balls = m->g.balls, ws->nh = harmonics_of(m->g.balls), ws->nb = 2 * ws->nh + 1;
    ws->ng = grid_of(ws->nh), ws->points = points, ws->phi = phi;
    ws->radius = ring_radius(ring, 0.5 * m->g.pitch_diameter);
    int ng = ws->ng, nb = ws->nb;
    ws->base = malloc(sizeof(double) * (size_t)ng * nb), ws->kc = malloc(sizeof(double) * (size_t)ng);
    ws->ko = malloc(sizeof(double) * (size_t)ng), ws->h = malloc(sizeof(double) * (size_t)ng);
    if (!ws->base || !ws->kc || !ws->ko || !ws->h) {
        sl_ring_open_ws_free(ws);
        return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory for the open face's workspace");
    }
    double dt = 2.0 * SL_PI / ng;
    for (int i = 0; i < ng; i++) { /* the Galerkin grid: basis, closed and open support, face height */
        double th = i * dt;
        basis_at(ws->nh, th, ws->base + (size_t)i * nb);
        ws->kc[i] = foundation_at(ring, ws->radius, th);
        ws->ko[i] = open_foundation_at(ring, ws->radius, th, phi);
        ws->h[i] = face_height(ring, th);
    }
    return SL_OK;
}

/* the workspace's points at the ring's angle: a slot made for it before, else made now (in a free
 * slot, or the last one remade); NULL when out of memory */
static const sl_ring_open_points_t *open_points_at(sl_ring_open_ws_t *ws, double angle)
{
    for (int a = 0; a < ws->n_at; a++)
        if (ws->at[a].angle == angle) return &ws->at[a];
    if (ws->n_at == SL_RING_OPEN_ANGLES) open_points_free(&ws->at[--ws->n_at]);
    sl_ring_open_points_t *at = &ws->at[ws->n_at];
    int np = ws->points, nb = ws->nb;
    at->base = malloc(sizeof(double) * (size_t)np * nb), at->kc = malloc(sizeof(double) * (size_t)np);
    at->ko = malloc(sizeof(double) * (size_t)np), at->h = malloc(sizeof(double) * (size_t)np);
    if (!at->base || !at->kc || !at->ko || !at->h) {
        open_points_free(at);
        return NULL;
    }
    at->angle = angle;
    for (int i = 0; i < np; i++) { /* theta = psi + angle at psi = 2 pi i / points */
        double psi = 2.0 * SL_PI * i / np, th = psi + angle;
        basis_at(ws->nh, th, at->base + (size_t)i * nb);
        at->kc[i] = foundation_at(ws->ring, ws->radius, th);
        at->ko[i] = open_foundation_at(ws->ring, ws->radius, th, ws->phi);
        at->h[i] = face_height(ws->ring, th);
    }
    ws->n_at++;
    return at;
}

/* the balls' load on the beam, R int phi (-g) at the balls, their n = 1 at the lever Rp / R (ring.h) */
static void open_ball_load(const sl_ring_open_ws_t *ws, const sl_raceway_model_t *m, double angle, const double *g,
                           double *phi_b, double *gb)
{
    int nb = ws->nb;
    for (int j = 0; j < m->g.balls; j++) { /* the balls push the seat by -g_j (held at the linear solution's) */
        basis_at(ws->nh, atan2(m->sin_psi[j], m->cos_psi[j]) + angle, phi_b);
        for (int q = 0; q < nb; q++) gb[q] += g[j] * phi_b[q];
    }
    /* the balls' moment at their pitch radius Rp onto the beam at R: its n = 1 load M / R (the ring's
     * section carries the lever; statics, as sl_ring_bolt_forces' n = 1), so the support's moment is M */
    gb[1] *= 0.5 * m->g.pitch_diameter / ws->radius;
    gb[2] *= 0.5 * m->g.pitch_diameter / ws->radius;
}

/* u_i = sum_q base_iq coef_q at rows points of the basis (rows x nb), four rows' sums side by side:
 * each in its own order q = 0 .. nb - 1 (the same bits as one at a time) */
static void basis_sums(const double *base, int rows, int nb, const double *coef, double *u)
{
    int i = 0;
    for (; i + 3 < rows; i += 4) {
        const double *b0 = base + (size_t)i * nb, *b1 = b0 + nb, *b2 = b1 + nb, *b3 = b2 + nb;
        double u0 = 0.0, u1 = 0.0, u2 = 0.0, u3 = 0.0;
        for (int q = 0; q < nb; q++) {
            u0 += b0[q] * coef[q];
            u1 += b1[q] * coef[q];
            u2 += b2[q] * coef[q];
            u3 += b3[q] * coef[q];
        }
        u[i] = u0, u[i + 1] = u1, u[i + 2] = u2, u[i + 3] = u3;
    }
    for (; i < rows; i++) {
        const double *bi = base + (size_t)i * nb;
        double ui = 0.0;
        for (int q = 0; q < nb; q++) ui += bi[q] * coef[q];
        u[i] = ui;
    }
}

/* the active set iterated (ring.h): coef the seat's coefficients, *n_open the open grid points,
 * *iterations the passes; kg, u (ng), kk (nb x nb), open (ng, zeroed) the caller's scratch */
static int open_active_set(const sl_ring_open_ws_t *ws, const double *gb, double c_open, double *kg, double *u,
                           double *kk, char *open, double *coef, int *n_open, int *iterations, sl_diag_t *diag)
{
    int nb = ws->nb, ng = ws->ng, st, it;
    double radius = ws->radius, dt = 2.0 * SL_PI / ng;
    const double *kc = ws->kc, *ko = ws->ko, *h = ws->h;
    for (it = 1; it <= 100; it++) { /* the active set: closed where the support holds the clamp, else open */
        for (int i = 0; i < ng; i++) kg[i] = open[i] ? ko[i] : kc[i];
        if ((st = beam_system_k(ws->ring, radius, ws->nh, kg, kk, NULL))) return st;
        if (!cholesky(kk, nb)) return sl_diag_set(diag, SL_EINVAL, NULL, 0, "open face: the ring's system is not positive definite");
        for (int q = 0; q < nb; q++) coef[q] = -gb[q];
        for (int i = 0; i < ng; i++) { /* R int (k h + e) phi, e = -c_open (1 - k_o / k_c) on the open arc */
            double e = open[i] ? -c_open * (1.0 - ko[i] / kc[i]) : 0.0, w = (radius * kg[i] * h[i] + e) * dt;
            const double *bi = ws->base + (size_t)i * nb;
            for (int q = 0; q < nb; q++) coef[q] += w * bi[q];
        }
        cholesky_solve(kk, nb, coef);
        basis_sums(ws->base, ng, nb, coef, u);
        int changed = 0;
        *n_open = 0;
        for (int i = 0; i < ng; i++) {
            char now = radius * kc[i] * (h[i] - u[i]) < -c_open;
            changed += now != open[i];
            open[i] = now;
            *n_open += now;
        }
        if (!changed) break;
    }
    *iterations = it;
    if (it > 100) return sl_diag_set(diag, SL_ECHECK, NULL, 0, "open face: the open arc did not settle in 100 iterations");
    return SL_OK;
}

int sl_ring_open_ws_forces(sl_ring_open_ws_t *ws, const sl_raceway_model_t *m, double angle,
                           const sl_raceway_load_t *load, const double *g, int bolts, double db, double f_open,
                           double *force, double *force_max, double *psi_max, double *open_arc, int *iterations,
                           sl_diag_t *diag)
{
    if (!open_args_ok(ws->ring, bolts, db, ws->points, f_open, ws->phi) || m->g.balls != ws->balls)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "open face: the workspace's ring and balls, bolts, a bolt circle "
                           "and an opening force >= 0 (%g N) needed", f_open);
    int z = m->g.balls, nb = ws->nb, ng = ws->ng, points = ws->points, keep = (z < bolts ? z : bolts) / 2;
    double radius = ws->radius, c_open = f_open * bolts / (2.0 * SL_PI); /* the opening force per radian of the circle */
    int st = SL_ENOMEM, n_open = 0, it = 0;
    double *kg = malloc(sizeof(double) * (size_t)ng), *kk = malloc(sizeof(double) * (size_t)nb * nb);
    double *u = malloc(sizeof(double) * (size_t)(ng > points ? ng : points));
    double *gb = calloc((size_t)nb, sizeof(double)), *coef = malloc(sizeof(double) * (size_t)nb);
    double *phi_b = malloc(sizeof(double) * (size_t)nb), *comp = malloc(sizeof(double) * (size_t)points);
    double *ca = calloc((size_t)keep + 1, sizeof(double)), *cb = calloc((size_t)keep + 1, sizeof(double));
    char *open = calloc((size_t)ng, 1);
    const sl_ring_open_points_t *at = open_points_at(ws, angle);
    if (!kg || !u || !kk || !gb || !coef || !phi_b || !comp || !ca || !cb || !open || !at) goto out;
    open_ball_load(ws, m, angle, g, phi_b, gb);
    if ((st = open_active_set(ws, gb, c_open, kg, u, kk, open, coef, &n_open, &it, diag))) goto out;
    basis_sums(at->base, points, nb, coef, u);
    for (int i = 0; i < points; i++) /* the support's compression at the points, by its law */
        comp[i] = support_law(radius, at->kc[i], at->ko[i], c_open, at->h[i] - u[i]);
    st = forces_from_compression(comp, points, keep, load, bolts, db, ca, cb, force, force_max, psi_max);
    if (open_arc) *open_arc = 2.0 * SL_PI * n_open / ng;
    if (iterations) *iterations = it;
out:
    if (st == SL_ENOMEM) sl_diag_set(diag, st, NULL, 0, "out of memory for the open face");
    free(kg), free(u), free(kk), free(gb), free(coef), free(phi_b), free(comp), free(ca), free(cb), free(open);
    return st;
}

int sl_ring_bolt_forces_open(const sl_ring_t *ring, const sl_raceway_model_t *m, double angle,
                             const sl_raceway_load_t *load, const double *g, int bolts, double db, double f_open,
                             double phi, int points, double *force, double *force_max, double *psi_max,
                             double *open_arc, int *iterations, sl_diag_t *diag)
{
    if (!open_args_ok(ring, bolts, db, points, f_open, phi))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "open face: a level-1 ring, bolts, a bolt circle, an opening "
                           "force >= 0 (%g N) and a load factor in (0, 1] (%g) needed", f_open, phi);
    sl_ring_open_ws_t ws;
    int st = sl_ring_open_ws_init(&ws, ring, m, phi, points, diag);
    if (st == SL_OK)
        st = sl_ring_open_ws_forces(&ws, m, angle, load, g, bolts, db, f_open, force, force_max, psi_max, open_arc,
                                    iterations, diag);
    sl_ring_open_ws_free(&ws);
    return st;
}

int sl_ring_lift_off(const double *force, int points, double f_open, double *arc, double *span, double *centre,
                     sl_diag_t *diag)
{
    if (points < 1 || !isfinite(f_open))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "lift-off: %d points, opening force %g N", points, f_open);
    int lifted = 0, run = 0, longest = 0, top = bolt_top(force, NULL, points, 2.0 * SL_PI / points), start = 0;
    while (start < points && force[start] >= f_open) start++; /* begin the runs at a closed point */
    for (int k = 0; k < points; k++) {
        int i = (start + k) % points;
        int open = force[i] >= f_open; /* F_KR <= 0: the face lifts (ring.h) */
        lifted += open;
        run = open ? run + 1 : 0;
        if (run > longest) longest = run;
    }
    *arc = 2.0 * SL_PI * lifted / points;
    *span = 2.0 * SL_PI * longest / points;
    *centre = 2.0 * SL_PI * top / points;
    return SL_OK;
}

/* bolt i's share of the circumference: half the gaps to its neighbours (the bolts' angles ascend,
 * periodic in 2 pi) */
static double bolt_share(const double *angle, int b, int i)
{
    double prev = i > 0 ? angle[i - 1] : angle[b - 1] - 2.0 * SL_PI;
    double next = i < b - 1 ? angle[i + 1] : angle[0] + 2.0 * SL_PI;
    return b == 1 ? 2.0 * SL_PI : 0.5 * (next - prev);
}

int sl_ring_condensed_lift_off(const sl_ring_t *ring, double angle, const double *force, double f_open, double *arc,
                               double *span, double *centre, sl_diag_t *diag)
{
    if (!ring || ring->kind != SL_RING_CONDENSED || ring->bolt_nodes < 1 || !ring->bolt_angle || !force)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "lift-off: the condensed matrix has no bolt block (ring.h)");
    if (!isfinite(f_open))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "lift-off: opening force %g N", f_open);
    int b = ring->bolt_nodes, start = 0;
    double lifted = 0.0, run = 0.0, longest = 0.0, pb[SL_RING_MAX_BOLTS];
    for (int i = 0; i < b; i++) pb[i] = ring->bolt_angle[i] - angle; /* the load frame (the tie's rule takes it mod 2 pi) */
    int top = bolt_top(force, pb, b, 0.0); /* which of equal forces is named (raceway.h's tie) */
    while (start < b && force[start] >= f_open) start++; /* begin the runs at a closed bolt */
    for (int k = 0; k < b; k++) {
        int i = (start + k) % b;
        double share = bolt_share(ring->bolt_angle, b, i);
        int open = force[i] >= f_open; /* F_KR = FM,min - FZ - (1 - Phi) FA <= 0: the bolt lifts (VDI 2230 R5) */
        lifted += open ? share : 0.0;
        run = open ? run + share : 0.0;
        longest = fmax(longest, run);
    }
    double psi = fmod(ring->bolt_angle[top] - angle, 2.0 * SL_PI); /* the load frame, as sl_ring_condensed_bolt_forces */
    *arc = lifted;
    *span = longest;
    *centre = psi < 0.0 ? psi + 2.0 * SL_PI : psi;
    return SL_OK;
}
