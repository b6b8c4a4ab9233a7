# core/engine: disks, box, laws, neighbour lists, forces, steppers, the
# barostat. Sees only itself and the public headers.
add_library(bagnold_engine OBJECT
  status.c rng.c params.c mixture.c timestep.c box.c contact.c neighbors.c near.c angles.c events.c
  system.c forces.c friction.c steppers.c step.c verlet.c overdamped.c integrate.c barostat.c stress.c
  walls.c gravity.c
  collide.c hooks.c)
target_compile_options(bagnold_engine PRIVATE ${BAGNOLD_WARNINGS})
target_include_directories(bagnold_engine PRIVATE ${BAGNOLD_ENGINE_DIR} ${BAGNOLD_INCLUDE_DIR})
set_target_properties(bagnold_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(BAGNOLD_WITH_OPENMP)
  target_link_libraries(bagnold_engine PRIVATE OpenMP::OpenMP_C)
endif()
