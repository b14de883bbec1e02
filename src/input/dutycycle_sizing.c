/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle_sizing.c — the parts of a duty cycle that size the bearing: structural details
 * of the ring, bearings (given, or from a catalogue of candidates), the lubricant and the duty
 * profile; and the catalogue reader.  Every value is checked as in dutycycle.c, every error
 * names file, line and field, every default that is used is noted for the report. */
#include "base.h"
#include "dutycycle_internal.h"
#include "signals.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>

static int is_ring_signal(const char *name)
{
    sl_signal_t s;
    return sl_signal_parse(name, &s) && sl_signal_is_ring_load(s); /* the one table, kernel/signals.c */
}

int dcx_read_structure(loader_t *ld, const xmlNode *node)
{
    sl_dutycycle_t *dc = ld->dc;
    for (const xmlNode *c = node->children; c; c = c->next) {
        if (!dcx_is_element(c, "detail"))
            continue;
        if (dc->n_details == SL_DUTYCYCLE_MAX_DETAILS) /* the XSD says so too */
            return dcx_fail(ld, c, "structure: detail: at most %d details are allowed", SL_DUTYCYCLE_MAX_DETAILS);
        sl_detail_t *d = &dc->detail[dc->n_details];
        char field[128], unit[32] = "";
        int st;
        double scale;
        if ((st = dcx_attr_string(ld, c, "structure: detail", "name", d->name, sizeof d->name, NULL)))
            return st;
        snprintf(field, sizeof field, "structure: detail '%s'", d->name);
        if ((st = dcx_attr_string(ld, c, field, "signal", d->signal, sizeof d->signal, NULL)) ||
            (st = dcx_attr_string(ld, c, field, "category", d->category, sizeof d->category, NULL)) ||
            (st = dcx_attr_string(ld, c, field, "unit", unit, sizeof unit, NULL)))
            return st;
        snprintf(field, sizeof field, "structure: detail '%s'@", d->name);
        if (!is_ring_signal(d->signal))
            return dcx_fail(ld, c, "%ssignal: '%s' is not a ring-load signal (Fa, Fr, M, lambda1..lambda5)",
                        field, d->signal);
        if ((st = dcx_attr_required(ld, c, field, "stress-factor", &d->stress_factor)) ||
            (st = dcx_attr_unit(ld, c, field, "unit", SL_UNIT_STRESS_FACTOR, &scale)))
            return st;
        if (d->stress_factor == 0.0)
            return dcx_fail(ld, c, "%sstress-factor: must not be 0", field);
        d->stress_factor *= scale;
        if (!(fabs(d->stress_factor) <= 1e6))
            return dcx_fail(ld, c, "%sstress-factor: %g MPa per N or N·m is out of range; allowed: up to 1e6",
                            field, d->stress_factor);
        sl_diag_t inner;
        if (sl_sn_parse(&d->curve, d->category, &inner) != SL_OK)
            return dcx_fail(ld, c, "%scategory: %s", field, inner.message);
        for (size_t k = 0; k < dc->n_details; k++)
            if (strcmp(dc->detail[k].name, d->name) == 0)
                return dcx_fail(ld, c, "%sname: a detail of this name already exists", field);
        dc->n_details++;
    }
    return SL_OK;
}

/* 0 <= v <= max (v already in SI), else a refusal naming the quantity and the range */
static int check_max(loader_t *ld, const xmlNode *node, const char *field, const char *what, double v,
                     double max, const char *unit)
{
    if (fabs(v) <= max)
        return SL_OK;
    return dcx_fail(ld, node, "%s%s: %g %s is out of range; allowed: up to %g %s (beyond any slewing bearing)",
                    field, what, v, unit, max, unit);
}

/* a limiting load curve: pairs "Fa M" in the element's force and moment units */
static int read_curve(loader_t *ld, const xmlNode *cv, const char *bearing, const char *what,
                      sl_curve_point_t *curve, size_t *n_curve)
{
    *n_curve = 0;
    if (!cv)
        return SL_OK;
    char sub[160];
    double fs, ms, *v;
    size_t n;
    int st;
    snprintf(sub, sizeof sub, "bearing '%s': %s", bearing, what);
    if ((st = dcx_attr_unit(ld, cv, sub, "force-unit", SL_UNIT_FORCE, &fs)) || (st = dcx_attr_unit(ld, cv, sub, "moment-unit", SL_UNIT_MOMENT, &ms)) ||
        (st = dcx_text_numbers(ld, cv, sub, &v, &n)))
        return st;
    if (n % 2 || n / 2 > SL_BEARING_MAX_CURVE) {
        free(v);
        return dcx_fail(ld, cv, "%s: needs pairs 'Fa M', at most %d; got %zu numbers", sub, SL_BEARING_MAX_CURVE, n);
    }
    *n_curve = n / 2;
    for (size_t k = 0; k < *n_curve; k++) {
        curve[k].fa = v[2 * k] * fs;
        curve[k].m = v[2 * k + 1] * ms;
    }
    free(v);
    char fd[176];
    snprintf(fd, sizeof fd, "%s: ", sub);
    for (size_t k = 0; k < *n_curve; k++)
        if ((st = check_max(ld, cv, fd, "Fa", curve[k].fa, 1e12, "N")) ||
            (st = check_max(ld, cv, fd, "M", curve[k].m, 1e13, "N·m")))
            return st;
    return SL_OK;
}

/* the ring gear: pitch diameter, pinions and the maker's permissible tangential forces */
static int read_gear(loader_t *ld, const xmlNode *g, sl_bearing_t *b)
{
    if (!g)
        return SL_OK;
    char sub[160];
    double ls, fs, pinions;
    int st;
    snprintf(sub, sizeof sub, "bearing '%s': gear@", b->name);
    if ((st = dcx_attr_unit(ld, g, sub, "unit", SL_UNIT_LENGTH, &ls)) || (st = dcx_attr_unit(ld, g, sub, "force-unit", SL_UNIT_FORCE, &fs)) ||
        (st = dcx_attr_required(ld, g, sub, "pitch-diameter", &b->gear_diameter)) ||
        (st = dcx_attr_required(ld, g, sub, "pinions", &pinions)) ||
        (st = dcx_attr_required(ld, g, sub, "permissible-normal", &b->gear_ft_normal)) ||
        (st = dcx_attr_required(ld, g, sub, "permissible-maximum", &b->gear_ft_maximum)) ||
        (st = dcx_attr_number(ld, g, sub, "cycles-above-normal", &b->gear_cycles_above_normal, &b->has_gear_cycles)))
        return st;
    if (b->has_gear_cycles && !(b->gear_cycles_above_normal >= 0.0 && b->gear_cycles_above_normal <= 1e12))
        return dcx_fail(ld, g, "%scycles-above-normal: must be within 0 ... 1e12 load cycles, got %g", sub,
                        b->gear_cycles_above_normal);
    b->gear_diameter *= ls;
    b->gear_ft_normal *= fs;
    b->gear_ft_maximum *= fs;
    if (!(b->gear_diameter > 0.0 && b->gear_diameter <= 100.0))
        return dcx_fail(ld, g, "%spitch-diameter: must be within 0 ... 100 m, got %g m", sub, b->gear_diameter);
    if (pinions > 64)
        return dcx_fail(ld, g, "%spinions: %g is not plausible (at most 64)", sub, pinions);
    if (!(b->gear_ft_normal > 0.0 && b->gear_ft_normal <= b->gear_ft_maximum && b->gear_ft_maximum <= 1e10))
        return dcx_fail(ld, g, "%spermissible-normal, permissible-maximum: need 0 < normal <= maximum (at most "
                        "1e10 N), got %g and %g N", sub, b->gear_ft_normal, b->gear_ft_maximum);
    b->gear_pinions = (int)pinions;
    b->has_gear = 1;
    return SL_OK;
}

static int flag(loader_t *ld, const xmlNode *node, const char *field, const char *name, int *out);

/* the documented defaults of the VDI 2230 data left out (bolt.h), each noted (said once per duty
 * cycle by dcx_note_into: the candidates share them): the ISO nut of the
 * thread (ISO 4032 s, m_min), the limiting surface pressure of S355J0 under head and nut (VDI 2230
 * Table A9: 760 MPa, the machine's structure; the bearing ring's 42CrMo4 QT takes 850), the joint's
 * friction mu_T = 0.1 (the lower end of VDI 2230 Table A6, steel on steel, dry), one interface,
 * the slip safety S_G = 1.8 (VDI 2230 R12: an alternating transverse load), FZ from fZ (Table 5) */
static void vdi_defaults(loader_t *ld, sl_bolt_joint_t *j, int has_fz, int has_method)
{
    sl_bolt_iso_t iso;
    if (sl_bolt_iso_diameter(j->d, &iso) && !(j->nut_width > 0.0) && !j->tapped) {
        j->nut_width = iso.nut_width;
        j->nut_height = iso.nut_height;
        dcx_note_default(ld, "bolts: R11 with an ISO 4032 nut of the thread (s, m_min) and of the bolt's class (ISO 898-2)");
    }
    if (!(j->pressure_limit_head > 0.0)) {
        j->pressure_limit_head = j->pressure_limit_nut = 760e6;
        dcx_note_default(ld, "bolts: R10 limiting surface pressure pG 760 MPa under head and nut (S355J0, VDI 2230 Table A9)");
    }
    if (!(j->mu_interface > 0.0)) {
        j->mu_interface = 0.1;
        dcx_note_default(ld, "bolts: R12 mu_T 0.1 (VDI 2230 Table A6 steel/steel dry, lower end), one interface, S_G 1.8");
    }
    if (!has_fz) {
        j->embedding_from_compliance = 1;
        dcx_note_default(ld, "%s", j->clamp_length > 0.0 && j->clamped_diameter > 0.0
                         ? "bolts: embedding loss FZ from fZ 11 um (VDI 2230 Table 5) and the compliances"
                         : "bolts: FZ from fZ (VDI 2230 Table 5) at delta_P = 0, lK = 0, its upper bound (no clamp "
                           "length and clamped diameter)");
    }
    if (!has_method && !j->method[0] && j->tightening_factor > 0.0)
        return;
    if (!(j->tightening_factor > 0.0)) {
        if (!j->method[0])
            snprintf(j->method, sizeof j->method, "%s", "torque-wrench");
        j->tightening_factor = sl_bolt_method_alpha(j->method);
        if (!has_method)
            dcx_note_default(ld, "bolts: tightened by torque wrench with the friction estimated, alphaA 1.8 (VDI 2230 Table A8)");
    }
}

/* a <bolts> without <vdi2230> but with its property class: VDI 2230 with the documented defaults
 * of a catalogue that gives only count, circle, stress area and class */
static int vdi_from_catalogue(loader_t *ld, const xmlNode *bo, sl_bearing_t *b, const char *grade)
{
    sl_bolt_joint_t *j = &b->vdi;
    sl_bolt_iso_t iso;
    memset(j, 0, sizeof *j);
    j->grade = (sl_bolt_grade_t)sl_bolt_grade_parse(grade);
    if ((int)j->grade < 0)
        return dcx_fail(ld, bo, "bearing '%s': bolts@property-class: unknown '%s'; use 8.8, 10.9 or 12.9", b->name, grade);
    if (!sl_bolt_iso_thread(b->bolt_stress_area, &iso)) {
        b->vdi_missing = "the bolt's thread (<vdi2230> thread, pitch, head-diameter, hole-diameter): its stress area "
                         "is no ISO coarse thread's (M12 ... M64)";
        return SL_OK;
    }
    j->d = iso.d;
    j->pitch = iso.pitch;
    j->head_diameter = iso.bearing_diameter;
    j->hole_diameter = iso.hole_diameter;
    j->washer_diameter = iso.washer_diameter;
    j->mu_thread = j->mu_head = 0.12;
    j->stress_area = b->bolt_stress_area;
    j->count = b->bolt_count;
    j->circle = b->bolt_circle;
    j->load_factor = isnan(b->bolt_load_factor) ? 0.0 : b->bolt_load_factor;
    dcx_note_default(ld, "bolts: the ISO coarse thread of the stress area (ISO 261, 898-1), ISO 4032 dw, ISO 273 "
                         "medium hole, muG = muK 0.12 (VDI 2230 Table A5 class B)");
    dcx_note_default(ld, "bolts: hardened ISO 7089 washers under head and nut (the usual mounting of slewing-ring bolts) [U]");
    vdi_defaults(ld, j, 0, 0);
    sl_bolt_result_t r;
    sl_diag_t inner;
    if (sl_bolt_preload(j, &r, &inner) != SL_OK)
        return dcx_fail(ld, bo, "bearing '%s': bolts: %s", b->name, inner.message);
    b->has_vdi = 1;
    return SL_OK;
}

/* the fixing bolts' data for VDI 2230 (bolt.h); count, circle and load factor are the <bolts>' */
/* the numbers of <vdi2230>, in the order they are read (the thread's, the friction, the clamp,
 * then the optional details) */
static const dcx_field_t vdi_numbers[] = {
    {"thread", offsetof(sl_bolt_joint_t, d), 1, DCX_LENGTH},
    {"pitch", offsetof(sl_bolt_joint_t, pitch), 1, DCX_LENGTH},
    {"head-diameter", offsetof(sl_bolt_joint_t, head_diameter), 1, DCX_LENGTH},
    {"hole-diameter", offsetof(sl_bolt_joint_t, hole_diameter), 1, DCX_LENGTH},
    {"clamp-length", offsetof(sl_bolt_joint_t, clamp_length), 0, DCX_LENGTH},
    {"thread-friction", offsetof(sl_bolt_joint_t, mu_thread), 1, DCX_PLAIN},
    {"head-friction", offsetof(sl_bolt_joint_t, mu_head), 1, DCX_PLAIN},
    {"utilisation", offsetof(sl_bolt_joint_t, utilisation), 0, DCX_PLAIN},
    {"required-clamp-load", offsetof(sl_bolt_joint_t, clamp_required), 0, DCX_FORCE},
    {"embedding-loss", offsetof(sl_bolt_joint_t, embedding_loss), 0, DCX_FORCE},
    {"tightening-factor", offsetof(sl_bolt_joint_t, tightening_factor), 0, DCX_PLAIN},
    {"washer-diameter", offsetof(sl_bolt_joint_t, washer_diameter), 0, DCX_LENGTH},
    {"clamped-diameter", offsetof(sl_bolt_joint_t, clamped_diameter), 0, DCX_LENGTH},
    {"nut-width", offsetof(sl_bolt_joint_t, nut_width), 0, DCX_LENGTH},
    {"nut-height", offsetof(sl_bolt_joint_t, nut_height), 0, DCX_LENGTH},
    {"engagement", offsetof(sl_bolt_joint_t, engagement), 0, DCX_LENGTH},
    {"internal-strength", offsetof(sl_bolt_joint_t, internal_rm), 0, DCX_MPA},
    {"pressure-limit-head", offsetof(sl_bolt_joint_t, pressure_limit_head), 0, DCX_MPA},
    {"pressure-limit-nut", offsetof(sl_bolt_joint_t, pressure_limit_nut), 0, DCX_PLAIN}, /* MPa, or the head's */
    {"load-introduction", offsetof(sl_bolt_joint_t, load_introduction), 0, DCX_PLAIN},
    {"interface-friction", offsetof(sl_bolt_joint_t, mu_interface), 0, DCX_PLAIN},
    {"slip-safety", offsetof(sl_bolt_joint_t, slip_safety), 0, DCX_PLAIN},
};
enum { VDI_NUMBERS = sizeof vdi_numbers / sizeof vdi_numbers[0] };

static int read_vdi(loader_t *ld, const xmlNode *v, sl_bearing_t *b)
{
    char sub[160], grade[8] = "", rolling[32] = "", method[40] = "";
    double scale[DCX_N_SCALES] = {1.0, 1.0, 1.0, 1e6}; /* plain, length, force, MPa */
    int st, has_method = 0;
    unsigned long given = 0;
    sl_bolt_joint_t *j = &b->vdi;
    memset(j, 0, sizeof *j);
    snprintf(sub, sizeof sub, "bearing '%s': bolts: vdi2230@", b->name);
    if ((st = dcx_attr_unit(ld, v, sub, "unit", SL_UNIT_LENGTH, &scale[DCX_LENGTH])) ||
        (st = dcx_attr_unit(ld, v, sub, "force-unit", SL_UNIT_FORCE, &scale[DCX_FORCE])) ||
        (st = dcx_attr_string(ld, v, sub, "property-class", grade, sizeof grade, NULL)) ||
        (st = dcx_attr_string(ld, v, sub, "rolling", rolling, sizeof rolling, NULL)) ||
        (st = dcx_attr_string(ld, v, sub, "tightening-method", method, sizeof method, &has_method)) ||
        (st = dcx_read_fields(ld, v, sub, vdi_numbers, VDI_NUMBERS, scale, j, &given)) ||
        (st = flag(ld, v, sub, "tapped", &j->tapped)))
        return st;
    int has_fz = dcx_field_given(vdi_numbers, VDI_NUMBERS, given, "embedding-loss");
    int has_alpha = dcx_field_given(vdi_numbers, VDI_NUMBERS, given, "tightening-factor");
    int has_ps = dcx_field_given(vdi_numbers, VDI_NUMBERS, given, "pressure-limit-head"), present;
    double q = 0.0;
    if ((st = dcx_attr_number(ld, v, sub, "interfaces", &q, &present)))
        return st;
    if (present && !(q >= 1.0 && q <= 16.0 && q == floor(q)))
        return dcx_fail(ld, v, "%sinterfaces: a whole number of 1 ... 16, got %g", sub, q);
    j->interfaces = (int)q;
    if (has_method) {
        double alpha = sl_bolt_method_alpha(method);
        if (isnan(alpha))
            return dcx_fail(ld, v, "%stightening-method: unknown '%s' (torque-wrench, torque-wrench-calibrated, "
                            "hydraulic-tensioner, angle-controlled, yield-controlled)", sub, method);
        snprintf(j->method, sizeof j->method, "%s", method);
        if (!has_alpha)
            j->tightening_factor = alpha;
    }
    if (!has_alpha && !has_method)
        j->tightening_factor = 0.0; /* vdi_defaults: the torque wrench */
    j->pressure_limit_nut = has_ps && !(j->pressure_limit_nut > 0.0) ? j->pressure_limit_head : j->pressure_limit_nut * 1e6;
    j->grade = (sl_bolt_grade_t)sl_bolt_grade_parse(grade);
    j->rolled_after_heat_treatment = strcmp(rolling, "after-heat-treatment") == 0;
    j->stress_area = b->bolt_stress_area;
    j->count = b->bolt_count;
    j->circle = b->bolt_circle;
    j->load_factor = isnan(b->bolt_load_factor) ? 0.0 : b->bolt_load_factor; /* 0: VDI's bounding default */
    if (j->tapped && (!(j->engagement > 0.0) || !(j->internal_rm > 0.0)))
        b->vdi_engagement_missing = 1;
    vdi_defaults(ld, j, has_fz, has_method);
    sl_bolt_result_t r;
    sl_diag_t inner;
    if (sl_bolt_preload(j, &r, &inner) != SL_OK) /* the bolt domain checks its data */
        return dcx_fail(ld, v, "bearing '%s': bolts: vdi2230: %s", b->name, inner.message);
    b->has_vdi = 1;
    return SL_OK;
}

/* one <bolts> into b's bolt fields (has_bolts, bolt_*, vdi, vdi_missing, vdi_engagement_missing) */
static int read_bolts(loader_t *ld, const xmlNode *bo, sl_bearing_t *b, const char *ring)
{
    int st, present;
    char sub[160];
    double ls, as, fs, count;
    int has_limit;
    snprintf(sub, sizeof sub, ring ? "bearing '%s': bolts (%s ring)@" : "bearing '%s': bolts@%s", b->name,
             ring ? ring : "");
    if ((st = dcx_attr_unit(ld, bo, sub, "unit", SL_UNIT_LENGTH, &ls)) || (st = dcx_attr_unit(ld, bo, sub, "area-unit", SL_UNIT_AREA, &as)) ||
        (st = dcx_attr_unit(ld, bo, sub, "force-unit", SL_UNIT_FORCE, &fs)) ||
        (st = dcx_attr_required(ld, bo, sub, "count", &count)) ||
        (st = dcx_attr_required(ld, bo, sub, "circle-diameter", &b->bolt_circle)) ||
        (st = dcx_attr_required(ld, bo, sub, "stress-area", &b->bolt_stress_area)) ||
        (st = dcx_attr_number(ld, bo, sub, "permissible-force", &b->bolt_limit, &has_limit)) ||
        (st = dcx_attr_number(ld, bo, sub, "load-factor", &b->bolt_load_factor, &present)))
        return st;
    const xmlNode *vdi = dcx_child(bo, "vdi2230");
    char grade[8] = "";
    int has_grade = 0;
    if ((st = dcx_attr_string(ld, bo, sub, "property-class", grade, sizeof grade, &has_grade)))
        return st;
    if (!has_limit && !vdi && !has_grade)
        return dcx_fail(ld, bo, "%spermissible-force: is required unless <vdi2230> or the property-class gives the "
                        "bolt's data", sub);
    if (!present)
        b->bolt_load_factor = NAN; /* the bearing domain's default (sl_bearing_complete) */
    else if (!(b->bolt_load_factor > 0.0) || b->bolt_load_factor > 1.0)
        return dcx_fail(ld, bo, "%sload-factor: must be in (0, 1], got %g", sub, b->bolt_load_factor);
    if (count > 100000)
        return dcx_fail(ld, bo, "%scount: %g is not plausible", sub, count);
    b->has_bolts = 1;
    b->bolt_count = (int)count;
    b->bolt_circle *= ls;
    b->bolt_stress_area *= as;
    b->bolt_limit *= fs;
    if ((st = check_max(ld, bo, sub, "circle-diameter", b->bolt_circle, 100.0, "m")) ||
        (st = check_max(ld, bo, sub, "stress-area", b->bolt_stress_area, 1.0, "m²")) ||
        (st = check_max(ld, bo, sub, "permissible-force", b->bolt_limit, 1e10, "N")))
        return st;
    if (has_limit && !(b->bolt_limit > 0.0))
        return dcx_fail(ld, bo, "%spermissible-force: must be > 0", sub);
    if (vdi && (st = read_vdi(ld, vdi, b)))
        return st;
    if (!vdi && has_grade && (st = vdi_from_catalogue(ld, bo, b, grade)))
        return st;
    if (!vdi && !has_grade)
        b->vdi_missing = "the bolts' property class (<bolts property-class>) or their <vdi2230> data";
    return SL_OK;
}

/* a bolt circle on its ring's side of the raceway: the inner ring's inside the pitch circle, the
 * outer ring's outside it (the rings meet at the raceway: a slewing ring's drawing, e.g. the
 * makers' La > Dpw > Li); the circle on the wrong side is another ring's, or a diameter in
 * another unit */
static int check_bolt_side(loader_t *ld, const xmlNode *bo, const sl_bearing_t *b, const char *ring, double circle)
{
    int inner = strcmp(ring, "inner") == 0;
    if (inner ? circle < b->pitch_diameter : circle > b->pitch_diameter)
        return SL_OK;
    return dcx_fail(ld, bo, "bearing '%s': bolts@circle-diameter: %g mm on the %s ring: the inner ring's bolts lie "
                    "inside the pitch circle (%g mm), the outer ring's outside it; the %s ring's (ring=\"%s\")?",
                    b->name, circle * 1e3, ring, b->pitch_diameter * 1e3, inner ? "outer" : "inner",
                    inner ? "outer" : "inner");
}

/* the bolts fit on their circle: the pitch pi Db / n at least the stress diameter d_S =
 * sqrt(4 A_S / pi) (VDI 2230 5.5.1: the bolt's own section; its head, hole and washer need more),
 * else the bolts overlap: a count or an area in another unit */
static int check_bolt_fit(loader_t *ld, const xmlNode *bo, const sl_bearing_t *b, int count, double circle, double area)
{
    double pitch = SL_PI * circle / count, ds = sqrt(4.0 * area / SL_PI); /* m: the bolts' spacing, d_S */
    if (pitch >= ds)
        return SL_OK;
    return dcx_fail(ld, bo, "bearing '%s': bolts: %d bolts on a %g mm circle are %.3g mm apart, less than their own "
                    "stress diameter d_S = sqrt(4 A_S / pi) = %.3g mm (VDI 2230): they do not fit", b->name, count,
                    circle * 1e3, pitch * 1e3, ds * 1e3);
}

/* a ring= of <bolts>: "inner", "outer", or dflt when absent */
static int bolt_ring(loader_t *ld, const xmlNode *bo, const char *name, const char *dflt, char *out)
{
    int present = 0, st;
    char ring[8] = "";
    if ((st = dcx_attr_string(ld, bo, "bolts@", "ring", ring, sizeof ring, &present)))
        return st;
    if (!present)
        snprintf(ring, sizeof ring, "%s", dflt);
    if (strcmp(ring, "inner") != 0 && strcmp(ring, "outer") != 0)
        return dcx_fail(ld, bo, "bearing '%s': bolts@ring: 'inner' or 'outer', got '%s'", name, ring);
    snprintf(out, 8, "%s", ring);
    return SL_OK;
}

/* <geometry>: Dw, Z per row, the rows, alpha0, a roller's length, scaled to SI */
static int read_geometry(loader_t *ld, const xmlNode *g, sl_bearing_t *b)
{
    if (!g)
        return SL_OK;
    char sub[160];
    double scale, angle_scale, z = 0, rows = 0;
    int st, present;
    snprintf(sub, sizeof sub, "bearing '%s': geometry@", b->name);
    if ((st = dcx_attr_unit(ld, g, sub, "unit", SL_UNIT_LENGTH, &scale)) ||
        (st = dcx_attr_unit(ld, g, sub, "angle-unit", SL_UNIT_ANGLE, &angle_scale)) ||
        (st = dcx_attr_required(ld, g, sub, "element-diameter", &b->element_diameter)) ||
        (st = dcx_attr_required(ld, g, sub, "elements-per-row", &z)) ||
        (st = dcx_attr_required(ld, g, sub, "rows", &rows)) ||
        (st = dcx_attr_required(ld, g, sub, "contact-angle", &b->contact_angle)) ||
        (st = dcx_attr_number(ld, g, sub, "roller-length", &b->roller_length, &present)))
        return st;
    if (z > 100000 || rows > 100)
        return dcx_fail(ld, g, "%selements-per-row, rows: %g and %g are not plausible", sub, z, rows);
    b->has_geometry = 1;
    b->element_diameter *= scale;
    b->roller_length *= scale;
    if ((st = check_max(ld, g, sub, "element-diameter", b->element_diameter, 10.0, "m")) ||
        (st = check_max(ld, g, sub, "roller-length", b->roller_length, 10.0, "m")))
        return st;
    b->elements_per_row = (int)z;
    b->rows = (int)rows;
    b->contact_angle *= angle_scale;
    return SL_OK;
}

/* <ratings>: Ca, C0a and Cu, with the pair's plausibility */
static int read_ratings(loader_t *ld, const xmlNode *r, sl_bearing_t *b)
{
    if (!r)
        return SL_OK;
    int st;
    char sub[160];
    snprintf(sub, sizeof sub, "bearing '%s': ratings@", b->name);
    static const dcx_field_t ratings[] = {{"Ca", offsetof(sl_bearing_t, ca), 0, DCX_FORCE},
                                          {"C0a", offsetof(sl_bearing_t, c0a), 0, DCX_FORCE},
                                          {"Cu", offsetof(sl_bearing_t, cu), 0, DCX_FORCE}};
    double rscale[DCX_N_SCALES] = {1.0, 1.0, 1.0, 1e6};
    if ((st = dcx_attr_unit(ld, r, sub, "unit", SL_UNIT_FORCE, &rscale[DCX_FORCE])) ||
        (st = dcx_read_fields(ld, r, sub, ratings, 3, rscale, b, NULL)))
        return st;
    if ((st = check_max(ld, r, sub, "Ca", b->ca, 1e12, "N")) || (st = check_max(ld, r, sub, "C0a", b->c0a, 1e12, "N")) ||
        (st = check_max(ld, r, sub, "Cu", b->cu, 1e12, "N")))
        return st;
    /* a slewing ring's many elements make C0a several times Ca (makers' tables: C0a of
     * about 2 to 5 Ca): Ca above C0a is a swapped pair, and it would give a life far too long */
    if (b->ca > 0.0 && b->c0a > 0.0 && b->ca > b->c0a)
        return dcx_fail(ld, r, "bearing '%s': ratings: Ca = %g kN is above C0a = %g kN; a slewing bearing's "
                        "dynamic rating is always below its static one (C0a is about 2 to 5 Ca): are they swapped?",
                        b->name, b->ca * 1e-3, b->c0a * 1e-3);
    return SL_OK;
}

/* the first <bolts> circle into the bearing, the other ring's (a second <bolts>) into bolts2 */
static int read_bolt_circles(loader_t *ld, const xmlNode *bo, sl_bearing_t *b)
{
    if (!bo)
        return SL_OK;
    int st;
    if ((st = bolt_ring(ld, bo, b->name, "outer", b->bolt_ring)) || (st = read_bolts(ld, bo, b, NULL)) ||
        (st = check_bolt_side(ld, bo, b, b->bolt_ring, b->bolt_circle)) ||
        (st = check_bolt_fit(ld, bo, b, b->bolt_count, b->bolt_circle, b->bolt_stress_area)))
        return st;
    const xmlNode *bo2 = bo->next;
    while (bo2 && !dcx_is_element(bo2, "bolts"))
        bo2 = bo2->next;
    if (bo2) { /* the other ring's circle: read as a first one into a copy, kept in bolts2 */
        sl_bearing_t *t = malloc(sizeof *t);
        if (!t)
            return dcx_fail(ld, bo2, "bearing '%s': out of memory", b->name);
        *t = *b;
        t->has_bolts = 0;
        t->bolt_circle = t->bolt_stress_area = t->bolt_limit = 0.0;
        t->bolt_count = 0;
        t->bolt_load_factor = NAN;
        t->has_vdi = 0;
        memset(&t->vdi, 0, sizeof t->vdi);
        t->vdi_missing = NULL;
        t->vdi_engagement_missing = 0;
        char ring[8];
        st = bolt_ring(ld, bo2, b->name, strcmp(b->bolt_ring, "outer") == 0 ? "inner" : "outer", ring);
        if (!st && strcmp(ring, b->bolt_ring) == 0)
            st = dcx_fail(ld, bo2, "bearing '%s': bolts@ring: both <bolts> on the %s ring (the second circle is "
                          "the other ring's)", b->name, ring);
        if (!st)
            st = read_bolts(ld, bo2, t, ring);
        if (!st)
            st = check_bolt_side(ld, bo2, b, ring, t->bolt_circle);
        if (!st)
            st = check_bolt_fit(ld, bo2, b, t->bolt_count, t->bolt_circle, t->bolt_stress_area);
        if (!st) {
            sl_bearing_bolts_of(t, 0, &b->bolts2);
            snprintf(b->bolts2.ring, sizeof b->bolts2.ring, "%s", ring);
        }
        free(t);
        if (st)
            return st;
    }
    return SL_OK;
}

/* one <bearing>: its name, type and series, Dpw, its <geometry>, <ratings>, curves, gear, bolt
 * circles and <raceway>, then the bearing domain's own checks */
static int read_bearing(loader_t *ld, const xmlNode *node, sl_bearing_t *b)
{
    char field[128], text[32] = "";
    double scale;
    int st, present;
    memset(b, 0, sizeof *b);
    if ((st = dcx_attr_string(ld, node, "bearing", "name", b->name, sizeof b->name, NULL)))
        return st;
    snprintf(field, sizeof field, "bearing '%s'", b->name);
    if ((st = dcx_attr_string(ld, node, field, "type", text, sizeof text, NULL)))
        return st;
    snprintf(field, sizeof field, "bearing '%s'@", b->name);
    int type = sl_bearing_type_from_token(text); /* the bearing domain's rows */
    if (type < 0)
        return dcx_fail(ld, node, "%stype: unknown type '%s'", field, text);
    b->type = (sl_bearing_type_t)type;
    if ((st = dcx_attr_string(ld, node, field, "series", b->series, sizeof b->series, NULL)) ||
        (st = dcx_attr_number(ld, node, field, "friction", &b->friction, &present)))
        return st;
    if (present && !(b->friction >= 0.001 && b->friction <= 0.05))
        return dcx_fail(ld, node, "%sfriction: the turning torque's mu must be within 0.001 ... 0.05, got %g", field,
                        b->friction);
    if ((st = dcx_attr_unit(ld, node, field, "unit", SL_UNIT_LENGTH, &scale)) ||
        (st = dcx_attr_required(ld, node, field, "pitch-diameter", &b->pitch_diameter)))
        return st;
    b->pitch_diameter *= scale;
    if ((st = check_max(ld, node, field, "pitch-diameter", b->pitch_diameter, 100.0, "m")))
        return st;
    if ((st = dcx_attr_number(ld, node, field, "free-volume", &b->free_volume, &present)))
        return st;
    if (b->free_volume < 0.0)
        return dcx_fail(ld, node, "%sfree-volume: must be >= 0 cm³", field);
    if ((st = check_max(ld, node, field, "free-volume", b->free_volume, 1e9, "cm³")))
        return st;
    b->free_volume *= 1e-6; /* cm³ */
    char bf[96];
    snprintf(bf, sizeof bf, "bearing '%s'", b->name);
    if ((st = dcx_attr_string(ld, node, bf, "static-method", text, sizeof text, &present)))
        return st;
    if (present)
        b->rothe_erde_static = strcmp(text, "rothe-erde") == 0;
    if ((st = dcx_attr_string(ld, node, bf, "unverified", text, sizeof text, &present)))
        return st;
    if (present)
        b->allow_unverified = strcmp(text, "allow") == 0;
    if ((st = dcx_attr_string(ld, node, bf, "sample-data", text, sizeof text, &present)))
        return st;
    if (present)
        b->sample_data = strcmp(text, "true") == 0 || strcmp(text, "1") == 0;
    if ((st = read_geometry(ld, dcx_child(node, "geometry"), b)) ||
        (st = read_ratings(ld, dcx_child(node, "ratings"), b)))
        return st;
    const xmlNode *sc = dcx_child(node, "service-curve");
    if ((st = read_curve(ld, dcx_child(node, "static-curve"), b->name, "static-curve", b->curve, &b->n_curve)) ||
        (st = read_curve(ld, dcx_child(node, "bolt-curve"), b->name, "bolt-curve", b->bolt_curve, &b->n_bolt_curve)) ||
        (st = read_curve(ld, sc, b->name, "service-curve", b->service_curve, &b->n_service_curve)))
        return st;
    if (sc && ((st = dcx_attr_required(ld, sc, field, "revolutions", &b->service_revolutions)) ||
               !(b->service_revolutions >= 1.0 && b->service_revolutions <= 1e10)))
        return st ? st : dcx_fail(ld, sc, "bearing '%s': service-curve@revolutions: must be within 1 ... 1e10, got %g",
                                  b->name, b->service_revolutions);
    if ((st = read_gear(ld, dcx_child(node, "gear"), b)))
        return st;
    if ((st = read_bolt_circles(ld, dcx_child(node, "bolts"), b)))
        return st;
    sl_bearing_complete(b, dcx_note, ld);
    sl_diag_t inner;
    if (b->rothe_erde_static && b->n_curve < 2)
        return dcx_fail(ld, node, "%sstatic-method: rothe-erde needs the maker's <static-curve>", field);
    if (sl_bearing_check_ratings(b, &inner) != SL_OK) /* the bearing domain's check, ratings included */
        return dcx_fail(ld, node, "%s", inner.message);
    return dcx_read_raceway(ld, dcx_child(node, "raceway"), b); /* on the geometry checked above */
}

int dcx_read_bearings(loader_t *ld, const xmlNode *parent, sl_bearing_t **out, size_t *n)
{
    size_t count = dcx_count_children(parent, "bearing"), k = 0;
    *n = 0;
    if (count == 0)
        return SL_OK;
    *out = calloc(count, sizeof **out);
    if (!*out)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "bearings: out of memory");
    for (const xmlNode *c = parent->children; c; c = c->next) {
        if (!dcx_is_element(c, "bearing"))
            continue;
        int st = read_bearing(ld, c, &(*out)[k]);
        if (st != SL_OK)
            return st;
        for (size_t j = 0; j < k; j++)
            if (strcmp((*out)[j].name, (*out)[k].name) == 0)
                return dcx_fail(ld, c, "bearing '%s'@name: a bearing of this name already exists", (*out)[k].name);
        *n = ++k;
    }
    return SL_OK;
}

static int enum_index(const char *text, const char *const *names, int n)
{
    for (int k = 0; k < n; k++)
        if (strcmp(text, names[k]) == 0)
            return k;
    return -1;
}

static int flag(loader_t *ld, const xmlNode *node, const char *field, const char *name, int *out)
{
    char text[8] = "";
    int st = dcx_attr_string(ld, node, field, name, text, sizeof text, NULL);
    *out = strcmp(text, "true") == 0 || strcmp(text, "1") == 0;
    return st;
}

/* a lubricant's optional data (density, base oil, cleanliness, e_C method, roughness, conformity,
 * the a_ISO form and cap, the refill): NAN or NOT_GIVEN when absent, the domain's defaults later */
static int read_lube_options(loader_t *ld, const xmlNode *node, const char *lf, const char *f, sl_lubricant_t *l)
{
    static const char *const levels[] = {"extreme-cleanliness", "high-cleanliness", "normal-cleanliness",
                                         "slight-contamination", "typical-contamination",
                                         "severe-contamination", "very-severe-contamination"};
    static const char *const bases[] = {"mineral", "PAO", "PAG"};
    char text[64] = "";
    int st, present;
    double rscale;
    l->density = l->roughness_raceway = l->roughness_element = l->conformity = NAN;
    l->a_iso_cap = l->refill_fraction = NAN;
    l->base_oil = SL_BASE_OIL_NOT_GIVEN;
    l->ec_method = SL_EC_NOT_GIVEN;
    l->thrust_a_iso = -1;
    if ((st = dcx_attr_number(ld, node, f, "density", &l->density, &present)))
        return st;
    text[0] = '\0';
    if ((st = dcx_attr_string(ld, node, lf, "base-oil", text, sizeof text, &present)))
        return st;
    if (present)
        l->base_oil = (sl_base_oil_t)enum_index(text, bases, 3);
    if ((st = dcx_attr_string(ld, node, lf, "cleanliness", text, sizeof text, NULL)))
        return st;
    l->cleanliness = enum_index(text, levels, 7);
    text[0] = '\0';
    if ((st = dcx_attr_string(ld, node, lf, "ec-method", text, sizeof text, &present)))
        return st;
    if (text[0])
        l->ec_method = strcmp(text, "grease-formula") == 0 ? SL_EC_GREASE_FORMULA : SL_EC_TABLE;
    rscale = 1e-6; /* roughness in µm unless said otherwise */
    if ((st = dcx_attr_string(ld, node, lf, "roughness-unit", text, sizeof text, &present)))
        return st;
    if (present && (st = dcx_attr_unit(ld, node, f, "roughness-unit", SL_UNIT_LENGTH, &rscale)))
        return st;
    if ((st = dcx_attr_number(ld, node, f, "raceway-roughness", &l->roughness_raceway, &present)) ||
        (st = dcx_attr_number(ld, node, f, "element-roughness", &l->roughness_element, &present)))
        return st;
    l->roughness_raceway *= rscale; /* NAN stays NAN */
    l->roughness_element *= rscale;
    if ((st = dcx_attr_number(ld, node, f, "conformity", &l->conformity, &present)) ||
        (present && (st = dcx_check_conformity(ld, node, node->parent))))
        return st;
    text[0] = '\0';
    if ((st = dcx_attr_string(ld, node, lf, "a-iso-form", text, sizeof text, NULL)))
        return st;
    if (text[0])
        l->thrust_a_iso = strcmp(text, "radial") != 0;
    if ((st = dcx_attr_number(ld, node, f, "a-iso-cap", &l->a_iso_cap, &present)))
        return st;
    if (present && !(l->a_iso_cap >= 1.0 && l->a_iso_cap <= 50.0))
        return dcx_fail(ld, node, "%sa-iso-cap: must be within 1 ... 50, got %g", f, l->a_iso_cap);
    if ((st = dcx_attr_number(ld, node, f, "refill-fraction", &l->refill_fraction, &present)))
        return st;
    if (present && !(l->refill_fraction > 0.0 && l->refill_fraction <= 1.0))
        return dcx_fail(ld, node, "%srefill-fraction: must be in (0, 1], got %g", f, l->refill_fraction);
    return SL_OK;
}

/* the viscosity at every operating temperature given (the lubricant's, each phase's) must be a
 * finite positive number: the ASTM D341 fit of the two points is extrapolated there */
static int check_viscosities(loader_t *ld, const xmlNode *node, const char *f, const sl_lubricant_t *l)
{
    sl_diag_t inner;
    const sl_dutycycle_t *dc = ld->dc;
    for (size_t c = 0; c <= dc->n_cycles; c++)
        for (size_t p = 0; c == dc->n_cycles ? p < 1 : p < dc->cycle[c].n_phases; p++) {
            double t = c == dc->n_cycles ? l->temperature : dc->cycle[c].phase[p].temperature;
            if (isnan(t))
                continue; /* the phase gives none: the lubricant's */
            char where[160] = "";
            if (c < dc->n_cycles)
                snprintf(where, sizeof where, " (cycle '%s': phase '%s')", dc->cycle[c].name, dc->cycle[c].phase[p].name);
            if (sl_lube_check_viscosity(l, t, where, &inner) != SL_OK) /* the lubrication domain's check */
                return dcx_fail(ld, node, "%s%s", f, inner.message);
        }
    return SL_OK;
}

int dcx_read_lubricant(loader_t *ld, const xmlNode *node)
{
    sl_lubricant_t *l = &ld->dc->lubricant;
    char text[64] = "", f[128];
    int st, present;
    if ((st = dcx_attr_string(ld, node, "lubricant", "name", l->name, sizeof l->name, NULL)))
        return st;
    char lf[96];
    snprintf(lf, sizeof lf, "lubricant '%s'", l->name);
    snprintf(f, sizeof f, "lubricant '%s'@", l->name);
    if ((st = dcx_attr_string(ld, node, lf, "kind", text, sizeof text, NULL)))
        return st;
    l->grease = strcmp(text, "grease") == 0;
    if ((st = dcx_attr_required(ld, node, f, "nu40", &l->nu40)) ||
        (st = dcx_attr_required(ld, node, f, "nu100", &l->nu100)) ||
        (st = dcx_attr_required(ld, node, f, "temperature", &l->temperature)) ||
        (st = dcx_attr_number(ld, node, f, "nlgi", &l->nlgi, &present)))
        return st;
    if (!present)
        l->nlgi = NAN; /* not given (0 is a grease class of its own) */
    else if (!l->grease)
        return dcx_fail(ld, node, "%snlgi: an NLGI class belongs to a grease, and this lubricant is an oil", f);
    else if (!(l->nlgi >= 0.0 && l->nlgi <= 6.0) || l->nlgi != floor(l->nlgi))
        return dcx_fail(ld, node, "%snlgi: NLGI classes are 0, 1, 2, 3, 4, 5 and 6 (ASTM D217 worked penetration; "
                        "00 and 000 are semi-fluid greases not used in slewing rings), got %g", f, l->nlgi);
    if ((st = read_lube_options(ld, node, lf, f, l)))
        return st;
    sl_lube_complete(l, dcx_note, ld);
    if ((st = flag(ld, node, lf, "dusty", &l->dusty)) || (st = flag(ld, node, lf, "wet", &l->wet)) ||
        (st = flag(ld, node, lf, "continuous", &l->continuous)))
        return st;
    sl_diag_t inner;
    if (sl_lube_check(l, &inner) != SL_OK)
        return dcx_fail(ld, node, "%s", inner.message);
    if ((st = check_viscosities(ld, node, f, l)))
        return st;
    char advice[256];
    if (sl_lube_grease_advice(l, advice, sizeof advice))
        dcx_warn(ld, "%s", advice);
    ld->dc->has_lubricant = 1;
    return SL_OK;
}

/* the numbers of <duty> read first, in this order (target-years becomes target-hours) */
typedef struct {
    double hours_per_year, years, target_hours, reliability, application_factor;
} duty_numbers_t;

static const dcx_field_t duty_numbers[] = {
    {"hours-per-year", offsetof(duty_numbers_t, hours_per_year), 1, DCX_PLAIN},
    {"target-years", offsetof(duty_numbers_t, years), 0, DCX_PLAIN},
    {"target-hours", offsetof(duty_numbers_t, target_hours), 0, DCX_PLAIN},
    {"reliability", offsetof(duty_numbers_t, reliability), 0, DCX_PLAIN},
    {"application-factor", offsetof(duty_numbers_t, application_factor), 0, DCX_PLAIN},
};
enum { DUTY_NUMBERS = sizeof duty_numbers / sizeof duty_numbers[0] };
static const double duty_scale[DCX_N_SCALES] = {1.0, 1.0, 1.0, 1.0}; /* the duty's numbers have no units */

/* the ranges of the duty's and its uses' numbers (the XSD's documentation says the same) */
static const dcx_range_t duty_life_factor = {"life-factor", 1.0, 10.0, 0, 0, "within 1 ... 10"};
static const dcx_range_t duty_hours_per_year = {"hours-per-year", 0.0, 8760.0, 1, 0, "in (0, 8760]"};
static const dcx_range_t duty_reliability = {"reliability", 90.0, 99.95, 0, 0, "within 90 ... 99.95 %"};
static const dcx_range_t duty_application_factor = {"application-factor", 1.0, 10.0, 0, 0, "within 1 ... 10"};
static const dcx_range_t duty_full_rotations = {"full-rotations-per-hour", 0.0, 3600.0, 0, 0,
                                                "within 0 ... 3600 per hour"};
static const dcx_range_t use_share = {"share", 0.0, 1.0, 1, 0, "in (0, 1]"};
static const dcx_range_t use_rate = {"cycles-per-hour", 0.0, 36000.0, 1, 0, "in (0, 36000]"};

/* life-basis and life-factor (fL belongs to the service curve, which needs it) */
static int read_life_basis(loader_t *ld, const xmlNode *node, sl_duty_t *d)
{
    char basis[16] = "";
    int has_basis, has_fl, st;
    if ((st = dcx_attr_string(ld, node, "duty", "life-basis", basis, sizeof basis, &has_basis)) ||
        (st = dcx_attr_number(ld, node, "duty@", "life-factor", &d->life_factor, &has_fl)))
        return st;
    d->life_basis = !has_basis || strcmp(basis, "rating") == 0 ? SL_LIFE_RATING
                    : strcmp(basis, "service-curve") == 0    ? SL_LIFE_SERVICE_CURVE
                                                             : SL_LIFE_ISO281;
    if (!has_basis)
        dcx_note_default(ld, "life basis: the rating life (ISO 281 L10, or Ln = a1 L10 above 90 %% reliability; no a_ISO), as slewing-ring "
                         "makers rate");
    if (d->life_basis == SL_LIFE_SERVICE_CURVE && !has_fl)
        return dcx_fail(ld, node, "duty@life-factor: life-basis service-curve needs the maker's load factor fL of "
                        "the application (Rothe Erde's Table 1); there is no default");
    if (has_fl && (st = dcx_check_range(ld, node, "duty@", &duty_life_factor, d->life_factor)))
        return st;
    if (has_fl && d->life_basis != SL_LIFE_SERVICE_CURVE)
        return dcx_fail(ld, node, "duty@life-factor: belongs to life-basis service-curve (this duty's basis is %s)",
                        basis[0] ? basis : "rating");
    return SL_OK;
}

/* exactly one of target-years and target-hours: the target life in operating hours */
static int duty_target(loader_t *ld, const xmlNode *node, const duty_numbers_t *n, int has_years, int has_hours,
                       sl_duty_t *d)
{
    if (has_years == has_hours)
        return dcx_fail(ld, node, "duty: give exactly one of target-years and target-hours");
    d->target_hours = has_years ? n->years * d->hours_per_year : n->target_hours;
    if (!(d->target_hours > 0.0))
        return dcx_fail(ld, node, "duty: the target life must be > 0");
    if (d->target_hours <= SL_DUTYCYCLE_MAX_TARGET_HOURS)
        return SL_OK;
    return has_years
        ? dcx_fail(ld, node, "duty@target-years: %g years of %g h make a target life of %g h, out of range; "
                   "allowed: > 0 ... %g h", n->years, d->hours_per_year, d->target_hours, SL_DUTYCYCLE_MAX_TARGET_HOURS)
        : dcx_fail(ld, node, "duty@target-hours: %g h is out of range; allowed: > 0 ... %g h",
                   d->target_hours, SL_DUTYCYCLE_MAX_TARGET_HOURS);
}

/* a number the bearing domain defaults (noted) when not given, then its range */
static int defaulted(loader_t *ld, const xmlNode *node, int given, double value, const sl_bearing_default_t *def,
                     const dcx_range_t *range, double *out)
{
    *out = value;
    if (!given) {
        *out = def->value;
        dcx_note(ld, def->note);
    }
    return dcx_check_range(ld, node, "duty@", range, *out);
}

/* oscillation-rule (noted when not given) and full-rotations-per-hour */
static int read_oscillations(loader_t *ld, const xmlNode *node, sl_duty_t *d)
{
    char rule[16] = "";
    int has_rule, has_full, st;
    if ((st = dcx_attr_string(ld, node, "duty", "oscillation-rule", rule, sizeof rule, &has_rule)))
        return st;
    if (has_rule)
        d->dg03_oscillations = strcmp(rule, "dg03") == 0;
    else
        dcx_note_default(ld, "oscillations to revolutions by the kinematic rule (theta/180 deg per oscillation)");
    if ((st = dcx_attr_number(ld, node, "duty@", "full-rotations-per-hour", &d->full_rotations_per_hour, &has_full)))
        return st;
    return has_full ? dcx_check_range(ld, node, "duty@", &duty_full_rotations, d->full_rotations_per_hour) : SL_OK;
}

/* the cycle or spectrum a <use> names: its index in u */
static int use_target(loader_t *ld, const xmlNode *c, const sl_dutycycle_t *dc, sl_use_t *u, int *has_spectrum)
{
    char name[64] = "", spectrum[64] = "";
    int has_cycle, st;
    if ((st = dcx_attr_string(ld, c, "duty: use", "cycle", name, sizeof name, &has_cycle)) ||
        (st = dcx_attr_string(ld, c, "duty: use", "spectrum", spectrum, sizeof spectrum, has_spectrum)))
        return st;
    if (has_cycle == *has_spectrum)
        return dcx_fail(ld, c, "duty: use: give exactly one of cycle and spectrum");
    u->cycle = u->spectrum = (size_t)-1;
    for (size_t k = 0; has_cycle && k < dc->n_cycles; k++)
        if (strcmp(dc->cycle[k].name, name) == 0)
            u->cycle = k;
    for (size_t k = 0; *has_spectrum && k < dc->n_spectra; k++)
        if (strcmp(dc->spectrum[k].name, spectrum) == 0)
            u->spectrum = k;
    if (has_cycle && u->cycle == (size_t)-1)
        return dcx_fail(ld, c, "duty: use@cycle: no cycle is named '%s'", name);
    if (*has_spectrum && u->spectrum == (size_t)-1)
        return dcx_fail(ld, c, "duty: use@spectrum: no spectrum is named '%s'", spectrum);
    return SL_OK;
}

/* a cycle's rate: required, in range, and the cycles an hour must fit in the hour */
static int use_rate_fits(loader_t *ld, const xmlNode *c, const sl_dutycycle_t *dc, const sl_use_t *u, int has_rate)
{
    int st;
    if (!has_rate)
        return dcx_fail(ld, c, "duty: use@cycles-per-hour: is required with a cycle");
    if ((st = dcx_check_range(ld, c, "duty: use@", &use_rate, u->cycles_per_hour)))
        return st;
    const sl_cycle_t *cy = &dc->cycle[u->cycle];
    double length = 0.0; /* s: the cycle's phases end to end */
    for (size_t p = 0; p < cy->n_phases; p++)
        length += cy->phase[p].duration;
    if (u->cycles_per_hour * length > 3600.0 * (1.0 + 1e-9)) /* a rate while the cycle is worked */
        return dcx_fail(ld, c, "duty: use@cycles-per-hour: %g cycles '%s' of %g s an hour take %g s, more than "
                        "the hour has; at most %g of them fit in an hour", u->cycles_per_hour, cy->name, length,
                        u->cycles_per_hour * length, 3600.0 / length);
    return SL_OK;
}

/* one <use>: a cycle at its rate or a spectrum, and its share of the operating time */
static int read_use(loader_t *ld, const xmlNode *c, sl_dutycycle_t *dc, double *shares)
{
    sl_duty_t *d = &dc->duty;
    if (d->n_uses == SL_DUTY_MAX_USES) /* the XSD says so too */
        return dcx_fail(ld, c, "duty: use: at most %d uses are allowed", SL_DUTY_MAX_USES);
    sl_use_t *u = &d->use[d->n_uses];
    int has_spectrum, has_rate, st;
    if ((st = use_target(ld, c, dc, u, &has_spectrum)) ||
        (st = dcx_attr_required(ld, c, "duty: use@", "share", &u->share)) ||
        (st = dcx_attr_number(ld, c, "duty: use@", "cycles-per-hour", &u->cycles_per_hour, &has_rate)) ||
        (st = dcx_check_range(ld, c, "duty: use@", &use_share, u->share)))
        return st;
    if (has_spectrum && has_rate)
        return dcx_fail(ld, c, "duty: use@cycles-per-hour: a spectrum has no cycles (its rows give the "
                        "revolutions)");
    if (has_spectrum)
        u->cycles_per_hour = 0.0;
    else if ((st = use_rate_fits(ld, c, dc, u, has_rate)))
        return st;
    *shares += u->share;
    d->n_uses++;
    return SL_OK;
}

int dcx_read_duty(loader_t *ld, const xmlNode *node)
{
    sl_dutycycle_t *dc = ld->dc;
    sl_duty_t *d = &dc->duty;
    duty_numbers_t n = {0.0, 0.0, d->target_hours, 0.0, 0.0};
    unsigned long given;
    int st;
    if ((st = dcx_read_fields(ld, node, "duty@", duty_numbers, DUTY_NUMBERS, duty_scale, &n, &given)) ||
        (st = read_life_basis(ld, node, d)))
        return st;
    d->hours_per_year = n.hours_per_year;
    if ((st = dcx_check_range(ld, node, "duty@", &duty_hours_per_year, d->hours_per_year)) ||
        (st = duty_target(ld, node, &n, dcx_field_given(duty_numbers, DUTY_NUMBERS, given, "target-years"),
                          dcx_field_given(duty_numbers, DUTY_NUMBERS, given, "target-hours"), d)) ||
        (st = defaulted(ld, node, dcx_field_given(duty_numbers, DUTY_NUMBERS, given, "reliability"), n.reliability,
                        &sl_bearing_default_reliability, &duty_reliability, &d->reliability)) ||
        (st = defaulted(ld, node, dcx_field_given(duty_numbers, DUTY_NUMBERS, given, "application-factor"),
                        n.application_factor, &sl_bearing_default_application_factor, &duty_application_factor,
                        &d->application_factor)) ||
        (st = read_oscillations(ld, node, d)))
        return st;
    double shares = 0.0;
    for (const xmlNode *c = node->children; c; c = c->next)
        if (dcx_is_element(c, "use") && (st = read_use(ld, c, dc, &shares)))
            return st;
    if (fabs(shares - 1.0) > 1e-6)
        return dcx_fail(ld, node, "duty: the shares of operating time add up to %g; they must add up to 1", shares);
    d->present = 1;
    return SL_OK;
}

/* The candidates of the catalogue join the bearings named in the file: the held catalogue's when it was
 * read from the case's catalogue path (its defaults said again), else the file's. */
int dcx_append_catalogue(sl_dutycycle_t *dc, const sl_catalogue_t *held, sl_diag_t *diag)
{
    sl_bearing_t *cat;
    size_t n;
    char source[SL_PATH_MAX]; /* not kept; the catalogue's source attribute, checked whole */
    int st = SL_OK;
    if (held && strcmp(held->path, dc->catalogue) == 0) {
        n = held->n;
        if (!(cat = malloc((n ? n : 1) * sizeof *cat)))
            return sl_diag_set(diag, SL_ENOMEM, dc->catalogue, 0, "out of memory");
        memcpy(cat, held->bearing, n * sizeof *cat);
        for (size_t k = 0; k < held->n_defaults; k++)
            dcx_note_into(dc, held->defaults[k]);
    } else {
        st = sl_catalogue_load(dc->catalogue, &cat, &n, source, sizeof source, dcx_note_into, dc, diag);
    }
    if (st != SL_OK)
        return st;
    sl_bearing_t *all = realloc(dc->bearing, (dc->n_bearings + n + 1) * sizeof *all);
    if (!all) {
        free(cat);
        return sl_diag_set(diag, SL_ENOMEM, dc->catalogue, 0, "out of memory");
    }
    if (n)
        memcpy(all + dc->n_bearings, cat, n * sizeof *cat);
    dc->bearing = all;
    dc->n_bearings += n;
    free(cat);
    return SL_OK;
}

int sl_catalogue_read(const char *path, sl_catalogue_t *cat, sl_diag_t *diag)
{
    memset(cat, 0, sizeof *cat);
    if (strlen(path) >= sizeof cat->path)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "the catalogue path '%.60s...' is %zu bytes long; at most "
                           "%d are allowed", path, strlen(path), SL_PATH_MAX - 1);
    sl_dutycycle_t *notes = calloc(1, sizeof *notes); /* the defaults the bearings get, as a load collects them */
    if (!notes)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    char source[SL_PATH_MAX];
    int st = sl_catalogue_load(path, &cat->bearing, &cat->n, source, sizeof source, dcx_note_into, notes, diag);
    if (st == SL_OK && notes->n_defaults && !(cat->defaults = malloc(notes->n_defaults * sizeof *cat->defaults)))
        st = sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    if (st == SL_OK) {
        memcpy(cat->defaults, notes->defaults, notes->n_defaults * sizeof *cat->defaults);
        cat->n_defaults = notes->n_defaults;
        snprintf(cat->path, sizeof cat->path, "%s", path);
    }
    free(notes);
    if (st != SL_OK)
        sl_catalogue_free(cat);
    return st;
}

void sl_catalogue_free(sl_catalogue_t *cat)
{
    free(cat->bearing);
    free(cat->defaults);
    memset(cat, 0, sizeof *cat);
}

int sl_catalogue_load(const char *path, sl_bearing_t **bearings, size_t *n, char *source,
                      size_t source_size, sl_note_fn note, void *ctx, sl_diag_t *diag)
{
    sl_dutycycle_t scratch;
    memset(&scratch, 0, sizeof scratch);
    loader_t ld = {.path = path, .diag = diag, .dc = &scratch};
    char *buf = NULL;
    size_t len = 0;
    *bearings = NULL;
    *n = 0;
    if (strlen(path) >= SL_PATH_MAX)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "the catalogue path '%.60s...' is %zu bytes long; at most "
                           "%d are allowed", path, strlen(path), SL_PATH_MAX - 1);
    int st = dcx_read_file(&ld, &buf, &len);
    xmlDoc *doc = NULL;
    if (st == SL_OK)
        st = dcx_parse(&ld, buf, len, &doc); /* the same refusals as a duty cycle: encodings, DTDs */
    if (st == SL_OK) {
        const xmlNode *root = xmlDocGetRootElement(doc);
        if (!dcx_is_element(root, "catalogue"))
            st = dcx_fail(&ld, root, "a catalogue needs a <catalogue> root, not <%s>", (const char *)root->name);
        else if (source_size)
            st = dcx_attr_string(&ld, root, "catalogue", "source", source, source_size, NULL);
        if (st == SL_OK)
            st = dcx_read_bearings(&ld, root, bearings, n);
        if (st == SL_OK && *n == 0)
            st = dcx_fail(&ld, root, "catalogue: no <bearing> in it; candidates need one bearing at least");
    }
    xmlFreeDoc(doc);
    for (size_t k = 0; st == SL_OK && note && k < scratch.n_defaults; k++)
        note(ctx, scratch.defaults[k]); /* the catalogue's defaults reach the caller */
    free(buf);
    if (st != SL_OK) {
        free(*bearings);
        *bearings = NULL;
        *n = 0;
    }
    return st;
}
