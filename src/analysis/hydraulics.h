/* SPDX-License-Identifier: Apache-2.0 */
/* hydraulics.h — the hydraulic cylinders that drive the joints (dutycycle.h sl_cylinder_t):
 * pin-to-pin length, its rate dL/dq, the cylinder force from the joint's drive torque Q_i and
 * the pressures of both sides, and over the working cycles the peaks against the relief
 * pressure (checks cylinder_pressure_NAME) and the traces of F(t) and p(t).
 *
 * Geometry: a cylinder on joint i has its parent pin A fixed in body i-1 (a = O_i-1 A in
 * body i-1's axes; for the first body, body "0" is the undercarriage with origin O* and
 * l_0 = O*O1) and its child pin B fixed in body i (b = O_i B in body i's axes).  In body i-1's
 * axes d(q_i) = l_i-1 + A(e_i, q_i) b - a, with A the joint's Rodrigues matrix (paper eq. 1),
 * and L = |d|: the length depends on q_i alone.
 *
 * Sign convention: F > 0 pushes (extends the cylinder: the piston side is pressurised),
 * F < 0 pulls (the rod side).  By virtual work on joint i, F dL/dq_i = Q_i, with Q_i the
 * drive torque of the kernel (ringload.h: positive in the sense of positive q_i), so
 * F = Q_i / (dL/dq_i); |dL/dq_i| is the lever arm of the cylinder about the joint axis.
 * p_piston = F / (n A_piston) when pushing, p_rod = -F / (n A_annulus) when pulling (the other
 * side at zero: no back pressure is modelled), n the cylinders side by side.  Units SI. */
#ifndef SL_HYDRAULICS_H
#define SL_HYDRAULICS_H

#include <stddef.h>
#include <stdio.h>

#include "dutycycle.h"
#include "ringload.h"
#include "sizing.h"
#include "status.h"
#include "trace.h"

/* The piston and annulus areas, the pin-to-pin length and dL/dq, and the force limits at
 * relief pressure: dutycycle.h (the loader's stall of a digging phase needs them too). */

/* The pressures (Pa) of force (N, the cylinders together): the piston side when pushing,
 * the rod side when pulling, the other 0. */
void sl_cylinder_pressures(const sl_cylinder_t *cy, double force, double *p_piston, double *p_rod);

enum { SL_HYD_FORCE = 0, SL_HYD_P_PISTON, SL_HYD_P_ROD, SL_HYD_LENGTH, SL_HYD_COLUMNS };

/* Cylinder cy of machine mc at sample x: v[SL_HYD_*] (force N, pressures Pa, length m) and
 * dL/dq (dl_dq, may be NULL): SL_OK, or SL_EINVAL at a dead centre (force and pressures NaN).
 * The one home of the cylinder arithmetic: the pass and the cylinders' CSV both call it. */
int sl_cylinder_at(const sl_machine_t *mc, const sl_cylinder_t *cy, const sl_ringload_sample_t *x,
                   double v[SL_HYD_COLUMNS], double *dl_dq);

/* a peak over the cycles and where it is */
typedef struct {
    double value;
    size_t cycle, phase, sample;
    double time;
} sl_hyd_peak_t;

typedef struct {
    size_t n_cylinders;
    sl_hyd_peak_t force_max[SL_DUTYCYCLE_MAX_CYLINDERS], force_min[SL_DUTYCYCLE_MAX_CYLINDERS];
    sl_hyd_peak_t p_piston[SL_DUTYCYCLE_MAX_CYLINDERS], p_rod[SL_DUTYCYCLE_MAX_CYLINDERS];
    sl_hyd_peak_t length_min[SL_DUTYCYCLE_MAX_CYLINDERS], length_max[SL_DUTYCYCLE_MAX_CYLINDERS];
    size_t beyond_stroke[SL_DUTYCYCLE_MAX_CYLINDERS]; /* samples outside min-length ... max-length */
    size_t n_cycles;
    sl_trace_t *trace;      /* per cycle, filled for every cycle the cylinders take (sl_hydraulics_takes; a
                               measured one empty): column cylinder * SL_HYD_COLUMNS + SL_HYD_* (N, Pa, Pa, m) */
    size_t n_checks;
    sl_check_t check[SL_DUTYCYCLE_MAX_CYLINDERS]; /* cylinder_pressure_NAME, one per cylinder */
    int pass;               /* no check that was made fails */
    size_t n_not_verified;  /* checks that could not be made: no cycle with joint motion (every cycle
                               measured), so no cylinder force is known; never a pass (sl_check_t.not_verified) */
    int seen;               /* a sample was taken (the peaks hold values; else they are NAN) */
} sl_hydraulics_t;

/* The cylinders over the cycles in three steps, so that they ride the analysis pass
 * (analysis.h: sl_analysis_pass_t.hydraulics) or a kernel pass of their own
 * (sl_hydraulics_compute): begin (release h with sl_hydraulics_clear, also on failure), every
 * sample of every cycle that sl_hydraulics_takes, in order, then end (the checks).
 * trace_buckets: the most buckets of each cycle's trace (0: SL_TRACE_BUCKETS).  A case
 * without cylinders gives n_cylinders 0 and passes. */
int sl_hydraulics_begin(const sl_dutycycle_t *dc, size_t trace_buckets, sl_hydraulics_t *h, sl_diag_t *diag);

/* 1 when the cylinders take cycle c's samples: a measured history holds no joint motion for
 * the pins, so its cylinders are not computed. */
int sl_hydraulics_takes(const sl_dutycycle_t *dc, size_t c);

/* Sample x of cycle c: SL_OK, or SL_EINVAL (naming the cylinder, cycle and time) when a
 * cylinder passes a dead centre. */
int sl_hydraulics_sample(sl_hydraulics_t *h, const sl_dutycycle_t *dc, size_t c, const sl_ringload_sample_t *x,
                         sl_diag_t *diag);

/* After the last sample: the checks.  Without a sample (every cycle measured: no joint motion)
 * each cylinder's check is not verified and its peaks are NAN (not known, never 0); with one,
 * the basis names the measured cycles that are not in the peaks. */
void sl_hydraulics_end(const sl_dutycycle_t *dc, sl_hydraulics_t *h);

/* All three with a kernel pass of their own over every cycle (for a merge of analysis
 * states, which do not carry the cylinders). */
int sl_hydraulics_compute(const sl_dutycycle_t *dc, sl_hydraulics_t *h, sl_diag_t *diag);

void sl_hydraulics_clear(sl_hydraulics_t *h);

#endif
