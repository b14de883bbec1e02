/* SPDX-License-Identifier: Apache-2.0 */
/* units.h — the one table of the units slewlife reads: a unit's name, the factor that takes
 * a value in it to SI, and the quantity it measures.  Every reader asks for a unit of a given
 * kind (sl_unit_factor), so a pressure never accepts mm; where a reader accepts fewer spellings
 * (the case schema's enumerations, standards/dutycycle.xsd) the schema narrows, the table
 * holds the union.  No unit has an offset: temperatures are read in °C as written. */
#ifndef SL_UNITS_H
#define SL_UNITS_H

#include <stddef.h>

typedef enum {
    SL_UNIT_LENGTH,        /* m */
    SL_UNIT_AREA,          /* m² */
    SL_UNIT_ANGLE,         /* rad */
    SL_UNIT_TIME,          /* s */
    SL_UNIT_RATE,          /* rad/s, a turning rate */
    SL_UNIT_ACCELERATION,  /* m/s² */
    SL_UNIT_MASS,          /* kg */
    SL_UNIT_INERTIA,       /* kg·m² */
    SL_UNIT_DENSITY,       /* kg/m³ */
    SL_UNIT_FORCE,         /* N */
    SL_UNIT_MOMENT,        /* N·m */
    SL_UNIT_PRESSURE,      /* Pa, also a stress */
    SL_UNIT_STRESS_FACTOR, /* MPa per N or per N·m (a detail's stress per unit ring load) */
    SL_UNIT_STIFFNESS,     /* N/m, a structure's condensed stiffness */
    SL_UNIT_COMPLIANCE,    /* m/N, its inverse */
    SL_UNIT_KINDS
} sl_unit_kind_t;

/* The SI factor of the unit spelled name for a quantity of kind: a value v in name is
 * v * factor in SI.  0 when name is no unit of that kind (or kind is out of range). */
double sl_unit_factor(sl_unit_kind_t kind, const char *name);

/* The spellings of kind in the table's order, ", " between them, into buf (cut at size - 1
 * characters; "" when kind is out of range): what a message lists as the units allowed. */
void sl_unit_names(sl_unit_kind_t kind, char *buf, size_t size);

#endif
