cmake_minimum_required(VERSION 3.22)
project(quadsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADSIM_WERROR "Treat warnings as errors" OFF)
option(QUADSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUADSIM_BENCH "Build the benchmarks in bench/" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(QUADSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(QUADSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies (Debian 12 packages; apps/setup.sh installs them) ---------
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
# Bullet in double precision only: bullet-float64.pc carries -DBT_USE_DOUBLE_PRECISION
# and links the *-float64 libraries. Never mix with the single-precision build.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)

# The project's own headers are included as "models/...", "engine/...", etc.
set(QUADSIM_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(QUADSIM_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")

add_subdirectory(models)
add_subdirectory(controllers)
add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(apps)
if(QUADSIM_BENCH)
  add_subdirectory(bench)
endif()

enable_testing()
add_subdirectory(tests)
