#include "quadsim/controllers/reference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace quadsim {

namespace {

struct SignalVisitor {
  double t;
  double operator()(double constant) const { return constant; }
  double operator()(const StepSignal& s) const { return t < s.t_s ? s.initial : s.final; }
  double operator()(const SineSignal& s) const {
    return s.offset + s.amplitude * std::sin(s.frequency_rad_s * t + s.phase_rad);
  }
  double operator()(const RampSignal& s) const {
    if (t <= s.t_start_s) return s.initial;
    if (t >= s.t_end_s) return s.final;
    return s.initial + (s.final - s.initial) * (t - s.t_start_s) / (s.t_end_s - s.t_start_s);
  }
};

Reference position_reference(const Eigen::Vector3d& p_W, double psi) {
  Reference r;
  r.p_W = p_W;
  r.psi_rad = psi;
  r.eta_d.z() = psi;
  return r;
}

struct ReferenceVisitor {
  double t;

  Reference operator()(const AxisReference& a) const {
    Reference r = position_reference({evaluate(a.x, t), evaluate(a.y, t), evaluate(a.z, t)}, evaluate(a.psi, t));
    r.attitude_direct = a.attitude_direct;
    r.eta_d = {evaluate(a.phi, t), evaluate(a.theta, t), r.psi_rad};
    return r;
  }

  Reference operator()(const WaypointReference& w) const {
    if (w.waypoints.empty()) throw std::invalid_argument("a waypoint reference needs at least one waypoint");
    double t_seg = w.t_start_s;  // start of the current waypoint's dwell
    for (std::size_t i = 0; i + 1 < w.waypoints.size(); ++i) {
      const Waypoint& a = w.waypoints[i];
      const Waypoint& b = w.waypoints[i + 1];
      const double t_leave = t_seg + a.dwell_s;
      if (t < t_leave) return position_reference(a.p_W, a.psi_rad);
      const double travel_s = w.travel_speed_m_s > 0.0 ? (b.p_W - a.p_W).norm() / w.travel_speed_m_s : 0.0;
      if (t < t_leave + travel_s) {
        const double f = (t - t_leave) / travel_s;
        return position_reference(a.p_W + f * (b.p_W - a.p_W), a.psi_rad + f * (b.psi_rad - a.psi_rad));
      }
      t_seg = t_leave + travel_s;
    }
    return position_reference(w.waypoints.back().p_W, w.waypoints.back().psi_rad);
  }

  Reference operator()(const HelixReference& h) const {
    const double s = std::max(t - h.t_start_s, 0.0);
    const double a = h.phase_rad + h.angular_rate_rad_s * s;
    const Eigen::Vector3d offset(h.radius_m * std::cos(a), h.radius_m * std::sin(a), h.climb_rate_m_s * s);
    return position_reference(h.center_W + offset, h.psi_rad);
  }

  Reference operator()(const FigureEightReference& f) const {
    const double wt = f.angular_rate_rad_s * std::max(t - f.t_start_s, 0.0);
    const double a = f.half_width_m;
    return position_reference(f.center_W + Eigen::Vector3d(a * std::sin(wt), 0.5 * a * std::sin(2.0 * wt), 0.0),
                              f.psi_rad);
  }
};

}  // namespace

double evaluate(const ScalarSignal& signal, double t) { return std::visit(SignalVisitor{t}, signal); }

HelixReference circle(const Eigen::Vector3d& center_W, double radius_m, double angular_rate_rad_s, double t_start_s) {
  HelixReference h;
  h.center_W = center_W;
  h.radius_m = radius_m;
  h.angular_rate_rad_s = angular_rate_rad_s;
  h.t_start_s = t_start_s;
  return h;
}

Reference reference_at(const ReferenceSpec& spec, double t) { return std::visit(ReferenceVisitor{t}, spec); }

}  // namespace quadsim
