/* SPDX-License-Identifier: Apache-2.0 */
/* test_study.c — a design study's variant (run.h: sl_run_options_t.study, as `slewlife sweep`
 * runs it) gives the chosen and the shown candidate what a full run of the same case gives them,
 * bit for bit: the choice, every check's value, utilisation and verdict, the lives and the static
 * safety.  The reference is the full run (`slewlife run`'s path, where every candidate gets its
 * load distribution); the study must reach the same answer while leaving out the distribution
 * of the candidates the choice cannot fall on.  Three situations of the working-cycle case with
 * the sample catalogue (raceways given):
 *   as shipped: the three smallest fail their life, SL4P-1000 is chosen;
 *   a short target life and a low pressure limit on the smallest: it passes every closed-form
 *     check but fails its raceway, so the study must solve it and go on to the next one;
 *   a pressure limit no candidate meets (600 MPa): none passes, and the shown one (the closest
 *     to passing) needs every candidate's distribution; the full run's limiting load diagram
 *     then starts from small loads that must first take up the play (it failed to converge
 *     from the floating ring, found by this test).
 * A candidate the study solves for its verdict alone (it may still precede the chosen one) stops
 * its distribution where its truncation fails: the full run must fail it too, by its truncation.
 * The study's own bearing (sl_run_options_t.study_bearing) gets its static safety and life as
 * the full run gives them, whether the choice can fall on it or not.
 * A study screens its held cycles (raceway_pass.h SL_RACEWAY_PASS_SCREEN_STRIDE): the samples that
 * can govern are solved from a neighbour's start, not along the every-sample chain, so a figure of
 * the distribution (p_max, the reach, the case depth, the static safety) may differ from the full
 * run's by the solver's rounding, within SL_RACEWAY_PASS_SCREEN_BOUND (1e-9) relative; every other
 * figure, every verdict and the choice exactly.  Besides the situations above, payload variants:
 * 450 and 1350 kg (other bearings chosen) and 531.6 kg, where SL4P-1000 is chosen with its
 * truncation at 0.9999985 of the edge (a sweep's CSV found it: 531.7 kg fails it, SL4P-1120 is
 * chosen, also run), the variant whose choice is the closest a screen could turn. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "sizing_acc.h"
#include "raceway_pass.h"
#include "run.h"

#define CASE "cases/excavator-working-cycle.xml"

typedef struct {
    double target_hours;     /* 0: as the case has it */
    double limit_first;      /* pressure limit of candidate limit_index, Pa (0: as given) */
    size_t limit_index;      /* the candidate whose limit is lowered (the first that passes every other check) */
    double limit_all;        /* of every candidate, Pa (0: as given) */
    double payload;          /* the payload's mass, kg (0: as given) */
} situation_t;

static int compute_own(const situation_t *sit, int study, const char *own, sl_run_t *run)
{
    sl_dutycycle_t dc;
    sl_diag_t d;
    sl_diag_clear(&d);
    if (sl_dutycycle_load(CASE, &dc, &d) != SL_OK) {
        fprintf(stderr, "%s\n", d.message);
        return -1;
    }
    if (sit->target_hours > 0.0)
        dc.duty.target_hours = sit->target_hours;
    for (size_t p = 0; sit->payload > 0.0 && p < dc.machine.n_payloads; p++)
        dc.machine.payload[p].mass = sit->payload;
    for (size_t b = 0; b < dc.n_bearings; b++)
        if (sit->limit_all > 0.0 || (b == sit->limit_index && sit->limit_first > 0.0))
            dc.bearing[b].raceway.pressure_limit = sit->limit_all > 0.0 ? sit->limit_all : sit->limit_first;
    sl_run_options_t o = {.study = study, .study_bearing = own};
    int st = sl_run_compute_with(run, &dc, &o, &d);
    if (st != SL_OK)
        fprintf(stderr, "%s\n", d.message);
    return st;
}

static int compute(const situation_t *sit, int study, sl_run_t *run)
{
    return compute_own(sit, study, NULL, run);
}

static int same_number(double a, double b)
{
    return a == b || (isnan(a) && isnan(b));
}

/* the largest relative difference of a figure of the distribution seen so far (printed at the end) */
static double largest_difference;

/* a figure of the distribution: the full run's within the screen's bound (raceway_pass.h) */
static int close_number(double a, double b)
{
    if (same_number(a, b))
        return 1;
    double d = fabs(a - b) / fmax(fabs(a), fabs(b));
    if (d > largest_difference)
        largest_difference = d;
    return d <= SL_RACEWAY_PASS_SCREEN_BOUND;
}

/* candidate b of the study against the full run's */
static void check_same(const sl_run_t *full, const sl_run_t *study, int b)
{
    CHECK(b >= 0);
    if (b < 0)
        return;
    const sl_sizing_t *f = &full->sizing[b], *s = &study->sizing[b];
    CHECK(!s->acc->raceway_deferred);
    CHECK(f->n_checks == s->n_checks);
    for (size_t k = 0; k < f->n_checks && k < s->n_checks; k++) {
        const sl_check_t *cf = &f->check[k], *cs = &s->check[k];
        CHECK(strcmp(cf->id, cs->id) == 0 && strcmp(cf->name, cs->name) == 0);
        CHECK(close_number(cf->value, cs->value));
        CHECK(close_number(cf->utilisation, cs->utilisation));
        CHECK(cf->pass == cs->pass && cf->cross_check == cs->cross_check);
    }
    CHECK(f->pass == s->pass);
    CHECK(same_number(f->lnm_hours, s->lnm_hours) && same_number(f->l10_hours, s->l10_hours));
    CHECK(close_number(f->static_safety, s->static_safety));
}

/* the closed-form checks of candidate b all pass and one of its raceway checks fails */
static int fails_only_its_raceway(const sl_sizing_t *s)
{
    int raceway_fails = 0;
    for (size_t k = 0; k < s->n_checks; k++) {
        const sl_check_t *c = &s->check[k];
        int of_raceway = strncmp(c->id, "raceway_", 8) == 0;
        if (!c->pass && !c->cross_check && !of_raceway)
            return 0;
        raceway_fails |= of_raceway && !c->pass;
    }
    return raceway_fails;
}

static void test_situation(const char *what, const situation_t *sit, int expect_chosen)
{
    sl_run_t full, study;
    CHECK(compute(sit, 0, &full) == SL_OK);
    CHECK(compute(sit, 1, &study) == SL_OK);
    fprintf(stderr, "%s: chosen %d (study %d), shown %d (study %d)\n", what, full.chosen, study.chosen, full.shown,
            study.shown);
    CHECK(full.chosen == study.chosen && full.shown == study.shown);
    CHECK((expect_chosen != 0) == (full.chosen >= 0));
    check_same(&full, &study, full.shown);
    size_t deferred = 0; /* the study left some distributions out, where it could */
    for (size_t b = 0; b < study.dc->n_bearings; b++) {
        const sl_sizing_t *s = &study.sizing[b];
        deferred += s->acc->raceway_deferred;
        /* the product says so (sizing.h: raceway_undecided, what the sweep and refcase read through
         * sl_sizing_verdict_static_safety): undecided, no static safety from the distribution, no verdict;
         * a decided one has a static safety (the full run's, check_same) */
        CHECK(s->raceway_undecided == s->acc->raceway_deferred);
        if (s->raceway_undecided)
            CHECK(isnan(sl_sizing_verdict_static_safety(s)) && !s->pass && s->static_min_id[0] == '\0');
        else
            CHECK(!isnan(sl_sizing_verdict_static_safety(s)));
    }
    if (full.chosen >= 0)
        CHECK(deferred > 0);
    else
        CHECK(deferred == 0);
    if (sit->limit_first > 0.0) { /* the situation is what it says: that one fails on its raceway alone */
        CHECK(fails_only_its_raceway(&full.sizing[sit->limit_index]));
        CHECK(!study.sizing[sit->limit_index].acc->raceway_deferred && full.chosen != (int)sit->limit_index);
    }
    sl_run_clear(&full);
    sl_run_clear(&study);
}

/* the check of id in s, or NULL */
static const sl_check_t *check_of(const sl_sizing_t *s, const char *id)
{
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, id) == 0)
            return &s->check[k];
    return NULL;
}

/* every candidate whose distribution the study cut short fails in the full run by its truncation */
static void test_cut_short(void)
{
    sl_run_t full, study;
    CHECK(compute(&(situation_t){0}, 0, &full) == SL_OK);
    CHECK(compute(&(situation_t){0}, 1, &study) == SL_OK);
    size_t partial = 0;
    for (size_t b = 0; b < study.dc->n_bearings; b++) {
        if (!study.sizing[b].acc->raceway_partial)
            continue;
        partial++;
        const sl_check_t *t = check_of(&full.sizing[b], "raceway_truncation");
        CHECK(t && !t->pass && t->value > 1.0);
        CHECK(!full.sizing[b].pass && !study.sizing[b].pass);
    }
    CHECK(partial > 0); /* as shipped SL4P-1000 precedes the chosen one and fails by its truncation */
    sl_run_clear(&full);
    sl_run_clear(&study);
}

/* the study's own bearing b: its static safety and life as in the full run */
static void test_own(size_t b)
{
    sl_run_t full, study;
    CHECK(compute(&(situation_t){0}, 0, &full) == SL_OK);
    const char *own = full.dc->bearing[b].name;
    CHECK(compute_own(&(situation_t){0}, 1, own, &study) == SL_OK);
    const sl_sizing_t *f = &full.sizing[b], *s = &study.sizing[b];
    fprintf(stderr, "own %s: static safety %.17g (study %.17g), partial %d\n", own,
            sl_sizing_verdict_static_safety(f), sl_sizing_verdict_static_safety(s), s->acc->raceway_partial);
    CHECK(!s->acc->raceway_deferred);
    CHECK(close_number(sl_sizing_verdict_static_safety(f), sl_sizing_verdict_static_safety(s)));
    CHECK(same_number(f->lnm_hours, s->lnm_hours));
    CHECK(full.chosen == study.chosen && full.shown == study.shown);
    if (f->pass != s->pass) /* only a partial one the choice cannot fall on */
        CHECK(s->acc->raceway_partial && study.chosen != (int)b);
    sl_run_clear(&full);
    sl_run_clear(&study);
}

int main(void)
{
    test_cut_short();
    for (size_t b = 0; b < 8; b++) /* the sample catalogue's eight: before, at and after the chosen one */
        test_own(b);
    test_situation("as shipped", &(situation_t){0}, 1);
    /* SL4P-1120 (index 4) is the smallest whose bolts do not slip (VDI 2230 R12): it fails on its raceway alone */
    test_situation("the smallest fails on its raceway", &(situation_t){.target_hours = 500.0, .limit_first = 1.2e9,
                                                                       .limit_index = 4}, 1);
    test_situation("none passes", &(situation_t){.limit_all = 0.6e9}, 0);
    test_situation("450 kg", &(situation_t){.payload = 450.0}, 1);
    test_situation("1350 kg", &(situation_t){.payload = 1350.0}, 1);
    test_situation("531.6 kg, the truncation at 0.9999985", &(situation_t){.payload = 531.6}, 1);
    test_situation("531.7 kg, the truncation just failed", &(situation_t){.payload = 531.7}, 1);
    /* the screen without its bound (every sample solved): the same bits as the full run */
    sl_raceway_pass_set_study_screen(0);
    double screened = largest_difference;
    largest_difference = 0.0;
    test_situation("450 kg, every sample solved", &(situation_t){.payload = 450.0}, 1);
    CHECK(largest_difference == 0.0);
    sl_raceway_pass_set_study_screen(1);
    fprintf(stderr, "the largest relative difference of a screened figure from the full run's: %.3g\n", screened);
    CHECK(screened > 0.0); /* the screen did solve from other starts (a bound 0 would be no test) */
    return check_report("study");
}
