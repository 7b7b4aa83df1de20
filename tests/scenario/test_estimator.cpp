// The EKF flown on the figure-eight (assets/scenarios/stack/figure_eight_ekf.yaml) against
// its own claims, over 100 seeds (docs/estimation.md): the estimation error squared,
// normalised by the filter's covariance (NEES, 9 dof: position, velocity, attitude), and
// each sensor's normalised innovation squared (NIS) lie in their 95 % chi-square bands
// (Bar-Shalom, Li and Kirubarajan, Estimation with Applications to Tracking and
// Navigation, 2001, 5.4); the gyro bias converges to the simulated one; a GPS dropout
// grows the position covariance and the fixes' return shrinks it. The Monte Carlo flies
// the analytical backend, whose RK4 truth the gyro's samples describe exactly: on Bullet
// the attitude's NEES is 3.47 of 3 (docs/estimation.md, "Consistency").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "quadsim/scenario/config/scenario.hpp"
#include "quadsim/scenario/run/run.hpp"
#include "quadsim/world/assets.hpp"
#include "scratch.hpp"

namespace quadsim {
namespace {

// The chi-square distribution's p-quantile for k dof (Wilson and Hilferty 1931: within
// 0.1 % for k >= 100, which every band here has).
double chi_square_quantile(double k, double z_p) {
  const double c = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - c + z_p * std::sqrt(c), 3);
}
constexpr double kZ975 = 1.959963984540054;

struct Band {
  double lo, hi;
  bool contains(double x) const { return x >= lo && x <= hi; }
};
// Where the mean of n independent chi-square(dof) values lies with 95 % probability.
Band mean_band(double dof, double n) {
  return {chi_square_quantile(dof * n, -kZ975) / n, chi_square_quantile(dof * n, kZ975) / n};
}

constexpr int kRuns = 100;

// The Monte Carlo tests are statistics, which the Release stage of CI checks; under
// AddressSanitizer (its second stage, ten times slower) the same code is covered by the
// other tests here and by the shipped scenarios' runs (cli.scenario.stack.*).
#ifdef __SANITIZE_ADDRESS__
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
constexpr int kNeesEveryTicks = 500;  // 0.5 s

struct Consistency {
  std::vector<double> nees_sum;  // per sampled instant, over the runs
  std::array<double, kEkfSensors> nis_sum{};
  std::array<double, kEkfSensors> nis_count{};
  std::array<std::int64_t, kEkfSensors> rejected{};
};

Eigen::Matrix<double, 9, 9> pva_covariance(const EkfState& f) { return f.P.topLeftCorner<9, 9>(); }

Consistency fly_runs(const Scenario& s, int runs) {
  Consistency c;
  SimData d(*s.model);
  for (int run = 0; run < runs; ++run) {
    const auto seed = static_cast<std::uint64_t>(1000 + run);
    reset(*s.model, d, {.seed = seed});
    std::vector<InputSource> inputs = make_inputs(s, seed);
    std::array<std::int64_t, kEkfSensors> seen{};
    std::size_t sample = 0;
    while (d.t_s < s.duration_s - 1e-9) {
      step(*s.model, d, inputs);
      EXPECT_EQ(d.status.reason, StopReason::none) << d.status.detail;
      if (d.status.reason != StopReason::none) return c;
      const EkfState& f = d.estimate[0].ekf;
      for (std::size_t k = 0; k < kEkfSensors; ++k) {
        const std::int64_t n = f.accepted[k] + f.rejected[k];
        if (n == seen[k]) continue;
        seen[k] = n;
        c.nis_sum[k] += f.last_nis[k];
        c.nis_count[k] += 1.0;
      }
      if (d.tick % kNeesEveryTicks != 0) continue;
      const Eigen::Matrix<double, 9, 1> e = ekf_error(f, d.state[0]);
      const double nees = e.dot(pva_covariance(f).ldlt().solve(e));
      if (c.nees_sum.size() <= sample) c.nees_sum.push_back(0.0);
      c.nees_sum[sample++] += nees;
    }
    for (std::size_t k = 0; k < kEkfSensors; ++k) c.rejected[k] += d.estimate[0].ekf.rejected[k];
  }
  return c;
}

// NIS: a consistent filter's innovations are white, so every one is an independent
// chi-square(dof) value and their mean over all the runs has the band of that many.
void expect_nis_in_bands(const Consistency& c, const std::vector<EkfSensor>& sensors) {
  const std::array<double, kEkfSensors> dof{3.0, 3.0, 1.0, 3.0, 1.0};
  const std::array<const char*, kEkfSensors> name{"gps position", "gps velocity", "baro", "mag", "range"};
  for (const EkfSensor sensor : sensors) {
    const auto k = static_cast<std::size_t>(sensor);
    const double mean = c.nis_sum[k] / c.nis_count[k];
    const Band band = mean_band(dof[k], c.nis_count[k]);
    std::printf("NIS %-12s: mean %.4f over %.0f innovations, band [%.4f, %.4f] for %g dof, %lld rejected\n", name[k],
                mean, c.nis_count[k], band.lo, band.hi, dof[k], static_cast<long long>(c.rejected[k]));
    EXPECT_TRUE(band.contains(mean)) << name[k];
  }
}

TEST(Estimator, NeesAndNisLieInTheirChiSquareBandsOverAHundredFigureEights) {
  if (kSanitized) GTEST_SKIP() << "statistics: the Release build's";
  LoadOptions options;
  options.overrides = {{"backend", "analytical", "test"}};
  const Scenario s = load_scenario(asset_path("scenarios/stack/figure_eight_ekf.yaml"), options);
  const Consistency c = fly_runs(s, kRuns);
  // NEES: at each sampled instant the mean over the runs of a chi-square(9) value.
  const Band nees_band = mean_band(9.0, kRuns);
  int inside = 0;
  double mean_nees = 0.0;
  for (const double sum : c.nees_sum) {
    inside += nees_band.contains(sum / kRuns) ? 1 : 0;
    mean_nees += sum / kRuns / static_cast<double>(c.nees_sum.size());
  }
  const double share = static_cast<double>(inside) / static_cast<double>(c.nees_sum.size());
  std::printf("NEES: band [%.3f, %.3f] for 9 dof, %d of %zu instants inside (%.1f %%), mean %.3f\n", nees_band.lo,
              nees_band.hi, inside, c.nees_sum.size(), 100.0 * share, mean_nees);
  EXPECT_GE(share, 0.9);
  expect_nis_in_bands(c, {EkfSensor::gps_position, EkfSensor::gps_velocity, EkfSensor::baro, EkfSensor::mag});
}

TEST(Estimator, TheRangefinderSNisLiesInItsBandOnAGpsDeniedDescent) {
  if (kSanitized) GTEST_SKIP() << "statistics: the Release build's";
  const Scenario s = load_scenario(asset_path("scenarios/stack/gps_denied_descent.yaml"));
  const Consistency c = fly_runs(s, 40);
  EXPECT_EQ(c.nis_count[static_cast<std::size_t>(EkfSensor::gps_position)], 0.0) << "no fix in the dropout";
  expect_nis_in_bands(c, {EkfSensor::baro, EkfSensor::mag, EkfSensor::range});
}

// A hover on the ICM-42688-P, whose gyro turns on with a bias (0.17 deg/s std per axis),
// with a GPS dropout from 20 s to 30 s.
const char* kHover =
    "duration_s: 40\nseed: 5\ninitial: {p_W_m: [0, 0, 2]}\ncontroller: {type: cascaded_pid}\n"
    "sensors:\n  noise: true\n  measurement: estimate\n  imu: {part: icm42688p}\n"
    "  gps: {dropouts: [{start_s: 20, end_s: 30}]}\n";

struct HoverTrace {
  std::vector<double> t_s, position_std_m, gyro_bias_error_rad_s;
  Eigen::Vector3d true_bias = Eigen::Vector3d::Zero();
};

HoverTrace fly_hover(const Scenario& s) {
  HoverTrace h;
  SimData d(*s.model);
  std::vector<InputSource> inputs = make_inputs(s);
  // The gyro's bias as simulated: turn-on plus the walk so far.
  const auto true_bias = [&d] { return Eigen::Vector3d(d.sensor_state[0].gyro.turn_on_bias + d.sensor_state[0].gyro.bias); };
  while (d.t_s < s.duration_s - 1e-9) {
    step(*s.model, d, inputs);
    if (d.tick % 100 != 0) continue;
    const EkfState& f = d.estimate[0].ekf;
    h.t_s.push_back(d.t_s);
    h.position_std_m.push_back(std::sqrt(f.P(EkfIndex::p, EkfIndex::p)));
    h.gyro_bias_error_rad_s.push_back((f.gyro_bias_B_rad_s - true_bias()).norm());
  }
  h.true_bias = true_bias();
  return h;
}

double at(const HoverTrace& h, const std::vector<double>& series, double t_s) {
  for (std::size_t i = 0; i < h.t_s.size(); ++i) {
    if (h.t_s[i] >= t_s - 1e-9) return series[i];
  }
  return series.back();
}

TEST(Estimator, TheGyroBiasConvergesToTheSimulatedOne) {
  const HoverTrace h = fly_hover(parse_scenario(kHover, "hover.yaml"));
  const double start = at(h, h.gyro_bias_error_rad_s, 0.1), settled = at(h, h.gyro_bias_error_rad_s, 19.0);
  std::printf("gyro bias |%.3e| rad/s: error %.3e at 0.1 s, %.3e at 19 s\n", h.true_bias.norm(), start, settled);
  EXPECT_GT(h.true_bias.norm(), 1e-3);  // the part's turn-on bias is there to find
  EXPECT_LT(settled, 0.1 * h.true_bias.norm());
}

TEST(Estimator, AGpsDropoutGrowsThePositionCovarianceAndTheFixesShrinkIt) {
  const HoverTrace h = fly_hover(parse_scenario(kHover, "hover.yaml"));
  const double before = at(h, h.position_std_m, 19.9), end_of_dropout = at(h, h.position_std_m, 30.0),
               after = at(h, h.position_std_m, 39.9);
  std::printf("position std: %.3f m before the dropout, %.3f m at its end, %.3f m 10 s after\n", before, end_of_dropout,
              after);
  EXPECT_GT(end_of_dropout, 1.4 * before);
  EXPECT_LT(after, 1.1 * before);
}

TEST(Estimator, AFilterPastItsDivergenceBoundStopsTheRunAsDiverged) {
  const std::string yaml = std::string(kHover) + "  estimator: {divergence_position_std_m: 0.4}\n";
  const Scenario s = parse_scenario(yaml, "hover.yaml");
  SimData d(*s.model);
  std::vector<InputSource> inputs = make_inputs(s);
  while (d.status.reason == StopReason::none && d.t_s < s.duration_s) step(*s.model, d, inputs);
  EXPECT_EQ(d.status.reason, StopReason::diverged);
  EXPECT_GT(d.status.t_s, 20.0);  // in the dropout
  EXPECT_LT(d.status.t_s, 30.0);
  EXPECT_EQ(d.status.detail.rfind("the estimator diverged (position std 0.4", 0), 0u) << d.status.detail;
}

// A hover at 2 m on the estimate whose GPS receiver jumps 15 m east at 5 s, for
// `end_s` - 5 s (docs/faults.md).
struct JumpTrace {
  std::int64_t rejected = 0, resets = 0;
  double reset_at_s = -1.0;           // when the filter reset to GPS, if it did [s]
  double max_error_before_reset_m = 0.0;  // |estimate - truth| horizontally until then [m]
  double error_at_end_m = 0.0;
};

JumpTrace fly_jump(double end_s) {
  const std::string yaml = "duration_s: 20\nseed: 4\ninitial: {p_W_m: [0, 0, 2]}\ncontroller: {type: cascaded_pid}\n"
                           "sensors: {noise: true, measurement: estimate}\n"
                           "faults: [{kind: gps_jump, offset_W_m: [15, 0, 0], at_s: 5, end_s: " +
                           std::to_string(end_s) + "}]\n";
  const Scenario s = parse_scenario(yaml, "jump.yaml");
  SimData d(*s.model);
  std::vector<InputSource> inputs = make_inputs(s);
  JumpTrace j;
  while (d.t_s < s.duration_s - 1e-9) {
    step(*s.model, d, inputs);
    const EkfState& f = d.estimate[0].ekf;
    const double error_m = (f.p_W - d.state[0].p_W).head<2>().norm();
    if (f.gps_resets > 0 && j.reset_at_s < 0.0) j.reset_at_s = d.t_s;
    if (j.reset_at_s < 0.0) j.max_error_before_reset_m = std::max(j.max_error_before_reset_m, error_m);
    j.error_at_end_m = error_m;
  }
  j.rejected = d.estimate[0].ekf.rejected[static_cast<std::size_t>(EkfSensor::gps_position)];
  j.resets = d.estimate[0].ekf.gps_resets;
  return j;
}

TEST(Estimator, AGpsJumpIsRejectedByTheGateAndTheTrackIsKept) {
  const JumpTrace j = fly_jump(8.0);
  std::printf("3 s jump: %lld fixes rejected, %lld resets, horizontal error at most %.3f m, %.3f m at the end\n",
              static_cast<long long>(j.rejected), static_cast<long long>(j.resets), j.max_error_before_reset_m,
              j.error_at_end_m);
  EXPECT_GE(j.rejected, 30);  // the 30 fixes measured in the jump, at 10 Hz
  EXPECT_LE(j.rejected, 32);  // and hardly any other
  EXPECT_EQ(j.resets, 0);
  EXPECT_LT(j.max_error_before_reset_m, 0.5);
}

TEST(Estimator, AJumpThatLastsIsBelievedAfterTheResetTimeoutAsPx4Does) {
  const JumpTrace j = fly_jump(1000.0);
  std::printf("lasting jump: reset at %.3f s, the estimate then %.3f m from the truth (the jump is 15 m)\n",
              j.reset_at_s, j.error_at_end_m);
  EXPECT_EQ(j.resets, 1);
  // The last fix fused was measured at 4.9 s; the first more than 7 s after it, measured
  // at 12.0 s, arrives with the receiver's 0.1 s latency in the tick at 12.1 s (the trace
  // reads the time at that tick's end).
  EXPECT_NEAR(j.reset_at_s, 12.101, 1e-9);
  // The filter now follows the receiver: it believes the vehicle 15 m from where it is
  // (less what its GPS drift state has taken of the step since).
  EXPECT_GT(j.error_at_end_m, 10.0);
}

// A CSV file's numbers, row by row, after its header.
std::vector<std::vector<double>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double>& row = rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
  }
  return rows;
}

TEST(Estimator, EstimateCsvHoldsTheFilterAndItsBoundsContainTheTruth) {
  const std::filesystem::path out = test::scratch_dir("estimate_csv");
  LoadOptions options;
  options.overrides = {{"duration_s", "10", "test"}};
  const Scenario s = load_scenario(asset_path("scenarios/stack/figure_eight_ekf.yaml"), options);
  RunRequest request;
  request.out_dir = out;
  const RunReport r = run_scenario(s, request);
  ASSERT_EQ(r.vehicles.front().estimate_file, "estimate.csv");
  EXPECT_EQ(test::read_file(out / "estimate.csv").substr(0, 20), "t,x_est,y_est,z_est,");
  const auto estimate = csv_rows(out / "estimate.csv"), truth = csv_rows(out / "telemetry.csv");
  ASSERT_EQ(estimate.size(), truth.size());
  ASSERT_EQ(estimate.size(), 10001u);
  // Row k holds the filter fed the sensors of tick k - 1: against the truth of row k - 1,
  // each axis of position and velocity inside its three sigmas (99.7 % for a Gaussian).
  int inside = 0, checked = 0;
  for (std::size_t k = 1; k < estimate.size(); ++k) {
    EXPECT_EQ(estimate[k][0], truth[k][0]);
    for (int axis = 0; axis < 6; ++axis) {
      ++checked;
      inside += std::abs(estimate[k][1 + axis] - truth[k - 1][1 + axis]) <= estimate[k][10 + axis] ? 1 : 0;
    }
  }
  std::printf("estimate.csv: %d of %d position and velocity values within 3 sigma (%.2f %%)\n", inside, checked,
              100.0 * inside / checked);
  EXPECT_GE(static_cast<double>(inside) / checked, 0.97);
  // Planned before the run, and absent for a vehicle flying on truth.
  const std::vector<PlannedOutput> planned = planned_outputs(s, out);
  EXPECT_TRUE(std::any_of(planned.begin(), planned.end(), [](const PlannedOutput& p) {
    return p.file.filename() == "estimate.csv";
  }));
  const std::filesystem::path on_truth = test::scratch_dir("estimate_csv_truth");
  request.out_dir = on_truth;
  options.overrides.push_back({"sensors.measurement", "truth", "test"});
  run_scenario(load_scenario(asset_path("scenarios/stack/figure_eight_ekf.yaml"), options), request);
  EXPECT_TRUE(std::filesystem::exists(on_truth / "telemetry.csv"));
  EXPECT_FALSE(std::filesystem::exists(on_truth / "estimate.csv"));
}

}  // namespace
}  // namespace quadsim
