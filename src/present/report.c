/* SPDX-License-Identifier: Apache-2.0 */
/* report.c — the ring-load PDF report (A4, cairo PDF surface, pangocairo text).
 *
 * Pages: 1 document control, contents and (with <document>) the title block; the verdict;
 * the input (machine, bearing, lubricant, duty); the load cases and load spectra when the case
 * has any; cycles, peak values and warnings; then four pages per working cycle: F_W, lambda2,
 * lambda3 (paper Figs. 5-7); lambda4 (Fig. 8), lambda1, lambda5; Fa and Fr, M, joint angles;
 * drive torques Q_i; then the sizing and framing pages.  A failed allocation while drawing is
 * kept in the drawing context (doc_t.status) and fails the report.  Forces are shown in kN and
 * moments in kN m.  Every page carries "n / N"; every page has a bookmark.
 * Invariant: the page count is known before drawing (the layout is fixed by the input).
 */
#include "report.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>

#include "output.h"
#include "plot.h"
#include "report_internal.h"
#include "signals.h"
#include "sha256.h"
#include "base.h"

time_t sl_report_date(void)
{
    const char *s = getenv("SOURCE_DATE_EPOCH");
    if (s && *s) {
        char *end;
        long long v = strtoll(s, &end, 10);
        if (*end == '\0' && v >= 0)
            return (time_t)v;
    }
    return time(NULL);
}

/* a number with sig significant digits in plain notation where reasonable */
void rpt_fmt_sig(char *buf, size_t size, double v, int sig)
{
    double a = fabs(v);
    if (v == 0.0 || (a >= 1e-3 && a < 1e9)) {
        int decimals = v == 0.0 ? 0 : sig - 1 - (int)floor(log10(a));
        if (decimals < 0) decimals = 0;
        if (decimals > 9) decimals = 9;
        snprintf(buf, size, "%.*f", decimals, v);
    } else {
        snprintf(buf, size, "%.*g", sig, v);
    }
    if (buf[0] == '-') { /* typographic minus */
        memmove(buf + 3, buf + 1, strlen(buf));
        memcpy(buf, "\u2212", 3);
    }
}

void rpt_fmt_or(char *buf, size_t size, double v, int sig, const char *none)
{
    if (isfinite(v))
        rpt_fmt_sig(buf, size, v, sig);
    else
        snprintf(buf, size, "%s", none);
}

void rpt_fmt_hours(char *buf, size_t size, double hours)
{
    if (isfinite(hours))
        snprintf(buf, size, "%.0f h", hours);
    else
        snprintf(buf, size, "no rolling");
}

void rpt_escape(char *out, size_t size, const char *in)
{
    /* valid UTF-8 first: pango blanks a text that is not.  The clean copy is cut at a character
     * boundary; every clean byte gives at least one byte of out, so 4096 bytes are enough to
     * fill an out of up to 4000 bytes and still see that the text goes on. */
    char clean[4096];
    if (size > 4000)
        size = 4000;
    sl_output_utf8(clean, sizeof clean, in);
    size_t n = 0;
    const char *c = clean;
    for (; *c; c++) {
        const char *rep = *c == '<' ? "&lt;" : *c == '>' ? "&gt;" : *c == '&' ? "&amp;" : NULL;
        size_t w = rep ? strlen(rep) : 1;
        int lead = ((unsigned char)*c & 0xC0) != 0x80; /* cut only between characters */
        if (lead && n + w + sizeof "\u2026" > size)
            break;
        if (rep) { memcpy(out + n, rep, w); n += w; }
        else out[n++] = *c;
    }
    if (*c) { /* too long for its cell: say so */
        memcpy(out + n, "\u2026", sizeof "\u2026" - 1);
        n += sizeof "\u2026" - 1;
    }
    out[n] = '\0';
}

/* a text cut with an ellipsis ends at a word: the cut goes back to the last space (a word that
 * alone is wider than the cell is still cut inside, so that the cell says something) */
static void cut_at_word(char *out)
{
    static const char ell[] = "\u2026";
    size_t n = strlen(out), e = sizeof ell - 1;
    if (n < e || strcmp(out + n - e, ell) != 0)
        return;
    size_t k = n - e;
    for (;;) { /* back to the last space, and past a word of one or two letters or a separator
                  left dangling: "a / b, t = 3.5" cut after "t" ends at "b" */
        while (k > 0 && out[k - 1] != ' ')
            k--;
        while (k > 0 && strchr(" ,;:/=", out[k - 1]))
            k--;
        size_t w = k;
        while (w > 0 && out[w - 1] != ' ')
            w--;
        if (k == 0 || k - w > 2)
            break;
        k = w;
    }
    if (k == 0) { /* one word wider than the cell: cut inside it */
        return;
    }
    memcpy(out + k, " ", 1);
    memcpy(out + k + 1, ell, e + 1);
}

void rpt_escape_fit(cairo_t *cr, char *out, size_t size, const char *in, double width, double font)
{
    rpt_escape(out, size, in);
    for (size_t n = size; n > 8 && sl_text_width(cr, out, font) > width; n = n * 7 / 8)
        rpt_escape(out, n, in);
    cut_at_word(out);
}

void rpt_line_by_x(const double *xs, const double *ys, size_t n, double x_scale, double *x, double *y)
{
    for (size_t k = 0; k < n; k++) { /* insertion sort: a limit line has a few hundred points */
        double xv = xs[k] * x_scale, yv = ys[k];
        size_t i = k;
        for (; i > 0 && x[i - 1] > xv; i--) {
            x[i] = x[i - 1];
            y[i] = y[i - 1];
        }
        x[i] = xv;
        y[i] = yv;
    }
}

void rpt_fail(doc_t *d, const char *what)
{
    if (d->status != SL_OK)
        return;
    d->status = SL_ENOMEM;
    size_t n = 0;
    int in_tag = 0;
    for (const char *c = what; *c && n + 1 < sizeof d->failed; c++) { /* the words, not the markup */
        if (*c == '<') in_tag = 1;
        else if (*c == '>') in_tag = 0;
        else if (!in_tag) d->failed[n++] = *c;
    }
    d->failed[n] = '\0';
}

void rpt_plot_status(doc_t *d, int cairo_status, const char *what)
{
    if (cairo_status != CAIRO_STATUS_SUCCESS) /* no memory, or a series left out (plot.h) */
        rpt_fail(d, what);
}

void rpt_page_footer(doc_t *d)
{
    char buf[128], name[96];
    cairo_t *cr = d->cr;
    rpt_escape(name, sizeof name, d->in->dutycycle->name);
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    snprintf(buf, sizeof buf, "slewlife %s — %s", d->in->version, name);
    sl_text(cr, MARGIN, PAGE_H - MARGIN + 16.0, buf, 7.0, SL_ALIGN_LEFT, 0.0);
    snprintf(buf, sizeof buf, "%d / %d", d->page, d->n_pages);
    sl_text(cr, PAGE_W - MARGIN, PAGE_H - MARGIN + 16.0, buf, 7.0, SL_ALIGN_RIGHT, 0.0);
    cairo_set_source_rgb(cr, 0, 0, 0);
}

void rpt_new_page(doc_t *d, const char *bookmark, int level_parent)
{
    if (d->page > 0) {
        rpt_page_footer(d);
        cairo_show_page(d->cr);
    }
    d->page++;
    char link[32];
    snprintf(link, sizeof link, "page=%d", d->page);
    cairo_pdf_surface_add_outline(d->surface, level_parent, bookmark, link, 0);
}

double rpt_heading(doc_t *d, double y, const char *text)
{
    char buf[256];
    snprintf(buf, sizeof buf, "<b>%s</b>", text);
    return y + sl_text(d->cr, MARGIN, y, buf, 12.0, SL_ALIGN_LEFT, 0.0) + 6.0;
}

/* A table: rows of n_cols markup cells; row 0 is the header.  Returns the new y. */
double rpt_table(cairo_t *cr, double y, size_t n_cols, const double *widths,
                    const sl_align_t *align, const char *const *cells, size_t n_rows)
{
    const double row_h = ROW_H;
    for (size_t r = 0; r < n_rows; r++) {
        double x = MARGIN, total = 0.0;
        for (size_t c = 0; c < n_cols; c++)
            total += widths[c];
        if (r == 0) {
            cairo_set_source_rgb(cr, 0.90, 0.92, 0.95);
            cairo_rectangle(cr, MARGIN, y - 1.5, total, row_h);
            cairo_fill(cr);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        for (size_t c = 0; c < n_cols; c++) {
            const char *cell = cells[r * n_cols + c];
            char buf[512];
            snprintf(buf, sizeof buf, r == 0 ? "<b>%s</b>" : "%s", cell ? cell : "");
            double tx = align[c] == SL_ALIGN_RIGHT ? x + widths[c] - 4.0 : x + 4.0;
            /* a cell wider than its column is set smaller, never over its neighbour: the room is
             * the column less 4 pt each side (a last column may reach the right margin) */
            double room = widths[c] - (c + 1 < n_cols ? 8.0 : 4.0), font = 7.5;
            if (buf[0]) {
                double tw = sl_text_width(cr, buf, font);
                if (tw > room && room > 0.0)
                    font = fmax(4.0, font * room / tw * 0.98);
            }
            sl_text(cr, tx, y + (7.5 - font) * 0.6, buf, font, align[c], 0.0);
            x += widths[c];
        }
        y += row_h;
        cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
        cairo_set_line_width(cr, 0.3);
        cairo_move_to(cr, MARGIN, y - 1.5);
        cairo_line_to(cr, MARGIN + total, y - 1.5);
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    return y + 8.0;
}

/* a component below 1e-12 of the vector's largest is the round-off of a polar input (a
 * length at an angle of pi): shown as 0, the value itself is untouched */
static double shown_component(const double v[3], int k)
{
    double big = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
    return fabs(v[k]) < 1e-12 * big ? 0.0 : v[k];
}

void rpt_fmt_vec(char *buf, size_t size, const double v[3])
{
    char a[32], b[32], c[32];
    rpt_fmt_sig(a, sizeof a, shown_component(v, 0), 4);
    rpt_fmt_sig(b, sizeof b, shown_component(v, 1), 4);
    rpt_fmt_sig(c, sizeof c, shown_component(v, 2), 4);
    snprintf(buf, size, "(%s, %s, %s)", a, b, c);
}

static double page_front(doc_t *d)
{
    cairo_t *cr = d->cr;
    const sl_dutycycle_t *dc = d->in->dutycycle;
    char name[96], input[300], sha[65], date[64], title[200];
    rpt_escape(name, sizeof name, dc->name);
    rpt_escape(input, sizeof input, d->in->input_name);
    sl_sha256_hex(dc->sha256, sha);
    time_t t = d->in->date;
    struct tm tm;
    gmtime_r(&t, &tm);
    strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", &tm);

    double y = MARGIN;
    snprintf(title, sizeof title, "<b>Slewing-bearing sizing report</b>");
    y += sl_text(cr, MARGIN, y, title, 18.0, SL_ALIGN_LEFT, 0.0) + 2.0;
    snprintf(title, sizeof title, "case <b>%s</b>", name);
    y += sl_text(cr, MARGIN, y, title, 11.0, SL_ALIGN_LEFT, 0.0) + 12.0;

    y = rpt_heading(d, y, "Document control");
    const char *doc_cells[] = {
        "item", "value",
        "input file", input,
        "input SHA-256", sha,
        "program", NULL,
        "date", date,
        "method", "ring load by Kane's equations with undetermined multipliers (Šalinić et al., "
                  "eqs. 1–14), N bodies, 3-D",
        "cross-check", "Newton–Euler recursion (Luh, Walker &amp; Paul 1980), in the test suite",
        "standards", "ISO 281:2007, ISO 76:2006, ASTM E1049-85, EN 1993-1-9:2005, ASTM D341, NREL DG03, "
                     "AGMA 925-A03",
        "reproducibility", "byte-identical for the same input and program when SOURCE_DATE_EPOCH is set"};
    char program[64];
    snprintf(program, sizeof program, "slewlife %s", d->in->version);
    doc_cells[7] = program;
    size_t n_measured = 0;
    for (size_t c = 0; c < d->in->dutycycle->n_cycles; c++)
        n_measured += d->in->dutycycle->measured && d->in->dutycycle->measured[c].present ? 1 : 0;
    char method[200];
    if (n_measured == d->in->dutycycle->n_cycles && n_measured) {
        snprintf(method, sizeof method, "ring load measured (every cycle read from its file), no model of the machine");
        doc_cells[11] = method;
    } else if (n_measured) {
        snprintf(method, sizeof method, "ring load by Kane's equations with undetermined multipliers (Šalinić et al., "
                 "eqs. 1–14), N bodies, 3-D; %zu of %zu cycles measured", n_measured, d->in->dutycycle->n_cycles);
        doc_cells[11] = method;
    }
    double w2[] = {90.0, PAGE_W - 2 * MARGIN - 90.0};
    sl_align_t a2[] = {SL_ALIGN_LEFT, SL_ALIGN_LEFT};
    y = rpt_table(cr, y, 2, w2, a2, doc_cells, sizeof doc_cells / sizeof doc_cells[0] / 2);

    return y;
}

/* a side view of the chain (the eta-zeta plane of the paper): joints py/pz (n + 1 points, the
 * last the tool point K) and centres cy/cz (n), under a caption; returns the y below it */
static double chain_view(doc_t *d, double y, double h, const char *caption, size_t n, const double *py,
                         const double *pz, const double *cy, const double *cz)
{
    const sl_machine_t *mc = &d->in->dutycycle->machine;
    double lo_y = 0.0, hi_y = 0.0, lo_z = 0.0, hi_z = 0.0;
    for (size_t i = 0; i <= n; i++) {
        lo_y = fmin(lo_y, py[i]); hi_y = fmax(hi_y, py[i]); lo_z = fmin(lo_z, pz[i]); hi_z = fmax(hi_z, pz[i]);
        if (i < n) { lo_y = fmin(lo_y, cy[i]); hi_y = fmax(hi_y, cy[i]); lo_z = fmin(lo_z, cz[i]); hi_z = fmax(hi_z, cz[i]); }
    }
    double w = PAGE_W - 2 * MARGIN;
    cairo_t *cr = d->cr;
    double cap = sl_text(cr, MARGIN, y, caption, 8.0, SL_ALIGN_LEFT, w);
    double top = y + cap + 4.0;
    double scale = fmin((w - 40.0) / fmax(hi_y - lo_y, 1e-3), (h - 20.0) / fmax(hi_z - lo_z, 1e-3));
    double x0 = MARGIN + 20.0 - lo_y * scale, y0 = top + 6.0 + hi_z * scale;
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    cairo_set_line_width(cr, 0.6);
    cairo_move_to(cr, x0 - 6, y0); cairo_line_to(cr, x0 + 6, y0);
    cairo_move_to(cr, x0, y0 - 6); cairo_line_to(cr, x0, y0 + 6);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.0, 0.45, 0.70);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, x0 + py[0] * scale, y0 - pz[0] * scale);
    for (size_t i = 1; i <= n; i++)
        cairo_line_to(cr, x0 + py[i] * scale, y0 - pz[i] * scale);
    cairo_stroke(cr);
    for (size_t i = 0; i <= n; i++) {
        cairo_arc(cr, x0 + py[i] * scale, y0 - pz[i] * scale, 2.8, 0, 2.0 * SL_PI);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_fill_preserve(cr);
        cairo_set_source_rgb(cr, 0.0, 0.45, 0.70);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.84, 0.37, 0.0);
    for (size_t i = 0; i < n; i++) {
        cairo_new_path(cr); /* text leaves a current point behind */
        cairo_arc(cr, x0 + cy[i] * scale, y0 - cz[i] * scale, 2.2, 0, 2.0 * SL_PI);
        cairo_fill(cr);
        char label[80];
        rpt_escape(label, sizeof label, mc->body[i].name);
        sl_text(cr, x0 + cy[i] * scale + 3.0, y0 - cz[i] * scale - 10.0, label, 6.5, SL_ALIGN_LEFT, 0.0);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    sl_text(cr, x0 + py[n] * scale + 4.0, y0 - pz[n] * scale - 4.0, "K", 7.0, SL_ALIGN_LEFT, 0.0);
    return top + h + 6.0;
}

/* the chain in its reference pose, seen along x (the eta-zeta plane of the paper) */
static double chain_sketch(doc_t *d, double y)
{
    const sl_machine_t *mc = &d->in->dutycycle->machine;
    size_t n = mc->n_bodies;
    double py[80], pz[80], cy[80], cz[80];
    if (n > 70)
        return y;
    double o[3] = {mc->ring_to_slew_axis[0], mc->ring_to_slew_axis[1], mc->ring_to_slew_axis[2]};
    for (size_t i = 0; i <= n; i++) {
        py[i] = o[1];
        pz[i] = o[2];
        if (i < n) {
            cy[i] = o[1] + mc->body[i].centre[1];
            cz[i] = o[2] + mc->body[i].centre[2];
            o[0] += mc->body[i].next_joint[0];
            o[1] += i + 1 < n ? mc->body[i].next_joint[1] : mc->tool[1];
            o[2] += i + 1 < n ? mc->body[i].next_joint[2] : mc->tool[2];
        }
    }
    return chain_view(d, y, 120.0, "<b>The chain at q = 0, side view</b> (η to the right, ζ up; O* at the cross; "
                      "joints as circles, centres of mass as dots, K the tool point)", n, py, pz, cy, cz);
}

/* the chain at the governing instant (pose.h), seen from the upper carriage */
static double governing_sketch(doc_t *d, double y)
{
    const sl_pose_t *p = d->in->pose;
    const sl_dutycycle_t *dc = d->in->dutycycle;
    if (!p || !p->present)
        return y;
    size_t n = p->n_bodies;
    double py[SL_POSE_MAX_BODIES + 1], pz[SL_POSE_MAX_BODIES + 1], cy[SL_POSE_MAX_BODIES], cz[SL_POSE_MAX_BODIES];
    for (size_t i = 0; i < n; i++) {
        py[i] = p->joint[i][1];
        pz[i] = p->joint[i][2];
        cy[i] = p->centre[i][1];
        cz[i] = p->centre[i][2];
    }
    py[n] = p->tool[1];
    pz[n] = p->tool[2];
    char cn[96], ph[96], caption[700], loads[200] = "";
    rpt_escape(cn, sizeof cn, dc->cycle[p->cycle].name);
    rpt_escape(ph, sizeof ph, dc->cycle[p->cycle].phase[p->phase].name);
    if (p->has_loads)
        snprintf(loads, sizeof loads, ": F<sub>a</sub> = %+.4g kN, F<sub>r</sub> = %.4g kN, M = %.4g kN·m",
                 p->fa * 1e-3, p->fr * 1e-3, p->m * 1e-3);
    else
        snprintf(loads, sizeof loads, ": M = %.4g kN·m", p->m * 1e-3);
    snprintf(caption, sizeof caption, "<b>The chain at the governing instant</b>, %s: cycle %s, phase %s, t = %.3f s "
             "(sample %zu)%s; seen from the upper carriage (slew angle q<sub>1</sub> = %.1f° turned back), as above",
             p->by_static_check ? "the smallest static safety of the working cycles" : "the largest tilting moment",
             cn, ph, p->time, p->sample, loads, p->slew * 180.0 / SL_PI);
    return chain_view(d, y, 120.0, caption, n, py, pz, cy, cz);
}

static double page_machine(doc_t *d)
{
    cairo_t *cr = d->cr;
    const sl_dutycycle_t *dc = d->in->dutycycle;
    const sl_machine_t *mc = &dc->machine;
    double y = MARGIN;
    y = rpt_heading(d, y, "Input: the machine (serial chain, SI units, body frames at q = 0)");
    char buf[1024];
    rpt_fmt_vec(buf, sizeof buf, mc->gravity);
    char g[1100], o[1100];
    snprintf(g, sizeof g, "gravity %s m/s²", buf);
    rpt_fmt_vec(buf, sizeof buf, mc->ring_to_slew_axis);
    snprintf(o, sizeof o, "O*O<sub>1</sub> %s m", buf);
    y += sl_text(cr, MARGIN, y, g, 8.0, SL_ALIGN_LEFT, 0.0);
    y += sl_text(cr, MARGIN, y, o, 8.0, SL_ALIGN_LEFT, 0.0) + 6.0;

    size_t rows = mc->n_bodies + 1;
    const char **cells = calloc(rows * 6, sizeof *cells);
    char (*text)[128] = calloc(rows * 6, sizeof *text);
    if (!cells || !text) {
        free(cells); free(text);
        rpt_fail(d, "the table of the machine's bodies");
        return y;
    }
    const char *head[6] = {"body", "mass kg", "axis e<sub>i</sub>", "l<sub>Ci</sub> m",
                           "l<sub>i</sub> m", "I<sub>xx</sub>, I<sub>yy</sub>, I<sub>zz</sub> kg·m²"};
    for (int c = 0; c < 6; c++) cells[c] = head[c];
    for (size_t i = 0; i < mc->n_bodies; i++) {
        const sl_body_t *b = &mc->body[i];
        char (*row)[128] = &text[(i + 1) * 6];
        rpt_escape(row[0], 128, b->name);
        rpt_fmt_sig(row[1], 128, b->mass, 5);
        rpt_fmt_vec(row[2], 128, b->axis);
        rpt_fmt_vec(row[3], 128, b->centre);
        if (i + 1 < mc->n_bodies) rpt_fmt_vec(row[4], 128, b->next_joint);
        else snprintf(row[4], 128, "—");
        double diag3[3] = {b->inertia[0], b->inertia[4], b->inertia[8]};
        rpt_fmt_vec(row[5], 128, diag3);
        if (b->planar) snprintf(row[5], 128, "%.1f (planar, xx only)", b->inertia[0]);
        for (int c = 0; c < 6; c++) cells[(i + 1) * 6 + c] = row[c];
    }
    double w6[] = {56.0, 46.0, 78.0, 112.0, 112.0, PAGE_W - 2 * MARGIN - 404.0}; /* a vector of three
                                                                                   signed 4-digit components fits */
    sl_align_t a6[] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_LEFT, SL_ALIGN_LEFT, SL_ALIGN_LEFT, SL_ALIGN_LEFT};
    y = rpt_table(cr, y, 6, w6, a6, cells, rows);
    free(cells);
    free(text);

    char tool[512], k[128], tb[32], de[32];
    rpt_fmt_vec(k, sizeof k, mc->tool);
    rpt_fmt_sig(tb, sizeof tb, mc->bottom_angle, 4);
    rpt_fmt_sig(de, sizeof de, mc->delta, 3);
    snprintf(tool, sizeof tool, "tool point O<sub>N</sub>K %s m, θ<sub>b</sub> = %s rad, δ = %s rad; "
             "digging force F<sub>W</sub> along (0, −cos(δ+θ<sub>b</sub>), sin(δ+θ<sub>b</sub>)) in the "
             "last body (paper eq. 7)", k, tb, de);
    y += sl_text(cr, MARGIN, y, tool, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 4.0;
    for (size_t p = 0; p < mc->n_payloads; p++) {
        char pl[512], nm[96], c3[128], m[32];
        rpt_escape(nm, sizeof nm, mc->payload[p].name);
        rpt_fmt_vec(c3, sizeof c3, mc->payload[p].centre);
        rpt_fmt_sig(m, sizeof m, mc->payload[p].mass, 4);
        snprintf(pl, sizeof pl, "payload %s: %s kg on body %s, centre %s m from its joint", nm, m,
                 mc->body[mc->payload_body[p]].name, c3);
        y += sl_text(cr, MARGIN, y, pl, 8.0, SL_ALIGN_LEFT, 0.0);
    }
    y = chain_sketch(d, y + 6.0);
    y = governing_sketch(d, y + 2.0);
    /* the bearing shown, the lubricant and the duty profile */
    const sl_report_t *in = d->in;
    if (in->n_sizing > 0) {
        const sl_sizing_t *sz = &in->sizing[in->shown];
        const sl_bearing_t *b = sz->bearing;
        char line[700], name[96];
        rpt_escape(name, sizeof name, b->name);
        y = rpt_heading(d, y, "Input: bearing, lubricant, duty");
        snprintf(line, sizeof line, "Bearing <b>%s</b> (%s of %zu candidate%s): %s, D<sub>pw</sub> %.0f mm%s; "
                 "C<sub>a</sub> %.1f kN, C<sub>0a</sub> %.1f kN, C<sub>u</sub> %.1f kN (%s)%s.", name,
                 in->chosen >= 0 ? "chosen" : "closest to passing", in->n_sizing, in->n_sizing == 1 ? "" : "s",
                 sl_bearing_type_name(b->type),
                 b->pitch_diameter * 1e3, b->has_geometry ? "" : ", maker's data only", sz->ratings.ca * 1e-3,
                 sz->ratings.c0a * 1e-3, sz->ratings.cu * 1e-3, sz->ratings.basis,
                 b->has_bolts ? "; bolted to the undercarriage" : "");
        y += sl_text(cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
        if (b->has_geometry) {
            snprintf(line, sizeof line, "Geometry: %d × %d elements of %.4g mm, contact angle %.4g°%s.",
                     b->rows, b->elements_per_row, b->element_diameter * 1e3, b->contact_angle * 180.0 / SL_PI,
                     b->roller_length > 0.0 ? ", rollers" : "");
            y += sl_text(cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
        }
        for (int k = 0; k < 2; k++) { /* the first <bolts>, and the other ring's circle when both are bolted */
            sl_bearing_bolts_t c;
            sl_bearing_bolts_of(b, k, &c);
            if (!c.present)
                continue;
            char who[40] = "Bolts";
            if (k)
                snprintf(who, sizeof who, "Bolts of the %s ring", c.ring);
            else if (b->bolts2.present)
                snprintf(who, sizeof who, "Bolts of the %s ring", c.ring);
            if (k ? sz->has_bolt2_result : sz->has_bolt_result) { /* VDI 2230: what the sizing computed */
                const sl_bolt_result_t *r = k ? &sz->bolt2 : &sz->bolt;
                snprintf(line, sizeof line, "%s (VDI 2230): %d × M%.0f on a circle of %.0f mm, stress area %.0f mm²; "
                         "tightened %s, α<sub>A</sub> %.2f: F<sub>M,zul</sub> %.1f kN, F<sub>M,min</sub> %.1f kN, "
                         "M<sub>A</sub> %.1f N·m; Φ %.3g (%s), F<sub>Z</sub> %.1f kN.", who, c.count, c.vdi.d * 1e3,
                         c.circle * 1e3, c.stress_area * 1e6,
                         c.vdi.method[0] ? c.vdi.method : "by the given factor", c.vdi.tightening_factor,
                         r->fm_zul * 1e-3, r->fm_min * 1e-3, r->tightening_torque, r->phi_stress,
                         r->phi_from_compliance ? "from the compliances" : c.vdi.load_factor > 0.0 ? "the given load factor"
                                                                                                   : "bounding default",
                         r->fz * 1e-3);
                y += sl_text(cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
            } else {
                char limit[64] = "no permissible force";
                if (c.limit > 0.0)
                    snprintf(limit, sizeof limit, "permissible force %.1f kN", c.limit * 1e-3);
                snprintf(line, sizeof line, "%s: %d on a circle of %.0f mm, stress area %.0f mm², %s, load factor "
                         "%.2f; VDI 2230 not verified.", who, c.count, c.circle * 1e3, c.stress_area * 1e6, limit,
                         c.load_factor);
                y += sl_text(cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
            }
        }
    }
    if (dc->has_lubricant) {
        const sl_lubricant_t *l = &dc->lubricant;
        char line[500], name[96];
        rpt_escape(name, sizeof name, l->name);
        char cls[40];
        if (!l->grease)
            snprintf(cls, sizeof cls, "no NLGI class (an oil)");
        else
            snprintf(cls, sizeof cls, isnan(l->nlgi) ? "NLGI not given" : "NLGI %g", l->nlgi);
        snprintf(line, sizeof line, "Lubricant <b>%s</b>: %s, ν<sub>40</sub> %.4g and ν<sub>100</sub> %.4g mm²/s, "
                 "%.0f kg/m³, %s, at %.4g °C; cleanliness level %d of ISO 281 Table 13.", name,
                 l->grease ? "grease" : "oil", l->nu40, l->nu100, l->density, cls, l->temperature, l->cleanliness);
        y += sl_text(cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
    }
    if (dc->duty.present) {
        char line[600];
        int n = snprintf(line, sizeof line, "Duty: %.0f operating hours a year, target %.0f h, reliability %.4g %%;",
                         dc->duty.hours_per_year, dc->duty.target_hours, dc->duty.reliability);
        for (size_t u = 0; u < dc->duty.n_uses && n > 0 && (size_t)n < sizeof line - 140; u++) {
            const sl_use_t *use = &dc->duty.use[u];
            char cn[80];
            if (use->cycle == (size_t)-1) { /* a load spectrum: its rows on the next page */
                rpt_escape(cn, sizeof cn, dc->spectrum[use->spectrum].name);
                n += snprintf(line + n, sizeof line - (size_t)n, " load spectrum %s %.0f %% of the time (its rows "
                              "on page %d);", cn, 100.0 * use->share, d->cases_page);
                continue;
            }
            rpt_escape(cn, sizeof cn, dc->cycle[use->cycle].name);
            n += snprintf(line + n, sizeof line - (size_t)n, " %s %.0f %% of the time at %.0f cycles/h;", cn,
                          100.0 * use->share, use->cycles_per_hour);
        }
        y += sl_text(cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
    }
    return y;
}

static void extremes(const sl_peak_t *p, double scale, char out[4][32])
{
    if (!isfinite(p->min) && !isfinite(p->max)) { /* a signal the cycle does not have (a measured cycle's) */
        snprintf(out[0], 32, "not in the data");
        for (int k = 1; k < 4; k++)
            snprintf(out[k], 32, "—");
        return;
    }
    rpt_fmt_sig(out[0], 32, p->min * scale, 5);
    snprintf(out[1], 32, "%.3f", p->t_min);
    rpt_fmt_sig(out[2], 32, p->max * scale, 5);
    snprintf(out[3], 32, "%.3f", p->t_max);
}

static size_t h_joints(const doc_t *d, size_t c) { return d->in->cycle[c].n_joints; }

/* a measured cycle: the file, its format and SHA-256, and what it does not give */
static double measured_note(doc_t *d, double y, const sl_measured_t *ms, size_t nj)
{
    char file[2 * 256], sha[65], text[1024], missing[256] = "";
    rpt_escape(file, sizeof file, ms->file);
    sl_sha256_hex(ms->sha256, sha);
    size_t o = 0;
    for (size_t s = sl_signals_first_load(nj); s < sl_signals_count(nj) && o < sizeof missing - 16; s++) {
        char name[32];
        sl_signal_name(sl_signals_at(nj, s), name, sizeof name);
        if (!sl_measured_has_signal(ms, name))
            o += (size_t)snprintf(missing + o, sizeof missing - o, "%s%s", o ? ", " : "", name);
    }
    snprintf(text, sizeof text, "<b>measured</b>: %s (%s), SHA-256 %s. Not measured, not computed: %s; the "
             "slew rate and acceleration are differences of q<sub>1</sub>.", file,
             sl_measured_format_name(ms->format), sha, o ? missing : "none");
    return y + sl_text(d->cr, MARGIN, y, text, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 3.0;
}

/* where lambda_(i+1) of cycle c comes from: the loader's rule for a measured cycle (measured.h) */
static sl_lambda_source_t lambda_source(const sl_dutycycle_t *dc, size_t c, int i)
{
    return dc->measured && dc->measured[c].present ? dc->measured[c].lambda_source[i] : SL_LAMBDA_GIVEN;
}

static double page_summary(doc_t *d)
{
    cairo_t *cr = d->cr;
    const sl_dutycycle_t *dc = d->in->dutycycle;
    double y = MARGIN;
    y = rpt_heading(d, y, "Working cycles");
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_cycle_t *cy = &dc->cycle[c];
        char title[160], nm[96];
        rpt_escape(nm, sizeof nm, cy->name);
        snprintf(title, sizeof title, "cycle <b>%s</b>: %zu phase%s, %zu samples", nm, cy->n_phases,
                 cy->n_phases == 1 ? "" : "s", sl_cycle_sample_count(cy));
        y += sl_text(cr, MARGIN, y, title, 8.5, SL_ALIGN_LEFT, 0.0) + 3.0;
        if (dc->measured && dc->measured[c].present)
            y = measured_note(d, y, &dc->measured[c], h_joints(d, c));
        size_t rows = cy->n_phases + 1;
        const char **cells = calloc(rows * 5, sizeof *cells);
        char (*text)[64] = calloc(rows * 5, sizeof *text);
        if (!cells || !text) { free(cells); free(text); rpt_fail(d, "the table of a cycle's phases"); return y; }
        const char *head[5] = {"phase", "start s", "duration s", "step s", "payload"};
        for (int k = 0; k < 5; k++) cells[k] = head[k];
        for (size_t p = 0; p < cy->n_phases; p++) {
            const sl_phase_t *ph = &cy->phase[p];
            char (*row)[64] = &text[(p + 1) * 5];
            rpt_escape(row[0], 64, ph->name);
            snprintf(row[1], 64, "%.3f", ph->start);
            snprintf(row[2], 64, "%.3f", ph->duration);
            snprintf(row[3], 64, "%.4g", ph->step);
            rpt_escape(row[4], 64, ph->payload >= 0 ? dc->machine.payload[ph->payload].name : "—");
            for (int k = 0; k < 5; k++) cells[(p + 1) * 5 + k] = row[k];
        }
        double w[] = {110.0, 70.0, 70.0, 70.0, 110.0};
        sl_align_t a[] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_LEFT};
        y = rpt_table(cr, y, 5, w, a, cells, rows);
        free(cells);
        free(text);
    }

    y = rpt_heading(d, y + 4.0, "Peak values");
    /* a measured cycle's lambdas that the loader took (lambda_source): marked in their row */
    static const char *const taken[] = {[SL_LAMBDA_GIVEN] = "", [SL_LAMBDA_IS_FR] = " (= F<sub>r</sub>)",
                                        [SL_LAMBDA_ZERO] = " (0 taken)", [SL_LAMBDA_IS_M] = " (= M)"};
    int fr_taken = 0, m_taken = 0; /* lambda1-2 (F_r's direction), lambda4-5 (M's angle) */
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_cycle_result_t *h = &d->in->cycle[c];
        size_t first = sl_signals_first_load(h->n_joints);
        const char *names[] = {"F<sub>W</sub> kN", "λ<sub>1</sub> kN", "λ<sub>2</sub> kN",
                               "λ<sub>3</sub> kN", "λ<sub>4</sub> kN·m", "λ<sub>5</sub> kN·m",
                               "F<sub>a</sub> kN", "F<sub>r</sub> kN", "M kN·m"};
        size_t n_sig = 9 + h->n_joints;
        const char **cells = calloc((n_sig + 1) * 5, sizeof *cells);
        char (*text)[48] = calloc((n_sig + 1) * 5, sizeof *text);
        if (!cells || !text) { free(cells); free(text); rpt_fail(d, "the table of peak values"); return y; }
        const char *head[5] = {"signal", "minimum", "at t s", "maximum", "at t s"};
        for (int k = 0; k < 5; k++) cells[k] = head[k];
        for (size_t s = 0; s < n_sig; s++) {
            char (*row)[48] = &text[(s + 1) * 5];
            char vals[4][32];
            if (s < 9) {
                sl_lambda_source_t src = s >= 1 && s <= 5 ? lambda_source(dc, c, (int)s - 1) : SL_LAMBDA_GIVEN;
                int took = src != SL_LAMBDA_GIVEN;
                snprintf(row[0], 48, "%s%s", names[s], taken[src]);
                fr_taken |= took && s <= 2;
                m_taken |= took && s >= 4;
                extremes(&h->peak[first + s], 1e-3, vals);
            } else {
                snprintf(row[0], 48, "Q<sub>%zu</sub> kN·m", s - 8);
                extremes(&h->peak[first + s], 1e-3, vals);
            }
            for (int k = 0; k < 4; k++) memcpy(row[k + 1], vals[k], 32);
            for (int k = 0; k < 5; k++) cells[(s + 1) * 5 + k] = row[k];
        }
        char title[160], nm[96];
        rpt_escape(nm, sizeof nm, dc->cycle[c].name);
        snprintf(title, sizeof title, "cycle <b>%s</b>", nm);
        y += sl_text(cr, MARGIN, y, title, 8.5, SL_ALIGN_LEFT, 0.0) + 3.0;
        double w[] = {90.0, 80.0, 60.0, 80.0, 60.0};
        sl_align_t a[] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT};
        y = rpt_table(cr, y, 5, w, a, cells, n_sig + 1);
        free(cells);
        free(text);
    }
    char legend[1024];
    snprintf(legend, sizeof legend, "Q<sub>i</sub>: generalised joint force the drive of joint i must "
             "supply for the prescribed motion (Q<sub>1</sub> the slew torque). λ<sub>1..3</sub>: "
             "components of R*, λ<sub>4,5</sub>: ξ*, η* components of M* at O*, frame parallel to "
             "Oxyz (paper eqs. 9–10); F<sub>a</sub> = −λ<sub>3</sub>, F<sub>r</sub> = "
             "hypot(λ<sub>1</sub>, λ<sub>2</sub>), M = hypot(λ<sub>4</sub>, λ<sub>5</sub>).%s%s%s%s",
             fr_taken || m_taken ? " A λ marked “0 taken”, “= F<sub>r</sub>” or “= M” is not measured: " : "",
             fr_taken ? "the file gives F<sub>r</sub> without its direction, taken along O*ξ*" : "",
             fr_taken && m_taken ? "; " : "",
             m_taken ? "the file gives M without its angle, taken about O*η*" : "");
    if (fr_taken || m_taken)
        strncat(legend, ".", sizeof legend - strlen(legend) - 1);
    y += sl_text(cr, MARGIN, y, legend, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 8.0;

    y = rpt_heading(d, y, "Warnings");
    if (dc->n_warnings == 0)
        y += sl_text(cr, MARGIN, y, "none", 8.0, SL_ALIGN_LEFT, 0.0);
    for (size_t w = 0; w < dc->n_warnings; w++) {
        char buf[3 * SL_DUTYCYCLE_WARNING_TEXT + 8];
        rpt_escape(buf, sizeof buf, dc->warning[w]);
        char line[3 * SL_DUTYCYCLE_WARNING_TEXT + 40];
        snprintf(line, sizeof line, "• %s", buf);
        y += sl_text(cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
    }
    return y;
}

static void add_phase_bands(sl_plot_t *p, const sl_cycle_t *cy)
{
    for (size_t k = 0; k < cy->n_phases; k++)
        sl_plot_add_band(p, cy->phase[k].start, cy->phase[k].start + cy->phase[k].duration,
                         cy->phase[k].name);
}

/* one plot of a cycle over time, phases shaded: signals of the table (their decimated traces)
 * with their labels, scale shared */
void rpt_cycle_plot(doc_t *d, size_t c, double y, const char *title, const char *ylabel,
                    const size_t *signals, const char *const *labels, size_t n_series, double scale)
{
    rpt_trace_plot(d, c, y, title, ylabel, &d->in->cycle[c].trace, signals, labels, n_series, scale);
}

/* the same for the columns of any trace of cycle c */
void rpt_trace_plot(doc_t *d, size_t c, double y, const char *title, const char *ylabel, const sl_trace_t *tr,
                    const size_t *cols, const char *const *labels, size_t n_series, double scale)
{
    size_t cap = SL_TRACE_POINTS(tr), n[16] = {0}, finite = 0;
    double *x = malloc(cap * n_series * sizeof *x), *v = malloc(cap * n_series * sizeof *v);
    if (n_series > 16 || !x || !v) {
        free(x);
        free(v);
        rpt_fail(d, title);
        return;
    }
    for (size_t s = 0; s < n_series; s++) {
        n[s] = sl_trace_points(tr, cols[s], x + cap * s, v + cap * s);
        for (size_t i = 0; i < n[s]; i++)
            finite += isfinite(v[cap * s + i]) ? 1 : 0;
    }
    /* nothing to draw (a measured cycle without the signal): the title says so, never a blank plot */
    char empty[600];
    snprintf(empty, sizeof empty, "%s: not in the data", title);
    sl_plot_t *p = sl_plot_new(finite ? title : empty, "time t, s", ylabel);
    if (!p) {
        free(x);
        free(v);
        rpt_fail(d, title);
        return;
    }
    add_phase_bands(p, &d->in->dutycycle->cycle[c]);
    for (size_t s = 0; s < n_series; s++)
        sl_plot_add_series(p, x + cap * s, v + cap * s, n[s], scale, labels ? labels[s] : NULL);
    rpt_plot_status(d, sl_plot_draw(p, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, 236.0), title);
    sl_plot_free(p);
    free(x);
    free(v);
}

/* the title of cycle c's plot of lambda_(i+1) (what, its paper figure), or of the assumption that
 * stands for it on a measured cycle without it (lambda_source; a zero is a force's or a moment's) */
static void lambda_title(const doc_t *d, size_t c, int i, const char *nm, const char *what, char *buf, size_t size)
{
    sl_lambda_source_t src = lambda_source(d->in->dutycycle, c, i);
    const char *assumed =
        src == SL_LAMBDA_IS_FR ? "= F<sub>r</sub> as measured, along O*ξ* (its direction is not in the file)"
        : src == SL_LAMBDA_IS_M ? "= M as measured, about O*η* (no angle of M in the file)"
        : src == SL_LAMBDA_ZERO && i < 3 ? "= 0 taken, not measured (F<sub>r</sub>'s direction is not in the file: "
                                           "F<sub>r</sub> along O*ξ*)"
        : src == SL_LAMBDA_ZERO ? "= 0 taken, not measured (no angle of M in the file: M about O*η*)" : NULL;
    if (!assumed)
        snprintf(buf, size, "<b>%s</b> — λ<sub>%d</sub>, %s", nm, i + 1, what);
    else
        snprintf(buf, size, "<b>%s</b> — λ<sub>%d</sub> %s", nm, i + 1, assumed);
}

static void pages_cycle(doc_t *d, size_t c, int outline_parent)
{
    const sl_cycle_result_t *h = &d->in->cycle[c];
    const size_t nj_all = h->n_joints, fw = (size_t)sl_signals_find(nj_all, "FW"), lam = fw + 1;
    const sl_cycle_t *cy = &d->in->dutycycle->cycle[c];
    char bm[128], title[512], nm[112];
    rpt_escape(nm, sizeof nm, cy->name);
    if (d->in->dutycycle->measured && d->in->dutycycle->measured[c].present)
        strcat(nm, " (measured)"); /* every page of a measured cycle says so */
    const double y0 = MARGIN, dy = 250.0;

    snprintf(bm, sizeof bm, "%s: digging force and ring forces", cy->name);
    rpt_new_page(d, bm, outline_parent);
    snprintf(title, sizeof title, "<b>%s</b> — digging force F<sub>W</sub> (paper Fig. 5)", nm);
    rpt_cycle_plot(d, c, y0, title, "F<sub>W</sub>, kN", (const size_t[]){fw}, NULL, 1, 1e-3);
    lambda_title(d, c, 1, nm, "force R* along O*η* (paper Fig. 6)", title, sizeof title);
    rpt_cycle_plot(d, c, y0 + dy, title, "λ<sub>2</sub>, kN", (const size_t[]){lam + 1}, NULL, 1, 1e-3);
    lambda_title(d, c, 2, nm, "force R* along O*ζ* (paper Fig. 7)", title, sizeof title);
    rpt_cycle_plot(d, c, y0 + 2 * dy, title, "λ<sub>3</sub>, kN", (const size_t[]){lam + 2}, NULL, 1, 1e-3);

    snprintf(bm, sizeof bm, "%s: ring moments and λ1", cy->name);
    rpt_new_page(d, bm, outline_parent);
    lambda_title(d, c, 3, nm, "moment M* about O*ξ* (paper Fig. 8)", title, sizeof title);
    rpt_cycle_plot(d, c, y0, title, "λ<sub>4</sub>, kN·m", (const size_t[]){lam + 3}, NULL, 1, 1e-3);
    lambda_title(d, c, 0, nm, "force R* along O*ξ*", title, sizeof title);
    rpt_cycle_plot(d, c, y0 + dy, title, "λ<sub>1</sub>, kN", (const size_t[]){lam}, NULL, 1, 1e-3);
    lambda_title(d, c, 4, nm, "moment M* about O*η*", title, sizeof title);
    rpt_cycle_plot(d, c, y0 + 2 * dy, title, "λ<sub>5</sub>, kN·m", (const size_t[]){lam + 4}, NULL, 1, 1e-3);

    snprintf(bm, sizeof bm, "%s: bearing loads and motion", cy->name);
    rpt_new_page(d, bm, outline_parent);
    snprintf(title, sizeof title, "<b>%s</b> — bearing forces: axial F<sub>a</sub> = −λ<sub>3</sub>, "
             "radial F<sub>r</sub>", nm);
    rpt_cycle_plot(d, c, y0, title, "force, kN", (const size_t[]){lam + 5, lam + 6},
               (const char *[]){"F<sub>a</sub>", "F<sub>r</sub>"}, 2, 1e-3);
    snprintf(title, sizeof title, "<b>%s</b> — tilting moment M = hypot(λ<sub>4</sub>, λ<sub>5</sub>)", nm);
    rpt_cycle_plot(d, c, y0 + dy, title, "M, kN·m", (const size_t[]){lam + 7}, NULL, 1, 1e-3);
    size_t qs[16] = {0};
    const char *ql[16] = {0};
    char qlab[16][96];
    size_t nj = nj_all < 12 ? nj_all : 12;
    for (size_t j = 0; j < nj; j++) {
        qs[j] = 1 + j; /* q_j */
        char bn[64];
        rpt_escape(bn, sizeof bn, d->in->dutycycle->machine.body[j].name);
        snprintf(qlab[j], sizeof qlab[j], "q<sub>%zu</sub> %s", j + 1, bn);
        ql[j] = qlab[j];
    }
    snprintf(title, sizeof title, "<b>%s</b> — joint angles q<sub>i</sub>", nm);
    rpt_cycle_plot(d, c, y0 + 2 * dy, title, "q, deg", qs, ql, nj, 180.0 / SL_PI);

    snprintf(bm, sizeof bm, "%s: drive torques", cy->name);
    rpt_new_page(d, bm, outline_parent);
    for (size_t j = 0; j < nj; j++)
        qs[j] = lam + 8 + j; /* Q_j */
    for (size_t j = 0; j < nj; j++) {
        char bn[64];
        rpt_escape(bn, sizeof bn, d->in->dutycycle->machine.body[j].name);
        snprintf(qlab[j], sizeof qlab[j], "Q<sub>%zu</sub> %s", j + 1, bn);
    }
    snprintf(title, sizeof title, "<b>%s</b> — slew drive torque Q<sub>1</sub>", nm);
    rpt_cycle_plot(d, c, y0, title, "Q<sub>1</sub>, kN·m", qs, ql, 1, 1e-3);
    snprintf(title, sizeof title, "<b>%s</b> — joint torques of the working equipment", nm);
    if (nj > 1)
        rpt_cycle_plot(d, c, y0 + dy, title, "Q<sub>i</sub>, kN·m", qs + 1, ql + 1, nj - 1, 1e-3);
    size_t qds[16];
    for (size_t j = 0; j < nj; j++)
        qds[j] = 1 + nj_all + j; /* qd_j */
    for (size_t j = 0; j < nj; j++) {
        char bn[64];
        rpt_escape(bn, sizeof bn, d->in->dutycycle->machine.body[j].name);
        snprintf(qlab[j], sizeof qlab[j], "q̇<sub>%zu</sub> %s", j + 1, bn);
    }
    snprintf(title, sizeof title, "<b>%s</b> — joint rates q̇<sub>i</sub>", nm);
    rpt_cycle_plot(d, c, y0 + 2 * dy, title, "q̇, deg/s", qds, ql, nj, 180.0 / SL_PI);
}

static void add_section(rpt_section_t *sec, size_t *ns, int *page, const char *title, int pages)
{
    snprintf(sec[*ns].title, sizeof sec[*ns].title, "%s", title);
    sec[(*ns)++].page = *page;
    *page += pages;
}

int sl_report_write(const sl_report_t *in, const char *path, sl_diag_t *diag)
{
    sl_output_t out;
    int st = sl_output_open(&out, in->outputs, path, diag);
    if (st != SL_OK)
        return st;
    /* the page plan: section titles and their first pages, for the contents */
    rpt_section_t sec[16];
    size_t ns = 0;
    int page = 1;
    const sl_dutycycle_t *dc = in->dutycycle;
    add_section(sec, &ns, &page, "Document control and contents", 1);
    int verdict_pages = rpt_verdict_pages(in);
    if (verdict_pages)
        add_section(sec, &ns, &page, "Verdict and checks", verdict_pages);
    add_section(sec, &ns, &page, "Input: machine, bearing, lubricant, duty", 1);
    int cases_pages = rpt_cases_pages(in);
    int cases_page = cases_pages ? page : 0;
    if (cases_pages)
        add_section(sec, &ns, &page, "Input: load cases and load spectra", cases_pages);
    add_section(sec, &ns, &page, "Working cycles, peak values, warnings", 1);
    add_section(sec, &ns, &page, "Motion, digging force and ring loads", PAGES_PER_CYCLE * (int)dc->n_cycles);
    if (rpt_hydraulics_pages(in))
        add_section(sec, &ns, &page, "Hydraulic cylinders", rpt_hydraulics_pages(in));
    if (in->n_sizing)
        add_section(sec, &ns, &page, "Static check and rolling", 1);
    if (rpt_raceway_pages(in))
        add_section(sec, &ns, &page, "Raceway load distribution", rpt_raceway_pages(in));
    if (rpt_roller_pages(in))
        add_section(sec, &ns, &page, "Roller raceway load distribution", rpt_roller_pages(in));
    add_section(sec, &ns, &page, "Load spectrum", (int)dc->n_cycles); /* a page per cycle */
    if (rpt_collective_pages(in))
        add_section(sec, &ns, &page, "Load collective for the bearing maker", 1);
    if (in->n_sizing)
        add_section(sec, &ns, &page, "Life", 1);
    if (in->n_sizing && dc->has_lubricant)
        add_section(sec, &ns, &page, "Lubrication", (int)dc->n_cycles); /* the film of each cycle */
    add_section(sec, &ns, &page, "Assumptions and limits", 1);
    add_section(sec, &ns, &page, "Annex: method and sources", 1);
    doc_t d = {.in = in, .n_pages = page - 1, .cases_page = cases_page};
    sl_pdf_stream_t stream = {out.fp, 0};
    char title[160];
    snprintf(title, sizeof title, "slewlife sizing report: %s", in->dutycycle->name);
    d.surface = sl_pdf_surface_new(&stream, PAGE_W, PAGE_H, title,
                                   "Slewing bearing of a hydraulic excavator: ring loads, sizing and life",
                                   in->date);
    d.cr = cairo_create(d.surface);

    rpt_new_page(&d, "Document control and contents", CAIRO_PDF_OUTLINE_ROOT);
    double y = page_front(&d);
    char verdict[3000];
    rpt_verdict_line(in, verdict, sizeof verdict);
    rpt_hydraulics_verdict(in, verdict, sizeof verdict);
    y = rpt_heading(&d, y + 4.0, "Verdict");
    y += sl_text(d.cr, MARGIN, y, verdict, 9.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 10.0;
    rpt_contents(&d, y, sec, ns);
    rpt_title_block(&d);
    rpt_draw_verdict(&d);
    rpt_new_page(&d, "Input: machine, bearing, lubricant, duty", CAIRO_PDF_OUTLINE_ROOT);
    page_machine(&d);
    rpt_draw_cases(&d);
    rpt_new_page(&d, "Working cycles, peak values, warnings", CAIRO_PDF_OUTLINE_ROOT);
    page_summary(&d);
    for (size_t c = 0; c < dc->n_cycles; c++)
        pages_cycle(&d, c, CAIRO_PDF_OUTLINE_ROOT);
    rpt_draw_hydraulics(&d);
    rpt_draw_static(&d);
    rpt_draw_raceway(&d);
    rpt_draw_roller(&d);
    for (size_t c = 0; c < dc->n_cycles; c++) { /* the cycle of the duty profile first */
        size_t k = c == 0 ? sl_dutycycle_main_cycle(dc) : c <= sl_dutycycle_main_cycle(dc) ? c - 1 : c;
        char bm[160];
        snprintf(bm, sizeof bm, "Load spectrum — %s", dc->cycle[k].name);
        rpt_new_page(&d, c == 0 ? "Load spectrum" : bm, CAIRO_PDF_OUTLINE_ROOT);
        rpt_page_spectrum(&d, k);
    }
    rpt_page_collective(&d);
    rpt_draw_life(&d);
    rpt_draw_lubrication(&d);
    rpt_new_page(&d, "Assumptions and limits", CAIRO_PDF_OUTLINE_ROOT);
    rpt_page_assumptions(&d);
    rpt_new_page(&d, "Annex: method and sources", CAIRO_PDF_OUTLINE_ROOT);
    rpt_page_annex(&d);
    rpt_page_footer(&d);
    cairo_show_page(d.cr);

    if (d.status != SL_OK)
        sl_diag_set(diag, d.status, path, 0, "out of memory while drawing %s", d.failed);
    return sl_pdf_finish(d.cr, d.surface, &stream, d.status, &out, path, diag);
}
