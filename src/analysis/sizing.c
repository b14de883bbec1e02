/* SPDX-License-Identifier: Apache-2.0 */
/* sizing.c — the checks of a slewing bearing over a duty profile (see sizing.h).
 * Invariant: a check's utilisation is demand / capacity and pass means utilisation <= 1
 * (to round-off); every check names its basis. */
#include "sizing.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "fatigue.h"
#include "loadcase.h"
#include "lubrication.h"
#include "rainflow.h"
#include "raceway_pass.h"
#include "roller_pass.h"

/* the basis of a bolt force from the flexible rings (raceway_pass.h sl_flexible_bolts_t) */
#define FLEXIBLE_BOLT_BASIS "most loaded bolt on the flexible ring and its structure (ring.h sl_ring_bolt_forces)"
/* the bolts' fatigue from the flexible rings (raceway_pass.h sl_flexible_fatigue_t) */
#define FLEXIBLE_FATIGUE_BASIS "; flexible rings on this structure (the most loaded bolt at load levels solved on them)"


static void note(sl_sizing_t *s, const char *fmt, const char *arg)
{
    if (s->n_notes < SL_SIZING_MAX_NOTES)
        snprintf(s->note[s->n_notes++], sizeof s->note[0], fmt, arg);
}

sl_check_t *sl_sizing_new_check(sl_sizing_t *s)
{
    if (s->n_checks >= SL_SIZING_MAX_CHECKS) {
        s->checks_full = 1;
        s->pass = 0;
        return NULL;
    }
    sl_check_t *c = &s->check[s->n_checks++];
    memset(c, 0, sizeof *c);
    return c;
}

sl_check_t *sl_sizing_push_check(sl_sizing_t *s, const char *id, const char *name, double value, double limit,
                                 const char *unit, double utilisation, const char *basis)
{
    sl_check_t *c = sl_sizing_new_check(s);
    if (!c)
        return NULL;
    snprintf(c->id, sizeof c->id, "%s", id);
    snprintf(c->name, sizeof c->name, "%s", name);
    c->value = value;
    c->limit = limit;
    snprintf(c->unit, sizeof c->unit, "%s", unit);
    c->utilisation = utilisation;
    c->pass = utilisation <= 1.0 + 1e-12;
    snprintf(c->basis, sizeof c->basis, "%s", basis);
    return c;
}

static sl_check_t *add_check(sl_sizing_t *s, const char *id, const char *name, double value, double limit,
                             const char *unit, double utilisation, const char *basis)
{
    sl_check_t *c = sl_sizing_push_check(s, id, name, value, limit, unit, utilisation, basis);
    if (c && !c->pass)
        s->pass = 0;
    return c;
}

/* one bolt circle's checks: the first <bolts> (k 0: the ids and names as they always were) or the
 * other ring's (k 1: ids with the suffix "_inner" / "_outer", names led by the ring) */
typedef struct {
    int k;
    sl_bearing_bolts_t c;
    char suffix[12];
    char label[24];
} circle_t;

static void circle_init(const sl_bearing_t *b, int k, circle_t *cc)
{
    cc->k = k;
    sl_bearing_bolts_of(b, k, &cc->c);
    snprintf(cc->suffix, sizeof cc->suffix, "%s%.7s", k ? "_" : "", k ? cc->c.ring : "");
    snprintf(cc->label, sizeof cc->label, "%s%s", k ? cc->c.ring : "", k ? "-ring " : "");
}

static sl_check_t *circle_check(sl_sizing_t *s, const circle_t *cc, const char *id, const char *name, double value,
                                double limit, const char *unit, double utilisation, const char *basis)
{
    char cid[32], cname[112];
    snprintf(cid, sizeof cid, "%.23s%.8s", id, cc->suffix);
    snprintf(cname, sizeof cname, "%.12s%.99s", cc->label, name);
    return add_check(s, cid, cname, value, limit, unit, utilisation, basis);
}

void sl_sizing_add_not_verified(sl_sizing_t *s, const char *id, const char *name, const char *needs)
{
    sl_check_t *c = sl_sizing_new_check(s);
    if (!c)
        return;
    snprintf(c->id, sizeof c->id, "%s", id);
    snprintf(c->name, sizeof c->name, "%s", name);
    c->value = c->limit = c->utilisation = NAN;
    c->not_verified = 1;
    snprintf(c->basis, sizeof c->basis, "not verified: needs %s", needs);
    s->n_not_verified++;
}

/* the raceway's own static checks where no <raceway> is given: the edge reach and the case depth
 * need the raceway's geometry; a maker's static limiting load curve is the maker's own rating of
 * its raceway, which covers them (Rothe Erde, Liebherr: the curves hold for the raceway system) */
static void raceway_not_verified(sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    if (s->roller) /* the roller pass makes the raceway's checks (roller_pass.h), in a study's variant too */
        return;
    if (b->has_raceway || b->n_curve >= 2)
        return;
    sl_sizing_add_not_verified(s, SL_CHECK_RACEWAY_TRUNCATION, "raceway truncation (ellipse / edge)",
                               "the raceway geometry (<raceway>: conformities, edge-angle-inner, "
                               "edge-angle-outer) or the maker's static limiting load curve");
    size_t depth = s->n_checks;
    sl_sizing_add_not_verified(s, SL_CHECK_RACEWAY_CASE_DEPTH, "raceway case depth (case-core)",
                               "the raceway's case depth and core strength (<raceway> case-depth, "
                               "core-strength) or the maker's static limiting load curve");
    if (s->n_checks > depth) /* the unit of its kind: a depth */
        snprintf(s->check[depth].unit, sizeof s->check[depth].unit, "m");
}

/* oscillations of q1 below the critical angle (sl_bearing_critical_angle): the tracks of adjacent
 * elements no longer overlap, the grease is not carried back, the raceway is at risk of false
 * brinelling and fretting, which the rating life does not cover; the makers want the ring turned
 * by a larger angle from time to time to spread the grease again (MESYS after Harris et al. 2009;
 * the slewing-ring makers' manuals: turn the ring while relubricating) [U: no maker's rate found].
 * None is permitted unless the duty includes periodic full rotations: stated
 * (duty@full-rotations-per-hour) or oscillations of 2 pi or more in the cycles. */
static void small_oscillation_check(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    double small = 0.0, total = 0.0, full = dc->duty.full_rotations_per_hour;
    for (size_t k = 0; k < s->n_cycles; k++) {
        small += s->cycle[k].small_oscillations * sl_sizing_cycles_per_hour(dc, k);
        total += s->cycle[k].oscillations * sl_sizing_cycles_per_hour(dc, k);
        full += s->cycle[k].full_rotations * sl_sizing_cycles_per_hour(dc, k);
    }
    s->small_oscillations_per_hour = small;
    s->full_rotations_per_hour = full;
    if (!(total > 0.0)) /* the ring does not turn: no oscillation at all (a spectrum's rows give no ranges) */
        return;
    const char *name = "oscillations below the critical angle";
    double crit = s->critical_angle * 180.0 / SL_PI;
    char basis[256];
    if (full > 0.0) { /* the periodic full rotations spread the grease: the oscillations are covered */
        if (s->critical_angle > 0.0)
            snprintf(basis, sizeof basis, "theta_crit = 720 deg / (Z (1 - gamma)) = %.3g deg [U]; %.4g full rotations "
                     "per hour in the duty spread the grease again (the maker's requirement, to be confirmed)",
                     crit, full);
        else
            snprintf(basis, sizeof basis, "theta_crit unknown (no geometry); %.4g full rotations per hour in the duty "
                     "spread the grease again (the maker's requirement, to be confirmed)", full);
        add_check(s, SL_CHECK_SMALL_OSCILLATION, name, small, INFINITY, "1/h", 0.0, basis);
        return;
    }
    if (!(s->critical_angle > 0.0)) {
        sl_sizing_add_not_verified(s, SL_CHECK_SMALL_OSCILLATION, name,
                                   "the rolling elements (<geometry>: Z, Dw, contact angle) for the critical angle, "
                                   "or the periodic full rotations of the duty (duty@full-rotations-per-hour)");
        return;
    }
    snprintf(basis, sizeof basis, "theta_crit = 720 deg / (Z (1 - gamma)) = %.3g deg [U]; below it false brinelling "
             "and fretting: none permitted without periodic full rotations (duty@full-rotations-per-hour); %.4g of "
             "%.4g oscillations per hour", crit, small, total);
    sl_check_t *c = add_check(s, SL_CHECK_SMALL_OSCILLATION, name, small, 0.0, "1/h", small > 0.0 ? INFINITY : 0.0,
                              basis);
    if (c)
        snprintf(c->where, sizeof c->where, "%.4g of %.4g oscillations per hour below %.3g deg", small, total, crit);
}

/* the governing sample k of cycle c (in phase ph at time t): as text and as fields */
static void where(sl_check_t *chk, const sl_dutycycle_t *dc, size_t c, size_t ph, size_t k, double t)
{
    snprintf(chk->where, sizeof chk->where, "%s / %s, t = %.2f s", dc->cycle[c].name,
             dc->cycle[c].phase[ph].name, t);
    snprintf(chk->source, sizeof chk->source, "cycle '%s' / %s, t = %.2f s", dc->cycle[c].name,
             dc->cycle[c].phase[ph].name, t);
    chk->at_sample = 1;
    chk->cycle = c;
    chk->phase = ph;
    chk->sample = k;
    chk->time = t;
}

/* the governing load combination of a check: its signed ring load and the factor applied */
static void loads(sl_check_t *chk, double fa, double fr, double m, double factor)
{
    if (!chk)
        return;
    chk->has_loads = 1;
    chk->fa = fa;
    chk->fr = fr;
    chk->m = m;
    chk->factor = factor;
}

double sl_sizing_cycles_per_hour(const sl_dutycycle_t *dc, size_t c)
{
    double w = 0.0;
    for (size_t u = 0; u < dc->duty.n_uses; u++)
        if (dc->duty.use[u].cycle == c)
            w += dc->duty.use[u].share * dc->duty.use[u].cycles_per_hour;
    return w;
}

/* weight of a cycle in the duty: cycles per operating hour of the machine */
static double cycles_per_hour(const sl_dutycycle_t *dc, size_t c)
{
    return sl_sizing_cycles_per_hour(dc, c);
}

/* the film of the most loaded element: elliptical (ball) or line (roller) contact; a bearing
 * with a <raceway> has its own conformity, of the inner ring (the film's contact): the
 * lubricant's is the fallback of older files (the loader refuses the two differing) */
static sl_film_t element_film(const sl_lubricant_t *l, const sl_bearing_t *b, double q, double u)
{
    sl_lubricant_t own;
    if (b->has_raceway) {
        own = *l;
        own.conformity = b->raceway.conformity_inner;
        own.youngs_modulus = b->raceway.youngs_modulus; /* 0 (steel) unless the raceway gives its own */
        own.poisson_ratio = b->raceway.poisson_ratio;
        l = &own;
    }
    return sl_bearing_is_ball(b->type) ? sl_lube_ball_film(l, q, u, b->element_diameter, b->pitch_diameter, b->contact_angle)
                           : sl_lube_roller_film(l, q, u, b->element_diameter, b->roller_length,
                                                 b->pitch_diameter, b->contact_angle);
}

/* mean entrainment speed of a ring turning at w rad/s: (Dpw/4)(1 - gamma^2) |w| */
static double entrainment_speed(const sl_bearing_t *b, double w)
{
    double g = b->element_diameter * cos(b->contact_angle) / b->pitch_diameter;
    return 0.25 * b->pitch_diameter * (1.0 - g * g) * fabs(w);
}

/* ---- one cycle, streamed ---------------------------------------------------------------- */

/* the lubricant of phase ph of the cycle: its own, or at the temperature of the phase */
static void lubricant_phase(sl_sizing_stream_t *a, size_t ph)
{
    a->phase = ph;
    a->lub = a->dc->lubricant;
    double t = a->cy->phase[ph].temperature;
    if (!isnan(t))
        a->lub.temperature = t;
    a->nu = a->dc->has_lubricant ? sl_lube_viscosity(&a->lub, a->lub.temperature) : 0.0; /* ASTM D341 */
}

static void on_oscillation(void *ctx, const sl_rainflow_cycle_t *c)
{
    sl_sizing_stream_t *a = ctx;
    double range = fabs(c->to - c->from);
    a->osc_total += c->count;
    sl_xsum_add(&a->osc_sum_range, c->count * range);
    if (range < a->s->critical_angle)
        a->osc_small += c->count;
    if (range >= 2.0 * SL_PI * (1.0 - 1e-9)) /* a full turn: the balls leave their tracks, the grease is spread */
        a->osc_full += c->count;
    if (range > a->osc_largest)
        a->osc_largest = range;
}

static void feed_q1(sl_sizing_stream_t *a)
{
    if (a->status == SL_OK && a->q1_n > 0 && sl_rainflow_feed(a->q1, a->q1_buf, a->q1_n) != SL_RAINFLOW_OK) {
        a->status = SL_EINVAL;
        a->what = "the rainflow count of the slewing angle";
    }
    a->q1_n = 0;
}

/* ---- the damage counts ------------------------------------------------------------------ */

/* a closed cycle of the load: its Miner damage on each curve (fatigue.h sl_fatigue_add), summed exactly */
static void on_damage_cycle(void *ctx, const sl_rainflow_cycle_t *c)
{
    sl_damage_count_t *d = ctx;
    for (size_t i = 0; i < d->n_curves; i++) {
        sl_fatigue_t f = d->fatigue[i];
        f.damage = 0.0;
        sl_fatigue_add(&f, fabs(c->to - c->from), 0.5 * (c->from + c->to), c->count); /* Palmgren-Miner */
        sl_xsum_add(&d->damage[i], f.damage);
    }
}

int sl_damage_count_begin(sl_damage_count_t *d, const sl_fatigue_t *curves, size_t n_curves, uint64_t first_index)
{
    memset(d, 0, sizeof *d);
    d->n_curves = n_curves < 2 ? n_curves : 2;
    for (size_t i = 0; i < d->n_curves; i++) {
        d->fatigue[i] = curves[i];
        sl_xsum_zero(&d->damage[i]);
    }
    sl_rainflow_options_t o = sl_rainflow_default_options(); /* three-point, as sl_fatigue_stream_begin */
    o.residue = SL_RAINFLOW_RESIDUE_REPEAT;
    o.first_index = first_index;
    o.sink = on_damage_cycle;
    o.sink_ctx = d;
    int st;
    d->rf = sl_rainflow_new(&o, &st);
    if (!d->rf)
        d->status = st == SL_RAINFLOW_ENOMEM ? SL_ENOMEM : SL_EINVAL;
    return d->status;
}

int sl_damage_count_pause(sl_damage_count_t *d)
{
    if (d->status == SL_OK && d->n > 0) {
        int st = sl_rainflow_feed(d->rf, d->buf, d->n);
        if (st != SL_RAINFLOW_OK)
            d->status = st == SL_RAINFLOW_ENOMEM ? SL_ENOMEM : SL_EINVAL;
    }
    d->n = 0;
    return d->status;
}

void sl_damage_count_add(sl_damage_count_t *d, double load)
{
    d->buf[d->n++] = load;
    if (d->n == sizeof d->buf / sizeof d->buf[0])
        sl_damage_count_pause(d);
}

/* the open points of a paused counter (malloc'ed), their count in *n */
static int open_points(const sl_rainflow_t *rf, double **v, uint64_t **at, size_t *n)
{
    *n = sl_rainflow_open_count(rf);
    *v = malloc((*n + 1) * sizeof **v);
    *at = malloc((*n + 1) * sizeof **at);
    if (!*v || !*at) {
        free(*v);
        free(*at);
        return SL_ENOMEM;
    }
    sl_rainflow_open_points(rf, *v, *at);
    return SL_OK;
}

/* rf continues with the paused counter b (its open points; the cycles they close go to rf's sink) */
static int rainflow_join(sl_rainflow_t *rf, const sl_rainflow_t *b, uint64_t next)
{
    double *v;
    uint64_t *at;
    size_t n;
    if (open_points(b, &v, &at, &n) != SL_OK)
        return SL_ENOMEM;
    int st = sl_rainflow_join(rf, v, at, n, next);
    free(v);
    free(at);
    return st == SL_RAINFLOW_OK ? SL_OK : st == SL_RAINFLOW_ENOMEM ? SL_ENOMEM : SL_EINVAL;
}

int sl_damage_count_join(sl_damage_count_t *d, sl_damage_count_t *b)
{
    if (d->status == SL_OK && sl_damage_count_pause(d) == SL_OK && sl_damage_count_pause(b) != SL_OK)
        d->status = b->status;
    if (d->status == SL_OK) {
        for (size_t i = 0; i < d->n_curves; i++)
            sl_xsum_merge(&d->damage[i], &b->damage[i]);
        d->status = rainflow_join(d->rf, b->rf, UINT64_MAX);
    }
    sl_damage_count_abort(b);
    return d->status;
}

int sl_damage_count_end(sl_damage_count_t *d, double *damage)
{
    sl_damage_count_pause(d);
    if (d->status == SL_OK && sl_rainflow_finish(d->rf) != SL_RAINFLOW_OK)
        d->status = SL_ENOMEM;
    for (size_t i = 0; i < d->n_curves; i++)
        damage[i] = d->status == SL_OK ? sl_xsum_value(&d->damage[i]) : NAN;
    sl_damage_count_abort(d);
    return d->status;
}

void sl_damage_count_abort(sl_damage_count_t *d)
{
    sl_rainflow_free(d->rf);
    d->rf = NULL;
    d->n = 0;
}

/* ---- a cycle's stream ------------------------------------------------------------------- */

int sl_sizing_stream_begin(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, sl_sizing_t *s,
                           size_t n_samples, sl_diag_t *diag)
{
    return sl_sizing_stream_begin_piece(a, dc, c, s, n_samples, 0, &s->cycle[c], diag);
}

/* the bolts' force for their fatigue on the flexible rings (raceway_pass.h sl_flexible_fatigue_t):
 * the stream's own grid, NULL when no circle is on a flexible ring */
static int bolt_flex_begin(sl_sizing_stream_t *a, sl_diag_t *diag)
{
    a->bolt_flex = calloc(1, sizeof *a->bolt_flex);
    if (!a->bolt_flex)
        return SL_ENOMEM;
    int st = sl_flexible_fatigue_open(a->s, a->bolt_flex, diag);
    if (st != SL_OK || (!a->bolt_flex->on[0] && !a->bolt_flex->on[1])) {
        free(a->bolt_flex);
        a->bolt_flex = NULL;
    }
    return st;
}

/* the working force of circle k's most loaded bolt for the fatigue: the flexible rings' (grid) or
 * the rigid ring's f; a failed solve stops the count */
static double fatigue_bolt_force(sl_sizing_stream_t *a, int k, const sl_ringload_sample_t *x, double f)
{
    sl_flexible_fatigue_t *fl = a->bolt_flex;
    if (!fl || !fl->on[k] || a->status != SL_OK)
        return f;
    int opened;
    sl_diag_t d;
    int st = sl_flexible_fatigue_force(fl, a->s, k, x->fa, x->fr, x->m, &f, &opened, &d);
    if (st != SL_OK) { /* in the stream's own words (as a rule's refusal): the load and the solver's message */
        a->status = st;
        snprintf(a->refusal, sizeof a->refusal, "the %sbolts on the flexible rings (their fatigue) at Fa %.6g N, "
                 "Fr %.6g N, M %.6g N m: %.150s", k ? "second circle's " : "", x->fa, x->fr, x->m, d.message);
        a->what = a->refusal;
        return 0.0;
    }
    a->cs->bolt_fatigue_opened[k] += opened;
    return f;
}

/* the bolt stress counter of one circle: EN 1993-1-9 category 50 and, with VDI 2230 data, R9's line */
static int bolt_counter_begin(sl_sizing_stream_t *a, const sl_bearing_bolts_t *c, sl_fatigue_t *bf, sl_fatigue_t *vf,
                              sl_damage_count_t *cnt, int *reported, sl_diag_t *diag)
{
    sl_sn_curve_t curve;
    int st = sl_sn_category(&curve, "EN1993-1-9", 50.0, NULL); /* Table 8.1 detail 14 */
    if (st == SL_OK)
        st = sl_fatigue_init(bf, &curve, 1.0, 0.0, 3.0, NULL);
    if (st == SL_OK && c->has_vdi) {
        /* VDI 2230 R9 [S]: sigma_a = sigma_ASV (ND / N)^(1/k) above ND = 2e6, none below (Miner's
         * original rule); as stress ranges 2 sigma_a, in MPa like the bolt stream */
        sl_bolt_result_t r;
        double k = c->vdi.rolled_after_heat_treatment ? 6.0 : 3.0;
        sl_diag_t d;
        st = sl_bolt_check(&c->vdi, 0.0, 0.0, &r, &d); /* the endurance limit (at no external load) */
        if (st != SL_OK) {
            sl_sizing_stream_abort(a);
            sl_diag_set(diag, st, a->dc->path, 0, "sizing of bearing '%s': VDI 2230: %.200s", a->s->bearing->name,
                        d.message);
            *reported = 1;
            return st;
        }
        st = sl_sn_two_slope(&curve, 2.0 * r.sigma_as * 1e-6, 2e6, k, 2e6, k, 2e6, NULL);
        if (st == SL_OK)
            st = sl_fatigue_init(vf, &curve, 1.0, 0.0, k, NULL);
    }
    if (st == SL_OK) { /* one count of the bolt stress, its damage on both lines */
        sl_fatigue_t curves[2] = {*bf, *vf};
        st = sl_damage_count_begin(cnt, curves, c->has_vdi ? 2 : 1, a->k0);
    }
    return st;
}

int sl_sizing_stream_begin_piece(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, sl_sizing_t *s,
                                 size_t n_samples, size_t k0, sl_cycle_sizing_t *cs, sl_diag_t *diag)
{
    memset(a, 0, sizeof *a);
    a->dc = dc;
    a->cy = &dc->cycle[c];
    a->c = c;
    a->s = s;
    a->cs = cs;
    a->k0 = k0;
    sl_xsum_zero(&a->sum_p);
    sl_xsum_zero(&a->sum_theta);
    sl_xsum_zero(&a->slewing_time);
    sl_xsum_zero(&a->viscosity_rolling);
    sl_xsum_zero(&a->service_damage);
    sl_xsum_zero(&a->osc_sum_range);
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++)
        sl_xsum_zero(&a->gear_time[l]);
    cs->in_duty = cycles_per_hour(dc, c) != 0.0;
    const sl_bearing_t *b = s->bearing;
    a->cos_a = cos(b->contact_angle);
    a->sin_a = sin(b->contact_angle);
    a->z = b->elements_per_row * b->rows;
    if (b->type == SL_BEARING_CROSSED_ROLLER)
        a->z *= 0.5; /* half the rollers per load direction, as max_ball_load */
    lubricant_phase(a, 0);
    if (dc->has_lubricant && sl_trace_init_buckets(&cs->film, SL_FILM_COLUMNS, n_samples,
                                                    s->study ? SL_STUDY_TRACE_BUCKETS : 0) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing of bearing '%s' in cycle '%s': out of memory "
                           "for the film", b->name, a->cy->name);
    a->film_head_open = dc->has_lubricant && k0 % cs->film.per_bucket != 0;
    if (!cs->in_duty)
        return SL_OK; /* not part of the duty: only the film is drawn */
    cs->static_safety = INFINITY;
    if (b->has_bolts) {
        cs->bolt_force_max = -INFINITY;
        cs->bolt_force_min = INFINITY;
    }
    if (b->bolts2.present) {
        cs->bolt2_force_max = -INFINITY;
        cs->bolt2_force_min = INFINITY;
    }
    cs->bolt_curve_safety = INFINITY;
    cs->load_temperature = dc->lubricant.temperature;
    sl_rainflow_options_t opt = sl_rainflow_default_options();
    opt.residue = SL_RAINFLOW_RESIDUE_REPEAT; /* one cycle of many */
    opt.sink = on_oscillation;
    opt.sink_ctx = a;
    opt.first_index = k0;
    a->q1 = sl_rainflow_new(&opt, NULL);
    int st = a->q1 ? SL_OK : SL_ENOMEM;
    if (st == SL_OK && b->has_bolts) {
        sl_bearing_bolts_t c1;
        int reported = 0;
        sl_bearing_bolts_of(b, 0, &c1);
        st = bolt_counter_begin(a, &c1, &a->bolt_fatigue, &a->vdi_fatigue, &a->bolts, &reported, diag);
        if (st == SL_OK && b->bolts2.present)
            st = bolt_counter_begin(a, &b->bolts2, &a->bolt2_fatigue, &a->vdi2_fatigue, &a->bolts2, &reported, diag);
        if (reported)
            return st; /* the message is set, the stream freed */
    }
    if (st == SL_OK && b->has_structure && s->raceway) /* the bolts' fatigue on the flexible rings */
        st = bolt_flex_begin(a, diag);
    if (st != SL_OK) {
        sl_sizing_stream_abort(a);
        return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s' in cycle '%s': cannot start the "
                           "counters: %s", b->name, a->cy->name, sl_strerror(st));
    }
    if ((st = sl_raceway_stream_begin(a, n_samples, diag)) != SL_OK ||
        (st = sl_roller_stream_begin(a, n_samples, diag)) != SL_OK)
        sl_sizing_stream_abort(a);
    return st;
}

/* 1 when the bearing's static check is read on its series' rule with an Fr limit (KD 320, RD 700) */
static int rule_has_fr_limit(const sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing; /* the rule is resolved with a maker's curve (sizing_begin) */
    return (b->n_curve >= 2 || b->n_service_curve >= 2) && isfinite(s->rule.fr_neglect);
}

/* the sample's Fr / |Fa| against the series' rule: its largest kept with the sample, and 1 when
 * the rule does not cover it (RE-static: the maker's own calculation) */
static int outside_rule(sl_sizing_stream_t *a, const sl_ringload_sample_t *x)
{
    if (!rule_has_fr_limit(a->s))
        return 0;
    sl_cycle_sizing_t *cs = a->cs;
    double share = sl_bearing_rule_fr_share(x->fa, x->fr);
    if (share > cs->rule_share) {
        cs->rule_share = share;
        cs->rule_sample = x->index;
        cs->rule_phase = x->info.phase;
        cs->rule_time = x->info.t;
        cs->rule_fa = x->fa;
        cs->rule_fr = x->fr;
        cs->rule_m = x->m;
    }
    return !sl_bearing_rule_covers(&a->s->rule, x->fa, x->fr);
}

/* static safety of one sample by the bearing's method (bearing.h sl_bearing_state_safety: the
 * series' rule on the maker's curve, Fr included, or C0a / generic P0); a sample outside the
 * series' rule (KD 320, RD 700 with Fr above 10 % of Fa) has none: it is counted, and the
 * series_rule check leaves the bearing not verified */
static double static_safety(sl_sizing_stream_t *a, const sl_ringload_sample_t *x, sl_bearing_static_t *ref)
{
    sl_bearing_static_t out;
    sl_diag_t d;
    int outside = outside_rule(a, x);
    a->cs->outside_rule_samples += (size_t)outside;
    if (outside && a->s->static_on_curve)
        return INFINITY; /* no safety read on the maker's curve: the series_rule check says why */
    if (sl_bearing_state_safety(a->s->bearing, &a->s->rule, a->s->ratings.c0a, x->fa, x->fr, x->m, &out, &d) != SL_OK) {
        if (a->status == SL_OK) {
            a->status = SL_EINVAL;
            snprintf(a->refusal, sizeof a->refusal, "the static check at t = %.3f s (phase '%.63s'): %.200s", x->info.t,
                     a->cy->phase[x->info.phase].name, d.message);
            a->what = a->refusal;
        }
        return 0.0;
    }
    *ref = out;
    return out.safety;
}

/* one side of a rigid ring unloaded by the moment: M above Fa Dpw / 4, where the element load
 * Fa / Z + 4 M cos(psi) / (Z Dpw) (DG03 App. B at alpha = 90 deg) reaches 0 on the far side and
 * the load passes to the other contact pair (or row) */
static int side_unloaded(const sl_bearing_t *b, double fa, double m)
{
    return m > 0.25 * fa * b->pitch_diameter;
}

/* the slewing drive's torque: Q1 plus the bearing's friction against the motion; at rest the
 * drive must break the friction away, |Q1| + MR (Rothe Erde's turning torque, bearing.h) */
static double drive_torque(const sl_bearing_t *b, const sl_ringload_sample_t *x)
{
    double mr = b->friction > 0.0 ? sl_bearing_friction_torque(b, x->fa, x->fr, x->m, b->friction) : 0.0;
    double q1 = x->joint_force ? x->joint_force[0] : 0.0, w = x->qd[0];
    if (fabs(w) <= SL_TURNING_RATE)
        return fabs(q1) + mr;
    return fabs(q1 + (w > 0.0 ? mr : -mr));
}

/* the most loaded rolling element, NREL DG03 Appendix B: 2 Fr/(Z cos a) + Fa/(Z sin a) +
 * 4 M/(Dpw Z sin a); at a = 90 deg (the axial rows of a three-row roller) the radial row
 * carries Fr, so the term drops (cos a, sin a and Z kept in the stream) */
static double ball_load(const sl_sizing_stream_t *a, double fa, double fr, double m)
{
    double radial = a->cos_a > 1e-9 ? 2.0 * fr / (a->z * a->cos_a) : 0.0;
    return radial + fabs(fa) / (a->z * a->sin_a) + 4.0 * m / (a->s->bearing->pitch_diameter * a->z * a->sin_a);
}

/* kappa, h_min and Lambda of the most loaded element at speed qd1 under ball load q with the
 * lubricant l of viscosity nu, into the trace at sample k */
static void film_put(sl_sizing_stream_t *a, const sl_lubricant_t *l, double nu, double qd1, double q, double t,
                     size_t k, int first)
{
    const sl_bearing_t *b = a->s->bearing;
    double w = qd1, n_rpm = fabs(w) * 60.0 / (2.0 * SL_PI);
    sl_film_t f = {0.0, 0.0, 0.0};
    if (b->has_geometry && fabs(w) > SL_TURNING_RATE)
        f = element_film(l, b, q, entrainment_speed(b, w));
    double kappa = n_rpm > 1e-9 ? nu / sl_lube_rated_viscosity(n_rpm, b->pitch_diameter * 1e3) : 0.0; /* ISO 281 */
    sl_trace_t *tr = &a->cs->film;
    sl_trace_put(tr, SL_FILM_KAPPA, k, t, kappa, first);
    sl_trace_put(tr, SL_FILM_H_MIN, k, t, f.h_min, first);
    sl_trace_put(tr, SL_FILM_LAMBDA, k, t, f.lambda, first);
}

/* the film at the picked samples of the bucket that ends, in sample order, each once */
static void film_flush(sl_sizing_stream_t *a)
{
    sl_film_pick_t p[6];
    int n = a->film_picks;
    a->film_picks = 0;
    memcpy(p, a->film_pick, sizeof p);
    for (int i = 1; i < n; i++) /* insertion sort by sample */
        for (int j = i; j > 0 && p[j].k < p[j - 1].k; j--) {
            sl_film_pick_t t = p[j];
            p[j] = p[j - 1];
            p[j - 1] = t;
        }
    for (int i = 0; i < n; i++) {
        if (i > 0 && p[i].k == p[i - 1].k)
            continue;
        sl_lubricant_t l = a->dc->lubricant;
        double temp = a->cy->phase[p[i].phase].temperature;
        if (!isnan(temp))
            l.temperature = temp;
        film_put(a, &l, sl_lube_viscosity(&l, l.temperature), p[i].qd1, p[i].q, p[i].t, p[i].k, i == 0); /* ASTM D341 */
    }
}

/* kappa, h_min and Lambda of the most loaded element at the instantaneous speed */
static void film_sample(sl_sizing_stream_t *a, const sl_ringload_sample_t *x)
{
    const sl_bearing_t *b = a->s->bearing;
    double qd1 = x->qd[0];
    int turning = b->has_geometry && fabs(qd1) > SL_TURNING_RATE;
    double q = turning || a->cs->film.per_bucket > 1 ? ball_load(a, x->fa, x->fr, x->m) : 0.0;
    if (a->cs->film.per_bucket == 1) { /* every sample */
        film_put(a, &a->lub, a->nu, qd1, q, x->info.t, x->index, 1);
        return;
    }
    if (x->index % a->cs->film.per_bucket == 0 || a->film_picks == 0) { /* a bucket or the piece begins */
        if (a->film_picks && a->film_head_open) { /* the piece's first bucket began before it: kept */
            memcpy(a->film_head, a->film_pick, sizeof a->film_head);
            a->film_head_picks = a->film_picks;
            a->film_head_open = 0;
            a->film_picks = 0;
        }
        film_flush(a);
        for (int i = 0; i < 6; i++)
            a->film_pick[i] = (sl_film_pick_t){x->fa, x->fr, x->m, qd1, x->info.t, q, x->index, x->info.phase};
        a->film_picks = 6;
        return;
    }
    sl_film_pick_t pick = {x->fa, x->fr, x->m, qd1, x->info.t, q, x->index, x->info.phase};
    if (fabs(qd1) < fabs(a->film_pick[0].qd1)) a->film_pick[0] = pick;
    if (fabs(qd1) > fabs(a->film_pick[1].qd1)) a->film_pick[1] = pick;
    if (q < a->film_pick[2].q) a->film_pick[2] = pick;
    if (q > a->film_pick[3].q) a->film_pick[3] = pick;
    a->film_pick[5] = pick; /* the last so far; [4] stays the first */
}

/* the service-life damage of a rolling step: its revolutions over the life at the sample's load
 * (Palmgren-Miner over the maker's curve, bearing.h sl_bearing_service_revolutions) */
static void service_sample(sl_sizing_stream_t *a, const sl_ringload_sample_t *x, double dtheta)
{
    double life;
    sl_diag_t d;
    const sl_dutycycle_t *dc = a->dc;
    if (rule_has_fr_limit(a->s) && !sl_bearing_rule_covers(&a->s->rule, x->fa, x->fr))
        return; /* outside the series' rule: not verified (static_safety counts it), no life is read */
    if (sl_bearing_service_revolutions(a->s->bearing, &a->s->rule, x->fa, x->fr, x->m, dc->duty.life_factor, &life,
                                       &d) != SL_OK) {
        if (a->status == SL_OK) {
            a->status = SL_EINVAL;
            snprintf(a->refusal, sizeof a->refusal, "the service life at t = %.3f s: %.250s", x->info.t, d.message);
            a->what = a->refusal;
        }
        return;
    }
    sl_xsum_add(&a->service_damage, dtheta / (2.0 * SL_PI) / life); /* revolutions / revolutions to the end */
}

/* the step from the previous sample to x: rolling distance of q1, the rolling-weighted
 * equivalent load, the service damage, the slewing time and the rolling-weighted viscosity */
static void rolling_step(sl_sizing_stream_t *a, const sl_ringload_sample_t *x, double load, double q1, double qd1)
{
    const sl_dutycycle_t *dc = a->dc;
    double dtheta = fabs(q1 - a->prev_q1);
    sl_xsum_add(&a->sum_p, pow(0.5 * (load + a->prev_load), a->s->ratings.life_exponent) * dtheta); /* integral P^p |dtheta| */
    sl_xsum_add(&a->sum_theta, dtheta);
    if (dc->duty.life_basis == SL_LIFE_SERVICE_CURVE && dtheta > 0.0)
        service_sample(a, x, dtheta);
    /* time with the ring turning, and the viscosity weighted by rolling */
    if (fabs(qd1) > SL_TURNING_RATE || fabs(a->prev_qd1) > SL_TURNING_RATE)
        sl_xsum_add(&a->slewing_time, x->info.t - a->prev_t);
    if (dc->has_lubricant)
        sl_xsum_add(&a->viscosity_rolling, a->nu * fabs(q1 - a->prev_q1));
}

/* the step from the previous sample to one of tangential force ft at time t: its time in the
 * level of the larger of the two forces, and an up-crossing of the normal force (the load
 * cycles above normal of the tooth force collective) */
static void gear_step(sl_sizing_stream_t *a, double ft, double t)
{
    const sl_sizing_t *s = a->s;
    double fn = s->bearing->gear_ft_normal;
    size_t level = sl_bearing_gear_level(s->gear_edge_force, fmax(fabs(a->prev_ft), fabs(ft)));
    sl_xsum_add(&a->gear_time[level], t - a->prev_t);
    if (fabs(a->prev_ft) <= fn && fabs(ft) > fn)
        a->gear_up += 1.0;
}

void sl_sizing_stream_sample(sl_sizing_stream_t *a, const sl_ringload_sample_t *x)
{
    sl_cycle_sizing_t *cs = a->cs;
    const sl_bearing_t *b = a->s->bearing;
    const sl_dutycycle_t *dc = a->dc;
    if (x->info.phase != a->phase)
        lubricant_phase(a, x->info.phase);
    if (!cs->in_duty) {
        if (dc->has_lubricant)
            film_sample(a, x);
        return;
    }
    size_t kl = a->k++, k = x->index;
    if (a->raceway)
        sl_raceway_stream_sample(a->raceway, x, k);
    if (a->roller)
        sl_roller_stream_sample(a->roller, x, k);
    sl_bearing_static_t ref = {0};
    double safety = static_safety(a, x, &ref);
    if (safety < cs->static_safety) {
        cs->static_ref_fa = ref.fa_ref;
        cs->static_ref_m = ref.m_ref;
        cs->static_safety = safety;
        cs->static_sample = k;
        cs->static_phase = x->info.phase;
        cs->static_time = x->info.t;
        cs->static_m = x->m;
        cs->static_fa = x->fa;
        cs->static_fr = x->fr;
    }
    if (x->fa < 0.0 && cs->lift_off_samples++ == 0) {
        cs->lift_off_time = x->info.t;
        cs->lift_off_phase = x->info.phase;
    }
    cs->reversed_samples += side_unloaded(b, x->fa, x->m);
    if (b->friction > 0.0 || b->has_gear || b->has_vdi || b->bolts2.has_vdi) { /* the drive's torque: Q1 alone without friction */
        double t = drive_torque(b, x);
        cs->torque_unknown |= isnan(t); /* a measured cycle without the slew torque Q1 */
        if (t > cs->torque_max) {
            cs->torque_max = t;
            cs->torque_time = x->info.t;
            cs->torque_phase = x->info.phase;
            cs->torque_sample = k;
        }
        if (b->has_gear && !isnan(t)) {
            double ft = sl_bearing_tangential_force(t, b->gear_diameter, b->gear_pinions);
            if (kl > 0)
                gear_step(a, ft, x->info.t);
            else
                a->first_ft = ft;
            a->prev_ft = ft;
        }
    }
    /* rolling distance of q1 and the rolling-weighted equivalent load */
    double load = sl_bearing_dynamic_load(b, x->fa, x->fr, x->m), q1 = x->q[0], qd1 = x->qd[0];
    if (kl > 0)
        rolling_step(a, x, load, q1, qd1);
    else { /* the piece's first sample: its step from the sample before is the join's */
        a->first = *x;
        a->first.q = a->first.qd = a->first.qdd = a->first.joint_force = NULL;
        a->first_q1 = q1;
        a->first_qd1 = qd1;
        a->first_load = load;
    }
    a->prev_load = load;
    a->prev_q1 = q1;
    a->prev_qd1 = qd1;
    a->prev_t = x->info.t;
    /* the largest ball load while the ring turns */
    if (b->has_geometry && fabs(qd1) > SL_TURNING_RATE) {
        double q = ball_load(a, x->fa, x->fr, x->m);
        if (q > cs->ball_load_turning) {
            cs->ball_load_turning = q;
            double t = a->cy->phase[x->info.phase].temperature;
            cs->load_temperature = isnan(t) ? dc->lubricant.temperature : t;
        }
    }
    a->q1_buf[a->q1_n++] = q1;
    if (a->q1_n == sizeof a->q1_buf / sizeof a->q1_buf[0])
        feed_q1(a);
    if (b->has_bolts) {
        double f = sl_bearing_bolt_force(b, x->fa, x->m);
        if (f > cs->bolt_force_max) {
            cs->bolt_force_max = f;
            cs->bolt_sample = k;
            cs->bolt_phase = x->info.phase;
            cs->bolt_time = x->info.t;
            cs->bolt_fa = x->fa;
            cs->bolt_fr = x->fr;
            cs->bolt_m = x->m;
        }
        if (f < cs->bolt_force_min)
            cs->bolt_force_min = f;
        if (fabs(x->fr) > cs->fr_max)
            cs->fr_max = fabs(x->fr);
        f = fatigue_bolt_force(a, 0, x, f);
        sl_damage_count_add(&a->bolts, b->bolt_load_factor * f / b->bolt_stress_area * 1e-6); /* MPa in the bolt */
    }
    if (b->bolts2.present) { /* the second circle: its own closed form and stress stream */
        const sl_bearing_bolts_t *c2 = &b->bolts2;
        double f = sl_bearing_circle_bolt_force(c2, x->fa, x->m);
        if (f > cs->bolt2_force_max) {
            cs->bolt2_force_max = f;
            cs->bolt2_sample = k;
            cs->bolt2_phase = x->info.phase;
            cs->bolt2_time = x->info.t;
            cs->bolt2_fa = x->fa;
            cs->bolt2_fr = x->fr;
            cs->bolt2_m = x->m;
        }
        if (f < cs->bolt2_force_min)
            cs->bolt2_force_min = f;
        f = fatigue_bolt_force(a, 1, x, f);
        sl_damage_count_add(&a->bolts2, c2->load_factor * f / c2->stress_area * 1e-6);
    }
    if (b->n_bolt_curve >= 2) { /* the maker's limiting curve of the fixing bolts */
        double v = sl_curve_safety(b->bolt_curve, b->n_bolt_curve, x->fa, x->m);
        if (v < cs->bolt_curve_safety) {
            cs->bolt_curve_safety = v;
            cs->bolt_curve_sample = k;
            cs->bolt_curve_phase = x->info.phase;
            cs->bolt_curve_time = x->info.t;
        }
    }
    if (dc->has_lubricant)
        film_sample(a, x);
}

int sl_sizing_stream_replays(const sl_sizing_stream_t *a)
{
    return (a->raceway != NULL && sl_raceway_stream_replays(a->raceway)) ||
           (a->roller != NULL && sl_roller_stream_replays(a->roller));
}

void sl_sizing_stream_replay(sl_sizing_stream_t *a, const sl_ringload_sample_t *x)
{
    if (a->raceway && a->cs->in_duty && sl_raceway_stream_replays(a->raceway))
        sl_raceway_stream_replay(a->raceway, x, x->index);
    if (a->roller && a->cs->in_duty && sl_roller_stream_replays(a->roller))
        sl_roller_stream_replay(a->roller, x, x->index);
}

/* the cycle's tooth force collective: the times per level, and the up-crossings with the
 * step from the last sample back to the first (the cycle repeats); a force above normal
 * throughout is one load cycle */
static void gear_end(sl_sizing_stream_t *a)
{
    sl_cycle_sizing_t *cs = a->cs;
    const sl_bearing_t *b = a->s->bearing;
    if (!b->has_gear || a->k == 0)
        return;
    double fn = b->gear_ft_normal, above = 0.0;
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++) {
        cs->gear_time[l] = sl_xsum_value(&a->gear_time[l]);
        if (l >= SL_GEAR_LEVEL_NORMAL)
            above += cs->gear_time[l];
    }
    double up = a->gear_up + (fabs(a->prev_ft) <= fn && fabs(a->first_ft) > fn ? 1.0 : 0.0);
    cs->gear_excursions = up == 0.0 && (above > 0.0 || fabs(a->first_ft) > fn) ? 1.0 : up;
}

int sl_sizing_stream_end(sl_sizing_stream_t *a, sl_diag_t *diag)
{
    sl_cycle_sizing_t *cs = a->cs;
    if (a->film_picks)
        film_flush(a);
    if (!cs->in_duty)
        return SL_OK;
    const sl_bearing_t *b = a->s->bearing;
    double p = a->s->ratings.life_exponent;
    double sum_theta = sl_xsum_value(&a->sum_theta), sum_p = sl_xsum_value(&a->sum_p);
    cs->samples = a->k;
    cs->slewing_time = sl_xsum_value(&a->slewing_time);
    cs->viscosity_rolling = sl_xsum_value(&a->viscosity_rolling);
    cs->service_damage = sl_xsum_value(&a->service_damage);
    gear_end(a);
    cs->rolling_angle = sum_theta;
    cs->revolutions = sum_theta / (2.0 * SL_PI);
    cs->equivalent_load = sum_theta > 0.0 ? pow(sum_p / sum_theta, 1.0 / p) : 0.0; /* (int P^p dth / int dth)^(1/p) */
    feed_q1(a);
    if (a->status == SL_OK && sl_rainflow_finish(a->q1) != SL_RAINFLOW_OK) {
        a->status = SL_EINVAL;
        a->what = "the rainflow count of the slewing angle";
    }
    /* a pure rest (no slewing) gives no oscillation; tiny numerical ripples are none either */
    cs->oscillations = a->osc_largest > 1e-9 ? a->osc_total : 0.0;
    cs->small_oscillations = a->osc_largest > 1e-9 ? a->osc_small : 0.0;
    cs->full_rotations = a->osc_full;
    cs->max_oscillation = a->osc_largest;
    cs->mean_oscillation = a->osc_total > 0.0 && a->osc_largest > 1e-9 ? sl_xsum_value(&a->osc_sum_range) / a->osc_total : 0.0;
    if (b->has_bolts) {
        double damage[2] = {NAN, NAN};
        int st = sl_damage_count_end(&a->bolts, damage);
        cs->bolt_damage = damage[0];
        if (b->has_vdi)
            cs->vdi_damage = damage[1];
        if (st != SL_OK && a->status == SL_OK) {
            a->status = st;
            a->what = "the fatigue of the bolts (rainflow count of the bolt stress)";
        }
    }
    if (b->bolts2.present) {
        double damage[2] = {NAN, NAN};
        int st = sl_damage_count_end(&a->bolts2, damage);
        cs->bolt2_damage = damage[0];
        if (b->bolts2.has_vdi)
            cs->vdi2_damage = damage[1];
        if (st != SL_OK && a->status == SL_OK) {
            a->status = st;
            a->what = "the fatigue of the second circle's bolts (rainflow count of the bolt stress)";
        }
    }
    if (a->raceway && a->status == SL_OK) {
        int rst = sl_raceway_stream_end(a->raceway, b->name, diag);
        if (rst != SL_OK) {
            sl_sizing_stream_abort(a);
            return rst;
        }
    }
    if (a->roller && a->status == SL_OK) {
        int rst = sl_roller_stream_end(a->roller, b->name, diag);
        if (rst != SL_OK) {
            sl_sizing_stream_abort(a);
            return rst;
        }
    }
    int st = a->status;
    const char *what = a->what;
    sl_sizing_stream_abort(a);
    if (st != SL_OK && what == a->refusal) { /* the bearing's rule refused a sample: its own words */
        char text[sizeof a->refusal];
        snprintf(text, sizeof text, "%s", a->refusal);
        return sl_diag_set(diag, st, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': %s", b->name,
                           a->cy->name, text);
    }
    if (st != SL_OK)
        return sl_diag_set(diag, st, a->dc->path, 0, "sizing of bearing '%s': %s failed in cycle '%s': %s",
                           b->name, what, a->cy->name, sl_strerror(st));
    return SL_OK;
}

/* a stream's failure in the words of sl_sizing_stream_end */
static int stream_failure(const sl_sizing_stream_t *a, sl_diag_t *diag)
{
    if (a->status == SL_OK)
        return SL_OK;
    const char *name = a->s->bearing->name;
    if (a->what == a->refusal) /* the bearing's rule refused a sample: its own words */
        return sl_diag_set(diag, a->status, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': %s", name,
                           a->cy->name, a->refusal);
    return sl_diag_set(diag, a->status, a->dc->path, 0, "sizing of bearing '%s': %s failed in cycle '%s': %s",
                       name, a->what ? a->what : "the count", a->cy->name, sl_strerror(a->status));
}

int sl_sizing_stream_pause(sl_sizing_stream_t *a, sl_diag_t *diag)
{
    feed_q1(a);
    if (a->s->bearing->has_bolts && a->cs->in_duty && sl_damage_count_pause(&a->bolts) != SL_OK && a->status == SL_OK) {
        a->status = a->bolts.status;
        a->what = "the fatigue of the bolts (rainflow count of the bolt stress)";
    }
    if (a->s->bearing->bolts2.present && a->cs->in_duty && sl_damage_count_pause(&a->bolts2) != SL_OK &&
        a->status == SL_OK) {
        a->status = a->bolts2.status;
        a->what = "the fatigue of the second circle's bolts (rainflow count of the bolt stress)";
    }
    sl_raceway_stream_pause(a->raceway); /* the bucketed pass's held-back buckets */
    if (a->status == SL_OK && a->raceway && a->raceway->status != SL_OK) /* a solve failed: as the cycle's end says */
        return sl_diag_set(diag, a->raceway->status, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': %s",
                           a->s->bearing->name, a->cy->name, a->raceway->message);
    if (a->status == SL_OK && a->roller && a->roller->status != SL_OK)
        return sl_diag_set(diag, a->roller->status, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': %s",
                           a->s->bearing->name, a->cy->name, a->roller->message);
    return stream_failure(a, diag);
}

/* the picks of a bucket: dst (earlier samples) followed by src, as one stream would keep them */
static void film_picks_join(sl_film_pick_t *dst, int *n_dst, const sl_film_pick_t *src, int n_src)
{
    if (n_src == 0)
        return;
    if (*n_dst == 0) {
        memcpy(dst, src, 6 * sizeof *dst);
        *n_dst = n_src;
        return;
    }
    if (fabs(src[0].qd1) < fabs(dst[0].qd1)) dst[0] = src[0];
    if (fabs(src[1].qd1) > fabs(dst[1].qd1)) dst[1] = src[1];
    if (src[2].q < dst[2].q) dst[2] = src[2];
    if (src[3].q > dst[3].q) dst[3] = src[3];
    dst[5] = src[5]; /* the last; [4] stays the first */
}

/* the film bucket the two pieces share, evaluated once it is whole; b's open bucket goes on */
static void film_join(sl_sizing_stream_t *a, const sl_sizing_stream_t *b)
{
    if (a->cs->film.per_bucket == 1)
        return;
    if (b->film_head_open) { /* b lies inside the bucket a is filling */
        film_picks_join(a->film_pick, &a->film_picks, b->film_pick, b->film_picks);
        return;
    }
    film_picks_join(a->film_pick, &a->film_picks, b->film_head, b->film_head_picks);
    film_flush(a);
    memcpy(a->film_pick, b->film_pick, sizeof a->film_pick);
    a->film_picks = b->film_picks;
}

/* the extremes and counts of b's cycle record after a's: b's where strictly beyond a's (the
 * first of equal extremes is kept, as one stream keeps it) */
static void record_join(sl_cycle_sizing_t *cs, const sl_cycle_sizing_t *bs)
{
    if (bs->static_safety < cs->static_safety) {
        cs->static_ref_fa = bs->static_ref_fa;
        cs->static_ref_m = bs->static_ref_m;
        cs->static_safety = bs->static_safety;
        cs->static_sample = bs->static_sample;
        cs->static_phase = bs->static_phase;
        cs->static_time = bs->static_time;
        cs->static_m = bs->static_m;
        cs->static_fa = bs->static_fa;
        cs->static_fr = bs->static_fr;
    }
    if (bs->rule_share > cs->rule_share) {
        cs->rule_share = bs->rule_share;
        cs->rule_sample = bs->rule_sample;
        cs->rule_phase = bs->rule_phase;
        cs->rule_time = bs->rule_time;
        cs->rule_fa = bs->rule_fa;
        cs->rule_fr = bs->rule_fr;
        cs->rule_m = bs->rule_m;
    }
    cs->outside_rule_samples += bs->outside_rule_samples;
    if (cs->lift_off_samples == 0 && bs->lift_off_samples > 0) {
        cs->lift_off_time = bs->lift_off_time;
        cs->lift_off_phase = bs->lift_off_phase;
    }
    cs->lift_off_samples += bs->lift_off_samples;
    cs->torque_unknown |= bs->torque_unknown;
    cs->reversed_samples += bs->reversed_samples;
    if (bs->torque_max > cs->torque_max) {
        cs->torque_max = bs->torque_max;
        cs->torque_time = bs->torque_time;
        cs->torque_phase = bs->torque_phase;
        cs->torque_sample = bs->torque_sample;
    }
    if (bs->ball_load_turning > cs->ball_load_turning) {
        cs->ball_load_turning = bs->ball_load_turning;
        cs->load_temperature = bs->load_temperature;
    }
    if (bs->bolt_force_max > cs->bolt_force_max) {
        cs->bolt_force_max = bs->bolt_force_max;
        cs->bolt_sample = bs->bolt_sample;
        cs->bolt_phase = bs->bolt_phase;
        cs->bolt_time = bs->bolt_time;
        cs->bolt_fa = bs->bolt_fa;
        cs->bolt_fr = bs->bolt_fr;
        cs->bolt_m = bs->bolt_m;
    }
    if (bs->bolt_force_min < cs->bolt_force_min)
        cs->bolt_force_min = bs->bolt_force_min;
    if (bs->bolt2_force_max > cs->bolt2_force_max) {
        cs->bolt2_force_max = bs->bolt2_force_max;
        cs->bolt2_sample = bs->bolt2_sample;
        cs->bolt2_phase = bs->bolt2_phase;
        cs->bolt2_time = bs->bolt2_time;
        cs->bolt2_fa = bs->bolt2_fa;
        cs->bolt2_fr = bs->bolt2_fr;
        cs->bolt2_m = bs->bolt2_m;
    }
    if (bs->bolt2_force_min < cs->bolt2_force_min)
        cs->bolt2_force_min = bs->bolt2_force_min;
    if (bs->fr_max > cs->fr_max)
        cs->fr_max = bs->fr_max;
    if (bs->bolt_curve_safety < cs->bolt_curve_safety) {
        cs->bolt_curve_safety = bs->bolt_curve_safety;
        cs->bolt_curve_sample = bs->bolt_curve_sample;
        cs->bolt_curve_phase = bs->bolt_curve_phase;
        cs->bolt_curve_time = bs->bolt_curve_time;
    }
}

int sl_sizing_stream_join(sl_sizing_stream_t *a, sl_sizing_stream_t *b, sl_diag_t *diag)
{
    sl_cycle_sizing_t *cs = a->cs;
    const sl_dutycycle_t *dc = a->dc;
    if (dc->has_lubricant) {
        sl_trace_join(&cs->film, &b->cs->film, b->k0);
        film_join(a, b);
    }
    if (a->status == SL_OK && b->status != SL_OK) {
        a->status = b->status;
        a->what = b->what == b->refusal ? a->refusal : b->what;
        if (b->what == b->refusal)
            memcpy(a->refusal, b->refusal, sizeof a->refusal);
    }
    if (cs->in_duty && a->status == SL_OK) {
        feed_q1(a);
        if (b->k > 0 && a->k > 0) { /* the step across the join */
            lubricant_phase(a, b->first.info.phase);
            rolling_step(a, &b->first, b->first_load, b->first_q1, b->first_qd1);
            if (a->s->bearing->has_gear)
                gear_step(a, b->first_ft, b->first.info.t);
        }
        for (size_t l = 0; l < SL_GEAR_LEVELS; l++)
            sl_xsum_merge(&a->gear_time[l], &b->gear_time[l]);
        a->gear_up += b->gear_up;
        sl_xsum_merge(&a->sum_p, &b->sum_p);
        sl_xsum_merge(&a->sum_theta, &b->sum_theta);
        sl_xsum_merge(&a->slewing_time, &b->slewing_time);
        sl_xsum_merge(&a->viscosity_rolling, &b->viscosity_rolling);
        sl_xsum_merge(&a->service_damage, &b->service_damage);
        sl_xsum_merge(&a->osc_sum_range, &b->osc_sum_range);
        record_join(cs, b->cs);
        if (a->raceway && b->raceway)
            sl_raceway_stream_join(a->raceway, b->raceway);
        if (a->roller && b->roller)
            sl_roller_stream_join(a->roller, b->roller);
        a->osc_total += b->osc_total;
        a->osc_small += b->osc_small;
        a->osc_full += b->osc_full;
        if (b->osc_largest > a->osc_largest)
            a->osc_largest = b->osc_largest;
        if (b->k > 0) {
            a->prev_ft = b->prev_ft;
            a->prev_load = b->prev_load;
            a->prev_q1 = b->prev_q1;
            a->prev_qd1 = b->prev_qd1;
            a->prev_t = b->prev_t;
        }
        int st = rainflow_join(a->q1, b->q1, b->k0 + b->k);
        if (st != SL_OK && a->status == SL_OK) {
            a->status = st;
            a->what = "the rainflow count of the slewing angle";
        }
        if (a->s->bearing->has_bolts && sl_damage_count_join(&a->bolts, &b->bolts) != SL_OK && a->status == SL_OK) {
            a->status = a->bolts.status;
            a->what = "the fatigue of the bolts (rainflow count of the bolt stress)";
        }
        if (a->s->bearing->bolts2.present && sl_damage_count_join(&a->bolts2, &b->bolts2) != SL_OK &&
            a->status == SL_OK) {
            a->status = a->bolts2.status;
            a->what = "the fatigue of the second circle's bolts (rainflow count of the bolt stress)";
        }
    }
    a->k += b->k;
    lubricant_phase(a, b->phase);
    sl_sizing_stream_abort(b);
    return stream_failure(a, diag);
}

void sl_sizing_stream_abort(sl_sizing_stream_t *a)
{
    sl_rainflow_free(a->q1);
    a->q1 = NULL;
    sl_damage_count_abort(&a->bolts);
    sl_damage_count_abort(&a->bolts2);
    if (a->bolt_flex)
        sl_flexible_fatigue_close(a->s, a->bolt_flex);
    free(a->bolt_flex);
    a->bolt_flex = NULL;
    sl_raceway_stream_free(a->raceway);
    a->raceway = NULL;
    sl_roller_stream_free(a->roller);
    a->roller = NULL;
}

void sl_sizing_history_sample(const sl_ringload_history_t *h, size_t k, double *q, double *qd,
                              double *qdd, double *joint_force, sl_ringload_sample_t *x)
{
    for (size_t j = 0; j < h->n_joints; j++) {
        q[j] = h->q[j * h->n + k];
        qd[j] = h->qd[j * h->n + k];
        qdd[j] = h->qdd[j * h->n + k];
        joint_force[j] = h->joint_force[j * h->n + k];
    }
    *x = (sl_ringload_sample_t){.index = k, .info = {.t = h->t[k], .phase = h->phase[k], .fw = h->fw[k]},
                                .q = q, .qd = qd, .qdd = qdd, .joint_force = joint_force,
                                .fa = h->fa[k], .fr = h->fr[k], .m = h->m[k]};
    for (int r = 0; r < 5; r++)
        x->lambda[r] = h->lambda[r][k];
}

/* kappa, e_C and a_ISO over the duty; a_ISO enters the life unless the film is boundary */
static void lube_figures(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    sl_lube_sizing_t *lu = &s->lube;
    const sl_bearing_t *b = s->bearing;
    if (!dc->has_lubricant) {
        s->a_iso = 1.0;
        note(s, "%s", "a_ISO = 1: no <lubricant> given; the life is the basic rating life with a1 only");
        return;
    }
    const sl_lubricant_t *l = &dc->lubricant;
    int ball = sl_bearing_is_ball(b->type);
    double rev_h = 0.0, slew_h = 0.0, q_max = 0.0, t_q = l->temperature, nu_roll = 0.0, roll = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        double w = cycles_per_hour(dc, c);
        rev_h += w * s->cycle[c].revolutions;
        slew_h += w * s->cycle[c].slewing_time / 3600.0;
        nu_roll += w * s->cycle[c].viscosity_rolling;
        roll += w * s->cycle[c].rolling_angle;
        if (w > 0.0 && s->cycle[c].ball_load_turning > q_max) {
            q_max = s->cycle[c].ball_load_turning;
            t_q = s->cycle[c].load_temperature;
        }
    }
    lu->present = 1;
    lu->n_effective = slew_h > 0.0 ? rev_h / slew_h / 60.0 : 0.0; /* r/min while turning */
    lu->nu = roll > 0.0 ? nu_roll / roll : sl_lube_viscosity(l, l->temperature); /* rolling-weighted */
    lu->nu1 = sl_lube_rated_viscosity(lu->n_effective, b->pitch_diameter * 1e3);
    lu->kappa = isfinite(lu->nu1) ? lu->nu / lu->nu1 : 0.0;
    lu->boundary = lu->kappa < 0.1;
    lu->ec = sl_lube_ec(l, lu->kappa, b->pitch_diameter * 1e3);
    /* the film at the effective speed under the largest ball load while the ring turns */
    sl_film_t film = {0.0, 0.0, 0.0};
    lu->has_film = b->has_geometry && lu->n_effective > 0.0;
    if (lu->has_film)
    {
        sl_lubricant_t lt = *l;
        lt.temperature = t_q;
        film = element_film(&lt, b, q_max, entrainment_speed(b, lu->n_effective * 2.0 * SL_PI / 60.0));
    }
    if (b->has_geometry && !sl_bearing_is_ball(b->type))
        note(s, "%s", "roller film: the Dowson-Toyoda central film stands for h_min (no sourced minimum-film "
                      "formula for line contact [U])");
    lu->ball_load = q_max;
    lu->h_min = film.h_min;
    lu->lambda_min = film.lambda;
    double divisor = l->thrust_a_iso ? (ball ? 3.0 : 2.5) : 1.0; /* thrust form of ISO 281 [S] */
    lu->x_divisor = divisor;
    lu->x = s->equivalent_load > 0.0 ? lu->ec * s->ratings.cu / (divisor * s->equivalent_load) : 0.0;
    lu->kappa_clamped = sl_lube_kappa_clamp(lu->kappa);
    lu->a_iso_at_kappa = sl_lube_a_iso(ball, lu->kappa, lu->x, l->a_iso_cap);
    lu->relubrication_hours = sl_lube_relubrication_hours(l, ball, lu->relubrication_basis,
                                                          sizeof lu->relubrication_basis);
    lu->grease_per_interval = b->free_volume > 0.0 ? l->refill_fraction * b->free_volume : 0.0;
    static const double xs[SL_LUBE_CURVE_X] = {0.01, 0.05, 0.2, 1.0};
    for (int k = 0; k < SL_LUBE_CURVE_T; k++) {
        lu->curve_t[k] = 10.0 + 2.5 * k;
        lu->curve_nu[k] = sl_lube_viscosity(l, lu->curve_t[k]); /* ASTM D341 */
    }
    for (int j = 0; j < SL_LUBE_CURVE_X; j++)
        lu->curve_x[j] = xs[j];
    for (int i = 0; i < SL_LUBE_CURVE_KAPPA; i++) {
        lu->curve_kappa[i] = 0.1 + 3.9 * i / 79.0;
        for (int j = 0; j < SL_LUBE_CURVE_X; j++)
            lu->curve_a_iso[j][i] = sl_lube_a_iso(ball, lu->curve_kappa[i], xs[j], l->a_iso_cap); /* ISO 281 */
    }
    if (lu->boundary) { /* ISO 281 9.3.3.4 stops at kappa = 0.1: worse lubrication never lasts longer */
        s->a_iso = fmin(lu->a_iso_at_kappa, 1.0);
        note(s, "%s", "kappa < 0.1 (boundary lubrication, slow slewing): outside ISO 281; a_ISO is taken at "
                      "kappa = 0.1 and never above 1 (conservative)");
    } else {
        s->a_iso = lu->a_iso_at_kappa;
    }
}

/* the life exponent in words: 3 (balls) or 10/3 (rollers), ISO 281 */
static const char *exponent_text(const sl_bearing_t *b)
{
    return sl_bearing_is_ball(b->type) ? "3" : "10/3";
}

/* the message of an inner failure, copied out of diag before diag is rewritten with it */
static const char *inner_message(const sl_diag_t *diag, char *buf, size_t size)
{
    snprintf(buf, size, "%.200s", diag ? diag->message : ""); /* the caller prints 200 at most */
    return buf;
}

/* the spectra of the duty: revolutions per hour and the integral P^p of their rows (the DG03
 * dynamic load); and their service-life damage per hour */
static int spectra_life(const sl_dutycycle_t *dc, sl_sizing_t *s, double *rev_h, double *sum, double *service_h,
                        sl_diag_t *diag)
{
    char why[256]; /* an inner failure's message (inner_message) */
    const sl_bearing_t *b = s->bearing;
    double p = s->ratings.life_exponent;
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1 || use->spectrum >= dc->n_spectra)
            continue; /* a cycle's use (dutycycle.h: a spectrum's has no cycle) */
        const sl_spectrum_t *sp = &dc->spectrum[use->spectrum];
        for (size_t r = 0; r < sp->n_rows; r++) {
            const sl_spectrum_row_t *row = &sp->row[r];
            double w = use->share * row->revolutions_per_hour; /* revolutions per operating hour */
            *rev_h += w;
            *sum += w * pow(sl_bearing_dynamic_load(b, row->fa, row->fr, row->m), p);
            if (dc->duty.life_basis != SL_LIFE_SERVICE_CURVE ||
                (rule_has_fr_limit(s) && !sl_bearing_rule_covers(&s->rule, row->fa, row->fr)))
                continue; /* outside the series' rule: no life is read (the series_rule check) */
            double life;
            int st = sl_bearing_service_revolutions(b, &s->rule, row->fa, row->fr, row->m, dc->duty.life_factor,
                                                    &life, diag);
            if (st != SL_OK)
                return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': spectrum '%s' row %zu: %.200s",
                                   b->name, sp->name, r + 1, inner_message(diag, why, sizeof why));
            *service_h += w / life;
        }
    }
    return SL_OK;
}

/* the life by the maker's service-life curve: Palmgren-Miner over the cycles and spectra */
static void service_life_check(const sl_dutycycle_t *dc, sl_sizing_t *s, double spectra_damage_h)
{
    double damage_h = spectra_damage_h;
    for (size_t c = 0; c < s->n_cycles; c++)
        damage_h += cycles_per_hour(dc, c) * s->cycle[c].service_damage;
    s->service_hours = damage_h > 0.0 ? 1.0 / damage_h : INFINITY;
    char basis[256];
    snprintf(basis, sizeof basis, "the maker's service-life curve (%.0f revolutions), each load times fL = %.3g on it, "
             "N (s / fL)^%s between curves [U], Palmgren-Miner over cycles and spectra; no a1, no a_ISO",
             s->bearing->service_revolutions, dc->duty.life_factor, exponent_text(s->bearing));
    sl_check_t *c = add_check(s, SL_CHECK_SERVICE_LIFE, "service life", s->service_hours, dc->duty.target_hours, "h",
                              isfinite(s->service_hours) ? dc->duty.target_hours / s->service_hours : 0.0, basis);
    if (c)
        snprintf(c->where, sizeof c->where, "%.0f rev/h", s->revolutions_per_hour);
}

/* DG03's oscillating life from theta_e = 180 deg: an oscillation then rolls a full revolution or
 * more, it is rotation, and the life is the rotating one (ISO 281: L10 = (C/P)^p, the kinematic
 * revolutions); the oscillation formula's Z^0.033 (ball) would give Z^0.099 (the exponent 3) times
 * more [the cap: issue 23; DG03's own range of validity unread, U] */
static void dg03_cap(sl_sizing_t *s, double rev_h, double theta_deg)
{
    double p = s->ratings.life_exponent;
    double rotating = 1e6 * pow(s->ratings.ca / s->equivalent_load, p) / rev_h; /* ISO 281: L10 = (C/P)^p */
    if (!(rotating < s->l10_hours))
        return;
    char text[200];
    snprintf(text, sizeof text, "theta_e %.0f deg >= 180 deg: the DG03 life %.4g h is capped at the rotating life "
             "%.4g h (kinematic revolutions; an oscillation of 180 deg or more is rotation)", theta_deg,
             s->l10_hours, rotating);
    s->l10_hours = rotating;
    s->dg03_capped = 1;
    note(s, "%s", text);
}

static int life_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    const sl_duty_t *duty = &dc->duty;
    double p = s->ratings.life_exponent, rev_h = 0.0, sum = 0.0, service_h = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++) { /* Palmgren-Miner over the cycles of the duty */
        double w = cycles_per_hour(dc, c) * s->cycle[c].revolutions;
        rev_h += w;
        sum += w * pow(s->cycle[c].equivalent_load, p);
    }
    int st = spectra_life(dc, s, &rev_h, &sum, &service_h, diag);
    if (st != SL_OK)
        return st;
    s->revolutions_per_hour = rev_h;
    s->equivalent_load = rev_h > 0.0 ? pow(sum / rev_h, 1.0 / p) : 0.0;
    s->a1 = sl_bearing_a1(duty->reliability);
    lube_figures(dc, s);
    for (size_t c = 0; c < s->n_cycles; c++) { /* each cycle alone, at its own rate */
        sl_cycle_sizing_t *cs = &s->cycle[c];
        double w = cycles_per_hour(dc, c), share = 0.0;
        for (size_t u = 0; u < duty->n_uses; u++)
            if (duty->use[u].cycle == c)
                share += duty->use[u].share;
        double rate = share > 0.0 ? w / share * cs->revolutions : 0.0; /* revolutions per hour of this cycle */
        cs->l10_hours = rate > 0.0 && cs->equivalent_load > 0.0
                            ? 1e6 * pow(s->ratings.ca / cs->equivalent_load, p) / rate : INFINITY;
    }
    double osc_h = 0.0, theta_sum = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        double w = cycles_per_hour(dc, c) * s->cycle[c].oscillations;
        osc_h += w;
        theta_sum += w * s->cycle[c].mean_oscillation;
    }
    s->oscillations_per_hour = osc_h;
    s->mean_oscillation = osc_h > 0.0 ? theta_sum / osc_h : 0.0;
    if (duty->dg03_oscillations && osc_h > 0.0 && s->equivalent_load > 0.0 && s->mean_oscillation > 0.0) {
        /* NREL DG03 as implemented by frasere [S]: Ca,osc = Ca (180/theta_e)^(3/10) Z^0.033 (ball),
         * Ca (180/theta_e)^(2/9) Z^0.028 (roller); L10 in millions of oscillations */
        int ball = sl_bearing_is_ball(s->bearing->type);
        double z = s->bearing->elements_per_row; /* required with the option (sl_sizing_begin) */
        double theta_deg = s->mean_oscillation * 180.0 / SL_PI;
        double ca_osc = s->ratings.ca * (ball ? pow(180.0 / theta_deg, 0.3) * pow(z, 0.033)
                                              : pow(180.0 / theta_deg, 2.0 / 9.0) * pow(z, 0.028));
        s->l10_hours = 1e6 * pow(ca_osc / s->equivalent_load, p) / osc_h;
        note(s, "%s", "DG03 capacity correction (option): theta_e = the mean rainflow range of q1, end to end "
                      "(twice the amplitude), as MESYS reads Harris et al. 2009 [V: MESYS; DG03 unread]; as an "
                      "amplitude the life would be about 1.87 times longer");
        if (theta_deg >= 180.0 && rev_h > 0.0)
            dg03_cap(s, rev_h, theta_deg);
    } else if (rev_h > 0.0 && s->equivalent_load > 0.0) {
        double l10_rev = 1e6 * pow(s->ratings.ca / s->equivalent_load, p); /* ISO 281: L10 = (C/P)^p */
        s->l10_hours = l10_rev / rev_h;
    } else {
        s->l10_hours = INFINITY;
        note(s, "%s", "the ring does not turn in this duty: no rolling, the rating life does not apply");
    }
    int iso = duty->life_basis == SL_LIFE_ISO281; /* a_ISO only when chosen */
    s->a_iso_in_life = iso && dc->has_lubricant; /* without a lubricant a_ISO is 1: nothing enters */
    s->lnm_hours = s->a1 * (iso ? s->a_iso : 1.0) * s->l10_hours;
    /* ISO 281's names: L_n for the failure probability n = 100 - R (L10 at 90 %), m when modified by a_ISO */
    snprintf(s->rating_label, sizeof s->rating_label, "L%.3g%s", 100.0 - duty->reliability, s->a_iso_in_life ? "m" : "");
    char basis[256];
    int osc = duty->dg03_oscillations && !s->dg03_capped; /* the life in oscillations (DG03) or revolutions */
    const char *rule = !duty->dg03_oscillations ? "kinematic rule"
                       : s->dg03_capped        ? "DG03 option capped at the rotating life (theta_e >= 180 deg)"
                                               : "DG03 capacity correction";
    if (iso)
        snprintf(basis, sizeof basis, "%s = a1 a_ISO 10^6 (Ca/Pe)^%s / %s (a1 %.3g, a_ISO %.3g); Pe: DG03, "
                 "rolling-weighted; %s", s->rating_label, exponent_text(s->bearing), osc ? "oscillations per h" : "rev per h",
                 s->a1, s->a_iso, rule);
    else
        snprintf(basis, sizeof basis, "%s = a1 10^6 (Ca/Pe)^%s / %s (a1 %.3g; no a_ISO: the makers' rating "
                 "life); Pe: DG03, rolling-weighted; %s", s->rating_label, exponent_text(s->bearing),
                 osc ? "oscillations per h" : "rev per h", s->a1, rule);
    s->verdict_hours = s->lnm_hours;
    snprintf(s->verdict_label, sizeof s->verdict_label, "%s", s->rating_label);
    if (duty->life_basis == SL_LIFE_SERVICE_CURVE) { /* the maker's curve decides; L10 stays in the figures */
        service_life_check(dc, s, service_h);
        s->verdict_hours = s->service_hours;
        snprintf(s->verdict_label, sizeof s->verdict_label, "service life");
        return SL_OK;
    }
    sl_check_t *c = add_check(s, SL_CHECK_RATING_LIFE, "rating life", s->lnm_hours, duty->target_hours, "h",
                              isfinite(s->lnm_hours) ? duty->target_hours / s->lnm_hours : 0.0, basis);
    if (c)
        snprintf(c->where, sizeof c->where, "%.0f rev/h, Pe = %.1f kN", rev_h, s->equivalent_load * 1e-3);
    return SL_OK;
}

static int sizing_begin(const sl_dutycycle_t *dc, const sl_bearing_t *b, int study, int defer_raceway,
                        sl_sizing_t *s, sl_diag_t *diag)
{
    memset(s, 0, sizeof *s);
    s->bearing = b;
    s->pass = 1;
    s->study = study;
    s->raceway_deferred = defer_raceway && b->has_raceway;
    if (!dc->duty.present)
        return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "sizing needs a <duty> profile");
    int st = sl_bearing_ratings(b, &s->ratings, diag);
    if (st != SL_OK)
        return st;
    s->n_cycles = dc->n_cycles;
    s->cycle = calloc(dc->n_cycles ? dc->n_cycles : 1, sizeof *s->cycle);
    if (!s->cycle)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing: out of memory");
    s->static_on_curve = b->n_curve >= 2;
    if (b->has_gear) { /* the levels of the tooth force collective, in forces and in the drive's torque */
        sl_bearing_gear_levels(b->gear_ft_normal, b->gear_ft_maximum, s->gear_edge_force);
        for (size_t l = 0; l <= SL_GEAR_LEVELS; l++)
            s->gear_edge_torque[l] = 0.5 * s->gear_edge_force[l] * b->gear_diameter * b->gear_pinions; /* T = Ft d0 n / 2 */
    }
    s->critical_angle = sl_bearing_critical_angle(b);
    if ((b->n_curve >= 2 || b->n_service_curve >= 2) && (st = sl_bearing_rule_for(b, &s->rule, diag)) != SL_OK)
        return st;
    st = sl_bearing_check_life_method(b, dc->duty.dg03_oscillations, dc->duty.life_basis == SL_LIFE_SERVICE_CURVE, diag);
    if (st != SL_OK)
        sl_diag_default_file(diag, dc->path);
    if (st == SL_OK && b->has_raceway && !s->raceway_deferred) /* the load distribution (raceway_pass.h) */
        st = sl_raceway_pass_begin(dc, s, diag);
    if (st == SL_OK && b->has_roller_raceway) /* the roller slices (roller_pass.h), a study's variant too */
        st = sl_roller_pass_begin(dc, s, diag);
    return st;
}

int sl_sizing_begin(const sl_dutycycle_t *dc, const sl_bearing_t *b, sl_sizing_t *s, sl_diag_t *diag)
{
    return sizing_begin(dc, b, 0, 0, s, diag);
}

int sl_sizing_begin_study(const sl_dutycycle_t *dc, const sl_bearing_t *b, int defer_raceway, sl_sizing_t *s,
                          sl_diag_t *diag)
{
    return sizing_begin(dc, b, 1, defer_raceway, s, diag);
}

int sl_sizing_check_replaced_by_raceway(const sl_check_t *c)
{
    return strcmp(c->id, SL_CHECK_STATIC_SAFETY) == 0 || strcmp(c->id, SL_CHECK_LOADCASE_STATIC) == 0;
}

double sl_sizing_verdict_static_safety(const sl_sizing_t *s)
{
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, SL_CHECK_RACEWAY_PRESSURE) == 0)
            return s->check[k].value;
    return s->raceway_deferred ? NAN : s->static_safety;
}

int sl_sizing_precedes(const sl_sizing_t *a, size_t index_a, const sl_sizing_t *b, size_t index_b)
{
    double da = a->bearing->pitch_diameter, db = b->bearing->pitch_diameter;
    if (da != db)
        return da < db;
    if (a->ratings.c0a != b->ratings.c0a)
        return a->ratings.c0a < b->ratings.c0a;
    return index_a < index_b;
}

/* a deferred candidate: whether it can pass once its distribution is known; undecided till then */
static void defer_verdict(sl_sizing_t *s)
{
    s->may_pass = 1;
    for (size_t k = 0; k < s->n_checks; k++)
        if (!s->check[k].pass && !s->check[k].not_verified && !sl_sizing_check_replaced_by_raceway(&s->check[k]))
            s->may_pass = 0;
    s->pass = 0;
}

/* the generic P0 of the bearing's type in words, from the type's row (bearing.h) */
static void generic_p0_basis(const sl_bearing_t *b, char *buf, size_t size)
{
    const sl_bearing_type_info_t *t = sl_bearing_type_info(b->type);
    if (t->p0_radial > 0.0)
        snprintf(buf, size, "C0a / P0, generic P0 = |Fa| + %.3g M/Dpw + %.3g Fr (%s)", t->p0_moment, t->p0_radial,
                 t->p0_source);
    else
        snprintf(buf, size, "C0a / P0, generic P0 = |Fa| + %.3g M/Dpw (%s)", t->p0_moment, t->p0_source);
}


/* the static check's rule in words: the maker's series and its combinations */
static void static_rule_basis(const sl_sizing_t *s, char *buf, size_t size)
{
    const sl_bearing_rule_t *r = &s->rule;
    int n = snprintf(buf, size, "the maker's static limiting load curve by the rule of series %s (%c, %s):", r->series,
                     r->tag, r->source);
    for (size_t k = 0; k < r->n && n > 0 && (size_t)n < size; k++)
        n += snprintf(buf + n, size - (size_t)n, "%s %s (%.4g |Fa| + %.4g Fr, %.4g M)", k ? "," : "", r->comb[k].name,
                      r->comb[k].fa, r->comb[k].fr, r->comb[k].m);
    if (n > 0 && (size_t)n < size)
        snprintf(buf + n, size - (size_t)n, "%s%s", r->n > 1 ? "; the more favourable counts" : "",
                 isfinite(r->fr_neglect) ? "; Fr up to 10 % of Fa neglected" : "");
}

/* a spectrum row's or a load case's Fr / |Fa| against the series' rule: its largest kept with
 * the source, and 1 when the rule does not cover it (RE-static: the maker's own calculation) */
static int state_outside_rule(sl_sizing_t *s, double fa, double fr, double m, const char *source)
{
    if (!rule_has_fr_limit(s))
        return 0;
    double share = sl_bearing_rule_fr_share(fa, fr);
    if (share > s->rule_share) {
        s->rule_share = share;
        s->rule_fa = fa;
        s->rule_fr = fr;
        s->rule_m = m;
        snprintf(s->rule_source, sizeof s->rule_source, "%s", source);
    }
    int outside = !sl_bearing_rule_covers(&s->rule, fa, fr);
    s->outside_rule_states += (size_t)outside;
    return outside;
}

/* the most loaded bolt of circle k at a working ring load: the flexible rings' (fb on for it) or the
 * rigid ring's 4 M / (n Db) - Fa / n */
static int circle_bolt_force(sl_sizing_t *s, sl_flexible_bolts_t *fb, int k, double fa, double fr, double m,
                             double factor, double *f, sl_diag_t *diag)
{
    sl_bearing_bolts_t c;
    sl_bearing_bolts_of(s->bearing, k, &c);
    *f = k ? sl_bearing_circle_bolt_force(&c, fa, m) : sl_bearing_bolt_force(s->bearing, fa, m);
    if (!fb || !fb->on[k])
        return SL_OK;
    if (fb->rows) /* a spectrum's row: the rigid ring's largest at the same loads, for the ratio */
        s->bolt_rigid_max[k] = fmax(s->bolt_rigid_max[k], *f);
    return sl_flexible_bolts_force(fb, s, k, fa, fr, m, factor, f, diag);
}

/* the rows of the duty's spectra enter the static check with the application factor */
static int spectra_static(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_flexible_bolts_t *fb, const sl_spectrum_t **gov,
                          size_t *gov_row, const sl_spectrum_t **bolt_gov, size_t *bolt_row,
                          const sl_spectrum_t **bolt2_gov, size_t *bolt2_row, sl_diag_t *diag)
{
    char why[256]; /* an inner failure's message (inner_message) */
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        if (dc->duty.use[u].cycle != (size_t)-1 || dc->duty.use[u].spectrum >= dc->n_spectra)
            continue; /* a cycle's use */
        const sl_spectrum_t *sp = &dc->spectrum[dc->duty.use[u].spectrum];
        for (size_t r = 0; r < sp->n_rows; r++) {
            sl_bearing_static_t out = {.safety = INFINITY};
            const sl_spectrum_row_t *row = &sp->row[r];
            char source[192];
            snprintf(source, sizeof source, "spectrum '%.63s', row %zu", sp->name, r + 1);
            int skip = state_outside_rule(s, row->fa, row->fr, row->m, source) && s->static_on_curve;
            if (!skip && sl_bearing_state_safety(s->bearing, &s->rule, s->ratings.c0a, row->fa, row->fr, row->m, &out,
                                                 diag) != SL_OK)
                return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "sizing of bearing '%s': spectrum '%s' row %zu: %.200s",
                                   s->bearing->name, sp->name, r + 1, inner_message(diag, why, sizeof why));
            if (out.safety < s->static_safety) {
                s->static_safety = out.safety;
                *gov = sp;
                *gov_row = r;
                s->static_ref_fa = out.fa_ref;
                s->static_ref_m = out.m_ref;
            }
            double f = -INFINITY, f2 = -INFINITY;
            double fs = dc->duty.application_factor;
            int sf = s->bearing->has_bolts ? circle_bolt_force(s, fb, 0, row->fa, row->fr, row->m, fs, &f, diag) : SL_OK;
            if (sf == SL_OK && s->bearing->bolts2.present)
                sf = circle_bolt_force(s, fb, 1, row->fa, row->fr, row->m, fs, &f2, diag);
            if (sf != SL_OK)
                return sl_diag_set(diag, sf, dc->path, 0, "sizing of bearing '%s': spectrum '%s' row %zu: the bolts on "
                                   "the flexible rings: %.200s", s->bearing->name, sp->name, r + 1,
                                   inner_message(diag, why, sizeof why));
            if (f > s->bolt_force_max) { /* a row governs the bolts: the check says which */
                s->bolt_force_max = f;
                *bolt_gov = sp;
                *bolt_row = r;
            }
            if (s->bearing->bolts2.present) {
                if (f2 > s->bolt2_force_max) {
                    s->bolt2_force_max = f2;
                    *bolt2_gov = sp;
                    *bolt2_row = r;
                }
            }
        }
    }
    return SL_OK;
}

/* each load case: its ring load (loadcase.h), the static safety by the bearing's method against
 * the case's own fstat, and the most loaded bolt (permissible force, or VDI 2230's working
 * stress at the case's load times fstat) */
static int loadcase_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_flexible_bolts_t *fb, size_t *reversed,
                           sl_diag_t *diag)
{
    char why[256]; /* an inner failure's message (inner_message) */
    const sl_bearing_t *b = s->bearing;
    for (size_t k = 0; k < dc->n_loadcases; k++) {
        const sl_loadcase_t *lc = &dc->loadcase[k];
        sl_loadcase_load_t l;
        sl_bearing_static_t out = {.safety = INFINITY};
        int st = sl_loadcase_ring_load(&dc->machine, lc, &l, diag);
        char name[112], basis[256];
        snprintf(name, sizeof name, "load case '%.63s'", lc->name);
        int outside = st == SL_OK && state_outside_rule(s, l.fa, l.fr, l.m, name) && s->static_on_curve;
        if (st == SL_OK && !outside)
            st = sl_bearing_state_safety(b, &s->rule, s->ratings.c0a, l.fa, l.fr, l.m, &out, diag);
        if (st != SL_OK)
            return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': load case '%s': %.200s", b->name,
                               lc->name, inner_message(diag, why, sizeof why));
        if (outside) { /* no safety on the maker's curve: the series_rule check says so */
            char text[256];
            snprintf(text, sizeof text, "load case '%.63s': Fr = %.4g kN above %.0f %% of |Fa| = %.4g kN: outside the "
                     "rule of series %s, its static safety needs the maker's calculation", lc->name, l.fr * 1e-3,
                     100.0 * s->rule.fr_neglect, fabs(l.fa) * 1e-3, s->rule.series);
            note(s, "%s", text);
        }
        snprintf(name, sizeof name, "static safety, load case '%.63s'", lc->name);
        if (s->static_on_curve)
            static_rule_basis(s, basis, sizeof basis);
        else
            snprintf(basis, sizeof basis, "C0a / P0 with the generic P0 of the type");
        sl_check_t *c = outside ? NULL : add_check(s, SL_CHECK_LOADCASE_STATIC, name, out.safety, lc->fstat, "",
                                                   lc->fstat / out.safety, basis);
        if (c) {
            snprintf(c->where, sizeof c->where, "load case '%.63s'%s%.80s", lc->name, lc->purpose[0] ? ": " : "",
                     lc->purpose);
            snprintf(c->source, sizeof c->source, "load case '%.63s'", lc->name);
            loads(c, l.fa, l.fr, l.m, lc->fstat);
            c->ref_fa = out.fa_ref; /* the case's reference load on the limit line, as for the cycles */
            c->ref_m = out.m_ref;
        }
        double f = 0.0, f2 = 0.0;
        st = b->has_bolts ? circle_bolt_force(s, fb, 0, l.fa, l.fr, l.m, lc->fstat, &f, diag) : SL_OK;
        if (st == SL_OK && b->bolts2.present)
            st = circle_bolt_force(s, fb, 1, l.fa, l.fr, l.m, lc->fstat, &f2, diag);
        if (st != SL_OK)
            return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': load case '%s': the bolts on the "
                               "flexible rings: %.200s", b->name, lc->name, inner_message(diag, why, sizeof why));
        f *= lc->fstat, f2 *= lc->fstat;
        if (k == 0 || f > s->loadcase_bolt_max)
            s->loadcase_bolt_max = f;
        if (k == 0 || f / lc->fstat > s->loadcase_bolt_work)
            s->loadcase_bolt_work = f / lc->fstat;
        if (fabs(l.fr) > s->loadcase_fr_max)
            s->loadcase_fr_max = fabs(l.fr);
        if (b->has_bolts && b->bolt_limit > 0.0) { /* the bolt's permissible force, as for the cycles */
            snprintf(name, sizeof name, "bolt force, load case '%.63s'", lc->name);
            c = add_check(s, SL_CHECK_LOADCASE_BOLT_FORCE, name, f, b->bolt_limit, "N", f / b->bolt_limit,
                          fb && fb->on[0] ? FLEXIBLE_BOLT_BASIS ", times the case's fstat"
                                          : "most loaded bolt of a rigid ring, 4 M / (n Db) - Fa / n, times the case's "
                                            "fstat");
            if (c) {
                snprintf(c->where, sizeof c->where, "load case '%.63s'", lc->name);
                snprintf(c->source, sizeof c->source, "load case '%.63s'", lc->name);
                loads(c, l.fa, l.fr, l.m, lc->fstat);
            }
        }
        if (b->bolts2.present) { /* the other ring's circle */
            circle_t cc;
            circle_init(b, 1, &cc);
            if (k == 0 || f2 > s->loadcase_bolt2_max)
                s->loadcase_bolt2_max = f2;
            if (k == 0 || f2 / lc->fstat > s->loadcase_bolt2_work)
                s->loadcase_bolt2_work = f2 / lc->fstat;
            if (cc.c.limit > 0.0) {
                snprintf(name, sizeof name, "bolt force, load case '%.63s'", lc->name);
                c = circle_check(s, &cc, SL_CHECK_LOADCASE_BOLT_FORCE, name, f2, cc.c.limit, "N", f2 / cc.c.limit,
                                 fb && fb->on[1] ? FLEXIBLE_BOLT_BASIS ", times the case's fstat"
                                                 : "most loaded bolt of a rigid ring, 4 M / (n Db) - Fa / n, times the "
                                                   "case's fstat");
                if (c) {
                    snprintf(c->where, sizeof c->where, "load case '%.63s'", lc->name);
                    snprintf(c->source, sizeof c->source, "load case '%.63s'", lc->name);
                    loads(c, l.fa, l.fr, l.m, lc->fstat);
                }
            }
        }
        if (l.lift_off)
            note(s, "load case '%.63s': Fa < 0, the upper carriage lifts off the ring (bearing and bolts hold it)",
                 lc->name);
        *reversed += side_unloaded(b, l.fa, l.m);
    }
    return SL_OK;
}

/* the series' Fr rule (RE-static: KD 320 and RD 700 neglect Fr up to 10 % of |Fa|; above it the
 * support angle counts and only the maker's own calculation can say): the largest Fr / |Fa| of
 * the cycles, spectra and load cases against the limit.  Above it the bearing is not verified:
 * it fails the verdict (never chosen) with the reason, and the other candidates are sized. */
static void series_rule_check(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    if (!rule_has_fr_limit(s))
        return;
    size_t worst = (size_t)-1, samples = 0;
    double share = s->rule_share;
    for (size_t c = 0; c < s->n_cycles; c++) {
        samples += s->cycle[c].in_duty ? s->cycle[c].outside_rule_samples : 0;
        if (s->cycle[c].in_duty && s->cycle[c].rule_share > share) {
            share = s->cycle[c].rule_share;
            worst = c;
        }
    }
    char basis[256];
    snprintf(basis, sizeof basis, "series %s (%c, %s): Fr up to %.0f %% of |Fa| neglected; above it the support angle "
             "counts: outside the rule, needs the maker's calculation", s->rule.series, s->rule.tag, s->rule.source,
             100.0 * s->rule.fr_neglect);
    double limit = s->rule.fr_neglect;
    sl_check_t *c = add_check(s, SL_CHECK_SERIES_RULE, "series rule (Fr / |Fa|)", share, limit, "", share / limit, basis);
    if (c && worst != (size_t)-1) {
        const sl_cycle_sizing_t *cs = &s->cycle[worst];
        where(c, dc, worst, cs->rule_phase, cs->rule_sample, cs->rule_time);
        loads(c, cs->rule_fa, cs->rule_fr, cs->rule_m, 1.0);
    } else if (c && share > 0.0) {
        snprintf(c->where, sizeof c->where, "%.159s", s->rule_source);
        snprintf(c->source, sizeof c->source, "%s", s->rule_source);
        loads(c, s->rule_fa, s->rule_fr, s->rule_m, 1.0);
    }
    if (samples == 0 && s->outside_rule_states == 0)
        return;
    s->outside_rule = 1;
    s->pass = 0; /* not verified is never a pass */
    char text[256];
    snprintf(text, sizeof text, "outside the rule of series %s: needs the maker's calculation (Fr above %.0f %% of "
             "|Fa| in %zu samples and %zu spectrum rows or load cases; no safety is read on the curve for them): not "
             "verified", s->rule.series, 100.0 * s->rule.fr_neglect, samples, s->outside_rule_states);
    note(s, "%s", text);
}

/* the working cycles' lift-off (Fa < 0), said with its first instant; and, once, where the
 * moment passes one side's load to the other contact pair (normal under a tilting moment, said
 * for the raceway's and the bolts' sake) */
static void lift_off_note(const sl_dutycycle_t *dc, sl_sizing_t *s, size_t reversed_cases)
{
    size_t reversed = 0, samples = 0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        const sl_cycle_sizing_t *cs = &s->cycle[c];
        if (!cs->in_duty)
            continue;
        reversed += cs->reversed_samples;
        samples += cs->samples;
        if (cs->lift_off_samples == 0)
            continue;
        char text[320];
        snprintf(text, sizeof text, "cycle '%.63s': Fa < 0 in %zu samples (the upper carriage lifts off the ring), "
                 "the first at %.63s, t = %.2f s", dc->cycle[c].name, cs->lift_off_samples,
                 dc->cycle[c].phase[cs->lift_off_phase].name, cs->lift_off_time);
        note(s, "%.255s", text);
    }
    if (reversed || reversed_cases) {
        char text[320];
        snprintf(text, sizeof text, "M > Fa Dpw / 4 in %zu of %zu samples and %zu of %zu load cases: on one side the "
                 "load passes to the other contact pair (a tilting-moment bearing; a rigid ring)", reversed, samples,
                 reversed_cases, dc->n_loadcases);
        note(s, "%.255s", text);
    }
}

/* VDI 2230 R10 and R11 (bolt.h) of the joint's result r, or "not verified" where data are missing */
/* a bolt check that cannot be made, with the unit its figures would have (the schema's per id) */
static void bolt_not_verified(sl_sizing_t *s, const circle_t *cc, const char *id, const char *name,
                              const char *needs, const char *unit)
{
    size_t n = s->n_checks;
    char cid[32], cname[112];
    snprintf(cid, sizeof cid, "%.23s%.7s", id, cc->suffix);
    snprintf(cname, sizeof cname, "%.12s%.99s", cc->label, name);
    sl_sizing_add_not_verified(s, cid, cname, needs);
    if (s->n_checks > n)
        snprintf(s->check[n].unit, sizeof s->check[n].unit, "%s", unit);
}

static void vdi_pressure_engagement(sl_sizing_t *s, const circle_t *cc, const sl_bolt_result_t *r)
{
    const sl_bolt_joint_t *j = &cc->c.vdi;
    char basis[256];
    double pg = j->tapped ? j->pressure_limit_head : fmin(j->pressure_limit_head, j->pressure_limit_nut);
    if (r->pressure_ratio > 0.0) {
        snprintf(basis, sizeof basis, "VDI 2230 R10 [S]: p = (FM,zul + Phi FA,max) / Ap,min, Ap,min = %.1f mm2 (%s), "
                 "against pG %.0f MPa under head %.0f%s", r->ap_min * 1e6, j->washer_diameter > 0.0 ? "washers" : "dW, dh",
                 pg * 1e-6, j->pressure_limit_head * 1e-6, j->tapped ? " (tapped: no nut)" : " and nut");
        if (!j->tapped) {
            size_t n = strlen(basis);
            snprintf(basis + n, sizeof basis - n, " %.0f MPa", j->pressure_limit_nut * 1e-6);
        }
        circle_check(s, cc, SL_CHECK_BOLT_SURFACE_PRESSURE, "bolt surface pressure (head and nut, VDI 2230)", r->p_max, pg,
                  "Pa", r->pressure_ratio, basis);
    } else
        bolt_not_verified(s, cc, SL_CHECK_BOLT_SURFACE_PRESSURE, "bolt surface pressure (head and nut, VDI 2230)",
                          "the limiting surface pressure pG of the parts (<vdi2230> pressure-limit-head)", "Pa");
    if (isfinite(r->engagement_ratio)) {
        snprintf(basis, sizeof basis, "VDI 2230 R11 [S]: the bolt breaks before a thread strips: m_eff,min %.2f mm "
                 "against %s %.2f mm", r->m_min * 1e3, j->tapped ? "the tapped engagement" : "the nut's height",
                 r->m_have * 1e3);
        circle_check(s, cc, SL_CHECK_BOLT_THREAD_ENGAGEMENT, "bolt thread engagement (VDI 2230)", r->m_min, r->m_have, "m",
                  r->engagement_ratio, basis);
    } else
        bolt_not_verified(s, cc, SL_CHECK_BOLT_THREAD_ENGAGEMENT, "bolt thread engagement (VDI 2230)", j->tapped
                          ? "the tapped hole's engagement length and the ring's tensile strength (<vdi2230> "
                            "engagement, internal-strength)"
                          : "the nut's width across flats and height (<vdi2230> nut-width, nut-height)", "m");
}

/* VDI 2230 R12: the transverse force per bolt from the largest Fr and the largest turning torque
 * (the slew drive's |Q1| and the raceway friction torque: all of it passes the joint of the gear's
 * ring, a bound for the other; with both rings bolted each circle carries all of it, T from the
 * drive through one joint, the bearing, the other joint), as F_Q = (Fr + 2 T / Db) / n with the
 * circle's own n and Db.  The loads are the working loads, without the application factor or a
 * load case's fstat: VDI 2230-1:2015 R12 puts the whole required safety in S_G (1.25 static, 1.8
 * alternating) on F_Qmax and F_KR,min = F_M,zul / alpha_A - (1 - Phi_en) F_A,max - F_Z at the
 * working F_A,max; fs on the loads as well would factor the safety twice (issue 23) */
static int vdi_slip(const sl_dutycycle_t *dc, sl_sizing_t *s, const circle_t *cc, sl_bolt_result_t *r, sl_diag_t *diag)
{
    const sl_bearing_t *b = s->bearing;
    const sl_bolt_joint_t *j = &cc->c.vdi;
    double fr = 0.0, t = 0.0;
    int unknown = 0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        const sl_cycle_sizing_t *cs = &s->cycle[c];
        if (!cs->in_duty)
            continue;
        fr = fmax(fr, cs->fr_max);
        t = fmax(t, cs->torque_max);
        unknown |= cs->torque_unknown;
    }
    for (size_t u = 0; u < dc->duty.n_uses; u++) { /* the spectra's rows (no torque known for them) */
        if (dc->duty.use[u].cycle != (size_t)-1 || dc->duty.use[u].spectrum >= dc->n_spectra)
            continue;
        const sl_spectrum_t *sp = &dc->spectrum[dc->duty.use[u].spectrum];
        for (size_t k = 0; k < sp->n_rows; k++)
            fr = fmax(fr, fabs(sp->row[k].fr));
    }
    fr = fmax(fr, s->loadcase_fr_max);
    *(cc->k ? &s->bolt2_fr : &s->bolt_fr) = fr;
    *(cc->k ? &s->bolt2_torque : &s->bolt_torque) = t; /* the turning torque passes through both joints */
    if (unknown) {
        bolt_not_verified(s, cc, SL_CHECK_BOLT_SLIP, "bolt slip (Fr and turning torque, VDI 2230)",
                          "the slew torque of every working cycle (a measured cycle without Q1)", "N");
        return SL_OK;
    }
    double fq = (fr + 2.0 * t / j->circle) / j->count;     /* per bolt, the bound |Fr/n| + 2 T/(n Db) */
    double fa_work = fmax(cc->k ? s->bolt2_force_max : s->bolt_force_max, 0.0);
    if (dc->n_loadcases)
        fa_work = fmax(fa_work, cc->k ? s->loadcase_bolt2_work : s->loadcase_bolt_work);
    sl_bolt_result_t w; /* F_KR,min at the working F_A,max (VDI 2230 R12) */
    int st = sl_bolt_check(j, 0.0, fa_work, &w, diag);
    if (st == SL_OK)
        st = sl_bolt_slip(j, fq, &w, diag);
    if (st != SL_OK)
        return st;
    r->fq = w.fq;
    r->fkq_required = w.fkq_required;
    r->slip_ratio = w.slip_ratio;
    char basis[256];
    snprintf(basis, sizeof basis, "VDI 2230 R12 [S]: working loads: F_Q = (Fr %.1f kN + 2 T %.1f kN m / Db) / n = "
             "%.2f kN, F_KQerf = F_Q / (q_F mu_T %.2f) = %.1f kN, S_G %.2g against F_KR,min %.1f kN at FA,max %.1f kN%s",
             fr * 1e-3, t * 1e-3, fq * 1e-3, j->mu_interface, w.fkq_required * 1e-3,
             j->slip_safety > 0.0 ? j->slip_safety : 1.8, w.fkr * 1e-3, fa_work * 1e-3,
             b->friction > 0.0 ? "" : " (T: Q1 alone, no friction=)");
    circle_check(s, cc, SL_CHECK_BOLT_SLIP, "bolt slip (Fr and turning torque, VDI 2230)", w.fkq_required *
              (j->slip_safety > 0.0 ? j->slip_safety : 1.8), w.fkr, "N", w.slip_ratio, basis);
    return SL_OK;
}

/* VDI 2230 Part 1 for the fixing bolts (bolt.h): the working stress and the residual clamp load
 * at the largest external load per bolt of the cycles, spectra and load cases (each times its
 * required safety), the endurance of the cycles' bolt load spectrum */
static int vdi_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, const circle_t *cc, sl_diag_t *diag)
{
    char why[256]; /* an inner failure's message (inner_message) */
    const sl_bearing_t *b = s->bearing;
    const sl_bolt_joint_t *j = &cc->c.vdi;
    double fmax_ = (cc->k ? s->bolt2_force_max : s->bolt_force_max) * dc->duty.application_factor, fmin = INFINITY;
    for (size_t c = 0; c < s->n_cycles; c++) {
        double f = cc->k ? s->cycle[c].bolt2_force_min : s->cycle[c].bolt_force_min;
        if (s->cycle[c].in_duty && f < fmin)
            fmin = f;
    }
    double lc_max = cc->k ? s->loadcase_bolt2_max : s->loadcase_bolt_max;
    if (dc->n_loadcases && lc_max > fmax_) /* loadcase_checks ran before */
        fmax_ = lc_max;
    if (!isfinite(fmin) || fmin > fmax_)
        fmin = 0.0;
    sl_bolt_result_t r;
    int st = sl_bolt_check(j, fmin > 0.0 ? fmin : 0.0, fmax_ > 0.0 ? fmax_ : 0.0, &r, diag);
    if (st != SL_OK)
        return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': VDI 2230: %.200s", b->name,
                           inner_message(diag, why, sizeof why));
    char basis[256];
    snprintf(basis, sizeof basis, "VDI 2230 R8 [S]: sigma_red = sqrt(sigma_z^2 + 3 (0.5 tau)^2) at FM,zul + Phi FA,max "
             "(FA,max %.1f kN: the largest bolt load times its required safety) against Rp0.2 %.0f MPa",
             fmax_ * 1e-3, r.rp02 * 1e-6);
    circle_check(s, cc, SL_CHECK_BOLT_WORKING_STRESS, "bolt working stress (VDI 2230)", r.sigma_red, r.rp02, "Pa",
              r.working_ratio, basis);
    snprintf(basis, sizeof basis, "VDI 2230 R5 [S]: F_KR = FM,min - (1 - Phi) FA,max - FZ = %.1f kN against "
             "FK,erf %.1f kN (FM,min = FM,zul / alphaA)%s", r.fkr * 1e-3, j->clamp_required * 1e-3,
             r.opens ? "; the joint opens" : "");
    double need = j->clamp_required, util = r.fkr > 0.0 ? need / r.fkr : INFINITY;
    circle_check(s, cc, SL_CHECK_BOLT_CLAMP_LOAD, "bolt residual clamp load (VDI 2230)", r.fkr, need, "N",
              need > 0.0 || r.fkr <= 0.0 ? util : 0.0, basis);
    snprintf(basis, sizeof basis, "VDI 2230 R9 [S]: the rainflow spectrum of Phi FA / As against sigma_ASV = %.1f MPa "
             "at 2e6 cycles, Palmgren-Miner over the target life%.90s", r.sigma_as * 1e-6,
             s->bolt_flexible[cc->k] ? FLEXIBLE_FATIGUE_BASIS : "");
    double damage = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++)
        damage += (cc->k ? s->cycle[c].vdi2_damage : s->cycle[c].vdi_damage) * cycles_per_hour(dc, c) * dc->duty.target_hours;
    circle_check(s, cc, SL_CHECK_BOLT_ENDURANCE, "bolt endurance (VDI 2230)", damage, 1.0, "", damage, basis);
    vdi_pressure_engagement(s, cc, &r);
    st = vdi_slip(dc, s, cc, &r, diag);
    if (cc->k) {
        s->has_bolt2_result = 1;
        s->bolt2 = r;
        s->bolt2_fa_max = fmax(fmax_, 0.0);
    } else {
        s->has_bolt_result = 1;
        s->bolt = r;
        s->bolt_fa_max = fmax(fmax_, 0.0);
    }
    return st;
}

/* the slew drive's torque collective over the target life: the cycles' time per level times
 * their rate, and the spectra's rows at the friction torque MR of their load while the ring
 * turns (no Q1 is known for a row: at rest or without friction= the row's torque is 0) */
static void gear_collective(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    double life = dc->duty.target_hours;
    s->has_gear_collective = 1;
    s->gear_force_working = s->gear_force_max;
    for (size_t c = 0; c < s->n_cycles; c++) {
        const sl_cycle_sizing_t *cs = &s->cycle[c];
        if (!cs->in_duty)
            continue;
        double rate = cycles_per_hour(dc, c);
        for (size_t l = 0; l < SL_GEAR_LEVELS; l++)
            s->gear_hours[l] += cs->gear_time[l] / 3600.0 * rate * life;
        s->gear_cycles_above_normal += cs->gear_excursions * rate * life;
    }
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1 || use->spectrum >= dc->n_spectra)
            continue;
        const sl_spectrum_t *sp = &dc->spectrum[use->spectrum];
        for (size_t r = 0; r < sp->n_rows; r++) {
            const sl_spectrum_row_t *row = &sp->row[r];
            double t = row->revolutions_per_hour > 0.0 && b->friction > 0.0
                           ? sl_bearing_friction_torque(b, row->fa, row->fr, row->m, b->friction) : 0.0;
            double ft = sl_bearing_tangential_force(t, b->gear_diameter, b->gear_pinions);
            s->gear_hours[sl_bearing_gear_level(s->gear_edge_force, ft)] += use->share * row->time_share * life;
            if (ft > s->gear_force_working)
                s->gear_force_working = ft;
            if (ft > b->gear_ft_normal && row->time_share > 0.0)
                s->gear_cycles_above_normal += 1.0; /* a row held above normal: one load cycle, its hours below */
        }
    }
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++) {
        s->gear_hours_total += s->gear_hours[l];
        if (l >= SL_GEAR_LEVEL_NORMAL)
            s->gear_hours_above_normal += s->gear_hours[l];
    }
}

/* the tooth force collective against the maker's normal force.  Rothe Erde / Liebherr
 * catalogues [U: the makers' gear pages were not readable here]: the normal tangential force
 * is carried for the whole life, the maximum is the occasional peak.  With the maker's
 * permitted load cycles above normal (gear@cycles-above-normal) the count over the life is
 * checked against them; without, none is permitted: the working peak against the normal. */
static sl_check_t *gear_normal_check(sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    char basis[256];
    double fn = b->gear_ft_normal, n = s->gear_cycles_above_normal;
    if (b->has_gear_cycles) {
        double np = b->gear_cycles_above_normal;
        snprintf(basis, sizeof basis, "load cycles above the normal %.1f kN per pinion (up-crossings) over the target "
                 "life, %.4g h of it, against the maker's permitted %.4g (the peak against the maximum)", fn * 1e-3,
                 s->gear_hours_above_normal, np);
        return add_check(s, SL_CHECK_GEAR_NORMAL, "gear load cycles above normal", n, np, "",
                         np > 0.0 ? n / np : (n > 0.0 ? INFINITY : 0.0), basis);
    }
    snprintf(basis, sizeof basis, "normal force: carried for the whole life; no permitted count above it given "
             "(gear@cycles-above-normal), so none: %.4g load cycles, %.4g h above normal over the target life",
             n, s->gear_hours_above_normal);
    return add_check(s, SL_CHECK_GEAR_NORMAL, "gear tangential force (normal)", s->gear_force_working, fn, "N",
                     s->gear_force_working / fn, basis);
}

/* the ring gear: the peak drive torque's tangential force per pinion against the maker's
 * maximum permissible force (bearing.h sl_bearing_gear_check) */
static void gear_check(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    size_t wc = 0;
    s->torque_max = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++)
        if (s->cycle[c].in_duty && s->cycle[c].torque_max > s->torque_max) {
            s->torque_max = s->cycle[c].torque_max;
            wc = c;
        }
    for (size_t c = 0; c < s->n_cycles; c++)
        if (s->cycle[c].in_duty && s->cycle[c].torque_unknown) {
            if (b->has_gear || b->friction > 0.0)
                note(s, "turning torque and gear check not computed: cycle '%s' is measured without the slew "
                     "torque Q1", dc->cycle[c].name);
            return;
        }
    s->has_turning_torque = b->friction > 0.0; /* every sample has Q1: the friction torque is added */
    if (b->friction > 0.0 && !b->has_gear && s->torque_max > 0.0)
        note(s, "%s", "turning torque computed (Q1 and the friction torque); no <gear> data: no gear check");
    if (!b->has_gear)
        return;
    if (!(b->friction > 0.0))
        note(s, "%s", "gear check without the bearing's friction torque (no friction= given): the slew torque Q1 alone");
    sl_bearing_gear_check_t g;
    sl_diag_t d;
    if (sl_bearing_gear_check(s->torque_max, b->gear_diameter, b->gear_pinions, b->gear_ft_normal, b->gear_ft_maximum,
                              &g, &d) != SL_OK)
        return;
    s->gear_force_max = g.ft;
    char basis[256];
    snprintf(basis, sizeof basis, "Ft = 2 T / (d0 n) with T = |Q1 +- MR| the slewing drive's peak torque (MR: Rothe "
             "Erde's friction torque, mu %.3g), against the maker's maximum %.1f kN per pinion (normal %.1f kN)",
             b->friction, b->gear_ft_maximum * 1e-3, b->gear_ft_normal * 1e-3);
    sl_check_t *c = add_check(s, SL_CHECK_GEAR_FORCE, "gear tangential force (peak)", g.ft, b->gear_ft_maximum, "N",
                              g.maximum_ratio, basis);
    if (c && s->torque_max > 0.0) {
        const sl_cycle_sizing_t *cs = &s->cycle[wc];
        where(c, dc, wc, cs->torque_phase, cs->torque_sample, cs->torque_time);
    }
    gear_collective(dc, s);
    c = gear_normal_check(s);
    if (c && s->torque_max > 0.0 && s->gear_force_working == s->gear_force_max) {
        const sl_cycle_sizing_t *cs = &s->cycle[wc];
        where(c, dc, wc, cs->torque_phase, cs->torque_sample, cs->torque_time);
    }
}

/* the smallest static safety over the static checks in the verdict, with its requirement (sizing.h) */
/* A raceway softer than the 58 HRC basis (issue 23): the static factor f_s = (HRC/58)^2 on C0a,
 * and f_s^(1/3) on the pressure limit, rests on no source readable here (NREL DG03's and MESYS's
 * surface_hardness formulas are images; MESYS gives f_s in HV, one form for ball, another for
 * roller bearings), so a static check that rests on it is not verified.  The capacity only falls
 * with the hardness, so a check that fails already at the 58 HRC basis (its safety / f_s: C0a/P0
 * and (p_lim/p_max)^3 are both proportional to f_s) fails for any softer raceway: it stays a fail
 * with that figure.  The maker's static curve is the maker's rating and is not touched. */
static void hardness_static(sl_sizing_t *s)
{
    double f = s->ratings.hardness_static;
    if (!(f < 1.0))
        return;
    for (size_t k = 0; k < s->n_checks; k++) {
        sl_check_t *c = &s->check[k];
        int on_c0a = !s->static_on_curve && (strcmp(c->id, SL_CHECK_STATIC_SAFETY) == 0 ||
                                             strcmp(c->id, SL_CHECK_LOADCASE_STATIC) == 0);
        if (c->cross_check || c->not_verified || !(on_c0a || strcmp(c->id, SL_CHECK_RACEWAY_PRESSURE) == 0))
            continue;
        double basis_value = c->value / f; /* the safety at the 58 HRC basis: an upper bound */
        char text[sizeof c->basis];
        if (basis_value < c->limit) {
            snprintf(text, sizeof text, "at the 58 HRC basis (a %.3g HRC raceway only lower; its static factor "
                     "unverified): %.160s", s->ratings.hardness_hrc, c->basis);
            snprintf(c->basis, sizeof c->basis, "%s", text);
            c->value = basis_value;
            c->utilisation = c->limit / basis_value;
            continue;
        }
        snprintf(text, sizeof text, "not verified: needs the maker's static rating (C0a or static limiting load "
                 "curve) for a %.3g HRC raceway: the static hardness factor below 58 HRC, (HRC/58)^2 = %.3f, is "
                 "unverified [U]; safety %.3g at the 58 HRC basis", s->ratings.hardness_hrc, f, basis_value);
        snprintf(c->basis, sizeof c->basis, "%s", text);
        c->value = c->limit = c->utilisation = NAN;
        c->pass = 0;
        c->not_verified = 1;
        s->n_not_verified++;
    }
    s->pass = !s->outside_rule;
    for (size_t k = 0; k < s->n_checks; k++)
        if (!s->check[k].cross_check && !s->check[k].not_verified && !s->check[k].pass)
            s->pass = 0;
}

static void static_min(sl_sizing_t *s)
{
    s->static_min = NAN;
    s->static_min_required = NAN;
    s->static_min_id[0] = s->static_min_name[0] = '\0';
    for (size_t k = 0; k < s->n_checks; k++) {
        const sl_check_t *c = &s->check[k];
        int is_static = strcmp(c->id, SL_CHECK_STATIC_SAFETY) == 0 || strcmp(c->id, SL_CHECK_LOADCASE_STATIC) == 0 ||
                        strcmp(c->id, SL_CHECK_RACEWAY_PRESSURE) == 0;
        if (!is_static || c->cross_check || c->not_verified || isnan(c->value))
            continue;
        if (s->raceway_deferred && sl_sizing_check_replaced_by_raceway(c))
            continue; /* the distribution decides: left out here */
        if (s->static_min_id[0] && !(c->value < s->static_min))
            continue;
        s->static_min = c->value;
        s->static_min_required = c->limit;
        snprintf(s->static_min_id, sizeof s->static_min_id, "%s", c->id);
        snprintf(s->static_min_name, sizeof s->static_min_name, "%s", c->name);
    }
}

/* the checks of bolt circle k (circle_t): the most loaded bolt against its permissible force, and
 * VDI 2230 (or the EN 1993-1-9 damage and VDI 2230 not verified without its data) */
static int circle_checks(const sl_dutycycle_t *dc, sl_sizing_t *s, int k, const sl_spectrum_t *bolt_sp, size_t bolt_row,
                         sl_diag_t *diag)
{
    circle_t cc;
    circle_init(s->bearing, k, &cc);
    double fmax_ = k ? s->bolt2_force_max : s->bolt_force_max;
    size_t worst = s->bolt_flexible[k] ? s->bolt_flexible_cycle[k] : 0;
    for (size_t i = 0; !s->bolt_flexible[k] && i < s->n_cycles; i++)
        if ((k ? s->cycle[i].bolt2_force_max : s->cycle[i].bolt_force_max) == fmax_)
            worst = i;
    const sl_cycle_sizing_t *cs = &s->cycle[worst];
    if (cc.c.limit > 0.0) {
        sl_check_t *c = circle_check(s, &cc, SL_CHECK_BOLT_FORCE, "bolt force", fmax_, cc.c.limit, "N",
                                     fmax_ / cc.c.limit, s->bolt_flexible[k] ? FLEXIBLE_BOLT_BASIS
                                                         : "most loaded bolt of a rigid ring: 4 M / (n Db) - Fa / n");
        if (c && bolt_sp) {
            const sl_spectrum_row_t *r = &bolt_sp->row[bolt_row];
            snprintf(c->where, sizeof c->where, "spectrum '%s', row %zu", bolt_sp->name, bolt_row + 1);
            snprintf(c->source, sizeof c->source, "spectrum '%s', row %zu", bolt_sp->name, bolt_row + 1);
            loads(c, r->fa, r->fr, r->m, 1.0);
        } else if (c && k) {
            where(c, dc, worst, cs->bolt2_phase, cs->bolt2_sample, cs->bolt2_time);
            loads(c, cs->bolt2_fa, cs->bolt2_fr, cs->bolt2_m, 1.0);
        } else if (c) {
            where(c, dc, worst, cs->bolt_phase, cs->bolt_sample, cs->bolt_time);
            loads(c, cs->bolt_fa, cs->bolt_fr, cs->bolt_m, 1.0);
        }
    }
    if (cc.c.has_vdi)
        return vdi_checks(dc, s, &cc, diag);
    const char *needs = cc.c.vdi_missing ? cc.c.vdi_missing : "the bolts' property class";
    bolt_not_verified(s, &cc, SL_CHECK_BOLT_WORKING_STRESS, "bolt working stress (VDI 2230)", needs, "Pa");
    bolt_not_verified(s, &cc, SL_CHECK_BOLT_CLAMP_LOAD, "bolt residual clamp load (VDI 2230)", needs, "N");
    bolt_not_verified(s, &cc, SL_CHECK_BOLT_SLIP, "bolt slip (Fr and turning torque, VDI 2230)", needs, "N");
    double life = k ? s->bolt2_damage_life : s->bolt_damage_life;
    char basis[256];
    snprintf(basis, sizeof basis, "Palmgren-Miner over the target life, EN 1993-1-9 category 50 (bolts in tension)%s",
             s->bolt_flexible[k] ? FLEXIBLE_FATIGUE_BASIS : "");
    circle_check(s, &cc, SL_CHECK_BOLT_FATIGUE_DAMAGE, "bolt fatigue damage", life, 1.0, "", life, basis);
    return SL_OK;
}

/* the static check's reference load carried along its ray to the limit line: the safety is the
 * factor along the load ray to the curve (the makers' static diagrams), so the point is the
 * reference load times safety / fs */
static void static_ray(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    for (size_t k = 0; k < s->n_checks; k++) {
        sl_check_t *c = &s->check[k];
        if (strcmp(c->id, SL_CHECK_STATIC_SAFETY) != 0 || !c->has_loads || !isfinite(s->static_safety))
            continue;
        double t = s->static_safety / dc->duty.application_factor;
        c->has_ray = 1;
        c->ray_fa = c->ref_fa * t;
        c->ray_m = c->ref_m * t;
    }
}

/* the flexible bolts: each cycle's bolt-governing sample solved on the flexible rings, the
 * largest into s->bolt_force_max (bolt2_force_max) in place of the rigid ring's */
static int cycles_flexible_bolts(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_flexible_bolts_t *fb, sl_diag_t *diag)
{
    char why[256];
    for (int k = 0; k < 2; k++) {
        s->bolt_flexible[k] = fb->on[k];
        s->bolt_rigid_max[k] = k ? s->bolt2_force_max : s->bolt_force_max;
        if (!fb->on[k])
            continue;
        double best = -INFINITY;
        for (size_t c = 0; c < s->n_cycles; c++) {
            const sl_cycle_sizing_t *cs = &s->cycle[c];
            if (!cs->in_duty || !isfinite(k ? cs->bolt2_force_max : cs->bolt_force_max))
                continue;
            double f;
            double fs = dc->duty.application_factor;
            int st = k ? sl_flexible_bolts_force(fb, s, k, cs->bolt2_fa, cs->bolt2_fr, cs->bolt2_m, fs, &f, diag)
                       : sl_flexible_bolts_force(fb, s, k, cs->bolt_fa, cs->bolt_fr, cs->bolt_m, fs, &f, diag);
            if (st != SL_OK)
                return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': cycle '%s': the bolts on the "
                                   "flexible rings: %.200s", s->bearing->name, dc->cycle[c].name,
                                   inner_message(diag, why, sizeof why));
            if (f > best) {
                best = f;
                s->bolt_flexible_cycle[k] = c;
            }
        }
        *(k ? &s->bolt2_force_max : &s->bolt_force_max) = best;
    }
    return SL_OK;
}

/* where circle k's mounting face lifts at the governing bolt load (ring.h sl_ring_lift_off): with
 * VDI 2230 data the opening force (FM,min - FZ) / (1 - Phi) of R5; the note says where */
static int flexible_lift_off(sl_sizing_t *s, const sl_flexible_bolts_t *fb, int k, sl_diag_t *diag)
{
    sl_bearing_bolts_t c;
    sl_bearing_bolts_of(s->bearing, k, &c);
    const char *ring = k ? s->bearing->bolts2.ring : s->bearing->bolt_ring;
    char text[256];
    if (!c.has_vdi || !(fb->top_factor[k] > 0.0)) {
        snprintf(text, sizeof text, "with this structure: the %.5s ring's face lift-off not verified (it needs the "
                 "bolts' preload: VDI 2230 data)", ring);
        note(s, "%s", text);
        return SL_OK;
    }
    sl_bolt_result_t r;
    int st = sl_bolt_check(&c.vdi, 0.0, 0.0, &r, diag);
    if (st != SL_OK)
        return st;
    double open = r.phi_clamp < 1.0 ? (r.fm_min - r.fz) / (1.0 - r.phi_clamp) : INFINITY; /* F_KR = 0, VDI 2230 R5 */
    sl_flexible_lift_t lift;
    st = sl_flexible_bolts_lift_off(fb, s, k, isfinite(open) ? open : 1e300, r.phi_clamp, &lift, diag);
    if (st != SL_OK)
        return st;
    s->bolt_lift_known[k] = 1;
    s->bolt_lift_arc[k] = lift.arc;
    s->bolt_lift_span[k] = lift.span;
    s->bolt_lift_centre[k] = lift.centre;
    s->bolt_lift_open[k] = open;
    s->bolt_lift_force[k] = lift.force;
    s->bolt_lift_force_linear[k] = lift.force_linear;
    s->bolt_lift_iterated[k] = lift.iterated;
    if (lift.arc > 0.0)
        snprintf(text, sizeof text, "with this structure: the %.5s ring's face lifts off over %.0f deg (longest run %.0f "
                 "deg, about %.0f deg from the pressed side) at the bolts' governing load x %.3g: bolt force up to %.4g kN "
                 "over the opening (FM,min - FZ)/(1 - Phi) %.4g kN", ring,
                 lift.arc * 180.0 / SL_PI, lift.span * 180.0 / SL_PI, lift.centre * 180.0 / SL_PI, fb->top_factor[k],
                 lift.force * 1e-3, open * 1e-3);
    else
        snprintf(text, sizeof text, "with this structure: the %.5s ring's face stays closed all round at the bolts' "
                 "governing load x %.3g: bolt force up to %.4g kN under the opening (FM,min - FZ)/(1 - Phi) %.4g kN", ring,
                 fb->top_factor[k], lift.force * 1e-3, open * 1e-3);
    note(s, "%s", text);
    if (lift.iterated) {
        snprintf(text, sizeof text, "with this structure: the %.5s ring's open face in compression only (ring.h "
                 "sl_ring_bolt_forces_open, %d passes, the open arc's bolts alone at Phi %.3g): the most loaded bolt %.4g "
                 "kN, the linear support's %.4g kN", ring, lift.iterations, r.phi_clamp, lift.force * 1e-3,
                 lift.force_linear * 1e-3);
        note(s, "%s", text);
    }
    return SL_OK;
}

/* the note of the flexible bolts: the largest force against the rigid ring's, and the face's lift-off */
static int flexible_bolts_note(sl_sizing_t *s, const sl_flexible_bolts_t *fb, sl_diag_t *diag)
{
    for (int k = 0; k < 2; k++) {
        if (!fb->on[k])
            continue;
        double f = k ? s->bolt2_force_max : s->bolt_force_max, r = s->bolt_rigid_max[k];
        char text[256];
        snprintf(text, sizeof text, "with this structure: the %s ring's bolts on the flexible ring (ring.h): the most "
                 "loaded %.4g kN, %.3g x the rigid ring's %.4g kN (%d orientations; the bolt fatigue on the flexible "
                 "rings too)", k ? s->bearing->bolts2.ring : s->bearing->bolt_ring, f * 1e-3, r > 0.0 ? f / r : 1.0,
                 r * 1e-3, fb->turns);
        note(s, "%s", text);
        int st = flexible_lift_off(s, fb, k, diag);
        if (st != SL_OK)
            return st;
    }
    return SL_OK;
}

int sl_sizing_finish(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    const sl_bearing_t *b = s->bearing;
    size_t reversed_cases = 0;
    s->static_safety = INFINITY;
    s->bolt_force_max = -INFINITY;
    s->bolt_damage_life = 0.0;
    s->bolt2_force_max = -INFINITY;
    s->bolt2_damage_life = 0.0;
    for (size_t c = 0; c < s->n_cycles; c++) {
        const sl_cycle_sizing_t *cs = &s->cycle[c];
        if (!cs->in_duty)
            continue;
        if (cs->static_safety < s->static_safety) {
            s->static_safety = cs->static_safety;
            s->static_cycle = c;
            s->static_sample = cs->static_sample;
        }
        if (b->has_bolts) {
            if (cs->bolt_force_max > s->bolt_force_max)
                s->bolt_force_max = cs->bolt_force_max;
            s->bolt_damage_life += cs->bolt_damage * cycles_per_hour(dc, c) * dc->duty.target_hours;
        }
        if (b->bolts2.present) {
            if (cs->bolt2_force_max > s->bolt2_force_max)
                s->bolt2_force_max = cs->bolt2_force_max;
            s->bolt2_damage_life += cs->bolt2_damage * cycles_per_hour(dc, c) * dc->duty.target_hours;
        }
    }

    double fs = dc->duty.application_factor;
    char basis[256];
    if (s->static_on_curve)
        static_rule_basis(s, basis, sizeof basis);
    else
        generic_p0_basis(b, basis, sizeof basis);
    if (s->static_on_curve) { /* the maker's curve divided by the application factor */
        for (size_t k = 0; k < b->n_curve; k++) {
            s->limit_m[k] = b->curve[k].m / fs;
            s->limit_fa[k] = b->curve[k].fa / fs;
        }
        s->n_limit = b->n_curve;
    } else { /* C0a / fs = Fa + k_M M / Dpw at Fr = 0, k_M of the type's row (bearing.h) */
        double k4 = sl_bearing_type_info(b->type)->p0_moment;
        s->limit_m[0] = 0.0;
        s->limit_fa[0] = s->ratings.c0a / fs;
        s->limit_m[1] = s->ratings.c0a / fs * b->pitch_diameter / k4;
        s->limit_fa[1] = 0.0;
        s->n_limit = 2;
    }
    const sl_spectrum_t *gov_sp = NULL, *bolt_sp = NULL, *bolt2_sp = NULL;
    size_t gov_row = 0, bolt_row = 0, bolt2_row = 0;
    sl_flexible_bolts_t fb;
    int st = sl_flexible_bolts_open(s, &fb, diag);
    if (st == SL_OK)
        st = cycles_flexible_bolts(dc, s, &fb, diag);
    fb.rows = 1;
    if (st == SL_OK)
        st = spectra_static(dc, s, &fb, &gov_sp, &gov_row, &bolt_sp, &bolt_row, &bolt2_sp, &bolt2_row, diag);
    fb.rows = 0;
    if (st != SL_OK) {
        sl_flexible_bolts_close(s, &fb);
        return st;
    }
    sl_check_t *c = add_check(s, SL_CHECK_STATIC_SAFETY, "static safety", s->static_safety, fs, "", fs / s->static_safety, basis);
    if (c && gov_sp) {
        const sl_spectrum_row_t *r = &gov_sp->row[gov_row];
        snprintf(c->where, sizeof c->where, "spectrum '%s', row %zu", gov_sp->name, gov_row + 1);
        snprintf(c->source, sizeof c->source, "spectrum '%s', row %zu", gov_sp->name, gov_row + 1);
        loads(c, r->fa, r->fr, r->m, fs);
        c->ref_fa = s->static_ref_fa;
        c->ref_m = s->static_ref_m;
    } else if (c && isfinite(s->static_safety)) {
        const sl_cycle_sizing_t *cs = &s->cycle[s->static_cycle];
        where(c, dc, s->static_cycle, cs->static_phase, cs->static_sample, cs->static_time);
        loads(c, cs->static_fa, cs->static_fr, cs->static_m, fs);
        c->ref_fa = cs->static_ref_fa;
        c->ref_m = cs->static_ref_m;
    }
    st = life_checks(dc, s, diag);
    if (st == SL_OK)
        st = loadcase_checks(dc, s, fb.on[0] || fb.on[1] ? &fb : NULL, &reversed_cases, diag);
    if (st == SL_OK)
        st = flexible_bolts_note(s, &fb, diag);
    sl_flexible_bolts_close(s, &fb);
    if (st != SL_OK)
        return st;
    series_rule_check(dc, s);
    lift_off_note(dc, s, reversed_cases);

    if (b->has_bolts && (st = circle_checks(dc, s, 0, bolt_sp, bolt_row, diag)) != SL_OK)
        return st;
    if (b->bolts2.present && (st = circle_checks(dc, s, 1, bolt2_sp, bolt2_row, diag)) != SL_OK)
        return st;
    gear_check(dc, s);
    if (b->n_bolt_curve >= 2) { /* the maker's limiting curve of the fixing bolts */
        double worst = INFINITY;
        size_t wc = 0;
        for (size_t k = 0; k < s->n_cycles; k++)
            if (s->cycle[k].in_duty && s->cycle[k].bolt_curve_safety < worst) {
                worst = s->cycle[k].bolt_curve_safety;
                wc = k;
            }
        char basis[256];
        snprintf(basis, sizeof basis, "along the load ray to the maker's limiting load curve of the fixing bolts%s%.7s%s",
                 b->bolts2.present ? " (the first <bolts>' circle, the " : "", b->bolts2.present ? b->bolt_ring : "",
                 b->bolts2.present ? " ring's)" : "");
        c = add_check(s, SL_CHECK_BOLT_STATIC_SAFETY, "bolt static safety", worst, fs, "", fs / worst, basis);
        if (c && isfinite(worst)) {
            const sl_cycle_sizing_t *cs = &s->cycle[wc];
            where(c, dc, wc, cs->bolt_curve_phase, cs->bolt_curve_sample, cs->bolt_curve_time);
        }
        if (b->bolts2.present) { /* one <bolt-curve>: the maker's curve holds for the bolting it was drawn for */
            circle_t cc;
            circle_init(b, 1, &cc);
            bolt_not_verified(s, &cc, SL_CHECK_BOLT_STATIC_SAFETY, "bolt static safety",
                              "the maker's limiting load curve of this circle's bolts (the one <bolt-curve> is read "
                              "for the first <bolts>' circle)", "");
        }
    }
    if (s->ratings.from_geometry)
        note(s, "%s", "ratings from geometry (ISO 281 / ISO 76): pre-sizing; a final verdict needs the maker's data");
    if (b->sample_data)
        note(s, "%s", "the bearing's data are sample data, not a maker's");
    if (s->ratings.caveat[0])
        note(s, "%s", s->ratings.caveat);
    small_oscillation_check(dc, s);
    raceway_not_verified(s);
    if (s->raceway && (st = sl_raceway_pass_finish(dc, s, diag)) != SL_OK) /* it takes the verdict again */
        return st;
    if (s->roller && (st = sl_roller_pass_finish(dc, s, diag)) != SL_OK) /* as the ball raceway's */
        return st;
    hardness_static(s); /* last: it too takes the verdict again */
    if (s->raceway_deferred)
        defer_verdict(s);
    static_min(s);
    static_ray(dc, s);
    if (s->checks_full)
        return sl_diag_set(diag, SL_EINTERNAL, NULL, 0, "bearing '%s': more than %d checks (SL_SIZING_MAX_CHECKS)",
                           b->name, SL_SIZING_MAX_CHECKS);
    return SL_OK;
}

int sl_sizing_evaluate(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                       const sl_bearing_t *b, sl_sizing_t *s, sl_diag_t *diag)
{
    int st = sl_sizing_begin(dc, b, s, diag);
    for (size_t c = 0; c < dc->n_cycles && st == SL_OK; c++) {
        const sl_ringload_history_t *h = history[c];
        double *buf = malloc(4 * (h->n_joints + 1) * sizeof *buf);
        sl_sizing_stream_t a;
        st = buf ? sl_sizing_stream_begin(&a, dc, c, s, h->n, diag)
                 : sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing: out of memory");
        for (size_t k = 0; st == SL_OK && k < h->n; k++) {
            sl_ringload_sample_t x;
            size_t nj = h->n_joints + 1;
            sl_sizing_history_sample(h, k, buf, buf + nj, buf + 2 * nj, buf + 3 * nj, &x);
            sl_sizing_stream_sample(&a, &x);
        }
        if (st == SL_OK)
            st = sl_sizing_stream_end(&a, diag);
        free(buf);
    }
    if (st == SL_OK)
        st = sl_sizing_finish(dc, s, diag);
    if (st != SL_OK)
        sl_sizing_clear(s);
    return st;
}

/* the damage of one cycle of a detail, the signal streamed from a history */
static int detail_damage(const sl_detail_t *d, const sl_ringload_history_t *h, double *damage)
{
    const double *signal = sl_ringload_history_signal(h, d->signal);
    sl_fatigue_t fat = {0};
    int st = signal ? sl_fatigue_init(&fat, &d->curve, d->stress_factor, 0.0, d->curve.m1, NULL) : SL_EINVAL;
    if (st == SL_OK)
        st = sl_fatigue_add_history(&fat, signal, h->n, SL_RAINFLOW_RESIDUE_REPEAT);
    *damage = st == SL_OK ? fat.damage : NAN;
    return st;
}

int sl_sizing_structure(const sl_dutycycle_t *dc, const sl_ringload_history_t *const *history,
                        sl_structure_t *s, sl_diag_t *diag)
{
    size_t nc = dc->n_cycles ? dc->n_cycles : 1;
    double *damage = calloc(dc->n_details * nc + 1, sizeof *damage);
    if (!damage)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "structure: out of memory");
    for (size_t d = 0; d < dc->n_details; d++) {
        const sl_detail_t *det = &dc->detail[d];
        for (size_t c = 0; c < dc->n_cycles; c++) {
            double w = dc->duty.present ? cycles_per_hour(dc, c) : 0.0;
            if (w == 0.0)
                continue;
            int st = detail_damage(det, history[c], &damage[d * nc + c]);
            if (st != SL_OK) {
                free(damage);
                return sl_diag_set(diag, st, dc->path, 0, "damage of detail '%s' in cycle '%s' (signal %s, "
                                   "rainflow and Miner) failed: %s", det->name, dc->cycle[c].name, det->signal,
                                   sl_strerror(st));
            }
        }
    }
    sl_sizing_structure_from(dc, damage, s);
    free(damage);
    return SL_OK;
}

void sl_sizing_structure_from(const sl_dutycycle_t *dc, const double *damage, sl_structure_t *s)
{
    memset(s, 0, sizeof *s);
    s->pass = 1;
    size_t nc = dc->n_cycles ? dc->n_cycles : 1;
    for (size_t d = 0; d < dc->n_details; d++) {
        const sl_detail_t *det = &dc->detail[d];
        double per_hour = 0.0;
        for (size_t c = 0; c < dc->n_cycles; c++) {
            double w = dc->duty.present ? cycles_per_hour(dc, c) : 0.0;
            if (w == 0.0)
                continue;
            per_hour += w * damage[d * nc + c];
        }
        s->damage_per_hour[d] = per_hour;
        double life = per_hour * dc->duty.target_hours;
        sl_check_t *c = &s->check[s->n_checks++];
        snprintf(c->id, sizeof c->id, "%s", SL_CHECK_DETAIL_DAMAGE);
        snprintf(c->name, sizeof c->name, "damage of %s", det->name);
        c->value = life;
        c->limit = 1.0;
        c->utilisation = life;
        c->pass = life <= 1.0;
        s->pass &= c->pass;
        snprintf(c->where, sizeof c->where, "%.3g per hour over %.0f h", per_hour, dc->duty.target_hours);
        snprintf(c->basis, sizeof c->basis, "Palmgren-Miner, %s, %g MPa per SI unit of %s, rainflow "
                 "(residue closed as a repeated history)", det->curve.name, det->stress_factor, det->signal);
    }
}

/* the first passing candidate in the choice's order, among the fully verified ones or not */
static int choose_among(const sl_sizing_t *r, size_t n, int verified_only)
{
    int best = -1;
    for (size_t k = 0; k < n; k++) {
        if (!r[k].pass || (verified_only && r[k].n_not_verified > 0))
            continue;
        if (best < 0 || sl_sizing_precedes(&r[k], k, &r[best], (size_t)best))
            best = (int)k;
    }
    return best;
}

int sl_sizing_choose(const sl_sizing_t *r, size_t n)
{
    int best = choose_among(r, n, 1); /* a bearing with less data never wins over a verified one */
    return best >= 0 ? best : choose_among(r, n, 0);
}

int sl_sizing_shown(const sl_sizing_t *r, size_t n)
{
    int chosen = sl_sizing_choose(r, n);
    if (chosen >= 0 || n == 0)
        return chosen;
    size_t best = 0;
    double best_u = INFINITY;
    for (size_t k = 0; k < n; k++) {
        double u = 0.0; /* the largest utilisation: how far this one is from passing */
        for (size_t c = 0; c < r[k].n_checks; c++)
            if (!r[k].check[c].cross_check) /* a cross-check is outside the verdict */
                u = fmax(u, r[k].check[c].utilisation);
        if (u < best_u) {
            best_u = u;
            best = k;
        }
    }
    return (int)best;
}

void sl_sizing_clear(sl_sizing_t *s)
{
    if (!s)
        return;
    for (size_t c = 0; s->cycle && c < s->n_cycles; c++)
        sl_trace_clear(&s->cycle[c].film);
    free(s->cycle);
    s->cycle = NULL;
    s->n_cycles = 0;
    sl_raceway_pass_free(s->raceway);
    s->raceway = NULL;
    sl_roller_pass_free(s->roller);
    s->roller = NULL;
}
