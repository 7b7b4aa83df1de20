# apps: the command-line programs.
add_executable(quadsim-models model_demo.cpp)
target_link_libraries(quadsim-models PRIVATE models)
