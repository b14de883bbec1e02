/* SPDX-License-Identifier: Apache-2.0 */
/* test_study_cache.c — a design study's cycles solved before (raceway_pass.h:
 * sl_raceway_pass_set_study_cache): a variant whose loads, raceway model, application factor and
 * wants are those of a cycle solved before on this thread takes that cycle's figures, and they are
 * the ones its own solve gives, bit for bit.  The reference is the same variant computed with the
 * cache off (every cycle solved anew, held and screened as the study solves it: raceway_pass.h
 * SL_RACEWAY_PASS_SCREEN_STRIDE); the variants
 * are the working-cycle case with the sample catalogue (raceways given), the case's own bearing
 * SL4P-1120 followed, as the sweep runs them.  Bad input first: variants that look alike but are
 * not must not take the figures of the one before (one kilogram more payload: every load moves;
 * a pressure limit 1 % lower: the model differs; an application factor of 1.46 instead of 1.45:
 * the loads solved differ), and each must equal its own solve; then a variant that moves no load
 * (the target life) takes them, counted by sl_raceway_pass_cache_hits. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "sizing_acc.h"
#include "raceway_pass.h"
#include "run.h"

#define CASE "cases/excavator-working-cycle.xml"
#define OWN "SL4P-1120"

typedef struct {
    double target_hours;    /* 0: as the case has it */
    double payload_add;     /* kg on the case's payload */
    double limit_scale;     /* every candidate's pressure limit times this (0: as given) */
    double factor;          /* the application factor (0: as given) */
} variant_t;

static int compute(const variant_t *v, sl_run_t *run)
{
    sl_dutycycle_t dc;
    sl_diag_t d;
    sl_diag_clear(&d);
    if (sl_dutycycle_load(CASE, &dc, &d) != SL_OK) {
        fprintf(stderr, "%s\n", d.message);
        return -1;
    }
    if (v->target_hours > 0.0)
        dc.duty.target_hours = v->target_hours;
    if (v->factor > 0.0)
        dc.duty.application_factor = v->factor;
    for (size_t p = 0; p < dc.machine.n_payloads; p++)
        dc.machine.payload[p].mass += v->payload_add;
    for (size_t b = 0; b < dc.n_bearings && v->limit_scale > 0.0; b++) {
        sl_raceway_geometry_t *g = &dc.bearing[b].raceway;
        g->pressure_limit = (g->pressure_limit > 0.0 ? g->pressure_limit : 4.2e9) * v->limit_scale;
    }
    sl_run_options_t o = {.study = 1, .study_bearing = OWN};
    int st = sl_run_compute_with(run, &dc, &o, &d);
    if (st != SL_OK)
        fprintf(stderr, "%s\n", d.message);
    return st;
}

static int same_number(double a, double b)
{
    return a == b || (isnan(a) && isnan(b));
}

/* a point of a cycle's distribution, as the reference has it */
static int same_point(const sl_raceway_point_t *a, const sl_raceway_point_t *b)
{
    if (a->valid != b->valid)
        return 0;
    if (!a->valid)
        return 1;
    const sl_raceway_result_t *x = &a->result, *y = &b->result;
    return strcmp(a->source, b->source) == 0 && a->sample == b->sample && a->time == b->time &&
           a->fa == b->fa && a->fr == b->fr && a->m == b->m && x->p_max == y->p_max && x->q_max == y->q_max &&
           same_number(x->reach, y->reach) && x->a == y->a && x->b == y->b && x->disp.axial == y->disp.axial &&
           x->disp.radial == y->disp.radial && x->disp.tilt == y->disp.tilt && x->q_max_ball == y->q_max_ball &&
           x->iterations == y->iterations && x->residual == y->residual;
}

/* every candidate's checks and figures of the variant against its reference, bit for bit */
static void check_same(const char *what, const sl_run_t *ref, const sl_run_t *got)
{
    int same = ref->chosen == got->chosen && ref->shown == got->shown;
    for (size_t b = 0; b < ref->dc->n_bearings; b++) {
        const sl_sizing_t *r = &ref->sizing[b], *g = &got->sizing[b];
        same = same && r->n_checks == g->n_checks && r->pass == g->pass && r->acc->raceway_deferred == g->acc->raceway_deferred &&
               r->acc->raceway_partial == g->acc->raceway_partial && same_number(r->lnm_hours, g->lnm_hours) &&
               same_number(sl_sizing_verdict_static_safety(r), sl_sizing_verdict_static_safety(g));
        for (size_t k = 0; same && k < r->n_checks; k++)
            same = strcmp(r->check[k].id, g->check[k].id) == 0 && same_number(r->check[k].value, g->check[k].value) &&
                   same_number(r->check[k].utilisation, g->check[k].utilisation) && r->check[k].pass == g->check[k].pass;
        if (!same || !r->raceway || r->acc->raceway_deferred)
            continue;
        for (size_t c = 0; c < r->raceway->n_cycles; c++) {
            const sl_raceway_cycle_t *x = &r->raceway->cycle[c], *y = &g->raceway->cycle[c];
            const sl_raceway_case_t *u = &x->case_check, *v = &y->case_check;
            same = same && x->valid == y->valid && x->samples == y->samples && x->solved == y->solved &&
                   x->partial == y->partial && same_point(&x->governing, &y->governing) &&
                   same_point(&x->truncation, &y->truncation) && x->has_case == y->has_case &&
                   u->tau_max == v->tau_max && u->z_tau_max == v->z_tau_max && u->required_depth == v->required_depth &&
                   x->p_max.used == y->p_max.used &&
                   (x->p_max.used == 0 || (x->p_max.b[0].hi == y->p_max.b[0].hi && x->p_max.b[0].lo == y->p_max.b[0].lo));
        }
    }
    fprintf(stderr, "%s: chosen %d, shown %d: %s\n", what, got->chosen, got->shown, same ? "the same" : "DIFFERENT");
    CHECK(same);
}

/* variant v with the cache on (after the variants before it) against v solved with it off */
static size_t check_variant(const char *what, const variant_t *v)
{
    sl_run_t ref, got;
    sl_raceway_pass_set_study_cache(0);
    CHECK(compute(v, &ref) == SL_OK);
    sl_raceway_pass_set_study_cache(1);
    size_t before = sl_raceway_pass_cache_hits();
    CHECK(compute(v, &got) == SL_OK);
    size_t hits = sl_raceway_pass_cache_hits() - before;
    check_same(what, &ref, &got);
    sl_run_clear(&ref);
    sl_run_clear(&got);
    return hits;
}

int main(void)
{
    sl_run_study_release();
    CHECK(check_variant("as shipped, nothing solved before", &(variant_t){0}) == 0);
    /* look-alikes first: each moves what the distribution is a function of */
    CHECK(check_variant("1 kg more payload", &(variant_t){.payload_add = 1.0}) == 0);
    CHECK(check_variant("pressure limits 1 % lower", &(variant_t){.limit_scale = 0.99}) == 0);
    CHECK(check_variant("application factor 1.46", &(variant_t){.factor = 1.46}) == 0);
    /* a target life of 30000 h moves no load: the candidates solved as shipped are taken again (the
     * study may want other candidates of it: at least one is taken) */
    CHECK(check_variant("a target life of 30000 h", &(variant_t){.target_hours = 30000.0}) > 0);
    CHECK(check_variant("as shipped again", &(variant_t){0}) > 0);
    sl_run_study_release();
    CHECK(check_variant("as shipped, released before", &(variant_t){0}) == 0);
    sl_run_study_release();
    return check_report("study_cache");
}
