# Benchmarks. Each prints its figures and ratios; run them from a Release build.
# Timing never enters the unit tests. Each rejects options it does not know.
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)

add_executable(bench_models bench_models.cpp)
target_link_libraries(bench_models PRIVATE quadsim_models benchmark::benchmark)

# render: 720p video and 64x48 camera throughput (plain timing, prints its own figures).
add_executable(bench_render bench_render.cpp ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
target_link_libraries(bench_render PRIVATE quadsim_scenario CLI11::CLI11)

# engine: (a) bare Bullet, (b) the full tick with a recorder, (b0) without, (c) 100
# obstacles. (a) calls Bullet directly, so this target links it too.
add_executable(bench_engine bench_engine.cpp)
target_link_libraries(bench_engine PRIVATE quadsim_scenario PkgConfig::BULLET benchmark::benchmark)

# sensors: each sensor's cost per sample, every sensor per tick at its default rate, and
# the full tick beside them.
add_executable(bench_sensors bench_sensors.cpp)
target_link_libraries(bench_sensors PRIVATE quadsim_scenario benchmark::benchmark)

# swarm: the cost per vehicle-tick of 1, 10 and 100 vehicles, and the downwash's share.
add_executable(bench_swarm bench_swarm.cpp)
target_link_libraries(bench_swarm PRIVATE quadsim_scenario benchmark::benchmark)

# sweep: 1000 hover samples with -j 1, -j 2 and mpirun -n 2 (the scaling), and 1000 S1
# samples with PD (the aggregate real-time factor, with and without telemetry). It times
# the quadsim and quadsim-mpi programs, as a user runs them; and in process, a sample's
# setup (typed, and through YAML text) beside its flight.
add_executable(bench_sweep bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE quadsim_scenario CLI11::CLI11)

# env: the C++ side of bench/bench_python.py (HoverEnv's loop without Python).
add_executable(bench_env bench_env.cpp)
target_link_libraries(bench_env PRIVATE quadsim_scenario CLI11::CLI11)

# sitl: the SITL bridge's codec and its lockstep exchange over loopback UDP, beside the tick.
add_executable(bench_sitl bench_sitl.cpp)
target_link_libraries(bench_sitl PRIVATE quadsim_scenario benchmark::benchmark)
