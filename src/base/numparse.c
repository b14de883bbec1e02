/* SPDX-License-Identifier: Apache-2.0 */
/* numparse.c — exact decimal text to double (numparse.h).
 *
 * A plain decimal is read into w (its first 19 significant digits, an integer below 10^19)
 * and a decimal exponent q, value = w 10^q (exactly, unless digits beyond the 19th were
 * dropped: then the value lies in [w 10^q, (w + 1) 10^q)).  Then:
 *   1. Clinger's fast path (W. D. Clinger, "How to read floating point numbers
 *      accurately", PLDI 1990): w <= 2^53 and |q| <= 22 make w and 10^|q| exact doubles,
 *      and one IEEE multiplication or division rounds their product or quotient correctly.
 *   2. Eisel-Lemire (D. Lemire, "Number parsing at a gigabyte per second", Software:
 *      Practice and Experience 51(8), 2021; its reference implementation fast_float, as
 *      ported to Rust's core::num::dec2flt::lemire, read [S]): w normalised to 64 bits
 *      times the 128-bit truncated 5^q of a table; the upper 64 bits of the product hold
 *      the 53 bits of the result, a rounding bit and one of slack.  The product is refined
 *      with the table's lower word when its upper word is ambiguous, and refused (to the
 *      fallback) when even that leaves the low word all ones outside the exponents where
 *      the product is exact (q in [-27, 55]).  Ties round to even only where a tie is
 *      possible (q in [-4, 23]).
 *      Dropped digits: the results for w and w + 1 must agree, else fallback.
 *   3. Fallback: glibc strtod in the C locale, which is exact (it uses big integers).
 * The power-of-five table is computed at start-up with exact big-integer arithmetic (as
 * numfmt.c computes its own), to the definition of the paper's table (Lemire 2021,
 * appendix B; its generator script as transcribed in fast_float and its ports [S]): the 128
 * leading bits of 5^q for q >= 0, truncated; for q < 0, with z the bit length of 5^-q,
 * floor(2^b / 5^-q) + 1 for b = z + 127 (q >= -27) or b = 2 z + 128 (q < -27), truncated to
 * its leading 128 bits.  tests/test_numparse.c checks entries against published values.
 */
#include "numparse.h"

#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#if !defined(__SIZEOF_INT128__)
#error "numparse.c needs unsigned __int128 (GCC or Clang)"
#endif
#if FLT_EVAL_METHOD != 0
#error "numparse.c: Clinger's fast path needs double arithmetic evaluated in double (FLT_EVAL_METHOD 0)"
#endif
__extension__ typedef unsigned __int128 u128;

#define POW5_MIN (-342) /* below, w 10^q < 2^64 10^-343 rounds to 0 */
#define POW5_MAX 308    /* above, w 10^q >= 10^309 overflows */
#define POW5_N (POW5_MAX - POW5_MIN + 1)

static uint64_t pow5_hi[POW5_N], pow5_lo[POW5_N];

/* ---- the table, with big integers of 32-bit limbs ---- */

#define BIG_LIMBS 64 /* 2048 bits: 2^T with T = 1800 > 2 * 795 + 128 (5^342 has 795 bits) */
#define BIG_T 1800

typedef struct {
    uint32_t d[BIG_LIMBS];
} big_t;

static int big_bitlen(const big_t *a)
{
    for (int i = BIG_LIMBS - 1; i >= 0; i--)
        if (a->d[i])
            return 32 * i + 32 - __builtin_clz(a->d[i]);
    return 0;
}

static int big_bit(const big_t *a, int i)
{
    return i >= 0 && i < 32 * BIG_LIMBS ? (int)(a->d[i / 32] >> (i % 32) & 1) : 0;
}

static void big_mul_small(big_t *a, uint32_t m)
{
    uint64_t carry = 0;
    for (int i = 0; i < BIG_LIMBS; i++) {
        uint64_t t = (uint64_t)a->d[i] * m + carry;
        a->d[i] = (uint32_t)t;
        carry = t >> 32;
    }
}

static void big_div_small(big_t *a, uint32_t m)
{
    uint64_t rem = 0;
    for (int i = BIG_LIMBS - 1; i >= 0; i--) {
        uint64_t t = rem << 32 | a->d[i];
        a->d[i] = (uint32_t)(t / m);
        rem = t % m;
    }
}

/* out = floor(a / 2^r), r >= 0 */
static void big_shr(const big_t *a, int r, big_t *out)
{
    memset(out, 0, sizeof *out);
    for (int i = 0; i + r < 32 * BIG_LIMBS; i++)
        if (big_bit(a, i + r))
            out->d[i / 32] |= 1u << (i % 32);
}

static void big_add_one(big_t *a)
{
    for (int i = 0; i < BIG_LIMBS && ++a->d[i] == 0; i++)
        ;
}

/* the 128 leading bits of a != 0, truncated (a shorter a is shifted up) */
static u128 big_lead128(const big_t *a)
{
    int r = big_bitlen(a) - 128;
    u128 x = 0;
    for (int i = 127; i >= 0; i--)
        x = x << 1 | (u128)big_bit(a, r + i);
    return x;
}

static void pow5_set(int q, u128 x)
{
    pow5_hi[q - POW5_MIN] = (uint64_t)(x >> 64);
    pow5_lo[q - POW5_MIN] = (uint64_t)x;
}

static void pow5_init(void)
{
    static big_t a, inv, f;
    memset(&a, 0, sizeof a); /* a = 5^q, q = 0, 1, ... */
    a.d[0] = 1;
    memset(&inv, 0, sizeof inv); /* inv = floor(2^T / 5^p), p = 0, 1, ... */
    inv.d[BIG_T / 32] = 1u << (BIG_T % 32);
    for (int q = 0; q <= -POW5_MIN; q++) {
        if (q > 0) {
            big_mul_small(&a, 5);
            big_div_small(&inv, 5); /* floor(floor(x) / 5) = floor(x / 5) */
        }
        if (q <= POW5_MAX)
            pow5_set(q, big_lead128(&a));
        if (q == 0)
            continue;
        /* 5^q is no power of two: z = bit length is the least z with 2^z >= 5^q */
        int z = big_bitlen(&a);
        int b = q <= 27 ? z + 127 : 2 * z + 128;
        big_shr(&inv, BIG_T - b, &f); /* floor(2^b / 5^q) */
        big_add_one(&f);
        pow5_set(-q, big_lead128(&f));
    }
}

/* the table is ready before main (and before any thread can parse) */
__attribute__((constructor)) static void numparse_init(void) { pow5_init(); }

int sl_numparse_pow5(int q, uint64_t *hi, uint64_t *lo)
{
    if (q < POW5_MIN || q > POW5_MAX)
        return 0;
    *hi = pow5_hi[q - POW5_MIN];
    *lo = pow5_lo[q - POW5_MIN];
    return 1;
}

/* ---- Eisel-Lemire ---- */

/* floor(log2(10^q)) + 63: 217706 / 2^16 approximates log2 10 (fast_float's detail::power,
 * Lemire 2021) [S]; floor(217706 q / 2^16) = floor(log2 10^q) checked exactly for every
 * |q| <= 400 against the bit lengths of 10^|q| (a Python big-integer loop, by hand) */
static inline int power2_of_pow10(int q) { return ((q * (152170 + 65536)) >> 16) + 63; }

/* The bits (no sign) of the double nearest to w 10^q, w > 0, q in [POW5_MIN, POW5_MAX];
 * 0 when the 128-bit product cannot decide. */
static int eisel_lemire(uint64_t w, int q, uint64_t *bits)
{
    int lz = __builtin_clzll(w);
    w <<= lz;
    int i = q - POW5_MIN;
    u128 first = (u128)w * pow5_hi[i];
    uint64_t hi = (uint64_t)(first >> 64), lo = (uint64_t)first;
    const uint64_t mask = 0xFFFFFFFFFFFFFFFFull >> 55; /* 52 + 3 bits kept, the rest unsure */
    if ((hi & mask) == mask) { /* the dropped part of the product could carry into them */
        uint64_t second_hi = (uint64_t)(((u128)w * pow5_lo[i]) >> 64);
        lo += second_hi;
        if (second_hi > lo)
            hi++;
    }
    if (lo == 0xFFFFFFFFFFFFFFFFull && (q < -27 || q > 55))
        return 0; /* still ambiguous and the product is not exact: strtod decides */
    int upper = (int)(hi >> 63);
    int shift = upper + 64 - 52 - 3;
    uint64_t m = hi >> shift;
    int e2 = power2_of_pow10(q) + upper - lz + 1023; /* the biased exponent */
    if (e2 <= 0) { /* subnormal: no tie is possible there (5^-q is no exact binary fraction) */
        if (-e2 + 1 >= 64) {
            *bits = 0;
            return 1;
        }
        m >>= -e2 + 1;
        m += m & 1;
        m >>= 1;
        e2 = m >= (1ull << 52); /* rounded up to the smallest normal */
        *bits = (uint64_t)e2 << 52 | (m & ((1ull << 52) - 1));
        return 1;
    }
    /* a tie (only zeros were shifted out, the low word is 0 or 1): round to even */
    if (lo <= 1 && q >= -4 && q <= 23 && (m & 3) == 1 && (m << shift) == hi)
        m &= ~1ull;
    m += m & 1;
    m >>= 1;
    if (m >= (2ull << 52)) { /* rounding carried into the next binade */
        m = 1ull << 52;
        e2++;
    }
    if (e2 >= 0x7FF) {
        *bits = 0x7FF0000000000000ull; /* overflow: infinity */
        return 1;
    }
    *bits = (uint64_t)e2 << 52 | (m & ((1ull << 52) - 1));
    return 1;
}

/* ---- the decimal ---- */

static const double exact_pow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

static inline int is_digit(char c) { return (unsigned char)(c - '0') < 10; }

/* the exponent at *at (none: nothing), added to *q, *at moved past it; 0: "1e", "1e+" (strtod reads
 * "1" and stops, a syntax error here) */
static inline int exponent_add(const char **at, const char *e, int64_t *q)
{
    const char *p = *at;
    if (p == e || (*p != 'e' && *p != 'E'))
        return 1;
    p++;
    int eneg = 0;
    if (p < e && (*p == '-' || *p == '+')) {
        eneg = *p == '-';
        p++;
    }
    if (p == e || !is_digit(*p))
        return 0;
    int64_t x = 0;
    for (; p < e && is_digit(*p); p++)
        if (x < 1000000000) /* saturated: far beyond any exponent that matters */
            x = 10 * x + (*p - '0');
    *q += eneg ? -x : x;
    *at = p;
    return 1;
}

/* the bits (no sign) of the double nearest to w 10^q; 0 when undecided */
static int decimal_to_bits(uint64_t w, int64_t q, int truncated, uint64_t *bits)
{
    if (w == 0 || q < POW5_MIN) {
        *bits = 0;
        return 1;
    }
    if (q > POW5_MAX) {
        *bits = 0x7FF0000000000000ull;
        return 1;
    }
    if (!truncated && w <= (1ull << 53) && q >= -22 && q <= 22) { /* Clinger */
        double x = (double)w;
        x = q < 0 ? x / exact_pow10[-q] : x * exact_pow10[q];
        memcpy(bits, &x, sizeof x);
        return 1;
    }
    if (!eisel_lemire(w, (int)q, bits))
        return 0;
    if (truncated) { /* the value is in [w 10^q, (w + 1) 10^q): both ends must agree */
        uint64_t up;
        if (!eisel_lemire(w + 1, (int)q, &up) || up != *bits)
            return 0;
    }
    return 1;
}

/* a plain decimal of any length: the first 19 significant digits into w, the others as a
 * sticky "truncated" */
static int decimal_long(const char *b, const char *e, double *v)
{
    const char *p = b;
    int neg = 0;
    if (p < e && (*p == '-' || *p == '+')) {
        neg = *p == '-';
        p++;
    }
    uint64_t w = 0;
    int nd = 0, truncated = 0, any = 0;
    int64_t q = 0; /* decimal exponent of w's last digit, before the written exponent */
    while (p < e && *p == '0') { /* leading zeros */
        p++;
        any = 1;
    }
    for (; p < e && is_digit(*p); p++, any = 1) {
        if (nd < 19) {
            w = 10 * w + (uint64_t)(*p - '0');
            nd++;
        } else {
            q++;
            truncated |= *p != '0';
        }
    }
    if (p < e && *p == '.') {
        p++;
        if (nd == 0)
            for (; p < e && *p == '0'; p++, any = 1)
                q--;
        for (; p < e && is_digit(*p); p++, any = 1) {
            if (nd < 19) {
                w = 10 * w + (uint64_t)(*p - '0');
                nd++;
                q--;
            } else {
                truncated |= *p != '0';
            }
        }
    }
    if (!any)
        return 0;
    if (!exponent_add(&p, e, &q))
        return 0;
    if (p != e)
        return 0;
    uint64_t bits;
    if (!decimal_to_bits(w, q, truncated, &bits))
        return 0;
    bits |= (uint64_t)neg << 63;
    memcpy(v, &bits, sizeof bits);
    return 1;
}

/* 8 ASCII digits at p, as one little-endian word: each byte is 0x30..0x39 (the high nibble
 * is 3, and adding 6 does not carry out of the low one: fast_float's
 * is_made_of_eight_digits_fast) [S] */
static inline int eight_digits(const char *p, uint64_t *word)
{
    uint64_t x;
    memcpy(&x, p, sizeof x);
    *word = x;
    return ((x & 0xF0F0F0F0F0F0F0F0ull) | (((x + 0x0606060606060606ull) & 0xF0F0F0F0F0F0F0F0ull) >> 4)) ==
           0x3333333333333333ull;
}

/* the value of 8 digits (first digit in the lowest byte): pairs, then quadruples, then the
 * two halves combined by multiplication (fast_float's parse_eight_digits_unrolled) [S] */
static inline uint64_t eight_digits_value(uint64_t x)
{
    x -= 0x3030303030303030ull;
    x = x * 10 + (x >> 8); /* bytes 0, 2, 4, 6: two-digit values */
    const uint64_t mask = 0x000000FF000000FFull;
    const uint64_t mul1 = 0x000F424000000064ull; /* 100 + (1000000 << 32) */
    const uint64_t mul2 = 0x0000271000000001ull; /* 1 + (10000 << 32) */
    return (((x & mask) * mul1) + (((x >> 16) & mask) * mul2)) >> 32;
}

int sl_numparse_fast(const char *b, const char *e, double *v)
{
    const char *p = b;
    int neg = 0;
    if (p < e && (*p == '-' || *p == '+')) {
        neg = *p == '-';
        p++;
    }
    const char *digits = p;
    uint64_t w = 0; /* exact while there are at most 19 significant digits */
    while (p < e && is_digit(*p))
        w = 10 * w + (uint64_t)(*p++ - '0');
    const char *int_end = p, *frac = p;
    if (p < e && *p == '.') {
        frac = ++p;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
        uint64_t x;
        while (e - p >= 8 && eight_digits(p, &x)) {
            w = 100000000 * w + eight_digits_value(x);
            p += 8;
        }
#endif
        while (p < e && is_digit(*p))
            w = 10 * w + (uint64_t)(*p++ - '0');
    }
    const char *digits_end = p;
    size_t nd = (size_t)(int_end - digits) + (size_t)(p - frac);
    if (nd == 0)
        return 0;
    int64_t q = -(int64_t)(p - frac);
    if (!exponent_add(&p, e, &q))
        return 0;
    if (p != e)
        return 0;
    if (nd > 19) { /* leading zeros do not count; more than 19 others: the long way */
        const char *s = digits;
        while (s < digits_end && (*s == '0' || *s == '.'))
            s++;
        int point_after = frac > int_end && s < frac; /* the '.' is among [s, digits_end) */
        size_t sig = (size_t)(digits_end - s) - (size_t)point_after;
        if (sig > 19)
            return decimal_long(b, e, v);
    }
    uint64_t bits;
    if (!decimal_to_bits(w, q, 0, &bits))
        return 0;
    bits |= (uint64_t)neg << 63;
    memcpy(v, &bits, sizeof bits);
    return 1;
}

/* the text through strtod (C locale), classified as series.c always did */
static sl_numparse_class_t by_strtod(char *b, char *e, double *v)
{
    char save = *e, *stop;
    *e = '\0';
    errno = 0;
    double x = strtod(b, &stop);
    int erange = errno == ERANGE;
    *e = save;
    if (stop != e)
        return SL_NUMPARSE_SYNTAX;
    *v = x;
    if (isfinite(x)) /* an underflow (ERANGE with a finite result) is a number */
        return SL_NUMPARSE_OK;
    return erange ? SL_NUMPARSE_OVERFLOW : SL_NUMPARSE_NOT_FINITE;
}

sl_numparse_class_t sl_numparse(char *b, char *e, double *v)
{
    if (b == e)
        return SL_NUMPARSE_EMPTY;
    if (sl_numparse_fast(b, e, v))
        return isfinite(*v) ? SL_NUMPARSE_OK : SL_NUMPARSE_OVERFLOW;
    return by_strtod(b, e, v);
}

/* the plain decimal grammar over the whole text: [+-] digits [. digits] [eE [+-] digits] */
static int plain_decimal(const char *t)
{
    int digits = 0;
    if (*t == '+' || *t == '-')
        t++;
    for (; *t >= '0' && *t <= '9'; t++)
        digits++;
    if (*t == '.')
        for (t++; *t >= '0' && *t <= '9'; t++)
            digits++;
    if (digits == 0)
        return 0;
    if (*t == 'e' || *t == 'E') {
        t++;
        if (*t == '+' || *t == '-')
            t++;
        if (!(*t >= '0' && *t <= '9'))
            return 0;
        while (*t >= '0' && *t <= '9')
            t++;
    }
    return *t == '\0';
}

int sl_numparse_decimal(const char *text, double *v)
{
    if (!text || !plain_decimal(text))
        return 0;
    size_t n = strlen(text);
    char *copy = malloc(n + 1);
    if (!copy)
        return 0;
    memcpy(copy, text, n + 1);
    int ok = sl_numparse(copy, copy + n, v) == SL_NUMPARSE_OK;
    free(copy);
    return ok;
}

int sl_numparse_count(const char *text, unsigned long long max, unsigned long long *v)
{
    unsigned long long x = 0;
    if (!text || !*text)
        return 0;
    for (const char *t = text; *t; t++) {
        if (!(*t >= '0' && *t <= '9'))
            return 0;
        unsigned d = (unsigned)(*t - '0');
        if (x > (ULLONG_MAX - d) / 10)
            return 0; /* beyond 2^64 - 1 */
        x = 10 * x + d;
    }
    if (x > max)
        return 0;
    *v = x;
    return 1;
}
