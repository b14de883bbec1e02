/* SPDX-License-Identifier: Apache-2.0 */
/* test_raceway_bucket.c — the bucketed raceway pass (raceway_pass.h) against its reference, the
 * same pass with every sample solved (sl_raceway_pass_set_every_sample): the working-cycle case
 * (cases/excavator-working-cycle.xml, 8 candidates with <raceway>) resampled to 10^5 samples (25
 * a time bucket), as bench_run resamples it.  The reference is the per-sample solve and its
 * per-sample trapezoid of the life rate, an independent arithmetic of the same quantities.
 *   the life from the element loads (information): every raceway's life and L10r within
 *   LIFE_BOUND of the per-sample ones (the bound stated in raceway_pass.h).
 *   sl_raceway_bound_near: random geometries (one and two rows, play and preload, unequal edges)
 *   and loads, each solved cold (sl_raceway_solve), then loads F2 near F1 (|F2 - F1| from 1e-6 to
 *   0.3 of the load) solved cold too: the bound from F1's solution is never below F2's q_max,
 *   p_max and reach (the independent reference: a second, separate solve).
 *   sl_raceway_metric_bound (the bound in the stiffness's metric): bad input, distance 0, and the
 *   same random pairs: never below the second solve; printed, how much tighter than bound_near.
 *   sl_raceway_metric_bound_spread (the directional bound): the same pairs, and ranges of 9 loads
 *   along random curves through F1 (each solved cold; the spread from their images and from the loads,
 *   sl_raceway_load_spread): never below any solve of the range; printed,
 *   its rise of p_max over the true rise against Cauchy-Schwarz's.
 *   sl_raceway_box_bound (the cells' bound): random boxes, their corners and random points inside
 *   each solved cold: never below any; the noisy history's samples dismissed by their cells, and by a
 *   full table's (test_full_table).
 * With arguments CASE [N]: the same comparison printed for that case (N > 0: its computed cycles
 * resampled to N samples), the measurement behind the bound. */
#include "raceway_pass.h"
#include "random_ring.h"
#include "run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define LIFE_BOUND SL_RACEWAY_PASS_LIFE_BOUND /* relative, as raceway_pass.h states it */

static int failures;

static void expect(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

/* the case with its computed cycles resampled to n samples in all (bench_run.c's resampling) */
static int load_case(const char *path, double n, sl_dutycycle_t *dc, sl_diag_t *d)
{
    if (sl_dutycycle_load(path, dc, d) != SL_OK)
        return SL_EINVAL;
    for (size_t c = 0; n > 0.0 && c < dc->n_cycles; c++) {
        sl_cycle_t *cy = &dc->cycle[c];
        double duration = 0.0;
        for (size_t p = 0; p < cy->n_phases; p++)
            duration += cy->phase[p].duration;
        for (size_t p = 0; p < cy->n_phases && cy->phase[p].n_steps > 0; p++) {
            sl_phase_t *ph = &cy->phase[p];
            ph->n_steps = (size_t)(n * ph->duration / duration);
            ph->step = ph->duration / (double)ph->n_steps;
        }
    }
    return SL_OK;
}

static double cpu_now(void)
{
    return (double)clock() / CLOCKS_PER_SEC;
}

static int compute(const char *path, double n, int every, sl_run_t *run, double *cpu)
{
    sl_diag_t d;
    sl_dutycycle_t dc;
    if (load_case(path, n, &dc, &d) != SL_OK) {
        printf("FAIL: %s: %s\n", path, d.message);
        return SL_EINVAL;
    }
    sl_raceway_pass_set_every_sample(every);
    double c0 = cpu_now();
    int st = sl_run_compute(run, &dc, &d);
    *cpu = cpu_now() - c0;
    sl_raceway_pass_set_every_sample(0);
    if (st != SL_OK)
        printf("FAIL: %s: %s\n", path, d.message);
    return st;
}

static double rel(double a, double b)
{
    if (a == b)
        return 0.0;
    return fabs(a / b - 1.0);
}

/* the every-sample run ref against the bucketed run buck of one case: the largest relative difference
 * of the lives, printed per candidate */
static double compare_runs(const char *path, const sl_run_t *ref, const sl_run_t *buck, double cpu_ref,
                           double cpu_buck, int verbose)
{
    double worst = 0.0;
    for (size_t b = 0; b < ref->dc->n_bearings; b++) {
        const sl_raceway_pass_t *p = ref->sizing[b].raceway, *q = buck->sizing[b].raceway;
        if (!p || !q)
            continue;
        double e = rel(q->l10r_hours, p->l10r_hours);
        for (int i = 0; i < 8; i++)
            if (isfinite(p->raceway_hours[i]))
                e = fmax(e, rel(q->raceway_hours[i], p->raceway_hours[i]));
        if (verbose)
            printf("  %-24s L10r %.9g h (every sample) %.9g h (bucketed): largest relative difference %.3g; "
                   "solved %zu of %zu samples\n", ref->sizing[b].bearing->name, p->l10r_hours, q->l10r_hours, e,
                   q->cycle[0].solved, q->cycle[0].samples);
        worst = fmax(worst, e);
        /* the static checks: the same governing samples, their values to the solver's convergence (each
         * solve is warm-started from another displacement: the last digits differ) */
        const sl_raceway_cycle_t *u = &p->cycle[0], *v = &q->cycle[0];
        char what[400];
        snprintf(what, sizeof what, "%s: the governing sample of p_max (%zu every sample, %zu bucketed), p_max %.17g, %.17g",
                 ref->sizing[b].bearing->name, u->governing.sample, v->governing.sample, u->governing.result.p_max,
                 v->governing.result.p_max);
        expect(u->governing.sample == v->governing.sample &&
               rel(v->governing.result.p_max, u->governing.result.p_max) <= 1e-9, what);
        snprintf(what, sizeof what, "%s: the governing sample of the reach (%zu, %zu), reach %.17g, %.17g",
                 ref->sizing[b].bearing->name, u->truncation.sample, v->truncation.sample, u->truncation.result.reach,
                 v->truncation.result.reach);
        expect(u->truncation.valid == v->truncation.valid && u->truncation.sample == v->truncation.sample &&
               rel(v->truncation.result.reach, u->truncation.result.reach) <= 1e-9, what);
        expect(u->has_case == v->has_case &&
               (!u->has_case || rel(v->case_check.required_depth, u->case_check.required_depth) <= 1e-6),
               "the case-core check at the governing sample");
    }
    if (verbose)
        printf("%s, %zu samples: lives within %.3g relative; CPU every sample %.2f s, bucketed %.2f s\n", path,
               sl_cycle_sample_count(&ref->dc->cycle[0]), worst, cpu_ref, cpu_buck);
    return worst;
}

/* both runs of one case (every sample solved, bucketed): compare_runs */
static double compare(const char *path, double n, int verbose)
{
    sl_run_t ref, buck;
    double cpu_ref, cpu_buck;
    if (compute(path, n, 1, &ref, &cpu_ref) != SL_OK) {
        failures++;
        return INFINITY;
    }
    if (compute(path, n, 0, &buck, &cpu_buck) != SL_OK) {
        sl_run_clear(&ref);
        failures++;
        return INFINITY;
    }
    double worst = compare_runs(path, &ref, &buck, cpu_ref, cpu_buck, verbose);
    sl_run_clear(&ref);
    sl_run_clear(&buck);
    return worst;
}


#define PI 3.14159265358979323846

/* the metric bound's bad input first: no metric without loaded contacts (a ring with play under
 * no load: the stiffness is singular), no bound for a negative or non-finite distance; then at the
 * solved load itself (distance 0) the bound holds the solve's own q_max (radius 0: the approach as
 * solved, times 1 + 1e-12) */
static void test_metric_edges(void)
{
    sl_raceway_geometry_t g = {0};
    g.pitch_diameter = 1.0;
    g.ball_diameter = 0.03;
    g.balls = 90;
    g.contact_angle = 45.0 * PI / 180.0;
    g.conformity_inner = g.conformity_outer = 0.53;
    g.clearance = 1e-4;
    g.edge_angle_inner = g.edge_angle_outer = 70.0 * PI / 180.0;
    g.rows = 1;
    sl_raceway_model_t m;
    sl_diag_t d;
    if (sl_raceway_model_init(&m, &g, &d) != SL_OK) {
        expect(0, d.message);
        return;
    }
    sl_raceway_displacement_t zero = {0};
    sl_raceway_metric_t *k = sl_raceway_metric_new(&m, &zero);
    expect(k == NULL, "no metric at no load with play (no loaded contact)");
    sl_raceway_metric_free(k);
    sl_raceway_load_t f = {2e5, 1e4, 3e5, 0.0, 0.0};
    sl_raceway_result_t r;
    if (sl_raceway_solve(&m, &f, NULL, &r, &d) != SL_OK) {
        expect(0, d.message);
        return;
    }
    k = sl_raceway_metric_new(&m, &r.disp);
    expect(k != NULL, "a metric at a solved combined load");
    if (!k)
        return;
    sl_raceway_near_t b;
    expect(!sl_raceway_metric_bound(k, -1.0, 0.0, &b), "no bound for a negative distance");
    expect(!sl_raceway_metric_bound(k, NAN, 0.0, &b), "no bound for a NaN distance");
    expect(!sl_raceway_metric_bound(k, 1.0, INFINITY, &b), "no bound for an infinite error");
    expect(sl_raceway_metric_distance(k, &f, &f) == 0.0, "the distance of a load to itself is 0");
    expect(sl_raceway_metric_bound(k, 0.0, 0.0, &b) && b.radius == 0.0 && b.q_max >= r.q_max &&
           b.q_max <= r.q_max * (1.0 + 1e-9) && b.p_max >= r.p_max && b.p_max <= r.p_max * (1.0 + 1e-9),
           "at distance 0 the bound is the solve's own q_max and p_max");
    sl_raceway_metric_free(k);
}

/* a range of loads along a curve through F1, F(tau) = F1 + tau D1 + tau^2 D2 (tau = -1 .. 1, 9 of
 * them, F1 at tau = 0: a smooth load history around the solved sample), each solved cold: the
 * directional bound of the range from F1's solve (their images' spread) is never below any of them */
static void range_along_curve(const sl_raceway_model_t *m, const sl_raceway_load_t *f1, const sl_raceway_result_t *r1,
                              double mag, unsigned long long *st, int *bounded, int *below)
{
    double rr = 0.5 * m->g.pitch_diameter, size = mag * pow(10.0, -5.0 + 4.0 * lcg(st)), bend = lcg(st);
    double d1[4], d2[4];
    for (int i = 0; i < 4; i++) {
        d1[i] = (2.0 * lcg(st) - 1.0) * size;
        d2[i] = (2.0 * lcg(st) - 1.0) * size * bend;
    }
    sl_raceway_metric_t *km = sl_raceway_metric_new(m, &r1->disp);
    if (!km)
        return;
    double z[9 * 5], fs = fmax(fmax(fabs(f1->fa), fabs(f1->fr)), fmax(fabs(f1->m / rr), fabs(f1->fr_t)));
    sl_raceway_result_t r[9];
    sl_raceway_load_t f[9];
    double err = sqrt(5.0) * r1->residual * fs * 2.0;
    for (int j = 0; j < 9; j++) {
        double tau = -1.0 + 0.25 * j;
        f[j] = (sl_raceway_load_t){f1->fa + tau * d1[0] + tau * tau * d2[0], f1->fr + tau * d1[1] + tau * tau * d2[1],
                                   f1->m + (tau * d1[2] + tau * tau * d2[2]) * rr,
                                   f1->fr_t + tau * d1[3] + tau * tau * d2[3], 0.0};
        sl_diag_t d;
        if (sl_raceway_solve(m, &f[j], NULL, &r[j], &d) != SL_OK) {
            sl_raceway_metric_free(km);
            return;
        }
        double fj = fmax(fmax(fabs(f[j].fa), fabs(f[j].fr)), fmax(fabs(f[j].m / rr), fabs(f[j].fr_t)));
        err = fmax(err, sqrt(5.0) * (r1->residual * fs + r[j].residual * fj) * 2.0);
        sl_raceway_metric_image(km, &f[j], f1, z + 5 * j);
    }
    sl_raceway_spread_t sp;
    sl_raceway_near_t b;
    for (int way = 0; way < 2; way++) { /* from the images, and from the loads directly */
        if (way == 0)
            sl_raceway_spread(z, 9, &sp);
        else
            sl_raceway_load_spread(km, f, 9, f1, &sp);
        if (!sl_raceway_metric_bound_spread(km, &sp, err, &b))
            continue;
        (*bounded)++;
        for (int j = 0; j < 9; j++)
            if (!(b.q_max >= r[j].q_max && b.p_max >= r[j].p_max && b.reach >= r[j].reach)) {
                (*below)++;
                printf("range bound (%s) below a solve: q %.9g < %.9g or p %.9g < %.9g or reach %.9g < %.9g\n",
                       way ? "loads" : "images", b.q_max, r[j].q_max, b.p_max, r[j].p_max, b.reach, r[j].reach);
                break;
            }
    }
    sl_raceway_metric_free(km);
}

static void test_bound_near_random(void)
{
    unsigned long long st = 77;
    int pairs = 0, bounded = 0, below = 0, metric_bounded = 0, metric_below = 0, metric_tighter = 0, both = 0;
    double worst_p = 0.0, excess_old = 0.0, excess_new = 0.0;
    int spread_bounded = 0, spread_below = 0, rise_n = 0;
    int curves = 0, curves_below = 0;
    double rise_ratio = 0.0, rise_ratio_cs = 0.0;
    for (int it = 0; it < 3000; it++) {
        sl_raceway_geometry_t g;
        random_ball_ring(&st, &g);
        sl_raceway_model_t m;
        sl_diag_t d;
        if (sl_raceway_model_init(&m, &g, &d) != SL_OK)
            continue;
        double p_coef = fmax(m.inner.p_coef, m.outer.p_coef);
        double q_lim = pow(4200e6 / p_coef, 3.0); /* the contact load at 4200 MPa, p0 = p_coef Q^(1/3) */
        double scale = q_lim * (double)g.balls * 0.45 * pow(10.0, -2.0 * lcg(&st));
        sl_raceway_load_t f1 = {(2.0 * lcg(&st) - 1.0) * scale, (2.0 * lcg(&st) - 1.0) * 0.3 * scale,
                                (2.0 * lcg(&st) - 1.0) * scale * g.pitch_diameter / 3.0,
                                lcg(&st) < 0.3 ? (2.0 * lcg(&st) - 1.0) * 0.1 * scale : 0.0, 0.0};
        sl_raceway_result_t r1;
        if (sl_raceway_solve(&m, &f1, NULL, &r1, &d) != SL_OK)
            continue;
        double mag = hypot(hypot(f1.fa, f1.fr), hypot(f1.m / (0.5 * g.pitch_diameter), f1.fr_t));
        range_along_curve(&m, &f1, &r1, mag, &st, &curves, &curves_below);
        for (int k = 0; k < 8; k++) {
            double eps = mag * pow(10.0, -6.0 + 5.5 * lcg(&st)); /* 1e-6 .. 0.3 of the load */
            double u[4];
            for (int i = 0; i < 4; i++) u[i] = 2.0 * lcg(&st) - 1.0;
            double un = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3]) + 1e-300;
            sl_raceway_load_t f2 = {f1.fa + eps * u[0] / un, f1.fr + eps * u[1] / un,
                                    f1.m + eps * u[2] / un * 0.5 * g.pitch_diameter, f1.fr_t + eps * u[3] / un, 0.0};
            sl_raceway_result_t r2;
            if (sl_raceway_solve(&m, &f2, NULL, &r2, &d) != SL_OK)
                continue;
            pairs++;
            double rr = 0.5 * g.pitch_diameter, fs = 0.0; /* the solves' residual forces (raceway.c's load scale) */
            fs = fmax(fmax(fabs(f1.fa), fabs(f1.fr)), fmax(fabs(f1.m / rr), fabs(f1.fr_t)));
            double df = sl_raceway_load_distance(&m, &f1, &f2) + sqrt(5.0) * (r1.residual + r2.residual) * fs * 2.0;
            sl_raceway_near_t b;
            int old_found = sl_raceway_bound_near(&m, &r1.disp, df, &b);
            /* the metric bound from the same solve: the loads' distance in M^-1, the same residuals */
            sl_raceway_metric_t *km = sl_raceway_metric_new(&m, &r1.disp);
            sl_raceway_near_t bm;
            double err = sqrt(5.0) * (r1.residual + r2.residual) * fs * 2.0;
            if (km) { /* the directional bound of the range {F1, F2}: its images 0 and L^-1 (F2 - F1) */
                double z[10] = {0};
                sl_raceway_spread_t sp;
                sl_raceway_near_t bs;
                sl_raceway_metric_image(km, &f2, &f1, z + 5);
                sl_raceway_spread(z, 2, &sp);
                if (sl_raceway_metric_bound_spread(km, &sp, err, &bs)) {
                    spread_bounded++;
                    if (!(bs.q_max >= r2.q_max && bs.p_max >= r2.p_max && bs.reach >= r2.reach)) {
                        spread_below++;
                        printf("spread bound below the solve: q %.9g < %.9g or p %.9g < %.9g or reach %.9g < %.9g\n",
                               bs.q_max, r2.q_max, bs.p_max, r2.p_max, bs.reach, r2.reach);
                    }
                    sl_raceway_near_t bc;
                    if (r1.p_max > 0.0 && r2.p_max > r1.p_max * (1.0 + 1e-9) &&
                        sl_raceway_metric_bound(km, sp.dk, err, &bc)) {
                        rise_n++; /* the bounds' rise over F1's p_max against the true rise */
                        rise_ratio += log((bs.p_max - r1.p_max) / (r2.p_max - r1.p_max));
                        rise_ratio_cs += log((bc.p_max - r1.p_max) / (r2.p_max - r1.p_max));
                    }
                }
            }
            if (km && sl_raceway_metric_bound(km, sl_raceway_metric_distance(km, &f1, &f2), err, &bm)) {
                metric_bounded++;
                if (!(bm.q_max >= r2.q_max && bm.p_max >= r2.p_max && bm.reach >= r2.reach)) {
                    metric_below++;
                    printf("metric bound below the solve: q %.9g < %.9g or p %.9g < %.9g or reach %.9g < %.9g\n",
                           bm.q_max, r2.q_max, bm.p_max, r2.p_max, bm.reach, r2.reach);
                }
                if (!old_found || bm.p_max < b.p_max)
                    metric_tighter++;
                if (old_found && r2.p_max > 0.0) {
                    both++;
                    excess_old += log(b.p_max / r2.p_max);
                    excess_new += log(bm.p_max / r2.p_max);
                }
            }
            sl_raceway_metric_free(km);
            if (!old_found)
                continue;
            bounded++;
            if (!(b.q_max >= r2.q_max && b.p_max >= r2.p_max && b.reach >= r2.reach)) {
                below++;
                printf("bound below the solve: q %.9g < %.9g or p %.9g < %.9g or reach %.9g < %.9g (df %.3g)\n",
                       b.q_max, r2.q_max, b.p_max, r2.p_max, b.reach, r2.reach, df);
            }
            if (r2.p_max > 0.0)
                worst_p = fmax(worst_p, b.p_max / r2.p_max);
        }
    }
    printf("metric bound: %d bounded, %d below the solve, %d tighter than bound_near or found where it is not; mean log excess of p_max "
           "%.3g (bound_near %.3g)\n", metric_bounded, metric_below, metric_tighter,
           excess_new / (both + 1e-300), excess_old / (both + 1e-300));
    expect(metric_bounded > bounded / 2, "the metric bound found on most pairs bound_near bounds");
    expect(metric_below == 0, "sl_raceway_metric_bound never below the solve of the nearby load");
    printf("spread bound: %d bounded, %d below the solve; where p_max rises (%d pairs), the mean log of the bound's "
           "rise over the true rise %.3g (Cauchy-Schwarz alone %.3g)\n", spread_bounded, spread_below, rise_n,
           rise_ratio / (rise_n + 1e-300), rise_ratio_cs / (rise_n + 1e-300));
    expect(spread_bounded > metric_bounded / 2, "the directional bound found on most pairs");
    expect(spread_below == 0, "sl_raceway_metric_bound_spread never below the solve of the nearby load");
    printf("spread bound of ranges along a curve: %d bounded, %d below a solve of the range\n", curves, curves_below);
    expect(curves > 500, "enough ranges along a curve bounded");
    expect(curves_below == 0, "sl_raceway_metric_bound_spread never below a solve of its range");
    printf("bound_near: %d pairs, %d bounded, %d below the solve\n", pairs, bounded, below);
    printf("bound_near: largest p_max bound / p_max %.4g\n", worst_p);
    expect(pairs > 10000 && bounded > pairs / 4, "enough pairs solved and bounded");
    expect(below == 0, "sl_raceway_bound_near never below the solve of the nearby load");
}


/* The per-sample bound (raceway_pass.c held_samples: one load's own image, the metric's fixed point
 * kept between calls, raceway.c): random rings (random_ring.h: one and two rows, play and preload,
 * unequal edges) and loads F1 solved cold, each with 50 loads F2 = F1 + a measuring ring's noise (every
 * component moved by 10^-4 .. 10^-1.5 of the load, either sign), taken in random order so that the
 * kept fixed point serves the smaller distances, each F2 solved cold too (the reference: a separate
 * solve): q_max, p_max and the reach of every bound found are never below F2's; at least 10^5 such
 * pairs, and a bound found for a fifth of them or more (else the test would prove nothing). */
static void test_bound_per_sample_random(void)
{
    unsigned long long st = 2512;
    long pairs = 0, bounded = 0, below = 0;
    double worst = 1.0;
    for (int it = 0; pairs < 100000 && it < 20000; it++) {
        sl_raceway_geometry_t g;
        random_ball_ring(&st, &g);
        sl_raceway_model_t m;
        sl_diag_t d;
        if (sl_raceway_model_init(&m, &g, &d) != SL_OK)
            continue;
        double rr = 0.5 * g.pitch_diameter, p_coef = fmax(m.inner.p_coef, m.outer.p_coef);
        double scale = pow(4200e6 / p_coef, 3.0) * (double)g.balls * 0.45 * pow(10.0, -1.5 * lcg(&st));
        sl_raceway_load_t f1 = {(2.0 * lcg(&st) - 1.0) * scale, (2.0 * lcg(&st) - 1.0) * 0.3 * scale,
                                (2.0 * lcg(&st) - 1.0) * scale * rr / 1.5, 0.0, 0.0};
        sl_raceway_result_t r1;
        if (sl_raceway_solve(&m, &f1, NULL, &r1, &d) != SL_OK)
            continue;
        sl_raceway_metric_t *km = sl_raceway_metric_new(&m, &r1.disp);
        if (!km)
            continue;
        double fs1 = fmax(fmax(fabs(f1.fa), fabs(f1.fr)), fabs(f1.m / rr));
        for (int j = 0; j < 50; j++) {
            double size = pow(10.0, -4.0 + 2.5 * lcg(&st));
            sl_raceway_load_t f2 = {f1.fa + (2.0 * lcg(&st) - 1.0) * size * scale,
                                    f1.fr + (2.0 * lcg(&st) - 1.0) * size * 0.3 * scale,
                                    f1.m + (2.0 * lcg(&st) - 1.0) * size * scale * rr / 1.5, 0.0, 0.0};
            sl_raceway_result_t r2;
            if (sl_raceway_solve(&m, &f2, NULL, &r2, &d) != SL_OK)
                continue;
            pairs++;
            double fs2 = fmax(fmax(fabs(f2.fa), fabs(f2.fr)), fabs(f2.m / rr));
            double err = sqrt(5.0) * (r1.residual * fs1 + r2.residual * fs2) * 2.0, z[5];
            sl_raceway_metric_image(km, &f2, &f1, z);
            sl_raceway_spread_t sp;
            sl_raceway_spread(z, 1, &sp);
            sl_raceway_near_t b;
            if (!sl_raceway_metric_bound_spread(km, &sp, err, &b))
                continue;
            bounded++;
            if (r2.p_max > 0.0)
                worst = fmax(worst, b.p_max / r2.p_max);
            if (!(b.q_max >= r2.q_max && b.p_max >= r2.p_max && b.reach >= r2.reach)) {
                below++;
                printf("per-sample bound below the solve: q %.9g < %.9g or p %.9g < %.9g or reach %.9g < %.9g\n",
                       b.q_max, r2.q_max, b.p_max, r2.p_max, b.reach, r2.reach);
            }
        }
        sl_raceway_metric_free(km);
    }
    printf("per-sample bound: %ld pairs, %ld bounded, %ld below the solve; largest bound / p_max %.4f\n", pairs,
           bounded, below, worst);
    expect(pairs >= 100000, "at least 1e5 random pairs");
    expect(bounded * 5 >= pairs, "a per-sample bound found for a fifth of the pairs or more");
    expect(below == 0, "the per-sample bound never below the solve");
}

/* sl_raceway_box_bound (the cells of raceway_pass.h): bad boxes first (lo above hi, a non-finite
 * side: no bound); then random geometries and random boxes of loads (sides from 1e-4 to 0.3 of the
 * load, Fr across a zero-width side half the time), and in each its corners and random points
 * inside, every one solved cold (sl_raceway_solve, the independent reference): the box's bound is
 * never below any of them. */
static void test_box_bound_random(void)
{
    unsigned long long st = 7919;
    sl_raceway_geometry_t g0;
    random_ball_ring(&st, &g0);
    sl_raceway_model_t m0;
    sl_diag_t d;
    sl_raceway_near_t b;
    sl_raceway_displacement_t c0;
    int solved = 0;
    expect(sl_raceway_model_init(&m0, &g0, &d) == SL_OK, "the bad boxes' model");
    sl_raceway_load_t a = {2e5, 1e4, 1e5, 0.0, 0.0}, z = {1e5, 2e4, 2e5, 0.0, 0.0}, inf = {INFINITY, 2e4, 2e5, 0.0, 0.0};
    expect(!sl_raceway_box_bound(&m0, &a, &z, NULL, &c0, &solved, &b) && !solved, "a box with Fa's lo above its hi: no bound");
    expect(!sl_raceway_box_bound(&m0, &a, &inf, NULL, &c0, &solved, &b), "a box with an infinite side: no bound");
    long boxes = 0, found = 0, points = 0, below = 0;
    double worst = 1.0;
    for (int it = 0; boxes < 3000 && it < 20000; it++) {
        sl_raceway_geometry_t g;
        random_ball_ring(&st, &g);
        sl_raceway_model_t m;
        if (sl_raceway_model_init(&m, &g, &d) != SL_OK)
            continue;
        double rr = 0.5 * g.pitch_diameter, p_coef = fmax(m.inner.p_coef, m.outer.p_coef);
        double scale = pow(4200e6 / p_coef, 3.0) * (double)g.balls * 0.45 * pow(10.0, -1.5 * lcg(&st));
        double c[4] = {(2.0 * lcg(&st) - 1.0) * scale, (2.0 * lcg(&st) - 1.0) * 0.3 * scale,
                       (2.0 * lcg(&st) - 1.0) * scale * rr / 1.5, (2.0 * lcg(&st) - 1.0) * 0.3 * scale};
        double w[4] = {scale, 0.3 * scale, scale * rr / 1.5, lcg(&st) < 0.5 ? 0.0 : 0.3 * scale}, lo[4], hi[4];
        double size = pow(10.0, -4.0 + 2.5 * lcg(&st));
        for (int k = 0; k < 4; k++) {
            lo[k] = w[k] > 0.0 ? c[k] - lcg(&st) * size * w[k] : 0.0;
            hi[k] = w[k] > 0.0 ? c[k] + lcg(&st) * size * w[k] : 0.0;
        }
        sl_raceway_load_t flo = {lo[0], lo[1], lo[2], lo[3], 0.0}, fhi = {hi[0], hi[1], hi[2], hi[3], 0.0};
        boxes++;
        if (!sl_raceway_box_bound(&m, &flo, &fhi, NULL, &c0, &solved, &b))
            continue;
        found++;
        for (int j = 0; j < 24; j++) { /* the 16 corners, then random points inside */
            double f[4];
            for (int k = 0; k < 4; k++) {
                double u = j < 16 ? (double)((j >> k) & 1) : lcg(&st);
                f[k] = lo[k] + u * (hi[k] - lo[k]);
            }
            sl_raceway_load_t f2 = {f[0], f[1], f[2], f[3], 0.0};
            sl_raceway_result_t r2;
            if (sl_raceway_solve(&m, &f2, NULL, &r2, &d) != SL_OK)
                continue;
            points++;
            if (r2.p_max > 0.0)
                worst = fmax(worst, b.p_max / r2.p_max);
            if (!(b.q_max >= r2.q_max && b.p_max >= r2.p_max && b.reach >= r2.reach)) {
                below++;
                printf("box bound below the solve: q %.9g < %.9g or p %.9g < %.9g or reach %.9g < %.9g\n", b.q_max,
                       r2.q_max, b.p_max, r2.p_max, b.reach, r2.reach);
            }
        }
    }
    printf("box bound: %ld boxes, %ld bounded, %ld points solved, %ld below the solve; largest bound / p_max %.4f\n",
           boxes, found, points, below, worst);
    expect(boxes >= 3000 && points >= 20000, "3000 random boxes, 20000 points solved in them");
    expect(found * 4 >= boxes, "a box bound found for a quarter of the boxes or more");
    expect(below == 0, "the box bound never below a solve in its box");
}

/* cases/excavator-measured.xml with its record replaced by the CSV file csv (its columns), lasting t_end
 * (an hour's cycles from it), the catalogue from the source folder: into xml; 1 on success */
static int write_case_on(const char *csv, const char *xml, double t_end)
{
    char line[1024], cwd[2048];
    int ok = getcwd(cwd, sizeof cwd) != NULL;
    FILE *in = fopen("cases/excavator-measured.xml", "r"), *out = fopen(xml, "w");
    while (ok && in && out && fgets(line, sizeof line, in)) {
        char *at = strstr(line, "\"excavator-measured.csv\""), *cat = strstr(line, "\"../standards/");
        if (strstr(line, "<use cycle=")) { /* the record as long as it now lasts: 3600 / its duration an hour */
            fprintf(out, "    <use cycle=\"site-record\" share=\"1\" cycles-per-hour=\"%.17g\"/>\n", 3600.0 / t_end);
        } else if (at) {
            *at = '\0';
            fprintf(out, "%s\"%s\"%s", line, csv, at + strlen("\"excavator-measured.csv\""));
        } else if (cat) {
            *cat = '\0';
            fprintf(out, "%s\"%s/%s", line, cwd, cat + 4);
        } else {
            fputs(line, out);
        }
    }
    if (in)
        fclose(in);
    if (!out || fclose(out) != 0)
        ok = 0;
    return ok && in;
}

/* A slow ramp (the cells' case): M rising by equal steps over 20000 samples (5 a time bucket: bucketed),
 * Fa and Fr steady, so each sample's p_max and reach are above every one before it and the governing
 * sample is the last; the bucketed pass against every sample solved (compare).  A cell that bounds less
 * than its whole box (its upper side) dismisses a rising sample that the maxima just below it pass. */
static void test_ramp_history(void)
{
    char csv[128], xml[128]; /* this process's own (two runs at once: a mutation check beside a ctest) */
    snprintf(csv, sizeof csv, "/tmp/slewlife_test_raceway_bucket_%ld_ramp.csv", (long)getpid());
    snprintf(xml, sizeof xml, "/tmp/slewlife_test_raceway_bucket_%ld_ramp.xml", (long)getpid());
    FILE *out = fopen(csv, "w");
    size_t n = 20000;
    int ok = out != NULL;
    if (out) {
        fprintf(out, "time_s,Fa_kN,Fr_kN,M_kNm,psi_deg,slew_deg\n");
        for (size_t k = 0; k < n; k++)
            fprintf(out, "%.2f,%.4f,%.4f,%.4f,%.3f,%.6f\n", 0.01 * (double)k, 100.0, 10.0,
                    50.0 + 250.0 * (double)k / (double)(n - 1), 90.0, 0.0);
        ok = fclose(out) == 0;
    }
    ok = ok && write_case_on(csv, xml, 0.01 * (double)(n - 1));
    expect(ok, "the ramp written");
    if (ok)
        compare(xml, 0.0, 0);
    remove(csv);
    remove(xml);
}

/* A FULL cell table (raceway_pass.h SL_RACEWAY_PASS_CELL_WINDOW): the noisy history with a table of
 * FULL_SLOTS slots, a quarter of the cells its default table bounds, so that new cells replace old ones
 * all along, against every sample solved (compare: the same governing samples and figures) and against
 * the default table's run def (the same governing samples, their figures and the life bit for bit: a
 * cell's bound only decides which samples are solved, every figure is a solved sample's own); more
 * cells bounded than the table holds (replacements happened), more than a third of the samples
 * dismissed by their cell (a table that makes no new cell once full dismissed 3205 of 32401, measured
 * with 512 slots), and at most FULL_CELLS times the default table's cells bounded: the replacement
 * policy's cost, measured (SL4P-700, 4140 cells by default): the least used 15945 (3.9 x), the window's
 * first 19039 (4.6 x), the most used 20917 (5.1 x). */
#define FULL_SLOTS 1024
#define FULL_CELLS 4.3
static void test_full_table(const char *xml, const sl_run_t *ref, const sl_run_t *def)
{
    sl_raceway_pass_set_cell_slots(FULL_SLOTS);
    sl_run_t run;
    double cpu;
    if (compute(xml, 0.0, 0, &run, &cpu) != SL_OK) {
        failures++;
        sl_raceway_pass_set_cell_slots(0);
        return;
    }
    expect(compare_runs(xml, ref, &run, 0.0, cpu, 0) <= LIFE_BOUND,
           "a full cell table: the bucketed life within LIFE_BOUND (the noisy history)");
    for (size_t b = 0; b < run.dc->n_bearings; b++) {
        const sl_raceway_pass_t *p = def->sizing[b].raceway, *q = run.sizing[b].raceway;
        if (!p || !q)
            continue;
        const sl_raceway_cycle_t *u = &p->cycle[0], *v = &q->cycle[0];
        expect(u->governing.sample == v->governing.sample && u->governing.result.p_max == v->governing.result.p_max &&
               u->truncation.sample == v->truncation.sample && u->truncation.result.reach == v->truncation.result.reach &&
               p->l10r_hours == q->l10r_hours, "a full cell table: the default table's governing samples and figures");
        printf("noisy history, %zu-slot cell table, %s: %zu dismissed by their cell (%zu cells bounded, %zu by "
               "default), %zu solved\n", (size_t)FULL_SLOTS, run.sizing[b].bearing->name, v->cell_dismissed,
               v->cells, u->cells, v->solved);
        expect(v->cells > FULL_SLOTS, "a full cell table: more cells bounded than it holds");
        expect(3 * v->cell_dismissed > v->samples, "a full cell table: more than a third of the samples dismissed");
        expect((double)v->cells <= FULL_CELLS * (double)u->cells, "a full cell table: at most FULL_CELLS x the default's cells");
    }
    sl_run_clear(&run);
    sl_raceway_pass_set_cell_slots(0);
}

/* The pass on a noisy history (the per-sample screen's case): cases/excavator-measured.csv, a
 * measured record with a load-measuring ring's noise, written 6 times over (32401 samples, 8 a
 * time bucket: bucketed), each copy's loads scaled by 1 - 0.003 k so that no load repeats; the
 * bucketed pass against every sample solved (compare: the same governing samples and figures, the
 * case-core check) and fewer than half its solves for the largest candidate. */
/* cases/excavator-measured.csv written `copies` times over into csv, copy k's loads scaled by
 * 1 - step k, each copy's time and slew after the last's; its rows into *rows, its end time into *t_end;
 * 1 when written */
static int write_history(const char *csv, int copies, double step, size_t *rows_out, double *t_end_out)
{
    FILE *in = fopen("cases/excavator-measured.csv", "r"), *out = fopen(csv, "w");
    char line[1024];
    double t_end = 0.0, q_end = 0.0;
    size_t rows = 0;
    for (int k = 0; in && out && k < copies; k++) {
        rewind(in);
        double t0 = t_end, q0 = q_end, f = 1.0 - step * k;
        while (fgets(line, sizeof line, in)) {
            double t, fa, fr, mm, psi, slew;
            if (sscanf(line, "%lf,%lf,%lf,%lf,%lf,%lf", &t, &fa, &fr, &mm, &psi, &slew) != 6) {
                if (k == 0)
                    fputs(line, out); /* the comments and the header once */
                continue;
            }
            if (k > 0 && t == 0.0)
                continue; /* the join: the last row of the copy before stands */
            t_end = t0 + t;
            q_end = q0 + slew;
            fprintf(out, "%.2f,%.4f,%.4f,%.4f,%.3f,%.6f\n", t_end, f * fa, f * fr, f * mm, psi, q_end);
            rows++;
        }
    }
    int ok = in && out;
    if (in)
        fclose(in);
    if (out && fclose(out) != 0)
        ok = 0;
    *rows_out = rows;
    *t_end_out = t_end;
    return ok;
}

static void test_noisy_history(void)
{
    char csv[128], xml[128]; /* this process's own (two runs at once: a mutation check beside a ctest) */
    snprintf(csv, sizeof csv, "/tmp/slewlife_test_raceway_bucket_%ld_noisy.csv", (long)getpid());
    snprintf(xml, sizeof xml, "/tmp/slewlife_test_raceway_bucket_%ld_noisy.xml", (long)getpid());
    size_t rows;
    double t_end;
    int ok = write_history(csv, 6, 0.003, &rows, &t_end);
    ok = ok && write_case_on(csv, xml, t_end);
    expect(ok, "the noisy history written");
    /* the every-sample run once, the reference of the default table's run and of the full table's (the
     * table's slots decide only which samples a bucketed run solves: an every-sample run solves them
     * all); the default table's run once, compared and then looked into */
    sl_run_t ref, run;
    double cpu_ref, cpu;
    if (!ok || compute(xml, 0.0, 1, &ref, &cpu_ref) != SL_OK) {
        failures++;
        remove(csv);
        remove(xml);
        return;
    }
    if (compute(xml, 0.0, 0, &run, &cpu) == SL_OK) {
        expect(compare_runs(xml, &ref, &run, cpu_ref, cpu, 1) <= LIFE_BOUND, /* and the static figures bucketed as every sample solved */
               "the bucketed life within LIFE_BOUND of the per-sample life (the noisy history)");
        const sl_raceway_cycle_t *cy = run.sizing[0].raceway ? &run.sizing[0].raceway->cycle[0] : NULL;
        expect(cy && cy->bucket_samples > 0 && cy->samples == rows && rows > 30000, "the noisy history bucketed, every row a sample");
        expect(cy && 2 * cy->solved < cy->samples, "the per-sample screen solves fewer than half the samples");
        if (cy)
            printf("noisy history, %s: %zu samples, %zu dismissed by their cell (%zu cells bounded), %zu solved\n",
                   run.sizing[0].bearing->name, cy->samples, cy->cell_dismissed, cy->cells, cy->solved);
        expect(cy && 2 * cy->cell_dismissed > cy->samples, "the cells dismiss more than half the samples");
        if (cy)
            test_full_table(xml, &ref, &run);
        sl_run_clear(&run);
    } else {
        failures++;
    }
    sl_run_clear(&ref);
    remove(csv);
    remove(xml);
}

/* A history that repeats (issue 25's repeating measured record): cases/excavator-measured.csv written 2
 * and 6 times over unscaled (each copy's time and slew after the last's), both bucketed.  The repeats'
 * loads are the first copy's bit for bit, so the pass's known loads take every one of them: the samples
 * dismissed by a cell and those solved are the first copy's in both runs (5402 measured), not 3 x more in
 * the longer one (a sample a cell dismisses is kept as a known load, and a held bucket's known loads are
 * taken before the cells are looked up: a2e1ef9; without it a repeating record cost 2-2.7 x), and the
 * governing p_max is the same sample's load solved. */
static void test_repeating_history(void)
{
    sl_run_t run[2];
    int ok[2] = {0, 0}, copies[2] = {2, 6};
    size_t rows[2] = {0, 0};
    for (int j = 0; j < 2; j++) {
        char csv[128], xml[128];
        snprintf(csv, sizeof csv, "/tmp/slewlife_test_raceway_bucket_%ld_repeat.csv", (long)getpid());
        snprintf(xml, sizeof xml, "/tmp/slewlife_test_raceway_bucket_%ld_repeat.xml", (long)getpid());
        double t_end, cpu;
        int written = write_history(csv, copies[j], 0.0, &rows[j], &t_end) && write_case_on(csv, xml, t_end);
        expect(written, "the repeating history written");
        ok[j] = written && compute(xml, 0.0, 0, &run[j], &cpu) == SL_OK;
        remove(csv);
        remove(xml);
    }
    size_t n = 0;
    for (size_t b = 0; ok[0] && ok[1] && b < run[0].dc->n_bearings; b++) {
        const sl_raceway_pass_t *p = run[0].sizing[b].raceway, *q = run[1].sizing[b].raceway;
        if (!p || !q)
            continue;
        const sl_raceway_cycle_t *u = &p->cycle[0], *v = &q->cycle[0];
        n++;
        printf("repeating history, %s: %zu copies %zu dismissed by a cell + %zu solved, %zu copies %zu + %zu\n",
               run[0].sizing[b].bearing->name, (size_t)copies[0], u->cell_dismissed, u->solved, (size_t)copies[1],
               v->cell_dismissed, v->solved);
        expect(u->bucket_samples > 0 && v->bucket_samples > 0 && u->samples == rows[0] && v->samples == rows[1],
               "the repeating histories bucketed, every row a sample");
        expect(u->cell_dismissed + u->solved == v->cell_dismissed + v->solved,
               "a repeat's samples taken by the known loads: no more cell dismissals or solves for 6 copies than 2");
        expect(u->governing.result.p_max == v->governing.result.p_max, "the repeating history's governing p_max");
    }
    expect(n > 0, "the repeating histories run with raceways");
    for (int j = 0; j < 2; j++)
        if (ok[j])
            sl_run_clear(&run[j]);
}
/* the cells' cost held to what they dismiss (raceway_pass.c cells_repaid): on the working cycle at 10^4
 * samples (3 a bucket, a short stream like a piece of a long cycle) every candidate's cells made stay
 * within the rule (2 x cells < dismissed + 514: the last one made while 2 x those before it were under
 * dismissed + 512); every cell made, as before the rule, SL4P-700 made 4152
 * cells for 6482 samples dismissed (8304 against 6994).  Reference: the cost model of cells_repaid (a cell
 * one solve and a metric, a dismissal at most a solve's screens) */
static void test_cells_repaid(void)
{
    sl_run_t run;
    double cpu;
    if (compute("cases/excavator-working-cycle.xml", 1e4, 0, &run, &cpu) != SL_OK) {
        failures++;
        return;
    }
    size_t n = 0;
    for (size_t b = 0; b < run.dc->n_bearings; b++) {
        const sl_raceway_cycle_t *cy = run.sizing[b].raceway ? &run.sizing[b].raceway->cycle[0] : NULL;
        if (!cy || cy->bucket_samples == 0)
            continue;
        n++;
        expect(2 * cy->cells < cy->cell_dismissed + 514, "the cells made within half their dismissals, 256 aside");
    }
    expect(n > 0, "the working cycle at 10^4 samples bucketed");
    sl_run_clear(&run);
}

int main(int argc, char **argv)
{
    if (argc > 3) { /* CASE N bucketed: the bucketed run alone, its solves */
        sl_run_t run;
        double cpu;
        if (compute(argv[1], atof(argv[2]), 0, &run, &cpu) != SL_OK)
            return 1;
        for (size_t b = 0; b < run.dc->n_bearings; b++)
            if (run.sizing[b].raceway)
                printf("  %-24s solved %zu of %zu samples, %zu dismissed by their cell (%zu cells bounded)\n",
                       run.sizing[b].bearing->name, run.sizing[b].raceway->cycle[0].solved,
                       run.sizing[b].raceway->cycle[0].samples, run.sizing[b].raceway->cycle[0].cell_dismissed,
                       run.sizing[b].raceway->cycle[0].cells);
        printf("CPU %.2f s\n", cpu);
        sl_run_clear(&run);
        return 0;
    }
    if (argc > 1) {
        compare(argv[1], argc > 2 ? atof(argv[2]) : 0.0, 1);
        return failures ? 1 : 0;
    }
    test_metric_edges();
    test_bound_near_random();
    test_bound_per_sample_random();
    test_box_bound_random();
    test_ramp_history();
    test_noisy_history();
    test_cells_repaid();
    test_repeating_history();
    /* 10^5 samples; 2 x 10^4 in the sanitizer build (SLEWLIFE_TEST_SHORT, CMakeLists.txt: the same code
     * paths, both bucketed, at a fifth of the cost; the life bound is the release build's to hold at 10^5) */
    const char *short_env = getenv("SLEWLIFE_TEST_SHORT");
    double n_work = short_env && strcmp(short_env, "1") == 0 ? 2e4 : 1e5;
    double e = compare("cases/excavator-working-cycle.xml", n_work, 1);
    expect(e <= LIFE_BOUND, "the bucketed life within LIFE_BOUND of the per-sample life (working cycle, 1e5)");
    printf("%s\n", failures ? "FAILED" : "ok");
    return failures ? 1 : 0;
}
