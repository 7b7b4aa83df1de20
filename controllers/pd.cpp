#include "quadsim/controllers/pd.hpp"

namespace quadsim {

void describe(Binder& b, LoopDesign& l) {
  b(l.poles_rad_s, {"poles_rad_s", "rad/s", kPositive, "[slow, fast], slow <= fast: the closed-loop poles", Presence::required});
  b(l.derivative_filter_rad_s, {"derivative_filter_rad_s", "rad/s", kPositive, "N of D(s) = N s / (s + N)",
                                Presence::required});
}

void describe(Binder& b, PdLoops& l) {
  b(l.x, {"x", "", kAny, "", Presence::required});
  b(l.y, {"y", "", kAny, "", Presence::required});
  b(l.z, {"z", "", kAny, "", Presence::required});
  b(l.phi, {"phi", "", kAny, "", Presence::required});
  b(l.theta, {"theta", "", kAny, "", Presence::required});
  b(l.psi, {"psi", "", kAny, "", Presence::required});
}

void describe(Binder& b, PdDesign& d) {
  b(d.loops, {"loops", "", kAny, "each loop's poles and derivative filter", Presence::required});
  b(d.limits, {"limits"});
}

void validate(const PdDesign& d) {
  check_fields(d);
  const std::pair<const char*, const LoopDesign*> loops[] = {{"x", &d.loops.x},     {"y", &d.loops.y},
                                                             {"z", &d.loops.z},     {"phi", &d.loops.phi},
                                                             {"theta", &d.loops.theta}, {"psi", &d.loops.psi}};
  for (const auto& [name, loop] : loops) {
    if (loop->poles_rad_s[1] < loop->poles_rad_s[0]) {
      throw ConfigError(FieldPath() / "loops" / name / "poles_rad_s", "must be [slow, fast] with slow <= fast");
    }
  }
}

PdGains pd_gains_from_poles(const SecondOrderPlant& plant, const LoopDesign& loop) {
  const double a = loop.slow_rad_s(), b = loop.fast_rad_s();
  return {plant.J * a * b / plant.beta, (plant.J * (a + b) - plant.c) / plant.beta, loop.derivative_filter_rad_s};
}

PdConfig pd_config_from_design(const PdDesign& d, const AirframeParams& af, double g) {
  const double m = af.mass_kg;
  const Eigen::Vector3d& I = af.inertia_kg_m2;
  const Eigen::Vector3d& D = af.linear_drag_kg_s;
  PdConfig c;
  c.x = pd_gains_from_poles({1.0, D.x() / m, g}, d.loops.x);
  c.y = pd_gains_from_poles({1.0, D.y() / m, g}, d.loops.y);
  c.z = pd_gains_from_poles({m, D.z(), 1.0}, d.loops.z);
  c.phi = pd_gains_from_poles({I.x(), 0.0, 1.0}, d.loops.phi);
  c.theta = pd_gains_from_poles({I.y(), 0.0, 1.0}, d.loops.theta);
  c.psi = pd_gains_from_poles({I.z(), 0.0, 1.0}, d.loops.psi);
  c.limits = d.limits;
  c.model = {m, g};
  return c;
}

namespace {

struct ChannelRefs {
  const PdGains& gains;
  FilteredDerivative& filter;
};

ChannelRefs channel(Channel ch, PdState& s, const PdConfig& c) {
  switch (ch) {
    case Channel::x:
      return {c.x, s.x};
    case Channel::y:
      return {c.y, s.y};
    case Channel::z:
      return {c.z, s.z};
    case Channel::phi:
      return {c.phi, s.phi};
    case Channel::theta:
      return {c.theta, s.theta};
    case Channel::psi:
      break;
  }
  return {c.psi, s.psi};
}

}  // namespace

ControlInput pd_step(const Reference& ref, const FlightMeasurement& meas, PdState& state, const PdConfig& config,
                     double dt, AttitudeCommand* commanded) {
  // Eq. (41): u = kp e + kd e', e' from the N-filter on the error (the measured rate is
  // deliberately unused: the paper's PD has six feedback signals, not twelve).
  const auto law = [&](Channel ch, double error, double /*feedback_rate*/) {
    const ChannelRefs r = channel(ch, state, config);
    return r.gains.kp * error + r.gains.kd * filtered_derivative(r.filter, error, r.gains.derivative_filter_rad_s, dt);
  };
  return cascade_step<RateFeedback::unused>(ref, meas, config.model, config.limits, law, commanded);
}

}  // namespace quadsim
