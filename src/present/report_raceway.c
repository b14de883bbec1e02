/* SPDX-License-Identifier: Apache-2.0 */
/* report_raceway.c — the raceway load distribution pages of the report (raceway_pass.h), for
 * the candidate shown when it has <raceway>: the element loads around the ring at the governing
 * load (both pairs, unrolled over psi), the table of the governing contact, the case-core check
 * (the shear under the contact against the core's shear yield, required and given depth), the
 * limiting load diagram computed from the geometry against the maker's curve, and p_max(t) of
 * every cycle with its limits.  Lays out results; computes nothing. */
#include "report_internal.h"

#include "raceway_result.h"
#include "base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CYCLE_PLOTS_PER_PAGE 3

static const sl_sizing_t *raceway_candidate(const sl_report_t *in)
{
    if (in->n_sizing == 0 || in->shown < 0)
        return NULL;
    const sl_sizing_t *s = &in->sizing[in->shown];
    return s->raceway ? s : NULL;
}

static size_t cycles_drawn(const sl_raceway_pass_t *p)
{
    size_t n = 0;
    for (size_t c = 0; c < p->n_cycles; c++)
        n += p->cycle[c].valid;
    return n;
}

int rpt_raceway_pages(const sl_report_t *in)
{
    const sl_sizing_t *s = raceway_candidate(in);
    if (!s)
        return 0;
    size_t n = cycles_drawn(s->raceway);
    return 1 + (int)((n + CYCLE_PLOTS_PER_PAGE - 1) / CYCLE_PLOTS_PER_PAGE);
}

/* the element loads of the governing load, unrolled: psi in (-180, 180] deg, ascending */
static void distribution_plot(doc_t *d, const sl_raceway_pass_t *p, double y, double h)
{
    const sl_raceway_geometry_t *g = &p->model.g;
    int z = g->balls, rows = p->model.rows;
    double *psi = malloc((size_t)z * sizeof *psi), *q = malloc(4 * (size_t)z * sizeof *q);
    int *order = malloc((size_t)z * sizeof *order);
    double *x = malloc((size_t)z * sizeof *x);
    char title[128];
    snprintf(title, sizeof title, "Element loads around the ring at %.3g × the governing load (unrolled)",
             p->pressure.factor);
    sl_plot_t *pl = sl_plot_new(title, "element position ψ, deg", "element load Q, kN");
    if (!psi || !q || !order || !x || !pl) {
        free(psi);
        free(q);
        free(order);
        free(x);
        sl_plot_free(pl);
        rpt_fail(d, "the element-load distribution");
        return;
    }
    for (int j = 0; j < z; j++) {
        double a = g->first_ball_angle + 2.0 * SL_PI * (double)j / (double)z;
        psi[j] = atan2(sin(a), cos(a)) * 180.0 / SL_PI;
        order[j] = j;
    }
    for (int i = 1; i < z; i++) /* insertion sort by psi */
        for (int k = i; k > 0 && psi[order[k]] < psi[order[k - 1]]; k--) {
            int t = order[k];
            order[k] = order[k - 1];
            order[k - 1] = t;
        }
    for (int j = 0; j < z; j++)
        x[j] = psi[order[j]];
    for (int r = 0; r < rows; r++)
        for (int pair = 0; pair < 2; pair++) {
            double *qs = q + (size_t)(2 * r + pair) * (size_t)z;
            const double *src = pair == 0 ? p->q1 : p->q2;
            for (int j = 0; j < z; j++)
                qs[j] = src[r * z + order[j]];
            char label[32];
            if (rows == 2)
                snprintf(label, sizeof label, "row %d, pair %d", r + 1, pair + 1);
            else
                snprintf(label, sizeof label, "pair %d", pair + 1);
            sl_plot_add_series(pl, x, qs, (size_t)z, 1e-3, label);
        }
    sl_plot_include_y(pl, 0.0);
    rpt_plot_status(d, sl_plot_draw(pl, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, h),
                    "the element-load distribution");
    sl_plot_free(pl);
    free(x);
    free(psi);
    free(q);
    free(order);
}

/* the table of the governing contact */
static double contact_table(doc_t *d, const sl_raceway_pass_t *p, double y)
{
    const sl_raceway_point_t *pt = &p->pressure;
    const sl_raceway_result_t *r = &pt->result;
    char v[12][64];
    int z = p->model.g.balls;
    snprintf(v[0], sizeof v[0], "%.2f kN", r->q_max * 1e-3);
    if (p->model.rows == 2)
        snprintf(v[1], sizeof v[1], "%d (row %d), pair %d", r->q_max_ball % z + 1, r->q_max_ball / z + 1, r->q_max_pair);
    else
        snprintf(v[1], sizeof v[1], "%d of %d, pair %d", r->q_max_ball % z + 1, z, r->q_max_pair);
    snprintf(v[2], sizeof v[2], "%.1f°", r->q_max_psi * 180.0 / SL_PI);
    snprintf(v[3], sizeof v[3], "%.2f° (α<sub>0</sub> %.1f°)", r->contact_angle * 180.0 / SL_PI,
             p->model.g.contact_angle * 180.0 / SL_PI);
    snprintf(v[4], sizeof v[4], "%.0f MPa (%s ring)", r->p_max * 1e-6, r->p_max_outer ? "outer" : "inner");
    snprintf(v[5], sizeof v[5], "%.3f mm", r->a * 1e3);
    snprintf(v[6], sizeof v[6], "%.3f mm", r->b * 1e3);
    if (r->truncated)
        snprintf(v[7], sizeof v[7], "yes, %.3f mm over", r->truncation * 1e3);
    else if (p->model.g.edge_angle_inner > 0.0 || p->model.g.edge_angle_outer > 0.0)
        snprintf(v[7], sizeof v[7], "no (reach %.3f of the edge)", pt->result.reach);
    else
        snprintf(v[7], sizeof v[7], "no edge given");
    snprintf(v[8], sizeof v[8], "%.0f MPa", r->tau0 * 1e-6);
    snprintf(v[9], sizeof v[9], "%.3f mm", r->z0 * 1e3);
    if (isfinite(r->safety_load)) /* none: no contact loaded */
        snprintf(v[10], sizeof v[10], "%.3g", r->safety_load);
    else
        snprintf(v[10], sizeof v[10], "none (no contact loaded)");
    char sp[24];
    if (isfinite(r->safety_pressure)) snprintf(sp, sizeof sp, "%.3g", r->safety_pressure);
    else snprintf(sp, sizeof sp, "none");
    snprintf(v[11], sizeof v[11], "%s (1 required)", sp);
    const char *names[12] = {"Q<sub>max</sub>", "element, pair", "ψ", "contact angle under load", "p<sub>0</sub> (p<sub>max</sub>)",
                             "a (semi-major)", "b (semi-minor)", "truncation", "τ<sub>0</sub> (Lundberg–Palmgren)",
                             "z<sub>0</sub>", "(p<sub>lim</sub>/p<sub>max</sub>)³", "p<sub>lim</sub>/p<sub>max</sub>"};
    const char *cells[2 * 13];
    char head[64];
    snprintf(head, sizeof head, "at %.3g × the load", pt->factor);
    cells[0] = "governing contact";
    cells[1] = head;
    for (int k = 0; k < 12; k++) {
        cells[2 * (k + 1)] = names[k];
        cells[2 * (k + 1) + 1] = v[k];
    }
    double w[2] = {130.0, 120.0};
    sl_align_t a[2] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT};
    return rpt_table(d->cr, y, 2, w, a, cells, 13);
}

/* the case-core check: the Tresca shear under the contact against the core's shear yield */
static void case_plot(doc_t *d, const sl_raceway_pass_t *p, double x, double y, double w, double h)
{
    if (!p->has_case) {
        sl_text(d->cr, x, y + 10.0, "<b>Case depth</b>: no core strength given, not checked.", 8.0, SL_ALIGN_LEFT, w);
        return;
    }
    const sl_raceway_case_t *c = &p->case_check;
    double zmm[SL_RACEWAY_PASS_CASE_POINTS], lim_z[2], lim_t[2], giv_z[2], giv_t[2], req_z[2], req_t[2];
    for (int i = 0; i < SL_RACEWAY_PASS_CASE_POINTS; i++)
        zmm[i] = p->case_z[i] * 1e3;
    double zmax = zmm[SL_RACEWAY_PASS_CASE_POINTS - 1], tmax = c->tau_max;
    lim_z[0] = 0.0;
    lim_z[1] = zmax;
    lim_t[0] = lim_t[1] = c->tau_core;
    req_z[0] = req_z[1] = c->required_depth * 1e3 * (1.0 - 1e-9);
    req_z[1] = c->required_depth * 1e3;
    req_t[0] = 0.0;
    req_t[1] = tmax;
    sl_plot_t *pl = sl_plot_new("Case–core check: Tresca shear on the contact axis", "depth z, mm", "τ, MPa");
    if (!pl) {
        rpt_fail(d, "the case-core check");
        return;
    }
    sl_plot_add_series(pl, zmm, p->case_tau, SL_RACEWAY_PASS_CASE_POINTS, 1e-6, "τ<sub>Tresca</sub>(z)");
    sl_plot_add_series(pl, lim_z, lim_t, 2, 1e-6, "core R<sub>p0.2</sub>/2");
    sl_plot_add_series(pl, req_z, req_t, 2, 1e-6, "required depth");
    if (c->given_depth > 0.0) {
        giv_z[0] = c->given_depth * 1e3 * (1.0 - 1e-9);
        giv_z[1] = c->given_depth * 1e3;
        giv_t[0] = 0.0;
        giv_t[1] = tmax;
        sl_plot_add_series(pl, giv_z, giv_t, 2, 1e-6, "given case depth");
    }
    sl_plot_include_y(pl, 0.0);
    rpt_plot_status(d, sl_plot_draw(pl, d->cr, x, y, w, h), "the case-core check");
    sl_plot_free(pl);
}

/* a limit line (Fa ascending, M descending) as a line series of ascending M in kN m */
/* a computed limit line as the makers draw it: x = F_a in kN (increasing), y = M in N m */
static void line_kn(const double *fa, const double *m, size_t n, double *x, double *y)
{
    rpt_line_by_x(fa, m, n, 1e-3, x, y);
}

/* the computed limiting diagram (at p_lim, at truncation), unfactored as the maker draws its
 * curve (drawn where given), and the governing loads times their required safety: the loads the
 * checks were made at */
static void limit_plot(doc_t *d, const sl_sizing_t *s, double x, double y, double w, double h)
{
    const sl_raceway_pass_t *p = s->raceway;
    const sl_bearing_t *b = s->bearing;
    enum { N = SL_RACEWAY_PASS_LIMIT_POINTS };
    double lx[3][N], ly[3][N], cx[SL_BEARING_MAX_CURVE], cy[SL_BEARING_MAX_CURVE];
    sl_plot_t *pl = sl_plot_new("Static limiting load diagram from the raceway (F<sub>r</sub> = 0)",
                                "axial force F<sub>a</sub>, kN", "tilting moment M, kN·m");
    if (!pl) {
        rpt_fail(d, "the computed limiting load diagram");
        return;
    }
    char lab[96];
    line_kn(p->limit_fa, p->limit_m_pressure, p->n_limit, lx[0], ly[0]);
    snprintf(lab, sizeof lab, "p<sub>max</sub> = %.0f MPa (the limit, unfactored)", p->model.p_limit * 1e-6);
    sl_plot_add_series(pl, lx[0], ly[0], p->n_limit, 1e-3, lab);
    if (p->has_truncation_limit) {
        line_kn(p->limit_fa_truncation, p->limit_m_truncation, p->n_limit, lx[2], ly[2]);
        sl_plot_add_series(pl, lx[2], ly[2], p->n_limit, 1e-3, "ellipse at the edge (the limit, unfactored)");
    }
    if (b->n_curve >= 2) {
        double fa[SL_BEARING_MAX_CURVE], m[SL_BEARING_MAX_CURVE];
        for (size_t k = 0; k < b->n_curve; k++) {
            fa[k] = b->curve[k].fa;
            m[k] = b->curve[k].m;
        }
        rpt_line_by_x(fa, m, b->n_curve, 1e-3, cx, cy);
        sl_plot_add_series(pl, cx, cy, b->n_curve, 1e-3, "maker's curve (unfactored)");
    }
    double gm[2], gfa[2];
    size_t ng = 0;
    const sl_raceway_point_t *gov[2] = {&p->pressure, &p->truncation};
    for (int k = 0; k < 2; k++)
        if (gov[k]->valid && (k == 0 || gov[k] != &p->pressure)) {
            gm[ng] = gov[k]->factor * gov[k]->m;
            gfa[ng++] = gov[k]->factor * fabs(gov[k]->fa);
        }
    if (ng)
        sl_plot_add_points(pl, gfa, gm, ng, 1e-3, 1e-3, "governing loads × required safety");
    sl_plot_include_x(pl, 0.0);
    sl_plot_include_y(pl, 0.0);
    rpt_plot_status(d, sl_plot_draw(pl, d->cr, x, y, w, h), "the computed limiting load diagram");
    sl_plot_free(pl);
}

/* p_max(t) of cycle c at fs x load (the check's load) with the limit p_lim */
void rpt_pmax_plot(doc_t *d, const char *title, const sl_cycle_t *cy, const sl_trace_t *p_max, double p_limit,
                   const char *limit_label, double y, double h)
{
    sl_plot_t *pl = sl_plot_new(title, "time t, s", "p<sub>max</sub>, MPa");
    size_t cap = SL_TRACE_POINTS(p_max);
    double *x = malloc(cap * sizeof *x), *v = malloc(cap * sizeof *v);
    if (!pl || !x || !v) {
        sl_plot_free(pl);
        free(x);
        free(v);
        rpt_fail(d, title);
        return;
    }
    for (size_t k = 0; k < cy->n_phases; k++)
        sl_plot_add_band(pl, cy->phase[k].start, cy->phase[k].start + cy->phase[k].duration, cy->phase[k].name);
    size_t n = sl_trace_points(p_max, 0, x, v);
    sl_plot_add_series(pl, x, v, n, 1e-6, "p<sub>max</sub>");
    double tx[2] = {n ? x[0] : 0.0, n ? x[n - 1] : 1.0}, lim[2] = {p_limit, p_limit};
    sl_plot_add_series(pl, tx, lim, 2, 1e-6, limit_label);
    sl_plot_include_y(pl, 0.0);
    rpt_plot_status(d, sl_plot_draw(pl, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, h), title);
    sl_plot_free(pl);
    free(x);
    free(v);
}

static void pmax_plot(doc_t *d, const sl_sizing_t *s, size_t c, double y)
{
    const sl_raceway_pass_t *p = s->raceway;
    const sl_raceway_cycle_t *rc = &p->cycle[c];
    const sl_cycle_t *cy = &d->in->dutycycle->cycle[c];
    char title[400], nm[96];
    rpt_escape(nm, sizeof nm, cy->name);
    int n_title = snprintf(title, sizeof title, "<b>%s</b> — largest contact pressure p<sub>max</sub>(t) at %.3g × the load",
                           nm, d->in->dutycycle->duty.application_factor);
    if (rc->bucket_samples > 0 && n_title > 0 && (size_t)n_title < sizeof title) /* raceway_pass.h: bucketed */
        snprintf(title + n_title, sizeof title - (size_t)n_title, " (one solved sample of each %zu; the checks take the "
                 "largest of every sample)", rc->bucket_samples);
    char lab[96];
    snprintf(lab, sizeof lab, "p<sub>lim</sub> %.0f MPa", p->model.p_limit * 1e-6);
    rpt_pmax_plot(d, title, cy, &rc->p_max, p->model.p_limit, lab, y, 236.0);
}

static void page_distribution(doc_t *d, const sl_sizing_t *s)
{
    const sl_raceway_pass_t *p = s->raceway;
    const sl_raceway_geometry_t *g = &p->model.g;
    const sl_dutycycle_t *dc = d->in->dutycycle;
    double y = rpt_heading(d, MARGIN, "Raceway load distribution");
    char line[1400], name[96], src[200];
    rpt_escape(name, sizeof name, s->bearing->name);
    rpt_escape(src, sizeof src, p->pressure.source);
    const sl_check_t *pc = NULL;
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, SL_CHECK_RACEWAY_PRESSURE) == 0)
            pc = &s->check[k];
    char life[420] = "";
    if (isfinite(p->life_difference))
        snprintf(life, sizeof life, " Life from the element loads (ISO/TS 16281 style, contact ratings from C<sub>a</sub> = "
                 "%.4g kN, information only): L<sub>10r</sub> = %.4g h against the closed form L<sub>10</sub> = %.4g h "
                 "(%+.1f %%); the verdict takes %s.", s->ratings.ca * 1e-3, p->l10r_hours, p->l10_closed_hours,
                 p->life_difference, dc->duty.life_basis == SL_LIFE_SERVICE_CURVE ? "the maker's service-life curve"
                                                                                   : "the closed form");
    char rings[200] = "rigid rings";
    if (p->flexible) /* with this structure (raceway_flexible.c): the element loads are the flexible rings' */
        snprintf(rings, sizeof rings, "flexible rings on this structure: Q<sub>max</sub> %.2f kN, %.3g × the rigid "
                 "rings' %.2f kN", p->pressure.result.q_max * 1e-3,
                 p->flexible_rigid_q_max > 0.0 ? p->pressure.result.q_max / p->flexible_rigid_q_max : 1.0,
                 p->flexible_rigid_q_max * 1e-3);
    snprintf(line, sizeof line, "Bearing <b>%s</b>: %s%d balls of %.1f mm on D<sub>pw</sub> %.0f mm, α<sub>0</sub> %.0f°, "
             "conformity %.3f / %.3f, %s, exact Hertz (elliptic integrals). Governing load: %s "
             "(F<sub>a</sub> %.1f kN, F<sub>r</sub> %.1f kN along and %.1f kN across the side M presses down, M %.1f "
             "kN·m, required safety %.2f). With the raceway given the <b>static verdict is the distribution's</b>, "
             "every check at the required safety times the load: p<sub>max</sub> ≤ p<sub>lim</sub>, shown as the safety "
             "on the load f<sub>s</sub> (p<sub>lim</sub>/p<sub>max</sub>)³ ≥ f<sub>s</sub> (ISO 76's basis)%s%s%s; "
             "C<sub>0a</sub>/P<sub>0</sub> or the maker's curve is shown as a cross-check only.%s",
             name, p->model.rows == 2 ? "two rows of " : "", g->balls, g->ball_diameter * 1e3, g->pitch_diameter * 1e3,
             g->contact_angle * 180.0 / SL_PI, g->conformity_inner, g->conformity_outer, rings, src, p->pressure.fa * 1e-3,
             p->pressure.fr * 1e-3, p->pressure.fr_t * 1e-3, p->pressure.m * 1e-3, p->pressure.factor,
             pc ? (pc->pass ? ", <span foreground='#1a7f37'><b>pass</b></span>"
                            : ", <span foreground='#c0392b'><b>FAIL</b></span>") : "",
             p->truncation.valid ? ", the contact ellipse inside the raceway edge" : "",
             p->has_case ? ", the case depth against the subsurface shear" : "", life);
    y += sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 4.0;
    distribution_plot(d, p, y, 200.0);
    y += 208.0;
    double y_table = y;
    contact_table(d, p, y);
    case_plot(d, p, MARGIN + 262.0, y_table - 4.0, PAGE_W - 2 * MARGIN - 262.0, 172.0);
    y = y_table + 176.0;
    limit_plot(d, s, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, 250.0);
    (void)dc;
}

/* per cycle: its governing sample and figures */
static void cycles_table(doc_t *d, const sl_raceway_pass_t *p, double y)
{
    const sl_dutycycle_t *dc = d->in->dutycycle;
    size_t rows = cycles_drawn(p) + 1;
    const char **cells = calloc(rows * 6, sizeof *cells);
    char (*text)[96] = calloc(rows * 6, sizeof *text);
    if (!cells || !text) {
        free(cells);
        free(text);
        rpt_fail(d, "the table of the raceway per cycle");
        return;
    }
    const char *head[6] = {"cycle", "governing sample", "p<sub>max</sub> MPa at f<sub>s</sub>×", "Q<sub>max</sub> kN", "edge reach",
                           "required case depth mm"};
    for (int k = 0; k < 6; k++)
        cells[k] = head[k];
    size_t r = 1;
    for (size_t c = 0; c < p->n_cycles; c++) {
        const sl_raceway_cycle_t *cy = &p->cycle[c];
        if (!cy->valid)
            continue;
        char (*row)[96] = &text[r * 6];
        rpt_escape(row[0], 96, dc->cycle[c].name);
        char ph[64];
        rpt_escape(ph, sizeof ph, dc->cycle[c].phase[cy->governing.phase].name);
        snprintf(row[1], 96, "%s, t = %.2f s", ph, cy->governing.time);
        snprintf(row[2], 96, "%.0f", cy->governing.result.p_max * 1e-6);
        snprintf(row[3], 96, "%.2f", cy->governing.result.q_max * 1e-3);
        if (cy->truncation.valid)
            snprintf(row[4], 96, "%.3f", cy->truncation.result.reach);
        else
            snprintf(row[4], 96, "no edge");
        if (cy->has_case)
            snprintf(row[5], 96, "%.2f", cy->case_check.required_depth * 1e3);
        else
            snprintf(row[5], 96, "—");
        for (int k = 0; k < 6; k++)
            cells[r * 6 + k] = row[k];
        r++;
    }
    double w[6] = {90, 110, 60, 60, 65, 110};
    sl_align_t a[6] = {SL_ALIGN_LEFT, SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT};
    y = rpt_heading(d, y, "Raceway per cycle");
    y = rpt_table(d->cr, y, 6, w, a, cells, r);
    sl_text(d->cr, MARGIN, y, "One warm-started solve of the rigid-ring distribution at every sample at the application "
            "factor times its load; the edge reach is "
            "(α + asin(2a/D<sub>w</sub>)) over the edge angle, the largest over every contact (1 = the ellipse reaches "
            "the edge); the case depth is where the Tresca shear on the axis of the governing contact falls to the core's "
            "R<sub>p0.2</sub>/2.", 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN);
    free(cells);
    free(text);
}

void rpt_draw_raceway(doc_t *d)
{
    const sl_sizing_t *s = raceway_candidate(d->in);
    if (!s)
        return;
    rpt_new_page(d, "Raceway load distribution", CAIRO_PDF_OUTLINE_ROOT);
    page_distribution(d, s);
    const sl_raceway_pass_t *p = s->raceway;
    size_t drawn = 0;
    for (size_t c = 0; c < p->n_cycles; c++) {
        if (!p->cycle[c].valid)
            continue;
        if (drawn % CYCLE_PLOTS_PER_PAGE == 0) {
            char bm[160];
            snprintf(bm, sizeof bm, "Raceway p_max — %s", d->in->dutycycle->cycle[c].name);
            rpt_new_page(d, bm, CAIRO_PDF_OUTLINE_ROOT);
        }
        pmax_plot(d, s, c, MARGIN + 250.0 * (double)(drawn % CYCLE_PLOTS_PER_PAGE));
        drawn++;
    }
    if (drawn % CYCLE_PLOTS_PER_PAGE != 0) /* room below the last plot: the cycles' figures */
        cycles_table(d, p, MARGIN + 250.0 * (double)(drawn % CYCLE_PLOTS_PER_PAGE) + 4.0);
}

void rpt_raceway_static_lines(sl_plot_t *pl, const sl_sizing_t *s, double buf[4][SL_RACEWAY_PASS_LIMIT_POINTS])
{
    const sl_raceway_pass_t *p = s ? s->raceway : NULL;
    if (!p || p->n_limit == 0)
        return;
    /* both at f_s x load = p_lim (the limit / f_s), as the sizing's own line: one basis on the diagram */
    line_kn(p->limit_fa_required, p->limit_m_required, p->n_limit, buf[0], buf[1]);
    sl_plot_add_series(pl, buf[0], buf[1], p->n_limit, 1e-3,
                       "raceway: p<sub>max</sub> = p<sub>lim</sub>, limit / f<sub>s</sub> (decides)");
    if (p->has_truncation_limit) {
        line_kn(p->limit_fa_truncation_required, p->limit_m_truncation_required, p->n_limit, buf[2], buf[3]);
        sl_plot_add_series(pl, buf[2], buf[3], p->n_limit, 1e-3,
                           "raceway: ellipse at the edge, limit / f<sub>s</sub> (decides)");
    }
    for (size_t k = 0; k < p->n_limit; k++) {
        sl_plot_include_x(pl, buf[0][k]);
        sl_plot_include_y(pl, buf[1][k] * 1e-3);
    }
}
