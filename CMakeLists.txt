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

# The layers, one folder and one CMakeLists.txt each (doc/ARCHITECTURE.md):
# core/engine, core/measure and core/store build libbagnold; analysis/ the
# fits and pictures beside it; lua/ the bindings; cmd/ the command. A
# layer's private include path reaches only itself and the layers below
# it, so an include that goes the wrong way does not compile.
set(BAGNOLD_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)  # <bagnold/...>
set(BAGNOLD_ENGINE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/core/engine)
set(BAGNOLD_MEASURE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/core/measure)
set(BAGNOLD_STORE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/core/store)
find_package(PkgConfig REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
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
endif()
# MPI (Debian's libopenmpi-dev): the command farms tasks over ranks
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  set(BAGNOLD_MPI_DEFAULT ON)
else()
  set(BAGNOLD_MPI_DEFAULT OFF)
endif()
option(BAGNOLD_WITH_MPI "Farm sweeps over MPI ranks (needs an MPI, e.g. libopenmpi-dev)"
       ${BAGNOLD_MPI_DEFAULT})

# the public C API, installed as <bagnold/...>; the exports are made from it
set(BAGNOLD_PUBLIC_HEADERS)
foreach(h angles bagnold cadence collide measure observe oscillate params stats status store
          system trajectory version)
  list(APPEND BAGNOLD_PUBLIC_HEADERS ${BAGNOLD_INCLUDE_DIR}/bagnold/${h}.h)
endforeach()
# the Lua protocol library, embedded in the binary and installed: every
# lua/bagnold/*.lua (a glob, so that a new module cannot be left out of both)
file(GLOB BAGNOLD_LUA_LIBRARY CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/bagnold/*.lua)

add_subdirectory(core)
add_subdirectory(analysis)
add_subdirectory(lua)
add_subdirectory(cmd)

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
target_include_directories(bagnold_bench PRIVATE ${BAGNOLD_ENGINE_DIR})  # internals
target_compile_options(bagnold_bench PRIVATE ${BAGNOLD_WARNINGS})
# the pair test over SIMD lanes against the scalar one (doc/PERFORMANCE.md)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  add_executable(bagnold_gather bench/gather.c)
  target_compile_options(bagnold_gather PRIVATE ${BAGNOLD_WARNINGS})
endif()

enable_testing()
add_subdirectory(tests)
