/* SPDX-License-Identifier: Apache-2.0 */
/* roller.c — the roller slewing ring by slices: profiles, the rigid-ring equilibrium, slice
 * pressures and the slice life.  Sources in roller.h. */
#include "roller.h"

#include "base.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define NDOF 5
#define SOLVE_TOL 1e-11
#define NEAR_TOL 1e-6    /* below it the line search also takes a step that halves the residual */
#define STALL_TOL 1e-10  /* below it a step that does not halve the residual ends the solve */
#define MAX_ITER 300

/* ---------------------------------------------------------------- model */

static const char *row_name(const sl_roller_geometry_t *g, int r)
{
    static const char *const three[] = {"axial row", "retaining row", "radial row"};
    return g->arrangement == SL_ROLLER_CROSSED ? "crossed row" : three[r];
}

/* the raceway's usable width (0 = not given) holds the whole roller; the axial play needs the width */
static int validate_width(const sl_roller_row_t *w, const char *name, sl_diag_t *diag)
{
    if (!(w->raceway_width >= 0.0 && isfinite(w->raceway_width)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's raceway width %g m must be >= 0 (0 = not given)",
                           name, w->raceway_width);
    if (w->raceway_width > 0.0 && w->roller_length > w->raceway_width)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's rollers (length %g m) are longer than its "
                           "raceway width %g m: the raceway's edges would cut the rollers' length", name,
                           w->roller_length, w->raceway_width);
    if (w->has_axial_play && !(w->raceway_width > 0.0))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's axial play needs its raceway width", name);
    if (w->has_axial_play && !(w->axial_play >= 0.0 && w->axial_play <= w->raceway_width))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's axial play %g m must be in 0 .. its raceway "
                           "width %g m", name, w->axial_play, w->raceway_width);
    return SL_OK;
}

static int validate_row(const sl_roller_geometry_t *g, int r, sl_diag_t *diag)
{
    const sl_roller_row_t *w = &g->row[r];
    const char *name = row_name(g, r);
    if (w->rollers <= 0)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s has no rollers (rollers = %d)", name, w->rollers);
    if (w->rollers < 3 || w->rollers > SL_ROLLER_MAX_ROLLERS)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's rollers = %d must be in 3..%d", name, w->rollers,
                           SL_ROLLER_MAX_ROLLERS);
    if (g->arrangement == SL_ROLLER_CROSSED && w->rollers % 2)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: a crossed-roller ring needs an even roller count (the "
                           "rollers alternate between the two directions), got %d", w->rollers);
    if (!(w->roller_diameter > 0.0 && isfinite(w->roller_diameter)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's roller diameter %g m must be > 0", name,
                           w->roller_diameter);
    if (!(w->roller_length > 0.0 && isfinite(w->roller_length)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's roller length %g m must be > 0", name,
                           w->roller_length);
    if (!(w->pitch_diameter > 2.0 * w->roller_diameter && isfinite(w->pitch_diameter)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's pitch diameter %g m must exceed twice the roller "
                           "diameter %g m", name, w->pitch_diameter, w->roller_diameter);
    /* the rollers side by side on the pitch circle: the diameter (radial, crossed) or the width across the axis */
    if ((double)w->rollers * w->roller_diameter >= SL_PI * w->pitch_diameter)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: %d rollers of %g m do not fit on the %s's pitch circle of "
                           "%g m", w->rollers, w->roller_diameter, name, w->pitch_diameter);
    if (!isfinite(w->clearance) || fabs(w->clearance) >= 0.1 * w->roller_diameter)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's clearance |%g| m must be below a tenth of the "
                           "roller diameter", name, w->clearance);
    if (!isfinite(w->height))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the %s's height must be finite", name);
    if (!(w->roller_length - 2.0 * g->edge_radius > 0.0))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the edge radii (2 x %g m) leave no straight length of the "
                           "%s's rollers (length %g m)", g->edge_radius, name, w->roller_length);
    return validate_width(w, name, diag);
}

static int validate(const sl_roller_geometry_t *g, sl_diag_t *diag)
{
    if (g->arrangement != SL_ROLLER_CROSSED && g->arrangement != SL_ROLLER_THREE_ROW)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the arrangement must be crossed or three-row");
    if (g->profile != SL_ROLLER_STRAIGHT && g->profile != SL_ROLLER_CROWNED && g->profile != SL_ROLLER_LOGARITHMIC)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the profile must be straight, crowned or logarithmic");
    if (!(g->edge_radius >= 0.0 && isfinite(g->edge_radius)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: edge radius %g m must be >= 0", g->edge_radius);
    if (g->profile == SL_ROLLER_CROWNED && !(g->crown_radius > 0.0 && isfinite(g->crown_radius)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: a crowned profile needs its crown radius > 0 (got %g m)",
                           g->crown_radius);
    if (!(g->profile_load >= 0.0 && isfinite(g->profile_load)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: profile load %g N must be >= 0 (0 = at the pressure "
                           "limit)", g->profile_load);
    if (g->slices < 0 || g->slices > SL_ROLLER_MAX_SLICES)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: slices = %d must be in 1..%d (0 = %d)", g->slices,
                           SL_ROLLER_MAX_SLICES, SL_ROLLER_DEFAULT_SLICES);
    if (!(g->contact_angle >= 0.0 && g->contact_angle < 0.5 * SL_PI))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: contact angle %g rad must be in (0, pi/2) (0 = 45 deg)",
                           g->contact_angle);
    if (!(g->youngs_modulus >= 0.0 && isfinite(g->youngs_modulus)) || !(g->poisson_ratio >= 0.0 && g->poisson_ratio < 0.5))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: youngs-modulus >= 0 and poisson-ratio in [0, 0.5) (0 = steel)");
    if (!(g->pressure_limit >= 0.0 && isfinite(g->pressure_limit)) || !isfinite(g->first_roller_angle))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: pressure limit >= 0 and a finite first roller angle");
    if (g->rotating_ring != SL_RACEWAY_INNER_ROTATES && g->rotating_ring != SL_RACEWAY_OUTER_ROTATES)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: rotating-ring must be inner or outer");
    int rows = g->arrangement == SL_ROLLER_CROSSED ? 1 : 3, rc;
    for (int r = 0; r < rows; r++)
        if ((rc = validate_row(g, r, diag)))
            return rc;
    return SL_OK;
}

/* Lundberg-Palmgren's line-contact rating of a raceway (the whole roller), N; Dwe, Lwe in mm:
 * Qc = 552 (1 -+ gamma)^(29/27) (1 +- gamma)^(-1/4) (Dwe/Dpw)^(2/9) Dwe^(29/27) Lwe^(7/9) Z^(-1/4)
 * (upper signs inner; Harris & Kotzalas [S], ISO/TR 1281-1 without b_m [U]) */
static double contact_rating(double dwe, double lwe, double dpw, double cos_a, int z, int outer)
{
    double gam = dwe * cos_a / dpw, sgn = outer ? -1.0 : 1.0;
    return 552.0 * pow(1.0 - sgn * gam, 29.0 / 27.0) * pow(1.0 + sgn * gam, -0.25) * pow(dwe / dpw, 2.0 / 9.0) *
           pow(dwe * 1e3, 29.0 / 27.0) * pow(lwe * 1e3, 7.0 / 9.0) * pow((double)z, -0.25);
}

/* the profile's gap against both raceways at s (m) along the effective length lwe */
static double profile_gap(const sl_roller_geometry_t *g, double lwe, double qd, double e, double nu, double s)
{
    if (g->profile == SL_ROLLER_CROWNED)
        return 2.0 * s * s / (2.0 * g->crown_radius);                 /* circular crown, parabola of radius Rc */
    if (g->profile == SL_ROLLER_LOGARITHMIC) {
        double u = 2.0 * s / lwe;                                      /* Lundberg 1939 (Harris & Kotzalas [S]) */
        return 2.0 * 2.0 * qd * (1.0 - nu * nu) / (SL_PI * e * lwe) * log(1.0 / (1.0 - u * u));
    }
    return 0.0;
}

static void init_row(sl_roller_model_t *m, int r, sl_roller_row_kind_t kind, double e, double nu)
{
    const sl_roller_geometry_t *g = &m->g;
    const sl_roller_row_t *w = &g->row[r];
    sl_roller_row_model_t *row = &m->row[r];
    int ns = m->slices;
    row->kind = kind;
    row->z = w->rollers;
    row->lwe = w->roller_length - 2.0 * g->edge_radius;               /* ISO 281's Lwe: less the edge radii */
    row->width = row->lwe / ns;
    row->gap = 0.5 * w->clearance;
    row->raceway_width = w->raceway_width;
    /* the free travel of a roller whose ends may reach the raceway's edges, unless given */
    row->axial_play = w->has_axial_play ? w->axial_play
                      : w->raceway_width > 0.0 ? w->raceway_width - w->roller_length : 0.0;
    row->radius = 0.5 * w->pitch_diameter;
    double alpha = kind == SL_ROLLER_ROW_CROSSED ? g->contact_angle : kind == SL_ROLLER_ROW_RADIAL ? 0.0 : 0.5 * SL_PI;
    row->sin_a = kind == SL_ROLLER_ROW_RADIAL ? 0.0 : kind == SL_ROLLER_ROW_CROSSED ? sin(alpha) : 1.0;
    row->cos_a = kind == SL_ROLLER_ROW_RADIAL ? 1.0 : kind == SL_ROLLER_ROW_CROSSED ? cos(alpha) : 0.0;
    /* ISO/TS 16281:2008 [U]: Q = 35948 Lwe^(8/9) delta^(10/9) (N, mm), so per slice of width w
     * q = 35948 Lwe^(-1/9) w delta^(10/9); in m: x 1e3^(2) (mm^(-1/9) mm delta^(10/9) -> m), E scaled */
    double c_l = SL_ROLLER_SLICE_CONSTANT * 1e6 * pow(row->lwe, -1.0 / 9.0);
    double steel = SL_STEEL_YOUNGS_MODULUS / (1.0 - SL_STEEL_POISSON * SL_STEEL_POISSON);
    row->c_slice = c_l * row->width * (e / (1.0 - nu * nu)) / steel; /* line contact: Q ~ E' at a given approach */
    double gam = w->roller_diameter * row->cos_a / w->pitch_diameter;
    row->r_inner = 0.5 * w->roller_diameter * (1.0 - gam);             /* Harris: Rx = D (1 - gamma) / 2, inner */
    /* the design load of the logarithmic profile: p0 = p_lim on the straight length (Johnson 4.45) */
    double qd = g->profile_load > 0.0 ? g->profile_load : SL_PI * row->r_inner * m->p_limit * m->p_limit / m->e_star * row->lwe;
    for (int k = 0; k < ns; k++) {
        row->s[k] = -0.5 * row->lwe + (k + 0.5) * row->width;
        row->s_max = fmax(row->s_max, fabs(row->s[k]));
        row->profile[k] = profile_gap(g, row->lwe, qd, e, nu, row->s[k]);
    }
    for (int j = 0; j < row->z; j++) {
        double psi = g->first_roller_angle + 2.0 * SL_PI * (double)j / (double)row->z;
        row->cos_psi[j] = cos(psi);
        row->sin_psi[j] = sin(psi);
    }
    int z = kind == SL_ROLLER_ROW_CROSSED ? row->z / 2 : row->z; /* crossed: each flank meets every other roller */
    for (int o = 0; o < 2; o++)
        row->qc[o] = contact_rating(w->roller_diameter, row->lwe, w->pitch_diameter, row->cos_a, z, o) *
                     pow(1.0 / ns, 7.0 / 9.0);                             /* ISO/TS 16281: q_c = Qc (1/ns)^(7/9) [U] */
}

/* the raceway's hardness below the 58 HRC basis (raceway.h's rule, one home): the pressure limit
 * x f_s^(1/2) (line contact), the contact ratings x f_H; after the rows, so that the logarithmic
 * profile (the roller's own shape) keeps its design load at the basis' limit */
static int roller_hardness(sl_roller_model_t *m, sl_diag_t *diag)
{
    const sl_roller_geometry_t *g = &m->g;
    if (!(g->case_depth >= 0.0 && isfinite(g->case_depth)) || !(g->core_yield >= 0.0 && isfinite(g->core_yield)))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: case depth and core strength must be >= 0 (0 = not given)");
    int rc = sl_raceway_hardness_of(g->hardness, g->hardness_scale, &m->hardness, diag);
    if (rc)
        return rc;
    m->p_limit = g->pressure_limit * m->hardness.pressure_line; /* raceway.h: p_lim f_s^(1/2) for line contact */
    for (int r = 0; r < m->rows; r++)
        for (int o = 0; o < 2; o++)
            m->row[r].qc[o] *= m->hardness.dynamic;                 /* raceway.h: f_H = (HRC/58)^3.6 on the ratings */
    return SL_OK;
}

int sl_roller_model_init(sl_roller_model_t *m, const sl_roller_geometry_t *g, sl_diag_t *diag)
{
    int rc = validate(g, diag);
    if (rc)
        return rc;
    memset(m, 0, sizeof *m);
    m->g = *g;
    double e = g->youngs_modulus > 0.0 ? g->youngs_modulus : SL_STEEL_YOUNGS_MODULUS;
    double nu = g->poisson_ratio > 0.0 ? g->poisson_ratio : SL_STEEL_POISSON;
    m->g.youngs_modulus = e;
    m->g.poisson_ratio = nu;
    m->g.contact_angle = g->contact_angle > 0.0 ? g->contact_angle : 0.25 * SL_PI;
    m->g.pressure_limit = g->pressure_limit > 0.0 ? g->pressure_limit : SL_ROLLER_LIMIT;
    m->p_limit = m->g.pressure_limit;
    m->e_star = e / (2.0 * (1.0 - nu * nu));                           /* Johnson: 1/E* = sum (1 - nu^2)/E */
    m->slices = g->slices > 0 ? g->slices : SL_ROLLER_DEFAULT_SLICES;
    m->g.slices = m->slices;
    if (g->arrangement == SL_ROLLER_CROSSED) {
        m->rows = 1;
        init_row(m, 0, SL_ROLLER_ROW_CROSSED, e, nu);
    } else {
        m->rows = 3;
        init_row(m, 0, SL_ROLLER_ROW_AXIAL, e, nu);
        init_row(m, 1, SL_ROLLER_ROW_RETAINING, e, nu);
        init_row(m, 2, SL_ROLLER_ROW_RADIAL, e, nu);
    }
    for (int r = 0; r < m->rows; r++)
        if (m->row[r].radius > m->r_ref)
            m->r_ref = m->row[r].radius;
    return roller_hardness(m, diag);
}

/* x^(1/9) for x > 0 to within 3 ulp (exp(log(x) / 9) is within 5): x = 2^(9 q + r) m, m in [1, 2),
 * r in 0..8, so x^(1/9) = 2^q 2^(r/9) 1.5^(1/9) p with p = (m / 1.5)^(1/9) = (1 + t)^(1/9),
 * t = (m - 1.5) / 1.5, |t| <= 1/3: the binomial series to t^7 (relative error below 2.3e-6), then one
 * step of Halley's method on 1.5 p^9 = m (cubic: the error becomes 6.7 e^3, below rounding).
 * Only for normal x (x >= DBL_MIN, finite): others give a meaningless number, without a branch, so
 * that a loop of these vectorizes (ninth_roots). */
static inline __attribute__((always_inline)) double ninth_root_normal(double x)
{
    static const double start[9] = {                 /* 2^(r/9) 1.5^(1/9), r = 0..8, to 17 digits */
        1.0460819186432146, 1.129830963909753, 1.2202849358728105, 1.3179806292130023, 1.4234978142529127,
        1.5374626775757694, 1.6605515380991513, 1.7934948606565868, 1.9370815909054462};
    const double c1 = 1.0 / 9.0, c2 = c1 * (c1 - 1.0) / 2.0, c3 = c2 * (c1 - 2.0) / 3.0, /* binomial coefficients */
                 c4 = c3 * (c1 - 3.0) / 4.0, c5 = c4 * (c1 - 4.0) / 5.0, c6 = c5 * (c1 - 5.0) / 6.0,
                 c7 = c6 * (c1 - 6.0) / 7.0;                                  /* C(1/9, n) = C(1/9, n-1) (1/9 - n + 1) / n */
    uint64_t bits, mant_bits, scale_bits;
    memcpy(&bits, &x, sizeof bits);
    uint64_t biased = (bits >> 52) + 3u;                                    /* e + 1026 = e + 9 x 114, never negative */
    uint64_t q9 = (biased * 7282u) >> 16;                                   /* biased / 9 for biased < 4100 (7282 = 2^16 / 9 rounded up) */
    uint64_t r = biased - 9u * q9;                                          /* (64-bit lanes throughout: they vectorize) */
    mant_bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;     /* m in [1, 2) */
    scale_bits = (q9 - 114u + 1023u) << 52;                                 /* 2^q, q = biased / 9 - 114 */
    double m, scale;
    memcpy(&m, &mant_bits, sizeof m);
    memcpy(&scale, &scale_bits, sizeof scale);
    double t = (m - 1.5) * (2.0 / 3.0);
    double t2 = t * t, t4 = t2 * t2;                                        /* the series by Estrin's scheme */
    double p = ((1.0 + c1 * t) + t2 * (c2 + c3 * t)) + t4 * ((c4 + c5 * t) + t2 * (c6 + c7 * t));
    double p2 = p * p, p4 = p2 * p2, u = 1.5 * (p4 * p4 * p);
    p *= (4.0 * u + 5.0 * m) / (5.0 * u + 4.0 * m);                         /* Halley on 1.5 p^9 = m: p ((n-1) u + (n+1) m) / ((n+1) u + (n-1) m) */
    return p * (start[r] * scale);
}

/* x^(1/9): ninth_root_normal, or pow for subnormal, infinite or NaN x */
static inline double ninth_root(double x)
{
    if (!(x >= DBL_MIN && x <= DBL_MAX))
        return pow(x, 1.0 / 9.0);
    return ninth_root_normal(x);
}

double sl_roller_ninth_root(double x)
{
    return ninth_root(x);
}

/* root[k] = ninth_root(x[k]), k < n: first the branch-free roots of every x (no chain from one to
 * the next: they vectorize), then pow for the few x that are not normal.  roller.c is compiled
 * without FMA contraction (CMakeLists.txt), so every copy gives the bits of ninth_root. */
static inline __attribute__((always_inline)) void ninth_roots_loop(const double *restrict x, double *restrict root, int n)
{
    for (int k = 0; k < n; k++)
        root[k] = ninth_root_normal(x[k]);
    for (int k = 0; k < n; k++)
        if (!(x[k] >= DBL_MIN && x[k] <= DBL_MAX))
            root[k] = pow(x[k], 1.0 / 9.0);
}

/* the copy for any processor (two wide on x86-64's SSE2) */
static void ninth_roots_default(const double *restrict x, double *restrict root, int n)
{
    ninth_roots_loop(x, root, n);
}

#if defined(__x86_64__)
/* the copy for AVX2 processors: four wide */
__attribute__((target("avx2"))) static void ninth_roots_avx2(const double *restrict x, double *restrict root, int n)
{
    ninth_roots_loop(x, root, n);
}
#endif

/* 1 when the AVX2 copy runs, 0 the default; -1 until the first batch (or sl_roller_set_avx2) chooses */
static _Atomic int roots_avx2 = -1;

int sl_roller_set_avx2(int on)
{
    if (on && !sl_isa_supported(SL_ISA_AVX2))
        return SL_EINVAL;
    roots_avx2 = on != 0;
    return SL_OK;
}

int sl_roller_avx2(void)
{
    int on = roots_avx2;
    if (on >= 0)
        return on;
    on = sl_isa_supported(SL_ISA_AVX2) && sl_isa_default(SL_ISA_AVX512) != SL_ISA_SCALAR; /* isa.h */
    roots_avx2 = on;
    return on;
}

void sl_roller_ninth_roots(const double *x, double *root, int n)
{
#if defined(__x86_64__)
    if (sl_roller_avx2()) {
        ninth_roots_avx2(x, root, n);
        return;
    }
#endif
    ninth_roots_default(x, root, n);
}

double sl_roller_slice_load(const sl_roller_row_model_t *row, double delta)
{
    return delta > 0.0 ? row->c_slice * delta * ninth_root(delta) : 0.0; /* q = c w delta^(10/9), ISO/TS 16281 */
}

double sl_roller_pressure(const sl_roller_model_t *m, int row, double q)
{
    const sl_roller_row_model_t *w = &m->row[row];
    return sqrt(q / w->width * m->e_star / (SL_PI * w->r_inner));     /* Hertz line contact, Johnson eq. 4.45 */
}

/* ---------------------------------------------------------------- kinematics */

/* the normal of roller j of a row: its radial and axial components */
static void normal(const sl_roller_row_model_t *w, int j, double *nr, double *nz)
{
    *nr = w->cos_a;
    *nz = w->sin_a;
    if (w->kind == SL_ROLLER_ROW_RETAINING || (w->kind == SL_ROLLER_ROW_CROSSED && (j & 1)))
        *nz = -w->sin_a;
}

/* Roller j of row r at the physical displacement d: delta_k = a - s_k theta - gap - g_k, with
 * a = nz u_axial + nr u_radial(psi) + theta(psi) lever, lever = rho0 nz - z0 nr, theta(psi) the
 * ring tilt at psi (rigid-ring small displacement: du_z = rho theta, du_rho = -z theta).  The
 * generalized-force directions: b (the slice-independent part) and dvec (per unit s). */
static void roller_kinematics(const sl_roller_model_t *m, int r, int j, const sl_raceway_displacement_t *d, double *a,
                              double *theta, double b[NDOF], double dvec[NDOF])
{
    const sl_roller_row_model_t *w = &m->row[r];
    double nr, nz, c = w->cos_psi[j], s = w->sin_psi[j];
    normal(w, j, &nr, &nz);
    double lever = w->radius * nz - m->g.row[r].height * nr;
    *theta = d->tilt * c + d->tilt_t * s;
    *a = nz * d->axial + nr * (d->radial * c + d->radial_t * s) + *theta * lever - w->gap;
    b[0] = nz;
    b[1] = nr * c;
    b[2] = c * lever;
    b[3] = nr * s;
    b[4] = s * lever;
    dvec[0] = 0.0;
    dvec[1] = 0.0;
    dvec[2] = -c;
    dvec[3] = 0.0;
    dvec[4] = -s;
}

typedef struct {
    double energy;
    double grad[NDOF];           /* dU/dq, physical q */
    double hess[NDOF][NDOF];
    double total;                /* sum of the slice loads, N */
    sl_roller_row_result_t row[SL_ROLLER_MAX_ROWS]; /* each row's q_max and its roller, line_max and its
                                                       slice, fa, fr, m: fill_result's figures at this point */
    int max_slice[SL_ROLLER_MAX_ROWS];              /* the slice of the row's largest slice load */
    double max_q[SL_ROLLER_MAX_ROWS];               /* that load, N */
    double roller_q[SL_ROLLER_MAX_ROWS][SL_ROLLER_MAX_ROLLERS]; /* each roller's load, N (written for every
                                                       roller, so not cleared) */
} eval_t;

/* The sums over one normal's rollers (three-row: a row; crossed: the even or the odd rollers) that
 * the forces and the stiffness need: with b = (nz, nr c, L c, nr s, L s), dvec = (0, 0, -c, 0, -s)
 * (roller_kinematics) the generalized force of a roller is q0 b + q1 dvec and its stiffness
 * k0 b b' + k1 (b dvec' + dvec b') + k2 dvec dvec', so per row it takes the roller sums of q0, q1,
 * k0, k1, k2 times 1, c, s, c^2, c s, s^2 (c, s = cos, sin psi), nr, nz and L shared. */
typedef struct {
    double q0, q0c, q0s, q1c, q1s;
    double k0, k0c, k0s, k0cc, k0cs, k0ss;
    double k1c, k1s, k1cc, k1cs, k1ss;
    double k2cc, k2cs, k2ss;
} normal_sums_t;

static void sums_add_roller(normal_sums_t *t, double c, double s, double q0, double q1, double k0, double k1,
                            double k2)
{
    double cc = c * c, cs = c * s, ss = s * s;
    t->q0 += q0;
    t->q0c += q0 * c;
    t->q0s += q0 * s;
    t->q1c += q1 * c;
    t->q1s += q1 * s;
    t->k0 += k0;
    t->k0c += k0 * c;
    t->k0s += k0 * s;
    t->k0cc += k0 * cc;
    t->k0cs += k0 * cs;
    t->k0ss += k0 * ss;
    t->k1c += k1 * c;
    t->k1s += k1 * s;
    t->k1cc += k1 * cc;
    t->k1cs += k1 * cs;
    t->k1ss += k1 * ss;
    t->k2cc += k2 * cc;
    t->k2cs += k2 * cs;
    t->k2ss += k2 * ss;
}

/* the gradient and the stiffness (upper triangle) of one normal's rollers: the sums over the
 * rollers of q0 b + q1 dvec and of k0 b b' + k1 (b dvec' + dvec b') + k2 dvec dvec', multiplied out */
static void sums_add_to(const normal_sums_t *t, double nr, double nz, double lever, eval_t *ev)
{
    double l = lever;
    ev->grad[0] += nz * t->q0;
    ev->grad[1] += nr * t->q0c;
    ev->grad[2] += l * t->q0c - t->q1c;
    ev->grad[3] += nr * t->q0s;
    ev->grad[4] += l * t->q0s - t->q1s;
    ev->hess[0][0] += nz * nz * t->k0;
    ev->hess[0][1] += nz * nr * t->k0c;
    ev->hess[0][2] += nz * (l * t->k0c - t->k1c);
    ev->hess[0][3] += nz * nr * t->k0s;
    ev->hess[0][4] += nz * (l * t->k0s - t->k1s);
    ev->hess[1][1] += nr * nr * t->k0cc;
    ev->hess[1][2] += nr * (l * t->k0cc - t->k1cc);
    ev->hess[1][3] += nr * nr * t->k0cs;
    ev->hess[1][4] += nr * (l * t->k0cs - t->k1cs);
    ev->hess[2][2] += l * l * t->k0cc - 2.0 * l * t->k1cc + t->k2cc;
    ev->hess[2][3] += nr * (l * t->k0cs - t->k1cs);
    ev->hess[2][4] += l * l * t->k0cs - 2.0 * l * t->k1cs + t->k2cs;
    ev->hess[3][3] += nr * nr * t->k0ss;
    ev->hess[3][4] += nr * (l * t->k0ss - t->k1ss);
    ev->hess[4][4] += l * l * t->k0ss - 2.0 * l * t->k1ss + t->k2ss;
}

/* Rollers are taken ROLLER_CHUNK at a time: first the compressions of their slices in compression,
 * packed one roller after the other, then the roots of them all in one batch (sl_roller_ninth_roots:
 * full vectors), then each roller's sums in the rollers' order: the arithmetic, in the same order,
 * of one roller after the other. */
#define ROLLER_CHUNK 16

/* The compressions delta_k = a - s_k theta - profile_k of a roller's slices lo..hi into x, the
 * slices in compression lying between them (a convex profile: delta is concave along the roller):
 * their count, 0 when none is. */
static int roller_compressions(const sl_roller_row_model_t *w, int ns, double a, double th, double *x, int *lo_out)
{
    *lo_out = 0;
    if (!(a + fabs(th) * w->s_max > 0.0)) /* no slice in compression (the profile only widens the gap) */
        return 0;
    double delta[SL_ROLLER_MAX_SLICES];
    int lo = 0, hi = ns - 1;
    for (int k = 0; k < ns; k++)
        delta[k] = a - w->s[k] * th - w->profile[k];
    while (lo <= hi && !(delta[lo] > 0.0))
        lo++;
    while (hi > lo && !(delta[hi] > 0.0))
        hi--;
    for (int k = lo; k <= hi; k++)
        x[k - lo] = delta[k];
    *lo_out = lo;
    return hi - lo + 1;
}

/* one roller's slice sums: q0 = sum q, q1 = sum q s, k0, k1, k2 of dq/d delta times 1, s, s^2, and
 * u = sum q delta */
typedef struct {
    double q0, q1, k0, k1, k2, u;
} roller_sums_t;

/* the sums of roller j of row r over its count slices from lo (compressions x, roots of them root),
 * and the row's largest slice load so far */
static roller_sums_t roller_slices(const sl_roller_row_model_t *w, const double *x, const double *root, int lo,
                                   int count, int r, int j, eval_t *ev)
{
    roller_sums_t t = {0, 0, 0, 0, 0, 0};
    for (int i = 0; i < count; i++) {
        int k = lo + i;
        if (!(x[i] > 0.0))
            continue;
        double rk = w->c_slice * root[i];                                 /* c w delta^(1/9) */
        double q = rk * x[i];                                             /* q = c w delta^(10/9), ISO/TS 16281 */
        double kk = 10.0 / 9.0 * rk;                                      /* dq / d delta */
        t.u += q * x[i];                                                  /* x 9/19: the integral of q d delta */
        t.q0 += q;
        t.q1 += q * w->s[k];
        t.k0 += kk;
        t.k1 += kk * w->s[k];
        t.k2 += kk * w->s[k] * w->s[k];
        if (q > ev->max_q[r]) {
            ev->max_q[r] = q;
            ev->row[r].p_max_roller = j;
            ev->max_slice[r] = k;
        }
    }
    return t;
}

static void evaluate(const sl_roller_model_t *m, const sl_raceway_displacement_t *d, eval_t *ev)
{
    memset(ev, 0, offsetof(eval_t, roller_q));
    int ns = m->slices;
    for (int r = 0; r < m->rows; r++) {
        const sl_roller_row_model_t *w = &m->row[r];
        int normals = w->kind == SL_ROLLER_ROW_CROSSED ? 2 : 1;          /* crossed: the even and the odd rollers */
        normal_sums_t sums[2];
        double nr[2], nz[2], lever[2];
        memset(sums, 0, sizeof sums);
        for (int g = 0; g < normals; g++) {
            normal(w, g, &nr[g], &nz[g]);
            lever[g] = w->radius * nz[g] - m->g.row[r].height * nr[g];  /* as roller_kinematics */
        }
        sl_roller_row_result_t *o = &ev->row[r];
        for (int j0 = 0; j0 < w->z; j0 += ROLLER_CHUNK) {
            int nj = w->z - j0 < ROLLER_CHUNK ? w->z - j0 : ROLLER_CHUNK, n = 0;
            int lo[ROLLER_CHUNK], count[ROLLER_CHUNK];
            double x[ROLLER_CHUNK * SL_ROLLER_MAX_SLICES], root[ROLLER_CHUNK * SL_ROLLER_MAX_SLICES];
            for (int i = 0; i < nj; i++) {
                int j = j0 + i, g = normals == 2 ? (j & 1) : 0;
                double c = w->cos_psi[j], s = w->sin_psi[j];
                double th = d->tilt * c + d->tilt_t * s;                  /* roller_kinematics' a and theta */
                double a = nz[g] * d->axial + nr[g] * (d->radial * c + d->radial_t * s) + th * lever[g] - w->gap;
                count[i] = roller_compressions(w, ns, a, th, x + n, &lo[i]);
                n += count[i];
            }
            sl_roller_ninth_roots(x, root, n);                           /* delta^(1/9), the chunk's in one batch */
            n = 0;
            for (int i = 0; i < nj; i++) {
                int j = j0 + i, g = normals == 2 ? (j & 1) : 0;
                roller_sums_t t = roller_slices(w, x + n, root + n, lo[i], count[i], r, j, ev);
                n += count[i];
                ev->roller_q[r][j] = t.q0;
                if (t.q0 == 0.0)
                    continue;
                ev->energy += 9.0 / 19.0 * t.u;
                ev->total += t.q0;
                if (t.q0 > o->q_max) {
                    o->q_max = t.q0;
                    o->q_max_roller = j;
                }
                sums_add_roller(&sums[g], w->cos_psi[j], w->sin_psi[j], t.q0, t.q1, t.k0, t.k1, t.k2);
            }
        }
        for (int g = 0; g < normals; g++) {
            sums_add_to(&sums[g], nr[g], nz[g], lever[g], ev);
            o->fa += nz[g] * sums[g].q0;                                  /* the row's share: the slices' q b */
            o->fr += nr[g] * sums[g].q0c;
            o->m += lever[g] * sums[g].q0c - sums[g].q1c;
        }
        o->p_max_slice = ev->max_slice[r];
        o->line_max = ev->max_q[r] / w->width;
    }
    for (int p = 0; p < NDOF; p++)
        for (int t = 0; t < p; t++)
            ev->hess[p][t] = ev->hess[t][p];
}

static void to_vec(const sl_raceway_displacement_t *d, double *x)
{
    x[0] = d->axial; x[1] = d->radial; x[2] = d->tilt; x[3] = d->radial_t; x[4] = d->tilt_t;
}

static void from_vec(const double *x, sl_raceway_displacement_t *d)
{
    d->axial = x[0]; d->radial = x[1]; d->tilt = x[2]; d->radial_t = x[3]; d->tilt_t = x[4];
}

/* solve (H + mu D) y = rhs by Cholesky in the scaled variables (tilts times r_ref); 0 on failure */
static int newton_step(const double h[NDOF][NDOF], const double *rhs, const double *scale, double *y)
{
    double a[NDOF][NDOF], l[NDOF][NDOF] = {{0}}, z[NDOF], hmax = 0.0;
    for (int i = 0; i < NDOF; i++)
        for (int j = 0; j < NDOF; j++) {
            a[i][j] = h[i][j] / (scale[i] * scale[j]);
            if (i == j && a[i][j] > hmax)
                hmax = a[i][j];
        }
    if (!(hmax > 0.0))
        return 0;
    for (int i = 0; i < NDOF; i++)
        a[i][i] += 1e-10 * hmax;                                          /* a free direction gets a long, capped step */
    for (int i = 0; i < NDOF; i++)
        for (int j = 0; j <= i; j++) {
            double s = a[i][j];
            for (int k = 0; k < j; k++)
                s -= l[i][k] * l[j][k];
            if (i == j) {
                if (!(s > 0.0))
                    return 0;
                l[i][i] = sqrt(s);
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    for (int i = 0; i < NDOF; i++) {
        double s = rhs[i] / scale[i];
        for (int k = 0; k < i; k++)
            s -= l[i][k] * z[k];
        z[i] = s / l[i][i];
    }
    for (int i = NDOF - 1; i >= 0; i--) {
        double s = z[i];
        for (int k = i + 1; k < NDOF; k++)
            s -= l[k][i] * y[k];
        y[i] = s / l[i][i];
    }
    for (int i = 0; i < NDOF; i++)
        y[i] /= scale[i];
    return 1;
}

/* the largest scaled force residual at an evaluation, over the load scale ls */
static double residual_of(const double *f, const eval_t *ev, const double *scale, double ls)
{
    double e = 0.0;
    for (int i = 0; i < NDOF; i++)
        e = fmax(e, fabs(f[i] - ev->grad[i]) / scale[i] / fmax(ls, ev->total));
    return e;
}

static double potential(const sl_roller_model_t *m, const double *x, const double *f, eval_t *ev)
{
    sl_raceway_displacement_t d;
    from_vec(x, &d);
    evaluate(m, &d, ev);
    double phi = ev->energy;
    for (int i = 0; i < NDOF; i++)
        phi -= f[i] * x[i];
    return phi;
}

/* the figures of the rows at a solved displacement, from its evaluation */
static void fill_result(const sl_roller_model_t *m, const eval_t *ev, sl_roller_result_t *res)
{
    res->p_max = 0.0;
    res->q_max = 0.0;
    for (int r = 0; r < m->rows; r++) {
        const sl_roller_row_model_t *w = &m->row[r];
        sl_roller_row_result_t *o = &res->row[r];
        *o = ev->row[r];
        o->loaded = 0;
        double best_psi = 0.0; /* which of equal loads is named (raceway.h's tie), the load the largest */
        for (int j = 0, first = 1; j < w->z && o->q_max > 0.0; j++) {
            double psi = m->g.first_roller_angle + 2.0 * SL_PI * j / w->z;
            if (!(ev->roller_q[r][j] >= o->q_max * (1.0 - SL_RACEWAY_TIE))) continue;
            if (!first && !sl_raceway_tie_before(psi, best_psi)) continue;
            o->q_max_roller = j, best_psi = psi, first = 0;
        }
        o->q_max_psi = o->q_max > 0.0 ? m->g.first_roller_angle + 2.0 * SL_PI * o->q_max_roller / w->z : 0.0;
        o->p_max = sl_roller_pressure(m, r, o->line_max * w->width);
        if (o->p_max > res->p_max) {
            res->p_max = o->p_max;
            res->p_max_row = r;
        }
        if (o->q_max > res->q_max) {
            res->q_max = o->q_max;
            res->q_max_row = r;
        }
    }
    for (int r = 0, best = -1; r < m->rows && res->q_max > 0.0; r++) /* rows of equal loads: the tie's rule */
        if (res->row[r].q_max >= res->q_max * (1.0 - SL_RACEWAY_TIE) &&
            (best < 0 || sl_raceway_tie_before(res->row[r].q_max_psi, res->row[best].q_max_psi)))
            res->q_max_row = best = r;
    /* a loaded roller: above 1e-9 of the largest (zero play leaves round-off loads on an idle row) */
    for (int r = 0; r < m->rows; r++)
        for (int j = 0; j < m->row[r].z; j++)
            res->row[r].loaded += ev->roller_q[r][j] > 1e-9 * res->q_max;
    res->safety_pressure = res->p_max > 0.0 ? m->p_limit / res->p_max : HUGE_VAL;
    res->safety_load = res->p_max > 0.0 ? res->safety_pressure * res->safety_pressure : HUGE_VAL; /* q' ~ p^2 */
}

int sl_roller_solve(const sl_roller_model_t *m, const sl_raceway_load_t *load, const sl_raceway_displacement_t *start,
                    sl_roller_result_t *res, sl_diag_t *diag)
{
    double f[NDOF] = {load->fa, load->fr, load->m, load->fr_t, load->m_t};
    for (int i = 0; i < NDOF; i++)
        if (!isfinite(f[i]))
            return sl_diag_set(diag, SL_EINVAL, NULL, 0, "roller: the load must be finite");
    memset(res, 0, sizeof *res);
    double x[NDOF] = {0}, scale[NDOF] = {1, 1, m->r_ref, 1, m->r_ref};
    if (start)
        to_vec(start, x);
    double fscale = 0.0, cap = 0.0;
    for (int i = 0; i < NDOF; i++)
        fscale = fmax(fscale, fabs(f[i]) / scale[i]);
    for (int r = 0; r < m->rows; r++)
        cap = fmax(cap, 0.05 * m->g.row[r].roller_diameter);               /* the longest step: a twentieth of Dwe */
    eval_t buffers[2];                                                 /* the point's and a trial's evaluation */
    eval_t *ev = &buffers[0], *et = &buffers[1];
    double phi = potential(m, x, f, ev);
    if (fscale == 0.0 && ev->total == 0.0) {
        from_vec(x, &res->disp);
        res->floating = 1;
        fill_result(m, ev, res);
        return SL_OK;
    }
    double err_before = HUGE_VAL;
    for (int it = 0; it < MAX_ITER; it++) {
        double rhs[NDOF], y[NDOF], err = 0.0;
        double ls = fmax(fscale, ev->total);
        for (int i = 0; i < NDOF; i++) {
            rhs[i] = f[i] - ev->grad[i];
            err = fmax(err, fabs(rhs[i]) / scale[i] / ls);
        }
        res->iterations = it + 1;
        res->residual = err;
        if (err < SOLVE_TOL)
            break;
        if (err < STALL_TOL && err > 0.5 * err_before) /* the round-off floor of the slices' sum: Newton stalls */
            break;
        err_before = err;
        if (!newton_step(ev->hess, rhs, scale, y))
            for (int i = 0; i < NDOF; i++)  /* no contact yet: along the load */
                y[i] = rhs[i] / (scale[i] * scale[i]) / ls * cap;
        double ymax = 0.0;
        for (int i = 0; i < NDOF; i++)
            ymax = fmax(ymax, fabs(y[i]) * scale[i]);
        double t = ymax > cap ? cap / ymax : 1.0, slope = 0.0;
        for (int i = 0; i < NDOF; i++)
            slope -= rhs[i] * y[i];
        int accepted = 0;
        int ls_max = err < STALL_TOL ? 2 : 60; /* near the round-off floor the energy no longer tells descent */
        for (int ls_it = 0; ls_it < ls_max; ls_it++, t *= 0.5) {
            double xt[NDOF];
            for (int i = 0; i < NDOF; i++)
                xt[i] = x[i] + t * y[i];
            double pt = potential(m, xt, f, et);
            /* Armijo on the energy; near the solution, where the energy's round-off hides the descent, a
             * step that halves the force residual (Newton's own convergence) */
            if (pt <= phi + 1e-4 * t * slope || (err < NEAR_TOL && residual_of(f, et, scale, ls) < 0.5 * err)) {
                eval_t *swap = ev;
                memcpy(x, xt, sizeof x);
                phi = pt;
                ev = et;                                               /* the trial's evaluation is the point's */
                et = swap;
                accepted = 1;
                break;
            }
        }
        if (!accepted) /* no descent left at the machine's precision */
            break;
    }
    from_vec(x, &res->disp);
    if (!(res->residual < 1e-7))
        return sl_diag_set(diag, SL_ECHECK, NULL, 0, "roller: the equilibrium did not converge (residual %.3g after %d "
                           "iterations)", res->residual, res->iterations);
    fill_result(m, ev, res);
    return SL_OK;
}

void sl_roller_slices(const sl_roller_model_t *m, int r, const sl_raceway_displacement_t *d, double *q)
{
    const sl_roller_row_model_t *w = &m->row[r];
    for (int j = 0; j < w->z; j++) {
        double a, th, b[NDOF], dv[NDOF];
        roller_kinematics(m, r, j, d, &a, &th, b, dv);
        for (int k = 0; k < m->slices; k++)
            q[j * m->slices + k] = sl_roller_slice_load(w, a - w->s[k] * th - w->profile[k]);
    }
}

void sl_roller_reach(const sl_roller_model_t *m, int r, const sl_raceway_displacement_t *d, sl_roller_reach_t *out)
{
    const sl_roller_row_model_t *w = &m->row[r];
    *out = (sl_roller_reach_t){0.0, -1, -1, 0.0, 0.0};
    for (int j = 0; j < w->z; j++) {
        double a, th, b[NDOF], dv[NDOF];
        roller_kinematics(m, r, j, d, &a, &th, b, dv);
        for (int k = 0; k < m->slices; k++) {
            double q = sl_roller_slice_load(w, a - w->s[k] * th - w->profile[k]);
            double reach = fabs(w->s[k]) + 0.5 * w->width; /* the loaded slice's outer end from the roller's centre */
            if (q <= 0.0 || reach < out->reach || (reach == out->reach && q / w->width <= out->line_load))
                continue;
            *out = (sl_roller_reach_t){reach, j, k, q / w->width, sl_roller_pressure(m, r, q)};
        }
    }
}

void sl_roller_elements(const sl_roller_model_t *m, int r, const sl_raceway_displacement_t *d, double *q)
{
    const sl_roller_row_model_t *w = &m->row[r];
    for (int j = 0; j < w->z; j++) {
        double a, th, b[NDOF], dv[NDOF], sum = 0.0;
        roller_kinematics(m, r, j, d, &a, &th, b, dv);
        for (int k = 0; a + fabs(th) * w->s_max > 0.0 && k < m->slices; k++)
            sum += sl_roller_slice_load(w, a - w->s[k] * th - w->profile[k]);
        q[j] = sum;
    }
}

void sl_roller_forces(const sl_roller_model_t *m, const sl_raceway_displacement_t *d, sl_raceway_load_t *f)
{
    eval_t ev;
    evaluate(m, d, &ev);
    *f = (sl_raceway_load_t){ev.grad[0], ev.grad[1], ev.grad[2], ev.grad[3], ev.grad[4]};
}

void sl_roller_stiffness(const sl_roller_model_t *m, const sl_raceway_displacement_t *d, double k[5][5])
{
    eval_t ev;
    evaluate(m, d, &ev);
    memcpy(k, ev.hess, sizeof ev.hess);
}

/* ---------------------------------------------------------------- life */

/* one raceway: rollers j0, j0 + step, ... of row r; rotating: the ring turns against the load */
static double raceway_life(const sl_roller_model_t *m, int r, int j0, int step, int outer, int rotating,
                           const sl_raceway_displacement_t *d)
{
    const sl_roller_row_model_t *w = &m->row[r];
    int ns = m->slices, z = 0;
    double sum[SL_ROLLER_MAX_SLICES] = {0};
    double ex = rotating ? 4.0 : 4.5;     /* ISO/TS 16281 [U]: rotating (1/Z sum q^4)^(1/4), stationary ^4.5 */
    for (int j = j0; j < w->z; j += step, z++) {
        double a, th, b[NDOF], dv[NDOF];
        roller_kinematics(m, r, j, d, &a, &th, b, dv);
        for (int k = 0; k < ns; k++) {
            double q = sl_roller_slice_load(w, a - w->s[k] * th - w->profile[k]);
            if (q > 0.0)
                sum[k] += pow(q, ex);
        }
    }
    double inv = 0.0;
    for (int k = 0; k < ns; k++) {
        if (sum[k] <= 0.0)
            continue;
        double qe = pow(sum[k] / z, 1.0 / ex);
        inv += pow(w->qc[outer] / qe, -4.5);                            /* (q_c / q_e)^(-9/2), ISO/TS 16281 [U] */
    }
    return inv > 0.0 ? pow(inv, -8.0 / 9.0) : HUGE_VAL;
}

int sl_roller_life(const sl_roller_model_t *m, const sl_raceway_displacement_t *d, sl_roller_life_t *life,
                   sl_diag_t *diag)
{
    (void)diag;
    for (int k = 0; k < SL_ROLLER_RACEWAYS; k++) {
        life->life[k] = HUGE_VAL;
        life->qc[k] = 0.0;
    }
    int inner_rotates = m->g.rotating_ring == SL_RACEWAY_INNER_ROTATES;
    double inv = 0.0;
    int sets = m->g.arrangement == SL_ROLLER_CROSSED ? 2 : 3;
    for (int s = 0; s < sets; s++) {
        int r = m->g.arrangement == SL_ROLLER_CROSSED ? 0 : s;
        int j0 = m->g.arrangement == SL_ROLLER_CROSSED ? s : 0, step = m->g.arrangement == SL_ROLLER_CROSSED ? 2 : 1;
        for (int o = 0; o < 2; o++) {
            int rotating = o == 0 ? inner_rotates : !inner_rotates;
            double l = raceway_life(m, r, j0, step, o, rotating, d);
            life->life[2 * s + o] = l;
            life->qc[2 * s + o] = m->row[r].qc[o] * pow((double)m->slices, 7.0 / 9.0);
            if (isfinite(l))
                inv += pow(l, -9.0 / 8.0);                               /* raceways in series, exponent e = 9/8 */
        }
    }
    life->l10r = inv > 0.0 ? pow(inv, -8.0 / 9.0) : HUGE_VAL;
    return SL_OK;
}

double sl_roller_pea_closed(const sl_roller_model_t *m, const sl_raceway_load_t *load)
{
    double fr = hypot(load->fr, load->fr_t), mm = hypot(load->m, load->m_t);
    return 0.75 * fr + fabs(load->fa) + 2.0 * mm / m->g.row[0].pitch_diameter; /* the closed form of today's life */
}
