/* SPDX-License-Identifier: Apache-2.0 */
/* roller_pass.c — the roller raceway load distribution over the duty (roller_pass.h). */
#include "roller_pass.h"

#include "base.h"
#include "loadcase.h"
#include "raceway_pass.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void sl_roller_pass_free(sl_roller_pass_t *p)
{
    if (!p)
        return;
    for (size_t c = 0; p->cycle && c < p->n_cycles; c++)
        sl_trace_clear(&p->cycle[c].p_max);
    free(p->cycle);
    for (int r = 0; r < SL_ROLLER_MAX_ROWS; r++)
        free(p->q[r]);
    free(p);
}

int sl_roller_pass_begin(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    const sl_bearing_t *b = s->bearing;
    sl_roller_pass_t *p = calloc(1, sizeof *p);
    if (!p)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing of bearing '%s': out of memory for the raceway",
                           b->name);
    s->roller = p; /* owned by s from here (sl_sizing_clear) */
    sl_diag_t d;
    if (sl_roller_model_init(&p->model, &b->roller, &d) != SL_OK)
        return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "bearing '%s': %.250s", b->name, d.message);
    p->n_cycles = dc->n_cycles;
    p->cycle = calloc(dc->n_cycles ? dc->n_cycles : 1, sizeof *p->cycle);
    int ok = p->cycle != NULL;
    for (int r = 0; r < p->model.rows; r++) {
        p->n_elements[r] = p->model.row[r].z;
        ok = ok && (p->q[r] = calloc((size_t)p->n_elements[r], sizeof *p->q[r])) != NULL;
    }
    if (!ok)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing of bearing '%s': out of memory for the raceway",
                           b->name);
    return SL_OK;
}

/* ---- the streaming pass ------------------------------------------------------------------ */

int sl_roller_stream_begin(sl_sizing_stream_t *a, size_t n_samples, sl_diag_t *diag)
{
    sl_roller_pass_t *p = a->s->roller;
    if (!p || !a->cs->in_duty)
        return SL_OK;
    sl_roller_stream_t *r = calloc(1, sizeof *r);
    if (!r || sl_trace_init_buckets(&r->own.p_max, 1, n_samples, a->s->acc->study ? SL_STUDY_TRACE_BUCKETS : 0) != SL_OK) {
        free(r);
        return sl_diag_set(diag, SL_ENOMEM, a->dc->path, 0, "sizing of bearing '%s' in cycle '%s': out of memory "
                           "for the raceway", a->s->bearing->name, a->cy->name);
    }
    r->p = p;
    r->dc = a->dc;
    r->c = a->c;
    r->k_first = a->k0;
    r->factor = a->dc->duty.application_factor;
    r->grain = sl_roller_piece_grain(n_samples);
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        sl_xsum_zero(&r->damage_sum[i]);
    a->roller = r;
    return SL_OK;
}

size_t sl_roller_piece_grain(size_t n_samples)
{
    size_t per_bucket = sl_trace_bucket_samples(n_samples); /* trace.h's grid */
    return per_bucket <= SL_ROLLER_PASS_EXACT_PER_BUCKET ? 1 : per_bucket * SL_ROLLER_PASS_RESTART_BUCKETS;
}

int sl_roller_stream_replays(const sl_roller_stream_t *r)
{
    return r->grain == 1;
}

/* 1 / (life of each raceway in revolutions) at a displacement (sl_roller_life: ISO/TS 16281's
 * slice method, L in 10^6 revolutions) */
static void life_rate(const sl_roller_model_t *m, const sl_raceway_displacement_t *d, double rate[SL_ROLLER_RACEWAYS])
{
    sl_roller_life_t life;
    sl_roller_life(m, d, &life, NULL);
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        rate[i] = isfinite(life.life[i]) && life.life[i] > 0.0 ? 1.0 / (life.life[i] * 1e6) : 0.0;
}

/* the utilisation of a point at its factored load: (p_max / p_lim)^2 */
static double utilisation(const sl_roller_result_t *res)
{
    return isfinite(res->safety_load) && res->safety_load > 0.0 ? 1.0 / res->safety_load : 0.0;
}

static void point_fill(sl_roller_point_t *pt, const sl_raceway_load_t *load, double factor,
                       const sl_roller_result_t *res)
{
    pt->valid = 1;
    pt->fa = load->fa;
    pt->fr = load->fr;
    pt->fr_t = load->fr_t;
    pt->m = load->m;
    pt->factor = factor;
    pt->result = *res;
}

static void stream_fail(sl_roller_stream_t *r, const sl_ringload_sample_t *x, double factor, const char *why)
{
    r->status = SL_ECHECK;
    snprintf(r->message, sizeof r->message, "the roller raceway distribution at %.3g x the load at t = %.3f s "
             "(phase '%.63s'): %.200s", factor, x->info.t, r->dc->cycle[r->c].phase[x->info.phase].name, why);
}

/* the life rate at the working load: the factored solve's when fs = 1, else its own solve */
static int working_rate(sl_roller_stream_t *r, const sl_raceway_load_t *load, const sl_roller_result_t *factored,
                        double rate[SL_ROLLER_RACEWAYS])
{
    if (r->factor == 1.0) {
        life_rate(&r->p->model, &factored->disp, rate);
        return 1;
    }
    sl_roller_result_t res;
    sl_diag_t d;
    if (sl_roller_solve(&r->p->model, load, r->have_life_warm ? &r->life_warm : NULL, &res, &d) != SL_OK)
        return 0;
    r->life_warm = res.disp;
    r->have_life_warm = 1;
    life_rate(&r->p->model, &res.disp, rate);
    return 1;
}

/* a cycle's sample as a load point */
static void sample_point(sl_roller_point_t *g, const sl_roller_stream_t *r, const sl_ringload_sample_t *x, size_t k,
                         const sl_raceway_load_t *load, const sl_roller_result_t *res)
{
    memset(g, 0, sizeof *g);
    point_fill(g, load, r->factor, res);
    g->at_sample = 1;
    g->cycle = r->c;
    g->phase = x->info.phase;
    g->sample = k;
    g->time = x->info.t;
    snprintf(g->source, sizeof g->source, "cycle '%.63s' / %.63s, t = %.2f s", r->dc->cycle[r->c].name,
             r->dc->cycle[r->c].phase[x->info.phase].name, x->info.t);
}

/* one step's damage of each raceway: the trapezoid of the damage rate over the rolling angle |dq1| / 2 pi
 * (Palmgren-Miner, raceway_pass.c add_life) */
static void step_damage(const double before[SL_ROLLER_RACEWAYS], const double rate[SL_ROLLER_RACEWAYS], double dtheta,
                        double step[SL_ROLLER_RACEWAYS])
{
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        step[i] = 0.5 * (before[i] + rate[i]) * dtheta / (2.0 * SL_PI);
}

/* a step's damage into the sum: the running sum of one chain, or the split pass's exact sum */
static void add_damage(sl_roller_stream_t *r, const double step[SL_ROLLER_RACEWAYS])
{
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++) {
        if (r->grain > 1)
            sl_xsum_add(&r->damage_sum[i], step[i]);
        else
            r->damage[i] += step[i];
    }
}

/* the split pass's grid point k: its life rate whatever its step (the next step's first end); at the
 * piece's first sample k0 > 0 also its head, the join's end of the step into k0 */
static void grid_rate(sl_roller_stream_t *r, const sl_ringload_sample_t *x, size_t k, const sl_raceway_load_t *load,
                      const sl_roller_result_t *res)
{
    if (!working_rate(r, load, res, r->rate)) {
        stream_fail(r, x, 1.0, "the working load's solve for the life failed");
        return;
    }
    r->rate_valid = 1;
    if (k > 0 && k == r->k_first) {
        r->head = 1;
        r->head_q1 = x->q[0];
        r->head_load = *load;
        r->head_warm = res->disp;
        memcpy(r->head_rate, r->rate, sizeof r->head_rate);
    }
}

/* sample k: solved and accumulated, or (replay) solved and its damage step added only */
static void stream_sample(sl_roller_stream_t *r, const sl_ringload_sample_t *x, size_t k, int replay)
{
    if (r->status != SL_OK)
        return;
    if (replay && r->grain > 1) { /* the split pass replays nothing (sl_roller_stream_replays): never reached */
        r->status = SL_EINTERNAL;
        snprintf(r->message, sizeof r->message, "the split roller pass of a long cycle replays no sample");
        return;
    }
    int grid = r->grain > 1 && k % r->grain == 0;
    if (grid) /* a grid point: both chains restart from the solver's own start (roller_pass.h) */
        r->have_warm = r->have_life_warm = 0;
    sl_roller_cycle_t *cy = &r->own;
    sl_raceway_load_t load;
    sl_raceway_pass_ring_load(x->fa, x->fr, x->m, x->lambda, &load); /* Fr and M as vectors in the ring plane */
    sl_raceway_load_t factored = sl_raceway_pass_factored(&load, r->factor); /* every static check at fs x load */
    sl_roller_result_t res;
    sl_diag_t d;
    if (sl_roller_solve(&r->p->model, &factored, r->have_warm ? &r->warm : NULL, &res, &d) != SL_OK) {
        stream_fail(r, x, r->factor, d.message);
        return;
    }
    r->warm = res.disp;
    r->have_warm = 1;
    if (!replay) {
        cy->samples++;
        cy->solved++;
        if (res.iterations > cy->max_iterations)
            cy->max_iterations = res.iterations;
        sl_trace_put(&cy->p_max, 0, k, x->info.t, res.p_max, k == r->k_first || k % cy->p_max.per_bucket == 0);
        if (!cy->governing.valid || utilisation(&res) > utilisation(&cy->governing.result))
            sample_point(&cy->governing, r, x, k, &load, &res);
        for (int w = 0; w < r->p->model.rows; w++) /* each row's governing slice: its largest line load */
            if (!cy->row_peak[w].valid || res.row[w].line_max > cy->row_peak[w].result.row[w].line_max)
                sample_point(&cy->row_peak[w], r, x, k, &load, &res);
    }
    /* the life: Palmgren-Miner along the rolling, the trapezoid of the damage rate over |dq1| / 2 pi
     * (raceway_pass.c add_life), at the working load (the life has no safety factor) */
    double q1 = x->q[0], dtheta = k > 0 && !(grid && k == r->k_first) ? fabs(q1 - r->prev_q1) : 0.0;
    r->prev_q1 = q1; /* the step into a split piece's first sample is the join's (its head) */
    sl_raceway_load_t load_before = r->load_before;
    r->load_before = load;
    if (!(dtheta > 0.0)) {
        r->rate_valid = 0;
        if (grid)
            grid_rate(r, x, k, &load, &res);
        return;
    }
    double rate[SL_ROLLER_RACEWAYS];
    if (!r->rate_valid) { /* the step's first end: the sample before, solved at its working load now */
        sl_roller_result_t before;
        sl_diag_t db;
        if (sl_roller_solve(&r->p->model, &load_before, r->have_warm ? &r->warm : NULL, &before, &db) != SL_OK) {
            stream_fail(r, x, 1.0, db.message);
            return;
        }
        life_rate(&r->p->model, &before.disp, r->rate);
    }
    if (!working_rate(r, &load, &res, rate)) {
        stream_fail(r, x, 1.0, "the working load's solve for the life failed");
        return;
    }
    double step[SL_ROLLER_RACEWAYS];
    step_damage(r->rate, rate, dtheta, step);
    add_damage(r, step); /* a replay too: the sum runs from the cycle's first sample */
    memcpy(r->rate, rate, sizeof rate);
    r->rate_valid = 1;
}

void sl_roller_stream_sample(sl_roller_stream_t *r, const sl_ringload_sample_t *x, size_t k)
{
    stream_sample(r, x, k, 0);
}

void sl_roller_stream_replay(sl_roller_stream_t *r, const sl_ringload_sample_t *x, size_t k)
{
    stream_sample(r, x, k, 1);
}

/* the split pass's life across the join: the step from a's last sample into b's first (b's head),
 * its first end's rate solved as the one run solves it where a's last step did not roll (from the
 * solve at b's first sample), then b's exact sums and its last sample's q1, load and rate */
static void life_join(sl_roller_stream_t *a, const sl_roller_stream_t *b)
{
    double dtheta = b->head && a->own.samples > 0 ? fabs(b->head_q1 - a->prev_q1) : 0.0;
    if (dtheta > 0.0 && a->status == SL_OK) {
        if (!a->rate_valid) {
            sl_roller_result_t before;
            sl_diag_t d;
            if (sl_roller_solve(&a->p->model, &a->load_before, &b->head_warm, &before, &d) != SL_OK) {
                a->status = SL_ECHECK;
                snprintf(a->message, sizeof a->message, "the roller raceway distribution at the working load of "
                         "sample %zu (the step into the piece from sample %zu): %.200s", b->k_first - 1, b->k_first,
                         d.message);
                return;
            }
            life_rate(&a->p->model, &before.disp, a->rate);
        }
        double step[SL_ROLLER_RACEWAYS];
        step_damage(a->rate, b->head_rate, dtheta, step);
        add_damage(a, step);
    }
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        sl_xsum_merge(&a->damage_sum[i], &b->damage_sum[i]);
    a->rate_valid = b->rate_valid;
    memcpy(a->rate, b->rate, sizeof a->rate);
    a->load_before = b->load_before;
    a->prev_q1 = b->prev_q1;
}

void sl_roller_stream_join(sl_roller_stream_t *a, const sl_roller_stream_t *b)
{
    if (a->status == SL_OK && b->status != SL_OK) {
        a->status = b->status;
        memcpy(a->message, b->message, sizeof a->message);
    }
    sl_roller_cycle_t *x = &a->own;
    const sl_roller_cycle_t *y = &b->own;
    if (a->grain > 1 && y->samples > 0) /* before a's counts grow: it reads whether a has samples */
        life_join(a, b);
    x->samples += y->samples;
    x->solved += y->solved;
    if (y->max_iterations > x->max_iterations)
        x->max_iterations = y->max_iterations;
    /* b's samples come after a's: of equal utilisations the earlier is kept, as one stream keeps it */
    if (y->governing.valid && (!x->governing.valid || utilisation(&y->governing.result) >
                                                      utilisation(&x->governing.result)))
        x->governing = y->governing;
    for (int w = 0; w < a->p->model.rows; w++) /* each row's peak line load, the earlier on ties */
        if (y->row_peak[w].valid && (!x->row_peak[w].valid || y->row_peak[w].result.row[w].line_max >
                                                               x->row_peak[w].result.row[w].line_max))
            x->row_peak[w] = y->row_peak[w];
    sl_trace_join(&x->p_max, &y->p_max, b->k_first);
    if (y->samples > 0 && a->grain == 1) /* b's sum runs from the cycle's first sample, through a's */
        memcpy(a->damage, b->damage, sizeof a->damage);
}

int sl_roller_stream_end(sl_roller_stream_t *r, const char *bearing, sl_diag_t *diag)
{
    if (r->status != SL_OK)
        return sl_diag_set(diag, r->status, r->dc->path, 0, "sizing of bearing '%s' in cycle '%s': %s", bearing,
                           r->dc->cycle[r->c].name, r->message);
    sl_roller_cycle_t *cy = &r->own;
    cy->valid = cy->governing.valid;
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++) /* the split pass's exact sum rounded once */
        cy->damage[i] = r->grain > 1 ? sl_xsum_value(&r->damage_sum[i]) : r->damage[i];
    sl_roller_cycle_t *to = &r->p->cycle[r->c]; /* the figures move to the candidate */
    sl_trace_clear(&to->p_max);
    *to = *cy;
    memset(cy, 0, sizeof *cy);
    return SL_OK;
}

void sl_roller_pass_take_cycle(sl_roller_pass_t *to, sl_roller_pass_t *from, size_t c)
{
    if (!to || !from || to == from || c >= to->n_cycles || c >= from->n_cycles)
        return;
    sl_trace_clear(&to->cycle[c].p_max);
    to->cycle[c] = from->cycle[c];
    memset(&from->cycle[c], 0, sizeof from->cycle[c]);
}

void sl_roller_stream_free(sl_roller_stream_t *r)
{
    if (!r)
        return;
    sl_trace_clear(&r->own.p_max);
    free(r);
}

/* ---- the load cases, spectra, diagram, life and checks ------------------------------------- */

/* row w's governing slice: the point of its largest line load */
static void consider_row(sl_roller_pass_t *p, int w, const sl_roller_point_t *pt)
{
    sl_roller_point_t *peak = &p->row_peak[w];
    if (pt->valid && (!peak->valid || pt->result.row[w].line_max > peak->result.row[w].line_max))
        *peak = *pt;
}

static void consider(sl_roller_pass_t *p, const sl_roller_point_t *pt)
{
    if (pt->valid && (!p->pressure.valid || utilisation(&pt->result) > utilisation(&p->pressure.result)))
        p->pressure = *pt;
    for (int w = 0; w < p->model.rows; w++)
        consider_row(p, w, pt);
}

/* one load point outside the cycles: solved at factor x its working load, considered */
static int solve_point(sl_roller_pass_t *p, const char *source, const sl_raceway_load_t *load, double factor,
                       sl_diag_t *diag)
{
    sl_roller_point_t pt;
    memset(&pt, 0, sizeof pt);
    sl_raceway_load_t factored = sl_raceway_pass_factored(load, factor);
    sl_roller_result_t res;
    int st = sl_roller_solve(&p->model, &factored, NULL, &res, diag);
    if (st != SL_OK)
        return st;
    point_fill(&pt, load, factor, &res);
    snprintf(pt.source, sizeof pt.source, "%s", source);
    consider(p, &pt);
    return SL_OK;
}

/* a spectrum row: both senses of Fr against the side M presses (its directions are not given); the
 * static check takes the worse, the life the sense of the larger damage */
static int spectrum_row(sl_roller_pass_t *p, const sl_spectrum_t *sp, size_t r, const sl_use_t *use, double factor,
                        double *damage_h, sl_diag_t *diag)
{
    const sl_spectrum_row_t *row = &sp->row[r];
    double best[SL_ROLLER_RACEWAYS] = {0}, best_sum = -1.0;
    for (int sense = 0; sense < 2; sense++) {
        sl_raceway_load_t load = {row->fa, sense ? -row->fr : row->fr, row->m, 0.0, 0.0};
        char source[192];
        snprintf(source, sizeof source, "spectrum '%.63s', row %zu%s", sp->name, r + 1,
                 sense ? " (Fr away from the side M presses)" : "");
        int st = solve_point(p, source, &load, factor, diag);
        sl_roller_result_t res;
        if (st == SL_OK)
            st = sl_roller_solve(&p->model, &load, NULL, &res, diag);
        if (st != SL_OK)
            return st;
        double rate[SL_ROLLER_RACEWAYS], sum = 0.0, d[SL_ROLLER_RACEWAYS];
        life_rate(&p->model, &res.disp, rate);
        for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
            sum += d[i] = use->share * row->revolutions_per_hour * rate[i]; /* revolutions per hour / life */
        if (sum > best_sum) {
            best_sum = sum;
            memcpy(best, d, sizeof best);
        }
        if (row->fr == 0.0)
            break;
    }
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
        damage_h[i] += best[i];
    return SL_OK;
}

static int static_points(const sl_dutycycle_t *dc, sl_sizing_t *s, double *damage_h, sl_diag_t *diag)
{
    sl_roller_pass_t *p = s->roller;
    const char *name = s->bearing->name;
    char source[192], why[256];
    int st;
    for (size_t u = 0; u < dc->duty.n_uses; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1 || use->spectrum >= dc->n_spectra)
            continue; /* a cycle's use */
        const sl_spectrum_t *sp = &dc->spectrum[use->spectrum];
        for (size_t r = 0; r < sp->n_rows; r++)
            if ((st = spectrum_row(p, sp, r, use, dc->duty.application_factor, damage_h, diag)) != SL_OK) {
                snprintf(why, sizeof why, "%.200s", diag ? diag->message : "");
                return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': spectrum '%.63s', row %zu: %s",
                                   name, sp->name, r + 1, why);
            }
    }
    for (size_t k = 0; k < dc->n_loadcases; k++) {
        const sl_loadcase_t *lc = &dc->loadcase[k];
        sl_loadcase_load_t l;
        snprintf(source, sizeof source, "load case '%.63s'", lc->name);
        st = sl_loadcase_ring_load(&dc->machine, lc, &l, diag);
        if (st == SL_OK) {
            sl_raceway_load_t load;
            sl_raceway_pass_ring_load(l.fa, l.fr, l.m, l.lambda, &load); /* Fr against M: the case's moment-angle */
            st = solve_point(p, source, &load, lc->fstat, diag);
        }
        if (st != SL_OK) {
            snprintf(why, sizeof why, "%.200s", diag ? diag->message : "");
            return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': %s: %s", name, source, why);
        }
    }
    return SL_OK;
}

/* p_max (Pa) at (fa, 0, m); a cold start (measured: a warm start from the bisection's solve before
 * takes more Newton steps than the solver's own start) */
static int pressure_at(const sl_roller_model_t *m, double fa, double mm, double *p, sl_diag_t *diag)
{
    sl_raceway_load_t load = {fa, 0.0, mm, 0.0, 0.0};
    sl_roller_result_t res;
    int st = sl_roller_solve(m, &load, NULL, &res, diag);
    *p = res.p_max;
    return st;
}

/* (p_max / p_lim)^2 - 1 at the load v along the diagram's line (fa or m, the other fixed) */
static int excess_at(const sl_roller_model_t *m, int moment, double fixed, double v, double *g, sl_diag_t *diag)
{
    double p;
    int st = pressure_at(m, moment ? fixed : v, moment ? v : fixed, &p, diag);
    *g = p * p / (m->p_limit * m->p_limit) - 1.0;
    return st;
}

/* the load x in [0, inf) where p_max(x) reaches p_lim along the load (fa or m, the other fixed),
 * p_max growing with x: the first guess from line contact's p^2 ~ load (Johnson eq. 4.45) at x0,
 * bracketed, then regula falsi (Illinois) on (p/p_lim)^2 - 1, nearly linear in x, to 1e-7 */
static int limit_along(const sl_roller_model_t *m, int moment, double fixed, double x0, double *x, sl_diag_t *diag)
{
    int st;
    double g0;
    if ((st = excess_at(m, moment, fixed, x0, &g0, diag)) != SL_OK)
        return st;
    double guess = g0 > -1.0 ? x0 / (g0 + 1.0) : 2.0 * x0; /* (p_lim / p)^2 x0 */
    double lo = 0.0, glo, hi = guess, ghi;
    if ((st = excess_at(m, moment, fixed, lo, &glo, diag)) != SL_OK)
        return st;
    if ((st = excess_at(m, moment, fixed, hi, &ghi, diag)) != SL_OK)
        return st;
    for (int i = 0; i < 60 && ghi < 0.0; i++) {
        lo = hi;
        glo = ghi;
        hi *= 1.5;
        if ((st = excess_at(m, moment, fixed, hi, &ghi, diag)) != SL_OK)
        return st;
    }
    int side = 0;
    for (int i = 0; i < 100 && hi - lo > 1e-7 * hi; i++) {
        double mid = hi - ghi * (hi - lo) / (ghi - glo), gm;
        if (!(mid > lo && mid < hi))
            mid = 0.5 * (lo + hi);
        if ((st = excess_at(m, moment, fixed, mid, &gm, diag)) != SL_OK)
        return st;
        if (fabs(gm) < 1e-9) {
            lo = hi = mid;
            break;
        }
        if (gm < 0.0) {
            lo = mid;
            glo = gm;
            if (side == -1)
                ghi *= 0.5; /* Illinois */
            side = -1;
        } else {
            hi = mid;
            ghi = gm;
            if (side == 1)
                glo *= 0.5;
            side = 1;
        }
    }
    *x = 0.5 * (lo + hi);
    return SL_OK;
}

/* the limiting load diagram at Fr = 0: the axial limit, then at each Fa the largest M at p_lim */
static int limit_diagram(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    sl_roller_pass_t *p = s->roller;
    const sl_roller_model_t *m = &p->model;
    double fs = dc->duty.application_factor, fa_end = 0.0, x0 = 1e5;
    int st = limit_along(m, 0, 0.0, x0, &fa_end, diag);
    for (int i = 0; st == SL_OK && i < SL_ROLLER_PASS_LIMIT_POINTS; i++) {
        p->limit_fa[i] = fa_end * (double)i / (double)(SL_ROLLER_PASS_LIMIT_POINTS - 1);
        if (i == SL_ROLLER_PASS_LIMIT_POINTS - 1)
            p->limit_m_pressure[i] = 0.0; /* the axial limit itself */
        else
            st = limit_along(m, 1, p->limit_fa[i], 0.25 * fa_end * m->r_ref, &p->limit_m_pressure[i], diag);
        p->limit_fa_required[i] = p->limit_fa[i] / fs; /* fs x load on the line: the line / fs */
        p->limit_m_required[i] = p->limit_m_pressure[i] / fs;
    }
    if (st != SL_OK) {
        char why[256];
        snprintf(why, sizeof why, "%.200s", diag ? diag->message : "");
        return sl_diag_set(diag, st, dc->path, 0, "sizing of bearing '%s': the limiting load diagram from the roller "
                           "raceway: %s", s->bearing->name, why);
    }
    p->n_limit = SL_ROLLER_PASS_LIMIT_POINTS;
    return SL_OK;
}

/* the life of each raceway over the duty from its damage per hour, combined by Lundberg and
 * Palmgren's line-contact exponent e = 9/8 (roller.h), beside the closed form L10 */
static void life_over_duty(sl_sizing_t *s, const double *damage_h)
{
    sl_roller_pass_t *p = s->roller;
    double inv = 0.0;
    for (int i = 0; i < SL_ROLLER_RACEWAYS; i++) {
        p->raceway_hours[i] = damage_h[i] > 0.0 ? 1.0 / damage_h[i] : INFINITY;
        if (damage_h[i] > 0.0)
            inv += pow(p->raceway_hours[i], -9.0 / 8.0); /* L = (sum L_k^(-9/8))^(-8/9) */
    }
    p->l10r_hours = inv > 0.0 ? pow(inv, -8.0 / 9.0) : INFINITY;
    double pe = s->equivalent_load, rev_h = s->revolutions_per_hour;
    p->l10_closed_hours = pe > 0.0 && rev_h > 0.0 ? 1e6 * pow(s->ratings.ca / pe, s->ratings.life_exponent) / rev_h
                                                   : INFINITY; /* ISO 281: L10 = (C/P)^p */
    p->life_difference = isfinite(p->l10r_hours) && isfinite(p->l10_closed_hours)
                             ? (p->l10r_hours / p->l10_closed_hours - 1.0) * 100.0 : NAN;
}

/* each row's load safety at the governing point, factor (p_lim / p_max)^2 as the raceway_pressure
 * check's (line contact: the line load grows as p^2), and its life, the row's raceways in series
 * with e = 9/8 (three-row: row r's raceways 2 r and 2 r + 1; crossed: the row's four) */
static void row_figures(sl_roller_pass_t *p)
{
    const sl_roller_model_t *m = &p->model;
    for (int r = 0; r < SL_ROLLER_MAX_ROWS; r++) {
        double pm = r < m->rows && p->pressure.valid ? p->pressure.result.row[r].p_max : 0.0;
        double sp = pm > 0.0 ? m->p_limit / pm : INFINITY;                 /* as sl_roller_result_t.safety_load */
        p->row_safety[r] = pm > 0.0 ? p->pressure.factor * (sp * sp) : INFINITY;
        int crossed = m->g.arrangement == SL_ROLLER_CROSSED, first = crossed ? 0 : 2 * r, n = crossed ? 4 : 2;
        double inv = 0.0;
        for (int i = first; r < m->rows && i < first + n; i++)
            if (isfinite(p->raceway_hours[i]))
                inv += pow(p->raceway_hours[i], -9.0 / 8.0); /* L = (sum L_k^(-9/8))^(-8/9), as l10r */
        p->row_hours[r] = inv > 0.0 ? pow(inv, -8.0 / 9.0) : INFINITY;
    }
}

/* the closed form's safety at a working load (bearing.h sl_bearing_state_safety: the maker's curve
 * by the series' rule, or C0a / generic P0), NAN where the rule refuses */
static double closed_safety(const sl_sizing_t *s, double fa, double fr, double m)
{
    sl_bearing_static_t out;
    if (sl_bearing_state_safety(s->bearing, &s->rule, s->ratings.c0a, fa, fr, m, &out, NULL) != SL_OK)
        return NAN;
    return out.safety;
}

/* the annex's figures: the closed form against the distribution on the same bearing (roller_pass.h) */
static void closed_forms(sl_sizing_t *s)
{
    sl_roller_pass_t *p = s->roller;
    const sl_bearing_t *b = s->bearing;
    const sl_roller_point_t *pt = &p->pressure;
    double unit = 1e5; /* N, N m: the rays' unit loads (the safety along a ray is the multiple of it) */
    p->annex_curve = b->n_curve >= 2;
    p->annex_safety_dist = pt->factor * pt->result.safety_load;
    p->annex_safety_closed = closed_safety(s, pt->fa, hypot(pt->fr, pt->fr_t), pt->m);
    p->annex_fa_closed = closed_safety(s, unit, 0.0, 0.0) * unit;
    p->annex_m_closed = closed_safety(s, 0.0, 0.0, unit) * unit;
    p->annex_fa_dist = p->limit_fa[p->n_limit - 1];
    p->annex_m_dist = p->limit_m_pressure[0];
    double dpw = b->pitch_diameter;
    p->annex_k_dist = p->annex_fa_dist * dpw / p->annex_m_dist;       /* Fa_lim = k M_lim / Dpw */
    p->annex_k_closed = p->annex_fa_closed * dpw / p->annex_m_closed;
    p->annex_safety_ratio = p->annex_safety_closed / p->annex_safety_dist;
    p->annex_fa_ratio = p->annex_fa_dist / p->annex_fa_closed;
    p->annex_m_ratio = p->annex_m_dist / p->annex_m_closed;
    const sl_roller_row_t *a = &p->model.g.row[0], *t = &p->model.g.row[1];
    int twin = p->model.g.arrangement == SL_ROLLER_THREE_ROW && a->roller_diameter == t->roller_diameter &&
               a->roller_length == t->roller_length && a->rollers == t->rollers && a->pitch_diameter == t->pitch_diameter;
    /* Harris's rigid-ring integral for line contact without play (test_roller.c): Qmax = 2 pi M / (Z Dpw I),
     * I = int_{-pi/2}^{pi/2} cos^(19/9) = sqrt(pi) Gamma(14/9) / Gamma(37/18), against Fa / Z: k = 2 pi / I */
    p->annex_k_rigid = twin ? 2.0 * SL_PI / (sqrt(SL_PI) * tgamma(14.0 / 9.0) / tgamma(37.0 / 18.0)) : NAN;
    p->annex_clearance = -INFINITY;
    for (int r = 0; r < p->model.rows; r++)
        p->annex_clearance = fmax(p->annex_clearance, p->model.g.row[r].clearance);
    if (p->annex_curve) { /* the maker's curve as drawn */
        p->annex_n_line = b->n_curve;
        for (size_t k = 0; k < b->n_curve; k++) {
            p->annex_line_fa[k] = b->curve[k].fa;
            p->annex_line_m[k] = b->curve[k].m;
        }
    } else { /* C0a = |Fa| + k M / Dpw at Fr = 0: a straight line */
        p->annex_n_line = 2;
        p->annex_line_fa[0] = 0.0;
        p->annex_line_m[0] = p->annex_m_closed;
        p->annex_line_fa[1] = p->annex_fa_closed;
        p->annex_line_m[1] = 0.0;
    }
    p->annex_valid = pt->valid && p->n_limit > 0 && isfinite(p->annex_safety_ratio) && isfinite(p->annex_fa_ratio) &&
                     isfinite(p->annex_m_ratio) && isfinite(p->annex_k_dist) && isfinite(p->annex_k_closed);
}

/* the element and slice loads at the governing point (the report's distribution) */
static int governing_loads(sl_roller_pass_t *p)
{
    const sl_roller_model_t *m = &p->model;
    const sl_roller_result_t *res = &p->pressure.result;
    for (int r = 0; r < m->rows; r++)
        sl_roller_elements(m, r, &res->disp, p->q[r]);
    int row = res->p_max_row, j = res->row[row].p_max_roller, ns = m->slices;
    double *q = malloc((size_t)m->row[row].z * (size_t)ns * sizeof *q);
    if (!q)
        return SL_ENOMEM;
    sl_roller_slices(m, row, &res->disp, q);
    p->slice_row = row;
    p->slice_roller = j;
    p->slice_loaded_length = 0.0;
    for (int k = 0; k < ns; k++) {
        p->slice_q[k] = q[j * ns + k];
        p->slice_p[k] = sl_roller_pressure(m, row, p->slice_q[k]);
        if (p->slice_q[k] > 0.0)
            p->slice_loaded_length += m->row[row].width;
    }
    free(q);
    sl_raceway_load_t f = sl_raceway_pass_factored(&(sl_raceway_load_t){p->pressure.fa, p->pressure.fr,
                                                                        p->pressure.m, p->pressure.fr_t, 0.0},
                                                   p->pressure.factor);
    p->pea_closed = sl_roller_pea_closed(m, &f);
    return SL_OK;
}

/* the governing point of a check (raceway_pass.h's form) */
static void governed_by(sl_check_t *c, const sl_dutycycle_t *dc, const sl_roller_point_t *pt)
{
    if (pt->valid)
        sl_raceway_pass_governed_by(c, dc, &(sl_raceway_pass_governing_t){pt->source, pt->at_sample, pt->cycle,
                                    pt->phase, pt->sample, pt->time, pt->fa, pt->fr, pt->fr_t, pt->m, pt->factor});
}

static const char *row_word(sl_roller_row_kind_t k)
{
    static const char *const w[] = {"main axial row", "retaining row", "radial row", "crossed row"};
    return w[k];
}

/* the case-core check at each row's governing slice (roller.h sl_roller_case_check); the row that
 * needs the deepest case decides (one given case depth for every raceway) */
static void case_depth_check(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    sl_roller_pass_t *p = s->roller;
    const sl_roller_model_t *m = &p->model;
    p->case_governing = -1;
    if (m->g.case_depth > 0.0 && m->g.core_yield > 0.0) {
        p->has_case = 1;
        for (int r = 0; r < m->rows; r++) {
            if (!p->row_peak[r].valid)
                continue;
            if (sl_roller_case_check(m, r, p->row_peak[r].result.row[r].line_max, &p->case_row[r], NULL) != SL_OK)
                continue; /* validated: case depth and core strength given, a row, a finite line load */
            int g = p->case_governing;
            if (g < 0 || p->case_row[r].c.required_depth > p->case_row[g].c.required_depth)
                p->case_governing = r;
        }
    }
    if (p->case_governing < 0) {
        size_t depth = s->n_checks;
        sl_sizing_add_not_verified(s, SL_CHECK_RACEWAY_CASE_DEPTH, "raceway case depth (case-core)",
                                   m->g.case_depth > 0.0 ? "the core strength (<raceway> core-strength)"
                                   : m->g.core_yield > 0.0 ? "the case depth (<raceway> case-depth)"
                                                           : "the case depth and core strength (<raceway> case-depth, "
                                                             "core-strength)");
        if (s->n_checks > depth) /* the unit of its kind: a depth */
            snprintf(s->check[depth].unit, sizeof s->check[depth].unit, "m");
        return;
    }
    int r = p->case_governing;
    const sl_roller_case_t *k = &p->case_row[r];
    const sl_roller_point_t *pt = &p->row_peak[r];
    char basis[256];
    snprintf(basis, sizeof basis, "Tresca shear under the line contact (Hertz, plane strain) reaches the core's "
             "Rp0.2/2 = %.0f MPa; max %.0f MPa at %.2f mm, %s's largest line load %.4g N/mm (p0 %.0f MPa, b %.3f mm) at "
             "%.3g x load", k->c.tau_core * 1e-6, k->c.tau_max * 1e-6, k->c.z_tau_max * 1e3,
             row_word(m->row[r].kind), k->line_load * 1e-3, k->p0 * 1e-6, k->b * 1e3, pt->factor);
    sl_check_t *c = sl_sizing_push_check(s, SL_CHECK_RACEWAY_CASE_DEPTH, "raceway case depth (case-core)",
                                         k->c.required_depth, k->c.given_depth, "m",
                                         k->c.required_depth / k->c.given_depth, basis);
    governed_by(c, dc, pt);
}

/* the loaded contact's reach of row r at the row's peak and at the governing point, the further */
static void row_reach(sl_roller_pass_t *p, int r)
{
    sl_roller_reach_t at_peak, at_pressure;
    sl_roller_reach(&p->model, r, &p->row_peak[r].result.disp, &at_peak);
    at_pressure = at_peak;
    if (p->pressure.valid)
        sl_roller_reach(&p->model, r, &p->pressure.result.disp, &at_pressure);
    p->reach_at_peak[r] = at_peak.reach >= at_pressure.reach;
    p->reach[r] = p->reach_at_peak[r] ? at_peak : at_pressure;
    const sl_roller_row_model_t *w = &p->model.row[r];
    p->trunc_required[r] = 2.0 * p->reach[r].reach + w->axial_play; /* the contact shifted by the play */
}

/* the roller's analogue of the ball's truncation (roller_pass.h): 2 a + e <= W per loaded row */
static void truncation_check(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    sl_roller_pass_t *p = s->roller;
    const sl_roller_model_t *m = &p->model;
    int missing = -1;
    p->trunc_governing = -1;
    for (int r = 0; r < m->rows; r++) {
        if (!p->row_peak[r].valid || !(p->row_peak[r].result.row[r].line_max > 0.0))
            continue; /* an unloaded row touches no edge */
        if (!(m->row[r].raceway_width > 0.0)) {
            missing = missing < 0 ? r : missing;
            continue;
        }
        row_reach(p, r);
        int g = p->trunc_governing;
        if (g < 0 || p->trunc_required[r] / m->row[r].raceway_width >
                     p->trunc_required[g] / m->row[g].raceway_width)
            p->trunc_governing = r;
    }
    if (missing >= 0 || p->trunc_governing < 0) {
        char needs[160];
        snprintf(needs, sizeof needs, "the raceway width of the %s (<row> raceway-width; axial-play optional)",
                 missing >= 0 ? row_word(m->row[missing].kind) : "loaded rows");
        p->trunc_governing = -1;
        sl_sizing_add_not_verified(s, SL_CHECK_RACEWAY_TRUNCATION, "raceway truncation (roller / edge)", needs);
        return;
    }
    p->has_width = 1;
    int r = p->trunc_governing;
    const sl_roller_row_model_t *w = &m->row[r];
    const sl_roller_reach_t *a = &p->reach[r];
    const sl_roller_point_t *pt = p->reach_at_peak[r] ? &p->row_peak[r] : &p->pressure;
    double margin = 0.5 * (w->raceway_width - p->trunc_required[r]);
    char basis[256];
    snprintf(basis, sizeof basis, "ISO 281 Lwe: %s loaded 2 x %.2f + play %.2f mm%s <= width %.2f mm at %.3g x load; "
             "its end %.2f mm %s the edge, p at the end %.0f MPa = %.2f p_max (a straight roller: 1, its edge stress)",
             row_word(w->kind), a->reach * 1e3, w->axial_play * 1e3, m->g.row[r].has_axial_play ? "" : " (W - L)",
             w->raceway_width * 1e3, pt->factor, fabs(margin) * 1e3, margin >= 0.0 ? "inside" : "over",
             a->pressure * 1e-6, a->pressure / pt->result.row[r].p_max);
    double ratio = p->trunc_required[r] / w->raceway_width; /* the ball's truncation: a ratio against 1 */
    sl_check_t *c = sl_sizing_push_check(s, SL_CHECK_RACEWAY_TRUNCATION, "raceway truncation (roller / edge)", ratio,
                                         1.0, "", ratio, basis);
    governed_by(c, dc, pt);
}

static void raceway_checks(const sl_dutycycle_t *dc, sl_sizing_t *s)
{
    sl_roller_pass_t *p = s->roller;
    char basis[256];
    if (p->pressure.valid) {
        const sl_roller_point_t *pt = &p->pressure;
        const sl_roller_result_t *res = &pt->result;
        double sl = res->safety_load; /* (p_lim / p_max)^2 at factor x load */
        snprintf(basis, sizeof basis, "roller slices (ISO/TS 16281 line contact, rigid rings) at fs x load: p_max <= "
                 "p_lim, as the safety on the load fs (p_lim/p_max)^2 >= fs; p_lim %.0f MPa, p_max %.0f MPa (%s), "
                 "line load %.4g N/mm; every sample, spectrum row and load case", p->model.p_limit * 1e-6,
                 res->p_max * 1e-6, row_word(p->model.row[res->p_max_row].kind),
                 res->row[res->p_max_row].line_max * 1e-3);
        sl_check_t *c = sl_sizing_push_check(s, SL_CHECK_RACEWAY_PRESSURE, "raceway contact pressure (distribution)",
                                   pt->factor * sl, pt->factor, "", utilisation(res), basis);
        governed_by(c, dc, pt);
    }
    case_depth_check(dc, s);
    truncation_check(dc, s);
}

/* the closed-form static checks become labelled cross-checks; the verdict is taken again
 * (raceway_pass.c's, for the roller pass) */
static void closed_form_cross_checks(sl_sizing_t *s)
{
    s->pass = 1;
    for (size_t k = 0; k < s->n_checks; k++) {
        sl_check_t *c = &s->check[k];
        if (sl_sizing_check_replaced_by_raceway(c)) {
            char name[sizeof c->name];
            snprintf(name, sizeof name, "%s", c->name);
            snprintf(c->name, sizeof c->name, "%.90s (cross-check)", name);
            c->cross_check = 1;
        }
        if (!c->cross_check && !c->not_verified && !c->pass)
            s->pass = 0;
    }
}

int sl_roller_pass_finish(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    sl_roller_pass_t *p = s->roller;
    double damage_h[SL_ROLLER_RACEWAYS] = {0};
    for (size_t c = 0; c < p->n_cycles; c++) {
        sl_roller_cycle_t *cy = &p->cycle[c];
        if (!s->cycle[c].in_duty || !cy->valid)
            continue;
        consider(p, &cy->governing);
        for (int r = 0; r < p->model.rows; r++)
            consider_row(p, r, &cy->row_peak[r]);
        double w = sl_sizing_cycles_per_hour(dc, c);
        for (int i = 0; i < SL_ROLLER_RACEWAYS; i++)
            damage_h[i] += w * cy->damage[i];
    }
    int st = static_points(dc, s, damage_h, diag);
    if (st != SL_OK)
        return st;
    if (p->pressure.valid && governing_loads(p) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "sizing of bearing '%s': out of memory for the slices",
                           s->bearing->name);
    if (!s->acc->study && (st = limit_diagram(dc, s, diag)) != SL_OK) /* drawn, not checked: not in a study */
        return st;
    life_over_duty(s, damage_h);
    row_figures(p);
    if (p->pressure.valid && !s->acc->study) /* the annex: against the limiting load diagram, drawn only */
        closed_forms(s);
    raceway_checks(dc, s);
    closed_form_cross_checks(s);
    sl_sizing_note(s, p->has_width ? "roller raceway given: the static verdict is the slice distribution's (raceway_pressure, "
                               "every sample solved; raceway_case_depth from the line contact's shear; "
                               "raceway_truncation from the raceway width); C0a/P0 or the maker's curve is a "
                               "cross-check"
                             : "roller raceway given: the static verdict is the slice distribution's (raceway_pressure, "
                               "every sample solved; raceway_case_depth from the line contact's shear); C0a/P0 or the "
                               "maker's curve is a cross-check; truncation not verified (no raceway width given)");
    if (isfinite(p->life_difference)) {
        char text[256];
        int curve = dc->duty.life_basis == SL_LIFE_SERVICE_CURVE;
        snprintf(text, sizeof text, "life from the roller loads (ISO/TS 16281 slice method, Qc from the geometry, "
                 "information): L10r %.4g h against the closed form L10 %.4g h (%+.1f %%); the verdict takes %s",
                 p->l10r_hours, p->l10_closed_hours, p->life_difference,
                 curve ? "the maker's service-life curve" : "the closed form");
        sl_sizing_note(s, text);
    }
    return SL_OK;
}
