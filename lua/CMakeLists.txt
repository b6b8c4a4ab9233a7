# lua/: the bindings, compiled once for two openers: the bagnold command
# (cmd/, Lua linked in) and a C module for a stock lua5.4 (Lua from the
# host). They see the public API and the analysis, no insides of the core.
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4 GLOBAL)
string(REPLACE ";" "|" BAGNOLD_LUA_LIBRARY_ARG "${BAGNOLD_LUA_LIBRARY}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/embedded.c
          "-DSOURCES=${BAGNOLD_LUA_LIBRARY_ARG}" -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  DEPENDS ${BAGNOLD_LUA_LIBRARY} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
  COMMENT "Embedding the Lua protocol library"
  VERBATIM)
add_library(bagnold_lua OBJECT
  lbagnold.c lsystem.c lmeasure.c loscillate.c llayers.c lprofile.c lstore.c laverage.c options.c context.c progress.c threads.c lparallel.c
  lserial.c lfit.c log.c printable.c sha256.c ${CMAKE_CURRENT_BINARY_DIR}/embedded.c)
target_include_directories(bagnold_lua PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${LUA_INCLUDE_DIRS})
target_include_directories(bagnold_lua PRIVATE ${BAGNOLD_INCLUDE_DIR}
                           $<TARGET_PROPERTY:bagnold_analysis,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(bagnold_lua PRIVATE ${BAGNOLD_WARNINGS})
set_target_properties(bagnold_lua PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(bagnold_module MODULE)
target_link_libraries(bagnold_module PRIVATE bagnold_lua bagnold_analysis bagnold_core)
target_link_options(bagnold_module PRIVATE
  -Wl,--version-script=${PROJECT_SOURCE_DIR}/cmake/module.map)
set_target_properties(bagnold_module PROPERTIES OUTPUT_NAME bagnold PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lua)
