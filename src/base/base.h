/* SPDX-License-Identifier: Apache-2.0 */
/* base.h — the interface of src/base, the bottom of the pipeline: what every stage uses and
 * that knows nothing of bearings or machines.
 *   status.h  status codes and the diagnostic (file, line, message) every error carries;
 *   output.h  output sets, published all or none;
 *   numfmt.h  numbers as text: the shortest round-trip form, C locale;
 *   numparse.h  text as numbers: exact decimal to double (strtod's results, faster);
 *   sha256.h  the digest that names an input in a report;
 *   table.h   the standards' tables (CSV compiled into the program) and their lookup;
 *   isa.h     the instruction sets of the vector code and the CPU's, SLEWLIFE_ISA;
 *   cube.h    x^3 with pow(x, 3.0)'s bits, mostly without pow;
 * and the constants below, each with its one home here. */
#ifndef SL_BASE_H
#define SL_BASE_H

#include "numfmt.h"
#include "numparse.h"
#include "output.h"
#include "sha256.h"
#include "status.h"
#include "table.h"
#include "invariant.h"
#include "isa.h"
#include "units.h"

#define SL_PI 3.14159265358979323846 /* pi, to the last digit a double holds */
#define SL_STEEL_YOUNGS_MODULUS 207e9 /* Pa: bearing steel, the basis of ISO 76:2006 and ISO/TS 16281:2008 */
#define SL_STEEL_POISSON 0.3          /* Poisson's ratio of bearing steel, the same basis */
#define SL_TURNING_RATE 1e-6          /* rad/s: below it the ring is taken as not turning (no rolling) */

#endif
