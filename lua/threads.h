/* threads.h — how many threads one run gets (threads.c): --threads T, or,
 * by default, one below N = 16384 and otherwise this machine's cores shared
 * among the processes that run at once (-j's workers; one under MPI, whose
 * ranks fill the cores). Apart from the farm (lparallel.c), which tells it
 * how many processes share the cores, so that a system's binding
 * (lsystem.c) asks without seeing the farm. */
#ifndef BG_LUA_THREADS_H
#define BG_LUA_THREADS_H

/* --threads T (0: automatic). */
void bg_lua_threads_set(int T);

/* `processes` share this machine's cores from now on; `mpi`: the ranks of
 * an MPI job do (one thread each). */
void bg_lua_threads_share(int processes, int mpi);

/* The threads for a system of N disks. */
int bg_lua_threads_for(int N);

/* This machine's online cores (1 to 1024). */
int bg_lua_cores(void);

#endif
