/* SPDX-License-Identifier: Apache-2.0 */
/* plot.h — the small plotting module the report draws with (cairo + pangocairo).
 *
 * A plot is a rectangle on a cairo context with a title, axis labels (units included by the
 * caller), ticks at round numbers, a grid, shaded x-bands (the phases) and line series.
 * Series are drawn decimated to min/max per device-pixel column when they have more points
 * than columns, so no peak is lost and a 10^7-sample history stays small.  The plot keeps
 * pointers to the caller's arrays until sl_plot_draw.  Text helpers are shared with the
 * report.  Knows nothing about physics.
 */
#ifndef SL_PLOT_H
#define SL_PLOT_H

#include <stddef.h>
#include <stdio.h>
#include <time.h>

#include <cairo.h>

#include "output.h"
#include "status.h"

typedef struct { double r, g, b; } sl_color_t;

/* A PDF's byte stream onto a FILE for cairo_pdf_surface_create_for_stream.  A failed write (a
 * full disk, a file size limit) is remembered in err (errno) and reported by the caller after
 * cairo has finished, never handed to cairo: cairo 1.16 can abort on an assertion when its
 * stream fails in the middle of a page. */
typedef struct {
    FILE *fp;
    int err;       /* errno of the first failed write, 0 when none */
} sl_pdf_stream_t;

cairo_status_t sl_pdf_stream_write(void *closure, const unsigned char *data, unsigned int length);

/* A new PDF surface of width x height pt writing to stream, its metadata set: title, subject
 * (NULL: none), creator "slewlife", created and modified at date (UTC, ISO 8601) */
cairo_surface_t *sl_pdf_surface_new(sl_pdf_stream_t *stream, double width, double height, const char *title,
                                    const char *subject, time_t date);

/* End a PDF document and its output: destroy cr, finish and destroy surface (whose bytes went
 * to stream, onto out), then commit out, or abort it on the first failure of
 *   1. drawn, the caller's own failure while drawing (SL_OK when none; the caller has set diag):
 *      returned as it is;
 *   2. the status of cr, else of surface after finishing: SL_EIO for CAIRO_STATUS_WRITE_ERROR,
 *      SL_EINTERNAL for any other, "cannot write the PDF: <cairo's message>";
 *   3. a failed write of the stream: SL_EIO, "cannot write the PDF: <strerror>".
 * diag names path.  Returns SL_OK or the status of the failure. */
int sl_pdf_finish(cairo_t *cr, cairo_surface_t *surface, const sl_pdf_stream_t *stream, int drawn,
                  sl_output_t *out, const char *path, sl_diag_t *diag);

/* The most series of a plot (sl_plot_add_series and sl_plot_add_points refuse more). */
#define SL_PLOT_MAX_SERIES 16

/* The colour of series i of a plot: SL_PLOT_MAX_SERIES distinct colours (the colour-blind-friendly
 * Okabe-Ito eight first), so that every series of a plot has its own; i beyond them cycles. */
sl_color_t sl_plot_color(size_t i);

typedef enum { SL_ALIGN_LEFT, SL_ALIGN_CENTER, SL_ALIGN_RIGHT } sl_align_t;

/* Draw pango markup at (x, y) = top of the text, in DejaVu Sans of `size` pt, aligned on x;
 * width > 0 wraps the text.  Returns the height used (pt). */
double sl_text(cairo_t *cr, double x, double y, const char *markup, double size, sl_align_t align,
               double width);

/* Width of a markup text (pt). */
double sl_text_width(cairo_t *cr, const char *markup, double size);
/* Height sl_text would use for it (pt), without drawing. */
double sl_text_height(cairo_t *cr, const char *markup, double size, double width);

/* The document control of a study's report (the sizing report's first table, in short): what
 * the document is, its input file and the input's SHA-256, the program, the date (UTC, the
 * caller's: SOURCE_DATE_EPOCH honoured) and the method; each a markup text (escaped by the
 * caller), NULL rows left out.  Drawn as a two-column table at (x, y), width w; returns the
 * height used (pt). */
typedef struct {
    const char *document, *input, *input_sha256, *program, *date, *method;
} sl_doc_control_t;
double sl_doc_control_draw(cairo_t *cr, double x, double y, double w, const sl_doc_control_t *c);

typedef struct sl_plot sl_plot_t;

/* A plot in the rectangle (x, y, w, h), pt.  Titles and labels are pango markup. */
sl_plot_t *sl_plot_new(const char *title, const char *xlabel, const char *ylabel);
void sl_plot_free(sl_plot_t *plot);

/* Add a line series: n points (x[i], y[i] * y_scale); x increasing.  label may be NULL. */
int sl_plot_add_series(sl_plot_t *plot, const double *x, const double *y, size_t n, double y_scale,
                       const char *label);

/* Add a scatter series: n points (x[i] * x_scale, y[i] * y_scale), any order, drawn as dots
 * (one per occupied cell of a fine grid, so 10^7 points stay small). */
int sl_plot_add_points(sl_plot_t *plot, const double *x, const double *y, size_t n, double x_scale,
                       double y_scale, const char *label);

/* Add a shaded band x0..x1 with a label drawn at its top (a phase). */
int sl_plot_add_band(sl_plot_t *plot, double x0, double x1, const char *label);

/* Widen the axes to include a value (the data are always included). */
void sl_plot_include_y(sl_plot_t *plot, double y);
void sl_plot_include_x(sl_plot_t *plot, double x);

/* Draw into the rectangle; returns the cairo status of the context, or CAIRO_STATUS_NO_MEMORY
 * when the plot's own dot grid cannot be allocated (the points are then left out), or
 * CAIRO_STATUS_INVALID_INDEX when a series was refused (more than SL_PLOT_MAX_SERIES added):
 * either is a failure of the document (rpt_plot_status). */
int sl_plot_draw(sl_plot_t *plot, cairo_t *cr, double x, double y, double w, double h);

/* A heat map of a rows x cols matrix (row-major, row 0 at the bottom) on the axis ranges
 * [xlo, xhi] (columns) and [ylo, yhi] (rows), with a colour scale labelled scale_label.
 * Empty cells stay white.  Returns the cairo status. */
int sl_plot_heatmap(cairo_t *cr, double x, double y, double w, double h, const char *title,
                    const char *xlabel, const char *ylabel, const double *cells, size_t rows, size_t cols,
                    double xlo, double xhi, double ylo, double yhi, const char *scale_label);

#define SL_PLOT_MAX_TICKS 64 /* no axis has more ticks, whatever its range */

/* Round tick positions covering [lo, hi]: step and first tick (Heckbert, "Nice numbers for
 * graph labels", Graphics Gems, 1990); returns the number of ticks first + k step, k < n,
 * 1 <= n <= SL_PLOT_MAX_TICKS.  Any input terminates: a range that is not finite becomes
 * [0, 1], and a span below 1e-9 of the values is widened so that the ticks are distinct. */
size_t sl_plot_ticks(double lo, double hi, int target, double *first, double *step);

#endif
