/* SPDX-License-Identifier: Apache-2.0 */
/* dutycycle_xml.c — the XML side of the dutycycle module: errors with file, line and field,
 * strict numbers and units, reading a bounded regular file, refusing DTDs and entities, and
 * validating against the compiled-in schema (libxml2 2.9.14 of Debian 12, as checked for untrusted files).
 */
#include "dutycycle_internal.h"
#include "invariant.h"

#include "base.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>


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
    if (dc->n_warnings >= SL_DUTYCYCLE_MAX_WARNINGS) {
        dc->n_unsaid++; /* never a silent drop: dcx_check_said fails the load */
        return;
    }
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(dc->warning[dc->n_warnings++], sizeof dc->warning[0], fmt, ap);
    va_end(ap);
}

void dcx_note_default(loader_t *ld, const char *fmt, ...)
{
    char text[sizeof ld->dc->defaults[0]];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    dcx_note_into(ld->dc, text);
}

void dcx_note_into(void *ctx, const char *text)
{
    sl_dutycycle_t *dc = ctx;
    for (size_t k = 0; k < dc->n_defaults; k++) /* said once: two rings of steel are one default */
        if (strncmp(dc->defaults[k], text, sizeof dc->defaults[0] - 1) == 0)
            return;
    if (dc->n_defaults >= SL_DUTYCYCLE_MAX_NOTES) {
        dc->n_unsaid++; /* never a silent drop: dcx_check_said fails the load */
        return;
    }
    snprintf(dc->defaults[dc->n_defaults++], sizeof dc->defaults[0], "%s", text);
}

int dcx_check_said(const sl_dutycycle_t *dc, sl_diag_t *diag)
{
    if (dc->n_unsaid == 0)
        return SL_OK;
    return sl_diag_set(diag, SL_EINTERNAL, dc->path, 0, "%zu warnings or defaults beyond what a case can hold "
                       "(%d warnings, SL_DUTYCYCLE_MAX_WARNINGS; %d defaults, SL_DUTYCYCLE_MAX_NOTES): the report "
                       "could not say them", dc->n_unsaid, SL_DUTYCYCLE_MAX_WARNINGS, SL_DUTYCYCLE_MAX_NOTES);
}

/* the domains' notes of their defaults (sl_note_fn): ctx is the loader */
void dcx_note(void *ctx, const char *text)
{
    dcx_note_default(ctx, "%s", text);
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

int dcx_attr_string(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                    char *buf, size_t size, int *present)
{
    if (present)
        *present = 0;
    xmlChar *v = xmlGetProp(node, (const xmlChar *)name);
    if (!v)
        return SL_OK;
    size_t n = strlen((const char *)v);
    if (n >= size) {
        int st = dcx_fail(ld, node, "%s@%s: '%.40s...' is %zu bytes long; at most %zu are allowed",
                          field, name, (const char *)v, n, size - 1);
        xmlFree(v);
        return st;
    }
    memcpy(buf, v, n + 1);
    xmlFree(v);
    if (present)
        *present = 1;
    return SL_OK;
}

/* Strict number: the whole token, C locale, finite.  A value too small for a double becomes
 * a subnormal or 0 (strtod's underflow is accepted); one too large for a double is refused. */
int dcx_parse_number(loader_t *ld, const xmlNode *node, const char *field, const char *text,
                        double *out)
{
    errno = 0;
    char *end = NULL;
    double v = strtod(text, &end);
    int range = errno == ERANGE;
    while (end && (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r'))
        end++;
    const char *more = strlen(text) > 60 ? "..." : "";
    if (end == text || !end || *end != '\0')
        return dcx_fail(ld, node, "%s: '%.60s%s' is not a number", field, text, more);
    if (range && isinf(v))
        return dcx_fail(ld, node, "%s: '%.60s%s' is too large for a double (at most about 1.8e308), "
                        "a finite number is needed", field, text, more);
    if (!isfinite(v))
        return dcx_fail(ld, node, "%s: %.60s%s is not allowed, a finite number is needed", field, text, more);
    *out = v;
    return SL_OK;
}

/* Optional numeric attribute: *present tells whether it was there.  The whole value is parsed
 * (no buffer of a fixed size between the file and strtod). */
int dcx_attr_number(loader_t *ld, const xmlNode *node, const char *field, const char *name,
                       double *out, int *present)
{
    xmlChar *v = xmlGetProp(node, (const xmlChar *)name);
    *present = v != NULL;
    if (!v)
        return SL_OK;
    size_t n = strlen(field) + strlen(name) + 1;
    char *label = malloc(n);
    int st;
    if (!label)
        st = sl_diag_set(ld->diag, SL_ENOMEM, ld->path, xmlGetLineNo(node), "%s%s: out of memory", field, name);
    else {
        snprintf(label, n, "%s%s", field, name);
        st = dcx_parse_number(ld, node, label, (const char *)v, out);
    }
    free(label);
    xmlFree(v);
    return st;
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

int dcx_read_fields(loader_t *ld, const xmlNode *node, const char *field, const dcx_field_t *table, size_t n,
                    const double scale[DCX_N_SCALES], void *base, unsigned long *given)
{
    SL_ALWAYS(n <= 32);
    if (given)
        *given = 0;
    for (size_t k = 0; k < n; k++) {
        const dcx_field_t *f = &table[k];
        double *out = (double *)((char *)base + f->offset), v = *out;
        int present, st = f->required ? dcx_attr_required(ld, node, field, f->name, &v)
                                      : dcx_attr_number(ld, node, field, f->name, &v, &present);
        if (st != SL_OK)
            return st;
        if (f->required || present) {
            *out = v * scale[f->scale];
            if (given)
                *given |= 1UL << k;
        }
    }
    return SL_OK;
}

int dcx_field_given(const dcx_field_t *table, size_t n, unsigned long given, const char *name)
{
    for (size_t k = 0; k < n; k++)
        if (strcmp(table[k].name, name) == 0)
            return (int)((given >> k) & 1);
    SL_NEVER(1); /* a name the table does not have */
    return 0;
}

int dcx_check_range(loader_t *ld, const xmlNode *node, const char *field, const dcx_range_t *r, double v)
{
    int above_lo = r->lo_open ? v > r->lo : v >= r->lo, below_hi = r->hi_open ? v < r->hi : v <= r->hi;
    if (above_lo && below_hi)
        return SL_OK;
    return dcx_fail(ld, node, "%s%s: must be %s, got %g", field, r->name, r->allowed, v);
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

/* scale factor of the unit attribute `name`, a unit of kind (units.h; SI when absent) */
int dcx_attr_unit(loader_t *ld, const xmlNode *node, const char *field, const char *name, sl_unit_kind_t kind,
                  double *scale)
{
    char buf[32];
    int present, st;
    *scale = 1.0;
    if ((st = dcx_attr_string(ld, node, field, name, buf, sizeof buf, &present)) || !present)
        return st;
    *scale = sl_unit_factor(kind, buf); /* 0: not of this kind (the schema's enumerations narrow further) */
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

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

/* The encoding named by the XML declaration at p (after a UTF-8 byte-order mark), copied into
 * name (at most size - 1 bytes); 0 when the file has no declaration or it names none.  An
 * encoding="..." that cannot be read (UTF-7 quotes are "+ACI-") comes back as written. */
static int declared_encoding(const char *p, size_t len, char *name, size_t size)
{
    if (len < 6 || memcmp(p, "<?xml", 5) != 0 || !is_space(p[5]))
        return 0;
    const char *end = find_bytes(p, len, "?>"); /* the declaration ends at the first "?>" */
    if (!end)
        return 0; /* libxml2 reports the broken declaration */
    size_t n = (size_t)(end - p);
    const char *e = find_bytes(p, n, "encoding");
    if (!e)
        return 0;
    const char *q = e + 8;
    while (q < end && is_space(*q)) q++;
    snprintf(name, size, "%.*s", (int)(end - e < 40 ? end - e : 40), e); /* unreadable: as written */
    if (q == end || *q != '=')
        return 1;
    q++;
    while (q < end && is_space(*q)) q++;
    if (q == end || (*q != '"' && *q != '\''))
        return 1;
    char quote = *q++;
    size_t k = 0;
    while (q < end && *q != quote && k + 1 < size)
        name[k++] = *q++;
    name[k] = '\0';
    return 1;
}

static int encoding_accepted(const char *name)
{
    static const char *ok[] = {"UTF-8", "UTF8", "US-ASCII", "ASCII"};
    for (size_t k = 0; k < sizeof ok / sizeof ok[0]; k++)
        if (strlen(name) == strlen(ok[k])) {
            size_t i = 0;
            while (ok[k][i] && (name[i] == ok[k][i] || (name[i] >= 'a' && name[i] <= 'z' && name[i] - 32 == ok[k][i])))
                i++;
            if (!ok[k][i])
                return 1;
        }
    return 0;
}

#define ONLY_UTF8 "only UTF-8 (or ASCII) is accepted; save the file as UTF-8"

/* Every encoding libxml2 could switch to is refused here, on the bytes, before the parser sees
 * them: the refusal of DTDs below then reads the text as the parser will. */
static int refuse_encoding(loader_t *ld, const unsigned char *u, size_t len)
{
    int zeros = len >= 4 ? (u[0] == 0) + (u[1] == 0) + (u[2] == 0) + (u[3] == 0) : 0;
    if (len >= 4 && (zeros >= 3 || (u[0] == 0 && u[1] == 0) || (u[2] == 0 && u[3] == 0)))
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, 1, "xml: UTF-32 (UCS-4) is not supported; %s", ONLY_UTF8);
    if (len >= 2 && ((u[0] == 0xFF && u[1] == 0xFE) || (u[0] == 0xFE && u[1] == 0xFF)))
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, 1, "xml: UTF-16 is not supported (the file starts with "
                           "a UTF-16 byte-order mark); %s", ONLY_UTF8);
    if (len >= 2 && (u[0] == 0 || u[1] == 0))
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, 1, "xml: UTF-16 is not supported (the file has NUL "
                           "bytes between its characters); %s", ONLY_UTF8);
    if (len >= 4 && u[0] == 0x4C && u[1] == 0x6F && u[2] == 0xA7 && u[3] == 0x94)
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, 1, "xml: EBCDIC is not supported; %s", ONLY_UTF8);
    if (len >= 4 && memcmp(u, "+ADw", 4) == 0) /* '<' in UTF-7 */
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, 1, "xml: UTF-7 is not supported (the file starts "
                           "with '+ADw', a UTF-7 '<'); %s", ONLY_UTF8);
    size_t bom = len >= 3 && u[0] == 0xEF && u[1] == 0xBB && u[2] == 0xBF ? 3 : 0;
    char name[64];
    if (declared_encoding((const char *)u + bom, len - bom, name, sizeof name) && !encoding_accepted(name))
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, 1, "xml: encoding '%s' is not supported; %s",
                           name, ONLY_UTF8);
    return SL_OK;
}

int dcx_refuse_declarations(loader_t *ld, const char *buf, size_t len)
{
    int st = refuse_encoding(ld, (const unsigned char *)buf, len);
    if (st != SL_OK)
        return st;
    static const char *marks[] = {"<!DOCTYPE", "<!ENTITY"};
    for (size_t m = 0; m < 2; m++) {
        const char *hit = find_bytes(buf, len, marks[m]);
        if (hit)
            return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line_of(buf, hit),
                               "xml: %s declarations are not allowed in a duty cycle (no DTD, no "
                               "entities: the format needs none)", marks[m] + 2);
    }
    const char *nul = memchr(buf, '\0', len);
    if (nul) {
        size_t zeros = 0;
        for (size_t i = 0; i < len; i++)
            zeros += buf[i] == '\0';
        if (zeros >= len / 4) /* UTF-16 after a few bytes of something else */
            return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line_of(buf, nul), "xml: the file contains "
                               "%zu NUL bytes: UTF-16 or UTF-32 is not supported; %s", zeros, ONLY_UTF8);
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line_of(buf, nul),
                           "xml: the file contains a NUL byte; it is not a text file");
    }
    return SL_OK;
}

/* The built-in schema, compiled once per process (compiling it was a third of the time of
 * loading a case: a sweep loads thousands); read-only afterwards, kept to the end. */
static xmlSchema *compiled_schema;
static pthread_once_t schema_once = PTHREAD_ONCE_INIT;

static void compile_schema(void)
{
    const char *xsd = sl_dutycycle_schema();
    xmlSchemaParserCtxt *pc = xmlSchemaNewMemParserCtxt(xsd, (int)strlen(xsd));
    compiled_schema = pc ? xmlSchemaParse(pc) : NULL;
    xmlSchemaFreeParserCtxt(pc);
}

int dcx_validate(loader_t *ld, xmlDoc *doc)
{
    pthread_once(&schema_once, compile_schema);
    xmlSchema *schema = compiled_schema;
    if (!schema)
        return sl_diag_set(ld->diag, SL_EINTERNAL, ld->path, 0, "the built-in schema does not compile");
    xmlSchemaValidCtxt *vc = xmlSchemaNewValidCtxt(schema);
    int rc = -1;
    if (vc) {
        xmlSchemaSetValidStructuredErrors(vc, dcx_xml_error, ld);
        rc = xmlSchemaValidateDoc(vc, doc); /* 0 valid, > 0 an error code, -1 internal */
    }
    xmlSchemaFreeValidCtxt(vc);
    if (rc == 0)
        return SL_OK;
    if (!ld->failed)
        return sl_diag_set(ld->diag, rc > 0 ? SL_EINVAL : SL_EINTERNAL, ld->path, 0,
                           "schema: the document does not validate (code %d)", rc);
    return SL_EINVAL;
}

int dcx_read_text(loader_t *ld, const char *buf, size_t len, xmlDoc **out)
{
    *out = NULL;
    if (len > (size_t)SL_DUTYCYCLE_MAX_BYTES)
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, 0, "file is larger than %ld MiB, the limit for a "
                           "duty cycle", SL_DUTYCYCLE_MAX_BYTES >> 20);
    int st = dcx_refuse_declarations(ld, buf, len);
    if (st != SL_OK)
        return st;
    /* XML_PARSE_IGNORE_ENC: the bytes are read as UTF-8 whatever a declaration says (the
     * declaration was checked above); never XML_PARSE_NOENT, DTDLOAD, DTDATTR or HUGE */
    xmlSetStructuredErrorFunc(ld, dcx_xml_error);
    xmlDoc *doc = xmlReadMemory(buf, (int)len, ld->path, NULL,
                                XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_IGNORE_ENC);
    if (!doc) {
        xmlSetStructuredErrorFunc(NULL, NULL);
        if (!ld->failed)
            sl_diag_set(ld->diag, SL_EINVAL, ld->path, 0, "xml: the file is not well-formed XML");
        return SL_EINVAL;
    }
    /* decided on the document as parsed, whatever the bytes looked like */
    if (doc->intSubset || doc->extSubset) {
        xmlSetStructuredErrorFunc(NULL, NULL);
        const xmlNode *dtd = doc->intSubset ? (const xmlNode *)doc->intSubset : (const xmlNode *)doc->extSubset;
        long line = dtd->line > 0 ? dtd->line : 0;
        if (!line && xmlDocGetRootElement(doc))
            line = xmlGetLineNo(xmlDocGetRootElement(doc));
        xmlFreeDoc(doc);
        return sl_diag_set(ld->diag, SL_EINVAL, ld->path, line, "xml: DOCTYPE declarations are not allowed in "
                           "a duty cycle (no DTD, no entities: the format needs none)");
    }
    xmlSetStructuredErrorFunc(NULL, NULL);
    *out = doc;
    return SL_OK;
}

int dcx_validate_document(loader_t *ld, xmlDoc *doc)
{
    xmlSetStructuredErrorFunc(ld, dcx_xml_error);
    int st = dcx_validate(ld, doc);
    xmlSetStructuredErrorFunc(NULL, NULL);
    return st;
}

int dcx_parse(loader_t *ld, const char *buf, size_t len, xmlDoc **out)
{
    int st = dcx_read_text(ld, buf, len, out);
    if (st == SL_OK && (st = dcx_validate_document(ld, *out)) != SL_OK) {
        xmlFreeDoc(*out);
        *out = NULL;
    }
    return st;
}

const char *sl_dutycycle_schema(void) { return sl_dutycycle_xsd_text; }

int dcx_read_file(loader_t *ld, char **buf, size_t *len)
{
    struct stat sb;
    if (stat(ld->path, &sb) == 0 && !S_ISREG(sb.st_mode)) /* a FIFO or device could block */
        return sl_diag_set(ld->diag, SL_EIO, ld->path, 0, "not a regular file");
    /* opened without blocking and checked again on the descriptor: a FIFO swapped in
     * between the stat and the open is refused, never waited on */
    int fd = open(ld->path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        return sl_diag_set(ld->diag, SL_EIO, ld->path, 0, "cannot open: %s", strerror(errno));
    if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        close(fd);
        return sl_diag_set(ld->diag, SL_EIO, ld->path, 0, "not a regular file");
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags >= 0)
        fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    FILE *f = fdopen(fd, "rb");
    if (!f) {
        close(fd);
        return sl_diag_set(ld->diag, SL_EIO, ld->path, 0, "cannot open: %s", strerror(errno));
    }
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap + 1);
    int st = b ? SL_OK : sl_diag_set(ld->diag, SL_ENOMEM, ld->path, 0, "out of memory");
    while (st == SL_OK) {
        if (n > (size_t)SL_DUTYCYCLE_MAX_BYTES) { /* exactly the limit is allowed */
            st = sl_diag_set(ld->diag, SL_EINVAL, ld->path, 0,
                             "file is larger than %ld MiB, the limit for a duty cycle; long "
                             "measured histories belong in a CSV", SL_DUTYCYCLE_MAX_BYTES >> 20);
            break;
        }
        if (n == cap) { /* grows to the limit + 1 byte, enough to tell a longer file */
            cap = cap * 2 > (size_t)SL_DUTYCYCLE_MAX_BYTES ? (size_t)SL_DUTYCYCLE_MAX_BYTES + 1 : cap * 2;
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

