/* SPDX-License-Identifier: Apache-2.0 */
/* cli_rainflow.c — `slewlife rainflow SERIES.csv ...`: count one signal in one pass.
 * Cycles are written as they close (header from,to,range,mean,count,start,end, README);
 * the cycle list is never held in memory.  A summary (method, residue policy, gate, counts,
 * damage and DEL when asked for) goes to stderr, so stdout carries only the CSV. */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "numparse.h"
#include "fatigue.h"
#include "output.h"
#include "rainflow.h"
#include "series.h"

typedef struct {
    FILE *fp;
    sl_fatigue_t *fatigue;
} cycle_sink_t;

static void write_cycle(void *ctx, const sl_rainflow_cycle_t *c)
{
    cycle_sink_t *s = ctx;
    double range = fabs(c->to - c->from), mean = 0.5 * (c->from + c->to);
    fprintf(s->fp, "%.17g,%.17g,%.17g,%.17g,%.17g,%llu,%llu\n", c->from, c->to, range, mean,
            c->count, (unsigned long long)c->start, (unsigned long long)c->end);
    if (s->fatigue)
        sl_fatigue_add(s->fatigue, range, mean, c->count);
}

static int number_arg(const char *opt, const char *text, double *v)
{
    if (!sl_numparse_decimal(text, v)) { /* a plain finite decimal, nothing else */
        fprintf(stderr, "slewlife: error: %s '%s': a finite decimal number is needed\n", opt, text);
        return 0;
    }
    return 1;
}

typedef struct {
    const char *input, *output, *column, *sn;
    double gate, stress_factor, ultimate, del_slope, del_cycles;
    int residue, method;
    cli_common_t common;
} args_t;

static int parse_args(int argc, char **argv, args_t *a)
{
    cli_getopt_t g;
    cli_getopt_init(&g, &cli_rainflow_command);
    memset(a, 0, sizeof *a);
    a->stress_factor = NAN; /* required with --sn: no silent 1 */
    a->del_slope = 0.0;
    a->del_cycles = 1e7;
    int c;
    optind = 1;
    opterr = 0;
    while ((c = getopt_long(argc, argv, g.shorts, g.longs, NULL)) != -1) {
        const char *name = argv[optind - 1];
        switch (c) {
        case 'o': a->output = optarg; break;
        case 'c': a->column = optarg; break;
        case 's': a->sn = optarg; break;
        case 'g': if (!number_arg(name, optarg, &a->gate)) return 2; break;
        case 'f': if (!number_arg(name, optarg, &a->stress_factor)) return 2; break;
        case 'u': if (!number_arg(name, optarg, &a->ultimate)) return 2; break;
        case 'm': if (!number_arg(name, optarg, &a->del_slope)) return 2; break;
        case 'n': if (!number_arg(name, optarg, &a->del_cycles)) return 2; break;
        case 'r':
            a->residue = sl_rainflow_residue_parse(optarg);
            if (a->residue < 0) return cli_usage_error("rainflow", "--residue %s: use half, discard, full or repeat", optarg);
            break;
        case 'M':
            a->method = sl_rainflow_method_parse(optarg);
            if (a->method < 0) return cli_usage_error("rainflow", "--method %s: use three-point or four-point", optarg);
            break;
        case 'q': a->common.quiet = 1; break;
        case 'v': a->common.verbose = 1; break;
        case 'h': return cli_help(&cli_rainflow_command) == 0 ? -1 : 3;
        default: return cli_option_error("rainflow", c, argv);
        }
    }
    if (optind >= argc)
        return cli_usage_error("rainflow", "%s", "rainflow: SERIES.csv is missing (- reads standard input)");
    if (optind + 1 < argc)
        return cli_usage_error("rainflow", "rainflow: one SERIES.csv only, got also '%s'", argv[optind + 1]);
    a->input = argv[optind];
    if (a->output && strcmp(a->output, "-") == 0)
        a->output = NULL; /* - is standard output, the default */
    if (a->gate < 0.0)
        return cli_usage_error("rainflow", "%s", "--gate: must be >= 0 (a range in the signal's unit)");
    if (a->del_slope < 0.0 || a->del_cycles <= 0.0)
        return cli_usage_error("rainflow", "%s", "--del-slope must be > 0 and --del-cycles > 0");
    if (a->sn && isnan(a->stress_factor))
        return cli_usage_error("rainflow", "--sn %s needs --stress-factor (the stress in MPa per unit of the signal)", a->sn);
    if (isnan(a->stress_factor))
        a->stress_factor = 1.0; /* used by the DEL only, which is in the signal's unit */
    return 0;
}

/* the options of slewlife rainflow: what getopt_long parses, --help prints and slewlife(1) lists */
static const cli_option_t rainflow_options[] = {
    {'o', 'o', "output", "CYCLES.csv", "the cycles (default and -: stdout)"},
    {'c', 0, "column", "NAME", "the column to count"},
    {'g', 0, "gate", "H", "drop reversals smaller than H (default: none)"},
    {'r', 0, "residue", "POLICY", "half (ASTM, default), discard, full or repeat"},
    {'M', 0, "method", "METHOD", "three-point (ASTM 5.4.4, default) or four-point"},
    {'s', 0, "sn", "CURVE", "S-N curve FAMILY:FAT (e.g. EN1993-1-9:71) for Miner damage"},
    {'f', 0, "stress-factor", "F", "stress per unit of the signal, MPa"},
    {'u', 0, "ultimate", "SU", "ultimate strength for Goodman's correction, MPa"},
    {'m', 0, "del-slope", "M", "slope of the damage-equivalent load"},
    {'n', 0, "del-cycles", "N", "cycles of the damage-equivalent load (default 1e7)"},
    {0, 0, NULL, NULL, NULL}};

const cli_command_t cli_rainflow_command = {
    "rainflow", "[OPTIONS] SERIES.csv",
    "  Rainflow-count one column of a CSV (ASTM E1049-85); the cycles as CSV\n"
    "  (from,to,range,mean,count,start,end), a summary on stderr.\n",
    rainflow_options, 28, 0};

int cli_rainflow(int argc, char **argv)
{
    args_t a;
    int rc = parse_args(argc, argv, &a); /* argv[0] is the command's name */
    if (rc)
        return rc < 0 ? 0 : rc; /* -1: the help was printed */
    sl_diag_t diag;
    sl_diag_clear(&diag);
    sl_fatigue_t fatigue;
    sl_sn_curve_t curve;
    int with_damage = a.sn || a.del_slope > 0.0;
    if (a.sn && sl_sn_parse(&curve, a.sn, &diag) != SL_OK) {
        cli_error(&diag);
        return 2;
    }
    if (!a.sn) /* DEL only: a dummy curve, the damage is not printed */
        sl_sn_basquin(&curve, 1.0, 1.0, 3.0, NULL);
    if (with_damage && sl_fatigue_init(&fatigue, &curve, a.stress_factor, a.ultimate,
                                       a.del_slope > 0.0 ? a.del_slope : curve.m1, &diag) != SL_OK) {
        cli_error(&diag);
        return 2;
    }
    sl_series_t *series = sl_series_open(a.input, a.column, &diag);
    if (!series) {
        cli_error(&diag);
        return sl_status_exit_code(diag.status);
    }
    sl_output_t out = {0};
    sl_outset_t *set = NULL;
    FILE *fp = stdout;
    if (a.output) {
        if (!(set = sl_outset_new(&diag)) || sl_outset_protect(set, a.input, &diag) != SL_OK ||
            sl_output_open(&out, set, a.output, &diag) != SL_OK) {
            cli_error(&diag);
            sl_outset_free(set);
            sl_series_close(series);
            return sl_status_exit_code(diag.status);
        }
        fp = out.fp;
    }
    cycle_sink_t sink = {fp, with_damage ? &fatigue : NULL};
    sl_rainflow_options_t opt = sl_rainflow_default_options();
    opt.method = (sl_rainflow_method_t)a.method;
    opt.residue = (sl_rainflow_residue_t)a.residue;
    opt.gate = a.gate;
    opt.sink = write_cycle;
    opt.sink_ctx = &sink;
    int rst;
    sl_rainflow_t *rf = sl_rainflow_new(&opt, &rst);
    fprintf(fp, "from,to,range,mean,count,start,end\n");
    double buf[8192];
    size_t n;
    int st = rf ? SL_OK : sl_diag_set(&diag, SL_ENOMEM, a.input, 0, "rainflow counter: out of memory");
    while (st == SL_OK && (st = sl_series_read(series, buf, 8192, &n, &diag)) == SL_OK && n > 0)
        if (sl_rainflow_feed(rf, buf, n) != SL_RAINFLOW_OK)
            st = sl_diag_set(&diag, SL_EINTERNAL, a.input, sl_series_line(series), "rainflow counter failed");
    if (st == SL_OK && sl_rainflow_finish(rf) != SL_RAINFLOW_OK)
        st = sl_diag_set(&diag, SL_ENOMEM, a.input, 0, "rainflow counter: out of memory");
    if (st == SL_OK && a.output)
        st = sl_output_commit(&out, &diag);
    else if (a.output)
        sl_output_abort(&out);
    else if (st == SL_OK && (fflush(stdout) != 0 || ferror(stdout)))
        st = sl_diag_set(&diag, SL_EIO, "stdout", 0, "write error");
    if (st == SL_OK && set)
        st = sl_outset_publish(set, &diag);
    sl_outset_free(set);
    if (st != SL_OK) {
        cli_error(&diag);
    } else if (!a.common.quiet) { /* the summary: notes on stderr, so stdout carries only the CSV */
        const sl_rainflow_stats_t *s = sl_rainflow_stats(rf);
        const char *col = sl_series_column(series);
        fprintf(stderr, "slewlife: note: %s column %zu%s%s%s: %llu samples, %llu reversals, "
                "%.0f full and %.0f half cycles, largest range %.6g\n", a.input, sl_series_column_index(series),
                col[0] ? " '" : "", col, col[0] ? "'" : "", (unsigned long long)s->samples,
                (unsigned long long)s->reversals, s->full_cycles, s->half_cycles, s->max_range);
        fprintf(stderr, "slewlife: note: counting %s, residue %s, hysteresis gate %g%s\n",
                sl_rainflow_method_name(opt.method), sl_rainflow_residue_name(opt.residue), a.gate,
                a.gate > 0.0 ? " (reversals smaller than the gate dropped)" : " (none)");
        if (a.sn)
            fprintf(stderr, "slewlife: note: damage %.6g (Palmgren-Miner, %s, stress factor %g%s)\n",
                    fatigue.damage, curve.name, a.stress_factor, a.ultimate > 0.0 ? ", Goodman" : "");
        if (with_damage)
            fprintf(stderr, "slewlife: note: damage-equivalent load range %.6g (slope m = %g, %g cycle%s)\n",
                    sl_fatigue_del(&fatigue, a.del_cycles), fatigue.del_slope, a.del_cycles,
                    a.del_cycles == 1.0 ? "" : "s");
    }
    sl_rainflow_free(rf);
    sl_series_close(series);
    return sl_status_exit_code(st);
}
