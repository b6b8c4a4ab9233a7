/* threads.h — how many threads one run gets (threads.c): --threads T, or,
 * by default, one below N = 16384 and otherwise this machine's cores shared
 * among the processes that run at once (-j's workers; one under MPI, whose
 * ranks fill the cores): the run context's threads, sharing and mpi
 * (context.h), which the farm (lparallel.c) sets, so that a system's
 * binding (lsystem.c) asks without seeing the farm. */
#ifndef BG_LUA_THREADS_H
#define BG_LUA_THREADS_H

/* The threads for a system of N disks. */
int bg_lua_threads_for(int N);

/* This machine's online cores (1 to 1024). */
int bg_lua_cores(void);

#endif
