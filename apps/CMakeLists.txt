# apps: the command line only. Everything a library user needs lives in the layers below.
add_executable(quadsim-models model_demo.cpp)
target_link_libraries(quadsim-models PRIVATE quadsim_models)

find_package(CLI11 REQUIRED)
add_executable(quadsim quadsim.cpp paper.cpp compare.cpp plot.cpp flight_plots.cpp progress.cpp
  ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
target_include_directories(quadsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(quadsim PRIVATE quadsim::quadsim CLI11::CLI11)
install(TARGETS quadsim quadsim-models RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
