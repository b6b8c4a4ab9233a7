/* context.h — the run context: one a process, what the command line chose
 * for the whole script and what the process learns as it runs. bagnold run
 * (cmd/main.c) fills it before the script starts; a stock lua5.4 that
 * requires the module gets its defaults. Progress, the parallel map, the
 * threads, the estimate and the Lua module read it, and the stop signals'
 * handler counts into it. What stays apart is machinery, not choices: the
 * MPI transport (lparallel.c), the log's file (log.c), the Lua state a
 * stop interrupts (progress.c).
 *
 * The Lua face: bagnold.resuming, bagnold.estimating and bagnold.verbose
 * read it, and assigning the first two sets it (lbagnold.c). */
#ifndef BG_LUA_CONTEXT_H
#define BG_LUA_CONTEXT_H

#include <signal.h>
#include <stdint.h>

typedef struct bg_run_context {
    /* chosen on the command line */
    int quiet;              /* --quiet: nothing beside results */
    int resuming;           /* --resume: a finished run is read back, not run again */
    int estimating;         /* --estimate: runs count their work and run nothing */
    int jobs;               /* -j: workers of a parallel map (1: none) */
    int shard, shards;      /* --shard K/N, K from 0 */
    int threads;            /* --threads T: a run's threads (0: automatic, threads.h) */
    double thermo_seconds;  /* --thermo: seconds between thermo lines (0: none) */
    int64_t thermo_steps;   /* --thermo-every N: rows also every N steps (0: not) */
    double thermo_strain;   /* --thermo-every strain=X: and every X strain (0: not),
                             * at the first progress check past each: checks come at
                             * every sample and every 2^22 particle-steps or so */
    /* learnt as it runs */
    int drawing;            /* a progress bar is drawn: a terminal, not quiet, not
                             * into a log, not a worker (whose parent draws) */
    int sharing;            /* processes sharing this machine's cores now (-j's workers) */
    int mpi;                /* an MPI job's rank: its ranks fill the cores */
    volatile sig_atomic_t interrupted;  /* stop requests received (progress.h) */
    volatile sig_atomic_t stop_signal;  /* the last one counted; 0: none */
} bg_run_context;

extern bg_run_context bg_context;

#endif
