/* lparallel.c — bagnold.parallel: mapping a Lua function over independent
 * tasks, on all the cores of a machine and on many machines.
 *
 *   bagnold.parallel.map(tasks, fn [, on_note]) -> results, results[i] = fn(tasks[i])
 *   bagnold.parallel.note(value)   on_note(value) in the process that called map
 *   bagnold.parallel.jobs, .shard, .shards, .rank, .ranks   (read-only)
 *
 * Three engines, one meaning; the host (bagnold run) chooses:
 *  - jobs > 1 (-j K): K worker processes forked from this one, each with
 *    a copy of the script's state; a task index goes down a pipe, the
 *    result comes back up as bytes (lserial.h), every number exactly.
 *  - MPI ranks (mpirun -n K bagnold run ...): every rank runs the script
 *    (SPMD); within map, ranks take task indices from a shared counter,
 *    run them, and all ranks receive all results.
 *  - one task at a time, in this process.
 * Only tasks of this shard (--shard I/N: task i belongs to shard
 * (i - 1) % N + 1) run; the others' results are nil. A task that fails,
 * or whose worker dies, does not stop the others: map raises at the end,
 * naming each failed task. Since every task depends only on its own
 * inputs, the results are the same with any engine and any K.
 * A task may tell the caller of map of its progress while it runs (a run
 * finished, for the tables): note(value) calls map's on_note(value) in
 * the parent, the value sent up a worker's pipe as results are; under MPI
 * each rank's notes go to its own on_note. */
#define _POSIX_C_SOURCE 200809L
#include "lparallel.h"

#include <errno.h>
#include <lauxlib.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif
#include "context.h"
#include "lserial.h"
#include "options.h"
#include "progress.h"
#include "threads.h"
#include "printable.h"

static const bg_mpi_ops *mpi = NULL;
static int note_fd = -1;           /* a worker's pipe up to its parent; -1: not a worker */
static int on_note = LUA_NOREF;    /* map's on_note in the registry; LUA_NOREF: none */

enum { MSG_FAILED, MSG_RESULT, MSG_NOTE };  /* the kinds of message up a pipe */

void bg_lua_parallel_set_mpi(const bg_mpi_ops *ops)
{
    mpi = ops && ops->size() > 1 ? ops : NULL;
    bg_context.sharing = 1;
    bg_context.mpi = mpi != NULL;  /* the ranks fill the cores: a thread each */
}

static int mine(lua_Integer i)
{
    return (i - 1) % bg_context.shards == bg_context.shard;
}

/* --- running one task, protected: leaves ok and the result or message --- */

static int call_task(lua_State *L)
{
    /* 1: fn, 2: task */
    lua_call(L, 1, 1);
    return 1;
}

static int encode_result(lua_State *L)
{
    size_t len;
    bg_serial_encode(L, 1, &len);
    return 1;
}

/* Pushes a message: index, kind, length, bytes, as one userdata. */
static void pack(lua_State *L, lua_Integer i, int kind, const void *bytes, size_t len)
{
    const size_t head = sizeof(int64_t) + 1 + sizeof(uint64_t);
    unsigned char *msg = lua_newuserdatauv(L, head + len, 0);
    int64_t idx = i;
    uint64_t n = len;
    memcpy(msg, &idx, sizeof idx);
    msg[sizeof idx] = (unsigned char)kind;
    memcpy(msg + sizeof idx + 1, &n, sizeof n);
    memcpy(msg + head, bytes, len);
}

/* Calls on_note(value at the stack top, popped), if map has one; an error
 * in it is told, and costs no task. */
static void deliver_note(lua_State *L)
{
    if (on_note == LUA_NOREF) {
        lua_pop(L, 1);
        return;
    }
    lua_rawgeti(L, LUA_REGISTRYINDEX, on_note);
    lua_insert(L, -2);
    if (lua_pcall(L, 1, 0, 0) != LUA_OK) {
        bg_warn("parallel: on_note: %s",
                lua_isstring(L, -1) ? lua_tostring(L, -1) : "(error object is not a string)");
        lua_pop(L, 1);
    }
}

/* Runs fn(tasks[i]) and pushes a message: index, ok flag, length, bytes
 * (the encoded result, or the error text), as one userdata. */
static void run_and_pack(lua_State *L, int tasks, int fn, lua_Integer i)
{
    int base = lua_gettop(L);
    lua_pushcfunction(L, call_task);
    lua_pushvalue(L, fn);
    lua_geti(L, tasks, i);
    int ok = lua_pcall(L, 2, 1, 0) == LUA_OK;
    if (ok) {  /* the result must be encodable too */
        lua_pushcfunction(L, encode_result);
        lua_insert(L, -2);
        ok = lua_pcall(L, 1, 1, 0) == LUA_OK;
    }
    size_t len;
    const void *bytes;
    if (ok) {
        bytes = lua_touserdata(L, -1);
        len = lua_rawlen(L, -1);
    } else {
        if (!lua_isstring(L, -1)) {
            lua_pop(L, 1);
            lua_pushliteral(L, "(error object is not a string)");
        }
        bytes = lua_tolstring(L, -1, &len);
    }
    pack(L, i, ok ? MSG_RESULT : MSG_FAILED, bytes, len);
    lua_replace(L, base + 1);
    lua_settop(L, base + 1);
}

/* Unpacks the messages in data (from a worker or a rank): results into
 * the table at `results`, failures appended to the string buffer `errs`
 * (a table of messages). Returns the bytes consumed (whole messages). */
static size_t unpack(lua_State *L, const unsigned char *data, size_t len, int results,
                     int errs, lua_Integer *last_done)
{
    const size_t head = sizeof(int64_t) + 1 + sizeof(uint64_t);
    size_t at = 0;
    while (len - at >= head) {
        int64_t idx;
        uint64_t n;
        memcpy(&idx, data + at, sizeof idx);
        int ok = data[at + sizeof idx];
        memcpy(&n, data + at + sizeof idx + 1, sizeof n);
        if (len - at - head < n)
            break;  /* the rest has not arrived yet */
        const unsigned char *body = data + at + head;
        if (ok == MSG_NOTE) {
            if (bg_serial_decode(L, body, (size_t)n, NULL))
                deliver_note(L);
            at += head + (size_t)n;
            continue;  /* not a task's end */
        }
        if (ok && bg_serial_decode(L, body, (size_t)n, NULL)) {
            lua_seti(L, results, idx);
        } else {
            lua_pushfstring(L, "task %I: ", (lua_Integer)idx);
            if (ok)
                lua_pushliteral(L, "its result arrived damaged");
            else
                lua_pushlstring(L, (const char *)body, (size_t)n);
            lua_concat(L, 2);
            lua_seti(L, errs, (lua_Integer)lua_rawlen(L, errs) + 1);
        }
        if (last_done)
            *last_done = idx;
        at += head + (size_t)n;
    }
    return at;
}

/* --- forked workers --- */

static int write_all(int fd, const void *p, size_t n)
{
    const char *c = p;
    while (n > 0) {
        ssize_t w = write(fd, c, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return -1;
        c += w;
        n -= (size_t)w;
    }
    return 0;
}

static int read_all(int fd, void *p, size_t n)
{
    char *c = p;
    while (n > 0) {
        ssize_t r = read(fd, c, n);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0)
            return -1;
        c += r;
        n -= (size_t)r;
    }
    return 0;
}

/* A worker: task indices in, messages out, until index 0 or EOF. */
static void worker_loop(lua_State *L, int tasks, int fn, int in, int out)
{
#ifdef __linux__
    prctl(PR_SET_PDEATHSIG, SIGKILL);  /* never outlive the sweep's process */
    if (getppid() == 1)
        _exit(1);
#endif
    /* a process group of its own: a Ctrl-C at the terminal reaches the
     * parent alone, which forwards it once, as it does a SIGTERM sent to it */
    setpgid(0, 0);
    bg_progress_in_worker();  /* the parent draws the progress, not each worker */
    note_fd = out;
    luaL_unref(L, LUA_REGISTRYINDEX, on_note);  /* notes go up the pipe */
    on_note = LUA_NOREF;
    bg_context.sharing = bg_context.jobs;  /* automatic threads share the cores among the workers */
    for (;;) {
        int64_t idx;
        if (read_all(in, &idx, sizeof idx) != 0 || idx <= 0)
            break;
        run_and_pack(L, tasks, fn, (lua_Integer)idx);
        int fail = write_all(out, lua_touserdata(L, -1), lua_rawlen(L, -1)) != 0;
        lua_pop(L, 1);
        if (fail)
            break;
    }
    fflush(NULL);
    _exit(0);
}

typedef struct worker {
    pid_t pid;
    int to, from;          /* -1 when closed */
    lua_Integer task;      /* in flight, 0: none */
    unsigned char *buf;
    size_t len, cap;
} worker;

/* The next task index of this shard after *cursor, or 0. */
static lua_Integer next_task(lua_Integer *cursor, lua_Integer n)
{
    while (*cursor < n) {
        lua_Integer i = ++*cursor;
        if (mine(i))
            return i;
    }
    return 0;
}

static void hand_out(worker *w, lua_Integer *cursor, lua_Integer n)
{
    int64_t idx = bg_context.interrupted ? 0 : next_task(cursor, n);
    w->task = idx;
    if (w->to >= 0 && write_all(w->to, &idx, sizeof idx) != 0)
        w->task = 0;
    if (idx == 0 && w->to >= 0) {
        close(w->to);
        w->to = -1;
    }
}

static void describe_death(lua_State *L, int errs, lua_Integer task, int status)
{
    if (WIFSIGNALED(status))
        lua_pushfstring(L, "task %I: its worker process was killed by signal %d", task,
                        WTERMSIG(status));
    else
        lua_pushfstring(L, "task %I: its worker process exited (status %d) without a result",
                        task, WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    lua_seti(L, errs, (lua_Integer)lua_rawlen(L, errs) + 1);
}

static void draw(double start, lua_Integer done, lua_Integer total, int final)
{
    if (!bg_progress_drawing())
        return;
    char line[160] = "";
    if (!final)
        bg_progress_tasks_line(line, sizeof line, (long long)done, (long long)total, bg_context.jobs,
                               bg_progress_wall() - start);
    fprintf(stderr, "\r\033[K%s", line);
    fflush(stderr);
}

/* Forks k workers, each with a pipe down (tasks) and one up (results);
 * returns how many started. */
static int start_workers(lua_State *L, worker *ws, int k, int tasks, int fn)
{
    int started = 0;
    for (int w = 0; w < k; w++) {
        int down[2], up[2];
        if (pipe(down) != 0)
            break;
        if (pipe(up) != 0) {
            close(down[0]);
            close(down[1]);
            break;
        }
        pid_t pid = fork();
        if (pid == 0) {
            for (int v = 0; v < w; v++) {  /* the other workers' pipes are not ours */
                if (ws[v].to >= 0) close(ws[v].to);
                if (ws[v].from >= 0) close(ws[v].from);
            }
            close(down[1]);
            close(up[0]);
            worker_loop(L, tasks, fn, down[0], up[1]);
        }
        if (pid > 0)
            setpgid(pid, pid);  /* as the child does: no Ctrl-C may reach it before */
        close(down[0]);
        close(up[1]);
        if (pid < 0) {
            close(down[1]);
            close(up[0]);
            break;
        }
        ws[w].pid = pid;
        ws[w].to = down[1];
        ws[w].from = up[0];
        started++;
    }
    return started;
}

/* What worker x has sent, read as far as it goes: its finished tasks'
 * results unpacked (and a next task handed out), or, at EOF, its end (a
 * task it held is reported with how it died). Returns the tasks finished. */
static lua_Integer receive(lua_State *L, worker *x, lua_Integer *cursor, lua_Integer n,
                           int results, int errs)
{
    if (x->len == x->cap) {
        size_t cap = x->cap ? 2 * x->cap : 1 << 16;
        unsigned char *b = realloc(x->buf, cap);
        if (!b) {
            kill(x->pid, SIGKILL);  /* cannot receive its result: treat as dead */
        } else {
            x->buf = b;
            x->cap = cap;
        }
    }
    ssize_t r = x->len < x->cap ? read(x->from, x->buf + x->len, x->cap - x->len) : -1;
    if (r < 0 && errno == EINTR)
        return 0;
    if (r > 0) {
        x->len += (size_t)r;
        lua_Integer finished = 0;
        size_t used = unpack(L, x->buf, x->len, results, errs, &finished);
        memmove(x->buf, x->buf + used, x->len - used);
        x->len -= used;
        if (finished)
            hand_out(x, cursor, n);
        return finished ? 1 : 0;
    }
    close(x->from);  /* EOF: the worker is gone */
    x->from = -1;
    if (x->to >= 0) {
        close(x->to);
        x->to = -1;
    }
    int status = 0;
    waitpid(x->pid, &status, 0);
    x->pid = -1;
    if (x->task > 0)
        describe_death(L, errs, x->task, status);
    x->task = 0;
    return 0;
}

/* The map over worker processes: tasks handed out one at a time to
 * whichever worker is free, results gathered as they come, Ctrl-C passed
 * on, until every worker has finished and gone. */
static void fork_map(lua_State *L, int tasks, int fn, lua_Integer n, lua_Integer nmine,
                     int results, int errs)
{
    int k = bg_context.jobs < nmine ? bg_context.jobs : (int)nmine;
    worker *ws = lua_newuserdatauv(L, (size_t)k * sizeof *ws, 0);  /* freed by GC */
    for (int w = 0; w < k; w++)
        ws[w] = (worker){-1, -1, -1, 0, NULL, 0, 0};
    fflush(NULL);  /* nothing buffered may be written twice */
    struct sigaction ignore = {0}, old_pipe;
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &old_pipe);  /* a dead worker's pipe is an error, not death */
    k = start_workers(L, ws, k, tasks, fn);
    if (k == 0) {
        sigaction(SIGPIPE, &old_pipe, NULL);
        bg_lua_error(L, "parallel: cannot start worker processes (%s)", strerror(errno));
    }
    lua_Integer cursor = 0, done = 0;
    for (int w = 0; w < k; w++)
        hand_out(&ws[w], &cursor, n);
    const double start = bg_progress_wall();
    struct pollfd *fds = lua_newuserdatauv(L, (size_t)k * sizeof *fds, 0);
    sig_atomic_t forwarded = bg_context.interrupted;
    for (;;) {
        /* Ctrl-C, or a stop signal sent to this process alone (a batch
         * system's TERM): every worker gets it, and stops at its next
         * checkpoint */
        if (bg_context.interrupted > forwarded) {
            for (int w = 0; w < k; w++)
                if (ws[w].pid > 0)
                    kill(ws[w].pid, bg_progress_stop_signal());
            forwarded = bg_context.interrupted;
        }
        int live = 0;
        for (int w = 0; w < k; w++) {
            fds[w] = (struct pollfd){.fd = ws[w].from, .events = POLLIN};
            live += ws[w].from >= 0;
        }
        if (live == 0)
            break;
        draw(start, done, nmine, 0);
        if (poll(fds, (nfds_t)k, 250) < 0 && errno != EINTR)
            break;
        for (int w = 0; w < k; w++)
            if (ws[w].from >= 0 && (fds[w].revents & (POLLIN | POLLHUP | POLLERR)))
                done += receive(L, &ws[w], &cursor, n, results, errs);
    }
    draw(start, done, nmine, 1);
    for (int w = 0; w < k; w++) {
        if (ws[w].to >= 0) close(ws[w].to);
        if (ws[w].from >= 0) close(ws[w].from);
        if (ws[w].pid > 0) waitpid(ws[w].pid, NULL, 0);
        free(ws[w].buf);
        ws[w].buf = NULL;
    }
    sigaction(SIGPIPE, &old_pipe, NULL);
    lua_pop(L, 2);  /* fds, ws */
}

/* --- MPI ranks --- */

static void mpi_map(lua_State *L, int tasks, int fn, lua_Integer n, int results, int errs)
{
    /* this rank's messages, concatenated */
    luaL_Buffer b;
    lua_newtable(L);  /* the messages, as strings, until they are joined */
    int msgs = lua_gettop(L);
    mpi->counter_open();
    for (;;) {
        lua_Integer i = bg_context.interrupted ? n + 1 : mpi->counter_next();  /* stopping: no more */
        if (i > n)
            break;
        if (!mine(i))
            continue;
        run_and_pack(L, tasks, fn, i);
        lua_pushlstring(L, lua_touserdata(L, -1), lua_rawlen(L, -1));
        lua_seti(L, msgs, (lua_Integer)lua_rawlen(L, msgs) + 1);
        lua_pop(L, 1);
    }
    mpi->counter_close();
    luaL_buffinit(L, &b);
    for (lua_Integer k = 1; k <= (lua_Integer)lua_rawlen(L, msgs); k++) {
        lua_geti(L, msgs, k);
        luaL_addvalue(&b);
    }
    luaL_pushresult(&b);
    size_t len, total = 0;
    const char *local = lua_tolstring(L, -1, &len);
    char *all = mpi->allgather(local, len, &total);
    if (!all && total > 0)
        bg_lua_error(L, "parallel: gathering the results over MPI failed");
    unpack(L, (const unsigned char *)all, total, results, errs, NULL);
    free(all);
    lua_pop(L, 2);
}

/* --- map --- */

static int l_map(lua_State *L)
{
    luaL_checktype(L, 1, LUA_TTABLE);
    luaL_checktype(L, 2, LUA_TFUNCTION);
    if (!lua_isnoneornil(L, 3))
        luaL_checktype(L, 3, LUA_TFUNCTION);
    lua_settop(L, 3);
    const int outer_note = on_note;  /* a map inside a task has its own */
    on_note = lua_isnil(L, 3) ? LUA_NOREF : luaL_ref(L, LUA_REGISTRYINDEX);  /* pops it */
    lua_settop(L, 2);
    const lua_Integer n = luaL_len(L, 1);
    lua_createtable(L, (int)(n < 1 << 20 ? n : 0), 0);  /* 3: results */
    lua_newtable(L);                                      /* 4: failures */
    lua_Integer nmine = 0;
    for (lua_Integer i = 1; i <= n; i++)
        nmine += mine(i);
    /* under --estimate tasks only count their work, into this process's
     * estimate: they run here, where the report is made */
    const int here = bg_context.estimating;
    if (mpi && !here) {
        mpi_map(L, 1, 2, n, 3, 4);
    } else if (bg_context.jobs > 1 && nmine > 1 && !here) {
        fork_map(L, 1, 2, n, nmine, 3, 4);
    } else {
        for (lua_Integer i = 1; i <= n && !bg_context.interrupted; i++) {
            if (!mine(i))
                continue;
            lua_pushvalue(L, 2);
            lua_geti(L, 1, i);
            if (lua_pcall(L, 1, 1, 0) == LUA_OK) {
                lua_seti(L, 3, i);
            } else {  /* as with workers: note it, go on with the others */
                lua_pushfstring(L, "task %I: %s", i,
                                lua_isstring(L, -1) ? lua_tostring(L, -1) : "(not a string)");
                lua_seti(L, 4, (lua_Integer)lua_rawlen(L, 4) + 1);
                lua_pop(L, 1);
            }
        }
    }
    luaL_unref(L, LUA_REGISTRYINDEX, on_note);
    on_note = outer_note;
    if (bg_context.interrupted)
        return bg_lua_error(L, "interrupted");
    lua_Integer failed = (lua_Integer)lua_rawlen(L, 4);
    if (failed > 0) {
        luaL_Buffer b;
        luaL_buffinit(L, &b);
        lua_pushfstring(L, "parallel: %I of %I tasks failed:", failed, nmine);
        luaL_addvalue(&b);
        for (lua_Integer k = 1; k <= failed; k++) {
            luaL_addstring(&b, "\n  ");
            lua_geti(L, 4, k);
            luaL_addvalue(&b);
        }
        luaL_pushresult(&b);
        return lua_error(L);
    }
    lua_settop(L, 3);
    return 1;
}

static int l_note(lua_State *L)
{
    luaL_checkany(L, 1);
    lua_settop(L, 1);
    if (note_fd < 0) {  /* the process that called map: at once */
        deliver_note(L);
        return 0;
    }
    size_t len;
    const void *bytes = bg_serial_encode(L, 1, &len);
    pack(L, 0, MSG_NOTE, bytes, len);
    if (write_all(note_fd, lua_touserdata(L, -1), lua_rawlen(L, -1)) != 0)
        return bg_lua_error(L, "parallel: note: the parent is gone (%s)", strerror(errno));
    return 0;
}

static int l_index(lua_State *L)
{
    const char *k = luaL_checkstring(L, 2);
    if (!strcmp(k, "jobs")) lua_pushinteger(L, mpi ? 1 : bg_context.jobs);
    else if (!strcmp(k, "shard")) lua_pushinteger(L, bg_context.shard + 1);
    else if (!strcmp(k, "shards")) lua_pushinteger(L, bg_context.shards);
    else if (!strcmp(k, "rank")) lua_pushinteger(L, mpi ? mpi->rank() : 0);
    else if (!strcmp(k, "ranks")) lua_pushinteger(L, mpi ? mpi->size() : 1);
    else return bg_lua_error(L, "bagnold.parallel has no field '%s' (map, note, jobs, shard, "
                             "shards, rank, ranks)", k);
    return 1;
}

static int l_newindex(lua_State *L)
{
    return bg_lua_error(L, "bagnold.parallel is read-only (set -j, --shard on the command line)");
}

void bg_lua_open_parallel(lua_State *L)
{
    lua_createtable(L, 0, 2);
    lua_pushcfunction(L, l_map);
    lua_setfield(L, -2, "map");
    lua_pushcfunction(L, l_note);
    lua_setfield(L, -2, "note");
    lua_createtable(L, 0, 2);
    lua_pushcfunction(L, l_index);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, l_newindex);
    lua_setfield(L, -2, "__newindex");
    lua_setmetatable(L, -2);
    lua_setfield(L, -2, "parallel");  /* into the module table below */
}
