/* main.c — the slewlife command line (DESIGN.md, "The command line").
 *
 *   slewlife run [CASE.xml ...] [-o REPORT.pdf] [--json RESULTS.json]
 *   slewlife loads CASE.xml [-o LOADS.csv] [--cycle NAME]
 *   slewlife rainflow SERIES.csv [--column NAME] [--gate H] [--residue POLICY] [-o CYCLES.csv]
 *   slewlife check [CASE.xml ...] [--update]
 *   slewlife validate CASE.xml
 *   slewlife --help | --version
 *
 * Only this file prints.  Diagnostics go to stderr as "slewlife: FILE:LINE: error: ...";
 * exit status 0 ok, 1 a check failed, 2 bad input or usage, 3 a file cannot be read or
 * written, 4 internal error.
 */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cairo.h>
#include <libxml/xmlversion.h>
#include <pango/pango.h>

#include "cli.h"
#include "dutycycle.h"
#include "output.h"
#include "refcase.h"
#include "report.h"
#include "results.h"
#include "ringload.h"
#include "sizing.h"

#ifndef SLEWLIFE_VERSION
#define SLEWLIFE_VERSION "0.0.0"
#endif

#define CASES_DIR "cases"
#define MAX_CASES 256

static const char usage_text[] =
    "usage: slewlife COMMAND [ARGS]\n"
    "\n"
    "Sizes the slewing bearing of a hydraulic excavator from its duty cycle.\n"
    "\n"
    "commands:\n"
    "  run [CASE.xml ...] [-o REPORT.pdf] [--json RESULTS.json]\n"
    "        the whole pipeline; writes the PDF report, the JSON results and the CSVs beside\n"
    "        it (default reports/CASE.pdf); without CASE, every case in cases/\n"
    "  loads CASE.xml [-o LOADS.csv] [--cycle NAME]\n"
    "        the ring-load history of one cycle as CSV (default: the first cycle, stdout)\n"
    "  rainflow SERIES.csv [--column NAME] [--gate H] [--residue half|discard|full|repeat]\n"
    "           [--method three-point|four-point] [-o CYCLES.csv]\n"
    "        rainflow-count one signal (ASTM E1049-85)\n"
    "  check [CASE.xml ...] [--update]\n"
    "        recompute reference cases and compare with CASE.expected (default: cases/*.xml);\n"
    "        --update rewrites the expected files instead\n"
    "  validate CASE.xml\n"
    "        schema and sanity check only\n"
    "  --help, --version\n"
    "\n"
    "exit status: 0 ok, 1 a check failed, 2 bad input or usage, 3 file error, 4 internal error\n";

void cli_error(const sl_diag_t *d)
{
    if (d->file[0] && d->line > 0)
        fprintf(stderr, "slewlife: %s:%ld: error: %s\n", d->file, d->line, d->message);
    else if (d->file[0])
        fprintf(stderr, "slewlife: %s: error: %s\n", d->file, d->message);
    else
        fprintf(stderr, "slewlife: error: %s\n", d->message);
}

int cli_usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "slewlife: error: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\n(slewlife --help lists the commands)\n");
    return 2;
}

static void print_warnings(const sl_dutycycle_t *dc)
{
    for (size_t w = 0; w < dc->n_warnings; w++)
        fprintf(stderr, "slewlife: %s: warning: %s\n", dc->path, dc->warning[w]);
}

/* ---- loads ------------------------------------------------------------------------------ */

typedef struct {
    FILE *fp;
    size_t n_joints;
} csv_sink_t;

static int csv_row(void *ctx, const sl_ringload_sample_t *s)
{
    csv_sink_t *c = ctx;
    FILE *f = c->fp;
    fprintf(f, "%.17g", s->info.t);
    for (size_t j = 0; j < c->n_joints; j++) fprintf(f, ",%.17g", s->q[j]);
    for (size_t j = 0; j < c->n_joints; j++) fprintf(f, ",%.17g", s->qd[j]);
    for (size_t j = 0; j < c->n_joints; j++) fprintf(f, ",%.17g", s->qdd[j]);
    fprintf(f, ",%.17g", s->info.fw);
    for (int r = 0; r < 5; r++) fprintf(f, ",%.17g", s->lambda[r]);
    fprintf(f, ",%.17g,%.17g,%.17g\n", s->fa, s->fr, s->m);
    return ferror(f) ? SL_EIO : SL_OK;
}

static void csv_header(FILE *f, size_t n)
{
    fprintf(f, "t");
    for (size_t j = 1; j <= n; j++) fprintf(f, ",q%zu", j);
    for (size_t j = 1; j <= n; j++) fprintf(f, ",qd%zu", j);
    for (size_t j = 1; j <= n; j++) fprintf(f, ",qdd%zu", j);
    fprintf(f, ",FW,lambda1,lambda2,lambda3,lambda4,lambda5,Fa,Fr,M\n");
}

/* Stream the loads CSV of one cycle into f (memory does not grow with the samples). */
static int write_loads(const sl_dutycycle_t *dc, size_t c, FILE *f, sl_diag_t *diag)
{
    sl_ringload_t *w = sl_ringload_new(&dc->machine, diag);
    if (!w)
        return diag->status;
    csv_header(f, dc->machine.n_bodies);
    csv_sink_t sink = {.fp = f, .n_joints = dc->machine.n_bodies};
    int st = sl_ringload_run(w, &dc->cycle[c], csv_row, &sink, diag);
    sl_ringload_free(w);
    if (st == SL_EIO && diag->message[0] == '\0')
        sl_diag_set(diag, SL_EIO, NULL, 0, "write error on the loads CSV");
    return st;
}

static int write_loads_file(const sl_dutycycle_t *dc, size_t c, const char *path, sl_diag_t *diag)
{
    sl_output_t out;
    const char *inputs[] = {dc->path};
    int st = sl_output_open(&out, path, inputs, 1, diag);
    if (st != SL_OK)
        return st;
    st = write_loads(dc, c, out.fp, diag);
    if (st != SL_OK) {
        sl_output_abort(&out);
        if (st == SL_EIO)
            sl_diag_set(diag, SL_EIO, path, 0, "write error");
        return st;
    }
    return sl_output_commit(&out, diag);
}

static int cmd_loads(int argc, char **argv)
{
    const char *input = NULL, *output = NULL, *cycle_name = NULL;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) output = argv[++i];
        else if (strcmp(argv[i], "--cycle") == 0 && i + 1 < argc) cycle_name = argv[++i];
        else if (argv[i][0] == '-') return cli_usage_error("loads: unknown option '%s'", argv[i]);
        else if (!input) input = argv[i];
        else return cli_usage_error("loads: one CASE.xml only, got also '%s'", argv[i]);
    }
    if (!input)
        return cli_usage_error("%s", "loads: CASE.xml is missing");
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    int st = sl_dutycycle_load(input, &dc, &diag);
    if (st != SL_OK) {
        cli_error(&diag);
        return sl_status_exit_code(st);
    }
    print_warnings(&dc);
    size_t c = 0;
    if (cycle_name) {
        for (c = 0; c < dc.n_cycles && strcmp(dc.cycle[c].name, cycle_name) != 0; c++)
            ;
        if (c == dc.n_cycles) {
            fprintf(stderr, "slewlife: %s: error: --cycle: no cycle named '%s'; the cycles are:", input, cycle_name);
            for (size_t k = 0; k < dc.n_cycles; k++) fprintf(stderr, " %s", dc.cycle[k].name);
            fprintf(stderr, "\n");
            sl_dutycycle_clear(&dc);
            return 2;
        }
    }
    st = output ? write_loads_file(&dc, c, output, &diag) : write_loads(&dc, c, stdout, &diag);
    if (st == SL_OK && !output && fflush(stdout) != 0)
        st = sl_diag_set(&diag, SL_EIO, "stdout", 0, "write error");
    if (st != SL_OK)
        cli_error(&diag);
    sl_dutycycle_clear(&dc);
    return sl_status_exit_code(st);
}

/* ---- validate --------------------------------------------------------------------------- */

static int cmd_validate(int argc, char **argv)
{
    if (argc != 1 || argv[0][0] == '-')
        return cli_usage_error("%s", "validate: exactly one CASE.xml is needed");
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    int st = sl_dutycycle_load(argv[0], &dc, &diag);
    if (st != SL_OK) {
        cli_error(&diag);
        return sl_status_exit_code(st);
    }
    print_warnings(&dc);
    size_t samples = 0;
    for (size_t c = 0; c < dc.n_cycles; c++)
        samples += sl_cycle_sample_count(&dc.cycle[c]);
    printf("%s: valid: %zu bodies, %zu cycles, %zu samples\n", argv[0], dc.machine.n_bodies,
           dc.n_cycles, samples);
    sl_dutycycle_clear(&dc);
    return 0;
}

/* ---- cases ------------------------------------------------------------------------------ */

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every .xml file in cases/, sorted; returns the count (paths malloc'ed into list). */
static size_t list_cases(char **list, size_t max)
{
    DIR *dir = opendir(CASES_DIR);
    size_t n = 0;
    if (!dir)
        return 0;
    struct dirent *e;
    while ((e = readdir(dir)) && n < max) {
        size_t len = strlen(e->d_name);
        if (len > 4 && strcmp(e->d_name + len - 4, ".xml") == 0) {
            list[n] = malloc(len + sizeof CASES_DIR + 1);
            if (!list[n]) break;
            sprintf(list[n++], "%s/%s", CASES_DIR, e->d_name);
        }
    }
    closedir(dir);
    qsort(list, n, sizeof *list, compare_names);
    return n;
}

/* Load a case and compute the ring-load history of every cycle. */
static int load_case(const char *path, sl_dutycycle_t *dc, sl_ringload_history_t ***hist, sl_diag_t *diag)
{
    int st = sl_dutycycle_load(path, dc, diag);
    if (st != SL_OK)
        return st;
    *hist = calloc(dc->n_cycles, sizeof **hist);
    if (!*hist)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    for (size_t c = 0; c < dc->n_cycles; c++) {
        (*hist)[c] = sl_ringload_history_compute(&dc->machine, &dc->cycle[c], diag);
        if (!(*hist)[c])
            return diag->status ? (int)diag->status : SL_EINTERNAL;
    }
    return SL_OK;
}

static void free_case(sl_dutycycle_t *dc, sl_ringload_history_t **hist)
{
    if (hist)
        for (size_t c = 0; c < dc->n_cycles; c++)
            sl_ringload_history_free(hist[c]);
    free(hist);
    sl_dutycycle_clear(dc);
}

/* Every candidate bearing through the checks; *sizing NULL when there is none. */
static int size_bearings(const sl_dutycycle_t *dc, sl_ringload_history_t **hist, sl_sizing_t **sizing,
                         int *chosen, sl_diag_t *diag)
{
    *sizing = NULL;
    *chosen = -1;
    if (dc->n_bearings == 0)
        return SL_OK;
    *sizing = calloc(dc->n_bearings, sizeof **sizing);
    if (!*sizing)
        return sl_diag_set(diag, SL_ENOMEM, dc->path, 0, "out of memory");
    for (size_t b = 0; b < dc->n_bearings; b++) {
        int st = sl_sizing_evaluate(dc, (const sl_ringload_history_t *const *)hist, &dc->bearing[b],
                                    &(*sizing)[b], diag);
        if (st != SL_OK)
            return st;
    }
    *chosen = sl_sizing_choose(*sizing, dc->n_bearings);
    return SL_OK;
}

static void free_sizing(sl_sizing_t *sizing, size_t n)
{
    for (size_t b = 0; sizing && b < n; b++)
        sl_sizing_clear(&sizing[b]);
    free(sizing);
}

static int check_one(const char *path, int update)
{
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    sl_ringload_history_t **hist = NULL;
    char expected[4096];
    sl_refcase_expected_path(path, expected, sizeof expected);
    int st = load_case(path, &dc, &hist, &diag);
    size_t compared = 0;
    sl_sizing_t *sizing = NULL;
    int chosen = -1;
    if (st == SL_OK)
        st = size_bearings(&dc, hist, &sizing, &chosen, &diag);
    sl_refcase_t rc = {.dutycycle = &dc, .history = (const sl_ringload_history_t *const *)hist,
                       .sizing = sizing, .n_sizing = sizing ? dc.n_bearings : 0, .chosen = chosen};
    if (st == SL_OK && update)
        st = sl_refcase_write(&rc, expected, SLEWLIFE_VERSION, &diag);
    else if (st == SL_OK)
        st = sl_refcase_check(&rc, expected, stderr, &compared, &diag);
    if (st == SL_OK && update)
        printf("%s: expected results written to %s\n", path, expected);
    else if (st == SL_OK)
        printf("%s: ok (%zu values within tolerance)\n", path, compared);
    else if (st == SL_ECHECK)
        printf("%s: DRIFT (see above)\n", path);
    else
        cli_error(&diag);
    free_sizing(sizing, dc.n_bearings);
    free_case(&dc, hist);
    return st;
}

static int cmd_check(int argc, char **argv)
{
    char *cases[MAX_CASES];
    size_t n = 0;
    int update = 0, owned = 0;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--update") == 0) update = 1;
        else if (argv[i][0] == '-') return cli_usage_error("check: unknown option '%s'", argv[i]);
        else if (n < MAX_CASES) cases[n++] = argv[i];
    }
    if (n == 0) {
        n = list_cases(cases, MAX_CASES);
        owned = 1;
        if (n == 0)
            return cli_usage_error("%s", "check: no CASE.xml given and no cases/*.xml here");
    }
    int worst = SL_OK;
    for (size_t i = 0; i < n; i++) {
        int st = check_one(cases[i], update);
        if (sl_status_exit_code(st) > sl_status_exit_code(worst))
            worst = st;
    }
    if (owned)
        for (size_t i = 0; i < n; i++) free(cases[i]);
    return sl_status_exit_code(worst);
}

/* ---- run -------------------------------------------------------------------------------- */

static void base_name(const char *path, char *out, size_t size)
{
    const char *slash = strrchr(path, '/');
    const char *b = slash ? slash + 1 : path;
    size_t n = strlen(b);
    if (n > 4 && strcmp(b + n - 4, ".xml") == 0)
        n -= 4;
    snprintf(out, size, "%.*s", (int)n, b);
}

static int write_drives_file(const sl_dutycycle_t *dc, const sl_ringload_history_t *h,
                             const char *path, sl_diag_t *diag)
{
    sl_output_t out;
    const char *inputs[] = {dc->path};
    int st = sl_output_open(&out, path, inputs, 1, diag);
    if (st != SL_OK)
        return st;
    fprintf(out.fp, "t");
    for (size_t j = 1; j <= h->n_joints; j++) fprintf(out.fp, ",Q%zu", j);
    fprintf(out.fp, "\n");
    for (size_t k = 0; k < h->n; k++) {
        fprintf(out.fp, "%.17g", h->t[k]);
        for (size_t j = 0; j < h->n_joints; j++) fprintf(out.fp, ",%.17g", h->joint_force[j * h->n + k]);
        fprintf(out.fp, "\n");
    }
    return sl_output_commit(&out, diag);
}

static int run_one(const char *input, const char *pdf_path, const char *json_path)
{
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    sl_ringload_history_t **hist = NULL;
    char base[4096], pdf[4200], json[4200], csv[4200], name[256];
    base_name(input, name, sizeof name);
    if (pdf_path) {
        size_t n = strlen(pdf_path);
        snprintf(base, sizeof base, "%.*s", (int)(n > 4 && strcmp(pdf_path + n - 4, ".pdf") == 0 ? n - 4 : n), pdf_path);
    } else {
        mkdir("reports", 0755);
        snprintf(base, sizeof base, "reports/%s", name);
    }
    snprintf(pdf, sizeof pdf, "%s.pdf", base);
    snprintf(json, sizeof json, "%s", json_path ? json_path : "");
    if (!json_path)
        snprintf(json, sizeof json, "%s.json", base);
    int st = load_case(input, &dc, &hist, &diag);
    sl_sizing_t *sizing = NULL;
    int chosen = -1;
    if (st == SL_OK)
        st = size_bearings(&dc, hist, &sizing, &chosen, &diag);
    sl_structure_t structure;
    int has_structure = st == SL_OK && dc.n_details > 0;
    if (has_structure)
        st = sl_sizing_structure(&dc, (const sl_ringload_history_t *const *)hist, &structure, &diag);
    if (st == SL_OK) {
        print_warnings(&dc);
        sl_report_t rep = {.dutycycle = &dc, .history = (const sl_ringload_history_t *const *)hist,
                           .input_name = input, .version = SLEWLIFE_VERSION, .date = sl_report_date(),
                           .sizing = sizing, .n_sizing = sizing ? dc.n_bearings : 0, .chosen = chosen,
                           .structure = has_structure ? &structure : NULL};
        for (size_t c = 0; c < dc.n_cycles && st == SL_OK; c++) {
            if (dc.n_cycles == 1)
                snprintf(csv, sizeof csv, "%s-loads.csv", base);
            else
                snprintf(csv, sizeof csv, "%s-%s-loads.csv", base, dc.cycle[c].name);
            st = write_loads_file(&dc, c, csv, &diag);
            if (st == SL_OK) {
                if (dc.n_cycles == 1)
                    snprintf(csv, sizeof csv, "%s-drives.csv", base);
                else
                    snprintf(csv, sizeof csv, "%s-%s-drives.csv", base, dc.cycle[c].name);
                st = write_drives_file(&dc, hist[c], csv, &diag);
            }
        }
        if (st == SL_OK)
            st = sl_results_write_json(&rep, json, &diag);
        if (st == SL_OK)
            st = sl_results_write_tables(&rep, base, &diag);
        if (st == SL_OK)
            st = sl_report_write(&rep, pdf, &diag);
    }
    if (st == SL_OK) {
        printf("%s: report %s, results %s\n", input, pdf, json);
        if (sizing && chosen >= 0)
            printf("%s: bearing %s passes every check (%s)\n", input, dc.bearing[chosen].name,
                   sizing[chosen].ratings.from_geometry ? "pre-sizing: ratings from geometry" : "maker's ratings");
        else if (sizing) {
            printf("%s: no candidate bearing passes every check\n", input);
            st = SL_ECHECK;
        }
        for (size_t d = 0; has_structure && d < structure.n_checks; d++)
            if (!structure.check[d].pass) {
                printf("%s: %s: %.3g over the target life exceeds 1\n", input, structure.check[d].name,
                       structure.check[d].value);
                st = SL_ECHECK;
            }
    } else {
        cli_error(&diag);
    }
    free_sizing(sizing, dc.n_bearings);
    free_case(&dc, hist);
    return st;
}

static int cmd_run(int argc, char **argv)
{
    char *cases[MAX_CASES];
    size_t n = 0;
    int owned = 0;
    const char *pdf = NULL, *json = NULL;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc) pdf = argv[++i];
        else if (strcmp(argv[i], "--json") == 0 && i + 1 < argc) json = argv[++i];
        else if (argv[i][0] == '-') return cli_usage_error("run: unknown option or missing value '%s'", argv[i]);
        else if (n < MAX_CASES) cases[n++] = argv[i];
    }
    if (n == 0) {
        n = list_cases(cases, MAX_CASES);
        owned = 1;
        if (n == 0)
            return cli_usage_error("%s", "run: no CASE.xml given and no cases/*.xml here");
    }
    if (n > 1 && (pdf || json)) {
        if (owned) for (size_t i = 0; i < n; i++) free(cases[i]);
        return cli_usage_error("%s", "run: -o and --json name the outputs of one case only");
    }
    int worst = SL_OK;
    for (size_t i = 0; i < n; i++) {
        int st = run_one(cases[i], pdf, json);
        if (sl_status_exit_code(st) > sl_status_exit_code(worst))
            worst = st;
    }
    if (owned)
        for (size_t i = 0; i < n; i++) free(cases[i]);
    return sl_status_exit_code(worst);
}

/* ---- main ------------------------------------------------------------------------------- */

int main(int argc, char **argv)
{
    if (argc < 2)
        return cli_usage_error("%s", "a command is needed");
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0) {
        fputs(usage_text, stdout);
        return 0;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("slewlife %s (libxml2 %s, cairo %s, pango %s)\n", SLEWLIFE_VERSION, LIBXML_DOTTED_VERSION,
               cairo_version_string(), pango_version_string());
        return 0;
    }
    if (strcmp(cmd, "run") == 0) return cmd_run(argc - 2, argv + 2);
    if (strcmp(cmd, "loads") == 0) return cmd_loads(argc - 2, argv + 2);
    if (strcmp(cmd, "rainflow") == 0) return cli_rainflow(argc - 2, argv + 2);
    if (strcmp(cmd, "check") == 0) return cmd_check(argc - 2, argv + 2);
    if (strcmp(cmd, "validate") == 0) return cmd_validate(argc - 2, argv + 2);
    return cli_usage_error("unknown command '%s'", cmd);
}
