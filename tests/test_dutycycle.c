/* test_dutycycle.c — the duty-cycle loader: the paper's case as printed, unit conversion
 * (a file in mm, deg, t, kN and t·m² equals its SI twin), laws of every kind, and errors with
 * file, line and field.  The corpus of hostile files is tests/bad-input (run by ctest). */
#include "check.h"
#include "dutycycle.h"

#include <stdlib.h>

static const char *write_tmp(const char *name, const char *text)
{
    static char path[256];
    snprintf(path, sizeof path, "/tmp/slewlife_test_dc_%s.xml", name);
    FILE *f = fopen(path, "wb");
    fputs(text, f);
    fclose(f);
    return path;
}

static void test_paper_case(void)
{
    sl_dutycycle_t dc;
    sl_diag_t d;
    CHECK(sl_dutycycle_load("cases/salinic-digging.xml", &dc, &d) == SL_OK);
    CHECK(dc.machine.n_bodies == 4 && dc.n_cycles == 1);
    const sl_body_t *b = dc.machine.body;
    CHECK_CLOSE(b[0].mass, 6420.0, 0, 0);
    CHECK_CLOSE(b[0].centre[1], 0.61 * cos(3.49305), 1e-15, 0);  /* polar form, DESIGN.md */
    CHECK_CLOSE(b[0].centre[2], 0.61 * sin(3.49305), 1e-15, 0);
    CHECK_CLOSE(b[0].next_joint[1], 0.05, 1e-15, 0);
    CHECK_CLOSE(b[1].inertia[0], 14250.6, 0, 0);
    CHECK(b[1].planar && !b[0].planar);
    CHECK_CLOSE(dc.machine.tool[1], 1.33 * cos(1.92), 1e-15, 0);
    CHECK_CLOSE(dc.machine.bottom_angle, 1.0472, 0, 0);
    CHECK_CLOSE(dc.machine.ring_to_slew_axis[2], 0.76, 0, 0);
    const sl_phase_t *ph = &dc.cycle[0].phase[0];
    CHECK(ph->n_steps == 300 && ph->force.kind == SL_LAW_POLYNOMIAL);
    CHECK_CLOSE(ph->force.coef[1], 35993.6, 1e-15, 0);          /* kN -> N */
    CHECK(sl_cycle_sample_count(&dc.cycle[0]) == 301);
    CHECK(dc.n_warnings == 0);
    sl_dutycycle_clear(&dc);
    sl_dutycycle_clear(NULL);
}

static const char *machine_si =
    "<machine><ring-to-slew-axis>0 0 0.76</ring-to-slew-axis>"
    "<body name='platform' mass='6420'><axis>0 0 1</axis><centre>0.1 0.2 0.3</centre>"
    "<next-joint length='0.05' angle='0'/><inertia xx='1000' yy='2000' zz='2500' xy='-10'/></body>"
    "<body name='boom' mass='1566'><axis>1 0 0</axis><centre length='2.71' angle='0.2566'/>"
    "<inertia planar-xx='14250.6'/><tool length='1.33' angle='1.92' bottom-angle='1.0472' delta='0.1'/></body>"
    "<payload name='soil' body='boom' mass='800'><centre>0 0.5 0</centre><inertia xx='10' yy='10' zz='10'/></payload>"
    "</machine>";
static const char *machine_units =
    "<machine><ring-to-slew-axis unit='mm'>0 0 760</ring-to-slew-axis>"
    "<body name='platform' mass='6.42' mass-unit='t'><axis>0 0 1</axis><centre unit='mm'>100 200 300</centre>"
    "<next-joint length='50' angle='0' unit='mm' angle-unit='deg'/><inertia xx='1' yy='2' zz='2.5' xy='-0.01' unit='t·m²'/></body>"
    "<body name='boom' mass='1566' mass-unit='kg'><axis>1 0 0</axis><centre length='2710' unit='mm' angle='14.7020970' angle-unit='deg'/>"
    "<inertia planar-xx='14.2506' unit='t*m^2'/><tool length='1330' unit='mm' angle='110.0078967' angle-unit='deg' bottom-angle='60.0001403' delta='5.7295780' /></body>"
    "<payload name='soil' body='boom' mass='0.8' mass-unit='t'><centre unit='mm'>0 500 0</centre><inertia xx='10' yy='10' zz='10'/></payload>"
    "</machine>";

static void test_units(void)
{
    char a[4096], b[4096];
    const char *cycle_si =
        "<cycle name='c' step='0.1'><phase name='dig' duration='1'>"
        "<joint body='platform'><rest-to-rest from='0' to='0.5'/></joint>"
        "<joint body='boom'><table ends='at-rest'>0 0 0.5 0.2 1 0.1</table></joint>"
        "<digging-force><polynomial>0 1000</polynomial></digging-force><carry payload='soil'/></phase></cycle>";
    const char *cycle_units =
        "<cycle name='c' step='0.1'><phase name='dig' duration='1'>"
        "<joint body='platform' unit='deg'><rest-to-rest from='0' to='28.6478898'/></joint>"
        "<joint body='boom'><table ends='at-rest'>0 0 0.5 0.2 1 0.1</table></joint>"
        "<digging-force unit='kN'><polynomial>0 1</polynomial></digging-force><carry payload='soil'/></phase></cycle>";
    snprintf(a, sizeof a, "<dutycycle xmlns='urn:slewlife:dutycycle:1' name='si'>%s%s</dutycycle>", machine_si, cycle_si);
    snprintf(b, sizeof b, "<dutycycle xmlns='urn:slewlife:dutycycle:1' name='units'>%s%s</dutycycle>", machine_units, cycle_units);
    sl_dutycycle_t da, db;
    sl_diag_t d;
    int sa = sl_dutycycle_load(write_tmp("si", a), &da, &d);
    if (sa) fprintf(stderr, "%s:%ld: %s\n", d.file, d.line, d.message);
    int sb = sl_dutycycle_load(write_tmp("units", b), &db, &d);
    if (sb) fprintf(stderr, "%s:%ld: %s\n", d.file, d.line, d.message);
    CHECK(sa == SL_OK && sb == SL_OK);
    if (sa || sb) return;
    for (size_t i = 0; i < 2; i++) {
        const sl_body_t *x = &da.machine.body[i], *y = &db.machine.body[i];
        CHECK_CLOSE(y->mass, x->mass, 1e-12, 0);
        for (int k = 0; k < 3; k++) {
            CHECK_CLOSE(y->centre[k], x->centre[k], 1e-6, 1e-9);
            CHECK_CLOSE(y->next_joint[k], x->next_joint[k], 1e-6, 1e-9);
        }
        for (int k = 0; k < 9; k++) CHECK_CLOSE(y->inertia[k], x->inertia[k], 1e-12, 1e-12);
    }
    CHECK_CLOSE(da.machine.body[0].inertia[1], -10.0, 0, 0); /* xy, symmetric */
    CHECK_CLOSE(da.machine.body[0].inertia[3], -10.0, 0, 0);
    for (int k = 0; k < 3; k++) CHECK_CLOSE(db.machine.tool[k], da.machine.tool[k], 1e-6, 1e-9);
    CHECK_CLOSE(db.machine.delta, 0.1, 1e-6, 0);
    CHECK_CLOSE(db.machine.payload[0].mass, 800.0, 1e-12, 0);
    CHECK(db.machine.payload_body[0] == 1 && db.cycle[0].phase[0].payload == 0);
    double oa[3], ob[3];
    sl_law_eval(&da.cycle[0].phase[0].joint[0], 0.7, oa);
    sl_law_eval(&db.cycle[0].phase[0].joint[0], 0.7, ob);
    CHECK_CLOSE(ob[0], oa[0], 1e-6, 0);
    sl_law_eval(&da.cycle[0].phase[0].force, 0.5, oa);
    CHECK_CLOSE(oa[0], 500.0, 1e-12, 0);
    CHECK(da.n_warnings >= 1 && da.n_defaults >= 1); /* planar inertia in a slewing cycle; gravity default */
    sl_dutycycle_clear(&da);
    sl_dutycycle_clear(&db);
}

static void test_errors_name_line_and_field(void)
{
    sl_dutycycle_t dc;
    sl_diag_t d;
    const char *p = write_tmp("mass",
        "<dutycycle xmlns='urn:slewlife:dutycycle:1' name='x'>\n<machine>\n"
        "<ring-to-slew-axis>0 0 1</ring-to-slew-axis>\n<body name='b' mass='-3'>\n<axis>0 0 1</axis>\n"
        "<centre>0 0 0</centre><inertia xx='1' yy='1' zz='1'/></body></machine>\n"
        "<cycle name='c' step='0.5'><phase name='p' duration='1'><joint body='b'><polynomial>0</polynomial></joint></phase></cycle></dutycycle>");
    CHECK(sl_dutycycle_load(p, &dc, &d) == SL_EINVAL);
    CHECK(d.line == 4);
    CHECK_CONTAINS(d.message, "body 'b'@mass: must be > 0 kg");
    CHECK(strcmp(d.file, p) == 0);
    CHECK(sl_dutycycle_load("/nonexistent.xml", &dc, &d) == SL_EIO);
    CHECK(strlen(sl_dutycycle_schema()) > 1000);
}

int main(void)
{
    test_paper_case();
    test_units();
    test_errors_name_line_and_field();
    return check_report("test_dutycycle");
}
