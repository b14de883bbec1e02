/* SPDX-License-Identifier: Apache-2.0 */
/* test_units.c — the one unit table (base/units.h).  References: the SI brochure (BIPM, 9th
 * ed., 2019): the prefixes (table 7: k 1e3, M 1e6, G 1e9, m 1e-3, µ 1e-6), the bar (1e5 Pa)
 * and the degree (pi/180 rad) of table 8, the tonne (1e3 kg).  Bad input first: a unit of
 * another kind (a pressure in mm, a force in deg) is no unit (factor 0).  Then every unit the
 * case schema enumerates (standards/dutycycle.xsd, its *Unit simple types, read here) is in
 * the table under the kind its readers ask for, so the schema and the table cannot drift.  The
 * names a message lists come from the table (sl_unit_names). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "units.h"

/* the enumeration values of <xs:simpleType name="type"> in the XSD text, each checked */
static int check_schema_type(const char *xsd, const char *type, sl_unit_kind_t kind)
{
    char open[96];
    snprintf(open, sizeof open, "<xs:simpleType name=\"%s\">", type);
    const char *p = strstr(xsd, open), *end = p ? strstr(p, "</xs:simpleType>") : NULL;
    int n = 0;
    CHECK(p != NULL && end != NULL);
    while (p && end && (p = strstr(p, "<xs:enumeration value=\"")) && p < end) {
        p += strlen("<xs:enumeration value=\"");
        char name[32];
        size_t len = (size_t)(strchr(p, '"') - p);
        CHECK(len < sizeof name);
        snprintf(name, sizeof name, "%.*s", (int)len, p);
        if (!(sl_unit_factor(kind, name) > 0.0))
            fprintf(stderr, "schema type %s: unit '%s' is not in the table as kind %d\n", type, name, (int)kind);
        CHECK(sl_unit_factor(kind, name) > 0.0);
        n++;
    }
    CHECK(n >= 2); /* every unit type of the schema offers at least two units */
    return n;
}

/* the names a message lists (sl_unit_names): bad input first (no kind, no room), then the force's
 * three of the SI brochure (N, kN, MN), cut to the buffer, and every name listed of every kind
 * a unit of that kind */
static void test_names(void)
{
    char buf[256] = "x";
    sl_unit_names(SL_UNIT_KINDS, buf, sizeof buf);
    CHECK(strcmp(buf, "") == 0);
    sl_unit_names(SL_UNIT_FORCE, buf, 0); /* no room: buf untouched */
    CHECK(strcmp(buf, "") == 0);
    sl_unit_names(SL_UNIT_FORCE, buf, sizeof buf);
    CHECK(strcmp(buf, "N, kN, MN") == 0);
    sl_unit_names(SL_UNIT_TIME, buf, sizeof buf);
    CHECK(strcmp(buf, "s, ms") == 0);
    sl_unit_names(SL_UNIT_FORCE, buf, 5);
    CHECK(strlen(buf) == 4 && strncmp(buf, "N, k", 4) == 0);
    for (int kind = 0; kind < SL_UNIT_KINDS; kind++) {
        sl_unit_names((sl_unit_kind_t)kind, buf, sizeof buf);
        int n = 0;
        for (char *name = strtok(buf, ","); name; name = strtok(NULL, ",")) {
            name += name[0] == ' ';
            CHECK(sl_unit_factor((sl_unit_kind_t)kind, name) > 0.0);
            n++;
        }
        CHECK(n >= 2); /* every kind has at least two spellings */
    }
}

int main(void)
{
    test_names();
    /* bad input: the wrong kind, an unknown spelling, an empty name, no kind */
    CHECK(sl_unit_factor(SL_UNIT_PRESSURE, "mm") == 0.0);
    CHECK(sl_unit_factor(SL_UNIT_FORCE, "deg") == 0.0);
    CHECK(sl_unit_factor(SL_UNIT_LENGTH, "Pa") == 0.0);
    CHECK(sl_unit_factor(SL_UNIT_MOMENT, "kN") == 0.0);
    CHECK(sl_unit_factor(SL_UNIT_FORCE, "kn") == 0.0); /* case matters: kN */
    CHECK(sl_unit_factor(SL_UNIT_LENGTH, "") == 0.0);
    CHECK(sl_unit_factor(SL_UNIT_KINDS, "m") == 0.0);

    /* the SI brochure's factors */
    CHECK(sl_unit_factor(SL_UNIT_LENGTH, "mm") == 1e-3);
    CHECK(sl_unit_factor(SL_UNIT_LENGTH, "µm") == 1e-6);
    CHECK(sl_unit_factor(SL_UNIT_AREA, "mm²") == 1e-6);
    CHECK(sl_unit_factor(SL_UNIT_PRESSURE, "bar") == 1e5);
    CHECK(sl_unit_factor(SL_UNIT_PRESSURE, "kPa") == 1e3);
    CHECK(sl_unit_factor(SL_UNIT_PRESSURE, "GPa") == 1e9);
    CHECK(sl_unit_factor(SL_UNIT_MASS, "t") == 1e3);
    CHECK(sl_unit_factor(SL_UNIT_INERTIA, "t·m²") == 1e3);
    CHECK(sl_unit_factor(SL_UNIT_DENSITY, "t/m3") == 1e3);
    CHECK(sl_unit_factor(SL_UNIT_FORCE, "MN") == 1e6);
    CHECK(sl_unit_factor(SL_UNIT_MOMENT, "kN m") == 1e3);
    CHECK(sl_unit_factor(SL_UNIT_TIME, "ms") == 1e-3);
    CHECK_CLOSE(sl_unit_factor(SL_UNIT_ANGLE, "deg"), 0.017453292519943295, 1e-16, 0.0); /* pi/180 */
    CHECK_CLOSE(sl_unit_factor(SL_UNIT_RATE, "deg/s"), 0.017453292519943295, 1e-16, 0.0);
    CHECK(sl_unit_factor(SL_UNIT_STRESS_FACTOR, "MPa/(kN·m)") == 1e-3);

    /* the schema's unit types, each under the kind its reader asks for (src/input) */
    FILE *f = fopen("standards/dutycycle.xsd", "rb");
    CHECK(f != NULL);
    if (f) {
        static char xsd[1 << 20];
        size_t n = fread(xsd, 1, sizeof xsd - 1, f);
        fclose(f);
        CHECK(n < sizeof xsd - 1);
        xsd[n] = '\0';
        static const struct { const char *type; sl_unit_kind_t kind; } types[] = {
            {"lengthUnit", SL_UNIT_LENGTH}, {"angleUnit", SL_UNIT_ANGLE}, {"massUnit", SL_UNIT_MASS},
            {"forceUnit", SL_UNIT_FORCE}, {"inertiaUnit", SL_UNIT_INERTIA},
            {"accelerationUnit", SL_UNIT_ACCELERATION}, {"pressureUnit", SL_UNIT_PRESSURE},
            {"soilPressureUnit", SL_UNIT_PRESSURE}, {"densityUnit", SL_UNIT_DENSITY},
            {"stressFactorUnit", SL_UNIT_STRESS_FACTOR}, {"momentUnit", SL_UNIT_MOMENT}, {"areaUnit", SL_UNIT_AREA},
            {"stressUnit", SL_UNIT_PRESSURE}, {"roughnessUnit", SL_UNIT_LENGTH}};
        /* the condensed matrix's unit: a stiffness or a compliance (ring.h), each in the table */
        CHECK(sl_unit_factor(SL_UNIT_STIFFNESS, "N/mm") == 1e3 && sl_unit_factor(SL_UNIT_COMPLIANCE, "mm/N") == 1e-3);
        CHECK(sl_unit_factor(SL_UNIT_STIFFNESS, "mm/N") == 0.0 && sl_unit_factor(SL_UNIT_COMPLIANCE, "N/m") == 0.0);
        int total = 0;
        for (size_t k = 0; k < sizeof types / sizeof types[0]; k++)
            total += check_schema_type(xsd, types[k].type, types[k].kind);
        /* every *Unit type of the schema is one of the above */
        int listed = 0;
        for (const char *p = xsd; (p = strstr(p, "<xs:simpleType name=\"")); p++) {
            const char *q = p + strlen("<xs:simpleType name=\""), *e = strchr(q, '"');
            listed += e - q > 4 && strncmp(e - 4, "Unit", 4) == 0;
        }
        CHECK(listed == (int)(sizeof types / sizeof types[0]) + 1); /* + matrixUnit, checked above */
        printf("units: %d schema units in %d types found in the table\n", total, listed);
    }
    return check_report("test_units");
}
