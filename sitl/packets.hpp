#pragma once
// What every SITL link shares about the datagrams it receives (docs/sitl.md): why one was
// not an answer. Each stack's decoder returns one of these; its link counts them, by name,
// in summary.json's controller_counters.

#include <array>
#include <string_view>

#include "quadsim/fields/fields.hpp"

namespace quadsim {

enum class PacketFault {
  short_packet,  // shorter than the stack's packet
  oversized,     // longer than it
  non_finite,    // a NaN or an infinity where a number was due
  bad_magic,     // not the stack's magic number (ArduPilot's servo packet)
  other_sender,  // from an address other than the firmware's
  bad_crc,       // a MAVLink frame whose checksum fails (PX4)
  unknown_message,  // a MAVLink frame of a message the bridge does not read
};
template <>
struct EnumNames<PacketFault> {
  static constexpr std::array<std::string_view, 7> names{"short_packet", "oversized",  "non_finite",     "bad_magic",
                                                         "other_sender", "bad_crc", "unknown_message"};
};

}  // namespace quadsim
