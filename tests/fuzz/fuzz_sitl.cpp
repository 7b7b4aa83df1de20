// libFuzzer target on the SITL bridge's decoder of what a firmware sends (sitl/betaflight.hpp):
// any datagram decodes to four finite throttles or is one PacketFault, and the rotor speeds
// made of a decoded one stay in [0, w_max]. The first two bytes give the datagram's length
// as the socket reported it (it may exceed the bytes copied, as for an oversized datagram);
// tests/data/fuzz_sitl holds a good packet and one of each fault.
//
//   run: build-fuzz/tests/fuzz/fuzz_sitl corpus/ tests/data/fuzz_sitl -max_total_time=60

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "quadsim/sitl/betaflight.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t length = data[0] | (static_cast<std::size_t>(data[1]) << 8);
  const std::span<const std::uint8_t> bytes(data + 2, size - 2);
  const auto decoded = quadsim::decode_motors(bytes, length);
  if (const auto* motors = std::get_if<quadsim::BetaflightMotors>(&decoded)) {
    const quadsim::RotorVector w = quadsim::rotor_speeds_from_motors(*motors, 1000.0);
    if (!w.allFinite() || (w.array() < 0.0).any() || (w.array() > 1000.0).any()) std::abort();
  }
  return 0;
}
