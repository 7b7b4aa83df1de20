# tests/controllers: the controllers, references and metrics, and closed-loop specification
# tests on the analytical model (closed_loop.hpp). The configs and rule tables are read
# through the scenario layer (scenario/config/config_files.hpp).
quadsim_unit_tests(controllers quadsim_controllers quadsim_scenario)
target_sources(test_controllers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/closed_loop.cpp)
