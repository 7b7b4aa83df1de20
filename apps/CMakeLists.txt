# apps: the command-line programs.
add_executable(quadsim-models model_demo.cpp)
target_link_libraries(quadsim-models PRIVATE models)

# quadsim: scenarios from the shell (run, check). The helpers are a library so that
# the CLI tests and later subcommands reuse them.
find_package(CLI11 REQUIRED)
add_library(quadsim_cli STATIC
  run_scenario.cpp expectations.cpp telemetry.cpp summary.cpp json_writer.cpp progress.cpp suite.cpp
  plot.cpp flight_plots.cpp flight_video.cpp paper.cpp compare.cpp)
target_include_directories(quadsim_cli PUBLIC ${QUADSIM_ROOT})
target_link_libraries(quadsim_cli PUBLIC engine controllers render)
add_executable(quadsim quadsim.cpp ${QUADSIM_ROOT}/render/lsan_suppressions.cpp)
target_link_libraries(quadsim PRIVATE quadsim_cli CLI11::CLI11)
