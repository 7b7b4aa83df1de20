#include "quadsim/controllers/fuzzy_controller.hpp"

#include <array>
#include <stdexcept>

namespace quadsim {

double rule_output(const FuzzyChannel& ch, double error, double rate) {
  const std::array<double, 2> x{error, rate};
  return evaluate(ch.system, x);
}

double channel_command(const FuzzyChannel& ch, double error, double rate) {
  return ch.output.gain * (rule_output(ch, error, rate) - ch.output.neutral);
}

namespace {

const FuzzyChannel& channel(Channel ch, const FuzzyConfig& c) {
  switch (ch) {
    case Channel::x:
      return c.x;
    case Channel::y:
      return c.y;
    case Channel::z:
      return c.z;
    case Channel::phi:
      return c.phi;
    case Channel::theta:
      return c.theta;
    case Channel::psi:
      break;
  }
  return c.psi;
}

double grid_value(const GridAxis& a, int i) { return a.min + (a.max - a.min) * i / (a.samples - 1); }

}  // namespace

void describe(Binder& b, OutputScale& o) {
  b(o.neutral, {"neutral", "table units", kAny, "the rule output that commands nothing", Presence::required});
  b(o.gain, {"gain", "[rad], [N] or [N m] per unit", kAny, "command = gain (y - neutral)", Presence::required});
}

ControlInput fuzzy_step(const Reference& ref, const FlightMeasurement& meas, FuzzyState& /*state*/,
                        const FuzzyConfig& config, double /*dt_s*/, AttitudeCommand* commanded) {
  const auto law = [&](Channel ch, double error, double rate) {
    return channel_command(channel(ch, config), error, rate);
  };
  return cascade_step<RateFeedback::used>(ref, meas, config.model, config.limits, law, commanded);
}

void write_control_surface_csv(std::ostream& out, const FuzzyChannel& ch, const GridAxis& error, const GridAxis& rate) {
  if (error.samples < 2 || rate.samples < 2) throw std::invalid_argument("a surface grid needs >= 2 samples per axis");
  out << "error,rate,output\n";
  for (int i = 0; i < error.samples; ++i)
    for (int j = 0; j < rate.samples; ++j) {
      const double e = grid_value(error, i), r = grid_value(rate, j);
      out << e << ',' << r << ',' << rule_output(ch, e, r) << '\n';
    }
}

}  // namespace quadsim
