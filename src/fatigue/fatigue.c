/* SPDX-License-Identifier: Apache-2.0 */
/* fatigue.c — S-N curves (Basquin, two slopes with knee and cut-off, Haibach), the detail
 * categories of standards/sn-curves.csv, Goodman, and Palmgren-Miner damage / DEL.
 * Invariant: a curve that passed its constructor has s_ref, n_ref, m1 > 0 and
 * n_ref <= n_knee <= n_cutoff; sl_sn_cycles never returns a value <= 0.
 */
#include "fatigue.h"
#include "numparse.h"
#include "table.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

extern const char sl_standard_sn_curves[]; /* generated from standards/sn-curves.csv */

int sl_sn_two_slope(sl_sn_curve_t *c, double s_ref, double n_ref, double m1, double n_knee,
                    double m2, double n_cutoff, sl_diag_t *diag)
{
    memset(c, 0, sizeof *c);
    if (!(s_ref > 0.0) || !isfinite(s_ref) || !(n_ref > 0.0) || !isfinite(n_ref) || !(m1 > 0.0) ||
        !isfinite(m1) || !(m2 > 0.0) || !(n_knee >= n_ref) || !(n_cutoff >= n_knee))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0,
                           "S-N curve: needs S_ref > 0, N_ref > 0, slopes > 0 and N_ref <= N_knee <= N_cutoff");
    c->s_ref = s_ref;
    c->n_ref = n_ref;
    c->m1 = m1;
    c->n_knee = n_knee;
    c->m2 = m2;
    c->n_cutoff = n_cutoff;
    snprintf(c->name, sizeof c->name, "S-N m=%g/%g", m1, m2);
    return SL_OK;
}

int sl_sn_basquin(sl_sn_curve_t *c, double s_ref, double n_ref, double m, sl_diag_t *diag)
{
    int st = sl_sn_two_slope(c, s_ref, n_ref, m, INFINITY, m, INFINITY, diag);
    if (st == SL_OK)
        snprintf(c->name, sizeof c->name, "Basquin m=%g", m);
    return st;
}

int sl_sn_haibach(sl_sn_curve_t *c, double s_ref, double n_ref, double m1, double n_knee,
                  sl_diag_t *diag)
{
    /* Haibach: m2 = 2 m1 - 1 below the knee */
    int st = sl_sn_two_slope(c, s_ref, n_ref, m1, n_knee, 2.0 * m1 - 1.0, INFINITY, diag);
    if (st == SL_OK)
        snprintf(c->name, sizeof c->name, "Haibach m=%g/%g", m1, 2.0 * m1 - 1.0);
    return st;
}

int sl_sn_category(sl_sn_curve_t *c, const char *family, double fat, sl_diag_t *diag)
{
    /* columns: family,n_ref,m1,n_knee,m2,n_cutoff ("inf" is infinity) */
    sl_table_t t;
    int st = sl_table_parse_labelled(sl_standard_sn_curves, "standards/sn-curves.csv", &t, diag);
    if (st != SL_OK)
        return st;
    if (t.cols != 6) {
        sl_table_clear(&t);
        return sl_diag_set(diag, SL_EINTERNAL, "standards/sn-curves.csv", 0, "6 columns expected");
    }
    for (size_t r = 0; r < t.rows; r++) {
        if (strcmp(t.label[r], family) != 0)
            continue;
        const double *v = t.v + r * t.cols;
        st = sl_sn_two_slope(c, fat, v[1], v[2], v[3], v[4], v[5], diag);
        if (st == SL_OK)
            snprintf(c->name, sizeof c->name, "%s FAT %g", family, fat);
        sl_table_clear(&t);
        return st;
    }
    sl_table_clear(&t);
    return sl_diag_set(diag, SL_EINVAL, NULL, 0,
                       "S-N family '%s' is not in standards/sn-curves.csv (EN1993-1-9, IIW-2016, Haibach)", family);
}

int sl_sn_parse(sl_sn_curve_t *c, const char *text, sl_diag_t *diag)
{
    const char *colon = strrchr(text, ':');
    if (!colon)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "'%s': write FAMILY:FAT, e.g. EN1993-1-9:71", text);
    char family[64];
    if ((size_t)(colon - text) >= sizeof family) /* never match a cut name */
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "'%.80s...': no S-N family has a name that long "
                           "(EN1993-1-9, IIW-2016, Haibach)", text);
    memcpy(family, text, (size_t)(colon - text));
    family[colon - text] = '\0';
    double fat; /* a plain decimal (numparse.h): strtod read 0x47 as FAT 71 and skipped blanks */
    if (!sl_numparse_decimal(colon + 1, &fat) || !(fat > 0.0))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "'%s': the FAT class must be a number > 0 (MPa)", text);
    return sl_sn_category(c, family, fat, diag);
}

/* stress range at the knee, and at the cut-off from the knee's sk */
static double knee_range(const sl_sn_curve_t *c)
{
    return isfinite(c->n_knee) ? c->s_ref * pow(c->n_ref / c->n_knee, 1.0 / c->m1) : 0.0;
}

static double cutoff_range(const sl_sn_curve_t *c, double sk)
{
    return isfinite(c->n_cutoff) ? sk * pow(c->n_knee / c->n_cutoff, 1.0 / c->m2) : 0.0;
}

/* cycles to failure at a stress range on c, whose knee and cut-off ranges are sk and sc */
static double cycles_at(const sl_sn_curve_t *c, double sk, double sc, double range)
{
    if (!(range > 0.0))
        return INFINITY;
    if (range >= sk) /* upper branch: N = N_ref (S_ref/S)^m1 */
        return c->n_ref * pow(c->s_ref / range, c->m1);
    if (range < sc) /* below the cut-off: no damage */
        return INFINITY;
    return c->n_knee * pow(sk / range, c->m2); /* lower branch */
}

double sl_sn_cycles(const sl_sn_curve_t *c, double range)
{
    double sk = knee_range(c);
    return cycles_at(c, sk, cutoff_range(c, sk), range);
}

double sl_sn_range(const sl_sn_curve_t *c, double cycles)
{
    if (cycles <= c->n_knee)
        return c->s_ref * pow(c->n_ref / cycles, 1.0 / c->m1);
    if (cycles > c->n_cutoff)
        return cutoff_range(c, knee_range(c));
    return knee_range(c) * pow(c->n_knee / cycles, 1.0 / c->m2);
}

double sl_sn_goodman(double range, double mean, double ultimate)
{
    if (mean <= 0.0)
        return range;
    if (mean >= ultimate)
        return INFINITY;
    return range / (1.0 - mean / ultimate); /* Goodman line */
}

int sl_fatigue_init(sl_fatigue_t *f, const sl_sn_curve_t *curve, double stress_factor,
                    double ultimate, double del_slope, sl_diag_t *diag)
{
    memset(f, 0, sizeof *f);
    if (!isfinite(stress_factor) || stress_factor == 0.0)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "stress factor: must be a finite number other than 0");
    if (!(ultimate >= 0.0) || !isfinite(ultimate))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "ultimate strength: must be >= 0 (0: no mean-stress correction)");
    if (!(del_slope > 0.0) || !isfinite(del_slope))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "DEL slope: must be > 0");
    f->curve = *curve;
    f->knee_range = knee_range(curve); /* once, not a pow or two a cycle */
    f->cutoff_range = cutoff_range(curve, f->knee_range);
    f->stress_factor = stress_factor;
    f->ultimate = ultimate;
    f->del_slope = del_slope;
    return SL_OK;
}

double sl_fatigue_damage(const sl_fatigue_t *f, double load_range, double load_mean, double count)
{
    double s = fabs(f->stress_factor) * load_range;
    if (f->ultimate > 0.0)
        s = sl_sn_goodman(s, f->stress_factor * load_mean, f->ultimate);
    return count / cycles_at(&f->curve, f->knee_range, f->cutoff_range, s); /* Palmgren-Miner: n / N(S) */
}

void sl_fatigue_add(sl_fatigue_t *f, double load_range, double load_mean, double count)
{
    f->damage += sl_fatigue_damage(f, load_range, load_mean, count);
    f->del_sum += count * pow(load_range, f->del_slope);
    f->cycles += count;
    if (load_range > f->max_range)
        f->max_range = load_range;
}

static void add_counted_cycle(void *ctx, const sl_rainflow_cycle_t *c)
{
    sl_fatigue_add(ctx, fabs(c->to - c->from), 0.5 * (c->from + c->to), c->count);
}

int sl_fatigue_stream_begin(sl_fatigue_stream_t *s, sl_fatigue_t *f, sl_rainflow_residue_t residue)
{
    memset(s, 0, sizeof *s);
    s->fatigue = f;
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.residue = residue;
    o.sink = add_counted_cycle;
    o.sink_ctx = f;
    int st;
    s->rf = sl_rainflow_new(&o, &st);
    if (!s->rf)
        s->status = st == SL_RAINFLOW_ENOMEM ? SL_ENOMEM : SL_EINVAL;
    return s->status;
}

void sl_fatigue_stream_flush(sl_fatigue_stream_t *s)
{
    if (s->status == SL_OK && s->n > 0) {
        int st = sl_rainflow_feed(s->rf, s->buf, s->n);
        if (st != SL_RAINFLOW_OK)
            s->status = st == SL_RAINFLOW_ENOMEM ? SL_ENOMEM : SL_EINVAL;
    }
    s->n = 0;
}

int sl_fatigue_stream_end(sl_fatigue_stream_t *s)
{
    sl_fatigue_stream_flush(s);
    if (s->status == SL_OK) {
        int st = sl_rainflow_finish(s->rf);
        if (st != SL_RAINFLOW_OK)
            s->status = st == SL_RAINFLOW_ENOMEM ? SL_ENOMEM : SL_EINVAL;
    }
    sl_rainflow_free(s->rf);
    s->rf = NULL;
    return s->status;
}

void sl_fatigue_stream_abort(sl_fatigue_stream_t *s)
{
    sl_rainflow_free(s->rf);
    s->rf = NULL;
    s->n = 0;
}

int sl_fatigue_add_history(sl_fatigue_t *f, const double *load, size_t n,
                           sl_rainflow_residue_t residue)
{
    sl_fatigue_stream_t s;
    if (sl_fatigue_stream_begin(&s, f, residue) != SL_OK)
        return s.status;
    for (size_t k = 0; k < n; k++)
        sl_fatigue_stream_add(&s, load[k]);
    return sl_fatigue_stream_end(&s);
}

sl_rainflow_t *sl_fatigue_spectrum_begin(size_t bins, double span_lo, double span_hi, double *lo, double *hi)
{
    *lo = span_lo;
    *hi = span_hi;
    if (!isfinite(*lo) || !isfinite(*hi)) /* an empty signal */
        *lo = *hi = 0.0;
    /* constant (identically zero included: a span of 0 >= 1e-9 * 0 would leave an empty grid) */
    if (!(*hi - *lo >= 1e-9 * fmax(fabs(*lo), fabs(*hi))) || !(*hi > *lo))
        *hi = *lo + fmax(1.0, 1e-9 * fabs(*lo));
    sl_rainflow_options_t o = sl_rainflow_default_options();
    o.residue = SL_RAINFLOW_RESIDUE_REPEAT;
    o.range_bins = (sl_rainflow_bins_t){0.0, *hi - *lo, bins};
    o.mean_bins = (sl_rainflow_bins_t){*lo, *hi, bins};
    return sl_rainflow_new(&o, NULL);
}

sl_rainflow_t *sl_fatigue_spectrum_span(const double *x, size_t n, size_t bins, double span_lo,
                                        double span_hi, double *lo, double *hi)
{
    sl_rainflow_t *rf = sl_fatigue_spectrum_begin(bins, span_lo, span_hi, lo, hi);
    if (rf && (sl_rainflow_feed(rf, x, n) != SL_RAINFLOW_OK || sl_rainflow_finish(rf) != SL_RAINFLOW_OK)) {
        sl_rainflow_free(rf);
        rf = NULL;
    }
    return rf;
}

sl_rainflow_t *sl_fatigue_spectrum(const double *x, size_t n, size_t bins, double *lo, double *hi)
{
    double span_lo = INFINITY, span_hi = -INFINITY;
    for (size_t k = 0; k < n; k++) {
        span_lo = fmin(span_lo, x[k]);
        span_hi = fmax(span_hi, x[k]);
    }
    return sl_fatigue_spectrum_span(x, n, bins, span_lo, span_hi, lo, hi);
}

double sl_fatigue_del(const sl_fatigue_t *f, double n_eq)
{
    return pow(f->del_sum / n_eq, 1.0 / f->del_slope); /* DEL = (sum n dF^m / n_eq)^(1/m) */
}
