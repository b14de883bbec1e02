/* SPDX-License-Identifier: Apache-2.0 */
/* test_measured.c — measured load histories (measured.h): the mapping of the columns to the
 * kernel's sample, the derivatives of q1, units, the refusals with their file and line, and a
 * measured cycle loaded from a case.  Every expected figure is worked out by hand in the
 * comments (or is a second formulation: a quadratic's exact derivatives). */
#define _POSIX_C_SOURCE 200809L
#include "check.h"
#include "base.h"
#include "dutycycle.h"
#include "measured.h"
#include "measured_internal.h" /* sl_measured_hdf5_set_timeout */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <signal.h>
#include <time.h>
#include <sys/wait.h>

#include <hdf5.h>

#define MAXS 64

typedef struct {
    size_t n;
    double t[MAXS], fa[MAXS], fr[MAXS], m[MAXS], lambda[MAXS][5], q1[MAXS], qd1[MAXS], qdd1[MAXS];
    double fw[MAXS], q2[MAXS], qd2[MAXS], jf1[MAXS];
    size_t phase[MAXS], index[MAXS];
} capture_t;

static int capture(void *ctx, const sl_ringload_sample_t *x)
{
    capture_t *c = ctx;
    if (c->n == MAXS)
        return SL_EINVAL;
    size_t k = c->n++;
    c->index[k] = x->index;
    c->t[k] = x->info.t;
    c->phase[k] = x->info.phase;
    c->fw[k] = x->info.fw;
    c->fa[k] = x->fa;
    c->fr[k] = x->fr;
    c->m[k] = x->m;
    memcpy(c->lambda[k], x->lambda, sizeof x->lambda);
    c->q1[k] = x->q[0];
    c->qd1[k] = x->qd[0];
    c->qdd1[k] = x->qdd[0];
    c->q2[k] = x->q[1];
    c->qd2[k] = x->qd[1];
    c->jf1[k] = x->joint_force[0];
    return SL_OK;
}

static char dir[64];

static const char *write_file(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "wb");
    fputs(text, f);
    fclose(f);
    return path;
}

static void add_column(sl_measured_t *m, const char *quantity, const char *name, const char *unit)
{
    sl_measured_column_t *c = &m->column[m->n_columns++];
    snprintf(c->quantity, sizeof c->quantity, "%s", quantity);
    snprintf(c->name, sizeof c->name, "%s", name);
    snprintf(c->unit, sizeof c->unit, "%s", unit);
    sl_diag_t d;
    if (sl_measured_column_kind(quantity, m->n_joints, c, &d) != SL_OK)
        fprintf(stderr, "%s\n", d.message);
}

static void setup(sl_measured_t *m, const char *path)
{
    memset(m, 0, sizeof *m);
    m->present = 1;
    m->n_joints = 2;
    snprintf(m->file, sizeof m->file, "%s", path);
    snprintf(m->path, sizeof m->path, "%s", path);
}

/* which lambdas the loader takes (sl_measured_set_lambda_sources, printed by the report): the rule
 * of slewlife-case(5), "Fa, Fr, M at angle psi become lambda1 = Fr, lambda2 = 0, lambda3 = -Fa,
 * lambda4 = -M sin psi, lambda5 = M cos psi", psi = 0 without an M-angle column; lambda columns
 * give all five */
static void test_lambda_sources(void)
{
    static const struct {
        const char *columns[8];
        sl_lambda_source_t want[5];
    } t[] = {
        {{"t", "q1", "Fa", "Fr", "M", NULL},
         {SL_LAMBDA_IS_FR, SL_LAMBDA_ZERO, SL_LAMBDA_GIVEN, SL_LAMBDA_ZERO, SL_LAMBDA_IS_M}},
        {{"t", "q1", "Fa", "Fr", "M", "M-angle", NULL},
         {SL_LAMBDA_IS_FR, SL_LAMBDA_ZERO, SL_LAMBDA_GIVEN, SL_LAMBDA_GIVEN, SL_LAMBDA_GIVEN}},
        {{"t", "q1", "lambda1", "lambda2", "lambda3", "lambda4", "lambda5", NULL},
         {SL_LAMBDA_GIVEN, SL_LAMBDA_GIVEN, SL_LAMBDA_GIVEN, SL_LAMBDA_GIVEN, SL_LAMBDA_GIVEN}},
    };
    for (size_t k = 0; k < sizeof t / sizeof t[0]; k++) {
        sl_measured_t m;
        setup(&m, "unused.csv");
        for (size_t j = 0; t[k].columns[j]; j++)
            add_column(&m, t[k].columns[j], t[k].columns[j], "");
        for (int i = 0; i < 5; i++)
            m.lambda_source[i] = (sl_lambda_source_t)99; /* every one must be set */
        sl_diag_t d;
        CHECK(sl_measured_check_columns(&m, "case.xml", &d) == SL_OK);
        sl_measured_set_lambda_sources(&m);
        for (int i = 0; i < 5; i++)
            CHECK(m.lambda_source[i] == t[k].want[i]);
    }
}

/* Fa, Fr, M with the moment's direction, in kN and kN m; q1 a quadratic in time on unequal steps */
static void test_loads_mapping(void)
{
    /* q1 = 0.1 + 0.5 t + 0.25 t^2 (rad): qd1 = 0.5 + 0.5 t, qdd1 = 0.5 exactly for any three
     * points (the interpolating quadratic is q1 itself).  t = 0, 0.1, 0.3, 0.35, 0.6 s:
     * q1 = 0.1, 0.1525, 0.2725, 0.305625, 0.49; qd1 = 0.5, 0.55, 0.65, 0.675, 0.8. */
    const char *path = write_file("loads.csv",
        "# a comment line before the header\n"
        "time_s,Fa_kN,Fr,M,psi_deg,slew\n"
        "0,100,10,200,0,0.1\n"
        "0.1,120,-10,-200,90,0.1525\n"
        "\n"
        "0.3,80,0,50,180,0.2725\n"
        "0.35,90,5,-50,30,0.305625\n"
        "0.6,110,6,60,-90,0.49\n");
    sl_measured_t m;
    setup(&m, path);
    add_column(&m, "t", "time", "");        /* unit from the header: time_s -> s */
    add_column(&m, "Fa", "Fa", "kN");       /* unit given and in the header: they agree */
    add_column(&m, "Fr", "Fr", "kN");
    add_column(&m, "M", "M", "kN·m");
    add_column(&m, "M-angle", "psi", "");   /* psi_deg -> deg */
    add_column(&m, "q1", "slew", "rad");
    sl_diag_t d;
    CHECK(sl_measured_check_columns(&m, "case.xml", &d) == SL_OK);
    int st = sl_measured_scan(&m, &d);
    CHECK(st == SL_OK);
    if (st != SL_OK) {
        fprintf(stderr, "%s:%ld: %s\n", d.file, d.line, d.message);
        return;
    }
    CHECK(m.n_samples == 5);
    CHECK_CLOSE(m.t_first, 0.0, 0, 0);
    CHECK_CLOSE(m.t_last, 0.6, 0, 0);
    capture_t c = {0};
    CHECK(sl_measured_run(&m, capture, &c, &d) == SL_OK);
    CHECK(c.n == 5);
    const double qd[5] = {0.5, 0.55, 0.65, 0.675, 0.8};
    for (size_t k = 0; k < c.n; k++) {
        CHECK(c.index[k] == k);
        CHECK(c.phase[k] == 0);
        CHECK_CLOSE(c.qd1[k], qd[k], 1e-12, 1e-12);
        CHECK_CLOSE(c.qdd1[k], 0.5, 1e-9, 1e-9);
        CHECK(isnan(c.fw[k]) && isnan(c.q2[k]) && isnan(c.qd2[k]) && isnan(c.jf1[k])); /* not measured: NaN */
    }
    /* row 2 (t = 0.1): Fa 120 kN, Fr -10 kN, M -200 kN m at psi = 90 deg:
     * lambda1 = Fr = -10000, lambda2 = 0, lambda3 = -Fa = -120000,
     * lambda4 = -M sin psi = 200000, lambda5 = M cos psi = -200000 cos(pi/2) = ~0;
     * fa = 120000, fr = |Fr| = 10000, m = |M| = 200000 */
    CHECK_CLOSE(c.lambda[1][0], -10000.0, 1e-15, 0);
    CHECK_CLOSE(c.lambda[1][1], 0.0, 0, 0);
    CHECK_CLOSE(c.lambda[1][2], -120000.0, 1e-15, 0);
    CHECK_CLOSE(c.lambda[1][3], 200000.0, 1e-15, 0);
    CHECK_CLOSE(c.lambda[1][4], 0.0, 0, 1e-9);
    CHECK_CLOSE(c.fa[1], 120000.0, 1e-15, 0);
    CHECK_CLOSE(c.fr[1], 10000.0, 1e-15, 0);
    CHECK_CLOSE(c.m[1], 200000.0, 1e-15, 0);
    /* row 4 (t = 0.35): M = -50 kN m at 30 deg: lambda4 = 50000 sin 30 = 25000,
     * lambda5 = -50000 cos 30 = -43301.27..., m = 50000 */
    CHECK_CLOSE(c.lambda[3][3], 25000.0, 1e-12, 0);
    CHECK_CLOSE(c.lambda[3][4], -43301.270189221932, 1e-12, 0);
    CHECK_CLOSE(c.m[3], 50000.0, 1e-12, 0);
    CHECK_CLOSE(c.fa[3], 90000.0, 1e-15, 0);
}

/* lambda1..lambda5 given: Fa = -lambda3, Fr = hypot(l1, l2), M = hypot(l4, l5) (ringload.h) */
static void test_lambda_mapping(void)
{
    /* 3-4-5 triangles: l1 = 3, l2 = 4 kN -> Fr = 5 kN; l4 = 6, l5 = -8 kN m -> M = 10 kN m;
     * l3 = -50 kN -> Fa = 50 kN.  q1 at rest: qd1 = qdd1 = 0. */
    const char *path = write_file("lambda.csv",
        "\xEF\xBB\xBFt,l1,l2,l3,l4,l5,q1\n" /* a UTF-8 byte-order mark is accepted */
        "0,3,4,-50,6,-8,1\n"
        "1,3,4,-50,6,-8,1\n"
        "2,3,4,-50,6,-8,1\n");
    sl_measured_t m;
    setup(&m, path);
    add_column(&m, "t", "t", "s");
    const char *names[5] = {"l1", "l2", "l3", "l4", "l5"};
    for (int r = 0; r < 5; r++) {
        char q[16];
        snprintf(q, sizeof q, "lambda%d", r + 1);
        add_column(&m, q, names[r], r < 3 ? "kN" : "kNm");
    }
    add_column(&m, "q1", "q1", "deg");
    m.step = 1.0;
    m.step_tolerance = 1e-3;
    sl_diag_t d;
    CHECK(sl_measured_check_columns(&m, "case.xml", &d) == SL_OK);
    CHECK(sl_measured_scan(&m, &d) == SL_OK);
    capture_t c = {0};
    CHECK(sl_measured_run(&m, capture, &c, &d) == SL_OK);
    CHECK(c.n == 3);
    CHECK_CLOSE(c.fr[0], 5000.0, 1e-15, 0);
    CHECK_CLOSE(c.m[2], 10000.0, 1e-15, 0);
    CHECK_CLOSE(c.fa[1], 50000.0, 1e-15, 0);
    CHECK_CLOSE(c.q1[0], SL_PI / 180.0, 1e-15, 0); /* 1 deg */
    CHECK_CLOSE(c.qd1[1], 0.0, 0, 0);
    CHECK(sl_measured_has_signal(&m, "lambda2") && sl_measured_has_signal(&m, "qd1"));
    CHECK(!sl_measured_has_signal(&m, "FW") && !sl_measured_has_signal(&m, "Q1") && !sl_measured_has_signal(&m, "q2"));
}

/* a refused file: status, line and a piece of the message */
static void refused(const char *name, const char *text, double step, long line, const char *part)
{
    const char *path = write_file(name, text);
    sl_measured_t m;
    setup(&m, path);
    add_column(&m, "t", "t", "s");
    add_column(&m, "Fa", "Fa", "N");
    add_column(&m, "Fr", "Fr", "N");
    add_column(&m, "M", "M", "N m");
    add_column(&m, "q1", "q1", "rad");
    m.step = step;
    m.step_tolerance = step * 1e-3;
    sl_diag_t d;
    sl_diag_clear(&d);
    int st = sl_measured_scan(&m, &d);
    CHECK(st != SL_OK);
    if (d.line != line)
        fprintf(stderr, "%s: line %ld, expected %ld (%s)\n", name, d.line, line, d.message);
    CHECK(d.line == line);
    CHECK_CONTAINS(d.message, part);
    CHECK(strcmp(d.file, path) == 0);
}

static void test_refusals(void)
{
    /* line 1 the header, line 2 a comment, the rows from line 3: the repeated time is line 5 */
    refused("repeat.csv", "t,Fa,Fr,M,q1\n# logger restart below\n0,1,1,1,0\n0.1,1,1,1,0\n0.1,1,1,1,0\n", 0.0, 5,
            "does not increase");
    /* a dropped sample: 0.2 -> 0.4 with step 0.1, on line 4 */
    refused("gap.csv", "t,Fa,Fr,M,q1\n0,1,1,1,0\n0.1,1,1,1,0\n0.3,1,1,1,0\n", 0.1, 4, "time step 0.2");
    refused("missing.csv", "t,Fa,Fr,q1\n0,1,1,0\n", 0.0, 1, "no column 'M'");
    refused("nan.csv", "t,Fa,Fr,M,q1\n0,1,1,1,0\n0.1,nan,1,1,0\n", 0.0, 3, "not a finite number");
    refused("semicolon.csv", "t;Fa;Fr;M;q1\n0;1,5;1;1;0\n", 0.0, 1, "';' separated");
    refused("short.csv", "t,Fa,Fr,M,q1\n0,1,1,1,0\n1,1,1,1,0\n", 0.0, 0, "at least 3");
    /* units: a force unit on the moment, an unknown unit in the header */
    const char *path = write_file("units.csv", "t_h,Fa,Fr,M,q1\n0,1,1,1,0\n1,1,1,1,0\n2,1,1,1,0\n");
    sl_measured_t m;
    setup(&m, path);
    add_column(&m, "t", "t", "");
    add_column(&m, "Fa", "Fa", "N");
    add_column(&m, "Fr", "Fr", "N");
    add_column(&m, "M", "M", "N m");
    add_column(&m, "q1", "q1", "rad");
    sl_diag_t d;
    CHECK(sl_measured_scan(&m, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "unknown unit 'h'");
    setup(&m, path);
    add_column(&m, "t", "t", "s");
    add_column(&m, "Fa", "Fa", "N");
    add_column(&m, "Fr", "Fr", "N");
    add_column(&m, "M", "M", "kN");
    add_column(&m, "q1", "q1", "rad");
    CHECK(sl_measured_scan(&m, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "unknown unit 'kN'");
    /* the set of columns */
    setup(&m, path);
    add_column(&m, "t", "t", "s");
    add_column(&m, "Fa", "Fa", "N");
    add_column(&m, "lambda1", "Fr", "N");
    add_column(&m, "q1", "q1", "rad");
    CHECK(sl_measured_check_columns(&m, "case.xml", &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "not both");
    setup(&m, path);
    add_column(&m, "t", "t", "s");
    add_column(&m, "Fa", "Fa", "N");
    add_column(&m, "Fr", "Fr", "N");
    add_column(&m, "M", "M", "N m");
    CHECK(sl_measured_check_columns(&m, "case.xml", &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "q1");
    sl_measured_column_t col;
    CHECK(sl_measured_column_kind("q3", 2, &col, &d) == SL_EINVAL); /* a machine of 2 joints */
    CHECK(sl_measured_column_kind("Q2", 2, &col, &d) == SL_OK && col.kind == SL_MQ_JOINT_FORCE && col.index == 1);
}

/* a case with a measured cycle: one phase "measured" over the file's span, the samples counted */
static void test_case(void)
{
    write_file("hist.csv", "t_s,Fa_N,Fr_N,M_Nm,q1_rad\n10,1e5,1e4,2e5,0\n10.5,1e5,1e4,2e5,0.1\n11,1e5,1e4,2e5,0.2\n"
                           "11.5,1e5,1e4,2e5,0.2\n");
    const char *xml =
        "<dutycycle xmlns=\"urn:slewlife:dutycycle:1\" name=\"m\">\n"
        "  <machine><gravity>0 0 -9.81</gravity><ring-to-slew-axis>0 0 0</ring-to-slew-axis>\n"
        "    <body name=\"platform\" mass=\"1000\"><axis>0 0 1</axis><centre>0 0 0</centre>"
        "<inertia xx=\"1\" yy=\"1\" zz=\"1\"/></body></machine>\n"
        "  <cycle name=\"site\">\n"
        "    <measured file=\"hist.csv\" step=\"0.5\">\n"
        "      <column quantity=\"t\" name=\"t\"/><column quantity=\"Fa\" name=\"Fa\"/>\n"
        "      <column quantity=\"Fr\" name=\"Fr\"/><column quantity=\"M\" name=\"M\"/>\n"
        "      <column quantity=\"q1\" name=\"q1\"/>\n"
        "    </measured>\n"
        "  </cycle>\n"
        "</dutycycle>\n";
    char path[256];
    snprintf(path, sizeof path, "%s", write_file("case.xml", xml));
    sl_dutycycle_t dc;
    sl_diag_t d;
    int st = sl_dutycycle_load(path, &dc, &d);
    CHECK(st == SL_OK);
    if (st != SL_OK) {
        fprintf(stderr, "%s:%ld: %s\n", d.file, d.line, d.message);
        return;
    }
    CHECK(dc.n_cycles == 1 && dc.measured && dc.measured[0].present);
    CHECK(dc.cycle[0].n_phases == 1 && strcmp(dc.cycle[0].phase[0].name, "measured") == 0);
    CHECK(sl_cycle_sample_count(&dc.cycle[0]) == 4);
    CHECK_CLOSE(dc.cycle[0].phase[0].start, 10.0, 0, 0);
    CHECK_CLOSE(dc.cycle[0].phase[0].duration, 1.5, 0, 0);
    CHECK(strcmp(dc.measured[0].file, "hist.csv") == 0);
    sl_dutycycle_clear(&dc);
    /* the same case pointing at a file with a gap: refused at load with the data file's line */
    write_file("hist.csv", "t_s,Fa_N,Fr_N,M_Nm,q1_rad\n10,1e5,1e4,2e5,0\n10.5,1e5,1e4,2e5,0.1\n11.5,1e5,1e4,2e5,0.2\n");
    CHECK(sl_dutycycle_load(path, &dc, &d) == SL_EINVAL);
    CHECK(d.line == 4);
    CHECK_CONTAINS(d.file, "hist.csv");
    if (d.line != 4)
        fprintf(stderr, "%s:%ld: %s\n", d.file, d.line, d.message);
}


/* ---- HDF5 ---------------------------------------------------------------------------------- */

/* a 1-D dataset of n doubles stored as type, with a unit attribute (fixed or variable length) */
static void h5_column(hid_t file, const char *name, hid_t type, const double *v, hsize_t n, const char *unit,
                      int variable)
{
    hid_t space = H5Screate_simple(1, &n, NULL);
    hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    if (unit) {
        hid_t t = H5Tcopy(H5T_C_S1), as = H5Screate(H5S_SCALAR);
        H5Tset_size(t, variable ? H5T_VARIABLE : strlen(unit) + 1);
        hid_t a = H5Acreate2(set, "unit", t, as, H5P_DEFAULT, H5P_DEFAULT);
        if (variable)
            H5Awrite(a, t, &unit);
        else
            H5Awrite(a, t, unit);
        H5Aclose(a);
        H5Sclose(as);
        H5Tclose(t);
    }
    H5Dclose(set);
    H5Sclose(space);
}

static void h5_setup(sl_measured_t *m, const char *path)
{
    setup(m, path);
    m->format = SL_MEASURED_HDF5;
    add_column(m, "t", "/time", "");
    add_column(m, "Fa", "/loads/Fa", "");
    add_column(m, "Fr", "/loads/Fr", "kN"); /* given in the case and in the file: they agree */
    add_column(m, "M", "/loads/M", "");
    add_column(m, "q1", "/slew", "");
}

/* a history of the file at path whose columns are the root's datasets time, /Fa, /Fr, /M and
 * /q1, their units the file's */
static void h5_setup_root(sl_measured_t *m, const char *path, const char *time)
{
    setup(m, path);
    m->format = SL_MEASURED_HDF5;
    add_column(m, "t", time, "");
    add_column(m, "Fa", "/Fa", "");
    add_column(m, "Fr", "/Fr", "");
    add_column(m, "M", "/M", "");
    add_column(m, "q1", "/q1", "");
}

/* t, Fa, Fr, M, q1 (5 samples); bad: 0 good, 1 NaN in Fa at sample 2, 2 time back at sample 3,
 * 3 M one sample short, 4 no q1 dataset, 5 an unknown unit on M */
static const char *h5_file(const char *name, int bad)
{
    static char path[256];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(H5Gcreate2(f, "loads", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    double t[5] = {0, 0.5, 1.0, 1.5, 2.0}, fa[5] = {100, 110, 120, 130, 140}, fr[5] = {5, 5, 6, 6, 7};
    double m[5] = {-200, -100, 0, 100, 200}, q1[5] = {0, 0, 10, 20, 20};
    if (bad == 1)
        fa[2] = NAN;
    if (bad == 2)
        t[3] = 0.9;
    h5_column(f, "/time", H5T_IEEE_F64LE, t, 5, "s", 0);
    h5_column(f, "/loads/Fa", H5T_IEEE_F32LE, fa, 5, "kN", 1);       /* float32, a variable-length unit */
    h5_column(f, "/loads/Fr", H5T_STD_I32LE, fr, 5, "kN", 0);        /* integers (an ADC's counts) */
    h5_column(f, "/loads/M", H5T_IEEE_F64LE, m, bad == 3 ? 4 : 5, bad == 5 ? "ft lbf" : "kN·m", 0);
    if (bad != 4)
        h5_column(f, "/slew", H5T_IEEE_F64LE, q1, 5, "deg", 1);
    H5Fclose(f);
    return path;
}

static void test_hdf5(void)
{
    CHECK(sl_measured_hdf5_available());
    sl_measured_t m;
    sl_diag_t d;
    h5_setup(&m, h5_file("good.h5", 0));
    int st = sl_measured_scan(&m, &d);
    CHECK(st == SL_OK);
    if (st != SL_OK) {
        fprintf(stderr, "%s: %s\n", d.file, d.message);
        return;
    }
    CHECK(m.n_samples == 5);
    capture_t c = {0};
    CHECK(sl_measured_run(&m, capture, &c, &d) == SL_OK);
    CHECK(c.n == 5);
    /* sample 3: Fa 130 kN, Fr 6 kN, M 100 kN m (psi 0: lambda5 = M); q1 20 deg;
     * q1 = 0, 0, 10, 20, 20 deg at 0.5 s steps: qd1 at sample 1 = (10 - 0) / 1 s = 10 deg/s,
     * sample 3 = (20 - 10) / 1 s = 10 deg/s; qdd1 at sample 2 = (20 - 2*10 + 0) / 0.25 = 0 */
    CHECK_CLOSE(c.fa[3], 130000.0, 1e-15, 0);
    CHECK_CLOSE(c.fr[3], 6000.0, 1e-15, 0);
    CHECK_CLOSE(c.lambda[3][4], 100000.0, 1e-15, 0);
    CHECK_CLOSE(c.m[0], 200000.0, 1e-15, 0);
    CHECK_CLOSE(c.q1[3], 20.0 * SL_PI / 180.0, 1e-15, 0);
    CHECK_CLOSE(c.qd1[1], 10.0 * SL_PI / 180.0, 1e-12, 0);
    CHECK_CLOSE(c.qd1[3], 10.0 * SL_PI / 180.0, 1e-12, 0);
    CHECK_CLOSE(c.qdd1[2], 0.0, 0, 1e-12);
    struct { int bad; const char *part; } cases[] = {
        {1, "dataset '/loads/Fa' sample 2: nan is not a finite number\0"},
        {2, "dataset '/time' sample 3: time 0.9 s does not increase"},
        {3, "dataset '/loads/M' has 4 samples"},
        {4, "no dataset '/slew'"},
        {5, "unknown unit 'ft lbf'"}};
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char name[32];
        snprintf(name, sizeof name, "bad%d.h5", cases[k].bad);
        h5_setup(&m, h5_file(name, cases[k].bad));
        sl_diag_clear(&d);
        CHECK(sl_measured_scan(&m, &d) == SL_EINVAL);
        CHECK_CONTAINS(d.message, cases[k].part);
        CHECK_CONTAINS(d.file, name);
        if (k == 0)
            CHECK(strcmp(d.message, cases[k].part) == 0); /* the whole message */
    }
    /* a CSV file read as HDF5 */
    h5_setup(&m, write_file("not.h5", "t,Fa\n0,1\n"));
    CHECK(sl_measured_scan(&m, &d) == SL_EINVAL);
    CHECK_CONTAINS(d.message, "not an HDF5 file");
}

/* ---- the HDF5 reading process ---------------------------------------------------------------- */

/* the pids of this process's children (/proc/self/task/PID/children), up to max; their count */
static int children_of_self(long *pid, int max)
{
    char path[64];
    snprintf(path, sizeof path, "/proc/self/task/%ld/children", (long)getpid());
    FILE *f = fopen(path, "r");
    int n = 0;
    while (f && n < max && fscanf(f, "%ld", &pid[n]) == 1)
        n++;
    if (f)
        fclose(f);
    return n;
}

/* a sink that sends signal sig to the reading process at sample `at` (raise: to itself) */
typedef struct {
    size_t at;
    int sig, sent, self;
    int report;                /* a pipe: the reading process's pid written to it first */
} killer_t;

static int killer(void *ctx, const sl_ringload_sample_t *x)
{
    killer_t *k = ctx;
    if (x->index != k->at)
        return SL_OK;
    long pid[8];
    int n = children_of_self(pid, 8);
    for (int i = 0; i < n; i++) {
        if (k->report >= 0 && write(k->report, &pid[i], sizeof pid[i]) != (ssize_t)sizeof pid[i])
            return SL_EIO;
        k->sent += kill((pid_t)pid[i], k->sig) == 0;
    }
    if (k->self)
        raise(SIGKILL);
    return SL_OK;
}

/* 1 when process pid is gone (no such process, or a zombie of another parent's) */
static int gone(long pid)
{
    char path[64], state = '?';
    snprintf(path, sizeof path, "/proc/%ld/stat", pid);
    FILE *f = fopen(path, "r");
    if (!f)
        return 1;
    int got = fscanf(f, "%*d (%*[^)]) %c", &state) == 1;
    fclose(f);
    return got && state == 'Z';
}

/* column name of layout: chunked by chunk samples (0: contiguous), deflate-compressed when
 * deflate (shuffled first when it is 2) */
static void h5_chunked(hid_t file, const char *name, hid_t type, const double *v, hsize_t n, const char *unit,
                       hsize_t chunk, int deflate)
{
    hid_t space = H5Screate_simple(1, &n, NULL), dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (chunk)
        H5Pset_chunk(dcpl, 1, &chunk);
    if (deflate == 2)
        H5Pset_shuffle(dcpl);
    if (deflate)
        H5Pset_deflate(dcpl, 1);
    hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    hid_t t = H5Tcopy(H5T_C_S1), as = H5Screate(H5S_SCALAR);
    H5Tset_size(t, strlen(unit) + 1);
    hid_t a = H5Acreate2(set, "unit", t, as, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, unit);
    H5Aclose(a);
    H5Sclose(as);
    H5Tclose(t);
    H5Dclose(set);
    H5Pclose(dcpl);
    H5Sclose(space);
}

/* the values written for sample i (each exact in a float: integers below 2^24 plus a power of 2) */
static double chunks_fa(size_t i) { return (double)(i % 9973) + 0.25; }
static double chunks_fr(size_t i) { return (double)(i % 7919) + 0.5; }
static double chunks_m(size_t i) { return (double)(i % 8191) + 0.125; }

typedef struct {
    size_t n, bad, first;
} chunks_t;

/* every sample against the values written, in SI (kN and kN m times 1000, units.c) */
static int chunks_sink(void *ctx, const sl_ringload_sample_t *x)
{
    chunks_t *c = ctx;
    size_t i = x->index;
    c->bad += i != c->first + c->n || x->info.t != 0.01 * (double)i || x->fa != chunks_fa(i) * 1000.0 ||
              x->fr != chunks_fr(i) * 1000.0 || x->m != chunks_m(i) * 1000.0 || x->q[0] != 1e-4 * (double)i;
    c->n++;
    return SL_OK;
}

/* the datasets' layouts as exporters write them, chunks that do not meet the blocks of
 * SL_MEASURED_CHUNK (65536) rows: the time contiguous, Fa float32 in chunks of 1000, Fr in
 * deflated chunks of 700, M in chunks of 65553 (each one across two blocks), q1 shuffled and
 * deflated in chunks of 140000 (1.12 MB, more than the library's chunk cache of 1 MiB);
 * 150000 samples (blocks of 65536, 65536, 18928).  Unfiltered chunks are read without the
 * library's chunk cache, Fr's through it, q1's through a cache of one chunk (measured_hdf5.c
 * dataset_open, chunk_cache_for): every sample of a run and of a piece (70001 to 140002,
 * across both block ends) is the value written (the reference: the functions above) */
static void test_hdf5_chunks(void)
{
    enum { N = 150000 };
    static double t[N], fa[N], fr[N], mm[N], q1[N];
    for (size_t i = 0; i < N; i++) {
        t[i] = 0.01 * (double)i;
        fa[i] = chunks_fa(i);
        fr[i] = chunks_fr(i);
        mm[i] = chunks_m(i);
        q1[i] = 1e-4 * (double)i;
    }
    char path[256];
    snprintf(path, sizeof path, "%s/chunks.h5", dir);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    h5_chunked(f, "/time", H5T_IEEE_F64LE, t, N, "s", 0, 0);
    h5_chunked(f, "/Fa", H5T_IEEE_F32LE, fa, N, "kN", 1000, 0);
    h5_chunked(f, "/Fr", H5T_IEEE_F64LE, fr, N, "kN", 700, 1);
    h5_chunked(f, "/M", H5T_IEEE_F64LE, mm, N, "kN·m", 65553, 0);
    h5_chunked(f, "/q1", H5T_IEEE_F64LE, q1, N, "rad", 140000, 2);
    H5Fclose(f);
    sl_measured_t m;
    sl_diag_t d;
    h5_setup_root(&m, path, "/time");
    CHECK(sl_measured_scan(&m, &d) == SL_OK && m.n_samples == N);
    chunks_t c = {0, 0, 0};
    CHECK(sl_measured_run(&m, chunks_sink, &c, &d) == SL_OK);
    CHECK(c.n == N && c.bad == 0);
    c = (chunks_t){0, 0, 70001};
    CHECK(sl_measured_run_range(&m, 70001, 140003, chunks_sink, &c, &d) == SL_OK);
    CHECK(c.n == 70002 && c.bad == 0);
}

/* the derivatives of q1 of an HDF5 history, which the reading process makes for the rows inside
 * a block and the core for a block's first rows (measured_hdf5.c: lib_derive): q1 = 0.1 + 0.5 t
 * + 0.001 t^2 rad (t float32 in ms, q1 in mrad, so both are scaled) over 150000 samples at 0.01 s
 * (three blocks of 65536 rows and parts of 1024).  Reference: the quadratic's own derivatives,
 * qd1 = 0.5 + 0.002 t rad/s and qdd1 = 0.002 rad/s^2 (the three-point formulas are exact on a
 * quadratic: test_loads_mapping; float32 rounding of t is in the t the sample carries); and a
 * piece from sample 65530 (its first rows' derivatives made by the core, not the reading
 * process) hands every sample's qd1 and qdd1 bit for bit as the whole run does */
typedef struct {
    size_t n, first, bad_exact, bad_bits;
    double *qd, *qdd;                 /* the whole run's, by sample */
} derive_t;

static int derive_sink(void *ctx, const sl_ringload_sample_t *x)
{
    derive_t *c = ctx;
    size_t i = x->index;
    double t = x->info.t;
    if (!c->first) { /* the whole run: against the quadratic */
        c->qd[i] = x->qd[0];
        c->qdd[i] = x->qdd[0];
        c->bad_exact += !(fabs(x->qd[0] - (0.5 + 0.002 * t)) <= 1e-7 && fabs(x->qdd[0] - 0.002) <= 1e-5);
    } else
        c->bad_bits += memcmp(&c->qd[i], &x->qd[0], sizeof(double)) != 0 || memcmp(&c->qdd[i], &x->qdd[0], sizeof(double)) != 0;
    c->n++;
    return SL_OK;
}

static void test_hdf5_derivatives(void)
{
    enum { N = 150000 };
    static double t[N], q1[N], v[N], qd[N], qdd[N];
    for (size_t i = 0; i < N; i++) {
        t[i] = 10.0 * (double)i; /* ms */
        double ts = (double)(float)t[i] / 1000.0;
        q1[i] = 1000.0 * (0.1 + 0.5 * ts + 0.001 * ts * ts); /* mrad, of the float32 time */
        v[i] = 100.0;
    }
    char path[256];
    snprintf(path, sizeof path, "%s/derive.h5", dir);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    h5_column(f, "/t", H5T_IEEE_F32LE, t, N, "ms", 0);
    h5_column(f, "/Fa", H5T_IEEE_F64LE, v, N, "kN", 0);
    h5_column(f, "/Fr", H5T_IEEE_F64LE, v, N, "kN", 0);
    h5_column(f, "/M", H5T_IEEE_F64LE, v, N, "kN·m", 0);
    h5_column(f, "/q1", H5T_IEEE_F64LE, q1, N, "mrad", 0);
    H5Fclose(f);
    sl_measured_t m;
    sl_diag_t d;
    h5_setup_root(&m, path, "/t");
    CHECK(sl_measured_scan(&m, &d) == SL_OK && m.n_samples == N);
    derive_t c = {0, 0, 0, 0, qd, qdd};
    CHECK(sl_measured_run(&m, derive_sink, &c, &d) == SL_OK);
    CHECK(c.n == N && c.bad_exact == 0);
    c.n = 0;
    c.first = 65530;
    CHECK(sl_measured_run_range(&m, 65530, 131080, derive_sink, &c, &d) == SL_OK);
    CHECK(c.n == 131080 - 65530 && c.bad_bits == 0);
}

/* the reading process killed or stopped mid-read: a refusal, and no process left behind; the
 * reader's process killed (SIGKILL): the reading process dies with it (PR_SET_PDEATHSIG).  A
 * history of 10^6 samples: 16 blocks of SL_MEASURED_CHUNK, more than the 3 read ahead */
static void test_hdf5_child(void)
{
    enum { N = 1000000 };
    static double t[N], v[N];
    for (size_t i = 0; i < N; i++) {
        t[i] = 0.01 * (double)i;
        v[i] = 100.1 + (double)(i % 50);
    }
    char path[256];
    snprintf(path, sizeof path, "%s/long.h5", dir);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(H5Gcreate2(f, "loads", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    h5_column(f, "/time", H5T_IEEE_F64LE, t, N, "s", 0);
    h5_column(f, "/loads/Fa", H5T_IEEE_F32LE, v, N, "kN", 1);
    h5_column(f, "/loads/Fr", H5T_IEEE_F64LE, v, N, "kN", 0);
    h5_column(f, "/loads/M", H5T_IEEE_F64LE, v, N, "kN·m", 0);
    h5_column(f, "/slew", H5T_IEEE_F64LE, v, N, "deg", 0);
    H5Fclose(f);
    sl_measured_t m;
    sl_diag_t d;
    h5_setup(&m, path);
    CHECK(sl_measured_scan(&m, &d) == SL_OK);
    CHECK(m.n_samples == N);
    long pid[8];
    CHECK(children_of_self(pid, 8) == 0); /* the scan's reading process reaped */
    /* Fa is float32 in the file: each sample the float made a double (exact, C11 6.3.1.5), then
     * kN to N; 123457 = 2469 * 50 + 7: 107.1 as a float */
    capture_t c = {0};
    CHECK(sl_measured_run_range(&m, 123457, 123458, capture, &c, &d) == SL_OK && c.n == 1);
    CHECK(c.fa[0] == (double)(float)107.1 * 1000.0 && c.fa[0] != 107.1 * 1000.0);
    CHECK(c.fr[0] == 107.1 * 1000.0); /* float64 */
    /* killed at sample 70000 (block 1 of 16) */
    killer_t k = {70000, SIGKILL, 0, 0, -1};
    sl_diag_clear(&d);
    CHECK(sl_measured_run(&m, killer, &k, &d) == SL_EINVAL);
    CHECK(k.sent == 1);
    CHECK_CONTAINS(d.message, "a damaged HDF5 file: the HDF5 library failed reading its samples");
    CHECK_CONTAINS(d.message, "(signal 9)");
    CHECK_CONTAINS(d.file, "long.h5");
    CHECK(children_of_self(pid, 8) == 0);
    /* stopped (a hang): no answer within the timeout, then killed and reaped */
    sl_measured_hdf5_set_timeout(300);
    k = (killer_t){70000, SIGSTOP, 0, 0, -1};
    sl_diag_clear(&d);
    CHECK(sl_measured_run(&m, killer, &k, &d) == SL_EINVAL);
    CHECK(k.sent == 1);
    CHECK_CONTAINS(d.message, "a damaged HDF5 file: the HDF5 library gave no answer in 0.3 s reading its samples");
    CHECK(children_of_self(pid, 8) == 0);
    sl_measured_hdf5_set_timeout(0); /* the default */
    /* a piece, a light open: no process left behind either */
    CHECK(sl_measured_run_range(&m, 200000, 300000, NULL, NULL, &d) == SL_OK);
    sl_measured_t light = m;
    CHECK(sl_measured_open_light(&light, &d) == SL_OK && light.n_samples == N);
    CHECK(children_of_self(pid, 8) == 0);
    /* the reader's own process killed mid-read: its reading process does not read on */
    int fds[2];
    CHECK(pipe(fds) == 0);
    fflush(NULL);
    pid_t reader = fork();
    if (reader == 0) {
        close(fds[0]);
        k = (killer_t){70000, 0, 0, 1, fds[1]}; /* signal 0: its pid reported, then the reader killed */
        sl_measured_run(&m, killer, &k, &d);
        _exit(0);
    }
    close(fds[1]);
    long child = 0;
    CHECK(read(fds[0], &child, sizeof child) == (ssize_t)sizeof child);
    close(fds[0]);
    int status = 0;
    CHECK(waitpid(reader, &status, 0) == reader && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    int waited = 0;
    struct timespec tick = {0, 10000000};
    while (child > 0 && !gone(child) && waited++ < 200)
        nanosleep(&tick, NULL); /* PR_SET_PDEATHSIG: at once; 2 s at most */
    CHECK(child > 0 && gone(child));
}

/* The light open of a CSV (a piece's: its rows counted by their line ends, measured.h) against the
 * scan on a file of 140001 rows with what series.c skips (a BOM, a comment before the header,
 * CRLF ends, blank lines of spaces, tabs and a lone CR, indented comments) every 997 rows, and a
 * row whose CR is not at its end: the same count, first and last time (the text written: 0 and
 * 140 s), no digest of the file, and samples from the rows past the index's places (65536,
 * 131072) bit for bit those of the scanned file's run */
static void test_csv_light(void)
{
    enum { N = 140001 };
    char path[256];
    snprintf(path, sizeof path, "%s/light.csv", dir);
    FILE *f = fopen(path, "wb");
    CHECK(f != NULL);
    if (!f)
        return;
    fputs("\xEF\xBB\xBF# a comment before the header\r\nt_s,Fa_N,Fr_N,M_Nm,q1_rad\r\n", f);
    for (long k = 0; k < N; k++) {
        fprintf(f, "%s%.3f,%ld,%ld,%ld,%.6f\r\n", k % 5 == 0 ? "  " : "", 0.001 * (double)k, 1000 + k % 17,
                200 + k % 5, 5000 + k % 23, 0.0001 * (double)(k % 1000));
        if (k % 997 == 0)
            fputs("   \r\n\t\n\r\n  # an indented comment\n\n", f);
    }
    fclose(f);
    sl_measured_t full, light;
    sl_diag_t d;
    sl_measured_t *ms[2] = {&full, &light};
    for (int i = 0; i < 2; i++) {
        setup(ms[i], path);
        add_column(ms[i], "t", "t", "");
        add_column(ms[i], "Fa", "Fa", "");
        add_column(ms[i], "Fr", "Fr", "");
        add_column(ms[i], "M", "M", "");
        add_column(ms[i], "q1", "q1", "");
    }
    CHECK(sl_measured_scan(&full, &d) == SL_OK);
    CHECK(sl_measured_open_light(&light, &d) == SL_OK);
    CHECK(light.light == 1 && full.light == 0);
    CHECK(full.n_samples == N && light.n_samples == N);
    CHECK(light.t_first == 0.0 && light.t_last == strtod("140.000", NULL) && light.t_last == full.t_last);
    static const unsigned char zero[32];
    CHECK(memcmp(light.sha256, zero, 32) == 0 && memcmp(full.sha256, zero, 32) != 0);
    const size_t at[] = {0, 65535, 65536, 131071, 131075, N - 5};
    for (size_t i = 0; i < sizeof at / sizeof at[0]; i++) {
        capture_t a, b;
        memset(&a, 0, sizeof a);
        memset(&b, 0, sizeof b);
        CHECK(sl_measured_run_range(&full, at[i], at[i] + 5, capture, &a, &d) == SL_OK);
        CHECK(sl_measured_run_range(&light, at[i], at[i] + 5, capture, &b, &d) == SL_OK);
        CHECK(a.n == 5 && b.n == 5 && memcmp(&a, &b, sizeof a) == 0);
        CHECK(b.index[0] == at[i] && fabs(b.t[0] - 0.001 * (double)at[i]) < 1e-12);
    }
    unsigned char ra[32], rb[32];
    CHECK(sl_measured_rows_sha256(&full, 70000, 70100, ra, &d) == SL_OK);
    CHECK(sl_measured_rows_sha256(&light, 70000, 70100, rb, &d) == SL_OK && memcmp(ra, rb, 32) == 0);
    /* a history shorter than the index's step (no place kept): its last row read from the start
     * again (the shipped measured case's 5401 rows failed so: the first row's read had moved on) */
    f = fopen(path, "wb");
    if (f) {
        fputs("# two comment lines\n# before the header\nt_s,Fa_N,Fr_N,M_Nm,q1_rad\n", f);
        for (int k = 0; k < 100; k++)
            fprintf(f, "%.3f,1000,200,5000,%.3f\n", 0.001 * k, 0.01 * k);
        fclose(f);
    }
    setup(&light, path);
    add_column(&light, "t", "t", "");
    add_column(&light, "Fa", "Fa", "");
    add_column(&light, "Fr", "Fr", "");
    add_column(&light, "M", "M", "");
    add_column(&light, "q1", "q1", "");
    CHECK(sl_measured_open_light(&light, &d) == SL_OK);
    CHECK(light.n_samples == 100 && light.t_first == 0.0 && light.t_last == strtod("0.099", NULL));
    /* a row with a CR inside it (not at its end) is a row to the scan too: refused by its value */
    f = fopen(path, "ab");
    if (f) {
        fputs(" \r x\n", f);
        fclose(f);
    }
    setup(&light, path);
    add_column(&light, "t", "t", "");
    add_column(&light, "Fa", "Fa", "");
    add_column(&light, "Fr", "Fr", "");
    add_column(&light, "M", "M", "");
    add_column(&light, "q1", "q1", "");
    CHECK(sl_measured_open_light(&light, &d) != SL_OK || light.n_samples == N + 1);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/slewlife_test_measured_%ld", (long)getpid());
    char cmd[128];
    snprintf(cmd, sizeof cmd, "mkdir -p %s", dir);
    if (system(cmd) != 0)
        return 1;
    test_lambda_sources();
    test_loads_mapping();
    test_lambda_mapping();
    test_refusals();
    test_case();
    test_csv_light();
    test_hdf5();
    test_hdf5_chunks();
    test_hdf5_derivatives();
    test_hdf5_child();
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0)
        return 1;
    return check_report("test_measured");
}
