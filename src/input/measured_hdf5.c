/* SPDX-License-Identifier: Apache-2.0 */
/* measured_hdf5.c — the HDF5 source of a measured history (measured.h).  Layout (chosen for
 * what test-lab exporters write and for reading in pieces): one 1-D dataset per column, any
 * integer or floating-point type, every dataset of the same length, its unit in a string
 * attribute "unit" (fixed or variable length).  A dataset is read by hyperslabs of
 * SL_MEASURED_CHUNK samples converted to double by the library (H5Dread into
 * H5T_NATIVE_DOUBLE), so memory does not depend on the length; chunked and compressed
 * datasets are read the same way (unfiltered chunks straight into the block, without the
 * library's chunk cache; compressed ones through a cache that holds a chunk: dataset_open).
 * Every sample must be stored in the file itself, so that the file's SHA-256 covers the data
 * and nothing but a regular file is ever opened: external links (never traversed), external
 * raw storage and virtual datasets are refused, and so is storage never written (unwritten
 * chunks, a dataset never written), which the library reads as the fill value, zeros; and so is
 * a dataset through a filter this library cannot decode (named at the open; no filter plugin
 * is ever loaded).
 * libhdf5's own error printing is switched off: every failure becomes one diagnostic naming
 * the file and the dataset.
 *
 * libhdf5 (1.10) is not robust against a damaged file: fuzz_hdf5 found files that crash it
 * (a SEGV in H5Lexists) and one that makes it allocate without bound (4.2 GB).  So this
 * process never calls it: the open forks one child process per source, which makes every
 * library call (the open, the checks, the units, every H5Dread) under a limit of memory
 * (CHILD_MEMORY beyond what it inherits) and hands the samples over in memory shared before
 * the fork, SLOTS blocks of n_columns x SL_MEASURED_CHUNK doubles: the child reads the next
 * blocks while this process computes on one.  A stream socket carries the messages (msg_t):
 * RANGE (read the rows start to end), FREE (a block given back), BLOCK (a block filled, or a
 * diagnostic), OPENED (the open's result: the samples, which columns come as floats, the
 * units read, or a diagnostic).  IEEE float32 datasets come as floats (half the bytes; made
 * doubles exactly where read, sl_measured_raw), every other type as the library's doubles.  In a
 * run (RANGE's derive) the child also makes the derivatives of q1 of the rows inside each block
 * (lib_derive: the core's own conversion and formula, the same bits) into two more columns of
 * the slot, so that this process, which checks every row and makes every sample, has that pass
 * less (the bench's 10^7 samples: its CPU some 70 -> 56 ms, the child's 23 -> 45 ms).  A
 * child that dies, gives no answer within the timeout or sends what the protocol does not
 * allow makes the file "a damaged HDF5 file" (SL_EINVAL, exit 2); its diagnostics are the
 * library path's own, passed on word for word.  The child is killed and reaped by the close
 * and dies with this process (PR_SET_PDEATHSIG). */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include "measured_internal.h"

#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <hdf5.h>

/* the child's memory beyond the address space it inherits: the library's chunk caches (of the
 * compressed datasets: 1 MiB each, or one chunk while they take 256 MiB at most), a
 * decompressed chunk of up to some 10^8 doubles and the SLOTS blocks (at most 3 x 32 columns
 * x 512 KiB = 48 MiB) fit; exporters write chunks of KiB to a few MiB.  It is
 * half of the 2 GiB a fuzz run allows a process (run.sh -rss_limit_mb=2048), so a damaged file
 * is refused well before it takes the machine's memory */
#define CHILD_MEMORY (1024.0 * 1024.0 * 1024.0)
#define SLOTS 3                /* blocks in the shared memory: the one computed on, two read ahead */
#define UNIT_LEN 64            /* a unit attribute's text, as read_unit keeps it */
#define MSG_MAGIC 0x35484c53u  /* "SLH5" */

enum { MSG_RANGE = 1, MSG_FREE, MSG_OPENED, MSG_BLOCK };

typedef struct {
    uint32_t magic, kind;
    uint64_t epoch;            /* RANGE, BLOCK: the range's number (a block of an older range is given back) */
    uint64_t slot;             /* BLOCK, FREE */
    uint64_t start, count;     /* RANGE: rows start to count - 1 (end); BLOCK: its rows; OPENED: the samples */
    int64_t status, line;      /* BLOCK, OPENED: SL_OK, or the diagnostic's status and line, its text after */
    uint64_t text;             /* bytes of text after the message (a diagnostic, or OPENED's units) */
    uint64_t derive;           /* RANGE: make the derivatives of q1 too; BLOCK: they are in the slot */
} msg_t;

static int timeout_ms = 60000; /* a block of 65536 samples takes milliseconds: a minute is a hang */

void sl_measured_hdf5_set_timeout(int ms) { timeout_ms = ms > 0 ? ms : 60000; }

int sl_measured_hdf5_available(void) { return 1; }

/* ---- the child: every libhdf5 call ------------------------------------------------------ */

typedef struct {
    const sl_measured_t *m;
    sl_measured_t *mw;         /* units are set here (the child's copy) */
    hid_t file, set[SL_MEASURED_MAX_COLUMNS];
    size_t n;                  /* samples of every dataset */
    char unit[SL_MEASURED_MAX_COLUMNS][UNIT_LEN]; /* the "unit" attributes as read */
    unsigned char f32[SL_MEASURED_MAX_COLUMNS];   /* IEEE float32 in the file: handed over as floats */
    double *si;                /* 2 x (DERIVE_PART + 2): t and q1 of rows of a block in SI units */
} lib_t;

static int fail(lib_t *src, const char *dataset, sl_diag_t *diag, const char *what)
{
    if (dataset)
        return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "dataset '%s': %s", dataset, what);
    return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "%s", what);
}

/* the dataset's "unit" attribute into buf ("" when it has none); SL_OK or a diagnostic */
static int read_unit(lib_t *src, hid_t set, const char *name, char *buf, size_t size, sl_diag_t *diag)
{
    buf[0] = '\0';
    htri_t has = H5Aexists(set, "unit");
    if (has <= 0)
        return has == 0 ? SL_OK : fail(src, name, diag, "its attributes cannot be read");
    hid_t a = H5Aopen(set, "unit", H5P_DEFAULT), t = a >= 0 ? H5Aget_type(a) : -1;
    int st = SL_OK;
    if (t < 0 || H5Tget_class(t) != H5T_STRING)
        st = fail(src, name, diag, "attribute 'unit' is not a string (write the unit as text: \"kN\", \"s\")");
    else if (H5Tis_variable_str(t) > 0) {
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, H5T_VARIABLE);
        char *s = NULL;
        if (H5Aread(a, mt, &s) < 0 || !s)
            st = fail(src, name, diag, "attribute 'unit' cannot be read");
        else
            snprintf(buf, size, "%s", s);
        if (s)
            H5free_memory(s);
        H5Tclose(mt);
    } else {
        size_t n = H5Tget_size(t);
        char *s = n > 0 && n < 4096 ? calloc(n + 1, 1) : NULL;
        hid_t mt = H5Tcopy(H5T_C_S1);
        H5Tset_size(mt, n);
        if (!s || H5Aread(a, mt, s) < 0)
            st = fail(src, name, diag, "attribute 'unit' cannot be read");
        else {
            size_t len = strlen(s);
            while (len > 0 && s[len - 1] == ' ') /* space-padded fixed strings */
                s[--len] = '\0';
            snprintf(buf, size, "%s", s);
        }
        free(s);
        H5Tclose(mt);
    }
    if (t >= 0)
        H5Tclose(t);
    if (a >= 0)
        H5Aclose(a);
    return st;
}

/* the external-link traversal callback: never traversed (*op_data counts the refusals) */
static herr_t elink_refuse(const char *parent_file, const char *parent_group, const char *child_file,
                           const char *child_object, unsigned *acc_flags, hid_t fapl, void *op_data)
{
    (void)parent_file, (void)parent_group, (void)child_file, (void)child_object, (void)acc_flags, (void)fapl;
    ++*(int *)op_data;
    return -1;
}

/* the chunk cache of a filtered dataset whose chunks are larger than the library's 1 MiB, as
 * large as one chunk while the columns' chunks take at most this much: each chunk is then
 * decompressed once, not again for every block it meets (a chunk the cache cannot hold is
 * decompressed for every read of a part of it; H5D__chunk_cacheable).  Larger chunks keep the
 * 1 MiB cache: a zip bomb is refused as before (CHILD_MEMORY) */
#define FILTERED_CACHE (256.0 * 1024.0 * 1024.0)
#define LIBRARY_CACHE (1024.0 * 1024.0) /* the library's chunk cache of a dataset (H5Pset_cache: rdcc_nbytes) */

/* the chunk cache, in bytes, a dataset is read with: 0 when it is not filtered (compressed),
 * the library's (LIBRARY_CACHE) or one chunk's (FILTERED_CACHE) when it is, or when that cannot
 * be read */
static double chunk_cache_for(hid_t set, size_t n_columns)
{
    hid_t dcpl = H5Dget_create_plist(set), type = H5Dget_type(set);
    int filters = dcpl >= 0 ? H5Pget_nfilters(dcpl) : -1;
    hsize_t chunk = 0;
    size_t size = type >= 0 ? H5Tget_size(type) : 0;
    if (filters > 0 && H5Pget_layout(dcpl) == H5D_CHUNKED && H5Pget_chunk(dcpl, 1, &chunk) != 1)
        chunk = 0;
    if (type >= 0)
        H5Tclose(type);
    if (dcpl >= 0)
        H5Pclose(dcpl);
    if (filters == 0)
        return 0.0;
    double bytes = (double)chunk * (double)size; /* a decompressed chunk */
    return bytes > LIBRARY_CACHE && bytes * (double)n_columns <= FILTERED_CACHE ? bytes : LIBRARY_CACHE;
}

/* the dataset of name, through hard and soft links only (a negative id when it is not one),
 * with a chunk cache of cache bytes */
static hid_t dataset_open_cached(lib_t *src, const char *name, int *external, double cache)
{
    hid_t lapl = H5Pcreate(H5P_DATASET_ACCESS); /* a link access list too */
    if (lapl < 0 || H5Pset_elink_cb(lapl, elink_refuse, external) < 0 ||
        H5Pset_chunk_cache(lapl, H5D_CHUNK_CACHE_NSLOTS_DEFAULT, (size_t)cache, H5D_CHUNK_CACHE_W0_DEFAULT) < 0) {
        if (lapl >= 0)
            H5Pclose(lapl);
        return -1;
    }
    htri_t exists = H5Lexists(src->file, name, lapl);
    hid_t set = exists > 0 ? H5Dopen2(src->file, name, lapl) : -1;
    H5Pclose(lapl);
    return set;
}

/* the dataset of name as dataset_open_cached.  Unfiltered, it is opened without a chunk cache:
 * each chunk is then read from the file straight into the block (with the cache, the library
 * reads a chunk of up to 1 MiB into it and copies it on: a second copy of every sample;
 * H5Pset_chunk_cache).  A filtered (compressed) one is opened again with a cache
 * (chunk_cache_for), where a decompressed chunk that two reads share stays */
static hid_t dataset_open(lib_t *src, const char *name, int *external)
{
    hid_t set = dataset_open_cached(src, name, external, 0.0);
    double cache = set >= 0 ? chunk_cache_for(set, src->m->n_columns) : 0.0;
    if (cache > 0.0) {
        H5Dclose(set);
        set = dataset_open_cached(src, name, external, cache);
    }
    return set;
}

/* every chunk of a 1-D chunked dataset of n samples, chunk samples a chunk, written */
static int chunks_written(lib_t *src, hid_t set, const char *name, hsize_t n, hsize_t chunk, sl_diag_t *diag)
{
    hsize_t have = 0, want = chunk ? (n + chunk - 1) / chunk : 0;
    hid_t space = H5Dget_space(set); /* the whole extent (1.10 refuses H5S_ALL here) */
    herr_t e = space >= 0 && chunk > 0 ? H5Dget_num_chunks(set, space, &have) : -1;
    if (space >= 0)
        H5Sclose(space);
    if (e < 0)
        return fail(src, name, diag, "its chunks cannot be counted");
    if (have != want)
        return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "dataset '%s': %llu of its %llu chunks were never "
                           "written (their samples would read as zeros)", name, (unsigned long long)(want - have),
                           (unsigned long long)want);
    return SL_OK;
}

/* every filter of the dataset's pipeline one this library decodes (a filter it lacks fails every
 * read of a chunk; plugins are never loaded: child_main) */
static int filters_check(lib_t *src, hid_t dcpl, const char *name, sl_diag_t *diag)
{
    int n = H5Pget_nfilters(dcpl);
    if (n < 0)
        return fail(src, name, diag, "its filters cannot be read");
    for (int i = 0; i < n; i++) {
        unsigned flags = 0, config = 0;
        size_t cd = 0;
        char filter[64] = "";
        H5Z_filter_t id = H5Pget_filter2(dcpl, (unsigned)i, &flags, &cd, NULL, sizeof filter, filter, &config);
        if (id < 0)
            return fail(src, name, diag, "its filters cannot be read");
        filter[sizeof filter - 1] = '\0';
        for (char *c = filter; *c; c++) /* the file's text: printable ASCII only in a message */
            if (*c < 0x20 || *c > 0x7e)
                *c = '?';
        if (H5Zfilter_avail(id) <= 0 || H5Zget_filter_info(id, &config) < 0 || !(config & H5Z_FILTER_CONFIG_DECODE_ENABLED))
            return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "dataset '%s': its chunks go through HDF5 filter %d "
                               "(%s), which this HDF5 library cannot decode: write it uncompressed or with deflate",
                               name, (int)id, filter[0] ? filter : "unnamed");
    }
    return SL_OK;
}

/* every sample of the dataset stored in this file and written: no external raw storage, not
 * virtual, no storage never written, no filter this library lacks */
static int storage_check(lib_t *src, hid_t set, const char *name, hsize_t n, sl_diag_t *diag)
{
    hid_t dcpl = H5Dget_create_plist(set);
    H5D_layout_t layout = dcpl >= 0 ? H5Pget_layout(dcpl) : H5D_LAYOUT_ERROR;
    int external = dcpl >= 0 ? H5Pget_external_count(dcpl) : -1;
    hsize_t chunk = 0;
    if (layout == H5D_CHUNKED && H5Pget_chunk(dcpl, 1, &chunk) != 1)
        chunk = 0;
    int filters = layout == H5D_CHUNKED ? filters_check(src, dcpl, name, diag) : SL_OK;
    if (dcpl >= 0)
        H5Pclose(dcpl);
    if (filters != SL_OK)
        return filters;
    if (layout == H5D_VIRTUAL)
        return fail(src, name, diag, "is a virtual dataset: its samples are in other files, which this file's "
                    "SHA-256 does not cover (and a missing one reads as zeros); write them into this file");
    if (external != 0)
        return fail(src, name, diag, external < 0 ? "its storage cannot be read" : "keeps its samples in external "
                    "raw files, which this file's SHA-256 does not cover (a short one reads as zeros, a FIFO hangs "
                    "the read); write them into this file");
    if (layout == H5D_LAYOUT_ERROR)
        return fail(src, name, diag, "its storage layout cannot be read");
    if (n == 0 || layout == H5D_COMPACT)
        return SL_OK; /* compact: the samples are in the object header, always written */
    if (layout == H5D_CHUNKED)
        return chunks_written(src, set, name, n, chunk, diag);
    H5D_space_status_t status;
    if (H5Dget_space_status(set, &status) < 0 || status != H5D_SPACE_STATUS_ALLOCATED)
        return fail(src, name, diag, "its storage was never written (its samples would read as zeros)");
    return SL_OK;
}

/* one column's dataset: 1-D, numeric, every sample in this file; its length into *n */
static int open_dataset(lib_t *src, size_t c, hsize_t *n, sl_diag_t *diag)
{
    const char *name = src->m->column[c].name;
    int external = 0;
    hid_t set = dataset_open(src, name, &external);
    src->set[c] = set;
    if (external)
        return fail(src, name, diag, "is reached through an external link (to another file, which this file's "
                    "SHA-256 does not cover; links are never followed): write the data into this file");
    if (set < 0)
        return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "no dataset '%s' (the column of %s) in the file", name,
                           src->m->column[c].quantity);
    hid_t space = H5Dget_space(set), type = H5Dget_type(set);
    int rank = space >= 0 ? H5Sget_simple_extent_ndims(space) : -1;
    H5T_class_t cls = type >= 0 ? H5Tget_class(type) : H5T_NO_CLASS;
    /* IEEE float32 goes over as floats (half the bytes; made doubles exactly where read) */
    src->f32[c] = cls == H5T_FLOAT && (H5Tequal(type, H5T_IEEE_F32LE) > 0 || H5Tequal(type, H5T_IEEE_F32BE) > 0);
    hsize_t dims[1] = {0};
    if (rank == 1)
        H5Sget_simple_extent_dims(space, dims, NULL);
    if (type >= 0)
        H5Tclose(type);
    if (space >= 0)
        H5Sclose(space);
    if (rank != 1)
        return fail(src, name, diag, "must be one-dimensional (one dataset a column, one value a sample)");
    if (cls != H5T_FLOAT && cls != H5T_INTEGER)
        return fail(src, name, diag, "is not numeric (integers or floating-point numbers are read)");
    *n = dims[0];
    return storage_check(src, set, name, dims[0], diag);
}

/* the file's metadata opened and checked: every dataset, its storage and unit */
static int open_checked(lib_t *src, int units, sl_diag_t *diag)
{
    const sl_measured_t *m = src->m;
    htri_t is = H5Fis_hdf5(m->path);
    if (is <= 0)
        return sl_diag_set(diag, is == 0 ? SL_EINVAL : SL_EIO, m->path, 0, is == 0
                           ? "not an HDF5 file (measured@format=\"hdf5\"; a CSV file is format=\"csv\")"
                           : "cannot be opened as an HDF5 file (missing or unreadable)");
    src->file = H5Fopen(m->path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (src->file < 0)
        return sl_diag_set(diag, SL_EIO, m->path, 0, "cannot open the HDF5 file");
    for (size_t c = 0; c < m->n_columns; c++) {
        hsize_t n = 0;
        int st = open_dataset(src, c, &n, diag);
        if (st != SL_OK)
            return st;
        if (c > 0 && (size_t)n != src->n)
            return sl_diag_set(diag, SL_EINVAL, m->path, 0, "dataset '%s' has %llu samples, dataset '%s' %zu: every "
                               "column must have one value a sample", m->column[c].name, (unsigned long long)n,
                               m->column[0].name, src->n);
        src->n = (size_t)n;
        if (units) {
            char *unit = src->unit[c];
            if ((st = read_unit(src, src->set[c], m->column[c].name, unit, UNIT_LEN, diag)) != SL_OK ||
                (st = sl_measured_unit(&src->mw->column[c], unit, 0, m->path, 0, diag)) != SL_OK)
                return st;
        }
    }
    return SL_OK;
}

/* 1 when the library's error stack holds a failed allocation (the child's memory limit) */
static herr_t alloc_failed(unsigned n, const H5E_error2_t *e, void *found)
{
    (void)n;
    if (e->maj_num == H5E_RESOURCE)
        *(int *)found = 1;
    return 0;
}

/* rows start to start + count - 1 of every dataset into out (column c at c * SL_MEASURED_CHUNK) */
static int lib_read(lib_t *src, hsize_t start, hsize_t count, double *out, sl_diag_t *diag)
{
    const sl_measured_t *m = src->m;
    hid_t mem = H5Screate_simple(1, &count, NULL);
    int st = mem >= 0 ? SL_OK : sl_diag_set(diag, SL_ENOMEM, m->path, 0, "out of memory (HDF5)");
    for (size_t c = 0; c < m->n_columns && st == SL_OK; c++) {
        hid_t file = H5Dget_space(src->set[c]);
        if (file < 0 || H5Sselect_hyperslab(file, H5S_SELECT_SET, &start, NULL, &count, NULL) < 0 ||
            H5Dread(src->set[c], src->f32[c] ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE, mem, file, H5P_DEFAULT,
                    out + c * SL_MEASURED_CHUNK) < 0) {
            int memory = 0;
            H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, alloc_failed, &memory);
            if (memory)
                st = sl_diag_set(diag, SL_EINVAL, m->path, 0, "a damaged HDF5 file: dataset '%s': reading samples "
                                 "%llu to %llu takes the HDF5 library more than %.0f MiB of memory (a damaged or "
                                 "oversized chunk)", m->column[c].name, (unsigned long long)start,
                                 (unsigned long long)(start + count - 1), CHILD_MEMORY / 1048576.0);
            else
                st = sl_diag_set(diag, SL_EIO, m->path, 0, "dataset '%s': samples %llu to %llu cannot be read",
                                 m->column[c].name, (unsigned long long)start, (unsigned long long)(start + count - 1));
        }
        if (file >= 0)
            H5Sclose(file);
    }
    if (mem >= 0)
        H5Sclose(mem);
    return st;
}

#define DERIVE_PART 1024 /* rows a pass of lib_derive: their SI values stay in the cache */

/* the derivatives of q1 at rows 1 to count - 2 of the block at out (its columns as lib_read
 * put them) into its two columns after the file's, as the core makes them (sl_measured_scale,
 * sl_measured_middle_derivatives: the same bits); 0, or -1 when t or q1 is not finite there
 * (the core refuses the row; no derivatives are sent) */
static int lib_derive(lib_t *src, uint64_t count, double *out)
{
    const sl_measured_t *m = src->m;
    size_t nc = m->n_columns, col[2] = {nc, nc};
    for (size_t c = 0; c < nc; c++) {
        if (m->column[c].kind == SL_MQ_T)
            col[0] = c;
        if (m->column[c].kind == SL_MQ_Q && m->column[c].index == 0)
            col[1] = c;
    }
    if (col[0] >= nc || col[1] >= nc || count < 3 || !src->si)
        return -1;
    double *d1 = out + nc * SL_MEASURED_CHUNK, *d2 = d1 + SL_MEASURED_CHUNK;
    for (size_t r = 0; r + 2 < count; r += DERIVE_PART) { /* rows r to r + len + 1 give the middles r + 1.. */
        size_t len = count - 2 - r < DERIVE_PART ? count - 2 - r : DERIVE_PART;
        for (int i = 0; i < 2; i++) {
            const double *raw = out + col[i] * SL_MEASURED_CHUNK;
            raw = src->f32[col[i]] ? (const double *)((const float *)raw + r) : raw + r;
            if (!sl_measured_scale(raw, src->f32[col[i]], m->column[col[i]].scale, len + 2,
                                   src->si + (size_t)i * (DERIVE_PART + 2)))
                return -1;
        }
        sl_measured_middle_derivatives(src->si, src->si + DERIVE_PART + 2, len, d1 + 1 + r, d2 + 1 + r);
    }
    return 0;
}

/* the whole of n bytes sent (0) or the peer gone (-1) */
static int send_all(int fd, const void *p, size_t n)
{
    const char *b = p;
    while (n > 0) {
        ssize_t k = send(fd, b, n, MSG_NOSIGNAL);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        b += k;
        n -= (size_t)k;
    }
    return 0;
}

/* the whole of n bytes received within ms milliseconds (-1: forever): 0, -1 the peer gone or
 * an error, -2 no answer in time */
static int recv_all(int fd, void *p, size_t n, int ms)
{
    char *b = p;
    while (n > 0) {
        struct pollfd pf = {fd, POLLIN, 0};
        int r = poll(&pf, 1, ms);
        if (r < 0 && errno == EINTR)
            continue;
        if (r == 0)
            return -2;
        if (r < 0)
            return -1;
        ssize_t k = recv(fd, b, n, 0);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0)
            return -1;
        b += k;
        n -= (size_t)k;
    }
    return 0;
}

/* a message with status st and, when st is not SL_OK, the diagnostic's text after it */
static int child_send(int fd, msg_t *msg, int st, const sl_diag_t *diag)
{
    msg->magic = MSG_MAGIC;
    msg->status = st;
    msg->line = st == SL_OK ? 0 : diag->line;
    msg->text = st == SL_OK ? 0 : strnlen(diag->message, SL_DIAG_TEXT - 1);
    if (send_all(fd, msg, sizeof *msg) != 0)
        return -1;
    return msg->text ? send_all(fd, diag->message, msg->text) : 0;
}

/* the child's memory: CHILD_MEMORY more address space than it has now (what it inherits is
 * counted too), within the hard limit */
static void child_limit(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    unsigned long long pages = 0;
    int got = f && fscanf(f, "%llu", &pages) == 1;
    if (f)
        fclose(f);
    struct rlimit rl;
    if (!got || getrlimit(RLIMIT_AS, &rl) != 0)
        return;
    double want = (double)pages * (double)sysconf(_SC_PAGESIZE) + CHILD_MEMORY;
    rlim_t lim = want < (double)rl.rlim_max || rl.rlim_max == RLIM_INFINITY ? (rlim_t)want : rl.rlim_max;
    rl.rlim_cur = lim;
    setrlimit(RLIMIT_AS, &rl);
}

/* the child: open (OPENED), then serve RANGE and FREE until this process goes */
static void child_main(source_t *src, int units, int fd, double *slots, pid_t parent)
{
    /* the child dies plainly: no handler of this process runs in it (output.c's, which removes
     * this process's temporary files on SIGINT, SIGTERM, SIGHUP, SIGPIPE, among them) */
    static const int plain[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGINT, SIGTERM, SIGHUP, SIGPIPE};
    for (size_t k = 0; k < sizeof plain / sizeof plain[0]; k++)
        signal(plain[k], SIG_DFL);
    prctl(PR_SET_PDEATHSIG, SIGKILL); /* it dies with this process, never an orphan reading on */
    if (getppid() != parent)
        _exit(0);
#ifdef SYS_close_range /* Linux 5.9: this process's other files (outputs, pipes) are not held open by the child */
    if (fd > 3)
        syscall(SYS_close_range, 3u, (unsigned)fd - 1u, 0u);
    syscall(SYS_close_range, (unsigned)fd + 1u, ~0u, 0u);
#endif
    child_limit();
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL); /* errors become diagnostics, not library prints */
    H5PLset_loading_state(0); /* a filter the file names never loads a plugin (a shared library) */
    lib_t lib;
    memset(&lib, 0, sizeof lib);
    lib.m = src->m;
    lib.mw = src->mw;
    lib.file = -1;
    for (size_t c = 0; c < SL_MEASURED_MAX_COLUMNS; c++)
        lib.set[c] = -1;
    sl_diag_t diag;
    sl_diag_clear(&diag);
    int st = open_checked(&lib, units, &diag);
    msg_t msg = {.kind = MSG_OPENED, .count = lib.n};
    if (child_send(fd, &msg, st, &diag) != 0 || st != SL_OK)
        _exit(0);
    size_t nc = src->m->n_columns;
    if (send_all(fd, lib.f32, nc) != 0 || (units && send_all(fd, lib.unit, nc * UNIT_LEN) != 0))
        _exit(0);
    uint64_t epoch = 0, pos = 0, end = 0, derive = 0;
    int is_free[SLOTS] = {1, 1, 1};
    lib.si = malloc(2 * (DERIVE_PART + 2) * sizeof *lib.si); /* NULL: no derivatives sent, the core makes them */
    for (;;) {
        int slot = -1;
        for (int s = 0; s < SLOTS && slot < 0; s++)
            if (is_free[s])
                slot = s;
        int work = pos < end && slot >= 0;
        struct pollfd pf = {fd, POLLIN, 0};
        if (!work || poll(&pf, 1, 0) > 0) { /* a message first: a new range, a block given back */
            msg_t in;
            if (recv_all(fd, &in, sizeof in, -1) != 0 || in.magic != MSG_MAGIC)
                _exit(0);
            if (in.kind == MSG_FREE && in.slot < SLOTS)
                is_free[in.slot] = 1;
            else if (in.kind == MSG_RANGE && in.start <= in.count && in.count <= lib.n) {
                epoch = in.epoch;
                pos = in.start;
                end = in.count;
                derive = in.derive;
            } else
                _exit(0);
            continue;
        }
        uint64_t count = end - pos < SL_MEASURED_CHUNK ? end - pos : SL_MEASURED_CHUNK;
        double *out = slots + (size_t)slot * (nc + 2) * SL_MEASURED_CHUNK;
        st = lib_read(&lib, pos, count, out, &diag);
        msg = (msg_t){.kind = MSG_BLOCK, .epoch = epoch, .slot = (uint64_t)slot, .start = pos, .count = count};
        msg.derive = st == SL_OK && derive && lib_derive(&lib, count, out) == 0;
        if (child_send(fd, &msg, st, &diag) != 0)
            _exit(0);
        if (st != SL_OK) {
            end = pos; /* this range stops at its first error */
            continue;
        }
        is_free[slot] = 0;
        pos += count;
    }
}

/* ---- this process: the samples from the child -------------------------------------------- */

struct sl_h5_child {
    pid_t pid;
    int fd;
    double *slots;             /* SLOTS x (n_columns + 2) x SL_MEASURED_CHUNK, shared: the columns, then
                                * the derivatives of q1 (d1, d2) when the child made them */
    size_t bytes;
    int held;                  /* the slot src->buf is in, -1: none */
    uint64_t epoch, next, end; /* the range asked for, its next row */
};

/* the refusal of a child that died (why -1: its socket closed), hung (-2) or broke the
 * protocol (-3); what: in which step.  The child is reaped (killed first unless it ended) */
static int damaged(source_t *src, int why, const char *what, sl_diag_t *diag)
{
    struct sl_h5_child *h = src->h5;
    int status = 0, dead = 0;
    for (int k = 0; why == -1 && k < 100 && !dead; k++) { /* its socket closes as it exits: its status follows */
        pid_t r = waitpid(h->pid, &status, WNOHANG);
        dead = r == h->pid || (r < 0 && errno != EINTR);
        if (!dead)
            usleep(10000);
    }
    if (!dead) {
        kill(h->pid, SIGKILL);
        while (waitpid(h->pid, &status, 0) < 0 && errno == EINTR)
            ;
    }
    h->pid = 0;
    if (why == -2)
        return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "a damaged HDF5 file: the HDF5 library gave no answer in "
                           "%g s %s", timeout_ms / 1000.0, what);
    if (dead && WIFSIGNALED(status))
        return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "a damaged HDF5 file: the HDF5 library failed %s (signal "
                           "%d)", what, WTERMSIG(status));
    return sl_diag_set(diag, SL_EINVAL, src->m->path, 0, "a damaged HDF5 file: the HDF5 library failed %s (%s)", what,
                       dead ? "its process ended" : "its answer makes no sense");
}

/* the child's diagnostic after msg, as it set it (a text that is not one: garbage) */
static int child_diag(source_t *src, const msg_t *msg, sl_diag_t *diag, const char *what)
{
    char text[SL_DIAG_TEXT];
    if (msg->text == 0 || msg->text >= SL_DIAG_TEXT || !(msg->status > SL_OK && msg->status <= SL_EINTERNAL))
        return damaged(src, -3, what, diag);
    int r = recv_all(src->h5->fd, text, msg->text, timeout_ms);
    if (r != 0)
        return damaged(src, r, what, diag);
    text[msg->text] = '\0';
    if (strlen(text) != msg->text)
        return damaged(src, -3, what, diag);
    return sl_diag_set(diag, (sl_status_t)msg->status, src->m->path, (long)msg->line, "%s", text);
}

/* a diagnostic made on a copy handed on */
static int child_diag_copy(sl_diag_t *diag, const sl_diag_t *from)
{
    if (diag)
        *diag = *from;
    return from->status;
}

static int child_post(source_t *src, uint32_t kind, uint64_t epoch, uint64_t slot, uint64_t start, uint64_t count)
{
    msg_t msg = {.magic = MSG_MAGIC, .kind = kind, .epoch = epoch, .slot = slot, .start = start, .count = count,
                 .derive = (uint64_t)(src->derive != 0)};
    return send_all(src->h5->fd, &msg, sizeof msg);
}

/* the child's answer to the open: the samples, the units (set here as the child set them) */
static int child_opened(source_t *src, int units, sl_diag_t *diag)
{
    const char *what = "reading its metadata";
    msg_t msg;
    int r = recv_all(src->h5->fd, &msg, sizeof msg, timeout_ms);
    if (r != 0 || msg.magic != MSG_MAGIC || msg.kind != MSG_OPENED)
        return damaged(src, r != 0 ? r : -3, what, diag);
    if (msg.status != SL_OK)
        return child_diag(src, &msg, diag, what);
    if (msg.count > (uint64_t)SIZE_MAX / 2)
        return damaged(src, -3, what, diag);
    src->h5_n = (size_t)msg.count;
    const sl_measured_t *m = src->m;
    char unit[SL_MEASURED_MAX_COLUMNS][UNIT_LEN];
    if ((r = recv_all(src->h5->fd, src->f32, m->n_columns, timeout_ms)) != 0)
        return damaged(src, r, what, diag);
    for (size_t c = 0; c < m->n_columns; c++)
        if (src->f32[c] > 1)
            return damaged(src, -3, what, diag);
    if (!units)
        return SL_OK;
    if ((r = recv_all(src->h5->fd, unit, m->n_columns * UNIT_LEN, timeout_ms)) != 0)
        return damaged(src, r, what, diag);
    for (size_t c = 0; c < m->n_columns; c++)
        if (memchr(unit[c], '\0', UNIT_LEN) == NULL ||
            sl_measured_unit(&src->mw->column[c], unit[c], 0, m->path, 0, diag) != SL_OK)
            return damaged(src, -3, what, diag); /* a unit the child took */
    return SL_OK;
}

int sl_measured_hdf5_open(source_t *src, int units, sl_diag_t *diag)
{
    const sl_measured_t *m = src->m;
    struct stat sb;
    if (stat(m->path, &sb) == 0 && !S_ISREG(sb.st_mode)) /* as series.h: a FIFO or device is never opened */
        return sl_diag_set(diag, SL_EIO, m->path, 0, "not a regular file: a measured history is read from a saved file");
    struct sl_h5_child *h = calloc(1, sizeof *h);
    int sv[2] = {-1, -1};
    if (!h || socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
        free(h);
        return sl_diag_set(diag, SL_ENOMEM, m->path, 0, "no socket for the HDF5 reading process");
    }
    h->bytes = SLOTS * (m->n_columns + 2) * SL_MEASURED_CHUNK * sizeof(double);
    h->slots = mmap(NULL, h->bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    h->held = -1;
    h->fd = sv[0];
    src->h5 = h;
    if (h->slots == MAP_FAILED) {
        h->slots = NULL;
        close(sv[1]);
        return sl_diag_set(diag, SL_ENOMEM, m->path, 0, "out of memory for the measured history");
    }
    pid_t parent = getpid();
    fflush(NULL); /* no buffered output written twice */
    h->pid = fork();
    if (h->pid == 0) {
        close(sv[0]);
        child_main(src, units, sv[1], h->slots, parent);
        _exit(0);
    }
    close(sv[1]);
    if (h->pid < 0) {
        h->pid = 0;
        return sl_diag_set(diag, SL_ENOMEM, m->path, 0, "no process to read the HDF5 file (fork: %s)", strerror(errno));
    }
    src->buf = h->slots;
    return child_opened(src, units, diag);
}

int sl_measured_hdf5_read(source_t *src, sl_diag_t *diag)
{
    struct sl_h5_child *h = src->h5;
    size_t end = src->end < src->h5_n ? src->end : src->h5_n, pos = src->h5_pos;
    size_t count = end > pos ? end - pos : 0;
    if (count > SL_MEASURED_CHUNK)
        count = SL_MEASURED_CHUNK;
    src->n = 0;
    src->d1 = src->d2 = NULL;
    char what[128];
    snprintf(what, sizeof what, "reading its samples %zu to %zu", pos, pos + (count ? count : 1) - 1);
    if (!h || h->pid == 0)
        return sl_diag_set(diag, SL_EINTERNAL, src->m->path, 0, "internal error: the HDF5 file is not open");
    if (h->held >= 0 && child_post(src, MSG_FREE, 0, (uint64_t)h->held, 0, 0) != 0)
        return damaged(src, -1, what, diag);
    h->held = -1;
    if (count == 0)
        return SL_OK;
    if (pos != h->next || end != h->end) { /* another range: the blocks read ahead of the last one come back */
        h->epoch++;
        h->next = pos;
        h->end = end;
        if (child_post(src, MSG_RANGE, h->epoch, 0, pos, end) != 0)
            return damaged(src, -1, what, diag);
    }
    for (;;) {
        msg_t msg;
        int r = recv_all(h->fd, &msg, sizeof msg, timeout_ms);
        if (r != 0 || msg.magic != MSG_MAGIC || msg.kind != MSG_BLOCK || msg.slot >= SLOTS || msg.epoch > h->epoch)
            return damaged(src, r != 0 ? r : -3, what, diag);
        if (msg.epoch < h->epoch) { /* read ahead for a range left */
            sl_diag_t stale;
            if (msg.status != SL_OK) {
                if ((r = child_diag(src, &msg, &stale, what)) != SL_OK && h->pid == 0)
                    return child_diag_copy(diag, &stale);
            } else if (child_post(src, MSG_FREE, 0, msg.slot, 0, 0) != 0)
                return damaged(src, -1, what, diag);
            continue;
        }
        if (msg.start != pos || msg.count != count)
            return damaged(src, -3, what, diag);
        if (msg.status != SL_OK) {
            h->end = 0; /* the child stopped this range */
            return child_diag(src, &msg, diag, what);
        }
        if (msg.derive > 1 || (msg.derive && !src->derive))
            return damaged(src, -3, what, diag);
        h->held = (int)msg.slot;
        h->next = pos + count;
        src->buf = h->slots + msg.slot * (src->m->n_columns + 2) * SL_MEASURED_CHUNK;
        if (msg.derive) {
            src->d1 = src->buf + src->m->n_columns * SL_MEASURED_CHUNK;
            src->d2 = src->d1 + SL_MEASURED_CHUNK;
        }
        src->n = count;
        src->h5_pos += count;
        return SL_OK;
    }
}

void sl_measured_hdf5_close(source_t *src)
{
    struct sl_h5_child *h = src->h5;
    if (!h)
        return; /* never opened (a CSV source) */
    if (h->pid > 0) { /* it holds nothing to save: killed, then reaped */
        kill(h->pid, SIGKILL);
        while (waitpid(h->pid, NULL, 0) < 0 && errno == EINTR)
            ;
    }
    if (h->fd >= 0)
        close(h->fd);
    if (h->slots)
        munmap(h->slots, h->bytes);
    free(h);
    src->h5 = NULL;
    src->buf = NULL;
}
