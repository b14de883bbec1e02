/* SPDX-License-Identifier: Apache-2.0 */
/* bench_measured.c — a measured history of 10^9 samples through the whole analysis with
 * bounded memory (issue 14): a synthetic HDF5 file (measured_h5gen --synthetic: t float64,
 * Fa, Fr, M, q1 float32, 24 bytes a sample) read as the measured cycle of
 * cases/excavator-measured.xml (its machine, 8 candidates, detail, lubricant and duty), then
 * the case loaded (every row checked, the file hashed), the streaming analysis and every
 * output timed.  Prints measured_1e9 (load + run, wall), measured_1e9_load, measured_1e9_cpu,
 * measured_1e9_rss (peak resident set, getrusage) and measured_1e9_file (MB); and the same
 * for 10^7 samples (measured_raceways_1e7_*).  The 10^9 file needs 24 GB: when the disk
 * holding /tmp has less than twice that free plus 8 GB, the largest power of ten that fits is
 * run instead and named so (measured_1e8, ...).  SLEWLIFE_BENCH_SKIP_1E9=1 in the environment
 * leaves it out.  These long lines run with SLEWLIFE_BENCH_FULL=1 only: by default (make bench
 * within 10 minutes) the pieces and the whole run go on 10^7 samples (measured_raceways_1e7 on
 * the repeating cycle; measured_nonrep_1e7 on measured_h5gen --synthetic-nonrep, the cycle with
 * slow drifts and a measuring ring's noise so that no load repeats and the bucketed raceway
 * pass's table of known loads does not hit, as on a real record; and measured_1e9 as the
 * latter's linear extrapolation from 10^7, said so in the line; the 10^9 run is non-repeating too;
 * SLEWLIFE_BENCH_NONREP_E=E runs measured_nonrep_1eE instead, E from 5 to 8).  On the non-repeating
 * history the raceway pass's cells of load space (raceway_pass.h SL_RACEWAY_PASS_CELLS) dismiss 99.96 %
 * of the samples, so the cost a sample falls with the length: measured side by side (`slewlife run`,
 * load average 4), 10^6 samples 8.2 s CPU (134 MB peak RSS), 10^7 37.6 s (3.8 us a sample, 175 MB),
 * and once 10^8 306 s (3.1 us a sample, 667 MB; the cell tables full from some 10^7 on, a new cell
 * replacing the least used one: raceway_pass.h), so the extrapolation from 10^7 is on the safe side
 * as long as the tables keep their hit rate.  With the known loads' index and the cells' table probed by
 * tag (raceway_pass.c, issue 25), `slewlife run` on 10^7 samples of this history, interleaved with the
 * run before (two sessions, load average 9-14 on the 2 cores): 26.1 to 30.4 s user CPU against 30.6 to
 * 34.7 s, 27.9 against 32.8 on average (2.8 us a sample against 3.3), the outputs identical.  With the S-N
 * curves' corners kept and no DEL sum for the bolt counters (fatigue.c sl_fatigue_damage), a cell one cache
 * line (raceway_pass.c) and P^3 without pow where its bits are sure (cube.h), three interleaved pairs in one
 * session (load average 4-6): 19.90 to 20.09 s user against 22.68 to 23.01, 19.97 against 22.80 on average
 * (0.876; 2.04 us a sample of user + system CPU against 2.33), the outputs identical.
 * The turning points of M that the spectrum counts at the
 * end (some 5 bytes a sample of this history) are held in memory up to 2^20 of them, the older ones
 * in a temporary file (src/fatigue/turning.h), so the RSS no longer grows with them: `slewlife run`
 * on 10^7 samples of this history, 159 MB peak RSS before the spill, 122 MB with it.  10^7 is
 * above SL_RUN_CSV_MAX_SAMPLES, so, as at 10^9, no full-rate loads CSV is written.
 * First: hdf5_read (MB/s of the file's data through our reader, every row checked and made a
 * kernel sample, no sink) beside hdf5_library_read (the library's own hyperslab read of the
 * same 10^7-sample file into doubles) and hdf5_read_ratio (our reader's libhdf5 calls run in a
 * child process that reads the next blocks, and makes the derivatives of q1 inside them, while
 * this one checks the last and makes its samples: the ratio counts on a second core, where it
 * is about the library's CPU time over this process's, 0.66 to 0.73 measured at a load average
 * of 18 on 2 cores (47 ms against 65 to 77 ms; 0.48 to 0.54 before the child made the
 * derivatives), and falls towards the ratio of all CPU times, some 0.38, when every core is
 * busy); then, on a 10^8-sample history
 * (SLEWLIFE_BENCH_PIECE_E=7 for 10^7), the `slewlife run` processes: measured_1e8 and
 * measured_1e8_cpu (a whole run, and its CPU time a sample) and piece_64_of_64_1e8 and
 * piece_64_of_64_1e8_cpu (`run --state --piece=64/64`), both with the sample catalogue
 * without its <raceway> elements (a state refuses them).
 * Measured on the 2-core shared machine (load average 4-8): measured_1e9 1244 s wall (load,
 * i.e. checking and hashing the 24 GB file, 310 s), 824 s CPU, 653 MB peak RSS (the turning
 * points of M in memory then, before they spilled to a temporary file: turning.h); writing the file
 * took 992 s more. */
#include <libgen.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <hdf5.h>

#include "bench.h"
#include "measured.h"
#include "run_outputs.h"

#define BYTES_PER_SAMPLE 24.0

static double pow10_of(int e)
{
    double v = 1.0;
    while (e-- > 0)
        v *= 10.0;
    return v;
}

static double cpu_seconds(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
           1e-6 * (double)ru.ru_stime.tv_usec;
}

/* the reference case with its history replaced by the synthetic file (format "hdf5" or "csv") */
static int write_case_format(const char *xml, const char *h5, const char *format, double n, const char *catalogue)
{
    FILE *in = fopen("cases/excavator-measured.xml", "r"), *out = fopen(xml, "w");
    if (!in || !out) {
        if (in) fclose(in);
        if (out) fclose(out);
        return -1;
    }
    char line[1024];
    int in_measured = 0;
    while (fgets(line, sizeof line, in)) {
        if (strstr(line, "<measured ")) {
            fprintf(out, "    <measured file=\"%s\" format=\"%s\" step=\"0.01\">\n"
                         "      <column quantity=\"t\" name=\"t\"/><column quantity=\"Fa\" name=\"Fa\"/>\n"
                         "      <column quantity=\"Fr\" name=\"Fr\"/><column quantity=\"M\" name=\"M\"/>\n"
                         "      <column quantity=\"q1\" name=\"q1\"/>\n", h5, format);
            in_measured = 1;
            continue;
        }
        if (in_measured && !strstr(line, "</measured>"))
            continue;
        in_measured = 0;
        if (strstr(line, "<use cycle=")) { /* the record runs as long as it lasts: 3600 / its duration an hour */
            fprintf(out, "    <use cycle=\"site-record\" share=\"1\" cycles-per-hour=\"%.17g\"/>\n", 3600.0 / ((n - 1) * 0.01));
            continue;
        }
        char *cat = strstr(line, "\"../standards/");
        if (cat && catalogue) { /* another catalogue (one without raceways, for pieces) */
            *cat = '\0';
            fprintf(out, "%s\"%s\"/>\n", line, catalogue);
            continue;
        }
        if (cat) { /* the catalogue from the source folder */
            char cwd[2048];
            if (!getcwd(cwd, sizeof cwd))
                return -1;
            *cat = '\0';
            fprintf(out, "%s\"%s/%s", line, cwd, cat + 4);
            continue;
        }
        fputs(line, out);
    }
    fclose(in);
    return fclose(out) == 0 ? 0 : -1;
}

static int write_case(const char *xml, const char *h5, double n, const char *catalogue)
{
    return write_case_format(xml, h5, "hdf5", n, catalogue);
}

/* one whole run on n samples: prints its lines under name, its CPU time in *cpu_out (or NULL); 0 on
 * success */
static int run_case(const char *gen, const char *mode, double n, const char *name, double *cpu_out)
{
    char h5[256], xml[256], cmd[1024];
    snprintf(h5, sizeof h5, "/tmp/slewlife_bench_measured_%ld.h5", (long)getpid());
    snprintf(xml, sizeof xml, "/tmp/slewlife_bench_measured_%ld.xml", (long)getpid());
    snprintf(cmd, sizeof cmd, "%s %s %s %.0f 0.01", gen, h5, mode, n);
    double t0 = bench_now();
    if (system(cmd) != 0 || write_case(xml, h5, n, NULL) != 0) {
        fprintf(stderr, "bench_measured: cannot write %s (%s)\n", h5, cmd);
        unlink(h5);
        return -1;
    }
    double t_write = bench_now() - t0;
    sl_diag_t d;
    sl_dutycycle_t dc;
    double t1 = bench_now(), c1 = cpu_seconds();
    int st = sl_dutycycle_load(xml, &dc, &d);
    double t_load = bench_now() - t1;
    sl_run_t run;
    sl_outset_t *set = NULL;
    if (st == SL_OK) {
        set = sl_outset_new(&d);
        sl_run_names_t names = {.base = "/tmp/slewlife_bench_measured", .pdf = "/tmp/slewlife_bench_measured.pdf",
                                .json = "/tmp/slewlife_bench_measured.json", .input_name = "bench", .version = "bench"};
        sl_run_csv_t *csv = set ? sl_run_csv_new(&names, set, &d) : NULL; /* the full-rate CSVs ride the pass */
        sl_run_options_t o = {.sink = sl_run_csv_sink(csv)};
        memset(&run, 0, sizeof run);
        st = csv ? sl_run_compute_with(&run, &dc, &o, &d) : SL_ENOMEM;
        if (!csv)
            sl_dutycycle_clear(&dc);
        if (st == SL_OK)
            st = sl_run_write(&run, &names, set, &d);
        if (st == SL_OK)
            st = sl_outset_publish(set, &d);
        sl_run_csv_free(csv);
        sl_outset_free(set);
        sl_run_clear(&run);
    }
    double t_all = bench_now() - t1, cpu = cpu_seconds() - c1;
    if (cpu_out)
        *cpu_out = cpu;
    unlink(h5);
    unlink(xml);
    if (st != SL_OK) {
        fprintf(stderr, "bench_measured: %s:%ld: %s\n", d.file, d.line, d.message);
        return -1;
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("%s: %.1f s\n", name, t_all);
    printf("%s_load: %.1f s\n", name, t_load);
    printf("%s_cpu: %.1f s (%.0f ns a sample)\n", name, cpu, cpu / n * 1e9);
    printf("%s_rss: %.0f MB\n", name, (double)ru.ru_maxrss / 1024.0); /* ru_maxrss: KiB on Linux */
    printf("%s_file: %.0f MB\n", name, n * BYTES_PER_SAMPLE / 1e6);
    fprintf(stderr, "bench_measured: %s: %.0f samples, file written in %.1f s (not in the time)\n", name, n, t_write);
    fflush(stdout);
    return 0;
}

/* the HDF5 library's own read of the file: every dataset by hyperslabs of SL_MEASURED_CHUNK
 * samples into doubles (H5Dread converting float32 to double), the bytes of the file's data
 * a second; the sum of the values keeps the reads from being dropped */
static double library_read(const char *h5, double n, double *sum)
{
    const char *names[5] = {"t", "Fa", "Fr", "M", "q1"};
    double *buf = malloc(SL_MEASURED_CHUNK * sizeof *buf), t0 = bench_now();
    hid_t f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT);
    for (int c = 0; c < 5 && buf && f >= 0; c++) {
        hid_t set = H5Dopen2(f, names[c], H5P_DEFAULT), space = H5Dget_space(set);
        for (hsize_t start = 0; start < (hsize_t)n; start += SL_MEASURED_CHUNK) {
            hsize_t count = (hsize_t)n - start < SL_MEASURED_CHUNK ? (hsize_t)n - start : SL_MEASURED_CHUNK;
            hid_t mem = H5Screate_simple(1, &count, NULL);
            H5Sselect_hyperslab(space, H5S_SELECT_SET, &start, NULL, &count, NULL);
            H5Dread(set, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, buf);
            H5Sclose(mem);
            *sum += buf[count - 1];
        }
        H5Sclose(space);
        H5Dclose(set);
    }
    if (f >= 0)
        H5Fclose(f);
    free(buf);
    return n * BYTES_PER_SAMPLE / 1e6 / (bench_now() - t0);
}

/* hdf5_read (our reader: every row read, checked and made a kernel sample, no sink) beside
 * hdf5_library_read on the same file, the best of three rounds each, interleaved */
static int read_lines(const char *gen, double n)
{
    char h5[256], xml[256], cmd[1024];
    snprintf(h5, sizeof h5, "/tmp/slewlife_bench_read_%ld.h5", (long)getpid());
    snprintf(xml, sizeof xml, "/tmp/slewlife_bench_read_%ld.xml", (long)getpid());
    snprintf(cmd, sizeof cmd, "%s %s --synthetic %.0f 0.01", gen, h5, n);
    sl_dutycycle_t dc;
    sl_diag_t d;
    if (system(cmd) != 0 || write_case(xml, h5, n, NULL) != 0 || sl_dutycycle_load(xml, &dc, &d) != SL_OK) {
        fprintf(stderr, "bench_measured: cannot write or load %s\n", h5);
        unlink(h5);
        unlink(xml);
        return -1;
    }
    double ours = 0.0, lib = 0.0, sum = 0.0;
    int st = SL_OK;
    for (int round = 0; round < 3 && st == SL_OK; round++) {
        double t0 = bench_now();
        st = sl_measured_run(&dc.measured[0], NULL, NULL, &d);
        double mbs = n * BYTES_PER_SAMPLE / 1e6 / (bench_now() - t0), l = library_read(h5, n, &sum);
        ours = mbs > ours ? mbs : ours;
        lib = l > lib ? l : lib;
    }
    sl_dutycycle_clear(&dc);
    unlink(h5);
    unlink(xml);
    if (st != SL_OK) {
        fprintf(stderr, "bench_measured: %s\n", d.message);
        return -1;
    }
    printf("hdf5_read: %.0f MB/s\n", ours);
    printf("hdf5_library_read: %.0f MB/s\n", lib);
    printf("hdf5_read_ratio: %.2f\n", ours / lib);
    fflush(stdout);
    fprintf(stderr, "bench_measured: %.0f samples read (check sum %g)\n", n, sum);
    return 0;
}

/* wall and CPU (user + system of the children) of one command */
static int timed(const char *cmd, double *wall, double *cpu)
{
    struct rusage a, b;
    getrusage(RUSAGE_CHILDREN, &a);
    double t0 = bench_now();
    int rc = system(cmd);
    *wall = bench_now() - t0;
    getrusage(RUSAGE_CHILDREN, &b);
    *cpu = (double)(b.ru_utime.tv_sec - a.ru_utime.tv_sec) + 1e-6 * (double)(b.ru_utime.tv_usec - a.ru_utime.tv_usec) +
           (double)(b.ru_stime.tv_sec - a.ru_stime.tv_sec) + 1e-6 * (double)(b.ru_stime.tv_usec - a.ru_stime.tv_usec);
    return rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) <= 1 ? 0 : -1; /* 1: "not verified", outputs written */
}

/* a whole `slewlife run` of an n-sample measured history (measured_1eE, _cpu) and its piece
 * 64 of 64 (`run --state --piece=64/64`: piece_64_of_64_1eE, _cpu); the catalogue without its
 * <raceway> elements (a state refuses them), for both */
static int piece_lines(const char *dir, const char *gen, double n, int e)
{
    char h5[256], xml[256], cat[256], cmd[4096];
    long pid = (long)getpid();
    snprintf(h5, sizeof h5, "/tmp/slewlife_bench_piece_%ld.h5", pid);
    snprintf(xml, sizeof xml, "/tmp/slewlife_bench_piece_%ld.xml", pid);
    snprintf(cat, sizeof cat, "/tmp/slewlife_bench_piece_%ld_catalogue.xml", pid);
    snprintf(cmd, sizeof cmd, "sed '/<raceway /d' standards/catalogue-sample.xml > %s && %s %s --synthetic %.0f 0.01",
             cat, gen, h5, n);
    double wall = 0.0, cpu = 0.0, pw = 0.0, pc = 0.0;
    int st = system(cmd) == 0 && write_case(xml, h5, n, cat) == 0 ? 0 : -1;
    if (st == 0) {
        snprintf(cmd, sizeof cmd, "%s/slewlife run %s -q -o /tmp/slewlife_bench_piece_%ld/r.pdf", dir, xml, pid);
        st = timed(cmd, &wall, &cpu);
    }
    if (st == 0) {
        snprintf(cmd, sizeof cmd, "%s/slewlife run %s -q --state=/tmp/slewlife_bench_piece_%ld.state --piece=64/64",
                 dir, xml, pid);
        st = timed(cmd, &pw, &pc);
    }
    snprintf(cmd, sizeof cmd, "rm -rf %s %s %s /tmp/slewlife_bench_piece_%ld /tmp/slewlife_bench_piece_%ld.state", h5, xml,
             cat, pid, pid);
    if (system(cmd) != 0 || st != 0) {
        fprintf(stderr, "bench_measured: the piece runs of %.0f samples failed\n", n);
        return -1;
    }
    printf("measured_1e%d: %.1f s\n", e, wall);
    printf("measured_1e%d_cpu: %.1f s (%.0f ns a sample)\n", e, cpu, cpu / n * 1e9);
    printf("piece_64_of_64_1e%d: %.1f s (%.3f of the whole run; catalogue without raceways)\n", e, pw, pw / wall);
    printf("piece_64_of_64_1e%d_cpu: %.1f s\n", e, pc);
    fflush(stdout);
    return 0;
}

/* the synthetic working cycle of measured_h5gen --synthetic (its formulas) as a CSV in SI units,
 * n rows at 0.01 s */
static int write_csv(const char *path, double n)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs("t_s,Fa_N,Fr_N,M_Nm,q1_rad\n", f);
    for (double k = 0; k < n; k++) {
        double ti = k * 0.01, ph = fmod(ti, 18.0) / 18.0 * 2.0 * 3.14159265358979323846;
        fprintf(f, "%.2f,%.1f,%.1f,%.1f,%.6f\n", ti, 1e3 * (90.0 + 15.0 * sin(ph) + 3.0 * sin(7.0 * ph)),
                1e3 * (8.0 + 6.0 * sin(2.0 * ph + 0.3)), 1e3 * (110.0 + 80.0 * sin(ph + 1.0) + 10.0 * sin(11.0 * ph)),
                45.0 * (1.0 - cos(ph)) * 3.14159265358979323846 / 180.0);
    }
    return fclose(f) == 0 ? 0 : -1;
}

/* the same two runs of the history as a CSV (measured_1eE_csv, piece_64_of_64_1eE_csv, _cpu): a
 * piece opens it light (measured.h: its rows counted by their line ends, only its own parsed and
 * hashed; `merge` checks the whole file), the whole run scans and hashes it and runs every row */
static int piece_lines_csv(const char *dir, double n, int e)
{
    char csv[256], xml[256], cat[256], cmd[4096];
    long pid = (long)getpid();
    snprintf(csv, sizeof csv, "/tmp/slewlife_bench_piece_%ld.csv", pid);
    snprintf(xml, sizeof xml, "/tmp/slewlife_bench_piece_%ld.xml", pid);
    snprintf(cat, sizeof cat, "/tmp/slewlife_bench_piece_%ld_catalogue.xml", pid);
    snprintf(cmd, sizeof cmd, "sed '/<raceway /d' standards/catalogue-sample.xml > %s", cat);
    double wall = 0.0, cpu = 0.0, pw = 0.0, pc = 0.0;
    int st = system(cmd) == 0 && write_csv(csv, n) == 0 && write_case_format(xml, csv, "csv", n, cat) == 0 ? 0 : -1;
    if (st == 0) {
        snprintf(cmd, sizeof cmd, "%s/slewlife run %s -q --state=/tmp/slewlife_bench_piece_%ld.state --piece=64/64",
                 dir, xml, pid);
        st = timed(cmd, &pw, &pc);
    }
    if (st == 0) {
        snprintf(cmd, sizeof cmd, "%s/slewlife run %s -q -o /tmp/slewlife_bench_piece_%ld/r.pdf", dir, xml, pid);
        st = timed(cmd, &wall, &cpu);
    }
    snprintf(cmd, sizeof cmd, "rm -rf %s %s %s /tmp/slewlife_bench_piece_%ld /tmp/slewlife_bench_piece_%ld.state", csv,
             xml, cat, pid, pid);
    if (system(cmd) != 0 || st != 0) {
        fprintf(stderr, "bench_measured: the CSV piece runs of %.0f samples failed\n", n);
        return -1;
    }
    printf("measured_1e%d_csv: %.1f s (CPU %.1f s)\n", e, wall, cpu);
    printf("piece_64_of_64_1e%d_csv: %.1f s (%.3f of the whole run, CPU %.1f s, %.3f; catalogue without raceways)\n", e,
           pw, pw / wall, pc, pc / cpu);
    fflush(stdout);
    return 0;
}

int main(int argc, char **argv)
{
    (void)argc;
    char self[2048], gen[2100];
    snprintf(self, sizeof self, "%s", argv[0]);
    char *dir = dirname(self);
    snprintf(gen, sizeof gen, "%s/measured_h5gen", dir);
    if (access(gen, X_OK) != 0) {
        fprintf(stderr, "bench_measured: %s not found (built with the tests)\n", gen);
        return 4;
    }
    if (read_lines(gen, 1e7) != 0)
        return 4;
    const char *full = getenv("SLEWLIFE_BENCH_FULL"); /* 1: the long lines (10^8 pieces, 10^7 and 10^9 runs) */
    int is_full = full && strcmp(full, "1") == 0;
    const char *pe = getenv("SLEWLIFE_BENCH_PIECE_E"); /* 10^7 samples unless told (10^8 with SLEWLIFE_BENCH_FULL=1) */
    int e_piece = pe ? atoi(pe) : is_full ? 8 : 7;
    if (e_piece >= 5 && e_piece <= 9 && piece_lines(dir, gen, pow10_of(e_piece), e_piece) != 0)
        return 4;
    if (e_piece >= 5 && e_piece <= 9 && piece_lines_csv(dir, pow10_of(e_piece), e_piece) != 0)
        return 4;
    /* the raceway catalogue's whole run on 10^7 samples: above SL_RUN_CSV_MAX_SAMPLES, so, like
     * the 10^9 run, it writes no full-rate loads CSV (a 10^6-sample run does, and timed that) */
    double cpu = 0.0; /* named apart from piece_lines' measured_1e7 (the CLI's run, no raceways) */
    if (run_case(gen, "--synthetic", 1e7, "measured_raceways_1e7", NULL) != 0)
        return 4;
    /* the same on a history that never repeats a load (--synthetic-nonrep: drifts and noise), so
     * that the bucketed raceway pass's table of known loads does not hit, as on a real record */
    const char *ne = getenv("SLEWLIFE_BENCH_NONREP_E"); /* 10^7 samples unless told (5 to 8) */
    int e_nonrep = ne ? atoi(ne) : 7;
    char nonrep[32];
    snprintf(nonrep, sizeof nonrep, "measured_nonrep_1e%d", e_nonrep);
    if (e_nonrep < 5 || e_nonrep > 8 || run_case(gen, "--synthetic-nonrep", pow10_of(e_nonrep), nonrep, &cpu) != 0)
        return 4;
    if (!is_full) { /* make bench: 10^9 extrapolated from the non-repeating run */
        printf("measured_1e9: scaled to %s (non-repeating history), CPU extrapolated linearly from 1e%d "
               "%.0f s (%.0f ns a sample; SLEWLIFE_BENCH_FULL=1 runs 1e9)\n", nonrep, e_nonrep,
               cpu * pow10_of(9 - e_nonrep), cpu / pow10_of(e_nonrep) * 1e9);
        return 0;
    }
    const char *skip = getenv("SLEWLIFE_BENCH_SKIP_1E9");
    if (skip && strcmp(skip, "1") == 0)
        return 0;
    struct statvfs fs;
    double free_bytes = statvfs("/tmp", &fs) == 0 ? (double)fs.f_bavail * (double)fs.f_frsize : 0.0;
    int e = 9;
    while (e > 7 && 2.0 * BYTES_PER_SAMPLE * pow10_of(e) + 8e9 > free_bytes)
        e--;
    if (e == 7)
        return 0; /* no room beyond the 10^7 case */
    char name[32];
    snprintf(name, sizeof name, "measured_1e%d", e);
    if (e < 9)
        printf("measured_1e9: scaled to 1e%d (%.0f GB free on /tmp, 48 GB + 8 GB wanted)\n", e, free_bytes / 1e9);
    return run_case(gen, "--synthetic-nonrep", pow10_of(e), name, NULL) == 0 ? 0 : 4;
}
