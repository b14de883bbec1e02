/* SPDX-License-Identifier: Apache-2.0 */
/* measured_h5gen.c — writes the HDF5 files of the measured-history tests, the reference case
 * and the bench (h5py is not available here).  The layout measured.h reads: one 1-D dataset a
 * column, its unit in a string attribute "unit", chunked so that it is written in pieces.
 *   measured_h5gen OUT.h5 CSV NAME[:UNIT[:f32]]...   the named columns of CSV (read with the
 *                                                    series reader), each as a contiguous
 *                                                    dataset NAME, float64 (or float32 with :f32)
 *   measured_h5gen OUT.h5 --synthetic N STEP         N samples of a synthetic working cycle for
 *                                                    the bench: t (s, float64), Fa, Fr (kN),
 *                                                    M (kN m), q1 (deg) as float32
 *   measured_h5gen OUT.h5 --synthetic-nonrep N STEP  the same with slow drifts of the loads'
 *                                                    amplitudes and a measuring ring's
 *                                                    band-limited noise: no load repeats
 *   measured_h5gen OUT.h5 --hole NAME=KIND[:PATH] CSV NAME...
 *                                                    as the first form, but column NAME is
 *                                                    stored the way the reader refuses (the
 *                                                    bad files of test_measured_hdf5.sh):
 *       extlink:PATH   an external link to PATH:/NAME (PATH written, unless it exists: a FIFO)
 *       external:PATH  contiguous, its raw doubles in the external file PATH
 *       virtual:PATH   a virtual dataset mapping the whole of PATH:/NAME (PATH written)
 *       unwritten      chunked by 512 samples, only the first half of them written
 *       empty          contiguous, never written (its storage never allocated)
 *       be, int        big-endian float64, big-endian 32-bit integers (the values truncated)
 *       fill           chunked by 512 samples with a fill value (-1), every chunk written
 *       short          one sample fewer than the other columns
 *       2d, scalar     two dimensions (n/2 x 2), none (one value)
 *       nofilter       chunked by 512 samples through a filter of this program's own (id 32000)
 *       compact        in the object header (under 64 KiB)
 *       bigchunk       extendible, one chunk of 2^20 samples, larger than the data
 *   measured_h5gen OUT.h5 --bomb N                   a file of some 2 MB that makes the library
 *                                                    allocate 2 GiB: t (s, 0, 0.01, ...), Fa,
 *                                                    Fr (kN), q1 (deg) of N samples, and M
 *                                                    (kN m) deflate-compressed in one chunk of
 *                                                    2^28 doubles (2 GiB of zeros), written as
 *                                                    compressed bytes (H5Dwrite_chunk) so that
 *                                                    this program never holds it
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <hdf5.h>
#include <zlib.h>

#include "base.h"
#include "series.h"

#define PIECE 65536

static int unit_write(hid_t set, const char *unit);

typedef struct {
    hid_t set;
    hsize_t n;
    hid_t mem_type;
} column_t;

/* a dataset: chunked and extendible when n is 0 (written piece by piece), else contiguous */
static int column_new(column_t *c, hid_t file, const char *name, const char *unit, int f32, hsize_t n)
{
    hsize_t dims = n, maxdims = n ? n : H5S_UNLIMITED, chunk = PIECE;
    hid_t space = H5Screate_simple(1, &dims, &maxdims), plist = H5Pcreate(H5P_DATASET_CREATE);
    if (!n)
        H5Pset_chunk(plist, 1, &chunk);
    c->set = H5Dcreate2(file, name, f32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    c->n = 0;
    c->mem_type = f32 ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE;
    H5Pclose(plist);
    H5Sclose(space);
    if (c->set < 0)
        return -1;
    return unit_write(c->set, unit);
}

/* append n values (doubles, or floats when the column is float32) */
static int column_append(column_t *c, const void *v, hsize_t n)
{
    hsize_t size = c->n + n;
    if (H5Dset_extent(c->set, &size) < 0)
        return -1;
    hid_t file = H5Dget_space(c->set), mem = H5Screate_simple(1, &n, NULL);
    herr_t e = H5Sselect_hyperslab(file, H5S_SELECT_SET, &c->n, NULL, &n, NULL);
    if (e >= 0)
        e = H5Dwrite(c->set, c->mem_type, mem, file, H5P_DEFAULT, v);
    H5Sclose(mem);
    H5Sclose(file);
    c->n = size;
    return e < 0 ? -1 : 0;
}

/* the unit attribute of a dataset (none when unit is empty) */
static int unit_write(hid_t set, const char *unit)
{
    if (!unit || !unit[0])
        return 0;
    hid_t t = H5Tcopy(H5T_C_S1), as = H5Screate(H5S_SCALAR);
    H5Tset_size(t, strlen(unit) + 1);
    hid_t a = H5Acreate2(set, "unit", t, as, H5P_DEFAULT, H5P_DEFAULT);
    herr_t e = a >= 0 ? H5Awrite(a, t, unit) : -1;
    if (a >= 0)
        H5Aclose(a);
    H5Sclose(as);
    H5Tclose(t);
    return e < 0 ? -1 : 0;
}

/* n doubles as a whole contiguous float64 dataset NAME of a new file PATH */
static int file_with_column(const char *path, const char *name, const char *unit, const double *v, hsize_t n)
{
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0)
        return -1;
    hid_t space = H5Screate_simple(1, &n, NULL);
    hid_t set = H5Dcreate2(f, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    int bad = set < 0 || H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0 ||
              unit_write(set, unit) != 0;
    if (set >= 0)
        H5Dclose(set);
    H5Sclose(space);
    H5Fclose(f);
    return bad ? -1 : 0;
}

/* the filter of --hole NAME=nofilter: a filter of this program's own (the identity), id 32000 (of
 * the range The HDF Group assigns to third parties), which no reader's library holds */
#define OWN_FILTER 32000
static size_t own_filter(unsigned flags, size_t cd_nelmts, const unsigned cd_values[], size_t nbytes, size_t *buf_size,
                         void **buf)
{
    (void)flags, (void)cd_nelmts, (void)cd_values, (void)buf_size, (void)buf;
    return nbytes;
}

static int own_filter_register(void)
{
    static const H5Z_class2_t cls = {H5Z_CLASS_T_VERS, (H5Z_filter_t)OWN_FILTER, 1, 1, "slewlife test filter", NULL,
                                     NULL, own_filter};
    return H5Zregister(&cls) < 0 ? -1 : 0;
}

/* column NAME stored as KIND says (see the usage above); 0 or -1 */
static int column_hole(hid_t file, const char *name, const char *unit, const char *kind, const double *v, hsize_t n)
{
    const char *path = strchr(kind, ':') ? strchr(kind, ':') + 1 : "";
    struct stat sb;
    if (strncmp(kind, "extlink:", 8) == 0)
        return (stat(path, &sb) != 0 && file_with_column(path, name, unit, v, n) != 0) ||
               H5Lcreate_external(path, name, file, name, H5P_DEFAULT, H5P_DEFAULT) < 0 ? -1 : 0;
    hsize_t dims2[2] = {n / 2, 2}, short_n = n - 1;
    hsize_t unlimited = H5S_UNLIMITED, big = (hsize_t)1 << 20;
    hid_t space = strcmp(kind, "2d") == 0 ? H5Screate_simple(2, dims2, NULL)
                  : strcmp(kind, "bigchunk") == 0 ? H5Screate_simple(1, &n, &unlimited)
                  : strcmp(kind, "scalar") == 0 ? H5Screate(H5S_SCALAR)
                  : H5Screate_simple(1, strcmp(kind, "short") == 0 ? &short_n : &n, NULL);
    hid_t plist = H5Pcreate(H5P_DATASET_CREATE), type = H5T_IEEE_F64LE;
    hsize_t chunk = 512, half = n / 2, zero = 0;
    double fill = -1.0;
    int write = 1, bad = 0;
    if (strncmp(kind, "external:", 9) == 0)
        bad = H5Pset_external(plist, path, 0, n * sizeof(double)) < 0;
    else if (strncmp(kind, "virtual:", 8) == 0) {
        hid_t src = H5Screate_simple(1, &n, NULL);
        bad = file_with_column(path, name, unit, v, n) != 0 || H5Pset_virtual(plist, space, path, name, src) < 0;
        H5Sclose(src);
        write = 0;
    } else if (strcmp(kind, "unwritten") == 0)
        bad = H5Pset_chunk(plist, 1, &chunk) < 0;
    else if (strcmp(kind, "empty") == 0)
        write = 0;
    else if (strcmp(kind, "be") == 0) /* big-endian float64: read as its values */
        type = H5T_IEEE_F64BE;
    else if (strcmp(kind, "int") == 0) /* 32-bit big-endian integers (the values truncated): read as integers */
        type = H5T_STD_I32BE;
    else if (strcmp(kind, "nofilter") == 0) /* chunked through a filter the reader cannot have */
        bad = own_filter_register() != 0 || H5Pset_chunk(plist, 1, &chunk) < 0 ||
              H5Pset_filter(plist, (H5Z_filter_t)OWN_FILTER, H5Z_FLAG_MANDATORY, 0, NULL) < 0;
    else if (strcmp(kind, "compact") == 0) /* in the object header (a small dataset): read as written */
        bad = H5Pset_layout(plist, H5D_COMPACT) < 0;
    else if (strcmp(kind, "bigchunk") == 0) /* one chunk of 2^20 samples (8 MiB), larger than the data */
        bad = H5Pset_chunk(plist, 1, &big) < 0;
    else if (strcmp(kind, "fill") == 0) /* chunked with a fill value, every chunk written: read as written */
        bad = H5Pset_chunk(plist, 1, &chunk) < 0 || H5Pset_fill_value(plist, H5T_NATIVE_DOUBLE, &fill) < 0;
    else if (strcmp(kind, "short") != 0 && strcmp(kind, "2d") != 0 && strcmp(kind, "scalar") != 0)
        bad = 1; /* short: one sample fewer than the others; 2d: n/2 x 2; scalar: one value, no dimension */
    hid_t set = bad ? -1 : H5Dcreate2(file, name, type, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    bad = set < 0 || unit_write(set, unit) != 0;
    if (!bad && write && strcmp(kind, "unwritten") == 0) {
        hid_t mem = H5Screate_simple(1, &half, NULL), fs = H5Dget_space(set);
        bad = H5Sselect_hyperslab(fs, H5S_SELECT_SET, &zero, NULL, &half, NULL) < 0 ||
              H5Dwrite(set, H5T_NATIVE_DOUBLE, mem, fs, H5P_DEFAULT, v) < 0;
        H5Sclose(fs);
        H5Sclose(mem);
    } else if (!bad && write)
        bad = H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0; /* the first values */
    if (set >= 0)
        H5Dclose(set);
    H5Pclose(plist);
    H5Sclose(space);
    return bad ? -1 : 0;
}

/* every named column of csv, whole, as a contiguous dataset (the test files are small); the
 * column named by hole ("NAME=KIND[:PATH]", or NULL) stored as column_hole makes it */
static int from_csv(hid_t file, const char *csv, int argc, char **argv, const char *hole)
{
    for (int k = 0; k < argc; k++) {
        char spec[512], *name = spec, *unit = NULL, *type = NULL;
        snprintf(spec, sizeof spec, "%s", argv[k]);
        if ((unit = strchr(spec, ':'))) {
            *unit++ = '\0';
            if ((type = strchr(unit, ':')))
                *type++ = '\0';
        }
        int f32 = type && strcmp(type, "f32") == 0;
        sl_diag_t d;
        sl_series_t *s = sl_series_open(csv, name, &d);
        if (!s) {
            fprintf(stderr, "measured_h5gen: %s:%ld: %s\n", d.file, d.line, d.message);
            return 1;
        }
        size_t n = 0, cap = PIECE, got;
        double *v = malloc(cap * sizeof *v);
        int rd;
        while (v && (rd = sl_series_read(s, v + n, cap - n, &got, &d)) == SL_OK && got > 0) {
            n += got;
            if (n == cap) {
                double *nv = realloc(v, 2 * cap * sizeof *v);
                if (!nv) { free(v); v = NULL; break; }
                v = nv;
                cap *= 2;
            }
        }
        sl_series_close(s);
        if (!v || rd != SL_OK) {
            fprintf(stderr, "measured_h5gen: %s: column %s: %s\n", csv, name, v ? d.message : "out of memory");
            free(v);
            return 1;
        }
        size_t len = strlen(name);
        if (hole && strncmp(hole, name, len) == 0 && hole[len] == '=') {
            int e = column_hole(file, name, unit, hole + len + 1, v, n);
            free(v);
            if (e != 0) {
                fprintf(stderr, "measured_h5gen: cannot write dataset %s as %s\n", name, hole + len + 1);
                return 1;
            }
            continue;
        }
        for (size_t i = 0; f32 && i < n; i++)
            ((float *)v)[i] = (float)v[i]; /* in place: float i is at or before double i */
        column_t c;
        int bad = column_new(&c, file, name, unit, f32, n) != 0 ||
                  H5Dwrite(c.set, c.mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0;
        H5Dclose(c.set);
        free(v);
        if (bad) {
            fprintf(stderr, "measured_h5gen: cannot write dataset %s\n", name);
            return 1;
        }
    }
    return 0;
}

/* one value of a deterministic uniform random number in (-0.5, 0.5): Knuth's MMIX linear
 * congruential generator (TAOCP vol. 2, 3.3.4), its top 53 bits */
static double noise_next(unsigned long long *state)
{
    *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
    return ((double)(*state >> 11) + 0.5) / 9007199254740992.0 - 0.5;
}

/* the non-repeating part of sample ti (--synthetic-nonrep): the cycle's amplitudes drifting
 * slowly (periods 997 s, 1409 s and 613 s, no common multiple within 10^9 samples) and a
 * measuring ring's noise, band-limited by a first-order low-pass (a = 0.5 a step) to the step
 * standard deviations of cases/excavator-measured.csv (Fa 0.65 kN, Fr 0.30 kN, M 2.5 kN m a
 * 0.01 s step, measured on that file); scale[3] the amplitude factors of Fa, Fr, M */
typedef struct {
    unsigned long long state;
    double lp[3];
} drift_t;

static void drift_sample(drift_t *dr, double ti, double scale[3], double offset[3])
{
    static const double sd[3] = {0.65, 0.30, 2.5}; /* kN, kN, kN m: the record's step sd */
    scale[0] = 1.0 + 0.10 * sin(2.0 * SL_PI * ti / 997.0);
    scale[1] = 1.0 + 0.15 * sin(2.0 * SL_PI * ti / 1409.0);
    scale[2] = 1.0 + 0.12 * sin(2.0 * SL_PI * ti / 613.0);
    for (int k = 0; k < 3; k++) { /* y += 0.5 (w - y): var(y) = var(y - y_prev) = var(w) / 3, so w of sd sqrt(3) sd */
        double w = sqrt(3.0) * sd[k] * sqrt(12.0) * noise_next(&dr->state); /* uniform: sd = width / sqrt(12) */
        dr->lp[k] += 0.5 * (w - dr->lp[k]);
        offset[k] = dr->lp[k];
    }
}

/* a synthetic working cycle of 18 s repeated: slew 90 deg out and back (quintic-like cosine
 * ramps), Fa, Fr, M varying with the dig, lift and swing; only its volume matters (bench).
 * nonrep: the cycle with slow drifts and band-limited noise (drift_sample), so that no load
 * repeats (the bucketed raceway pass's table of known loads does not hit) */
static int synthetic(hid_t file, double n, double step, int nonrep)
{
    drift_t dr = {.state = 20261224ULL, .lp = {0.0, 0.0, 0.0}};
    column_t c[5];
    const char *names[5] = {"t", "Fa", "Fr", "M", "q1"}, *units[5] = {"s", "kN", "kN", "kN·m", "deg"};
    for (int k = 0; k < 5; k++)
        if (column_new(&c[k], file, names[k], units[k], k > 0, 0) != 0)
            return 1;
    double *t = malloc(PIECE * sizeof *t);
    float *v[4];
    for (int k = 0; k < 4; k++)
        v[k] = malloc(PIECE * sizeof *v[k]);
    for (double done = 0; done < n;) {
        size_t m = n - done < PIECE ? (size_t)(n - done) : PIECE;
        for (size_t i = 0; i < m; i++) {
            double ti = (done + (double)i) * step, ph = fmod(ti, 18.0) / 18.0 * 2.0 * SL_PI;
            double sc[3] = {1.0, 1.0, 1.0}, off[3] = {0.0, 0.0, 0.0};
            if (nonrep)
                drift_sample(&dr, ti, sc, off);
            t[i] = ti;
            v[0][i] = (float)(90.0 + sc[0] * (15.0 * sin(ph) + 3.0 * sin(7.0 * ph)) + off[0]);
            v[1][i] = (float)(8.0 + sc[1] * 6.0 * sin(2.0 * ph + 0.3) + off[1]);
            v[2][i] = (float)(110.0 + sc[2] * (80.0 * sin(ph + 1.0) + 10.0 * sin(11.0 * ph)) + off[2]);
            v[3][i] = (float)(45.0 * (1.0 - cos(ph)));
        }
        if (column_append(&c[0], t, m) != 0)
            return 1;
        for (int k = 0; k < 4; k++)
            if (column_append(&c[k + 1], v[k], m) != 0)
                return 1;
        done += (double)m;
    }
    for (int k = 0; k < 5; k++)
        H5Dclose(c[k].set);
    free(t);
    for (int k = 0; k < 4; k++)
        free(v[k]);
    return 0;
}

/* the zlib stream of `bytes` zero bytes (a multiple of 1 MiB; deflate, as HDF5's deflate filter
 * reads it) into a new buffer, its size into *size; NULL when out of memory.  One MiB of zeros is
 * deflated once, ended by a full flush (byte-aligned, no reference behind it: RFC 1951 3.2.3 and
 * zlib's Z_FULL_FLUSH), and that block repeated: the same stream as deflating them all at a
 * thousandth of the cost; the zlib header 78 01 and the Adler-32 of n zeros, a = 1 and b = n mod
 * 65521 (RFC 1950 2.2, 8.2) */
static unsigned char *zeros_deflated(size_t bytes, size_t *size)
{
    static unsigned char in[1 << 20], block[1 << 16];
    z_stream z;
    memset(&z, 0, sizeof z);
    if (bytes % sizeof in || deflateInit2(&z, 9, Z_DEFLATED, -15, 9, Z_RLE) != Z_OK) /* raw deflate */
        return NULL;
    z.next_in = in;
    z.avail_in = (uInt)sizeof in;
    z.next_out = block;
    z.avail_out = (uInt)sizeof block;
    int st = deflate(&z, Z_FULL_FLUSH); /* runs: some 1000:1 on zeros, the block ample */
    size_t n_block = sizeof block - z.avail_out, repeats = bytes / sizeof in;
    unsigned char tail[16];
    z.next_out = tail;
    z.avail_out = (uInt)sizeof tail;
    if (st == Z_OK && z.avail_in == 0 && z.avail_out == sizeof tail && n_block < sizeof block)
        st = deflate(&z, Z_FINISH); /* the last, empty block */
    else
        st = Z_BUF_ERROR;
    size_t n_tail = sizeof tail - z.avail_out;
    deflateEnd(&z);
    unsigned char *out = st == Z_STREAM_END ? malloc(2 + repeats * n_block + n_tail + 4) : NULL;
    if (!out)
        return NULL;
    unsigned long adler = (unsigned long)(bytes % 65521u) << 16 | 1u;
    size_t at = 0;
    out[at++] = 0x78; /* deflate, 32 KiB window */
    out[at++] = 0x01; /* (0x78 * 256 + 0x01) % 31 == 0 */
    for (size_t i = 0; i < repeats; i++, at += n_block)
        memcpy(out + at, block, n_block);
    memcpy(out + at, tail, n_tail);
    at += n_tail;
    for (int k = 3; k >= 0; k--)
        out[at++] = (unsigned char)(adler >> (8 * k));
    *size = at;
    return out;
}

/* --bomb: see the usage above */
static int bomb(hid_t file, hsize_t n)
{
    const char *names[4] = {"t", "Fa", "Fr", "q1"}, *units[4] = {"s", "kN", "kN", "deg"};
    double *v = malloc(n * sizeof *v);
    int bad = !v;
    for (int k = 0; k < 4 && !bad; k++) {
        for (hsize_t i = 0; i < n; i++)
            v[i] = k == 0 ? 0.01 * (double)i : 1.0 + (double)(i % 7);
        column_t c;
        bad = column_new(&c, file, names[k], units[k], 0, n) != 0 ||
              H5Dwrite(c.set, c.mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0;
        H5Dclose(c.set);
    }
    free(v);
    hsize_t dims = n, maxdims = H5S_UNLIMITED, chunk = (hsize_t)1 << 28, offset = 0;
    size_t size = 0;
    unsigned char *z = bad ? NULL : zeros_deflated((size_t)chunk * sizeof(double), &size);
    hid_t space = H5Screate_simple(1, &dims, &maxdims), plist = H5Pcreate(H5P_DATASET_CREATE);
    bad = !z || H5Pset_chunk(plist, 1, &chunk) < 0 || H5Pset_deflate(plist, 1) < 0;
    hid_t set = bad ? -1 : H5Dcreate2(file, "M", H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
    bad = set < 0 || unit_write(set, "kN·m") != 0 || H5Dwrite_chunk(set, H5P_DEFAULT, 0, &offset, size, z) < 0;
    if (set >= 0)
        H5Dclose(set);
    H5Pclose(plist);
    H5Sclose(space);
    free(z);
    return bad;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: measured_h5gen OUT.h5 [--hole NAME=KIND[:PATH]] CSV NAME[:UNIT[:f32]]... | "
                        "OUT.h5 --synthetic[-nonrep] N STEP | OUT.h5 --bomb N\n");
        return 2;
    }
    hid_t file = H5Fcreate(argv[1], H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) {
        fprintf(stderr, "measured_h5gen: cannot create %s\n", argv[1]);
        return 3;
    }
    int st;
    if (strcmp(argv[2], "--synthetic") == 0 && argc == 5)
        st = synthetic(file, atof(argv[3]), atof(argv[4]), 0);
    else if (strcmp(argv[2], "--synthetic-nonrep") == 0 && argc == 5)
        st = synthetic(file, atof(argv[3]), atof(argv[4]), 1);
    else if (strcmp(argv[2], "--bomb") == 0 && argc == 4)
        st = bomb(file, (hsize_t)atof(argv[3]));
    else if (strcmp(argv[2], "--hole") == 0 && argc >= 6)
        st = from_csv(file, argv[4], argc - 5, argv + 5, argv[3]);
    else
        st = from_csv(file, argv[2], argc - 3, argv + 3, NULL);
    H5Fclose(file);
    return st;
}
