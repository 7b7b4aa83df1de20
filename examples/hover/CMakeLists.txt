# A standalone consumer of the installed quadsim package (docs/api.md):
#   cmake -S examples/hover -B build-hover -DCMAKE_PREFIX_PATH=/where/quadsim/is/installed
#   cmake --build build-hover && ./build-hover/hover
cmake_minimum_required(VERSION 3.22)
project(quadsim_hover_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(quadsim 0.2 REQUIRED)
add_executable(hover hover.cpp)
# The tick alone: the engine and the layers below it (no scenario files, no renderer).
target_link_libraries(hover PRIVATE quadsim::engine)
