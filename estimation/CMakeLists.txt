# estimation: the state estimator (an error-state EKF) that fuses the sensors' readings,
# and the identification of an airframe's parameters from a flight log.
# Pure math on its own state, Eigen only: the engine owns the state and feeds it.
quadsim_add_library(estimation ekf.cpp identification.cpp)
target_link_libraries(quadsim_estimation PUBLIC quadsim_models quadsim_fields)
