/* SPDX-License-Identifier: Apache-2.0 */
/* sizing_stream.c — one cycle of a candidate streamed: the per-sample checks, rainflow and damage
 * counts, the film and the gear steps, a piece's pause and join (sizing.h sl_sizing_stream_*). */
#include "sizing_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base.h"
#include "cube.h"
#include "fatigue.h"
#include "loadcase.h"
#include "lubrication.h"
#include "rainflow.h"
#include "raceway_pass.h"
#include "roller_pass.h"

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

/* a closed cycle of the load: its Miner damage on each curve (fatigue.h sl_fatigue_damage), summed exactly */
static void on_damage_cycle(void *ctx, const sl_rainflow_cycle_t *c)
{
    sl_damage_count_t *d = ctx;
    for (size_t i = 0; i < d->n_curves; i++) /* Palmgren-Miner (the DEL's sum not needed here) */
        sl_xsum_add(&d->damage[i], sl_fatigue_damage(&d->fatigue[i], fabs(c->to - c->from), 0.5 * (c->from + c->to),
                                                     c->count));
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

int sl_sizing_stream_begin(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, const sl_sizing_t *s,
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

int sl_sizing_stream_begin_piece(sl_sizing_stream_t *a, const sl_dutycycle_t *dc, size_t c, const sl_sizing_t *s,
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
    cs->in_duty = sl_sizing_cycles_per_hour(dc, c) != 0.0;
    const sl_bearing_t *b = s->bearing;
    a->cos_a = cos(b->contact_angle);
    a->sin_a = sin(b->contact_angle);
    a->z = b->elements_per_row * b->rows;
    if (b->type == SL_BEARING_CROSSED_ROLLER)
        a->z *= 0.5; /* half the rollers per load direction, as max_ball_load */
    lubricant_phase(a, 0);
    if (dc->has_lubricant && sl_trace_init_buckets(&cs->film, SL_FILM_COLUMNS, n_samples,
                                                    s->acc->study ? SL_STUDY_TRACE_BUCKETS : 0) != SL_OK)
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
    if (st == SL_OK && b->has_structure && s->raceway) { /* the bolts' fatigue on the flexible rings */
        st = bolt_flex_begin(a, diag);
        if (st != SL_OK) { /* the rings' own message (a bad matrix: its file and line) */
            sl_sizing_stream_abort(a);
            sl_diag_default_file(diag, dc->path);
            return st;
        }
    }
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

/* the sample's Fr / |Fa| against the series' rule: its largest kept with the sample, and 1 when
 * the rule does not cover it (RE-static: the maker's own calculation) */
static int outside_rule(sl_sizing_stream_t *a, const sl_ringload_sample_t *x)
{
    if (!sizing_rule_has_fr_limit(a->s))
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
int sizing_side_unloaded(const sl_bearing_t *b, double fa, double m)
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
        f = sizing_element_film(l, b, q, sizing_entrainment_speed(b, w));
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
    if (sizing_rule_has_fr_limit(a->s) && !sl_bearing_rule_covers(&a->s->rule, x->fa, x->fr))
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
    double dtheta = fabs(q1 - a->prev_q1), mean = 0.5 * (load + a->prev_load), p = a->s->ratings.life_exponent;
    /* at rest the term is P^p 0 = 0, which adds nothing: pow is left out where P^p is surely
     * finite (0 <= P <= 1e30, 0 < p <= 10), so that an infinite or NaN P^p still makes its NaN */
    int at_rest = dtheta == 0.0 && mean >= 0.0 && mean <= 1e30 && p > 0.0 && p <= 10.0;
    if (!at_rest)
        sl_xsum_add(&a->sum_p, (p == 3.0 ? sl_cube_as_pow(mean) : pow(mean, p)) * dtheta); /* integral P^p |dtheta| */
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
    cs->reversed_samples += sizing_side_unloaded(b, x->fa, x->m);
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
