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
 * end with it, so a run is computed by one process at a time.
 *
 * The directory itself is locked too, in the same mode: `rm DIR/.lock`
 * while a sweep writes let a second writer lock a new file of that name
 * beside it, and the directory stays the same object for as long as its
 * writer has it open (short of removing it whole, which no lock stops).
 * The locks are advisory. Where a file system cannot lock a directory,
 * NFS among them, the file's lock is all there is. */
#define _GNU_SOURCE  /* flock */
#include <bagnold/store.h>

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MAX_HELD 64

/* The locks this process holds: one open file each, shared by count. */
static struct held {
    dev_t dev;
    ino_t ino;
    int fd, dir_fd, count, shared;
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

/* DIR/.lock opened to write in place, and only if it is the directory's
 * own: O_NOFOLLOW refuses a symbolic link, and a file with a second name
 * (a hard link planted from elsewhere) is refused too, since truncating
 * and writing it would change that other file (errno EMLINK, and msg). */
static int open_own(const char *path, struct stat *st, char *msg, size_t len)
{
    int fd = open(path, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0666);
    if (fd < 0 || fstat(fd, st) != 0) {
        snprintf(msg, len, "%s: cannot write there (%s)", path,
                 errno == ELOOP ? "it is a symbolic link, and bagnold writes through none"
                                : strerror(errno));
        if (fd >= 0)
            close(fd);
        return -1;
    }
    if (!S_ISREG(st->st_mode) || st->st_nlink != 1) {
        if (S_ISREG(st->st_mode))
            snprintf(msg, len, "%s has %lu names (hard links): bagnold writes in place into "
                     "no file that another name shares; remove it", path,
                     (unsigned long)st->st_nlink);
        else
            snprintf(msg, len, "%s: not a regular file; remove it", path);
        close(fd);
        return errno = EMLINK, -1;
    }
    return fd;
}

/* Whether the pid that the lock file names, if it ran on this host, has
 * ended (1) or still runs (0); -1 where we cannot tell. A lock whose
 * writer has ended is held by a process it left behind: one forked from
 * it inherits the lock whatever O_CLOEXEC says (a sanitizer's tracer, a
 * job's helper), and soon ends too. */
static int holder_gone(const char *who)
{
    char host[256] = "", theirs[256];
    long pid;
    if (sscanf(who, "pid %ld on host %255[^,]", &pid, theirs) != 2 || pid <= 0
        || gethostname(host, sizeof host - 1) != 0 || strcmp(host, theirs) != 0)
        return -1;
    return kill((pid_t)pid, 0) != 0 && errno == ESRCH;
}

/* Seconds a lock whose recorded writer has ended is waited for. */
#define GONE_WAIT 30

/* flock on *fd, then a check that path still names the locked file:
 * a .lock removed (or replaced) between our open and our lock would let
 * a second writer lock a new file of that name beside us. Then the file
 * is opened again, a few times at most. */
static bg_status take_lock(const char *dir, const char *path, int *fd, struct stat *st,
                           int shared, char *msg, size_t len)
{
    for (int tries = 0, waited = 0;; tries++) {
        if (flock(*fd, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
            const int e = errno;
            char who[300];
            holder(*fd, who, sizeof who);
            const int gone = e == EWOULDBLOCK ? holder_gone(who) : -1;
            if (gone == 1 && waited < GONE_WAIT) {
                sleep(1);
                waited++;
                continue;
            }
            close(*fd);
            if (e != EWOULDBLOCK)
                snprintf(msg, len, "%s: cannot lock it (%s)", path, strerror(e));
            else if (gone == 1)
                snprintf(msg, len, "%s is locked, but not by the bagnold its lock names (%s), "
                         "which has ended: a process it left behind holds the lock (find it "
                         "with fuser %s); waited %d s", dir, who, path, waited);
            else
                snprintf(msg, len, "%s is being written by another bagnold (%s%s): wait for "
                         "it to end, or write elsewhere%s", dir,
                         who[0] ? who : "who, its lock does not say",
                         gone == 0 ? ", still running" : "",
                         shared ? "" : " (shards of one sweep share a directory with --shard)");
            return e == EWOULDBLOCK ? BG_EEXIST : BG_EIO;
        }
        struct stat now;
        if (stat(path, &now) == 0 && now.st_dev == st->st_dev && now.st_ino == st->st_ino)
            return BG_OK;
        close(*fd);
        if (tries == 3) {
            snprintf(msg, len, "%s: its lock file keeps being removed or replaced while we "
                     "take it: another process is at work there", dir);
            return BG_EEXIST;
        }
        if ((*fd = open_own(path, st, msg, len)) < 0)
            return errno == EMLINK ? BG_EINVAL : BG_EIO;
    }
}

bg_status bg_store_lock(const char *dir, int shared, int *handle, char *msg, size_t len)
{
    char path[4096];
    *handle = -1;
    if (lock_path(dir, ".lock", path, sizeof path) != 0) {
        snprintf(msg, len, "%s: the path is too long", dir);
        return BG_EINVAL;
    }
    struct stat st;
    int fd = open_own(path, &st, msg, len);
    if (fd < 0)
        return errno == EMLINK ? BG_EINVAL : BG_EIO;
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
    bg_status locked = take_lock(dir, path, &fd, &st, shared, msg, len);
    if (locked != BG_OK)
        return locked;
    /* the directory's lock: a writer that ended (its line still in the
     * file we locked) may have left processes behind that hold it, and
     * they are waited for as take_lock waits; a lock file made anew (its
     * writer's removed) is refused at once */
    char last[300];
    holder(fd, last, sizeof last);
    const int left_behind = last[0] && holder_gone(last) == 1;
    int dir_fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    for (int waited = 0; dir_fd >= 0 && left_behind && waited < GONE_WAIT
                         && flock(dir_fd, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0
                         && errno == EWOULDBLOCK; waited++)
        sleep(1);
    if (dir_fd >= 0 && flock(dir_fd, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
        const int e = errno;
        close(dir_fd);
        dir_fd = -1;  /* no directory lock here (NFS): the file's alone */
        if (e == EWOULDBLOCK) {
            close(fd);
            snprintf(msg, len, "%s is being written by another bagnold, whose lock file %s was "
                     "removed or replaced while it ran: wait for it to end, or write "
                     "elsewhere", dir, path);
            return BG_EEXIST;
        }
    }
    say_holder(fd, shared);
    held[slot] = (struct held){st.st_dev, st.st_ino, fd, dir_fd, 1, shared};
    *handle = slot;
    return BG_OK;
}

void bg_store_unlock(int handle)
{
    if (handle < 0 || handle >= MAX_HELD || held[handle].count == 0)
        return;
    if (--held[handle].count == 0) {  /* the lock ends with this process's last use */
        close(held[handle].fd);
        if (held[handle].dir_fd >= 0)
            close(held[handle].dir_fd);
    }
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
        struct stat st;
        if (lock_path(dir, ".runs.lock", path, sizeof path) != 0) {
            snprintf(msg, len, "%s: the path is too long", dir);
            return BG_EINVAL;
        }
        if ((claims_fd = open_own(path, &st, msg, len)) < 0)
            return errno == EMLINK ? BG_EINVAL : BG_EIO;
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

/* The shards' record, DIR/.sweeps: a line "KEY\tTEXT" a sweep. It is
 * read and appended under a record lock that waits, so that two shards
 * starting at once agree on whose text came first. */
bg_status bg_store_agree(const char *dir, const char *key, const char *text, char *theirs,
                         size_t tlen, char *msg, size_t len)
{
    char path[4096];
    struct stat st;
    theirs[0] = '\0';
    if (strpbrk(key, "\t\n") || strchr(text, '\n')) {
        snprintf(msg, len, "a sweep's key and text are one line each");
        return BG_EINVAL;
    }
    if (lock_path(dir, ".sweeps", path, sizeof path) != 0) {
        snprintf(msg, len, "%s: the path is too long", dir);
        return BG_EINVAL;
    }
    int fd = open_own(path, &st, msg, len);
    if (fd < 0)
        return errno == EMLINK ? BG_EINVAL : BG_EIO;
    struct flock l = {.l_type = F_WRLCK, .l_whence = SEEK_SET};
    while (fcntl(fd, F_SETLKW, &l) != 0) {
        if (errno != EINTR) {
            snprintf(msg, len, "%s: cannot lock it (%s)", path, strerror(errno));
            close(fd);
            return BG_EIO;
        }
    }
    bg_status st_out = BG_OK;
    FILE *f = fdopen(fd, "r+");  /* owns fd from here: its fclose ends the record lock */
    char *line = NULL;
    size_t cap = 0;
    const size_t klen = strlen(key);
    int found = 0;
    while (f && !found && getline(&line, &cap, f) > 0) {
        if (strncmp(line, key, klen) || line[klen] != '\t')
            continue;
        found = 1;
        line[strcspn(line, "\n")] = '\0';
        if (strcmp(line + klen + 1, text)) {
            snprintf(theirs, tlen, "%s", line + klen + 1);
            st_out = BG_EEXIST;
        }
    }
    if (!f) {
        snprintf(msg, len, "%s: %s", path, strerror(errno));
        st_out = BG_EIO;
    } else if (!found && (fseek(f, 0, SEEK_END) != 0 || fprintf(f, "%s\t%s\n", key, text) < 0
                          || fflush(f) != 0)) {
        snprintf(msg, len, "%s: cannot write (%s)", path, strerror(errno));
        st_out = BG_EIO;
    }
    free(line);
    if (f)
        fclose(f);
    else
        close(fd);
    return st_out;
}
