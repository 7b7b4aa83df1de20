# Your own controller under quadsim's scenario tests (docs/controllers.md, "Your own
# controller"): a standalone consumer of the installed package.
#   cmake -S examples/custom_controller -B build-pid -DCMAKE_PREFIX_PATH=/where/quadsim/is/installed
#   cmake --build build-pid
#   ./build-pid/custom_controller --junit junit.xml SCENARIO_OR_FOLDER...
cmake_minimum_required(VERSION 3.22)
project(quadsim_custom_controller_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(quadsim 0.2 REQUIRED)
add_executable(custom_controller custom_controller.cpp pid.cpp)
# Suites and JUnit (quadsim::batch): no renderer linked.
target_link_libraries(custom_controller PRIVATE quadsim::batch)
