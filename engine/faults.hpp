#pragma once
// Faults (docs/faults.md): data on a timeline (vehicle, start, end, kind, size), each read
// by the model it breaks and by nothing else. The motors and the force model read the
// rotor faults, the sensor models their own; a controller never reads this list, it meets
// a fault through what it measures. A fault acts where it physically happens, upstream of
// everything that would see it on a real vehicle: a stopped rotor reaches the estimator,
// the firmware and the video through the physics; a GPS jump is in what the receiver
// reports, never in the truth.
//
// A fault begins at the first tick at or after `at_s` at which its conditions hold (the
// vehicle at least `min_altitude_m` high, at least `min_distance_m` flown) and is active
// until `end_s`. Rotors are numbered from 1, in the layout's order (docs/conventions.md),
// and checked against the layout's rotor count.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "quadsim/fields/fields.hpp"
#include "quadsim/models/airframe.hpp"
#include "quadsim/models/mixer.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

// --- propulsion: read by the motors and the force model ----------------------------------

// The motor loses its drive (a burnt winding, a lost ESC): its speed heads for zero with
// the motor's spin-down lag, whatever it is commanded.
struct RotorStop {
  std::int64_t rotor = 1;
};
// The propeller keeps 1 - fraction of its thrust and of its drag torque (a chipped or
// lost blade; fraction 1 is a propeller gone): T_i = (1 - fraction) T_s(w_i).
struct RotorThrustLoss {
  std::int64_t rotor = 1;
  double fraction = 0.5;  // [-] in [0, 1]
};
// The ESC holds the speed the rotor had when the fault began, whatever it is commanded.
struct RotorStuck {
  std::int64_t rotor = 1;
};

// --- sensors: read by the sensor models ---------------------------------------------------

// The IMU's gyro and accelerometer hold the last reading before the fault.
struct ImuStuck {
  static constexpr std::string_view sensor = "imu";
};
// A step in the IMU's biases, body frame.
struct ImuBiasStep {
  static constexpr std::string_view sensor = "imu";
  Eigen::Vector3d gyro_B_rad_s = Eigen::Vector3d::Zero();  // [rad/s]
  Eigen::Vector3d accel_B_m_s2 = Eigen::Vector3d::Zero();  // [m/s^2]
};
// A change of the IMU's scale factors: it reads (1 + error) times what it would.
struct ImuScale {
  static constexpr std::string_view sensor = "imu";
  double gyro_error = 0.0;   // [-]
  double accel_error = 0.0;  // [-]
};
// The IMU's full scale falls (a chip set to a smaller range, or driven past it): each
// triad clips to +-range; 0 leaves a triad's own.
struct ImuSaturation {
  static constexpr std::string_view sensor = "imu";
  double gyro_range_rad_s = 0.0;   // [rad/s]
  double accel_range_m_s2 = 0.0;   // [m/s^2]
};
// A vibration the IMU feels (a loose mount, a damaged propeller): A sin(2 pi f t) added
// per axis, t from the fault's start.
struct ImuVibration {
  static constexpr std::string_view sensor = "imu";
  double frequency_hz = 100.0;                                  // f [Hz]
  Eigen::Vector3d accel_amplitude_B_m_s2 = Eigen::Vector3d::Zero();  // [m/s^2]
  Eigen::Vector3d gyro_amplitude_B_rad_s = Eigen::Vector3d::Zero();  // [rad/s]
};
// The barometer repeats its last reading before the fault.
struct BaroStuck {
  static constexpr std::string_view sensor = "barometer";
};
// The barometer's pressure drifts at a rate (a heating sensor, a blocked port), from
// the fault's start.
struct BaroDrift {
  static constexpr std::string_view sensor = "barometer";
  double rate_Pa_s = 0.0;  // [Pa/s]
};
// A magnetic disturbance appears (a current switched on, a structure come near): the
// magnetometer reads field_B_uT more.
struct MagInterference {
  static constexpr std::string_view sensor = "magnetometer";
  Eigen::Vector3d field_B_uT = Eigen::Vector3d::Zero();  // [uT]
};
// The GPS receiver loses its fix: it reports no fix and no satellites.
struct GpsLoss {
  static constexpr std::string_view sensor = "gps";
};
// The GPS receiver's position jumps by offset_W_m (a multipath or a spoofer's step): the
// fixes measured while it is active are offset, the truth is not.
struct GpsJump {
  static constexpr std::string_view sensor = "gps";
  Eigen::Vector3d offset_W_m = Eigen::Vector3d::Zero();  // world frame [m]
};
// The receiver's position walks away at a constant velocity, as a spoofer drags it: the
// fixes are offset by rate (t - t_start), their velocity by rate.
struct GpsDrift {
  static constexpr std::string_view sensor = "gps";
  Eigen::Vector3d rate_W_m_s = Eigen::Vector3d::Zero();  // world frame [m/s]
};
// Fewer satellites and a worse fix: the receiver reports `satellites`, and its noise and
// drift (and the accuracy it reports) grow by accuracy_factor.
struct GpsDegraded {
  static constexpr std::string_view sensor = "gps";
  std::int64_t satellites = 5;
  double accuracy_factor = 3.0;  // [-] >= 1
};
// The rangefinder sees nothing: no return.
struct RangefinderDropout {
  static constexpr std::string_view sensor = "rangefinder";
};
// The rangefinder reads its maximum range whatever is below it.
struct RangefinderStuckMax {
  static constexpr std::string_view sensor = "rangefinder";
};

// --- power: read by the battery model -----------------------------------------------------

// A cell of the pack fails (an internal short): the pack has `cells_lost` fewer cells in
// series and resistance_Ohm more; its cut-off stays the whole pack's.
struct BatteryCellFailure {
  std::int64_t cells_lost = 1;
  double resistance_Ohm = 0.0;  // added to R0 [Ohm]
};
// The pack suddenly loses `fraction` of the charge it holds (a cell disconnected in a
// parallel pack, a swelling cell): the state of charge falls by that share when the
// fault begins.
struct BatteryCapacityLoss {
  double fraction = 0.5;  // [-] in [0, 1]
};

using FaultKind =
    std::variant<RotorStop, RotorThrustLoss, RotorStuck, ImuStuck, ImuBiasStep, ImuScale, ImuSaturation, ImuVibration,
                 BaroStuck, BaroDrift, MagInterference, GpsLoss, GpsJump, GpsDrift, GpsDegraded, RangefinderDropout,
                 RangefinderStuckMax, BatteryCellFailure, BatteryCapacityLoss>;
template <>
struct VariantNames<FaultKind> {
  static constexpr std::string_view tag = "kind";
  static constexpr std::string_view doc = "what breaks (docs/faults.md)";
  static constexpr std::array<std::string_view, 19> names{
      "rotor_stop",         "rotor_thrust_loss",     "rotor_stuck",         "imu_stuck",      "imu_bias_step",
      "imu_scale",          "imu_saturation",        "imu_vibration",       "baro_stuck",     "baro_drift",
      "mag_interference",   "gps_loss",              "gps_jump",            "gps_drift",      "gps_degraded",
      "rangefinder_dropout", "rangefinder_stuck_max", "battery_cell_failure", "battery_capacity_loss"};
};

// The kinds' fields; a kind without fields has no describe().
void describe(Binder& b, RotorStop& f);
void describe(Binder& b, RotorThrustLoss& f);
void describe(Binder& b, RotorStuck& f);
void describe(Binder& b, ImuBiasStep& f);
void describe(Binder& b, ImuScale& f);
void describe(Binder& b, ImuSaturation& f);
void describe(Binder& b, ImuVibration& f);
void describe(Binder& b, BaroDrift& f);
void describe(Binder& b, MagInterference& f);
void describe(Binder& b, GpsJump& f);
void describe(Binder& b, GpsDrift& f);
void describe(Binder& b, GpsDegraded& f);
void describe(Binder& b, BatteryCellFailure& f);
void describe(Binder& b, BatteryCapacityLoss& f);

// When a fault begins and ends.
struct FaultTiming {
  double at_s = 0.0;                     // the earliest start [s]
  std::optional<double> min_altitude_m;  // and not before z_W reaches this [m]
  std::optional<double> min_distance_m;  // and not before the vehicle has flown this far, path length [m]
  double end_s = kInf;                   // active until here; default: the run's end [s]
};
void describe(Binder& b, FaultTiming& t);

struct Fault {
  FaultKind kind = RotorStop{};
  int vehicle = 0;  // index into SimConfig::vehicles
  FaultTiming timing;
};

// A scenario's faults are at most this many (telemetry's bit mask, LogRow::faults_active).
inline constexpr std::size_t kMaxFaults = 64;

// What the fault does, in words for summaries, plots and the video: "rotor 3 stopped",
// "GPS jump (10, 0, 0) m".
std::string fault_label(const FaultKind& kind);

// The sensor a fault breaks (its kind's `sensor`): "imu", "barometer", "magnetometer",
// "gps" or "rangefinder"; none for a fault of the rotors or the battery.
std::optional<std::string_view> fault_sensor(const FaultKind& kind);

// The fault's rotor (1-based), or none for a kind that breaks no rotor.
std::optional<std::int64_t> fault_rotor(const FaultKind& kind);

// Throws ConfigError naming the field below the fault (its vehicle is checked by the
// caller): a rotor outside [1, rotor_count], an end not after the start.
void validate(const Fault& fault, const AirframeParams& airframe);

// What a fault's timeline has done so far.
struct FaultState {
  std::optional<double> began_s;  // when it became active [s]
  std::optional<double> ended_s;  // when it stopped being active [s]
  double held_rad_s = 0.0;        // RotorStuck: the speed held [rad/s]
  bool active() const { return began_s && !ended_s; }
};

// Where a vehicle has been: the path length its fault conditions need.
struct FaultOdometer {
  Eigen::Vector3d last_p_W_m = Eigen::Vector3d::Zero();
  double distance_m = 0.0;  // path length since t = 0 [m]
};

// Starts and ends the faults of `faults` (indices into `all`, one vehicle's) at t_s,
// with the vehicle's state and its rotor speeds now.
void update_faults(std::span<const Fault> all, std::span<const int> faults, double t_s, const RigidBodyState& state,
                   const RotorVector& w_rad_s, FaultOdometer& odometer, std::span<FaultState> states);

// The rotors as the active faults leave them: the speed each motor's ESC heads for (the
// command, zero for a stopped motor, the held speed for a stuck one) and the share of its
// thrust and torque each propeller keeps.
struct RotorFaults {
  RotorVector w_drive_rad_s = RotorVector::Zero();  // [rad/s]
  RotorVector thrust_factor = RotorVector::Ones();  // [-]
};
RotorFaults rotor_faults(std::span<const Fault> all, std::span<const int> faults, std::span<const FaultState> states,
                         const RotorVector& w_cmd_rad_s);

// The sensors as the active faults leave them at one instant.
struct SensorFaults {
  bool imu_stuck = false;
  Eigen::Vector3d gyro_bias_B_rad_s = Eigen::Vector3d::Zero();  // added, with the vibration's [rad/s]
  Eigen::Vector3d accel_bias_B_m_s2 = Eigen::Vector3d::Zero();  // [m/s^2]
  double gyro_scale = 1.0, accel_scale = 1.0;                   // [-]
  double gyro_range_rad_s = 0.0, accel_range_m_s2 = 0.0;        // 0: the chip's own [rad/s], [m/s^2]
  bool baro_stuck = false;
  double baro_offset_Pa = 0.0;                                  // [Pa]
  Eigen::Vector3d mag_offset_B_uT = Eigen::Vector3d::Zero();    // [uT]
  bool gps_lost = false;
  Eigen::Vector3d gps_offset_W_m = Eigen::Vector3d::Zero();      // [m]
  Eigen::Vector3d gps_velocity_offset_W_m_s = Eigen::Vector3d::Zero();  // [m/s]
  std::optional<std::int64_t> gps_satellites;                   // reported instead of the receiver's
  double gps_accuracy_factor = 1.0;                             // [-]
  bool range_lost = false, range_stuck_max = false;
};
// At t_s [s] (the drifts and the vibration run from each fault's start).
SensorFaults sensor_faults(std::span<const Fault> all, std::span<const int> faults, std::span<const FaultState> states,
                           double t_s);

// The battery as its active cell failures leave it: `params` with the failed cells'
// voltage and resistance gone and added (its cut-off kept the whole pack's); none while
// no cell failure is active.
std::optional<BatteryParams> faulted_battery(const BatteryParams& params, std::span<const Fault> all,
                                             std::span<const int> faults, std::span<const FaultState> states);
// The share of its charge the pack keeps from the capacity losses that began at t_s [-].
double charge_kept(std::span<const Fault> all, std::span<const int> faults, std::span<const FaultState> states,
                   double t_s);

// Bit i set while fault i (of `all`) is active, for telemetry.
std::uint64_t active_fault_mask(std::span<const FaultState> states, std::span<const int> faults);

}  // namespace quadsim
