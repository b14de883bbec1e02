/* SPDX-License-Identifier: Apache-2.0 */
/* report_internal.h — what the files of the report module share: the page geometry, the
 * document being drawn and the table and text helpers.  Not part of the interface. */
#ifndef SL_REPORT_INTERNAL_H
#define SL_REPORT_INTERNAL_H

#include <stddef.h>

#include <cairo-pdf.h>

#include "plot.h"
#include "raceway_result.h"
#include "report.h"

#define PAGE_W 595.276 /* A4, pt */
#define PAGE_H 841.890
#define MARGIN 48.0
#define PAGES_PER_CYCLE 4
#define ROW_H 12.5     /* the height of a row of rpt_table, pt */

typedef struct {
    cairo_surface_t *surface;
    cairo_t *cr;
    const sl_report_t *in;
    int page, n_pages;
    int cases_page;    /* the first page of the load cases and load spectra, 0 when none */
    int status;        /* SL_OK, or the first failure (sticky, as cairo's own): the drawing goes on,
                        * the report is not published and sl_report_write returns it */
    char failed[160];  /* what was being drawn when it happened */
    int measuring;     /* 1: a page is laid out to count the pages it flows onto (a surface that writes
                        * nothing): no page is ended, no bookmark added */
} doc_t;

/* record a failure to allocate while drawing `what` (markup is stripped); only the first counts */
void rpt_fail(doc_t *d, const char *what);
/* record the status of sl_plot_draw or sl_plot_heatmap for `what` (out of memory only: any other
 * cairo error stays in the context and is reported at the end) */
void rpt_plot_status(doc_t *d, int cairo_status, const char *what);

/* a number with sig significant digits, plain notation where reasonable, typographic minus */
void rpt_fmt_sig(char *buf, size_t size, double v, int sig);
void rpt_fmt_vec(char *buf, size_t size, const double v[3]);
/* the same for a figure that is infinite when its cause is absent (a life without rolling, a
 * safety without load): the words none instead of "inf" */
void rpt_fmt_or(char *buf, size_t size, double v, int sig, const char *none);
/* a life in whole hours with its unit, or "no rolling" when infinite (the ring does not turn) */
void rpt_fmt_hours(char *buf, size_t size, double hours);
/* text with <, >, & escaped for pango markup, cut with an ellipsis to size bytes (at most
 * 4000); allocates nothing */
void rpt_escape(char *out, size_t size, const char *in);
/* the same, cut further until the text is at most width pt wide in DejaVu Sans of font pt */
void rpt_escape_fit(cairo_t *cr, char *out, size_t size, const char *in, double width, double font);
/* a line series of n points (xs[k] * x_scale, ys[k]) into x, y with x increasing, as
 * sl_plot_add_series wants it (sorted, stable; the caller's arrays of n) */
void rpt_line_by_x(const double *xs, const double *ys, size_t n, double x_scale, double *x, double *y);
/* end the current page (footer "n / N") and start the next with a bookmark */
void rpt_new_page(doc_t *d, const char *bookmark, int outline_parent);
void rpt_page_footer(doc_t *d);
/* a section heading at y; returns the y below it */
double rpt_heading(doc_t *d, double y, const char *text);
/* a table of n_rows rows (row 0 the header) of n_cols markup cells; returns the y below it */
double rpt_table(cairo_t *cr, double y, size_t n_cols, const double *widths, const sl_align_t *align,
                 const char *const *cells, size_t n_rows);

typedef struct {
    char title[96];
    int page;
} rpt_section_t;

/* a full-width plot (236 pt high) of n series of cycle c against its time, phases shaded;
 * labels may be NULL, values are multiplied by scale */
void rpt_cycle_plot(doc_t *d, size_t c, double y, const char *title, const char *ylabel,
                    const size_t *signals, const char *const *labels, size_t n_series, double scale);
void rpt_trace_plot(doc_t *d, size_t c, double y, const char *title, const char *ylabel, const sl_trace_t *tr,
                    const size_t *cols, const char *const *labels, size_t n_series, double scale);

/* the bearing-sizing pages (report_sizing.c): the verdict page (and whether there is one),
 * then the static check, life and lubrication pages (when bearings were sized) */
int rpt_verdict_pages(const sl_report_t *in); /* the notes flow onto a next page (measured) */
void rpt_draw_verdict(doc_t *d);
void rpt_draw_static(doc_t *d);
void rpt_draw_life(doc_t *d);
void rpt_draw_lubrication(doc_t *d);
/* one line: the verdict in words, for the front page, naming every failing check of the run */
void rpt_verdict_line(const sl_report_t *in, char *buf, size_t size);
/* every failing check of the run, "name utilisation (where)" joined by "; " (markup): the shown
 * candidate's when none passes, the structural details', the cylinders'; returns their number */
size_t rpt_failing_checks(const sl_report_t *in, char *buf, size_t size);

/* report_hydraulics.c: the page of the cylinders (and whether there is one) */
int rpt_hydraulics_pages(const sl_report_t *in);
void rpt_draw_hydraulics(doc_t *d);
/* append to the verdict line that a cylinder exceeds its relief pressure, when one does */
void rpt_hydraulics_verdict(const sl_report_t *in, char *buf, size_t size);
/* report_raceway.c: the raceway load distribution pages of the shown candidate (0 without
 * <raceway>), and its computed limit lines on the static diagram (buf: the caller's, alive
 * until the plot is drawn) */
int rpt_raceway_pages(const sl_report_t *in);
/* report_roller.c: the roller raceway page of the shown candidate (0 without a roller <raceway>) */
int rpt_roller_pages(const sl_report_t *in);
void rpt_draw_roller(doc_t *d);
void rpt_draw_raceway(doc_t *d);
void rpt_raceway_static_lines(sl_plot_t *plot, const sl_sizing_t *s, double buf[4][SL_RACEWAY_PASS_LIMIT_POINTS]);
/* report_raceway.c: cycle cy's largest contact pressure p_max(t) (Pa, its phases as bands) against
 * the limit p_limit (the line limit_label), the page's width at y, h high; ball and roller */
void rpt_pmax_plot(doc_t *d, const char *title, const sl_cycle_t *cy, const sl_trace_t *p_max, double p_limit,
                   const char *limit_label, double y, double h);

/* report_back.c: contents with links, load spectrum, assumptions and limits, annex */
void rpt_contents(doc_t *d, double y, const rpt_section_t *sections, size_t n);
void rpt_page_spectrum(doc_t *d, size_t cycle);
int rpt_collective_pages(const sl_report_t *in);
void rpt_page_collective(doc_t *d);
void rpt_page_assumptions(doc_t *d);
/* whether a_ISO enters the life of candidate s, in words (markup), from its a_iso_in_life, the duty's
 * life basis and the lubricant: for every page that states it */
void rpt_a_iso_use(const sl_report_t *in, const sl_sizing_t *s, char *buf, size_t size);
/* a life's name of the analysis (sl_sizing_t.rating_label, verdict_label) as markup: L10m as
 * L<sub>10m</sub>; any other name ("service life") as it is */
void rpt_life_label(const char *label, char *buf, size_t size);
void rpt_page_annex(doc_t *d);
/* the pages of the load cases and load spectra given in the case (0 when it has neither),
 * drawn after the input page; and the title block of <document> at the foot of the front page */
int rpt_cases_pages(const sl_report_t *in);
void rpt_draw_cases(doc_t *d);
void rpt_title_block(doc_t *d);

#endif
