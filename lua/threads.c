/* threads.c — the threads of one run (threads.h). */
#include "threads.h"
#include "context.h"

#include <unistd.h>

#define THREADS_FROM_N 16384  /* below this, threads cost more than they give */

int bg_lua_threads_for(int N)
{
    if (bg_context.threads > 0)
        return bg_context.threads;
    if (N < THREADS_FROM_N || bg_context.mpi)
        return 1;
    int t = bg_lua_cores() / (bg_context.sharing > 1 ? bg_context.sharing : 1);
    return t < 1 ? 1 : t;
}

int bg_lua_cores(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > 1024 ? 1024 : (int)n;
}
