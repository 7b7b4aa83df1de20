# tests/scenario: the schema reader, scenario loading and its errors, overrides, monitors
# against the offline metrics, runs in bounded memory, outputs; and the plots of apps/.
quadsim_unit_tests(scenario quadsim_scenario)
target_sources(test_scenario PRIVATE ${PROJECT_SOURCE_DIR}/apps/plot.cpp ${PROJECT_SOURCE_DIR}/apps/flight_plots.cpp ${PROJECT_SOURCE_DIR}/apps/shard_source.cpp)
target_include_directories(test_scenario PRIVATE ${PROJECT_SOURCE_DIR})
