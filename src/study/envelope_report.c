/* SPDX-License-Identifier: Apache-2.0 */
/* envelope_report.c — the PDF of the working-range envelope (envelope.h): the request and the
 * poses' states, the tilting moment over the tool positions (a map) and over the reach, the
 * design cases and the spectrum of M as tables.  With SOURCE_DATE_EPOCH byte-identical (the
 * date comes from the caller).  Lays out results; computes no physics. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>
#include <cairo.h>

#include <glib.h>

#include "envelope.h"
#include "plot.h"
#include "base.h"
#include "sha256.h"

#ifndef SLEWLIFE_VERSION
#define SLEWLIFE_VERSION "0.0.0"
#endif

#define PAGE_W 595.276 /* A4, pt */
#define PAGE_H 841.890
#define MARGIN 50.0
#define MAP_ROWS 40
#define MAP_COLS 60

/* the reach (horizontal distance of K from the slew axis through O*) and the height of K */
static double reach(const sl_envelope_pose_t *e)
{
    return hypot(e->tool[0], e->tool[1]);
}

static double text(cairo_t *cr, double y, const char *markup, double size)
{
    return y + sl_text(cr, MARGIN, y, markup, size, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 4.0;
}

/* the largest M at F_W,max over the tool positions K (reach, height) in a map of cells */
static int draw_map(cairo_t *cr, const sl_envelope_t *env, double y)
{
    double rlo = INFINITY, rhi = -INFINITY, zlo = INFINITY, zhi = -INFINITY;
    for (size_t p = 0; p < env->n_poses; p++) {
        const sl_envelope_pose_t *e = &env->pose[p];
        if (e->state != SL_ENV_OK)
            continue;
        rlo = fmin(rlo, reach(e));
        rhi = fmax(rhi, reach(e));
        zlo = fmin(zlo, e->tool[2]);
        zhi = fmax(zhi, e->tool[2]);
    }
    double *cells = calloc(MAP_ROWS * MAP_COLS, sizeof *cells);
    if (!cells)
        return -1;
    double dr = (rhi - rlo) > 0 ? rhi - rlo : 1.0, dz = (zhi - zlo) > 0 ? zhi - zlo : 1.0;
    for (size_t p = 0; p < env->n_poses; p++) {
        const sl_envelope_pose_t *e = &env->pose[p];
        if (e->state != SL_ENV_OK)
            continue;
        int c = (int)((reach(e) - rlo) / dr * MAP_COLS), r = (int)((e->tool[2] - zlo) / dz * MAP_ROWS);
        c = c >= MAP_COLS ? MAP_COLS - 1 : c;
        r = r >= MAP_ROWS ? MAP_ROWS - 1 : r;
        cells[r * MAP_COLS + c] = fmax(cells[r * MAP_COLS + c], e->m * 1e-3);
    }
    int cs = sl_plot_heatmap(cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, 250.0,
                             "<b>Tilting moment M at the largest digging force</b> over the tool positions K "
                             "(each cell: its largest)", "reach of K from the slew axis, m", "height of K above O*, m",
                             cells, MAP_ROWS, MAP_COLS, rlo, rhi, zlo, zhi, "M, kN·m");
    free(cells);
    return cs;
}

/* M over the reach: the states at F_W,max and at F_W = 0 */
static int draw_reach(cairo_t *cr, const sl_envelope_t *env, double y)
{
    double *x = malloc(2 * (env->n_poses + 1) * sizeof *x), *v = malloc(2 * (env->n_poses + 1) * sizeof *v);
    sl_plot_t *p = sl_plot_new("<b>Tilting moment M over the reach</b>: every pose in the working range",
                               "reach of K from the slew axis, m", "M, kN·m");
    if (!x || !v || !p) {
        free(x);
        free(v);
        sl_plot_free(p);
        return -1;
    }
    size_t n = 0;
    for (size_t k = 0; k < env->n_poses; k++)
        if (env->pose[k].state == SL_ENV_OK) {
            x[n] = reach(&env->pose[k]);
            v[n] = env->pose[k].m;
            x[env->n_poses + n] = x[n];
            v[env->n_poses + n] = env->pose[k].m0;
            n++;
        }
    sl_plot_add_points(p, x, v, n, 1.0, 1e-3, "at the largest digging force");
    sl_plot_add_points(p, x + env->n_poses, v + env->n_poses, n, 1.0, 1e-3, "without digging force");
    sl_plot_include_y(p, 0.0);
    int cs = sl_plot_draw(p, cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, 230.0);
    sl_plot_free(p);
    free(x);
    free(v);
    return cs;
}

static double table(cairo_t *cr, double y, size_t cols, const double *w, const char *const *cells, size_t rows)
{
    for (size_t r = 0; r < rows; r++) {
        double x = MARGIN, h = 0.0;
        for (size_t c = 0; c < cols; c++) {
            double t = sl_text(cr, x + 2.0, y, cells[r * cols + c], 7.5, SL_ALIGN_LEFT, w[c] - 4.0);
            h = fmax(h, t);
            x += w[c];
        }
        y += h + 3.0;
        if (r == 0) {
            cairo_set_line_width(cr, 0.5);
            cairo_move_to(cr, MARGIN, y - 1.5);
            cairo_line_to(cr, x, y - 1.5);
            cairo_stroke(cr);
        }
    }
    return y;
}

static double designs_table(cairo_t *cr, const sl_dutycycle_t *dc, const sl_envelope_t *env, double y)
{
    enum { NC = 7 };
    const char *cells[(SL_ENVELOPE_DESIGNS + 1) * NC];
    char buf[SL_ENVELOPE_DESIGNS][NC][200];
    const char *head[NC] = {"<b>case</b>", "<b>state</b>", "<b>F<sub>W</sub>, kN</b>", "<b>F<sub>a</sub>, kN</b>",
                            "<b>F<sub>r</sub>, kN</b>", "<b>M, kN·m</b>", "<b>pose q, deg</b>"};
    for (int c = 0; c < NC; c++) cells[c] = head[c];
    for (size_t k = 0; k < env->n_designs; k++) {
        const sl_envelope_design_t *d = &env->design[k];
        const sl_envelope_pose_t *e = &env->pose[d->pose];
        snprintf(buf[k][0], 200, "%s", d->name);
        snprintf(buf[k][1], 200, "%s", d->at_max ? (e->limit == -1 ? "F<sub>W,max</sub> (tipping)" : "F<sub>W,max</sub>")
                                                  : "F<sub>W</sub> = 0");
        snprintf(buf[k][2], 200, "%.1f", d->fw * 1e-3);
        snprintf(buf[k][3], 200, "%.1f", d->fa * 1e-3);
        snprintf(buf[k][4], 200, "%.1f", d->fr * 1e-3);
        snprintf(buf[k][5], 200, "%.1f", d->m * 1e-3);
        size_t n = 0;
        for (size_t j = 0; j < env->n_joints && n + 16 < 200; j++)
            n += (size_t)snprintf(buf[k][6] + n, 200 - n, "%s%.1f", j ? " / " : "",
                                  env->q[d->pose * env->n_joints + j] * 180.0 / SL_PI);
        if (d->at_max && e->limit >= 0 && n + 40 < 200)
            snprintf(buf[k][6] + n, 200 - n, "; %s at relief", dc->cylinder[e->limit].name);
        for (int c = 0; c < NC; c++) cells[(k + 1) * NC + c] = buf[k][c];
    }
    double w[NC] = {88.0, 72.0, 46.0, 46.0, 46.0, 50.0, PAGE_W - 2 * MARGIN - 348.0};
    return table(cr, y, NC, w, cells, env->n_designs + 1);
}

static double classes_table(cairo_t *cr, const sl_envelope_t *env, double y)
{
    enum { NC = 5 };
    const char *cells[(SL_ENVELOPE_CLASSES + 1) * NC];
    char buf[SL_ENVELOPE_CLASSES][NC][64];
    const char *head[NC] = {"<b>M class, kN·m</b>", "<b>poses</b>", "<b>share</b>", "<b>mean F<sub>a</sub>, kN</b>",
                            "<b>largest F<sub>r</sub>, kN</b>"};
    for (int c = 0; c < NC; c++) cells[c] = head[c];
    for (size_t k = 0; k < SL_ENVELOPE_CLASSES; k++) {
        const sl_envelope_class_t *c = &env->cls[k];
        snprintf(buf[k][0], 64, "%.0f … %.0f", c->m_lo * 1e-3, c->m_hi * 1e-3);
        snprintf(buf[k][1], 64, "%zu", c->count);
        snprintf(buf[k][2], 64, "%.3g", env->n_ok ? (double)c->count / (double)env->n_ok : 0.0); /* 1 of 3780: 0.000265 */
        snprintf(buf[k][3], 64, c->count ? "%.1f" : "—", c->fa_mean * 1e-3);
        snprintf(buf[k][4], 64, c->count ? "%.1f" : "—", c->fr_max * 1e-3);
        for (int j = 0; j < NC; j++) cells[(k + 1) * NC + j] = buf[k][j];
    }
    double w[NC] = {100.0, 60.0, 60.0, 90.0, 100.0};
    return table(cr, y, NC, w, cells, SL_ENVELOPE_CLASSES + 1);
}

static int page_one(cairo_t *cr, const sl_dutycycle_t *dc, const sl_envelope_request_t *rq, const sl_envelope_t *env,
                    time_t date)
{
    char buf[1600], sha[65], when[40];
    double y = text(cr, MARGIN, "<b>slewlife — working-range envelope</b>", 13.0);
    sl_sha256_hex(dc->sha256, sha);
    struct tm tm;
    gmtime_r(&date, &tm);
    strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", &tm);
    gchar *input = g_markup_escape_text(dc->path, -1);
    sl_doc_control_t dcl = {.document = "working-range envelope: digging force, ring loads and design cases over the "
                                        "joints' ranges",
                            .input = input ? input : "", .input_sha256 = sha, .program = "slewlife " SLEWLIFE_VERSION,
                            .date = when,
                            .method = "poses on a grid over the joint ranges, at each the machine at rest with the "
                                      "largest digging force the cylinders at relief pressure (and the tipping limit) "
                                      "allow (Jovanović, Janošević, Marinković, Acta Polytechnica Hungarica 12(1), 2015)"};
    y += sl_doc_control_draw(cr, MARGIN, y, PAGE_W - 2 * MARGIN, &dcl) + 6.0;
    g_free(input);
    size_t n = (size_t)snprintf(buf, sizeof buf, "Case <b>%s</b>. Grid:", dc->name);
    for (size_t r = 0; r < rq->n_ranges && n + 120 < sizeof buf; r++) {
        const sl_envelope_range_t *g = &rq->range[r];
        n += (size_t)snprintf(buf + n, sizeof buf - n, "%s %s %.1f … %.1f° in %zu", r ? "," : "",
                              dc->machine.body[g->body].name, g->from * 180.0 / SL_PI,
                              g->to * 180.0 / SL_PI, g->n);
    }
    snprintf(buf + n, sizeof buf - n, " (the other joints at 0); payload: %s. %zu poses: %zu in the working range, "
             "%zu beyond a stroke, %zu at a dead centre, %zu where the weights alone exceed a relief pressure, %zu "
             "tipping without digging, %zu unbounded. Tipping limit: %s.",
             rq->payload >= 0 ? dc->machine.payload[rq->payload].name : "none", env->n_poses, env->n_ok,
             env->n_state[SL_ENV_STROKE], env->n_state[SL_ENV_DEAD_CENTRE], env->n_state[SL_ENV_UNHELD],
             env->n_state[SL_ENV_TIPS], env->n_state[SL_ENV_UNBOUNDED],
             env->tipping ? "applied (the case's undercarriage and support polygon)" : "not applied (the case gives no "
             "&lt;undercarriage&gt;)");
    y = text(cr, y, buf, 8.5);
    if (env->tipping) {
        snprintf(buf, sizeof buf, "The tipping limit bounds the digging force in %zu of the %zu poses, the cylinders "
                 "in the others.", env->n_tipping_limited, env->n_ok);
        y = text(cr, y, buf, 8.5);
    }
    y += 6.0;
    if (draw_map(cr, env, y) < 0)
        return -1;
    y += 262.0;
    return draw_reach(cr, env, y) < 0 ? -1 : 0;
}

static void page_two(cairo_t *cr, const sl_dutycycle_t *dc, const sl_envelope_t *env)
{
    double y = text(cr, MARGIN, "<b>Static design cases of the working range</b>", 11.0);
    y = designs_table(cr, dc, env, y + 2.0) + 8.0;
    y = text(cr, y, "Each case is a state of one pose: at the largest digging force F<sub>W,max</sub> the cylinders "
             "(the first one to reach its relief pressure) and, when applied, the tipping limit allow, or without "
             "digging force (F<sub>a</sub>, F<sub>r</sub> and M are convex in F<sub>W</sub>, so over 0 … "
             "F<sub>W,max</sub> their extremes are at these ends). They are written as pose load cases "
             "(BASE-envelope-loadcases.xml) that the sizing checks with their required static safety.", 8.0);
    y += 8.0;
    y = text(cr, y, "<b>Spectrum of the tilting moment over the working range</b> (at F<sub>W,max</sub>, every pose "
             "of equal weight)", 11.0);
    y = classes_table(cr, env, y + 2.0) + 8.0;
    text(cr, y, "Method: the approach of Jovanović, Janošević &amp; Marinković (Acta Polytechnica Hungarica 12(1), "
         "2015: the bearing loads over the whole working range for every digging resistance the drive cylinders and "
         "the stability allow); only the paper's abstract and introduction could be read, so the limits are "
         "slewlife's own statics: the kernel at rest (Šalinić et al., eqs. 9–14 with q̇ = q̈ = 0), the cylinder force "
         "F = Q<sub>i</sub> / (dL/dq<sub>i</sub>) by virtual work against n p<sub>relief</sub> A<sub>piston</sub> "
         "(push) and n p<sub>relief</sub> A<sub>annulus</sub> (pull), and the moments about the support polygon's "
         "edges of the ring load and the undercarriage's weight. Not included: dynamic factors, the slew drive's "
         "limit, the friction of the cylinders, the traction limit of the tracks, and a time weighting of the "
         "poses (the spectrum weights every pose alike: give the speed and shares of a real duty instead).", 7.5);
}

int sl_envelope_report_write(const sl_dutycycle_t *dc, const sl_envelope_request_t *rq, const sl_envelope_t *env,
                             const char *path, sl_outset_t *set, time_t date, sl_diag_t *diag)
{
    sl_output_t out;
    int st = sl_output_open(&out, set, path, diag);
    if (st != SL_OK)
        return st;
    sl_pdf_stream_t stream = {out.fp, 0};
    char title[160];
    snprintf(title, sizeof title, "slewlife working-range envelope: %s", dc->name);
    cairo_surface_t *surface = sl_pdf_surface_new(&stream, PAGE_W, PAGE_H, title, NULL, date);
    cairo_t *cr = cairo_create(surface);
    cairo_set_source_rgb(cr, 0, 0, 0);
    int nomem = page_one(cr, dc, rq, env, date);
    sl_text(cr, PAGE_W - MARGIN, PAGE_H - 30.0, "page 1 / 2", 7.5, SL_ALIGN_RIGHT, 0.0);
    cairo_show_page(cr);
    page_two(cr, dc, env);
    sl_text(cr, PAGE_W - MARGIN, PAGE_H - 30.0, "page 2 / 2", 7.5, SL_ALIGN_RIGHT, 0.0);
    cairo_show_page(cr);
    int drawn = SL_OK;
    if (nomem) /* the report's own allocation failed */
        drawn = sl_diag_set(diag, SL_EINTERNAL, path, 0, "cannot write the PDF: %s",
                            cairo_status_to_string(CAIRO_STATUS_NO_MEMORY));
    return sl_pdf_finish(cr, surface, &stream, drawn, &out, path, diag);
}
