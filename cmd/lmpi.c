/* lmpi.c — MPI for bagnold run under mpirun (built when OpenMPI is found):
 * the host's side of bagnold.parallel's bg_mpi_ops. The task counter is
 * one integer on rank 0 that every rank increments atomically with MPI-3
 * one-sided operations, so ranks that finish early take more tasks and no
 * rank has to sit idle as a master. */
#define _POSIX_C_SOURCE 200809L
#include "lmpi.h"

#include <mpi.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

static MPI_Win win = MPI_WIN_NULL;
static int64_t *counter = NULL;

static int mpi_size(void)
{
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
}

static int mpi_rank(void)
{
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

static void counter_open(void)
{
    int rank = mpi_rank();
    MPI_Win_allocate(rank == 0 ? (MPI_Aint)sizeof *counter : 0, sizeof *counter, MPI_INFO_NULL,
                     MPI_COMM_WORLD, &counter, &win);
    if (rank == 0) {
        MPI_Win_lock(MPI_LOCK_EXCLUSIVE, 0, 0, win);
        *counter = 0;
        MPI_Win_unlock(0, win);
    }
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Win_lock_all(0, win);
}

static lua_Integer counter_next(void)
{
    const int64_t one = 1;
    int64_t old = 0;
    MPI_Fetch_and_op(&one, &old, MPI_INT64_T, 0, 0, MPI_SUM, win);
    MPI_Win_flush(0, win);
    return (lua_Integer)old + 1;
}

static void counter_close(void)
{
    MPI_Win_unlock_all(win);
    MPI_Win_free(&win);
}

static char *allgather(const char *mine, size_t len, size_t *total)
{
    const int n = mpi_size();
    long long mylen = (long long)len;
    long long *lens = malloc((size_t)n * sizeof *lens);
    int *counts = malloc((size_t)n * sizeof *counts), *displs = malloc((size_t)n * sizeof *displs);
    char *all = NULL;
    *total = 0;
    if (lens && counts && displs
        && MPI_Allgather(&mylen, 1, MPI_LONG_LONG, lens, 1, MPI_LONG_LONG, MPI_COMM_WORLD)
               == MPI_SUCCESS) {
        long long sum = 0;
        for (int r = 0; r < n; r++) {
            displs[r] = (int)sum;
            counts[r] = (int)lens[r];
            sum += lens[r];
        }
        all = sum < INT32_MAX ? malloc(sum ? (size_t)sum : 1) : NULL;
        if (all && MPI_Allgatherv(mine, (int)len, MPI_BYTE, all, counts, displs, MPI_BYTE,
                                  MPI_COMM_WORLD) == MPI_SUCCESS) {
            *total = (size_t)sum;
        } else {
            free(all);
            all = NULL;
        }
    }
    free(lens);
    free(counts);
    free(displs);
    return all;
}

static const bg_mpi_ops ops = {mpi_size, mpi_rank, counter_open, counter_next, counter_close,
                               allgather};

int bg_mpi_launched(void)
{
    return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") || getenv("PMIX_RANK");
}

static pid_t launcher;  /* the parent that started this rank: mpirun or its daemon */

const bg_mpi_ops *bg_mpi_start(int *argc, char ***argv)
{
    launcher = getppid();
#ifdef __linux__
    /* a rank whose launcher dies (mpirun killed) is told as by a batch
     * system's SIGTERM: it writes its checkpoint and stops, instead of
     * running on as an orphan (SIGTERM, which counts once, because mpirun
     * may have forwarded one before it died) */
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != launcher)
        raise(SIGTERM);
#endif
    int provided;
    if (MPI_Init_thread(argc, argv, MPI_THREAD_SINGLE, &provided) != MPI_SUCCESS)
        return NULL;
    return &ops;
}

void bg_mpi_stop(int failed)
{
    if (getppid() != launcher) {
        fflush(NULL);
        _exit(failed);  /* the job is gone: MPI_Abort or MPI_Finalize would wait for it */
    }
    if (failed && mpi_size() > 1)
        MPI_Abort(MPI_COMM_WORLD, failed);  /* a rank waiting in a collective would hang */
    MPI_Finalize();
}
