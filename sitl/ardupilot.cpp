#include "quadsim/sitl/ardupilot.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>

namespace quadsim {

namespace {

static_assert(std::endian::native == std::endian::little, "ArduPilot's packets are the x86 structs, little-endian");

template <class T>
T read_at(std::span<const std::uint8_t> bytes, std::size_t at) {
  T value;
  std::memcpy(&value, bytes.data() + at, sizeof value);
  return value;
}

// R_NED,W: north, east, down are y, x, -z of W (x east, y north, z up: docs/conventions.md).
const Eigen::Quaterniond& q_NED_W() {
  static const Eigen::Quaterniond q = [] {
    Eigen::Matrix3d R;
    R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    return Eigen::Quaterniond(R);
  }();
  return q;
}

// R_B,FRD: the flight controller's forward-right-down frame in B, F (B turned +90 deg about
// z_B) with y and z reversed (a half turn about x_F).
const Eigen::Quaterniond& q_B_FRD() {
  static const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(kArduPilotBoardYaw_rad, Eigen::Vector3d::UnitZ())) *
                                      Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  return q;
}

void append_number(std::string& out, double value) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  out.append(text.data(), end);
}

template <class Vector>
void append_array(std::string& out, const Vector& v) {
  out += '[';
  for (int i = 0; i < v.size(); ++i) {
    if (i > 0) out += ',';
    append_number(out, v[i]);
  }
  out += ']';
}

}  // namespace

std::variant<ArduPilotServo, PacketFault> decode_servo(std::span<const std::uint8_t> bytes, std::size_t length) {
  if (length < 2 || bytes.size() < 2) return PacketFault::short_packet;
  const auto magic = read_at<std::uint16_t>(bytes, 0);
  if (magic != kArduPilotMagic16 && magic != kArduPilotMagic32) return PacketFault::bad_magic;
  const std::size_t channels = magic == kArduPilotMagic16 ? 16 : 32;
  const std::size_t expected = kArduPilotServoHeaderBytes + 2 * channels;
  if (length < expected || bytes.size() < expected) return PacketFault::short_packet;
  if (length > expected) return PacketFault::oversized;
  ArduPilotServo servo;
  servo.frame_rate_hz = read_at<std::uint16_t>(bytes, 2);
  servo.frame_count = read_at<std::uint32_t>(bytes, 4);
  for (std::size_t i = 0; i < channels; ++i) servo.pwm_us[i] = read_at<std::uint16_t>(bytes, 8 + 2 * i);
  return servo;
}

ArduPilotState ardupilot_state(double t_s, const SensorReadings& s) {
  const RigidBodyState& truth = s.truth.state;
  const Eigen::Matrix3d R_FRD_B = q_B_FRD().conjugate().toRotationMatrix();
  const Eigen::Matrix3d R_NED_W = q_NED_W().toRotationMatrix();
  ArduPilotState a;
  a.timestamp_s = t_s;
  a.gyro_FRD_rad_s = R_FRD_B * s.imu.gyro_B_rad_s;
  a.accel_FRD_m_s2 = R_FRD_B * s.imu.accel_B_m_s2;
  a.p_NED_m = R_NED_W * truth.p_W;
  a.v_NED_m_s = R_NED_W * truth.v_W;
  a.q_NED_FRD = (q_NED_W() * truth.q_WB * q_B_FRD()).normalized();
  if (a.q_NED_FRD.w() < 0.0) a.q_NED_FRD.coeffs() *= -1.0;  // the same rotation, written with w >= 0
  a.range_valid = s.range.valid;
  a.range_m = s.range.range_m;
  return a;
}

std::string encode_state(const ArduPilotState& a) {
  std::string out = "\n{\"timestamp\":";
  append_number(out, a.timestamp_s);
  out += ",\"imu\":{\"gyro\":";
  append_array(out, a.gyro_FRD_rad_s);
  out += ",\"accel_body\":";
  append_array(out, a.accel_FRD_m_s2);
  out += "},\"position\":";
  append_array(out, a.p_NED_m);
  out += ",\"velocity\":";
  append_array(out, a.v_NED_m_s);
  out += ",\"quaternion\":";
  append_array(out, Eigen::Vector4d(a.q_NED_FRD.w(), a.q_NED_FRD.x(), a.q_NED_FRD.y(), a.q_NED_FRD.z()));
  if (a.range_valid) {
    out += ",\"rng_1\":";
    append_number(out, a.range_m);
  }
  out += "}\n";
  return out;
}

ArduPilotRcPacket encode_rc(const std::array<std::uint16_t, kArduPilotRcChannels>& channels_us) {
  ArduPilotRcPacket out{};
  std::memcpy(out.data(), channels_us.data(), out.size());
  return out;
}

RotorVector rotor_speeds_from_pwm(const ArduPilotServo& servo, double pwm_min_us, double pwm_max_us,
                                  double w_max_rad_s) {
  RotorVector w = RotorVector::Zero();
  for (std::size_t k = 0; k < 4; ++k) {
    const double throttle = (servo.pwm_us[k] - pwm_min_us) / (pwm_max_us - pwm_min_us);
    w[kArduPilotMotorRotor[k] - 1] = std::clamp(throttle, 0.0, 1.0) * w_max_rad_s;
  }
  return w;
}

}  // namespace quadsim
