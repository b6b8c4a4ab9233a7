/* bagnold.h — the bagnold engine's C API, in one include.
 *
 * Units: lengths in small-disk diameters d_s, masses in m0, times in
 * tau_e = sqrt(m0 d_s^2 / k_e) (params.h). Errors: functions that can
 * fail return a bg_status (status.h) and never print or exit; a system
 * keeps the message of its last failure (bg_system_error). Ownership:
 * each header says who frees what; create/destroy pairs are NULL-safe.
 *
 *   system.h   create a system, change Q, rate and dt, advance it
 *   observe.h  pressure tensors, energies, dissipation of a configuration
 *   measure.h  sampling runs with block-averaged error bars
 *   store.h    HDF5 snapshots (H5MD), run files, results directories
 *   collide.h  the two-body collision experiment and its exact result
 * See examples/shear.c. Link with -lbagnold (pkg-config bagnold). */
#ifndef BG_BAGNOLD_H
#define BG_BAGNOLD_H

#include "version.h"
#include "status.h"
#include "params.h"
#include "system.h"
#include "observe.h"
#include "measure.h"
#include "stats.h"
#include "store.h"
#include "trajectory.h"
#include "collide.h"

#endif
