/* fuzz_dutycycle.c — libFuzzer target: any bytes through the duty-cycle loader, and the
 * ring-load kernel over the first samples of whatever loads.  Must never crash, leak or
 * hang; refusals are fine. */
#include <stddef.h>
#include <stdint.h>

#include "dutycycle.h"
#include "ringload.h"

static int stop_early(void *ctx, const sl_ringload_sample_t *s)
{
    (void)ctx;
    return s->index >= 200 ? SL_ECHECK : SL_OK;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    sl_dutycycle_t dc;
    sl_diag_t diag;
    if (sl_dutycycle_load_buffer((const char *)data, size, "fuzz.xml", &dc, &diag) == SL_OK) {
        sl_ringload_t *w = sl_ringload_new(&dc.machine, &diag);
        for (size_t c = 0; w && c < dc.n_cycles; c++)
            sl_ringload_run(w, &dc.cycle[c], stop_early, NULL, &diag);
        sl_ringload_free(w);
        sl_dutycycle_clear(&dc);
    }
    return 0;
}
