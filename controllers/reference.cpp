#include "quadsim/controllers/reference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "quadsim/controllers/min_snap.hpp"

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

// d^n/dt^n of amplitude sin(w t + phase) at arg = w t + phase: amplitude w^n sin(arg + n pi/2).
double sine_derivative(double amplitude, double w_rad_s, double arg_rad, int order) {
  return amplitude * std::pow(w_rad_s, order) * std::sin(arg_rad + order * std::numbers::pi / 2.0);
}

// The time derivatives of order 1 to 4, for feed-forward: a step's jump and a ramp's
// corners are impulses no controller can follow, so they count as zero.
struct RateVisitor {
  double t;
  int order;  // 1 to 4
  double operator()(double) const { return 0.0; }
  double operator()(const StepSignal&) const { return 0.0; }
  double operator()(const SineSignal& s) const {
    return sine_derivative(s.amplitude, s.frequency_rad_s, s.frequency_rad_s * t + s.phase_rad, order);
  }
  double operator()(const RampSignal& s) const {
    const bool moving = t > s.t_start_s && t < s.t_end_s;
    return order == 1 && moving ? (s.final - s.initial) / (s.t_end_s - s.t_start_s) : 0.0;
  }
};

double rate(const ScalarSignal& signal, double t, int order) { return std::visit(RateVisitor{t, order}, signal); }

// The reference's velocity, acceleration, jerk and snap from derivative(order), W.
template <class Derivative>
void feed_forward(Reference& r, Derivative&& derivative) {
  r.v_W = derivative(1);
  r.a_W = derivative(2);
  r.j_W = derivative(3);
  r.s_W = derivative(4);
}

Reference position_reference(const Eigen::Vector3d& p_W, double psi) {
  Reference r;
  r.p_W = p_W;
  r.psi_rad = psi;
  r.eta_d.z() = psi;
  return r;
}

MinSnapTrajectory trajectory_of(const MinSnapReference& m) {
  std::vector<Eigen::Vector3d> points;
  for (const MinSnapPoint& p : m.points) points.push_back(p.p_W_m);
  return MinSnapTrajectory(points, segment_times_s(points, m.speed_m_s, m.min_segment_s), m.t_start_s);
}

Reference on_trajectory(const MinSnapTrajectory& trajectory, double psi, double t) {
  Reference r = position_reference(trajectory.derivative(t, 0), psi);
  feed_forward(r, [&](int order) { return trajectory.derivative(t, order); });
  return r;
}

struct ReferenceVisitor {
  double t;

  Reference operator()(const MinSnapReference& m) const { return on_trajectory(trajectory_of(m), m.psi_rad, t); }

  Reference operator()(const AxisReference& a) const {
    Reference r = position_reference({evaluate(a.x, t), evaluate(a.y, t), evaluate(a.z, t)}, evaluate(a.psi, t));
    feed_forward(r, [&](int order) { return Eigen::Vector3d(rate(a.x, t, order), rate(a.y, t, order), rate(a.z, t, order)); });
    r.psi_rate_rad_s = rate(a.psi, t, 1);
    r.psi_accel_rad_s2 = rate(a.psi, t, 2);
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
      if (t < t_leave) return position_reference(a.p_W_m, a.psi_rad);
      const double travel_s = w.travel_speed_m_s > 0.0 ? (b.p_W_m - a.p_W_m).norm() / w.travel_speed_m_s : 0.0;
      if (t < t_leave + travel_s) {
        const double f = (t - t_leave) / travel_s;
        return position_reference(a.p_W_m + f * (b.p_W_m - a.p_W_m), a.psi_rad + f * (b.psi_rad - a.psi_rad));
      }
      t_seg = t_leave + travel_s;
    }
    return position_reference(w.waypoints.back().p_W_m, w.waypoints.back().psi_rad);
  }

  Reference operator()(const CircleReference& c) const {
    return (*this)(HelixReference{c.center_W_m, c.radius_m, c.angular_rate_rad_s, c.phase_rad, 0.0, c.t_start_s, c.psi_rad});
  }

  Reference operator()(const HelixReference& h) const {
    const double s = std::max(t - h.t_start_s, 0.0);
    const double a = h.phase_rad + h.angular_rate_rad_s * s;
    const Eigen::Vector3d offset(h.radius_m * std::cos(a), h.radius_m * std::sin(a), h.climb_rate_m_s * s);
    Reference r = position_reference(h.center_W_m + offset, h.psi_rad);
    if (t < h.t_start_s) return r;  // held before the start
    const double w = h.angular_rate_rad_s, half_pi = std::numbers::pi / 2.0;
    feed_forward(r, [&](int order) {
      return Eigen::Vector3d(sine_derivative(h.radius_m, w, a + half_pi, order), sine_derivative(h.radius_m, w, a, order),
                             order == 1 ? h.climb_rate_m_s : 0.0);
    });
    return r;
  }

  Reference operator()(const FigureEightReference& f) const {
    const double wt = f.angular_rate_rad_s * std::max(t - f.t_start_s, 0.0);
    const double a = f.half_width_m, w = f.angular_rate_rad_s;
    Reference r = position_reference(
        f.center_W_m + Eigen::Vector3d(a * std::sin(wt), 0.5 * a * std::sin(2.0 * wt), 0.0), f.psi_rad);
    if (t < f.t_start_s) return r;  // held before the start
    feed_forward(r, [&](int order) {
      return Eigen::Vector3d(sine_derivative(a, w, wt, order), sine_derivative(0.5 * a, 2.0 * w, 2.0 * wt, order), 0.0);
    });
    return r;
  }
};

}  // namespace

double evaluate(const ScalarSignal& signal, double t) { return std::visit(SignalVisitor{t}, signal); }

Reference reference_at(const ReferenceSpec& spec, double t) { return std::visit(ReferenceVisitor{t}, spec); }

std::function<Reference(double t_s)> reference_function(const ReferenceSpec& spec) {
  if (const auto* m = std::get_if<MinSnapReference>(&spec)) {
    return [trajectory = std::make_shared<const MinSnapTrajectory>(trajectory_of(*m)), psi = m->psi_rad](double t) {
      return on_trajectory(*trajectory, psi, t);
    };
  }
  return [spec](double t) { return reference_at(spec, t); };
}

void describe(Binder& b, StepSignal& s) {
  b(s.t_s, {"t_s", "s", kAny, "the step's time", Presence::required});
  b(s.initial, {"initial", "", kAny, "before t_s"});
  b(s.final, {"final", "", kAny, "from t_s on", Presence::required});
}

void describe(Binder& b, SineSignal& s) {
  b(s.amplitude, {"amplitude", "", kAny, "", Presence::required});
  b(s.frequency_rad_s, {"frequency_rad_s", "rad/s", kAny, "", Presence::required});
  b(s.phase_rad, {"phase_rad", "rad"});
  b(s.offset, {"offset"});
}

void describe(Binder& b, RampSignal& s) {
  b(s.t_start_s, {"t_start_s", "s", kAny, "", Presence::required});
  b(s.t_end_s, {"t_end_s", "s", kAny, "> t_start_s", Presence::required});
  b(s.initial, {"initial", "", kAny, "before t_start_s"});
  b(s.final, {"final", "", kAny, "after t_end_s", Presence::required});
}

void describe(Binder& b, AxisReference& a) {
  b(a.x, {"x", "m", kAny, "a number or a signal"});
  b(a.y, {"y", "m", kAny, "a number or a signal"});
  b(a.z, {"z", "m", kAny, "a number or a signal"});
  b(a.psi, {"psi", "rad", kAny, "a number or a signal"});
  b(a.phi, {"phi", "rad", kAny, "tracked with attitude_direct"});
  b(a.theta, {"theta", "rad", kAny, "tracked with attitude_direct"});
  b(a.attitude_direct, {"attitude_direct", "-", kAny, "true: track phi, theta, psi directly, hold z"});
}

void describe(Binder& b, Waypoint& w) {
  b(w.p_W_m, {"p_W_m", "m", kAny, "", Presence::required});
  b(w.psi_rad, {"psi_rad", "rad"});
  b(w.dwell_s, {"dwell_s", "s", kNonNegative, "how long it is held", Presence::required});
}

void describe(Binder& b, MinSnapPoint& p) { b(p.p_W_m, {"p_W_m", "m", kAny, "", Presence::required}); }

void describe(Binder& b, MinSnapReference& m) {
  b(m.points, {"points", "", kAny, "at least two, passed through in order", Presence::required});
  b(m.speed_m_s, {"speed_m_s", "m/s", kPositive, "each segment's time: its straight length at this speed"});
  b(m.min_segment_s, {"min_segment_s", "s", kPositive, "the shortest segment time"});
  b(m.t_start_s, {"t_start_s", "s", kAny, "when it leaves the first point"});
  b(m.psi_rad, {"psi_rad", "rad", kAny, "held yaw"});
}

void describe(Binder& b, WaypointReference& w) {
  b(w.waypoints, {"waypoints", "", kAny, "at least one", Presence::required});
  b(w.travel_speed_m_s, {"travel_speed_m_s", "m/s", kNonNegative, "0: jump"});
  b(w.t_start_s, {"t_start_s", "s"});
}

namespace {

template <class Round>
void describe_round(Binder& b, Round& r) {
  b(r.center_W_m, {"center_W_m", "m", kAny, "", Presence::required});
  b(r.radius_m, {"radius_m", "m", kPositive, "", Presence::required});
  b(r.angular_rate_rad_s, {"angular_rate_rad_s", "rad/s", kAny, "", Presence::required});
  b(r.phase_rad, {"phase_rad", "rad"});
  b(r.t_start_s, {"t_start_s", "s"});
  b(r.psi_rad, {"psi_rad", "rad", kAny, "the held yaw"});
}

}  // namespace

void describe(Binder& b, CircleReference& c) { describe_round(b, c); }

void describe(Binder& b, HelixReference& h) {
  describe_round(b, h);
  b(h.climb_rate_m_s, {"climb_rate_m_s", "m/s", kAny, "", Presence::required});
}

void describe(Binder& b, FigureEightReference& f) {
  b(f.center_W_m, {"center_W_m", "m", kAny, "", Presence::required});
  b(f.half_width_m, {"half_width_m", "m", kPositive, "", Presence::required});
  b(f.angular_rate_rad_s, {"angular_rate_rad_s", "rad/s", kAny, "", Presence::required});
  b(f.t_start_s, {"t_start_s", "s"});
  b(f.psi_rad, {"psi_rad", "rad", kAny, "the held yaw"});
}

namespace {

void validate_signal(const ScalarSignal& signal, std::string_view axis) {
  const auto* ramp = std::get_if<RampSignal>(&signal);
  if (!ramp || ramp->t_end_s > ramp->t_start_s) return;
  std::ostringstream why;
  why << "must be > " << ramp->t_start_s << " (got " << ramp->t_end_s << ")";
  throw ConfigError(FieldPath() / axis / "t_end_s", why.str());
}

}  // namespace

void validate(const ReferenceSpec& spec) {
  std::visit([](const auto& r) { check_fields(r); }, spec);
  if (const auto* a = std::get_if<AxisReference>(&spec)) {
    validate_signal(a->x, "x");
    validate_signal(a->y, "y");
    validate_signal(a->z, "z");
    validate_signal(a->psi, "psi");
    validate_signal(a->phi, "phi");
    validate_signal(a->theta, "theta");
  }
  const auto* w = std::get_if<WaypointReference>(&spec);
  if (w && w->waypoints.empty()) throw ConfigError(FieldPath() / "waypoints", "must list at least one waypoint");
  const auto* m = std::get_if<MinSnapReference>(&spec);
  if (m && m->points.size() < 2) throw ConfigError(FieldPath() / "points", "must list at least two points");
}

}  // namespace quadsim
