# engine: Bullet world, meshed vehicle and obstacles, sensors, contacts, simulation loop.
add_library(engine mesh.cpp)
target_include_directories(engine PUBLIC ${QUADSIM_ROOT})
target_link_libraries(engine PUBLIC models PkgConfig::ASSIMP)
# The Bullet world, sensors, contacts and the simulation loop. Bullet is PRIVATE: its
# double-precision define and headers stay inside engine/*.cpp (public headers are
# Bullet-free); static linking still carries its libraries to consumers.
target_sources(engine PRIVATE
  huge_page_allocator.cpp random.cpp sensors.cpp input.cpp sim.cpp compare.cpp bullet_backend.cpp analytical_backend.cpp)
target_link_libraries(engine PRIVATE PkgConfig::BULLET)
# Scenario files (scenario.cpp): yaml-cpp stays PRIVATE; the controllers a scenario
# builds (PD, fuzzy, references) come from the controllers library.
find_package(yaml-cpp REQUIRED)
target_sources(engine PRIVATE scenario.cpp)
target_link_libraries(engine PUBLIC controllers PRIVATE yaml-cpp)
