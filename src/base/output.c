/* SPDX-License-Identifier: Apache-2.0 */
/* output.c — sets of output files published together (output.h).
 *
 * A temporary file lives in the folder of its final path (POSIX rename is atomic within a
 * file system) under a short hidden name, so a final name of 255 bytes still leaves room.
 * Invariants: a temporary path is in the signal registry from mkstemp until it is renamed or
 * removed; the registry changes only with the cleanup signals blocked, so the handler never
 * sees it half-updated.
 */
#define _XOPEN_SOURCE 700 /* realpath */
#include "output.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

enum { OUT_OPEN, OUT_COMMITTED, OUT_PUBLISHED, OUT_ABORTED };

typedef struct {
    char *given;      /* the path as the caller gave it */
    char *final;      /* the file to replace: the target of a symbolic link */
    char *key;        /* canonical path, to find two outputs that are one file */
    char *temp;       /* temporary file, NULL when written in place */
    int state;
} entry_t;

typedef struct {
    dev_t dev;
    ino_t ino;
    char *path;
} input_t;

struct sl_outset {
    entry_t *entry;
    size_t n, cap;
    input_t *input;
    size_t n_inputs, cap_inputs;
    char **cleaned;   /* the folders whose stale temporaries were removed (stale_clean) */
    size_t n_cleaned, cap_cleaned;
};

/* ---- the temporary files a signal handler removes ------------------------------------- */

static const int cleanup_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};
static char *volatile *registry;      /* temporary paths, NULL for free slots */
static volatile size_t registry_size;

static void block_signals(sigset_t *old)
{
    sigset_t set;
    sigemptyset(&set);
    for (size_t k = 0; k < sizeof cleanup_signals / sizeof cleanup_signals[0]; k++)
        sigaddset(&set, cleanup_signals[k]);
    sigprocmask(SIG_BLOCK, &set, old);
}

static int registry_add(char *temp)
{
    sigset_t old;
    block_signals(&old);
    int st = SL_OK;
    size_t k = 0;
    while (k < registry_size && registry[k])
        k++;
    if (k == registry_size) {
        size_t cap = registry_size ? 2 * registry_size : 16;
        char *volatile *r = realloc((void *)registry, cap * sizeof *r);
        if (r) {
            for (size_t j = registry_size; j < cap; j++)
                r[j] = NULL;
            registry = r;
            registry_size = cap;
        } else {
            st = SL_ENOMEM;
        }
    }
    if (st == SL_OK)
        registry[k] = temp;
    sigprocmask(SIG_SETMASK, &old, NULL);
    return st;
}

static void registry_remove(const char *temp)
{
    sigset_t old;
    block_signals(&old);
    for (size_t k = 0; k < registry_size; k++)
        if (registry[k] == temp)
            registry[k] = NULL;
    if (registry) {
        size_t used = 0;
        for (size_t k = 0; k < registry_size; k++)
            used += registry[k] != NULL;
        if (used == 0) { /* nothing left: give the memory back (leak checkers see none) */
            free((void *)registry);
            registry = NULL;
            registry_size = 0;
        }
    }
    sigprocmask(SIG_SETMASK, &old, NULL);
}

static void on_signal(int sig)
{
    for (size_t k = 0; k < registry_size; k++) /* unlink is async-signal-safe */
        if (registry[k])
            unlink(registry[k]);
    signal(sig, SIG_DFL);
    raise(sig);
}

void sl_output_cleanup_on_signals(void)
{
    for (size_t k = 0; k < sizeof cleanup_signals / sizeof cleanup_signals[0]; k++) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        for (size_t j = 0; j < sizeof cleanup_signals / sizeof cleanup_signals[0]; j++)
            sigaddset(&sa.sa_mask, cleanup_signals[j]);
        struct sigaction was;
        if (sigaction(cleanup_signals[k], NULL, &was) == 0 && was.sa_handler == SIG_IGN)
            continue; /* a signal the caller ignores stays ignored (nohup) */
        sigaction(cleanup_signals[k], &sa, NULL);
    }
}

/* ---- the set ---------------------------------------------------------------------------- */

/* room for one more element in an array of n (doubling its capacity when full) */
static int grow(void **array, size_t *cap, size_t n, size_t size)
{
    if (n < *cap)
        return SL_OK;
    size_t more = *cap ? 2 * *cap : 8;
    void *p = more <= (size_t)-1 / size ? realloc(*array, more * size) : NULL;
    if (!p)
        return SL_ENOMEM;
    *array = p;
    *cap = more;
    return SL_OK;
}

/* the run's start: temporaries modified before it (less a margin) are stale */
static time_t run_start;

sl_outset_t *sl_outset_new(sl_diag_t *diag)
{
    if (run_start == 0)
        run_start = time(NULL);
    sl_outset_t *set = calloc(1, sizeof *set);
    if (!set)
        sl_diag_set(diag, SL_ENOMEM, NULL, 0, "out of memory for the list of outputs");
    return set;
}

static void drop_temp(entry_t *e)
{
    if (e->temp) {
        unlink(e->temp);
        registry_remove(e->temp);
        free(e->temp);
        e->temp = NULL;
    }
}

void sl_outset_free(sl_outset_t *set)
{
    if (!set)
        return;
    for (size_t k = 0; k < set->n; k++) {
        entry_t *e = &set->entry[k];
        if (e->state != OUT_PUBLISHED)
            drop_temp(e);
        free(e->given);
        free(e->final);
        free(e->key);
        free(e->temp);
    }
    for (size_t k = 0; k < set->n_inputs; k++)
        free(set->input[k].path);
    for (size_t k = 0; k < set->n_cleaned; k++)
        free(set->cleaned[k]);
    free(set->cleaned);
    free(set->entry);
    free(set->input);
    free(set);
}

int sl_outset_protect(sl_outset_t *set, const char *input, sl_diag_t *diag)
{
    struct stat st;
    if (!input || stat(input, &st) != 0)
        return SL_OK;
    if (grow((void **)&set->input, &set->cap_inputs, set->n_inputs, sizeof *set->input) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, input, 0, "out of memory for the list of inputs");
    char *copy = strdup(input);
    if (!copy)
        return sl_diag_set(diag, SL_ENOMEM, input, 0, "out of memory for the list of inputs");
    set->input[set->n_inputs++] = (input_t){st.st_dev, st.st_ino, copy};
    return SL_OK;
}

size_t sl_outset_count(const sl_outset_t *set) { return set ? set->n : 0; }

const char *sl_outset_path(const sl_outset_t *set, size_t k) { return set->entry[k].given; }

int sl_outset_list_last(sl_outset_t *set, const char *path, sl_diag_t *diag)
{
    size_t k = 0;
    while (k < set->n && !(set->entry[k].state == OUT_COMMITTED && strcmp(set->entry[k].given, path) == 0))
        k++;
    if (k == set->n)
        return sl_diag_set(diag, SL_EINTERNAL, path, 0, "internal error: no committed output of the set to list last");
    for (size_t i = k + 1; i < set->n; i++) /* an open output's slot would move under it */
        if (set->entry[i].state == OUT_OPEN)
            return sl_diag_set(diag, SL_EINTERNAL, path, 0, "internal error: an output is still open when one "
                               "before it is listed last");
    entry_t e = set->entry[k];
    memmove(&set->entry[k], &set->entry[k + 1], (set->n - k - 1) * sizeof e);
    set->entry[set->n - 1] = e;
    return SL_OK;
}

int sl_outset_publish(sl_outset_t *set, sl_diag_t *diag)
{
    for (size_t k = 0; k < set->n; k++)
        if (set->entry[k].state == OUT_OPEN)
            return sl_diag_set(diag, SL_EINTERNAL, set->entry[k].given, 0,
                               "internal error: output still open when the set is published");
    for (size_t k = 0; k < set->n; k++) {
        entry_t *e = &set->entry[k];
        if (e->state != OUT_COMMITTED)
            continue;
        if (e->temp && rename(e->temp, e->final) != 0) {
            int err = errno;
            return sl_diag_set(diag, SL_EIO, e->given, 0, "cannot write output: %s", strerror(err));
        }
        if (e->temp)
            registry_remove(e->temp);
        e->state = OUT_PUBLISHED;
    }
    return SL_OK;
}

/* ---- one output ------------------------------------------------------------------------- */

/* dir of path ("." when it has none) and its last component, malloc'ed */
static int split_path(const char *path, char **dir, const char **base)
{
    const char *slash = strrchr(path, '/');
    *base = slash ? slash + 1 : path;
    if (!slash)
        *dir = strdup(".");
    else if (slash == path)
        *dir = strdup("/");
    else
        *dir = strndup(path, (size_t)(slash - path));
    return *dir ? SL_OK : SL_ENOMEM;
}

/* mkdir -p: every missing folder of path, 0 on success */
static int make_folders(char *path)
{
    for (char *p = path + 1; *p; p++)
        if (*p == '/') {
            *p = '\0';
            int bad = mkdir(path, 0777) != 0 && errno != EEXIST;
            *p = '/';
            if (bad)
                return -1;
        }
    return mkdir(path, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

/* The file an output replaces, whether it is written in place, and its canonical name. */
static int resolve(entry_t *e, const sl_outset_t *set, int *in_place, sl_diag_t *diag)
{
    const char *path = e->given;
    struct stat ls, st;
    *in_place = 0;
    if (strcmp(path, "-") == 0) { /* standard output: in place, and only once a set */
        *in_place = 1;
        e->final = strdup(path);
        e->key = strdup(path);
        return e->final && e->key ? SL_OK : sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    }
    int followed = stat(path, &st) == 0;
    if (followed && (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))) {
        e->final = strdup(path); /* a device or FIFO, also behind links (/dev/stdout): in place */
    } else if (lstat(path, &ls) == 0 && S_ISLNK(ls.st_mode)) {
        e->final = followed ? realpath(path, NULL) : NULL;
        if (!e->final)
            return sl_diag_set(diag, SL_EIO, path, 0, "cannot write output: it is a symbolic link to a file "
                               "that cannot be reached (%s)", strerror(followed ? errno : ENOENT));
    } else {
        e->final = strdup(path);
        if (!e->final)
            return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    }
    if (stat(e->final, &st) == 0) {
        for (size_t k = 0; k < set->n_inputs; k++)
            if (set->input[k].dev == st.st_dev && set->input[k].ino == st.st_ino)
                return sl_diag_set(diag, SL_EUSAGE, path, 0, "output would overwrite the input %s; choose "
                                   "another output path", set->input[k].path);
        if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
            *in_place = 1;
        else if (!S_ISREG(st.st_mode))
            return sl_diag_set(diag, SL_EIO, path, 0, "cannot write output: it exists and is %s, not a regular "
                               "file, a character device or a FIFO", S_ISDIR(st.st_mode) ? "a folder" : "a special file");
        if (*in_place) { /* two outputs to one device are fine (both to /dev/null) */
            e->key = NULL;
            return SL_OK;
        }
        e->key = realpath(e->final, NULL);
        if (!e->key)
            return sl_diag_set(diag, SL_EIO, path, 0, "cannot write output: %s", strerror(errno));
        return SL_OK;
    } else if (errno != ENOENT) {
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot write output: %s", strerror(errno));
    }
    char *dir;
    const char *base;
    if (split_path(e->final, &dir, &base) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    char *real_dir = realpath(dir, NULL);
    if (!real_dir && errno == ENOENT && make_folders(dir) == 0) /* a missing folder is created */
        real_dir = realpath(dir, NULL);
    int err = errno;
    free(dir);
    if (!real_dir)
        return sl_diag_set(diag, SL_EIO, path, 0, "cannot create output: its folder: %s", strerror(err));
    size_t n = strlen(real_dir) + strlen(base) + 2;
    e->key = malloc(n);
    if (e->key)
        snprintf(e->key, n, "%s/%s", real_dir, base);
    free(real_dir);
    return e->key ? SL_OK : sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
}

/* name is one of our temporaries: ".slewlife-" and the six letters or digits mkstemp puts in */
static int temp_name(const char *name)
{
    static const char prefix[] = ".slewlife-";
    if (strncmp(name, prefix, sizeof prefix - 1) != 0 || strlen(name) != sizeof prefix - 1 + 6)
        return 0;
    for (const char *c = name + sizeof prefix - 1; *c; c++)
        if (!((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9')))
            return 0;
    return 1;
}

/* Remove the stale temporaries of the folder dir: files of our name pattern (temp_name), regular
 * (never a link), with one name, owned by us, and last modified more than SL_OUTPUT_STALE_MARGIN
 * seconds before this run began: left by a run that was killed (SIGKILL, a power cut) before it
 * could remove them.  A run still writing touches its temporary as it writes, so it is never
 * that old; nothing else of the folder, and no other folder, is looked at. */
#define SL_OUTPUT_STALE_MARGIN 60
static int stale_clean(sl_outset_t *set, const char *dir)
{
    for (size_t k = 0; k < set->n_cleaned; k++)
        if (strcmp(set->cleaned[k], dir) == 0)
            return SL_OK; /* once a folder a set */
    if (grow((void **)&set->cleaned, &set->cap_cleaned, set->n_cleaned, sizeof *set->cleaned) != SL_OK)
        return SL_ENOMEM;
    char *copy = strdup(dir);
    if (!copy)
        return SL_ENOMEM;
    set->cleaned[set->n_cleaned++] = copy;
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
    if (!d) { /* an unreadable folder: nothing to clean that we could see; the temporary's own creation reports it */
        if (fd >= 0)
            close(fd);
        return SL_OK;
    }
    time_t cutoff = run_start - SL_OUTPUT_STALE_MARGIN;
    uid_t me = geteuid();
    for (struct dirent *de; (de = readdir(d)) != NULL;) {
        struct stat sb;
        if (!temp_name(de->d_name) || fstatat(fd, de->d_name, &sb, AT_SYMLINK_NOFOLLOW) != 0)
            continue;
        if (S_ISREG(sb.st_mode) && sb.st_nlink == 1 && sb.st_uid == me && sb.st_mtime < cutoff)
            unlinkat(fd, de->d_name, 0);
    }
    closedir(d);
    return SL_OK;
}

/* a temporary file beside e->final, registered for the signal handler; the folder's stale
 * temporaries removed first */
static int create_temp(sl_outset_t *set, entry_t *e, FILE **fp, sl_diag_t *diag)
{
    char *dir;
    const char *base;
    if (split_path(e->final, &dir, &base) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, e->given, 0, "out of memory");
    if (stale_clean(set, dir) != SL_OK) {
        free(dir);
        return sl_diag_set(diag, SL_ENOMEM, e->given, 0, "out of memory");
    }
    size_t n = strlen(dir) + sizeof "/.slewlife-XXXXXX";
    e->temp = malloc(n);
    if (e->temp)
        snprintf(e->temp, n, "%s/.slewlife-XXXXXX", dir);
    free(dir);
    if (!e->temp || registry_add(e->temp) != SL_OK) {
        free(e->temp);
        e->temp = NULL;
        return sl_diag_set(diag, SL_ENOMEM, e->given, 0, "out of memory");
    }
    sigset_t old;
    block_signals(&old); /* the name mkstemp fills in is seen whole by the handler */
    int fd = mkstemp(e->temp);
    sigprocmask(SIG_SETMASK, &old, NULL);
    if (fd < 0) {
        int err = errno;
        registry_remove(e->temp);
        free(e->temp);
        e->temp = NULL;
        return sl_diag_set(diag, SL_EIO, e->given, 0, "cannot create output: %s", strerror(err));
    }
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    *fp = fdopen(fd, "wb");
    if (!*fp) {
        int err = errno;
        close(fd);
        drop_temp(e);
        return sl_diag_set(diag, SL_EIO, e->given, 0, "cannot open output: %s", strerror(err));
    }
    return SL_OK;
}

/* an existing character device or FIFO, opened where it is; a FIFO nobody reads is refused */
static int open_in_place(entry_t *e, FILE **fp, sl_diag_t *diag)
{
    int fd = strcmp(e->final, "-") == 0 ? dup(STDOUT_FILENO) : open(e->final, O_WRONLY | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        int err = errno;
        return sl_diag_set(diag, SL_EIO, e->given, 0, "cannot write output: %s", err == ENXIO
                           ? "it is a FIFO that no process reads" : strerror(err));
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags >= 0)
        fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    *fp = fdopen(fd, "wb");
    if (!*fp) {
        int err = errno;
        close(fd);
        return sl_diag_set(diag, SL_EIO, e->given, 0, "cannot open output: %s", strerror(err));
    }
    return SL_OK;
}

int sl_output_open(sl_output_t *out, sl_outset_t *set, const char *path, sl_diag_t *diag)
{
    memset(out, 0, sizeof *out);
    if (strlen(path) >= SL_PATH_MAX)
        return sl_diag_set(diag, SL_EUSAGE, NULL, 0, "output path of %zu bytes: the limit is %d", strlen(path),
                           SL_PATH_MAX - 1);
    if (grow((void **)&set->entry, &set->cap, set->n, sizeof *set->entry) != SL_OK)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    entry_t *e = &set->entry[set->n];
    memset(e, 0, sizeof *e);
    e->state = OUT_ABORTED;
    e->given = strdup(path);
    set->n++; /* from here the entry is the set's: sl_outset_free releases it */
    if (!e->given)
        return sl_diag_set(diag, SL_ENOMEM, path, 0, "out of memory");
    int in_place;
    int st = resolve(e, set, &in_place, diag);
    for (size_t k = 0; st == SL_OK && k + 1 < set->n; k++)
        if (e->key && set->entry[k].key && strcmp(set->entry[k].key, e->key) == 0)
            st = sl_diag_set(diag, SL_EUSAGE, path, 0, "two outputs of one run would be the same file (also "
                             "written as %s); choose other output paths", set->entry[k].given);
    if (st == SL_OK)
        st = in_place ? open_in_place(e, &out->fp, diag) : create_temp(set, e, &out->fp, diag);
    if (st != SL_OK)
        return st;
    e->state = OUT_OPEN;
    out->set = set;
    out->slot = set->n - 1;
    return SL_OK;
}

int sl_output_commit(sl_output_t *out, sl_diag_t *diag)
{
    entry_t *e = &out->set->entry[out->slot];
    errno = 0;
    int bad = ferror(out->fp);
    int err = errno;
    if (fflush(out->fp) != 0) { bad = 1; err = errno; }
    if (e->temp && fsync(fileno(out->fp)) != 0 && errno != EINVAL) { bad = 1; err = errno; }
    if (fclose(out->fp) != 0) { bad = 1; err = errno; }
    out->fp = NULL;
    if (bad) {
        drop_temp(e);
        e->state = OUT_ABORTED;
        return sl_diag_set(diag, SL_EIO, e->given, 0, "cannot write output: %s",
                           err ? strerror(err) : "write error");
    }
    e->state = OUT_COMMITTED;
    return SL_OK;
}

void sl_output_abort(sl_output_t *out)
{
    if (!out->set)
        return;
    entry_t *e = &out->set->entry[out->slot];
    if (out->fp)
        fclose(out->fp);
    out->fp = NULL;
    drop_temp(e);
    e->state = OUT_ABORTED;
    out->set = NULL;
}

/* ---- names in outputs ------------------------------------------------------------------ */

/* length of the well-formed UTF-8 sequence at s (RFC 3629), 0 when it is not one */
static size_t utf8_sequence(const unsigned char *s)
{
    if (s[0] < 0x80)
        return 1;
    size_t n = s[0] >= 0xC2 && s[0] <= 0xDF ? 2 : s[0] >= 0xE0 && s[0] <= 0xEF ? 3 : s[0] >= 0xF0 && s[0] <= 0xF4 ? 4 : 0;
    if (n == 0)
        return 0;
    unsigned lo = 0x80, hi = 0xBF; /* no overlongs, no surrogates, nothing above U+10FFFF */
    if (s[0] == 0xE0) lo = 0xA0;
    if (s[0] == 0xED) hi = 0x9F;
    if (s[0] == 0xF0) lo = 0x90;
    if (s[0] == 0xF4) hi = 0x8F;
    if (s[1] < lo || s[1] > hi)
        return 0;
    for (size_t k = 2; k < n; k++)
        if (s[k] < 0x80 || s[k] > 0xBF)
            return 0;
    return n;
}

char *sl_output_utf8(char *dst, size_t size, const char *src)
{
    static const char replacement[] = "\xEF\xBF\xBD"; /* U+FFFD */
    const unsigned char *s = (const unsigned char *)src;
    size_t used = 0;
    if (size == 0)
        return dst;
    while (*s) {
        size_t n = utf8_sequence(s);
        const char *piece = n ? (const char *)s : replacement;
        size_t len = n ? n : 3;
        if (used + len >= size)
            break;
        memcpy(dst + used, piece, len);
        used += len;
        s += n ? n : 1;
    }
    dst[used] = '\0';
    return dst;
}
