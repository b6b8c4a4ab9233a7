/* lstore.c — Lua binding of the HDF5 store (include/bagnold/store.h):
 *   bagnold.load(path [, name])     a system continuing from a snapshot
 *   bagnold.open(dir [, mode [, {compact = true, shared = true}]])
 *                                   a results directory: "r" (default),
 *                                   "new", "append" (resume; never replaces
 *                                   a finished run), "update" (replaces a
 *                                   finished run written again by name),
 *                                   "replace" (empties it first); compact
 *                                   runs keep no series, and their states
 *                                   go to states/ beside them; a
 *                                   writer locks the directory (shared:
 *                                   with the other shards of its job)
 *   store:runs()                    the finished runs, as records
 *   store:has(name), store:state(name), store:resume(name), store.dir
 *   bagnold.write_file(dir, name, data)   DIR/NAME written whole, never
 *                                   through a link (figures, tables)
 *   bagnold.make_dir(dir)           a directory, if it is not there (its
 *                                   parent must be)
 * A record is a measurement's table (the names measure returns) plus the
 * run's parameters (phi, Q, rate, N, seed, run, ...) and its name. */
#define _POSIX_C_SOURCE 200809L
#include "lstore.h"

#include <errno.h>
#include <lauxlib.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "lsystem.h"
#include "options.h"
#include "printable.h"
#include <bagnold/trajectory.h>

typedef struct lstore {
    char *dir;   /* NULL after close */
    bg_store_mode mode;
    int compact;
    int lock;    /* bg_store_lock's handle; -1 for a reader */
} lstore;

typedef struct lpending {
    bg_measurement m;
    int live;    /* m holds a measurement not yet resumed */
} lpending;

static lstore *check_store(lua_State *L, int i, int writable)
{
    lstore *u = luaL_checkudata(L, i, BG_STORE_META);
    if (!u->dir)
        bg_lua_error(L, "this store was closed");
    if (writable && u->mode == BG_STORE_READ)
        bg_lua_error(L, "store %s was opened read-only (mode \"r\")", u->dir);
    return u;
}

int bg_lua_store_open(lua_State *L, int i)
{
    return ((lstore *)luaL_checkudata(L, i, BG_STORE_META))->dir != NULL;
}

const char *bg_lua_check_store(lua_State *L, int i, int writable)
{
    return check_store(L, i, writable)->dir;
}

int bg_lua_store_finish_flags(lua_State *L, int i)
{
    lstore *u = check_store(L, i, 1);
    return (u->mode == BG_STORE_APPEND || u->mode == BG_STORE_NEW ? 0 : BG_FINISH_REPLACE)
           | (u->compact ? BG_FINISH_COMPACT : 0);
}

bg_measurement bg_lua_take_pending(lua_State *L, int i)
{
    lpending *p = luaL_checkudata(L, i, BG_PENDING_META);
    if (!p->live)
        bg_lua_error(L, "this interrupted measurement was resumed already");
    bg_measurement m = p->m;
    memset(&p->m, 0, sizeof p->m);  /* the caller owns its arrays now */
    p->live = 0;
    return m;
}

const bg_measurement *bg_lua_check_pending(lua_State *L, int i)
{
    lpending *p = luaL_checkudata(L, i, BG_PENDING_META);
    if (!p->live)
        bg_lua_error(L, "this interrupted measurement was resumed already");
    return &p->m;
}

/* Whether this process has opened a results directory to write: only
 * then can an interrupted run be resumed. */
static int opened_to_write;

int bg_lua_store_opened_to_write(void)
{
    return opened_to_write;
}

static int l_open(lua_State *L)
{
    const char *dir = bg_lua_check_path(L, 1);
    static const char *const modes[] = {"r", "new", "append", "replace", "update", NULL};
    static const bg_store_mode codes[] = {BG_STORE_READ, BG_STORE_NEW, BG_STORE_APPEND,
                                          BG_STORE_REPLACE, BG_STORE_UPDATE};
    static const char *const keys[] = {"compact", "shared", NULL};
    int mode = luaL_checkoption(L, 2, "r", modes);
    int flags[2] = {0, 0};  /* compact, shared */
    for (int k = 0; k < 2 && !lua_isnoneornil(L, 3); k++) {
        bg_options_check(L, 3, "bagnold.open", keys);
        if (lua_getfield(L, 3, keys[k]) != LUA_TNIL && !lua_isboolean(L, -1))
            return bg_lua_error(L, "bagnold.open: %s must be true or false", keys[k]);
        flags[k] = lua_toboolean(L, -1);
        lua_pop(L, 1);
    }
    lstore *u = lua_newuserdatauv(L, sizeof *u, 0);
    u->dir = NULL;
    u->lock = -1;
    luaL_setmetatable(L, BG_STORE_META);
    char msg[512];
    /* a writer locks the directory before it changes anything in it (a
     * replace empties it), so it is made first where it is missing */
    if (codes[mode] != BG_STORE_READ) {
        if (mkdir(dir, 0777) != 0 && errno != EEXIST
            && bg_store_prepare(dir, codes[mode], msg, sizeof msg) != BG_OK)
            return bg_lua_error(L, "bagnold.open: %s", msg);
        if (bg_store_lock(dir, flags[1], &u->lock, msg, sizeof msg) != BG_OK)
            return bg_lua_error(L, "bagnold.open: %s", msg);
        opened_to_write = 1;
    }
    if (bg_store_prepare(dir, codes[mode], msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "bagnold.open: %s", msg);
    if (!(u->dir = strdup(dir)))
        return bg_lua_error(L, "bagnold.open: out of memory");
    u->mode = codes[mode];
    u->compact = flags[0];
    return 1;
}

static int l_load(lua_State *L)
{
    const char *path = bg_lua_check_path(L, 1);
    const char *name = (lua_isnoneornil(L, 2) ? NULL : bg_lua_check_path(L, 2));
    char msg[512];
    bg_system *s = NULL;
    if (bg_snapshot_load(path, name, &s, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "bagnold.load: %s", msg);
    bg_lua_push_system(L, s);
    return 1;
}

/* Names a record's readers give a meaning of their own (protocol.points). */
static const char *const reader_keys[] = {"name", "measurement", "model", "err", NULL};

int bg_lua_reader_key(const char *key)
{
    for (int k = 0; reader_keys[k]; k++)
        if (!strcmp(key, reader_keys[k]))
            return 1;
    return 0;
}

/* Pushes the numbers and strings of a record's parameters into the table
 * on top. What was measured wins over an attribute of the same name: an
 * attribute cannot shadow an average, nor a name its readers rely on. */
static void set_attrs(lua_State *L, const bg_run_record *rec)
{
    /* files of format 1 hold every number as a double: its counts come
     * back as integers all the same */
    static const char *const counts[] = {"N", "seed", "run", "chain", "rung", NULL};
    for (size_t a = 0; a < rec->nattrs; a++) {
        const bg_attr *at = &rec->attrs[a];
        int count = 0;
        for (int k = 0; counts[k]; k++)
            count |= !strcmp(counts[k], at->name);
        /* phi is both: the parameter at constant volume, where the
         * measured mean is NaN (not measured there, or before format 2) */
        const int there = lua_getfield(L, -1, at->name) != LUA_TNIL;
        const int taken = there && !(!strcmp(at->name, "phi") && isnan(lua_tonumber(L, -1)));
        lua_pop(L, 1);
        if (taken || bg_lua_reader_key(at->name))
            continue;
        if (at->string)
            lua_pushstring(L, at->string);
        else if ((at->integer || count) && at->number == (double)(lua_Integer)at->number)
            lua_pushinteger(L, (lua_Integer)at->number);
        else
            lua_pushnumber(L, at->number);
        lua_setfield(L, -2, at->name);
    }
    lua_pushstring(L, rec->name);
    lua_setfield(L, -2, "name");
}

/* Reads run NAME's file of a kind into rec (and its state): a finished run
 * must say so, and hold the run its file is named for. */
static bg_status read_run(const char *dir, const char *kind, const char *name,
                          bg_run_record *rec, bg_system **state, char *msg, size_t len)
{
    char path[4096];
    bg_status st = bg_store_path(dir, kind, name, path, sizeof path, msg, len);
    if (st == BG_OK)
        st = bg_run_read(path, rec, state, msg, len);
    if (st != BG_OK)
        return st;
    const char *problem = strcmp(rec->name, name) ? "holds another run (a copy under a new name?)"
                          : !strcmp(kind, "runs") && !rec->finished
                              ? "is not finished (a checkpoint copied into runs/?)" : NULL;
    if (problem) {
        snprintf(msg, len, "%.300s: run '%.100s' %s", path, rec->name, problem);
        bg_run_record_free(rec);
        if (state) {
            bg_system_destroy(*state);
            *state = NULL;
        }
        return BG_EFORMAT;
    }
    return BG_OK;
}

/* Reads a run file and pushes its record; with state, also the system. */
static void push_run(lua_State *L, const char *dir, const char *kind, const char *name,
                     int with_state, bg_system **state)
{
    char msg[512];
    bg_run_record rec;
    if (read_run(dir, kind, name, &rec, with_state ? state : NULL, msg, sizeof msg) != BG_OK)
        bg_lua_error(L, "%s", msg);
    bg_lua_push_measurement(L, &rec.m);
    set_attrs(L, &rec);
    bg_run_record_free(&rec);
}

/* store:runs(): every finished run that reads as one; a file in runs/
 * that does not (damaged, misnamed, unfinished, not a regular file) is
 * skipped, and all such are named in one warning, so that one bad file
 * never hides the others. */
static int l_runs(lua_State *L)
{
    const char *dir = bg_lua_check_store(L, 1, 0);
    char **names, msg[512];
    size_t n;
    if (bg_store_runs(dir, &names, &n, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "runs: %s", msg);
    lua_createtable(L, (int)n, 0);  /* the records */
    /* the names become Lua strings before any read that may raise */
    lua_createtable(L, (int)n, 0);
    for (size_t k = 0; k < n; k++) {
        lua_pushstring(L, names[k]);
        lua_rawseti(L, -2, (lua_Integer)k + 1);
    }
    bg_names_free(names, n);
    luaL_Buffer skipped;
    luaL_buffinit(L, &skipped);
    int nskipped = 0;
    for (size_t k = 0, got = 0; k < n; k++) {
        lua_rawgeti(L, -2, (lua_Integer)k + 1);
        bg_run_record rec;
        if (read_run(dir, "runs", lua_tostring(L, -1), &rec, NULL, msg, sizeof msg) != BG_OK) {
            lua_pop(L, 1);
            luaL_addstring(&skipped, "\n  ");
            /* a file's name and what it holds: no line break of theirs either */
            char shown[4 * sizeof msg];
            luaL_addstring(&skipped, bg_printable(shown, sizeof shown, msg, ""));
            nskipped++;
            continue;
        }
        lua_pop(L, 1);
        bg_lua_push_measurement(L, &rec.m);
        set_attrs(L, &rec);
        bg_run_record_free(&rec);
        lua_rawseti(L, -4, (lua_Integer)++got);
    }
    luaL_pushresult(&skipped);
    if (nskipped)
        bg_warn("%s: skipped %d file%s in runs/ that %s not "
                "finished runs:%s", dir, nskipped, nskipped > 1 ? "s" : "",
                nskipped > 1 ? "are" : "is", lua_tostring(L, -1));
    lua_pop(L, 2);
    return 1;
}

/* store:has(name [, kind]): whether run NAME is finished ("runs", the
 * default), has a checkpoint ("checkpoints") or a state ("states"). */
static int l_has(lua_State *L)
{
    static const char *const kinds[] = {"runs", "checkpoints", "states", NULL};
    const char *dir = bg_lua_check_store(L, 1, 0);
    const char *name = luaL_checkstring(L, 2);
    int kind = luaL_checkoption(L, 3, "runs", kinds);
    lua_pushboolean(L, bg_store_has(dir, kinds[kind], name));
    return 1;
}

/* store:read(name): one finished run's record. */
static int l_read(lua_State *L)
{
    const char *dir = bg_lua_check_store(L, 1, 0);
    push_run(L, dir, "runs", luaL_checkstring(L, 2), 0, NULL);
    return 1;
}

/* store:state(name): a system continuing from the end of a finished run
 * (from states/ for a compact run, else from its run file). */
static int l_state(lua_State *L)
{
    const char *dir = bg_lua_check_store(L, 1, 0);
    const char *name = luaL_checkstring(L, 2);
    char path[4096], msg[512];
    const char *kind = bg_store_has(dir, "states", name) ? "states" : "runs";
    if (bg_store_path(dir, kind, name, path, sizeof path, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "state: %s", msg);
    bg_system *s = NULL;
    if (bg_snapshot_load(path, name, &s, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "state: %s", msg);
    bg_lua_push_system(L, s);
    return 1;
}

/* DIR/NAME (argument 2) written whole and atomically with argument 3. */
static int write_file_into(lua_State *L, const char *dir)
{
    const char *name = bg_lua_check_path(L, 2);
    size_t n;
    const char *data = luaL_checklstring(L, 3, &n);
    char msg[512];
    if (bg_store_write_file(dir, name, data, n, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "write_file: %s", msg);
    return 0;
}

/* store:write_file(name, text): into the store's directory (the CSV tables). */
static int l_write_file(lua_State *L)
{
    return write_file_into(L, bg_lua_check_store(L, 1, 1));
}

/* bagnold.write_file(dir, name, data): into any directory (figures go
 * where the user says). */
static int l_write_any_file(lua_State *L)
{
    return write_file_into(L, bg_lua_check_path(L, 1));
}

/* bagnold.make_dir(dir): creates DIR unless it is a directory already
 * (not a link to one: what is written there would land elsewhere). */
static int l_make_dir(lua_State *L)
{
    const char *dir = bg_lua_check_path(L, 1);
    struct stat st;
    if (mkdir(dir, 0777) != 0 && errno != EEXIST)
        return bg_lua_error(L, "%s: cannot create the directory (%s)", dir, strerror(errno));
    if (lstat(dir, &st) != 0)
        return bg_lua_error(L, "%s: cannot look at it (%s)", dir, strerror(errno));
    if (!S_ISDIR(st.st_mode))
        return bg_lua_error(L, "%s: %s", dir,
                            S_ISLNK(st.st_mode) ? "is a symbolic link: give the directory itself"
                                                : "is there, and not a directory");
    return 0;
}

/* bagnold.same_file(a, b): whether two paths name one file (through
 * links, hard or symbolic, and spellings of the path): false where either
 * is not there. */
static int l_same_file(lua_State *L)
{
    struct stat a, b;
    lua_pushboolean(L, stat(bg_lua_check_path(L, 1), &a) == 0
                           && stat(bg_lua_check_path(L, 2), &b) == 0 && a.st_dev == b.st_dev
                           && a.st_ino == b.st_ino);
    return 1;
}

static int l_pending_gc(lua_State *L)
{
    lpending *p = luaL_checkudata(L, 1, BG_PENDING_META);
    bg_measurement_free(&p->m);
    p->live = 0;
    return 0;
}

/* store:resume(name): nil if run NAME has no checkpoint, else the system
 * as it was then, the interrupted measurement, for sys:measure{resume},
 * and its attributes (a finished run's, as store:read gives them, without
 * averages), whose plan a resume checks.
 * A damaged checkpoint is set aside as NAME.h5.damaged, with a warning,
 * and nil returned: one bad file never blocks a resume. */
static int l_resume(lua_State *L)
{
    const char *dir = bg_lua_check_store(L, 1, 1);
    const char *name = luaL_checkstring(L, 2);
    if (!bg_store_has(dir, "checkpoints", name)) {
        lua_pushnil(L);
        return 1;
    }
    char path[4096], msg[512];
    if (bg_store_path(dir, "checkpoints", name, path, sizeof path, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "resume: %s", msg);
    lpending *p = lua_newuserdatauv(L, sizeof *p, 0);
    memset(p, 0, sizeof *p);
    luaL_setmetatable(L, BG_PENDING_META);
    bg_run_record rec;
    bg_system *s = NULL;
    bg_status st = bg_run_read(path, &rec, &s, msg, sizeof msg);
    if (st == BG_EFORMAT) {  /* damaged (a kill mid-copy, a full disk elsewhere): */
        char aside[4200];    /* kept for a look, out of the way, and the run starts afresh */
        snprintf(aside, sizeof aside, "%s.damaged", path);
        if (rename(path, aside) != 0)
            return bg_lua_error(L, "resume: checkpoint %s; it cannot be set aside (%s): "
                                "remove it to start run %s afresh", msg, strerror(errno), name);
        bg_warn("checkpoint %s; set aside as %s, and run %s starts "
                "afresh", msg, aside, name);
        lua_pushnil(L);
        return 1;
    }
    if (st != BG_OK)
        return bg_lua_error(L, "resume: checkpoint %s", msg);
    bg_lua_push_system(L, s);
    lua_insert(L, -2);
    lua_newtable(L);  /* its parameters and plan, as store:read gives a finished run's */
    set_attrs(L, &rec);
    p->m = rec.m;  /* the measurement moves into the userdata */
    memset(&rec.m, 0, sizeof rec.m);
    p->live = 1;
    bg_run_record_free(&rec);
    return 3;
}

static int l_close(lua_State *L)
{
    lstore *u = luaL_checkudata(L, 1, BG_STORE_META);
    free(u->dir);
    u->dir = NULL;
    bg_store_unlock(u->lock);
    u->lock = -1;
    return 0;
}

/* store:claim(name), store:release(name): run NAME is computed by this
 * process alone, among the writers that share the directory (shards,
 * ranks, workers); an error naming the other process if it is taken. */
static int claim(lua_State *L, int take)
{
    const char *dir = bg_lua_check_store(L, 1, 1);
    const char *name = bg_lua_check_path(L, 2);
    char msg[512];
    if (bg_store_claim(dir, name, take, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "%s", msg);
    return 0;
}
/* store:agree(key, text): true where the shards sharing the directory
 * record the same text for key (the first records it); else false and
 * the text recorded. */
static int l_agree(lua_State *L)
{
    const char *dir = bg_lua_check_store(L, 1, 1);
    const char *key = luaL_checkstring(L, 2), *text = luaL_checkstring(L, 3);
    char msg[512], theirs[65536];
    bg_status st = bg_store_agree(dir, key, text, theirs, sizeof theirs, msg, sizeof msg);
    if (st == BG_EEXIST) {
        lua_pushboolean(L, 0);
        lua_pushstring(L, theirs);
        return 2;
    }
    if (st != BG_OK)
        return bg_lua_error(L, "%s", msg);
    lua_pushboolean(L, 1);
    return 1;
}

static int l_claim(lua_State *L) { return claim(L, 1); }
static int l_release(lua_State *L) { return claim(L, 0); }

static int l_index(lua_State *L)
{
    lstore *u = luaL_checkudata(L, 1, BG_STORE_META);
    const char *k = luaL_checkstring(L, 2);
    if (!strcmp(k, "dir")) {
        lua_pushstring(L, u->dir ? u->dir : "");
        return 1;
    }
    return bg_lua_push_method(L, BG_STORE_META, k);
}

static int l_tostring(lua_State *L)
{
    lstore *u = luaL_checkudata(L, 1, BG_STORE_META);
    lua_pushfstring(L, "bagnold.Store (%s%s)", u->dir ? u->dir : "closed",
                    u->dir && u->mode == BG_STORE_READ ? ", read-only" : "");
    return 1;
}

static int l_pending_index(lua_State *L)
{
    const bg_measurement *m = bg_lua_check_pending(L, 1);
    const char *k = luaL_checkstring(L, 2);
    if (!strcmp(k, "steps")) lua_pushinteger(L, (lua_Integer)m->steps);
    else if (!strcmp(k, "done")) lua_pushinteger(L, (lua_Integer)m->done);
    else if (!strcmp(k, "samples")) lua_pushinteger(L, (lua_Integer)m->nseries);
    else return bg_lua_error(L, "bagnold.Pending has no field '%s' (steps, done, samples)", k);
    return 1;
}

static const luaL_Reg store_methods[] = {
    {"runs", l_runs}, {"has", l_has}, {"read", l_read}, {"state", l_state},
    {"resume", l_resume}, {"write_file", l_write_file}, {"claim", l_claim}, {"agree", l_agree},
    {"release", l_release}, {"close", l_close}, {NULL, NULL},
};

static const luaL_Reg store_meta[] = {
    {"__index", l_index}, {"__gc", l_close}, {"__close", l_close},
    {"__tostring", l_tostring}, {NULL, NULL},
};

static const luaL_Reg pending_meta[] = {
    {"__index", l_pending_index}, {"__gc", l_pending_gc}, {NULL, NULL},
};

/* An array of N pairs {a, b} from (N, 2) doubles. */
static void push_pairs(lua_State *L, const double *v, int N)
{
    lua_createtable(L, N, 0);
    for (int i = 0; i < N; i++) {
        lua_createtable(L, 2, 0);
        lua_pushnumber(L, v[2 * i]);
        lua_rawseti(L, -2, 1);
        lua_pushnumber(L, v[2 * i + 1]);
        lua_rawseti(L, -2, 2);
        lua_rawseti(L, -2, i + 1);
    }
}

/* bagnold.read_frames(path [, group]): the frames of a trajectory,
 * snapshot or run file with its state, as {N, L, walled, diameter, species,
 * frames = {{step, time, offset, position, velocity, spin}, ...}} (spin, the
 * angular velocities, with friction only; walled: y no periodic direction,
 * the disks between walls). */
#define BG_FRAMES_META "bagnold.Frames"

/* The frames' arrays, owned by a userdata while the tables are built: a
 * memory error there (a long jump) leaves them to the collector. */
static int l_frames_gc(lua_State *L)
{
    bg_frames_free(luaL_checkudata(L, 1, BG_FRAMES_META));
    return 0;
}

static int frames_finite(const bg_frames *f)
{
    int ok = isfinite(f->L) && f->L > 0;
    for (int i = 0; ok && i < f->N; i++)
        ok = isfinite(f->diameter[i]) && f->diameter[i] > 0;
    const size_t n = f->count * 2 * (size_t)f->N;
    for (size_t k = 0; ok && k < n; k++)
        ok = isfinite(f->position[k]) && isfinite(f->velocity[k]);
    for (size_t k = 0; ok && k < f->count; k++)
        ok = isfinite(f->offset[k]) && isfinite(f->time[k]);
    for (size_t k = 0; ok && f->spin && k < f->count * (size_t)f->N; k++)
        ok = isfinite(f->spin[k]);
    return ok;
}

static int l_read_frames(lua_State *L)
{
    const char *path = bg_lua_check_path(L, 1);
    const char *group = (lua_isnoneornil(L, 2) ? NULL : bg_lua_check_path(L, 2));
    bg_frames *held = bg_lua_new_held(L, sizeof *held, BG_FRAMES_META);
    char msg[512];
    if (bg_frames_read(path, group, held, msg, sizeof msg) != BG_OK)
        return bg_lua_error(L, "bagnold.read_frames: %s", msg);
    const bg_frames f = *held;
    if (!frames_finite(&f))  /* what load refuses is never exported either */
        return bg_lua_error(L, "bagnold.read_frames: %s: a box side, diameter, position or "
                            "velocity that is not finite (damaged, or a blown-up run)", path);
    lua_createtable(L, 0, 5);
    lua_pushinteger(L, f.N);
    lua_setfield(L, -2, "N");
    lua_pushnumber(L, f.L);
    lua_setfield(L, -2, "L");
    lua_pushboolean(L, f.walled);
    lua_setfield(L, -2, "walled");
    lua_createtable(L, f.N, 0);
    for (int i = 0; i < f.N; i++) {
        lua_pushnumber(L, f.diameter[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "diameter");
    lua_createtable(L, f.N, 0);
    for (int i = 0; i < f.N; i++) {
        lua_pushinteger(L, f.species[i]);
        lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "species");
    lua_createtable(L, (int)f.count, 0);
    for (size_t k = 0; k < f.count; k++) {
        lua_createtable(L, 0, 5);
        lua_pushinteger(L, f.step[k]);
        lua_setfield(L, -2, "step");
        lua_pushnumber(L, f.time[k]);
        lua_setfield(L, -2, "time");
        lua_pushnumber(L, f.offset[k]);
        lua_setfield(L, -2, "offset");
        push_pairs(L, f.position + k * 2 * (size_t)f.N, f.N);
        lua_setfield(L, -2, "position");
        push_pairs(L, f.velocity + k * 2 * (size_t)f.N, f.N);
        lua_setfield(L, -2, "velocity");
        if (f.spin) {
            lua_createtable(L, f.N, 0);
            for (int i = 0; i < f.N; i++) {
                lua_pushnumber(L, f.spin[k * (size_t)f.N + i]);
                lua_rawseti(L, -2, i + 1);
            }
            lua_setfield(L, -2, "spin");
        }
        lua_rawseti(L, -2, (lua_Integer)k + 1);
    }
    lua_setfield(L, -2, "frames");
    bg_frames_free(held);  /* now, not at the next collection: a trajectory is big */
    return 1;
}

static const luaL_Reg functions[] = {
    {"open", l_open}, {"load", l_load}, {"read_frames", l_read_frames},
    {"write_file", l_write_any_file}, {"make_dir", l_make_dir}, {"same_file", l_same_file},
    {NULL, NULL},
};

void bg_lua_open_store(lua_State *L)
{
    luaL_newmetatable(L, BG_FRAMES_META);
    lua_pushcfunction(L, l_frames_gc);
    lua_setfield(L, -2, "__gc");
    lua_pop(L, 1);
    bg_lua_new_type(L, BG_STORE_META, store_meta, store_methods);
    bg_lua_new_type(L, BG_PENDING_META, pending_meta, NULL);
    luaL_setfuncs(L, functions, 0);  /* into the module table on top */
    /* a stored run's record: what its readers name (reader_keys), and a
     * run's plan (the checkpoint's: its chunk, steps, discard, targets) */
    static const char *const fields[] = {"measurement", "model", "plan_chunk", "plan_steps",
                                         "plan_discard", "plan_max_steps", "plan_target_*", NULL};
    bg_lua_record_fields(L, fields);
}
