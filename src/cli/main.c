/* SPDX-License-Identifier: Apache-2.0 */
/* main.c — the slewlife command line: run, loads, check, validate (rainflow in
 * cli_rainflow.c); the manual page slewlife.1 beside this file is generated from slewlife.1.md
 * and the option tables (cli_command_t) by manpages.py.
 *
 *   slewlife run [OPTIONS] [CASE.xml ...]      slewlife loads [OPTIONS] CASE.xml
 *   slewlife rainflow [OPTIONS] SERIES.csv     slewlife check [--update] [CASE.xml ...]
 *   slewlife validate CASE.xml                 slewlife [COMMAND] --help | --version
 *   slewlife merge STATE... -o REPORT.pdf      (cli_merge.c)
 *
 * Options are parsed by getopt_long (GNU conventions: --opt=value or --opt value, options
 * before or after the operands, -- ends the options, - as a file means standard output for
 * -o and --json).  Only the command line prints.  Diagnostics go to stderr as
 * "slewlife: FILE:LINE: error: ..."; exit status 0 ok, 1 a check failed, 2 bad input or
 * usage, 3 a file cannot be read or written, 4 internal error.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cairo.h>
#include <libxml/xmlversion.h>
#include <pango/pango.h>

#include "cli.h"
#include "progress.h"
#include "dutycycle.h"
#include "output.h"
#include "refcase.h"
#include "report.h"
#include "results.h"
#include "ringload.h"
#include "run_outputs.h"
#include "sizing.h"

#ifndef SLEWLIFE_VERSION
#define SLEWLIFE_VERSION "0.0.0"
#endif

#define CASES_DIR "cases"

static const char usage_head[] =
    "usage: slewlife COMMAND [OPTIONS] [ARGS]\n"
    "\n"
    "Sizes the slewing bearing of a hydraulic excavator from its duty cycle.\n"
    "\n"
    "commands (slewlife COMMAND --help shows one):\n";

static const char usage_tail[] =
    "\n"
    "options of every command: -h, --help   -q, --quiet   -v, --verbose\n"
    "  --help, --version (alone)\n"
    "\n";

/* the options of slewlife run: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t run_options[] = {
    {'o', 'o', "output", "REPORT.pdf", "the report (one case only); a missing folder is created;\n"
                                       "- or a device writes the PDF alone there (no CSVs)"},
    {'j', 0, "json", "RESULTS.json", "the JSON results (one case only; - for stdout)"},
    {'F', 0, "full-csv", NULL, "the full-rate loads and drives CSVs of every cycle, also of\n"
                               "cycles over 1000000 samples (without it those have none)"},
    {CLI_OPT_STATE, 0, "state", "FILE", "also write the analysis state (for slewlife merge)"},
    {CLI_OPT_PIECE, 0, "piece", "I/N", "only piece I of N of every cycle's samples: the state alone"},
    {CLI_OPT_CYCLE, 0, "cycle", "NAME", "only this cycle (repeatable): the state alone"},
    {CLI_OPT_MACHINE, 0, "machine", "NAME", "the machine whose history it is (a fleet's states differ)"},
    {CLI_OPT_HOURS, 0, "hours", "H", "the operating hours this state stands for (a fleet's shares;\n"
                                     "the pieces of one machine add theirs: give each its part)"},
    {0, 0, NULL, NULL, NULL}};

static const cli_command_t run_command = {
    "run", "[OPTIONS] [CASE.xml ...]",
    "  The whole pipeline for each case (without one: every cases/*.xml): the PDF report, the\n"
    "  JSON results and the CSVs beside the report (BASE-*.csv), all published together or\n"
    "  not at all.  Default report: reports/CASE.pdf.\n",
    run_options, 28, 1};

/* the options of slewlife loads: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t loads_options[] = {
    {'o', 'o', "output", "LOADS.csv", "the CSV (default and -: stdout)"},
    {'c', 0, "cycle", "NAME", "the cycle (default: the first)"},
    {0, 0, NULL, NULL, NULL}};

static const cli_command_t loads_command = {
    "loads", "[OPTIONS] CASE.xml",
    "  The ring-load history of one cycle as CSV, one row per sample, SI units.\n",
    loads_options, 28, 0};

/* the options of slewlife check: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t check_options[] = {
    {'u', 0, "update", NULL, "rewrite the expected files instead (they catch drift, not error)"},
    {0, 0, NULL, NULL, NULL}};

static const cli_command_t check_command = {
    "check", "[OPTIONS] [CASE.xml ...]",
    "  Recompute reference cases (default: every cases/*.xml) and compare them with\n"
    "  CASE.expected; ends with a summary line.\n",
    check_options, 28, 0};

static const cli_command_t validate_command = {
    "validate", "[OPTIONS] CASE.xml", "  Schema and sanity checks of a case only.\n", NULL, 28, 0};

/* ---- loads ------------------------------------------------------------------------------ */

/* the loads CSV of cycle c into f, the samples streamed from the kernel or the measured file */
static int stream_loads(const sl_dutycycle_t *dc, size_t c, FILE *f, const char *name, sl_diag_t *diag)
{
    sl_run_loads_t *w = sl_run_loads_new(dc, f, NULL, name, diag);
    if (!w)
        return SL_ENOMEM;
    return sl_run_loads_end(w, sl_analysis_stream(dc, c, sl_run_loads_row, w, diag), dc, name, diag);
}

static int write_loads_file(const sl_dutycycle_t *dc, const char *input, size_t c, const char *path,
                            sl_diag_t *diag)
{
    sl_outset_t *set = sl_outset_new(diag);
    if (!set)
        return diag->status;
    sl_output_t out;
    int st = sl_run_protect_inputs(set, input, dc, diag);
    if (st == SL_OK)
        st = sl_output_open(&out, set, path, diag);
    if (st == SL_OK) {
        st = stream_loads(dc, c, out.fp, path, diag);
        if (st == SL_OK)
            st = sl_output_commit(&out, diag);
        else
            sl_output_abort(&out);
    }
    if (st == SL_OK)
        st = sl_outset_publish(set, diag);
    sl_outset_free(set);
    return st;
}

static int cmd_loads(int argc, char **argv)
{
    cli_getopt_t g;
    cli_getopt_init(&g, &loads_command);
    const char *output = NULL, *cycle_name = NULL;
    cli_common_t common = {0, 0};
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'o': output = optarg; break;
        case 'c': cycle_name = optarg; break;
        case 'q': common.quiet = 1; break;
        case 'v': common.verbose = 1; break;
        case 'h': return cli_help(&loads_command);
        default: return cli_option_error("loads", c, argv);
        }
    }
    if (optind >= argc)
        return cli_usage_error("loads", "%s", "loads: CASE.xml is missing");
    if (optind + 1 < argc)
        return cli_usage_error("loads", "loads: one CASE.xml only, got also '%s'", argv[optind + 1]);
    const char *input = argv[optind];
    if (output && strcmp(output, "-") == 0)
        output = NULL; /* - is standard output, the default */
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    int rc = cli_load_case(input, &dc, &diag);
    if (rc)
        return rc;
    size_t k = 0;
    if (cycle_name) {
        for (k = 0; k < dc.n_cycles && strcmp(dc.cycle[k].name, cycle_name) != 0; k++)
            ;
        if (k == dc.n_cycles) {
            fprintf(stderr, "slewlife: %s: error: --cycle: no cycle named '%s'; the cycles are:", input, cycle_name);
            for (size_t n = 0; n < dc.n_cycles; n++) fprintf(stderr, " %s", dc.cycle[n].name);
            fprintf(stderr, "\n");
            sl_dutycycle_clear(&dc);
            return 2;
        }
    }
    if (common.verbose)
        fprintf(stderr, "slewlife: note: %s: cycle '%s', %zu samples\n", input, dc.cycle[k].name,
                sl_cycle_sample_count(&dc.cycle[k]));
    int st = output ? write_loads_file(&dc, input, k, output, &diag) : stream_loads(&dc, k, stdout, "stdout", &diag);
    if (st == SL_OK && !output && fflush(stdout) != 0)
        st = sl_diag_set(&diag, SL_EIO, "stdout", 0, "write error: %s", strerror(errno));
    if (st != SL_OK)
        cli_error(&diag);
    sl_dutycycle_clear(&dc);
    return sl_status_exit_code(st);
}

/* ---- validate --------------------------------------------------------------------------- */

/* the options of a command that takes only the common ones; returns -1 to go on, else the
 * exit status (help, or a bad option) */
static int common_options(const cli_command_t *cmd, int argc, char **argv, cli_common_t *common)
{
    cli_getopt_t g;
    cli_getopt_init(&g, cmd);
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'q': common->quiet = 1; break;
        case 'v': common->verbose = 1; break;
        case 'h': return cli_help(cmd);
        default: return cli_option_error(cmd->name, c, argv);
        }
    }
    return -1;
}

static int cmd_validate(int argc, char **argv)
{
    cli_common_t common = {0, 0};
    int rc = common_options(&validate_command, argc, argv, &common);
    if (rc >= 0)
        return rc;
    if (optind + 1 != argc)
        return cli_usage_error("validate", "%s", "validate: exactly one CASE.xml is needed");
    const char *input = argv[optind];
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    rc = cli_load_case(input, &dc, &diag);
    if (rc)
        return rc;
    size_t samples = 0;
    for (size_t c = 0; c < dc.n_cycles; c++)
        samples += sl_cycle_sample_count(&dc.cycle[c]);
    if (!common.quiet)
        printf("%s: valid: %zu bod%s, %zu cycle%s, %zu sample%s\n", input, dc.machine.n_bodies,
               dc.machine.n_bodies == 1 ? "y" : "ies", dc.n_cycles, dc.n_cycles == 1 ? "" : "s", samples,
               samples == 1 ? "" : "s");
    sl_dutycycle_clear(&dc);
    return 0;
}

/* ---- cases ------------------------------------------------------------------------------ */

/* A list of case paths: the operands, or every .xml of cases/ (then owned). */
typedef struct {
    char **path;
    size_t n;
    int owned;
} case_list_t;

static void case_list_free(case_list_t *l)
{
    for (size_t k = 0; l->owned && k < l->n; k++)
        free(l->path[k]);
    free(l->path);
    memset(l, 0, sizeof *l);
}

static int case_list_add(case_list_t *l, char *path)
{
    char **p = realloc(l->path, (l->n + 1) * sizeof *p);
    if (!p)
        return SL_ENOMEM;
    l->path = p;
    l->path[l->n++] = path;
    return SL_OK;
}

static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Every .xml file in cases/, sorted. */
static int list_cases(case_list_t *l)
{
    l->owned = 1;
    DIR *dir = opendir(CASES_DIR);
    if (!dir)
        return SL_OK;
    struct dirent *e;
    int st = SL_OK;
    while (st == SL_OK && (e = readdir(dir))) {
        size_t len = strlen(e->d_name);
        if (len <= 4 || strcmp(e->d_name + len - 4, ".xml") != 0)
            continue;
        char *path = malloc(len + sizeof CASES_DIR + 1);
        if (!path) {
            st = SL_ENOMEM;
            break;
        }
        snprintf(path, len + sizeof CASES_DIR + 1, "%s/%s", CASES_DIR, e->d_name);
        if ((st = case_list_add(l, path)) != SL_OK)
            free(path);
    }
    closedir(dir);
    if (l->n > 1)
        qsort(l->path, l->n, sizeof *l->path, compare_names);
    return st;
}

/* The operands of run or check (every one kept: none is ever dropped), else every case in
 * cases/.  Returns -1 with at least one case, else the exit status (the list freed). */
static int gather_cases(case_list_t *l, const char *cmd, int argc, char **argv, int first)
{
    memset(l, 0, sizeof *l);
    int st = SL_OK;
    for (int i = first; i < argc && st == SL_OK; i++)
        st = case_list_add(l, argv[i]);
    if (st == SL_OK && l->n == 0)
        st = list_cases(l);
    if (st != SL_OK) {
        case_list_free(l);
        fprintf(stderr, "slewlife: error: out of memory for the list of cases\n");
        return 4;
    }
    if (l->n == 0) {
        case_list_free(l);
        fprintf(stderr, "slewlife: error: %s: no CASE.xml given and no cases/*.xml here\n", cmd);
        return 2;
    }
    return -1;
}

/* Load a case and compute everything for it, keeping the samples that checking (update 0)
 * or writing (update 1) its expected results needs. */
static int compute_case(const char *path, const char *expected, int update, sl_run_t *run, sl_diag_t *diag)
{
    sl_dutycycle_t dc;
    memset(run, 0, sizeof *run);
    int st = sl_dutycycle_load(path, &dc, diag);
    if (st != SL_OK)
        return st;
    sl_probe_t **probes = NULL;
    size_t *n = NULL;
    st = sl_refcase_probes(&dc, expected, update, &probes, &n, diag);
    if (st != SL_OK) {
        sl_refcase_probes_free(dc.n_cycles, probes, n);
        sl_dutycycle_clear(&dc);
        return st;
    }
    sl_run_options_t opt = {.probes = (const sl_probe_t *const *)probes, .n_probes = n};
    size_t n_cycles = dc.n_cycles; /* the run takes dc over; the probes need its cycle count */
    st = sl_run_compute_with(run, &dc, &opt, diag);
    sl_refcase_probes_free(n_cycles, probes, n);
    return st;
}

/* the outcome of check over its cases, for the summary line */
typedef struct {
    size_t cases, ok, drifted, failed, values, drifts;
} check_tally_t;

static int check_one(const char *path, int update, const cli_common_t *common, check_tally_t *tally)
{
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_run_t run;
    char expected[SL_PATH_MAX + 16];
    tally->cases++;
    if (strlen(path) >= SL_PATH_MAX) {
        fprintf(stderr, "slewlife: error: case path of %zu bytes: the limit is %d\n", strlen(path), SL_PATH_MAX - 1);
        tally->failed++;
        return SL_EUSAGE;
    }
    sl_refcase_expected_path(path, expected, sizeof expected);
    int st = compute_case(path, expected, update, &run, &diag);
    size_t compared = 0, drifted = 0;
    sl_refcase_t rc = {.dutycycle = run.dc, .cycle = run.cycle,
                       .sizing = run.sizing, .n_sizing = run.sizing ? run.dc->n_bearings : 0, .chosen = run.chosen};
    if (st == SL_OK && update)
        st = sl_refcase_write(&rc, expected, SLEWLIFE_VERSION, &diag);
    else if (st == SL_OK)
        st = sl_refcase_check(&rc, expected, stderr, &compared, &drifted, &diag);
    tally->values += compared;
    tally->drifts += drifted;
    if (st == SL_OK && update && !common->quiet)
        printf("%s: expected results written to %s\n", path, expected);
    else if (st == SL_OK && !common->quiet)
        printf("%s: ok (%zu value%s within tolerance)\n", path, compared, compared == 1 ? "" : "s");
    else if (st == SL_ECHECK)
        printf("%s: DRIFT: %zu of %zu value%s (see above)\n", path, drifted, compared, compared == 1 ? "" : "s");
    else if (st != SL_OK)
        cli_error(&diag);
    if (st == SL_OK) tally->ok++;
    else if (st == SL_ECHECK) tally->drifted++;
    else tally->failed++;
    sl_run_clear(&run);
    return st;
}

static int cmd_check(int argc, char **argv)
{
    cli_getopt_t g;
    cli_getopt_init(&g, &check_command);
    cli_common_t common = {0, 0};
    int update = 0, c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'u': update = 1; break;
        case 'q': common.quiet = 1; break;
        case 'v': common.verbose = 1; break;
        case 'h': return cli_help(&check_command);
        default: return cli_option_error("check", c, argv);
        }
    }
    case_list_t cases;
    int rc = gather_cases(&cases, "check", argc, argv, optind);
    if (rc >= 0)
        return rc;
    int worst = SL_OK;
    check_tally_t tally = {0, 0, 0, 0, 0, 0};
    for (size_t i = 0; i < cases.n; i++) {
        int st = check_one(cases.path[i], update, &common, &tally);
        if (sl_status_exit_code(st) > sl_status_exit_code(worst))
            worst = st;
    }
    case_list_free(&cases);
    if (update && !common.quiet)
        printf("check: %zu case%s, %zu expected file%s written, %zu failed\n", tally.cases, tally.cases == 1 ? "" : "s",
               tally.ok, tally.ok == 1 ? "" : "s", tally.failed);
    else if (!update)
        printf("check: %zu case%s, %zu ok, %zu drifted (%zu of %zu value%s), %zu failed\n", tally.cases,
               tally.cases == 1 ? "" : "s", tally.ok, tally.drifted, tally.drifts, tally.values,
               tally.values == 1 ? "" : "s", tally.failed);
    return sl_status_exit_code(worst);
}

/* ---- run -------------------------------------------------------------------------------- */

/* What run was asked for: the outputs of one case and the common options. */
typedef struct {
    const char *pdf, *json;   /* -o, --json; NULL for the defaults; "-" standard output */
    cli_common_t common;
    int full_csv;             /* --full-csv */
    cli_state_options_t state;/* --state and what goes with it */
} run_options_t;

/* a progress line on a terminal (never into a file or pipe), for work that takes a while */
static void progress(const run_options_t *o, size_t samples, const char *input, const char *what)
{
    if (o->common.quiet || samples < 1000000 || !isatty(STDERR_FILENO))
        return;
    if (what)
        fprintf(stderr, "\rslewlife: %s: %s (%zu samples)...\033[K", input, what, samples);
    else
        fprintf(stderr, "\r\033[K");
}

static double seconds_since(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

/* One case through the pipeline; its outputs appear all together or not at all.  No output
 * may overwrite any case of the command, the catalogue it reads, or another output. */
static int run_one(const char *input, const run_options_t *o, const case_list_t *all)
{
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_run_t run;
    memset(&run, 0, sizeof run);
    struct stat sb;
    int device = o->pdf && (strcmp(o->pdf, "-") == 0 ||
                            (stat(o->pdf, &sb) == 0 && (S_ISCHR(sb.st_mode) || S_ISFIFO(sb.st_mode))));
    char *base = device ? NULL : cli_output_base(input, o->pdf); /* a device takes the PDF alone */
    char *pdf = device ? strdup(o->pdf) : base ? cli_with_suffix(base, ".pdf") : NULL;
    char *json = o->json ? strdup(o->json) : base ? cli_with_suffix(base, ".json") : NULL;
    sl_outset_t *set = NULL;
    int st = pdf && (json || (device && !o->json)) ? SL_OK : sl_diag_set(&diag, SL_ENOMEM, input, 0, "out of memory");
    struct timespec t0;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    sl_dutycycle_t dc;
    size_t samples = 0;
    int loaded = 0;
    if (st == SL_OK) /* a piece opens its HDF5 histories light: neither scanned nor hashed whole (measured.h) */
        st = o->state.path && o->state.parts > 1 ? sl_dutycycle_load_light(input, &dc, &diag)
                                                 : sl_dutycycle_load(input, &dc, &diag);
    loaded = st == SL_OK;
    for (size_t c = 0; st == SL_OK && c < dc.n_cycles; c++)
        samples += sl_cycle_sample_count(&dc.cycle[c]);
    /* the percentage and the time left while the samples stream (progress.h), on a terminal only */
    sl_progress_enable(!o->common.quiet && isatty(STDERR_FILENO));
    sl_progress_begin(input, samples, 1);
    /* the set first: the state is one of its outputs; nothing the case reads may be overwritten */
    if (st == SL_OK && !(set = sl_outset_new(&diag)))
        st = diag.status;
    for (size_t k = 0; st == SL_OK && k < all->n; k++)
        st = sl_outset_protect(set, all->path[k], &diag);
    if (st == SL_OK)
        st = sl_run_protect_inputs(set, input, &dc, &diag);
    /* the full-rate CSVs written while the samples stream (run_outputs.h) */
    sl_run_names_t names = {.base = base, .pdf = pdf, .json = json, .input_name = input,
                            .version = SLEWLIFE_VERSION, .full_csv = o->full_csv};
    sl_run_csv_t *csv = st == SL_OK ? sl_run_csv_new(&names, set, &diag) : NULL;
    if (st == SL_OK && !csv)
        st = SL_ENOMEM;
    sl_run_options_t with_csv = {.sink = sl_run_csv_sink(csv)};
    if (st == SL_OK)
        st = o->state.path ? cli_state_run(&run, &dc, input, &o->state, set, &diag)
                           : sl_run_compute_with(&run, &dc, &with_csv, &diag);
    else if (loaded)
        sl_dutycycle_clear(&dc); /* not taken over by a run */
    if (st == SL_OK && o->state.path && !cli_state_partial(&o->state) && with_csv.sink)
        st = sl_run_stream(&run, with_csv.sink, &diag); /* the run finished from its state: its samples once more */
    sl_progress_end();
    double t_compute = seconds_since(&t0);
    if (st == SL_OK && o->state.path && cli_state_partial(&o->state)) { /* a piece: its state is the output */
        st = sl_outset_publish(set, &diag);
        if (st == SL_OK && !o->common.quiet)
            printf("%s: analysis state %s\n", input, o->state.path);
        if (st != SL_OK)
            cli_error(&diag);
        sl_run_csv_free(csv);
        sl_outset_free(set);
        sl_run_clear(&run);
        free(base);
        free(pdf);
        free(json);
        return st;
    }
    if (st == SL_OK) {
        cli_print_warnings(run.dc);
        progress(o, samples, input, "writing the report, JSON and CSVs");
        st = sl_run_write(&run, &names, set, &diag);
        if (st == SL_OK)
            st = sl_run_publish(set, &names, &diag);
    }
    progress(o, samples, input, NULL);
    if (st == SL_OK && o->common.verbose)
        fprintf(stderr, "slewlife: note: %s: %zu cycle%s, %zu samples, %zu candidate%s; computed in %.3g s, "
                "%zu outputs written in %.3g s\n", input, run.dc->n_cycles, run.dc->n_cycles == 1 ? "" : "s", samples,
                run.dc->n_bearings, run.dc->n_bearings == 1 ? "" : "s", t_compute, sl_outset_count(set),
                seconds_since(&t0) - t_compute);
    /* the summary goes to stdout unless stdout carries the PDF or the JSON */
    int data_on_stdout = (o->pdf && strcmp(o->pdf, "-") == 0) || (o->json && strcmp(o->json, "-") == 0);
    if (st == SL_OK)
        st = cli_print_verdict(data_on_stdout ? stderr : stdout, input, &run, pdf, json, o->common.quiet);
    else
        cli_error(&diag);
    sl_run_csv_free(csv);
    sl_outset_free(set); /* removes whatever was not published */
    sl_run_clear(&run);
    free(base);
    free(pdf);
    free(json);
    return st;
}

/* Two cases of one command that would write the same outputs (a/case.xml, b/case.xml). */
static int same_outputs(const case_list_t *cases)
{
    for (size_t i = 0; i < cases->n; i++)
        for (size_t k = i + 1; k < cases->n; k++) {
            char *a = cli_output_base(cases->path[i], NULL), *b = cli_output_base(cases->path[k], NULL);
            int same = a && b && strcmp(a, b) == 0;
            if (same)
                fprintf(stderr, "slewlife: error: run: %s and %s would both write %s.pdf; run them one at a time "
                        "with -o\n", cases->path[i], cases->path[k], a);
            free(a);
            free(b);
            if (same)
                return 1;
        }
    return 0;
}

static int cmd_run(int argc, char **argv)
{
    cli_getopt_t g;
    cli_getopt_init(&g, &run_command);
    run_options_t o;
    memset(&o, 0, sizeof o);
    int c, rc;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'o': o.pdf = optarg; break;
        case 'j': o.json = optarg; break;
        case 'F': o.full_csv = 1; break;
        case CLI_OPT_STATE: case CLI_OPT_PIECE: case CLI_OPT_CYCLE: case CLI_OPT_MACHINE: case CLI_OPT_HOURS:
            if ((rc = cli_state_option(&o.state, c, optarg)) != 0)
                return rc;
            break;
        case 'q': o.common.quiet = 1; break;
        case 'v': o.common.verbose = 1; break;
        case 'h': return cli_help(&run_command);
        default: return cli_option_error("run", c, argv);
        }
    }
    if (o.pdf && o.json && strcmp(o.pdf, "-") == 0 && strcmp(o.json, "-") == 0)
        return cli_usage_error("run", "%s", "run: -o - and --json - cannot both go to standard output");
    if ((rc = cli_state_check(&o.state)) != 0)
        return rc;
    case_list_t cases;
    rc = gather_cases(&cases, "run", argc, argv, optind);
    if (rc >= 0)
        return rc;
    if (cases.n > 1 && (o.pdf || o.json || o.state.path)) {
        case_list_free(&cases);
        return cli_usage_error("run", "%s", "run: -o and --json name the outputs of one case only");
    }
    if (same_outputs(&cases)) {
        case_list_free(&cases);
        return 2;
    }
    int worst = SL_OK;
    for (size_t i = 0; i < cases.n; i++) {
        int st = run_one(cases.path[i], &o, &cases);
        if (sl_status_exit_code(st) > sl_status_exit_code(worst))
            worst = st;
    }
    case_list_free(&cases);
    return sl_status_exit_code(worst);
}

/* ---- main ------------------------------------------------------------------------------- */

/* fds 0-2 open (on /dev/null when closed), so no file the program opens becomes stderr and
 * no library's warning lands in an output */
static void open_standard_fds(void)
{
    for (int fd = 0; fd <= 2; fd++)
        if (fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
            int null = open("/dev/null", fd == 0 ? O_RDONLY : O_WRONLY);
            if (null >= 0 && null != fd) { /* cannot happen: the lowest free fd is fd */
                dup2(null, fd);
                close(null);
            }
        }
}

/* The commands, in the order slewlife --help lists them (and slewlife(1), which reads that list). */
typedef struct {
    const cli_command_t *command; /* its name, usage and options */
    const char *operands;         /* its operands as the list of commands shows them */
    const char *summary;          /* its line in the list */
    int (*run)(int argc, char **argv);
} command_entry_t;

static const command_entry_t commands[] = {
    {&run_command, "[CASE.xml ...]", "the whole pipeline: PDF report, JSON results, CSVs", cmd_run},
    {&loads_command, "CASE.xml", "the ring-load history of one cycle as CSV", cmd_loads},
    {&cli_rainflow_command, "SERIES.csv", "rainflow-count one signal (ASTM E1049-85)", cli_rainflow},
    {&check_command, "[CASE.xml ...]", "recompute reference cases and compare with CASE.expected", cmd_check},
    {&validate_command, "CASE.xml", "schema and sanity check only", cmd_validate},
    {&cli_sweep_command, "CASE.xml", "design study: grid, tornado or Monte Carlo of the case", cli_sweep},
    {&cli_distribution_command, "CASE.xml", "the raceway load distribution at one load point (JSON)", cli_distribution},
    {&cli_merge_command, "STATE... -o R", "merge the analysis states of run --state into one run's results", cli_merge},
    {&cli_envelope_command, "CASE.xml", "working-range envelope: digging force, ring loads, design cases", cli_envelope}};
#define N_COMMANDS (sizeof commands / sizeof commands[0])

/* slewlife --help: the commands, then every command's usage */
static int general_help(void)
{
    fputs(usage_head, stdout);
    for (size_t k = 0; k < N_COMMANDS; k++) {
        char entry[64];
        snprintf(entry, sizeof entry, "%s %s", commands[k].command->name, commands[k].operands);
        printf("  %-22s %s\n", entry, commands[k].summary);
    }
    fputs(usage_tail, stdout);
    for (size_t k = 0; k < N_COMMANDS; k++)
        cli_usage_print(stdout, commands[k].command);
    fputs("\n", stdout);
    fputs(cli_exit_text, stdout);
    return 0;
}

static int dispatch(int argc, char **argv)
{
    if (argc < 2)
        return cli_usage_error(NULL, "%s", "a command is needed");
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0)
        return general_help();
    if (strcmp(cmd, "--version") == 0) {
        printf("slewlife %s (libxml2 %s, cairo %s, pango %s)\n", SLEWLIFE_VERSION, LIBXML_DOTTED_VERSION,
               cairo_version_string(), pango_version_string());
        printf("Licensed under the Apache License, Version 2.0 (SPDX: Apache-2.0); see LICENSE.\n");
        return 0;
    }
    /* each command parses its own argv, argv[0] being the command's name */
    for (size_t k = 0; k < N_COMMANDS; k++)
        if (strcmp(cmd, commands[k].command->name) == 0)
            return commands[k].run(argc - 1, argv + 1);
    return cli_usage_error(NULL, "unknown command '%s'", cmd);
}

int main(int argc, char **argv)
{
    open_standard_fds();
    signal(SIGXFSZ, SIG_IGN); /* a file size limit makes the write fail (EFBIG): exit 3, temps removed */
    sl_output_cleanup_on_signals();
    int code = dispatch(argc, argv);
    if (fflush(stdout) != 0 || ferror(stdout)) { /* stdout is data: losing it is a file error */
        fprintf(stderr, "slewlife: error: standard output: %s\n", errno ? strerror(errno) : "write error");
        if (code < 3)
            code = 3;
    }
    return code;
}
