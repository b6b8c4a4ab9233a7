/* lock.c — one writer at a time in a results directory (store.h).
 *
 * A writer holds an advisory lock (flock) on DIR/.lock for as long as its
 * store is open: exclusive for a process that writes alone, shared among
 * the shards and MPI ranks of one job, which write disjoint runs by
 * design. The kernel drops the lock when its holder dies, so a lock left
 * by a killed process is simply taken over; the file itself only says who
 * took it last (host, pid, since), for the message a second writer gets.
 * Forked workers (-j) inherit the open file and with it the lock, and a
 * second store opened on the same directory in one process shares the
 * first's (a count per locked file).
 *
 * Within a shared lock, a writer claims each run it computes: a POSIX
 * record lock (fcntl) on one byte of DIR/.runs.lock, at an offset hashed
 * from the run's name. Those belong to the process (a worker, a rank) and
 * end with it, so a run is computed by one process at a time. */
#define _GNU_SOURCE  /* flock */
#include <bagnold/store.h>

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MAX_HELD 64

/* The locks this process holds: one open file each, shared by count. */
static struct held {
    dev_t dev;
    ino_t ino;
    int fd, count, shared;
} held[MAX_HELD];

static int lock_path(const char *dir, const char *file, char *path, size_t len)
{
    int n = snprintf(path, len, "%s/%s", dir, file);
    return n < 0 || (size_t)n >= len ? -1 : 0;
}

/* Who holds the lock, as its file says (or nothing, if it says nothing). */
static void holder(int fd, char *who, size_t len)
{
    ssize_t n = pread(fd, who, len - 1, 0);
    who[n > 0 ? n : 0] = '\0';
    who[strcspn(who, "\n")] = '\0';
}

static void say_holder(int fd, int shared)
{
    char host[256] = "", since[64] = "", line[400];
    if (gethostname(host, sizeof host - 1) != 0)
        snprintf(host, sizeof host, "?");
    const time_t now = time(NULL);
    struct tm t;
    strftime(since, sizeof since, "%Y-%m-%d %H:%M:%S UTC", gmtime_r(&now, &t));
    int n = snprintf(line, sizeof line, "pid %ld on host %s, since %s%s\n", (long)getpid(), host,
                     since, shared ? " (one of a job's shards or ranks)" : "");
    if (ftruncate(fd, 0) == 0 && n > 0)
        (void)!pwrite(fd, line, (size_t)n, 0);
}

bg_status bg_store_lock(const char *dir, int shared, int *handle, char *msg, size_t len)
{
    char path[4096];
    *handle = -1;
    if (lock_path(dir, ".lock", path, sizeof path) != 0) {
        snprintf(msg, len, "%s: the path is too long", dir);
        return BG_EINVAL;
    }
    int fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    struct stat st;
    if (fd < 0 || fstat(fd, &st) != 0) {
        snprintf(msg, len, "%s: cannot write there (%s)", dir, strerror(errno));
        if (fd >= 0)
            close(fd);
        return BG_EIO;
    }
    for (int k = 0; k < MAX_HELD; k++)
        if (held[k].count > 0 && held[k].dev == st.st_dev && held[k].ino == st.st_ino) {
            close(fd);
            if (held[k].shared != shared) {
                snprintf(msg, len, "%s is open for writing already in this process, %s", dir,
                         held[k].shared ? "shared with other shards" : "alone");
                return BG_EINVAL;
            }
            held[k].count++;
            *handle = k;
            return BG_OK;
        }
    int slot = -1;
    for (int k = 0; k < MAX_HELD && slot < 0; k++)
        if (held[k].count == 0)
            slot = k;
    if (slot < 0) {
        close(fd);
        snprintf(msg, len, "%s: more than %d results directories open for writing", dir,
                 MAX_HELD);
        return BG_EINVAL;
    }
    if (flock(fd, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
        const int e = errno;
        char who[300];
        holder(fd, who, sizeof who);
        close(fd);
        if (e == EWOULDBLOCK)
            snprintf(msg, len, "%s is being written by another bagnold (%s): wait for it to "
                     "end, or write elsewhere%s", dir, who[0] ? who : "who, its lock does not say",
                     shared ? "" : " (shards of one sweep share a directory with --shard)");
        else
            snprintf(msg, len, "%s: cannot lock it (%s)", path, strerror(e));
        return e == EWOULDBLOCK ? BG_EEXIST : BG_EIO;
    }
    say_holder(fd, shared);
    held[slot] = (struct held){st.st_dev, st.st_ino, fd, 1, shared};
    *handle = slot;
    return BG_OK;
}

void bg_store_unlock(int handle)
{
    if (handle < 0 || handle >= MAX_HELD || held[handle].count == 0)
        return;
    if (--held[handle].count == 0)
        close(held[handle].fd);  /* the lock ends with this process's last use */
}

/* FNV-1a, 64 bits: a run's byte in the claims file. */
static off_t claim_offset(const char *name)
{
    uint64_t h = 1469598103934665603u;
    for (const unsigned char *p = (const unsigned char *)name; *p; p++)
        h = (h ^ *p) * 1099511628211u;
    return (off_t)(h >> 24);  /* 40 bits: collisions of a campaign's names are negligible */
}

static int claims_fd = -1;
static char claims_dir[4096];

bg_status bg_store_claim(const char *dir, const char *name, int take, char *msg, size_t len)
{
    char path[4096];
    if (claims_fd >= 0 && strcmp(claims_dir, dir) != 0) {
        close(claims_fd);
        claims_fd = -1;
    }
    if (claims_fd < 0) {
        if (lock_path(dir, ".runs.lock", path, sizeof path) != 0
            || (claims_fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666)) < 0) {
            snprintf(msg, len, "%s: cannot open the runs' lock (%s)", dir, strerror(errno));
            return BG_EIO;
        }
        snprintf(claims_dir, sizeof claims_dir, "%s", dir);
    }
    struct flock l = {.l_type = take ? F_WRLCK : F_UNLCK, .l_whence = SEEK_SET,
                      .l_start = claim_offset(name), .l_len = 1};
    if (fcntl(claims_fd, F_SETLK, &l) == 0)
        return BG_OK;
    if (errno == EACCES || errno == EAGAIN) {
        struct flock who = l;
        who.l_type = F_WRLCK;
        const long pid = fcntl(claims_fd, F_GETLK, &who) == 0 ? (long)who.l_pid : 0;
        snprintf(msg, len, "run %s in %s is being computed by another process (pid %ld): two "
                 "jobs of one sweep at once?", name, dir, pid);
        return BG_EEXIST;
    }
    snprintf(msg, len, "%s: cannot claim run %s (%s)", dir, name, strerror(errno));
    return BG_EIO;
}
