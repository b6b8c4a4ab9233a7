/* threads.c — the threads of one run (threads.h). */
#include "threads.h"

#include <unistd.h>

#define THREADS_FROM_N 16384  /* below this, threads cost more than they give */

static int threads_option = 0;  /* --threads T; 0: automatic */
static int sharing = 1;         /* processes sharing this machine's cores now */
static int under_mpi = 0;

void bg_lua_threads_set(int T)
{
    threads_option = T < 0 ? 0 : T;
}

void bg_lua_threads_share(int processes, int mpi)
{
    sharing = processes < 1 ? 1 : processes;
    under_mpi = mpi;
}

int bg_lua_threads_for(int N)
{
    if (threads_option > 0)
        return threads_option;
    if (N < THREADS_FROM_N || under_mpi)
        return 1;
    int t = bg_lua_cores() / sharing;
    return t < 1 ? 1 : t;
}

int bg_lua_cores(void)
{
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    return n < 1 ? 1 : n > 1024 ? 1024 : (int)n;
}
