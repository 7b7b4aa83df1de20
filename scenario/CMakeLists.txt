# The scenario layer, a target per job, each linking only those below it:
#   config  the typed spec (scenario files read and written through its fields, overrides,
#           compile()), the controller registry and the built-in controllers, the
#           controller configs, rule and CSV tables, references, the one YAML schema reader
#           (yaml-cpp PRIVATE), the expectations as data, the docs' key tables;
#   run     running a scenario (the pilots' inputs, monitors, telemetry and summary
#           writers, sessions), the exported inputs, the backend comparison's outputs and
#           the comparison against a trajectory;
#   batch   suites and JUnit, Monte Carlo sweeps, their shards and merge, the dispatcher of
#           items across workers behind a Transport (quadsim-mpi gives it MPI);
#   learn   the learning environments and the vectorized environment;
#   video   the video recorder and camera presets, over render/.
# Loading and running a scenario (config, run) links no OSMesa, FFmpeg or FreeType.
quadsim_add_library(config
  config/error.cpp config/schema.cpp config/spec.cpp config/spec_yaml.cpp config/compile.cpp config/controller_registry.cpp
  config/builtin_controllers.cpp config/key_tables.cpp config/reference_reader.cpp config/controller_config.cpp
  config/csv_table.cpp config/rule_table.cpp config/table_files.cpp config/sitl_controller.cpp)
target_link_libraries(quadsim_config PUBLIC quadsim_engine quadsim_controllers quadsim_sitl PRIVATE yaml-cpp)

quadsim_add_library(run
  run/monitors.cpp run/telemetry.cpp run/estimate_log.cpp run/json_output.cpp run/summary.cpp run/run.cpp run/session.cpp run/input_export.cpp
  run/comparison.cpp run/trajectory.cpp run/fit.cpp)
target_link_libraries(quadsim_run PUBLIC quadsim_config nlohmann_json::nlohmann_json)

quadsim_add_library(batch
  batch/suite.cpp batch/junit.cpp batch/shard.cpp batch/sweep.cpp batch/sweep_spec.cpp batch/sweep_report.cpp
  batch/sweep_merge.cpp batch/dispatch.cpp)
target_link_libraries(quadsim_batch PUBLIC quadsim_run PRIVATE yaml-cpp)

quadsim_add_library(learn learn/env.cpp)
target_link_libraries(quadsim_learn PUBLIC quadsim_run)

quadsim_add_library(video video/video_recorder.cpp video/camera_preset.cpp)
target_link_libraries(quadsim_video PUBLIC quadsim_run quadsim_render PRIVATE yaml-cpp)

# quadsim::scenario: the whole layer.
quadsim_add_library(scenario INTERFACE)
target_link_libraries(quadsim_scenario INTERFACE quadsim_config quadsim_run quadsim_batch quadsim_learn quadsim_video)

# What identifies this build in a shard's manifest: the version, the commit at configure
# time, the compiler and the build type (scenario/run/run.hpp build_id).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE QUADSIM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT QUADSIM_GIT_COMMIT)
  set(QUADSIM_GIT_COMMIT "no-git")
endif()
set_source_files_properties(run/summary.cpp PROPERTIES COMPILE_DEFINITIONS
  "QUADSIM_BUILD_ID=\"quadsim ${PROJECT_VERSION} ${QUADSIM_GIT_COMMIT} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}\"")
