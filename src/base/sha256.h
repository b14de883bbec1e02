/* SPDX-License-Identifier: Apache-2.0 */
/* sha256.h — SHA-256 (FIPS 180-4) of a byte buffer, for the input fingerprint in reports. */
#ifndef SL_SHA256_H
#define SL_SHA256_H

#include <stddef.h>

#include "status.h"

/* Digest of len bytes at data into out[32]. */
void sl_sha256(const void *data, size_t len, unsigned char out[32]);

/* A digest fed piece by piece: new (NULL when out of memory), update any number of times,
 * finish (writes the digest and frees it; NULL is a no-op that writes zeros). */
typedef struct sl_sha256 sl_sha256_t;
sl_sha256_t *sl_sha256_new(void);
void sl_sha256_update(sl_sha256_t *h, const void *data, size_t len);
void sl_sha256_finish(sl_sha256_t *h, unsigned char out[32]);

/* The digest of a file's bytes, read in pieces: a regular file only (a FIFO, a device or a
 * folder is refused: a file is named, never a stream); SL_EIO, SL_EINVAL, SL_ENOMEM with diag. */
int sl_sha256_file(const char *path, unsigned char out[32], sl_diag_t *diag);

/* The same, of a file of at most max bytes: a longer one (its size, or what it turns out to
 * hold) is refused, SL_EINVAL, "larger than what" (a duty cycle's limit for a case a state
 * names: a sparse 50 GB file was hashed without end). */
int sl_sha256_file_max(const char *path, unsigned long long max, const char *what, unsigned char out[32],
                       sl_diag_t *diag);

/* Lower-case hex of a digest into hex[65] (NUL-terminated). */
void sl_sha256_hex(const unsigned char digest[32], char hex[65]);

#endif
