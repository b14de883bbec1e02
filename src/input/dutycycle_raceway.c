/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle_raceway.c — the <raceway> of a <bearing>: the raceway's geometry and material for
 * the load distribution of raceway.h (conformities, clearance, the groove's edge angles,
 * hardness, case depth, core strength, elastic constants, pressure limit, row distance, the
 * rotating ring).  Dw, Z, the rows, alpha0 come from the bearing's <geometry> and Dpw from the
 * bearing, never twice.  Every value is checked here (range, naming the attribute) and then by
 * sl_raceway_model_init; every default used is noted.  Also the one check between the
 * lubricant's old conformity attribute and the raceways' (dcx_check_conformity). */
#include "dutycycle_internal.h"

#include "base.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* the stress units of a raceway (the schema's stressUnit) */
static int stress_unit(loader_t *ld, const xmlNode *node, const char *field, double *scale)
{
    char buf[16];
    int present, st;
    *scale = 1.0;
    if ((st = dcx_attr_string(ld, node, field, "stress-unit", buf, sizeof buf, &present)) || !present)
        return st;
    *scale = sl_unit_factor(SL_UNIT_PRESSURE, buf);
    if (*scale != 0.0 && strcmp(buf, "kPa") != 0 && strcmp(buf, "bar") != 0) /* the schema's three */
        return SL_OK;
    return dcx_fail(ld, node, "%sstress-unit: unknown unit '%s' (Pa, MPa or GPa)", field, buf);
}

/* an optional attribute in (lo, hi] (or [lo, hi] when closed_lo), scaled; 0 when absent */
static int ranged(loader_t *ld, const xmlNode *node, const char *field, const char *name, double scale,
                  double lo, double hi, int closed_lo, const char *unit, double unit_scale, double *out, int *present)
{
    int st = dcx_attr_number(ld, node, field, name, out, present);
    if (st || !*present) {
        *out = 0.0;
        return st;
    }
    *out *= scale;
    if ((closed_lo ? *out >= lo : *out > lo) && *out <= hi)
        return SL_OK;
    const char *sp = unit[0] ? " " : "";
    return dcx_fail(ld, node, "%s%s: %g%s%s is out of range; allowed: %s%g ... %g%s%s", field, name, *out / unit_scale,
                    sp, unit, closed_lo ? "" : "above ", lo / unit_scale, hi / unit_scale, sp, unit);
}


/* a field table of ranged attributes, read in its order: each optional, scaled to SI, in range */
typedef struct {
    const char *name;
    double scale;       /* SI per the element's unit */
    double lo, hi;
    int closed_lo;      /* 1: [lo, hi], else (lo, hi] */
    const char *unit;   /* as the message shows the value, unit_scale SI per unit */
    double unit_scale;
    double *out;        /* 0 when absent */
    int *present;
} ranged_t;

static int read_ranged(loader_t *ld, const xmlNode *node, const char *field, const ranged_t *t, size_t n)
{
    int st = SL_OK;
    for (size_t k = 0; k < n && st == SL_OK; k++)
        st = ranged(ld, node, field, t[k].name, t[k].scale, t[k].lo, t[k].hi, t[k].closed_lo, t[k].unit,
                    t[k].unit_scale, t[k].out, t[k].present);
    return st;
}

/* the defaults a raceway used, each noted once: the note of every entry not given */
typedef struct {
    int given;
    const char *note;
} default_note_t;

static void note_defaults(loader_t *ld, const default_note_t *t, size_t n)
{
    for (size_t k = 0; k < n; k++)
        if (!t[k].given)
            dcx_note_default(ld, "%s", t[k].note); /* said once (dcx_note_into): eight candidates, one note */
}

/* a keyword attribute: the index of its value in names (def when absent) */
static int keyword(loader_t *ld, const xmlNode *node, const char *field, const char *name, const char *const *names,
                   int n, int def, int *out, int *present)
{
    char buf[16] = "";
    int st = dcx_attr_string(ld, node, field, name, buf, sizeof buf, present);
    *out = def;
    if (st || !*present)
        return st;
    for (int k = 0; k < n; k++)
        if (strcmp(buf, names[k]) == 0) {
            *out = k;
            return SL_OK;
        }
    return dcx_fail(ld, node, "%s%s: '%s' is not one of the allowed values", field, name, buf);
}

/* the rows of the bearing type in raceway.h's sense: four-point 1, double-row (eight-point) 2 */
static int raceway_rows(loader_t *ld, const xmlNode *node, const sl_bearing_t *b, const char *field, int *out)
{
    if (!sl_bearing_is_ball(b->type))
        return dcx_fail(ld, node, "%s <raceway> is given for a %s bearing: the load distribution of roller "
                        "bearings (line contact by slices) is not built yet; only four-point-ball and "
                        "double-row-ball take a <raceway>", field, sl_bearing_type_name(b->type));
    if (!b->has_geometry)
        return dcx_fail(ld, node, "%s <raceway> needs the bearing's <geometry> (element-diameter, "
                        "elements-per-row, rows, contact-angle), which it does not repeat", field);
    int rows = b->type == SL_BEARING_DOUBLE_ROW_BALL ? 2 : 1;
    if (b->rows != rows)
        return dcx_fail(ld, node, "%s <raceway>: the raceway model of a %s bearing has %d row%s of balls, "
                        "but <geometry>@rows is %d", field, sl_bearing_type_name(b->type), rows, rows > 1 ? "s" : "",
                        b->rows);
    *out = rows;
    return SL_OK;
}

/* the raceway's material over the rolling element's diameter dw, the same for ball and roller
 * raceways: hardness (with its scale, in the hardness factor's range, raceway.h), case depth up to
 * dw, core Rp0.2 100 ... 2000 MPa */
static int read_case_material(loader_t *ld, const xmlNode *node, const char *f, double ls, double ss, double dw,
                              double *hardness, sl_raceway_hardness_scale_t *scale, double *case_depth,
                              double *core_yield)
{
    static const char *const scales[] = {"HV", "HRC"};
    int kind, present, has_scale, st;
    if ((st = keyword(ld, node, f, "hardness-scale", scales, 2, 0, &kind, &has_scale)) ||
        (st = dcx_attr_number(ld, node, f, "hardness", hardness, &present)))
        return st;
    *scale = (sl_raceway_hardness_scale_t)kind;
    if (present && !has_scale)
        return dcx_fail(ld, node, "%shardness-scale: is required with hardness (HV or HRC)", f);
    if (!present && has_scale)
        return dcx_fail(ld, node, "%shardness-scale: says what hardness is, and hardness is not given", f);
    if (present && kind == SL_RACEWAY_HRC && !(*hardness >= 20.0 && *hardness <= 70.0))
        return dcx_fail(ld, node, "%shardness: %g HRC is out of range; allowed: 20 ... 70 HRC", f, *hardness);
    if (present && kind == SL_RACEWAY_HV && !(*hardness >= 100.0 && *hardness <= 1000.0))
        return dcx_fail(ld, node, "%shardness: %g HV is out of range; allowed: 100 ... 1000 HV", f, *hardness);
    sl_raceway_hardness_t hf; /* the hardness factor's range (raceway.h) */
    sl_diag_t hd;
    if (present && sl_raceway_hardness_of(*hardness, *scale, &hf, &hd) != SL_OK)
        return dcx_fail(ld, node, "%shardness: %s", f, hd.message + strlen("raceway: "));
    /* case depth up to the element diameter; core Rp0.2 100 ... 2000 MPa */
    if ((st = ranged(ld, node, f, "case-depth", ls, 0.0, dw, 0, "mm", 1e-3, case_depth, &present)) ||
        (st = ranged(ld, node, f, "core-strength", ss, 100e6, 2000e6, 1, "MPa", 1e6, core_yield, &present)))
        return st;
    return SL_OK;
}

/* the elastic constants' default, the same for ball and roller raceways */
static const char steel_note[] = "raceway: steel E = 207 GPa and nu = 0.3 (the ISO 76 basis) where youngs-modulus or "
                                 "poisson-ratio is not given";

/* the raceway's length, angle and stress units */
static int raceway_units(loader_t *ld, const xmlNode *node, const char *f, double *ls, double *as, double *ss)
{
    int st;
    if ((st = dcx_attr_unit(ld, node, f, "unit", SL_UNIT_LENGTH, ls)) ||
        (st = dcx_attr_unit(ld, node, f, "angle-unit", SL_UNIT_ANGLE, as)))
        return st;
    return stress_unit(ld, node, f, ss);
}

/* steel-like E and nu, the contact pressure limit, the first element's angle (ball and roller
 * raceways); given[0 .. 2] tell which of E, nu and the limit were given */
static int read_elastic(loader_t *ld, const xmlNode *node, const char *f, double ss, double as, double *youngs,
                        double *poisson, double *limit, double *first_angle, int given[3])
{
    int present;
    const ranged_t t[] = {
        {"youngs-modulus", ss, 50e9, 500e9, 1, "GPa", 1e9, youngs, &given[0]},
        {"poisson-ratio", 1.0, 0.0, 0.49, 0, "", 1.0, poisson, &given[1]},
        {"pressure-limit", ss, 1000e6, 6000e6, 1, "MPa", 1e6, limit, &given[2]},
        {"first-ball-angle", as, -2.0 * SL_PI, 2.0 * SL_PI, 1, "deg", SL_PI / 180.0, first_angle, &present},
    };
    return read_ranged(ld, node, f, t, sizeof t / sizeof t[0]);
}

/* one <row> of a roller <raceway>: its kind and the data it gives over the geometry's */
static int read_roller_row(loader_t *ld, const xmlNode *node, const char *f, int crossed, sl_roller_geometry_t *g,
                           int *given_radial)
{
    static const char *const kinds[] = {"axial", "retaining", "radial", "crossed"};
    int kind, present, st;
    if ((st = keyword(ld, node, f, "kind", kinds, 4, 0, &kind, &present)))
        return st;
    if (!present)
        return dcx_fail(ld, node, "%srow@kind: is required (axial, retaining, radial or crossed)", f);
    if (crossed != (kind == SL_ROLLER_ROW_CROSSED))
        return dcx_fail(ld, node, "%srow@kind: '%s' is not a row of a %s bearing (%s)", f, kinds[kind],
                        crossed ? "crossed-roller" : "three-row-roller", crossed ? "crossed" : "axial, retaining, radial");
    sl_roller_row_t *w = &g->row[crossed ? 0 : kind];
    double ls, v;
    if ((st = dcx_attr_unit(ld, node, f, "unit", SL_UNIT_LENGTH, &ls)))
        return st;
    static const char *const len_names[] = {"roller-diameter", "roller-length", "pitch-diameter", "clearance", "height",
                                            "raceway-width", "axial-play"};
    double *dest[] = {&w->roller_diameter, &w->roller_length, &w->pitch_diameter, &w->clearance, &w->height,
                      &w->raceway_width, &w->axial_play};
    for (int k = 0; k < 7; k++) {
        if ((st = dcx_attr_number(ld, node, f, len_names[k], &v, &present)))
            return st;
        if (!present)
            continue;
        v *= ls;
        if (k < 3 && !(v > 0.0 && v <= 20.0))
            return dcx_fail(ld, node, "%srow@%s: %g mm is out of range; allowed: above 0 ... 20000 mm", f, len_names[k],
                            v * 1e3);
        if (k == 3 && !(fabs(v) <= 5e-3))
            return dcx_fail(ld, node, "%srow@clearance: %g mm is out of range; allowed: -5 ... 5 mm", f, v * 1e3);
        if (k == 4 && !(fabs(v) <= 2.0))
            return dcx_fail(ld, node, "%srow@height: %g mm is out of range; allowed: -2000 ... 2000 mm", f, v * 1e3);
        if (k >= 5 && !((k == 5 ? v > 0.0 : v >= 0.0) && v <= 2.0)) /* the width above 0, the play from 0; 2 m */
            return dcx_fail(ld, node, "%srow@%s: %g mm is out of range; allowed: %s0 ... 2000 mm", f, len_names[k],
                            v * 1e3, k == 5 ? "above " : "");
        if (k == 6)
            w->has_axial_play = 1;
        *dest[k] = v;
    }
    if ((st = dcx_attr_number(ld, node, f, "rollers", &v, &present)))
        return st;
    if (present) {
        if (v == 0.0)
            return dcx_fail(ld, node, "%srow@rollers: the %s row has no rollers (rollers = 0)", f, kinds[kind]);
        if (!(v == floor(v) && v >= 3 && v <= SL_ROLLER_MAX_ROLLERS))
            return dcx_fail(ld, node, "%srow@rollers: %g is out of range; allowed: 3 ... %d (a whole number)", f, v,
                            SL_ROLLER_MAX_ROLLERS);
        w->rollers = (int)v;
    }
    if (kind == SL_ROLLER_ROW_RADIAL)
        *given_radial = 1;
    return SL_OK;
}

/* a roller raceway takes its rollers from the bearing's <geometry>, none of a ball raceway's data,
 * and no <structure> (the slice model's rings are rigid, roller.h: it would be ignored) */
static int refuse_ball_data(loader_t *ld, const xmlNode *node, const sl_bearing_t *b, const char *bf, const char *f)
{
    static const char *const ball_only[] = {"conformity-inner", "conformity-outer", "clearance", "clearance-kind",
                                            "edge-angle-inner", "edge-angle-outer", "row-distance"};
    if (!b->has_geometry)
        return dcx_fail(ld, node, "%s <raceway> needs the bearing's <geometry> (element-diameter, roller-length, "
                        "elements-per-row, contact-angle), which it does not repeat", bf);
    for (size_t k = 0; k < sizeof ball_only / sizeof ball_only[0]; k++)
        if (xmlHasProp(node, (const xmlChar *)ball_only[k]))
            return dcx_fail(ld, node, "%s%s: belongs to a ball raceway; a %s bearing gives its rows' data "
                            "(clearance per <row>)", f, ball_only[k], sl_bearing_type_name(b->type));
    if (dcx_child(node, "structure"))
        return dcx_fail(ld, dcx_child(node, "structure"), "%s <raceway><structure>: flexible rings are modelled for "
                        "ball raceways only; the %s bearing's roller slices sit on rigid rings: drop the structure",
                        bf, sl_bearing_type_name(b->type));
    return SL_OK;
}

/* the rows the <geometry> gives: the crossed row, or both axial rows of a three-row ring */
static void roller_rows_of_geometry(const sl_bearing_t *b, sl_roller_geometry_t *g)
{
    int crossed = b->type == SL_BEARING_CROSSED_ROLLER;
    memset(g, 0, sizeof *g);
    g->arrangement = crossed ? SL_ROLLER_CROSSED : SL_ROLLER_THREE_ROW;
    g->contact_angle = crossed ? b->contact_angle : 0.0;
    sl_roller_row_t from_geometry = {b->element_diameter, b->roller_length, b->elements_per_row, b->pitch_diameter,
                                     0, 0, 0, 0, 0};
    g->row[0] = from_geometry;
    if (!crossed)
        g->row[1] = from_geometry;
}

/* the rollers' profile (roller.h): its kind, the edge radius up to half the roller length, the
 * crown radius (crowned only, above Dwe ... 1 km), the logarithmic profile's design load, the slices */
static int read_roller_profile(loader_t *ld, const xmlNode *node, const char *f, double ls, const sl_bearing_t *b,
                               sl_roller_geometry_t *g, int *has_profile)
{
    static const char *const profiles[] = {"straight", "crowned", "logarithmic"};
    int kind, has_edge, has_crown, has_load, st;
    if ((st = keyword(ld, node, f, "profile", profiles, 3, 0, &kind, has_profile)))
        return st;
    g->profile = (sl_roller_profile_kind_t)kind;
    const ranged_t t[] = {
        {"edge-radius", ls, 0.0, 0.5 * b->roller_length, 1, "mm", 1e-3, &g->edge_radius, &has_edge},
        {"crown-radius", ls, b->element_diameter, 1000.0, 0, "mm", 1e-3, &g->crown_radius, &has_crown},
    };
    if ((st = read_ranged(ld, node, f, t, 2)))
        return st;
    if (has_crown && g->profile != SL_ROLLER_CROWNED)
        return dcx_fail(ld, node, "%scrown-radius: belongs to profile=\"crowned\"", f);
    if (!has_crown && g->profile == SL_ROLLER_CROWNED)
        return dcx_fail(ld, node, "%scrown-radius: is required with profile=\"crowned\"", f);
    if ((st = ranged(ld, node, f, "profile-load", 1.0, 0.0, 1e8, 0, "N", 1.0, &g->profile_load, &has_load)))
        return st;
    if (has_load && g->profile != SL_ROLLER_LOGARITHMIC)
        return dcx_fail(ld, node, "%sprofile-load: belongs to profile=\"logarithmic\"", f);
    double v;
    int present;
    if ((st = dcx_attr_number(ld, node, f, "slices", &v, &present)))
        return st;
    if (present && !(v == floor(v) && v >= 1 && v <= SL_ROLLER_MAX_SLICES))
        return dcx_fail(ld, node, "%sslices: %g is out of range; allowed: 1 ... %d (a whole number)", f, v,
                        SL_ROLLER_MAX_SLICES);
    g->slices = present ? (int)v : 0;
    return SL_OK;
}

/* the <row>s' data over the geometry's; a three-row ring's radial row is required */
static int read_roller_rows(loader_t *ld, const xmlNode *node, const char *bf, const char *f, sl_roller_geometry_t *g)
{
    int crossed = g->arrangement == SL_ROLLER_CROSSED, given_radial = 0, st;
    for (const xmlNode *c = node->children; c; c = c->next)
        if (dcx_is_element(c, "row") && (st = read_roller_row(ld, c, f, crossed, g, &given_radial)))
            return st;
    if (!crossed && !given_radial)
        return dcx_fail(ld, node, "%s <raceway> of a three-row-roller bearing needs <row kind=\"radial\"> (its "
                        "rollers, roller-diameter, roller-length, pitch-diameter): the geometry gives the axial rows", bf);
    return SL_OK;
}

/* the slice model's own checks of the geometry (sl_roller_model_init) */
static int check_roller_model(loader_t *ld, const xmlNode *node, const char *bf, const sl_roller_geometry_t *g)
{
    sl_roller_model_t *m = malloc(sizeof *m);
    if (!m)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, xmlGetLineNo(node), "%s out of memory", bf);
    sl_diag_t inner;
    int st = sl_roller_model_init(m, g, &inner);
    free(m);
    if (st != SL_OK)
        return dcx_fail(ld, node, "%s %s", bf, inner.message);
    return SL_OK;
}

/* the <raceway> of a crossed-roller or three-row-roller bearing (roller.h): the geometry's
 * rollers for the crossed row and both axial rows, the <row>s' data over them (the radial row's
 * required), the profile, slices and material */
static int read_roller_raceway(loader_t *ld, const xmlNode *node, sl_bearing_t *b, const char *bf, const char *f)
{
    static const char *const rings[] = {"inner", "outer"};
    sl_roller_geometry_t *g = &b->roller;
    double ls, as, ss;
    int kind, given[3], has_ring, has_profile, st;
    if ((st = refuse_ball_data(ld, node, b, bf, f)))
        return st;
    roller_rows_of_geometry(b, g);
    if ((st = raceway_units(ld, node, f, &ls, &as, &ss)) ||
        (st = read_roller_profile(ld, node, f, ls, b, g, &has_profile)) ||
        (st = read_elastic(ld, node, f, ss, as, &g->youngs_modulus, &g->poisson_ratio, &g->pressure_limit,
                           &g->first_roller_angle, given)) ||
        (st = keyword(ld, node, f, "rotating-ring", rings, 2, 0, &kind, &has_ring)))
        return st;
    g->rotating_ring = (sl_raceway_rotating_t)kind;
    if ((st = read_case_material(ld, node, f, ls, ss, b->element_diameter, &g->hardness, &g->hardness_scale,
                                 &g->case_depth, &g->core_yield)) ||
        (st = read_roller_rows(ld, node, bf, f, g)) || (st = check_roller_model(ld, node, bf, g)))
        return st;
    const default_note_t notes[] = {
        {given[0] && given[1], steel_note},
        {given[2], "raceway: roller contact pressure limit 4000 MPa (ISO 76:2006, rollers) where pressure-limit is "
                   "not given"},
        {has_profile, "raceway: straight rollers (no crown) where profile is not given"},
        {has_ring, "raceway: the inner ring rotates (ISO/TS 16281 equivalent slice loads) where rotating-ring "
                   "is not given"},
    };
    note_defaults(ld, notes, sizeof notes / sizeof notes[0]);
    b->has_roller_raceway = 1;
    return SL_OK;
}

/* a ball raceway takes none of a roller raceway's data */
static int refuse_roller_data(loader_t *ld, const xmlNode *node, const char *bf, const char *f)
{
    static const char *const roller_only[] = {"profile", "edge-radius", "crown-radius", "profile-load", "slices"};
    for (size_t k = 0; k < sizeof roller_only / sizeof roller_only[0]; k++)
        if (xmlHasProp(node, (const xmlChar *)roller_only[k]))
            return dcx_fail(ld, node, "%s%s: belongs to a roller raceway (crossed-roller, three-row-roller)", f,
                            roller_only[k]);
    if (dcx_child(node, "row"))
        return dcx_fail(ld, node, "%s <raceway><row>: belongs to a roller raceway; a ball raceway's rows are "
                        "<geometry>@rows and row-distance", bf);
    return SL_OK;
}

/* conformity f = groove radius / Dw: a gothic arch needs f > 0.5; makers give 0.52 ... 0.56 */
static int read_conformities(loader_t *ld, const xmlNode *node, const char *f, sl_raceway_geometry_t *g)
{
    int st;
    if ((st = dcx_attr_required(ld, node, f, "conformity-inner", &g->conformity_inner)) ||
        (st = dcx_attr_required(ld, node, f, "conformity-outer", &g->conformity_outer)))
        return st;
    const char *names[2] = {"conformity-inner", "conformity-outer"};
    const double v[2] = {g->conformity_inner, g->conformity_outer};
    for (int k = 0; k < 2; k++)
        if (!(v[k] > 0.5 && v[k] <= 0.6))
            return dcx_fail(ld, node, "%s%s: %g (groove radius / ball diameter) is out of range; allowed: "
                            "above 0.5 ... 0.6 (the groove must be wider than the ball)", f, names[k], v[k]);
    return SL_OK;
}

/* clearance: signed (negative = preload), bounded by a tenth of Dw (makers: tens of um), with its kind */
static int read_clearance(loader_t *ld, const xmlNode *node, const char *f, double ls, double dw,
                          sl_raceway_geometry_t *g, int *has_play)
{
    static const char *const plays[] = {"diametral", "axial"};
    int kind, present, st;
    if ((st = ranged(ld, node, f, "clearance", ls, -0.1 * dw, 0.1 * dw, 1, "mm", 1e-3, &g->clearance, has_play)) ||
        (st = keyword(ld, node, f, "clearance-kind", plays, 2, 0, &kind, &present)))
        return st;
    g->clearance_kind = (sl_raceway_play_t)kind;
    if (present && !*has_play)
        return dcx_fail(ld, node, "%sclearance-kind: says what clearance is, and clearance is not given", f);
    if (*has_play && !present)
        return dcx_fail(ld, node, "%sclearance-kind: is required with clearance (axial or diametral play)", f);
    /* the free travel along the contact line must stay below half the distance of the groove
     * curvature centres A = (f_i + f_o - 1) Dw (Harris), the model's bound */
    double half_a = 0.5 * (g->conformity_inner + g->conformity_outer - 1.0) * dw;
    if (!(fabs(g->clearance) < half_a))
        return dcx_fail(ld, node, "%sclearance: |%g| mm must be below half the distance of the groove curvature "
                        "centres, (f_i + f_o - 1) Dw / 2 = %g mm", f, g->clearance * 1e3, half_a * 1e3);
    return SL_OK;
}

/* the groove's extent: the angle of each arc's edge, from the radial plane at the ball centre */
static int read_edge_angles(loader_t *ld, const xmlNode *node, const char *f, double as, sl_raceway_geometry_t *g)
{
    int present[2];
    const ranged_t t[] = {
        {"edge-angle-inner", as, g->contact_angle, 0.5 * SL_PI, 0, "deg", SL_PI / 180.0, &g->edge_angle_inner,
         &present[0]},
        {"edge-angle-outer", as, g->contact_angle, 0.5 * SL_PI, 0, "deg", SL_PI / 180.0, &g->edge_angle_outer,
         &present[1]},
    };
    int st = read_ranged(ld, node, f, t, 2);
    if (st != SL_OK)
        return st;
    if (g->edge_angle_inner >= 0.5 * SL_PI || g->edge_angle_outer >= 0.5 * SL_PI)
        return dcx_fail(ld, node, "%s%s: must be below 90 deg (the edge of the groove, from the radial plane)", f,
                        g->edge_angle_inner >= 0.5 * SL_PI ? "edge-angle-inner" : "edge-angle-outer");
    return SL_OK;
}

/* the axial distance of the two rows' ball centres: a double-row bearing's, required there */
static int read_row_distance(loader_t *ld, const xmlNode *node, const char *f, double ls, double dw, int rows,
                             sl_raceway_geometry_t *g)
{
    int present;
    int st = ranged(ld, node, f, "row-distance", ls, dw, 10.0, 0, "mm", 1e-3, &g->row_distance, &present);
    if (st != SL_OK)
        return st;
    if (rows == 2 && !present)
        return dcx_fail(ld, node, "%srow-distance: is required for a double-row-ball bearing (the axial distance "
                        "of the two rows' ball centres)", f);
    if (rows == 1 && present)
        return dcx_fail(ld, node, "%srow-distance: belongs to a double-row-ball bearing; a four-point-ball "
                        "bearing has one row", f);
    return SL_OK;
}

/* the raceway domain's own checks of the geometry (sl_raceway_model_init) */
static int check_ball_model(loader_t *ld, const xmlNode *node, const char *bf, const sl_raceway_geometry_t *g)
{
    sl_raceway_model_t *m = malloc(sizeof *m); /* about 17 kB: not on the loader's stack */
    if (!m)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, xmlGetLineNo(node), "%s out of memory", bf);
    sl_diag_t inner;
    int st = sl_raceway_model_init(m, g, &inner);
    free(m);
    if (st != SL_OK)
        return dcx_fail(ld, node, "%s %s", bf, inner.message);
    return SL_OK;
}

int dcx_read_raceway(loader_t *ld, const xmlNode *node, sl_bearing_t *b)
{
    if (!node)
        return SL_OK;
    char bf[96], f[128];
    snprintf(bf, sizeof bf, "bearing '%s':", b->name);
    snprintf(f, sizeof f, "bearing '%s': raceway@", b->name);
    if (!sl_bearing_is_ball(b->type))
        return read_roller_raceway(ld, node, b, bf, f);
    static const char *const rings[] = {"inner", "outer"};
    int rows = 0, st;
    if ((st = raceway_rows(ld, node, b, bf, &rows)) || (st = refuse_roller_data(ld, node, bf, f)))
        return st;
    sl_raceway_geometry_t *g = &b->raceway;
    memset(g, 0, sizeof *g);
    g->ball_diameter = b->element_diameter;
    g->balls = b->elements_per_row;
    g->pitch_diameter = b->pitch_diameter;
    g->contact_angle = b->contact_angle;
    g->rows = rows;
    double ls, as, ss, dw = b->element_diameter;
    int kind, given[3], has_play, has_ring;
    if ((st = raceway_units(ld, node, f, &ls, &as, &ss)) || (st = read_conformities(ld, node, f, g)) ||
        (st = read_clearance(ld, node, f, ls, dw, g, &has_play)) || (st = read_edge_angles(ld, node, f, as, g)) ||
        (st = read_case_material(ld, node, f, ls, ss, dw, &g->hardness, &g->hardness_scale, &g->case_depth,
                                 &g->core_yield)) ||
        (st = read_elastic(ld, node, f, ss, as, &g->youngs_modulus, &g->poisson_ratio, &g->pressure_limit,
                           &g->first_ball_angle, given)) ||
        (st = read_row_distance(ld, node, f, ls, dw, rows, g)) ||
        (st = keyword(ld, node, f, "rotating-ring", rings, 2, 0, &kind, &has_ring)))
        return st;
    g->rotating_ring = (sl_raceway_rotating_t)kind;
    if ((st = check_ball_model(ld, node, bf, g)))
        return st;
    const default_note_t notes[] = {
        {given[0] && given[1], steel_note},
        {given[2], "raceway: contact pressure limit 4200 MPa (ISO 76:2006, balls) where pressure-limit is not given"},
        {has_play, "raceway: no clearance (0, neither play nor preload) where clearance is not given"},
        {has_ring, "raceway: the inner ring rotates (ISO/TS 16281 equivalent element loads) where rotating-ring "
                   "is not given"},
    };
    note_defaults(ld, notes, sizeof notes / sizeof notes[0]);
    if ((st = dcx_read_ring_structure(ld, node, b))) /* flexible rings (issue 27) */
        return st;
    b->has_raceway = 1;
    return SL_OK;
}

/* The lubricant's conformity (node: the <lubricant>, which gave it) against the inner
 * conformity of every bearing of the file with a <raceway> (root: the document's root, whose
 * <bearing>s were read into ld->dc->bearing in order). */
int dcx_check_conformity(loader_t *ld, const xmlNode *lubricant, const xmlNode *root)
{
    const sl_lubricant_t *l = &ld->dc->lubricant;
    size_t k = 0;
    ld->conformity_line = xmlGetLineNo(lubricant); /* for the catalogue's candidates, read later */
    for (const xmlNode *c = root ? root->children : NULL; c && k < ld->dc->n_bearings; c = c->next) {
        if (!dcx_is_element(c, "bearing"))
            continue;
        const sl_bearing_t *b = &ld->dc->bearing[k++];
        const xmlNode *r = dcx_child(c, "raceway");
        if (!r || !b->has_raceway || b->raceway.conformity_inner == l->conformity)
            continue;
        return dcx_fail(ld, lubricant, "lubricant '%s'@conformity: %g differs from conformity-inner = %g of bearing "
                        "'%s' <raceway> at line %ld; the conformity is the raceway's: drop the lubricant's "
                        "(kept only for older files, as the fallback of a bearing without <raceway>)",
                        l->name, l->conformity, b->raceway.conformity_inner, b->name, xmlGetLineNo(r));
    }
    return SL_OK;
}

/* The same for the candidates of the catalogue, dc->bearing[first ...] (their file is read
 * and closed by then: the catalogue and the bearing are named, the lubricant's line given). */
int dcx_check_catalogue_conformity(loader_t *ld, size_t first)
{
    const sl_dutycycle_t *dc = ld->dc;
    const sl_lubricant_t *l = &dc->lubricant;
    for (size_t k = first; ld->conformity_line > 0 && k < dc->n_bearings; k++) {
        const sl_bearing_t *b = &dc->bearing[k];
        if (!b->has_raceway || b->raceway.conformity_inner == l->conformity)
            continue;
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, ld->conformity_line,
                           "lubricant '%s'@conformity: %g differs from conformity-inner = %g of bearing '%s' "
                           "<raceway> in the catalogue %s; the conformity is the raceway's: drop the lubricant's "
                           "(kept only for older files, as the fallback of a bearing without <raceway>)",
                           l->name, l->conformity, b->raceway.conformity_inner, b->name, dc->catalogue);
    }
    return SL_OK;
}
