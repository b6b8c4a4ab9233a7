# core/store: HDF5 files of states, runs and trajectories, the results
# directory and its lock. Sees the engine and the measurement; the only
# layer that includes hdf5.h (Debian's libhdf5-dev, serial).
add_library(bagnold_store OBJECT
  atomic_file.c h5.c renamed.c state.c run.c dir.c lock.c trajectory.c profile.c)
target_compile_options(bagnold_store PRIVATE ${BAGNOLD_WARNINGS})
target_include_directories(bagnold_store PRIVATE ${BAGNOLD_STORE_DIR} ${BAGNOLD_MEASURE_DIR}
                           ${BAGNOLD_ENGINE_DIR} ${BAGNOLD_INCLUDE_DIR} ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(bagnold_store PRIVATE ${HDF5_C_DEFINITIONS})
set_target_properties(bagnold_store PROPERTIES POSITION_INDEPENDENT_CODE ON)
