#pragma once
// Betaflight's SITL (src/platform/SIMULATOR in its source), as its Gazebo bridge speaks it
// and as its own harness (src/test/sitl/sitl_harness.py) drives it (docs/sitl.md):
//   quadsim -> firmware  UDP 9003  fdm_packet: 18 little-endian doubles, the sensors at t;
//   quadsim -> firmware  UDP 9004  rc_packet: a double timestamp and 16 uint16 channels [us];
//   firmware -> quadsim  UDP 9002  servo_packet: 4 floats, the motors' throttle in [0, 1].
// The firmware answers each fdm_packet with one servo_packet, and runs its clock at the
// rate the packets' timestamps advance against its wall clock: quadsim sends, waits for
// the answer, then steps (lockstep). Every frame conversion is in this file, once.

#include <array>
#include <cstdint>
#include <span>
#include <variant>

#include <Eigen/Geometry>

#include "quadsim/engine/sensors.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/sitl/packets.hpp"

namespace quadsim {

inline constexpr std::size_t kBetaflightFdmBytes = 18 * 8;      // sizeof(fdm_packet)
inline constexpr std::size_t kBetaflightRcBytes = 8 + 16 * 2;   // sizeof(rc_packet)
inline constexpr std::size_t kBetaflightMotorBytes = 4 * 4;     // sizeof(servo_packet)
inline constexpr std::size_t kBetaflightRcChannels = 16;

// The flight controller's body frame F is quadsim's B turned +45 deg about z_B: the "+"
// airframe's rotors then sit on F's diagonals, spinning as Betaflight's quad-X expects
// (F's nose between rotors 1 and 4). F is forward-left-up like B.
inline constexpr double kBetaflightBoardYaw_rad = 0.7853981633974483;  // pi / 4

// Betaflight's motor k (1..4: rear right, front right, rear left, front left) drives
// quadsim's rotor kBetaflightMotorRotor[k - 1] (1..4, docs/conventions.md): the table of
// docs/sitl.md, which tests/sitl checks against the mixer's geometry.
inline constexpr std::array<int, 4> kBetaflightMotorRotor{2, 1, 3, 4};

// fdm_packet's fields, in the Gazebo bridge's frames (its target.h and sitl.c).
struct BetaflightFdm {
  double timestamp_s = 0.0;                                   // simulated time [s]
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();       // (roll right, pitch nose up, yaw left) in F [rad/s]
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();       // minus the specific force in F [m/s^2]
  Eigen::Vector4d quat_wxyz = Eigen::Vector4d(1, 0, 0, 0);    // Rx(pi) Rz(-pi/2) q_NWU,F Rx(pi), as the plugin sends
  Eigen::Vector3d velocity_enu_m_s = Eigen::Vector3d::Zero();  // east, north, up [m/s]
  double longitude_deg = 0.0;  // mirrored about the first fix, as the Gazebo plugin sends (sitl.c)
  double latitude_deg = 0.0;   // [deg]
  double altitude_m = 0.0;     // above mean sea level; the bridge makes its barometer from it [m]
  double pressure_Pa = 0.0;    // read only by the non-Gazebo builds [Pa]
};

using BetaflightFdmPacket = std::array<std::uint8_t, kBetaflightFdmBytes>;
using BetaflightRcPacket = std::array<std::uint8_t, kBetaflightRcBytes>;
using BetaflightRc = std::array<std::uint16_t, kBetaflightRcChannels>;  // AETR then AUX1..12 [us]

BetaflightFdmPacket encode_fdm(const BetaflightFdm& fdm);
BetaflightRcPacket encode_rc(double timestamp_s, const BetaflightRc& channels_us);

// The faults decode_motors finds, in the order the link counts them.
inline constexpr std::array<PacketFault, 3> kBetaflightFaults{PacketFault::short_packet, PacketFault::oversized,
                                                              PacketFault::non_finite};

using BetaflightMotors = std::array<double, 4>;  // throttle of motors 1..4, as sent (3D mode: [-1, 1])
// A datagram of `length` bytes whose first bytes are `bytes` (at most kBetaflightMotorBytes
// of them are read): the four throttles, or why not.
std::variant<BetaflightMotors, PacketFault> decode_motors(std::span<const std::uint8_t> bytes, std::size_t length);

// The sensors at t in fdm_packet's frames: body rates and specific force from the IMU,
// attitude from the truth (as Gazebo's plugin sends it), position from the GPS and the
// barometer's altitude, velocity from the GPS; no fix: latitude and longitude 999, the
// harness's sign of a lost GPS. `first_fix` is the fix the mirror is about: the first
// one sent, set then.
struct GpsMirror {
  bool set = false;
  double latitude_deg = 0.0, longitude_deg = 0.0;
};
BetaflightFdm betaflight_fdm(double t_s, const SensorReadings& sensors, GpsMirror& first_fix);

// The rotor speeds that the throttles command: each motor's throttle, clamped to [0, 1],
// times the airframe's w_max, on the rotor the table gives it [rad/s].
RotorVector rotor_speeds_from_motors(const BetaflightMotors& throttle, double w_max_rad_s);

}  // namespace quadsim
