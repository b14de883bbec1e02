/* SPDX-License-Identifier: Apache-2.0 */
/* roller_result.h — what the roller raceway's slice distribution of a candidate gives (roller_pass.h
 * computes it): the governing load points, each cycle's and row's figures, the case-core and truncation
 * checks' figures, the limiting load diagram, the annex and the life from the element loads.  The
 * presenters read it (sl_sizing_t.roller); the pass's running state (roller_pass.h sl_roller_stream_t)
 * they do not include (tests/test_layers.py). */
#ifndef SL_ROLLER_RESULT_H
#define SL_ROLLER_RESULT_H

#include <stddef.h>

#include "roller.h"
#include "trace.h"
#include "bearing.h"

#define SL_ROLLER_PASS_LIMIT_POINTS 17 /* points of the computed limiting load diagram */

/* A solved load point: where it comes from, its ring load and the distribution. */
typedef struct {
    int valid;
    char source[192];               /* "cycle 'c' / phase, t = ..", "load case 'x'", "spectrum 's' row 2" */
    int at_sample;                  /* 1: a cycle's sample: the fields below hold it */
    size_t cycle, phase, sample;
    double time;
    double fa, fr, m, fr_t;         /* the working ring load (raceway_pass.h's convention), N, N m */
    double factor;                  /* the required safety at it (fs or the case's fstat) */
    sl_roller_result_t result;      /* the distribution at factor x the load */
} sl_roller_point_t;

typedef struct {
    int valid;
    size_t samples, solved;
    sl_roller_point_t governing;    /* the largest (p_max / p_lim)^2 at fs x load */
    sl_roller_point_t row_peak[SL_ROLLER_MAX_ROWS]; /* each row's largest line load at fs x load */
    sl_trace_t p_max;               /* one column: p_max at fs x load, Pa (decimated) */
    double damage[SL_ROLLER_RACEWAYS]; /* revolutions over the life of each raceway, summed over the cycle */
    double max_iterations;
} sl_roller_cycle_t;

typedef struct sl_roller_pass {
    sl_roller_model_t model;
    size_t n_cycles;
    sl_roller_cycle_t *cycle;
    sl_roller_point_t pressure;     /* the governing point over cycles, spectrum rows and load cases */
    int n_elements[SL_ROLLER_MAX_ROWS];
    double *q[SL_ROLLER_MAX_ROWS];  /* the roller loads of each row at `pressure`, N */
    int slice_row, slice_roller;    /* the roller of the largest p_max at `pressure` */
    double slice_q[SL_ROLLER_MAX_SLICES]; /* its slice loads, N */
    double slice_p[SL_ROLLER_MAX_SLICES]; /* and pressures, Pa */
    double slice_loaded_length;     /* its loaded slices' length, m (of Lwe) */
    double pea_closed;              /* 0.75 Fr + |Fa| + 2 M / Dpw at `pressure`'s factored load (cross-check) */
    /* the case-core check (roller.h sl_roller_case_check) at each row's governing slice */
    sl_roller_point_t row_peak[SL_ROLLER_MAX_ROWS]; /* each row's largest line load over the duty */
    int has_case;                   /* case-depth and core-strength given: case_row[] filled */
    sl_roller_case_t case_row[SL_ROLLER_MAX_ROWS];
    int case_governing;             /* the row needing the deepest case, -1 none loaded */
    /* the raceway truncation (roller.h sl_roller_reach) of each loaded row with a raceway width: the
     * loaded contact's reach at the row's peak or the governing point, whichever reaches further */
    int has_width;                  /* every loaded row gives its raceway width: trunc_row[] filled */
    sl_roller_reach_t reach[SL_ROLLER_MAX_ROWS];
    int reach_at_peak[SL_ROLLER_MAX_ROWS]; /* 1: at row_peak[r], 0: at `pressure` */
    double trunc_required[SL_ROLLER_MAX_ROWS]; /* 2 reach + the axial play, m (against the width) */
    int trunc_governing;            /* the row of the largest required / width, -1 none */
    /* the static limiting load diagram from the geometry, Fr = 0, Fa >= 0 (p_max = p_lim), and the
     * same line / fs (the working loads whose fs x load reaches it) */
    size_t n_limit;
    double limit_fa[SL_ROLLER_PASS_LIMIT_POINTS];
    double limit_m_pressure[SL_ROLLER_PASS_LIMIT_POINTS];
    double limit_fa_required[SL_ROLLER_PASS_LIMIT_POINTS];
    double limit_m_required[SL_ROLLER_PASS_LIMIT_POINTS];
    /* the annex: the closed form (C0a / P0 with the type's generic P0, or the maker's static curve by
     * its series' rule: bearing.h sl_bearing_state_safety, the sizing's one rule) against the
     * distribution on the same bearing, at the same loads */
    int annex_valid;
    int annex_curve;                /* 1: the closed form is the maker's static curve */
    double annex_safety_dist;       /* the distribution's safety on the load at `pressure` (fs (p_lim/p_max)^2) */
    double annex_safety_closed;     /* the closed form's at `pressure`'s working load */
    double annex_fa_dist, annex_fa_closed; /* Fa alone at the limit (Fr = M = 0), N */
    double annex_m_dist, annex_m_closed;   /* M alone at the limit (Fa = Fr = 0), N m */
    double annex_k_dist, annex_k_closed;   /* the moment factor k = Fa_lim Dpw / M_lim of each (Dpw the bearing's) */
    double annex_safety_ratio;      /* closed / distribution at the same load */
    double annex_fa_ratio, annex_m_ratio;  /* distribution / closed, Fa alone and M alone */
    double annex_clearance;         /* the largest row clearance, m (negative: preload) */
    double annex_k_rigid;           /* the reference k of rigid rings without play (line contact) for two
                                       identical axial rows, whatever their play: 2 pi / I, I = int cos^(19/9)
                                       over the half ring (NAN for a crossed ring or unlike axial rows) */
    size_t annex_n_line;            /* the closed form's limiting line at Fr = 0 (unfactored), points */
    double annex_line_fa[SL_BEARING_MAX_CURVE], annex_line_m[SL_BEARING_MAX_CURVE];
    /* life from the element loads over the duty (information) */
    double raceway_hours[SL_ROLLER_RACEWAYS]; /* h, INFINITY: unloaded or no such raceway */
    double l10r_hours;
    double row_hours[SL_ROLLER_MAX_ROWS];  /* each row's raceways in series (e = 9/8), h; INFINITY unloaded */
    double row_safety[SL_ROLLER_MAX_ROWS]; /* each row's factor (p_lim / p_max)^2 at `pressure`; INFINITY unloaded */
    double l10_closed_hours;
    double life_difference;         /* (l10r / l10_closed - 1) x 100, % */
} sl_roller_pass_t;

#endif
