# tests/sitl: the SITL bridge's packets, frames and motor table (test_sitl), and the
# stand-in firmware that cli.sitl flies the SITL scenarios against. The stand-in links
# nothing of quadsim's: it is the other side of the protocol, written separately.
quadsim_unit_tests(sitl quadsim_sitl quadsim_models)
add_executable(standin_betaflight standin_betaflight.cpp)
add_executable(standin_ardupilot standin_ardupilot.cpp)
add_executable(standin_px4 standin_px4.cpp)
