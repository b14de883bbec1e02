/* SPDX-License-Identifier: Apache-2.0 */
/* bench_report.c — the time to write the PDF report of a 10^7-sample history and the size
 * of the file: the paper's case sampled every 0.3 us (10^7 steps), its streaming analysis
 * computed first (not timed), then sl_report_write timed. */
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

#include "analysis.h"
#include "bench.h"
#include "dutycycle.h"
#include "report.h"
#include "ringload.h"

int main(void)
{
    sl_dutycycle_t dc;
    sl_diag_t d;
    if (sl_dutycycle_load("cases/salinic-digging.xml", &dc, &d) != SL_OK) {
        fprintf(stderr, "bench_report: %s:%ld: %s (run from the source folder)\n", d.file, d.line, d.message);
        return 2;
    }
    sl_phase_t *ph = &dc.cycle[0].phase[0];
    ph->n_steps = 10000000 - 1;
    ph->step = ph->duration / (double)ph->n_steps;
    sl_cycle_result_t h;
    sl_analysis_pass_t pass = {0};
    if (sl_analysis_cycle(&dc, 0, &pass, &h, &d) != SL_OK) {
        fprintf(stderr, "bench_report: %s\n", d.message);
        return 4;
    }
    sl_outset_t *set = sl_outset_new(&d);
    sl_report_t rep = {.dutycycle = &dc, .cycle = &h, .input_name = "cases/salinic-digging.xml",
                       .version = "bench", .date = 0, .chosen = -1, .shown = -1, .outputs = set,
                       .verdict = "not sized"};
    const char *path = "/tmp/slewlife_bench_report.pdf";
    double t0 = bench_now();
    int st = set ? sl_report_write(&rep, path, &d) : SL_ENOMEM;
    if (st == SL_OK)
        st = sl_outset_publish(set, &d);
    double dt = bench_now() - t0;
    sl_outset_free(set);
    if (st != SL_OK) {
        fprintf(stderr, "bench_report: %s\n", d.message);
        return 4;
    }
    struct stat sb;
    stat(path, &sb);
    printf("report_1e7: %.2f s\n", dt);
    printf("report_1e7_size: %.2f MB\n", (double)sb.st_size / 1e6);
    sl_cycle_result_clear(&h);
    sl_dutycycle_clear(&dc);
    return 0;
}
