cmake_minimum_required(VERSION 3.18)
# the version is written once, in core/version.h
file(STRINGS core/version.h BAGNOLD_VERSION_LINE REGEX "define BG_VERSION ")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" BAGNOLD_VERSION "${BAGNOLD_VERSION_LINE}")
project(bagnold VERSION ${BAGNOLD_VERSION} LANGUAGES C)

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

# core/: the engine, plain C11
add_library(bagnold_core STATIC
  core/status.c core/rng.c core/params.c core/box.c core/contact.c
  core/neighbors.c core/events.c core/system.c core/forces.c
  core/integrate.c core/observe.c core/stats.c core/measure.c core/collide.c
  core/store_h5.c core/store_state.c core/store_run.c core/store_dir.c)
target_include_directories(bagnold_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_compile_options(bagnold_core PRIVATE ${BAGNOLD_WARNINGS})
# HDF5 (Debian's libhdf5-dev, serial): only core/store_*.c include hdf5.h
find_package(HDF5 REQUIRED COMPONENTS C)
target_include_directories(bagnold_core PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(bagnold_core PRIVATE ${HDF5_C_DEFINITIONS})
target_link_libraries(bagnold_core PUBLIC m PRIVATE ${HDF5_C_LIBRARIES})
set_target_properties(bagnold_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# lua/: the bridge and the bagnold command
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
file(GLOB BAGNOLD_LUA_LIBRARY CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/bagnold/*.lua)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/embedded.c
          "-DSOURCES=${BAGNOLD_LUA_LIBRARY}" -DBASE=${CMAKE_CURRENT_SOURCE_DIR}/lua
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${BAGNOLD_LUA_LIBRARY} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the Lua protocol library")
add_library(bagnold_lua STATIC
  lua/lbagnold.c lua/lsystem.c lua/lstore.c lua/laverage.c lua/options.c lua/progress.c
  ${CMAKE_CURRENT_BINARY_DIR}/embedded.c)
target_include_directories(bagnold_lua PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lua)
target_link_libraries(bagnold_lua PUBLIC bagnold_core PkgConfig::LUA)
target_compile_options(bagnold_lua PRIVATE ${BAGNOLD_WARNINGS})
set_target_properties(bagnold_lua PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(bagnold lua/main.c)
target_link_libraries(bagnold PRIVATE bagnold_lua)
target_compile_options(bagnold PRIVATE ${BAGNOLD_WARNINGS})

# the benchmark, run by hand (see README)
add_executable(bagnold_bench bench/bench.c)
target_link_libraries(bagnold_bench PRIVATE bagnold_core)
target_compile_options(bagnold_bench PRIVATE ${BAGNOLD_WARNINGS})

enable_testing()
add_subdirectory(tests)
