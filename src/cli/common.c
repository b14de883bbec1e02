/* SPDX-License-Identifier: Apache-2.0 */
/* common.c — the helpers every command of the command line shares (cli.h): diagnostics and
 * usage errors, help, the protection of a case's inputs, the names of the outputs and the
 * verdict lines of a run.  Only the command line prints. */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

const char cli_exit_text[] =
    "exit status: 0 ok, 1 a check failed, 2 bad input or usage, 3 file error, 4 internal error\n"
    "environment: SOURCE_DATE_EPOCH fixes the report's date (reports are then byte-identical)\n"
    "manual: man slewlife\n";

void cli_error(const sl_diag_t *d)
{
    if (d->file[0] && d->line > 0)
        fprintf(stderr, "slewlife: %s:%ld: error: %s\n", d->file, d->line, d->message);
    else if (d->file[0])
        fprintf(stderr, "slewlife: %s: error: %s\n", d->file, d->message);
    else
        fprintf(stderr, "slewlife: error: %s\n", d->message);
}

int cli_option_error(const char *cmd, int c, char **argv)
{
    const char *given = optind > 0 ? argv[optind - 1] : "?";
    if (c == ':')
        fprintf(stderr, "slewlife: error: %s: option '%s' needs a value\n", cmd, given);
    else if (optopt)
        fprintf(stderr, "slewlife: error: %s: unknown option '-%c'\n", cmd, optopt);
    else
        fprintf(stderr, "slewlife: error: %s: unknown option '%s'\n", cmd, given);
    fprintf(stderr, "(slewlife %s --help lists its options)\n", cmd);
    return 2;
}

/* ---- the option tables ------------------------------------------------------------------ */

const cli_option_t cli_common_options[] = {
    {'q', 'q', "quiet", NULL, "no summary lines, only warnings and errors"},
    {'v', 'v', "verbose", NULL, "notes on what was computed, and how long it took"},
    {'h', 'h', "help", NULL, "this text"},
    {0, 0, NULL, NULL, NULL}};

static void getopt_add(cli_getopt_t *g, size_t *n, size_t *k, const cli_option_t *o)
{
    if (*n >= CLI_OPTIONS_MAX) {
        fprintf(stderr, "slewlife: internal error: more than %d options\n", CLI_OPTIONS_MAX);
        exit(4);
    }
    g->longs[*n] = (struct option){o->name, o->value ? required_argument : no_argument, NULL, o->key};
    (*n)++;
    if (o->letter) {
        g->shorts[(*k)++] = o->letter;
        if (o->value)
            g->shorts[(*k)++] = ':';
    }
}

void cli_getopt_init(cli_getopt_t *g, const cli_command_t *cmd)
{
    size_t n = 0, k = 0;
    memset(g, 0, sizeof *g);
    g->shorts[k++] = ':'; /* a missing value returns ':' */
    for (const cli_option_t *o = cmd->options; o && o->name; o++)
        getopt_add(g, &n, &k, o);
    for (const cli_option_t *o = cli_common_options; o->name; o++)
        getopt_add(g, &n, &k, o);
}

/* the columns text takes on a terminal: UTF-8 continuation bytes take none */
static int text_width(const char *text)
{
    int w = 0;
    for (const unsigned char *p = (const unsigned char *)text; *p; p++)
        w += (*p & 0xC0) != 0x80;
    return w;
}

/* one option's line(s): "  -o, --output=VALUE" (and the options that share its line), its help
 * from column on, each further line of the help indented to column */
static void option_print(FILE *out, const cli_option_t *o, int column)
{
    char spelling[256];
    int n = 0;
    if (o->letter)
        n = snprintf(spelling, sizeof spelling, "  -%c, ", o->letter);
    else
        n = snprintf(spelling, sizeof spelling, "      ");
    for (const cli_option_t *p = o; p == o || (p->name && !p->help); p++)
        n += snprintf(spelling + n, sizeof spelling - (size_t)n, "%s--%s%s%s", p == o ? "" : " ", p->name,
                      p->value ? "=" : "", p->value ? p->value : "");
    fputs(spelling, out);
    for (int w = text_width(spelling); w < column; w++)
        fputc(' ', out);
    for (const char *h = o->help; *h; h++) {
        fputc(*h, out);
        if (*h == '\n')
            fprintf(out, "%*s", column, "");
    }
    fputc('\n', out);
}

void cli_usage_print(FILE *out, const cli_command_t *cmd)
{
    fprintf(out, "usage: slewlife %s %s\n", cmd->name, cmd->operands);
    fputs(cmd->about, out);
    for (const cli_option_t *o = cmd->options; o && o->name; o++)
        if (o->help)
            option_print(out, o, cmd->column);
    if (cmd->list_common) {
        for (const cli_option_t *o = cli_common_options; o->name; o++)
            option_print(out, o, cmd->column);
        return;
    }
    fputs(" ", out);
    for (const cli_option_t *o = cli_common_options; o->name; o++)
        fprintf(out, " -%c, --%s%s", o->letter, o->name, o[1].name ? " " : "\n");
}

int cli_help(const cli_command_t *cmd)
{
    cli_usage_print(stdout, cmd);
    fputs("\n", stdout);
    fputs(cli_exit_text, stdout);
    return 0;
}

int cli_usage_error(const char *cmd, const char *fmt, const char *arg)
{
    fprintf(stderr, "slewlife: error: ");
    fprintf(stderr, fmt, arg);
    if (cmd)
        fprintf(stderr, "\n(slewlife %s --help lists its options)\n", cmd);
    else
        fprintf(stderr, "\n(slewlife --help lists the commands)\n");
    return 2;
}

void cli_print_warnings(const sl_dutycycle_t *dc)
{
    for (size_t w = 0; w < dc->n_warnings; w++)
        fprintf(stderr, "slewlife: %s: warning: %s\n", dc->path, dc->warning[w]);
}

int cli_load_case(const char *input, sl_dutycycle_t *dc, sl_diag_t *diag)
{
    int st = sl_dutycycle_load(input, dc, diag);
    if (st != SL_OK) {
        cli_error(diag);
        return sl_status_exit_code(st);
    }
    cli_print_warnings(dc);
    return 0;
}

/* ---- the names of the outputs ---------------------------------------------------------- */

/* The base of a case's outputs (path without extension, malloc'ed): -o without .pdf, else
 * reports/NAME for CASE = .../NAME.xml. */
char *cli_output_base(const char *input, const char *pdf_path)
{
    const char *b = pdf_path;
    size_t n;
    if (pdf_path) {
        n = strlen(pdf_path);
        if (n > 4 && strcmp(pdf_path + n - 4, ".pdf") == 0)
            n -= 4;
    } else {
        const char *slash = strrchr(input, '/');
        b = slash ? slash + 1 : input;
        n = strlen(b);
        if (n > 4 && strcmp(b + n - 4, ".xml") == 0)
            n -= 4;
    }
    size_t size = n + sizeof "reports/";
    char *base = malloc(size);
    if (base)
        snprintf(base, size, "%s%.*s", pdf_path ? "" : "reports/", (int)n, b);
    return base;
}

char *cli_default_base(const char *input)
{
    return cli_output_base(input, NULL);
}

char *cli_with_suffix(const char *base, const char *suffix)
{
    size_t size = strlen(base) + strlen(suffix) + 1;
    char *p = malloc(size);
    if (p)
        snprintf(p, size, "%s%s", base, suffix);
    return p;
}

/* ---- the verdict ------------------------------------------------------------------------ */

/* Print the verdict lines of a finished run (to out); SL_ECHECK when a check failed. */
int cli_print_verdict(FILE *out, const char *input, const sl_run_t *run, const char *pdf, const char *json,
                      int quiet)
{
    const sl_dutycycle_t *dc = run->dc;
    if (quiet)
        return sl_run_verdict(run);
    if (json)
        fprintf(out, "%s: report %s, results %s\n", input, pdf, json);
    else
        fprintf(out, "%s: report %s (a device or stdout: no JSON or CSVs beside it; --json names one)\n", input, pdf);
    if (run->sizing && run->chosen >= 0 && run->sizing[run->chosen].n_not_verified > 0) {
        const sl_sizing_t *s = &run->sizing[run->chosen];
        fprintf(out, "%s: bearing %s passes every check that could be made, but is NOT VERIFIED (no candidate with "
                "the data for every check passes):\n", input, dc->bearing[run->chosen].name);
        for (size_t k = 0; k < s->n_checks; k++)
            if (s->check[k].not_verified)
                fprintf(out, "%s:   %s: %s\n", input, s->check[k].name, s->check[k].basis);
    } else if (run->sizing && run->chosen >= 0)
        fprintf(out, "%s: bearing %s passes every check (%s)\n", input, dc->bearing[run->chosen].name,
                run->sizing[run->chosen].ratings.from_geometry ? "pre-sizing: ratings from geometry" : "maker's ratings");
    else if (run->sizing)
        fprintf(out, "%s: no candidate bearing passes every check\n", input);
    for (size_t d = 0; run->has_structure && d < run->structure.n_checks; d++)
        if (run->structure.check[d].not_verified)
            fprintf(out, "%s: %s: %s\n", input, run->structure.check[d].name, run->structure.check[d].basis);
        else if (!run->structure.check[d].pass)
            fprintf(out, "%s: %s: %.3g over the target life exceeds 1\n", input, run->structure.check[d].name,
                    run->structure.check[d].value);
    for (size_t k = 0; k < run->hydraulics.n_checks; k++) /* a cylinder beyond its relief pressure */
        if (run->hydraulics.check[k].not_verified)
            fprintf(out, "%s: %s: %s\n", input, run->hydraulics.check[k].name,
                    run->hydraulics.check[k].basis);
        else if (!run->hydraulics.check[k].pass)
            fprintf(out, "%s: %s: %.4g MPa exceeds the relief pressure %.4g MPa\n", input,
                    run->hydraulics.check[k].name, run->hydraulics.check[k].value * 1e-6,
                    run->hydraulics.check[k].limit * 1e-6);
    return sl_run_verdict(run);
}
