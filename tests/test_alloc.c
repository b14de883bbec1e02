/* SPDX-License-Identifier: Apache-2.0 */
/* test_alloc.c — allocation-failure injection (SQLite's practice): every allocation that
 * slewlife's own code makes is failed in turn, one per pass, over the whole pipeline of
 * `slewlife run` (load, compute, write every output into a scratch folder, publish).
 *
 * The program is linked with -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc: only calls
 * from slewlife's objects reach the wrappers below (libxml2, cairo, pango and the C library
 * allocate as they always do), so what is tested is slewlife's handling of a NULL, not a
 * library's.  For each pass k the k-th allocation returns NULL and the pipeline must
 *   - not crash (the sanitizer build of this test checks the memory on the error paths),
 *   - fail with a status that is not SL_OK and a message that is not empty — a failure that
 *     is swallowed (a report page that skips a plot and still exits 0) is a defect,
 *   - leave no output in place (the set publishes all or none) and no temporary file behind.
 * usage: test_alloc CASE.xml [STRIDE]   (STRIDE > 1 fails only every STRIDE-th allocation)
 */
#include <dirent.h>
#include <execinfo.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "dutycycle.h"
#include "output.h"
#include "run_outputs.h"

void *__real_malloc(size_t n);
void *__real_calloc(size_t k, size_t n);
void *__real_realloc(void *p, size_t n);

static long alloc_count;    /* allocations seen in this pass */
static long alloc_fail_at;  /* the allocation to fail (1-based); 0: none */
static int alloc_failed;    /* the injected failure happened in this pass */

static void *fail_site[16]; /* the call stack of the injected failure, for a swallowed one */
static int fail_depth;

static int fail_now(void)
{
    alloc_count++;
    if (alloc_fail_at && alloc_count == alloc_fail_at) {
        alloc_failed = 1;
        fail_depth = backtrace(fail_site, 16);
        return 1;
    }
    return 0;
}

void *__wrap_malloc(size_t n) { return fail_now() ? NULL : __real_malloc(n); }
void *__wrap_calloc(size_t k, size_t n) { return fail_now() ? NULL : __real_calloc(k, n); }
void *__wrap_realloc(void *p, size_t n) { return fail_now() ? NULL : __real_realloc(p, n); }

/* the files in dir (the published outputs and any temporary left behind) */
static int count_files(const char *dir)
{
    DIR *d = opendir(dir);
    int n = 0;
    if (!d)
        return -1;
    for (struct dirent *e; (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
            n++;
    closedir(d);
    return n;
}

static void empty_folder(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    char path[4096];
    for (struct dirent *e; (e = readdir(d));)
        if (strcmp(e->d_name, ".") && strcmp(e->d_name, "..")) {
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            remove(path);
        }
    closedir(d);
}

/* the pipeline of `slewlife run` (src/cli/main.c run_one, without the terminal output) */
static int run_pipeline(const char *input, const char *dir, sl_diag_t *diag)
{
    char base[4096], pdf[4200], json[4200];
    snprintf(base, sizeof base, "%s/case", dir);
    snprintf(pdf, sizeof pdf, "%s.pdf", base);
    snprintf(json, sizeof json, "%s.json", base);
    sl_diag_clear(diag);
    sl_dutycycle_t dc;
    int st = sl_dutycycle_load(input, &dc, diag);
    if (st != SL_OK)
        return st;
    sl_run_t run;
    memset(&run, 0, sizeof run);
    sl_outset_t *set = sl_outset_new(diag);
    if (!set)
        st = diag->status ? (int)diag->status : SL_EINTERNAL;
    if (st == SL_OK)
        st = sl_outset_protect(set, input, diag);
    sl_run_names_t names = {.base = base, .pdf = pdf, .json = json, .input_name = input, .version = "test"};
    sl_run_csv_t *csv = st == SL_OK ? sl_run_csv_new(&names, set, diag) : NULL; /* the CSVs ride the pass */
    if (st == SL_OK && !csv)
        st = SL_ENOMEM;
    sl_run_options_t o = {.sink = sl_run_csv_sink(csv)};
    if (st == SL_OK)
        st = sl_run_compute_with(&run, &dc, &o, diag);
    else
        sl_dutycycle_clear(&dc);
    if (st == SL_OK)
        st = sl_run_write(&run, &names, set, diag);
    if (st == SL_OK)
        st = sl_run_publish(set, &names, diag);
    sl_run_csv_free(csv);
    sl_outset_free(set);
    sl_run_clear(&run);
    return st;
}

int main(int argc, char **argv)
{
    const char *input = argc > 1 ? argv[1] : "cases/salinic-digging.xml";
    long stride = argc > 2 ? atol(argv[2]) : 1;
    if (stride < 1)
        stride = 1;
    char dir[] = "/tmp/slewlife_test_alloc_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    sl_diag_t diag;
    /* the clean pass: how many allocations the pipeline makes, and that it succeeds */
    alloc_count = 0;
    alloc_fail_at = 0;
    int st = run_pipeline(input, dir, &diag);
    long total = alloc_count;
    int published = count_files(dir);
    CHECK(st == SL_OK);
    CHECK(published > 0);
    if (st != SL_OK)
        fprintf(stderr, "clean pass failed: %s\n", diag.message);
    long swallowed = 0, passes = 0;
    for (long k = 1; k <= total; k += stride) {
        empty_folder(dir);
        alloc_count = 0;
        alloc_fail_at = k;
        alloc_failed = 0;
        st = run_pipeline(input, dir, &diag);
        alloc_fail_at = 0;
        passes++;
        if (!alloc_failed)
            continue; /* the pass took another path and made fewer allocations */
        if (st == SL_OK) {
            if (swallowed++ < 10) { /* where: addr2line -f -e test_alloc ADDRESS... */
                fprintf(stderr, "allocation %ld of %ld failed and the run still succeeded; its stack:\n", k, total);
                backtrace_symbols_fd(fail_site + 2, fail_depth - 2, 2);
            }
            continue;
        }
        if (!diag.message[0])
            fprintf(stderr, "allocation %ld of %ld: status %d without a message\n", k, total, st);
        CHECK(diag.message[0] != '\0');
        int left = count_files(dir);
        if (left != 0)
            fprintf(stderr, "allocation %ld of %ld: %d files left after a failed run\n", k, total, left);
        CHECK(left == 0);
    }
    CHECK(swallowed == 0);
    empty_folder(dir);
    rmdir(dir);
    printf("test_alloc: %s: %ld allocations, %ld failure passes (stride %ld), %ld swallowed\n", input, total,
           passes, stride, swallowed);
    return check_report("test_alloc");
}
