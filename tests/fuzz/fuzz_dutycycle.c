/* SPDX-License-Identifier: Apache-2.0 */
/* fuzz_dutycycle.c — libFuzzer target: any bytes through the duty-cycle loader, then for
 * whatever loads (with at most 2000 samples a cycle) the ring-load histories, the sizing of
 * every bearing and the structural details.  Must never crash, leak or hang; refusals are
 * fine. */
#include <stddef.h>
#include <stdint.h>

#include <stdlib.h>

#include "dutycycle.h"
#include "ringload.h"
#include "sizing.h"
#include "sizing_acc.h"

static int stop_early(void *ctx, const sl_ringload_sample_t *s)
{
    (void)ctx;
    return s->index >= 200 ? SL_ECHECK : SL_OK;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    sl_dutycycle_t dc;
    sl_diag_t diag;
    if (sl_dutycycle_load_buffer((const char *)data, size, "fuzz.xml", &dc, &diag) != SL_OK)
        return 0;
    sl_ringload_t *w = sl_ringload_new(&dc.machine, &diag);
    for (size_t c = 0; w && c < dc.n_cycles; c++)
        sl_ringload_run(w, &dc.cycle[c], stop_early, NULL, &diag);
    sl_ringload_free(w);
    int small = 1;
    for (size_t c = 0; c < dc.n_cycles; c++)
        small &= sl_cycle_sample_count(&dc.cycle[c]) <= 2000;
    sl_ringload_history_t **h = small ? calloc(dc.n_cycles, sizeof *h) : NULL;
    int ok = h != NULL;
    for (size_t c = 0; ok && c < dc.n_cycles; c++)
        ok = (h[c] = sl_ringload_history_compute(&dc.machine, &dc.cycle[c], &diag)) != NULL;
    if (ok && dc.duty.present) {
        for (size_t b = 0; b < dc.n_bearings; b++) {
            sl_sizing_t s;
            if (sl_sizing_evaluate(&dc, (const sl_ringload_history_t *const *)h, &dc.bearing[b], &s, &diag) == SL_OK)
                sl_sizing_clear(&s);
        }
        sl_structure_t st;
        sl_sizing_structure(&dc, (const sl_ringload_history_t *const *)h, &st, &diag);
    }
    for (size_t c = 0; h && c < dc.n_cycles; c++)
        sl_ringload_history_free(h[c]);
    free(h);
    sl_dutycycle_clear(&dc);
    return 0;
}
