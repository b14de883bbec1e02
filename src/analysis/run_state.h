/* SPDX-License-Identifier: Apache-2.0 */
/* run_state.h — a run's figures from merged analysis states (state.h): what `slewlife merge`
 * and `run --state` finish, so that the outputs (run_outputs.h) are those of one run. */
#ifndef SL_RUN_STATE_H
#define SL_RUN_STATE_H

#include "run.h"
#include "state.h"

/* Merge the states st[0..n), read over run->dc (the case, loaded and taken over by sl_run_take_case
 * by the caller), into run: every cycle's result, the candidates' checks and the choice, the
 * structural details.  names: the states' files, for messages.  Release run with
 * sl_run_clear (also on failure); the states are consumed (clear them after). */
int sl_run_merge_states(sl_run_t *run, sl_state_t *st, const char *const *names, size_t n, sl_diag_t *diag);

/* The same from the state files paths[0..n), read one at a time and folded into the merge as
 * they come (sl_state_merge_read: the memory held does not grow with n); the files are best
 * given in the order of their pieces (a piece that comes before the one it follows waits). */
int sl_run_merge_files(sl_run_t *run, const char *const *paths, size_t n, sl_diag_t *diag);

#endif
