# core/measure: observables, events' summaries, statistics, equilibration,
# measurements, clusters. Sees the engine below it.
add_library(bagnold_measure OBJECT
  observe.c layers.c stats.c equilibration.c measure.c clusters.c oscillate.c)
target_compile_options(bagnold_measure PRIVATE ${BAGNOLD_WARNINGS})
target_include_directories(bagnold_measure PRIVATE ${BAGNOLD_MEASURE_DIR} ${BAGNOLD_ENGINE_DIR}
                           ${BAGNOLD_INCLUDE_DIR})
set_target_properties(bagnold_measure PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(BAGNOLD_WITH_OPENMP)
  target_link_libraries(bagnold_measure PRIVATE OpenMP::OpenMP_C)
endif()
