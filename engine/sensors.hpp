#pragma once
// Sensor models. Each sensor samples at its own rate (which must divide the physics
// rate) and holds its last reading in between. Noise is seeded, reproducible across
// standard libraries (engine/random.hpp), and off unless SensorsConfig::noise is set.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/engine/random.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/models/rigid_body.hpp"

namespace quadsim {

struct TruthSensorConfig {
  double rate_hz = 1000.0;  // [Hz]
};

// Defaults are the Kalibr example values for an ADIS16448 IMU.
struct ImuConfig {
  double rate_hz = 1000.0;                         // [Hz]
  double gyro_noise_density_rad_s_rthz = 1.87e-4;  // white noise [rad/s/sqrt(Hz)]
  double gyro_bias_walk_rad_s2_rthz = 2.66e-5;     // bias random walk [rad/s^2/sqrt(Hz)]
  double accel_noise_density_m_s2_rthz = 1.86e-3;  // white noise [m/s^2/sqrt(Hz)]
  double accel_bias_walk_m_s3_rthz = 4.33e-4;      // bias random walk [m/s^3/sqrt(Hz)]
};

// Motion-capture-like pose and velocity: white noise per sample.
struct PoseSensorConfig {
  double rate_hz = 100.0;            // [Hz]
  double position_noise_m = 1e-3;    // std per axis [m]
  double velocity_noise_m_s = 5e-3;  // std per axis [m/s]
  double attitude_noise_rad = 2e-3;  // std per axis of a body-frame rotation vector [rad]
};

// Points along -z_B from p_B_m; sees the ground, every obstacle and the other vehicles.
struct RangefinderConfig {
  double rate_hz = 50.0;                            // [Hz]
  Eigen::Vector3d p_B_m = Eigen::Vector3d::Zero();  // mounting point in the body frame [m]
  double max_range_m = 20.0;                        // beyond this it reads "no return" [m]
  double noise_m = 5e-3;                            // std of the range [m]
};

struct SensorsConfig {
  bool noise = false;  // false: every sensor reads exact values and draws no random numbers
  TruthSensorConfig truth;
  ImuConfig imu;
  PoseSensorConfig pose;
  RangefinderConfig rangefinder;
};

// The state as the physics has it. No Euler angles: at 1 kHz their atan2s cost more than
// the rest of the sensor, and only a controller that reads truth needs them, at its own
// rate (assemble_measurement).
struct TruthReading {
  double t_s = 0.0;
  RigidBodyState state;
};

struct ImuReading {
  double t_s = 0.0;
  Eigen::Vector3d gyro_B_rad_s = Eigen::Vector3d::Zero();  // w_B + bias + noise
  Eigen::Vector3d accel_B_m_s2 = Eigen::Vector3d::Zero();  // specific force R_BW (a_W - g_W) + bias + noise
};

struct PoseReading {
  double t_s = 0.0;
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W_m_s = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  EulerAngles eta = EulerAngles::Zero();
};

struct RangeReading {
  double t_s = 0.0;
  bool valid = false;  // false: nothing within max_range_m (or a backend without a world)
  double range_m = 0.0;
};

struct SensorReadings {
  TruthReading truth;
  ImuReading imu;
  PoseReading pose;
  RangeReading range;
};

// Mutable sensor state: one random stream per sensor of each vehicle (so enabling one
// sensor's noise does not shift another's, and adding a vehicle shifts nobody's), and the
// IMU biases.
struct SensorState {
  SensorState(std::uint64_t seed, int vehicle);
  NormalRng imu_rng, pose_rng, range_rng;
  Eigen::Vector3d gyro_bias_B_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_B_m_s2 = Eigen::Vector3d::Zero();
};

// When each sensor samples, in physics ticks, and the IMU's continuous-to-discrete noise
// factors for its sample period T: white noise sigma / sqrt(T), random walk sigma sqrt(T).
// Derived once by make_model, not per sample (a sqrt and a division a tick).
struct SensorPeriods {
  int truth = 1, imu = 1, pose = 1, rangefinder = 1;  // [ticks]
  double imu_white_per_density_rthz = 1.0;            // 1 / sqrt(T) [1/sqrt(s)]
  double imu_walk_per_density_rts = 1.0;              // sqrt(T) [sqrt(s)]
};

// What a sensor sample needs to know about the world at one instant.
struct SensorInput {
  std::int64_t tick = 0;
  double t_s = 0.0;
  const RigidBodyState* state = nullptr;
  Eigen::Vector3d a_W_m_s2 = Eigen::Vector3d::Zero();  // acceleration over the last tick [m/s^2]
  Eigen::Vector3d g_W_m_s2 = Eigen::Vector3d::Zero();  // gravity [m/s^2]
};

// Distance [m] from from_W to the first surface on the segment to to_W, if any: the
// ground, an obstacle or another vehicle, never the sensing vehicle itself.
class RayCaster {
 public:
  virtual ~RayCaster() = default;
  virtual std::optional<double> cast_ray_m(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) const = 0;
};

// Updates each sensor whose period divides in.tick; the others keep their readings.
void sample_sensors(const SensorsConfig& config, const SensorPeriods& periods, const SensorInput& in,
                    const RayCaster& rays, SensorState& state, SensorReadings& out);

// Which readings the controller sees.
enum class MeasurementSource {
  truth,    // the truth sensor
  sensors,  // pose sensor for p, v and attitude; gyro for body rates
};

template <>
struct EnumNames<MeasurementSource> {
  static constexpr std::array<std::string_view, 2> names{"truth", "sensors"};
};

// The fields, their units and ranges (fields/fields.hpp); every rate must also divide the
// physics rate (make_model checks that).
void describe(Binder& b, TruthSensorConfig& c);
void describe(Binder& b, ImuConfig& c);
void describe(Binder& b, PoseSensorConfig& c);
void describe(Binder& b, RangefinderConfig& c);
void describe(Binder& b, SensorsConfig& c);

FlightMeasurement assemble_measurement(MeasurementSource source, const SensorReadings& readings, double t_s);

}  // namespace quadsim
