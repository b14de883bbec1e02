/* SPDX-License-Identifier: Apache-2.0 */
/* fatigue.h — S-N curves and Palmgren-Miner damage of structural details from rainflow
 * cycles: the suspension ring, its welds and its bolts.
 *
 * Curves are in stress ranges (not amplitudes) and cycles to failure N (not reversals 2N):
 *   N(S) = n_ref (S_ref / S)^m1                  for N <= n_knee,
 *   N(S) = n_knee (S_knee / S)^m2                 for n_knee < N <= n_cutoff,
 *   no damage for S below the range at n_cutoff (S_cut).
 * Families (EN 1993-1-9, IIW 2016, Haibach) are data in standards/sn-curves.csv.
 * Damage D = sum n_i / N(S_i) (Palmgren-Miner); the damage-equivalent load of slope m for
 * n_eq cycles is DEL = (sum n_i dF_i^m / n_eq)^(1/m) (in load units, no curve involved).
 * Loads become stresses by a linear factor (stress per unit load, e.g. MPa per kN m of
 * tilting moment at the ring weld, from the user's FE model).
 */
#ifndef SL_FATIGUE_H
#define SL_FATIGUE_H

#include <stddef.h>

#include "rainflow.h"
#include "status.h"

typedef struct {
    char name[64];
    double s_ref, n_ref;  /* reference point: stress range S_ref at n_ref cycles */
    double m1;            /* slope down to the knee */
    double n_knee;        /* INFINITY: one slope for ever */
    double m2;            /* slope beyond the knee */
    double n_cutoff;      /* INFINITY: no cut-off */
} sl_sn_curve_t;

/* Basquin: one slope m through (s_ref, n_ref). */
int sl_sn_basquin(sl_sn_curve_t *c, double s_ref, double n_ref, double m, sl_diag_t *diag);

/* Two slopes: m1 to the knee at n_knee, m2 beyond it to the cut-off at n_cutoff. */
int sl_sn_two_slope(sl_sn_curve_t *c, double s_ref, double n_ref, double m1, double n_knee,
                    double m2, double n_cutoff, sl_diag_t *diag);

/* Haibach's extension: m2 = 2 m1 - 1 beyond the knee, no cut-off. */
int sl_sn_haibach(sl_sn_curve_t *c, double s_ref, double n_ref, double m1, double n_knee,
                  sl_diag_t *diag);

/* A detail category of a family of standards/sn-curves.csv ("EN1993-1-9", "IIW-2016",
 * "Haibach"): FAT = stress range in MPa at the family's n_ref. */
int sl_sn_category(sl_sn_curve_t *c, const char *family, double fat, sl_diag_t *diag);

/* Parse "FAMILY:FAT" (e.g. "EN1993-1-9:71"). */
int sl_sn_parse(sl_sn_curve_t *c, const char *text, sl_diag_t *diag);

/* Cycles to failure at a stress range (INFINITY below the cut-off or for S <= 0). */
double sl_sn_cycles(const sl_sn_curve_t *c, double range);

/* Stress range at a number of cycles (the inverse of sl_sn_cycles above the cut-off). */
double sl_sn_range(const sl_sn_curve_t *c, double cycles);

/* Goodman mean-stress correction: the equivalent range at zero mean,
 * S_eq = S / (1 - S_mean / S_u) for S_mean > 0 (unchanged for S_mean <= 0); INFINITY when
 * S_mean >= S_u (Goodman 1899; e.g. Dowling, Mechanical Behavior of Materials, eq. 9.17). */
double sl_sn_goodman(double range, double mean, double ultimate);

/* Damage accumulator for one detail. */
typedef struct {
    sl_sn_curve_t curve;
    double stress_factor;  /* stress per unit load */
    double ultimate;       /* S_u for Goodman, 0 = no mean-stress correction */
    double del_slope;      /* m of the damage-equivalent load */
    double knee_range;     /* the curve's stress range at its knee (0: none) and at its cut-off (0: none), */
    double cutoff_range;   /* worked out by sl_fatigue_init */
    double damage;         /* Palmgren-Miner sum */
    double del_sum;        /* sum n dF^m */
    double cycles;         /* sum n */
    double max_range;      /* largest load range */
} sl_fatigue_t;

/* Start an accumulator; del_slope > 0.  ultimate 0 switches Goodman off. */
int sl_fatigue_init(sl_fatigue_t *f, const sl_sn_curve_t *curve, double stress_factor,
                    double ultimate, double del_slope, sl_diag_t *diag);

/* The Palmgren-Miner damage of count cycles of a load range and mean (load units): what
 * sl_fatigue_add adds to f->damage, f left as it is. */
double sl_fatigue_damage(const sl_fatigue_t *f, double load_range, double load_mean, double count);

/* Add count cycles of a load range and mean (load units). */
void sl_fatigue_add(sl_fatigue_t *f, double load_range, double load_mean, double count);

/* Count a load history by rainflow (ASTM three-point, the residue by `residue`) and add
 * its cycles.  Returns SL_OK, SL_EINVAL (a NaN) or SL_ENOMEM. */
int sl_fatigue_add_history(sl_fatigue_t *f, const double *load, size_t n,
                           sl_rainflow_residue_t residue);

/* The streaming form of sl_fatigue_add_history: loads are fed one at a time (buffered,
 * then counted in blocks), memory does not grow with the history; the same cycles, so the
 * same damage, as the whole history at once. */
#define SL_FATIGUE_STREAM_BLOCK 512
typedef struct {
    sl_fatigue_t *fatigue;
    sl_rainflow_t *rf;
    size_t n;
    int status;             /* SL_OK, or the first failure */
    double buf[SL_FATIGUE_STREAM_BLOCK];
} sl_fatigue_stream_t;

/* Start counting into f (residue by `residue`): SL_OK, SL_ENOMEM or SL_EINVAL. */
int sl_fatigue_stream_begin(sl_fatigue_stream_t *s, sl_fatigue_t *f, sl_rainflow_residue_t residue);

/* Add the next load of the history. */
static inline void sl_fatigue_stream_add(sl_fatigue_stream_t *s, double load);

/* End the history: count the rest and resolve the residue; frees the counter.  Returns
 * SL_OK, SL_EINVAL (a NaN) or SL_ENOMEM. */
int sl_fatigue_stream_end(sl_fatigue_stream_t *s);

/* Free the counter without counting (after a failure elsewhere).  A zeroed stream is a no-op. */
void sl_fatigue_stream_abort(sl_fatigue_stream_t *s);

/* feeds a full block (fatigue.c) */
void sl_fatigue_stream_flush(sl_fatigue_stream_t *s);

static inline void sl_fatigue_stream_add(sl_fatigue_stream_t *s, double load)
{
    s->buf[s->n++] = load;
    if (s->n == SL_FATIGUE_STREAM_BLOCK)
        sl_fatigue_stream_flush(s);
}

/* The counter of sl_fatigue_spectrum_span before its points: fed in order (in blocks, e.g.
 * from a spill of turning points, turning.h) and finished by the caller, it ends in the very
 * spectrum.  *lo, *hi as sl_fatigue_spectrum_span's.  NULL without memory. */
sl_rainflow_t *sl_fatigue_spectrum_begin(size_t bins, double span_lo, double span_hi, double *lo, double *hi);

/* The load spectrum of one working cycle over the span [span_lo, span_hi] of its signal
 * (the extremes, known before counting): x are the samples of the signal or only its
 * turning points (the same cycles); the grid as sl_fatigue_spectrum's.  NULL without memory. */
sl_rainflow_t *sl_fatigue_spectrum_span(const double *x, size_t n, size_t bins, double span_lo,
                                        double span_hi, double *lo, double *hi);

/* The load spectrum of one working cycle: a finished rainflow counter of x (n samples,
 * residue closed as a repeated history, as the cycle repeats) with a bins x bins range-mean
 * matrix over the signal's span [*lo, *hi] (range 0 .. hi - lo).  NULL without memory. */
sl_rainflow_t *sl_fatigue_spectrum(const double *x, size_t n, size_t bins, double *lo, double *hi);

/* Damage-equivalent load range for n_eq cycles (load units). */
double sl_fatigue_del(const sl_fatigue_t *f, double n_eq);

#endif
