/* SPDX-License-Identifier: Apache-2.0 */
/* output.h — output files that appear complete, together, or not at all.
 *
 * The outputs of one command form a set (sl_outset_t).  Each output is written to a temporary
 * file in the folder of its final path; sl_output_commit closes it, and only
 * sl_outset_publish renames every committed output of the set into place, so a run that fails
 * anywhere (a full disk under the PDF, a NaN in the JSON) leaves none of its outputs and every
 * earlier output untouched.  sl_outset_free removes what was not published.
 *
 * What the set refuses or handles:
 *   - an output that is one of the set's inputs (sl_outset_protect, compared by device and
 *     inode, so any path length, link or spelling of the same file is caught);
 *   - two outputs of the set that are the same file;
 *   - an existing output that is a symbolic link: the file it points to is replaced, the link
 *     stays (a dangling link is refused);
 *   - an existing output that is a character device or a FIFO (/dev/null, /dev/stdout, a
 *     pipe): written in place, never replaced by a regular file; a FIFO without a reader is
 *     refused rather than waited for; a directory, socket or block device is refused.
 * sl_output_cleanup_on_signals() makes SIGINT, SIGTERM, SIGHUP and SIGPIPE remove every
 * temporary file before the process dies (the one piece of process-wide state here: the list
 * of temporary paths a signal handler must see).  A process killed outright (SIGKILL) cannot
 * remove its temporaries: a later set removes them from the folder it writes to before it
 * creates its own, by their exact name (".slewlife-" and six letters or digits), when they
 * are regular files of the user's own and were last modified over a minute before the later
 * run began; nothing else is touched, nor any other folder.
 */
#ifndef SL_OUTPUT_H
#define SL_OUTPUT_H

#include <stdio.h>

#include "status.h"

typedef struct sl_outset sl_outset_t;

typedef struct {
    FILE *fp;            /* write here */
    sl_outset_t *set;    /* the set it belongs to */
    size_t slot;         /* its entry in the set */
} sl_output_t;

/* A new, empty set of outputs; NULL (diag filled) when out of memory. */
sl_outset_t *sl_outset_new(sl_diag_t *diag);

/* Remove every temporary file of the set that was not published, and free it.  NULL is a
 * no-op. */
void sl_outset_free(sl_outset_t *set);

/* Record an input file that no output of the set may overwrite.  A path that does not
 * exist is ignored (it cannot be overwritten). */
int sl_outset_protect(sl_outset_t *set, const char *input, sl_diag_t *diag);

/* Rename every committed output into place (outputs written in place need nothing).  Fails
 * (SL_EINTERNAL) when an output of the set is still open. */
int sl_outset_publish(sl_outset_t *set, sl_diag_t *diag);

/* The number of outputs in the set, and the final path of output k as the caller gave it. */
size_t sl_outset_count(const sl_outset_t *set);
const char *sl_outset_path(const sl_outset_t *set, size_t k);

/* List the committed output path last in the set, as if it were opened now: the order sl_outset_path
 * gives (and the results file lists), for an output written before the ones it is listed after (a
 * full-rate CSV written while the samples stream).  SL_EINTERNAL when path is no committed output of
 * the set, or an output after it is still open. */
int sl_outset_list_last(sl_outset_t *set, const char *path, sl_diag_t *diag);

/* Open an output of the set for path (see the rules above). */
int sl_output_open(sl_output_t *out, sl_outset_t *set, const char *path, sl_diag_t *diag);

/* Flush and close it; it is published with its set.  On a write error (a full disk, a file
 * size limit) the temporary file is removed and SL_EIO names the output. */
int sl_output_commit(sl_output_t *out, sl_diag_t *diag);

/* Close it and remove its temporary file.  Safe on an output that was never opened. */
void sl_output_abort(sl_output_t *out);

/* Remove the temporary files of every set when SIGINT, SIGTERM, SIGHUP or SIGPIPE arrives,
 * then die of the signal as before.  Called once by main. */
void sl_output_cleanup_on_signals(void);

/* Copy src into dst (size bytes, always terminated) as valid UTF-8: every byte that does not
 * belong to a well-formed UTF-8 sequence becomes U+FFFD.  For names written into outputs (a
 * file name need not be UTF-8; JSON and the PDF must be).  Returns dst. */
char *sl_output_utf8(char *dst, size_t size, const char *src);

#endif
