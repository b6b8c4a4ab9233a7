# analysis/: beside the engine, not in it: the fits (GSL, libgsl-dev) and
# pictures of configurations (cairo, libcairo2-dev), for the command and the
# Lua module; libbagnold itself needs only libm, HDF5 and OpenMP. The
# pictures read the engine's insides (system_impl.h), nothing above it.
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(bagnold_analysis STATIC fit.c picture.c)
target_compile_options(bagnold_analysis PRIVATE ${BAGNOLD_WARNINGS})
set_target_properties(bagnold_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(bagnold_analysis PUBLIC bagnold_core PkgConfig::GSL PkgConfig::CAIRO)
target_include_directories(bagnold_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(bagnold_analysis PRIVATE ${BAGNOLD_ENGINE_DIR})
