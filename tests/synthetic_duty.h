/* SPDX-License-Identifier: Apache-2.0 */
/* synthetic_duty.h — the synthetic duty of the raceway-pass tests (test_raceway_pass.c,
 * test_roller_pass.c): one cycle of one 20 s swing phase, its ring-load history written here
 * (q1 = 0.6 sin(2 pi t / 20), the loads constant or varying about given levels), a candidate's
 * sizing over it, and a check found by its id.  Static functions: each test is its own program. */
#ifndef SL_TEST_SYNTHETIC_DUTY_H
#define SL_TEST_SYNTHETIC_DUTY_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dutycycle.h"
#include "sizing.h"
#include "sizing_acc.h"

#define SYNTHETIC_PI 3.14159265358979323846

/* the duty: one cycle "swing" of one phase, 120 cycles an hour, 20 000 h, application factor fs */
static void duty_of_one_cycle(sl_dutycycle_t *dc, sl_cycle_t *cycle, sl_phase_t *phase, double fs)
{
    memset(dc, 0, sizeof *dc);
    snprintf(dc->path, sizeof dc->path, "synthetic");
    *phase = (sl_phase_t){.name = "swing", .duration = 20.0, .temperature = NAN};
    *cycle = (sl_cycle_t){.name = "swing", .n_joints = 1, .n_phases = 1, .phase = phase};
    dc->n_cycles = 1;
    dc->cycle = cycle;
    dc->duty = (sl_duty_t){.present = 1, .hours_per_year = 2000, .target_hours = 20000, .reliability = 90,
                           .application_factor = fs, .n_uses = 1};
    dc->duty.use[0] = (sl_use_t){.cycle = 0, .share = 1.0, .cycles_per_hour = 120};
}

/* a test's set-up: the one-cycle duty (duty_of_one_cycle; dc points at cy, cy at ph) and the
 * candidate bearing b, filled by the test's own function (its bearing on this duty) */
typedef struct {
    sl_dutycycle_t dc;
    sl_cycle_t cy;
    sl_phase_t ph;
    sl_bearing_t b;
} synthetic_case_t;

/* sample k of history h at time t: q1 = 0.6 sin(2 pi t / 20), its rate, the loads Fa, Fr, M and
 * their directions (Fr along +x, towards the side M presses down, +x), phase 0 */
static void synthetic_sample(sl_ringload_history_t *h, size_t k, double t, double fa, double fr, double m)
{
    const double pi = SYNTHETIC_PI;
    h->t[k] = t;
    h->q[k] = 0.6 * sin(2.0 * pi * t / 20.0);
    h->qd[k] = 0.6 * 2.0 * pi / 20.0 * cos(2.0 * pi * t / 20.0);
    h->fa[k] = fa;
    h->fr[k] = fr;
    h->m[k] = m;
    h->lambda[0][k] = fr;
    h->lambda[1][k] = 0.0;
    h->lambda[2][k] = -fa;
    h->lambda[3][k] = 0.0;
    h->lambda[4][k] = m;
    h->phase[k] = 0;
}

/* n samples over 20 s, q1 = 0.6 sin(2 pi t / 20); with vary the loads Fa = fa0 + 2.5e5 sin(2 pi t
 * / 7.3), Fr = fr1 |cos(2 pi t / 5.1)|, M = m0 + 3e5 sin(2 pi t / 11.7 + 0.4), else (fa, fr, m) */
static sl_ringload_history_t *synthetic_history(size_t n, int vary, double fa, double fr, double m, double fa0,
                                                double fr1, double m0)
{
    const double pi = SYNTHETIC_PI;
    sl_ringload_history_t *h = sl_ringload_history_new(n, 1, NULL);
    for (size_t k = 0; h && k < n; k++) {
        double t = 20.0 * (double)k / (double)(n - 1);
        synthetic_sample(h, k, t, vary ? fa0 + 2.5e5 * sin(2.0 * pi * t / 7.3) : fa,
                         vary ? fr1 * fabs(cos(2.0 * pi * t / 5.1)) : fr,
                         vary ? m0 + 3.0e5 * sin(2.0 * pi * t / 11.7 + 0.4) : m);
    }
    return h;
}

static const sl_check_t *find_check(const sl_sizing_t *s, const char *id)
{
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, id) == 0)
            return &s->check[k];
    return NULL;
}

/* bearing b sized over the one-cycle duty dc with history h; the diagnostic printed on failure */
static int evaluate(const sl_dutycycle_t *dc, const sl_ringload_history_t *h, const sl_bearing_t *b, sl_sizing_t *s)
{
    const sl_ringload_history_t *hist[1] = {h};
    sl_diag_t d;
    sl_diag_clear(&d);
    int st = sl_sizing_evaluate(dc, hist, b, s, &d);
    if (st != SL_OK)
        fprintf(stderr, "sizing: %s\n", d.message);
    return st;
}

#endif
