# apps: the command line only. Everything a library user needs lives in the layers below.
find_package(CLI11 REQUIRED)
add_executable(quadsim-models model_demo.cpp)
target_link_libraries(quadsim-models PRIVATE quadsim_models CLI11::CLI11)

add_executable(quadsim quadsim.cpp paper.cpp gallery.cpp compare.cpp fit.cpp plot.cpp flight_plots.cpp sweep_outputs.cpp suite_outputs.cpp progress.cpp shard_source.cpp
  stop_signals.cpp output_space.cpp ${PROJECT_SOURCE_DIR}/render/lsan_suppressions.cpp)
target_include_directories(quadsim PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(quadsim PRIVATE quadsim::quadsim CLI11::CLI11)
install(TARGETS quadsim quadsim-models RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# quadsim-mpi: sweeps across the ranks of an MPI job, where Open MPI is installed
# (libopenmpi-dev; apps/setup.sh installs it).
if(QUADSIM_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(QUADSIM_MPI AND MPI_CXX_FOUND)
  add_executable(quadsim-mpi quadsim_mpi.cpp sweep_outputs.cpp suite_outputs.cpp plot.cpp progress.cpp shard_source.cpp stop_signals.cpp
    output_space.cpp mpi_lsan_suppressions.cpp)
  target_include_directories(quadsim-mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(quadsim-mpi PRIVATE quadsim::quadsim CLI11::CLI11 MPI::MPI_CXX)
  install(TARGETS quadsim-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
