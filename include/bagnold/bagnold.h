/* bagnold.h — the bagnold engine's C API, in one include.
 *
 * Units: lengths in small-disk diameters d_s, masses in m0, times in
 * tau_e = sqrt(m0 d_s^2 / k_e) (params.h). Errors: functions that can
 * fail return a bg_status (status.h) and never print or exit; a system
 * keeps the message of its last failure (bg_system_error). Ownership:
 * each header says who frees what; create/destroy pairs are NULL-safe.
 *
 *   system.h      create a system (an opaque handle), read it, change Q,
 *                 rate and dt
 *   observe.h     pressure tensors, energies, dissipation of a configuration
 *   measure.h     advance a system; sampling runs with block-averaged errors
 *   oscillate.h   oscillatory shear: G' and G'' over whole cycles
 *   angles.h      the histogram of contact angles P(theta)
 *   stats.h       running averages with block errors
 *   store.h       HDF5 snapshots (H5MD), run files, results directories
 *   trajectory.h  multi-frame H5MD trajectories, and frames read back
 *   cadence.h     when a long measurement checkpoints
 *   collide.h     the two-body collision experiment and its exact result
 * These headers are all there is: the engine's insides (the neighbour
 * list, the force loop, the HDF5 layer) are neither installed nor
 * exported. See examples/shear.c. Link with -lbagnold (pkg-config bagnold). */
#ifndef BG_BAGNOLD_H
#define BG_BAGNOLD_H

#include <bagnold/version.h>
#include <bagnold/status.h>
#include <bagnold/params.h>
#include <bagnold/system.h>
#include <bagnold/observe.h>
#include <bagnold/angles.h>
#include <bagnold/measure.h>
#include <bagnold/oscillate.h>
#include <bagnold/stats.h>
#include <bagnold/store.h>
#include <bagnold/trajectory.h>
#include <bagnold/cadence.h>
#include <bagnold/collide.h>

#endif
