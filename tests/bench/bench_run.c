/* SPDX-License-Identifier: Apache-2.0 */
/* bench_run.c — `slewlife run` on long cycles: the working-cycle case
 * (cases/excavator-working-cycle.xml, 8 candidates, a structural detail, a lubricant)
 * resampled to 10^8 and to 10^7 samples (the phases' steps made finer in memory), then the
 * whole run timed: the streaming analysis (sl_run_compute) and every output
 * (sl_run_write: PDF, JSON, tables; the full-rate loads CSV is not written for a cycle this
 * long, as by default).  Prints run_1e8, run_1e8_rss (peak resident set, getrusage) and
 * run_1e7 (wall time), and run_1e8_cpu, run_1e7_cpu (CPU time of the process, getrusage: the
 * machine may be shared).  SLEWLIFE_BENCH_SKIP_1E8=1 in the environment leaves the 10^8 case out (it takes
 * about ten times the 10^7 one). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "bench.h"
#include "run_outputs.h"

/* the case with n samples in all (each phase's step = its share of the cycle's duration) */
static int load_resampled(sl_dutycycle_t *dc, double n, sl_diag_t *d)
{
    if (sl_dutycycle_load("cases/excavator-working-cycle.xml", dc, d) != SL_OK)
        return SL_EINVAL;
    sl_cycle_t *cy = &dc->cycle[0];
    double duration = 0.0;
    for (size_t p = 0; p < cy->n_phases; p++)
        duration += cy->phase[p].duration;
    for (size_t p = 0; p < cy->n_phases; p++) {
        sl_phase_t *ph = &cy->phase[p];
        ph->n_steps = (size_t)(n * ph->duration / duration);
        ph->step = ph->duration / (double)ph->n_steps;
    }
    return SL_OK;
}

/* CPU time of the process so far, s */
static double cpu_seconds(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
           1e-6 * (double)ru.ru_stime.tv_usec;
}

/* one whole run of n samples: its wall time (and CPU time in *cpu), or a negative number on
 * failure */
static double run_case(double n, size_t *samples, double *cpu)
{
    sl_diag_t d;
    sl_dutycycle_t dc;
    if (load_resampled(&dc, n, &d) != SL_OK) {
        fprintf(stderr, "bench_run: %s:%ld: %s (run from the source folder)\n", d.file, d.line, d.message);
        return -1.0;
    }
    *samples = sl_cycle_sample_count(&dc.cycle[0]);
    double t0 = bench_now(), c0 = cpu_seconds();
    sl_run_t run;
    memset(&run, 0, sizeof run);
    sl_outset_t *set = sl_outset_new(&d);
    sl_run_names_t names = {.base = "/tmp/slewlife_bench_run", .pdf = "/tmp/slewlife_bench_run.pdf",
                            .json = "/tmp/slewlife_bench_run.json", .input_name = "bench", .version = "bench"};
    sl_run_csv_t *csv = set ? sl_run_csv_new(&names, set, &d) : NULL; /* the full-rate CSVs ride the pass */
    sl_run_options_t o = {.sink = sl_run_csv_sink(csv)};
    int st = csv ? sl_run_compute_with(&run, &dc, &o, &d) : SL_ENOMEM;
    if (!csv)
        sl_dutycycle_clear(&dc);
    if (st == SL_OK)
        st = sl_run_write(&run, &names, set, &d);
    if (st == SL_OK)
        st = sl_outset_publish(set, &d);
    double dt = bench_now() - t0;
    *cpu = cpu_seconds() - c0;
    sl_run_csv_free(csv);
    sl_outset_free(set);
    sl_run_clear(&run);
    if (st != SL_OK) {
        fprintf(stderr, "bench_run: %s\n", d.message);
        return -1.0;
    }
    return dt;
}

int main(void)
{
    size_t n;
    double cpu;
    const char *only = getenv("SLEWLIFE_BENCH_RUN_1E5_ONLY"); /* a quick before/after of one change */
    if (only && strcmp(only, "1") == 0) {
        double t = run_case(1e5, &n, &cpu);
        if (t < 0.0)
            return 4;
        printf("run_1e5: %.2f s\n", t);
        printf("run_1e5_cpu: %.2f s\n", cpu);
        return 0;
    }
    const char *skip = getenv("SLEWLIFE_BENCH_SKIP_1E8");
    if (!(skip && strcmp(skip, "1") == 0)) {
        double t = run_case(1e8, &n, &cpu);
        if (t < 0.0)
            return 4;
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        printf("run_1e8: %.1f s\n", t);
        printf("run_1e8_rss: %.0f MB\n", (double)ru.ru_maxrss / 1024.0); /* ru_maxrss: KiB on Linux */
        printf("run_1e8_cpu: %.1f s\n", cpu);
        fprintf(stderr, "bench_run: 1e8 case: %zu samples\n", n);
    }
    double t = run_case(1e7, &n, &cpu);
    if (t < 0.0)
        return 4;
    printf("run_1e7: %.1f s\n", t);
    printf("run_1e7_cpu: %.1f s\n", cpu);
    fprintf(stderr, "bench_run: 1e7 case: %zu samples\n", n);
    return 0;
}
