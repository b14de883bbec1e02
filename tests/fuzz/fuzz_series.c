/* fuzz_series.c — libFuzzer target: any bytes as a CSV file through the column reader and
 * the rainflow counter (the path of `slewlife rainflow`).  The first byte picks whether a
 * column name is asked for. */
#include <stdint.h>
#include <stdio.h>
#include <unistd.h>

#include "rainflow.h"
#include "series.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    snprintf(path, sizeof path, "/tmp/slewlife-fuzz-series-%d.csv", (int)getpid());
    FILE *f = fopen(path, "wb");
    if (!f)
        return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    sl_diag_t diag;
    sl_series_t *s = sl_series_open(path, size && (data[0] & 1) ? "M" : NULL, &diag);
    if (s) {
        sl_rainflow_options_t o = sl_rainflow_default_options();
        o.method = size && (data[0] & 2) ? SL_RAINFLOW_FOUR_POINT : SL_RAINFLOW_THREE_POINT;
        o.residue = (sl_rainflow_residue_t)(size ? (data[0] >> 2) % 4 : 0);
        o.range_bins = (sl_rainflow_bins_t){0.0, 100.0, 10};
        o.mean_bins = (sl_rainflow_bins_t){-50.0, 50.0, 10};
        sl_rainflow_t *rf = sl_rainflow_new(&o, NULL);
        double buf[256];
        size_t n;
        while (sl_series_read(s, buf, 256, &n, &diag) == SL_OK && n > 0)
            sl_rainflow_feed(rf, buf, n);
        sl_rainflow_finish(rf);
        sl_rainflow_free(rf);
        sl_series_close(s);
    }
    unlink(path);
    return 0;
}
