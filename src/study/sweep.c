/* SPDX-License-Identifier: Apache-2.0 */
/* sweep.c — design studies (sweep.h): parameters as XPath edits of the parsed case, the
 * variants of a grid, a tornado or a Monte Carlo study, their runs on worker processes, and
 * the CSVs.
 *
 * Workers are processes (fork), not threads: the loader sets libxml2's structured error
 * handler (process-wide state of the parser) and nothing in the loader or the run was written
 * to be re-entrant; a process per worker needs none of that.  The study holds its case's
 * catalogue, read once opening it: each worker's variants take its bearings from there.  The rows live in an anonymous shared mapping made before the fork: each worker
 * writes only the rows of its variants, the parent reads them after waitpid, so the order of
 * rows never depends on scheduling.
 */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include "sweep.h"

#include "signals.h"

#include <errno.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/mman.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include <sys/wait.h>
#include <unistd.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include "base.h"
#include "dutycycle.h"
#include "numfmt.h"
#include "numparse.h"
#include "progress.h"
#include "roller_result.h"
#include "run.h"

/* ---- the random stream ---------------------------------------------------------------- */

/* splitmix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators",
 * OOPSLA 2014; the constants of Vigna's reference splitmix64.c) [S] */
static unsigned long long splitmix64(unsigned long long *x)
{
    unsigned long long z = (*x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

void sl_sweep_rng_seed(sl_sweep_rng_t *r, unsigned long long seed, unsigned long long stream)
{
    unsigned long long x = seed ^ splitmix64(&stream); /* a distinct start for each variant */
    for (int k = 0; k < 4; k++)
        r->s[k] = splitmix64(&x);
}

static unsigned long long rotl(unsigned long long x, int k) { return (x << k) | (x >> (64 - k)); }

/* xoshiro256** 1.0 (Blackman & Vigna, "Scrambled linear pseudorandom number generators",
 * ACM TOMS 47(4), 2021; reference xoshiro256starstar.c) [S] */
unsigned long long sl_sweep_rng_next(sl_sweep_rng_t *r)
{
    unsigned long long *s = r->s;
    unsigned long long result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl(s[3], 45);
    return result;
}

/* uniform in (0, 1): the top 53 bits, never 0 (the logarithm of Box-Muller needs u > 0) */
static double rng_open01(sl_sweep_rng_t *r)
{
    return ((double)(sl_sweep_rng_next(r) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/* standard normal by Box-Muller (Box & Muller, Ann. Math. Statist. 29, 1958, eq. 1) [S] */
static double rng_normal(sl_sweep_rng_t *r)
{
    double u1 = rng_open01(r), u2 = rng_open01(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * SL_PI * u2);
}

/* triangular by inversion of its CDF F(x) = (x-a)^2 / ((b-a)(c-a)) for x <= c (Evans,
 * Hastings & Peacock, Statistical Distributions, ch. "Triangular") [S]; a lo, c mode, b hi */
static double triangular(double u, double a, double c, double b)
{
    double fc = (c - a) / (b - a);
    if (u < fc)
        return a + sqrt(u * (b - a) * (c - a));
    return b - sqrt((1.0 - u) * (b - a) * (b - c));
}

static double draw(const sl_sweep_param_t *p, sl_sweep_rng_t *r)
{
    switch (p->dist) {
    case SL_DIST_NORMAL: return p->a + p->b * rng_normal(r);
    case SL_DIST_LOGNORMAL: return exp(p->a + p->b * rng_normal(r)); /* ln x ~ N(mu, sigma) */
    case SL_DIST_UNIFORM: return p->a + (p->b - p->a) * rng_open01(r);
    case SL_DIST_TRIANGULAR: return triangular(rng_open01(r), p->a, p->b, p->c);
    }
    return NAN;
}

/* ---- errors of libxml2 while a parameter is read -------------------------------------- */

typedef struct {
    char text[256];
} xml_errors_t;

static void keep_xml_error(void *ctx, const xmlError *e)
{
    xml_errors_t *x = ctx;
    if (x->text[0] || !e || !e->message)
        return;
    snprintf(x->text, sizeof x->text, "%s", e->message);
    size_t n = strlen(x->text);
    while (n > 0 && (x->text[n - 1] == '\n' || x->text[n - 1] == ' '))
        x->text[--n] = '\0';
}

static void set_error_handler(xml_errors_t *x)
{
    /* libxml2 2.12 made the error const; the handler's type differs between versions */
    xmlSetStructuredErrorFunc(x, (xmlStructuredErrorFunc)(void (*)(void))keep_xml_error);
}

/* ---- opening the case ----------------------------------------------------------------- */

static void add_column(sl_sweep_t *s, const sl_check_t *c)
{
    for (size_t k = 0; k < s->n_columns; k++)
        if (strcmp(s->column[k].id, c->id) == 0 && strcmp(s->column[k].name, c->name) == 0)
            return;
    if (s->n_columns == SL_SWEEP_MAX_COLUMNS)
        return;
    sl_sweep_column_t *col = &s->column[s->n_columns++];
    snprintf(col->id, sizeof col->id, "%s", c->id);
    snprintf(col->name, sizeof col->name, "%s", c->name);
    snprintf(col->unit, sizeof col->unit, "%s", c->unit);
}

/* a plain CSV name: letters, digits and '_' (every other run of characters one '_', none at
 * the ends), so that a column needs no quoting and reads as an identifier */
static void plain_name(char *dst, size_t size, const char *src)
{
    size_t n = 0;
    for (const unsigned char *p = (const unsigned char *)src; *p && n + 1 < size; p++) {
        int keep = (*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9');
        if (keep)
            dst[n++] = (char)*p;
        else if (n > 0 && dst[n - 1] != '_')
            dst[n++] = '_';
    }
    while (n > 0 && dst[n - 1] == '_')
        n--;
    dst[n] = '\0';
}

/* the run CSVs' header convention NAME_UNIT (results.c: t_s, M_Nm, revolution_rate_1_s): the
 * suffix of a unit, "" for a dimensionless one; N·m -> Nm, 1/s -> 1_s, m² -> m2, % -> pct */
static void unit_suffix(char *dst, size_t size, const char *unit)
{
    char u[64];
    size_t n = 0;
    for (const char *p = unit; *p && n + 4 < sizeof u; p++) {
        if (strncmp(p, "\xC2\xB7", 2) == 0 || *p == ' ' || *p == '^') { /* the product dot, a blank, a power */
            p += strncmp(p, "\xC2\xB7", 2) == 0;
            continue;
        }
        if (strncmp(p, "\xC2\xB2", 2) == 0 || strncmp(p, "\xC2\xB3", 2) == 0) { /* superscript 2, 3 */
            u[n++] = p[1] == '\xB2' ? '2' : '3';
            p++;
        } else if (*p == '%') {
            memcpy(u + n, "pct", 3);
            n += 3;
        } else
            u[n++] = *p;
    }
    u[n] = '\0';
    char plain[64];
    plain_name(plain, sizeof plain, u);
    if (!plain[0] || strcmp(plain, "1") == 0)
        dst[0] = '\0';
    else
        snprintf(dst, size, "_%s", plain);
}

/* a check's figure in the CSVs' SI unit (results.c's check_unit): a life in hours in
 * seconds, a rate per hour per second */
static const char *check_si_unit(const sl_sweep_column_t *c, double *scale)
{
    *scale = 1.0;
    if (strcmp(c->unit, "h") == 0) {
        *scale = 3600.0;
        return "s";
    }
    if (strcmp(c->unit, "1/h") == 0) {
        *scale = 1.0 / 3600.0;
        return "1/s";
    }
    return c->unit;
}

/* the columns' labels: the id, or id:name where two columns share an id */
static void label_columns(sl_sweep_t *s)
{
    for (size_t k = 0; k < s->n_columns; k++) {
        int shared = 0;
        for (size_t j = 0; j < s->n_columns; j++)
            shared |= j != k && strcmp(s->column[j].id, s->column[k].id) == 0;
        sl_sweep_column_t *c = &s->column[k];
        char label[sizeof c->label];
        char text[sizeof c->id + sizeof c->name + 2];
        if (shared)
            snprintf(text, sizeof text, "%s %s", c->id, c->name);
        else
            snprintf(text, sizeof text, "%s", c->id);
        plain_name(label, sizeof label, text);
        memcpy(c->label, label, sizeof label);
    }
}

/* elements out of their namespace, so that XPaths need no prefix; the root keeps its xmlns
 * declaration, so the serialised text is the same document */
static void strip_namespaces(xmlNode *n)
{
    for (; n; n = n->next)
        if (n->type == XML_ELEMENT_NODE) {
            n->ns = NULL;
            strip_namespaces(n->children);
        }
}

/* the files the case reads besides itself, kept for the outputs' guard (the study's own runs
 * load the case again and again; these are the files of the first load) */
static int keep_reads(sl_sweep_t *s, const sl_dutycycle_t *dc)
{
    size_t n = dc->catalogue[0] ? 1 : 0;
    for (size_t c = 0; dc->measured && c < dc->n_cycles; c++)
        n += dc->measured[c].present;
    s->reads = calloc(n ? n : 1, sizeof *s->reads);
    if (!s->reads)
        return SL_ENOMEM;
    if (dc->catalogue[0])
        memcpy(s->reads[s->n_reads++], dc->catalogue, SL_PATH_MAX);
    for (size_t c = 0; dc->measured && c < dc->n_cycles; c++)
        if (dc->measured[c].present)
            memcpy(s->reads[s->n_reads++], dc->measured[c].path, SL_PATH_MAX);
    return SL_OK;
}

int sl_sweep_open(sl_sweep_t *s, const char *case_path, sl_diag_t *diag)
{
    memset(s, 0, sizeof *s);
    s->target_hours = NAN;
    if (strlen(case_path) >= sizeof s->case_path)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "case path of %zu bytes: the limit is %d", strlen(case_path),
                           SL_PATH_MAX - 1);
    snprintf(s->case_path, sizeof s->case_path, "%s", case_path);
    sl_dutycycle_t dc;
    int st = sl_dutycycle_load(case_path, &dc, diag);
    if (st != SL_OK)
        return st;
    memcpy(s->case_sha256, dc.sha256, sizeof s->case_sha256);
    if (dc.catalogue[0] && (st = sl_catalogue_read(dc.catalogue, &s->catalogue, diag)) != SL_OK) {
        sl_dutycycle_clear(&dc);
        return st;
    }
    sl_run_t run;
    sl_run_options_t base = {.study = 1, .study_every_candidate = 1}; /* every candidate's columns, nothing drawn */
    st = sl_run_compute_with(&run, &dc, &base, diag);
    if (st == SL_OK) {
        for (size_t b = 0; run.sizing && b < run.dc->n_bearings; b++) {
            for (size_t c = 0; c < run.sizing[b].n_checks; c++)
                add_column(s, &run.sizing[b].check[c]);
            if (run.sizing[b].roller && run.sizing[b].roller->model.rows > s->roller_rows)
                s->roller_rows = run.sizing[b].roller->model.rows;
        }
        for (size_t c = 0; run.has_structure && c < run.structure.n_checks; c++)
            add_column(s, &run.structure.check[c]);
        for (size_t c = 0; c < run.hydraulics.n_checks; c++) /* the cylinders' (hydraulics.h) */
            add_column(s, &run.hydraulics.check[c]);
        label_columns(s);
        if (keep_reads(s, run.dc) != SL_OK)
            st = sl_diag_set(diag, SL_ENOMEM, s->case_path, 0, "out of memory");
        if (run.shown >= 0)
            snprintf(s->case_bearing, sizeof s->case_bearing, "%s", run.sizing[run.shown].bearing->name);
        if (run.dc->duty.present)
            s->target_hours = run.dc->duty.target_hours;
    }
    sl_run_clear(&run);
    if (st != SL_OK)
        return st;
    /* the case validated above: no DTD, UTF-8, within the size limit */
    xml_errors_t errs = {{0}};
    set_error_handler(&errs);
    xmlDoc *doc = xmlReadFile(case_path, NULL, XML_PARSE_NONET | XML_PARSE_BIG_LINES);
    xmlSetStructuredErrorFunc(NULL, NULL);
    if (!doc)
        return sl_diag_set(diag, SL_EIO, case_path, 0, "cannot read the case again: %s", errs.text);
    strip_namespaces(xmlDocGetRootElement(doc));
    s->doc = doc;
    return SL_OK;
}

/* ---- parameters ----------------------------------------------------------------------- */

/* a whole text of the case as one finite number (surrounding blanks allowed: an XML number) */
static int parse_number(const char *text, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(text, &end);
    if (end == text || errno == ERANGE || !isfinite(*v))
        return 0;
    while (*end == ' ' || *end == '\t' || *end == '\n' || *end == '\r')
        end++;
    return *end == '\0';
}

/* text between p and q as a number the user typed: a plain finite decimal (no blanks, no
 * hexadecimal, no inf or nan: numparse.h sl_numparse_decimal; strtod read 0x10 as 16) */
static int parse_span(const char *p, const char *q, double *v)
{
    char buf[64];
    size_t n = (size_t)(q - p);
    if (n == 0 || n >= sizeof buf)
        return 0;
    memcpy(buf, p, n);
    buf[n] = '\0';
    return sl_numparse_decimal(buf, v);
}

static const char *node_kind(const xmlNode *n)
{
    return n->type == XML_ATTRIBUTE_NODE ? "attribute" : n->type == XML_ELEMENT_NODE ? "element" : "node";
}

/* the node of a parameter may hold a number: an attribute, an element of text only, a text */
static int node_number(const xmlNode *n, double *v, char *why, size_t size)
{
    if (n->type == XML_ELEMENT_NODE)
        for (const xmlNode *c = n->children; c; c = c->next)
            if (c->type == XML_ELEMENT_NODE) {
                snprintf(why, size, "element <%s> has child elements, not a number", (const char *)n->name);
                return 0;
            }
    if (n->type != XML_ATTRIBUTE_NODE && n->type != XML_ELEMENT_NODE && n->type != XML_TEXT_NODE) {
        snprintf(why, size, "it selects a node that is neither an attribute nor an element");
        return 0;
    }
    xmlChar *text = xmlNodeGetContent(n);
    int ok = text && parse_number((const char *)text, v);
    if (!ok)
        snprintf(why, size, "%s %s%s holds '%.60s', not one number", node_kind(n),
                 n->type == XML_ATTRIBUTE_NODE ? "@" : "", n->name ? (const char *)n->name : "",
                 text ? (const char *)text : "");
    xmlFree(text);
    return ok;
}

/* the node whose value a selected node sets: a text's element (setting the element's content
 * frees its text node, which a second parameter on that text would then write into) */
static const xmlNode *value_owner(const xmlNode *n)
{
    return n->type == XML_TEXT_NODE && n->parent ? n->parent : n;
}

/* select the nodes of a path: at least one, every one numeric */
static int select_nodes(sl_sweep_t *s, sl_sweep_param_t *p, sl_diag_t *diag)
{
    xml_errors_t errs = {{0}};
    set_error_handler(&errs);
    xmlXPathContext *ctx = xmlXPathNewContext(s->doc);
    xmlXPathObject *obj = ctx ? xmlXPathEvalExpression((const xmlChar *)p->path, ctx) : NULL;
    xmlSetStructuredErrorFunc(NULL, NULL);
    int st = SL_OK;
    if (!obj)
        st = sl_diag_set(diag, SL_EUSAGE, NULL, 0, "path '%s': not an XPath expression (%s)", p->path,
                         errs.text[0] ? errs.text : "libxml2 refused it");
    else if (obj->type != XPATH_NODESET || !obj->nodesetval || obj->nodesetval->nodeNr == 0)
        st = sl_diag_set(diag, SL_EUSAGE, NULL, 0, "path '%s' selects no node of %s (write it without a "
                         "namespace prefix, e.g. /dutycycle/machine/payload/@mass)", p->path, s->case_path);
    size_t n = st == SL_OK ? (size_t)obj->nodesetval->nodeNr : 0;
    if (st == SL_OK) {
        p->nodes = calloc(n, sizeof *p->nodes);
        p->node_base = calloc(n, sizeof *p->node_base);
        if (!p->nodes || !p->node_base)
            st = sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory");
    }
    for (size_t k = 0; st == SL_OK && k < n; k++) {
        xmlNode *node = obj->nodesetval->nodeTab[k];
        char why[200];
        /* only element, attribute and text nodes are xmlNodes with a line (a namespace node of
         * '//namespace::*' is an xmlNs: nothing but its type may be read) */
        int kind_ok = node->type == XML_ATTRIBUTE_NODE || node->type == XML_ELEMENT_NODE || node->type == XML_TEXT_NODE;
        if (!kind_ok)
            st = sl_diag_set(diag, SL_EUSAGE, s->case_path, 0, "path '%s' selects a node that is neither an attribute, "
                             "an element nor a text", p->path);
        else if (!node_number(node, &p->node_base[k], why, sizeof why))
            st = sl_diag_set(diag, SL_EUSAGE, s->case_path, xmlGetLineNo(node), "path '%s': %s", p->path, why);
        for (const sl_sweep_param_t *q = s->param; st == SL_OK && q < p; q++)
            for (size_t j = 0; j < q->n_nodes; j++)
                if (value_owner(q->nodes[j]) == value_owner(node)) {
                    st = sl_diag_set(diag, SL_EUSAGE, s->case_path, xmlGetLineNo(node), "path '%s' selects a node that "
                                     "'%s' selects too: one value each node", p->path, q->path);
                    break;
                }
        for (size_t j = 0; st == SL_OK && j < k; j++)
            if (value_owner(p->nodes[j]) == value_owner(node))
                st = sl_diag_set(diag, SL_EUSAGE, s->case_path, xmlGetLineNo(node), "path '%s' selects one value twice "
                                 "(an element and its text): one value each node", p->path);
        p->nodes[k] = node;
    }
    p->n_nodes = n;
    if (st == SL_OK)
        p->base = p->node_base[0];
    xmlXPathFreeObject(obj);
    xmlXPathFreeContext(ctx);
    return st;
}

/* The unit the schema documents for a node named name ("unit: kg (mass-unit)" in the
 * documentation of each xs:attribute or xs:element of that name, standards/dutycycle.xsd):
 * "" unless every declaration of the name gives the same one unit; "1" for "unit: —"; the
 * override attribute named in parentheses (mass-unit) when the node's element sets it. */
static void schema_unit(const xmlNode *node, char *unit, size_t size)
{
    unit[0] = '\0';
    int attr = node->type == XML_ATTRIBUTE_NODE;
    const xmlNode *owner = attr || node->type == XML_TEXT_NODE ? node->parent : node;
    const xmlNode *named = node->type == XML_TEXT_NODE ? node->parent : node;
    if (!owner || !named || !named->name)
        return;
    const char *xsd = sl_dutycycle_schema();
    xmlDoc *doc = xmlReadMemory(xsd, (int)strlen(xsd), "dutycycle.xsd", NULL, XML_PARSE_NONET);
    xmlXPathContext *ctx = doc ? xmlXPathNewContext(doc) : NULL;
    char expr[256];
    snprintf(expr, sizeof expr, "//xs:%s[@name='%s']/xs:annotation/xs:documentation", attr ? "attribute" : "element",
             (const char *)named->name);
    if (ctx)
        xmlXPathRegisterNs(ctx, (const xmlChar *)"xs", (const xmlChar *)"http://www.w3.org/2001/XMLSchema");
    xmlXPathObject *obj = ctx ? xmlXPathEvalExpression((const xmlChar *)expr, ctx) : NULL;
    char found[32] = "", override[32] = "";
    int ambiguous = 0;
    for (int k = 0; obj && obj->nodesetval && k < obj->nodesetval->nodeNr && !ambiguous; k++) {
        xmlChar *text = xmlNodeGetContent(obj->nodesetval->nodeTab[k]);
        const char *u = text ? strstr((const char *)text, "unit: ") : NULL;
        char one[32] = "", by[32] = "";
        int got = u ? sscanf(u + 6, "%31[^ \n] (%31[^)\n])", one, by) : 0;
        const char *after = got >= 1 ? u + 6 + strlen(one) : "";
        /* one token, then the end of the line or "(override)": not "unit of the enclosing element" */
        int usable = got >= 1 && !strchr(one, ',') && (*after == '\0' || *after == '\n' || strncmp(after, " (", 2) == 0);
        if (usable && strcmp(one, "\xE2\x80\x94") == 0) { /* an em dash: dimensionless */
            snprintf(one, sizeof one, "1");
            by[0] = '\0';
        }
        if (got < 2 || strcmp(by, "always") == 0)
            by[0] = '\0';
        if (usable && (found[0] == '\0' || strcmp(found, one) == 0)) {
            snprintf(found, sizeof found, "%s", one);
            if (by[0])
                snprintf(override, sizeof override, "%s", by);
        } else
            ambiguous = 1;
        xmlFree(text);
    }
    if (!ambiguous && found[0]) {
        xmlChar *given = override[0] ? xmlGetProp(owner, (const xmlChar *)override) : NULL;
        snprintf(unit, size, "%s", given ? (const char *)given : found);
        xmlFree(given);
    }
    xmlXPathFreeObject(obj);
    xmlXPathFreeContext(ctx);
    xmlFreeDoc(doc);
}

/* the CSV column of parameter p: its node's element and attribute names (payload_mass), a
 * number after it when an earlier parameter has that name already */
static void name_param(sl_sweep_t *s, sl_sweep_param_t *p)
{
    const xmlNode *n = p->nodes[0];
    const xmlNode *el = n->type == XML_ELEMENT_NODE ? n : n->parent;
    char text[160];
    if (n->type == XML_ATTRIBUTE_NODE && el && el->name)
        snprintf(text, sizeof text, "%s_%s", (const char *)el->name, (const char *)n->name);
    else
        snprintf(text, sizeof text, "%s", el && el->name ? (const char *)el->name : "parameter");
    plain_name(p->name, sizeof p->name, text);
    size_t k = (size_t)(p - s->param);
    for (size_t q = 0; q < k; q++)
        if (strcmp(s->param[q].name, p->name) == 0) {
            size_t len = strlen(p->name);
            snprintf(p->name + (len < sizeof p->name - 4 ? len : sizeof p->name - 4), 4, "_%zu", k + 1);
            break;
        }
    schema_unit(n, p->unit, sizeof p->unit);
}

static int bad_spec(const char *spec, const char *what, sl_diag_t *diag)
{
    return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "'%s': %s", spec, what);
}

/* FROM:TO:N, or v1,v2,... (one value is a list of one) */
static int parse_grid(sl_sweep_param_t *p, const char *spec, const char *v, sl_diag_t *diag)
{
    const char *c1 = strchr(v, ':');
    if (c1) {
        const char *c2 = strchr(c1 + 1, ':');
        double from, to, nv;
        if (!c2 || strchr(c2 + 1, ':') || !parse_span(v, c1, &from) || !parse_span(c1 + 1, c2, &to) ||
            !sl_numparse_decimal(c2 + 1, &nv))
            return bad_spec(spec, "a range is FROM:TO:N with finite numbers and a count", diag);
        if (nv != floor(nv) || nv < 1)
            return bad_spec(spec, "N, the number of values of a range, must be a whole number >= 1", diag);
        if (nv > (double)SL_SWEEP_MAX_VARIANTS)
            return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "'%s': %.0f values; a study has at most %lu variants",
                               spec, nv, SL_SWEEP_MAX_VARIANTS);
        p->n_values = (size_t)nv;
        if (!(p->values = calloc(p->n_values, sizeof *p->values)))
            return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory");
        for (size_t i = 0; i < p->n_values; i++) /* evenly spaced, both ends exact */
            p->values[i] = i == 0 ? from : i + 1 == p->n_values ? to
                         : from + (to - from) * ((double)i / (double)(p->n_values - 1));
        return SL_OK;
    }
    size_t n = 1;
    for (const char *q = v; *q; q++)
        n += *q == ',';
    if (n > SL_SWEEP_MAX_VARIANTS)
        return bad_spec(spec, "too many values", diag);
    if (!(p->values = calloc(n, sizeof *p->values)))
        return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory");
    const char *q = v;
    for (size_t i = 0; i < n; i++) {
        const char *e = strchr(q, ',');
        if (!e)
            e = q + strlen(q);
        if (!parse_span(q, e, &p->values[i]))
            return bad_spec(spec, "a list is v1,v2,... of finite numbers", diag);
        q = e + 1;
    }
    p->n_values = n;
    return SL_OK;
}

static int parse_tornado(sl_sweep_param_t *p, const char *spec, const char *v, sl_diag_t *diag)
{
    if (strncmp(v, "\xC2\xB1", 2) == 0) /* ± in UTF-8 */
        v += 2;
    else if (strncmp(v, "+-", 2) == 0)
        v += 2;
    if (!sl_numparse_decimal(v, &p->percent) || !(p->percent > 0.0 && p->percent < 100.0))
        return bad_spec(spec, "a tornado parameter is PATH=±PCT with 0 < PCT < 100", diag);
    for (size_t k = 0; k < p->n_nodes; k++)
        if (p->node_base[k] == 0.0)
            return bad_spec(spec, "the case's value is 0: a percentage of it moves nothing", diag);
    return SL_OK;
}

static int parse_dist(sl_sweep_param_t *p, const char *spec, const char *v, sl_diag_t *diag)
{
    static const struct { const char *name; sl_dist_kind_t kind; int n; } kinds[] = {
        {"normal", SL_DIST_NORMAL, 2}, {"lognormal", SL_DIST_LOGNORMAL, 2},
        {"uniform", SL_DIST_UNIFORM, 2}, {"triangular", SL_DIST_TRIANGULAR, 3}};
    const char *colon = strchr(v, ':');
    size_t k = 0;
    while (colon && k < 4 && !(strlen(kinds[k].name) == (size_t)(colon - v) && strncmp(v, kinds[k].name, (size_t)(colon - v)) == 0))
        k++;
    if (!colon || k == 4)
        return bad_spec(spec, "a distribution is normal:MEAN:SD, lognormal:MU:SIGMA, uniform:LO:HI or "
                        "triangular:LO:MODE:HI", diag);
    double a[3] = {0, 0, 0};
    const char *q = colon + 1;
    for (int i = 0; i < kinds[k].n; i++) {
        const char *e = i + 1 < kinds[k].n ? strchr(q, ':') : q + strlen(q);
        if (!e || !parse_span(q, e, &a[i]))
            return bad_spec(spec, "the distribution's parameters must be finite numbers, as many as it takes", diag);
        q = e + 1;
    }
    p->dist = kinds[k].kind;
    p->a = a[0];
    p->b = a[1];
    p->c = a[2];
    int ok = p->dist == SL_DIST_NORMAL || p->dist == SL_DIST_LOGNORMAL ? a[1] > 0.0
           : p->dist == SL_DIST_UNIFORM ? a[0] < a[1] : a[0] <= a[1] && a[1] <= a[2] && a[0] < a[2];
    if (!ok)
        return bad_spec(spec, "needs SD > 0 (normal, lognormal), LO < HI (uniform), LO <= MODE <= HI "
                        "with LO < HI (triangular)", diag);
    return SL_OK;
}

int sl_sweep_add(sl_sweep_t *s, sl_sweep_kind_t kind, const char *spec, sl_diag_t *diag)
{
    if (s->n_params > 0 && s->kind != kind)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "--vary, --tornado and --dist cannot be mixed in one study");
    if (s->n_params == SL_SWEEP_MAX_PARAMS)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "'%s': a study has at most %d parameters", spec,
                           SL_SWEEP_MAX_PARAMS);
    const char *eq = strrchr(spec, '=');
    if (!eq || eq == spec || !eq[1])
        return bad_spec(spec, "a parameter is PATH=VALUES (an XPath, '=', then the values)", diag);
    if ((size_t)(eq - spec) >= SL_SWEEP_PATH_TEXT)
        return bad_spec(spec, "the path is too long", diag);
    s->kind = kind;
    sl_sweep_param_t *p = &s->param[s->n_params];
    memset(p, 0, sizeof *p);
    snprintf(p->path, sizeof p->path, "%.*s", (int)(eq - spec), spec);
    s->n_params++; /* freed with the study whatever happens next */
    int st = select_nodes(s, p, diag);
    if (st == SL_OK)
        name_param(s, p);
    if (st == SL_OK)
        st = kind == SL_SWEEP_GRID ? parse_grid(p, spec, eq + 1, diag)
           : kind == SL_SWEEP_TORNADO ? parse_tornado(p, spec, eq + 1, diag) : parse_dist(p, spec, eq + 1, diag);
    return st;
}

/* ---- the held case --------------------------------------------------------------------- */

/* the node of doc at the place n has in its own document: the same child (or attribute) index
 * from the document down, of the same type and name at every step (NULL: none such) */
static xmlNode *node_at(xmlDoc *doc, const xmlNode *n)
{
    if (!n->parent) /* the document itself */
        return (xmlNode *)doc;
    xmlNode *parent = node_at(doc, n->parent);
    if (!parent)
        return NULL;
    const xmlNode *first = n->type == XML_ATTRIBUTE_NODE ? (const xmlNode *)n->parent->properties : n->parent->children;
    xmlNode *at = n->type == XML_ATTRIBUTE_NODE ? (xmlNode *)parent->properties : parent->children;
    for (const xmlNode *c = first; c && c != n && at; c = c->next)
        at = at->next;
    if (!at || at->type != n->type || (n->name != at->name && (!n->name || !at->name ||
                                       strcmp((const char *)n->name, (const char *)at->name) != 0)))
        return NULL;
    return at;
}

/* a text (or CDATA) on one line */
static int one_line_text(const xmlNode *c)
{
    return (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) &&
           !(c->content && strchr((const char *)c->content, '\n'));
}

/* 1 when writing a number into n keeps every line of the serialised case where it is: an attribute
 * (its line breaks are written &#10;), a text on one line, an element of such texts only */
static int keeps_lines(const xmlNode *n)
{
    if (n->type == XML_ATTRIBUTE_NODE)
        return 1;
    if (n->type == XML_TEXT_NODE)
        return one_line_text(n);
    for (const xmlNode *c = n->children; c; c = c->next)
        if (!one_line_text(c))
            return 0;
    return 1;
}

/* The case's text parsed once for every variant, as the loader parses each variant's text
 * (sl_dutycycle_parse), its parameters' nodes found in it: s->held, or NULL (each variant's text
 * parsed) when the text does not come back the same through that parse, has lines beyond 65534
 * (libxml2 keeps those of texts apart), could outgrow the loader's limit with the values written,
 * or a parameter's value spans lines. */
static void hold_case(sl_sweep_t *s)
{
    xmlChar *text = NULL, *again = NULL;
    int len = 0, len_again = 0;
    xmlDocDumpMemory(s->doc, &text, &len);
    size_t n_nodes = 0, lines = 0;
    for (size_t p = 0; p < s->n_params; p++)
        n_nodes += s->param[p].n_nodes;
    for (int k = 0; text && k < len; k++)
        lines += text[k] == '\n';
    xmlDoc *held = NULL;
    sl_diag_t diag;
    sl_diag_clear(&diag);
    int ok = text && lines < 65535 && (size_t)len + n_nodes * SL_NUMFMT_SIZE <= (size_t)SL_DUTYCYCLE_MAX_BYTES &&
             sl_dutycycle_parse((const char *)text, (size_t)len, s->case_path, &held, &diag) == SL_OK;
    if (ok) /* the loader's parse ignores the declared encoding: the text's is given back for the comparison */
        xmlDocDumpMemoryEnc(held, &again, &len_again, (const char *)((xmlDoc *)s->doc)->encoding);
    ok = ok && again && len_again == len && memcmp(text, again, (size_t)len) == 0;
    xmlFree(text);
    xmlFree(again);
    for (size_t p = 0; ok && p < s->n_params; p++) {
        sl_sweep_param_t *q = &s->param[p];
        ok = (q->held_nodes = calloc(q->n_nodes, sizeof *q->held_nodes)) != NULL;
        for (size_t k = 0; ok && k < q->n_nodes; k++)
            ok = (q->held_nodes[k] = node_at(held, q->nodes[k])) != NULL && keeps_lines(q->held_nodes[k]);
    }
    if (ok) {
        s->held = held;
        return;
    }
    if (held)
        xmlFreeDoc(held);
    for (size_t p = 0; p < s->n_params; p++) {
        free(s->param[p].held_nodes);
        s->param[p].held_nodes = NULL;
    }
}

int sl_sweep_plan(sl_sweep_t *s, size_t n_mc, unsigned long long seed, sl_diag_t *diag)
{
    if (s->n_params == 0)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "no parameter: give --vary, --tornado or --dist");
    size_t n = 1;
    if (s->kind == SL_SWEEP_GRID)
        for (size_t p = 0; p < s->n_params; p++) {
            if (s->param[p].n_values > SL_SWEEP_MAX_VARIANTS / n)
                return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "the grid has more than %lu variants, the limit of "
                                   "a study (split it, or use fewer values)", SL_SWEEP_MAX_VARIANTS);
            n *= s->param[p].n_values;
        }
    else if (s->kind == SL_SWEEP_TORNADO)
        n = 1 + 2 * s->n_params;
    else if (n_mc == 0 || n_mc > SL_SWEEP_MAX_VARIANTS)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "--mc %zu: the number of samples must be 1 to %lu", n_mc,
                           SL_SWEEP_MAX_VARIANTS);
    else
        n = n_mc;
    s->n_variants = n;
    s->seed = seed;
    s->row_bytes = n * sizeof *s->row;
    void *m = mmap(NULL, s->row_bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) {
        s->row_bytes = 0;
        return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "no memory for %zu rows: %s", n, strerror(errno));
    }
    s->row = m; /* zero-filled: no row done */
    hold_case(s);
    return SL_OK;
}

/* ---- variants ------------------------------------------------------------------------- */

void sl_sweep_values(const sl_sweep_t *s, size_t i, double *values)
{
    if (s->kind == SL_SWEEP_GRID) { /* mixed radix, the last parameter fastest */
        for (size_t p = s->n_params; p-- > 0;) {
            values[p] = s->param[p].values[i % s->param[p].n_values];
            i /= s->param[p].n_values;
        }
    } else if (s->kind == SL_SWEEP_TORNADO) {
        for (size_t p = 0; p < s->n_params; p++) {
            double f = 1.0;
            if (i > 0 && (i - 1) / 2 == p)
                f = (i - 1) % 2 == 0 ? 1.0 - s->param[p].percent / 100.0 : 1.0 + s->param[p].percent / 100.0;
            values[p] = s->param[p].base * f;
        }
    } else {
        sl_sweep_rng_t r;
        sl_sweep_rng_seed(&r, s->seed, (unsigned long long)i);
        for (size_t p = 0; p < s->n_params; p++)
            values[p] = draw(&s->param[p], &r);
    }
}

/* the factor of node k of a tornado variant: every node of a parameter moves by its percent */
static double node_value(const sl_sweep_t *s, size_t p, size_t k, double v)
{
    if (s->kind != SL_SWEEP_TORNADO)
        return v;
    const sl_sweep_param_t *q = &s->param[p];
    return k == 0 ? v : q->node_base[k] * (v / q->base);
}

/* the text of a value into node n; the line of its text kept (the new text of an element or an
 * attribute has none, where a parsed one has the line it stood on) */
static void set_value(xmlNode *n, const char *text)
{
    unsigned short line = n->type == XML_TEXT_NODE ? n->line : n->children ? n->children->line : 0;
    xmlNodeSetContent(n, (const xmlChar *)text);
    if (n->type != XML_TEXT_NODE && n->children)
        n->children->line = line;
}

/* the variant's values into the held case, else into the study's parsed case */
static void write_values(const sl_sweep_t *s, const double *values)
{
    for (size_t p = 0; p < s->n_params; p++)
        for (size_t k = 0; k < s->param[p].n_nodes; k++) {
            char text[SL_NUMFMT_SIZE];
            sl_numfmt(text, node_value(s, p, k, values[p]));
            set_value(s->held ? s->param[p].held_nodes[k] : s->param[p].nodes[k], text);
        }
}

/* the variant written into the study's case, loaded into dc: the held case as it is, else the
 * case's text */
static int load_variant(sl_sweep_t *s, const double *values, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    write_values(s, values);
    const sl_catalogue_t *held = s->catalogue.n ? &s->catalogue : NULL;
    if (s->held)
        return sl_dutycycle_load_document(s->held, s->case_path, held, dc, diag);
    xmlChar *text = NULL;
    int len = 0;
    xmlDocDumpMemory(s->doc, &text, &len);
    int st = text ? sl_dutycycle_load_buffer_with((const char *)text, (size_t)len, s->case_path, held, dc, diag)
                  : sl_diag_set(diag, SL_ENOMEM, NULL, 0, "cannot serialise the variant");
    xmlFree(text);
    return st;
}

/* the largest magnitude of a signal over a cycle, from its peaks */
static double abs_peak(const sl_peak_t *p)
{
    return fmax(fabs(p->min), fabs(p->max));
}

static void put_check(const sl_sweep_t *s, sl_sweep_row_t *row, const sl_check_t *c)
{
    for (size_t k = 0; k < s->n_columns; k++)
        if (strcmp(s->column[k].id, c->id) == 0 && strcmp(s->column[k].name, c->name) == 0) {
            row->check_value[k] = c->value;
            row->check_util[k] = c->utilisation;
        }
}

static void fill_row(const sl_sweep_t *s, sl_sweep_row_t *row, const sl_run_t *run)
{
    const sl_dutycycle_t *dc = run->dc;
    if (run->chosen >= 0)
        snprintf(row->chosen, sizeof row->chosen, "%s", run->sizing[run->chosen].bearing->name);
    snprintf(row->verdict, sizeof row->verdict, "%s", sl_run_verdict_name(run)); /* as the run's JSON says it */
    row->pass = strcmp(row->verdict, "pass") == 0; /* a check not verified is never a pass */
    if (run->shown >= 0) {
        const sl_sizing_t *z = &run->sizing[run->shown];
        snprintf(row->shown, sizeof row->shown, "%s", z->bearing->name);
        for (size_t c = 0; c < z->n_checks; c++)
            put_check(s, row, &z->check[c]);
        row->lnm_hours = z->lnm_hours;
        row->l10_hours = z->l10_hours;
        row->static_safety = sl_sizing_verdict_static_safety(z);
        const sl_roller_pass_t *p = z->roller;
        for (int k = 0; p && p->pressure.valid && k < p->model.rows; k++) { /* the pass's figures as they are */
            row->roller_line_max[k] = p->pressure.result.row[k].line_max;
            row->roller_p_max[k] = p->pressure.result.row[k].p_max;
            row->roller_safety[k] = p->row_safety[k];
            row->roller_hours[k] = p->row_hours[k];
        }
    }
    for (size_t c = 0; run->has_structure && c < run->structure.n_checks; c++)
        put_check(s, row, &run->structure.check[c]);
    for (size_t c = 0; c < run->hydraulics.n_checks; c++)
        put_check(s, row, &run->hydraulics.check[c]);
    for (size_t b = 0; run->sizing && b < dc->n_bearings; b++)
        if (s->case_bearing[0] && strcmp(run->sizing[b].bearing->name, s->case_bearing) == 0) {
            row->case_lnm_hours = run->sizing[b].lnm_hours;
            row->case_static_safety = sl_sizing_verdict_static_safety(&run->sizing[b]);
        }
    if (dc->duty.present)
        row->target_hours = dc->duty.target_hours;
    size_t nj = dc->machine.n_bodies; /* the peaks the analysis kept (signals.h) */
    long ka = sl_signals_find(nj, "Fa"), kr = sl_signals_find(nj, "Fr"), km = sl_signals_find(nj, "M");
    for (size_t c = 0; c < dc->n_cycles && ka >= 0 && kr >= 0 && km >= 0; c++) {
        const sl_peak_t *p = run->cycle[c].peak;
        row->fa_peak = fmax(row->fa_peak, abs_peak(&p[ka]));
        row->fr_peak = fmax(row->fr_peak, abs_peak(&p[kr]));
        row->m_peak = fmax(row->m_peak, abs_peak(&p[km]));
    }
}

static void row_error(sl_sweep_row_t *row, const sl_diag_t *d)
{
    row->status = d->status ? (int)d->status : SL_EINTERNAL;
    if (d->line > 0)
        snprintf(row->error, sizeof row->error, "line %ld: %.290s", d->line, d->message);
    else
        snprintf(row->error, sizeof row->error, "%.310s", d->message);
    for (char *c = row->error; *c; c++) /* one CSV line a row */
        if (*c == '\n' || *c == '\r')
            *c = ' ';
}

/* build, validate and run variant i into its row */
static void run_variant(sl_sweep_t *s, size_t i)
{
    sl_sweep_row_t *row = &s->row[i];
    memset(row, 0, sizeof *row);
    for (size_t k = 0; k < SL_SWEEP_MAX_COLUMNS; k++)
        row->check_value[k] = row->check_util[k] = NAN;
    row->lnm_hours = row->l10_hours = row->static_safety = NAN;
    row->case_lnm_hours = row->case_static_safety = row->target_hours = NAN;
    for (int k = 0; k < SL_ROLLER_MAX_ROWS; k++)
        row->roller_line_max[k] = row->roller_p_max[k] = row->roller_safety[k] = row->roller_hours[k] = NAN;
    sl_sweep_values(s, i, row->value);
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    int st = load_variant(s, row->value, &dc, &diag);
    if (st == SL_OK) {
        sl_run_t run;
        /* the checks and the choice, nothing drawn; the case's own bearing in full (run.h) */
        sl_run_options_t study = {.study = 1, .study_bearing = s->case_bearing[0] ? s->case_bearing : NULL};
        st = sl_run_compute_with(&run, &dc, &study, &diag);
        if (st == SL_OK)
            fill_row(s, row, &run);
        sl_run_clear(&run);
    }
    if (st != SL_OK)
        row_error(row, &diag);
    row->done = 1;
}

/* A worker runs many variants of one size one after the other: freed memory is kept for the
 * next instead of going back to the kernel and coming again as fresh pages, whose faults cost
 * more than a variant's arithmetic on this kind of machine (glibc returns blocks over its mmap
 * threshold, 128 KiB until a larger one is freed, and trims the heap's top).  Measured on the
 * working-cycle case: sweep_1000 15.6 s with the thresholds left as they are, 10.8 s when the
 * base run before had raised them. */
static void keep_freed_memory(void)
{
#ifdef __GLIBC__
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024); /* glibc's largest; blocks under it come from the heap */
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
#endif
}

/* worker w of jobs: the w-th, (w + jobs)-th, ... variant of the slice */
static void run_share(sl_sweep_t *s, size_t w, size_t jobs)
{
    keep_freed_memory();
    size_t done = 0;
    pid_t parent = getppid();
    for (size_t i = s->slice_k + w * s->slice_m; i < s->n_variants; i += jobs * s->slice_m) {
        if (jobs > 1 && getppid() != parent) /* a worker whose sweep died */
            _exit(1);
        run_variant(s, i);
        if (jobs == 1) /* in the process that began the progress line; a worker never reports */
            sl_progress_set(++done);
    }
    sl_run_study_release(); /* the distributions kept for the next variant (run.h) */
}

/* a worker ends with the sweep that started it (a SIGKILLed sweep left its workers computing
 * their whole share, 26 s of 200 variants, hours of a large study): Linux kills it when the
 * parent dies; elsewhere it stops before its next variant */
static void worker_follow_parent(pid_t parent)
{
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL);
#endif
    if (getppid() != parent) /* the parent died before the line above */
        _exit(1);
}

/* the rows of the slice done so far (the workers mark them in the shared mapping) */
static size_t rows_done(const sl_sweep_t *s)
{
    size_t n = 0;
    for (size_t i = s->slice_k; i < s->n_variants; i += s->slice_m)
        n += s->row[i].done != 0;
    return n;
}

/* wait for worker pid; meanwhile the progress line follows the rows done, 10 looks a second */
static int wait_worker(const sl_sweep_t *s, pid_t pid, int *ws)
{
    for (;;) {
        pid_t r = waitpid(pid, ws, WNOHANG);
        if (r == pid)
            return 0;
        if (r < 0 && errno != EINTR)
            return -1;
        sl_progress_set(rows_done(s));
        struct timespec nap = {0, 100000000L};
        nanosleep(&nap, NULL);
    }
}

int sl_sweep_run(sl_sweep_t *s, size_t k, size_t m, int jobs, sl_diag_t *diag)
{
    if (m == 0 || k >= m)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "--slice %zu/%zu: needs 0 <= K < M", k, m);
    if (!s->row)
        return sl_diag_set(diag, SL_EINTERNAL, NULL, 0, "the study was not planned");
    s->slice_k = k;
    s->slice_m = m;
    size_t mine = k < s->n_variants ? (s->n_variants - k + m - 1) / m : 0;
    size_t n_jobs = jobs < 1 ? 1 : (size_t)jobs;
    if (n_jobs > mine)
        n_jobs = mine ? mine : 1;
    sl_progress_begin("variants", mine, 0);
    if (n_jobs == 1) {
        run_share(s, 0, 1);
        sl_progress_end();
        return SL_OK;
    }
    pid_t *pid = calloc(n_jobs, sizeof *pid);
    if (!pid)
        return sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory");
    fflush(stdout); /* nothing buffered is written twice */
    fflush(stderr);
    int st = SL_OK;
    size_t started = 0;
    pid_t self = getpid();
    for (; started < n_jobs; started++) {
        pid[started] = fork();
        if (pid[started] == 0) {
            worker_follow_parent(self);
            run_share(s, started, n_jobs);
            _exit(0);
        }
        if (pid[started] < 0) {
            st = sl_diag_set(diag, SL_EIO, NULL, 0, "cannot start worker %zu: %s", started, strerror(errno));
            break;
        }
    }
    for (size_t w = 0; w < started; w++) {
        int ws = 0;
        wait_worker(s, pid[w], &ws);
        if (st == SL_OK && !(WIFEXITED(ws) && WEXITSTATUS(ws) == 0))
            st = sl_diag_set(diag, SL_EINTERNAL, NULL, 0, "worker %zu died (%s %d)", w,
                             WIFSIGNALED(ws) ? "signal" : "exit status", WIFSIGNALED(ws) ? WTERMSIG(ws) : WEXITSTATUS(ws));
    }
    free(pid);
    sl_progress_end();
    for (size_t i = k; st == SL_OK && i < s->n_variants; i += m)
        if (!s->row[i].done)
            st = sl_diag_set(diag, SL_EINTERNAL, NULL, 0, "variant %zu was not computed", i);
    return st;
}

/* ---- CSVs ----------------------------------------------------------------------------- */

/* a text field, quoted when it holds a comma, a quote or a line break (RFC 4180) */
static void csv_text(FILE *f, const char *t)
{
    if (!strpbrk(t, ",\"\n\r")) {
        fputs(t, f);
        return;
    }
    fputc('"', f);
    for (; *t; t++) {
        if (*t == '"')
            fputc('"', f);
        fputc(*t, f);
    }
    fputc('"', f);
}

static void csv_num(FILE *f, double v)
{
    fputc(',', f);
    sl_numfmt_put(f, v);
}

/* the sweep CSV's column of parameter p: its name and the suffix of its unit (payload_mass_kg) */
static void param_column(const sl_sweep_param_t *p, char *dst, size_t size)
{
    char suffix[72];
    unit_suffix(suffix, sizeof suffix, p->unit);
    snprintf(dst, size, "%s%s", p->name, suffix);
}

/* every column plain (no quoting), NAME_UNIT as the run CSVs, lives and target in seconds
 * like the run's CSVs and JSON; the parameters' XPaths in BASE-sweep-parameters.csv */
int sl_sweep_write_csv(const sl_sweep_t *s, FILE *f)
{
    fputs("variant", f);
    for (size_t p = 0; p < s->n_params; p++) {
        char col[128];
        param_column(&s->param[p], col, sizeof col);
        fprintf(f, ",%s", col);
    }
    fputs(",status,chosen,shown,pass,verdict", f);
    for (size_t c = 0; c < s->n_columns; c++) {
        double scale;
        char suffix[72];
        unit_suffix(suffix, sizeof suffix, check_si_unit(&s->column[c], &scale));
        fprintf(f, ",%s_value%s,%s_utilisation", s->column[c].label, suffix, s->column[c].label);
    }
    fputs(",Lnm_s,L10_s,static_safety,Fa_peak_N,Fr_peak_N,M_peak_Nm,case_bearing,case_bearing_Lnm_s,"
          "case_bearing_static_safety,target_s", f);
    for (int k = 1; k <= s->roller_rows; k++)
        fprintf(f, ",roller_row%d_line_load_max_N_m,roller_row%d_p_max_Pa,roller_row%d_load_safety,roller_row%d_life_s",
                k, k, k, k);
    fputs(",error\n", f);
    for (size_t i = s->slice_k; s->slice_m && i < s->n_variants; i += s->slice_m) {
        const sl_sweep_row_t *r = &s->row[i];
        fprintf(f, "%zu", i);
        for (size_t p = 0; p < s->n_params; p++)
            csv_num(f, r->value[p]);
        fprintf(f, ",%s,", r->status == SL_OK ? "ok" : "error");
        csv_text(f, r->status == SL_OK ? (r->chosen[0] ? r->chosen : "none") : "");
        fputc(',', f);
        csv_text(f, r->shown);
        fprintf(f, ",%s,", r->status == SL_OK ? (r->pass ? "1" : "0") : "");
        csv_text(f, r->status == SL_OK ? r->verdict : "");
        for (size_t c = 0; c < s->n_columns; c++) {
            double scale;
            check_si_unit(&s->column[c], &scale);
            csv_num(f, r->status == SL_OK ? r->check_value[c] * scale : NAN);
            csv_num(f, r->status == SL_OK ? r->check_util[c] : NAN);
        }
        int ok = r->status == SL_OK;
        csv_num(f, ok ? r->lnm_hours * 3600.0 : NAN); /* h to s */
        csv_num(f, ok ? r->l10_hours * 3600.0 : NAN);
        csv_num(f, ok ? r->static_safety : NAN);
        csv_num(f, ok ? r->fa_peak : NAN);
        csv_num(f, ok ? r->fr_peak : NAN);
        csv_num(f, ok ? r->m_peak : NAN);
        fputc(',', f);
        csv_text(f, s->case_bearing);
        csv_num(f, ok ? r->case_lnm_hours * 3600.0 : NAN);
        csv_num(f, ok ? r->case_static_safety : NAN);
        csv_num(f, ok ? r->target_hours * 3600.0 : NAN);
        for (int k = 0; k < s->roller_rows; k++) {
            csv_num(f, ok ? r->roller_line_max[k] : NAN);
            csv_num(f, ok ? r->roller_p_max[k] : NAN);
            csv_num(f, ok ? r->roller_safety[k] : NAN);
            csv_num(f, ok ? r->roller_hours[k] * 3600.0 : NAN); /* h to s */
        }
        fputc(',', f);
        csv_text(f, r->error);
        fputc('\n', f);
    }
    return ferror(f) ? SL_EIO : SL_OK;
}

int sl_sweep_write_params_csv(const sl_sweep_t *s, FILE *f)
{
    fputs("column,unit,path,nodes,base\n", f);
    for (size_t p = 0; p < s->n_params; p++) {
        char col[128];
        param_column(&s->param[p], col, sizeof col);
        fprintf(f, "%s,", col);
        csv_text(f, s->param[p].unit[0] ? s->param[p].unit : "as written in the case");
        fputc(',', f);
        csv_text(f, s->param[p].path);
        fprintf(f, ",%zu", s->param[p].n_nodes);
        csv_num(f, s->param[p].base);
        fputc('\n', f);
    }
    return ferror(f) ? SL_EIO : SL_OK;
}

/* the elasticity d ln y / d ln p by the central difference of ln y over ln p between the
 * down and up variants (the definition of an elasticity, e.g. Sydsaeter & Hammond,
 * Essential Mathematics for Economic Analysis, 7.7) [S] */
static double elasticity(double y_down, double y_up, double p_down, double p_up)
{
    double e = (log(fabs(y_up)) - log(fabs(y_down))) / (log(fabs(p_up)) - log(fabs(p_down)));
    return isfinite(e) ? e : NAN;
}

static double row_life(const sl_sweep_row_t *r) { return r->done && r->status == SL_OK ? r->case_lnm_hours : NAN; }
static double row_safety(const sl_sweep_row_t *r)
{
    return r->done && r->status == SL_OK ? r->case_static_safety : NAN;
}

void sl_sweep_tornado(const sl_sweep_t *s, size_t p, sl_sweep_tornado_t *t)
{
    const sl_sweep_row_t *base = &s->row[0], *down = &s->row[1 + 2 * p], *up = &s->row[2 + 2 * p];
    t->low = down->value[p];
    t->high = up->value[p];
    t->life[0] = row_life(down);
    t->life[1] = row_life(base);
    t->life[2] = row_life(up);
    t->safety[0] = row_safety(down);
    t->safety[1] = row_safety(base);
    t->safety[2] = row_safety(up);
    t->life_elasticity = elasticity(t->life[0], t->life[2], t->low, t->high);
    t->safety_elasticity = elasticity(t->safety[0], t->safety[2], t->low, t->high);
}

int sl_sweep_write_tornado_csv(const sl_sweep_t *s, FILE *f)
{
    fputs("parameter,unit,base,percent,low,high,Lnm_low_s,Lnm_base_s,Lnm_high_s,static_safety_low,"
          "static_safety_base,static_safety_high,life_elasticity,safety_elasticity\n", f);
    for (size_t p = 0; p < s->n_params; p++) {
        sl_sweep_tornado_t t;
        sl_sweep_tornado(s, p, &t);
        char col[128];
        param_column(&s->param[p], col, sizeof col);
        fprintf(f, "%s,", col); /* the sweep CSV's column; its path in BASE-sweep-parameters.csv */
        csv_text(f, s->param[p].unit[0] ? s->param[p].unit : "as written in the case");
        csv_num(f, s->param[p].base);
        csv_num(f, s->param[p].percent);
        csv_num(f, t.low);
        csv_num(f, t.high);
        for (int k = 0; k < 3; k++) csv_num(f, t.life[k] * 3600.0); /* h to s */
        for (int k = 0; k < 3; k++) csv_num(f, t.safety[k]);
        csv_num(f, t.life_elasticity);
        csv_num(f, t.safety_elasticity);
        fputc('\n', f);
    }
    return ferror(f) ? SL_EIO : SL_OK;
}

/* ---- Monte Carlo ---------------------------------------------------------------------- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* quantile of sorted v[0..n) by linear interpolation between order statistics (Hyndman &
 * Fan, Am. Statistician 50, 1996, definition 7) [S] */
static double quantile(const double *v, size_t n, double q)
{
    if (n == 0)
        return NAN;
    double h = (double)(n - 1) * q;
    size_t lo = (size_t)floor(h);
    if (lo + 1 >= n)
        return v[n - 1];
    return v[lo] + (h - (double)lo) * (v[lo + 1] - v[lo]);
}

/* the Wilson score interval of a proportion k/n at 95 % (Wilson, JASA 22, 1927; Agresti &
 * Coull, Am. Statistician 52, 1998, eq. 2) [S] */
static void wilson(size_t k, size_t n, double *lo, double *hi)
{
    const double z = 1.959963984540054; /* the 0.975 quantile of the standard normal */
    if (n == 0) {
        *lo = *hi = NAN;
        return;
    }
    double p = (double)k / (double)n, nn = (double)n, d = 1.0 + z * z / nn;
    double centre = (p + z * z / (2.0 * nn)) / d;
    double half = z / d * sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn));
    *lo = k == 0 ? 0.0 : fmax(0.0, centre - half); /* exact at the ends, not a round-off away */
    *hi = k == n ? 1.0 : fmin(1.0, centre + half);
}

static void summarise(const double *v, size_t n, double *mean, double *p05, double *p50, double *p95)
{
    double *w = n ? malloc(n * sizeof *w) : NULL;
    size_t m = 0;
    double sum = 0.0;
    for (size_t k = 0; w && k < n; k++)
        if (isfinite(v[k])) {
            w[m++] = v[k];
            sum += v[k];
        }
    if (w)
        qsort(w, m, sizeof *w, cmp_double);
    *mean = m ? sum / (double)m : NAN;
    *p05 = w ? quantile(w, m, 0.05) : NAN;
    *p50 = w ? quantile(w, m, 0.50) : NAN;
    *p95 = w ? quantile(w, m, 0.95) : NAN;
    free(w);
}

void sl_sweep_mc_summary(const sl_sweep_t *s, size_t n_first, sl_sweep_mc_t *mc)
{
    memset(mc, 0, sizeof *mc);
    size_t n = n_first < s->n_variants ? n_first : s->n_variants;
    double *life = n ? calloc(n, sizeof *life) : NULL, *safety = n ? calloc(n, sizeof *safety) : NULL;
    size_t m = 0;
    for (size_t i = 0; life && safety && i < n; i++) {
        const sl_sweep_row_t *r = &s->row[i];
        if (!r->done)
            continue;
        if (r->status != SL_OK) {
            mc->failed++;
            continue;
        }
        if (isnan(r->case_lnm_hours)) { /* the variant has no such bearing */
            mc->failed++;
            continue;
        }
        life[m] = r->case_lnm_hours;
        safety[m] = r->case_static_safety;
        mc->misses += r->case_lnm_hours < r->target_hours; /* an infinite life (no rolling) meets it */
        m++;
    }
    mc->n = m;
    mc->p_miss = m ? (double)mc->misses / (double)m : NAN;
    wilson(mc->misses, m, &mc->p_lo, &mc->p_hi);
    summarise(life, m, &mc->life_mean, &mc->life_p05, &mc->life_p50, &mc->life_p95);
    summarise(safety, m, &mc->safety_mean, &mc->safety_p05, &mc->safety_p50, &mc->safety_p95);
    free(life);
    free(safety);
}

int sl_sweep_write_mc_csv(const sl_sweep_t *s, FILE *f)
{
    sl_sweep_mc_t mc;
    sl_sweep_mc_summary(s, s->n_variants, &mc);
    fputs("bearing,samples,failed,target_s,misses,p_miss,p_miss_lo95,p_miss_hi95,Lnm_mean_s,Lnm_p05_s,Lnm_p50_s,"
          "Lnm_p95_s,static_safety_mean,static_safety_p05,static_safety_p50,static_safety_p95,seed\n", f);
    csv_text(f, s->case_bearing);
    fprintf(f, ",%zu,%zu", mc.n, mc.failed);
    csv_num(f, s->target_hours * 3600.0); /* h to s, as every life of the CSVs */
    fprintf(f, ",%zu", mc.misses);
    const double h = 3600.0;
    double v[] = {mc.p_miss, mc.p_lo, mc.p_hi, mc.life_mean * h, mc.life_p05 * h, mc.life_p50 * h, mc.life_p95 * h,
                  mc.safety_mean, mc.safety_p05, mc.safety_p50, mc.safety_p95};
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
        csv_num(f, v[k]);
    fprintf(f, ",%llu\n", s->seed);
    return ferror(f) ? SL_EIO : SL_OK;
}

void sl_sweep_free(sl_sweep_t *s)
{
    free(s->reads);
    for (size_t p = 0; p < s->n_params; p++) {
        free(s->param[p].values);
        free(s->param[p].nodes);
        free(s->param[p].held_nodes);
        free(s->param[p].node_base);
    }
    if (s->row)
        munmap(s->row, s->row_bytes);
    if (s->doc)
        xmlFreeDoc(s->doc);
    if (s->held)
        xmlFreeDoc(s->held);
    sl_catalogue_free(&s->catalogue);
    sl_run_study_release(); /* those of the study's base run (run.h) */
    memset(s, 0, sizeof *s);
}
