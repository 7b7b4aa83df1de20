#include "quadsim/controllers/pd.hpp"

namespace quadsim {

PdGains pd_gains_from_poles(const SecondOrderPlant& plant, const LoopDesign& loop) {
  const double a = loop.slow_rad_s, b = loop.fast_rad_s;
  return {plant.J * a * b / plant.beta, (plant.J * (a + b) - plant.c) / plant.beta, loop.derivative_filter_rad_s};
}

PdConfig pd_config_from_design(const PdDesign& d, const AirframeParams& af, double g) {
  const double m = af.mass_kg;
  const Eigen::Vector3d& I = af.inertia_kg_m2;
  const Eigen::Vector3d& D = af.linear_drag_kg_s;
  PdConfig c;
  c.x = pd_gains_from_poles({1.0, D.x() / m, g}, d.x);
  c.y = pd_gains_from_poles({1.0, D.y() / m, g}, d.y);
  c.z = pd_gains_from_poles({m, D.z(), 1.0}, d.z);
  c.phi = pd_gains_from_poles({I.x(), 0.0, 1.0}, d.phi);
  c.theta = pd_gains_from_poles({I.y(), 0.0, 1.0}, d.theta);
  c.psi = pd_gains_from_poles({I.z(), 0.0, 1.0}, d.psi);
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
                     double dt) {
  // Eq. (41): u = kp e + kd e', e' from the N-filter on the error (the measured rate is
  // deliberately unused: the paper's PD has six feedback signals, not twelve).
  const auto law = [&](Channel ch, double error, double /*feedback_rate*/) {
    const ChannelRefs r = channel(ch, state, config);
    return r.gains.kp * error + r.gains.kd * filtered_derivative(r.filter, error, r.gains.derivative_filter_rad_s, dt);
  };
  return cascade_step<RateFeedback::unused>(ref, meas, config.model, config.limits, law);
}

}  // namespace quadsim
