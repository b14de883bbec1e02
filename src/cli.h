/* cli.h — helpers shared by the files of the command line (main.c, cli_rainflow.c).
 * Only the command line prints. */
#ifndef SL_CLI_H
#define SL_CLI_H

#include "status.h"

/* Print a diagnostic as "slewlife: FILE:LINE: error: message" on stderr. */
void cli_error(const sl_diag_t *diag);

/* Print a usage error (fmt has one %s for arg) and return exit status 2. */
int cli_usage_error(const char *fmt, const char *arg);

/* slewlife rainflow SERIES.csv [...]: returns the exit status. */
int cli_rainflow(int argc, char **argv);

#endif
