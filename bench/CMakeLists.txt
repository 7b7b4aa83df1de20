# Benchmarks (Google Benchmark). Each prints its figures and ratios; run them from a
# Release build. Timing never enters the unit tests.
find_package(benchmark REQUIRED)

add_executable(bench_models bench_models.cpp)
target_link_libraries(bench_models PRIVATE models benchmark::benchmark)
