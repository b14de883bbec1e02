/* SPDX-License-Identifier: Apache-2.0 */
/* cli_merge.c — `slewlife merge STATE... -o REPORT` and the analysis state of `slewlife run
 * --state` (state.h): the map step writes states, the merge step writes the results and the
 * report of one run. */
#define _XOPEN_SOURCE 700 /* realpath */
#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "numparse.h"
#include "output.h"
#include "run_outputs.h"
#include "run_state.h"
#include "sha256.h"
#include "state.h"

#ifndef SLEWLIFE_VERSION
#define SLEWLIFE_VERSION "0.0.0"
#endif

/* the options of slewlife merge: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t merge_options[] = {
    {'o', 'o', "output", "REPORT.pdf", "the report; the JSON and the CSVs beside it (REPORT.json, REPORT-*.csv);\n"
        "- or a device writes the PDF alone there (no CSVs)"},
    {'j', 0, "json", "RESULTS.json", "the JSON results elsewhere (- for stdout)"},
    {'c', 0, "case", "CASE.xml", "the case, if it has moved since the states were written (its\n"
        "SHA-256 must be the states')"},
    {0, 0, NULL, NULL, NULL}};

const cli_command_t cli_merge_command = {
    "merge", "[OPTIONS] STATE... -o REPORT.pdf",
    "  Merge the analysis states of `run --state` into the results and the report of one run:\n"
    "  consecutive pieces of one machine's history (joined in the order of their samples; an\n"
    "  overlap or a gap is refused), or the machines of a fleet (states with different --machine\n"
    "  names, each over its own cycles of the case: the duty's shares become the machines' hours).\n",
    merge_options, 28, 0};

int cli_state_option(cli_state_options_t *o, int c, const char *arg)
{
    switch (c) {
    case CLI_OPT_STATE:
        if (!arg[0]) /* it was exit 3, "cannot write output", naming no file */
            return cli_usage_error("run", "%s", "run: --state= needs a file name");
        o->path = arg;
        return 0;
    case CLI_OPT_PIECE: {
        const char *slash = strchr(arg, '/');
        char first[32];
        unsigned long long i = 0, n = 0;
        size_t len = slash ? (size_t)(slash - arg) : 0;
        int ok = slash && len < sizeof first;
        if (ok) {
            memcpy(first, arg, len);
            first[len] = '\0';
        }
        /* digits only on both sides (no sign, blank or 0x), and a count that fits a size_t */
        ok = ok && sl_numparse_count(first, SIZE_MAX, &i) && sl_numparse_count(slash + 1, SIZE_MAX, &n);
        if (!ok || i < 1 || n < 1 || i > n)
            return cli_usage_error("run", "run: --piece=%s: give I/N, piece I (1 to N) of N pieces", arg);
        o->part = (size_t)(i - 1);
        o->parts = (size_t)n;
        return 0;
    }
    case CLI_OPT_CYCLE:
        if (o->n_cycles == CLI_STATE_MAX_CYCLES)
            return cli_usage_error("run", "%s", "run: too many --cycle options");
        o->cycle[o->n_cycles++] = arg;
        return 0;
    case CLI_OPT_MACHINE:
        if (strlen(arg) >= sizeof ((sl_state_info_t *)0)->machine)
            return cli_usage_error("run", "run: --machine=%s: a name of at most 63 characters", arg);
        for (const char *q = arg; *q; q++) /* the name goes into messages, the JSON and the PDF */
            if ((unsigned char)*q < 0x20 || *q == 0x7f)
                return cli_usage_error("run", "%s", "run: --machine: a name without control characters (a newline, a tab)");
        o->machine = arg;
        return 0;
    case CLI_OPT_HOURS:
        if (!sl_numparse_decimal(arg, &o->hours) || !(o->hours > 0.0) || o->hours > 1e6)
            return cli_usage_error("run", "run: --hours=%s: the machine's operating hours, a positive decimal number up to "
                                   "1e6", arg);
        return 0;
    }
    return 2;
}

int cli_state_partial(const cli_state_options_t *o)
{
    return o->parts > 1 || o->n_cycles > 0;
}

int cli_state_check(const cli_state_options_t *o)
{
    if (!o->path && (o->parts || o->n_cycles || o->machine || o->hours > 0.0))
        return cli_usage_error("run", "%s", "run: --piece, --cycle, --machine and --hours go with --state=FILE");
    return 0;
}

/* which cycles the state covers (cycles[c] = 1), by the --cycle names */
static int covered_cycles(const sl_dutycycle_t *dc, const cli_state_options_t *o, int *cycles, sl_diag_t *diag)
{
    for (size_t c = 0; c < dc->n_cycles; c++)
        cycles[c] = o->n_cycles == 0;
    for (size_t i = 0; i < o->n_cycles; i++) {
        size_t c = 0;
        while (c < dc->n_cycles && strcmp(dc->cycle[c].name, o->cycle[i]) != 0)
            c++;
        if (c == dc->n_cycles)
            return sl_diag_set(diag, SL_EINVAL, dc->path, 0, "--cycle=%s: the case has no such cycle", o->cycle[i]);
        cycles[c] = 1;
    }
    return SL_OK;
}

/* the state as an output of the set */
static int write_state(const sl_state_t *s, const char *path, sl_outset_t *set, sl_diag_t *diag)
{
    sl_output_t out = {0};
    int st = sl_output_open(&out, set, path, diag);
    if (st != SL_OK)
        return st;
    st = sl_state_write(s, out.fp, path, diag);
    if (st == SL_OK)
        return sl_output_commit(&out, diag);
    sl_output_abort(&out);
    return st;
}

int cli_state_run(sl_run_t *run, const sl_dutycycle_t *dc, const char *input, const cli_state_options_t *o,
                  sl_outset_t *set, sl_diag_t *diag)
{
    if (sl_run_take_case(run, dc, diag) != SL_OK) /* taken over, as sl_run_compute does */
        return diag->status;
    sl_state_info_t info;
    memset(&info, 0, sizeof info);
    char *real = realpath(input, NULL);
    snprintf(info.case_path, sizeof info.case_path, "%s", real ? real : input);
    free(real);
    if (o->machine)
        snprintf(info.machine, sizeof info.machine, "%s", o->machine);
    info.hours = o->hours;
    int *cycles = calloc(dc->n_cycles + 1, sizeof *cycles);
    if (!cycles)
        return sl_diag_set(diag, SL_ENOMEM, input, 0, "out of memory");
    sl_state_t s;
    memset(&s, 0, sizeof s);
    int st = sl_sha256_file(input, info.case_sha256, diag);
    if (st == SL_OK)
        st = covered_cycles(run->dc, o, cycles, diag);
    if (st == SL_OK) /* a history a piece opened light: the digest of the rows it reads */
        st = sl_state_input_digests_piece(run->dc, cycles, o->parts ? o->part : 0, o->parts ? o->parts : 1, &info, diag);
    if (st == SL_OK)
        st = sl_state_begin(&s, run->dc, &info, diag);
    if (st == SL_OK)
        st = sl_state_compute(&s, cycles, o->parts ? o->part : 0, o->parts ? o->parts : 1, diag);
    if (st == SL_OK)
        st = write_state(&s, o->path, set, diag);
    if (st == SL_OK && !cli_state_partial(o)) { /* the whole case: finish it from its own state */
        const char *name = o->path;
        st = sl_run_merge_states(run, &s, &name, 1, diag);
    }
    sl_state_clear(&s);
    free(cycles);
    return st;
}

/* ---- merge ------------------------------------------------------------------------------- */

typedef struct {
    const char *pdf, *json, *case_path;
    cli_common_t common;
} merge_options_t;

/* REPORT.pdf -> REPORT (malloc'ed) */
static char *report_base(const char *pdf)
{
    size_t n = strlen(pdf);
    if (n > 4 && strcmp(pdf + n - 4, ".pdf") == 0)
        n -= 4;
    char *b = malloc(n + 1);
    if (b)
        snprintf(b, n + 1, "%.*s", (int)n, pdf);
    return b;
}

/* the case a state recorded (absolute, cli_state_run) as the user sees it: relative to the
 * working folder when it lies below it, else as recorded.  The same file either way, so it is
 * read, hashed and checked as before */
static void case_shown(const char *recorded, char *path, size_t size)
{
    char cwd[SL_STATE_MAX_PATH];
    size_t n = getcwd(cwd, sizeof cwd) ? strlen(cwd) : 0;
    if (n > 0 && cwd[n - 1] == '/')
        n--; /* the root folder */
    if (n > 0 && recorded[0] == '/' && strncmp(recorded, cwd, n) == 0 && recorded[n] == '/' && recorded[n + 1])
        snprintf(path, size, "%s", recorded + n + 1);
    else
        snprintf(path, size, "%s", recorded);
}

/* the case all states name, checked against its fingerprint (path: --case as given, else the
 * recorded case as case_shown shows it; recorded: as the first state recorded it); first[i]:
 * state i's first sample */
static int merge_case(char *const *states, size_t n, const char *given, char *path, char *recorded, size_t size,
                      size_t *first, sl_diag_t *diag)
{
    sl_state_info_t *head = malloc(2 * sizeof *head), *info = head + 1;
    if (!head)
        return sl_diag_set(diag, SL_ENOMEM, states[0], 0, "out of memory");
    int st = sl_state_read_info(states[0], head, diag);
    first[0] = head->first_sample;
    for (size_t i = 1; st == SL_OK && i < n; i++) {
        st = sl_state_read_info(states[i], info, diag);
        first[i] = info->first_sample;
        if (st == SL_OK && memcmp(info->case_sha256, head->case_sha256, sizeof info->case_sha256) != 0)
            st = sl_diag_set(diag, SL_EINVAL, states[i], 0, "the state was made from another case (%s) than %s's (%s)",
                             info->case_path, states[0], head->case_path);
    }
    unsigned char sha[32];
    if (st == SL_OK) {
        snprintf(recorded, size, "%s", head->case_path);
        if (given)
            snprintf(path, size, "%s", given);
        else
            case_shown(head->case_path, path, size);
        /* a case is read whole, within a duty cycle's limit: so is the file a state names */
        st = sl_sha256_file_max(path, (unsigned long long)SL_DUTYCYCLE_MAX_BYTES, "the limit for a duty cycle",
                                sha, diag);
    }
    if (st == SL_OK && memcmp(sha, head->case_sha256, sizeof sha) != 0)
        st = sl_diag_set(diag, SL_EINVAL, path, 0, "the case is not the one the states were made from (its SHA-256 "
                         "differs: it changed since the pieces ran)");
    free(head);
    return st;
}

/* the states in the order of their first samples (ties: as given), so that each piece follows
 * the one before it and the merge holds one state at a time */
static void order_states(const char **order, char *const *states, size_t *first, size_t n)
{
    for (size_t i = 0; i < n; i++) { /* insertion sort of (first, state), stable */
        size_t key = first[i], j = i;
        const char *s = states[i];
        for (; j > 0 && first[j - 1] > key; j--) {
            first[j] = first[j - 1];
            order[j] = order[j - 1];
        }
        first[j] = key;
        order[j] = s;
    }
}

/* the PDF or the JSON goes to stdout: the verdict goes to stderr */
static int data_on_stdout(const merge_options_t *o)
{
    return strcmp(o->pdf, "-") == 0 || (o->json && strcmp(o->json, "-") == 0);
}

static int merge_run(char *const *states, size_t n, const merge_options_t *o)
{
    sl_diag_t diag;
    sl_diag_clear(&diag);
    char case_path[SL_STATE_MAX_PATH], recorded[SL_STATE_MAX_PATH] = "";
    sl_run_t run;
    memset(&run, 0, sizeof run);
    sl_dutycycle_t dc;
    size_t *first = calloc(n, sizeof *first);
    const char **order = calloc(n, sizeof *order);
    struct stat sb; /* as run: '-' or a device (a character device, a FIFO) takes the PDF alone */
    int device = strcmp(o->pdf, "-") == 0 || (stat(o->pdf, &sb) == 0 && (S_ISCHR(sb.st_mode) || S_ISFIFO(sb.st_mode)));
    char *base = device ? NULL : report_base(o->pdf);
    char *pdf = device ? strdup(o->pdf) : base ? malloc(strlen(base) + 5) : NULL, *json = NULL;
    if (pdf && !device)
        sprintf(pdf, "%s.pdf", base);
    json = o->json ? strdup(o->json) : base ? malloc(strlen(base) + 6) : NULL;
    if (json && !o->json)
        sprintf(json, "%s.json", base);
    sl_outset_t *set = NULL;
    int rc = first && order && pdf && (json || (device && !o->json)) ? SL_OK
                                                         : sl_diag_set(&diag, SL_ENOMEM, states[0], 0, "out of memory");
    if (rc == SL_OK)
        rc = merge_case(states, n, o->case_path, case_path, recorded, sizeof case_path, first, &diag);
    if (rc == SL_OK)
        rc = sl_dutycycle_load(case_path, &dc, &diag);
    if (rc == SL_OK)
        rc = sl_run_take_case(&run, &dc, &diag);
    if (rc == SL_OK) { /* each state read, its inputs checked and folded in, one at a time */
        order_states(order, states, first, n);
        rc = sl_run_merge_files(&run, order, n, &diag);
    }
    if (rc == SL_OK && !(set = sl_outset_new(&diag)))
        rc = diag.status;
    if (rc == SL_OK)
        rc = sl_run_protect_inputs(set, case_path, run.dc, &diag);
    for (size_t i = 0; rc == SL_OK && i < n; i++)
        rc = sl_outset_protect(set, states[i], &diag);
    if (rc == SL_OK) {
        /* the outputs name the case as the pieces' runs recorded it (a merge's outputs are the one
         * run's), or as --case gives it */
        sl_run_names_t names = {.base = base, .pdf = pdf, .json = json, .input_name = o->case_path ? case_path : recorded,
                                .version = SLEWLIFE_VERSION};
        sl_run_csv_t *csv = sl_run_csv_new(&names, set, &diag); /* the full-rate CSVs: the states hold no sample */
        rc = csv ? SL_OK : SL_ENOMEM;
        if (rc == SL_OK && sl_run_csv_sink(csv))
            rc = sl_run_stream(&run, sl_run_csv_sink(csv), &diag);
        sl_run_csv_free(csv);
        if (rc == SL_OK)
            rc = sl_run_write(&run, &names, set, &diag);
        if (rc == SL_OK)
            rc = sl_run_publish(set, &names, &diag);
    }
    if (rc == SL_OK && o->common.verbose)
        fprintf(stderr, "slewlife: note: %s: %zu state%s merged, %zu cycle%s, %zu candidate%s\n", case_path, n,
                n == 1 ? "" : "s", run.dc->n_cycles, run.dc->n_cycles == 1 ? "" : "s", run.dc->n_bearings,
                run.dc->n_bearings == 1 ? "" : "s");
    if (rc == SL_OK)
        rc = cli_print_verdict(data_on_stdout(o) ? stderr : stdout, case_path, &run, pdf, json, o->common.quiet);
    else
        cli_error(&diag);
    sl_outset_free(set);
    free(first);
    free(order);
    sl_run_clear(&run);
    free(base);
    free(pdf);
    free(json);
    return sl_status_exit_code(rc);
}

int cli_merge(int argc, char **argv)
{
    cli_getopt_t g;
    cli_getopt_init(&g, &cli_merge_command);
    merge_options_t o;
    memset(&o, 0, sizeof o);
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'o': o.pdf = optarg; break;
        case 'j': o.json = optarg; break;
        case 'c': o.case_path = optarg; break;
        case 'q': o.common.quiet = 1; break;
        case 'v': o.common.verbose = 1; break;
        case 'h': return cli_help(&cli_merge_command);
        default: return cli_option_error("merge", c, argv);
        }
    }
    if (optind >= argc)
        return cli_usage_error("merge", "%s", "merge: name the analysis states (slewlife run --state=FILE writes one)");
    if (!o.pdf)
        return cli_usage_error("merge", "%s", "merge: -o REPORT.pdf names the report (the JSON and CSVs go beside it; '-' or "
                               "a device takes the PDF alone)");
    return merge_run(argv + optind, (size_t)(argc - optind), &o);
}
