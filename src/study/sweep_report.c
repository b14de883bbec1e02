/* SPDX-License-Identifier: Apache-2.0 */
/* sweep_report.c — the PDF of a design study (sweep.h): a front page with the study, then
 *   grid: per parameter the rating life Lnm, the static safety and the peak tilting moment of
 *     the shown candidate against it (lines for one parameter; one line per value of the
 *     other for two; dots beyond), and for two parameters heat maps of life and safety; for a
 *     soil factor (a <soil> or <dig> parameter) the page "effect of the bucket-soil
 *     interaction on the ring load": peak M, Fa, Fr, life and static safety against it;
 *   tornado: bars of the change of life, of static safety and of the peak tilting moment for
 *     each parameter down and up, soil factors marked beside design factors, and the table of
 *     elasticities;
 *   Monte Carlo: histograms of life and static safety and the convergence of the
 *     probability of missing the target life with its 95 % interval.
 * With SOURCE_DATE_EPOCH the PDF is byte-identical (the date comes from the caller).
 * Lays out results; computes no physics. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>
#include <cairo.h>

#include "plot.h"
#include "sha256.h"
#include "sweep.h"

#ifndef SLEWLIFE_VERSION
#define SLEWLIFE_VERSION "0.0.0"
#endif

#define PAGE_W 595.276 /* A4, pt */
#define PAGE_H 841.890
#define MARGIN 50.0
#define PLOT_H 210.0
#define MAX_LINES 8    /* lines of a two-parameter grid drawn against each parameter */
#define HIST_BINS 30

typedef struct {
    const sl_sweep_t *s;
    cairo_t *cr;
    int page;
} doc_t;

/* a text with the markup characters of pango escaped */
static void escape(char *dst, size_t size, const char *src)
{
    size_t n = 0;
    for (; *src && n + 7 < size; src++) {
        const char *e = *src == '<' ? "&lt;" : *src == '>' ? "&gt;" : *src == '&' ? "&amp;" : NULL;
        if (e) {
            memcpy(dst + n, e, strlen(e));
            n += strlen(e);
        } else {
            dst[n++] = *src;
        }
    }
    dst[n] = '\0';
}

static double new_page(doc_t *d, const char *title)
{
    if (d->page > 0)
        cairo_show_page(d->cr);
    d->page++;
    char esc[600], buf[700], foot[64];
    escape(esc, sizeof esc, title);
    snprintf(buf, sizeof buf, "<b>%s</b>", esc);
    cairo_set_source_rgb(d->cr, 0, 0, 0);
    double y = MARGIN + sl_text(d->cr, MARGIN, MARGIN, buf, 13.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 8.0;
    snprintf(foot, sizeof foot, "page %d", d->page);
    sl_text(d->cr, PAGE_W - MARGIN, PAGE_H - 30.0, foot, 7.5, SL_ALIGN_RIGHT, 0.0);
    return y;
}

static int row_ok(const sl_sweep_t *s, size_t i) { return s->row[i].done && s->row[i].status == SL_OK; }

/* a parameter's axis label: its XPath and its unit (the schema's, or the case's own unit
 * attribute: sweep.h), "as written in the case" when neither says one */
static void param_label(const sl_sweep_param_t *q, const char *prefix, char *buf, size_t size)
{
    char esc[SL_SWEEP_PATH_TEXT + 64], unit[64];
    escape(esc, sizeof esc, q->path);
    escape(unit, sizeof unit, q->unit);
    snprintf(buf, size, "%s%s, %s", prefix, esc, q->unit[0] ? unit : "unit as written in the case");
}

/* the quantities plotted against the parameters: life, static safety, peak tilting moment (the
 * grid's pages), and the peak axial and radial ring loads (the bucket-soil page beside them) */
enum { Q_LIFE, Q_SAFETY, Q_MOMENT, N_QUANTITIES, Q_CASE_LIFE = N_QUANTITIES, Q_CASE_SAFETY, Q_FA, Q_FR };

static double quantity(const sl_sweep_row_t *r, int q)
{
    double v = q == Q_LIFE ? r->lnm_hours : q == Q_SAFETY ? r->static_safety : q == Q_MOMENT ? r->m_peak / 1e3
             : q == Q_FA ? r->fa_peak / 1e3 : q == Q_FR ? r->fr_peak / 1e3
             : q == Q_CASE_LIFE ? r->case_lnm_hours : r->case_static_safety;
    return isfinite(v) ? v : NAN;
}

static const char *quantity_label(int q)
{
    if (q == Q_FA || q == Q_FR)
        return q == Q_FA ? "peak |F<sub>a</sub>|, kN" : "peak F<sub>r</sub>, kN";
    if (q == Q_CASE_LIFE || q == Q_CASE_SAFETY)
        q -= Q_CASE_LIFE;
    return q == Q_LIFE ? "rating life L<sub>nm</sub>, h" : q == Q_SAFETY ? "static safety S<sub>0</sub>" : "peak |M|, kN·m";
}

static const char *quantity_title(int q)
{
    if (q == Q_FA || q == Q_FR)
        return q == Q_FA ? "Peak axial ring load" : "Peak radial ring load";
    if (q == Q_CASE_LIFE)
        return "Rating life of the case's bearing";
    if (q == Q_CASE_SAFETY)
        return "Static safety of the case's bearing";
    return q == Q_LIFE ? "Rating life of the shown candidate" : q == Q_SAFETY ? "Static safety of the shown candidate"
                                                                               : "Peak tilting moment";
}

/* a factor of the bucket-soil interaction: a parameter of a <soil> or of a phase's <dig> (the
 * soil's properties, the width, the terrain's level and slope, the fill), else a design factor */
static int soil_factor(const sl_sweep_param_t *q)
{
    return strstr(q->path, "/soil") != NULL || strstr(q->path, "/dig") != NULL;
}

typedef struct {
    double x, y;
} point_t;

static int cmp_point(const void *a, const void *b)
{
    double u = ((const point_t *)a)->x, v = ((const point_t *)b)->x;
    return u < v ? -1 : u > v;
}

/* the points of the rows whose other parameter (other, or none: -1) has the value `at`,
 * sorted along the parameter p; returns how many */
static size_t gather(const sl_sweep_t *s, size_t p, int q, long other, double at, point_t *pt)
{
    size_t n = 0;
    for (size_t i = 0; i < s->n_variants; i++) {
        if (!row_ok(s, i) || (other >= 0 && s->row[i].value[other] != at))
            continue;
        double y = quantity(&s->row[i], q);
        if (isfinite(y))
            pt[n++] = (point_t){s->row[i].value[p], y};
    }
    qsort(pt, n, sizeof *pt, cmp_point);
    return n;
}

/* add the line of quantity q against p through the rows whose other parameter has the value
 * at (other -1: every row); the points land at pt + *used */
static void add_line(const sl_sweep_t *s, sl_plot_t *plot, size_t p, int q, long other, double at, const char *label,
                     point_t *pt, double *xs, double *ys, size_t *used)
{
    size_t n = gather(s, p, q, other, at, pt + *used);
    for (size_t k = 0; k < n; k++) {
        xs[*used + k] = pt[*used + k].x;
        ys[*used + k] = pt[*used + k].y;
    }
    if (n)
        sl_plot_add_series(plot, xs + *used, ys + *used, n, 1.0, label);
    *used += n;
}

/* one plot of quantity q against parameter p: lines for one parameter (the shown candidate
 * and the case's bearing), a line per value of the other of two (up to MAX_LINES), else dots */
static int plot_against(doc_t *d, size_t p, int q, double y, double height, point_t *pt, double *xs, double *ys)
{
    const sl_sweep_t *s = d->s;
    char xlabel[SL_SWEEP_PATH_TEXT + 160], label[128];
    param_label(&s->param[p], "", xlabel, sizeof xlabel);
    sl_plot_t *plot = sl_plot_new(quantity_title(q), xlabel, quantity_label(q));
    if (!plot)
        return -1;
    size_t used = 0;
    if (s->n_params == 1) {
        int both = (q == Q_LIFE || q == Q_SAFETY) && s->case_bearing[0];
        add_line(s, plot, p, q, -1, 0.0, both ? "the shown candidate" : NULL, pt, xs, ys, &used);
        snprintf(label, sizeof label, "the case's bearing, %.60s", s->case_bearing);
        if (both)
            add_line(s, plot, p, q == Q_LIFE ? Q_CASE_LIFE : Q_CASE_SAFETY, -1, 0.0, label, pt, xs, ys, &used);
    } else if (s->n_params == 2 && s->param[1 - p].n_values <= MAX_LINES) {
        size_t other = 1 - p;
        for (size_t l = 0; l < s->param[other].n_values; l++) {
            snprintf(label, sizeof label, "p%zu = %.4g", other + 1, s->param[other].values[l]);
            add_line(s, plot, p, q, (long)other, s->param[other].values[l], label, pt, xs, ys, &used);
        }
    } else {
        size_t n = gather(s, p, q, -1, 0.0, pt);
        for (size_t k = 0; k < n; k++) {
            xs[k] = pt[k].x;
            ys[k] = pt[k].y;
        }
        if (n)
            sl_plot_add_points(plot, xs, ys, n, 1.0, 1.0, "every variant");
    }
    if (q == Q_LIFE && isfinite(s->target_hours))
        sl_plot_include_y(plot, s->target_hours);
    if (q == Q_SAFETY)
        sl_plot_include_y(plot, 1.0);
    int cs = sl_plot_draw(plot, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, height);
    sl_plot_free(plot);
    return cs;
}

static void front_matter(doc_t *d, double *y, time_t date)
{
    const sl_sweep_t *s = d->s;
    static const char *kinds[] = {"sweep over a grid of parameters", "tornado sensitivities",
                                  "Monte Carlo of the duty"};
    char buf[SL_PATH_MAX + 1400], esc[SL_PATH_MAX + 64], sha[65], when[40], kind[96];
    escape(esc, sizeof esc, s->case_path);
    sl_sha256_hex(s->case_sha256, sha);
    struct tm tm;
    gmtime_r(&date, &tm);
    strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", &tm);
    snprintf(kind, sizeof kind, "design study: %s", kinds[s->kind]);
    sl_doc_control_t dcl = {.document = kind, .input = esc, .input_sha256 = sha, .program = "slewlife " SLEWLIFE_VERSION,
                            .date = when,
                            .method = "every variant the case with the values written in, validated and run through "
                                      "the whole analysis (the sizing report's method)"};
    *y += sl_doc_control_draw(d->cr, MARGIN, *y, PAGE_W - 2 * MARGIN, &dcl) + 8.0;
    size_t failed = 0, done = 0;
    for (size_t i = 0; i < s->n_variants; i++) {
        done += s->row[i].done;
        failed += s->row[i].done && s->row[i].status != SL_OK;
    }
    snprintf(buf, sizeof buf, "Case %s: %s, %zu variants (%zu failed validation or analysis). Every variant is the "
             "case with the values below written in, validated like a case and run through the whole analysis; "
             "the figures are those of the candidate shown in detail (the chosen bearing, else the closest to "
             "passing).", esc, kinds[s->kind], done, failed);
    *y += sl_text(d->cr, MARGIN, *y, buf, 9.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;
    for (size_t p = 0; p < s->n_params; p++) {
        const sl_sweep_param_t *q = &s->param[p];
        char what[200];
        if (s->kind == SL_SWEEP_GRID)
            snprintf(what, sizeof what, "%zu values from %.6g to %.6g", q->n_values, q->values[0],
                     q->values[q->n_values - 1]);
        else if (s->kind == SL_SWEEP_TORNADO)
            snprintf(what, sizeof what, "±%g %% of %.6g", q->percent, q->base);
        else if (q->dist == SL_DIST_TRIANGULAR)
            snprintf(what, sizeof what, "triangular, low %.6g, mode %.6g, high %.6g (case: %.6g)", q->a, q->b, q->c, q->base);
        else
            snprintf(what, sizeof what, "%s %.6g, %.6g (case: %.6g)", q->dist == SL_DIST_NORMAL ? "normal, mean and sd"
                     : q->dist == SL_DIST_LOGNORMAL ? "lognormal, mu and sigma of ln" : "uniform, low and high",
                     q->a, q->b, q->base);
        char unit[64];
        escape(esc, sizeof esc, q->path);
        escape(unit, sizeof unit, q->unit[0] ? q->unit : "unit as written in the case");
        snprintf(buf, sizeof buf, "p%zu <tt>%s</tt>, %s (%zu node%s, CSV column %s): %s", p + 1, esc, unit, q->n_nodes,
                 q->n_nodes == 1 ? "" : "s", q->name, what);
        *y += sl_text(d->cr, MARGIN, *y, buf, 8.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 3.0;
    }
    *y += 8.0;
}

/* the page "effect of the bucket-soil interaction on the ring load" of a soil factor p: the peak
 * tilting moment, axial and radial ring loads, the rating life and the static safety against it */
static int page_soil(doc_t *d, size_t p, point_t *pt, double *xs, double *ys)
{
    const sl_sweep_param_t *q = &d->s->param[p];
    if (!soil_factor(q))
        return 0;
    char title[SL_SWEEP_PATH_TEXT + 96], esc[SL_SWEEP_PATH_TEXT + 64];
    snprintf(title, sizeof title, "Effect of the bucket–soil interaction on the ring load: p%zu", p + 1);
    double y = new_page(d, title);
    escape(esc, sizeof esc, q->path);
    char note[sizeof esc + 800];
    snprintf(note, sizeof note, "The soil factor <tt>%s</tt> changes the digging force F<sub>W</sub> of the soil model "
             "(and with it the fill and the stall of the cut), hence the ring load: the largest |M|, |F<sub>a</sub>| and "
             "F<sub>r</sub> over every cycle, the rating life and the static safety against it. The rating life counts "
             "the revolutions under load: a digging phase that does not slew leaves it alone (a change is then the "
             "choice of another candidate); the static safety and the structure's damage feel the peaks.", esc);
    y += sl_text(d->cr, MARGIN, y, note, 8.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 8.0;
    static const int qs[] = {Q_MOMENT, Q_FA, Q_FR, Q_LIFE, Q_SAFETY};
    double h = (PAGE_H - MARGIN - 20.0 - y) / 5.0 - 14.0;
    int st = 0;
    for (int k = 0; k < 5 && st == 0; k++) {
        st = plot_against(d, p, qs[k], y, h, pt, xs, ys);
        y += h + 14.0;
    }
    return st;
}

static int pages_grid(doc_t *d, double y)
{
    const sl_sweep_t *s = d->s;
    size_t n = 2 * s->n_variants; /* a plot of one parameter draws two lines of every variant */
    point_t *pt = malloc(n * sizeof *pt);
    double *xs = malloc(n * sizeof *xs), *ys = malloc(n * sizeof *ys);
    int st = pt && xs && ys ? 0 : -1;
    for (size_t p = 0; st == 0 && p < s->n_params; p++) {
        if (p > 0) {
            char title[SL_SWEEP_PATH_TEXT + 32];
            snprintf(title, sizeof title, "Against p%zu, %s", p + 1, s->param[p].path);
            y = new_page(d, title);
        }
        for (int q = 0; q < N_QUANTITIES && st == 0; q++) {
            if (y + PLOT_H > PAGE_H - MARGIN - 10.0) /* above the footer, else on the next page */
                y = new_page(d, "Design study (continued)");
            st = plot_against(d, p, q, y, PLOT_H, pt, xs, ys);
            y += PLOT_H + 18.0;
        }
    }
    for (size_t p = 0; st == 0 && p < s->n_params; p++)
        st = page_soil(d, p, pt, xs, ys);
    free(pt);
    free(xs);
    free(ys);
    return st;
}

/* the index of each value of a grid parameter in ascending order (rank[k] of values[k]) */
static void ranks(const sl_sweep_param_t *p, size_t *rank)
{
    for (size_t k = 0; k < p->n_values; k++) {
        rank[k] = 0;
        for (size_t j = 0; j < p->n_values; j++)
            rank[k] += p->values[j] < p->values[k] || (p->values[j] == p->values[k] && j < k);
    }
}

/* the heat maps of a two-parameter grid: life and static safety over (p2, p1) */
static int page_heatmaps(doc_t *d)
{
    const sl_sweep_t *s = d->s;
    const sl_sweep_param_t *p1 = &s->param[0], *p2 = &s->param[1];
    size_t rows = p1->n_values, cols = p2->n_values;
    double *cells = calloc(rows * cols, sizeof *cells);
    size_t *r1 = calloc(rows, sizeof *r1), *r2 = calloc(cols, sizeof *r2);
    int st = cells && r1 && r2 ? 0 : -1;
    if (st == 0) {
        ranks(p1, r1);
        ranks(p2, r2);
    }
    double y = new_page(d, "Heat maps over the two parameters");
    double lo1 = INFINITY, hi1 = -INFINITY, lo2 = INFINITY, hi2 = -INFINITY;
    for (size_t k = 0; st == 0 && k < rows; k++) {
        lo1 = fmin(lo1, p1->values[k]);
        hi1 = fmax(hi1, p1->values[k]);
    }
    for (size_t k = 0; st == 0 && k < cols; k++) {
        lo2 = fmin(lo2, p2->values[k]);
        hi2 = fmax(hi2, p2->values[k]);
    }
    /* cells centred on the values (evenly spaced values: a range) */
    double h1 = rows > 1 ? (hi1 - lo1) / (double)(rows - 1) / 2.0 : 0.5, h2 = cols > 1 ? (hi2 - lo2) / (double)(cols - 1) / 2.0 : 0.5;
    char xl[SL_SWEEP_PATH_TEXT + 160], yl[SL_SWEEP_PATH_TEXT + 160];
    param_label(p2, "p2 ", xl, sizeof xl);
    param_label(p1, "p1 ", yl, sizeof yl);
    for (int q = 0; st == 0 && q < 2; q++) {
        for (size_t i = 0; i < rows * cols; i++) {
            double v = row_ok(s, i) ? quantity(&s->row[i], q) : NAN;
            cells[r1[i / cols] * cols + r2[i % cols]] = v; /* grid order: p1 slowest */
        }
        st = sl_plot_heatmap(d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, 330.0, quantity_title(q), xl, yl,
                             cells, rows, cols, lo2 - h2, hi2 + h2, lo1 - h1, hi1 + h1, quantity_label(q));
        y += 350.0;
    }
    sl_text(d->cr, MARGIN, y, "White cells: a variant in error or without a finite value (no rolling: an infinite life).",
            8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN);
    free(cells);
    free(r1);
    free(r2);
    return st;
}

/* a tornado chart of the relative change of life (q 0), safety (q 1) or the peak tilting moment
 * (q 2), % of the base; each bar labelled a soil or a design factor */
static double tornado_chart(doc_t *d, int q, double y)
{
    const sl_sweep_t *s = d->s;
    cairo_t *cr = d->cr;
    double change[SL_SWEEP_MAX_PARAMS][2], top = 0.0;
    size_t order[SL_SWEEP_MAX_PARAMS];
    for (size_t p = 0; p < s->n_params; p++) {
        sl_sweep_tornado_t t;
        sl_sweep_tornado(s, p, &t);
        /* the peak tilting moment of the variants: 0 the case, 1 + 2p down, 2 + 2p up (sweep.h) */
        double m[3] = {NAN, NAN, NAN};
        size_t at[3] = {1 + 2 * p, 0, 2 + 2 * p};
        for (int k = 0; k < 3; k++)
            if (at[k] < s->n_variants && row_ok(s, at[k]))
                m[k] = s->row[at[k]].m_peak;
        const double *v = q == 0 ? t.life : q == 1 ? t.safety : m;
        for (int k = 0; k < 2; k++) { /* down, up: relative change of the result */
            change[p][k] = 100.0 * (v[2 * k] / v[1] - 1.0);
            if (!isfinite(change[p][k]))
                change[p][k] = 0.0;
            top = fmax(top, fabs(change[p][k]));
        }
        order[p] = p;
    }
    for (size_t a = 0; a < s->n_params; a++) /* largest swing on top */
        for (size_t b = a + 1; b < s->n_params; b++) {
            double sa = fabs(change[order[a]][0] - change[order[a]][1]), sb = fabs(change[order[b]][0] - change[order[b]][1]);
            if (sb > sa) {
                size_t t = order[a];
                order[a] = order[b];
                order[b] = t;
            }
        }
    if (top == 0.0)
        top = 1.0;
    cairo_set_source_rgb(cr, 0, 0, 0);
    sl_text(cr, PAGE_W / 2.0, y, q == 0 ? "Change of the rating life L<sub>nm</sub> of the case's bearing, % of the case's"
                                 : q == 1 ? "Change of the static safety S<sub>0</sub> of the case's bearing, % of the case's"
                                          : "Change of the peak tilting moment |M| on the ring, % of the case's",
            9.0, SL_ALIGN_CENTER, 0.0);
    y += 18.0;
    double x0 = MARGIN + 150.0, w = PAGE_W - MARGIN - x0, mid = x0 + w / 2.0, bar = 16.0;
    for (size_t r = 0; r < s->n_params; r++) {
        size_t p = order[r];
        char label[64];
        snprintf(label, sizeof label, "p%zu %s ±%g %%", p + 1, soil_factor(&s->param[p]) ? "soil" : "design",
                 s->param[p].percent);
        cairo_set_source_rgb(cr, 0, 0, 0);
        sl_text(cr, x0 - 6.0, y + 3.0, label, 8.0, SL_ALIGN_RIGHT, 0.0);
        double down = change[p][0], up = change[p][1];
        int both_zero = down == 0.0 && up == 0.0, apart = (down < 0.0 && up > 0.0) || (down > 0.0 && up < 0.0);
        if (both_zero) {
            cairo_set_source_rgb(cr, 0, 0, 0);
            sl_text(cr, mid + 3.0, y + 3.0, "no change", 7.0, SL_ALIGN_LEFT, 0.0);
        }
        for (int k = 0; k < 2 && !both_zero; k++) { /* on one side of the case: down above, up below */
            sl_color_t c = sl_plot_color((size_t)k);
            double len = change[p][k] / top * (w / 2.0 - 30.0), h = apart ? bar : bar / 2.0;
            double yb = apart ? y : y + (double)k * h;
            cairo_set_source_rgb(cr, c.r, c.g, c.b);
            cairo_rectangle(cr, len >= 0 ? mid : mid + len, yb, fabs(len), h);
            cairo_fill(cr);
            char val[32];
            snprintf(val, sizeof val, "%+.3g", change[p][k]);
            cairo_set_source_rgb(cr, 0, 0, 0);
            sl_text(cr, mid + len + (len >= 0 ? 3.0 : -3.0), apart ? y + 3.0 : yb - 0.5, val, apart ? 7.0 : 6.5,
                    len >= 0 ? SL_ALIGN_LEFT : SL_ALIGN_RIGHT, 0.0);
        }
        y += bar + 8.0;
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.6);
    cairo_move_to(cr, mid, y - (bar + 8.0) * (double)s->n_params - 4.0);
    cairo_line_to(cr, mid, y);
    cairo_stroke(cr);
    sl_color_t down = sl_plot_color(0), up = sl_plot_color(1);
    char legend[300];
    snprintf(legend, sizeof legend, "<span foreground=\"#%02x%02x%02x\">■</span> parameter down    "
             "<span foreground=\"#%02x%02x%02x\">■</span> parameter up", (int)(down.r * 255), (int)(down.g * 255),
             (int)(down.b * 255), (int)(up.r * 255), (int)(up.g * 255), (int)(up.b * 255));
    y += 4.0 + sl_text(cr, mid, y + 4.0, legend, 8.0, SL_ALIGN_CENTER, 0.0);
    return y + 16.0;
}

static double tornado_table(doc_t *d, double y)
{
    const sl_sweep_t *s = d->s;
    y += sl_text(d->cr, MARGIN, y, "<b>Elasticities</b> (central difference of ln L and ln S<sub>0</sub> over ln p "
                 "between the down and up variants)", 9.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;
    static const double col[] = {MARGIN, MARGIN + 190, MARGIN + 235, MARGIN + 345, MARGIN + 420};
    const char *head[] = {"parameter", "case", "L<sub>nm</sub> down / up, h", "d ln L / d ln p", "d ln S<sub>0</sub> / d ln p"};
    for (int c = 0; c < 5; c++)
        sl_text(d->cr, col[c], y, head[c], 8.0, SL_ALIGN_LEFT, 0.0);
    y += 14.0;
    for (size_t p = 0; p < s->n_params; p++) {
        sl_sweep_tornado_t t;
        sl_sweep_tornado(s, p, &t);
        char lab[SL_SWEEP_PATH_TEXT + 160], cell[5][224], unit[64];
        param_label(&s->param[p], "", lab, sizeof lab);
        escape(unit, sizeof unit, s->param[p].unit);
        snprintf(cell[0], sizeof cell[0], "p%zu (%s) %.170s", p + 1, soil_factor(&s->param[p]) ? "soil" : "design", lab);
        snprintf(cell[1], sizeof cell[1], "%.5g%s%s", s->param[p].base, s->param[p].unit[0] ? " " : "", unit);
        snprintf(cell[2], sizeof cell[2], "%.0f / %.0f", t.life[0], t.life[2]);
        snprintf(cell[3], sizeof cell[3], "%.4g", t.life_elasticity);
        snprintf(cell[4], sizeof cell[4], "%.4g", t.safety_elasticity);
        double h = 0.0;
        for (int c = 0; c < 5; c++)
            h = fmax(h, sl_text(d->cr, col[c], y, cell[c], 7.5, SL_ALIGN_LEFT, c == 0 ? 185.0 : 0.0));
        y += h + 4.0;
    }
    return y;
}

/* a histogram of quantity q over the rows, as a step line of counts per bin */
static int histogram(doc_t *d, int q, double y)
{
    const sl_sweep_t *s = d->s;
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < s->n_variants; i++)
        if (row_ok(s, i) && isfinite(quantity(&s->row[i], q))) {
            lo = fmin(lo, quantity(&s->row[i], q));
            hi = fmax(hi, quantity(&s->row[i], q));
        }
    if (!(hi >= lo))
        return 0;
    if (hi == lo)
        hi = lo + fmax(fabs(lo) * 1e-3, 1e-9);
    size_t samples = 0;
    for (size_t i = 0; i < s->n_variants; i++)
        samples += row_ok(s, i) && isfinite(quantity(&s->row[i], q));
    /* the square-root choice of the bin count, ceil(sqrt(n)) (a rule of thumb, as Excel's), 5 ... HIST_BINS */
    int bins = (int)fmin(HIST_BINS, fmax(5.0, ceil(sqrt((double)samples))));
    double count[HIST_BINS] = {0}, xs[2 * HIST_BINS + 2], ys[2 * HIST_BINS + 2], wbin = (hi - lo) / bins, top = 0.0;
    for (size_t i = 0; i < s->n_variants; i++) {
        double v = row_ok(s, i) ? quantity(&s->row[i], q) : NAN;
        if (!isfinite(v))
            continue;
        int b = (int)((v - lo) / wbin);
        count[b < 0 ? 0 : b >= bins ? bins - 1 : b] += 1.0;
    }
    size_t n = 0;
    xs[n] = lo; /* the outline of the bars, closed to zero at both ends */
    ys[n++] = 0.0;
    for (int b = 0; b < bins; b++) {
        xs[n] = lo + wbin * b;
        ys[n++] = count[b];
        xs[n] = lo + wbin * (b + 1);
        ys[n++] = count[b];
        top = fmax(top, count[b]);
    }
    xs[n] = hi;
    ys[n++] = 0.0;
    char title[128];
    snprintf(title, sizeof title, "Distribution: %s", quantity_title(q));
    sl_plot_t *plot = sl_plot_new(title, quantity_label(q), "variants per bin");
    if (!plot)
        return -1;
    int target = q == Q_CASE_LIFE && isfinite(s->target_hours);
    sl_plot_add_series(plot, xs, ys, n, 1.0, target ? "variants" : NULL);
    sl_plot_include_y(plot, 0.0);
    sl_plot_include_y(plot, 1.08 * top); /* the bars and the target clear of the frame */
    double xlo = target ? fmin(lo, s->target_hours) : lo, pad = 0.03 * (hi - xlo);
    sl_plot_include_x(plot, xlo - pad);
    sl_plot_include_x(plot, hi + pad);
    double tx[2] = {s->target_hours, s->target_hours}, ty[2] = {0.0, top};
    char tlabel[64];
    snprintf(tlabel, sizeof tlabel, "the target life, %.6g h", s->target_hours);
    if (target)
        sl_plot_add_series(plot, tx, ty, 2, 1.0, tlabel);
    int cs = sl_plot_draw(plot, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, PLOT_H);
    sl_plot_free(plot);
    return cs;
}

/* the running estimates against the samples: P(Lnm < target) with its 95 % interval, and
 * the mean life of the case's bearing */
static int convergence(doc_t *d, double y)
{
    const sl_sweep_t *s = d->s;
    size_t n = s->n_variants, m = n > 400 ? 400 : n; /* 400 points along the run */
    double *x = calloc(m, sizeof *x), *p = calloc(m, sizeof *p), *lo = calloc(m, sizeof *lo), *hi = calloc(m, sizeof *hi);
    double *mean = calloc(m, sizeof *mean);
    int st = x && p && lo && hi && mean ? 0 : -1;
    for (size_t k = 0; st == 0 && k < m; k++) {
        size_t upto = (k + 1) * n / m;
        sl_sweep_mc_t mc;
        sl_sweep_mc_summary(s, upto, &mc);
        x[k] = (double)upto;
        p[k] = mc.p_miss;
        lo[k] = mc.p_lo;
        hi[k] = mc.p_hi;
        mean[k] = mc.life_mean;
    }
    sl_plot_t *plot = st == 0 ? sl_plot_new("Convergence: probability of missing the target life", "samples",
                                            "P(L<sub>nm</sub> &lt; target)") : NULL;
    if (plot) {
        sl_plot_add_series(plot, x, p, m, 1.0, "estimate");
        sl_plot_add_series(plot, x, lo, m, 1.0, "95 % Wilson interval, lower");
        sl_plot_add_series(plot, x, hi, m, 1.0, "95 % Wilson interval, upper");
        sl_plot_include_y(plot, 0.0);
        st = sl_plot_draw(plot, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, PLOT_H);
        sl_plot_free(plot);
        plot = st == 0 ? sl_plot_new("Convergence: mean rating life of the case's bearing", "samples",
                                     "mean L<sub>nm</sub>, h") : NULL;
    }
    if (plot) {
        sl_plot_add_series(plot, x, mean, m, 1.0, NULL);
        st = sl_plot_draw(plot, d->cr, MARGIN - 10.0, y + PLOT_H + 18.0, PAGE_W - 2 * MARGIN + 10.0, PLOT_H);
        sl_plot_free(plot);
    } else {
        st = -1;
    }
    free(x);
    free(p);
    free(lo);
    free(hi);
    free(mean);
    return st;
}

static int pages_mc(doc_t *d, double y)
{
    const sl_sweep_t *s = d->s;
    sl_sweep_mc_t mc;
    sl_sweep_mc_summary(s, s->n_variants, &mc);
    char buf[600];
    char bearing[160];
    escape(bearing, sizeof bearing, s->case_bearing);
    snprintf(buf, sizeof buf, "The case's bearing %s in every sample. Seed %llu, %zu samples counted, %zu in error. "
             "P(L<sub>nm</sub> &lt; target) = %.4g (the case's target %.6g h) "
             "(%zu misses; 95 %% Wilson interval %.4g to %.4g). L<sub>nm</sub>: mean %.0f h, 5 / 50 / 95 %% "
             "quantiles %.0f / %.0f / %.0f h. S<sub>0</sub>: mean %.4g, quantiles %.4g / %.4g / %.4g.",
             bearing, s->seed, mc.n, mc.failed, mc.p_miss, s->target_hours, mc.misses, mc.p_lo, mc.p_hi, mc.life_mean,
             mc.life_p05, mc.life_p50, mc.life_p95, mc.safety_mean, mc.safety_p05, mc.safety_p50, mc.safety_p95);
    y += sl_text(d->cr, MARGIN, y, buf, 8.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 10.0;
    int st = histogram(d, Q_CASE_LIFE, y);
    if (st == 0)
        st = histogram(d, Q_CASE_SAFETY, y + PLOT_H + 18.0);
    if (st == 0) {
        y = new_page(d, "Monte Carlo: convergence");
        st = convergence(d, y);
    }
    return st;
}

int sl_sweep_report_write(const sl_sweep_t *s, const char *path, sl_outset_t *set, time_t date, sl_diag_t *diag)
{
    sl_output_t out;
    int st = sl_output_open(&out, set, path, diag);
    if (st != SL_OK)
        return st;
    sl_pdf_stream_t stream = {out.fp, 0};
    char title[SL_PATH_MAX + 64];
    snprintf(title, sizeof title, "slewlife design study: %s", s->case_path);
    cairo_surface_t *surface = sl_pdf_surface_new(&stream, PAGE_W, PAGE_H, title, NULL, date);
    doc_t d = {.s = s, .cr = cairo_create(surface), .page = 0};
    double y = new_page(&d, title);
    front_matter(&d, &y, date);
    int cs = 0;
    if (s->kind == SL_SWEEP_GRID) {
        cs = pages_grid(&d, y);
        if (cs == 0 && s->n_params == 2)
            cs = page_heatmaps(&d);
    } else if (s->kind == SL_SWEEP_TORNADO) {
        y = tornado_chart(&d, 0, y);
        y = tornado_chart(&d, 1, y);
        if (y + (18.0 + 24.0 * (double)s->n_params + 40.0) > PAGE_H - MARGIN)
            y = new_page(&d, "Tornado (continued)");
        y = tornado_chart(&d, 2, y);
        if (y + 30.0 + 20.0 * (double)s->n_params > PAGE_H - MARGIN)
            y = new_page(&d, "Tornado (continued)");
        tornado_table(&d, y);
    } else {
        cs = pages_mc(&d, y);
    }
    cairo_show_page(d.cr);
    int drawn = SL_OK;
    if (cs < 0) /* the report's own allocation failed */
        drawn = sl_diag_set(diag, SL_EINTERNAL, path, 0, "cannot write the PDF: %s",
                            cairo_status_to_string(CAIRO_STATUS_NO_MEMORY));
    return sl_pdf_finish(d.cr, surface, &stream, drawn, &out, path, diag);
}
