/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle.c — the duty-cycle XML loader.
 *
 * Order of work, each step refusing what it cannot accept:
 *   1. read the file (at most SL_DUTYCYCLE_MAX_BYTES, exactly that allowed), refuse every
 *      encoding but UTF-8 / US-ASCII (UTF-16/32 by BOM or NUL pattern, EBCDIC, UTF-7, any other
 *      declared encoding), then any DOCTYPE or ENTITY declaration outright (the format needs
 *      none; no entity can then be expanded);
 *   2. parse with XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_IGNORE_ENC only (no NOENT,
 *      DTDLOAD, HUGE, ...), and refuse a parsed document that has a DTD after all;
 *   3. validate against the compiled-in standards/dutycycle.xsd (xsi:schemaLocation ignored);
 *   4. convert to SI and check what the schema cannot: finite numbers inside physical ranges
 *      (SL_DUTYCYCLE_MAX_*: masses, lengths, inertias, joint laws and the digging force at every
 *      sample), at most SL_DUTYCYCLE_MAX_SAMPLES samples in all cycles, positive masses and
 *      durations, unit joint axes, inertia tensors with principal moments >= 0 obeying the
 *      triangle inequality, phases that join up, laws that cover their phase, continuity of
 *      the joint angles between phases, a bounded number of samples.
 * Every error carries file, line and field: "FILE:LINE: error: <field>: <problem>".
 * This file reads the document (machine, cycles, structure, bearings, duty profile);
 * dutycycle_xml.c holds the XML side (steps 1-3, numbers, units, errors).
 */
#include "dutycycle.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "dutycycle_internal.h"
#include "base.h"
#include "measured.h"
#include "roller.h"

/* The arrays that the schema's bounds fill, one slot an element (the bounds' one home is the C
 * constant; tests/test_bounds.py checks that the XSD's maxOccurs equal them; the loader refuses
 * more with a message even when the schema is not asked). */
#define SLOTS(type, member) (sizeof ((type *)0)->member / sizeof ((type *)0)->member[0])
_Static_assert(SLOTS(sl_dutycycle_t, detail) == SL_DUTYCYCLE_MAX_DETAILS, "a <detail> a slot");
_Static_assert(SLOTS(sl_duty_t, use) == SL_DUTY_MAX_USES, "a <use> a slot");
_Static_assert(SLOTS(sl_measured_t, column) == SL_MEASURED_MAX_COLUMNS, "a <column> a slot");
_Static_assert(SLOTS(sl_dutycycle_t, cylinder) == SL_DUTYCYCLE_MAX_CYLINDERS, "a <cylinder> a slot");
_Static_assert(SLOTS(sl_roller_geometry_t, row) == SL_ROLLER_MAX_ROWS, "a roller <row> a slot");
_Static_assert(SL_DUTYCYCLE_MAX_CYLINDERS >= 4, "the cylinders one body may have (the XSD's maxOccurs 4)");
#undef SLOTS


/* |v| <= max, else a refusal naming the quantity and the allowed range */
static int check_range(loader_t *ld, const xmlNode *node, const char *field, const char *what,
                       double v, double max, const char *unit)
{
    if (fabs(v) <= max)
        return SL_OK;
    return dcx_fail(ld, node, "%s: %s %g %s is out of range; allowed: -%g ... %g %s (beyond any real machine)",
                    field, what, v, unit, max, max, unit);
}

/* ---- quantities ------------------------------------------------------------------- */

/* "FIELD@angle" into buf */
static const char *label_angle(char *buf, size_t size, const char *field)
{
    snprintf(buf, size, "%s@angle", field);
    return buf;
}

/* A position vector: 3 components or length + angle in the eta-zeta plane (README). */
static int read_vector(loader_t *ld, const xmlNode *node, const char *field, double out[3])
{
    double length_scale, angle_scale, length = 0.0, angle = 0.0, *v = NULL;
    int has_length, has_angle, st;
    size_t n;
    char label[160];
    snprintf(label, sizeof label, "%s@", field);
    if ((st = dcx_attr_unit(ld, node, field, "unit", SL_UNIT_LENGTH, &length_scale)) ||
        (st = dcx_attr_unit(ld, node, field, "angle-unit", SL_UNIT_ANGLE, &angle_scale)) ||
        (st = dcx_attr_number(ld, node, label, "length", &length, &has_length)) ||
        (st = dcx_attr_number(ld, node, label, "angle", &angle, &has_angle)) ||
        (st = dcx_text_numbers(ld, node, field, &v, &n)))
        return st;
    if (n > 0 && (has_length || has_angle)) {
        free(v);
        return dcx_fail(ld, node, "%s: give either 3 components or length and angle, not both", field);
    }
    if (n > 0) {
        if (n != 3) {
            free(v);
            return dcx_fail(ld, node, "%s: %zu components given, 3 are needed", field, n);
        }
        for (int k = 0; k < 3; k++)
            out[k] = v[k] * length_scale;
        free(v);
        for (int k = 0; k < 3; k++)
            if ((st = check_range(ld, node, field, "a component of", out[k], SL_DUTYCYCLE_MAX_LENGTH, "m")))
                return st;
        return SL_OK;
    }
    free(v);
    if (!has_length || !has_angle)
        return dcx_fail(ld, node, "%s: needs 3 components or both length and angle", field);
    if (length < 0.0)
        return dcx_fail(ld, node, "%s@length: must be >= 0, got %g", field, length);
    if ((st = check_range(ld, node, field, "a length of", length * length_scale, SL_DUTYCYCLE_MAX_LENGTH, "m")) ||
        (st = check_range(ld, node, field, "an angle of", angle * angle_scale, SL_DUTYCYCLE_MAX_ANGLE, "rad")) ||
        (st = dcx_plausible(ld, node, label_angle(label, sizeof label, field), "angle", angle * angle_scale,
                            angle_scale == 1.0 ? "angle-unit" : NULL)))
        return st;
    out[0] = 0.0; /* polar form: (0, L cos phi, L sin phi) */
    out[1] = length * length_scale * cos(angle * angle_scale);
    out[2] = length * length_scale * sin(angle * angle_scale);
    return SL_OK;
}

int dcx_read_vector(loader_t *ld, const xmlNode *node, const char *field, double out[3])
{
    return read_vector(ld, node, field, out);
}

static int read_axis(loader_t *ld, const xmlNode *node, const char *field, double out[3])
{
    double *v;
    size_t n;
    int st = dcx_text_numbers(ld, node, field, &v, &n);
    if (st)
        return st;
    if (n != 3) {
        free(v);
        return dcx_fail(ld, node, "%s: %zu components given, 3 are needed", field, n);
    }
    double norm = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (fabs(norm - 1.0) > 1e-6) {
        free(v);
        return dcx_fail(ld, node, "%s: must be a unit vector, its length is %.9g (allowed 1 +- 1e-6)",
                    field, norm);
    }
    for (int k = 0; k < 3; k++)
        out[k] = v[k] / norm; /* remove the last round-off */
    free(v);
    return SL_OK;
}

/* eigenvalues of a symmetric 3x3 matrix (closed form, Smith 1961, CACM 4(4) 168) */
static void symmetric_eigenvalues(const double a[9], double ev[3])
{
    double p1 = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
    double q = (a[0] + a[4] + a[8]) / 3.0;
    if (p1 == 0.0) {
        ev[0] = a[0]; ev[1] = a[4]; ev[2] = a[8];
        return;
    }
    double p2 = (a[0] - q) * (a[0] - q) + (a[4] - q) * (a[4] - q) + (a[8] - q) * (a[8] - q) + 2.0 * p1;
    double p = sqrt(p2 / 6.0);
    double b[9];
    for (int k = 0; k < 9; k++)
        b[k] = (a[k] - (k % 4 == 0 ? q : 0.0)) / p;
    double det = b[0] * (b[4] * b[8] - b[5] * b[7]) - b[1] * (b[3] * b[8] - b[5] * b[6]) +
                 b[2] * (b[3] * b[7] - b[4] * b[6]);
    double r = det / 2.0;
    double phi = r <= -1.0 ? SL_PI / 3.0 : r >= 1.0 ? 0.0 : acos(r) / 3.0;
    ev[0] = q + 2.0 * p * cos(phi);
    ev[2] = q + 2.0 * p * cos(phi + 2.0 * SL_PI / 3.0);
    ev[1] = 3.0 * q - ev[0] - ev[2];
}

static int read_inertia(loader_t *ld, const xmlNode *node, const char *field, double I[9],
                        int *planar)
{
    static const char *names[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
    static const int index[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    double scale, v[6] = {0}, pxx = 0.0;
    int present[6], has_planar, st, any = 0;
    char label[160];
    snprintf(label, sizeof label, "%s@", field);
    if ((st = dcx_attr_unit(ld, node, field, "unit", SL_UNIT_INERTIA, &scale)) ||
        (st = dcx_attr_number(ld, node, label, "planar-xx", &pxx, &has_planar)))
        return st;
    for (int k = 0; k < 6; k++) {
        if ((st = dcx_attr_number(ld, node, label, names[k], &v[k], &present[k])))
            return st;
        any |= present[k];
    }
    memset(I, 0, 9 * sizeof *I);
    *planar = has_planar;
    if (has_planar) {
        if (any)
            return dcx_fail(ld, node, "%s: planar-xx excludes xx, yy, zz, xy, xz and yz", field);
        if (pxx < 0.0)
            return dcx_fail(ld, node, "%s@planar-xx: must be >= 0, got %g", field, pxx);
        I[0] = pxx * scale;
        return check_range(ld, node, field, "planar-xx of", I[0], SL_DUTYCYCLE_MAX_INERTIA, "kg·m²");
    }
    if (!present[0] || !present[1] || !present[2])
        return dcx_fail(ld, node, "%s: needs xx, yy and zz (or planar-xx for a planar model)", field);
    for (int k = 0; k < 6; k++) {
        I[3 * index[k][0] + index[k][1]] = v[k] * scale;
        I[3 * index[k][1] + index[k][0]] = v[k] * scale;
        char what[16];
        snprintf(what, sizeof what, "%s of", names[k]);
        if ((st = check_range(ld, node, field, what, v[k] * scale, SL_DUTYCYCLE_MAX_INERTIA, "kg·m²")))
            return st;
    }
    double ev[3];
    symmetric_eigenvalues(I, ev);
    double tol = 1e-9 * (fabs(I[0]) + fabs(I[4]) + fabs(I[8]) + 1e-300);
    for (int k = 0; k < 3; k++)
        if (ev[k] < -tol)
            return dcx_fail(ld, node, "%s: principal moment %g kg·m² is negative; no body has this "
                        "inertia (off-diagonals are the negated products of inertia)", field, ev[k]);
    for (int k = 0; k < 3; k++)
        if (ev[k] > ev[(k + 1) % 3] + ev[(k + 2) % 3] + tol)
            return dcx_fail(ld, node, "%s: principal moments %g, %g, %g kg·m² break the triangle "
                        "inequality (each must be <= the sum of the other two)", field,
                        ev[0], ev[1], ev[2]);
    return SL_OK;
}

static int read_mass(loader_t *ld, const xmlNode *node, const char *field, double *mass)
{
    double scale;
    int st;
    char label[160];
    snprintf(label, sizeof label, "%s@", field);
    if ((st = dcx_attr_unit(ld, node, field, "mass-unit", SL_UNIT_MASS, &scale)) ||
        (st = dcx_attr_required(ld, node, label, "mass", mass)))
        return st;
    if (!(*mass > 0.0))
        return dcx_fail(ld, node, "%s@mass: must be > 0 kg, got %g", field, *mass);
    double given = *mass;
    *mass *= scale;
    if (!(*mass <= SL_DUTYCYCLE_MAX_MASS))
        return dcx_fail(ld, node, "%s@mass: %g %s is out of range; allowed: > 0 ... %g kg (beyond any real "
                        "machine)", field, given, scale == 1.0 ? "kg" : "t", SL_DUTYCYCLE_MAX_MASS);
    return SL_OK;
}

/* ---- machine ---------------------------------------------------------------------- */

static int read_body(loader_t *ld, const xmlNode *node, sl_body_t *b, int is_last)
{
    char field[128];
    int st;
    if ((st = dcx_attr_string(ld, node, "body", "name", b->name, sizeof b->name, NULL)))
        return st;
    snprintf(field, sizeof field, "body '%s'", b->name);
    if ((st = read_mass(ld, node, field, &b->mass)))
        return st;
    char sub[192];
    snprintf(sub, sizeof sub, "%s: axis", field);
    if ((st = read_axis(ld, dcx_child(node, "axis"), sub, b->axis)))
        return st;
    snprintf(sub, sizeof sub, "%s: centre", field);
    if ((st = read_vector(ld, dcx_child(node, "centre"), sub, b->centre)))
        return st;
    const xmlNode *next = dcx_child(node, "next-joint");
    if (next && is_last)
        return dcx_fail(ld, next, "%s: next-joint: the last body has no next joint", field);
    if (!next && !is_last)
        return dcx_fail(ld, node, "%s: next-joint: is required for every body but the last", field);
    snprintf(sub, sizeof sub, "%s: next-joint", field);
    if (next && (st = read_vector(ld, next, sub, b->next_joint)))
        return st;
    snprintf(sub, sizeof sub, "%s: inertia", field);
    return read_inertia(ld, dcx_child(node, "inertia"), sub, b->inertia, &b->planar);
}

static int read_tool(loader_t *ld, const xmlNode *body, sl_machine_t *mc)
{
    const xmlNode *tool = dcx_child(body, "tool");
    if (!tool) /* no tool: no digging force can be applied (checked with the phases) */
        return SL_OK;
    double angle_scale, force_scale;
    char polar_unit[8] = "", force_unit[8] = "";
    int has_polar_unit, has_force_unit, st;
    if ((st = read_vector(ld, tool, "tool", mc->tool)) ||
        (st = dcx_attr_string(ld, tool, "tool", "angle-unit", polar_unit, sizeof polar_unit, &has_polar_unit)) ||
        (st = dcx_attr_string(ld, tool, "tool", "force-angle-unit", force_unit, sizeof force_unit, &has_force_unit)) ||
        (st = dcx_attr_unit(ld, tool, "tool", "angle-unit", SL_UNIT_ANGLE, &angle_scale)) ||
        (st = dcx_attr_unit(ld, tool, "tool", "force-angle-unit", SL_UNIT_ANGLE, &force_scale)) ||
        (st = dcx_attr_required(ld, tool, "tool@", "bottom-angle", &mc->bottom_angle)) ||
        (st = dcx_attr_required(ld, tool, "tool@", "delta", &mc->delta)))
        return st;
    /* angle-unit covers K's polar angle only; bottom-angle and delta have force-angle-unit.
     * Earlier files let angle-unit cover all three: one that says deg without saying the
     * unit of the force's angles is ambiguous, and read in radians it would turn the digging
     * force by up to 57 times the angle meant: refused, never guessed. */
    if (has_polar_unit && angle_scale != 1.0 && !has_force_unit)
        return dcx_fail(ld, tool, "tool@angle-unit: '%s' covers only the polar angle of K; give force-angle-unit "
                        "(rad or deg) for bottom-angle and delta as well, so that their unit is not a guess",
                        polar_unit);
    mc->bottom_angle *= force_scale;
    mc->delta *= force_scale;
    if ((st = check_range(ld, tool, "tool@bottom-angle", "an angle of", mc->bottom_angle, SL_DUTYCYCLE_MAX_ANGLE, "rad")) ||
        (st = check_range(ld, tool, "tool@delta", "an angle of", mc->delta, SL_DUTYCYCLE_MAX_ANGLE, "rad")))
        return st;
    /* degrees declared rad (the default): beyond a full turn, refused (standards/plausibility.csv) */
    const char *attr = force_scale == 1.0 ? "force-angle-unit" : NULL;
    if ((st = dcx_plausible(ld, tool, "tool@bottom-angle", "angle", mc->bottom_angle, attr)) ||
        (st = dcx_plausible(ld, tool, "tool@delta", "angle", mc->delta, attr)))
        return st;
    return SL_OK;
}

int dcx_body_index(const sl_machine_t *mc, const char *name)
{
    for (size_t i = 0; i < mc->n_bodies; i++)
        if (strcmp(mc->body[i].name, name) == 0)
            return (int)i;
    return -1;
}

static int read_payload(loader_t *ld, const xmlNode *node, sl_machine_t *mc, size_t k)
{
    sl_payload_t *p = &mc->payload[k];
    char field[128], body[64] = "", sub[192];
    int planar, st;
    if ((st = dcx_attr_string(ld, node, "payload", "name", p->name, sizeof p->name, NULL)))
        return st;
    snprintf(field, sizeof field, "payload '%s'", p->name);
    if ((st = dcx_attr_string(ld, node, field, "body", body, sizeof body, NULL)))
        return st;
    mc->payload_body[k] = dcx_body_index(mc, body);
    if (mc->payload_body[k] < 0)
        return dcx_fail(ld, node, "%s@body: no body is named '%s'", field, body);
    for (size_t j = 0; j < k; j++)
        if (strcmp(mc->payload[j].name, p->name) == 0)
            return dcx_fail(ld, node, "%s@name: a payload of this name is already defined", field);
    if ((st = read_mass(ld, node, field, &p->mass)))
        return st;
    snprintf(sub, sizeof sub, "%s: centre", field);
    if ((st = read_vector(ld, dcx_child(node, "centre"), sub, p->centre)))
        return st;
    snprintf(sub, sizeof sub, "%s: inertia", field);
    return read_inertia(ld, dcx_child(node, "inertia"), sub, p->inertia, &planar);
}

static int read_machine(loader_t *ld, const xmlNode *node, sl_machine_t *mc, int *has_tool)
{
    int st;
    const xmlNode *g = dcx_child(node, "gravity");
    mc->gravity[0] = 0.0; mc->gravity[1] = 0.0; mc->gravity[2] = -9.81; /* README default */
    if (g) {
        double *v, scale;
        size_t n;
        if ((st = dcx_attr_unit(ld, g, "gravity", "unit", SL_UNIT_ACCELERATION, &scale)) ||
            (st = dcx_text_numbers(ld, g, "gravity", &v, &n)))
            return st;
        if (n != 3) {
            free(v);
            return dcx_fail(ld, g, "gravity: %zu components given, 3 are needed", n);
        }
        for (int k = 0; k < 3; k++) mc->gravity[k] = v[k] * scale;
        free(v);
        for (int k = 0; k < 3; k++)
            if ((st = check_range(ld, g, "gravity", "a component of", mc->gravity[k], SL_DUTYCYCLE_MAX_GRAVITY, "m/s²")))
                return st;
    } else {
        dcx_note_default(ld, "gravity (0, 0, -9.81) m/s² (no <gravity> given)");
    }
    if ((st = read_vector(ld, dcx_child(node, "ring-to-slew-axis"), "ring-to-slew-axis",
                          mc->ring_to_slew_axis)))
        return st;
    mc->n_bodies = dcx_count_children(node, "body");
    if (mc->n_bodies > SL_DUTYCYCLE_MAX_BODIES) /* the XSD says so too */
        return dcx_fail(ld, node, "machine: %zu bodies: at most %d are allowed", mc->n_bodies, SL_DUTYCYCLE_MAX_BODIES);
    mc->n_payloads = dcx_count_children(node, "payload");
    mc->body = calloc(mc->n_bodies, sizeof *mc->body);
    mc->payload = calloc(mc->n_payloads + 1, sizeof *mc->payload);
    mc->payload_body = calloc(mc->n_payloads + 1, sizeof *mc->payload_body);
    if (!mc->body || !mc->payload || !mc->payload_body)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "machine: out of memory");
    size_t i = 0, k = 0;
    const xmlNode *last = NULL;
    for (const xmlNode *c = node->children; c; c = c->next) {
        if (dcx_is_element(c, "body")) {
            if ((st = read_body(ld, c, &mc->body[i], i + 1 == mc->n_bodies)))
                return st;
            if (dcx_child(c, "tool") && i + 1 != mc->n_bodies)
                return dcx_fail(ld, dcx_child(c, "tool"), "body '%s': tool: only the last body carries the tool",
                            mc->body[i].name);
            i++;
            last = c;
        }
    }
    if (!last) /* the schema asks for one body at least */
        return dcx_fail(ld, node, "machine: at least one <body> is needed");
    *has_tool = dcx_child(last, "tool") != NULL;
    if ((st = read_tool(ld, last, mc)))
        return st;
    for (const xmlNode *c = node->children; c; c = c->next)
        if (dcx_is_element(c, "payload") && (st = read_payload(ld, c, mc, k++)))
            return st;
    return SL_OK;
}

/* ---- cycles ----------------------------------------------------------------------- */

/* The law at every sample of its phase (the times the kernel will see): finite, and inside the
 * physical ranges, so that no finite coefficient or table value overflows downstream. */
static int check_law_samples(loader_t *ld, const xmlNode *node, const char *field, const sl_law_t *law,
                             const sl_phase_t *ph, int is_force)
{
    static const char *joint_what[3] = {"angle", "rate", "acceleration"};
    static const char *joint_unit[3] = {"rad", "rad/s", "rad/s²"};
    const double joint_max[3] = {SL_DUTYCYCLE_MAX_ANGLE, SL_DUTYCYCLE_MAX_RATE, SL_DUTYCYCLE_MAX_ACCELERATION};
    /* every sample of a short phase; of a long one, SL_DUTYCYCLE_LAW_CHECKS samples evenly
     * spread, ends included (loading stays quick; the kernel checks every sample again) */
    size_t m = ph->n_steps + 1 < SL_DUTYCYCLE_LAW_CHECKS ? ph->n_steps + 1 : SL_DUTYCYCLE_LAW_CHECKS;
    for (size_t j = 0; j < m; j++) {
        size_t k = m == ph->n_steps + 1 ? j : (size_t)((double)j * (double)ph->n_steps / (double)(m - 1) + 0.5);
        double t = sl_phase_time(ph, k), e[3];
        sl_law_eval(law, t, e);
        for (int d = 0; d < 3; d++) {
            if (is_force && d > 0) { /* the force's derivatives: finite is enough */
                if (!isfinite(e[d]))
                    return dcx_fail(ld, node, "%s: the force's %s is not finite at t = %g s", field,
                                    d == 1 ? "rate" : "second derivative", t);
                continue;
            }
            double max = is_force ? SL_DUTYCYCLE_MAX_FORCE : joint_max[d];
            if (!(fabs(e[d]) <= max))
                return dcx_fail(ld, node, "%s: the %s is %g %s at t = %g s; allowed: -%g ... %g %s at every "
                                "sample (beyond any real machine)", field, is_force ? "force" : joint_what[d],
                                e[d], is_force ? "N" : joint_unit[d], t, max, max, is_force ? "N" : joint_unit[d]);
        }
    }
    return SL_OK;
}

static int read_law(loader_t *ld, const xmlNode *holder, const char *field, double scale,
                    const sl_phase_t *ph, int is_force, sl_law_t *law)
{
    double phase_duration = ph->duration;
    const xmlNode *node = NULL;
    for (const xmlNode *c = holder->children; c && !node; c = c->next)
        if (c->type == XML_ELEMENT_NODE)
            node = c;
    if (!node)
        return dcx_fail(ld, holder, "%s: needs a law (polynomial, rest-to-rest or table)", field);
    char sub[192];
    int st;
    sl_diag_t inner;
    sl_diag_clear(&inner);
    if (dcx_is_element(node, "polynomial")) {
        double *c;
        size_t n;
        snprintf(sub, sizeof sub, "%s: polynomial", field);
        if ((st = dcx_text_numbers(ld, node, sub, &c, &n)))
            return st;
        for (size_t k = 0; k < n; k++)
            c[k] *= scale;
        st = n ? sl_law_set_polynomial(law, c, n, &inner) : SL_EINVAL;
        free(c);
        if (!n)
            return dcx_fail(ld, node, "%s: at least one coefficient is needed", sub);
    } else if (dcx_is_element(node, "rest-to-rest")) {
        double from, to, start = 0.0, duration = 0.0;
        int has_start, has_duration;
        snprintf(sub, sizeof sub, "%s: rest-to-rest@", field);
        if ((st = dcx_attr_required(ld, node, sub, "from", &from)) ||
            (st = dcx_attr_required(ld, node, sub, "to", &to)) ||
            (st = dcx_attr_number(ld, node, sub, "start", &start, &has_start)) ||
            (st = dcx_attr_number(ld, node, sub, "duration", &duration, &has_duration)))
            return st;
        if (!has_duration)
            duration = phase_duration - start;
        if (start < 0.0 || !(duration > 0.0) || start + duration > phase_duration * (1.0 + 1e-12))
            return dcx_fail(ld, node, "%sstart, duration: the move (%g s from %g s) must lie inside the "
                        "phase (0 to %g s) and last > 0 s", sub, duration, start, phase_duration);
        st = sl_law_set_rest_to_rest(law, from * scale, to * scale, start, duration, &inner);
    } else {
        double *v;
        size_t n;
        char ends[16] = "natural";
        snprintf(sub, sizeof sub, "%s: table", field);
        if ((st = dcx_attr_string(ld, node, sub, "ends", ends, sizeof ends, NULL)) ||
            (st = dcx_text_numbers(ld, node, sub, &v, &n)))
            return st;
        if (n < 4 || n % 2) {
            free(v);
            return dcx_fail(ld, node, "%s: needs pairs 't value', at least two; got %zu numbers", sub, n);
        }
        size_t m = n / 2;
        double *t = malloc(m * sizeof *t), *y = malloc(m * sizeof *y);
        if (!t || !y) {
            free(v); free(t); free(y);
            return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "%s: out of memory", sub);
        }
        for (size_t k = 0; k < m; k++) {
            t[k] = v[2 * k];
            y[k] = v[2 * k + 1] * scale;
        }
        free(v);
        if (t[0] > 1e-9 || t[m - 1] < phase_duration - 1e-9) {
            double t0 = t[0], t1 = t[m - 1];
            free(t); free(y);
            return dcx_fail(ld, node, "%s: samples span %g to %g s; they must cover the phase, 0 to %g s",
                        sub, t0, t1, phase_duration);
        }
        st = sl_law_set_table(law, t, y, m, strcmp(ends, "at-rest") == 0 ? SL_SPLINE_AT_REST
                                                                         : SL_SPLINE_NATURAL, &inner);
        free(t);
        free(y);
    }
    if (st != SL_OK)
        return dcx_fail(ld, node, "%s: %s", field, inner.message);
    return check_law_samples(ld, node, field, law, ph, is_force);
}

/* the largest digging force so far, where it is (checked against the machine's weight once
 * the cycles are read: dcx_check_cycles_plausible) */
static void note_force_peak(loader_t *ld, const xmlNode *node, const char *field, double peak)
{
    if (!(peak > ld->force_peak))
        return;
    ld->force_peak = peak;
    ld->force_node = node;
    snprintf(ld->force_field, sizeof ld->force_field, "%s", field);
}

/* the times of a <phase> read after its temperature, in this order */
typedef struct {
    double duration, step, start;
} phase_times_t;

static const dcx_field_t phase_times[] = {
    {"duration", offsetof(phase_times_t, duration), 1, DCX_PLAIN},
    {"step", offsetof(phase_times_t, step), 0, DCX_PLAIN},
    {"start", offsetof(phase_times_t, start), 0, DCX_PLAIN},
};
enum { PHASE_TIMES = sizeof phase_times / sizeof phase_times[0] };
static const double phase_scale[DCX_N_SCALES] = {1.0, 1.0, 1.0, 1.0}; /* s, as the schema says */
static const dcx_range_t phase_temperature = {"temperature", -60.0, 200.0, 1, 1, "-60 ... 200 °C"};

/* the phase's own operating temperature (NAN when not given: the lubricant's) */
static int read_phase_temperature(loader_t *ld, const xmlNode *node, const char *field, sl_phase_t *ph)
{
    int has_temperature;
    int st = dcx_attr_number(ld, node, field, "temperature", &ph->temperature, &has_temperature);
    if (st != SL_OK)
        return st;
    if (!has_temperature) {
        ph->temperature = NAN;
        return SL_OK;
    }
    return dcx_check_range(ld, node, field, &phase_temperature, ph->temperature);
}

/* a given start must be where the previous phase (or the cycle) ends */
static int check_phase_start(loader_t *ld, const xmlNode *node, const char *field, size_t p, double start,
                             const sl_phase_t *ph)
{
    if (fabs(start - ph->start) <= 1e-9 * (1.0 + ph->start))
        return SL_OK;
    return dcx_fail(ld, node, "%sstart: %g s %s %g s %s at %g s; phases must join up", field,
                    start, start > ph->start ? "leaves a gap of" : "overlaps by",
                    fabs(start - ph->start), p ? "with the previous phase, which ends" : "with the cycle, which starts",
                    ph->start);
}

/* the sampling step within the duration, a whole number of steps, the samples of all cycles bounded */
static int phase_steps(loader_t *ld, const xmlNode *node, const char *field, sl_phase_t *ph)
{
    char allowed[64];
    snprintf(allowed, sizeof allowed, "> 0 and <= the duration %g s", ph->duration);
    const dcx_range_t step = {"step", 0.0, ph->duration, 1, 0, allowed};
    int st = dcx_check_range(ld, node, field, &step, ph->step);
    if (st != SL_OK)
        return st;
    double steps = ph->duration / ph->step;
    if (ld->samples + steps > (double)SL_DUTYCYCLE_MAX_SAMPLES)
        return dcx_fail(ld, node, "%sstep: %g s over %g s makes %.0f samples in all cycles, more than the %lu "
                        "that `run` streams in about ten minutes; use a larger step", field,
                        ph->step, ph->duration, ld->samples + steps, SL_DUTYCYCLE_MAX_SAMPLES);
    ph->n_steps = (size_t)llround(steps);
    if (fabs((double)ph->n_steps * ph->step - ph->duration) > 1e-9 * ph->duration)
        return dcx_fail(ld, node, "%sstep: the duration %g s is not a whole number of steps of %g s",
                        field, ph->duration, ph->step);
    return SL_OK;
}

/* temperature, duration, step (the phase's or its cycle's) and start of phase p */
static int read_phase_times(loader_t *ld, const xmlNode *node, const char *field, sl_cycle_t *cy, size_t p,
                            double cycle_step, int has_cycle_step)
{
    sl_phase_t *ph = &cy->phase[p];
    phase_times_t t = {0.0, 0.0, 0.0};
    unsigned long given;
    int st;
    if ((st = read_phase_temperature(ld, node, field, ph)) ||
        (st = dcx_read_fields(ld, node, field, phase_times, PHASE_TIMES, phase_scale, &t, &given)))
        return st;
    ph->duration = t.duration;
    char allowed[64];
    snprintf(allowed, sizeof allowed, "> 0 s and at most %g s (a day)", SL_DUTYCYCLE_MAX_DURATION);
    const dcx_range_t duration = {"duration", 0.0, SL_DUTYCYCLE_MAX_DURATION, 1, 0, allowed};
    if ((st = dcx_check_range(ld, node, field, &duration, ph->duration)))
        return st;
    ph->start = p ? cy->phase[p - 1].start + cy->phase[p - 1].duration : 0.0;
    if (dcx_field_given(phase_times, PHASE_TIMES, given, "start") &&
        (st = check_phase_start(ld, node, field, p, t.start, ph)))
        return st;
    ph->step = t.step;
    if (!dcx_field_given(phase_times, PHASE_TIMES, given, "step")) {
        if (!has_cycle_step)
            return dcx_fail(ld, node, "%sstep: no sampling step on the phase or its cycle", field);
        ph->step = cycle_step;
    }
    return phase_steps(ld, node, field, ph);
}

/* a <joint>'s law (seen: the joints given so far in the phase) */
static int read_joint(loader_t *ld, const xmlNode *c, const char *field, sl_phase_t *ph, int *seen)
{
    char sub[256], body[64] = "";
    double scale;
    snprintf(sub, sizeof sub, "%s: joint", field);
    int st = dcx_attr_string(ld, c, sub, "body", body, sizeof body, NULL);
    if (st != SL_OK)
        return st;
    snprintf(sub, sizeof sub, "%s: joint '%s'", field, body);
    int j = dcx_body_index(&ld->dc->machine, body);
    if (j < 0)
        return dcx_fail(ld, c, "%s@body: no body is named '%s'", sub, body);
    if (seen[j])
        return dcx_fail(ld, c, "%s: a second law for the same joint", sub);
    if ((st = dcx_attr_unit(ld, c, sub, "unit", SL_UNIT_ANGLE, &scale)))
        return st;
    seen[j] = 1;
    if ((st = read_law(ld, c, sub, scale, ph, 0, &ph->joint[j])) || j == 0)
        return st;
    /* a front joint (boom, stick, bucket) stated beyond a full turn: degrees declared rad; the
     * slewing platform (j = 0) may turn any number of times */
    return dcx_plausible(ld, c, sub, "angle", dcx_law_stated_peak(&ph->joint[j]), scale == 1.0 ? "unit" : NULL);
}

/* a <digging-force>'s law, at the tool of the last body */
static int read_force(loader_t *ld, const xmlNode *c, const char *field, sl_phase_t *ph, int has_tool)
{
    char sub[256];
    double scale;
    int st;
    snprintf(sub, sizeof sub, "%s: digging-force", field);
    if (!has_tool)
        return dcx_fail(ld, c, "%s: the last body has no <tool>, so no digging force can act", sub);
    if ((st = dcx_attr_unit(ld, c, sub, "unit", SL_UNIT_FORCE, &scale)) ||
        (st = read_law(ld, c, sub, scale, ph, 1, &ph->force)))
        return st;
    note_force_peak(ld, c, sub, dcx_law_peak(&ph->force, ph));
    return SL_OK;
}

/* a <carry>: the payload the phase carries */
static int read_carry(loader_t *ld, const xmlNode *c, const char *field, sl_phase_t *ph)
{
    const sl_machine_t *mc = &ld->dc->machine;
    char sub[256], name[64] = "";
    snprintf(sub, sizeof sub, "%s: carry", field);
    int st = dcx_attr_string(ld, c, sub, "payload", name, sizeof name, NULL);
    if (st != SL_OK)
        return st;
    for (size_t k = 0; k < mc->n_payloads; k++)
        if (strcmp(mc->payload[k].name, name) == 0)
            ph->payload = (int)k;
    if (ph->payload < 0)
        return dcx_fail(ld, c, "%s: carry@payload: no payload is named '%s'", field, name);
    return SL_OK;
}

/* the children of a <phase> in document order: joint laws, a digging force, a dig, a carry */
static int read_phase_children(loader_t *ld, const xmlNode *node, const char *field, sl_phase_t *ph, int has_tool,
                               int *seen, const xmlNode **dig, const xmlNode **force)
{
    int st = SL_OK;
    for (const xmlNode *c = node->children; c && st == SL_OK; c = c->next) {
        if (dcx_is_element(c, "joint")) {
            st = read_joint(ld, c, field, ph, seen);
        } else if (dcx_is_element(c, "digging-force")) {
            *force = c;
            st = read_force(ld, c, field, ph, has_tool);
        } else if (dcx_is_element(c, "dig")) {
            *dig = c;
        } else if (dcx_is_element(c, "carry")) {
            st = read_carry(ld, c, field, ph);
        }
    }
    return st;
}

static int read_phase(loader_t *ld, const xmlNode *node, sl_cycle_t *cy, size_t p,
                      double cycle_step, int has_cycle_step, int has_tool)
{
    const sl_machine_t *mc = &ld->dc->machine;
    sl_phase_t *ph = &cy->phase[p];
    char field[160];
    int st;
    snprintf(field, sizeof field, "cycle '%s': phase", cy->name);
    if ((st = dcx_attr_string(ld, node, field, "name", ph->name, sizeof ph->name, NULL)))
        return st;
    snprintf(field, sizeof field, "cycle '%s': phase '%s'@", cy->name, ph->name);
    ph->payload = -1;
    if ((st = read_phase_times(ld, node, field, cy, p, cycle_step, has_cycle_step)))
        return st;
    ph->joint = calloc(cy->n_joints, sizeof *ph->joint);
    if (!ph->joint)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "%s: out of memory", field);
    int *seen = calloc(cy->n_joints, sizeof *seen);
    if (!seen)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "%s: out of memory", field);
    snprintf(field, sizeof field, "cycle '%s': phase '%s'", cy->name, ph->name);
    const xmlNode *dig = NULL, *force = NULL;
    st = read_phase_children(ld, node, field, ph, has_tool, seen, &dig, &force);
    if (st == SL_OK)
        ld->samples += (double)ph->n_steps;
    for (size_t j = 0; j < cy->n_joints && st == SL_OK; j++)
        if (!seen[j])
            st = dcx_fail(ld, node, "%s: no law for joint '%s'; every joint needs one in every phase",
                          field, mc->body[j].name);
    free(seen);
    if (st == SL_OK && dig && force)
        st = dcx_fail(ld, dig, "%s: both <digging-force> and <dig>: F_W comes from one of them", field);
    else if (st == SL_OK && dig)
        st = dcx_read_dig(ld, dig, field, ph, cy->n_joints);
    return st;
}

/* The joint angles must be continuous across phase boundaries; a jump in rate is a warning. */
static int check_continuity(loader_t *ld, const xmlNode *node, const sl_cycle_t *cy, size_t p)
{
    const sl_phase_t *a = &cy->phase[p - 1], *b = &cy->phase[p];
    for (size_t j = 0; j < cy->n_joints; j++) {
        double ea[3], eb[3];
        sl_law_eval(&a->joint[j], a->duration, ea);
        sl_law_eval(&b->joint[j], 0.0, eb);
        const char *body = ld->dc->machine.body[j].name;
        if (fabs(ea[0] - eb[0]) > 1e-6)
            return dcx_fail(ld, node, "cycle '%s': phase '%s': joint '%s': starts at %.9g rad but phase "
                        "'%s' ends at %.9g rad; joint angles must join up (within 1e-6 rad)",
                        cy->name, b->name, body, eb[0], a->name, ea[0]);
        if (fabs(ea[1] - eb[1]) > 1e-6)
            dcx_warn(ld, "cycle '%s': joint '%s': rate jumps from %.4g to %.4g rad/s entering phase '%s' "
                 "(an impulsive acceleration the kernel does not see)", cy->name, body, ea[1], eb[1], b->name);
    }
    return SL_OK;
}

static int read_cycle(loader_t *ld, const xmlNode *node, sl_cycle_t *cy, int has_tool)
{
    double step = 0.0;
    int has_step, st;
    char field[128];
    if ((st = dcx_attr_string(ld, node, "cycle", "name", cy->name, sizeof cy->name, NULL)))
        return st;
    snprintf(field, sizeof field, "cycle '%s'@", cy->name);
    if ((st = dcx_attr_number(ld, node, field, "step", &step, &has_step)))
        return st;
    const xmlNode *measured = dcx_child(node, "measured");
    if (measured) /* a measured history: the samples come from a file */
        return dcx_read_measured(ld, measured, cy, &ld->dc->measured[cy - ld->dc->cycle]);
    cy->n_joints = ld->dc->machine.n_bodies;
    cy->n_phases = dcx_count_children(node, "phase");
    if (cy->n_phases > SL_DUTYCYCLE_MAX_PHASES) /* the XSD says so too */
        return dcx_fail(ld, node, "cycle '%s': %zu phases: at most %d are allowed", cy->name, cy->n_phases, SL_DUTYCYCLE_MAX_PHASES);
    cy->phase = calloc(cy->n_phases, sizeof *cy->phase);
    if (!cy->phase)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "%s: out of memory", field);
    size_t p = 0;
    ld->samples += 1.0; /* the cycle's end point */
    for (const xmlNode *c = node->children; c; c = c->next) {
        if (!dcx_is_element(c, "phase"))
            continue;
        for (size_t k = 0; k < p; k++) {
            char name[64] = "";
            if ((st = dcx_attr_string(ld, c, field, "name", name, sizeof name, NULL)))
                return st;
            if (strcmp(cy->phase[k].name, name) == 0)
                return dcx_fail(ld, c, "cycle '%s': phase '%s': a phase of this name already exists",
                            cy->name, name);
        }
        if ((st = read_phase(ld, c, cy, p, step, has_step, has_tool)))
            return st;
        if (p > 0 && (st = check_continuity(ld, c, cy, p)))
            return st;
        p++;
    }
    return SL_OK;
}

static void note_planar_models(loader_t *ld)
{
    const sl_dutycycle_t *dc = ld->dc;
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_cycle_t *cy = &dc->cycle[c];
        int slews = 0;
        for (size_t p = 0; p < cy->n_phases && !slews; p++) {
            const sl_law_t *law = &cy->phase[p].joint[0];
            double a[3], b[3];
            sl_law_eval(law, 0.0, a);
            sl_law_eval(law, cy->phase[p].duration, b);
            int moving_polynomial = 0;
            for (size_t k = 1; law->kind == SL_LAW_POLYNOMIAL && k < law->n; k++)
                moving_polynomial |= law->coef[k] != 0.0;
            slews = law->kind == SL_LAW_TABLE || a[0] != b[0] || moving_polynomial;
        }
        for (size_t i = 0; i < dc->machine.n_bodies && slews; i++)
            if (dc->machine.body[i].planar)
                dcx_warn(ld, "cycle '%s' turns the first joint, but body '%s' has a planar inertia (xx "
                     "only): its yy, zz and products of inertia were taken as zero", cy->name,
                     dc->machine.body[i].name);
    }
}

/* <candidates catalogue="PATH">: PATH relative to the file, the whole of it or a refusal */
static int read_catalogue_path(loader_t *ld, const xmlNode *node)
{
    sl_dutycycle_t *dc = ld->dc;
    xmlChar *v = xmlGetProp(node, (const xmlChar *)"catalogue");
    const char *rel = v ? (const char *)v : "";
    if (!rel[0]) {
        xmlFree(v);
        return dcx_fail(ld, node, "candidates@catalogue: is empty; name the catalogue file of the candidate "
                        "bearings (without candidates, leave out <candidates>)");
    }
    const char *slash = strrchr(ld->path, '/');
    int n;
    if (rel[0] == '/' || !slash)
        n = snprintf(dc->catalogue, sizeof dc->catalogue, "%s", rel);
    else
        n = snprintf(dc->catalogue, sizeof dc->catalogue, "%.*s/%s", (int)(slash - ld->path), ld->path, rel);
    size_t rel_len = strlen(rel);
    xmlFree(v);
    if (n < 0 || (size_t)n >= sizeof dc->catalogue) {
        dc->catalogue[0] = '\0';
        return dcx_fail(ld, node, "candidates@catalogue: the path (%zu bytes, %d with this file's folder) is "
                        "too long; at most %d bytes are allowed", rel_len, n, SL_PATH_MAX - 1);
    }
    return SL_OK;
}

static int read_document(loader_t *ld, const xmlNode *root)
{
    sl_dutycycle_t *dc = ld->dc;
    int has_tool = 0, st;
    if ((st = dcx_attr_string(ld, root, (const char *)root->name, "name", dc->name, sizeof dc->name, NULL)))
        return st;
    if (!dcx_is_element(root, "dutycycle"))
        return dcx_fail(ld, root, "this is a <%s>, not a <dutycycle>", (const char *)root->name);
    const xmlNode *node;
    if ((node = dcx_child(root, "document")) && (st = dcx_read_document(ld, node)))
        return st;
    if ((st = read_machine(ld, dcx_child(root, "machine"), &dc->machine, &has_tool)))
        return st;
    ld->has_tool = has_tool;
    if ((st = dcx_read_hydraulics(ld, dcx_child(root, "machine"))) ||
        (st = dcx_check_machine_plausible(ld, dcx_child(root, "machine"))))
        return st;
    dc->n_cycles = dcx_count_children(root, "cycle");
    if (dc->n_cycles > SL_DUTYCYCLE_MAX_CYCLES) /* the XSD says so too */
        return dcx_fail(ld, root, "%zu cycles: at most %d are allowed", dc->n_cycles, SL_DUTYCYCLE_MAX_CYCLES);
    dc->cycle = calloc(dc->n_cycles, sizeof *dc->cycle);
    dc->measured = calloc(dc->n_cycles ? dc->n_cycles : 1, sizeof *dc->measured);
    if (!dc->cycle || !dc->measured)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "cycle: out of memory");
    size_t k = 0;
    for (const xmlNode *c = root->children; c; c = c->next) {
        if (!dcx_is_element(c, "cycle"))
            continue;
        for (size_t j = 0; j < k; j++) {
            char name[64] = "";
            if ((st = dcx_attr_string(ld, c, "cycle", "name", name, sizeof name, NULL)))
                return st;
            if (strcmp(dc->cycle[j].name, name) == 0)
                return dcx_fail(ld, c, "cycle '%s': a cycle of this name already exists", name);
        }
        if ((st = read_cycle(ld, c, &dc->cycle[k++], has_tool)))
            return st;
    }
    if ((st = dcx_check_cycles_plausible(ld)))
        return st;
    note_planar_models(ld);
    if ((st = dcx_read_loadcases(ld, root)) || (st = dcx_read_spectra(ld, root)))
        return st;
    if ((node = dcx_child(root, "structure")) && (st = dcx_read_structure(ld, node)))
        return st;
    if ((st = dcx_read_bearings(ld, root, &dc->bearing, &dc->n_bearings)))
        return st;
    if ((node = dcx_child(root, "candidates"))) {
        if ((st = read_catalogue_path(ld, node)))
            return st;
    }
    if ((node = dcx_child(root, "lubricant")) && (st = dcx_read_lubricant(ld, node)))
        return st;
    if ((node = dcx_child(root, "duty")) && (st = dcx_read_duty(ld, node)))
        return st;
    if ((dc->n_bearings || dc->catalogue[0] || dc->n_details) && !dc->duty.present)
        return dcx_fail(ld, root, "bearings to size and structural details need a <duty> profile (hours "
                        "per year, target life, the cycles and their shares)");
    return SL_OK;
}


/* what the duty's options need of every candidate, the catalogue's included (bearing.h) */
static int check_bearings_for_duty(const sl_dutycycle_t *dc, sl_diag_t *diag)
{
    for (size_t k = 0; dc->duty.present && k < dc->n_bearings; k++) {
        int st = sl_bearing_check_life_method(&dc->bearing[k], dc->duty.dg03_oscillations,
                                              dc->duty.life_basis == SL_LIFE_SERVICE_CURVE, diag);
        if (st != SL_OK) {
            sl_diag_default_file(diag, dc->path);
            return st;
        }
    }
    return SL_OK;
}

static int load_buffer(const char *buf, size_t len, const char *name, int light, const sl_catalogue_t *held,
                       sl_dutycycle_t *dc, sl_diag_t *diag);

static int load(const char *path, int light, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    memset(dc, 0, sizeof *dc);
    if (strlen(path) >= SL_PATH_MAX)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "the path '%.60s...' is %zu bytes long; at most %d are "
                           "allowed", path, strlen(path), SL_PATH_MAX - 1);
    loader_t ld = {.path = path, .diag = diag, .dc = dc};
    char *buf = NULL;
    size_t len = 0;
    int st = dcx_read_file(&ld, &buf, &len);
    if (st == SL_OK)
        st = load_buffer(buf, len, path, light, NULL, dc, diag);
    free(buf);
    return st;
}

int sl_dutycycle_load(const char *path, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    return load(path, 0, dc, diag);
}

int sl_dutycycle_load_light(const char *path, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    return load(path, 1, dc, diag);
}

int sl_dutycycle_load_buffer(const char *buf, size_t len, const char *name, sl_dutycycle_t *dc,
                             sl_diag_t *diag)
{
    return load_buffer(buf, len, name, 0, NULL, dc, diag);
}

int sl_dutycycle_load_buffer_with(const char *buf, size_t len, const char *name, const sl_catalogue_t *held,
                                  sl_dutycycle_t *dc, sl_diag_t *diag)
{
    return load_buffer(buf, len, name, 0, held, dc, diag);
}

/* dc zeroed, its path name (SL_OK), or the refusal of a name too long */
static int begin_load(const char *name, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    memset(dc, 0, sizeof *dc);
    if (strlen(name) >= sizeof dc->path)
        return sl_diag_set(diag, SL_EINVAL, NULL, 0, "the path '%.60s...' is %zu bytes long; at most %d are "
                           "allowed", name, strlen(name), SL_PATH_MAX - 1);
    memcpy(dc->path, name, strlen(name) + 1);
    return SL_OK;
}

/* the validated document doc converted into ld's case, the catalogue's candidates appended, the
 * checks of the whole case; on failure the case is left empty but for its path */
static int convert_document(loader_t *ld, const xmlDoc *doc, const sl_catalogue_t *held)
{
    sl_dutycycle_t *dc = ld->dc;
    int st = read_document(ld, xmlDocGetRootElement(doc));
    size_t own = dc->n_bearings; /* the file's; the catalogue's follow */
    if (st == SL_OK && dc->catalogue[0])
        st = dcx_append_catalogue(dc, held, ld->diag);
    if (st == SL_OK)
        st = dcx_check_catalogue_conformity(ld, own);
    if (st == SL_OK)
        st = check_bearings_for_duty(dc, ld->diag);
    if (st == SL_OK)
        st = dcx_check_said(dc, ld->diag);
    if (st != SL_OK) {
        sl_dutycycle_clear(dc);
        memcpy(dc->path, ld->path, strlen(ld->path) + 1);
    }
    return st;
}

static int load_buffer(const char *buf, size_t len, const char *name, int light, const sl_catalogue_t *held,
                       sl_dutycycle_t *dc, sl_diag_t *diag)
{
    int st = begin_load(name, dc, diag);
    if (st != SL_OK)
        return st;
    loader_t ld = {.path = name, .diag = diag, .dc = dc, .light_measured = light};
    sl_sha256(buf, len, dc->sha256);
    xmlDoc *doc;
    if ((st = dcx_parse(&ld, buf, len, &doc)) != SL_OK)
        return st;
    st = convert_document(&ld, doc, held);
    xmlFreeDoc(doc);
    return st;
}

int sl_dutycycle_parse(const char *buf, size_t len, const char *name, struct _xmlDoc **doc, sl_diag_t *diag)
{
    sl_dutycycle_t dc; /* only the loader's messages need it */
    int st = begin_load(name, &dc, diag);
    loader_t ld = {.path = name, .diag = diag, .dc = &dc};
    *doc = NULL;
    if (st == SL_OK)
        st = dcx_read_text(&ld, buf, len, doc);
    if (st == SL_OK && ld.failed) { /* an error libxml2 recovered from: never a document to edit */
        xmlFreeDoc(*doc);
        *doc = NULL;
        st = SL_EINVAL;
    }
    return st;
}

int sl_dutycycle_load_document(struct _xmlDoc *doc, const char *name, const sl_catalogue_t *held,
                               sl_dutycycle_t *dc, sl_diag_t *diag)
{
    int st = begin_load(name, dc, diag);
    if (st != SL_OK)
        return st;
    loader_t ld = {.path = name, .diag = diag, .dc = dc};
    if ((st = dcx_validate_document(&ld, doc)) != SL_OK)
        return st;
    return convert_document(&ld, doc, held);
}

size_t sl_dutycycle_main_cycle(const sl_dutycycle_t *dc)
{
    for (size_t u = 0; dc->duty.present && u < dc->duty.n_uses; u++)
        if (dc->duty.use[u].cycle != (size_t)-1)
            return dc->duty.use[u].cycle; /* the first cycle in the duty (a spectrum has none) */
    return 0;
}

void sl_dutycycle_clear(sl_dutycycle_t *dc)
{
    if (!dc)
        return;
    sl_machine_clear(&dc->machine);
    for (size_t c = 0; dc->cycle && c < dc->n_cycles; c++)
        sl_cycle_clear(&dc->cycle[c]);
    free(dc->cycle);
    free(dc->measured);
    free(dc->bearing);
    dcx_clear_cases(dc);
    memset(dc, 0, sizeof *dc);
}
