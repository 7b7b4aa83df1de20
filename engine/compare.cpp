#include "quadsim/engine/compare.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadsim {

DeviationSample deviation(double t_s, int vehicle, const RigidBodyState& a, const RigidBodyState& b) {
  return {t_s,
          vehicle,
          (a.p_W - b.p_W).norm(),
          (a.v_W - b.v_W).norm(),
          a.q_WB.angularDistance(b.q_WB),  // angle of R_a^T R_b
          (a.w_B - b.w_B).norm()};
}

void DeviationAccumulator::Stat::add(double x) {
  max = std::max(max, x);
  sum_sq += x * x;
}

DeviationStats DeviationAccumulator::Stat::stats(std::size_t n) const {
  return {max, n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0};
}

void DeviationAccumulator::add(const DeviationSample& s) {
  position_.add(s.position_m);
  velocity_.add(s.velocity_m_s);
  attitude_.add(s.attitude_rad);
  body_rate_.add(s.body_rate_rad_s);
  ++n_;
}

TrajectoryDeviation DeviationAccumulator::result() const {
  return {position_.stats(n_), velocity_.stats(n_), attitude_.stats(n_), body_rate_.stats(n_), n_};
}

namespace {

struct Side {
  const SimModel& model;
  SimData data;
  std::vector<InputSource> inputs;
  bool running = true;

  Side(const SimModel& m, std::vector<InputSource> in) : model(m), data(m), inputs(std::move(in)) {}
  void advance(std::int64_t end_tick) {
    if (!running) return;
    step(model, data, inputs);
    running = data.status.reason == StopReason::none && data.tick < end_tick;
  }
  RunStatus final_status() const {
    if (data.status.reason != StopReason::none) return data.status;
    return {StopReason::duration, data.t_s, "duration reached"};
  }
};

}  // namespace

BackendComparison compare_backends(const SimModel& bullet, const SimModel& analytical, const InputFactory& make_inputs,
                                   double duration_s, int compare_every_ticks, const DeviationSink& sink) {
  if (bullet.dt_s != analytical.dt_s) throw std::invalid_argument("compare_backends: the models' physics rates differ");
  Side a(bullet, make_inputs()), b(analytical, make_inputs());
  std::vector<DeviationAccumulator> accumulators(static_cast<std::size_t>(bullet.vehicle_count()));
  const auto compare = [&] {
    for (int v = 0; v < bullet.vehicle_count(); ++v) {
      const auto i = static_cast<std::size_t>(v);
      const DeviationSample s = deviation(a.data.t_s, v, a.data.state[i], b.data.state[i]);
      accumulators[i].add(s);
      if (sink) sink(s);
    }
  };
  const std::int64_t end_tick = ticks_in(bullet, duration_s);
  a.running = b.running = end_tick > 0;
  compare();
  BackendComparison out;
  while (a.running || b.running) {
    const bool both = a.running && b.running;
    a.advance(end_tick);
    b.advance(end_tick);
    const auto touch = std::find_if(a.data.contacts.begin(), a.data.contacts.end(),
                                    [](const ContactEvent& e) { return e.other_vehicle >= 0; });
    if (touch != a.data.contacts.end()) {
      out.vehicle_contact = *touch;
      break;
    }
    if (both && a.data.tick % compare_every_ticks == 0) compare();
  }
  for (const DeviationAccumulator& acc : accumulators) out.deviation.push_back(acc.result());
  out.bullet_status = a.final_status();
  out.analytical_status = b.final_status();
  if (out.vehicle_contact) {
    const ContactEvent& e = *out.vehicle_contact;
    out.bullet_status = out.analytical_status = {
        StopReason::contact, e.t_s,
        bullet.body_name(bullet.vehicle_body_id(e.vehicle)) + " touched " + e.other + " on Bullet: compared until then"};
  }
  return out;
}

}  // namespace quadsim
