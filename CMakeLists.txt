cmake_minimum_required(VERSION 3.18)
# the version is written once, in include/bagnold/version.h
file(STRINGS include/bagnold/version.h BAGNOLD_VERSION_LINE REGEX "define BG_VERSION ")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" BAGNOLD_VERSION "${BAGNOLD_VERSION_LINE}")
project(bagnold VERSION ${BAGNOLD_VERSION} LANGUAGES C)
# libbagnold's ABI, counted apart from the version: 1 when the analysis
# (fits, pictures) left the engine library
set(BAGNOLD_SOVERSION 1)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_C_FLAGS_RELEASE "-O3 -DNDEBUG")

option(BAGNOLD_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(BAGNOLD_WERROR "Treat warnings as errors" OFF)
option(BAGNOLD_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)

set(BAGNOLD_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes
                     -Wmissing-prototypes)
if(BAGNOLD_WERROR)
  list(APPEND BAGNOLD_WARNINGS -Werror)
endif()
if(BAGNOLD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(BAGNOLD_NATIVE)
  add_compile_options(-march=native)
endif()

include(GNUInstallDirs)

# core/: the engine, plain C11, built once and packaged twice: a static
# library (the command, the tests) and a shared one (installed, for C users)
# the public C API (installed as <bagnold/...>); core/ holds the insides
file(GLOB BAGNOLD_PUBLIC_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/bagnold/*.h)
set(BAGNOLD_PUBLIC_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include/bagnold)
include(cmake/exports.cmake)
bagnold_write_exports(${CMAKE_CURRENT_BINARY_DIR}/libbagnold.map ${BAGNOLD_PUBLIC_HEADERS})
# a header edited later reruns cmake, so the exports never fall behind it
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BAGNOLD_PUBLIC_HEADERS})
add_library(bagnold_core_objects OBJECT
  core/status.c core/rng.c core/params.c core/timestep.c core/box.c core/contact.c
  core/neighbors.c core/near.c core/events.c core/system.c core/forces.c core/dynamics.c
  core/step.c core/verlet.c core/overdamped.c core/integrate.c core/barostat.c core/stress.c core/observe.c core/stats.c core/equilibration.c core/measure.c core/collide.c
  core/atomic_file.c core/store_h5.c core/store_state.c core/store_run.c core/store_dir.c core/store_lock.c
  core/store_trajectory.c core/clusters.c)
target_compile_options(bagnold_core_objects PRIVATE ${BAGNOLD_WARNINGS})
target_include_directories(bagnold_core_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core
                           ${BAGNOLD_PUBLIC_DIR})
set_target_properties(bagnold_core_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
# HDF5 (Debian's libhdf5-dev, serial): only core/store_*.c include hdf5.h
find_package(HDF5 REQUIRED COMPONENTS C)
target_include_directories(bagnold_core_objects PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(bagnold_core_objects PRIVATE ${HDF5_C_DEFINITIONS})

find_package(PkgConfig REQUIRED)

# OpenMP (gcc's libgomp): threads inside one large run
find_package(OpenMP COMPONENTS C QUIET)
if(OpenMP_C_FOUND)
  set(BAGNOLD_OPENMP_DEFAULT ON)
else()
  set(BAGNOLD_OPENMP_DEFAULT OFF)
endif()
option(BAGNOLD_WITH_OPENMP "Threads inside one run (OpenMP)" ${BAGNOLD_OPENMP_DEFAULT})
if(BAGNOLD_WITH_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS C)
  target_link_libraries(bagnold_core_objects PRIVATE OpenMP::OpenMP_C)
endif()

foreach(kind core core_shared)
  if(kind STREQUAL "core")
    add_library(bagnold_${kind} STATIC $<TARGET_OBJECTS:bagnold_core_objects>)
    set_target_properties(bagnold_${kind} PROPERTIES EXPORT_NAME bagnold_static)
  else()
    add_library(bagnold_${kind} SHARED $<TARGET_OBJECTS:bagnold_core_objects>)
    set_target_properties(bagnold_${kind} PROPERTIES EXPORT_NAME bagnold
      VERSION ${BAGNOLD_SOVERSION}.${PROJECT_VERSION_MINOR}.${PROJECT_VERSION_PATCH}
      SOVERSION ${BAGNOLD_SOVERSION})
    # only the public API is exported: the insides stay inside
    target_link_options(bagnold_${kind} PRIVATE
      -Wl,--version-script=${CMAKE_CURRENT_BINARY_DIR}/libbagnold.map)
    set_property(TARGET bagnold_${kind} APPEND PROPERTY LINK_DEPENDS
                 ${CMAKE_CURRENT_BINARY_DIR}/libbagnold.map)
  endif()
  set_target_properties(bagnold_${kind} PROPERTIES OUTPUT_NAME bagnold)
  target_include_directories(bagnold_${kind} PUBLIC
    $<BUILD_INTERFACE:${BAGNOLD_PUBLIC_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bagnold>)
  target_link_libraries(bagnold_${kind} PUBLIC m)
endforeach()
target_link_libraries(bagnold_core PUBLIC ${HDF5_C_LIBRARIES})
target_link_libraries(bagnold_core_shared PRIVATE ${HDF5_C_LIBRARIES})
if(BAGNOLD_WITH_OPENMP)
  target_link_libraries(bagnold_core PUBLIC OpenMP::OpenMP_C)
  target_link_libraries(bagnold_core_shared PRIVATE OpenMP::OpenMP_C)
endif()

# the analysis beside the engine, not in it: the fits (GSL, libgsl-dev) and
# pictures of configurations (cairo, libcairo2-dev), for the command and the
# Lua module; libbagnold itself needs only libm, HDF5 and OpenMP
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(bagnold_analysis STATIC core/analysis/fit.c core/analysis/picture.c)
target_compile_options(bagnold_analysis PRIVATE ${BAGNOLD_WARNINGS})
set_target_properties(bagnold_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(bagnold_analysis PUBLIC bagnold_core PkgConfig::GSL PkgConfig::CAIRO)
target_include_directories(bagnold_analysis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)

# lua/: the bridge, compiled once for two openers: the bagnold command
# (Lua linked in) and a C module for a stock lua5.4 (Lua from the host)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
file(GLOB BAGNOLD_LUA_LIBRARY CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/bagnold/*.lua)
string(REPLACE ";" "|" BAGNOLD_LUA_LIBRARY_ARG "${BAGNOLD_LUA_LIBRARY}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/embedded.c
          "-DSOURCES=${BAGNOLD_LUA_LIBRARY_ARG}" -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/lua
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${BAGNOLD_LUA_LIBRARY} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the Lua protocol library"
  VERBATIM)
add_library(bagnold_lua OBJECT
  lua/lbagnold.c lua/lsystem.c lua/lmeasure.c lua/lstore.c lua/laverage.c lua/options.c lua/progress.c
  lua/lparallel.c lua/lserial.c lua/lfit.c lua/log.c lua/sha256.c
  ${CMAKE_CURRENT_BINARY_DIR}/embedded.c)
target_include_directories(bagnold_lua PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lua ${LUA_INCLUDE_DIRS})
target_include_directories(bagnold_lua PRIVATE ${BAGNOLD_PUBLIC_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/core/analysis)
target_compile_options(bagnold_lua PRIVATE ${BAGNOLD_WARNINGS})
set_target_properties(bagnold_lua PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(bagnold lua/main.c)
target_link_libraries(bagnold PRIVATE bagnold_lua bagnold_analysis bagnold_core PkgConfig::LUA)
target_compile_options(bagnold PRIVATE ${BAGNOLD_WARNINGS})
# MPI (Debian's libopenmpi-dev): the command farms tasks over ranks
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  set(BAGNOLD_MPI_DEFAULT ON)
else()
  set(BAGNOLD_MPI_DEFAULT OFF)
endif()
option(BAGNOLD_WITH_MPI "Farm sweeps over MPI ranks (needs an MPI, e.g. libopenmpi-dev)"
       ${BAGNOLD_MPI_DEFAULT})
if(BAGNOLD_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_sources(bagnold PRIVATE lua/lmpi.c)
  target_compile_definitions(bagnold PRIVATE BG_WITH_MPI)
  target_link_libraries(bagnold PRIVATE MPI::MPI_C)
endif()

add_library(bagnold_module MODULE)
target_link_libraries(bagnold_module PRIVATE bagnold_lua bagnold_analysis bagnold_core)
target_link_options(bagnold_module PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/module.map)
set_target_properties(bagnold_module PROPERTIES OUTPUT_NAME bagnold PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/lua)

# installation: the command, the libraries and headers with pkg-config and
# CMake package files, the Lua module and protocol library, the man page
set(BAGNOLD_LUA_CDIR ${CMAKE_INSTALL_LIBDIR}/lua/5.4)
set(BAGNOLD_LUA_LDIR ${CMAKE_INSTALL_DATADIR}/lua/5.4)
install(TARGETS bagnold RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS bagnold_core bagnold_core_shared EXPORT bagnoldTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${BAGNOLD_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bagnold)
install(TARGETS bagnold_module LIBRARY DESTINATION ${BAGNOLD_LUA_CDIR})
install(FILES ${BAGNOLD_LUA_LIBRARY} DESTINATION ${BAGNOLD_LUA_LDIR}/bagnold)
# the man page, generated from the command's own help, so it cannot fall behind
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/bagnold.1
  COMMAND ${CMAKE_COMMAND} -DBAGNOLD=$<TARGET_FILE:bagnold>
          -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/doc/bagnold.1.in
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bagnold.1 -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/manpage.cmake
  DEPENDS bagnold ${CMAKE_CURRENT_SOURCE_DIR}/doc/bagnold.1.in
          ${CMAKE_CURRENT_SOURCE_DIR}/cmake/manpage.cmake
  COMMENT "The man page, from bagnold --help")
add_custom_target(bagnold_manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/bagnold.1)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bagnold.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
include(CMakePackageConfigHelpers)
set(BAGNOLD_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bagnold)
install(EXPORT bagnoldTargets NAMESPACE bagnold:: DESTINATION ${BAGNOLD_CMAKE_DIR})
configure_package_config_file(cmake/bagnoldConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfig.cmake INSTALL_DESTINATION ${BAGNOLD_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/bagnoldConfigVersion.cmake DESTINATION ${BAGNOLD_CMAKE_DIR})
set(BAGNOLD_PC_OPENMP "")
if(BAGNOLD_WITH_OPENMP)
  set(BAGNOLD_PC_OPENMP ${OpenMP_C_FLAGS})
endif()
file(RELATIVE_PATH BAGNOLD_PC_UP ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
  ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/bagnold.pc.in ${CMAKE_CURRENT_BINARY_DIR}/bagnold.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bagnold.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# the example of embedding the core in a C program
add_executable(bagnold_example examples/shear.c)
target_link_libraries(bagnold_example PRIVATE bagnold_core)
target_compile_options(bagnold_example PRIVATE ${BAGNOLD_WARNINGS})

# the benchmark, run by hand (see README)
add_executable(bagnold_bench bench/bench.c)
target_link_libraries(bagnold_bench PRIVATE bagnold_core)
target_include_directories(bagnold_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)  # internals
target_compile_options(bagnold_bench PRIVATE ${BAGNOLD_WARNINGS})

enable_testing()
add_subdirectory(tests)
