/* lmpi.h — MPI in the bagnold command (lmpi.c), when built with it. */
#ifndef BG_LUA_MPI_H
#define BG_LUA_MPI_H

#include "lparallel.h"

/* Whether this process was started by mpirun (or another MPI launcher). */
int bg_mpi_launched(void);

/* MPI_Init; the operations for bagnold.parallel, or NULL if it failed. */
const bg_mpi_ops *bg_mpi_start(int *argc, char ***argv);

/* MPI_Finalize, or MPI_Abort when this rank failed and others may wait. */
void bg_mpi_stop(int failed);

#endif
