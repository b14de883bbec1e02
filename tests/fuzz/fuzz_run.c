/* SPDX-License-Identifier: Apache-2.0 */
/* fuzz_run.c — libFuzzer target: the whole pipeline of `slewlife run`, report included.
 * Any bytes through the duty-cycle loader; whatever loads (at most 2000 samples in all
 * cycles, to keep each run short) is computed, sized and written — loads and drive CSVs,
 * tables, the PDF and the JSON — into a scratch folder, as one output set that is
 * published.  Must never crash, leak, hang (every loop over ticks, bins and pages must end)
 * or write a non-finite number into the JSON; refusals are fine. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dutycycle.h"
#include "output.h"
#include "run_outputs.h"

static char scratch[4096];

/* one scratch folder for the whole fuzzing session, in $TMPDIR (run.sh: its own folder) */
static const char *scratch_folder(void)
{
    if (!scratch[0]) {
        const char *tmp = getenv("TMPDIR");
        snprintf(scratch, sizeof scratch, "%s/slewlife-fuzz-XXXXXX", tmp && tmp[0] ? tmp : "/tmp");
        if (!mkdtemp(scratch))
            abort();
    }
    return scratch;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    sl_dutycycle_t dc;
    sl_diag_t diag;
    if (sl_dutycycle_load_buffer((const char *)data, size, "fuzz.xml", &dc, &diag) != SL_OK)
        return 0;
    size_t samples = 0;
    for (size_t c = 0; c < dc.n_cycles; c++)
        samples += sl_cycle_sample_count(&dc.cycle[c]);
    if (samples > 2000) {
        sl_dutycycle_clear(&dc);
        return 0;
    }
    sl_run_t run;
    memset(&run, 0, sizeof run);
    char base[128], pdf[160], json[160];
    snprintf(base, sizeof base, "%s/r", scratch_folder());
    snprintf(pdf, sizeof pdf, "%s.pdf", base);
    snprintf(json, sizeof json, "%s.json", base);
    sl_run_names_t names = {.base = base, .pdf = pdf, .json = json, .input_name = "fuzz.xml", .version = "fuzz"};
    sl_outset_t *set = sl_outset_new(&diag);
    sl_run_csv_t *csv = set ? sl_run_csv_new(&names, set, &diag) : NULL; /* the full-rate CSVs ride the pass */
    sl_run_options_t o = {.sink = sl_run_csv_sink(csv)};
    int st = csv ? sl_run_compute_with(&run, &dc, &o, &diag) : SL_ENOMEM;
    if (!csv)
        sl_dutycycle_clear(&dc);
    if (st != SL_OK) {
        sl_run_csv_free(csv);
        sl_outset_free(set);
        set = NULL;
        csv = NULL;
    }
    if (set && sl_run_write(&run, &names, set, &diag) == SL_OK)
        sl_run_publish(set, &names, &diag);
    else if (set && diag.status == SL_EINTERNAL) {
        /* an internal error (a NaN in the JSON, a cairo status) is a finding: say which */
        fprintf(stderr, "fuzz_run: internal error: %s:%lu: %s\n", diag.file, (unsigned long)diag.line,
                diag.message);
        abort();
    }
    sl_run_csv_free(csv);
    sl_outset_free(set);
    sl_run_clear(&run);
    return 0;
}
