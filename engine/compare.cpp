#include "engine/compare.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadsim {

namespace {

struct Accumulator {
  double max = 0.0, sum_sq = 0.0;
  void add(double x, std::vector<double>& series) {
    max = std::max(max, x);
    sum_sq += x * x;
    series.push_back(x);
  }
  DeviationStats stats(std::size_t n) const { return {max, n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0}; }
};

RunStatus run_backend(SimConfig config, Backend backend, const InputFactory& make_input, double duration_s,
                      TelemetryLog& log) {
  config.backend = backend;
  const SimModel model = make_model(config);
  SimData data(model);
  InputSource input = make_input();
  RunStatus status = run(model, data, input, {.duration_s = duration_s});
  log = std::move(data.log);
  return status;
}

}  // namespace

TrajectoryDeviation compare_logs(std::span<const LogRow> a, std::span<const LogRow> b) {
  TrajectoryDeviation out;
  Accumulator p, v, att, w;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const RigidBodyState& sa = a[i].state;
    const RigidBodyState& sb = b[i].state;
    if (std::abs(a[i].t_s - b[i].t_s) > 1e-12) throw std::invalid_argument("compare_logs: logged times differ");
    out.series.t_s.push_back(a[i].t_s);
    p.add((sa.p_W - sb.p_W).norm(), out.series.position_m);
    v.add((sa.v_W - sb.v_W).norm(), out.series.velocity_m_s);
    att.add(sa.q_WB.angularDistance(sb.q_WB), out.series.attitude_rad);  // angle of R_a^T R_b
    w.add((sa.w_B - sb.w_B).norm(), out.series.body_rate_rad_s);
  }
  out.position_m = p.stats(n);
  out.velocity_m_s = v.stats(n);
  out.attitude_rad = att.stats(n);
  out.body_rate_rad_s = w.stats(n);
  return out;
}

BackendComparison compare_backends(const SimConfig& config, const InputFactory& make_input, double duration_s) {
  BackendComparison out;
  out.bullet_status = run_backend(config, Backend::bullet, make_input, duration_s, out.bullet_log);
  out.analytical_status = run_backend(config, Backend::analytical, make_input, duration_s, out.analytical_log);
  out.deviation = compare_logs(out.bullet_log, out.analytical_log);
  return out;
}

}  // namespace quadsim
