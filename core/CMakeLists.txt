# core/: libbagnold, three layers with dependencies pointing one way
# (doc/ARCHITECTURE.md): the engine reads neither of the others, the
# measurement reads the engine, the store reads both. Each is an OBJECT
# library whose private include path holds only itself and what is below,
# so a wrong-way include fails to compile; and each layer with the ones
# below it links alone (--no-undefined), so a wrong-way call fails to link.
# The objects are packaged twice: a static library (the command, the
# tests) and a shared one (installed, for C users).
include(${PROJECT_SOURCE_DIR}/cmake/exports.cmake)
bagnold_write_exports(${PROJECT_BINARY_DIR}/libbagnold.map ${BAGNOLD_PUBLIC_HEADERS})
# a header edited later reruns cmake, so the exports never fall behind it
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${BAGNOLD_PUBLIC_HEADERS})

add_subdirectory(engine)
add_subdirectory(measure)
add_subdirectory(store)

# the link check: a layer and those below it, with nothing undefined
set(BAGNOLD_LAYER_LIBS m)
if(BAGNOLD_WITH_OPENMP)
  list(APPEND BAGNOLD_LAYER_LIBS OpenMP::OpenMP_C)
endif()
add_library(bagnold_engine_alone SHARED $<TARGET_OBJECTS:bagnold_engine>)
add_library(bagnold_measure_alone SHARED $<TARGET_OBJECTS:bagnold_engine>
            $<TARGET_OBJECTS:bagnold_measure>)
foreach(layer engine measure)
  target_link_libraries(bagnold_${layer}_alone PRIVATE ${BAGNOLD_LAYER_LIBS})
  target_link_options(bagnold_${layer}_alone PRIVATE -Wl,--no-undefined)
endforeach()

set(BAGNOLD_CORE_OBJECTS $<TARGET_OBJECTS:bagnold_engine> $<TARGET_OBJECTS:bagnold_measure>
    $<TARGET_OBJECTS:bagnold_store>)
foreach(kind core core_shared)
  if(kind STREQUAL "core")
    add_library(bagnold_${kind} STATIC ${BAGNOLD_CORE_OBJECTS})
    set_target_properties(bagnold_${kind} PROPERTIES EXPORT_NAME bagnold_static)
  else()
    add_library(bagnold_${kind} SHARED ${BAGNOLD_CORE_OBJECTS})
    set_target_properties(bagnold_${kind} PROPERTIES EXPORT_NAME bagnold
      VERSION ${BAGNOLD_SOVERSION}.${PROJECT_VERSION_MINOR}.${PROJECT_VERSION_PATCH}
      SOVERSION ${BAGNOLD_SOVERSION})
    # only the public API is exported: the insides stay inside
    target_link_options(bagnold_${kind} PRIVATE
      -Wl,--version-script=${PROJECT_BINARY_DIR}/libbagnold.map)
    set_property(TARGET bagnold_${kind} APPEND PROPERTY LINK_DEPENDS
                 ${PROJECT_BINARY_DIR}/libbagnold.map)
  endif()
  set_target_properties(bagnold_${kind} PROPERTIES OUTPUT_NAME bagnold
    ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_include_directories(bagnold_${kind} PUBLIC
    $<BUILD_INTERFACE:${BAGNOLD_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(bagnold_${kind} PUBLIC m)
endforeach()
target_link_libraries(bagnold_core PUBLIC ${HDF5_C_LIBRARIES})
target_link_libraries(bagnold_core_shared PRIVATE ${HDF5_C_LIBRARIES})
if(BAGNOLD_WITH_OPENMP)
  target_link_libraries(bagnold_core PUBLIC OpenMP::OpenMP_C)
  target_link_libraries(bagnold_core_shared PRIVATE OpenMP::OpenMP_C)
endif()
