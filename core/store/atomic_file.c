/* atomic_file.c — files that appear whole or not at all (atomic_file.h). */
#define _POSIX_C_SOURCE 200809L
#include "atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define TEMPORARY_AGE 3600 /* seconds: then a leftover's writer is surely gone */

int bg_atomic_temporary_name(const char *path, char *tmp, size_t len)
{
    char host[256] = "";
    if (gethostname(host, sizeof host - 1) != 0)
        host[0] = '\0';
    int n = snprintf(tmp, len, "%s" BG_TEMPORARY "%s-%ld", path, host, (long)getpid());
    return n < 0 || (size_t)n >= len ? -1 : 0;
}

/* Whether process pid has ended. A killed process that nobody reaps (its
 * parent died too, and PID 1 of a container may never wait) lingers as a
 * zombie that kill(pid, 0) still finds, so Linux's /proc tells its state. */
static int process_gone(pid_t pid)
{
    if (kill(pid, 0) != 0)
        return errno == ESRCH;
    char path[64], line[512];
    snprintf(path, sizeof path, "/proc/%ld/stat", (long)pid);
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;  /* no /proc: trust kill() */
    size_t n = fread(line, 1, sizeof line - 1, f);
    fclose(f);
    line[n] = '\0';
    const char *paren = strrchr(line, ')');  /* the name may hold spaces and ')' */
    return paren && paren[1] == ' ' && (paren[2] == 'Z' || paren[2] == 'X');
}

int bg_atomic_writer_gone(const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return 0;  /* renamed by its writer meanwhile */
    if (difftime(time(NULL), st.st_mtime) >= TEMPORARY_AGE)
        return 1;
    char host[256] = "";
    const char *base = strrchr(path, '/');
    const char *who = strstr(base ? base + 1 : path, BG_TEMPORARY);  /* the file's own name */
    if (!who)
        return 0;
    who += strlen(BG_TEMPORARY);
    const char *dash = strrchr(who, '-');
    if (!dash || gethostname(host, sizeof host - 1) != 0
        || strlen(host) != (size_t)(dash - who) || strncmp(host, who, strlen(host)) != 0)
        return 0;  /* another host's, or not ours to judge */
    char *end;
    long pid = strtol(dash + 1, &end, 10);
    if (*end || pid <= 0)
        return 0;
    return process_gone((pid_t)pid);
}

const char *bg_atomic_why(int err)
{
    return err == ELOOP ? "it is a symbolic link, and bagnold writes through none"
           : err == EEXIST ? "it is not a regular file (a FIFO, a device, a folder), which "
                             "bagnold replaces with none: remove it"
                           : strerror(err);
}

static int sync_path(const char *path, int directory)
{
    int fd = open(path, directory ? O_RDONLY : O_RDWR);
    if (fd < 0)
        return -1;
    int r = fsync(fd);
    close(fd);
    return r;
}

/* A new file at tmp, never an old one nor whatever a link there points
 * at: the directory may be someone else's, and a link planted under our
 * temporary name would have us overwrite its target. A leftover of that
 * name (a link, or a file of a process that had our pid) is removed, which
 * touches only the directory entry, and the creation tried once more. */
static int create_new(const char *tmp)
{
    const int flags = O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC;
    int fd = open(tmp, flags, 0666);
    if (fd < 0 && errno == EEXIST && unlink(tmp) == 0)
        fd = open(tmp, flags, 0666);
    return fd;
}

static int write_whole(const char *tmp, const void *buf, size_t n)
{
    int fd = create_new(tmp);
    if (fd < 0)
        return -1;
    for (const char *p = buf; n > 0;) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0) {
            int e = w < 0 ? errno : ENOSPC;
            close(fd);
            return errno = e, -1;
        }
        p += w;
        n -= (size_t)w;
    }
    if (fsync(fd) != 0) {
        int e = errno;
        close(fd);
        return errno = e, -1;
    }
    return close(fd);
}

int bg_atomic_write(const char *path, const void *data, size_t n)
{
    char tmp[4200];
    struct stat st;
    if (lstat(path, &st) == 0 && !S_ISREG(st.st_mode))
        return errno = S_ISLNK(st.st_mode) ? ELOOP : EEXIST, -1;  /* never replace a link */
    if (bg_atomic_temporary_name(path, tmp, sizeof tmp) != 0)
        return errno = ENAMETOOLONG, -1;
    if (write_whole(tmp, data, n) != 0 || rename(tmp, path) != 0) {
        int e = errno;
        unlink(tmp);
        return errno = e, -1;
    }
    char *copy = strdup(path);  /* dirname may modify its argument */
    if (copy) {
        sync_path(dirname(copy), 1);  /* the rename itself, on the disk */
        free(copy);
    }
    return 0;
}
