/* SPDX-License-Identifier: Apache-2.0 */
/* test_measured_child.c — the protocol of the HDF5 reading process (measured_hdf5.c, included
 * here whole to reach its static functions): a child that sends what the protocol does not
 * allow is refused as "a damaged HDF5 file ... its answer makes no sense" (SL_EINVAL) and
 * reaped; its diagnostics are passed on word for word.  The child here is a fake: a forked
 * process that writes the bytes given (each case's reference: the message layout msg_t and
 * the rules stated in measured_hdf5.c's header) and then waits. */
#include "../src/input/measured_hdf5.c"

#include "check.h"

#include <fcntl.h>

/* a source of a 5-column history whose reading process is a fake writing len bytes of bytes */
static void fake_source(source_t *src, sl_measured_t *m, sl_measured_t *mw, const void *bytes, size_t len)
{
    static const char *const names[5] = {"t", "Fa", "Fr", "M", "q1"};
    memset(m, 0, sizeof *m);
    m->format = SL_MEASURED_HDF5;
    snprintf(m->path, sizeof m->path, "fake.h5");
    m->n_joints = 1;
    m->n_columns = 5;
    for (size_t c = 0; c < 5; c++) {
        snprintf(m->column[c].quantity, sizeof m->column[c].quantity, "%s", names[c]);
        snprintf(m->column[c].name, sizeof m->column[c].name, "%s", names[c]);
        sl_measured_column_kind(names[c], 1, &m->column[c], NULL);
    }
    *mw = *m;
    memset(src, 0, sizeof *src);
    src->m = m;
    src->mw = mw;
    src->end = (size_t)-1;
    struct sl_h5_child *h = calloc(1, sizeof *h);
    int sv[2];
    if (!h || socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0)
        abort();
    h->bytes = SLOTS * m->n_columns * SL_MEASURED_CHUNK * sizeof(double);
    h->slots = mmap(NULL, h->bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    h->held = -1;
    h->fd = sv[0];
    src->h5 = h;
    src->buf = h->slots;
    fflush(NULL);
    h->pid = fork();
    if (h->pid == 0) {
        close(sv[0]);
        if (send_all(sv[1], bytes, len) != 0)
            _exit(1);
        char c;
        while (read(sv[1], &c, 1) > 0) /* alive until killed or the socket closes */
            ;
        _exit(0);
    }
    close(sv[1]);
}

/* OPENED with status st, n samples (and f32 flags, units after it when given) */
static size_t opened(unsigned char *out, int st, uint64_t n, const unsigned char *f32, const char *units)
{
    msg_t msg = {.magic = MSG_MAGIC, .kind = MSG_OPENED, .count = n, .status = st};
    memcpy(out, &msg, sizeof msg);
    size_t len = sizeof msg;
    if (f32) {
        memcpy(out + len, f32, 5);
        len += 5;
    }
    for (size_t c = 0; units && c < 5; c++, len += UNIT_LEN) {
        memset(out + len, 0, UNIT_LEN);
        snprintf((char *)out + len, UNIT_LEN, "%s", units);
    }
    return len;
}

/* 1 when no child of this process is left (every fake reaped) */
static int no_children(void)
{
    return waitpid(-1, NULL, WNOHANG) < 0 && errno == ECHILD;
}

static void refused(const char *what, const void *bytes, size_t len, int read)
{
    source_t src;
    sl_measured_t m, mw;
    sl_diag_t d;
    sl_diag_clear(&d);
    fake_source(&src, &m, &mw, bytes, len);
    int st = child_opened(&src, 0, &d);
    if (read && st == SL_OK) {
        src.h5_pos = 0;
        st = sl_measured_hdf5_read(&src, &d);
    }
    if (st != SL_EINVAL || !strstr(d.message, "a damaged HDF5 file: the HDF5 library failed") ||
        !strstr(d.message, "(its answer makes no sense)"))
        fprintf(stderr, "%s: status %d, %s\n", what, st, d.message);
    CHECK(st == SL_EINVAL);
    CHECK_CONTAINS(d.message, "(its answer makes no sense)");
    CHECK(strcmp(d.file, "fake.h5") == 0);
    sl_measured_hdf5_close(&src);
    CHECK(no_children());
}

/* a dataset of 10 doubles (chunk samples a chunk, deflated when deflate; contiguous when chunk
 * is 0) in file, opened as the child opens it (dataset_open), and the chunk cache it is read
 * with for n_columns columns */
static double cache_of(hid_t file, const char *name, hsize_t chunk, int deflate, size_t n_columns)
{
    hsize_t n = 10, max = H5S_UNLIMITED;
    hid_t space = H5Screate_simple(1, &n, chunk ? &max : NULL), dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (chunk)
        H5Pset_chunk(dcpl, 1, &chunk);
    if (deflate)
        H5Pset_deflate(dcpl, 1);
    H5Dclose(H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT));
    H5Pclose(dcpl);
    H5Sclose(space);
    sl_measured_t m;
    memset(&m, 0, sizeof m);
    m.n_columns = n_columns;
    lib_t lib;
    memset(&lib, 0, sizeof lib);
    lib.m = &m;
    lib.file = file;
    int external = 0;
    hid_t set = dataset_open(&lib, name, &external);
    double cache = set >= 0 ? chunk_cache_for(set, n_columns) : -1.0;
    hid_t dapl = set >= 0 ? H5Dget_access_plist(set) : -1;
    size_t slots = 0, bytes = 0;
    double w0 = 0.0;
    if (dapl < 0 || H5Pget_chunk_cache(dapl, &slots, &bytes, &w0) < 0 || (chunk && (double)bytes != cache))
        cache = -2.0; /* chunked, not opened with the cache chunk_cache_for gives (a contiguous
                       * dataset's list holds the default, H5Dget_access_plist) */
    if (dapl >= 0)
        H5Pclose(dapl);
    if (set >= 0)
        H5Dclose(set);
    return cache;
}

/* the chunk caches (dataset_open, chunk_cache_for).  Hand: unfiltered, none (0); deflated in
 * chunks of 1000 doubles (8000 bytes), the library's 1 MiB (1048576 bytes); of 140000 (1120000
 * bytes, above 1 MiB), one chunk; of 2^23 (64 MiB): with 3 columns 192 MiB, within the 256
 * MiB, one chunk (67108864 bytes), with 5 columns 320 MiB, the library's 1 MiB */
static void test_chunk_cache(void)
{
    char path[128];
    snprintf(path, sizeof path, "/tmp/slewlife_test_measured_child_%ld.h5", (long)getpid());
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    CHECK(f >= 0);
    CHECK(cache_of(f, "contiguous", 0, 0, 5) == 0.0);
    CHECK(cache_of(f, "chunked", 1000, 0, 5) == 0.0);
    CHECK(cache_of(f, "deflated", 1000, 1, 5) == 1048576.0);
    CHECK(cache_of(f, "deflated_large", 140000, 1, 5) == 1120000.0);
    CHECK(cache_of(f, "deflated_64MiB_3", 8388608, 1, 3) == 67108864.0);
    CHECK(cache_of(f, "deflated_64MiB_5", 8388608, 1, 5) == 1048576.0);
    H5Fclose(f);
    unlink(path);
}

int main(void)
{
    static unsigned char b[1 << 16];
    size_t n;
    const unsigned char ok32[5] = {0, 1, 1, 1, 1};
    /* the open's answer */
    n = opened(b, SL_OK, 100, ok32, NULL);
    b[0] ^= 1; /* its magic */
    refused("a wrong magic", b, n, 0);
    n = opened(b, SL_OK, 100, ok32, NULL);
    ((msg_t *)b)->kind = MSG_BLOCK;
    refused("a block for the open's answer", b, n, 0);
    const unsigned char bad32[5] = {0, 1, 7, 1, 1};
    refused("a float32 flag that is neither 0 nor 1", b, opened(b, SL_OK, 100, bad32, NULL), 0);
    n = opened(b, SL_EINVAL, 0, NULL, NULL);
    ((msg_t *)b)->text = 5;
    memcpy(b + n, "ab\0cd", 5); /* a NUL inside */
    refused("a diagnostic with a NUL inside", b, n + 5, 0);
    n = opened(b, 99, 0, NULL, NULL);
    ((msg_t *)b)->text = 2;
    memcpy(b + n, "ab", 2);
    refused("a diagnostic of no status", b, n + 2, 0);
    n = opened(b, SL_EINVAL, 0, NULL, NULL);
    ((msg_t *)b)->text = SL_DIAG_TEXT;
    refused("a diagnostic longer than a diagnostic", b, n, 0);
    /* a unit the child took and this process does not: "furlong" is no unit of time */
    {
        source_t src;
        sl_measured_t m, mw;
        sl_diag_t d;
        fake_source(&src, &m, &mw, b, opened(b, SL_OK, 100, ok32, "furlong"));
        CHECK(child_opened(&src, 1, &d) == SL_EINVAL);
        CHECK_CONTAINS(d.message, "(its answer makes no sense)");
        sl_measured_hdf5_close(&src);
    }
    /* the blocks: a slot beyond the three, rows other than those asked for, a range not asked for */
    msg_t blk = {.magic = MSG_MAGIC, .kind = MSG_BLOCK, .epoch = 1, .slot = 3, .start = 0, .count = 100};
    n = opened(b, SL_OK, 100, ok32, NULL);
    memcpy(b + n, &blk, sizeof blk);
    refused("a block in slot 3", b, n + sizeof blk, 1);
    blk.slot = 0;
    blk.start = 5;
    memcpy(b + n, &blk, sizeof blk);
    refused("a block of other rows", b, n + sizeof blk, 1);
    blk.start = 0;
    blk.count = 99;
    memcpy(b + n, &blk, sizeof blk);
    refused("a block of fewer rows", b, n + sizeof blk, 1);
    blk.count = 100;
    blk.epoch = 2;
    memcpy(b + n, &blk, sizeof blk);
    refused("a block of a range never asked for", b, n + sizeof blk, 1);
    /* a good block is taken: its rows in slot 0 */
    {
        source_t src;
        sl_measured_t m, mw;
        sl_diag_t d;
        blk.epoch = 1;
        memcpy(b + n, &blk, sizeof blk);
        fake_source(&src, &m, &mw, b, n + sizeof blk);
        CHECK(child_opened(&src, 0, &d) == SL_OK && src.h5_n == 100);
        CHECK(src.f32[0] == 0 && src.f32[1] == 1);
        src.h5_pos = 0;
        CHECK(sl_measured_hdf5_read(&src, &d) == SL_OK && src.n == 100 && src.buf == src.h5->slots);
        sl_measured_hdf5_close(&src);
    }
    /* a diagnostic of the child: passed on word for word, its status and line */
    {
        source_t src;
        sl_measured_t m, mw;
        sl_diag_t d;
        const char *text = "no dataset 'M' (the column of M) in the file";
        n = opened(b, SL_EINVAL, 0, NULL, NULL);
        ((msg_t *)b)->text = strlen(text);
        memcpy(b + n, text, strlen(text));
        fake_source(&src, &m, &mw, b, n + strlen(text));
        CHECK(child_opened(&src, 0, &d) == SL_EINVAL);
        CHECK(strcmp(d.message, text) == 0 && strcmp(d.file, "fake.h5") == 0);
        sl_measured_hdf5_close(&src);
    }
    /* no answer: the fake sends nothing within the timeout */
    {
        source_t src;
        sl_measured_t m, mw;
        sl_diag_t d;
        sl_measured_hdf5_set_timeout(200);
        fake_source(&src, &m, &mw, b, 0);
        CHECK(child_opened(&src, 0, &d) == SL_EINVAL);
        CHECK_CONTAINS(d.message, "a damaged HDF5 file: the HDF5 library gave no answer in 0.2 s reading its metadata");
        sl_measured_hdf5_close(&src);
        sl_measured_hdf5_set_timeout(0);
    }
    CHECK(no_children());
    test_chunk_cache();
    return check_report("test_measured_child");
}
