/* SPDX-License-Identifier: Apache-2.0 */
/* refcase.c — expected results of the reference cases: writing them and checking drift.
 * Invariant: a check compares every line of the expected file; a line that names an
 * unknown cycle or signal is an error of the file, not a pass. */
#include "refcase.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "output.h"
#include "run_outputs.h"
#include "signals.h"


void sl_refcase_expected_path(const char *case_path, char *out, size_t size)
{
    size_t n = strlen(case_path);
    if (n > 4 && strcmp(case_path + n - 4, ".xml") == 0)
        n -= 4;
    snprintf(out, size, "%.*s.expected", (int)n, case_path);
}

static size_t cycle_index(const sl_dutycycle_t *dc, const char *name)
{
    for (size_t c = 0; c < dc->n_cycles; c++)
        if (strcmp(dc->cycle[c].name, name) == 0)
            return c;
    return (size_t)-1;
}

static int parse_line(char *line, char **field, int n)
{
    int k = 0;
    char *save = NULL;
    for (char *tok = strtok_r(line, ",\r\n", &save); tok && k < n; tok = strtok_r(NULL, ",\r\n", &save))
        field[k++] = tok;
    return k;
}

static int number(const char *s, double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && !isnan(*v);
}

/* the sample of cycle r the analysis kept for time t (by_index 0) or index k (by_index 1) */
static const sl_probe_t *find_probe(const sl_cycle_result_t *r, int by_index, double t, size_t k)
{
    for (size_t q = 0; q < r->n_probes; q++) {
        const sl_probe_t *p = &r->probe[q];
        if (p->by_index == by_index && (by_index ? p->k == k : p->t == t))
            return p;
    }
    return NULL;
}

static int add_probe(sl_probe_t **list, size_t *n, sl_probe_t p)
{
    sl_probe_t *nl = realloc(*list, (*n + 1) * sizeof *nl);
    if (!nl)
        return SL_ENOMEM;
    nl[(*n)++] = p;
    *list = nl;
    return SL_OK;
}

int sl_refcase_probes(const sl_dutycycle_t *dc, const char *path, int update, sl_probe_t ***probes,
                      size_t **n, sl_diag_t *diag)
{
    *probes = calloc(dc->n_cycles + 1, sizeof **probes);
    *n = calloc(dc->n_cycles + 1, sizeof **n);
    if (!*probes || !*n)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    int st = SL_OK;
    if (update) { /* the samples write_signal writes: 11 evenly spaced */
        for (size_t c = 0; c < dc->n_cycles && st == SL_OK; c++) {
            size_t ns = sl_cycle_sample_count(&dc->cycle[c]);
            for (int i = 0; i <= 10 && st == SL_OK; i++)
                st = add_probe(&(*probes)[c], &(*n)[c],
                               (sl_probe_t){.by_index = 1, .k = (size_t)llround((double)i * (double)(ns - 1) / 10.0)});
        }
        return st == SL_OK ? SL_OK : sl_diag_set(diag, st, path, 0, "out of memory");
    }
    FILE *f = fopen(path, "r");
    if (!f)
        return SL_OK; /* the check says why */
    char line[1024];
    while (st == SL_OK && fgets(line, sizeof line, f)) {
        char *fld[6];
        double t;
        if (strncmp(line, "at,", 3) != 0 || parse_line(line, fld, 6) != 6 || !number(fld[3], &t))
            continue;
        size_t c = cycle_index(dc, fld[1]);
        if (c != (size_t)-1)
            st = add_probe(&(*probes)[c], &(*n)[c], (sl_probe_t){.t = t});
    }
    fclose(f);
    return st == SL_OK ? SL_OK : sl_diag_set(diag, st, path, 0, "out of memory");
}

void sl_refcase_probes_free(size_t n_cycles, sl_probe_t **probes, size_t *n)
{
    for (size_t c = 0; probes && c < n_cycles; c++)
        free(probes[c]);
    free(probes);
    free(n);
}

static const sl_sizing_t *find_sizing(const sl_refcase_t *rc, const char *name)
{
    for (size_t k = 0; k < rc->n_sizing; k++)
        if (strcmp(rc->sizing[k].bearing->name, name) == 0)
            return &rc->sizing[k];
    return NULL;
}

/* a roller <raceway>'s required case depth (roller_pass.h: the raceway_case_depth check's value, m),
 * NAN when not made */
static double roller_case_depth(const sl_sizing_t *s)
{
    for (size_t k = 0; s->roller && k < s->n_checks; k++)
        if (strcmp(s->check[k].id, SL_CHECK_RACEWAY_CASE_DEPTH) == 0 && !s->check[k].not_verified)
            return s->check[k].value;
    return NAN;
}

static int sizing_value(const sl_sizing_t *s, const char *quantity, double *v)
{
    if (strcmp(quantity, "static_safety") == 0) *v = s->static_safety;
    else if (strcmp(quantity, "Lnmh") == 0) *v = s->lnm_hours;
    else if (strcmp(quantity, "equivalent_load") == 0) *v = s->equivalent_load;
    else if (strcmp(quantity, "pass") == 0) *v = s->pass;
    else if (strcmp(quantity, "raceway_safety") == 0) *v = sl_sizing_verdict_static_safety(s); /* the distribution's */
    else if (strcmp(quantity, "raceway_case_depth") == 0) *v = roller_case_depth(s);
    else return 0;
    return 1;
}

static const char *chosen_name(const sl_refcase_t *rc)
{
    return rc->chosen >= 0 ? rc->sizing[rc->chosen].bearing->name : "none";
}

/* the sizing lines of an expected file; returns -1 for a bad line, 1 for a drift, 0 ok */
static int check_sizing_line(const sl_refcase_t *rc, char **fld, double value, double tol,
                             const char *path, long lineno, FILE *report, sl_diag_t *diag)
{
    if (strcmp(fld[0], "chosen") == 0) {
        if (strcmp(fld[1], chosen_name(rc)) == 0)
            return 0;
        fprintf(report, "%s:%ld: drift: the chosen bearing was %s, now %s\n", path, lineno, fld[1], chosen_name(rc));
        return 1;
    }
    const sl_sizing_t *s = find_sizing(rc, fld[1]);
    double v;
    if (!s || !sizing_value(s, fld[2], &v)) {
        sl_diag_set(diag, SL_EINVAL, path, lineno, "expected results: no bearing '%s' or no figure '%s'", fld[1], fld[2]);
        return -1;
    }
    if (fabs(v - value) <= tol || (isinf(v) && isinf(value)))
        return 0;
    fprintf(report, "%s:%ld: drift: bearing %s %s: expected %.17g, got %.17g (tolerance %.3g)\n", path,
            lineno, fld[1], fld[2], value, v, tol);
    return 1;
}

int sl_refcase_check(const sl_refcase_t *rc, const char *path, FILE *report, size_t *n_compared,
                     size_t *n_drifted, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = rc->dutycycle;
    FILE *f = fopen(path, "r");
    if (!f && errno == ENOENT)
        return sl_diag_set(diag, SL_EIO, path, 0, "no expected results for %s; `slewlife check --update %s` "
                           "writes them from this version (they then catch drift, not error)", dc->path, dc->path);
    if (!f)
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot open the expected results: %s", strerror(errno));
    char line[1024];
    long lineno = 0;
    int st = SL_OK;
    size_t drift = 0;
    *n_compared = 0;
    *n_drifted = 0;
    while (st == SL_OK && fgets(line, sizeof line, f)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n' || line[0] == '\r')
            continue;
        if (lineno > 1 && strncmp(line, "kind,", 5) == 0)
            continue;
        char *fld[6];
        double t, value, tol;
        if (parse_line(line, fld, 6) != 6 || !number(fld[3], &t) || !number(fld[4], &value) ||
            !number(fld[5], &tol) || tol < 0.0) {
            st = sl_diag_set(diag, SL_EINVAL, path, lineno,
                             "expected results: need kind,cycle,signal,t,value,tolerance with numbers");
            break;
        }
        if (strcmp(fld[0], "sizing") == 0 || strcmp(fld[0], "chosen") == 0) {
            int r = check_sizing_line(rc, fld, value, tol, path, lineno, report, diag);
            if (r < 0) {
                st = SL_EINVAL;
                break;
            }
            drift += (size_t)r;
            (*n_compared)++;
            continue;
        }
        size_t c = cycle_index(dc, fld[1]);
        if (c == (size_t)-1) {
            st = sl_diag_set(diag, SL_EINVAL, path, lineno, "expected results: no cycle '%s' in the case", fld[1]);
            break;
        }
        const sl_cycle_result_t *h = &rc->cycle[c];
        long sig = sl_signals_find(h->n_joints, fld[2]);
        if (sig < 0) {
            st = sl_diag_set(diag, SL_EINVAL, path, lineno, "expected results: unknown signal '%s'", fld[2]);
            break;
        }
        double t_k, v_k;
        double step = h->n > 1 ? (h->peak[0].max - h->peak[0].min) / (double)(h->n - 1) : 1.0;
        if (strcmp(fld[0], "at") == 0) {
            const sl_probe_t *p = find_probe(h, 0, t, 0);
            if (!p) {
                st = sl_diag_set(diag, SL_EINTERNAL, path, lineno, "internal error: the sample at t = %g s was "
                                 "not kept by the analysis", t);
                break;
            }
            t_k = p->found_t;
            v_k = p->value[sig];
            if (fabs(t_k - t) > 1e-9 * (1.0 + fabs(t))) {
                st = sl_diag_set(diag, SL_EINVAL, path, lineno, "expected results: no sample at t = %g s", t);
                break;
            }
        } else if (strcmp(fld[0], "min") == 0 || strcmp(fld[0], "max") == 0) {
            const sl_peak_t *pk = &h->peak[sig];
            int is_max = fld[0][1] == 'a';
            t_k = is_max ? pk->t_max : pk->t_min;
            v_k = is_max ? pk->max : pk->min;
            if (fabs(t_k - t) > 0.5 * step) {
                fprintf(report, "%s:%ld: drift: %s %s of %s moved from t = %.6g s to %.6g s\n", path,
                        lineno, fld[1], fld[0], fld[2], t, t_k);
                drift++;
            }
        } else {
            st = sl_diag_set(diag, SL_EINVAL, path, lineno, "expected results: kind '%s' is not at, min or max", fld[0]);
            break;
        }
        (*n_compared)++;
        if (!(fabs(v_k - value) <= tol)) {
            fprintf(report, "%s:%ld: drift: %s %s of %s at t = %.6g s: expected %.17g, got %.17g "
                    "(difference %.3g, tolerance %.3g)\n", path, lineno, fld[1], fld[0], fld[2],
                    t_k, value, v_k, fabs(v_k - value), tol);
            drift++;
        }
    }
    fclose(f);
    if (st == SL_OK && *n_compared == 0)
        st = sl_diag_set(diag, SL_EINVAL, path, 0, "expected results: the file compares nothing");
    if (st != SL_OK)
        return st;
    *n_drifted = drift;
    return drift ? SL_ECHECK : SL_OK;
}

/* the lines of one signal (index sig of the table) of one cycle */
static void write_signal(FILE *f, const char *cycle, const char *name, const sl_cycle_result_t *h, size_t sig)
{
    const sl_peak_t *pk = &h->peak[sig];
    double peak = fmax(0.0, fmax(fabs(pk->min), fabs(pk->max)));
    double tol = fmax(1e-6 * peak, 1e-9);
    for (int i = 0; i <= 10; i++) {
        size_t k = (size_t)llround((double)i * (double)(h->n - 1) / 10.0);
        const sl_probe_t *p = find_probe(h, 1, 0.0, k);
        if (p)
            fprintf(f, "at,%s,%s,%.17g,%.17g,%.3g\n", cycle, name, p->found_t, p->value[sig], tol);
    }
    fprintf(f, "min,%s,%s,%.17g,%.17g,%.3g\n", cycle, name, pk->t_min, pk->min, tol);
    fprintf(f, "max,%s,%s,%.17g,%.17g,%.3g\n", cycle, name, pk->t_max, pk->max, tol);
}

int sl_refcase_write(const sl_refcase_t *rc, const char *path, const char *version, sl_diag_t *diag)
{
    const sl_dutycycle_t *dc = rc->dutycycle;
    sl_outset_t *set = sl_outset_new(diag);
    if (!set)
        return diag->status;
    sl_output_t out;
    /* the case, its catalogue and its measured histories (a catalogue named CASE.expected was
     * overwritten, exit 0) */
    int st = sl_run_protect_inputs(set, dc->path, dc, diag);
    if (st == SL_OK)
        st = sl_output_open(&out, set, path, diag);
    if (st != SL_OK) {
        sl_outset_free(set);
        return st;
    }
    FILE *f = out.fp;
    fprintf(f, "# expected results of %s, written by slewlife %s (slewlife check --update)\n", dc->path, version);
    fprintf(f, "# at: value at sample time t; min/max: extreme value and the time it is reached;\n");
    fprintf(f, "# tolerance absolute in SI units (N, N m): 1e-6 of the signal's largest magnitude\n");
    fprintf(f, "kind,cycle,signal,t,value,tolerance\n");
    for (size_t c = 0; c < dc->n_cycles; c++) {
        const sl_cycle_result_t *h = &rc->cycle[c];
        for (size_t s = sl_signals_first_load(h->n_joints); s < h->n_signals; s++) {
            char name[32];
            sl_signal_name(sl_signals_at(h->n_joints, s), name, sizeof name);
            if (dc->measured && dc->measured[c].present && !sl_measured_has_signal(&dc->measured[c], name))
                continue; /* not measured (FW, joint forces not in the file): nothing to expect */
            write_signal(f, dc->cycle[c].name, name, h, s);
        }
    }
    static const char *const figures[] = {"static_safety", "Lnmh", "equivalent_load", "pass"};
    for (size_t k = 0; k < rc->n_sizing; k++)
        for (size_t q = 0; q < 4; q++) {
            double v;
            sizing_value(&rc->sizing[k], figures[q], &v);
            fprintf(f, "sizing,%s,%s,0,%.17g,%.3g\n", rc->sizing[k].bearing->name, figures[q], v,
                    isfinite(v) ? fmax(1e-6 * fabs(v), 1e-12) : 0.0);
        }
    for (size_t k = 0; k < rc->n_sizing; k++) { /* a roller <raceway>'s verdict safety (roller_pass.h) */
        double v = sl_sizing_verdict_static_safety(&rc->sizing[k]);
        if (rc->sizing[k].roller && isfinite(v))
            fprintf(f, "sizing,%s,raceway_safety,0,%.17g,%.3g\n", rc->sizing[k].bearing->name, v,
                    fmax(1e-6 * fabs(v), 1e-12));
    }
    for (size_t k = 0; k < rc->n_sizing; k++) { /* and its required case depth where the check is made */
        double v = roller_case_depth(&rc->sizing[k]);
        if (isfinite(v))
            fprintf(f, "sizing,%s,raceway_case_depth,0,%.17g,%.3g\n", rc->sizing[k].bearing->name, v,
                    fmax(1e-6 * fabs(v), 1e-12));
    }
    if (rc->n_sizing)
        fprintf(f, "chosen,%s,bearing,0,0,0\n", chosen_name(rc));
    st = sl_output_commit(&out, diag);
    if (st == SL_OK)
        st = sl_outset_publish(set, diag);
    sl_outset_free(set);
    return st;
}
