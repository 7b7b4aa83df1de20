# controllers: the PD cascade, Takagi-Sugeno fuzzy inference, the cascaded PID (PX4's structure), reference generators and
# tracking metrics. Pure functions of (reference, measurement, state, config): no Bullet,
# no files (scenario/ reads the configs and rule tables).
#
# controller_interface: the contract between the world and a controller
# (controllers/interface.hpp). The engine links only this, not the controllers.
quadsim_add_library(controller_interface INTERFACE)
target_link_libraries(quadsim_controller_interface INTERFACE quadsim_models quadsim_fields)

quadsim_add_library(controllers
  cascade.cpp cascaded_pid.cpp se3.cpp thrust_vector.cpp flatness.cpp filtered_derivative.cpp pd.cpp fuzzy.cpp fuzzy_controller.cpp min_snap.cpp reference.cpp metrics.cpp)
target_link_libraries(quadsim_controllers PUBLIC quadsim_controller_interface quadsim_models)
