/* SPDX-License-Identifier: Apache-2.0 */
/* sha256.c — SHA-256 (FIPS 180-4) through GLib's GChecksum (GLib is already linked through
 * pango), for the input fingerprint in reports and results. */
#include "sha256.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <glib.h>

struct sl_sha256 {
    GChecksum *c;
};

sl_sha256_t *sl_sha256_new(void)
{
    sl_sha256_t *h = g_try_new0(sl_sha256_t, 1);
    if (h && !(h->c = g_checksum_new(G_CHECKSUM_SHA256))) {
        g_free(h);
        h = NULL;
    }
    return h;
}

void sl_sha256_update(sl_sha256_t *h, const void *data, size_t len)
{
    const unsigned char *p = data;
    while (h && len > 0) { /* g_checksum_update takes a gssize */
        size_t piece = len > (size_t)G_MAXSSIZE ? (size_t)G_MAXSSIZE : len;
        g_checksum_update(h->c, p, (gssize)piece);
        p += piece;
        len -= piece;
    }
}

void sl_sha256_finish(sl_sha256_t *h, unsigned char out[32])
{
    memset(out, 0, 32);
    if (!h)
        return;
    gsize n = 32;
    g_checksum_get_digest(h->c, out, &n);
    g_checksum_free(h->c);
    g_free(h);
}

void sl_sha256(const void *data, size_t len, unsigned char out[32])
{
    sl_sha256_t *h = sl_sha256_new();
    sl_sha256_update(h, data, len);
    sl_sha256_finish(h, out);
}

int sl_sha256_file(const char *path, unsigned char out[32], sl_diag_t *diag)
{
    return sl_sha256_file_max(path, ~0ULL, NULL, out, diag);
}

int sl_sha256_file_max(const char *path, unsigned long long max, const char *what, unsigned char out[32],
                       sl_diag_t *diag)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC); /* a FIFO must not block the open */
    if (fd < 0)
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot open: %s", strerror(errno));
    struct stat sb;
    if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
        close(fd);
        return sl_diag_set(diag, SL_EINVAL, path, 0, "not a regular file (a FIFO, a device or a folder): its "
                           "SHA-256 is refused");
    }
    if ((unsigned long long)sb.st_size > max) {
        close(fd);
        return sl_diag_set(diag, SL_EINVAL, path, 0, "file is larger than %s (%llu bytes)", what, max);
    }
    enum { PIECE = 1 << 20 };
    unsigned long long total = 0;
    sl_sha256_t *h = sl_sha256_new();
    unsigned char *buf = malloc(PIECE);
    int st = h && buf ? SL_OK : sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    for (ssize_t got; st == SL_OK && (got = read(fd, buf, PIECE)) != 0;) {
        if (got < 0 && errno == EINTR)
            continue;
        if (got < 0)
            st = sl_diag_set(diag, SL_EIO, path, 0, "read error: %s", strerror(errno));
        else if ((total += (unsigned long long)got) > max) /* it grew past the limit while read */
            st = sl_diag_set(diag, SL_EINVAL, path, 0, "file is larger than %s (%llu bytes)", what, max);
        else
            sl_sha256_update(h, buf, (size_t)got);
    }
    close(fd);
    free(buf);
    sl_sha256_finish(h, out);
    return st;
}

void sl_sha256_hex(const unsigned char digest[32], char hex[65])
{
    for (int k = 0; k < 32; k++)
        snprintf(hex + 2 * k, 3, "%02x", digest[k]);
}
