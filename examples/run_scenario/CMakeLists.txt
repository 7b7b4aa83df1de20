# A standalone consumer of the installed quadsim package (docs/api.md):
#   cmake -S examples/run_scenario -B build-run -DCMAKE_PREFIX_PATH=/where/quadsim/is/installed
#   cmake --build build-run && ./build-run/run_scenario [SCENARIO.yaml]
cmake_minimum_required(VERSION 3.22)
project(quadsim_run_scenario_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(quadsim 0.2 REQUIRED)
add_executable(run_scenario run_scenario.cpp)
# Loading and running scenarios, no renderer: quadsim::run links no OSMesa, FFmpeg or
# FreeType (tests/cli/examples.sh checks what the program loads).
target_link_libraries(run_scenario PRIVATE quadsim::run)
