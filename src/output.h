/* output.h — output files that appear complete or not at all.
 *
 * Every output is written to a temporary file in the folder of its final path and renamed
 * into place only by sl_output_commit; sl_output_abort (or a failed commit) removes the
 * temporary file, so a failed run leaves any earlier output untouched.
 */
#ifndef SL_OUTPUT_H
#define SL_OUTPUT_H

#include <stdio.h>

#include "status.h"

typedef struct {
    FILE *fp;           /* write here */
    char path[4096];    /* final path */
    char temp[4096];    /* temporary path beside it */
} sl_output_t;

/* Open a temporary file for path.  Refuses a path that names an existing input file given
 * in inputs (n_inputs paths, may be 0): an input is never overwritten. */
int sl_output_open(sl_output_t *out, const char *path, const char *const *inputs, size_t n_inputs,
                   sl_diag_t *diag);

/* Flush, close and rename into place.  On any error the temporary file is removed. */
int sl_output_commit(sl_output_t *out, sl_diag_t *diag);

/* Close and remove the temporary file.  Safe on an output that was never opened. */
void sl_output_abort(sl_output_t *out);

/* 1 when a and b name the same existing file. */
int sl_output_same_file(const char *a, const char *b);

#endif
