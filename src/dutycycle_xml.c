/* dutycycle_xml.c — the XML side of the dutycycle module: errors with file, line and field,
 * strict numbers and units, reading a bounded regular file, refusing DTDs and entities, and
 * validating against the compiled-in schema (CONVENTIONS.md, libxml2 2.9.14 facts).
 */
#include "dutycycle_internal.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#define PI 3.14159265358979323846

extern const char sl_dutycycle_xsd_text[]; /* generated from standards/dutycycle.xsd */

int dcx_fail(loader_t *ld, const xmlNode *node, const char *fmt, ...)
{
    char msg[SL_DIAG_TEXT];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    long line = node ? xmlGetLineNo(node) : 0;
    return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line > 0 ? line : 0, "%s", msg);
}

void dcx_warn(loader_t *ld, const char *fmt, ...)
{
    sl_dutycycle_t *dc = ld->dc;
    if (dc->n_warnings >= SL_DUTYCYCLE_MAX_WARNINGS)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(dc->warning[dc->n_warnings++], sizeof dc->warning[0], fmt, ap);
    va_end(ap);
}

void dcx_note_default(loader_t *ld, const char *fmt, ...)
{
    sl_dutycycle_t *dc = ld->dc;
    if (dc->n_defaults >= SL_DUTYCYCLE_MAX_NOTES)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(dc->defaults[dc->n_defaults++], sizeof dc->defaults[0], fmt, ap);
    va_end(ap);
}

/* libxml2 2.12 made the error argument const */
#if LIBXML_VERSION >= 21200
void dcx_xml_error(void *ctx, const xmlError *err)
#else
void dcx_xml_error(void *ctx, xmlErrorPtr err)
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

int dcx_is_element(const xmlNode *n, const char *name)
{
    return n && n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0;
}

const xmlNode *dcx_child(const xmlNode *parent, const char *name)
{
    for (const xmlNode *n = parent->children; n; n = n->next)
        if (dcx_is_element(n, name))
            return n;
    return NULL;
}

/* attribute text copied into buf; returns 0 when absent */
int dcx_attr_text(const xmlNode *node, const char *name, char *buf, size_t size)
{
    xmlChar *v = xmlGetProp(node, (const xmlChar *)name);
    if (!v)
        return 0;
    snprintf(buf, size, "%s", (const char *)v);
    xmlFree(v);
    return 1;
}

/* Strict number: the whole token, C locale, finite. */
int dcx_parse_number(loader_t *ld, const xmlNode *node, const char *field, const char *text,
                        double *out)
{
    errno = 0;
    char *end = NULL;
    double v = strtod(text, &end);
    while (end && (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r'))
        end++;
    if (end == text || !end || *end != '\0' || errno == ERANGE)
        return dcx_fail(ld, node, "%s: '%s' is not a number", field, text);
    if (!isfinite(v))
        return dcx_fail(ld, node, "%s: %s is not allowed, a finite number is needed", field, text);
    *out = v;
    return SL_OK;
}

/* Optional numeric attribute: *present tells whether it was there. */
int dcx_attr_number(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                       double *out, int *present)
{
    char buf[128], label[320];
    *present = dcx_attr_text(node, name, buf, sizeof buf);
    if (!*present)
        return SL_OK;
    snprintf(label, sizeof label, "%s%s", field, name);
    return dcx_parse_number(ld, node, label, buf, out);
}

int dcx_attr_required(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                         double *out)
{
    int present;
    int st = dcx_attr_number(ld, node, field, name, out, &present);
    if (st == SL_OK && !present) /* the schema makes this unreachable; keep the guard */
        return dcx_fail(ld, node, "%s%s: is required", field, name);
    return st;
}

/* Whitespace-separated numbers of an element's text, malloc'ed into *out. */
int dcx_text_numbers(loader_t *ld, const xmlNode *node, const char *field, double **out,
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
        st = dcx_parse_number(ld, node, field, tok, &v[n]);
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
        {"m", 1.0}, {"mm", 1e-3}, {"µm", 1e-6}, {"rad", 1.0}, {"deg", PI / 180.0}, {"kg", 1.0}, {"t", 1e3},
        {"N", 1.0}, {"kN", 1e3}, {"kg·m²", 1.0}, {"kg*m^2", 1.0}, {"t·m²", 1e3}, {"t*m^2", 1e3},
        {"m/s²", 1.0}, {"m/s^2", 1.0}, {"N·m", 1.0}, {"kN·m", 1e3}, {"m²", 1.0}, {"mm²", 1e-6},
        {"MPa/N", 1.0}, {"MPa/kN", 1e-3}, {"MPa/(N·m)", 1.0}, {"MPa/(kN·m)", 1e-3}};
    for (size_t i = 0; i < sizeof units / sizeof units[0]; i++)
        if (strcmp(unit, units[i].name) == 0)
            return units[i].scale;
    return 0.0; /* unknown: the schema's enumerations make this unreachable */
}

/* scale factor of the unit attribute `name` (SI when absent) */
int dcx_attr_unit(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                     double *scale)
{
    char buf[32];
    *scale = 1.0;
    if (!dcx_attr_text(node, name, buf, sizeof buf))
        return SL_OK;
    *scale = unit_scale(buf);
    if (*scale == 0.0)
        return dcx_fail(ld, node, "%s@%s: unknown unit '%s'", field, name, buf);
    return SL_OK;
}

size_t dcx_count_children(const xmlNode *parent, const char *name)
{
    size_t n = 0;
    for (const xmlNode *c = parent->children; c; c = c->next)
        n += dcx_is_element(c, name);
    return n;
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

int dcx_refuse_declarations(loader_t *ld, const char *buf, size_t len)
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

int dcx_validate(loader_t *ld, xmlDoc *doc)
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
        xmlSchemaSetValidStructuredErrors(vc, dcx_xml_error, ld);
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

const char *sl_dutycycle_schema(void) { return sl_dutycycle_xsd_text; }

int dcx_read_file(loader_t *ld, char **buf, size_t *len)
{
    struct stat sb;
    if (stat(ld->path, &sb) == 0 && !S_ISREG(sb.st_mode)) /* a FIFO or device could block */
        return sl_diag_set(ld->diag, SL_EIO, ld->path, 0, "not a regular file");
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

