/* SPDX-License-Identifier: Apache-2.0 */
/* report_sizing.c — the bearing-sizing pages of the report: the verdict with every check
 * (value, limit, utilisation bar, pass/fail, where it governs), the structural details, the
 * candidates, the notes and defaults; then the static limiting load diagram (every sample
 * of the duty's cycles as a point coloured by phase, the chosen bearing's limit, the worst
 * point marked) and the rolling figures per cycle.  Lays out results; computes nothing. */
#include "report_internal.h"

#define SL_REPORT_MAX_CASE_POINTS 64 /* the load cases of a duty (the schema allows 64) */

#include "lubrication.h"
#include "base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


static int has_verdict(const sl_report_t *in)
{
    return in->n_sizing > 0 || in->structure ? 1 : 0;
}

static int page_verdict(doc_t *d);

int rpt_verdict_pages(const sl_report_t *in)
{
    if (!has_verdict(in))
        return 0;
    /* the page laid out on a PDF surface that writes nothing: the same fonts and metrics */
    cairo_surface_t *sf = cairo_pdf_surface_create_for_stream(NULL, NULL, PAGE_W, PAGE_H);
    cairo_t *cr = cairo_create(sf);
    doc_t m = {.in = in, .surface = sf, .cr = cr, .measuring = 1};
    int pages = page_verdict(&m);
    cairo_destroy(cr);
    cairo_surface_destroy(sf);
    return pages;
}

/* room for h pt at y on the verdict pages, or the next page ("continued"): the y to draw at */
static double verdict_room(doc_t *d, double y, double h, int *pages)
{
    if (y + h <= PAGE_H - MARGIN || y <= MARGIN + 40.0) /* it fits, or a page could not hold it anyway */
        return y;
    (*pages)++;
    if (!d->measuring)
        rpt_new_page(d, "Verdict and checks (continued)", CAIRO_PDF_OUTLINE_ROOT);
    return rpt_heading(d, MARGIN, "Bearing sizing: verdict (continued)");
}

static double table_height(size_t rows)
{
    return (double)rows * ROW_H + 8.0;
}


/* the candidate whose checks are shown: the analysis decided it (sl_sizing_shown) */
static const sl_sizing_t *shown_candidate(const sl_report_t *in)
{
    return in->n_sizing > 0 && in->shown >= 0 ? &in->sizing[in->shown] : NULL;
}

/* a check that fails the verdict: not a cross-check, made, and not passed */
static int check_fails(const sl_check_t *k)
{
    return !k->pass && !k->cross_check && !k->not_verified;
}

/* the failing check of s that governs (the largest utilisation), or NULL */
static const sl_check_t *governing_failure(const sl_sizing_t *s)
{
    const sl_check_t *g = NULL;
    for (size_t k = 0; k < s->n_checks; k++)
        if (check_fails(&s->check[k]) && (!g || s->check[k].utilisation > g->utilisation ||
                                          (isnan(g->utilisation) && !isnan(s->check[k].utilisation))))
            g = &s->check[k];
    return g;
}

/* append "name utilisation (where)" of every failing check of checks to buf (markup) */
static size_t append_failures(char *buf, size_t size, const sl_check_t *checks, size_t n, const char *owner,
                              size_t count)
{
    for (size_t k = 0; k < n; k++) {
        const sl_check_t *c = &checks[k];
        if (!check_fails(c))
            continue;
        char nm[160], wh[200], u[32];
        rpt_escape(nm, sizeof nm, c->name);
        rpt_escape(wh, sizeof wh, c->where);
        if (isfinite(c->utilisation)) snprintf(u, sizeof u, " %.2f", c->utilisation);
        else u[0] = '\0';
        size_t l = strlen(buf);
        if (l + 1 < size)
            snprintf(buf + l, size - l, "%s%s%s%s%s%s%s", count ? "; " : "", owner, nm, u, wh[0] ? " (" : "", wh,
                     wh[0] ? ")" : "");
        count++;
    }
    return count;
}

size_t rpt_failing_checks(const sl_report_t *in, char *buf, size_t size)
{
    buf[0] = '\0';
    size_t count = 0;
    const sl_sizing_t *s = shown_candidate(in);
    if (s && in->chosen < 0) {
        char owner[120], nm[96];
        rpt_escape(nm, sizeof nm, s->bearing->name);
        snprintf(owner, sizeof owner, "%s: ", nm);
        count = append_failures(buf, size, s->check, s->n_checks, owner, count);
    }
    if (in->structure)
        count = append_failures(buf, size, in->structure->check, in->structure->n_checks, "", count);
    if (in->hydraulics)
        count = append_failures(buf, size, in->hydraulics->check, in->hydraulics->n_checks, "", count);
    return count;
}

static void format_value(char *buf, size_t size, double v, const char *unit)
{
    if (!isfinite(v)) { /* infinite: a life without rolling, a safety without load */
        snprintf(buf, size, "%s", strcmp(unit, "h") == 0 ? "no rolling" : unit[0] == '\0' ? "no load" : "none");
        return;
    }
    if (strcmp(unit, "N") == 0) { rpt_fmt_sig(buf, size, v * 1e-3, 4); strncat(buf, " kN", size - strlen(buf) - 1); return; }
    if (strcmp(unit, "h") == 0) { rpt_fmt_sig(buf, size, v, 4); strncat(buf, " h", size - strlen(buf) - 1); return; }
    if (strcmp(unit, "Pa") == 0) { rpt_fmt_sig(buf, size, v * 1e-6, 4); strncat(buf, " MPa", size - strlen(buf) - 1); return; }
    if (strcmp(unit, "m") == 0) { rpt_fmt_sig(buf, size, v * 1e3, 4); strncat(buf, " mm", size - strlen(buf) - 1); return; }
    rpt_fmt_sig(buf, size, v, 4);
}

/* a checks table with utilisation bars; returns the y below it */
static double checks_table(doc_t *d, double y, const sl_check_t *checks, size_t n)
{
    size_t rows = n + 1;
    const char **cells = calloc(rows * 6, sizeof *cells);
    char (*text)[200] = calloc(rows * 6, sizeof *text);
    if (!cells || !text) { free(cells); free(text); rpt_fail(d, "a table of checks"); return y; }
    const char *head[6] = {"check", "value", "limit", "utilisation", "", "governing"};
    for (int c = 0; c < 6; c++) cells[c] = head[c];
    double w[6] = {150.0, 58.0, 58.0, 80.0, 30.0, PAGE_W - 2 * MARGIN - 376.0};
    for (size_t r = 0; r < n; r++) {
        const sl_check_t *k = &checks[r];
        char (*row)[200] = &text[(r + 1) * 6];
        rpt_escape(row[0], 200, k->name); /* whole: the table sets a long name smaller (its identity) */
        format_value(row[1], 200, k->value, k->unit);
        format_value(row[2], 200, k->limit, k->unit);
        if (k->not_verified) { /* could not be made: no figures */
            snprintf(row[1], 200, "—");
            snprintf(row[2], 200, "—");
        }
        if (isfinite(k->utilisation)) snprintf(row[3], 200, "%.2f", k->utilisation);
        else snprintf(row[3], 200, "—");
        snprintf(row[4], 200, k->cross_check ? "<span foreground='#777777'>info</span>" /* outside the verdict */
                              : k->not_verified ? "<span foreground='#c0392b'><b>n/v</b></span>" /* not verified */
                              : k->pass ? "<span foreground='#1a7f37'><b>pass</b></span>"
                                        : "<span foreground='#c0392b'><b>FAIL</b></span>");
        rpt_escape_fit(d->cr, row[5], 200, k->not_verified ? k->basis : k->where, w[5] - 6.0, 7.5);
        for (int c = 0; c < 6; c++) cells[(r + 1) * 6 + c] = row[c];
    }
    sl_align_t a[6] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_LEFT, SL_ALIGN_LEFT};
    double y_end = rpt_table(d->cr, y, 6, w, a, cells, rows);
    /* the bars: in the utilisation column, left of the number; the mark is 1.0 */
    double x0 = MARGIN + w[0] + w[1] + w[2] + 4.0, bw = w[3] - 36.0;
    for (size_t r = 0; r < n; r++) {
        double u = checks[r].utilisation, by = y + (double)(r + 1) * ROW_H + 1.0;
        if (!isfinite(u)) continue;
        double len = fmin(u, 1.5) / 1.5 * bw;
        cairo_set_source_rgb(d->cr, u <= 1.0 ? 0.40 : 0.80, u <= 1.0 ? 0.70 : 0.25, u <= 1.0 ? 0.45 : 0.20);
        cairo_rectangle(d->cr, x0, by, len, 7.0);
        cairo_fill(d->cr);
        cairo_set_source_rgb(d->cr, 0.2, 0.2, 0.2);
        cairo_set_line_width(d->cr, 0.6);
        cairo_move_to(d->cr, x0 + bw / 1.5, by - 1.0);
        cairo_line_to(d->cr, x0 + bw / 1.5, by + 8.0);
        cairo_stroke(d->cr);
    }
    cairo_set_source_rgb(d->cr, 0, 0, 0);
    free(cells);
    free(text);
    return y_end;
}

/* the governing load combination of every check that has one: where it comes from, the signed
 * ring load, the factor applied and, for static checks, the reference load on the limit line */
static const char GOVERNING_CAPTION[] =
    "<b>Governing load combinations</b> (the ring load where each check is decided; "
    "F<sub>a</sub> signed, + pressing the ring down; the factor is the one the check applies; static "
    "checks: the reference load on the limit line without the factor)";

static double verdict_room(doc_t *d, double y, double h, int *pages);
static double table_height(size_t rows);

static double governing_table(doc_t *d, double y, const sl_check_t *checks, size_t n, int *pages)
{
    size_t rows = 1;
    for (size_t r = 0; r < n; r++)
        rows += checks[r].has_loads ? 1 : 0;
    if (rows == 1)
        return y;
    y = verdict_room(d, y, sl_text_height(d->cr, GOVERNING_CAPTION, 7.5, PAGE_W - 2 * MARGIN) + 2.0 +
                     table_height(rows), pages);
    const char **cells = calloc(rows * 7, sizeof *cells);
    char (*text)[200] = calloc(rows * 7, sizeof *text);
    if (!cells || !text) { free(cells); free(text); rpt_fail(d, "a table of governing loads"); return y; }
    const char *head[7] = {"check", "governing load", "F<sub>a</sub> kN", "F<sub>r</sub> kN", "M kN·m", "factor",
                           "reference F<sub>a</sub>′, M′"};
    for (int c = 0; c < 7; c++) cells[c] = head[c];
    double w[7] = {112.0, 106.0, 50.0, 46.0, 50.0, 32.0, PAGE_W - 2 * MARGIN - 396.0}; /* room for 5 digits */
    size_t i = 1;
    for (size_t r = 0; r < n; r++) {
        const sl_check_t *k = &checks[r];
        if (!k->has_loads)
            continue;
        char (*row)[200] = &text[i * 7];
        rpt_escape_fit(d->cr, row[0], 200, k->name, w[0] - 6.0, 7.5);
        rpt_escape_fit(d->cr, row[1], 200, k->source, w[1] - 6.0, 7.5);
        double tiny = 1e-9 * (fabs(k->fa) + fabs(k->fr) + fabs(k->m)); /* round-off of a pose shows as 0 */
        /* plain figures (no exponent), 4 significant digits: signed Fa, + presses the ring down */
        double fa = fabs(k->fa) < tiny ? 0.0 : k->fa * 1e-3;
        rpt_fmt_sig(row[2] + 1, 199, fa, 4);
        row[2][0] = '+';
        if (fa <= 0.0) /* the minus of the figure, or a bare 0 */
            memmove(row[2], row[2] + 1, strlen(row[2]));
        rpt_fmt_sig(row[3], 200, fabs(k->fr) < tiny ? 0.0 : k->fr * 1e-3, 4);
        rpt_fmt_sig(row[4], 200, fabs(k->m) < tiny ? 0.0 : k->m * 1e-3, 4);
        snprintf(row[5], 200, "%.3g", k->factor);
        if (isfinite(k->ref_fa) && isfinite(k->ref_m) && (k->ref_fa != 0.0 || k->ref_m != 0.0)) {
            char a[32], b[32];
            rpt_fmt_sig(a, sizeof a, k->ref_fa * 1e-3, 4);
            rpt_fmt_sig(b, sizeof b, k->ref_m * 1e-3, 4);
            snprintf(row[6], 200, "%s kN, %s kN·m", a, b);
        } else
            snprintf(row[6], 200, "—");
        for (int c = 0; c < 7; c++) cells[i * 7 + c] = row[c];
        i++;
    }
    sl_align_t a[7] = {SL_ALIGN_LEFT, SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT,
                       SL_ALIGN_LEFT};
    y += sl_text(d->cr, MARGIN, y, GOVERNING_CAPTION, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
    y = rpt_table(d->cr, y, 7, w, a, cells, rows);
    free(cells);
    free(text);
    return y;
}

/* the load spectra of the duty, which the table of the cycles does not itemise */
static double spectra_note(doc_t *d, double y)
{
    const sl_dutycycle_t *dc = d->in->dutycycle;
    char line[700];
    int n = 0;
    for (size_t u = 0; u < dc->duty.n_uses && n >= 0 && (size_t)n < sizeof line - 200; u++) {
        const sl_use_t *use = &dc->duty.use[u];
        if (use->cycle != (size_t)-1)
            continue;
        char name[96];
        rpt_escape(name, sizeof name, dc->spectrum[use->spectrum].name);
        n += snprintf(line + n, sizeof line - (size_t)n, "%s %s %.0f %% of the time", n ? ";" : "The duty's load "
                      "spectra are not itemised in this table:", name, 100.0 * use->share);
    }
    if (n <= 0)
        return y;
    snprintf(line + n, sizeof line - (size_t)n, " (their rows on page %d).", d->cases_page);
    return y + sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 4.0;
}

/* the life per working cycle and combined, as a table */
static double life_table(doc_t *d, double y, const sl_sizing_t *s)
{
    const sl_dutycycle_t *dc = d->in->dutycycle;
    if (s->n_cycles) {
        size_t rows = s->n_cycles + 2;
        const char **cells = calloc(rows * 6, sizeof *cells);
        char (*text)[64] = calloc(rows * 6, sizeof *text);
        if (cells && text) {
            const char *head[6] = {"working cycle", "share", "cycles/h", "rev/cycle", "P<sub>e</sub> kN",
                                   "L<sub>10h</sub> alone h"};
            for (int k = 0; k < 6; k++) cells[k] = head[k];
            size_t r = 1;
            for (size_t c = 0; c < s->n_cycles; c++) {
                double share = 0.0, cph = 0.0;
                for (size_t u = 0; u < dc->duty.n_uses; u++)
                    if (dc->duty.use[u].cycle == c) { share += dc->duty.use[u].share; cph = dc->duty.use[u].cycles_per_hour; }
                if (share == 0.0) continue;
                char (*row)[64] = &text[r * 6];
                rpt_escape(row[0], 64, dc->cycle[c].name);
                snprintf(row[1], 64, "%.0f %%", 100.0 * share);
                snprintf(row[2], 64, "%.0f", cph);
                snprintf(row[3], 64, "%.3f", s->cycle[c].revolutions);
                rpt_fmt_sig(row[4], 64, s->cycle[c].equivalent_load * 1e-3, 4);
                if (isfinite(s->cycle[c].l10_hours)) rpt_fmt_sig(row[5], 64, s->cycle[c].l10_hours, 4);
                else snprintf(row[5], 64, "no rolling");
                for (int k = 0; k < 6; k++) cells[r * 6 + k] = row[k];
                r++;
            }
            char (*row)[64] = &text[r * 6];
            snprintf(row[0], 64, "<b>duty (Miner)</b>");
            snprintf(row[1], 64, "100 %%");
            snprintf(row[3], 64, "%.1f rev/h", s->revolutions_per_hour);
            rpt_fmt_sig(row[4], 64, s->equivalent_load * 1e-3, 4);
            if (isfinite(s->l10_hours)) rpt_fmt_sig(row[5], 64, s->l10_hours, 4);
            else snprintf(row[5], 64, "no rolling");
            for (int k = 0; k < 6; k++) cells[r * 6 + k] = row[k];
            r++;
            char title[200], label[48];
            rpt_life_label(s->verdict_label, label, sizeof label);
            snprintf(title, sizeof title, "<b>Rating life per working cycle and combined</b> (L<sub>10h</sub>; the "
                     "verdict's life, %s, above)", label);
            y += sl_text(d->cr, MARGIN, y, title, 9.0, SL_ALIGN_LEFT, 0.0) + 3.0;
            double w[6] = {110, 50, 55, 70, 60, 80};
            sl_align_t a[6] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT};
            y = rpt_table(d->cr, y, 6, w, a, cells, r);
            y = spectra_note(d, y);
        } else {
            rpt_fail(d, "the table of the life per working cycle");
        }
        free(cells);
        free(text);
    }
    return y;
}

/* Lnm of every candidate against the target, as bars (the target at the mark) */
static double life_bars(doc_t *d, double y)
{
    const sl_report_t *in = d->in;
    double target = in->dutycycle->duty.target_hours, x0 = MARGIN + 90.0, w = PAGE_W - 2 * MARGIN - 170.0;
    char title[160];
    char label[48] = "";
    if (in->n_sizing)
        rpt_life_label(in->sizing[0].verdict_label, label, sizeof label);
    snprintf(title, sizeof title, "<b>The life of every candidate against the target life</b> (%s; bars to 3 × the "
             "target; the mark is the target)", label);
    y += sl_text(d->cr, MARGIN, y, title, 9.0, SL_ALIGN_LEFT, 0.0) + 4.0;
    for (size_t k = 0; k < in->n_sizing; k++) {
        const sl_sizing_t *s = &in->sizing[k];
        char name[96], value[64];
        rpt_escape(name, sizeof name, s->bearing->name);
        sl_text(d->cr, MARGIN, y, name, 7.5, SL_ALIGN_LEFT, 0.0);
        double r = isfinite(s->verdict_hours) ? s->verdict_hours / target : 3.0;
        double len = fmin(r, 3.0) / 3.0 * w;
        int ok = r >= 1.0;
        cairo_set_source_rgb(d->cr, ok ? 0.40 : 0.80, ok ? 0.70 : 0.25, ok ? 0.45 : 0.20);
        cairo_rectangle(d->cr, x0, y + 1.5, len, 8.0);
        cairo_fill(d->cr);
        cairo_set_source_rgb(d->cr, 0, 0, 0);
        if (isfinite(s->verdict_hours)) rpt_fmt_sig(value, sizeof value, s->verdict_hours, 4);
        else snprintf(value, sizeof value, "no rolling");
        strncat(value, isfinite(s->verdict_hours) ? " h" : "", sizeof value - strlen(value) - 1);
        sl_text(d->cr, x0 + w + 6.0, y, value, 7.5, SL_ALIGN_LEFT, 0.0);
        y += 12.0;
    }
    cairo_set_source_rgb(d->cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(d->cr, 0.8);
    cairo_move_to(d->cr, x0 + w / 3.0, y - 12.0 * (double)in->n_sizing - 2.0);
    cairo_line_to(d->cr, x0 + w / 3.0, y);
    cairo_stroke(d->cr);
    cairo_set_source_rgb(d->cr, 0, 0, 0);
    char t[64];
    snprintf(t, sizeof t, "target %.0f h", target);
    sl_text(d->cr, x0 + w / 3.0, y + 1.0, t, 7.0, SL_ALIGN_CENTER, 0.0);
    return y + 16.0;
}

/* the life the verdict takes, by the duty's life basis: Lnm with a_ISO (iso281), the rating
 * life with a1 alone, or the maker's service-life curve (its check's figure) */
static void life_sentence(const sl_dutycycle_t *dc, const sl_sizing_t *s, char *buf, size_t size)
{
    char lnm[32], label[48];
    rpt_fmt_hours(lnm, sizeof lnm, s->lnm_hours);
    rpt_life_label(s->rating_label, label, sizeof label); /* the analysis's name of the life */
    if (s->a_iso_in_life) {
        snprintf(buf, size, "%s = a<sub>1</sub> a<sub>ISO</sub> L<sub>10</sub> = %.3g × %.3g × L<sub>10</sub> = "
                 "<b>%s</b>", label, s->a1, s->a_iso, lnm);
        return;
    }
    int n = snprintf(buf, size, "rating life %s = a<sub>1</sub> L<sub>10</sub> = %.3g × L<sub>10</sub> = <b>%s</b> (no "
                     "a<sub>ISO</sub>: the makers' rating life)", label, s->a1, lnm);
    if (dc->duty.life_basis != SL_LIFE_SERVICE_CURVE || n < 0 || (size_t)n >= size)
        return;
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, SL_CHECK_SERVICE_LIFE) == 0) {
            rpt_fmt_hours(lnm, sizeof lnm, s->check[k].value);
            snprintf(buf + n, size - (size_t)n, "; the verdict's life by the maker's service-life curve: <b>%s</b>", lnm);
            return;
        }
}

/* the slew drive's torque collective of the candidate (sizing.h: computed in the sizing), the
 * levels in the ring's torque and the tangential force per pinion with their hours */
static double torque_table(doc_t *d, double y, const sl_sizing_t *s)
{
    const sl_bearing_t *b = s->bearing;
    char line[640];
    snprintf(line, sizeof line, "<b>Slew drive: torque collective</b> over the target life (%d pinion%s on the ring gear "
             "d<sub>0</sub> %.0f mm, F<sub>t</sub> = 2 T / (d<sub>0</sub> n); the maker's normal %.1f kN, maximum "
             "%.1f kN per pinion). Largest of the working duty %.1f kN; %.4g load cycles and %.4g h above the normal force "
             "(of %.4g h counted: the working cycles, and the spectra's rows at their friction torque).", b->gear_pinions,
             b->gear_pinions == 1 ? "" : "s", b->gear_diameter * 1e3, b->gear_ft_normal * 1e-3, b->gear_ft_maximum * 1e-3,
             s->gear_force_working * 1e-3, s->gear_cycles_above_normal, s->gear_hours_above_normal, s->gear_hours_total);
    y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 3.0;
    enum { COLS = 6, ROWS = SL_GEAR_LEVELS + 1 };
    const char *cells[ROWS * COLS];
    char text[ROWS * COLS][48];
    const char *head[COLS] = {"level", "T kN·m", "F<sub>t</sub> kN per pinion", "hours over the life", "share",
                              "against the maker's"};
    for (int c = 0; c < COLS; c++) cells[c] = head[c];
    for (size_t l = 0; l < SL_GEAR_LEVELS; l++) {
        char (*row)[48] = &text[(l + 1) * COLS];
        int top = !isfinite(s->gear_edge_force[l + 1]);
        snprintf(row[0], 48, "%zu", l + 1);
        if (top) {
            snprintf(row[1], 48, "&gt; %.1f", s->gear_edge_torque[l] * 1e-3);
            snprintf(row[2], 48, "&gt; %.1f", s->gear_edge_force[l] * 1e-3);
        } else {
            snprintf(row[1], 48, "%.1f – %.1f", s->gear_edge_torque[l] * 1e-3, s->gear_edge_torque[l + 1] * 1e-3);
            snprintf(row[2], 48, "%.1f – %.1f", s->gear_edge_force[l] * 1e-3, s->gear_edge_force[l + 1] * 1e-3);
        }
        rpt_fmt_sig(row[3], 48, s->gear_hours[l], 4);
        snprintf(row[4], 48, "%.3f", s->gear_hours_total > 0.0 ? s->gear_hours[l] / s->gear_hours_total : 0.0);
        snprintf(row[5], 48, "%s", top ? "above the maximum" : l >= SL_GEAR_LEVEL_NORMAL ? "above normal" : "normal");
        for (int c = 0; c < COLS; c++) cells[(l + 1) * COLS + c] = row[c];
    }
    double w[COLS] = {40, 90, 110, 95, 50, PAGE_W - 2 * MARGIN - 385};
    sl_align_t a[COLS] = {SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_LEFT};
    return rpt_table(d->cr, y, COLS, w, a, cells, ROWS);
}

static void page_life(doc_t *d)
{
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_sizing_t *s = shown_candidate(in);
    double y = rpt_heading(d, MARGIN, "Life");
    char line[1200], name[96];
    rpt_escape(name, sizeof name, s->bearing->name);
    char life[400], l10[32];
    life_sentence(dc, s, life, sizeof life);
    rpt_fmt_hours(l10, sizeof l10, s->l10_hours);
    snprintf(line, sizeof line, "Bearing <b>%s</b>: L<sub>10h</sub> = %s, %s against the target of %.0f h (reliability "
             "%.4g %%). Oscillations of the slewing ring converted to revolutions by %s; %.1f revolutions and %.1f "
             "oscillations per operating hour, mean oscillation %.1f°.", name, l10, life,
             dc->duty.target_hours, dc->duty.reliability,
             !dc->duty.dg03_oscillations ? "the kinematic rule (θ/180° per oscillation)"
             : s->dg03_capped ? "the kinematic rule: the NREL DG03 option is capped at the rotating life from θ<sub>e</sub> = 180°"
                              : "the NREL DG03 capacity correction (option)",
             s->revolutions_per_hour, s->oscillations_per_hour, s->mean_oscillation * 180.0 / SL_PI);
    y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 8.0;
    y = life_table(d, y, s);
    y = life_bars(d, y + 4.0);
    /* bolts and structural details */
    sl_check_t *rest = malloc((s->n_checks ? s->n_checks : 1) * sizeof *rest);
    size_t n = 0;
    if (!rest)
        rpt_fail(d, "the table of the fixing bolts");
    for (size_t k = 0; rest && k < s->n_checks; k++)
        if (strncmp(s->check[k].id, SL_CHECK_BOLT_PREFIX, strlen(SL_CHECK_BOLT_PREFIX)) == 0) /* the kinds of bolt check (sizing.h SL_CHECK_BOLT_*) */
            rest[n++] = s->check[k];
    if (n) {
        y += sl_text(d->cr, MARGIN, y, "<b>Fixing bolts</b>", 9.0, SL_ALIGN_LEFT, 0.0) + 3.0;
        y = checks_table(d, y, rest, n);
    }
    free(rest);
    if (in->structure && in->structure->n_checks) {
        y += sl_text(d->cr, MARGIN, y, "<b>Structural damage of the ring</b>", 9.0, SL_ALIGN_LEFT, 0.0) + 3.0;
        y = checks_table(d, y, in->structure->check, in->structure->n_checks);
    }
    if (s->has_gear_collective)
        y = torque_table(d, y + 6.0, s);
    (void)y;
}

void rpt_draw_life(doc_t *d)
{
    if (d->in->n_sizing == 0)
        return;
    rpt_new_page(d, "Life", CAIRO_PDF_OUTLINE_ROOT);
    page_life(d);
}

/* the bolts' figure of a candidate: its most loaded bolt against the permissible force, or
 * without one (bolts checked by VDI 2230 alone) the largest utilisation of its bolt checks;
 * with both rings bolted the largest utilisation of either circle's bolt checks; NaN without bolts */
static double bolt_utilisation(const sl_sizing_t *s)
{
    if (!s->bearing->has_bolts)
        return NAN;
    if (s->bearing->bolt_limit > 0.0 && !s->bearing->bolts2.present)
        return s->bolt_force_max / s->bearing->bolt_limit;
    double u = NAN;
    for (size_t k = 0; k < s->n_checks; k++)
        if (strncmp(s->check[k].id, SL_CHECK_BOLT_PREFIX, strlen(SL_CHECK_BOLT_PREFIX)) == 0 && isfinite(s->check[k].utilisation))
            u = isnan(u) ? s->check[k].utilisation : fmax(u, s->check[k].utilisation);
    return u;
}

static double candidates_table(doc_t *d, double y)
{
    const sl_report_t *in = d->in;
    size_t rows = in->n_sizing + 1;
    const char **cells = calloc(rows * 8, sizeof *cells);
    char (*text)[64] = calloc(rows * 8, sizeof *text);
    if (!cells || !text) { free(cells); free(text); rpt_fail(d, "the table of the candidates"); return y; }
    const char *head[8] = {"bearing", "D<sub>pw</sub> mm", "C<sub>a</sub> kN", "C<sub>0a</sub> kN",
                           "s<sub>0</sub> min / req.", "life h", "bolts", "verdict"};
    for (int c = 0; c < 8; c++) cells[c] = head[c];
    double w[8] = {76, 44, 46, 48, 62, 52, 34, PAGE_W - 2 * MARGIN - 362}; /* s0 min / req.; the verdict: its failing check */
    for (size_t k = 0; k < in->n_sizing; k++) {
        const sl_sizing_t *s = &in->sizing[k];
        char (*row)[64] = &text[(k + 1) * 8];
        rpt_escape(row[0], 64, s->bearing->name);
        snprintf(row[1], 64, "%.0f", s->bearing->pitch_diameter * 1e3);
        rpt_fmt_sig(row[2], 64, s->ratings.ca * 1e-3, 4);
        rpt_fmt_sig(row[3], 64, s->ratings.c0a * 1e-3, 4);
        if (!s->static_min_id[0]) { /* no static check in the verdict (a distribution left out) */
            snprintf(row[4], 64, "—");
        } else {
            rpt_fmt_or(row[4], 64, s->static_min, 3, "no load");
            size_t o = strlen(row[4]);
            snprintf(row[4] + o, 64 - o, " / %.3g", s->static_min_required); /* its own fs or fstat */
        }
        rpt_fmt_or(row[5], 64, s->verdict_hours, 4, "no rolling");
        double bolts = bolt_utilisation(s);
        if (isfinite(bolts)) snprintf(row[6], 64, "%.2f", bolts);
        else snprintf(row[6], 64, "—");
        const sl_check_t *gf = s->outside_rule || s->pass ? NULL : governing_failure(s);
        if (gf) { /* the governing failing check: its name cut to the cell, and its utilisation */
            char u[12], nm[44], plain[112]; /* "fail: " + nm + u fit the cell's 64 bytes */
            snprintf(u, sizeof u, isfinite(gf->utilisation) ? " %.2f" : "", gf->utilisation);
            snprintf(plain, sizeof plain, "%s", gf->name);
            char *paren = strstr(plain, " (");
            if (paren && paren != plain) /* "raceway truncation (ellipse / edge)": the check, not its gloss */
                *paren = '\0';
            rpt_escape_fit(d->cr, nm, sizeof nm, plain, w[7] - 8.0 - sl_text_width(d->cr, "fail: ", 7.5) -
                           sl_text_width(d->cr, u, 7.5), 7.5);
            snprintf(row[7], 64, "fail: %s%s", nm, u);
        } else {
            snprintf(row[7], 64, "%s%s", s->outside_rule || (s->pass && s->n_not_verified) ? "not verified"
                                         : s->pass ? "pass" : "fail",
                     (int)k == in->chosen ? " ◀ chosen" : "");
        }
        for (int c = 0; c < 8; c++) cells[(k + 1) * 8 + c] = row[c];
    }
    sl_align_t a[8] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT,
                       SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_LEFT};
    y = rpt_table(d->cr, y, 8, w, a, cells, rows);
    y += sl_text(d->cr, MARGIN, y + 1.0, "s<sub>0</sub> min / req.: the smallest static safety of the static checks "
                 "in the verdict (the duty's, each load case's, or the load distribution's) / the safety that check "
                 "requires (f<sub>s</sub> or the case's f<sub>stat</sub>).", 7.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
    free(cells);
    free(text);
    return y;
}

/* a note, flowed onto the next page when it would run into the footer */
static double bullet(doc_t *d, double y, const char *text, int *pages)
{
    char esc[2000], line[2020];
    rpt_escape(esc, sizeof esc, text);
    snprintf(line, sizeof line, "• %s", esc);
    y = verdict_room(d, y, sl_text_height(d->cr, line, 7.5, PAGE_W - 2 * MARGIN), pages);
    return y + sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 1.5;
}

/* why a bolt endurance check (VDI 2230 R9, either circle) of candidate s is 0, from the run's own
 * figures: no working cycle in the duty (the spectra give no bolt load history), or, on Miner's
 * original rule, every stress amplitude of the bolt load's rainflow spectrum at or below the
 * endurance limit sigma_ASV (bolt.h SL_BOLT_MINER_ORIGINAL: no damage below it); "" otherwise */
static void endurance_zero_note(const sl_sizing_t *s, const sl_check_t *k, char *buf, size_t size)
{
    buf[0] = '\0';
    if (strncmp(k->id, SL_CHECK_BOLT_ENDURANCE, strlen(SL_CHECK_BOLT_ENDURANCE)) != 0 || k->not_verified ||
        k->value != 0.0)
        return;
    int second = strcmp(k->id, SL_CHECK_BOLT_ENDURANCE) != 0;
    const sl_bolt_joint_t *j = second ? &s->bearing->bolts2.vdi : &s->bearing->vdi;
    const sl_bolt_result_t *r = second ? &s->bolt2 : &s->bolt;
    size_t in_duty = 0;
    for (size_t c = 0; c < s->n_cycles; c++)
        in_duty += s->cycle[c].in_duty != 0;
    if (in_duty == 0)
        snprintf(buf, size, "%s 0: no working cycle in the duty, so no bolt load history to count (the spectra "
                 "give none)", k->name);
    else if (j->miner == SL_BOLT_MINER_ORIGINAL)
        snprintf(buf, size, "%s 0: every stress amplitude of the bolt load's rainflow spectrum is at or below the "
                 "endurance limit σ_ASV = %.1f MPa, below which VDI 2230 R9 with Palmgren-Miner's original rule "
                 "counts no damage", k->name, r->sigma_as * 1e-6);
    else /* Haibach's slope below the knee: every amplitude counts, so none was counted */
        snprintf(buf, size, "%s 0: the bolt load's rainflow spectrum holds no stress cycle (the bolt load is "
                 "constant over the cycles)", k->name);
}

/* the verdict and its notes; returns the pages they take */
static int page_verdict(doc_t *d)
{
    int pages = 1;
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_sizing_t *s = shown_candidate(in);
    double y = rpt_heading(d, MARGIN, "Bearing sizing: verdict");
    char line[600], name[96];
    /* the run's verdict is the analysis' (in->verdict); the counts only say why */
    int verdict_nv = strcmp(in->verdict, "not verified") == 0, structure_ok = strcmp(in->verdict, "fail") != 0;
    size_t cyl_nv = in->others_not_verified; /* the run's other checks: never a pass */
    if (s) {
        rpt_escape(name, sizeof name, s->bearing->name);
        if (in->chosen >= 0 && verdict_nv && s->n_not_verified == 0)
            snprintf(line, sizeof line, "<span foreground='#c0392b'><b>NOT VERIFIED</b></span>: bearing <b>%s</b>, %s, "
                     "D<sub>pw</sub> %.0f mm, passes every bearing check; %zu other check%s of the run could not be "
                     "made for lack of data (n/v below). Ratings: %s.", name,
                     sl_bearing_type_name(s->bearing->type), s->bearing->pitch_diameter * 1e3, cyl_nv,
                     cyl_nv == 1 ? "" : "s", s->ratings.basis);
        else if (in->chosen >= 0 && verdict_nv)
            snprintf(line, sizeof line, "<span foreground='#c0392b'><b>NOT VERIFIED</b></span>: bearing <b>%s</b>, %s, "
                     "D<sub>pw</sub> %.0f mm, passes every check that could be made; %zu could not be made for lack of "
                     "data (n/v below: the data the maker must supply), and no candidate with the data for every "
                     "check passes.", name, sl_bearing_type_name(s->bearing->type), s->bearing->pitch_diameter * 1e3,
                     s->n_not_verified);
        else if (in->chosen >= 0)
            snprintf(line, sizeof line, "<span foreground='%s'><b>%s</b></span>: bearing <b>%s</b>, %s, D<sub>pw</sub> %.0f mm, "
                     "passes every check%s. Ratings: %s.", structure_ok ? "#1a7f37" : "#c0392b",
                     structure_ok ? "PASS" : "FAIL", name, sl_bearing_type_name(s->bearing->type),
                     s->bearing->pitch_diameter * 1e3, structure_ok ? ""
                     : s->n_not_verified ? " of the bearing that could be made (n/v below), but another check of the run fails"
                     : " of the bearing, but another check of the run fails",
                     s->ratings.basis);
        else
            snprintf(line, sizeof line, "<span foreground='#c0392b'><b>FAIL</b></span>: no candidate passes every "
                     "check; shown: <b>%s</b>, the closest to passing (the smallest largest utilisation of its "
                     "checks; every page, table and file of this run shows the same candidate).", name);
    } else {
        snprintf(line, sizeof line, "<b>%s</b>: structural details only (no bearing to size).",
                 !structure_ok ? "FAIL" : verdict_nv ? "NOT VERIFIED" : "PASS");
    }
    y += sl_text(d->cr, MARGIN, y, line, 9.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;
    char fails[3000];
    if (rpt_failing_checks(in, fails + 200, sizeof fails - 200) > 0) { /* every failing check of the run, named */
        char head[] = "<span foreground='#c0392b'><b>Failing checks</b></span>: ";
        size_t hl = strlen(head), fl = strlen(fails + 200);
        memmove(fails + hl, fails + 200, fl + 1);
        memcpy(fails, head, hl);
        strncat(fails, ".", sizeof fails - strlen(fails) - 1);
        y += sl_text(d->cr, MARGIN, y, fails, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;
    }
    snprintf(line, sizeof line, "Duty: %.0f h a year, target life %.0f operating hours, reliability %.4g %%, "
             "static application factor %.2f.", dc->duty.hours_per_year, dc->duty.target_hours,
             dc->duty.reliability, dc->duty.application_factor);
    y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;
    if (s) {
        y = checks_table(d, y, s->check, s->n_checks);
        y = governing_table(d, y + 4.0, s->check, s->n_checks, &pages);
    }
    if (in->structure && in->structure->n_checks) {
        y = verdict_room(d, y, 15.0 + table_height(in->structure->n_checks + 1), &pages);
        y += sl_text(d->cr, MARGIN, y, "<b>Structural details of the ring</b>", 9.0, SL_ALIGN_LEFT, 0.0) + 3.0;
        y = checks_table(d, y, in->structure->check, in->structure->n_checks);
    }
    if (in->hydraulics && in->hydraulics->n_checks) {
        y = verdict_room(d, y, 15.0 + table_height(in->hydraulics->n_checks + 1), &pages);
        y += sl_text(d->cr, MARGIN, y, "<b>Hydraulic cylinders</b> (peak pressure over every cycle against the relief "
                     "pressure; page \"Hydraulic cylinders\")", 9.0, SL_ALIGN_LEFT, 0.0) + 3.0;
        y = checks_table(d, y, in->hydraulics->check, in->hydraulics->n_checks);
    }
    if (in->n_sizing) {
        y = verdict_room(d, y + 2.0, 20.0 + table_height(in->n_sizing + 1), &pages);
        y = rpt_heading(d, y, "Candidates");
        y = candidates_table(d, y);
    }
    y = verdict_room(d, y + 2.0, 20.0 + 3 * 10.0, &pages); /* the heading with a few lines of notes */
    y = rpt_heading(d, y, "Notes and defaults used");
    for (size_t k = 0; s && k < s->n_notes; k++)
        y = bullet(d, y, s->note[k], &pages);
    for (size_t k = 0; s && k < s->n_checks; k++) {
        char why[384];
        endurance_zero_note(s, &s->check[k], why, sizeof why);
        if (why[0])
            y = bullet(d, y, why, &pages);
    }
    for (size_t k = 0; k < dc->n_defaults; k++) {
        char text[220];
        snprintf(text, sizeof text, "default: %s", dc->defaults[k]);
        y = bullet(d, y, text, &pages);
    }
    y = bullet(d, y, "not checked: the gear's tooth root and flank (only its tangential force against the maker's normal "
                     "and maximum, with <gear>), the FE "
                     "of the ring and its companion structure, the load distribution of ISO/TS 16281 in the verdict "
                     "(where no <raceway> is given); static loads are the cycles', the spectra's "
                     "and the load cases' (a test or overload case only where a <load-case> gives it)", &pages);
    (void)y;
    return pages;
}

static void page_static(doc_t *d)
{
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_sizing_t *s = shown_candidate(in);
    double y = rpt_heading(d, MARGIN, "Static check and rolling");
    /* as the makers draw it: F_a horizontal, M vertical */
    sl_plot_t *p = sl_plot_new("Static limiting load diagram: every sample of the duty's cycles",
                               "axial force F<sub>a</sub>, kN", "tilting moment M, kN·m");
    if (!p) {
        rpt_fail(d, "the static limiting load diagram");
        return;
    }
    /* one point series per phase while they fit beside the other six series (each its own colour),
     * else one per cycle, else one for every sample: every point is drawn, none dropped */
    double curve_m[SL_BEARING_MAX_CURVE], curve_fa[SL_BEARING_MAX_CURVE];
    double worst_m = 0.0, worst_fa = 0.0, ray_m[2] = {0.0, 0.0}, ray_fa[2] = {0.0, 0.0};
    double case_m[SL_REPORT_MAX_CASE_POINTS], case_fa[SL_REPORT_MAX_CASE_POINTS];
    double raceway_lines[4][SL_RACEWAY_PASS_LIMIT_POINTS];
    const size_t room = SL_PLOT_MAX_SERIES - 6;
    size_t n_series = 0, n_cases = 0, n_phases = 0;
    for (size_t c = 0; c < dc->n_cycles; c++)
        n_phases += dc->cycle[c].n_phases;
    enum { BY_PHASE, BY_CYCLE, ALL } group = n_phases <= room ? BY_PHASE : dc->n_cycles <= room ? BY_CYCLE : ALL;
    size_t n_groups = group == BY_PHASE ? n_phases : group == BY_CYCLE ? dc->n_cycles : 1;
    double **px = calloc(n_groups + 1, sizeof *px), **py = calloc(n_groups + 1, sizeof *py);
    size_t *np = calloc(n_groups + 1, sizeof *np);
    if (!px || !py || !np)
        rpt_fail(d, "the static limiting load diagram");
    for (size_t c = 0; px && py && np && c < dc->n_cycles; c++) {
        const sl_cycle_result_t *h = &in->cycle[c];
        size_t per_phase = 2 * h->n_buckets + 1;
        for (size_t ph = 0; ph < dc->cycle[c].n_phases; ph++) {
            size_t g = group == BY_PHASE ? n_series : group == BY_CYCLE ? c : 0;
            if (!px[g]) { /* the group's buffers: room for all its phases' points */
                size_t cap = per_phase; /* a cycle's phases hold 2 n_buckets points together */
                if (group == ALL)
                    for (size_t c2 = cap = 0; c2 < dc->n_cycles; c2++)
                        cap += 2 * in->cycle[c2].n_buckets + 1;
                px[g] = malloc(cap * sizeof **px);
                py[g] = malloc(cap * sizeof **py);
                if (!px[g] || !py[g]) {
                    rpt_fail(d, "the static limiting load diagram");
                    c = dc->n_cycles; /* stop: what is allocated is freed below */
                    break;
                }
                n_series++;
            }
            np[g] += sl_cycle_result_static_points(h, ph, px[g] + np[g], py[g] + np[g]);
        }
    }
    for (size_t g = 0; px && py && np && g < n_series; g++) {
        char label[160] = "every sample of the duty's cycles";
        if (group == BY_CYCLE)
            snprintf(label, sizeof label, "%s", dc->cycle[g].name);
        else if (group == BY_PHASE) /* the g-th phase over the cycles */
            for (size_t c = 0, k = 0; c < dc->n_cycles; c++)
                for (size_t ph = 0; ph < dc->cycle[c].n_phases; ph++, k++)
                    if (k == g)
                        snprintf(label, sizeof label, "%s%s%s", dc->n_cycles > 1 ? dc->cycle[c].name : "",
                                 dc->n_cycles > 1 ? ": " : "", dc->cycle[c].phase[ph].name);
        sl_plot_add_points(p, py[g], px[g], np[g], 1e-3, 1e-3, label); /* (F_a, M) */
    }
    if (s) {
        /* kN along F_a (line series are not x-scaled), F_a increasing */
        rpt_line_by_x(s->limit_fa, s->limit_m, s->n_limit, 1e-3, curve_fa, curve_m);
        char lim[200];
        snprintf(lim, sizeof lim, "%s / f<sub>s</sub> (f<sub>s</sub> = %.3g)%s", s->static_on_curve ? "maker's curve"
                 : "C<sub>0a</sub>", dc->duty.application_factor, s->static_on_curve ? ""
                 : ", generic P<sub>0</sub> at F<sub>r</sub> = 0");
        sl_plot_add_series(p, curve_fa, curve_m, s->n_limit, 1e-3, lim);
        rpt_raceway_static_lines(p, s, raceway_lines); /* the distribution's lines, with <raceway> */
        sl_plot_include_x(p, 0.0);
        sl_plot_include_y(p, 0.0);
        for (size_t k = 0; k < s->n_limit; k++) { /* the whole limit line, both intercepts on the plot */
            sl_plot_include_x(p, curve_fa[k]);
            sl_plot_include_y(p, curve_m[k] * 1e-3);
        }
        /* the load cases at their ring loads (|Fa|, M), as given or as the kernel made them */
        for (size_t k = 0; k < s->n_checks && n_cases < SL_REPORT_MAX_CASE_POINTS; k++)
            if (strcmp(s->check[k].id, SL_CHECK_LOADCASE_STATIC) == 0 && s->check[k].has_loads) {
                case_m[n_cases] = s->check[k].m;
                case_fa[n_cases++] = fabs(s->check[k].fa);
            }
        if (n_cases)
            sl_plot_add_points(p, case_fa, case_m, n_cases, 1e-3, 1e-3, "load cases");
        const sl_check_t *gov = s->n_checks ? &s->check[0] : NULL; /* the static check */
        if (gov && strcmp(gov->id, SL_CHECK_STATIC_SAFETY) == 0 && gov->has_ray) {
            worst_m = gov->ref_m; /* the governing load's reference point (Fr in it by the rule) */
            worst_fa = gov->ref_fa;
            ray_m[1] = gov->ray_m; /* its ray from the origin to the limit line */
            ray_fa[1] = gov->ray_fa * 1e-3; /* kN along F_a, from 0 */
            if (ray_fa[1] < 0.0) { /* x increasing */
                ray_fa[0] = ray_fa[1];
                ray_fa[1] = 0.0;
                ray_m[0] = ray_m[1];
                ray_m[1] = 0.0;
            }
            sl_plot_add_series(p, ray_fa, ray_m, 2, 1e-3, "ray of the governing reference load");
            sl_plot_add_points(p, &worst_fa, &worst_m, 1, 1e-3, 1e-3, "governing reference load");
        }
    }
    rpt_plot_status(d, sl_plot_draw(p, d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, 330.0),
                    "the static limiting load diagram");
    sl_plot_free(p);
    for (size_t k = 0; px && py && k <= n_groups; k++) { free(px[k]); free(py[k]); }
    free(px);
    free(py);
    free(np);
    y += 340.0;
    char line[800], name[96];
    if (s) {
        rpt_escape(name, sizeof name, s->bearing->name);
        char s0[32];
        if (isfinite(s->static_safety)) snprintf(s0, sizeof s0, "%.3g", s->static_safety);
        else snprintf(s0, sizeof s0, "none (no load)");
        const sl_check_t *rp = NULL, *rt = NULL; /* with a raceway: the checks that decide */
        for (size_t k = 0; k < s->n_checks; k++) {
            if (strcmp(s->check[k].id, SL_CHECK_RACEWAY_PRESSURE) == 0) rp = &s->check[k];
            if (strcmp(s->check[k].id, SL_CHECK_RACEWAY_TRUNCATION) == 0 && !s->check[k].not_verified) rt = &s->check[k];
        }
        char decides[240] = "", sr[32] = "";
        if (rp && isfinite(rp->value)) snprintf(sr, sizeof sr, "%.3g", rp->value);
        else if (rp) snprintf(sr, sizeof sr, "none (no contact loaded)");
        if (rp && rt)
            snprintf(decides, sizeof decides, " The verdict is the load distribution's, at f<sub>s</sub> × load: safety "
                     "on the load %s (required %.2f), the ellipse's reach %.3g of the raceway edge (at most 1).", sr,
                     rp->limit, rt->value);
        else if (rp)
            snprintf(decides, sizeof decides, " The verdict is the load distribution's, at f<sub>s</sub> × load: safety "
                     "on the load %s (required %.2f).", sr, rp->limit);
        snprintf(line, sizeof line, "Limit line of <b>%s</b>. Minimum static safety %s (required %.2f) %s%s.%s",
                 name, s0, dc->duty.application_factor,
                 s->static_on_curve ? "along the load ray to the maker's curve" : "with the generic P<sub>0</sub>, "
                 "F<sub>r</sub> included (the line is drawn at F<sub>r</sub> = 0)", rp ? ", a cross-check" : "", decides);
        y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 8.0;
        y = rpt_heading(d, y, "Rolling of the slewing ring per cycle");
        size_t rows = dc->n_cycles + 1;
        const char **cells = calloc(rows * 6, sizeof *cells);
        char (*text)[64] = calloc(rows * 6, sizeof *text);
        if (cells && text) {
            const char *head[6] = {"cycle", "rolling angle °", "revolutions", "P<sub>e</sub> kN",
                                   "oscillations", "below θ<sub>crit</sub>"};
            for (int c = 0; c < 6; c++) cells[c] = head[c];
            for (size_t c = 0; c < dc->n_cycles; c++) {
                const sl_cycle_sizing_t *cs = &s->cycle[c];
                char (*row)[64] = &text[(c + 1) * 6];
                rpt_escape(row[0], 64, dc->cycle[c].name);
                snprintf(row[1], 64, "%.1f", cs->rolling_angle * 180.0 / SL_PI);
                snprintf(row[2], 64, "%.3f", cs->revolutions);
                rpt_fmt_sig(row[3], 64, cs->equivalent_load * 1e-3, 4);
                snprintf(row[4], 64, "%.1f", cs->oscillations);
                snprintf(row[5], 64, "%.1f", cs->small_oscillations);
                for (int k = 0; k < 6; k++) cells[(c + 1) * 6 + k] = row[k];
            }
            double w[6] = {110, 80, 70, 70, 70, 80};
            sl_align_t a[6] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT};
            y = rpt_table(d->cr, y, 6, w, a, cells, rows);
        } else {
            rpt_fail(d, "the table of the rolling per cycle");
        }
        free(cells);
        free(text);
        char crit[48] = "unknown (no geometry)";
        if (s->critical_angle > 0.0)
            snprintf(crit, sizeof crit, "%.2f°", s->critical_angle * 180.0 / SL_PI);
        snprintf(line, sizeof line, "P<sub>e</sub> = (∫P<sup>p</sup>|dθ| / ∫|dθ|)<sup>1/p</sup> with the NREL DG03 load "
                 "P = 0.75 F<sub>r</sub> + |F<sub>a</sub>| + 2M/D<sub>pw</sub>, p = %s; revolutions = ∫|dθ|/2π "
                 "(kinematic rule: an oscillation of range θ is θ/180° revolutions); oscillations: rainflow of q<sub>1</sub>, "
                 "residue closed as a repeated history; θ<sub>crit</sub> = 4π/(Z(1−γ)) = %s [U]: %.4g oscillations per "
                 "hour below it, %.4g periodic full rotations per hour (%s).",
                 s->ratings.ball ? "3" : "10/3", crit,
                 s->small_oscillations_per_hour, s->full_rotations_per_hour,
                 s->full_rotations_per_hour > 0.0 ? "they spread the grease again: the oscillations below it pass"
                                                  : "none: the check of the small oscillations fails on any below it");
        y += sl_text(d->cr, MARGIN, y, line, 7.5, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN);
    }
    (void)y;
}

static void film_plots(doc_t *d, size_t c, double y);

static void page_lubrication(doc_t *d)
{
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_lubricant_t *l = &dc->lubricant;
    const sl_sizing_t *s = shown_candidate(in);
    const sl_lube_sizing_t *lu = &s->lube;
    char line[2400], name[96], bname[96], regime[160], relub[300];
    double y = rpt_heading(d, MARGIN, "Lubrication");
    rpt_escape(regime, sizeof regime, sl_lube_regime(lu->kappa));
    rpt_escape(relub, sizeof relub, lu->relubrication_basis);
    rpt_escape(name, sizeof name, l->name);
    rpt_escape(bname, sizeof bname, s->bearing->name);
    char film[700];
    int ball = sl_bearing_is_ball(s->bearing->type);
    if (lu->has_film) /* the element load of sizing_life.c: DG03 App. B's closed form, the largest while turning */
        snprintf(film, sizeof film, "Film of the most loaded %s (Q = %.1f kN: NREL DG03 App. B's closed form "
                 "2F<sub>r</sub>/(Z cos α) + F<sub>a</sub>/(Z sin α) + 4M/(D<sub>pw</sub> Z sin α), its largest "
                 "while the ring turns%s) at that speed: h<sub>min</sub> = %.3g µm, Λ = %.2f (%s).",
                 ball ? "ball" : "roller", lu->ball_load * 1e-3,
                 s->raceway || s->roller ? "; the load distribution's Q<sub>max</sub> on its page is another figure, "
                 "at f<sub>s</sub> × its governing load" : "", lu->h_min * 1e6, lu->lambda_min,
                 ball ? "Hamrock–Dowson" : "Dowson–Toyoda, central film");
    else
        snprintf(film, sizeof film, "Film h<sub>min</sub> and Λ: not computed (%s).", s->bearing->has_geometry
                 ? "the ring does not turn in the duty" : "the bearing's geometry is not given");
    char a_iso_use[400]; /* whether a_ISO enters the life: the one sentence for it (report_back.c) */
    rpt_a_iso_use(in, s, a_iso_use, sizeof a_iso_use);
    char nu1[64]; /* nu1 = 45000 n^-0.83 dm^-0.5 (ISO 281) grows without bound as n -> 0 */
    if (isfinite(lu->nu1))
        snprintf(nu1, sizeof nu1, "= %.4g mm²/s (ISO 281)", lu->nu1);
    else
        snprintf(nu1, sizeof nu1, "(ISO 281) is unbounded (no rolling)");
    char divisor[24] = "P"; /* the thrust form's divisor the analysis applied (ISO 281: 3 ball, 2.5 roller) */
    if (lu->x_divisor != 1.0)
        snprintf(divisor, sizeof divisor, "(%.2g P)", lu->x_divisor);
    snprintf(line, sizeof line, "%s <b>%s</b> (base oil ν<sub>40</sub> %.4g, ν<sub>100</sub> %.4g mm²/s%s) at %.4g °C "
             "in bearing <b>%s</b>: ν = %.4g mm²/s; the ring turns at n = %.3g r/min on average while slewing, so "
             "ν<sub>1</sub> %s and <b>κ = %.3g</b>: %s. e<sub>C</sub> = %.3g, x = e<sub>C</sub>C<sub>u</sub>/%s = %.3g, "
             "a<sub>ISO</sub>(κ) = %.3g; %s. %s Relubrication every <b>%.0f h</b>: %s.",
             l->grease ? "Grease" : "Oil", name, l->nu40, l->nu100, "", l->temperature, bname,
             lu->nu, lu->n_effective, nu1, lu->kappa, regime, lu->ec,
             divisor, lu->x, lu->a_iso_at_kappa, a_iso_use, film, lu->relubrication_hours,
             relub);
    y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 2.0;
    if (lu->grease_per_interval > 0.0)
        snprintf(line, sizeof line, "Grease per relubrication: %.0f cm³ (%.0f %% of the free volume of %.0f cm³).",
                 lu->grease_per_interval * 1e6, 100.0 * l->refill_fraction, s->bearing->free_volume * 1e6);
    else
        snprintf(line, sizeof line, "Grease per relubrication: not computed (give the bearing's free-volume).");
    y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;

    /* nu(T) with the operating point */
    double pt = l->temperature, pnu = lu->nu;
    double half = (PAGE_W - 2 * MARGIN) / 2.0;
    sl_plot_t *p = sl_plot_new("Viscosity against temperature (ASTM D341)", "temperature, °C", "ν, mm²/s");
    if (p) {
        sl_plot_add_series(p, lu->curve_t, lu->curve_nu, SL_LUBE_CURVE_T, 1.0, "base oil");
        sl_plot_add_points(p, &pt, &pnu, 1, 1.0, 1.0, "operating point");
        rpt_plot_status(d, sl_plot_draw(p, d->cr, MARGIN - 10.0, y, half + 5.0, 180.0), "the viscosity plot");
        sl_plot_free(p);
    } else {
        rpt_fail(d, "the viscosity plot");
    }
    /* a_ISO against kappa for several x, and the operating point */
    double a[SL_LUBE_CURVE_X][SL_LUBE_CURVE_KAPPA], pk = lu->kappa_clamped, pa = lu->a_iso_at_kappa;
    for (int i = 0; i < SL_LUBE_CURVE_KAPPA; i++)
        for (int j = 0; j < SL_LUBE_CURVE_X; j++)
            a[j][i] = fmin(lu->curve_a_iso[j][i], 5.0); /* shown up to 5 */
    p = sl_plot_new("a<sub>ISO</sub> against κ (ISO 281, shown up to 5)", "κ", "a<sub>ISO</sub>");
    if (p) {
        char labels[4][32];
        for (int j = 0; j < SL_LUBE_CURVE_X; j++) {
            snprintf(labels[j], sizeof labels[j], "x = %g", lu->curve_x[j]);
            sl_plot_add_series(p, lu->curve_kappa, a[j], SL_LUBE_CURVE_KAPPA, 1.0, labels[j]);
        }
        pa = fmin(pa, 5.0);
        sl_plot_add_points(p, &pk, &pa, 1, 1.0, 1.0, "operating point");
        rpt_plot_status(d, sl_plot_draw(p, d->cr, MARGIN + half, y, half + 5.0, 180.0), "the plot of a_ISO");
        sl_plot_free(p);
    } else {
        rpt_fail(d, "the plot of a_ISO");
    }
    y += 190.0;
    film_plots(d, sl_dutycycle_main_cycle(dc), y);
}

/* the film over one cycle of the duty, for the bearing shown, from y down (the analysis's
 * decimated film trace of that candidate) */
static void film_plots(doc_t *d, size_t c, double y)
{
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_sizing_t *s = shown_candidate(in);
    const sl_trace_t *film = &s->cycle[c].film;
    if (s->bearing->has_geometry && film->b) {
        char title[320], cn[96];
        rpt_escape(cn, sizeof cn, dc->cycle[c].name);
        snprintf(title, sizeof title, "<b>%s</b> — minimum film of the most loaded %s (DG03's closed-form element "
                 "load), h<sub>min</sub>(t) (zero at rest)", cn, sl_bearing_is_ball(s->bearing->type) ? "ball" : "roller");
        rpt_trace_plot(d, c, y, title, "h<sub>min</sub>, µm", film, (const size_t[]){SL_FILM_H_MIN}, NULL, 1, 1e6);
        y += 246.0;
        snprintf(title, sizeof title, "<b>%s</b> — κ at the instantaneous speed and the film parameter Λ = "
                 "h<sub>min</sub>/√(R<sub>q1</sub>² + R<sub>q2</sub>²)", cn);
        rpt_trace_plot(d, c, y, title, "κ, Λ", film, (const size_t[]){SL_FILM_KAPPA, SL_FILM_LAMBDA},
                       (const char *[]){"κ = ν/ν<sub>1</sub>(n(t))", "Λ"}, 2, 1.0);
    }
}

static void verdict_headline(const sl_report_t *in, char *buf, size_t size);

void rpt_verdict_line(const sl_report_t *in, char *buf, size_t size)
{
    verdict_headline(in, buf, size);
    size_t n = strlen(buf);
    if (n + 64 < size && rpt_failing_checks(in, buf + n + 64, size - n - 64) > 0) {
        const char head[] = " <span foreground='#c0392b'><b>Failing checks</b></span>: ";
        size_t hl = strlen(head), fl = strlen(buf + n + 64);
        if (hl > 64) hl = 64;
        memmove(buf + n + hl, buf + n + 64, fl + 1);
        memcpy(buf + n, head, hl);
        if (strlen(buf) + 1 < size)
            strcat(buf, ".");
    }
}

static void verdict_headline(const sl_report_t *in, char *buf, size_t size)
{
    /* the run's verdict is the analysis' (in->verdict); the counts only say why */
    int verdict_nv = strcmp(in->verdict, "not verified") == 0, structure_ok = strcmp(in->verdict, "fail") != 0;
    if (in->n_sizing == 0 && !in->structure) {
        snprintf(buf, size, "Ring loads only: no bearing to size and no structural detail in the duty cycle.");
        return;
    }
    size_t cyl_nv = in->others_not_verified; /* the run's other checks: never a pass */
    if (in->n_sizing > 0 && in->chosen >= 0 && verdict_nv && in->sizing[in->chosen].n_not_verified == 0) {
        char name[96];
        rpt_escape(name, sizeof name, in->sizing[in->chosen].bearing->name);
        snprintf(buf, size, "<span foreground='#c0392b'><b>NOT VERIFIED</b></span>: bearing <b>%s</b> passes every "
                 "bearing check; %zu other check%s of the run could not be made.", name, cyl_nv,
                 cyl_nv == 1 ? "" : "s");
    } else if (in->n_sizing > 0 && in->chosen >= 0 && verdict_nv) {
        char name[96];
        rpt_escape(name, sizeof name, in->sizing[in->chosen].bearing->name);
        snprintf(buf, size, "<span foreground='#c0392b'><b>NOT VERIFIED</b></span>: bearing <b>%s</b> passes every "
                 "check that could be made; %zu could not be made for lack of data.", name,
                 in->sizing[in->chosen].n_not_verified);
    } else if (in->n_sizing > 0 && in->chosen >= 0) {
        char name[96];
        rpt_escape(name, sizeof name, in->sizing[in->chosen].bearing->name);
        snprintf(buf, size, "<span foreground='%s'><b>%s</b></span>: bearing <b>%s</b> passes every bearing check%s%s.",
                 structure_ok ? "#1a7f37" : "#c0392b", structure_ok ? "PASS" : "FAIL", name,
                 structure_ok ? "" : in->sizing[in->chosen].n_not_verified ? " that could be made; another check of the run fails"
                 : "; another check of the run fails",
                 in->sizing[in->chosen].ratings.from_geometry ? " (pre-sizing: ratings from geometry)" : "");
    } else if (in->n_sizing > 0) {
        snprintf(buf, size, "<span foreground='#c0392b'><b>FAIL</b></span>: no candidate bearing passes every check.");
    } else {
        snprintf(buf, size, "<b>%s</b>: structural details of the ring.",
                 !structure_ok ? "FAIL" : verdict_nv ? "NOT VERIFIED" : "PASS");
    }
}

void rpt_draw_verdict(doc_t *d)
{
    if (!has_verdict(d->in))
        return;
    rpt_new_page(d, "Verdict and checks", CAIRO_PDF_OUTLINE_ROOT);
    page_verdict(d);
}

void rpt_draw_static(doc_t *d)
{
    if (d->in->n_sizing == 0)
        return;
    rpt_new_page(d, "Static check and rolling", CAIRO_PDF_OUTLINE_ROOT);
    page_static(d);
}

void rpt_draw_lubrication(doc_t *d)
{
    if (d->in->n_sizing == 0 || !d->in->dutycycle->has_lubricant)
        return;
    rpt_new_page(d, "Lubrication", CAIRO_PDF_OUTLINE_ROOT);
    page_lubrication(d);
    const sl_dutycycle_t *dc = d->in->dutycycle;
    size_t main = sl_dutycycle_main_cycle(dc);
    for (size_t c = 0; c < dc->n_cycles; c++) { /* every other cycle of the duty: its own film page */
        if (c == main)
            continue;
        char title[200], cn[96];
        rpt_escape(cn, sizeof cn, dc->cycle[c].name);
        snprintf(title, sizeof title, "Lubrication — %s", cn);
        rpt_new_page(d, title, CAIRO_PDF_OUTLINE_ROOT);
        film_plots(d, c, rpt_heading(d, MARGIN, title));
    }
}
