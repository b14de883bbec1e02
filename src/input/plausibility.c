/* SPDX-License-Identifier: Apache-2.0 */
/* plausibility.c — the ranges of standards/plausibility.csv (sources: ISO 6015 digging forces,
 * ISO 6016 machine masses, makers' data sheets of hydraulic pressures, a full turn for angles:
 * the file's comments), looked up by quantity.  The table is parsed once per process and read
 * only afterwards: the readers ask a handful of times per case, and a design study loads
 * thousands of cases. */
#include "plausibility.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "table.h"

extern const char sl_standard_plausibility[]; /* generated from standards/plausibility.csv */

#define TABLE "standards/plausibility.csv"

enum { P_QUANTITY, P_UNIT, P_OUTSIDE, P_BELOW, P_ABOVE, P_SOURCE, P_RANGE, P_TEXT_COLS };
enum { P_LOW = P_TEXT_COLS, P_HIGH, P_COLS };

/* row r against v: its verdict when v lies outside it (SL_PLAUSIBLE inside, and for NaN) */
static sl_plausible_t row_verdict(const sl_table_t *t, size_t r, double v, int *below)
{
    const double *x = &t->v[r * t->cols];
    *below = !isnan(x[P_LOW]) && v < x[P_LOW];
    int above = !isnan(x[P_HIGH]) && v > x[P_HIGH];
    if (!*below && !above)
        return SL_PLAUSIBLE;
    return strcmp(t->text[r * t->text_cols + P_OUTSIDE], "refuse") == 0 ? SL_PLAUSIBLE_REFUSE : SL_PLAUSIBLE_WARN;
}

static void row_copy(const sl_table_t *t, size_t r, sl_plausible_t verdict, int below, sl_plausibility_t *p)
{
    char *const *txt = &t->text[r * t->text_cols];
    p->verdict = verdict;
    p->below = below;
    p->bound = t->v[r * t->cols + (below ? P_LOW : P_HIGH)];
    snprintf(p->unit, sizeof p->unit, "%s", txt[P_UNIT]);
    snprintf(p->hint, sizeof p->hint, "%s", txt[below ? P_BELOW : P_ABOVE]);
    snprintf(p->source, sizeof p->source, "%s", txt[P_SOURCE]);
    snprintf(p->range, sizeof p->range, "%s", txt[P_RANGE]);
}

/* the table parsed once (kept to the end), or why it could not be */
static sl_table_t table;
static int table_status;
static sl_diag_t table_diag;
static pthread_once_t table_once = PTHREAD_ONCE_INIT;

static void parse_table(void)
{
    sl_diag_clear(&table_diag);
    table_status = sl_table_parse_text(sl_standard_plausibility, TABLE, P_TEXT_COLS, &table, &table_diag);
    if (table_status == SL_OK && table.cols != P_COLS)
        table_status = sl_diag_set(&table_diag, SL_EINTERNAL, TABLE, 0, "expected %d columns", (int)P_COLS);
}

int sl_plausibility_check(const char *quantity, double v, sl_plausibility_t *p, sl_diag_t *diag)
{
    memset(p, 0, sizeof *p);
    pthread_once(&table_once, parse_table);
    if (table_status != SL_OK) {
        if (diag)
            *diag = table_diag;
        return table_status;
    }
    const sl_table_t *t = &table;
    int rows = 0;
    for (size_t r = 0; r < t->rows; r++) {
        if (strcmp(t->text[r * t->text_cols + P_QUANTITY], quantity) != 0)
            continue;
        rows++;
        int below;
        sl_plausible_t verdict = row_verdict(t, r, v, &below);
        if (verdict > p->verdict)
            row_copy(t, r, verdict, below, p);
    }
    if (!rows)
        return sl_diag_set(diag, SL_EINTERNAL, TABLE, 0, "no row for the quantity '%s'", quantity);
    return SL_OK;
}

void sl_plausibility_text(const sl_plausibility_t *p, double v, char *buf, size_t size)
{
    const char *sep = strcmp(p->unit, "1") == 0 ? "" : " ", *unit = *sep ? p->unit : "";
    snprintf(buf, size, "%g%s%s is %s %g%s%s (%s; %s, %s)", v, sep, unit, p->below ? "below" : "above", p->bound,
             sep, unit, p->range, TABLE, p->source);
}
