#pragma once
// PX4's simulator interface (src/modules/simulation/simulator_mavlink, SimulatorMavlink.cpp),
// as its Gazebo bridges speak it (docs/sitl.md): MAVLink 2 over TCP, PX4 the client
// connecting to the simulator's port 4560 (+ instance).
//   quadsim -> firmware  HIL_SENSOR: the IMU at t (its time_usec is PX4's lockstep clock),
//                        the magnetometer and barometer when they have a new sample;
//                        HIL_GPS at the GPS's rate; HIL_STATE_QUATERNION, the truth;
//                        RC_CHANNELS, the sticks; HEARTBEAT once a second.
//   firmware -> quadsim  HIL_ACTUATOR_CONTROLS: outputs 1..16 in [0, 1] (motors) after its
//                        control loops have run on that sample; HEARTBEAT; COMMAND_LONG.
// Every field's unit and frame (north-east-down, forward-right-down) is converted here, once.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "quadsim/engine/sensors.hpp"
#include "quadsim/models/earth.hpp"
#include "quadsim/models/mixer.hpp"

namespace quadsim {

// The default airframe's rotors in PX4's control allocator (CA_ROTOR0..3, docs/sitl.md's
// parameters): PX4's motor k is quadsim's rotor k, at the same place; PX4's body frame is
// B with y and z reversed (forward-right-down), so the nose is rotor 1's arm.
inline constexpr std::array<int, 4> kPx4MotorRotor{1, 2, 3, 4};

// HIL_SENSOR's fields_updated bits (SimulatorMavlink.hpp, SensorSource).
inline constexpr std::uint32_t kPx4Accel = 0b111, kPx4Gyro = 0b111000, kPx4Mag = 0b111000000,
                               kPx4Baro = 0b1101000000000;

struct HilSensor {
  std::uint64_t time_usec = 0;
  Eigen::Vector3f accel_FRD_m_s2 = Eigen::Vector3f::Zero();  // specific force: (0, 0, -g) at rest
  Eigen::Vector3f gyro_FRD_rad_s = Eigen::Vector3f::Zero();
  Eigen::Vector3f mag_FRD_gauss = Eigen::Vector3f::Zero();
  float abs_pressure_hPa = 0.0F;
  float diff_pressure_hPa = 0.0F;
  float pressure_alt_m = 0.0F;
  float temperature_degC = 0.0F;
  std::uint32_t fields_updated = 0;
  std::uint8_t id = 0;  // the IMU's instance: 0 drives PX4's lockstep
};

struct HilGps {
  std::uint64_t time_usec = 0;
  std::int32_t lat_degE7 = 0, lon_degE7 = 0;
  std::int32_t alt_mm = 0;                 // above mean sea level
  std::uint16_t eph_cm = 0, epv_cm = 0;    // accuracy (HDOP, VDOP as PX4 reads them: cm)
  std::uint16_t vel_cm_s = 0;              // ground speed
  std::int16_t vn_cm_s = 0, ve_cm_s = 0, vd_cm_s = 0;
  std::uint16_t cog_cdeg = 65535;          // course over ground; 65535 unknown
  std::uint8_t fix_type = 0;               // GPS_FIX_TYPE: 0 none, 3 3D
  std::uint8_t satellites_visible = 0;
  std::uint8_t id = 0;
  std::uint16_t yaw_cdeg = 0;              // 0: no yaw from the GPS
};

struct HilStateQuaternion {
  std::uint64_t time_usec = 0;
  Eigen::Vector4f q_NED_FRD_wxyz = Eigen::Vector4f(1, 0, 0, 0);
  Eigen::Vector3f w_FRD_rad_s = Eigen::Vector3f::Zero();
  std::int32_t lat_degE7 = 0, lon_degE7 = 0, alt_mm = 0;
  Eigen::Matrix<std::int16_t, 3, 1> v_NED_cm_s = Eigen::Matrix<std::int16_t, 3, 1>::Zero();
  std::uint16_t ind_airspeed_cm_s = 0, true_airspeed_cm_s = 0;
  Eigen::Matrix<std::int16_t, 3, 1> accel_FRD_mG = Eigen::Matrix<std::int16_t, 3, 1>::Zero();  // [1e-3 g]
};

struct RcChannels {
  std::uint32_t time_boot_ms = 0;
  std::array<std::uint16_t, 18> channels_us{};  // 0: unused (UINT16_MAX: invalid)
  std::uint8_t chancount = 0;
  std::uint8_t rssi = 255;  // 255: unknown
};

struct HilActuatorControls {
  std::uint64_t time_usec = 0;      // PX4's clock when its loops produced them
  std::array<float, 16> controls{};  // outputs 1..16; motors in [0, 1], 0 disarmed
  std::uint8_t mode = 0;             // MAV_MODE_FLAG: 128 armed
  std::uint64_t flags = 0;           // 1: PX4 runs in lockstep
};

// Each message's payload in wire order (full length; encode_frame cuts the zeros).
std::vector<std::uint8_t> payload(const HilSensor& m);
std::vector<std::uint8_t> payload(const HilGps& m);
std::vector<std::uint8_t> payload(const HilStateQuaternion& m);
std::vector<std::uint8_t> payload(const RcChannels& m);
std::vector<std::uint8_t> heartbeat_payload();  // a MAV_TYPE_GENERIC simulator, MAV_AUTOPILOT_INVALID
// nullopt: a NaN or an infinity among the outputs (never trusted), or fewer than the
// message's 81 bytes.
std::optional<HilActuatorControls> decode_hil_actuator_controls(const std::vector<std::uint8_t>& payload);

// The sensors at t in PX4's units and frames: the IMU (always), the magnetometer and the
// barometer (flagged in fields_updated when `fresh_mag`, `fresh_baro`), the GPS, the truth.
HilSensor px4_hil_sensor(double t_s, const SensorReadings& sensors, bool fresh_mag, bool fresh_baro);
HilGps px4_hil_gps(double t_s, const GpsReading& gps);
// The truth, its position through W's geodetic origin.
HilStateQuaternion px4_hil_state(double t_s, const SensorReadings& sensors, const Geodetic& origin);
std::uint64_t px4_time_usec(double t_s);  // PX4's microseconds of simulated time

// The rotor speeds that outputs 1..4 command: each clamped to [0, 1], times w_max, on the
// rotor the table gives it [rad/s].
RotorVector rotor_speeds_from_controls(const HilActuatorControls& m, double w_max_rad_s);

}  // namespace quadsim
