/* SPDX-License-Identifier: Apache-2.0 */
/* run_state.c — a run from merged analysis states (run_state.h). */
#include "run_state.h"
#include "sizing_acc.h"

#include <stdlib.h>
#include <string.h>

/* the run's cycle results, damage array and candidates, begun for a merge */
static int merge_begin(sl_run_t *run, double **damage, sl_diag_t *diag)
{
    sl_dutycycle_t *d = run->owned; /* a merge may rewrite the case (the fleet's shares) */
    if (!d)
        return sl_diag_set(diag, SL_EINTERNAL, NULL, 0, "a merge needs a run that owns its case (sl_run_take_case)");
    run->chosen = -1;
    run->shown = -1;
    run->cylinders_in_pass = 0; /* states do not carry the cylinders: sl_run_finish computes them */
    size_t nc = d->n_cycles ? d->n_cycles : 1;
    run->cycle = calloc(nc, sizeof *run->cycle);
    *damage = calloc(d->n_details * nc + 1, sizeof **damage);
    int rc = run->cycle && *damage ? SL_OK : sl_diag_set(diag, SL_ENOMEM, d->path, 0, "out of memory");
    if (rc == SL_OK && d->n_bearings > 0) {
        run->sizing = calloc(d->n_bearings, sizeof *run->sizing);
        if (!run->sizing)
            rc = sl_diag_set(diag, SL_ENOMEM, d->path, 0, "out of memory");
        for (size_t b = 0; rc == SL_OK && b < d->n_bearings; b++)
            rc = sl_sizing_begin(d, &d->bearing[b], &run->sizing[b], diag);
    }
    return rc;
}

int sl_run_merge_states(sl_run_t *run, sl_state_t *st, const char *const *names, size_t n, sl_diag_t *diag)
{
    double *damage = NULL;
    int rc = merge_begin(run, &damage, diag);
    if (rc == SL_OK)
        rc = sl_state_merge(st, names, n, run->owned, run->cycle, run->sizing, damage, diag);
    if (rc == SL_OK) /* as sl_run_compute_with after its passes */
        rc = sl_run_finish(run, damage, diag);
    free(damage);
    return rc;
}

int sl_run_merge_files(sl_run_t *run, const char *const *paths, size_t n, sl_diag_t *diag)
{
    double *damage = NULL;
    sl_state_merge_t m;
    memset(&m, 0, sizeof m);
    int rc = merge_begin(run, &damage, diag);
    if (rc == SL_OK)
        rc = sl_state_merge_begin(&m, run->owned, diag);
    for (size_t i = 0; rc == SL_OK && i < n; i++) /* one state in memory at a time, folded in */
        rc = sl_state_merge_read(&m, paths[i], diag);
    if (rc == SL_OK)
        rc = sl_state_merge_end(&m, run->cycle, run->sizing, damage, diag);
    sl_state_merge_clear(&m);
    if (rc == SL_OK)
        rc = sl_run_finish(run, damage, diag);
    free(damage);
    return rc;
}
