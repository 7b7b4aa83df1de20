#pragma once
// MAVLink 2 framing (mavlink.io, "Serialization") for the messages of PX4's simulator
// interface (src/modules/simulation/simulator_mavlink), written from the published
// message definitions (message_definitions/v1.0/common.xml): no MAVLink library is
// packaged for Debian, and the bridge needs seven messages (docs/sitl.md).
//
// A frame: 0xFD, payload length, incompat and compat flags, sequence, system and component
// ids, a 24-bit message id, the payload (fields in wire order: by size, largest first,
// extensions last; trailing zero bytes cut), then the X.25 CRC of everything after 0xFD and
// the message's CRC_EXTRA (a hash of its definition, so that a sender and a receiver with
// different definitions reject each other), and a 13-byte signature when incompat flag 1
// is set. Little-endian throughout.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace quadsim {

inline constexpr std::uint8_t kMavlinkMagic = 0xFD;
inline constexpr std::size_t kMavlinkHeaderBytes = 10;  // magic .. msgid
inline constexpr std::size_t kMavlinkSignatureBytes = 13;
inline constexpr std::uint8_t kMavlinkSigned = 0x01;  // incompat_flags: a signature follows

// The messages the bridge reads or writes: their ids, full payload lengths (extensions
// included) and CRC_EXTRA, as mavgen derives them from common.xml.
struct MavlinkMessageInfo {
  std::uint32_t id;
  std::string_view name;
  std::uint8_t length;
  std::uint8_t crc_extra;
};
inline constexpr std::array<MavlinkMessageInfo, 7> kMavlinkMessages{{
    {0, "HEARTBEAT", 9, 50},
    {65, "RC_CHANNELS", 42, 118},
    {76, "COMMAND_LONG", 33, 152},
    {93, "HIL_ACTUATOR_CONTROLS", 81, 47},
    {107, "HIL_SENSOR", 65, 108},
    {113, "HIL_GPS", 39, 124},
    {115, "HIL_STATE_QUATERNION", 64, 4},
}};
const MavlinkMessageInfo* mavlink_message(std::uint32_t id);  // nullptr: not one of them

// The X.25 CRC (CRC-16/MCRF4XX) that MAVLink uses, continued over `bytes` from `crc`.
std::uint16_t x25_crc(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

struct MavlinkFrame {
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 1;
  std::uint32_t message_id = 0;
  std::vector<std::uint8_t> payload;  // the message's full length: the cut zeros restored
};

// One frame's bytes, unsigned, its payload's trailing zeros cut (at least one byte is
// kept). `frame.message_id` must be one of kMavlinkMessages.
std::vector<std::uint8_t> encode_frame(const MavlinkFrame& frame);

// Frames out of a byte stream (a TCP connection): bytes outside frames, frames whose CRC
// fails and frames of messages the bridge does not know (their CRC cannot be checked) are
// skipped and counted. Each drops only its magic byte, so that a frame inside it is still
// found: every byte before a good frame is either in it or counted as skipped.
class MavlinkReader {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<MavlinkFrame> next();
  std::int64_t skipped_bytes() const { return skipped_bytes_; }  // outside any frame
  std::int64_t bad_crc() const { return bad_crc_; }
  std::int64_t unknown_messages() const { return unknown_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;  // where the unread bytes begin
  std::int64_t skipped_bytes_ = 0, bad_crc_ = 0, unknown_ = 0;
};

}  // namespace quadsim
