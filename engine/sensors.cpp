#include "quadsim/engine/sensors.hpp"

namespace quadsim {

namespace {

bool due(std::int64_t tick, int period) { return tick % period == 0; }

// Rotation exp(theta^) as a quaternion, for a small body-frame rotation vector [rad].
Eigen::Quaterniond rotation_vector_to_quaternion(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

void sample_imu(const ImuConfig& c, bool noise, const SensorPeriods& periods, const SensorInput& in, SensorState& st,
                ImuReading& out) {
  const RigidBodyState& s = *in.state;
  out.t_s = in.t_s;
  out.gyro_B_rad_s = s.w_B;
  // Specific force: what a proof mass feels, a - g, in the body frame.
  out.accel_B_m_s2 = s.q_WB.conjugate() * (in.a_W_m_s2 - in.g_W_m_s2);
  if (!noise) return;
  const double white = periods.imu_white_per_density_rthz;
  const double walk = periods.imu_walk_per_density_rts;
  st.gyro_bias_B_rad_s += c.gyro_bias_walk_rad_s2_rthz * walk * st.imu_rng.vector3();
  st.accel_bias_B_m_s2 += c.accel_bias_walk_m_s3_rthz * walk * st.imu_rng.vector3();
  out.gyro_B_rad_s += st.gyro_bias_B_rad_s + c.gyro_noise_density_rad_s_rthz * white * st.imu_rng.vector3();
  out.accel_B_m_s2 += st.accel_bias_B_m_s2 + c.accel_noise_density_m_s2_rthz * white * st.imu_rng.vector3();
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
}

}  // namespace

// Streams 3 v, 3 v + 1 and 3 v + 2 of the seed: vehicle 0 keeps the streams it had alone.
SensorState::SensorState(std::uint64_t seed, int vehicle)
    : imu_rng(splitmix64(seed, 3 * static_cast<std::uint64_t>(vehicle))),
      pose_rng(splitmix64(seed, 3 * static_cast<std::uint64_t>(vehicle) + 1)),
      range_rng(splitmix64(seed, 3 * static_cast<std::uint64_t>(vehicle) + 2)) {}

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

void describe(Binder& b, ImuConfig& c) {
  b(c.rate_hz, rate_info("divides the physics rate"));
  b(c.gyro_noise_density_rad_s_rthz, {"gyro_noise_density_rad_s_rthz", "rad/s/sqrt(Hz)", kNonNegative, "white noise"});
  b(c.gyro_bias_walk_rad_s2_rthz, {"gyro_bias_walk_rad_s2_rthz", "rad/s^2/sqrt(Hz)", kNonNegative, "bias random walk"});
  b(c.accel_noise_density_m_s2_rthz, {"accel_noise_density_m_s2_rthz", "m/s^2/sqrt(Hz)", kNonNegative, "white noise"});
  b(c.accel_bias_walk_m_s3_rthz, {"accel_bias_walk_m_s3_rthz", "m/s^3/sqrt(Hz)", kNonNegative, "bias random walk"});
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
  b(c.noise, {"noise", "-", kAny, "false: exact readings, no random numbers drawn"});
  b(c.truth, {"truth"});
  b(c.imu, {"imu", "", kAny, "defaults: the Kalibr ADIS16448 example"});
  b(c.pose, {"pose"});
  b(c.rangefinder, {"rangefinder"});
}

}  // namespace quadsim
