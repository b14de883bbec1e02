/* SPDX-License-Identifier: Apache-2.0 */
/* cli_envelope.c — `slewlife envelope CASE.xml --joint NAME=FROM:TO:N ...`: the working-range
 * envelope of a case with cylinders (envelope.h): BASE-envelope.csv, the design cases as
 * BASE-envelope-loadcases.xml and BASE-envelope.pdf, published together or not at all. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "numparse.h"
#include "dutycycle.h"
#include "envelope.h"
#include "output.h"
#include "progress.h"
#include "report.h"

/* the options of slewlife envelope: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t envelope_options[] = {
    {'J', 0, "joint", "NAME=FROM:TO:N", "the joint of body NAME over N angles FROM..TO in rad (a trailing\n"
        "deg: in degrees, e.g. boom=-40:50:19deg); repeat per joint"},
    {'P', 0, "payload", "NAME", "the payload carried in every pose (default: none)"},
    {'F', 0, "fstat", "F", "the static safety the design cases require (default: the duty's\n"
        "application factor; needed when the case has no duty)"},
    {'S', 0, "speed", "RPM", "also write the spectrum of M as a <spectrum> at this slewing speed"},
    {'o', 'o', "output", "BASE", "BASE-envelope.csv, BASE-envelope-loadcases.xml, BASE-envelope.pdf\n"
        "(default reports/CASE)"},
    {0, 0, NULL, NULL, NULL}};

const cli_command_t cli_envelope_command = {
    "envelope", "[OPTIONS] CASE.xml",
    "  The working-range envelope of a case with <cylinder>s: poses on a grid over the joint ranges\n"
    "  (the other joints at 0), at each the largest digging force the cylinders (at relief pressure)\n"
    "  and the tipping limit (with <undercarriage>) allow, the ring loads of those static states,\n"
    "  the static design cases (largest M, Fa, Fr, smallest Fa, largest M/Fa) and the spectrum of M.\n",
    envelope_options, 30, 0};

typedef struct {
    const char *input, *base, *payload;
    double fstat, speed;
    cli_common_t common;
} envelope_args_t;

static int parse_positive(const char *opt, const char *text, double *v)
{
    if (!sl_numparse_decimal(text, v) || !(*v > 0.0 && *v < 1e6)) { /* a plain decimal */
        fprintf(stderr, "slewlife: error: envelope: %s %s: a number > 0 is needed\n", opt, text);
        return 0;
    }
    return 1;
}

typedef struct {
    const sl_dutycycle_t *dc;
    const sl_envelope_request_t *rq;
    const sl_envelope_t *env;
    double fstat, speed;
} outputs_t;

static int write_file(sl_outset_t *set, const char *base, const char *suffix, const outputs_t *o, int xml,
                      sl_diag_t *diag)
{
    char path[SL_PATH_MAX + 40];
    if ((size_t)snprintf(path, sizeof path, "%s%s", base, suffix) >= sizeof path)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "output path too long");
    sl_output_t out;
    int st = sl_output_open(&out, set, path, diag);
    if (st != SL_OK)
        return st;
    st = xml ? sl_envelope_write_xml(o->dc, o->rq, o->env, o->fstat, o->speed, out.fp)
             : sl_envelope_write_csv(o->dc, o->env, out.fp);
    if (st != SL_OK) {
        sl_output_abort(&out);
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot write output");
    }
    return sl_output_commit(&out, diag);
}

static int write_outputs(const char *input, const char *base, const outputs_t *o, sl_diag_t *diag)
{
    sl_outset_t *set = sl_outset_new(diag);
    if (!set)
        return diag->status;
    int st = sl_run_protect_inputs(set, input, o->dc, diag);
    if (st == SL_OK)
        st = write_file(set, base, "-envelope.csv", o, 0, diag);
    if (st == SL_OK)
        st = write_file(set, base, "-envelope-loadcases.xml", o, 1, diag);
    if (st == SL_OK) {
        char pdf[SL_PATH_MAX + 40];
        snprintf(pdf, sizeof pdf, "%s-envelope.pdf", base);
        st = sl_envelope_report_write(o->dc, o->rq, o->env, pdf, set, sl_report_date(), diag);
    }
    if (st == SL_OK)
        st = sl_outset_publish(set, diag);
    sl_outset_free(set);
    return st;
}

static int parse_args(int argc, char **argv, envelope_args_t *a)
{
    cli_getopt_t g; /* the options, read twice: here, and in their order by make_request */
    cli_getopt_init(&g, &cli_envelope_command);
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        switch (c) {
        case 'o': a->base = optarg; break;
        case 'P': a->payload = optarg; break;
        case 'F':
            if (!parse_positive("--fstat", optarg, &a->fstat) || a->fstat < 1.0 || a->fstat > 10.0)
                return cli_usage_error("envelope", "envelope: --fstat %s: 1 ... 10", optarg);
            break;
        case 'S':
            if (!parse_positive("--speed", optarg, &a->speed))
                return 2;
            break;
        case 'q': a->common.quiet = 1; break;
        case 'v': a->common.verbose = 1; break;
        case 'h': return cli_help(&cli_envelope_command);
        case 'J': break; /* read once the case is open */
        default: return cli_option_error("envelope", c, argv);
        }
    }
    if (optind >= argc)
        return cli_usage_error("envelope", "%s", "envelope: CASE.xml is missing");
    if (optind + 1 < argc)
        return cli_usage_error("envelope", "envelope: one CASE.xml only, got also '%s'", argv[optind + 1]);
    if (a->base && (!a->base[0] || strcmp(a->base, "-") == 0))
        return cli_usage_error("envelope", "envelope: -o '%s': BASE names the outputs' path without extension", a->base);
    a->input = argv[optind];
    return -1;
}

/* the joint ranges and the payload of the request, from the options, against the case */
static int make_request(int argc, char **argv, const envelope_args_t *a, const sl_dutycycle_t *dc,
                        sl_envelope_request_t *rq, sl_diag_t *diag)
{
    memset(rq, 0, sizeof *rq);
    rq->payload = -1;
    cli_getopt_t g;
    cli_getopt_init(&g, &cli_envelope_command);
    int c;
    optind = 1;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        if (c != 'J')
            continue;
        if (rq->n_ranges == sizeof rq->range / sizeof rq->range[0])
            return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "envelope: too many --joint");
        sl_envelope_range_t *r = &rq->range[rq->n_ranges];
        int st = sl_envelope_parse_range(dc, optarg, r, diag);
        if (st != SL_OK)
            return st;
        for (size_t k = 0; k < rq->n_ranges; k++)
            if (rq->range[k].body == r->body)
                return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "envelope: --joint %s: the joint of '%s' is given twice",
                                   optarg, dc->machine.body[r->body].name);
        rq->n_ranges++;
    }
    if (rq->n_ranges == 0)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "envelope: give the joints' ranges with --joint NAME=FROM:TO:N");
    if (a->payload) {
        for (size_t k = 0; k < dc->machine.n_payloads; k++)
            if (strcmp(dc->machine.payload[k].name, a->payload) == 0)
                rq->payload = (int)k;
        if (rq->payload < 0)
            return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "envelope: --payload %s: no payload of this name", a->payload);
    }
    return SL_OK;
}

int cli_envelope(int argc, char **argv)
{
    envelope_args_t a = {NULL, NULL, NULL, 0.0, 0.0, {0, 0}};
    int rc = parse_args(argc, argv, &a);
    if (rc >= 0)
        return rc;
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_dutycycle_t dc;
    sl_envelope_request_t rq;
    sl_envelope_t env;
    memset(&env, 0, sizeof env);
    int st = sl_dutycycle_load(a.input, &dc, &diag);
    if (st != SL_OK) {
        cli_error(&diag);
        return sl_status_exit_code(st);
    }
    st = make_request(argc, argv, &a, &dc, &rq, &diag);
    if (st == SL_OK && a.fstat == 0.0) {
        if (dc.duty.present)
            a.fstat = dc.duty.application_factor;
        else
            st = sl_diag_set(&diag, SL_EUSAGE, NULL, 0, "envelope: the case has no duty: give --fstat");
    }
    sl_progress_enable(!a.common.quiet && isatty(STDERR_FILENO)); /* the poses done, on a terminal */
    if (st == SL_OK)
        st = sl_envelope_compute(&dc, &rq, &env, &diag);
    char *base = st == SL_OK ? (a.base ? strdup(a.base) : cli_default_base(a.input)) : NULL;
    if (st == SL_OK && !base)
        st = sl_diag_set(&diag, SL_ENOMEM, NULL, 0, "out of memory");
    outputs_t o = {&dc, &rq, &env, a.fstat, a.speed};
    if (st == SL_OK)
        st = write_outputs(a.input, base, &o, &diag);
    if (st == SL_OK && !a.common.quiet) {
        printf("%s: %zu poses, %zu in the working range (tipping limit %s); results %s-envelope.csv, design cases "
               "%s-envelope-loadcases.xml, report %s-envelope.pdf\n", a.input, env.n_poses, env.n_ok,
               env.tipping ? "applied" : "not applied: no <undercarriage>", base, base, base);
        for (size_t k = 0; k < env.n_designs; k++)
            printf("%s: %s: Fa %.1f kN, Fr %.1f kN, M %.1f kN·m at F_W %.1f kN\n", a.input, env.design[k].name,
                   env.design[k].fa * 1e-3, env.design[k].fr * 1e-3, env.design[k].m * 1e-3, env.design[k].fw * 1e-3);
    }
    if (st != SL_OK)
        cli_error(&diag);
    free(base);
    sl_envelope_clear(&env);
    sl_dutycycle_clear(&dc);
    return sl_status_exit_code(st);
}
