/* SPDX-License-Identifier: Apache-2.0 */
/* cli.h — the helpers shared by the files of the command line (common.c, used by main.c and
 * every cli_*.c) and their commands.
 * Only the command line prints. */
#ifndef SL_CLI_H
#define SL_CLI_H

#include <getopt.h>
#include <stdio.h>

#include "status.h"

/* Print a diagnostic as "slewlife: FILE:LINE: error: message" on stderr. */
void cli_error(const sl_diag_t *diag);

/* The exit statuses, the environment and the manual, printed after every command's help. */
extern const char cli_exit_text[];

/* Print a usage error (fmt has one %s for arg), pointing to the help of command cmd (NULL: to the
 * general help, which lists the commands), and return exit status 2. */
int cli_usage_error(const char *cmd, const char *fmt, const char *arg);

/* The options every command takes: -q/--quiet, -v/--verbose, -h/--help. */
typedef struct {
    int quiet;     /* no summary or notes, only warnings and errors */
    int verbose;   /* notes on what was computed and how long it took */
} cli_common_t;

/* After getopt_long returned ':' or '?': print what was wrong with the option of command
 * cmd (argv as given to getopt_long) and return exit status 2. */
int cli_option_error(const char *cmd, int c, char **argv);

/* ---- the option tables: what getopt_long parses, --help prints and slewlife(1) lists ------- */

/* One option of a command.  src/cli/manpages.py reads the tables through --help (cmd). */
typedef struct {
    int key;            /* what getopt_long returns for it: the short letter, or a code of its own */
    char letter;        /* the short option (-o), or 0 */
    const char *name;   /* the long option (--output) */
    const char *value;  /* the name of its value (REPORT.pdf), or NULL for a switch */
    const char *help;   /* its help, lines separated by '\n'; NULL: shown on the line of the one before */
} cli_option_t;

/* One command: its usage line, the lines under it and its options. */
typedef struct {
    const char *name;            /* run */
    const char *operands;        /* what follows the name on the usage line */
    const char *about;           /* the lines under the usage line, each ending in '\n' */
    const cli_option_t *options; /* its own options, ended by a NULL name; -q, -v, -h follow */
    int column;                  /* the column the help of an option starts in */
    int list_common;             /* 1: -q, -v, -h each on a line with its help; 0: together on one */
} cli_command_t;

/* -q/--quiet, -v/--verbose, -h/--help: the options every command takes after its own. */
extern const cli_option_t cli_common_options[];

#define CLI_OPTIONS_MAX 32
/* getopt_long's arguments for a command, made from its table. */
typedef struct {
    struct option longs[CLI_OPTIONS_MAX + 1]; /* its options, then the common ones, then zeros */
    char shorts[2 * CLI_OPTIONS_MAX + 2];     /* ":o:qvh": a leading ':', a letter (':' if it takes a value) */
} cli_getopt_t;

/* Fill g from cmd's table (an internal error, exit 4, if the table is too long). */
void cli_getopt_init(cli_getopt_t *g, const cli_command_t *cmd);

/* Print cmd's usage: the usage line, the lines under it and one line an option. */
void cli_usage_print(FILE *out, const cli_command_t *cmd);

/* Print a command's usage and the exit statuses to stdout and return 0 (help asked for). */
int cli_help(const cli_command_t *cmd);

/* The default base of a command's outputs, reports/NAME for CASE = .../NAME.xml (malloc'ed;
 * NULL when out of memory): shared by run, sweep and envelope. */
char *cli_default_base(const char *input);

/* The base of a case's outputs (path without extension, malloc'ed): pdf_path without .pdf,
 * or when pdf_path is NULL, cli_default_base(input). */
char *cli_output_base(const char *input, const char *pdf_path);

/* base followed by suffix (malloc'ed; NULL when out of memory). */
char *cli_with_suffix(const char *base, const char *suffix);

/* The options of slewlife rainflow. */
extern const cli_command_t cli_rainflow_command;

/* slewlife rainflow SERIES.csv [...] (argv[0] is "rainflow"): returns the exit status. */
int cli_rainflow(int argc, char **argv);

/* The options of slewlife sweep, and the command (cli_sweep.c; argv[0] is "sweep"). */
extern const cli_command_t cli_sweep_command;
int cli_sweep(int argc, char **argv);

/* The options of slewlife distribution, and the command (cli_distribution.c; argv[0] is
 * "distribution"). */
extern const cli_command_t cli_distribution_command;
int cli_distribution(int argc, char **argv);
/* ---- analysis states (cli_merge.c) ---- */

#include "output.h"
#include "run_outputs.h"

/* Print a loaded case's warnings on stderr ("slewlife: CASE: warning: ..."). */
void cli_print_warnings(const sl_dutycycle_t *dc);

/* Load the case at input (sl_dutycycle_load) and print its warnings: 0; or the exit status of
 * its failure, the error printed (dc then holds nothing). */
int cli_load_case(const char *input, sl_dutycycle_t *dc, sl_diag_t *diag);


/* The options of `run` that write an analysis state. */
#define CLI_STATE_MAX_CYCLES 64
enum { CLI_OPT_STATE = 1001, CLI_OPT_PIECE, CLI_OPT_CYCLE, CLI_OPT_MACHINE, CLI_OPT_HOURS };
typedef struct {
    const char *path;           /* --state=FILE */
    size_t part, parts;         /* --piece=I/N: part I - 1 of N (parts 0: not given) */
    const char *cycle[CLI_STATE_MAX_CYCLES]; /* --cycle=NAME: only these cycles */
    size_t n_cycles;
    const char *machine;        /* --machine=NAME */
    double hours;               /* --hours=H (0: not given) */
} cli_state_options_t;

/* Take option c (CLI_OPT_*) with its argument: 0, or the exit status of a usage error. */
int cli_state_option(cli_state_options_t *o, int c, const char *arg);
/* 0, or the usage error's status when state options come without --state. */
int cli_state_check(const cli_state_options_t *o);
/* 1: the state covers part of the case only (--piece of more than one, --cycle): no outputs. */
int cli_state_partial(const cli_state_options_t *o);
/* The run of a loaded case through its analysis state, written to o->path as an output of set
 * (published with it, never left behind when the run fails); takes dc over (as
 * sl_run_compute).  A partial state leaves run with the case only. */
int cli_state_run(sl_run_t *run, const sl_dutycycle_t *dc, const char *input, const cli_state_options_t *o,
                  sl_outset_t *set, sl_diag_t *diag);

/* The verdict lines of a finished run (to out, none when quiet); SL_ECHECK when a check failed. */
int cli_print_verdict(FILE *out, const char *input, const sl_run_t *run, const char *pdf, const char *json, int quiet);

/* The options of slewlife merge, and the command (argv[0] is "merge"). */
extern const cli_command_t cli_merge_command;
int cli_merge(int argc, char **argv);
/* The options of slewlife envelope, and the command (cli_envelope.c; argv[0] is "envelope"). */
extern const cli_command_t cli_envelope_command;
int cli_envelope(int argc, char **argv);

#endif
