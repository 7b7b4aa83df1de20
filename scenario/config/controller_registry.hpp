#pragma once
// Who flies a vehicle, found by name (docs/controllers.md, "Your own controller"). A
// scenario's `controller: {type: NAME, ...}` names a type in a registry; the built-in
// `pd`, `fuzzy`, `open_loop`, `cascaded_pid` and `se3` are registered the way a user's controller is. A type
// declares its parameters as typed fields (fields/fields.hpp), so their keys are read,
// overridden, validated and documented like every other key, and it compiles them once
// per scenario into a design that every run of it starts from, fresh.
//
//   struct PidParams { double kp = 2.0; ... };
//   void describe(Binder& b, PidParams& p) { b(p.kp, {"kp", "1/s", kPositive, "..."}); ... }
//   class Pid final : public Controller { ... Command update(const ControllerInput& in) override; };
//
//   register_controller<PidParams>("pid", [](const PidParams& p, const ControllerContext& c) {
//     return std::make_unique<Pid>(p, c);
//   });
//
// Register before loading the scenarios that name the type, from one thread.

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "quadsim/engine/input.hpp"
#include "quadsim/fields/fields.hpp"
#include "quadsim/models/airframe.hpp"
#include "quadsim/models/earth.hpp"

namespace quadsim {

// A type's parameters, whatever their struct: copied by value, bound as fields.
class ControllerParams {
 public:
  ControllerParams() = default;
  template <Mapping P>
  explicit ControllerParams(P params) : impl_(std::make_unique<Held<P>>(std::move(params))) {}
  ControllerParams(const ControllerParams& other) : impl_(other.impl_ ? other.impl_->clone() : nullptr) {}
  ControllerParams& operator=(const ControllerParams& other) {
    impl_ = other.impl_ ? other.impl_->clone() : nullptr;
    return *this;
  }
  ControllerParams(ControllerParams&&) noexcept = default;
  ControllerParams& operator=(ControllerParams&&) noexcept = default;

  // The parameters as a mapping (no fields for none).
  GroupRef group();
  // The parameters as their own struct; std::bad_cast for another.
  template <class P>
  const P& get() const {
    return dynamic_cast<const Held<P>&>(*impl_).value;
  }

 private:
  struct Base {
    virtual ~Base() = default;
    virtual std::unique_ptr<Base> clone() const = 0;
    virtual GroupRef group() = 0;
  };
  template <class P>
  struct Held final : Base {
    explicit Held(P p) : value(std::move(p)) {}
    std::unique_ptr<Base> clone() const override { return std::make_unique<Held>(value); }
    GroupRef group() override { return group_of(value); }
    P value;
  };
  std::unique_ptr<Base> impl_;
};

// What a controller is compiled for: the airframe it flies (as the scenario gives it), the
// gravity, the control period and which vehicle of the scenario it is.
struct ControllerContext {
  AirframeParams airframe;
  double gravity_m_s2 = 9.81;     // [m/s^2]
  double control_period_s = 0.0;  // [s]
  int vehicle = 0;
  Geodetic site_origin;           // W's origin on Earth (world.site), for geodetic truth
};

// What every run of one vehicle's controller starts from: the compiled parameters.
class ControllerDesign {
 public:
  virtual ~ControllerDesign() = default;
  // One run's input, with fresh state: a closed loop on `reference`, or an open-loop
  // table. `seed` is the run's (a controller may draw its own noise from it).
  virtual InputSource input(ReferenceFn reference, std::uint64_t seed) const = 0;
  // The rotor speeds a vehicle starts at when the scenario leaves them out: none for
  // hover, or (open loop) the table's first speeds.
  virtual std::optional<RotorVector> initial_rotor_speeds_rad_s() const { return std::nullopt; }
  // Whether it follows the scenario's reference (an open-loop table does not).
  virtual bool follows_reference() const { return true; }
};

// Who simulates which sensors itself ("ArduPilot's SITL"; fault_sensor()'s names).
struct SimulatedSensors {
  std::string by;
  std::vector<std::string_view> sensors;
};

struct ControllerType {
  std::string name;
  std::string doc;  // one line: docs/controllers.md and `quadsim check --help`
  // How videos, plots and reports name it ("PD" for pd); the name if empty. Read it
  // through display_name(), the one place the fallback is made.
  std::string display;
  std::function<ControllerParams()> default_params;
  // Checks the parameters beyond their fields' ranges (against each other, the airframe)
  // and compiles them. Throws ConfigError naming a field relative to the controller's
  // mapping ("config.loops.z.poles_rad_s").
  std::function<std::shared_ptr<const ControllerDesign>(const ControllerParams&, const ControllerContext&)> compile;
  // The sensors it simulates itself from the truth instead of reading quadsim's (ArduPilot's
  // SITL: its GPS, barometer and magnetometer): a fault of one of them would not reach it,
  // and is refused. Empty: none.
  std::function<SimulatedSensors(const ControllerParams&)> simulated_sensors;
};

// The type's display name: `display`, else its name.
inline const std::string& display_name(const ControllerType& type) { return type.display.empty() ? type.name : type.display; }

// Controller types by name, over a base registry (the built-ins, then a caller's own).
class ControllerRegistry {
 public:
  explicit ControllerRegistry(std::shared_ptr<const ControllerRegistry> base = nullptr);
  // Adds a type; throws std::invalid_argument if the name is taken here or below, or is
  // not letters, digits and '_'.
  void add(ControllerType type);
  const ControllerType* find(std::string_view name) const;
  // Every type's name: the base's, then this one's.
  std::span<const std::string_view> names() const { return names_; }

 private:
  std::shared_ptr<const ControllerRegistry> base_;
  std::deque<ControllerType> types_;  // stable: names_ views their names
  std::vector<std::string_view> names_;
};

// The process's registry: the built-ins (pd, fuzzy, open_loop, cascaded_pid, se3) and every type that
// register_controller() added. Scenarios read without a registry of their own use it.
std::shared_ptr<ControllerRegistry> default_controllers();

// A user's controller: what it reads and what it commands.
struct Command {
  enum class Kind { control, rotor_speeds, thrust_rates };
  Kind kind = Kind::control;
  ControlInput U = ControlInput::Zero();                    // control: [N, N m, N m, N m]
  RotorVector w_cmd_rad_s = RotorVector::Zero();            // rotor_speeds [rad/s]
  double thrust_N = 0.0;                                    // thrust_rates: collective thrust [N]
  Eigen::Vector3d w_des_B_rad_s = Eigen::Vector3d::Zero();  // thrust_rates: body rates [rad/s]
  // thrust_rates: the first-order body-rate loop's time constant [s] (controllers/cascade.hpp).
  double rate_time_constant_s = 0.05;
  AttitudeCommand commanded = {};  // the attitude its outer loops asked for, if any: logged

  static Command control(const ControlInput& U) { return {.kind = Kind::control, .U = U}; }
  static Command rotor_speeds(const RotorVector& w) { return {.kind = Kind::rotor_speeds, .w_cmd_rad_s = w}; }
  static Command thrust_rates(double thrust_N, const Eigen::Vector3d& w_des_B_rad_s) {
    return {.kind = Kind::thrust_rates, .thrust_N = thrust_N, .w_des_B_rad_s = w_des_B_rad_s};
  }
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Called once before a run with the run's seed (a controller that draws noise of its
  // own seeds it from this, so that reruns give the same bytes).
  virtual void reset(std::uint64_t /*seed*/) {}
  // Called on every control tick with the set point, the measurement (the scenario's
  // sensors.measurement) and every sensor's latest reading. Throws ControllerLost
  // (engine/input.hpp) when another process that computes the command stopped answering.
  virtual Command update(const ControllerInput& input) = 0;
  // What it counted of itself over the run, for summary.json (a SITL link's packets).
  virtual ControllerCounters counters() const { return {}; }
};

template <class P>
using ControllerFactory = std::function<std::unique_ptr<Controller>(const P& params, const ControllerContext& context)>;

// The closed-loop design of a factory: each run gets a controller it makes, reset with the
// run's seed, whose commands become the tick's (thrust and rates through the body-rate
// loop, on the airframe's inertia).
std::shared_ptr<const ControllerDesign> closed_loop_design(std::function<std::unique_ptr<Controller>()> make,
                                                           const ControllerContext& context);

// A type from a parameter struct and a factory. The parameters' fields are checked
// against their ranges when a scenario compiles; a `validate(const P&)` found beside P
// (throwing ConfigError) checks the rest.
template <Mapping P>
ControllerType controller_type(std::string name, ControllerFactory<P> make, std::string doc = "") {
  ControllerType t;
  t.name = std::move(name);
  t.doc = std::move(doc);
  t.default_params = [] { return ControllerParams(P{}); };
  t.compile = [make](const ControllerParams& params, const ControllerContext& context) {
    const P& p = params.get<P>();
    if constexpr (requires { validate(p); }) validate(p);
    return closed_loop_design([make, p, context] { return make(p, context); }, context);
  };
  return t;
}

template <Mapping P>
void register_controller(std::string name, ControllerFactory<P> make, std::string doc = "") {
  default_controllers()->add(controller_type<P>(std::move(name), std::move(make), std::move(doc)));
}

// A controller with no parameters.
struct NoParams {};
inline void describe(Binder&, NoParams&) {}

}  // namespace quadsim
