# Building the embedding example against an installed bagnold:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-example
cmake_minimum_required(VERSION 3.18)
project(bagnold_example C)
find_package(bagnold 0.1 REQUIRED)
add_executable(shear shear.c)
target_link_libraries(shear PRIVATE bagnold::bagnold)
