/* test_series.c — the CSV column reader: headers, column choice, CRLF, comments, blank
 * lines, and every bad-row error with its file and line. */
#include "check.h"
#include "series.h"

#include <stdlib.h>

static const char *write_tmp(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "/tmp/slewlife_test_series_%s.csv", name);
    FILE *f = fopen(path, "wb");
    fputs(text, f);
    fclose(f);
    return path;
}

static size_t read_all(const char *path, const char *column, double *out, size_t cap, sl_diag_t *d, int *st)
{
    sl_diag_clear(d);
    sl_series_t *s = sl_series_open(path, column, d);
    if (!s) { *st = d->status; return 0; }
    size_t total = 0, n;
    while ((*st = sl_series_read(s, out + total, cap - total, &n, d)) == SL_OK && n > 0) total += n;
    sl_series_close(s);
    return total;
}

int main(void)
{
    double v[16];
    sl_diag_t d;
    int st;
    /* header, named column, CRLF, comment and blank lines */
    const char *p = write_tmp("a", "# measured\r\nt,Fa, M\r\n0,1,2\r\n\r\n# mid\r\n1,3,4.5e3\r\n");
    size_t n = read_all(p, "M", v, 16, &d, &st);
    CHECK(st == SL_OK && n == 2 && v[0] == 2.0 && v[1] == 4500.0);
    /* default: the first numeric column */
    p = write_tmp("b", "name,value\nx,1\ny,2\n");
    sl_series_t *s = sl_series_open(p, NULL, &d);
    CHECK(s && strcmp(sl_series_column(s), "value") == 0 && sl_series_column_index(s) == 2);
    sl_series_close(s);
    /* no header: one number per line, no final newline */
    p = write_tmp("c", "1\n-2.5\n3");
    n = read_all(p, NULL, v, 16, &d, &st);
    CHECK(st == SL_OK && n == 3 && v[1] == -2.5 && v[2] == 3.0);
    /* errors, each with its line */
    p = write_tmp("d", "t,M\n0,1\n1,2,3\n");
    read_all(p, "M", v, 16, &d, &st);
    CHECK(st == SL_EINVAL && d.line == 3);
    CHECK_CONTAINS(d.message, "ragged row");
    p = write_tmp("e", "t,M\n0,1\n1,abc\n");
    read_all(p, "M", v, 16, &d, &st);
    CHECK(st == SL_EINVAL && d.line == 3);
    CHECK_CONTAINS(d.message, "'abc' is not a finite number");
    p = write_tmp("f", "t,M\n0,nan\n");
    read_all(p, "M", v, 16, &d, &st);
    CHECK(st == SL_EINVAL && d.line == 2);
    p = write_tmp("g", "t,M\n0,1e999\n");
    read_all(p, "M", v, 16, &d, &st);
    CHECK(st == SL_EINVAL);
    p = write_tmp("h", "t,M\n0,1\n");
    read_all(p, "X", v, 16, &d, &st);
    CHECK(st == SL_EINVAL && d.line == 1);
    CHECK_CONTAINS(d.message, "no column 'X'");
    p = write_tmp("i", "");
    read_all(p, NULL, v, 16, &d, &st);
    CHECK(st == SL_EINVAL);
    CHECK_CONTAINS(d.message, "no data rows");
    p = write_tmp("j", "t,M\n# nothing\n");
    read_all(p, NULL, v, 16, &d, &st);
    CHECK(st == SL_EINVAL);
    CHECK_CONTAINS(d.message, "no data rows");
    p = write_tmp("k", "1\n2\n");
    read_all(p, "M", v, 16, &d, &st);
    CHECK(st == SL_EINVAL);
    CHECK_CONTAINS(d.message, "no header row");
    read_all("/nonexistent/x.csv", NULL, v, 16, &d, &st);
    CHECK(st == SL_EIO);
    /* a line that is too long, and a NUL byte */
    char *big = malloc(SL_SERIES_MAX_LINE + 10);
    memset(big, '1', SL_SERIES_MAX_LINE + 5);
    big[SL_SERIES_MAX_LINE + 5] = '\0';
    p = write_tmp("l", big);
    free(big);
    read_all(p, NULL, v, 16, &d, &st);
    CHECK(st == SL_EINVAL);
    CHECK_CONTAINS(d.message, "longer than");
    FILE *f = fopen("/tmp/slewlife_test_series_nul.csv", "wb");
    fwrite("1\n2\0\n", 1, 5, f);
    fclose(f);
    read_all("/tmp/slewlife_test_series_nul.csv", NULL, v, 16, &d, &st);
    CHECK(st == SL_EINVAL && d.line == 2);
    return check_report("test_series");
}
