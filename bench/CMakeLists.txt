# Benchmarks. Each prints its figures and ratios; run them from a Release build.
# Timing never enters the unit tests.
find_package(benchmark REQUIRED)

add_executable(bench_models bench_models.cpp)
target_link_libraries(bench_models PRIVATE models benchmark::benchmark)

# render: 720p video and 64x48 camera throughput (plain timing, prints its own figures).
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE render)

# engine: (a) bare Bullet, (b) the full tick, their ratio, and (b) with 100 obstacles.
# (a) calls Bullet directly, so this target links it too.
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE engine PkgConfig::BULLET benchmark::benchmark)
