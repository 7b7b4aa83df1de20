// The `sitl` controller type: a flight controller in another process, in lockstep
// (sitl/link.hpp, docs/sitl.md). Each run opens its own link, so that a suite's or a
// sweep's runs each talk to their firmware from the start.

#include <functional>
#include <stdexcept>

#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/sitl/link.hpp"

namespace quadsim {

namespace {

using SitlStack = std::variant<BetaflightLinkParams, ArduPilotLinkParams, Px4LinkParams>;

struct SitlParams {
  SitlStack stack;
  LinkTimeouts timeout;
};

}  // namespace

template <>
struct VariantNames<SitlStack> {
  static constexpr std::string_view tag = "stack";
  static constexpr std::string_view doc = "the flight software: betaflight, ardupilot or px4 (docs/sitl.md)";
  static constexpr std::array<std::string_view, 3> names{"betaflight", "ardupilot", "px4"};
};

namespace {

void describe(Binder& b, SitlParams& p) {
  b.inline_variant(p.stack);
  b(p.timeout, {"timeout", "-", kAny, "how long to wait for the firmware, in wall time"});
}

// One link per run; each control tick is one exchange, its answer turned into rotor speeds.
template <class Link>
class LinkController final : public Controller {
 public:
  using Answer = decltype(std::declval<Link&>().exchange(0.0, std::declval<const SensorReadings&>()));
  using ToRotors = std::function<RotorVector(const Answer&)>;

  // `make` opens the link (it binds its port): a failure is named with the stack.
  template <class Make>
  LinkController(std::string_view stack, Make make, ToRotors to_rotors)
      : link_(open(stack, make)), to_rotors_(std::move(to_rotors)) {}

  Command update(const ControllerInput& in) override {
    return Command::rotor_speeds(to_rotors_(link_.exchange(in.t_s, *in.sensors)));
  }
  ControllerCounters counters() const override { return link_.counters(); }

 private:
  template <class Make>
  static Link open(std::string_view stack, Make make) {
    try {
      return make();
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("controller (sitl, " + std::string(stack) + "): " + e.what());
    }
  }

  Link link_;
  ToRotors to_rotors_;
};

std::unique_ptr<Controller> make_link(const SitlParams& p, const ControllerContext& c) {
  const std::string_view stack = VariantNames<SitlStack>::names[p.stack.index()];
  // The bridges' motor tables and the shipped firmware configurations are "+" frames.
  if (c.airframe.layout != RotorLayout::plus) {
    throw std::runtime_error("controller (sitl, " + std::string(stack) + "): airframe.layout " +
                             std::string(name_of(c.airframe.layout)) +
                             " has no motor table in the SITL bridges (plus only; docs/sitl.md)");
  }
  const double w_max_rad_s = c.airframe.motor.w_max_rad_s;
  if (const auto* betaflight = std::get_if<BetaflightLinkParams>(&p.stack)) {
    return std::make_unique<LinkController<BetaflightLink>>(
        stack, [&] { return BetaflightLink(*betaflight, p.timeout); },
        [w_max_rad_s](const BetaflightMotors& m) { return rotor_speeds_from_motors(m, w_max_rad_s); });
  }
  if (const auto* ardupilot = std::get_if<ArduPilotLinkParams>(&p.stack)) {
    return std::make_unique<LinkController<ArduPilotLink>>(
        stack, [&] { return ArduPilotLink(*ardupilot, p.timeout); },
        [w_max_rad_s, pwm = *ardupilot](const ArduPilotServo& servo) {
          return rotor_speeds_from_pwm(servo, pwm.pwm_min_us, pwm.pwm_max_us, w_max_rad_s);
        });
  }
  const auto& px4 = std::get<Px4LinkParams>(p.stack);
  return std::make_unique<LinkController<Px4Link>>(
      stack, [&] { return Px4Link(px4, p.timeout, c.control_period_s, c.site_origin); },
      [w_max_rad_s](const std::optional<HilActuatorControls>& controls) {
        return controls ? rotor_speeds_from_controls(*controls, w_max_rad_s) : RotorVector(RotorVector::Zero());
      });
}

}  // namespace

ControllerType sitl_type() {
  ControllerType t = controller_type<SitlParams>(
      "sitl",
      [](const SitlParams& p, const ControllerContext& c) -> std::unique_ptr<Controller> {
        return make_link(p, c);
      },
      "flight software in another process, in lockstep (docs/sitl.md): Betaflight's, ArduPilot's or PX4's SITL");
  t.display = "SITL";
  // ArduPilot's JSON interface takes the state and makes its own GPS, barometer and
  // magnetometer from it (docs/faults.md); Betaflight and PX4 read quadsim's.
  t.simulated_sensors = [](const ControllerParams& p) {
    if (!std::holds_alternative<ArduPilotLinkParams>(p.get<SitlParams>().stack)) return SimulatedSensors{};
    return SimulatedSensors{"ArduPilot's SITL", {"gps", "barometer", "magnetometer"}};
  };
  return t;
}

}  // namespace quadsim
