#pragma once
// ArduPilot's JSON SITL interface (libraries/SITL/SIM_JSON.cpp, and its
// libraries/SITL/examples/JSON/readme.md), as `--model JSON` speaks it (docs/sitl.md):
//   firmware -> quadsim  UDP 9002  servo packet: uint16 magic 18458, uint16 frame_rate,
//                                  uint32 frame_count, uint16 pwm[16] [us] (magic 29569:
//                                  pwm[32]), little-endian, from the firmware's own port;
//   quadsim -> firmware  that port one JSON line, preceded and ended by "\n": the state at t;
//   quadsim -> firmware  UDP 5501  the RC receiver: 8 uint16 channels [us].
// The firmware is the client: it sends a servo packet, blocks until the state comes back,
// advances its clock to the state's timestamp, runs, and sends the next frame with
// frame_count one higher. So its clock is quadsim's, exactly (lockstep). Every frame
// conversion is in this file, once.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <variant>

#include <Eigen/Geometry>

#include "quadsim/engine/sensors.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/sitl/packets.hpp"

namespace quadsim {

inline constexpr std::uint16_t kArduPilotMagic16 = 18458;  // servo_packet_16
inline constexpr std::uint16_t kArduPilotMagic32 = 29569;  // servo_packet_32 (SERVO_32_ENABLE)
inline constexpr std::size_t kArduPilotServoHeaderBytes = 8;
inline constexpr std::size_t kArduPilotServoMaxBytes = kArduPilotServoHeaderBytes + 32 * 2;
inline constexpr std::size_t kArduPilotRcChannels = 8;  // AP_RCProtocol_UDP takes 8 or 16

// The flight controller's body frame F is quadsim's B turned +90 deg about z_B: F's nose is
// rotor 4's arm. ArduPilot's "+" quad (FRAME_CLASS 1, FRAME_TYPE 0) has its clockwise
// motors front and back and its counter-clockwise ones left and right; the default
// airframe's clockwise rotors are 2 and 4 (docs/conventions.md), so they go front and back.
inline constexpr double kArduPilotBoardYaw_rad = 1.5707963267948966;  // pi / 2

// ArduPilot's motor k (1..4 on servo outputs 1..4, AP_MotorsMatrix's "+": right CCW, left
// CCW, front CW, back CW) drives quadsim's rotor kArduPilotMotorRotor[k - 1]: the table of
// docs/sitl.md, which tests/sitl checks against the mixer's geometry.
inline constexpr std::array<int, 4> kArduPilotMotorRotor{1, 3, 4, 2};

// The faults decode_servo finds, in the order the link counts them (other_sender: the link's).
inline constexpr std::array<PacketFault, 4> kArduPilotFaults{PacketFault::short_packet, PacketFault::oversized,
                                                             PacketFault::bad_magic, PacketFault::other_sender};

struct ArduPilotServo {
  std::uint16_t frame_rate_hz = 0;  // SIM_RATE_HZ: the step it asks for (quadsim keeps its own)
  std::uint32_t frame_count = 0;    // one more per state it has taken; 0 again after a restart
  std::array<std::uint16_t, 32> pwm_us{};  // outputs 1..16 (or 1..32) [us]; the rest 0
};

// A datagram of `length` bytes whose first bytes are `bytes` (at most
// kArduPilotServoMaxBytes of them are read): the servo packet, or why not.
std::variant<ArduPilotServo, PacketFault> decode_servo(std::span<const std::uint8_t> bytes, std::size_t length);

// What the JSON line carries, in ArduPilot's frames: NED about the world's origin, and the
// flight controller's forward-right-down body frame (F with y and z reversed).
struct ArduPilotState {
  double timestamp_s = 0.0;                                      // simulated time [s]
  Eigen::Vector3d gyro_FRD_rad_s = Eigen::Vector3d::Zero();      // body rates [rad/s]
  Eigen::Vector3d accel_FRD_m_s2 = Eigen::Vector3d::Zero();      // specific force: (0, 0, -g) at rest [m/s^2]
  Eigen::Vector3d p_NED_m = Eigen::Vector3d::Zero();             // north, east, down of W's origin [m]
  Eigen::Vector3d v_NED_m_s = Eigen::Vector3d::Zero();           // [m/s]
  Eigen::Quaterniond q_NED_FRD = Eigen::Quaterniond::Identity();  // FRD to NED
  bool range_valid = false;
  double range_m = 0.0;  // the rangefinder's reading, as rng_1 [m]
};

// The sensors at t in those frames: body rates and specific force from the IMU, position,
// velocity and attitude from the truth (ArduPilot makes its own GPS, barometer and compass
// from them), and the rangefinder when it has a return.
ArduPilotState ardupilot_state(double t_s, const SensorReadings& sensors);

// The JSON line as SIM_JSON.cpp's parser reads it: "\n{...}\n", the keys it looks for, no
// spaces, each number in the shortest form that reads back to the same double.
std::string encode_state(const ArduPilotState& state);

using ArduPilotRcPacket = std::array<std::uint8_t, 2 * kArduPilotRcChannels>;
ArduPilotRcPacket encode_rc(const std::array<std::uint16_t, kArduPilotRcChannels>& channels_us);

// The rotor speeds that outputs 1..4 command: (pwm - pwm_min) / (pwm_max - pwm_min),
// clamped to [0, 1], times the airframe's w_max, on the rotor the table gives it [rad/s].
RotorVector rotor_speeds_from_pwm(const ArduPilotServo& servo, double pwm_min_us, double pwm_max_us,
                                  double w_max_rad_s);

}  // namespace quadsim
