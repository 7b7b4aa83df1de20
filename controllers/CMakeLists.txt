# controllers: PD cascade, Takagi-Sugeno fuzzy inference and rule bases, reference
# generators and tracking metrics. Pure functions of (reference, measurement, state,
# config); no Bullet. Configs and rule tables are data in assets/rules/ (yaml-cpp, CSV).
find_package(yaml-cpp REQUIRED)
add_library(controllers
  cascade.cpp filtered_derivative.cpp pd.cpp fuzzy.cpp rule_table.cpp fuzzy_controller.cpp
  reference.cpp metrics.cpp yaml_config.cpp)
target_include_directories(controllers PUBLIC ${QUADSIM_ROOT})
target_link_libraries(controllers PUBLIC models PRIVATE yaml-cpp)
