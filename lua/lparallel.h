/* lparallel.h — bagnold.parallel (lparallel.c): map over independent
 * tasks with forked workers, MPI ranks, or in this process. */
#ifndef BG_LUA_PARALLEL_H
#define BG_LUA_PARALLEL_H

#include <lua.h>
#include <stddef.h>

/* What map needs of MPI; the host provides it when it runs under mpirun
 * (lmpi.c), so that neither the module nor the core depends on MPI. */
typedef struct bg_mpi_ops {
    int (*size)(void);
    int (*rank)(void);
    void (*counter_open)(void);          /* collective: a shared task counter at 0 */
    lua_Integer (*counter_next)(void);   /* atomically: the counter plus one */
    void (*counter_close)(void);         /* collective */
    /* collective: every rank's bytes, concatenated in rank order (malloc'd) */
    char *(*allgather)(const char *mine, size_t len, size_t *total);
} bg_mpi_ops;

/* Uses MPI for map when ops reports more than one rank. */
void bg_lua_parallel_set_mpi(const bg_mpi_ops *ops);

/* Sets field `parallel` of the module table on top. */
void bg_lua_open_parallel(lua_State *L);

#endif
