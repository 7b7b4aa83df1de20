# engine: the Bullet world, vehicles and obstacles, the force model each tick, sensors,
# contacts, the tick (SimModel / SimData) and observers. Bullet is PRIVATE: its
# double-precision define and headers stay inside engine/*.cpp and engine/detail/ (the
# public headers are Bullet-free). It links the controller interface, not the controllers.
quadsim_add_library(engine
  random.cpp faults.cpp sensors.cpp estimator.cpp observer.cpp sim.cpp input.cpp recorder.cpp compare.cpp
  bullet_backend.cpp analytical_backend.cpp)
target_link_libraries(quadsim_engine
  PUBLIC quadsim_fields quadsim_models quadsim_estimation quadsim_controller_interface quadsim_world
  PRIVATE PkgConfig::BULLET)
