/* SPDX-License-Identifier: Apache-2.0 */
/* cli_sweep.c — `slewlife sweep CASE.xml --vary PATH=FROM:TO:N ...`: a design study of one
 * case (sweep.h): a grid of parameters, a tornado or a Monte Carlo study, its CSV, its
 * summary CSV (tornado, Monte Carlo) and its PDF, published together or not at all. */
#include <errno.h>
#include <limits.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "numparse.h"
#include "output.h"
#include "progress.h"
#include "report.h"
#include "sweep.h"

/* the options of slewlife sweep: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t sweep_options[] = {
    {'V', 0, "vary", "PATH=FROM:TO:N", "N evenly spaced values (or PATH=v1,v2,...); several: a grid,\n"
        "the last one varying fastest"},
    {'T', 0, "tornado", "PATH=±PCT", "each parameter down and up by PCT % alone (also +-PCT);\n"
        "elasticities d ln L / d ln p in BASE-tornado.csv"},
    {'D', 0, "dist", "PATH=DIST", "Monte Carlo: normal:MEAN:SD, lognormal:MU:SIGMA (of ln x),\n"
        "uniform:LO:HI, triangular:LO:MODE:HI"},
    {'N', 0, "mc", "N", "N samples (1 to 100000) from seed S (default 1); BASE-mc.csv"},
    {'S', 0, "seed", "S", NULL},
    {'o', 'o', "output", "BASE", "outputs BASE-sweep.csv, BASE-sweep-parameters.csv (each parameter's\n"
        "column, unit and XPath) and BASE-sweep.pdf (default reports/CASE)"},
    {'j', 'j', "jobs", "N", "worker processes (default: the online CPUs)"},
    {'K', 0, "slice", "K/M", "only the variants K, K+M, K+2M, ... (0 <= K < M), for a cluster:\n"
        "BASE-sweep.csv and its parameters alone, whose rows merge with the\n"
        "other slices'"},
    {0, 0, NULL, NULL, NULL}};

const cli_command_t cli_sweep_command = {
    "sweep", "[OPTIONS] CASE.xml",
    "  A design study of the case: every variant validated and run through the whole analysis.\n"
    "  PATH is an XPath to numeric attributes or element texts, without namespace prefixes\n"
    "  (/dutycycle/machine/payload/@mass); every node it selects gets the value.\n",
    sweep_options, 30, 0};

typedef struct {
    const char *input, *base;
    int jobs;
    size_t slice_k, slice_m, n_mc;
    unsigned long long seed;
    int has_seed;
    cli_common_t common;
} sweep_args_t;

static int parse_count(const char *opt, const char *text, unsigned long long *v)
{
    if (!sl_numparse_count(text, ULLONG_MAX, v)) { /* digits only: no sign, blank, 0x, nothing after */
        fprintf(stderr, "slewlife: error: sweep: %s '%s': a whole number >= 0 is needed (decimal digits)\n", opt,
                text);
        return 0;
    }
    return 1;
}

static int parse_slice(const char *text, sweep_args_t *a)
{
    unsigned long long k, m;
    char *slash = strchr(text, '/');
    char head[32];
    if (!slash || (size_t)(slash - text) >= sizeof head)
        return 0;
    memcpy(head, text, (size_t)(slash - text));
    head[slash - text] = '\0';
    if (!parse_count("--slice", head, &k) || !parse_count("--slice", slash + 1, &m) || m == 0 || k >= m)
        return 0;
    a->slice_k = (size_t)k;
    a->slice_m = (size_t)m;
    return 1;
}

static int study_error(sl_sweep_t *s, const sl_diag_t *diag)
{
    cli_error(diag);
    sl_sweep_free(s);
    return sl_status_exit_code(diag->status ? (int)diag->status : SL_EINTERNAL);
}

typedef int (*csv_writer_t)(const sl_sweep_t *s, FILE *f);

static int write_csv(const sl_sweep_t *s, sl_outset_t *set, const char *base, const char *suffix,
                     csv_writer_t writer, sl_diag_t *diag)
{
    char path[SL_PATH_MAX + 32];
    if ((size_t)snprintf(path, sizeof path, "%s%s", base, suffix) >= sizeof path)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "output path too long");
    sl_output_t out;
    int st = sl_output_open(&out, set, path, diag);
    if (st != SL_OK)
        return st;
    if (writer(s, out.fp) != SL_OK) {
        sl_output_abort(&out);
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot write output: %s", strerror(errno));
    }
    return sl_output_commit(&out, diag);
}

/* every output of the study into one set, then published */
static int write_outputs(const sl_sweep_t *s, const sweep_args_t *a, const char *base, sl_diag_t *diag)
{
    sl_outset_t *set = sl_outset_new(diag);
    if (!set)
        return diag->status;
    int st = sl_outset_protect(set, a->input, diag);
    for (size_t k = 0; st == SL_OK && k < s->n_reads; k++) /* the catalogue, every measured history */
        st = sl_outset_protect(set, s->reads[k], diag);
    if (st == SL_OK)
        st = write_csv(s, set, base, "-sweep.csv", sl_sweep_write_csv, diag);
    if (st == SL_OK) /* the parameters' XPaths and units, a slice's too: its columns need them */
        st = write_csv(s, set, base, "-sweep-parameters.csv", sl_sweep_write_params_csv, diag);
    int whole = a->slice_m == 1; /* a slice writes its rows only: summaries need every row */
    if (st == SL_OK && whole && s->kind == SL_SWEEP_TORNADO)
        st = write_csv(s, set, base, "-tornado.csv", sl_sweep_write_tornado_csv, diag);
    if (st == SL_OK && whole && s->kind == SL_SWEEP_MC)
        st = write_csv(s, set, base, "-mc.csv", sl_sweep_write_mc_csv, diag);
    if (st == SL_OK && whole) {
        char pdf[SL_PATH_MAX + 32];
        snprintf(pdf, sizeof pdf, "%s-sweep.pdf", base);
        st = sl_sweep_report_write(s, pdf, set, sl_report_date(), diag);
    }
    if (st == SL_OK)
        st = sl_outset_publish(set, diag);
    sl_outset_free(set);
    return st;
}

static void print_summary(const sl_sweep_t *s, const sweep_args_t *a, const char *base)
{
    size_t n = 0, failed = 0;
    for (size_t i = a->slice_k; i < s->n_variants; i += a->slice_m) {
        n++;
        failed += s->row[i].status != SL_OK;
    }
    printf("%s: %zu variant%s (%zu in the study), %zu failed validation or analysis; results %s-sweep.csv%s%s%s\n",
           a->input, n, n == 1 ? "" : "s", s->n_variants, failed, base, a->slice_m == 1 ? ", report " : "", a->slice_m == 1 ? base : "",
           a->slice_m == 1 ? "-sweep.pdf" : "");
    if (s->kind == SL_SWEEP_MC && a->slice_m == 1) {
        sl_sweep_mc_t mc;
        sl_sweep_mc_summary(s, s->n_variants, &mc);
        printf("%s: bearing %s misses the target life with probability %.4g (95 %% interval %.4g to %.4g) over %zu "
               "samples\n", a->input, s->case_bearing, mc.p_miss, mc.p_lo, mc.p_hi, mc.n);
    }
}

static int parse_args(int argc, char **argv, sweep_args_t *a, sl_sweep_t *s)
{
    cli_getopt_t g;
    cli_getopt_init(&g, &cli_sweep_command);
    /* the case first: parameters are resolved against it as they come */
    int c;
    unsigned long long v;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'o': a->base = optarg; break;
        case 'j':
            if (!parse_count("--jobs", optarg, &v) || v < 1 || v > 1024) {
                fprintf(stderr, "slewlife: error: sweep: --jobs %s: 1 to 1024 workers\n", optarg);
                return 2;
            }
            a->jobs = (int)v;
            break;
        case 'K':
            if (!parse_slice(optarg, a))
                return cli_usage_error("sweep", "sweep: --slice %s: K/M with whole numbers 0 <= K < M", optarg);
            break;
        case 'N':
            if (!parse_count("--mc", optarg, &v))
                return 2;
            a->n_mc = v > SL_SWEEP_MAX_VARIANTS ? SL_SWEEP_MAX_VARIANTS + 1 : (size_t)v;
            break;
        case 'S':
            if (!parse_count("--seed", optarg, &a->seed))
                return 2;
            a->has_seed = 1;
            break;
        case 'q': a->common.quiet = 1; break;
        case 'v': a->common.verbose = 1; break;
        case 'h': return cli_help(&cli_sweep_command);
        case 'V': case 'T': case 'D': break; /* read below, once the case is open */
        default: return cli_option_error("sweep", c, argv);
        }
    }
    if (optind >= argc)
        return cli_usage_error("sweep", "%s", "sweep: CASE.xml is missing");
    if (a->base && (!a->base[0] || strcmp(a->base, "-") == 0))
        return cli_usage_error("sweep", "sweep: -o '%s': BASE names the outputs' path without extension (BASE-sweep.csv, "
                               "BASE-sweep.pdf), not standard output", a->base);
    if (optind + 1 < argc)
        return cli_usage_error("sweep", "sweep: one CASE.xml only, got also '%s'", argv[optind + 1]);
    a->input = argv[optind];
    sl_diag_t diag;
    sl_diag_clear(&diag);
    if (sl_sweep_open(s, a->input, &diag) != SL_OK)
        return study_error(s, &diag);
    optind = 1;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        sl_sweep_kind_t kind = c == 'V' ? SL_SWEEP_GRID : c == 'T' ? SL_SWEEP_TORNADO : SL_SWEEP_MC;
        if ((c == 'V' || c == 'T' || c == 'D') && sl_sweep_add(s, kind, optarg, &diag) != SL_OK)
            return study_error(s, &diag);
    }
    if (s->n_params && s->kind != SL_SWEEP_MC && (a->n_mc || a->has_seed)) {
        sl_sweep_free(s);
        return cli_usage_error("sweep", "%s", "sweep: --mc and --seed go with --dist");
    }
    if (sl_sweep_plan(s, a->n_mc, a->has_seed ? a->seed : 1, &diag) != SL_OK)
        return study_error(s, &diag);
    return -1;
}

int cli_sweep(int argc, char **argv)
{
    sweep_args_t a = {NULL, NULL, 0, 0, 1, 0, 1, 0, {0, 0}};
    sl_sweep_t s;
    memset(&s, 0, sizeof s);
    int rc = parse_args(argc, argv, &a, &s);
    if (rc >= 0)
        return rc;
    if (a.jobs == 0) {
        long n = sysconf(_SC_NPROCESSORS_ONLN);
        a.jobs = n < 1 ? 1 : n > 1024 ? 1024 : (int)n;
    }
    char *base = a.base ? strdup(a.base) : cli_default_base(a.input);
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_progress_enable(!a.common.quiet && isatty(STDERR_FILENO)); /* the variants done, on a terminal */
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    int st = base ? sl_sweep_run(&s, a.slice_k, a.slice_m, a.jobs, &diag)
                  : sl_diag_set(&diag, SL_ENOMEM, NULL, 0, "out of memory");
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (st == SL_OK && a.common.verbose)
        fprintf(stderr, "slewlife: note: %s: %zu variant%s of slice %zu/%zu on %d worker%s in %.3g s\n", a.input,
                s.n_variants, s.n_variants == 1 ? "" : "s", a.slice_k, a.slice_m, a.jobs, a.jobs == 1 ? "" : "s",
                (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    if (st == SL_OK)
        st = write_outputs(&s, &a, base, &diag);
    if (st == SL_OK && !a.common.quiet)
        print_summary(&s, &a, base);
    if (st != SL_OK)
        cli_error(&diag);
    free(base);
    sl_sweep_free(&s);
    return sl_status_exit_code(st);
}
