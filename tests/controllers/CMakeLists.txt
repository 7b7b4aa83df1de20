# tests/controllers: unit tests of the controllers, references and metrics, and
# closed-loop specification tests on the analytical backend (closed_loop.hpp).
file(GLOB CONTROLLER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_controllers ${CONTROLLER_TESTS} closed_loop.cpp)
target_link_libraries(test_controllers PRIVATE controllers GTest::gtest_main)
target_compile_definitions(test_controllers PRIVATE QUADSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data")
gtest_discover_tests(test_controllers DISCOVERY_TIMEOUT 60)
