/* SPDX-License-Identifier: Apache-2.0 */
/* report_back.c — the framing pages of the report: contents (with links), the load spectrum
 * (rainflow range-mean matrix of the tilting moment as a heat map, range-pair counts, the
 * oscillations of the slewing angle), assumptions and limits, the annex of equations with
 * their sources; the input's load cases and load spectra as tables; the title block.  The spectra are the analysis's (analysis.h); nothing is counted here. */
#include "report_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fatigue.h"
#include "rainflow.h"
#include "base.h"

#define SPECTRUM_BINS SL_ANALYSIS_SPECTRUM_BINS

void rpt_contents(doc_t *d, double y, const rpt_section_t *sections, size_t n)
{
    y = rpt_heading(d, y, "Contents");
    for (size_t k = 0; k < n; k++) {
        char link[32], num[16], title[200];
        snprintf(link, sizeof link, "page=%d", sections[k].page);
        snprintf(num, sizeof num, "%d", sections[k].page);
        snprintf(title, sizeof title, "%zu  %s", k + 1, sections[k].title);
        cairo_tag_begin(d->cr, CAIRO_TAG_LINK, link);
        sl_text(d->cr, MARGIN + 6.0, y, title, 8.5, SL_ALIGN_LEFT, 0.0);
        sl_text(d->cr, PAGE_W - MARGIN, y, num, 8.5, SL_ALIGN_RIGHT, 0.0);
        cairo_tag_end(d->cr, CAIRO_TAG_LINK);
        cairo_set_source_rgb(d->cr, 0.8, 0.8, 0.8);
        cairo_set_line_width(d->cr, 0.3);
        cairo_move_to(d->cr, MARGIN + 6.0, y + 11.0);
        cairo_line_to(d->cr, PAGE_W - MARGIN, y + 11.0);
        cairo_stroke(d->cr);
        cairo_set_source_rgb(d->cr, 0, 0, 0);
        y += 13.0;
    }
}

typedef struct {
    double range_counts[SPECTRUM_BINS];
    double full, half;
} range_pairs_t;

void rpt_page_spectrum(doc_t *d, size_t c)
{
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_cycle_result_t *h = &in->cycle[c];
    double lo = h->spectrum_lo, hi = h->spectrum_hi;
    const sl_rainflow_t *rf = h->spectrum;
    char line[900], cn[96];
    rpt_escape(cn, sizeof cn, dc->cycle[c].name);
    char heading[160];
    snprintf(heading, sizeof heading, "Load spectrum — %s", cn);
    double y = rpt_heading(d, MARGIN, dc->n_cycles > 1 ? heading : "Load spectrum");
    if (!rf)
        return;
    lo *= 1e-3; /* kN m for display; the matrix counts cycles */
    hi *= 1e-3;
    const sl_rainflow_options_t *o = sl_rainflow_options(rf); /* the analysis's own counting (fatigue.h) */
    const sl_rainflow_matrix_t *mx = sl_rainflow_range_mean(rf);
    const sl_rainflow_stats_t *st = sl_rainflow_stats(rf);
    snprintf(line, sizeof line, "Tilting moment M of one <b>%s</b> cycle, rainflow-counted by %s, residue %s "
             "(the cycle repeats in the duty), %s; %.0f cycle%s counted exactly, then binned on a "
             "%d × %d grid: range 0 … %.4g kN·m (bin width %.4g), mean %.4g … %.4g kN·m (bin width %.4g).",
             cn, sl_rainflow_method_name(o->method), sl_rainflow_residue_name(o->residue),
             o->gate > 0.0 ? "with a hysteresis gate" : "no hysteresis gate", st->full_cycles,
             st->full_cycles == 1.0 ? "" : "s",
             SPECTRUM_BINS, SPECTRUM_BINS, hi - lo, (hi - lo) / SPECTRUM_BINS, lo, hi, (hi - lo) / SPECTRUM_BINS);
    y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 6.0;
    int hs = sl_plot_heatmap(d->cr, MARGIN - 10.0, y, PAGE_W - 2 * MARGIN + 10.0, 300.0,
                    "Rainflow range–mean matrix of M, cycles per working cycle", "mean of the cycle, kN·m",
                    "range of the cycle, kN·m", mx->count, SPECTRUM_BINS, SPECTRUM_BINS, lo, hi, 0.0, hi - lo,
                    "cycles");
    rpt_plot_status(d, hs, "the rainflow matrix");
    y += 310.0;
    double counts[SPECTRUM_BINS];
    sl_rainflow_range_counts(rf, counts);
    /* range-pair counts, the non-empty bins */
    const char *cells[2 * (SPECTRUM_BINS + 1)];
    char text[SPECTRUM_BINS][2][48];
    cells[0] = "range bin, kN·m";
    cells[1] = "cycles";
    size_t rows = 1;
    for (size_t r = 0; r < SPECTRUM_BINS; r++) {
        if (counts[r] == 0.0) continue;
        double w = (hi - lo) / SPECTRUM_BINS;
        snprintf(text[rows - 1][0], 48, "%.4g … %.4g", r * w, (r + 1) * w);
        snprintf(text[rows - 1][1], 48, "%.1f", counts[r]);
        cells[2 * rows] = text[rows - 1][0];
        cells[2 * rows + 1] = text[rows - 1][1];
        rows++;
    }
    y = rpt_heading(d, y, "Range-pair counts of M");
    double w2[2] = {120.0, 60.0};
    sl_align_t a2[2] = {SL_ALIGN_LEFT, SL_ALIGN_RIGHT};
    double y_table = y;
    y = rpt_table(d->cr, y, 2, w2, a2, cells, rows);
    /* the range histogram beside the table, as a step line over the bin edges */
    double hx[2 * SPECTRUM_BINS], hy[2 * SPECTRUM_BINS], bw = (hi - lo) / SPECTRUM_BINS;
    for (size_t r = 0; r < SPECTRUM_BINS; r++) {
        hx[2 * r] = r * bw;
        hx[2 * r + 1] = (r + 1) * bw;
        hy[2 * r] = hy[2 * r + 1] = counts[r];
    }
    sl_plot_t *hp = sl_plot_new("Range histogram of M", "range, kN·m", "cycles per working cycle");
    if (hp) {
        sl_plot_add_series(hp, hx, hy, 2 * SPECTRUM_BINS, 1.0, NULL);
        sl_plot_include_y(hp, 0.0);
        rpt_plot_status(d, sl_plot_draw(hp, d->cr, MARGIN + 200.0, y_table - 14.0, PAGE_W - 2 * MARGIN - 200.0, 170.0),
                        "the range histogram");
        sl_plot_free(hp);
    } else {
        rpt_fail(d, "the range histogram");
    }
    y = fmax(y, y_table + 160.0);
    /* the oscillations of the slewing angle (the analysis keeps the first ones) */
    const sl_rainflow_cycle_t *cy = h->oscillation;
    size_t n = h->n_oscillations, shown = 0;
    y = rpt_heading(d, y + 2.0, "Oscillations of the slewing angle q<sub>1</sub>");
    for (size_t k = 0; k < n && shown < 8; k++) {
        double range = fabs(cy[k].to - cy[k].from) * 180.0 / SL_PI;
        if (range < 1e-6) continue;
        snprintf(line, sizeof line, "• %.2f° (from %.2f° to %.2f°), count %.1f, samples %llu … %llu", range,
                 cy[k].from * 180.0 / SL_PI, cy[k].to * 180.0 / SL_PI, cy[k].count,
                 (unsigned long long)cy[k].start, (unsigned long long)cy[k].end);
        y += sl_text(d->cr, MARGIN, y, line, 8.0, SL_ALIGN_LEFT, 0.0);
        shown++;
    }
    if (shown == 0)
        y += sl_text(d->cr, MARGIN, y, "none: the ring does not turn in this cycle", 8.0, SL_ALIGN_LEFT, 0.0);
}

static double paragraph(doc_t *d, double y, const char *markup)
{
    return y + sl_text(d->cr, MARGIN, y, markup, 8.0, SL_ALIGN_LEFT, PAGE_W - 2 * MARGIN) + 4.0;
}

/* ---- sentences from the facts of the run.  Every statement of "Assumptions and limits" and of
 * the annex about what was computed, on which basis and which checks ran is made here from the
 * analysis's results (the candidates' checks by SL_CHECK_* id, has_turning_torque, a_iso_in_life,
 * rating_label, the raceway pass) and from what the input gave (load cases, lubricant, details,
 * the duty's life basis): no sentence is written ahead of the run, so none can disagree with it. */

/* the kinds of fact a candidate has or lacks */
typedef enum {
    HAS_CHECK,        /* a check of kind arg that was made */
    HAS_NOT_VERIFIED, /* a check of kind arg that could not be made for lack of data */
    HAS_RACEWAY,      /* a load distribution was computed (the balls' or the rollers') */
    NO_RACEWAY,
    BALL_RACEWAY,     /* the balls' distribution (raceway_pass.h) */
    RIGID_BALLS,      /* ... decided on rigid rings */
    FLEXIBLE_BALLS,   /* ... decided on the flexible rings of a <structure> */
    ROLLER_RACEWAY,   /* the rollers' slice distribution (roller_pass.h) */
    GENERIC_P0_OF,    /* the generic P0 of the bearing type whose token is arg */
    ON_CURVE,         /* the static check on the maker's curve by the series' rule */
    GENERIC_P0,
    HAS_VDI,
    BOLTS_LIMIT,      /* bolts against a permissible force */
    BOLTS_RIGID,      /* ... the most loaded bolt of a rigid ring on every circle */
    BOLTS_FLEXIBLE,   /* ... a circle's bolt force from the flexible ring of a <structure> */
    NO_BOLTS,
    TWO_CIRCLES,      /* both rings bolted: a second bolt circle */
    HAS_TORQUE,       /* the turning torque was computed */
    NO_TORQUE_Q1,     /* not computed: a working cycle of the duty is measured without Q1 */
    NO_TORQUE_FRICTION, /* not computed: Q1 known throughout, no friction coefficient given */
    NO_GEAR,
    FROM_GEOMETRY     /* ratings from geometry */
} fact_t;

static int has_check(const sl_sizing_t *s, const char *id, int not_verified)
{
    for (size_t k = 0; k < s->n_checks; k++)
        if (strcmp(s->check[k].id, id) == 0 && !s->check[k].not_verified == !not_verified)
            return 1;
    return 0;
}

/* the first working cycle of the duty measured without the slew torque Q1 (sizing_gear.c: then no
 * turning torque), or -1 */
static long torque_unknown_cycle(const sl_sizing_t *s)
{
    for (size_t c = 0; c < s->n_cycles; c++)
        if (s->cycle[c].in_duty && s->cycle[c].torque_unknown)
            return (long)c;
    return -1;
}

static int fact(const sl_sizing_t *s, fact_t f, const char *arg)
{
    const sl_bearing_t *b = s->bearing;
    switch (f) {
    case HAS_CHECK: return has_check(s, arg, 0);
    case HAS_NOT_VERIFIED: return has_check(s, arg, 1);
    case HAS_RACEWAY: return s->raceway != NULL || s->roller != NULL;
    case NO_RACEWAY: return s->raceway == NULL && s->roller == NULL;
    case BALL_RACEWAY: return s->raceway != NULL;
    case RIGID_BALLS: return s->raceway != NULL && !s->raceway->flexible;
    case FLEXIBLE_BALLS: return s->raceway != NULL && s->raceway->flexible;
    case ROLLER_RACEWAY: return s->roller != NULL;
    case GENERIC_P0_OF: return !s->static_on_curve && strcmp(sl_bearing_type_info(b->type)->token, arg) == 0;
    case ON_CURVE: return s->static_on_curve;
    case GENERIC_P0: return !s->static_on_curve;
    case HAS_VDI: return b->has_bolts && b->has_vdi;
    case BOLTS_LIMIT: return b->has_bolts && b->bolt_limit > 0.0;
    case BOLTS_RIGID: return b->has_bolts && b->bolt_limit > 0.0 && !s->bolt_flexible[0] && !s->bolt_flexible[1];
    case BOLTS_FLEXIBLE: return b->has_bolts && (s->bolt_flexible[0] || s->bolt_flexible[1]);
    case NO_BOLTS: return !b->has_bolts;
    case TWO_CIRCLES: return b->has_bolts && b->bolts2.present;
    case HAS_TORQUE: return s->has_turning_torque;
    case NO_TORQUE_Q1: return !s->has_turning_torque && torque_unknown_cycle(s) >= 0;
    case NO_TORQUE_FRICTION: return !s->has_turning_torque && torque_unknown_cycle(s) < 0;
    case NO_GEAR: return !b->has_gear;
    case FROM_GEOMETRY: return s->ratings.from_geometry;
    }
    return 0;
}

/* the candidates for which fact f holds, in words (markup): the one candidate's name, "every
 * candidate", or "k of n candidates (A, B, …)"; "" when none.  Returns how many. */
static size_t who(const sl_report_t *in, fact_t f, const char *arg, char *buf, size_t size)
{
    size_t k = 0;
    for (size_t i = 0; i < in->n_sizing; i++)
        k += fact(&in->sizing[i], f, arg) ? 1 : 0;
    buf[0] = '\0';
    if (k == 0)
        return 0;
    if (in->n_sizing == 1 || k == in->n_sizing) {
        if (in->n_sizing == 1) {
            char name[96];
            rpt_escape(name, sizeof name, in->sizing[0].bearing->name);
            snprintf(buf, size, "<b>%s</b>", name);
        } else {
            snprintf(buf, size, "every candidate");
        }
        return k;
    }
    int n = snprintf(buf, size, "%zu of %zu candidate%s (", k, in->n_sizing, in->n_sizing == 1 ? "" : "s");
    size_t listed = 0;
    for (size_t i = 0; i < in->n_sizing && n > 0 && (size_t)n < size; i++) {
        if (!fact(&in->sizing[i], f, arg))
            continue;
        char name[96];
        rpt_escape(name, sizeof name, in->sizing[i].bearing->name);
        if ((size_t)n + strlen(name) + 16 >= size) {
            n += snprintf(buf + n, size - (size_t)n, ", …");
            break;
        }
        n += snprintf(buf + n, size - (size_t)n, "%s<b>%s</b>", listed++ ? ", " : "", name);
    }
    if (n > 0 && (size_t)n + 2 < size)
        snprintf(buf + n, size - (size_t)n, ")");
    return k;
}

void rpt_life_label(const char *label, char *buf, size_t size)
{
    char esc[64];
    rpt_escape(esc, sizeof esc, label);
    if (esc[0] == 'L' && esc[1] != '\0' && !strchr(esc, ' '))
        snprintf(buf, size, "L<sub>%s</sub>", esc + 1); /* L10m: L with the rest below */
    else
        snprintf(buf, size, "%s", esc);
}

static const sl_sizing_t *shown(const sl_report_t *in)
{
    return in->n_sizing > 0 && in->shown >= 0 ? &in->sizing[in->shown] : NULL;
}

static const char *life_basis_name(sl_life_basis_t b)
{
    return b == SL_LIFE_ISO281 ? "iso281" : b == SL_LIFE_SERVICE_CURVE ? "service-curve" : "rating";
}

void rpt_a_iso_use(const sl_report_t *in, const sl_sizing_t *s, char *buf, size_t size)
{
    const sl_dutycycle_t *dc = in->dutycycle;
    char label[48];
    rpt_life_label(s->rating_label, label, sizeof label);
    if (!s->lube.present) {
        snprintf(buf, size, "a<sub>ISO</sub> not computed (no &lt;lubricant&gt;): the life takes a<sub>1</sub> alone");
        return;
    }
    if (s->a_iso_in_life) {
        snprintf(buf, size, "a<sub>ISO</sub> enters the life (life basis iso281): %s = a<sub>1</sub> a<sub>ISO</sub> "
                 "L<sub>10</sub> with a<sub>ISO</sub> = %.3g%s", label, s->a_iso,
                 s->lube.boundary ? " (κ &lt; 0.1, outside ISO 281: a<sub>ISO</sub> at κ = 0.1 and never above 1)" : "");
        return;
    }
    if (dc->duty.life_basis == SL_LIFE_SERVICE_CURVE)
        snprintf(buf, size, "a<sub>ISO</sub> is information only: it does not enter the life (life basis service-curve: "
                 "the maker's service-life curve, and %s = a<sub>1</sub> L<sub>10</sub> beside it)", label);
    else
        snprintf(buf, size, "a<sub>ISO</sub> is information only: it does not enter the life (life basis %s: %s = "
                 "a<sub>1</sub> L<sub>10</sub>)", life_basis_name(dc->duty.life_basis), label);
}

/* the life as the run computed it, for "Choices of method" */
static void life_method(const sl_report_t *in, char *buf, size_t size)
{
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_duty_t *duty = &dc->duty;
    const sl_sizing_t *s = shown(in);
    char label[48] = "L<sub>10</sub>", ause[600] = "";
    if (s) {
        rpt_life_label(s->rating_label, label, sizeof label);
        rpt_a_iso_use(in, s, ause, sizeof ause);
    }
    int n = snprintf(buf, size, "• Life: NREL DG03 dynamic load, weighted by rolling distance of the slewing angle; "
                     "oscillations to revolutions by %s; cycles of the duty combined by Palmgren–Miner; a<sub>1</sub> = "
                     "%.3g by ISO 281:2007 at %.4g %% reliability. ",
                     duty->dg03_oscillations ? "the NREL DG03 capacity correction (option)"
                                             : "the kinematic rule (θ/180° per oscillation)",
                     s ? s->a1 : 1.0, duty->reliability);
    if (n < 0 || (size_t)n >= size)
        return;
    if (duty->life_basis == SL_LIFE_SERVICE_CURVE)
        n += snprintf(buf + n, size - (size_t)n, "The verdict's life: the maker's service-life curve with the load "
                      "factor f<sub>L</sub> = %.3g (life basis service-curve); the rating life %s beside it. ",
                      duty->life_factor, label);
    else if (duty->life_basis == SL_LIFE_ISO281)
        n += snprintf(buf + n, size - (size_t)n, "The verdict's life: %s = a<sub>1</sub> a<sub>ISO</sub> L<sub>10</sub> "
                      "(life basis iso281). ", label);
    else
        n += snprintf(buf + n, size - (size_t)n, "The verdict's life: the rating life %s = a<sub>1</sub> L<sub>10</sub> "
                      "(life basis rating, as slewing-ring makers rate). ", label);
    if (n > 0 && (size_t)n < size && ause[0])
        snprintf(buf + n, size - (size_t)n, "%s.", ause);
}

void rpt_page_assumptions(doc_t *d)
{
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_sizing_t *sh = shown(in);
    char line[1400], w1[700], w2[700];
    double y = rpt_heading(d, MARGIN, "Assumptions and limits");
    y += sl_text(d->cr, MARGIN, y, "<b>Defaults used</b> (a value the input did not give)", 8.5, SL_ALIGN_LEFT, 0.0) + 2.0;
    if (dc->n_defaults == 0)
        y = paragraph(d, y, "none");
    for (size_t k = 0; k < dc->n_defaults; k++) {
        char esc[200];
        rpt_escape(esc, sizeof esc, dc->defaults[k]);
        snprintf(line, sizeof line, "• %s", esc);
        y = paragraph(d, y, line);
    }
    y += sl_text(d->cr, MARGIN, y + 4.0, "<b>Choices of method</b>", 8.5, SL_ALIGN_LEFT, 0.0) + 6.0;
    size_t n_measured = 0;
    char measured[400] = "";
    for (size_t c = 0; c < dc->n_cycles; c++) {
        if (!dc->measured || !dc->measured[c].present)
            continue;
        char nm[96];
        rpt_escape(nm, sizeof nm, dc->cycle[c].name);
        size_t o = strlen(measured);
        if (o + strlen(nm) + 8 < sizeof measured)
            snprintf(measured + o, sizeof measured - o, "%s'%s'", n_measured ? ", " : "", nm);
        n_measured++;
    }
    if (n_measured < dc->n_cycles)
        y = paragraph(d, y, n_measured ? "• Ring load of the computed cycles: rigid bodies, rigid ground and undercarriage; "
                                         "the digging force acts at the tool point along the direction of the paper's eq. "
                                         "(7); a payload is carried rigidly by its body from the start of the first phase "
                                         "that names it."
                                       : "• Ring load: rigid bodies, rigid ground and undercarriage; the digging force acts "
                                         "at the tool point along the direction of the paper's eq. (7); a payload is "
                                         "carried rigidly by its body from the start of the first phase that names it.");
    if (n_measured) {
        snprintf(line, sizeof line, "• Ring load of the measured cycle%s %s: the file's loads and slewing angle mapped "
                 "to the ring load as given (no model of the machine); what the file does not give (the working "
                 "cycles' page names it) is not computed either.", n_measured > 1 ? "s" : "", measured);
        y = paragraph(d, y, line);
    }
    y = paragraph(d, y, "• Bearing loads: F<sub>a</sub> = −λ<sub>3</sub>, F<sub>r</sub> = hypot(λ<sub>1</sub>, λ<sub>2</sub>), "
                        "M = hypot(λ<sub>4</sub>, λ<sub>5</sub>) at every sample; the slew drive carries the moment "
                        "about the slewing axis.");
    if (in->n_sizing) {
        char w3[8];
        size_t n_curve = who(in, ON_CURVE, NULL, w1, sizeof w1), n_gen = who(in, GENERIC_P0, NULL, w2, sizeof w2);
        int n = snprintf(line, sizeof line, "• Static check%s:",
                         who(in, HAS_RACEWAY, NULL, w3, sizeof w3) ? " in closed form" : "");
        if (n_curve && n > 0)
            n += snprintf(line + n, sizeof line - (size_t)n, " the maker's limiting load curve by the static rule of the "
                          "bearing's series, along the load ray, for %s%s", w1, n_gen ? ";" : "");
        if (n_gen && n > 0 && (size_t)n < sizeof line)
            n += snprintf(line + n, sizeof line - (size_t)n, " C<sub>0a</sub> / P<sub>0</sub> with the generic "
                          "P<sub>0</sub> of the makers' formula (no maker's curve) for %s", w2);
        if (n > 0 && (size_t)n < sizeof line)
            snprintf(line + n, sizeof line - (size_t)n, "; required: the application factor f<sub>s</sub> = %.3g%s.",
                     dc->duty.application_factor, dc->n_loadcases ? ", a load case its own f<sub>stat</sub>" : "");
        y = paragraph(d, y, line);
        if (who(in, RIGID_BALLS, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Raceway load distribution for %s (rigid rings, exact Hertz): every static "
                     "check of the raceway (contact pressure, truncation, case depth) at f<sub>s</sub> × load decides "
                     "the static verdict; the closed form is a cross-check beside it; the life from the element loads "
                     "is information, not the verdict.", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, FLEXIBLE_BALLS, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Raceway load distribution for %s on the flexible rings of the "
                     "&lt;structure&gt; (exact Hertz): every sample screened on rigid rings, the screen's %d largest "
                     "utilisations re-solved on the flexible rings, whose static checks of the raceway (contact "
                     "pressure, truncation, case depth) at f<sub>s</sub> × load decide the static verdict; the closed "
                     "form is a cross-check beside it; the life from the element loads is information, not the "
                     "verdict.", w1, SL_RACEWAY_PASS_CANDIDATES);
            y = paragraph(d, y, line);
        }
        if (who(in, ROLLER_RACEWAY, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Roller raceway load distribution for %s (rigid rings, rollers cut into "
                     "slices, line contact, ISO/TS 16281): every sample solved at f<sub>s</sub> × load; its contact "
                     "pressure, case depth and truncation decide the static verdict; the closed form is a cross-check "
                     "beside it; the life from the roller loads is information, not the verdict.", w1);
            y = paragraph(d, y, line);
        }
        life_method(in, line, sizeof line);
        y = paragraph(d, y, line);
        if (who(in, FROM_GEOMETRY, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Ratings from geometry (ISO 281 Table 4, ISO 76) for %s are a pre-sizing: "
                     "makers' ratings of slewing rings are usually lower (larger osculation, induction-hardened "
                     "raceways); a verdict to sign off needs the maker's C<sub>a</sub>, C<sub>0a</sub> and curves.", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, BOLTS_RIGID, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Fixing bolts of %s: the most loaded bolt of a rigid ring against the "
                     "permissible force; fatigue by rainflow of each working cycle (residue closed as a repeated "
                     "history), Palmgren–Miner on EN 1993-1-9 category 50 (no mean-stress correction).", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, BOLTS_FLEXIBLE, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Fixing bolts of %s on the flexible ring of the &lt;structure&gt;: the "
                     "working force of the most loaded bolt from the flexible ring at each cycle's governing load "
                     "(the bolt force, the load cases and VDI 2230 R5, R8, R12 take it); the fatigue from the rigid "
                     "ring's history (4M/(n D<sub>b</sub>) − F<sub>a</sub>/n), rainflow of each working cycle.", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, HAS_VDI, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Fixing bolts of %s by VDI 2230 Part 1 (annex): assembly preload from "
                     "ν R<sub>p0.2</sub> and α<sub>A</sub>, residual clamp load (R5), working stress (R8), endurance "
                     "of the bolt load's spectrum (R9).", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, TWO_CIRCLES, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Both rings bolted for %s: each bolt circle checked on its own, the most "
                     "loaded bolt 4M/(n D<sub>b</sub>) − F<sub>a</sub>/n with its own n and D<sub>b</sub> and its own "
                     "spectrum; the turning torque passes through both joints (R12 of each circle with all of it); "
                     "the second circle's checks are named by its ring.", w1);
            y = paragraph(d, y, line);
        }
    }
    if (in->structure && in->structure->n_checks)
        y = paragraph(d, y, "• Structural details of the ring: rainflow of each working cycle (residue closed as a "
                            "repeated history), Palmgren–Miner on EN 1993-1-9 curves with the user's stress factors.");

    /* what this run checked, and what it did not, each from the facts above */
    y += sl_text(d->cr, MARGIN, y + 4.0, "<b>Checked in this run</b>", 8.5, SL_ALIGN_LEFT, 0.0) + 6.0;
    char not_checked[16][1000]; /* at most one a kind below (13) */
    size_t n_not = 0;
    if (in->n_sizing == 0)
        snprintf(not_checked[n_not++], sizeof not_checked[0], "• The slewing bearing: not checked: no candidate "
                 "bearing in the input (ring loads only).");
    /* the load cases */
    if (dc->n_loadcases && in->n_sizing) {
        int n = snprintf(line, sizeof line, "• Load cases (test, overload and extreme cases): %zu given (", dc->n_loadcases);
        for (size_t k = 0; k < dc->n_loadcases && n > 0 && (size_t)n < sizeof line - 200; k++) {
            char nm[80];
            rpt_escape(nm, sizeof nm, dc->loadcase[k].name);
            n += snprintf(line + n, sizeof line - (size_t)n, "%s%s, f<sub>stat</sub> %.3g", k ? "; " : "", nm,
                          dc->loadcase[k].fstat);
        }
        size_t k_lc = who(in, HAS_CHECK, SL_CHECK_LOADCASE_STATIC, w1, sizeof w1);
        if (n > 0 && (size_t)n < sizeof line)
            n += snprintf(line + n, sizeof line - (size_t)n, "), each at its own f<sub>stat</sub>: static safety for %s",
                          k_lc ? w1 : "no candidate");
        if (who(in, HAS_CHECK, SL_CHECK_LOADCASE_BOLT_FORCE, w1, sizeof w1) && n > 0 && (size_t)n < sizeof line)
            n += snprintf(line + n, sizeof line - (size_t)n, ", the most loaded bolt for %s", w1);
        if (who(in, HAS_RACEWAY, NULL, w1, sizeof w1) && n > 0 && (size_t)n < sizeof line)
            n += snprintf(line + n, sizeof line - (size_t)n, "; in the raceway checks of the load distribution for "
                          "%s", w1);
        if (n > 0 && (size_t)n < sizeof line)
            snprintf(line + n, sizeof line - (size_t)n, ".");
        y = paragraph(d, y, line);
        if (k_lc < in->n_sizing && who(in, HAS_CHECK, SL_CHECK_SERIES_RULE, w1, sizeof w1))
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• Load cases outside the series' static rule: "
                     "not verified (the maker's calculation) where the candidates table says so.");
    } else if (in->n_sizing) {
        snprintf(not_checked[n_not++], sizeof not_checked[0], "• Test and overload cases (and tipping, breakout, "
                 "impact): not checked: the input gives no &lt;load-case&gt;; the static checks take the working "
                 "cycles%s only.", dc->n_spectra ? " and the load spectra" : "");
    }
    if (in->n_sizing) {
        /* the raceway */
        if (who(in, HAS_RACEWAY, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Raceway load distribution (pressure, truncation%s) for %s.",
                     who(in, HAS_CHECK, SL_CHECK_RACEWAY_CASE_DEPTH, w2, sizeof w2) ? ", case depth" : "", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, NO_RACEWAY, NULL, w1, sizeof w1))
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• The load distribution over the rolling "
                     "elements (ISO/TS 16281 style) and the raceway's contact pressure: not computed (%s: no "
                     "&lt;raceway&gt; geometry); the static verdict there is the closed form.", w1);
        if (who(in, HAS_NOT_VERIFIED, SL_CHECK_RACEWAY_TRUNCATION, w1, sizeof w1))
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• Raceway truncation and case depth: not verified "
                     "(%s: no raceway geometry and no maker's curve): never a pass, the maker must supply the "
                     "data (n/v in the checks).", w1);
        else if (who(in, HAS_NOT_VERIFIED, SL_CHECK_RACEWAY_CASE_DEPTH, w1, sizeof w1))
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• Raceway case depth: not verified (%s: case "
                     "depth or core strength not given): never a pass, the maker must supply them.", w1);
        /* the series' Fr rule */
        if (who(in, HAS_CHECK, SL_CHECK_SERIES_RULE, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• The series' static rule's F<sub>r</sub> limit (F<sub>r</sub> / |F<sub>a</sub>| "
                     "up to 10 %%) for %s.", w1);
            y = paragraph(d, y, line);
        }
        /* the life */
        const sl_sizing_t *s = sh;
        char label[48];
        rpt_life_label(s->rating_label, label, sizeof label);
        if (who(in, HAS_CHECK, SL_CHECK_SERVICE_LIFE, w1, sizeof w1))
            snprintf(line, sizeof line, "• Life by the maker's service-life curve (f<sub>L</sub> = %.3g) against the "
                     "target %.0f h for %s; the rating life %s is shown, not checked.", dc->duty.life_factor,
                     dc->duty.target_hours, w1, label);
        else
            snprintf(line, sizeof line, "• Rating life %s against the target %.0f h%s.", label, dc->duty.target_hours,
                     s->a_iso_in_life ? " (with a<sub>ISO</sub>)" : " (without a<sub>ISO</sub>)");
        y = paragraph(d, y, line);
        /* the lubrication */
        if (dc->has_lubricant) {
            char ause[600];
            rpt_a_iso_use(in, s, ause, sizeof ause);
            snprintf(line, sizeof line, "• Lubrication: κ, e<sub>C</sub>, a<sub>ISO</sub>, the film of the most loaded "
                     "element%s and the relubrication interval from the &lt;lubricant&gt;; %s.",
                     s->lube.has_film ? "" : " (not computed for the bearing shown)", ause);
            y = paragraph(d, y, line);
        } else {
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• Lubrication: not checked: no &lt;lubricant&gt; "
                     "given: no κ, a<sub>ISO</sub>, film or relubrication interval; the life takes no a<sub>ISO</sub>.");
        }
        /* the bolts */
        size_t n_vdi = who(in, HAS_VDI, NULL, w1, sizeof w1);
        if (n_vdi) {
            snprintf(line, sizeof line, "• Fixing bolts by VDI 2230 (working stress R8, residual clamp load R5, "
                     "endurance R9) for %s.", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, BOLTS_LIMIT, NULL, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Fixing bolts: the most loaded bolt against its permissible force%s for %s.",
                     who(in, HAS_CHECK, SL_CHECK_BOLT_FATIGUE_DAMAGE, w2, sizeof w2) ? " and its fatigue damage" : "", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, HAS_CHECK, SL_CHECK_BOLT_STATIC_SAFETY, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Fixing bolts against the maker's limiting load curve of the bolts for %s.", w1);
            y = paragraph(d, y, line);
        }
        if (who(in, NO_BOLTS, NULL, w1, sizeof w1))
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• Fixing bolts: not checked (%s: no "
                     "&lt;bolts&gt; given).", w1);
        /* the turning torque */
        if (who(in, HAS_TORQUE, NULL, w1, sizeof w1)) {
            char t[32] = "";
            if (s->has_turning_torque)
                snprintf(t, sizeof t, "; largest %.4g kN·m", s->torque_max * 1e-3);
            snprintf(line, sizeof line, "• Turning torque: Rothe Erde's friction torque M<sub>R</sub> with the slew "
                     "torque Q<sub>1</sub>, |Q<sub>1</sub> ± M<sub>R</sub>|, for %s%s%s.", w1, t,
                     s->has_turning_torque && s->has_gear_collective ? " (it drives the gear's tooth force)" : "");
            y = paragraph(d, y, line);
        }
        if (who(in, NO_TORQUE_FRICTION, NULL, w1, sizeof w1))
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• Turning (friction) torque: not computed (%s: "
                     "no friction coefficient given)%s.", w1,
                     who(in, HAS_CHECK, SL_CHECK_GEAR_FORCE, w2, sizeof w2) ? "; a gear check there takes Q<sub>1</sub> "
                     "alone" : "");
        if (who(in, NO_TORQUE_Q1, NULL, w1, sizeof w1)) {
            char cycle[96];
            long c = -1;
            int geared = 0; /* sizing_gear.c: such a candidate's gear check is not made either */
            for (size_t i = 0; i < in->n_sizing; i++)
                if (fact(&in->sizing[i], NO_TORQUE_Q1, NULL)) {
                    c = c < 0 ? torque_unknown_cycle(&in->sizing[i]) : c;
                    geared |= in->sizing[i].bearing->has_gear;
                }
            rpt_escape(cycle, sizeof cycle, c >= 0 ? dc->cycle[c].name : "");
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• Turning (friction) torque%s: not computed (%s: "
                     "the working cycle <b>%s</b> is measured without the slew torque Q<sub>1</sub>).",
                     geared ? " and the gear check" : "", w1, cycle);
        }
        /* the gear */
        if (who(in, HAS_CHECK, SL_CHECK_GEAR_FORCE, w1, sizeof w1)) {
            snprintf(line, sizeof line, "• Ring gear: the peak tangential force per pinion against the maker's maximum%s "
                     "for %s.", who(in, HAS_CHECK, SL_CHECK_GEAR_NORMAL, w2, sizeof w2)
                     ? ", the tooth force collective against the maker's normal force" : "", w1);
            y = paragraph(d, y, line);
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• The ring gear and pinion's tooth root and flank "
                     "strength (ISO 6336): not checked; only the maker's permissible tangential forces are.");
        }
        if (who(in, NO_GEAR, NULL, w1, sizeof w1))
            snprintf(not_checked[n_not++], sizeof not_checked[0], "• The ring gear: not checked (%s: no &lt;gear&gt; "
                     "given).", w1);
    }
    if (in->structure && in->structure->n_checks) {
        snprintf(line, sizeof line, "• Structural details of the ring: %zu detail%s, the fatigue damage over the "
                 "target life.", in->structure->n_checks, in->structure->n_checks == 1 ? "" : "s");
        y = paragraph(d, y, line);
    } else {
        snprintf(not_checked[n_not++], sizeof not_checked[0], "• Welds and structural details of the ring: not "
                 "checked (no &lt;detail&gt; given).");
    }
    y += sl_text(d->cr, MARGIN, y + 4.0, "<b>Not checked, and why</b>", 8.5, SL_ALIGN_LEFT, 0.0) + 6.0;
    for (size_t k = 0; k < n_not; k++)
        y = paragraph(d, y, not_checked[k]);
    y = paragraph(d, y, "• The FE of the suspension ring and its companion structure (stiffness, flatness): outside a "
                        "rigid-body model; the stress factors of the structural details come from the user's FE.");
    y = paragraph(d, y, "• Seals and wear: not quantified. Fretting and false brinelling are given no life: "
                        "oscillations below the critical angle fail their check (small_oscillation) unless the duty "
                        "includes periodic full rotations (duty@full-rotations-per-hour, or of 360° in the cycles).");
    (void)y;
}

/* the items of the annex, each where the run used it */
void rpt_page_annex(doc_t *d)
{
    const sl_report_t *in = d->in;
    const sl_dutycycle_t *dc = in->dutycycle;
    const sl_sizing_t *sh = shown(in);
    char w[700], line[2400];
    double y = rpt_heading(d, MARGIN, "Annex: method and sources");
    static const char *const frame[] = {
        "<b>Kinematics</b> (Šalinić et al., eqs. 1–6): A<sub>k</sub> = I + (1 − cos q<sub>k</sub>) ẽ<sub>k</sub>² + ẽ<sub>k</sub> sin q<sub>k</sub>; "
        "ω<sub>i</sub> = A<sup>T</sup>ω<sub>i−1</sub> + q̇<sub>i</sub>e<sub>i</sub>; ε<sub>i</sub> = A<sup>T</sup>ε<sub>i−1</sub> + q̈<sub>i</sub>e<sub>i</sub> "
        "+ q̇<sub>i</sub>(A<sup>T</sup>ω<sub>i−1</sub>) × e<sub>i</sub>; a<sub>C</sub> = a<sub>O</sub> + ε × l<sub>C</sub> + ω × (ω × l<sub>C</sub>).",
        "<b>Ring load</b> (eqs. 7–14): λ<sub>r</sub> = Σ<sub>p</sub> (F<sub>p</sub> − m<sub>p</sub>a<sub>Cp</sub>)·b<sup>V</sup><sub>p,r</sub> "
        "+ (M<sub>p</sub> − I<sub>Cp</sub>ε<sub>p</sub> − ω<sub>p</sub> × I<sub>Cp</sub>ω<sub>p</sub>)·b<sup>ω</sup><sub>p,r</sub>; "
        "F<sub>W</sub> = (0, −F<sub>W</sub> cos(δ+θ<sub>b</sub>), F<sub>W</sub> sin(δ+θ<sub>b</sub>)) in the last body. "
        "Cross-check: Newton–Euler recursion (Luh, Walker &amp; Paul 1980).",
        "<b>Rainflow</b>: ASTM E1049-85 (2017) §5.4.4, three-point; streaming form of McInnes &amp; Meehan, Int. J. "
        "Fatigue 30 (2008).",
    };
    size_t n_computed = 0; /* the model's kinematics and ring load only where a cycle was computed */
    for (size_t c = 0; c < in->dutycycle->n_cycles; c++)
        n_computed += in->dutycycle->measured && in->dutycycle->measured[c].present ? 0 : 1;
    for (size_t k = n_computed ? 0 : 2; k < sizeof frame / sizeof frame[0]; k++)
        y = paragraph(d, y, frame[k]);
    if (!sh) {
        (void)y;
        return;
    }
    if (who(in, FROM_GEOMETRY, NULL, w, sizeof w))
        y = paragraph(d, y, "<b>Ratings from geometry</b>: C<sub>a</sub> = 3.647 b<sub>m</sub> f<sub>c</sub> (cos α)<sup>0.7</sup> tan α "
                            "Z<sup>2/3</sup> D<sub>w</sub><sup>1.4</sup> (ISO 281:2007 §6.1, D<sub>w</sub> &gt; 25.4 mm, b<sub>m</sub> = 1.3, "
                            "f<sub>c</sub> Table 4); C<sub>0a</sub> = f<sub>0</sub> Z D<sub>w</sub>² sin α (ISO 76:2006).");
    y = paragraph(d, y, "<b>Fatigue limit load</b>: C<sub>u</sub> = C<sub>0</sub>/22 (100/D<sub>pw</sub>)<sup>0.5</sup> (ball), "
                        "C<sub>0</sub>/8.2 (100/D<sub>pw</sub>)<sup>0.3</sup> (roller) (ISO 281 Annex B, simplified).");
    int n = snprintf(line, sizeof line, "<b>Equivalent loads</b>: dynamic P = 0.75 F<sub>r</sub> + |F<sub>a</sub>| + "
                     "2 M/D<sub>pw</sub> (NREL DG03); P<sub>e</sub> = (∫P<sup>p</sup>|dθ| / ∫|dθ|)<sup>1/p</sup>");
    /* each bearing type's own generic P0 (bearing.h sl_bearing_type_info: the coefficients the check took) */
    for (int t = 0; t < SL_BEARING_TYPES && n > 0 && (size_t)n < sizeof line; t++) {
        const sl_bearing_type_info_t *ti = sl_bearing_type_info((sl_bearing_type_t)t);
        if (!ti || !who(in, GENERIC_P0_OF, ti->token, w, sizeof w))
            continue;
        char fr[64] = "", src[96];
        if (ti->p0_radial > 0.0)
            snprintf(fr, sizeof fr, " + %.3g F<sub>r</sub>", ti->p0_radial);
        rpt_escape(src, sizeof src, ti->p0_source);
        n += snprintf(line + n, sizeof line - (size_t)n, "; static, for %s, the generic P<sub>0</sub> = |F<sub>a</sub>| + "
                      "%.3g M/D<sub>pw</sub>%s (%s, %s), safety C<sub>0a</sub> / P<sub>0</sub>", w, ti->p0_moment, fr,
                      src, ti->ball ? "ball" : ti->name);
    }
    if (n > 0 && (size_t)n < sizeof line)
        snprintf(line + n, sizeof line - (size_t)n, ".");
    y = paragraph(d, y, line);
    if (who(in, ON_CURVE, NULL, w, sizeof w)) {
        char rules[400] = "";
        size_t o = 0;
        for (size_t i = 0; i < in->n_sizing && o < sizeof rules - 80; i++) {
            const sl_sizing_t *s = &in->sizing[i];
            if (!s->static_on_curve || strstr(rules, s->rule.series))
                continue;
            char src[64];
            rpt_escape(src, sizeof src, s->rule.source);
            o += (size_t)snprintf(rules + o, sizeof rules - o, "%s%s (%c, %s)", o ? ", " : "", s->rule.series,
                                  s->rule.tag, src);
        }
        snprintf(line, sizeof line, "<b>Static rule of the maker's series</b> (standards/maker-static-rules.csv: %s), "
                 "for %s: each combination maps (F<sub>a</sub>, F<sub>r</sub>, M) to the reference load "
                 "(f<sub>a</sub>|F<sub>a</sub>| + f<sub>r</sub>F<sub>r</sub>, f<sub>m</sub>M) on the maker's limiting "
                 "load curve; the safety is the factor along the load ray to the curve, the more favourable "
                 "combination counting; series with an F<sub>r</sub> limit (KD 320, RD 700) neglect F<sub>r</sub> up to "
                 "10 %% of |F<sub>a</sub>| and leave a larger F<sub>r</sub> to the maker's calculation (not verified).",
                 rules, w);
        y = paragraph(d, y, line);
    }
    if (who(in, BALL_RACEWAY, NULL, w, sizeof w)) {
        char flex[1000] = "", wf[700];
        if (who(in, FLEXIBLE_BALLS, NULL, wf, sizeof wf))
            snprintf(flex, sizeof flex, " With the &lt;structure&gt; (for %s) the rigid screen's %d largest "
                     "utilisations are re-solved on the flexible rings (ring.h, a level-1 beam of each ring on its "
                     "structure), and those decide.", wf, SL_RACEWAY_PASS_CANDIDATES);
        snprintf(line, sizeof line, "<b>Raceway load distribution</b> (for %s): rigid rings, gothic arch of two arcs per "
                 "ring; approach of a contact pair δ = |d| − (r<sub>i</sub> + r<sub>o</sub> − D<sub>w</sub>) (Harris &amp; "
                 "Kotzalas; Amasorrain et al. 2003); equilibrium as the unique minimum of U − F·q, U = Σ 2/5 K "
                 "δ<sup>5/2</sup> (Newton with a line search); exact Hertz (complete elliptic integrals), "
                 "Q = K δ<sup>1.5</sup>. Every static check at f<sub>s</sub> × load: p<sub>max</sub> ≤ p<sub>lim</sub> "
                 "(4200 MPa, ISO 76's basis for balls, unless given; derated below 58 HRC by (HRC/58)<sup>2/3</sup>, "
                 "NREL DG03), shown as f<sub>s</sub>(p<sub>lim</sub>/p<sub>max</sub>)<sup>3</sup>; truncation: contact "
                 "angle plus the ellipse's half-angle inside the edge; case depth: the Tresca shear on the contact "
                 "axis (Johnson, Contact Mechanics, eq. 3.21) against the core strength. Life from the element "
                 "loads (information): Lundberg–Palmgren contact ratings Q<sub>c</sub> (ISO/TR 1281-1), equivalent "
                 "element loads per raceway (ISO/TS 16281), raceway lives combined with the exponent 10/9.%s", w, flex);
        y = paragraph(d, y, line);
    }
    if (who(in, ROLLER_RACEWAY, NULL, w, sizeof w)) {
        snprintf(line, sizeof line, "<b>Roller raceway load distribution</b> (for %s): rigid rings, each roller cut "
                 "into slices, line contact q = c l w δ<sup>10/9</sup> (ISO/TS 16281), every sample solved at "
                 "f<sub>s</sub> × load: p<sub>max</sub> ≤ p<sub>lim</sub> (4000 MPa, ISO 76:2006's basis for rollers, unless given), shown as "
                 "f<sub>s</sub>(p<sub>lim</sub>/p<sub>max</sub>)<sup>2</sup>; case depth: the Hertz line contact at each "
                 "row's largest line load, the Tresca shear on its axis (McEwen, Johnson §4.2) against the core "
                 "strength; truncation: the loaded length shifted by the axial play on the raceway's width. Life "
                 "from the roller loads (information): the ISO/TS 16281 slice method.", w);
        y = paragraph(d, y, line);
    }
    char label[48];
    rpt_life_label(sh->rating_label, label, sizeof label);
    n = snprintf(line, sizeof line, "<b>Life</b>: L<sub>10</sub> = (C<sub>a</sub>/P<sub>e</sub>)<sup>p</sup> 10<sup>6</sup> "
                 "revolutions, p = 3 (ball), 10/3 (roller); a<sub>1</sub> = 0.95 [ln(100/R)/ln(100/90)]<sup>2/3</sup> + "
                 "0.05 (ISO 281:2007); %s = a<sub>1</sub>%s L<sub>10</sub> (life basis %s)", label,
                 sh->a_iso_in_life ? " a<sub>ISO</sub>" : "", life_basis_name(dc->duty.life_basis));
    if (dc->duty.dg03_oscillations && n > 0 && (size_t)n < sizeof line)
        n += snprintf(line + n, sizeof line - (size_t)n, "; DG03 option C<sub>a,osc</sub> = C<sub>a</sub> "
                      "(180/θ<sub>e</sub>)<sup>3/10</sup> Z<sup>0.033</sup>");
    if (n > 0 && (size_t)n < sizeof line)
        snprintf(line + n, sizeof line - (size_t)n, ".");
    y = paragraph(d, y, line);
    if (who(in, HAS_CHECK, SL_CHECK_SERVICE_LIFE, w, sizeof w)) {
        snprintf(line, sizeof line, "<b>Service life</b> (life basis service-curve, for %s): the load times f<sub>L</sub> = "
                 "%.3g is placed on the maker's service-life curve of N revolutions (Rothe Erde, service life [V: the "
                 "principle]); a reference load s times inside the curve lasts N (s / f<sub>L</sub>)<sup>p</sup> "
                 "revolutions, p the life exponent of ISO 281 [U]; the reference load by the series' static rule "
                 "[U]; the samples and rows combined by Palmgren–Miner.", w, dc->duty.life_factor);
        y = paragraph(d, y, line);
    }
    if (dc->has_lubricant)
        y = paragraph(d, y, "<b>Lubrication</b>: log log(ν + 0.7) = A − B log T (ASTM D341); ν<sub>1</sub> = 45000 n<sup>−0.83</sup> "
                            "d<sub>m</sub><sup>−0.5</sup> (ISO 281); κ = ν/ν<sub>1</sub>; a<sub>ISO</sub> of ISO 281:2007 eqs. "
                            "(31)–(39); h<sub>min</sub> = 3.63 R<sub>x</sub> U<sup>0.68</sup> G<sup>0.49</sup> W<sup>−0.073</sup> "
                            "(1 − e<sup>−0.68k</sup>) (Hamrock–Dowson); α = k η<sup>s</sup> (AGMA 925).");
    if (who(in, BOLTS_LIMIT, NULL, w, sizeof w) || (in->structure && in->structure->n_checks))
        y = paragraph(d, y, "<b>Fatigue</b>: N = N<sub>ref</sub> (Δσ<sub>C</sub>/Δσ)<sup>m</sup>, m = 3 to 5·10<sup>6</sup>, 5 to the "
                            "cut-off at 10<sup>8</sup> (EN 1993-1-9:2005 §7.1); D = Σ n<sub>i</sub>/N<sub>i</sub> "
                            "(Palmgren–Miner); bolts: F<sub>A</sub> = 4M/(n D<sub>b</sub>) − F<sub>a</sub>/n.");
    if (who(in, HAS_VDI, NULL, w, sizeof w)) {
        snprintf(line, sizeof line, "<b>VDI 2230 Part 1</b> (for %s; [S]: as the secondary literature transcribes it): "
                 "F<sub>M,zul</sub> = ν R<sub>p0.2</sub> A<sub>0</sub> / √(1 + 3 [3/2 d<sub>2</sub>/d<sub>0</sub> "
                 "(P/(π d<sub>2</sub>) + 1.155 μ<sub>G</sub>)]²) (R2); F<sub>M,min</sub> = F<sub>M,zul</sub> / "
                 "α<sub>A</sub> (R1); F<sub>KR</sub> = F<sub>M,min</sub> − (1 − Φ) F<sub>A</sub> − F<sub>Z</sub> ≥ "
                 "F<sub>K,erf</sub> (R5); σ<sub>red</sub> = √(σ<sub>z</sub>² + 3 (k<sub>τ</sub> τ)²) ≤ "
                 "R<sub>p0.2</sub>, k<sub>τ</sub> = 0.5 (R8); σ<sub>a</sub> = Φ (F<sub>A,max</sub> − F<sub>A,min</sub>) "
                 "/ (2 A<sub>s</sub>) against σ<sub>ASV</sub> = 0.85 (150/d + 45) MPa and its S-N line, "
                 "N<sub>D</sub> = 2·10<sup>6</sup> (R9); M<sub>A</sub> = F<sub>M</sub> (0.16 P + 0.58 d<sub>2</sub> "
                 "μ<sub>G</sub> + D<sub>Km</sub>/2 μ<sub>K</sub>); ISO 898-1 strengths; the bolt load of a rigid ring "
                 "F<sub>A</sub> = 4M/(n D<sub>b</sub>) − F<sub>a</sub>/n.", w);
        y = paragraph(d, y, line);
    }
    if (who(in, HAS_TORQUE, NULL, w, sizeof w)) {
        snprintf(line, sizeof line, "<b>Turning torque</b> (for %s; Rothe Erde, Calculation of the frictional torque "
                 "[V]): ball M<sub>R</sub> = μ/2 (4.4 M + F<sub>a</sub> D<sub>L</sub> + 2.2 F<sub>r</sub> D<sub>L</sub> "
                 "1.73), roller M<sub>R</sub> = μ/2 (4.1 M + F<sub>a</sub> D<sub>L</sub> + 2.05 F<sub>r</sub> "
                 "D<sub>L</sub>), D<sub>L</sub> the raceway diameter, ±25 %% by the maker; the slewing drive's torque "
                 "|Q<sub>1</sub> ± M<sub>R</sub>| (at rest |Q<sub>1</sub>| + M<sub>R</sub>).", w);
        y = paragraph(d, y, line);
    }
    if (who(in, HAS_CHECK, SL_CHECK_GEAR_FORCE, w, sizeof w)) {
        snprintf(line, sizeof line, "<b>Ring gear</b> (for %s): tangential force per pinion F<sub>t</sub> = 2 T / "
                 "(d<sub>0</sub> n) of the drive torque T; its peak against the maker's maximum, its collective (time "
                 "and load cycles above the maker's normal force) against the normal.", w);
        y = paragraph(d, y, line);
    }
    y = paragraph(d, y, "<b>Unverified items</b> [U] are used only as flags or behind an explicit option: the critical "
                        "oscillation angle, roller C<sub>0a</sub> from geometry, the relubrication factors, DG03's "
                        "definition of θ.");
    (void)y;
}

/* ---- the load cases and load spectra of the case: a flow of tables over as many pages as
 * they need, with the header row repeated; the same walk counts the pages (draw = 0) for the
 * page plan and draws them.  Rows have a fixed height, so the count needs no text metrics. */

#define FLOW_ROW 12.5                        /* rpt_table's row */
#define FLOW_HEADING 22.0                    /* a page heading */
#define FLOW_TITLE 14.0                      /* a table's title line */
#define FLOW_BOTTOM (PAGE_H - MARGIN - 8.0)
#define FLOW_MAX_COLS 6
#define FLOW_MAX_ROWS 64                     /* rows on one page, header included: more than fit */

typedef struct {
    doc_t *d;
    int draw, pages;
    double y;
} flow_t;

static const char *const CASES_TITLE = "Input: load cases and load spectra";

static void flow_page(flow_t *f)
{
    f->pages++;
    if (f->draw) {
        char title[96];
        snprintf(title, sizeof title, f->pages == 1 ? "%s" : "%s (continued)", CASES_TITLE);
        rpt_new_page(f->d, title, CAIRO_PDF_OUTLINE_ROOT);
        rpt_heading(f->d, MARGIN, title);
    }
    f->y = MARGIN + FLOW_HEADING;
}

/* a table of n_rows rows (row 0 the header; cells NULL when counting) under a title line,
 * split over pages where it must be, the header repeated under "short_title (continued)" */
static void flow_table(flow_t *f, const char *title, const char *short_title, size_t n_cols, const double *widths, const sl_align_t *align,
                       const char *const *cells, size_t n_rows)
{
    size_t next = 1; /* the next body row */
    for (int first = 1; first || next < n_rows; first = 0) {
        if (f->pages == 0 || f->y + FLOW_TITLE + 2.0 * FLOW_ROW > FLOW_BOTTOM)
            flow_page(f);
        size_t fit = (size_t)((FLOW_BOTTOM - f->y - FLOW_TITLE) / FLOW_ROW) - 1; /* body rows */
        if (fit > FLOW_MAX_ROWS - 1)
            fit = FLOW_MAX_ROWS - 1;
        size_t k = n_rows - next < fit ? n_rows - next : fit;
        if (f->draw && cells) {
            char line[300];
            if (first) snprintf(line, sizeof line, "%s", title);
            else snprintf(line, sizeof line, "%s (continued)", short_title);
            sl_text(f->d->cr, MARGIN, f->y, line, 8.5, SL_ALIGN_LEFT, 0.0);
            const char *part[FLOW_MAX_ROWS * FLOW_MAX_COLS];
            for (size_t c = 0; c < n_cols; c++)
                part[c] = cells[c];
            for (size_t r = 0; r < k; r++)
                for (size_t c = 0; c < n_cols; c++)
                    part[(r + 1) * n_cols + c] = cells[(next + r) * n_cols + c];
            rpt_table(f->d->cr, f->y + FLOW_TITLE, n_cols, widths, align, part, k + 1);
        }
        f->y += FLOW_TITLE + (double)(k + 1) * FLOW_ROW + 8.0;
        next += k;
    }
}

/* what a load case gives: the ring load, or the pose's payload, tool force and factors */
static void loadcase_given(const sl_dutycycle_t *dc, const sl_loadcase_t *lc, char *buf, size_t size)
{
    if (lc->kind == SL_LOADCASE_LOADS) {
        snprintf(buf, size, "F<sub>a</sub> %.4g kN, F<sub>r</sub> %.4g kN, M %.4g kN·m at %.3g°", lc->fa * 1e-3,
                 lc->fr * 1e-3, lc->m * 1e-3, lc->moment_angle * 180.0 / SL_PI);
        return;
    }
    char payload[96] = "no payload";
    if (lc->payload >= 0 && (size_t)lc->payload < dc->machine.n_payloads) {
        char nm[48];
        rpt_escape(nm, sizeof nm, dc->machine.payload[lc->payload].name);
        snprintf(payload, sizeof payload, "%s × %.3g", nm, lc->payload_factor);
    }
    snprintf(buf, size, "%s; tool %.4g kN; masses × %.3g", payload, lc->tool_force * 1e-3, lc->mass_factor);
}

static void flow_loadcases(flow_t *f)
{
    const sl_dutycycle_t *dc = f->d->in->dutycycle;
    size_t rows = dc->n_loadcases + 1;
    double w[5] = {70.0, 30.0, 30.0, 165.0, PAGE_W - 2 * MARGIN - 295.0};
    sl_align_t a[5] = {SL_ALIGN_LEFT, SL_ALIGN_LEFT, SL_ALIGN_RIGHT, SL_ALIGN_LEFT, SL_ALIGN_LEFT};
    const char *short_title = "<b>Load cases</b>";
    const char *title = "<b>Load cases</b>: a ring load given (F<sub>a</sub> + pressing down) or a pose "
                        "(payload × factor; tool force; mass factor), static";
    if (!f->draw) {
        flow_table(f, title, short_title, 5, w, a, NULL, rows);
        return;
    }
    const char **cells = calloc(rows * 5, sizeof *cells);
    char (*text)[200] = calloc(rows * 5, sizeof *text);
    if (!cells || !text) {
        free(cells);
        free(text);
        rpt_fail(f->d, "the table of the load cases");
        flow_table(f, title, short_title, 5, w, a, NULL, rows); /* the pages still follow the plan */
        return;
    }
    const char *head[5] = {"load case", "kind", "f<sub>stat</sub>", "given", "purpose"};
    for (int c = 0; c < 5; c++) cells[c] = head[c];
    for (size_t k = 0; k < dc->n_loadcases; k++) {
        const sl_loadcase_t *lc = &dc->loadcase[k];
        char (*row)[200] = &text[(k + 1) * 5];
        rpt_escape_fit(f->d->cr, row[0], 200, lc->name, w[0] - 8.0, 7.5);
        snprintf(row[1], 200, lc->kind == SL_LOADCASE_LOADS ? "loads" : "pose");
        snprintf(row[2], 200, "%.3g", lc->fstat);
        loadcase_given(dc, lc, row[3], 200);
        rpt_escape_fit(f->d->cr, row[4], 200, lc->purpose[0] ? lc->purpose : "—", w[4] - 8.0, 7.5);
        for (int c = 0; c < 5; c++) cells[(k + 1) * 5 + c] = row[c];
    }
    flow_table(f, title, short_title, 5, w, a, cells, rows);
    free(cells);
    free(text);
}

/* a load spectrum as given: its rows of Fa, Fr, M and revolutions per hour */
static void flow_spectrum(flow_t *f, size_t k)
{
    const sl_dutycycle_t *dc = f->d->in->dutycycle;
    const sl_spectrum_t *sp = &dc->spectrum[k];
    double share = 0.0;
    for (size_t u = 0; u < dc->duty.n_uses; u++)
        if (dc->duty.use[u].cycle == (size_t)-1 && dc->duty.use[u].spectrum == k)
            share += dc->duty.use[u].share;
    char title[300], short_title[160], name[96], used[64];
    rpt_escape(name, sizeof name, sp->name);
    if (share > 0.0) snprintf(used, sizeof used, "%.4g %% of the duty's operating time", 100.0 * share);
    else snprintf(used, sizeof used, "not used by the duty");
    snprintf(title, sizeof title, "load spectrum <b>%s</b>: F<sub>a</sub>, F<sub>r</sub>, M, revolutions per hour "
             "of the spectrum (%zu row%s; %s)", name, sp->n_rows, sp->n_rows == 1 ? "" : "s", used);
    snprintf(short_title, sizeof short_title, "load spectrum <b>%s</b>", name);
    size_t rows = sp->n_rows + 1;
    double w[5] = {40.0, 80.0, 80.0, 80.0, 100.0};
    sl_align_t a[5] = {SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT, SL_ALIGN_RIGHT};
    if (!f->draw) {
        flow_table(f, title, short_title, 5, w, a, NULL, rows);
        return;
    }
    const char **cells = calloc(rows * 5, sizeof *cells);
    char (*text)[32] = calloc(rows * 5, sizeof *text);
    if (!cells || !text) {
        free(cells);
        free(text);
        rpt_fail(f->d, "the table of a load spectrum");
        flow_table(f, title, short_title, 5, w, a, NULL, rows);
        return;
    }
    const char *head[5] = {"row", "F<sub>a</sub> kN", "F<sub>r</sub> kN", "M kN·m", "revolutions/h"};
    for (int c = 0; c < 5; c++) cells[c] = head[c];
    for (size_t r = 0; r < sp->n_rows; r++) {
        const sl_spectrum_row_t *sr = &sp->row[r];
        char (*row)[32] = &text[(r + 1) * 5];
        snprintf(row[0], 32, "%zu", r + 1);
        snprintf(row[1], 32, "%.4g", sr->fa * 1e-3);
        snprintf(row[2], 32, "%.4g", sr->fr * 1e-3);
        snprintf(row[3], 32, "%.4g", sr->m * 1e-3);
        snprintf(row[4], 32, "%.4g", sr->revolutions_per_hour);
        for (int c = 0; c < 5; c++) cells[(r + 1) * 5 + c] = row[c];
    }
    flow_table(f, title, short_title, 5, w, a, cells, rows);
    free(cells);
    free(text);
}

static int flow_cases(doc_t *d, int draw)
{
    const sl_dutycycle_t *dc = d->in->dutycycle;
    flow_t f = {.d = d, .draw = draw};
    if (dc->n_loadcases)
        flow_loadcases(&f);
    for (size_t k = 0; k < dc->n_spectra; k++)
        flow_spectrum(&f, k);
    return f.pages;
}

int rpt_cases_pages(const sl_report_t *in)
{
    doc_t d = {.in = in};
    return flow_cases(&d, 0);
}

void rpt_draw_cases(doc_t *d)
{
    flow_cases(d, 1);
}

/* ---- the title block: a boxed grid as engineering drawings and documents carry it, the
 * signature fields drawn and left blank */

typedef struct {
    const char *label, *value;
    double x, w;                /* fractions of the block's width */
} title_cell_t;

static void title_cell(doc_t *d, double x0, double y, double width, double h, const title_cell_t *c)
{
    cairo_t *cr = d->cr;
    double x = x0 + c->x * width, w = c->w * width;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.5);
    cairo_rectangle(cr, x, y, w, h);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    sl_text(cr, x + 3.0, y + 1.5, c->label, 6.0, SL_ALIGN_LEFT, 0.0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (c->value && c->value[0]) {
        char buf[400];
        rpt_escape_fit(cr, buf, sizeof buf, c->value, w - 6.0, 9.0);
        sl_text(cr, x + 3.0, y + 9.5, buf, 9.0, SL_ALIGN_LEFT, 0.0);
    }
}

void rpt_title_block(doc_t *d)
{
    const sl_dutycycle_t *dc = d->in->dutycycle;
    if (!dc->has_document)
        return;
    const sl_document_t *doc = &dc->document;
    const double h = 24.0, width = PAGE_W - 2 * MARGIN, y = PAGE_H - MARGIN - 3.0 * h - 4.0;
    char sheet[32], date[16];
    snprintf(sheet, sizeof sheet, "1 of %d", d->n_pages);
    snprintf(date, sizeof date, "%s", doc->date);
    if (!date[0]) { /* not given: the report's own date (the schema's default) */
        struct tm tm;
        time_t t = d->in->date;
        gmtime_r(&t, &tm);
        strftime(date, sizeof date, "%Y-%m-%d", &tm);
    }
    const title_cell_t cells[] = {
        {"project", doc->project, 0.0, 0.55},       {"document number", doc->number, 0.55, 0.30},
        {"revision", doc->revision, 0.85, 0.15},
        {"prepared", doc->prepared, 0.0, 0.25},     {"checked", doc->checked, 0.25, 0.25},
        {"approved", doc->approved, 0.50, 0.25},    {"date", date, 0.75, 0.25},
        {"signature", "", 0.0, 0.25},               {"signature", "", 0.25, 0.25},
        {"signature", "", 0.50, 0.25},              {"sheet", sheet, 0.75, 0.25},
    };
    const int row_of[] = {0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
    for (size_t k = 0; k < sizeof cells / sizeof cells[0]; k++)
        title_cell(d, MARGIN, y + row_of[k] * h, width, h, &cells[k]);
    cairo_set_line_width(d->cr, 1.2); /* the frame */
    cairo_rectangle(d->cr, MARGIN, y, width, 3.0 * h);
    cairo_stroke(d->cr);
}
