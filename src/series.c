/* series.c — a streaming reader of one numeric CSV column (see series.h for the rules).
 * Numbers are read with strtod in the C locale and must be finite.
 * Invariant: rows have the field count of the first row (header or data). */
#include "series.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct sl_series {
    FILE *fp;
    char path[1024];
    char *line;            /* SL_SERIES_MAX_LINE + 2 bytes */
    long lineno;
    size_t n_fields;       /* fields per row */
    size_t column;         /* 0-based */
    char column_name[256];
    int pending_row;       /* the first data row is still in `line` */
    int eof;
};

/* Read one raw line into s->line (without its LF); 0 at the end of the file. */
static int raw_line(sl_series_t *s, sl_diag_t *diag, int *status)
{
    size_t len = 0;
    int c;
    while ((c = getc_unlocked(s->fp)) != EOF && c != '\n') {
        if (c == '\0') {
            *status = sl_diag_set(diag, SL_EINVAL, s->path, s->lineno + 1, "NUL byte: this is not a text file");
            return 0;
        }
        if (len == SL_SERIES_MAX_LINE) {
            *status = sl_diag_set(diag, SL_EINVAL, s->path, s->lineno + 1,
                                  "line longer than %d bytes", SL_SERIES_MAX_LINE);
            return 0;
        }
        s->line[len++] = (char)c;
    }
    if (c == EOF && ferror(s->fp)) {
        *status = sl_diag_set(diag, SL_EIO, s->path, s->lineno + 1, "read error");
        return 0;
    }
    if (c == EOF && len == 0)
        return 0;
    if (len > 0 && s->line[len - 1] == '\r') /* CRLF */
        len--;
    s->line[len] = '\0';
    s->lineno++;
    return 1;
}

/* Next line that is neither blank nor a comment; 0 at the end. */
static int next_line(sl_series_t *s, sl_diag_t *diag, int *status)
{
    *status = SL_OK;
    while (raw_line(s, diag, status)) {
        const char *p = s->line + strspn(s->line, " \t");
        if (*p != '\0' && *p != '#')
            return 1;
    }
    return 0;
}

static size_t count_fields(const char *line)
{
    size_t n = 1;
    for (; *line; line++)
        n += *line == ',';
    return n;
}

/* the k-th field (0-based), trimmed and unquoted, into out */
static void field(const char *line, size_t k, char *out, size_t size)
{
    for (size_t i = 0; i < k; i++) {
        line = strchr(line, ',');
        line = line ? line + 1 : "";
    }
    size_t len = strcspn(line, ",");
    while (len > 0 && (*line == ' ' || *line == '\t')) { line++; len--; }
    while (len > 0 && (line[len - 1] == ' ' || line[len - 1] == '\t')) len--;
    if (len >= 2 && line[0] == '"' && line[len - 1] == '"') { line++; len -= 2; }
    if (len >= size) len = size - 1;
    memcpy(out, line, len);
    out[len] = '\0';
}

static int parse_value(const char *text, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(text, &end);
    return end != text && *end == '\0' && errno != ERANGE && isfinite(*v);
}

sl_series_t *sl_series_open(const char *path, const char *column, sl_diag_t *diag)
{
    sl_series_t *s = calloc(1, sizeof *s);
    if (s)
        s->line = malloc(SL_SERIES_MAX_LINE + 2);
    if (!s || !s->line) {
        sl_series_close(s);
        sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
        return NULL;
    }
    snprintf(s->path, sizeof s->path, "%s", path);
    s->fp = fopen(path, "rb");
    if (!s->fp) {
        sl_diag_set(diag, SL_EIO, path, 0, "cannot open: %s", strerror(errno));
        sl_series_close(s);
        return NULL;
    }
    int st;
    if (!next_line(s, diag, &st)) {
        if (st == SL_OK)
            sl_diag_set(diag, SL_EINVAL, path, 0, "the file has no data rows");
        sl_series_close(s);
        return NULL;
    }
    s->n_fields = count_fields(s->line);
    char buf[256];
    double v;
    int header = 0;
    for (size_t k = 0; k < s->n_fields && !header; k++) {
        field(s->line, k, buf, sizeof buf);
        header = !parse_value(buf, &v);
    }
    if (!header) {
        if (column) {
            sl_diag_set(diag, SL_EINVAL, path, s->lineno,
                        "--column %s: the file has no header row to name columns", column);
            sl_series_close(s);
            return NULL;
        }
        s->column = 0;
        s->pending_row = 1;
        return s;
    }
    long header_line = s->lineno;
    size_t found = (size_t)-1;
    for (size_t k = 0; k < s->n_fields && column; k++) {
        field(s->line, k, buf, sizeof buf);
        if (strcmp(buf, column) == 0) {
            found = k;
            snprintf(s->column_name, sizeof s->column_name, "%s", buf);
        }
    }
    if (column && found == (size_t)-1) {
        sl_diag_set(diag, SL_EINVAL, path, header_line, "--column: no column '%s' in the header", column);
        sl_series_close(s);
        return NULL;
    }
    char *header_copy = strdup(s->line);
    if (!next_line(s, diag, &st)) {
        if (st == SL_OK)
            sl_diag_set(diag, SL_EINVAL, path, header_line, "a header but no data rows");
        free(header_copy);
        sl_series_close(s);
        return NULL;
    }
    if (!column) { /* the first column whose first value is a number */
        for (size_t k = 0; k < s->n_fields && found == (size_t)-1; k++) {
            field(s->line, k, buf, sizeof buf);
            if (parse_value(buf, &v))
                found = k;
        }
        if (found == (size_t)-1)
            found = 0; /* the row check names the bad field */
        if (header_copy)
            field(header_copy, found, s->column_name, sizeof s->column_name);
    }
    free(header_copy);
    s->column = found;
    s->pending_row = 1;
    return s;
}

int sl_series_read(sl_series_t *s, double *buf, size_t cap, size_t *n, sl_diag_t *diag)
{
    *n = 0;
    while (*n < cap && !s->eof) {
        if (!s->pending_row) {
            int st;
            if (!next_line(s, diag, &st)) {
                s->eof = 1;
                if (st != SL_OK)
                    return st;
                break;
            }
        }
        s->pending_row = 0;
        size_t nf = count_fields(s->line);
        if (nf != s->n_fields)
            return sl_diag_set(diag, SL_EINVAL, s->path, s->lineno,
                               "ragged row: %zu fields where the first row has %zu", nf, s->n_fields);
        char text[256];
        field(s->line, s->column, text, sizeof text);
        if (!parse_value(text, &buf[*n]))
            return sl_diag_set(diag, SL_EINVAL, s->path, s->lineno, "column %zu%s%s%s: '%s' is not a finite number",
                               s->column + 1, s->column_name[0] ? " ('" : "", s->column_name,
                               s->column_name[0] ? "')" : "", text);
        (*n)++;
    }
    return SL_OK;
}

const char *sl_series_column(const sl_series_t *s) { return s->column_name; }
size_t sl_series_column_index(const sl_series_t *s) { return s->column + 1; }
long sl_series_line(const sl_series_t *s) { return s->lineno; }

void sl_series_close(sl_series_t *s)
{
    if (!s)
        return;
    if (s->fp)
        fclose(s->fp);
    free(s->line);
    free(s);
}
