file(GLOB MODEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_models ${MODEL_TESTS})
target_link_libraries(test_models PRIVATE models GTest::gtest_main)
gtest_discover_tests(test_models DISCOVERY_TIMEOUT 60)
