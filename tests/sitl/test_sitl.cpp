// The SITL bridge (sitl/): Betaflight's packets byte for byte against struct.pack of
// Betaflight's own harness (src/test/sitl/sitl_harness.py: "<18d", "<d16H", "<4f"), the
// frames as sitl.c reads them back, the motor table against the mixer's geometry and
// Betaflight's quad-X mixer, and the link's lockstep, resends, bad packets and timeout
// against a fake firmware on loopback.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "quadsim/models/mixer.hpp"
#include "quadsim/sitl/betaflight.hpp"
#include "quadsim/sitl/link.hpp"
#include "quadsim/sitl/udp.hpp"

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
    while (socket_.receive(buffer, 2.0).value_or(0) != kBetaflightFdmBytes) {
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
  const ControllerCounters c = link.counters().named();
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
  EXPECT_EQ(link.counters().resends, 3);  // at 0.1, 0.2 and 0.3 s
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

}  // namespace
}  // namespace quadsim
