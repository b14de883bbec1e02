/* SPDX-License-Identifier: Apache-2.0 */
/* units.c — the unit table (units.h).  Factors are the SI definitions (BIPM, The
 * International System of Units, 9th ed., 2019: prefixes table 7, bar and degree table 8). */
#include "units.h"

#include "base.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

typedef struct {
    sl_unit_kind_t kind;
    const char *name;
    double factor;
} unit_t;

static const unit_t units[] = {
    {SL_UNIT_LENGTH, "m", 1.0}, {SL_UNIT_LENGTH, "mm", 1e-3}, {SL_UNIT_LENGTH, "µm", 1e-6},
    {SL_UNIT_AREA, "m²", 1.0}, {SL_UNIT_AREA, "mm²", 1e-6},
    {SL_UNIT_ANGLE, "rad", 1.0}, {SL_UNIT_ANGLE, "mrad", 1e-3}, {SL_UNIT_ANGLE, "deg", SL_PI / 180.0},
    {SL_UNIT_TIME, "s", 1.0}, {SL_UNIT_TIME, "ms", 1e-3},
    {SL_UNIT_RATE, "rad/s", 1.0}, {SL_UNIT_RATE, "rad_s", 1.0}, {SL_UNIT_RATE, "deg/s", SL_PI / 180.0},
    {SL_UNIT_ACCELERATION, "m/s²", 1.0}, {SL_UNIT_ACCELERATION, "m/s^2", 1.0},
    {SL_UNIT_MASS, "kg", 1.0}, {SL_UNIT_MASS, "t", 1e3},
    {SL_UNIT_INERTIA, "kg·m²", 1.0}, {SL_UNIT_INERTIA, "kg*m^2", 1.0},
    {SL_UNIT_INERTIA, "t·m²", 1e3}, {SL_UNIT_INERTIA, "t*m^2", 1e3},
    {SL_UNIT_DENSITY, "kg/m3", 1.0}, {SL_UNIT_DENSITY, "t/m3", 1e3},
    {SL_UNIT_FORCE, "N", 1.0}, {SL_UNIT_FORCE, "kN", 1e3}, {SL_UNIT_FORCE, "MN", 1e6},
    {SL_UNIT_MOMENT, "N·m", 1.0}, {SL_UNIT_MOMENT, "N m", 1.0}, {SL_UNIT_MOMENT, "Nm", 1.0},
    {SL_UNIT_MOMENT, "N*m", 1.0}, {SL_UNIT_MOMENT, "kN·m", 1e3}, {SL_UNIT_MOMENT, "kN m", 1e3},
    {SL_UNIT_MOMENT, "kNm", 1e3}, {SL_UNIT_MOMENT, "kN*m", 1e3}, {SL_UNIT_MOMENT, "MN·m", 1e6},
    {SL_UNIT_MOMENT, "MN m", 1e6}, {SL_UNIT_MOMENT, "MNm", 1e6}, {SL_UNIT_MOMENT, "MN*m", 1e6},
    {SL_UNIT_PRESSURE, "Pa", 1.0}, {SL_UNIT_PRESSURE, "kPa", 1e3}, {SL_UNIT_PRESSURE, "bar", 1e5},
    {SL_UNIT_PRESSURE, "MPa", 1e6}, {SL_UNIT_PRESSURE, "GPa", 1e9},
    /* the stress factor is kept in MPa per N (or N·m): MPa/kN is 1e-3 of it */
    {SL_UNIT_STRESS_FACTOR, "MPa/N", 1.0}, {SL_UNIT_STRESS_FACTOR, "MPa/kN", 1e-3},
    {SL_UNIT_STRESS_FACTOR, "MPa/(N·m)", 1.0}, {SL_UNIT_STRESS_FACTOR, "MPa/(kN·m)", 1e-3},
    {SL_UNIT_STIFFNESS, "N/m", 1.0}, {SL_UNIT_STIFFNESS, "N/mm", 1e3},
    {SL_UNIT_COMPLIANCE, "m/N", 1.0}, {SL_UNIT_COMPLIANCE, "mm/N", 1e-3},
};

double sl_unit_factor(sl_unit_kind_t kind, const char *name)
{
    for (size_t k = 0; k < sizeof units / sizeof units[0]; k++)
        if (units[k].kind == kind && strcmp(units[k].name, name) == 0)
            return units[k].factor;
    return 0.0;
}

void sl_unit_names(sl_unit_kind_t kind, char *buf, size_t size)
{
    size_t n = 0;
    if (size == 0)
        return;
    buf[0] = '\0';
    for (size_t k = 0; k < sizeof units / sizeof units[0]; k++) {
        if (units[k].kind != kind)
            continue;
        int w = snprintf(buf + n, size - n, "%s%s", n ? ", " : "", units[k].name);
        if (w < 0 || (size_t)w >= size - n)
            return; /* cut: buf holds what fitted */
        n += (size_t)w;
    }
}
