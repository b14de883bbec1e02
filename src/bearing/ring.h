/* SPDX-License-Identifier: Apache-2.0 */
/* ring.h — flexible rings: the axial elasticity of a slewing bearing's two rings and their
 * companion structures, and the raceway load distribution on them (issue 27).
 *
 * Level 1 (built in): each ring is a thin circular ring (curved beam of radius R) loaded out of
 * its plane, bending about its radial axis (EI) and twisting (GJ), Timoshenko's transverse shear
 * (kappa G A, kappa = 5/6) in series, bedded on an axial Winkler foundation of stiffness k(theta)
 * per unit length of circumference: the bolts (smeared, n_b k_b / (2 pi R)) in series with the
 * structure (uniform, or a table of angle and stiffness, linear between the points, periodic).
 * Free-ring stiffness of harmonic n per unit length, the section's twist eliminated:
 *   k_n = n^2 (n^2 - 1)^2 EI GJ / (R^4 (EI + n^2 GJ))
 * (the out-of-plane ring's energy, derived in ring.c; its natural frequencies omega_n^2 =
 * k_n / (rho A), Blevins, Formulas for Natural Frequency and Mode Shape, 1979, ch. 9, the
 * circular ring's out-of-plane modes [textbook, table number not checked here]); shear in series: 1/k_n + R^2 / (n^2 kappa G A) (Timoshenko beam, a straight
 * beam's bending and shear flexibilities add).  Harmonics n = 0 and 1 (lift, tilt) rest on the
 * foundation alone.  A uniform foundation decouples the harmonics: the deflection under a
 * point load P at theta = 0 is
 *   w(theta) = P / (2 pi R k) + sum_n P cos(n theta) / (pi R (k + k_n))
 * (Hetenyi, Beams on Elastic Foundation, 1946, the ring on an elastic foundation; Fourier
 * series of the point load).  A varying foundation couples them: Galerkin on the harmonics
 * 0..N (cos and sin), the foundation's matrix R int k phi_a phi_b dtheta by the trapezoidal rule
 * on a fine grid, one solve per ball position.
 * In plane: a ring given a radial bed k_r (radial_foundation, uniform) also bends in its plane, its
 * harmonics sl_ring_inplane_stiffness (bending E I_z, hoop E A, shear in series) on the bed in
 * parallel, the rings' relative radial displacement at the balls u = -C_u g_u (C_u both rings'
 * sl_ring_radial_deflection at the balls' spacing, summed; g_u the contacts' radial forces, q cos
 * alpha): u enters the contact's radial approach as w its axial one, so the compression changes by
 * cos alpha du + sin alpha dw (alpha from the radial plane); the solve carries u beside w.  Without
 * a bed (radial_foundation 0, the default) the radial support is rigid: the ring bolted to a flange
 * plate is held in the plate's own plane, whose membrane stiffness (the hole in a plate under
 * pressure: E t / ((1 + nu) R), Lame; Timoshenko and Goodier, Theory of Elasticity, 1951, the thick
 * cylinder, b -> infinity) is ~1e10 N/m^2 for t = 40 mm at R = 0.6 m, hundreds of times the ring's
 * own in-plane k_2 ~ 9 E I_z / R^4; the rigid support is the bound that gives the higher Qmax (the
 * radial give only widens the load zone), and the plate's thickness is not in the case.
 * Level 2: the condensed (reduced) stiffness matrix of ring and structure at the raceway's
 * nodes (axial degrees of freedom, from a finite-element model: Guyan's K_rr - K_ri K_ii^-1 K_ir),
 * inverted to the compliance at the nodes, or that compliance itself (the axial deflections of
 * the nodes under a unit axial force at each, CalculiX's *GREEN procedure), interpolated
 * (periodic, linear in both angles) to the ball positions.
 * Out-of-flatness: the mounting face's height h(theta) (prescribed waviness A cos(n (theta -
 * theta0)) or a table) is the foundation's base displacement; the ring's seat follows it by
 * w0 = (K_ring + K_f)^-1 K_f h (level 1) or w0 = h (level 2), an initial gap of the contacts.
 * Signs: a ring's deflection w is positive in the sense that closes the pair-1 contacts (for
 * the inner ring the sense of its axial displacement under Fa > 0, for the outer ring the
 * opposite); the two rings' deflections add to the ball's approach.
 * Equilibrium: the total potential of the contacts (raceway.h's Hertz springs, with the rings'
 * relative axial deflection w_j at ball position j added to the axial approach) and of the
 * rings, U_c(x, w) + 1/2 (w - w0)' C^-1 (w - w0) - F.x, C the two rings' compliances at the ball
 * positions summed, convex in (x, w): its minimum by Newton (Schur complement on the five rigid
 * displacements, backtracking line search) from the rigid-ring solution.
 * x + w: a ring stiff against a soft structure moves on it as a body by far more than it bends (its lift
 * and tilts, harmonics 0 and 1, rest on the foundation alone), and K = C^-1 applied to that motion
 * cancels to rounding.  Such a ring's Galerkin system, its rigid harmonics r eliminated last (Schur
 * complement S = K_rr - K_re K_ee^-1 K_er), splits the compliance exactly into the rigid body on its
 * foundation and the elastic ring, C = U' S^-1 U + C_e, U = phi_r(psi)' - phi_e(psi)' K_ee^-1 K_er,
 * C_e = phi_e' K_ee^-1 phi_e (block inversion of a symmetric matrix); the solve then takes the modes'
 * amplitudes a and the elastic field v as unknowns beside the structures' x: U_c(x + P' a, w0 + U_e' a + v)
 * + 1/2 a' S a + 1/2 v' C_e^-1 v - F.x (springs in series: the same compliance C), U_e the modes' elastic
 * part, P their body motion (lift 1; the tilt of amplitude a cos psi on the ring's circle R a rotation
 * a / R, x2 = a Dpw / (2 R)): the contacts see the ring's body tilt as a tilt, its raceway turning with
 * it (at the inner curvature centres eta a Dpw / (2 R) axially), not as an axial field a; the
 * solve in w alone misses that turn's radial part, zeta x2 at the curvature centres, an error of the
 * order of the body's tilt: 3e-3 of Qmax for an 80 x 60 mm ring on 1e8 N/m^2, 3e-6 for 1 x 1 m on
 * 1e11).  Split: every level-1 ring (one physics at any structure), unless its elastic compliance at
 * the balls C_e is not positive definite: more balls than its 2 nh - 2 = 510 elastic harmonics (Z > 510),
 * or to rounding where fewer than two harmonics a ball are left (nh capped at 256: Z > 256, seen at
 * Z = 300); such a model solves in w alone (sl_ring_model_t modes 0).  A condensed stiffness (level 2,
 * nodes <= 1024) is split too: its rigid modes (1, cos, sin of the node angles) carried by three master
 * nodes (near 0, 120, 240 deg), the other nodes' motion E e (unit columns: K_ee is K's principal block),
 * C = U S^-1 U' + E K_ee^-1 E', U = R - E K_ee^-1 K_er, S = U' K U; a share eps of the modes' compliance
 * moved to the elastic part keeps it definite at as many balls as nodes (C_v = E K_ee^-1 E' + eps U S^-1 U',
 * S / (1 - eps): the same C).  Its modes are axial fields at the nodes, the FE route's degrees of
 * freedom: the contacts see them in w (mode_rigid 0), the same physics as the solve in w alone, which
 * stalls at its rounding rule on a soft structure (a 1 x 0.75 m ring on 1e6 N/m^2: 6.8e-6 of the load;
 * split: 1e-10 in 7 steps, tests/test_ring.c).  A condensed compliance (*GREEN) is split from its inverse
 * at the nodes (Cholesky: the inverse of the file's matrix perturbed at its rounding, far below its digits).
 * Units: N, m, rad, Pa; foundation stiffness N/m per m (N/m^2).  Allocates (sl_ring_model_free).
 */
#ifndef SL_RING_H
#define SL_RING_H

#include "raceway.h"
#include "status.h"

#define SL_RING_MAX_POINTS 360 /* a table's points (stiffness or flatness) */
#define SL_RING_MAX_NODES 4096 /* nodes of a condensed matrix */
#define SL_RING_MAX_BOLTS 1000 /* bolts of a condensed matrix's bolt block */

typedef enum { SL_RING_RIGID = 0, SL_RING_BEAM = 1, SL_RING_CONDENSED = 2 } sl_ring_kind_t;

/* The machine's frame a ring's structure is fixed to: the upper carriage (turns with the boom) or
 * the undercarriage (the lower frame: the upper one turns on it by the slewing angle q1, about +z).
 * A structure's angles (its tables, waviness-phase, a condensed matrix's nodes) are measured from
 * the boom's side at q1 = 0 (the upper carriage's +y, eta: its bodies' forward axis, README),
 * counter-clockwise seen from above, in both frames. */
typedef enum { SL_RING_FRAME_UPPER = 0, SL_RING_FRAME_LOWER = 1 } sl_ring_frame_t;

/* A table around the circumference: angle (rad, ascending in [0, 2 pi)) and value. */
typedef struct {
    int n;
    double angle[SL_RING_MAX_POINTS];
    double value[SL_RING_MAX_POINTS];
} sl_ring_table_t;

/* One ring and its structure. */
typedef struct {
    sl_ring_kind_t kind;
    sl_ring_frame_t frame;       /* the frame its structure is fixed to (upper by default) */
    /* level 1 */
    double radius;               /* R of the ring's centroid, m; 0 = Dpw/2 */
    double youngs_modulus;       /* Pa, 0 = 207 GPa */
    double shear_modulus;        /* Pa, 0 = E / (2 (1 + 0.3)) */
    double area;                 /* section area m^2 (transverse shear); 0 = no shear deformation */
    double i_bending;            /* second moment about the ring's radial axis (out of plane), m^4 */
    double torsion;              /* St Venant torsion constant J, m^4 */
    double i_inplane;            /* second moment about the ring's axis-parallel axis (bending in its plane), m^4;
                                    0 = i_bending */
    double radial_foundation;    /* structure's radial stiffness per unit length, N/m^2 (uniform); 0 = the
                                    radial support rigid (the ring's in-plane deflection not in the equilibrium) */
    double foundation;           /* structure's axial stiffness per unit length, N/m^2 (uniform) */
    sl_ring_table_t foundation_table; /* or this table (N/m^2), when n > 0 */
    double bolt_stiffness;       /* one bolt's axial stiffness N/m, 0 = bolts rigid */
    int bolts;                   /* their number */
    /* out-of-flatness of the mounting face (m), both or neither */
    double wave_amplitude;       /* A, m */
    int wave_order;              /* n >= 0 */
    double wave_phase;           /* theta0, rad */
    sl_ring_table_t flatness;    /* or a measured table of heights (m), when n > 0 */
    /* level 2 */
    int nodes;                   /* nodes of the condensed matrix */
    double *node_angle;          /* rad, nodes entries (owned by the caller) */
    double *stiffness;           /* nodes x nodes, symmetric, N/m (owned by the caller) */
    int compliance;              /* 1: the matrix is the compliance at the nodes, m/N (unit loads' deflections,
                                    e.g. CalculiX's *GREEN), used as it is */
    int bolt_nodes;              /* the bolt block's bolts B (0: none, the bolts inside the matrix) */
    double *bolt_angle;          /* rad, B entries, ascending (owned by the caller) */
    double *bolt_influence;      /* B x nodes, N per N: bolt b's tension under a unit ball force at node j, in the
                                    sense pair 1's contacts press the ring (sl_ring_solve's f) */
} sl_ring_t;

/* A rectangle's section properties: area b h, I = b h^3/12 about the radial axis (b the radial
 * width, h the axial height: the axial deflection of out-of-plane bending bends the section across
 * its height; h b^3/12 is the in-plane I, about the axis-parallel axis), J = beta a b^3 of the long side a and the short side b
 * (Roark's Formulas for Stress and Strain, 7th ed., table 10.7 case 4 in full side lengths:
 * J = a b^3 [1/3 - 0.21 (b/a)(1 - b^4/(12 a^4))]).  SL_EINVAL for a non-positive side. */
int sl_ring_rectangle(double width, double height, double *area, double *i_bending, double *torsion,
                      sl_diag_t *diag);

/* The structure-and-ring flexibility at the ball positions. */
typedef struct {
    int balls;                   /* Z: ball positions (both rows share a ring's deflection) */
    int rigid;                   /* 1: both rings rigid (C = 0, w0 = 0) */
    double *compliance;          /* Z x Z, m/N: both rings summed */
    double *ring_compliance[2];  /* each ring's own (inner 0, outer 1), Z x Z, m/N, or NULL if rigid */
    double *w0;                  /* Z: the initial gap from the faces' flatness, m (closes pair 1) */
    double *ring_w0[2];          /* each ring's, Z (NULL if rigid) */
    double *stiffness;           /* Z x Z, N/m: the compliance's inverse, made once for every solve (NULL: rigid,
                                    split (modes > 0: sl_ring_solve inverts C itself if modes is set to 0), or not
                                    positive definite: sl_ring_solve then says so) */
    int newton_max;              /* the caller's cap on sl_ring_solve's Newton iterations (0: its own 200); a
                                    solve stalled at the rounding (residual 1e-10 .. 1e-7) ends there, SL_OK */
    /* the rings' rigid-body modes apart (every level-1 ring, C_e definite: its lift and two tilts on
     * the foundation): C = sum_k U_k' S_k^-1 U_k + C_e, sl_ring_solve then solves in
     * x + w (ring.h above); modes 0: in w alone (a caller may set it to 0 to have that solve) */
    int modes;                   /* 3 per split ring, 0 ... 6 */
    double *mode_rigid;          /* modes x 5: each mode's body motion per m of amplitude (lift 1, tilts cos psi,
                                    sin psi on the ring's circle R) in x's coordinates: the contacts see it as x's */
    double *mode_shape;          /* modes x Z: each mode's elastic part at the balls per m of amplitude */
    double *mode_stiffness;      /* modes x modes, N/m: S_k, block-diagonal */
    double *elastic_stiffness;   /* Z x Z, N/m: C_e^-1, the rings' elastic compliance at the balls inverted */
    /* the rings in their plane (a level-1 ring with radial_foundation > 0): the radial unknowns u beside w */
    int radial;                  /* 1: C_u given, the solve in x, w and u */
    double *radial_compliance;   /* Z x Z, m/N: both rings' in-plane compliance on their radial beds, summed */
    double *radial_stiffness;    /* Z x Z, N/m: its inverse */
} sl_ring_model_t;

/* Validate the rings and compute the model at the raceway's ball positions (m: its Z, Dpw,
 * first ball angle).  SL_EINVAL naming the field, SL_ENOMEM. */
int sl_ring_model_init(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_t *inner,
                       const sl_ring_t *outer, sl_diag_t *diag);
void sl_ring_model_free(sl_ring_model_t *rm);

/* The angle of the load frame's psi = 0 (raceway.h: the side M presses down) in ring r's
 * structure frame, for a load whose psi = 0 lies at `direction` from the boom's side (rad,
 * counter-clockwise seen from above) at the slewing angle q1 (rad):
 *   direction + q1 (frame lower), direction (frame upper);
 * a ball at psi sees the structure's tables at psi + that angle (a table point at theta lies at
 * psi = theta - direction - q1).  0 for a ring whose structure is the same all round (rigid, a
 * uniform foundation on a flat face): its model does not depend on the angle. */
double sl_ring_frame_angle(const sl_ring_t *r, double direction, double q1);

/* sl_ring_model_init with each ring's structure turned: angle[k] the angle of psi = 0 in ring k's
 * structure frame (sl_ring_frame_angle; inner 0, outer 1). */
int sl_ring_model_init_at(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_t *inner,
                          const sl_ring_t *outer, const double angle[2], sl_diag_t *diag);

/* Both rings prepared once for models at many turns of their structures (the raceway's
 * candidates, the bolts' orientations): a level-1 ring's Galerkin system (its foundation's matrix
 * R int k phi_a phi_b dtheta and the ring's harmonics) and a condensed stiffness matrix are the
 * structure's own, in its frame, whatever its turn to the load: they are built and factored once,
 * and a turn only moves the balls over them (a rotation of a varying structure is a shift of the
 * balls' angles in its frame).  Each ring's last compliance is kept with its angle: a ring the same
 * all round (sl_ring_frame_angle 0) is solved once.  The models are the same bit for bit as
 * sl_ring_model_init_at's.  The rings stay the caller's and must outlive the preparation. */
typedef struct {
    const sl_ring_t *ring[2];    /* inner, outer; NULL if rigid */
    int balls;
    double radius[2];            /* level 1: R */
    int nh[2];                   /* level 1: the harmonics 0 .. nh */
    double *factor[2];           /* the Cholesky factor: level 1's Galerkin system, level 2's stiffness (NULL for a
                                    compliance) */
    double *face[2];             /* level 1: the face's load vector R int k h phi dtheta (zero on a flat face) */
    int have[2];                 /* ring k's compliance at angle[k] kept */
    double angle[2];
    double *compliance[2], *w0[2];
    /* level 1 (sl_ring_model_t modes): the Galerkin system factored with
     * the rigid harmonics (n = 0, 1) last, and at angle[k] the modes' shapes (3 x Z), stiffness (3 x 3) and
     * the elastic compliance (Z x Z); NULL when not split */
    double *split[2];
    double *mode_shape[2], *mode_stiffness[2], *elastic[2];
} sl_ring_prep_t;

/* Validate and prepare the rings (NULL or rigid: no elasticity) for raceway m's balls.  SL_EINVAL
 * naming the field, SL_ENOMEM. */
int sl_ring_prep_init(sl_ring_prep_t *p, const sl_raceway_model_t *m, const sl_ring_t *inner, const sl_ring_t *outer,
                      sl_diag_t *diag);
/* sl_ring_model_init_at from the prepared rings (p keeps the last compliance of each ring). */
int sl_ring_model_init_prep(sl_ring_model_t *rm, const sl_raceway_model_t *m, sl_ring_prep_t *p,
                            const double angle[2], sl_diag_t *diag);
void sl_ring_prep_free(sl_ring_prep_t *p);

/* The deflection (m) of a uniform level-1 ring at angle theta under a unit point load at 0,
 * summed to the harmonic nmax (the closed form above, for the tests and the report). */
double sl_ring_point_deflection(const sl_ring_t *ring, double radius, double theta, int nmax);

/* The working force of the bolts of a level-1 ring's circle (N per bolt, tension > 0, VDI 2230's
 * FA) from the flexible solution: g (Z) the balls' axial forces on the rings (sl_ring_solve's f),
 * the ring's structure turned by `angle` (sl_ring_frame_angle), the load (the moment's first
 * harmonic), n_b bolts on the circle of diameter db.  The seat's displacement on its foundation
 * u = phi' K^-1 (b_h - sum_j phi(psi_j) g_j) (the Galerkin system above), the structure's
 * compression per radian R k(theta) (h - u) (Winkler), resolved into harmonics n <= min(Z, n_b) / 2
 * (what both the balls and the bolts resolve: above, the balls' spacing, not the structure's);
 * n = 1 is the load's tilting moment over the bolt circle, M cos(psi) / (pi db / 2) (statics of
 * the flange: the ring's section carries the radial forces' couple and the lever from R to db/2),
 * n = 0 is Fa / (2 pi) (the foundation's own, exactly: no ring stiffness at n = 0).  A bolt at psi
 * carries its pitch's share: F(psi) = -(2 pi / n_b) C(psi).  A ring stiff against its foundation
 * (k_n >> k for n >= 2) gives the rigid flange's 4 M / (n_b db) - Fa / n_b.  force (points entries,
 * psi = 2 pi i / points in the load frame) or NULL; *force_max and *psi_max the most loaded bolt's.
 * SL_EINVAL for a ring that is not level 1 or a bad count, SL_ENOMEM. */
int sl_ring_bolt_forces(const sl_ring_t *ring, const sl_raceway_model_t *m, double angle, const sl_raceway_load_t *load,
                        const double *g, int bolts, double db, int points, double *force, double *force_max,
                        double *psi_max, sl_diag_t *diag);

/* sl_ring_bolt_forces of prepared ring k (0 inner, 1 outer; level 1), its system not rebuilt. */
int sl_ring_prep_bolt_forces(const sl_ring_prep_t *p, int k, const sl_raceway_model_t *m, double angle,
                             const sl_raceway_load_t *load, const double *g, int bolts, double db, int points,
                             double *force, double *force_max, double *psi_max, sl_diag_t *diag);

/* sl_ring_prep_bolt_forces as an affine map of the balls' forces, for many loads at one turn of
 * the structure: its chain (the Galerkin solve, the Winkler compression R k (h - u), its harmonics
 * n <= keep by the trapezoidal rule over `points`) is linear in g, so each harmonic n = 2 .. keep
 * is c0 + H g, H (2 (keep - 1) x Z) built once from the same system; n = 0 and 1 the load's statics.
 * The same forces as sl_ring_prep_bolt_forces to rounding (the sums in another order; tests/test_ring.c).
 * keep = min(Z, n_b) / 2 at most SL_RING_BOLT_MAP_KEEP (SL_EINVAL), SL_ENOMEM. */
#define SL_RING_BOLT_MAP_KEEP 256
#define SL_RING_BOLT_MAP_POINTS 4096 /* a map's points around the circle at most (SL_EINVAL) */
typedef struct {
    int balls, keep, rows, points, bolts;
    double db;
    double *c0;                  /* rows: harmonic n's cos (row 2 (n - 2)) and sin (the next) at g = 0 */
    double *h;                   /* rows x Z: their change per N of ball j's force */
    double *cs, *sn;             /* points x (keep + 1): cos n psi_i, sin n psi_i */
} sl_ring_bolt_map_t;
int sl_ring_prep_bolt_map(const sl_ring_prep_t *p, int k, const sl_raceway_model_t *m, double angle, int bolts,
                          double db, int points, sl_ring_bolt_map_t *map, sl_diag_t *diag);
/* The most loaded bolt's force (N, tension > 0) and its psi at the load and the balls' forces g (of equal
 * forces the one raceway.h's tie rule names, sl_raceway_tie_before). */
void sl_ring_bolt_map_force(const sl_ring_bolt_map_t *map, const sl_raceway_load_t *load, const double *g,
                            double *force_max, double *psi_max);
void sl_ring_bolt_map_free(sl_ring_bolt_map_t *map);

/* The bolts' working forces where the mounting face opens (sl_ring_bolt_forces' arguments): the face
 * as a support in compression only beyond the clamp, iterated to equilibrium.  A point of the
 * circumference stays closed while the support's tension per radian stays under the opening force's
 * c_open = f_open n_b / (2 pi) (a bolt's F < f_open, sl_ring_lift_off); beyond it the joint's
 * springs are gone and the bolts carry alone: the support's stiffness per length there falls from
 * k_c (the structure in series with the clamped joint's smeared n_b k_b / (2 pi R), foundation_at)
 * to k_o (the structure in series with phi n_b k_b / (2 pi R): a bolt's share of its clamped
 * joint's stiffness is the load factor Phi = k_b / (k_b + k_p), VDI 2230 5.3), the force continuous
 * at the opening: C = -c_open + R k_o (d - d_open).  The active set (open where R k_c (h - u) <
 * -c_open on the Galerkin grid) is iterated, the system rebuilt with the open arc's stiffness and
 * the offset, until it settles; the balls' moment is put on the beam at R as M / R (their n = 1
 * scaled by Rp / R: the support's moment is the load's, which the non-linear support needs).  The balls' forces g are held at the linear solution's (the
 * raceway's own redistribution over the softer arc is not iterated); bolts given rigid
 * (bolt_stiffness 0) keep k_o = k_c: nothing redistributes.  The classic bolted flange follows for
 * a stiff ring with f_open = 0: tension k_o, compression k_c, neutral axis at cos a from
 *   k_o (sin a - a cos a) = k_c (sin a + (pi - a) cos a)  (Fa = 0; tests/test_ring.c writes it out).
 * *open_arc the open part of the circumference (rad), *iterations the active-set passes.  SL_EINVAL
 * for a bad argument, SL_ECHECK when the arc does not settle in 100 passes, SL_ENOMEM. */
int sl_ring_bolt_forces_open(const sl_ring_t *ring, const sl_raceway_model_t *m, double angle,
                             const sl_raceway_load_t *load, const double *g, int bolts, double db, double f_open,
                             double phi, int points, double *force, double *force_max, double *psi_max,
                             double *open_arc, int *iterations, sl_diag_t *diag);

/* What sl_ring_bolt_forces_open computes that depends on neither the load nor the balls' forces,
 * made once per ring, ball count, load factor phi and points and reused by any number of calls
 * (sl_ring_open_ws_forces): the Galerkin grid's basis, closed and open support stiffness and face
 * height, and, per angle of the ring to the load (up to SL_RING_OPEN_ANGLES kept, then the last
 * slot remade), the same at the points.  The same arithmetic in the same order as a fresh call:
 * the forces are sl_ring_bolt_forces_open's bit for bit, in any order of calls.  The ring is
 * borrowed (not copied): it must outlive the workspace, unchanged. */
#define SL_RING_OPEN_ANGLES 12
typedef struct sl_ring_open_points {
    double angle;                /* the ring's angle to the load (rad, sl_ring_frame_angle) */
    double *base;                /* points x nb: the basis at theta_i = 2 pi i / points + angle */
    double *kc, *ko, *h;         /* points: the closed and open support (N/m^2) and the face's height (m) */
} sl_ring_open_points_t;
typedef struct sl_ring_open_ws {
    const sl_ring_t *ring;
    int balls, nh, nb, ng, points; /* Z, harmonics, basis (2 nh + 1), grid points, output points */
    double radius, phi;          /* the beam's R (m) and the load factor Phi */
    double *base;                /* ng x nb: the basis at the grid's theta_i = 2 pi i / ng */
    double *kc, *ko, *h;         /* ng: the closed and open support and the face's height there */
    int n_at;                    /* slots of at[] made */
    sl_ring_open_points_t at[SL_RING_OPEN_ANGLES];
} sl_ring_open_ws_t;
/* SL_EINVAL (not a level-1 ring, points < 64, phi not in (0, 1]), SL_ENOMEM (nothing kept). */
int sl_ring_open_ws_init(sl_ring_open_ws_t *ws, const sl_ring_t *ring, const sl_raceway_model_t *m, double phi,
                         int points, sl_diag_t *diag);
/* sl_ring_bolt_forces_open of the workspace's ring, phi and points (force[points] or NULL); SL_EINVAL
 * also when m's ball count is not the workspace's. */
int sl_ring_open_ws_forces(sl_ring_open_ws_t *ws, const sl_raceway_model_t *m, double angle,
                           const sl_raceway_load_t *load, const double *g, int bolts, double db, double f_open,
                           double *force, double *force_max, double *psi_max, double *open_arc, int *iterations,
                           sl_diag_t *diag);
/* NULL or a zeroed (or freed) workspace: nothing. */
void sl_ring_open_ws_free(sl_ring_open_ws_t *ws);

/* Lift-off of the mounting face: the face is a support in compression only, held by the bolts'
 * preload, so it stays closed where a bolt's working force keeps a residual clamp load, F <
 * f_open = (FM,min - FZ) / (1 - Phi) (VDI 2230 R5: F_KR = FM,min - (1 - Phi) FA - FZ > 0), and
 * lifts where F >= f_open (there the linear joint, and the foundation under it, no longer hold).
 * force: the bolts' working force at points angles psi = 2 pi i / points (sl_ring_bolt_forces).
 * *arc the lifted part of the circumference (rad, 0: closed all round), *centre the angle of the
 * most loaded bolt, *span the longest lifted run (rad).  SL_EINVAL for points < 1 or a non-finite
 * f_open. */
int sl_ring_lift_off(const double *force, int points, double f_open, double *arc, double *span, double *centre,
                     sl_diag_t *diag);

/* In-plane bending of a free thin ring (curved beam of radius R, bending in its plane, E I_z with
 * I_z the second moment about the ring's axis-parallel axis): the radial displacement (m, outward
 * > 0) at theta under two equal radial point loads P pressing inward at theta = 0 and pi, by the
 * inextensional ring's harmonics: a radial line load q_n cos(n theta) gives w_n = -q_n R^4 /
 * (E I_z (n^2 - 1)^2) (Timoshenko, Strength of Materials I, the thin ring; Love's inextensional
 * deformation), the two loads' series q_n = 2 P / (pi R), n = 2, 4, ...  Summed to nmax.  Roark's
 * Formulas for Stress and Strain (the circular rings' table, case 1 [table number not checked
 * here]): the loaded diameter shortens by 0.1488 P R^3 / (E I) (Castigliano: pi/4 - 2/pi), the
 * other lengthens by 0.1366 P R^3 / (E I) (2/pi - 1/2). */
double sl_ring_inplane_pinch(double radius, double youngs_modulus, double i_inplane, double theta, int nmax);

/* The free ring's stiffness in its plane against a radial line load q cos(n theta) (or sin) per
 * unit length, N/m^2: the radial displacement's amplitude is q / k_n.  A thin curved beam, its
 * bending (E I_z), hoop extension (E A) and Timoshenko shear (kappa G A, kappa = 5/6) in series:
 *   1 / k_n = (R^4 / (E I_z) + R^2 / (E A) + n^2 R^2 / (kappa G A)) / (n^2 - 1)^2,  n >= 2
 * (the harmonic's section forces by statics alone, n >= 2: N = -q R / (n^2 - 1) cos, Q = -q R n /
 * (n^2 - 1) sin, M = q R^2 / (n^2 - 1) cos; the complementary energy of the three, Castigliano;
 * Timoshenko, Strength of Materials I, the thin ring), k_0 = E A / R^2 (the hoop under uniform
 * pressure, u = p R^2 / (E A)), k_1 = 0 (the ring's translation).  Area 0: bending alone (the
 * inextensional ring, sl_ring_inplane_pinch). */
double sl_ring_inplane_stiffness(const sl_ring_t *ring, double radius, int n);

/* The radial displacement (m, outward > 0) at theta of a level-1 ring on its radial foundation
 * k_r (radial_foundation, > 0) under a unit outward radial point load at 0, summed to harmonic nmax:
 *   u(theta) = 1 / (2 pi R (k_r + k_0)) + sum_n cos(n theta) / (pi R (k_r + k_n))
 * (the point load's Fourier series, each harmonic on ring and foundation in parallel; Hetenyi's
 * ring on an elastic foundation, as sl_ring_point_deflection). */
double sl_ring_radial_deflection(const sl_ring_t *ring, double radius, double theta, int nmax);

/* The flexible solution. */
typedef struct {
    sl_raceway_result_t rigid;   /* the rigid rings' solution (the start) */
    sl_raceway_displacement_t disp; /* the rigid displacement of the structures */
    double q_max;                /* N */
    int q_max_ball, q_max_pair;  /* as raceway.h */
    double q_max_psi;            /* rad */
    double contact_angle;        /* of that contact under load, rad */
    double p_max;                /* Pa, the larger of inner and outer contact at q_max */
    double safety_pressure;      /* p_limit / p_max (HUGE_VAL with no load) */
    int truncated;               /* some ellipse runs over a given raceway edge (raceway.h's rule) */
    double truncation;           /* the largest excess over an edge, m (arc on the ball) */
    double reach;                /* the largest (alpha + asin(2a/Dw)) / edge angle (0: no edge given) */
    double ratio;                /* q_max / rigid q_max (1 without load) */
    double deflection_max[2];    /* the largest |deflection| of each ring's seat under the load
                                    (its elastic part, without the flatness), m */
    double residual;             /* largest force residual / load scale */
    int iterations;
} sl_ring_result_t;

/* Solve the flexible equilibrium at a load; q1, q2, w, f (rows x Z, rows x Z, Z, Z) or NULL
 * receive the element loads of both pairs, the rings' relative deflection at the balls (closing
 * pair 1) and the balls' axial force on the rings at each position (N, the sense that opens
 * pair 1: what the structure carries there).
 * SL_EINVAL for a non-finite load, SL_ECHECK when Newton fails (r and the arrays then hold its last
 * iterate, r->residual its residual: a caller may take it where that residual is small enough for
 * its purpose), SL_ENOMEM.  Newton stops at a residual of 1e-10 or, above it, at the gradient's own
 * rounding (64 eps max_i sum_j |K_ij (w - w0)_j| / load scale), in w alone; a ring stiff against its
 * structure (modes > 0) is solved in x + w (above), to 1e-10 without that rule: 0.01 ... 1e9 N/mm per
 * mm in 2 .. 5 steps (tests/test_ring.c); below 0.01 N/mm per mm the body's travel (x0 ~ Fa / (2 pi R
 * k), 13 m at 1e4 N/m^2) leaves x0 + w to rounding at ~1e-9 (ended at 1e-7 as above). */
int sl_ring_solve(const sl_raceway_model_t *m, const sl_ring_model_t *rm, const sl_raceway_load_t *load,
                  sl_ring_result_t *r, double *q1, double *q2, double *w, double *f, sl_diag_t *diag);

/* Read a condensed stiffness matrix (level 2) from a file.  The slewlife text format:
 *   lines starting with '#' are comments;
 *   "nodes N", then N node angles in degrees, then the N x N symmetric matrix row by row (N/m);
 *   or "compliance N", the angles, the N x N compliance (m/N; ring->compliance = 1).
 * CalculiX's .mtx of *SUBSTRUCTURE MATRIX OUTPUT (lines "row col value", 1-based, one triangle)
 * with the node angles from a second file of N angles in degrees in the .mtx's node order
 * (angles_path; NULL for the text format); the nodes are sorted by angle, the matrix with them.
 * The text format's matrix may be followed by a bolt block (the bolts as the FE model's springs
 * between ring and structure, the ring resting on them alone): "bolts B", B bolt angles in degrees
 * (ascending), then B rows of N: bolt b's tension (N) under a unit ball force at node j, in the
 * sense pair 1's contacts press the ring (SL_EINVAL: a block of wrong size, a word other than
 * "bolts", or columns that do not sum to +1 or -1 alike within 1e-4: the free ring's axial statics).
 * Allocates ring->node_angle, ring->stiffness and the bolt block's arrays (free them with free()). */
int sl_ring_read_condensed(sl_ring_t *ring, const char *path, const char *angles_path, sl_diag_t *diag);

/* The bolts' working forces (N, tension > 0, VDI 2230's FA) of a level-2 ring with a bolt block from
 * the flexible solution's ball forces g (Z, sl_ring_solve's f), the ring's structure turned by
 * `angle` (sl_ring_frame_angle): ball j's force goes to its two nodes by the interpolation's
 * weights (the transpose of the compliance's, condensed_compliance: the work of the same load), each
 * bolt sums its influences, F_b = sum_n T_bn g_n (the FE model's linear statics).  force (B) or NULL;
 * *force_max the most loaded bolt's, *psi_max its angle in the load frame (theta_b - angle).
 * SL_EINVAL for a ring without a bolt block or a bad count, SL_ENOMEM. */
int sl_ring_condensed_bolt_forces(const sl_ring_t *ring, const sl_raceway_model_t *m, double angle, const double *g,
                                  double *force, double *force_max, double *psi_max, sl_diag_t *diag);

/* Lift-off of the mounting face of a level-2 ring at its bolt block's bolts (force: B working forces,
 * sl_ring_condensed_bolt_forces, the ring's structure turned by angle): as sl_ring_lift_off, bolt b
 * lifts where its residual clamp load F_KR = FM,min - FZ - (1 - Phi) F_b <= 0 (VDI 2230 R5/R10), that
 * is F_b >= f_open = (FM,min - FZ) / (1 - Phi); each bolt stands for its share of the circumference,
 * half the gaps to its neighbours (2 pi / B for evenly spaced bolts).  *arc the lifted bolts' shares
 * (rad, 0: closed), *span the longest run of neighbouring lifted bolts (rad), *centre the most loaded
 * bolt's angle in the load frame (theta_b - angle, 0 ... 2 pi).  The block is the FE model's linear
 * statics: where the face opens the forces are not redistributed (that needs a contact in compression
 * only, which a linear matrix cannot iterate).  SL_EINVAL for a ring without a bolt block or a
 * non-finite f_open. */
int sl_ring_condensed_lift_off(const sl_ring_t *ring, double angle, const double *force, double f_open, double *arc,
                               double *span, double *centre, sl_diag_t *diag);

/* A bearing's structure as the duty cycle gives it (<raceway><structure>): both rings, the files
 * of condensed matrices (read at sl_ring_structure_model) and the maker's deflection limit. */
typedef struct {
    sl_ring_t ring[2];                        /* inner, outer; kind SL_RING_RIGID when not given */
    char condensed[2][SL_PATH_MAX];           /* a ring's condensed matrix file, "" = none */
    char condensed_angles[2][SL_PATH_MAX];    /* CalculiX's: its node angles file; "" = the text format */
    double matrix_scale[2];                   /* SI per unit of the matrix's entries (N/m, m/N: 1; N/mm 1e3; mm/N 1e-3) */
    int matrix_kind[2];                       /* the unit given: 0 none, 1 a stiffness's, 2 a compliance's */
    double permissible_deflection;            /* m: the maker's allowable axial deflection of a ring's seat
                                                 under load; 0 = not given */
    char deflection_source[256];              /* where that value comes from (catalogue, page) */
} sl_ring_structure_t;

/* The model of structure s at raceway m: reads the condensed matrices, then sl_ring_model_init. */
int sl_ring_structure_model(sl_ring_model_t *rm, const sl_raceway_model_t *m, const sl_ring_structure_t *s,
                            sl_diag_t *diag);

/* Structure s's two rings with their condensed matrices read and scaled (*rings: 2 rings,
 * allocated; free with sl_ring_structure_close), for models at many angles (sl_ring_model_init_at). */
int sl_ring_structure_open(const sl_ring_structure_t *s, sl_ring_t **rings, sl_diag_t *diag);
void sl_ring_structure_close(const sl_ring_structure_t *s, sl_ring_t *rings);

#endif
