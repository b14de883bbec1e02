/* SPDX-License-Identifier: Apache-2.0 */
/* cube.h — x^3 as pow(x, 3.0) gives it, without pow where its result is sure. */
#ifndef SL_CUBE_H
#define SL_CUBE_H

#include <math.h>
#include <stdint.h>
#include <string.h>

/* x^3 = c + lo to about 2^-104 of it by exact products (Dekker's, by fma: Ogita, Rump and Oishi, "Accurate
 * sum and dot product", SIAM J. Sci. Comput. 26, 2005, TwoProduct), r its nearest double.  glibc's pow is
 * within 0.54 ulp of the exact power (sysdeps/ieee754/dbl-64/e_pow.c: its worst-case error), so where x^3
 * lies within 0.4 ulp of r the next double lies 0.6 ulp away and r is the one pow can return; elsewhere
 * (some 1 in 5), where r is a power of two (the double below it is only half an ulp away), and outside
 * 2^-300 < |x| < 2^300, pow itself. */
static inline double sl_cube_as_pow(double x)
{
    if (!(fabs(x) > 0x1p-300 && fabs(x) < 0x1p300))
        return pow(x, 3.0);
    double s = x * x, s_lo = fma(x, x, -s); /* x^2 = s + s_lo exactly */
    double c = s * x, c_lo = fma(s, x, -c); /* s x = c + c_lo exactly */
    double lo = c_lo + s_lo * x;            /* x^3 = c + lo */
    double r = c + lo, d = (c - r) + lo;    /* x^3 - r (c - r exact: Sterbenz) */
    uint64_t bits;
    memcpy(&bits, &r, sizeof bits);
    if ((bits & UINT64_C(0x000fffffffffffff)) == 0) /* r = ±2^e: its neighbours are not equally far */
        return pow(x, 3.0);
    bits &= UINT64_C(0x7ff0000000000000); /* |r| down to a power of two: 2^e, ulp(r) = 2^(e - 52) */
    double e2;
    memcpy(&e2, &bits, sizeof e2);
    return fabs(d) < 0.4 * 0x1p-52 * e2 ? r : pow(x, 3.0);
}

#endif
