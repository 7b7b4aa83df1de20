#include "quadsim/sitl/betaflight.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>

namespace quadsim {

namespace {

static_assert(std::endian::native == std::endian::little, "Betaflight's packets are the x86 structs, little-endian");

template <class T, std::size_t N>
void put(std::array<std::uint8_t, N>& out, std::size_t& at, T value) {
  std::memcpy(out.data() + at, &value, sizeof value);
  at += sizeof value;
}

Eigen::Quaterniond about_z(double angle_rad) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitZ())); }

// R_BF: F in B.
const Eigen::Quaterniond& q_BF() {
  static const Eigen::Quaterniond q = about_z(kBetaflightBoardYaw_rad);
  return q;
}

// What the plugin sends for the attitude q_WF (F to ENU): sitl.c recovers q_NWU,F as
// Rz(pi/2) Rx(pi) q Rx(pi), so q = Rx(pi) Rz(-pi/2) q_NWU,F Rx(pi), and q_NWU,F =
// Rz(-pi/2) q_WF (north, west, up = y, -x, z of ENU).
Eigen::Vector4d plugin_quaternion(const Eigen::Quaterniond& q_WF) {
  const Eigen::Quaterniond q = about_z(-std::numbers::pi) * q_WF;  // Rz(-pi/2) twice
  return {q.w(), q.x(), -q.y(), -q.z()};                           // conjugated by Rx(pi)
}

}  // namespace

BetaflightFdmPacket encode_fdm(const BetaflightFdm& f) {
  BetaflightFdmPacket out{};
  std::size_t at = 0;
  put(out, at, f.timestamp_s);
  for (int i = 0; i < 3; ++i) put(out, at, f.gyro_rad_s[i]);
  for (int i = 0; i < 3; ++i) put(out, at, f.accel_m_s2[i]);
  for (int i = 0; i < 4; ++i) put(out, at, f.quat_wxyz[i]);
  for (int i = 0; i < 3; ++i) put(out, at, f.velocity_enu_m_s[i]);
  put(out, at, f.longitude_deg);
  put(out, at, f.latitude_deg);
  put(out, at, f.altitude_m);
  put(out, at, f.pressure_Pa);
  return out;
}

BetaflightRcPacket encode_rc(double timestamp_s, const BetaflightRc& channels_us) {
  BetaflightRcPacket out{};
  std::size_t at = 0;
  put(out, at, timestamp_s);
  for (std::uint16_t c : channels_us) put(out, at, c);
  return out;
}

std::variant<BetaflightMotors, PacketFault> decode_motors(std::span<const std::uint8_t> bytes, std::size_t length) {
  if (length < kBetaflightMotorBytes || bytes.size() < kBetaflightMotorBytes) return PacketFault::short_packet;
  if (length > kBetaflightMotorBytes) return PacketFault::oversized;
  BetaflightMotors m{};
  for (std::size_t i = 0; i < 4; ++i) {
    float f = 0.0F;
    std::memcpy(&f, bytes.data() + 4 * i, sizeof f);
    if (!std::isfinite(f)) return PacketFault::non_finite;
    m[i] = f;
  }
  return m;
}

BetaflightFdm betaflight_fdm(double t_s, const SensorReadings& s, GpsMirror& first_fix) {
  const Eigen::Matrix3d R_FB = q_BF().conjugate().toRotationMatrix();
  const Eigen::Vector3d w_F = R_FB * s.imu.gyro_B_rad_s;
  BetaflightFdm f;
  f.timestamp_s = t_s;
  f.gyro_rad_s = {w_F.x(), -w_F.y(), w_F.z()};  // F is FLU: nose up is -y
  f.accel_m_s2 = -(R_FB * s.imu.accel_B_m_s2);
  f.quat_wxyz = plugin_quaternion(s.truth.state.q_WB * q_BF());
  f.velocity_enu_m_s = s.gps.v_W_m_s;
  f.altitude_m = s.baro.altitude_m;
  f.pressure_Pa = s.baro.pressure_Pa;
  if (s.gps.fix == GpsFix::none) {
    f.latitude_deg = f.longitude_deg = 999.0;
    return f;
  }
  if (!first_fix.set) first_fix = {true, s.gps.latitude_deg, s.gps.longitude_deg};
  f.latitude_deg = 2.0 * first_fix.latitude_deg - s.gps.latitude_deg;
  f.longitude_deg = 2.0 * first_fix.longitude_deg - s.gps.longitude_deg;
  return f;
}

RotorVector rotor_speeds_from_motors(const BetaflightMotors& throttle, double w_max_rad_s) {
  RotorVector w = RotorVector::Zero();
  for (std::size_t k = 0; k < 4; ++k) {
    w[kBetaflightMotorRotor[k] - 1] = std::clamp(throttle[k], 0.0, 1.0) * w_max_rad_s;
  }
  return w;
}

}  // namespace quadsim
