#pragma once
// Sensor models (docs/sensors.md). Each sensor samples at its own rate (which must divide
// the physics rate) and holds its last reading in between. The chip's errors are the pure
// functions of models/sensor_errors.hpp; this file draws their deviates. Noise is seeded,
// reproducible across standard libraries (engine/random.hpp), and, with every other
// error of the chips, off unless SensorsConfig::noise is set.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "quadsim/controllers/interface.hpp"
#include "quadsim/engine/random.hpp"
#include "quadsim/engine/faults.hpp"
#include "quadsim/estimation/ekf.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/models/earth.hpp"
#include "quadsim/models/rigid_body.hpp"
#include "quadsim/models/sensor_errors.hpp"

namespace quadsim {

struct TruthSensorConfig {
  double rate_hz = 1000.0;  // [Hz]
};

// One triad of an IMU (the gyro's or the accelerometer's three axes), in the triad's unit
// u: rad/s for the gyro, m/s^2 for the accelerometer. The file names each field with its
// triad and unit (gyro_noise_density_rad_s_rthz); docs/sensors.md gives the model.
struct ImuTriadParams {
  double noise_density = 0.0;  // white noise [u/sqrt(Hz)]
  double bias_walk = 0.0;      // bias random walk (rate random walk) [u/s/sqrt(Hz)]
  double turn_on_bias = 0.0;   // std per axis of the bias at turn-on [u]
  double scale_error = 0.0;    // std per axis of the scale-factor error [-]
  double misalignment = 0.0;   // std of each cross-axis term [rad]
  double range = 0.0;          // full scale: clips to +-range; 0: none [u]
  double resolution = 0.0;     // one LSB; 0: not quantised [u]
};

// The IMU parts with datasheet values (docs/sensors.md): what `part` starts the other
// keys from. adis16448 is the Kalibr example (noise and walk only, as calibrated).
enum class ImuPart { adis16448, icm42688p, bmi088 };
template <>
struct EnumNames<ImuPart> {
  static constexpr std::array<std::string_view, 3> names{"adis16448", "icm42688p", "bmi088"};
};

// The default part, the ADIS16448: Kalibr's example noise and walk (as calibrated: no
// turn-on errors), and the datasheet's full scales (1000 deg/s, 18 g) and LSBs (0.04 deg/s,
// 0.833 mg).
inline constexpr ImuTriadParams kAdis16448Gyro{1.87e-4, 2.66e-5, 0.0, 0.0, 0.0, 1000.0 * kDegToRad, 0.04 * kDegToRad};
inline constexpr ImuTriadParams kAdis16448Accel{1.86e-3, 4.33e-4, 0.0, 0.0, 0.0, 18.0 * kIsaG0_m_s2, 0.833e-3 * kIsaG0_m_s2};

struct ImuConfig {
  ImuPart part = ImuPart::adis16448;
  double rate_hz = 1000.0;        // [Hz]
  double filter_cutoff_hz = 0.0;  // the chip's first-order anti-alias filter; 0: none [Hz]
  ImuTriadParams gyro = kAdis16448Gyro;    // rad/s
  ImuTriadParams accel = kAdis16448Accel;  // m/s^2
};
// The part's datasheet values, at 1 kHz with no filter.
ImuConfig imu_part(ImuPart part);

// A barometer: ISA pressure at the vehicle's altitude (models/earth.hpp), white noise and a
// first-order Gauss-Markov drift. Defaults: the MS5611 at OSR 4096 (docs/sensors.md).
struct BarometerConfig {
  double rate_hz = 50.0;      // [Hz]
  double noise_Pa = 1.2;      // white noise, std [Pa]
  double drift_Pa = 3.0;      // stationary std of the drift [Pa]
  double drift_time_s = 600.0;  // its correlation time [s]
};

// A magnetometer in B: the site's field (Earth's plus anomalies) through soft iron S and
// hard iron h: m_B = S R_BW B_W + h + noise.
struct MagnetometerConfig {
  double rate_hz = 100.0;   // [Hz]
  double noise_uT = 0.3;    // std per axis [uT]
  Eigen::Vector3d hard_iron_B_uT = Eigen::Vector3d::Zero();  // h [uT]
  std::array<double, 9> soft_iron{1, 0, 0, 0, 1, 0, 0, 0, 1};  // S, row-major [-]
};

// A time window [start_s, end_s) in which a sensor reports nothing.
struct Outage {
  double start_s = 0.0;  // [s]
  double end_s = 0.0;    // [s]
};

// A GPS receiver: the world position through the site's geodetic origin, white noise and
// a Gauss-Markov walk per axis, a latency, and dropouts. Defaults: a u-blox NEO-M8 class
// receiver in open sky (CEP 2.5 m, 0.05 m/s; docs/sensors.md).
struct GpsConfig {
  double rate_hz = 10.0;                  // [Hz]
  double latency_s = 0.1;                 // a fix is reported this long after it was measured [s]
  double horizontal_noise_m = 0.5;        // white, std per horizontal axis [m]
  double vertical_noise_m = 1.0;          // white, std [m]
  double horizontal_drift_m = 2.0;        // Gauss-Markov walk, stationary std per horizontal axis [m]
  double vertical_drift_m = 3.0;          // [m]
  double drift_time_s = 300.0;            // its correlation time [s]
  double velocity_noise_m_s = 0.05;       // white, std per axis [m/s]
  std::int64_t satellites = 12;           // reported with a fix
  std::vector<Outage> dropouts;           // no fix inside these windows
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
  EstimatorConfig estimator;  // the EKF behind MeasurementSource::estimate
  TruthSensorConfig truth;
  ImuConfig imu;
  PoseSensorConfig pose;
  RangefinderConfig rangefinder;
  BarometerConfig barometer;
  MagnetometerConfig magnetometer;
  GpsConfig gps;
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

struct BaroReading {
  double t_s = 0.0;
  double pressure_Pa = 0.0;
  double altitude_m = 0.0;     // above mean sea level, from the pressure and the site's QNH [m]
  double temperature_K = 0.0;  // the ISA temperature at the true altitude [K]
};

struct MagReading {
  double t_s = 0.0;
  Eigen::Vector3d field_B_uT = Eigen::Vector3d::Zero();
};

// MAVLink's GPS_FIX_TYPE: none, or a 3D fix.
enum class GpsFix { none = 0, fix_3d = 3 };

struct GpsReading {
  double t_s = 0.0;  // when the fix was measured (it arrives latency_s later)
  GpsFix fix = GpsFix::none;
  std::int64_t satellites = 0;
  double latitude_deg = 0.0;   // WGS-84 [deg]
  double longitude_deg = 0.0;  // [deg]
  double altitude_m = 0.0;     // [m]
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();    // the same fix in W (ENU at the site's origin) [m]
  Eigen::Vector3d v_W_m_s = Eigen::Vector3d::Zero();  // [m/s]
  double horizontal_accuracy_m = 0.0;  // std per axis of white and drift together [m]
  double vertical_accuracy_m = 0.0;    // [m]
};

struct SensorReadings {
  TruthReading truth;
  ImuReading imu;
  PoseReading pose;
  RangeReading range;
  BaroReading baro;
  MagReading mag;
  GpsReading gps;
};

// The random streams of a vehicle's sensors, each its own (docs/sensors.md).
enum class SensorStream { imu, pose, range, baro, mag, gps, imu_turn_on, estimator_alignment };
std::uint64_t sensor_stream_seed(std::uint64_t seed, int vehicle, SensorStream stream);

// A triad's errors drawn at turn-on, and what its filter holds.
struct TriadState {
  TriadTransfer transfer;                                 // M, range, resolution
  Eigen::Vector3d turn_on_bias = Eigen::Vector3d::Zero();  // [u]
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();          // the random walk's part [u]
  Eigen::Vector3d filtered = Eigen::Vector3d::Zero();      // the anti-alias filter's output [u]
};

// Mutable sensor state: one random stream per sensor of each vehicle (so enabling one
// sensor's noise does not shift another's, and adding a vehicle shifts nobody's), the
// errors drawn at turn-on, the drifts, and the GPS fixes not yet delivered.
struct SensorState {
  // Draws the turn-on errors (from a stream of their own) when config.noise is set.
  SensorState(const SensorsConfig& config, std::uint64_t seed, int vehicle);
  NormalRng imu_rng, pose_rng, range_rng, baro_rng, mag_rng, gps_rng;
  TriadState gyro, accel;
  bool imu_started = false;  // the filters start at the first sample's value
  double baro_drift_Pa = 0.0;
  Eigen::Vector3d gps_drift_W_m = Eigen::Vector3d::Zero();
  std::deque<std::pair<std::int64_t, GpsReading>> gps_pending;  // (tick it is due, fix)
};

// When each sensor samples, in physics ticks, and the IMU's continuous-to-discrete noise
// factors for its sample period T: white noise sigma / sqrt(T), random walk sigma sqrt(T).
// Derived once by make_model, not per sample (a sqrt and a division a tick).
struct SensorPeriods {
  int truth = 1, imu = 1, pose = 1, rangefinder = 1, barometer = 1, magnetometer = 1, gps = 1;  // [ticks]
  std::int64_t gps_latency = 0;             // [ticks]
  double imu_white_per_density_rthz = 1.0;  // 1 / sqrt(T) [1/sqrt(s)]
  double imu_walk_per_density_rts = 1.0;    // sqrt(T) [sqrt(s)]
  double imu_filter_alpha = 1.0;            // models/sensor_errors.hpp low_pass_alpha at T [-]
  GaussMarkov baro_drift;                   // per barometer sample
  GaussMarkov gps_horizontal_drift, gps_vertical_drift;  // per fix
};

// What a sensor sample needs to know about the world at one instant.
struct SensorInput {
  std::int64_t tick = 0;
  double t_s = 0.0;
  const RigidBodyState* state = nullptr;
  Eigen::Vector3d a_W_m_s2 = Eigen::Vector3d::Zero();  // acceleration over the last tick [m/s^2]
  Eigen::Vector3d g_W_m_s2 = Eigen::Vector3d::Zero();  // gravity [m/s^2]
  const SiteParams* site = nullptr;                     // the Earth's field, air and origin
  const SensorFaults* faults = nullptr;                 // the active sensor faults (engine/faults.hpp); none: nominal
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
  truth,     // the truth sensor
  sensors,   // pose sensor for p, v and attitude; gyro for body rates
  estimate,  // the EKF on IMU, GPS, barometer and magnetometer (engine/estimator.hpp)
};

template <>
struct EnumNames<MeasurementSource> {
  static constexpr std::array<std::string_view, 3> names{"truth", "sensors", "estimate"};
};

// The fields, their units and ranges (fields/fields.hpp); every rate must also divide the
// physics rate (make_model checks that).
void describe(Binder& b, TruthSensorConfig& c);
void describe(Binder& b, ImuConfig& c);
void describe(Binder& b, BarometerConfig& c);
void describe(Binder& b, MagnetometerConfig& c);
void describe(Binder& b, Outage& o);
void describe(Binder& b, GpsConfig& c);
void describe(Binder& b, PoseSensorConfig& c);
void describe(Binder& b, RangefinderConfig& c);
void describe(Binder& b, SensorsConfig& c);

FlightMeasurement assemble_measurement(MeasurementSource source, const SensorReadings& readings, double t_s);

}  // namespace quadsim
