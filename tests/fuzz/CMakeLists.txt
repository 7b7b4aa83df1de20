# The libFuzzer targets (QUADSIM_FUZZ=ON, clang only): the scenario loader, and the
# decoders of what another process sent: the dispatcher's and the SITL bridge's. The libraries are built with
# coverage instrumentation and the sanitizers (top-level CMakeLists.txt).
add_executable(fuzz_scenario fuzz_scenario.cpp ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
target_link_libraries(fuzz_scenario PRIVATE quadsim_scenario)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_dispatch fuzz_dispatch.cpp)
target_link_libraries(fuzz_dispatch PRIVATE quadsim_batch)
target_link_options(fuzz_dispatch PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_sitl fuzz_sitl.cpp)
target_link_libraries(fuzz_sitl PRIVATE quadsim_sitl)
target_link_options(fuzz_sitl PRIVATE -fsanitize=fuzzer)
