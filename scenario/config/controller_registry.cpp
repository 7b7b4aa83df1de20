#include "quadsim/scenario/config/controller_registry.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "quadsim/controllers/cascade.hpp"

namespace quadsim {

void register_builtin_controllers(ControllerRegistry& registry);  // scenario/config/builtin_controllers.cpp

GroupRef ControllerParams::group() {
  if (impl_) return impl_->group();
  GroupRef none;
  none.fields = [] { return Fields{}; };
  return none;
}

ControllerRegistry::ControllerRegistry(std::shared_ptr<const ControllerRegistry> base) : base_(std::move(base)) {
  if (base_) names_ = base_->names_;
}

void ControllerRegistry::add(ControllerType type) {
  const bool plain = !type.name.empty() && std::all_of(type.name.begin(), type.name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
  if (!plain) throw std::invalid_argument("a controller type's name is letters, digits and '_', got '" + type.name + "'");
  if (find(type.name)) throw std::invalid_argument("a controller type '" + type.name + "' is already registered");
  if (!type.default_params || !type.compile) {
    throw std::invalid_argument("controller type '" + type.name + "' needs default_params and compile");
  }
  types_.push_back(std::move(type));
  names_.push_back(types_.back().name);
}

const ControllerType* ControllerRegistry::find(std::string_view name) const {
  if (const ControllerType* below = base_ ? base_->find(name) : nullptr) return below;
  const auto it = std::find_if(types_.begin(), types_.end(), [&](const ControllerType& t) { return t.name == name; });
  return it == types_.end() ? nullptr : &*it;
}

std::shared_ptr<ControllerRegistry> default_controllers() {
  static const std::shared_ptr<ControllerRegistry> registry = [] {
    auto r = std::make_shared<ControllerRegistry>();
    register_builtin_controllers(*r);
    return r;
  }();
  return registry;
}

namespace {

// A Command as the tick's: thrust and body rates through the first-order rate loop on
// the airframe's inertia and the measured body rates.
ControllerOutput output_of(const Command& c, const Eigen::Vector3d& inertia_kg_m2, const Eigen::Vector3d& w_B_rad_s) {
  ControllerOutput out;
  out.commanded = c.commanded;
  switch (c.kind) {
    case Command::Kind::control:
      out.U = c.U;
      break;
    case Command::Kind::rotor_speeds:
      out.kind = CommandKind::rotor_speeds;
      out.w_cmd_rad_s = c.w_cmd_rad_s;
      break;
    case Command::Kind::thrust_rates:
      out.U << c.thrust_N, rate_loop_torque_Nm(inertia_kg_m2, w_B_rad_s, c.w_des_B_rad_s, c.rate_time_constant_s);
      break;
  }
  return out;
}

class FactoryDesign final : public ControllerDesign {
 public:
  FactoryDesign(std::function<std::unique_ptr<Controller>()> make, const ControllerContext& context)
      : make_(std::move(make)), inertia_kg_m2_(context.airframe.inertia_kg_m2) {}

  InputSource input(ReferenceFn reference, std::uint64_t seed) const override {
    const std::shared_ptr<Controller> controller = make_();
    if (!controller) throw std::invalid_argument("a controller factory returned no controller");
    controller->reset(seed);
    return ClosedLoop{std::move(reference),
                      [controller, inertia = inertia_kg_m2_](const ControllerInput& in) {
                        return output_of(controller->update(in), inertia, in.measurement.w_B);
                      },
                      [controller] { return controller->counters(); }};
  }

 private:
  std::function<std::unique_ptr<Controller>()> make_;
  Eigen::Vector3d inertia_kg_m2_;
};

}  // namespace

std::shared_ptr<const ControllerDesign> closed_loop_design(std::function<std::unique_ptr<Controller>()> make,
                                                           const ControllerContext& context) {
  return std::make_shared<FactoryDesign>(std::move(make), context);
}

}  // namespace quadsim
