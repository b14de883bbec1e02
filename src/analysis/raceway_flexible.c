/* SPDX-License-Identifier: Apache-2.0 */
/* raceway_flexible.c — the raceway's governing points on the flexible rings of the bearing's
 * <structure> (raceway_pass.h, sl_raceway_pass_flexible; ring.h): "with this structure".  The
 * rigid screen (every sample, spectrum row and load case) keeps its SL_RACEWAY_PASS_CANDIDATES
 * largest utilisations (a cycle's: the largest of each phase and sixteenth of it); each is
 * re-solved on the flexible rings and the governing points are chosen among them: a soft sector
 * can make a point govern that the rigid rings rank lower. */
#include "raceway_pass.h"

#include "bearing.h"
#include "base.h"
#include "ring.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

/* the flexible solution into a point's result, its contact figures as raceway.c's result_from */
static void flexible_result(const sl_raceway_model_t *m, const sl_ring_result_t *f, sl_raceway_result_t *r)
{
    r->disp = f->disp;
    r->q_max = f->q_max;
    r->q_max_ball = f->q_max_ball;
    r->q_max_pair = f->q_max_pair;
    r->q_max_psi = f->q_max_psi;
    r->contact_angle = f->contact_angle;
    sl_raceway_result_contact(m, r);
    r->truncated = f->truncated;
    r->truncation = f->truncation;
    r->reach = f->reach;
    r->reach_is_bound = 0;
    r->residual = f->residual;
}

/* the flexible rings' model at the load frames seen so far: each ring's structure turned to the
 * load's (ring.h sl_ring_frame_angle), remade only when a structure's angle changes, from the
 * candidate's rings prepared once (sl_flexible_rings_t; ring.h sl_ring_prep_t: the systems factored,
 * a ring the same all round solved once) */
typedef struct {
    sl_flexible_rings_t *fr;         /* the candidate's rings (sl_flexible_rings_get) */
    sl_ring_model_t model;
    int have;
    double angle[2];
} point_rings_t;

static int rings_at(sl_raceway_pass_t *p, point_rings_t *pr, const sl_raceway_point_t *pt, sl_diag_t *diag)
{
    double angle[2];
    for (int k = 0; k < 2; k++) angle[k] = sl_ring_frame_angle(&pr->fr->rings[k], pt->direction, pt->slew);
    if (pr->have && angle[0] == pr->angle[0] && angle[1] == pr->angle[1]) return SL_OK;
    if (pr->have) sl_ring_model_free(&pr->model);
    pr->have = 0;
    int st = sl_ring_model_init_prep(&pr->model, &p->model, &pr->fr->prep, angle, diag);
    if (st != SL_OK) return st;
    pr->have = 1;
    pr->angle[0] = angle[0], pr->angle[1] = angle[1];
    return SL_OK;
}

static int solve_at(sl_raceway_pass_t *p, point_rings_t *fr, sl_raceway_point_t *pt, double *q1, double *q2,
                    sl_diag_t *diag)
{
    if (!pt->valid) return SL_OK;
    int st = rings_at(p, fr, pt, diag);
    if (st != SL_OK) return st;
    sl_raceway_load_t load = {pt->fa, pt->fr, pt->m, pt->fr_t, 0.0}; /* in its frame: psi = 0 the pressed side */
    sl_raceway_load_t factored = sl_raceway_pass_factored(&load, pt->factor);
    sl_ring_result_t f;
    st = sl_ring_solve(&p->model, &fr->model, &factored, &f, q1, q2, NULL, NULL, diag);
    if (st != SL_OK) return st;
    flexible_result(&p->model, &f, &pt->result);
    p->flexible_deflection = fmax(p->flexible_deflection, fmax(f.deflection_max[0], f.deflection_max[1]));
    return SL_OK;
}

static void deflection_check(const sl_dutycycle_t *dc, sl_sizing_t *s, const sl_raceway_pass_t *p)
{
    static const char name[] = "structure deflection (flexible rings)";
    const sl_ring_structure_t *st = &s->bearing->structure;
    (void)dc;
    if (!(st->permissible_deflection > 0.0)) {
        sl_sizing_add_not_verified(s, SL_CHECK_STRUCTURE_DEFLECTION, name,
                                   "the maker's permissible deflection (<structure> permissible-deflection)");
        return;
    }
    sl_check_t *c = sl_sizing_new_check(s);
    if (!c) return;
    snprintf(c->id, sizeof c->id, "%s", SL_CHECK_STRUCTURE_DEFLECTION);
    snprintf(c->name, sizeof c->name, "%s", name);
    c->value = p->flexible_deflection;
    c->limit = st->permissible_deflection;
    snprintf(c->unit, sizeof c->unit, "m");
    c->utilisation = c->value / c->limit;
    c->pass = c->utilisation <= 1.0 + 1e-12; /* sizing.c's invariant */
    snprintf(c->basis, sizeof c->basis, "the largest axial deflection of a ring's seat on its structure (ring.h) at "
             "the governing loads x fs; permissible %.3g mm (%.120s)", c->limit * 1e3,
             st->deflection_source[0] ? st->deflection_source : "source not given");
}

int sl_raceway_pass_flexible(const sl_dutycycle_t *dc, sl_sizing_t *s, sl_diag_t *diag)
{
    sl_raceway_pass_t *p = s->raceway;
    p->flexible = 0;
    p->flexible_deflection = 0.0;
    if (!s->bearing->has_structure) return SL_OK;
    point_rings_t rm = {0};
    int st = sl_flexible_rings_get(s, &rm.fr, diag);
    if (st != SL_OK) {
        sl_diag_default_file(diag, dc->path);
        return st;
    }
    p->flexible_rigid_q_max = p->pressure.result.q_max;
    p->flexible_moved = 0;
    snprintf(p->flexible_rigid_source, sizeof p->flexible_rigid_source, "%s", p->pressure.source);
    /* the rigid screen's candidates on the flexible rings: the governing ones among them */
    sl_raceway_candidates_t *cand = &p->acc->pass;
    int best = -1, best_peak = -1;
    for (int i = 0; st == SL_OK && i < cand->n; i++) {
        st = solve_at(p, &rm, &cand->point[i], NULL, NULL, diag);
        const sl_raceway_result_t *c = &cand->point[i].result;
        if (best < 0 || 1.0 / c->safety_load > 1.0 / cand->point[best].result.safety_load) best = i;
        if (best_peak < 0 || c->p_max > cand->point[best_peak].result.p_max) best_peak = i;
    }
    if (st == SL_OK && best >= 0) {
        sl_raceway_point_t *g = &cand->point[best];
        p->flexible_moved = strcmp(g->source, p->pressure.source) != 0;
        p->pressure = *g;
        p->peak = cand->point[best_peak];
    }
    if (st == SL_OK) /* the report's element loads: the flexible ones (the same solve again, for q1, q2) */
        st = solve_at(p, &rm, &p->pressure, p->q1, p->q2, diag);
    if (st == SL_OK && best_peak < 0) st = solve_at(p, &rm, &p->peak, NULL, NULL, diag);
    if (st == SL_OK) st = solve_at(p, &rm, &p->truncation, NULL, NULL, diag);
    for (int i = 0; st == SL_OK && i < cand->n; i++) /* a candidate's ellipse may reach farther */
        if (p->model.g.edge_angle_inner > 0.0 || p->model.g.edge_angle_outer > 0.0)
            if (!p->truncation.valid || cand->point[i].result.reach > p->truncation.result.reach)
                p->truncation = cand->point[i];
    if (rm.have) sl_ring_model_free(&rm.model); /* the rings were validated by their preparation */
    if (st == SL_ECHECK) st = SL_EINTERNAL; /* no equilibrium found: not a verdict on the bearing */
    if (st != SL_OK) {
        sl_diag_default_file(diag, dc->path);
        return st;
    }
    if (p->peak.valid && p->model.g.core_yield > 0.0) { /* the case-core check at the flexible peak */
        sl_diag_t d;
        p->has_case = sl_raceway_case_check(&p->model, &p->peak.result, &p->case_check, &d) == SL_OK;
    }
    p->flexible = 1;
    deflection_check(dc, s, p);
    sl_sizing_notef(s, "with this structure: the raceway checks on the flexible rings (ring.h) at the rigid "
             "screen's %d largest utilisations; q_max %.4g kN, %.3g x the rigid rings' %.4g kN", cand->n,
             p->pressure.result.q_max * 1e-3,
             p->flexible_rigid_q_max > 0.0 ? p->pressure.result.q_max / p->flexible_rigid_q_max : 1.0,
             p->flexible_rigid_q_max * 1e-3);
    char frames[96] = "";
    for (int k = 0; k < 2; k++) /* where each ring's structure stays (ring.h): the loads turn over it */
        if (s->bearing->structure.ring[k].kind != SL_RING_RIGID)
            snprintf(frames + strlen(frames), sizeof frames - strlen(frames), "%s%s ring: %s", frames[0] ? ", " : "",
                     k ? "outer" : "inner",
                     s->bearing->structure.ring[k].frame == SL_RING_FRAME_LOWER ? "undercarriage" : "upper carriage");
    sl_sizing_notef(s, "with this structure: the rings' structures stay with their frames (%s); their "
             "angles from the boom's side at q1 = 0", frames);
    if (p->flexible_moved) {
        sl_sizing_notef(s, "with this structure the raceway pressure is governed by %.80s, not by the rigid "
                 "rings' %.80s", p->pressure.source, p->flexible_rigid_source);
    }
    return SL_OK;
}

/* ---------------------------------------------------------------- the bolts on the flexible rings */

/* ring k varies around (a table or a wavy face): its orientation to the load counts */
static int ring_varies(const sl_ring_t *r) { return sl_ring_frame_angle(r, 1.0, 0.0) != 0.0; }

int sl_flexible_rings_get(const sl_sizing_t *s, sl_flexible_rings_t **rings, sl_diag_t *diag)
{
    sl_raceway_pass_t *p = s->raceway;
    *rings = NULL;
    if (!p || !s->bearing->has_structure)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "the flexible rings need a <raceway> with a <structure>");
    if (p->rings) {
        *rings = p->rings;
        return SL_OK;
    }
    const sl_ring_structure_t *str = &s->bearing->structure;
    sl_flexible_rings_t *fr = calloc(1, sizeof *fr);
    if (!fr) return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory for the flexible rings");
    fr->structure = str;
    int st = sl_ring_structure_open(str, &fr->rings, diag);
    if (st == SL_OK) st = sl_ring_prep_init(&fr->prep, &p->model, &fr->rings[0], &fr->rings[1], diag);
    fr->prepared = st == SL_OK;
    if (st != SL_OK) {
        sl_flexible_rings_free(fr);
        return st;
    }
    p->rings = fr;
    *rings = fr;
    return SL_OK;
}

void sl_flexible_rings_free(sl_flexible_rings_t *fr)
{
    if (!fr) return;
    for (int k = 0; k < 2; k++)
        for (int t = 0; fr->mapped[k] && t < fr->turns; t++) sl_ring_bolt_map_free(&fr->map[k][t]);
    for (int t = 0; fr->bolts_made && t < fr->turns; t++) sl_ring_model_free(&fr->model[t]);
    if (fr->prepared) sl_ring_prep_free(&fr->prep);
    sl_ring_structure_close(fr->structure, fr->rings); /* NULL rings: nothing */
    free(fr);
}

/* circle k's bolts (*c) on its ring *ring (inner 0, outer 1) when that ring is flexible: level 1 (a
 * beam on its structure) or level 2 (a condensed matrix: its bolts from its bolt block, rings_bolts) */
static int circle_on(const sl_bearing_t *b, int k, sl_bearing_bolts_t *c, int *ring)
{
    const sl_ring_structure_t *str = &b->structure;
    sl_bearing_bolts_of(b, k, c);
    *ring = c->present && strcmp(c->ring, "inner") == 0 ? 0 : 1;
    return c->present && (str->ring[*ring].kind == SL_RING_BEAM || str->condensed[*ring][0]) && c->count > 0 &&
           c->circle > 0.0;
}

/* the bolts' part of the candidate's rings: the circles on a level-1 ring or on a level-2 ring whose
 * bolt block has the circle's count of bolts (else the rigid ring's formula, sizing_flexible_bolts_note
 * says why), and the models at the orientations, made once (none when no circle is on them) */
static int rings_bolts(const sl_sizing_t *s, sl_flexible_rings_t *fr, sl_diag_t *diag)
{
    if (fr->bolts_made) return SL_OK;
    int on[2] = {0, 0}, st = SL_OK;
    for (int k = 0; k < 2; k++) {
        sl_bearing_bolts_t c;
        on[k] = circle_on(s->bearing, k, &c, &fr->ring[k]);
        fr->count[k] = c.present ? c.count : 0;
        fr->circle[k] = c.present ? c.circle : 0.0;
        fr->level2[k] = on[k] && fr->structure->condensed[fr->ring[k]][0];
        fr->block[k] = fr->level2[k] && fr->rings[fr->ring[k]].bolt_nodes == c.count;
        if (fr->level2[k] && !fr->block[k]) on[k] = 0;
    }
    int turns = 0;
    if (on[0] || on[1]) turns = ring_varies(&fr->rings[0]) || ring_varies(&fr->rings[1]) ? SL_FLEXIBLE_BOLT_TURNS : 1;
    for (int t = 0; t < turns && st == SL_OK; t++) {
        double a = 2.0 * SL_PI * t / turns; /* the load's pressed side at a in both structures' frames */
        fr->angle[t][0] = fr->angle[t][1] = a;
        st = sl_ring_model_init_prep(&fr->model[t], &s->raceway->model, &fr->prep, fr->angle[t], diag);
        if (st != SL_OK) { /* none kept: the next caller makes them again */
            for (int u = 0; u < t; u++) sl_ring_model_free(&fr->model[u]);
            return st;
        }
    }
    fr->on[0] = on[0], fr->on[1] = on[1];
    fr->turns = turns;
    fr->bolts_made = 1;
    return SL_OK;
}

/* the most loaded bolt of circle k at turn t from the balls' forces g: a level-2 ring's bolt block
 * (ring.h sl_ring_condensed_bolt_forces: F_b = sum_n T_bn g_n), else the level-1 ring's forces at
 * points angles (ring.h sl_ring_prep_bolt_forces; force[points] or NULL) */
static int circle_bolt_force(const sl_flexible_rings_t *rs, const sl_raceway_model_t *mod, int k, int t,
                             const sl_raceway_load_t *load, const double *g, int points, double *force,
                             double *force_max, double *psi, sl_diag_t *diag)
{
    int ring = rs->ring[k];
    if (rs->block[k])
        return sl_ring_condensed_bolt_forces(&rs->rings[ring], mod, rs->angle[t][ring], g, NULL, force_max, psi, diag);
    return sl_ring_prep_bolt_forces(&rs->prep, ring, mod, rs->angle[t][ring], load, g, rs->count[k], rs->circle[k],
                                    points, force, force_max, psi, diag);
}

int sl_flexible_bolts_open(const sl_sizing_t *s, sl_flexible_bolts_t *fb, sl_diag_t *diag)
{
    memset(fb, 0, sizeof *fb);
    const sl_bearing_t *b = s->bearing;
    if (!b->has_structure || !s->raceway || !b->has_bolts) return SL_OK;
    int any = 0, ring;
    for (int k = 0; k < 2; k++) { /* no ring read unless a circle is on a level-1 ring */
        sl_bearing_bolts_t c;
        any |= circle_on(b, k, &c, &ring);
    }
    if (!any) return SL_OK;
    sl_flexible_rings_t *fr;
    int st = sl_flexible_rings_get(s, &fr, diag);
    if (st == SL_OK) st = rings_bolts(s, fr, diag);
    if (st != SL_OK) return st;
    fb->fr = fr;
    fb->on[0] = fr->on[0], fb->on[1] = fr->on[1];
    fb->turns = fr->turns;
    return SL_OK;
}

int sl_flexible_bolts_force(sl_flexible_bolts_t *fb, const sl_sizing_t *s, int k, double fa, double fr, double m,
                            double factor, double *force, sl_diag_t *diag)
{
    const sl_flexible_rings_t *rs = fb->fr;
    const sl_raceway_model_t *mod = &s->raceway->model;
    double g[SL_RACEWAY_MAX_BALLS];
    sl_raceway_load_t load = {fa, fr, fabs(m), 0.0, 0.0}; /* psi = 0 the side M presses down */
    *force = -INFINITY;
    for (int t = 0; t < fb->turns; t++) {
        sl_ring_result_t r;
        int st = sl_ring_solve(mod, &rs->model[t], &load, &r, NULL, NULL, NULL, g, diag);
        if (st == SL_ECHECK) st = SL_EINTERNAL; /* no equilibrium found: not a verdict on the bearing */
        if (st != SL_OK) return st;
        double f, psi;
        st = circle_bolt_force(rs, mod, k, t, &load, g, 1440, NULL, &f, &psi, diag);
        if (st != SL_OK) return st;
        *force = fmax(*force, f);
        if (f * factor > fb->top[k] || !(fb->top_factor[k] > 0.0)) {
            fb->top[k] = f * factor, fb->top_factor[k] = factor;
            fb->top_load[k] = load, fb->top_turn[k] = t;
        }
    }
    return SL_OK;
}

void sl_flexible_bolts_close(const sl_sizing_t *s, sl_flexible_bolts_t *fb)
{
    (void)s; /* the rings are the candidate's (sl_flexible_rings_t), freed with its raceway pass */
    fb->fr = NULL;
    fb->on[0] = fb->on[1] = 0;
    fb->turns = 0;
}

/* circle k's lift-off at a level-2 ring's bolt block (ring.h sl_ring_condensed_lift_off): the block's
 * forces at the governing load and turn, times its factor (linear in the balls' forces); the face's
 * opening is found, its redistribution not iterated (the block is linear: lift->block says so) */
static int block_lift_off(const sl_flexible_bolts_t *fb, const sl_sizing_t *s, int k, double f_open,
                          sl_flexible_lift_t *lift, sl_diag_t *diag)
{
    const sl_flexible_rings_t *rs = fb->fr;
    const sl_raceway_model_t *mod = &s->raceway->model;
    int t = fb->top_turn[k], ring = rs->ring[k];
    const sl_ring_t *rg = &rs->rings[ring];
    double g[SL_RACEWAY_MAX_BALLS], psi, fac = fb->top_factor[k];
    double *f = malloc(sizeof(double) * (size_t)rg->bolt_nodes);
    if (!f) return SL_ENOMEM;
    sl_ring_result_t r;
    int st = sl_ring_solve(mod, &rs->model[t], &fb->top_load[k], &r, NULL, NULL, NULL, g, diag);
    if (st == SL_OK)
        st = sl_ring_condensed_bolt_forces(rg, mod, rs->angle[t][ring], g, f, &lift->force_linear, &psi, diag);
    if (st == SL_OK) {
        for (int i = 0; i < rg->bolt_nodes; i++) f[i] *= fac; /* the rigid path's scaling: the check's load */
        lift->force_linear *= fac;
        lift->force = lift->force_linear;
        lift->block = 1;
        st = sl_ring_condensed_lift_off(rg, rs->angle[t][ring], f, f_open, &lift->arc, &lift->span, &lift->centre,
                                        diag);
    }
    free(f);
    return st == SL_ECHECK ? SL_EINTERNAL : st;
}

int sl_flexible_bolts_lift_off(const sl_flexible_bolts_t *fb, const sl_sizing_t *s, int k, double f_open, double phi,
                               sl_flexible_lift_t *lift, sl_diag_t *diag)
{
    memset(lift, 0, sizeof *lift);
    if (!fb->on[k] || !(fb->top_factor[k] > 0.0))
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "lift-off: no governing bolt load");
    if (fb->fr->block[k])
        return block_lift_off(fb, s, k, f_open, lift, diag);
    const sl_flexible_rings_t *rs = fb->fr;
    const sl_raceway_model_t *mod = &s->raceway->model;
    enum { POINTS = 1440 };
    double g[SL_RACEWAY_MAX_BALLS], f[POINTS], psi;
    int t = fb->top_turn[k], ring = rs->ring[k];
    sl_ring_result_t r;
    int st = sl_ring_solve(mod, &rs->model[t], &fb->top_load[k], &r, NULL, NULL, NULL, g, diag);
    if (st == SL_OK)
        st = sl_ring_prep_bolt_forces(&rs->prep, ring, mod, rs->angle[t][ring], &fb->top_load[k], g, rs->count[k],
                                      rs->circle[k], POINTS, f, &lift->force_linear, &psi, diag);
    if (st != SL_OK) return st == SL_ECHECK ? SL_EINTERNAL : st;
    double fac = fb->top_factor[k];
    for (int i = 0; i < POINTS; i++) f[i] *= fac; /* the rigid path's scaling: the check's load */
    lift->force_linear *= fac;
    lift->force = lift->force_linear;
    st = sl_ring_lift_off(f, POINTS, f_open, &lift->arc, &lift->span, &lift->centre, diag);
    if (st != SL_OK || !(lift->arc > 0.0) || !(f_open >= 0.0) || !(phi > 0.0 && phi <= 1.0)) return st;
    /* the face opens: in compression only beyond the clamp (ring.h sl_ring_bolt_forces_open), at the
     * factored load (the balls' forces scaled with it, the linear path's scaling) */
    sl_raceway_load_t load = fb->top_load[k];
    load.fa *= fac, load.fr *= fac, load.m *= fac, load.fr_t *= fac, load.m_t *= fac;
    for (int j = 0; j < mod->g.balls; j++) g[j] *= fac;
    double open_arc;
    st = sl_ring_bolt_forces_open(&rs->rings[ring], mod, rs->angle[t][ring], &load, g, rs->count[k], rs->circle[k],
                                  f_open, phi, POINTS, f, &lift->force, &psi, &open_arc, &lift->iterations, diag);
    if (st == SL_ECHECK) st = SL_EINTERNAL; /* no equilibrium found: not a verdict on the bearing */
    if (st != SL_OK) return st;
    lift->iterated = 1;
    return sl_ring_lift_off(f, POINTS, f_open, &lift->arc, &lift->span, &lift->centre, diag);
}

/* ---------------------------------------------------------------- the bolts' fatigue on the flexible rings */

/* circle k's bolt maps at the turns (the candidate's, made once) */
static int rings_maps(const sl_sizing_t *s, sl_flexible_rings_t *rs, int k, sl_diag_t *diag)
{
    if (rs->mapped[k] || rs->block[k]) return SL_OK; /* a bolt block is its own map (circle_bolt_force) */
    int ring = rs->ring[k], st = SL_OK, t;
    for (t = 0; t < rs->turns && st == SL_OK; t++)
        st = sl_ring_prep_bolt_map(&rs->prep, ring, &s->raceway->model, rs->angle[t][ring], rs->count[k],
                                   rs->circle[k], SL_FLEXIBLE_FATIGUE_POINTS, &rs->map[k][t], diag);
    if (st != SL_OK) { /* none kept: the next caller makes them again */
        for (int u = 0; u < t; u++) sl_ring_bolt_map_free(&rs->map[k][u]);
        return st;
    }
    rs->mapped[k] = 1;
    return SL_OK;
}

int sl_flexible_fatigue_open(const sl_sizing_t *s, sl_flexible_fatigue_t *fa, sl_diag_t *diag)
{
    memset(fa, 0, sizeof *fa);
    int st = sl_flexible_bolts_open(s, &fa->fb, diag);
    if (st != SL_OK) return st;
    for (int k = 0; k < 2 && st == SL_OK; k++) {
        if (!fa->fb.on[k]) continue;
        sl_bearing_bolts_t c;
        sl_bearing_bolts_of(s->bearing, k, &c);
        double c0 = s->ratings.c0a, dpw = s->bearing->pitch_diameter;
        fa->step[k][0] = fa->step[k][1] = c0 / SL_FLEXIBLE_FATIGUE_LEVELS;          /* Fa, Fr: C0a / levels */
        fa->step[k][2] = c0 * dpw / (4.0 * SL_FLEXIBLE_FATIGUE_LEVELS);             /* M: C0a Dpw / (4 levels) */
        if (!(fa->step[k][0] > 0.0) || !(fa->step[k][2] > 0.0)) {
            st = sl_diag_set(diag, SL_EINVAL, NULL, 0, "the bolts' fatigue grid needs the static rating C0a");
            break;
        }
        fa->f_open[k] = INFINITY;
        fa->phi[k] = 1.0;
        if (c.has_vdi && !fa->fb.fr->block[k]) { /* the opening force (FM,min - FZ) / (1 - Phi), F_KR = 0 (VDI 2230 R5), as the static check's */
            sl_bolt_result_t r;
            st = sl_bolt_check(&c.vdi, 0.0, 0.0, &r, diag);
            if (st == SL_OK && r.phi_clamp < 1.0) {
                fa->f_open[k] = (r.fm_min - r.fz) / (1.0 - r.phi_clamp);
                fa->phi[k] = r.phi_clamp;
            }
        }
        if (st == SL_OK) st = rings_maps(s, fa->fb.fr, k, diag);
        if (st != SL_OK) break;
        fa->cap[k] = 64;
        fa->node[k] = calloc(fa->cap[k], sizeof *fa->node[k]);
        if (!fa->node[k]) st = sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory for the bolts' fatigue grid");
        fa->on[k] = st == SL_OK;
    }
    if (st != SL_OK) sl_flexible_fatigue_close(s, fa);
    return st;
}

void sl_flexible_fatigue_close(const sl_sizing_t *s, sl_flexible_fatigue_t *fa)
{
    for (int k = 0; k < 2; k++) {
        free(fa->node[k]);
        fa->node[k] = NULL;
        fa->on[k] = 0;
        if (fa->opened[k]) sl_ring_open_ws_free(&fa->open[k]);
        fa->opened[k] = 0;
    }
    sl_flexible_bolts_close(s, &fa->fb);
}

int sl_flexible_fatigue_solve(sl_flexible_fatigue_t *fa, const sl_sizing_t *s, int k, double fa_, double fr,
                              double m, double *force, int *lifted, sl_diag_t *diag)
{
    enum { POINTS = SL_FLEXIBLE_FATIGUE_POINTS }; /* the static check's resolution (sl_flexible_bolts_force) */
    const sl_flexible_rings_t *rs = fa->fb.fr;
    const sl_raceway_model_t *mod = &s->raceway->model;
    sl_raceway_load_t load = {fa_, fr, fabs(m), 0.0, 0.0}; /* psi = 0 the side M presses down */
    double g[SL_RACEWAY_MAX_BALLS], f[POINTS];
    int r_ = rs->ring[k];
    *force = -INFINITY;
    *lifted = 0;
    for (int t = 0; t < fa->fb.turns; t++) { /* the envelope over the orientations, as the static check's */
        sl_ring_result_t r;
        double fmax_, psi, arc, span, centre, open_arc;
        int it;
        sl_ring_model_t capped = rs->model[t]; /* the shared model's arrays, the grid's cap (raceway_pass.h) */
        capped.newton_max = SL_FLEXIBLE_FATIGUE_NEWTON;
        int st = sl_ring_solve(mod, &capped, &load, &r, NULL, NULL, NULL, g, diag);
        if (st == SL_ECHECK && r.residual < SL_FLEXIBLE_FATIGUE_RESIDUAL) { /* ring.h's stall: the bolt forces
                                                                               err by about residual x the load */
            st = SL_OK;
            fa->stalled[k]++;
            fa->residual[k] = fmax(fa->residual[k], r.residual);
        }
        if (st == SL_OK && rs->block[k]) /* a condensed ring's bolt block (ring.h): linear in g, the face closed */
            st = circle_bolt_force(rs, mod, k, t, &load, g, POINTS, NULL, &fmax_, &psi, diag);
        else if (st == SL_OK) /* the map (ring.h); where the face may open, the forces all round as the static check's */
            sl_ring_bolt_map_force(&rs->map[k][t], &load, g, &fmax_, &psi);
        if (st == SL_OK && isfinite(fa->f_open[k]) && fmax_ > fa->f_open[k])
            st = sl_ring_prep_bolt_forces(&rs->prep, r_, mod, rs->angle[t][r_], &load, g, rs->count[k], rs->circle[k],
                                          POINTS, f, &fmax_, &psi, diag);
        if (st == SL_OK && isfinite(fa->f_open[k]) && fmax_ > fa->f_open[k])
            st = sl_ring_lift_off(f, POINTS, fa->f_open[k], &arc, &span, &centre, diag);
        if (st == SL_OK && isfinite(fa->f_open[k]) && fmax_ > fa->f_open[k] && arc > 0.0) {
            /* the face opens at this level: the compression-only support's solution (ring.h) */
            if (!fa->opened[k]) /* made once for the grid: the same forces bit for bit (ring.h) */
                st = sl_ring_open_ws_init(&fa->open[k], &rs->rings[r_], mod, fa->phi[k], POINTS, diag);
            fa->opened[k] = st == SL_OK;
            if (st == SL_OK)
                st = sl_ring_open_ws_forces(&fa->open[k], mod, rs->angle[t][r_], &load, g, rs->count[k], rs->circle[k],
                                            fa->f_open[k], f, &fmax_, &psi, &open_arc, &it, diag);
            *lifted = 1;
        }
        if (st == SL_ECHECK) st = SL_EINTERNAL; /* no equilibrium found: not a verdict on the bearing */
        if (st != SL_OK) return st;
        *force = fmax(*force, fmax_);
    }
    return SL_OK;
}

/* the slot of node (i, j, l) in circle k's table: its own or the empty one it goes into */
static size_t node_slot(const sl_flexible_fatigue_t *fa, int k, int i, int j, int l)
{
    uint64_t h = (uint64_t)(uint32_t)i * 0x9E3779B97F4A7C15ull ^ (uint64_t)(uint32_t)j * 0xC2B2AE3D27D4EB4Full ^
                 (uint64_t)(uint32_t)l * 0x165667B19E3779F9ull; /* multiplicative hashing (Knuth, TAOCP 3, 6.4) */
    size_t mask = fa->cap[k] - 1, x = (size_t)(h ^ (h >> 29)) & mask;
    while (fa->node[k][x].used && !(fa->node[k][x].i == i && fa->node[k][x].j == j && fa->node[k][x].l == l))
        x = (x + 1) & mask;
    return x;
}

static int grow(sl_flexible_fatigue_t *fa, int k, sl_diag_t *diag)
{
    sl_flexible_node_t *old = fa->node[k];
    size_t cap = fa->cap[k];
    fa->node[k] = calloc(2 * cap, sizeof *old);
    if (!fa->node[k]) {
        fa->node[k] = old;
        return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory for the bolts' fatigue grid");
    }
    fa->cap[k] = 2 * cap;
    for (size_t x = 0; x < cap; x++)
        if (old[x].used) fa->node[k][node_slot(fa, k, old[x].i, old[x].j, old[x].l)] = old[x];
    free(old);
    return SL_OK;
}

/* node (i, j, l)'s force, solved the first time it is asked for */
static int node_force(sl_flexible_fatigue_t *fa, const sl_sizing_t *s, int k, int i, int j, int l, double *force,
                      int *opened, sl_diag_t *diag)
{
    size_t x = node_slot(fa, k, i, j, l);
    if (fa->node[k][x].used) {
        *force = fa->node[k][x].force;
        *opened |= fa->node[k][x].lifted;
        return SL_OK;
    }
    int lifted;
    int st = sl_flexible_fatigue_solve(fa, s, k, i * fa->step[k][0], j * fa->step[k][1], l * fa->step[k][2], force,
                                       &lifted, diag);
    if (st != SL_OK) return st;
    if (2 * (fa->n[k] + 1) > fa->cap[k]) { /* at most half full */
        if ((st = grow(fa, k, diag)) != SL_OK) return st;
        x = node_slot(fa, k, i, j, l);
    }
    fa->node[k][x] = (sl_flexible_node_t){i, j, l, 1, lifted, *force};
    fa->n[k]++;
    fa->lifted[k] += lifted;
    *opened |= lifted;
    return SL_OK;
}

int sl_flexible_fatigue_force(sl_flexible_fatigue_t *fa, const sl_sizing_t *s, int k, double fa_, double fr,
                              double m, double *force, int *opened, sl_diag_t *diag)
{
    *opened = 0;
    double x[3] = {fa_, fr, fabs(m)}, u[3];
    int lo[3];
    for (int d = 0; d < 3; d++) {
        double q = x[d] / fa->step[k][d], c = floor(q);
        if (!(fabs(c) < 1e9)) return sl_diag_set(diag, SL_EINVAL, NULL, 0, "bolts' fatigue grid: load %g out of range", x[d]);
        lo[d] = (int)c;
        u[d] = q - c; /* the position in the cell, [0, 1) */
    }
    double sum = 0.0;
    for (int corner = 0; corner < 8; corner++) { /* trilinear: the cell's corners weighted */
        double w = 1.0;
        int at[3];
        for (int d = 0; d < 3; d++) {
            int up = corner >> d & 1;
            at[d] = lo[d] + up;
            w *= up ? u[d] : 1.0 - u[d];
        }
        if (w == 0.0) continue; /* a corner of no weight is not solved */
        double f;
        int st = node_force(fa, s, k, at[0], at[1], at[2], &f, opened, diag);
        if (st != SL_OK) return st;
        sum += w * f;
    }
    *force = sum;
    return SL_OK;
}
