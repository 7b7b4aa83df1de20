file(GLOB ENGINE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_engine ${ENGINE_TESTS})
target_link_libraries(test_engine PRIVATE engine GTest::gtest_main)
gtest_discover_tests(test_engine DISCOVERY_TIMEOUT 60)
# Bad meshes and other test-only inputs live under tests/data, not assets/.
target_compile_definitions(test_engine PRIVATE QUADSIM_TEST_DATA_DIR="${QUADSIM_ROOT}/tests/data")
