// Sensor models: rangefinder ray casts, IMU readings and noise, determinism.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine_test_util.hpp"
#include "quadsim/engine/sensors.hpp"

namespace quadsim {
namespace {

SimData hover_for(SimConfig c, double duration_s) {
  InputSource input = test::hover_input(c);
  return std::move(test::run_for(c, input, duration_s).data);
}

TEST(Rangefinder, ReadsTheDistanceToTheGroundAndToABox) {
  SimConfig c = test::config_at({0.0, 0.0, 2.0});
  Obstacle box;
  box.name = "crate";
  box.shape = BoxShape{{0.4, 0.4, 0.3}};
  box.p_W_m = {5.0, 0.0, 0.3};  // top at 0.6 m
  c.world.obstacles.push_back(box);

  const SimData over_ground = hover_for(c, 0.1);
  ASSERT_TRUE(over_ground.sensors[0].range.valid);
  EXPECT_NEAR(over_ground.sensors[0].range.range_m, 2.0, 1e-3);

  test::vehicle(c).initial.state.p_W = {5.0, 0.0, 2.0};
  const SimData over_box = hover_for(c, 0.1);
  ASSERT_TRUE(over_box.sensors[0].range.valid);
  EXPECT_NEAR(over_box.sensors[0].range.range_m, 2.0 - 0.6, 1e-3);

  test::vehicle(c).sensors.rangefinder.max_range_m = 1.0;
  EXPECT_FALSE(hover_for(c, 0.1).sensors[0].range.valid) << "beyond its range";
}

TEST(Rangefinder, SeesTriangleMeshObstacles) {
  SimConfig c = test::config_at({0.0, 0.0, 3.0});
  Obstacle pillar;
  pillar.name = "pillar";
  pillar.shape = MeshShape{asset_path("meshes/pillar.glb")};  // 2 m tall, base at z = 0
  c.world.obstacles.push_back(pillar);
  const SimData d = hover_for(c, 0.1);
  ASSERT_TRUE(d.sensors[0].range.valid);
  EXPECT_NEAR(d.sensors[0].range.range_m, 1.0, 1e-3);
}

TEST(Imu, InHoverReadsPlusGAndTheBodyRates) {
  SimConfig c = test::config_at({0.0, 0.0, 5.0});
  const SimData level = hover_for(c, 0.5);
  EXPECT_LT((level.sensors[0].imu.accel_B_m_s2 - Eigen::Vector3d(0.0, 0.0, 9.81)).norm(), 1e-9);

  // Spinning about z at hover thrust: the gyro reads the true body rates exactly.
  test::vehicle(c).initial.state.w_B = {0.0, 0.0, 0.7};
  const SimData spinning = hover_for(c, 0.5);
  EXPECT_EQ(spinning.sensors[0].imu.gyro_B_rad_s, spinning.sensors[0].truth.state.w_B);
  EXPECT_NEAR(spinning.sensors[0].imu.gyro_B_rad_s.z(), 0.7, 1e-12);
  EXPECT_NEAR(spinning.sensors[0].imu.accel_B_m_s2.z(), 9.81, 1e-9);
}

double sample_std(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

TEST(Imu, NoiseStandardDeviationMatchesTheDensity) {
  SimConfig c = test::config_at({0.0, 0.0, 5.0});
  test::vehicle(c).sensors.noise = true;
  test::vehicle(c).sensors.imu.rate_hz = 500.0;
  test::vehicle(c).sensors.imu.gyro.bias_walk = 0.0;
  test::vehicle(c).sensors.imu.accel.bias_walk = 0.0;
  InputSource input = test::hover_input(c);
  const SimModel model = make_model(c);
  SimData d(model);
  std::vector<double> gyro, accel;
  double last_t = -1.0;
  while (d.t_s < 4.0) {
    step(model, d, std::span(&input, 1));
    if (d.sensors[0].imu.t_s == last_t) continue;  // held between samples
    last_t = d.sensors[0].imu.t_s;
    for (int i = 0; i < 3; ++i) {
      gyro.push_back(d.sensors[0].imu.gyro_B_rad_s[i] - d.sensors[0].truth.state.w_B[i]);
      accel.push_back(d.sensors[0].imu.accel_B_m_s2[i] - (i == 2 ? 9.81 : 0.0));
    }
  }
  ASSERT_EQ(gyro.size(), 3u * 2000u);
  // Discrete std = density * sqrt(sample rate).
  const double rate = test::vehicle(c).sensors.imu.rate_hz;
  const double gyro_expected = test::vehicle(c).sensors.imu.gyro.noise_density * std::sqrt(rate);
  const double accel_expected = test::vehicle(c).sensors.imu.accel.noise_density * std::sqrt(rate);
  EXPECT_NEAR(sample_std(gyro) / gyro_expected, 1.0, 0.1);
  EXPECT_NEAR(sample_std(accel) / accel_expected, 1.0, 0.1);
  std::printf("gyro std %.4e (expected %.4e), accel std %.4e (expected %.4e)\n", sample_std(gyro), gyro_expected,
              sample_std(accel), accel_expected);
}

TEST(Xoshiro256pp, MatchesTheReferenceImplementation) {
  // The first outputs of Blackman and Vigna's xoshiro256plusplus.c from the state {1, 2, 3, 4}.
  Xoshiro256pp g = Xoshiro256pp::from_state({1, 2, 3, 4});
  EXPECT_EQ(g(), 41943041u);  // rotl(1 + 4, 23) + 1
  EXPECT_EQ(g(), 58720359u);
  EXPECT_EQ(g(), 3588806011781223u);
  EXPECT_EQ(g(), 3591011842654386u);
}

TEST(NormalRng, IsStandardNormalAndReproducible) {
  NormalRng a(42), b(42);
  std::vector<double> x;
  for (int i = 0; i < 400000; ++i) {
    x.push_back(a());
    ASSERT_EQ(x.back(), b());
  }
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(sample_std(x), 1.0, 0.005);
  // Two-sided tail masses P(|x| > k) = erfc(k / sqrt 2): k = 1 and 2 test the layers'
  // wedges, k = 3.6541 (the ziggurat's tail start) the tail sampler. Each within 5 binomial
  // standard deviations.
  for (const double k : {1.0, 2.0, 3.6541528853610088}) {
    const double p = std::erfc(k / std::sqrt(2.0));
    const double n = static_cast<double>(x.size());
    const double beyond =
        static_cast<double>(std::count_if(x.begin(), x.end(), [&](double v) { return std::abs(v) > k; }));
    EXPECT_NEAR(beyond / n, p, 5.0 * std::sqrt(p * (1.0 - p) / n)) << "k = " << k;
  }
  EXPECT_NE(NormalRng(43)(), NormalRng(42)());
}

// A PD-like stand-in for the real controllers: altitude and attitude hold.
ControllerFn hold_controller(const AirframeParams& a) {
  return [a](const ControllerInput& in) {
    const FlightMeasurement& m = in.measurement;
    const double g = 9.81;
    const double thrust_N = a.mass_kg * (g + 4.0 * (in.reference.p_W.z() - m.p_W.z()) - 3.0 * m.v_W.z());
    const Eigen::Vector3d tau_Nm = -a.inertia_kg_m2.cwiseProduct(36.0 * m.eta + 12.0 * m.w_B);
    return ControllerOutput{.U = ControlInput(thrust_N, tau_Nm.x(), tau_Nm.y(), tau_Nm.z())};
  };
}

std::uint64_t closed_loop_hash(std::uint64_t seed) {
  SimConfig c = test::config_at({0.0, 0.0, 1.0});
  c.seed = seed;
  test::vehicle(c).sensors.noise = true;
  test::vehicle(c).measurement = MeasurementSource::sensors;
  test::vehicle(c).initial.state.q_WB = quaternion_from_euler({0.1, -0.05, 0.2});
  test::vehicle(c).initial.rotor_speeds_rad_s.setConstant(test::hover_speed_rad_s(c));
  InputSource input = ClosedLoop{[](double t) {
                                   return Reference{.p_W = {0.0, 0.0, 1.0 + 0.2 * t}};
                                 },
                                 hold_controller(test::vehicle(c).airframe)};
  return test::hash_log(test::run_for(c, input, 1.0).log);
}

TEST(Determinism, SameSeedGivesBitIdenticalLogs) {
  const std::uint64_t first = closed_loop_hash(7);
  EXPECT_EQ(first, closed_loop_hash(7));
  EXPECT_NE(first, closed_loop_hash(8)) << "the seed reaches the noise";
}

}  // namespace
}  // namespace quadsim
