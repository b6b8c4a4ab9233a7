# Unit and physics tests of the core: one executable per module. They test
# its insides too, through this explicit private include path.
set(BAGNOLD_PRIVATE_DIR ${BAGNOLD_ENGINE_DIR} ${BAGNOLD_MEASURE_DIR} ${BAGNOLD_STORE_DIR})
# the one maker of systems the tests share (make_system.h)
add_library(bagnold_test_support STATIC unit/make_system.c)
target_link_libraries(bagnold_test_support PUBLIC bagnold_core)
target_compile_options(bagnold_test_support PRIVATE ${BAGNOLD_WARNINGS})
set(BAGNOLD_UNIT_TESTS box rng params neighbors collide integrate stats equilibration measure store threads
    clusters laws timestep oscillate mixture friction cohesion)
foreach(t IN LISTS BAGNOLD_UNIT_TESTS)
  add_executable(test_${t} unit/test_${t}.c)
  target_link_libraries(test_${t} PRIVATE bagnold_test_support bagnold_core)
  target_include_directories(test_${t} PRIVATE ${BAGNOLD_PRIVATE_DIR})
  target_compile_options(test_${t} PRIVATE ${BAGNOLD_WARNINGS})
  add_test(NAME unit.${t} COMMAND test_${t})
  set_tests_properties(unit.${t} PROPERTIES LABELS unit)
endforeach()

# Files crafted to lie, and bit flips checked against h5dump: HDF5 itself
# makes the crafted ones, so this test links it.
add_executable(test_crafted unit/test_crafted.c)
target_link_libraries(test_crafted PRIVATE bagnold_core)
target_include_directories(test_crafted PRIVATE ${HDF5_C_INCLUDE_DIRS} ${BAGNOLD_PRIVATE_DIR})
target_compile_definitions(test_crafted PRIVATE ${HDF5_C_DEFINITIONS})
target_compile_options(test_crafted PRIVATE ${BAGNOLD_WARNINGS})
add_test(NAME store.crafted COMMAND test_crafted 150)
set_tests_properties(store.crafted PROPERTIES LABELS store)

# Physics validations: a short variant in the default run, the long one
# under the `slow` label (ctest -L slow).
add_executable(test_physics unit/test_physics.c)
target_link_libraries(test_physics PRIVATE bagnold_test_support bagnold_core)
target_include_directories(test_physics PRIVATE ${BAGNOLD_PRIVATE_DIR})
target_compile_options(test_physics PRIVATE ${BAGNOLD_WARNINGS})
add_test(NAME physics.balance COMMAND test_physics balance short)
add_test(NAME physics.regression COMMAND test_physics regression)
add_test(NAME physics.balance_long COMMAND test_physics balance long)
set_tests_properties(physics.balance physics.regression PROPERTIES LABELS physics)
set_tests_properties(physics.balance_long PROPERTIES LABELS "physics;slow")

# Lua tests, run through the bagnold command itself.
foreach(t api errors ladder store laws pressure dt adaptive hardcore detector continuation
          parameters configuration cohesion walls context)
  add_test(NAME lua.${t} COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_${t}.lua)
  set_tests_properties(lua.${t} PROPERTIES LABELS lua)
endforeach()
# friction's options, names, tables and a sweep on the worker farm (-j 2)
add_test(NAME lua.friction COMMAND bagnold run --quiet -j 2
         ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_friction.lua)
set_tests_properties(lua.friction PROPERTIES LABELS lua)
foreach(j 1 3)
  add_test(NAME lua.parallel_j${j} COMMAND bagnold run --quiet -j ${j}
           ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_parallel.lua)
  set_tests_properties(lua.parallel_j${j} PROPERTIES LABELS lua)
endforeach()
add_test(NAME lua.cli COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_cli.lua
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.cli PROPERTIES LABELS lua)
add_test(NAME lua.oscillate COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_oscillate.lua
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.oscillate PROPERTIES LABELS lua)
# size mixtures through Lua: bit identity, phi, misuse, the store, names,
# tables, --resume and -j 2, bagnold plot
add_test(NAME lua.mixtures COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_mixtures.lua
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.mixtures PROPERTIES LABELS lua)
add_test(NAME lua.table COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_table.lua
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.table PROPERTIES LABELS lua)
add_test(NAME lua.newuser COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_newuser.lua
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.newuser PROPERTIES LABELS lua)
# -j's progress on a terminal (a pty): lines that do not run together
add_test(NAME lua.progress COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_progress.py
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.progress PROPERTIES LABELS lua)
add_test(NAME lua.safety COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_safety.lua
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.safety PROPERTIES LABELS lua)
# the Lua library's requires form layers, with no loop (lazy requires included)
add_test(NAME lua.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_layers.py
         ${PROJECT_SOURCE_DIR}/lua/bagnold)
set_tests_properties(lua.layers PROPERTIES LABELS lua)

# MPI in the tests that kill and resume sweeps (not under the sanitizers:
# OpenMPI's unloaded plugins leak, untraceably).
if(BAGNOLD_SANITIZE)
  set(bagnold_mpi_test nompi)
else()
  set(bagnold_mpi_test mpi)
endif()

# The store: a sweep killed at random moments and resumed (short and long),
# and the loader fuzzed with bit flips at length.
add_test(NAME store.resume COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_resume.sh
         $<TARGET_FILE:bagnold> 8)
# the same for a polydisperse sweep: its checkpoints carry the drawn radii
add_test(NAME store.resume_poly COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_resume.sh
         $<TARGET_FILE:bagnold> 5 "poly=1 strain=0.3")
set_tests_properties(store.resume_poly PROPERTIES LABELS store)
add_test(NAME store.resume_long COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_resume.sh
         $<TARGET_FILE:bagnold> 60)
# the same, measured to a target in chunks with the automatic discard
add_test(NAME store.resume_adaptive COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_resume.sh
         $<TARGET_FILE:bagnold> 5 "adaptive=1 strain=0.3")
# the same with friction: springs and spins resumed bit for bit
add_test(NAME store.resume_friction COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_resume.sh
         $<TARGET_FILE:bagnold> 5 "friction=0.5")
# a run stopped by SIGTERM and resumed under other settings is refused
add_test(NAME store.resume_plan COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_resume_plan.sh
         $<TARGET_FILE:bagnold>)
# Signals a batch system sends (TERM, HUP, XCPU, USR1) and Ctrl-C: a
# checkpoint of every live run under -j 1, -j 2 and mpirun, resumed bit for bit
# (runs of 20 strain; under the sanitizers, 8 times slower, of 4).
if(BAGNOLD_SANITIZE)
  set(bagnold_signals_strain 4)
else()
  set(bagnold_signals_strain 20)
endif()
add_test(NAME store.signals COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_signals.sh
         $<TARGET_FILE:bagnold> ${bagnold_mpi_test} ${bagnold_signals_strain})
# The ETA of a resumed measurement: what this process did against what is left
# (timed on the plain build only, where a run of 6e6 steps takes seconds).
if(NOT BAGNOLD_SANITIZE)
  add_test(NAME store.eta COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_eta.sh
           $<TARGET_FILE:bagnold>)
  set_tests_properties(store.eta PROPERTIES LABELS store)
endif()
# The log a batch job keeps: its header, a stop signal, appending, pandas reading it.
add_test(NAME store.log COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_log.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(store.log PROPERTIES SKIP_RETURN_CODE 77)
# A trajectory streamed to the disk: SIGKILL leaves the frames so far; a resume appends.
add_test(NAME store.dump COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_dump.sh
         $<TARGET_FILE:bagnold>)
add_test(NAME store.format1 COMMAND bagnold run --quiet --resume
         ${CMAKE_CURRENT_SOURCE_DIR}/store/test_format1.lua)
add_test(NAME store.readers COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_readers.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(store.readers PROPERTIES SKIP_RETURN_CODE 77)
# results directories from someone else: planted links, attributes that
# lie, links to FIFOs, odd names (run under ASan in CI like every test)
add_test(NAME store.hostile COMMAND /usr/bin/python3
         ${CMAKE_CURRENT_SOURCE_DIR}/store/test_hostile.py $<TARGET_FILE:bagnold>)
set_tests_properties(store.hostile PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME store.lock COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_lock.sh
         $<TARGET_FILE:bagnold>)
add_test(NAME store.fuzz_long COMMAND test_store 5000)
add_test(NAME store.full_disk COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/store/test_full_disk.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(store.full_disk PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(store.resume store.resume_adaptive store.resume_friction store.resume_plan store.signals store.log store.dump
                     store.full_disk store.format1 store.readers store.hostile store.lock
                     PROPERTIES LABELS store)
set_tests_properties(store.resume_long store.fuzz_long PROPERTIES LABELS "store;slow")
# Every script of scripts/ has a cost under --estimate; the README's campaign figures are it.
# error bars calibrated against 32 independent runs (the short variant)
add_test(NAME scripts.calibrate COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_calibrate.sh
         $<TARGET_FILE:bagnold>)
set_tests_properties(scripts.calibrate PROPERTIES LABELS lua)
add_test(NAME scripts.estimate COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_estimate.sh
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR})
set_tests_properties(scripts.estimate PROPERTIES LABELS lua)
# Trajectories for ASE (XYZ with elements) and HOOMD-blue (GSD by scripts/to_gsd.py).
add_test(NAME store.export COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_export.py
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR})
set_tests_properties(store.export PROPERTIES LABELS store SKIP_RETURN_CODE 77)
# A data file that LAMMPS itself wrote (write_data), read by bagnold.configuration to the last digit.
add_test(NAME store.lammps COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_lammps.py
         $<TARGET_FILE:bagnold>)
set_tests_properties(store.lammps PROPERTIES LABELS store SKIP_RETURN_CODE 77)
# python/bagnold_results: a results directory as pandas frames, as bagnold table gives them
add_test(NAME store.python COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_python.py
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR})
set_tests_properties(store.python PROPERTIES LABELS store SKIP_RETURN_CODE 77)
# The README's lua and python snippets run as pasted, in order.
add_test(NAME scripts.readme COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_readme.py
         $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/README.md)
set_tests_properties(scripts.readme PROPERTIES LABELS lua SKIP_RETURN_CODE 77)
# Analysis and figures: the fits recover known parameters; every figure is drawn.
add_test(NAME analysis.fit COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_fit.lua)
add_test(NAME analysis.plot COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_plot.sh
         $<TARGET_FILE:bagnold>)
# A picture's strip keeps its caption and legend inside the picture.
add_executable(test_picture analysis/test_picture.c)
target_link_libraries(test_picture PRIVATE bagnold_test_support bagnold_analysis)
target_compile_options(test_picture PRIVATE ${BAGNOLD_WARNINGS})
add_test(NAME analysis.picture COMMAND test_picture)
# The account's claims as data: each entry has the paper's words and names a rule defined once.
add_test(NAME analysis.claims COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_claims.lua)
add_test(NAME analysis.judges COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_judges.lua)
set_tests_properties(analysis.fit analysis.plot analysis.picture analysis.claims analysis.judges
                     PROPERTIES LABELS analysis)

# The regression suite: committed campaign points recomputed (scripts/
# regression.lua), and proof that it fails when the physics is wrong.
# Not under the sanitizers: minutes of simulation that they would make hours.
if(NOT BAGNOLD_SANITIZE)
  add_test(NAME regression.paper COMMAND bagnold run --quiet -j 2
           ${CMAKE_SOURCE_DIR}/scripts/regression.lua data=${CMAKE_SOURCE_DIR}/data/paper)
  add_test(NAME regression.detects COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/regression/test_detects.sh
           $<TARGET_FILE:bagnold> ${CMAKE_SOURCE_DIR}/scripts/regression.lua
           ${CMAKE_SOURCE_DIR}/data/paper)
  set_tests_properties(regression.paper regression.detects PROPERTIES LABELS regression
                       RUN_SERIAL TRUE)
endif()

# Parallel sweeps: -j, shards, a killed worker, MPI ranks: the same numbers.
add_test(NAME parallel.sweep COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/parallel/test_parallel.sh
         $<TARGET_FILE:bagnold> ${bagnold_mpi_test})
set_tests_properties(parallel.sweep PROPERTIES LABELS parallel)

if(BAGNOLD_SANITIZE)
  # libhdf5 itself leaks a little on some damaged files; our code may not
  get_property(bagnold_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${bagnold_tests} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()

# Installation into a temporary prefix, used from C (pkg-config, CMake)
# and from a stock lua5.4. Not in the sanitizer build: its module would
# need the sanitizer's runtime loaded first.
if(NOT BAGNOLD_SANITIZE)
  add_test(NAME install COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh
           ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(install PROPERTIES LABELS install)
endif()
add_test(NAME example COMMAND bagnold_example 64)
set_tests_properties(example PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "B_p = ")

# the house's rules, read from the sources: the layers' includes point one
# way and make no loops (doc/ARCHITECTURE.md)
add_test(NAME house.layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/house/test_layers.py
         ${PROJECT_SOURCE_DIR})
set_tests_properties(house.layers PROPERTIES LABELS house)
# and the calls, read from the objects: no loop, none from a layer below
add_test(NAME house.calls COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/house/test_calls.py
         ${PROJECT_BINARY_DIR})
set_tests_properties(house.calls PROPERTIES LABELS house)
