/* SPDX-License-Identifier: Apache-2.0 */
/* sizing.c — the checks of a slewing bearing over a duty profile (see sizing.h).
 * Invariant: a check's utilisation is demand / capacity and pass means utilisation <= 1
 * (to round-off); every check names its basis.
 * The stage's other files: sizing_stream.c, sizing_life.c, sizing_gear.c, sizing_bolts.c;
 * the helpers they share: sizing_internal.h. */
#include "sizing.h"
#include "sizing_internal.h"

#include <math.h>
#include <stdarg.h>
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

/* the note list of s with room for one more (doubling): 0 when the memory ran out */
static int note_room(sl_sizing_t *s)
{
    if (s->n_notes < s->acc->note_cap)
        return 1;
    size_t cap = s->acc->note_cap ? 2 * s->acc->note_cap : 16;
    char **grown = realloc(s->note, cap * sizeof *grown);
    if (!grown)
        return 0;
    s->note = grown;
    s->acc->note_cap = cap;
    return 1;
}

/* the note text (owned, or NULL) kept at the end of s's list, or s failed (sizing_acc.h) */
static void note_keep(sl_sizing_t *s, char *text)
{
    if (!text || !note_room(s)) {
        free(text);
        s->acc->notes_failed = 1;
        s->pass = 0;
        return;
    }
    s->note[s->n_notes++] = text;
}

void sl_sizing_note(sl_sizing_t *s, const char *text)
{
    char *copy = text ? malloc(strlen(text) + 1) : NULL;
    if (copy)
        memcpy(copy, text, strlen(text) + 1);
    note_keep(s, copy);
}

void sl_sizing_notef(sl_sizing_t *s, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap); /* its length first: the note is kept whole */
    va_end(ap);
    char *text = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (text) {
        va_start(ap, fmt);
        vsnprintf(text, (size_t)n + 1, fmt, ap);
        va_end(ap);
    }
    note_keep(s, text);
}

size_t sl_sizing_check_cap(const sl_dutycycle_t *dc)
{
    return SL_SIZING_FIXED_CHECKS + 3 * dc->n_loadcases; /* sizing.h: the duty's kinds, three per load case */
}

sl_check_t *sl_sizing_new_check(sl_sizing_t *s)
{
    if (s->n_checks >= s->acc->check_cap) {
        s->acc->checks_full = 1;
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

sl_check_t *sizing_add_check(sl_sizing_t *s, const char *id, const char *name, double value, double limit,
                                    const char *unit, double utilisation, const char *basis)
{
    sl_check_t *c = sl_sizing_push_check(s, id, name, value, limit, unit, utilisation, basis);
    if (c && !c->pass)
        s->pass = 0;
    return c;
}

void sizing_circle_init(const sl_bearing_t *b, int k, circle_t *cc)
{
    cc->k = k;
    sl_bearing_bolts_of(b, k, &cc->c);
    snprintf(cc->suffix, sizeof cc->suffix, "%s%.7s", k ? "_" : "", k ? cc->c.ring : "");
    snprintf(cc->label, sizeof cc->label, "%s%s", k ? cc->c.ring : "", k ? "-ring " : "");
}

sl_check_t *sizing_circle_check(sl_sizing_t *s, const circle_t *cc, const char *id, const char *name, double value,
                                       double limit, const char *unit, double utilisation, const char *basis)
{
    char cid[32], cname[112];
    snprintf(cid, sizeof cid, "%.23s%.8s", id, cc->suffix);
    snprintf(cname, sizeof cname, "%.12s%.99s", cc->label, name);
    return sizing_add_check(s, cid, cname, value, limit, unit, utilisation, basis);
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
/* the duty's spectra turn the ring: a row with revolutions in a spectrum the duty uses */
static int spectra_turn(const sl_dutycycle_t *dc)
{
    for (size_t u = 0; dc->duty.present && u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1 || use->spectrum >= dc->n_spectra || !(use->share > 0.0))
            continue;
        const sl_spectrum_t *sp = &dc->spectrum[use->spectrum];
        for (size_t r = 0; r < sp->n_rows; r++)
            if (sp->row[r].revolutions_per_hour > 0.0)
                return 1;
    }
    return 0;
}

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
    const char *name = "oscillations below the critical angle";
    if (!(total > 0.0) && full == 0.0 && spectra_turn(dc)) { /* turned by the spectra alone: the ranges are not known */
        sl_sizing_add_not_verified(s, SL_CHECK_SMALL_OSCILLATION, name,
                                   "the oscillation ranges of a working cycle in the duty (a spectrum's rows give "
                                   "speeds and shares of time, no range), or the periodic full rotations of the "
                                   "duty (duty@full-rotations-per-hour)");
        if (s->n_checks && strcmp(s->check[s->n_checks - 1].id, SL_CHECK_SMALL_OSCILLATION) == 0) /* its unit */
            snprintf(s->check[s->n_checks - 1].unit, sizeof s->check[s->n_checks - 1].unit, "1/h");
        return;
    }
    if (!(total > 0.0) && !(full > 0.0 && spectra_turn(dc))) /* the ring does not turn: no oscillation at all */
        return;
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
        sizing_add_check(s, SL_CHECK_SMALL_OSCILLATION, name, small, INFINITY, "1/h", 0.0, basis);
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
    sl_check_t *c = sizing_add_check(s, SL_CHECK_SMALL_OSCILLATION, name, small, 0.0, "1/h", small > 0.0 ? INFINITY : 0.0,
                                     basis);
    if (c)
        snprintf(c->where, sizeof c->where, "%.4g of %.4g oscillations per hour below %.3g deg", small, total, crit);
}

/* the governing sample k of cycle c (in phase ph at time t): as text and as fields */
void sizing_where(sl_check_t *chk, const sl_dutycycle_t *dc, size_t c, size_t ph, size_t k, double t)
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

void sizing_spectra_note(const sl_dutycycle_t *dc, const char *what, char *dst, size_t size)
{
    double share = 0.0, cycles = 0.0;
    size_t n = 0, last = 0;
    for (size_t u = 0; dc->duty.present && u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1)
            cycles += use->share * use->cycles_per_hour;
        else if (use->spectrum < dc->n_spectra && use->share > 0.0) {
            share += use->share;
            n++;
            last = use->spectrum;
        }
    }
    dst[0] = '\0';
    if (n == 0 || !(cycles > 0.0))
        return;
    char names[80];
    if (n == 1)
        snprintf(names, sizeof names, "spectrum '%.48s'", dc->spectrum[last].name);
    else
        snprintf(names, sizeof names, "%zu spectra", n);
    snprintf(dst, size, "; not in it: %s, %.3g %% of the operating time (steady load levels: no load cycle of %.24s)",
             names, 100.0 * share, what);
}

/* the governing load combination of a check: its signed ring load and the factor applied */
void sizing_loads(sl_check_t *chk, double fa, double fr, double m, double factor)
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

/* the film of the most loaded element: elliptical (ball) or line (roller) contact; a bearing
 * with a <raceway> has its own conformity, of the inner ring (the film's contact): the
 * lubricant's is the fallback of older files (the loader refuses the two differing) */
sl_film_t sizing_element_film(const sl_lubricant_t *l, const sl_bearing_t *b, double q, double u)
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
double sizing_entrainment_speed(const sl_bearing_t *b, double w)
{
    double g = b->element_diameter * cos(b->contact_angle) / b->pitch_diameter;
    return 0.25 * b->pitch_diameter * (1.0 - g * g) * fabs(w);
}

/* 1 when the bearing's static check is read on its series' rule with an Fr limit (KD 320, RD 700) */
int sizing_rule_has_fr_limit(const sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing; /* the rule is resolved with a maker's curve (sizing_begin) */
    return (b->n_curve >= 2 || b->n_service_curve >= 2) && isfinite(s->rule.fr_neglect);
}

/* the message of an inner failure, copied out of diag before diag is rewritten with it */
const char *sizing_inner_message(const sl_diag_t *diag, char *buf, size_t size)
{
    snprintf(buf, size, "%.200s", diag ? diag->message : ""); /* the caller prints 200 at most */
    return buf;
}

static int sizing_begin(const sl_dutycycle_t *dc, const sl_bearing_t *b, int study, int defer_raceway,
                        sl_sizing_t *s, sl_diag_t *diag)
{
    memset(s, 0, sizeof *s);
    s->acc = calloc(1, sizeof *s->acc);
    if (!s->acc)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing: out of memory");
    s->bearing = b;
    s->pass = 1;
    s->acc->study = study;
    s->acc->raceway_deferred = defer_raceway && b->has_raceway;
    if (!dc->duty.present)
        return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "sizing needs a <duty> profile");
    int st = sl_bearing_ratings(b, &s->ratings, diag);
    if (st != SL_OK)
        return st;
    s->n_cycles = dc->n_cycles;
    s->cycle = calloc(dc->n_cycles ? dc->n_cycles : 1, sizeof *s->cycle);
    s->acc->check_cap = sl_sizing_check_cap(dc);
    s->check = calloc(s->acc->check_cap, sizeof *s->check);
    if (!s->cycle || !s->check)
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
    if (st == SL_OK && b->has_raceway && !s->acc->raceway_deferred) /* the load distribution (raceway_pass.h) */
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
    return s->raceway_undecided ? NAN : s->static_safety;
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
    s->raceway_undecided = 1;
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
    if (!sizing_rule_has_fr_limit(s))
        return 0;
    double share = sl_bearing_rule_fr_share(fa, fr);
    if (share > s->acc->rule_share) {
        s->acc->rule_share = share;
        s->acc->rule_fa = fa;
        s->acc->rule_fr = fr;
        s->acc->rule_m = m;
        snprintf(s->acc->rule_source, sizeof s->acc->rule_source, "%s", source);
    }
    int outside = !sl_bearing_rule_covers(&s->rule, fa, fr);
    s->acc->outside_rule_states += (size_t)outside;
    return outside;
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
                                   s->bearing->name, sp->name, r + 1, sizing_inner_message(diag, why, sizeof why));
            if (out.safety < s->static_safety) {
                s->static_safety = out.safety;
                *gov = sp;
                *gov_row = r;
                s->acc->static_ref_fa = out.fa_ref;
                s->acc->static_ref_m = out.m_ref;
            }
            double f = -INFINITY, f2 = -INFINITY;
            double fs = dc->duty.application_factor;
            int sf = s->bearing->has_bolts ? sizing_circle_bolt_force(s, fb, 0, row->fa, row->fr, row->m, fs, &f, diag) : SL_OK;
            if (sf == SL_OK && s->bearing->bolts2.present)
                sf = sizing_circle_bolt_force(s, fb, 1, row->fa, row->fr, row->m, fs, &f2, diag);
            if (sf != SL_OK)
                return sl_diag_set(diag, sf, dc->path, 0, "sizing of bearing '%s': spectrum '%s' row %zu: the bolts on "
                                   "the flexible rings: %.200s", s->bearing->name, sp->name, r + 1,
                                   sizing_inner_message(diag, why, sizeof why));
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
                               lc->name, sizing_inner_message(diag, why, sizeof why));
        if (outside) { /* no safety on the maker's curve: the series_rule check says so */
            sl_sizing_notef(s, "load case '%.63s': Fr = %.4g kN above %.0f %% of |Fa| = %.4g kN: outside the "
                     "rule of series %s, its static safety needs the maker's calculation", lc->name, l.fr * 1e-3,
                     100.0 * s->rule.fr_neglect, fabs(l.fa) * 1e-3, s->rule.series);
        }
        snprintf(name, sizeof name, "static safety, load case '%.63s'", lc->name);
        if (s->static_on_curve)
            static_rule_basis(s, basis, sizeof basis);
        else
            snprintf(basis, sizeof basis, "C0a / P0 with the generic P0 of the type");
        sl_check_t *c = outside ? NULL : sizing_add_check(s, SL_CHECK_LOADCASE_STATIC, name, out.safety, lc->fstat, "",
                                                          lc->fstat / out.safety, basis);
        if (c) {
            snprintf(c->where, sizeof c->where, "load case '%.63s'%s%.80s", lc->name, lc->purpose[0] ? ": " : "",
                     lc->purpose);
            snprintf(c->source, sizeof c->source, "load case '%.63s'", lc->name);
            sizing_loads(c, l.fa, l.fr, l.m, lc->fstat);
            c->ref_fa = out.fa_ref; /* the case's reference load on the limit line, as for the cycles */
            c->ref_m = out.m_ref;
        }
        double f = 0.0, f2 = 0.0;
        st = b->has_bolts ? sizing_circle_bolt_force(s, fb, 0, l.fa, l.fr, l.m, lc->fstat, &f, diag) : SL_OK;
        if (st == SL_OK && b->bolts2.present)
            st = sizing_circle_bolt_force(s, fb, 1, l.fa, l.fr, l.m, lc->fstat, &f2, diag);
        if (st != SL_OK)
            return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': load case '%s': the bolts on the "
                               "flexible rings: %.200s", b->name, lc->name, sizing_inner_message(diag, why, sizeof why));
        f *= lc->fstat, f2 *= lc->fstat;
        if (k == 0 || f > s->acc->loadcase_bolt_max)
            s->acc->loadcase_bolt_max = f;
        if (k == 0 || f / lc->fstat > s->acc->loadcase_bolt_work)
            s->acc->loadcase_bolt_work = f / lc->fstat;
        if (fabs(l.fr) > s->acc->loadcase_fr_max)
            s->acc->loadcase_fr_max = fabs(l.fr);
        if (b->has_bolts && b->bolt_limit > 0.0) { /* the bolt's permissible force, as for the cycles */
            snprintf(name, sizeof name, "bolt force, load case '%.63s'", lc->name);
            c = sizing_add_check(s, SL_CHECK_LOADCASE_BOLT_FORCE, name, f, b->bolt_limit, "N", f / b->bolt_limit,
                                 fb && fb->on[0] ? FLEXIBLE_BOLT_BASIS ", times the case's fstat"
                                                 : "most loaded bolt of a rigid ring, 4 M / (n Db) - Fa / n, times the case's "
                                                   "fstat");
            if (c) {
                snprintf(c->where, sizeof c->where, "load case '%.63s'", lc->name);
                snprintf(c->source, sizeof c->source, "load case '%.63s'", lc->name);
                sizing_loads(c, l.fa, l.fr, l.m, lc->fstat);
            }
        }
        if (b->bolts2.present) { /* the other ring's circle */
            circle_t cc;
            sizing_circle_init(b, 1, &cc);
            if (k == 0 || f2 > s->acc->loadcase_bolt2_max)
                s->acc->loadcase_bolt2_max = f2;
            if (k == 0 || f2 / lc->fstat > s->acc->loadcase_bolt2_work)
                s->acc->loadcase_bolt2_work = f2 / lc->fstat;
            if (cc.c.limit > 0.0) {
                snprintf(name, sizeof name, "bolt force, load case '%.63s'", lc->name);
                c = sizing_circle_check(s, &cc, SL_CHECK_LOADCASE_BOLT_FORCE, name, f2, cc.c.limit, "N", f2 / cc.c.limit,
                                        fb && fb->on[1] ? FLEXIBLE_BOLT_BASIS ", times the case's fstat"
                                                        : "most loaded bolt of a rigid ring, 4 M / (n Db) - Fa / n, times the "
                                                          "case's fstat");
                if (c) {
                    snprintf(c->where, sizeof c->where, "load case '%.63s'", lc->name);
                    snprintf(c->source, sizeof c->source, "load case '%.63s'", lc->name);
                    sizing_loads(c, l.fa, l.fr, l.m, lc->fstat);
                }
            }
        }
        if (l.lift_off)
            sl_sizing_notef(s, "load case '%.63s': Fa < 0, the upper carriage lifts off the ring (bearing and bolts hold it)",
                        lc->name);
        *reversed += sizing_side_unloaded(b, l.fa, l.m);
    }
    return SL_OK;
}

/* the series' Fr rule (RE-static: KD 320 and RD 700 neglect Fr up to 10 % of |Fa|; above it the
 * support angle counts and only the maker's own calculation can say): the largest Fr / |Fa| of
 * the cycles, spectra and load cases against the limit.  Above it the bearing is not verified:
 * it fails the verdict (never chosen) with the reason, and the other candidates are sized. */
static void series_rule_check(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    if (!sizing_rule_has_fr_limit(s))
        return;
    size_t worst = (size_t)-1, samples = 0;
    double share = s->acc->rule_share;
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
    sl_check_t *c = sizing_add_check(s, SL_CHECK_SERIES_RULE, "series rule (Fr / |Fa|)", share, limit, "", share / limit, basis);
    if (c && worst != (size_t)-1) {
        const sl_cycle_sizing_t *cs = &s->cycle[worst];
        sizing_where(c, dc, worst, cs->rule_phase, cs->rule_sample, cs->rule_time);
        sizing_loads(c, cs->rule_fa, cs->rule_fr, cs->rule_m, 1.0);
    } else if (c && share > 0.0) {
        snprintf(c->where, sizeof c->where, "%.159s", s->acc->rule_source);
        snprintf(c->source, sizeof c->source, "%s", s->acc->rule_source);
        sizing_loads(c, s->acc->rule_fa, s->acc->rule_fr, s->acc->rule_m, 1.0);
    }
    if (samples == 0 && s->acc->outside_rule_states == 0)
        return;
    s->outside_rule = 1;
    s->pass = 0; /* not verified is never a pass */
    sl_sizing_notef(s, "outside the rule of series %s: needs the maker's calculation (Fr above %.0f %% of "
             "|Fa| in %zu samples and %zu spectrum rows or load cases; no safety is read on the curve for them): not "
             "verified", s->rule.series, 100.0 * s->rule.fr_neglect, samples, s->acc->outside_rule_states);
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
        if (s->raceway_undecided && sl_sizing_check_replaced_by_raceway(c))
            continue; /* the distribution decides: left out here */
        if (s->static_min_id[0] && !(c->value < s->static_min))
            continue;
        s->static_min = c->value;
        s->static_min_required = c->limit;
        snprintf(s->static_min_id, sizeof s->static_min_id, "%s", c->id);
        snprintf(s->static_min_name, sizeof s->static_min_name, "%s", c->name);
    }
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
            s->bolt_damage_life += cs->bolt_damage * sl_sizing_cycles_per_hour(dc, c) * dc->duty.target_hours;
        }
        if (b->bolts2.present) {
            if (cs->bolt2_force_max > s->bolt2_force_max)
                s->bolt2_force_max = cs->bolt2_force_max;
            s->bolt2_damage_life += cs->bolt2_damage * sl_sizing_cycles_per_hour(dc, c) * dc->duty.target_hours;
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
        st = sizing_cycles_flexible_bolts(dc, s, &fb, diag);
    fb.rows = 1;
    if (st == SL_OK)
        st = spectra_static(dc, s, &fb, &gov_sp, &gov_row, &bolt_sp, &bolt_row, &bolt2_sp, &bolt2_row, diag);
    fb.rows = 0;
    if (st != SL_OK) {
        sl_flexible_bolts_close(s, &fb);
        return st;
    }
    sl_check_t *c = sizing_add_check(s, SL_CHECK_STATIC_SAFETY, "static safety", s->static_safety, fs, "", fs / s->static_safety, basis);
    if (c && gov_sp) {
        const sl_spectrum_row_t *r = &gov_sp->row[gov_row];
        snprintf(c->where, sizeof c->where, "spectrum '%s', row %zu", gov_sp->name, gov_row + 1);
        snprintf(c->source, sizeof c->source, "spectrum '%s', row %zu", gov_sp->name, gov_row + 1);
        sizing_loads(c, r->fa, r->fr, r->m, fs);
        c->ref_fa = s->acc->static_ref_fa;
        c->ref_m = s->acc->static_ref_m;
    } else if (c && isfinite(s->static_safety)) {
        const sl_cycle_sizing_t *cs = &s->cycle[s->static_cycle];
        sizing_where(c, dc, s->static_cycle, cs->static_phase, cs->static_sample, cs->static_time);
        sizing_loads(c, cs->static_fa, cs->static_fr, cs->static_m, fs);
        c->ref_fa = cs->static_ref_fa;
        c->ref_m = cs->static_ref_m;
    }
    st = sizing_life_checks(dc, s, diag);
    if (st == SL_OK)
        st = loadcase_checks(dc, s, fb.on[0] || fb.on[1] ? &fb : NULL, &reversed_cases, diag);
    if (st == SL_OK)
        st = sizing_flexible_bolts_note(s, &fb, diag);
    sl_flexible_bolts_close(s, &fb);
    if (st != SL_OK)
        return st;
    series_rule_check(dc, s);
    sizing_lift_off_note(dc, s, reversed_cases);

    if (b->has_bolts && (st = sizing_circle_checks(dc, s, 0, bolt_sp, bolt_row, diag)) != SL_OK)
        return st;
    if (b->bolts2.present && (st = sizing_circle_checks(dc, s, 1, bolt2_sp, bolt2_row, diag)) != SL_OK)
        return st;
    sizing_gear_check(dc, s);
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
        c = sizing_add_check(s, SL_CHECK_BOLT_STATIC_SAFETY, "bolt static safety", worst, fs, "", fs / worst, basis);
        if (c && isfinite(worst)) {
            const sl_cycle_sizing_t *cs = &s->cycle[wc];
            sizing_where(c, dc, wc, cs->bolt_curve_phase, cs->bolt_curve_sample, cs->bolt_curve_time);
        }
        if (b->bolts2.present) { /* one <bolt-curve>: the maker's curve holds for the bolting it was drawn for */
            circle_t cc;
            sizing_circle_init(b, 1, &cc);
            sizing_bolt_not_verified(s, &cc, SL_CHECK_BOLT_STATIC_SAFETY, "bolt static safety",
                                     "the maker's limiting load curve of this circle's bolts (the one <bolt-curve> is read "
                                     "for the first <bolts>' circle)", "");
        }
    }
    if (s->ratings.from_geometry)
        sl_sizing_notef(s, "%s", "ratings from geometry (ISO 281 / ISO 76): pre-sizing; a final verdict needs the maker's data");
    if (b->sample_data)
        sl_sizing_notef(s, "%s", "the bearing's data are sample data, not a maker's");
    if (s->ratings.caveat[0])
        sl_sizing_notef(s, "%s", s->ratings.caveat);
    small_oscillation_check(dc, s);
    raceway_not_verified(s);
    if (s->raceway && (st = sl_raceway_pass_finish(dc, s, diag)) != SL_OK) /* it takes the verdict again */
        return st;
    if (s->roller && (st = sl_roller_pass_finish(dc, s, diag)) != SL_OK) /* as the ball raceway's */
        return st;
    hardness_static(s); /* last: it too takes the verdict again */
    if (s->acc->raceway_deferred)
        defer_verdict(s);
    static_min(s);
    static_ray(dc, s);
    if (s->acc->checks_full)
        return sl_diag_set(diag, SL_EINTERNAL, NULL, 0, "bearing '%s': more than %zu checks (SL_SIZING_FIXED_CHECKS "
                           "and three per load case)", b->name, s->acc->check_cap);
    if (s->acc->notes_failed)
        return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "bearing '%s': a note could not be kept (out of memory)",
                           b->name);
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
            double w = dc->duty.present ? sl_sizing_cycles_per_hour(dc, c) : 0.0;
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
    size_t nc = dc->n_cycles ? dc->n_cycles : 1, in_duty = 0;
    for (size_t c = 0; c < dc->n_cycles; c++)
        in_duty += dc->duty.present && sl_sizing_cycles_per_hour(dc, c) > 0.0;
    for (size_t d = 0; d < dc->n_details; d++) {
        const sl_detail_t *det = &dc->detail[d];
        double per_hour = 0.0;
        for (size_t c = 0; c < dc->n_cycles; c++) {
            double w = dc->duty.present ? sl_sizing_cycles_per_hour(dc, c) : 0.0;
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
        if (dc->duty.present && in_duty == 0) { /* spectra only: no load sequence, so no load cycle: not known */
            c->value = c->limit = c->utilisation = NAN;
            c->pass = 0;
            c->not_verified = 1;
            s->damage_per_hour[d] = NAN;
            s->n_not_verified++;
            snprintf(c->basis, sizeof c->basis, "not verified: needs a working cycle in the duty (a spectrum's rows "
                     "give no load sequence, so no load cycle of %.60s)", det->signal);
            continue;
        }
        s->pass &= c->pass;
        snprintf(c->where, sizeof c->where, "%.3g per hour over %.0f h", per_hour, dc->duty.target_hours);
        char note[160];
        sizing_spectra_note(dc, det->signal, note, sizeof note);
        snprintf(c->basis, sizeof c->basis, "Palmgren-Miner, %s, %g MPa per SI unit of %s, rainflow "
                 "(residue closed as a repeated history)%s", det->curve.name, det->stress_factor, det->signal, note);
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
    free(s->check);
    s->check = NULL;
    s->n_checks = 0;
    for (size_t k = 0; k < s->n_notes; k++)
        free(s->note[k]);
    free(s->note);
    s->note = NULL;
    s->n_notes = 0;
    free(s->acc);
    s->acc = NULL;
    sl_raceway_pass_free(s->raceway);
    s->raceway = NULL;
    sl_roller_pass_free(s->roller);
    s->roller = NULL;
}
