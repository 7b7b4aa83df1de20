#pragma once
// Bullet against the analytical model: the same config, input and initial state run
// through both backends, and the logged trajectories compared tick by tick. With the
// same force model, motor and input on both sides, the gap measures the integrators
// (Bullet's semi-implicit Euler against RK4), so it should shrink linearly with dt.

#include <functional>
#include <span>
#include <vector>

#include "engine/input.hpp"
#include "engine/sim.hpp"

namespace quadsim {

struct DeviationStats {
  double max = 0.0;  // over the common logged samples
  double rms = 0.0;
};

// Deviations at each common logged time.
struct DeviationSeries {
  std::vector<double> t_s;
  std::vector<double> position_m;       // |p_a - p_b| [m]
  std::vector<double> velocity_m_s;     // |v_a - v_b| [m/s]
  std::vector<double> attitude_rad;     // angle of R_a^T R_b [rad]
  std::vector<double> body_rate_rad_s;  // |w_a - w_b| [rad/s]
};

struct TrajectoryDeviation {
  DeviationStats position_m, velocity_m_s, attitude_rad, body_rate_rad_s;
  DeviationSeries series;
};

// Compares two logs sample by sample over their common prefix. Throws
// std::invalid_argument if the logged times differ.
TrajectoryDeviation compare_logs(std::span<const LogRow> a, std::span<const LogRow> b);

struct BackendComparison {
  TrajectoryDeviation deviation;  // a = bullet, b = analytical
  RunStatus bullet_status, analytical_status;
  TelemetryLog bullet_log, analytical_log;
};

// A fresh input source for each run (controllers keep state).
using InputFactory = std::function<InputSource()>;

// Runs config with each backend for duration_s and compares the logs. Start in the air:
// the analytical backend has no ground.
BackendComparison compare_backends(const SimConfig& config, const InputFactory& make_input, double duration_s);

}  // namespace quadsim
