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

}  // namespace quadsim
