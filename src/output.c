/* output.c — write-to-temporary-then-rename output files (POSIX rename is atomic within a
 * file system, which is why the temporary file lives in the final folder). */
#include "output.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int sl_output_same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    if (stat(a, &sa) != 0 || stat(b, &sb) != 0)
        return 0;
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

int sl_output_open(sl_output_t *out, const char *path, const char *const *inputs, size_t n_inputs,
                   sl_diag_t *diag)
{
    memset(out, 0, sizeof *out);
    for (size_t i = 0; i < n_inputs; i++)
        if (inputs[i] && sl_output_same_file(path, inputs[i]))
            return sl_diag_set(diag, SL_EUSAGE, path, 0,
                               "output would overwrite the input %s; choose another output path", inputs[i]);
    if (strlen(path) + 16 >= sizeof out->path)
        return sl_diag_set(diag, SL_EUSAGE, path, 0, "output path too long");
    snprintf(out->path, sizeof out->path, "%s", path);
    snprintf(out->temp, sizeof out->temp, "%s.tmpXXXXXX", path);
    int fd = mkstemp(out->temp);
    if (fd < 0) {
        int e = errno;
        out->temp[0] = '\0';
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot create output: %s", strerror(e));
    }
    fchmod(fd, 0644);
    out->fp = fdopen(fd, "wb");
    if (!out->fp) {
        close(fd);
        unlink(out->temp);
        out->temp[0] = '\0';
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot open output: %s", strerror(errno));
    }
    return SL_OK;
}

int sl_output_commit(sl_output_t *out, sl_diag_t *diag)
{
    int bad = ferror(out->fp);
    bad |= fflush(out->fp) != 0;
    bad |= fsync(fileno(out->fp)) != 0 && errno != EINVAL;
    bad |= fclose(out->fp) != 0;
    out->fp = NULL;
    if (bad || rename(out->temp, out->path) != 0) {
        int e = errno;
        unlink(out->temp);
        out->temp[0] = '\0';
        return sl_diag_set(diag, SL_EIO, out->path, 0, "cannot write output: %s", strerror(e));
    }
    out->temp[0] = '\0';
    return SL_OK;
}

void sl_output_abort(sl_output_t *out)
{
    if (out->fp)
        fclose(out->fp);
    out->fp = NULL;
    if (out->temp[0])
        unlink(out->temp);
    out->temp[0] = '\0';
}
