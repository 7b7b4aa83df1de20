# The test suite: one GoogleTest program per layer folder, then the command line end to
# end (tests/cli). Every test asserts numbers: closed forms, conservation, convergence,
# agreement between models, bit-identical reruns, exact messages.
find_package(GTest REQUIRED)
include(GoogleTest)
set(QUADSIM_TEST_DATA ${PROJECT_SOURCE_DIR}/tests/data)

# quadsim_unit_tests(NAME LIBRARIES...): test_NAME from every test_*.cpp in this folder.
function(quadsim_unit_tests name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support_*.cpp)
  add_executable(test_${name} ${sources} ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE QUADSIM_TEST_DATA_DIR="${QUADSIM_TEST_DATA}")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 120)
endfunction()

add_subdirectory(models)
add_subdirectory(estimation)
add_subdirectory(controllers)
add_subdirectory(world)
add_subdirectory(engine)
add_subdirectory(render)
add_subdirectory(scenario)
add_subdirectory(sitl)
add_subdirectory(cli)

# The Python module's tests (pytest from Debian), where it is built.
if(QUADSIM_PYTHON_DIR)
  add_test(NAME python.tests COMMAND ${QUADSIM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.tests PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${QUADSIM_PYTHON_DIR};QUADSIM_CLI=$<TARGET_FILE:quadsim>;QUADSIM_SOURCE=${PROJECT_SOURCE_DIR}")
endif()
