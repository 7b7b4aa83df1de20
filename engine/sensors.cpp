#include "quadsim/engine/sensors.hpp"

#include <cmath>
#include <numbers>

namespace quadsim {

namespace {

bool due(std::int64_t tick, int period) { return tick % period == 0; }

// The sample's active sensor faults, or none.
const SensorFaults& faults_of(const SensorInput& in) {
  static const SensorFaults kNone{};
  return in.faults ? *in.faults : kNone;
}

// Rotation exp(theta^) as a quaternion, for a small body-frame rotation vector [rad].
Eigen::Quaterniond rotation_vector_to_quaternion(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

// One triad's chip output for the true value x: M x + turn-on bias + walk + white noise,
// filtered, clipped and quantised. The walk advances first, as in Kalibr's discrete model.
// A fault's bias step adds to the biases (engine/faults.hpp).
Eigen::Vector3d sample_triad(const ImuTriadParams& p, const SensorPeriods& periods, const Eigen::Vector3d& x,
                             const Eigen::Vector3d& fault_bias, bool first, TriadState& t, NormalRng& rng) {
  t.bias += p.bias_walk * periods.imu_walk_per_density_rts * rng.vector3();
  const Eigen::Vector3d sensed = t.transfer.M * x + t.turn_on_bias + t.bias + fault_bias +
                                 p.noise_density * periods.imu_white_per_density_rthz * rng.vector3();
  t.filtered = first ? sensed : Eigen::Vector3d(t.filtered + periods.imu_filter_alpha * (sensed - t.filtered));
  return digitise(t.filtered, t.transfer);
}

// Clipped to +-range per axis; 0: not clipped.
Eigen::Vector3d clipped(const Eigen::Vector3d& x, double range) {
  return range > 0.0 ? Eigen::Vector3d(x.cwiseMax(-range).cwiseMin(range)) : x;
}

void sample_imu(const ImuConfig& c, bool noise, const SensorPeriods& periods, const SensorInput& in, SensorState& st,
                ImuReading& out) {
  const RigidBodyState& s = *in.state;
  out.t_s = in.t_s;
  const SensorFaults& faults = faults_of(in);
  if (faults.imu_stuck) return;  // the chip goes on sampling, its values frozen
  // Specific force: what a proof mass feels, a - g, in the body frame; a scale fault
  // scales what the chip senses.
  const Eigen::Vector3d f_B = faults.accel_scale * (s.q_WB.conjugate() * (in.a_W_m_s2 - in.g_W_m_s2));
  const Eigen::Vector3d w_B = faults.gyro_scale * s.w_B;
  if (!noise) {
    out.gyro_B_rad_s = w_B + faults.gyro_bias_B_rad_s;
    out.accel_B_m_s2 = f_B + faults.accel_bias_B_m_s2;
  } else {
    const bool first = !st.imu_started;
    st.imu_started = true;
    out.gyro_B_rad_s = sample_triad(c.gyro, periods, w_B, faults.gyro_bias_B_rad_s, first, st.gyro, st.imu_rng);
    out.accel_B_m_s2 = sample_triad(c.accel, periods, f_B, faults.accel_bias_B_m_s2, first, st.accel, st.imu_rng);
  }
  out.gyro_B_rad_s = clipped(out.gyro_B_rad_s, faults.gyro_range_rad_s);
  out.accel_B_m_s2 = clipped(out.accel_B_m_s2, faults.accel_range_m_s2);
}

void sample_barometer(const BarometerConfig& c, bool noise, const SensorPeriods& periods, const SensorInput& in,
                      SensorState& st, BaroReading& out) {
  const SiteParams& site = *in.site;
  const double altitude_m = site.altitude_m + in.state->p_W.z();
  out.t_s = in.t_s;
  if (in.faults && in.faults->baro_stuck) return;  // sampling on, its values frozen
  out.temperature_K = kIsaT0_K - kIsaLapse_K_m * altitude_m;
  out.pressure_Pa = isa_pressure_Pa(altitude_m, site.sea_level_pressure_Pa);
  if (noise) {
    st.baro_drift_Pa = step(periods.baro_drift, st.baro_drift_Pa, st.baro_rng());
    out.pressure_Pa += st.baro_drift_Pa + c.noise_Pa * st.baro_rng();
  }
  if (in.faults) out.pressure_Pa += in.faults->baro_offset_Pa;
  out.altitude_m = isa_altitude_m(out.pressure_Pa, site.sea_level_pressure_Pa);
}

void sample_magnetometer(const MagnetometerConfig& c, bool noise, const SensorInput& in, NormalRng& rng,
                         MagReading& out) {
  const RigidBodyState& s = *in.state;
  const Eigen::Vector3d B_B = s.q_WB.conjugate() * magnetic_field_W_uT(*in.site, s.p_W);
  out.t_s = in.t_s;
  out.field_B_uT = B_B;
  if (noise) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> S(c.soft_iron.data());
    out.field_B_uT = S * B_B + c.hard_iron_B_uT + c.noise_uT * rng.vector3();
  }
  if (in.faults) out.field_B_uT += in.faults->mag_offset_B_uT;
}

bool in_outage(const std::vector<Outage>& outages, double t_s) {
  for (const Outage& o : outages) {
    if (t_s >= o.start_s && t_s < o.end_s) return true;
  }
  return false;
}

// A fix measured now: the true position plus drift and white noise, through the site's
// geodetic origin; or, inside a dropout, no fix (the last position held).
GpsReading measure_fix(const GpsConfig& c, bool noise, const SensorPeriods& periods, const SensorInput& in,
                       SensorState& st, const GpsReading& last) {
  GpsReading fix = last;
  fix.t_s = in.t_s;
  if (in_outage(c.dropouts, in.t_s) || (in.faults && in.faults->gps_lost)) {
    fix.fix = GpsFix::none;
    fix.satellites = 0;
    return fix;
  }
  const RigidBodyState& s = *in.state;
  const SensorFaults& faults = faults_of(in);
  const double worse = faults.gps_accuracy_factor;  // a degraded fix's errors and accuracy
  fix.fix = GpsFix::fix_3d;
  fix.satellites = faults.gps_satellites.value_or(c.satellites);
  fix.p_W_m = s.p_W;
  fix.v_W_m_s = s.v_W;
  fix.horizontal_accuracy_m = worse * std::hypot(c.horizontal_noise_m, c.horizontal_drift_m);
  fix.vertical_accuracy_m = worse * std::hypot(c.vertical_noise_m, c.vertical_drift_m);
  if (noise) {
    NormalRng& rng = st.gps_rng;
    Eigen::Vector3d& drift = st.gps_drift_W_m;
    drift.x() = step(periods.gps_horizontal_drift, drift.x(), rng());
    drift.y() = step(periods.gps_horizontal_drift, drift.y(), rng());
    drift.z() = step(periods.gps_vertical_drift, drift.z(), rng());
    const Eigen::Vector3d white(c.horizontal_noise_m * rng(), c.horizontal_noise_m * rng(), c.vertical_noise_m * rng());
    fix.p_W_m += worse * (drift + white);
    fix.v_W_m_s += worse * c.velocity_noise_m_s * rng.vector3();
  }
  // A jump or a spoofer's walk is in what the receiver reports, never in the truth.
  fix.p_W_m += faults.gps_offset_W_m;
  fix.v_W_m_s += faults.gps_velocity_offset_W_m_s;
  const Geodetic g = geodetic_from_enu(fix.p_W_m, site_origin(*in.site));
  fix.latitude_deg = g.latitude_rad * kRadToDeg;
  fix.longitude_deg = g.longitude_rad * kRadToDeg;
  fix.altitude_m = g.height_m;
  return fix;
}

// Measures a fix when one is due, and delivers each fix latency ticks after its measurement.
void sample_gps(const GpsConfig& c, bool noise, const SensorPeriods& periods, const SensorInput& in, SensorState& st,
                GpsReading& out) {
  if (due(in.tick, periods.gps)) {
    const GpsReading& newest = st.gps_pending.empty() ? out : st.gps_pending.back().second;
    st.gps_pending.emplace_back(in.tick + periods.gps_latency, measure_fix(c, noise, periods, in, st, newest));
  }
  while (!st.gps_pending.empty() && st.gps_pending.front().first <= in.tick) {
    out = st.gps_pending.front().second;
    st.gps_pending.pop_front();
  }
}

void sample_pose(const PoseSensorConfig& c, bool noise, const SensorInput& in, NormalRng& rng, PoseReading& out) {
  const RigidBodyState& s = *in.state;
  out.t_s = in.t_s;
  out.p_W_m = s.p_W;
  out.v_W_m_s = s.v_W;
  out.q_WB = s.q_WB;
  if (noise) {
    out.p_W_m += c.position_noise_m * rng.vector3();
    out.v_W_m_s += c.velocity_noise_m_s * rng.vector3();
    out.q_WB = (s.q_WB * rotation_vector_to_quaternion(c.attitude_noise_rad * rng.vector3())).normalized();
  }
  out.eta = euler_from_rotation(out.q_WB.toRotationMatrix());
}

void sample_range(const RangefinderConfig& c, bool noise, const SensorInput& in, const RayCaster& rays, NormalRng& rng,
                  RangeReading& out) {
  const RigidBodyState& s = *in.state;
  const Eigen::Vector3d from_W = s.p_W + s.q_WB * c.p_B_m;
  const Eigen::Vector3d down_W = s.q_WB * Eigen::Vector3d(0.0, 0.0, -c.max_range_m);
  const std::optional<double> hit_m = rays.cast_ray_m(from_W, from_W + down_W);
  out.t_s = in.t_s;
  out.valid = hit_m.has_value();
  out.range_m = hit_m.value_or(0.0);
  if (noise && out.valid) out.range_m += c.noise_m * rng();
  if (!in.faults) return;
  if (in.faults->range_stuck_max) out = {in.t_s, true, c.max_range_m};
  if (in.faults->range_lost) out = {in.t_s, false, 0.0};
}

}  // namespace

namespace {

// The triad's scale, misalignment and bias at turn-on, drawn in that order.
TriadState turn_on(const ImuTriadParams& p, NormalRng& rng) {
  TriadState t;
  const Eigen::Vector3d scale = p.scale_error * rng.vector3();
  Eigen::Matrix<double, 6, 1> misalignment;
  for (double& a : misalignment) a = p.misalignment * rng();
  t.transfer = {scale_misalignment(scale, misalignment), p.range, p.resolution};
  t.turn_on_bias = p.turn_on_bias * rng.vector3();
  return t;
}

}  // namespace

// The streams of the seed: 3 v, 3 v + 1 and 3 v + 2 for the first three sensors (vehicle
// 0 keeps the streams it had alone), and 2^32 + 8 v + k for those added later, so that no
// sensor's noise moved when another was added.
std::uint64_t sensor_stream_seed(std::uint64_t seed, int vehicle, SensorStream stream) {
  const auto v = static_cast<std::uint64_t>(vehicle);
  const auto k = static_cast<std::uint64_t>(stream);
  return k < 3 ? splitmix64(seed, 3 * v + k) : splitmix64(seed, (std::uint64_t{1} << 32) + 8 * v + (k - 3));
}

SensorState::SensorState(const SensorsConfig& config, std::uint64_t seed, int vehicle)
    : imu_rng(sensor_stream_seed(seed, vehicle, SensorStream::imu)),
      pose_rng(sensor_stream_seed(seed, vehicle, SensorStream::pose)),
      range_rng(sensor_stream_seed(seed, vehicle, SensorStream::range)),
      baro_rng(sensor_stream_seed(seed, vehicle, SensorStream::baro)),
      mag_rng(sensor_stream_seed(seed, vehicle, SensorStream::mag)),
      gps_rng(sensor_stream_seed(seed, vehicle, SensorStream::gps)) {
  if (!config.noise) return;
  NormalRng turn_on_rng(sensor_stream_seed(seed, vehicle, SensorStream::imu_turn_on));
  gyro = turn_on(config.imu.gyro, turn_on_rng);
  accel = turn_on(config.imu.accel, turn_on_rng);
}

void sample_sensors(const SensorsConfig& config, const SensorPeriods& periods, const SensorInput& in,
                    const RayCaster& rays, SensorState& state, SensorReadings& out) {
  if (due(in.tick, periods.truth)) {
    out.truth.t_s = in.t_s;
    out.truth.state = *in.state;
  }
  if (due(in.tick, periods.imu)) sample_imu(config.imu, config.noise, periods, in, state, out.imu);
  if (due(in.tick, periods.pose)) sample_pose(config.pose, config.noise, in, state.pose_rng, out.pose);
  if (due(in.tick, periods.rangefinder)) {
    sample_range(config.rangefinder, config.noise, in, rays, state.range_rng, out.range);
  }
  if (due(in.tick, periods.barometer)) sample_barometer(config.barometer, config.noise, periods, in, state, out.baro);
  if (due(in.tick, periods.magnetometer)) {
    sample_magnetometer(config.magnetometer, config.noise, in, state.mag_rng, out.mag);
  }
  sample_gps(config.gps, config.noise, periods, in, state, out.gps);
}

FlightMeasurement assemble_measurement(MeasurementSource source, const SensorReadings& r, double t_s) {
  FlightMeasurement m;
  m.t_s = t_s;
  if (source == MeasurementSource::truth) {
    m.p_W = r.truth.state.p_W;
    m.v_W = r.truth.state.v_W;
    m.eta = euler_from_rotation(r.truth.state.q_WB.toRotationMatrix());
    m.w_B = r.truth.state.w_B;
  } else {
    m.p_W = r.pose.p_W_m;
    m.v_W = r.pose.v_W_m_s;
    m.eta = r.pose.eta;
    m.w_B = r.imu.gyro_B_rad_s;
  }
  return m;
}

namespace {

constexpr FieldInfo rate_info(std::string_view doc) { return {"rate_hz", "Hz", kPositive, doc}; }

}  // namespace

void describe(Binder& b, TruthSensorConfig& c) { b(c.rate_hz, rate_info("divides the physics rate")); }

namespace {

constexpr double kDps = kDegToRad;   // one degree per second [rad/s]
constexpr double kG = kIsaG0_m_s2;   // one standard g [m/s^2]

// The triad's fields, each key its triad's prefix, its meaning and the triad's unit.
template <std::size_t N>
struct TriadKeys {
  std::array<std::string_view, N> keys;
  std::array<std::string_view, N> units;
};

void describe_triad(Binder& b, ImuTriadParams& p, const TriadKeys<7>& k) {
  b(p.noise_density, {k.keys[0], k.units[0], kNonNegative, "white noise"});
  b(p.bias_walk, {k.keys[1], k.units[1], kNonNegative, "bias random walk"});
  b(p.turn_on_bias, {k.keys[2], k.units[2], kNonNegative, "std per axis of the bias at turn-on"});
  b(p.scale_error, {k.keys[3], k.units[3], {0.0, 0.1}, "std per axis of the scale-factor error"});
  b(p.misalignment, {k.keys[4], k.units[4], {0.0, 0.1}, "std of each cross-axis term"});
  b(p.range, {k.keys[5], k.units[5], kNonNegative, "full scale, clips to +-range; 0: none"});
  b(p.resolution, {k.keys[6], k.units[6], kNonNegative, "one LSB; 0: not quantised"});
}

constexpr TriadKeys<7> kGyroKeys{{"gyro_noise_density_rad_s_rthz", "gyro_bias_walk_rad_s2_rthz", "gyro_turn_on_bias_rad_s",
                                  "gyro_scale_error", "gyro_misalignment_rad", "gyro_range_rad_s", "gyro_resolution_rad_s"},
                                 {"rad/s/sqrt(Hz)", "rad/s^2/sqrt(Hz)", "rad/s", "-", "rad", "rad/s", "rad/s"}};
constexpr TriadKeys<7> kAccelKeys{
    {"accel_noise_density_m_s2_rthz", "accel_bias_walk_m_s3_rthz", "accel_turn_on_bias_m_s2", "accel_scale_error",
     "accel_misalignment_rad", "accel_range_m_s2", "accel_resolution_m_s2"},
    {"m/s^2/sqrt(Hz)", "m/s^3/sqrt(Hz)", "m/s^2", "-", "rad", "m/s^2", "m/s^2"}};

}  // namespace

// docs/sensors.md gives each number's source. Datasheet limits (a "max" or a "+-"
// tolerance) are taken as 3 sigma. No datasheet gives a bias random walk: each part has
// the Kalibr example's, to be replaced by an Allan analysis of one's own chip.
ImuConfig imu_part(ImuPart part) {
  ImuConfig c;
  c.part = part;
  switch (part) {
    case ImuPart::adis16448:  // the defaults (engine/sensors.hpp)
      break;
    case ImuPart::icm42688p:  // TDK InvenSense DS-000347
      c.gyro = {2.8e-3 * kDps, kAdis16448Gyro.bias_walk, 0.5 * kDps / 3.0, 0.005 / 3.0, 0.0125 / 3.0, 2000.0 * kDps, kDps / 16.4};
      c.accel = {70e-6 * kG, kAdis16448Accel.bias_walk, 20e-3 * kG / 3.0, 0.005 / 3.0, 0.01 / 3.0, 16.0 * kG, kG / 2048.0};
      break;
    case ImuPart::bmi088:  // Bosch Sensortec BST-BMI088-DS001
      c.gyro = {0.014 * kDps, kAdis16448Gyro.bias_walk, 1.0 * kDps / 3.0, 0.01 / 3.0, 0.01 / 3.0, 2000.0 * kDps, kDps / 16.384};
      c.accel = {175e-6 * kG, kAdis16448Accel.bias_walk, 20e-3 * kG / 3.0, 0.01 / 3.0, 0.01 / 3.0, 24.0 * kG, 24.0 * kG / 32768.0};
      break;
  }
  return c;
}

void describe(Binder& b, ImuConfig& c) {
  b.add({"part", "-", kAny, "the chip the other keys start from: adis16448, icm42688p, bmi088 (docs/sensors.md)"},
        ChoiceRef{EnumNames<ImuPart>::names, [&c] { return std::optional(static_cast<std::size_t>(c.part)); },
                  [&c](std::optional<std::size_t> i) { c = imu_part(static_cast<ImuPart>(*i)); }, true});
  b(c.rate_hz, rate_info("divides the physics rate"));
  b(c.filter_cutoff_hz, {"filter_cutoff_hz", "Hz", kNonNegative, "first-order anti-alias filter; 0: none"});
  describe_triad(b, c.gyro, kGyroKeys);
  describe_triad(b, c.accel, kAccelKeys);
}

void describe(Binder& b, BarometerConfig& c) {
  b(c.rate_hz, rate_info("ISA pressure at the vehicle's altitude"));
  b(c.noise_Pa, {"noise_Pa", "Pa", kNonNegative, "white noise, std"});
  b(c.drift_Pa, {"drift_Pa", "Pa", kNonNegative, "Gauss-Markov drift, stationary std"});
  b(c.drift_time_s, {"drift_time_s", "s", kPositive, "the drift's correlation time"});
}

void describe(Binder& b, MagnetometerConfig& c) {
  b(c.rate_hz, rate_info("the site's field in B"));
  b(c.noise_uT, {"noise_uT", "uT", kNonNegative, "std per axis"});
  b(c.hard_iron_B_uT, {"hard_iron_B_uT", "uT", kAny, "offset h, body frame"});
  b(c.soft_iron, {"soft_iron", "-", kAny, "S, row-major: m_B = S R_BW B_W + h"});
}

void describe(Binder& b, Outage& o) {
  b(o.start_s, {"start_s", "s", kNonNegative, "first instant without a fix"});
  b(o.end_s, {"end_s", "s", kNonNegative, "the fixes return here"});
}

void describe(Binder& b, GpsConfig& c) {
  b(c.rate_hz, rate_info("fixes through the site's WGS-84 origin"));
  b(c.latency_s, {"latency_s", "s", {0.0, 1.0}, "a fix arrives this long after it was measured"});
  b(c.horizontal_noise_m, {"horizontal_noise_m", "m", kNonNegative, "white, std per horizontal axis"});
  b(c.vertical_noise_m, {"vertical_noise_m", "m", kNonNegative, "white, std"});
  b(c.horizontal_drift_m, {"horizontal_drift_m", "m", kNonNegative, "Gauss-Markov walk, stationary std per axis"});
  b(c.vertical_drift_m, {"vertical_drift_m", "m", kNonNegative, "Gauss-Markov walk, stationary std"});
  b(c.drift_time_s, {"drift_time_s", "s", kPositive, "the walks' correlation time"});
  b(c.velocity_noise_m_s, {"velocity_noise_m_s", "m/s", kNonNegative, "white, std per axis"});
  b(c.satellites, {"satellites", "-", {4.0, 64.0}, "reported with each fix"});
  b(c.dropouts, {"dropouts", "", kAny, "windows [start_s, end_s) without a fix"});
}

void describe(Binder& b, PoseSensorConfig& c) {
  b(c.rate_hz, rate_info("mocap-like pose and velocity"));
  b(c.position_noise_m, {"position_noise_m", "m", kNonNegative, "std per axis"});
  b(c.velocity_noise_m_s, {"velocity_noise_m_s", "m/s", kNonNegative, "std per axis"});
  b(c.attitude_noise_rad, {"attitude_noise_rad", "rad", kNonNegative, "std per axis of a body-frame rotation vector"});
}

void describe(Binder& b, RangefinderConfig& c) {
  b(c.rate_hz, rate_info("points along -z_B"));
  b(c.p_B_m, {"p_B_m", "m", kAny, "mounting point, body frame"});
  b(c.max_range_m, {"max_range_m", "m", kPositive, "beyond this it reads no return"});
  b(c.noise_m, {"noise_m", "m", kNonNegative, "std of the range"});
}

void describe(Binder& b, SensorsConfig& c) {
  b(c.noise, {"noise", "-", kAny, "false: exact readings (no noise, bias, range or LSB), no random numbers drawn"});
  b(c.truth, {"truth"});
  b(c.imu, {"imu", "", kAny, "gyro and accelerometer; default part adis16448"});
  b(c.pose, {"pose"});
  b(c.rangefinder, {"rangefinder"});
  b(c.barometer, {"barometer", "", kAny, "default: an MS5611"});
  b(c.magnetometer, {"magnetometer"});
  b(c.gps, {"gps", "", kAny, "default: a u-blox NEO-M8 class receiver"});
  b(c.estimator, {"estimator", "", kAny, "the EKF behind `measurement: estimate` (docs/estimation.md)"});
}

}  // namespace quadsim
