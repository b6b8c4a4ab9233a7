# Unit and physics tests of the core: one executable per module.
set(BAGNOLD_UNIT_TESTS box rng params neighbors collide integrate stats measure)
foreach(t IN LISTS BAGNOLD_UNIT_TESTS)
  add_executable(test_${t} unit/test_${t}.c)
  target_link_libraries(test_${t} PRIVATE bagnold_core)
  target_compile_options(test_${t} PRIVATE ${BAGNOLD_WARNINGS})
  add_test(NAME unit.${t} COMMAND test_${t})
  set_tests_properties(unit.${t} PROPERTIES LABELS unit)
endforeach()

# Physics validations: a short variant in the default run, the long one
# under the `slow` label (ctest -L slow).
add_executable(test_physics unit/test_physics.c)
target_link_libraries(test_physics PRIVATE bagnold_core)
target_compile_options(test_physics PRIVATE ${BAGNOLD_WARNINGS})
add_test(NAME physics.balance COMMAND test_physics balance short)
add_test(NAME physics.regression COMMAND test_physics regression)
add_test(NAME physics.balance_long COMMAND test_physics balance long)
set_tests_properties(physics.balance physics.regression PROPERTIES LABELS physics)
set_tests_properties(physics.balance_long PROPERTIES LABELS "physics;slow")

# Lua tests, run through the bagnold command itself.
foreach(t api errors ladder)
  add_test(NAME lua.${t} COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_${t}.lua)
  set_tests_properties(lua.${t} PROPERTIES LABELS lua)
endforeach()
add_test(NAME lua.cli COMMAND bagnold run --quiet ${CMAKE_CURRENT_SOURCE_DIR}/lua/test_cli.lua
         $<TARGET_FILE:bagnold>)
set_tests_properties(lua.cli PROPERTIES LABELS lua)
