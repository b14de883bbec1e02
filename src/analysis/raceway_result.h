/* SPDX-License-Identifier: Apache-2.0 */
/* raceway_result.h — what the ball raceway's load distribution of a candidate gives (raceway_pass.h computes
 * it): the governing load points with their distributions, each cycle's figures, the limiting load diagram
 * and the life from the element loads.  The presenters read it (sl_sizing_t.raceway); the pass's running
 * state (its streams, chains, held buckets, caches and the flexible rings' candidates, sl_raceway_pass_t.acc)
 * is raceway_pass.h's, which no presenter includes (tests/test_layers.py). */
#ifndef SL_RACEWAY_RESULT_H
#define SL_RACEWAY_RESULT_H

#include <stddef.h>

#include "raceway.h"
#include "trace.h"

#define SL_RACEWAY_PASS_LIMIT_POINTS 17 /* points of the computed limiting load diagram */
#define SL_RACEWAY_PASS_CASE_POINTS 41  /* points of the shear profile under the governing contact */
#define SL_RACEWAY_PASS_CANDIDATES 8    /* the rigid screen's points re-solved on flexible rings (issue 27) */

/* A solved load point: where it comes from, its ring load and the distribution. */
typedef struct {
    int valid;
    char source[192];               /* "cycle 'c' / phase, t = ..", "load case 'x'", "spectrum 's' row 2" */
    int at_sample;                  /* 1: a cycle's sample: the fields below hold it */
    size_t cycle, phase, sample;
    double time;
    double fa, fr, m;               /* the working ring load, N, N, N m: Fa signed; Fr along the side M presses
                                       down, signed (negative: away from it) */
    double fr_t;                    /* Fr across that side (psi = 90 deg), N */
    double direction, slew;         /* the load frame in the machine (sl_raceway_pass_load_frame): psi = 0
                                       from the boom's side, and q1, rad */
    double factor;                  /* the required safety at it (fs or the case's fstat) */
    sl_raceway_result_t result;     /* the distribution at factor x the load; its edge reach: result.reach */
} sl_raceway_point_t;

/* One cycle's figures (only for the cycles of the duty). */
typedef struct {
    int valid;
    size_t samples;
    sl_raceway_point_t governing;   /* the largest p_max; its element loads: sl_raceway_elements at
                                       governing.result.disp */
    sl_raceway_point_t truncation;  /* the largest reach (with an edge) */
    sl_trace_t p_max;               /* one column: p_max at fs x load, Pa (decimated) */
    double damage[8];               /* per cycle: sum of the revolutions over the life of each raceway
                                       (10^6 revolutions; sl_raceway_life's indices) */
    double max_iterations;          /* the most energy evaluations of one solve */
    int has_case;                   /* the case-core check at the governing sample (core strength given) */
    sl_raceway_case_t case_check;
    size_t solved;                  /* the samples solved at fs x load (all of them unless bucketed) */
    size_t cell_dismissed;          /* bucketed: samples dismissed by their cell's bound (SL_RACEWAY_PASS_CELLS) */
    size_t cells;                   /* bucketed: the cells' bounds made (one solve and one metric each) */
    size_t bucket_samples;          /* > 0: bucketed: the p_max trace holds one solved sample of each time
                                       bucket of this many samples (the checks' maxima are every sample's) */
    int partial;                    /* less than every figure, as sl_sizing_acc_t.raceway_want allows (the verdict
                                       is the cycle's, its pressure too unless stopped) */
} sl_raceway_cycle_t;

typedef struct sl_raceway_pass {
    sl_raceway_model_t model;
    size_t n_cycles;
    sl_raceway_cycle_t *cycle;
    int n_elements;                 /* rows x Z */
    /* the governing load points over the cycles, spectrum rows and load cases */
    sl_raceway_point_t pressure;    /* the largest utilisation (p_max / p_lim)^3 at factor x load */
    sl_raceway_point_t peak;        /* the largest p_max at factor x load (the case-core check's load; the
                                       same point as pressure, every check being at its factored load) */
    sl_raceway_point_t truncation;  /* the largest reach at factor x load */
    double *q1, *q2, *alpha1, *alpha2; /* element loads (N) and contact angles (rad) at `pressure`, n_elements each */
    int has_case;                   /* the case-core check was computed (core strength given) */
    sl_raceway_case_t case_check;   /* at `peak` */
    double case_z[SL_RACEWAY_PASS_CASE_POINTS];   /* the Tresca shear on the contact axis at `peak`: depth, m */
    double case_tau[SL_RACEWAY_PASS_CASE_POINTS]; /* and the shear, Pa (sl_raceway_axis_shear) */
    /* the static limiting load diagram from the geometry, Fr = 0, Fa >= 0: the loads at which the
     * criterion is reached, and the same lines divided by the application factor fs (the working
     * loads whose fs x load reaches it: exact, every check being made at fs x load) */
    size_t n_limit;
    double limit_fa[SL_RACEWAY_PASS_LIMIT_POINTS];
    double limit_m_pressure[SL_RACEWAY_PASS_LIMIT_POINTS];   /* p_max = p_lim */
    double limit_m_required[SL_RACEWAY_PASS_LIMIT_POINTS];   /* p_max(fs x load) = p_lim: the check's line */
    double limit_fa_required[SL_RACEWAY_PASS_LIMIT_POINTS];
    int has_truncation_limit;
    double limit_fa_truncation[SL_RACEWAY_PASS_LIMIT_POINTS];
    double limit_m_truncation[SL_RACEWAY_PASS_LIMIT_POINTS]; /* an ellipse reaches an edge */
    double limit_fa_truncation_required[SL_RACEWAY_PASS_LIMIT_POINTS]; /* at fs x load */
    double limit_m_truncation_required[SL_RACEWAY_PASS_LIMIT_POINTS];
    /* life from the element loads over the duty (information) */
    double raceway_hours[8];        /* life of each raceway, h (INFINITY: unloaded) */
    double l10r_hours;              /* reference rating life, h */
    double l10_closed_hours;        /* 10^6 (Ca/Pe)^p / rev per h: the closed form with DG03's Pe */
    double life_difference;         /* (l10r / l10_closed - 1) x 100, % (NAN when either is missing) */
    /* with a <structure> (raceway_flexible.c): the rigid screen's SL_RACEWAY_PASS_CANDIDATES largest
     * utilisations (the cycles' candidates, spectrum rows, load cases: the pass's running state, acc)
     * re-solved on the flexible rings, the governing points chosen among them (and the rigid truncation
     * point): pressure, peak and truncation, their results, q1, q2 and the case check the flexible ones */
    int flexible_moved;             /* 1: the flexible governing point is not the rigid screen's */
    char flexible_rigid_source[192]; /* the rigid screen's governing point */
    int flexible;
    double flexible_rigid_q_max;    /* the rigid q_max at `pressure`, N */
    double flexible_deflection;     /* the largest elastic deflection of a ring's seat at those points, m */
    struct sl_flexible_rings *rings; /* the candidate's flexible rings, made when first needed, owned (not in a
                                        state): sl_flexible_rings_get */
    struct sl_raceway_pass_acc *acc; /* the pass's running state (raceway_pass.h: the flexible rings' candidates),
                                        owned: an incomplete type here, so a presenter cannot read it */
} sl_raceway_pass_t;

#endif
