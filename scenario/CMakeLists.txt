# scenario: what a library user needs to fly a scenario file without the command line:
# the one schema reader (YAML, yaml-cpp PRIVATE), scenario loading and validation, the
# controller configs, rule tables, references and camera presets, the pilots' inputs,
# the expectations and monitors, running a scenario, telemetry and summary writers
# (JSON through nlohmann-json), suites, the backend comparison, the video recorder, and
# the enum names.
quadsim_add_library(scenario
  error.cpp schema.cpp scenario.cpp expectation_reader.cpp reference_reader.cpp controller_config.cpp
  csv_table.cpp rule_table.cpp table_files.cpp camera_preset.cpp monitors.cpp telemetry.cpp json_output.cpp summary.cpp run.cpp suite.cpp
  comparison.cpp trajectory.cpp video_recorder.cpp input_export.cpp)
target_link_libraries(quadsim_scenario
  PUBLIC quadsim_engine quadsim_controllers quadsim_render nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
