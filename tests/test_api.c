/* SPDX-License-Identifier: Apache-2.0 */
/* test_api.c — the library's opaque interface (slewlife.h): bad input first (no path, a
 * missing file, no case, indices out of range, no folder, an output over the case itself), then
 * the shipped working-cycle case through it.  Expected values from outside the code: the
 * candidates are the <bearing> elements of standards/catalogue-sample.xml counted in the file's
 * text here; the choice is SL4P-1120, the bearing the sign-off review measured for this case
 * with every static raceway check at fstat x load (issue 23: "measured that way the shipped case
 * chooses SL4P-1120, edge at 1.493 x"), whose pitch diameter is the catalogue's 1120 mm; as it
 * passes, its life is at least the case's 1500 h a year x 10 years (the rating life check's
 * limit, in s), its L10 its Lnm at the case's reliability 90 % (a1 = 1, ISO 281 table 12), and
 * its smallest static safety at least the case's factor 1.45 (<duty> of the case file); the written JSON names the
 * same choice and verdict.  A case run twice gives the same figures (the run does not change
 * it). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "slewlife.h"

#define CASE "cases/excavator-working-cycle.xml"

/* the <bearing name= elements of the sample catalogue, counted in its text */
static size_t catalogue_bearings(void)
{
    FILE *f = fopen("standards/catalogue-sample.xml", "r");
    char line[4096];
    size_t n = 0;
    while (f && fgets(line, sizeof line, f))
        n += strstr(line, "<bearing name=") != NULL;
    if (f)
        fclose(f);
    return n;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *s = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (s && fread(s, 1, (size_t)n, f) == (size_t)n)
        s[n] = '\0';
    else {
        free(s);
        s = NULL;
    }
    fclose(f);
    return s;
}

static void test_bad_input(void)
{
    sl_diag_t d;
    CHECK(sl_result_compute(NULL, &d) == NULL && d.status == SL_EINVAL);
    CHECK(sl_result_compute("cases/no-such-case.xml", &d) == NULL && d.status != SL_OK);
    CHECK_CONTAINS(d.file, "no-such-case.xml");
    sl_result_free(NULL); /* a no-op */
    CHECK(sl_case_load(NULL, &d) == NULL && d.status == SL_EINVAL);
    CHECK(sl_case_load("cases/no-such-case.xml", &d) == NULL && d.status == SL_EIO);
    CHECK(sl_result_run(NULL, &d) == NULL && d.status == SL_EINVAL);
    sl_case_free(NULL); /* a no-op */
}

/* the case handle: one case, two results; the chosen candidate's figures */
static void test_case_handle(const char *tmp)
{
    sl_diag_t d;
    sl_case_t *c = sl_case_load(CASE, &d);
    CHECK(c != NULL);
    if (!c)
        return;
    CHECK(strcmp(sl_case_path(c), CASE) == 0);
    CHECK(sl_case_candidates(c) == catalogue_bearings());
    sl_result_t *a = sl_result_run(c, &d), *b = sl_result_run(c, &d);
    CHECK(a != NULL && b != NULL);
    if (!a || !b) {
        sl_result_free(a);
        sl_result_free(b);
        sl_case_free(c);
        return;
    }
    long k = sl_result_chosen(a);
    CHECK(k >= 0 && k == sl_result_chosen(b));
    sl_candidate_view_t v, w;
    CHECK(sl_result_candidate_view(a, sl_result_candidates(a), &v) == SL_EINVAL);
    CHECK(k >= 0 && sl_result_candidate_view(a, (size_t)k, &v) == SL_OK);
    if (k >= 0) {
        CHECK(strcmp(v.name, "SL4P-1120") == 0);
        CHECK(fabs(v.pitch_diameter - 1.120) < 1e-12); /* pitch-diameter="1120" unit="mm" */
        CHECK(v.pass == 1 && v.not_verified == 0);
        CHECK(v.lnm_life >= 1500.0 * 10.0 * 3600.0); /* 15,000 h in s */
        CHECK(v.l10_life == v.lnm_life); /* reliability 90 %: a1 = 1 (ISO 281 table 12), Lnm = L10 */
        /* the rating life check in the JSON's SI unit: its limit the case's 15,000 h in s */
        sl_check_view_t x;
        int found = 0;
        for (size_t i = 0; i < sl_result_checks(a, (size_t)k); i++)
            if (sl_result_check(a, (size_t)k, i, &x) == SL_OK && strcmp(x.id, "rating_life") == 0) {
                found = 1;
                CHECK(strcmp(x.unit, "s") == 0 && x.limit == 1500.0 * 10.0 * 3600.0 && x.value == v.lnm_life);
            }
        CHECK(found);
        CHECK(v.smallest_static_safety >= 1.45 && v.static_safety > 0 && v.equivalent_load > 0);
        CHECK(sl_result_candidate_view(b, (size_t)k, &w) == SL_OK);
        CHECK(w.l10_life == v.l10_life && w.static_safety == v.static_safety
              && w.smallest_static_safety == v.smallest_static_safety);
    }
    /* into a folder made for it, under the case's name */
    char folder[512], json[700];
    snprintf(folder, sizeof folder, "%s/into/reports", tmp);
    CHECK(sl_result_write_into(a, NULL, &d) == SL_EINVAL);
    CHECK(sl_result_write_into(a, folder, &d) == SL_OK);
    snprintf(json, sizeof json, "%s/excavator-working-cycle.json", folder);
    char *text = slurp(json);
    CHECK(text != NULL);
    if (text)
        CHECK_CONTAINS(text, "\"chosen_bearing\": \"SL4P-1120\"");
    free(text);
    sl_result_free(a);
    sl_result_free(b);
    sl_case_free(c);
}

static void test_case(const char *tmp)
{
    sl_diag_t d;
    sl_result_t *r = sl_result_compute(CASE, &d);
    CHECK(r != NULL);
    if (!r) {
        fprintf(stderr, "%s\n", d.message);
        return;
    }
    size_t n = sl_result_candidates(r);
    CHECK(n == catalogue_bearings() && n > 0);
    long k = sl_result_chosen(r);
    CHECK(k >= 0 && strcmp(sl_result_candidate(r, (size_t)k), "SL4P-1120") == 0);
    CHECK(sl_result_candidate(r, n) == NULL);
    CHECK(sl_result_verdict(r) == SL_OK);
    /* every check of every candidate: a check not verified is never a pass and has no figure;
     * the chosen one passes every check of its verdict */
    sl_check_view_t v;
    for (size_t b = 0; b < n; b++) {
        CHECK(sl_result_checks(r, b) > 0);
        for (size_t i = 0; i < sl_result_checks(r, b); i++) {
            CHECK(sl_result_check(r, b, i, &v) == SL_OK);
            CHECK(v.id && v.id[0] && v.name && v.unit && v.basis);
            CHECK(!(v.not_verified && v.pass));
            CHECK(!v.not_verified || isnan(v.value));
            if (b == (size_t)k && v.in_verdict)
                CHECK(v.pass);
        }
    }
    CHECK(sl_result_check(r, 0, sl_result_checks(r, 0), &v) == SL_EINVAL);
    CHECK(sl_result_check(r, n, 0, &v) == SL_EINVAL);
    CHECK(sl_result_checks(r, n) == 0);
    /* an output over a file the case reads is refused, and the case is untouched */
    char base[512], link[600], path[600];
    char *before = slurp(CASE), *cwd = getcwd(NULL, 0);
    snprintf(base, sizeof base, "%s/over", tmp);
    snprintf(link, sizeof link, "%s.pdf", base);
    snprintf(path, sizeof path, "%s/%s", cwd ? cwd : ".", CASE);
    CHECK(symlink(path, link) == 0);
    CHECK(sl_result_write(r, base, &d) != SL_OK);
    char *after = slurp(CASE);
    CHECK(before && after && strcmp(before, after) == 0);
    unlink(link);
    free(before);
    free(after);
    free(cwd);
    CHECK(sl_result_write(r, NULL, &d) == SL_EINVAL);
    /* the outputs, all together; the JSON names the choice the object gives */
    snprintf(base, sizeof base, "%s/case", tmp);
    CHECK(sl_result_write(r, base, &d) == SL_OK);
    char json[600], pdf[600];
    snprintf(json, sizeof json, "%s.json", base);
    snprintf(pdf, sizeof pdf, "%s.pdf", base);
    struct stat sb;
    CHECK(stat(pdf, &sb) == 0 && sb.st_size > 1000);
    char *text = slurp(json);
    CHECK(text != NULL);
    if (text) {
        CHECK_CONTAINS(text, "\"chosen_bearing\": \"SL4P-1120\"");
        CHECK_CONTAINS(text, "\"verdict\": \"pass\"");
    }
    free(text);
    sl_result_free(r);
}

int main(void)
{
    char tmp[] = "/tmp/slewlife-test-api-XXXXXX";
    if (!mkdtemp(tmp))
        return 1;
    test_bad_input();
    test_case(tmp);
    test_case_handle(tmp);
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd) != 0)
        fprintf(stderr, "test_api: %s not removed\n", tmp);
    return check_report("test_api");
}
