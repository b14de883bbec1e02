/* SPDX-License-Identifier: Apache-2.0 */
/* report_roller.c — the roller raceway load distribution page of the report (roller_pass.h), for
 * the candidate shown when it has a roller <raceway>: the roller loads around the ring at the
 * governing load per row, the rows' table (rollers loaded, largest roller load, line load and
 * p_max, the row's share of the ring load), the slice pressures along the roller of the largest
 * p_max, the limiting load diagram computed from the geometry, and p_max(t) of the main cycle.
 * Lays out results; computes nothing. */
#include "report_internal.h"

#include "roller_result.h"
#include "base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const sl_sizing_t *roller_candidate(const sl_report_t *in)
{
    if (in->n_sizing == 0 || in->shown < 0)
        return NULL;
    const sl_sizing_t *s = &in->sizing[in->shown];
    return s->roller && s->roller->pressure.valid ? s : NULL;
}

int rpt_roller_pages(const sl_report_t *in)
{
    return roller_candidate(in) ? 2 : 0; /* the distribution; case depth, truncation and the closed forms */
}

static const sl_check_t *find_check(const sl_sizing_t *s, const char *id)
{
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, id) == 0)
            return &s->check[k];
    return NULL;
}

/* a check's outcome in words with its colour */
static const char *verdict_word(const sl_check_t *c)
{
    if (!c || c->not_verified)
        return "<b>not verified</b>";
    return c->pass ? "<span foreground='#1a7f37'><b>pass</b></span>" : "<span foreground='#c0392b'><b>FAIL</b></span>";
}

static const char *row_name(sl_roller_row_kind_t k)
{
    static const char *const w[] = {"main axial", "retaining", "radial", "crossed"};
    return w[k];
}

/* the roller loads of the governing load, unrolled over psi in (-180, 180] deg; a crossed row as
 * its two directions (even and odd rollers) */
static void loads_plot(doc_t *d, const sl_roller_pass_t *p, double y, double h)
{
    const sl_roller_model_t *m = &p->model;
    char title[128];
    snprintf(title, sizeof title, "Roller loads around the ring at %.3g × the governing load (unrolled)",
             p->pressure.factor);
    sl_plot_t *pl = sl_plot_new(title, "roller position ψ, deg", "roller load Q, kN");
    double *x = malloc(SL_ROLLER_MAX_ROLLERS * 2 * SL_ROLLER_MAX_ROWS * sizeof *x);
    double *q = malloc(SL_ROLLER_MAX_ROLLERS * 2 * SL_ROLLER_MAX_ROWS * sizeof *q);
    if (!pl || !x || !q) {
        sl_plot_free(pl);
        free(x);
        free(q);
        rpt_fail(d, "the roller-load distribution");
        return;
    }
    int series = 0;
    for (int r = 0; r < m->rows; r++) {
        int z = m->row[r].z, sets = m->row[r].kind == SL_ROLLER_ROW_CROSSED ? 2 : 1;
        for (int set = 0; set < sets; set++) {
            double *xs = x + (size_t)series * SL_ROLLER_MAX_ROLLERS, *qs = q + (size_t)series * SL_ROLLER_MAX_ROLLERS;
            int n = 0;
            for (int j = set; j < z; j += sets) { /* insertion by psi */
                double a = m->g.first_roller_angle + 2.0 * SL_PI * (double)j / (double)z;
                double psi = atan2(sin(a), cos(a)) * 180.0 / SL_PI;
                int k = n++;
                for (; k > 0 && xs[k - 1] > psi; k--) {
                    xs[k] = xs[k - 1];
                    qs[k] = qs[k - 1];
                }
                xs[k] = psi;
                qs[k] = p->q[r][j];
            }
            char label[48];
            if (sets == 2)
                snprintf(label, sizeof label, "%s rollers (carry %sF<sub>a</sub>)", set ? "odd" : "even", set ? "−" : "+");
            else
                snprintf(label, sizeof label, "%s row", row_name(m->row[r].kind));
            sl_plot_add_series(pl, xs, qs, (size_t)n, 1e-3, label);
            series++;
        }
    }
    sl_plot_include_y(pl, 0.0);
    rpt_plot_status(d, sl_plot_draw(pl, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, h),
                    "the roller-load distribution");
    sl_plot_free(pl);
    free(x);
    free(q);
}

/* the rows at the governing load */
static double rows_table(doc_t *d, const sl_roller_pass_t *p, double y)
{
    const sl_roller_model_t *m = &p->model;
    const sl_roller_result_t *res = &p->pressure.result;
    enum { COLS = 9 };
    const char *cells[(SL_ROLLER_MAX_ROWS + 1) * COLS];
    char text[SL_ROLLER_MAX_ROWS][COLS][48];
    const char *head[COLS] = {"row", "rollers", "D<sub>we</sub> × L<sub>we</sub> mm", "D<sub>pw</sub> mm", "loaded",
                              "Q<sub>max</sub> kN", "q'<sub>max</sub> N/mm", "p<sub>max</sub> MPa",
                              "F<sub>a</sub> / F<sub>r</sub> kN, M kN·m"};
    for (int k = 0; k < COLS; k++)
        cells[k] = head[k];
    for (int r = 0; r < m->rows; r++) {
        const sl_roller_row_model_t *w = &m->row[r];
        const sl_roller_row_result_t *o = &res->row[r];
        char (*t)[48] = text[r];
        snprintf(t[0], 48, "%s", row_name(w->kind));
        snprintf(t[1], 48, "%d", w->z);
        snprintf(t[2], 48, "%.0f × %.1f", m->g.row[r].roller_diameter * 1e3, w->lwe * 1e3);
        snprintf(t[3], 48, "%.0f", m->g.row[r].pitch_diameter * 1e3);
        snprintf(t[4], 48, "%d", o->loaded);
        snprintf(t[5], 48, "%.2f", o->q_max * 1e-3);
        snprintf(t[6], 48, "%.0f", o->line_max * 1e-3);
        snprintf(t[7], 48, "%.0f%s", o->p_max * 1e-6, r == res->p_max_row ? " (largest)" : "");
        snprintf(t[8], 48, "%.1f / %.1f, %.1f", o->fa * 1e-3, o->fr * 1e-3, o->m * 1e-3);
        for (int k = 0; k < COLS; k++)
            cells[(r + 1) * COLS + k] = t[k];
    }
    double w[COLS] = {58, 40, 62, 44, 38, 46, 52, 66, 93};
    sl_align_t a[COLS] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT,
                          SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT};
    return rpt_table(d->cr, y, COLS, w, a, cells, (size_t)m->rows + 1);
}

/* the slice pressures along the roller of the largest p_max */
static void slice_plot(doc_t *d, const sl_roller_pass_t *p, double x, double y, double w, double h)
{
    const sl_roller_model_t *m = &p->model;
    const sl_roller_row_model_t *row = &m->row[p->slice_row];
    char title[128];
    snprintf(title, sizeof title, "Slices of the roller of p<sub>max</sub> (%s row, %d)", row_name(row->kind),
             p->slice_roller);
    sl_plot_t *pl = sl_plot_new(title, "position along the roller s, mm", "p, MPa");
    if (!pl) {
        rpt_fail(d, "the slice pressures");
        return;
    }
    double s[SL_ROLLER_MAX_SLICES], lim[2] = {m->p_limit, m->p_limit}, ends[2];
    for (int k = 0; k < m->slices; k++)
        s[k] = row->s[k] * 1e3;
    ends[0] = -0.5 * row->lwe * 1e3;
    ends[1] = 0.5 * row->lwe * 1e3;
    sl_plot_add_series(pl, s, p->slice_p, (size_t)m->slices, 1e-6, "slice pressure");
    char lab[64];
    snprintf(lab, sizeof lab, "p<sub>lim</sub> %.0f MPa", m->p_limit * 1e-6);
    sl_plot_add_series(pl, ends, lim, 2, 1e-6, lab);
    sl_plot_include_y(pl, 0.0);
    rpt_plot_status(d, sl_plot_draw(pl, d->cr, x, y, w, h), "the slice pressures");
    sl_plot_free(pl);
}

/* the second line a diagram of the slices sets against their limit: its points and label */
typedef struct {
    const double *fa, *m;
    size_t n;
    const char *label;
} line_t;

_Static_assert(SL_ROLLER_PASS_LIMIT_POINTS <= SL_BEARING_MAX_CURVE, "a line's points fit the curve's buffer");

/* the computed limiting diagram (unfactored) against a second line, with the governing load
 * times its required safety; what names the plot in a failure */
static void slices_diagram(doc_t *d, const sl_roller_pass_t *p, const char *title, const char *prefix,
                           const line_t *other, const char *what, double x, double y, double w, double h)
{
    double lx[SL_ROLLER_PASS_LIMIT_POINTS], ly[SL_ROLLER_PASS_LIMIT_POINTS];
    double ox[SL_BEARING_MAX_CURVE], oy[SL_BEARING_MAX_CURVE];
    sl_plot_t *pl = sl_plot_new(title, "axial force F<sub>a</sub>, kN", "tilting moment M, kN·m");
    if (!pl) {
        rpt_fail(d, what);
        return;
    }
    rpt_line_by_x(p->limit_fa, p->limit_m_pressure, p->n_limit, 1e-3, lx, ly);
    rpt_line_by_x(other->fa, other->m, other->n, 1e-3, ox, oy);
    char lab[96];
    snprintf(lab, sizeof lab, "%sp<sub>max</sub> = %.0f MPa", prefix, p->model.p_limit * 1e-6);
    sl_plot_add_series(pl, lx, ly, p->n_limit, 1e-3, lab);
    sl_plot_add_series(pl, ox, oy, other->n, 1e-3, other->label);
    double gm = p->pressure.factor * p->pressure.m, gfa = p->pressure.factor * fabs(p->pressure.fa);
    sl_plot_add_points(pl, &gfa, &gm, 1, 1e-3, 1e-3, "governing load × f<sub>s</sub>");
    sl_plot_include_x(pl, 0.0);
    sl_plot_include_y(pl, 0.0);
    rpt_plot_status(d, sl_plot_draw(pl, d->cr, x, y, w, h), what);
    sl_plot_free(pl);
}

/* the computed limiting diagram (unfactored) and the limit over the required safety */
static void limit_plot(doc_t *d, const sl_sizing_t *s, double x, double y, double w, double h)
{
    const sl_roller_pass_t *p = s->roller;
    line_t required = {p->limit_fa_required, p->limit_m_required, p->n_limit, "the limit / f<sub>s</sub>"};
    slices_diagram(d, p, "Limiting diagram from the slices (F<sub>r</sub> = 0)", "", &required,
                   "the computed limiting load diagram", x, y, w, h);
}

/* p_max(t) of cycle c at fs x load, with p_lim */
static void pmax_plot(doc_t *d, const sl_roller_pass_t *p, size_t c, double y, double h)
{
    const sl_roller_cycle_t *rc = &p->cycle[c];
    const sl_cycle_t *cy = &d->in->dutycycle->cycle[c];
    char title[200], nm[96];
    rpt_escape(nm, sizeof nm, cy->name);
    snprintf(title, sizeof title, "<b>%s</b> — largest slice pressure p<sub>max</sub>(t) at %.3g × the load (every "
             "sample solved)", nm, d->in->dutycycle->duty.application_factor);
    rpt_pmax_plot(d, title, cy, &rc->p_max, p->model.p_limit, "p<sub>lim</sub>", y, h);
}

static void draw_second_page(doc_t *d, const sl_sizing_t *s);

void rpt_draw_roller(doc_t *d)
{
    const sl_sizing_t *s = roller_candidate(d->in);
    if (!s)
        return;
    const sl_roller_pass_t *p = s->roller;
    const sl_roller_model_t *m = &p->model;
    const sl_roller_point_t *pt = &p->pressure;
    const sl_dutycycle_t *dc = d->in->dutycycle;
    rpt_new_page(d, "Roller raceway load distribution", CAIRO_PDF_OUTLINE_ROOT);
    double y = rpt_heading(d, MARGIN, "Roller raceway load distribution");
    const sl_check_t *pc = NULL;
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, SL_CHECK_RACEWAY_PRESSURE) == 0)
            pc = &s->check[k];
    static const char *const profiles[] = {"straight", "crowned", "logarithmic (Lundberg)"};
    char name[96], src[200], life[400] = "", line[1800];
    rpt_escape(name, sizeof name, s->bearing->name);
    rpt_escape(src, sizeof src, pt->source);
    if (isfinite(p->life_difference))
        snprintf(life, sizeof life, " Life from the roller loads (ISO/TS 16281 slice method, contact ratings from the "
                 "geometry, information only): L<sub>10r</sub> = %.4g h against the closed form L<sub>10</sub> = %.4g h "
                 "(%+.1f %%); the verdict takes %s.", p->l10r_hours, p->l10_closed_hours, p->life_difference,
                 dc->duty.life_basis == SL_LIFE_SERVICE_CURVE ? "the maker's service-life curve" : "the closed form");
    snprintf(line, sizeof line, "Bearing <b>%s</b>: %s, %s rollers cut into %d slice%s each, rigid rings, line contact "
             "q = c<sub>l</sub> w δ<sup>10/9</sup> (ISO/TS 16281). Governing load: %s (F<sub>a</sub> %.1f kN, F<sub>r</sub> "
             "%.1f kN along and %.1f kN across the side M presses down, M %.1f kN·m, required safety %.2f). The <b>static "
             "verdict is the distribution's</b>, every sample solved at the required safety times its load: "
             "p<sub>max</sub> = %.0f MPa ≤ p<sub>lim</sub> %.0f MPa, as the safety on the load f<sub>s</sub> "
             "(p<sub>lim</sub>/p<sub>max</sub>)² = %.3g ≥ %.3g%s. Case depth from the line contact's subsurface shear: "
             "%s; truncation: %s (next page). Closed form at the same load: P<sub>ea</sub> = "
             "0.75 F<sub>r</sub> + |F<sub>a</sub>| + 2M/D<sub>pw</sub> = %.1f kN; C<sub>0a</sub>/P<sub>0</sub> or the "
             "maker's curve is a cross-check only.%s",
             name, m->g.arrangement == SL_ROLLER_CROSSED ? "crossed rollers" : "three rows of rollers",
             profiles[m->g.profile], m->slices, m->slices == 1 ? "" : "s", src, pt->fa * 1e-3, pt->fr * 1e-3,
             pt->fr_t * 1e-3, pt->m * 1e-3,
             pt->factor, pt->result.p_max * 1e-6, m->p_limit * 1e-6, pt->factor * pt->result.safety_load, pt->factor,
             pc ? (pc->pass ? ", <span foreground='#1a7f37'><b>pass</b></span>"
                            : ", <span foreground='#c0392b'><b>FAIL</b></span>") : "",
             verdict_word(find_check(s, SL_CHECK_RACEWAY_CASE_DEPTH)),
             verdict_word(find_check(s, SL_CHECK_RACEWAY_TRUNCATION)), p->pea_closed * 1e-3, life);
    y += sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 4.0;
    loads_plot(d, p, y, 180.0);
    y += 188.0;
    y = rows_table(d, p, y) + 8.0;
    double half = 0.5 * (PAGE_W - 2 * MARGIN);
    slice_plot(d, p, MARGIN - 10.0, y, half + 5.0, 190.0);
    limit_plot(d, s, MARGIN + half + 5.0, y, half + 5.0, 190.0);
    y += 198.0;
    size_t main = sl_dutycycle_main_cycle(dc);
    if (main < p->n_cycles && p->cycle[main].valid && y + 120.0 < PAGE_H - MARGIN)
        pmax_plot(d, p, main, y, fmin(170.0, PAGE_H - MARGIN - y - 10.0));
    draw_second_page(d, s);
}

/* ---- the second page: case depth, truncation, the closed forms against the distribution ---- */

/* the case-core figures of each row at its governing slice */
static double case_table(doc_t *d, const sl_roller_pass_t *p, double y)
{
    const sl_roller_model_t *m = &p->model;
    enum { COLS = 8 };
    const char *cells[(SL_ROLLER_MAX_ROWS + 1) * COLS];
    char text[SL_ROLLER_MAX_ROWS][COLS][48];
    const char *head[COLS] = {"row", "q'<sub>max</sub> N/mm", "p<sub>0</sub> MPa", "b mm",
                              "τ<sub>max</sub> MPa at z mm", "|τ<sub>xz</sub>| MPa at z mm", "required mm", "given mm"};
    for (int k = 0; k < COLS; k++)
        cells[k] = head[k];
    size_t n = 1;
    for (int r = 0; r < m->rows; r++) {
        const sl_roller_case_t *k = &p->case_row[r];
        if (k->row != r)
            continue;
        char (*t)[48] = text[r];
        snprintf(t[0], 48, "%s%s", row_name(m->row[r].kind), r == p->case_governing ? " (decides)" : "");
        snprintf(t[1], 48, "%.0f", k->line_load * 1e-3);
        snprintf(t[2], 48, "%.0f", k->p0 * 1e-6);
        snprintf(t[3], 48, "%.3f", k->b * 1e3);
        snprintf(t[4], 48, "%.0f at %.2f", k->c.tau_max * 1e-6, k->c.z_tau_max * 1e3);
        snprintf(t[5], 48, "%.0f at %.2f", k->tau_ortho * 1e-6, k->z_ortho * 1e3);
        snprintf(t[6], 48, "%.2f", k->c.required_depth * 1e3);
        snprintf(t[7], 48, "%.2f", k->c.given_depth * 1e3);
        for (int c = 0; c < COLS; c++)
            cells[n * COLS + c] = t[c];
        n++;
    }
    double w[COLS] = {74, 58, 50, 44, 80, 80, 56, 52};
    sl_align_t a[COLS] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT,
                          SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT};
    return rpt_table(d->cr, y, COLS, w, a, cells, n);
}

/* the case depth and truncation in words, the table; returns the y below */
static double case_and_truncation(doc_t *d, const sl_sizing_t *s, double y)
{
    const sl_roller_pass_t *p = s->roller;
    const sl_roller_model_t *m = &p->model;
    const sl_check_t *c = find_check(s, SL_CHECK_RACEWAY_CASE_DEPTH);
    char line[1400];
    if (p->case_governing >= 0 && c) {
        const sl_roller_case_t *k = &p->case_row[p->case_governing];
        snprintf(line, sizeof line, "<b>Case depth</b> (%s): at each row's governing slice, the largest line load q' of "
                 "the row at the required safety times its load over every sample, spectrum row and load case, the "
                 "Hertz line contact (p<sub>0</sub> = √(q' E*/(π R')), b = 2q'/(π p<sub>0</sub>)) loads the raceway; "
                 "the Tresca shear on its axis (McEwen's stresses, plane strain; 0.300 p<sub>0</sub> at 0.786 b, "
                 "Johnson §4.2) falls below the core's R<sub>p0.2</sub>/2 = %.0f MPa at the required depth, the ball "
                 "raceway's case-core rule. The %s row needs %.2f mm against the given %.2f mm. The orthogonal shear "
                 "(0.250 p<sub>0</sub> at 0.5 b) is shown for comparison.", verdict_word(c), k->c.tau_core * 1e-6,
                 row_name(m->row[p->case_governing].kind), k->c.required_depth * 1e3, k->c.given_depth * 1e3);
    } else {
        snprintf(line, sizeof line, "<b>Case depth</b> (%s): %s.", verdict_word(c), c ? c->basis : "");
    }
    y += sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 4.0;
    if (p->case_governing >= 0)
        y = case_table(d, p, y) + 6.0;
    const sl_roller_row_model_t *row = &m->row[p->slice_row];
    const sl_check_t *tc = find_check(s, SL_CHECK_RACEWAY_TRUNCATION);
    if (p->trunc_governing >= 0) {
        int r = p->trunc_governing;
        const sl_roller_row_model_t *w = &m->row[r];
        snprintf(line, sizeof line, "<b>Truncation</b> (%s): the roller's loaded length shifted by its axial play "
                 "must stay on the raceway's usable width (ISO 281's L<sub>we</sub> is the contact where it is "
                 "shortest). The %s row's outermost loaded slice ends %.2f mm from the roller's centre; 2 x %.2f mm + the "
                 "play %.2f mm%s = %.2f mm against the width %.2f mm. The pressure there, %.0f MPa, is what a "
                 "straight roller (its full line load to its end) puts on the raceway's edge once it reaches it.",
                 verdict_word(tc), row_name(w->kind), p->reach[r].reach * 1e3, p->reach[r].reach * 1e3,
                 w->axial_play * 1e3, m->g.row[r].has_axial_play ? "" : " (the width less the roller length)",
                 p->trunc_required[r] * 1e3, w->raceway_width * 1e3, p->reach[r].pressure * 1e-6);
    } else {
        snprintf(line, sizeof line, "<b>Truncation</b> (%s): a roller's contact is its effective length L<sub>we</sub> "
                 "(the slices) by the width 2b across it, and the slice model puts all of L<sub>we</sub> on the raceway; "
                 "at the governing load the roller of p<sub>max</sub> carries load on %.1f of its %.1f mm. The roller "
                 "ends' edge pressure is in the slices' p<sub>max</sub>; a reach over the raceway's edge, the ball "
                 "raceway's truncation, needs the raceway's usable width (&lt;row&gt; raceway-width), which the input "
                 "does not give.", verdict_word(tc), p->slice_loaded_length * 1e3, row->lwe * 1e3);
    }
    y += sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 8.0;
    return y;
}

/* a ratio's difference in words: "12.3 % above", "4.5 % below", "the same within 1 %" */
static void ratio_words(char *buf, size_t size, double ratio, const char *above, const char *below)
{
    if (fabs(ratio - 1.0) < 0.01)
        snprintf(buf, size, "the same within 1 %%");
    else
        snprintf(buf, size, "%.1f %% %s", fabs(ratio - 1.0) * 100.0, ratio > 1.0 ? above : below);
}

/* the annex paragraph, generated from the pass' figures */
static double annex_text(doc_t *d, const sl_sizing_t *s, double y)
{
    const sl_roller_pass_t *p = s->roller;
    const sl_roller_model_t *m = &p->model;
    const sl_roller_point_t *pt = &p->pressure;
    const sl_check_t *closed = find_check(s, SL_CHECK_STATIC_SAFETY);
    int crossed = m->g.arrangement == SL_ROLLER_CROSSED;
    static const char *const profiles[] = {"straight", "crowned", "logarithmic"};
    char src[200], basis[300], w_safety[64], w_fa[64], w_m[64], rigid[400] = "", play[200] = "", profile[300];
    rpt_escape(src, sizeof src, pt->source);
    rpt_escape(basis, sizeof basis, p->annex_curve ? "the maker's static limiting load curve by the series' rule"
                                                   : closed ? closed->basis : "C0a / P0");
    ratio_words(w_safety, sizeof w_safety, p->annex_safety_ratio, "more favourable", "less favourable");
    ratio_words(w_fa, sizeof w_fa, p->annex_fa_ratio, "more", "less");
    ratio_words(w_m, sizeof w_m, p->annex_m_ratio, "more", "less");
    if (isfinite(p->annex_k_rigid))
        snprintf(rigid, sizeof rigid, " Rigid rings of line contacts without play would give k = 2π/I = %.3g for the "
                 "two axial rows (I = ∫cos<sup>19/9</sup>ψ dψ over the half ring, the rigid-ring load integral for "
                 "line contact): the distribution's k = %.3g departs from it by the play and the profile, the "
                 "closed form's %.3g by its maker's margin.", p->annex_k_rigid, p->annex_k_dist, p->annex_k_closed);
    if (p->annex_clearance > 0.0)
        snprintf(play, sizeof play, " The play (up to %.3g mm a row) shortens the loaded zone under M below the half "
                 "ring, so fewer rollers share the moment than a closed form assumes.", p->annex_clearance * 1e3);
    else if (p->annex_clearance < 0.0)
        snprintf(play, sizeof play, " The preload (%.3g mm) loads the rollers before any load: part of the pressure "
                 "is spent on it.", -p->annex_clearance * 1e3);
    if (m->g.profile == SL_ROLLER_STRAIGHT)
        snprintf(profile, sizeof profile, "the straight rollers share it evenly along their length (p<sub>max</sub> "
                 "the mean line load's)");
    else
        snprintf(profile, sizeof profile, "the %s profile keeps the line load off the roller ends, its middle "
                 "slices above the mean", profiles[m->g.profile]);
    char line[3000];
    snprintf(line, sizeof line, "<b>Annex: the closed forms against the distribution</b> on the same bearing and the "
             "same loads. At the governing load (%s) the distribution's safety on the load is %.3g; the closed form "
             "(%s) gives %.3g there, %s. Alone, F<sub>a</sub> reaches the distribution's limit (p<sub>max</sub> = "
             "%.0f MPa) at %.0f kN against the closed form's %.0f kN (%s), and M alone at %.0f kN·m against %.0f "
             "kN·m (%s): the moment factor k = F<sub>a,lim</sub> D<sub>pw</sub> / M<sub>lim</sub> is %.3g on the "
             "distribution and %.3g in the closed form. Why they differ: under F<sub>a</sub> alone %s carry the same "
             "load (%s): the axial difference is the rating's own (C<sub>0a</sub> %s) against the slices' "
             "p<sub>max</sub>, not the distribution's. Under M the rigid rings tilt and the roller loads fall off as "
             "cos<sup>10/9</sup>ψ over the loaded zone%s.%s%s The static verdict takes the distribution; the closed "
             "form is its cross-check.",
             src, p->annex_safety_dist, basis, p->annex_safety_closed, w_safety, m->p_limit * 1e-6,
             p->annex_fa_dist * 1e-3, p->annex_fa_closed * 1e-3, w_fa, p->annex_m_dist * 1e-3,
             p->annex_m_closed * 1e-3, w_m, p->annex_k_dist, p->annex_k_closed,
             crossed ? "the half of the crossed rollers that faces it" : "all the rollers of the main axial row",
             profile, s->ratings.from_geometry ? "from ISO 76's geometry formula" : s->bearing->sample_data
                                                  ? "the catalogue's, sample data" : "the maker's",
             crossed ? ", the even rollers on one half of the ring and the odd on the other"
                     : ", shared by the main axial row on one half and the retaining row on the other",
             play, rigid);
    return y + sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;
}

/* the computed limiting diagram against the closed form's line (both unfactored) */
static void annex_plot(doc_t *d, const sl_sizing_t *s, double y, double h)
{
    const sl_roller_pass_t *p = s->roller;
    line_t closed = {p->annex_line_fa, p->annex_line_m, p->annex_n_line,
                     p->annex_curve ? "the maker's static curve" : "closed form C<sub>0a</sub> = P<sub>0</sub>"};
    slices_diagram(d, p, "The closed form against the slices (F<sub>r</sub> = 0, without f<sub>s</sub>)", "slices: ",
                   &closed, "the closed forms against the distribution", MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0,
                   h);
}

static void draw_second_page(doc_t *d, const sl_sizing_t *s)
{
    rpt_new_page(d, "Roller raceway: case depth and the closed forms", CAIRO_PDF_OUTLINE_ROOT);
    double y = rpt_heading(d, MARGIN, "Roller raceway: case depth, truncation, the closed forms");
    y = case_and_truncation(d, s, y);
    if (!s->roller->annex_valid) {
        sl_text(d->cr, MARGIN, y, "<b>Annex</b>: the closed form could not be set against the distribution (no "
                "limiting diagram or no closed-form safety at the governing load).", 7.5, SL_ALIGN_LEFT,
                PAGE_W - 2 * MARGIN);
        return;
    }
    y = annex_text(d, s, y);
    annex_plot(d, s, y, fmin(300.0, PAGE_H - MARGIN - y - 10.0));
}
