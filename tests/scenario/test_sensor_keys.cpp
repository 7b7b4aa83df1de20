// The sensors' and the site's keys in files (docs/sensors.md): `imu.part` starts the IMU
// from a chip's datasheet values and the keys beside it change single values, in any
// order; a written scenario reads back the same; bad values name their file, line and key.

#include <gtest/gtest.h>

#include "quadsim/scenario/config/scenario.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

const ImuConfig& imu_of(const Scenario& s) { return s.model->config.vehicles.front().sensors.imu; }

TEST(SensorKeys, ThePartStartsTheImuAndTheKeysBesideItChangeSingleValues) {
  const ImuConfig bmi088 = imu_part(ImuPart::bmi088);
  for (const char* yaml : {"sensors: {imu: {part: bmi088, gyro_noise_density_rad_s_rthz: 0.001}}\n",
                           "sensors: {imu: {gyro_noise_density_rad_s_rthz: 0.001, part: bmi088}}\n"}) {
    const Scenario s = parse_scenario(yaml, "imu.yaml");
    EXPECT_EQ(imu_of(s).part, ImuPart::bmi088) << yaml;
    EXPECT_EQ(imu_of(s).gyro.noise_density, 0.001) << yaml;
    EXPECT_EQ(imu_of(s).accel.noise_density, bmi088.accel.noise_density) << yaml;
    EXPECT_EQ(imu_of(s).gyro.range, bmi088.gyro.range) << yaml;
    // Written and read back: the same IMU.
    const Scenario again = parse_scenario(resolved_scenario_yaml(s), "again.yaml");
    EXPECT_EQ(imu_of(again).gyro.noise_density, 0.001);
    EXPECT_EQ(imu_of(again).accel.resolution, bmi088.accel.resolution);
  }
}

TEST(SensorKeys, TheSiteReachesTheModel) {
  const Scenario s = parse_scenario(
      "world:\n  site: {latitude_deg: 51.5, magnetic_anomalies: [{p_W_m: [2, 0, 0.5], moment_W_A_m2: [0, 0, 5]}]}\n",
      "site.yaml");
  EXPECT_EQ(s.model->config.site.latitude_deg, 51.5);
  ASSERT_EQ(s.model->config.site.magnetic_anomalies.size(), 1u);
  EXPECT_EQ(s.model->config.site.magnetic_anomalies[0].moment_W_A_m2.z(), 5.0);
}

TEST(SensorKeys, BadValuesNameTheFileLineAndKey) {
  EXPECT_EQ(test::scenario_error("sensors:\n  imu: {part: mpu6000}\n", "s.yaml"),
            "s.yaml:2:15: 'sensors.imu.part' must be one of 'adis16448', 'icm42688p', 'bmi088', got 'mpu6000'; did you "
            "mean 'bmi088'?");
  EXPECT_EQ(test::scenario_error("sensors:\n  gps: {dropouts: [{start_s: 5, end_s: 2}]}\n", "s.yaml"),
            "s.yaml:2:40: 'sensors.gps.dropouts[0].end_s' must be > start_s 5 (got 2)");
  EXPECT_EQ(test::scenario_error("world:\n  site: {latitude_deg: 95}\n", "s.yaml"),
            "s.yaml:2:24: 'world.site.latitude_deg' must be in [-89, 89] (got 95)");
  EXPECT_EQ(test::scenario_error("sensors:\n  barometer: {drift_time_s: 0}\n", "s.yaml"),
            "s.yaml:2:29: 'sensors.barometer.drift_time_s' must be > 0 (got 0)");
}

}  // namespace
}  // namespace quadsim
