/* SPDX-License-Identifier: Apache-2.0 */
/* raceway.h — the raceway load distribution of a four-point contact ball slewing bearing
 * (rigid rings), single row or two identical rows (eight-point): the rings' relative displacement from the equilibrium of Fa, Fr, M, each
 * ball's load and contact angle in both diagonal contact pairs, Hertz contact pressure and
 * ellipse, truncation at the raceway edge, subsurface shear, the case-core check, the static
 * limiting load diagram and the ISO/TS 16281-style rating life from the element loads.
 *
 * Model and sources:
 *   Geometry: gothic arch of two arcs per ring; pair 1 = inner arc below / outer arc above the
 *   ball centre (carries Fa > 0 and the tilt at psi = 0), pair 2 its mirror image.  The
 *   approach of a pair is the change of the distance of its two groove curvature centres,
 *   delta = |d| - (r_i + r_o - Dw) (Harris & Kotzalas, Essential Concepts, ch. 1-3 [S];
 *   Amasorrain et al. 2003 for the four-point form [S]).  Rigid-ring small displacements
 *   (axial, two radial, two tilts); the element load follows from the total elastic energy
 *   U = sum 2/5 K delta^(5/2), which is convex in the displacement, so the equilibrium is
 *   its unique minimum, found by Newton with a line search on U - F.q.
 *   Hertz: exact, from the complete elliptic integrals (AGM) with parameter m = 1 - 1/kappa^2;
 *   curvatures at the nominal contact angle (Harris & Kotzalas eq. for sum rho and F(rho)).
 *   Q = K delta^1.5 with K from a*, b*, delta* (Harris); ISO/TS 16281's c_p is the check.
 *   Steel by default: E = 207 GPa, nu = 0.3 (the values of ISO 76's 4200 MPa basis).
 *   Subsurface shear: the orthogonal shear stress tau0 and its depth z0 of Lundberg and
 *   Palmgren (Harris & Kotzalas [S]); the case-core check uses the Tresca (maximum) shear on
 *   the contact axis, integrated from Boussinesq's point-load solution over the Hertz
 *   pressure (Johnson, Contact Mechanics, eq. 3.21 [S]).
 *   Life: Lundberg-Palmgren raceway contact ratings Qc (ISO/TR 1281-1 form, [S]), equivalent
 *   element loads of each raceway (cube mean on the rotating ring, 10/3 power mean on the
 *   stationary one, ISO/TS 16281 [S]), raceway lives combined with the exponent 10/9.
 * Units: N, N m, m, rad, Pa.  Library code: never prints, never allocates.
 */
#ifndef SL_RACEWAY_H
#define SL_RACEWAY_H

#include <stddef.h>

#include "status.h"

#define SL_RACEWAY_MAX_BALLS 1024

#define SL_RACEWAY_BALL_LIMIT 4200e6   /* Pa, ISO 76:2006 basis for ball bearings */

typedef enum {
    SL_RACEWAY_PLAY_DIAMETRAL = 0, /* clearance = total radial play Pd (m) */
    SL_RACEWAY_PLAY_AXIAL = 1      /* clearance = total axial play Pa (m) */
} sl_raceway_play_t;

typedef enum { SL_RACEWAY_HV = 0, SL_RACEWAY_HRC = 1 } sl_raceway_hardness_scale_t;

/* The hardness of the raceway (NREL DG03, Harris, Rumbarger, Butterfield 2009, NREL/TP-500-42362:
 * through-hardened 58 HRC is the basis of the capacities; below it both are reduced [U: DG03's
 * own text was not readable here; MESYS's manual, surface_hardness, confirms the reduction of
 * the dynamic and the static capacity below 58 HRC "according to Harris et al. 2009", its
 * formulas images, not in the stored copy; its static f_s is a function of HV, one form for ball
 * and one for roller bearings, so not the HRC form below]):
 *   dynamic capacity (Ca, the contact ratings Qc) x f_H = (HRC/58)^3.6 (the form public design
 *   notes quote; PBC Linear's fH chart 0.27 at Rc 40 against 0.262),
 *   static capacity x f_s = (HRC/58)^2 [U, no source found], so the permissible pressure of the
 *   point contact (Q ~ p^3) x f_s^(1/3) = (HRC/58)^(2/3); 1 at and above 58 HRC.  The sizing
 *   takes no static pass from f_s: a static check resting on it is "not verified", or a fail
 *   where it fails already at the 58 HRC basis (sizing.c hardness_static).
 * HV is taken to HRC by the inverse of HV = (223 HRC + 14500) / (100 - HRC) (Schlecht 2010,
 * as MESYS gives it [V]).  The rule is refused below SL_RACEWAY_MIN_HRC. */
#define SL_RACEWAY_BASIS_HRC 58.0
#define SL_RACEWAY_MIN_HRC 40.0 /* the lowest hardness of the stored hardness-factor charts (PBC Linear's
                                   fH chart: Rc 40 gives 0.27, (40/58)^3.6 = 0.262) [U] */
typedef struct {
    double hrc;                    /* the surface hardness in HRC (58 when not given) */
    double dynamic;                /* f_H on the dynamic capacity */
    double static_capacity;        /* f_s on the static capacity */
    double pressure;               /* f_s^(1/3) on the permissible contact pressure (point contact, Q ~ p^3) */
    double pressure_line;          /* f_s^(1/2) on it for line contact (rollers, q' ~ p^2) */
} sl_raceway_hardness_t;

typedef enum { SL_RACEWAY_INNER_ROTATES = 0, SL_RACEWAY_OUTER_ROTATES = 1 } sl_raceway_rotating_t;

/* The raceway's geometry and material.  A zero means "not given" where so marked. */
typedef struct {
    double ball_diameter;          /* Dw, m */
    int balls;                     /* Z, 3 .. SL_RACEWAY_MAX_BALLS */
    double pitch_diameter;         /* Dpw, m */
    double contact_angle;          /* alpha0, rad, (0, pi/2) */
    double conformity_inner;       /* f_i = groove radius / Dw, > 0.5 */
    double conformity_outer;       /* f_o */
    double clearance;              /* play, m; negative = preload; see clearance_kind */
    sl_raceway_play_t clearance_kind;
    double edge_angle_inner;       /* rad: angle from the radial plane, at the ball centre, at
                                      which the inner arc ends (shoulder edge); 0 = not given */
    double edge_angle_outer;       /* the same of the outer arcs */
    double hardness;               /* surface hardness, 0 = not given */
    sl_raceway_hardness_scale_t hardness_scale;
    double case_depth;             /* hardened depth, m, 0 = not given */
    double core_yield;             /* core yield strength Rp0.2, Pa, 0 = not given */
    double youngs_modulus;         /* Pa, 0 = steel 207 GPa */
    double poisson_ratio;          /* 0 = steel 0.3 */
    double pressure_limit;         /* Pa at the 58 HRC basis, 0 = 4200 MPa (ISO 76 balls); derated by the
                                      hardness (sl_raceway_hardness_factors) into the model's p_limit */
    double first_ball_angle;       /* psi of ball 0 from the load plane, rad (both rows) */
    int rows;                      /* 1 (four-point; 0 = 1) or 2 (eight-point: two identical
                                      four-point rows, row 0 above, Z balls each) */
    double row_distance;           /* axial distance of the two rows' ball-centre planes, m */
    sl_raceway_rotating_t rotating_ring;
} sl_raceway_geometry_t;

/* The factors of geometry g's hardness (all 1 when none is given or it is >= 58 HRC);
 * SL_EINVAL below SL_RACEWAY_MIN_HRC, saying the limit and its source. */
int sl_raceway_hardness_factors(const sl_raceway_geometry_t *g, sl_raceway_hardness_t *out, sl_diag_t *diag);

/* The same rule for a hardness given alone (0 = not given), the one home of the factors for ball
 * and roller raceways (roller.h takes pressure_line and dynamic). */
int sl_raceway_hardness_of(double hardness, sl_raceway_hardness_scale_t scale, sl_raceway_hardness_t *out,
                           sl_diag_t *diag);

/* One ball-raceway contact (Hertz point contact). */
typedef struct {
    double sum_rho, f_rho;         /* curvature sum 1/m, curvature difference F(rho) */
    double kappa;                  /* a / b */
    double a_star, b_star, delta_star;
    double k;                      /* Q = k delta^1.5 of this contact alone, N/m^1.5 */
    double a_coef, b_coef, p_coef; /* a = a_coef Q^(1/3), b = b_coef Q^(1/3), p0 = p_coef Q^(1/3) */
    double tau0_ratio, z0_ratio;   /* Lundberg-Palmgren tau0 / p0 and z0 / b */
} sl_raceway_contact_t;

/* The model, computed once from the geometry (plain data, copyable). */
typedef struct {
    sl_raceway_geometry_t g;
    double e_factor;               /* (1 - nu^2)/E of both bodies summed, 1/Pa */
    double a_contact;              /* A = (f_i + f_o - 1) Dw: centre distance at first contact */
    double a_initial;              /* centre distance unloaded, A - s */
    double play;                   /* s: free travel along the contact line, m (< 0 preload) */
    double axial_play, radial_play;/* total Pa, Pd, m */
    double r_inner_centre;         /* radius of the inner arcs' centres */
    double z_inner_centre;         /* their distance from the ball-centre plane */
    double k_pair;                 /* Q = k_pair delta^1.5 of a ball between both rings */
    double k_pair_23;              /* k_pair^(2/3), once (every solve's Newton shift scale takes it) */
    double unresolved;             /* the load no contact resolves (raceway.c unresolved_load), once */
    double line_r0, line_z0;       /* the unloaded centre line: A0 cos(alpha0), A0 sin(alpha0) */
    double eta, zeta;              /* r_inner_centre and z_inner_centre over Dpw/2 */
    int rows;
    double row_zeta[2];            /* the rows' ball-centre planes (+-row_distance/2) over Dpw/2 */
    double p_limit;                /* Pa: the pressure limit derated by the hardness */
    sl_raceway_hardness_t hardness;/* the hardness factors applied to p_limit and rating[] */
    sl_raceway_contact_t inner, outer;
    double cos_psi[SL_RACEWAY_MAX_BALLS], sin_psi[SL_RACEWAY_MAX_BALLS];
    double rating[2];              /* contact rating Qc of the inner and the outer raceway, N (sl_raceway_life) */
    int rating_from_ca;            /* 1: rating[] from the bearing's Ca (sl_raceway_model_rate), else Lundberg-
                                      Palmgren's from the geometry alone (no b_m, no reduction, Dw^1.8) */
} sl_raceway_model_t;

/* Ring loads on the bearing (inner ring against the outer).  fa > 0 presses pair 1 (the
 * nominal direction), fa < 0 lifts off to pair 2.  fr acts along psi = 0; m tilts so that
 * pair 1 is pressed at psi = 0.  fr_t, m_t: the same at psi = 90 deg (0 for the usual case). */
typedef struct {
    double fa, fr, m;
    double fr_t, m_t;
} sl_raceway_load_t;

/* The rings' relative displacement: axial and radial m, tilt rad (in the load plane), and
 * the out-of-plane radial and tilt (psi = 90 deg). */
typedef struct {
    double axial, radial, tilt, radial_t, tilt_t;
} sl_raceway_displacement_t;

typedef struct {
    sl_raceway_displacement_t disp;
    int iterations;                /* energy evaluations */
    int floating;                  /* 1: no load and play: the ring floats (not unique) */
    double residual;               /* largest equilibrium residual / load scale */
    int loaded_contacts;
    double q_max;                  /* N */
    int q_max_ball;                /* 0-based over all rows: row = ball / Z, index in row = ball % Z */
    int q_max_pair;                /* 1 or 2 (0 when nothing is loaded) */
    double q_max_psi;              /* rad */
    double contact_angle;          /* of that ball and pair under load, rad */
    double p_max;                  /* Pa, the larger of its inner and outer contact */
    int p_max_outer;               /* 1: at the outer ring */
    double a, b;                   /* semi-axes of that contact, m */
    double tau0, z0;               /* Lundberg-Palmgren orthogonal shear (Pa) and depth (m) */
    double safety_pressure;        /* p_limit / p_max (HUGE_VAL with no load) */
    double safety_load;            /* (p_limit / p_max)^3: the static load safety */
    int truncated;                 /* some ellipse runs over a given raceway edge */
    double truncation;             /* largest excess of the ellipse over the edge, m (arc on the ball) */
    int truncation_ball, truncation_pair, truncation_outer; /* ball over all rows, as q_max_ball */
    double reach;                  /* the largest (alpha + asin(2a/Dw)) / edge angle over the loaded contacts
                                      at a ring with a given edge: 1 = an ellipse's end at the edge (0: no edge) */
    int reach_is_bound;            /* 1: sl_raceway_solve_screened left the edge scan out: reach is an upper
                                      bound below its floor, the truncation fields are 0 */
} sl_raceway_result_t;

/* Life from the element loads.  Raceways of row r at 4 r + k, k: 0 inner pair 1, 1 inner
 * pair 2, 2 outer pair 1, 3 outer pair 2. */
typedef struct {
    double qc[8];                  /* contact rating of the raceway, N */
    double qe[8];                  /* equivalent element load, N */
    double life[8];                /* 10^6 revolutions, HUGE_VAL when unloaded (or no such row) */
    double l10r;                   /* reference rating life, 10^6 revolutions */
} sl_raceway_life_t;

typedef enum { SL_RACEWAY_LIMIT_PRESSURE = 0, SL_RACEWAY_LIMIT_TRUNCATION = 1 } sl_raceway_limit_t;

typedef struct {
    double tau_max;                /* Tresca shear on the axis, its maximum, Pa */
    double z_tau_max;              /* its depth, m */
    double tau_core;               /* core shear yield Rp0.2/2 (Tresca), Pa */
    double required_depth;         /* deepest point where the shear reaches tau_core, m */
    double given_depth;            /* m */
    int ok;                        /* given >= required */
} sl_raceway_case_t;

/* Validate the geometry and compute the model.  SL_EINVAL with a diag naming the field. */
int sl_raceway_model_init(sl_raceway_model_t *m, const sl_raceway_geometry_t *g, sl_diag_t *diag);

/* Exact Hertz point contact from the curvature sum (1/m) and difference; e_factor is
 * (1-nu1^2)/E1 + (1-nu2^2)/E2.  SL_EINVAL for sum_rho <= 0 or F(rho) outside [0, 1). */
int sl_raceway_hertz(double sum_rho, double f_rho, double e_factor, sl_raceway_contact_t *c,
                     sl_diag_t *diag);

/* The most loaded contact (or bolt) a result names, chosen so that it does not hang on the
 * arithmetic's last bits: a load symmetric about the plane of its pressed side (psi = 0) loads a ball
 * and its mirror image alike, to rounding, and a change of 1e-14 in a solve's arithmetic would move the
 * element named from one to the other.  Of the contacts within SL_RACEWAY_TIE (relative) of the largest
 * load, the one nearest the pressed side is taken (the smallest |psi|, psi measured in (-pi, pi]: where
 * the moment presses, the symmetric load's own centre), then at an equal |psi| (within SL_RACEWAY_TIE
 * rad: mirror images) the one at positive psi (counter-clockwise seen from above, a fixed side), then
 * the first in the caller's order (row, then ball, then pair 1 before 2).  The load named stays the
 * largest (the checks' figure); the element, its psi and its contact angle are the rule's.
 * sl_raceway_tie_before: 1 when a candidate at psi is taken before the best so far at psi_best (both
 * within the tie; any psi in radians, taken modulo 2 pi). */
#define SL_RACEWAY_TIE 1e-9
int sl_raceway_tie_before(double psi, double psi_best);

/* Complete elliptic integrals K(m), E(m) of the parameter m = k^2 (AGM). */
void sl_raceway_elliptic(double m, double *k, double *e);

/* The contact figures of r from its q_max (set, with its ring displacement): the semi-axes, p_max
 * and the subsurface figures of the more conforming pair's worse ring, the safeties against the
 * pressure limit (p_lim / p_max and its cube: ISO 76's basis). */
void sl_raceway_result_contact(const sl_raceway_model_t *m, sl_raceway_result_t *r);

/* Solve the equilibrium.  start: the previous sample's displacement (warm start) or NULL
 * (closed-form estimate).  SL_EINVAL for a non-finite load, SL_ECHECK if Newton fails. */
int sl_raceway_solve(const sl_raceway_model_t *m, const sl_raceway_load_t *load,
                     const sl_raceway_displacement_t *start, sl_raceway_result_t *r, sl_diag_t *diag);

/* The same, for a caller that keeps the largest p_max and the largest reach (a cycle's governing
 * points): the scan of every contact against the edges is left out when p_max <= p_floor and the
 * reach of every loaded contact is provably below reach_floor (its bound from the largest loaded
 * contact angle and the largest element load): then reach_is_bound = 1, reach holds that bound
 * and the truncation fields are 0.  Every other figure, and every figure where the scan is made, is
 * sl_raceway_solve's, bit for bit. */
int sl_raceway_solve_screened(const sl_raceway_model_t *m, const sl_raceway_load_t *load,
                              const sl_raceway_displacement_t *start, double p_floor, double reach_floor,
                              sl_raceway_result_t *r, sl_diag_t *diag);

/* sl_raceway_solve_screened for a design study's screen (raceway_pass.h): the contacts' sums of the
 * energy, forces and stiffness taken in four interleaved partial sums (vectorised), so every figure is
 * sl_raceway_solve_screened's to the rounding of those sums and of the solve (~1e-13 relative, within
 * the study's SL_RACEWAY_PASS_SCREEN_BOUND), not bit for bit; `run` never calls it. */
int sl_raceway_solve_study(const sl_raceway_model_t *m, const sl_raceway_load_t *load,
                           const sl_raceway_displacement_t *start, double p_floor, double reach_floor,
                           sl_raceway_result_t *r, sl_diag_t *diag);

/* The same equilibrium, its displacement alone (the element loads follow from it,
 * sl_raceway_elements, sl_raceway_life): no contact scan, the same status. */
int sl_raceway_solve_displacement(const sl_raceway_model_t *m, const sl_raceway_load_t *load,
                                  const sl_raceway_displacement_t *start, sl_raceway_displacement_t *disp,
                                  sl_diag_t *diag);

/* Element loads (N) and contact angles (rad) of both pairs at a displacement; each array has
 * rows x Z entries (row r at r Z) or is NULL.  An unloaded contact has load 0 and the angle of its centre line. */
void sl_raceway_elements(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d, double *q1,
                         double *q2, double *alpha1, double *alpha2);

/* Generalized forces the contacts exert at a displacement (fa, fr, m, fr_t, m_t). */
void sl_raceway_forces(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d,
                       sl_raceway_load_t *f);

/* Tangent stiffness of the bearing (about the bearing centre: the mid-plane of the rows) at a displacement: k[i][j] = d f_i / d q_j with
 * f = (fa, fr, m, fr_t, m_t) and q = (axial, radial, tilt, radial_t, tilt_t) (N/m, N, N m/rad).
 * Symmetric positive semi-definite (the Hessian of the elastic energy). */
void sl_raceway_stiffness(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d, double k[5][5]);

/* The contact ratings from the bearing's basic dynamic axial load rating ca (N; ISO 281 with b_m,
 * fc and its reductions, Dw^1.4 above 25.4 mm, the hardness; or the maker's), as ISO/TS 16281
 * derives them (eqs. 19-24 [U: read through a public implementation]): per row Ca_row = Ca /
 * rows^0.7 (ISO 281 eq. 29), Qci = Ca_row / (Z sin a) [1 + (Qci/Qce)^(10/3)]^0.3 and Qce = Qci /
 * (Qci/Qce), the ratio Lundberg-Palmgren's of the geometry.  Then a pure axial load gives
 * L10r = (Ca sin a' / (Fa sin a))^3, the closed form but for the loaded contact angle a'.
 * SL_EINVAL for ca <= 0. */
int sl_raceway_model_rate(sl_raceway_model_t *m, double ca, sl_diag_t *diag);

/* Life from the element loads at a solved displacement. */
int sl_raceway_life(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d,
                    sl_raceway_life_t *life, sl_diag_t *diag);

/* NREL DG03's closed form of the largest element load, for comparison:
 * Qmax = 2 Fr/(Z cos a) + |Fa|/(Z sin a) + 4 |M|/(Dpw Z sin a), Z = all balls of all rows. */
double sl_raceway_dg03_qmax(const sl_raceway_geometry_t *g, const sl_raceway_load_t *load);

/* Upper bounds of the figures of sl_raceway_solve at a load, for a screen that solves only the loads
 * whose figures could govern: q_max >= the solve's q_max, p_max >= its p_max, reach >= its reach
 * (0 without an edge).  From NREL DG03's closed form of q_max (sl_raceway_dg03_qmax, |Fr| and |M|
 * as vectors), widened for the play by Jones's loaded zone (the load shared by an arc of
 * 2 sqrt(delta/(delta + s)) instead of the half ring: x sqrt((delta + s)/delta), s = twice the
 * free travel along the contact line), a preload's contact load added as approaches
 * (Q^(2/3) sum, Hertz), times SL_RACEWAY_BOUND_Q_FACTOR; the loaded contact angle at most
 * alpha0 + SL_RACEWAY_BOUND_ANGLE_FACTOR (delta + s) / A (the centre line of length A turned by the
 * rings' travel).  The two factors are safe-side constants shown by test_raceway_pass (random
 * combined loads, one and two rows, play and preload, unequal edges: bound >= solve, always);
 * the largest ratios seen there are 1.29 and 2.4. */
#define SL_RACEWAY_BOUND_Q_FACTOR 2.0
#define SL_RACEWAY_BOUND_ANGLE_FACTOR 3.5
typedef struct {
    double q_max;                  /* N */
    double p_max;                  /* Pa */
    double reach;                  /* (alpha + asin(2a/Dw)) / edge angle; 0 without an edge */
} sl_raceway_bound_t;

void sl_raceway_bound(const sl_raceway_model_t *m, const sl_raceway_load_t *load, sl_raceway_bound_t *b);

/* Bounds of the figures at every load near a solved one, from the convexity of the energy: the
 * equilibrium x (scaled displacement: tilts times Dpw/2) minimises Pi(x) = U(x) - F.x, so for two
 * loads (generalized forces fa, fr, m/(Dpw/2), fr_t, m_t/(Dpw/2)) (grad U(x2) - grad U(x1)).(x2 -
 * x1) = (F2 - F1).(x2 - x1) >= mu(r) r |x2 - x1| when x2 is outside the ball |x - x1| <= r, mu(r)
 * a lower bound of the Hessian's smallest eigenvalue over that ball; so |F2 - F1| < mu(r) r gives
 * |x2 - x1| <= |F2 - F1| / mu(r) = radius.  Every approach then moves by at most L radius (L the
 * Lipschitz constant of the centre line's length), its contact angle by asin(L radius / |d1|),
 * and Q = K delta^1.5, p0 ~ Q^(1/3), a ~ Q^(1/3) are monotone (Hertz): q_max, p_max and reach
 * bound those of sl_raceway_solve at every load within df of the load solved at d, the solve's
 * own residual being part of df (the caller's).  1 with the bounds, 0 when no radius is found
 * (mu(r) <= 0 or no fixed point: solve instead). */
typedef struct {
    double radius;                 /* |x2 - x1|, m (scaled displacement; sl_raceway_metric_bound: |x2 - x1|_M) */
    double q_max, p_max, reach;    /* N, Pa, (alpha + asin(2a/Dw)) / edge (0 without an edge) */
} sl_raceway_near_t;

int sl_raceway_bound_near(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d, double df,
                          sl_raceway_near_t *b);

/* |F2 - F1| of two loads in the generalized forces of sl_raceway_bound_near, N. */
double sl_raceway_load_distance(const sl_raceway_model_t *m, const sl_raceway_load_t *a, const sl_raceway_load_t *b);

/* The same bound measured in the stiffness's own metric (tighter where the load changes along stiff
 * directions).  M = L L' = H(x1), the energy's Hessian at the solved x1: sum kn_i w_i w_i' + kt_i v_i
 * v_i' (kn = dQ/d delta, kt = Q/|d|, w_i = grad delta_i = J_i' n_i, v_i = J_i' t_i, n_i and t_i the
 * centre line's unit vector and its normal, J_i the line's Jacobian).  Proof: U is convex (|J x + d0|
 * convex, t -> t_+^2.5 convex increasing) and C^2.  Over the ellipsoid E(rho) = {|x - x1|_M <= rho}
 * each approach falls by at most a_i rho (|d1 + e| >= |d1| + n1.e, n1.e = u_i.L'(x - x1), u_i =
 * L^-1 w_i, a_i = |u_i|) and rises by at most that and e^2 / 2 (|d1| - e), the line moves by |e| <=
 * b_i rho (b_i = |L^-1 J_i'|_F), so kn and kt stay in known intervals (Hertz) and w_i, v_i turn by
 * known amounts: -eps_lo(rho) I <= L^-1 H(x) L^-T - I <= eps_hi(rho) I (Weyl; raceway.c metric_eps2: each
 * side apart, a contact coming into load in eps_hi alone, the turning summed by Cauchy-Schwarz against
 * the metric).  If x2 left E(rho), at the exit y (|y - x1|_M = rho) monotonicity of grad U gives (F2 -
 * F1).(y - x1) >= (grad U(y) - grad U(x1)).(y - x1) >= (1 - eps_lo) rho^2 while Cauchy-Schwarz gives
 * (F2 - F1).(y - x1) <= |F2 - F1|_M^-1 rho: so |F2 - F1|_M^-1 < (1 - eps_lo) rho keeps x2 in E(rho) and
 * |x2 - x1|_M <= |F2 - F1|_M^-1 / (1 - eps_lo) = radius (the metric keeps that fixed point for the next,
 * smaller, distances).  Better, F2 - F1 = Hbar (x2 - x1) (Hbar the mean of H along the segment, inside
 * E(rho)), so y2 = L'(x2 - x1) = S^-1 g with g = L^-1 (F2 - F1), S's eigenvalues in [1 - eps_lo, 1 +
 * eps_hi]: |y2 - g| <= max(eps_lo / (1 - eps_lo), eps_hi / (1 + eps_hi)) |g|, and the approach's first-order rise n1.e = u_i.y2 <= u_i.g + a_i eps / (1 - eps) |g|
 * follows the load's direction (a rise first-order exact, not Lipschitz: near a maximum a range's
 * bound falls with its width squared).  The contact angle turns by atan(t1.e / (|d1| + n1.e)) <=
 * (t_i.y2)+ / (|d1| - e), t_i = L^-1 J_i' t1, and by at most asin(e / |d1|).  Then Q = K delta^1.5,
 * p0 ~ Q^(1/3), a ~ Q^(1/3) are monotone (Hertz): q_max, p_max and reach per contact.  The loads of a
 * range enter by their images z = L^-1 (F - F1) (sl_raceway_metric_image): sl_raceway_spread gives
 * their largest |z| (dk) and a direction v with z = alpha v + r, alpha in [lo, hi], |r| <= across, so
 * u.z <= max(lo u.v, hi u.v) + |u| across.  error: the Euclidean residual forces of both solves, N.
 * 1, or 0 when no radius is found (solve instead).  sl_raceway_metric_bound: a distance dk alone (no
 * direction: Cauchy-Schwarz).  sl_raceway_metric_new: NULL when H(x1) is singular, a line points past
 * the radial direction or memory is short. */
typedef struct sl_raceway_metric sl_raceway_metric_t;

typedef struct {
    double dk;                     /* the largest |z| */
    double v[5];                   /* a unit direction (0 with dk = 0) */
    double lo, hi, across;         /* z . v within [lo, hi], |z - (z . v) v| <= across */
} sl_raceway_spread_t;

sl_raceway_metric_t *sl_raceway_metric_new(const sl_raceway_model_t *m, const sl_raceway_displacement_t *d);
/* z = L^-1 (a - b) in the generalized forces of sl_raceway_bound_near; sl_raceway_metric_distance = |z| */
void sl_raceway_metric_image(const sl_raceway_metric_t *k, const sl_raceway_load_t *a, const sl_raceway_load_t *b,
                             double z[5]);
double sl_raceway_metric_distance(const sl_raceway_metric_t *k, const sl_raceway_load_t *a, const sl_raceway_load_t *b);
/* the spread of n images z (5 each, one after the other), their rounding included */
void sl_raceway_spread(const double *z, size_t n, sl_raceway_spread_t *sp);
/* the same from n loads f against f1 directly (no image each): their generalized forces' direction V
 * and spread dF = alpha V + R, then z = alpha L^-1 V + L^-1 R with |L^-1 R| <= |L^-1|_F |R| */
void sl_raceway_load_spread(const sl_raceway_metric_t *k, const sl_raceway_load_t *f, size_t n,
                            const sl_raceway_load_t *f1, sl_raceway_spread_t *sp);
int sl_raceway_metric_bound_spread(const sl_raceway_metric_t *k, const sl_raceway_spread_t *sp, double error,
                                   sl_raceway_near_t *b);
int sl_raceway_metric_bound(const sl_raceway_metric_t *k, double dk, double error, sl_raceway_near_t *b);
void sl_raceway_metric_free(sl_raceway_metric_t *k);

/* The bound over a whole box of loads lo <= F <= hi (each component; a zero-width side is a fixed
 * value): the box's centre solved from the solver's own start, the metric there, and the spread of
 * the box's corners' images (sl_raceway_spread): z = L^-1 (F - F_centre) is linear in F, so every
 * load of the box has its image in the corners' convex hull, where |z| (convex), z . v (linear) and
 * |z - (z . v) v| (convex) reach their largest at a corner: the spread holds every load of the box.
 * The error term takes the centre's residual force and, for any load of the box solved, the
 * solver's convergence (1e-9 of its load scale, raceway.c converged) and the rounding (1e-15):
 * q_max, p_max and reach bound sl_raceway_solve's at every load of the box.  start: the centre's
 * solve's start (NULL: the solver's own; any start gives a bound, its residual being in the error);
 * *centre and *solved (1): the centre's displacement, when solved.  1 with the bound, 0 when none is
 * found (a bad box, the centre's solve fails, no metric or no radius there). */
int sl_raceway_box_bound(const sl_raceway_model_t *m, const sl_raceway_load_t *lo, const sl_raceway_load_t *hi,
                         const sl_raceway_displacement_t *start, sl_raceway_displacement_t *centre, int *solved,
                         sl_raceway_near_t *b);

/* Static limiting load diagram: for an axial force fa (Fr = 0), the largest M >= 0 at which
 * p_max reaches the limit (criterion PRESSURE) or an ellipse reaches a raceway edge
 * (TRUNCATION; needs the edge angles).  0 when fa alone reaches it. */
int sl_raceway_limit_moment(const sl_raceway_model_t *m, double fa, sl_raceway_limit_t criterion,
                            double *m_limit, sl_diag_t *diag);

/* The end point on the axial axis: the largest Fa > 0 (M = Fr = 0) at the criterion. */
int sl_raceway_limit_axial(const sl_raceway_model_t *m, sl_raceway_limit_t criterion, double *fa_limit,
                           sl_diag_t *diag);

/* Tresca shear on the axis of a Hertz contact (p0, semi-axes a >= b) at depth z, Pa. */
double sl_raceway_axis_shear(double p0, double a, double b, double nu, double z);

/* The same at the n depths z[] into tau[] (one quadrature grid for all): SL_OK or SL_ENOMEM. */
int sl_raceway_axis_shear_profile(double p0, double a, double b, double nu, const double *z, double *tau, int n);

/* Case-core check of the most loaded contact of a result: the required hardened depth is
 * the deepest point at which the Tresca shear on the contact axis reaches the core's shear
 * yield Rp0.2/2 (the case-core interface check as MESYS describes it [S]; Tresca [textbook]).
 * SL_EINVAL without core_yield. */
int sl_raceway_case_check(const sl_raceway_model_t *m, const sl_raceway_result_t *r, sl_raceway_case_t *c,
                          sl_diag_t *diag);

/* sl_raceway_case_check for a design study's screened cycle (raceway_pass.h): the same rule with fewer
 * shears (a shorter golden search, the depth by the Illinois method): required depth and largest shear
 * those of sl_raceway_case_check to ~1e-12, within the study's SL_RACEWAY_PASS_SCREEN_BOUND */
int sl_raceway_case_check_study(const sl_raceway_model_t *m, const sl_raceway_result_t *r, sl_raceway_case_t *c,
                                sl_diag_t *diag);

/* A function of one length (a depth, a distance) with its context. */
typedef double (*sl_raceway_fn)(const void *ctx, double x);

/* The maximum of f, unimodal on (lo, hi): 60 golden-section steps, one new point a step; returns
 * the middle of the last bracket and f there in *f_max. */
double sl_raceway_golden_max(sl_raceway_fn f, const void *ctx, double lo, double hi, double *f_max);

/* The case-core rule itself, the one home for ball and roller raceways: given the Tresca shear on
 * the contact axis at depth z, shear(ctx, z) in Pa, of a contact of half-width b (m), the maximum
 * (sl_raceway_golden_max in (0.05 b, 3 b)) and the required hardened depth, the deepest point
 * where the shear reaches tau_core = Rp0.2 / 2 (bracketed below the maximum, then bisection to
 * 1e-12 of the depth), against the given depth (c->ok).  Fills every field of c. */
void sl_raceway_case_rule(sl_raceway_fn shear, const void *ctx, double b, double core_yield, double given_depth,
                          sl_raceway_case_t *c);

#endif
