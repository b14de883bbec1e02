/* SPDX-License-Identifier: Apache-2.0 */
/* slewlife.c — the opaque result of slewlife.h over the run (analysis/run.h) and its outputs
 * (run_outputs.h): it holds one computed run and the case's path, and reads both. */
#include "slewlife.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "output.h"
#include "run.h"
#include "run_outputs.h"

struct sl_result {
    sl_run_t run;
    char *path; /* the case as the caller named it */
};

sl_result_t *sl_result_compute(const char *path, sl_diag_t *diag)
{
    sl_diag_clear(diag);
    if (!path) {
        sl_diag_set(diag, SL_EINVAL, NULL, 0, "sl_result_compute: no case path");
        return NULL;
    }
    sl_result_t *r = calloc(1, sizeof *r);
    if (!r || !(r->path = strdup(path))) {
        free(r);
        sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
        return NULL;
    }
    r->run.chosen = -1;
    sl_dutycycle_t dc;
    if (sl_dutycycle_load(path, &dc, diag) != SL_OK || sl_run_compute(&r->run, &dc, diag) != SL_OK) {
        sl_result_free(r); /* the run took the case over, also on failure */
        return NULL;
    }
    return r;
}

void sl_result_free(sl_result_t *r)
{
    if (!r)
        return;
    sl_run_clear(&r->run);
    free(r->path);
    free(r);
}

int sl_result_verdict(const sl_result_t *r) { return sl_run_verdict(&r->run); }

size_t sl_result_candidates(const sl_result_t *r) { return r->run.sizing ? r->run.dc->n_bearings : 0; }

const char *sl_result_candidate(const sl_result_t *r, size_t k)
{
    return k < sl_result_candidates(r) ? r->run.dc->bearing[k].name : NULL;
}

long sl_result_chosen(const sl_result_t *r) { return r->run.sizing ? (long)r->run.chosen : -1; }

size_t sl_result_checks(const sl_result_t *r, size_t k)
{
    return k < sl_result_candidates(r) ? r->run.sizing[k].n_checks : 0;
}

int sl_result_check(const sl_result_t *r, size_t k, size_t i, sl_check_view_t *out)
{
    if (i >= sl_result_checks(r, k))
        return SL_EINVAL;
    const sl_sizing_t *s = &r->run.sizing[k];
    const sl_check_t *c = &s->check[i];
    *out = (sl_check_view_t){.id = c->id, .name = c->name, .unit = c->unit, .value = c->value,
                             .limit = c->limit, .utilisation = c->utilisation, .pass = c->pass && !c->not_verified,
                             .not_verified = c->not_verified, .in_verdict = !c->cross_check, .basis = c->basis};
    return SL_OK;
}

int sl_result_write(const sl_result_t *r, const char *base, sl_diag_t *diag)
{
    sl_diag_clear(diag);
    size_t n = base ? strlen(base) : 0;
    char *pdf = n ? malloc(n + 6) : NULL, *json = n ? malloc(n + 6) : NULL;
    int st = n ? SL_OK : sl_diag_set(diag, SL_EINVAL, r->path, 0, "sl_result_write: no output base");
    if (st == SL_OK && (!pdf || !json))
        st = sl_diag_set(diag, SL_ENOMEM, r->path, 0, "out of memory");
    sl_outset_t *set = NULL;
    if (st == SL_OK) {
        snprintf(pdf, n + 6, "%s.pdf", base);
        snprintf(json, n + 6, "%s.json", base);
        if (!(set = sl_outset_new(diag)))
            st = diag->status;
    }
    if (st == SL_OK) /* nothing the case reads may be overwritten */
        st = sl_run_protect_inputs(set, r->path, r->run.dc, diag);
    sl_run_names_t names = {.base = base, .pdf = pdf, .json = json, .input_name = r->path, .version = SLEWLIFE_VERSION};
    if (st == SL_OK)
        st = sl_run_write(&r->run, &names, set, diag);
    if (st == SL_OK)
        st = sl_run_publish(set, &names, diag);
    sl_outset_free(set); /* removes whatever was not published */
    free(pdf);
    free(json);
    return st;
}
