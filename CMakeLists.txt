cmake_minimum_required(VERSION 3.22)
project(quadsim VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Position-independent: the libraries also go into shared objects (a Python module).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# compile_commands.json: the layer check (tests/cli/layers.py) preprocesses each file with
# its own command.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADSIM_WERROR "Treat warnings as errors" OFF)
option(QUADSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUADSIM_BENCH "Build the benchmarks in bench/" ON)
option(QUADSIM_TESTS "Build the tests in tests/" ON)
option(QUADSIM_APPS "Build the command line in apps/" ON)
option(QUADSIM_PYTHON "Build the Python module in python/ (where pybind11 is installed)" ON)
option(QUADSIM_MPI "Build quadsim-mpi (where Open MPI is installed)" ON)
option(QUADSIM_FUZZ "Build the libFuzzer target tests/fuzz (clang; instruments every library)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(QUADSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(QUADSIM_SANITIZE OR QUADSIM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(QUADSIM_SANITIZE)
  # -O1, as AddressSanitizer's docs advise: it keeps the reports' frames, and here it
  # compiles a third faster than -O2 (scenario/config/spec.cpp: 42 s against 61 s).
  add_compile_options(-O1)
endif()
if(QUADSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QUADSIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
set(QUADSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/quadsim)
set(QUADSIM_INSTALL_ASSETDIR ${CMAKE_INSTALL_DATADIR}/quadsim/assets)

# --- Dependencies (Debian 12 packages; apps/setup.sh installs them) ---------
# cmake/quadsimDependencies.cmake finds them, here and for consumers of the installed
# package alike. Bullet is double precision only (bullet-float64.pc).
include(${PROJECT_SOURCE_DIR}/cmake/quadsimDependencies.cmake)

# quadsim_add_library(NAME [INTERFACE] sources...): the target quadsim_NAME, exported and
# aliased as quadsim::NAME, with the public headers under include/quadsim/ (the layer
# folders, linked from include/quadsim/).
function(quadsim_add_library name)
  add_library(quadsim_${name} ${ARGN})
  add_library(quadsim::${name} ALIAS quadsim_${name})
  set_target_properties(quadsim_${name} PROPERTIES EXPORT_NAME ${name})
  set(scope PUBLIC)
  if("${ARGV1}" STREQUAL "INTERFACE")
    set(scope INTERFACE)
  endif()
  target_include_directories(quadsim_${name} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS quadsim_${name} EXPORT quadsimTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# The build tree finds its assets at run time as an installed tree does (world/assets.hpp):
# beside its programs.
if(NOT PROJECT_BINARY_DIR STREQUAL PROJECT_SOURCE_DIR)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${PROJECT_BINARY_DIR}/assets SYMBOLIC)
endif()

# The layers, bottom to top; each links only the ones below it.
add_subdirectory(fields)
add_subdirectory(models)
add_subdirectory(estimation)
add_subdirectory(controllers)
add_subdirectory(world)
add_subdirectory(engine)
add_subdirectory(sitl)
add_subdirectory(render)
add_subdirectory(scenario)

# quadsim::quadsim: every layer, for consumers that want the whole API (the target is
# quadsim_all here, since the command line is `quadsim`).
add_library(quadsim_all INTERFACE)
add_library(quadsim::quadsim ALIAS quadsim_all)
set_target_properties(quadsim_all PROPERTIES EXPORT_NAME quadsim)
target_link_libraries(quadsim_all INTERFACE quadsim_scenario)
install(TARGETS quadsim_all EXPORT quadsimTargets)

if(QUADSIM_APPS)
  add_subdirectory(apps)
endif()
if(QUADSIM_PYTHON AND NOT QUADSIM_FUZZ)
  add_subdirectory(python)
endif()
if(QUADSIM_BENCH)
  add_subdirectory(bench)
endif()
if(QUADSIM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUADSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# --- Install: headers, libraries, assets and the CMake package ---------------
foreach(layer fields models estimation controllers world engine sitl render scenario)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadsim/${layer}
    FILES_MATCHING PATTERN "*.hpp" PATTERN "detail" EXCLUDE)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/include/quadsim/quadsim.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quadsim)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${QUADSIM_INSTALL_ASSETDIR})
install(EXPORT quadsimTargets NAMESPACE quadsim:: DESTINATION ${QUADSIM_INSTALL_CMAKEDIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/quadsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/quadsimConfig.cmake INSTALL_DESTINATION ${QUADSIM_INSTALL_CMAKEDIR}
  PATH_VARS QUADSIM_INSTALL_ASSETDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quadsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/quadsimConfig.cmake ${PROJECT_BINARY_DIR}/quadsimConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/quadsimDependencies.cmake DESTINATION ${QUADSIM_INSTALL_CMAKEDIR})
