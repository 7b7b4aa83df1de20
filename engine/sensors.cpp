#include "engine/sensors.hpp"

#include <array>
#include <cmath>

namespace quadsim {

double NormalRng::uniform_open0() {
  // 53 random mantissa bits, shifted by one so that log() never sees 0.
  constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>((engine_() >> 11) + 1) * kTwoPowMinus53;
}

namespace {

// The ziggurat: kLayers layers of equal area kLayerArea under f(x) = exp(-x^2 / 2) (the
// unnormalised density), x = 0 to the right. Layer i > 0 is the rectangle of half-width
// x[i] between heights f(x[i]) and f(x[i + 1]); the base layer 0 is the rectangle of
// half-width x[0] = kLayerArea / f(kTailStart) under f(kTailStart), plus the tail beyond
// x[1] = kTailStart. The constants are Marsaglia and Tsang's for 256 layers.
constexpr int kLayers = 256;
constexpr double kTailStart = 3.6541528853610088;
constexpr double kLayerArea = 0.00492867323399;

struct Ziggurat {
  std::array<double, kLayers + 1> x;  // layer half-widths, decreasing to x[kLayers] = 0
  std::array<double, kLayers + 1> f;  // f(x[i]), increasing to f[kLayers] = 1
};

double density(double x) { return std::exp(-0.5 * x * x); }

const Ziggurat& ziggurat() {
  static const Ziggurat z = [] {
    Ziggurat t;
    t.x[0] = kLayerArea / density(kTailStart);
    t.x[1] = kTailStart;
    // Layer i has area x[i] (f(x[i + 1]) - f(x[i])) = kLayerArea.
    for (int i = 1; i + 1 < kLayers; ++i) {
      t.x[i + 1] = std::sqrt(-2.0 * std::log(kLayerArea / t.x[i] + density(t.x[i])));
    }
    t.x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) t.f[i] = density(t.x[i]);
    return t;
  }();
  return z;
}

}  // namespace

double NormalRng::operator()() {
  constexpr double kTwoPowMinus53 = 1.0 / 9007199254740992.0;
  const Ziggurat& z = ziggurat();
  for (;;) {
    const std::uint64_t bits = engine_();
    const auto i = static_cast<std::size_t>(bits & (kLayers - 1));  // low 8 bits: the layer
    // Top 53 bits: u in [-1, 1). Through int64, which converts in one instruction.
    const double u = 2.0 * static_cast<double>(static_cast<std::int64_t>(bits >> 11)) * kTwoPowMinus53 - 1.0;
    const double x = u * z.x[i];
    if (std::abs(x) < z.x[i + 1]) return x;  // inside the curve for sure (the common case)
    if (i == 0) return tail(kTailStart, u < 0.0);
    // In the wedge between the layer's rectangle and the curve: accept under the curve.
    if (z.f[i + 1] + (z.f[i] - z.f[i + 1]) * uniform_open0() < density(x)) return x;
  }
}

double NormalRng::tail(double tail_start, bool negative) {
  // Marsaglia (1964): |x| = tail_start + e1, e1 exponential of rate tail_start, accepted
  // with probability exp(-e1^2 / 2), that is when an exponential e2 exceeds e1^2 / 2.
  double e1 = 0.0, e2 = 0.0;
  do {
    e1 = -std::log(uniform_open0()) / tail_start;
    e2 = -std::log(uniform_open0());
  } while (2.0 * e2 < e1 * e1);
  return negative ? -(tail_start + e1) : tail_start + e1;
}

namespace {

// SplitMix64 finaliser: decorrelates the per-sensor seeds derived from one seed.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

bool due(std::int64_t tick, int period) { return tick % period == 0; }

// Rotation exp(theta^) as a quaternion, for a small body-frame rotation vector [rad].
Eigen::Quaterniond rotation_vector_to_quaternion(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

void sample_imu(const ImuConfig& c, bool noise, double period_s, const SensorInput& in, SensorState& st,
                ImuReading& out) {
  const RigidBodyState& s = *in.state;
  out.t_s = in.t_s;
  out.gyro_B_rad_s = s.w_B;
  // Specific force: what a proof mass feels, a - g, in the body frame.
  out.accel_B_m_s2 = s.q_WB.conjugate() * (in.a_W_m_s2 - in.g_W_m_s2);
  if (!noise) return;
  // Continuous densities to discrete std: white noise sigma / sqrt(T), random walk sigma sqrt(T).
  const double white = 1.0 / std::sqrt(period_s);
  const double walk = std::sqrt(period_s);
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

SensorState::SensorState(std::uint64_t seed)
    : imu_rng(mix_seed(seed, 0)), pose_rng(mix_seed(seed, 1)), range_rng(mix_seed(seed, 2)) {}

void sample_sensors(const SensorsConfig& config, const SensorPeriods& periods, double dt_s, const SensorInput& in,
                    const RayCaster& rays, SensorState& state, SensorReadings& out) {
  if (due(in.tick, periods.truth)) {
    out.truth.t_s = in.t_s;
    out.truth.state = *in.state;
    out.truth.eta = euler_from_rotation(in.state->q_WB.toRotationMatrix());
  }
  if (due(in.tick, periods.imu)) sample_imu(config.imu, config.noise, periods.imu * dt_s, in, state, out.imu);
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
    m.eta = r.truth.eta;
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
