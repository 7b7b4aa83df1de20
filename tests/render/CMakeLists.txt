# tests/render: pixels, depth, files and timing of render/.
pkg_check_modules(RENDER_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
pkg_check_modules(RENDER_TEST_PNG REQUIRED IMPORTED_TARGET libpng)
file(GLOB RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_render ${RENDER_TEST_SOURCES}
  ${QUADSIM_ROOT}/render/lsan_suppressions.cpp)
target_link_libraries(test_render PRIVATE render PkgConfig::RENDER_TEST_FFMPEG PkgConfig::RENDER_TEST_PNG
  GTest::gtest_main)
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 120)
