#include "quadsim/sitl/mavlink.hpp"

#include <algorithm>

namespace quadsim {

namespace {

std::uint16_t crc_step(std::uint16_t crc, std::uint8_t byte) {
  // MAVLink's crc_accumulate (checksum.h).
  auto t = static_cast<std::uint8_t>(byte ^ (crc & 0xFF));
  t = static_cast<std::uint8_t>(t ^ (t << 4));
  return static_cast<std::uint16_t>((crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4));
}

// The CRC of a frame's bytes after the magic byte, with its message's CRC_EXTRA.
std::uint16_t frame_crc(std::span<const std::uint8_t> header_and_payload, std::uint8_t crc_extra) {
  return crc_step(x25_crc(header_and_payload.subspan(1)), crc_extra);
}

}  // namespace

const MavlinkMessageInfo* mavlink_message(std::uint32_t id) {
  const auto* found = std::find_if(kMavlinkMessages.begin(), kMavlinkMessages.end(),
                                   [id](const MavlinkMessageInfo& m) { return m.id == id; });
  return found == kMavlinkMessages.end() ? nullptr : found;
}

std::uint16_t x25_crc(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (std::uint8_t b : bytes) crc = crc_step(crc, b);
  return crc;
}

std::vector<std::uint8_t> encode_frame(const MavlinkFrame& f) {
  const MavlinkMessageInfo& info = *mavlink_message(f.message_id);
  std::size_t length = std::min<std::size_t>(f.payload.size(), info.length);
  while (length > 1 && f.payload[length - 1] == 0) --length;  // MAVLink 2 cuts trailing zeros
  std::vector<std::uint8_t> out;
  out.reserve(kMavlinkHeaderBytes + length + 2);
  for (const std::uint32_t byte : {std::uint32_t{kMavlinkMagic}, std::uint32_t(length), 0U, 0U, std::uint32_t{f.sequence},
                                   std::uint32_t{f.system_id}, std::uint32_t{f.component_id}, f.message_id & 0xFF,
                                   (f.message_id >> 8) & 0xFF, (f.message_id >> 16) & 0xFF}) {
    out.push_back(static_cast<std::uint8_t>(byte));
  }
  for (std::size_t i = 0; i < length; ++i) out.push_back(f.payload[i]);
  const std::uint16_t crc = frame_crc(out, info.crc_extra);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

void MavlinkReader::feed(std::span<const std::uint8_t> bytes) {
  if (start_ > 0 && start_ * 2 >= buffer_.size()) {  // keep the buffer to what is unread
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

std::optional<MavlinkFrame> MavlinkReader::next() {
  for (;;) {
    const auto magic = std::find(buffer_.begin() + static_cast<std::ptrdiff_t>(start_), buffer_.end(), kMavlinkMagic);
    const auto at = static_cast<std::size_t>(magic - buffer_.begin());
    skipped_bytes_ += static_cast<std::int64_t>(at - start_);
    start_ = at;
    const std::span<const std::uint8_t> unread = std::span(buffer_).subspan(start_);
    if (unread.size() < kMavlinkHeaderBytes) return std::nullopt;
    const std::size_t length = unread[1];
    const bool is_signed = (unread[2] & kMavlinkSigned) != 0;
    const std::size_t total = kMavlinkHeaderBytes + length + 2 + (is_signed ? kMavlinkSignatureBytes : 0);
    if (unread.size() < total) return std::nullopt;
    const std::uint32_t id = unread[7] | (unread[8] << 8) | (static_cast<std::uint32_t>(unread[9]) << 16);
    const MavlinkMessageInfo* info = mavlink_message(id);
    if (info == nullptr || (unread[2] & ~kMavlinkSigned) != 0) {
      // A message the bridge does not read, or flags it cannot: its CRC cannot be checked,
      // so its length is not trusted either; resynchronise after the magic byte.
      if ((unread[2] & ~kMavlinkSigned) == 0) ++unknown_;
      ++skipped_bytes_;
      ++start_;
      continue;
    }
    const std::uint16_t crc = unread[kMavlinkHeaderBytes + length] | (unread[kMavlinkHeaderBytes + length + 1] << 8);
    if (crc != frame_crc(unread.first(kMavlinkHeaderBytes + length), info->crc_extra)) {
      ++bad_crc_;
      ++skipped_bytes_;
      ++start_;  // resynchronise after the magic byte
      continue;
    }
    MavlinkFrame frame{unread[4], unread[5], unread[6], id,
                       std::vector<std::uint8_t>(unread.begin() + kMavlinkHeaderBytes,
                                                 unread.begin() + static_cast<std::ptrdiff_t>(kMavlinkHeaderBytes + length))};
    frame.payload.resize(info->length, 0);  // the cut zeros (or a newer sender's extensions cut off)
    start_ += total;
    return frame;
  }
}

}  // namespace quadsim
