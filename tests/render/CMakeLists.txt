# tests/render: pixels, depth, files and timing of render/.
pkg_check_modules(RENDER_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
quadsim_unit_tests(render quadsim_render quadsim_scenario PkgConfig::RENDER_TEST_FFMPEG PkgConfig::PNG)
