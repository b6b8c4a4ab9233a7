# cmd/: the bagnold command, main in the style of lua.c, and its MPI farm
# (Debian's libopenmpi-dev), over the bindings of lua/.
add_executable(bagnold main.c)
target_link_libraries(bagnold PRIVATE bagnold_lua bagnold_analysis bagnold_core PkgConfig::LUA)
target_compile_options(bagnold PRIVATE ${BAGNOLD_WARNINGS})
target_include_directories(bagnold PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${BAGNOLD_INCLUDE_DIR})
set_target_properties(bagnold PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(BAGNOLD_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_sources(bagnold PRIVATE lmpi.c)
  target_compile_definitions(bagnold PRIVATE BG_WITH_MPI)
  target_link_libraries(bagnold PRIVATE MPI::MPI_C)
endif()
