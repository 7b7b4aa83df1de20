// The SITL bridge (sitl/): Betaflight's packets byte for byte against struct.pack of
// Betaflight's own harness (src/test/sitl/sitl_harness.py: "<18d", "<d16H", "<4f"), the
// frames as sitl.c reads them back, the motor table against the mixer's geometry and
// Betaflight's quad-X mixer, and the link's lockstep, resends, bad packets and timeout
// against a fake firmware on loopback. ArduPilot's likewise: its servo packet against
// struct.pack of SIM_JSON.h's layout, the JSON line read back the way SIM_JSON.cpp's
// parser reads it (strstr and sscanf), its frames, its "+" motor table against
// AP_MotorsMatrix, and its link's connect, repeats, restarts and strangers. PX4's: each
// MAVLink 2 frame byte for byte against pymavlink's (mavgen from common.xml), the stream
// reader's resynchronisation, its frames, and its link's lockstep against a fake PX4.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <future>
#include <map>
#include <sstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "quadsim/models/mixer.hpp"
#include "quadsim/world/assets.hpp"
#include "quadsim/sitl/ardupilot.hpp"
#include "quadsim/sitl/betaflight.hpp"
#include "quadsim/sitl/mavlink.hpp"
#include "quadsim/sitl/px4.hpp"
#include "quadsim/sitl/link.hpp"
#include "quadsim/sitl/sockets.hpp"

namespace quadsim {
namespace {

std::string hex(std::span<const std::uint8_t> bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::uint8_t b : bytes) out += {digits[b >> 4], digits[b & 15]};
  return out;
}

std::vector<std::uint8_t> from_hex(const std::string& h) {
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < h.size(); i += 2) out.push_back(static_cast<std::uint8_t>(std::stoi(h.substr(i, 2), nullptr, 16)));
  return out;
}

std::int64_t counter(const ControllerCounters& counters, std::string_view name) {
  for (const auto& [n, value] : counters) {
    if (n == name) return value;
  }
  ADD_FAILURE() << "no counter " << name;
  return -1;
}

TEST(BetaflightPackets, FdmIsTheHarnessStructPackOf18LittleEndianDoubles) {
  BetaflightFdm f;
  f.timestamp_s = 1.5;
  f.gyro_rad_s = {0.1, -0.2, 0.3};
  f.accel_m_s2 = {-0.4, 0.5, -9.80665};
  f.quat_wxyz = {0.5, 0.5, -0.5, 0.5};
  f.velocity_enu_m_s = {1.0, 2.0, -3.0};
  f.longitude_deg = 153.0000001;
  f.latitude_deg = -27.5;
  f.altitude_m = 30.25;
  f.pressure_Pa = 101325.0;
  // python3 -c "import struct; print(struct.pack('<18d', 1.5, 0.1, -0.2, ...).hex())"
  EXPECT_EQ(hex(encode_fdm(f)),
            "000000000000f83f9a9999999999b93f9a9999999999c9bf333333333333d33f9a9999999999d9bf000000000000e03f05a3923a"
            "019d23c0000000000000e03f000000000000e03f000000000000e0bf000000000000e03f000000000000f03f0000000000000040"
            "00000000000008c0e5af3500002063400000000000803bc00000000000403e4000000000d0bcf840");
}

TEST(BetaflightPackets, RcIsADoubleAnd16LittleEndianUint16) {
  BetaflightRc rc;
  rc.fill(1000);
  rc[0] = 1500, rc[1] = 1400, rc[3] = 1600, rc[4] = 2000;
  EXPECT_EQ(hex(encode_rc(2.25, rc)),
            "0000000000000240dc057805e8034006d007e803e803e803e803e803e803e803e803e803e803e803");
}

TEST(BetaflightPackets, MotorsDecodeFourFloatsOrNameTheFault) {
  const std::vector<std::uint8_t> good = from_hex("0000803e0000003f0000403f0000803f");  // '<4f' 0.25 .. 1
  const auto m = decode_motors(good, good.size());
  ASSERT_TRUE(std::holds_alternative<BetaflightMotors>(m));
  EXPECT_EQ(std::get<BetaflightMotors>(m), (BetaflightMotors{0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(std::get<PacketFault>(decode_motors(std::span(good).first(15), 15)), PacketFault::short_packet);
  EXPECT_EQ(std::get<PacketFault>(decode_motors(good, 17)), PacketFault::oversized);
  EXPECT_EQ(std::get<PacketFault>(decode_motors(good, 65507)), PacketFault::oversized);
  std::vector<std::uint8_t> nan = good;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 8, &q, 4);
  EXPECT_EQ(std::get<PacketFault>(decode_motors(nan, nan.size())), PacketFault::non_finite);
}

// sitl.c's reconstruction of q_NWU (body F to north-west-up) from the packet, as it is
// written there (ENABLE_GAZEBO_BRIDGE): negate qy and qz, then Rz(pi/2) times it.
Eigen::Quaterniond as_sitl_c_reads(const Eigen::Vector4d& pkt) {
  const double k = std::numbers::sqrt2 / 2, w = pkt[0], x = pkt[1], y = -pkt[2], z = -pkt[3];
  return {k * (w - z), k * (x - y), k * (y + x), k * (z + w)};
}

Eigen::Quaterniond about_z(double a) { return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())); }

TEST(BetaflightFrames, TheFirmwareRecoversTheBoardAttitudeInNorthWestUp) {
  SensorReadings s;
  GpsMirror mirror;
  for (const Eigen::Vector3d& axis_angle : {Eigen::Vector3d(0.3, -0.2, 1.1), Eigen::Vector3d(-0.7, 0.4, -2.5)}) {
    s.truth.state.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(axis_angle.norm(), axis_angle.normalized()));
    const Eigen::Quaterniond q_nwu = as_sitl_c_reads(betaflight_fdm(0.0, s, mirror).quat_wxyz);
    // North, west, up are y, -x, z of ENU: Rz(-pi/2); F is B turned +45 deg.
    const Eigen::Quaterniond expected = about_z(-std::numbers::pi / 2) * s.truth.state.q_WB * about_z(std::numbers::pi / 4);
    EXPECT_NEAR(std::abs(q_nwu.dot(expected)), 1.0, 1e-15);
  }
  // Yawed -45 deg in ENU, the board's nose points east: heading 90 deg, NWU yaw -90 deg.
  s.truth.state.q_WB = about_z(-std::numbers::pi / 4);
  const Eigen::Vector3d nose_nwu = as_sitl_c_reads(betaflight_fdm(0.0, s, mirror).quat_wxyz) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR((nose_nwu - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-15);
}

TEST(BetaflightFrames, GyroAndAccelerometerAreTheBoardsAsTheHarnessSendsThem) {
  SensorReadings s;
  GpsMirror mirror;
  // A roll to the right about the board's x (B's (1, 1)/sqrt 2) and a nose-down pitch
  // about its y (B's (-1, 1)/sqrt 2), 1 rad/s each; at rest, level: +g up.
  s.imu.gyro_B_rad_s = Eigen::Vector3d(1, 1, 0) / std::numbers::sqrt2 + Eigen::Vector3d(-1, 1, 0) / std::numbers::sqrt2 * 2;
  s.imu.gyro_B_rad_s.z() = 0.5;
  s.imu.accel_B_m_s2 = {0, 0, 9.80665};
  const BetaflightFdm f = betaflight_fdm(0.0, s, mirror);
  // The harness: roll right +, pitch nose up +, yaw left (CCW) +.
  EXPECT_NEAR((f.gyro_rad_s - Eigen::Vector3d(1, -2, 0.5)).norm(), 0.0, 1e-15);
  // sitl.c negates the packet: the firmware reads +1 g on z, 256 counts.
  EXPECT_NEAR((f.accel_m_s2 - Eigen::Vector3d(0, 0, -9.80665)).norm(), 0.0, 1e-15);
}

TEST(BetaflightFrames, GpsIsMirroredAboutTheFirstFixAndALostFixIs999) {
  SensorReadings s;
  GpsMirror mirror;
  EXPECT_EQ(betaflight_fdm(0.0, s, mirror).latitude_deg, 999.0);  // no fix yet
  EXPECT_FALSE(mirror.set);
  s.gps.fix = GpsFix::fix_3d;
  s.gps.latitude_deg = 47.0, s.gps.longitude_deg = 8.5;
  EXPECT_EQ(betaflight_fdm(0.1, s, mirror).latitude_deg, 47.0);
  s.gps.latitude_deg = 47.001, s.gps.longitude_deg = 8.502;
  const BetaflightFdm f = betaflight_fdm(0.2, s, mirror);
  // sitl.c un-mirrors about the first packet's: 2 origin - packet is the true fix.
  EXPECT_DOUBLE_EQ(2 * 47.0 - f.latitude_deg, 47.001);
  EXPECT_DOUBLE_EQ(2 * 8.5 - f.longitude_deg, 8.502);
}

TEST(BetaflightMotorTable, EachMotorActsAsBetaflightsQuadXMixerSays) {
  // src/main/flight/mixer_init.c, mixerQuadX: {throttle, roll, pitch, yaw} of motors 1..4;
  // roll right, pitch nose down and yaw clockwise (nose right) positive.
  const double quad_x[4][3] = {{-1, 1, -1}, {-1, -1, 1}, {1, 1, 1}, {1, -1, -1}};
  const AirframeParams a;
  const Eigen::Matrix4d M = allocation_matrix(a);
  const Eigen::Matrix2d R_FB = Eigen::Rotation2Dd(-kBetaflightBoardYaw_rad).toRotationMatrix();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector4d U = M.col(kBetaflightMotorRotor[static_cast<std::size_t>(k)] - 1);
    const Eigen::Vector2d tau_F = R_FB * U.segment<2>(1);
    const double arm = a.arm_length_m / std::numbers::sqrt2 * a.thrust_coeff_N_s2;
    SCOPED_TRACE("motor " + std::to_string(k + 1));
    EXPECT_NEAR(tau_F.x(), quad_x[k][0] * arm, 1e-18);   // roll right: about +x of forward-left-up
    EXPECT_NEAR(tau_F.y(), quad_x[k][1] * arm, 1e-18);   // nose down: about +y
    EXPECT_NEAR(U[3], -quad_x[k][2] * a.drag_torque_coeff_Nm_s2, 1e-18);  // clockwise: about -z
  }
  EXPECT_EQ(rotor_speeds_from_motors({0.25, 0.5, 1.5, -0.1}, 1000.0), RotorVector(500, 250, 1000, 0));
}

// A fake firmware on loopback: for each fdm_packet, the datagrams `answer` gives.
class FakeFirmware {
 public:
  explicit FakeFirmware(std::int64_t port) : socket_({"127.0.0.1", port}) {}
  // Waits for one fdm_packet (and its rc_packet) and sends `replies` to the motor port.
  void answer(const std::vector<std::vector<std::uint8_t>>& replies, std::int64_t motor_port) {
    std::array<std::uint8_t, 256> buffer{};
    while (socket_.receive(buffer, 2.0).value_or(Datagram{}).length != kBetaflightFdmBytes) {
    }
    for (const auto& r : replies) socket_.send_to({"127.0.0.1", motor_port}, r);
  }

 private:
  UdpSocket socket_;
};

BetaflightLinkParams ports(std::int64_t base) {
  BetaflightLinkParams p;
  p.state_port = base, p.rc_port = base, p.motor_port = base + 1;
  p.rc_us.rows = {{0, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000}};
  return p;
}

TEST(BetaflightLinkTest, BadPacketsAreCountedAndTheNextGoodOneIsTheAnswer) {
  const BetaflightLinkParams p = ports(19201);
  FakeFirmware fw(p.state_port);
  BetaflightLink link(p, {});
  const std::vector<std::uint8_t> good = from_hex("0000803e0000003f0000403f0000803f");
  std::vector<std::uint8_t> nan = good;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data(), &q, 4);
  std::vector<std::uint8_t> big(100, 0);
  auto replies = std::async(std::launch::async, [&] {
    fw.answer({std::vector<std::uint8_t>(good.begin(), good.begin() + 3), big, nan, good, good}, p.motor_port);
    fw.answer({good}, p.motor_port);
  });
  EXPECT_EQ(link.exchange(0.0, SensorReadings{}), (BetaflightMotors{0.25, 0.5, 0.75, 1.0}));
  replies.wait_for(std::chrono::milliseconds(50));  // the extra good answer is in flight
  EXPECT_EQ(link.exchange(0.001, SensorReadings{}), (BetaflightMotors{0.25, 0.5, 0.75, 1.0}));
  replies.get();
  const ControllerCounters c = link.counters();
  const ControllerCounters expected{{"exchanges", 2}, {"resends", 0}, {"stale", 1},   {"short_packet", 1},
                                    {"oversized", 1}, {"non_finite", 1}};
  EXPECT_EQ(c, expected);
}

TEST(BetaflightLinkTest, AnUnansweredRequestIsSentAgainThenTheRunIsLost) {
  const BetaflightLinkParams p = ports(19211);
  FakeFirmware fw(p.state_port);
  BetaflightLink link(p, {.connect_s = 0.35, .reply_s = 0.35, .resend_s = 0.1});
  try {
    link.exchange(0.0, SensorReadings{});
    FAIL() << "no ControllerLost";
  } catch (const ControllerLost& e) {
    EXPECT_STREQ(e.what(),
                 "betaflight sent no servo_packet to 127.0.0.1:19212 within 0.35 s of wall time (fdm_packet to "
                 "127.0.0.1:19211, after 0 exchanges)");
  }
  EXPECT_EQ(counter(link.counters(), "resends"), 3);  // at 0.1, 0.2 and 0.3 s
}

TEST(BetaflightLinkTest, APortInUseIsRefusedByName) {
  const BetaflightLinkParams p = ports(19221);
  const UdpSocket taken({"127.0.0.1", p.motor_port});
  try {
    BetaflightLink link(p, {});
    FAIL() << "bound twice";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot bind UDP 127.0.0.1:19222: Address already in use");
  }
  BetaflightLinkParams bad = p;
  bad.bind_address = "localhost";
  EXPECT_THROW(
      {
        try {
          BetaflightLink link(bad, {});
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "'localhost' is not an IPv4 address (dotted decimal, such as 127.0.0.1)");
          throw;
        }
      },
      std::runtime_error);
}

TEST(ArduPilotPackets, ServoPacketIsSimJsonsStruct) {
  // python3 -c "import struct; print(struct.pack('<HHI16H', 18458, 1000, 7, 1100, 1200, 1300, 1400, *[0]*12).hex())"
  const auto p16 = from_hex("1a48e803070000004c04b00414057805000000000000000000000000000000000000000000000000");
  const auto servo = std::get<ArduPilotServo>(decode_servo(p16, p16.size()));
  EXPECT_EQ(servo.frame_rate_hz, 1000);
  EXPECT_EQ(servo.frame_count, 7U);
  EXPECT_EQ(servo.pwm_us[0], 1100);
  EXPECT_EQ(servo.pwm_us[3], 1400);
  EXPECT_EQ(servo.pwm_us[4], 0);
  // SERVO_32_ENABLE: struct.pack('<HHI32H', 29569, 400, 0x01020304, *range(1000, 1032))
  const auto p32 = from_hex(
      "8173900104030201e803e903ea03eb03ec03ed03ee03ef03f003f103f203f303f403f503f603f703f803f903fa03fb03fc03fd03fe03ff03"
      "00040104020403040404050406040704");
  const auto wide = std::get<ArduPilotServo>(decode_servo(p32, p32.size()));
  EXPECT_EQ(wide.frame_count, 0x01020304U);
  EXPECT_EQ(wide.pwm_us[31], 1031);
  EXPECT_EQ(std::get<PacketFault>(decode_servo(p16, 1)), PacketFault::short_packet);
  EXPECT_EQ(std::get<PacketFault>(decode_servo(p16, 39)), PacketFault::short_packet);
  EXPECT_EQ(std::get<PacketFault>(decode_servo(p16, 41)), PacketFault::oversized);
  EXPECT_EQ(std::get<PacketFault>(decode_servo(p32, 40)), PacketFault::short_packet);  // a 32-channel magic, 16 channels
  auto wrong = p16;
  wrong[0] = 0x1b;
  EXPECT_EQ(std::get<PacketFault>(decode_servo(wrong, wrong.size())), PacketFault::bad_magic);
}

TEST(ArduPilotPackets, RcIsEightLittleEndianUint16) {
  // struct.pack('<8H', 1500, 1400, 1000, 1600, 2000, 1000, 1800, 1000): AP_RCProtocol_UDP's 8 channels
  EXPECT_EQ(hex(encode_rc(std::array<std::uint16_t, 8>{1500, 1400, 1000, 1600, 2000, 1000, 1800, 1000})),
            "dc057805e8034006d007e8030807e803");
}

TEST(ArduPilotPackets, TheStateAtRestIsTheReadmesLineWithAQuaternion) {
  EXPECT_EQ(encode_state(ArduPilotState{}),
            "\n{\"timestamp\":0,\"imu\":{\"gyro\":[0,0,0],\"accel_body\":[0,0,0]},\"position\":[0,0,0],"
            "\"velocity\":[0,0,0],\"quaternion\":[1,0,0,0]}\n");
  ArduPilotState with_range;
  with_range.range_valid = true, with_range.range_m = 2.5;
  EXPECT_NE(encode_state(with_range).find(",\"rng_1\":2.5}\n"), std::string::npos);
}

// The way SIM_JSON.cpp's parse_sensors reads a key: strstr for the section, then for the
// key, skip the key and two characters (":), then sscanf "[%f, %f, %f]".
std::vector<float> read_like_sim_json(const std::string& line, const char* section, const char* key, int n) {
  const char* p = std::strstr(line.c_str(), section);
  if (p == nullptr) return {};
  p += std::strlen(section) + 1;
  p = std::strstr(p, key);
  if (p == nullptr) return {};
  p += std::strlen(key) + 2;
  std::vector<float> v(4);
  const int read = n == 1 ? std::sscanf(p, "%f", &v[0])
                          : n == 3 ? std::sscanf(p, "[%f, %f, %f]", &v[0], &v[1], &v[2])
                                   : std::sscanf(p, "[%f, %f, %f, %f]", &v[0], &v[1], &v[2], &v[3]);
  if (read != n) return {};
  v.resize(static_cast<std::size_t>(n));
  return v;
}

TEST(ArduPilotFrames, NedAndForwardRightDownAsSimJsonReadsThem) {
  SensorReadings s;
  s.truth.state.p_W = {1.0, 2.0, 3.0};  // east, north, up
  s.truth.state.v_W = {-0.5, 0.25, -1.0};
  s.imu.gyro_B_rad_s = {0.1, 0.2, 0.3};
  s.imu.accel_B_m_s2 = {0.0, 0.0, 9.80665};  // at rest: the specific force is up
  const std::string line = encode_state(ardupilot_state(12.5, s));
  EXPECT_EQ(read_like_sim_json(line, "", "timestamp", 1), std::vector<float>{12.5F});
  // F's nose is y_B (north at rest), its right wing x_B, its down -z_B.
  EXPECT_EQ(read_like_sim_json(line, "imu", "gyro", 3), (std::vector<float>{0.2F, 0.1F, -0.3F}));
  EXPECT_EQ(read_like_sim_json(line, "imu", "accel_body", 3), (std::vector<float>{0.0F, 0.0F, -9.80665F}));
  EXPECT_EQ(read_like_sim_json(line, "", "position", 3), (std::vector<float>{2.0F, 1.0F, -3.0F}));
  EXPECT_EQ(read_like_sim_json(line, "", "velocity", 3), (std::vector<float>{0.25F, -0.5F, 1.0F}));
  EXPECT_EQ(read_like_sim_json(line, "", "quaternion", 4), (std::vector<float>{1.0F, 0.0F, 0.0F, 0.0F}));
}

TEST(ArduPilotFrames, QuadsimsEulerAnglesAreArduPilotsTurnedAQuarter) {
  // ArduPilot's ZYX roll, pitch, yaw of q_NED,FRD (its Quaternion::to_euler).
  const auto euler = [](double phi, double theta, double psi) {
    SensorReadings s;
    s.truth.state.q_WB = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX());
    const Eigen::Quaterniond q = ardupilot_state(0.0, s).q_NED_FRD;
    return Eigen::Vector3d(std::atan2(2 * (q.w() * q.x() + q.y() * q.z()), 1 - 2 * (q.x() * q.x() + q.y() * q.y())),
                           std::asin(2 * (q.w() * q.y() - q.z() * q.x())),
                           std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z())));
  };
  // Yaw left (psi) is yaw right negative; a turn about x_B (F's right wing) is nose up;
  // one about y_B (F's nose) is roll right.
  EXPECT_TRUE(euler(0, 0, 0.5).isApprox(Eigen::Vector3d(0, 0, -0.5), 1e-12));
  EXPECT_TRUE(euler(0.3, 0, 0).isApprox(Eigen::Vector3d(0, 0.3, 0), 1e-12));
  EXPECT_TRUE(euler(0, 0.2, 0).isApprox(Eigen::Vector3d(0.2, 0, 0), 1e-12));
}

TEST(ArduPilotMotorTable, EachMotorActsAsAPMotorsMatrixsPlusSays) {
  // libraries/AP_Motors/AP_MotorsMatrix.cpp, MOTOR_FRAME_TYPE_PLUS: motors 1..4 at 90, -90,
  // 0 and 180 deg, yaw factors CCW +1, CCW, CW -1, CW; add_motor gives roll factor
  // cos(angle + 90 deg) and pitch factor cos(angle); roll right, nose up and yaw right
  // (clockwise) positive.
  const double angle_deg[4] = {90, -90, 0, 180}, yaw_factor[4] = {1, 1, -1, -1};
  const AirframeParams a;
  const Eigen::Matrix4d M = allocation_matrix(a);
  const Eigen::Matrix3d R_FRD_B = (Eigen::AngleAxisd(kArduPilotBoardYaw_rad, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix()
                                      .transpose();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector4d U = M.col(kArduPilotMotorRotor[static_cast<std::size_t>(k)] - 1);
    const Eigen::Vector3d tau_FRD = R_FRD_B * U.tail<3>();
    const double rad = angle_deg[k] * std::numbers::pi / 180.0;
    const double arm = a.arm_length_m * a.thrust_coeff_N_s2;
    SCOPED_TRACE("motor " + std::to_string(k + 1));
    EXPECT_NEAR(tau_FRD.x(), std::cos(rad + std::numbers::pi / 2) * arm, 1e-18);
    EXPECT_NEAR(tau_FRD.y(), std::cos(rad) * arm, 1e-18);
    EXPECT_NEAR(tau_FRD.z(), yaw_factor[k] * a.drag_torque_coeff_Nm_s2, 1e-18);
  }
  ArduPilotServo servo;
  servo.pwm_us = {1250, 1500, 2100, 900};
  EXPECT_EQ(rotor_speeds_from_pwm(servo, 1000, 2000, 1000.0), RotorVector(250, 0, 500, 1000));
}

// A fake ArduPilot on loopback: the client, from `address` (127.0.0.x).
class FakeArduPilot {
 public:
  FakeArduPilot(const std::string& address, std::int64_t physics_port)
      : socket_({address, 0}), physics_{"127.0.0.1", physics_port} {}
  void send(std::uint32_t frame_count, std::uint16_t motor1_us) {
    std::array<std::uint8_t, 40> p{};
    const std::uint16_t magic = kArduPilotMagic16;
    std::memcpy(p.data(), &magic, 2);
    std::memcpy(p.data() + 4, &frame_count, 4);
    std::memcpy(p.data() + 8, &motor1_us, 2);
    socket_.send_to(physics_, p);
  }
  void send_raw(std::span<const std::uint8_t> bytes) { socket_.send_to(physics_, bytes); }
  // The next state line's timestamp.
  double state() {
    std::array<std::uint8_t, 1024> buffer{};
    const auto d = socket_.receive(buffer, 2.0);
    const std::string line(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(d ? d->length : 0));
    const auto t = read_like_sim_json(line, "", "timestamp", 1);
    return t.empty() ? -1.0 : t[0];
  }

 private:
  UdpSocket socket_;
  Endpoint physics_;
};

ArduPilotLinkParams ardupilot_ports(std::int64_t base) {
  ArduPilotLinkParams p;
  p.physics_port = base, p.rc_port = base + 1;
  p.rc_us.rows = {{0, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000}};
  return p;
}

TEST(ArduPilotLinkTest, TheFirstPacketNamesTheFirmwareAndEachNextFrameAnswers) {
  const ArduPilotLinkParams p = ardupilot_ports(19231);
  ArduPilotLink link(p, {});
  FakeArduPilot ap("127.0.0.1", p.physics_port), stranger("127.0.0.2", p.physics_port);
  ap.send(0, 1000);
  ap.send(0, 1000);  // its once-a-second repeat, queued before quadsim answered
  auto firmware = std::async(std::launch::async, [&] {
    EXPECT_EQ(ap.state(), 0.0);
    stranger.send(1, 1999);
    ap.send_raw(std::vector<std::uint8_t>(12, 0x55));
    ap.send(1, 1100);
    EXPECT_EQ(ap.state(), 0.001F);
    ap.send(1, 1100);     // the state was lost: the same frame again
    EXPECT_EQ(ap.state(), 0.001F);  // answered again
    ap.send(2, 1200);
  });
  EXPECT_EQ(link.exchange(0.0, SensorReadings{}).pwm_us[0], 1100);
  EXPECT_EQ(link.exchange(0.001, SensorReadings{}).pwm_us[0], 1200);
  firmware.get();
  const ControllerCounters expected{{"exchanges", 2},  {"resends", 1},   {"stale", 0},       {"short_packet", 0},
                                    {"oversized", 0},  {"bad_magic", 1}, {"other_sender", 1}};
  EXPECT_EQ(link.counters(), expected);
}

TEST(ArduPilotLinkTest, ARestartOrSilenceEndsTheRunByName) {
  const ArduPilotLinkParams p = ardupilot_ports(19241);
  ArduPilotLink link(p, {.connect_s = 2.0, .reply_s = 0.3, .resend_s = 0.5});
  FakeArduPilot ap("127.0.0.1", p.physics_port);
  auto firmware = std::async(std::launch::async, [&] {
    ap.send(40, 1000);
    ap.state();
    ap.send(41, 1000);
    ap.state();
    ap.send(0, 1000);  // a new process's first frame
  });
  link.exchange(0.0, SensorReadings{});
  try {
    link.exchange(0.001, SensorReadings{});
    FAIL() << "no ControllerLost";
  } catch (const ControllerLost& e) {
    EXPECT_STREQ(e.what(), "ardupilot restarted: its frame_count went from 41 to 0 after 1 exchanges");
  }
  firmware.get();
  ArduPilotLink silent(ardupilot_ports(19251), {.connect_s = 0.2, .reply_s = 0.2, .resend_s = 0.5});
  try {
    silent.exchange(0.0, SensorReadings{});
    FAIL() << "no ControllerLost";
  } catch (const ControllerLost& e) {
    EXPECT_STREQ(e.what(),
                 "ardupilot sent no servo packet to 127.0.0.1:19251 within 0.2 s of wall time (is it running with "
                 "--model JSON, and its --sim-port-out 19251?)");
  }
}

// The frames pymavlink packs (mavgen --wire-protocol=2.0 of common.xml; srcSystem 1,
// srcComponent 51, the sequence given): MAVLink 2, trailing zeros cut.
std::string frame_hex(std::uint32_t id, std::uint8_t sequence, std::vector<std::uint8_t> payload) {
  return hex(encode_frame({sequence, 1, 51, id, std::move(payload)}));
}

TEST(MavlinkFrames, EachIsPymavlinksBytes) {
  EXPECT_EQ(x25_crc(std::vector<std::uint8_t>{'1', '2', '3', '4', '5', '6', '7', '8', '9'}), 0x6F91);  // CRC-16/MCRF4XX check
  EXPECT_EQ(frame_hex(0, 0, heartbeat_payload()), "fd0900000001330000000000000000080004034c16");
  HilSensor s;
  s.time_usec = 1234567;
  s.accel_FRD_m_s2 = {0.5F, -0.25F, -9.80665F};
  s.gyro_FRD_rad_s = {0.1F, -0.2F, 0.3F};
  s.mag_FRD_gauss = {0.21F, 0.01F, 0.43F};
  s.abs_pressure_hPa = 1013.25F, s.pressure_alt_m = 488.0F, s.temperature_degC = 15.0F;
  s.fields_updated = kPx4Accel | kPx4Gyro | kPx4Mag | kPx4Baro;
  EXPECT_EQ(frame_hex(107, 1, payload(s)), "fd3e00000101336b000087d61200000000000000003f000080be0ae81cc1cdcccc3dcdcc4cbe9a99993e3d0a573e0ad7233cf628dc3e00507d44000000000000f44300007041ff1b3906");
  HilGps g;
  g.time_usec = 2000000, g.fix_type = 3, g.lat_degE7 = 473977420, g.lon_degE7 = 85455940, g.alt_mm = 488000;
  g.eph_cm = 30, g.epv_cm = 50, g.vel_cm_s = 141, g.vn_cm_s = 100, g.ve_cm_s = -100, g.vd_cm_s = 5, g.cog_cdeg = 31500;
  g.satellites_visible = 10;
  EXPECT_EQ(frame_hex(113, 2, payload(g)), "fd24000002013371000080841e00000000004c52401c44f41705407207001e0032008d0064009cff05000c7b030ade19");
  HilStateQuaternion q;
  q.time_usec = 3000000, q.w_FRD_rad_s = {0.1F, -0.2F, 0.3F};
  q.lat_degE7 = 473977420, q.lon_degE7 = 85455940, q.alt_mm = 488000;
  q.v_NED_cm_s = {100, -100, 5}, q.accel_FRD_mG = {10, -20, -1000};
  EXPECT_EQ(frame_hex(115, 3, payload(q)), "fd400000030133730000c0c62d00000000000000803f000000000000000000000000cdcccc3dcdcc4cbe9a99993e4c52401c44f417054072070064009cff0500000000000a00ecff18fc78c4");
  RcChannels rc;
  rc.time_boot_ms = 4000, rc.chancount = 8;
  rc.channels_us = {1500, 1500, 1000, 1500, 2000, 1000, 1000, 1000};
  EXPECT_EQ(frame_hex(65, 4, payload(rc)), "fd2a0000040133410000a00f0000dc05dc05e803dc05d007e803e803e803000000000000000000000000000000000000000008ff6131");
}

TEST(MavlinkFrames, TheReaderFindsFramesInAnyStreamAndCountsTheRest) {
  const std::vector<std::uint8_t> act = from_hex("fd5100000501335d0000404b4c000000000001000000000000000000803e0000003f0000403f0000803f00000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000081bbfe");
  MavlinkReader r;
  std::vector<std::uint8_t> stream{0x00, 0xFD, 0x07};  // noise, and a magic byte that starts no frame
  std::vector<std::uint8_t> corrupt = act;
  corrupt[20] ^= 0x01;  // a bit flipped: its CRC fails
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());
  const std::vector<std::uint8_t> unknown = from_hex("fd0100000001330a0000" "2a" "0000");  // message 10: not read
  stream.insert(stream.end(), unknown.begin(), unknown.end());
  stream.insert(stream.end(), act.begin(), act.end());
  for (std::size_t i = 0; i < stream.size(); i += 7) {  // in pieces, as TCP delivers
    r.feed(std::span(stream).subspan(i, std::min<std::size_t>(7, stream.size() - i)));
  }
  std::optional<MavlinkFrame> f = r.next();
  ASSERT_TRUE(f);
  EXPECT_EQ(f->message_id, 93U);
  EXPECT_EQ(f->sequence, 5);
  ASSERT_EQ(f->payload.size(), 81U);  // the cut zeros restored
  const auto controls = decode_hil_actuator_controls(f->payload);
  ASSERT_TRUE(controls);
  EXPECT_EQ(controls->time_usec, 5000000U);
  EXPECT_EQ(controls->controls[3], 1.0F);
  EXPECT_EQ(controls->mode, 129);
  EXPECT_EQ(controls->flags, 1U);
  EXPECT_FALSE(r.next());
  EXPECT_EQ(r.bad_crc(), 1);  // the flipped one (the stray magic byte has flags no frame has)
  EXPECT_EQ(r.unknown_messages(), 1);
  EXPECT_EQ(r.skipped_bytes(), static_cast<std::int64_t>(stream.size() - act.size()));
  std::vector<std::uint8_t> nan = f->payload;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 16, &q, 4);
  EXPECT_FALSE(decode_hil_actuator_controls(nan));
}

TEST(Px4Frames, ForwardRightDownAndNorthEastDownInPx4sUnits) {
  SensorReadings s;
  s.imu.gyro_B_rad_s = {0.1, 0.2, 0.3};
  s.imu.accel_B_m_s2 = {0.0, 0.0, 9.80665};
  s.mag.field_B_uT = {20.0, -1.0, -43.0};
  s.baro.pressure_Pa = 95000.0, s.baro.altitude_m = 540.0, s.baro.temperature_K = 288.15;
  const HilSensor h = px4_hil_sensor(2.5, s, true, false);
  EXPECT_EQ(h.time_usec, 2500000U);
  EXPECT_EQ(h.gyro_FRD_rad_s, Eigen::Vector3f(0.1F, -0.2F, -0.3F));
  EXPECT_EQ(h.accel_FRD_m_s2, Eigen::Vector3f(0.0F, -0.0F, -9.80665F));
  EXPECT_TRUE(h.mag_FRD_gauss.isApprox(Eigen::Vector3f(0.2F, 0.01F, 0.43F)));
  EXPECT_EQ(h.abs_pressure_hPa, 950.0F);
  EXPECT_NEAR(h.temperature_degC, 15.0F, 1e-4);
  EXPECT_EQ(h.fields_updated, kPx4Accel | kPx4Gyro | kPx4Mag);
  GpsReading g;
  g.fix = GpsFix::fix_3d, g.satellites = 10;
  g.latitude_deg = 47.397742, g.longitude_deg = 8.545594, g.altitude_m = 488.0;
  g.v_W_m_s = {-1.0, 1.0, 0.05};  // north-west, climbing
  g.horizontal_accuracy_m = 0.3;
  const HilGps m = px4_hil_gps(2.5, g);
  EXPECT_EQ(m.lat_degE7, 473977420);
  EXPECT_EQ(m.vn_cm_s, 100);
  EXPECT_EQ(m.ve_cm_s, -100);
  EXPECT_EQ(m.vd_cm_s, -5);
  EXPECT_EQ(m.vel_cm_s, 141);
  EXPECT_EQ(m.cog_cdeg, 31500);  // north-west
  EXPECT_EQ(m.eph_cm, 30);
  s.truth.state.q_WB = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ());  // yawed left
  s.truth.state.p_W = {0.0, 0.0, 10.0};
  const HilStateQuaternion t = px4_hil_state(2.5, s, site_origin(SiteParams{}));
  const Eigen::Quaternionf q(t.q_NED_FRD_wxyz[0], t.q_NED_FRD_wxyz[1], t.q_NED_FRD_wxyz[2], t.q_NED_FRD_wxyz[3]);
  // The nose (x_B, east at psi = 0) turned 0.5 rad left of east: a heading of 90 deg - 0.5 rad.
  const Eigen::Vector3f nose_NED = q * Eigen::Vector3f::UnitX();
  EXPECT_NEAR(std::atan2(nose_NED.y(), nose_NED.x()), std::numbers::pi / 2 - 0.5, 1e-6);
  EXPECT_EQ(t.alt_mm, 498000);
}

TEST(Px4MotorTable, TheParametersFilePlacesEachRotorWhereTheMixerHasIt) {
  // assets/sitl/px4_plus.params: CA_ROTORi_PX, _PY (forward-right-down, m) and _KM (drag
  // torque over thrust, + counter-clockwise) of PX4's motor i + 1.
  std::map<std::string, double> p;
  std::ifstream in(asset_path("sitl/px4_plus.params"));
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string name;
    double value = 0.0;
    if (line.empty() || line[0] == '#' || !(fields >> name >> value)) continue;
    p[name] = value;
  }
  const AirframeParams a;
  const Eigen::Matrix4d M = allocation_matrix(a);
  for (int k = 0; k < 4; ++k) {
    const std::string rotor = "CA_ROTOR" + std::to_string(k) + "_";
    const Eigen::Vector4d U = M.col(kPx4MotorRotor[static_cast<std::size_t>(k)] - 1) / a.thrust_coeff_N_s2;
    SCOPED_TRACE(rotor);
    // ActuatorEffectivenessRotors: moment = ct (r x axis) - ct KM axis, axis (0, 0, -1) in
    // forward-right-down: (-py, px, KM) per unit thrust, which is (-py, -px, -KM) in B.
    EXPECT_NEAR(U[1], -p.at(rotor + "PY"), 1e-12);
    EXPECT_NEAR(U[2], -p.at(rotor + "PX"), 1e-12);
    EXPECT_NEAR(U[3], -p.at(rotor + "KM"), 1e-12);
  }
  EXPECT_EQ(p.at("CA_ROTOR_COUNT"), 4);
}

// A fake PX4 on loopback: the TCP client, answering HIL_SENSOR as `answer` says.
class FakePx4 {
 public:
  explicit FakePx4(std::int64_t port) : port_(port) {}
  void connect() { stream_ = TcpStream::connect({"127.0.0.1", port_}, 2.0); }
  void close() { stream_.reset(); }
  // The next HIL_SENSOR's time_usec.
  std::uint64_t sensor() {
    for (;;) {
      while (auto f = reader_.next()) {
        if (f->message_id == 107) return read_u64(f->payload);
      }
      std::array<std::uint8_t, 4096> b{};
      const std::optional<std::size_t> n = stream_->receive(b, 2.0);
      if (!n || *n == 0) return 0;
      reader_.feed(std::span(b).first(*n));
    }
  }
  void controls(std::uint64_t time_usec, float motor1) {
    std::vector<std::uint8_t> p(81, 0);
    std::memcpy(p.data(), &time_usec, 8);
    std::memcpy(p.data() + 16, &motor1, 4);
    stream_->send(encode_frame({0, 1, 1, 93, p}));
  }

 private:
  static std::uint64_t read_u64(const std::vector<std::uint8_t>& p) {
    std::uint64_t v;
    std::memcpy(&v, p.data(), 8);
    return v;
  }
  std::int64_t port_;
  std::optional<TcpStream> stream_;
  MavlinkReader reader_;
};

TEST(Px4LinkTest, StartingThenLockstepOnTheSampleTimeThenAClosedConnection) {
  Px4LinkParams p;
  p.port = 19261;
  p.rc_us.rows = {{0, 1500, 1500, 1000, 1500, 1000, 1000, 1000, 1000}};
  // Starting, an exchange waits a control period of wall time: 0.3 s here, so that a slow
  // machine does not miss the first answer.
  Px4Link link(p, {.connect_s = 2.0, .reply_s = 0.5, .resend_s = 0.5}, 0.3, site_origin(SiteParams{}));
  FakePx4 px4(p.port);
  auto firmware = std::async(std::launch::async, [&] {
    px4.connect();
    EXPECT_EQ(px4.sensor(), 0U);     // starting: no answer
    EXPECT_EQ(px4.sensor(), 4000U);
    px4.controls(4000, 0.25F);
    EXPECT_EQ(px4.sensor(), 8000U);
    px4.controls(4000, 0.5F);        // late: an answer to the sample before
    px4.controls(8000, 0.75F);
    EXPECT_EQ(px4.sensor(), 12000U);
    px4.close();                     // PX4 gone
  });
  EXPECT_FALSE(link.exchange(0.0, SensorReadings{}));  // one control period of wall time, then on
  EXPECT_EQ(link.exchange(0.004, SensorReadings{})->controls[0], 0.25F);
  EXPECT_EQ(link.exchange(0.008, SensorReadings{})->controls[0], 0.75F);
  try {
    link.exchange(0.012, SensorReadings{});
    FAIL() << "no ControllerLost";
  } catch (const ControllerLost& e) {
    EXPECT_STREQ(e.what(), "px4 closed the connection (TCP 127.0.0.1:19261, after 2 exchanges)");
  }
  firmware.get();
  EXPECT_EQ(counter(link.counters(), "stale"), 1);
  Px4LinkParams silent = p;
  silent.port = 19262;
  Px4Link nobody(silent, {.connect_s = 0.2, .reply_s = 0.2, .resend_s = 0.5}, 0.004, site_origin(SiteParams{}));
  try {
    nobody.exchange(0.0, SensorReadings{});
    FAIL() << "no ControllerLost";
  } catch (const ControllerLost& e) {
    EXPECT_STREQ(e.what(),
                 "px4 did not connect within 0.2 s of wall time (is it running, its simulator_mavlink on this port?) "
                 "(TCP 127.0.0.1:19262, after 0 exchanges)");
  }
}

}  // namespace
}  // namespace quadsim
