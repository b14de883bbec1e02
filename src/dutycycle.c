/* dutycycle.c — the duty-cycle XML loader.
 *
 * Order of work, each step refusing what it cannot accept:
 *   1. read the file (at most SL_DUTYCYCLE_MAX_BYTES) and refuse any DOCTYPE or ENTITY
 *      declaration outright (the format needs none; no entity can then be expanded);
 *   2. parse with XML_PARSE_NONET | XML_PARSE_BIG_LINES only (no NOENT, DTDLOAD, HUGE, ...);
 *   3. validate against the compiled-in standards/dutycycle.xsd (xsi:schemaLocation ignored);
 *   4. convert to SI and check what the schema cannot: finite numbers, positive masses and
 *      durations, unit joint axes, inertia tensors with principal moments >= 0 obeying the
 *      triangle inequality, phases that join up, laws that cover their phase, continuity of
 *      the joint angles between phases, a bounded number of samples.
 * Every error carries file, line and field: "FILE:LINE: error: <field>: <problem>".
 */
#include "dutycycle.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlschemas.h>

#include "sha256.h"

#define PI 3.14159265358979323846

typedef struct {
    const char *path;
    sl_diag_t *diag;
    sl_dutycycle_t *dc;
    int failed;          /* a libxml2 error was already recorded */
} loader_t;

/* ---- errors ---------------------------------------------------------------------- */

static int fail(loader_t *ld, const xmlNode *node, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static int fail(loader_t *ld, const xmlNode *node, const char *fmt, ...)
{
    char msg[SL_DIAG_TEXT];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    long line = node ? xmlGetLineNo(node) : 0;
    return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line > 0 ? line : 0, "%s", msg);
}

static void warn(loader_t *ld, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void warn(loader_t *ld, const char *fmt, ...)
{
    sl_dutycycle_t *dc = ld->dc;
    if (dc->n_warnings >= SL_DUTYCYCLE_MAX_WARNINGS)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(dc->warning[dc->n_warnings++], sizeof dc->warning[0], fmt, ap);
    va_end(ap);
}

/* libxml2 2.12 made the error argument const */
#if LIBXML_VERSION >= 21200
static void xml_error(void *ctx, const xmlError *err)
#else
static void xml_error(void *ctx, xmlErrorPtr err)
#endif
{
    loader_t *ld = ctx;
    if (ld->failed || !err || err->level < XML_ERR_ERROR)
        return;
    ld->failed = 1;
    char msg[SL_DIAG_TEXT];
    snprintf(msg, sizeof msg, "%s", err->message ? err->message : "malformed XML");
    if (strstr(msg, "Excessive depth")) /* libxml2 suggests XML_PARSE_HUGE: not for us */
        snprintf(msg, sizeof msg, "elements nested deeper than 256 levels; a duty cycle needs a handful");
    size_t n = strlen(msg);
    while (n > 0 && (msg[n - 1] == '\n' || msg[n - 1] == ' '))
        msg[--n] = '\0';
    const char *kind = err->domain == XML_FROM_SCHEMASV || err->domain == XML_FROM_SCHEMASP
                           ? "schema" : "xml";
    sl_diag_set(ld->diag, SL_EINVAL, err->file ? err->file : ld->path, err->line, "%s: %s", kind, msg);
}

/* ---- node helpers ----------------------------------------------------------------- */

static int is_element(const xmlNode *n, const char *name)
{
    return n && n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0;
}

static const xmlNode *child(const xmlNode *parent, const char *name)
{
    for (const xmlNode *n = parent->children; n; n = n->next)
        if (is_element(n, name))
            return n;
    return NULL;
}

/* attribute text copied into buf; returns 0 when absent */
static int attr_text(const xmlNode *node, const char *name, char *buf, size_t size)
{
    xmlChar *v = xmlGetProp(node, (const xmlChar *)name);
    if (!v)
        return 0;
    snprintf(buf, size, "%s", (const char *)v);
    xmlFree(v);
    return 1;
}

/* Strict number: the whole token, C locale, finite. */
static int parse_number(loader_t *ld, const xmlNode *node, const char *field, const char *text,
                        double *out)
{
    errno = 0;
    char *end = NULL;
    double v = strtod(text, &end);
    while (end && (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r'))
        end++;
    if (end == text || !end || *end != '\0' || errno == ERANGE)
        return fail(ld, node, "%s: '%s' is not a number", field, text);
    if (!isfinite(v))
        return fail(ld, node, "%s: %s is not allowed, a finite number is needed", field, text);
    *out = v;
    return SL_OK;
}

/* Optional numeric attribute: *present tells whether it was there. */
static int attr_number(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                       double *out, int *present)
{
    char buf[128], label[320];
    *present = attr_text(node, name, buf, sizeof buf);
    if (!*present)
        return SL_OK;
    snprintf(label, sizeof label, "%s%s", field, name);
    return parse_number(ld, node, label, buf, out);
}

static int attr_required(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                         double *out)
{
    int present;
    int st = attr_number(ld, node, field, name, out, &present);
    if (st == SL_OK && !present) /* the schema makes this unreachable; keep the guard */
        return fail(ld, node, "%s%s: is required", field, name);
    return st;
}

/* Whitespace-separated numbers of an element's text, malloc'ed into *out. */
static int text_numbers(loader_t *ld, const xmlNode *node, const char *field, double **out,
                        size_t *count)
{
    *out = NULL;
    *count = 0;
    xmlChar *content = xmlNodeGetContent(node);
    if (!content)
        return SL_OK;
    size_t cap = 0, n = 0;
    double *v = NULL;
    int st = SL_OK;
    char *save = NULL;
    for (char *tok = strtok_r((char *)content, " \t\r\n", &save); tok;
         tok = strtok_r(NULL, " \t\r\n", &save)) {
        if (n == cap) {
            cap = cap ? 2 * cap : 16;
            double *nv = realloc(v, cap * sizeof *v);
            if (!nv) {
                st = sl_diag_set(ld->diag, SL_ENOMEM, ld->path, xmlGetLineNo(node), "%s: out of memory", field);
                break;
            }
            v = nv;
        }
        st = parse_number(ld, node, field, tok, &v[n]);
        if (st != SL_OK)
            break;
        n++;
    }
    xmlFree(content);
    if (st != SL_OK) {
        free(v);
        return st;
    }
    *out = v;
    *count = n;
    return SL_OK;
}

static double unit_scale(const char *unit)
{
    static const struct { const char *name; double scale; } units[] = {
        {"m", 1.0}, {"mm", 1e-3}, {"rad", 1.0}, {"deg", PI / 180.0}, {"kg", 1.0}, {"t", 1e3},
        {"N", 1.0}, {"kN", 1e3}, {"kg·m²", 1.0}, {"kg*m^2", 1.0}, {"t·m²", 1e3}, {"t*m^2", 1e3},
        {"m/s²", 1.0}, {"m/s^2", 1.0}};
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcmp(unit, units[i].name) == 0)
            return units[i].scale;
    return 0.0; /* unknown: the schema's enumerations make this unreachable */
}

/* scale factor of the unit attribute `name` (SI when absent) */
static int attr_unit(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                     double *scale)
{
    char buf[32];
    *scale = 1.0;
    if (!attr_text(node, name, buf, sizeof buf))
        return SL_OK;
    *scale = unit_scale(buf);
    if (*scale == 0.0)
        return fail(ld, node, "%s@%s: unknown unit '%s'", field, name, buf);
    return SL_OK;
}

/* ---- quantities ------------------------------------------------------------------- */

/* A position vector: 3 components or length + angle in the eta-zeta plane (DESIGN.md). */
static int read_vector(loader_t *ld, const xmlNode *node, const char *field, double out[3])
{
    double length_scale, angle_scale, length = 0.0, angle = 0.0, *v = NULL;
    int has_length, has_angle, st;
    size_t n;
    char label[160];
    snprintf(label, sizeof label, "%s@", field);
    if ((st = attr_unit(ld, node, field, "unit", &length_scale)) ||
        (st = attr_unit(ld, node, field, "angle-unit", &angle_scale)) ||
        (st = attr_number(ld, node, label, "length", &length, &has_length)) ||
        (st = attr_number(ld, node, label, "angle", &angle, &has_angle)) ||
        (st = text_numbers(ld, node, field, &v, &n)))
        return st;
    if (n > 0 && (has_length || has_angle)) {
        free(v);
        return fail(ld, node, "%s: give either 3 components or length and angle, not both", field);
    }
    if (n > 0) {
        if (n != 3) {
            free(v);
            return fail(ld, node, "%s: %zu components given, 3 are needed", field, n);
        }
        for (int k = 0; k < 3; k++)
            out[k] = v[k] * length_scale;
        free(v);
        return SL_OK;
    }
    free(v);
    if (!has_length || !has_angle)
        return fail(ld, node, "%s: needs 3 components or both length and angle", field);
    if (length < 0.0)
        return fail(ld, node, "%s@length: must be >= 0, got %g", field, length);
    out[0] = 0.0; /* polar form: (0, L cos phi, L sin phi) */
    out[1] = length * length_scale * cos(angle * angle_scale);
    out[2] = length * length_scale * sin(angle * angle_scale);
    return SL_OK;
}

static int read_axis(loader_t *ld, const xmlNode *node, const char *field, double out[3])
{
    double *v;
    size_t n;
    int st = text_numbers(ld, node, field, &v, &n);
    if (st)
        return st;
    if (n != 3) {
        free(v);
        return fail(ld, node, "%s: %zu components given, 3 are needed", field, n);
    }
    double norm = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (fabs(norm - 1.0) > 1e-6) {
        free(v);
        return fail(ld, node, "%s: must be a unit vector, its length is %.9g (allowed 1 +- 1e-6)",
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
    double phi = r <= -1.0 ? PI / 3.0 : r >= 1.0 ? 0.0 : acos(r) / 3.0;
    ev[0] = q + 2.0 * p * cos(phi);
    ev[2] = q + 2.0 * p * cos(phi + 2.0 * PI / 3.0);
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
    if ((st = attr_unit(ld, node, field, "unit", &scale)) ||
        (st = attr_number(ld, node, label, "planar-xx", &pxx, &has_planar)))
        return st;
    for (int k = 0; k < 6; k++) {
        if ((st = attr_number(ld, node, label, names[k], &v[k], &present[k])))
            return st;
        any |= present[k];
    }
    memset(I, 0, 9 * sizeof *I);
    *planar = has_planar;
    if (has_planar) {
        if (any)
            return fail(ld, node, "%s: planar-xx excludes xx, yy, zz, xy, xz and yz", field);
        if (pxx < 0.0)
            return fail(ld, node, "%s@planar-xx: must be >= 0, got %g", field, pxx);
        I[0] = pxx * scale;
        return SL_OK;
    }
    if (!present[0] || !present[1] || !present[2])
        return fail(ld, node, "%s: needs xx, yy and zz (or planar-xx for a planar model)", field);
    for (int k = 0; k < 6; k++) {
        I[3 * index[k][0] + index[k][1]] = v[k] * scale;
        I[3 * index[k][1] + index[k][0]] = v[k] * scale;
    }
    double ev[3];
    symmetric_eigenvalues(I, ev);
    double tol = 1e-9 * (fabs(I[0]) + fabs(I[4]) + fabs(I[8]) + 1e-300);
    for (int k = 0; k < 3; k++)
        if (ev[k] < -tol)
            return fail(ld, node, "%s: principal moment %g kg·m² is negative; no body has this "
                        "inertia (off-diagonals are the negated products of inertia)", field, ev[k]);
    for (int k = 0; k < 3; k++)
        if (ev[k] > ev[(k + 1) % 3] + ev[(k + 2) % 3] + tol)
            return fail(ld, node, "%s: principal moments %g, %g, %g kg·m² break the triangle "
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
    if ((st = attr_unit(ld, node, field, "mass-unit", &scale)) ||
        (st = attr_required(ld, node, label, "mass", mass)))
        return st;
    if (!(*mass > 0.0))
        return fail(ld, node, "%s@mass: must be > 0 kg, got %g", field, *mass);
    *mass *= scale;
    return SL_OK;
}

/* ---- machine ---------------------------------------------------------------------- */

static int read_body(loader_t *ld, const xmlNode *node, sl_body_t *b, int is_last)
{
    char field[128];
    int st;
    attr_text(node, "name", b->name, sizeof b->name);
    snprintf(field, sizeof field, "body '%s'", b->name);
    if ((st = read_mass(ld, node, field, &b->mass)))
        return st;
    char sub[192];
    snprintf(sub, sizeof sub, "%s: axis", field);
    if ((st = read_axis(ld, child(node, "axis"), sub, b->axis)))
        return st;
    snprintf(sub, sizeof sub, "%s: centre", field);
    if ((st = read_vector(ld, child(node, "centre"), sub, b->centre)))
        return st;
    const xmlNode *next = child(node, "next-joint");
    if (next && is_last)
        return fail(ld, next, "%s: next-joint: the last body has no next joint", field);
    if (!next && !is_last)
        return fail(ld, node, "%s: next-joint: is required for every body but the last", field);
    snprintf(sub, sizeof sub, "%s: next-joint", field);
    if (next && (st = read_vector(ld, next, sub, b->next_joint)))
        return st;
    snprintf(sub, sizeof sub, "%s: inertia", field);
    return read_inertia(ld, child(node, "inertia"), sub, b->inertia, &b->planar);
}

static int read_tool(loader_t *ld, const xmlNode *body, sl_machine_t *mc)
{
    const xmlNode *tool = child(body, "tool");
    if (!tool) /* no tool: no digging force can be applied (checked with the phases) */
        return SL_OK;
    double angle_scale;
    int st;
    if ((st = read_vector(ld, tool, "tool", mc->tool)) ||
        (st = attr_unit(ld, tool, "tool", "angle-unit", &angle_scale)) ||
        (st = attr_required(ld, tool, "tool@", "bottom-angle", &mc->bottom_angle)) ||
        (st = attr_required(ld, tool, "tool@", "delta", &mc->delta)))
        return st;
    mc->bottom_angle *= angle_scale;
    mc->delta *= angle_scale;
    return SL_OK;
}

static int body_index(const sl_machine_t *mc, const char *name)
{
    for (size_t i = 0; i < mc->n_bodies; i++)
        if (strcmp(mc->body[i].name, name) == 0)
            return (int)i;
    return -1;
}

static int read_payload(loader_t *ld, const xmlNode *node, sl_machine_t *mc, size_t k)
{
    sl_payload_t *p = &mc->payload[k];
    char field[128], body[64], sub[192];
    int planar, st;
    attr_text(node, "name", p->name, sizeof p->name);
    attr_text(node, "body", body, sizeof body);
    snprintf(field, sizeof field, "payload '%s'", p->name);
    mc->payload_body[k] = body_index(mc, body);
    if (mc->payload_body[k] < 0)
        return fail(ld, node, "%s@body: no body is named '%s'", field, body);
    for (size_t j = 0; j < k; j++)
        if (strcmp(mc->payload[j].name, p->name) == 0)
            return fail(ld, node, "%s@name: a payload of this name is already defined", field);
    if ((st = read_mass(ld, node, field, &p->mass)))
        return st;
    snprintf(sub, sizeof sub, "%s: centre", field);
    if ((st = read_vector(ld, child(node, "centre"), sub, p->centre)))
        return st;
    snprintf(sub, sizeof sub, "%s: inertia", field);
    return read_inertia(ld, child(node, "inertia"), sub, p->inertia, &planar);
}

static size_t count_children(const xmlNode *parent, const char *name)
{
    size_t n = 0;
    for (const xmlNode *c = parent->children; c; c = c->next)
        n += is_element(c, name);
    return n;
}

static int read_machine(loader_t *ld, const xmlNode *node, sl_machine_t *mc, int *has_tool)
{
    int st;
    const xmlNode *g = child(node, "gravity");
    mc->gravity[0] = 0.0; mc->gravity[1] = 0.0; mc->gravity[2] = -9.81; /* DESIGN.md default */
    if (g) {
        double *v, scale;
        size_t n;
        if ((st = attr_unit(ld, g, "gravity", "unit", &scale)) ||
            (st = text_numbers(ld, g, "gravity", &v, &n)))
            return st;
        if (n != 3) {
            free(v);
            return fail(ld, g, "gravity: %zu components given, 3 are needed", n);
        }
        for (int k = 0; k < 3; k++) mc->gravity[k] = v[k] * scale;
        free(v);
    } else {
        warn(ld, "gravity not given: the default (0, 0, -9.81) m/s² was used");
    }
    if ((st = read_vector(ld, child(node, "ring-to-slew-axis"), "ring-to-slew-axis",
                          mc->ring_to_slew_axis)))
        return st;
    mc->n_bodies = count_children(node, "body");
    mc->n_payloads = count_children(node, "payload");
    mc->body = calloc(mc->n_bodies, sizeof *mc->body);
    mc->payload = calloc(mc->n_payloads + 1, sizeof *mc->payload);
    mc->payload_body = calloc(mc->n_payloads + 1, sizeof *mc->payload_body);
    if (!mc->body || !mc->payload || !mc->payload_body)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "machine: out of memory");
    size_t i = 0, k = 0;
    const xmlNode *last = NULL;
    for (const xmlNode *c = node->children; c; c = c->next) {
        if (is_element(c, "body")) {
            if ((st = read_body(ld, c, &mc->body[i], i + 1 == mc->n_bodies)))
                return st;
            if (child(c, "tool") && i + 1 != mc->n_bodies)
                return fail(ld, child(c, "tool"), "body '%s': tool: only the last body carries the tool",
                            mc->body[i].name);
            i++;
            last = c;
        }
    }
    *has_tool = child(last, "tool") != NULL;
    if ((st = read_tool(ld, last, mc)))
        return st;
    for (const xmlNode *c = node->children; c; c = c->next)
        if (is_element(c, "payload") && (st = read_payload(ld, c, mc, k++)))
            return st;
    return SL_OK;
}

/* ---- cycles ----------------------------------------------------------------------- */

static int read_law(loader_t *ld, const xmlNode *holder, const char *field, double scale,
                    double phase_duration, sl_law_t *law)
{
    const xmlNode *node = NULL;
    for (const xmlNode *c = holder->children; c && !node; c = c->next)
        if (c->type == XML_ELEMENT_NODE)
            node = c;
    if (!node)
        return fail(ld, holder, "%s: needs a law (polynomial, rest-to-rest or table)", field);
    char sub[192];
    int st;
    sl_diag_t inner;
    sl_diag_clear(&inner);
    if (is_element(node, "polynomial")) {
        double *c;
        size_t n;
        snprintf(sub, sizeof sub, "%s: polynomial", field);
        if ((st = text_numbers(ld, node, sub, &c, &n)))
            return st;
        for (size_t k = 0; k < n; k++)
            c[k] *= scale;
        st = n ? sl_law_set_polynomial(law, c, n, &inner) : SL_EINVAL;
        free(c);
        if (!n)
            return fail(ld, node, "%s: at least one coefficient is needed", sub);
    } else if (is_element(node, "rest-to-rest")) {
        double from, to, start = 0.0, duration = 0.0;
        int has_start, has_duration;
        snprintf(sub, sizeof sub, "%s: rest-to-rest@", field);
        if ((st = attr_required(ld, node, sub, "from", &from)) ||
            (st = attr_required(ld, node, sub, "to", &to)) ||
            (st = attr_number(ld, node, sub, "start", &start, &has_start)) ||
            (st = attr_number(ld, node, sub, "duration", &duration, &has_duration)))
            return st;
        if (!has_duration)
            duration = phase_duration - start;
        if (start < 0.0 || !(duration > 0.0) || start + duration > phase_duration * (1.0 + 1e-12))
            return fail(ld, node, "%sstart, duration: the move (%g s from %g s) must lie inside the "
                        "phase (0 to %g s) and last > 0 s", sub, duration, start, phase_duration);
        st = sl_law_set_rest_to_rest(law, from * scale, to * scale, start, duration, &inner);
    } else {
        double *v;
        size_t n;
        char ends[16] = "natural";
        attr_text(node, "ends", ends, sizeof ends);
        snprintf(sub, sizeof sub, "%s: table", field);
        if ((st = text_numbers(ld, node, sub, &v, &n)))
            return st;
        if (n < 4 || n % 2) {
            free(v);
            return fail(ld, node, "%s: needs pairs 't value', at least two; got %zu numbers", sub, n);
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
            return fail(ld, node, "%s: samples span %g to %g s; they must cover the phase, 0 to %g s",
                        sub, t0, t1, phase_duration);
        }
        st = sl_law_set_table(law, t, y, m, strcmp(ends, "at-rest") == 0 ? SL_SPLINE_AT_REST
                                                                         : SL_SPLINE_NATURAL, &inner);
        free(t);
        free(y);
    }
    if (st != SL_OK)
        return fail(ld, node, "%s: %s", field, inner.message);
    return SL_OK;
}

static int read_phase(loader_t *ld, const xmlNode *node, sl_cycle_t *cy, size_t p,
                      double cycle_step, int has_cycle_step, int has_tool)
{
    const sl_machine_t *mc = &ld->dc->machine;
    sl_phase_t *ph = &cy->phase[p];
    char field[160];
    int st, has_step, has_start;
    double start = 0.0;
    attr_text(node, "name", ph->name, sizeof ph->name);
    snprintf(field, sizeof field, "cycle '%s': phase '%s'@", cy->name, ph->name);
    ph->payload = -1;
    if ((st = attr_required(ld, node, field, "duration", &ph->duration)) ||
        (st = attr_number(ld, node, field, "step", &ph->step, &has_step)) ||
        (st = attr_number(ld, node, field, "start", &start, &has_start)))
        return st;
    if (!(ph->duration > 0.0))
        return fail(ld, node, "%sduration: must be > 0 s, got %g", field, ph->duration);
    ph->start = p ? cy->phase[p - 1].start + cy->phase[p - 1].duration : 0.0;
    if (has_start && fabs(start - ph->start) > 1e-9 * (1.0 + ph->start))
        return fail(ld, node, "%sstart: %g s %s %g s %s at %g s; phases must join up", field,
                    start, start > ph->start ? "leaves a gap of" : "overlaps by",
                    fabs(start - ph->start), p ? "with the previous phase, which ends" : "with the cycle, which starts",
                    ph->start);
    if (!has_step) {
        if (!has_cycle_step)
            return fail(ld, node, "%sstep: no sampling step on the phase or its cycle", field);
        ph->step = cycle_step;
    }
    if (!(ph->step > 0.0) || ph->step > ph->duration)
        return fail(ld, node, "%sstep: must be > 0 and <= the duration %g s, got %g", field,
                    ph->duration, ph->step);
    double steps = ph->duration / ph->step;
    if (steps > (double)SL_DUTYCYCLE_MAX_SAMPLES)
        return fail(ld, node, "%sstep: %g s over %g s would make %.3g samples; at most %lu are allowed",
                    field, ph->step, ph->duration, steps, SL_DUTYCYCLE_MAX_SAMPLES);
    ph->n_steps = (size_t)llround(steps);
    if (fabs((double)ph->n_steps * ph->step - ph->duration) > 1e-9 * ph->duration)
        return fail(ld, node, "%sstep: the duration %g s is not a whole number of steps of %g s",
                    field, ph->duration, ph->step);

    ph->joint = calloc(cy->n_joints, sizeof *ph->joint);
    if (!ph->joint)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "%s: out of memory", field);
    int *seen = calloc(cy->n_joints, sizeof *seen);
    if (!seen)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "%s: out of memory", field);
    snprintf(field, sizeof field, "cycle '%s': phase '%s'", cy->name, ph->name);
    st = SL_OK;
    for (const xmlNode *c = node->children; c && st == SL_OK; c = c->next) {
        char sub[224], body[64] = "";
        double scale;
        if (is_element(c, "joint")) {
            attr_text(c, "body", body, sizeof body);
            snprintf(sub, sizeof sub, "%s: joint '%s'", field, body);
            int j = body_index(mc, body);
            if (j < 0)
                st = fail(ld, c, "%s@body: no body is named '%s'", sub, body);
            else if (seen[j])
                st = fail(ld, c, "%s: a second law for the same joint", sub);
            else if (!(st = attr_unit(ld, c, sub, "unit", &scale))) {
                seen[j] = 1;
                st = read_law(ld, c, sub, scale, ph->duration, &ph->joint[j]);
            }
        } else if (is_element(c, "digging-force")) {
            snprintf(sub, sizeof sub, "%s: digging-force", field);
            if (!has_tool)
                st = fail(ld, c, "%s: the last body has no <tool>, so no digging force can act", sub);
            else if (!(st = attr_unit(ld, c, sub, "unit", &scale)))
                st = read_law(ld, c, sub, scale, ph->duration, &ph->force);
        } else if (is_element(c, "carry")) {
            char name[64] = "";
            attr_text(c, "payload", name, sizeof name);
            for (size_t k = 0; k < mc->n_payloads; k++)
                if (strcmp(mc->payload[k].name, name) == 0)
                    ph->payload = (int)k;
            if (ph->payload < 0)
                st = fail(ld, c, "%s: carry@payload: no payload is named '%s'", field, name);
        }
    }
    for (size_t j = 0; j < cy->n_joints && st == SL_OK; j++)
        if (!seen[j])
            st = fail(ld, node, "%s: no law for joint '%s'; every joint needs one in every phase",
                      field, mc->body[j].name);
    free(seen);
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
            return fail(ld, node, "cycle '%s': phase '%s': joint '%s': starts at %.9g rad but phase "
                        "'%s' ends at %.9g rad; joint angles must join up (within 1e-6 rad)",
                        cy->name, b->name, body, eb[0], a->name, ea[0]);
        if (fabs(ea[1] - eb[1]) > 1e-6)
            warn(ld, "cycle '%s': joint '%s': rate jumps from %.4g to %.4g rad/s entering phase '%s' "
                 "(an impulsive acceleration the kernel does not see)", cy->name, body, ea[1], eb[1], b->name);
    }
    return SL_OK;
}

static int read_cycle(loader_t *ld, const xmlNode *node, sl_cycle_t *cy, int has_tool)
{
    double step = 0.0;
    int has_step, st;
    attr_text(node, "name", cy->name, sizeof cy->name);
    char field[128];
    snprintf(field, sizeof field, "cycle '%s'@", cy->name);
    if ((st = attr_number(ld, node, field, "step", &step, &has_step)))
        return st;
    cy->n_joints = ld->dc->machine.n_bodies;
    cy->n_phases = count_children(node, "phase");
    cy->phase = calloc(cy->n_phases, sizeof *cy->phase);
    if (!cy->phase)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "%s: out of memory", field);
    size_t p = 0;
    double samples = 1.0;
    for (const xmlNode *c = node->children; c; c = c->next) {
        if (!is_element(c, "phase"))
            continue;
        for (size_t k = 0; k < p; k++) {
            char name[64] = "";
            attr_text(c, "name", name, sizeof name);
            if (strcmp(cy->phase[k].name, name) == 0)
                return fail(ld, c, "cycle '%s': phase '%s': a phase of this name already exists",
                            cy->name, name);
        }
        if ((st = read_phase(ld, c, cy, p, step, has_step, has_tool)))
            return st;
        if (p > 0 && (st = check_continuity(ld, c, cy, p)))
            return st;
        samples += (double)cy->phase[p].n_steps;
        if (samples > (double)SL_DUTYCYCLE_MAX_SAMPLES)
            return fail(ld, c, "cycle '%s': more than %lu samples in all; use a coarser step",
                        cy->name, SL_DUTYCYCLE_MAX_SAMPLES);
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
            slews = law->kind == SL_LAW_TABLE || a[0] != b[0] ||
                    (law->kind == SL_LAW_POLYNOMIAL && law->n > 1);
        }
        for (size_t i = 0; i < dc->machine.n_bodies && slews; i++)
            if (dc->machine.body[i].planar)
                warn(ld, "cycle '%s' turns the first joint, but body '%s' has a planar inertia (xx "
                     "only): its yy, zz and products of inertia were taken as zero", cy->name,
                     dc->machine.body[i].name);
    }
}

static int read_document(loader_t *ld, const xmlNode *root)
{
    sl_dutycycle_t *dc = ld->dc;
    int has_tool = 0, st;
    attr_text(root, "name", dc->name, sizeof dc->name);
    if ((st = read_machine(ld, child(root, "machine"), &dc->machine, &has_tool)))
        return st;
    dc->n_cycles = count_children(root, "cycle");
    dc->cycle = calloc(dc->n_cycles, sizeof *dc->cycle);
    if (!dc->cycle)
        return sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "cycle: out of memory");
    size_t k = 0;
    for (const xmlNode *c = root->children; c; c = c->next) {
        if (!is_element(c, "cycle"))
            continue;
        for (size_t j = 0; j < k; j++) {
            char name[64] = "";
            attr_text(c, "name", name, sizeof name);
            if (strcmp(dc->cycle[j].name, name) == 0)
                return fail(ld, c, "cycle '%s': a cycle of this name already exists", name);
        }
        if ((st = read_cycle(ld, c, &dc->cycle[k++], has_tool)))
            return st;
    }
    note_planar_models(ld);
    return SL_OK;
}

/* ---- file, parse, validate ----------------------------------------------------------- */

extern const char sl_dutycycle_xsd_text[]; /* generated from standards/dutycycle.xsd */

const char *sl_dutycycle_schema(void) { return sl_dutycycle_xsd_text; }

static int read_file(loader_t *ld, char **buf, size_t *len)
{
    FILE *f = fopen(ld->path, "rb");
    if (!f)
        return sl_diag_set(ld->diag, SL_EIO, ld->path, 0, "cannot open: %s", strerror(errno));
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap + 1);
    int st = b ? SL_OK : sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "out of memory");
    while (st == SL_OK) {
        if (n == cap) {
            if (cap >= (size_t)SL_DUTYCYCLE_MAX_BYTES) {
                st = sl_diag_set(ld->diag, SL_EINVAL, ld->path, 0,
                                 "file is larger than %ld MiB, the limit for a duty cycle; long "
                                 "measured histories belong in a CSV", SL_DUTYCYCLE_MAX_BYTES >> 20);
                break;
            }
            cap *= 2;
            char *nb = realloc(b, cap + 1);
            if (!nb) { st = sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "out of memory"); break; }
            b = nb;
        }
        size_t got = fread(b + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f))
                st = sl_diag_set(ld->diag, SL_EIO, ld->path, 0, "read error");
            break;
        }
    }
    fclose(f);
    if (st != SL_OK) {
        free(b);
        return st;
    }
    b[n] = '\0';
    *buf = b;
    *len = n;
    return SL_OK;
}

static long line_of(const char *buf, const char *at)
{
    long line = 1;
    for (const char *p = buf; p < at; p++)
        line += *p == '\n';
    return line;
}

static const char *find_bytes(const char *hay, size_t len, const char *needle)
{
    size_t m = strlen(needle);
    for (size_t i = 0; i + m <= len; i++)
        if (hay[i] == needle[0] && memcmp(hay + i, needle, m) == 0)
            return hay + i;
    return NULL;
}

static int refuse_declarations(loader_t *ld, const char *buf, size_t len)
{
    static const char *marks[] = {"<!DOCTYPE", "<!ENTITY"};
    for (size_t m = 0; m < 2; m++) {
        const char *hit = find_bytes(buf, len, marks[m]);
        if (hit)
            return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line_of(buf, hit),
                               "xml: %s declarations are not allowed in a duty cycle (no DTD, no "
                               "entities: the format needs none)", marks[m] + 2);
    }
    if (memchr(buf, '\0', len))
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line_of(buf, memchr(buf, '\0', len)),
                           "xml: the file contains a NUL byte; it is not a text file");
    return SL_OK;
}

static int validate(loader_t *ld, xmlDoc *doc)
{
    const char *xsd = sl_dutycycle_schema();
    xmlSchemaParserCtxt *pc = xmlSchemaNewMemParserCtxt(xsd, (int)strlen(xsd));
    xmlSchema *schema = pc ? xmlSchemaParse(pc) : NULL;
    xmlSchemaFreeParserCtxt(pc);
    if (!schema)
        return sl_diag_set(ld->diag, SL_EINTERNAL, ld->path, 0, "the built-in schema does not compile");
    xmlSchemaValidCtxt *vc = xmlSchemaNewValidCtxt(schema);
    int rc = -1;
    if (vc) {
        xmlSchemaSetValidStructuredErrors(vc, xml_error, ld);
        rc = xmlSchemaValidateDoc(vc, doc); /* 0 valid, > 0 an error code, -1 internal */
    }
    xmlSchemaFreeValidCtxt(vc);
    xmlSchemaFree(schema);
    if (rc == 0)
        return SL_OK;
    if (!ld->failed)
        return sl_diag_set(ld->diag, rc > 0 ? SL_EINVAL : SL_EINTERNAL, ld->path, 0,
                           "schema: the document does not validate (code %d)", rc);
    return SL_EINVAL;
}

int sl_dutycycle_load(const char *path, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    memset(dc, 0, sizeof *dc);
    loader_t ld = {.path = path, .diag = diag, .dc = dc};
    char *buf = NULL;
    size_t len = 0;
    int st = read_file(&ld, &buf, &len);
    if (st == SL_OK)
        st = sl_dutycycle_load_buffer(buf, len, path, dc, diag);
    free(buf);
    return st;
}

int sl_dutycycle_load_buffer(const char *buf, size_t len, const char *name, sl_dutycycle_t *dc,
                             sl_diag_t *diag)
{
    memset(dc, 0, sizeof *dc);
    snprintf(dc->path, sizeof dc->path, "%s", name);
    loader_t ld = {.path = name, .diag = diag, .dc = dc};
    if (len > (size_t)SL_DUTYCYCLE_MAX_BYTES)
        return sl_diag_set(diag, SL_EINVAL, name, 0, "file is larger than %ld MiB, the limit for a "
                           "duty cycle", SL_DUTYCYCLE_MAX_BYTES >> 20);
    sl_sha256(buf, len, dc->sha256);
    int st = refuse_declarations(&ld, buf, len);
    if (st != SL_OK)
        return st;
    xmlSetStructuredErrorFunc(&ld, xml_error);
    xmlDoc *doc = xmlReadMemory(buf, (int)len, name, NULL, XML_PARSE_NONET | XML_PARSE_BIG_LINES);
    if (!doc) {
        xmlSetStructuredErrorFunc(NULL, NULL);
        if (!ld.failed)
            sl_diag_set(diag, SL_EINVAL, name, 0, "xml: the file is not well-formed XML");
        return SL_EINVAL;
    }
    st = validate(&ld, doc);
    xmlSetStructuredErrorFunc(NULL, NULL);
    if (st == SL_OK)
        st = read_document(&ld, xmlDocGetRootElement(doc));
    xmlFreeDoc(doc);
    if (st != SL_OK) {
        sl_dutycycle_clear(dc);
        snprintf(dc->path, sizeof dc->path, "%s", name);
    }
    return st;
}

void sl_dutycycle_clear(sl_dutycycle_t *dc)
{
    if (!dc)
        return;
    sl_machine_clear(&dc->machine);
    for (size_t c = 0; c < dc->n_cycles; c++)
        sl_cycle_clear(&dc->cycle[c]);
    free(dc->cycle);
    memset(dc, 0, sizeof *dc);
}
