// libFuzzer target on the SITL bridge's decoders of what a firmware sends: every datagram
// goes through Betaflight's (sitl/betaflight.hpp: four finite throttles or one PacketFault)
// and ArduPilot's (sitl/ardupilot.hpp: a servo packet or one PacketFault), and the rotor
// speeds made of a decoded one stay in [0, w_max]; and as a TCP stream through the MAVLink
// reader (sitl/mavlink.hpp: every byte is in a frame or counted as skipped, every frame's
// payload has its message's length, an actuator frame decodes or is non-finite). The first two bytes give the datagram's
// length as the socket reported it (it may exceed the bytes copied, as for an oversized
// datagram); tests/data/fuzz_sitl holds a good packet of each stack and one of each fault.
//
//   run: build-fuzz/tests/fuzz/fuzz_sitl corpus/ tests/data/fuzz_sitl -max_total_time=60

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "quadsim/sitl/ardupilot.hpp"
#include "quadsim/sitl/betaflight.hpp"
#include "quadsim/sitl/mavlink.hpp"
#include "quadsim/sitl/px4.hpp"

namespace {

void check(const quadsim::RotorVector& w) {
  if (!w.allFinite() || (w.array() < 0.0).any() || (w.array() > 1000.0).any()) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t length = data[0] | (static_cast<std::size_t>(data[1]) << 8);
  const std::span<const std::uint8_t> bytes(data + 2, size - 2);
  const auto decoded = quadsim::decode_motors(bytes, length);
  if (const auto* motors = std::get_if<quadsim::BetaflightMotors>(&decoded)) {
    check(quadsim::rotor_speeds_from_motors(*motors, 1000.0));
  }
  // At most the link's buffer is copied, as the socket does.
  const auto servo = quadsim::decode_servo(bytes.first(std::min(bytes.size(), quadsim::kArduPilotServoMaxBytes)), length);
  if (const auto* s = std::get_if<quadsim::ArduPilotServo>(&servo)) check(quadsim::rotor_speeds_from_pwm(*s, 1000, 2000, 1000.0));
  quadsim::MavlinkReader reader;
  for (std::size_t at = 0; at < bytes.size(); at += 64) reader.feed(bytes.subspan(at, std::min<std::size_t>(64, bytes.size() - at)));
  while (const auto frame = reader.next()) {
    if (frame->payload.size() != quadsim::mavlink_message(frame->message_id)->length) std::abort();
    if (frame->message_id != 93) continue;
    if (const auto controls = quadsim::decode_hil_actuator_controls(frame->payload)) {
      check(quadsim::rotor_speeds_from_controls(*controls, 1000.0));
    }
  }
  return 0;
}
