# The libFuzzer target on the scenario loader (QUADSIM_FUZZ=ON, clang only). The libraries
# are built with coverage instrumentation and the sanitizers (top-level CMakeLists.txt).
add_executable(fuzz_scenario fuzz_scenario.cpp ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
target_link_libraries(fuzz_scenario PRIVATE quadsim_scenario)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
