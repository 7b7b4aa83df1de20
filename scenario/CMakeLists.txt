# scenario: what a library user needs to fly a scenario file without the command line:
# the one schema reader (YAML, yaml-cpp PRIVATE), scenario loading and validation, the
# controller configs, rule tables, references and camera presets, the pilots' inputs,
# the expectations and monitors, running a scenario, telemetry and summary writers
# (JSON through nlohmann-json), suites, the backend comparison, the video recorder, and
# the enum names, and Monte Carlo sweeps.
quadsim_add_library(scenario
  error.cpp schema.cpp spec.cpp spec_yaml.cpp compile.cpp controller_registry.cpp builtin_controllers.cpp key_tables.cpp
  reference_reader.cpp controller_config.cpp
  csv_table.cpp rule_table.cpp table_files.cpp camera_preset.cpp monitors.cpp telemetry.cpp json_output.cpp summary.cpp run.cpp suite.cpp
  comparison.cpp trajectory.cpp video_recorder.cpp input_export.cpp env.cpp junit.cpp session.cpp shard.cpp sweep.cpp sweep_spec.cpp sweep_report.cpp sweep_merge.cpp)
target_link_libraries(quadsim_scenario
  PUBLIC quadsim_engine quadsim_controllers quadsim_render nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)

# What identifies this build in a shard's manifest: the version, the commit at configure
# time, the compiler and the build type (scenario/sweep.hpp build_id).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE QUADSIM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT QUADSIM_GIT_COMMIT)
  set(QUADSIM_GIT_COMMIT "no-git")
endif()
set_source_files_properties(sweep_merge.cpp PROPERTIES COMPILE_DEFINITIONS
  "QUADSIM_BUILD_ID=\"quadsim ${PROJECT_VERSION} ${QUADSIM_GIT_COMMIT} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_BUILD_TYPE}\"")
