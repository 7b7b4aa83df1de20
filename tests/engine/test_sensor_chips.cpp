// The sensor chips against their statistics and closed forms (docs/sensors.md): the IMU's
// Allan deviation, turn-on errors, range and LSB; the barometer's ISA and noise; the
// magnetometer's field; the GPS's geodesy, noise, latency and dropouts; and the streams'
// independence. Each sensor is sampled directly (sample_sensors) at a prescribed state.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "allan.hpp"
#include "engine_test_util.hpp"
#include "quadsim/engine/sensors.hpp"
#include "quadsim/models/earth.hpp"

namespace quadsim {
namespace {

class NoRays final : public RayCaster {
 public:
  std::optional<double> cast_ray_m(const Eigen::Vector3d&, const Eigen::Vector3d&) const override { return {}; }
};

// Samples one vehicle's sensors at a prescribed state, tick by tick, as the tick would;
// the truth and the IMU every tick.
struct Bench {
  explicit Bench(const SensorsConfig& sensors, double physics_rate_hz = 1000.0, std::uint64_t seed = 1) {
    SimConfig c = test::config_at({0.0, 0.0, 0.0}, Backend::analytical);
    c.physics_rate_hz = physics_rate_hz;
    c.control_rate_hz = physics_rate_hz;
    c.seed = seed;
    test::vehicle(c).sensors = sensors;
    test::vehicle(c).sensors.truth.rate_hz = test::vehicle(c).sensors.imu.rate_hz = physics_rate_hz;
    model = std::make_shared<SimModel>(make_model(c));
    state = std::make_unique<SensorState>(sensors, seed, 0);
  }
  const SensorReadings& at(const RigidBodyState& s, const Eigen::Vector3d& a_W = Eigen::Vector3d::Zero()) {
    const SimConfig& c = model->config;
    const SensorInput in{tick, static_cast<double>(tick) * model->dt_s, &s, a_W, c.world.g_W_m_s2, &c.site};
    sample_sensors(c.vehicles[0].sensors, model->vehicles[0].sensor_periods, in, NoRays(), *state, readings);
    ++tick;
    return readings;
  }
  std::shared_ptr<SimModel> model;
  std::unique_ptr<SensorState> state;
  SensorReadings readings;
  std::int64_t tick = 0;
};

RigidBodyState at_rest(double z_m = 0.0) {
  RigidBodyState s;
  s.p_W = {0.0, 0.0, z_m};
  return s;
}

double mean_of(const std::vector<double>& x) {
  double sum = 0.0;
  for (double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

double std_of(const std::vector<double>& x) {
  const double mean = mean_of(x);
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

// Per axis, the gyro's and the accelerometer's readings at rest, less their true values.
struct ImuRecord {
  std::array<std::vector<double>, 3> gyro, accel;
};
ImuRecord record_at_rest(const SensorsConfig& sensors, double rate_hz, double duration_s) {
  Bench bench(sensors, rate_hz);
  const RigidBodyState rest = at_rest();
  ImuRecord r;
  const auto n = static_cast<std::size_t>(duration_s * rate_hz);
  for (std::size_t k = 0; k < n; ++k) {
    const ImuReading& imu = bench.at(rest).imu;
    for (int i = 0; i < 3; ++i) {
      r.gyro[i].push_back(imu.gyro_B_rad_s[i]);
      r.accel[i].push_back(imu.accel_B_m_s2[i] - (i == 2 ? 9.81 : 0.0));
    }
  }
  return r;
}

double pooled_allan(const std::array<std::vector<double>, 3>& axes, double period_s, double tau_s) {
  const auto m = static_cast<std::size_t>(std::lround(tau_s / period_s));
  double variance = 0.0;
  for (const auto& y : axes) variance += std::pow(test::allan_deviation(y, period_s, m), 2) / 3.0;
  return std::sqrt(variance);
}

// The Allan deviation a triad's parameters predict at sample period T0: white noise N,
// walk K, and rounding to an LSB q, which adds white noise of variance q^2 / 12 per
// sample (density q sqrt(T0 / 12)) when the noise spans several LSBs.
double predicted_allan(const ImuTriadParams& p, double period_s, double tau_s) {
  const double N = p.noise_density, K = p.bias_walk, q = p.resolution;
  return std::sqrt((N * N + q * q * period_s / 12.0) / tau_s + K * K * tau_s / 3.0);
}

TEST(ImuAllan, FollowsTheNoiseDensityAtOneSecond) {
  for (const ImuPart part : {ImuPart::adis16448, ImuPart::icm42688p, ImuPart::bmi088}) {
    SensorsConfig s;
    s.noise = true;
    s.imu = imu_part(part);
    const ImuRecord r = record_at_rest(s, 1000.0, 300.0);
    const double gyro = pooled_allan(r.gyro, 1e-3, 1.0), accel = pooled_allan(r.accel, 1e-3, 1.0);
    const std::string_view name = EnumNames<ImuPart>::names[static_cast<std::size_t>(part)];
    std::printf("%s: gyro ADEV(1 s) %.4e (N %.4e, with K and q %.4e), accel %.4e (N %.4e, with K and q %.4e)\n",
                name.data(), gyro, s.imu.gyro.noise_density, predicted_allan(s.imu.gyro, 1e-3, 1.0), accel,
                s.imu.accel.noise_density, predicted_allan(s.imu.accel, 1e-3, 1.0));
    EXPECT_NEAR(gyro / predicted_allan(s.imu.gyro, 1e-3, 1.0), 1.0, 0.1) << name;
    EXPECT_NEAR(accel / predicted_allan(s.imu.accel, 1e-3, 1.0), 1.0, 0.1) << name;
    // The walk's share at 1 s is under 7 %, so the density itself is what is read there.
    EXPECT_NEAR(gyro / s.imu.gyro.noise_density, 1.0, 0.1) << name;
    EXPECT_NEAR(accel / s.imu.accel.noise_density, 1.0, 0.1) << name;
  }
}

TEST(ImuAllan, BiasRandomWalkRisesWithSlopeOneHalf) {
  SensorsConfig s;
  s.noise = true;
  s.imu.gyro.noise_density = s.imu.accel.noise_density = 0.0;  // the walk alone
  s.imu.gyro.resolution = s.imu.accel.resolution = 0.0;        // finer than its early steps
  const ImuRecord r = record_at_rest(s, 100.0, 20000.0);
  for (const auto& [axes, K] : {std::pair{&r.gyro, s.imu.gyro.bias_walk}, std::pair{&r.accel, s.imu.accel.bias_walk}}) {
    const double at_10 = pooled_allan(*axes, 0.01, 10.0), at_100 = pooled_allan(*axes, 0.01, 100.0);
    const double slope = std::log10(at_100 / at_10);
    std::printf("walk K %.3e: ADEV(10 s) %.4e (K sqrt(10/3) %.4e), slope %.3f\n", K, at_10, K * std::sqrt(10.0 / 3.0),
                slope);
    EXPECT_NEAR(at_10 / (K * std::sqrt(10.0 / 3.0)), 1.0, 0.1);
    EXPECT_NEAR(slope, 0.5, 0.05);
  }
}

TEST(Imu, ReadsTheClosedFormInACoordinatedTurn) {
  // A level turn at bank phi and speed V: radius V^2 / (g tan |phi|), yaw rate V / r. The
  // specific force is g / cos(phi) along z_B with no side force, and the body rates are
  // Omega (0, sin phi, cos phi).
  // Counter-clockwise seen from above: a left turn, banked left (phi < 0, z_B up).
  const double g = 9.81, phi = -0.4, V = 6.0;
  const double radius_m = V * V / (g * std::tan(-phi)), omega = V / radius_m;
  SensorsConfig ideal;
  Bench bench(ideal);
  for (const double psi : {0.0, 1.0, 2.5}) {
    RigidBodyState s;
    s.q_WB = quaternion_from_euler({phi, 0.0, psi});
    s.p_W = radius_m * Eigen::Vector3d(std::sin(psi), -std::cos(psi), 0.0);
    s.v_W = V * Eigen::Vector3d(std::cos(psi), std::sin(psi), 0.0);
    s.w_B = s.q_WB.conjugate() * Eigen::Vector3d(0.0, 0.0, omega);
    const Eigen::Vector3d a_W = -omega * omega * s.p_W;  // towards the centre
    const ImuReading& imu = bench.at(s, a_W).imu;
    EXPECT_LT((imu.accel_B_m_s2 - Eigen::Vector3d(0.0, 0.0, g / std::cos(phi))).norm(), 1e-12) << psi;
    EXPECT_LT((imu.gyro_B_rad_s - omega * Eigen::Vector3d(0.0, std::sin(phi), std::cos(phi))).norm(), 1e-12) << psi;
  }
}

TEST(Imu, ClipsAtFullScaleAndReadsWholeLsbs) {
  SensorsConfig s;
  s.noise = true;
  s.imu = imu_part(ImuPart::icm42688p);
  s.imu.gyro.turn_on_bias = s.imu.gyro.scale_error = s.imu.gyro.misalignment = 0.0;
  Bench bench(s);
  RigidBodyState spin = at_rest();
  spin.w_B = {40.0, -40.0, 1.0};  // beyond 2000 deg/s on x and y
  const ImuReading& imu = bench.at(spin).imu;
  EXPECT_DOUBLE_EQ(imu.gyro_B_rad_s.x(), 2000.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(imu.gyro_B_rad_s.y(), -2000.0 * kDegToRad);
  for (int i = 0; i < 3; ++i) {
    const double lsbs = imu.gyro_B_rad_s[i] / s.imu.gyro.resolution;
    EXPECT_NEAR(lsbs, std::round(lsbs), 1e-9) << "gyro axis " << i;
    const double accel_lsbs = imu.accel_B_m_s2[i] / s.imu.accel.resolution;
    EXPECT_NEAR(accel_lsbs, std::round(accel_lsbs), 1e-9) << "accel axis " << i;
  }
  EXPECT_NEAR(imu.gyro_B_rad_s.z(), 1.0, s.imu.gyro.resolution);
}

TEST(Imu, TurnOnErrorsHaveTheirStandardDeviations) {
  // One reading of a unit rate about x per seed: x - 1 is the scale error, y and z the
  // misalignment terms, each plus the turn-on bias.
  SensorsConfig s;
  s.noise = true;
  s.imu = imu_part(ImuPart::bmi088);
  ImuTriadParams& gyro = s.imu.gyro;
  gyro.noise_density = gyro.bias_walk = gyro.resolution = 0.0;
  std::vector<double> scale, cross, bias;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    Bench bench(s, 1000.0, seed);
    RigidBodyState still = at_rest();
    const Eigen::Vector3d b = bench.at(still).imu.gyro_B_rad_s;
    bias.push_back(b.x());
    still.w_B = {1.0, 0.0, 0.0};
    const Eigen::Vector3d y = bench.at(still).imu.gyro_B_rad_s - b;
    scale.push_back(y.x() - 1.0);
    cross.push_back(y.y());
  }
  EXPECT_NEAR(std_of(scale) / gyro.scale_error, 1.0, 0.06);
  EXPECT_NEAR(std_of(cross) / gyro.misalignment, 1.0, 0.06);
  EXPECT_NEAR(std_of(bias) / gyro.turn_on_bias, 1.0, 0.06);
}

TEST(Imu, TheAntiAliasFilterIsFirstOrder) {
  // A step in rate through fc: after k samples the output has risen 1 - (1 - alpha)^k.
  SensorsConfig s;
  s.noise = true;
  s.imu.gyro = {};  // an ideal triad, so that only the filter acts
  s.imu.filter_cutoff_hz = 50.0;
  Bench bench(s);
  RigidBodyState still = at_rest();
  bench.at(still);
  still.w_B = {1.0, 0.0, 0.0};
  const double alpha = 1.0 - std::exp(-2.0 * std::numbers::pi * 50.0 * 1e-3);
  for (int k = 1; k <= 5; ++k) {
    EXPECT_NEAR(bench.at(still).imu.gyro_B_rad_s.x(), 1.0 - std::pow(1.0 - alpha, k), 1e-12) << k;
  }
}

TEST(Isa, MatchesTheStandardAtmosphereTable) {
  // ISO 2533 / ICAO: 1000 m 89874.6 Pa, 5000 m 54019.9 Pa, 11000 m 22632.0 Pa; rho0 1.2250.
  EXPECT_DOUBLE_EQ(isa_pressure_Pa(0.0, kIsaP0_Pa), 101325.0);
  EXPECT_NEAR(isa_pressure_Pa(1000.0, kIsaP0_Pa), 89874.6, 0.1);
  EXPECT_NEAR(isa_pressure_Pa(5000.0, kIsaP0_Pa), 54019.9, 0.2);
  EXPECT_NEAR(isa_pressure_Pa(11000.0, kIsaP0_Pa), 22632.0, 0.2);
  EXPECT_NEAR(isa_density_kg_m3(0.0, kIsaP0_Pa), 1.2250, 1e-4);
  for (const double h : {-300.0, 0.0, 488.0, 3000.0}) {
    EXPECT_NEAR(isa_altitude_m(isa_pressure_Pa(h, 100800.0), 100800.0), h, 1e-9);
  }
}

TEST(Barometer, AltitudeNoiseIsThePressureNoiseOverRhoG) {
  SensorsConfig s;
  s.noise = true;
  s.barometer.drift_Pa = 0.0;
  Bench bench(s);
  const SiteParams& site = bench.model->config.site;
  const double z_m = 20.0, altitude_m = site.altitude_m + z_m;
  std::vector<double> altitude, pressure;
  for (int k = 0; k < 1000000; ++k) {
    const BaroReading& b = bench.at(at_rest(z_m)).baro;
    if (k % 20 != 0) continue;  // one sample per 50 Hz period
    altitude.push_back(b.altitude_m);
    pressure.push_back(b.pressure_Pa);
  }
  const double expected_m = s.barometer.noise_Pa / (isa_density_kg_m3(altitude_m, site.sea_level_pressure_Pa) * kIsaG0_m_s2);
  std::printf("baro: altitude std %.4f m (expected %.4f), mean %.4f m (true %.4f)\n", std_of(altitude), expected_m,
              mean_of(altitude), altitude_m);
  EXPECT_NEAR(std_of(altitude) / expected_m, 1.0, 0.05);
  EXPECT_NEAR(std_of(pressure) / s.barometer.noise_Pa, 1.0, 0.05);
  EXPECT_NEAR(mean_of(altitude), altitude_m, 4.0 * expected_m / std::sqrt(static_cast<double>(altitude.size())));
}

TEST(Barometer, DriftIsGaussMarkovWithItsStdAndCorrelationTime) {
  SensorsConfig s;
  s.noise = true;
  s.barometer.noise_Pa = 0.0;
  s.barometer.drift_Pa = 4.0;
  s.barometer.drift_time_s = 0.5;
  Bench bench(s);
  const double p_true = isa_pressure_Pa(bench.model->config.site.altitude_m, kIsaP0_Pa);
  std::vector<double> drift;
  for (int k = 0; k < 2000000; ++k) {
    const BaroReading& b = bench.at(at_rest()).baro;
    if (k % 20 == 0) drift.push_back(b.pressure_Pa - p_true);
  }
  // Lag of one correlation time, 25 samples at 50 Hz: autocorrelation exp(-1).
  double c0 = 0.0, c1 = 0.0;
  const double mean = mean_of(drift);
  for (std::size_t k = 0; k + 25 < drift.size(); ++k) {
    c0 += (drift[k] - mean) * (drift[k] - mean);
    c1 += (drift[k] - mean) * (drift[k + 25] - mean);
  }
  EXPECT_NEAR(std_of(drift) / s.barometer.drift_Pa, 1.0, 0.05);
  EXPECT_NEAR(c1 / c0, std::exp(-1.0), 0.03);
}

TEST(Magnetometer, ReadsTheSiteFieldThroughSoftAndHardIron) {
  SensorsConfig s;
  s.noise = true;
  s.magnetometer.noise_uT = 0.0;
  s.magnetometer.hard_iron_B_uT = {5.0, -3.0, 1.0};
  s.magnetometer.soft_iron = {1.05, 0.02, 0.0, 0.02, 0.97, 0.01, 0.0, 0.01, 1.0};
  Bench bench(s);
  const SiteParams& site = bench.model->config.site;
  RigidBodyState r = at_rest();
  r.q_WB = quaternion_from_euler({0.1, -0.2, 0.7});
  const Eigen::Vector3d B_W = earth_field_W_uT(site.declination_deg * kDegToRad, site.inclination_deg * kDegToRad,
                                               site.intensity_uT);
  EXPECT_NEAR(B_W.norm(), site.intensity_uT, 1e-12);
  EXPECT_NEAR(std::atan2(B_W.x(), B_W.y()) * kRadToDeg, site.declination_deg, 1e-12);  // east of north
  EXPECT_NEAR(std::atan2(-B_W.z(), B_W.head<2>().norm()) * kRadToDeg, site.inclination_deg, 1e-12);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> S(s.magnetometer.soft_iron.data());
  const Eigen::Vector3d expected = S * (r.q_WB.conjugate() * B_W) + s.magnetometer.hard_iron_B_uT;
  EXPECT_LT((bench.at(r).mag.field_B_uT - expected).norm(), 1e-12);
}

TEST(Magnetometer, ADipoleHasItsAxialAndEquatorialFields) {
  // mu0 / 4 pi = 1e-7 T m / A: 1 A m^2 at 1 m gives 0.2 uT on the axis, -0.1 uT across it.
  const MagneticDipole d{{1.0, 2.0, 0.0}, {0.0, 0.0, 1.0}};
  EXPECT_LT((dipole_field_W_uT(d, {1.0, 2.0, 1.0}) - Eigen::Vector3d(0.0, 0.0, 0.2)).norm(), 1e-15);
  EXPECT_LT((dipole_field_W_uT(d, {1.0, 4.0, 0.0}) - Eigen::Vector3d(0.0, 0.0, -0.1 / 8.0)).norm(), 1e-15);
  SiteParams site;
  site.magnetic_anomalies.push_back(d);
  const Eigen::Vector3d p{1.5, 2.5, 0.5};
  EXPECT_LT((magnetic_field_W_uT(site, p) - magnetic_field_W_uT(SiteParams{}, p) - dipole_field_W_uT(d, p)).norm(),
            1e-12);
}

TEST(Magnetometer, NoiseHasItsStandardDeviation) {
  SensorsConfig s;
  s.noise = true;
  Bench bench(s);
  const Eigen::Vector3d truth = magnetic_field_W_uT(bench.model->config.site, Eigen::Vector3d::Zero());
  std::vector<double> e;
  for (int k = 0; k < 500000; ++k) {
    if (k % 10 == 0) e.push_back(bench.at(at_rest()).mag.field_B_uT.x() - truth.x());
    else bench.at(at_rest());
  }
  EXPECT_NEAR(std_of(e) / s.magnetometer.noise_uT, 1.0, 0.05);
}

TEST(Geodesy, Wgs84ClosedForms) {
  // On the equator at the prime meridian, ECEF x is a; at the pole, z is b = a (1 - f).
  EXPECT_NEAR((ecef_from_geodetic({0.0, 0.0, 0.0}) - Eigen::Vector3d(kWgs84A_m, 0.0, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(ecef_from_geodetic({std::numbers::pi / 2.0, 0.0, 0.0}).z(), kWgs84A_m * (1.0 - kWgs84F), 1e-9);
  for (const double lat_deg : {-60.0, 0.0, 47.4, 85.0}) {
    const Geodetic g{lat_deg * kDegToRad, 8.5 * kDegToRad, 488.0};
    const Geodetic back = geodetic_from_ecef(ecef_from_geodetic(g));
    EXPECT_NEAR(back.latitude_rad, g.latitude_rad, 1e-13) << lat_deg;
    EXPECT_NEAR(back.longitude_rad, g.longitude_rad, 1e-13) << lat_deg;
    EXPECT_NEAR(back.height_m, g.height_m, 1e-7) << lat_deg;
    // 10 m north: a latitude step of 10 / M, M = a (1 - e^2) / (1 - e^2 sin^2)^(3/2) the
    // meridian's radius of curvature (at height h, M + h).
    const double s = std::sin(g.latitude_rad);
    const double M = kWgs84A_m * (1.0 - kWgs84E2) / std::pow(1.0 - kWgs84E2 * s * s, 1.5);
    const Geodetic north = geodetic_from_enu({0.0, 10.0, 0.0}, g);
    EXPECT_NEAR((north.latitude_rad - g.latitude_rad) * (M + g.height_m), 10.0, 1e-5) << lat_deg;
    const Eigen::Vector3d p{12.0, -30.0, 4.0};
    EXPECT_LT((enu_from_geodetic(geodetic_from_enu(p, g), g) - p).norm(), 1e-8) << lat_deg;
  }
}

TEST(Gps, ReportsTheFixLatencyLaterAndNothingInADropout) {
  SensorsConfig s;  // no noise: the fix is the truth at its time
  s.gps.latency_s = 0.25;
  s.gps.dropouts = {{2.0, 3.0}};
  Bench bench(s);
  const SiteParams& site = bench.model->config.site;
  for (int k = 0; k <= 4000; ++k) {
    const double t_s = k * 1e-3;
    RigidBodyState moving = at_rest();
    moving.p_W = {2.0 * t_s, -t_s, 1.0};
    moving.v_W = {2.0, -1.0, 0.0};
    const GpsReading& gps = bench.at(moving).gps;
    if (k < 250) {
      EXPECT_EQ(gps.fix, GpsFix::none) << "no fix has arrived at " << t_s;
      continue;
    }
    const double measured_s = 0.1 * std::floor((t_s - 0.25 + 1e-9) / 0.1);
    EXPECT_NEAR(gps.t_s, measured_s, 1e-12) << t_s;
    const bool dropped = gps.t_s >= 2.0 && gps.t_s < 3.0;
    EXPECT_EQ(gps.fix, dropped ? GpsFix::none : GpsFix::fix_3d) << t_s;
    EXPECT_EQ(gps.satellites, dropped ? 0 : 12) << t_s;
    if (dropped) continue;
    EXPECT_LT((gps.p_W_m - Eigen::Vector3d(2.0 * gps.t_s, -gps.t_s, 1.0)).norm(), 1e-12) << t_s;
    const Eigen::Vector3d p = enu_from_geodetic(
        {gps.latitude_deg * kDegToRad, gps.longitude_deg * kDegToRad, gps.altitude_m}, site_origin(site));
    EXPECT_LT((p - gps.p_W_m).norm(), 1e-6) << t_s;
  }
}

TEST(Gps, NoiseAndDriftHaveTheirStandardDeviations) {
  SensorsConfig s;
  s.noise = true;
  s.gps.drift_time_s = 1.0;  // short, for many independent drift values in the run
  s.gps.latency_s = 0.0;
  Bench bench(s, 100.0);
  std::vector<double> east, up, v_north;
  for (int k = 0; k < 2000000; ++k) {
    const GpsReading& gps = bench.at(at_rest()).gps;
    if (k % 10 != 0) continue;
    east.push_back(gps.p_W_m.x());
    up.push_back(gps.p_W_m.z());
    v_north.push_back(gps.v_W_m_s.y());
  }
  const double horizontal = std::hypot(s.gps.horizontal_noise_m, s.gps.horizontal_drift_m);
  const double vertical = std::hypot(s.gps.vertical_noise_m, s.gps.vertical_drift_m);
  std::printf("gps: east std %.4f m (expected %.4f), up %.4f m (%.4f), v_north %.4f m/s (%.4f)\n", std_of(east),
              horizontal, std_of(up), vertical, std_of(v_north), s.gps.velocity_noise_m_s);
  EXPECT_NEAR(std_of(east) / horizontal, 1.0, 0.05);
  EXPECT_NEAR(std_of(up) / vertical, 1.0, 0.05);
  EXPECT_NEAR(std_of(v_north) / s.gps.velocity_noise_m_s, 1.0, 0.05);
}

// Every reading of every sensor over a second of hover, as bytes.
std::uint64_t readings_hash(const SensorsConfig& s, bool imu_only) {
  Bench bench(s);
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](const auto& value) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
    for (std::size_t i = 0; i < sizeof(value); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  };
  for (int k = 0; k < 1000; ++k) {
    const SensorReadings& r = bench.at(at_rest(1.0));
    mix(r.imu.gyro_B_rad_s);
    mix(r.imu.accel_B_m_s2);
    if (imu_only) continue;
    mix(r.baro.pressure_Pa);
    mix(r.mag.field_B_uT);
    mix(r.gps.p_W_m);
  }
  return h;
}

TEST(SensorStreams, ChangingOneSensorLeavesTheOthersNoiseAlone) {
  SensorsConfig base;
  base.noise = true;
  const std::uint64_t imu = readings_hash(base, true);
  SensorsConfig other = base;
  other.barometer.noise_Pa = 5.0;
  other.magnetometer.noise_uT = 1.0;
  other.gps.horizontal_noise_m = 3.0;
  other.gps.rate_hz = 5.0;
  EXPECT_EQ(readings_hash(other, true), imu);
  EXPECT_NE(readings_hash(other, false), readings_hash(base, false)) << "the others did change";
  SensorsConfig turned_on = base;
  turned_on.imu = imu_part(ImuPart::icm42688p);
  turned_on.imu.gyro.noise_density = base.imu.gyro.noise_density;
  EXPECT_NE(readings_hash(turned_on, true), imu);
  EXPECT_EQ(readings_hash(base, false), readings_hash(base, false)) << "reruns are bit-identical";
}

}  // namespace
}  // namespace quadsim
