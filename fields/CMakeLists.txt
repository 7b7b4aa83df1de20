# fields: the field vocabulary every parameter struct describes itself with (a key, a
# unit, a range and a doc line per member), the checks of single-field ranges, key paths
# and ConfigError. The bottom layer: Eigen only.
quadsim_add_library(fields field_path.cpp config_error.cpp fields.cpp)
target_link_libraries(quadsim_fields PUBLIC Eigen3::Eigen)
