// The `sitl` controller type: a flight controller in another process, in lockstep
// (sitl/link.hpp, docs/sitl.md). Each run opens its own link, so that a suite's or a
// sweep's runs each talk to their firmware from the start.

#include <stdexcept>

#include "quadsim/scenario/config/controller_registry.hpp"
#include "quadsim/sitl/link.hpp"

namespace quadsim {

namespace {

using SitlStack = std::variant<BetaflightLinkParams>;

struct SitlParams {
  SitlStack stack;
  LinkTimeouts timeout;
};

}  // namespace

template <>
struct VariantNames<SitlStack> {
  static constexpr std::string_view tag = "stack";
  static constexpr std::string_view doc = "the flight software: betaflight (docs/sitl.md)";
  static constexpr std::array<std::string_view, 1> names{"betaflight"};
};

namespace {

void describe(Binder& b, SitlParams& p) {
  b.inline_variant(p.stack);
  b(p.timeout, {"timeout", "-", kAny, "how long to wait for the firmware, in wall time"});
}

class BetaflightController final : public Controller {
 public:
  BetaflightController(const BetaflightLinkParams& link, const LinkTimeouts& timeouts, double w_max_rad_s)
      : link_(open(link, timeouts)), w_max_rad_s_(w_max_rad_s) {}

  Command update(const ControllerInput& in) override {
    return Command::rotor_speeds(rotor_speeds_from_motors(link_.exchange(in.t_s, *in.sensors), w_max_rad_s_));
  }
  ControllerCounters counters() const override { return link_.counters().named(); }

 private:
  static BetaflightLink open(const BetaflightLinkParams& link, const LinkTimeouts& timeouts) {
    try {
      return BetaflightLink(link, timeouts);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(std::string("controller (sitl, betaflight): ") + e.what());
    }
  }

  BetaflightLink link_;
  double w_max_rad_s_;
};

}  // namespace

ControllerType sitl_type() {
  return controller_type<SitlParams>(
      "sitl",
      [](const SitlParams& p, const ControllerContext& c) -> std::unique_ptr<Controller> {
        return std::make_unique<BetaflightController>(std::get<BetaflightLinkParams>(p.stack), p.timeout,
                                                      c.airframe.motor.w_max_rad_s);
      },
      "flight software in another process, in lockstep (docs/sitl.md): Betaflight's SITL");
}

}  // namespace quadsim
