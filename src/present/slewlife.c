/* SPDX-License-Identifier: Apache-2.0 */
/* slewlife.c — the opaque case and result of slewlife.h over the loader (dutycycle.h), the run
 * (analysis/run.h) and its outputs (run_outputs.h): a case holds one loaded duty cycle, a result
 * one run that reads it (sl_run_compute_borrowed), and every accessor reads the run. */
#include "slewlife.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dutycycle.h"
#include "output.h"
#include "results.h"
#include "run.h"
#include "run_outputs.h"

struct sl_case {
    sl_dutycycle_t dc;
};

struct sl_result {
    sl_run_t run;         /* reads kase->dc */
    const sl_case_t *kase;
    sl_case_t *own;       /* the case sl_result_compute loaded for it, else NULL */
};

sl_case_t *sl_case_load(const char *path, sl_diag_t *diag)
{
    sl_diag_clear(diag);
    if (!path) {
        sl_diag_set(diag, SL_EINVAL, NULL, 0, "sl_case_load: no case path");
        return NULL;
    }
    sl_case_t *c = malloc(sizeof *c);
    if (!c) {
        sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
        return NULL;
    }
    if (sl_dutycycle_load(path, &c->dc, diag) != SL_OK) { /* dc left empty on failure */
        free(c);
        return NULL;
    }
    return c;
}

void sl_case_free(sl_case_t *c)
{
    if (!c)
        return;
    sl_dutycycle_clear(&c->dc);
    free(c);
}

const char *sl_case_path(const sl_case_t *c) { return c->dc.path; }

size_t sl_case_candidates(const sl_case_t *c) { return c->dc.n_bearings; }

sl_result_t *sl_result_run(const sl_case_t *c, sl_diag_t *diag)
{
    sl_diag_clear(diag);
    if (!c) {
        sl_diag_set(diag, SL_EINVAL, NULL, 0, "sl_result_run: no case");
        return NULL;
    }
    sl_result_t *r = calloc(1, sizeof *r);
    if (!r) {
        sl_diag_set(diag, SL_ENOMEM, c->dc.path, 0, "out of memory");
        return NULL;
    }
    r->kase = c;
    if (sl_run_compute_borrowed(&r->run, &c->dc, NULL, diag) != SL_OK) {
        sl_result_free(r);
        return NULL;
    }
    return r;
}

sl_result_t *sl_result_compute(const char *path, sl_diag_t *diag)
{
    sl_case_t *c = sl_case_load(path, diag);
    sl_result_t *r = c ? sl_result_run(c, diag) : NULL;
    if (!r) {
        sl_case_free(c);
        return NULL;
    }
    r->own = c;
    return r;
}

void sl_result_free(sl_result_t *r)
{
    if (!r)
        return;
    sl_run_clear(&r->run);
    sl_case_free(r->own);
    free(r);
}

int sl_result_verdict(const sl_result_t *r) { return sl_run_verdict(&r->run); }

size_t sl_result_candidates(const sl_result_t *r) { return r->run.sizing ? r->run.dc->n_bearings : 0; }

const char *sl_result_candidate(const sl_result_t *r, size_t k)
{
    return k < sl_result_candidates(r) ? r->run.dc->bearing[k].name : NULL;
}

long sl_result_chosen(const sl_result_t *r) { return r->run.sizing ? (long)r->run.chosen : -1; }

int sl_result_candidate_view(const sl_result_t *r, size_t k, sl_candidate_view_t *out)
{
    if (k >= sl_result_candidates(r))
        return SL_EINVAL;
    const sl_sizing_t *s = &r->run.sizing[k];
    /* the lives in s, as results.c's JSON scales them from hours (3600 s/h) */
    *out = (sl_candidate_view_t){.name = s->bearing->name, .pass = s->pass, .not_verified = s->n_not_verified,
                                 .pitch_diameter = s->bearing->pitch_diameter, .static_safety = s->static_safety,
                                 .smallest_static_safety = s->static_min_id[0] ? s->static_min : NAN,
                                 .equivalent_load = s->equivalent_load,
                                 .l10_life = isfinite(s->l10_hours) ? s->l10_hours * 3600.0 : s->l10_hours,
                                 .lnm_life = isfinite(s->lnm_hours) ? s->lnm_hours * 3600.0 : s->lnm_hours};
    return SL_OK;
}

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
    double scale; /* to the JSON's SI unit */
    const char *unit = sl_results_check_unit(c, &scale);
    *out = (sl_check_view_t){.id = c->id, .name = c->name, .unit = unit, .value = c->value * scale,
                             .limit = c->limit * scale, .utilisation = c->utilisation,
                             .pass = c->pass && !c->not_verified, .not_verified = c->not_verified,
                             .in_verdict = !c->cross_check, .basis = c->basis};
    return SL_OK;
}

int sl_result_write(const sl_result_t *r, const char *base, sl_diag_t *diag)
{
    sl_diag_clear(diag);
    size_t n = base ? strlen(base) : 0;
    char *pdf = n ? malloc(n + 6) : NULL, *json = n ? malloc(n + 6) : NULL;
    int st = n ? SL_OK : sl_diag_set(diag, SL_EINVAL, r->kase->dc.path, 0, "sl_result_write: no output base");
    if (st == SL_OK && (!pdf || !json))
        st = sl_diag_set(diag, SL_ENOMEM, r->kase->dc.path, 0, "out of memory");
    sl_outset_t *set = NULL;
    if (st == SL_OK) {
        snprintf(pdf, n + 6, "%s.pdf", base);
        snprintf(json, n + 6, "%s.json", base);
        if (!(set = sl_outset_new(diag)))
            st = diag->status;
    }
    if (st == SL_OK) /* nothing the case reads may be overwritten */
        st = sl_run_protect_inputs(set, r->kase->dc.path, r->run.dc, diag);
    sl_run_names_t names = {.base = base, .pdf = pdf, .json = json, .input_name = r->kase->dc.path, .version = SLEWLIFE_VERSION};
    sl_run_csv_t *csv = st == SL_OK ? sl_run_csv_new(&names, set, diag) : NULL;
    if (st == SL_OK && !csv)
        st = SL_ENOMEM;
    if (st == SL_OK) /* the full-rate CSVs: the names are known only now, after the run */
        st = sl_run_stream(&r->run, sl_run_csv_sink(csv), diag);
    sl_run_csv_free(csv);
    if (st == SL_OK)
        st = sl_run_write(&r->run, &names, set, diag);
    if (st == SL_OK)
        st = sl_run_publish(set, &names, diag);
    sl_outset_free(set); /* removes whatever was not published */
    free(pdf);
    free(json);
    return st;
}

int sl_result_write_into(const sl_result_t *r, const char *folder, sl_diag_t *diag)
{
    sl_diag_clear(diag);
    if (!folder || !folder[0])
        return sl_diag_set(diag, SL_EINVAL, r->kase->dc.path, 0, "sl_result_write_into: no folder");
    /* folder/NAME for the case .../NAME.xml, as cli_output_base names `run`'s default */
    const char *path = r->kase->dc.path, *slash = strrchr(path, '/'), *name = slash ? slash + 1 : path;
    size_t n = strlen(name);
    if (n > 4 && strcmp(name + n - 4, ".xml") == 0)
        n -= 4;
    size_t size = strlen(folder) + n + 2;
    char *base = malloc(size);
    if (!base)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    snprintf(base, size, "%s/%.*s", folder, (int)n, name);
    int st = sl_result_write(r, base, diag);
    free(base);
    return st;
}
