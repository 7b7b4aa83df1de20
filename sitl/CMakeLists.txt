# sitl: flight software in another process, in lockstep with the world (docs/sitl.md): each
# stack's packets and frames (Betaflight's, ArduPilot's), and the UDP link with its timeouts and counters.
quadsim_add_library(sitl sockets.cpp mavlink.cpp betaflight.cpp ardupilot.cpp px4.cpp link.cpp px4_link.cpp)
target_link_libraries(quadsim_sitl PUBLIC quadsim_engine quadsim_fields)
