/* SPDX-License-Identifier: Apache-2.0 */
/* plot.c — axes, ticks, grid, bands, decimated line series and text with pangocairo.
 *
 * Decimation: with more points than columns (two per pt of plot width), each column is
 * drawn as the polyline first -> min -> max -> last of its points (in time order of min and
 * max), which keeps every peak and valley visible while bounding the PDF size.
 * Invariant: drawing only reads the series; cairo's sticky status is checked once.
 */
#include "plot.h"
#include "base.h"

#include <errno.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cairo-pdf.h>
#include <pango/pangocairo.h>

#define FONT "DejaVu Sans"
#define MAX_SERIES SL_PLOT_MAX_SERIES
#define MAX_BANDS 64

typedef struct {
    const double *x, *y;
    size_t n;
    double scale, x_scale;
    int points;           /* a scatter series */
    char label[200];      /* markup: a cut one would not parse */
} series_t;

typedef struct {
    double x0, x1;
    char label[64];
} band_t;

typedef struct {
    int has;
    double lo, hi;
} span_t;

struct sl_plot {
    char title[160], xlabel[96], ylabel[96];
    series_t series[MAX_SERIES];
    size_t n_series;
    size_t dropped;               /* series refused: more than MAX_SERIES (sl_plot_draw fails) */
    band_t band[MAX_BANDS];
    size_t n_bands;
    span_t x_include, y_include;  /* values the axes must show */
};

sl_color_t sl_plot_color(size_t i)
{
    static const sl_color_t palette[SL_PLOT_MAX_SERIES] = {
        {0.00, 0.45, 0.70}, {0.84, 0.37, 0.00}, {0.00, 0.62, 0.45}, {0.80, 0.47, 0.65}, /* Okabe-Ito */
        {0.34, 0.71, 0.91}, {0.90, 0.62, 0.00}, {0.40, 0.40, 0.40}, {0.94, 0.89, 0.26},
        {0.00, 0.00, 0.00}, {0.55, 0.10, 0.10}, {0.20, 0.20, 0.55}, {0.50, 0.50, 0.00}, /* and eight more */
        {0.45, 0.20, 0.60}, {0.55, 0.35, 0.15}, {0.00, 0.40, 0.40}, {1.00, 0.45, 0.45}};
    return palette[i % SL_PLOT_MAX_SERIES];
}

static PangoLayout *make_layout(cairo_t *cr, const char *markup, double size, double width)
{
    PangoLayout *layout = pango_cairo_create_layout(cr);
    PangoFontDescription *font = pango_font_description_from_string(FONT);
    pango_font_description_set_absolute_size(font, size * PANGO_SCALE);
    pango_layout_set_font_description(layout, font);
    pango_font_description_free(font);
    if (width > 0.0) {
        pango_layout_set_width(layout, (int)(width * PANGO_SCALE));
        pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
    }
    pango_layout_set_markup(layout, markup, -1);
    return layout;
}

double sl_text(cairo_t *cr, double x, double y, const char *markup, double size, sl_align_t align,
               double width)
{
    PangoLayout *layout = make_layout(cr, markup, size, width);
    int w, h;
    pango_layout_get_size(layout, &w, &h);
    double tw = (double)w / PANGO_SCALE, th = (double)h / PANGO_SCALE;
    if (width > 0.0)
        tw = width;
    double x0 = align == SL_ALIGN_LEFT ? x : align == SL_ALIGN_CENTER ? x - tw / 2.0 : x - tw;
    if (width > 0.0 && align != SL_ALIGN_LEFT)
        pango_layout_set_alignment(layout, align == SL_ALIGN_CENTER ? PANGO_ALIGN_CENTER : PANGO_ALIGN_RIGHT);
    cairo_move_to(cr, x0, y);
    pango_cairo_show_layout(cr, layout);
    g_object_unref(layout);
    return th;
}

double sl_text_width(cairo_t *cr, const char *markup, double size)
{
    PangoLayout *layout = make_layout(cr, markup, size, 0.0);
    int w, h;
    pango_layout_get_size(layout, &w, &h);
    g_object_unref(layout);
    return (double)w / PANGO_SCALE;
}

double sl_text_height(cairo_t *cr, const char *markup, double size, double width)
{
    PangoLayout *layout = make_layout(cr, markup, size, width);
    int w, h;
    pango_layout_get_size(layout, &w, &h);
    g_object_unref(layout);
    return (double)h / PANGO_SCALE;
}

double sl_doc_control_draw(cairo_t *cr, double x, double y, double w, const sl_doc_control_t *c)
{
    const char *rows[][2] = {{"document", c->document}, {"input file", c->input}, {"input SHA-256", c->input_sha256},
                             {"program", c->program},   {"date", c->date},        {"method", c->method}};
    const double label_w = 90.0, size = 8.0;
    double y0 = y;
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    y += sl_text(cr, x, y, "<b>Document control</b>", 10.0, SL_ALIGN_LEFT, 0.0) + 3.0;
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
        if (!rows[k][1])
            continue;
        double h = fmax(sl_text(cr, x, y, rows[k][0], size, SL_ALIGN_LEFT, label_w - 4.0),
                        sl_text(cr, x + label_w, y, rows[k][1], size, SL_ALIGN_LEFT, w - label_w));
        cairo_set_source_rgb(cr, 0.8, 0.8, 0.8);
        cairo_set_line_width(cr, 0.4);
        cairo_move_to(cr, x, y + h + 1.5);
        cairo_line_to(cr, x + w, y + h + 1.5);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        y += h + 3.0;
    }
    cairo_restore(cr);
    return y - y0;
}

sl_plot_t *sl_plot_new(const char *title, const char *xlabel, const char *ylabel)
{
    sl_plot_t *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    snprintf(p->title, sizeof p->title, "%s", title ? title : "");
    snprintf(p->xlabel, sizeof p->xlabel, "%s", xlabel ? xlabel : "");
    snprintf(p->ylabel, sizeof p->ylabel, "%s", ylabel ? ylabel : "");
    return p;
}

void sl_plot_free(sl_plot_t *plot) { free(plot); }

int sl_plot_add_series(sl_plot_t *plot, const double *x, const double *y, size_t n, double y_scale,
                       const char *label)
{
    if (plot->n_series >= MAX_SERIES) {
        plot->dropped++;
        return SL_EINVAL;
    }
    series_t *s = &plot->series[plot->n_series++];
    s->x = x;
    s->y = y;
    s->n = n;
    s->scale = y_scale;
    s->x_scale = 1.0;
    snprintf(s->label, sizeof s->label, "%s", label ? label : "");
    return SL_OK;
}

int sl_plot_add_points(sl_plot_t *plot, const double *x, const double *y, size_t n, double x_scale,
                       double y_scale, const char *label)
{
    int st = sl_plot_add_series(plot, x, y, n, y_scale, label);
    if (st == SL_OK) {
        plot->series[plot->n_series - 1].points = 1;
        plot->series[plot->n_series - 1].x_scale = x_scale;
    }
    return st;
}

int sl_plot_add_band(sl_plot_t *plot, double x0, double x1, const char *label)
{
    if (plot->n_bands >= MAX_BANDS)
        return SL_EINVAL;
    band_t *b = &plot->band[plot->n_bands++];
    b->x0 = x0;
    b->x1 = x1;
    snprintf(b->label, sizeof b->label, "%s", label ? label : "");
    return SL_OK;
}

static void span_include(span_t *span, double v)
{
    if (!span->has) {
        span->lo = span->hi = v;
        span->has = 1;
    }
    span->lo = fmin(span->lo, v);
    span->hi = fmax(span->hi, v);
}

void sl_plot_include_x(sl_plot_t *plot, double x) { span_include(&plot->x_include, x); }

void sl_plot_include_y(sl_plot_t *plot, double y) { span_include(&plot->y_include, y); }

/* the nearest of 1, 2, 5, 10 times a power of ten (Heckbert's nice numbers) */
static double nice_number(double x)
{
    double e = floor(log10(x)), f = x / pow(10.0, e);
    double nf = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
    return nf * pow(10.0, e);
}

/* An axis range every loop can walk: finite, ordered, and wider than 1e-9 of its values (a
 * signal constant up to round-off is widened, so that a tick step stays many ulps above the
 * values and every tick is a distinct number). */
static void axis_span(double *lo, double *hi)
{
    if (!isfinite(*lo) || !isfinite(*hi) || fabs(*lo) > 1e300 || fabs(*hi) > 1e300) {
        *lo = 0.0;
        *hi = 1.0;
    }
    if (*hi < *lo) {
        double t = *lo;
        *lo = *hi;
        *hi = t;
    }
    double least = fmax(1e-9 * fmax(fabs(*lo), fabs(*hi)), 1e-290);
    if (*hi - *lo < least) {
        double mid = 0.5 * (*lo + *hi);
        *lo = mid - least;
        *hi = mid + least;
    }
}

size_t sl_plot_ticks(double lo, double hi, int target, double *first, double *step)
{
    axis_span(&lo, &hi);
    if (target < 2)
        target = 2;
    *step = nice_number((hi - lo) / (target - 1));
    *first = ceil(lo / *step - 1e-9) * *step;
    double n = floor((hi - *first) / *step + 1e-9) + 1.0; /* the count first: loops run on it */
    return n < 1.0 ? 1 : n > (double)SL_PLOT_MAX_TICKS ? SL_PLOT_MAX_TICKS : (size_t)n;
}

static void format_tick(char *buf, size_t size, double v, double step)
{
    int decimals = step >= 1.0 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (fabs(v) < step * 1e-6)
        v = 0.0;
    char tmp[48];
    if (decimals > 9 || fabs(v) >= 1e15) /* tiny steps or huge values: significant digits */
        snprintf(tmp, sizeof tmp, "%.*g", decimals > 9 ? 10 : 6, v);
    else
        snprintf(tmp, sizeof tmp, "%.*f", decimals, v);
    if (tmp[0] == '-') /* typographic minus sign */
        snprintf(buf, size, "\u2212%s", tmp + 1);
    else
        snprintf(buf, size, "%s", tmp);
}

static void data_range(const sl_plot_t *p, double *xlo, double *xhi, double *ylo, double *yhi)
{
    *xlo = INFINITY; *xhi = -INFINITY; *ylo = INFINITY; *yhi = -INFINITY;
    for (size_t s = 0; s < p->n_series; s++) {
        const series_t *se = &p->series[s];
        if (se->n == 0)
            continue;
        if (se->points) {
            for (size_t i = 0; i < se->n; i++) {
                *xlo = fmin(*xlo, se->x[i] * se->x_scale);
                *xhi = fmax(*xhi, se->x[i] * se->x_scale);
            }
        } else {
            *xlo = fmin(*xlo, se->x[0]);
            *xhi = fmax(*xhi, se->x[se->n - 1]);
        }
        for (size_t i = 0; i < se->n; i++) {
            double v = se->y[i] * se->scale;
            if (v < *ylo) *ylo = v;
            if (v > *yhi) *yhi = v;
        }
    }
    if (p->y_include.has) {
        *ylo = fmin(*ylo, p->y_include.lo);
        *yhi = fmax(*yhi, p->y_include.hi);
    }
    if (p->x_include.has) {
        *xlo = fmin(*xlo, p->x_include.lo);
        *xhi = fmax(*xhi, p->x_include.hi);
    }
    if (!isfinite(*xlo)) { *xlo = 0.0; *xhi = 1.0; }
    if (*xhi - *xlo < 1e-12 * fmax(1.0, fabs(*xhi))) { *xlo -= 1.0; *xhi += 1.0; }
    if (!isfinite(*ylo)) { *ylo = 0.0; *yhi = 1.0; }
    if (*yhi - *ylo < 1e-12 * fmax(1.0, fabs(*yhi))) { /* a constant signal: centre it */
        double pad = fabs(*yhi) > 0.0 ? 0.1 * fabs(*yhi) : 1.0;
        *ylo -= pad;
        *yhi += pad;
    }
    axis_span(xlo, xhi);
    axis_span(ylo, yhi);
}

typedef struct {
    double px, py, pw, ph;      /* plot area */
    double xlo, xhi, ylo, yhi;  /* data range of the axes */
} frame_t;

static double map_x(const frame_t *f, double x) { return f->px + (x - f->xlo) / (f->xhi - f->xlo) * f->pw; }
static double map_y(const frame_t *f, double y) { return f->py + f->ph - (y - f->ylo) / (f->yhi - f->ylo) * f->ph; }

/* dots, one per occupied cell of a grid of about 2 cells per pt */
static int draw_points(cairo_t *cr, const frame_t *f, const series_t *s, sl_color_t c)
{
    size_t cols = (size_t)(2.0 * f->pw) + 1, rows = (size_t)(2.0 * f->ph) + 1;
    unsigned char *seen = calloc(cols * rows, 1);
    if (!seen)
        return CAIRO_STATUS_NO_MEMORY;
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    for (size_t i = 0; i < s->n; i++) {
        double x = map_x(f, s->x[i] * s->x_scale), y = map_y(f, s->y[i] * s->scale);
        double u = (x - f->px) * 2.0, v = (y - f->py) * 2.0;
        if (!(u >= 0.0 && v >= 0.0 && u < (double)cols && v < (double)rows))
            continue;
        size_t cell = (size_t)v * cols + (size_t)u;
        if (seen[cell])
            continue;
        seen[cell] = 1;
        cairo_new_path(cr);
        cairo_arc(cr, x, y, s->n == 1 ? 3.5 : 0.9, 0.0, 2.0 * SL_PI); /* a lone point is a marker */
        if (s->n == 1) {
            cairo_set_line_width(cr, 1.2);
            cairo_stroke(cr);
        } else {
            cairo_fill(cr);
        }
    }
    free(seen);
    return CAIRO_STATUS_SUCCESS;
}

/* a series; returns CAIRO_STATUS_NO_MEMORY when its dot grid cannot be allocated */
static int draw_series(cairo_t *cr, const frame_t *f, const series_t *s, sl_color_t c)
{
    if (s->n == 0)
        return CAIRO_STATUS_SUCCESS;
    if (s->points)
        return draw_points(cr, f, s, c);
    size_t columns = (size_t)(2.0 * f->pw) + 1;
    cairo_new_path(cr);
    if (s->n <= 2 * columns) {
        for (size_t i = 0; i < s->n; i++)
            cairo_line_to(cr, map_x(f, s->x[i]), map_y(f, s->y[i] * s->scale));
    } else {
        size_t i = 0;
        double x0 = s->x[0], span = s->x[s->n - 1] - x0;
        while (i < s->n) { /* one column: first, min, max, last in time order */
            size_t col = span > 0.0 ? (size_t)((s->x[i] - x0) / span * (double)(columns - 1)) : 0;
            size_t j = i, imin = i, imax = i;
            while (j < s->n && (span > 0.0 ? (size_t)((s->x[j] - x0) / span * (double)(columns - 1)) : 0) == col) {
                if (s->y[j] * s->scale < s->y[imin] * s->scale) imin = j;
                if (s->y[j] * s->scale > s->y[imax] * s->scale) imax = j;
                j++;
            }
            size_t order[4] = {i, imin < imax ? imin : imax, imin < imax ? imax : imin, j - 1};
            for (int k = 0; k < 4; k++)
                cairo_line_to(cr, map_x(f, s->x[order[k]]), map_y(f, s->y[order[k]] * s->scale));
            i = j;
        }
    }
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 1.1);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_stroke(cr);
    return CAIRO_STATUS_SUCCESS;
}

/* the shaded bands (phases), under everything else */
static void draw_bands(cairo_t *cr, const frame_t *f, const sl_plot_t *p)
{
    for (size_t b = 0; b < p->n_bands; b++) {
        double x0 = map_x(f, fmax(p->band[b].x0, f->xlo)), x1 = map_x(f, fmin(p->band[b].x1, f->xhi));
        if (x1 <= x0)
            continue;
        double shade = b % 2 ? 0.93 : 0.97;
        cairo_set_source_rgb(cr, shade, shade, shade + 0.02);
        cairo_rectangle(cr, x0, f->py, x1 - x0, f->ph);
        cairo_fill(cr);
    }
}

/* the band labels, over the grid (on a light background) and under the series */
static void draw_band_labels(cairo_t *cr, const frame_t *f, const sl_plot_t *p)
{
    if (p->n_bands < 2)
        return;
    for (size_t b = 0; b < p->n_bands; b++) {
        double x0 = map_x(f, fmax(p->band[b].x0, f->xlo)), x1 = map_x(f, fmin(p->band[b].x1, f->xhi));
        double w = sl_text_width(cr, p->band[b].label, 6.0);
        if (!p->band[b].label[0] || x1 - x0 < w + 4.0)
            continue;
        double shade = b % 2 ? 0.93 : 0.97;
        cairo_set_source_rgb(cr, shade, shade, shade + 0.02);
        cairo_rectangle(cr, (x0 + x1 - w) / 2.0 - 1.5, f->py + 1.0, w + 3.0, 8.5);
        cairo_fill(cr);
        cairo_set_source_rgb(cr, 0.30, 0.30, 0.30);
        sl_text(cr, (x0 + x1) / 2.0, f->py + 1.5, p->band[b].label, 6.0, SL_ALIGN_CENTER, 0.0);
    }
}

static void draw_axes(cairo_t *cr, const frame_t *f, double xfirst, double xstep, size_t nx,
                      double yfirst, double ystep, size_t ny)
{
    char buf[64];
    cairo_set_line_width(cr, 0.4);
    for (size_t k = 0; k < nx; k++) { /* x grid and ticks */
        double v = xfirst + (double)k * xstep;
        if (v > f->xhi + 1e-9 * xstep)
            break;
        double x = map_x(f, v);
        cairo_set_source_rgb(cr, 0.82, 0.82, 0.82);
        cairo_move_to(cr, x, f->py);
        cairo_line_to(cr, x, f->py + f->ph);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        format_tick(buf, sizeof buf, v, xstep);
        sl_text(cr, x, f->py + f->ph + 3.0, buf, 7.0, SL_ALIGN_CENTER, 0.0);
    }
    for (size_t k = 0; k < ny; k++) { /* y grid and ticks */
        double v = yfirst + (double)k * ystep;
        if (v > f->yhi + 1e-9 * ystep)
            break;
        double y = map_y(f, v);
        cairo_set_source_rgb(cr, 0.82, 0.82, 0.82);
        cairo_move_to(cr, f->px, y);
        cairo_line_to(cr, f->px + f->pw, y);
        cairo_stroke(cr);
        cairo_set_source_rgb(cr, 0, 0, 0);
        format_tick(buf, sizeof buf, v, ystep);
        sl_text(cr, f->px - 3.0, y - 4.5, buf, 7.0, SL_ALIGN_RIGHT, 0.0);
    }
    if (f->ylo < 0.0 && f->yhi > 0.0) { /* the zero line */
        cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
        cairo_move_to(cr, f->px, map_y(f, 0.0));
        cairo_line_to(cr, f->px + f->pw, map_y(f, 0.0));
        cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.8);
    cairo_rectangle(cr, f->px, f->py, f->pw, f->ph);
    cairo_stroke(cr);
}

#define OCC_X 160 /* the cells of the occupancy grid the legend is placed by */
#define OCC_Y 80

typedef struct {
    unsigned char cell[OCC_Y][OCC_X];
    double cw, ch; /* cell size, pt */
} occupancy_t;

static void occupy(occupancy_t *o, const frame_t *f, double x, double y)
{
    double u = (x - f->px) / o->cw, v = (y - f->py) / o->ch;
    if (u >= 0.0 && v >= 0.0 && u < OCC_X && v < OCC_Y)
        o->cell[(int)v][(int)u] = 1;
}

/* the cells of the plot area that a series' line or dots pass through */
static void occupy_series(occupancy_t *o, const frame_t *f, const series_t *s)
{
    double xp = NAN, yp = NAN;
    for (size_t i = 0; i < s->n; i++) {
        double x = map_x(f, s->x[i] * (s->points ? s->x_scale : 1.0)), y = map_y(f, s->y[i] * s->scale);
        if (!isfinite(x) || !isfinite(y)) {
            xp = yp = NAN;
            continue;
        }
        if (s->points || !isfinite(xp)) {
            occupy(o, f, x, y);
        } else { /* the segment from the previous point, a step per cell */
            double steps = ceil(fmax(fabs(x - xp) / o->cw, fabs(y - yp) / o->ch));
            steps = fmin(steps, (double)(OCC_X + OCC_Y));
            for (double k = 1.0; k <= steps; k += 1.0)
                occupy(o, f, xp + (x - xp) * k / steps, yp + (y - yp) * k / steps);
        }
        xp = x;
        yp = y;
    }
}

/* the occupied cells under a box (x, y, w, h) */
static int occupied(const occupancy_t *o, const frame_t *f, double x, double y, double w, double h)
{
    int u0 = (int)fmax(0.0, floor((x - f->px) / o->cw)), u1 = (int)fmin(OCC_X - 1, floor((x + w - f->px) / o->cw));
    int v0 = (int)fmax(0.0, floor((y - f->py) / o->ch)), v1 = (int)fmin(OCC_Y - 1, floor((y + h - f->py) / o->ch));
    int n = 0;
    for (int v = v0; v <= v1; v++)
        for (int u = u0; u <= u1; u++)
            n += o->cell[v][u];
    return n;
}

/* The corner of the plot area for a legend box bw x bh: the first of top right, top left,
 * bottom right, bottom left that no series passes through; top right when every corner has
 * a line under it (which of them hides least is not known from the cells alone: a reference
 * line at the top hides little, the dip of a curve much). */
static void legend_corner(const frame_t *f, const sl_plot_t *p, double bw, double bh, double *x, double *y)
{
    occupancy_t o; /* 12.8 kB on the stack: no allocation to fail */
    memset(o.cell, 0, sizeof o.cell);
    o.cw = f->pw / OCC_X;
    o.ch = f->ph / OCC_Y;
    for (size_t s = 0; s < p->n_series; s++)
        occupy_series(&o, f, &p->series[s]);
    double left = f->px + 4.0, right = f->px + f->pw - bw - 4.0, top = f->py + 10.0, bottom = f->py + f->ph - bh - 4.0;
    const double cx[4] = {right, left, right, left}, cy[4] = {top, top, bottom, bottom};
    int best = 0;
    for (int c = 0; c < 4; c++) {
        if (c >= 2 && bottom < top)
            break; /* no room below the top position */
        if (occupied(&o, f, cx[c], cy[c], bw, bh) == 0) {
            best = c;
            break;
        }
    }
    *x = cx[best];
    *y = cy[best];
}

static void draw_legend(cairo_t *cr, const frame_t *f, const sl_plot_t *p)
{
    size_t n = 0;
    double w = 0.0;
    for (size_t s = 0; s < p->n_series; s++)
        if (p->series[s].label[0]) {
            n++;
            w = fmax(w, sl_text_width(cr, p->series[s].label, 7.0));
        }
    if (n < 2)
        return;
    double bw = w + 28.0, bh = 11.0 * (double)n + 4.0, x, y;
    legend_corner(f, p, bw, bh, &x, &y);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_rectangle(cr, x, y, bw, bh);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 0.4);
    cairo_stroke(cr);
    size_t row = 0;
    for (size_t s = 0; s < p->n_series; s++) {
        if (!p->series[s].label[0])
            continue;
        sl_color_t c = sl_plot_color(s);
        double ly = y + 7.5 + 11.0 * (double)row++;
        cairo_set_source_rgb(cr, c.r, c.g, c.b);
        if (p->series[s].points) {
            cairo_arc(cr, x + 12.0, ly, 2.2, 0.0, 2.0 * SL_PI);
            cairo_fill(cr);
        } else {
            cairo_set_line_width(cr, 1.6);
            cairo_move_to(cr, x + 4.0, ly);
            cairo_line_to(cr, x + 20.0, ly);
            cairo_stroke(cr);
        }
        cairo_set_source_rgb(cr, 0, 0, 0);
        sl_text(cr, x + 24.0, ly - 4.5, p->series[s].label, 7.0, SL_ALIGN_LEFT, 0.0);
    }
}

int sl_plot_draw(sl_plot_t *p, cairo_t *cr, double x, double y, double w, double h)
{
    frame_t f;
    data_range(p, &f.xlo, &f.xhi, &f.ylo, &f.yhi);
    double xfirst, xstep, yfirst, ystep;
    size_t nx = sl_plot_ticks(f.xlo, f.xhi, 9, &xfirst, &xstep);
    sl_plot_ticks(f.ylo, f.yhi, 7, &yfirst, &ystep);
    /* widen y to whole ticks so the curve never touches the frame */
    f.ylo = floor(f.ylo / ystep + 1e-9) * ystep;
    f.yhi = ceil(f.yhi / ystep - 1e-9) * ystep;
    if (!(f.yhi > f.ylo))
        f.yhi = f.ylo + ystep;
    double nyd = floor((f.yhi - f.ylo) / ystep + 1e-9) + 1.0; /* whole ticks of that step, counted */
    size_t ny = nyd > (double)SL_PLOT_MAX_TICKS ? SL_PLOT_MAX_TICKS : (size_t)nyd;
    yfirst = f.ylo;
    f.px = x + 58.0;
    f.py = y + 18.0;
    f.pw = w - 58.0 - 8.0;
    f.ph = h - 18.0 - 34.0;

    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    sl_text(cr, x + w / 2.0, y, p->title, 9.0, SL_ALIGN_CENTER, 0.0);
    draw_bands(cr, &f, p);
    draw_axes(cr, &f, xfirst, xstep, nx, yfirst, ystep, ny);
    draw_band_labels(cr, &f, p);
    cairo_save(cr);
    cairo_rectangle(cr, f.px, f.py, f.pw, f.ph);
    cairo_clip(cr);
    int own = CAIRO_STATUS_SUCCESS; /* the plot's own failure: the context knows nothing of it */
    for (size_t s = 0; s < p->n_series; s++) {
        int st = draw_series(cr, &f, &p->series[s], sl_plot_color(s));
        if (own == CAIRO_STATUS_SUCCESS)
            own = st;
    }
    cairo_restore(cr);
    draw_legend(cr, &f, p);
    cairo_set_source_rgb(cr, 0, 0, 0);
    sl_text(cr, f.px + f.pw / 2.0, f.py + f.ph + 14.0, p->xlabel, 8.0, SL_ALIGN_CENTER, 0.0);
    cairo_save(cr); /* y label, rotated */
    cairo_translate(cr, x + 2.0, f.py + f.ph / 2.0);
    cairo_rotate(cr, -1.57079632679489662);
    sl_text(cr, 0.0, 0.0, p->ylabel, 8.0, SL_ALIGN_CENTER, 0.0);
    cairo_restore(cr);
    cairo_restore(cr);
    if (own == CAIRO_STATUS_SUCCESS && p->dropped)
        own = CAIRO_STATUS_INVALID_INDEX; /* a series was left out: the plot would mislead */
    return own != CAIRO_STATUS_SUCCESS ? own : (int)cairo_status(cr);
}

/* white -> light blue -> dark blue -> purple, for 0 <= v <= 1 */
static sl_color_t heat_color(double v)
{
    static const sl_color_t stops[4] = {{0.93, 0.96, 1.00}, {0.45, 0.70, 0.90}, {0.05, 0.30, 0.65}, {0.35, 0.05, 0.40}};
    v = fmin(fmax(v, 0.0), 1.0) * 3.0;
    int k = v >= 3.0 ? 2 : (int)v;
    double f = v - k;
    sl_color_t c = {stops[k].r + f * (stops[k + 1].r - stops[k].r), stops[k].g + f * (stops[k + 1].g - stops[k].g),
                    stops[k].b + f * (stops[k + 1].b - stops[k].b)};
    return c;
}

int sl_plot_heatmap(cairo_t *cr, double x, double y, double w, double h, const char *title,
                    const char *xlabel, const char *ylabel, const double *cells, size_t rows, size_t cols,
                    double xlo, double xhi, double ylo, double yhi, const char *scale_label)
{
    axis_span(&xlo, &xhi);
    axis_span(&ylo, &yhi);
    frame_t f = {.px = x + 58.0, .py = y + 18.0, .pw = w - 58.0 - 60.0, .ph = h - 18.0 - 34.0,
                 .xlo = xlo, .xhi = xhi, .ylo = ylo, .yhi = yhi};
    double top = 0.0;
    for (size_t k = 0; k < rows * cols; k++)
        top = fmax(top, cells[k]);
    cairo_save(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    sl_text(cr, x + w / 2.0, y, title, 9.0, SL_ALIGN_CENTER, 0.0);
    double cw = f.pw / (double)cols, ch = f.ph / (double)rows;
    for (size_t r = 0; r < rows; r++)
        for (size_t c = 0; c < cols; c++) {
            double v = cells[r * cols + c];
            if (!(v > 0.0))
                continue;
            sl_color_t col = heat_color(top > 0.0 ? v / top : 0.0);
            cairo_set_source_rgb(cr, col.r, col.g, col.b);
            cairo_rectangle(cr, f.px + (double)c * cw, f.py + f.ph - (double)(r + 1) * ch, cw + 0.2, ch + 0.2);
            cairo_fill(cr);
        }
    double xfirst, xstep, yfirst, ystep;
    size_t nx = sl_plot_ticks(xlo, xhi, 7, &xfirst, &xstep);
    size_t ny = sl_plot_ticks(ylo, yhi, 7, &yfirst, &ystep);
    draw_axes(cr, &f, xfirst, xstep, nx, yfirst, ystep, ny);
    /* the colour scale */
    double sx = f.px + f.pw + 14.0, sw = 10.0;
    for (int k = 0; k < 50; k++) {
        sl_color_t col = heat_color(k / 49.0);
        cairo_set_source_rgb(cr, col.r, col.g, col.b);
        cairo_rectangle(cr, sx, f.py + f.ph - (k + 1) * f.ph / 50.0, sw, f.ph / 50.0 + 0.3);
        cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.5);
    cairo_rectangle(cr, sx, f.py, sw, f.ph);
    cairo_stroke(cr);
    char buf[64];
    snprintf(buf, sizeof buf, top >= 1e3 && top < 1e9 ? "%.0f" : "%.3g", top); /* 80123, not 8.01e+04 */
    sl_text(cr, sx + sw + 3.0, f.py - 4.0, buf, 7.0, SL_ALIGN_LEFT, 0.0);
    sl_text(cr, sx + sw + 3.0, f.py + f.ph - 5.0, "0", 7.0, SL_ALIGN_LEFT, 0.0);
    cairo_save(cr);
    cairo_translate(cr, sx + sw + 12.0, f.py + f.ph / 2.0);
    cairo_rotate(cr, -1.57079632679489662);
    sl_text(cr, 0.0, 0.0, scale_label, 7.5, SL_ALIGN_CENTER, 0.0);
    cairo_restore(cr);
    sl_text(cr, f.px + f.pw / 2.0, f.py + f.ph + 14.0, xlabel, 8.0, SL_ALIGN_CENTER, 0.0);
    cairo_save(cr);
    cairo_translate(cr, x + 2.0, f.py + f.ph / 2.0);
    cairo_rotate(cr, -1.57079632679489662);
    sl_text(cr, 0.0, 0.0, ylabel, 8.0, SL_ALIGN_CENTER, 0.0);
    cairo_restore(cr);
    cairo_restore(cr);
    return cairo_status(cr);
}

cairo_status_t sl_pdf_stream_write(void *closure, const unsigned char *data, unsigned int length)
{
    sl_pdf_stream_t *s = closure;
    if (!s->err && fwrite(data, 1, length, s->fp) != length)
        s->err = errno ? errno : EIO;
    return CAIRO_STATUS_SUCCESS;
}

cairo_surface_t *sl_pdf_surface_new(sl_pdf_stream_t *stream, double width, double height, const char *title,
                                    const char *subject, time_t date)
{
    cairo_surface_t *surface = cairo_pdf_surface_create_for_stream(sl_pdf_stream_write, stream, width, height);
    char when[32];
    struct tm tm;
    gmtime_r(&date, &tm);
    strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, title);
    if (subject)
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_SUBJECT, subject);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "slewlife");
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, when);
    cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_MOD_DATE, when);
    return surface;
}

int sl_pdf_finish(cairo_t *cr, cairo_surface_t *surface, const sl_pdf_stream_t *stream, int drawn,
                  sl_output_t *out, const char *path, sl_diag_t *diag)
{
    cairo_status_t cs = cairo_status(cr);
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    if (cs == CAIRO_STATUS_SUCCESS)
        cs = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (drawn != SL_OK) {
        sl_output_abort(out);
        return drawn;
    }
    if (cs != CAIRO_STATUS_SUCCESS) {
        sl_output_abort(out);
        return sl_diag_set(diag, cs == CAIRO_STATUS_WRITE_ERROR ? SL_EIO : SL_EINTERNAL, path, 0,
                           "cannot write the PDF: %s", cairo_status_to_string(cs));
    }
    if (stream->err) {
        sl_output_abort(out);
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot write the PDF: %s", strerror(stream->err));
    }
    return sl_output_commit(out, diag);
}
